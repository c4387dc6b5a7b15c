//! `kanegen torques`: a user's joint trajectory through the generated UR10
//! model — the torques it needs, the flange path, and each joint's margin to
//! its position, velocity and torque limits, with every violating sample
//! flagged.
//!
//! # Input
//!
//! A CSV file with a header: `t,q1..q6` (s, rad), optionally `qd1..qd6`
//! (rad/s) and `qdd1..qdd6` (rad/s²), in any column order; other columns
//! are ignored and may hold any text (fields are split at commas, without
//! quoting); blank lines and lines starting with `#` are skipped. Time
//! must increase strictly (the steps need not be equal).
//!
//! # Differentiation
//!
//! Missing velocities and accelerations come from a centred local
//! quadratic least-squares fit (Savitzky–Golay smoothing, generalised to
//! uneven time steps): at each sample, `q(t) ≈ a + b (t − tᵢ) + c (t − tᵢ)²`
//! is fitted to the `W` samples centred on it (default `W` = 5; the window
//! is shifted inward at the first and last `W/2` samples), and `q̇ᵢ = b`,
//! `q̈ᵢ = 2c`. The fit is exact for quadratics; for smooth motions at step
//! `h` its errors are O(h²), and it averages out sample noise. If only
//! `qd` is given, `q̈` is the fitted slope of `qd`.
//!
//! # Output
//!
//! One row per input sample: `t`, `tau1..tau6` (N·m), `x,y,z` (flange
//! position in the base frame, m), `qd1..qd6` and `qdd1..qdd6` as used,
//! then `pos_margin1..6` (rad to the nearer position limit),
//! `vel_margin1..6` (rad/s), `tau_margin1..6` (N·m) — negative means
//! violated — and `violations`, the violated limits of that sample
//! (`q2 qd5 tau1`; empty when none). The whole file is built in memory and
//! written to a temporary file that is renamed into place, so an error
//! never leaves a partial output.

use crate::csv::{self, CsvError, Table};
use crate::error::Error;
use crate::linalg::{self, Lu, V6};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use ur10_generated as ur10;

/// A trajectory read from a file.
#[derive(Clone, Debug)]
pub struct Trajectory {
    /// Sample times (s).
    pub t: Vec<f64>,
    /// Joint positions (rad).
    pub q: Vec<V6>,
    /// Joint velocities (rad/s), given or differentiated.
    pub qd: Vec<V6>,
    /// Joint accelerations (rad/s²), given or differentiated.
    pub qdd: Vec<V6>,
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
    /// Joint torques (N·m).
    pub tau: V6,
    /// Flange position (m).
    pub p: [f64; 3],
    /// Distance to the nearer position limit (rad).
    pub pos_margin: V6,
    /// `v_max − |q̇|` (rad/s).
    pub vel_margin: V6,
    /// `τ_max − |τ|` (N·m).
    pub tau_margin: V6,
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
}

fn names(prefix: &str) -> Vec<String> {
    csv::numbered(prefix, 6)
}

/// Reads and validates a trajectory table; differentiates what is missing.
pub fn from_table(table: &Table, window: usize) -> Result<Trajectory, CsvError> {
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
    let pick = |idx: &[usize]| -> Vec<V6> { table.rows.iter().map(|r| std::array::from_fn(|i| r[idx[i]])).collect() };
    let q = pick(&iq);
    let needs_fit = iqd.is_none() || iqdd.is_none();
    if window < 3 || window % 2 == 0 {
        return Err(CsvError::Invalid {
            path: table.path.clone(),
            line: table.header_line,
            message: format!("the differentiation window must be odd and at least 3, not {window}"),
        });
    }
    if needs_fit && t.len() < 3 {
        return Err(CsvError::Invalid {
            path: table.path.clone(),
            line: *table.lines.last().unwrap_or(&table.header_line),
            message: format!(
                "{} sample(s): differentiating q needs at least 3 (or give qd1..qd6 and qdd1..qdd6)",
                t.len()
            ),
        });
    }
    // The largest odd window that fits.
    let w = window.min(if t.len() % 2 == 1 { t.len() } else { t.len() - 1 }).max(3);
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
    for k in 0..t.len() {
        for (what, v) in [("qd", &qd[k]), ("qdd", &qdd[k])] {
            if let Some(i) = v.iter().position(|x| !x.is_finite()) {
                return Err(CsvError::Invalid {
                    path: table.path.clone(),
                    line: table.lines[k],
                    message: format!("{what}{} is not finite ({}): are the time steps too small?", i + 1, v[i]),
                });
            }
        }
    }
    Ok(Trajectory { t, q, qd, qdd, qd_given, qdd_given, window: w })
}

