//! kanegen's side of quadruped.sh: the generated Rust of the robot under a
//! floating base (`kanegen generate URDF --floating-base --functions …`,
//! the file named by the environment variable KANEGEN_FLOATING_RS when
//! this is compiled) timed at quadruped.cpp's state, in the same rounds and
//! with the same loop as bench.hpp: a warm-up of iters / 10 calls, then
//! `repeats` runs of `iters` calls, printed as
//! "BENCH<TAB>kanegen name<TAB>median ns<TAB>min ns". Inputs and outputs go
//! through `std::hint::black_box` each call (bench.hpp's `escape`).
//!
//!   rustc --edition 2021 -O [-C target-cpu=native] quadruped_kanegen.rs   # with KANEGEN_FLOATING_RS set
//!   quadruped_kanegen [repeats] [iters]
//!
//! It also prints h_G = A_G v, the centre of mass, `torques` (rnea) and
//! `forward_dynamics` (aba) at the state, in quadruped.cpp's format, for
//! quadruped.sh to compare with Pinocchio's.

#[allow(clippy::all, dead_code, unused)]
mod robot {
    include!(env!("KANEGEN_FLOATING_RS"));
}

use std::hint::black_box;
use std::time::Instant;

fn bench<T>(name: &str, repeats: usize, iters: usize, mut f: impl FnMut() -> T) {
    for _ in 0..iters / 10 {
        black_box(f());
    }
    let mut ns: Vec<f64> = (0..repeats)
        .map(|_| {
            let t0 = Instant::now();
            for _ in 0..iters {
                black_box(f());
            }
            t0.elapsed().as_nanos() as f64 / iters as f64
        })
        .collect();
    ns.sort_by(f64::total_cmp);
    println!("BENCH\tkanegen {name}\t{:.1}\t{:.1}", ns[ns.len() / 2], ns[0]);
}

fn print_vec(name: &str, v: &[f64]) {
    let items: Vec<String> = v.iter().map(|x| format!("{x:.12e}")).collect();
    println!("{name:<28} [{}]", items.join(", "));
}

fn main() {
    let args: Vec<usize> = std::env::args().skip(1).map(|a| a.parse().expect("repeats, iters")).collect();
    let (repeats, iters) = (args.first().copied().unwrap_or(21), args.get(1).copied().unwrap_or(100_000));
    // quadruped.cpp's state.
    let mut q = [0.0; robot::NQ];
    let mut v = [0.0; robot::NV];
    let quat = [0.05f64, -0.1, 0.2, 0.97];
    let norm = quat.iter().map(|x| x * x).sum::<f64>().sqrt();
    q[..3].copy_from_slice(&[0.1, -0.05, 0.3]);
    for k in 0..4 {
        q[3 + k] = quat[k] / norm;
    }
    for k in 0..robot::NU {
        q[7 + k] = 0.3 * (1.3 * k as f64 + 0.4).sin();
    }
    let mut a = [0.0; robot::NV];
    let tau: [f64; robot::NU] = std::array::from_fn(|k| 0.2 * (1.1 * k as f64).cos());
    for i in 0..robot::NV {
        v[i] = 0.5 * (0.7 * i as f64 + 0.1).cos();
        a[i] = (0.9 * i as f64 + 0.2).sin();
    }
    let ag = robot::centroidal_momentum_matrix(&q);
    let hg: Vec<f64> = ag.iter().map(|row| row.iter().zip(&v).map(|(a, b)| a * b).sum()).collect();
    print_vec("kanegen h_G = A_G v", &hg);
    print_vec("kanegen com", &robot::center_of_mass(&q));
    print_vec("kanegen rnea(q,v,a)", &robot::torques(&q, &v, &a));
    print_vec("kanegen aba(q,v,tau)", &robot::forward_dynamics(&q, &v, &tau));
    std::io::Write::flush(&mut std::io::stdout()).unwrap();
    bench("torques", repeats, iters, || robot::torques(black_box(&q), black_box(&v), black_box(&a)));
    bench("mass_matrix", repeats, iters, || robot::mass_matrix(black_box(&q)));
    bench("forward_dynamics", repeats, iters, || robot::forward_dynamics(black_box(&q), black_box(&v), black_box(&tau)));
    bench("torques_derivatives", repeats, iters, || {
        robot::torques_derivatives(black_box(&q), black_box(&v), black_box(&a))
    });
    bench("forward_dynamics_derivatives", repeats, iters, || {
        robot::forward_dynamics_derivatives(black_box(&q), black_box(&v), black_box(&tau))
    });
    bench("center_of_mass", repeats, iters, || robot::center_of_mass(black_box(&q)));
    bench("center_of_mass_jacobian", repeats, iters, || robot::center_of_mass_jacobian(black_box(&q)));
    bench("centroidal_momentum_matrix", repeats, iters, || robot::centroidal_momentum_matrix(black_box(&q)));
    bench("centroidal_momentum_matrix + A_G v", repeats, iters, || {
        let ag = robot::centroidal_momentum_matrix(black_box(&q));
        let v = black_box(&v);
        let hg: [f64; 6] = std::array::from_fn(|r| ag[r].iter().zip(v).map(|(a, b)| a * b).sum());
        (ag, hg)
    });
    bench("centroidal_momentum_matrix_dot_v", repeats, iters, || {
        robot::centroidal_momentum_matrix_dot_v(black_box(&q), black_box(&v))
    });
}
