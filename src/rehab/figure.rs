//! The picture of `kanegen rehab`: tracking error against K⁻¹ F, the
//! interaction force, the torques against their limits, the energy
//! balance and its residual, and the paths in the x–z plane.

use super::{Case, Run, PREFERRED_OFFSET, TRANSLATIONAL_STIFFNESS};
use crate::plot::{Figure, Legend, Panel, Series, Style};
use ur10_generated as ur10;

/// Every how many ticks a point is drawn (5: 200 points per second).
pub const DRAW_EVERY: usize = 5;

fn colour(case: Case) -> usize {
    match case {
        Case::Nominal => 0,
        Case::Passive => 2,
        Case::Resisting => 3,
    }
}

fn over_time(r: &Run, f: impl Fn(usize) -> f64) -> Vec<(f64, f64)> {
    (0..r.t.len()).step_by(DRAW_EVERY).map(|k| (r.t[k], f(k))).collect()
}

/// The figure of the three runs (in [`Case::ALL`] order).
pub fn figure(runs: &[Run]) -> Figure {
    let mut tracking = Vec::new();
    let mut force = Vec::new();
    let mut energy = Vec::new();
    let mut residual = Vec::new();
    for r in runs {
        let (c, n) = (colour(r.case), r.case.name());
        tracking.push(Series::line(format!("{n}: |p − p_d|"), over_time(r, |k| 1e3 * r.tracking_error(k)), c));
        tracking.push(
            Series::line(format!("{n}: |F|/K_t"), over_time(r, |k| 1e3 * r.expected_error(k)), c)
                .styled(Style::Dashed(1)),
        );
        force.push(Series::line(n, over_time(r, |k| (0..3).map(|i| r.force[k][i].powi(2)).sum::<f64>().sqrt()), c));
        energy.push(Series::line(
            format!("{n}: W_c + W_p"),
            over_time(r, |k| r.work_controller[k] + r.work_patient[k]),
            c,
        ));
        let stored = |k: usize| r.kinetic[k] - r.kinetic[0] + r.potential[k] - r.potential[0] + r.friction[k];
        energy.push(Series::line(format!("{n}: ΔT + ΔV + D_f"), over_time(r, stored), c).styled(Style::Dashed(1)));
        residual.push(Series::line(n, over_time(r, |k| r.imbalance(k).abs()), c));
    }
    let nominal = runs.iter().find(|r| r.case == Case::Nominal).unwrap_or(&runs[0]);
    let torques = (0..6)
        .map(|i| {
            let lim = ur10::TORQUE_LIMITS[i];
            let label = format!("joint {} ({}, ±{lim} N·m)", i + 1, ur10::JOINT_NAMES[i]);
            Series::line(label, over_time(nominal, |k| 100.0 * nominal.tau[k][i] / lim), i)
        })
        .collect();
    let xz = |pts: &[[f64; 3]]| pts.iter().step_by(DRAW_EVERY).map(|p| (p[0], p[2])).collect::<Vec<_>>();
    let mut paths = vec![
        Series::line("robot's reference", xz(&nominal.p_d), 7).styled(Style::Dashed(0)),
        Series::line("patient's preferred (nominal)", xz(&nominal.p_pref), 4).styled(Style::Dashed(1)),
    ];
    paths.extend(runs.iter().map(|r| Series::line(format!("flange, {}", r.case.name()), xz(&r.p), colour(r.case))));
    let (rel, scale): (Vec<String>, Vec<String>) = runs
        .iter()
        .map(|r| {
            let e = r.energy();
            (format!("{} {:.1e}", r.case.name(), e.relative()), format!("{:.0}", e.work))
        })
        .unzip();
    Figure {
        title: format!(
            "Drinking motion with a patient, Cartesian impedance (K_t = {TRANSLATIONAL_STIFFNESS} N/m, ζ = 1)"
        ),
        rows: 3,
        cols: 2,
        panels: vec![
            Panel::new("tracking error |p − p_d| against |F|/K_t", "t (s)", "position error (mm)", tracking),
            Panel::new("interaction force on the flange", "t (s)", "|F| (N)", force),
            Panel::new("joint torques / limits, nominal patient", "t (s)", "τ / limit (%)", torques),
            Panel::new("work in against stored energy + friction", "t (s)", "energy (J)", energy),
            Panel::new("energy residual |W_c + W_p − (ΔT + ΔV + D_f)|", "t (s)", "residual (J), log scale", residual)
                .with_log_y()
                .with_note(format!("max residual / work (work {} J):\n{}", scale.join(", "), rel.join(", "))),
            Panel::new("flange paths, side view (x–z)", "x (m)", "z (m)", paths)
                .with_equal_aspect()
                .with_legend(Legend::UpperLeft)
                .with_note(format!("preferred = reference + {PREFERRED_OFFSET:?} m")),
        ],
        size: (1400, 1575),
    }
}
