//! `kanegen torques --trajectory FILE.csv [--out FILE.csv]` on good and bad
//! files: torques equal the recursive inverse dynamics, the documented
//! differentiation is exact for quadratics and O(h²) otherwise, limits are
//! flagged, and every bad input gets a line-numbered error, a non-zero
//! exit and no output file. The other options: `tests/torques_options.rs`.

use kanegen::codegen::{algo, Config, Robot};
use kanegen::csv::{self, Table};
use std::process::Command;

use crate::common;
use common::torques_cli::{csv_with_text, data, ok, scratch, torques, violations};

fn get6(t: &Table, row: &[f64], prefix: &str) -> [f64; 6] {
    std::array::from_fn(|i| row[t.column(&format!("{prefix}{}", i + 1)).unwrap()])
}

#[test]
fn given_velocities_and_accelerations_give_the_reference_torques() {
    let mb = Config::new(Robot::ur10()).multibody().unwrap();
    let dir = scratch("full");
    let out = dir.join("full_torques.csv");
    let (t, stdout) = ok(&data("full_state.csv"), &out, &[]);
    // Its `note` column holds text, which the tool ignores.
    let input = csv::read_selected(&data("full_state.csv"), kanegen::trajectory::is_trajectory_column).unwrap();
    assert!(input.column("note").is_none());
    assert_eq!(t.rows.len(), input.rows.len());
    assert!(stdout.contains("velocities: from the file; accelerations: from the file"), "{stdout}");
    assert!(stdout.contains("all samples within"), "{stdout}");
    for (row, inp) in t.rows.iter().zip(&input.rows) {
        let (q, qd, qdd) = (get6(&input, inp, "q"), get6(&input, inp, "qd"), get6(&input, inp, "qdd"));
        assert_eq!(row[0], inp[input.column("t").unwrap()]);
        let r = algo::rnea(&mb, &q[..], &qd[..], &qdd[..]);
        let tau = get6(&t, row, "tau");
        for i in 0..6 {
            assert!((tau[i] - r[i]).abs() < 1e-10, "tau{}: {} vs {}", i + 1, tau[i], r[i]);
        }
        let f = algo::forward_kinematics(&mb, &q[..]);
        for (i, c) in ["x", "y", "z"].iter().enumerate() {
            assert!((row[t.column(c).unwrap()] - f[i][3]).abs() < 1e-12);
        }
        // Margins: distance to ±2π, to the velocity and to the torque limits.
        let pm = get6(&t, row, "pos_margin");
        let vm = get6(&t, row, "vel_margin");
        let tm = get6(&t, row, "tau_margin");
        assert!((pm[0] - (std::f64::consts::TAU - q[0].abs())).abs() < 1e-12);
        assert!((vm[1] - (2.094 - qd[1].abs())).abs() < 1e-12);
        assert!((tm[2] - (150.0 - r[2].abs())).abs() < 1e-9);
    }
    assert!(violations(&out).iter().all(String::is_empty));
}

#[test]
fn differentiation_is_exact_for_quadratic_motion_with_uneven_steps() {
    let mb = Config::new(Robot::ur10()).multibody().unwrap();
    let dir = scratch("quadratic");
    let out = dir.join("q_torques.csv");
    let (t, stdout) = ok(&data("quadratic_q_only.csv"), &out, &[]);
    assert!(stdout.contains("centred quadratic fit over 5 samples"), "{stdout}");
    // The fixture's q(t) = a + b t + c t².
    let b = [0.2, 0.15, -0.3, 0.4, -0.5, 0.6];
    let c = [0.3, -0.2, 0.25, -0.4, 0.5, -0.6];
    let input = csv::read(&data("quadratic_q_only.csv")).unwrap();
    assert_eq!(t.rows.len(), 11);
    let (mut dv, mut da, mut dt) = (0.0_f64, 0.0_f64, 0.0_f64);
    for (row, inp) in t.rows.iter().zip(&input.rows) {
        let time = row[0];
        let q = get6(&input, inp, "q");
        let qd: [f64; 6] = std::array::from_fn(|i| b[i] + 2.0 * c[i] * time);
        let qdd: [f64; 6] = std::array::from_fn(|i| 2.0 * c[i]);
        let (got_qd, got_qdd) = (get6(&t, row, "qd"), get6(&t, row, "qdd"));
        let r = algo::rnea(&mb, &q[..], &qd[..], &qdd[..]);
        let tau = get6(&t, row, "tau");
        for i in 0..6 {
            dv = dv.max((got_qd[i] - qd[i]).abs());
            da = da.max((got_qdd[i] - qdd[i]).abs());
            dt = dt.max((tau[i] - r[i]).abs());
        }
    }
    assert!(dv < 1e-12, "q̇ off by {dv:e}");
    assert!(da < 1e-10, "q̈ off by {da:e}");
    assert!(dt < 1e-9, "τ off by {dt:e}");
}

