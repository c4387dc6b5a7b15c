//! The physically consistent fit of [`super`]: every body's full standard
//! parameters, each a rigid body's by construction, and friction `≥ 0`.
//!
//! # The problem
//!
//! With the weights `w_j = 1/σ_j²` of Gautier's weighted least squares
//! ([`super::solve`]), the data's cost of the unknowns `θ = [π_B; F]` is
//! the quadratic `E(θ) = Σ_j w_j ‖Y_j θ − y_j‖² = (θ − θ̂)ᵀ A (θ − θ̂) +
//! E(θ̂)`, with `A = Σ_j w_j A_j` and `θ̂` the weighted least-squares
//! estimate: the normal equations already summed carry all of it, so no
//! sample is read again. The consistent fit minimises
//!
//! `E(K π(x), F) + Σ_k ((π_k(x) − π⁰_k) / s_k)²`,  `F ≥ 0`,
//!
//! over each body's log-Cholesky coordinates `x` ([`super::log_cholesky`]),
//! so that `π(x)` is always a rigid body's (pseudo-inertia `⪰` the margin).
//! The second term is the regularisation toward the description's own
//! parameters `π⁰`: a Gaussian prior with standard deviation `s_k` of the
//! body's own scale (`m_s` for the mass, `m_s r_s` for a first moment,
//! `m_s r_s²` for an inertia; [`crate::consistency::scale`]), weighed
//! against `E`, whose minimum is about `N M` (one per residual). It fixes
//! the directions the data cannot see (`K π = π_B` leaves `10 N − N_B` of
//! them free) at the description's values, and moves the ones it sees by a
//! tiny fraction of their σ.
//!
//! # The solver
//!
//! Levenberg–Marquardt on the Gauss–Newton model `H = Tᵀ A T + Π'ᵀ S⁻² Π'`,
//! `T = ∂θ/∂x` (Marquardt's scaling `diag(H)`; the damping `μ` divided by 3
//! after a step that lowers the cost, multiplied by 4 after one that does
//! not), with the bound `F ≥ 0` kept by projection: a friction at zero
//! whose gradient points below zero is held there for the step. The cost is
//! a convex quadratic over the convex set of consistent bodies, and the
//! coordinates map onto that set one-to-one, so it converges to the
//! minimum (toward a body on the margin only linearly: the stopping rule
//! is a gain below 1e-3 per step, in χ² units while no joint's σ_j is at
//! the least squares' floor). It starts from the description's parameters (a body outside
//! the set is first raised into it) and the least-squares friction clipped
//! at zero.

use super::log_cholesky::{self, MARGIN};
use super::lsq::Normal;
use super::Problem;
use crate::consistency::{scale, scaling};
use kanegen_codegen::parameters::standard_parameters;
use nalgebra::{DMatrix, DVector, Matrix4};

/// The largest number of Levenberg–Marquardt iterations.
pub const MAX_ITERATIONS: usize = 2000;

/// The weight of the regularisation (see the module docs): 1, a prior of
/// one body scale.
pub const REGULARISATION: f64 = 1.0;

/// The consistent fit.
#[derive(Clone, Debug)]
pub struct Consistent {
    /// The standard parameters, 10 per body.
    pub pi: Vec<f64>,
    /// `θ = [K π; F]`: its base parameters and friction.
    pub theta: Vec<f64>,
    /// Each joint's residual RMS at `θ` (N·m or N).
    pub rms: Vec<f64>,
    /// Each body's smallest eigenvalue of `D⁻¹ J D⁻¹` (≥ the margin 1e-6).
    pub smallest: Vec<f64>,
    /// The bodies whose pseudo-inertia is at the margin (an active constraint).
    pub at_margin: Vec<usize>,
    /// The friction unknowns held at zero (active bounds), as indices into `θ`.
    pub at_zero: Vec<usize>,
    /// The bodies whose description is not itself consistent (their start was raised).
    pub raised: Vec<usize>,
    /// Iterations taken.
    pub iterations: usize,
    /// The data's cost `E(θ)` over its least-squares minimum `E(θ̂)`, minus 1.
    pub excess: f64,
    /// Wall time of the fit (s).
    pub seconds: f64,
}

/// The weighted normal matrix `A = Σ_j w_j A_j`.
fn weighted_matrix(normals: &[Normal], w: &[f64]) -> DMatrix<f64> {
    let p = normals[0].p;
    let mut a = DMatrix::zeros(p, p);
    for (normal, wj) in normals.iter().zip(w) {
        for (r, row) in normal.full().iter().enumerate() {
            for c in 0..p {
                a[(r, c)] += wj * row[c];
            }
        }
    }
    a
}

/// The fit's fixed data: `A`, `θ̂`, `K`, the prior and the scalings.
struct Fit<'a> {
    a: DMatrix<f64>,
    theta_ls: DVector<f64>,
    k: &'a [Vec<f64>],
    prior: Vec<f64>,
    sigma: Vec<f64>,
    d: Vec<Matrix4<f64>>,
    bodies: usize,
    nb: usize,
    friction: usize,
}

