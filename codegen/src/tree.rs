//! General robot descriptions — D-H or `xyz`/`rpy` joints, revolute,
//! prismatic and fixed, serial chains and kinematic trees — and their
//! reduction to the canonical [`MultiBody`]: joints locked, fixed joints
//! merged into their parent link (masses, centres of mass and inertias
//! combined exactly), moving joints numbered depth-first from the root in
//! the order they appear (as Pinocchio and KDL do).

use crate::math::{rotate_inertia, Iso, Sym3, Vec3};
use crate::model::{
    check_gravity, check_inertia, Body, DhParams, JointKind, Limits, Link, ModelError, MultiBody, Robot,
};

/// How a joint moves.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Motion {
    /// About its axis (rad).
    Revolute,
    /// Along its axis (m).
    Prismatic,
    /// Not at all: merged into its parent link.
    Fixed,
}

/// Where a joint sits on its parent link.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Placement {
    /// By D-H parameters, relative to the parent link's D-H frame; the axis is z.
    Dh(DhParams),
    /// URDF style: the joint frame is `Trans(xyz) · Rot_z(yaw) · Rot_y(pitch) ·
    /// Rot_x(roll)` in the parent link's frame, and the child link's frame is
    /// the joint frame after the motion about (or along) `axis`.
    Origin {
        /// Translation (m).
        xyz: [f64; 3],
        /// Roll, pitch, yaw (rad).
        rpy: [f64; 3],
        /// Joint axis in the joint frame (normalised on use; ignored for fixed joints).
        axis: [f64; 3],
    },
    /// A fixed transform from the parent link's frame (what a locked joint
    /// becomes); a moving joint placed so moves about its z axis.
    Transform(Iso),
}

/// One joint of a description and the link it carries.
#[derive(Clone, Debug, PartialEq)]
pub struct JointSpec {
    /// The joint's name.
    pub name: String,
    /// The parent link's name.
    pub parent: String,
    /// The child link's name.
    pub child: String,
    /// Revolute, prismatic or fixed.
    pub motion: Motion,
    /// Where the joint sits.
    pub placement: Placement,
    /// Added to the joint variable (rad or m); for a D-H joint, on top of θ or d.
    pub offset: f64,
    /// Limits.
    pub limits: Limits,
    /// The child link's mass properties, in the child link's frame. A mass
    /// of zero (with a zero inertia) is a massless frame such as a tool flange.
    pub link: Link,
    /// Whether the joint mimics another (allowed only when locked).
    pub mimic: bool,
}

/// A robot as a file describes it: a base link and joints, each naming its
/// parent and child link.
#[derive(Clone, Debug, PartialEq)]
pub struct Description {
    /// Name.
    pub name: String,
    /// Gravity in the base frame (m/s²).
    pub gravity: [f64; 3],
    /// The base (root) link's name.
    pub base: String,
    /// The joints, in file order.
    pub joints: Vec<JointSpec>,
}

/// Choices made when reducing a description to a [`MultiBody`].
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Options {
    /// The link whose frame forward kinematics and the Jacobian report;
    /// may be `None` only when exactly one moving leaf link exists.
    pub tip: Option<String>,
    /// Joints to turn into fixed ones at the given position (rad or m).
    pub lock: Vec<(String, f64)>,
}

/// What is wrong with a description, naming the element.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum TreeError {
    /// A number or mass property is invalid.
    #[error(transparent)]
    Model(#[from] ModelError),
    /// An element is invalid.
    #[error("{element}: {reason}")]
    Invalid {
        /// The element, e.g. ``joint `elbow` ``.
        element: String,
        /// What is wrong.
        reason: String,
    },
}

impl TreeError {
    /// The element named by the error (``joint `x` `` or ``link `y` ``), if any.
    pub fn element(&self) -> Option<String> {
        match self {
            TreeError::Invalid { element, .. } => Some(element.clone()),
            TreeError::Model(
                ModelError::NonFinite { joint, .. }
                | ModelError::NonPositiveMass { joint, .. }
                | ModelError::InertiaNotPositiveDefinite { joint, .. }
                | ModelError::TriangleInequality { joint, .. }
                | ModelError::BadLimit { joint, .. },
            ) => Some(format!("joint `{joint}`")),
            TreeError::Model(_) => None,
        }
    }
}

fn invalid(element: impl Into<String>, reason: impl Into<String>) -> TreeError {
    TreeError::Invalid { element: element.into(), reason: reason.into() }
}

