//! Generated UR10 functions vs the recursive `f64` reference
//! (`kanegen_codegen::algo`, the same algorithms run at run time over a
//! `MultiBody`), measured in the same run. `cargo bench --bench dynamics`.
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use kanegen::codegen::{algo, Config, Robot};
use kanegen::ur10;
use std::hint::black_box;

// The state and the four-lane batch every benchmark uses.
#[path = "../ur10-generated/examples/common/calls.rs"]
mod calls;
use calls::{lanes, lanes8, PAYLOAD, Q, QD, QDD, TAU};
// Task-space terms assembled by hand from the existing functions (issue 22's
// interim reference; benches/pinocchio/targets.sh compares it with Pinocchio).
#[path = "pinocchio/task_space_hand.rs"]
mod task_space_hand;

/// `f` as a routine for `b.iter` that keeps its result where `f` wrote it
/// and hands only its address to `black_box`. `b.iter(f)` would pass the
/// value itself, which moves it on every iteration: for `mass_matrix` a
/// 288-byte `memcpy` call right after the function's stores to the same
/// bytes, which made the measured time 75.5 ns where the function takes
/// 51.5 (criterion, 2026-12-16, same build). Pinocchio's benchmark, like a
/// caller, uses the result where it is (`data.M`).
fn in_place<T>(mut f: impl FnMut() -> T) -> impl FnMut() {
    move || {
        let out = f();
        black_box(&out);
    }
}

