//! `pub mod x4` on a floating base: Solo12's batch functions take
//! `q: &[[f64; 4]; NQ]` and `v: &[[f64; 4]; NV]` (the lanes innermost), and
//! each lane equals the scalar function bit for bit, on seeded random
//! states with unit quaternions. Compiled by `rustc -C opt-level=1` (it
//! took 50 s at 3; baseline x86-64: the two-halves path).

use crate::common::generated_code;
use crate::common::solo12::SOLO;
use kanegen_codegen::rng::SplitMix64 as Rng;
use kanegen_codegen::{Config, Function};
use std::fmt::Write as _;

/// The batch functions a floating base has, and their arguments.
const CASES: [(Function, &[&str]); 9] = [
    (Function::ForwardKinematics, &["q"]),
    (Function::Jacobian, &["q"]),
    (Function::Torques, &["q", "v", "a"]),
    (Function::Gravity, &["q"]),
    (Function::MassMatrix, &["q"]),
    (Function::Bias, &["q", "v"]),
    (Function::ForwardDynamics, &["q", "v", "tau"]),
    (Function::CenterOfMass, &["q"]),
    (Function::CentroidalMomentumMatrix, &["q"]),
];

/// `[[lane 0, …, lane 3]; n]` as Rust source.
fn lanes(values: &[[f64; 4]]) -> String {
    let rows: Vec<String> =
        values.iter().map(|l| format!("[{:?}, {:?}, {:?}, {:?}]", l[0], l[1], l[2], l[3])).collect();
    format!("[{}]", rows.join(", "))
}

#[test]
fn x4_lanes_equal_scalar_on_a_floating_base() {
    let functions: Vec<Function> = CASES.iter().map(|c| c.0).collect();
    let generated = Config::from_file(SOLO)
        .floating_base(true)
        .tip("FL_FOOT")
        .functions(&functions)
        .f32(false)
        .x4(true)
        .module("robot")
        .generate()
        .expect("Solo12 generates floating with x4");
    assert!(generated.code.contains("pub fn torques(\n") && generated.code.contains("pub mod x4"));
    let (nq, nv, nu) = (19, 18, 12);
    let mut rng = Rng::new(0x4f_1047);
    let draws = 8;
    let mut states = Vec::new();
    for _ in 0..draws {
        let mut q: Vec<[f64; 4]> = (0..nq).map(|_| [0.0; 4].map(|_| rng.uniform(-1.5, 1.5))).collect();
        // A unit quaternion in each lane.
        for lane in 0..4 {
            let norm = (3..7).map(|i| q[i][lane] * q[i][lane]).sum::<f64>().sqrt();
            (3..7).for_each(|i| q[i][lane] /= norm);
        }
        let v: Vec<[f64; 4]> = (0..nv).map(|_| [0.0; 4].map(|_| rng.uniform(-2.0, 2.0))).collect();
        let a: Vec<[f64; 4]> = (0..nv).map(|_| [0.0; 4].map(|_| rng.uniform(-5.0, 5.0))).collect();
        let tau: Vec<[f64; 4]> = (0..nu).map(|_| [0.0; 4].map(|_| rng.uniform(-3.0, 3.0))).collect();
        states.push(format!("({}, {}, {}, {})", lanes(&q), lanes(&v), lanes(&a), lanes(&tau)));
    }
    let mut main = String::from(
        "/// The numbers of `x`'s `Debug` form, in order.\n\
         fn numbers(x: impl std::fmt::Debug) -> Vec<f64> {\n\
         \x20   format!(\"{x:?}\").split(|c: char| \"[](), \".contains(c)).filter(|s| !s.is_empty()).map(|s| s.parse().unwrap()).collect()\n\
         }\n\n",
    );
    let _ = writeln!(main, "type State = ([[f64; 4]; {nq}], [[f64; 4]; {nv}], [[f64; 4]; {nv}], [[f64; 4]; {nu}]);");
    let _ = writeln!(main, "const STATES: [State; {draws}] = [{}];", states.join(",\n"));
    main.push_str("fn main() {\n    let mut same = 0usize;\n    for (q, v, a, tau) in &STATES {\n");
    for (f, args) in CASES {
        let name = f.name();
        let batch: Vec<String> = args.iter().map(|a| a.to_string()).collect();
        let _ = writeln!(main, "        let got = numbers(robot::x4::{name}({}));", batch.join(", "));
        let _ = writeln!(main, "        for lane in 0..4 {{");
        for a in args.iter() {
            let _ = writeln!(main, "            let {a}_lane = {a}.map(|l| l[lane]);");
        }
        let scalar: Vec<String> = args.iter().map(|a| format!("&{a}_lane")).collect();
        let _ = writeln!(main, "            let want = numbers(robot::{name}({}));", scalar.join(", "));
        let _ = writeln!(
            main,
            "            let lane_values: Vec<f64> = got.iter().skip(lane).step_by(4).copied().collect();"
        );
        let _ = writeln!(main, "            assert_eq!(lane_values.len(), want.len(), \"{name}\");");
        let _ = writeln!(
            main,
            "            for (g, w) in lane_values.iter().zip(&want) {{ assert_eq!(g.to_bits(), w.to_bits(), \"{name} lane {{lane}}: {{g}} vs {{w}}\"); same += 1; }}"
        );
        let _ = writeln!(main, "        }}");
    }
    main.push_str("    }\n");
    main.push_str("    println!(\"{same}\");\n}\n");
    let dir = generated_code::scratch("floating-x4");
    generated_code::rustc_opt1(&dir, &format!("{}\n{main}", generated.code), &["-o", "x4"]);
    let out = std::process::Command::new(dir.join("x4")).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let same: usize = String::from_utf8(out.stdout).unwrap().trim().parse().unwrap();
    // Per state: fk 16, J 6·18, τ 18, g 18, M 18², b 18, v̇ 18, c 3, A_G 6·18.
    let per_state = 16 + 108 + 18 + 18 + 324 + 18 + 18 + 3 + 108;
    assert_eq!(same, draws * 4 * per_state, "every value of every lane compared");
    eprintln!("x4 on a floating base: {same} values, each lane equal to the scalar function bit for bit");
    let _ = std::fs::remove_dir_all(&dir);
}
