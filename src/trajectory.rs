//! `kanegen torques`: a user's joint trajectory through a robot model —
//! the torques it needs, the tip path, and each joint's margin to its
//! position, velocity and torque limits, with every violating sample
//! flagged. The robot is the generated UR10 unless `--robot` names a file
//! ([`crate::arm`]). With `--parameters identified.toml` (of `kanegen
//! identify`, [`crate::identified`]) the torques are the identified model's,
//! `τ = Y_b π_B + F_v q̇ + F_c sign(q̇) + I_a q̈`, through the recursive
//! reference with `BaseParameters::standard_of(π_B)` and the identified
//! friction (the description's when the file has none).
//!
//! # Input
//!
//! A CSV file with a header: `t,q1..qN` (s, rad or m), optionally
//! `qd1..qdN` (rad/s) and `qdd1..qddN` (rad/s²), in any column order, N
//! being the robot's number of moving joints (6 for the UR10); a file with
//! another number of joint columns is an error naming both counts. Other
//! columns are ignored and may hold any text (fields are split at commas,
//! without quoting); blank lines and lines starting with `#` are skipped.
//! Time must increase strictly (the steps need not be equal).
//!
//! # Differentiation
//!
//! Missing velocities and accelerations come from a centred local
//! quadratic least-squares fit (Savitzky–Golay smoothing, generalised to
//! uneven time steps): at each sample, `q(t) ≈ a + b (t − tᵢ) + c (t − tᵢ)²`
//! is fitted to the `W` samples centred on it (default `W` = 5, or the
//! largest odd number of samples the file has if fewer; the window is
//! shifted inward at the first and last `W/2` samples), and `q̇ᵢ = b`,
//! `q̈ᵢ = 2c`. A `W` given with `--window` larger than the trajectory is an
//! error. The fit is exact for quadratics; for smooth motions at step `h`
//! its errors are O(h²), and it averages out sample noise. If only `qd` is
//! given, `q̈` is the fitted slope of `qd`.
//!
//! # Output
//!
//! One row per input sample; `docs/cli.md` ("Output columns") describes
//! every column, its unit and the margins' signs.
//! The whole file is built in memory and written to a temporary file that
//! is renamed into place, so an error never leaves a partial output.

mod report;

pub use report::degrees_hint;

use crate::arm::{Arm, MAX_ABS_POSITION};
use crate::csv::{self, CsvError, Table};
use crate::error::Error;
use crate::linalg::Lu;
use crate::number::{exact, sig4};
use std::path::{Path, PathBuf};

/// A trajectory read from a file.
#[derive(Clone, Debug)]
pub struct Trajectory {
    /// Sample times (s).
    pub t: Vec<f64>,
    /// Joint positions (rad or m), one vector of N per sample.
    pub q: Vec<Vec<f64>>,
    /// Joint velocities, given or differentiated.
    pub qd: Vec<Vec<f64>>,
    /// Joint accelerations, given or differentiated.
    pub qdd: Vec<Vec<f64>>,
    /// Whether `qd` came from the file.
    pub qd_given: bool,
    /// Whether `qdd` came from the file.
    pub qdd_given: bool,
    /// The window of the differentiating fit actually used.
    pub window: usize,
}

/// One output sample.
#[derive(Clone, Debug)]
pub struct Sample {
    /// Joint torques (N·m or N).
    pub tau: Vec<f64>,
    /// Tip position (m).
    pub p: [f64; 3],
    /// Distance to the nearer position limit (rad or m).
    pub pos_margin: Vec<f64>,
    /// `v_max − |q̇|`.
    pub vel_margin: Vec<f64>,
    /// `τ_max − |τ|`.
    pub tau_margin: Vec<f64>,
    /// Violated limits, e.g. `["q2", "tau1"]`.
    pub violations: Vec<String>,
}

/// What `kanegen torques` produced.
#[derive(Clone, Debug)]
pub struct Report {
    /// The input trajectory.
    pub trajectory: Trajectory,
    /// One result per sample.
    pub samples: Vec<Sample>,
    /// The output file.
    pub out: PathBuf,
    /// The text printed on success.
    pub summary: String,
    /// The number of samples that violate a limit.
    pub violating: usize,
}

/// What `kanegen torques` was asked to do.
#[derive(Clone, Debug, Default)]
pub struct Request {
    /// The input trajectory.
    pub trajectory: PathBuf,
    /// The output CSV (default: [`default_output`]).
    pub out: Option<PathBuf>,
    /// `--window`: samples in the differentiating fit (default 5, shrunk
    /// to the trajectory when it is shorter; one given here is not).
    pub window: Option<usize>,
    /// The robot file; the generated UR10 when `None`.
    pub robot: Option<PathBuf>,
    /// The tip link (with `robot`).
    pub tip: Option<String>,
    /// `JOINT=VALUE` locks (with `robot`).
    pub lock: Vec<String>,
    /// An `identified.toml` to predict with ([`crate::identified`]).
    pub parameters: Option<PathBuf>,
    /// Use `parameters` even if no physical robot has them (with a warning).
    pub allow_inconsistent: bool,
}

