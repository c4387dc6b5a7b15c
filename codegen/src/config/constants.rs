//! What a generated module's constants say of the robot
//! ([`print::ModelConstants`]): its joints, parameters, frames and contacts.

use crate::multibody::MultiBody;
use crate::{parameters, print};

/// What the module's constants say of each joint: its name and limits.
pub(super) fn constants(mb: &MultiBody, ik: Option<print::IkConstants>) -> print::ModelConstants<'_> {
    let joints = mb
        .bodies
        .iter()
        .map(|b| print::JointConstants {
            name: &b.name,
            position: b.limits.position.unwrap_or([f64::NEG_INFINITY, f64::INFINITY]),
            velocity: b.limits.velocity.unwrap_or(f64::INFINITY),
            torque: b.limits.torque.unwrap_or(f64::INFINITY),
            revolute: matches!(b.joint, crate::joint::JointModel::Revolute { .. }),
        })
        .collect();
    let parameters = parameters::standard_parameters(mb);
    let base = parameters::base::BaseParameters::of(mb);
    let base_parameters = base.of_parameters(&parameters);
    let frames = mb.frames.iter().map(|f| f.name.as_str()).collect();
    let floating_base = mb.is_floating();
    let (contacts, baumgarte_kd) = (mb.contacts.iter().map(|f| f.name.as_str()).collect(), mb.contact_damping);
    let base_names = base.names;
    print::ModelConstants {
        joints,
        parameters,
        base_parameters,
        base_names,
        ik,
        frames,
        floating_base,
        contacts,
        baumgarte_kd,
    }
}
