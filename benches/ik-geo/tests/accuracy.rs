//! The ik-geo UR10 is kanegen's UR10: same forward kinematics, and every
//! exact ik-geo solution of `forward_kinematics(q)` reproduces the pose,
//! with `q` among them, on the benchmark's 1000 seeded configurations.
use ik_geo_bench::{accuracy, pose_error, poses, random_configurations, IkGeoUr10, NUM_POSES, SEED};

#[test]
fn ik_geo_fk_matches_kanegen() {
    let solver = IkGeoUr10::new();
    let qs = random_configurations(NUM_POSES, SEED);
    let worst = qs
        .iter()
        .map(|q| pose_error(&solver.forward_kinematics(q), &ur10_generated::forward_kinematics(q)))
        .fold(0.0, f64::max);
    assert!(worst < 1e-12, "ik-geo's FK differs from kanegen's by {worst:e}");
}

#[test]
fn ik_geo_solutions_reproduce_the_pose() {
    let solver = IkGeoUr10::new();
    let qs = random_configurations(NUM_POSES, SEED);
    let ps = poses(&qs);
    let acc = accuracy::check(&qs, &ps, |p| {
        solver.solve(p).into_iter().map(|(q, ls)| (core::array::from_fn(|i| q[i]), !ls)).collect()
    });
    println!("ik-geo: {acc}");
    assert!(acc.worst_pose_error < 1e-9, "{acc:?}");
    assert_eq!(acc.missed, 0, "{acc:?}");
    // Every pose has at least the branch it was made from; 8 at most.
    assert!(acc.valid >= NUM_POSES && acc.valid <= 8 * NUM_POSES, "{acc:?}");
}
