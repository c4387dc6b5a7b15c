//! The floating base's derivative rows (`torques_derivatives`,
//! `forward_dynamics_derivatives`, `coriolis_matrix`, `jacobian_dot`,
//! `jacobian_dot_qd`, `all_terms`) on `tests/data/floating/tree.urdf`,
//! `robots/solo12.urdf` and seeded random floating trees of up to 30
//! joints (friction and armature included):
//!
//! - against central differences on the manifold, `q` perturbed by
//!   `integrate(q, ±h e_j, 1)` and `v` by `±h e_j`, `h = 1e-5`, to 1e-6
//!   relative to the largest entry of the matrix (or 1), 1e-5 for those of
//!   `v̇` (through `M⁻¹`);
//! - `∂τ/∂v̇ = M` (1e-12), `M ∂v̇/∂τ = [0; I]` (1e-10);
//! - `Ṁ − 2C` skew (1e-11 of the largest `|Ṁ|`, or 1), with `Ṁ` the
//!   derivative of `M` along `v` (dual numbers along
//!   `tangent_vector(q, v)`, itself checked against central differences
//!   along `integrate(q, ±h v, 1)`), and `C v = b − g − friction` (1e-12);
//! - `jacobian_dot_qd = jacobian_dot · v` (1e-12) and `jacobian_dot`
//!   against central differences of `jacobian` along the motion;
//! - generated = recursive: the traced graph (which the printer prints node
//!   for node) against the `f64` reference, 1e-12 (1e-9 through the LDLᵀ).
//!
//! Pinocchio's values: `floating_derivatives_pinocchio.rs`.

use crate::common::random_tree;

use crate::common::reference_values::nan_max;
use kanegen_codegen::differentiate::Differentiable;
use kanegen_codegen::{algo, trace, Config, Function, MultiBody};
use random_tree::{rel_err, state};

/// A random floating tree of `n` moving joints ([`random_tree::random_tree`]).
fn random_tree(seed: u64, n: usize) -> MultiBody {
    random_tree::random_tree(seed, n, true)
}

const TREE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/floating/tree.urdf");
const SOLO12: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/solo12.urdf");
const H: f64 = 1e-5;
/// Central differences of `τ`, `Ṁ` and `J`, relative to the largest entry.
const CENTRAL: f64 = 1e-6;
/// Central differences of `v̇`: through `M⁻¹`, whose entries reach 1e4 on
/// Solo12's light lower legs, so the rounding of `v̇` over `2h` is larger.
const CENTRAL_FD: f64 = 1e-5;

type Matrix = Vec<Vec<f64>>;

fn flat(m: &[Vec<f64>]) -> Vec<f64> {
    m.concat()
}

fn column(m: &[Vec<f64>], j: usize) -> Vec<f64> {
    m.iter().map(|r| r[j]).collect()
}

fn mat_vec(m: &[Vec<f64>], v: &[f64]) -> Vec<f64> {
    m.iter().map(|r| r.iter().zip(v).map(|(a, b)| a * b).sum()).collect()
}

fn unit(n: usize, k: usize) -> Vec<f64> {
    (0..n).map(|i| f64::from(u8::from(i == k))).collect()
}

fn scaled(v: &[f64], s: f64) -> Vec<f64> {
    v.iter().map(|x| x * s).collect()
}

/// `(f(x + h) − f(x − h)) / 2h` of two evaluations.
fn central(plus: &[f64], minus: &[f64]) -> Vec<f64> {
    plus.iter().zip(minus).map(|(p, m)| (p - m) / (2.0 * H)).collect()
}

/// `∂f/∂q` by central differences on the manifold: column j from
/// `f(integrate(q, ±h e_j, 1))`.
fn d_dq(mb: &MultiBody, q: &[f64], f: &dyn Fn(&[f64]) -> Vec<f64>) -> Matrix {
    let columns: Vec<Vec<f64>> = (0..mb.nv())
        .map(|j| {
            let at = |s: f64| f(&algo::floating::integrate(q, &scaled(&unit(mb.nv(), j), s), &1.0));
            central(&at(H), &at(-H))
        })
        .collect();
    (0..columns[0].len()).map(|i| columns.iter().map(|c| c[i]).collect()).collect()
}

