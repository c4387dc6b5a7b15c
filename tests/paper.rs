//! `kanegen paper`: the CSV files agree with the model (recursive
//! reference), the energy balances hold, the lift keeps x, y and the
//! orientation fixed, and the pictures are valid files.
//!
//! The command runs once (in release builds about 2 s); every test reads
//! its output.

use kanegen::codegen::{algo, Config, MultiBody, Robot};
use kanegen::csv::{self, Table};
use kanegen::linalg::{max_abs, max_abs_diff};
use kanegen::paper;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

struct Run {
    dir: PathBuf,
    stdout: String,
}

/// Runs `kanegen paper --out DIR` once for all tests.
fn run() -> &'static Run {
    static RUN: OnceLock<Run> = OnceLock::new();
    RUN.get_or_init(|| {
        let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("paper-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let out = Command::new(env!("CARGO_BIN_EXE_kanegen")).arg("paper").arg("--out").arg(&dir).output().unwrap();
        let stdout = String::from_utf8(out.stdout).unwrap();
        assert!(out.status.success(), "paper failed: {}\n{stdout}", String::from_utf8_lossy(&out.stderr));
        Run { dir, stdout }
    })
}

fn model() -> MultiBody {
    Config::new(Robot::ur10()).multibody().unwrap()
}

fn table(name: &str) -> Table {
    csv::read(&run().dir.join(name)).unwrap()
}

/// The values of columns `prefix1..prefix6` in `row`.
fn cols(t: &Table, row: &[f64], prefix: &str) -> [f64; 6] {
    std::array::from_fn(|i| row[t.column(&format!("{prefix}{}", i + 1)).unwrap()])
}

fn col(t: &Table, row: &[f64], name: &str) -> f64 {
    row[t.column(name).unwrap()]
}

#[test]
fn every_number_is_written_at_full_precision() {
    for name in ["fig2_flange_path.csv", "fig3_torques.csv", "fig5_velocities.csv", "fig5_velocities_free.csv"] {
        let text = std::fs::read_to_string(run().dir.join(name)).unwrap();
        let mut fields = 0;
        for line in text.lines().skip(1).step_by(37) {
            for f in line.split(',') {
                let v: f64 = f.parse().unwrap();
                // Rust's shortest round-trip form: `{}`, or `{:e}` for
                // magnitudes outside [1e-5, 1e16) (8.3e-17, not 33 digits).
                let mut shortest = String::new();
                kanegen::number::exact(&mut shortest, v);
                assert_eq!(shortest, f, "{name}: `{f}` is not the shortest round-trip form");
                let e = v.abs() != 0.0 && !(1e-5..1e16).contains(&v.abs());
                assert_eq!(f.contains('e'), e, "{name}: `{f}`");
                fields += 1;
            }
        }
        assert!(fields > 1000, "{name}: only {fields} fields checked");
    }
}

#[test]
fn fig2_flange_columns_are_the_forward_kinematics_of_q() {
    let mb = model();
    let t = table("fig2_flange_path.csv");
    assert_eq!(t.columns.join(","), "t,q1,q2,q3,q4,q5,q6,x,y,z");
    assert_eq!(t.rows.len(), 6001);
    let q0 = paper::start_pose();
    let mut worst = 0.0_f64;
    for (k, row) in t.rows.iter().enumerate() {
        let time = col(&t, row, "t");
        assert!((time - k as f64 / 1000.0).abs() < 1e-12);
        let q = cols(&t, row, "q");
        for i in 0..6 {
            let expected = q0[i] + paper::DRINKING_VELOCITIES_DEG[i].to_radians() * time;
            assert!((q[i] - expected).abs() < 1e-12, "row {k} q{}: {} vs {expected}", i + 1, q[i]);
        }
        let f = algo::forward_kinematics(&mb, &q[..]);
        let p = [col(&t, row, "x"), col(&t, row, "y"), col(&t, row, "z")];
        worst = worst.max(max_abs_diff(&p, &[f[0][3], f[1][3], f[2][3]]));
    }
    assert!(worst < 1e-12, "flange columns differ from the reference FK by {worst:e} m");
    // The drinking task lifts the hand: 0.48 m over the 6 s from this pose.
    let (z0, z1) = (col(&t, &t.rows[0], "z"), col(&t, &t.rows[6000], "z"));
    assert!((z1 - z0 - 0.4785).abs() < 1e-3, "rise {}", z1 - z0);
}

