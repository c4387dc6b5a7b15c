//! The UR10's task-space (operational-space) quantities at the tip, built
//! here from the generated [`ur10_generated::all_terms`] and
//! [`ur10_generated::mass_matrix_inverse`] with nalgebra, until the
//! generated `ur10_generated::task_space_terms` (issue 22) lands.
//!
//! **Temporary adapter.** Every use in [`crate::rehab`] goes through
//! [`task_space_terms`], and [`TaskSpaceTerms`] has the fields, names and
//! meanings the generated struct will have, so swapping this module for the
//! generated function is one line: `pub use ur10_generated::{task_space_terms,
//! TaskSpaceTerms};` in `src/rehab/mod.rs` in place of `pub use
//! task_space::{task_space_terms, TaskSpaceTerms};` (and this module
//! removed). Nothing else names this module.
//!
//! Conventions are the generated `jacobian`'s: J's rows are `[v; ω]` of the
//! tip frame's origin, in base axes (m/s, rad/s per rad/s); forces are
//! `[f; n]` (N, N·m) at that point, in base axes.

use nalgebra::{Matrix6, Vector6};
use ur10_generated as ur10;

/// The task-space terms at one state `(q, q̇)` (UR10, 6 joints, so
/// `[[f64; 6]; N]` and `[[f64; N]; N]` are 6×6 here). Row-major arrays.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TaskSpaceTerms {
    /// Λ = (J M⁻¹ Jᵀ)⁻¹ (kg, kg·m, kg·m² in its blocks).
    pub inertia: [[f64; 6]; 6],
    /// Λ (J M⁻¹ b − J̇ q̇): the task-space Coriolis, centrifugal, gravity
    /// (and friction) force (N, N·m), with b the generated `bias`.
    pub bias: [f64; 6],
    /// Λ J M⁻¹ g: the task-space gravity force (N, N·m).
    pub gravity: [f64; 6],
    /// J̄ = M⁻¹ Jᵀ Λ, the dynamically consistent generalised inverse of J.
    pub dynamically_consistent_inverse: [[f64; 6]; 6],
    /// I − Jᵀ J̄ᵀ, the null-space projector of joint torques (zero on a
    /// non-redundant arm away from singularities).
    pub nullspace_projector: [[f64; 6]; 6],
    /// J, as the generated `jacobian` returns it.
    pub jacobian: [[f64; 6]; 6],
}

fn mat(a: &[[f64; 6]; 6]) -> Matrix6<f64> {
    Matrix6::from_fn(|i, j| a[i][j])
}

fn arr(m: &Matrix6<f64>) -> [[f64; 6]; 6] {
    std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)]))
}

fn vec6(v: &Vector6<f64>) -> [f64; 6] {
    std::array::from_fn(|i| v[i])
}

/// The task-space terms at `(q, q̇)` (rad, rad/s). Like generated code it
/// never fails: where J M⁻¹ Jᵀ is not positive definite (a singular pose)
/// the fields that need Λ are NaN, which the caller checks.
pub fn task_space_terms(q: &[f64; 6], qd: &[f64; 6]) -> TaskSpaceTerms {
    let all = ur10::all_terms(q, qd);
    let minv = mat(&ur10::mass_matrix_inverse(q));
    let j = mat(&all.jacobian);
    let (b, g, jdqd) = (Vector6::from(all.bias), Vector6::from(all.gravity), Vector6::from(all.jacobian_dot_qd));
    let lambda = match (j * minv * j.transpose()).cholesky() {
        Some(c) => c.inverse(),
        None => Matrix6::from_element(f64::NAN),
    };
    let jbar = minv * j.transpose() * lambda;
    TaskSpaceTerms {
        inertia: arr(&lambda),
        bias: vec6(&(lambda * (j * minv * b - jdqd))),
        gravity: vec6(&(lambda * j * minv * g)),
        dynamically_consistent_inverse: arr(&jbar),
        nullspace_projector: arr(&(Matrix6::identity() - j.transpose() * jbar.transpose())),
        jacobian: all.jacobian,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lambda_inverts_the_mobility_and_jbar_is_a_right_inverse() {
        let q = [0.3, -1.9, -1.4, -2.8, -2.5, 0.4];
        let qd = [0.1, -0.2, 0.3, 0.5, -0.4, 0.2];
        let t = task_space_terms(&q, &qd);
        let (j, minv, l) = (mat(&t.jacobian), mat(&ur10::mass_matrix_inverse(&q)), mat(&t.inertia));
        assert!((l * j * minv * j.transpose() - Matrix6::identity()).abs().max() < 1e-10);
        assert!((j * mat(&t.dynamically_consistent_inverse) - Matrix6::identity()).abs().max() < 1e-10);
        assert!(mat(&t.nullspace_projector).abs().max() < 1e-10, "6-dof: no null space");
        // τ = M q̈ + b and F = Λ (J q̈ + J̇ q̇) + bias give Jᵀ F = τ.
        let qdd = Vector6::new(0.5, -1.0, 0.7, 2.0, -1.5, 0.3);
        let tau = Vector6::from(ur10::torques(&q, &qd, &qdd.into()));
        let f = l * (j * qdd + Vector6::from(ur10::jacobian_dot_qd(&q, &qd))) + Vector6::from(t.bias);
        assert!((j.transpose() * f - tau).abs().max() < 1e-9 * tau.abs().max());
    }
}
