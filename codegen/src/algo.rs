//! The kinematics and dynamics recursions, each written once over
//! [`Scalar`]. Over `f64` this module *is* the recursive reference
//! implementation; over [`crate::sym::Sym`] it traces the expression graph
//! that becomes the generated code.
//!
//! Notation follows the paper (Sheng et al., eqs. 3–11) and Featherstone's
//! *Rigid Body Dynamics Algorithms* (2008). Every quantity of body `i` is
//! expressed in body frame `i` (the joint frame after the joint's motion,
//! Craig's frame i for a D-H arm). `R_i` rotates body-`i` coordinates into
//! the parent's, `p_i` is body `i`'s origin in the parent frame, `a_i` the
//! joint axis (the paper's `k_i`; `(0, 0, 1)` for D-H). Units: SI (m, kg,
//! s, rad, N, N·m).
//!
//! # Panics
//!
//! Every joint vector (`q`, `qd`, `qdd`, `tau`) must have `mb.dof()`
//! elements; a shorter slice panics on indexing, as slices do. (The
//! generated functions take fixed-size arrays, so they cannot.)

use crate::math::{Mat3, Sym3, Vec3};
use crate::model::{Body, JointKind, MultiBody};
use crate::scalar::Scalar;

/// A rigid transform over any scalar: `x_parent = rot · x_child + trans`.
#[derive(Clone, Debug)]
pub struct Pose<S> {
    /// Rotation; its columns are the child axes in the parent frame.
    pub rot: Mat3<S>,
    /// The child origin in the parent frame (m).
    pub trans: Vec3<S>,
}

impl<S: Scalar> Pose<S> {
    /// The identity.
    pub fn identity() -> Self {
        Pose { rot: Mat3::identity(), trans: Vec3::zero() }
    }
    /// A constant transform.
    pub fn constant(iso: &crate::math::Iso) -> Self {
        Pose { rot: Mat3::constant(iso.rot), trans: Vec3::constant(iso.trans) }
    }
    /// `self · o`.
    pub fn then(&self, o: &Pose<S>) -> Pose<S> {
        Pose { rot: self.rot.mul(&o.rot), trans: self.rot.mul_vec(&o.trans).add(&self.trans) }
    }
    /// The homogeneous 4×4 matrix, row-major.
    pub fn to_rows(&self) -> [[S; 4]; 4] {
        std::array::from_fn(|i| {
            if i < 3 {
                let r = &self.rot.0[i];
                [r[0].clone(), r[1].clone(), r[2].clone(), self.trans.0[i].clone()]
            } else {
                [S::zero(), S::zero(), S::zero(), S::one()]
            }
        })
    }
}

/// The rotation by `angle` about a unit `axis`: exact coordinate rotations
/// for `±x`, `±y`, `±z` (the common case, branching on the model's
/// structure), Rodrigues' formula otherwise.
fn axis_rotation<S: Scalar>(axis: [f64; 3], angle: &S) -> Mat3<S> {
    let (s, c) = (angle.sin(), angle.cos());
    let (o, z) = (S::one(), S::zero());
    let coordinate = axis.iter().filter(|x| **x == 0.0).count() == 2;
    if coordinate {
        let (k, sign) = axis.iter().enumerate().find(|(_, x)| **x != 0.0).map(|(k, x)| (k, *x)).unwrap_or((2, 1.0));
        let s = S::from_f64(sign) * s;
        return match k {
            0 => Mat3([[o, z.clone(), z.clone()], [z.clone(), c.clone(), -s.clone()], [z, s, c]]),
            1 => Mat3([[c.clone(), z.clone(), s.clone()], [z.clone(), o, z.clone()], [-s, z, c]]),
            _ => Mat3([[c.clone(), -s.clone(), z.clone()], [s, c, z.clone()], [z.clone(), z, o]]),
        };
    }
    // R = c E + (1 − c) a aᵀ + s [a]×
    let a = axis.map(S::from_f64);
    let t = S::one() - c.clone();
    let skew = [
        [z.clone(), -a[2].clone(), a[1].clone()],
        [a[2].clone(), z.clone(), -a[0].clone()],
        [-a[1].clone(), a[0].clone(), z],
    ];
    Mat3(std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            let diag = if i == j { c.clone() } else { S::zero() };
            diag + t.clone() * a[i].clone() * a[j].clone() + s.clone() * skew[i][j].clone()
        })
    }))
}

