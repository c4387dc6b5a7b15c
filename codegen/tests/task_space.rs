//! The task-space functions (`algo::task_space`, `algo::manipulability`) on
//! the UR10, the 7-dof Panda, a 6-dof prismatic-and-revolute robot and
//! seeded random arms: Khatib's identities away from singularities
//! (σ_min/σ_max of the scaled Jacobian ≥ 1e-3; the poses below that are
//! redrawn and counted), the traced graph (what the printers emit node for
//! node) = the recursive reference, and the behaviour near singular poses.
use kanegen_codegen::algo::manipulability::{full_task_rank, reach};
use kanegen_codegen::description::{Description, JointSpec, Options, Placement};
use kanegen_codegen::model::{Friction, JointKind, Limits, Link};
use kanegen_codegen::rng::SplitMix64;
use kanegen_codegen::trace::Arguments;
use kanegen_codegen::{algo, trace, Config, Function, MultiBody};

use crate::common::generated_code;
use crate::common::reference_values::nan_max;

type M = Vec<Vec<f64>>;

fn robot(file: &str) -> MultiBody {
    Config::from_file(format!("{}/../robots/{file}", env!("CARGO_MANIFEST_DIR"))).multibody().unwrap()
}

/// Cartesian x, y, z (prismatic, 0–1 m strokes) and a roll–pitch–yaw wrist,
/// with friction on every joint.
const PRISMATIC: &str = r#"
name = "cartesian6"
[[joint]]
name = "x"
type = "prismatic"
origin = { xyz = [0.0, 0.0, 0.8] }
axis = [1.0, 0.0, 0.0]
limits = { position = [0.0, 1.0] }
link = { mass = 12.0, com = [0.0, 0.3, 0.0], inertia = [1.0, 0.0, 0.0, 0.4, 0.0, 1.0] }
friction = { viscous = 5.0, coulomb = 2.0 }
[[joint]]
name = "y"
type = "prismatic"
origin = { xyz = [0.0, 0.0, 0.1] }
axis = [0.0, 1.0, 0.0]
limits = { position = [0.0, 1.0] }
link = { mass = 6.0, com = [0.0, 0.0, -0.1], inertia = [0.2, 0.0, 0.0, 0.2, 0.0, 0.1] }
friction = { viscous = 3.0 }
[[joint]]
name = "z"
type = "prismatic"
origin = { xyz = [0.0, 0.0, -0.1] }
axis = [0.0, 0.0, -1.0]
limits = { position = [0.0, 0.5] }
link = { mass = 3.0, com = [0.0, 0.0, 0.2], inertia = [0.05, 0.0, 0.0, 0.05, 0.0, 0.01] }
[[joint]]
name = "roll"
type = "revolute"
origin = { xyz = [0.0, 0.0, -0.3] }
axis = [0.0, 0.0, 1.0]
link = { mass = 1.0, com = [0.0, 0.02, -0.05], inertia = [0.004, 0.0, 0.0, 0.004, 0.0, 0.002] }
friction = { viscous = 0.2, coulomb = 0.1 }
armature = 0.01
[[joint]]
name = "pitch"
type = "revolute"
origin = { xyz = [0.0, 0.0, -0.1] }
axis = [0.0, 1.0, 0.0]
link = { mass = 0.8, com = [0.03, 0.0, -0.04], inertia = [0.002, 0.0, 0.0, 0.003, 0.0, 0.002] }
[[joint]]
name = "yaw"
type = "revolute"
origin = { xyz = [0.0, 0.0, -0.1] }
axis = [1.0, 0.0, 0.0]
link = { mass = 0.5, com = [0.05, 0.0, 0.0], inertia = [0.001, 0.0, 0.0, 0.001, 0.0, 0.001] }
"#;

fn prismatic() -> MultiBody {
    let d = kanegen_codegen::load::parse_toml(PRISMATIC, "cartesian6.toml".as_ref()).unwrap();
    Config::from_description(d).multibody().unwrap()
}

