//! The whole identification workflow through the command line: simulate a
//! UR10 that is not the described one (every body's parameters scaled by
//! ±20 %, a 2 kg payload at the flange, friction on every joint, 1 % torque
//! noise), on a Fourier-series excitation; `kanegen identify --friction`
//! from q and τ alone; then `kanegen torques --parameters` on another
//! trajectory and `kanegen generate --parameters`.
//!
//! Tolerances (issue 9): the predicted torques within 1 % of each joint's
//! torque range on the other trajectory, and every well-excited base
//! parameter — one whose relative standard deviation the tool reports
//! below 1 % — within 2 % of the truth, `K π_true` (payload included).
//! Run with `-- --nocapture` to see the errors.

use crate::common;

use crate::common::nan_max;
use common::torques_cli::{csv_with_text, scratch};
use kanegen::codegen::parameters::base::BaseParameters;
use kanegen::codegen::parameters::standard_parameters;
use kanegen::codegen::{algo, Config};
use kanegen::identified::Identified;
use kanegen::identify::excitation::{peak_torques, perturbed_ur10, record, Fourier, Recording};
use std::path::{Path, PathBuf};
use std::process::Command;

const UR10: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/robots/ur10.toml");

fn kanegen(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_kanegen")).args(args).output().unwrap()
}

fn path(p: &Path) -> &str {
    p.to_str().unwrap()
}

fn write(rec: &Recording, file: &Path) {
    let mut out = std::io::BufWriter::new(std::fs::File::create(file).unwrap());
    record(rec, &mut out).unwrap();
}

