//! The UR10 against values anyone can check by hand, against an
//! independent kinematics library (`k`), its structure (no dependence on
//! q1), and the typed errors for bad models.
mod common;

use common::*;
use kanegen::codegen::{algo, trace, Config, Function, LinkError, ModelError, Robot};
use kanegen::ur10;
use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

#[test]
fn flange_at_zero_pose() {
    // shared/ur10/README.md: q = 0 → flange at (−1.1843, −0.256141, 0.0116) m.
    let t = ur10::forward_kinematics(&[0.0; 6]);
    let want = [-1.1843, -0.256141, 0.0116];
    for k in 0..3 {
        assert!((t[k][3] - want[k]).abs() < 1e-12, "flange {k}: {} vs {}", t[k][3], want[k]);
    }
    assert_eq!(t[3], [0.0, 0.0, 0.0, 1.0]);
}

#[test]
fn gravity_vectors_from_the_readme() {
    // Given to 3 decimals in shared/ur10/README.md.
    let cases = [
        ([0.0; 6], [0.0, -119.172, -38.426, 0.0, 0.0, 0.0]),
        ([0.0, -FRAC_PI_2, 0.0, -FRAC_PI_2, 0.0, 0.0], [0.0; 6]),
        ([0.0, -FRAC_PI_4, FRAC_PI_2, 0.0, FRAC_PI_2, 0.0], [0.0, -82.634, -25.538, 1.633, 0.0, 0.0]),
    ];
    for (q, want) in cases {
        let g = ur10::gravity(&q);
        for j in 0..6 {
            assert!((g[j] - want[j]).abs() < 5e-4, "q = {q:?}: g[{j}] = {} vs {}", g[j], want[j]);
        }
    }
}

#[test]
fn dynamics_do_not_depend_on_q1() {
    let mut rng = Rng::new(20);
    for _ in 0..1000 {
        let (q, qd, qdd) = state(&mut rng);
        let mut turned = q;
        turned[0] = rng.uniform(-PI, PI);
        assert_eq!(ur10::torques(&q, &qd, &qdd), ur10::torques(&turned, &qd, &qdd));
        assert_eq!(ur10::gravity(&q), ur10::gravity(&turned));
        assert_eq!(ur10::mass_matrix(&q), ur10::mass_matrix(&turned));
    }
}

#[test]
fn generated_code_never_reads_q1_for_dynamics() {
    let mb = ur10();
    for f in [Function::Torques, Function::Gravity, Function::MassMatrix, Function::Bias, Function::ForwardDynamics] {
        let t = trace::trace(&mb, f);
        let live = t.graph.live(&t.outputs);
        let reads_q1 = t
            .graph
            .nodes()
            .iter()
            .zip(&live)
            .any(|(n, l)| *l && *n == kanegen::codegen::sym::Node::Input { arg: 0, index: 0 });
        assert!(!reads_q1, "{} reads q[0]", f.name());
    }
    // And in the checked-in generated source: no sin_cos(q[0]) outside the kinematics.
    let src = include_str!("../ur10-generated/snapshot/ur10.rs");
    for name in ["torques", "gravity", "mass_matrix", "bias", "forward_dynamics"] {
        let bodies: Vec<&str> = src.split(&format!("pub fn {name}(")).skip(1).collect();
        assert_eq!(bodies.len(), 2, "{name}: expected an f64 and an f32 version in the snapshot");
        for body in bodies {
            let body = &body[..body.find("\n}").unwrap_or(body.len())];
            assert!(!body.contains("q[0]"), "{name} mentions q[0]");
            assert!(body.contains("q[1]"), "{name} should read q[1]");
        }
    }
}

/// The UR10 built in `k` from the README's *modified* D-H table, an
/// independent description that this project's code did not produce.
fn k_chain() -> k::SerialChain<f64> {
    use k::nalgebra::{Translation3, UnitQuaternion, Vector3};
    let alpha = [0.0, FRAC_PI_2, 0.0, 0.0, FRAC_PI_2, -FRAC_PI_2];
    let a = [0.0, 0.0, -0.612, -0.5723, 0.0, 0.0];
    let d = [0.1273, 0.0, 0.0, 0.163941, 0.1157, 0.0922];
    let nodes: Vec<k::Node<f64>> = (0..6)
        .map(|i| {
            // Rot_x(α) · Trans_x(a) · Trans_z(d), then the joint about z.
            let rot = UnitQuaternion::from_axis_angle(&Vector3::x_axis(), alpha[i]);
            let trans = rot * Vector3::new(a[i], 0.0, d[i]);
            k::NodeBuilder::new()
                .name(&format!("j{}", i + 1))
                .translation(Translation3::from(trans))
                .rotation(rot)
                .joint_type(k::JointType::Rotational { axis: Vector3::z_axis() })
                .into_node()
        })
        .collect();
    for w in nodes.windows(2) {
        w[1].set_parent(&w[0]);
    }
    k::SerialChain::new_unchecked(k::Chain::from_root(nodes[0].clone()))
}