#[test]
fn fig3_torque_columns_are_the_inverse_dynamics_of_the_motion() {
    let mb = model();
    let t = table("fig3_torques.csv");
    let mut expected = vec!["t".to_string()];
    for p in ["q", "qd", "qdd", "tau"] {
        expected.extend(csv::numbered(p, 6));
    }
    assert_eq!(t.columns, expected);
    assert_eq!(t.rows.len(), 6001);
    let mut worst = 0.0_f64;
    let mut peak = 0.0_f64;
    for row in &t.rows {
        let (q, qd, qdd, tau) = (cols(&t, row, "q"), cols(&t, row, "qd"), cols(&t, row, "qdd"), cols(&t, row, "tau"));
        let r = algo::rnea(&mb, &q[..], &qd[..], &qdd[..]);
        worst = worst.max(max_abs_diff(&tau, &r));
        peak = peak.max(max_abs(&r));
    }
    assert!(worst < 1e-10, "torques differ from RNEA by {worst:e} N·m");
    // Gravity dominates a slow lift: the shoulder holds 60–80 N·m.
    assert!((60.0..90.0).contains(&peak), "peak torque {peak}");
}

#[test]
fn fig3_lift_keeps_x_y_and_orientation_fixed_and_follows_the_time_law() {
    let mb = model();
    let t = table("fig3_torques.csv");
    let f0 = algo::forward_kinematics(&mb, &cols(&t, &t.rows[0], "q")[..]);
    let (mut xy, mut rot, mut z, mut top) = (0.0_f64, 0.0_f64, 0.0_f64, 0.0_f64);
    let mut vel = 0.0_f64;
    for row in &t.rows {
        let time = col(&t, row, "t");
        let q = cols(&t, row, "q");
        let f = algo::forward_kinematics(&mb, &q[..]);
        xy = xy.max((f[0][3] - f0[0][3]).abs()).max((f[1][3] - f0[1][3]).abs());
        for r in 0..3 {
            for c in 0..3 {
                rot = rot.max((f[r][c] - f0[r][c]).abs());
            }
        }
        let (s, ds, _) = paper::lift_profile(time);
        z = z.max((f[2][3] - f0[2][3] - 0.3 * s).abs());
        top = top.max(f[2][3] - f0[2][3]);
        // The flange twist J q̇ is (0, 0, ż, 0, 0, 0).
        let j = algo::jacobian(&mb, &q[..]);
        let qd = cols(&t, row, "qd");
        for (i, jr) in j.iter().enumerate() {
            let v: f64 = jr.iter().zip(&qd).map(|(a, b)| a * b).sum();
            let want = if i == 2 { 0.3 * ds } else { 0.0 };
            vel = vel.max((v - want).abs());
        }
    }
    assert!(xy < 1e-6, "x, y moved by {xy:e} m");
    assert!(rot < 1e-6, "rotation changed by {rot:e}");
    assert!(z < 1e-6, "height off the time law by {z:e} m");
    assert!((top - 0.3).abs() < 1e-6, "top of the lift {top}");
    assert!(vel < 1e-9, "twist off by {vel:e}");
    // Its tracking error is far below the 1e-6 m asked for.
    assert!(xy.max(z) < 1e-12, "tracking error {:e}", xy.max(z));
}

#[test]
fn fig3_velocity_and_acceleration_columns_are_the_derivatives_of_q() {
    // Each step's change of q (of q̇) against the trapezoidal integral of
    // q̇ (of q̈): O(h³) per step, and the kink of q̈ at the top (the jerk
    // flips sign) costs only O(h²) there.
    let t = table("fig3_torques.csv");
    let h = 1e-3;
    let (mut dq, mut dqd, mut scale) = (0.0_f64, 0.0_f64, 0.0_f64);
    for w in t.rows.windows(2) {
        let (a, b) = (&w[0], &w[1]);
        let (qa, qb) = (cols(&t, a, "q"), cols(&t, b, "q"));
        let (va, vb) = (cols(&t, a, "qd"), cols(&t, b, "qd"));
        let (aa, ab) = (cols(&t, a, "qdd"), cols(&t, b, "qdd"));
        for i in 0..6 {
            dq = dq.max((qb[i] - qa[i] - h / 2.0 * (va[i] + vb[i])).abs());
            dqd = dqd.max((vb[i] - va[i] - h / 2.0 * (aa[i] + ab[i])).abs());
            scale = scale.max((vb[i] - va[i]).abs());
        }
    }
    eprintln!("trapezoid residuals per step: q {dq:e} rad, qd {dqd:e} rad/s (largest qd step {scale:e})");
    assert!(dq < 1e-9, "q̇ is not the derivative of q: {dq:e}");
    assert!(dqd < 2e-9, "q̈ is not the derivative of q̇: {dqd:e}");
    assert!(scale > 1e-5, "the motion is not trivial: {scale:e}");
}

