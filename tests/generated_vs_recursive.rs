//! Generated code = recursive `f64` reference = evaluated symbolic graph,
//! Kane = Newton–Euler, and the `f32` module, on seeded random states.
use crate::common;

use common::*;
use kanegen::codegen::trace::Arguments;
use kanegen::codegen::{algo, trace, Function, Robot};
use kanegen::summary::{sample_parameters, sample_payload};
use kanegen::ur10;

const STATES: usize = 10_000;
/// Relative tolerance, generated vs recursive (f64).
const TOL: f64 = 1e-12;
/// Forward dynamics goes through a 6×6 solve: a looser bound.
const TOL_FD: f64 = 1e-9;
/// `f32` module vs `f64` reference.
const TOL_F32: f64 = 1e-4;

#[test]
fn kinematics_match_reference() {
    let mb = ur10();
    let mut rng = Rng::new(1);
    let (mut fk_err, mut jac_err) = (0.0f64, 0.0f64);
    for _ in 0..STATES {
        let q = rng.vec6(std::f64::consts::PI);
        let fk_ref = algo::forward_kinematics(&mb, &q);
        fk_err = fk_err.max(rel_err(&flat(&ur10::forward_kinematics(&q)), &flat(&fk_ref), 1.0));
        let j_ref = algo::jacobian(&mb, &q);
        jac_err = jac_err.max(rel_err(&flat(&ur10::jacobian(&q)), &flat_vec(&j_ref), 1.0));
    }
    eprintln!("max relative error over {STATES} states: forward_kinematics {fk_err:.2e}, jacobian {jac_err:.2e}");
    assert!(fk_err < TOL, "forward_kinematics: max relative error {fk_err:e}");
    assert!(jac_err < TOL, "jacobian: max relative error {jac_err:e}");
}

#[test]
fn dynamics_match_reference() {
    let mb = ur10();
    let mut rng = Rng::new(2);
    let mut worst = [0.0f64; 5];
    for _ in 0..STATES {
        let (q, qd, qdd) = state(&mut rng);
        let tau_ref = algo::rnea(&mb, &q, &qd, &qdd);
        let errs = [
            rel_err(&ur10::torques(&q, &qd, &qdd), &tau_ref, 1.0),
            rel_err(&ur10::gravity(&q), &algo::gravity(&mb, &q), 1.0),
            rel_err(&flat(&ur10::mass_matrix(&q)), &flat_vec(&algo::mass_matrix(&mb, &q)), 1.0),
            rel_err(&ur10::bias(&q, &qd), &algo::bias(&mb, &q, &qd), 1.0),
            rel_err(&ur10::forward_dynamics(&q, &qd, &ur10::torques(&q, &qd, &qdd)), &qdd, 1.0),
        ];
        for (w, e) in worst.iter_mut().zip(errs) {
            *w = w.max(e);
        }
    }
    let names = ["torques", "gravity", "mass_matrix", "bias"];
    eprintln!(
        "max relative error over {STATES} states (torques, gravity, mass_matrix, bias, forward_dynamics∘torques): {}",
        sci(&worst)
    );
    for (name, e) in names.iter().zip(&worst) {
        assert!(*e < TOL, "{name}: max relative error {e:e} over {STATES} states");
    }
    assert!(worst[4] < TOL_FD, "forward_dynamics: max relative error {:e}", worst[4]);
}

#[test]
fn forward_dynamics_matches_reference_at_random_torques() {
    let mb = ur10();
    let mut rng = Rng::new(3);
    let mut worst = 0.0f64;
    for _ in 0..STATES {
        let (q, qd, _) = state(&mut rng);
        let tau = rng.vec6(100.0);
        let reference = algo::forward_dynamics(&mb, &q, &qd, &tau);
        worst = worst.max(rel_err(&ur10::forward_dynamics(&q, &qd, &tau), &reference, 1.0));
    }
    eprintln!("forward_dynamics at random torques: max relative error {worst:.2e}");
    assert!(worst < TOL_FD, "forward_dynamics: max relative error {worst:e}");
}

#[test]
fn kane_equals_newton_euler() {
    let mb = ur10();
    let mut rng = Rng::new(4);
    let mut worst = 0.0f64;
    for _ in 0..STATES {
        let (q, qd, qdd) = state(&mut rng);
        worst = worst.max(rel_err(&algo::kane(&mb, &q, &qd, &qdd), &algo::rnea(&mb, &q, &qd, &qdd), 1.0));
    }
    eprintln!("Kane vs Newton–Euler: max relative difference {worst:.2e}");
    assert!(worst < TOL, "Kane vs Newton–Euler: max relative error {worst:e}");
}

