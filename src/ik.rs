//! `kanegen ik ROBOT --poses FILE.csv [--tip LINK] [--lock J=V]…
//! [--seed q1,..,qN] --out joints.csv`: a Cartesian path of tip poses
//! ([`poses`]) turned into the joint trajectory `t,q1..qN` that
//! `kanegen torques --trajectory` reads.
//!
//! # Solving
//!
//! The arm is classified once ([`kanegen_codegen::ik::classify()`]; the
//! family line goes to stderr). At each sample:
//!
//! * an arm of a closed-form family gets all 8 closed-form slots
//!   ([`closed_form`], [`finish`]), and the valid one nearest the previous
//!   sample's joints is taken ([`nearest_of`]: each revolute angle shifted
//!   by 2π toward it within the limits), so the branch stays continuous;
//! * any other arm gets the numeric solver ([`solve_numeric`], damped least
//!   squares, [`DlsSettings::DEFAULT`]: tolerance 1e-10, 100 steps) seeded
//!   at the previous sample's joints.
//!
//! The first sample's "previous joints" are `--seed`, by default the middle
//! of each joint's position limits (0 for a joint without both limits; for
//! the UR10's ±2π, the zero vector). Nothing is refined after the solver.
//!
//! # Report
//!
//! A sample with no valid solution (every slot out of reach or outside the
//! limits), or where the numeric solver did not converge, is an error: no
//! file is written, the exit status is 1 and the message names the first
//! such line and counts the others. Every answer is within the joint
//! limits, so no limit can be violated. A joint moving by more than
//! [`JUMP`] between consecutive samples (a branch flip, or a jump in the
//! path) is a warning on stderr naming the line and the joint; the file is
//! still written. The summary (stdout) gives the number of poses, the time
//! taken, the worst forward-kinematics residual of the answers, and the
//! largest step.

pub mod failure;
pub mod poses;
pub use failure::IkError;

use crate::error::Error;
use kanegen_codegen::ik::kernel::DlsSettings;
use kanegen_codegen::ik::numeric::{finish, limits, nearest_of, solve_numeric};
use kanegen_codegen::ik::{classify, closed_form, Geometry};
use kanegen_codegen::{algo, MultiBody};
use poses::Poses;
use std::io::Write;
use std::path::PathBuf;

/// The step between consecutive samples (rad, or m for a prismatic joint)
/// beyond which a joint's motion is reported as a jump.
pub const JUMP: f64 = 0.5;

/// The most jump warnings printed one by one; the rest are counted.
const SHOWN_JUMPS: usize = 10;

/// What `kanegen ik` was asked to do.
#[derive(Clone, Debug)]
pub struct Request {
    /// The robot file (`.toml` or `.urdf`).
    pub robot: PathBuf,
    /// The poses CSV.
    pub poses: PathBuf,
    /// The tip link whose frame the poses give.
    pub tip: Option<String>,
    /// `JOINT=VALUE` locks.
    pub lock: Vec<String>,
    /// `--seed q1,..,qN` as written (rad or m; `pi/2` style allowed).
    pub seed: Option<String>,
    /// The output CSV.
    pub out: PathBuf,
}

/// What `kanegen ik` produced.
#[derive(Clone, Debug)]
pub struct Report {
    /// The poses read.
    pub poses: Poses,
    /// The joints of each sample (rad or m).
    pub q: Vec<Vec<f64>>,
    /// The worst position residual `max |p(q) − p*|` (m) of the answers.
    pub position_residual: f64,
    /// The worst rotation residual `max |R(q) − R*|` (entries) of the answers.
    pub rotation_residual: f64,
    /// The number of jump warnings.
    pub jumps: usize,
    /// The text for stdout.
    pub summary: String,
}

/// How the arm is solved.
enum Method<'a> {
    Closed(&'a Geometry),
    Numeric,
}

