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

/// A matrix as rows.
pub type Matrix<S> = Vec<Vec<S>>;

pub mod aba;
pub mod centroidal;
pub mod contact;
mod derivatives;
pub mod floating;
pub mod floating_coriolis;
pub mod floating_derivatives;
pub mod frames;
pub mod joint_terms;
pub mod manipulability;
mod payload;
mod regressor;
mod regroup;
pub mod root;
mod se3;
mod task_space;
pub use derivatives::*;
pub use frames::{frame_jacobians, frame_jacobians_dot_v, frame_placements};
pub use manipulability::manipulability;
pub use payload::*;
pub use regressor::regressor;
pub use regroup::{grouped, grouped_inertias, unmoved_part};
pub use task_space::{task_space_inertia, task_space_inertia_damped, task_space_terms, TaskSpaceTerms};

use crate::inertia::SpatialInertia;
pub use crate::math::Pose;
use crate::math::{Mat3, Sym3, Vec3};
use crate::multibody::{Body, MultiBody};
use crate::scalar::Scalar;

/// `X_parent←body(q)`: the joint's fixed origin, then its motion
/// `X_J(q + offset)` ([`crate::joint::JointModel::transform`]).
pub fn joint_transform<S: Scalar>(b: &Body, q: &S) -> Pose<S> {
    Pose::constant(&b.origin).then(&joint_motion(b, q))
}

/// The joint's motion alone, `X_J(q + offset)`.
fn joint_motion<S: Scalar>(b: &Body, q: &S) -> Pose<S> {
    b.joint.transform(&joint_variable(b, q))
}

/// `q + offset`, the argument of the joint's motion.
fn joint_variable<S: Scalar>(b: &Body, q: &S) -> S {
    if b.offset == 0.0 {
        q.clone()
    } else {
        q.clone() + S::from_f64(b.offset)
    }
}

/// Every body's pose in the base frame: `⁰T_i = ⁰T_parent · X_i(q_i)` (the
/// paper's eq. 2 over a tree), with the product of a run of parallel
/// joints taken in the cheaper order.
///
/// A run is a chain of revolute joints about one axis with no rotation
/// between their joint frames (joints 2–4 of the UR10). For the body `i`
/// of a run that starts at joint `j`, with `⁰F_j = ⁰T_parent(j) · origin_j`
/// the first joint's frame,
///
/// `⁰T_i = ⁰F_j · (X_J(q_j) · X_{j+1}(q_{j+1}) ⋯ X_i(q_i))`:
///
/// the product in parentheses is a planar motion about the common axis, so
/// its rotation is that of the summed angle (two products for its cosine
/// and sine), and only one dense rotation meets it.
pub fn body_poses<S: Scalar>(mb: &MultiBody, q: &[S]) -> Vec<Pose<S>> {
    let mut poses: Vec<Pose<S>> = Vec::with_capacity(mb.dof());
    // Each body's (⁰F_j of its run's first joint, the run's motion so far).
    let mut runs: Vec<(Pose<S>, Pose<S>)> = Vec::with_capacity(mb.dof());
    for (i, b) in mb.bodies.iter().enumerate() {
        let motion = joint_motion(b, &q[i]);
        let (frame, local) = match b.parent {
            Some(p) if continues_run(mb, p, i) => {
                let (frame, local) = &runs[p];
                (frame.clone(), local.then(&Pose::constant(&b.origin)).then(&motion))
            }
            Some(p) => (poses[p].then(&Pose::constant(&b.origin)), motion),
            None => (Pose::constant(&b.origin), motion),
        };
        poses.push(frame.then(&local));
        runs.push((frame, local));
    }
    poses
}

/// Whether body `i` continues the run of parallel revolute joints of its
/// parent `p` ([`body_poses`]): both revolute about the same axis, and no
/// rotation from `p`'s body frame to `i`'s joint frame.
fn continues_run(mb: &MultiBody, p: usize, i: usize) -> bool {
    use crate::joint::JointModel::Revolute;
    let (parent, body) = (&mb.bodies[p], &mb.bodies[i]);
    match (parent.joint, body.joint) {
        (Revolute { axis: a }, Revolute { axis: b }) => a == b && body.origin.rot == crate::math::IDENTITY,
        _ => false,
    }
}

