//! The configuration manifold of a floating base, SE(3) × ℝᴺ: Pinocchio's
//! `integrate` and `difference` for `JointModelFreeFlyer` (conventions of
//! [`super::floating`]), branch-free.
//!
//! With `θ = |ω|` and the half angle `h = θ/2`,
//!
//! - `exp(ω)` is the quaternion `[ω sin h / θ, cos h]`, and the SE(3)
//!   exponential of the twist `(ν, ω)` has the rotation `exp(ω)` and the
//!   translation `V(ω) ν`, `V = I + (1 − cos θ)/θ² [ω]× + (θ − sin θ)/θ³ [ω]×²`
//!   (`1 − cos θ = 2 sin² h`, so no cancellation);
//! - its inverse, the logarithm, takes the quaternion `δ` (sign chosen so
//!   that `δ_w ≥ 0`, `θ ∈ [0, π]`) to `ω = 2 atan2(|δ_u|, δ_w) δ_u / |δ_u|`
//!   and the translation `p` to `ν = V⁻¹ p = p − ½ ω × p + c ω × (ω × p)`,
//!   `c = (1 − h cot h)/θ²` (Murray, Li & Sastry 1994, §2.4; Pinocchio's
//!   `exp6`/`log6`).
//!
//! Each division by `θ` or `|δ_u|` is by `θ + 1 − sign θ`, which is `θ`
//! for `θ > 0` and 1 at `θ = 0`, where what it divides multiplies a zero
//! vector: exact at zero, no branch, no series.

use super::floating::base_rotation;
use crate::math::Vec3;
use crate::scalar::Scalar;

fn vec3<S: Scalar>(v: &[S]) -> Vec3<S> {
    Vec3([v[0].clone(), v[1].clone(), v[2].clone()])
}

/// `x` where it is positive, 1 at zero (`x ≥ 0`): a divisor that is safe
/// where the quotient multiplies a zero vector. `x + (1 − sign x)`, not
/// `(x + 1) − sign x`, which rounds a positive `x` below 1e-16 to 0.
fn nonzero<S: Scalar>(x: &S) -> S {
    x.clone() + (S::one() - x.sign())
}

/// The Hamilton product `a ⊗ b` of quaternions `[x, y, z, w]` (Eigen's).
fn quat_mul<S: Scalar>(a: &[S; 4], b: &[S; 4]) -> [S; 4] {
    let (ua, ub) = (vec3(a), vec3(b));
    let (wa, wb) = (&a[3], &b[3]);
    let u = ub.scale(wa).add(&ua.scale(wb)).add(&ua.cross(&ub));
    let [x, y, z] = u.0;
    [x, y, z, wa.clone() * wb.clone() - ua.dot(&ub)]
}

/// `q ⊕ v dt`, Pinocchio's `integrate(model, q, v·dt)`: the base pose
/// composed on the right with the SE(3) exponential of the base twist
/// times `dt` (`M₁ = M₀ · exp(v_b dt)`, so the twist is in base axes), the
/// joints `q_j + q̇_j dt`. The quaternion is `q₀ ⊗ exp(ω dt)`, of the norm
/// of `q₀` (unit in, unit out to rounding; Pinocchio renormalises to first
/// order, a difference of rounding for a unit `q₀`). Returns `NQ` values.
pub fn integrate<S: Scalar>(q: &[S], v: &[S], dt: &S) -> Vec<S> {
    let nu = vec3(&v[..3]).scale(dt);
    let w = vec3(&v[3..6]).scale(dt);
    let theta = w.dot(&w).sqrt();
    let safe = nonzero(&theta);
    let half = theta.clone() * S::from_f64(0.5);
    let (s, c) = (half.sin(), half.cos());
    let k = s.clone() / safe.clone();
    let d = w.scale(&k);
    let [dx, dy, dz] = d.0;
    let quat = quat_mul(&[q[3].clone(), q[4].clone(), q[5].clone(), q[6].clone()], &[dx, dy, dz, c.clone()]);
    let a = S::from_f64(2.0) * s.clone() * s.clone() / (safe.clone() * safe.clone());
    let b = (theta - S::from_f64(2.0) * s * c) / (safe.clone() * safe.clone() * safe);
    let wxn = w.cross(&nu);
    let t = nu.add(&wxn.scale(&a)).add(&w.cross(&wxn).scale(&b));
    let p = base_rotation(q).mul_vec(&t).add(&vec3(&q[..3]));
    let mut out: Vec<S> = p.0.into_iter().chain(quat).collect();
    out.extend(q[7..].iter().zip(&v[6..]).map(|(q, v)| q.clone() + v.clone() * dt.clone()));
    out
}

