//! Prints the operation count of every generated function for a robot
//! (the UR10 by default, or a description file), one line each:
//!
//! ```sh
//! cargo run --release -p kanegen-codegen --example op_counts
//! cargo run --release -p kanegen-codegen --example op_counts -- robots/panda.toml
//! ```
//!
//! `total` is mul + add + neg + div, what the README's op-count table sums.
use kanegen_codegen::{Config, Function, Robot};
use std::process::ExitCode;

fn main() -> ExitCode {
    let config = match std::env::args().nth(1) {
        Some(path) => Config::from_file(path),
        None => Config::new(Robot::ur10()),
    };
    let mb = match config.multibody() {
        Ok(mb) => mb,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::FAILURE;
        }
    };
    for f in Function::EVERY {
        let ops = kanegen_codegen::trace::trace(&mb, f).op_count();
        println!("{:<28} {:>5} total  ({ops})", f.name(), ops.arithmetic());
    }
    ExitCode::SUCCESS
}