/// The default differentiation window.
pub const DEFAULT_WINDOW: usize = 5;

/// The joint number of a column `q<k>`, `qd<k>` or `qdd<k>` (`k ≥ 1`, no
/// leading zero), with the prefix.
fn joint_column(name: &str) -> Option<(&'static str, usize)> {
    let number = |rest: &str| -> Option<usize> {
        let ok = !rest.is_empty() && !rest.starts_with('0') && rest.bytes().all(|b| b.is_ascii_digit());
        ok.then(|| rest.parse().ok()).flatten()
    };
    ["qdd", "qd", "q"].into_iter().find_map(|p| name.strip_prefix(p).and_then(number).map(|k| (p, k)))
}

/// Reads and validates a trajectory table for a robot of `dof` joints
/// (`robot` names it in errors); differentiates what is missing with the
/// window `window` (`None`: [`DEFAULT_WINDOW`], shrunk to fit).
pub fn from_table(table: &Table, window: Option<usize>, dof: usize, robot: &str) -> Result<Trajectory, CsvError> {
    let invalid = |line: usize, message: String| CsvError::Invalid { path: table.path.clone(), line, message };
    let joints: Vec<(&str, usize)> = table.columns.iter().filter_map(|c| joint_column(c)).collect();
    let q_max = joints.iter().filter(|(p, _)| *p == "q").map(|(_, k)| *k).max().unwrap_or(0);
    let hint = if robot == "ur10" { "; name another robot with --robot ROBOT.{toml,urdf}" } else { "" };
    if q_max != dof && q_max > 0 {
        let q_count = joints.iter().filter(|(p, _)| *p == "q").count();
        return Err(invalid(
            table.header_line,
            format!(
                "the file has {q_count} joint columns (q1..q{q_max}), but the robot `{robot}` has {dof} moving \
                 joints (q1..q{dof}){hint}"
            ),
        ));
    }
    if let Some(&(p, k)) = joints.iter().find(|(_, k)| *k > dof) {
        return Err(invalid(
            table.header_line,
            format!("column `{p}{k}`: the robot `{robot}` has {dof} moving joints ({p}1..{p}{dof}){hint}"),
        ));
    }
    let names = |prefix: &str| csv::numbered(prefix, dof);
    let it = table.require("t")?;
    let iq: Vec<usize> = names("q").iter().map(|n| table.require(n)).collect::<Result<_, _>>()?;
    let iqd = table.group(&names("qd"))?;
    let iqdd = table.group(&names("qdd"))?;
    let t: Vec<f64> = table.rows.iter().map(|r| r[it]).collect();
    for k in 1..t.len() {
        if t[k] <= t[k - 1] {
            return Err(CsvError::TimeNotIncreasing {
                path: table.path.clone(),
                line: table.lines[k],
                t: t[k],
                previous: t[k - 1],
                previous_line: table.lines[k - 1],
            });
        }
    }
    let pick =
        |idx: &[usize]| -> Vec<Vec<f64>> { table.rows.iter().map(|r| idx.iter().map(|&i| r[i]).collect()).collect() };
    let q = pick(&iq);
    for (k, qk) in q.iter().enumerate() {
        if let Some(i) = qk.iter().position(|x| x.abs() > MAX_ABS_POSITION) {
            return Err(invalid(
                table.lines[k],
                format!(
                    "q{} = {}: beyond the bound |q| <= {MAX_ABS_POSITION:e} (rad or m) of a joint position",
                    i + 1,
                    sig4(qk[i])
                ),
            ));
        }
    }
    let needs_fit = iqd.is_none() || iqdd.is_none();
    let asked = window.unwrap_or(DEFAULT_WINDOW);
    if asked < 3 || asked % 2 == 0 {
        return Err(invalid(
            table.header_line,
            format!("the differentiation window must be odd and at least 3, not {asked}"),
        ));
    }
    let n = t.len();
    let last_line = *table.lines.last().unwrap_or(&table.header_line);
    if needs_fit && n < 3 {
        return Err(invalid(
            last_line,
            format!("{n} sample(s): differentiating q needs at least 3 (or give qd1..qd{dof} and qdd1..qdd{dof})"),
        ));
    }
    if needs_fit && window.is_some_and(|w| w > n) {
        return Err(invalid(
            last_line,
            format!("--window {asked} is larger than the trajectory ({n} samples): the window must fit in it"),
        ));
    }
    // The default window shrinks to the largest odd one that fits.
    let w = asked.min(if n % 2 == 1 { n } else { n - 1 }).max(3);
    let (qd, qd_given) = match &iqd {
        Some(idx) => (pick(idx), true),
        None => (differentiate(&t, &q, w).0, false),
    };
    let (qdd, qdd_given) = match (&iqdd, qd_given) {
        (Some(idx), _) => (pick(idx), true),
        (None, true) => (differentiate(&t, &qd, w).0, false),
        (None, false) => (differentiate(&t, &q, w).1, false),
    };
    // Differentiating over vanishing time steps can overflow: refuse the
    // sample rather than report NaN torques.
    for k in 0..n {
        for (what, v) in [("qd", &qd[k]), ("qdd", &qdd[k])] {
            if let Some(i) = v.iter().position(|x| !x.is_finite()) {
                return Err(invalid(
                    table.lines[k],
                    format!("{what}{} is not finite ({}): are the time steps too small?", i + 1, v[i]),
                ));
            }
        }
    }
    Ok(Trajectory { t, q, qd, qdd, qd_given, qdd_given, window: w })
}