/// Simpson's rule over two steps.
fn simpson(h: f64, a: f64, b: f64, c: f64) -> f64 {
    h / 3.0 * (a + 4.0 * b + c)
}

#[test]
fn fig5_velocity_changes_match_forward_dynamics() {
    let mb = model();
    let t = table("fig5_velocities.csv");
    let h = 1e-3;
    let acc: Vec<Vec<f64>> = t
        .rows
        .iter()
        .map(|r| algo::forward_dynamics(&mb, &cols(&t, r, "q")[..], &cols(&t, r, "qd")[..], &cols(&t, r, "tau")[..]))
        .collect();
    let (mut dv, mut dq, mut scale) = (0.0_f64, 0.0_f64, 0.0_f64);
    // From 50 ms on, after the wrists' 3–5 ms damping transients.
    for k in (50..t.rows.len() - 2).step_by(2) {
        let (a, b, c) = (&t.rows[k], &t.rows[k + 1], &t.rows[k + 2]);
        let (qa, qc) = (cols(&t, a, "q"), cols(&t, c, "q"));
        let (va, vb, vc) = (cols(&t, a, "qd"), cols(&t, b, "qd"), cols(&t, c, "qd"));
        for i in 0..6 {
            dv = dv.max((vc[i] - va[i] - simpson(h, acc[k][i], acc[k + 1][i], acc[k + 2][i])).abs());
            dq = dq.max((qc[i] - qa[i] - simpson(h, va[i], vb[i], vc[i])).abs());
            scale = scale.max((vc[i] - va[i]).abs());
        }
    }
    // The first 50 ms too, where Simpson's rule on 1 ms samples of the
    // 3–5 ms wrist transients is itself only accurate to a few 1e-4 of the change.
    let (mut dv_early, mut scale_early) = (0.0_f64, 0.0_f64);
    for k in (0..50).step_by(2) {
        let (va, vc) = (cols(&t, &t.rows[k], "qd"), cols(&t, &t.rows[k + 2], "qd"));
        for i in 0..6 {
            dv_early = dv_early.max((vc[i] - va[i] - simpson(h, acc[k][i], acc[k + 1][i], acc[k + 2][i])).abs());
            scale_early = scale_early.max((vc[i] - va[i]).abs());
        }
    }
    eprintln!("first 50 ms: qd residual {dv_early:e} rad/s of changes up to {scale_early:e}");
    assert!(dv_early < 1e-3 * scale_early, "first 50 ms: velocity changes differ from ∫q̈ by {dv_early:e} rad/s");
    eprintln!("Simpson residuals: qd {dv:e} rad/s (largest change {scale:e}), q {dq:e} rad");
    assert!(dv < 2e-7, "velocity changes differ from ∫q̈ by {dv:e} rad/s");
    assert!(dq < 1e-8, "position changes differ from ∫q̇ by {dq:e} rad");
    assert!(scale > 1e-3, "the motion is not trivial: {scale:e}");
}

/// `(W − (ΔT + ΔV + D)) / W` from a Fig. 5 CSV's last row.
fn balance(t: &Table) -> f64 {
    let (first, last) = (&t.rows[0], t.rows.last().unwrap());
    let e = |r: &[f64]| col(t, r, "kinetic") + col(t, r, "potential");
    let w = col(t, last, "work");
    (w - (e(last) - e(first) + col(t, last, "dissipated"))) / w
}

#[test]
fn fig5_energy_balances_are_below_1e_minus_6() {
    let mb = model();
    for (name, gravity) in [("fig5_velocities.csv", true), ("fig5_velocities_free.csv", false)] {
        let t = table(name);
        assert_eq!(t.rows.len(), 6001);
        let b = balance(&t);
        eprintln!("{name}: energy balance {b:e}");
        assert!(b.abs() < 1e-6, "{name}: energy balance {b:e}");
        if gravity {
            // The damped run's imbalance is made while the wrists spin up
            // (first 10 ms); afterwards it does not drift.
            let imbalance = |r: &[f64]| {
                let e = |r: &[f64]| col(&t, r, "kinetic") + col(&t, r, "potential");
                col(&t, r, "work") - (e(r) - e(&t.rows[0]) + col(&t, r, "dissipated"))
            };
            let drift = (imbalance(&t.rows[6000]) - imbalance(&t.rows[50])).abs();
            assert!(drift < 1e-8, "{name}: imbalance drifts by {drift:e} J after 50 ms");
        }
        // The energy columns are the reference's energies of the state.
        for row in t.rows.iter().step_by(250) {
            let (q, qd) = (cols(&t, row, "q"), cols(&t, row, "qd"));
            let kin = algo::kinetic_energy(&mb, &q[..], &qd[..]);
            assert!((col(&t, row, "kinetic") - kin).abs() <= 1e-12 * kin.max(1.0), "{name}: kinetic");
            let pot = if gravity { algo::potential_energy(&mb, &q[..]) } else { 0.0 };
            assert!((col(&t, row, "potential") - pot).abs() < 1e-9, "{name}: potential");
        }
    }
}

