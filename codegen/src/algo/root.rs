//! The dynamics functions of either root ([`crate::multibody::Root`]): the
//! fixed-base recursions of [`super`] for a fixed base, those of
//! [`super::floating`] for a floating one. The choice is the model's
//! structure, made once per trace, never a scalar's value.

use super::Matrix;
use crate::differentiate::Differentiable;
use crate::multibody::MultiBody;
use crate::scalar::Scalar;

/// `torques`: [`super::rnea`] or [`super::floating::rnea`].
pub fn torques<S: Scalar>(mb: &MultiBody, q: &[S], v: &[S], a: &[S]) -> Vec<S> {
    if mb.is_floating() {
        super::floating::rnea(mb, q, v, a)
    } else {
        super::rnea(mb, q, v, a)
    }
}

/// `gravity`: `g(q) = τ(q, 0, 0)` of either root ([`torques`]); for a
/// floating base the base wrench and joint torques that hold the robot
/// still against gravity (N, N·m).
pub fn gravity<S: Scalar>(mb: &MultiBody, q: &[S]) -> Vec<S> {
    let zeros = vec![S::zero(); mb.nv()];
    torques(mb, q, &zeros, &zeros)
}

/// `bias`: `b(q, v) = τ(q, v, 0)` of either root ([`torques`]), friction
/// included (N, N·m).
pub fn bias<S: Scalar>(mb: &MultiBody, q: &[S], v: &[S]) -> Vec<S> {
    torques(mb, q, v, &vec![S::zero(); mb.nv()])
}

/// `mass_matrix`: [`super::mass_matrix`] or [`super::floating::mass_matrix`].
pub fn mass_matrix<S: Scalar>(mb: &MultiBody, q: &[S]) -> Vec<Vec<S>> {
    if mb.is_floating() {
        super::floating::mass_matrix(mb, q)
    } else {
        super::mass_matrix(mb, q)
    }
}

/// `mass_matrix_inverse`: [`super::mass_matrix_inverse`] or
/// [`super::floating::mass_matrix_inverse`].
pub fn mass_matrix_inverse<S: Scalar>(mb: &MultiBody, q: &[S]) -> Vec<Vec<S>> {
    if mb.is_floating() {
        super::floating::mass_matrix_inverse(mb, q)
    } else {
        super::mass_matrix_inverse(mb, q)
    }
}

/// `forward_dynamics`: [`super::forward_dynamics`] or
/// [`super::floating::forward_dynamics`] (`tau` the actuated joints only).
pub fn forward_dynamics<S: Scalar>(mb: &MultiBody, q: &[S], v: &[S], tau: &[S]) -> Vec<S> {
    if mb.is_floating() {
        super::floating::forward_dynamics(mb, q, v, tau)
    } else {
        super::forward_dynamics(mb, q, v, tau)
    }
}

/// `forward_kinematics`: [`super::forward_kinematics`] (in the base frame)
/// or [`super::floating::forward_kinematics`] (in the world).
pub fn forward_kinematics<S: Scalar>(mb: &MultiBody, q: &[S]) -> [[S; 4]; 4] {
    if mb.is_floating() {
        super::floating::forward_kinematics(mb, q)
    } else {
        super::forward_kinematics(mb, q)
    }
}

/// `jacobian`: [`super::jacobian`] or [`super::floating::jacobian`] (`NV` columns).
pub fn jacobian<S: Scalar>(mb: &MultiBody, q: &[S]) -> [Vec<S>; 6] {
    if mb.is_floating() {
        super::floating::jacobian(mb, q)
    } else {
        super::jacobian(mb, q)
    }
}

/// `torques_derivatives`: [`super::torques_derivatives`] or
/// [`super::floating_derivatives::torques_derivatives`] (`∂/∂q` in the
/// tangent space, `NV` columns).
pub fn torques_derivatives<S: Differentiable>(mb: &MultiBody, q: &[S], v: &[S], a: &[S]) -> Derivatives<S> {
    if mb.is_floating() {
        super::floating_derivatives::torques_derivatives(mb, q, v, a)
    } else {
        super::torques_derivatives(mb, q, v, a)
    }
}

/// `(τ, ∂τ/∂q, ∂τ/∂v)`, each matrix as rows.
pub type Derivatives<S> = (Vec<S>, Matrix<S>, Matrix<S>);

/// `forward_dynamics_derivatives`: [`super::forward_dynamics_derivatives`]
/// or [`super::floating_derivatives::forward_dynamics_derivatives`]
/// (`∂v̇/∂τ` `NV × NU`).
pub fn forward_dynamics_derivatives<S: Differentiable>(
    mb: &MultiBody,
    q: &[S],
    v: &[S],
    tau: &[S],
) -> (Vec<S>, Matrix<S>, Matrix<S>, Matrix<S>) {
    if mb.is_floating() {
        super::floating_derivatives::forward_dynamics_derivatives(mb, q, v, tau)
    } else {
        super::forward_dynamics_derivatives(mb, q, v, tau)
    }
}

/// `coriolis_matrix`: [`super::coriolis_matrix`] (Christoffel symbols) or
/// [`super::floating_coriolis::coriolis_matrix`] (Pinocchio's).
pub fn coriolis_matrix<S: Differentiable>(mb: &MultiBody, q: &[S], v: &[S]) -> Matrix<S> {
    if mb.is_floating() {
        super::floating_coriolis::coriolis_matrix(mb, q, v)
    } else {
        super::coriolis_matrix(mb, q, v)
    }
}

/// `jacobian_dot`: [`super::jacobian_dot`] or
/// [`super::floating_derivatives::jacobian_dot`] (`NV` columns).
pub fn jacobian_dot<S: Differentiable>(mb: &MultiBody, q: &[S], v: &[S]) -> [Vec<S>; 6] {
    if mb.is_floating() {
        super::floating_derivatives::jacobian_dot(mb, q, v)
    } else {
        super::jacobian_dot(mb, q, v)
    }
}

/// `jacobian_dot_qd`: [`super::jacobian_dot_qd`] (base axes) or
/// [`super::floating_derivatives::jacobian_dot_qd`] (world axes).
pub fn jacobian_dot_qd<S: Scalar>(mb: &MultiBody, q: &[S], v: &[S]) -> [S; 6] {
    if mb.is_floating() {
        super::floating_derivatives::jacobian_dot_qd(mb, q, v)
    } else {
        super::jacobian_dot_qd(mb, q, v)
    }
}