/// The centred quadratic least-squares fit of [the module docs](self):
/// first and second derivatives of `y` (one vector per sample, all of one
/// length) at every sample, window `w` (odd, at most `t.len()`, at least 3).
pub fn differentiate(t: &[f64], y: &[Vec<f64>], w: usize) -> (Vec<Vec<f64>>, Vec<Vec<f64>>) {
    let n = t.len();
    let dim = y.first().map_or(0, Vec::len);
    let half = w / 2;
    let mut d1 = Vec::with_capacity(n);
    let mut d2 = Vec::with_capacity(n);
    for i in 0..n {
        let lo = i.saturating_sub(half).min(n - w);
        let span = t[lo + w - 1] - t[lo];
        // Normal equations of the fit in the scaled time s = (t − tᵢ)/span.
        let mut a = [[0.0; 3]; 3];
        let mut b = vec![[0.0; 3]; dim];
        for k in lo..lo + w {
            let s = (t[k] - t[i]) / span;
            let phi = [1.0, s, s * s];
            for r in 0..3 {
                for c in 0..3 {
                    a[r][c] += phi[r] * phi[c];
                }
                for j in 0..dim {
                    b[j][r] += phi[r] * y[k][j];
                }
            }
        }
        // The normal matrix is positive definite for three or more distinct
        // times. It is factored once for all joints; the substitution is
        // unchecked, and `from_table` refuses derivatives that are not
        // finite.
        let normal = Lu::new(&a);
        let (first, second): (Vec<f64>, Vec<f64>) = b
            .iter()
            .map(|bj| {
                let c = normal.substitute(bj);
                (c[1] / span, 2.0 * c[2] / (span * span))
            })
            .unzip();
        d1.push(first);
        d2.push(second);
    }
    (d1, d2)
}

/// Torques, tip position and margins at one sample.
pub fn evaluate(arm: &Arm, q: &[f64], qd: &[f64], qdd: &[f64]) -> Sample {
    let tau = arm.torques(q, qd, qdd);
    let n = arm.dof();
    let pos_margin: Vec<f64> = (0..n)
        .map(|i| {
            let [lo, hi] = arm.position_limits[i];
            (q[i] - lo).min(hi - q[i])
        })
        .collect();
    let vel_margin: Vec<f64> = (0..n).map(|i| arm.velocity_limits[i] - qd[i].abs()).collect();
    let tau_margin: Vec<f64> = (0..n).map(|i| arm.torque_limits[i] - tau[i].abs()).collect();
    let mut violations = Vec::new();
    for (prefix, m) in [("q", &pos_margin), ("qd", &vel_margin), ("tau", &tau_margin)] {
        for (i, v) in m.iter().enumerate() {
            // A NaN margin counts as a violation too.
            if v.is_nan() || *v < 0.0 {
                violations.push(format!("{prefix}{}", i + 1));
            }
        }
    }
    Sample { p: arm.tip_position(q), tau, pos_margin, vel_margin, tau_margin, violations }
}

/// Refuses a sample whose torques or tip position are not finite (NaN or
/// infinite: velocities or accelerations too large for `f64`), naming its
/// line, rather than writing NaN to the output.
pub fn check_finite(table: &Table, tr: &Trajectory, samples: &[Sample]) -> Result<(), CsvError> {
    for (k, s) in samples.iter().enumerate() {
        let named = s.tau.iter().enumerate().map(|(i, v)| (format!("tau{}", i + 1), *v));
        let tip = ["x", "y", "z"].iter().zip(&s.p).map(|(n, v)| (n.to_string(), *v));
        if let Some((name, v)) = named.chain(tip).find(|(_, v)| !v.is_finite()) {
            return Err(CsvError::Invalid {
                path: table.path.clone(),
                line: table.lines[k],
                message: format!(
                    "{name} is {v} at t = {} s: the model gives no finite result for this sample (are q, qd or \
                     qdd far too large?)",
                    sig4(tr.t[k])
                ),
            });
        }
    }
    Ok(())
}

