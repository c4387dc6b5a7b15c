//! Centroidal dynamics (`center_of_mass`, `center_of_mass_jacobian`,
//! `centroidal_momentum_matrix`, `centroidal_momentum_matrix_dot_v`) on a
//! floating and a fixed base:
//!
//! - against Pinocchio 4.1.0: Solo12 under `JointModelFreeFlyer` at the four
//!   states of `benches/pinocchio/quadruped_reference.py`, and the UR10 and
//!   Solo12 with a fixed base at the three states each of
//!   `benches/pinocchio/centroidal_reference.py` (`centerOfMass`,
//!   `jacobianCenterOfMass`, `ccrba`, `dccrba`), by the recursive reference,
//!   the traced graph and the generated Rust compiled with `rustc -O`,
//!   each to 1e-9 relative (to the largest entry, or 1);
//! - identities on seeded random trees, fixed and floating (and Solo12):
//!   generated (the graph) = recursive to 1e-12; `A_G v` = the momentum
//!   `h_G` summed body by body from the forward pass, to 1e-12; the linear
//!   rows of `A_G` = `m J_com`, to 1e-13; `J_com v` = central differences
//!   of `center_of_mass` along the motion, to 1e-7; `A_G v̇ + Ȧ_G v` =
//!   central differences of `h_G(t)` along `(q, v) + t (v, v̇)`, to 1e-6;
//! - with gravity and no contact, `A_G v̇ + Ȧ_G v = [m g; 0]` for `v̇` of
//!   `forward_dynamics` with zero joint torques, to 1e-9;
//! - without gravity and with zero joint torques, the free-floating motion
//!   conserves `h_G` (RK4 of `forward_dynamics` and `integrate`).

use crate::common::generated_code;
use crate::common::random_tree;

use crate::common::reference_values::{flat, rel_err};
use kanegen_codegen::math::{Mat3, Vec3};
use kanegen_codegen::rng::SplitMix64;
use kanegen_codegen::{algo, trace, Config, Function, MultiBody};
use random_tree::random_tree;
use std::fmt::Write as _;

const SOLO12: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/solo12.urdf");
const UR10: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/ur10.urdf");
const FREE: &str = include_str!("../../benches/pinocchio/data/solo12_free_flyer.toml");
const CENTROIDAL: &str = include_str!("../../benches/pinocchio/data/centroidal.toml");
const ROWS: [Function; 4] = [
    Function::CenterOfMass,
    Function::CenterOfMassJacobian,
    Function::CentroidalMomentumMatrix,
    Function::CentroidalMomentumMatrixDotV,
];
const TOL_PINOCCHIO: f64 = 1e-9;

fn solo12(floating: bool) -> MultiBody {
    Config::from_file(SOLO12).floating_base(floating).tip("FL_FOOT").multibody().unwrap()
}

fn mat_vec(m: &[Vec<f64>], v: &[f64]) -> Vec<f64> {
    m.iter().map(|r| r.iter().zip(v).map(|(a, b)| a * b).sum()).collect()
}

/// Pinocchio's states of each robot: (its name, the model, each state's
/// table, the key of the velocity in them).
fn pinocchio_cases() -> Vec<(&'static str, MultiBody, Vec<toml::Table>, &'static str)> {
    let tables = |doc: &str, key: &str| -> Vec<toml::Table> {
        let doc: toml::Table = doc.parse().unwrap();
        doc[key].as_array().unwrap().iter().map(|s| s.as_table().unwrap().clone()).collect()
    };
    let ur10 = Config::from_file(UR10).tip("tool0").multibody().unwrap();
    vec![
        ("solo12 free flyer", solo12(true), tables(FREE, "state"), "v"),
        ("solo12 free flyer", solo12(true), tables(CENTROIDAL, "solo12_free_flyer"), "qd"),
        ("ur10 fixed", ur10, tables(CENTROIDAL, "ur10"), "qd"),
        ("solo12 fixed", solo12(false), tables(CENTROIDAL, "solo12"), "qd"),
    ]
}

/// The key of each row in Pinocchio's files: its name.
fn key(f: Function) -> &'static str {
    f.name()
}