/// `X_parent←body(q)`: the joint's fixed origin, then its motion.
pub fn joint_transform<S: Scalar>(b: &Body, q: &S) -> Pose<S> {
    let origin = Pose::constant(&b.origin);
    let var = if b.offset == 0.0 { q.clone() } else { q.clone() + S::from_f64(b.offset) };
    let motion = match b.kind {
        JointKind::Revolute => Pose { rot: axis_rotation(b.axis, &var), trans: Vec3::zero() },
        JointKind::Prismatic => Pose { rot: Mat3::identity(), trans: Vec3::constant(b.axis).scale(&var) },
    };
    origin.then(&motion)
}

/// Every body's pose in the base frame: `⁰T_i = ⁰T_parent · X_i(q_i)` (the
/// paper's eq. 2 over a tree).
pub fn body_poses<S: Scalar>(mb: &MultiBody, q: &[S]) -> Vec<Pose<S>> {
    let mut poses: Vec<Pose<S>> = Vec::with_capacity(mb.dof());
    for (i, b) in mb.bodies.iter().enumerate() {
        let x = joint_transform(b, &q[i]);
        let pose = match b.parent {
            Some(p) => poses[p].then(&x),
            None => x,
        };
        poses.push(pose);
    }
    poses
}

/// The pose of each link's named frame (the D-H frame i) in the base frame.
pub fn link_frames<S: Scalar>(mb: &MultiBody, q: &[S]) -> Vec<Pose<S>> {
    body_poses(mb, q).iter().zip(&mb.bodies).map(|(p, b)| p.then(&Pose::constant(&b.frame))).collect()
}

/// Forward kinematics: the tip (the UR10's flange) in the base frame, as a
/// row-major homogeneous matrix (rotation, translation in m).
pub fn forward_kinematics<S: Scalar>(mb: &MultiBody, q: &[S]) -> [[S; 4]; 4] {
    tip_pose(mb, &body_poses(mb, q)).to_rows()
}

fn tip_pose<S: Scalar>(mb: &MultiBody, poses: &[Pose<S>]) -> Pose<S> {
    let (body, ref frame) = mb.tip;
    poses[body].then(&Pose::constant(frame))
}

/// The geometric Jacobian of the tip: origin at the tip, base-frame axes,
/// rows `[v; ω]`, one column per joint. Column `j` is `[z_j × (p_tip − o_j); z_j]`
/// for a revolute joint and `[z_j; 0]` for a prismatic one, where `z_j` is
/// joint j's axis and `o_j` its origin in the base frame; it is zero for a
/// joint that does not move the tip.
pub fn jacobian<S: Scalar>(mb: &MultiBody, q: &[S]) -> [Vec<S>; 6] {
    let poses = body_poses(mb, q);
    let tip = tip_pose(mb, &poses).trans;
    let mut jac: [Vec<S>; 6] = std::array::from_fn(|_| vec![S::zero(); mb.dof()]);
    for j in mb.path_to(mb.tip.0) {
        let b = &mb.bodies[j];
        let z = poses[j].rot.mul_vec(&Vec3::constant(b.axis));
        let (lin, ang) = match b.kind {
            JointKind::Revolute => (z.cross(&tip.sub(&poses[j].trans)), z),
            JointKind::Prismatic => (z, Vec3::zero()),
        };
        for k in 0..3 {
            jac[k][j] = lin.0[k].clone();
            jac[k + 3][j] = ang.0[k].clone();
        }
    }
    jac
}

