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
//! of the README's timing, and the poorly excited test files
//! ([`kanegen::identify::excitation::simulate_command`] does the work).

fn main() -> std::process::ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match kanegen::identify::excitation::simulate_command(&args) {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            std::process::ExitCode::FAILURE
        }
    }
}
