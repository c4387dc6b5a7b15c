//! Lowering a [`Description`] to the canonical [`MultiBody`]: joints
//! locked, fixed joints merged into their parent link (masses, centres of
//! mass and inertias combined exactly), moving joints numbered depth-first
//! from the root in the order they appear (as Pinocchio and KDL do). This is
//! the one path from any description to a `MultiBody`.

use crate::description::{invalid, Description, DescriptionError, JointSpec, Options, Placement, Problem};
use crate::load::short;
use crate::math::Iso;
use crate::model::{Fault, JointKind};
use crate::multibody::{Body, Frame, MultiBody, Root};

/// Where a link sits in the canonical tree.
struct Attach {
    /// The body it is part of; `None` for links fixed to the base.
    body: Option<usize>,
    /// Its frame in that body's frame.
    frame: Iso,
    /// Held by a locked joint, directly or through fixed joints.
    locked: bool,
}

/// The links on moving bodies with no such link below them (and, with
/// `skip_locked`, not held by a locked joint).
fn leaf_links<'a>(attach: &'a [(String, Attach)], joints: &[JointSpec], skip_locked: bool) -> Vec<&'a str> {
    let counted: Vec<&str> = attach
        .iter()
        .filter(|(_, a)| a.body.is_some() && !(skip_locked && a.locked))
        .map(|(n, _)| n.as_str())
        .collect();
    let parent_link = |m: &str| joints.iter().find(|j| j.child == m).map(|j| j.parent.as_str());
    let below = |n: &str, m: &str| {
        let mut k = parent_link(m);
        while let Some(p) = k {
            if p == n {
                return true;
            }
            k = parent_link(p);
        }
        false
    };
    counted.iter().copied().filter(|n| !counted.iter().any(|m| below(n, m))).collect()
}

impl Description {
    /// Validates the description and reduces it to the canonical tree:
    /// joints locked, fixed joints merged into their parent link, moving
    /// joints numbered depth-first. [`crate::Config::multibody`] runs this
    /// and then the checks of [`crate::check`] that the requested functions
    /// need (an invertible mass matrix for forward dynamics).
    pub fn multibody(&self, options: &Options) -> Result<MultiBody, DescriptionError> {
        self.validate()?;
        let mut joints = self.joints.clone();
        for (name, value) in &options.lock {
            if !value.is_finite() {
                return Err(invalid(format!("joint `{name}`"), format!("lock position {value} is not finite")));
            }
            let j = joints
                .iter_mut()
                .find(|j| j.name == *name)
                .ok_or_else(|| invalid(format!("joint `{name}`"), "cannot be locked: no joint has this name"))?;
            let Some(geometry) = j.geometry() else {
                return Err(invalid(j.element(), "cannot be locked: it is already fixed"));
            };
            if let Some([lo, hi]) = j.limits.position.filter(|[lo, hi]| !(lo..=hi).contains(&value)) {
                return Err(invalid(
                    j.element(),
                    format!(
                        "cannot be locked at {}: outside its position limits [{}, {}]",
                        short(*value),
                        short(lo),
                        short(hi)
                    ),
                ));
            }
            j.kind = JointKind::Fixed;
            j.placement = Placement::Transform(geometry.at(*value));
            j.offset = 0.0;
        }
        if let Some(j) = joints.iter().find(|j| j.mimic && j.kind != JointKind::Fixed) {
            return Err(invalid(
                j.element(),
                format!(
                    "mimic joints are not supported unless locked: lock it at a position, e.g. \
                     `--lock {0}=0` on the command line or `.lock(\"{0}\", 0.0)` in a build script",
                    j.name
                ),
            ));
        }
        self.reduce(&joints, options)
    }

