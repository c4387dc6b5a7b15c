//! Generation time: one successful `Config::generate` per iteration (it
//! panics on an error), i.e. validate and build the tree (checking that the
//! mass matrix is invertible when forward dynamics is requested), trace,
//! simplify, schedule, print and format. The `Config` and its robot are made
//! inside the iteration too (`Robot::ur10()`, a clone of the chain; small
//! next to generation). Group `generate`, 10 samples each:
//!
//! - `all/ur10`: `Robot::ur10()`, every default function, `f64` and `f32`;
//! - `torques_only/ur10`, `mass_matrix_only/ur10`: that one function, `f64` only;
//! - `all/panda_7`: `robots/panda.toml` (7 joints), read and parsed in
//!   every iteration, every default function, `f64` and `f32`;
//! - `all/chain_6`, `chain_12`, `chain_24`: seeded pseudo-random
//!   standard D-H chains of 6, 12 and 24 revolute joints (drawn once,
//!   outside the timing), every default function, `f64` and `f32`.
//!
//! `cargo bench --bench generation`.
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use kanegen::codegen::description::Description;
use kanegen::codegen::{Config, Function, Robot};

#[path = "../codegen/tests/common/dh_chain.rs"]
mod dh_chain;

/// A deterministic pseudo-random D-H chain of `n` revolute joints (the
/// same seed for every `n`), α cycling 0, π/2, −π/2.
fn chain(n: usize) -> Description {
    let alpha = [0.0, std::f64::consts::FRAC_PI_2, -std::f64::consts::FRAC_PI_2];
    dh_chain::dh_chain(n, 0x2545_F491_4F6C_DD1D, 0.0, |i| alpha[i % 3])
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("generate");
    g.sample_size(10);
    let panda = concat!(env!("CARGO_MANIFEST_DIR"), "/robots/panda.toml");
    g.bench_function(BenchmarkId::new("all", "ur10"), |b| b.iter(|| Config::new(Robot::ur10()).generate().unwrap()));
    g.bench_function(BenchmarkId::new("torques_only", "ur10"), |b| {
        b.iter(|| Config::new(Robot::ur10()).functions(&[Function::Torques]).f32(false).generate().unwrap())
    });
    g.bench_function(BenchmarkId::new("mass_matrix_only", "ur10"), |b| {
        b.iter(|| Config::new(Robot::ur10()).functions(&[Function::MassMatrix]).f32(false).generate().unwrap())
    });
    g.bench_function(BenchmarkId::new("all", "panda_7"), |b| b.iter(|| Config::from_file(panda).generate().unwrap()));
    for n in [6, 12, 24] {
        let d = chain(n);
        g.bench_function(BenchmarkId::new("all", format!("chain_{n}")), |b| {
            b.iter(|| Config::from_description(d.clone()).generate().unwrap())
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
