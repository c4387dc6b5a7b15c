//! The robot model: a D-H description as users write it ([`Robot`]), its
//! validation, and the canonical kinematic tree ([`MultiBody`]) that every
//! algorithm runs over.

use crate::math::Iso;
use core::f64::consts::{FRAC_PI_2, PI};

/// Which Denavit–Hartenberg convention a joint's parameters follow.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Convention {
    /// Standard (distal) D-H, as Universal Robots publish it:
    /// `T_i = Rot_z(θ_i) · Trans_z(d_i) · Trans_x(a_i) · Rot_x(α_i)`.
    /// The link's frame is at its far end; joint i turns about `z_{i−1}`.
    Standard,
    /// Craig's modified (proximal) D-H:
    /// `T_i = Rot_x(α_{i−1}) · Trans_x(a_{i−1}) · Rot_z(θ_i) · Trans_z(d_i)`.
    /// The link's frame is at joint i; the joint turns about its own `z_i`.
    /// The joint's `a` and `alpha` fields hold `a_{i−1}` and `α_{i−1}`.
    Modified,
}

/// Revolute (the variable is θ) or prismatic (the variable is d).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JointKind {
    /// Turns about the joint's z axis; `q` in rad, torque in N·m.
    Revolute,
    /// Slides along the joint's z axis; `q` in m, force in N.
    Prismatic,
}

/// One joint's D-H parameters (lengths in m, angles in rad).
///
/// The joint variable `q` is added to `theta` for a revolute joint and to
/// `d` for a prismatic one, so `theta` (or `d`) is the joint offset.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DhParams {
    /// The convention the four numbers follow.
    pub convention: Convention,
    /// Link length `a` (m).
    pub a: f64,
    /// Link twist `α` (rad).
    pub alpha: f64,
    /// Link offset `d` (m); the offset of a prismatic joint.
    pub d: f64,
    /// Joint angle `θ` (rad); the offset of a revolute joint.
    pub theta: f64,
}

/// The mass properties of the link a joint moves.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Link {
    /// Mass (kg).
    pub mass: f64,
    /// Centre of mass (m), in the link's D-H frame (standard: frame i at the
    /// link's far end; modified: frame i at joint i).
    pub com: [f64; 3],
    /// Inertia about the centre of mass (kg·m²), link-frame axes, as
    /// `[Ixx, Ixy, Ixz, Iyy, Iyz, Izz]` (the full symmetric tensor).
    pub inertia: [f64; 6],
}

/// Optional joint limits, each symmetric or as given.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Limits {
    /// `[lower, upper]` position (rad or m).
    pub position: Option<[f64; 2]>,
    /// Maximum |velocity| (rad/s or m/s).
    pub velocity: Option<f64>,
    /// Maximum |torque| (N·m) or |force| (N).
    pub torque: Option<f64>,
}

/// One joint of a serial D-H arm and the link it moves.
#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    /// Name, used in errors and in generated code.
    pub name: String,
    /// Revolute or prismatic.
    pub kind: JointKind,
    /// Its D-H parameters.
    pub dh: DhParams,
    /// The link it moves.
    pub link: Link,
    /// Its limits.
    pub limits: Limits,
}

/// A serial arm described by a D-H table.
#[derive(Clone, Debug, PartialEq)]
pub struct Robot {
    /// Name.
    pub name: String,
    /// Gravity (m/s²) in the base frame, e.g. `(0, 0, −9.81)` for a floor mount.
    pub gravity: [f64; 3],
    /// The joints, base to tip.
    pub joints: Vec<Joint>,
}