/// `q₁ ⊖ q₀`, Pinocchio's `difference(model, q0, q1)`: the SE(3) logarithm
/// of `M₀⁻¹ M₁` (the twist in the base axes of `q₀` that
/// [`integrate`] over unit time takes from `q₀` to `q₁`), then the joints
/// `q₁ − q₀`. The rotation part is that of `conj(q₀) ⊗ q₁`, in `[0, π]`
/// and independent of the quaternions' norms; the translation part uses
/// `R(q₀)ᵀ`, exact for a unit `q₀`. Returns `NV` values.
pub fn difference<S: Scalar>(q0: &[S], q1: &[S]) -> Vec<S> {
    let conj = [-q0[3].clone(), -q0[4].clone(), -q0[5].clone(), q0[6].clone()];
    let delta = quat_mul(&conj, &[q1[3].clone(), q1[4].clone(), q1[5].clone(), q1[6].clone()]);
    // δ and −δ are one rotation: take the one with δ_w ≥ 0 (θ ≤ π).
    let sw = delta[3].sign();
    let flip = sw.clone() + S::one() - sw.clone() * sw;
    let u = vec3(&delta[..3]).scale(&flip);
    let dw = delta[3].clone() * flip;
    let norm = u.dot(&u).sqrt();
    let safe_norm = nonzero(&norm);
    let half = norm.atan2(&dw);
    let theta = S::from_f64(2.0) * half.clone();
    let w = u.scale(&(theta.clone() / safe_norm.clone()));
    let p = base_rotation(q0).tr_mul_vec(&vec3(&q1[..3]).sub(&vec3(&q0[..3])));
    let safe = nonzero(&theta);
    let coef = (S::one() - half * dw / safe_norm) / (safe.clone() * safe);
    let wxp = w.cross(&p);
    let nu = p.sub(&wxp.scale(&S::from_f64(0.5))).add(&w.cross(&wxp).scale(&coef));
    let mut out: Vec<S> = nu.0.into_iter().chain(w.0).collect();
    out.extend(q1[7..].iter().zip(&q0[7..]).map(|(a, b)| a.clone() - b.clone()));
    out
}

/// The tangent map of the configuration at `q`, `∂(q ⊕ δ)/∂δ` at `δ = 0`
/// (`NQ × NV`, as columns): column `k` is `d/dε integrate(q, ε e_k, 1)` at
/// `ε = 0`, what Pinocchio's derivatives with respect to `q` are taken
/// along (`NV` columns, the tangent space). The base's linear columns move
/// the position by `R(q) e_k` (the twist is in base axes), its angular
/// ones the quaternion by `½ q ⊗ [e_k, 0]`, the joints' their coordinate.
/// A derivative with respect to `q` along these columns
/// ([`crate::differentiate::Differentiable::jacobian_along`]) is the
/// derivative along `integrate` without differentiating its exponential
/// (whose branch-free form has no derivative at `ω = 0`).
pub fn tangent_directions<S: Scalar>(q: &[S]) -> Vec<Vec<S>> {
    let nv = q.len() - 1;
    (0..nv)
        .map(|k| tangent_vector(q, &(0..nv).map(|i| S::from_f64(f64::from(u8::from(i == k)))).collect::<Vec<_>>()))
        .collect()
}

/// `d/dε integrate(q, ε v, 1)` at `ε = 0` (`NQ` values), the rate of the
/// configuration of the velocity `v`: the position `R(q) v_b`, the
/// quaternion `½ q ⊗ [ω, 0]`, the joints `q̇`. Derivatives along it are
/// time derivatives along the motion ([`tangent_directions`]).
pub fn tangent_vector<S: Scalar>(q: &[S], v: &[S]) -> Vec<S> {
    let p = base_rotation(q).mul_vec(&vec3(&v[..3]));
    let half = S::from_f64(0.5);
    let w = vec3(&v[3..6]).scale(&half);
    let [wx, wy, wz] = w.0;
    let quat = quat_mul(&[q[3].clone(), q[4].clone(), q[5].clone(), q[6].clone()], &[wx, wy, wz, S::zero()]);
    p.0.into_iter().chain(quat).chain(v[6..].iter().cloned()).collect()
}
