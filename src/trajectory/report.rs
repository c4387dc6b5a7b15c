//! The text `kanegen torques` prints: per joint, the peak torque and the
//! smallest margins; the violating samples; and, when the numbers look
//! like degrees, a hint saying so.

use super::{Sample, Trajectory};
use crate::arm::Arm;
use crate::csv::Table;
use std::fmt::Write as _;
use std::path::Path;

/// `|q|` beyond this many radians (two full turns, 720°) on a revolute
/// joint suggests that the column is in degrees.
pub const DEGREES_SUSPECT_RAD: f64 = 2.0 * std::f64::consts::TAU;

/// A hint that the joint columns may be in degrees, when a revolute joint's
/// |q| exceeds `DEGREES_SUSPECT_RAD` or when most samples (more than
/// half) violate a limit; `None` otherwise.
pub fn degrees_hint(arm: &Arm, tr: &Trajectory, violating: usize) -> Option<String> {
    let n = tr.t.len();
    let peak = (0..arm.dof())
        .filter(|&i| arm.revolute[i])
        .map(|i| (i, tr.q.iter().map(|q| q[i].abs()).fold(0.0, f64::max)))
        .max_by(|a, b| a.1.total_cmp(&b.1));
    match peak {
        Some((i, p)) if p > DEGREES_SUSPECT_RAD => Some(format!(
            "hint: |q{}| reaches {p} rad ({:.0} turns): are the joint columns in degrees? kanegen reads radians \
             (multiply degrees by pi/180)",
            i + 1,
            p / std::f64::consts::TAU
        )),
        _ if 2 * violating > n => Some(format!(
            "hint: {violating} of {n} samples violate a limit: are the joint columns in degrees, or in the \
             wrong order? kanegen reads radians (and m for prismatic joints), columns q1..q{} in the robot's \
             joint order",
            arm.dof()
        )),
        _ => None,
    }
}

/// The summary printed on success.
pub(super) fn summarise(arm: &Arm, table: &Table, tr: &Trajectory, samples: &[Sample], out: &Path) -> String {
    let mut s = String::new();
    let n = tr.t.len();
    let _ = writeln!(s, "{}: {n} samples, t = {} .. {} s", table.path.display(), tr.t[0], tr.t[n - 1]);
    let _ = writeln!(s, "  robot: {} ({} moving joints), torques from {}", arm.name, arm.dof(), arm.method());
    if let Some(file) = &arm.identified {
        let _ = writeln!(s, "  with the identified parameters of {}", file.display());
    }
    let how = |given: bool| {
        if given {
            "from the file".to_string()
        } else {
            format!("centred quadratic fit over {} samples", tr.window)
        }
    };
    let _ = writeln!(s, "  velocities: {}; accelerations: {}", how(tr.qd_given), how(tr.qdd_given));
    let width = arm.joint_names.iter().map(|n| n.chars().count()).max().unwrap_or(0).max(8);
    let _ = writeln!(
        s,
        "  joint  {:<width$}  peak |tau| (N·m)  tau margin (N·m)  min pos margin (rad)  min vel margin (rad/s)",
        "name"
    );
    for i in 0..arm.dof() {
        let peak = samples.iter().map(|x| x.tau[i].abs()).fold(0.0, f64::max);
        let min = |f: &dyn Fn(&Sample) -> f64| samples.iter().map(f).fold(f64::INFINITY, f64::min);
        let _ = writeln!(
            s,
            "  {:<5}  {:<width$}  {:>16.3}  {:>16.3}  {:>20.4}  {:>22.4}",
            i + 1,
            arm.joint_names[i],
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
    if let Some(hint) = degrees_hint(arm, tr, flagged.len()) {
        let _ = writeln!(s, "  {hint}");
    }
    let _ = writeln!(s, "  wrote {}", out.display());
    s
}
