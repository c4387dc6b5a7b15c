//! The text `kanegen torques` prints: per joint, the peak torque and the
//! smallest margins; the violating samples; and, when the numbers look
//! like degrees, a hint saying so.

use super::{Sample, Trajectory};
use crate::arm::Arm;
use crate::csv::Table;
use crate::number::{fixed, max_or_nan, min_or_nan, sig4};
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
        .map(|i| (i, max_or_nan(tr.q.iter().map(|q| q[i].abs()))))
        .max_by(|a, b| a.1.total_cmp(&b.1));
    match peak {
        Some((i, p)) if p > DEGREES_SUSPECT_RAD => Some(format!(
            "hint: |q{}| reaches {} rad ({} turns): are the joint columns in degrees? kanegen reads radians \
             (multiply degrees by pi/180)",
            i + 1,
            sig4(p),
            sig4((p / std::f64::consts::TAU).round())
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
    let _ = writeln!(s, "{}: {n} samples, t = {} .. {} s", table.path.display(), sig4(tr.t[0]), sig4(tr.t[n - 1]));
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
        // NaN stays NaN through these folds: never a safe-looking margin.
        let peak = max_or_nan(samples.iter().map(|x| x.tau[i].abs()));
        let min = |f: &dyn Fn(&Sample) -> f64| min_or_nan(samples.iter().map(f));
        let _ = writeln!(
            s,
            "  {:<5}  {:<width$}  {:>16}  {:>16}  {:>20}  {:>22}",
            i + 1,
            arm.joint_names[i],
            fixed(peak, 3),
            fixed(min(&|x| x.tau_margin[i]), 3),
            fixed(min(&|x| x.pos_margin[i]), 4),
            fixed(min(&|x| x.vel_margin[i]), 4)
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
                sig4(tr.t[k]),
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

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::PathBuf;

    #[test]
    fn a_nan_result_is_reported_as_nan_not_as_a_margin() {
        let arm = Arm::ur10();
        let q = vec![vec![0.1; 6]; 2];
        let tr = Trajectory {
            t: vec![0.0, 0.1],
            q: q.clone(),
            qd: vec![vec![0.0; 6]; 2],
            qdd: vec![vec![0.0; 6]; 2],
            qd_given: true,
            qdd_given: true,
            window: 5,
        };
        let mut samples: Vec<Sample> =
            q.iter().map(|q| super::super::evaluate(&arm, q, &[0.0; 6], &[0.0; 6])).collect();
        // A NaN in the second sample only: folds with f64::max/min would
        // drop it and show the first sample's values.
        samples[1].tau[2] = f64::NAN;
        samples[1].tau_margin[2] = f64::NAN;
        samples[1].pos_margin[3] = f64::NAN;
        samples[1].vel_margin[4] = f64::NAN;
        // `evaluate` flags a NaN margin as a violation.
        let nan = super::super::evaluate(&arm, &q[1], &[0.0, 0.0, 0.0, 0.0, 0.0, f64::NAN], &[0.0; 6]);
        assert!(nan.violations.contains(&"qd6".to_string()), "{:?}", nan.violations);
        samples[1].violations = nan.violations;
        let table = Table {
            path: PathBuf::from("t.csv"),
            header_line: 1,
            columns: Vec::new(),
            rows: Vec::new(),
            lines: vec![2, 3],
        };
        let s = summarise(&arm, &table, &tr, &samples, Path::new("o.csv"));
        let row = |j: usize| s.lines().find(|l| l.trim_start().starts_with(&format!("{j} "))).unwrap().to_string();
        let cells = |j: usize| row(j).split_whitespace().skip(2).map(String::from).collect::<Vec<_>>();
        assert_eq!(cells(3)[..2], ["NaN", "NaN"], "{s}");
        assert_eq!(cells(4)[2], "NaN", "{s}");
        assert_eq!(cells(5)[3], "NaN", "{s}");
        assert!(!cells(1).contains(&"NaN".to_string()), "{s}");
        assert!(s.contains("first at t = 0.1 s (line 3)"), "{s}");
    }
}
