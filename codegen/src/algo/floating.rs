//! The dynamics of a floating base (Featherstone, *Rigid Body Dynamics
//! Algorithms*, 2008, ch. 9; Pinocchio's `JointModelFreeFlyer`): the base
//! link is a free rigid body, body 0 of the recursions, with the joints'
//! tree hanging from it.
//!
//! Conventions (Pinocchio's, `NQ = 7 + N`, `NV = 6 + N`):
//!
//! - `q = [x, y, z, qx, qy, qz, qw, joints…]`: the base origin in the world
//!   (m) and the base orientation as a quaternion, `x_world = R(q) x_base + p`;
//! - `v = [v; ω, joint rates…]`: the base twist in base axes, the velocity
//!   of the base origin (m/s) and the angular velocity (rad/s);
//! - accelerations the same layout, the base part the *spatial*
//!   acceleration `(v̇, ω̇)` in base axes: the classical acceleration of the
//!   base origin is `v̇ + ω × v`;
//! - `torques` first the base wrench `[f; n]` (N, N·m) about the base
//!   origin in base axes, the dual of `v`, then the joint torques;
//! - gravity [`MultiBody::gravity`] is given in the *world* frame.
//!
//! `R(q)` is the rotation matrix of the quaternion by Eigen's
//! `toRotationMatrix` formula (`R = I + 2 w [u]× + 2 [u]×²`, `u = (qx, qy,
//! qz)`, with `|q| = 1` assumed), with no normalisation: for a quaternion of
//! norm `r ≠ 1` it is not a rotation (`Rᵀ R ≠ I`; the results are those of
//! a base deformed by it). Keep `q` unit (normalise it after integrating
//! with another scheme than [`integrate`], which keeps the norm).
//!
//! # Panics
//!
//! `q` must have [`MultiBody::nq`] elements, `v` and `a`
//! [`MultiBody::nv`], `tau` [`MultiBody::nu`].

use super::{constant_inertia, joint_terms, joint_variable, ldlt_solve, local_transforms, BodyMotion};
use crate::inertia::SpatialInertia;
use crate::math::{Mat3, Pose, Sym3, Vec3};
use crate::multibody::{MultiBody, Root};
use crate::scalar::Scalar;

/// The base orientation `R(q)` of the quaternion `(qx, qy, qz, qw) =
/// q[3..7]`: Eigen's `Quaternion::toRotationMatrix`, no normalisation.
pub fn base_rotation<S: Scalar>(q: &[S]) -> Mat3<S> {
    let (x, y, z, w) = (&q[3], &q[4], &q[5], &q[6]);
    let two = S::from_f64(2.0);
    let (tx, ty, tz) = (two.clone() * x.clone(), two.clone() * y.clone(), two * z.clone());
    let (twx, twy, twz) = (tx.clone() * w.clone(), ty.clone() * w.clone(), tz.clone() * w.clone());
    let (txx, txy, txz) = (tx.clone() * x.clone(), ty.clone() * x.clone(), tz.clone() * x.clone());
    let (tyy, tyz, tzz) = (ty.clone() * y.clone(), tz.clone() * y.clone(), tz * z.clone());
    let one = S::one;
    Mat3([
        [one() - (tyy.clone() + tzz.clone()), txy.clone() - twz.clone(), txz.clone() + twy.clone()],
        [txy + twz, one() - (txx.clone() + tzz), tyz.clone() - twx.clone()],
        [txz - twy, tyz + twx, one() - (txx + tyy)],
    ])
}

/// The base pose in the world, `(R(q), p)` ([`base_rotation`]).
pub fn base_pose<S: Scalar>(q: &[S]) -> Pose<S> {
    Pose { rot: base_rotation(q), trans: vec3(&q[..3]) }
}

fn vec3<S: Scalar>(v: &[S]) -> Vec3<S> {
    Vec3([v[0].clone(), v[1].clone(), v[2].clone()])
}

