//! `kanegen torques` options: `--robot` (any robot file, its own joint
//! count and limits, through the recursive reference), `--strict` (exit
//! status 3), the degrees hint, `--window` larger than the trajectory,
//! `--lock` outside the limits, and messages that say what to do.

use kanegen::codegen::{algo, Config};
use kanegen::csv::{self, Table};
use std::path::Path;

use crate::common;
use common::torques_cli::{data, ok, scratch, torques, violations};

/// The repository's robot files.
fn robot(name: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("robots").join(name).to_string_lossy().into_owned()
}

/// A full-state trajectory of `n` joints, `rows` samples 10 ms apart:
/// `q_i = c_i + 0.3 sin(t + i)`, with its exact velocities and accelerations.
fn full_state_csv(path: &Path, n: usize, rows: usize, centre: &[f64]) {
    let mut cols = vec!["t".to_string()];
    for p in ["q", "qd", "qdd"] {
        cols.extend(csv::numbered(p, n));
    }
    let mut text = cols.join(",") + "\n";
    for k in 0..rows {
        let t = k as f64 * 0.01;
        let mut row = vec![t];
        row.extend((0..n).map(|i| centre[i] + 0.3 * (t + i as f64).sin()));
        row.extend((0..n).map(|i| 0.3 * (t + i as f64).cos()));
        row.extend((0..n).map(|i| -0.3 * (t + i as f64).sin()));
        text.push_str(&row.iter().map(|v| v.to_string()).collect::<Vec<_>>().join(","));
        text.push('\n');
    }
    std::fs::write(path, text).unwrap();
}

/// `prefix1..prefixN` of one output row.
fn getn(t: &Table, row: &[f64], prefix: &str, n: usize) -> Vec<f64> {
    (1..=n).map(|i| row[t.column(&format!("{prefix}{i}")).unwrap()]).collect()
}

#[test]
fn robot_gives_that_robots_torques_and_limits() {
    let dir = scratch("panda");
    let input = dir.join("panda.csv");
    // Inside every Panda position limit (joint 4 in [-3.07, -0.07], joint 6 in [-0.02, 3.75]).
    let centre = [0.0, 0.2, 0.0, -1.5, 0.0, 1.8, 0.5];
    full_state_csv(&input, 7, 21, &centre);
    let out = dir.join("panda_torques.csv");
    let (t, stdout) = ok(&input, &out, &["--robot", &robot("panda.toml")]);
    assert!(stdout.contains("robot: panda (7 moving joints), torques from the recursive Newton–Euler"), "{stdout}");
    assert!(stdout.contains("panda_joint7"), "{stdout}");
    let mb = Config::from_file(robot("panda.toml")).multibody().unwrap();
    let input = csv::read(&input).unwrap();
    assert_eq!(t.rows.len(), 21);
    assert!(t.column("tau7").is_some() && t.column("tau8").is_none());
    for (row, inp) in t.rows.iter().zip(&input.rows) {
        let (q, qd, qdd) = (getn(&input, inp, "q", 7), getn(&input, inp, "qd", 7), getn(&input, inp, "qdd", 7));
        let r = algo::rnea(&mb, &q, &qd, &qdd);
        let tau = getn(&t, row, "tau", 7);
        for i in 0..7 {
            assert!((tau[i] - r[i]).abs() < 1e-12, "tau{}: {} vs {}", i + 1, tau[i], r[i]);
        }
        let f = algo::forward_kinematics(&mb, &q);
        assert!((row[t.column("z").unwrap()] - f[2][3]).abs() < 1e-12);
        // The Panda's own limits: joint 4 in [-3.0718, -0.0698] rad, 2.61
        // rad/s on joint 5, 12 N·m on joint 7.
        let (pm, vm, tm) =
            (getn(&t, row, "pos_margin", 7), getn(&t, row, "vel_margin", 7), getn(&t, row, "tau_margin", 7));
        assert!((pm[3] - (q[3] + 3.0718).min(-0.0698 - q[3])).abs() < 1e-12, "{} at q4 = {}", pm[3], q[3]);
        assert!((vm[4] - (2.61 - qd[4].abs())).abs() < 1e-12);
        assert!((tm[6] - (12.0 - r[6].abs())).abs() < 1e-12);
    }
    assert!(violations(&out).iter().all(String::is_empty));
}

