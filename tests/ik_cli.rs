//! `kanegen ik ROBOT --poses FILE.csv --out joints.csv`, run as the binary:
//! the paper's drinking-water motion as a Cartesian path back to its joints
//! and through `torques` (the UR10, closed form); a short Panda path (the
//! numeric solver, the rotation-matrix form); `--tip` and `--lock` (the UR10
//! URDF's `tool0`, a locked Panda); a jump warned about; and every
//! bad input refused with status 1, the file and line, and no output file.

use kanegen::codegen::{algo, MultiBody};
use kanegen::csv::{self, Table};
use kanegen::ik::poses;
use std::path::{Path, PathBuf};
use std::process::Command;

use crate::common;
use crate::common::nan_max;
use common::torques_cli::{csv_with_text, scratch};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");
/// The checked-in Cartesian path of the README.
const EXAMPLE: &str = "examples/drinking_poses.csv";
/// One pose every `STRIDE` samples of the paper's 1 kHz motion (50 ms).
const STRIDE: usize = 50;

fn kanegen(args: &[&str]) -> (Option<i32>, String, String) {
    let o = Command::new(env!("CARGO_BIN_EXE_kanegen")).args(args).current_dir(ROOT).output().unwrap();
    (o.status.code(), String::from_utf8(o.stdout).unwrap(), String::from_utf8(o.stderr).unwrap())
}

fn robot(file: &str) -> MultiBody {
    kanegen::robot::load(&Path::new(ROOT).join(file), None, &[], kanegen::robot::Shown::NoFriction).unwrap()
}

/// The paper's drinking-water motion (Fig. 2, `q(t) = q0 + ω t`), one
/// sample every 50 ms: times and joints.
fn drinking() -> (Vec<f64>, Vec<Vec<f64>>) {
    let fig2 = kanegen::paper::fig2(&kanegen::paper::model().unwrap());
    let t = fig2.t.iter().step_by(STRIDE).copied().collect();
    let q = fig2.q.iter().step_by(STRIDE).map(|q| q.to_vec()).collect();
    (t, q)
}

fn example_text() -> String {
    let (t, q) = drinking();
    let mb = robot("robots/ur10.toml");
    let fk: Vec<[[f64; 4]; 4]> = q.iter().map(|q| algo::forward_kinematics(&mb, q)).collect();
    let header = "# The paper's drinking-water motion (Fig. 2: q(t) = q0 + w t, w = 2, 3, 3, 7, 23, 4 deg/s from\n\
                  # q0 = (0, -120, -90, -180, -159, 0) deg) as a Cartesian path: the UR10 flange pose in the base\n\
                  # frame every 50 ms (m; unit quaternion [x, y, z, w]), forward kinematics of robots/ur10.toml.\n\
                  # Regenerate: KANEGEN_BLESS=1 cargo test --release --test suite ik_cli::\n";
    format!("{header}{}", poses::format(&t, &fk))
}

fn joints(path: &Path) -> Table {
    csv::read(path).unwrap()
}

fn q_of(t: &Table, row: &[f64], n: usize) -> Vec<f64> {
    (1..=n).map(|i| row[t.column(&format!("q{i}")).unwrap()]).collect()
}

/// `max |FK(q) − pose|` over entries and samples.
fn round_trip(mb: &MultiBody, q: &[Vec<f64>], poses: &[[[f64; 4]; 4]]) -> f64 {
    let mut worst = 0.0_f64;
    for (q, p) in q.iter().zip(poses) {
        let f = algo::forward_kinematics(mb, q);
        for i in 0..3 {
            for j in 0..4 {
                worst = worst.max((f[i][j] - p[i][j]).abs());
            }
        }
    }
    worst
}

#[test]
fn the_example_poses_file_is_the_papers_drinking_motion() {
    let path = Path::new(ROOT).join(EXAMPLE);
    let want = example_text();
    if std::env::var_os("KANEGEN_BLESS").is_some() {
        std::fs::write(&path, &want).unwrap();
    }
    let have = std::fs::read_to_string(&path).unwrap();
    assert!(have == want, "{EXAMPLE} is stale: KANEGEN_BLESS=1 cargo test --release --test suite ik_cli::");
    assert!(have.lines().count() < 200);
}

