//! The Coriolis matrix of a floating base, Pinocchio's
//! `computeCoriolisMatrix` (Echeandia & Wensing, "Numerical methods to
//! compute the Coriolis matrix and Christoffel symbols for rigid-body
//! systems", J. Comput. Nonlinear Dyn. 16(9), 2021): with `J_k` body k's
//! Jacobian (its twist `v_k = J_k v`) and `I_k` its spatial inertia, both
//! in body k's frame, and `J̇_k` the time derivative of that body-frame
//! matrix,
//!
//! `C = Σ_k J_kᵀ (I_k J̇_k + B_k J_k)`, `B_k u = ½ [v_k ×* (I_k u) + I_k (v_k × u) + u ×* (I_k v_k)]`,
//!
//! over the base body and every moving body. `B_k` is antisymmetric, so
//! `C + Cᵀ = Σ_k (J̇_kᵀ I_k J_k + J_kᵀ I_k J̇_k) = Ṁ`, and `B_k v_k = v_k ×* I_k v_k`,
//! so `C v` is the Newton–Euler bias without gravity, `b − g`. (It is
//! Echeandia & Wensing's world-frame `B = ½ [v×* I + (I v)×̄* − I v×]`
//! with the world-frame `J̇ = J̇_body + v× J` written in body axes.) The
//! body inertias are the links' own ([`crate::multibody::Body::inertia`],
//! not the grouped ones of the other recursions); friction and armature
//! add nothing (`C` is the rigid body's, as for a fixed base).
//!
//! In body axes `J_k` depends on the joints only, so `J̇_k` is its
//! derivative along the joint rates ([`Differentiable::jvp`]).

use super::Matrix;
use super::{constant_inertia, forward_pass_from, local_transforms, BodyMotion};
use crate::differentiate::Differentiable;
use crate::inertia::SpatialInertia;
use crate::math::Vec3;
use crate::multibody::{MultiBody, Root};
use crate::scalar::Scalar;

/// A twist `(ω, v)` or a wrench `(n, f)`, angular part first.
type Pair<S> = (Vec3<S>, Vec3<S>);

/// `a × b` of two twists: `(ω × ω', ω × v' + v × ω')`.
fn cross<S: Scalar>(a: &Pair<S>, b: &Pair<S>) -> Pair<S> {
    (a.0.cross(&b.0), a.0.cross(&b.1).add(&a.1.cross(&b.0)))
}

/// `a ×* f` of a twist and a wrench: `(ω × n + v × f, ω × f)`.
fn cross_star<S: Scalar>(a: &Pair<S>, f: &Pair<S>) -> Pair<S> {
    (a.0.cross(&f.0).add(&a.1.cross(&f.1)), a.0.cross(&f.1))
}

fn add<S: Scalar>(a: &Pair<S>, b: &Pair<S>) -> Pair<S> {
    (a.0.add(&b.0), a.1.add(&b.1))
}

/// `I u` of a twist: the wrench `(n, f)`.
fn apply<S: Scalar>(i: &SpatialInertia<S>, u: &Pair<S>) -> Pair<S> {
    i.apply(&u.0, &u.1)
}

fn dot<S: Scalar>(a: &Pair<S>, b: &Pair<S>) -> S {
    a.0.dot(&b.0) + a.1.dot(&b.1)
}

/// The body-frame Jacobians of the moving bodies, flat: for body k and
/// column c (of `NV`), the twist `(ω, v)` of body k in its frame at the
/// unit velocity `e_c`, at `6 (k NV + c)`. Only the joints `q_j` are read.
fn body_jacobians<S: Scalar>(mb: &MultiBody, qj: &[S]) -> Vec<S> {
    let (n, nv) = (mb.dof(), mb.nv());
    let x = local_transforms(mb, qj);
    let zeros = vec![S::zero(); n];
    let columns: Vec<Vec<BodyMotion<S>>> = (0..nv)
        .map(|c| {
            let unit = |k: usize| Vec3::constant(std::array::from_fn(|i| if c == k + i { 1.0 } else { 0.0 }));
            let (v, w) = (unit(0), unit(3));
            let root = BodyMotion { w, wd: Vec3::zero(), v, vd: Vec3::zero(), vc: Vec3::zero(), vcd: Vec3::zero() };
            let rates: Vec<S> = (0..n).map(|j| S::from_f64(f64::from(u8::from(c == 6 + j)))).collect();
            forward_pass_from(mb, &x, &rates, &zeros, &root)
        })
        .collect();
    let mut out = Vec::with_capacity(6 * n * nv);
    for k in 0..n {
        for column in &columns {
            out.extend(column[k].w.0.iter().chain(&column[k].v.0).cloned());
        }
    }
    out
}

