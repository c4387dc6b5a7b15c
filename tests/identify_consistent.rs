//! Physically consistent identification (issue 25): the consistent fit
//! against the least squares on the README's trial recording and on a
//! noisy, short one; recovery of known parameters (a perturbed UR10 and
//! the Panda); the checks before use; and the excitation tool.
//!
//! Tolerances: the consistent fit's M(q) positive definite at 10⁴ seeded
//! poses; its held-out torque error (RMS over a second trajectory, each
//! joint relative to its torque range) within 10 % of the least squares'
//! on the trial, and no worse on the noisy recording; base parameters
//! within 3 σ of the truth and friction within 5 % (F_v) and 2 % (F_c).
//! `-- --nocapture` prints the figures.

use crate::common;

use common::torques_cli::scratch;
use kanegen::codegen::parameters::base::BaseParameters;
use kanegen::codegen::parameters::standard_parameters;
use kanegen::codegen::{algo, Config, MultiBody};
use kanegen::consistency;
use kanegen::identified::Identified;
use kanegen::identify::excitation::{peak_torques, perturbed_ur10, record, Fourier, Recording};
use std::path::{Path, PathBuf};
use std::process::Command;

const UR10: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/robots/ur10.toml");
const PANDA: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/robots/panda.toml");

fn write(dir: &Path, name: &str, rec: &Recording) -> PathBuf {
    let file = dir.join(name);
    let mut out = std::io::BufWriter::new(std::fs::File::create(&file).unwrap());
    record(rec, &mut out).unwrap();
    drop(out);
    file
}

fn identify(robot: &str, data: &Path, out: &Path, unconstrained: bool) -> kanegen::identify::Report {
    let req = kanegen::identify::Request {
        robot: robot.into(),
        data: data.to_path_buf(),
        friction: true,
        unconstrained,
        out: Some(out.to_path_buf()),
        ..Default::default()
    };
    kanegen::identify::run(&req).unwrap()
}

/// The robot a file gives (checks off: the least squares may fail them).
fn model(file: &Path, nominal: &MultiBody) -> MultiBody {
    kanegen::identified::load(file, nominal, None, &[], true).unwrap().0
}

/// Each joint's torque range of `truth` along `f` (`samples` at 1 kHz).
fn ranges(truth: &MultiBody, f: &Fourier, samples: usize) -> Vec<f64> {
    let n = truth.dof();
    let (mut lo, mut hi) = (vec![f64::INFINITY; n], vec![f64::NEG_INFINITY; n]);
    for k in (0..samples).step_by(5) {
        let (q, qd, qdd) = f.state(k as f64 * 1e-3);
        for (j, t) in algo::rnea(truth, &q, &qd, &qdd).iter().enumerate() {
            lo[j] = lo[j].min(*t);
            hi[j] = hi[j].max(*t);
        }
    }
    lo.iter().zip(&hi).map(|(l, h)| h - l).collect()
}

/// The RMS of `(τ_model − τ_truth) / range_j` over joints and 4000 samples
/// of another trajectory.
fn held_out(model: &MultiBody, truth: &MultiBody) -> f64 {
    let other = Fourier::random(truth.dof(), 5, std::f64::consts::TAU * 0.13, 1.2, 0.6, 7, &[]);
    let range = ranges(truth, &other, 4000);
    let mut sum = 0.0;
    let mut count = 0;
    for k in 0..4000 {
        let (q, qd, qdd) = other.state(k as f64 * 1e-3);
        let (a, b) = (algo::rnea(model, &q, &qd, &qdd), algo::rnea(truth, &q, &qd, &qdd));
        for j in 0..truth.dof() {
            sum += ((a[j] - b[j]) / range[j]).powi(2);
            count += 1;
        }
    }
    (sum / count as f64).sqrt()
}

fn indefinite(mb: &MultiBody) -> usize {
    consistency::indefinite_poses(mb, 10_000, 99).len()
}

/// Both fits of one recording: (least squares, consistent) models.
fn both(name: &str, data: &Path, dir: &Path) -> (MultiBody, MultiBody) {
    let nominal = Config::from_file(UR10).multibody().unwrap();
    let (ls_file, c_file) = (dir.join(format!("{name}_ls.toml")), dir.join(format!("{name}_c.toml")));
    identify(UR10, data, &ls_file, true);
    let report = identify(UR10, data, &c_file, false);
    println!("{name}:\n{}", report.summary);
    (model(&ls_file, &nominal), model(&c_file, &nominal))
}