#[test]
fn the_drinking_motion_goes_from_poses_to_joints_to_the_same_torques() {
    let dir = scratch("drinking");
    let out = dir.join("joints.csv");
    let seed = "0,-2*pi/3,-pi/2,-pi,-2.775,0";
    let start = std::time::Instant::now();
    let (code, stdout, stderr) =
        kanegen(&["ik", "robots/ur10.toml", "--poses", EXAMPLE, "--seed", seed, "--out", out.to_str().unwrap()]);
    let wall = start.elapsed();
    assert_eq!(code, Some(0), "{stderr}");
    assert_eq!(stderr.matches("inverse kinematics: UR family").count(), 1, "{stderr}");
    assert!(!stderr.contains("warning"), "{stderr}");
    assert!(stdout.contains("121 poses") && stdout.contains("jumps of more than 0.5 between samples: 0"), "{stdout}");
    // The joints are the paper's, and reproduce the poses.
    let (t, q_paper) = drinking();
    let table = joints(&out);
    assert_eq!(table.columns, ["t", "q1", "q2", "q3", "q4", "q5", "q6"]);
    let q: Vec<Vec<f64>> = table.rows.iter().map(|r| q_of(&table, r, 6)).collect();
    let dq = q.iter().flatten().zip(q_paper.iter().flatten()).map(|(a, b)| (a - b).abs()).fold(0.0, nan_max);
    let given = poses::read(&Path::new(ROOT).join(EXAMPLE)).unwrap();
    assert_eq!(table.rows.iter().map(|r| r[0]).collect::<Vec<_>>(), t);
    let fk = round_trip(&robot("robots/ur10.toml"), &q, &given.pose);
    eprintln!("drinking: FK(IK) residual {fk:.1e}, joints off the paper's by {dq:.1e} rad, wall {wall:?}\n{stdout}");
    assert!(fk < 1e-9, "FK(IK(pose)) off by {fk:e}");
    assert!(dq < 1e-9, "joints off the paper's by {dq:e} rad");
    // Through `torques`: the same torques as the paper's joint trajectory.
    let original = dir.join("original.csv");
    let rows: Vec<Vec<f64>> =
        t.iter().zip(&q_paper).map(|(t, q)| std::iter::once(*t).chain(q.clone()).collect()).collect();
    let columns: Vec<String> = std::iter::once("t".to_string()).chain(csv::numbered("q", 6)).collect();
    std::fs::write(&original, csv::format(&columns, &rows)).unwrap();
    let torques = |input: &Path, name: &str| {
        let out = dir.join(name);
        let (code, _, stderr) =
            kanegen(&["torques", "--trajectory", input.to_str().unwrap(), "--out", out.to_str().unwrap()]);
        assert_eq!(code, Some(0), "{stderr}");
        let t = csv_with_text(&out);
        t.rows.iter().map(|r| (1..=6).map(|i| r[t.column(&format!("tau{i}")).unwrap()]).collect()).collect()
    };
    let (a, b): (Vec<Vec<f64>>, Vec<Vec<f64>>) = (torques(&out, "ik_tau.csv"), torques(&original, "paper_tau.csv"));
    assert_eq!(a.len(), 121);
    let dtau = a.iter().flatten().zip(b.iter().flatten()).map(|(x, y)| (x - y).abs()).fold(0.0, nan_max);
    let peak = b.iter().flatten().fold(0.0_f64, |m, x| m.max(x.abs()));
    eprintln!("drinking: torques through ik differ by {dtau:.1e} N·m (peak |tau| {peak:.1} N·m)");
    assert!(dtau < 1e-6, "torques differ by {dtau:e} N·m");
}