#[test]
fn fig5_work_and_dissipation_columns_are_the_integrals_of_power() {
    // Re-integrate the damped run's drive power (τ + B q̇)·q̇ and damper
    // power q̇ᵀBq̇ from the CSV with Simpson's rule.
    let t = table("fig5_velocities.csv");
    let h = 1e-3;
    let b = paper::DAMPING;
    let power = |r: &[f64]| {
        let (qd, tau) = (cols(&t, r, "qd"), cols(&t, r, "tau"));
        let drive: f64 = (0..6).map(|i| (tau[i] + b[i] * qd[i]) * qd[i]).sum();
        let damper: f64 = (0..6).map(|i| b[i] * qd[i] * qd[i]).sum();
        (drive, damper)
    };
    let (mut w, mut d) = (0.0, 0.0);
    // Skip the first 50 ms (the wrists' transients) by starting from the columns there.
    let k0 = 50;
    for k in (k0..6000).step_by(2) {
        let (p0, p1, p2) = (power(&t.rows[k]), power(&t.rows[k + 1]), power(&t.rows[k + 2]));
        w += simpson(h, p0.0, p1.0, p2.0);
        d += simpson(h, p0.1, p1.1, p2.1);
    }
    let last = t.rows.last().unwrap();
    let w_col = col(&t, last, "work") - col(&t, &t.rows[k0], "work");
    let d_col = col(&t, last, "dissipated") - col(&t, &t.rows[k0], "dissipated");
    assert!(((w - w_col) / w_col).abs() < 1e-6, "work {w} vs column {w_col}");
    assert!(((d - d_col) / d_col).abs() < 1e-6, "dissipation {d} vs column {d_col}");
}

#[test]
fn fig5_free_run_needs_its_small_step() {
    // The gravity-free undamped run spins wrist 3 past 80 000 rad/s: a 1 ms
    // step cannot follow it, the 5 µs one of the CSV can.
    let mb = model();
    let coarse = paper::fig5(&mb, paper::Fig5Case::Free, 1).unwrap();
    assert!(coarse.energy_balance().abs() > 1e-5, "1 kHz balance {:e}", coarse.energy_balance());
    let t = table("fig5_velocities_free.csv");
    let peak = t.rows.iter().fold(0.0_f64, |m, r| m.max(col(&t, r, "qd6").abs()));
    assert!(peak > 8e4, "wrist 3 peak {peak}");
}

#[test]
fn summary_reports_the_checks() {
    let s = &run().stdout;
    for needle in ["Fig. 2", "Fig. 3", "Fig. 5", "max position tracking error", "margin", "(W-(dT+dV+D))/W"] {
        assert!(s.contains(needle), "summary lacks `{needle}`:\n{s}");
    }
}

/// Walks a PNG's chunks, checking each CRC; returns (width, height).
fn check_png(path: &Path) -> (u32, u32) {
    let bytes = std::fs::read(path).unwrap();
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "{}: not a PNG", path.display());
    let crc_table: Vec<u32> =
        (0..256u32).map(|n| (0..8).fold(n, |c, _| if c & 1 == 1 { 0xedb8_8320 ^ (c >> 1) } else { c >> 1 })).collect();
    let crc = |data: &[u8]| !data.iter().fold(!0u32, |c, b| crc_table[((c ^ *b as u32) & 0xff) as usize] ^ (c >> 8));
    let (mut pos, mut size, mut idat, mut end) = (8, (0, 0), 0, false);
    while pos + 12 <= bytes.len() {
        let len = u32::from_be_bytes(bytes[pos..pos + 4].try_into().unwrap()) as usize;
        let kind = &bytes[pos + 4..pos + 8];
        let body = &bytes[pos + 8..pos + 8 + len];
        let stored = u32::from_be_bytes(bytes[pos + 8 + len..pos + 12 + len].try_into().unwrap());
        assert_eq!(crc(&bytes[pos + 4..pos + 8 + len]), stored, "{}: bad CRC", path.display());
        match kind {
            b"IHDR" => {
                size = (
                    u32::from_be_bytes(body[..4].try_into().unwrap()),
                    u32::from_be_bytes(body[4..8].try_into().unwrap()),
                )
            }
            b"IDAT" => idat += len,
            b"IEND" => end = true,
            _ => {}
        }
        pos += 12 + len;
    }
    assert!(end && pos == bytes.len(), "{}: truncated", path.display());
    // A blank 1400×1050 picture compresses to a few kB; these have lines and text.
    assert!(idat > 50_000, "{}: only {idat} bytes of image data", path.display());
    size
}

