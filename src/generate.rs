//! `kanegen generate ROBOT.{toml,urdf} [--tip LINK] [--frames L1,L2,…] [--contacts L1,…] [--lock J=V]… [--out FILE.rs]`
//! (or `--lang c --out DIR [--prefix NAME] [--unicode-comments]`;
//! `--snap-angles TOL` or `--exact-angles`): the code generator from the
//! command line.

use kanegen_codegen::{Config, Error, Function, Generated, Lang, MathBackend};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// What `generate` was asked to do.
#[derive(Clone, Debug, Default)]
pub struct Request {
    /// The robot file.
    pub robot: PathBuf,
    /// The tip link, if the tree needs one named.
    pub tip: Option<String>,
    /// `--frames`: the links of the frame functions, in order ([`Config::frames`]).
    pub frames: Vec<String>,
    /// `JOINT=VALUE` locks (value in rad or m; `pi/2` style allowed).
    pub lock: Vec<String>,
    /// Where to write the module (stdout when `None`); for [`Lang::C`], the
    /// directory that gets `NAME.h` and `NAME.c` (required).
    pub out: Option<PathBuf>,
    /// The language to print.
    pub lang: Lang,
    /// How the generated code computes `sin` and `cos` (the default when `None`:
    /// kanegen's polynomial).
    pub math: Option<MathBackend>,
    /// `--fma`: fused multiply–adds ([`Config::fused_multiply_add`]).
    pub fma: bool,
    /// `--x8`: also the eight-lane `f32` batch module ([`Config::x8`]).
    pub x8: bool,
    /// The functions to generate, by name; every default function when empty.
    pub functions: Vec<String>,
    /// An `identified.toml` ([`crate::identified`]): generate from its base
    /// parameters (`BaseParameters::standard_of`) and friction.
    pub parameters: Option<PathBuf>,
    /// Use `parameters` even if no physical robot has them (with a warning).
    pub allow_inconsistent: bool,
    /// `--strict-urdf`: the robot file's warnings are errors ([`Config::strict`]).
    pub strict_urdf: bool,
    /// `--no-friction`: no joint friction ([`Config::joint_friction`]).
    pub no_friction: bool,
    /// For [`Lang::C`]: the identifier prefix and file stem instead of the
    /// robot's name ([`Config::prefix`]).
    pub prefix: Option<String>,
    /// For [`Lang::C`]: keep the UTF-8 maths in the comments instead of
    /// ASCII ([`Config::ascii_comments`]).
    pub unicode_comments: bool,
    /// `--snap-angles TOL`: the angle-snapping tolerance (rad) instead of
    /// the default 1e-8 ([`Config::snap_angles`]).
    pub snap_angles: Option<f64>,
    /// `--exact-angles`: the file's angles as written ([`Config::exact_angles`]).
    pub exact_angles: bool,
    /// `--floating-base`: the root link is a free body ([`Config::floating_base`]).
    pub floating_base: bool,
    /// `--contacts`: the links of `contact_dynamics`' point contacts, in order ([`Config::contacts`]).
    pub contacts: Vec<String>,
    /// `--baumgarte KD`: the contacts' Baumgarte velocity gain (1/s, [`Config::baumgarte`]).
    pub baumgarte: Option<f64>,
}

/// The generated module and how long it took.
#[derive(Debug)]
pub struct Report {
    /// The module.
    pub generated: Generated,
    /// Wall-clock time of the whole pipeline (load to formatted text).
    pub elapsed: Duration,
}

