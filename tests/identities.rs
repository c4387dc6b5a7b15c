//! Physics identities of the generated UR10 functions on seeded random
//! states: M symmetric positive definite, τ = M q̈ + b, ∂τ/∂q̈ = M,
//! g = ∇V, τ(q, 0, 0) = g(q), power balance, forward ∘ inverse = id.
use crate::common;

use common::*;
use kanegen::codegen::algo;
use kanegen::ur10;

const STATES: usize = 10_000;

fn matvec(m: &[[f64; 6]; 6], v: &[f64; 6]) -> [f64; 6] {
    std::array::from_fn(|i| (0..6).map(|j| m[i][j] * v[j]).sum())
}

#[test]
fn mass_matrix_is_symmetric_positive_definite() {
    let mut rng = Rng::new(10);
    let mut min_pivot = f64::INFINITY;
    for _ in 0..STATES {
        let q = rng.vec6(std::f64::consts::PI);
        let m = ur10::mass_matrix(&q);
        // `mass_matrix` emits M_ij and M_ji from one node, so its symmetry is
        // structural; the physics is the symmetry of the inertia matrix seen
        // by Newton–Euler: column j of τ(q, 0, e_j) − g(q).
        let g = ur10::gravity(&q);
        let unit = |j: usize| -> [f64; 6] { std::array::from_fn(|k| if k == j { 1.0 } else { 0.0 }) };
        let cols: Vec<[f64; 6]> = (0..6).map(|j| ur10::torques(&q, &[0.0; 6], &unit(j))).collect();
        for i in 0..6 {
            for j in 0..i {
                let (a, b) = (cols[j][i] - g[i], cols[i][j] - g[j]);
                assert!(
                    (a - b).abs() < 1e-12 * m[0][0].abs().max(1.0),
                    "RNEA inertia not symmetric at ({i}, {j}): {a} vs {b}"
                );
            }
        }
        // Cholesky: every pivot must be positive.
        let mut l = [[0.0f64; 6]; 6];
        for j in 0..6 {
            let d = m[j][j] - (0..j).map(|k| l[j][k] * l[j][k]).sum::<f64>();
            assert!(d > 0.0, "M not positive definite at q = {q:?}");
            min_pivot = min_pivot.min(d);
            l[j][j] = d.sqrt();
            for i in (j + 1)..6 {
                l[i][j] = (m[i][j] - (0..j).map(|k| l[i][k] * l[j][k]).sum::<f64>()) / l[j][j];
            }
        }
    }
    // The smallest pivot is of the order of the wrist-3 inertia (~4e-4 kg·m²).
    assert!(min_pivot > 1e-4, "smallest Cholesky pivot {min_pivot:e}");
}

#[test]
fn torques_are_mass_matrix_times_acceleration_plus_bias() {
    let mut rng = Rng::new(11);
    let mut worst = 0.0f64;
    for _ in 0..STATES {
        let (q, qd, qdd) = state(&mut rng);
        let mqb: Vec<f64> =
            matvec(&ur10::mass_matrix(&q), &qdd).iter().zip(ur10::bias(&q, &qd)).map(|(a, b)| a + b).collect();
        worst = worst.max(rel_err(&mqb, &ur10::torques(&q, &qd, &qdd), 1.0));
    }
    assert!(worst < 1e-12, "τ vs M q̈ + b: {worst:e}");
}

#[test]
fn torque_derivative_in_acceleration_is_mass_matrix() {
    // τ is affine in q̈, so a central difference with a large step is exact
    // up to rounding.
    let mut rng = Rng::new(12);
    let h = 0.5;
    let mut worst = 0.0f64;
    for _ in 0..1000 {
        let (q, qd, qdd) = state(&mut rng);
        let m = ur10::mass_matrix(&q);
        for j in 0..6 {
            let (mut up, mut down) = (qdd, qdd);
            up[j] += h;
            down[j] -= h;
            let (tu, td) = (ur10::torques(&q, &qd, &up), ur10::torques(&q, &qd, &down));
            let col: Vec<f64> = (0..6).map(|i| (tu[i] - td[i]) / (2.0 * h)).collect();
            let want: Vec<f64> = (0..6).map(|i| m[i][j]).collect();
            worst = worst.max(rel_err(&col, &want, 1.0));
        }
    }
    assert!(worst < 1e-10, "∂τ/∂q̈ vs M: {worst:e}");
}

