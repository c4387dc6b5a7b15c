//! A chain longer than one `sin_cos_all` call (12 joints: calls of 8 and
//! 4 angles) with runs of parallel joints (angle sums, named `s1_2`, … as
//! the robot has more than nine joints), generated, compiled by `rustc -O`
//! and run: its values equal the recursive reference, and the compiled
//! functions have no jump.
use dh_chain::dh_chain;
use generated_code::{rustc, scratch};
use kanegen_codegen::rng::SplitMix64;
use kanegen_codegen::{algo, Config, Description, Function};
use std::f64::consts::FRAC_PI_2;

use crate::common::generated_code;

use crate::common::dh_chain;

const JOINTS: usize = 12;

/// Twelve revolute joints, parallel in runs of four (α = π/2 after each run).
fn chain() -> Description {
    dh_chain(JOINTS, 0x00c0_ffee, 0.1, |i| if i % 4 == 3 { FRAC_PI_2 } else { 0.0 })
}

#[test]
fn a_twelve_joint_chain_compiles_runs_and_equals_the_reference() {
    let functions = [Function::ForwardKinematics, Function::Torques, Function::MassMatrix];
    let config = Config::from_description(chain()).functions(&functions).module("arm");
    let code = config.generate().unwrap().code;
    // Two calls for twelve angles (8 + 4), and the sums named with separators.
    let fk = &code[code.find("pub fn forward_kinematics").unwrap()..];
    let fk = &fk[..fk[1..].find("pub fn ").unwrap()];
    assert_eq!(fk.matches("sin_cos_all(").count(), 2, "{fk}");
    assert!(fk.contains("s1_2") && fk.contains("c1_2_3_4"), "{fk}");

    // Run it: q, qd, qdd on the command line, the outputs printed exactly.
    let main = format!(
        "{code}\nfn main() {{\n    let v: Vec<f64> = std::env::args().skip(1).map(|a| a.parse().unwrap()).collect();\n    \
         let q: [f64; {JOINTS}] = v[..{JOINTS}].try_into().unwrap();\n    \
         let qd: [f64; {JOINTS}] = v[{JOINTS}..{n2}].try_into().unwrap();\n    \
         let qdd: [f64; {JOINTS}] = v[{n2}..].try_into().unwrap();\n    \
         let out: Vec<f64> = arm::forward_kinematics(&q).iter().flatten().copied()\n        \
         .chain(arm::torques(&q, &qd, &qdd))\n        \
         .chain(arm::mass_matrix(&q).iter().flatten().copied())\n        .collect();\n    \
         for x in out {{ println!(\"{{:e}}\", x); }}\n}}\n",
        n2 = 2 * JOINTS
    );
    let dir = scratch("chain12-run");
    rustc(&dir, &main, &["-o", "chain12"]);
    let mb = config.multibody().unwrap();
    let mut rng = SplitMix64::new(7);
    for _ in 0..5 {
        let state: Vec<f64> = (0..3 * JOINTS).map(|_| rng.uniform(-3.0, 3.0)).collect();
        let out = std::process::Command::new(dir.join("chain12"))
            .args(state.iter().map(|x| format!("{x:e}")))
            .output()
            .unwrap();
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        let got: Vec<f64> = String::from_utf8(out.stdout).unwrap().lines().map(|l| l.parse().unwrap()).collect();
        let (q, qd, qdd) = (&state[..JOINTS], &state[JOINTS..2 * JOINTS], &state[2 * JOINTS..]);
        let want: Vec<f64> = algo::forward_kinematics(&mb, q)
            .iter()
            .flatten()
            .copied()
            .chain(algo::rnea(&mb, q, qd, qdd))
            .chain(algo::mass_matrix(&mb, q).into_iter().flatten())
            .collect();
        assert_eq!(got.len(), want.len());
        for (k, (g, w)) in got.iter().zip(&want).enumerate() {
            assert!((g - w).abs() <= 1e-12 * w.abs().max(1.0), "output {k}: generated {g} vs reference {w}");
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// The same functions compiled to assembly: no jump of any kind, the two
/// `sin_cos_all` calls of each unrolled. x86-64 only, where the mnemonics
/// are known.
#[cfg(target_arch = "x86_64")]
#[test]
fn a_twelve_joint_chain_compiles_without_a_branch() {
    let functions = [Function::ForwardKinematics, Function::Torques, Function::MassMatrix];
    let code = Config::from_description(chain()).functions(&functions).module("arm").generate().unwrap().code;
    let n = JOINTS;
    let exports = format!(
        "#[no_mangle] pub fn fk(q: &[f64; {n}]) -> [[f64; 4]; 4] {{ arm::forward_kinematics(q) }}\n\
         #[no_mangle] pub fn fk32(q: &[f32; {n}]) -> [[f32; 4]; 4] {{ arm::f32::forward_kinematics(q) }}\n\
         #[no_mangle] pub fn t(q: &[f64; {n}], v: &[f64; {n}], a: &[f64; {n}]) -> [f64; {n}] {{ arm::torques(q, v, a) }}\n\
         #[no_mangle] pub fn m(q: &[f64; {n}]) -> [[f64; {n}]; {n}] {{ arm::mass_matrix(q) }}\n"
    );
    let mnemonics = generated_code::mnemonics("chain12", &code, &exports);
    let jumps: Vec<&String> = mnemonics.iter().filter(|m| m.starts_with('j')).collect();
    assert!(jumps.is_empty(), "jumps in the generated code: {jumps:?}");
    assert!(mnemonics.iter().filter(|m| m.starts_with("ret")).count() >= 4, "not every function was compiled");
    // Eleven or twelve angles per function: two calls each, f64 and f32.
    assert_eq!(code.matches("= sin_cos_all(").count(), 12, "the angles are not side by side");
}