/// The pose of each link's named frame (the D-H frame i) in the base frame.
pub fn link_frames<S: Scalar>(mb: &MultiBody, q: &[S]) -> Vec<Pose<S>> {
    body_poses(mb, q).iter().zip(&mb.bodies).map(|(p, b)| p.then(&Pose::constant(&b.frame))).collect()
}

/// Forward kinematics: the tip frame in the base frame, as a row-major
/// homogeneous matrix (rotation, translation in m).
pub fn forward_kinematics<S: Scalar>(mb: &MultiBody, q: &[S]) -> [[S; 4]; 4] {
    tip_pose(mb, &body_poses(mb, q)).to_rows()
}

fn tip_pose<S: Scalar>(mb: &MultiBody, poses: &[Pose<S>]) -> Pose<S> {
    let (body, ref frame) = mb.tip;
    poses[body].then(&Pose::constant(frame))
}

/// The geometric Jacobian of the tip: origin at the tip, base-frame axes,
/// rows `[v; ω]`, one column per joint. With joint j's motion subspace
/// `S_j = (a, l)` turned into the base frame (`z = R_j a`, `y = R_j l`) and
/// its origin `o_j`, column j is `[y + z × (p_tip − o_j); z]`: for a revolute
/// joint `[z × (p_tip − o_j); z]`, for a prismatic one `[y; 0]`. It is zero
/// for a joint that does not move the tip.
pub fn jacobian<S: Scalar>(mb: &MultiBody, q: &[S]) -> [Vec<S>; 6] {
    let poses = body_poses(mb, q);
    let tip = tip_pose(mb, &poses).trans;
    frames::jacobian_at(mb, &poses, mb.tip.0, &tip)
}

/// The classical acceleration `v̇ + ω̇ × r + ω × (ω × r) = v̇ + U r` (m/s²)
/// of the point `r` (m) fixed in a body turning at `w` with angular
/// acceleration `wd`, whose origin accelerates at `vd`, all in one frame's
/// axes (`U`: [`Mat3::rigid_acceleration`]).
pub fn point_acceleration_of<S: Scalar>(w: &Vec3<S>, wd: &Vec3<S>, vd: &Vec3<S>, r: &Vec3<S>) -> Vec3<S> {
    vd.add(&Mat3::rigid_acceleration(w, wd).mul_vec(r))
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

/// The forward pass, the paper's eqs. (3)–(8) over a tree, with gravity
/// entering as the base acceleration `v̇_0 = −g` (eq. 16, corrected): for
/// body i with parent p, joint subspace `S_i = (a_i, l_i)` (angular, linear)
/// and `ω_i⁻ = R_iᵀ ω_p`,
///
/// - (3) `ω_i = ω_i⁻ + a_i q̇_i`
/// - (4) `ω̇_i = R_iᵀ ω̇_p + ω_i⁻ × a_i q̇_i + a_i q̈_i`
/// - (5) `v_i = R_iᵀ (v_p + ω_p × p_i) + l_i q̇_i`
/// - (6) `v̇_i = R_iᵀ [v̇_p + ω̇_p × p_i + ω_p × (ω_p × p_i)] + 2 ω_i⁻ × l_i q̇_i + l_i q̈_i`,
///   with `ω̇_p × p_i + ω_p × (ω_p × p_i) = U_p p_i` ([`point_acceleration_of`])
/// - (7) `v_ci = v_i + ω_i × c_i`
/// - (8) `v̇_ci = v̇_i + ω̇_i × c_i + ω_i × (ω_i × c_i)`
///
/// (a revolute joint has `l_i = 0`, a prismatic one `a_i = 0`).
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
    forward_pass_from(mb, x, qd, qdd, &base)
}

