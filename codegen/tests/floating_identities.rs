//! The floating base's identities on `tests/data/floating/tree.urdf` and on
//! seeded random floating trees (1 to 12 joints, revolute and prismatic,
//! rotated origins and skew axes, fixed joints carrying mass, some onto
//! the base, joint friction and armature): generated (the traced graph,
//! which the printer prints node for node) = recursive, τ = M v̇ + b,
//! forward ∘ inverse = identity, M symmetric positive definite and
//! independent of the base pose, the free fall, `integrate` /
//! `difference` round trips, and `jacobian` against central differences of
//! `forward_kinematics` along `integrate` (the derivatives and `Ṁ − 2C`
//! skew: `floating_derivatives.rs`). Also the ways to load a floating base
//! and the errors for what it does not have.

use crate::common::random_tree;

use kanegen_codegen::{algo, trace, Config, Error, Function, MultiBody};
use random_tree::{rel_err, state};

/// A random floating tree of `n` moving joints ([`random_tree::random_tree`]).
fn random_tree(seed: u64, n: usize) -> MultiBody {
    random_tree::random_tree(seed, n, true)
}

const TREE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/floating/tree.urdf");
const TREE_WORLD: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/floating/tree_world.urdf");
/// The floating-base functions and the tolerance of each against the reference.
const FUNCTIONS: [(Function, f64); 10] = [
    (Function::ForwardKinematics, 1e-12),
    (Function::Jacobian, 1e-12),
    (Function::Torques, 1e-12),
    (Function::Gravity, 1e-12),
    (Function::Bias, 1e-12),
    (Function::MassMatrix, 1e-12),
    (Function::MassMatrixInverse, 1e-9),
    (Function::ForwardDynamics, 1e-9),
    (Function::Integrate, 1e-12),
    (Function::Difference, 1e-12),
];

fn mat_vec(m: &[Vec<f64>], v: &[f64]) -> Vec<f64> {
    m.iter().map(|r| r.iter().zip(v).map(|(a, b)| a * b).sum()).collect()
}

