//! Angle snapping: URDFs that write right angles as ROS decimals
//! (`1.57079632679`, `-1.570796327`, `1.570796325`, `3.14159265359`)
//! generate code within 5 % of the operations of the same files with exact
//! angles; what was snapped is reported by joint and line; `1.5708` is
//! warned about; `exact_angles` keeps the numbers; a bad tolerance is a
//! typed error.
#![allow(clippy::approx_constant)] // the rounded right angles are the point
use kanegen_codegen::load::WarningKind;
use kanegen_codegen::{Config, Error, Function, OpCount, Robot};
use std::path::{Path, PathBuf};

fn data(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/snap").join(name)
}

/// The file's text with every ROS decimal right angle written exactly.
fn exact_text(text: &str) -> String {
    let exact_pi_2 = std::f64::consts::FRAC_PI_2.to_string();
    [("1.57079632679", &exact_pi_2), ("1.570796327", &exact_pi_2), ("1.570796325", &exact_pi_2)]
        .iter()
        .fold(text.replace("3.14159265359", &std::f64::consts::PI.to_string()), |t, (from, to)| t.replace(from, to))
}

/// A copy of a robot file in a directory of its own, removed when dropped.
struct TempCopy {
    dir: PathBuf,
    file: PathBuf,
}

impl std::ops::Deref for TempCopy {
    type Target = Path;
    fn deref(&self) -> &Path {
        &self.file
    }
}

impl AsRef<Path> for TempCopy {
    fn as_ref(&self) -> &Path {
        &self.file
    }
}

impl Drop for TempCopy {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.dir);
    }
}

