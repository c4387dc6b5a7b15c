//! The dynamics with a payload given at run time: ten more arguments, the
//! payload's standard parameters in the tip frame about its origin
//! ([`crate::parameters`]). The dynamics are linear in the inertias, so
//! each function is the plain one plus the payload's own part: the
//! rigid-body recursion over a robot whose only inertia is the payload, at
//! the tip ([`payload_inertias`], grouped by
//! [`grouped`]). A zero payload therefore gives the plain functions bit
//! for bit (`x + 0 = x`), and any payload the robot with that rigid body
//! fixed at the tip.

use super::{crba, gravity, grouped, ldlt_solve, mass_matrix, newton_euler, rnea};
use crate::inertia::SpatialInertia;
use crate::math::Pose;
use crate::multibody::MultiBody;
use crate::scalar::Scalar;

/// The inertias of a robot whose only mass is the payload: zero, but the
/// tip body's, which is `payload` carried from the tip frame into it.
/// The functions below use them ungrouped: grouping the payload spreads it
/// over the tip's ancestors and costs the UR10's `torques_with_payload` 738
/// operations against 600 (the gravity torques alone are the exception,
/// [`gravity_with_payload`]).
pub fn payload_inertias<S: Scalar>(mb: &MultiBody, payload: &[S]) -> Vec<SpatialInertia<S>> {
    let zero = vec![S::zero(); 10];
    let (body, frame) = &mb.tip;
    (0..mb.dof())
        .map(|i| {
            if i == *body {
                SpatialInertia::from_parameters(payload).to_parent(&Pose::constant(frame))
            } else {
                SpatialInertia::from_parameters(&zero)
            }
        })
        .collect()
}

/// `a + b`, entry by entry.
fn plus<S: Scalar>(a: Vec<S>, b: Vec<S>) -> Vec<S> {
    a.into_iter().zip(b).map(|(a, b)| a + b).collect()
}

/// [`super::rnea`] with `payload` at the tip (N·m): `τ + τ_payload`.
pub fn torques_with_payload<S: Scalar>(mb: &MultiBody, q: &[S], qd: &[S], qdd: &[S], payload: &[S]) -> Vec<S> {
    plus(rnea(mb, q, qd, qdd), newton_euler(mb, &payload_inertias(mb, payload), q, qd, qdd))
}

/// [`super::gravity`] with `payload` at the tip (N·m): `g + g_payload`,
/// the payload's part grouped ([`grouped`]: for the UR10 99 operations
/// against 132 ungrouped).
pub fn gravity_with_payload<S: Scalar>(mb: &MultiBody, q: &[S], payload: &[S]) -> Vec<S> {
    let zeros = vec![S::zero(); mb.dof()];
    plus(gravity(mb, q), newton_euler(mb, &grouped(mb, payload_inertias(mb, payload)), q, &zeros, &zeros))
}

/// [`super::bias`] with `payload` at the tip (N·m).
pub fn bias_with_payload<S: Scalar>(mb: &MultiBody, q: &[S], qd: &[S], payload: &[S]) -> Vec<S> {
    torques_with_payload(mb, q, qd, &vec![S::zero(); mb.dof()], payload)
}

/// [`super::mass_matrix`] with `payload` at the tip (kg·m²): `M + M_payload`.
pub fn mass_matrix_with_payload<S: Scalar>(mb: &MultiBody, q: &[S], payload: &[S]) -> Vec<Vec<S>> {
    mass_matrix(mb, q).into_iter().zip(crba(mb, payload_inertias(mb, payload), q)).map(|(a, b)| plus(a, b)).collect()
}

/// [`super::forward_dynamics`] with `payload` at the tip (rad/s²).
pub fn forward_dynamics_with_payload<S: Scalar>(mb: &MultiBody, q: &[S], qd: &[S], tau: &[S], payload: &[S]) -> Vec<S> {
    let m = mass_matrix_with_payload(mb, q, payload);
    let b = bias_with_payload(mb, q, qd, payload);
    let rhs: Vec<S> = tau.iter().zip(b).map(|(t, b)| t.clone() - b).collect();
    ldlt_solve(&m, &rhs)
}
