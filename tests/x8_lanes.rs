//! The UR10's eight-lane `f32::x8` batch: every lane equals the scalar
//! `f32` function bit for bit, in this build (baseline x86-64: two halves
//! of four lanes, SSE2) and built for `x86-64-v3` (AVX2, all eight lanes
//! in one register; compiled by `rustc -O -C target-cpu=x86-64-v3` into a
//! program that reads states and prints the outputs' bits), on random
//! states over the joints' ranges.

use kanegen::codegen::rng::SplitMix64 as Rng;
use kanegen::codegen::{Config, Function, Robot};
use kanegen::ur10::f32 as ur10;

use crate::generated_code;

/// Batches of eight states each.
const BATCHES: usize = 32;

/// One batch: `[q, q̇, q̈, τ][joint][lane]` (rad, rad/s, rad/s², N·m).
type Batch = [[[f32; 8]; 6]; 4];

fn states() -> Vec<Batch> {
    let mut rng = Rng::new(0x8_1a9e_5eed);
    let scales = [3.0, 2.0, 5.0, 20.0];
    let mut draw = |s: f64| rng.uniform(-s, s) as f32;
    (0..BATCHES).map(|_| scales.map(|s| std::array::from_fn(|_| std::array::from_fn(|_| draw(s))))).collect()
}

/// The bits of one lane's scalar outputs, in the order `x8_bits` gives the
/// batch's: forward kinematics, Jacobian, torques, gravity, mass matrix,
/// bias, forward dynamics, task-space inertia.
fn scalar_bits(q: &[f32; 6], qd: &[f32; 6], qdd: &[f32; 6], tau: &[f32; 6]) -> Vec<u32> {
    let parts: [Vec<f32>; 8] = [
        ur10::forward_kinematics(q).concat(),
        ur10::jacobian(q).concat(),
        ur10::torques(q, qd, qdd).to_vec(),
        ur10::gravity(q).to_vec(),
        ur10::mass_matrix(q).concat(),
        ur10::bias(q, qd).to_vec(),
        ur10::forward_dynamics(q, qd, tau).to_vec(),
        ur10::task_space_inertia(q).concat(),
    ];
    parts.iter().flatten().map(|x| x.to_bits()).collect()
}

/// The same outputs of the x8 functions, lane after lane.
fn x8_bits(b: &Batch) -> Vec<u32> {
    let [q, qd, qdd, tau] = b;
    let fk = ur10::x8::forward_kinematics(q);
    let jac = ur10::x8::jacobian(q);
    let t = ur10::x8::torques(q, qd, qdd);
    let g = ur10::x8::gravity(q);
    let m = ur10::x8::mass_matrix(q);
    let bias = ur10::x8::bias(q, qd);
    let fd = ur10::x8::forward_dynamics(q, qd, tau);
    let ts = ur10::x8::task_space_inertia(q);
    let mut out = Vec::new();
    for k in 0..8 {
        let parts: [Vec<f32>; 8] = [
            fk.iter().flatten().map(|l| l[k]).collect(),
            jac.iter().flatten().map(|l| l[k]).collect(),
            t.map(|l| l[k]).to_vec(),
            g.map(|l| l[k]).to_vec(),
            m.iter().flatten().map(|l| l[k]).collect(),
            bias.map(|l| l[k]).to_vec(),
            fd.map(|l| l[k]).to_vec(),
            ts.iter().flatten().map(|l| l[k]).collect(),
        ];
        out.extend(parts.iter().flatten().map(|x| x.to_bits()));
    }
    out
}

/// Every lane's scalar bits of every batch.
fn expected(states: &[Batch]) -> Vec<u32> {
    let mut expected = Vec::new();
    for [q, qd, qdd, tau] in states {
        for k in 0..8 {
            let lane = |x: &[[f32; 8]; 6]| x.map(|l| l[k]);
            expected.extend(scalar_bits(&lane(q), &lane(qd), &lane(qdd), &lane(tau)));
        }
    }
    expected
}

/// Values per lane: 16 + 36 + 6 + 6 + 36 + 6 + 6 + 36.
const PER_LANE: usize = 148;