/// The `--seed` values, or the middle of the limits.
fn seed(mb: &MultiBody, text: Option<&str>) -> Result<Vec<f64>, IkError> {
    let n = mb.dof();
    let Some(text) = text else {
        let (lower, upper) = limits(mb);
        let middle =
            |(l, u): (f64, f64)| if l.is_finite() && u.is_finite() { 0.5 * (l + u) } else { 0.0_f64.clamp(l, u) };
        return Ok(lower.into_iter().zip(upper).map(middle).collect());
    };
    let bad = |why: String| IkError::Seed { text: text.to_string(), why };
    let values: Vec<f64> = text
        .split(',')
        .map(|v| match kanegen_codegen::load::parse_angle(v) {
            Some(x) if x.is_finite() => Ok(x),
            _ => Err(bad(format!("`{}` is not a finite number (rad or m; `pi/2` style allowed)", v.trim()))),
        })
        .collect::<Result<_, _>>()?;
    if values.len() != n {
        return Err(bad(format!("{} values, but the robot `{}` has {n} moving joints", values.len(), mb.name)));
    }
    Ok(values)
}

/// One sample: the joints nearest `previous`, or why there are none.
fn solve(mb: &MultiBody, method: &Method, pose: &[[f64; 4]; 4], previous: &[f64]) -> Result<Vec<f64>, String> {
    match method {
        Method::Closed(geometry) => {
            let flat: Vec<f64> = pose.iter().flatten().copied().collect();
            let (slots, status) = finish(mb, &closed_form::<f64>(geometry, &flat));
            nearest_of(mb, &slots, &status, previous).ok_or_else(|| {
                use kanegen_codegen::ik::kernel::{IK_OUTSIDE_LIMITS, IK_UNREACHABLE};
                let count = |s: u8| status.iter().filter(|&&x| x == s).count();
                format!(
                    "none of the 8 closed-form solutions is valid ({} out of reach, {} outside the joint limits)",
                    count(IK_UNREACHABLE),
                    count(IK_OUTSIDE_LIMITS)
                )
            })
        }
        Method::Numeric => {
            let s = solve_numeric(mb, pose, previous, &DlsSettings::DEFAULT);
            if s.converged {
                Ok(s.q)
            } else {
                Err(format!(
                    "the numeric solver did not converge from the previous joints (residual {:.1e} after {} steps, \
                     tolerance {:.0e}): out of reach, or give a --seed nearer the path",
                    s.residual,
                    s.iterations,
                    DlsSettings::DEFAULT.tolerance
                ))
            }
        }
    }
}

/// `(max |Δp|, max |ΔR|)` between forward kinematics at `q` and `pose`.
fn residual(mb: &MultiBody, q: &[f64], pose: &[[f64; 4]; 4]) -> (f64, f64) {
    let f = algo::forward_kinematics(mb, q);
    let (mut p, mut r) = (0.0_f64, 0.0_f64);
    for i in 0..3 {
        p = p.max((f[i][3] - pose[i][3]).abs());
        for j in 0..3 {
            r = r.max((f[i][j] - pose[i][j]).abs());
        }
    }
    (p, r)
}

/// The jump warnings: every joint moving by more than [`JUMP`] between
/// consecutive samples.
fn jumps(mb: &MultiBody, poses: &Poses, q: &[Vec<f64>]) -> Vec<String> {
    let mut out = Vec::new();
    for k in 1..q.len() {
        for (j, (a, b)) in q[k - 1].iter().zip(&q[k]).enumerate() {
            if (b - a).abs() > JUMP {
                out.push(format!(
                    "warning: {}:{}: q{} ({}) jumps by {} from line {} (more than {JUMP}): a branch flip or a jump in \
                     the path",
                    poses.path.display(),
                    poses.lines[k],
                    j + 1,
                    mb.bodies[j].name,
                    crate::number::sig4(b - a),
                    poses.lines[k - 1]
                ));
            }
        }
    }
    out
}

