//! Several frames at once ([`crate::Config::frames`]): the placement, the
//! geometric Jacobian and the classical acceleration `J̇ q̇` of each frame
//! of [`MultiBody::frames`], in order, from one pass over the bodies. The
//! single tip's [`super::forward_kinematics`], [`super::jacobian`] and
//! [`super::jacobian_dot_qd`] are the same formulas at one point
//! ([`jacobian_at`], [`point_acceleration`]).
//!
//! A frame on a link fixed to the base has a constant placement, a zero
//! Jacobian and a zero acceleration (on a fixed base).
//!
//! On a floating base ([`crate::multibody::Root::Free`]) the three are in
//! the *world* (Pinocchio's `LOCAL_WORLD_ALIGNED`): the placement
//! `ᵂT_frame = ᵂT_base(q) · ᵇT_frame`, the Jacobian's `NV` columns the
//! base's six (`v` in base axes, [`super::floating::jacobian`]'s
//! convention) then the joints', each turned into world axes by `R(q)`,
//! and `J̇ v` the classical acceleration of the frame origin in world axes
//! at `v̇ = 0` (the base's spatial acceleration zero, so its origin's
//! classical acceleration is `ω × v`).

use super::floating::{base_pose, base_rotation};
use super::{body_poses, forward_pass, forward_pass_from, local_transforms, BodyMotion, Pose};
use crate::math::{Mat3, Vec3};
use crate::multibody::MultiBody;
use crate::scalar::Scalar;

/// The number of columns of every Jacobian, [`super::jacobian`]'s and
/// [`frame_jacobians`]' (one per velocity, `NV`: the joint rates, after
/// the base twist's six for a floating base).
pub fn jacobian_columns(mb: &MultiBody) -> usize {
    mb.nv()
}

/// The geometric Jacobian of the point `point` (base-frame coordinates, m)
/// of body `body`, with `poses` the bodies' poses ([`body_poses`]): rows
/// `[v; ω]`, base-frame axes; column j is `[y + z × (point − o_j); z]` for
/// each joint j on the path to `body` (zero for the others).
pub fn jacobian_at<S: Scalar>(mb: &MultiBody, poses: &[Pose<S>], body: usize, point: &Vec3<S>) -> [Vec<S>; 6] {
    let mut jac: [Vec<S>; 6] = std::array::from_fn(|_| vec![S::zero(); mb.dof()]);
    for j in mb.path_to(body) {
        let s = mb.bodies[j].joint.subspace();
        let ang = poses[j].rot.mul_vec(&s.angular());
        let lin = poses[j].rot.mul_vec(&s.linear()).add(&ang.cross(&point.sub(&poses[j].trans)));
        for k in 0..3 {
            jac[k][j] = lin.0[k].clone();
            jac[k + 3][j] = ang.0[k].clone();
        }
    }
    jac
}

/// The classical acceleration `p̈ = v̇ + ω̇ × r + ω × (ω × r)` (m/s², body
/// axes) of the point `r` (m, in the body frame) of a body with motion `m`
/// (body axes).
pub fn point_acceleration<S: Scalar>(m: &BodyMotion<S>, r: [f64; 3]) -> Vec3<S> {
    super::point_acceleration_of(&m.w, &m.wd, &m.vd, &Vec3::constant(r))
}

/// `[R p̈; R ω̇]`: a body's point acceleration `linear` ([`point_acceleration`])
/// and angular acceleration `m.wd`, turned into the base frame by the body's
/// rotation `rot`.
pub fn in_base_axes<S: Scalar>(m: &BodyMotion<S>, linear: &Vec3<S>, rot: &Mat3<S>) -> [S; 6] {
    let (lin, ang) = (rot.mul_vec(linear), rot.mul_vec(&m.wd));
    std::array::from_fn(|k| if k < 3 { lin.0[k].clone() } else { ang.0[k - 3].clone() })
}

/// Each frame's pose in the base frame, as [`super::forward_kinematics`]
/// returns the tip's: a row-major homogeneous matrix (rotation; translation
/// in m).
/// On a floating base, in the world (`ᵂT_base(q)` first).
pub fn frame_placements<S: Scalar>(mb: &MultiBody, q: &[S]) -> Vec<[[S; 4]; 4]> {
    if mb.is_floating() {
        let base = base_pose(q);
        let poses = body_poses(mb, &q[7..]);
        return frame_poses(mb, &poses).iter().map(|p| base.then(p).to_rows()).collect();
    }
    let poses = body_poses(mb, q);
    frame_poses(mb, &poses).iter().map(Pose::to_rows).collect()
}

fn frame_poses<S: Scalar>(mb: &MultiBody, poses: &[Pose<S>]) -> Vec<Pose<S>> {
    mb.frames
        .iter()
        .map(|f| match f.body {
            Some(b) => poses[b].then(&Pose::constant(&f.placement)),
            None => Pose::constant(&f.placement),
        })
        .collect()
}