/// The centred quadratic least-squares fit of [the module docs](self):
/// first and second derivatives of `y` at every sample, window `w` (odd,
/// at most `t.len()`, at least 3).
pub fn differentiate(t: &[f64], y: &[V6], w: usize) -> (Vec<V6>, Vec<V6>) {
    let n = t.len();
    let half = w / 2;
    let mut d1 = Vec::with_capacity(n);
    let mut d2 = Vec::with_capacity(n);
    for i in 0..n {
        let lo = i.saturating_sub(half).min(n - w);
        let span = t[lo + w - 1] - t[lo];
        // Normal equations of the fit in the scaled time s = (t − tᵢ)/span.
        let mut a = [[0.0; 3]; 3];
        let mut b = [[0.0; 3]; 6];
        for k in lo..lo + w {
            let s = (t[k] - t[i]) / span;
            let phi = [1.0, s, s * s];
            for r in 0..3 {
                for c in 0..3 {
                    a[r][c] += phi[r] * phi[c];
                }
                for j in 0..6 {
                    b[j][r] += phi[r] * y[k][j];
                }
            }
        }
        // The normal matrix is positive definite for three or more distinct
        // times. It is factored once for all six joints; the substitution
        // is unchecked, and `from_table` refuses derivatives that are not
        // finite.
        let normal = Lu::new(&a);
        let mut first = [0.0; 6];
        let mut second = [0.0; 6];
        for j in 0..6 {
            let c = normal.substitute(&b[j]);
            first[j] = c[1] / span;
            second[j] = 2.0 * c[2] / (span * span);
        }
        d1.push(first);
        d2.push(second);
    }
    (d1, d2)
}

/// Torques, flange position and margins at one sample.
pub fn evaluate(q: &V6, qd: &V6, qdd: &V6) -> Sample {
    let tau = ur10::torques(q, qd, qdd);
    let tf = ur10::forward_kinematics(q);
    let pos_margin: V6 = std::array::from_fn(|i| {
        let [lo, hi] = ur10::POSITION_LIMITS[i];
        (q[i] - lo).min(hi - q[i])
    });
    let vel_margin: V6 = std::array::from_fn(|i| ur10::VELOCITY_LIMITS[i] - qd[i].abs());
    let tau_margin: V6 = std::array::from_fn(|i| ur10::TORQUE_LIMITS[i] - tau[i].abs());
    let mut violations = Vec::new();
    for (prefix, m) in [("q", &pos_margin), ("qd", &vel_margin), ("tau", &tau_margin)] {
        for (i, v) in m.iter().enumerate() {
            // A NaN margin counts as a violation too.
            if v.is_nan() || *v < 0.0 {
                violations.push(format!("{prefix}{}", i + 1));
            }
        }
    }
    Sample { tau, p: [tf[0][3], tf[1][3], tf[2][3]], pos_margin, vel_margin, tau_margin, violations }
}

/// The output CSV text.
pub fn format_output(tr: &Trajectory, samples: &[Sample]) -> String {
    let mut cols = vec!["t".to_string()];
    cols.extend(names("tau"));
    cols.extend(["x", "y", "z"].map(String::from));
    for p in ["qd", "qdd", "pos_margin", "vel_margin", "tau_margin"] {
        cols.extend(names(p));
    }
    cols.push("violations".into());
    let mut out = cols.join(",");
    out.push('\n');
    for (k, s) in samples.iter().enumerate() {
        let nums = std::iter::once(tr.t[k])
            .chain(s.tau)
            .chain(s.p)
            .chain(tr.qd[k])
            .chain(tr.qdd[k])
            .chain(s.pos_margin)
            .chain(s.vel_margin)
            .chain(s.tau_margin);
        for v in nums {
            let _ = write!(out, "{v},");
        }
        out.push_str(&s.violations.join(" "));
        out.push('\n');
    }
    out
}