/// The velocities and accelerations of one body, in its own frame.
#[derive(Clone, Debug)]
pub struct BodyMotion<S> {
    /// Angular velocity ω_i (rad/s).
    pub w: Vec3<S>,
    /// Angular acceleration ω̇_i (rad/s²).
    pub wd: Vec3<S>,
    /// Velocity of the body origin v_i (m/s).
    pub v: Vec3<S>,
    /// Acceleration of the body origin v̇_i (m/s²), gravity included.
    pub vd: Vec3<S>,
    /// Velocity of the centre of mass v_ci (m/s).
    pub vc: Vec3<S>,
    /// Acceleration of the centre of mass v̇_ci (m/s²), gravity included.
    pub vcd: Vec3<S>,
}

/// The forward pass, the paper's eqs. (3)–(8), with gravity entering as the
/// base acceleration `v̇_0 = −g` (eq. 16, corrected): for body i with parent p,
///
/// - (3) `ω_i = R_iᵀ ω_p + a_i q̇_i`
/// - (4) `ω̇_i = R_iᵀ ω̇_p + (R_iᵀ ω_p) × a_i q̇_i + a_i q̈_i`
/// - (5) `v_i = R_iᵀ (v_p + ω_p × p_i)`
/// - (6) `v̇_i = R_iᵀ [v̇_p + ω̇_p × p_i + ω_p × (ω_p × p_i)]`
/// - (7) `v_ci = v_i + ω_i × c_i`
/// - (8) `v̇_ci = v̇_i + ω̇_i × c_i + ω_i × (ω_i × c_i)`
///
/// (a prismatic joint adds `a_i q̇_i` to (5) and `2 ω_i × a_i q̇_i + a_i q̈_i`
/// to (6), and nothing to (3), (4)).
pub fn forward_pass<S: Scalar>(
    mb: &MultiBody,
    x: &[Pose<S>],
    qd: &[S],
    qdd: &[S],
    base_acc: Vec3<S>,
) -> Vec<BodyMotion<S>> {
    let base = BodyMotion {
        w: Vec3::zero(),
        wd: Vec3::zero(),
        v: Vec3::zero(),
        vd: base_acc,
        vc: Vec3::zero(),
        vcd: Vec3::zero(),
    };
    let mut out: Vec<BodyMotion<S>> = Vec::with_capacity(mb.dof());
    for (i, b) in mb.bodies.iter().enumerate() {
        let parent = b.parent.map_or(&base, |p| &out[p]);
        let (r, p) = (&x[i].rot, &x[i].trans);
        let a = Vec3::constant(b.axis);
        let c = Vec3::constant(b.com);
        let w_p = r.tr_mul_vec(&parent.w);
        let wd_p = r.tr_mul_vec(&parent.wd);
        let mut v = r.tr_mul_vec(&parent.v.add(&parent.w.cross(p)));
        let mut vd = r.tr_mul_vec(&parent.vd.add(&parent.wd.cross(p)).add(&parent.w.cross(&parent.w.cross(p))));
        let (w, wd) = match b.kind {
            JointKind::Revolute => {
                let aq = a.scale(&qd[i]);
                (w_p.add(&aq), wd_p.add(&w_p.cross(&aq)).add(&a.scale(&qdd[i])))
            }
            JointKind::Prismatic => {
                let aq = a.scale(&qd[i]);
                v = v.add(&aq);
                vd = vd.add(&w_p.cross(&aq).scale(&S::from_f64(2.0))).add(&a.scale(&qdd[i]));
                (w_p, wd_p)
            }
        };
        let vc = v.add(&w.cross(&c));
        let vcd = vd.add(&wd.cross(&c)).add(&w.cross(&w.cross(&c)));
        out.push(BodyMotion { w, wd, v, vd, vc, vcd });
    }
    out
}

/// The local transforms `X_i(q_i)` of every body.
pub fn local_transforms<S: Scalar>(mb: &MultiBody, q: &[S]) -> Vec<Pose<S>> {
    mb.bodies.iter().zip(q).map(|(b, q)| joint_transform(b, q)).collect()
}

