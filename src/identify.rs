//! `kanegen identify ROBOT.{toml,urdf} --data FILE.csv [--friction]`: the
//! base inertial parameters (and the joint friction) of an arm from a
//! recorded motion.
//!
//! # Input
//!
//! A CSV file `t,q1..qN,tau1..tauN` (s, rad or m, N·m or N), optionally
//! with `qd1..qdN` and `qdd1..qddN`, read as the `torques` tool reads a
//! trajectory ([`crate::trajectory`]: any column order, other columns
//! ignored, time strictly increasing, every value finite; errors name the
//! line and column).
//!
//! # The filter
//!
//! Missing `q̇` and `q̈` come from the `torques` tool's centred local
//! quadratic least-squares fit ([`crate::trajectory::differentiate`], a
//! Savitzky–Golay filter on uneven steps) over `--window W` samples
//! (default 5): exact on quadratics, errors O(h²) at step h on smooth
//! motions. It is zero-phase (the window is centred), so `q̇`, `q̈` and `τ`
//! stay aligned. Noisy encoders want a wider window.
//!
//! # The model
//!
//! For every sample k and joint j, `τ_j − I_a,j q̈_j = Y_b,j(q, q̇, q̈) π_B
//! [+ F_v,j q̇_j + F_c,j sign(q̇_j)]`, with `Y_b` the base regressor
//! ([`kanegen_codegen::parameters::base`]; the UR10 has 36 base
//! parameters). The armature `I_a` of the description is known and
//! subtracted; so is its friction unless `--friction` identifies it (two
//! more unknowns per joint, columns `q̇_j` and `sign(q̇_j)`).
//!
//! # The estimate
//!
//! Gautier's weighted least squares ([`solve::solve`]): ordinary least
//! squares, each joint's noise `σ_j` from its residuals, then each joint's
//! rows weighted by `1/σ_j`. The `N·M` rows are never stored: each joint's
//! normal equations `A_j = Σ φ φᵀ`, `b_j = Σ φ y`, `Σ y²` are summed row
//! by row on every core ([`lsq::Normal`]), which is all both solves, the
//! residuals and the covariance need. The normal matrix is solved in its
//! columns scaled to a unit diagonal, by a symmetric eigendecomposition;
//! the condition number reported is `√(λ_max/λ_min)` of that scaled
//! matrix: the condition number of the stacked, weighted regressor with
//! unit-norm columns. A direction with `λ < 10⁻¹⁰ λ_max` is unexcited: the
//! data are rejected and the unknowns it mixes are named, with the joints
//! whose motion would excite them.

pub mod consistent;
pub mod excitation;
mod excitation_check;
pub mod failure;
mod hints;
pub mod log_cholesky;
pub mod lsq;
mod report;
pub mod solve;

use crate::csv::{self, CsvError};
use crate::error::Error;
use crate::identified::{BaseValue, BodyParameters, Identified, JointFriction};
use crate::trajectory;
use kanegen_codegen::parameters::base::BaseParameters;
use kanegen_codegen::MultiBody;
use std::path::{Path, PathBuf};

pub use crate::robot::load as robot;
pub use excitation_check::poorly_excited_message;
pub use failure::IdentifyError;

/// What `kanegen identify` was asked to do.
#[derive(Clone, Debug, Default)]
pub struct Request {
    /// The robot file.
    pub robot: PathBuf,
    /// The recorded motion.
    pub data: PathBuf,
    /// The tip link.
    pub tip: Option<String>,
    /// `JOINT=VALUE` locks.
    pub lock: Vec<String>,
    /// Identify `F_v`, `F_c` per joint.
    pub friction: bool,
    /// Only the weighted least squares on the base parameters (no
    /// consistent fit).
    pub unconstrained: bool,
    /// The output file (default `identified.toml` beside the data).
    pub out: Option<PathBuf>,
    /// The differentiation window (default [`trajectory::DEFAULT_WINDOW`]).
    pub window: Option<usize>,
}

/// A recorded motion.
#[derive(Clone, Debug)]
pub struct Data {
    /// Whether `q̇` came from the file (else the fit).
    pub qd_given: bool,
    /// Whether `q̈` came from the file.
    pub qdd_given: bool,
    /// The window of the differentiating fit.
    pub window: usize,
    /// Sample times (s).
    pub t: Vec<f64>,
    /// `q`, `q̇`, `q̈` per sample.
    pub q: Vec<Vec<f64>>,
    /// `q̇`.
    pub qd: Vec<Vec<f64>>,
    /// `q̈`.
    pub qdd: Vec<Vec<f64>>,
    /// Measured torques per sample.
    pub tau: Vec<Vec<f64>>,
}

