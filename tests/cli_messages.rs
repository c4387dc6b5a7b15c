//! Messages that say what to do: each bad input to `generate`, `torques`
//! or `paper` names the problem and the fix, exits with status 1 and
//! writes nothing.
use std::path::{Path, PathBuf};
use std::process::Command;

fn kanegen(args: &[&str]) -> (Option<i32>, String, String) {
    let o = Command::new(env!("CARGO_BIN_EXE_kanegen"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap();
    (o.status.code(), String::from_utf8(o.stdout).unwrap(), String::from_utf8(o.stderr).unwrap())
}

fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("messages-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// `generate` fails with exactly `message` on stderr and prints no code.
fn generate_fails(args: &[&str], message: &str) {
    let (code, stdout, stderr) = kanegen(&[&["generate"], args].concat());
    assert_eq!(code, Some(1), "{args:?}: {stderr}");
    assert_eq!(stderr, format!("error: {message}\n"), "{args:?}");
    assert!(stdout.is_empty(), "{args:?}");
}

#[test]
fn a_non_finite_lock_value_says_so() {
    generate_fails(
        &["robots/ur10.toml", "--lock", "wrist3=1e400"],
        "--lock `wrist3=1e400`: the value `1e400` is not a finite number",
    );
    generate_fails(
        &["robots/ur10.toml", "--lock", "wrist3=abc"],
        "--lock `wrist3=abc`: expected JOINT=VALUE, e.g. --lock finger=0.02 or --lock wrist=pi/2",
    );
}

#[test]
fn a_huge_lock_value_is_refused_in_four_figures() {
    // The bound on joint positions (rad or m), not the 309 digits of 1e308.
    generate_fails(
        &["robots/ur10.toml", "--lock", "wrist3=1e308"],
        "--lock `wrist3`: 1.000e308 is beyond the bound |q| <= 1e4 (rad or m) of a joint position",
    );
    generate_fails(
        &["robots/ur10.toml", "--lock", "wrist3=-12345.678"],
        "--lock `wrist3`: -1.235e4 is beyond the bound |q| <= 1e4 (rad or m) of a joint position",
    );
}

#[test]
fn a_c_file_name_as_out_is_refused_and_nothing_is_written() {
    let dir = scratch("c-out");
    for name in ["ur10.c", "ur10.h"] {
        let out = dir.join(name);
        generate_fails(
            &["robots/ur10.toml", "--lang", "c", "--out", out.to_str().unwrap()],
            &format!(
                "--out {}: with --lang c, --out names the directory that gets NAME.h and NAME.c (NAME: the robot's \
                 name), not a file: e.g. --out {}",
                out.display(),
                dir.join("ur10").display()
            ),
        );
    }
    // Rust into a file named like C: most likely a forgotten --lang c.
    let out = dir.join("ur10.c");
    generate_fails(
        &["robots/ur10.toml", "--out", out.to_str().unwrap()],
        &format!(
            "--out {}: a C file name, but --lang rust (the default) writes one Rust module: add --lang c (with \
             --out DIR) or name a .rs file",
            out.display()
        ),
    );
    // A robot that fails to generate creates no directory for its C.
    let new = dir.join("generated");
    let (code, _, stderr) =
        kanegen(&["generate", "robots/ur10.toml", "--lang", "c", "--tip", "nowhere", "--out", new.to_str().unwrap()]);
    assert_eq!(code, Some(1), "{stderr}");
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 0, "nothing written");
}

#[test]
fn a_file_of_another_kind_is_named_for_what_it_is_not() {
    // Prose, not a trajectory.
    let (code, stdout, stderr) = kanegen(&["torques", "--trajectory", "README.md", "--out", "/nonexistent/x.csv"]);
    assert_eq!(code, Some(1), "{stderr}");
    assert!(stderr.starts_with("error: README.md:"), "{stderr}");
    assert!(
        stderr.contains(": not a CSV: no header with t, q1… (the first line that is neither blank nor"),
        "{stderr}"
    );
    assert!(stdout.is_empty());
    // A robot description where the identified parameters go.
    let (code, _, stderr) = kanegen(&["generate", "robots/ur10.toml", "--parameters", "robots/ur10.toml"]);
    assert_eq!(code, Some(1), "{stderr}");
    assert!(stderr.starts_with("error: robots/ur10.toml: TOML parse error"), "{stderr}");
    assert!(
        stderr.ends_with(
            "\n  expected the identified.toml that `kanegen identify` writes (robot = \"NAME\", then [[base]] \
             entries of name, value and sigma_percent), not a robot description\n"
        ),
        "{stderr}"
    );
}

#[test]
fn the_help_describes_the_tool_for_any_arm() {
    let (code, stdout, _) = kanegen(&["--help"]);
    assert_eq!(code, Some(0));
    assert!(stdout.starts_with("Kinematics and dynamics of any robot arm (TOML or URDF)"), "{stdout}");
    assert!(!stdout.contains("UR10 kinematics"), "{stdout}");
    assert!(stdout.contains("Exit status: 0 success, 1 bad input or a runtime error, 2 a usage error, 3"), "{stdout}");
}

#[test]
fn a_lock_outside_the_joints_limits_names_them() {
    generate_fails(
        &["robots/two_finger_hand.toml", "--tip", "right_tip", "--lock", "left_base=-5"],
        "robots/two_finger_hand.toml:15: joint `left_base`: cannot be locked at -5: outside its position limits \
         [-1.571, 1.571]",
    );
    // Four significant figures, the TOML and the URDF alike (the CLI's own
    // bound of 1e4 refuses 1e308 before codegen sees it).
    for (robot, joint) in [("robots/ur10.toml", "wrist3"), ("robots/ur10.urdf", "wrist_3_joint")] {
        let lock = format!("{joint}=7.123456789");
        let (code, _, stderr) = kanegen(&["generate", robot, "--lock", &lock, "--out", "/dev/null"]);
        assert_eq!(code, Some(1), "{stderr}");
        assert!(
            stderr.contains("cannot be locked at 7.123: outside its position limits [-6.283, 6.283]\n"),
            "{robot}: {stderr}"
        );
    }
    // At the limit is inside.
    let (code, _, stderr) =
        kanegen(&["generate", "robots/two_finger_hand.toml", "--tip", "right_tip", "--lock", "left_base=-pi/2"]);
    assert_eq!(code, Some(0), "{stderr}");
}

#[test]
fn a_tip_that_names_a_joint_names_its_child_link() {
    generate_fails(
        &["robots/two_finger_hand.toml", "--tip", "left_tip_fixed"],
        "robots/two_finger_hand.toml:50: link `left_tip_fixed`: cannot be the tip: `left_tip_fixed` is a joint, and the \
         tip is a link; its child link is `left_tip`",
    );
}

#[test]
fn a_bad_frame_names_the_link_and_the_file() {
    generate_fails(
        &["robots/two_finger_hand.toml", "--tip", "left_tip", "--frames", "left_tip,nowhere"],
        "robots/two_finger_hand.toml: link `nowhere`: cannot be a frame: no link has this name",
    );
    generate_fails(
        &["robots/two_finger_hand.toml", "--tip", "left_tip", "--frames", "palm,left_tip,palm"],
        "robots/two_finger_hand.toml:12: link `palm`: is named twice as a frame: name each frame once",
    );
    generate_fails(
        &["robots/two_finger_hand.toml", "--tip", "left_tip", "--frames", "palm,,left_tip"],
        "robots/two_finger_hand.toml: frames: frame 2 of 3 is an empty link name",
    );
    generate_fails(
        &["robots/two_finger_hand.toml", "--tip", "left_tip", "--frames", "left_tip_fixed"],
        "robots/two_finger_hand.toml:50: link `left_tip_fixed`: cannot be a frame: `left_tip_fixed` is a joint, and a \
         frame is a link; its child link is `left_tip`",
    );
    generate_fails(
        &["robots/ur10.toml", "--functions", "frame_jacobians"],
        "functions: `frame_jacobians` needs frames: name their links with `--frames LINK,…` or `Config::frames`",
    );
}

#[test]
fn locking_every_joint_says_so() {
    let mut args = vec!["robots/two_finger_hand.toml"];
    for l in ["wrist=0", "left_base=0", "right_base=0", "left_tip_joint=0", "right_tip_joint=0"] {
        args.extend(["--lock", l]);
    }
    generate_fails(
        &args,
        "robots/two_finger_hand.toml: robot: robot `two_finger_hand` has no moving joint left: 5 locked and 2 fixed \
         in the file; unlock at least one joint",
    );
}

#[test]
fn a_mimic_joint_shows_the_lock_syntax() {
    generate_fails(
        &["codegen/tests/data/bad/mimic.urdf", "--tip", "l2"],
        "codegen/tests/data/bad/mimic.urdf:17: joint `j2`: mimic joints are not supported unless locked: lock it at \
         a position, e.g. `--lock j2=0` on the command line or `.lock(\"j2\", 0.0)` in a build script",
    );
    // As the message says.
    let (code, _, stderr) = kanegen(&[
        "generate",
        "codegen/tests/data/bad/mimic.urdf",
        "--tip",
        "l2",
        "--lock",
        "j2=0",
        "--functions",
        "torques",
    ]);
    assert_eq!(code, Some(0), "{stderr}");
}

#[test]
fn locked_links_are_not_moving_leaves() {
    // Both fingers moving: two leaves to choose from.
    generate_fails(
        &["robots/two_finger_hand.toml"],
        "robots/two_finger_hand.toml:61: link `right_tip`: is one of 2 moving leaf links [\"left_tip\", \"right_tip\"]: \
         name one as the tip (`--tip LINK`, `Config::tip`)",
    );
    // The left fingertip joint locked: its links are part of the proximal
    // link, which the list now names.
    generate_fails(
        &["robots/two_finger_hand.toml", "--lock", "left_tip_joint=0"],
        "robots/two_finger_hand.toml:61: link `right_tip`: is one of 2 moving leaf links [\"left_proximal\", \
         \"right_tip\"]: name one as the tip (`--tip LINK`, `Config::tip`)",
    );
    // The left finger locked: only the right one is left, and it is the tip.
    let (code, _, stderr) = kanegen(&[
        "generate",
        "robots/two_finger_hand.toml",
        "--lock",
        "left_base=0",
        "--lock",
        "left_tip_joint=0",
        "--functions",
        "torques",
    ]);
    assert_eq!(code, Some(0), "{stderr}");
    assert!(stderr.contains("(3 moving joints)"), "{stderr}");
    // Both fingers locked: the palm is the one leaf.
    let mut args = vec!["generate", "robots/two_finger_hand.toml", "--functions", "forward_kinematics"];
    for l in ["left_base=0", "right_base=0", "left_tip_joint=0", "right_tip_joint=0"] {
        args.extend(["--lock", l]);
    }
    let (code, _, stderr) = kanegen(&args);
    assert_eq!(code, Some(0), "{stderr}");
    assert!(stderr.contains("(1 moving joints)"), "{stderr}");
}

#[test]
fn output_paths_that_cannot_be_written_say_why() {
    let dir = scratch("out");
    let missing = dir.join("missing/ur10.rs");
    generate_fails(
        &["robots/ur10.toml", "--out", missing.to_str().unwrap()],
        &format!(
            "{}: the directory `{}` does not exist; create it first or choose another --out",
            missing.display(),
            dir.join("missing").display()
        ),
    );
    generate_fails(
        &["robots/ur10.toml", "--out", dir.to_str().unwrap()],
        &format!("{}: is a directory; --out takes a file name", dir.display()),
    );
    // `paper --out` takes a directory: a file there is refused before any work.
    let file = dir.join("results.txt");
    std::fs::write(&file, "keep me").unwrap();
    for out in [file.clone(), file.join("sub")] {
        let (code, stdout, stderr) = kanegen(&["paper", "--out", out.to_str().unwrap()]);
        assert_eq!(code, Some(1), "{stderr}");
        assert_eq!(
            stderr,
            format!(
                "error: {}: is a file, not a directory; --out takes a directory (created if needed)\n",
                file.display()
            )
        );
        assert!(stdout.is_empty());
    }
    assert_eq!(std::fs::read_to_string(&file).unwrap(), "keep me");
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1, "nothing else written");
}