/// The grouped body inertias ([`super::grouped`]) and the base body's
/// inertia, which takes the parts the grouping moves onto the base (for a
/// fixed base they are dropped; here the base moves them).
pub fn grouped_with_base(mb: &MultiBody) -> (Vec<SpatialInertia<f64>>, SpatialInertia<f64>) {
    let mut base = match &mb.root {
        Root::Free { link } => link.spatial_inertia(),
        Root::Fixed => crate::inertia::Link::default().spatial_inertia(),
    };
    let mut inertia: Vec<SpatialInertia<f64>> = mb.bodies.iter().map(|b| b.inertia.clone()).collect();
    for i in (0..mb.dof()).rev() {
        let b = &mb.bodies[i];
        let moved = super::unmoved_part(&inertia[i], &b.joint);
        let kept = &inertia[i];
        inertia[i] = SpatialInertia {
            mass: kept.mass - moved.mass,
            first_moment: kept.first_moment.sub(&moved.first_moment),
            inertia: Sym3(std::array::from_fn(|k| kept.inertia.0[k] - moved.inertia.0[k])),
        };
        let up = moved.to_parent(&Pose::constant(&b.origin));
        match b.parent {
            Some(p) => inertia[p] = inertia[p].add(&up),
            None => base = base.add(&up),
        }
    }
    (inertia, base)
}

/// Inverse dynamics of the floating base by recursive Newton–Euler
/// (Featherstone §9.3, the floating-base RNEA, in the form of
/// Pinocchio's `rnea`, which is given the base acceleration): the base is
/// body 0 with twist `(ω, v)` and spatial acceleration `(ω̇, v̇)`; gravity
/// enters as the base acceleration `−Rᵀ g` (Rᵀ g, the world's gravity in
/// base axes), so the classical acceleration of the base origin is
/// `v̇ + ω × v − Rᵀ g`; the joints' forward pass ([`super::forward_pass_from`])
/// starts from it, each body's inertial wrench
/// ([`SpatialInertia::inertial_wrench`]) is carried down to its parent and
/// the root's children's to the base, and the base wrench is
/// `f_0 = I_0 a_0 + v_0 ×* I_0 v_0 + Σ X* f_children`. Returns
/// `[f; n; τ_joints]` (N, N·m), each joint's friction and armature added.
pub fn rnea<S: Scalar>(mb: &MultiBody, q: &[S], v: &[S], a: &[S]) -> Vec<S> {
    let (inertias, base) = grouped_with_base(mb);
    let inertias: Vec<SpatialInertia<S>> = inertias.iter().map(constant_inertia).collect();
    let base_inertia: SpatialInertia<S> = constant_inertia(&base);
    let (qj, vj, aj) = (&q[7..], &v[6..], &a[6..]);
    let x = local_transforms(mb, qj);
    let g = base_rotation(q).tr_mul_vec(&Vec3::constant(mb.gravity));
    let (lin, ang) = (vec3(&v[..3]), vec3(&v[3..6]));
    let wd = vec3(&a[3..6]);
    let vd = vec3(&a[..3]).add(&ang.cross(&lin)).sub(&g);
    let c = Vec3::constant(match &mb.root {
        Root::Free { link } => link.com,
        Root::Fixed => [0.0; 3],
    });
    let vc = lin.add(&ang.cross(&c));
    let vcd = super::point_acceleration_of(&ang, &wd, &vd, &c);
    let root = BodyMotion { w: ang, wd, v: lin, vd, vc, vcd };
    let motion = super::forward_pass_from(mb, &x, vj, aj, &root);
    let mut wrench: Vec<(Vec3<S>, Vec3<S>)> =
        inertias.iter().zip(&motion).map(|(inertia, m)| inertia.inertial_wrench(&m.w, &m.wd, &m.vd)).collect();
    let mut base_wrench = base_inertia.inertial_wrench(&root.w, &root.wd, &root.vd);
    let mut tau = vec![S::zero(); mb.nv()];
    for i in (0..mb.dof()).rev() {
        let b = &mb.bodies[i];
        let (n, f) = &wrench[i];
        tau[6 + i] = b.joint.subspace().project(n, f);
        let (n, f) = x[i].wrench_to_parent(n, f);
        let to = match b.parent {
            Some(p) => &mut wrench[p],
            None => &mut base_wrench,
        };
        *to = (to.0.add(&n), to.1.add(&f));
    }
    let (n, f) = base_wrench;
    tau[..3].clone_from_slice(&f.0);
    tau[3..6].clone_from_slice(&n.0);
    joint_terms::add_joint_torques(mb, vj, aj, &mut tau[6..]);
    tau
}

