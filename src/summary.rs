//! `kanegen summary`: the generated UR10 torques at named poses, each
//! generated function's operation count, and how far the generated
//! functions are from the recursive reference over seeded random states.

use crate::error::Error;
use crate::linalg::{flatten, rel_diff as rel, V6};
use kanegen_codegen::parameters::{box_payload, standard_parameters};
use kanegen_codegen::trace::Arguments;
use kanegen_codegen::{Config, Function, MultiBody, Robot};
use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};
use std::fmt::Write as _;
use ur10_generated as ur10;

pub use kanegen_codegen::rng::SplitMix64;

/// The named poses the summary shows (radians).
pub fn named_poses() -> Vec<(&'static str, V6)> {
    vec![
        ("zero", [0.0; 6]),
        ("upright", [0.0, -FRAC_PI_2, 0.0, -FRAC_PI_2, 0.0, 0.0]),
        ("home", [0.0, -FRAC_PI_2, FRAC_PI_2, -FRAC_PI_2, -FRAC_PI_2, 0.0]),
        ("README check", [0.0, -FRAC_PI_4, FRAC_PI_2, 0.0, FRAC_PI_2, 0.0]),
        ("paper start", crate::paper::start_pose()),
    ]
}

/// The outputs of the generated UR10 function `f`, flat in the order of
/// [`Function::shape`], at the arguments it names in `a` (joint vectors of
/// 6, a payload of 10, standard parameters of 60).
pub fn generated(f: Function, a: &Arguments<f64>) -> Vec<f64> {
    let cat = |parts: &[&[f64]]| parts.concat();
    let v6 = |x: &[f64]| -> V6 { x.try_into().expect("6 joint values") };
    let (q, qd, qdd, tau) = (&v6(a.q), &v6(a.qd), &v6(a.qdd), &v6(a.tau));
    let payload: &[f64; 10] = a.payload.try_into().expect("10 payload parameters");
    match f {
        Function::ForwardKinematics => flatten(&ur10::forward_kinematics(q)),
        Function::Jacobian => flatten(&ur10::jacobian(q)),
        Function::Torques => ur10::torques(q, qd, qdd).to_vec(),
        Function::Gravity => ur10::gravity(q).to_vec(),
        Function::MassMatrix => flatten(&ur10::mass_matrix(q)),
        Function::Bias => ur10::bias(q, qd).to_vec(),
        Function::ForwardDynamics => ur10::forward_dynamics(q, qd, tau).to_vec(),
        Function::TorquesDerivatives => {
            let (t, dq, dqd) = ur10::torques_derivatives(q, qd, qdd);
            cat(&[&t, &flatten(&dq), &flatten(&dqd)])
        }
        Function::ForwardDynamicsDerivatives => {
            let (a, dq, dqd, minv) = ur10::forward_dynamics_derivatives(q, qd, tau);
            cat(&[&a, &flatten(&dq), &flatten(&dqd), &flatten(&minv)])
        }
        Function::MassMatrixInverse => flatten(&ur10::mass_matrix_inverse(q)),
        Function::CoriolisMatrix => flatten(&ur10::coriolis_matrix(q, qd)),
        Function::JacobianDot => flatten(&ur10::jacobian_dot(q, qd)),
        Function::JacobianDotQd => ur10::jacobian_dot_qd(q, qd).to_vec(),
        Function::AllTerms => {
            let t = ur10::all_terms(q, qd);
            cat(&[
                &flatten(&t.forward_kinematics),
                &flatten(&t.jacobian),
                &t.jacobian_dot_qd,
                &flatten(&t.mass_matrix),
                &t.bias,
                &t.gravity,
            ])
        }
        Function::Regressor => flatten(&ur10::regressor(q, qd, qdd)),
        Function::BaseRegressor => flatten(&ur10::base_regressor(q, qd, qdd)),
        Function::BaseParametersOf => ur10::base_parameters_of(a.pi.try_into().expect("60 parameters")).to_vec(),
        Function::TorquesWithPayload => ur10::torques_with_payload(q, qd, qdd, payload).to_vec(),
        Function::GravityWithPayload => ur10::gravity_with_payload(q, payload).to_vec(),
        Function::MassMatrixWithPayload => flatten(&ur10::mass_matrix_with_payload(q, payload)),
        Function::BiasWithPayload => ur10::bias_with_payload(q, qd, payload).to_vec(),
        Function::ForwardDynamicsWithPayload => ur10::forward_dynamics_with_payload(q, qd, tau, payload).to_vec(),
        Function::TaskSpaceInertia => flatten(&ur10::task_space_inertia(q)),
        Function::TaskSpaceInertiaDamped => {
            flatten(&ur10::task_space_inertia_damped(q, a.lambda.first().copied().unwrap_or(0.0)))
        }
        Function::TaskSpaceTerms => {
            let t = ur10::task_space_terms(q, qd);
            cat(&[
                &flatten(&t.inertia),
                &t.bias,
                &t.gravity,
                &flatten(&t.dynamically_consistent_inverse),
                &flatten(&t.nullspace_projector),
                &flatten(&t.jacobian),
            ])
        }
        Function::Manipulability => {
            let (w, ratio) = ur10::manipulability(q);
            vec![w, ratio]
        }
        Function::KaneTorques => ur10::torques(q, qd, qdd).to_vec(),
        // The generated UR10 has no frames (`Config::frames`): no outputs, as its `MultiBody` has none.
        Function::FramePlacements | Function::FrameJacobians | Function::FrameJacobiansDotV => Vec::new(),
        // The UR10 has a fixed base: the floating base's functions have no outputs.
        Function::Integrate | Function::Difference | Function::ContactDynamics | Function::ImpulseDynamics => {
            Vec::new()
        }
        // Not in the default set, so not in the generated UR10 (only `Function::ALL` is compared).
        Function::CenterOfMass
        | Function::CenterOfMassJacobian
        | Function::CentroidalMomentumMatrix
        | Function::CentroidalMomentumMatrixDotV => Vec::new(),
        Function::InverseKinematics => {
            let pose: [[f64; 4]; 4] =
                std::array::from_fn(|r| std::array::from_fn(|c| a.pose.get(4 * r + c).copied().unwrap_or(f64::NAN)));
            let (q, reach) = ur10::inverse_kinematics_closed_form(&pose);
            cat(&[&flatten(&q), &reach])
        }
    }
}

