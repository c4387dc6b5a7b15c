//! Contact dynamics of a floating base with point contacts
//! ([`crate::Config::contacts`], [`MultiBody::contacts`]): the constrained
//! forward dynamics of Pinocchio's `forwardDynamics(model, data, q, v, τ,
//! J_c, γ)` / `constraintDynamics` with `CONTACT_3D` constraints, flat and
//! branch-free.
//!
//! With `C` contacts at the frames' origins, `J_c` (`3C × NV`) the linear
//! rows of their world-axes Jacobians ([`super::frames::floating_jacobians`])
//! and `J̇_c v` their classical accelerations at `v̇ = 0`
//! ([`super::frames::floating_jacobians_dot_v`]), `v̇` and the contact
//! forces `f` (exerted by the environment on the robot, world axes, N) solve
//! the KKT system (Featherstone, *Rigid Body Dynamics Algorithms*, 2008,
//! §8.1, eqs. 8.5–8.6; Budhiraja, Carpentier & Mansard, "Differential dynamic
//! programming for multi-phase rigid contact dynamics", Humanoids 2018, eq. 3):
//!
//! - `M v̇ + b = Sᵀ τ + J_cᵀ f`, `S = [0_{N×6} I_N]`;
//! - `J_c v̇ + J̇_c v = −γ_stab`, `γ_stab = K_d J_c v` (Baumgarte, 1972,
//!   velocity term only: [`MultiBody::contact_damping`], 0 by default).
//!
//! By the Schur complement: with `M = L D Lᵀ` (the pivot-free LDLᵀ of the
//! reversed `M`, [`super::floating::reversed`], no fill-in), `Y = L⁻¹ J_cᵀ`
//! and `y = L⁻¹ (Sᵀ τ − b)`, the `3C × 3C` Delassus matrix is
//! `A = J_c M⁻¹ J_cᵀ = Yᵀ D⁻¹ Y` (exactly symmetric), `A f = −(Yᵀ D⁻¹ y +
//! J̇_c v + γ_stab)` is solved by a second LDLᵀ, and `v̇ = L⁻ᵀ D⁻¹ (y + Y f)`.
//! `A` is positive definite when `J_c` has full row rank (the feet are
//! distinct points not all on one leg's singular chain); at a singular
//! configuration the forces are infinite or NaN.

use super::frames::{floating_jacobians, floating_jacobians_dot_v};
use super::{floating, ldlt};
use crate::multibody::MultiBody;
use crate::scalar::Scalar;

/// `[NV, C]`: `contact_dynamics` returns `([T; NV], [[T; 3]; C])`; `[0,
/// 0]` for a robot without contacts (the row is not available there).
pub fn sizes(mb: &MultiBody) -> [usize; 2] {
    let nv = if mb.contacts.is_empty() { 0 } else { mb.nv() };
    [nv, mb.contacts.len()]
}

/// `mb` with its contacts as its frames: the frame functions then give
/// the contacts' Jacobians and accelerations.
fn with_contact_frames(mb: &MultiBody) -> MultiBody {
    MultiBody { frames: mb.contacts.clone(), ..mb.clone() }
}

/// `J_c` (`3C × NV`, the contact points' linear velocity rows, world axes)
/// and `J̇_c v` (`3C`), contact by contact.
pub fn contact_jacobian<S: Scalar>(mb: &MultiBody, q: &[S], v: &[S]) -> (Vec<Vec<S>>, Vec<S>) {
    let framed = with_contact_frames(mb);
    let jac: Vec<Vec<S>> = floating_jacobians(&framed, q).into_iter().flat_map(|j| j.into_iter().take(3)).collect();
    let drift = floating_jacobians_dot_v(&framed, q, v).into_iter().flat_map(|a| a.into_iter().take(3)).collect();
    (jac, drift)
}

