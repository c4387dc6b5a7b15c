//! Uses the functions kanegen generated from `arm.urdf` at build time.
#![forbid(unsafe_code)]

// A binary uses only some of the generated functions.
#[allow(dead_code)]
mod arm {
    include!(concat!(env!("OUT_DIR"), "/arm.rs"));
}

fn main() {
    println!("{} joints: {:?}", arm::DOF, arm::JOINT_NAMES);
    let q = [0.0, 0.0, 0.0]; // both links horizontal, along +x
    let t = arm::forward_kinematics(&q);
    println!("tool0 at ({:.3}, {:.3}, {:.3}) m", t[0][3], t[1][3], t[2][3]);
    let g = arm::gravity(&q);
    println!("gravity torques {g:.4?} N·m");
    let tau = arm::torques(&q, &[0.0, 0.5, -0.5], &[1.0, 0.0, 0.0]);
    println!("torques {tau:.4?} N·m");
    let qdd = arm::forward_dynamics(&q, &[0.0; 3], &[0.0; 3]);
    println!("released from rest it accelerates {qdd:.4?} rad/s²");
}

#[cfg(test)]
mod tests {
    use super::arm;

    #[test]
    fn horizontal_arm_by_hand() {
        // Both links horizontal: tool0 at (1.0, 0, 0.2); the shoulder holds
        // m_u g l/2 + m_l g (l + l/2) and the elbow m_l g l/2 about −y,
        // lifting the arm: τ = +(2·0.25 + 1·0.75)·9.81 and +1·0.25·9.81.
        let t = arm::forward_kinematics(&[0.0; 3]);
        assert!((t[0][3] - 1.0).abs() < 1e-15 && t[1][3].abs() < 1e-15 && (t[2][3] - 0.2).abs() < 1e-15);
        let g = arm::gravity(&[0.0; 3]);
        assert!(g[0].abs() < 1e-12);
        assert!((g[1] - 1.25 * 9.81).abs() < 1e-12, "{g:?}");
        assert!((g[2] - 0.25 * 9.81).abs() < 1e-12, "{g:?}");
    }
}
