//! # kanegen-codegen
//!
//! Turns a robot arm's description into flat, branch-free Rust for its
//! kinematics and dynamics. The pipeline, one module a stage, composed by
//! [`Config::generate`]:
//!
//! 1. **trace** ([`trace`]): run a recursion of [`algo`] (forward
//!    kinematics, the Jacobian, Newton–Euler, Kane, CRBA, LDLᵀ) over
//!    symbols [`sym::Sym`], one row of [`trace::SPECS`] per function;
//! 2. **simplify** ([`sym`]): simplify and hash-cons every node as it is
//!    inserted (so this stage runs inside stage 1);
//! 3. **schedule** ([`schedule`]): use counts, dead-code elimination,
//!    `sin`/`cos` pairs, the order and names of the bindings, the helpers
//!    needed — plain data, no syntax;
//! 4. **print** ([`print`](mod@print)): print the schedules as a Rust module with
//!    `quote!` ([`print::rust`], optionally with nalgebra wrappers,
//!    [`print::nalgebra`]), or as a C99 header and source ([`print::c`],
//!    [`Config::lang`]), plus the `@generated` header;
//! 5. **format** ([`print::rust::format`]): format with `prettyplease`,
//!    the statements that fit on a line written as text past it.
//!
//! The same [`algo`] functions run over `f64` are the recursive reference
//! implementation the generated code is tested against.
//!
//! ```
//! use kanegen_codegen::{Config, Robot};
//! let generated = Config::new(Robot::ur10()).generate().unwrap();
//! assert!(generated.code.contains("pub fn torques"));
//! ```
//!
//! # In a build script
//!
//! The usual workflow: the robot file sits in your crate, `build.rs`
//! generates the module into `OUT_DIR` (rewriting it only when it changes,
//! and telling Cargo to rerun when the robot file changes), and your crate
//! includes it. In `Cargo.toml`, `kanegen-codegen` is a build-dependency
//! (the generated code itself depends on nothing of kanegen's):
//!
//! ```toml
//! [build-dependencies]
//! kanegen-codegen = { path = "../kanegen/codegen" }
//! ```
//!
//! `build.rs` — print a failure with `{}` (Display), which names the file,
//! the line, the element and the reason, e.g. ``arm.urdf:10: joint `j1`:
//! spherical joints are not supported``; `.unwrap()` or `expect` would
//! print the error's `Debug` form instead:
//!
//! ```no_run
//! fn main() {
//!     let result = kanegen_codegen::Config::from_file("arm.urdf")
//!         .tip("tool0") // needed only when the tree has several moving leaves
//!         .lock("gripper_joint", 0.0) // a joint turned into a fixed one
//!         .write_to_out_dir("arm.rs");
//!     if let Err(e) = result {
//!         // Cargo shows it as `warning: my-crate@0.1.0: arm.urdf:10: …`.
//!         println!("cargo:warning={e}");
//!         std::process::exit(1);
//!     }
//! }
//! ```
//!
//! `src/lib.rs`: `mod arm { include!(concat!(env!("OUT_DIR"), "/arm.rs")); }`;
//! then `arm::torques(&q, &qd, &qdd)`, `arm::DOF`, `arm::JOINT_NAMES`,
//! `arm::POSITION_LIMITS` and the rest, each documented in the generated
//! code. [`Config`] also chooses the functions ([`Config::functions`]), the
//! `f32` module ([`Config::f32`]), how `sin`/`cos` are computed
//! ([`Config::math`], [`MathBackend`]) and a wrapping module
//! ([`Config::module`]); [`compile_file`] is the one-call shortcut.
//!
//! # The TOML format
//!
//! Besides URDF ([`load::parse_urdf`]), kanegen reads its own TOML
//! ([`load::parse_toml`]): a robot `name`, optional `gravity` (m/s² in the
//! base frame; default `[0, 0, -9.81]`) and `base` link name (default
//! `"base"`), and one `[[joint]]` table per joint, in order:
//!
//! | key | meaning |
//! |---|---|
//! | `name`, `type` | the joint's name; `revolute`, `continuous` (revolute without position limits), `prismatic` or `fixed` |
//! | `parent` | the parent link's name; default: the previous joint's link (the base for the first joint) |
//! | `dh = { convention, a, alpha, d, theta }` | D-H parameters, `standard` or `modified` (Craig's); the joint moves about (along) z, and `theta` (`d`) is its offset |
//! | `origin = { xyz, rpy }`, `axis` | or URDF-style: the joint frame in the parent link's frame (m, rad) and the axis in it (default z) |
//! | `offset` | added to the joint variable (rad or m) |
//! | `limits = { position = [lo, hi], velocity, torque }` | optional; rad, rad/s, N·m (m, m/s, N for prismatic joints) |
//! | `link = { name, mass, com, inertia }` | the child link: name (default: the joint's), kg, centre of mass in the link frame (m), inertia about the centre of mass `[Ixx, Ixy, Ixz, Iyy, Iyz, Izz]` (kg·m²); omitted: a massless frame |
//! | `friction = { viscous, coulomb }` | optional joint friction `F_v` (N·m·s/rad; N·s/m for prismatic joints) and `F_c` (N·m; N), default 0: the torque gains `F_v q̇ + F_c sign(q̇)`, with `sign(0) = 0` |
//! | `armature` | optional reflected rotor inertia `I_a` (kg·m²; kg for prismatic joints), default 0: the torque gains `I_a q̈`, and `M_ii` gains `I_a` |
//!
//! Angles are numbers (rad) or multiples of π as strings (`"pi/2"`,
//! `"-3*pi/4"`); unknown keys are errors. Friction and armature must be
//! finite and ≥ 0; they are ignored on fixed joints and dropped with a
//! locked joint's motion ([`algo::joint_terms`] has the equations). A two-joint planar arm, loaded
//! and generated:
//!
//! ```
//! let toml = r#"
//! name = "planar2"
//!
//! [[joint]]
//! name = "shoulder"
//! type = "revolute"
//! dh = { convention = "standard", a = 0.5, alpha = 0.0, d = 0.0, theta = 0.0 }
//! limits = { position = ["-pi", "pi"], velocity = 2.0, torque = 50.0 }
//! link = { mass = 2.0, com = [-0.25, 0.0, 0.0], inertia = [0.001, 0.0, 0.0, 0.04, 0.0, 0.04] }
//!
//! [[joint]]
//! name = "elbow"
//! type = "revolute"
//! dh = { convention = "standard", a = 0.4, alpha = 0.0, d = 0.0, theta = 0.0 }
//! link = { mass = 1.0, com = [-0.2, 0.0, 0.0], inertia = [0.001, 0.0, 0.0, 0.013, 0.0, 0.013] }
//! "#;
//! let description = kanegen_codegen::load::parse_toml(toml, "planar2.toml".as_ref()).unwrap();
//! let generated = kanegen_codegen::Config::from_description(description).generate().unwrap();
//! assert_eq!(generated.dof, 2);
//! assert!(generated.code.contains("pub const DOF: usize = 2;"));
//! // The elbow has no torque limit: an infinite one.
//! assert!(generated.code.contains("pub const TORQUE_LIMITS: [f64; 2] = [50.0, <f64>::INFINITY];"));
//! ```
#![forbid(unsafe_code)]
#![warn(missing_docs)]
// The build-script examples are whole `build.rs` files, `fn main` included.
#![allow(clippy::needless_doctest_main)]