impl From<&Robot> for Description {
    /// A D-H chain: joint i's child link is named after the joint, and its
    /// parent is the previous joint's link (the base `(base)` for the first).
    fn from(r: &Robot) -> Self {
        let joints = r
            .joints
            .iter()
            .enumerate()
            .map(|(i, j)| JointSpec {
                name: j.name.clone(),
                parent: if i == 0 { "(base)".into() } else { r.joints[i - 1].name.clone() },
                child: j.name.clone(),
                motion: match j.kind {
                    JointKind::Revolute => Motion::Revolute,
                    JointKind::Prismatic => Motion::Prismatic,
                },
                placement: Placement::Dh(j.dh),
                offset: 0.0,
                limits: j.limits,
                link: j.link,
                mimic: false,
            })
            .collect();
        Description { name: r.name.clone(), gravity: r.gravity, base: "(base)".into(), joints }
    }
}

/// A joint's geometry: `link frame = pre · Motion(axis, q + offset) · post`
/// relative to the parent link's frame.
struct Geometry {
    pre: Iso,
    axis: [f64; 3],
    offset: f64,
    post: Iso,
}

fn motion_iso(kind: JointKind, axis: [f64; 3], value: f64) -> Iso {
    match kind {
        JointKind::Prismatic => Iso::translation(axis.map(|a| a * value)),
        JointKind::Revolute => {
            // Rodrigues, in f64, exact for coordinate axes at quarter turns.
            let (s, c) = crate::scalar::exact_sin_cos(value);
            let [x, y, z] = axis;
            let t = 1.0 - c;
            Iso {
                rot: [
                    [c + t * x * x, t * x * y - s * z, t * x * z + s * y],
                    [t * x * y + s * z, c + t * y * y, t * y * z - s * x],
                    [t * x * z - s * y, t * y * z + s * x, c + t * z * z],
                ],
                trans: [0.0; 3],
            }
        }
    }
}

impl JointSpec {
    fn element(&self) -> String {
        format!("joint `{}`", self.name)
    }

    fn validate(&self, index: usize) -> Result<(), TreeError> {
        let mut numbers: Vec<(String, f64)> =
            vec![("offset".into(), self.offset), ("link.mass".into(), self.link.mass)];
        match self.placement {
            Placement::Dh(dh) => numbers.extend([
                ("dh.a".into(), dh.a),
                ("dh.alpha".into(), dh.alpha),
                ("dh.d".into(), dh.d),
                ("dh.theta".into(), dh.theta),
            ]),
            Placement::Origin { xyz, rpy, axis } => {
                for (name, v) in [("origin.xyz", xyz), ("origin.rpy", rpy), ("axis", axis)] {
                    numbers.extend(v.iter().enumerate().map(|(k, x)| (format!("{name}[{k}]"), *x)));
                }
            }
            Placement::Transform(t) => {
                numbers.extend(t.trans.iter().enumerate().map(|(k, x)| (format!("transform[{k}]"), *x)));
            }
        }
        numbers.extend(self.link.com.iter().enumerate().map(|(k, v)| (format!("link.com[{k}]"), *v)));
        numbers.extend(self.link.inertia.iter().enumerate().map(|(k, v)| (format!("link.inertia[{k}]"), *v)));
        for (field, value) in numbers {
            if !value.is_finite() {
                return Err(ModelError::NonFinite { joint: self.name.clone(), index, field, value }.into());
            }
        }
        if self.link.mass < 0.0 {
            return Err(invalid(
                format!("link `{}`", self.child),
                format!("mass must be ≥ 0 kg, got {}", self.link.mass),
            ));
        }
        match check_inertia(self.link.inertia, true) {
            Ok(()) => {}
            Err((triangle, moments)) => {
                let why = if triangle {
                    "breaks the triangle inequality (the two smaller principal moments must sum to at least the largest)"
                } else {
                    "is not positive semi-definite"
                };
                return Err(invalid(
                    format!("link `{}`", self.child),
                    format!("inertia {why}: principal moments {moments:?} kg·m²"),
                ));
            }
        }
        if let (Placement::Origin { axis, .. }, Motion::Revolute | Motion::Prismatic) = (self.placement, self.motion) {
            let n = axis.iter().map(|a| a * a).sum::<f64>().sqrt();
            if n < 1e-12 {
                return Err(invalid(self.element(), format!("axis {axis:?} has zero length")));
            }
        }
        self.limits.validate(&self.name, index).map_err(TreeError::from)
    }

