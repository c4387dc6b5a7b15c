//! The robot that `kanegen torques` runs a trajectory through: the
//! generated UR10 functions of `ur10-generated` (the default), or any robot
//! file (`.toml` or `.urdf`, with a tip and locks as for `generate`)
//! through the recursive `f64` reference of `kanegen-codegen`
//! ([`algo::rnea`] for the torques, [`algo::forward_kinematics`] for the
//! tip), which the generated code is tested against to 1e-12.
//!
//! A joint without a limit in its file gets an infinite one: its margin is
//! `inf` and it is never flagged.

use kanegen_codegen::{algo, Config, Function, JointModel, MultiBody};
use std::path::Path;
use ur10_generated as ur10;

/// The largest joint position |q| the command line accepts, in a trajectory
/// or a `--lock` (rad for a revolute joint, m for a prismatic one): 10⁴ rad
/// is about 1,600 turns, beyond the travel of any arm even with continuous
/// joints, and 10⁴ m is beyond any slide. Below it q keeps a resolution of
/// 2·10⁻¹² (the spacing of `f64` near 10⁴) and sin/cos reduce their
/// argument accurately; far beyond it they do not (at 10³⁰⁰ every digit of
/// the angle is lost and torques come out NaN).
pub const MAX_ABS_POSITION: f64 = 1e4;

/// A robot's joints, limits and dynamics.
#[derive(Clone, Debug)]
pub struct Arm {
    /// The robot's name.
    pub name: String,
    /// The moving joints' names, in the order of the trajectory's columns.
    pub joint_names: Vec<String>,
    /// `[lower, upper]` position limit of each joint (rad or m).
    pub position_limits: Vec<[f64; 2]>,
    /// Maximum |q̇| of each joint (rad/s or m/s).
    pub velocity_limits: Vec<f64>,
    /// Maximum |τ| of each joint (N·m or N).
    pub torque_limits: Vec<f64>,
    /// Whether each joint turns (rather than slides).
    pub revolute: Vec<bool>,
    dynamics: Dynamics,
    /// The identified-parameters file the dynamics come from, if any.
    pub identified: Option<std::path::PathBuf>,
}

#[derive(Clone, Debug)]
enum Dynamics {
    /// `ur10_generated::{torques, forward_kinematics}`.
    GeneratedUr10,
    /// The recursive reference over this tree.
    Reference(Box<MultiBody>),
}

impl Arm {
    /// The UR10 of `ur10-generated`: its generated torques and forward
    /// kinematics, and its limits.
    pub fn ur10() -> Arm {
        Arm {
            name: "ur10".into(),
            joint_names: ur10::JOINT_NAMES.iter().map(|n| n.to_string()).collect(),
            position_limits: ur10::POSITION_LIMITS.to_vec(),
            velocity_limits: ur10::VELOCITY_LIMITS.to_vec(),
            torque_limits: ur10::TORQUE_LIMITS.to_vec(),
            revolute: vec![true; ur10::DOF],
            dynamics: Dynamics::GeneratedUr10,
            identified: None,
        }
    }

    /// A robot file with an optional tip link and locked joints, as
    /// [`Config`] loads it; errors name the file and line.
    pub fn from_file(path: &Path, tip: Option<&str>, locks: &[(String, f64)]) -> Result<Arm, kanegen_codegen::Error> {
        // Only inverse dynamics and the tip are needed: a robot whose mass
        // matrix is singular is fine.
        let mut config = Config::from_file(path).functions(&[Function::Torques, Function::ForwardKinematics]);
        if let Some(tip) = tip {
            config = config.tip(tip);
        }
        for (joint, value) in locks {
            config = config.lock(joint, *value);
        }
        Ok(Arm::from_multibody(config.multibody()?))
    }

