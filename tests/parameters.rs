//! The generated UR10's inertial parameters as data: `PARAMETERS`, the
//! base parameters, `regressor`/`base_regressor` against the recursive
//! reference with random parameters, and the payload functions (a zero
//! payload is the plain functions bit for bit; a payload is a link fixed at
//! the tip).
use crate::common;

use common::*;
use kanegen::codegen::load;
use kanegen::codegen::parameters::{base::BaseParameters, box_link, box_payload, standard_parameters};
use kanegen::codegen::{algo, Friction, JointKind, JointSpec, Limits, Options, Placement};
use kanegen::ur10;

fn matvec<const C: usize>(y: &[[f64; C]], x: &[f64]) -> Vec<f64> {
    y.iter().map(|row| row.iter().zip(x).map(|(a, b)| a * b).sum()).collect()
}

#[test]
fn constants_are_the_models_parameters() {
    let mb = ur10();
    assert_eq!(ur10::PARAMETERS.to_vec(), standard_parameters(&mb));
    let base = BaseParameters::of(&mb);
    assert_eq!(ur10::NUM_BASE_PARAMETERS, 36);
    assert_eq!(ur10::BASE_PARAMETER_NAMES.to_vec(), base.names);
    let e = rel_err(&ur10::base_parameters_of(&ur10::PARAMETERS), &ur10::BASE_PARAMETERS, 1.0);
    assert!(e < 1e-15, "{e:e}");
    // Joint 1 turns about gravity: of link 1 only its inertia about that axis counts.
    assert!(ur10::BASE_PARAMETER_NAMES[0].starts_with("Iyy1 "), "{}", ur10::BASE_PARAMETER_NAMES[0]);
}

#[test]
fn regressors_give_the_torques_of_any_parameters() {
    let mb = ur10();
    let mut rng = Rng::new(17);
    let (mut worst_y, mut worst_b) = (0.0f64, 0.0f64);
    for _ in 0..500 {
        let (q, qd, qdd) = state(&mut rng);
        let pi: Vec<f64> =
            ur10::PARAMETERS.iter().map(|p| p * rng.uniform(0.5, 1.5) + rng.uniform(-0.01, 0.01)).collect();
        let want = algo::rnea(&mb.with_parameters(&pi).unwrap(), &q, &qd, &qdd);
        worst_y = worst_y.max(rel_err(&matvec(&ur10::regressor(&q, &qd, &qdd), &pi), &want, 1.0));
        let pib = ur10::base_parameters_of(&pi.clone().try_into().unwrap());
        worst_b = worst_b.max(rel_err(&matvec(&ur10::base_regressor(&q, &qd, &qdd), &pib), &want, 1.0));
    }
    eprintln!("UR10 over 500 states, random π: |Y π − τ| {worst_y:.1e}, |Y_b π_B − τ| {worst_b:.1e} (relative)");
    assert!(worst_y < 1e-13 && worst_b < 1e-12, "{worst_y:e} {worst_b:e}");
}

#[test]
fn zero_payload_is_the_plain_functions_bit_for_bit() {
    let mut rng = Rng::new(23);
    let zero = [0.0; 10];
    for _ in 0..500 {
        let (q, qd, qdd) = state(&mut rng);
        let tau = ur10::torques(&q, &qd, &qdd);
        assert_eq!(ur10::torques_with_payload(&q, &qd, &qdd, &zero), tau);
        assert_eq!(ur10::gravity_with_payload(&q, &zero), ur10::gravity(&q));
        assert_eq!(ur10::bias_with_payload(&q, &qd, &zero), ur10::bias(&q, &qd));
        assert_eq!(ur10::mass_matrix_with_payload(&q, &zero), ur10::mass_matrix(&q));
        assert_eq!(ur10::forward_dynamics_with_payload(&q, &qd, &tau, &zero), ur10::forward_dynamics(&q, &qd, &tau));
    }
}

#[test]
fn payload_is_a_link_fixed_at_the_tip() {
    // robots/ur10.toml with a 2 kg box bolted to the flange (D-H frame 6).
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/robots/ur10.toml");
    let mut description = load::load(path.as_ref()).unwrap().description;
    let tip = description.joints.last().unwrap().child.clone();
    let (mass, size, com) = (2.0, [0.08, 0.12, 0.2], [0.01, -0.02, 0.1]);
    description.joints.push(JointSpec {
        name: "tool_joint".into(),
        parent: tip,
        child: "tool".into(),
        kind: JointKind::Fixed,
        placement: Placement::Origin { xyz: [0.0; 3], rpy: [0.0; 3], axis: [0.0, 0.0, 1.0] },
        offset: 0.0,
        limits: Limits::default(),
        link: box_link(mass, size, com),
        mimic: false,
        friction: Friction::default(),
        armature: 0.0,
    });
    let with_tool = description.multibody(&Options::default()).unwrap();
    let payload = box_payload(mass, size, com);
    let mut rng = Rng::new(29);
    let mut worst = [0.0f64; 5];
    for _ in 0..500 {
        let (q, qd, qdd) = state(&mut rng);
        let tau = algo::rnea(&with_tool, &q, &qd, &qdd);
        let errs = [
            rel_err(&ur10::torques_with_payload(&q, &qd, &qdd, &payload), &tau, 1.0),
            rel_err(&ur10::gravity_with_payload(&q, &payload), &algo::gravity(&with_tool, &q), 1.0),
            rel_err(&ur10::bias_with_payload(&q, &qd, &payload), &algo::bias(&with_tool, &q, &qd), 1.0),
            rel_err(
                &flat(&ur10::mass_matrix_with_payload(&q, &payload)),
                &algo::mass_matrix(&with_tool, &q).concat(),
                1.0,
            ),
            rel_err(
                &ur10::forward_dynamics_with_payload(&q, &qd, &tau.clone().try_into().unwrap(), &payload),
                &qdd,
                1.0,
            ),
        ];
        for (w, e) in worst.iter_mut().zip(errs) {
            *w = w.max(e);
        }
    }
    eprintln!("UR10 + 2 kg payload vs a fixed tool link, 500 states (τ, g, b, M, q̈): {worst:?}");
    assert!(worst[..4].iter().all(|e| *e < 1e-12) && worst[4] < 1e-10, "{worst:?}");
}