/// A column `tau<k>`.
fn tau_column(name: &str) -> Option<usize> {
    let rest = name.strip_prefix("tau")?;
    (!rest.is_empty() && !rest.starts_with('0') && rest.bytes().all(|b| b.is_ascii_digit()))
        .then(|| rest.parse().ok())?
}

/// A joint whose positions span less than this (relative to their size,
/// at least 1 rad or m) never moved: its fitted rates are set to zero.
pub const STILL: f64 = 1e-12;

/// Reads a recording for a robot of `dof` joints named `robot`.
pub fn read_data(path: &Path, window: Option<usize>, dof: usize, robot: &str) -> Result<Data, CsvError> {
    let table = csv::read_selected(path, |c| trajectory::is_trajectory_column(c) || tau_column(c).is_some())?;
    if let Some(k) = table.columns.iter().filter_map(|c| tau_column(c)).find(|k| *k > dof) {
        return Err(CsvError::Invalid {
            path: path.to_path_buf(),
            line: table.header_line,
            message: format!("column `tau{k}`: the robot `{robot}` has {dof} moving joints (tau1..tau{dof})"),
        });
    }
    let itau: Vec<usize> = csv::numbered("tau", dof).iter().map(|c| table.require(c)).collect::<Result<_, _>>()?;
    let tau: Vec<Vec<f64>> = table.rows.iter().map(|r| itau.iter().map(|i| r[*i]).collect()).collect();
    let tr = trajectory::from_table(&table, window, dof, robot)?;
    drop(table);
    let trajectory::Trajectory { t, q, mut qd, mut qdd, qd_given, qdd_given, window } = tr;
    // A joint whose position never changes has q̇ = q̈ = 0 exactly, not the
    // fit's rounding noise (whose sign would make a Coulomb column of ±1).
    for j in 0..dof {
        let (lo, hi) = q.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| (lo.min(x[j]), hi.max(x[j])));
        if hi - lo <= STILL * hi.abs().max(lo.abs()).max(1.0) {
            if !qd_given {
                qd.iter_mut().for_each(|x| x[j] = 0.0);
            }
            if !qdd_given {
                qdd.iter_mut().for_each(|x| x[j] = 0.0);
            }
        }
    }
    Ok(Data { qd_given, qdd_given, window, t, q, qd, qdd, tau })
}

/// The problem: the robot, its base parameters, the data and the unknowns.
pub struct Problem {
    /// The robot as loaded.
    pub mb: MultiBody,
    /// Its base parameters.
    pub base: BaseParameters,
    /// Whether friction is identified.
    pub friction: bool,
    /// The data.
    pub data: Data,
    /// The data's file.
    pub path: PathBuf,
    /// The `--tip` of the request.
    pub tip: Option<String>,
    /// The `--lock`s of the request.
    pub lock: Vec<String>,
}

impl Problem {
    /// The number of unknowns: `NB` (+ `2 N`).
    pub fn unknowns(&self) -> usize {
        self.base.len() + if self.friction { 2 * self.mb.dof() } else { 0 }
    }

    /// The columns summed: the base parameters and `q̇_j`, `sign(q̇_j)` per
    /// joint, whether or not friction is identified (the hints use them).
    pub fn columns(&self) -> usize {
        self.base.len() + 2 * self.mb.dof()
    }

    /// An unknown's name: a base parameter's, or `Fv(joint)` / `Fc(joint)`.
    pub fn unknown_name(&self, k: usize) -> String {
        let nb = self.base.len();
        if k < nb {
            self.base.names[k].clone()
        } else {
            let j = (k - nb) / 2;
            format!("{}({})", if (k - nb) % 2 == 0 { "Fv" } else { "Fc" }, self.mb.bodies[j].name)
        }
    }

    /// The error for the unexcited directions `poor` (unknowns, relative
    /// eigenvalue).
    pub fn poorly_excited(&self, poor: &[solve::Unexcited]) -> IdentifyError {
        IdentifyError::PoorExcitation { path: self.path.clone(), message: poorly_excited_message(self, poor) }
    }
}

/// What `identify` found.
#[derive(Clone, Debug)]
pub struct Report {
    /// The file written.
    pub identified: Identified,
    /// The weighted least-squares solution.
    pub solution: solve::Solution,
    /// The consistent fit (unless `--unconstrained`).
    pub consistent: Option<consistent::Consistent>,
    /// The text printed.
    pub summary: String,
    /// Every file written.
    pub written: Vec<PathBuf>,
}

