//! Which functions a [`Config`] generates beyond those it lists: the
//! closed-form inverse kinematics where the arm has one, and the frame
//! functions where frames were asked for.

use super::Config;
use crate::multibody::MultiBody;
use crate::trace::Function;
use crate::{description, print, Error};

impl Config {
    /// The functions to generate with `inverse_kinematics` added where the
    /// arm has a closed form and the IK is on, and what the module says of
    /// its IK; an `inverse_kinematics` asked for by name of an arm without a
    /// closed form is an error naming the reason.
    pub(super) fn with_inverse_kinematics(
        &self,
        mb: &MultiBody,
    ) -> Result<(Vec<Function>, Option<print::IkConstants>), Error> {
        let mut functions = self.functions.clone();
        if mb.is_floating() {
            return Ok((super::floating::floating_functions(functions, self.named)?, None));
        }
        let asked = functions.contains(&Function::InverseKinematics);
        if !self.inverse_kinematics && !asked {
            return Ok((functions, None));
        }
        let c = crate::ik::classify(mb);
        let closed = c.geometry().is_some();
        if asked && !closed {
            return Err(description::invalid(
                "functions",
                format!("`inverse_kinematics` needs a closed-form arm; {} (`inverse_kinematics_near` solves it numerically)", c.summary()),
            )
            .into());
        }
        if closed && !asked && functions.contains(&Function::ForwardKinematics) {
            functions.push(Function::InverseKinematics);
        }
        let ik = print::IkConstants { family: c.name(), summary: c.summary(), slots: c.slot_doc() };
        Ok((functions, Some(ik)))
    }

    /// `functions` with the frame functions ([`Config::frames`]) appended
    /// when the robot has frames and none of them is named, and
    /// `contact_dynamics` when it has contacts ([`Config::contacts`]) and it
    /// is not named; naming one of a robot without frames (contacts) is an
    /// error saying how to give them.
    pub(super) fn with_frames(&self, mb: &MultiBody, mut functions: Vec<Function>) -> Result<Vec<Function>, Error> {
        const FRAMES: [Function; 3] =
            [Function::FramePlacements, Function::FrameJacobians, Function::FrameJacobiansDotV];
        let named = functions.iter().find(|f| FRAMES.contains(f));
        match (mb.frames.is_empty(), named) {
            (true, Some(f)) => {
                return Err(description::invalid(
                    "functions",
                    format!("`{f}` needs frames: name their links with `--frames LINK,…` or `Config::frames`"),
                )
                .into())
            }
            (false, None) => functions.extend(FRAMES),
            _ => {}
        }
        if mb.contacts.is_empty() && functions.contains(&Function::ImpulseDynamics) {
            return Err(description::invalid(
                "functions",
                "`impulse_dynamics` needs contacts: name their links with `--contacts LINK,…` or `Config::contacts`",
            )
            .into());
        }
        let dynamics = functions.contains(&Function::ContactDynamics);
        match (mb.contacts.is_empty(), dynamics) {
            (true, true) => Err(description::invalid(
                "functions",
                "`contact_dynamics` needs contacts: name their links with `--contacts LINK,…` or `Config::contacts`",
            )
            .into()),
            (false, false) => {
                functions.push(Function::ContactDynamics);
                Ok(functions)
            }
            _ => Ok(functions),
        }
    }
}