#[test]
fn the_trial_recording_gives_a_positive_definite_model_that_predicts_as_well() {
    // The README's recording: `identification_data 20000` (seed 1).
    let dir = scratch("consistent-trial");
    let truth = perturbed_ur10(1).unwrap();
    let excitation = Fourier::random(6, 5, std::f64::consts::TAU * 0.1, 1.5, 0.8, 101, &[]);
    let noise: Vec<f64> = peak_torques(&truth, &excitation, 10.0, 2000).iter().map(|p| 0.01 * p).collect();
    let rec = Recording {
        mb: &truth,
        trajectory: &excitation,
        samples: 20_000,
        dt: 1e-3,
        noise,
        seed: 201,
        full_state: false,
    };
    let data = write(&dir, "recorded.csv", &rec);
    let (ls, c) = both("trial", &data, &dir);
    let (bad_ls, bad_c) = (indefinite(&ls), indefinite(&c));
    let (e_ls, e_c) = (held_out(&ls, &truth), held_out(&c, &truth));
    println!("trial: M indefinite at {bad_ls} (least squares) and {bad_c} (consistent) of 10000 poses");
    println!("trial: held-out error {e_ls:.4e} (least squares), {e_c:.4e} (consistent)");
    assert!(bad_ls > 0, "the least squares was expected indefinite somewhere on this recording");
    assert_eq!(bad_c, 0);
    assert!(e_c <= 1.1 * e_ls, "{e_c} vs {e_ls}");
}

#[test]
fn a_noisy_short_recording_stays_positive_definite_and_predicts_no_worse() {
    let dir = scratch("consistent-noisy");
    let truth = perturbed_ur10(2).unwrap();
    let excitation = Fourier::random(6, 5, std::f64::consts::TAU * 0.2, 1.5, 0.8, 102, &[]);
    let samples = 5_000;
    let noise: Vec<f64> = ranges(&truth, &excitation, samples).iter().map(|r| 0.05 * r).collect();
    let rec = Recording { mb: &truth, trajectory: &excitation, samples, dt: 1e-3, noise, seed: 202, full_state: false };
    let data = write(&dir, "noisy.csv", &rec);
    let (ls, c) = both("noisy", &data, &dir);
    let (bad_ls, bad_c) = (indefinite(&ls), indefinite(&c));
    let (e_ls, e_c) = (held_out(&ls, &truth), held_out(&c, &truth));
    println!("noisy: M indefinite at {bad_ls} (least squares) and {bad_c} (consistent) of 10000 poses");
    println!("noisy: held-out error {e_ls:.4e} (least squares), {e_c:.4e} (consistent)");
    assert!(bad_ls > 0, "the least squares was expected indefinite on this recording");
    assert_eq!(bad_c, 0);
    assert!(e_c <= e_ls, "{e_c} vs {e_ls}");
}

/// Identifies `robot`'s perturbed truth (with a payload and friction) from
/// an optimised excitation and checks the recovery.
fn recovers(robot: &str, name: &str) {
    let dir = scratch(name);
    let nominal = Config::from_file(robot).multibody().unwrap();
    let sim = kanegen::simulate::Args {
        robot: robot.into(),
        tip: None,
        lock: Vec::new(),
        trajectory: PathBuf::new(),
        payload: vec![1.5, 0.0, 0.0, 0.06],
        friction: vec![2.0, 3.0],
        noise: 1.0,
        perturb: 20.0,
        seed: 3,
        full_state: true,
        truth: None,
        out: PathBuf::new(),
    };
    let truth = kanegen::simulate::truth(&nominal, &sim).unwrap();
    let ex = kanegen::excite::Args {
        robot: robot.into(),
        tip: None,
        lock: Vec::new(),
        duration: 20.0,
        harmonics: 5,
        dt: 1e-3,
        max_acceleration: None,
        fraction: 0.9,
        evaluations: 10,
        seed: 4,
        out: PathBuf::new(),
    };
    let excitation = kanegen::excite::optimise(&nominal, &ex).trajectory;
    let noise: Vec<f64> = ranges(&truth, &excitation, 20_000).iter().map(|r| 0.01 * r).collect();
    let rec =
        Recording { mb: &truth, trajectory: &excitation, samples: 20_000, dt: 1e-3, noise, seed: 6, full_state: true };
    let data = write(&dir, "recorded.csv", &rec);
    let out = dir.join("identified.toml");
    let report = identify(robot, &data, &out, false);
    println!("{name}:\n{}", report.summary);
    let file = Identified::read(&out).unwrap();
    let base = BaseParameters::of(&nominal);
    let true_base = base.of_parameters(&standard_parameters(&truth));
    let mut worst: f64 = 0.0;
    for (k, (b, t)) in file.base.iter().zip(&true_base).enumerate() {
        let sigma = report.solution.sigma[k];
        let z = (b.value - t).abs() / sigma;
        worst = worst.max(z);
        assert!(z < 3.0, "{name}: base parameter {} `{}`: {} vs {t}: {z:.2} σ", k + 1, b.name, b.value);
    }
    println!("{name}: worst base-parameter error {worst:.2} σ over {}", file.base.len());
    for (f, b) in file.friction.iter().zip(&truth.bodies) {
        let ev = (f.viscous - b.friction.viscous).abs() / b.friction.viscous;
        let ec = (f.coulomb - b.friction.coulomb).abs() / b.friction.coulomb;
        assert!(ev < 0.05 && ec < 0.02, "{name}: friction of {}: Fv {} Fc {}", f.joint, f.viscous, f.coulomb);
    }
    // The file's bodies are consistent, and the checks pass.
    assert_eq!(file.body.len(), nominal.dof());
    kanegen::identified::load(&out, &nominal, None, &[], false).unwrap();
}

