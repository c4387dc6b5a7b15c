//! Classification and closed-form unit tests; the long round trips are in
//! `codegen/tests/ik_round_trip.rs`.

use super::*;
use crate::algo::forward_kinematics;
use crate::rng::SplitMix64;
use crate::sym::{Graph, Sym};
use crate::{Config, MultiBody, Robot};
use std::cell::RefCell;
use std::f64::consts::PI;
use std::rc::Rc;

fn robot(file: &str) -> String {
    format!("{}/../robots/{file}", env!("CARGO_MANIFEST_DIR"))
}

fn ur10() -> MultiBody {
    Config::new(Robot::ur10()).multibody().unwrap()
}

fn ur10_urdf_text() -> String {
    std::fs::read_to_string(robot("ur10.urdf")).unwrap()
}

/// The UR10 URDF, edited, loaded with the tip `tool0`.
fn urdf_from(text: &str) -> MultiBody {
    urdf_with(text, false)
}

/// The arm of a URDF text, its angles snapped at load or (`exact_angles`) as written.
fn urdf_with(text: &str, exact_angles: bool) -> MultiBody {
    let dir = std::env::temp_dir().join(format!("kanegen-ik-{}-{}", std::process::id(), text.len()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("arm.urdf");
    std::fs::write(&file, text).unwrap();
    let mb = Config::from_file(&file).tip("tool0").exact_angles(exact_angles).multibody().unwrap();
    std::fs::remove_dir_all(&dir).ok();
    mb
}

fn flat(m: [[f64; 4]; 4]) -> Vec<f64> {
    m.iter().flatten().copied().collect()
}

fn family(mb: &MultiBody) -> Family {
    classify(mb).family
}

/// Largest |difference| of two poses' 16 entries (m; rotation entries).
fn pose_error(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max)
}

/// |a − b| modulo 2π.
fn angle_distance(a: f64, b: f64) -> f64 {
    ((a - b + PI).rem_euclid(2.0 * PI) - PI).abs()
}

#[test]
fn ur10_toml_is_three_parallel() {
    assert_eq!(family(&Config::from_file(robot("ur10.toml")).multibody().unwrap()), Family::ThreeParallel);
}

#[test]
fn ur10_urdf_is_three_parallel() {
    assert_eq!(family(&urdf_from(&ur10_urdf_text())), Family::ThreeParallel);
}

#[test]
fn panda_is_numeric_with_a_seven_joint_reason() {
    let c = classify(&Config::from_file(robot("panda.toml")).multibody().unwrap());
    assert!(matches!(&c.family, Family::Numeric { reason } if reason.starts_with("7 joints: redundant")), "{c:?}");
    assert_eq!((c.name(), c.geometry()), ("numeric", None));
}

#[test]
fn an_axis_tilted_by_a_microradian_is_not_three_parallel() {
    let text = ur10_urdf_text();
    let tilted =
        text.replacen(r#"<origin xyz="-0.612 0 0" rpy="0 0 0"/>"#, r#"<origin xyz="-0.612 0 0" rpy="1e-6 0 0"/>"#, 1);
    assert_ne!(tilted, text);
    let c = classify(&urdf_from(&tilted));
    assert!(
        matches!(&c.family, Family::Numeric { reason } if reason.contains("axes 2, 3, 4 are not parallel")),
        "{c:?}"
    );
}

#[test]
fn z1_is_three_parallel_once_its_gripper_is_locked_and_numeric_before() {
    let c = Config::from_file(robot("z1.urdf")).tip("gripperTip");
    assert_eq!(family(&c.clone().lock("jointGripper", 0.0).multibody().unwrap()), Family::ThreeParallel);
    let open = classify(&c.multibody().unwrap());
    assert!(
        matches!(&open.family, Family::Numeric { reason } if reason.contains("`jointGripper` is not on the path")),
        "{open:?}"
    );
}

#[test]
fn kinova_j2s6s200_has_a_spherical_wrist() {
    let mb = Config::from_file(robot("j2s6s200.urdf")).tip("j2s6s200_end_effector").multibody().unwrap();
    let c = classify(&mb);
    assert_eq!((c.family.clone(), c.name()), (Family::SphericalWrist, "spherical_wrist"), "{}", c.summary());
}

#[test]
fn the_other_robots_are_numeric_for_their_reasons() {
    let reason = |file: &str, tip: Option<&str>| {
        let mut c = Config::from_file(robot(file));
        if let Some(t) = tip {
            c = c.tip(t);
        }
        match classify(&c.multibody().unwrap()).family {
            Family::Numeric { reason } => reason,
            f => panic!("{file}: {f:?}"),
        }
    };
    assert_eq!(reason("gantry.toml", None), "joint 1 (`x`) is prismatic");
    assert_eq!(reason("friction_arm.toml", None), "joint 3 (`slide`) is prismatic");
    assert!(reason("two_finger_hand.toml", Some("left_tip")).contains("`right_base` is not on the path"));
}

#[test]
fn consecutive_axes_of_the_ur10_are_reported() {
    use Relation::*;
    let c = classify(&ur10());
    assert_eq!(c.consecutive, [Intersecting, Parallel, Parallel, Intersecting, Intersecting]);
    assert!(c.summary().starts_with("inverse kinematics: UR family (axes 2, 3, 4 parallel"));
    assert!(c.slot_doc().contains("Slot k = shoulder + 2·elbow + 4·wrist"));
}

/// `1.570796325` for π/2 (1.8e-9 rad off), kept as written (the loader
/// would snap it), gives the same snapped geometry, so the same solutions
/// to 1e-12, as the exact angle.
#[test]
fn rounded_right_angles_get_the_solver_of_exact_ones() {
    let text = ur10_urdf_text();
    let rounded = text.replace("1.5707963267948966", "1.570796325");
    assert_ne!(rounded, text);
    let (exact, near) = (urdf_from(&text), urdf_with(&rounded, true));
    assert_ne!(exact, near, "kept as written");
    let (ce, cn) = (classify(&exact), classify(&near));
    assert_eq!(cn.family, Family::ThreeParallel);
    let (ge, gn) = (ce.geometry().unwrap(), cn.geometry().unwrap());
    let mut rng = SplitMix64::new(11);
    let mut worst: f64 = 0.0;
    for _ in 0..200 {
        let pose = flat(forward_kinematics(&exact, &rng.vec(6, PI)));
        let (a, b) = (closed_form(ge, &pose), closed_form(gn, &pose));
        worst = a.iter().zip(&b).map(|(x, y)| angle_distance(*x, *y)).fold(worst, f64::max);
    }
    assert!(worst <= 1e-12, "{worst:e}");
}

#[test]
fn ur10_round_trip_every_reached_slot_and_q_among_them() {
    let mb = ur10();
    let g = classify(&mb).geometry().cloned().unwrap();
    let mut rng = SplitMix64::new(3);
    for _ in 0..200 {
        let q = rng.vec(6, 3.0);
        let pose = flat(forward_kinematics(&mb, &q));
        let out = closed_form(&g, &pose);
        let mut nearest = f64::INFINITY;
        for k in (0..SLOTS).filter(|k| out[48 + k] == 1.0) {
            let qk = &out[6 * k..6 * k + 6];
            let err = pose_error(&flat(forward_kinematics(&mb, qk)), &pose);
            assert!(err < 1e-12, "slot {k}: {err:e}");
            nearest = nearest.min(qk.iter().zip(&q).map(|(a, b)| angle_distance(*a, *b)).fold(0.0, f64::max));
        }
        assert!(nearest < 1e-9, "{nearest:e}");
    }
}

#[test]
fn an_unreachable_pose_is_flagged_and_finite() {
    let g = classify(&ur10()).geometry().cloned().unwrap();
    let mut pose = flat(forward_kinematics(&ur10(), &[0.1, -0.5, 0.7, 0.2, 0.3, 0.4]));
    pose[3] += 5.0; // 5 m further than the arm reaches
    let out = closed_form(&g, &pose);
    assert!(out.iter().all(|x| x.is_finite()));
    assert_eq!(out[48..], [0.0; 8]);
}

/// A NaN anywhere in the rotation or position marks every slot unreached.
#[test]
fn a_nan_in_the_pose_is_never_reached() {
    let mb = Config::from_file(robot("j2s6s200.urdf")).tip("j2s6s200_end_effector").multibody().unwrap();
    for mb in [ur10(), mb] {
        let g = classify(&mb).geometry().cloned().unwrap();
        let pose = flat(forward_kinematics(&mb, &[0.1, 1.5, 2.0, 0.2, 1.3, 0.4]));
        for i in 0..12 {
            let mut bad = pose.clone();
            bad[i] = f64::NAN;
            assert_eq!(closed_form(&g, &bad)[48..], [0.0; 8], "{}: entry {i}", mb.name);
        }
    }
}

/// A rotation off orthonormal by δ is used as given: finite angles, within
/// O(δ) of those of the rotation it approximates.
#[test]
fn a_rotation_off_by_delta_gives_angles_off_by_order_delta() {
    let mb = ur10();
    let g = classify(&mb).geometry().cloned().unwrap();
    let mut rng = SplitMix64::new(8);
    for _ in 0..100 {
        let pose = flat(forward_kinematics(&mb, &rng.vec(6, PI)));
        let mut bent = pose.clone();
        for r in 0..3 {
            for c in 0..3 {
                bent[4 * r + c] += rng.uniform(-1e-6, 1e-6);
            }
        }
        let (a, b) = (closed_form(&g, &pose), closed_form(&g, &bent));
        assert!(b.iter().all(|x| x.is_finite()));
        for k in (0..SLOTS).filter(|k| a[48 + k] == 1.0 && b[48 + k] == 1.0) {
            let sines = g.singularity_sines(&a[6 * k..6 * k + 6]).unwrap();
            let d = (0..6).map(|i| angle_distance(a[6 * k + i], b[6 * k + i])).fold(0.0, f64::max);
            // The angles' sensitivity grows as 1/sine near a singularity.
            assert!(d <= 1e-4 / sines[0].min(sines[1]), "slot {k}: {d:e} at sines {sines:?}");
        }
    }
}

/// Offsets (`q + offset` before the motion) are undone in the angles.
#[test]
fn joint_offsets_are_taken_out() {
    let mut robot = Robot::ur10();
    for (j, t) in robot.joints.iter_mut().zip([0.3, -1.0, 0.5, 2.0, -0.7, 3.0]) {
        j.dh.theta = t;
    }
    let mb = Config::new(robot).multibody().unwrap();
    let g = classify(&mb).geometry().cloned().unwrap();
    let q = [0.4, -1.2, 1.1, -0.3, 0.8, -2.0];
    let pose = flat(forward_kinematics(&mb, &q));
    let out = closed_form(&g, &pose);
    let found = (0..SLOTS).any(|k| (0..6).all(|i| angle_distance(out[6 * k + i], q[i]) < 1e-9));
    assert!(found, "{out:?}");
}

/// Traces the closed form over symbols: the pose is argument 0.
fn trace(g: &Geometry) -> (Graph, Vec<crate::sym::Id>) {
    let graph = Rc::new(RefCell::new(Graph::new()));
    let pose: Vec<Sym> = (0..16).map(|i| Sym::input(&graph, 0, i)).collect();
    let outputs: Vec<_> = closed_form(g, &pose).iter().map(|s| s.id_in(&graph)).collect();
    drop(pose);
    let graph = Rc::try_unwrap(graph).map(RefCell::into_inner).unwrap_or_else(|g| g.borrow().clone());
    (graph, outputs)
}

/// The traced graph is the f64 function: no value was branched on.
#[test]
fn the_traced_closed_form_is_the_reference() {
    // Random twists and lengths: less well conditioned, so 1e-13 in the
    // angles is too tight for two orders of rounding; the reach
    // indicators must still be equal.
    let mut rng = SplitMix64::new(4);
    let arms = [
        (random_arm(&mut rng, true), 1e-10),
        (random_arm(&mut rng, false), 1e-10),
        (ur10(), 1e-13),
        (Config::from_file(robot("j2s6s200.urdf")).tip("j2s6s200_end_effector").multibody().unwrap(), 1e-13),
        (Config::from_file(robot("z1.urdf")).tip("gripperTip").lock("jointGripper", 0.0).multibody().unwrap(), 1e-13),
    ];
    for (mb, tolerance) in arms {
        let start = std::time::Instant::now();
        let g = classify(&mb).geometry().cloned().unwrap();
        let (graph, outputs) = trace(&g);
        let elapsed = start.elapsed();
        let mut rng = SplitMix64::new(5);
        let (mut compared, mut worst) = (0, 0.0f64);
        while compared < 200 {
            // Away from singularities, where the angles are well conditioned:
            // near one, two orders of rounding legitimately differ by more.
            let q = rng.vec(6, PI);
            if g.singularity_sines(&q).unwrap().iter().any(|s| *s < 0.1) {
                continue;
            }
            compared += 1;
            let pose = flat(forward_kinematics(&mb, &q));
            let values = graph.eval(&[&pose]);
            let reference = closed_form(&g, &pose);
            for (i, (o, r)) in outputs.iter().zip(&reference).enumerate() {
                let v = values[o.0 as usize];
                if i >= 6 * SLOTS {
                    assert_eq!(v, *r, "{}: reach of slot {}", mb.name, i - 6 * SLOTS);
                }
                let d = (v - r).abs().min(angle_distance(v, *r));
                assert!(d <= tolerance, "{}: output {i}: {v} vs {r}", mb.name);
                worst = worst.max(d);
            }
        }
        eprintln!(
            "{}: {} ({:.2} ms to classify and trace); traced against f64: worst {worst:.1e}",
            mb.name,
            graph.op_count(&outputs),
            elapsed.as_secs_f64() * 1e3
        );
    }
}

/// A random standard D-H arm of a family's structure, with random twists
/// (not right angles, so the wrist takes subproblem 4's general root) and
/// offsets; `three_parallel` picks the UR structure, else the spherical wrist.
fn random_arm(rng: &mut SplitMix64, three_parallel: bool) -> MultiBody {
    use crate::model::{Convention, DhParams, Joint, JointKind, Limits};
    let mut twist = || rng.uniform(0.3, 1.3) * if rng.unit() < 0.5 { -1.0 } else { 1.0 };
    let alpha = if three_parallel {
        [twist(), 0.0, 0.0, twist(), twist(), 0.0]
    } else {
        [twist(), 0.0, twist(), twist(), twist(), 0.0]
    };
    let mut len = |zero: bool| if zero { 0.0 } else { rng.uniform(0.05, 0.5) };
    // UR: a1 = 0 (axes 1, 2 meet), a5 = 0 (5, 6 meet). Wrist: a4 = a5 = d5 = 0.
    let a = if three_parallel {
        [len(true), len(false), len(false), len(false), len(true), len(false)]
    } else {
        [len(false), len(false), len(false), len(true), len(true), len(false)]
    };
    let d: Vec<f64> = (0..6).map(|i| if !three_parallel && i == 4 { 0.0 } else { len(false) }).collect();
    let joints = (0..6)
        .map(|i| Joint {
            name: format!("j{}", i + 1),
            kind: JointKind::Revolute,
            dh: DhParams {
                convention: Convention::Standard,
                a: a[i],
                alpha: alpha[i],
                d: d[i],
                theta: rng.uniform(-PI, PI),
            },
            link: crate::Link { mass: 1.0, com: [0.0; 3], inertia: [0.01, 0.0, 0.0, 0.01, 0.0, 0.01] },
            limits: Limits::default(),
        })
        .collect();
    Config::new(Robot::new("random", [0.0, 0.0, -9.81], joints).unwrap()).multibody().unwrap()
}

#[test]
fn random_arms_of_both_families_round_trip() {
    let mut rng = SplitMix64::new(17);
    let mut compared = 0;
    for arm in 0..60 {
        let three_parallel = arm % 2 == 0;
        let mb = random_arm(&mut rng, three_parallel);
        let c = classify(&mb);
        let want = if three_parallel { Family::ThreeParallel } else { Family::SphericalWrist };
        assert_eq!(c.family, want, "arm {arm}: {}", c.summary());
        let g = c.geometry().unwrap();
        for _ in 0..50 {
            let q = rng.vec(6, PI);
            if g.singularity_sines(&q).unwrap().iter().any(|s| *s < 1e-2) {
                continue;
            }
            compared += 1;
            let pose = flat(forward_kinematics(&mb, &q));
            let out = closed_form(g, &pose);
            let mut nearest = f64::INFINITY;
            for k in (0..SLOTS).filter(|k| out[48 + k] == 1.0) {
                let qk = &out[6 * k..6 * k + 6];
                let err = pose_error(&flat(forward_kinematics(&mb, qk)), &pose);
                assert!(err < 1e-12, "arm {arm}, slot {k}: {err:e}");
                nearest = nearest.min(qk.iter().zip(&q).map(|(a, b)| angle_distance(*a, *b)).fold(0.0, f64::max));
            }
            assert!(nearest < 1e-9, "arm {arm}: q {q:?} is {nearest:e} from every reached slot");
        }
    }
    assert!(compared > 2000, "only {compared} draws away from singularities");
}

/// A vertical arm with a spherical wrist and no shoulder offset: at q = 0
/// the wrist centre is on axis 1, the elbow straight and axes 4, 6 in line.
const UPRIGHT: &str = r#"
name = "upright"
[[joint]]
name = "j1"
type = "revolute"
origin = { xyz = [0.0, 0.0, 0.3] }
[[joint]]
name = "j2"
type = "revolute"
origin = { xyz = [0.0, 0.0, 0.0] }
axis = [0.0, 1.0, 0.0]
[[joint]]
name = "j3"
type = "revolute"
origin = { xyz = [0.0, 0.0, 0.4] }
axis = [0.0, 1.0, 0.0]
[[joint]]
name = "j4"
type = "revolute"
origin = { xyz = [0.0, 0.0, 0.1] }
[[joint]]
name = "j5"
type = "revolute"
origin = { xyz = [0.0, 0.0, 0.3] }
axis = [0.0, 1.0, 0.0]
[[joint]]
name = "j6"
type = "revolute"
origin = { xyz = [0.0, 0.0, 0.1] }
"#;

/// Exact data at the singularities gives the documented zeros: joint 6 at a
/// wrist singularity, joint 1 with the wrist centre on axis 1.
#[test]
fn exact_singular_poses_give_zero_for_the_free_joints() {
    let description = crate::load::parse_toml(UPRIGHT, "upright.toml".as_ref()).unwrap();
    let upright =
        Config::from_description(description).functions(&[crate::Function::ForwardKinematics]).multibody().unwrap();
    for (mb, family) in [(upright, Family::SphericalWrist), (ur10(), Family::ThreeParallel)] {
        let c = classify(&mb);
        assert_eq!(c.family, family, "{}", mb.name);
        let pose = flat(forward_kinematics(&mb, &[0.0; 6]));
        let out = closed_form(c.geometry().unwrap(), &pose);
        assert!(out.iter().all(|x| x.is_finite()));
        // Slot 0 is q = 0: joints 1 and 6 exactly (free, atan2(0, 0) = 0),
        // the others to the 1e-8 a straight elbow leaves (the distance is
        // stationary in θ₃ there, so the pose keeps every digit).
        assert_eq!((out[0], out[5]), (0.0, 0.0), "{}: {:?}", mb.name, &out[..6]);
        assert!(out[..6].iter().all(|x| x.abs() < 1e-7), "{}: {:?}", mb.name, &out[..6]);
        for k in (0..SLOTS).filter(|k| out[48 + k] == 1.0) {
            let err = pose_error(&flat(forward_kinematics(&mb, &out[6 * k..6 * k + 6])), &pose);
            assert!(err < 1e-15, "{} slot {k}: {err:e}", mb.name);
        }
    }
}
