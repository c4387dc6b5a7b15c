//! The Cartesian impedance controller (Ott 2008, ch. 3; the structure of
//! franka_ros' `cartesian_impedance_example_controller`): stiffness, the
//! damping from the double diagonalisation of (Λ, K), the pose error and
//! the commanded wrench.

use super::TaskSpaceTerms;
use nalgebra::{Matrix6, SymmetricEigen, Vector6};

/// Translational stiffness K_t (N/m), the same along x, y and z.
pub const TRANSLATIONAL_STIFFNESS: f64 = 600.0;
/// Rotational stiffness K_r (N·m/rad), the same about x, y and z.
pub const ROTATIONAL_STIFFNESS: f64 = 20.0;
/// The damping ratio ζ of every mode of (Λ, K, D).
pub const DAMPING_RATIO: f64 = 1.0;

/// K = diag(K_t, K_t, K_t, K_r, K_r, K_r), rows `[v; ω]`.
pub fn stiffness() -> Matrix6<f64> {
    let (t, r) = (TRANSLATIONAL_STIFFNESS, ROTATIONAL_STIFFNESS);
    Matrix6::from_diagonal(&Vector6::new(t, t, t, r, r, r))
}

/// The damping D by the double diagonalisation of (Λ, K) (Albu-Schäffer
/// et al. 2003; Ott 2008, sec. 3.3): with the Cholesky factor Λ = L Lᵀ and
/// the eigen-decomposition L⁻¹ K L⁻ᵀ = V diag(kᵢ) Vᵀ, Q = L V gives
/// Λ = Q Qᵀ and K = Q diag(kᵢ) Qᵀ, and
///
/// ```text
/// D = Q diag(2 ζ √kᵢ) Qᵀ
/// ```
///
/// so that every mode of `Λ ë + D ė + K e = 0` (frozen Λ) has the damping
/// ratio ζ; the √kᵢ are its natural angular frequencies (rad/s). `None`
/// when Λ is not positive definite or not finite.
pub fn damping(lambda: &Matrix6<f64>, k: &Matrix6<f64>, zeta: f64) -> Option<Matrix6<f64>> {
    if !lambda.iter().all(|v| v.is_finite()) {
        return None;
    }
    let l = lambda.cholesky()?.l();
    let l_inv = l.try_inverse()?;
    let a = l_inv * k * l_inv.transpose();
    let eig = SymmetricEigen::new((a + a.transpose()) * 0.5);
    let q = l * eig.eigenvectors;
    let d0 = eig.eigenvalues.map(|ki| 2.0 * zeta * ki.max(0.0).sqrt());
    Some(q * Matrix6::from_diagonal(&d0) * q.transpose())
}

/// The pose error `e = [p − p_d; δφ]` of the tip pose `t` from the
/// desired pose `t_d` (row-major homogeneous matrices, m): δφ = ½ Σᵢ
/// r_dᵢ × rᵢ (rᵢ, r_dᵢ the columns of the rotations) is the rotation
/// vector of R R_dᵀ to first order (rad, base axes).
pub fn pose_error(t: &[[f64; 4]; 4], t_d: &[[f64; 4]; 4]) -> [f64; 6] {
    let col = |m: &[[f64; 4]; 4], i: usize| nalgebra::Vector3::new(m[0][i], m[1][i], m[2][i]);
    let dphi = (0..3).map(|i| col(t_d, i).cross(&col(t, i))).sum::<nalgebra::Vector3<f64>>() * 0.5;
    [t[0][3] - t_d[0][3], t[1][3] - t_d[1][3], t[2][3] - t_d[2][3], dphi[0], dphi[1], dphi[2]]
}

/// The reference the controller tracks at one tick: pose, twist `[v; ω]`
/// (m/s, rad/s) and acceleration `[a; α]` (m/s², rad/s²), base axes.
#[derive(Clone, Copy, Debug)]
pub struct Reference {
    /// The desired tip pose.
    pub pose: [[f64; 4]; 4],
    /// The desired twist.
    pub twist: [f64; 6],
    /// The desired acceleration.
    pub acceleration: [f64; 6],
}

