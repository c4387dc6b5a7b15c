//! The generated UR10's inverse kinematics (`ur10-generated`, closed form,
//! UR family) on seeded random poses: FK(IK(FK(q))) = FK(q), q among the
//! valid slots, `_near` returns q from a nearby seed, `f32` to 1e-4 m, and
//! finite output at singular poses.
use crate::common::nan_max;
use kanegen::codegen::rng::SplitMix64;
use kanegen::ur10;
use std::f64::consts::PI;

/// The largest entry difference of two poses (m for the translation,
/// dimensionless for the rotation entries).
fn pose_error(a: &[[f64; 4]; 4], b: &[[f64; 4]; 4]) -> f64 {
    (0..3).flat_map(|r| (0..4).map(move |c| (r, c))).map(|(r, c)| (a[r][c] - b[r][c]).abs()).fold(0.0, nan_max)
}

/// The largest joint difference, modulo 2π.
fn angle_error(a: &[f64; 6], b: &[f64; 6]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y + PI).rem_euclid(2.0 * PI) - PI).map(f64::abs).fold(0.0, nan_max)
}

/// A pose away from the UR10's singularities: the sines of the elbow (q3)
/// and wrist (q5) angles at least 1e-3 in magnitude, and the wrist centre
/// at least 1e-3 m off axis 1 (σ_min/σ_max ≥ 1e-3 is implied on this arm).
fn regular(q: &[f64; 6]) -> bool {
    let t = ur10::forward_kinematics(q);
    // The wrist centre: the tip moved back along its z axis by d6 = 0.0922 m.
    let (wx, wy) = (t[0][3] - 0.0922 * t[0][2], t[1][3] - 0.0922 * t[1][2]);
    q[2].sin().abs() >= 1e-3 && q[4].sin().abs() >= 1e-3 && wx.hypot(wy) >= 1e-3
}

#[test]
fn round_trip_on_random_poses() {
    let mut rng = SplitMix64::new(20);
    let (mut worst_pose, mut worst_q, mut rejected, mut errors) = (0.0f64, 0.0f64, 0, Vec::new());
    for _ in 0..100_000 {
        let q: [f64; 6] = rng.array(PI);
        if !regular(&q) {
            rejected += 1;
            continue;
        }
        let pose = ur10::forward_kinematics(&q);
        let s = ur10::inverse_kinematics(&pose);
        let mut nearest = f64::INFINITY;
        for k in 0..8 {
            assert_eq!(s.valid[k], s.status[k] == ur10::IkStatus::Valid);
            assert!(s.q[k].iter().all(|x| x.is_finite()), "slot {k} not finite at q = {q:?}");
            if s.valid[k] {
                let e = pose_error(&ur10::forward_kinematics(&s.q[k]), &pose);
                worst_pose = worst_pose.max(e);
                errors.push(e);
                nearest = nearest.min(angle_error(&s.q[k], &q));
            }
        }
        worst_q = worst_q.max(nearest);
    }
    errors.sort_by(f64::total_cmp);
    let median = errors.get(errors.len() / 2).copied().unwrap_or(f64::NAN);
    eprintln!(
        "UR10 IK: {} solutions, pose error worst {worst_pose:e}, median {median:e}; q found to {worst_q:e}; \
         {rejected} near-singular draws redrawn",
        errors.len()
    );
    assert!(worst_pose <= 1e-12, "FK(IK(x)) off x by {worst_pose:e}");
    assert!(worst_q <= 1e-9, "q not among the valid solutions: {worst_q:e}");
}