/// A seeded random serial arm of `n` joints (about one in five prismatic),
/// random origins, axes and links, friction and armature.
fn random_arm(seed: u64, n: usize) -> MultiBody {
    let mut rng = SplitMix64::new(seed);
    let joints = (0..n)
        .map(|i| {
            let prismatic = rng.unit() < 0.2;
            let mass = rng.uniform(0.5, 5.0);
            let s = rng.uniform(0.01, 0.05) * mass;
            JointSpec {
                name: format!("j{i}"),
                parent: if i == 0 { "base".into() } else { format!("l{}", i - 1) },
                child: format!("l{i}"),
                kind: if prismatic { JointKind::Prismatic } else { JointKind::Revolute },
                placement: Placement::Origin { xyz: rng.array(0.3), rpy: rng.array(3.0), axis: rng.array(1.0) },
                offset: rng.uniform(-0.5, 0.5),
                limits: Limits::default(),
                link: Link { mass, com: rng.array(0.15), inertia: [s, 0.0, 0.0, 1.2 * s, 0.0, 0.9 * s] },
                mimic: false,
                friction: Friction { viscous: rng.uniform(0.0, 2.0), coulomb: rng.uniform(0.0, 1.0) },
                armature: rng.uniform(0.0, 0.2),
            }
        })
        .collect();
    let d = Description {
        name: format!("random{n}"),
        gravity: [0.0, 0.0, -9.81],
        base: "base".into(),
        joints,
        base_link: Default::default(),
        floating: false,
    };
    d.multibody(&Options { tip: Some(format!("l{}", n - 1)), lock: vec![], ..Options::default() }).unwrap()
}

fn mul(a: &M, b: &M) -> M {
    a.iter().map(|r| (0..b[0].len()).map(|j| r.iter().zip(b).map(|(x, row)| x * row[j]).sum()).collect()).collect()
}

fn transpose(a: &M) -> M {
    (0..a[0].len()).map(|j| a.iter().map(|r| r[j]).collect()).collect()
}

fn rows<const C: usize>(a: &[[f64; C]]) -> M {
    a.iter().map(|r| r.to_vec()).collect()
}

fn mat_vec(a: &M, x: &[f64]) -> Vec<f64> {
    a.iter().map(|r| r.iter().zip(x).map(|(a, b)| a * b).sum()).collect()
}

/// max |a − b| / max(1, max |b|).
fn rel(a: &[f64], b: &[f64]) -> f64 {
    let d =
        a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, |m: f64, d| if d.is_nan() { f64::NAN } else { m.max(d) });
    d / b.iter().fold(1.0f64, |m, y| m.max(y.abs()))
}

/// max |a − I|.
fn off_identity(a: &M) -> f64 {
    let mut e = 0.0f64;
    for (i, r) in a.iter().enumerate() {
        for (j, x) in r.iter().enumerate() {
            e = e.max((x - f64::from(u8::from(i == j))).abs());
        }
    }
    e
}

/// The worst of each identity over `states` poses with σ_min/σ_max ≥ 1e-3
/// (each weighed by `min(1, (r/2e-2)²)`, see [`identities`]), and how many
/// draws were below it (redrawn).
#[derive(Debug, Default)]
struct Worst {
    inertia: f64,
    inverse: f64,
    force: f64,
    consistency: f64,
    gravity: f64,
    redrawn: usize,
}

