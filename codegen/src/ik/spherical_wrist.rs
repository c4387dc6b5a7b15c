//! The spherical wrist's closed form (Pieper's case): axes 4, 5, 6 meet in
//! the wrist centre `c = o_4 = o_5 = o_6`, and axes 2 and 3 are parallel
//! (IK-Geo's "spherical wrist, two parallel" case, Elias & Wen, arXiv
//! 2211.05737, §IV). The position of `c` fixes θ₁, θ₂, θ₃; the rotation
//! left, `R_36 = R_03ᵀ R_06`, fixes θ₄, θ₅, θ₆. With `x = p_0T − o_1 −
//! R_06 p_6T = c − o_1`, `rot(h_1, −θ_1) x = p_12 + R_12 (p_23 + R_23 p_34)`:
//!
//! 1. θ₁ (shoulder, bit 0 of the slot): `h_2ᵀ rot(h_1, −θ_1) x = h_2ᵀ(p_12
//!    + p_23 + p_34)`, subproblem 4 ([`parts::first_joint`]);
//! 2. θ₃ (elbow, bit 1), θ₂: `rot(h_1, −θ_1) x − p_12 = rot(h_2, θ_2)(p_23
//!    + rot(h_3, θ_3) p_34)` ([`parts::elbow`]);
//! 3. θ₄, θ₅ (wrist, bit 2), θ₆: `rot(h_4, θ_4) rot(h_5, θ_5) rot(h_6, θ_6)
//!    = R_36` ([`parts::wrist`]).

use super::geometry::{dot, Geometry};
use super::parts::{self, all_reached, joint_angle, rot_cs, Wrist};
use super::subproblems::{c, unit};
use super::SLOTS;
use crate::scalar::Scalar;

/// The eight solutions, slot-major, then the eight reach indicators
/// ([`super::closed_form`]); slot `k = shoulder + 2·elbow + 4·wrist`.
pub fn solve<S: Scalar>(g: &Geometry, pose: &[S]) -> Vec<S> {
    let h = |i: usize| g.h(i);
    let t = parts::target(g, pose);
    let (p12, p23, p34) = (g.link(2), g.link(3), g.link(4));
    let d = dot(h(2), p12) + dot(h(2), p23) + dot(h(2), p34);
    let shoulder = parts::first_joint(h(1), h(2), &t.from_o1, d);
    let mut q = vec![S::zero(); SLOTS * 6];
    let mut reach = vec![S::zero(); SLOTS];
    for b0 in 0..2 {
        let theta1 = shoulder.pair.theta[b0].clone();
        let undo1 = rot_cs(h(1), &shoulder.cos_sin[b0], -1.0);
        let v = undo1.mul_vec(&t.from_o1).sub(&c(p12));
        let (elbow, theta2) = parts::elbow(h(2), h(3), p23, p34, &v);
        for b1 in 0..2 {
            let (y2, x2) = theta2[b1].clone();
            let (theta2, theta3) = (y2.atan2(&x2), elbow.pair.theta[b1].clone());
            let undo3 = rot_cs(h(3), &elbow.cos_sin[b1], -1.0).mul(&rot_cs(h(2), &unit(&y2, &x2), -1.0)).mul(&undo1);
            let r36 = undo3.mul(&t.r06);
            let (wrists, wrist_pair) = parts::wrist(h(4), h(5), h(6), &r36);
            for (b2, Wrist { angles: [theta4, theta5, theta6], .. }) in wrists.into_iter().enumerate() {
                let k = b0 + 2 * b1 + 4 * b2;
                let angles = [
                    joint_angle(theta1.clone(), g.offsets[0]),
                    joint_angle(theta2.clone(), g.offsets[1]),
                    joint_angle(theta3.clone(), g.offsets[2]),
                    joint_angle(theta4, g.offsets[3]),
                    joint_angle(theta5, g.offsets[4]),
                    joint_angle(theta6, g.offsets[5]),
                ];
                q[6 * k..6 * k + 6].clone_from_slice(&angles);
                let mut pairs = vec![&shoulder.pair, &elbow.pair];
                pairs.extend(wrist_pair.as_ref());
                reach[k] = all_reached(&pairs);
            }
        }
    }
    q.extend(reach);
    q
}