#[test]
fn gravity_is_gradient_of_potential_energy() {
    let mb = ur10();
    let mut rng = Rng::new(13);
    let h = 1e-5;
    let mut worst = 0.0f64;
    for _ in 0..1000 {
        let q = rng.vec6(std::f64::consts::PI);
        let grad: Vec<f64> = (0..6)
            .map(|j| {
                let (mut up, mut down) = (q, q);
                up[j] += h;
                down[j] -= h;
                (algo::potential_energy(&mb, &up) - algo::potential_energy(&mb, &down)) / (2.0 * h)
            })
            .collect();
        worst = worst.max(rel_err(&grad, &ur10::gravity(&q), 1.0));
    }
    // Central difference: O(h²) truncation plus rounding ε·V/h ≈ 1e-11·100.
    assert!(worst < 1e-7, "g vs ∂V/∂q: {worst:e}");
}

#[test]
fn torques_at_rest_are_gravity() {
    let mut rng = Rng::new(14);
    for _ in 0..STATES {
        let q = rng.vec6(std::f64::consts::PI);
        let e = rel_err(&ur10::torques(&q, &[0.0; 6], &[0.0; 6]), &ur10::gravity(&q), 1.0);
        assert!(e < 1e-13, "τ(q, 0, 0) vs g(q): {e:e}");
    }
}

#[test]
fn forward_dynamics_inverts_inverse_dynamics() {
    let mut rng = Rng::new(15);
    let mut worst = 0.0f64;
    for _ in 0..STATES {
        let (q, qd, qdd) = state(&mut rng);
        let back = ur10::forward_dynamics(&q, &qd, &ur10::torques(&q, &qd, &qdd));
        worst = worst.max(rel_err(&back, &qdd, 1.0));
        let tau = rng.vec6(50.0);
        let there = ur10::torques(&q, &qd, &ur10::forward_dynamics(&q, &qd, &tau));
        worst = worst.max(rel_err(&there, &tau, 1.0));
    }
    assert!(worst < 1e-9, "forward ∘ inverse dynamics: {worst:e}");
}

#[test]
fn power_balance_along_a_trajectory() {
    // q(t) = q0 + A sin(ω t + φ): the power τ·q̇ must equal d/dt(T + V).
    let mb = ur10();
    let q0 = [0.2, -1.0, 1.2, -0.8, 0.5, 0.1];
    let amp = [0.8, 0.6, 0.9, 1.2, 1.5, 2.0];
    let w = [1.1, 0.7, 1.3, 2.1, 1.7, 2.9];
    let phase = [0.0, 0.5, 1.0, 1.5, 2.0, 2.5];
    let at = |t: f64| {
        let q: [f64; 6] = std::array::from_fn(|i| q0[i] + amp[i] * (w[i] * t + phase[i]).sin());
        let qd: [f64; 6] = std::array::from_fn(|i| amp[i] * w[i] * (w[i] * t + phase[i]).cos());
        let qdd: [f64; 6] = std::array::from_fn(|i| -amp[i] * w[i] * w[i] * (w[i] * t + phase[i]).sin());
        (q, qd, qdd)
    };
    let energy = |t: f64| {
        let (q, qd, _) = at(t);
        let m = ur10::mass_matrix(&q);
        let kinetic = 0.5 * qd.iter().zip(matvec(&m, &qd)).map(|(a, b)| a * b).sum::<f64>();
        // Kinetic energy from M agrees with the body-by-body sum.
        let direct = algo::kinetic_energy(&mb, &q, &qd);
        assert!((kinetic - direct).abs() < 1e-12 * direct.max(1.0), "½q̇ᵀMq̇ {kinetic} vs Σ {direct}");
        kinetic + algo::potential_energy(&mb, &q)
    };
    let h = 1e-4;
    let mut worst = 0.0f64;
    for k in 0..200 {
        let t = 0.03 * k as f64;
        let (q, qd, qdd) = at(t);
        let power: f64 = ur10::torques(&q, &qd, &qdd).iter().zip(qd).map(|(a, b)| a * b).sum();
        // Fourth-order central difference of the total energy.
        let de = (energy(t - 2.0 * h) - 8.0 * energy(t - h) + 8.0 * energy(t + h) - energy(t + 2.0 * h)) / (12.0 * h);
        worst = worst.max((power - de).abs() / power.abs().max(1.0));
    }
    assert!(worst < 1e-7, "power balance τ·q̇ vs d/dt(T + V): {worst:e}");
}
