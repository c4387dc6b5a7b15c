//! The log-Cholesky parametrisation of a rigid body's inertia (Rucker &
//! Wensing, *Smooth Parameterization of Rigid-Body Inertia*, RA-L 7(2),
//! 2022, eq. 11): ten unconstrained numbers
//! `x = (α, d₁, d₂, d₃, s₁₂, s₂₃, s₁₃, t₁, t₂, t₃)` give
//!
//! `U = e^α [[e^d₁, s₁₂, s₁₃, t₁], [0, e^d₂, s₂₃, t₂], [0, 0, e^d₃, t₃], [0, 0, 0, 1]]`,
//!
//! and the pseudo-inertia ([`crate::consistency`]) `J = D (U Uᵀ + ε 1₄) D`,
//! positive definite for every `x`, with its scaled smallest eigenvalue at
//! least the margin `ε` ([`MARGIN`]). `D = √m_s diag(r_s, r_s, r_s, 1)` is the
//! body's own scale ([`crate::consistency::scaling`]), so that `x` is
//! dimensionless and of order one. Every such `J` is some mass
//! distribution's, and every positive-definite one with that margin has
//! exactly one `x`: the map is a diffeomorphism onto that set, which is
//! convex, so a least-squares fit over `x` has no spurious minima.

use crate::consistency::{parameters_of, pseudo_inertia};
use nalgebra::Matrix4;

/// The margin `ε`: every fitted body's `D⁻¹ J D⁻¹ ⪰ ε 1₄`. For a body of
/// radius of gyration `r_s`, `ε r_s²` is the smallest second moment `∫x² dm
/// / m` it may have along any direction: 1e-6 of `r_s²`, a layer of
/// `10⁻³ r_s`, far thinner than any real link.
pub const MARGIN: f64 = 1e-6;

/// `U` of the coordinates `x` (see the module docs).
fn upper(x: &[f64; 10]) -> Matrix4<f64> {
    let [_, d1, d2, d3, s12, s23, s13, t1, t2, t3] = *x;
    let u = Matrix4::new(d1.exp(), s12, s13, t1, 0.0, d2.exp(), s23, t2, 0.0, 0.0, d3.exp(), t3, 0.0, 0.0, 0.0, 1.0);
    u * x[0].exp()
}

/// `∂U/∂x_k`.
fn upper_derivative(x: &[f64; 10], k: usize) -> Matrix4<f64> {
    let e = x[0].exp();
    let mut du = Matrix4::zeros();
    match k {
        0 => return upper(x),
        1..=3 => du[(k - 1, k - 1)] = e * x[k].exp(),
        4 => du[(0, 1)] = e,
        5 => du[(1, 2)] = e,
        6 => du[(0, 2)] = e,
        _ => du[(k - 7, 3)] = e,
    }
    du
}

/// The body's standard parameters at `x`, with scaling `d`.
pub fn parameters(x: &[f64; 10], d: &Matrix4<f64>) -> [f64; 10] {
    let u = upper(x);
    parameters_of(&(d * (u * u.transpose() + Matrix4::identity() * MARGIN) * d))
}

/// `∂π/∂x` (10 × 10, `[parameter][coordinate]`).
pub fn jacobian(x: &[f64; 10], d: &Matrix4<f64>) -> [[f64; 10]; 10] {
    let u = upper(x);
    let mut out = [[0.0; 10]; 10];
    for k in 0..10 {
        let du = upper_derivative(x, k);
        let dj = d * (du * u.transpose() + u * du.transpose()) * d;
        let dp = parameters_of(&dj);
        for (row, v) in out.iter_mut().zip(dp) {
            row[k] = v;
        }
    }
    out
}

