//! The dynamics with a payload given at run time: ten more arguments, the
//! payload's standard parameters in the tip frame about its origin
//! ([`crate::parameters`]), added to the tip body's inertia
//! ([`crate::parameters::with_payload`]) and grouped with the rest
//! ([`grouped`]). A zero payload gives the plain functions; any payload
//! gives the robot with that rigid body fixed at the tip.

use super::{crba, grouped, ldlt_solve, newton_euler};
use crate::inertia::SpatialInertia;
use crate::multibody::MultiBody;
use crate::parameters::with_payload;
use crate::scalar::Scalar;

/// The grouped inertias of the model with `payload` at the tip.
fn inertias<S: Scalar>(mb: &MultiBody, payload: &[S]) -> Vec<SpatialInertia<S>> {
    grouped(mb, with_payload(mb, payload))
}

/// [`super::rnea`] with `payload` at the tip (N·m).
pub fn torques_with_payload<S: Scalar>(mb: &MultiBody, q: &[S], qd: &[S], qdd: &[S], payload: &[S]) -> Vec<S> {
    newton_euler(mb, &inertias(mb, payload), q, qd, qdd)
}

/// [`super::gravity`] with `payload` at the tip (N·m).
pub fn gravity_with_payload<S: Scalar>(mb: &MultiBody, q: &[S], payload: &[S]) -> Vec<S> {
    let zeros = vec![S::zero(); mb.dof()];
    torques_with_payload(mb, q, &zeros, &zeros, payload)
}

/// [`super::bias`] with `payload` at the tip (N·m).
pub fn bias_with_payload<S: Scalar>(mb: &MultiBody, q: &[S], qd: &[S], payload: &[S]) -> Vec<S> {
    torques_with_payload(mb, q, qd, &vec![S::zero(); mb.dof()], payload)
}

/// [`super::mass_matrix`] with `payload` at the tip (kg·m²).
pub fn mass_matrix_with_payload<S: Scalar>(mb: &MultiBody, q: &[S], payload: &[S]) -> Vec<Vec<S>> {
    crba(mb, inertias(mb, payload), q)
}

/// [`super::forward_dynamics`] with `payload` at the tip (rad/s²).
pub fn forward_dynamics_with_payload<S: Scalar>(mb: &MultiBody, q: &[S], qd: &[S], tau: &[S], payload: &[S]) -> Vec<S> {
    let m = mass_matrix_with_payload(mb, q, payload);
    let b = bias_with_payload(mb, q, qd, payload);
    let rhs: Vec<S> = tau.iter().zip(b).map(|(t, b)| t.clone() - b).collect();
    ldlt_solve(&m, &rhs)
}
