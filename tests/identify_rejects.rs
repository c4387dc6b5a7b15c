//! Every input `kanegen identify` (and `--parameters`) refuses, one file of
//! `tests/data/identify` each: a non-zero exit, a message naming the file
//! and what is wrong, and nothing written.

use crate::common;

use common::torques_cli::scratch;
use std::path::{Path, PathBuf};
use std::process::Command;

const UR10: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/robots/ur10.toml");

fn file(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/identify").join(name)
}

/// Runs kanegen in a fresh directory; asserts it fails, writes nothing
/// there, and returns stderr.
fn fails(test: &str, args: &[&str]) -> String {
    let dir = scratch(test);
    let o = Command::new(env!("CARGO_BIN_EXE_kanegen")).current_dir(&dir).args(args).output().unwrap();
    let stderr = String::from_utf8_lossy(&o.stderr).into_owned();
    assert!(!o.status.success(), "{args:?} succeeded: {}", String::from_utf8_lossy(&o.stdout));
    let left: Vec<_> = std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().file_name()).collect();
    assert!(left.is_empty(), "{args:?} wrote {left:?}");
    std::fs::remove_dir_all(&dir).unwrap();
    stderr
}

fn identify(test: &str, data: &str, extra: &[&str]) -> String {
    let data = file(data);
    let mut args = vec!["identify", UR10, "--data", data.to_str().unwrap(), "--out", "identified.toml"];
    args.extend(extra);
    fails(test, &args)
}

#[test]
fn too_few_samples() {
    let e = identify("few", "too_few_samples.csv", &["--friction"]);
    assert!(e.contains("too_few_samples.csv: 30 samples, but identifying 48 unknowns needs at least 48"), "{e}");
    let e = identify("few-nofriction", "too_few_samples.csv", &[]);
    assert!(e.contains("30 samples, but identifying 36 unknowns"), "{e}");
}

#[test]
fn a_value_that_is_not_finite_names_line_and_column() {
    let e = identify("nan", "nan.csv", &[]);
    assert!(e.contains("nan.csv:6: column `tau3`: `NaN` is not a finite number"), "{e}");
}

#[test]
fn the_joint_columns_must_fit_the_robot() {
    let e = identify("seven", "seven_joints.csv", &[]);
    assert!(e.contains("seven_joints.csv:1: the file has 7 joint columns (q1..q7), but the robot `ur10` has 6"), "{e}");
    let e = identify("tau", "missing_tau.csv", &[]);
    assert!(e.contains("missing_tau.csv:1: missing column `tau6`"), "{e}");
}

#[test]
fn a_still_joint_is_named_with_the_parameters_it_leaves_unexcited() {
    let e = identify("base-still", "base_still.csv", &["--friction"]);
    assert!(e.contains("base_still.csv: excitation too poor to identify every parameter"), "{e}");
    // The first base parameter (joint 1's rotor-axis inertias) and joint 1's
    // friction need joint 1 to move; it is the one joint named.
    assert!(e.contains("- `Iyy1 - 0.374544*m2 + Iyy2"), "{e}");
    assert!(e.contains("- `Fv(base)`") && e.contains("- `Fc(base)`"), "{e}");
    assert!(e.contains("move joint `base` (q1: range 0.000 rad, RMS q̇ 0.000 rad/s) more"), "{e}");
    assert!(!e.contains("Fv(shoulder)"), "{e}");
}

#[test]
fn a_still_joint_is_caught_when_its_rates_come_from_the_fit() {
    // The same recording with only q and τ: the fit's q̇ of a constant q
    // must not be rounding noise whose sign fills a Coulomb column.
    let e = identify("base-still-q", "base_still_q_only.csv", &["--friction"]);
    assert!(e.contains("base_still_q_only.csv: excitation too poor to identify every parameter"), "{e}");
    assert!(e.contains("- `Fv(base)`") && e.contains("- `Fc(base)`"), "{e}");
    assert!(e.contains("move joint `base` (q1: range 0.000 rad, RMS q̇ 0.000 rad/s) more"), "{e}");
    let e = identify("still-q", "still_q_only.csv", &[]);
    assert!(e.contains("31 of the 36 unknowns' directions are not excited"), "{e}");
}

#[test]
fn a_robot_at_rest_names_every_joint() {
    let e = identify("still", "still.csv", &[]);
    assert!(e.contains("excitation too poor"), "{e}");
    assert!(e.contains("move joints `base` (q1: range 0.000 rad"), "{e}");
    assert!(e.contains("`wrist3` (q6: range 0.000 rad, RMS q̇ 0.000 rad/s) more"), "{e}");
    // At one pose only gravity acts: five joints' torques (joint 1's axis
    // is vertical) identify five combinations of the 36.
    assert!(e.contains("31 of the 36 unknowns' directions are not excited"), "{e}");
}

#[test]
fn an_identified_file_must_fit_the_robot() {
    let trajectory = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/full_state.csv");
    let trajectory = trajectory.to_str().unwrap();
    for (name, want) in [
        ("other_robot.toml", "other_robot.toml: identified for the robot `panda`, but the robot given is `ur10`"),
        ("renamed_base.toml", "renamed_base.toml: base parameter 3: the file names it `mx2`, the robot's is `my2`"),
        ("not_a_table.toml", "not_a_table.toml: TOML parse error"),
    ] {
        let parameters = file(name);
        let p = parameters.to_str().unwrap();
        let e =
            fails("torques-parameters", &["torques", "--trajectory", trajectory, "--parameters", p, "--out", "t.csv"]);
        assert!(e.contains(want), "{name}: {e}");
        let e = fails("generate-parameters", &["generate", UR10, "--parameters", p, "--out", "ur10.rs"]);
        assert!(e.contains(want), "{name}: {e}");
    }
}