/// `∂²U/∂x_a ∂x_b`: `U` for `a = b = α`, `∂U/∂x_b` for `a = α` (and in
/// turn), `∂U/∂d_i` for `a = b = d_i`, zero otherwise.
fn upper_second(x: &[f64; 10], a: usize, b: usize) -> Option<Matrix4<f64>> {
    match (a, b) {
        (0, 0) => Some(upper(x)),
        (0, k) | (k, 0) => Some(upper_derivative(x, k)),
        (i, j) if i == j && (1..=3).contains(&i) => Some(upper_derivative(x, i)),
        _ => None,
    }
}

/// `Σ_k w_k ∂²π_k/∂x_a ∂x_b` (10 × 10): the curvature of the map, weighed
/// by the cost's gradient `w = ∂f/∂π`, for Newton's method.
pub fn curvature(x: &[f64; 10], d: &Matrix4<f64>, w: &[f64]) -> [[f64; 10]; 10] {
    let u = upper(x);
    let du: Vec<Matrix4<f64>> = (0..10).map(|k| upper_derivative(x, k)).collect();
    let mut out = [[0.0; 10]; 10];
    for a in 0..10 {
        for b in a..10 {
            let mut ddj = du[a] * du[b].transpose() + du[b] * du[a].transpose();
            if let Some(uab) = upper_second(x, a, b) {
                ddj += uab * u.transpose() + u * uab.transpose();
            }
            let p = parameters_of(&(d * ddj * d));
            let v: f64 = p.iter().zip(w).map(|(p, w)| p * w).sum();
            out[a][b] = v;
            out[b][a] = v;
        }
    }
    out
}

/// The coordinates of the body with parameters `p`, or of the nearest body
/// with the margin: the scaled `D⁻¹ J D⁻¹ − ε 1₄` is raised by a multiple of
/// `1₄` until its smallest eigenvalue is `10⁻³ ε` (a start for a fit, not a
/// projection). A body already within the margin is not moved. Returns the coordinates and whether `p` was moved.
pub fn coordinates(p: &[f64], d: &Matrix4<f64>) -> ([f64; 10], bool) {
    let dinv = Matrix4::from_diagonal(&d.diagonal().map(|x| 1.0 / x));
    let finite: Vec<f64> = p.iter().map(|x| if x.is_finite() { *x } else { 0.0 }).collect();
    let mut jhat = dinv * pseudo_inertia(&finite) * dinv - Matrix4::identity() * MARGIN;
    let lowest = nalgebra::SymmetricEigen::new(jhat).eigenvalues.min();
    // `lowest` is λ_min(D⁻¹ J D⁻¹) − ε: a body with the margin has it > 0.
    let floor = 1e-3 * MARGIN;
    let moved = lowest.is_nan() || lowest < floor || finite.iter().zip(p).any(|(a, b)| a != b);
    if moved {
        let shift = if lowest.is_finite() { floor - lowest.max(-1e12) } else { 1.0 };
        jhat += Matrix4::identity() * shift;
    }
    let u = reverse_cholesky(&jhat);
    let alpha = u[(3, 3)].ln();
    let e = u[(3, 3)];
    let x = [
        alpha,
        (u[(0, 0)] / e).ln(),
        (u[(1, 1)] / e).ln(),
        (u[(2, 2)] / e).ln(),
        u[(0, 1)] / e,
        u[(1, 2)] / e,
        u[(0, 2)] / e,
        u[(0, 3)] / e,
        u[(1, 3)] / e,
        u[(2, 3)] / e,
    ];
    (x, moved)
}