/// [`forward_pass`] from a moving base: the bodies attached to the base
/// take `base` (a floating base's motion, [`floating`]) as their parent's.
pub fn forward_pass_from<S: Scalar>(
    mb: &MultiBody,
    x: &[Pose<S>],
    qd: &[S],
    qdd: &[S],
    base: &BodyMotion<S>,
) -> Vec<BodyMotion<S>> {
    let mut out: Vec<BodyMotion<S>> = Vec::with_capacity(mb.dof());
    for (i, b) in mb.bodies.iter().enumerate() {
        let parent = b.parent.map_or(base, |p| &out[p]);
        let (r, p) = (&x[i].rot, &x[i].trans);
        let s = b.joint.subspace();
        let (a, l) = (s.angular(), s.linear());
        let c = Vec3::constant(b.link.com);
        let w_p = r.tr_mul_vec(&parent.w);
        let wd_p = r.tr_mul_vec(&parent.wd);
        let v = r.tr_mul_vec(&parent.v.add(&parent.w.cross(p))).add(&l.scale(&qd[i]));
        let vd = r
            .tr_mul_vec(&point_acceleration_of(&parent.w, &parent.wd, &parent.vd, p))
            .add(&w_p.cross(&l.scale(&qd[i])).scale(&S::from_f64(2.0)))
            .add(&l.scale(&qdd[i]));
        let aq = a.scale(&qd[i]);
        let w = w_p.add(&aq);
        let wd = wd_p.add(&w_p.cross(&aq)).add(&a.scale(&qdd[i]));
        let vc = v.add(&w.cross(&c));
        let vcd = point_acceleration_of(&w, &wd, &vd, &c);
        out.push(BodyMotion { w, wd, v, vd, vc, vcd });
    }
    out
}

/// The local transforms `X_i(q_i)` of every body.
pub fn local_transforms<S: Scalar>(mb: &MultiBody, q: &[S]) -> Vec<Pose<S>> {
    mb.bodies.iter().zip(q).map(|(b, q)| joint_transform(b, q)).collect()
}

/// A constant inertia as one of any scalar.
fn constant_inertia<S: Scalar>(i: &SpatialInertia<f64>) -> SpatialInertia<S> {
    SpatialInertia {
        mass: S::from_f64(i.mass),
        first_moment: Vec3::constant(i.first_moment.0),
        inertia: Sym3::constant(i.inertia.0),
    }
}

fn minus_gravity<S: Scalar>(mb: &MultiBody) -> Vec3<S> {
    Vec3::constant(mb.gravity.map(|g| -g))
}

/// Inverse dynamics by recursive Newton–Euler (Luh, Walker & Paul 1980;
/// Featherstone's RNEA, spatial_v2's `ID.m`): the forward pass, each body's
/// inertial wrench, then one backward pass
///
/// - `f_i = m_i v̇_i + ω̇_i × h_i + ω_i × (ω_i × h_i)`, `n_i = I_oi ω̇_i + ω_i × (I_oi ω_i) + h_i × v̇_i`
///   about the body origin, with the first moment `h_i = m_i c_i` and the
///   inertia about the origin `I_oi` (Khalil's form,
///   [`SpatialInertia::inertial_wrench`]: no centre-of-mass acceleration)
/// - `τ_i = S_iᵀ (n_i, f_i)`
/// - `(n_p, f_p) += X_i* (n_i, f_i)`: `f_p += R_i f_i`, `n_p += R_i n_i + p_i × R_i f_i`.
///
/// Returns `τ = M(q) q̈ + C(q, q̇) q̇ + g(q)` (N·m or N), plus each joint's
/// friction and armature ([`joint_terms`]).
pub fn rnea<S: Scalar>(mb: &MultiBody, q: &[S], qd: &[S], qdd: &[S]) -> Vec<S> {
    let inertias: Vec<SpatialInertia<S>> = grouped_inertias(mb).iter().map(constant_inertia).collect();
    let mut tau = newton_euler(mb, &inertias, q, qd, qdd);
    joint_terms::add_joint_torques(mb, qd, qdd, &mut tau);
    tau
}

