//! Task-space (operational-space) dynamics at the tip, after Khatib,
//! *A unified approach for motion and force control of robot manipulators:
//! the operational space formulation* (IEEE J. Robotics and Automation,
//! 1987), eqs. (16)–(22) and (47)–(51), in the Jacobian's point, axes and
//! row order `[v; ω]` ([`jacobian`]).
//!
//! With `M` the joint-space mass matrix (kg·m²), `J` the 6×N tip Jacobian
//! (rows m and 1 per unit joint rate), `b = C q̇ + g` the bias torques
//! ([`bias`], friction included) and `g` the gravity torques (N·m):
//!
//! - `Λ = (J M⁻¹ Jᵀ)⁻¹`, the task-space inertia (6×6: kg in the force rows
//!   of linear motion, kg·m² in the moment rows of angular motion, kg·m
//!   across);
//! - `Λ_λ = (J M⁻¹ Jᵀ + λ² I)⁻¹`, damped: finite for every `λ > 0`
//!   (`λ²` adds to `J M⁻¹ Jᵀ`, whose blocks are 1/kg, 1/(kg·m), 1/(kg·m²),
//!   so one `λ` is one compromise for all of them);
//! - `J̄ = M⁻¹ Jᵀ Λ`, the dynamically consistent generalised inverse
//!   (N×6): `J J̄ = I`;
//! - `μ + p = Λ (J M⁻¹ b − J̇ q̇)`, the task-space bias force (Coriolis,
//!   centrifugal, gravity and friction; N and N·m), and `p = Λ J M⁻¹ g =
//!   J̄ᵀ g`, its gravity part;
//! - `N = I − Jᵀ J̄ᵀ`, the null-space projector of joint torques (N×N):
//!   `τ = Jᵀ F + N τ₀` gives the tip acceleration `ẍ = J q̈ + J̇ q̇` of `F`
//!   whatever `τ₀`, since `J M⁻¹ N = 0`.
//!
//! Computed without an explicit inverse and exactly symmetric: one
//! pivot-free LDLᵀ of `M` ([`ldlt`], the one `forward_dynamics` uses),
//! `Y = L⁻¹ Jᵀ`, `Λ⁻¹ = Yᵀ D⁻¹ Y` (its lower triangle, mirrored), one LDLᵀ
//! of the 6×6 `Λ⁻¹` and one solve per unit vector for `Λ` (lower triangle,
//! mirrored), then `M⁻¹ Jᵀ = L⁻ᵀ D⁻¹ Y` by back substitution.
//!
//! Near a singular pose `Λ⁻¹` loses rank and `Λ` grows as `1/σ_min²`;
//! `docs/task-space.md` measures the accuracy against σ_min/σ_max of the
//! scaled Jacobian ([`super::manipulability`]).

use super::{all_terms, jacobian, ldlt, ldlt_substitute, mass_matrix};
use crate::multibody::MultiBody;
use crate::scalar::Scalar;

/// The task-space terms of one control tick ([`task_space_terms`]).
#[derive(Clone, Debug, PartialEq)]
pub struct TaskSpaceTerms<S> {
    /// `Λ = (J M⁻¹ Jᵀ)⁻¹`, 6×6, exactly symmetric.
    pub inertia: [[S; 6]; 6],
    /// `Λ (J M⁻¹ b − J̇ q̇)` (N, N·m).
    pub bias: [S; 6],
    /// `Λ J M⁻¹ g` (N, N·m).
    pub gravity: [S; 6],
    /// `J̄ = M⁻¹ Jᵀ Λ`, N rows of 6.
    pub dynamically_consistent_inverse: Vec<[S; 6]>,
    /// `I − Jᵀ J̄ᵀ`, N×N.
    pub nullspace_projector: Vec<Vec<S>>,
    /// `J`, as [`jacobian`].
    pub jacobian: [Vec<S>; 6],
}

/// The factors of `M` and what `J` makes of them: `L`, `D⁻¹` and the six
/// columns of `Y = L⁻¹ Jᵀ` (one per task row).
struct Factored<S> {
    l: Vec<Vec<S>>,
    inv: Vec<S>,
    y: Vec<Vec<S>>,
}

/// [`ldlt`] of `m`, and `Y = L⁻¹ Jᵀ` by forward substitution, one column
/// per row of `jac`.
fn factor<S: Scalar>(m: &[Vec<S>], jac: &[Vec<S>; 6]) -> Factored<S> {
    let (l, _, inv) = ldlt(m);
    let y = jac
        .iter()
        .map(|row| {
            let mut y: Vec<S> = Vec::with_capacity(row.len());
            for i in 0..row.len() {
                let mut s = row[i].clone();
                for (k, yk) in y.iter().enumerate() {
                    s = s - l[i][k].clone() * yk.clone();
                }
                y.push(s);
            }
            y
        })
        .collect();
    Factored { l, inv, y }
}