/// `∂f/∂v` by central differences.
fn d_dv(v: &[f64], f: &dyn Fn(&[f64]) -> Vec<f64>) -> Matrix {
    let columns: Vec<Vec<f64>> = (0..v.len())
        .map(|j| {
            let at =
                |s: f64| f(&v.iter().enumerate().map(|(k, x)| x + if k == j { s } else { 0.0 }).collect::<Vec<_>>());
            central(&at(H), &at(-H))
        })
        .collect();
    (0..columns[0].len()).map(|i| columns.iter().map(|c| c[i]).collect()).collect()
}

#[track_caller]
fn close(what: &str, got: &[f64], want: &[f64], tol: f64) -> f64 {
    let e = rel_err(got, want);
    assert!(e < tol, "{what}: {e:e} (tolerance {tol:e})");
    e
}

/// The worst error of each check, for the report.
#[derive(Default, Debug)]
struct Worst {
    /// `∂τ/∂q`, `∂τ/∂v` against central differences.
    torques: f64,
    /// `∂v̇/∂q`, `∂v̇/∂v`, `∂v̇/∂τ` against central differences.
    forward: f64,
    /// `|Ṁ − 2C + (Ṁ − 2C)ᵀ|` over the largest `|Ṁ|`.
    skew: f64,
}

