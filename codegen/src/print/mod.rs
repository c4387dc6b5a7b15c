//! Stage 4 of the pipeline: printers. A printer turns the plain-data
//! [`crate::schedule::Schedule`]s of stage 3 into the source of one
//! language. It knows no robots (a schedule carries its function's name,
//! arguments, output shape and doc), and the schedule knows no syntax, so
//! printers for other targets are siblings of [`rust`].
//!
//! - [`rust`]: a flat, branch-free Rust module built with `quote!`, and
//!   stage 5, [`rust::format`], which formats it with `prettyplease`
//!   (the statements that fit on a line are written as text, past it).
//! - [`c`]: the same functions as C99, a header and a source.
//! - [`nalgebra`]: the Rust module's optional `na` wrappers over nalgebra types.

pub mod atan2_sqrt;
pub mod c;
pub mod nalgebra;
pub mod rust;
pub mod trig;

/// The floating-point type of a generated module (Rust) or of a set of
/// functions (C: `double`, and `float` suffixed `_f32`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Precision {
    /// `f64` (`double`).
    F64,
    /// `f32` (`float`), for single-precision FPUs.
    F32,
}

impl Precision {
    /// How many values of this type an SSE register holds.
    pub(crate) fn sse_lanes(self) -> usize {
        match self {
            Precision::F64 => 2,
            Precision::F32 => 4,
        }
    }
}

/// Precedence of a printed expression, for minimal parentheses: the Rust
/// and the C printers parenthesise alike.
#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Prec {
    Sum = 1,
    Product = 2,
    Unary = 3,
    Atom = 4,
}

/// One moving joint as a module's constants describe it, in the order of
/// every joint vector.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointConstants<'a> {
    /// The joint's name.
    pub name: &'a str,
    /// Position limits `[lower, upper]` (rad; m for prismatic joints), infinite where none is given.
    pub position: [f64; 2],
    /// Velocity limit, max |q̇| (rad/s; m/s), infinite where none is given.
    pub velocity: f64,
    /// Torque limit, max |τ| (N·m; N), infinite where none is given.
    pub torque: f64,
    /// Whether the joint is revolute (rad) rather than prismatic (m).
    pub revolute: bool,
}

/// What a module says of its inverse kinematics ([`crate::ik::classify()`]).
#[derive(Clone, Debug, PartialEq)]
pub struct IkConstants {
    /// The family's short name (`IK_FAMILY`): `"three_parallel"`, …, `"numeric"`.
    pub family: &'static str,
    /// One line: the family, the axes that make it, how it is solved.
    pub summary: String,
    /// What each slot of a closed form holds.
    pub slots: String,
}

/// What a module's constants describe: the joints, and the inertial
/// parameters ([`crate::parameters`]).
#[derive(Clone, Debug, PartialEq)]
pub struct ModelConstants<'a> {
    /// Every moving joint, in order.
    pub joints: Vec<JointConstants<'a>>,
    /// The standard parameters, ten per body (`PARAMETERS`).
    pub parameters: Vec<f64>,
    /// The base parameters of the model (`BASE_PARAMETERS`).
    pub base_parameters: Vec<f64>,
    /// What each base parameter stands for (`BASE_PARAMETER_NAMES`).
    pub base_names: Vec<String>,
    /// The inverse kinematics, if the module has it.
    pub ik: Option<IkConstants>,
    /// The links of the frame functions, in order (`FRAME_NAMES`; no
    /// constant when empty).
    pub frames: Vec<&'a str>,
    /// Whether the robot has a floating base (`NQ`, `NV`, `NU` are then
    /// `7 + N`, `6 + N`, `N`; [`crate::multibody::Root`]).
    pub floating_base: bool,
    /// The links of `contact_dynamics`' point contacts, in order
    /// (`CONTACT_NAMES`; no constant when empty).
    pub contacts: Vec<&'a str>,
    /// The contacts' Baumgarte velocity gain `K_d` (1/s, `BAUMGARTE_KD`).
    pub baumgarte_kd: f64,
}
