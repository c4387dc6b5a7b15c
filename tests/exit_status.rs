//! The exit statuses of the README's table, for every subcommand: 0
//! success, 1 bad input or a runtime error, 2 a usage error (clap's), 3 a
//! limit violation under `torques --strict`.
use std::process::Command;

/// The exit status and stderr of `kanegen ARGS` run in the repository.
fn status(args: &[&str]) -> (i32, String) {
    let o = Command::new(env!("CARGO_BIN_EXE_kanegen"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap();
    (o.status.code().expect("exited, not killed"), String::from_utf8(o.stderr).unwrap())
}

/// A scratch path that does not exist yet.
fn scratch(name: &str) -> String {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("exit-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name).to_str().unwrap().to_string()
}

#[test]
fn usage_errors_exit_2_in_every_subcommand() {
    let cases: [&[&str]; 12] = [
        &[],
        &["excite", "robots/ur10.toml", "--harmonics", "few"],
        &["simulate-recording", "robots/ur10.toml"],
        &["no-such-command"],
        &["paper", "--bogus"],
        &["rehab", "--bogus"],
        &["torques", "--trajectory", "tests/data/full_state.csv", "--windw", "5"],
        &["torques", "--trajectory", "tests/data/full_state.csv", "--window", "five"],
        &["identify", "robots/ur10.toml"],
        &["summary", "--states", "many"],
        &["generate", "robots/ur10.toml", "--lang", "cpp"],
        &["generate"],
    ];
    for args in cases {
        let (code, stderr) = status(args);
        assert_eq!(code, 2, "{args:?}: {stderr}");
        assert!(stderr.contains("Usage: kanegen") || stderr.contains("try '--help'"), "{args:?}: {stderr}");
    }
}

#[test]
fn bad_input_exits_1_in_every_subcommand() {
    let file = scratch("a-file");
    std::fs::write(&file, "x").unwrap();
    let cases: [&[&str]; 10] = [
        &["paper", "--out", &file],
        &["rehab", "--out", &file],
        &["excite", "robots/no-such-robot.toml", "--out", &scratch("e.csv")],
        &["simulate-recording", "robots/ur10.toml", "--trajectory", "tests/data/nan.csv", "--out", &scratch("r.csv")],
        &["torques", "--trajectory", "tests/data/nan.csv", "--out", &scratch("nan_torques.csv")],
        &["torques", "--trajectory", "tests/data/full_state.csv", "--window", "4"],
        &["identify", "robots/ur10.toml", "--data", "tests/data/identify/nan.csv", "--out", &scratch("i.toml")],
        &["generate", "robots/no-such-robot.toml"],
        &["generate", "robots/ur10.toml", "--lang", "c", "--out", "ur10.c"],
        &["generate", "robots/ur10.urdf", "--frames", "forearm_link,wrist_9_link"],
    ];
    for args in cases {
        let (code, stderr) = status(args);
        assert_eq!(code, 1, "{args:?}: {stderr}");
        assert!(stderr.starts_with("error: ") && !stderr.contains("panicked"), "{args:?}: {stderr}");
    }
    // `summary` reads no input; its options are all checked by clap.
}

#[test]
fn success_exits_0_and_a_violation_under_strict_exits_3() {
    for args in [&["--help"][..], &["--version"], &["generate", "--help"], &["summary", "--states", "2"]] {
        let (code, stderr) = status(args);
        assert_eq!(code, 0, "{args:?}: {stderr}");
    }
    let (code, stderr) = status(&["generate", "robots/ur10.toml", "--functions", "gravity", "--out", &scratch("g.rs")]);
    assert_eq!(code, 0, "{stderr}");
    let fast = ["torques", "--trajectory", "tests/data/too_fast.csv", "--out"];
    // A violation is reported but is not a failure without --strict ...
    let (code, stderr) = status(&[&fast[..], &[&scratch("fast1.csv")]].concat());
    assert_eq!((code, stderr.as_str()), (0, ""));
    // ... and is status 3 with it, distinct from a usage error's 2.
    let (code, stderr) = status(&[&fast[..], &[&scratch("fast2.csv"), "--strict"]].concat());
    assert_eq!(code, 3, "{stderr}");
    assert!(stderr.starts_with("error: --strict: 3 of 5 samples violate a limit"), "{stderr}");
    let (code, stderr) =
        status(&["torques", "--trajectory", "tests/data/full_state.csv", "--out", &scratch("ok.csv"), "--strict"]);
    assert_eq!(code, 0, "{stderr}");
}
