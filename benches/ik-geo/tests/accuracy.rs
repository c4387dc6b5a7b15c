//! The ik-geo UR10 is kanegen's UR10: same forward kinematics. On the
//! benchmark's 1000 seeded configurations, every solution of
//! `forward_kinematics(q)` that a solver calls valid (ik-geo: exact, not
//! least squares; kanegen: a valid or a reached slot) reproduces the pose
//! to 1e-9, and `q` is among them to 1e-9 rad.
use ik_geo_bench::{accuracy, angle_distance, pose_error, poses, random_configurations, IkGeoUr10, NUM_POSES, SEED};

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

#[test]
fn kanegen_solutions_reproduce_the_pose() {
    let qs = random_configurations(NUM_POSES, SEED);
    let ps = poses(&qs);
    let acc = accuracy::check(&qs, &ps, |p| {
        let s = ur10_generated::inverse_kinematics(p);
        s.q.into_iter().zip(s.valid).collect()
    });
    println!("kanegen inverse_kinematics: {acc}");
    assert!(acc.worst_pose_error < 1e-9, "{acc:?}");
    assert_eq!(acc.missed, 0, "{acc:?}");
    assert!(acc.valid >= NUM_POSES, "{acc:?}");
    assert_eq!(acc.valid + acc.invalid, 8 * NUM_POSES, "{acc:?}");
    let raw = accuracy::check(&qs, &ps, |p| {
        let (q, reach) = ur10_generated::inverse_kinematics_closed_form(p);
        q.into_iter().zip(reach.map(|r| r >= 0.5)).collect()
    });
    println!("kanegen inverse_kinematics_closed_form: {raw}");
    assert!(raw.worst_pose_error < 1e-9, "{raw:?}");
    assert_eq!(raw.missed, 0, "{raw:?}");
    // The limits (±2π) take no slot away; duplicates are reached slots.
    assert!(raw.valid >= acc.valid, "{raw:?} against {acc:?}");
}

/// The two solvers find the same solutions: each valid kanegen slot is an
/// exact ik-geo solution and each exact ik-geo solution a valid kanegen
/// slot, to 1e-9 rad modulo 2π.
#[test]
fn both_solvers_find_the_same_solutions() {
    let solver = IkGeoUr10::new();
    let qs = random_configurations(NUM_POSES, SEED);
    let (mut unmatched, mut worst) = (0usize, 0.0f64);
    for p in poses(&qs) {
        let kg: Vec<_> = {
            let s = ur10_generated::inverse_kinematics(&p);
            s.q.into_iter().zip(s.valid).filter(|(_, v)| *v).map(|(q, _)| q).collect()
        };
        let ig: Vec<[f64; 6]> =
            solver.solve(&p).into_iter().filter(|(_, ls)| !ls).map(|(q, _)| core::array::from_fn(|i| q[i])).collect();
        for (a, b) in [(&kg, &ig), (&ig, &kg)] {
            for x in a {
                let d = b.iter().map(|y| angle_distance(x, y)).fold(f64::INFINITY, f64::min);
                worst = worst.max(d);
                unmatched += usize::from(d.is_nan() || d > 1e-9);
            }
        }
    }
    println!(
        "kanegen against ik-geo: worst distance to the other's nearest solution {worst:.2e} rad, unmatched {unmatched}"
    );
    assert_eq!(unmatched, 0, "worst {worst:e}");
}