/// Column c of body k's flat Jacobian (of [`body_jacobians`]) as a twist.
fn twist<S: Scalar>(flat: &[S], nv: usize, k: usize, c: usize) -> Pair<S> {
    let at = 6 * (k * nv + c);
    let v = |i: usize| Vec3([flat[i].clone(), flat[i + 1].clone(), flat[i + 2].clone()]);
    (v(at), v(at + 3))
}

/// `C(q, v)` of a floating base (`NV × NV`; N·s/m, N·m·s/rad and across),
/// in the order of `v`: `C v = b − g` without friction, `Ṁ − 2C` skew
/// (see the module documentation).
pub fn coriolis_matrix<S: Differentiable>(mb: &MultiBody, q: &[S], v: &[S]) -> Matrix<S> {
    let nv = mb.nv();
    let qj = &q[7..];
    let (jac, jac_dot) = S::jvp(|x| body_jacobians(mb, x), qj, &v[6..]);
    let mut c = vec![vec![S::zero(); nv]; nv];
    // The base body: J = I, J̇ = 0, v_0 the base twist.
    let base = match &mb.root {
        Root::Free { link } => link.spatial_inertia(),
        Root::Fixed => crate::inertia::Link::default().spatial_inertia(),
    };
    let unit = |c: usize| -> Pair<S> {
        let e = |k: usize| Vec3::constant(std::array::from_fn(|i| if c == k + i { 1.0 } else { 0.0 }));
        (e(3), e(0))
    };
    let vec3 = |s: &[S]| Vec3([s[0].clone(), s[1].clone(), s[2].clone()]);
    let v0 = (vec3(&v[3..6]), vec3(&v[..3]));
    let bodies = std::iter::once((constant_inertia(&base), (0..6).collect::<Vec<usize>>(), None)).chain(
        mb.bodies.iter().enumerate().map(|(k, b)| {
            let support: Vec<usize> = (0..6).chain(mb.path_to(k).into_iter().map(|j| 6 + j)).collect();
            (constant_inertia(&b.inertia), support, Some(k))
        }),
    );
    for (inertia, support, body) in bodies {
        let (j, jd): (Vec<Pair<S>>, Vec<Pair<S>>) = match body {
            None => support.iter().map(|c| (unit(*c), (Vec3::zero(), Vec3::zero()))).unzip(),
            Some(k) => support.iter().map(|c| (twist(&jac, nv, k, *c), twist(&jac_dot, nv, k, *c))).unzip(),
        };
        let vk = match body {
            None => v0.clone(),
            Some(_) => support.iter().zip(&j).fold((Vec3::zero(), Vec3::zero()), |acc, (c, col)| {
                add(&acc, &(col.0.scale(&v[*c]), col.1.scale(&v[*c])))
            }),
        };
        let ivk = apply(&inertia, &vk);
        let half = S::from_f64(0.5);
        let columns: Vec<Pair<S>> = j
            .iter()
            .zip(&jd)
            .map(|(u, ud)| {
                let b = add(
                    &add(&cross_star(&vk, &apply(&inertia, u)), &apply(&inertia, &cross(&vk, u))),
                    &cross_star(u, &ivk),
                );
                add(&apply(&inertia, ud), &(b.0.scale(&half), b.1.scale(&half)))
            })
            .collect();
        for (a, row) in support.iter().zip(&j) {
            for (b, col) in support.iter().zip(&columns) {
                c[*a][*b] = c[*a][*b].clone() + dot(row, col);
            }
        }
    }
    c
}