/// `y = L⁻¹ r` for the unit lower-triangular `L` of [`ldlt`].
fn forward_substitute<S: Scalar>(l: &[Vec<S>], r: &[S]) -> Vec<S> {
    let mut y: Vec<S> = Vec::with_capacity(r.len());
    for i in 0..r.len() {
        let mut s = r[i].clone();
        for (k, yk) in y.iter().enumerate() {
            s = s - l[i][k].clone() * yk.clone();
        }
        y.push(s);
    }
    y
}

/// `x = L⁻ᵀ D⁻¹ y` (`inv` the pivots' reciprocals of [`ldlt`]).
fn back_substitute<S: Scalar>(l: &[Vec<S>], inv: &[S], y: &[S]) -> Vec<S> {
    let n = y.len();
    let mut x = vec![S::zero(); n];
    for i in (0..n).rev() {
        let mut s = y[i].clone() * inv[i].clone();
        for k in (i + 1)..n {
            s = s - l[k][i].clone() * x[k].clone();
        }
        x[i] = s;
    }
    x
}

/// `Σ_k a_k b_k d_k`.
fn weighted_dot<S: Scalar>(a: &[S], b: &[S], d: &[S]) -> S {
    a.iter().zip(b).zip(d).fold(S::zero(), |s, ((a, b), d)| s + a.clone() * b.clone() * d.clone())
}

/// `contact_dynamics`: `(v̇, f)`, the accelerations (`NV`, the layout of
/// `v`: the base's spatial acceleration in base axes, then the joints') and
/// the `C` contact forces (`3` each, world axes, N) of the module docs, for
/// the actuated joints' torques `tau` (`NU`).
/// Nothing for a robot without contacts ([`sizes`]).
pub fn contact_dynamics<S: Scalar>(mb: &MultiBody, q: &[S], v: &[S], tau: &[S]) -> (Vec<S>, Vec<[S; 3]>) {
    if mb.contacts.is_empty() {
        return (Vec::new(), Vec::new());
    }
    let nv = mb.nv();
    let (jc, drift) = contact_jacobian(mb, q, v);
    let m = floating::reversed(&floating::mass_matrix(mb, q));
    let (l, _, inv) = ldlt(&m);
    let b = super::root::bias(mb, q, v);
    // Everything over NV in the reversed order of `m`.
    let rhs: Vec<S> =
        (0..nv).rev().map(|k| if k < 6 { -b[k].clone() } else { tau[k - 6].clone() - b[k].clone() }).collect();
    let y = forward_substitute(&l, &rhs);
    let ys: Vec<Vec<S>> =
        jc.iter().map(|row| forward_substitute(&l, &row.iter().rev().cloned().collect::<Vec<_>>())).collect();
    let n = ys.len();
    let kd = S::from_f64(mb.contact_damping);
    let delassus: Vec<Vec<S>> =
        (0..n).map(|i| (0..n).map(|j| weighted_dot(&ys[i.min(j)], &ys[i.max(j)], &inv)).collect()).collect();
    let gap: Vec<S> = (0..n)
        .map(|i| {
            let jv = jc[i].iter().zip(v).fold(S::zero(), |s, (a, b)| s + a.clone() * b.clone());
            let stab = if mb.contact_damping == 0.0 { S::zero() } else { kd.clone() * jv };
            -(weighted_dot(&ys[i], &y, &inv) + drift[i].clone() + stab)
        })
        .collect();
    let f = super::ldlt_solve(&delassus, &gap);
    let pushed: Vec<S> =
        (0..nv).map(|k| ys.iter().zip(&f).fold(y[k].clone(), |s, (yi, fi)| s + yi[k].clone() * fi.clone())).collect();
    let mut vd = back_substitute(&l, &inv, &pushed);
    vd.reverse();
    let forces = f.chunks(3).map(|c| [c[0].clone(), c[1].clone(), c[2].clone()]).collect();
    (vd, forces)
}

/// [`contact_dynamics`]' `v̇` then the forces, flat: the table's outputs.
pub fn outputs<S: Scalar>(mb: &MultiBody, q: &[S], v: &[S], tau: &[S]) -> Vec<S> {
    let (vd, f) = contact_dynamics(mb, q, v, tau);
    vd.into_iter().chain(f.into_iter().flatten()).collect()
}
