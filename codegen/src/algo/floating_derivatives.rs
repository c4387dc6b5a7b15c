//! The derivatives of a floating base's dynamics and kinematics, with
//! respect to `q` in the tangent space (Pinocchio's
//! `computeRNEADerivatives`, `computeABADerivatives`,
//! `getFrameJacobianTimeVariation`; conventions of [`super::floating`]).
//!
//! A derivative with respect to `q` is taken along the tangent map of
//! the configuration, [`tangent_directions`]: column `j` of `∂f/∂q` is
//! `d/dε f(integrate(q, ε e_j, 1))` at `ε = 0`, `NV` columns, the base's
//! six in base axes (`∂/∂q` of the twist `[v; ω]`'s directions). A time
//! derivative along the motion is the derivative along
//! [`tangent_vector`]`(q, v)`. Both are the forward-mode derivatives of
//! [`Differentiable`]: exact, branch-free, the same code over `f64`
//! (dual numbers, the reference) and over symbols (the generated code).

use super::floating::{self, base_rotation, reversed, tangent_directions, tangent_vector};
use super::Matrix;
use super::{body_poses, frames, ldlt, ldlt_substitute, local_transforms, BodyMotion};
use crate::differentiate::{lift, Differentiable};
use crate::math::Vec3;
use crate::multibody::MultiBody;
use crate::scalar::Scalar;

/// `(τ, ∂τ/∂q, ∂τ/∂v)` of [`floating::rnea`] (`[T; NV]`, `[[T; NV]; NV]`
/// twice; row i, column j: `∂τ_i/∂x_j`): `∂τ/∂q` in the tangent space
/// ([`tangent_directions`]; its base columns are those of the base
/// orientation only, as `τ` does not depend on the base position, N·m/rad
/// and N/rad in the angular ones), `∂τ/∂v` (N·s/m, N·m·s/rad). `∂τ/∂v̇` is
/// the mass matrix. Pinocchio's `computeRNEADerivatives`.
///
/// The recursion reads the base orientation and the base's linear velocity
/// `v_b` only through the classical acceleration of the base origin,
/// `v̇₀ = a_b + ω × v_b − R(q)ᵀ g` ([`floating::rnea`]), so by the chain rule
/// their six columns are `P · ∂v̇₀/∂x` with `P = ∂τ/∂v̇₀ = ∂τ/∂a_b`
/// (`NV × 3`, three forward-mode directions): `∂τ/∂v_b = P [ω]×` and
/// `∂τ/∂θ_k = −P ∂(R(q)ᵀ g)/∂θ_k` (exact for any quaternion, as
/// `base_rotation` is written). Forward mode along `v_b` and `θ` itself
/// carries six directions through every body; `P` is three, and the two
/// products with 3 × 3 matrices cost 18 · 3 · 5 operations or fewer: on
/// Solo12 `torques_derivatives` 8,973 → 8,605 operations (the three base
/// angular columns, which go through every `ω_i`, stay the dearest: 3,610).
/// The joints' and the base's angular columns are forward-mode derivatives
/// of the recursion.
pub fn torques_derivatives<S: Differentiable>(
    mb: &MultiBody,
    q: &[S],
    v: &[S],
    a: &[S],
) -> (Vec<S>, Matrix<S>, Matrix<S>) {
    let nv = mb.nv();
    let (q_t, v_t) = (lift(q), lift(v));
    let (tau, p) = S::jacobian_along(|x| floating::rnea(mb, &q_t, &v_t, x), a, &unit_vectors(0..3, nv));
    let (_, dq_joints, dv_angular) = forward_mode_columns(mb, q, v, a);
    let (orientation, linear_velocity) = base_acceleration_partials(mb, q, v);
    // P times a 3 × 3 matrix.
    let times = |m: &[[S; 3]; 3], i: usize, k: usize| -> S {
        (1..3).fold(p[i][0].clone() * m[0][k].clone(), |acc, j| acc + p[i][j].clone() * m[j][k].clone())
    };
    let dq = (0..nv)
        .map(|i| {
            let base = (0..3).map(|_| S::zero()).chain((0..3).map(|k| times(&orientation, i, k)));
            base.chain(dq_joints[i].iter().cloned()).collect()
        })
        .collect();
    let dv = (0..nv)
        .map(|i| (0..3).map(|k| times(&linear_velocity, i, k)).chain(dv_angular[i].iter().cloned()).collect())
        .collect();
    (tau, dq, dv)
}

/// The unit vectors `e_k` of length `len`, one for each `k` of `range`.
fn unit_vectors<S: Scalar>(range: std::ops::Range<usize>, len: usize) -> Vec<Vec<S>> {
    range.map(|k| (0..len).map(|i| S::from_f64(f64::from(u8::from(i == k)))).collect()).collect()
}

