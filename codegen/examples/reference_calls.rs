//! Calls one function of the recursive reference (`algo` over `f64`) on the
//! UR10 `N` times, for instruction counts with callgrind:
//!
//! ```sh
//! cargo build --release -p kanegen-codegen --example reference_calls
//! valgrind --tool=callgrind target/release/examples/reference_calls torques 1000
//! valgrind --tool=callgrind target/release/examples/reference_calls torques 0
//! ```
//!
//! The difference of the two totals over 1000 is the count per call.
use kanegen_codegen::{algo, Config, Robot};
use std::hint::black_box;
use std::process::ExitCode;

const Q: [f64; 6] = [0.3, -1.1, 1.4, -0.7, 0.9, 0.2];
const QD: [f64; 6] = [0.5, -0.4, 0.8, 1.2, -0.9, 1.5];
const QDD: [f64; 6] = [1.0, -2.0, 3.0, -1.5, 2.5, -3.0];
const TAU: [f64; 6] = [20.0, -80.0, -30.0, 5.0, 2.0, 1.0];

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().collect();
    let (Some(function), Some(Ok(n))) = (args.get(1), args.get(2).map(|n| n.parse::<usize>())) else {
        eprintln!("usage: reference_calls FUNCTION N (FUNCTION: forward_kinematics, jacobian, torques, gravity, mass_matrix, bias, forward_dynamics)");
        return ExitCode::FAILURE;
    };
    let mb = match Config::new(Robot::ur10()).multibody() {
        Ok(mb) => mb,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::FAILURE;
        }
    };
    let q = black_box(&Q[..]);
    let mut sum = 0.0;
    for _ in 0..n {
        sum += match function.as_str() {
            "forward_kinematics" => algo::forward_kinematics(&mb, q)[0][3],
            "jacobian" => algo::jacobian(&mb, q)[0][1],
            "torques" => algo::rnea(&mb, q, &QD, &QDD)[1],
            "gravity" => algo::gravity(&mb, q)[1],
            "mass_matrix" => algo::mass_matrix(&mb, q)[1][1],
            "bias" => algo::bias(&mb, q, &QD)[1],
            "forward_dynamics" => algo::forward_dynamics(&mb, q, &QD, &TAU)[1],
            other => {
                eprintln!("error: unknown function `{other}`");
                return ExitCode::FAILURE;
            }
        };
    }
    println!("{sum}");
    ExitCode::SUCCESS
}