#[test]
fn differentiation_of_a_smooth_motion_is_second_order_accurate() {
    // q_i(t) = A sin(ω t + φ_i) at h = 10 ms. The 5-point quadratic fit's
    // leading errors at interior samples are (17/30) h² q''' for q̇ and
    // (31/84) h² q'''' for q̈: 2.3e-4 rad/s and 3.0e-4 rad/s² here.
    let (amp, w, h) = (0.5, 2.0, 0.01);
    let dir = scratch("smooth");
    let input = dir.join("smooth.csv");
    let mut text = String::from("t,q1,q2,q3,q4,q5,q6\n");
    let n = 101;
    for k in 0..n {
        let t = k as f64 * h;
        let q: Vec<String> = (0..6).map(|i| format!("{}", -1.0 + amp * (w * t + i as f64).sin())).collect();
        text.push_str(&format!("{t},{}\n", q.join(",")));
    }
    std::fs::write(&input, text).unwrap();
    let out = dir.join("smooth_torques.csv");
    let (t, _) = ok(&input, &out, &[]);
    let (mut dv, mut da, mut dv_end) = (0.0_f64, 0.0_f64, 0.0_f64);
    for (k, row) in t.rows.iter().enumerate() {
        let time = row[0];
        let (qd, qdd) = (get6(&t, row, "qd"), get6(&t, row, "qdd"));
        for i in 0..6 {
            let ph = w * time + i as f64;
            let ev = (qd[i] - amp * w * ph.cos()).abs();
            let ea = (qdd[i] + amp * w * w * ph.sin()).abs();
            if (2..n - 2).contains(&k) {
                dv = dv.max(ev);
                da = da.max(ea);
            } else {
                dv_end = dv_end.max(ev);
            }
        }
    }
    let (bv, ba) = (17.0 / 30.0 * h * h * amp * w.powi(3), 31.0 / 84.0 * h * h * amp * w.powi(4));
    assert!(dv <= 1.01 * bv && dv > 0.9 * bv, "interior q̇ error {dv:e}, expected about {bv:e}");
    assert!(da <= 1.01 * ba && da > 0.9 * ba, "interior q̈ error {da:e}, expected about {ba:e}");
    assert!(dv_end < 10.0 * bv, "end q̇ error {dv_end:e}");
    // A wider window smooths more and errs more on a clean signal.
    let out7 = dir.join("smooth7.csv");
    let (t7, stdout) = ok(&input, &out7, &["--window", "7"]);
    assert!(stdout.contains("over 7 samples"), "{stdout}");
    let e7 = t7.rows[50][t7.column("qd1").unwrap()] - amp * w * (w * 0.5).cos();
    assert!(e7.abs() > dv && e7.abs() < 3.0 * bv, "window 7 error {e7:e}");
}

#[test]
fn every_limit_violation_is_flagged() {
    let dir = scratch("fast");
    let out = dir.join("fast_torques.csv");
    let (t, stdout) = ok(&data("too_fast.csv"), &out, &[]);
    let v = violations(&out);
    assert_eq!(v, ["", "", "qd1", "qd1", "qd1"]);
    let vm = t.column("vel_margin1").unwrap();
    assert!((t.rows[2][vm] - (2.094 - 3.0)).abs() < 1e-12);
    assert!(stdout.contains("LIMITS VIOLATED at 3 of 5 samples; first at t = 0.2 s (line 4): qd1"), "{stdout}");
}

#[test]
fn position_and_torque_violations_are_flagged() {
    let dir = scratch("limits");
    let input = dir.join("limits.csv");
    // Row 2: q1 beyond +2π. Row 3: a shoulder acceleration of 200 rad/s²
    // needs far more than the 330 N·m limit. Row 4: both.
    let zeros = "0,0,0,0,0,0";
    let text = format!(
        "t,q1,q2,q3,q4,q5,q6,qd1,qd2,qd3,qd4,qd5,qd6,qdd1,qdd2,qdd3,qdd4,qdd5,qdd6\n\
         0,0,-1.5707963267948966,0,-1.5707963267948966,0,0,{zeros},{zeros}\n\
         0.1,6.5,-1.5707963267948966,0,-1.5707963267948966,0,0,{zeros},{zeros}\n\
         0.2,0,-1.5707963267948966,0,-1.5707963267948966,0,0,{zeros},0,200,0,0,0,0\n\
         0.3,-6.5,-1.5707963267948966,0,-1.5707963267948966,0,0,{zeros},0,200,0,0,0,0\n"
    );
    std::fs::write(&input, text).unwrap();
    let out = dir.join("limits_torques.csv");
    let (t, _) = ok(&input, &out, &[]);
    let v = violations(&out);
    assert_eq!(v[..2], ["", "q1"]);
    // The shoulder's acceleration also couples into other joints' torques.
    assert!(v[2].split(' ').any(|x| x == "tau2") && !v[2].contains('q'), "{v:?}");
    assert!(v[3].starts_with("q1 ") && v[3].split(' ').any(|x| x == "tau2"), "{v:?}");
    let pm = t.column("pos_margin1").unwrap();
    assert!((t.rows[1][pm] - (2.0 * std::f64::consts::PI - 6.5)).abs() < 1e-12);
    let tm = t.column("tau_margin2").unwrap();
    assert!(t.rows[2][tm] < 0.0 && t.rows[0][tm] > 0.0);
}