/// The rigid-body torques of [`rnea`] (no friction, no armature) with the
/// body inertias `inertias` (about each body origin, body axes; grouped or
/// not, [`grouped`]) in place of the model's.
pub fn newton_euler<S: Scalar>(mb: &MultiBody, inertias: &[SpatialInertia<S>], q: &[S], qd: &[S], qdd: &[S]) -> Vec<S> {
    let x = local_transforms(mb, q);
    let motion = forward_pass(mb, &x, qd, qdd, minus_gravity(mb));
    let mut wrench: Vec<(Vec3<S>, Vec3<S>)> =
        inertias.iter().zip(&motion).map(|(inertia, m)| inertia.inertial_wrench(&m.w, &m.wd, &m.vd)).collect();
    let mut tau = vec![S::zero(); mb.dof()];
    for i in (0..mb.dof()).rev() {
        let b = &mb.bodies[i];
        let (n, f) = &wrench[i];
        tau[i] = b.joint.subspace().project(n, f);
        if let Some(p) = b.parent {
            let (n, f) = x[i].wrench_to_parent(n, f);
            let force = wrench[p].1.add(&f);
            wrench[p] = (wrench[p].0.add(&n), force);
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
/// with `N_i` from (11) and gravity entering through `v̇_0 = −g`, plus each
/// joint's friction and armature ([`joint_terms`]).
pub fn kane<S: Scalar>(mb: &MultiBody, q: &[S], qd: &[S], qdd: &[S]) -> Vec<S> {
    let n = mb.dof();
    let x = local_transforms(mb, q);
    let motion = forward_pass(mb, &x, qd, qdd, minus_gravity(mb));
    let inertia_force: Vec<(Vec3<S>, Vec3<S>)> =
        mb.bodies.iter().zip(&motion).map(|(b, m)| b.link.newton_euler(&m.w, &m.wd, &m.vcd)).collect();
    let zeros = vec![S::zero(); n];
    let mut tau: Vec<S> = (0..n)
        .map(|j| {
            let unit: Vec<S> = (0..n).map(|k| S::from_f64(if k == j { 1.0 } else { 0.0 })).collect();
            let partial = forward_pass(mb, &x, &unit, &zeros, Vec3::zero());
            inertia_force.iter().zip(&partial).fold(S::zero(), |acc, ((f, nn), pv)| acc + f.dot(&pv.vc) + nn.dot(&pv.w))
        })
        .collect();
    joint_terms::add_joint_torques(mb, qd, qdd, &mut tau);
    tau
}

/// Gravity torques `g(q) = τ(q, 0, 0)` (N·m): no friction, `sign(0) = 0`.
pub fn gravity<S: Scalar>(mb: &MultiBody, q: &[S]) -> Vec<S> {
    let zeros = vec![S::zero(); mb.dof()];
    rnea(mb, q, &zeros, &zeros)
}

/// The bias `b(q, q̇) = C(q, q̇) q̇ + g(q) = τ(q, q̇, 0)` (N·m), friction
/// included ([`joint_terms`]).
pub fn bias<S: Scalar>(mb: &MultiBody, q: &[S], qd: &[S]) -> Vec<S> {
    rnea(mb, q, qd, &vec![S::zero(); mb.dof()])
}

/// The joint-space mass matrix `M(q)` (kg·m²) by the composite-rigid-body
/// algorithm (Featherstone, Table 6.2; spatial_v2's `HandC.m`):
///
/// - composite inertias, leaves first: `I^c_i = I_i + Σ_children X_cᵀ I^c_c X_c`, each `X_c = origin_c · X_J(q_c)`
///   applied in two steps: turned into the joint frame ([`crate::JointModel::inertia_to_joint_frame`]),
///   then moved by the constant origin ([`SpatialInertia::to_parent`]); the body inertias `I_i` are
///   the grouped ones ([`grouped_inertias`]);
/// - for each joint i, the wrench of a unit motion `F = I^c_i S_i` gives
///   `M_ii = S_iᵀ F`; carried to each ancestor j by `F ← X* F`, it gives
///   `M_ji = M_ij = S_jᵀ F`;
/// - each joint's armature added to `M_ii` ([`joint_terms`]).
pub fn mass_matrix<S: Scalar>(mb: &MultiBody, q: &[S]) -> Vec<Vec<S>> {
    let inertias: Vec<SpatialInertia<S>> = grouped_inertias(mb).iter().map(constant_inertia).collect();
    let mut m = crba(mb, inertias, q);
    joint_terms::add_armature(mb, &mut m);
    m
}

/// The rigid-body mass matrix of [`mass_matrix`] (no armature) with the
/// body inertias `inertias` (about each body origin, body axes; grouped or
/// not) in place of the model's.
pub fn crba<S: Scalar>(mb: &MultiBody, inertias: Vec<SpatialInertia<S>>, q: &[S]) -> Vec<Vec<S>> {
    let n = mb.dof();
    let x = local_transforms(mb, q);
    let mut composite = inertias;
    for i in (0..n).rev() {
        if let Some(p) = mb.bodies[i].parent {
            let b = &mb.bodies[i];
            let turned = b.joint.inertia_to_joint_frame(&composite[i], &joint_variable(b, &q[i]));
            let moved = turned.to_parent(&Pose::constant(&b.origin));
            composite[p] = composite[p].add(&moved);
        }
    }
    let mut m = vec![vec![S::zero(); n]; n];
    for i in 0..n {
        let s = mb.bodies[i].joint.subspace();
        let (mut moment, mut force) = composite[i].apply(&s.angular(), &s.linear());
        m[i][i] = s.project(&moment, &force);
        let mut j = i;
        while let Some(p) = mb.bodies[j].parent {
            (moment, force) = x[j].wrench_to_parent(&moment, &force);
            j = p;
            m[j][i] = mb.bodies[j].joint.subspace().project(&moment, &force);
            m[i][j] = m[j][i].clone();
        }
    }
    m
}

/// The square-root-free Cholesky (LDLᵀ) factorisation of a symmetric
/// positive definite `M`, with no pivoting and so no branches:
/// `D_j = M_jj − Σ_k L_jk² D_k`, `L_ij = (M_ij − Σ_k L_ik L_jk D_k) / D_j`,
/// each `L_ik D_k` taken as the `W_ik = M_ik − Σ …` it was divided from
/// (Golub & Van Loan, *Matrix Computations*, Algorithm 4.1.2), so that a
/// term costs one multiplication. Returns `(L, D, 1/D)`, each `1/D_j`
/// computed once; `L` is unit lower triangular with its diagonal and upper
/// part left at zero.
pub fn ldlt<S: Scalar>(m: &[Vec<S>]) -> (Vec<Vec<S>>, Vec<S>, Vec<S>) {
    let n = m.len();
    let mut l = vec![vec![S::zero(); n]; n];
    // w[i][k] = L_ik D_k, below the diagonal.
    let mut w = vec![vec![S::zero(); n]; n];
    let mut d: Vec<S> = Vec::with_capacity(n);
    let mut inv: Vec<S> = Vec::with_capacity(n);
    for j in 0..n {
        let mut dj = m[j][j].clone();
        for k in 0..j {
            dj = dj - w[j][k].clone() * l[j][k].clone();
        }
        let ij = S::one() / dj.clone();
        for i in (j + 1)..n {
            let mut s = m[i][j].clone();
            for k in 0..j {
                s = s - w[i][k].clone() * l[j][k].clone();
            }
            w[i][j] = s.clone();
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
    let (l, _, inv) = ldlt(m);
    ldlt_substitute(&l, &inv, r)
}

/// Solves `L D Lᵀ x = r` for the factors of [`ldlt`]: forward substitution
/// `y = L⁻¹ r`, then back substitution `x = L⁻ᵀ D⁻¹ y`.
pub fn ldlt_substitute<S: Scalar>(l: &[Vec<S>], inv: &[S], r: &[S]) -> Vec<S> {
    back_substitute(l, inv, &forward_substitute(l, r))
}

/// `y = L⁻¹ r` for the unit lower-triangular `L` of [`ldlt`].
pub(crate) fn forward_substitute<S: Scalar>(l: &[Vec<S>], r: &[S]) -> Vec<S> {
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
pub(crate) fn back_substitute<S: Scalar>(l: &[Vec<S>], inv: &[S], y: &[S]) -> Vec<S> {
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

/// `M(q)⁻¹` (1/(kg·m²)): [`ldlt`] once, then one [`ldlt_substitute`] per
/// unit column `e_j`, keeping the lower triangle and mirroring it, so the
/// result is exactly symmetric.
///
/// A branched tree is factorised in the reversed order
/// ([`floating::reversed`]: every joint after its descendants), which has
/// no fill-in; a chain's `M` is dense either way and keeps the natural one.
pub fn mass_matrix_inverse<S: Scalar>(mb: &MultiBody, q: &[S]) -> Vec<Vec<S>> {
    let m = mass_matrix(mb, q);
    if mb.branches() {
        floating::reversed(&spd_inverse(&floating::reversed(&m)))
    } else {
        spd_inverse(&m)
    }
}

/// The inverse of a symmetric positive definite matrix as
/// [`mass_matrix_inverse`] computes it, exactly symmetric.
pub fn spd_inverse<S: Scalar>(m: &[Vec<S>]) -> Vec<Vec<S>> {
    let n = m.len();
    let (l, _, inv) = ldlt(m);
    let columns: Vec<Vec<S>> = (0..n)
        .map(|j| {
            ldlt_substitute(&l, &inv, &(0..n).map(|k| S::from_f64(if k == j { 1.0 } else { 0.0 })).collect::<Vec<_>>())
        })
        .collect();
    (0..n).map(|i| (0..n).map(|j| columns[i.min(j)][i.max(j)].clone()).collect()).collect()
}

/// Forward dynamics `q̈ = M(q)⁻¹ (τ − b(q, q̇))` (rad/s²), by [`ldlt_solve`];
/// a branched tree in the reversed order, without fill-in
/// ([`mass_matrix_inverse`]).
pub fn forward_dynamics<S: Scalar>(mb: &MultiBody, q: &[S], qd: &[S], tau: &[S]) -> Vec<S> {
    let m = mass_matrix(mb, q);
    let b = bias(mb, q, qd);
    let mut rhs: Vec<S> = tau.iter().zip(b).map(|(t, b)| t.clone() - b).collect();
    if !mb.branches() {
        return ldlt_solve(&m, &rhs);
    }
    rhs.reverse();
    let mut qdd = ldlt_solve(&floating::reversed(&m), &rhs);
    qdd.reverse();
    qdd
}

/// Kinetic energy `½ Σ_i (m_i |v_i|² + 2 v_i · (ω_i × h_i) + ω_iᵀ I_oi ω_i)`
/// (J), from each body's inertia about its origin ([`crate::Body::inertia`]):
/// `½ (ω, v)ᵀ I (ω, v)`, plus the rotors' `½ Σ_i I_a q̇_i²`
/// ([`joint_terms`]): `½ q̇ᵀ M q̇`.
pub fn kinetic_energy<S: Scalar>(mb: &MultiBody, q: &[S], qd: &[S]) -> S {
    let x = local_transforms(mb, q);
    let zeros = vec![S::zero(); mb.dof()];
    let motion = forward_pass(mb, &x, qd, &zeros, Vec3::zero());
    let twice = mb.bodies.iter().zip(&motion).fold(S::zero(), |acc, (b, m)| {
        let (n, f) = constant_inertia(&b.inertia).apply(&m.w, &m.v);
        acc + m.w.dot(&n) + m.v.dot(&f)
    });
    joint_terms::add_rotor_energy(mb, qd, S::from_f64(0.5) * twice)
}

/// Potential energy `−Σ_i g · (m_i p_i + R_i h_i)` (J), zero with every
/// centre of mass at the base origin's height.
pub fn potential_energy<S: Scalar>(mb: &MultiBody, q: &[S]) -> S {
    let g = Vec3::constant(mb.gravity);
    body_poses(mb, q).iter().zip(&mb.bodies).fold(S::zero(), |acc, (pose, b)| {
        let i = constant_inertia::<S>(&b.inertia);
        let moment = pose.rot.mul_vec(&i.first_moment).add(&pose.trans.scale(&i.mass));
        acc - g.dot(&moment)
    })
}
