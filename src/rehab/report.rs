//! `kanegen rehab`: runs the three patients, writes their CSV files, the
//! picture and the summary, and returns the [`Report`].

use super::figure::figure;
use super::{simulate, Case, Run, Settings, PATIENT_ARM_MASS, PATIENT_DAMPING, PATIENT_STIFFNESS};
use super::{DAMPING_RATIO, PASSIVE_BOUND_FACTOR, PREFERRED_OFFSET, RATE, RESISTING_FORCE, ROTATIONAL_STIFFNESS};
use super::{SETTLE_TIME, TRANSLATIONAL_STIFFNESS, YIELD_TOLERANCE};
use crate::csv;
use crate::error::Error;
use crate::plot;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use ur10_generated as ur10;

/// The picture's file stem.
pub const FIGURE_STEM: &str = "rehab_impedance";
/// The summary's file name.
pub const SUMMARY_FILE: &str = "rehab_summary.txt";

/// Everything `kanegen rehab` computes.
#[derive(Clone, Debug)]
pub struct Report {
    /// One run per [`Case::ALL`], in that order.
    pub runs: Vec<Run>,
    /// The files written.
    pub files: Vec<PathBuf>,
}

/// The CSV file name of a case.
pub fn csv_name(case: Case) -> String {
    format!("rehab_{}.csv", case.name())
}

/// Runs the three cases over `settings` and writes `rehab_<case>.csv`, the
/// picture [`FIGURE_STEM`]`.{svg,png}` and [`SUMMARY_FILE`] into `out`
/// (created if needed). Everything is computed before the first file is
/// written, and each file is written atomically, so a failure leaves no
/// partial file.
pub fn run(out: &Path, settings: &Settings) -> Result<Report, Error> {
    crate::output::check_dir(out)?;
    let mb = crate::paper::model()?;
    let runs = Case::ALL.iter().map(|c| simulate(&mb, *c, settings)).collect::<Result<Vec<_>, _>>()?;
    let fig = figure(&runs);
    std::fs::create_dir_all(out).map_err(Error::io(out))?;
    let mut files = Vec::new();
    let mut write = |name: &str, text: &str| -> Result<(), Error> {
        let path = out.join(name);
        kanegen_codegen::write_atomic(&path, text.as_bytes()).map_err(Error::io(&path))?;
        files.push(path);
        Ok(())
    };
    for r in &runs {
        write(&csv_name(r.case), &r.csv())?;
    }
    files.extend(plot::write(&fig, out, FIGURE_STEM)?);
    let mut report = Report { runs, files };
    report.files.push(out.join(SUMMARY_FILE));
    let summary = report.summary();
    kanegen_codegen::write_atomic(&out.join(SUMMARY_FILE), summary.as_bytes())
        .map_err(Error::io(out.join(SUMMARY_FILE)))?;
    Ok(report)
}

impl Run {
    /// `t,q1..q6,qd1..qd6,tau1..tau6,x,y,z,xd,yd,zd,xp,yp,zp,ex,ey,ez,erx,ery,erz,fx,fy,fz,
    /// e_expected,work_controller,work_patient,friction,kinetic,potential,imbalance`
    /// (s, rad, rad/s, N·m, m, rad, N, J).
    pub fn csv(&self) -> String {
        let mut cols = vec!["t".to_string()];
        for p in ["q", "qd", "tau"] {
            cols.extend(csv::numbered(p, 6));
        }
        let names = "x,y,z,xd,yd,zd,xp,yp,zp,ex,ey,ez,erx,ery,erz,fx,fy,fz,e_expected,\
                     work_controller,work_patient,friction,kinetic,potential,imbalance";
        cols.extend(names.split(',').map(String::from));
        let rows: Vec<Vec<f64>> = (0..self.t.len())
            .map(|k| {
                std::iter::once(self.t[k])
                    .chain(self.q[k])
                    .chain(self.qd[k])
                    .chain(self.tau[k])
                    .chain(self.p[k])
                    .chain(self.p_d[k])
                    .chain(self.p_pref[k])
                    .chain(self.error[k])
                    .chain(self.force[k])
                    .chain([self.expected_error(k), self.work_controller[k], self.work_patient[k]])
                    .chain([self.friction[k], self.kinetic[k], self.potential[k], self.imbalance(k)])
                    .collect()
            })
            .collect();
        csv::format(&cols, &rows)
    }
}