/// Every identity at one robot and state.
fn check(mb: &MultiBody, seed: u64) {
    let (q, v, a, tau) = state(mb, seed);
    let nv = mb.nv();
    // Generated (the graph) = recursive.
    let dt = [0.3];
    let (q1, ..) = state(mb, seed ^ 1);
    for (f, tol) in FUNCTIONS {
        let args: Vec<&[f64]> = f
            .args()
            .iter()
            .map(|n| match *n {
                "q" | "q0" => q.as_slice(),
                "q1" => q1.as_slice(),
                "qd" => v.as_slice(),
                "qdd" => a.as_slice(),
                "tau" => tau.as_slice(),
                _ => dt.as_slice(),
            })
            .collect();
        let t = trace::trace(mb, f);
        let (got, want) = (t.eval(&args), f.reference(mb, &args));
        assert_eq!(got.len(), want.len(), "{}", f.name());
        assert!(rel_err(&got, &want) < tol, "seed {seed}: {}: {:e}", f.name(), rel_err(&got, &want));
    }
    let m = algo::floating::mass_matrix(mb, &q);
    let b = algo::root::bias(mb, &q, &v);
    let t = algo::floating::rnea(mb, &q, &v, &a);
    // τ = M v̇ + b.
    let mab: Vec<f64> = mat_vec(&m, &a).iter().zip(&b).map(|(x, y)| x + y).collect();
    assert!(rel_err(&t, &mab) < 1e-11, "seed {seed}: τ = M v̇ + b: {:e}", rel_err(&t, &mab));
    // M: symmetric, positive definite, the inertia RNEA sees, and
    // independent of the base pose.
    let (_, d, _) = algo::ldlt(&m);
    assert!(d.iter().all(|d| *d > 0.0), "seed {seed}: pivots {d:?}");
    let zeros = vec![0.0; nv];
    let g = algo::root::gravity(mb, &q);
    let mut moved = q.clone();
    moved[..7].copy_from_slice(&[3.0, -2.0, 1.0, 0.5, 0.5, -0.5, 0.5]);
    let m_moved = algo::floating::mass_matrix(mb, &moved);
    for j in 0..nv {
        let e: Vec<f64> = (0..nv).map(|k| f64::from(u8::from(k == j))).collect();
        let col: Vec<f64> = algo::floating::rnea(mb, &q, &zeros, &e).iter().zip(&g).map(|(t, g)| t - g).collect();
        let mj: Vec<f64> = m.iter().map(|r| r[j]).collect();
        assert!(rel_err(&col, &mj) < 1e-12, "seed {seed}: column {j} of M against RNEA");
        for i in 0..nv {
            assert_eq!(m[i][j], m[j][i], "seed {seed}: M symmetric at ({i}, {j})");
            assert!((m_moved[i][j] - m[i][j]).abs() < 1e-12 * m[0][0], "seed {seed}: M depends on the base pose");
        }
    }
    // Forward ∘ inverse = identity: the accelerations of τ give back [0; τ].
    let vd = algo::floating::forward_dynamics(mb, &q, &v, &tau);
    let back = algo::floating::rnea(mb, &q, &v, &vd);
    let want: Vec<f64> = [0.0; 6].into_iter().chain(tau.iter().copied()).collect();
    assert!(rel_err(&back, &want) < 1e-9, "seed {seed}: rnea(forward_dynamics) {:e}", rel_err(&back, &want));
    // Free fall: at rest with τ = 0 every body falls with g, the base's
    // spatial acceleration is Rᵀ g, the joints' zero.
    let fall = algo::floating::forward_dynamics(mb, &q, &zeros, &vec![0.0; mb.nu()]);
    let r = algo::floating::base_rotation(&q);
    let rtg: Vec<f64> = (0..3).map(|k| (0..3).map(|i| r.0[i][k] * mb.gravity[i]).sum()).collect();
    let expected: Vec<f64> = rtg.into_iter().chain(std::iter::repeat_n(0.0, nv - 3)).collect();
    assert!(rel_err(&fall, &expected) < 1e-9, "seed {seed}: free fall {fall:?}");
    // The Jacobian moves the tip as `forward_kinematics` along `integrate`
    // does: central differences of the tip position and orientation.
    let h = 1e-6;
    let fk = |t: f64| algo::floating::forward_kinematics(mb, &algo::floating::integrate(&q, &v, &t));
    let (plus, minus, now) = (fk(h), fk(-h), fk(0.0));
    let jac = algo::floating::jacobian(mb, &q);
    let jv: Vec<f64> = jac.iter().map(|row| row.iter().zip(&v).map(|(a, b)| a * b).sum()).collect();
    // ω× = Ṙ Rᵀ.
    let rdot = |i: usize, j: usize| (plus[i][j] - minus[i][j]) / (2.0 * h);
    let w = |i: usize, j: usize| (0..3).map(|k| rdot(i, k) * now[j][k]).sum::<f64>();
    let numeric: Vec<f64> =
        (0..3).map(|i| (plus[i][3] - minus[i][3]) / (2.0 * h)).chain([w(2, 1), w(0, 2), w(1, 0)]).collect();
    assert!(rel_err(&jv, &numeric) < 1e-7, "seed {seed}: J v against FK: {:e}", rel_err(&jv, &numeric));
    // integrate / difference.
    let step = algo::floating::integrate(&q, &v, &1.0);
    let back = algo::floating::difference(&q, &step);
    assert!(rel_err(&back, &v) < 1e-12, "seed {seed}: difference(q, integrate(q, v)) = v: {:e}", rel_err(&back, &v));
    assert_eq!(algo::floating::integrate(&q, &zeros, &0.7), q, "integrate(q, 0) = q");
    assert!(algo::floating::difference(&q, &q).iter().all(|x| x.abs() < 1e-15), "difference(q, q) = 0");
    let there = algo::floating::integrate(&q, &algo::floating::difference(&q, &q1), &1.0);
    // The quaternion up to its sign.
    let sign = if there[6] * q1[6] < 0.0 { -1.0 } else { 1.0 };
    let there: Vec<f64> =
        there.iter().enumerate().map(|(k, x)| if (3..7).contains(&k) { sign * x } else { *x }).collect();
    assert!(
        rel_err(&there, &q1) < 1e-12,
        "seed {seed}: integrate(q, difference(q, q1)) = q1: {:e}",
        rel_err(&there, &q1)
    );
}

