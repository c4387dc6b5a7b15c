//! The kanegen command line: the paper's experiments, the trajectory tool
//! and a summary of the generated UR10 code.
#![forbid(unsafe_code)]

use clap::{Parser, Subcommand};
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Parser)]
#[command(name = "kanegen", version, about = "UR10 kinematics and dynamics from generated, branch-free Rust")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Reproduce the paper's Figs. 2, 3 and 5: CSV, SVG and PNG per
    /// experiment, and a summary table with the physics checks.
    Paper {
        /// Directory for the output files (created if needed).
        #[arg(long, default_value = "out")]
        out: PathBuf,
    },
    /// Joint torques, flange path and limit margins for a joint trajectory
    /// CSV (`t,q1..q6`, optionally `qd1..qd6`, `qdd1..qdd6`).
    Torques {
        /// The input trajectory.
        #[arg(long)]
        trajectory: PathBuf,
        /// The output CSV (default: `<input stem>_torques.csv` next to the input).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Samples in the centred quadratic fit that differentiates q (odd, at least 3).
        #[arg(long, default_value_t = 5)]
        window: usize,
    },
    /// The generated torques at named poses, each generated function's
    /// operation count, and its deviation from the recursive reference.
    Summary {
        /// Random states to compare generated and recursive code on.
        #[arg(long, default_value_t = 1000)]
        states: usize,
        /// Seed of the random states.
        #[arg(long, default_value_t = 2024)]
        seed: u64,
    },
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Paper { out } => kanegen::paper::run(&out).map(|r| print!("{}", r.summary())),
        Command::Torques { trajectory, out, window } => {
            kanegen::trajectory::run(&trajectory, out.as_deref(), window).map(|r| print!("{}", r.summary))
        }
        Command::Summary { states, seed } => kanegen::summary::run(states, seed).map(|s| print!("{s}")),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
