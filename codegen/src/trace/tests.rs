use super::*;

#[test]
fn every_function_is_described_once() {
    for (i, spec) in SPECS.iter().enumerate() {
        assert_eq!(spec.function as usize, i, "{}: row out of order", spec.name);
        assert_eq!(Function::from_name(spec.name), Some(spec.function));
        assert_eq!(spec.function.to_string(), spec.name);
    }
    let names: Vec<&str> = Function::ALL.iter().map(|f| f.name()).collect();
    let defaults = [
        "forward_kinematics",
        "jacobian",
        "torques",
        "gravity",
        "mass_matrix",
        "bias",
        "forward_dynamics",
        "torques_derivatives",
        "forward_dynamics_derivatives",
        "mass_matrix_inverse",
        "coriolis_matrix",
        "jacobian_dot",
        "jacobian_dot_qd",
        "all_terms",
        "regressor",
        "base_regressor",
        "base_parameters_of",
        "torques_with_payload",
        "gravity_with_payload",
        "mass_matrix_with_payload",
        "bias_with_payload",
        "forward_dynamics_with_payload",
        "task_space_inertia",
        "task_space_inertia_damped",
        "task_space_terms",
        "manipulability",
    ];
    assert_eq!(names, defaults);
    assert_eq!(Function::EVERY[..26], Function::ALL);
    assert_eq!(
        Function::EVERY[26..],
        [
            Function::InverseKinematics,
            Function::KaneTorques,
            Function::FramePlacements,
            Function::FrameJacobians,
            Function::FrameJacobiansDotV,
            Function::Integrate,
            Function::Difference,
            Function::CenterOfMass,
            Function::CenterOfMassJacobian,
            Function::CentroidalMomentumMatrix,
            Function::CentroidalMomentumMatrixDotV,
            Function::ContactDynamics,
            Function::ImpulseDynamics
        ]
    );
    assert_eq!(Function::from_name("inverse"), None);
}

#[test]
fn every_recursion_fills_its_shape() {
    let plain = crate::Config::new(crate::Robot::ur10()).multibody().unwrap();
    let framed = crate::Config::new(crate::Robot::ur10()).frames(&["elbow", "(base)", "wrist3"]).multibody().unwrap();
    assert_eq!(framed.frames.len(), 3);
    for (mb, f) in Function::EVERY.into_iter().flat_map(|f| [(&plain, f), (&framed, f)]) {
        let t = trace(mb, f);
        assert_eq!(t.outputs.len(), f.shape(mb).len(), "{f}");
        assert_eq!(t.shape, f.shape(mb));
    }
}
