//! The UR family's closed form: axes 2, 3, 4 parallel, axes 1–2 and 5–6
//! intersecting, so `p_12 = p_56 = 0` (IK-Geo's "three parallel axes" case,
//! Elias & Wen, arXiv 2211.05737, §IV).
//!
//! With `x = p_0T − o_1 − R_06 p_6T` (the point `o_5 = o_6`, from `o_1`),
//! `rot(h_1, −θ_1) x = R_12 p_23 + R_13 p_34 + R_14 p_45` and
//! `rot(h_1, −θ_1) R_06 = rot(h_2, θ_14) rot(h_5, θ_5) rot(h_6, θ_6)`,
//! `θ_14 = θ_2 ± θ_3 ± θ_4` (the signs of `h_3`, `h_4` against `h_2`):
//!
//! 1. θ₁ (shoulder, bit 0 of the slot): `h_2ᵀ rot(h_1, −θ_1) x = h_2ᵀ(p_23
//!    + p_34 + p_45)`, subproblem 4 ([`parts::first_joint`]);
//! 2. θ₁₄, θ₅ (wrist, bit 2), θ₆: three rotations in a row
//!    ([`parts::wrist`]);
//! 3. θ₃ (elbow, bit 1), θ₂: `rot(h_1, −θ_1) x − rot(h_2, θ_14) p_45 =
//!    rot(h_2, θ_2)(p_23 + rot(h_3, θ_3) p_34)` ([`parts::elbow`]);
//! 4. θ₄ = ±(θ₁₄ − θ₂ ∓ θ₃), as one `atan2` of the product of their
//!    `(cos, sin)` pairs ([`parts::turn`]): in `[−π, π]`, and no `sin`,
//!    `cos` of θ₂ or of the sum.

use super::geometry::{dot, Geometry};
use super::parts::{self, all_reached, joint_angle, rot_cs, turn, Wrist};
use super::subproblems::c;
use super::SLOTS;
use crate::scalar::Scalar;

/// The eight solutions, slot-major, then the eight reach indicators
/// ([`super::closed_form`]); slot `k = shoulder + 2·elbow + 4·wrist`.
pub fn solve<S: Scalar>(g: &Geometry, pose: &[S]) -> Vec<S> {
    let h = |i: usize| g.h(i);
    let t = parts::target(g, pose);
    let (p23, p34, p45) = (g.link(3), g.link(4), g.link(5));
    let d = dot(h(2), p23) + dot(h(2), p34) + dot(h(2), p45);
    let shoulder = parts::first_joint(h(1), h(2), &t.from_o1, d);
    let (s3, s4) = (dot(h(3), h(2)), dot(h(4), h(2)));
    let mut q = vec![S::zero(); SLOTS * 6];
    let mut reach = vec![S::zero(); SLOTS];
    for b0 in 0..2 {
        let theta1 = shoulder.pair.theta[b0].clone();
        let undo1 = rot_cs(h(1), &shoulder.cos_sin[b0], -1.0);
        let r = undo1.mul(&t.r06);
        let x = undo1.mul_vec(&t.from_o1);
        let (wrists, wrist_pair) = parts::wrist(h(2), h(5), h(6), &r);
        for (b2, Wrist { angles: [_, theta5, theta6], alpha_args }) in wrists.into_iter().enumerate() {
            let v = x.sub(&rot_cs(h(2), &alpha_args, 1.0).mul_vec(&c(p45)));
            let (elbow, theta2) = parts::elbow(h(2), h(3), p23, p34, &v);
            for b1 in 0..2 {
                let k = b0 + 2 * b1 + 4 * b2;
                let ((y2, x2), theta3) = (theta2[b1].clone(), elbow.pair.theta[b1].clone());
                let (cos3, sin3) = elbow.cos_sin[b1].clone();
                // e^{iθ₄} = (e^{iθ₁₄} e^{−iθ₂} e^{∓iθ₃})^{±1} e^{−i offset₄}.
                let rest = turn(&turn(&alpha_args, &(x2.clone(), -y2.clone())), &(cos3, -(S::from_f64(s3) * sin3)));
                let (c, s) = (g.offsets[3].cos(), g.offsets[3].sin());
                let (x4, y4) = turn(&(rest.0, S::from_f64(s4) * rest.1), &(S::from_f64(c), S::from_f64(-s)));
                let angles = [
                    joint_angle(theta1.clone(), g.offsets[0]),
                    joint_angle(y2.atan2(&x2), g.offsets[1]),
                    joint_angle(theta3, g.offsets[2]),
                    y4.atan2(&x4),
                    joint_angle(theta5.clone(), g.offsets[4]),
                    joint_angle(theta6.clone(), g.offsets[5]),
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