    /// A canonical tree, through the recursive reference.
    pub fn from_multibody(mb: MultiBody) -> Arm {
        let b = &mb.bodies;
        Arm {
            name: mb.name.clone(),
            joint_names: b.iter().map(|b| b.name.clone()).collect(),
            position_limits: b
                .iter()
                .map(|b| b.limits.position.unwrap_or([f64::NEG_INFINITY, f64::INFINITY]))
                .collect(),
            velocity_limits: b.iter().map(|b| b.limits.velocity.unwrap_or(f64::INFINITY)).collect(),
            torque_limits: b.iter().map(|b| b.limits.torque.unwrap_or(f64::INFINITY)).collect(),
            revolute: b.iter().map(|b| matches!(b.joint, JointModel::Revolute { .. })).collect(),
            dynamics: Dynamics::Reference(Box::new(mb)),
            identified: None,
        }
    }

    /// The same arm, its parameters marked as identified from `file`.
    pub fn identified_from(mut self, file: &Path) -> Arm {
        self.identified = Some(file.to_path_buf());
        self
    }

    /// The number of moving joints.
    pub fn dof(&self) -> usize {
        self.joint_names.len()
    }

    /// What computes the torques, for the summary.
    pub fn method(&self) -> &'static str {
        match self.dynamics {
            Dynamics::GeneratedUr10 => "the generated UR10 code",
            Dynamics::Reference(_) => "the recursive Newton–Euler reference (f64)",
        }
    }

    /// Inverse dynamics `τ = M(q) q̈ + C(q, q̇) q̇ + g(q)` (N·m or N); every
    /// slice has [`dof`](Self::dof) values.
    pub fn torques(&self, q: &[f64], qd: &[f64], qdd: &[f64]) -> Vec<f64> {
        match &self.dynamics {
            Dynamics::GeneratedUr10 => ur10::torques(&six(q), &six(qd), &six(qdd)).to_vec(),
            Dynamics::Reference(mb) => algo::rnea(mb, q, qd, qdd),
        }
    }

    /// The tip's (for the UR10, the flange's) position in the base frame (m).
    pub fn tip_position(&self, q: &[f64]) -> [f64; 3] {
        let t = match &self.dynamics {
            Dynamics::GeneratedUr10 => ur10::forward_kinematics(&six(q)),
            Dynamics::Reference(mb) => algo::forward_kinematics(mb, q),
        };
        [t[0][3], t[1][3], t[2][3]]
    }
}

/// The first six values (the UR10's arguments); missing ones are 0, which
/// [`Arm::dof`]'s callers never leave missing.
fn six(v: &[f64]) -> [f64; 6] {
    std::array::from_fn(|i| v.get(i).copied().unwrap_or(0.0))
}

#[cfg(test)]
mod tests {
    use super::*;
    use kanegen_codegen::Robot;

    #[test]
    fn the_reference_ur10_matches_the_generated_one() {
        let generated = Arm::ur10();
        let reference = Arm::from_multibody(Config::new(Robot::ur10()).multibody().unwrap());
        assert_eq!(generated.joint_names, reference.joint_names);
        assert_eq!(generated.position_limits, reference.position_limits);
        assert_eq!(generated.velocity_limits, reference.velocity_limits);
        assert_eq!(generated.torque_limits, reference.torque_limits);
        let (q, qd, qdd) =
            ([0.3, -1.2, 0.7, -0.4, 1.1, 0.2], [0.5, -0.3, 0.8, 0.1, -0.6, 0.4], [1.0, 2.0, -1.5, 0.3, 0.2, -0.7]);
        let (a, b) = (generated.torques(&q, &qd, &qdd), reference.torques(&q, &qd, &qdd));
        for i in 0..6 {
            assert!((a[i] - b[i]).abs() < 1e-10 * (1.0 + b[i].abs()), "tau{}: {} vs {}", i + 1, a[i], b[i]);
        }
        let (a, b) = (generated.tip_position(&q), reference.tip_position(&q));
        for k in 0..3 {
            assert!((a[k] - b[k]).abs() < 1e-12, "{a:?} vs {b:?}");
        }
    }
}