impl Fit<'_> {
    /// `π(x)` of every body.
    fn pi(&self, x: &[f64]) -> Vec<f64> {
        (0..self.bodies)
            .flat_map(|i| log_cholesky::parameters(&std::array::from_fn(|k| x[10 * i + k]), &self.d[i]))
            .collect()
    }

    /// `θ = [K π; F]`.
    fn theta(&self, pi: &[f64], x: &[f64]) -> DVector<f64> {
        let mut theta = DVector::zeros(self.nb + self.friction);
        for (r, row) in self.k.iter().enumerate() {
            theta[r] = row.iter().zip(pi).map(|(k, p)| k * p).sum();
        }
        for f in 0..self.friction {
            theta[self.nb + f] = x[10 * self.bodies + f];
        }
        theta
    }

    /// The cost over `E(θ̂)`: `(θ − θ̂)ᵀ A (θ − θ̂) + γ Σ ((π − π⁰)/s)²`.
    fn cost(&self, x: &[f64]) -> f64 {
        let pi = self.pi(x);
        let e = self.theta(&pi, x) - &self.theta_ls;
        let data = e.dot(&(&self.a * &e));
        let prior: f64 = pi.iter().zip(&self.prior).zip(&self.sigma).map(|((p, p0), s)| ((p - p0) / s).powi(2)).sum();
        data + REGULARISATION * prior
    }

    /// The gradient (halved) and the Gauss–Newton matrix at `x`.
    fn model(&self, x: &[f64]) -> (DVector<f64>, DMatrix<f64>) {
        let n = x.len();
        let pi = self.pi(x);
        let e = self.theta(&pi, x) - &self.theta_ls;
        // T = ∂θ/∂x: K times each body's ∂π/∂x, and the identity for F.
        let mut t = DMatrix::zeros(self.nb + self.friction, n);
        // The prior's residual Jacobian S⁻¹ ∂π/∂x (block diagonal).
        let mut r = DMatrix::zeros(10 * self.bodies, n);
        for i in 0..self.bodies {
            let xi: [f64; 10] = std::array::from_fn(|k| x[10 * i + k]);
            let jac = log_cholesky::jacobian(&xi, &self.d[i]);
            for (row, krow) in self.k.iter().enumerate() {
                for c in 0..10 {
                    t[(row, 10 * i + c)] = (0..10).map(|p| krow[10 * i + p] * jac[p][c]).sum();
                }
            }
            for p in 0..10 {
                for c in 0..10 {
                    r[(10 * i + p, 10 * i + c)] = REGULARISATION.sqrt() * jac[p][c] / self.sigma[10 * i + p];
                }
            }
        }
        for f in 0..self.friction {
            t[(self.nb + f, 10 * self.bodies + f)] = 1.0;
        }
        let residual = DVector::from_iterator(
            10 * self.bodies,
            pi.iter().zip(&self.prior).zip(&self.sigma).map(|((p, p0), s)| REGULARISATION.sqrt() * (p - p0) / s),
        );
        let at = t.transpose() * &self.a;
        let g = &at * &e + r.transpose() * residual;
        let mut h = &at * &t + r.transpose() * &r;
        // Newton's term of the map's curvature, weighed by ∂f/∂π (halved):
        // Kᵀ A (θ − θ̂) + γ S⁻² (π − π⁰). Without it, Gauss–Newton crawls
        // toward a body on the margin.
        let ae = &self.a * &e;
        for i in 0..self.bodies {
            let xi: [f64; 10] = std::array::from_fn(|k| x[10 * i + k]);
            let w: Vec<f64> = (0..10)
                .map(|p| {
                    let col = 10 * i + p;
                    let data: f64 = self.k.iter().enumerate().map(|(row, krow)| krow[col] * ae[row]).sum();
                    data + REGULARISATION * (pi[col] - self.prior[col]) / self.sigma[col].powi(2)
                })
                .collect();
            let c = log_cholesky::curvature(&xi, &self.d[i], &w);
            for a in 0..10 {
                for b in 0..10 {
                    h[(10 * i + a, 10 * i + b)] += c[a][b];
                }
            }
        }
        (g, h)
    }
}