pub mod algo;
pub mod check;
mod config;
pub mod description;
mod diagnostics;
pub mod differentiate;
pub mod ik;
pub mod inertia;
pub mod joint;
pub mod load;
pub mod lower;
pub mod math;
pub mod model;
pub mod multibody;
pub mod parameters;
pub mod print;
pub mod rng;
pub mod scalar;
pub mod schedule;
pub mod sym;
pub mod trace;
mod write;

pub use config::{Config, Generated, Lang};
pub use description::{Description, DescriptionError, JointSpec, Options, Placement, Problem};
pub use inertia::{Link, LinkError, SpatialInertia};
pub use joint::{JointModel, MotionSubspace};
pub use load::{LoadError, Warning};
pub use model::{Convention, DhParams, Fault, Friction, Joint, JointKind, LimitError, Limits, ModelError, Robot};
pub use multibody::{Body, MultiBody};
pub use print::c::CMath;
pub use print::rust::MathBackend;
pub use print::Precision;
pub use scalar::Scalar;
pub use sym::OpCount;
pub use trace::Function;
pub use write::{write_atomic, write_if_changed};

use std::path::PathBuf;

/// Why generation failed.
///
/// Its `Debug` form is its `Display` form (the file, line, element and
/// reason), so that a build script that calls `.unwrap()` or returns
/// `Result<(), Error>` from `main` still shows the message rather than a
/// dump of the fields; [the crate docs](crate#in-a-build-script) show the
/// recommended pattern.
#[derive(thiserror::Error)]
pub enum Error {
    /// The model is invalid.
    #[error(transparent)]
    Model(#[from] ModelError),
    /// The description is invalid, or fails a check.
    #[error(transparent)]
    Description(#[from] DescriptionError),
    /// A description file is invalid (names the file, line and element).
    #[error(transparent)]
    Load(#[from] LoadError),
    /// [`Config::snap_angles`] was given a tolerance it cannot use.
    #[error(transparent)]
    SnapTolerance(#[from] load::SnapToleranceError),
    /// The emitted tokens did not parse (a kanegen bug).
    #[error("generated code does not parse: {0}")]
    Syntax(#[from] syn::Error),
    /// Reading or writing a file failed.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// `OUT_DIR` is not set (not running inside a build script).
    #[error("OUT_DIR is not set: write_to_out_dir must run in a build script")]
    NoOutDir,
    /// [`Config::prefix`] is not a C identifier that C leaves to programs.
    #[error("C prefix `{prefix}`: {reason}; use ASCII letters, digits and `_`, starting with a letter")]
    Prefix {
        /// The prefix given.
        prefix: String,
        /// What is wrong with it.
        reason: String,
    },
}

impl std::fmt::Debug for Error {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        std::fmt::Display::fmt(self, f)
    }
}

/// The one-call shortcut for a build script: every default function, `f64`
/// and `f32`, written to `$OUT_DIR/file_name`.
pub fn compile(robot: Robot, file_name: &str) -> Result<PathBuf, Error> {
    Config::new(robot).write_to_out_dir(file_name)
}

/// The one-call shortcut for a robot file (`.toml` or `.urdf`): every
/// default function, `f64` and `f32`, written to `$OUT_DIR/file_name`, with
/// `cargo:rerun-if-changed` for the robot file.
pub fn compile_file(robot_file: impl Into<PathBuf>, file_name: &str) -> Result<PathBuf, Error> {
    Config::from_file(robot_file).write_to_out_dir(file_name)
}