#[test]
fn symbolic_graph_evaluates_to_reference() {
    let mb = ur10();
    let mut rng = Rng::new(5);
    let traced: Vec<_> = Function::EVERY.iter().map(|f| trace::trace(&mb, *f)).collect();
    for _ in 0..500 {
        let (q, qd, qdd) = state(&mut rng);
        // Inverse kinematics is left out: at a ±π branch cut a signed zero the
        // simplifier folds differently flips an angle by 2π (both right); its
        // trace is checked against f64 in `codegen/src/ik/tests.rs`.
        // The task-space functions, conditioned by the pose, are weighed by it
        // in `codegen/tests/task_space.rs` and `fixtures/tests/task_space.rs`.
        for t in traced.iter().filter(|t| t.function != Function::InverseKinematics && !t.function.task_space()) {
            let (payload, pi) = (sample_payload(&mut rng), sample_parameters(&mb, &mut rng));
            // Forward dynamics reads q̈ as τ; inverse kinematics the pose at q.
            let pose: Vec<f64> = kanegen::codegen::algo::forward_kinematics(&mb, &q).into_iter().flatten().collect();
            let a = Arguments {
                q: &q,
                qd: &qd,
                qdd: &qdd,
                tau: &qdd,
                payload: &payload,
                pi: &pi,
                pose: &pose,
                lambda: &[0.1],
            };
            let args = t.function.arguments(&a);
            let (got, want) = (t.eval(&args), t.function.reference(&mb, &args));
            // What goes through the LDLᵀ solve gets the looser bound.
            let tol = if t.function.inverts_mass_matrix() { TOL_FD } else { TOL };
            let e = rel_err(&got, &want, 1.0);
            assert!(e < tol, "{}: symbolic {e:e}", t.function.name());
        }
    }
}

fn sci(v: &[f64]) -> String {
    v.iter().map(|e| format!("{e:.2e}")).collect::<Vec<_>>().join(", ")
}

fn flat32<const C: usize>(m: &[[f32; C]]) -> Vec<f64> {
    m.iter().flatten().map(|x| f64::from(*x)).collect()
}

#[test]
fn f32_module_within_single_precision() {
    let mb = ur10();
    let mut rng = Rng::new(6);
    let mut worst = [0.0f64; 7];
    for _ in 0..STATES {
        let (q, qd, qdd) = state(&mut rng);
        // Compare against the reference at the f32-rounded inputs, so the
        // error measured is the arithmetic's, not the inputs' rounding.
        let (qf, qdf, qddf) = (to_f32(&q), to_f32(&qd), to_f32(&qdd));
        let (q, qd, qdd) = (qf.map(f64::from), qdf.map(f64::from), qddf.map(f64::from));
        let tau = algo::rnea(&mb, &q, &qd, &qdd);
        let tauf = tau.iter().map(|t| *t as f32).collect::<Vec<_>>();
        let tauf: [f32; 6] = std::array::from_fn(|i| tauf[i]);

        let errs = [
            rel_err(&flat32(&ur10::f32::forward_kinematics(&qf)), &flat(&algo::forward_kinematics(&mb, &q)), 1.0),
            rel_err(&flat32(&ur10::f32::jacobian(&qf)), &flat_vec(&algo::jacobian(&mb, &q)), 1.0),
            rel_err(&widen(&ur10::f32::torques(&qf, &qdf, &qddf)), &tau, 1.0),
            rel_err(&widen(&ur10::f32::gravity(&qf)), &algo::gravity(&mb, &q), 1.0),
            rel_err(&flat32(&ur10::f32::mass_matrix(&qf)), &flat_vec(&algo::mass_matrix(&mb, &q)), 1.0),
            rel_err(&widen(&ur10::f32::bias(&qf, &qdf)), &algo::bias(&mb, &q, &qd), 1.0),
            rel_err(
                &widen(&ur10::f32::forward_dynamics(&qf, &qdf, &tauf)),
                &algo::forward_dynamics(&mb, &q, &qd, &tauf.map(f64::from)),
                1.0,
            ),
        ];
        for (w, e) in worst.iter_mut().zip(errs) {
            *w = w.max(e);
        }
    }
    eprintln!("f32 max relative error (fk, jac, tau, g, M, b, fd): {}", sci(&worst));
    for (f, e) in Function::ALL.iter().zip(&worst) {
        assert!(*e < TOL_F32, "f32 {}: max relative error {e:e}", f.name());
    }
}

#[test]
fn generation_is_deterministic() {
    let a = kanegen::codegen::Config::new(Robot::ur10()).generate().unwrap().code;
    let b = kanegen::codegen::Config::new(Robot::ur10()).generate().unwrap().code;
    assert_eq!(a, b);
}
