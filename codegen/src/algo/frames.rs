//! Several frames at once ([`crate::Config::frames`]): the placement, the
//! geometric Jacobian and the classical acceleration `J̇ q̇` of each frame
//! of [`MultiBody::frames`], in order, from one pass over the bodies. The
//! single tip's [`super::forward_kinematics`], [`super::jacobian`] and
//! [`super::jacobian_dot_qd`] are the same formulas at one point
//! ([`jacobian_at`], [`point_acceleration`]).
//!
//! A frame on a link fixed to the base has a constant placement, a zero
//! Jacobian and a zero acceleration.

use super::{body_poses, forward_pass, local_transforms, BodyMotion, Pose};
use crate::math::{Mat3, Vec3};
use crate::multibody::MultiBody;
use crate::scalar::Scalar;

/// The number of columns of every Jacobian, [`super::jacobian`]'s and
/// [`frame_jacobians`]' (one per joint rate).
pub fn jacobian_columns(mb: &MultiBody) -> usize {
    mb.dof()
}

/// The geometric Jacobian of the point `point` (base-frame coordinates, m)
/// of body `body`, with `poses` the bodies' poses ([`body_poses`]): rows
/// `[v; ω]`, base-frame axes; column j is `[y + z × (point − o_j); z]` for
/// each joint j on the path to `body` (zero for the others).
pub fn jacobian_at<S: Scalar>(mb: &MultiBody, poses: &[Pose<S>], body: usize, point: &Vec3<S>) -> [Vec<S>; 6] {
    let mut jac: [Vec<S>; 6] = std::array::from_fn(|_| vec![S::zero(); jacobian_columns(mb)]);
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
    let r = Vec3::constant(r);
    m.vd.add(&m.wd.cross(&r)).add(&m.w.cross(&m.w.cross(&r)))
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
pub fn frame_placements<S: Scalar>(mb: &MultiBody, q: &[S]) -> Vec<[[S; 4]; 4]> {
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
/// origin, base-frame axes, one column per joint.
pub fn frame_jacobians<S: Scalar>(mb: &MultiBody, q: &[S]) -> Vec<[Vec<S>; 6]> {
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
pub fn frame_jacobians_dot_v<S: Scalar>(mb: &MultiBody, q: &[S], qd: &[S]) -> Vec<[S; 6]> {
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
