//! The joint-space terms of each joint's drive, added to the rigid-body
//! dynamics: friction and the reflected rotor inertia (armature). For
//! joint i with viscous friction `F_v`, Coulomb friction `F_c` and
//! armature `I_a` ([`crate::Body`]),
//!
//! - `τ_i += F_v q̇_i + F_c sign(q̇_i) + I_a q̈_i` (N·m; N for a prismatic joint),
//! - `M_ii += I_a` (kg·m²; kg),
//! - `T += ½ I_a q̇_i²` (J), the rotor's kinetic energy.
//!
//! `sign` is [`Scalar::sign`]: branch-free, and `sign(0) = 0`, so at
//! `q̇_i = 0` exactly there is no Coulomb term (and `g(q) = τ(q, 0, 0)`
//! has none). Its derivative is taken to be 0, so `∂τ_i/∂q̇_i` gains `F_v`.
//! A zero coefficient adds nothing at all, not even `+ 0`: a robot without
//! friction or armature traces exactly the rigid-body graph.

use crate::multibody::MultiBody;
use crate::scalar::Scalar;

/// Adds `F_v q̇_i + F_c sign(q̇_i) + I_a q̈_i` to each `tau[i]`.
pub fn add_joint_torques<S: Scalar>(mb: &MultiBody, qd: &[S], qdd: &[S], tau: &mut [S]) {
    for (i, b) in mb.bodies.iter().enumerate() {
        let mut t = tau[i].clone();
        if b.friction.viscous != 0.0 {
            t = t + S::from_f64(b.friction.viscous) * qd[i].clone();
        }
        if b.friction.coulomb != 0.0 {
            t = t + S::from_f64(b.friction.coulomb) * qd[i].sign();
        }
        if b.armature != 0.0 {
            t = t + S::from_f64(b.armature) * qdd[i].clone();
        }
        tau[i] = t;
    }
}

/// Adds each joint's armature `I_a` to the diagonal `M_ii` of a mass matrix.
pub fn add_armature<S: Scalar>(mb: &MultiBody, m: &mut [Vec<S>]) {
    for (i, b) in mb.bodies.iter().enumerate() {
        if b.armature != 0.0 {
            m[i][i] = m[i][i].clone() + S::from_f64(b.armature);
        }
    }
}

/// The rotors' kinetic energy `½ Σ_i I_a q̇_i²` (J), added to `energy`.
pub fn add_rotor_energy<S: Scalar>(mb: &MultiBody, qd: &[S], energy: S) -> S {
    mb.bodies
        .iter()
        .zip(qd)
        .filter(|(b, _)| b.armature != 0.0)
        .fold(energy, |e, (b, v)| e + S::from_f64(0.5 * b.armature) * v.clone() * v.clone())
}

/// The friction torques alone, `F_v q̇_i + F_c sign(q̇_i)` per joint: what
/// [`crate::algo::bias`] holds beyond the Coriolis matrix's `C q̇` and the
/// gravity `g`, `b = C q̇ + g + friction`.
pub fn friction_torques<S: Scalar>(mb: &MultiBody, qd: &[S]) -> Vec<S> {
    let mut tau = vec![S::zero(); mb.dof()];
    let zeros = vec![S::zero(); mb.dof()];
    add_joint_torques(mb, qd, &zeros, &mut tau);
    tau
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::description::{Description, Options};
    use crate::model::{Friction, Robot};

    fn ur10_with_drives() -> MultiBody {
        let mut mb = Description::from(&Robot::ur10()).multibody(&Options::default()).unwrap();
        for (i, b) in mb.bodies.iter_mut().enumerate() {
            b.friction = Friction { viscous: 0.5 * i as f64, coulomb: 1.0 + i as f64 };
            b.armature = if i % 2 == 0 { 0.25 } else { 0.0 };
        }
        mb
    }

    #[test]
    fn terms_per_joint() {
        let mb = ur10_with_drives();
        let qd = [0.3, -0.2, 0.0, 1.0, -0.0, 2.0];
        let qdd = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
        let mut tau = vec![10.0; 6];
        add_joint_torques(&mb, &qd, &qdd, &mut tau);
        // 10 + Fv q̇ + Fc sign(q̇) + Ia q̈: at q̇ = ±0 no Coulomb term.
        let want = [
            10.0 + 0.0 + 1.0 + 0.25,
            10.0 + 0.5 * -0.2 - 2.0,
            10.0 + 0.0 + 0.0 + 0.25 * 3.0,
            10.0 + 1.5 + 4.0,
            10.0 + 0.0 + 0.0 + 0.25 * 5.0,
            10.0 + 2.5 * 2.0 + 6.0,
        ];
        for i in 0..6 {
            assert!((tau[i] - want[i]).abs() < 1e-15, "joint {i}: {} vs {}", tau[i], want[i]);
        }
        let mut m = vec![vec![1.0; 6]; 6];
        add_armature(&mb, &mut m);
        assert_eq!(m[0][0], 1.25);
        assert_eq!(m[1][1], 1.0);
        assert_eq!(m[0][1], 1.0);
        let e = add_rotor_energy(&mb, &qd, 0.0);
        assert!((e - 0.125 * (0.09 + 0.0 + 0.0)).abs() < 1e-16, "{e}");
    }
}