#[test]
fn identities_on_the_tree() {
    let mb = Config::from_file(TREE).floating_base(true).multibody().unwrap();
    for seed in 0..20 {
        check(&mb, seed);
    }
    // The base body is the base link with its fixed IMU: 5 + 0.3 kg, and
    // M's top-left entry is the whole robot's mass.
    let total: f64 = 5.3 + mb.bodies.iter().map(|b| b.link.mass).sum::<f64>();
    let (q, ..) = state(&mb, 0);
    assert!((algo::floating::mass_matrix(&mb, &q)[0][0] - total).abs() < 1e-12);
}

#[test]
fn identities_on_random_floating_trees() {
    for seed in 0..48u64 {
        let n = 1 + (seed % 12) as usize;
        check(&random_tree(seed, n), seed);
    }
}

#[test]
fn a_floating_joint_at_the_root_is_the_flag() {
    let flag = Config::from_file(TREE).floating_base(true).multibody().unwrap();
    let joint = Config::from_file(TREE_WORLD).multibody().unwrap();
    assert!(joint.is_floating());
    assert_eq!(joint.bodies, flag.bodies);
    assert_eq!(joint.root, flag.root);
    // A floating base body must be a rigid body: the error names the file, line and link.
    let bad = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/floating/bad_base_mass.urdf");
    let msg = Config::from_file(bad).multibody().unwrap_err().to_string();
    assert!(msg.ends_with("bad_base_mass.urdf:8: link `base`: mass must be ≥ 0 kg, got -2"), "{msg}");
    // Without the flag the tree is fixed, as before, and its base link's mass ignored.
    let fixed = Config::from_file(TREE).tip("shank_a").multibody().unwrap();
    assert!(!fixed.is_floating() && fixed.nq() == 5 && fixed.nv() == 5);
}

#[test]
fn a_floating_base_generates_its_functions_and_names_the_others() {
    let g = Config::from_file(TREE).floating_base(true).generate().unwrap();
    let names: Vec<&str> = g.op_counts.iter().map(|(f, _)| f.name()).collect();
    assert_eq!(
        names,
        [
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
            "integrate",
            "difference"
        ]
    );
    let left_out = g.left_out.unwrap();
    assert!(left_out.contains("regressor") && left_out.contains("not for a floating base yet"), "{left_out}");
    assert!(g.code.contains("pub fn torques(q: &[f64; 12], qd: &[f64; 11], qdd: &[f64; 11]) -> [f64; 11]"));
    assert!(g.code.contains("pub fn forward_dynamics(q: &[f64; 12], qd: &[f64; 11], tau: &[f64; 5]) -> [f64; 11]"));
    assert!(g.code.contains("pub fn integrate(q: &[f64; 12], qd: &[f64; 11], dt: f64) -> [f64; 12]"));
    assert!(g.code.contains("pub const NU: usize = 5;"));
    for f in [Function::Regressor, Function::TorquesWithPayload, Function::InverseKinematics, Function::KaneTorques] {
        let err = Config::from_file(TREE).floating_base(true).functions(&[f]).generate().unwrap_err();
        assert!(matches!(err, Error::Description(_)), "{err}");
        let msg = err.to_string();
        assert!(msg.contains(f.name()) && msg.contains("not for a floating base yet"), "{msg}");
    }
    let err = Config::from_file(TREE).tip("shank_a").functions(&[Function::Integrate]).generate().unwrap_err();
    assert!(err.to_string().contains("`integrate`: only for a floating base"), "{err}");
    // C: the sizes and the scalar `dt`.
    let c = Config::from_file(TREE).floating_base(true).lang(kanegen_codegen::Lang::C).generate().unwrap();
    let h = c.header.unwrap();
    assert!(h.contains("#define FLOATING_TREE_NQ 12") && h.contains("#define FLOATING_TREE_NV 11"), "{h}");
    assert!(h.contains("const double qd[11], double dt, double q_next[12]"), "{h}");
}
