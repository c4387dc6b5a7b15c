//! `kanegen generate`'s warnings on stderr (`warning: FILE:LINE: ELEMENT: …`,
//! `note: …` for the URDF friction taken), `--strict-urdf` and `--no-friction`.
use std::process::Command;

fn kanegen(args: &[&str]) -> (bool, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_kanegen"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap();
    (out.status.success(), String::from_utf8(out.stdout).unwrap(), String::from_utf8(out.stderr).unwrap())
}

#[test]
fn unknown_urdf_elements_warn_and_strict_refuses_them() {
    let (ok, code, err) = kanegen(&["generate", "codegen/tests/data/warn/unknown.urdf"]);
    assert!(ok, "{err}");
    assert!(code.contains("pub fn torques("));
    for line in [
        "warning: codegen/tests/data/warn/unknown.urdf:8: link `l2`: unknown element `<inertail>` in `<link>`: ignored",
        "warning: codegen/tests/data/warn/unknown.urdf:21: joint `j2`: unknown attribute `xzy` of `<origin>`: ignored",
        "warning: codegen/tests/data/warn/unknown.urdf:23: joint `j2`: unknown element `<axsi>` in `<joint>`: ignored",
    ] {
        assert!(err.lines().any(|l| l.starts_with(line)), "{line}\n{err}");
    }
    let dir = std::env::temp_dir().join(format!("kanegen-strict-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("unknown.rs");
    let (ok, _, err) =
        kanegen(&["generate", "codegen/tests/data/warn/unknown.urdf", "--strict-urdf", "--out", out.to_str().unwrap()]);
    assert!(!ok);
    assert!(
        err.starts_with("error: codegen/tests/data/warn/unknown.urdf:8: link `l2`: unknown element `<inertail>`"),
        "{err}"
    );
    assert!(!err.contains("warning:"), "strict mode prints the refusal, not the warnings: {err}");
    assert!(!out.exists(), "no output file");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn degrees_warn_but_generate() {
    let (ok, _, err) = kanegen(&["generate", "codegen/tests/data/warn/degrees.toml"]);
    assert!(ok, "{err}");
    let want =
        "warning: codegen/tests/data/warn/degrees.toml:12: joint `j2`: `alpha` = 90 rad is more than a full turn";
    assert!(err.contains(want), "{err}");
    let (ok, _, err) = kanegen(&["generate", "codegen/tests/data/warn/degrees.urdf"]);
    assert!(ok, "{err}");
    assert!(err.contains("degrees.urdf:15: joint `j1`: `<limit lower>` = -115 rad"), "{err}");
}

#[test]
fn urdf_friction_is_announced_and_no_friction_leaves_it_out() {
    let (ok, with, err) = kanegen(&["generate", "codegen/tests/data/warn/friction.urdf"]);
    assert!(ok, "{err}");
    let note =
        "note: codegen/tests/data/warn/friction.urdf:22: joint `j2`: `<dynamics damping=\"1\" friction=\"0.5\">` \
                taken as joint friction: viscous 1 N·m·s/rad, Coulomb 0.5 N·m";
    assert!(err.contains(note), "{err}");
    let (ok, without, err) = kanegen(&["generate", "codegen/tests/data/warn/friction.urdf", "--no-friction"]);
    assert!(ok, "{err}");
    assert!(!err.contains("note:"), "{err}");
    let (_, rigid, _) = kanegen(&["generate", "codegen/tests/data/warn/no_friction.urdf"]);
    assert_ne!(with, without);
    assert_eq!(without, rigid, "--no-friction = the same robot without <dynamics>");
    // The shipped robots print no warning.
    let (ok, _, err) = kanegen(&["generate", "robots/ur10.urdf", "--functions", "torques"]);
    assert!(ok && !err.contains("warning:") && !err.contains("note:"), "{err}");
}
