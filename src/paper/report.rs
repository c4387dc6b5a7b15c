//! `kanegen paper`: runs the three experiments, writes their CSV, SVG and
//! PNG files, and reports the physics checks as a summary table.

use super::{fig2, fig3, fig5, fig5_figure, model, Fig2, Fig3, Fig5, Fig5Case};
use super::{DAMPING, DURATION, FREE_SUBSTEPS, LIFT_HEIGHT, RATE, SAMPLES, START_POSE_DEG};
use crate::error::Error;
use crate::plot;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use ur10_generated as ur10;
/// `1.23e-15`, or `0 (identical)`.
fn sci(v: f64) -> String {
    if v == 0.0 {
        "0 (identical)".into()
    } else {
        format!("{v:.2e}")
    }
}

/// Everything `kanegen paper` computes.
#[derive(Clone, Debug)]
pub struct Report {
    /// Fig. 2.
    pub fig2: Fig2,
    /// Fig. 3.
    pub fig3: Fig3,
    /// Fig. 5 with gravity compensation and damping (1 kHz RK4).
    pub fig5: Fig5,
    /// Fig. 5 without gravity and damping ([`FREE_SUBSTEPS`] per sample).
    pub fig5_free: Fig5,
    /// The free run's energy balance with plain 1 kHz RK4, for comparison.
    pub fig5_free_1khz_balance: f64,
    /// The files written.
    pub files: Vec<PathBuf>,
}

/// Runs the three experiments and writes their CSV, SVG and PNG files into
/// `out` (created if needed).
pub fn run(out: &Path) -> Result<Report, Error> {
    crate::output::check_dir(out)?;
    std::fs::create_dir_all(out).map_err(Error::io(out))?;
    let mb = model()?;
    let fig2 = fig2(&mb);
    let fig3 = fig3(&mb)?;
    let fig5_damped = fig5(&mb, Fig5Case::Damped, 1)?;
    let fig5_free = fig5(&mb, Fig5Case::Free, FREE_SUBSTEPS)?;
    let fig5_free_1khz_balance = fig5(&mb, Fig5Case::Free, 1)?.energy_balance();

    let mut files = Vec::new();
    let mut write_csv = |name: &str, text: String| -> Result<(), Error> {
        let path = out.join(name);
        kanegen_codegen::write_atomic(&path, text.as_bytes()).map_err(Error::io(&path))?;
        files.push(path);
        Ok(())
    };
    write_csv("fig2_flange_path.csv", fig2.csv())?;
    write_csv("fig3_torques.csv", fig3.csv())?;
    write_csv("fig5_velocities.csv", fig5_damped.csv())?;
    write_csv("fig5_velocities_free.csv", fig5_free.csv())?;
    files.extend(plot::write(&fig2.figure(), out, "fig2_flange_path")?);
    files.extend(plot::write(&fig3.figure(), out, "fig3_torques")?);
    files.extend(plot::write(&fig5_figure(&fig5_damped, &fig5_free), out, "fig5_velocities")?);
    Ok(Report { fig2, fig3, fig5: fig5_damped, fig5_free, fig5_free_1khz_balance, files })
}