/// Every identity at one robot and state.
fn check(mb: &MultiBody, seed: u64, worst: &mut Worst) {
    let (q, v, a, tau) = state(mb, seed);
    let (nv, nu) = (mb.nv(), mb.nu());
    let s = format!("{} seed {seed}", mb.name);
    // torques_derivatives against central differences.
    let (t, dq, dv) = algo::root::torques_derivatives(mb, &q, &v, &a);
    close(&format!("{s}: τ"), &t, &algo::root::torques(mb, &q, &v, &a), 1e-15);
    let e = close(
        &format!("{s}: ∂τ/∂q"),
        &flat(&dq),
        &flat(&d_dq(mb, &q, &|x| algo::root::torques(mb, x, &v, &a))),
        CENTRAL,
    );
    worst.torques = worst.torques.max(e);
    let e =
        close(&format!("{s}: ∂τ/∂v"), &flat(&dv), &flat(&d_dv(&v, &|x| algo::root::torques(mb, &q, x, &a))), CENTRAL);
    worst.torques = worst.torques.max(e);
    // ∂τ/∂v̇ = M.
    let (_, da) = f64::jacobian(
        |x| {
            algo::root::torques(
                mb,
                &kanegen_codegen::differentiate::lift(&q),
                &kanegen_codegen::differentiate::lift(&v),
                x,
            )
        },
        &a,
    );
    let m = algo::root::mass_matrix(mb, &q);
    close(&format!("{s}: ∂τ/∂v̇ = M"), &flat(&da), &flat(&m), 1e-12);
    // forward_dynamics_derivatives against central differences, and ∂v̇/∂τ.
    let (vd, fq, fv, ft) = algo::root::forward_dynamics_derivatives(mb, &q, &v, &tau);
    close(&format!("{s}: v̇"), &vd, &algo::root::forward_dynamics(mb, &q, &v, &tau), 1e-15);
    let fd = |q: &[f64], v: &[f64]| algo::root::forward_dynamics(mb, q, v, &tau);
    let e = close(&format!("{s}: ∂v̇/∂q"), &flat(&fq), &flat(&d_dq(mb, &q, &|x| fd(x, &v))), CENTRAL_FD);
    worst.forward = worst.forward.max(e);
    let e = close(&format!("{s}: ∂v̇/∂v"), &flat(&fv), &flat(&d_dv(&v, &|x| fd(&q, x))), CENTRAL_FD);
    worst.forward = worst.forward.max(e);
    let ft_numeric = d_dv(&tau, &|x| algo::root::forward_dynamics(mb, &q, &v, x));
    let e = close(&format!("{s}: ∂v̇/∂τ"), &flat(&ft), &flat(&ft_numeric), CENTRAL_FD);
    worst.forward = worst.forward.max(e);
    assert_eq!((ft.len(), ft[0].len()), (nv, nu));
    let m_ft: Vec<f64> = (0..nu).flat_map(|j| mat_vec(&m, &column(&ft, j))).collect();
    let want: Vec<f64> = (0..nu).flat_map(|j| unit(nv, 6 + j)).collect();
    close(&format!("{s}: M ∂v̇/∂τ = [0; I]"), &m_ft, &want, 1e-10);
    // Ṁ − 2C skew, with Ṁ along v, and C v = b − g − friction.
    let c = algo::root::coriolis_matrix(mb, &q, &v);
    let direction = algo::floating::tangent_vector(&q, &v);
    let (_, mdot) = f64::jvp(|x| algo::root::mass_matrix(mb, x).concat(), &q, &direction);
    let along = |s: f64| flat(&algo::root::mass_matrix(mb, &algo::floating::integrate(&q, &v, &s)));
    close(&format!("{s}: Ṁ against central differences"), &mdot, &central(&along(H), &along(-H)), CENTRAL);
    let scale = mdot.iter().fold(1.0, |m: f64, x| m.max(x.abs()));
    let skew = (0..nv)
        .flat_map(|i| (0..nv).map(move |j| (i, j)))
        .map(|(i, j)| {
            let n = |i: usize, j: usize| mdot[i * nv + j] - 2.0 * c[i][j];
            (n(i, j) + n(j, i)).abs() / scale
        })
        .fold(0.0, nan_max);
    assert!(skew < 1e-11, "{s}: Ṁ − 2C not skew: {skew:e}");
    worst.skew = worst.skew.max(skew);
    let friction = algo::joint_terms::friction_torques(mb, &v[6..]);
    let b_minus_g: Vec<f64> = algo::root::bias(mb, &q, &v)
        .iter()
        .zip(algo::root::gravity(mb, &q))
        .enumerate()
        .map(|(k, (b, g))| b - g - if k < 6 { 0.0 } else { friction[k - 6] })
        .collect();
    close(&format!("{s}: C v = b − g − friction"), &mat_vec(&c, &v), &b_minus_g, 1e-12);
    // J̇: along the motion, and J̇ v.
    let jdot = algo::root::jacobian_dot(mb, &q, &v);
    let jac_at = |s: f64| algo::root::jacobian(mb, &algo::floating::integrate(&q, &v, &s)).concat();
    close(&format!("{s}: J̇ against central differences"), &jdot.concat(), &central(&jac_at(H), &jac_at(-H)), CENTRAL);
    let jdot_v: Vec<f64> = jdot.iter().map(|row| row.iter().zip(&v).map(|(a, b)| a * b).sum()).collect();
    close(&format!("{s}: J̇ v"), &algo::root::jacobian_dot_qd(mb, &q, &v), &jdot_v, 1e-12);
    // all_terms: the functions it combines.
    let t = algo::all_terms(mb, &q, &v);
    assert_eq!(t.mass_matrix, m, "{s}: all_terms' mass matrix");
    assert_eq!(t.jacobian_dot_qd.to_vec(), algo::root::jacobian_dot_qd(mb, &q, &v), "{s}: all_terms' J̇ v");
    assert_eq!(t.bias, algo::root::bias(mb, &q, &v), "{s}: all_terms' bias");
}

/// The rows of this file and the tolerance of the graph against the reference.
const ROWS: [(Function, f64); 6] = [
    (Function::TorquesDerivatives, 1e-12),
    (Function::ForwardDynamicsDerivatives, 1e-9),
    (Function::CoriolisMatrix, 1e-12),
    (Function::JacobianDot, 1e-12),
    (Function::JacobianDotQd, 1e-12),
    (Function::AllTerms, 1e-12),
];