fn minus_gravity<S: Scalar>(mb: &MultiBody) -> Vec3<S> {
    Vec3::constant(mb.gravity.map(|g| -g))
}

/// Euler's equation, the paper's eq. (11): `N_i = I_i ω̇_i + ω_i × (I_i ω_i)`
/// (about the centre of mass, body axes).
fn euler_moment<S: Scalar>(b: &Body, m: &BodyMotion<S>) -> Vec3<S> {
    let inertia = Sym3::constant(b.inertia);
    inertia.mul_vec(&m.wd).add(&m.w.cross(&inertia.mul_vec(&m.w)))
}

/// Inverse dynamics by recursive Newton–Euler (Luh, Walker & Paul 1980;
/// Featherstone's RNEA): the forward pass, then one backward pass
///
/// - `f_i = m_i v̇_ci`, `n_i = I_i ω̇_i + ω_i × (I_i ω_i)`
/// - `F_i = f_i + Σ_c R_c F_c`
/// - `N_i = n_i + c_i × f_i + Σ_c (R_c N_c + p_c × R_c F_c)`
/// - `τ_i = a_i · N_i` (revolute) or `a_i · F_i` (prismatic).
///
/// Returns `τ = M(q) q̈ + C(q, q̇) q̇ + g(q)` (N·m or N).
pub fn rnea<S: Scalar>(mb: &MultiBody, q: &[S], qd: &[S], qdd: &[S]) -> Vec<S> {
    let x = local_transforms(mb, q);
    let motion = forward_pass(mb, &x, qd, qdd, minus_gravity(mb));
    let n = mb.dof();
    let mut force: Vec<Vec3<S>> = Vec::with_capacity(n);
    let mut moment: Vec<Vec3<S>> = Vec::with_capacity(n);
    for (b, m) in mb.bodies.iter().zip(&motion) {
        let f = m.vcd.scale(&S::from_f64(b.mass));
        moment.push(euler_moment(b, m).add(&Vec3::constant(b.com).cross(&f)));
        force.push(f);
    }
    let mut tau = vec![S::zero(); n];
    for i in (0..n).rev() {
        let b = &mb.bodies[i];
        let a = Vec3::constant(b.axis);
        tau[i] = match b.kind {
            JointKind::Revolute => a.dot(&moment[i]),
            JointKind::Prismatic => a.dot(&force[i]),
        };
        if let Some(p) = b.parent {
            let f = x[i].rot.mul_vec(&force[i]);
            let m = x[i].rot.mul_vec(&moment[i]).add(&x[i].trans.cross(&f));
            force[p] = force[p].add(&f);
            moment[p] = moment[p].add(&m);
        }
    }
    tau
}

/// Inverse dynamics by Kane's method as the paper states it (eqs. 3–11,
/// with erratum 6): the forward pass (3)–(8), the partial velocities
/// `∂ω_i/∂q̇_j` and `∂v_ci/∂q̇_j` (eqs. 3, 5, 7 evaluated at `q̇ = e_j`), and
///
/// `τ_j = Σ_i [ m_i v̇_ci · ∂v_ci/∂q̇_j + N_i · ∂ω_i/∂q̇_j ]`  (9)–(10)
///
/// with `N_i` from (11) and gravity entering through `v̇_0 = −g`.
pub fn kane<S: Scalar>(mb: &MultiBody, q: &[S], qd: &[S], qdd: &[S]) -> Vec<S> {
    let n = mb.dof();
    let x = local_transforms(mb, q);
    let motion = forward_pass(mb, &x, qd, qdd, minus_gravity(mb));
    let inertia_force: Vec<(Vec3<S>, Vec3<S>)> =
        mb.bodies.iter().zip(&motion).map(|(b, m)| (m.vcd.scale(&S::from_f64(b.mass)), euler_moment(b, m))).collect();
    let zeros = vec![S::zero(); n];
    (0..n)
        .map(|j| {
            let unit: Vec<S> = (0..n).map(|k| S::from_f64(if k == j { 1.0 } else { 0.0 })).collect();
            let partial = forward_pass(mb, &x, &unit, &zeros, Vec3::zero());
            inertia_force.iter().zip(&partial).fold(S::zero(), |acc, ((f, nn), pv)| acc + f.dot(&pv.vc) + nn.dot(&pv.w))
        })
        .collect()
}

