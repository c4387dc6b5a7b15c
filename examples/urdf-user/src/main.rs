// src/main.rs — the generated module, included; it needs no dependency, feature or #[allow]
#![forbid(unsafe_code)]
mod arm {
    include!(concat!(env!("OUT_DIR"), "/arm.rs"));
}

fn main() {
    let q = [0.0, 0.0, 0.0]; // both links horizontal, along +x
    let t = arm::forward_kinematics(&q);
    println!("{} joints {:?}; tool0 at ({:.3}, {:.3}, {:.3}) m", arm::DOF, arm::JOINT_NAMES, t[0][3], t[1][3], t[2][3]);
    println!("gravity torques {:.4?} N·m", arm::gravity(&q));
    println!("released from rest: q̈ = {:.4?} rad/s²", arm::forward_dynamics(&q, &[0.0; 3], &[0.0; 3]));
}
