//! The floating base against Pinocchio 4.1.0: the values
//! `benches/pinocchio/floating_reference.py` wrote for
//! `tests/data/floating/tree.urdf` (`buildModelFromUrdf(path,
//! JointModelFreeFlyer())`) at five seeded states — `rnea`, `crba`,
//! `nonLinearEffects`, `computeGeneralizedGravity`, `aba`, `integrate`,
//! `difference`, and the placement and `LOCAL_WORLD_ALIGNED` Jacobian of
//! the frame `shank_b` — against kanegen's recursive reference, its traced graph,
//! and the generated Rust module compiled with `rustc -O`, each to 1e-9
//! relative (to the largest entry of the vector, or 1).

use crate::common::generated_code;
use crate::common::reference_values::{flat, rel_err, states_in};

use kanegen_codegen::{trace, Config, Function, MultiBody};
use std::fmt::Write as _;

const TOL: f64 = 1e-9;
/// The link whose frame `forward_kinematics` and `jacobian` report (the
/// leg with the skew axis), as the script's `TIP`.
const TIP: &str = "shank_b";
const URDF: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/floating/tree.urdf");
const VALUES: &str = include_str!("data/floating/tree_pinocchio.toml");

/// The functions compared, the Pinocchio key of each, and its arguments'
/// keys (`tau` is `forward_dynamics`' joint torques).
const CASES: [(Function, &str, &[&str]); 9] = [
    (Function::ForwardKinematics, "forward_kinematics", &["q"]),
    (Function::Jacobian, "jacobian", &["q"]),
    (Function::Torques, "rnea", &["q", "v", "a"]),
    (Function::MassMatrix, "crba", &["q"]),
    (Function::Bias, "bias", &["q", "v"]),
    (Function::Gravity, "gravity_torques", &["q"]),
    (Function::ForwardDynamics, "aba", &["q", "v", "tau"]),
    (Function::Integrate, "integrate", &["q", "v", "dt"]),
    (Function::Difference, "difference", &["q", "q1"]),
];

fn robot() -> MultiBody {
    Config::from_file(URDF).floating_base(true).tip(TIP).multibody().expect("the floating tree loads")
}

/// The states: each key's values, flat (a matrix row-major, `dt` one value).
fn states() -> Vec<toml::Table> {
    states_in(VALUES)
}

#[test]
fn the_model_is_pinocchios() {
    let mb = robot();
    let doc: toml::Table = VALUES.parse().unwrap();
    let names: Vec<&str> = doc["joints"].as_array().unwrap().iter().map(|n| n.as_str().unwrap()).collect();
    let ours: Vec<&str> = mb.bodies.iter().map(|b| b.name.as_str()).collect();
    assert_eq!(ours, names, "joint order");
    assert_eq!((mb.nq(), mb.nv(), mb.nu()), (12, 11, 5));
}

#[test]
fn reference_and_graph_equal_pinocchio() {
    let mb = robot();
    let mut worst = Vec::new();
    for (f, key, args) in CASES {
        let traced = trace::trace(&mb, f);
        let mut w = (0.0f64, 0.0f64);
        for s in states() {
            let values: Vec<Vec<f64>> = args.iter().map(|a| flat(&s[*a])).collect();
            let slices: Vec<&[f64]> = values.iter().map(Vec::as_slice).collect();
            let want = flat(&s[key]);
            w.0 = w.0.max(rel_err(&f.reference(&mb, &slices), &want));
            w.1 = w.1.max(rel_err(&traced.eval(&slices), &want));
        }
        worst.push((f.name(), w));
    }
    eprintln!("max relative error against Pinocchio (reference, graph): {worst:?}");
    for (name, (r, g)) in worst {
        assert!(r < TOL && g < TOL, "{name}: reference {r:e}, graph {g:e}");
    }
}

/// A Rust array literal of `values`.
fn array(values: &[f64]) -> String {
    let items: Vec<String> = values.iter().map(|v| format!("{v:?}")).collect();
    format!("[{}]", items.join(", "))
}

#[test]
fn generated_code_equals_pinocchio() {
    let functions: Vec<Function> = CASES.iter().map(|c| c.0).collect();
    let generated = Config::from_file(URDF)
        .floating_base(true)
        .tip(TIP)
        .functions(&functions)
        .f32(false)
        .x4(false)
        .module("robot")
        .generate()
        .expect("the floating tree generates");
    assert!(
        generated.code.contains("pub const NQ: usize = 12;") && generated.code.contains("pub const NV: usize = 11;")
    );
    let mut main = String::from("fn main() {\n");
    for (k, s) in states().iter().enumerate() {
        for key in ["q", "v", "a", "tau", "q1"] {
            let _ = writeln!(main, "    let {key}{k} = {};", array(&flat(&s[key])));
        }
        let _ = writeln!(main, "    let dt{k} = {:?};", flat(&s["dt"])[0]);
        for (f, _, args) in CASES {
            let call: Vec<String> =
                args.iter().map(|a| if *a == "dt" { format!("dt{k}") } else { format!("&{a}{k}") }).collect();
            let matrix = matches!(f, Function::MassMatrix | Function::ForwardKinematics | Function::Jacobian);
            let flatten = if matrix { ".concat()" } else { ".to_vec()" };
            let _ = writeln!(main, "    println!(\"{{:?}}\", robot::{}({}){flatten});", f.name(), call.join(", "));
        }
    }
    main.push_str("}\n");
    let dir = generated_code::scratch("floating-pinocchio");
    generated_code::rustc(&dir, &format!("{}\n{main}", generated.code), &["-o", "floating"]);
    let out = std::process::Command::new(dir.join("floating")).output().unwrap();
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let mut lines = text.lines();
    let mut worst = 0.0f64;
    for s in states() {
        for (f, key, _) in CASES {
            let line = lines.next().expect("one line per call");
            let got: Vec<f64> =
                line.trim_matches(['[', ']']).split(", ").map(|x| x.parse().expect("a number")).collect();
            let e = rel_err(&got, &flat(&s[key]));
            assert!(e < TOL, "generated {}: {e:e}", f.name());
            worst = worst.max(e);
        }
    }
    eprintln!("generated code against Pinocchio: max relative error {worst:.1e}");
    let _ = std::fs::remove_dir_all(&dir);
}