/// Gravity torques `g(q) = τ(q, 0, 0)` (N·m).
pub fn gravity<S: Scalar>(mb: &MultiBody, q: &[S]) -> Vec<S> {
    let zeros = vec![S::zero(); mb.dof()];
    rnea(mb, q, &zeros, &zeros)
}

/// The bias `b(q, q̇) = C(q, q̇) q̇ + g(q) = τ(q, q̇, 0)` (N·m).
pub fn bias<S: Scalar>(mb: &MultiBody, q: &[S], qd: &[S]) -> Vec<S> {
    rnea(mb, q, qd, &vec![S::zero(); mb.dof()])
}

/// The joint-space mass matrix `M(q)` (kg·m²) by the composite-rigid-body
/// algorithm (Featherstone, Table 6.2), written with 3-vectors.
///
/// Backward pass: each body's composite inertia — mass `m`, first moment
/// `h = m c` and rotational inertia `I_o` about the body origin — is
/// folded into its parent's as `m_p += m`, `h_p += R h + m p`,
/// `I_p += R I_o Rᵀ + m(|p|²E − p pᵀ) + 2(p·Rh)E − (p (Rh)ᵀ + Rh pᵀ)`.
/// Then for joint i the spatial force of a unit motion, `(H, L) = (I_o a, a × h)`
/// (revolute) or `(h × a, m a)` (prismatic), gives `M_ii = a·H` (or `a·L`)
/// and, carried to each ancestor j by `L ← R L`, `H ← R H + p × L`,
/// `M_ij = M_ji = a_j·H` (or `a_j·L`).
pub fn mass_matrix<S: Scalar>(mb: &MultiBody, q: &[S]) -> Vec<Vec<S>> {
    let n = mb.dof();
    let x = local_transforms(mb, q);
    let mut mass: Vec<S> = Vec::with_capacity(n);
    let mut first: Vec<Vec3<S>> = Vec::with_capacity(n);
    let mut rot: Vec<Sym3<S>> = Vec::with_capacity(n);
    for b in &mb.bodies {
        let m = S::from_f64(b.mass);
        let c = Vec3::constant(b.com);
        rot.push(Sym3::constant(b.inertia).add(&Sym3::shift(&m, &c, &Vec3::zero())));
        first.push(c.scale(&m));
        mass.push(m);
    }
    for i in (0..n).rev() {
        if let Some(p) = mb.bodies[i].parent {
            let (r, t) = (&x[i].rot, &x[i].trans);
            let rh = r.mul_vec(&first[i]);
            let io = rot[i].rotate(r).add(&Sym3::shift(&mass[i], t, &rh));
            rot[p] = rot[p].add(&io);
            first[p] = first[p].add(&rh.add(&t.scale(&mass[i])));
            mass[p] = mass[p].clone() + mass[i].clone();
        }
    }
    let project = |b: &Body, h: &Vec3<S>, l: &Vec3<S>| {
        let a = Vec3::constant(b.axis);
        match b.kind {
            JointKind::Revolute => a.dot(h),
            JointKind::Prismatic => a.dot(l),
        }
    };
    let mut m = vec![vec![S::zero(); n]; n];
    for i in 0..n {
        let b = &mb.bodies[i];
        let a = Vec3::constant(b.axis);
        let (mut h, mut l) = match b.kind {
            JointKind::Revolute => (rot[i].mul_vec(&a), a.cross(&first[i])),
            JointKind::Prismatic => (first[i].cross(&a), a.scale(&mass[i])),
        };
        m[i][i] = project(b, &h, &l);
        let mut j = i;
        while let Some(p) = mb.bodies[j].parent {
            l = x[j].rot.mul_vec(&l);
            h = x[j].rot.mul_vec(&h).add(&x[j].trans.cross(&l));
            j = p;
            m[j][i] = project(&mb.bodies[j], &h, &l);
            m[i][j] = m[j][i].clone();
        }
    }
    m
}