#[test]
fn the_ur10_file_through_the_reference_matches_the_generated_default() {
    let dir = scratch("ur10-file");
    let input = dir.join("ur10.csv");
    full_state_csv(&input, 6, 11, &[0.1, -1.2, 1.0, -1.4, 1.5, 0.2]);
    let (generated, stdout) = ok(&input, &dir.join("generated.csv"), &[]);
    assert!(stdout.contains("robot: ur10 (6 moving joints), torques from the generated UR10 code"), "{stdout}");
    for (file, extra) in [("ur10.toml", &[][..]), ("ur10.urdf", &["--tip", "tool0"][..])] {
        let mut args = vec!["--robot".to_string(), robot(file)];
        args.extend(extra.iter().map(|s| s.to_string()));
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let (reference, _) = ok(&input, &dir.join(format!("{file}.csv")), &args);
        for (g, r) in generated.rows.iter().zip(&reference.rows) {
            let (tg, tr) = (getn(&generated, g, "tau", 6), getn(&reference, r, "tau", 6));
            for i in 0..6 {
                assert!((tg[i] - tr[i]).abs() < 1e-10, "{file}: tau{}: {} vs {}", i + 1, tg[i], tr[i]);
            }
            let (mg, mr) = (getn(&generated, g, "tau_margin", 6), getn(&reference, r, "tau_margin", 6));
            assert!(mg.iter().zip(&mr).all(|(a, b)| (a - b).abs() < 1e-10), "{file}: {mg:?} vs {mr:?}");
        }
    }
}

/// The exit code, stdout and stderr of a run.
fn run(input: &Path, out: &Path, extra: &[&str]) -> (Option<i32>, String, String) {
    let o = torques(input, out, extra);
    (o.status.code(), String::from_utf8(o.stdout).unwrap(), String::from_utf8(o.stderr).unwrap())
}

#[test]
fn joint_columns_that_do_not_match_the_robot_are_an_error_naming_both_counts() {
    let dir = scratch("count");
    let panda = dir.join("panda.csv");
    full_state_csv(&panda, 7, 5, &[0.0, 0.2, 0.0, -1.5, 0.0, 1.8, 0.5]);
    let out = dir.join("out.csv");
    let (code, stdout, stderr) = run(&panda, &out, &[]);
    assert_eq!(code, Some(1), "{stderr}");
    assert_eq!(
        stderr,
        format!(
            "error: {}:1: the file has 7 joint columns (q1..q7), but the robot `ur10` has 6 moving joints \
             (q1..q6); name another robot with --robot ROBOT.{{toml,urdf}}\n",
            panda.display()
        )
    );
    assert!(stdout.is_empty() && !out.exists());
    let ur10 = dir.join("ur10.csv");
    full_state_csv(&ur10, 6, 5, &[0.0; 6]);
    let (code, _, stderr) = run(&ur10, &out, &["--robot", &robot("panda.toml")]);
    assert_eq!(code, Some(1), "{stderr}");
    assert!(
        stderr.ends_with(
            ":1: the file has 6 joint columns (q1..q6), but the robot `panda` has 7 moving joints (q1..q7)\n"
        ),
        "{stderr}"
    );
    // The right q columns but one velocity too many.
    std::fs::write(&ur10, "t,q1,q2,q3,q4,q5,q6,qd7\n0,0,0,0,0,0,0,0\n").unwrap();
    let (code, _, stderr) = run(&ur10, &out, &[]);
    assert_eq!(code, Some(1));
    assert!(stderr.contains(":1: column `qd7`: the robot `ur10` has 6 moving joints (qd1..qd6)"), "{stderr}");
    assert!(!out.exists());
}

#[test]
fn strict_fails_with_status_3_when_a_limit_is_exceeded() {
    let dir = scratch("strict");
    let out = dir.join("fast_torques.csv");
    let (code, stdout, stderr) = run(&data("too_fast.csv"), &out, &["--strict"]);
    assert_eq!(code, Some(3), "{stderr}");
    assert!(stdout.contains("LIMITS VIOLATED at 3 of 5 samples"), "{stdout}");
    assert_eq!(stderr, format!("error: --strict: 3 of 5 samples violate a limit (see {})\n", out.display()));
    // The report is written in full all the same.
    assert_eq!(violations(&out), ["", "", "qd1", "qd1", "qd1"]);
    // Within the limits, --strict succeeds.
    let (code, _, stderr) = run(&data("full_state.csv"), &dir.join("full.csv"), &["--strict"]);
    assert_eq!(code, Some(0), "{stderr}");
}

