//! How far the tip is from a singular pose, branch-free: Yoshikawa's
//! measure `w = √det(J Jᵀ)` (*Manipulability of robotic mechanisms*, IJRR
//! 1985; m³ for the 6×N tip Jacobian, whose three linear rows are m per
//! unit joint rate) and the inverse condition number `σ_min/σ_max` of the
//! scaled Jacobian `J_s = diag(I₃/L, I₃) · J` (no unit), with `L`
//! ([`reach`], m) the arm's reach, so that the figure does not depend on
//! the unit of length.
//!
//! The singular values come from the eigenvalues `σ_i²` of the 6×6
//! `A = J_s J_sᵀ` by [`SWEEPS`] cyclic Jacobi sweeps (Golub and Van Loan,
//! *Matrix Computations*, 4th ed., §8.5.3), each of the 15 rotations in row
//! order, whatever the entries: no test, no branch. The rotation that
//! zeroes `a_pq`, with `d = a_qq − a_pp`, is
//!
//! `t = 2 a_pq s / (|d| + √(d² + 4 a_pq²) + ε₀)`, `c = 1/√(1 + t²)`, `s_θ = t c`,
//!
//! `s = sign(d)`, taken as `1` at `d = 0` (a 45° turn), and `ε₀` =
//! [`TINY`] so that `a_pq = d = 0` gives `t = 0` rather than `0/0`; `|d|`
//! is `d · sign(d)`. Then `w = L³ √(Π λ_i)` (`det A = L⁻⁶ det(J Jᵀ)`), and
//! `σ_min/σ_max = √(min λ / max λ)` with `min(a, b) = (a + b − |a − b|)/2`
//! and `max` likewise. A rounding below zero gives `0` ([`Scalar::sqrt`]).
//!
//! Accuracy (tested against nalgebra's SVD in
//! `codegen/tests/task_space.rs`): the eigenvalues to `1e-13 · λ_max`
//! after [`SWEEPS`] sweeps, so `σ_min/σ_max` to about `1e-13 / (2 σ_min/σ_max)`
//! absolute, and `w` to `1e-12` relative where `σ_min/σ_max ≥ 1e-3`.

use super::jacobian;
use crate::multibody::MultiBody;
use crate::scalar::Scalar;

/// The number of cyclic Jacobi sweeps: 90 rotations on a 6×6.
pub const SWEEPS: usize = 6;

/// `ε₀`, added to the rotation's denominator: `f32`'s smallest normal number
/// (1.2e-38), so that it stays non-zero in single precision.
pub const TINY: f64 = 1.175_494_350_822_287_5e-38;

/// The length `L` (m) that scales the Jacobian's linear rows: the sum of
/// the translations between consecutive joint frames on the path to the tip
/// (from the first joint's frame on) and of the tip frame's offset, plus
/// the stroke `max(|lower|, |upper|)` of each prismatic joint with finite
/// limits; an upper bound of the tip's distance from the first joint. `1` if
/// that sum is zero.
pub fn reach(mb: &MultiBody) -> f64 {
    let path = mb.path_to(mb.tip.0);
    let norm = |t: [f64; 3]| t.iter().map(|x| x * x).sum::<f64>().sqrt();
    let links: f64 = path.iter().skip(1).map(|&j| norm(mb.bodies[j].origin.trans)).sum();
    let strokes: f64 = path
        .iter()
        .filter(|&&j| matches!(mb.bodies[j].joint, crate::joint::JointModel::Prismatic { .. }))
        .filter_map(|&j| mb.bodies[j].limits.position.map(|[lo, hi]| lo.abs().max(hi.abs())))
        .filter(|s| s.is_finite())
        .sum();
    let l = links + norm(mb.tip.1.trans) + strokes;
    if l > 0.0 {
        l
    } else {
        1.0
    }
}

/// `|x| = x · sign(x)`, without a branch.
fn abs<S: Scalar>(x: &S) -> S {
    x.clone() * x.sign()
}