#[test]
fn kinematics_agree_with_the_k_crate() {
    let chain = k_chain();
    let mut rng = Rng::new(21);
    let (mut fk_err, mut jac_err) = (0.0f64, 0.0f64);
    for _ in 0..1000 {
        let q = rng.vec6(PI);
        chain.set_joint_positions(&q).unwrap();
        chain.update_transforms();
        let end = chain.end_transform().to_homogeneous();
        let jac = k::jacobian(&chain);
        let t = ur10::forward_kinematics(&q);
        let j = ur10::jacobian(&q);
        for r in 0..4 {
            for c in 0..4 {
                fk_err = fk_err.max((t[r][c] - end[(r, c)]).abs());
            }
        }
        for r in 0..6 {
            for c in 0..6 {
                jac_err = jac_err.max((j[r][c] - jac[(r, c)]).abs());
            }
        }
    }
    eprintln!("vs k: forward kinematics {fk_err:.2e}, jacobian {jac_err:.2e} (max abs)");
    assert!(fk_err < 1e-12, "forward kinematics vs k: {fk_err:e}");
    assert!(jac_err < 1e-12, "jacobian vs k: {jac_err:e}");
}

#[test]
fn jacobian_is_derivative_of_forward_kinematics() {
    let mut rng = Rng::new(22);
    let h = 1e-6;
    for _ in 0..200 {
        let q = rng.vec6(PI);
        let j = ur10::jacobian(&q);
        for c in 0..6 {
            let (mut up, mut down) = (q, q);
            up[c] += h;
            down[c] -= h;
            let (tu, td) = (ur10::forward_kinematics(&up), ur10::forward_kinematics(&down));
            for r in 0..3 {
                let v = (tu[r][3] - td[r][3]) / (2.0 * h);
                assert!((v - j[r][c]).abs() < 1e-8, "∂p/∂q mismatch at ({r}, {c})");
            }
            // ω: skew part of Ṙ Rᵀ.
            let t = ur10::forward_kinematics(&q);
            let rd = |a: usize, b: usize| (tu[a][b] - td[a][b]) / (2.0 * h);
            let w = |a: usize, b: usize| (0..3).map(|k| rd(a, k) * t[b][k]).sum::<f64>();
            let omega = [w(2, 1), w(0, 2), w(1, 0)];
            for r in 0..3 {
                assert!((omega[r] - j[r + 3][c]).abs() < 1e-8, "ω mismatch at ({r}, {c})");
            }
        }
    }
}

#[test]
fn modified_table_gives_the_same_arm() {
    use kanegen::codegen::{Convention, DhParams};
    let alpha = [0.0, FRAC_PI_2, 0.0, 0.0, FRAC_PI_2, -FRAC_PI_2];
    let a = [0.0, 0.0, -0.612, -0.5723, 0.0, 0.0];
    let standard = Robot::ur10();
    let mut modified = standard.clone();
    for (i, j) in modified.joints.iter_mut().enumerate() {
        let std_alpha = standard.joints[i].dh.alpha;
        let std_a = standard.joints[i].dh.a;
        j.dh = DhParams { convention: Convention::Modified, a: a[i], alpha: alpha[i], d: j.dh.d, theta: 0.0 };
        // c' = Rot_x(α_i) c + (a_i, 0, 0); I' = R I Rᵀ (README).
        let r = kanegen::codegen::math::Iso::rot_x(std_alpha);
        let c = r.rotate(j.link.com);
        j.link.com = [c[0] + std_a, c[1], c[2]];
        j.link.inertia = kanegen::codegen::math::rotate_inertia(&r.rot, j.link.inertia);
    }
    let (ms, mm) = (Config::new(standard).multibody().unwrap(), Config::new(modified).multibody().unwrap());
    let mut rng = Rng::new(23);
    for _ in 0..500 {
        let (q, qd, qdd) = state(&mut rng);
        let e = rel_err(&algo::rnea(&mm, &q, &qd, &qdd), &algo::rnea(&ms, &q, &qd, &qdd), 1.0);
        assert!(e < 1e-12, "torques, modified vs standard: {e:e}");
        let e = rel_err(&flat(&algo::forward_kinematics(&mm, &q)), &flat(&algo::forward_kinematics(&ms, &q)), 1.0);
        assert!(e < 1e-12, "flange, modified vs standard: {e:e}");
    }
}

