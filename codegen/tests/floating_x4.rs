//! `pub mod x4` and `pub mod f32::x8` on a floating base: Solo12's batch
//! functions take `q: &[[f64; 4]; NQ]` and `v: &[[f64; 4]; NV]` (`x8`:
//! `[[f32; 8]; …]`, the lanes innermost), and each lane equals the scalar
//! function of its precision bit for bit, on seeded random states with
//! unit quaternions. Compiled by `rustc -C opt-level=1` (it took 50 s at 3;
//! baseline x86-64: the two-halves path).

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

/// `[[lane 0, …]; n]` as Rust source.
fn lanes(values: &[Vec<f64>]) -> String {
    let rows: Vec<String> = values
        .iter()
        .map(|l| format!("[{}]", l.iter().map(|x| format!("{x:?}")).collect::<Vec<_>>().join(", ")))
        .collect();
    format!("[{}]", rows.join(", "))
}

#[test]
fn x4_lanes_equal_scalar_on_a_floating_base() {
    lanes_equal_scalar(4);
}

#[test]
fn x8_lanes_equal_scalar_f32_on_a_floating_base() {
    lanes_equal_scalar(8);
}

/// The `x4` (`width` 4, `f64`) or `f32::x8` (8, `f32`) batch against the
/// scalar functions of its precision.
fn lanes_equal_scalar(width: usize) {
    let (ty, batch, scalar) = if width == 4 { ("f64", "x4", "") } else { ("f32", "f32::x8", "f32::") };
    let functions: Vec<Function> = CASES.iter().map(|c| c.0).collect();
    let generated = Config::from_file(SOLO)
        .floating_base(true)
        .tip("FL_FOOT")
        .functions(&functions)
        .f32(width == 8)
        .x4(width == 4)
        .x8(width == 8)
        .module("robot")
        .generate()
        .expect("Solo12 generates floating with its batch");
    let module = format!("pub mod {}", batch.rsplit("::").next().unwrap());
    assert!(generated.code.contains("pub fn torques(\n") && generated.code.contains(&module));
    let (nq, nv, nu) = (19, 18, 12);
    let mut rng = Rng::new(0x4f_1047);
    let draws = 8;
    let mut states = Vec::new();
    let mut draw = |n: usize, r: f64| -> Vec<Vec<f64>> {
        (0..n).map(|_| (0..width).map(|_| rng.uniform(-r, r)).collect()).collect()
    };
    for _ in 0..draws {
        let mut q = draw(nq, 1.5);
        // A unit quaternion in each lane.
        for lane in 0..width {
            let norm = (3..7).map(|i| q[i][lane] * q[i][lane]).sum::<f64>().sqrt();
            (3..7).for_each(|i| q[i][lane] /= norm);
        }
        let (v, a, tau) = (draw(nv, 2.0), draw(nv, 5.0), draw(nu, 3.0));
        states.push(format!("({}, {}, {}, {})", lanes(&q), lanes(&v), lanes(&a), lanes(&tau)));
    }
    let mut main = String::from(
        "/// The numbers of `x`'s `Debug` form, in order.\n\
         fn numbers(x: impl std::fmt::Debug) -> Vec<f64> {\n\
         \x20   format!(\"{x:?}\").split(|c: char| \"[](), \".contains(c)).filter(|s| !s.is_empty()).map(|s| s.parse().unwrap()).collect()\n\
         }\n\n",
    );
    let _ = writeln!(
        main,
        "type State = ([[{ty}; {width}]; {nq}], [[{ty}; {width}]; {nv}], [[{ty}; {width}]; {nv}], [[{ty}; {width}]; {nu}]);"
    );
    let _ = writeln!(main, "const STATES: [State; {draws}] = [{}];", states.join(",\n"));
    main.push_str("fn main() {\n    let mut same = 0usize;\n    for (q, v, a, tau) in &STATES {\n");
    for (f, args) in CASES {
        let name = f.name();
        let args_batch: Vec<String> = args.iter().map(|a| a.to_string()).collect();
        let _ = writeln!(main, "        let got = numbers(robot::{batch}::{name}({}));", args_batch.join(", "));
        let _ = writeln!(main, "        for lane in 0..{width} {{");
        for a in args.iter() {
            let _ = writeln!(main, "            let {a}_lane = {a}.map(|l| l[lane]);");
        }
        let scalar_args: Vec<String> = args.iter().map(|a| format!("&{a}_lane")).collect();
        let _ = writeln!(main, "            let want = numbers(robot::{scalar}{name}({}));", scalar_args.join(", "));
        let _ = writeln!(
            main,
            "            let lane_values: Vec<f64> = got.iter().skip(lane).step_by({width}).copied().collect();"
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
    let dir = generated_code::scratch(&format!("floating-x{width}"));
    generated_code::rustc_opt1(&dir, &format!("{}\n{main}", generated.code), &["-o", "lanes"]);
    let out = std::process::Command::new(dir.join("lanes")).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let same: usize = String::from_utf8(out.stdout).unwrap().trim().parse().unwrap();
    // Per state: fk 16, J 6·18, τ 18, g 18, M 18², b 18, v̇ 18, c 3, A_G 6·18.
    let per_state = 16 + 108 + 18 + 18 + 324 + 18 + 18 + 3 + 108;
    assert_eq!(same, draws * width * per_state, "every value of every lane compared");
    eprintln!("{batch} on a floating base: {same} values, each lane equal to the scalar {ty} function bit for bit");
    let _ = std::fs::remove_dir_all(&dir);
}