#[test]
fn near_returns_the_solution_nearest_the_seed() {
    let mut rng = SplitMix64::new(21);
    let dist = |a: &[f64; 6], b: &[f64; 6]| a.iter().zip(b).map(|(x, y)| (x - y).powi(2)).sum::<f64>();
    let (mut same, mut tested) = (0, 0);
    for _ in 0..10_000 {
        let q: [f64; 6] = rng.array(PI);
        if !regular(&q) {
            continue;
        }
        let pose = ur10::forward_kinematics(&q);
        tested += 1;
        let seed: [f64; 6] = std::array::from_fn(|i| q[i] + rng.uniform(-0.05, 0.05));
        let (found, ok) = ur10::inverse_kinematics_near(&pose, &seed);
        assert!(ok);
        assert!(pose_error(&ur10::forward_kinematics(&found), &pose) <= 1e-12);
        // Nearest: no farther from the seed than q itself (q is one solution).
        assert!(dist(&found, &seed) <= dist(&q, &seed) + 1e-12, "near({seed:?}) = {found:?}, q = {q:?}");
        same += usize::from(found.iter().zip(&q).all(|(a, b)| (a - b).abs() <= 1e-9));
    }
    // Only where two branches are within 0.05 rad (an almost straight elbow
    // or wrist) can another one be nearer the seed than q.
    assert!(same * 100 >= tested * 99, "q itself found for {same} of {tested} seeds");
}

#[test]
fn f32_round_trip_to_1e_4_m() {
    let mut rng = SplitMix64::new(22);
    let mut worst = 0.0f64;
    for _ in 0..10_000 {
        let q: [f64; 6] = rng.array(PI);
        if !regular(&q) {
            continue;
        }
        let pose = ur10::forward_kinematics(&q).map(|row| row.map(|x| x as f32));
        let s = ur10::f32::inverse_kinematics(&pose);
        for k in (0..8).filter(|k| s.valid[*k]) {
            let back = ur10::f32::forward_kinematics(&s.q[k]);
            let e = (0..3).map(|r| (f64::from(back[r][3]) - f64::from(pose[r][3])).abs()).fold(0.0, nan_max);
            worst = worst.max(e);
        }
    }
    eprintln!("UR10 f32 IK: worst position round trip {worst:e} m");
    assert!(worst <= 1e-4, "f32 round trip {worst:e} m");
}

#[test]
fn singular_poses_give_finite_slots_that_reproduce_the_pose_or_are_flagged() {
    let mut rng = SplitMix64::new(23);
    for case in 0..3000 {
        let mut q: [f64; 6] = rng.array(PI);
        match case % 3 {
            0 => q[4] = [0.0, 1e-9, PI][case % 9 / 3],    // wrist: joint 6 free
            1 => q[2] = [0.0, 1e-9, -1e-9][case % 9 / 3], // straight elbow
            _ => {
                // Wrist centre on axis 1: solve q2 so that the arm points along z0.
                q[1] = -PI / 2.0;
                q[2] = 0.0;
                q[3] = [0.0, PI / 2.0, -PI / 2.0][case % 9 / 3];
            }
        }
        let pose = ur10::forward_kinematics(&q);
        let s = ur10::inverse_kinematics(&pose);
        for k in 0..8 {
            assert!(s.q[k].iter().all(|x| x.is_finite()), "case {case} slot {k}: {:?}", s.q[k]);
            if s.valid[k] {
                let e = pose_error(&ur10::forward_kinematics(&s.q[k]), &pose);
                assert!(e <= 1e-9, "case {case} (q = {q:?}) slot {k} valid but off by {e:e}");
            }
        }
    }
}

#[test]
fn unreachable_and_non_finite_poses_flag_every_slot() {
    let mut far = ur10::forward_kinematics(&[0.0; 6]);
    far[0][3] = 5.0;
    let s = ur10::inverse_kinematics(&far);
    assert!(s.status.iter().all(|st| *st == ur10::IkStatus::Unreachable), "{:?}", s.status);
    assert!(s.q.iter().flatten().all(|x| x.is_finite()));
    let mut nan = far;
    nan[1][3] = f64::NAN;
    let s = ur10::inverse_kinematics(&nan);
    assert!(s.valid.iter().all(|v| !v), "a NaN pose has no valid slot: {:?}", s.status);
    let (_, ok) = ur10::inverse_kinematics_near(&nan, &[0.0; 6]);
    assert!(!ok);
}
