//! `kanegen rehab`: the energy balance closes, the passive patient is
//! tracked within the bound the stiffness gives, the resisting patient
//! deflects the flange by K⁻¹ F, and the command writes files that parse.
//! The whole 6 s motion runs (about 0.1 s per case in a release build).

use crate::common::nan_max;
use kanegen::codegen::{Config, MultiBody, Robot};
use kanegen::csv;
use kanegen::rehab::{self, Case, Run, Settings};
use std::path::Path;
use std::process::Command;
use std::sync::OnceLock;

fn model() -> MultiBody {
    Config::new(Robot::ur10()).multibody().unwrap()
}

/// The three cases over the whole motion, simulated once.
fn runs() -> &'static [Run] {
    static RUNS: OnceLock<Vec<Run>> = OnceLock::new();
    RUNS.get_or_init(|| {
        let mb = model();
        Case::ALL.iter().map(|c| rehab::simulate(&mb, *c, &Settings::default()).unwrap()).collect()
    })
}

fn case(c: Case) -> &'static Run {
    runs().iter().find(|r| r.case == c).unwrap()
}

/// The required closure is 1e-5 of the work; this test holds it to 1e-9
/// (measured: 2.6e-13 at most, nominal patient).
const ENERGY_TOLERANCE: f64 = 1e-9;

#[test]
fn the_energy_balance_closes_and_every_term_counts() {
    for r in runs() {
        let n = r.t.len() - 1;
        assert_eq!(n, 6000, "{:?}: the whole 6 s at 1 kHz", r.case);
        let e = r.energy();
        assert!(e.relative() < ENERGY_TOLERANCE, "{:?}: residual {:e} J of {} J", r.case, e.residual, e.work);
        // The terms are not small: the arm is lifted (ΔV > 30 J) by the
        // controller's work, and the patient's work (nominal, resisting)
        // is a million times the residual, so leaving it out would fail.
        assert!(r.potential[n] - r.potential[0] > 30.0, "{:?}", r.case);
        assert!(r.work_controller[n] > 30.0, "{:?}", r.case);
        if r.case == Case::Passive {
            assert_eq!(r.work_patient[n], 0.0);
        } else {
            assert!(r.work_patient[n].abs() > 1.0 && r.work_patient[n].abs() > 1e6 * e.residual, "{:?}", r.case);
        }
        // The UR10 model has no joint friction: b − C q̇ − g is rounding
        // (measured 7e-17 J at most).
        assert!(r.friction.iter().all(|d| d.abs() < 1e-12), "{:?}: friction {:e} J", r.case, r.friction[n]);
    }
}

#[test]
fn a_passive_patient_is_tracked_within_the_bound_of_its_weight_over_the_stiffness() {
    let r = case(Case::Passive);
    let m_g = rehab::PATIENT_ARM_MASS * 9.81;
    // The interaction force is the arm's weight and inertia m (g − a):
    // within 5 % of m g along a slow motion.
    let peak = r.peak_force();
    assert!(peak >= 0.99 * m_g && peak <= 1.05 * m_g, "peak |F| = {peak} N against m g = {m_g} N");
    let (e, _) = r.max_errors();
    let bound = r.passive_bound();
    assert!((bound - rehab::PASSIVE_BOUND_FACTOR * peak / rehab::TRANSLATIONAL_STIFFNESS).abs() < 1e-15);
    assert!(e <= bound, "max |p − p_d| = {e} m over the bound {bound} m");
    // The bound is tight: the flange does sag by about m g / K_t (32.7 mm).
    assert!(e >= 0.95 * m_g / rehab::TRANSLATIONAL_STIFFNESS, "{e}");
    // The arm's weight acts at the flange origin, so it has no moment
    // there: once the start transient has decayed (2 s) the orientation
    // is held to 0.1 mrad (measured 2.3e-5 rad).
    let late = (2000..r.t.len()).map(|k| r.orientation_error(k)).fold(0.0, nan_max);
    assert!(late < 1e-4, "orientation error after 2 s: {late} rad");
}