    /// The geometry, or `None` for a fixed joint together with its fixed transform.
    fn geometry(&self) -> (Option<(JointKind, Geometry)>, Iso) {
        let kind = match self.motion {
            Motion::Revolute => Some(JointKind::Revolute),
            Motion::Prismatic => Some(JointKind::Prismatic),
            Motion::Fixed => None,
        };
        let geo = |k: JointKind| match self.placement {
            Placement::Dh(dh) => {
                let (pre, off, post) = dh.placement(k);
                Geometry { pre, axis: [0.0, 0.0, 1.0], offset: off + self.offset, post }
            }
            Placement::Origin { xyz, rpy, axis } => {
                let n = axis.iter().map(|a| a * a).sum::<f64>().sqrt();
                Geometry {
                    pre: Iso::from_xyz_rpy(xyz, rpy),
                    axis: axis.map(|a| a / n),
                    offset: self.offset,
                    post: Iso::IDENTITY,
                }
            }
            Placement::Transform(t) => {
                Geometry { pre: t, axis: [0.0, 0.0, 1.0], offset: self.offset, post: Iso::IDENTITY }
            }
        };
        match kind {
            Some(k) => {
                let g = geo(k);
                let fixed = g.pre.then(&motion_iso(k, g.axis, g.offset)).then(&g.post);
                (Some((k, g)), fixed)
            }
            None => {
                // A fixed D-H joint is the D-H transform at θ (its own offset).
                let fixed = match self.placement {
                    Placement::Dh(_) => {
                        let g = geo(JointKind::Revolute);
                        g.pre.then(&motion_iso(JointKind::Revolute, g.axis, g.offset)).then(&g.post)
                    }
                    Placement::Origin { xyz, rpy, .. } => Iso::from_xyz_rpy(xyz, rpy),
                    Placement::Transform(t) => t,
                };
                (None, fixed)
            }
        }
    }
}

/// Folds a (possibly massless) link's mass properties, given in `into`'s
/// body frame, into `into`: masses add, the centre of mass is the weighted
/// mean, and both inertias move to it by the parallel-axis theorem.
fn merge_mass(into: &mut Body, mass: f64, com: [f64; 3], inertia: [f64; 6]) {
    let total = into.mass + mass;
    if total <= 0.0 {
        return;
    }
    let c: [f64; 3] = std::array::from_fn(|k| (into.mass * into.com[k] + mass * com[k]) / total);
    let shift = |m: f64, p: [f64; 3]| {
        let d = Vec3(std::array::from_fn(|k| p[k] - c[k]));
        Sym3::<f64>::shift(&m, &d, &Vec3::zero()).0
    };
    let (a, b) = (shift(into.mass, into.com), shift(mass, com));
    into.inertia = std::array::from_fn(|k| into.inertia[k] + a[k] + inertia[k] + b[k]);
    into.mass = total;
    into.com = c;
}

impl Description {
    /// Validates the description and reduces it to the canonical tree.
    pub fn multibody(&self, options: &Options) -> Result<MultiBody, TreeError> {
        let mut joints = self.joints.clone();
        for (i, j) in joints.iter().enumerate() {
            j.validate(i + 1)?;
        }
        for (name, value) in &options.lock {
            if !value.is_finite() {
                return Err(invalid(format!("joint `{name}`"), format!("lock position {value} is not finite")));
            }
            let j = joints
                .iter_mut()
                .find(|j| j.name == *name)
                .ok_or_else(|| invalid(format!("joint `{name}`"), "cannot be locked: no joint has this name"))?;
            if j.motion == Motion::Fixed {
                return Err(invalid(j.element(), "cannot be locked: it is already fixed"));
            }
            let (geo, _) = j.geometry();
            if let Some((k, g)) = geo {
                let at = g.pre.then(&motion_iso(k, g.axis, g.offset + value)).then(&g.post);
                j.motion = Motion::Fixed;
                j.placement = Placement::Transform(at);
                j.offset = 0.0;
            }
        }
        if let Some(j) = joints.iter().find(|j| j.mimic && j.motion != Motion::Fixed) {
            return Err(invalid(
                j.element(),
                "mimic joints are not supported unless locked (lock it at a position to use the model)",
            ));
        }
        self.reduce(&joints, options)
    }

