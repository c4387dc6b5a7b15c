//! The UR10 against values anyone can check by hand, against an
//! independent kinematics library (`k`), its structure (no dependence on
//! q1), and the typed errors for bad models.
use crate::common;

use common::*;
use kanegen::codegen::{algo, trace, Config, Fault, Function, LinkError, ModelError, Robot};
use kanegen::ur10;
use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

#[test]
fn flange_at_zero_pose() {
    // docs/ur10-model.md: q = 0 → flange at (−1.1843, −0.256141, 0.0116) m.
    let t = ur10::forward_kinematics(&[0.0; 6]);
    let want = [-1.1843, -0.256141, 0.0116];
    for k in 0..3 {
        assert!((t[k][3] - want[k]).abs() < 1e-12, "flange {k}: {} vs {}", t[k][3], want[k]);
    }
    assert_eq!(t[3], [0.0, 0.0, 0.0, 1.0]);
}

#[test]
fn gravity_vectors_from_the_model_page() {
    // Given to 3 decimals in docs/ur10-model.md.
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
    // And in the checked-in generated source: no q[0] outside the kinematics.
    let src = include_str!("../ur10-generated/snapshot/ur10.rs");
    if let Err(e) = check_q_reads(src) {
        panic!("ur10-generated/snapshot/ur10.rs: {e}");
    }
}

/// The generated functions that must not read `q[0]` (and must read `q[1]`).
const DYNAMICS: [&str; 5] = ["torques", "gravity", "mass_matrix", "bias", "forward_dynamics"];
/// The generated functions that must read `q[0]`: they show the search works.
const KINEMATICS: [&str; 2] = ["forward_kinematics", "jacobian"];

/// Every `fn` item of `items` and of the inline modules among them, as
/// `(module path, name, body tokens)`; the top level's path is `""`.
fn fn_bodies(items: &[syn::Item], module: &str, out: &mut Vec<(String, String, proc_macro2::TokenStream)>) {
    use quote::ToTokens;
    for item in items {
        match item {
            syn::Item::Fn(f) => out.push((module.to_string(), f.sig.ident.to_string(), f.block.to_token_stream())),
            syn::Item::Mod(m) => {
                if let Some((_, inner)) = &m.content {
                    let path = if module.is_empty() { m.ident.to_string() } else { format!("{module}::{}", m.ident) };
                    fn_bodies(inner, &path, out);
                }
            }
            _ => {}
        }
    }
}

/// Whether `tokens` contain the expression `q[index]` (the identifier `q`
/// followed by a bracket group holding just the literal `index`), at any depth.
fn reads_q(tokens: proc_macro2::TokenStream, index: usize) -> bool {
    use proc_macro2::{Delimiter, TokenTree};
    let trees: Vec<TokenTree> = tokens.into_iter().collect();
    let indexes = |t: &TokenTree| match t {
        TokenTree::Group(g) if g.delimiter() == Delimiter::Bracket => {
            let inner: Vec<TokenTree> = g.stream().into_iter().collect();
            matches!(inner.as_slice(), [TokenTree::Literal(l)] if l.to_string() == index.to_string())
        }
        _ => false,
    };
    trees.windows(2).any(|w| matches!(&w[0], TokenTree::Ident(i) if i == "q") && indexes(&w[1]))
        || trees.iter().any(|t| matches!(t, TokenTree::Group(g) if reads_q(g.stream(), index)))
}

/// Parses a generated file and checks, on each function's own body, that the
/// dynamics functions never read `q[0]` but read `q[1]`, and that the
/// kinematics read `q[0]`; each function must be there once at the top level
/// and once in `pub mod f32`.
fn check_q_reads(src: &str) -> Result<(), String> {
    let file = syn::parse_file(src).map_err(|e| format!("does not parse: {e}"))?;
    let mut fns = Vec::new();
    fn_bodies(&file.items, "", &mut fns);
    for module in ["", "f32"] {
        let at = if module.is_empty() { "top level" } else { module };
        for name in DYNAMICS.iter().chain(&KINEMATICS) {
            let bodies: Vec<_> = fns.iter().filter(|(m, n, _)| m == module && n == name).collect();
            let [(_, _, body)] = bodies.as_slice() else {
                return Err(format!("{at}: {} `fn {name}`, expected 1", bodies.len()));
            };
            let (q0, q1) = (reads_q(body.clone(), 0), reads_q(body.clone(), 1));
            if DYNAMICS.contains(name) && q0 {
                return Err(format!("{at}: `{name}` reads q[0]"));
            }
            if DYNAMICS.contains(name) && !q1 {
                return Err(format!("{at}: `{name}` does not read q[1]"));
            }
            if KINEMATICS.contains(name) && !q0 {
                return Err(format!("{at}: `{name}` does not read q[0]"));
            }
        }
    }
    Ok(())
}