#[test]
fn the_panda_follows_a_short_path_numerically_in_the_matrix_form() {
    let mb = robot("robots/panda.toml");
    let (lower, upper) = kanegen::codegen::ik::numeric::limits(&mb);
    let mid: Vec<f64> = lower.iter().zip(&upper).map(|(l, u)| 0.5 * (l + u)).collect();
    let n = 21;
    let t: Vec<f64> = (0..n).map(|k| k as f64 * 0.05).collect();
    let q: Vec<Vec<f64>> =
        t.iter().map(|t| mid.iter().enumerate().map(|(i, m)| m + 0.3 * (1.5 * t + i as f64).sin()).collect()).collect();
    let fk: Vec<[[f64; 4]; 4]> = q.iter().map(|q| algo::forward_kinematics(&mb, q)).collect();
    let mut text = String::from("t,x,y,z,r11,r12,r13,r21,r22,r23,r31,r32,r33\n");
    for (t, f) in t.iter().zip(&fk) {
        let v = [
            f[0][3], f[1][3], f[2][3], f[0][0], f[0][1], f[0][2], f[1][0], f[1][1], f[1][2], f[2][0], f[2][1], f[2][2],
        ];
        text.push_str(&format!("{t},{}\n", v.map(|x| format!("{x:?}")).join(",")));
    }
    let dir = scratch("panda");
    let (input, out) = (dir.join("panda_poses.csv"), dir.join("panda_joints.csv"));
    std::fs::write(&input, text).unwrap();
    let seed: Vec<String> = q[0].iter().map(|x| format!("{}", x + 0.05)).collect();
    let (code, stdout, stderr) = kanegen(&[
        "ik",
        "robots/panda.toml",
        "--poses",
        input.to_str().unwrap(),
        "--seed",
        &seed.join(","),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, Some(0), "{stderr}");
    assert!(stderr.contains("inverse kinematics: numeric (7 joints: redundant"), "{stderr}");
    let table = joints(&out);
    let got: Vec<Vec<f64>> = table.rows.iter().map(|r| q_of(&table, r, 7)).collect();
    let worst = round_trip(&mb, &got, &fk);
    eprintln!("panda: FK(IK) residual {worst:.1e}\n{stdout}");
    assert!(worst < 1e-9, "FK(IK(pose)) off by {worst:e}");
}

#[test]
fn a_jump_between_samples_is_warned_about_with_its_line_and_joint() {
    let mb = robot("robots/ur10.toml");
    let a = [0.3, -1.2, 1.1, -0.9, 1.2, 0.4];
    let mut b = a;
    b[0] += 1.0;
    let text = poses::format(&[0.0, 0.1, 0.2], &[a, a, b].map(|q| algo::forward_kinematics(&mb, &q[..])));
    let dir = scratch("jump");
    let (input, out) = (dir.join("jump.csv"), dir.join("jump_joints.csv"));
    std::fs::write(&input, text).unwrap();
    let seed: Vec<String> = a.iter().map(|x| x.to_string()).collect();
    let args = ["ik", "robots/ur10.toml", "--poses", input.to_str().unwrap(), "--out", out.to_str().unwrap()];
    let (code, stdout, stderr) = kanegen(&[&args[..], &["--seed", &seed.join(",")]].concat());
    assert_eq!(code, Some(0), "{stderr}");
    let name = &mb.bodies[0].name;
    let want = format!("warning: {}:4: q1 ({name}) jumps by 1 from line 3 (more than 0.5)", input.display());
    assert!(stderr.contains(&want), "{stderr}");
    assert_eq!(stderr.matches("warning").count(), 1, "{stderr}");
    assert!(stdout.contains("jumps of more than 0.5 between samples: 1"), "{stdout}");
    let table = joints(&out);
    let last = q_of(&table, &table.rows[2], 6);
    assert!((last[0] - b[0]).abs() < 1e-9, "{last:?}");
}

/// The README's two commands (its `sh` block with ` ik `), line by line as
/// the binary from the repository root, `/tmp/` replaced by a scratch
/// directory: both succeed, and the joints are the paper's.
#[test]
fn the_readme_walk_through_runs_as_written() {
    let readme = std::fs::read_to_string(Path::new(ROOT).join("README.md")).unwrap();
    let block = readme.split("```sh\n").skip(1).map(|b| &b[..b.find("```").unwrap()]).find(|b| b.contains(" ik "));
    let block = block.expect("the README's `ik` block");
    let dir = scratch("readme");
    let lines: Vec<&str> = block.lines().filter(|l| !l.trim().is_empty()).collect();
    assert_eq!(lines.len(), 2, "{block}");
    for line in lines {
        assert!(line.starts_with("cargo run --release -- "), "{line}");
        let args: Vec<String> =
            line.split_whitespace().map(|a| a.replace("/tmp/", &format!("{}/", dir.display()))).collect();
        let (code, _, stderr) = kanegen(&args[4..].iter().map(String::as_str).collect::<Vec<_>>());
        assert_eq!(code, Some(0), "{line}: {stderr}");
    }
    let table = joints(&dir.join("drinking_joints.csv"));
    let (_, q_paper) = drinking();
    for (row, want) in table.rows.iter().zip(&q_paper) {
        let q = q_of(&table, row, 6);
        assert!(q.iter().zip(want).all(|(a, b)| (a - b).abs() < 1e-9), "{q:?} vs {want:?}");
    }
    assert_eq!(csv_with_text(&dir.join("drinking_torques.csv")).rows.len(), 121);
}

/// Writes `text` as a poses file, runs `ik` on it (and `extra`), and checks
/// status 1, `error: FILE:message` and no output.
fn refused(name: &str, text: &str, extra: &[&str], message: &str) {
    refused_by("robots/ur10.toml", name, text, extra, message);
}

/// [`refused`] for another robot file.
fn refused_by(robot: &str, name: &str, text: &str, extra: &[&str], message: &str) {
    let dir = scratch(&format!("bad-{name}"));
    let (input, out): (PathBuf, PathBuf) = (dir.join(format!("{name}.csv")), dir.join("out.csv"));
    std::fs::write(&input, text).unwrap();
    let args = ["ik", robot, "--poses", input.to_str().unwrap(), "--out", out.to_str().unwrap()];
    let (code, stdout, stderr) = kanegen(&[&args[..], extra].concat());
    assert_eq!(code, Some(1), "{name}: {stderr}");
    let want = if message.starts_with("--") {
        format!("error: {message}")
    } else {
        format!("error: {}:{message}", input.display())
    };
    assert!(stderr.contains(&want), "{name}: expected `{want}` in\n{stderr}");
    assert!(stdout.is_empty(), "{name}: {stdout}");
    assert!(!out.exists(), "{name}: an output file was written");
}

#[test]
fn bad_poses_are_refused_with_the_line_and_no_file() {
    let head = "t,x,y,z,qx,qy,qz,qw\n";
    let good = "0,0.5,0.2,0.4,0,1,0,0\n";
    refused("empty", "", &[], "1: the file is empty (expected a header such as `t,x,y,z,qx,qy,qz,qw`)");
    refused("comments", "# nothing\n\n", &[], "1: the file is empty");
    refused("no_rows", head, &[], "1: no data rows after the header");
    refused("no_z", "t,x,y,qx,qy,qz,qw\n0,1,2,0,0,0,1\n", &[], "1: missing column `z` in the header");
    refused("no_t", "x,y,z,qx,qy,qz,qw\n1,2,3,0,0,0,1\n", &[], "1: missing column `t` in the header");
    refused("no_orientation", "t,x,y,z\n0,1,2,3\n", &[], "1: missing column `qx` in the header");
    refused(
        "no_qw",
        "t,x,y,z,qx,qy,qz\n0,1,2,3,0,0,0\n",
        &[],
        "1: incomplete column group: `qx` is present but `qw` is missing",
    );
    refused(
        "both",
        "t,x,y,z,qx,qy,qz,qw,r11,r12,r13,r21,r22,r23,r31,r32,r33\n0,1,2,3,0,0,0,1,1,0,0,0,1,0,0,0,1\n",
        &[],
        "1: the header has both",
    );
    refused(
        "short_row",
        &format!("{head}{good}0.1,0.5,0.2,0.4,0,1,0\n"),
        &[],
        "3: expected 8 fields (as in the header), found 7",
    );
    refused(
        "nan",
        &format!("{head}{good}0.1,0.5,NaN,0.4,0,1,0,0\n"),
        &[],
        "3: column `y`: `NaN` is not a finite number",
    );
    refused("inf", &format!("{head}0,inf,0.2,0.4,0,1,0,0\n"), &[], "2: column `x`: `inf` is not a finite number");
    refused("text", &format!("{head}0,0.5,0.2,0.4,0,one,0,0\n"), &[], "2: column `qy`: `one` is not a number");
    refused(
        "not_unit",
        &format!("{head}{good}0.1,0.5,0.2,0.4,0,1.1,0,0\n"),
        &[],
        "3: the quaternion (qx, qy, qz, qw) = (0, 1.1, 0, 0) has norm 1.100000000, not 1 (|norm - 1| = 1.0e-1 > 1e-6)",
    );
    refused("nearly_unit", &format!("{head}0,0.5,0.2,0.4,0,1.00001,0,0\n"), &[], "2: the quaternion");
    refused(
        "zero_quaternion",
        &format!("{head}0,0.5,0.2,0.4,0,0,0,0\n"),
        &[],
        "2: the quaternion (qx, qy, qz, qw) = (0, 0, 0, 0) has norm",
    );
    refused(
        "time",
        &format!("{head}{good}0.1,0.5,0.2,0.4,0,1,0,0\n0.1,0.5,0.2,0.4,0,1,0,0\n"),
        &[],
        "4: time must increase strictly: t = 0.1 follows t = 0.1 (line 3)",
    );
    let mhead = "t,x,y,z,r11,r12,r13,r21,r22,r23,r31,r32,r33\n";
    refused(
        "skewed",
        &format!("{mhead}0,0.5,0.2,0.4,1,0,0,0,1,0,0,0,1\n0.1,0.5,0.2,0.4,1.001,0,0,0,1,0,0,0,1\n"),
        &[],
        "3: the rotation r11..r33 is not a rotation matrix: the largest entry of RᵀR − I is 2.0e-3 > 1e-6",
    );
    refused(
        "reflection",
        &format!("{mhead}0,0.5,0.2,0.4,1,0,0,0,1,0,0,0,-1\n"),
        &[],
        "2: the rotation r11..r33 is not a rotation matrix: its determinant is -1: a reflection",
    );
    refused(
        "unreachable",
        &format!("{head}{good}0.1,5,0.2,0.4,0,1,0,0\n0.2,6,0.2,0.4,0,1,0,0\n"),
        &[],
        "3: t = 0.1 s: no joint angles reach this pose: none of the 8 closed-form solutions is valid (8 out of reach, \
         0 outside the joint limits); 1 more unreachable (line 4); no file written",
    );
    refused(
        "seed_count",
        &format!("{head}{good}"),
        &["--seed", "0,0"],
        "--seed `0,0`: 2 values, but the robot `ur10` has 6 moving joints",
    );
    refused(
        "seed_text",
        &format!("{head}{good}"),
        &["--seed", "0,0,x,0,0,0"],
        "--seed `0,0,x,0,0,0`: `x` is not a finite number",
    );
    // The numeric solver (the Panda) out of reach: not converged, named.
    refused_by(
        "robots/panda.toml",
        "panda_far",
        &format!("{head}0,3,0,0.4,0,1,0,0\n"),
        &[],
        "2: t = 0 s: no joint angles reach this pose: the numeric solver did not converge from the previous joints",
    );
}

#[test]
fn tip_and_lock_reach_the_model() {
    let dir = scratch("urdf");
    let (a, b) = (dir.join("toml.csv"), dir.join("urdf.csv"));
    let seed = "0,-2.094,-1.571,-3.142,-2.775,0";
    for (robot, tip, out) in [("robots/ur10.toml", None, &a), ("robots/ur10.urdf", Some("tool0"), &b)] {
        let mut args = vec!["ik", robot, "--poses", EXAMPLE, "--seed", seed, "--out", out.to_str().unwrap()];
        args.extend(tip.map(|t| ["--tip", t]).into_iter().flatten());
        let (code, _, stderr) = kanegen(&args);
        assert_eq!(code, Some(0), "{robot}: {stderr}");
        assert!(stderr.contains("UR family"), "{robot}: {stderr}");
    }
    // The URDF's joints reproduce the poses through its own tool0 frame.
    let urdf = kanegen::robot::load(
        &Path::new(ROOT).join("robots/ur10.urdf"),
        Some("tool0"),
        &[],
        kanegen::robot::Shown::NoFriction,
    )
    .unwrap();
    let tb = joints(&b);
    let q: Vec<Vec<f64>> = tb.rows.iter().map(|r| q_of(&tb, r, 6)).collect();
    let worst = round_trip(&urdf, &q, &poses::read(&Path::new(ROOT).join(EXAMPLE)).unwrap().pose);
    assert!(worst < 1e-9, "the URDF's FK(IK) off by {worst:e}");
    assert_eq!(joints(&a).rows.len(), q.len());
    // A lock: the locked Panda has 6 moving joints, so a 7-value seed is refused.
    let (code, _, stderr) = kanegen(&[
        "ik",
        "robots/panda.toml",
        "--lock",
        "panda_joint7=0",
        "--poses",
        EXAMPLE,
        "--seed",
        "0,0,0,-1.5,0,1.5,0",
        "--out",
        dir.join("p.csv").to_str().unwrap(),
    ]);
    assert_eq!(code, Some(1));
    assert!(stderr.contains("7 values, but the robot `panda` has 6 moving joints"), "{stderr}");
}