/// The composite inertias of the CRBA's pass, leaves first, from the
/// grouped inertias ([`grouped_with_base`], which keeps the parts
/// grouped onto the base): each subtree's `I^c_i` about body `i`'s origin
/// in its axes, and the whole robot's `I^c_0` about the base origin in base
/// axes (for a fixed base, the moving bodies'; the base link is not in it).
pub fn composites<S: Scalar>(mb: &MultiBody, qj: &[S]) -> (Vec<SpatialInertia<S>>, SpatialInertia<S>) {
    let (inertias, base) = grouped_with_base(mb);
    let mut composite: Vec<SpatialInertia<S>> = inertias.iter().map(constant_inertia).collect();
    let mut root: SpatialInertia<S> = constant_inertia(&base);
    for i in (0..mb.dof()).rev() {
        let b = &mb.bodies[i];
        let turned = b.joint.inertia_to_joint_frame(&composite[i], &joint_variable(b, &qj[i]));
        let moved = turned.to_parent(&Pose::constant(&b.origin));
        match b.parent {
            Some(p) => composite[p] = composite[p].add(&moved),
            None => root = root.add(&moved),
        }
    }
    (composite, root)
}

/// The `NV × NV` mass matrix by the composite-rigid-body algorithm with
/// the base as a 6-dof body (Featherstone §9.4, with Table 6.2):
/// the composite inertias are accumulated leaves first as in
/// [`super::crba`], the root's children's onto the base, so that
///
/// - `M_bb = I^c_0`, the whole robot's inertia about the base origin in
///   base axes, rows and columns `[linear; angular]`;
/// - `M_bj = M_jbᵀ` is the wrench `[f; n]` of joint j's unit motion
///   `I^c_j S_j` carried to the base (`X*` along the path);
/// - `M_jj'` the fixed-base mass matrix of the joints, each armature on
///   its diagonal. It does not depend on the base pose.
pub fn mass_matrix<S: Scalar>(mb: &MultiBody, q: &[S]) -> Vec<Vec<S>> {
    let n = mb.dof();
    let qj = &q[7..];
    let x = local_transforms(mb, qj);
    let (composite, root) = composites(mb, qj);
    let mut m = vec![vec![S::zero(); n + 6]; n + 6];
    for k in 0..6 {
        let unit = Vec3::constant(std::array::from_fn(|r| if r == k % 3 { 1.0 } else { 0.0 }));
        let (moment, force) = if k < 3 { root.apply(&Vec3::zero(), &unit) } else { root.apply(&unit, &Vec3::zero()) };
        for r in 0..3 {
            m[r][k] = force.0[r].clone();
            m[3 + r][k] = moment.0[r].clone();
        }
    }
    for i in 0..n {
        let s = mb.bodies[i].joint.subspace();
        let (mut moment, mut force) = composite[i].apply(&s.angular(), &s.linear());
        m[6 + i][6 + i] = s.project(&moment, &force);
        let mut j = i;
        loop {
            (moment, force) = x[j].wrench_to_parent(&moment, &force);
            match mb.bodies[j].parent {
                Some(p) => {
                    j = p;
                    m[6 + j][6 + i] = mb.bodies[j].joint.subspace().project(&moment, &force);
                    m[6 + i][6 + j] = m[6 + j][6 + i].clone();
                }
                None => break,
            }
        }
        for r in 0..3 {
            m[r][6 + i] = force.0[r].clone();
            m[3 + r][6 + i] = moment.0[r].clone();
            m[6 + i][r] = force.0[r].clone();
            m[6 + i][3 + r] = moment.0[r].clone();
        }
    }
    for (i, b) in mb.bodies.iter().enumerate() {
        if b.armature != 0.0 {
            m[6 + i][6 + i] = m[6 + i][6 + i].clone() + S::from_f64(b.armature);
        }
    }
    m
}