/// The consistent fit of `pb` on its summed `normals`, with the joint
/// weights `w` and the weighted least-squares estimate `theta_ls`.
pub fn fit(pb: &Problem, normals: &[Normal], w: &[f64], theta_ls: &[f64]) -> Consistent {
    let start = std::time::Instant::now();
    let bodies = pb.mb.dof();
    let nb = pb.base.len();
    let friction = if pb.friction { 2 * bodies } else { 0 };
    let prior = standard_parameters(&pb.mb);
    let heaviest = prior.chunks(10).fold(0.0_f64, |a, p| a.max(p[0]));
    let floor = 1e-3 * heaviest.max(1e-3);
    let scales: Vec<(f64, f64)> = prior.chunks(10).map(|p| scale(p, floor)).collect();
    let sigma: Vec<f64> = scales
        .iter()
        .flat_map(|(m, r)| {
            let (h, i) = (m * r, m * r * r);
            [*m, h, h, h, i, i, i, i, i, i]
        })
        .collect();
    let fit = Fit {
        a: weighted_matrix(normals, w),
        theta_ls: DVector::from_column_slice(theta_ls),
        k: &pb.base.combination,
        prior: prior.clone(),
        sigma,
        d: scales.iter().map(|s| scaling(*s)).collect(),
        bodies,
        nb,
        friction,
    };
    let mut x = Vec::with_capacity(10 * bodies + friction);
    let mut raised = Vec::new();
    for i in 0..bodies {
        let (xi, moved) = log_cholesky::coordinates(&prior[10 * i..10 * i + 10], &fit.d[i]);
        if moved {
            raised.push(i);
        }
        x.extend(xi);
    }
    x.extend(theta_ls[nb..].iter().map(|f| f.max(0.0)));
    let n = x.len();
    let bounded = |k: usize| k >= 10 * bodies;
    // Stop when a step lowers the cost by less than this, in the units of
    // χ² (each weighted residual has unit variance): a change no statistic
    // can see (the convergence toward a body on the margin is linear, so
    // the cost left is about ten such steps).
    let ls_cost: f64 = normals.iter().zip(w).map(|(nj, wj)| wj * nj.residual(theta_ls)).sum();
    let tolerance = 1e-3;
    let mut cost = fit.cost(&x);
    let mut mu = 1e-3;
    let mut iterations = 0;
    while iterations < MAX_ITERATIONS {
        iterations += 1;
        let (g, h) = fit.model(&x);
        // Marquardt's scaling, kept positive where Newton's diagonal is not.
        let top = (0..n).fold(0.0_f64, |m, k| m.max(h[(k, k)].abs()));
        let scale: Vec<f64> = (0..n).map(|k| h[(k, k)].abs().max(1e-9 * top).max(f64::MIN_POSITIVE)).collect();
        // The free unknowns: all but the frictions held at zero.
        let free: Vec<usize> = (0..n).filter(|&k| !(bounded(k) && x[k] <= 0.0 && g[k] > 0.0)).collect();
        let mut improved = false;
        while mu < 1e16 {
            let m = free.len();
            let hf = DMatrix::from_fn(m, m, |r, c| {
                let v = h[(free[r], free[c])];
                if r == c {
                    v + mu * scale[free[r]]
                } else {
                    v
                }
            });
            let gf = DVector::from_fn(m, |r, _| -g[free[r]]);
            let Some(step) = hf.cholesky().map(|ch| ch.solve(&gf)) else {
                mu *= 4.0;
                continue;
            };
            let mut trial = x.clone();
            for (r, k) in free.iter().enumerate() {
                trial[*k] += step[r];
                if bounded(*k) {
                    trial[*k] = trial[*k].max(0.0);
                }
            }
            let trial_cost = fit.cost(&trial);
            if trial_cost.is_finite() && trial_cost < cost {
                let decrease = cost - trial_cost;
                x = trial;
                cost = trial_cost;
                mu = (mu / 3.0).max(1e-12);
                improved = decrease > tolerance;
                break;
            }
            mu *= 4.0;
        }
        if !improved {
            break;
        }
    }
    let pi = fit.pi(&x);
    let theta: Vec<f64> = fit.theta(&pi, &x).iter().copied().collect();
    let m = normals[0].rows.max(1) as f64;
    let rms = normals.iter().map(|nj| (nj.residual(&theta) / m).sqrt()).collect();
    let smallest: Vec<f64> = (0..bodies)
        .map(|i| {
            let dinv = Matrix4::from_diagonal(&fit.d[i].diagonal().map(|v| 1.0 / v));
            let j = crate::consistency::pseudo_inertia(&pi[10 * i..10 * i + 10]);
            nalgebra::SymmetricEigen::new(dinv * j * dinv).eigenvalues.min()
        })
        .collect();
    let at_margin = (0..bodies).filter(|i| smallest[*i] < 2.0 * MARGIN).collect();
    let at_zero = (nb..nb + friction).filter(|k| theta[*k] <= 0.0).collect();
    let e = DVector::from_column_slice(&theta) - &fit.theta_ls;
    let excess = e.dot(&(&fit.a * &e)) / ls_cost.max(f64::MIN_POSITIVE);
    Consistent {
        pi,
        theta,
        rms,
        smallest,
        at_margin,
        at_zero,
        raised,
        iterations,
        excess,
        seconds: start.elapsed().as_secs_f64(),
    }
}
