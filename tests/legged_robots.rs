//! The legged robots of issue 23 (`robots/solo12.urdf`, the Solo12
//! quadruped, and `robots/g1.urdf`, the 29-dof Unitree G1 humanoid) load as
//! fixed-base trees (the trunk or pelvis welded to the world), and kanegen's
//! mass matrix, both the recursive reference (`algo::mass_matrix`) and the
//! traced graph that `generate` prints (`trace::trace(.., MassMatrix)`),
//! equals Pinocchio 4.1's `crba` on the same URDF at seeded q.
//!
//! Pinocchio's values are committed in
//! `benches/pinocchio/data/fixed_base_crba.toml` and
//! `benches/pinocchio/data/solo12_free_flyer.toml`, written by
//! `benches/pinocchio/quadruped_reference.py`: no Python at test time.
use crate::common;

use std::path::{Path, PathBuf};

use common::rel_err;
use kanegen::codegen::trace::Arguments;
use kanegen::codegen::{algo, trace, Config, Function, MultiBody};

/// Relative tolerance against Pinocchio, `‖M − M_pin‖∞ / ‖M_pin‖∞`.
const TOL: f64 = 1e-9;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn load(file: &str, tip: &str) -> MultiBody {
    Config::from_file(root().join("robots").join(file))
        .tip(tip)
        .multibody()
        .unwrap_or_else(|e| panic!("robots/{file}: {e}"))
}

/// The states `[[key]]` of a reference file: (q, the whole M row by row).
fn reference_in(file: &str, key: &str) -> Vec<(Vec<f64>, Vec<f64>)> {
    let path: PathBuf = root().join("benches/pinocchio/data").join(file);
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let table: toml::Table = toml::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let floats = |v: &toml::Value| -> Vec<f64> {
        v.as_array().expect("an array").iter().map(|x| x.as_float().expect("a float")).collect()
    };
    table[key]
        .as_array()
        .unwrap_or_else(|| panic!("no [[{key}]] in {}", path.display()))
        .iter()
        .map(|s| {
            let rows = s["mass_matrix"].as_array().expect("mass_matrix rows");
            (floats(&s["q"]), rows.iter().flat_map(floats).collect())
        })
        .collect()
}

/// The fixed-base states of a robot: (q, M).
fn reference(robot: &str) -> Vec<(Vec<f64>, Vec<f64>)> {
    reference_in("fixed_base_crba.toml", robot)
}

/// Moving mass: every body's mass after fixed links are merged (links
/// welded to the base are dropped).
fn moving_mass(mb: &MultiBody) -> f64 {
    mb.bodies.iter().map(|b| b.link.mass).sum()
}

/// kanegen's recursive and traced mass matrices against Pinocchio's at
/// every reference state; returns the worst relative errors.
fn compare(mb: &MultiBody, robot: &str) -> (f64, f64) {
    let states = reference(robot);
    assert!(states.len() >= 3, "{robot}: only {} reference states", states.len());
    let traced = trace::trace(mb, Function::MassMatrix);
    let (mut worst_rec, mut worst_traced) = (0.0f64, 0.0f64);
    for (q, want) in &states {
        assert_eq!(q.len(), mb.dof(), "{robot}: q in the reference has the wrong length");
        assert_eq!(want.len(), mb.dof() * mb.dof());
        let rec: Vec<f64> = algo::mass_matrix(mb, q).into_iter().flatten().collect();
        let zeros = vec![0.0; mb.dof()];
        let a = Arguments {
            q,
            qd: &zeros,
            qdd: &zeros,
            tau: &zeros,
            payload: &[0.0; 10],
            pi: &[],
            pose: &[],
            lambda: &[0.0],
        };
        let got = traced.eval(&traced.function.arguments(&a));
        worst_rec = worst_rec.max(rel_err(&rec, want, 0.0));
        worst_traced = worst_traced.max(rel_err(&got, want, 0.0));
    }
    eprintln!(
        "{robot}: {} states, max relative difference to Pinocchio's crba: recursive {worst_rec:.2e}, traced {worst_traced:.2e}",
        states.len()
    );
    (worst_rec, worst_traced)
}