#[test]
fn a_resisting_patient_deflects_the_flange_by_the_force_over_the_stiffness() {
    let r = case(Case::Resisting);
    let dev = r.yield_deviation();
    assert!(dev <= rehab::YIELD_TOLERANCE, "deflection off K⁻¹ F by {:.1} %", 100.0 * dev);
    // The force is the patient's 15 N down plus the arm's weight, so the
    // flange yields about (15 + 19.6) N / 600 N/m = 58 mm downwards.
    let k = r.t.len() - 1;
    let fz = rehab::RESISTING_FORCE[2] - rehab::PATIENT_ARM_MASS * 9.81;
    let expected = fz / rehab::TRANSLATIONAL_STIFFNESS;
    assert!((r.error[k][2] - expected).abs() <= 0.1 * expected.abs(), "ez = {} m, F_z/K = {expected} m", r.error[k][2]);
    // The nominal and passive cases also sit at K⁻¹ F once settled.
    for c in [Case::Nominal, Case::Passive] {
        assert!(case(c).yield_deviation() <= rehab::YIELD_TOLERANCE, "{c:?}: {}", case(c).yield_deviation());
    }
}

#[test]
fn a_bad_duration_is_refused_before_any_file_is_written() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("rehab-bad-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    for duration in [0.0, -1.0, 6.5, f64::NAN] {
        let e = rehab::run(&dir, &Settings { duration }).unwrap_err();
        assert!(matches!(e, kanegen::error::Error::Rehab(rehab::RehabError::Duration { .. })), "{e}");
        assert!(e.to_string().contains("outside (0, 6] s"), "{e}");
        assert!(!dir.exists(), "nothing is written");
    }
}

#[test]
fn the_command_writes_csv_svg_png_and_the_summary() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("rehab-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let o = Command::new(env!("CARGO_BIN_EXE_kanegen")).arg("rehab").arg("--out").arg(&dir).output().unwrap();
    let stdout = String::from_utf8(o.stdout).unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for c in Case::ALL {
        let t = csv::read(&dir.join(rehab::csv_name(c))).unwrap();
        assert_eq!(t.rows.len(), 6001, "{c:?}");
        let col = |n: &str| t.column(n).unwrap_or_else(|| panic!("{c:?}: no column {n}"));
        // The CSV is the simulation's record, to the last digit.
        let r = case(c);
        for k in [0, 777, 6000] {
            assert_eq!(t.rows[k][col("ez")], r.error[k][2]);
            assert_eq!(t.rows[k][col("tau2")], r.tau[k][1]);
            assert_eq!(t.rows[k][col("imbalance")], r.imbalance(k));
        }
        let worst = t.rows.iter().map(|row| row[col("imbalance")].abs()).fold(0.0, nan_max);
        assert!(worst < ENERGY_TOLERANCE * r.energy().work, "{c:?}");
    }
    let svg = std::fs::read_to_string(dir.join(format!("{}.svg", rehab::FIGURE_STEM))).unwrap();
    assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
    assert!(svg.contains("interaction force") && svg.matches("<polyline").count() >= 20);
    let png = std::fs::read(dir.join(format!("{}.png", rehab::FIGURE_STEM))).unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    assert_eq!(u32::from_be_bytes(png[16..20].try_into().unwrap()), 1400, "PNG width");
    let summary = std::fs::read_to_string(dir.join(rehab::SUMMARY_FILE)).unwrap();
    assert_eq!(summary, stdout, "the summary file is what the command printed");
    assert!(summary.contains("(within 10 %: yes)") && summary.contains("passive: max |p-pd|"), "{summary}");
    // No temporary files are left.
    let names: Vec<String> =
        std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    assert_eq!(names.len(), 6, "{names:?}");
}

#[test]
fn the_command_into_a_file_fails_cleanly() {
    let file = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("rehab-file-{}", std::process::id()));
    std::fs::write(&file, "x").unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_kanegen")).arg("rehab").arg("--out").arg(&file).output().unwrap();
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{stderr}");
    assert!(stderr.starts_with(&format!("error: {}: is a file", file.display())), "{stderr}");
    assert_eq!(std::fs::read_to_string(&file).unwrap(), "x");
}
