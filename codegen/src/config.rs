//! The [`Config`] builder: what to generate (the robot, the functions, the
//! precisions, the language and its names), and the pipeline it runs,
//! stage by stage ([the crate docs](crate)), into a [`Generated`].

use crate::description::{self, Description, DescriptionError, Options};
use crate::model::{self, Friction, Robot};
use crate::multibody::MultiBody;
use crate::print::c::CMath;
use crate::print::rust::MathBackend;
use crate::sym::OpCount;
use crate::trace::{self, Function};
use crate::{check, parameters, print, Error};
use std::path::{Path, PathBuf};

mod constants;
mod contacts;
mod floating;
use constants::constants;
mod select;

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
    /// the [`Config::prefix`] if set, else the [`Config::module`] name if
    /// set, else the robot's name, made a C identifier by
    /// [`print::c::identifier`]. Also the stem of the file names.
    pub name: String,
    /// The operation count of each generated function, in emission order.
    pub op_counts: Vec<(Function, OpCount)>,
    /// Degrees of freedom of the generated functions.
    pub dof: usize,
    /// The inverse kinematics kanegen found (the family and how it is
    /// solved, one line for stderr), if the module has it.
    pub inverse_kinematics: Option<String>,
    /// Why default functions the robot cannot have were left out (one line
    /// for stderr), if any were: the undamped task-space functions of an arm
    /// whose tip Jacobian does not have rank 6.
    pub left_out: Option<String>,
}

#[derive(Clone, Debug)]
enum Source {
    Robot(Robot),
    Description(Description),
    File(PathBuf),
}