fn bench(c: &mut Criterion) {
    let mb = Config::new(Robot::ur10()).multibody().expect("valid model");
    let mut g = c.benchmark_group("ur10");
    macro_rules! pair {
        ($name:literal, $gen:expr, $rec:expr) => {
            g.bench_function(BenchmarkId::new($name, "generated"), |b| b.iter(in_place($gen)));
            g.bench_function(BenchmarkId::new($name, "recursive"), |b| b.iter(in_place($rec)));
        };
    }
    pair!("forward_kinematics", || ur10::forward_kinematics(black_box(&Q)), || algo::forward_kinematics(
        &mb,
        black_box(&Q)
    ));
    pair!("jacobian", || ur10::jacobian(black_box(&Q)), || algo::jacobian(&mb, black_box(&Q)));
    pair!("torques", || ur10::torques(black_box(&Q), black_box(&QD), black_box(&QDD)), || algo::rnea(
        &mb,
        black_box(&Q),
        black_box(&QD),
        black_box(&QDD)
    ));
    pair!("gravity", || ur10::gravity(black_box(&Q)), || algo::gravity(&mb, black_box(&Q)));
    pair!("mass_matrix", || ur10::mass_matrix(black_box(&Q)), || algo::mass_matrix(&mb, black_box(&Q)));
    pair!("bias", || ur10::bias(black_box(&Q), black_box(&QD)), || algo::bias(&mb, black_box(&Q), black_box(&QD)));
    pair!("forward_dynamics", || ur10::forward_dynamics(black_box(&Q), black_box(&QD), black_box(&TAU)), || {
        algo::forward_dynamics(&mb, black_box(&Q), black_box(&QD), black_box(&TAU))
    });
    pair!("torques_derivatives", || ur10::torques_derivatives(black_box(&Q), black_box(&QD), black_box(&QDD)), || {
        algo::torques_derivatives(&mb, black_box(&Q[..]), black_box(&QD[..]), black_box(&QDD[..]))
    });
    pair!(
        "forward_dynamics_derivatives",
        || ur10::forward_dynamics_derivatives(black_box(&Q), black_box(&QD), black_box(&TAU)),
        || algo::forward_dynamics_derivatives(&mb, black_box(&Q[..]), black_box(&QD[..]), black_box(&TAU[..]))
    );
    pair!("mass_matrix_inverse", || ur10::mass_matrix_inverse(black_box(&Q)), || algo::mass_matrix_inverse(
        &mb,
        black_box(&Q[..])
    ));
    pair!("coriolis_matrix", || ur10::coriolis_matrix(black_box(&Q), black_box(&QD)), || algo::coriolis_matrix(
        &mb,
        black_box(&Q[..]),
        black_box(&QD[..])
    ));
    pair!("jacobian_dot", || ur10::jacobian_dot(black_box(&Q), black_box(&QD)), || algo::jacobian_dot(
        &mb,
        black_box(&Q[..]),
        black_box(&QD[..])
    ));
    pair!("jacobian_dot_qd", || ur10::jacobian_dot_qd(black_box(&Q), black_box(&QD)), || algo::jacobian_dot_qd(
        &mb,
        black_box(&Q[..]),
        black_box(&QD[..])
    ));
    pair!("all_terms", || ur10::all_terms(black_box(&Q), black_box(&QD)), || algo::all_terms(
        &mb,
        black_box(&Q[..]),
        black_box(&QD[..])
    ));
    pair!("regressor", || ur10::regressor(black_box(&Q), black_box(&QD), black_box(&QDD)), || algo::regressor(
        &mb,
        black_box(&Q[..]),
        black_box(&QD[..]),
        black_box(&QDD[..])
    ));
    g.bench_function(BenchmarkId::new("base_regressor", "generated"), |b| {
        b.iter(in_place(|| ur10::base_regressor(black_box(&Q), black_box(&QD), black_box(&QDD))))
    });
    g.bench_function(BenchmarkId::new("torques_with_payload", "generated"), |b| {
        b.iter(in_place(|| {
            ur10::torques_with_payload(black_box(&Q), black_box(&QD), black_box(&QDD), black_box(&PAYLOAD))
        }))
    });
    // `all_terms` against the six functions it replaces, called one after another.
    g.bench_function(BenchmarkId::new("all_terms", "separate_calls"), |b| {
        b.iter(in_place(|| {
            let (q, qd) = (black_box(&Q), black_box(&QD));
            (
                ur10::forward_kinematics(q),
                ur10::jacobian(q),
                ur10::jacobian_dot_qd(q, qd),
                ur10::mass_matrix(q),
                ur10::bias(q, qd),
                ur10::gravity(q),
            )
        }))
    });
    // What a user writes today for operational-space control: the full
    // task-space set, and Λ alone, from all_terms (or jacobian) plus
    // mass_matrix_inverse and 6×6 products and a Cholesky inverse in Rust.
    g.bench_function(BenchmarkId::new("task_space_terms", "hand"), |b| {
        b.iter(in_place(|| {
            let (q, qd) = (black_box(&Q), black_box(&QD));
            let t = ur10::all_terms(q, qd);
            task_space_hand::terms(&ur10::mass_matrix_inverse(q), &t.jacobian, &t.bias, &t.gravity, &t.jacobian_dot_qd)
        }))
    });
    g.bench_function(BenchmarkId::new("task_space_inertia", "hand"), |b| {
        b.iter(in_place(|| {
            let q = black_box(&Q);
            task_space_hand::inertia(&ur10::mass_matrix_inverse(q), &ur10::jacobian(q)).0
        }))
    });
    // Issue 22's generated task-space functions (benches/pinocchio/targets.sh:
    // 5x Pinocchio's route A full set, 8x its fastest Lambda route).
    g.bench_function(BenchmarkId::new("task_space_terms", "generated"), |b| {
        b.iter(in_place(|| ur10::task_space_terms(black_box(&Q), black_box(&QD))))
    });
    g.bench_function(BenchmarkId::new("task_space_inertia", "generated"), |b| {
        b.iter(in_place(|| ur10::task_space_inertia(black_box(&Q))))
    });
    // The x4 batch functions (four states per call) against four scalar calls.
    let lane = |x: &[[f64; 4]; 6], k: usize| x.map(|l| l[k]);
    let (q4, qd4, qdd4, tau4) = (lanes(Q), lanes(QD), lanes(QDD), lanes(TAU));
    macro_rules! batch {
        ($name:literal, $x4:expr, $scalar:expr) => {
            g.bench_function(BenchmarkId::new($name, "x4"), |b| b.iter(in_place($x4)));
            g.bench_function(BenchmarkId::new($name, "scalar_x4"), |b| b.iter(in_place(|| [0, 1, 2, 3].map($scalar))));
        };
    }
    batch!("torques", || ur10::x4::torques(black_box(&q4), black_box(&qd4), black_box(&qdd4)), |k| ur10::torques(
        black_box(&lane(&q4, k)),
        black_box(&lane(&qd4, k)),
        black_box(&lane(&qdd4, k))
    ));
    batch!("mass_matrix", || ur10::x4::mass_matrix(black_box(&q4)), |k| ur10::mass_matrix(black_box(&lane(&q4, k))));
    batch!("forward_dynamics", || ur10::x4::forward_dynamics(black_box(&q4), black_box(&qd4), black_box(&tau4)), |k| {
        ur10::forward_dynamics(black_box(&lane(&q4, k)), black_box(&lane(&qd4, k)), black_box(&lane(&tau4, k)))
    });
    batch!("forward_kinematics", || ur10::x4::forward_kinematics(black_box(&q4)), |k| ur10::forward_kinematics(
        black_box(&lane(&q4, k))
    ));
    let (qf, qdf, qddf) = (Q.map(|x| x as f32), QD.map(|x| x as f32), QDD.map(|x| x as f32));
    g.bench_function(BenchmarkId::new("torques", "generated_f32"), |b| {
        b.iter(in_place(|| ur10::f32::torques(black_box(&qf), black_box(&qdf), black_box(&qddf))))
    });
    // The eight-lane f32 batch against eight scalar f32 calls and two x4
    // calls (the same eight states).
    let (q8, qd8, qdd8, tau8) = (lanes8(Q), lanes8(QD), lanes8(QDD), lanes8(TAU));
    let lane8 = |x: &[[f32; 8]; 6], k: usize| x.map(|l| l[k]);
    // The same states as two f64 batches of four, converted before timing.
    let halves = |x: &[[f32; 8]; 6]| -> [[[f64; 4]; 6]; 2] {
        std::array::from_fn(|h| x.map(|l| std::array::from_fn(|k| f64::from(l[4 * h + k]))))
    };
    let (q4s, qd4s, qdd4s, tau4s) = (halves(&q8), halves(&qd8), halves(&qdd8), halves(&tau8));
    macro_rules! batch8 {
        ($name:literal, $x8:expr, $scalar:expr, $x4:expr) => {
            g.bench_function(BenchmarkId::new($name, "x8"), |b| b.iter(in_place($x8)));
            g.bench_function(BenchmarkId::new($name, "scalar_f32_x8"), |b| {
                b.iter(in_place(|| [0, 1, 2, 3, 4, 5, 6, 7].map($scalar)))
            });
            g.bench_function(BenchmarkId::new($name, "x4_x2"), |b| b.iter(in_place(|| [0, 1].map($x4))));
        };
    }
    batch8!(
        "torques",
        || ur10::f32::x8::torques(black_box(&q8), black_box(&qd8), black_box(&qdd8)),
        |k| ur10::f32::torques(black_box(&lane8(&q8, k)), black_box(&lane8(&qd8, k)), black_box(&lane8(&qdd8, k))),
        |h| ur10::x4::torques(black_box(&q4s[h]), black_box(&qd4s[h]), black_box(&qdd4s[h]))
    );
    batch8!(
        "forward_dynamics",
        || ur10::f32::x8::forward_dynamics(black_box(&q8), black_box(&qd8), black_box(&tau8)),
        |k| ur10::f32::forward_dynamics(
            black_box(&lane8(&q8, k)),
            black_box(&lane8(&qd8, k)),
            black_box(&lane8(&tau8, k))
        ),
        |h| ur10::x4::forward_dynamics(black_box(&q4s[h]), black_box(&qd4s[h]), black_box(&tau4s[h]))
    );
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .warm_up_time(std::time::Duration::from_millis(500))
        .measurement_time(std::time::Duration::from_secs(2));
    targets = bench
}
criterion_main!(benches);
