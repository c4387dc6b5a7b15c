//! The kanegen command line: the code generator for any robot, the
//! trajectory tool, identification, the paper's experiments and a summary
//! of the generated UR10 code.
//!
//! # Exit status
//!
//! The same for every subcommand: 0 success; 1 an input or option value
//! that cannot be used, or a failure while running (the message names the
//! file and line); 2 a command line that does not parse (clap's usage
//! errors: an unknown option or value, a missing argument); 3 a limit
//! violation under `torques --strict` (the output is still written).
#![forbid(unsafe_code)]

use clap::{Parser, Subcommand};
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "kanegen",
    version,
    about = "Kinematics and dynamics of any robot arm (TOML or URDF), generated as flat, branch-free Rust or C",
    after_help = "Exit status: 0 success, 1 bad input or a runtime error, 2 a usage error, 3 a limit violation \
                  under `torques --strict`."
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Reproduce the paper's Figs. 2, 3 and 5: CSV, SVG and PNG per
    /// experiment, and a summary table with the physics checks.
    Paper {
        /// Directory for the output files (created if needed).
        #[arg(long, default_value = "out")]
        out: PathBuf,
    },
    /// The drinking motion with a patient on the flange, the UR10 under
    /// Cartesian impedance control: three patients (nominal, passive,
    /// resisting), CSV, SVG and PNG, and a summary (also written to
    /// `rehab_summary.txt`).
    Rehab {
        /// Directory for the output files (created if needed).
        #[arg(long, default_value = "out")]
        out: PathBuf,
    },
    /// Joint torques, tip path and limit margins for a joint trajectory
    /// CSV (`t,q1..qN`, optionally `qd1..qdN`, `qdd1..qddN`), for the UR10
    /// or the robot of `--robot`.
    Torques {
        /// The input trajectory.
        #[arg(long)]
        trajectory: PathBuf,
        /// The output CSV (default: `<input stem>_torques.csv` next to the input).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Samples in the centred quadratic fit that differentiates q (odd,
        /// at least 3, at most the number of samples; default 5, or fewer
        /// when the trajectory is shorter).
        #[arg(long)]
        window: Option<usize>,
        /// The robot: a kanegen TOML or URDF file, run through the recursive
        /// reference with its own limits (default: the generated UR10).
        #[arg(long)]
        robot: Option<PathBuf>,
        /// With `--robot`: the link whose origin is reported as `x,y,z`.
        #[arg(long)]
        tip: Option<String>,
        /// With `--robot`: lock a joint at a position (rad or m); repeatable.
        #[arg(long, value_name = "JOINT=VALUE")]
        lock: Vec<String>,
        /// Predict with identified parameters: an `identified.toml` of
        /// `kanegen identify` for the robot (the UR10 without `--robot`).
        #[arg(long)]
        parameters: Option<PathBuf>,
        /// Use `--parameters` even if they fail the consistency checks (a
        /// body that is no rigid body's, a mass matrix that is not positive
        /// definite, negative friction), with a warning.
        #[arg(long)]
        allow_inconsistent: bool,
        /// Exit with status 3 when any sample violates a limit (the output
        /// file is still written).
        #[arg(long)]
        strict: bool,
    },
    /// Identify an arm's base inertial parameters (and with `--friction`
    /// its joint friction) from a recorded motion `t,q1..qN,tau1..tauN`
    /// (optionally `qd*`, `qdd*`), by Gautier's weighted least squares;
    /// writes `identified.toml` and the figure `identified_fit.{svg,png}`.
    Identify {
        /// The robot description: `.toml` or `.urdf`.
        robot: PathBuf,
        /// The recording.
        #[arg(long)]
        data: PathBuf,
        /// The tip link (as for `generate`).
        #[arg(long)]
        tip: Option<String>,
        /// Lock a joint at a position (rad or m); repeatable.
        #[arg(long, value_name = "JOINT=VALUE")]
        lock: Vec<String>,
        /// Also identify viscous and Coulomb friction per joint.
        #[arg(long)]
        friction: bool,
        /// Only the ordinary (weighted) least squares on the base
        /// parameters, without the physically consistent fit.
        #[arg(long)]
        unconstrained: bool,
        /// The output file (default: `identified.toml` beside the data);
        /// the figure goes beside it as `<stem>_fit.svg` and `.png`.
        #[arg(long)]
        out: Option<PathBuf>,
        /// Samples in the centred quadratic fit that differentiates q (odd,
        /// at least 3; default 5).
        #[arg(long)]
        window: Option<usize>,
    },
    /// The generated torques at named poses, each generated function's
    /// operation count, and its deviation from the recursive reference.
    Summary {
        /// Random states to compare generated and recursive code on.
        #[arg(long, default_value_t = 1000)]
        states: usize,
        /// Seed of the random states.
        #[arg(long, default_value_t = 2024)]
        seed: u64,
    },
    /// Generate the kinematics and dynamics module of any robot described
    /// in a kanegen TOML or URDF file. The module goes to stdout (or
    /// `--out`); the op counts and the generation time go to stderr.
    Generate {
        /// The robot description: `.toml` (kanegen's format) or `.urdf`.
        robot: PathBuf,
        /// The link whose frame forward kinematics and the Jacobian report
        /// (required when the tree has more than one moving leaf).
        #[arg(long)]
        tip: Option<String>,
        /// Also generate `frame_placements`, `frame_jacobians` and
        /// `frame_jacobians_dot_v` for these links, in this order, e.g.
        /// `--frames forearm_link,wrist_3_link` (any link; docs/frames.md).
        #[arg(long, value_delimiter = ',', value_name = "LINK,...")]
        frames: Vec<String>,
        /// Lock a joint at a position, e.g. `--lock finger=0.02` or
        /// `--lock wrist=pi/2` (rad or m); repeatable.
        #[arg(long, value_name = "JOINT=VALUE")]
        lock: Vec<String>,
        /// Write the module to this file instead of stdout (for `--lang c`:
        /// the directory that gets NAME.h and NAME.c; a name ending in `.c`
        /// or `.h` is refused).
        #[arg(long)]
        out: Option<PathBuf>,
        /// The language: `rust` (one module) or `c` (C99: NAME.h and NAME.c).
        #[arg(long, value_enum, default_value_t = LangArg::Rust)]
        lang: LangArg,
        /// sin/cos: `poly` (kanegen's branch-free polynomial: no dependency,
        /// no -lm), `libm` (Rust: the libm crate; C: <math.h>, link with -lm)
        /// or `std` (Rust's std; C: <math.h>).
        #[arg(long, value_enum, default_value_t = MathArg::Poly)]
        math: MathArg,
        /// Write each a*b + c whose product is used once as one fused
        /// multiply-add (Rust `mul_add`, C `fma`), rounded once: fewer
        /// instructions on a CPU with FMA (build with `-C
        /// target-cpu=x86-64-v3` or native; C: `-mfma`), a slow software
        /// call without. Results differ from the default's in the last bits;
        /// the Rust module then needs std (or `--math libm`).
        #[arg(long)]
        fma: bool,
        /// Also generate `f32::x8`: the batch functions (torques, dynamics,
        /// kinematics) for eight f32 states at once, one AVX register's
        /// worth, each lane the scalar f32 result bit for bit.
        #[arg(long)]
        x8: bool,
        /// Generate only these functions, e.g. `--functions torques,gravity`
        /// (default: every default function).
        #[arg(long, value_delimiter = ',')]
        functions: Vec<String>,
        /// Generate from identified parameters: an `identified.toml` of
        /// `kanegen identify` for this robot (its base parameters and friction).
        #[arg(long)]
        parameters: Option<PathBuf>,
        /// Use `--parameters` even if they fail the consistency checks, with a warning.
        #[arg(long)]
        allow_inconsistent: bool,
        /// Refuse the robot file's warnings (unknown URDF elements or
        /// attributes, angles that look like degrees) instead of printing them.
        #[arg(long)]
        strict_urdf: bool,
        /// Leave joint friction out of the dynamics (a URDF's `<dynamics
        /// damping friction>`, a TOML `friction`, identified friction).
        #[arg(long)]
        no_friction: bool,
        /// C only: the prefix of every function, type and constant and the
        /// files' stem (default: the robot's name), e.g. `--prefix ur10_urdf`
        /// gives ur10_urdf_torques, UR10_URDF_DOF and ur10_urdf.h, so two
        /// robots of one name link into one program.
        #[arg(long, value_name = "NAME")]
        prefix: Option<String>,
        /// C only: keep the Unicode maths (τ, q̈) in comments; by default the
        /// C files are pure ASCII.
        #[arg(long)]
        unicode_comments: bool,
        /// Snap the file's rotation angles (rpy, D-H alpha and theta) within
        /// TOL rad of a multiple of π/2 to it, and its axes within TOL of a
        /// coordinate axis to that axis (default 1e-8; 0 to 0.1), e.g.
        /// `--snap-angles 1e-5` for a file that writes π/2 as `1.5708`. What
        /// is snapped is noted on stderr.
        #[arg(long, value_name = "TOL", allow_hyphen_values = true, conflicts_with = "exact_angles")]
        snap_angles: Option<f64>,
        /// Keep the file's angles and axes exactly as written (no snapping;
        /// ROS decimals such as 1.57079632679 then cost operations).
        #[arg(long)]
        exact_angles: bool,
        /// A floating base: the root link is a free body (as a URDF
        /// `floating` joint at the root makes it). q = [x, y, z, qx, qy, qz,
        /// qw, joints] (NQ = 7 + N), velocities [v; w] of the base in base
        /// axes then the joints (NV = 6 + N), torques' first six entries the
        /// base wrench [f; n]. It gets forward_kinematics and jacobian (the
        /// tip in the world), torques, gravity, bias, mass_matrix,
        /// mass_matrix_inverse, forward_dynamics, torques_derivatives and
        /// forward_dynamics_derivatives (d/dq in the tangent space, NV
        /// columns), coriolis_matrix, jacobian_dot, jacobian_dot_qd,
        /// all_terms, integrate and difference, the frame functions
        /// (--frames, in the world), contact_dynamics (--contacts) and the
        /// centroidal functions; the regressors, payload, task-space and IK
        /// functions are not for a floating base yet.
        #[arg(long)]
        floating_base: bool,
        /// Point contacts at these links' frame origins (a floating base
        /// only), for `contact_dynamics`, e.g. `--contacts
        /// FL_FOOT,FR_FOOT,HL_FOOT,HR_FOOT` (docs/contacts.md).
        #[arg(long, value_delimiter = ',', value_name = "LINK,...")]
        contacts: Vec<String>,
        /// The contacts' Baumgarte velocity gain K_d (1/s, ≥ 0; default 0):
        /// `contact_dynamics` solves J_c v̇ + J̇_c v = −K_d J_c v.
        #[arg(long, value_name = "KD")]
        baumgarte: Option<f64>,
    },
    /// Inverse kinematics along a Cartesian path: a poses CSV
    /// (`t,x,y,z,qx,qy,qz,qw` or `t,x,y,z,r11..r33`, the tip in the base
    /// frame) to the joint trajectory `t,q1..qN` that `torques
    /// --trajectory` reads, each sample's solution the one nearest the
    /// previous sample's.
    Ik {
        /// The robot description: `.toml` or `.urdf`.
        robot: PathBuf,
        /// The poses file.
        #[arg(long)]
        poses: PathBuf,
        /// The link whose frame the poses give (as for `generate`).
        #[arg(long)]
        tip: Option<String>,
        /// Lock a joint at a position (rad or m); repeatable.
        #[arg(long, value_name = "JOINT=VALUE")]
        lock: Vec<String>,
        /// The joints the first sample's solution is nearest, e.g.
        /// `--seed 0,-2*pi/3,-pi/2,-pi,-2.775,0` (rad or m; default: the
        /// middle of each joint's limits).
        #[arg(long, value_name = "Q1,..,QN", allow_hyphen_values = true)]
        seed: Option<String>,
        /// The output joint trajectory CSV.
        #[arg(long)]
        out: PathBuf,
    },
    /// Write a periodic Fourier excitation trajectory for identification
    /// (`t,q1..qN,qd1..qdN,qdd1..qddN`) within the joint position, velocity
    /// and acceleration limits, optimised for the condition number of the
    /// base regressor.
    Excite(kanegen::excite::Args),
    /// Turn a trajectory into a synthetic recording (`t,q..,qd..,qdd..,tau..`)
    /// of any robot: its description's parameters, optionally perturbed,
    /// plus a payload, friction and torque noise.
    SimulateRecording(kanegen::simulate::Args),
}

