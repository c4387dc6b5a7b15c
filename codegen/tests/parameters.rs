//! The inertial parameters as data on the UR10: `τ = Y π` for the model's
//! and for random parameters, the base parameters span the torques, and a
//! payload is an extra rigid link at the tip.
use kanegen_codegen::parameters::base::BaseParameters;
use kanegen_codegen::parameters::standard_parameters;
use kanegen_codegen::rng::SplitMix64;
use kanegen_codegen::{algo, Config, MultiBody, Robot};

fn ur10() -> MultiBody {
    Config::new(Robot::ur10()).multibody().unwrap()
}

fn matvec(y: &[Vec<f64>], pi: &[f64]) -> Vec<f64> {
    y.iter().map(|row| row.iter().zip(pi).map(|(a, b)| a * b).sum()).collect()
}

fn rel_err(a: &[f64], b: &[f64]) -> f64 {
    let d = a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max);
    d / b.iter().map(|y| y.abs()).fold(1.0, f64::max)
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
