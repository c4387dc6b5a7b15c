//! The generated Rust functions in the same loop as `benches/c/bench.c`
//! times the generated C (`benches/c/run.sh` runs both):
//!
//! ```sh
//! cargo run --release -p ur10-generated --example timing -- time [REPEATS ITERS]
//! cargo run --release -p ur10-generated --example timing -- count FUNCTION N   # for callgrind
//! ```
//!
//! Per function: a warm-up of ITERS/10 calls, then REPEATS runs of ITERS
//! calls; the median and minimum ns per call, tab-separated. Inputs and
//! outputs pass through `black_box` every call.
use std::hint::black_box;
use std::process::ExitCode;
use std::time::Instant;
use ur10_generated as ur10;

const Q: [f64; 6] = [0.3, -1.1, 1.4, -0.7, 0.9, 0.2];
const QD: [f64; 6] = [0.5, -0.4, 0.8, 1.2, -0.9, 1.5];
const QDD: [f64; 6] = [1.0, -2.0, 3.0, -1.5, 2.5, -3.0];
const TAU: [f64; 6] = [20.0, -80.0, -30.0, 5.0, 2.0, 1.0];

fn f32s(v: [f64; 6]) -> [f32; 6] {
    v.map(|x| x as f32)
}

/// One call of each function, by name.
const FUNCTIONS: [(&str, fn()); 15] = [
    ("forward_kinematics", || {
        black_box(ur10::forward_kinematics(black_box(&Q)));
    }),
    ("jacobian", || {
        black_box(ur10::jacobian(black_box(&Q)));
    }),
    ("torques", || {
        black_box(ur10::torques(black_box(&Q), black_box(&QD), black_box(&QDD)));
    }),
    ("gravity", || {
        black_box(ur10::gravity(black_box(&Q)));
    }),
    ("mass_matrix", || {
        black_box(ur10::mass_matrix(black_box(&Q)));
    }),
    ("bias", || {
        black_box(ur10::bias(black_box(&Q), black_box(&QD)));
    }),
    ("forward_dynamics", || {
        black_box(ur10::forward_dynamics(black_box(&Q), black_box(&QD), black_box(&TAU)));
    }),
    ("torques_derivatives", || {
        black_box(ur10::torques_derivatives(black_box(&Q), black_box(&QD), black_box(&QDD)));
    }),
    ("forward_dynamics_derivatives", || {
        black_box(ur10::forward_dynamics_derivatives(black_box(&Q), black_box(&QD), black_box(&TAU)));
    }),
    ("mass_matrix_inverse", || {
        black_box(ur10::mass_matrix_inverse(black_box(&Q)));
    }),
    ("coriolis_matrix", || {
        black_box(ur10::coriolis_matrix(black_box(&Q), black_box(&QD)));
    }),
    ("jacobian_dot", || {
        black_box(ur10::jacobian_dot(black_box(&Q), black_box(&QD)));
    }),
    ("jacobian_dot_qd", || {
        black_box(ur10::jacobian_dot_qd(black_box(&Q), black_box(&QD)));
    }),
    ("all_terms", || {
        black_box(ur10::all_terms(black_box(&Q), black_box(&QD)));
    }),
    ("f32::torques", || {
        black_box(ur10::f32::torques(black_box(&f32s(Q)), black_box(&f32s(QD)), black_box(&f32s(QDD))));
    }),
];

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let arg = |i: usize| args.get(i).map(String::as_str);
    match (arg(0), arg(1), arg(2)) {
        (Some("count"), Some(name), Some(n)) => {
            let (Some((_, f)), Ok(n)) = (FUNCTIONS.iter().find(|(f, _)| f == &name), n.parse::<u64>()) else {
                eprintln!("unknown function `{name}` or bad count `{n}`");
                return ExitCode::FAILURE;
            };
            for _ in 0..n {
                f();
            }
            ExitCode::SUCCESS
        }
        (Some("time"), repeats, iters) => {
            let (Ok(repeats), Ok(iters)) =
                (repeats.unwrap_or("21").parse::<usize>(), iters.unwrap_or("100000").parse::<u64>())
            else {
                eprintln!("usage: timing time [REPEATS ITERS]");
                return ExitCode::FAILURE;
            };
            for (name, f) in FUNCTIONS {
                for _ in 0..iters / 10 {
                    f();
                }
                let mut ns: Vec<f64> = (0..repeats.max(1))
                    .map(|_| {
                        let t0 = Instant::now();
                        for _ in 0..iters {
                            f();
                        }
                        t0.elapsed().as_nanos() as f64 / iters as f64
                    })
                    .collect();
                ns.sort_by(f64::total_cmp);
                println!("BENCH\t{name}\t{:.1}\t{:.1}", ns[ns.len() / 2], ns[0]);
            }
            ExitCode::SUCCESS
        }
        _ => {
            eprintln!("usage: timing time [REPEATS ITERS] | timing count FUNCTION N");
            ExitCode::FAILURE
        }
    }
}
