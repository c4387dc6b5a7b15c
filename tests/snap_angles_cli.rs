//! `kanegen generate --snap-angles TOL` and `--exact-angles`: the snapped
//! joints noted on stderr, the op counts they save, and bad tolerances
//! refused with exit status 1 (2 for both flags at once, a usage error).
use std::process::Command;

const UR10: &str = "codegen/tests/data/snap/ur10_ros.urdf";

fn kanegen(args: &[&str]) -> (i32, String) {
    static CALLS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let call = CALLS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let out = std::env::temp_dir().join(format!("kanegen-snap-cli-{}-{call}.rs", std::process::id()));
    let mut all = vec!["generate", "--functions", "forward_kinematics", "--out", out.to_str().unwrap()];
    all.extend(args);
    let run = Command::new(env!("CARGO_BIN_EXE_kanegen")).args(&all).current_dir(env!("CARGO_MANIFEST_DIR")).output();
    let run = run.unwrap();
    let _ = std::fs::remove_file(&out);
    (run.status.code().unwrap_or(-1), String::from_utf8(run.stderr).unwrap())
}

#[test]
fn default_snaps_and_notes_each_joint() {
    let (status, err) = kanegen(&[UR10, "--tip", "tool0"]);
    assert_eq!(status, 0, "{err}");
    assert!(
        err.contains(&format!(
            "note: {UR10}:21: joint `shoulder_lift_joint`: snapped to exact right angles: rpy pitch 1.57079632679 → \
             π/2 (by 4.897e-12 rad)"
        )),
        "{err}"
    );
    assert_eq!(err.matches("snapped to exact right angles").count(), 5, "{err}");
    assert!(err.contains("forward_kinematics           59 mul, 32 add, 5 neg"), "{err}");
}

#[test]
fn exact_angles_keeps_the_decimals_and_their_cost() {
    let (status, err) = kanegen(&[UR10, "--tip", "tool0", "--exact-angles"]);
    assert_eq!(status, 0, "{err}");
    assert!(!err.contains("snapped"), "{err}");
    assert!(err.contains("forward_kinematics           80 mul, 54 add, 0 neg"), "{err}");
}

#[test]
fn a_wider_tolerance_snaps_1_5708() {
    let arm = "codegen/tests/data/snap/arm.toml";
    let (status, err) = kanegen(&[arm]);
    assert_eq!(status, 0, "{err}");
    assert!(err.contains(&format!("warning: {arm}:16: joint `j2`: D-H alpha = 1.5708 is 3.673e-6 rad")), "{err}");
    assert!(err.contains("`--snap-angles 1e-5` (Config::snap_angles(1e-5)) snaps it"), "{err}");
    let (status, err) = kanegen(&[arm, "--snap-angles", "1e-5"]);
    assert_eq!(status, 0, "{err}");
    assert!(err.contains(&format!("note: {arm}:16: joint `j2`: snapped to exact right angles: D-H alpha 1.5708 → π/2")));
    assert!(!err.contains("warning:"), "{err}");
}

#[test]
fn bad_tolerances_are_refused() {
    let cases =
        [("-1e-6", "-1.000e-6", "negative"), ("NaN", "NaN", "not a number"), ("0.5", "0.5", "wider than 0.1 rad")];
    for (bad, shown, reason) in cases {
        let (status, err) = kanegen(&[UR10, "--tip", "tool0", "--snap-angles", bad]);
        assert_eq!(status, 1, "{bad}: {err}");
        let start =
            format!("error: angle-snapping tolerance (--snap-angles, Config::snap_angles) {shown} rad: {reason}");
        assert!(err.starts_with(&start), "{err}");
        assert!(err.contains(reason) && err.contains("from 0 to 0.1 (the default is 1e-8)"), "{err}");
    }
    let (status, err) = kanegen(&[UR10, "--snap-angles", "abc"]);
    assert_eq!(status, 2, "{err}");
    let (status, err) = kanegen(&[UR10, "--snap-angles", "1e-5", "--exact-angles"]);
    assert_eq!(status, 2, "{err}");
    assert!(err.contains("cannot be used with"), "{err}");
}