fn identities(mb: &MultiBody, seed: u64, states: usize) -> Worst {
    let n = mb.dof();
    let mut rng = SplitMix64::new(seed);
    let mut w = Worst::default();
    let mut done = 0;
    while done < states {
        let (q, qd, qdd) = (rng.vec(n, 3.0), rng.vec(n, 2.0), rng.vec(n, 5.0));
        let r = algo::manipulability(mb, &q).1;
        if r < 1e-3 {
            w.redrawn += 1;
            continue;
        }
        done += 1;
        // The rounding of Λ grows as 1/r² (docs/task-space.md): each error is
        // weighed by min(1, (r/2e-2)²), so 1e-10 means 1e-10 for r ≥ 2e-2
        // and 4e-14/r² below. Over 20,000 UR10 draws the worst `e·r²` is
        // 2.1e-14 (docs/task-space.md): 1e-2 in place of 2e-2 would put
        // the bound at the tail of the rounding, crossed by 1 draw in 4,000.
        let weight = (r / 2e-2).powi(2).min(1.0);
        let t = algo::task_space_terms(mb, &q, &qd);
        let j: M = t.jacobian.to_vec();
        let minv = algo::mass_matrix_inverse(mb, &q);
        let a = mul(&mul(&j, &minv), &transpose(&j));
        let lambda = rows(&t.inertia);
        w.inertia = w.inertia.max(weight * off_identity(&mul(&lambda, &a)));
        w.inverse = w.inverse.max(weight * off_identity(&mul(&j, &rows(&t.dynamically_consistent_inverse))));
        // τ = M q̈ + b (friction and armature included); F = Λ (J q̈ + J̇ q̇) + bias.
        let tau = algo::rnea(mb, &q, &qd, &qdd);
        let jdqd = algo::jacobian_dot_qd(mb, &q, &qd);
        let acc: Vec<f64> = mat_vec(&j, &qdd).iter().zip(jdqd).map(|(a, b)| a + b).collect();
        let f: Vec<f64> = mat_vec(&lambda, &acc).iter().zip(t.bias).map(|(a, b)| a + b).collect();
        let jt = transpose(&j);
        let jbar_t = transpose(&rows(&t.dynamically_consistent_inverse));
        let lhs = mat_vec(&jt, &f);
        let rhs = mat_vec(&jt, &mat_vec(&jbar_t, &tau));
        w.force = w.force.max(weight * rel(&lhs, &rhs));
        if n == 6 {
            w.force = w.force.max(weight * rel(&lhs, &tau));
        }
        // J M⁻¹ (I − Jᵀ J̄ᵀ) = 0, relative to J M⁻¹.
        let jm = mul(&j, &minv);
        let zero = mul(&jm, &t.nullspace_projector);
        let scale = jm.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
        w.consistency = w.consistency.max(weight * zero.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs())) / scale);
        // gravity = J̄ᵀ g, and inertia = task_space_inertia's, bit for bit.
        w.gravity = w.gravity.max(weight * rel(&t.gravity, &mat_vec(&jbar_t, &algo::gravity(mb, &q))));
        assert_eq!(t.inertia, algo::task_space_inertia(mb, &q), "task_space_terms.inertia = task_space_inertia");
        assert_eq!(t.inertia, algo::task_space_inertia_damped(mb, &q, &0.0), "λ = 0 is undamped");
        for r in 0..6 {
            for c in 0..6 {
                assert_eq!(t.inertia[r][c].to_bits(), t.inertia[c][r].to_bits(), "Λ exactly symmetric");
            }
        }
    }
    w
}

fn check_identities(name: &str, mb: &MultiBody, seed: u64) {
    assert!(full_task_rank(mb), "{name}: rank 6");
    let w = identities(mb, seed, 300);
    eprintln!("{name} (L = {:.3} m): {w:?}", reach(mb));
    assert!(w.inertia < 1e-10, "{name}: Λ J M⁻¹ Jᵀ − I = {:e}", w.inertia);
    assert!(w.inverse < 1e-10, "{name}: J J̄ − I = {:e}", w.inverse);
    assert!(w.force < 1e-10, "{name}: Jᵀ F vs Jᵀ J̄ᵀ τ = {:e}", w.force);
    assert!(w.consistency < 1e-10, "{name}: J M⁻¹ N = {:e}", w.consistency);
    assert!(w.gravity < 1e-10, "{name}: gravity vs J̄ᵀ g = {:e}", w.gravity);
    assert!(w.redrawn < 60, "{name}: {} of 360 draws near a singularity", w.redrawn);
}

#[test]
fn khatib_identities_on_the_ur10() {
    check_identities("ur10", &robot("ur10.toml"), 1);
}

#[test]
fn khatib_identities_on_the_panda() {
    check_identities("panda", &robot("panda.toml"), 2);
}

#[test]
fn khatib_identities_on_a_prismatic_robot() {
    check_identities("cartesian6", &prismatic(), 3);
}

#[test]
fn khatib_identities_on_random_arms() {
    let mut tested = 0;
    for seed in 0..24u64 {
        let n = 6 + (seed % 3) as usize;
        let mb = random_arm(seed, n);
        if !full_task_rank(&mb) {
            continue;
        }
        check_identities(&format!("random{n} seed {seed}"), &mb, seed);
        tested += 1;
    }
    assert!(tested >= 20, "only {tested} of 24 random arms have rank 6");
}