/// `--lang`.
#[derive(Clone, Copy, Debug, clap::ValueEnum)]
enum LangArg {
    /// One Rust module.
    Rust,
    /// C99: a header and a source.
    C,
}

impl From<LangArg> for kanegen::codegen::Lang {
    fn from(l: LangArg) -> Self {
        match l {
            LangArg::Rust => kanegen::codegen::Lang::Rust,
            LangArg::C => kanegen::codegen::Lang::C,
        }
    }
}

/// `--math`.
#[derive(Clone, Copy, Debug, clap::ValueEnum)]
enum MathArg {
    /// kanegen's polynomial.
    Poly,
    /// The libm crate (Rust) or <math.h> (C).
    Libm,
    /// Rust's std (C: <math.h>).
    Std,
}

impl From<MathArg> for kanegen::codegen::MathBackend {
    fn from(m: MathArg) -> Self {
        match m {
            MathArg::Poly => kanegen::codegen::MathBackend::Poly,
            MathArg::Libm => kanegen::codegen::MathBackend::Libm,
            MathArg::Std => kanegen::codegen::MathBackend::Std,
        }
    }
}

/// The exit status of `torques --strict` when a sample violates a limit
/// (2 is clap's, for usage errors).
const LIMIT_VIOLATION: u8 = 3;

