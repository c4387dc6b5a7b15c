//! Robot description files: `robots/ur10.toml` and a UR10 URDF with the ROS
//! joint origins describe the same arm as `Robot::ur10()`; locking and
//! fixed-joint merging are exact; trees are numbered depth-first.
use kanegen_codegen::{algo, Config, Robot};
use std::f64::consts::PI;
use std::path::PathBuf;

fn repo(path: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..").join(path)
}

use kanegen_codegen::rng::SplitMix64 as Rng;

use crate::common::generated_code;
use crate::common::reference_values::rel_err;

#[test]
fn ur10_toml_generates_the_same_code_as_the_built_in_model() {
    let from_file = Config::from_file(repo("robots/ur10.toml")).generate().unwrap().code;
    let built_in = Config::new(Robot::ur10()).generate().unwrap().code;
    assert!(from_file == built_in, "robots/ur10.toml and Robot::ur10() generate different code");
}

#[test]
fn ur10_urdf_has_the_same_dynamics() {
    let urdf = Config::from_file(repo("robots/ur10.urdf")).tip("wrist_3_link").multibody().unwrap();
    let dh = Config::new(Robot::ur10()).multibody().unwrap();
    assert_eq!(urdf.dof(), 6);
    let names: Vec<&str> = urdf.bodies.iter().map(|b| b.name.as_str()).collect();
    assert_eq!(
        names,
        ["shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint", "wrist_1_joint", "wrist_2_joint", "wrist_3_joint"]
    );
    let mut rng = Rng::new(7);
    let mut worst = [0.0f64; 4];
    for _ in 0..2000 {
        let (q, qd, qdd) = (rng.vec(6, PI), rng.vec(6, 2.0), rng.vec(6, 5.0));
        let flat = |m: Vec<Vec<f64>>| m.into_iter().flatten().collect::<Vec<_>>();
        let errs = [
            rel_err(&algo::rnea(&urdf, &q, &qd, &qdd), &algo::rnea(&dh, &q, &qd, &qdd)),
            rel_err(&flat(algo::mass_matrix(&urdf, &q)), &flat(algo::mass_matrix(&dh, &q))),
            rel_err(&algo::gravity(&urdf, &q), &algo::gravity(&dh, &q)),
            {
                // The URDF's base_link_inertia turns the arm by π about z:
                // T_urdf = Rot_z(π) · T_dh.
                let (tu, td) = (algo::forward_kinematics(&urdf, &q), algo::forward_kinematics(&dh, &q));
                let turned: Vec<f64> = (0..4)
                    .flat_map(|r| (0..4).map(move |c| (r, c)))
                    .map(|(r, c)| match r {
                        0 | 1 => -td[r][c],
                        _ => td[r][c],
                    })
                    .collect();
                rel_err(&tu.iter().flatten().copied().collect::<Vec<_>>(), &turned)
            },
        ];
        for (w, e) in worst.iter_mut().zip(errs) {
            *w = w.max(e);
        }
    }
    eprintln!(
        "URDF vs Robot::ur10(): torques {:.1e}, mass matrix {:.1e}, gravity {:.1e}, Rot_z(π)-turned flange {:.1e}",
        worst[0], worst[1], worst[2], worst[3]
    );
    for (what, e) in ["torques", "mass matrix", "gravity", "forward kinematics"].iter().zip(worst) {
        assert!(e < 1e-12, "{what}: URDF vs D-H {e:e}");
    }
}

#[test]
fn locking_a_joint_is_exact() {
    // The UR10 with wrist 3 locked at 0.3 rad is a 5-joint arm whose wrist-2
    // link carries the merged wrist-3 link: its dynamics must equal the full
    // arm's at q6 = 0.3, q̇6 = q̈6 = 0 (for the first five joints).
    let locked = Config::new(Robot::ur10()).lock("wrist3", 0.3).multibody().unwrap();
    let full = Config::new(Robot::ur10()).multibody().unwrap();
    assert_eq!(locked.dof(), 5);
    let mut rng = Rng::new(8);
    for _ in 0..500 {
        let (q, qd, qdd) = (rng.vec(5, PI), rng.vec(5, 2.0), rng.vec(5, 5.0));
        let ext = |v: &[f64], last: f64| v.iter().copied().chain([last]).collect::<Vec<_>>();
        let tau_full = algo::rnea(&full, &ext(&q, 0.3), &ext(&qd, 0.0), &ext(&qdd, 0.0));
        let e = rel_err(&algo::rnea(&locked, &q, &qd, &qdd), &tau_full[..5]);
        assert!(e < 1e-12, "locked vs full torques: {e:e}");
        let tl = algo::forward_kinematics(&locked, &q);
        let tf = algo::forward_kinematics(&full, &ext(&q, 0.3));
        let e = rel_err(
            &tl.iter().flatten().copied().collect::<Vec<_>>(),
            &tf.iter().flatten().copied().collect::<Vec<_>>(),
        );
        assert!(e < 1e-12, "locked vs full flange: {e:e}");
    }
}