/// The traced graph of each task-space function = its recursive reference,
/// each error weighed by `min(1, (r/0.1)²)`.
fn traced_equals_recursive(mb: &MultiBody, seed: u64) -> [f64; 4] {
    let fs = [
        Function::TaskSpaceInertia,
        Function::TaskSpaceInertiaDamped,
        Function::TaskSpaceTerms,
        Function::Manipulability,
    ];
    let traced: Vec<_> = fs.iter().map(|f| trace::trace(mb, *f)).collect();
    let n = mb.dof();
    let mut rng = SplitMix64::new(seed);
    let mut worst = [0.0f64; 4];
    let mut done = 0;
    while done < 200 {
        let (q, qd) = (rng.vec(n, 3.0), rng.vec(n, 2.0));
        let r = algo::manipulability(mb, &q).1;
        if r < 1e-3 {
            continue;
        }
        done += 1;
        // Rounding differences grow as 1/r² too: 1e-12 for r ≥ 0.1, 1e-14/r² below.
        let weight = (r / 0.1).powi(2).min(1.0);
        let lambda = [rng.uniform(0.0, 0.3)];
        let a = Arguments { q: &q, qd: &qd, qdd: &q, tau: &q, payload: &[], pi: &[], pose: &[], lambda: &lambda };
        for (k, t) in traced.iter().enumerate() {
            let args = t.function.arguments(&a);
            worst[k] = worst[k].max(weight * rel(&t.eval(&args), &t.function.reference(mb, &args)));
        }
    }
    worst
}

#[test]
fn traced_equals_recursive_on_the_four_robots() {
    for (name, mb) in [
        ("ur10", robot("ur10.toml")),
        ("panda", robot("panda.toml")),
        ("cartesian6", prismatic()),
        ("random7", random_arm(5, 7)),
    ] {
        let w = traced_equals_recursive(&mb, 7);
        eprintln!("{name}: traced vs recursive (inertia, damped, terms, manipulability): {w:?}");
        for e in w {
            assert!(e < 1e-12, "{name}: {e:e}");
        }
    }
}

/// Near the UR10's wrist (q5 → 0) and elbow (q3 → 0) singularities: the
/// undamped Λ's residual `Λ J M⁻¹ Jᵀ − I` stays within the documented
/// `1e-14 / r²` (r = σ_min/σ_max of the scaled Jacobian) while it means
/// anything (r ≥ 1e-6); the damped one stays finite, at the singular pose
/// itself too; `manipulability` goes to 0 there.
#[test]
fn near_singular_poses() {
    let mb = robot("ur10.toml");
    let base = [0.3, -1.1, 1.2, -0.7, 0.9, 0.4];
    let damped = trace::trace(&mb, Function::TaskSpaceInertiaDamped);
    let undamped = trace::trace(&mb, Function::TaskSpaceInertia);
    for joint in [4usize, 2] {
        let mut table = Vec::new();
        for k in 1..=8 {
            let mut q = base.to_vec();
            q[joint] = 10f64.powi(-k);
            let r = algo::manipulability(&mb, &q).1;
            let j: M = algo::jacobian(&mb, &q).to_vec();
            let a = mul(&mul(&j, &algo::mass_matrix_inverse(&mb, &q)), &transpose(&j));
            let e = off_identity(&mul(&rows(&algo::task_space_inertia(&mb, &q)), &a));
            table.push(format!("q{} = 1e-{k}: r {r:.1e}, residual {e:.1e}, e·r² {:.1e}", joint + 1, e * r * r));
            if r >= 1e-6 {
                assert!(e * r * r < 1e-14, "q{} = 1e-{k}: residual {e:e} at r = {r:e}", joint + 1);
            }
            // The generated (traced) damped inertia is finite for λ ≥ 1e-3.
            for lambda in [1e-3, 1e-2, 0.1] {
                let out = damped.eval(&[&q, &[lambda]]);
                assert!(out.iter().all(|x| x.is_finite()), "damped λ = {lambda} at q{} = 1e-{k}", joint + 1);
            }
        }
        eprintln!("{}", table.join("\n"));
        // At the singular pose itself.
        let mut q = base.to_vec();
        q[joint] = 0.0;
        let (w, r) = algo::manipulability(&mb, &q);
        assert!(w.abs() < 1e-7 && r < 1e-6, "manipulability at q{} = 0: ({w:e}, {r:e})", joint + 1);
        for lambda in [1e-3, 1e-2, 0.1] {
            let out = damped.eval(&[&q, &[lambda]]);
            assert!(out.iter().all(|x| x.is_finite()), "damped λ = {lambda} at q{} = 0", joint + 1);
            // Bounded by 1/λ²: the smallest eigenvalue of J M⁻¹ Jᵀ + λ² I is at least λ².
            let max = out.iter().fold(0.0f64, |m, x| m.max(x.abs()));
            assert!(max <= 1.0 / (lambda * lambda), "damped λ = {lambda}: |Λ| = {max:e}");
        }
        // The undamped one returns (no panic), whatever its values there.
        let _ = undamped.eval(&[&q]);
    }
}

