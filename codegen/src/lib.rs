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
//! 5. **format** ([`print::rust::format`]): format with `prettyplease`.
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
//! floating joints are not supported``; `.unwrap()` or `expect` would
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
pub mod description;
mod diagnostics;
pub mod differentiate;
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

pub use description::{Description, DescriptionError, JointSpec, Options, Placement, Problem};
pub use inertia::{Link, LinkError, SpatialInertia};
pub use joint::{JointModel, MotionSubspace};
pub use load::{LoadError, Warning};
pub use model::{Convention, DhParams, Fault, Friction, Joint, JointKind, LimitError, Limits, ModelError, Robot};
pub use multibody::{Body, MultiBody};
pub use print::c::CMath;
pub use print::rust::{MathBackend, Precision};
pub use scalar::Scalar;
pub use sym::OpCount;
pub use trace::Function;
pub use write::{write_atomic, write_if_changed};

use std::path::{Path, PathBuf};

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
}

impl std::fmt::Debug for Error {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        std::fmt::Display::fmt(self, f)
    }
}

/// The language [`Config`] prints.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Lang {
    /// One Rust module ([`print::rust`]).
    #[default]
    Rust,
    /// C99: a header `NAME.h` and a source `NAME.c` ([`print::c`]).
    C,
}

/// The result of a generation: the formatted file(s) and what they cost.
#[derive(Debug)]
pub struct Generated {
    /// The source, marked `@generated`: the Rust module, or for [`Lang::C`] `NAME.c`.
    pub code: String,
    /// For [`Lang::C`], the header `NAME.h` that [`Generated::code`] includes.
    pub header: Option<String>,
    /// The identifier every C function, type and constant starts with (`ur10`):
    /// the [`Config::module`] name if set, else the robot's name, made a C
    /// identifier by [`print::c::identifier`]. Also the stem of the C file names.
    pub name: String,
    /// The operation count of each generated function, in emission order.
    pub op_counts: Vec<(Function, OpCount)>,
    /// Degrees of freedom of the generated functions.
    pub dof: usize,
}

#[derive(Clone, Debug)]
enum Source {
    Robot(Robot),
    Description(Description),
    File(PathBuf),
}

/// What to generate, in the style of `prost-build`'s `Config`: build it,
/// adjust it, then call [`Config::generate`] or [`Config::write_to_out_dir`].
///
/// ```no_run
/// // build.rs
/// fn main() {
///     let result = kanegen_codegen::Config::from_file("robots/arm.urdf")
///         .tip("tool0")
///         .lock("gripper_finger_joint", 0.0)
///         .write_to_out_dir("arm.rs");
///     if let Err(e) = result {
///         println!("cargo:warning={e}"); // `robots/arm.urdf:12: joint `j2`: …`
///         std::process::exit(1);
///     }
/// }
/// ```
#[derive(Clone, Debug)]
pub struct Config {
    source: Source,
    options: Options,
    functions: Vec<Function>,
    f32: bool,
    x4: bool,
    math: MathBackend,
    module: Option<String>,
    lang: Lang,
    nalgebra: bool,
    parameters: Option<Vec<f64>>,
    friction: Option<Vec<Friction>>,
    checks: diagnostics::Checks,
}

impl Config {
    /// Every default function ([`Function::ALL`]) in `f64` and `f32`, with kanegen's own
    /// branch-free `sin_cos` ([`MathBackend::Poly`]): the module needs no dependency and no feature.
    pub fn new(robot: Robot) -> Self {
        Self::with_source(Source::Robot(robot))
    }

    /// A robot from a `.toml` (kanegen's format) or `.urdf` file.
    pub fn from_file(path: impl Into<PathBuf>) -> Self {
        Self::with_source(Source::File(path.into()))
    }

    /// A robot from a [`Description`] built in code.
    pub fn from_description(description: Description) -> Self {
        Self::with_source(Source::Description(description))
    }

    fn with_source(source: Source) -> Self {
        Config {
            source,
            options: Options::default(),
            functions: Function::ALL.to_vec(),
            f32: true,
            x4: true,
            math: MathBackend::Poly,
            module: None,
            lang: Lang::Rust,
            nalgebra: false,
            parameters: None,
            friction: None,
            checks: diagnostics::Checks::default(),
        }
    }

    /// Generate from these standard inertial parameters instead of the
    /// description's: ten per moving body ([`parameters`], e.g.
    /// [`parameters::base::BaseParameters::standard_of`] of identified base
    /// parameters). They need not be a rigid body's; every dynamics
    /// function is linear in them. A vector of the wrong length is an error
    /// of [`Config::generate`].
    pub fn parameters(&mut self, pi: Vec<f64>) -> &mut Self {
        self.parameters = Some(pi);
        self
    }