/// `t`, `q1..q6`, `qd1..qd6`, `qdd1..qdd6`: the columns the tool reads
/// (the others are ignored and may hold any text).
pub fn is_trajectory_column(name: &str) -> bool {
    let joint = |rest: &str| matches!(rest, "1" | "2" | "3" | "4" | "5" | "6");
    name == "t"
        || name.strip_prefix("qdd").is_some_and(joint)
        || name.strip_prefix("qd").is_some_and(joint)
        || name.strip_prefix('q').is_some_and(joint)
}

/// `dir/stem_torques.csv` for `dir/stem.csv`.
pub fn default_output(input: &Path) -> PathBuf {
    let stem = input.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_else(|| "trajectory".into());
    input.with_file_name(format!("{stem}_torques.csv"))
}

/// Runs the tool: reads `input`, writes the output CSV (atomically) and
/// returns the report.
pub fn run(input: &Path, out: Option<&Path>, window: usize) -> Result<Report, Error> {
    if window < 3 || window % 2 == 0 {
        return Err(Error::Option(format!("--window must be odd and at least 3, not {window}")));
    }
    let table = csv::read_selected(input, is_trajectory_column)?;
    let tr = from_table(&table, window)?;
    let out = out.map(Path::to_path_buf).unwrap_or_else(|| default_output(input));
    if same_file(input, &out) {
        return Err(Error::Io {
            path: out,
            source: std::io::Error::new(std::io::ErrorKind::InvalidInput, "the output would overwrite the input"),
        });
    }
    let samples: Vec<Sample> = (0..tr.t.len()).map(|k| evaluate(&tr.q[k], &tr.qd[k], &tr.qdd[k])).collect();
    let text = format_output(&tr, &samples);
    kanegen_codegen::write_atomic(&out, text.as_bytes()).map_err(Error::io(&out))?;
    let summary = summarise(&table, &tr, &samples, &out);
    Ok(Report { trajectory: tr, samples, out, summary })
}

fn same_file(a: &Path, b: &Path) -> bool {
    match (a.canonicalize(), b.canonicalize()) {
        (Ok(a), Ok(b)) => a == b,
        _ => false,
    }
}

fn summarise(table: &Table, tr: &Trajectory, samples: &[Sample], out: &Path) -> String {
    let mut s = String::new();
    let n = tr.t.len();
    let _ = writeln!(s, "{}: {n} samples, t = {} .. {} s", table.path.display(), tr.t[0], tr.t[n - 1]);
    let how = |given: bool| {
        if given {
            "from the file".to_string()
        } else {
            format!("centred quadratic fit over {} samples", tr.window)
        }
    };
    let _ = writeln!(s, "  velocities: {}; accelerations: {}", how(tr.qd_given), how(tr.qdd_given));
    let _ = writeln!(
        s,
        "  joint  name      peak |tau| (N·m)  tau margin (N·m)  min pos margin (rad)  min vel margin (rad/s)"
    );
    let peaks = linalg::peak_abs(samples.iter().map(|x| &x.tau));
    for i in 0..6 {
        let peak = peaks[i];
        let min = |f: &dyn Fn(&Sample) -> f64| samples.iter().map(f).fold(f64::INFINITY, f64::min);
        let _ = writeln!(
            s,
            "  {:<5}  {:<8}  {:>16.3}  {:>16.3}  {:>20.4}  {:>22.4}",
            i + 1,
            ur10::JOINT_NAMES[i],
            peak,
            min(&|x| x.tau_margin[i]),
            min(&|x| x.pos_margin[i]),
            min(&|x| x.vel_margin[i])
        );
    }
    let flagged: Vec<usize> = (0..n).filter(|&k| !samples[k].violations.is_empty()).collect();
    match flagged.first() {
        None => {
            let _ = writeln!(s, "  all samples within the position, velocity and torque limits");
        }
        Some(&k) => {
            let _ = writeln!(
                s,
                "  LIMITS VIOLATED at {} of {n} samples; first at t = {} s (line {}): {}",
                flagged.len(),
                tr.t[k],
                table.lines[k],
                samples[k].violations.join(" ")
            );
        }
    }
    let _ = writeln!(s, "  wrote {}", out.display());
    s
}
