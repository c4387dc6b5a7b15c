//! `kanegen excite ROBOT --out trajectory.csv`: a periodic excitation
//! trajectory for identification, for any arm.
//!
//! # The trajectory
//!
//! Each joint follows a finite Fourier series of `K` harmonics of `ω =
//! 2π / duration` ([`Fourier`]; Swevers, Ganseman, Tükel, De Schutter & Van
//! Brussel, *IEEE Trans. Robot. Autom.* 13(5), 1997), so position, velocity
//! and acceleration are periodic and a recording of whole periods can be
//! averaged. Its coefficients are then scaled, joint by joint, as far as
//! the tightest of three limits allows at every sample time (`--dt`):
//! `fraction` of the joint's position range, of its velocity limit, and of
//! its acceleration limit (the description has none: `--max-acceleration`,
//! default twice the velocity limit per second). The offset centres the
//! motion in the position range. Every joint starts, and being periodic
//! ends, at rest (`q̇ = q̈ = 0` at `t = 0`, [`at_rest`]): move the arm to
//! the first row's `q` before running it. A joint without position limits gets
//! `±π`, without a velocity limit 1 rad/s (m/s). Self-collision is not
//! checked.
//!
//! # The optimisation
//!
//! The coefficients minimise the condition number of the base regressor
//! ([`kanegen_codegen::parameters::base`]) stacked at [`POINTS`] evenly
//! spaced times of the period, its columns scaled to unit norm (as
//! `identify` reports it). The optimiser is a (1+1) evolution strategy with
//! Rechenberg's 1/5 success rule (Beyer & Schwefel, *Natural Computing*
//! 1, 2002), seeded: the first candidate is random (uniform coefficients),
//! each next one perturbs the best so far by Gaussian steps of a size that
//! grows by 1.5 after a success and shrinks by 1.5^(−1/4) after a failure.
//! Every candidate is scaled into the limits before it is judged.

use crate::identify::excitation::{gaussian, Fourier};
use crate::identify::lsq::eigen;
use kanegen_codegen::parameters::base::BaseParameters;
use kanegen_codegen::rng::SplitMix64;
use kanegen_codegen::{algo, MultiBody};
use std::fmt::Write as _;
use std::path::PathBuf;

/// The times of the period at which the regressor is stacked.
pub const POINTS: usize = 200;

/// The most samples `excite` writes (about 4 GB of CSV).
pub const MAX_SAMPLES: usize = 10_000_000;

/// `kanegen excite`'s options.
#[derive(Clone, Debug, clap::Args)]
pub struct Args {
    /// The robot description: `.toml` or `.urdf`.
    pub robot: PathBuf,
    /// The tip link (as for `generate`).
    #[arg(long)]
    pub tip: Option<String>,
    /// Lock a joint at a position (rad or m); repeatable.
    #[arg(long, value_name = "JOINT=VALUE")]
    pub lock: Vec<String>,
    /// The duration, one period (s).
    #[arg(long, default_value_t = 20.0)]
    pub duration: f64,
    /// Harmonics per joint.
    #[arg(long, default_value_t = 5)]
    pub harmonics: usize,
    /// The sample step (s).
    #[arg(long, default_value_t = 0.001)]
    pub dt: f64,
    /// The largest |q̈| of every joint (rad/s² or m/s²; default twice its velocity limit per second).
    #[arg(long)]
    pub max_acceleration: Option<f64>,
    /// The fraction of each limit the motion may use.
    #[arg(long, default_value_t = 0.9)]
    pub fraction: f64,
    /// Candidates the optimiser judges.
    #[arg(long, default_value_t = 150)]
    pub evaluations: usize,
    /// The optimiser's seed.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// The output CSV: `t,q1..qN,qd1..qdN,qdd1..qddN`.
    #[arg(long)]
    pub out: PathBuf,
}

/// One joint's limits for the excitation: position range, |q̇|, |q̈|.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bounds {
    /// `[lower, upper]` (rad or m).
    pub position: [f64; 2],
    /// Largest |q̇|.
    pub velocity: f64,
    /// Largest |q̈|.
    pub acceleration: f64,
}

