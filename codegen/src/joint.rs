//! The joint model, in the manner of Featherstone's `jcalc` and Pinocchio's
//! `JointModel::calc`: a moving joint gives its transform `X_J(q)` and its
//! motion subspace `S`, so the recursions never branch on the joint's type.

use crate::inertia::SpatialInertia;
use crate::math::{Iso, Mat3, Pose, Vec3};
use crate::scalar::{exact_sin_cos, Scalar};

/// How a moving joint of the canonical tree moves. Its joint frame is the
/// body frame where the joint's motion is zero (`q + offset = 0`); the axis
/// is a unit vector in that frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum JointModel {
    /// Turns about `axis`: `q` in rad, torque in N·m.
    Revolute {
        /// Unit axis in the joint frame.
        axis: [f64; 3],
    },
    /// Slides along `axis`: `q` in m, force in N.
    Prismatic {
        /// Unit axis in the joint frame.
        axis: [f64; 3],
    },
}

/// A joint's motion subspace `S` (Featherstone §3.5) in its body frame: the
/// body's twist relative to its parent is `(ω, v) = (angular, linear) · q̇`,
/// with `v` the velocity of the body origin.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MotionSubspace {
    /// The angular part (the axis of a revolute joint, else 0).
    pub angular: [f64; 3],
    /// The linear part (the axis of a prismatic joint, else 0).
    pub linear: [f64; 3],
}

impl MotionSubspace {
    /// The angular part as a vector of any scalar.
    pub fn angular<S: Scalar>(&self) -> Vec3<S> {
        Vec3::constant(self.angular)
    }
    /// The linear part as a vector of any scalar.
    pub fn linear<S: Scalar>(&self) -> Vec3<S> {
        Vec3::constant(self.linear)
    }
    /// `Sᵀ f`: the generalised force of the wrench `(moment, force)`, both
    /// about the body origin in body axes (N·m for a revolute joint, N for a
    /// prismatic one).
    pub fn project<S: Scalar>(&self, moment: &Vec3<S>, force: &Vec3<S>) -> S {
        self.angular().dot(moment) + self.linear().dot(force)
    }
}

impl JointModel {
    /// The joint's axis in its joint frame.
    pub fn axis(&self) -> [f64; 3] {
        match *self {
            JointModel::Revolute { axis } | JointModel::Prismatic { axis } => axis,
        }
    }

    /// The motion subspace `S`.
    pub fn subspace(&self) -> MotionSubspace {
        match *self {
            JointModel::Revolute { axis } => MotionSubspace { angular: axis, linear: [0.0; 3] },
            JointModel::Prismatic { axis } => MotionSubspace { angular: [0.0; 3], linear: axis },
        }
    }

    /// `X_J(q)`: the body frame in the joint frame, `Rot(axis, q)` or
    /// `Trans(axis · q)`.
    pub fn transform<S: Scalar>(&self, q: &S) -> Pose<S> {
        match *self {
            JointModel::Revolute { axis } => {
                Pose { rot: Mat3::axis_angle(axis, q.sin(), q.cos()), trans: Vec3::zero() }
            }
            JointModel::Prismatic { axis } => Pose { rot: Mat3::identity(), trans: Vec3::constant(axis).scale(q) },
        }
    }

    /// The axis as `(k, ±1)` if it is the coordinate axis `±e_k`.
    pub fn coordinate_axis(&self) -> Option<(usize, f64)> {
        let axis = self.axis();
        let k = axis.iter().position(|a| *a != 0.0)?;
        (axis.iter().filter(|a| **a != 0.0).count() == 1).then_some((k, axis[k]))
    }

    /// A body's spatial inertia in the body frame, re-expressed in the
    /// joint frame (`X_J(q)ᵀ I X_J(q)`, Featherstone's notation): a turn
    /// about a coordinate axis by [`SpatialInertia::rotated_about`], which
    /// touches only what the turn changes; any other motion by
    /// [`SpatialInertia::to_parent`].
    pub fn inertia_to_joint_frame<S: Scalar>(&self, inertia: &SpatialInertia<S>, q: &S) -> SpatialInertia<S> {
        match (self, self.coordinate_axis()) {
            (JointModel::Revolute { .. }, Some((k, sign))) => {
                inertia.rotated_about(k, &(S::from_f64(sign) * q.sin()), &q.cos())
            }
            _ => inertia.to_parent(&self.transform(q)),
        }
    }

    /// `X_J(q)` at a fixed position, exact at quarter turns (what a locked
    /// joint becomes).
    pub fn fixed_transform(&self, q: f64) -> Iso {
        match *self {
            JointModel::Revolute { axis } => {
                let (s, c) = exact_sin_cos(q);
                Iso { rot: Mat3::axis_angle(axis, s, c).0, trans: [0.0; 3] }
            }
            JointModel::Prismatic { axis } => Iso::translation(axis.map(|a| a * q)),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn locked_quarter_turn_is_exact() {
        let t = JointModel::Revolute { axis: [0.0, 0.0, 1.0] }.fixed_transform(core::f64::consts::FRAC_PI_2);
        assert_eq!(t.rot, [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]);
        let t = JointModel::Prismatic { axis: [0.0, 1.0, 0.0] }.fixed_transform(0.25);
        assert_eq!(t, Iso::translation([0.0, 0.25, 0.0]));
    }

    #[test]
    fn symbolic_and_fixed_transforms_agree_off_axis() {
        let axis = [0.6, 0.0, 0.8];
        let j = JointModel::Revolute { axis };
        let (x, t) = (j.transform(&0.7), j.fixed_transform(0.7));
        for r in 0..3 {
            for c in 0..3 {
                assert!((x.rot.0[r][c] - t.rot[r][c]).abs() < 1e-15);
            }
        }
        // A rotation about its own axis leaves the axis alone.
        let turned = Mat3(t.rot).mul_vec(&Vec3(axis));
        for k in 0..3 {
            assert!((turned.0[k] - axis[k]).abs() < 1e-15);
        }
    }
}