/// The fixed six Jacobi sweeps against thirty (converged) on the scaled
/// `J Jᵀ` of random UR10 and Panda poses: every eigenvalue to 1e-13 of the
/// largest.
#[test]
fn six_jacobi_sweeps_converge() {
    use algo::manipulability::{jacobi_eigenvalues, scaled_gram, SWEEPS};
    for (name, mb) in [("ur10", robot("ur10.toml")), ("panda", robot("panda.toml")), ("random7", random_arm(5, 7))] {
        let mut rng = SplitMix64::new(11);
        let mut worst = 0.0f64;
        for _ in 0..2000 {
            let q = rng.vec(mb.dof(), 3.0);
            let a = scaled_gram(&algo::jacobian(&mb, &q), reach(&mb));

            let (six, thirty) = (jacobi_eigenvalues(a.clone(), SWEEPS), jacobi_eigenvalues(a, 30));
            let top = thirty.iter().fold(0.0f64, |m, x| m.max(x.abs()));
            worst = worst.max(six.iter().zip(&thirty).map(|(x, y)| (x - y).abs()).fold(0.0, nan_max) / top);
        }
        eprintln!("{name}: {SWEEPS} sweeps vs 30: max eigenvalue error {worst:.1e} of the largest");
        assert!(worst < 1e-13, "{name}: {worst:e}");
    }
}

/// Arms whose tip Jacobian cannot have rank 6 have no undamped functions:
/// `generate` leaves them out and says why; asked for by name, they are an
/// error; the damped inertia is generated for them.
#[test]
fn arms_without_rank_six_leave_the_undamped_functions_out() {
    let gantry = Config::from_file(format!("{}/../robots/gantry.toml", env!("CARGO_MANIFEST_DIR")));
    let generated = gantry.clone().f32(false).generate().unwrap();
    let note = generated.left_out.expect("a note");
    assert!(note.contains("task_space_inertia, task_space_terms, manipulability") && note.contains("rank 6"), "{note}");
    assert!(generated.code.contains("pub fn task_space_inertia_damped(q: &[f64; 4], lambda: f64) -> [[f64; 6]; 6]"));
    assert!(!generated.code.contains("pub fn task_space_inertia("));
    let err = gantry.functions(&[Function::TaskSpaceTerms]).generate().unwrap_err().to_string();
    assert!(err.contains("`task_space_terms`") && err.contains("4 joints move the tip"), "{err}");
    // Six parallel revolute axes: six joints, but a planar tip.
    let planar = kanegen_codegen::load::parse_toml(&planar6(), "planar6.toml".as_ref()).unwrap();
    assert!(!full_task_rank(&Config::from_description(planar).multibody().unwrap()));
    assert!(Config::new(kanegen_codegen::Robot::ur10()).generate().unwrap().left_out.is_none());
}

fn planar6() -> String {
    let joint = |i: usize| {
        format!(
            "[[joint]]\nname = \"j{i}\"\ntype = \"revolute\"\ndh = {{ convention = \"standard\", a = 0.3, alpha = 0.0, d = 0.0, theta = 0.0 }}\n\
             link = {{ mass = 1.0, com = [-0.15, 0.0, 0.0], inertia = [0.001, 0.0, 0.0, 0.01, 0.0, 0.01] }}\n"
        )
    };
    format!("name = \"planar6\"\n{}", (0..6).map(joint).collect::<String>())
}