#[test]
fn q_read_check_catches_doctored_sources() {
    let src = include_str!("../ur10-generated/snapshot/ur10.rs");
    // An f32 dynamics function that reads q[0]: insert a read at the top of
    // `f32::gravity`'s body.
    let f32_at = src.find("pub mod f32 {").unwrap();
    let gravity_at = f32_at + src[f32_at..].find("pub fn gravity(").unwrap();
    let body_at = gravity_at + src[gravity_at..].find('{').unwrap() + 1;
    let doctored = format!("{} let _ = q[0]; {}", &src[..body_at], &src[body_at..]);
    assert_eq!(check_q_reads(&doctored), Err("f32: `gravity` reads q[0]".to_string()));
    // The same read in the f64 version.
    let gravity_at = src.find("pub fn gravity(").unwrap();
    let body_at = gravity_at + src[gravity_at..].find('{').unwrap() + 1;
    let doctored = format!("{} let _ = q[0]; {}", &src[..body_at], &src[body_at..]);
    assert_eq!(check_q_reads(&doctored), Err("top level: `gravity` reads q[0]".to_string()));
    // A small module where f32 `torques` reads only q[2] but the functions
    // after it read q[1]: searching up to the next "\n}" would have seen
    // their q[1]; the body alone does not.
    let f = |name: &str, read: &str| format!("pub fn {name}(q: &[f64; 6]) -> f64 {{ {read} }}\n");
    let mut small = String::new();
    for module in ["", "f32"] {
        let mut items = String::new();
        for name in KINEMATICS {
            items += &f(name, "q[0] + q[1]");
        }
        for name in DYNAMICS {
            items += &f(name, if module == "f32" && name == "torques" { "q[2]" } else { "q[1]" });
        }
        small += &if module.is_empty() { items } else { format!("pub mod f32 {{\n{items}}}\n") };
    }
    assert_eq!(check_q_reads(&small), Err("f32: `torques` does not read q[1]".to_string()));
    assert_eq!(check_q_reads(&small.replace("q[2]", "q[1]")), Ok(()));
    // `qd[0]` and `q[0 + 1]` are not `q[0]`; `q[0]` inside a nested block is.
    let reads = |s: &str| reads_q(s.parse().unwrap(), 0);
    assert!(!reads("{ qd[0] + x.q[10] }"));
    assert!(reads("{ { let (s, c) = sin_cos(q[0]); } }"));
    // A missing function is reported, not skipped.
    let missing = small.replace("q[2]", "q[1]").replacen("pub fn bias(", "pub fn bias2(", 1);
    assert_eq!(check_q_reads(&missing), Err("top level: 0 `fn bias`, expected 1".to_string()));
}

