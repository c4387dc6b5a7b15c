//! Forward dynamics by the articulated-body algorithm (Featherstone,
//! *Rigid Body Dynamics Algorithms*, 2008, Table 7.1 for a fixed base and
//! Table 9.6 for a floating one; Pinocchio's `aba`), written once over
//! [`Scalar`] for either root. Its work grows as `O(n)` in the number of
//! joints, where CRBA with an LDLᵀ of the mass matrix grows as `O(n d²)`
//! (`d` the depth of the tree): [`super::root::forward_dynamics`] traces
//! both and keeps the cheaper (docs/floating-base.md, "Scaling").
//!
//! Every quantity of body `i` is spatial, in body frame `i` about its
//! origin, motion `(ω, v)` and force `(n, f)`: `v_i` the twist, `c_i = v_i
//! × S_i q̇_i` the velocity-product acceleration, `I^A_i` the
//! articulated-body inertia and `p^A_i` its bias force. With
//! `X_i = origin_i · X_J(q_i)` (body `i` in its parent's frame):
//!
//! 1. outwards, `v_i = X_i⁻¹ v_λ + S_i q̇_i`, `I^A_i = I_i`, `p^A_i = v_i ×* I_i v_i`;
//! 2. inwards, `U_i = I^A_i S_i`, `D_i = S_iᵀ U_i + I_a`, `u_i = τ_i − F_v q̇_i − F_c sign(q̇_i) − S_iᵀ p^A_i`,
//!    and onto the parent `I^A_λ += X_i* (I^A_i − U_i U_iᵀ / D_i) X_i⁻¹`,
//!    `p^A_λ += X_i* (p^A_i + I^a_i c_i + U_i u_i / D_i)`;
//! 3. outwards, `a'_i = X_i⁻¹ a_λ + c_i`, `q̈_i = (u_i − U_iᵀ a'_i) / D_i`, `a_i = a'_i + S_i q̈_i`.
//!
//! Gravity enters as the base acceleration `a_0 = (0, −g)` for a fixed base.
//! A floating base is body 0 with its own `I^A_0`, `p^A_0`: pass 2 ends at
//! it, and its acceleration relative to free fall is `a'_0 = −(I^A_0)⁻¹
//! p^A_0` (a 6 × 6 LDLᵀ solve), from which pass 3 starts; the base's
//! spatial acceleration is `a'_0 + (0, Rᵀ g)`.

use super::floating::{base_rotation, grouped_with_base};
use super::{constant_inertia, grouped_inertias, joint_motion, ldlt_solve, local_transforms, minus_gravity};
use crate::inertia::SpatialInertia;
use crate::math::{Mat3, Pose, Sym3, Vec3};
use crate::multibody::MultiBody;
use crate::scalar::Scalar;

/// A spatial vector `(angular, linear)`: a twist `(ω, v)` or a wrench `(n, f)`.
type Spatial<S> = (Vec3<S>, Vec3<S>);

/// An articulated-body inertia (Featherstone §7.2), symmetric 6 × 6 in
/// blocks: the wrench of the twist `(ω, v)` is `(A ω + B v, Bᵀ ω + C v)`,
/// about the body origin in body axes (kg·m², kg·m, kg).
#[derive(Clone, Debug)]
struct Articulated<S> {
    a: Sym3<S>,
    b: Mat3<S>,
    c: Sym3<S>,
}

/// `[h]×`, the matrix of `h × ·`.
fn cross_matrix<S: Scalar>(h: &Vec3<S>) -> Mat3<S> {
    let [x, y, z] = h.0.clone();
    Mat3([[S::zero(), -z.clone(), y.clone()], [z, S::zero(), -x.clone()], [-y, x, S::zero()]])
}

fn sym_full<S: Scalar>(s: &Sym3<S>) -> Mat3<S> {
    let e = &s.0;
    Mat3([
        [e[0].clone(), e[1].clone(), e[2].clone()],
        [e[1].clone(), e[3].clone(), e[4].clone()],
        [e[2].clone(), e[4].clone(), e[5].clone()],
    ])
}

fn sub3<S: Scalar>(a: &Mat3<S>, b: &Mat3<S>) -> Mat3<S> {
    Mat3(std::array::from_fn(|i| std::array::from_fn(|j| a.0[i][j].clone() - b.0[i][j].clone())))
}

fn add3<S: Scalar>(a: &Mat3<S>, b: &Mat3<S>) -> Mat3<S> {
    Mat3(std::array::from_fn(|i| std::array::from_fn(|j| a.0[i][j].clone() + b.0[i][j].clone())))
}

