//! What `identify` prints and draws: the summary table, the figure of
//! measured against predicted torques, and the progress bar.

use super::solve::{row, Solution};
use super::Problem;
use crate::plot::{Figure, Panel, Series, Style};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

/// The most samples the figure draws per joint (evenly strided).
const DRAWN: usize = 2000;
/// The figure shows the first this many samples (all of a shorter file),
/// so that single periods stay readable on long recordings.
const SHOWN: usize = 10_000;

/// Runs `work` with a progress bar over `total` samples on stderr (hidden
/// when stderr is not a terminal), fed from `done`.
pub fn with_progress<T: Send>(total: usize, done: &AtomicUsize, work: impl FnOnce() -> T + Send) -> T {
    let bar = indicatif::ProgressBar::new(total as u64);
    bar.set_style(
        indicatif::ProgressStyle::with_template("identify {bar:40} {pos}/{len} samples, {eta} left")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    let finished = std::sync::atomic::AtomicBool::new(false);
    let result = std::thread::scope(|s| {
        s.spawn(|| {
            while !finished.load(Ordering::Relaxed) {
                bar.set_position(done.load(Ordering::Relaxed) as u64);
                std::thread::sleep(std::time::Duration::from_millis(100));
            }
        });
        let r = work();
        finished.store(true, Ordering::Relaxed);
        r
    });
    bar.finish_and_clear();
    result
}

/// The predicted torques `Y_b π_B (+ friction) + known terms` at sample `k`.
pub fn predicted(pb: &Problem, s: &Solution, k: usize) -> Vec<f64> {
    let d = &pb.data;
    let y = kanegen_codegen::algo::regressor(&pb.mb, &d.q[k], &d.qd[k], &d.qdd[k]);
    let mut phi = vec![0.0; pb.columns()];
    (0..pb.mb.dof())
        .map(|j| {
            let rhs = row(pb, &y, j, &d.qd[k], d.tau[k][j], &d.qdd[k], &mut phi);
            let known = d.tau[k][j] - rhs;
            known + phi.iter().zip(&s.theta).map(|(a, b)| a * b).sum::<f64>()
        })
        .collect()
}

/// Two panels per joint, side by side: the measured torque (thin and
/// translucent, drawn over the model so that both stay visible) and the
/// identified model's prediction over time, and the residual, measured −
/// predicted, with its RMS over all samples in the caption.
pub fn figure(pb: &Problem, s: &Solution) -> Figure {
    let n = pb.mb.dof();
    let m = pb.data.t.len();
    let shown = m.min(SHOWN);
    let stride = shown.div_ceil(DRAWN).max(1);
    let picks: Vec<usize> = (0..shown).step_by(stride).collect();
    let predictions: Vec<Vec<f64>> = picks.iter().map(|&k| predicted(pb, s, k)).collect();
    let unit = |j: usize| {
        if matches!(pb.mb.bodies[j].joint, kanegen_codegen::JointModel::Revolute { .. }) {
            "N·m"
        } else {
            "N"
        }
    };
    let panels = (0..n)
        .flat_map(|j| {
            let name = format!("joint {} ({})", j + 1, pb.mb.bodies[j].name);
            let at = |f: &dyn Fn(usize, &[f64]) -> f64| -> Vec<(f64, f64)> {
                picks.iter().zip(&predictions).map(|(&k, p)| (pb.data.t[k], f(k, p))).collect()
            };
            let measured = at(&|k, _| pb.data.tau[k][j]);
            let model = at(&|_, p| p[j]);
            let residual = at(&|k, p| pb.data.tau[k][j] - p[j]);
            let torques = Panel::new(
                name.as_str(),
                "t (s)",
                &format!("τ{} ({})", j + 1, unit(j)),
                vec![
                    Series::line("identified model", model, 3),
                    Series::line("measured", measured, 7).styled(Style::Faint),
                ],
            );
            let rms = format!("{:.3} {}", s.rms[j], unit(j));
            let residual = Panel::new(
                format!("{name}: residual, RMS {rms}"),
                "t (s)",
                &format!("Δτ{} ({})", j + 1, unit(j)),
                vec![Series::line("measured − model", residual, 7).styled(Style::Thin).unlabelled()],
            );
            [torques, residual]
        })
        .collect();
    Figure {
        title: if shown < m {
            format!("{}: measured and identified torques (the first {shown} of {m} samples)", pb.mb.name)
        } else {
            format!("{}: measured and identified torques", pb.mb.name)
        },
        rows: n,
        cols: 2,
        panels,
        size: (1400, 380 * n as u32 + 80),
    }
}

/// The text printed on success.
pub fn summary(pb: &Problem, data: &Path, s: &Solution, threads: usize, written: &[PathBuf]) -> String {
    let d = &pb.data;
    let nb = pb.base.len();
    let mut out = String::new();
    let how = match (d.qd_given, d.qdd_given) {
        (true, true) => "q̇ and q̈ from the file".to_string(),
        (true, false) => format!("q̈ from the file's q̇ (quadratic fit, window {})", d.window),
        _ => format!("q̇ and q̈ from q (centred quadratic fit, window {})", d.window),
    };
    let friction = if pb.friction { format!(" + {} friction", 2 * pb.mb.dof()) } else { String::new() };
    let _ = writeln!(
        out,
        "identified `{}` from {}: {} samples, {nb} base parameters{friction}; {how}; {threads} thread(s)",
        pb.mb.name,
        data.display(),
        d.t.len()
    );
    let _ = writeln!(out, "condition number of the weighted, column-scaled regressor: {:.1}", s.condition);
    let _ = writeln!(out, "{:>3} {:>14} {:>9}  base parameter", "#", "value", "%σ");
    for k in 0..nb {
        let pct = 100.0 * s.sigma[k] / s.theta[k].abs();
        let _ = writeln!(out, "{:>3} {:>14.6e} {:>9.3}  {}", k + 1, s.theta[k], pct, pb.base.names[k]);
    }
    let _ = writeln!(
        out,
        "{:<12} {:>12} {:>10} {:>12} {:>8} {:>12} {:>8}",
        "joint", "residual RMS", "σ_j", "Fv", "%σ", "Fc", "%σ"
    );
    for (j, b) in pb.mb.bodies.iter().enumerate() {
        let f = |k: usize| {
            if pb.friction {
                let i = nb + 2 * j + k;
                format!("{:>12.5} {:>8.3}", s.theta[i], 100.0 * s.sigma[i] / s.theta[i].abs())
            } else {
                let v = if k == 0 { b.friction.viscous } else { b.friction.coulomb };
                format!("{v:>12.5} {:>8}", "known")
            }
        };
        let _ = writeln!(out, "{:<12} {:>12.4} {:>10.4} {} {}", b.name, s.rms[j], s.sigma_joint[j], f(0), f(1));
    }
    for w in written {
        let _ = writeln!(out, "wrote {}", w.display());
    }
    out
}

/// The consistent fit beside the least squares: the residual RMS per
/// joint, how far the base parameters moved (in σ), each body's smallest
/// scaled pseudo-inertia eigenvalue and the active constraints; and
/// whether the least squares' mass matrix is positive definite at the
/// checks' seeded poses.
pub fn comparison(pb: &Problem, s: &Solution, c: Option<&super::consistent::Consistent>) -> String {
    use crate::consistency;
    let mut out = String::new();
    let nb = pb.base.len();
    let ls = pb.mb.with_parameters(&pb.base.standard_of(&s.theta[..nb])).unwrap_or_else(|| pb.mb.clone());
    let bad = consistency::indefinite_poses(&ls, consistency::POSES, consistency::SEED);
    let _ = writeln!(
        out,
        "least squares: M(q) is not positive definite at {} of {} seeded poses within the limits{}",
        bad.len(),
        consistency::POSES,
        if bad.is_empty() { "" } else { " (generate --parameters and torques --parameters refuse such a file)" }
    );
    let Some(c) = c else {
        return out;
    };
    let _ = writeln!(
        out,
        "consistent fit (log-Cholesky, Levenberg–Marquardt): {} iterations, {:.1} ms; weighted residual {:+.4} % over the least squares",
        c.iterations,
        1e3 * c.seconds,
        100.0 * c.excess
    );
    if c.iterations >= super::consistent::MAX_ITERATIONS {
        let _ = writeln!(
            out,
            "warning: the consistent fit stopped at its {} iterations before the cost settled",
            super::consistent::MAX_ITERATIONS
        );
    }
    let _ = writeln!(out, "{:<12} {:>16} {:>16}", "joint", "RMS least sq.", "RMS consistent");
    for (j, b) in pb.mb.bodies.iter().enumerate() {
        let _ = writeln!(out, "{:<12} {:>16.5} {:>16.5}", b.name, s.rms[j], c.rms[j]);
    }
    let moved = (0..c.theta.len())
        .map(|k| ((c.theta[k] - s.theta[k]).abs() / s.sigma[k].max(f64::MIN_POSITIVE), k))
        .fold((0.0_f64, 0), |a, b| if b.0 > a.0 { b } else { a });
    let _ = writeln!(
        out,
        "largest move from the least squares: {:.3} σ ({} `{}`)",
        moved.0,
        moved.1 + 1,
        pb.unknown_name(moved.1)
    );
    let eig: Vec<String> = pb.mb.bodies.iter().zip(&c.smallest).map(|(b, e)| format!("{} {e:.2e}", b.name)).collect();
    let _ = writeln!(out, "smallest scaled pseudo-inertia eigenvalue per body (margin 1e-6): {}", eig.join(", "));
    let names = |idx: &[usize]| idx.iter().map(|i| format!("`{}`", pb.mb.bodies[*i].name)).collect::<Vec<_>>();
    let margin = names(&c.at_margin);
    let zero: Vec<String> = c.at_zero.iter().map(|k| format!("`{}`", pb.unknown_name(*k))).collect();
    let active: Vec<String> =
        margin.iter().map(|b| format!("{b} at the margin")).chain(zero.iter().map(|z| format!("{z} = 0"))).collect();
    let _ =
        writeln!(out, "active constraints: {}", if active.is_empty() { "none".to_string() } else { active.join(", ") });
    if !c.raised.is_empty() {
        let _ = writeln!(
            out,
            "note: the description's bodies {} are at or below the margin (scaled pseudo-inertia eigenvalue < 1e-6); the fit started from them raised to it",
            names(&c.raised).join(", ")
        );
    }
    out
}
