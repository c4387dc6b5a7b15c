//! What controllers embed beyond the seven functions: the exact
//! derivatives of the dynamics, the Coriolis matrix, J̇ and J̇q̇, and all the
//! terms of one control tick together. Each is written once over
//! [`Differentiable`]: over `f64` (dual numbers) it is the recursive
//! reference, over [`crate::sym::Sym`] the derivative pass traces it.

use super::{
    body_poses, forward_dynamics, forward_pass, jacobian, local_transforms, mass_matrix, mass_matrix_inverse, rnea,
    Matrix,
};
use crate::differentiate::{lift, Differentiable};
use crate::math::Vec3;
use crate::multibody::MultiBody;
use crate::scalar::Scalar;

/// `a · b` of two matrices.
fn mat_mul<S: Scalar>(a: &Matrix<S>, b: &Matrix<S>) -> Matrix<S> {
    let inner = b.len();
    a.iter()
        .map(|row| {
            (0..b.first().map_or(0, Vec::len))
                .map(|j| (0..inner).fold(S::zero(), |acc, k| acc + row[k].clone() * b[k][j].clone()))
                .collect()
        })
        .collect()
}

/// `τ(q, q̇, q̈)` and its partial derivatives `∂τ/∂q`, `∂τ/∂q̇` (row i,
/// column j: `∂τ_i/∂x_j`; N·m/rad, N·m·s/rad). `∂τ/∂q̈` is `M(q)`. Friction
/// adds `F_v` to `∂τ_i/∂q̇_i` (`d sign/dx` is taken to be 0).
pub fn torques_derivatives<S: Differentiable>(
    mb: &MultiBody,
    q: &[S],
    qd: &[S],
    qdd: &[S],
) -> (Vec<S>, Matrix<S>, Matrix<S>) {
    let (q_t, qd_t, qdd_t) = (lift(q), lift(qd), lift(qdd));
    let (tau, dq) = S::jacobian(|x| rnea(mb, x, &qd_t, &qdd_t), q);
    let (_, dqd) = S::jacobian(|x| rnea(mb, &q_t, x, &qdd_t), qd);
    (tau, dq, dqd)
}

/// `q̈ = FD(q, q̇, τ)` and its partial derivatives `∂q̈/∂q`, `∂q̈/∂q̇` and
/// `∂q̈/∂τ = M⁻¹`, by Carpentier & Mansard's identity (RSS 2018):
/// differentiating `τ = ID(q, q̇, q̈)` at the computed `q̈` gives
/// `∂q̈/∂q = −M⁻¹ ∂τ/∂q` and `∂q̈/∂q̇ = −M⁻¹ ∂τ/∂q̇`.
pub fn forward_dynamics_derivatives<S: Differentiable>(
    mb: &MultiBody,
    q: &[S],
    qd: &[S],
    tau: &[S],
) -> (Vec<S>, Matrix<S>, Matrix<S>, Matrix<S>) {
    let qdd = forward_dynamics(mb, q, qd, tau);
    let minv = mass_matrix_inverse(mb, q);
    let (_, dq, dqd) = torques_derivatives(mb, q, qd, &qdd);
    let minus = |m: Matrix<S>| m.into_iter().map(|row| row.into_iter().map(|x| -x).collect()).collect();
    let (ddq, ddqd) = (minus(mat_mul(&minv, &dq)), minus(mat_mul(&minv, &dqd)));
    (qdd, ddq, ddqd, minv)
}