/// What is wrong with a model, naming the joint and the field.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ModelError {
    /// The model has no joints.
    #[error("robot `{robot}` has no joints")]
    NoJoints {
        /// The robot's name.
        robot: String,
    },
    /// A number is NaN or infinite.
    #[error("joint {index} (`{joint}`): {field} is not finite ({value})")]
    NonFinite {
        /// Joint name (or `gravity`).
        joint: String,
        /// Joint index, 1-based (0 for the robot itself).
        index: usize,
        /// The field, e.g. `link.inertia[3]`.
        field: String,
        /// The offending value.
        value: f64,
    },
    /// Mass is zero or negative.
    #[error("joint {index} (`{joint}`): link mass must be > 0 kg, got {mass}")]
    NonPositiveMass {
        /// Joint name.
        joint: String,
        /// Joint index, 1-based.
        index: usize,
        /// The mass given.
        mass: f64,
    },
    /// The inertia tensor is not positive definite.
    #[error(
        "joint {index} (`{joint}`): link inertia is not positive definite \
         (principal moments {moments:?} kg·m²)"
    )]
    InertiaNotPositiveDefinite {
        /// Joint name.
        joint: String,
        /// Joint index, 1-based.
        index: usize,
        /// Its principal moments, ascending.
        moments: [f64; 3],
    },
    /// The principal moments break the triangle inequality `I1 + I2 ≥ I3`.
    #[error(
        "joint {index} (`{joint}`): link inertia breaks the triangle inequality \
         (principal moments {moments:?} kg·m²: the two smaller must sum to at least the largest)"
    )]
    TriangleInequality {
        /// Joint name.
        joint: String,
        /// Joint index, 1-based.
        index: usize,
        /// Its principal moments, ascending.
        moments: [f64; 3],
    },
    /// The kinematic structure is invalid (see [`crate::tree::TreeError`]).
    #[error("{why}")]
    Structure {
        /// What is wrong.
        why: String,
    },
    /// A limit is negative or its bounds are reversed.
    #[error("joint {index} (`{joint}`): {field} limit is invalid: {why}")]
    BadLimit {
        /// Joint name.
        joint: String,
        /// Joint index, 1-based.
        index: usize,
        /// `position`, `velocity` or `torque`.
        field: &'static str,
        /// What is wrong.
        why: String,
    },
}

/// The principal moments (eigenvalues, ascending) of a symmetric 3×3 tensor
/// `[xx, xy, xz, yy, yz, zz]`, by the closed-form trigonometric method.
pub fn principal_moments(i: [f64; 6]) -> [f64; 3] {
    let [a, b, c, d, e, f] = i;
    let p1 = b * b + c * c + e * e;
    let q = (a + d + f) / 3.0;
    if p1 == 0.0 {
        let mut m = [a, d, f];
        m.sort_by(f64::total_cmp);
        return m;
    }
    let p2 = (a - q).powi(2) + (d - q).powi(2) + (f - q).powi(2) + 2.0 * p1;
    let p = (p2 / 6.0).sqrt();
    let (ba, bd, bf) = ((a - q) / p, (d - q) / p, (f - q) / p);
    let (bb, bc, be) = (b / p, c / p, e / p);
    let det = ba * (bd * bf - be * be) - bb * (bb * bf - be * bc) + bc * (bb * be - bd * bc);
    let phi = (det / 2.0).clamp(-1.0, 1.0).acos() / 3.0;
    let l3 = q + 2.0 * p * phi.cos();
    let l1 = q + 2.0 * p * (phi + 2.0 * PI / 3.0).cos();
    let l2 = 3.0 * q - l1 - l3;
    let mut m = [l1, l2, l3];
    m.sort_by(f64::total_cmp);
    m
}

/// Checks an inertia tensor: positive definite (or semi-definite when
/// `allow_zero`) and the triangle inequality, with a relative tolerance of
/// `1e-9` of the largest moment. Returns the principal moments on failure.
pub(crate) fn check_inertia(i: [f64; 6], allow_zero: bool) -> Result<(), (bool, [f64; 3])> {
    let m = principal_moments(i);
    let tol = 1e-9 * m[2].abs().max(f64::MIN_POSITIVE);
    let definite = if allow_zero { m[0] >= -tol } else { m[0] > tol };
    if !definite {
        return Err((false, m));
    }
    if m[0] + m[1] < m[2] - tol {
        return Err((true, m));
    }
    Ok(())
}