fn main() -> ExitCode {
    let cli = Cli::parse();
    match cli.command {
        Command::Paper { out } => exit_code(kanegen::paper::run(&out).and_then(|r| print_stdout(&r.summary()))),
        Command::Rehab { out } => exit_code(
            kanegen::rehab::run(&out, &kanegen::rehab::Settings::default()).and_then(|r| print_stdout(&r.summary())),
        ),
        Command::Torques { trajectory, out, window, robot, tip, lock, parameters, allow_inconsistent, strict } => {
            let request = kanegen::trajectory::Request {
                trajectory,
                out,
                window,
                robot,
                tip,
                lock,
                parameters,
                allow_inconsistent,
            };
            match kanegen::trajectory::run(&request) {
                Ok(report) => {
                    if let Err(e) = print_stdout(&report.summary) {
                        return exit_code(Err(e));
                    }
                    if strict && report.violating > 0 {
                        eprintln!(
                            "error: --strict: {} of {} samples violate a limit (see {})",
                            report.violating,
                            report.samples.len(),
                            report.out.display()
                        );
                        return ExitCode::from(LIMIT_VIOLATION);
                    }
                    ExitCode::SUCCESS
                }
                Err(e) => exit_code(Err(e)),
            }
        }
        Command::Identify { robot, data, tip, lock, friction, unconstrained, out, window } => {
            let request = kanegen::identify::Request { robot, data, tip, lock, friction, unconstrained, out, window };
            exit_code(kanegen::identify::run(&request).and_then(|r| print_stdout(&r.summary)))
        }
        Command::Summary { states, seed } => {
            exit_code(kanegen::summary::run(states, seed).and_then(|s| print_stdout(&s)))
        }
        Command::Ik { robot, poses, tip, lock, seed, out } => {
            let request = kanegen::ik::Request { robot, poses, tip, lock, seed, out };
            exit_code(
                kanegen::ik::run(&request, &mut std::io::stderr()).and_then(|report| print_stdout(&report.summary)),
            )
        }
        Command::Excite(args) => exit_code(kanegen::excite::run(&args).and_then(|s| print_stdout(&s))),
        Command::SimulateRecording(args) => exit_code(kanegen::simulate::run(&args).and_then(|s| print_stdout(&s))),
        Command::Generate {
            robot,
            tip,
            frames,
            lock,
            out,
            lang,
            math,
            fma,
            x8,
            functions,
            parameters,
            allow_inconsistent,
            strict_urdf,
            no_friction,
            prefix,
            unicode_comments,
            snap_angles,
            exact_angles,
            floating_base,
            contacts,
            baumgarte,
        } => {
            let request = kanegen::generate::Request {
                robot,
                tip,
                frames,
                lock,
                out,
                lang: lang.into(),
                math: Some(math.into()),
                fma,
                x8,
                functions,
                parameters,
                allow_inconsistent,
                strict_urdf,
                no_friction,
                prefix,
                unicode_comments,
                snap_angles,
                exact_angles,
                floating_base,
                contacts,
                baumgarte,
            };
            exit_code(kanegen::generate::generate(&request).and_then(|report| {
                kanegen::generate::write(&report, request.out.as_deref())?;
                eprint!("{}", kanegen::generate::summary(&report, &request.robot));
                Ok(())
            }))
        }
    }
}

/// Writes a command's report to stdout: a closed pipe (`| head`) is an
/// error of status 1, where `print!` would panic (status 101).
fn print_stdout(text: &str) -> Result<(), kanegen::error::Error> {
    use std::io::Write;
    let mut stdout = std::io::stdout().lock();
    stdout.write_all(text.as_bytes()).and_then(|()| stdout.flush()).map_err(kanegen::error::Error::io("<stdout>"))
}

/// Success, or the error on stderr and a failing exit code (1).
fn exit_code(result: Result<(), impl std::fmt::Display>) -> ExitCode {
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