/// The square-root-free Cholesky (LDLᵀ) factorisation of a symmetric
/// positive definite `M`, with no pivoting and so no branches:
/// `D_j = M_jj − Σ_k L_jk² D_k`, `L_ij = (M_ij − Σ_k L_ik L_jk D_k) / D_j`.
/// Returns `(L, D, 1/D)`, each `1/D_j` computed once; `L` is unit lower
/// triangular with its diagonal and upper part left at zero.
pub fn ldlt<S: Scalar>(m: &[Vec<S>]) -> (Vec<Vec<S>>, Vec<S>, Vec<S>) {
    let n = m.len();
    let mut l = vec![vec![S::zero(); n]; n];
    let mut d: Vec<S> = Vec::with_capacity(n);
    let mut inv: Vec<S> = Vec::with_capacity(n);
    for j in 0..n {
        let mut dj = m[j][j].clone();
        for k in 0..j {
            dj = dj - l[j][k].clone() * l[j][k].clone() * d[k].clone();
        }
        let ij = S::one() / dj.clone();
        for i in (j + 1)..n {
            let mut s = m[i][j].clone();
            for k in 0..j {
                s = s - l[i][k].clone() * l[j][k].clone() * d[k].clone();
            }
            l[i][j] = s * ij.clone();
        }
        d.push(dj);
        inv.push(ij);
    }
    (l, d, inv)
}

/// Solves `M x = r` for a symmetric positive definite `M`: [`ldlt`], then
/// forward and back substitution.
pub fn ldlt_solve<S: Scalar>(m: &[Vec<S>], r: &[S]) -> Vec<S> {
    let n = r.len();
    let (l, _, inv) = ldlt(m);
    let mut y: Vec<S> = Vec::with_capacity(n);
    for i in 0..n {
        let mut s = r[i].clone();
        for (k, yk) in y.iter().enumerate() {
            s = s - l[i][k].clone() * yk.clone();
        }
        y.push(s);
    }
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

/// Forward dynamics `q̈ = M(q)⁻¹ (τ − b(q, q̇))` (rad/s²).
pub fn forward_dynamics<S: Scalar>(mb: &MultiBody, q: &[S], qd: &[S], tau: &[S]) -> Vec<S> {
    let m = mass_matrix(mb, q);
    let b = bias(mb, q, qd);
    let rhs: Vec<S> = tau.iter().zip(b).map(|(t, b)| t.clone() - b).collect();
    ldlt_solve(&m, &rhs)
}

/// Kinetic energy `½ Σ_i (m_i |v_ci|² + ω_iᵀ I_i ω_i)` (J).
pub fn kinetic_energy<S: Scalar>(mb: &MultiBody, q: &[S], qd: &[S]) -> S {
    let x = local_transforms(mb, q);
    let zeros = vec![S::zero(); mb.dof()];
    let motion = forward_pass(mb, &x, qd, &zeros, Vec3::zero());
    let twice = mb.bodies.iter().zip(&motion).fold(S::zero(), |acc, (b, m)| {
        let iw = Sym3::constant(b.inertia).mul_vec(&m.w);
        acc + S::from_f64(b.mass) * m.vc.dot(&m.vc) + m.w.dot(&iw)
    });
    S::from_f64(0.5) * twice
}

/// Potential energy `−Σ_i m_i g · p_ci` (J), zero with every centre of
/// mass at the base origin's height.
pub fn potential_energy<S: Scalar>(mb: &MultiBody, q: &[S]) -> S {
    let g = Vec3::constant(mb.gravity);
    body_poses(mb, q).iter().zip(&mb.bodies).fold(S::zero(), |acc, (pose, b)| {
        let pc = pose.rot.mul_vec(&Vec3::constant(b.com)).add(&pose.trans);
        acc - S::from_f64(b.mass) * g.dot(&pc)
    })
}