#[test]
fn vanishing_time_steps_are_refused_not_turned_into_nan() {
    let dir = scratch("tiny-steps");
    let input = dir.join("tiny.csv");
    std::fs::write(&input, "t,q1,q2,q3,q4,q5,q6\n0,0,0,0,0,0,0\n1e-310,1,0,0,0,0,0\n2e-310,0,0,0,0,0,0\n").unwrap();
    let out = dir.join("tiny_torques.csv");
    let o = torques(&input, &out, &[]);
    let stderr = String::from_utf8(o.stderr).unwrap();
    assert_eq!(o.status.code(), Some(1), "{stderr}");
    assert!(stderr.contains("tiny.csv:2: ") && stderr.contains("is not finite"), "{stderr}");
    assert!(!out.exists());
}

#[test]
fn the_default_output_sits_next_to_the_input() {
    let dir = scratch("default");
    let input = dir.join("session.csv");
    std::fs::copy(data("quadratic_q_only.csv"), &input).unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_kanegen")).args(["torques", "--trajectory"]).arg(&input).output().unwrap();
    assert!(o.status.success());
    assert_eq!(csv_with_text(&dir.join("session_torques.csv")).rows.len(), 11);
}

/// Runs a bad file; checks the exit code, the message and that no output
/// file appeared (nor the temporary file).
fn bad(name: &str, expected: &str) {
    let dir = scratch(&format!("bad-{}", name.trim_end_matches(".csv")));
    let out = dir.join("out.csv");
    let o = torques(&data(name), &out, &[]);
    let stderr = String::from_utf8(o.stderr).unwrap();
    assert_eq!(o.status.code(), Some(1), "{name}: exit {:?}, stderr {stderr}", o.status);
    assert!(!stderr.contains("panicked"), "{name}: {stderr}");
    let want = format!("error: {}{expected}", data(name).display());
    assert!(stderr.starts_with(&want), "{name}:\n  got  {stderr}  want {want}");
    assert!(o.stdout.is_empty(), "{name}: printed {}", String::from_utf8_lossy(&o.stdout));
    let left: Vec<_> = std::fs::read_dir(&dir).unwrap().collect();
    assert!(left.is_empty(), "{name}: left files behind: {left:?}");
}

#[test]
fn a_missing_column_is_an_error_on_the_header_line() {
    bad("missing_column.csv", ":1: missing column `q4` in the header");
}

#[test]
fn a_non_number_is_an_error_on_its_line() {
    bad("not_a_number.csv", ":4: column `q3`: `1..57` is not a number");
}

#[test]
fn non_increasing_time_is_an_error_on_its_line() {
    bad("time_not_increasing.csv", ":4: time must increase strictly: t = 0.1 follows t = 0.1 (line 3)");
}

#[test]
fn a_nan_is_an_error_on_its_line() {
    bad("nan.csv", ":5: column `q4`: `NaN` is not a finite number");
}

#[test]
fn an_empty_file_is_an_error() {
    bad("empty.csv", ":1: the file is empty");
    bad("header_only.csv", ":1: no data rows after the header");
}

#[test]
fn other_malformed_files_are_errors_too() {
    bad("incomplete_qd.csv", ":1: incomplete column group: `qd1` is present but `qd4` is missing");
    bad("short_row.csv", ":4: expected 7 fields (as in the header), found 5");
    bad("too_few_samples.csv", ":3: 2 sample(s): differentiating q needs at least 3");
    // A file that does not exist.
    let dir = scratch("nofile");
    let o = torques(&dir.join("nope.csv"), &dir.join("out.csv"), &[]);
    assert_eq!(o.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&o.stderr).contains("nope.csv: cannot read"));
}

#[test]
fn a_failed_run_leaves_an_existing_output_untouched() {
    let dir = scratch("keep");
    let out = dir.join("out.csv");
    std::fs::write(&out, "previous results\n").unwrap();
    let o = torques(&data("nan.csv"), &out, &[]);
    assert_eq!(o.status.code(), Some(1));
    assert_eq!(std::fs::read_to_string(&out).unwrap(), "previous results\n");
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1);
}

#[test]
fn an_even_window_is_refused_before_anything_is_read() {
    let dir = scratch("window");
    let o = torques(&data("quadratic_q_only.csv"), &dir.join("out.csv"), &["--window", "4"]);
    assert_eq!(o.status.code(), Some(1));
    assert_eq!(String::from_utf8_lossy(&o.stderr), "error: --window must be odd and at least 3, not 4\n");
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 0);
}