impl Report {
    /// The run of `case`.
    pub fn case(&self, case: Case) -> &Run {
        &self.runs[Case::ALL.iter().position(|c| *c == case).unwrap_or(0)]
    }

    /// The summary `kanegen rehab` prints and writes.
    pub fn summary(&self) -> String {
        let mut s = String::new();
        let r0 = &self.runs[0];
        let dur = r0.t[r0.t.len() - 1];
        let _ =
            writeln!(s, "UR10 under Cartesian impedance control along the drinking motion ({dur} s, {RATE} Hz RK4)");
        let _ = writeln!(
            s,
            "  reference: the flange pose along the paper's drinking motion q0 + w t (w = 2, 3, 3, 7, 23, 4 deg/s), \
             generated forward kinematics"
        );
        let _ = writeln!(
            s,
            "  K = {TRANSLATIONAL_STIFFNESS} N/m, {ROTATIONAL_STIFFNESS} N·m/rad; D: double diagonalisation of \
             (Λ, K), ζ = {DAMPING_RATIO}; null-space torque 0 (6 joints)"
        );
        let _ = writeln!(
            s,
            "  patient: arm {PATIENT_ARM_MASS} kg at the flange; nominal + {PATIENT_STIFFNESS} N/m, \
             {PATIENT_DAMPING} N·s/m towards the path + {PREFERRED_OFFSET:?} m; resisting + {RESISTING_FORCE:?} N"
        );
        let _ = writeln!(s);
        let _ = writeln!(
            s,
            "  case        max |p-pd| (m)  max |F|/K (m)  max rot err (rad)  peak |F| (N)  energy residual (J)  \
             work (J)   residual/work"
        );
        for r in &self.runs {
            let ((ep, eo), en) = (r.max_errors(), r.energy());
            let expected = (0..r.t.len()).map(|k| r.expected_error(k)).fold(0.0, f64::max);
            let _ = writeln!(
                s,
                "  {:<10}  {:>14.5}  {:>13.5}  {:>17.2e}  {:>12.3}  {:>19.3e}  {:>8.3}  {:>13.2e}",
                r.case.name(),
                ep,
                expected,
                eo,
                r.peak_force(),
                en.residual,
                en.work,
                en.relative()
            );
        }
        let passive = self.case(Case::Passive);
        let _ = writeln!(
            s,
            "  passive: max |p-pd| {:.5} m <= bound {PASSIVE_BOUND_FACTOR} x max|F|/K_t = {:.5} m: {}",
            passive.max_errors().0,
            passive.passive_bound(),
            if passive.max_errors().0 <= passive.passive_bound() { "yes" } else { "NO" }
        );
        let _ = writeln!(s, "  deflection vs K^-1 F after {SETTLE_TIME} s, max |e - F/K_t| / (|F|/K_t):");
        for r in &self.runs {
            let d = r.yield_deviation();
            let verdict = if r.case == Case::Resisting {
                format!(
                    " (within {:.0} %: {})",
                    100.0 * YIELD_TOLERANCE,
                    if d <= YIELD_TOLERANCE { "yes" } else { "NO" }
                )
            } else {
                String::new()
            };
            let _ = writeln!(s, "    {:<10} {:>6.2} %{verdict}", r.case.name(), 100.0 * d);
        }
        let _ = writeln!(s);
        let _ = writeln!(s, "  joint torque margins, limit - peak |tau| (N·m; % of the limit):");
        let _ = write!(s, "  joint  limit");
        for r in &self.runs {
            let _ = write!(s, "  {:>20}", r.case.name());
        }
        let _ = writeln!(s);
        for i in 0..6 {
            let lim = ur10::TORQUE_LIMITS[i];
            let _ = write!(s, "  {:<5}  {:>5.0}", i + 1, lim);
            for r in &self.runs {
                let m = lim - r.peak_torques()[i];
                let _ = write!(s, "  {:>11.3} ({:>5.1} %)", m, 100.0 * m / lim);
            }
            let _ = writeln!(s);
        }
        let _ = writeln!(s);
        let _ = writeln!(s, "files:");
        for f in &self.files {
            let _ = writeln!(s, "  {}", f.display());
        }
        s
    }
}
