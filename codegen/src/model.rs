//! The robot model as users write it in code: a serial arm as a D-H table
//! ([`Robot`]), and the pieces every description shares — D-H parameters,
//! the joint kind, limits — with their validation. It is data: the
//! descriptions ([`crate::description`]) carry it, and [`crate::lower`]
//! turns them into the canonical [`crate::MultiBody`] the algorithms read.

pub use crate::inertia::Link;
use crate::inertia::LinkError;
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

/// How a joint moves: revolute (for a D-H joint the variable is θ),
/// prismatic (the variable is d), or not at all.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JointKind {
    /// Turns about its axis (z for D-H); `q` in rad, torque in N·m.
    Revolute,
    /// Slides along its axis (z for D-H); `q` in m, force in N.
    Prismatic,
    /// Does not move: merged into its parent link.
    Fixed,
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

/// A joint's friction, the torque `F_v q̇ + F_c sign(q̇)` it adds to the
/// rigid-body dynamics (`sign(0) = 0`: no Coulomb term at rest). Both
/// default to 0, and both must be ≥ 0.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Friction {
    /// Viscous friction `F_v` (N·m·s/rad; N·s/m for prismatic joints).
    pub viscous: f64,
    /// Coulomb friction `F_c` (N·m; N for prismatic joints).
    pub coulomb: f64,
}

impl Friction {
    /// Whether both coefficients are zero (a rigid joint).
    pub fn is_zero(&self) -> bool {
        self.viscous == 0.0 && self.coulomb == 0.0
    }
}

/// One joint of a serial D-H arm and the link it moves.
#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    /// Name, used in errors and in generated code.
    pub name: String,
    /// Revolute, prismatic or fixed.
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

/// What is wrong with a D-H robot, naming the joint and the field.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ModelError {
    /// The model has no joints.
    #[error("robot `{robot}` has no joints")]
    NoJoints {
        /// The robot's name.
        robot: String,
    },
    /// A gravity component is NaN or infinite.
    #[error("{field} is not finite ({value})")]
    Gravity {
        /// The field, e.g. `gravity[2]`.
        field: String,
        /// The offending value.
        value: f64,
    },
    /// A joint's numbers, link or limits are invalid.
    #[error("joint {index} (`{joint}`): {}", fault.describe())]
    Joint {
        /// Joint name.
        joint: String,
        /// Joint index, 1-based.
        index: usize,
        /// What is wrong.
        fault: Fault,
    },
}

/// What is wrong with one joint's numbers, link or limits: the verdict of
/// [`check_joint`], the one validator every description uses.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum Fault {
    /// A number is NaN or infinite.
    #[error("{field} is not finite ({value})")]
    NonFinite {
        /// The field, e.g. `link.inertia[3]` or `dh.a`.
        field: String,
        /// The offending value.
        value: f64,
    },
    /// The link's mass properties are physically impossible.
    #[error("{0}")]
    Link(LinkError),
    /// A limit is negative or its bounds are reversed.
    #[error("{0}")]
    Limit(LimitError),
    /// A length, mass, inertia or angle beyond kanegen's plausibility bounds
    /// for a robot ([`MAX_LENGTH`], [`MAX_MASS`], [`MAX_INERTIA`], [`MAX_ANGLE`]): a unit or
    /// typing mistake, and numbers whose dynamics overflow.
    #[error("{field} = {value:e} {unit} is beyond the plausibility bound of {bound:e} {unit}")]
    Implausible {
        /// The field, e.g. `link.mass` or `origin.xyz[2]`.
        field: String,
        /// The offending value.
        value: f64,
        /// The bound on its magnitude.
        bound: f64,
        /// The unit of both.
        unit: &'static str,
    },
    /// A friction coefficient or the armature is negative ([`check_drive`]).
    #[error("{field} must be ≥ 0, got {value}")]
    Negative {
        /// `friction.viscous`, `friction.coulomb` or `armature`.
        field: &'static str,
        /// The offending value.
        value: f64,
    },
}

