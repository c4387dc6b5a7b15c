//! The UR10 state the benchmarks call the generated functions at, and one
//! call of each function by name. Shared by `examples/timing.rs` (timed
//! beside the generated C, `benches/c/run.sh`) and the root crate's
//! `benches/instructions.rs` (callgrind counts against a baseline).
#![allow(dead_code)]

use std::hint::black_box;
use ur10_generated as ur10;

pub const Q: [f64; 6] = [0.3, -1.1, 1.4, -0.7, 0.9, 0.2];
pub const QD: [f64; 6] = [0.5, -0.4, 0.8, 1.2, -0.9, 1.5];
pub const QDD: [f64; 6] = [1.0, -2.0, 3.0, -1.5, 2.5, -3.0];
pub const TAU: [f64; 6] = [20.0, -80.0, -30.0, 5.0, 2.0, 1.0];
/// A 2 kg payload: `[m, m·c, I about the tip origin]`, its centre 0.1 m out along the flange's z.
pub const PAYLOAD: [f64; 10] = [2.0, 0.0, 0.0, 0.2, 0.0283, 0.0, 0.0, 0.0283, 0.0, 0.0083];

/// `forward_kinematics(&Q)` (row-major, m), the pose the inverse kinematics solves.
pub const POSE: [[f64; 4]; 4] = [
    [0.8368506844399115, 0.20995408999910373, -0.5055691960999009, -0.8287309430339744],
    [-0.5447360614431372, 0.22784506974564583, -0.8070621088590519, -0.4879539135506759],
    [-0.05425454189162782, 0.9507922508546492, 0.30504186663289284, 0.4251507931827328],
    [0.0, 0.0, 0.0, 1.0],
];

/// The damping of `task_space_inertia_damped` (units of `J M⁻¹ Jᵀ`, see its doc).
pub const LAMBDA: f64 = 0.05;

/// A state in single precision.
pub fn f32s(x: [f64; 6]) -> [f32; 6] {
    x.map(|v| v as f32)
}

/// Four states, `[joint][lane]`, for the `x4` functions.
pub fn lanes(x: [f64; 6]) -> [[f64; 4]; 6] {
    x.map(|v| [v, v + 0.1, v - 0.2, v * 0.5])
}

/// Eight single-precision lanes: those of [`lanes`], then the same four
/// scaled by 1.01.
pub fn lanes8(x: [f64; 6]) -> [[f32; 8]; 6] {
    lanes(x).map(|l| core::array::from_fn(|k| (l[k % 4] * if k < 4 { 1.0 } else { 1.01 }) as f32))
}