/// `Λ⁻¹ = J M⁻¹ Jᵀ = Yᵀ D⁻¹ Y` (+ `damping` on the diagonal): the lower
/// triangle computed, the upper mirrored.
fn inverse_inertia<S: Scalar>(f: &Factored<S>, damping: Option<&S>) -> Vec<Vec<S>> {
    let mut a: Vec<Vec<S>> = vec![vec![S::zero(); 6]; 6];
    for r in 0..6 {
        for c in 0..=r {
            let dot = (0..f.inv.len())
                .fold(S::zero(), |acc, k| acc + f.y[r][k].clone() * f.inv[k].clone() * f.y[c][k].clone());
            a[r][c] = match (r == c, damping) {
                (true, Some(d)) => dot + d.clone(),
                _ => dot,
            };
            a[c][r] = a[r][c].clone();
        }
    }
    a
}

/// The inverse of a symmetric positive definite 6×6 `a`: [`ldlt`], one
/// solve per unit vector, the lower triangle kept and mirrored.
fn symmetric_inverse<S: Scalar>(a: &[Vec<S>]) -> [[S; 6]; 6] {
    let (l, _, inv) = ldlt(a);
    let columns: Vec<Vec<S>> = (0..6)
        .map(|j| {
            ldlt_substitute(&l, &inv, &(0..6).map(|k| S::from_f64(f64::from(u8::from(k == j)))).collect::<Vec<_>>())
        })
        .collect();
    std::array::from_fn(|i| std::array::from_fn(|j| columns[i.min(j)][i.max(j)].clone()))
}

/// `Λ(q) = (J M⁻¹ Jᵀ)⁻¹` at the tip (see the module docs).
pub fn task_space_inertia<S: Scalar>(mb: &MultiBody, q: &[S]) -> [[S; 6]; 6] {
    let f = factor(&mass_matrix(mb, q), &jacobian(mb, q));
    symmetric_inverse(&inverse_inertia(&f, None))
}

/// `(J M⁻¹ Jᵀ + λ² I)⁻¹` at the tip, `lambda` = λ: positive definite, so
/// finite, for every `λ ≠ 0`, at singular poses too.
pub fn task_space_inertia_damped<S: Scalar>(mb: &MultiBody, q: &[S], lambda: &S) -> [[S; 6]; 6] {
    let f = factor(&mass_matrix(mb, q), &jacobian(mb, q));
    let damping = lambda.clone() * lambda.clone();
    symmetric_inverse(&inverse_inertia(&f, Some(&damping)))
}

/// Every task-space term of one tick (see the module docs), from one
/// [`all_terms`] (`M`, `J`, `J̇ q̇`, `b`, `g`) and one LDLᵀ of `M`.
pub fn task_space_terms<S: Scalar>(mb: &MultiBody, q: &[S], qd: &[S]) -> TaskSpaceTerms<S> {
    let n = mb.dof();
    let t = all_terms(mb, q, qd);
    let f = factor(&t.mass_matrix, &t.jacobian);
    let lambda = symmetric_inverse(&inverse_inertia(&f, None));
    // M⁻¹ Jᵀ, one column per task row: z_a = L⁻ᵀ D⁻¹ y_a.
    let z: Vec<Vec<S>> =
        f.y.iter()
            .map(|y| {
                let mut x = vec![S::zero(); n];
                for i in (0..n).rev() {
                    let mut s = y[i].clone() * f.inv[i].clone();
                    for k in (i + 1)..n {
                        s = s - f.l[k][i].clone() * x[k].clone();
                    }
                    x[i] = s;
                }
                x
            })
            .collect();
    // J̄ = (M⁻¹ Jᵀ) Λ.
    let jbar: Vec<[S; 6]> = (0..n)
        .map(|i| std::array::from_fn(|a| (0..6).fold(S::zero(), |acc, c| acc + z[c][i].clone() * lambda[c][a].clone())))
        .collect();
    // J M⁻¹ v = Zᵀ v, then Λ times it.
    let task = |v: &[S]| -> [S; 6] {
        std::array::from_fn(|a| (0..n).fold(S::zero(), |acc, i| acc + z[a][i].clone() * v[i].clone()))
    };
    let times_lambda = |v: &[S; 6]| -> [S; 6] {
        std::array::from_fn(|a| (0..6).fold(S::zero(), |acc, c| acc + lambda[a][c].clone() * v[c].clone()))
    };
    let jmb = task(&t.bias);
    let bias_task: [S; 6] = std::array::from_fn(|a| jmb[a].clone() - t.jacobian_dot_qd[a].clone());
    let bias = times_lambda(&bias_task);
    let gravity = times_lambda(&task(&t.gravity));
    let nullspace_projector = (0..n)
        .map(|i| {
            (0..n)
                .map(|j| {
                    let p = (0..6).fold(S::zero(), |acc, a| acc + t.jacobian[a][i].clone() * jbar[j][a].clone());
                    S::from_f64(f64::from(u8::from(i == j))) - p
                })
                .collect()
        })
        .collect();
    TaskSpaceTerms {
        inertia: lambda,
        bias,
        gravity,
        dynamically_consistent_inverse: jbar,
        nullspace_projector,
        jacobian: t.jacobian,
    }
}