#[test]
fn identify_then_predict_another_trajectory() {
    let dir = scratch("identify-e2e");
    let truth = perturbed_ur10(1).unwrap();
    let omega = std::f64::consts::TAU * 0.1;
    // Identification data: 20 s (two periods) at 1 kHz, q and τ only.
    let excitation = Fourier::random(6, 5, omega, 1.5, 0.8, 101, &[]);
    let noise: Vec<f64> = peak_torques(&truth, &excitation, 10.0, 2000).iter().map(|p| 0.01 * p).collect();
    let data: PathBuf = dir.join("recorded.csv");
    let rec = Recording {
        mb: &truth,
        trajectory: &excitation,
        samples: 20_000,
        dt: 1e-3,
        noise,
        seed: 201,
        full_state: false,
    };
    write(&rec, &data);
    let out = dir.join("identified.toml");
    let o = kanegen(&["identify", UR10, "--data", path(&data), "--friction", "--out", path(&out)]);
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "identify failed: {}", String::from_utf8_lossy(&o.stderr));
    println!("{stdout}");
    for f in ["identified.toml", "identified_fit.svg", "identified_fit.png"] {
        assert!(dir.join(f).is_file(), "{f} not written");
    }

    // The well-excited base parameters against the truth.
    let nominal = Config::from_file(UR10).multibody().unwrap();
    let base = BaseParameters::of(&nominal);
    let true_base = base.of_parameters(&standard_parameters(&truth));
    let file = Identified::read(&out).unwrap();
    assert_eq!(file.base.len(), 36);
    let mut well = 0;
    let mut worst: f64 = 0.0;
    let mut worst_sigmas: f64 = 0.0;
    println!("{:>3} {:>13} {:>13} {:>8} {:>8}  name", "#", "identified", "true", "%σ", "error %");
    for (k, (b, t)) in file.base.iter().zip(&true_base).enumerate() {
        let error = 100.0 * (b.value - t).abs() / t.abs();
        println!("{:>3} {:>13.6} {:>13.6} {:>8.3} {:>8.3}  {}", k + 1, b.value, t, b.sigma_percent, error, b.name);
        // The reported σ is honest: every error, well excited or not, is
        // within 4 σ (the differentiated q̈ adds a small bias the noise
        // model does not know of).
        let sigmas = (b.value - t).abs() / (b.sigma_percent / 100.0 * b.value.abs());
        worst_sigmas = worst_sigmas.max(sigmas);
        assert!(sigmas < 4.0, "base parameter {} `{}`: error {sigmas:.2} σ", k + 1, b.name);
        if b.sigma_percent < 1.0 {
            well += 1;
            worst = worst.max(error);
            assert!(error < 2.0, "base parameter {} `{}`: {} vs {t} ({error:.3} %)", k + 1, b.name, b.value);
        }
    }
    println!(
        "{well} well-excited base parameters (%σ < 1), worst error {worst:.3} %; worst error in σ {worst_sigmas:.2}"
    );
    assert!(well >= 8, "only {well} base parameters with %σ < 1");
    for (f, b) in file.friction.iter().zip(&truth.bodies) {
        let (ev, ec) = (
            100.0 * (f.viscous - b.friction.viscous).abs() / b.friction.viscous,
            100.0 * (f.coulomb - b.friction.coulomb).abs() / b.friction.coulomb,
        );
        println!(
            "friction {}: Fv {:.4} (true {}, {ev:.2} %), Fc {:.4} (true {}, {ec:.2} %)",
            f.joint, f.viscous, b.friction.viscous, f.coulomb, b.friction.coulomb
        );
        assert!(ec < 2.0 && ev < 5.0, "friction of {}", f.joint);
    }

    // Another trajectory (other coefficients, offsets and seed), noise-free
    // truth, predicted by `torques --parameters`.
    let other = Fourier::random(6, 5, omega * 1.3, 1.2, 0.6, 7, &[]);
    let trajectory = dir.join("other.csv");
    let rec = Recording {
        mb: &truth,
        trajectory: &other,
        samples: 8_000,
        dt: 1e-3,
        noise: vec![0.0; 6],
        seed: 0,
        full_state: true,
    };
    write(&rec, &trajectory);
    let predicted_file = dir.join("predicted.csv");
    let o = kanegen(&[
        "torques",
        "--trajectory",
        path(&trajectory),
        "--robot",
        UR10,
        "--parameters",
        path(&out),
        "--out",
        path(&predicted_file),
    ]);
    assert!(o.status.success(), "torques failed: {}", String::from_utf8_lossy(&o.stderr));
    let predicted = csv_with_text(&predicted_file);
    let taus: Vec<usize> = (1..=6).map(|j| predicted.column(&format!("tau{j}")).unwrap()).collect();
    let mut lo = [f64::INFINITY; 6];
    let mut hi = [f64::NEG_INFINITY; 6];
    let mut err = [0.0_f64; 6];
    for (k, row) in predicted.rows.iter().enumerate() {
        let (q, qd, qdd) = other.state(k as f64 * 1e-3);
        let tau = algo::rnea(&truth, &q, &qd, &qdd);
        for j in 0..6 {
            lo[j] = lo[j].min(tau[j]);
            hi[j] = hi[j].max(tau[j]);
            err[j] = err[j].max((row[taus[j]] - tau[j]).abs());
        }
    }
    for j in 0..6 {
        let range = hi[j] - lo[j];
        let pct = 100.0 * err[j] / range;
        println!(
            "joint {}: max |τ_predicted − τ_true| = {:.4} N·m, {pct:.3} % of its range {range:.2} N·m",
            j + 1,
            err[j]
        );
        assert!(pct < 1.0, "joint {}: {pct:.3} % of its torque range", j + 1);
    }

    // The identified model as generated code: its base parameters are the
    // identified ones (to the printed digits, which round-trip).
    let generated = dir.join("ur10_identified.rs");
    let o = kanegen(&["generate", UR10, "--parameters", path(&out), "--out", path(&generated)]);
    assert!(o.status.success(), "generate failed: {}", String::from_utf8_lossy(&o.stderr));
    let code = std::fs::read_to_string(&generated).unwrap();
    let start = code.find("pub const BASE_PARAMETERS: [f64; 36] = [").expect("BASE_PARAMETERS in the module");
    let body = &code[start..];
    let list = &body[body.find('[').unwrap()..];
    let list = &list[list[1..].find('[').unwrap() + 2..list.find("];").unwrap()];
    let values: Vec<f64> =
        list.split(',').filter(|v| !v.trim().is_empty()).map(|v| v.trim().parse().unwrap()).collect();
    assert_eq!(values.len(), 36);
    for (k, (v, b)) in values.iter().zip(&file.base).enumerate() {
        assert!((v - b.value).abs() <= 1e-12 * b.value.abs().max(1.0), "BASE_PARAMETERS[{k}]: {v} vs {}", b.value);
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Noise-free data of a robot with known friction and armature
/// (`robots/friction_arm.toml`, a prismatic joint among its four), with
/// `q̇` and `q̈` in the file: without `--friction` its friction and armature
/// are subtracted and every base parameter comes out as `K π` of the
/// description to 1e-10 (relative to the largest); with `--friction` the
/// friction is identified to 1e-10 as well.
#[test]
fn noise_free_data_give_the_described_parameters() {
    let dir = scratch("identify-exact");
    let robot = concat!(env!("CARGO_MANIFEST_DIR"), "/robots/friction_arm.toml");
    let mb = Config::from_file(robot).multibody().unwrap();
    let n = mb.dof();
    let motion = Fourier::random(n, 5, std::f64::consts::TAU * 0.1, 3.0, 1.5, 11, &[]);
    let data = dir.join("exact.csv");
    let rec = Recording {
        mb: &mb,
        trajectory: &motion,
        samples: 4_000,
        dt: 5e-3,
        noise: vec![0.0; n],
        seed: 0,
        full_state: true,
    };
    write(&rec, &data);
    let base = BaseParameters::of(&mb);
    let truth = base.of_parameters(&standard_parameters(&mb));
    let scale = truth.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    for friction in [false, true] {
        let out = dir.join(format!("identified_{friction}.toml"));
        let mut args = vec!["identify", robot, "--data", path(&data), "--out", path(&out)];
        if friction {
            args.push("--friction");
        }
        let o = kanegen(&args);
        assert!(o.status.success(), "identify failed: {}", String::from_utf8_lossy(&o.stderr));
        let file = Identified::read(&out).unwrap();
        assert_eq!(file.base.len(), base.len());
        let worst = file.base.iter().zip(&truth).map(|(b, t)| (b.value - t).abs()).fold(0.0, nan_max) / scale;
        println!(
            "friction_arm, --friction {friction}: NB = {}, worst base error {worst:.2e} of the largest",
            base.len()
        );
        assert!(worst < 1e-10, "worst base parameter error {worst:e}");
        assert_eq!(file.friction.is_empty(), !friction);
        for (f, b) in file.friction.iter().zip(&mb.bodies) {
            let e = (f.viscous - b.friction.viscous).abs().max((f.coulomb - b.friction.coulomb).abs());
            assert!(e < 1e-10 * (1.0 + b.friction.viscous.max(b.friction.coulomb)), "friction of {}: {f:?}", f.joint);
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