/// `U` upper triangular with `U Uᵀ = a`, for a positive-definite `a` (the
/// Cholesky factorisation taken from the last row up).
fn reverse_cholesky(a: &Matrix4<f64>) -> Matrix4<f64> {
    let mut u = Matrix4::zeros();
    for j in (0..4).rev() {
        let s: f64 = (j + 1..4).map(|k| u[(j, k)] * u[(j, k)]).sum();
        u[(j, j)] = (a[(j, j)] - s).max(f64::MIN_POSITIVE).sqrt();
        for i in 0..j {
            let s: f64 = (j + 1..4).map(|k| u[(i, k)] * u[(j, k)]).sum();
            u[(i, j)] = (a[(i, j)] - s) / u[(j, j)];
        }
    }
    u
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::consistency::{scale, scaling, smallest_scaled_eigenvalue};

    const BODY: [f64; 10] = [12.7, 4.826, 0.0, 2.0066, 0.35, 0.00005, -0.78, 2.9, 0.00002, 2.6];

    #[test]
    fn coordinates_give_back_the_body() {
        let d = scaling(scale(&BODY, 1e-6));
        let (x, moved) = coordinates(&BODY, &d);
        assert!(!moved);
        let p = parameters(&x, &d);
        for k in 0..10 {
            assert!((p[k] - BODY[k]).abs() < 1e-12 * 12.7, "{k}: {} vs {}", p[k], BODY[k]);
        }
    }

    #[test]
    fn every_coordinate_is_a_body_with_the_margin() {
        let d = scaling((3.0, 0.2));
        let mut rng = kanegen_codegen::rng::SplitMix64::new(5);
        for _ in 0..200 {
            let x: [f64; 10] = std::array::from_fn(|_| rng.uniform(-3.0, 3.0));
            let j = pseudo_inertia(&parameters(&x, &d));
            let dinv = Matrix4::from_diagonal(&d.diagonal().map(|v| 1.0 / v));
            let lowest = nalgebra::SymmetricEigen::new(dinv * j * dinv).eigenvalues.min();
            assert!(lowest >= MARGIN * (1.0 - 1e-6), "{lowest}");
            assert!(smallest_scaled_eigenvalue(&j, &d).unwrap() > 0.0);
        }
    }

    #[test]
    fn the_jacobian_is_the_derivative() {
        let d = scaling((3.0, 0.2));
        let x = [0.3, -0.2, 0.1, 0.4, 0.2, -0.1, 0.05, 0.3, -0.4, 0.1];
        let jac = jacobian(&x, &d);
        let h = 1e-6;
        for k in 0..10 {
            let (mut up, mut down) = (x, x);
            up[k] += h;
            down[k] -= h;
            let (pu, pd) = (parameters(&up, &d), parameters(&down, &d));
            for r in 0..10 {
                let fd = (pu[r] - pd[r]) / (2.0 * h);
                assert!((fd - jac[r][k]).abs() < 1e-7 * (1.0 + fd.abs()), "∂π{r}/∂x{k}: {fd} vs {}", jac[r][k]);
            }
        }
    }

    #[test]
    fn the_curvature_is_the_second_derivative() {
        let d = scaling((3.0, 0.2));
        let x = [0.3, -0.2, 0.1, 0.4, 0.2, -0.1, 0.05, 0.3, -0.4, 0.1];
        let w = [0.7, -0.3, 0.2, 0.5, 1.1, -0.4, 0.3, 0.9, -0.2, 0.6];
        let c = curvature(&x, &d, &w);
        let h = 1e-5;
        for a in 0..10 {
            let (mut up, mut down) = (x, x);
            up[a] += h;
            down[a] -= h;
            let (ju, jd) = (jacobian(&up, &d), jacobian(&down, &d));
            for b in 0..10 {
                let fd: f64 = (0..10).map(|k| w[k] * (ju[k][b] - jd[k][b]) / (2.0 * h)).sum();
                assert!((fd - c[a][b]).abs() < 1e-6 * (1.0 + fd.abs()), "({a}, {b}): {fd} vs {}", c[a][b]);
            }
        }
    }

    #[test]
    fn an_impossible_body_starts_from_a_possible_one() {
        let mut p = BODY;
        p[9] = -1.0; // Izz < 0
        let d = scaling(scale(&BODY, 1e-6));
        let (x, moved) = coordinates(&p, &d);
        assert!(moved);
        let j = pseudo_inertia(&parameters(&x, &d));
        assert!(smallest_scaled_eigenvalue(&j, &d).unwrap() > 0.0);
    }
}