/// The largest relative deviation, generated against recursive, of each
/// generated function over `states` random states: q ∈ [−π, π), q̇ ∈
/// [−2, 2) rad/s, q̈ ∈ [−5, 5) rad/s², τ ∈ [−50, 50) N·m, λ ∈ [0.01, 0.2);
/// the task-space functions only at the states away from singular poses
/// (σ_min/σ_max of the scaled Jacobian ≥ 0.1), as their rounding grows as
/// `1/(σ_min/σ_max)²` (docs/task-space.md).
pub fn deviations(mb: &MultiBody, states: usize, seed: u64) -> Vec<(&'static str, f64)> {
    let mut rng = SplitMix64::new(seed);
    let mut worst = Function::ALL.map(|f| (f.name(), 0.0_f64));
    for _ in 0..states {
        let (q, qd, qdd, tau) = (rng.vec6(PI), rng.vec6(2.0), rng.vec6(5.0), rng.vec6(50.0));
        let (payload, pi) = (sample_payload(&mut rng), sample_parameters(mb, &mut rng));
        let lambda = [rng.uniform(0.01, 0.2)];
        let a =
            Arguments { q: &q, qd: &qd, qdd: &qdd, tau: &tau, payload: &payload, pi: &pi, pose: &[], lambda: &lambda };
        let regular = kanegen_codegen::algo::manipulability(mb, &q).1 >= 0.1;
        for (f, (_, w)) in Function::ALL.into_iter().zip(worst.iter_mut()).filter(|(f, _)| regular || !f.task_space()) {
            let want = f.reference(mb, &f.arguments(&a));
            // A NaN deviation stays NaN (f64::max would drop it).
            *w = crate::number::max_or_nan([*w, rel(&generated(f, &a), &want)]);
        }
    }
    worst.to_vec()
}

/// A random rigid payload: a solid box of 0.5–3 kg and 0.02–0.2 m edges,
/// its centre within 0.1 m of the tip origin; its ten parameters (tip frame).
pub fn sample_payload(rng: &mut SplitMix64) -> [f64; 10] {
    let mass = rng.uniform(0.5, 3.0);
    let size = [rng.uniform(0.02, 0.2), rng.uniform(0.02, 0.2), rng.uniform(0.02, 0.2)];
    box_payload(mass, size, rng.array(0.1))
}

/// The model's standard parameters, each scaled by a random factor in [0.8, 1.2).
pub fn sample_parameters(mb: &MultiBody, rng: &mut SplitMix64) -> Vec<f64> {
    standard_parameters(mb).iter().map(|p| p * rng.uniform(0.8, 1.2)).collect()
}

/// The text `kanegen summary` prints.
pub fn run(states: usize, seed: u64) -> Result<String, Error> {
    let robot = Robot::ur10();
    let mb = Config::new(robot.clone()).multibody()?;
    let mut s = String::new();
    let _ = writeln!(s, "UR10 (CB3), generated code; gravity (0, 0, -9.81) m/s² in the base frame");
    let _ = writeln!(s);
    let _ = writeln!(s, "static torques tau = torques(q, 0, 0) (N·m) and flange position (m)");
    let _ = writeln!(
        s,
        "  {:<13} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9}   flange (x, y, z)",
        "pose", "tau1", "tau2", "tau3", "tau4", "tau5", "tau6"
    );
    for (name, q) in named_poses() {
        let tau = ur10::torques(&q, &[0.0; 6], &[0.0; 6]);
        let t = ur10::forward_kinematics(&q);
        let _ = write!(s, "  {name:<13}");
        for v in tau {
            // Print -0.000 as 0.000.
            let v = if v.abs() < 5e-4 { 0.0 } else { v };
            let _ = write!(s, " {v:>9.3}");
        }
        let _ = writeln!(s, "   ({:.4}, {:.4}, {:.4})", t[0][3], t[1][3], t[2][3]);
    }
    let _ = writeln!(s);
    let _ = writeln!(s, "operation counts of the generated functions");
    for traced in Config::new(robot).trace()? {
        let _ = writeln!(s, "  {:<28} {}", traced.function.name(), traced.op_count());
    }
    let _ = writeln!(s);
    let _ = writeln!(s, "max relative deviation, generated vs recursive, over {states} random states (seed {seed})");
    for (name, d) in deviations(&mb, states, seed) {
        let _ = writeln!(s, "  {name:<28} {d:.2e}");
    }
    Ok(s)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn generated_matches_reference_on_random_states() {
        let mb = Config::new(Robot::ur10()).multibody().unwrap();
        for (name, d) in deviations(&mb, 50, 1) {
            assert!(d < 1e-10, "{name}: {d:e}");
        }
    }
}