impl<S: Scalar> Articulated<S> {
    /// A rigid body's inertia: `A = I_o`, `B = [h]×`, `C = m E`.
    fn rigid(i: &SpatialInertia<S>) -> Self {
        let (m, z) = (i.mass.clone(), S::zero());
        Articulated {
            a: i.inertia.clone(),
            b: cross_matrix(&i.first_moment),
            c: Sym3([m.clone(), z.clone(), z.clone(), m.clone(), z, m]),
        }
    }

    /// The wrench `I (ω, v)`.
    fn apply(&self, (w, v): &Spatial<S>) -> Spatial<S> {
        let n = self.a.mul_vec(w).add(&self.b.mul_vec(v));
        let f = self.b.tr_mul_vec(w).add(&self.c.mul_vec(v));
        (n, f)
    }

    fn add(&self, o: &Self) -> Self {
        Articulated { a: self.a.add(&o.a), b: add3(&self.b, &o.b), c: self.c.add(&o.c) }
    }

    /// `I − U Uᵀ / D` for `U = (u_n, u_f)` and `inv = 1/D`.
    fn minus_outer(&self, (un, uf): &Spatial<S>, inv: &S) -> Self {
        let (sn, sf) = (un.scale(inv), uf.scale(inv));
        let outer = |x: &Vec3<S>, y: &Vec3<S>| {
            Mat3(std::array::from_fn(|i| std::array::from_fn(|j| x.0[i].clone() * y.0[j].clone())))
        };
        let sym_outer = |x: &Vec3<S>, y: &Vec3<S>| {
            let e = |i: usize, j: usize| x.0[i].clone() * y.0[j].clone();
            Sym3([e(0, 0), e(0, 1), e(0, 2), e(1, 1), e(1, 2), e(2, 2)])
        };
        let minus = |s: &Sym3<S>, t: Sym3<S>| Sym3(std::array::from_fn(|k| s.0[k].clone() - t.0[k].clone()));
        Articulated {
            a: minus(&self.a, sym_outer(&sn, un)),
            b: sub3(&self.b, &outer(&sn, uf)),
            c: minus(&self.c, sym_outer(&sf, uf)),
        }
    }

    /// The same inertia about the parent's origin in parent axes, for the
    /// child frame at `x = (R, p)` (`X* I X⁻¹`): with `A', B', C'` the
    /// blocks turned by `R` (`R A Rᵀ`, …) and `P = [p]×`,
    /// `A_p = A' − B' P + P B'ᵀ − P C' P`, `B_p = B' + P C'`, `C_p = C'`.
    fn to_parent(&self, x: &Pose<S>) -> Self {
        let r = &x.rot;
        let (a, c) = (self.a.rotate(r), self.c.rotate(r));
        let b = r.mul(&self.b).mul(&r.transpose());
        let p = cross_matrix(&x.trans);
        let pc = p.mul(&sym_full(&c));
        let bp = b.mul(&p);
        // P B'ᵀ = −(B' P)ᵀ, so A_p = A' − (B'P + (B'P)ᵀ) − (P C') P, entry by entry.
        let pcp = pc.mul(&p);
        let twist = add3(&bp, &bp.transpose());
        let a = Sym3(std::array::from_fn(|k| {
            let (i, j) = [(0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2)][k];
            a.0[k].clone() - twist.0[i][j].clone() - pcp.0[i][j].clone()
        }));
        Articulated { a, b: add3(&b, &pc), c }
    }
}

impl<S: Scalar> Articulated<S> {
    /// The inertia in body `b`'s joint frame (`X_J* I X_J⁻¹`): a turn about
    /// a coordinate axis by [`Sym3::rotate_about`] for the symmetric blocks,
    /// any other motion by [`Articulated::to_parent`].
    fn to_joint_frame(&self, b: &crate::multibody::Body, q: &S) -> Self {
        let motion = joint_motion(b, q);
        match (b.joint, b.joint.coordinate_axis()) {
            (crate::joint::JointModel::Revolute { .. }, Some((k, sign))) => {
                let angle = super::joint_variable(b, q);
                let (s, c) = (S::from_f64(sign) * angle.sin(), angle.cos());
                let r = &motion.rot;
                Articulated {
                    a: self.a.rotate_about(k, &s, &c),
                    b: r.mul(&self.b).mul(&r.transpose()),
                    c: self.c.rotate_about(k, &s, &c),
                }
            }
            _ => self.to_parent(&motion),
        }
    }
}

/// A twist `(ω, v)` of the parent frame, seen in the child frame at
/// `x = (R, p)`: `(Rᵀ ω, Rᵀ (v + ω × p))` (the same for accelerations).
fn motion_to_child<S: Scalar>(x: &Pose<S>, (w, v): &Spatial<S>) -> Spatial<S> {
    (x.rot.tr_mul_vec(w), x.rot.tr_mul_vec(&v.add(&w.cross(&x.trans))))
}

