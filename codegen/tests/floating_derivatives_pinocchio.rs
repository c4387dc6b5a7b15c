//! The floating base's derivatives and time-derivative rows against
//! Pinocchio 4.1.0: the values `benches/pinocchio/floating_derivatives_reference.py`
//! wrote for `tests/data/floating/tree.urdf` (tip `shank_b`) and
//! `robots/solo12.urdf` (tip `FL_FOOT`) under `JointModelFreeFlyer` at four
//! seeded states each — `computeRNEADerivatives`, `computeABADerivatives`,
//! `computeCoriolisMatrix`, `getFrameJacobianTimeVariation` and
//! `getFrameClassicalAcceleration` (`LOCAL_WORLD_ALIGNED`) — against
//! kanegen's recursive reference, its traced graph, and the generated Rust
//! module compiled with `rustc -O`, each to 1e-9 relative (to the largest
//! entry of the whole output, or 1).

use crate::common::generated_code;
use crate::common::reference_values::{flat, rel_err, states_in};

use kanegen_codegen::{trace, Config, Function, MultiBody};
use std::fmt::Write as _;

const TOL: f64 = 1e-9;

/// A robot: its file, tip, and the values Pinocchio wrote for it.
struct Robot {
    urdf: &'static str,
    tip: &'static str,
    values: &'static str,
}

const TREE: Robot = Robot {
    urdf: concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/floating/tree.urdf"),
    tip: "shank_b",
    values: include_str!("data/floating/tree_derivatives_pinocchio.toml"),
};
const SOLO12: Robot = Robot {
    urdf: concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/solo12.urdf"),
    tip: "FL_FOOT",
    values: include_str!("data/floating/solo12_derivatives_pinocchio.toml"),
};

/// The functions compared, their arguments' keys, and the Pinocchio keys
/// their outputs are, in order.
const CASES: [(Function, &[&str], &[&str]); 5] = [
    (Function::TorquesDerivatives, &["q", "v", "a"], &["rnea", "rnea_dq", "rnea_dv"]),
    (Function::ForwardDynamicsDerivatives, &["q", "v", "tau"], &["aba", "aba_dq", "aba_dv", "aba_dtau"]),
    (Function::CoriolisMatrix, &["q", "v"], &["coriolis"]),
    (Function::JacobianDot, &["q", "v"], &["jacobian_dot"]),
    (Function::JacobianDotQd, &["q", "v"], &["jacobian_dot_qd"]),
];

fn load(r: &Robot) -> MultiBody {
    Config::from_file(r.urdf).floating_base(true).tip(r.tip).multibody().expect("the robot loads")
}

fn states(r: &Robot) -> Vec<toml::Table> {
    states_in(r.values)
}

/// Pinocchio's outputs of one case at one state, flat in kanegen's order.
fn wanted(s: &toml::Table, keys: &[&str]) -> Vec<f64> {
    keys.iter().flat_map(|k| flat(&s[*k])).collect()
}

fn reference_and_graph(r: &Robot) {
    let mb = load(r);
    let doc: toml::Table = r.values.parse().unwrap();
    let names: Vec<&str> = doc["joints"].as_array().unwrap().iter().map(|n| n.as_str().unwrap()).collect();
    assert_eq!(mb.bodies.iter().map(|b| b.name.as_str()).collect::<Vec<_>>(), names, "joint order");
    for (f, args, keys) in CASES {
        let traced = trace::trace(&mb, f);
        let mut worst = (0.0f64, 0.0f64);
        for s in states(r) {
            let values: Vec<Vec<f64>> = args.iter().map(|a| flat(&s[*a])).collect();
            let slices: Vec<&[f64]> = values.iter().map(Vec::as_slice).collect();
            let want = wanted(&s, keys);
            worst.0 = worst.0.max(rel_err(&f.reference(&mb, &slices), &want));
            worst.1 = worst.1.max(rel_err(&traced.eval(&slices), &want));
        }
        eprintln!("{}: {}: reference {:.1e}, graph {:.1e}", mb.name, f.name(), worst.0, worst.1);
        assert!(worst.0 < TOL && worst.1 < TOL, "{}: reference {:e}, graph {:e}", f.name(), worst.0, worst.1);
    }
}

#[test]
fn tree_reference_and_graph_equal_pinocchio() {
    reference_and_graph(&TREE);
}

#[test]
fn solo12_reference_and_graph_equal_pinocchio() {
    reference_and_graph(&SOLO12);
}

/// A Rust array literal of `values`.
fn array(values: &[f64]) -> String {
    let items: Vec<String> = values.iter().map(|v| format!("{v:?}")).collect();
    format!("[{}]", items.join(", "))
}

/// The printed expression that flattens a part of a function's result.
fn flatten(part: &str, matrix: bool) -> String {
    if matrix {
        format!("{part}.concat()")
    } else {
        format!("{part}.to_vec()")
    }
}

#[test]
fn generated_code_equals_pinocchio() {
    let functions: Vec<Function> = CASES.iter().map(|c| c.0).collect();
    let generated = Config::from_file(TREE.urdf)
        .floating_base(true)
        .tip(TREE.tip)
        .functions(&functions)
        .f32(false)
        .x4(false)
        .module("robot")
        .generate()
        .expect("the floating tree generates");
    let mut main = String::from("fn main() {\n");
    for (k, s) in states(&TREE).iter().enumerate() {
        for key in ["q", "v", "a", "tau"] {
            let _ = writeln!(main, "    let {key}{k} = {};", array(&flat(&s[key])));
        }
        for (f, args, keys) in CASES {
            let call: Vec<String> = args.iter().map(|a| format!("&{a}{k}")).collect();
            let _ = writeln!(main, "    let r = robot::{}({});", f.name(), call.join(", "));
            let parts: Vec<String> = match keys.len() {
                1 => vec![flatten("r", !matches!(f, Function::JacobianDotQd))],
                len => (0..len).map(|p| flatten(&format!("r.{p}"), p > 0)).collect(),
            };
            let _ = writeln!(main, "    println!(\"{{:?}}\", [{}].concat());", parts.join(", "));
        }
    }
    main.push_str("}\n");
    let dir = generated_code::scratch("floating-derivatives");
    generated_code::rustc(&dir, &format!("{}\n{main}", generated.code), &["-o", "derivatives"]);
    let out = std::process::Command::new(dir.join("derivatives")).output().unwrap();
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let mut lines = text.lines();
    let mut worst = 0.0f64;
    for s in states(&TREE) {
        for (f, _, keys) in CASES {
            let line = lines.next().expect("one line per call");
            let got: Vec<f64> =
                line.trim_matches(['[', ']']).split(", ").map(|x| x.parse().expect("a number")).collect();
            let e = rel_err(&got, &wanted(&s, keys));
            assert!(e < TOL, "generated {}: {e:e}", f.name());
            worst = worst.max(e);
        }
    }
    eprintln!("generated code against Pinocchio: max relative error {worst:.1e}");
    let _ = std::fs::remove_dir_all(&dir);
}
