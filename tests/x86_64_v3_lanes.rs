//! The UR10's `x4` functions built for `x86-64-v3` (AVX2 and FMA, four
//! `f64` lanes to a register) give, in every lane, the bits of the scalar
//! function built for baseline x86-64: Rust contracts no `a * b + c` into
//! an FMA, so the wider target changes the speed and not the values. The
//! generated module is compiled with `rustc -O -C target-cpu=x86-64-v3`
//! into a program that reads states on stdin and prints the outputs' bits;
//! this test (built for baseline x86-64) compares them with
//! `kanegen::ur10`'s scalar functions. Skipped where the CPU lacks AVX2 or
//! FMA.
#![cfg(target_arch = "x86_64")]

use kanegen::codegen::{Config, Function, Robot};
use kanegen::ur10;

use crate::generated_code;

/// Batches of four states each.
const BATCHES: usize = 64;

/// The program: the generated module, and a `main` that reads
/// `BATCHES × 4 × 24` numbers (as `u64` bits, one a line: q, q̇, q̈, τ of
/// each joint and lane) and prints the bits of each batch's `x4` outputs,
/// lane after lane, then those of the scalar functions in the same build.
fn program() -> String {
    let code = Config::new(Robot::ur10())
        .functions(&[
            Function::ForwardKinematics,
            Function::Jacobian,
            Function::Torques,
            Function::Gravity,
            Function::MassMatrix,
            Function::Bias,
            Function::ForwardDynamics,
        ])
        .f32(false)
        .module("arm")
        .generate()
        .unwrap()
        .code;
    let main = r#"
fn main() {
    use std::io::Read;
    let mut input = String::new();
    std::io::stdin().read_to_string(&mut input).unwrap();
    let v: Vec<f64> = input.lines().map(|l| f64::from_bits(u64::from_str_radix(l, 16).unwrap())).collect();
    let mut out = String::new();
    let mut put = |xs: &[f64]| for x in xs { out.push_str(&format!("{:016x}\n", x.to_bits())); };
    for b in v.chunks_exact(96) {
        let x4 = |o: usize| -> [[f64; 4]; 6] { core::array::from_fn(|j| core::array::from_fn(|k| b[o + 4 * j + k])) };
        let (q, qd, qdd, tau) = (x4(0), x4(24), x4(48), x4(72));
        let fk = arm::x4::forward_kinematics(&q);
        let jac = arm::x4::jacobian(&q);
        let t = arm::x4::torques(&q, &qd, &qdd);
        let g = arm::x4::gravity(&q);
        let m = arm::x4::mass_matrix(&q);
        let bias = arm::x4::bias(&q, &qd);
        let fd = arm::x4::forward_dynamics(&q, &qd, &tau);
        for k in 0..4 {
            let lane = |x: &[[f64; 4]; 6]| x.map(|l| l[k]);
            put(&fk.iter().flatten().map(|l| l[k]).collect::<Vec<_>>());
            put(&jac.iter().flatten().map(|l| l[k]).collect::<Vec<_>>());
            put(&t.map(|l| l[k]));
            put(&g.map(|l| l[k]));
            put(&m.iter().flatten().map(|l| l[k]).collect::<Vec<_>>());
            put(&bias.map(|l| l[k]));
            put(&fd.map(|l| l[k]));
            let (q, qd, qdd, tau) = (lane(&q), lane(&qd), lane(&qdd), lane(&tau));
            put(&arm::torques(&q, &qd, &qdd));
            put(&arm::mass_matrix(&q).concat());
            put(&arm::forward_dynamics(&q, &qd, &tau));
        }
    }
    print!("{out}");
}
"#;
    format!("{code}\n{main}")
}

/// A small deterministic generator (xorshift), uniform in (−scale, scale).
struct Rng(u64);
impl Rng {
    fn next(&mut self, scale: f64) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        scale * (2.0 * (self.0 >> 11) as f64 / (1u64 << 53) as f64 - 1.0)
    }
}

#[test]
fn x4_lanes_built_for_x86_64_v3_equal_the_baseline_scalar_functions() {
    if !(std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma")) {
        eprintln!("skipped: this CPU has no AVX2 and FMA, so cannot run x86-64-v3 code");
        return;
    }
    let dir = generated_code::scratch("x86-64-v3");
    generated_code::rustc(&dir, &program(), &["-C", "target-cpu=x86-64-v3", "-o", "lanes"]);
    let mut rng = Rng(0x5eed_1a9e);
    // [batch][q, q̇, q̈, τ][joint][lane]
    let scales = [3.0, 2.0, 5.0, 20.0];
    let states: Vec<[[[f64; 4]; 6]; 4]> =
        (0..BATCHES).map(|_| scales.map(|s| std::array::from_fn(|_| std::array::from_fn(|_| rng.next(s))))).collect();
    let input: String =
        states.iter().flatten().flatten().flatten().map(|x| format!("{:016x}\n", x.to_bits())).collect();
    let mut child = std::process::Command::new(dir.join("lanes"))
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    std::io::Write::write_all(&mut child.stdin.take().unwrap(), input.as_bytes()).unwrap();
    let out = child.wait_with_output().unwrap();
    std::fs::remove_dir_all(&dir).unwrap();
    assert!(out.status.success());
    let got: Vec<u64> =
        String::from_utf8(out.stdout).unwrap().lines().map(|l| u64::from_str_radix(l, 16).unwrap()).collect();
    // The same outputs from this (baseline x86-64) build's scalar functions.
    let bits = |xs: &[f64]| xs.iter().map(|x| x.to_bits()).collect::<Vec<u64>>();
    let mut expected = Vec::new();
    for [q, qd, qdd, tau] in &states {
        for k in 0..4 {
            let lane = |x: &[[f64; 4]; 6]| x.map(|l| l[k]);
            let (q, qd, qdd, tau) = (lane(q), lane(qd), lane(qdd), lane(tau));
            let (t, m, fd) =
                (ur10::torques(&q, &qd, &qdd), ur10::mass_matrix(&q), ur10::forward_dynamics(&q, &qd, &tau));
            for part in [
                bits(&ur10::forward_kinematics(&q).concat()),
                bits(&ur10::jacobian(&q).concat()),
                bits(&t),
                bits(&ur10::gravity(&q)),
                bits(&m.concat()),
                bits(&ur10::bias(&q, &qd)),
                bits(&fd),
                // The scalar functions of the x86-64-v3 build.
                bits(&t),
                bits(&m.concat()),
                bits(&fd),
            ] {
                expected.extend(part);
            }
        }
    }
    // 16 + 36 + 6 + 6 + 36 + 6 + 6, then 6 + 36 + 6 values per lane.
    assert_eq!(got.len(), BATCHES * 4 * 160);
    let differing = got.iter().zip(&expected).filter(|(a, b)| a != b).count();
    assert_eq!(differing, 0, "{differing} of {} values differ from the baseline scalar functions", got.len());
}