impl Fault {
    /// The fault in a sentence about the joint (`link mass must be ≥ 0 kg, …`).
    pub fn describe(&self) -> String {
        match self {
            Fault::Link(e) => format!("link {e}"),
            other => other.to_string(),
        }
    }
}

/// The largest |length| kanegen accepts in a description (m): a joint
/// origin, a D-H `a` or `d`, a centre of mass. A kilometre is no arm; a
/// description in millimetres (1000 for 1 m) still passes, so check units.
pub const MAX_LENGTH: f64 = 1e3;
/// The largest link mass kanegen accepts (kg): a thousand tonnes.
pub const MAX_MASS: f64 = 1e6;
/// The largest |inertia| entry kanegen accepts (kg·m²): [`MAX_MASS`] at [`MAX_LENGTH`].
pub const MAX_INERTIA: f64 = MAX_MASS * MAX_LENGTH * MAX_LENGTH;
/// The largest |angle| kanegen accepts in a placement or offset (rad): an
/// `rpy`, a D-H `alpha` or `theta`. Angles in degrees pass (with a warning,
/// [`crate::load::DEGREES_THRESHOLD`]); 1e308 rad has lost every digit of its turn.
pub const MAX_ANGLE: f64 = 1e3;

/// The plausibility bound of a field of [`check_joint`]'s numbers and its unit.
fn bound_of(field: &str) -> Option<(f64, &'static str)> {
    let length = ["origin.xyz", "link.com", "transform"].iter().any(|p| field.starts_with(p));
    if field == "link.mass" {
        Some((MAX_MASS, "kg"))
    } else if field.starts_with("link.inertia") {
        Some((MAX_INERTIA, "kg·m²"))
    } else if length || field == "dh.a" || field == "dh.d" {
        Some((MAX_LENGTH, "m"))
    } else if field.starts_with("origin.rpy") || field == "dh.alpha" || field == "dh.theta" {
        Some((MAX_ANGLE, "rad"))
    } else if field == "offset" {
        Some((MAX_ANGLE.min(MAX_LENGTH), "rad or m"))
    } else {
        None
    }
}

/// The one validator of a joint of any description: every number finite
/// and lengths, masses, inertias and angles within the plausibility bounds
/// ([`MAX_LENGTH`], [`MAX_MASS`], [`MAX_INERTIA`], [`MAX_ANGLE`]), the link's mass
/// properties possible ([`Link::check`]), the limits consistent and finite
/// ([`Limits::check`]).
pub fn check_joint(numbers: Vec<(String, f64)>, link: &Link, limits: &Limits) -> Result<(), Fault> {
    let implausible = numbers.iter().find_map(|(field, value)| {
        let (bound, unit) = bound_of(field)?;
        (value.abs() > bound).then(|| Fault::Implausible { field: field.clone(), value: *value, bound, unit })
    });
    if let Some((field, value)) = first_non_finite(numbers) {
        return Err(Fault::NonFinite { field, value });
    }
    link.check().map_err(Fault::Link)?;
    if let Some(fault) = implausible {
        return Err(fault);
    }
    limits.check().map_err(Fault::Limit)
}

/// Checks a joint's friction and armature (the reflected rotor inertia,
/// kg·m² or kg): each must be ≥ 0 (NaN is not). Non-finite values are
/// caught before, with the joint's other numbers ([`check_joint`]).
pub fn check_drive(friction: &Friction, armature: f64) -> Result<(), Fault> {
    for (field, value) in
        [("friction.viscous", friction.viscous), ("friction.coulomb", friction.coulomb), ("armature", armature)]
    {
        if value.is_nan() || value < 0.0 {
            return Err(Fault::Negative { field, value });
        }
    }
    Ok(())
}

/// A limit that is negative or has its bounds reversed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{field} limit is invalid: {why}")]
pub struct LimitError {
    /// `position`, `velocity` or `torque`.
    pub field: &'static str,
    /// What is wrong.
    pub why: String,
}

/// The first number that is not finite, with its field name.
pub(crate) fn first_non_finite(numbers: Vec<(String, f64)>) -> Option<(String, f64)> {
    numbers.into_iter().find(|(_, v)| !v.is_finite())
}