impl Report {
    /// The summary table `kanegen paper` prints.
    pub fn summary(&self) -> String {
        let mut s = String::new();
        let (f2, f3, f5, ff) = (&self.fig2, &self.fig3, &self.fig5, &self.fig5_free);
        let n = f2.p.len() - 1;
        let _ = writeln!(s, "UR10 (generated code), {} samples at {RATE} Hz over {DURATION} s", SAMPLES);
        let _ = writeln!(s, "start pose q0 = {:?} deg", START_POSE_DEG);
        let _ = writeln!(s);
        let _ = writeln!(s, "Fig. 2  kinematics (drinking task, 2, 3, 3, 7, 23, 4 deg/s)");
        let _ = writeln!(
            s,
            "  flange start ({:.4}, {:.4}, {:.4}) m -> end ({:.4}, {:.4}, {:.4}) m, path {:.4} m",
            f2.p[0][0],
            f2.p[0][1],
            f2.p[0][2],
            f2.p[n][0],
            f2.p[n][1],
            f2.p[n][2],
            f2.path_length()
        );
        let _ = writeln!(s, "  min |det J| along the path (home: 0.24)   {:.4}", f2.min_abs_det);
        let _ = writeln!(s, "  max |FK generated - reference|            {}", sci(f2.fk_deviation));
        let _ = writeln!(s);
        let _ = writeln!(s, "Fig. 3  inverse dynamics (lift {LIFT_HEIGHT} m and back in {DURATION} s, minimum jerk)");
        let _ = writeln!(s, "  max position tracking error               {:.2e} m", f3.position_error);
        let _ = writeln!(s, "  max orientation tracking error            {:.2e} rad", f3.orientation_error);
        let _ = writeln!(s, "  max twist error |J qd - xdot|             {:.2e}", f3.velocity_error);
        let _ = writeln!(s, "  Newton iterations per sample (max)        {}", f3.newton_iterations);
        let _ = writeln!(s, "  min |det J| along the motion              {:.4}", f3.min_abs_det);
        let _ = writeln!(s, "  max |FK generated - reference|            {}", sci(f3.fk_deviation));
        let _ = writeln!(s, "  max |J generated - reference|             {}", sci(f3.jacobian_deviation));
        let _ = writeln!(s, "  max |tau generated - RNEA reference|      {} N·m", sci(f3.torque_deviation));
        let _ = writeln!(s, "  joint  name      peak |tau| (N·m)  limit (N·m)  margin (N·m)  margin (%)");
        let peaks = f3.peak_torques();
        for i in 0..6 {
            let lim = ur10::TORQUE_LIMITS[i];
            let _ = writeln!(
                s,
                "  {:<5}  {:<8}  {:>16.3}  {:>11.0}  {:>12.3}  {:>9.1}",
                i + 1,
                ur10::JOINT_NAMES[i],
                peaks[i],
                lim,
                lim - peaks[i],
                100.0 * (lim - peaks[i]) / lim
            );
        }
        let _ = writeln!(s);
        let _ = writeln!(s, "Fig. 5  forward dynamics (tau = 20, 20, 15, 10, 5, 5 N·m, RK4, {DURATION} s)");
        let _ = writeln!(
            s,
            "  run                          step    work W (J)   dT+dV+D (J)   (W-(dT+dV+D))/W   max qdd dev (rel)"
        );
        for (name, r) in [("(A) + g(q) - B qd, gravity", f5), ("(B) no gravity, no damping", ff)] {
            let end = r.energy_balance_at(r.t.len() - 1);
            let _ = writeln!(
                s,
                "  {:<27}  {:>4}us  {:>12.4}  {:>12.4}  {:>+16.2e}  {:>16.2e}",
                name,
                (1e6 / (RATE * r.substeps as f64)).round(),
                end.work,
                end.stored_and_dissipated,
                end.relative(),
                r.qdd_deviation
            );
        }
        let _ = writeln!(
            s,
            "  (B) with a 1 ms step instead: balance {:+.2e} (wrist 3 reaches {:.0} rad/s; 1 kHz cannot resolve it)",
            self.fig5_free_1khz_balance,
            ff.peak_velocities()[5]
        );
        for (name, r) in [("(A)", f5), ("(B)", ff)] {
            let n = r.t.len() - 1;
            let _ = writeln!(
                s,
                "  {name} imbalance W-(dT+dV+D): {:+.3e} J at 50 ms, {:+.3e} J at 6 s (drift in between {:.1e} J)",
                r.imbalance(50),
                r.imbalance(n),
                (r.imbalance(n) - r.imbalance(50)).abs()
            );
        }
        let _ = writeln!(s, "  damping B = {:?} N·m·s/rad", DAMPING);
        let _ = writeln!(
            s,
            "  max |T generated - reference| / T: (A) {}, (B) {}",
            sci(f5.kinetic_deviation),
            sci(ff.kinetic_deviation)
        );
        let _ = writeln!(s, "  joint  final qd (A) (rad/s)  peak |qd| (A)  velocity limit  peak |qd| (B)");
        let (pa, pb) = (f5.peak_velocities(), ff.peak_velocities());
        let k = f5.t.len() - 1;
        for i in 0..6 {
            let _ = writeln!(
                s,
                "  {:<5}  {:>20.4}  {:>13.4}  {:>14.3}  {:>13.1}",
                i + 1,
                f5.qd[k][i],
                pa[i],
                ur10::VELOCITY_LIMITS[i],
                pb[i]
            );
        }
        let _ = writeln!(s);
        let _ = writeln!(s, "files:");
        for f in &self.files {
            let _ = writeln!(s, "  {}", f.display());
        }
        s
    }
}
