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
use super::{back_substitute, floating, forward_substitute, ldlt};
use crate::multibody::MultiBody;
use crate::scalar::Scalar;

/// `[NV, C]`: `contact_dynamics` and `impulse_dynamics` return `([T; NV], [[T; 3]; C])`; `[0,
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

/// `Σ_k a_k b_k d_k`.
fn weighted_dot<S: Scalar>(a: &[S], b: &[S], d: &[S]) -> S {
    a.iter().zip(b).zip(d).fold(S::zero(), |s, ((a, b), d)| s + a.clone() * b.clone() * d.clone())
}

/// What `contact_dynamics` and `impulse_dynamics` share: `J_c`, the
/// LDLᵀ of the reversed `M` (`l`, and `inv` its pivots' reciprocals),
/// `Y = L⁻¹ J_cᵀ` (one column per contact row, in the reversed order) and
/// the Delassus matrix `A = Yᵀ D⁻¹ Y = J_c M⁻¹ J_cᵀ`.
struct Factored<S> {
    jc: Vec<Vec<S>>,
    l: Vec<Vec<S>>,
    inv: Vec<S>,
    ys: Vec<Vec<S>>,
    delassus: Vec<Vec<S>>,
}

impl<S: Scalar> Factored<S> {
    fn new(mb: &MultiBody, q: &[S], jc: Vec<Vec<S>>) -> Self {
        let m = floating::reversed(&floating::mass_matrix(mb, q));
        let (l, _, inv) = ldlt(&m);
        let ys: Vec<Vec<S>> =
            jc.iter().map(|row| forward_substitute(&l, &row.iter().rev().cloned().collect::<Vec<_>>())).collect();
        let n = ys.len();
        let delassus =
            (0..n).map(|i| (0..n).map(|j| weighted_dot(&ys[i.min(j)], &ys[i.max(j)], &inv)).collect()).collect();
        Factored { jc, l, inv, ys, delassus }
    }

    /// `J_c x` for the contact row `i`.
    fn row_times(&self, i: usize, x: &[S]) -> S {
        self.jc[i].iter().zip(x).fold(S::zero(), |s, (a, b)| s + a.clone() * b.clone())
    }

    /// `M⁻¹ (r + J_cᵀ f)` in the natural order, for `y = L⁻¹ r` in the reversed one.
    fn solve_pushed(&self, y: &[S], f: &[S]) -> Vec<S> {
        let pushed: Vec<S> = (0..y.len())
            .map(|k| self.ys.iter().zip(f).fold(y[k].clone(), |s, (yi, fi)| s + yi[k].clone() * fi.clone()))
            .collect();
        let mut x = back_substitute(&self.l, &self.inv, &pushed);
        x.reverse();
        x
    }
}

/// `[[S; 3]; C]` of the `3C` contact rows.
fn per_contact<S: Scalar>(f: &[S]) -> Vec<[S; 3]> {
    f.chunks(3).map(|c| [c[0].clone(), c[1].clone(), c[2].clone()]).collect()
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
    let k = Factored::new(mb, q, jc);
    let b = super::root::bias(mb, q, v);
    // Everything over NV in the reversed order of `M`.
    let rhs: Vec<S> =
        (0..nv).rev().map(|j| if j < 6 { -b[j].clone() } else { tau[j - 6].clone() - b[j].clone() }).collect();
    let y = forward_substitute(&k.l, &rhs);
    let kd = S::from_f64(mb.contact_damping);
    let gap: Vec<S> = (0..k.ys.len())
        .map(|i| {
            let stab = if mb.contact_damping == 0.0 { S::zero() } else { kd.clone() * k.row_times(i, v) };
            -(weighted_dot(&k.ys[i], &y, &k.inv) + drift[i].clone() + stab)
        })
        .collect();
    let f = super::ldlt_solve(&k.delassus, &gap);
    (k.solve_pushed(&y, &f), per_contact(&f))
}

/// `impulse_dynamics`: `(v⁺, Λ)`, the velocity just after the contacts
/// close in a perfectly inelastic impact (a landing: restitution 0, as
/// Pinocchio's `impulseDynamics(model, data, q, v, J_c, 0)`) and each
/// contact's impulse on the robot (world axes, N·s). They solve the impact
/// equations (Featherstone 2008, §11.2, eqs. 11.7–11.8):
///
/// - `M (v⁺ − v) = J_cᵀ Λ`;
/// - `J_c v⁺ = 0`,
///
/// by the same factorisation as [`contact_dynamics`]: `A Λ = −J_c v`, `v⁺ =
/// v + M⁻¹ J_cᵀ Λ`. Nothing for a robot without contacts ([`sizes`]).
pub fn impulse_dynamics<S: Scalar>(mb: &MultiBody, q: &[S], v: &[S]) -> (Vec<S>, Vec<[S; 3]>) {
    if mb.contacts.is_empty() {
        return (Vec::new(), Vec::new());
    }
    let (jc, _) = contact_jacobian(mb, q, v);
    let k = Factored::new(mb, q, jc);
    let gap: Vec<S> = (0..k.ys.len()).map(|i| -k.row_times(i, v)).collect();
    let impulses = super::ldlt_solve(&k.delassus, &gap);
    let zero = vec![S::zero(); mb.nv()];
    let dv = k.solve_pushed(&zero, &impulses);
    let after = v.iter().zip(dv).map(|(a, d)| a.clone() + d).collect();
    (after, per_contact(&impulses))
}

/// [`impulse_dynamics`]' `v⁺` then the impulses, flat: the table's outputs.
pub fn impulse_outputs<S: Scalar>(mb: &MultiBody, q: &[S], v: &[S]) -> Vec<S> {
    let (after, impulses) = impulse_dynamics(mb, q, v);
    after.into_iter().chain(impulses.into_iter().flatten()).collect()
}

/// [`contact_dynamics`]' `v̇` then the forces, flat: the table's outputs.
pub fn outputs<S: Scalar>(mb: &MultiBody, q: &[S], v: &[S], tau: &[S]) -> Vec<S> {
    let (vd, f) = contact_dynamics(mb, q, v, tau);
    vd.into_iter().chain(f.into_iter().flatten()).collect()
}
