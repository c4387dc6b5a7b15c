//! kanegen's UR10 task-space terms against Pinocchio's route A, and their
//! timing in the C++ benchmark's loop. Not part of the cargo workspace:
//! `run.sh` compiles it with plain `rustc` against the generated UR10 code
//! as committed (`ur10-generated/snapshot/ur10.rs`, which `tests/snapshot.rs`
//! keeps equal to what `ur10-generated` builds).
//!
//! ```sh
//! rustc --edition 2021 -C opt-level=3 -o build/kanegen_check kanegen_check.rs
//! build/kanegen_check check build/baseline.out     # exit 1 on a mismatch
//! build/kanegen_check time [REPEATS ITERS]         # BENCH lines, as ur10.cpp
//! ```
//!
//! The terms are assembled by hand (`task_space_hand.rs`) from `all_terms`
//! (J, b, g, J̇q̇) and `mass_matrix_inverse`. Built with
//! `--cfg kanegen_task_space` (run.sh does when the snapshot has
//! `task_space_terms`), the generated `task_space_terms` and
//! `task_space_inertia` are checked and timed as well.
use std::collections::HashMap;
use std::hint::black_box;
use std::process::ExitCode;
use std::time::Instant;

#[allow(clippy::all, unused)]
mod ur10 {
    include!("../../ur10-generated/snapshot/ur10.rs");
}
mod task_space_hand;
use task_space_hand as hand;

type M6 = [[f64; 6]; 6];
/// Pinocchio's world (the URDF's base_link) is kanegen's D-H base turned by
/// π about z: x and y components flip, in both the linear and angular rows.
const S: [f64; 6] = [-1.0, -1.0, 1.0, -1.0, -1.0, 1.0];
const TOLERANCE: f64 = 1e-9;

fn hand_terms(q: &[f64; 6], qd: &[f64; 6]) -> hand::Terms {
    let t = ur10::all_terms(q, qd);
    hand::terms(&ur10::mass_matrix_inverse(q), &t.jacobian, &t.bias, &t.gravity, &t.jacobian_dot_qd)
}

fn hand_inertia(q: &[f64; 6]) -> M6 {
    hand::inertia(&ur10::mass_matrix_inverse(q), &ur10::jacobian(q)).0
}

/// Matrices in Pinocchio's frame: rows (`rows`) and columns (`cols`) that
/// are task-space get S on that side.
fn to_pin(m: &M6, rows: bool, cols: bool) -> Vec<f64> {
    let mut out = Vec::with_capacity(36);
    for i in 0..6 {
        for j in 0..6 {
            out.push(m[i][j] * if rows { S[i] } else { 1.0 } * if cols { S[j] } else { 1.0 });
        }
    }
    out
}

fn vec_to_pin(v: &[f64; 6], task: bool) -> Vec<f64> {
    (0..6).map(|i| v[i] * if task { S[i] } else { 1.0 }).collect()
}

/// Largest |a − b| over the largest |b| (`absolute`: over 1).
fn diff(a: &[f64], b: &[f64], absolute: bool) -> f64 {
    let d = a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max);
    let scale = if absolute { 1.0 } else { b.iter().map(|y| y.abs()).fold(0.0, f64::max) };
    d / scale
}

