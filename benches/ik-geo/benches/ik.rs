//! Criterion: every solution of each of the benchmark's 1000 poses per
//! iteration, ik-geo and kanegen's generated functions in the same run.
//! Divide the reported time by `NUM_POSES` for the time per pose.
use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use ik_geo_bench::{
    poses, random_configurations, solve_all_ik_geo, solve_all_kanegen, solve_all_kanegen_closed_form, IkGeoUr10,
    NUM_POSES, SEED,
};
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let ps = poses(&random_configurations(NUM_POSES, SEED));
    let ik_geo = IkGeoUr10::new();
    let mut g = c.benchmark_group("ik_geo");
    g.throughput(Throughput::Elements(NUM_POSES as u64));
    g.bench_function("ur10", |b| b.iter(|| solve_all_ik_geo(black_box(&ik_geo), black_box(&ps))));
    g.finish();
    let mut g = c.benchmark_group("kanegen");
    g.throughput(Throughput::Elements(NUM_POSES as u64));
    g.bench_function("inverse_kinematics", |b| b.iter(|| solve_all_kanegen(black_box(&ps))));
    g.bench_function("inverse_kinematics_closed_form", |b| b.iter(|| solve_all_kanegen_closed_form(black_box(&ps))));
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