#[test]
fn solo12_loads_as_a_fixed_base_tree_of_four_legs() {
    let mb = load("solo12.urdf", "FL_FOOT");
    assert_eq!(mb.name, "solo");
    assert_eq!(mb.dof(), 12);
    let names: Vec<&str> = mb.bodies.iter().map(|b| b.name.as_str()).collect();
    assert_eq!(&names[..3], ["FL_HAA", "FL_HFE", "FL_KFE"], "depth-first, file order");
    // Four legs of three joints: each HAA hangs from the trunk.
    let roots: Vec<usize> = (0..12).filter(|&i| mb.bodies[i].parent.is_none()).collect();
    assert_eq!(roots, [0, 3, 6, 9]);
    // The URDF's 2.500003 kg less the trunk's 1.16115091 kg.
    let m = moving_mass(&mb);
    assert!((m - (2.500003 - 1.16115091)).abs() < 1e-6, "moving mass {m} kg");
    // Each foot is a valid tip (a fixed link merged into its lower leg).
    for foot in ["FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"] {
        assert_eq!(load("solo12.urdf", foot).dof(), 12);
    }
}

#[test]
fn g1_loads_as_a_fixed_base_tree_of_29_joints() {
    let mb = load("g1.urdf", "left_ankle_roll_link");
    assert_eq!(mb.dof(), 29);
    // Two legs of six from the pelvis, the waist's three, two arms of seven.
    let roots = mb.bodies.iter().filter(|b| b.parent.is_none()).count();
    assert_eq!(roots, 3, "left leg, right leg and waist hang from the pelvis");
    let m = moving_mass(&mb);
    assert!((m - 29.527142).abs() < 1e-5, "moving mass {m} kg");
}

#[test]
fn solo12_mass_matrix_matches_pinocchio_crba() {
    let (rec, traced) = compare(&load("solo12.urdf", "FL_FOOT"), "solo12");
    assert!(rec < TOL, "recursive: {rec:e}");
    assert!(traced < TOL, "traced: {traced:e}");
}

#[test]
fn g1_mass_matrix_matches_pinocchio_crba() {
    let (rec, traced) = compare(&load("g1.urdf", "left_ankle_roll_link"), "g1");
    assert!(rec < TOL, "recursive: {rec:e}");
    assert!(traced < TOL, "traced: {traced:e}");
}

/// The joint block of the free-flyer mass matrix (rows and columns 6..18 of
/// Pinocchio's 18 × 18, at q = [base pose, joints]) does not depend on the
/// base pose: it is the fixed-base mass matrix at the same joint angles.
#[test]
fn solo12_mass_matrix_is_the_joint_block_of_pinocchio_free_flyer_crba() {
    let mb = load("solo12.urdf", "FL_FOOT");
    let states = reference_in("solo12_free_flyer.toml", "state");
    assert!(states.len() >= 3, "only {} free-flyer states", states.len());
    let mut worst = 0.0f64;
    for (q, m) in &states {
        assert_eq!((q.len(), m.len()), (19, 18 * 18), "q = [x y z qx qy qz qw, 12 joints], M 18 × 18");
        let block: Vec<f64> = (6..18).flat_map(|i| (6..18).map(move |j| m[18 * i + j])).collect();
        let ours: Vec<f64> = algo::mass_matrix(&mb, &q[7..]).into_iter().flatten().collect();
        worst = worst.max(rel_err(&ours, &block, 0.0));
    }
    eprintln!("solo12: fixed-base M vs the free-flyer joint block, {} states: {worst:.2e}", states.len());
    assert!(worst < TOL, "{worst:e}");
}