/// Checks that every component of a gravity vector is finite.
pub(crate) fn check_gravity(gravity: [f64; 3]) -> Result<(), ModelError> {
    match gravity.iter().position(|g| !g.is_finite()) {
        Some(k) => Err(ModelError::NonFinite {
            joint: "gravity".into(),
            index: 0,
            field: format!("gravity[{k}]"),
            value: gravity[k],
        }),
        None => Ok(()),
    }
}

impl Robot {
    /// A validated robot: the same checks as [`Robot::validate`].
    pub fn new(name: impl Into<String>, gravity: [f64; 3], joints: Vec<Joint>) -> Result<Robot, ModelError> {
        let robot = Robot { name: name.into(), gravity, joints };
        robot.validate()?;
        Ok(robot)
    }

    /// The UR10 (CB3) exactly as `shared/ur10/README.md` gives it: UR's
    /// standard D-H table, CB3 masses and centres of mass, the ROS 2
    /// description's inertia tensors rotated into the D-H axes, floor mount
    /// with gravity `(0, 0, −9.81)` m/s², and the CB3 manual's limits.
    pub fn ur10() -> Robot {
        const NAMES: [&str; 6] = ["base", "shoulder", "elbow", "wrist1", "wrist2", "wrist3"];
        const A: [f64; 6] = [0.0, -0.612, -0.5723, 0.0, 0.0, 0.0];
        const D: [f64; 6] = [0.1273, 0.0, 0.0, 0.163941, 0.1157, 0.0922];
        const ALPHA: [f64; 6] = [FRAC_PI_2, 0.0, 0.0, FRAC_PI_2, -FRAC_PI_2, 0.0];
        const MASS: [f64; 6] = [7.1, 12.7, 4.27, 2.0, 2.0, 0.365];
        const COM: [[f64; 3]; 6] = [
            [0.021, 0.0, 0.027],
            [0.38, 0.0, 0.158],
            [0.24, 0.0, 0.068],
            [0.0, 0.007, 0.018],
            [0.0, 0.007, 0.018],
            [0.0, 0.0, -0.026],
        ];
        // [Ixx, Ixy, Ixz, Iyy, Iyz, Izz] about the centre of mass, D-H axes.
        const INERTIA: [[f64; 6]; 6] = [
            [0.03408, 0.00002, -0.00425, 0.03529, 0.00008, 0.02156],
            [0.02814, 0.00005, -0.01561, 0.77068, 0.00002, 0.76943],
            [0.01014, 0.00008, 0.00916, 0.30928, 0.0, 0.30646],
            [0.00296, -0.00001, 0.0, 0.00222, -0.00024, 0.00258],
            [0.00296, -0.00001, 0.0, 0.00222, -0.00024, 0.00258],
            [0.00040, 0.0, 0.0, 0.00041, 0.0, 0.00034],
        ];
        const VELOCITY: [f64; 6] = [2.094, 2.094, PI, PI, PI, PI];
        const TORQUE: [f64; 6] = [330.0, 330.0, 150.0, 56.0, 56.0, 56.0];
        let joints = (0..6)
            .map(|i| Joint {
                name: NAMES[i].to_string(),
                kind: JointKind::Revolute,
                dh: DhParams { convention: Convention::Standard, a: A[i], alpha: ALPHA[i], d: D[i], theta: 0.0 },
                link: Link { mass: MASS[i], com: COM[i], inertia: INERTIA[i] },
                limits: Limits {
                    position: Some([-2.0 * PI, 2.0 * PI]),
                    velocity: Some(VELOCITY[i]),
                    torque: Some(TORQUE[i]),
                },
            })
            .collect();
        Robot { name: "ur10".to_string(), gravity: [0.0, 0.0, -9.81], joints }
    }

    /// Checks the model: at least one joint; every number finite; every
    /// mass > 0; every inertia symmetric positive definite (it is symmetric
    /// by construction) and obeying the triangle inequality; limits
    /// non-negative with `lower ≤ upper`.
    pub fn validate(&self) -> Result<(), ModelError> {
        if self.joints.is_empty() {
            return Err(ModelError::NoJoints { robot: self.name.clone() });
        }
        check_gravity(self.gravity)?;
        for (i, j) in self.joints.iter().enumerate() {
            j.validate(i + 1)?;
        }
        Ok(())
    }

