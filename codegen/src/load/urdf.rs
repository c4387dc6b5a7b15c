//! URDF (via `urdf-rs`, after the located checks of [`super::urdf_scan`])
//! read into a [`Description`].

use super::urdf_scan::scan;
use super::{find_element, Format, LoadError, Warning};
use crate::description::{Description, JointSpec, Placement};
use crate::model::{Friction, JointKind, Limits, Link};
use std::path::Path;

/// Parses a URDF document, with the warnings of [`super::urdf_scan`].
pub(super) fn parse_urdf(source: &str, file: &Path) -> Result<(Description, Vec<Warning>), LoadError> {
    let err = |line: Option<usize>, element: String, reason: String| LoadError {
        file: file.to_path_buf(),
        line,
        element,
        reason,
    };
    // The located pass first: malformed XML, and what urdf-rs would refuse
    // without saying where.
    let warnings = scan(source, file)?;
    let robot = urdf_rs::read_from_string(source).map_err(|e| {
        let reason = e.to_string();
        // The XML parser reports `Line: N, Column: M`; keep the line.
        let line = reason
            .split_once("Line: ")
            .and_then(|(_, rest)| rest.split(|c: char| !c.is_ascii_digit()).next())
            .and_then(|n| n.parse::<usize>().ok());
        err(line, "XML".into(), reason)
    })?;
    let joint_line = |name: &str| find_element(source, Format::Urdf, &format!("joint `{name}`"));
    for (i, l) in robot.links.iter().enumerate() {
        if robot.links[..i].iter().any(|o| o.name == l.name) {
            let element = format!("link `{}`", l.name);
            return Err(err(
                find_element(source, Format::Urdf, &element),
                element,
                "the link name is used twice".into(),
            ));
        }
    }
    let links: Vec<&urdf_rs::Link> = robot.links.iter().collect();
    let link = |name: &str| links.iter().find(|l| l.name == name).copied();
    for j in &robot.joints {
        let element = format!("joint `{}`", j.name);
        use urdf_rs::JointType as T;
        if j.joint_type == T::Floating {
            if let Some(reason) = misplaced_floating(&robot, j) {
                return Err(err(joint_line(&j.name), element, reason));
            }
        } else if matches!(j.joint_type, T::Planar | T::Spherical) {
            let kind = format!("{:?}", j.joint_type).to_lowercase();
            return Err(err(
                joint_line(&j.name),
                element,
                format!("{kind} joints are not supported (only revolute, continuous, prismatic and fixed)"),
            ));
        }
        for (role, name) in [("parent", &j.parent.link), ("child", &j.child.link)] {
            if link(name).is_none() {
                return Err(err(joint_line(&j.name), element, format!("names a missing {role} link `{name}`")));
            }
        }
    }
    let roots: Vec<&str> = robot
        .links
        .iter()
        .map(|l| l.name.as_str())
        .filter(|n| !robot.joints.iter().any(|j| j.child.link == *n))
        .collect();
    let base = match roots.as_slice() {
        [one] => one.to_string(),
        [] => {
            return Err(err(
                find_element(source, Format::Urdf, "robot"),
                "robot".into(),
                "every link is some joint's child: the links form a loop".into(),
            ))
        }
        many => {
            return Err(err(
                find_element(source, Format::Urdf, &format!("link `{}`", many[1])),
                format!("link `{}`", many[1]),
                format!("the tree has several roots {many:?}: a robot must have exactly one base link"),
            ))
        }
    };
    // A `floating` joint at the root (checked above): its child is the
    // floating base, and the root link (the world) is dropped.
    let free = robot.joints.iter().find(|j| j.joint_type == urdf_rs::JointType::Floating);
    let base = free.map_or(base, |j| j.child.link.clone());
    let base_link = link(&base).map_or_else(Link::default, |l| mass_properties(&l.inertial));
    let joints = robot
        .joints
        .iter()
        .filter(|j| j.joint_type != urdf_rs::JointType::Floating)
        .map(|j| {
            use urdf_rs::JointType as T;
            let kind = match j.joint_type {
                T::Revolute | T::Continuous => JointKind::Revolute,
                T::Prismatic => JointKind::Prismatic,
                _ => JointKind::Fixed,
            };
            let l = &j.limit;
            let limits = match j.joint_type {
                T::Revolute | T::Prismatic => Limits {
                    position: (l.lower.is_finite() && l.upper.is_finite() && l.lower < l.upper)
                        .then_some([l.lower, l.upper]),
                    velocity: (l.velocity.is_finite() && l.velocity > 0.0).then_some(l.velocity),
                    torque: (l.effort.is_finite() && l.effort > 0.0).then_some(l.effort),
                },
                T::Continuous => Limits {
                    position: None,
                    velocity: (l.velocity.is_finite() && l.velocity > 0.0).then_some(l.velocity),
                    torque: (l.effort.is_finite() && l.effort > 0.0).then_some(l.effort),
                },
                _ => Limits::default(),
            };
            let inertial = &link(&j.child.link).map(|l| l.inertial.clone()).unwrap_or_default();
            // `<dynamics damping friction>`: viscous and Coulomb friction (a fixed joint's is dropped).
            let friction = j
                .dynamics
                .as_ref()
                .map_or_else(Friction::default, |d| Friction { viscous: d.damping, coulomb: d.friction });
            JointSpec {
                name: j.name.clone(),
                parent: j.parent.link.clone(),
                child: j.child.link.clone(),
                kind,
                placement: Placement::Origin { xyz: j.origin.xyz.0, rpy: j.origin.rpy.0, axis: j.axis.xyz.0 },
                offset: 0.0,
                limits,
                link: mass_properties(inertial),
                mimic: j.mimic.is_some(),
                friction,
                armature: 0.0,
            }
        })
        .collect();
    let floating = free.is_some();
    Ok((Description { name: robot.name, gravity: [0.0, 0.0, -9.81], base, joints, base_link, floating }, warnings))
}

