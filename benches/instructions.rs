//! Instructions per call of every generated UR10 function, counted by
//! valgrind's callgrind (exact and repeatable, unlike wall-clock medians on
//! a shared machine).
//!
//! ```sh
//! cargo bench --bench instructions                 # print the table
//! cargo bench --bench instructions -- --check      # fail if a count grew > 3 % over the baseline
//! cargo bench --bench instructions -- --bless      # rewrite the baseline
//! ```
//!
//! Each function is run under callgrind `REPEATS` times and 0 times in the
//! same binary; the difference of the two totals over `REPEATS` is its count
//! per call. The baseline is `benches/instructions.baseline`, one
//! `name count` line per function; `.ci/run` runs `--check`.
#[path = "../ur10-generated/examples/common/calls.rs"]
mod calls;

use std::collections::BTreeMap;
use std::path::Path;
use std::process::{Command, ExitCode};

/// How many calls the count of one function is taken over.
const REPEATS: usize = 200;
/// The growth `--check` tolerates over the baseline.
const TOLERANCE: f64 = 0.03;
const BASELINE: &str = "benches/instructions.baseline";

/// The total instructions callgrind counts for this binary calling
/// `function` `calls` times.
fn callgrind_total(function: &str, calls: usize) -> Result<u64, String> {
    let exe = std::env::current_exe().map_err(|e| format!("cannot find this benchmark's binary: {e}"))?;
    let out = Command::new("valgrind")
        .args(["--tool=callgrind", "--callgrind-out-file=/dev/null"])
        .arg(exe)
        .args(["--call", function, &calls.to_string()])
        .output()
        .map_err(|e| format!("cannot run valgrind: {e}"))?;
    let stderr = String::from_utf8_lossy(&out.stderr);
    if !out.status.success() {
        return Err(format!("valgrind failed on `{function}`:\n{stderr}"));
    }
    stderr
        .lines()
        .find_map(|l| l.split("Collected :").nth(1))
        .and_then(|n| n.trim().parse().ok())
        .ok_or_else(|| format!("no `Collected :` line in callgrind's output:\n{stderr}"))
}

/// Instructions per call of every function.
fn measure() -> Result<Vec<(&'static str, u64)>, String> {
    let mut out = Vec::new();
    for (name, _) in calls::CALLS {
        let base = callgrind_total(name, 0)?;
        let total = callgrind_total(name, REPEATS)?;
        let per_call = total.saturating_sub(base) as f64 / REPEATS as f64;
        out.push((name, per_call.round() as u64));
    }
    Ok(out)
}

fn read_baseline(path: &Path) -> Result<BTreeMap<String, u64>, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let mut map = BTreeMap::new();
    for (i, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let mut parts = line.split_whitespace();
        match (parts.next(), parts.next().map(str::parse::<u64>), parts.next()) {
            (Some(name), Some(Ok(n)), None) => {
                map.insert(name.to_string(), n);
            }
            _ => return Err(format!("{}:{}: expected `NAME COUNT`, found `{line}`", path.display(), i + 1)),
        }
    }
    Ok(map)
}

fn run() -> Result<ExitCode, String> {
    let args: Vec<String> = std::env::args().skip(1).filter(|a| a != "--bench").collect();
    if let [flag, name, n] = &args[..] {
        if flag == "--call" {
            let n: usize = n.parse().map_err(|_| format!("bad call count `{n}`"))?;
            let (_, call) = calls::CALLS
                .into_iter()
                .find(|(f, _)| f == name)
                .ok_or_else(|| format!("unknown function `{name}`"))?;
            for _ in 0..n {
                call();
            }
            return Ok(ExitCode::SUCCESS);
        }
    }
    let (check, bless) = (args.iter().any(|a| a == "--check"), args.iter().any(|a| a == "--bless"));
    if Command::new("valgrind").arg("--version").output().is_err() {
        println!("instructions: skipped, valgrind is not installed");
        return Ok(ExitCode::SUCCESS);
    }
    let counts = measure()?;
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(BASELINE);
    let baseline = if check { read_baseline(&path)? } else { read_baseline(&path).unwrap_or_default() };
    println!("{:<30} {:>12} {:>12} {:>8}", "function", "instructions", "baseline", "change");
    let mut grown = Vec::new();
    for (name, n) in &counts {
        let (base, change) = match baseline.get(*name) {
            Some(&b) => (b.to_string(), format!("{:+.1} %", (*n as f64 / b as f64 - 1.0) * 100.0)),
            None => ("-".to_string(), String::new()),
        };
        println!("{name:<30} {n:>12} {base:>12} {change:>8}");
        match baseline.get(*name) {
            Some(&b) if *n as f64 > b as f64 * (1.0 + TOLERANCE) => grown.push(format!("{name}: {b} → {n}")),
            None if check => grown.push(format!("{name}: {n}, not in the baseline")),
            _ => {}
        }
    }
    if bless {
        let mut text = String::from(
            "# Instructions per call of the generated UR10 functions (callgrind),\n\
             # written by `cargo bench --bench instructions -- --bless`.\n",
        );
        for (name, n) in &counts {
            text.push_str(&format!("{name} {n}\n"));
        }
        kanegen::codegen::write_atomic(&path, text.as_bytes())
            .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        println!("wrote {}", path.display());
    } else if check && !grown.is_empty() {
        eprintln!(
            "error: instruction counts grew by more than {:.0} % over {BASELINE}:\n  {}\n\
             If this is intended, run `cargo bench --bench instructions -- --bless` and commit the baseline.",
            TOLERANCE * 100.0,
            grown.join("\n  ")
        );
        return Ok(ExitCode::FAILURE);
    }
    Ok(ExitCode::SUCCESS)
}

fn main() -> ExitCode {
    match run() {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
