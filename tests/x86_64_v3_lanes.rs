//! The UR10's `x4` functions built for `x86-64-v3` (AVX2 and FMA, four
//! `f64` lanes to a register) give, in every lane, the bits of the scalar
//! function built for baseline x86-64: Rust contracts no `a * b + c` into
//! an FMA, so the wider target changes the speed and not the values. The
//! generated module is compiled with `rustc -O -C target-cpu=x86-64-v3`
//! into a program that reads states on stdin and prints the outputs' bits;
//! this test (built for baseline x86-64) compares them with
//! `kanegen::ur10`'s scalar functions. Skipped where the CPU lacks AVX2 or
//! FMA. With fused multiply–adds on, the same program checks that the
//! results do not depend on the target, and how far they are from the
//! default's.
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
fn program(fma: bool) -> String {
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
        .fused_multiply_add(fma)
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

/// `BATCHES` batches of random states: `[batch][q, q̇, q̈, τ][joint][lane]`.
fn states() -> Vec<[[[f64; 4]; 6]; 4]> {
    let mut rng = Rng(0x5eed_1a9e);
    let scales = [3.0, 2.0, 5.0, 20.0];
    (0..BATCHES).map(|_| scales.map(|s| std::array::from_fn(|_| std::array::from_fn(|_| rng.next(s))))).collect()
}

/// The bits [`program`]`(fma)` prints for `states`, compiled with
/// `rustc -O -C target-cpu=CPU`.
fn run(fma: bool, cpu: &str, states: &[[[[f64; 4]; 6]; 4]]) -> Vec<u64> {
    // One directory per program and target: the tests run side by side.
    let dir = generated_code::scratch(&format!("lanes-{cpu}{}", if fma { "-fma" } else { "" }));
    generated_code::rustc(&dir, &program(fma), &["-C", &format!("target-cpu={cpu}"), "-o", "lanes"]);
    let got = printed_bits(&dir.join("lanes"), states);
    std::fs::remove_dir_all(&dir).unwrap();
    // 16 + 36 + 6 + 6 + 36 + 6 + 6, then 6 + 36 + 6 values per lane.
    assert_eq!(got.len(), BATCHES * 4 * 160);
    got
}

/// The `u64` bits, one a line in hex, that `exe` prints when it reads
/// `states` the same way on stdin.
fn printed_bits(exe: &std::path::Path, states: &[[[[f64; 4]; 6]; 4]]) -> Vec<u64> {
    let input: String =
        states.iter().flatten().flatten().flatten().map(|x| format!("{:016x}\n", x.to_bits())).collect();
    generated_code::run_with_input(exe, input).lines().map(|l| u64::from_str_radix(l, 16).unwrap()).collect()
}

/// Whether this CPU runs x86-64-v3 code (AVX2 and FMA).
fn has_v3() -> bool {
    std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma")
}

#[test]
fn x4_lanes_built_for_x86_64_v3_equal_the_baseline_scalar_functions() {
    if !has_v3() {
        eprintln!("skipped: this CPU has no AVX2 and FMA, so cannot run x86-64-v3 code");
        return;
    }
    let states = states();
    let got = run(false, "x86-64-v3", &states);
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
    let differing = got.iter().zip(&expected).filter(|(a, b)| a != b).count();
    assert_eq!(differing, 0, "{differing} of {} values differ from the baseline scalar functions", got.len());
}

/// With fused multiply–adds (`Config::fused_multiply_add`), the UR10's
/// functions give the same bits built for baseline x86-64 (where `mul_add`
/// is a software routine) and for x86-64-v3 (one `vfmadd` instruction);
/// every `x4` lane is the scalar function of the same build bit for bit;
/// and each value is within a few units in the last place of the default
/// (unfused) function's, relative to the largest value of its output.
#[test]
fn fused_multiply_adds_give_the_same_bits_on_every_target_near_the_default() {
    let states = states();
    let baseline = run(true, "x86-64", &states);
    if has_v3() {
        let v3 = run(true, "x86-64-v3", &states);
        let differing = v3.iter().zip(&baseline).filter(|(a, b)| a != b).count();
        assert_eq!(differing, 0, "{differing} values differ between the x86-64-v3 and the baseline FMA builds");
    } else {
        eprintln!("x86-64-v3 part skipped: this CPU has no AVX2 and FMA");
    }
    let value = |i: usize| f64::from_bits(baseline[i]);
    // Per lane: the x4 outputs (fk 16, jacobian 36, torques 6, gravity 6,
    // mass matrix 36, bias 6, fd 6), then the scalar torques, mass matrix, fd.
    let parts = [("forward_kinematics", 16), ("jacobian", 36), ("torques", 6), ("gravity", 6)];
    let parts = [&parts[..], &[("mass_matrix", 36), ("bias", 6), ("forward_dynamics", 6)]].concat();
    let mut worst = vec![0.0f64; parts.len()];
    let (mut differing, mut total) = (vec![0usize; parts.len()], 0usize);
    for (b, [q, qd, qdd, tau]) in states.iter().enumerate() {
        for k in 0..4 {
            let base = (b * 4 + k) * 160;
            let lane = |x: &[[f64; 4]; 6]| x.map(|l| l[k]);
            let (q, qd, qdd, tau) = (lane(q), lane(qd), lane(qdd), lane(tau));
            let default: [Vec<f64>; 7] = [
                ur10::forward_kinematics(&q).concat(),
                ur10::jacobian(&q).concat(),
                ur10::torques(&q, &qd, &qdd).to_vec(),
                ur10::gravity(&q).to_vec(),
                ur10::mass_matrix(&q).concat(),
                ur10::bias(&q, &qd).to_vec(),
                ur10::forward_dynamics(&q, &qd, &tau).to_vec(),
            ];
            let mut at = base;
            for (p, reference) in default.iter().enumerate() {
                let scale = reference.iter().fold(1e-300f64, |m, x| m.max(x.abs()));
                for (i, r) in reference.iter().enumerate() {
                    worst[p] = worst[p].max((value(at + i) - r).abs() / scale);
                    differing[p] += usize::from(value(at + i).to_bits() != r.to_bits());
                }
                total += usize::from(p == 0);
                at += reference.len();
            }
            // x4 lanes equal the same build's scalar torques, mass matrix, fd.
            let (x4_t, x4_m, x4_fd) = (base + 52, base + 64, base + 106);
            for (x4, scalar, n) in [(x4_t, base + 112, 6), (x4_m, base + 118, 36), (x4_fd, base + 154, 6)] {
                assert_eq!(baseline[x4..x4 + n], baseline[scalar..scalar + n], "an x4 lane differs from the scalar");
            }
        }
    }
    // The C printer fuses the same sums: its `fma` gives the Rust `mul_add`'s bits.
    for flags in [&["-O2"][..], &["-O2", "-mfma"]] {
        if flags.len() == 2 && !has_v3() {
            continue;
        }
        let Some(c) = c_fused(&states, flags) else {
            eprintln!("C part skipped: no C compiler (cc)");
            break;
        };
        let rust: Vec<u64> =
            baseline.chunks_exact(160).flat_map(|lane| lane[112..].iter().copied()).collect::<Vec<u64>>();
        let differing = c.iter().zip(&rust).filter(|(a, b)| a != b).count();
        assert_eq!((differing, c.len()), (0, rust.len()), "C with `fma` ({flags:?}) against Rust's `mul_add`");
    }
    for (((name, len), w), d) in parts.iter().zip(&worst).zip(&differing) {
        eprintln!(
            "fused vs default, {name}: {d} of {} values differ, by at most {w:.2e} of the output's largest value",
            total * len
        );
        assert!(*d > 0, "{name}: fusing changed no value, so the test tests nothing");
        assert!(*w <= 2e-15, "{name}: fused differs from the default by {w:.2e} of the largest value");
    }
}

/// The bits of the fused C `torques`, `mass_matrix` and `forward_dynamics`
/// (compiled by `cc -std=c99` with `flags`) for each lane's state, or
/// `None` without a C compiler.
fn c_fused(states: &[[[[f64; 4]; 6]; 4]], flags: &[&str]) -> Option<Vec<u64>> {
    use kanegen::codegen::Lang;
    let g = Config::new(Robot::ur10())
        .functions(&[Function::Torques, Function::MassMatrix, Function::ForwardDynamics])
        .f32(false)
        .fused_multiply_add(true)
        .lang(Lang::C)
        .generate()
        .unwrap();
    let dir = generated_code::scratch(&format!("fused-c{}", flags.len()));
    std::fs::write(dir.join("ur10.c"), &g.code).unwrap();
    std::fs::write(dir.join("ur10.h"), g.header.as_deref().unwrap()).unwrap();
    let driver = format!(
        r#"#include <inttypes.h>
#include <stdio.h>
#include <string.h>
#include "ur10.h"
static double next(void) {{ uint64_t u = 0; double d; if (scanf("%" SCNx64, &u) != 1) {{ u = 0; }} memcpy(&d, &u, 8); return d; }}
static void put(const double *x, int n) {{ for (int i = 0; i < n; i++) {{ uint64_t u; memcpy(&u, &x[i], 8); printf("%016" PRIx64 "\n", u); }} }}
int main(void) {{
    for (int b = 0; b < {BATCHES}; b++) {{
        double v[4][6][4];
        for (int a = 0; a < 4; a++) for (int j = 0; j < 6; j++) for (int l = 0; l < 4; l++) v[a][j][l] = next();
        for (int k = 0; k < 4; k++) {{
            double s[4][6], t[6], m[6][6], fd[6];
            for (int a = 0; a < 4; a++) for (int j = 0; j < 6; j++) s[a][j] = v[a][j][k];
            ur10_torques(s[0], s[1], s[2], t);
            ur10_mass_matrix(s[0], m);
            ur10_forward_dynamics(s[0], s[1], s[3], fd);
            put(t, 6); put(&m[0][0], 36); put(fd, 6);
        }}
    }}
    return 0;
}}
"#
    );
    std::fs::write(dir.join("driver.c"), driver).unwrap();
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".into());
    let built = std::process::Command::new(&cc)
        .args(["-std=c99", "-Wall", "-Wextra", "-Werror"])
        .args(flags)
        .args(["-o", "driver", "ur10.c", "driver.c", "-lm"])
        .current_dir(&dir)
        .output();
    let built = match built {
        Ok(out) => out,
        Err(_) => return None,
    };
    assert!(built.status.success(), "{cc} failed:\n{}", String::from_utf8_lossy(&built.stderr));
    let bits = printed_bits(&dir.join("driver"), states);
    std::fs::remove_dir_all(&dir).unwrap();
    Some(bits)
}