/// A copy of `file` with exact right angles, in a directory of its own
/// (one per call: the tests run in parallel).
fn exact_copy(file: &Path) -> TempCopy {
    static CALLS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let call = CALLS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let dir = std::env::temp_dir().join(format!("kanegen-snap-{}-{call}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let copy = TempCopy { file: dir.join(file.file_name().unwrap()), dir };
    let text = std::fs::read_to_string(file).unwrap();
    let exact = exact_text(&text);
    assert_ne!(exact, text, "{}: no ROS decimal to replace", file.display());
    std::fs::write(&copy.file, exact).unwrap();
    copy
}

/// An arm: its file, tip and locks.
type Arm = (PathBuf, &'static str, Vec<(&'static str, f64)>);

/// The four arms of the target.
fn arms() -> Vec<Arm> {
    let robots = Path::new(env!("CARGO_MANIFEST_DIR")).join("../robots");
    vec![
        (data("ur10_ros.urdf"), "tool0", vec![]),
        (data("panda_ros.urdf"), "panda_hand", vec![]),
        (data("z1_ros.urdf"), "gripperTip", vec![("jointGripper", 0.0)]),
        (robots.join("j2s6s200.urdf"), "j2s6s200_end_effector", vec![]),
    ]
}

fn config(file: &Path, tip: &str, locks: &[(&str, f64)]) -> Config {
    let c = Config::from_file(file).tip(tip).f32(false).x4(false);
    locks.iter().fold(c, |c, (j, v)| c.lock(j, *v))
}

fn counts(c: Config) -> Vec<(Function, OpCount)> {
    c.generate().unwrap().op_counts
}

/// Every operation a function costs, sines and roots included.
fn total(c: &OpCount) -> usize {
    c.arithmetic() + c.sin_cos + c.sqrt + c.sign + c.atan2
}

#[test]
fn ros_decimal_urdfs_cost_within_5_percent_of_exact_angles() {
    for (file, tip, locks) in arms() {
        let exact = counts(config(&exact_copy(&file), tip, &locks));
        let snapped = counts(config(&file, tip, &locks));
        assert_eq!(exact.iter().map(|f| f.0).collect::<Vec<_>>(), snapped.iter().map(|f| f.0).collect::<Vec<_>>());
        for ((f, e), (_, s)) in exact.iter().zip(&snapped) {
            let (e, s) = (total(e), total(s));
            assert!(s as f64 <= 1.05 * e as f64, "{}: {}: {s} ops snapped, {e} exact", file.display(), f.name());
            eprintln!(
                "{:<16} {:<30} exact {e:>5}  snapped {s:>5}",
                file.file_name().unwrap().to_string_lossy(),
                f.name()
            );
        }
    }
}

#[test]
fn as_written_the_ros_decimals_cost_what_snapping_saves() {
    // The cost that the test above would catch: example-robot-data's UR10
    // layout, `forward_kinematics` 134 arithmetic operations as written, 96
    // snapped (and exact).
    let fk = |c: Config| counts(c.functions(&[Function::ForwardKinematics]))[0].1.arithmetic();
    let file = data("ur10_ros.urdf");
    assert_eq!(fk(config(&file, "tool0", &[]).exact_angles(true)), 134);
    assert_eq!(fk(config(&file, "tool0", &[])), 96);
    assert_eq!(fk(config(&exact_copy(&file), "tool0", &[])), 96);
}

#[test]
fn the_snapped_joints_are_noted_with_their_line_and_offset() {
    let notes: Vec<_> = Config::from_file(data("ur10_ros.urdf"))
        .warnings()
        .into_iter()
        .filter(|w| w.kind == WarningKind::Snapped)
        .map(|w| (w.line, w.element.clone(), w.label(), w.message.clone()))
        .collect();
    let located: Vec<_> = notes.iter().map(|(l, e, label, _)| (*l, e.as_str(), *label)).collect();
    assert_eq!(
        located,
        [
            (Some(21), "joint `shoulder_lift_joint`", "note"),
            (Some(23), "joint `wrist_1_joint`", "note"),
            (Some(26), "joint `ee_fixed_joint`", "note"),
            (Some(27), "joint `base_link-base_fixed_joint`", "note"),
            (Some(28), "joint `wrist_3_link-tool0_fixed_joint`", "note"),
        ]
    );
    assert_eq!(
        notes[0].3,
        "snapped to exact right angles: rpy pitch 1.57079632679 → π/2 (by 4.897e-12 rad); `--exact-angles` \
         (Config::exact_angles) keeps the numbers as written"
    );
    assert!(notes[3].3.contains("rpy yaw -3.14159265359 → -π (by 2.069e-13 rad)"), "{}", notes[3].3);
}

#[test]
fn toml_angles_and_axes_snap_and_1_5708_is_warned_about() {
    let file = data("arm.toml");
    let warnings = Config::from_file(&file).warnings();
    let located: Vec<_> = warnings.iter().map(|w| (w.line, w.element.as_str(), w.kind)).collect();
    assert_eq!(
        located,
        [
            (Some(10), "joint `j1`", WarningKind::Snapped),
            (Some(16), "joint `j2`", WarningKind::RoundedRightAngle),
            (Some(22), "joint `j3`", WarningKind::Snapped),
        ]
    );
    let rounded = &warnings[1];
    assert_eq!(rounded.label(), "warning");
    assert_eq!(
        rounded.to_string(),
        format!(
            "{}:16: joint `j2`: D-H alpha = 1.5708 is 3.673e-6 rad from π/2, beyond the snapping tolerance (1e-8 \
             rad): kept as written; if it is a rounded right angle, `--snap-angles 1e-5` \
             (Config::snap_angles(1e-5)) snaps it",
            file.display()
        )
    );
    assert!(warnings[2].message.contains("axis [0.0, 1e-9, 1.0] → [0.0, 0.0, 1.0] (by 1.000e-9 rad)"));
    // Strict mode refuses neither.
    assert_eq!(Config::from_file(&file).strict(true).warnings().len(), 3);

    // With the suggested tolerance the warning becomes a note, and the arm
    // is the one written with exact angles.
    let wide = Config::from_file(&file).snap_angles(1e-5);
    let kinds: Vec<_> = wide.warnings().iter().map(|w| w.kind).collect();
    assert_eq!(kinds, [WarningKind::Snapped; 3]);
    let exact_file = exact_copy(&file);
    let exact_text = std::fs::read_to_string(&exact_file).unwrap().replace("1.5708,", "\"pi/2\",");
    std::fs::write(&exact_file, exact_text.replace("1e-9", "0.0")).unwrap();
    let exact = Config::from_file(&*exact_file).multibody().unwrap();
    assert_eq!(wide.multibody().unwrap(), exact);
    assert_ne!(Config::from_file(&file).multibody().unwrap(), exact, "1.5708 kept by default");
}

#[test]
fn exact_angles_keeps_the_numbers_as_written() {
    let file = data("ur10_ros.urdf");
    let written = Config::from_file(&file).tip("tool0").exact_angles(true);
    assert!(written.warnings().iter().all(|w| w.kind != WarningKind::Snapped));
    let mb = written.multibody().unwrap();
    let lift = mb.bodies.iter().find(|b| b.name == "shoulder_lift_joint").unwrap();
    // rpy pitch 1.57079632679: R = Rot_y(θ), R[0][0] = cos θ = 4.9e-12 as written.
    let c = 1.57079632679f64.cos();
    assert!((c - 4.8965e-12).abs() < 1e-15, "{c:e}");
    assert_eq!(lift.origin.rot[0][0], c);
    let snapped = Config::from_file(&file).tip("tool0").multibody().unwrap();
    assert_eq!(snapped.bodies.iter().find(|b| b.name == lift.name).unwrap().origin.rot[0][0], 0.0);
    // `exact_angles` wins over a tolerance.
    let both = Config::from_file(&file).tip("tool0").snap_angles(1e-3).exact_angles(true);
    assert_eq!(both.multibody().unwrap(), mb);
}

#[test]
fn unusable_tolerances_are_typed_errors() {
    for (bad, reason) in [(-1e-6, "negative"), (f64::NAN, "not a number"), (0.2, "wider than 0.1 rad")] {
        for c in [Config::from_file(data("arm.toml")), Config::new(Robot::ur10())] {
            match c.snap_angles(bad).generate() {
                Err(Error::SnapTolerance(e)) => {
                    assert!(e.value.to_bits() == bad.to_bits() && e.reason.starts_with(reason), "{e}");
                    assert!(e.to_string().starts_with("angle-snapping tolerance (--snap-angles"), "{e}");
                }
                other => panic!("{bad}: {other:?}"),
            }
        }
        assert!(Config::from_file(data("arm.toml")).snap_angles(bad).warnings().is_empty());
    }
    assert!(Config::from_file(data("arm.toml")).snap_angles(0.1).generate().is_ok());
}