/// `τ` of [`floating::rnea`] and the columns of its derivatives that are
/// taken by forward mode: `∂τ/∂q` along the joints' tangent directions
/// (`NV × N`) and `∂τ/∂v` along the base's angular and the joints' rates
/// (`NV × (NV − 3)`). The other six come from [`base_acceleration_partials`].
fn forward_mode_columns<S: Differentiable>(
    mb: &MultiBody,
    q: &[S],
    v: &[S],
    a: &[S],
) -> (Vec<S>, Matrix<S>, Matrix<S>) {
    let (q_t, v_t, a_t) = (lift(q), lift(v), lift(a));
    let (tau, dq_joints) = S::jacobian_along(|x| floating::rnea(mb, x, &v_t, &a_t), q, &tangent_directions(q)[6..]);
    let (_, dv_angular) =
        S::jacobian_along(|x| floating::rnea(mb, &q_t, x, &a_t), v, &unit_vectors(3..mb.nv(), mb.nv()));
    (tau, dq_joints, dv_angular)
}

/// `∂v̇₀/∂θ` and `∂v̇₀/∂v_b` (3 × 3, a column per direction) of the base
/// origin's classical acceleration `v̇₀ = a_b + ω × v_b − R(q)ᵀ g`, the one
/// place [`floating::rnea`] reads the base orientation and linear
/// velocity: `−∂(R(q)ᵀ g)/∂θ_k` along the tangent directions (m/s² per
/// rad), and `[ω]×` (1/s).
fn base_acceleration_partials<S: Differentiable>(mb: &MultiBody, q: &[S], v: &[S]) -> ([[S; 3]; 3], [[S; 3]; 3]) {
    let gravity = |x: &[S::Tangent]| base_rotation(x).tr_mul_vec(&Vec3::constant(mb.gravity)).0.to_vec();
    let (_, dg) = S::jacobian_along(gravity, q, &tangent_directions(q)[3..6]);
    let orientation = std::array::from_fn(|j| std::array::from_fn(|k| -dg[j][k].clone()));
    let [wx, wy, wz] = [3, 4, 5].map(|i| v[i].clone());
    let zero = S::zero;
    let cross = [[zero(), -wz.clone(), wy.clone()], [wz, zero(), -wx.clone()], [-wy, wx, zero()]];
    (orientation, cross)
}

/// `(v̇, ∂v̇/∂q, ∂v̇/∂v, ∂v̇/∂τ)` of [`floating::forward_dynamics`]
/// (`[T; NV]`, `[[T; NV]; NV]` twice, `[[T; NU]; NV]`): by Carpentier &
/// Mansard's identity (RSS 2018) at the computed `v̇`, differentiating
/// `[0; τ] = ID(q, v, v̇)`: `∂v̇/∂q = −M⁻¹ ∂ID/∂q` (tangent space, as
/// [`torques_derivatives`]), `∂v̇/∂v = −M⁻¹ ∂ID/∂v`, and `∂v̇/∂τ` the
/// joints' `NU` columns of `M⁻¹` (the base is not actuated; Pinocchio's
/// `computeABADerivatives` returns all `NV` columns of `M⁻¹`). Each
/// column is one solve with the LDLᵀ of the reversed `M` of
/// [`floating::forward_dynamics`] (no fill-in on a tree), not a product
/// with a dense `M⁻¹`, except the six that need none: the base
/// orientation's and linear velocity's columns of `∂ID` are
/// `P ∂v̇₀/∂x` with `P = ∂ID/∂a_b = M[:, 0..3]` ([`torques_derivatives`]),
/// so theirs of `∂v̇` are `−M⁻¹ M[:, 0..3] ∂v̇₀/∂x`: `−∂v̇₀/∂x` in the three
/// rows of `a_b` and zero below (the orientation only turns gravity, the
/// linear velocity only enters through `ω × v_b`). On Solo12 that is six
/// solves fewer. `∂v̇/∂τ`'s joint block is exactly symmetric (half of it
/// mirrored).
pub fn forward_dynamics_derivatives<S: Differentiable>(
    mb: &MultiBody,
    q: &[S],
    v: &[S],
    tau: &[S],
) -> (Vec<S>, Matrix<S>, Matrix<S>, Matrix<S>) {
    let vd = floating::forward_dynamics(mb, q, v, tau);
    let (_, dq_joints, dv_angular) = forward_mode_columns(mb, q, v, &vd);
    let (l, _, inv) = ldlt(&reversed(&floating::mass_matrix(mb, q)));
    // M⁻¹ r, in the reversed order of the factors.
    let solve = |mut r: Vec<S>| {
        r.reverse();
        let mut x = ldlt_substitute(&l, &inv, &r);
        x.reverse();
        x
    };
    let nv = mb.nv();
    // −∂v̇₀/∂x in the rows of a_b: a column of ∂v̇ without a solve.
    let in_base_rows = |m: &[[S; 3]; 3], k: usize| -> Vec<S> {
        (0..nv).map(|i| if i < 3 { -m[i][k].clone() } else { S::zero() }).collect()
    };
    let (orientation, linear_velocity) = base_acceleration_partials(mb, q, v);
    let minus_solved = |m: &Matrix<S>, j: usize| solve(m.iter().map(|row| -row[j].clone()).collect());
    let dq_columns: Vec<Vec<S>> = (0..nv)
        .map(|j| match j {
            0..3 => vec![S::zero(); nv],
            3..6 => in_base_rows(&orientation, j - 3),
            _ => minus_solved(&dq_joints, j - 6),
        })
        .collect();
    let dv_columns: Vec<Vec<S>> = (0..nv)
        .map(|j| if j < 3 { in_base_rows(&linear_velocity, j) } else { minus_solved(&dv_angular, j - 3) })
        .collect();
    // M⁻¹'s joint columns. In the joints' rows only the upper part of each
    // is read (rows up to its joint: in the reversed order the back
    // substitution reaches them first), the rest mirrored, so the block is
    // exactly symmetric and the other half of those back substitutions is
    // never computed.
    let first = nv - mb.nu();
    let solved: Vec<Vec<S>> = unit_vectors(first..nv, nv).into_iter().map(solve).collect();
    let entry = |i: usize, k: usize| {
        if i < first || i <= k {
            solved[k - first][i].clone()
        } else {
            solved[i - first][k].clone()
        }
    };
    let dtau: Vec<Vec<S>> = (first..nv).map(|k| (0..nv).map(|i| entry(i, k)).collect()).collect();
    (vd, rows_of(&dq_columns, nv), rows_of(&dv_columns, nv), rows_of(&dtau, nv))
}