/// Why `generate` failed.
#[derive(Debug, thiserror::Error)]
pub enum GenerateError {
    /// A `--functions` name is not one kanegen generates.
    #[error("--functions: unknown function `{0}` (expected {expected})", expected = function_names())]
    UnknownFunction(String),
    /// A `--lock` argument is unusable.
    #[error(transparent)]
    Lock(#[from] crate::lock::LockError),
    /// A C-only option with `--lang rust`.
    #[error("{0} applies to --lang c only (a Rust module is named by the `mod` that includes it)")]
    COnly(&'static str),
    /// A Rust-only option with `--lang c`.
    #[error("{0} applies to --lang rust only: the C has no batch functions (call the scalar ones per state)")]
    RustOnly(&'static str),
    /// `--lang c` without `--out DIR`.
    #[error("--lang c writes two files (NAME.h and NAME.c): name their directory with --out DIR")]
    COutNeedsDir,
    /// `--lang c --out` names a source file rather than a directory.
    #[error(
        "--out {}: with --lang c, --out names the directory that gets NAME.h and NAME.c (NAME: the robot's \
         name), not a file: e.g. --out {}",
        .0.display(),
        .0.with_extension("").display()
    )]
    COutIsAFile(PathBuf),
    /// `--lang rust --out` names a C file.
    #[error(
        "--out {}: a C file name, but --lang rust (the default) writes one Rust module: add --lang c (with --out \
         DIR) or name a .rs file",
        .0.display()
    )]
    RustOutIsC(PathBuf),
    /// The identified file does not fit the robot.
    #[error(transparent)]
    Identified(#[from] crate::identified::IdentifiedError),
    /// `kane_torques` reads the described links, not parameters.
    #[error(
        "--parameters: `kane_torques` is computed from the described links, not from inertial parameters; \
         generate `torques` instead"
    )]
    KaneWithParameters,
    /// The output path cannot be used.
    #[error(transparent)]
    Output(#[from] crate::output::OutputError),
    /// Generation failed.
    #[error(transparent)]
    Generate(#[from] Error),
    /// The output file could not be written.
    #[error("{path}: {source}")]
    Write {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
}

/// The names of every function kanegen generates, read from its table:
/// `forward_kinematics, jacobian, … or kane_torques`.
pub fn function_names() -> String {
    let names: Vec<&str> = Function::EVERY.iter().map(|f| f.name()).collect();
    match names.split_last() {
        Some((last, [])) => (*last).to_string(),
        Some((last, rest)) => format!("{} or {last}", rest.join(", ")),
        None => String::new(),
    }
}

/// Endings of source-file names, which `--lang c --out` (a directory)
/// refuses unless such a directory exists.
const SOURCE_EXTENSIONS: [&str; 9] = ["c", "h", "rs", "cc", "cpp", "cxx", "hh", "hpp", "hxx"];

/// Generates the module for `req.robot`.
pub fn generate(req: &Request) -> Result<Report, GenerateError> {
    let ext = req.out.as_deref().and_then(Path::extension).and_then(|e| e.to_str()).unwrap_or("");
    match (&req.out, req.lang) {
        (Some(out), Lang::Rust) if ["c", "h"].contains(&ext) => return Err(GenerateError::RustOutIsC(out.clone())),
        (Some(out), Lang::C) if SOURCE_EXTENSIONS.contains(&ext) && !out.is_dir() => {
            return Err(GenerateError::COutIsAFile(out.clone()))
        }
        (Some(out), Lang::Rust) => crate::output::check_file(out, Some(&req.robot))?,
        (Some(out), Lang::C) => crate::output::check_dir(out)?,
        (None, Lang::C) => return Err(GenerateError::COutNeedsDir),
        (None, Lang::Rust) => {}
    }
    if req.lang == Lang::C && req.x8 {
        return Err(GenerateError::RustOnly("--x8"));
    }
    if req.lang == Lang::Rust {
        match (&req.prefix, req.unicode_comments) {
            (Some(_), _) => return Err(GenerateError::COnly("--prefix")),
            (None, true) => return Err(GenerateError::COnly("--unicode-comments")),
            (None, false) => {}
        }
    }
    let start = Instant::now();
    let mut config = Config::from_file(&req.robot)
        .lang(req.lang)
        .ascii_comments(!req.unicode_comments)
        .strict(req.strict_urdf)
        .joint_friction(!req.no_friction)
        .exact_angles(req.exact_angles)
        .fused_multiply_add(req.fma)
        .x8(req.x8)
        .floating_base(req.floating_base);
    if let Some(tolerance) = req.snap_angles {
        config = config.snap_angles(tolerance);
    }
    if let Some(prefix) = &req.prefix {
        config = config.prefix(prefix);
    }
    if let Some(math) = &req.math {
        config = config.math(math.clone());
    }
    if let Some(tip) = &req.tip {
        config = config.tip(tip);
    }
    if !req.frames.is_empty() {
        let frames: Vec<&str> = req.frames.iter().map(String::as_str).collect();
        config = config.frames(&frames);
    }
    if !req.contacts.is_empty() {
        let contacts: Vec<&str> = req.contacts.iter().map(String::as_str).collect();
        config = config.contacts(&contacts);
    }
    if let Some(kd) = req.baumgarte {
        config = config.baumgarte(kd);
    }
    for l in &req.lock {
        let (joint, value) = crate::lock::parse_lock(l)?;
        config = config.lock(&joint, value);
    }
    if !req.functions.is_empty() {
        let functions = req
            .functions
            .iter()
            .map(|n| Function::from_name(n.trim()).ok_or_else(|| GenerateError::UnknownFunction(n.clone())))
            .collect::<Result<Vec<_>, _>>()?;
        if req.parameters.is_some() && functions.contains(&Function::KaneTorques) {
            return Err(GenerateError::KaneWithParameters);
        }
        config = config.functions(&functions);
    }
    if let Some(file) = &req.parameters {
        let mb = config.multibody()?;
        let (_, model) = crate::identified::load(file, &mb, req.tip.as_deref(), &req.lock, req.allow_inconsistent)?;
        config = config.parameters(model.standard);
        if let Some(friction) = model.friction {
            config = config.friction(friction);
        }
    }
    // On stderr before generating, so that a failure's cause (an `<inertail>`) shows too.
    for w in config.warnings() {
        eprintln!("{}: {w}", w.label());
    }
    let generated = config.generate()?;
    if let Some(ik) = &generated.inverse_kinematics {
        eprintln!("{ik}");
    }
    if let Some(left_out) = &generated.left_out {
        eprintln!("{left_out}");
    }
    Ok(Report { generated, elapsed: start.elapsed() })
}

/// Writes the module to `out` (atomically, by [`kanegen_codegen::write_atomic`],
/// so a failure never leaves a partial file) or to stdout; C's `NAME.h` and
/// `NAME.c` into the directory `out` (created if needed), both or neither.
pub fn write(report: &Report, out: Option<&Path>) -> Result<(), GenerateError> {
    let generated = &report.generated;
    if let (Some(header), Some(dir)) = (&generated.header, out) {
        let files =
            [("h", header), ("c", &generated.code)].map(|(ext, text)| (format!("{}.{ext}", generated.name), text));
        return write_pair(dir, &files);
    }
    match out {
        Some(path) => kanegen_codegen::write_atomic(path, report.generated.code.as_bytes())
            .map_err(|source| GenerateError::Write { path: path.to_path_buf(), source }),
        None => {
            use std::io::Write;
            let mut stdout = std::io::stdout().lock();
            stdout
                .write_all(report.generated.code.as_bytes())
                .map_err(|source| GenerateError::Write { path: "<stdout>".into(), source })
        }
    }
}

/// Writes C's two files into `dir` (created if needed) all or nothing:
/// both go to temporary files first, which are renamed into place only
/// when both are written; on a failure the temporary files, and `dir` if
/// this call created it, are removed.
fn write_pair(dir: &Path, files: &[(String, &String); 2]) -> Result<(), GenerateError> {
    let fail = |path: &Path| {
        let path = path.to_path_buf();
        move |source| GenerateError::Write { path, source }
    };
    let created = !dir.exists();
    std::fs::create_dir_all(dir).map_err(fail(dir))?;
    let tmp = |name: &str| dir.join(format!(".{name}.tmp-{}", std::process::id()));
    let mut written = Vec::new();
    let mut result = Ok(());
    for (name, text) in files {
        let path = tmp(name);
        result = std::fs::write(&path, text.as_bytes()).map_err(fail(&dir.join(name)));
        written.push(path);
        if result.is_err() {
            break;
        }
    }
    if result.is_ok() {
        result = files
            .iter()
            .try_for_each(|(name, _)| std::fs::rename(tmp(name), dir.join(name)).map_err(fail(&dir.join(name))));
    }
    if result.is_err() {
        for path in &written {
            let _ = std::fs::remove_file(path);
        }
        if created {
            let _ = std::fs::remove_dir(dir);
        }
    }
    result
}

/// The op-count and timing summary printed on stderr.
pub fn summary(report: &Report, robot: &Path) -> String {
    let mut s = format!(
        "kanegen: {} ({} moving joints) generated in {:.1} ms\n",
        robot.display(),
        report.generated.dof,
        report.elapsed.as_secs_f64() * 1e3
    );
    for (f, ops) in &report.generated.op_counts {
        s.push_str(&format!("  {:<28} {ops}\n", f.name()));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unknown_function_lists_every_function_from_the_table() {
        assert_eq!(
            GenerateError::UnknownFunction("inverse".into()).to_string(),
            "--functions: unknown function `inverse` (expected forward_kinematics, jacobian, torques, gravity, \
             mass_matrix, bias, forward_dynamics, torques_derivatives, forward_dynamics_derivatives, \
             mass_matrix_inverse, coriolis_matrix, jacobian_dot, jacobian_dot_qd, all_terms, regressor, \
             base_regressor, base_parameters_of, torques_with_payload, gravity_with_payload, \
             mass_matrix_with_payload, bias_with_payload, forward_dynamics_with_payload, task_space_inertia, \
             task_space_inertia_damped, task_space_terms, manipulability, inverse_kinematics, kane_torques, \
             frame_placements, frame_jacobians, frame_jacobians_dot_v, integrate, difference, center_of_mass, \
             center_of_mass_jacobian, centroidal_momentum_matrix, centroidal_momentum_matrix_dot_v, contact_dynamics or impulse_dynamics)"
        );
    }
}