#[test]
fn reference_and_graph_equal_pinocchio() {
    let free: toml::Table = FREE.parse().unwrap();
    assert!((algo::centroidal::total_mass(&solo12(true)) - free["total_mass"].as_float().unwrap()).abs() < 1e-12);
    for (name, mb, states, v) in pinocchio_cases() {
        for f in ROWS {
            let traced = trace::trace(&mb, f);
            let (mut reference, mut graph, mut compared) = (0.0f64, 0.0f64, 0);
            for s in &states {
                if !s.contains_key(key(f)) {
                    continue;
                }
                compared += 1;
                let (q, qd) = (flat(&s["q"]), flat(&s[v]));
                let args: Vec<&[f64]> = if f.args().len() == 1 { vec![&q] } else { vec![&q, &qd] };
                let want = flat(&s[key(f)]);
                reference = reference.max(rel_err(&f.reference(&mb, &args), &want));
                graph = graph.max(rel_err(&traced.eval(&args), &want));
            }
            // quadruped_reference.py's file has no centre-of-mass Jacobian.
            assert!(compared == states.len() || f == Function::CenterOfMassJacobian, "{name}: {f}");
            if compared == 0 {
                continue;
            }
            eprintln!(
                "{name}: {f}: reference {reference:.1e}, graph {graph:.1e} against Pinocchio ({compared} states)"
            );
            assert!(reference < TOL_PINOCCHIO && graph < TOL_PINOCCHIO, "{name}: {f}: {reference:e} {graph:e}");
        }
        for s in &states {
            let (q, qd) = (flat(&s["q"]), flat(&s[v]));
            let hg = mat_vec(&algo::centroidal::centroidal_momentum_matrix(&mb, &q), &qd);
            assert!(rel_err(&hg, &flat(&s["centroidal_momentum"])) < TOL_PINOCCHIO, "{name}: h_G");
            if let Some(m) = s.get("total_mass") {
                assert!((algo::centroidal::total_mass(&mb) - m.as_float().unwrap()).abs() < 1e-12, "{name}: mass");
            }
        }
    }
}

/// A Rust array literal of `values`.
fn array(values: &[f64]) -> String {
    let items: Vec<String> = values.iter().map(|v| format!("{v:?}")).collect();
    format!("[{}]", items.join(", "))
}