/// One call of each function, by name, its result kept alive by `black_box`
/// (the first fourteen in the generated C's order; the inertial-parameter
/// functions, then the task-space ones, the inverse kinematics and the
/// eight-lane `f32::x8` batch, come last).
pub const CALLS: [(&str, fn()); 41] = [
    ("forward_kinematics", || {
        black_box(ur10::forward_kinematics(black_box(&Q)));
    }),
    ("jacobian", || {
        black_box(ur10::jacobian(black_box(&Q)));
    }),
    ("torques", || {
        black_box(ur10::torques(black_box(&Q), black_box(&QD), black_box(&QDD)));
    }),
    ("gravity", || {
        black_box(ur10::gravity(black_box(&Q)));
    }),
    ("mass_matrix", || {
        black_box(ur10::mass_matrix(black_box(&Q)));
    }),
    ("bias", || {
        black_box(ur10::bias(black_box(&Q), black_box(&QD)));
    }),
    ("forward_dynamics", || {
        black_box(ur10::forward_dynamics(black_box(&Q), black_box(&QD), black_box(&TAU)));
    }),
    ("torques_derivatives", || {
        black_box(ur10::torques_derivatives(black_box(&Q), black_box(&QD), black_box(&QDD)));
    }),
    ("forward_dynamics_derivatives", || {
        black_box(ur10::forward_dynamics_derivatives(black_box(&Q), black_box(&QD), black_box(&TAU)));
    }),
    ("mass_matrix_inverse", || {
        black_box(ur10::mass_matrix_inverse(black_box(&Q)));
    }),
    ("coriolis_matrix", || {
        black_box(ur10::coriolis_matrix(black_box(&Q), black_box(&QD)));
    }),
    ("jacobian_dot", || {
        black_box(ur10::jacobian_dot(black_box(&Q), black_box(&QD)));
    }),
    ("jacobian_dot_qd", || {
        black_box(ur10::jacobian_dot_qd(black_box(&Q), black_box(&QD)));
    }),
    ("all_terms", || {
        black_box(ur10::all_terms(black_box(&Q), black_box(&QD)));
    }),
    ("f32::torques", || {
        black_box(ur10::f32::torques(black_box(&f32s(Q)), black_box(&f32s(QD)), black_box(&f32s(QDD))));
    }),
    ("f32::mass_matrix", || {
        black_box(ur10::f32::mass_matrix(black_box(&f32s(Q))));
    }),
    ("f32::forward_dynamics", || {
        black_box(ur10::f32::forward_dynamics(black_box(&f32s(Q)), black_box(&f32s(QD)), black_box(&f32s(TAU))));
    }),
    ("x4::forward_kinematics", || {
        black_box(ur10::x4::forward_kinematics(black_box(&lanes(Q))));
    }),
    ("x4::jacobian", || {
        black_box(ur10::x4::jacobian(black_box(&lanes(Q))));
    }),
    ("x4::torques", || {
        black_box(ur10::x4::torques(black_box(&lanes(Q)), black_box(&lanes(QD)), black_box(&lanes(QDD))));
    }),
    ("x4::gravity", || {
        black_box(ur10::x4::gravity(black_box(&lanes(Q))));
    }),
    ("x4::mass_matrix", || {
        black_box(ur10::x4::mass_matrix(black_box(&lanes(Q))));
    }),
    ("x4::bias", || {
        black_box(ur10::x4::bias(black_box(&lanes(Q)), black_box(&lanes(QD))));
    }),
    ("x4::forward_dynamics", || {
        black_box(ur10::x4::forward_dynamics(black_box(&lanes(Q)), black_box(&lanes(QD)), black_box(&lanes(TAU))));
    }),
    ("sin_cos", || {
        black_box(ur10::sin_cos(black_box(Q[1])));
    }),
    ("regressor", || {
        black_box(ur10::regressor(black_box(&Q), black_box(&QD), black_box(&QDD)));
    }),
    ("base_regressor", || {
        black_box(ur10::base_regressor(black_box(&Q), black_box(&QD), black_box(&QDD)));
    }),
    ("torques_with_payload", || {
        black_box(ur10::torques_with_payload(black_box(&Q), black_box(&QD), black_box(&QDD), black_box(&PAYLOAD)));
    }),
    ("mass_matrix_with_payload", || {
        black_box(ur10::mass_matrix_with_payload(black_box(&Q), black_box(&PAYLOAD)));
    }),
    ("task_space_inertia", || {
        black_box(ur10::task_space_inertia(black_box(&Q)));
    }),
    ("task_space_inertia_damped", || {
        black_box(ur10::task_space_inertia_damped(black_box(&Q), black_box(LAMBDA)));
    }),
    ("task_space_terms", || {
        black_box(ur10::task_space_terms(black_box(&Q), black_box(&QD)));
    }),
    ("manipulability", || {
        black_box(ur10::manipulability(black_box(&Q)));
    }),
    ("x4::task_space_inertia", || {
        black_box(ur10::x4::task_space_inertia(black_box(&lanes(Q))));
    }),
    ("inverse_kinematics", || {
        black_box(ur10::inverse_kinematics(black_box(&POSE)));
    }),
    ("inverse_kinematics_closed_form", || {
        black_box(ur10::inverse_kinematics_closed_form(black_box(&POSE)));
    }),
    ("inverse_kinematics_near", || {
        black_box(ur10::inverse_kinematics_near(black_box(&POSE), black_box(&Q)));
    }),
    ("f32::x8::forward_kinematics", || {
        black_box(ur10::f32::x8::forward_kinematics(black_box(&lanes8(Q))));
    }),
    ("f32::x8::torques", || {
        black_box(ur10::f32::x8::torques(black_box(&lanes8(Q)), black_box(&lanes8(QD)), black_box(&lanes8(QDD))));
    }),
    ("f32::x8::mass_matrix", || {
        black_box(ur10::f32::x8::mass_matrix(black_box(&lanes8(Q))));
    }),
    ("f32::x8::forward_dynamics", || {
        black_box(ur10::f32::x8::forward_dynamics(
            black_box(&lanes8(Q)),
            black_box(&lanes8(QD)),
            black_box(&lanes8(TAU)),
        ));
    }),
];