fn ur10_with(edit: impl FnOnce(&mut Robot)) -> Result<(), ModelError> {
    let mut r = Robot::ur10();
    edit(&mut r);
    r.validate()
}

#[test]
fn bad_models_give_typed_errors() {
    assert!(matches!(
        ur10_with(|r| r.joints.clear()),
        Err(ModelError::NoJoints { robot }) if robot == "ur10"
    ));
    let e = ur10_with(|r| r.joints[2].dh.a = f64::NAN).unwrap_err();
    assert!(
        matches!(&e, ModelError::NonFinite { joint, index: 3, field, .. } if joint == "elbow" && field == "dh.a"),
        "{e}"
    );
    assert!(e.to_string().contains("joint 3 (`elbow`): dh.a is not finite"), "{e}");
    let e = ur10_with(|r| r.joints[0].link.com[1] = f64::INFINITY).unwrap_err();
    assert!(matches!(&e, ModelError::NonFinite { index: 1, field, .. } if field == "link.com[1]"), "{e}");
    let e = ur10_with(|r| r.gravity[2] = f64::NAN).unwrap_err();
    assert!(matches!(&e, ModelError::NonFinite { field, .. } if field == "gravity[2]"), "{e}");
    // One rule for every description: a massless link is allowed (its
    // mass matrix is checked when forward dynamics is generated), a
    // negative mass is not.
    assert_eq!(ur10_with(|r| r.joints[4].link.mass = 0.0), Ok(()));
    let e = ur10_with(|r| r.joints[4].link.mass = -1.0).unwrap_err();
    assert!(
        matches!(&e, ModelError::Link { joint, index: 5, source: LinkError::NegativeMass(_) } if joint == "wrist2"),
        "{e}"
    );
    // Negative definite, and indefinite through a large product of inertia.
    for edit in
        [|r: &mut Robot| r.joints[1].link.inertia[0] = -0.02814, |r: &mut Robot| r.joints[1].link.inertia[2] = 0.5]
    {
        let e = ur10_with(edit).unwrap_err();
        assert!(matches!(&e, ModelError::Link { index: 2, source: LinkError::NotPositiveSemiDefinite(_), .. }), "{e}");
    }
    // Positive definite but physically impossible: Izz > Ixx + Iyy.
    let e = ur10_with(|r| r.joints[5].link.inertia = [0.0004, 0.0, 0.0, 0.0004, 0.0, 0.001]).unwrap_err();
    assert!(
        matches!(&e, ModelError::Link { joint, index: 6, source: LinkError::TriangleInequality(_) } if joint == "wrist3"),
        "{e}"
    );
    assert!(e.to_string().contains("triangle inequality"), "{e}");
    let e = ur10_with(|r| r.joints[0].limits.position = Some([1.0, -1.0])).unwrap_err();
    assert!(matches!(&e, ModelError::BadLimit { index: 1, source, .. } if source.field == "position"), "{e}");
    let e = ur10_with(|r| r.joints[0].limits.torque = Some(-3.0)).unwrap_err();
    assert!(matches!(&e, ModelError::BadLimit { source, .. } if source.field == "torque"), "{e}");
    // The constructor validates too.
    assert!(matches!(Robot::new("empty", [0.0, 0.0, -9.81], vec![]), Err(ModelError::NoJoints { .. })));
    let ur10 = Robot::ur10();
    assert_eq!(Robot::new("ur10", ur10.gravity, ur10.joints.clone()).unwrap(), ur10);
    // Generation reports the same error instead of panicking.
    let mut bad = Robot::ur10();
    bad.joints[3].link.mass = -2.0;
    let err = kanegen::codegen::Config::new(bad).generate().unwrap_err();
    assert!(err.to_string().contains("joint 4 (`wrist1`): link mass must be ≥ 0 kg, got -2"), "{err}");
}