/// The spatial motion cross product `(ω, v) × (ω₂, v₂) = (ω × ω₂, ω × v₂ + v × ω₂)`.
fn cross_motion<S: Scalar>((w, v): &Spatial<S>, (w2, v2): &Spatial<S>) -> Spatial<S> {
    (w.cross(w2), w.cross(v2).add(&v.cross(w2)))
}

/// The spatial force cross product `(ω, v) ×* (n, f) = (ω × n + v × f, ω × f)`.
fn cross_force<S: Scalar>((w, v): &Spatial<S>, (n, f): &Spatial<S>) -> Spatial<S> {
    (w.cross(n).add(&v.cross(f)), w.cross(f))
}

fn add6<S: Scalar>(x: &Spatial<S>, y: &Spatial<S>) -> Spatial<S> {
    (x.0.add(&y.0), x.1.add(&y.1))
}

/// One body's share of the recursion, kept from pass 2 for pass 3.
struct Pass2<S> {
    u_vec: Spatial<S>,
    inv_d: S,
    u: S,
    c: Spatial<S>,
}

/// The articulated-body algorithm over the joints hanging from a base of
/// twist `base_v` (zero for a fixed base): passes 1 and 2 into the base's
/// `(I^A_0, p^A_0)` (`base_inertia` the base's own rigid inertia, none for
/// a fixed base), then pass 3 from the base acceleration that `base_acc`
/// makes of them. Returns the base acceleration and `q̈`.
fn articulated<S: Scalar>(
    mb: &MultiBody,
    inertias: &[SpatialInertia<S>],
    base: (Spatial<S>, Option<SpatialInertia<S>>),
    q: &[S],
    qd: &[S],
    tau: &[S],
    base_acc: impl FnOnce(Option<Articulated<S>>, Spatial<S>) -> Spatial<S>,
) -> (Spatial<S>, Vec<S>) {
    let n = mb.dof();
    let (base_v, base_inertia) = base;
    let x = local_transforms(mb, q);
    // Pass 1: twists, velocity-product accelerations, rigid inertias and bias forces.
    let mut twist: Vec<Spatial<S>> = Vec::with_capacity(n);
    let mut c: Vec<Spatial<S>> = Vec::with_capacity(n);
    let mut ia: Vec<Articulated<S>> = Vec::with_capacity(n);
    let mut pa: Vec<Spatial<S>> = Vec::with_capacity(n);
    for (i, b) in mb.bodies.iter().enumerate() {
        let parent = b.parent.map_or(&base_v, |p| &twist[p]);
        let s = b.joint.subspace();
        let sq: Spatial<S> = (s.angular::<S>().scale(&qd[i]), s.linear::<S>().scale(&qd[i]));
        let v = add6(&motion_to_child(&x[i], parent), &sq);
        c.push(cross_motion(&v, &sq));
        let rigid = Articulated::rigid(&inertias[i]);
        pa.push(cross_force(&v, &rigid.apply(&v)));
        ia.push(rigid);
        twist.push(v);
    }
    let mut base_ia = base_inertia.as_ref().map(Articulated::rigid);
    let mut base_pa = match &base_inertia {
        Some(i) => cross_force(&base_v, &Articulated::rigid(i).apply(&base_v)),
        None => (Vec3::zero(), Vec3::zero()),
    };
    // Pass 2, leaves first.
    let mut kept: Vec<Option<Pass2<S>>> = (0..n).map(|_| None).collect();
    for i in (0..n).rev() {
        let b = &mb.bodies[i];
        let s = b.joint.subspace();
        let u_vec = ia[i].apply(&(s.angular(), s.linear()));
        let mut d = s.project(&u_vec.0, &u_vec.1);
        if b.armature != 0.0 {
            d = d + S::from_f64(b.armature);
        }
        let inv_d = S::one() / d;
        let mut u = tau[i].clone() - s.project(&pa[i].0, &pa[i].1);
        if b.friction.viscous != 0.0 {
            u = u - S::from_f64(b.friction.viscous) * qd[i].clone();
        }
        if b.friction.coulomb != 0.0 {
            u = u - S::from_f64(b.friction.coulomb) * qd[i].sign();
        }
        let reduced = ia[i].minus_outer(&u_vec, &inv_d);
        let bias = add6(
            &add6(&pa[i], &reduced.apply(&c[i])),
            &(u_vec.0.scale(&(u.clone() * inv_d.clone())), u_vec.1.scale(&(u.clone() * inv_d.clone()))),
        );
        // To the parent in two steps: the joint's motion, then its fixed origin.
        let origin = Pose::constant(&b.origin);
        let up = reduced.to_joint_frame(b, &q[i]).to_parent(&origin);
        let (bn, bf) = x[i].wrench_to_parent(&bias.0, &bias.1);
        match b.parent {
            Some(p) => {
                ia[p] = ia[p].add(&up);
                pa[p] = add6(&pa[p], &(bn, bf));
            }
            None => {
                base_ia = Some(base_ia.map_or(up.clone(), |a| a.add(&up)));
                base_pa = add6(&base_pa, &(bn, bf));
            }
        }
        kept[i] = Some(Pass2 { u_vec, inv_d, u, c: c[i].clone() });
    }
    let a0 = base_acc(base_ia, base_pa);
    // Pass 3, root first.
    let mut acc: Vec<Spatial<S>> = Vec::with_capacity(n);
    let mut qdd: Vec<S> = Vec::with_capacity(n);
    for (i, b) in mb.bodies.iter().enumerate() {
        let k = kept[i].as_ref().expect("pass 2 visits every body");
        let parent = b.parent.map_or(&a0, |p| &acc[p]);
        let a_prime = add6(&motion_to_child(&x[i], parent), &k.c);
        let qi = (k.u.clone() - (k.u_vec.0.dot(&a_prime.0) + k.u_vec.1.dot(&a_prime.1))) * k.inv_d.clone();
        let s = b.joint.subspace();
        acc.push(add6(&a_prime, &(s.angular::<S>().scale(&qi), s.linear::<S>().scale(&qi))));
        qdd.push(qi);
    }
    (a0, qdd)
}