/// Each frame's geometric Jacobian, as [`super::jacobian`] gives the tip's:
/// rows `[v; ω]` (m/s, rad/s per unit joint rate), origin at the frame's
/// origin, base-frame axes, one column per joint. On a floating base,
/// world axes and `NV` columns ([`floating_jacobians`]).
pub fn frame_jacobians<S: Scalar>(mb: &MultiBody, q: &[S]) -> Vec<[Vec<S>; 6]> {
    if mb.is_floating() {
        return floating_jacobians(mb, q);
    }
    let poses = body_poses(mb, q);
    mb.frames
        .iter()
        .zip(frame_poses(mb, &poses))
        .map(|(f, pose)| match f.body {
            Some(b) => jacobian_at(mb, &poses, b, &pose.trans),
            None => std::array::from_fn(|_| vec![S::zero(); jacobian_columns(mb)]),
        })
        .collect()
}

/// `J̇ q̇` of each frame, as [`super::jacobian_dot_qd`] gives the tip's: the
/// classical acceleration `[p̈; ω̇]` of the frame's origin at `q̈ = 0` (m/s²,
/// rad/s², base axes), without gravity. One forward pass serves all frames.
/// On a floating base, world axes ([`floating_jacobians_dot_v`]).
pub fn frame_jacobians_dot_v<S: Scalar>(mb: &MultiBody, q: &[S], qd: &[S]) -> Vec<[S; 6]> {
    if mb.is_floating() {
        return floating_jacobians_dot_v(mb, q, qd);
    }
    let x = local_transforms(mb, q);
    let zeros = vec![S::zero(); mb.dof()];
    let motion = forward_pass(mb, &x, qd, &zeros, Vec3::zero());
    let poses = body_poses(mb, q);
    mb.frames
        .iter()
        .map(|f| match f.body {
            Some(b) => in_base_axes(&motion[b], &point_acceleration(&motion[b], f.placement.trans), &poses[b].rot),
            None => std::array::from_fn(|_| S::zero()),
        })
        .collect()
}

/// The frame Jacobians of a floating base, `6 × NV` each: rows `[v; ω]` of
/// the frame origin in world axes (Pinocchio's `getFrameJacobian(…,
/// LOCAL_WORLD_ALIGNED)`), columns in the order of `v`. In base axes, the
/// base's linear velocity moves the point `p` (base frame) as it is
/// (`[I; 0]`), its angular velocity as `[−[p]×; I]`, the joints as
/// [`jacobian_at`]; every column is then turned into the world by `R(q)`.
pub fn floating_jacobians<S: Scalar>(mb: &MultiBody, q: &[S]) -> Vec<[Vec<S>; 6]> {
    let qj = &q[7..];
    let poses = body_poses(mb, qj);
    let r = base_rotation(q);
    mb.frames
        .iter()
        .zip(frame_poses(mb, &poses))
        .map(|(f, pose)| {
            let p = &pose.trans;
            let joints = match f.body {
                Some(b) => jacobian_at(mb, &poses, b, p),
                None => std::array::from_fn(|_| vec![S::zero(); mb.dof()]),
            };
            let mut jac: [Vec<S>; 6] = std::array::from_fn(|_| Vec::with_capacity(mb.nv()));
            for k in 0..mb.nv() {
                let (lin, ang) = match k {
                    0..=2 => (unit(k), Vec3::zero()),
                    3..=5 => (unit(k - 3).cross(p), unit(k - 3)),
                    _ => {
                        let column = |rows: [usize; 3]| Vec3(rows.map(|row| joints[row][k - 6].clone()));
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
        })
        .collect()
}

fn unit<S: Scalar>(k: usize) -> Vec3<S> {
    Vec3::constant(std::array::from_fn(|i| if i == k { 1.0 } else { 0.0 }))
}

/// `J̇ v` of each frame of a floating base: the classical acceleration
/// `[p̈; ω̇]` of the frame origin at `v̇ = 0`, world axes, without gravity
/// (m/s², rad/s²). The base's spatial acceleration is zero, so its origin's
/// classical acceleration is `ω × v` (base axes); one forward pass
/// ([`forward_pass_from`]) carries it to every body, and each frame's
/// [`point_acceleration`] is turned into the world by `R(q)`.
pub fn floating_jacobians_dot_v<S: Scalar>(mb: &MultiBody, q: &[S], v: &[S]) -> Vec<[S; 6]> {
    let (qj, vj) = (&q[7..], &v[6..]);
    let x = local_transforms(mb, qj);
    let lin = Vec3([v[0].clone(), v[1].clone(), v[2].clone()]);
    let ang = Vec3([v[3].clone(), v[4].clone(), v[5].clone()]);
    let vd = ang.cross(&lin);
    let root = BodyMotion { w: ang, wd: Vec3::zero(), v: lin.clone(), vd, vc: lin, vcd: Vec3::zero() };
    let zeros = vec![S::zero(); mb.dof()];
    let motion = forward_pass_from(mb, &x, vj, &zeros, &root);
    let poses = body_poses(mb, qj);
    let r = base_rotation(q);
    mb.frames
        .iter()
        .map(|f| {
            let (lin, ang) = match f.body {
                Some(b) => {
                    let m = &motion[b];
                    let rot = &poses[b].rot;
                    (rot.mul_vec(&point_acceleration(m, f.placement.trans)), rot.mul_vec(&m.wd))
                }
                None => (point_acceleration(&root, f.placement.trans), root.wd.clone()),
            };
            let (lin, ang) = (r.mul_vec(&lin), r.mul_vec(&ang));
            std::array::from_fn(|k| if k < 3 { lin.0[k].clone() } else { ang.0[k - 3].clone() })
        })
        .collect()
}
