//! What loading a robot file reports without refusing it (files under
//! `tests/data/warn/`): unknown URDF elements and attributes, angles that
//! look like degrees, the URDF friction taken; and that the shipped robot
//! files report nothing.
use kanegen_codegen::load::{Warning, WarningKind};
use kanegen_codegen::Config;
use std::path::PathBuf;

fn data(file: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data").join(file)
}

/// `(line, element, kind)` of each warning, and the messages.
fn located(warnings: &[Warning]) -> Vec<(Option<usize>, &str, WarningKind)> {
    warnings.iter().map(|w| (w.line, w.element.as_str(), w.kind)).collect()
}

#[test]
fn unknown_elements_and_attributes_warn_with_their_line() {
    let warnings = Config::from_file(data("warn/unknown.urdf")).warnings();
    assert_eq!(
        located(&warnings),
        [
            (Some(8), "link `l2`", WarningKind::Unknown),
            (Some(21), "joint `j2`", WarningKind::Unknown),
            (Some(23), "joint `j2`", WarningKind::Unknown),
        ]
    );
    assert!(warnings[0].message.starts_with("unknown element `<inertail>` in `<link>`: ignored"), "{}", warnings[0]);
    assert!(warnings[1].message.starts_with("unknown attribute `xzy` of `<origin>`: ignored"), "{}", warnings[1]);
    assert!(warnings[2].message.starts_with("unknown element `<axsi>` in `<joint>`: ignored"), "{}", warnings[2]);
    let shown = warnings[2].to_string();
    assert!(shown.ends_with("warn/unknown.urdf:23: joint `j2`: unknown element `<axsi>` in `<joint>`: ignored (a joint holds origin, parent, child, axis, limit, dynamics, mimic, calibration, safety_controller)"), "{shown}");
    // Strict mode refuses the first.
    let err = Config::from_file(data("warn/unknown.urdf")).strict(true).generate().unwrap_err().to_string();
    assert!(err.contains("unknown.urdf:8: link `l2`: unknown element `<inertail>` in `<link>` (a link holds"), "{err}");
    assert!(Config::from_file(data("warn/unknown.urdf")).strict(true).warnings().is_empty());
}

#[test]
fn degrees_warn_in_toml_and_urdf() {
    let toml = Config::from_file(data("warn/degrees.toml")).warnings();
    assert_eq!(
        located(&toml),
        [(Some(12), "joint `j2`", WarningKind::LikelyDegrees), (Some(13), "joint `j2`", WarningKind::LikelyDegrees)]
    );
    assert!(toml[0].message.starts_with("`alpha` = 90 rad is more than a full turn"), "{}", toml[0]);
    assert!(toml[0].message.ends_with("(1.571 rad if so)"), "{}", toml[0]);
    assert!(toml[1].message.starts_with("`position` = -170 rad"), "{}", toml[1]);
    let urdf = Config::from_file(data("warn/degrees.urdf")).warnings();
    assert_eq!(
        located(&urdf),
        [(Some(15), "joint `j1`", WarningKind::LikelyDegrees), (Some(15), "joint `j1`", WarningKind::LikelyDegrees)]
    );
    assert!(urdf[0].message.starts_with("`<limit lower>` = -115 rad"), "{}", urdf[0]);
    assert!(urdf[1].message.starts_with("`<limit upper>` = 115 rad"), "{}", urdf[1]);
    // A warning, not an error: both generate; strict mode refuses.
    assert!(Config::from_file(data("warn/degrees.urdf")).generate().is_ok());
    let err = Config::from_file(data("warn/degrees.toml")).strict(true).multibody().unwrap_err().to_string();
    assert!(err.contains("degrees.toml:12: joint `j2`: `alpha` = 90 rad"), "{err}");
}

#[test]
fn the_threshold_is_a_turn_and_a_little() {
    // UR's files write ±6.28318530718 (2π rounded up by 4e-13): no warning;
    // the threshold is 2π + 1e-3 = 6.28418….
    let source = std::fs::read_to_string(data("warn/degrees.urdf")).unwrap();
    let dir = std::env::temp_dir().join(format!("kanegen-threshold-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for (limit, warns) in [("6.28318530718", false), ("6.2842", true), ("6.2841", false)] {
        let path = dir.join("threshold.urdf");
        let text = source.replace("lower=\"-115\" upper=\"115\"", &format!("lower=\"-{limit}\" upper=\"{limit}\""));
        std::fs::write(&path, text).unwrap();
        assert_eq!(!Config::from_file(&path).warnings().is_empty(), warns, "{limit}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn urdf_friction_is_announced_and_can_be_left_out() {
    let notes = Config::from_file(data("warn/friction.urdf")).warnings();
    assert_eq!(located(&notes), [(Some(22), "joint `j2`", WarningKind::FrictionTaken)]);
    assert!(
        notes[0].message.starts_with(
            "`<dynamics damping=\"1\" friction=\"0.5\">` taken as joint friction: viscous 1 N·m·s/rad, Coulomb 0.5 N·m"
        ),
        "{}",
        notes[0]
    );
    assert_eq!(notes[0].label(), "note");
    // Strict mode does not refuse a notice.
    assert_eq!(Config::from_file(data("warn/friction.urdf")).strict(true).warnings().len(), 1);
    // With friction the torques differ; without, the code is that of the
    // same robot with no <dynamics>, byte for byte.
    let with = Config::from_file(data("warn/friction.urdf")).generate().unwrap().code;
    let without = Config::from_file(data("warn/no_friction.urdf")).generate().unwrap().code;
    assert_ne!(with, without);
    let config = Config::from_file(data("warn/friction.urdf")).joint_friction(false);
    assert!(config.warnings().is_empty(), "no notice when friction is left out");
    assert_eq!(config.generate().unwrap().code, without);
    // A locked joint's friction is not taken either.
    let locked = Config::from_file(data("warn/friction.urdf")).lock("j2", 0.0);
    assert!(locked.warnings().is_empty());
}

#[test]
fn the_shipped_robot_files_warn_of_nothing() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    for file in [
        "robots/ur10.urdf",
        "robots/ur10.toml",
        "robots/panda.toml",
        "robots/gantry.toml",
        "robots/friction_arm.toml",
        "robots/two_finger_hand.toml",
        "examples/urdf-user/arm.urdf",
    ] {
        let warnings = Config::from_file(root.join(file)).warnings();
        assert!(warnings.is_empty(), "{file}: {warnings:?}");
    }
}