/// Fixed-base forward dynamics `q̈ = M⁻¹ (τ − b)` by the articulated-body
/// algorithm (rad/s², m/s²), friction and armature included; the same `q̈`
/// as [`super::forward_dynamics`].
pub fn forward_dynamics<S: Scalar>(mb: &MultiBody, q: &[S], qd: &[S], tau: &[S]) -> Vec<S> {
    let inertias: Vec<SpatialInertia<S>> = grouped_inertias(mb).iter().map(constant_inertia).collect();
    let zero: Spatial<S> = (Vec3::zero(), Vec3::zero());
    let gravity = (Vec3::zero(), minus_gravity(mb));
    articulated(mb, &inertias, (zero, None), q, qd, tau, |_, _| gravity).1
}

/// Floating-base forward dynamics by the articulated-body algorithm: `v̇`
/// with the base unactuated, `[v̇_b; ω̇_b; q̈]` (the base's spatial
/// acceleration in base axes, m/s², rad/s²), the same as
/// [`super::floating::forward_dynamics`].
pub fn floating_forward_dynamics<S: Scalar>(mb: &MultiBody, q: &[S], v: &[S], tau: &[S]) -> Vec<S> {
    let (inertias, base) = grouped_with_base(mb);
    let inertias: Vec<SpatialInertia<S>> = inertias.iter().map(constant_inertia).collect();
    let vec3 = |s: &[S]| Vec3([s[0].clone(), s[1].clone(), s[2].clone()]);
    let base_v: Spatial<S> = (vec3(&v[3..6]), vec3(&v[..3]));
    let g = base_rotation(q).tr_mul_vec(&Vec3::constant(mb.gravity));
    let ((alpha, lin), qdd) =
        articulated(mb, &inertias, (base_v, Some(constant_inertia(&base))), &q[7..], &v[6..], tau, |i0, p0| {
            let i0 = i0.expect("a floating base has its own inertia");
            // a'_0 = −(I^A_0)⁻¹ p^A_0, the 6 × 6 system in the order (ω, v).
            let rows: Vec<Vec<S>> = (0..6)
                .map(|r| {
                    (0..6)
                        .map(|col| {
                            let mut e: Spatial<S> = (Vec3::zero(), Vec3::zero());
                            let unit = |k: usize| S::from_f64(if k == col { 1.0 } else { 0.0 });
                            e.0 = Vec3([unit(0), unit(1), unit(2)]);
                            e.1 = Vec3([unit(3), unit(4), unit(5)]);
                            let (n, f) = i0.apply(&e);
                            if r < 3 {
                                n.0[r].clone()
                            } else {
                                f.0[r - 3].clone()
                            }
                        })
                        .collect()
                })
                .collect();
            let rhs: Vec<S> = p0.0 .0.iter().chain(p0.1 .0.iter()).map(|x| -x.clone()).collect();
            let a = ldlt_solve(&rows, &rhs);
            (vec3(&a[..3]), vec3(&a[3..]))
        });
    let lin = lin.add(&g);
    lin.0.into_iter().chain(alpha.0).chain(qdd).collect()
}

/// [`forward_dynamics`] or [`floating_forward_dynamics`], by the model's root.
pub fn forward_dynamics_of_either_root<S: Scalar>(mb: &MultiBody, q: &[S], v: &[S], tau: &[S]) -> Vec<S> {
    if mb.is_floating() {
        floating_forward_dynamics(mb, q, v, tau)
    } else {
        forward_dynamics(mb, q, v, tau)
    }
}