/// The matrix whose columns are `columns` (each of `rows` values).
fn rows_of<S: Scalar>(columns: &[Vec<S>], rows: usize) -> Matrix<S> {
    (0..rows).map(|i| columns.iter().map(|c| c[i].clone()).collect()).collect()
}

/// `J̇(q, v)`: the time derivative of the floating [`floating::jacobian`]
/// (`6 × NV`, rows `[v; ω]` of the tip origin in world axes) along the
/// motion, `d/dε J(integrate(q, ε v, 1))` at `ε = 0`, so that the tip's
/// classical acceleration is `J v̇ + J̇ v` (m/s², rad/s²). Pinocchio's
/// `getFrameJacobianTimeVariation` in `LOCAL_WORLD_ALIGNED`.
pub fn jacobian_dot<S: Differentiable>(mb: &MultiBody, q: &[S], v: &[S]) -> [Vec<S>; 6] {
    let nv = mb.nv();
    let (_, d) = S::jvp(|x| floating::jacobian(mb, x).concat(), q, &tangent_vector(q, v));
    std::array::from_fn(|r| d[r * nv..(r + 1) * nv].to_vec())
}

/// `J̇ v`: the tip's classical acceleration at `v̇ = 0` without gravity,
/// world axes, `[p̈; ω̇]` of the tip origin (m/s², rad/s²), Pinocchio's
/// `getFrameClassicalAcceleration` in `LOCAL_WORLD_ALIGNED` at `a = 0`.
/// From the forward pass whose root is the base at zero spatial
/// acceleration (its origin's classical acceleration `ω × v`), as
/// [`super::jacobian_dot_qd`] for a fixed base, turned into the world by
/// `R(q)`.
pub fn jacobian_dot_qd<S: Scalar>(mb: &MultiBody, q: &[S], v: &[S]) -> [S; 6] {
    let qj = &q[7..];
    let x = local_transforms(mb, qj);
    let vec3 = |s: &[S]| Vec3([s[0].clone(), s[1].clone(), s[2].clone()]);
    let (lin, ang) = (vec3(&v[..3]), vec3(&v[3..6]));
    let vd = ang.cross(&lin);
    let root = BodyMotion { w: ang, wd: Vec3::zero(), v: lin, vd, vc: Vec3::zero(), vcd: Vec3::zero() };
    let motion = super::forward_pass_from(mb, &x, &v[6..], &vec![S::zero(); mb.dof()], &root);
    let (body, frame) = mb.tip;
    let linear = frames::point_acceleration(&motion[body], frame.trans);
    let in_base = frames::in_base_axes(&motion[body], &linear, &body_poses(mb, qj)[body].rot);
    let r = base_rotation(q);
    let (lin, ang) = (r.mul_vec(&vec3(&in_base[..3])), r.mul_vec(&vec3(&in_base[3..])));
    std::array::from_fn(|k| if k < 3 { lin.0[k].clone() } else { ang.0[k - 3].clone() })
}