/// A link's `<inertial>` as mass properties in the link's frame. URDF gives
/// the inertia about the centre of mass in the axes of `<inertial><origin>`;
/// the link's frame holds that origin.
fn mass_properties(inertial: &urdf_rs::Inertial) -> Link {
    let i = &inertial.inertia;
    let at_com = Link { mass: inertial.mass.value, com: [0.0; 3], inertia: [i.ixx, i.ixy, i.ixz, i.iyy, i.iyz, i.izz] };
    let origin = crate::math::Iso::from_xyz_rpy(inertial.origin.xyz.0, inertial.origin.rpy.0);
    at_com.transformed(&origin.rot, origin.trans)
}

/// Why the `floating` joint `j` cannot be the floating base, if it cannot:
/// it must be the one joint of the root link (the world, a link no joint
/// moves), with a zero `<origin>`, so that `q` is the base link's pose in
/// the world (Pinocchio's `JointModelFreeFlyer` at the root).
fn misplaced_floating(robot: &urdf_rs::Robot, j: &urdf_rs::Joint) -> Option<String> {
    let parent = &j.parent.link;
    let at = "a `floating` joint is supported only at the root, as the floating base";
    if robot.joints.iter().any(|o| o.child.link == *parent) {
        return Some(format!("{at}: its parent link `{parent}` is itself moved by a joint"));
    }
    if let Some(o) = robot.joints.iter().find(|o| o.parent.link == *parent && o.name != j.name) {
        return Some(format!("{at}: the root link `{parent}` also has the joint `{}`", o.name));
    }
    if j.origin.xyz.0 != [0.0; 3] || j.origin.rpy.0 != [0.0; 3] {
        return Some(format!("{at}: its `<origin>` must be zero (the base pose is `q`)"));
    }
    None
}