/// Each joint's [`Bounds`] (see the module docs for the defaults).
pub fn bounds(mb: &MultiBody, max_acceleration: Option<f64>) -> Vec<Bounds> {
    mb.bodies
        .iter()
        .map(|b| {
            let velocity = b.limits.velocity.unwrap_or(1.0);
            Bounds {
                position: b.limits.position.unwrap_or([-std::f64::consts::PI, std::f64::consts::PI]),
                velocity,
                acceleration: max_acceleration.unwrap_or(2.0 * velocity),
            }
        })
        .collect()
}

/// The sample times `k·dt`, `k = 0..round(duration/dt)`.
pub fn times(duration: f64, dt: f64) -> Vec<f64> {
    let n = (duration / dt).round().max(1.0) as usize;
    (0..n).map(|k| k as f64 * dt).collect()
}

/// `f` with `q̇(0) = q̈(0) = 0` on every joint: `Σ_l a_l = 0` (the mean of
/// the `a_l` taken out) and `Σ_l l b_l = 0` (the component along `l`
/// taken out). The motion then starts, and being periodic ends, at rest.
pub fn at_rest(f: &Fourier) -> Fourier {
    let mut out = f.clone();
    for (a, b) in out.a.iter_mut().zip(out.b.iter_mut()) {
        let k = a.len() as f64;
        let mean = a.iter().sum::<f64>() / k;
        a.iter_mut().for_each(|c| *c -= mean);
        let (lb, ll) = b.iter().enumerate().fold((0.0, 0.0), |(lb, ll), (l, c)| {
            let l = (l + 1) as f64;
            (lb + l * c, ll + l * l)
        });
        b.iter_mut().enumerate().for_each(|(l, c)| *c -= lb / ll * (l + 1) as f64);
    }
    out
}

/// Each joint's extremes along a trajectory at some times.
pub struct Extremes {
    /// The smallest `q`.
    pub lo: Vec<f64>,
    /// The largest `q`.
    pub hi: Vec<f64>,
    /// The largest `|q̇|`.
    pub velocity: Vec<f64>,
    /// The largest `|q̈|`.
    pub acceleration: Vec<f64>,
}

/// The [`Extremes`] of `f` at the times `t`.
pub fn extremes(f: &Fourier, t: &[f64]) -> Extremes {
    let n = f.q0.len();
    let mut e = Extremes {
        lo: vec![f64::INFINITY; n],
        hi: vec![f64::NEG_INFINITY; n],
        velocity: vec![0.0; n],
        acceleration: vec![0.0; n],
    };
    for &tk in t {
        let (q, qd, qdd) = f.state(tk);
        for i in 0..n {
            e.lo[i] = e.lo[i].min(q[i]);
            e.hi[i] = e.hi[i].max(q[i]);
            e.velocity[i] = e.velocity[i].max(qd[i].abs());
            e.acceleration[i] = e.acceleration[i].max(qdd[i].abs());
        }
    }
    e
}

/// `f` scaled joint by joint to use `fraction` of the tightest limit at the
/// times `t`, centred in each position range (see the module docs).
pub fn fit_to_limits(f: &Fourier, limits: &[Bounds], fraction: f64, t: &[f64]) -> Fourier {
    let n = f.q0.len();
    let Extremes { lo, hi, velocity: v, acceleration: a } = extremes(&Fourier { q0: vec![0.0; n], ..f.clone() }, t);
    let mut out = f.clone();
    for i in 0..n {
        let [pl, pu] = limits[i].position;
        let ratio = |limit: f64, used: f64| if used > 0.0 { limit / used } else { f64::INFINITY };
        let s = ratio(fraction * (pu - pl), hi[i] - lo[i])
            .min(ratio(fraction * limits[i].velocity, v[i]))
            .min(ratio(fraction * limits[i].acceleration, a[i]));
        let s = if s.is_finite() { s } else { 0.0 };
        out.a[i].iter_mut().for_each(|c| *c *= s);
        out.b[i].iter_mut().for_each(|c| *c *= s);
        out.q0[i] = 0.5 * (pl + pu) - s * 0.5 * (lo[i] + hi[i]);
    }
    out
}