/// What one trace saves: `task_space_terms` against `all_terms` and
/// `task_space_inertia` called apart plus the products that only
/// `task_space_terms` has (J̄, the forces, the projector: its op count beyond
/// its `inertia` and `jacobian` fields), which would recompute M, J, b, g,
/// J̇q̇ and the LDLᵀ of M.
#[test]
fn one_trace_shares_the_work() {
    for (name, mb) in [("ur10", robot("ur10.toml")), ("panda", robot("panda.toml"))] {
        let ops = |f: Function| trace::trace(&mb, f).op_count();
        let total = |o: kanegen_codegen::OpCount| o.arithmetic() + o.sqrt;
        let terms = trace::trace(&mb, Function::TaskSpaceTerms);
        let n = mb.dof();
        // Fields in order: inertia 36, bias 6, gravity 6, J̄ 6n, N n², J 6n.
        let (lambda, rest) = terms.outputs.split_at(36);
        let jac = &rest[12 + 6 * n + n * n..];
        let core = terms.graph.op_count(&[lambda, jac].concat());
        let marginal = total(terms.op_count()) - total(core);
        let apart = total(ops(Function::AllTerms)) + total(ops(Function::TaskSpaceInertia)) + marginal;
        eprintln!(
            "{name}: task_space_terms {} ({} ops); apart: all_terms {} + task_space_inertia {} + products {marginal} = {apart} ops; \
             task_space_inertia_damped {}; manipulability {}",
            terms.op_count(),
            total(terms.op_count()),
            ops(Function::AllTerms),
            ops(Function::TaskSpaceInertia),
            ops(Function::TaskSpaceInertiaDamped),
            ops(Function::Manipulability),
        );
        assert!(total(terms.op_count()) < apart, "{name}: one trace costs more than the parts");
    }
}

/// The four task-space functions of the UR10 and the Panda (`f64`, `f32`,
/// the `x4` inertia), compiled by `rustc -O --emit asm`, have no jump: the
/// Jacobi rotations' `sign` and `sqrt` are selects, not branches. x86-64
/// only, where the mnemonics are known.
#[cfg(target_arch = "x86_64")]
#[test]
fn task_space_functions_compile_without_a_branch() {
    for (robot, n) in [("ur10.toml", 6), ("panda.toml", 7)] {
        let code = Config::from_file(format!("{}/../robots/{robot}", env!("CARGO_MANIFEST_DIR")))
            .functions(&[
                Function::TaskSpaceInertia,
                Function::TaskSpaceInertiaDamped,
                Function::TaskSpaceTerms,
                Function::Manipulability,
            ])
            .inverse_kinematics(false)
            .module("arm")
            .generate()
            .unwrap()
            .code;
        let words = generated_code::words(&code);
        for keyword in generated_code::FORBIDDEN {
            assert!(!words.iter().any(|w| w == keyword), "{robot}: generated code contains `{keyword}`");
        }
        // Each result through `black_box`, so that no export ends in a tail call (`jmp`).
        let exports = format!(
            r#"
            use core::hint::black_box as bb;
            #[no_mangle] pub fn l(q: &[f64; {n}]) -> [[f64; 6]; 6] {{ bb(arm::task_space_inertia(q)) }}
            #[no_mangle] pub fn l32(q: &[f32; {n}]) -> [[f32; 6]; 6] {{ bb(arm::f32::task_space_inertia(q)) }}
            #[no_mangle] pub fn l4(q: &[[f64; 4]; {n}]) -> [[[f64; 4]; 6]; 6] {{ bb(arm::x4::task_space_inertia(q)) }}
            #[no_mangle] pub fn ld(q: &[f64; {n}], lambda: f64) -> [[f64; 6]; 6] {{ bb(arm::task_space_inertia_damped(q, lambda)) }}
            #[no_mangle] pub fn t(q: &[f64; {n}], v: &[f64; {n}]) -> arm::TaskSpaceTerms {{ bb(arm::task_space_terms(q, v)) }}
            #[no_mangle] pub fn t32(q: &[f32; {n}], v: &[f32; {n}]) -> arm::f32::TaskSpaceTerms {{ bb(arm::f32::task_space_terms(q, v)) }}
            #[no_mangle] pub fn w(q: &[f64; {n}]) -> (f64, f64) {{ bb(arm::manipulability(q)) }}
            #[no_mangle] pub fn w32(q: &[f32; {n}]) -> (f32, f32) {{ bb(arm::f32::manipulability(q)) }}
            "#
        );
        let mnemonics = generated_code::mnemonics("task-space", &code, &exports);
        let jumps: Vec<&String> = mnemonics.iter().filter(|m| m.starts_with('j')).collect();
        assert!(jumps.is_empty(), "{robot}: jumps in the generated code: {jumps:?}");
        assert!(
            mnemonics.iter().filter(|m| m.starts_with("ret")).count() >= 8,
            "{robot}: not every function was compiled"
        );
    }
}