/// The Coriolis matrix `C(q, q̇)` (N·m·s/rad) from the Christoffel symbols
/// of the first kind, `C_ij = Σ_k ½ (∂M_ij/∂q_k + ∂M_ik/∂q_j − ∂M_jk/∂q_i) q̇_k`:
/// so `C q̇ = b − g` and `Ṁ = C + Cᵀ`. It is the rigid-body `C`: a robot
/// with friction has `C q̇ = b − g − (F_v q̇ + F_c sign(q̇))`
/// ([`super::joint_terms::friction_torques`]; the armature is constant and
/// adds nothing to it).
pub fn coriolis_matrix<S: Differentiable>(mb: &MultiBody, q: &[S], qd: &[S]) -> Matrix<S> {
    let n = mb.dof();
    let (_, dm) = S::jacobian(|x| mass_matrix(mb, x).concat(), q);
    // dm[i * n + j][k] = ∂M_ij/∂q_k
    let d = |i: usize, j: usize, k: usize| dm[i * n + j][k].clone();
    let half = S::from_f64(0.5);
    (0..n)
        .map(|i| {
            (0..n)
                .map(|j| {
                    let sum =
                        (0..n).fold(S::zero(), |acc, k| acc + (d(i, j, k) + d(i, k, j) - d(j, k, i)) * qd[k].clone());
                    half.clone() * sum
                })
                .collect()
        })
        .collect()
}

/// `J̇(q, q̇)`: the time derivative of [`jacobian`] along `q̇` (same point,
/// axes and rows `[v; ω]`), `Σ_k ∂J/∂q_k q̇_k`.
pub fn jacobian_dot<S: Differentiable>(mb: &MultiBody, q: &[S], qd: &[S]) -> [Vec<S>; 6] {
    let n = mb.dof();
    let (_, d) = S::jvp(|x| jacobian(mb, x).concat(), q, qd);
    std::array::from_fn(|r| d[r * n..(r + 1) * n].to_vec())
}

/// `J̇ q̇`: the tip's classical acceleration at `q̈ = 0` (linear: p̈ of the
/// tip origin, m/s²; angular: ω̇, rad/s²), base axes. From the forward
/// pass at `q̈ = 0` without gravity (the paper's eqs. 3–6): with the tip at
/// `r` in its body's frame, `p̈ = R (v̇ + ω̇ × r + ω × (ω × r))` and
/// `ω̇_base = R ω̇`, `R` the body's rotation into the base frame.
pub fn jacobian_dot_qd<S: Scalar>(mb: &MultiBody, q: &[S], qd: &[S]) -> [S; 6] {
    let x = local_transforms(mb, q);
    let zeros = vec![S::zero(); mb.dof()];
    let motion = forward_pass(mb, &x, qd, &zeros, Vec3::zero());
    let (body, frame) = mb.tip;
    let linear = super::frames::point_acceleration(&motion[body], frame.trans);
    super::frames::in_base_axes(&motion[body], &linear, &body_poses(mb, q)[body].rot)
}

/// Everything a computed-torque or operational-space controller needs at
/// one tick.
#[derive(Clone, Debug, PartialEq)]
pub struct AllTerms<S> {
    /// [`super::root::forward_kinematics`].
    pub forward_kinematics: [[S; 4]; 4],
    /// [`super::root::jacobian`].
    pub jacobian: [Vec<S>; 6],
    /// [`super::root::jacobian_dot_qd`].
    pub jacobian_dot_qd: [S; 6],
    /// [`super::root::mass_matrix`].
    pub mass_matrix: Matrix<S>,
    /// [`super::root::bias`].
    pub bias: Vec<S>,
    /// [`super::root::gravity`].
    pub gravity: Vec<S>,
}

/// [`AllTerms`] at `(q, q̇)`: traced once, so every angle's sine and cosine
/// is computed once and subexpressions are shared across the terms. Of
/// either root ([`super::root`]): for a floating base the tip in the
/// world, `NV` columns, `NV` torques (`q` of `NQ` values, `q̇` of `NV`).
pub fn all_terms<S: Scalar>(mb: &MultiBody, q: &[S], qd: &[S]) -> AllTerms<S> {
    use super::root;
    AllTerms {
        forward_kinematics: root::forward_kinematics(mb, q),
        jacobian: root::jacobian(mb, q),
        jacobian_dot_qd: root::jacobian_dot_qd(mb, q, qd),
        mass_matrix: root::mass_matrix(mb, q),
        bias: root::bias(mb, q, qd),
        gravity: root::gravity(mb, q),
    }
}
