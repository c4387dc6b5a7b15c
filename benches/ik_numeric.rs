//! Numeric inverse kinematics (damped least squares,
//! `kanegen_codegen::ik::kernel`), time to convergence from seeds within
//! 0.5 rad of a solution: the Panda over the recursive `f64` reference
//! (`ik::numeric::solve_numeric` on `algo::forward_kinematics` and
//! `algo::jacobian`), and the UR10 over both the recursive reference and its
//! generated `forward_kinematics` and `jacobian` (what a generated solver
//! will call). Each benchmark cycles through 128 problems (q uniform in the
//! limits, pose = FK(q), seed = q + U(−0.5, 0.5) clamped), so criterion's
//! time is the mean over them; the median over problems is printed first.
//! `cargo bench --bench ik_numeric`.
use criterion::{criterion_group, criterion_main, Criterion};
use kanegen::codegen::ik::kernel::{damped_least_squares, DlsResult, DlsSettings};
use kanegen::codegen::ik::numeric::{limits, revolute, solve_numeric};
use kanegen::codegen::rng::SplitMix64;
use kanegen::codegen::{algo, Config, MultiBody, Robot};
use kanegen::ur10;
use std::hint::black_box;
use std::time::Instant;

struct Problem {
    pose: [[f64; 4]; 4],
    seed: Vec<f64>,
}

fn problems(mb: &MultiBody, count: usize) -> Vec<Problem> {
    let (lower, upper) = limits(mb);
    let mut rng = SplitMix64::new(11);
    (0..count)
        .map(|_| {
            let q: Vec<f64> = lower.iter().zip(&upper).map(|(l, u)| rng.uniform(*l, *u)).collect();
            let seed = (0..q.len()).map(|i| (q[i] + rng.uniform(-0.5, 0.5)).clamp(lower[i], upper[i])).collect();
            Problem { pose: algo::forward_kinematics(mb, &q), seed }
        })
        .collect()
}

/// The UR10's generated functions under the kernel's interface.
fn ur10_generated(p: &Problem, lower: &[f64], upper: &[f64], revolute: &[bool]) -> ([f64; 6], DlsResult) {
    let fk = |q: &[f64], t: &mut [[f64; 4]; 4]| {
        let q: &[f64; 6] = q.try_into().expect("6 joints");
        *t = ur10::forward_kinematics(q);
    };
    let jac = |q: &[f64], out: &mut [f64]| {
        let q: &[f64; 6] = q.try_into().expect("6 joints");
        out.copy_from_slice(ur10::jacobian(q).as_flattened());
    };
    let mut q: [f64; 6] = p.seed.clone().try_into().expect("6 joints");
    let mut work = [0.0; 36];
    let r = damped_least_squares(&fk, &jac, &p.pose, &mut q, lower, upper, revolute, &mut work, &DlsSettings::DEFAULT);
    (q, r)
}

/// The median over `problems` of each one's best-of-5 time (µs), and how many converged.
fn median_us(problems: &[Problem], solve: &dyn Fn(&Problem) -> bool) -> (f64, usize) {
    let mut times = Vec::new();
    for p in problems {
        let mut best = f64::INFINITY;
        for _ in 0..5 {
            let start = Instant::now();
            black_box(solve(black_box(p)));
            best = best.min(start.elapsed().as_secs_f64() * 1e6);
        }
        times.push(best);
    }
    times.sort_by(f64::total_cmp);
    (times[times.len() / 2], problems.iter().filter(|p| solve(p)).count())
}

fn bench(c: &mut Criterion) {
    let panda =
        Config::from_file(concat!(env!("CARGO_MANIFEST_DIR"), "/robots/panda.toml")).multibody().expect("panda");
    let ur = Config::new(Robot::ur10()).multibody().expect("ur10");
    let (panda_problems, ur_problems) = (problems(&panda, 128), problems(&ur, 128));
    let settings = DlsSettings::DEFAULT;
    let (lower, upper) = limits(&ur);
    let flags = revolute(&ur);
    // The generated Jacobian is the reference's, row for row.
    let q = &ur_problems[0].seed;
    let reference = algo::jacobian(&ur, q);
    let generated = ur10::jacobian(&q.clone().try_into().unwrap());
    for r in 0..6 {
        for j in 0..6 {
            assert!((reference[r][j] - generated[r][j]).abs() < 1e-12, "J[{r}][{j}]");
        }
    }

    let panda_solve = |p: &Problem| solve_numeric(&panda, &p.pose, &p.seed, &settings).converged;
    let ur_solve = |p: &Problem| solve_numeric(&ur, &p.pose, &p.seed, &settings).converged;
    let ur_generated = |p: &Problem| ur10_generated(p, &lower, &upper, &flags).1.converged;
    for (name, problems, solve) in [
        ("panda, recursive", &panda_problems, &panda_solve as &dyn Fn(&Problem) -> bool),
        ("ur10, recursive", &ur_problems, &ur_solve),
        ("ur10, generated FK and J", &ur_problems, &ur_generated),
    ] {
        let (median, converged) = median_us(problems, solve);
        println!(
            "{name}: median time to convergence {median:.2} µs over {} problems ({converged} converged)",
            problems.len()
        );
    }

    let mut g = c.benchmark_group("ik_numeric");
    for (name, problems, solve) in [
        ("panda_recursive", &panda_problems, &panda_solve as &dyn Fn(&Problem) -> bool),
        ("ur10_recursive", &ur_problems, &ur_solve),
        ("ur10_generated", &ur_problems, &ur_generated),
    ] {
        let mut k = 0;
        g.bench_function(name, |b| {
            b.iter(|| {
                k = (k + 1) % problems.len();
                black_box(solve(black_box(&problems[k])))
            })
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