/// The gravity vector's components with their field names.
pub(crate) fn gravity_numbers(gravity: [f64; 3]) -> Vec<(String, f64)> {
    gravity.iter().enumerate().map(|(k, g)| (format!("gravity[{k}]"), *g)).collect()
}

impl Robot {
    /// A validated robot: the same checks as [`Robot::validate`].
    pub fn new(name: impl Into<String>, gravity: [f64; 3], joints: Vec<Joint>) -> Result<Robot, ModelError> {
        let robot = Robot { name: name.into(), gravity, joints };
        robot.validate()?;
        Ok(robot)
    }

    /// The UR10 (CB3) exactly as `docs/ur10-model.md` gives it: UR's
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

    /// Checks the model: at least one joint, gravity finite, and every
    /// joint by [`check_joint`] (numbers finite; mass ≥ 0, inertia positive
    /// semi-definite and obeying the triangle inequality; limits
    /// non-negative with `lower ≤ upper`).
    pub fn validate(&self) -> Result<(), ModelError> {
        if self.joints.is_empty() {
            return Err(ModelError::NoJoints { robot: self.name.clone() });
        }
        if let Some((field, value)) = first_non_finite(gravity_numbers(self.gravity)) {
            return Err(ModelError::Gravity { field, value });
        }
        for (i, j) in self.joints.iter().enumerate() {
            j.validate(i + 1)?;
        }
        Ok(())
    }
}

impl DhParams {
    /// The four numbers with their field names (`dh.a`, …).
    pub(crate) fn numbers(&self) -> Vec<(String, f64)> {
        vec![
            ("dh.a".into(), self.a),
            ("dh.alpha".into(), self.alpha),
            ("dh.d".into(), self.d),
            ("dh.theta".into(), self.theta),
        ]
    }

    /// The joint's placement as `(pre, offset, post)`: the link's D-H frame
    /// relative to the previous link's D-H frame is
    /// `pre · X_J(q + offset) · post`, where the joint's motion `X_J` is
    /// `Rot_z` (revolute) or `Trans_z` (prismatic); a fixed joint is placed as
    /// a revolute one at `q = 0`. Everything that commutes with the motion
    /// goes into `pre`, so the body frame `pre · X_J` is Craig's frame i (at
    /// joint i).
    pub fn placement(&self, kind: JointKind) -> (Iso, f64, Iso) {
        let DhParams { convention, a, alpha, d, theta } = *self;
        match (convention, kind) {
            // Rot_z(θ) and Trans_z(d) commute: d goes before the motion.
            (Convention::Standard, JointKind::Revolute | JointKind::Fixed) => {
                (Iso::translation([0.0, 0.0, d]), theta, Iso::translation([a, 0.0, 0.0]).then(&Iso::rot_x(alpha)))
            }
            (Convention::Standard, JointKind::Prismatic) => {
                (Iso::rot_z(theta), d, Iso::translation([a, 0.0, 0.0]).then(&Iso::rot_x(alpha)))
            }
            (Convention::Modified, JointKind::Revolute | JointKind::Fixed) => (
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
        let mut numbers = self.dh.numbers();
        numbers.extend(self.link.numbers());
        check_joint(numbers, &self.link, &self.limits).map_err(|fault| ModelError::Joint {
            joint: self.name.clone(),
            index,
            fault,
        })
    }
}

impl Limits {
    /// Checks the limits: each finite (an absent limit is `None`),
    /// `lower ≤ upper`, velocity and torque ≥ 0.
    pub fn check(&self) -> Result<(), LimitError> {
        let bad = |field, why: String| LimitError { field, why };
        let values = self.position.into_iter().flatten().map(|v| ("position", v));
        let values = values.chain(self.velocity.map(|v| ("velocity", v))).chain(self.torque.map(|v| ("torque", v)));
        for (field, v) in values {
            if !v.is_finite() {
                return Err(bad(field, format!("{v} is not finite (leave the limit out for none)")));
            }
        }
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