#[test]
fn generated_code_equals_pinocchio() {
    let dir = generated_code::scratch("centroidal");
    let mut worst = 0.0f64;
    for (k, (name, _, states, v)) in pinocchio_cases().into_iter().enumerate() {
        let (file, floating) = if name.starts_with("ur10") { (UR10, false) } else { (SOLO12, name.contains("free")) };
        assert_eq!(floating, name.contains("free"));
        let tip = if name.starts_with("ur10") { "tool0" } else { "FL_FOOT" };
        let generated = Config::from_file(file)
            .floating_base(floating)
            .tip(tip)
            .functions(&ROWS)
            .f32(false)
            .x4(false)
            .module("robot")
            .generate()
            .expect("the centroidal rows generate");
        let mut main = String::from("fn main() {\n");
        for (i, s) in states.iter().enumerate() {
            let _ = writeln!(main, "    let q{i} = {};", array(&flat(&s["q"])));
            let _ = writeln!(main, "    let v{i} = {};", array(&flat(&s[v])));
            for f in ROWS {
                let call = if f.args().len() == 1 { format!("&q{i}") } else { format!("&q{i}, &v{i}") };
                let matrix = matches!(f, Function::CenterOfMassJacobian | Function::CentroidalMomentumMatrix);
                let flatten = if matrix { ".concat()" } else { ".to_vec()" };
                let _ = writeln!(main, "    println!(\"{{:?}}\", robot::{}({call}){flatten});", f.name());
            }
        }
        main.push_str("}\n");
        let exe = format!("centroidal{k}");
        generated_code::rustc(&dir, &format!("{}\n{main}", generated.code), &["-o", &exe]);
        let out = std::process::Command::new(dir.join(&exe)).output().unwrap();
        assert!(out.status.success());
        let text = String::from_utf8(out.stdout).unwrap();
        let mut lines = text.lines();
        for s in &states {
            for f in ROWS {
                let line = lines.next().expect("one line per call");
                let got: Vec<f64> = line.trim_matches(['[', ']']).split(", ").map(|x| x.parse().unwrap()).collect();
                if let Some(want) = s.get(key(f)) {
                    let e = rel_err(&got, &flat(want));
                    assert!(e < TOL_PINOCCHIO, "{name}: generated {f}: {e:e}");
                    worst = worst.max(e);
                }
            }
        }
    }
    eprintln!("generated centroidal rows against Pinocchio: max relative error {worst:.1e}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// A random state: `q` (a unit quaternion for a floating base), `v`, `a`.
fn state(mb: &MultiBody, seed: u64) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let mut rng = SplitMix64::new(seed ^ 0xC0);
    let mut q = Vec::new();
    if mb.is_floating() {
        let quat: [f64; 4] = rng.array(1.0);
        let norm = quat.iter().map(|x| x * x).sum::<f64>().sqrt();
        q.extend(rng.array::<3>(1.0));
        q.extend(quat.map(|x| x / norm));
    }
    q.extend(rng.vec(mb.dof(), 1.5));
    (q, rng.vec(mb.nv(), 1.0), rng.vec(mb.nv(), 3.0))
}

/// `q` moved along `v` for `t` seconds: `integrate` for a floating base,
/// `q + t v` for a fixed one.
fn moved(mb: &MultiBody, q: &[f64], v: &[f64], t: f64) -> Vec<f64> {
    if mb.is_floating() {
        algo::floating::integrate(q, v, &t)
    } else {
        q.iter().zip(v).map(|(q, v)| q + t * v).collect()
    }
}

/// A body's (mass, centre of mass, its velocity, ω, inertia about the centre), world axes.
type Part = (f64, Vec3<f64>, Vec3<f64>, Vec3<f64>, Mat3<f64>);

/// The centroidal momentum `h_G = [m ċ; k_G]` (world axes, about the centre
/// of mass) summed body by body from the fixed-base forward pass: each
/// body's centre-of-mass velocity and angular velocity turned into the world,
/// `m_i v_ci` and `R_i I_ci R_iᵀ ω_i + (c_i − c) × m_i v_ci`, and the floating
/// base body's the same way. Independent of the composite inertias.
fn momentum_by_bodies(mb: &MultiBody, q: &[f64], v: &[f64]) -> Vec<f64> {
    let floating = mb.is_floating();
    let (qj, vj) = if floating { (&q[7..], &v[6..]) } else { (q, v) };
    let (rot, origin) = match floating {
        true => (algo::floating::base_rotation(q), Vec3([q[0], q[1], q[2]])),
        false => (Mat3::identity(), Vec3::zero()),
    };
    // R I Rᵀ of an inertia [xx, xy, xz, yy, yz, zz].
    let turned = |i: [f64; 6], r: &Mat3<f64>| -> Mat3<f64> {
        r.mul(&Mat3([[i[0], i[1], i[2]], [i[1], i[3], i[4]], [i[2], i[4], i[5]]])).mul(&r.transpose())
    };
    let (lin, ang) =
        if floating { (Vec3([v[0], v[1], v[2]]), Vec3([v[3], v[4], v[5]])) } else { (Vec3::zero(), Vec3::zero()) };
    let root = algo::BodyMotion {
        w: ang.clone(),
        wd: Vec3::zero(),
        v: lin.clone(),
        vd: Vec3::zero(),
        vc: Vec3::zero(),
        vcd: Vec3::zero(),
    };
    let motion = algo::forward_pass_from(mb, &algo::local_transforms(mb, qj), vj, &vec![0.0; mb.dof()], &root);
    // Each body: (mass, centre of mass, its velocity, ω, the inertia about the centre), world axes.
    let mut parts: Vec<Part> = Vec::new();
    for ((b, m), pose) in mb.bodies.iter().zip(&motion).zip(&algo::body_poses(mb, qj)) {
        let r = rot.mul(&pose.rot);
        let c = rot.mul_vec(&pose.rot.mul_vec(&Vec3(b.link.com)).add(&pose.trans)).add(&origin);
        parts.push((b.link.mass, c, r.mul_vec(&m.vc), r.mul_vec(&m.w), turned(b.link.inertia, &r)));
    }
    if let kanegen_codegen::multibody::Root::Free { link } = &mb.root {
        let vc = lin.add(&ang.cross(&Vec3(link.com)));
        let c = rot.mul_vec(&Vec3(link.com)).add(&origin);
        parts.push((link.mass, c, rot.mul_vec(&vc), rot.mul_vec(&ang), turned(link.inertia, &rot)));
    }
    let m: f64 = parts.iter().map(|p| p.0).sum();
    let com = parts.iter().fold(Vec3::zero(), |acc, p| acc.add(&p.1.scale(&(p.0 / m))));
    let (mut linear, mut angular) = (Vec3::zero(), Vec3::zero());
    for (mass, c, vc, w, inertia) in parts {
        let p = vc.scale(&mass);
        angular = angular.add(&inertia.mul_vec(&w)).add(&c.sub(&com).cross(&p));
        linear = linear.add(&p);
    }
    linear.0.into_iter().chain(angular.0).collect()
}

/// `A_G v`.
fn momentum(mb: &MultiBody, q: &[f64], v: &[f64]) -> Vec<f64> {
    mat_vec(&algo::centroidal::centroidal_momentum_matrix(mb, q), v)
}

/// The identities at one robot and state.
fn check(mb: &MultiBody, seed: u64) {
    let (q, v, a) = state(mb, seed);
    let name = format!("seed {seed}, {} joints, floating {}", mb.dof(), mb.is_floating());
    for f in ROWS {
        let args: Vec<&[f64]> = if f.args().len() == 1 { vec![&q] } else { vec![&q, &v] };
        let e = rel_err(&trace::trace(mb, f).eval(&args), &f.reference(mb, &args));
        assert!(e < 1e-12, "{name}: graph against recursive {f}: {e:e}");
    }
    let ag = algo::centroidal::centroidal_momentum_matrix(mb, &q);
    let e = rel_err(&mat_vec(&ag, &v), &momentum_by_bodies(mb, &q, &v));
    assert!(e < 1e-12, "{name}: A_G v against the bodies' momenta: {e:e}");
    let m = algo::centroidal::total_mass(mb);
    let jcom = algo::centroidal::center_of_mass_jacobian(mb, &q);
    for (r, row) in jcom.iter().enumerate() {
        let scaled: Vec<f64> = row.iter().map(|x| m * x).collect();
        assert!(rel_err(&ag[r], &scaled) < 1e-13, "{name}: A_G row {r} = m J_com row {r}");
    }
    let h = 1e-6;
    let com = |t: f64| algo::centroidal::center_of_mass(mb, &moved(mb, &q, &v, t));
    let numeric: Vec<f64> = (0..3).map(|i| (com(h)[i] - com(-h)[i]) / (2.0 * h)).collect();
    let e = rel_err(&mat_vec(&jcom, &v), &numeric);
    assert!(e < 1e-7, "{name}: J_com v against central differences: {e:e}");
    // ḣ_G = A_G v̇ + Ȧ_G v along q(t) = q moved along v, v(t) = v + t a.
    let hg = |t: f64| {
        let vt: Vec<f64> = v.iter().zip(&a).map(|(v, a)| v + t * a).collect();
        momentum(mb, &moved(mb, &q, &v, t), &vt)
    };
    let numeric: Vec<f64> = (0..6).map(|i| (hg(h)[i] - hg(-h)[i]) / (2.0 * h)).collect();
    let dot_v = algo::centroidal::centroidal_momentum_matrix_dot_v(mb, &q, &v);
    let got: Vec<f64> = mat_vec(&ag, &a).iter().zip(&dot_v).map(|(x, y)| x + y).collect();
    let e = rel_err(&got, &numeric);
    assert!(e < 1e-6, "{name}: A_G v̇ + Ȧ_G v against central differences of h_G: {e:e}");
}

#[test]
fn identities_on_random_trees_and_solo12() {
    for seed in 0..40u64 {
        let n = 1 + (seed % 12) as usize;
        for floating in [false, true] {
            check(&random_tree(seed, n, floating), seed);
        }
    }
    for seed in 0..4 {
        check(&solo12(true), seed);
        check(&solo12(false), seed);
    }
}

#[test]
fn with_gravity_and_no_contact_the_momentum_changes_by_m_g() {
    let trees = (0..24u64).map(|seed| (seed, random_tree(seed, 1 + (seed % 12) as usize, true)));
    let mut worst = 0.0f64;
    for (seed, mb) in trees.chain([(99, solo12(true))]) {
        let (q, v, _) = state(&mb, seed);
        let vd = algo::root::forward_dynamics(&mb, &q, &v, &vec![0.0; mb.nu()]);
        let ag = algo::centroidal::centroidal_momentum_matrix(&mb, &q);
        let dot_v = algo::centroidal::centroidal_momentum_matrix_dot_v(&mb, &q, &v);
        let got: Vec<f64> = mat_vec(&ag, &vd).iter().zip(&dot_v).map(|(x, y)| x + y).collect();
        let m = algo::centroidal::total_mass(&mb);
        let want: Vec<f64> = mb.gravity.iter().map(|g| m * g).chain([0.0; 3]).collect();
        let e = rel_err(&got, &want);
        assert!(e < 1e-9, "seed {seed}: A_G v̇ + Ȧ_G v = [m g; 0]: got {got:?}, want {want:?}");
        worst = worst.max(e);
    }
    eprintln!("A_G v̇ + Ȧ_G v = [m g; 0]: max relative error {worst:.1e}");
}

/// One RK4 step of `(q, v)` under `forward_dynamics` with zero joint
/// torques, the configuration moved by `integrate` with each stage's velocity.
fn rk4(mb: &MultiBody, q: &[f64], v: &[f64], dt: f64) -> (Vec<f64>, Vec<f64>) {
    let tau = vec![0.0; mb.nu()];
    let fd = |q: &[f64], v: &[f64]| algo::root::forward_dynamics(mb, q, v, &tau);
    let step = |v: &[f64], a: &[f64], h: f64| -> Vec<f64> { v.iter().zip(a).map(|(v, a)| v + h * a).collect() };
    let a1 = fd(q, v);
    let v2 = step(v, &a1, dt / 2.0);
    let a2 = fd(&algo::floating::integrate(q, v, &(dt / 2.0)), &v2);
    let v3 = step(v, &a2, dt / 2.0);
    let a3 = fd(&algo::floating::integrate(q, &v2, &(dt / 2.0)), &v3);
    let v4 = step(v, &a3, dt);
    let a4 = fd(&algo::floating::integrate(q, &v3, &dt), &v4);
    let mean = |x: [&[f64]; 4]| -> Vec<f64> {
        (0..x[0].len()).map(|i| (x[0][i] + 2.0 * x[1][i] + 2.0 * x[2][i] + x[3][i]) / 6.0).collect()
    };
    (algo::floating::integrate(q, &mean([v, &v2, &v3, &v4]), &dt), step(v, &mean([&a1, &a2, &a3, &a4]), dt))
}

/// The largest relative change of `h_G` over 1 s of [`rk4`] steps of `dt`
/// from the seeded state, and the final `(q, v)`.
fn drift(mb: &MultiBody, seed: u64, dt: f64) -> (f64, Vec<f64>, Vec<f64>) {
    let (mut q, mut v, _) = state(mb, seed);
    let h0 = momentum(mb, &q, &v);
    let mut drift = 0.0f64;
    for _ in 0..(1.0 / dt).round() as usize {
        (q, v) = rk4(mb, &q, &v, dt);
        drift = drift.max(rel_err(&momentum(mb, &q, &v), &h0));
    }
    (drift, q, v)
}

/// Free floating, no gravity, zero joint torques (friction and armature are
/// internal): `h_G` stays put. The RK4 above moves the configuration with
/// base twists taken at different points of SE(3) as if they were one
/// vector, which makes it second order on the manifold: the drift is the
/// integrator's, about 1e-8 at 1 ms, and a quarter of it at 0.5 ms.
#[test]
fn free_floating_motion_conserves_the_centroidal_momentum() {
    let robots = [(1, solo12(true)), (3, random_tree(3, 6, true)), (7, random_tree(7, 10, true))];
    for (seed, mut mb) in robots {
        mb.gravity = [0.0; 3];
        let (coarse, q, v) = drift(&mb, seed, 1e-3);
        let (fine, ..) = drift(&mb, seed, 5e-4);
        // The motion is not trivial: the joints and the base moved.
        let (q0, v0, _) = state(&mb, seed);
        assert!(rel_err(&q, &q0) > 1e-2 && rel_err(&v, &v0) > 1e-3, "seed {seed}: nothing moved");
        eprintln!(
            "seed {seed} ({} joints): h_G drifted over 1 s by {coarse:.1e} at 1 ms, {fine:.1e} at 0.5 ms",
            mb.dof()
        );
        assert!(coarse < 1e-7, "seed {seed}: h_G drifted by {coarse:e} at 1 ms");
        assert!(fine < coarse / 3.0, "seed {seed}: the drift does not shrink with the step: {coarse:e}, {fine:e}");
    }
}