#[test]
fn trees_are_numbered_depth_first() {
    let hand = Config::from_file(repo("robots/two_finger_hand.toml")).tip("left_tip").multibody().unwrap();
    let names: Vec<&str> = hand.bodies.iter().map(|b| b.name.as_str()).collect();
    assert_eq!(names, ["wrist", "left_base", "left_tip_joint", "right_base", "right_tip_joint"]);
    let parents: Vec<Option<usize>> = hand.bodies.iter().map(|b| b.parent).collect();
    assert_eq!(parents, [None, Some(0), Some(1), Some(0), Some(3)]);
    // Without a tip the hand is ambiguous: two moving leaves.
    let err = Config::from_file(repo("robots/two_finger_hand.toml")).multibody().unwrap_err().to_string();
    assert!(err.contains("2 moving leaf links") && err.contains("left_tip") && err.contains("right_tip"), "{err}");
    // The right finger does not move the left tip: zero Jacobian columns.
    let q = [0.3, -0.2, 0.5, 0.7, -0.4];
    let j = algo::jacobian(&hand, &q);
    for row in &j {
        assert_eq!((row[3], row[4]), (0.0, 0.0));
    }
    assert!(j.iter().any(|row| row[1] != 0.0));
}

#[test]
fn a_huge_axis_is_normalised_not_zeroed() {
    // |axis|² overflows for `0 0 1e308`; the axis is still z.
    let urdf = std::fs::read_to_string(repo("robots/ur10.urdf")).unwrap();
    let huge = urdf.replacen("<axis xyz=\"0 0 1\"/>", "<axis xyz=\"0 0 1e308\"/>", 1);
    assert_ne!(huge, urdf);
    use kanegen_codegen::load::parse_urdf;
    use std::path::Path;
    let a = parse_urdf(&urdf, Path::new("ur10.urdf")).unwrap().multibody(&Default::default()).unwrap();
    let b = parse_urdf(&huge, Path::new("huge.urdf")).unwrap().multibody(&Default::default()).unwrap();
    assert_eq!(format!("{:?}", a.bodies), format!("{:?}", b.bodies));
}