    /// Generate with this friction, one per moving joint in order, instead
    /// of the description's (identified friction).
    pub fn friction(&mut self, friction: Vec<Friction>) -> &mut Self {
        self.friction = Some(friction);
        self
    }

    /// The link whose frame forward kinematics and the Jacobian report
    /// (required when the tree has more than one moving leaf).
    pub fn tip(&mut self, link: &str) -> &mut Self {
        self.options.tip = Some(link.to_string());
        self
    }

    /// Turns `joint` into a fixed joint at `position` (rad or m).
    pub fn lock(&mut self, joint: &str, position: f64) -> &mut Self {
        self.options.lock.push((joint.to_string(), position));
        self
    }

    /// Generate only these functions (in this order; a function named
    /// twice is generated once, where it first appears).
    pub fn functions(&mut self, functions: &[Function]) -> &mut Self {
        self.functions.clear();
        for f in functions {
            if !self.functions.contains(f) {
                self.functions.push(*f);
            }
        }
        self
    }

    /// Also emit `pub mod f32` with the same functions in single precision.
    pub fn f32(&mut self, on: bool) -> &mut Self {
        self.f32 = on;
        self
    }

    /// Also emit `pub mod x4` with the batch functions (on by default):
    /// those of [`Function::batch`] for four states at once.
    pub fn x4(&mut self, on: bool) -> &mut Self {
        self.x4 = on;
        self
    }

    /// How the generated code computes `sin` and `cos`.
    pub fn math(&mut self, math: MathBackend) -> &mut Self {
        self.math = math;
        self
    }

    /// Wrap everything in `pub mod NAME { … }`.
    pub fn module(&mut self, name: &str) -> &mut Self {
        self.module = Some(name.to_string());
        self
    }

    /// The language to print: Rust (the default) or C99 ([`Lang::C`]: a
    /// header and a source; the default [`MathBackend::Poly`] is the same
    /// polynomial `sin_cos` in C, and `Libm`, `Std` and `StdFeature` all mean
    /// `<math.h>`'s `sin`/`cos`).
    pub fn lang(&mut self, lang: Lang) -> &mut Self {
        self.lang = lang;
        self
    }

    /// Also emit `#[cfg(feature = "nalgebra")] pub mod na` (and `na::f32`):
    /// the same functions over nalgebra's `SVector`, `SMatrix` and
    /// `IsometryMatrix3`, bit for bit ([`print::nalgebra`]). The including
    /// crate declares the feature: `nalgebra = ["dep:nalgebra"]`, with an
    /// optional dependency on nalgebra 0.35.
    pub fn nalgebra(&mut self, on: bool) -> &mut Self {
        self.nalgebra = on;
        self
    }

    /// The robot file, if the robot comes from one.
    pub fn file(&self) -> Option<&Path> {
        match &self.source {
            Source::File(p) => Some(p),
            _ => None,
        }
    }

    /// The canonical tree of the configured robot: the description is
    /// loaded, validated and lowered ([`Description::multibody`], the one
    /// path from any description to a [`MultiBody`]), then checked
    /// ([`check::invertible_mass_matrix`] when a requested function divides
    /// by the mass matrix: forward dynamics, its derivatives, `M⁻¹`).
    /// Errors about a file name its line.
    pub fn multibody(&self) -> Result<MultiBody, Error> {
        let description = match &self.source {
            Source::Robot(r) => {
                r.validate()?;
                Description::from(r)
            }
            Source::Description(d) => d.clone(),
            Source::File(path) => {
                let loaded = self.load_file(path)?;
                return self.lower_and_check(&loaded.description).map_err(|e| loaded.locate(&e).into());
            }
        };
        Ok(self.lower_and_check(&description)?)
    }