#[test]
fn x8_lanes_equal_the_scalar_f32_functions_bit_for_bit() {
    let states = states();
    let got: Vec<u32> = states.iter().flat_map(x8_bits).collect();
    let expected = expected(&states);
    assert_eq!(got.len(), BATCHES * 8 * PER_LANE);
    assert_eq!(expected.len(), got.len());
    let differing = got.iter().zip(&expected).filter(|(a, b)| a != b).count();
    assert_eq!(differing, 0, "{differing} of {} values differ from the scalar f32 functions", got.len());
    // The states reach the arm's motion: no output is NaN.
    assert!(got.iter().all(|b| !f32::from_bits(*b).is_nan()));
}

/// The program for `x86-64-v3`: the generated module and a `main` that
/// reads `BATCHES × 4 × 6 × 8` `f32` bits (hex, one a line) and prints the
/// bits of each batch's x8 outputs, lane after lane.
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
            Function::TaskSpaceInertia,
        ])
        .x4(false)
        .x8(true)
        .module("arm")
        .generate()
        .unwrap()
        .code;
    let main = r#"
fn main() {
    use std::io::Read;
    use arm::f32::x8;
    let mut input = String::new();
    std::io::stdin().read_to_string(&mut input).unwrap();
    let v: Vec<f32> = input.lines().map(|l| f32::from_bits(u32::from_str_radix(l, 16).unwrap())).collect();
    let mut out = String::new();
    for b in v.chunks_exact(192) {
        let x8 = |o: usize| -> [[f32; 8]; 6] { core::array::from_fn(|j| core::array::from_fn(|k| b[o + 8 * j + k])) };
        let (q, qd, qdd, tau) = (x8(0), x8(48), x8(96), x8(144));
        let fk = x8::forward_kinematics(&q);
        let jac = x8::jacobian(&q);
        let t = x8::torques(&q, &qd, &qdd);
        let g = x8::gravity(&q);
        let m = x8::mass_matrix(&q);
        let bias = x8::bias(&q, &qd);
        let fd = x8::forward_dynamics(&q, &qd, &tau);
        let ts = x8::task_space_inertia(&q);
        for k in 0..8 {
            let mut put = |xs: &mut dyn Iterator<Item = f32>| for x in xs { out.push_str(&format!("{:08x}\n", x.to_bits())); };
            put(&mut fk.iter().flatten().map(|l| l[k]));
            put(&mut jac.iter().flatten().map(|l| l[k]));
            put(&mut t.iter().map(|l| l[k]));
            put(&mut g.iter().map(|l| l[k]));
            put(&mut m.iter().flatten().map(|l| l[k]));
            put(&mut bias.iter().map(|l| l[k]));
            put(&mut fd.iter().map(|l| l[k]));
            put(&mut ts.iter().flatten().map(|l| l[k]));
        }
    }
    print!("{out}");
}
"#;
    format!("{code}\n{main}")
}

#[test]
fn x8_lanes_built_for_x86_64_v3_equal_the_baseline_scalar_f32_functions() {
    if !(std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma")) {
        eprintln!("skipped: this CPU has no AVX2 and FMA, so cannot run x86-64-v3 code");
        return;
    }
    let states = states();
    let dir = generated_code::scratch("lanes-x8-x86-64-v3");
    generated_code::rustc(&dir, &program(), &["-C", "target-cpu=x86-64-v3", "-o", "lanes"]);
    let input: String = states.iter().flatten().flatten().flatten().map(|x| format!("{:08x}\n", x.to_bits())).collect();
    let printed = generated_code::run_with_input(&dir.join("lanes"), input);
    std::fs::remove_dir_all(&dir).unwrap();
    let got: Vec<u32> = printed.lines().map(|l| u32::from_str_radix(l, 16).unwrap()).collect();
    let expected = expected(&states);
    assert_eq!(got.len(), BATCHES * 8 * PER_LANE);
    let differing = got.iter().zip(&expected).filter(|(a, b)| a != b).count();
    assert_eq!(differing, 0, "{differing} of {} values differ from the baseline scalar f32 functions", got.len());
}