#[test]
fn a_trajectory_in_degrees_gets_a_hint() {
    let dir = scratch("degrees");
    let (deg, rad) = (dir.join("deg.csv"), dir.join("rad.csv"));
    let mut text = (String::from("t,q1,q2,q3,q4,q5,q6\n"), String::from("t,q1,q2,q3,q4,q5,q6\n"));
    for k in 0..21 {
        let t = k as f64 * 0.05;
        // The paper's start pose (degrees), turning joint 1 slowly.
        let q = [10.0 * t, -120.0, -90.0, -180.0, -159.0, 0.0];
        text.0.push_str(&format!("{t},{}\n", q.map(|v| v.to_string()).join(",")));
        text.1.push_str(&format!("{t},{}\n", q.map(|v| v.to_radians().to_string()).join(",")));
    }
    std::fs::write(&deg, text.0).unwrap();
    std::fs::write(&rad, text.1).unwrap();
    let (code, stdout, _) = run(&deg, &dir.join("deg_out.csv"), &[]);
    assert_eq!(code, Some(0));
    assert!(stdout.contains("LIMITS VIOLATED at 21 of 21 samples"), "{stdout}");
    assert!(
        stdout
            .contains("hint: |q4| reaches 180 rad (29 turns): are the joint columns in degrees? kanegen reads radians"),
        "{stdout}"
    );
    let (code, stdout, _) = run(&rad, &dir.join("rad_out.csv"), &[]);
    assert_eq!(code, Some(0));
    assert!(stdout.contains("all samples within") && !stdout.contains("hint"), "{stdout}");
    // Small numbers, but most samples violate: the hint names that.
    let (_, stdout, _) = run(&data("too_fast.csv"), &dir.join("fast.csv"), &[]);
    assert!(stdout.contains("hint: 3 of 5 samples violate a limit: are the joint columns in degrees"), "{stdout}");
}

#[test]
fn a_window_larger_than_the_trajectory_is_an_error() {
    let dir = scratch("big-window");
    let out = dir.join("out.csv");
    let (code, stdout, stderr) = run(&data("quadratic_q_only.csv"), &out, &["--window", "13"]);
    assert_eq!(code, Some(1), "{stderr}");
    assert!(
        stderr.ends_with(":13: --window 13 is larger than the trajectory (11 samples): the window must fit in it\n"),
        "{stderr}"
    );
    assert!(stdout.is_empty() && !out.exists());
    // The whole trajectory is a window that fits.
    let (t, stdout) = ok(&data("quadratic_q_only.csv"), &out, &["--window", "11"]);
    assert!(stdout.contains("over 11 samples") && t.rows.len() == 11, "{stdout}");
}

#[test]
fn locks_outside_the_limits_and_options_without_a_robot_are_refused() {
    let dir = scratch("lock");
    let input = dir.join("hand.csv");
    full_state_csv(&input, 3, 5, &[0.0; 3]);
    let out = dir.join("out.csv");
    let hand = robot("two_finger_hand.toml");
    let base = ["--robot", hand.as_str(), "--tip", "right_tip", "--lock", "left_tip_joint=0"];
    let (code, _, stderr) = run(&input, &out, &[&base[..], &["--lock", "left_base=-5"]].concat());
    assert_eq!(code, Some(1), "{stderr}");
    assert!(
        stderr.contains("joint `left_base`: cannot be locked at -5: outside its position limits [-1.571, 1.571]"),
        "{stderr}"
    );
    let (code, stdout, stderr) = run(&input, &out, &[&base[..], &["--lock", "left_base=pi/4"]].concat());
    assert_eq!(code, Some(0), "{stderr}");
    assert!(stdout.contains("two_finger_hand (3 moving joints)"), "{stdout}");
    let (code, _, stderr) = run(&input, &dir.join("o2.csv"), &["--lock", "wrist3=0"]);
    assert_eq!((code, stderr.as_str()), (Some(1), "error: --tip and --lock need --robot ROBOT.{toml,urdf}\n"));
    let (code, _, stderr) = run(&input, &dir.join("o2.csv"), &["--robot", &hand, "--lock", "wrist=1e400"]);
    assert_eq!(code, Some(1));
    assert!(stderr.contains("--lock `wrist=1e400`: the value `1e400` is not a finite number"), "{stderr}");
}

#[test]
fn a_semicolon_file_and_a_missing_output_directory_say_what_to_do() {
    let dir = scratch("messages");
    let input = dir.join("excel.csv");
    std::fs::write(&input, "t;q1;q2;q3;q4;q5;q6\n0;0;0;0;0;0;0\n").unwrap();
    let (code, _, stderr) = run(&input, &dir.join("out.csv"), &[]);
    assert_eq!(code, Some(1));
    assert!(stderr.contains("excel.csv:1: the header `t;q1;q2;q3;q4;q5;q6` has no commas but is separated by `;`: fields must be separated by commas"), "{stderr}");
    let missing = dir.join("no/such/dir/out.csv");
    let (code, _, stderr) = run(&data("quadratic_q_only.csv"), &missing, &[]);
    assert_eq!(code, Some(1));
    assert_eq!(
        stderr,
        format!(
            "error: {}: the directory `{}` does not exist; create it first or choose another --out\n",
            missing.display(),
            dir.join("no/such/dir").display()
        )
    );
}
