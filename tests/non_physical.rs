//! Non-physical trajectories in `kanegen torques`: a position beyond the
//! stated bound |q| <= 1e4 (rad or m) is refused with its line, a sample
//! whose torques come out non-finite is refused with its line (never
//! reported as a safe margin), and large numbers print in scientific
//! notation instead of hundreds of digits.

use kanegen::arm::MAX_ABS_POSITION;
use std::path::Path;

use crate::common;
use common::torques_cli::{csv_with_text, scratch, torques};

/// A UR10 trajectory of five samples 0.1 s apart, all at `q`, `qd`, zero
/// acceleration, with velocities and accelerations given.
fn full_state(path: &Path, q: [&str; 6], qd: [&str; 6]) {
    let mut text = String::from("t,q1,q2,q3,q4,q5,q6,qd1,qd2,qd3,qd4,qd5,qd6,qdd1,qdd2,qdd3,qdd4,qdd5,qdd6\n");
    for k in 0..5 {
        text.push_str(&format!("{},{},{},0,0,0,0,0,0\n", k as f64 * 0.1, q.join(","), qd.join(",")));
    }
    std::fs::write(path, text).unwrap();
}

/// The longest run of digits in `text`.
fn longest_digit_run(text: &str) -> usize {
    text.split(|c: char| !c.is_ascii_digit()).map(str::len).max().unwrap_or(0)
}

#[test]
fn a_position_beyond_the_bound_is_refused_with_its_line() {
    assert_eq!(MAX_ABS_POSITION, 1e4);
    let dir = scratch("huge-q");
    let input = dir.join("huge.csv");
    // The file: one sample of q1 = 1e300, differentiated.
    std::fs::write(&input, "t,q1,q2,q3,q4,q5,q6\n0,0,0,0,0,0,0\n0.1,1e300,0,0,0,0,0\n0.2,0,0,0,0,0,0\n").unwrap();
    let out = dir.join("huge_torques.csv");
    let o = torques(&input, &out, &[]);
    let stderr = String::from_utf8(o.stderr).unwrap();
    assert_eq!(o.status.code(), Some(1), "{stderr}");
    assert_eq!(
        stderr,
        format!(
            "error: {}:3: q1 = 1.000e300: beyond the bound |q| <= 1e4 (rad or m) of a joint position\n",
            input.display()
        )
    );
    assert!(o.stdout.is_empty() && !out.exists());
    // Just beyond the bound is refused, at the bound accepted.
    full_state(&input, ["0", "0", "0", "-10000.5", "0", "0"], ["0"; 6]);
    let o = torques(&input, &out, &[]);
    let stderr = String::from_utf8(o.stderr).unwrap();
    assert_eq!(o.status.code(), Some(1), "{stderr}");
    assert!(stderr.ends_with(":2: q4 = -1.000e4: beyond the bound |q| <= 1e4 (rad or m) of a joint position\n"));
    full_state(&input, ["0", "0", "0", "-10000", "0", "0"], ["0"; 6]);
    let o = torques(&input, &out, &[]);
    assert_eq!(o.status.code(), Some(0), "{}", String::from_utf8_lossy(&o.stderr));
}

#[test]
fn non_finite_torques_are_refused_with_their_line() {
    let dir = scratch("inf-tau");
    let input = dir.join("fast.csv");
    // qd1 = 1e200 rad/s: the centripetal terms overflow to ±inf (and NaN).
    full_state(&input, ["0", "-1.57", "1.57", "0", "0", "0"], ["1e200", "0", "0", "0", "0", "0"]);
    let out = dir.join("fast_torques.csv");
    let o = torques(&input, &out, &[]);
    let stderr = String::from_utf8(o.stderr).unwrap();
    assert_eq!(o.status.code(), Some(1), "{stderr}");
    let want = format!("error: {}:2: tau", input.display());
    assert!(stderr.starts_with(&want), "{stderr}");
    assert!(
        stderr.ends_with(
            " at t = 0 s: the model gives no finite result for this sample (are q, qd or qdd far too large?)\n"
        ),
        "{stderr}"
    );
    assert!(stderr.contains(" is inf ") || stderr.contains(" is -inf ") || stderr.contains(" is NaN "), "{stderr}");
    assert!(o.stdout.is_empty() && !out.exists());
}

#[test]
fn large_numbers_print_in_scientific_notation() {
    let dir = scratch("large");
    let input = dir.join("large.csv");
    // Finite but absurd: 5000 rad on joint 4 and 1e7 rad/s on joint 1.
    full_state(&input, ["0", "-1.57", "1.57", "5000", "0", "0"], ["1e7", "0", "0", "0", "0", "0"]);
    let out = dir.join("large_torques.csv");
    let o = torques(&input, &out, &[]);
    let stdout = String::from_utf8(o.stdout).unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", String::from_utf8_lossy(&o.stderr));
    // The degrees hint with four significant figures.
    assert!(stdout.contains("hint: |q4| reaches 5000 rad (796 turns): are the joint columns in degrees?"), "{stdout}");
    // The torques are of order 1e14 N·m: in the table as 1.234e14, never as
    // fifteen digits and three decimals.
    let table = csv_with_text(&out);
    let tau1 = table.rows[0][table.column("tau2").unwrap()].abs();
    assert!(tau1 > 1e12, "tau2 = {tau1:e}");
    let line = stdout.lines().find(|l| l.trim_start().starts_with("2 ")).unwrap();
    assert!(line.contains('e'), "{line}");
    // (At most 8: the scratch path holds the process id.)
    assert!(longest_digit_run(&stdout) <= 8, "{stdout}");
    let text = std::fs::read_to_string(&out).unwrap();
    assert!(longest_digit_run(&text) <= 17, "a number of more than 17 digits:\n{text}");
}