    /// The lowering and check stages.
    fn lower_and_check(&self, description: &Description) -> Result<MultiBody, DescriptionError> {
        let mut mb = description.multibody(&self.options)?;
        if let Some(pi) = &self.parameters {
            if let Some(k) = pi.iter().position(|p| !p.is_finite()) {
                let names = parameters::parameter_names(&mb);
                let name = names.get(k).map_or("beyond the robot's", String::as_str);
                return Err(description::invalid(
                    "parameters",
                    format!("parameter {k} (`{name}`) is not finite ({})", pi[k]),
                ));
            }
            mb = mb.with_parameters(pi).ok_or_else(|| {
                description::invalid(
                    "parameters",
                    format!(
                        "{} inertial parameters given, but the robot has {} moving bodies ({} parameters)",
                        pi.len(),
                        mb.dof(),
                        10 * mb.dof()
                    ),
                )
            })?;
        }
        if let Some(friction) = &self.friction {
            if friction.len() != mb.dof() {
                return Err(description::invalid(
                    "friction",
                    format!("{} joints' friction given, but the robot has {} moving joints", friction.len(), mb.dof()),
                ));
            }
            for (b, f) in mb.bodies.iter_mut().zip(friction) {
                if !(f.viscous.is_finite() && f.coulomb.is_finite()) {
                    return Err(description::invalid(
                        format!("joint `{}`", b.name),
                        format!("friction {f:?} is not finite"),
                    ));
                }
                // The rule of the descriptions: friction only takes energy out.
                if model::check_drive(f, 0.0).is_err() {
                    return Err(description::invalid(
                        format!("joint `{}`", b.name),
                        format!("friction must be ≥ 0, got viscous {} and coulomb {}", f.viscous, f.coulomb),
                    ));
                }
                b.friction = *f;
            }
        }
        if self.functions.iter().any(|f| f.inverts_mass_matrix()) {
            check::invertible_mass_matrix(&mb)?;
        }
        Ok(self.without_friction(mb))
    }

    /// Traces every requested function of the robot (stages 1 and 2).
    pub fn trace(&self) -> Result<Vec<trace::Traced>, Error> {
        Ok(trace::trace_all(&self.multibody()?, &self.functions))
    }

    /// Runs the pipeline — trace, simplify (on insertion), schedule, print,
    /// format — and returns the module (for [`Lang::C`], `NAME.c` including `NAME.h`).
    pub fn generate(&self) -> Result<Generated, Error> {
        self.generate_with_stem(None)
    }

    /// [`Config::generate`], the C source including `{stem}.h` (`NAME.h` when `None`).
    fn generate_with_stem(&self, stem: Option<&str>) -> Result<Generated, Error> {
        let mb = self.multibody()?;
        let traced = trace::trace_all(&mb, &self.functions); // 1, 2: trace, simplify
        let schedules = self.scheduled(&traced)?; // 3: schedule (and the f32 range)
        let op_counts: Vec<(Function, OpCount)> = schedules.iter().map(|s| (s.traced.function, s.ops)).collect();
        let name = print::c::identifier(self.module.as_deref().unwrap_or(&mb.name));
        let (code, header) = match self.lang {
            Lang::Rust => {
                let layout = print::rust::Layout {
                    f32: self.f32,
                    math: &self.math,
                    x4: self.x4,
                    module: self.module.as_deref(),
                    nalgebra: self.nalgebra,
                };
                let tokens = print::rust::module(&mb.name, &constants(&mb), &schedules, layout)?; // 4: print
                let body = print::rust::format(tokens)?; // 5: format
                (print::rust::header(&mb.name, &op_counts) + &body, None)
            }
            Lang::C => {
                let header_file = format!("{}.h", stem.unwrap_or(&name));
                let layout =
                    print::c::CLayout { prefix: &name, header_file: &header_file, f32: self.f32, math: self.c_math() };
                let files = print::c::files(&mb.name, &constants(&mb), &schedules, layout); // 4: print
                (files.source, Some(files.header))
            }
        };
        Ok(Generated { code, header, name, op_counts, dof: mb.dof() })
    }

    /// The C math backend [`Config::math`] asks for.
    fn c_math(&self) -> CMath {
        match self.math {
            MathBackend::Poly => CMath::Poly,
            MathBackend::Libm | MathBackend::Std | MathBackend::StdFeature(_) => CMath::Libm,
        }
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

/// What the module's constants say of each joint: its name and limits.
fn constants(mb: &MultiBody) -> print::ModelConstants<'_> {
    let joints = mb
        .bodies
        .iter()
        .map(|b| print::JointConstants {
            name: &b.name,
            position: b.limits.position.unwrap_or([f64::NEG_INFINITY, f64::INFINITY]),
            velocity: b.limits.velocity.unwrap_or(f64::INFINITY),
            torque: b.limits.torque.unwrap_or(f64::INFINITY),
        })
        .collect();
    let parameters = parameters::standard_parameters(mb);
    let base = parameters::base::BaseParameters::of(mb);
    let base_parameters = base.of_parameters(&parameters);
    print::ModelConstants { joints, parameters, base_parameters, base_names: base.names }
}