/// Generated = recursive: every row's graph against its reference.
fn graph_equals_reference(mb: &MultiBody, seed: u64) {
    let (q, v, a, tau) = state(mb, seed);
    for (f, tol) in ROWS {
        let args: Vec<&[f64]> = f
            .args()
            .iter()
            .map(|n| match *n {
                "q" => q.as_slice(),
                "qd" => v.as_slice(),
                "qdd" => a.as_slice(),
                _ => tau.as_slice(),
            })
            .collect();
        let traced = trace::trace(mb, f);
        let (got, want) = (traced.eval(&args), f.reference(mb, &args));
        assert_eq!(got.len(), f.shape(mb).len(), "{}", f.name());
        close(&format!("{} seed {seed}: graph {}", mb.name, f.name()), &got, &want, tol);
    }
}

fn floating(path: &str, tip: &str) -> MultiBody {
    Config::from_file(path).floating_base(true).tip(tip).multibody().expect("the robot loads")
}

#[test]
fn identities_on_the_tree_and_solo12() {
    let mut worst = Worst::default();
    for mb in [floating(TREE, "shank_b"), floating(SOLO12, "FL_FOOT")] {
        for seed in 0..6 {
            check(&mb, seed, &mut worst);
        }
        graph_equals_reference(&mb, 7);
    }
    eprintln!("tree and Solo12: {worst:?}");
}

#[test]
fn identities_on_random_floating_trees_of_up_to_30_joints() {
    let mut worst = Worst::default();
    for seed in 0..30u64 {
        check(&random_tree(seed, 1 + seed as usize), seed, &mut worst);
    }
    eprintln!("random trees of 1 to 30 joints: {worst:?}");
}

#[test]
fn generated_equals_recursive_on_random_floating_trees() {
    for seed in 0..12u64 {
        graph_equals_reference(&random_tree(100 + seed, 1 + seed as usize), seed);
    }
}

/// `code` without whitespace and trailing commas, as rustfmt may wrap it.
fn compact(code: &str) -> String {
    code.split_whitespace().collect::<String>().replace(",)", ")")
}

#[test]
fn the_shapes_are_nv_nq_and_nu() {
    let mb = floating(TREE, "shank_b");
    let (nq, nv, nu) = (mb.nq(), mb.nv(), mb.nu());
    let g = Config::from_file(TREE)
        .floating_base(true)
        .tip("shank_b")
        .functions(&ROWS.map(|r| r.0))
        .generate()
        .expect("the tree generates");
    for signature in [
        format!("pub fn torques_derivatives(q: &[f64; {nq}], qd: &[f64; {nv}], qdd: &[f64; {nv}]) -> ([f64; {nv}], [[f64; {nv}]; {nv}], [[f64; {nv}]; {nv}])"),
        format!("pub fn forward_dynamics_derivatives(q: &[f64; {nq}], qd: &[f64; {nv}], tau: &[f64; {nu}]) -> ([f64; {nv}], [[f64; {nv}]; {nv}], [[f64; {nv}]; {nv}], [[f64; {nu}]; {nv}])"),
        format!("pub fn coriolis_matrix(q: &[f64; {nq}], qd: &[f64; {nv}]) -> [[f64; {nv}]; {nv}]"),
        format!("pub fn jacobian_dot(q: &[f64; {nq}], qd: &[f64; {nv}]) -> [[f64; {nv}]; 6]"),
        format!("pub fn jacobian_dot_qd(q: &[f64; {nq}], qd: &[f64; {nv}]) -> [f64; 6]"),
        format!("pub fn all_terms(q: &[f64; {nq}], qd: &[f64; {nv}]) -> AllTerms"),
        format!("pub mass_matrix: [[f64; {nv}]; {nv}]"),
    ] {
        assert!(compact(&g.code).contains(&compact(&signature)), "{signature}");
    }
}