    fn reduce(&self, joints: &[JointSpec], options: &Options) -> Result<MultiBody, TreeError> {
        // Structure: every link is the child of at most one joint; every
        // parent exists; everything hangs from the base.
        let mut names = std::collections::BTreeSet::new();
        for j in joints {
            if !names.insert(j.name.as_str()) {
                return Err(invalid(j.element(), "the joint name is used twice"));
            }
        }
        let child_of = |link: &str| joints.iter().position(|j| j.child == link);
        for (i, j) in joints.iter().enumerate() {
            if j.child == self.base {
                return Err(invalid(j.element(), format!("its child is the base link `{}`: a loop", self.base)));
            }
            if let Some(k) = joints.iter().skip(i + 1).position(|o| o.child == j.child) {
                return Err(invalid(
                    format!("link `{}`", j.child),
                    format!("is the child of two joints, `{}` and `{}`: a loop", j.name, joints[i + 1 + k].name),
                ));
            }
            if j.parent != self.base && child_of(&j.parent).is_none() {
                return Err(invalid(j.element(), format!("names a missing parent link `{}`", j.parent)));
            }
        }
        // Depth-first from the base, children in file order.
        struct Attach {
            body: Option<usize>,
            frame: Iso,
        }
        let mut attach: Vec<(String, Attach)> = vec![(self.base.clone(), Attach { body: None, frame: Iso::IDENTITY })];
        let mut bodies: Vec<Body> = Vec::new();
        let mut visited = vec![false; joints.len()];
        let mut stack: Vec<usize> =
            joints.iter().enumerate().rev().filter(|(_, j)| j.parent == self.base).map(|(i, _)| i).collect();
        while let Some(i) = stack.pop() {
            visited[i] = true;
            let j = &joints[i];
            let parent = attach.iter().find(|(n, _)| *n == j.parent).map(|(_, a)| (a.body, a.frame));
            let Some((pbody, pframe)) = parent else {
                return Err(invalid(j.element(), format!("names a missing parent link `{}`", j.parent)));
            };
            let (geo, fixed) = j.geometry();
            match geo {
                Some((kind, g)) => {
                    bodies.push(Body {
                        name: j.name.clone(),
                        parent: pbody,
                        origin: pframe.then(&g.pre),
                        axis: g.axis,
                        kind,
                        offset: g.offset,
                        mass: j.link.mass,
                        com: g.post.apply(j.link.com),
                        inertia: rotate_inertia(&g.post.rot, j.link.inertia),
                        frame: g.post,
                        limits: j.limits,
                    });
                    attach.push((j.child.clone(), Attach { body: Some(bodies.len() - 1), frame: g.post }));
                }
                None => {
                    let frame = pframe.then(&fixed);
                    if let Some(b) = pbody {
                        let com = frame.apply(j.link.com);
                        let inertia = rotate_inertia(&frame.rot, j.link.inertia);
                        merge_mass(&mut bodies[b], j.link.mass, com, inertia);
                    }
                    attach.push((j.child.clone(), Attach { body: pbody, frame }));
                }
            }
            for (k, c) in joints.iter().enumerate().rev() {
                if c.parent == j.child {
                    stack.push(k);
                }
            }
        }
        if let Some(i) = visited.iter().position(|v| !v) {
            return Err(invalid(
                joints[i].element(),
                format!("is not connected to the base link `{}`: its links form a loop", self.base),
            ));
        }
        if bodies.is_empty() {
            return Err(TreeError::Model(ModelError::NoJoints { robot: self.name.clone() }));
        }
        check_gravity(self.gravity)?;
        let tip_name = match &options.tip {
            Some(t) => t.clone(),
            None => {
                let leaves: Vec<&str> = attach
                    .iter()
                    .filter(|(n, a)| a.body.is_some() && !joints.iter().any(|j| j.parent == *n))
                    .map(|(n, _)| n.as_str())
                    .collect();
                match leaves.as_slice() {
                    [one] => one.to_string(),
                    _ => {
                        return Err(invalid(
                            "tip",
                            format!("the tree has {} moving leaf links {leaves:?}: name one as the tip", leaves.len()),
                        ))
                    }
                }
            }
        };
        let tip = match attach.iter().find(|(n, _)| *n == tip_name) {
            Some((_, Attach { body: Some(b), frame })) => (*b, *frame),
            Some(_) => return Err(invalid(format!("link `{tip_name}`"), "cannot be the tip: it is fixed to the base")),
            None => return Err(invalid(format!("link `{tip_name}`"), "cannot be the tip: no link has this name")),
        };
        Ok(MultiBody { name: self.name.clone(), gravity: self.gravity, bodies, tip })
    }
}

/// Checks that `M(q)` is invertible: a moving joint with nothing massive
/// beyond it makes `M` singular, and forward dynamics impossible. Factors
/// `M` at a generic configuration and names the first joint whose pivot
/// vanishes (relative to the largest diagonal entry).
pub fn check_invertible(mb: &MultiBody) -> Result<(), TreeError> {
    let q: Vec<f64> = (0..mb.dof()).map(|i| 0.31 + 0.57 * i as f64).collect();
    let m = crate::algo::mass_matrix(mb, &q);
    if let Some(k) = m.iter().flatten().position(|x| !x.is_finite()) {
        let j = k / mb.dof();
        return Err(invalid(
            format!("joint `{}`", mb.bodies[j].name),
            "the mass matrix is not finite (are the masses or inertias too large?)",
        ));
    }
    let scale = (0..mb.dof()).map(|i| m[i][i].abs()).fold(0.0, f64::max);
    let (_, d, _) = crate::algo::ldlt(&m);
    if let Some(j) = d.iter().position(|dj| dj.is_nan() || *dj <= 1e-12 * scale.max(f64::MIN_POSITIVE)) {
        return Err(invalid(
            format!("joint `{}`", mb.bodies[j].name),
            "has nothing massive beyond it: the mass matrix is singular, so forward dynamics cannot be generated",
        ));
    }
    Ok(())
}