/// What to generate: build it, adjust it, then call [`Config::generate`] or
/// [`Config::write_to_out_dir`]. Each setter takes the `Config` by value
/// and returns it changed, as `bindgen::Builder`'s do, so a `Config` can
/// be chained in one expression or kept in a variable and adjusted step by
/// step (a setter's result must be used: `#[must_use]`).
///
/// Chained, in a build script:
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
///
/// Kept in a variable, and adjusted where a choice is made:
///
/// ```no_run
/// // build.rs
/// fn main() {
///     let c = kanegen_codegen::Config::from_file("robots/arm.urdf").tip("tool0");
///     let c = if std::env::var_os("CARGO_FEATURE_NALGEBRA").is_some() { c.nalgebra(true) } else { c };
///     if let Err(e) = c.write_to_out_dir("arm.rs") {
///         println!("cargo:warning={e}");
///         std::process::exit(1);
///     }
/// }
/// ```
///
/// Both give the same code:
///
/// ```
/// use kanegen_codegen::{Config, Function, Robot};
/// let chained = Config::new(Robot::ur10()).functions(&[Function::Gravity]).f32(false).generate().unwrap();
///
/// let mut config = Config::new(Robot::ur10());
/// for f in [Function::Gravity] {
///     config = config.functions(&[f]);
/// }
/// let config = config.f32(false);
/// let stored = config.generate().unwrap();
/// assert_eq!(stored.code, chained.code);
/// assert!(stored.code.contains("pub fn gravity(") && !stored.code.contains("pub mod f32"));
/// ```
///
/// A setter's result left unused is a warning (here denied), since the
/// `Config` it was called on has moved into it:
///
/// ```compile_fail
/// #![deny(unused_must_use)]
/// let config = kanegen_codegen::Config::new(kanegen_codegen::Robot::ur10());
/// config.f32(false);
/// ```
#[derive(Clone, Debug)]
pub struct Config {
    source: Source,
    pub(crate) options: Options,
    functions: Vec<Function>,
    pub(crate) f32: bool,
    x4: bool,
    x8: bool,
    math: MathBackend,
    pub(crate) fma: bool,
    module: Option<String>,
    prefix: Option<String>,
    ascii: bool,
    lang: Lang,
    nalgebra: bool,
    parameters: Option<Vec<f64>>,
    pub(crate) friction: Option<Vec<Friction>>,
    pub(crate) checks: crate::diagnostics::Checks,
    inverse_kinematics: bool,
    /// Whether [`Config::functions`] named the functions (so that one the
    /// robot cannot have is an error rather than left out).
    named: bool,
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
            x8: false,
            math: MathBackend::Poly,
            fma: false,
            module: None,
            prefix: None,
            ascii: true,
            lang: Lang::Rust,
            nalgebra: false,
            parameters: None,
            friction: None,
            checks: crate::diagnostics::Checks::default(),
            inverse_kinematics: true,
            named: false,
        }
    }

    /// Inverse kinematics (on by default): `inverse_kinematics_near` for
    /// every arm whose module has `forward_kinematics` and `jacobian`, and
    /// `inverse_kinematics` (every solution) for the arms of a closed-form
    /// family ([`crate::ik::classify()`]).
    #[must_use = "the changed Config is returned, not kept in place"]
    pub fn inverse_kinematics(mut self, on: bool) -> Self {
        self.inverse_kinematics = on;
        self
    }

    /// Generate from these standard inertial parameters instead of the
    /// description's: ten per moving body ([`parameters`], e.g.
    /// [`parameters::base::BaseParameters::standard_of`] of identified base
    /// parameters). They need not be a rigid body's; every dynamics
    /// function is linear in them. A vector of the wrong length is an error
    /// of [`Config::generate`].
    #[must_use = "the changed Config is returned, not kept in place"]
    pub fn parameters(mut self, pi: Vec<f64>) -> Self {
        self.parameters = Some(pi);
        self
    }

    /// Generate with this friction, one per moving joint in order, instead
    /// of the description's (identified friction).
    #[must_use = "the changed Config is returned, not kept in place"]
    pub fn friction(mut self, friction: Vec<Friction>) -> Self {
        self.friction = Some(friction);
        self
    }

    /// The link whose frame forward kinematics and the Jacobian report
    /// (required when the tree has more than one moving leaf).
    #[must_use = "the changed Config is returned, not kept in place"]
    pub fn tip(mut self, link: &str) -> Self {
        self.options.tip = Some(link.to_string());
        self
    }

    /// The links whose frames `frame_placements`, `frame_jacobians` and
    /// `frame_jacobians_dot_v` report, in this order (K = `links.len()`):
    /// any link, on a moving body (a fixed child merged into its body keeps
    /// its fixed offset) or fixed to the base (a constant placement, zero
    /// Jacobian). With frames, the three functions are added to those
    /// generated, unless [`Config::functions`] names one of them (then only
    /// those named are). An empty list means no frames, as without this
    /// call; an empty name, a name given twice or one that names no link is
    /// an error of [`Config::generate`] naming it. The single
    /// [`Config::tip`] is unchanged.
    ///
    /// ```
    /// use kanegen_codegen::{Config, Function, Robot};
    /// let g = Config::new(Robot::ur10()).frames(&["elbow", "wrist3"]).generate().unwrap();
    /// assert!(g.code.contains("pub const FRAME_NAMES: [&str; 2] = [\"elbow\", \"wrist3\"];"));
    /// assert!(g.op_counts.iter().any(|(f, _)| *f == Function::FrameJacobians));
    /// ```
    #[must_use = "the changed Config is returned, not kept in place"]
    pub fn frames(mut self, links: &[&str]) -> Self {
        self.options.frames = links.iter().map(|l| l.to_string()).collect();
        self
    }

    /// Turns `joint` into a fixed joint at `position` (rad or m).
    #[must_use = "the changed Config is returned, not kept in place"]
    pub fn lock(mut self, joint: &str, position: f64) -> Self {
        self.options.lock.push((joint.to_string(), position));
        self
    }

    /// Generate only these functions (in this order; a function named
    /// twice is generated once, where it first appears).
    #[must_use = "the changed Config is returned, not kept in place"]
    pub fn functions(mut self, functions: &[Function]) -> Self {
        self.named = true;
        self.functions.clear();
        for f in functions {
            if !self.functions.contains(f) {
                self.functions.push(*f);
            }
        }
        self
    }

    /// Also emit `pub mod f32` with the same functions in single precision.
    #[must_use = "the changed Config is returned, not kept in place"]
    pub fn f32(mut self, on: bool) -> Self {
        self.f32 = on;
        self
    }

    /// Also emit `pub mod x4` with the batch functions (on by default):
    /// those of [`Function::batch`] for four states at once.
    #[must_use = "the changed Config is returned, not kept in place"]
    pub fn x4(mut self, on: bool) -> Self {
        self.x4 = on;
        self
    }

    /// Also emit `pub mod x8` inside `pub mod f32` (off by default; nothing
    /// without [`Config::f32`]): the batch functions of [`Function::batch`]
    /// for eight `f32` states at once, one AVX register's worth, each lane
    /// bit for bit the scalar `f32` function. For sampling-based MPC that
    /// can live with single precision.
    #[must_use = "the changed Config is returned, not kept in place"]
    pub fn x8(mut self, on: bool) -> Self {
        self.x8 = on;
        self
    }

    /// How the generated code computes `sin` and `cos`.
    #[must_use = "the changed Config is returned, not kept in place"]
    pub fn math(mut self, math: MathBackend) -> Self {
        self.math = math;
        self
    }

    /// Write each sum `a · b ± c` whose product is used once as one fused
    /// multiply–add, rounded once (off by default; the rule is
    /// [`crate::schedule::fused`]). On a target with FMA (`-C
    /// target-cpu=x86-64-v3` or `native` on x86-64, AArch64) it halves the
    /// instructions of those pairs; without, each is a slow software call.
    /// Results then differ from the default's in the last bits (rounded
    /// once where the default rounds twice), and are the same on every
    /// target. The Rust module calls `std`'s `mul_add` (with
    /// [`MathBackend::Libm`] or [`MathBackend::StdFeature`], `libm`'s `fma`
    /// without `std`), so with the default [`MathBackend::Poly`] it needs
    /// `std`; C calls `<math.h>`'s `fma` (link with `-lm`).
    #[must_use = "the changed Config is returned, not kept in place"]
    pub fn fused_multiply_add(mut self, on: bool) -> Self {
        self.fma = on;
        self
    }

    /// For [`Lang::C`]: the identifier prefix of every function, type and
    /// constant (`ur10_arm_torques`, `UR10_ARM_DOF`), of the header guard
    /// (`KANEGEN_UR10_ARM_H`) and the stem of the file names
    /// ([`Generated::name`]), instead of the [`Config::module`] name or
    /// the robot's. Two robots of one name (a UR10 from TOML and one from
    /// URDF) then link into one program. It must be a C identifier that
    /// the C standard does not reserve: ASCII letters, digits and `_`, not
    /// starting with a digit or `_` (else [`Config::generate`] fails with
    /// [`Error::Prefix`]). For [`Lang::Rust`] it names only the file that
    /// [`Config::write_to_dir`] writes (`NAME.rs`).
    #[must_use = "the changed Config is returned, not kept in place"]
    pub fn prefix(mut self, name: &str) -> Self {
        self.prefix = Some(name.to_string());
        self
    }

    /// For [`Lang::C`]: comments in ASCII only (on by default), the Rust
    /// docs' maths spelt out (`τ` → `tau`, `q̈` → `qdd`, `⁰T` → `^0T`,
    /// `kg·m²` → `kg m^2`; [`print::c::ascii`]), so the files are pure
    /// ASCII. Off, the comments keep the UTF-8 maths of the Rust docs. The
    /// Rust output's docs are always UTF-8.
    #[must_use = "the changed Config is returned, not kept in place"]
    pub fn ascii_comments(mut self, on: bool) -> Self {
        self.ascii = on;
        self
    }

    /// Wrap everything in `pub mod NAME { … }`.
    #[must_use = "the changed Config is returned, not kept in place"]
    pub fn module(mut self, name: &str) -> Self {
        self.module = Some(name.to_string());
        self
    }

    /// The language to print: Rust (the default) or C99 ([`Lang::C`]: a
    /// header and a source; the default [`MathBackend::Poly`] is the same
    /// polynomial `sin_cos` in C, and `Libm`, `Std` and `StdFeature` all mean
    /// `<math.h>`'s `sin`/`cos`).
    #[must_use = "the changed Config is returned, not kept in place"]
    pub fn lang(mut self, lang: Lang) -> Self {
        self.lang = lang;
        self
    }

    /// Also emit `#[cfg(feature = "nalgebra")] pub mod na` (and `na::f32`):
    /// the same functions over nalgebra's `SVector`, `SMatrix` and
    /// `IsometryMatrix3`, bit for bit ([`print::nalgebra`]). The including
    /// crate declares the feature: `nalgebra = ["dep:nalgebra"]`, with an
    /// optional dependency on nalgebra 0.35.
    #[must_use = "the changed Config is returned, not kept in place"]
    pub fn nalgebra(mut self, on: bool) -> Self {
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
        self.angles()?; // a bad tolerance is an error for any robot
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
        let mb = self.multibody()?;
        let (functions, _) = self.available(&mb, self.with_frames(&mb, self.functions.clone())?)?;
        Ok(trace::trace_all(&mb, &functions))
    }

    /// Runs the pipeline — trace, simplify (on insertion), schedule, print,
    /// format — and returns the module (for [`Lang::C`], `NAME.c` including `NAME.h`).
    pub fn generate(&self) -> Result<Generated, Error> {
        self.generate_with_stem(None)
    }

    /// [`Config::generate`], the C source including `{stem}.h` (`NAME.h` when `None`).
    pub(crate) fn generate_with_stem(&self, stem: Option<&str>) -> Result<Generated, Error> {
        self.generate_printed(stem, true)
    }

    /// [`Config::generate_with_stem`]; without `text_bodies`, every Rust
    /// statement goes through the formatter ([`print::rust::Layout::text_bodies`]).
    pub(crate) fn generate_printed(&self, stem: Option<&str>, text_bodies: bool) -> Result<Generated, Error> {
        let mb = self.multibody()?;
        let (functions, ik) = self.with_inverse_kinematics(&mb)?;
        let functions = self.with_frames(&mb, functions)?;
        let (functions, left_out) = self.available(&mb, functions)?;
        let traced = trace::trace_all(&mb, &functions); // 1, 2: trace, simplify
        let schedules = self.scheduled(&traced)?; // 3: schedule (and the f32 range)
        let op_counts: Vec<(Function, OpCount)> = schedules.iter().map(|s| (s.traced.function, s.ops)).collect();
        let name = match &self.prefix {
            Some(prefix) => checked_prefix(prefix)?,
            None => print::c::identifier(self.module.as_deref().unwrap_or(&mb.name)),
        };
        let (code, header) = match self.lang {
            Lang::Rust => {
                let layout = print::rust::Layout {
                    f32: self.f32,
                    math: &self.math,
                    x4: self.x4,
                    x8: self.x8,
                    fma: self.fma,
                    module: self.module.as_deref(),
                    nalgebra: self.nalgebra,
                    text_bodies,
                };
                let printed = print::rust::module(&mb.name, &constants(&mb, ik.clone()), &schedules, layout)?; // 4: print
                let body = print::rust::format(printed)?; // 5: format
                (print::rust::header(&mb.name, &op_counts) + &body, None)
            }
            Lang::C => {
                let header_file = format!("{}.h", stem.unwrap_or(&name));
                let layout = print::c::CLayout {
                    prefix: &name,
                    header_file: &header_file,
                    f32: self.f32,
                    math: self.c_math(),
                    fma: self.fma,
                    ascii: self.ascii,
                };
                let files = print::c::files(&mb.name, &constants(&mb, ik.clone()), &schedules, layout); // 4: print
                (files.source, Some(files.header))
            }
        };
        let inverse_kinematics = ik.map(|ik| ik.summary);
        Ok(Generated { code, header, name, op_counts, dof: mb.dof(), inverse_kinematics, left_out })
    }

    /// `functions` without those `mb` cannot have ([`Function::available`];
    /// inverse kinematics is [`Config::with_inverse_kinematics`]' to decide),
    /// and the line that says which were left out and why. One that
    /// [`Config::functions`] named is an error naming the reason instead.
    fn available(&self, mb: &MultiBody, functions: Vec<Function>) -> Result<(Vec<Function>, Option<String>), Error> {
        let (kept, out): (Vec<Function>, Vec<Function>) =
            functions.into_iter().partition(|f| *f == Function::InverseKinematics || f.available(mb));
        if out.is_empty() {
            return Ok((kept, None));
        }
        let names: Vec<&str> = out.iter().map(|f| f.name()).collect();
        let why = floating::why_unavailable(mb, &out);
        if self.named {
            return Err(description::invalid("functions", format!("`{}`: {why}", names.join("`, `"))).into());
        }
        Ok((kept, Some(format!("kanegen: left out {}: {why}", names.join(", ")))))
    }

    /// The C math backend [`Config::math`] asks for.
    fn c_math(&self) -> CMath {
        match self.math {
            MathBackend::Poly => CMath::Poly,
            MathBackend::Libm | MathBackend::Std | MathBackend::StdFeature(_) => CMath::Libm,
        }
    }
}

/// `prefix` if it is a C identifier that the C standard does not reserve
/// (`[A-Za-z][A-Za-z0-9_]*`), else [`Error::Prefix`] saying why.
fn checked_prefix(prefix: &str) -> Result<String, Error> {
    let bad = |reason: &str| Error::Prefix { prefix: prefix.to_string(), reason: reason.to_string() };
    match prefix.chars().next() {
        None => Err(bad("it is empty")),
        Some(c) if c.is_ascii_digit() => Err(bad("it starts with a digit")),
        Some('_') => Err(bad("it starts with `_` (reserved in C at file scope)")),
        _ => match prefix.chars().find(|c| !(c.is_ascii_alphanumeric() || *c == '_')) {
            Some(c) => Err(bad(&format!("`{c}` is not an ASCII letter, digit or `_`"))),
            None => Ok(prefix.to_string()),
        },
    }
}