/// Forward dynamics with the base unactuated: `v̇` solving
/// `M(q) v̇ = [0; τ] − b(q, v)` (Featherstone §9.4, the floating-base
/// equation of motion) by the pivot-free LDLᵀ of [`super::ldlt_solve`]
/// over `NV` in the reversed order ([`reversed`]): the base's spatial
/// acceleration in base axes (m/s², rad/s²), then the joints'.
pub fn forward_dynamics<S: Scalar>(mb: &MultiBody, q: &[S], v: &[S], tau: &[S]) -> Vec<S> {
    let m = mass_matrix(mb, q);
    // The bias b(q, v) = τ(q, v, 0), friction included.
    let b = rnea(mb, q, v, &vec![S::zero(); mb.nv()]);
    let mut rhs: Vec<S> =
        b.into_iter().enumerate().map(|(k, b)| if k < 6 { -b } else { tau[k - 6].clone() - b }).collect();
    rhs.reverse();
    let mut vd = ldlt_solve(&reversed(&m), &rhs);
    vd.reverse();
    vd
}

/// `M` with its rows and columns in the reverse order: every joint after
/// its descendants, and the base last. `M_ij` is zero unless one of `i`,
/// `j` is an ancestor of the other (the base is everyone's), so the LDLᵀ
/// of the reversed `M` has no fill-in (Featherstone §6.5, the LTDL
/// factorisation of a branched tree): its work grows with the depth of
/// the tree rather than as `NV³`, as the simplifier drops every product
/// of a structural zero. It is a symmetric permutation: the same solution.
pub fn reversed<S: Scalar>(m: &[Vec<S>]) -> Vec<Vec<S>> {
    let n = m.len();
    (0..n).map(|i| (0..n).map(|j| m[n - 1 - i][n - 1 - j].clone()).collect()).collect()
}

/// `M(q)⁻¹`, `NV × NV`, exactly symmetric: [`super::spd_inverse`] of the
/// reversed `M` ([`reversed`]), reversed back.
pub fn mass_matrix_inverse<S: Scalar>(mb: &MultiBody, q: &[S]) -> Vec<Vec<S>> {
    reversed(&super::spd_inverse(&reversed(&mass_matrix(mb, q))))
}

pub use super::se3::{difference, integrate, tangent_directions, tangent_vector};

/// Forward kinematics of a floating base: the tip frame in the *world*,
/// `ᵂT_tip = ᵂT_base(q) · ᵇT_tip(q_joints)` (the base pose of
/// [`base_pose`] times the fixed-base [`super::forward_kinematics`]), as a
/// row-major homogeneous matrix (m).
pub fn forward_kinematics<S: Scalar>(mb: &MultiBody, q: &[S]) -> [[S; 4]; 4] {
    let poses = super::body_poses(mb, &q[7..]);
    base_pose(q).then(&super::tip_pose(mb, &poses)).to_rows()
}

/// The tip's geometric Jacobian of a floating base, `6 × NV`: rows
/// `[v; ω]` of the tip origin in world axes (Pinocchio's
/// `LOCAL_WORLD_ALIGNED`), columns in the order of `v`. In base axes, the
/// base's linear velocity moves the tip as it is (`[I; 0]`), its angular
/// velocity as `[−[p]×; I]` (`p` the tip origin in the base frame), and
/// the joints as the fixed-base [`super::jacobian`]; every column is then
/// turned into the world by `R(q)`.
pub fn jacobian<S: Scalar>(mb: &MultiBody, q: &[S]) -> [Vec<S>; 6] {
    let qj = &q[7..];
    let p = super::tip_pose(mb, &super::body_poses(mb, qj)).trans;
    let joints = super::jacobian(mb, qj);
    let r = base_rotation(q);
    let mut jac: [Vec<S>; 6] = std::array::from_fn(|_| Vec::with_capacity(mb.nv()));
    for k in 0..mb.nv() {
        let (lin, ang) = match k {
            0..=2 => (unit(k), Vec3::zero()),
            3..=5 => (unit(k - 3).cross(&p), unit(k - 3)),
            _ => {
                let column = |rows: [usize; 3]| vec3(&rows.map(|row| joints[row][k - 6].clone()));
                (column([0, 1, 2]), column([3, 4, 5]))
            }
        };
        let (lin, ang) = (r.mul_vec(&lin), r.mul_vec(&ang));
        for i in 0..3 {
            jac[i].push(lin.0[i].clone());
            jac[3 + i].push(ang.0[i].clone());
        }
    }
    jac
}

fn unit<S: Scalar>(k: usize) -> Vec3<S> {
    Vec3::constant(std::array::from_fn(|i| if i == k { 1.0 } else { 0.0 }))
}