#[test]
fn a_perturbed_ur10_with_a_payload_is_recovered() {
    recovers(UR10, "recover-ur10");
}

#[test]
fn a_perturbed_panda_with_a_payload_is_recovered() {
    recovers(PANDA, "recover-panda");
}

fn kanegen(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_kanegen")).args(args).output().unwrap()
}

#[test]
fn generate_refuses_an_impossible_file_and_allow_inconsistent_overrides() {
    let dir = scratch("consistent-refusals");
    let nominal = Config::from_file(UR10).multibody().unwrap();
    // A [[body]] file whose wrist 3 breaks a triangle inequality, Ixx >
    // Iyy + Izz (its base parameters made to agree, so only the body check
    // can refuse it; M(q) stays positive definite).
    let mut pi = standard_parameters(&nominal);
    pi[54] = 3.0 * (pi[57] + pi[59]);
    let bad = nominal.with_parameters(&pi).unwrap();
    let sim = kanegen::simulate::Args {
        robot: UR10.into(),
        tip: None,
        lock: Vec::new(),
        trajectory: PathBuf::new(),
        payload: Vec::new(),
        friction: Vec::new(),
        noise: 0.0,
        perturb: 0.0,
        seed: 1,
        full_state: false,
        truth: None,
        out: PathBuf::new(),
    };
    let body_file = dir.join("bad_body.toml");
    std::fs::write(&body_file, kanegen::simulate::truth_file(&bad, &sim).to_toml().unwrap()).unwrap();
    let out = dir.join("bad.rs");
    let o = kanegen(&["generate", UR10, "--parameters", body_file.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{stderr}");
    assert!(stderr.contains("body `wrist3`: its pseudo-inertia is not positive semi-definite"), "{stderr}");
    assert!(stderr.contains("--allow-inconsistent"), "{stderr}");
    assert!(!out.exists(), "nothing written");
    // Without [[body]]: the base parameters only, judged by M(q): wrist 3
    // with a negative Izz makes M₆₆ < 0.
    let mut pi = standard_parameters(&nominal);
    pi[59] = -0.05;
    let indefinite = nominal.with_parameters(&pi).unwrap();
    let mut base_only = kanegen::simulate::truth_file(&indefinite, &sim);
    base_only.body.clear();
    base_only.fit = Some("unconstrained".into());
    let base_file = dir.join("bad_base.toml");
    std::fs::write(&base_file, base_only.to_toml().unwrap()).unwrap();
    let o = kanegen(&["generate", UR10, "--parameters", base_file.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{stderr}");
    assert!(stderr.contains("the mass matrix is not positive definite at q = ["), "{stderr}");
    assert!(stderr.contains("smallest eigenvalue -"), "{stderr}");
    // torques --parameters refuses it too.
    let csv_out = dir.join("t.csv");
    let traj = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/full_state.csv");
    let o = kanegen(&[
        "torques",
        "--trajectory",
        traj,
        "--robot",
        UR10,
        "--parameters",
        base_file.to_str().unwrap(),
        "--out",
        csv_out.to_str().unwrap(),
    ]);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{stderr}");
    assert!(stderr.contains("the mass matrix is not positive definite at q = ["), "{stderr}");
    assert!(!csv_out.exists());
    // A negative friction is refused, naming the joint.
    let mut negative = kanegen::simulate::truth_file(&nominal, &sim);
    negative.friction[3].coulomb = -1.0;
    let friction_file = dir.join("negative_friction.toml");
    std::fs::write(&friction_file, negative.to_toml().unwrap()).unwrap();
    let o =
        kanegen(&["generate", UR10, "--parameters", friction_file.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{stderr}");
    assert!(stderr.contains("joint `wrist1`: Coulomb friction -1.0000e0 is negative"), "{stderr}");
    // --allow-inconsistent generates anyway, with a warning.
    let o = kanegen(&[
        "generate",
        UR10,
        "--parameters",
        body_file.to_str().unwrap(),
        "--allow-inconsistent",
        "--out",
        out.to_str().unwrap(),
    ]);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{stderr}");
    assert!(stderr.contains("warning: ") && stderr.contains("used anyway (--allow-inconsistent)"), "{stderr}");
    assert!(std::fs::read_to_string(&out).unwrap().contains("pub fn torques"));
}

#[test]
fn identify_wants_a_toml_output_and_hints_at_friction() {
    let dir = scratch("consistent-hints");
    // The description has no friction; the simulated arm has some.
    let nominal = Config::from_file(UR10).multibody().unwrap();
    let mut truth = nominal.clone();
    truth.bodies.iter_mut().for_each(|b| b.friction = kanegen::codegen::Friction { viscous: 3.0, coulomb: 6.0 });
    let excitation = Fourier::random(6, 5, std::f64::consts::TAU * 0.1, 1.5, 0.8, 11, &[]);
    let rec = Recording {
        mb: &truth,
        trajectory: &excitation,
        samples: 10_000,
        dt: 1e-3,
        noise: vec![0.2; 6],
        seed: 12,
        full_state: true,
    };
    let data = write(&dir, "friction.csv", &rec);
    let o =
        kanegen(&["identify", UR10, "--data", data.to_str().unwrap(), "--out", dir.join("id.txt").to_str().unwrap()]);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr.contains("give a file ending in .toml"), "{stderr}");
    let req = |friction| kanegen::identify::Request {
        robot: UR10.into(),
        data: data.clone(),
        friction,
        out: Some(dir.join("id.toml")),
        ..Default::default()
    };
    let summary = kanegen::identify::run(&req(false)).unwrap().summary;
    assert!(summary.contains("hint: the residuals correlate with sign(qd) on joints 1–6"), "{summary}");
    assert!(summary.contains(": try --friction"), "{summary}");
    let summary = kanegen::identify::run(&req(true)).unwrap().summary;
    assert!(!summary.contains("hint:"), "{summary}");
}

#[test]
fn excite_stays_within_every_limit_and_beats_random_trajectories() {
    let dir = scratch("excite");
    let out = dir.join("excitation.csv");
    let o = kanegen(&[
        "excite",
        UR10,
        "--duration",
        "10",
        "--evaluations",
        "40",
        "--seed",
        "2",
        "--out",
        out.to_str().unwrap(),
    ]);
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let reported: f64 = stdout
        .split("condition number of the base regressor ")
        .nth(1)
        .and_then(|s| s.split_whitespace().next())
        .and_then(|s| s.parse().ok())
        .expect("a condition number");
    let nominal = Config::from_file(UR10).multibody().unwrap();
    let limits = kanegen::excite::bounds(&nominal, None);
    let table = kanegen::csv::read(&out).unwrap();
    assert_eq!(table.rows.len(), 10_000, "10 s at 1 kHz");
    // It starts at rest.
    for j in 0..6 {
        assert!(table.rows[0][7 + j].abs() < 1e-12 && table.rows[0][13 + j].abs() < 1e-12, "joint {}", j + 1);
    }
    for row in &table.rows {
        for (j, l) in limits.iter().enumerate() {
            let (q, qd, qdd) = (row[1 + j], row[7 + j], row[13 + j]);
            assert!(q >= l.position[0] && q <= l.position[1], "q{} = {q}", j + 1);
            assert!(qd.abs() <= l.velocity && qdd.abs() <= l.acceleration, "joint {}: {qd}, {qdd}", j + 1);
        }
    }
    // Random Fourier trajectories of the same length, scaled into the same limits.
    let base = BaseParameters::of(&nominal);
    let t = kanegen::excite::times(10.0, 1e-3);
    let random: Vec<f64> = (0..5)
        .map(|s| {
            let f = Fourier::random(6, 5, std::f64::consts::TAU / 10.0, 1.0, 0.0, 1000 + s, &[]);
            kanegen::excite::condition(&nominal, &base, &kanegen::excite::fit_to_limits(&f, &limits, 0.9, &t))
        })
        .collect();
    println!("excite: optimised {reported}, random {random:?}");
    assert!(random.iter().all(|r| reported < *r), "{reported} vs {random:?}");
}
