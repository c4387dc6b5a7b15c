//! The generated arm against values worked out by hand.
mod arm {
    include!(concat!(env!("OUT_DIR"), "/arm.rs"));
}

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