/// The eigenvalues of the symmetric `a` after `sweeps` cyclic Jacobi sweeps
/// (module docs), in the order of its diagonal.
pub fn jacobi_eigenvalues<S: Scalar>(mut a: Vec<Vec<S>>, sweeps: usize) -> Vec<S> {
    let n = a.len();
    let (one, two, four) = (S::one(), S::from_f64(2.0), S::from_f64(4.0));
    for _ in 0..sweeps {
        for p in 0..n {
            for q in (p + 1)..n {
                let apq = a[p][q].clone();
                let d = a[q][q].clone() - a[p][p].clone();
                let s = d.sign();
                let s1 = s.clone() + (one.clone() - s.clone() * s.clone());
                let root = (d.clone() * d.clone() + four.clone() * apq.clone() * apq.clone()).sqrt();
                let t = two.clone() * apq.clone() * s1 / (d.clone() * s + root + S::from_f64(TINY));
                let c = one.clone() / (one.clone() + t.clone() * t.clone()).sqrt();
                let sn = t.clone() * c.clone();
                let tapq = t * apq;
                a[p][p] = a[p][p].clone() - tapq.clone();
                a[q][q] = a[q][q].clone() + tapq;
                a[p][q] = S::zero();
                a[q][p] = S::zero();
                for r in (0..n).filter(|&r| r != p && r != q) {
                    let (arp, arq) = (a[r][p].clone(), a[r][q].clone());
                    let new_p = c.clone() * arp.clone() - sn.clone() * arq.clone();
                    let new_q = sn.clone() * arp + c.clone() * arq;
                    a[r][p] = new_p.clone();
                    a[p][r] = new_p;
                    a[r][q] = new_q.clone();
                    a[q][r] = new_q;
                }
            }
        }
    }
    (0..n).map(|i| a[i][i].clone()).collect()
}

/// `A = J_s J_sᵀ` (6×6) of the scaled Jacobian `diag(I₃/L, I₃) · J`.
pub fn scaled_gram<S: Scalar>(jac: &[Vec<S>; 6], length: f64) -> Vec<Vec<S>> {
    let scale = S::from_f64(1.0 / length);
    let rows: Vec<Vec<S>> = jac
        .iter()
        .enumerate()
        .map(|(r, row)| if r < 3 { row.iter().map(|x| x.clone() * scale.clone()).collect() } else { row.clone() })
        .collect();
    (0..6)
        .map(|a| {
            (0..6)
                .map(|b| rows[a].iter().zip(&rows[b]).fold(S::zero(), |acc, (x, y)| acc + x.clone() * y.clone()))
                .collect()
        })
        .collect()
}

/// `(w, σ_min/σ_max)`: Yoshikawa's `√det(J Jᵀ)` (m³) and the inverse
/// condition number of the scaled Jacobian, `L` = [`reach`] (module docs).
pub fn manipulability<S: Scalar>(mb: &MultiBody, q: &[S]) -> (S, S) {
    let length = reach(mb);
    let eig = jacobi_eigenvalues(scaled_gram(&jacobian(mb, q), length), SWEEPS);
    let half = S::from_f64(0.5);
    let min = |a: S, b: S| half.clone() * (a.clone() + b.clone() - abs(&(a - b)));
    let max = |a: S, b: S| half.clone() * (a.clone() + b.clone() + abs(&(a - b)));
    let lo = eig.iter().skip(1).fold(eig[0].clone(), |m, e| min(m, e.clone()));
    let hi = eig.iter().skip(1).fold(eig[0].clone(), |m, e| max(m, e.clone()));
    let det = eig.iter().skip(1).fold(eig[0].clone(), |p, e| p * e.clone());
    let w = S::from_f64(length.powi(3)) * det.sqrt();
    (w, (lo / hi).sqrt())
}

/// Whether the tip's Jacobian has rank 6 for a generic `q`, so that the
/// undamped task-space functions exist: `σ_min/σ_max > 1e-6` at one of
/// three seeded pseudo-random poses (uniform in ±3 rad or m). False for
/// fewer than six joints on the path to the tip, and for structurally
/// singular arms (all axes parallel, say).
pub fn full_task_rank(mb: &MultiBody) -> bool {
    if mb.path_to(mb.tip.0).len() < 6 {
        return false;
    }
    let mut rng = crate::rng::SplitMix64::new(0x7a5c_0de5);
    (0..3).any(|_| {
        let q = rng.vec(mb.dof(), 3.0);
        let eig = jacobi_eigenvalues(scaled_gram(&jacobian(mb, &q), reach(mb)), 30);
        let lo = eig.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = eig.iter().copied().fold(0.0, f64::max);
        hi > 0.0 && lo / hi > 1e-12
    })
}