    /// The canonical kinematic tree of this chain (validated first).
    pub fn multibody(&self) -> Result<MultiBody, ModelError> {
        self.validate()?;
        crate::tree::Description::from(self).multibody(&crate::tree::Options::default()).map_err(|e| match e {
            crate::tree::TreeError::Model(m) => m,
            other => ModelError::Structure { why: other.to_string() },
        })
    }
}

impl DhParams {
    /// The joint's placement as `(pre, offset, post)`: the link's D-H frame
    /// relative to the previous link's D-H frame is
    /// `pre · Motion(q + offset) · post`, where the motion is `Rot_z` (revolute)
    /// or `Trans_z` (prismatic). Everything that commutes with the motion goes
    /// into `pre`, so the body frame `pre · Motion` is Craig's frame i (at joint i).
    pub fn placement(&self, kind: JointKind) -> (Iso, f64, Iso) {
        let DhParams { convention, a, alpha, d, theta } = *self;
        match (convention, kind) {
            // Rot_z(θ) and Trans_z(d) commute: d goes before the motion.
            (Convention::Standard, JointKind::Revolute) => {
                (Iso::translation([0.0, 0.0, d]), theta, Iso::translation([a, 0.0, 0.0]).then(&Iso::rot_x(alpha)))
            }
            (Convention::Standard, JointKind::Prismatic) => {
                (Iso::rot_z(theta), d, Iso::translation([a, 0.0, 0.0]).then(&Iso::rot_x(alpha)))
            }
            (Convention::Modified, JointKind::Revolute) => (
                Iso::rot_x(alpha).then(&Iso::translation([a, 0.0, 0.0])).then(&Iso::translation([0.0, 0.0, d])),
                theta,
                Iso::IDENTITY,
            ),
            (Convention::Modified, JointKind::Prismatic) => {
                (Iso::rot_x(alpha).then(&Iso::translation([a, 0.0, 0.0])).then(&Iso::rot_z(theta)), d, Iso::IDENTITY)
            }
        }
    }
}

impl Joint {
    fn validate(&self, index: usize) -> Result<(), ModelError> {
        let joint = || self.name.clone();
        let dh = &self.dh;
        let l = &self.link;
        let mut numbers: Vec<(String, f64)> = vec![
            ("dh.a".into(), dh.a),
            ("dh.alpha".into(), dh.alpha),
            ("dh.d".into(), dh.d),
            ("dh.theta".into(), dh.theta),
            ("link.mass".into(), l.mass),
        ];
        numbers.extend(l.com.iter().enumerate().map(|(k, v)| (format!("link.com[{k}]"), *v)));
        numbers.extend(l.inertia.iter().enumerate().map(|(k, v)| (format!("link.inertia[{k}]"), *v)));
        for (field, value) in numbers {
            if !value.is_finite() {
                return Err(ModelError::NonFinite { joint: joint(), index, field, value });
            }
        }
        if l.mass <= 0.0 {
            return Err(ModelError::NonPositiveMass { joint: joint(), index, mass: l.mass });
        }
        match check_inertia(l.inertia, false) {
            Ok(()) => {}
            Err((false, moments)) => {
                return Err(ModelError::InertiaNotPositiveDefinite { joint: joint(), index, moments })
            }
            Err((true, moments)) => return Err(ModelError::TriangleInequality { joint: joint(), index, moments }),
        }
        self.limits.validate(&self.name, index)
    }
}

impl Limits {
    pub(crate) fn validate(&self, joint: &str, index: usize) -> Result<(), ModelError> {
        let bad = |field, why: String| ModelError::BadLimit { joint: joint.to_string(), index, field, why };
        if let Some([lo, hi]) = self.position {
            if lo.is_nan() || hi.is_nan() || lo > hi {
                return Err(bad("position", format!("lower {lo} must be ≤ upper {hi}")));
            }
        }
        for (field, v) in [("velocity", self.velocity), ("torque", self.torque)] {
            if let Some(v) = v {
                if v.is_nan() || v < 0.0 {
                    return Err(bad(field, format!("must be ≥ 0, got {v}")));
                }
            }
        }
        Ok(())
    }
}

