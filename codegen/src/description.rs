//! General robot descriptions — D-H or `xyz`/`rpy` joints, revolute,
//! prismatic and fixed, serial chains and kinematic trees — as files and
//! code give them, and their validation. [`crate::lower`] reduces a
//! description to the canonical [`crate::MultiBody`].

use crate::joint::JointModel;
use crate::math::Iso;
use crate::model::{
    check_drive, check_joint, first_non_finite, gravity_numbers, DhParams, Fault, Friction, JointKind, Limits, Link,
    Robot,
};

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
    pub kind: JointKind,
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
    /// The joint's friction (ignored for a fixed or locked joint).
    pub friction: Friction,
    /// The reflected rotor inertia `I_a` (kg·m²; kg for a prismatic joint),
    /// added to `M_ii` (ignored for a fixed or locked joint).
    pub armature: f64,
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
    /// The base link's own mass properties, in its frame: the floating base
    /// body's (fixed children are merged in on lowering); ignored, as the
    /// world is, for a fixed base.
    pub base_link: Link,
    /// Whether the file makes the root free (a URDF `floating` joint from a
    /// root link to the base link); [`Options::floating_base`] does too.
    pub floating: bool,
}

/// Choices made when reducing a description to a [`crate::MultiBody`].
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Options {
    /// The link whose frame forward kinematics and the Jacobian report;
    /// may be `None` only when exactly one moving leaf link exists.
    pub tip: Option<String>,
    /// Joints to turn into fixed ones at the given position (rad or m).
    pub lock: Vec<(String, f64)>,
    /// The links whose frames the frame functions report, in order
    /// ([`crate::Config::frames`]); empty for none.
    pub frames: Vec<String>,
    /// A floating base: the base link becomes a free body
    /// ([`crate::multibody::Root::Free`]), as if a URDF `floating` joint
    /// held it (`--floating-base`, [`crate::Config::floating_base`]).
    pub floating_base: bool,
    /// The links of the point contacts of `contact_dynamics`, in order
    /// ([`crate::Config::contacts`]); empty for none. A floating base only.
    pub contacts: Vec<String>,
    /// The Baumgarte velocity gain `K_d` of the contacts (1/s, finite, ≥ 0;
    /// [`crate::Config::baumgarte`]).
    pub contact_damping: f64,
}

/// What is wrong with a description, naming the element.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{element}: {problem}")]
pub struct DescriptionError {
    /// The element: ``joint `elbow` ``, ``link `tool0` ``, `tip`, `gravity`
    /// or `robot`.
    pub element: String,
    /// What is wrong with it.
    pub problem: Problem,
}

/// What is wrong with an element of a description.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum Problem {
    /// A number, a link's mass properties or a limit is invalid
    /// ([`check_joint`]).
    #[error("{0}")]
    Invalid(Fault),
    /// The structure is invalid: a loop, a missing link, a name used twice,
    /// a bad lock or tip, a singular mass matrix, …
    #[error("{0}")]
    Structure(String),
    /// A constant of a generated function is finite in `f64` but beyond
    /// `f32::MAX` (3.4e38), so the `f32` module would hold an infinity
    /// ([`crate::check::f32_range`]).
    #[error(
        "cannot hold the constant {value:e} of `{function}` (beyond f32::MAX = 3.4e38): \
         check the description's numbers, or generate without it (Config::f32(false))"
    )]
    F32Overflow {
        /// The generated function that holds it.
        function: &'static str,
        /// The constant.
        value: f64,
    },
}

pub(crate) fn invalid(element: impl Into<String>, reason: impl Into<String>) -> DescriptionError {
    DescriptionError { element: element.into(), problem: Problem::Structure(reason.into()) }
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
                kind: j.kind,
                placement: Placement::Dh(j.dh),
                offset: 0.0,
                limits: j.limits,
                link: j.link,
                mimic: false,
                friction: Friction::default(),
                armature: 0.0,
            })
            .collect();
        Description {
            name: r.name.clone(),
            gravity: r.gravity,
            base: "(base)".into(),
            joints,
            base_link: Link::default(),
            floating: false,
        }
    }
}

/// A moving joint's geometry: `link frame = pre · X_J(q + offset) · post`
/// relative to the parent link's frame.
pub(crate) struct Geometry {
    pub(crate) pre: Iso,
    pub(crate) joint: JointModel,
    pub(crate) offset: f64,
    pub(crate) post: Iso,
}

impl Geometry {
    /// The link frame at joint position `q`, exact at quarter turns.
    pub(crate) fn at(&self, q: f64) -> Iso {
        self.pre.then(&self.joint.fixed_transform(self.offset + q)).then(&self.post)
    }
}

impl JointSpec {
    pub(crate) fn element(&self) -> String {
        format!("joint `{}`", self.name)
    }

