//! The message for data that do not excite every unknown: which unknowns,
//! and which joints must move more.

use super::Problem;
use std::fmt::Write as _;

/// The joints whose motion an unknown needs. Its body (a base
/// parameter's first, kept standard parameter's body; a friction
/// coefficient's joint) is moved by the joints from the base to it: those
/// of them that barely move in the data (RMS `q̇` below 5 % of the
/// liveliest joint's), or if none, the body's own joint.
fn joints_of(pb: &Problem, k: usize) -> Vec<usize> {
    let nb = pb.base.len();
    let body = if k < nb { pb.base.kept[k] / 10 } else { (k - nb) / 2 };
    let liveliest = (0..pb.mb.dof()).map(|j| motion(pb, j).1).fold(0.0, f64::max);
    let mut path = vec![body];
    while let Some(parent) = pb.mb.bodies[*path.last().unwrap_or(&body)].parent {
        path.push(parent);
    }
    let still: Vec<usize> = path.iter().copied().filter(|j| motion(pb, *j).1 < 0.05 * liveliest).collect();
    if still.is_empty() {
        vec![body]
    } else {
        still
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
pub fn poorly_excited_message(pb: &Problem, poor: &[super::solve::Unexcited]) -> String {
    let mut out = String::new();
    let mut joints: Vec<usize> = Vec::new();
    for (unknowns, lambda) in poor {
        let names: Vec<String> = unknowns.iter().map(|k| format!("`{}`", pb.unknown_name(*k))).collect();
        let what = if *lambda == 0.0 {
            "zero in every row: the data never move it".to_string()
        } else {
            format!("relative eigenvalue {lambda:.1e} of the scaled normal matrix")
        };
        let _ = writeln!(out, "  - {} ({what})", names.join(" mixed with "));
        joints.extend(unknowns.iter().flat_map(|k| joints_of(pb, *k)));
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