    fn reduce(&self, joints: &[JointSpec], options: &Options) -> Result<MultiBody, DescriptionError> {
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
        let mut attach: Vec<(String, Attach)> =
            vec![(self.base.clone(), Attach { body: None, frame: Iso::IDENTITY, locked: false })];
        let mut bodies: Vec<Body> = Vec::new();
        let mut visited = vec![false; joints.len()];
        // The base link and what is fixed to it: the floating base body,
        // whose own mass properties must then be a rigid body's.
        let mut base_link = self.base_link;
        let floating = self.floating || options.floating_base;
        if floating {
            base_link.check().map_err(|e| DescriptionError {
                element: format!("link `{}`", self.base),
                problem: Problem::Invalid(Fault::Link(e)),
            })?;
        }
        let mut stack: Vec<usize> =
            joints.iter().enumerate().rev().filter(|(_, j)| j.parent == self.base).map(|(i, _)| i).collect();
        while let Some(i) = stack.pop() {
            visited[i] = true;
            let j = &joints[i];
            let parent = attach.iter().find(|(n, _)| *n == j.parent).map(|(_, a)| (a.body, a.frame, a.locked));
            let Some((pbody, pframe, plocked)) = parent else {
                return Err(invalid(j.element(), format!("names a missing parent link `{}`", j.parent)));
            };
            match j.geometry() {
                Some(g) => {
                    let link = j.link.transformed(&g.post.rot, g.post.trans);
                    bodies.push(Body {
                        name: j.name.clone(),
                        parent: pbody,
                        origin: pframe.then(&g.pre),
                        joint: g.joint,
                        offset: g.offset,
                        link,
                        inertia: link.spatial_inertia(),
                        frame: g.post,
                        limits: j.limits,
                        friction: j.friction,
                        armature: j.armature,
                    });
                    attach
                        .push((j.child.clone(), Attach { body: Some(bodies.len() - 1), frame: g.post, locked: false }));
                }
                None => {
                    let frame = pframe.then(&j.fixed_transform());
                    let link = j.link.transformed(&frame.rot, frame.trans);
                    match pbody {
                        Some(b) => bodies[b].link = bodies[b].link.merged(&link),
                        None => base_link = base_link.merged(&link),
                    }
                    let locked = plocked || options.lock.iter().any(|(name, _)| *name == j.name);
                    attach.push((j.child.clone(), Attach { body: pbody, frame, locked }));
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
            let locked = options.lock.len();
            let reason = if locked > 0 && joints.iter().all(|j| j.kind == JointKind::Fixed) {
                format!(
                    "robot `{}` has no moving joint left: {locked} locked and {} fixed in the file; unlock at \
                     least one joint",
                    self.name,
                    self.joints.iter().filter(|j| j.kind == JointKind::Fixed).count()
                )
            } else {
                format!("robot `{}` has no moving joints", self.name)
            };
            return Err(invalid("robot", reason));
        }
        let tip_name = match &options.tip {
            Some(t) => t.clone(),
            None => {
                // A single leaf is the tip. Otherwise the links held by locked
                // joints (and what is fixed to them) count as part of the body
                // before the lock, e.g. a gripper's locked fingers as part of
                // the hand: one leaf left is the tip, else the list says which
                // leaves remain.
                let all = leaf_links(&attach, joints, false);
                let leaves = if all.len() > 1 { leaf_links(&attach, joints, true) } else { all.clone() };
                match leaves.as_slice() {
                    [one] => one.to_string(),
                    // A floating tree of several leaves (a quadruped's
                    // feet) needs no tip named: the first leaf.
                    [first, ..] if floating => first.to_string(),
                    _ => {
                        // Located at the second leaf (the first is a tip as
                        // likely as any), so that the refusal names a line.
                        let at = leaves.get(1).or(all.get(1)).or(all.first()).copied().unwrap_or(&self.base);
                        return Err(invalid(
                            format!("link `{at}`"),
                            format!(
                                "is one of {} moving leaf links {leaves:?}: name one as the tip (`--tip LINK`, \
                                 `Config::tip`)",
                                leaves.len()
                            ),
                        ));
                    }
                }
            }
        };
        let tip = match attach.iter().find(|(n, _)| *n == tip_name) {
            Some((_, Attach { body: Some(b), frame, .. })) => (*b, *frame),
            Some(_) => return Err(invalid(format!("link `{tip_name}`"), "cannot be the tip: it is fixed to the base")),
            None => {
                let reason = match joints.iter().find(|j| j.name == tip_name) {
                    Some(j) => format!(
                        "cannot be the tip: `{tip_name}` is a joint, and the tip is a link; its child link is `{}`",
                        j.child
                    ),
                    None => "cannot be the tip: no link has this name".to_string(),
                };
                return Err(invalid(format!("link `{tip_name}`"), reason));
            }
        };
        // Every fixed child is merged: the inertial parameters are final.
        for b in &mut bodies {
            b.inertia = b.link.spatial_inertia();
        }
        let frames = frames_of(&attach, joints, &options.frames, "frame")?;
        let contacts = frames_of(&attach, joints, &options.contacts, "contact")?;
        if let (Some(c), false) = (contacts.first(), floating) {
            return Err(invalid(
                format!("link `{}`", c.name),
                format!(
                    "cannot be a contact: robot `{}` has a fixed base, and contacts are for a floating one \
                     (`--floating-base`, `Config::floating_base`)",
                    self.name
                ),
            ));
        }
        let contact_damping = options.contact_damping;
        if !(contact_damping.is_finite() && contact_damping >= 0.0) {
            return Err(invalid(
                "baumgarte",
                format!("the gain K_d must be finite and ≥ 0 (1/s), got {contact_damping}"),
            ));
        }
        let root = if floating { Root::Free { link: base_link } } else { Root::Fixed };
        let name = self.name.clone();
        Ok(MultiBody { name, gravity: self.gravity, bodies, tip, frames, contacts, contact_damping, root })
    }
}

/// The frames of `names` ([`Options::frames`], or the contacts of
/// [`Options::contacts`] with `what` = `"contact"`), in order: any link, on
/// a moving body (a merged fixed child keeps its fixed offset) or fixed to
/// the base. An empty name, a name given twice, a joint's name or one that
/// names no link is an error naming it.
fn frames_of(
    attach: &[(String, Attach)],
    joints: &[JointSpec],
    names: &[String],
    what: &str,
) -> Result<Vec<Frame>, DescriptionError> {
    let mut frames: Vec<Frame> = Vec::with_capacity(names.len());
    for (k, name) in names.iter().enumerate() {
        if name.is_empty() {
            return Err(invalid(
                format!("{what}s"),
                format!("{what} {} of {} is an empty link name", k + 1, names.len()),
            ));
        }
        if frames.iter().any(|f| f.name == *name) {
            return Err(invalid(
                format!("link `{name}`"),
                format!("is named twice as a {what}: name each {what} once"),
            ));
        }
        let Some((_, a)) = attach.iter().find(|(n, _)| n == name) else {
            let reason = match joints.iter().find(|j| j.name == *name) {
                Some(j) => format!(
                    "cannot be a {what}: `{name}` is a joint, and a {what} is a link; its child link is `{}`",
                    j.child
                ),
                None => format!("cannot be a {what}: no link has this name"),
            };
            return Err(invalid(format!("link `{name}`"), reason));
        };
        frames.push(Frame { name: name.clone(), body: a.body, placement: a.frame });
    }
    Ok(frames)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Robot;

    #[test]
    fn ur10_lowers_to_the_modified_table() {
        let mb = Description::from(&Robot::ur10()).multibody(&Options::default()).unwrap();
        assert_eq!(mb.dof(), 6);
        // Centre of mass in the joint frame equals the modified-D-H vectors
        // c' of docs/ur10-model.md.
        let expected = [
            [0.021, -0.027, 0.0],
            [-0.232, 0.0, 0.158],
            [-0.3323, 0.0, 0.068],
            [0.0, -0.018, 0.007],
            [0.0, 0.018, -0.007],
            [0.0, 0.0, -0.026],
        ];
        for (b, e) in mb.bodies.iter().zip(expected) {
            for k in 0..3 {
                assert!((b.link.com[k] - e[k]).abs() < 1e-15, "{}: {:?}", b.name, b.link.com);
            }
        }
    }
}
