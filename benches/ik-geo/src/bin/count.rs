//! Instructions per pose of each solver, counted by valgrind's callgrind
//! (exact and repeatable, unlike wall-clock times on a shared machine).
//!
//! ```sh
//! cargo build --release --bin count && target/release/count    # the table
//! target/release/count --call ik_geo/ur10 1000                  # what callgrind runs
//! target/release/count --time 200                               # interleaved wall clock
//! ```
//!
//! `--time R`: R rounds, each timing every solver once on all the poses,
//! one after the other, so load from other jobs falls on all of them
//! alike; prints the fastest and the median round in ns per pose. On a
//! shared machine the fastest round is the closest to an idle one.
//!
//! Each solver is run under callgrind on the first `NUM_POSES` poses of the
//! benchmark set and on none, in the same binary (same setup: the poses
//! and the solver are built either way); the difference of the two totals
//! over `NUM_POSES` is its count per pose, allocation included.
use ik_geo_bench::{
    poses, random_configurations, solve_all_ik_geo, solve_all_kanegen, solve_all_kanegen_closed_form, IkGeoUr10, Pose,
    NUM_POSES, SEED,
};
use std::hint::black_box;
use std::process::{Command, ExitCode};

/// A solver's unit of work: every solution of every pose given.
type Solve = fn(&IkGeoUr10, &[Pose]) -> usize;

/// The solvers, by their criterion names.
const SOLVERS: &[(&str, Solve)] = &[
    ("ik_geo/ur10", solve_all_ik_geo),
    ("kanegen/inverse_kinematics", |_, ps| solve_all_kanegen(ps)),
    ("kanegen/inverse_kinematics_closed_form", |_, ps| solve_all_kanegen_closed_form(ps)),
];

/// callgrind's total for this binary running `solver` on `n` poses.
fn callgrind_total(solver: &str, n: usize) -> Result<u64, String> {
    let exe = std::env::current_exe().map_err(|e| format!("cannot find this binary: {e}"))?;
    let out = Command::new("valgrind")
        .args(["--tool=callgrind", "--callgrind-out-file=/dev/null"])
        .arg(exe)
        .args(["--call", solver, &n.to_string()])
        .output()
        .map_err(|e| format!("cannot run valgrind: {e}"))?;
    let stderr = String::from_utf8_lossy(&out.stderr);
    if !out.status.success() {
        return Err(format!("valgrind failed on `{solver}`:\n{stderr}"));
    }
    stderr
        .lines()
        .find_map(|l| l.split("Collected :").nth(1))
        .and_then(|n| n.trim().parse().ok())
        .ok_or_else(|| format!("no `Collected :` line in callgrind's output:\n{stderr}"))
}

/// Runs `solver` on the first `n` poses (under callgrind).
fn call(solver: &str, n: &str) -> Result<(), String> {
    let (_, solve) = SOLVERS.iter().find(|(name, _)| *name == solver).ok_or_else(|| {
        format!("unknown solver `{solver}`; known: {:?}", SOLVERS.iter().map(|s| s.0).collect::<Vec<_>>())
    })?;
    let n: usize = n.parse().map_err(|e| format!("`{n}` is not a pose count: {e}"))?;
    let ps = poses(&random_configurations(NUM_POSES, SEED));
    let ik_geo = IkGeoUr10::new();
    let ps = ps.get(..n).ok_or_else(|| format!("{n} poses asked for, {NUM_POSES} in the set"))?;
    black_box(solve(black_box(&ik_geo), black_box(ps)));
    Ok(())
}

/// `--time R`: the interleaved wall-clock rounds.
fn time(rounds: &str) -> Result<(), String> {
    let rounds: usize = rounds.parse().map_err(|e| format!("`{rounds}` is not a round count: {e}"))?;
    if rounds == 0 {
        return Err("--time needs at least one round".into());
    }
    let ps = poses(&random_configurations(NUM_POSES, SEED));
    let ik_geo = IkGeoUr10::new();
    let mut ns: Vec<Vec<f64>> = vec![Vec::with_capacity(rounds); SOLVERS.len()];
    for _ in 0..rounds {
        for ((_, solve), times) in SOLVERS.iter().zip(&mut ns) {
            let start = std::time::Instant::now();
            black_box(solve(black_box(&ik_geo), black_box(&ps)));
            times.push(start.elapsed().as_nanos() as f64 / NUM_POSES as f64);
        }
    }
    println!("| solver | ns per pose, fastest of {rounds} rounds | median round |\n|---|---:|---:|");
    for ((name, _), times) in SOLVERS.iter().zip(&mut ns) {
        times.sort_by(f64::total_cmp);
        println!("| `{name}` | {:.0} | {:.0} |", times[0], times[times.len() / 2]);
    }
    Ok(())
}

fn run() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.as_slice() {
        [flag, solver, n] if flag == "--call" => call(solver, n),
        [flag, rounds] if flag == "--time" => time(rounds),
        [] => {
            println!("| solver | instructions per pose |\n|---|---:|");
            for (name, _) in SOLVERS {
                let base = callgrind_total(name, 0)?;
                let total = callgrind_total(name, NUM_POSES)?;
                let per_pose = total.saturating_sub(base) as f64 / NUM_POSES as f64;
                println!("| `{name}` | {per_pose:.0} |");
            }
            Ok(())
        }
        _ => Err(format!("usage: count [--call SOLVER N | --time ROUNDS]; got {args:?}")),
    }
}

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("count: {e}");
            ExitCode::FAILURE
        }
    }
}
