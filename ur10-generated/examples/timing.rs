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
use calls::CALLS as FUNCTIONS;
use std::process::ExitCode;
use std::time::Instant;

#[path = "common/calls.rs"]
mod calls;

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