    fn numbers(&self) -> Vec<(String, f64)> {
        let mut numbers: Vec<(String, f64)> = vec![("offset".into(), self.offset)];
        match self.placement {
            Placement::Dh(dh) => numbers.extend(dh.numbers()),
            Placement::Origin { xyz, rpy, axis } => {
                for (name, v) in [("origin.xyz", xyz), ("origin.rpy", rpy), ("axis", axis)] {
                    numbers.extend(v.iter().enumerate().map(|(k, x)| (format!("{name}[{k}]"), *x)));
                }
            }
            Placement::Transform(t) => {
                numbers.extend(t.trans.iter().enumerate().map(|(k, x)| (format!("transform[{k}]"), *x)));
            }
        }
        numbers.extend(self.link.numbers());
        numbers.extend([
            ("friction.viscous".into(), self.friction.viscous),
            ("friction.coulomb".into(), self.friction.coulomb),
            ("armature".into(), self.armature),
        ]);
        numbers
    }

    /// Checks the joint by [`check_joint`] (numbers, the link's mass
    /// properties, the limits; a link's fault names the link), its friction
    /// and armature by [`check_drive`], and its axis.
    pub fn validate(&self) -> Result<(), DescriptionError> {
        let checks = check_joint(self.numbers(), &self.link, &self.limits)
            .and_then(|()| check_drive(&self.friction, self.armature));
        checks.map_err(|fault| {
            let element = match fault {
                Fault::Link(_) => format!("link `{}`", self.child),
                Fault::Implausible { ref field, .. } if field.starts_with("link.") => format!("link `{}`", self.child),
                _ => self.element(),
            };
            DescriptionError { element, problem: Problem::Invalid(fault) }
        })?;
        if let (Placement::Origin { axis, .. }, JointKind::Revolute | JointKind::Prismatic) =
            (self.placement, self.kind)
        {
            if norm(axis) < 1e-12 {
                return Err(invalid(self.element(), format!("axis {axis:?} has zero length")));
            }
        }
        Ok(())
    }

    /// The geometry of a moving joint, `None` for a fixed one.
    pub(crate) fn geometry(&self) -> Option<Geometry> {
        match self.kind {
            JointKind::Revolute => Some(self.placed(JointKind::Revolute, JointModel::Revolute { axis: self.axis() })),
            JointKind::Prismatic => {
                Some(self.placed(JointKind::Prismatic, JointModel::Prismatic { axis: self.axis() }))
            }
            JointKind::Fixed => None,
        }
    }

    /// The unit joint axis in the joint frame (z for D-H and transforms).
    fn axis(&self) -> [f64; 3] {
        match self.placement {
            Placement::Origin { axis, .. } => axis.map(|a| a / norm(axis)),
            Placement::Dh(_) | Placement::Transform(_) => [0.0, 0.0, 1.0],
        }
    }

    /// The joint's geometry when it moves as `kind` by `joint`.
    fn placed(&self, kind: JointKind, joint: JointModel) -> Geometry {
        match self.placement {
            Placement::Dh(dh) => {
                let (pre, off, post) = dh.placement(kind);
                Geometry { pre, joint, offset: off + self.offset, post }
            }
            Placement::Origin { xyz, rpy, .. } => {
                Geometry { pre: Iso::from_xyz_rpy(xyz, rpy), joint, offset: self.offset, post: Iso::IDENTITY }
            }
            Placement::Transform(t) => Geometry { pre: t, joint, offset: self.offset, post: Iso::IDENTITY },
        }
    }

    /// The child link's frame in the parent link's frame for a fixed joint:
    /// a fixed D-H joint is the D-H transform at θ, a fixed `origin` joint
    /// its `xyz`/`rpy`.
    pub(crate) fn fixed_transform(&self) -> Iso {
        match self.placement {
            Placement::Dh(_) => self.placed(JointKind::Fixed, JointModel::Revolute { axis: [0.0, 0.0, 1.0] }).at(0.0),
            Placement::Origin { xyz, rpy, .. } => Iso::from_xyz_rpy(xyz, rpy),
            Placement::Transform(t) => t,
        }
    }
}

/// The Euclidean length of a 3-vector; scaled where the squares overflow
/// or underflow (an axis of `0 0 1e308` is z, not zero).
fn norm(v: [f64; 3]) -> f64 {
    let plain = v.iter().map(|a| a * a).sum::<f64>().sqrt();
    let max = v.iter().fold(0.0f64, |m, a| m.max(a.abs()));
    if (plain.is_finite() && plain > 1e-150) || max == 0.0 || !max.is_finite() {
        return plain;
    }
    max * v.iter().map(|a| (a / max) * (a / max)).sum::<f64>().sqrt()
}

impl Description {
    /// Checks every joint and gravity (not yet the structure, which
    /// [`Description::multibody`] checks as it lowers the tree).
    pub fn validate(&self) -> Result<(), DescriptionError> {
        for j in &self.joints {
            j.validate()?;
        }
        match first_non_finite(gravity_numbers(self.gravity)) {
            Some((field, value)) => Err(DescriptionError {
                element: "gravity".into(),
                problem: Problem::Invalid(Fault::NonFinite { field, value }),
            }),
            None => Ok(()),
        }
    }
}
