//! `torques --robot`, `identify`, `excite` and `simulate-recording` print
//! the robot file's warnings on stderr as `generate` does (an unknown URDF
//! element, with its line), and the notice of a URDF joint friction taken
//! only when the command computes with that friction.
use std::path::{Path, PathBuf};
use std::process::Command;

fn kanegen(dir: &Path, args: &[&str]) -> String {
    let o = Command::new(env!("CARGO_BIN_EXE_kanegen")).args(args).current_dir(dir).output().unwrap();
    let stderr = String::from_utf8(o.stderr).unwrap();
    assert!(o.status.success(), "{args:?}: {stderr}");
    stderr
}

fn scratch() -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("robot-warnings-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

const UNKNOWN: &str = "warning: arm.urdf:22: joint `j2`: unknown element `<axsi>` in `<joint>`: ignored (a joint holds";
const FRICTION: &str = "note: arm.urdf:23: joint `j2`: `<dynamics damping=\"1\" friction=\"0.5\">` taken as joint \
                        friction: viscous 1 N·m·s/rad, Coulomb 0.5 N·m";

#[test]
fn every_command_with_a_robot_file_prints_its_warnings() {
    let dir = scratch();
    let friction = include_str!("../codegen/tests/data/warn/friction.urdf");
    // Line 22: a misspelt second `<axis>`; line 23: the friction.
    let urdf = friction.replacen("<axis xyz=\"0 1 0\"/>", "<axis xyz=\"0 1 0\"/>\n    <axsi xyz=\"1 0 0\"/>", 1);
    assert_eq!(urdf.lines().nth(21).map(str::trim), Some("<axsi xyz=\"1 0 0\"/>"));
    std::fs::write(dir.join("arm.urdf"), urdf).unwrap();
    let run = |args: &[&str]| kanegen(&dir, args);
    let warns = |stderr: &str, note: bool| {
        assert_eq!(stderr.matches(UNKNOWN).count(), 1, "{stderr}");
        assert_eq!(stderr.contains(FRICTION), note, "{stderr}");
    };
    // The trajectory does not depend on friction: no notice.
    let args = ["excite", "arm.urdf", "--duration", "2", "--evaluations", "10", "--out", "ex.csv"];
    warns(&run(&args), false);
    warns(&run(&["simulate-recording", "arm.urdf", "--trajectory", "ex.csv", "--out", "rec.csv"]), true);
    let replaced = ["simulate-recording", "arm.urdf", "--trajectory", "ex.csv", "--friction", "0.1,0.1"];
    warns(&run(&[&replaced[..], &["--out", "rec2.csv"]].concat()), false);
    warns(&run(&["identify", "arm.urdf", "--data", "rec.csv", "--out", "id.toml"]), true);
    // Identified, the file's friction is not used.
    warns(&run(&["identify", "arm.urdf", "--data", "rec.csv", "--friction", "--out", "idf.toml"]), false);
    warns(&run(&["torques", "--trajectory", "ex.csv", "--robot", "arm.urdf", "--out", "tq.csv"]), true);
    // With identified parameters: the friction notice only if the file has none.
    let identified = ["torques", "--trajectory", "ex.csv", "--robot", "arm.urdf", "--parameters"];
    warns(&run(&[&identified[..], &["id.toml", "--out", "tq1.csv"]].concat()), true);
    warns(&run(&[&identified[..], &["idf.toml", "--out", "tq2.csv"]].concat()), false);
    let _ = std::fs::remove_dir_all(&dir);
}
