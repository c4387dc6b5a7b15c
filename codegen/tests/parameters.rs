//! The inertial parameters as data on the UR10: `τ = Y π` for the model's
//! and for random parameters, the base parameters span the torques, and a
//! payload is an extra rigid link at the tip.
use crate::common::reference_values::rel_err;
use kanegen_codegen::parameters::base::BaseParameters;
use kanegen_codegen::parameters::standard_parameters;
use kanegen_codegen::rng::SplitMix64;
use kanegen_codegen::{algo, Config, Friction, MultiBody, Robot};

fn ur10() -> MultiBody {
    Config::new(Robot::ur10()).multibody().unwrap()
}

fn matvec(y: &[Vec<f64>], pi: &[f64]) -> Vec<f64> {
    y.iter().map(|row| row.iter().zip(pi).map(|(a, b)| a * b).sum()).collect()
}

#[test]
fn ur10_has_36_base_parameters_and_y_pi_is_tau() {
    let mb = ur10();
    let base = BaseParameters::of(&mb);
    assert_eq!(base.len(), 36, "{:#?}", base.names);
    let pi = standard_parameters(&mb);
    let pib = base.of_parameters(&pi);
    let mut rng = SplitMix64::new(7);
    let mut worst = (0.0f64, 0.0f64);
    for _ in 0..200 {
        let (q, qd, qdd) = (rng.vec(6, 3.0), rng.vec(6, 2.0), rng.vec(6, 5.0));
        let tau = algo::rnea(&mb, &q, &qd, &qdd);
        let y = algo::regressor(&mb, &q, &qd, &qdd);
        worst.0 = worst.0.max(rel_err(&matvec(&y, &pi), &tau));
        let yb: Vec<Vec<f64>> = y.iter().map(|r| base.columns(r)).collect();
        worst.1 = worst.1.max(rel_err(&matvec(&yb, &pib), &tau));
    }
    println!("UR10: |Yπ − τ| {:.1e}, |Y_b π_b − τ| {:.1e}; names {:?}", worst.0, worst.1, base.names);
    assert!(worst.0 < 1e-13 && worst.1 < 1e-12, "{worst:?}");
}

/// A fixture robot: file, tip, locks.
type Fixture = (&'static str, Option<&'static str>, &'static [(&'static str, f64)]);

/// The fixture robots (`fixtures/robots.rs`).
const FIXTURES: [Fixture; 7] = [
    ("ur10.toml", None, &[]),
    ("ur10.urdf", Some("tool0"), &[]),
    ("panda.toml", None, &[]),
    ("gantry.toml", None, &[]),
    ("two_finger_hand.toml", Some("left_tip"), &[]),
    ("two_finger_hand.toml", Some("right_tip"), &[("left_base", 0.4), ("left_tip_joint", -0.2)]),
    ("friction_arm.toml", None, &[]),
];

#[test]
fn fixture_robots_base_parameters() {
    let mut found = Vec::new();
    for (file, tip, locks) in FIXTURES {
        let mut c = Config::from_file(format!("{}/../robots/{file}", env!("CARGO_MANIFEST_DIR")));
        if let Some(t) = tip {
            c = c.tip(t);
        }
        for (j, v) in locks {
            c = c.lock(j, *v);
        }
        let mb = c.multibody().unwrap();
        let base = BaseParameters::of(&mb);
        // Exact on fresh states and random (not only the model's) parameters.
        let mut rng = SplitMix64::new(41);
        let mut worst = 0.0f64;
        for _ in 0..200 {
            let n = mb.dof();
            let (q, qd, qdd) = (rng.vec(n, 3.0), rng.vec(n, 2.0), rng.vec(n, 5.0));
            let pi = rng.vec(10 * n, 1.0);
            let tau = algo::rnea(&mb.with_parameters(&pi).unwrap(), &q, &qd, &qdd);
            let rigid: Vec<f64> = tau
                .iter()
                .zip(algo::rnea(&mb.with_parameters(&vec![0.0; 10 * n]).unwrap(), &q, &qd, &qdd))
                .map(|(a, b)| a - b)
                .collect();
            let yb: Vec<Vec<f64>> = algo::regressor(&mb, &q, &qd, &qdd).iter().map(|r| base.columns(r)).collect();
            worst = worst.max(rel_err(&matvec(&yb, &base.of_parameters(&pi)), &rigid));
        }
        println!(
            "{file} (tip {tip:?}, {} locked): {} joints, NB = {}, |Y_b K π − τ| ≤ {worst:.1e}, kept ≥ {:.1e}, dependent ≤ {:.1e}",
            locks.len(),
            mb.dof(),
            base.len(),
            base.margin.0,
            base.margin.1
        );
        // The rank decision is nowhere near its 1e-9 threshold.
        assert!(base.margin.0 > 1e-3 && base.margin.1 < 1e-13, "{file}: margin {:?}", base.margin);
        assert!(worst < 1e-12, "{file}: {worst:e}");
        found.push(base.len());
    }
    // The UR10 from its D-H table and from its URDF: the same robot, the
    // same rank; the Panda's 43 is Gaz et al.'s (IEEE RA-L 4(4), 2019).
    assert_eq!(found, [36, 36, 43, 6, 29, 15, 19]);
}

#[test]
fn other_parameters_are_checked() {
    let c = Config::new(Robot::ur10()).parameters(vec![1.0; 59]);
    let e = c.generate().unwrap_err().to_string();
    assert!(e.contains("59 inertial parameters given, but the robot has 6 moving bodies (60 parameters)"), "{e}");
    let mut pi = standard_parameters(&ur10());
    pi[13] = f64::NAN;
    let e = Config::new(Robot::ur10()).parameters(pi).generate().unwrap_err().to_string();
    assert!(e.contains("parameter 13 (`mz2`) is not finite"), "{e}");
    let e = Config::new(Robot::ur10()).friction(vec![Default::default(); 5]).generate().unwrap_err().to_string();
    assert!(e.contains("5 joints' friction given, but the robot has 6 moving joints"), "{e}");
    let mut negative = vec![Friction::default(); 6];
    negative[2] = Friction { viscous: -0.5, coulomb: 1.0 };
    let e = Config::new(Robot::ur10()).friction(negative).generate().unwrap_err().to_string();
    assert!(e.contains("joint `elbow`: friction must be ≥ 0, got viscous -0.5 and coulomb 1"), "{e}");
    // Other parameters change the generated constants, and the torques with them.
    let mut doubled = standard_parameters(&ur10());
    doubled.iter_mut().for_each(|p| *p *= 2.0);
    let g = Config::new(Robot::ur10()).parameters(doubled.clone()).generate().unwrap();
    assert!(g.code.contains("pub const PARAMETERS: [f64; 60] = [\n    14.2,\n"), "PARAMETERS not replaced");
}