/// The controller's joint torques at one tick (N·m), from the task-space
/// terms at the measured `(q, q̇)`, the measured tip pose and the reference:
///
/// ```text
/// F = Λ ẍ_d + bias − K e − D (J q̇ − ẋ_d)
/// τ = Jᵀ F + (I − Jᵀ J̄ᵀ) τ₀,   τ₀ = 0
/// ```
///
/// (`bias` = Λ (J M⁻¹ b − J̇ q̇), so gravity, Coriolis and centrifugal
/// forces are compensated). On the robot alone this gives the closed loop
/// `Λ ë + D ė + K e = F_ext`: an external force F_ext at the tip deflects
/// it by K⁻¹ F_ext once the motion settles. The null-space term is zero:
/// the UR10 has six joints, so the projector vanishes (`τ₀ = 0` is used
/// regardless). `None` when Λ is singular or not finite.
pub fn control(terms: &TaskSpaceTerms, pose: &[[f64; 4]; 4], qd: &[f64; 6], r: &Reference) -> Option<[f64; 6]> {
    let lambda = Matrix6::from_fn(|i, j| terms.inertia[i][j]);
    let jac = Matrix6::from_fn(|i, j| terms.jacobian[i][j]);
    let k = stiffness();
    let d = damping(&lambda, &k, DAMPING_RATIO)?;
    let e = Vector6::from(pose_error(pose, &r.pose));
    let edot = jac * Vector6::from(*qd) - Vector6::from(r.twist);
    let f = lambda * Vector6::from(r.acceleration) + Vector6::from(terms.bias) - k * e - d * edot;
    let tau = jac.transpose() * f;
    tau.iter().all(|v| v.is_finite()).then(|| std::array::from_fn(|i| tau[i]))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_mode_of_the_double_diagonalisation_is_critically_damped() {
        let q = [0.0, -2.0, -1.5, -3.0, -2.8, 0.0];
        let lambda = Matrix6::from_fn(|i, j| super::super::task_space_terms(&q, &[0.0; 6]).inertia[i][j]);
        let k = stiffness();
        let d = damping(&lambda, &k, 1.0).unwrap();
        assert!((d - d.transpose()).abs().max() < 1e-9 * d.abs().max());
        // Each generalised eigenvector v of K v = ω² Λ v has
        // vᵀ D v = 2 ζ ω vᵀ Λ v with ζ = 1.
        let l = lambda.cholesky().unwrap().l();
        let li = l.try_inverse().unwrap();
        let eig = SymmetricEigen::new(li * k * li.transpose());
        for (i, w2) in eig.eigenvalues.iter().enumerate() {
            let v = li.transpose() * eig.eigenvectors.column(i);
            let zeta = (v.transpose() * d * v)[0] / (2.0 * w2.sqrt() * (v.transpose() * lambda * v)[0]);
            assert!((zeta - 1.0).abs() < 1e-9, "mode {i}: ζ = {zeta}");
        }
        // A scalar check: Λ = m I, K = k I gives D = 2 √(k m) I.
        let d = damping(&(Matrix6::identity() * 4.0), &(Matrix6::identity() * 9.0), 1.0).unwrap();
        assert!((d - Matrix6::identity() * 12.0).abs().max() < 1e-12);
    }

    #[test]
    fn the_orientation_error_is_the_rotation_vector_to_first_order() {
        let (a, s, c) = (1e-4_f64, 1e-4_f64.sin(), 1e-4_f64.cos());
        let t_d = [[1.0, 0.0, 0.0, 0.1], [0.0, 1.0, 0.0, 0.2], [0.0, 0.0, 1.0, 0.3], [0.0, 0.0, 0.0, 1.0]];
        // R = Rot_z(a) R_d, p = p_d + (0.01, 0, 0).
        let t = [[c, -s, 0.0, 0.11], [s, c, 0.0, 0.2], [0.0, 0.0, 1.0, 0.3], [0.0, 0.0, 0.0, 1.0]];
        let e = pose_error(&t, &t_d);
        assert!((e[0] - 0.01).abs() < 1e-15 && e[1].abs() < 1e-15 && e[2].abs() < 1e-15);
        assert!(e[3].abs() < 1e-15 && e[4].abs() < 1e-15 && (e[5] - a).abs() < 1e-12, "{e:?}");
    }
}