fn check(path: &str) -> Result<bool, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{path}: {e}"))?;
    let mut ts: HashMap<(usize, String), Vec<f64>> = HashMap::new();
    for (n, line) in text.lines().enumerate() {
        let f: Vec<&str> = line.split('\t').collect();
        if f.len() == 4 && f[0] == "TS" {
            let k = f[1].parse().map_err(|_| format!("{path}:{}: bad state number `{}`", n + 1, f[1]))?;
            let v = f[3]
                .split(' ')
                .map(str::parse)
                .collect::<Result<Vec<f64>, _>>()
                .map_err(|e| format!("{path}:{}: {e}", n + 1))?;
            ts.insert((k, f[2].to_string()), v);
        }
    }
    let get = |k: usize, name: &str| {
        ts.get(&(k, name.to_string())).ok_or_else(|| format!("{path}: no TS line `{name}` for state {k}"))
    };
    let arr = |v: &Vec<f64>| -> Result<[f64; 6], String> {
        v.as_slice().try_into().map_err(|_| format!("{path}: a joint vector has {} values, not 6", v.len()))
    };
    let mut ok = true;
    let mut k = 0;
    while ts.contains_key(&(k, "q".to_string())) {
        let (q, qd) = (arr(get(k, "q")?)?, arr(get(k, "qd")?)?);
        let t = hand_terms(&q, &qd);
        let a = ur10::all_terms(&q, &qd);
        // (name, kanegen in Pinocchio's frame, absolute?)
        let mut rows: Vec<(&str, Vec<f64>, bool)> = vec![
            ("Lambda", to_pin(&t.inertia, true, true), false),
            ("bias", vec_to_pin(&t.bias, true), false),
            ("gravity", vec_to_pin(&t.gravity, true), false),
            ("Jbar", to_pin(&t.dynamically_consistent_inverse, false, true), false),
            ("P", to_pin(&t.nullspace_projector, false, false), true),
            ("J", to_pin(&a.jacobian, true, false), false),
            ("b", vec_to_pin(&a.bias, false), false),
            ("g", vec_to_pin(&a.gravity, false), false),
            ("jdqd", vec_to_pin(&a.jacobian_dot_qd, true), false),
        ];
        rows.push(("Lambda (task_space_inertia by hand)", to_pin(&hand_inertia(&q), true, true), false));
        #[cfg(kanegen_task_space)]
        {
            let g = ur10::task_space_terms(&q, &qd);
            rows.push(("Lambda (generated task_space_terms)", to_pin(&g.inertia, true, true), false));
            rows.push(("bias (generated)", vec_to_pin(&g.bias, true), false));
            rows.push(("gravity (generated)", vec_to_pin(&g.gravity, true), false));
            rows.push(("Jbar (generated)", to_pin(&g.dynamically_consistent_inverse, false, true), false));
            rows.push(("P (generated)", to_pin(&g.nullspace_projector, false, false), true));
            rows.push((
                "Lambda (generated task_space_inertia)",
                to_pin(&ur10::task_space_inertia(&q), true, true),
                false,
            ));
        }
        let mut line = format!("check kanegen vs Pinocchio route A, state {k}:");
        for (name, kg, absolute) in &rows {
            let key = name.split(' ').next().unwrap_or(name);
            let d = diff(kg, get(k, key)?, *absolute);
            ok &= d < TOLERANCE;
            line += &format!(" {name} {d:.2e}{};", if *absolute { " (abs)" } else { "" });
        }
        println!("{line}");
        k += 1;
    }
    if k == 0 {
        return Err(format!("{path}: no TS lines (run the rebuilt ur10_baseline)"));
    }
    println!(
        "check kanegen vs Pinocchio task space (relative {TOLERANCE:e}, P absolute) at {k} states: {}",
        if ok { "ok" } else { "FAILED" }
    );
    Ok(ok)
}

fn bench(name: &str, repeats: usize, iters: u64, mut f: impl FnMut()) {
    for _ in 0..iters / 10 {
        f();
    }
    let mut ns: Vec<f64> = (0..repeats)
        .map(|_| {
            let t0 = Instant::now();
            for _ in 0..iters {
                f();
            }
            t0.elapsed().as_secs_f64() * 1e9 / iters as f64
        })
        .collect();
    ns.sort_by(f64::total_cmp);
    println!("BENCH\t{name}\t{:.1}\t{:.1}", ns[ns.len() / 2], ns[0]);
}

fn time(repeats: usize, iters: u64) {
    const Q: [f64; 6] = [0.3, -1.1, 1.4, -0.7, 0.9, 0.2];
    const QD: [f64; 6] = [0.5, -0.4, 0.8, 1.2, -0.9, 1.5];
    bench("kanegen all_terms + mass_matrix_inverse + hand 6x6 (full set)", repeats, iters, || {
        let t = hand_terms(black_box(&Q), black_box(&QD));
        black_box(&t);
    });
    bench("kanegen jacobian + mass_matrix_inverse + hand 6x6 -> Lambda", repeats, iters, || {
        let l = hand_inertia(black_box(&Q));
        black_box(&l);
    });
    #[cfg(kanegen_task_space)]
    {
        bench("kanegen task_space_terms (generated)", repeats, iters, || {
            let t = ur10::task_space_terms(black_box(&Q), black_box(&QD));
            black_box(&t);
        });
        bench("kanegen task_space_inertia (generated)", repeats, iters, || {
            let l = ur10::task_space_inertia(black_box(&Q));
            black_box(&l);
        });
    }
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.iter().map(String::as_str).collect::<Vec<_>>().as_slice() {
        ["check", path] => match check(path) {
            Ok(true) => ExitCode::SUCCESS,
            Ok(false) => ExitCode::FAILURE,
            Err(e) => {
                eprintln!("kanegen_check: {e}");
                ExitCode::FAILURE
            }
        },
        ["time", rest @ ..] if rest.len() <= 2 => {
            let repeats = rest.first().map_or(Ok(21), |s| s.parse::<usize>());
            let iters = rest.get(1).map_or(Ok(100_000), |s| s.parse::<u64>());
            match (repeats, iters) {
                (Ok(r), Ok(i)) if r > 0 && i > 0 => {
                    time(r, i);
                    ExitCode::SUCCESS
                }
                _ => {
                    eprintln!("kanegen_check: REPEATS and ITERS must be positive integers");
                    ExitCode::FAILURE
                }
            }
        }
        _ => {
            eprintln!("usage: kanegen_check check PINOCCHIO_OUTPUT | kanegen_check time [REPEATS ITERS]");
            ExitCode::from(2)
        }
    }
}