/// The UR10 built in `k` from the *modified* D-H table of
/// `docs/ur10-model.md`, an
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
    // For this arm the modified table is the standard one shifted down a row (a6 = α6 = 0).
    for i in 0..6 {
        let (prev_alpha, prev_a) =
            if i == 0 { (0.0, 0.0) } else { (standard.joints[i - 1].dh.alpha, standard.joints[i - 1].dh.a) };
        assert_eq!((alpha[i], a[i]), (prev_alpha, prev_a), "modified row {}", i + 1);
    }
    assert_eq!((standard.joints[5].dh.alpha, standard.joints[5].dh.a), (0.0, 0.0));
    let mut modified = standard.clone();
    for (i, j) in modified.joints.iter_mut().enumerate() {
        let std_alpha = standard.joints[i].dh.alpha;
        let std_a = standard.joints[i].dh.a;
        j.dh = DhParams { convention: Convention::Modified, a: a[i], alpha: alpha[i], d: j.dh.d, theta: 0.0 };
        // c' = Rot_x(α_i) c + (a_i, 0, 0); I' = R I Rᵀ (docs/ur10-model.md).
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

/// Errata 1 and 2 of `docs/ur10-model.md`, measured.
#[test]
fn paper_errata_1_and_2_move_the_flange() {
    use kanegen::codegen::Convention;
    let standard = Config::new(Robot::ur10()).multibody().unwrap();
    let flange = |mb: &kanegen::codegen::MultiBody, q: &[f64; 6]| {
        let t = algo::forward_kinematics(mb, q);
        [t[0][3], t[1][3], t[2][3]]
    };
    let dist = |a: [f64; 3], b: [f64; 3]| (0..3).map(|k| (a[k] - b[k]).powi(2)).sum::<f64>().sqrt();
    // 1. Table I's α5 = +90°: the flange moves by 2·d6 = 184.4 mm in every pose.
    let mut flipped = Robot::ur10();
    flipped.joints[4].dh.alpha = FRAC_PI_2;
    let flipped = Config::new(flipped).multibody().unwrap();
    // 2. Row i's a_i, α_i put into equation (1) (modified D-H) as a_{i−1}, α_{i−1}.
    let mut mixed = Robot::ur10();
    for j in &mut mixed.joints {
        j.dh.convention = Convention::Modified;
    }
    let mixed = Config::new(mixed).multibody().unwrap();
    let e0 = dist(flange(&mixed, &[0.0; 6]), flange(&standard, &[0.0; 6]));
    assert!((e0 - 0.1925).abs() < 5e-5, "mixed-up table at q = 0: {e0}");
    let mut rng = Rng::new(24);
    let mut worst = 0.0f64;
    for _ in 0..1000 {
        let q = rng.vec6(PI);
        let d = dist(flange(&flipped, &q), flange(&standard, &q));
        assert!((d - 0.1844).abs() < 1e-12, "α5 = +90°: flange moved by {d}");
        worst = worst.max(dist(flange(&mixed, &q), flange(&standard, &q)));
    }
    assert!(worst > 2.0, "mixed-up table: worst flange error {worst}");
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
        matches!(&e, ModelError::Joint { joint, index: 3, fault: Fault::NonFinite { field, .. } } if joint == "elbow" && field == "dh.a"),
        "{e}"
    );
    assert!(e.to_string().contains("joint 3 (`elbow`): dh.a is not finite"), "{e}");
    let e = ur10_with(|r| r.joints[0].link.com[1] = f64::INFINITY).unwrap_err();
    assert!(
        matches!(&e, ModelError::Joint { index: 1, fault: Fault::NonFinite { field, .. }, .. } if field == "link.com[1]"),
        "{e}"
    );
    let e = ur10_with(|r| r.gravity[2] = f64::NAN).unwrap_err();
    assert!(matches!(&e, ModelError::Gravity { field, .. } if field == "gravity[2]"), "{e}");
    // One rule for every description: a massless link is allowed (its
    // mass matrix is checked when forward dynamics is generated), a
    // negative mass is not.
    assert_eq!(ur10_with(|r| r.joints[4].link.mass = 0.0), Ok(()));
    let e = ur10_with(|r| r.joints[4].link.mass = -1.0).unwrap_err();
    assert!(
        matches!(&e, ModelError::Joint { joint, index: 5, fault: Fault::Link(LinkError::NegativeMass(_)) } if joint == "wrist2"),
        "{e}"
    );
    // Negative definite, and indefinite through a large product of inertia.
    for edit in
        [|r: &mut Robot| r.joints[1].link.inertia[0] = -0.02814, |r: &mut Robot| r.joints[1].link.inertia[2] = 0.5]
    {
        let e = ur10_with(edit).unwrap_err();
        assert!(
            matches!(&e, ModelError::Joint { index: 2, fault: Fault::Link(LinkError::NotPositiveSemiDefinite(_)), .. }),
            "{e}"
        );
    }
    // Positive definite but physically impossible: Izz > Ixx + Iyy.
    let e = ur10_with(|r| r.joints[5].link.inertia = [0.0004, 0.0, 0.0, 0.0004, 0.0, 0.001]).unwrap_err();
    assert!(
        matches!(&e, ModelError::Joint { joint, index: 6, fault: Fault::Link(LinkError::TriangleInequality(_)) } if joint == "wrist3"),
        "{e}"
    );
    assert!(e.to_string().contains("triangle inequality"), "{e}");
    let e = ur10_with(|r| r.joints[0].limits.position = Some([1.0, -1.0])).unwrap_err();
    assert!(matches!(&e, ModelError::Joint { index: 1, fault: Fault::Limit(l), .. } if l.field == "position"), "{e}");
    let e = ur10_with(|r| r.joints[0].limits.torque = Some(-3.0)).unwrap_err();
    assert!(matches!(&e, ModelError::Joint { fault: Fault::Limit(l), .. } if l.field == "torque"), "{e}");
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