/// The output CSV text.
pub fn format_output(tr: &Trajectory, samples: &[Sample]) -> String {
    let dof = tr.q.first().map_or(0, Vec::len);
    let mut cols = vec!["t".to_string()];
    cols.extend(csv::numbered("tau", dof));
    cols.extend(["x", "y", "z"].map(String::from));
    for p in ["qd", "qdd", "pos_margin", "vel_margin", "tau_margin"] {
        cols.extend(csv::numbered(p, dof));
    }
    cols.push("violations".into());
    let mut out = cols.join(",");
    out.push('\n');
    for (k, s) in samples.iter().enumerate() {
        let nums = std::iter::once(&tr.t[k])
            .chain(&s.tau)
            .chain(&s.p)
            .chain(&tr.qd[k])
            .chain(&tr.qdd[k])
            .chain(&s.pos_margin)
            .chain(&s.vel_margin)
            .chain(&s.tau_margin);
        for &v in nums {
            exact(&mut out, v);
            out.push(',');
        }
        out.push_str(&s.violations.join(" "));
        out.push('\n');
    }
    out
}

/// `t`, `q<k>`, `qd<k>`, `qdd<k>` (`k ≥ 1`): the columns the tool reads
/// (the others are ignored and may hold any text).
pub fn is_trajectory_column(name: &str) -> bool {
    name == "t" || joint_column(name).is_some()
}

/// `dir/stem_torques.csv` for `dir/stem.csv`.
pub fn default_output(input: &Path) -> PathBuf {
    let stem = input.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_else(|| "trajectory".into());
    input.with_file_name(format!("{stem}_torques.csv"))
}

/// The robot of a request: the file's (with its tip and locks), or the
/// generated UR10.
pub fn arm(req: &Request) -> Result<Arm, Error> {
    let locks = req
        .lock
        .iter()
        .map(|l| crate::lock::parse_lock(l).map_err(|e| Error::Option(e.to_string())))
        .collect::<Result<Vec<_>, _>>()?;
    if req.robot.is_none() && (req.tip.is_some() || !locks.is_empty()) {
        return Err(Error::Option("--tip and --lock need --robot ROBOT.{toml,urdf}".into()));
    }
    if let Some(file) = &req.parameters {
        let mb = match &req.robot {
            Some(path) => crate::robot::load(path, req.tip.as_deref(), &req.lock, crate::robot::Shown::NoFriction)?,
            None => kanegen_codegen::Config::new(kanegen_codegen::Robot::ur10()).multibody()?,
        };
        let (applied, model) =
            crate::identified::load(file, &mb, req.tip.as_deref(), &req.lock, req.allow_inconsistent)?;
        // The description's friction stays unless the file identified it.
        if let (Some(path), None) = (&req.robot, &model.friction) {
            crate::robot::print_warnings(path, &req.lock, crate::robot::Shown::OnlyFriction);
        }
        return Ok(Arm::from_multibody(applied).identified_from(file));
    }
    match &req.robot {
        Some(path) => {
            crate::robot::print_warnings(path, &req.lock, crate::robot::Shown::All);
            Ok(Arm::from_file(path, req.tip.as_deref(), &locks)?)
        }
        None => Ok(Arm::ur10()),
    }
}

/// Runs the tool: reads the input, writes the output CSV (atomically) and
/// returns the report.
pub fn run(req: &Request) -> Result<Report, Error> {
    if let Some(w) = req.window.filter(|w| *w < 3 || w % 2 == 0) {
        return Err(Error::Option(format!("--window must be odd and at least 3, not {w}")));
    }
    let input = &req.trajectory;
    let out = req.out.clone().unwrap_or_else(|| default_output(input));
    let arm = arm(req)?;
    let table = csv::read_selected(input, is_trajectory_column)?;
    crate::output::check_file(&out, Some(input))?;
    let tr = from_table(&table, req.window, arm.dof(), &arm.name)?;
    let samples: Vec<Sample> = (0..tr.t.len()).map(|k| evaluate(&arm, &tr.q[k], &tr.qd[k], &tr.qdd[k])).collect();
    check_finite(&table, &tr, &samples)?;
    let text = format_output(&tr, &samples);
    kanegen_codegen::write_atomic(&out, text.as_bytes()).map_err(Error::io(&out))?;
    let summary = report::summarise(&arm, &table, &tr, &samples, &out);
    let violating = samples.iter().filter(|s| !s.violations.is_empty()).count();
    Ok(Report { trajectory: tr, samples, out, summary, violating })
}
