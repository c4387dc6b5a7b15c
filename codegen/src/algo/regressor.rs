//! The joint-torque regressor: the dynamics are linear in the inertial
//! parameters, `τ = Y(q, q̇, q̈) π` (Atkeson, An & Hollerbach, *Int. J.
//! Robot. Res.* 5(3), 1986; Khalil & Dombre, *Modeling, Identification and
//! Control of Robots*, §14.2), with `π` the standard parameters of
//! [`crate::parameters`].

use super::{forward_pass, local_transforms, minus_gravity, Pose};
use crate::inertia::SpatialInertia;
use crate::math::Vec3;
use crate::multibody::MultiBody;
use crate::scalar::Scalar;

/// Joint `i`'s motion axis `(angular, linear)` seen from another body's frame.
type Axis<S> = (usize, Vec3<S>, Vec3<S>);

/// A motion `(ω, v)` (angular, linear at the origin) of the parent frame,
/// seen from the child frame at `x`: `ω' = Rᵀ ω`, `v' = Rᵀ (v + ω × p)`
/// (the forward pass's eq. 5).
fn motion_to_child<S: Scalar>(x: &Pose<S>, w: &Vec3<S>, v: &Vec3<S>) -> (Vec3<S>, Vec3<S>) {
    (x.rot.tr_mul_vec(w), x.rot.tr_mul_vec(&v.add(&w.cross(&x.trans))))
}

/// The regressor `Y` (`dof` rows, `10 · dof` columns): `τ = Y π` for the
/// rigid-body torques of [`super::rnea`] with any parameters `π` (the
/// model's own, [`crate::parameters::standard_parameters`], give its
/// torques; friction and armature are not inertial parameters and are not in `Y`).
///
/// Body j's inertial wrench is linear in its parameters, `w_j = A_j(ω_j, ω̇_j, v̇_j) π_j`,
/// and joint i carries the wrenches of its subtree, so
///
/// `Y_{i, j} = (X_{j←i} S_i)ᵀ A_j` for every body j in the subtree of i,
///
/// where `X_{j←i} S_i` is joint i's motion axis seen from body j's link
/// frame (carried down the path by `motion_to_child`) and column `k` of
/// `A_j` is the wrench of the unit parameter `e_k` in the link frame
/// ([`SpatialInertia::inertial_wrench`], Khalil's form about the origin),
/// from the link frame's motion. Entries for bodies outside the subtree are zero.
pub fn regressor<S: Scalar>(mb: &MultiBody, q: &[S], qd: &[S], qdd: &[S]) -> Vec<Vec<S>> {
    let n = mb.dof();
    let x = local_transforms(mb, q);
    let motion = forward_pass(mb, &x, qd, qdd, minus_gravity(mb));
    let mut y = vec![vec![S::zero(); 10 * n]; n];
    // axes[j] = every ancestor i's axis X_{j←i} S_i in body j's frame, with i.
    let mut axes: Vec<Vec<Axis<S>>> = Vec::with_capacity(n);
    for (j, b) in mb.bodies.iter().enumerate() {
        let s = b.joint.subspace();
        let mut own: Vec<Axis<S>> = match b.parent {
            Some(p) => axes[p]
                .iter()
                .map(|(i, w, v)| {
                    let (w, v) = motion_to_child(&x[j], w, v);
                    (*i, w, v)
                })
                .collect(),
            None => Vec::new(),
        };
        own.push((j, s.angular(), s.linear()));
        axes.push(own);
    }
    for (j, b) in mb.bodies.iter().enumerate() {
        // The link frame F: its motion and every axis, seen from it.
        let frame = Pose::<S>::constant(&b.frame);
        let m = &motion[j];
        let (w, wd) = (frame.rot.tr_mul_vec(&m.w), frame.rot.tr_mul_vec(&m.wd));
        let p = &frame.trans;
        let vd = frame.rot.tr_mul_vec(&super::point_acceleration_of(&m.w, &m.wd, &m.vd, p));
        let seen: Vec<Axis<S>> = axes[j]
            .iter()
            .map(|(i, a, l)| {
                let (a, l) = motion_to_child(&frame, a, l);
                (*i, a, l)
            })
            .collect();
        for k in 0..10 {
            let unit: Vec<S> = (0..10).map(|e| S::from_f64(if e == k { 1.0 } else { 0.0 })).collect();
            let (moment, force) = SpatialInertia::from_parameters(&unit).inertial_wrench(&w, &wd, &vd);
            for (i, a, l) in &seen {
                y[*i][10 * j + k] = a.dot(&moment) + l.dot(&force);
            }
        }
    }
    y
}
