//! The message for data that do not excite every unknown: which unknowns,
//! and which joints must move more.

use super::Problem;
use std::fmt::Write as _;

/// The joint whose motion an unknown needs: a base parameter's body's
/// joint (the body of its first, kept standard parameter), or a friction
/// coefficient's joint.
fn joint_of(pb: &Problem, k: usize) -> usize {
    let nb = pb.base.len();
    if k < nb {
        pb.base.kept[k] / 10
    } else {
        (k - nb) / 2
    }
}

/// One joint's motion in the data: `(range of q, RMS of q̇)`.
fn motion(pb: &Problem, j: usize) -> (f64, f64) {
    let d = &pb.data;
    let (lo, hi) = d.q.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), q| (lo.min(q[j]), hi.max(q[j])));
    let rms = (d.qd.iter().map(|v| v[j] * v[j]).sum::<f64>() / d.qd.len().max(1) as f64).sqrt();
    (hi - lo, rms)
}

/// Lists each unexcited direction (its unknowns and relative eigenvalue,
/// 0 for a column that is zero in every row), then the joints to move.
pub fn poorly_excited_message(pb: &Problem, poor: &[(Vec<usize>, f64)]) -> String {
    let mut out = String::new();
    let mut joints: Vec<usize> = Vec::new();
    for (unknowns, lambda) in poor {
        let names: Vec<String> = unknowns.iter().map(|k| format!("`{}`", pb.unknown_name(*k))).collect();
        let what = if *lambda == 0.0 {
            "never moves a torque".to_string()
        } else {
            format!("relative eigenvalue {lambda:.1e} of the scaled normal matrix")
        };
        let _ = writeln!(out, "  - {} ({what})", names.join(" mixed with "));
        joints.extend(unknowns.iter().map(|k| joint_of(pb, *k)));
    }
    joints.sort_unstable();
    joints.dedup();
    let unit = |j: usize| {
        if matches!(pb.mb.bodies[j].joint, kanegen_codegen::JointModel::Revolute { .. }) {
            "rad"
        } else {
            "m"
        }
    };
    let moves: Vec<String> = joints
        .iter()
        .map(|&j| {
            let (range, rms) = motion(pb, j);
            format!("`{}` (q{}: range {range:.3} {u}, RMS q̇ {rms:.3} {u}/s)", pb.mb.bodies[j].name, j + 1, u = unit(j))
        })
        .collect();
    let _ = write!(
        out,
        "  {} of the {} unknowns' directions are not excited: move joint{} {} more, faster and with more reversals",
        poor.len(),
        pb.unknowns(),
        if moves.len() == 1 { "" } else { "s" },
        moves.join(", ")
    );
    out
}