/// Runs the command: reads the poses, solves them, writes the output
/// atomically (nothing on an error) and returns the report; the family line
/// and the warnings go to `stderr`.
pub fn run(req: &Request, stderr: &mut dyn Write) -> Result<Report, Error> {
    let mb = crate::robot::load(&req.robot, req.tip.as_deref(), &req.lock, crate::robot::Shown::NoFriction)?;
    let first = seed(&mb, req.seed.as_deref())?;
    let poses = poses::read(&req.poses).map_err(IkError::from)?;
    crate::output::check_file(&req.out, Some(&req.poses))?;
    let classification = classify(&mb);
    let _ = writeln!(stderr, "{}", classification.summary());
    let method = classification.geometry().map_or(Method::Numeric, Method::Closed);
    let start = std::time::Instant::now();
    let mut q: Vec<Vec<f64>> = Vec::with_capacity(poses.t.len());
    let mut unreachable: Vec<(usize, String)> = Vec::new();
    for (k, pose) in poses.pose.iter().enumerate() {
        let previous = q.last().unwrap_or(&first).clone();
        match solve(&mb, &method, pose, &previous) {
            Ok(answer) => q.push(answer),
            Err(why) => {
                unreachable.push((k, why));
                q.push(previous);
            }
        }
    }
    let elapsed = start.elapsed();
    if let Some((k, why)) = unreachable.first() {
        let rest: Vec<String> = unreachable[1..].iter().take(10).map(|(k, _)| poses.lines[*k].to_string()).collect();
        let others = match unreachable.len() - 1 {
            0 => String::new(),
            n => format!(
                "; {n} more unreachable (line{} {}{})",
                if n > 1 { "s" } else { "" },
                rest.join(", "),
                if n > rest.len() { ", …" } else { "" }
            ),
        };
        return Err(IkError::Unreachable {
            path: poses.path.clone(),
            line: poses.lines[*k],
            t: crate::number::sig4(poses.t[*k]),
            why: why.clone(),
            others,
        }
        .into());
    }
    let warnings = jumps(&mb, &poses, &q);
    for w in warnings.iter().take(SHOWN_JUMPS) {
        let _ = writeln!(stderr, "{w}");
    }
    if warnings.len() > SHOWN_JUMPS {
        let _ = writeln!(stderr, "warning: {} more jumps of more than {JUMP}", warnings.len() - SHOWN_JUMPS);
    }
    let (mut position_residual, mut rotation_residual) = (0.0_f64, 0.0_f64);
    for (qk, pose) in q.iter().zip(&poses.pose) {
        let (p, r) = residual(&mb, qk, pose);
        position_residual = position_residual.max(p);
        rotation_residual = rotation_residual.max(r);
    }
    let mut columns = vec!["t".to_string()];
    columns.extend(crate::csv::numbered("q", mb.dof()));
    let rows: Vec<Vec<f64>> =
        poses.t.iter().zip(&q).map(|(t, qk)| std::iter::once(*t).chain(qk.iter().copied()).collect()).collect();
    kanegen_codegen::write_atomic(&req.out, crate::csv::format(&columns, &rows).as_bytes())
        .map_err(Error::io(&req.out))?;
    let summary = summarise(req, &poses, &method, elapsed, (position_residual, rotation_residual), warnings.len());
    Ok(Report { poses, q, position_residual, rotation_residual, jumps: warnings.len(), summary })
}

fn summarise(
    req: &Request,
    poses: &Poses,
    method: &Method,
    elapsed: std::time::Duration,
    (p, r): (f64, f64),
    jumps: usize,
) -> String {
    let n = poses.t.len();
    let how = match method {
        Method::Closed(_) => "closed form, the valid solution nearest the previous sample's",
        Method::Numeric => "numeric (damped least squares), seeded at the previous sample's joints",
    };
    let first = if req.seed.is_some() { "--seed" } else { "the middle of the joint limits (no --seed)" };
    let us = elapsed.as_secs_f64() * 1e6;
    format!(
        "ik: {n} poses of {} solved in {:.1} ms ({:.1} µs a pose): {how}; the first nearest {first}\n\
         worst forward-kinematics residual: {p:.1e} m, {r:.1e} (rotation entries)\n\
         jumps of more than {JUMP} between samples: {jumps}\n\
         wrote {} (t,q1..qN: the input of `kanegen torques --trajectory`)\n",
        poses.path.display(),
        us / 1e3,
        us / n.max(1) as f64,
        req.out.display()
    )
}