/// One body of the canonical tree and the joint that moves it.
///
/// The body frame is the joint frame after the joint's motion: for a
/// revolute joint `X_parent←body(q) = origin · Rot(axis, q + offset)`, for a
/// prismatic one `origin · Trans(axis · (q + offset))`.
#[derive(Clone, Debug, PartialEq)]
pub struct Body {
    /// The joint's name.
    pub name: String,
    /// Index of the parent body; `None` for a body attached to the base.
    pub parent: Option<usize>,
    /// Fixed transform from the parent's body frame to this joint's frame.
    pub origin: Iso,
    /// Unit joint axis in the joint frame.
    pub axis: [f64; 3],
    /// Revolute or prismatic.
    pub kind: JointKind,
    /// Added to `q` before the motion (rad or m).
    pub offset: f64,
    /// Mass (kg).
    pub mass: f64,
    /// Centre of mass in the body frame (m).
    pub com: [f64; 3],
    /// Inertia about the centre of mass, body axes, `[xx, xy, xz, yy, yz, zz]` (kg·m²).
    pub inertia: [f64; 6],
    /// Fixed transform from the body frame to the frame the user named for
    /// this link (the D-H frame i); reported by forward kinematics.
    pub frame: Iso,
    /// The joint's limits.
    pub limits: Limits,
}

/// The canonical kinematic tree: bodies in depth-first order, parents
/// before children, one moving joint each.
#[derive(Clone, Debug, PartialEq)]
pub struct MultiBody {
    /// Name.
    pub name: String,
    /// Gravity in the base frame (m/s²).
    pub gravity: [f64; 3],
    /// The bodies; `bodies[i].parent < Some(i)`.
    pub bodies: Vec<Body>,
    /// The tip frame for forward kinematics and the Jacobian: a body and a
    /// fixed transform from its body frame (the UR10's flange).
    pub tip: (usize, Iso),
}

impl MultiBody {
    /// Number of moving joints.
    pub fn dof(&self) -> usize {
        self.bodies.len()
    }
    /// The children of each body, in order.
    pub fn children(&self) -> Vec<Vec<usize>> {
        let mut c = vec![Vec::new(); self.bodies.len()];
        for (i, b) in self.bodies.iter().enumerate() {
            if let Some(p) = b.parent {
                c[p].push(i);
            }
        }
        c
    }
    /// `j` and its ancestors, root first.
    pub fn path_to(&self, j: usize) -> Vec<usize> {
        let mut path = vec![j];
        let mut k = j;
        while let Some(p) = self.bodies[k].parent {
            path.push(p);
            k = p;
        }
        path.reverse();
        path
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::rotate_inertia;

    #[test]
    fn principal_moments_of_known_tensor() {
        // Diagonal in a rotated frame: moments 1, 2, 3.
        let r = Iso::rot_z(0.4).then(&Iso::rot_x(-0.9)).rot;
        let i = rotate_inertia(&r, [1.0, 0.0, 0.0, 2.0, 0.0, 3.0]);
        let m = principal_moments(i);
        for (got, want) in m.iter().zip([1.0, 2.0, 3.0]) {
            assert!((got - want).abs() < 1e-12, "{m:?}");
        }
    }

    #[test]
    fn ur10_is_valid_and_modified_table_agrees() {
        let r = Robot::ur10();
        r.validate().unwrap();
        let mb = r.multibody().unwrap();
        assert_eq!(mb.dof(), 6);
        // Centre of mass in the joint frame equals the README's modified-D-H
        // vectors c'.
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
                assert!((b.com[k] - e[k]).abs() < 1e-15, "{}: {:?}", b.name, b.com);
            }
        }
    }
}
