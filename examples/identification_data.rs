//! Writes a simulated recording for `kanegen identify`: the UR10 of
//! `robots/ur10.toml` with its masses scaled by ±20 % (seeded), a 2 kg box
//! payload at the flange, friction per joint, on a Fourier-series
//! excitation trajectory (5 harmonics of 0.1 Hz, |q̇| ≤ 1.5 rad/s) sampled
//! at 1 kHz, with Gaussian torque noise of 1 % of each joint's peak torque.
//!
//! `cargo run --release --example identification_data -- SAMPLES OUT.csv [--hold J,J…] [--seed S] [--dt H] [--full-state]`
//!
//! `--dt` sets the time step (default 0.001 s); `--hold` keeps the listed joints (1-based) still; `--full-state` writes
//! `qd*` and `qdd*` too. The end-to-end test (`tests/identify_end_to_end.rs`)
//! uses the same model; this writes files of any size, e.g. the 10⁶ rows
//! of the README's timing, and the poorly excited test files.

use kanegen::identify::excitation::{peak_torques, record, Fourier, Recording};
use std::io::Write;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let usage = "usage: identification_data SAMPLES OUT.csv [--hold J,J…] [--seed S] [--dt H] [--full-state]";
    let samples: usize = args.first().ok_or(usage)?.parse()?;
    let out = args.get(1).ok_or(usage)?;
    let value = |flag: &str| args.iter().position(|a| a == flag).and_then(|i| args.get(i + 1));
    let hold: Vec<usize> = match value("--hold") {
        Some(list) => list.split(',').map(|j| j.trim().parse::<usize>().map(|j| j - 1)).collect::<Result<_, _>>()?,
        None => Vec::new(),
    };
    let seed: u64 = value("--seed").map_or(Ok(1), |s| s.parse())?;
    let mb = kanegen::identify::excitation::perturbed_ur10(seed)?;
    let trajectory = Fourier::random(mb.dof(), 5, std::f64::consts::TAU * 0.1, 1.5, 0.8, seed + 100, &hold);
    let noise: Vec<f64> = peak_torques(&mb, &trajectory, 10.0, 2000).iter().map(|p| 0.01 * p).collect();
    let rec = Recording {
        mb: &mb,
        trajectory: &trajectory,
        samples,
        dt: value("--dt").map_or(Ok(1e-3), |s| s.parse())?,
        noise,
        seed: seed + 200,
        full_state: args.iter().any(|a| a == "--full-state"),
    };
    let mut file = std::io::BufWriter::new(std::fs::File::create(out)?);
    record(&rec, &mut file)?;
    file.flush()?;
    Ok(())
}