#[test]
fn plots_are_valid_non_empty_svg_and_png() {
    for (stem, title, size) in [
        ("fig2_flange_path", "Fig. 2", (1400, 1050)),
        ("fig3_torques", "Fig. 3", (1500, 1050)),
        ("fig5_velocities", "Fig. 5", (1400, 1050)),
    ] {
        let svg = std::fs::read_to_string(run().dir.join(format!("{stem}.svg"))).unwrap();
        assert!(svg.starts_with("<svg"), "{stem}.svg: no <svg> root");
        assert!(svg.trim_end().ends_with("</svg>"), "{stem}.svg: not closed");
        assert!(svg.contains(title) && svg.contains("t (s)"), "{stem}.svg: title or axis label missing");
        assert!(svg.matches("<polyline").count() >= 6, "{stem}.svg: too few lines");
        assert_eq!(check_png(&run().dir.join(format!("{stem}.png"))), size, "{stem}.png size");
    }
}

#[test]
fn paper_into_an_unusable_directory_fails_cleanly() {
    // `--out` names an existing regular file: a clear error and exit 1.
    let file = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("not-a-dir-{}", std::process::id()));
    std::fs::write(&file, "x").unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_kanegen")).arg("paper").arg("--out").arg(&file).output().unwrap();
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{stderr}");
    assert!(stderr.starts_with(&format!("error: {}", file.display())) && !stderr.contains("panicked"), "{stderr}");
    // A subcommand is required.
    let o = Command::new(env!("CARGO_BIN_EXE_kanegen")).output().unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("paper"));
}

#[test]
fn summary_shows_the_hand_checkable_torques_and_small_deviations() {
    let o = Command::new(env!("CARGO_BIN_EXE_kanegen")).args(["summary", "--states", "200"]).output().unwrap();
    assert!(o.status.success());
    let s = String::from_utf8(o.stdout).unwrap();
    // The values of docs/ur10-model.md: g(0) = (0, −119.172, −38.426, 0, 0, 0) N·m and
    // g(0, −π/4, π/2, 0, π/2, 0) = (0, −82.634, −25.538, 1.633, 0, 0) N·m.
    let row = |name: &str| -> Vec<f64> {
        let line = s.lines().find(|l| l.trim_start().starts_with(name)).unwrap();
        line[line.find(name).unwrap() + name.len()..].split_whitespace().take(6).map(|v| v.parse().unwrap()).collect()
    };
    let close = |a: &[f64], b: &[f64]| a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1.5e-3);
    assert!(close(&row("zero"), &[0.0, -119.172, -38.426, 0.0, 0.0, 0.0]), "{s}");
    assert!(close(&row("README check"), &[0.0, -82.634, -25.538, 1.633, 0.0, 0.0]), "{s}");
    assert!(close(&row("upright"), &[0.0; 6]), "{s}");
    // An op count and a deviation for every generated function, each deviation tiny.
    let n = kanegen::codegen::Function::ALL.len();
    assert_eq!(s.matches(" sin_cos").count(), n, "{s}");
    let devs: Vec<f64> = s
        .lines()
        .skip_while(|l| !l.starts_with("max relative deviation"))
        .skip(1)
        .map(|l| l.split_whitespace().nth(1).unwrap().parse().unwrap())
        .collect();
    assert_eq!(devs.len(), n, "{s}");
    assert!(devs.iter().all(|d| *d < 1e-12), "{devs:?}");
}

#[test]
fn writes_exactly_the_listed_files_and_no_temporary_one() {
    let mut names: Vec<String> =
        std::fs::read_dir(&run().dir).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    names.sort();
    let want = [
        "fig2_flange_path.csv",
        "fig2_flange_path.png",
        "fig2_flange_path.svg",
        "fig3_torques.csv",
        "fig3_torques.png",
        "fig3_torques.svg",
        "fig5_velocities.csv",
        "fig5_velocities.png",
        "fig5_velocities.svg",
        "fig5_velocities_free.csv",
    ];
    assert_eq!(names, want, "the PNGs are drawn to a temporary file and renamed; none may be left");
}