/// The condition number of the base regressor stacked at [`POINTS`] times
/// of `f`'s period, columns scaled to unit norm: `√(λ_max/λ_min)` of the
/// scaled normal matrix (∞ when a column is zero or it is singular).
pub fn condition(mb: &MultiBody, base: &BaseParameters, f: &Fourier) -> f64 {
    let p = base.len();
    let mut a = vec![vec![0.0; p]; p];
    let period = std::f64::consts::TAU / f.omega;
    for k in 0..POINTS {
        let (q, qd, qdd) = f.state(period * k as f64 / POINTS as f64);
        let y = algo::regressor(mb, &q, &qd, &qdd);
        for row in &y {
            let phi = base.columns(row);
            for r in 0..p {
                if phi[r] != 0.0 {
                    for c in r..p {
                        a[r][c] += phi[r] * phi[c];
                    }
                }
            }
        }
    }
    for r in 0..p {
        for c in 0..r {
            a[r][c] = a[c][r];
        }
    }
    if (0..p).any(|k| a[k][k].is_nan() || a[k][k] <= 0.0) {
        return f64::INFINITY;
    }
    let d: Vec<f64> = (0..p).map(|k| 1.0 / a[k][k].sqrt()).collect();
    let s: Vec<Vec<f64>> = (0..p).map(|r| (0..p).map(|c| d[r] * a[r][c] * d[c]).collect()).collect();
    let (values, _) = eigen(&s);
    let (lo, hi) = (values[0], values[p - 1]);
    if lo > 0.0 {
        (hi / lo).sqrt()
    } else {
        f64::INFINITY
    }
}

/// The optimised excitation and what it took.
#[derive(Clone, Debug)]
pub struct Excitation {
    /// The trajectory, within the limits.
    pub trajectory: Fourier,
    /// Its condition number.
    pub condition: f64,
    /// The first (random) candidate's condition number.
    pub random_condition: f64,
    /// Candidates judged.
    pub evaluations: usize,
}

/// Runs the optimiser (see the module docs) for `mb`.
pub fn optimise(mb: &MultiBody, args: &Args) -> Excitation {
    let n = mb.dof();
    let base = BaseParameters::of(mb);
    let limits = bounds(mb, args.max_acceleration);
    let t = times(args.duration, args.dt);
    let omega = std::f64::consts::TAU / args.duration;
    let k = args.harmonics.max(1);
    let mut rng = SplitMix64::new(args.seed);
    let judge = |f: &Fourier| {
        let fitted = fit_to_limits(&at_rest(f), &limits, args.fraction, &t);
        let c = condition(mb, &base, &fitted);
        (fitted, c)
    };
    let random = Fourier::random(n, k, omega, 1.0, 0.0, rng.next_u64(), &[]);
    let (mut best, mut best_c) = judge(&random);
    let random_condition = best_c;
    let mut step = 0.3;
    for _ in 1..args.evaluations.max(1) {
        let mut trial = best.clone();
        for i in 0..n {
            let size = trial.a[i].iter().chain(&trial.b[i]).fold(0.0_f64, |m, c| m.max(c.abs())).max(1e-9);
            for c in trial.a[i].iter_mut().chain(trial.b[i].iter_mut()) {
                *c += step * size * gaussian(&mut rng);
            }
        }
        let (fitted, c) = judge(&trial);
        if c < best_c {
            best = fitted;
            best_c = c;
            step *= 1.5;
        } else {
            step *= 1.5_f64.powf(-0.25);
        }
        step = step.clamp(1e-4, 2.0);
    }
    Excitation { trajectory: best, condition: best_c, random_condition, evaluations: args.evaluations.max(1) }
}

/// The CSV text of `f` at the times `t`: `t,q1..qN,qd1..qdN,qdd1..qddN`.
pub fn csv_text(f: &Fourier, t: &[f64]) -> String {
    let n = f.q0.len();
    let mut header = vec!["t".to_string()];
    for p in ["q", "qd", "qdd"] {
        header.extend(crate::csv::numbered(p, n));
    }
    let mut out = header.join(",");
    out.push('\n');
    for &tk in t {
        let (q, qd, qdd) = f.state(tk);
        let _ = write!(out, "{tk}");
        for v in q.iter().chain(&qd).chain(&qdd) {
            let _ = write!(out, ",{v}");
        }
        out.push('\n');
    }
    out
}