/// Runs `identify`: nothing is written unless every check passes.
pub fn run(req: &Request) -> Result<Report, Error> {
    let out = req.out.clone().unwrap_or_else(|| req.data.with_file_name("identified.toml"));
    if out.extension().is_none_or(|e| e != "toml") {
        return Err(IdentifyError::NotToml { path: out }.into());
    }
    crate::output::check_file(&out, Some(&req.data))?;
    // The description's friction is subtracted unless `--friction` identifies it.
    let shown = if req.friction { crate::robot::Shown::NoFriction } else { crate::robot::Shown::All };
    let mb = robot(&req.robot, req.tip.as_deref(), &req.lock, shown)?;
    let data = read_data(&req.data, req.window, mb.dof(), &mb.name)?;
    let base = BaseParameters::of(&mb);
    let pb = Problem {
        mb,
        base,
        friction: req.friction,
        data,
        path: req.data.clone(),
        tip: req.tip.clone(),
        lock: req.lock.clone(),
    };
    let samples = pb.data.t.len();
    if pb.unknowns() == 0 {
        return Err(IdentifyError::NothingToIdentify { robot: pb.mb.name.clone(), dof: pb.mb.dof() }.into());
    }
    if samples < pb.unknowns() {
        return Err(IdentifyError::TooFewSamples { path: req.data.clone(), samples, unknowns: pb.unknowns() }.into());
    }
    let done = std::sync::atomic::AtomicUsize::new(0);
    // A fixed number of slices, whatever the machine's cores: the sums, and
    // so the identified values, are the same everywhere.
    let threads = solve::SLICES;
    let all = if samples >= 1_000_000 {
        report::with_progress(samples, &done, || solve::accumulate(&pb, threads, &done))
    } else {
        solve::accumulate(&pb, threads, &done)
    };
    let normals: Vec<lsq::Normal> = all.iter().map(|n| n.leading(pb.unknowns())).collect();
    let solution = solve::solve(&pb, &normals)?;
    let consistent = (!req.unconstrained).then(|| consistent::fit(&pb, &normals, &solution.weights, &solution.theta));
    let identified = identified(&pb, &solution, consistent.as_ref());
    let shown = match &consistent {
        Some(c) => solve::Solution { theta: c.theta.clone(), rms: c.rms.clone(), ..solution.clone() },
        None => solution.clone(),
    };
    let figure = report::figure(&pb, &shown);
    let stem = out.file_stem().map_or_else(|| "identified".into(), |s| s.to_string_lossy().into_owned());
    let dir = out.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    let text =
        identified.to_toml().map_err(|e| IdentifyError::Serialize { path: out.clone(), message: e.to_string() })?;
    kanegen_codegen::write_atomic(&out, text.as_bytes()).map_err(Error::io(&out))?;
    // The figure after the result; if it cannot be written, neither is kept.
    let mut written: Vec<PathBuf> = match crate::plot::write(&figure, dir, &format!("{stem}_fit")) {
        Ok(files) => files.to_vec(),
        Err(e) => {
            let _ = std::fs::remove_file(&out);
            return Err(e.into());
        }
    };
    written.push(out);
    let mut summary = report::summary(&pb, &req.data, &solution, threads, &written);
    summary.push_str(&report::comparison(&pb, &solution, consistent.as_ref()));
    if !pb.friction {
        summary.push_str(&hints::friction(&pb, &all, &solution.theta));
    }
    Ok(Report { identified, solution, consistent, summary, written })
}

/// The file's contents: the consistent fit's base parameters, bodies and
/// friction when there is one (with the least squares' %σ), else the
/// least squares'.
fn identified(pb: &Problem, s: &solve::Solution, c: Option<&consistent::Consistent>) -> Identified {
    let nb = pb.base.len();
    let theta = c.map_or(&s.theta, |c| &c.theta);
    let percent = |k: usize| 100.0 * s.sigma[k] / theta[k].abs();
    Identified {
        robot: pb.mb.name.clone(),
        tip: pb.tip.clone(),
        lock: pb.lock.clone(),
        fit: Some(if c.is_some() { "consistent" } else { "unconstrained" }.to_string()),
        base: (0..nb)
            .map(|k| BaseValue { name: pb.base.names[k].clone(), value: theta[k], sigma_percent: percent(k) })
            .collect(),
        body: c.map_or_else(Vec::new, |c| {
            pb.mb.bodies.iter().zip(c.pi.chunks(10)).map(|(b, p)| BodyParameters::of(&b.name, p)).collect()
        }),
        friction: if pb.friction {
            pb.mb
                .bodies
                .iter()
                .enumerate()
                .map(|(j, b)| JointFriction {
                    joint: b.name.clone(),
                    viscous: theta[nb + 2 * j],
                    coulomb: theta[nb + 2 * j + 1],
                })
                .collect()
        } else {
            Vec::new()
        },
    }
}