#[test]
fn urdf_dynamics_are_viscous_and_coulomb_friction() {
    use kanegen_codegen::{Friction, Options};
    let link = |name: &str| {
        format!(
            "<link name=\"{name}\"><inertial><mass value=\"1\"/>\
             <inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/></inertial></link>"
        )
    };
    let joint = |name: &str, kind: &str, parent: &str, child: &str, dynamics: &str| {
        format!(
            "<joint name=\"{name}\" type=\"{kind}\"><parent link=\"{parent}\"/><child link=\"{child}\"/>\
             <origin xyz=\"0 0 0.2\"/><axis xyz=\"0 1 0\"/>\
             <limit lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"2\"/>{dynamics}</joint>"
        )
    };
    let urdf = [
        "<?xml version=\"1.0\"?><robot name=\"damped\"><link name=\"base\"/>".to_string(),
        link("l1"),
        link("l2"),
        link("l3"),
        link("l4"),
        joint("j1", "revolute", "base", "l1", r#"<dynamics damping="0.7" friction="0.3"/>"#),
        joint("j2", "continuous", "l1", "l2", ""),
        // A fixed joint's dynamics is ignored: it has no motion to resist.
        joint("j3", "fixed", "l2", "l3", r#"<dynamics damping="5" friction="5"/>"#),
        joint("j4", "prismatic", "l3", "l4", r#"<dynamics friction="12.5"/>"#),
        "</robot>".to_string(),
    ]
    .concat();
    let d = kanegen_codegen::load::parse_urdf(&urdf, "damped.urdf".as_ref()).unwrap();
    let mb = d.multibody(&Options::default()).unwrap();
    let got: Vec<(&str, Friction, f64)> = mb.bodies.iter().map(|b| (b.name.as_str(), b.friction, b.armature)).collect();
    assert_eq!(
        got,
        [
            ("j1", Friction { viscous: 0.7, coulomb: 0.3 }, 0.0),
            ("j2", Friction::default(), 0.0),
            ("j4", Friction { viscous: 0.0, coulomb: 12.5 }, 0.0),
        ]
    );
    // A locked joint is fixed: its friction goes with its motion.
    let locked = d.multibody(&Options { tip: None, lock: vec![("j1".into(), 0.5)], ..Options::default() }).unwrap();
    let names: Vec<&str> = locked.bodies.iter().map(|b| b.name.as_str()).collect();
    assert_eq!(names, ["j2", "j4"]);
    assert_eq!(locked.bodies[1].friction, Friction { viscous: 0.0, coulomb: 12.5 });
    // τ(q, q̇, q̈) of joint 1 holds 0.7 q̇ + 0.3 sign(q̇) beyond the rigid arm's.
    let mut rigid = mb.clone();
    rigid.bodies[0].friction = Friction::default();
    rigid.bodies[2].friction = Friction::default();
    let (q, qd, qdd) = ([0.2, -0.4, 0.1], [-1.5, 0.5, 0.0], [0.3, 0.2, -0.1]);
    let (tau, tau_rigid) = (algo::rnea(&mb, &q, &qd, &qdd), algo::rnea(&rigid, &q, &qd, &qdd));
    assert!((tau[0] - tau_rigid[0] - (0.7 * -1.5 - 0.3)).abs() < 1e-12, "{} vs {}", tau[0], tau_rigid[0]);
    // Joint 4 is at rest: its Coulomb friction of 12.5 N adds nothing, sign(0) = 0.
    assert!((tau[2] - tau_rigid[2]).abs() < 1e-12, "{} vs {}", tau[2], tau_rigid[2]);
    assert!((tau[1] - tau_rigid[1]).abs() < 1e-12, "{} vs {}", tau[1], tau_rigid[1]);
}

#[test]
fn every_robot_generates_branch_free_code() {
    for (file, tip) in [
        ("robots/ur10.toml", None),
        ("robots/ur10.urdf", Some("tool0")),
        ("robots/panda.toml", None),
        ("robots/gantry.toml", None),
        ("robots/two_finger_hand.toml", Some("left_tip")),
        ("robots/friction_arm.toml", None),
    ] {
        let mut c = Config::from_file(repo(file));
        if let Some(t) = tip {
            c = c.tip(t);
        }
        let code = c.generate().unwrap().code;
        assert_eq!(code, c.generate().unwrap().code, "{file}: generation is not deterministic");
        let words = generated_code::words(&code);
        for keyword in generated_code::FORBIDDEN {
            assert!(!words.iter().any(|w| w == keyword), "{file}: generated code contains `{keyword}`");
        }
        assert!(words.iter().filter(|w| *w == "fn").count() >= 14, "{file}");
    }
}

#[test]
fn writes_only_when_the_contents_change() {
    let dir = std::env::temp_dir().join(format!("kanegen-write-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("out.rs");
    kanegen_codegen::write_if_changed(&file, "a").unwrap();
    let first = std::fs::metadata(&file).unwrap().modified().unwrap();
    std::thread::sleep(std::time::Duration::from_millis(20));
    kanegen_codegen::write_if_changed(&file, "a").unwrap();
    assert_eq!(std::fs::metadata(&file).unwrap().modified().unwrap(), first, "unchanged contents were rewritten");
    kanegen_codegen::write_if_changed(&file, "b").unwrap();
    assert_eq!(std::fs::read_to_string(&file).unwrap(), "b");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn atomic_writes_from_many_threads_never_collide() {
    let dir = std::env::temp_dir().join(format!("kanegen-atomic-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("out.rs");
    std::thread::scope(|s| {
        for t in 0..8 {
            let file = &file;
            s.spawn(move || {
                for k in 0..20 {
                    kanegen_codegen::write_atomic(file, format!("{t} {k}").as_bytes()).unwrap();
                }
            });
        }
    });
    // The last write wins whole; no temporary file is left behind.
    let text = std::fs::read_to_string(&file).unwrap();
    assert!(text.ends_with(" 19"), "{text}");
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1);
    std::fs::remove_dir_all(&dir).unwrap();
}

/// The UR10's and the Panda's (7 joints: 8 lanes of angles) functions,
/// scalar, `f32` and x4, compiled by `rustc -O`, have no jump of any kind:
/// `sin_cos_all`'s loop over the joint angles is unrolled, and nothing
/// else branches. x86-64 only, where the mnemonics are known.
#[cfg(target_arch = "x86_64")]
#[test]
fn generated_functions_compile_without_a_branch() {
    use kanegen_codegen::Function;
    for (robot, n) in [("robots/ur10.toml", 6), ("robots/panda.toml", 7)] {
        let code = Config::from_file(repo(robot))
            .functions(&[
                Function::ForwardKinematics,
                Function::Torques,
                Function::MassMatrix,
                Function::ForwardDynamics,
            ])
            .module("arm")
            .generate()
            .unwrap()
            .code;
        let exports = format!(
            r#"
            #[no_mangle] pub fn fk(q: &[f64; {n}]) -> [[f64; 4]; 4] {{ arm::forward_kinematics(q) }}
            #[no_mangle] pub fn fk32(q: &[f32; {n}]) -> [[f32; 4]; 4] {{ arm::f32::forward_kinematics(q) }}
            #[no_mangle] pub fn t(q: &[f64; {n}], v: &[f64; {n}], a: &[f64; {n}]) -> [f64; {n}] {{ arm::torques(q, v, a) }}
            #[no_mangle] pub fn t32(q: &[f32; {n}], v: &[f32; {n}], a: &[f32; {n}]) -> [f32; {n}] {{ arm::f32::torques(q, v, a) }}
            #[no_mangle] pub fn t4(q: &[[f64; 4]; {n}], v: &[[f64; 4]; {n}], a: &[[f64; 4]; {n}]) -> [[f64; 4]; {n}] {{ arm::x4::torques(q, v, a) }}
            #[no_mangle] pub fn m(q: &[f64; {n}]) -> [[f64; {n}]; {n}] {{ arm::mass_matrix(q) }}
            #[no_mangle] pub fn fd(q: &[f64; {n}], v: &[f64; {n}], t: &[f64; {n}]) -> [f64; {n}] {{ arm::forward_dynamics(q, v, t) }}
            #[no_mangle] pub fn fd32(q: &[f32; {n}], v: &[f32; {n}], t: &[f32; {n}]) -> [f32; {n}] {{ arm::f32::forward_dynamics(q, v, t) }}
            "#
        );
        // The six-joint arms' closed-form inverse kinematics, f64 and f32 (jump-free again
        // since its rotations come from the atan2 arguments, 2026-12-20 late).
        let exports = match n {
            6 => exports
                + "#[no_mangle] pub fn ik(p: &[[f64; 4]; 4]) -> ([[f64; 6]; 8], [f64; 8]) { arm::inverse_kinematics_closed_form(p) }\n\
                   #[no_mangle] pub fn ik32(p: &[[f32; 4]; 4]) -> ([[f32; 6]; 8], [f32; 8]) { arm::f32::inverse_kinematics_closed_form(p) }\n",
            _ => exports,
        };
        let mnemonics = generated_code::mnemonics("branches", &code, &exports);
        let jumps: Vec<&String> = mnemonics.iter().filter(|m| m.starts_with('j')).collect();
        assert!(jumps.is_empty(), "{robot}: jumps in the generated code: {jumps:?}");
        // Each of the four functions, f64 and f32, computes its angles in one call.
        assert_eq!(code.matches("= sin_cos_all(").count(), 8, "{robot}");
        assert!(
            mnemonics.iter().filter(|m| m.starts_with("ret")).count() >= 8,
            "{robot}: not every function was compiled"
        );
    }
}

/// The friction arm's `torques` and `forward_dynamics` (scalar, `f32` and
/// x4), compiled by `rustc -O --emit asm`, have no jump of any kind: the
/// Coulomb `sign` is two compares and a subtraction (`seta`, `sub`,
/// `cvtsi2sd`), not a branch. x86-64 only, where the mnemonics are known.
#[cfg(target_arch = "x86_64")]
#[test]
fn coulomb_sign_compiles_without_a_branch() {
    use kanegen_codegen::Function;
    let code = Config::from_file(repo("robots/friction_arm.toml"))
        .functions(&[Function::Torques, Function::ForwardDynamics])
        .module("arm")
        .generate()
        .unwrap()
        .code;
    let exports = r#"
        #[no_mangle] pub fn t(q: &[f64; 4], v: &[f64; 4], a: &[f64; 4]) -> [f64; 4] { arm::torques(q, v, a) }
        #[no_mangle] pub fn t32(q: &[f32; 4], v: &[f32; 4], a: &[f32; 4]) -> [f32; 4] { arm::f32::torques(q, v, a) }
        #[no_mangle] pub fn t4(q: &[[f64; 4]; 4], v: &[[f64; 4]; 4], a: &[[f64; 4]; 4]) -> [[f64; 4]; 4] { arm::x4::torques(q, v, a) }
        #[no_mangle] pub fn fd(q: &[f64; 4], v: &[f64; 4], t: &[f64; 4]) -> [f64; 4] { arm::forward_dynamics(q, v, t) }
    "#;
    let mnemonics = generated_code::mnemonics("sign", &code, exports);
    let jumps: Vec<&String> = mnemonics.iter().filter(|m| m.starts_with('j')).collect();
    assert!(jumps.is_empty(), "jumps in the generated code: {jumps:?}");
    // The signs are there: two `seta` per sign (f64 and f32).
    assert!(mnemonics.iter().filter(|m| *m == "seta").count() >= 4, "no `seta`: is `sign` still in?");
    assert!(mnemonics.iter().any(|m| m == "cvtsi2sd") && mnemonics.iter().any(|m| m == "cvtsi2ss"));
}