/// Runs `excite`: writes the trajectory (atomically) and returns the summary.
pub fn run(args: &Args) -> Result<String, crate::error::Error> {
    use crate::error::Error;
    for (name, v) in [("--duration", args.duration), ("--dt", args.dt)] {
        if !(v.is_finite() && v > 0.0) {
            return Err(Error::Option(format!("{name} must be a positive number of seconds, not {v}")));
        }
    }
    if args.dt > args.duration {
        return Err(Error::Option(format!("--dt {} is longer than --duration {}", args.dt, args.duration)));
    }
    if !(args.fraction > 0.0 && args.fraction <= 1.0) {
        return Err(Error::Option(format!("--fraction must be in (0, 1], not {}", args.fraction)));
    }
    if let Some(a) = args.max_acceleration.filter(|a| !(a.is_finite() && *a > 0.0)) {
        return Err(Error::Option(format!("--max-acceleration must be positive, not {a}")));
    }
    if args.harmonics == 0 || args.harmonics > 100 {
        return Err(Error::Option(format!("--harmonics must be 1..=100, not {}", args.harmonics)));
    }
    if args.duration / args.dt > MAX_SAMPLES as f64 {
        return Err(Error::Option(format!(
            "--duration {} at --dt {} is {:.3e} samples; at most {MAX_SAMPLES:e}",
            args.duration,
            args.dt,
            args.duration / args.dt
        )));
    }
    crate::output::check_file(&args.out, None)?;
    // The trajectory does not depend on friction: no friction notice.
    let mb = crate::robot::load(&args.robot, args.tip.as_deref(), &args.lock, crate::robot::Shown::NoFriction)?;
    let e = optimise(&mb, args);
    if !e.condition.is_finite() {
        let still: Vec<String> = bounds(&mb, args.max_acceleration)
            .iter()
            .zip(&mb.bodies)
            .filter(|(l, _)| !(l.position[1] > l.position[0] && l.velocity > 0.0 && l.acceleration > 0.0))
            .map(|(_, b)| format!("`{}`", b.name))
            .collect();
        return Err(Error::Option(format!(
            "{}: no trajectory within the limits excites every base parameter{}",
            args.robot.display(),
            if still.is_empty() {
                String::new()
            } else {
                format!(" (joints {} have no room to move)", still.join(", "))
            }
        )));
    }
    let t = times(args.duration, args.dt);
    kanegen_codegen::write_atomic(&args.out, csv_text(&e.trajectory, &t).as_bytes()).map_err(Error::io(&args.out))?;
    let limits = bounds(&mb, args.max_acceleration);
    let mut s = String::new();
    let _ = writeln!(
        s,
        "excitation for `{}`: {} harmonics of {:.4} Hz, {} samples at {} s; condition number of the base regressor {:.2} (the first, random candidate's {:.2}; {} candidates, (1+1)-ES, seed {})",
        mb.name,
        args.harmonics,
        1.0 / args.duration,
        t.len(),
        args.dt,
        e.condition,
        e.random_condition,
        e.evaluations,
        args.seed
    );
    let _ = writeln!(
        s,
        "{:<12} {:>22} {:>18} {:>18}",
        "joint", "q range (limits)", "max |qd| (limit)", "max |qdd| (limit)"
    );
    let Extremes { lo, hi, velocity: v, acceleration: a } = extremes(&e.trajectory, &t);
    for (i, b) in mb.bodies.iter().enumerate() {
        let l = limits[i];
        let _ = writeln!(
            s,
            "{:<12} {:>7.3}..{:<6.3} ({:.2}..{:.2}) {:>7.3} ({:>7.3}) {:>7.3} ({:>7.3})",
            b.name, lo[i], hi[i], l.position[0], l.position[1], v[i], l.velocity, a[i], l.acceleration
        );
    }
    let _ = writeln!(s, "wrote {}", args.out.display());
    Ok(s)
}
