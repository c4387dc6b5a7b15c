//! Property tests on random robots — 1 to 12 joints, both D-H conventions,
//! random `xyz`/`rpy` origins and axes, revolute and prismatic joints,
//! chains and trees, fixed joints carrying mass, with or without joint
//! friction and armature — for the identities of the core: generated (the
//! traced expression graph, which the emitter prints node for node) =
//! recursive, M symmetric positive definite, τ = M q̈ + b, forward dynamics
//! inverts inverse dynamics, the friction and armature terms against the
//! same robot without them, and the power balance.
use kanegen_codegen::description::{Description, JointSpec, Options, Placement};
use kanegen_codegen::model::{Convention, DhParams, Friction, JointKind, Limits, Link};
use kanegen_codegen::parameters::base::BaseParameters;
use kanegen_codegen::parameters::{box_payload, standard_parameters};
use kanegen_codegen::trace::Arguments;
use kanegen_codegen::{algo, trace, Function, MultiBody};
use proptest::prelude::*;

use kanegen_codegen::rng::SplitMix64;

struct Rng(SplitMix64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0.unit()
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        self.0.uniform(lo, hi)
    }
    fn pick(&mut self, n: usize) -> usize {
        ((self.next() * n as f64) as usize).min(n - 1)
    }
    fn vec3(&mut self, r: f64) -> [f64; 3] {
        self.0.array(r)
    }
}

/// A random rigid body: a box of random size and density, turned.
fn random_link(rng: &mut Rng) -> Link {
    let mass = rng.range(0.3, 4.0);
    let [x, y, z] = [rng.range(0.02, 0.3), rng.range(0.02, 0.3), rng.range(0.02, 0.3)];
    let diag = [mass * (y * y + z * z) / 12.0, mass * (x * x + z * z) / 12.0, mass * (x * x + y * y) / 12.0];
    let r = kanegen_codegen::math::Iso::from_xyz_rpy([0.0; 3], rng.vec3(3.0)).rot;
    let inertia = kanegen_codegen::math::rotate_inertia(&r, [diag[0], 0.0, 0.0, diag[1], 0.0, diag[2]]);
    Link { mass, com: rng.vec3(0.2), inertia }
}

/// A random robot of `n` moving joints; with `drive`, each joint also has
/// friction and armature, drawn from a stream of their own so that the
/// geometry and the links are those of the robot without (`drive = false`).
fn random_robot(seed: u64, n: usize, tree: bool, drive: bool) -> MultiBody {
    let (d, options) = random_description(seed, n, tree, drive);
    d.multibody(&options).expect("random robots are valid")
}

/// The description [`random_robot`] lowers, and its options (the tip).
fn random_description(seed: u64, n: usize, tree: bool, drive: bool) -> (Description, Options) {
    let mut rng = Rng(SplitMix64::new(seed));
    let mut drives = Rng(SplitMix64::new(seed ^ 0xF21C_7105));
    // Each coefficient is zero for about a third of the joints.
    let mut coefficient = move |hi: f64| if drive && drives.next() > 0.3 { drives.range(0.0, hi) } else { 0.0 };
    let mut joints: Vec<JointSpec> = Vec::new();
    let mut moving = 0;
    let mut k = 0;
    while moving < n {
        let parent = if joints.is_empty() {
            "base".to_string()
        } else if tree {
            let p = rng.pick(joints.len() + 1);
            if p == joints.len() {
                "base".to_string()
            } else {
                joints[p].child.clone()
            }
        } else {
            joints[joints.len() - 1].child.clone()
        };
        let fixed = k > 0 && rng.next() < 0.15;
        let kind = if fixed {
            JointKind::Fixed
        } else if rng.next() < 0.25 {
            JointKind::Prismatic
        } else {
            JointKind::Revolute
        };
        let quarter = |rng: &mut Rng| (rng.pick(4) as f64 - 1.0) * std::f64::consts::FRAC_PI_2;
        let placement = match rng.pick(3) {
            0 | 1 => Placement::Dh(DhParams {
                convention: if rng.next() < 0.5 { Convention::Standard } else { Convention::Modified },
                a: rng.range(-0.4, 0.4),
                alpha: if rng.next() < 0.5 { quarter(&mut rng) } else { rng.range(-3.0, 3.0) },
                d: rng.range(-0.3, 0.3),
                theta: rng.range(-1.0, 1.0),
            }),
            _ => {
                let axis = if rng.next() < 0.5 {
                    let mut a = [0.0; 3];
                    a[rng.pick(3)] = if rng.next() < 0.5 { 1.0 } else { -1.0 };
                    a
                } else {
                    rng.vec3(1.0)
                };
                Placement::Origin { xyz: rng.vec3(0.3), rpy: rng.vec3(3.0), axis }
            }
        };
        if kind != JointKind::Fixed {
            moving += 1;
        }
        joints.push(JointSpec {
            name: format!("j{k}"),
            parent,
            child: format!("l{k}"),
            kind,
            placement,
            offset: rng.range(-0.5, 0.5),
            limits: Limits::default(),
            link: random_link(&mut rng),
            mimic: false,
            friction: Friction { viscous: coefficient(2.0), coulomb: coefficient(3.0) },
            armature: coefficient(0.5),
        });
        k += 1;
    }
    let tip = joints.iter().rev().find(|j| j.kind != JointKind::Fixed).map(|j| j.child.clone());
    let d = Description {
        name: "random".into(),
        gravity: [0.0, 0.0, -9.81],
        base: "base".into(),
        joints,
        base_link: Default::default(),
        floating: false,
    };
    // Every link a frame, the last first, and the base: on moving bodies,
    // merged fixed children and links fixed to the base.
    let frames = d.joints.iter().rev().map(|j| j.child.clone()).chain(["base".to_string()]).collect();
    (d, Options { tip, lock: vec![], frames, ..Options::default() })
}

fn rel_err(a: &[f64], b: &[f64]) -> f64 {
    // NaN anywhere makes the error NaN, so that `e < tol` fails.
    let max = |m: f64, d: f64| if m.is_nan() || d.is_nan() { f64::NAN } else { m.max(d) };
    let d = a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, max);
    d / b.iter().map(|y| y.abs()).fold(1.0, f64::max)
}

fn state(seed: u64, n: usize) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let mut rng = Rng(SplitMix64::new(seed ^ 0xABCD));
    let v = |rng: &mut Rng, r: f64| (0..n).map(|_| rng.range(-r, r)).collect::<Vec<_>>();
    (v(&mut rng, 3.0), v(&mut rng, 1.5), v(&mut rng, 3.0))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 128, ..ProptestConfig::default() })]

    #[test]
    fn generated_equals_recursive(seed in any::<u64>(), n in 1usize..=12, tree in any::<bool>(), drive in any::<bool>()) {
        let mb = random_robot(seed, n, tree, drive);
        let (q, qd, qdd) = state(seed, n);
        let payload = box_payload(1.5, [0.1, 0.2, 0.05], [0.02, -0.05, 0.1]);
        let pi: Vec<f64> = standard_parameters(&mb).iter().enumerate().map(|(k, p)| p * (0.9 + 0.02 * (k % 10) as f64)).collect();
        // Forward dynamics reads q̈ as τ.
        let a = Arguments { q: &q, qd: &qd, qdd: &qdd, tau: &qdd, payload: &payload, pi: &pi, pose: &[], lambda: &[0.1] };
        // The task-space functions, conditioned by the pose, have their own
        // tests (codegen/tests/task_space.rs).
        for f in Function::EVERY.into_iter().filter(|f| !f.task_space()) {
            let t = trace::trace(&mb, f);
            let args = f.arguments(&a);
            let (got, want) = (t.eval(&args), f.reference(&mb, &args));
            // What goes through the LDLᵀ solve gets the looser bound.
            let tol = if f.inverts_mass_matrix() { 1e-8 } else { 1e-11 };
            prop_assert!(rel_err(&got, &want) < tol, "{}: {:e}", f.name(), rel_err(&got, &want));
        }
        // Kane (centre-of-mass form, the links' own inertias) = Newton–Euler
        // (first moments, grouped inertias) on every random robot too, with
        // the same joint friction and armature terms.
        prop_assert!(rel_err(&algo::kane(&mb, &q, &qd, &qdd), &algo::rnea(&mb, &q, &qd, &qdd)) < 1e-11);
        // body_poses (runs of parallel joints multiplied first) = the plain
        // product ⁰T_i = ⁰T_parent · X_i, left to right.
        let mut plain: Vec<algo::Pose<f64>> = Vec::new();
        for (i, b) in mb.bodies.iter().enumerate() {
            let x = algo::joint_transform(b, &q[i]);
            let pose = b.parent.map_or(x.clone(), |p| plain[p].then(&x));
            plain.push(pose);
        }
        for (got, want) in algo::body_poses(&mb, &q).iter().zip(&plain) {
            let flat = |p: &algo::Pose<f64>| p.to_rows().concat();
            prop_assert!(rel_err(&flat(got), &flat(want)) < 1e-13, "body_poses: {:e}", rel_err(&flat(got), &flat(want)));
        }
    }

    #[test]
    fn each_frame_is_the_tip_of_its_own(seed in any::<u64>(), n in 1usize..=12, tree in any::<bool>()) {
        let (d, options) = random_description(seed, n, tree, false);
        let mb = d.multibody(&options).expect("random robots are valid");
        let (q, qd, _) = state(seed, n);
        let (place, jac) = (algo::frame_placements(&mb, &q), algo::frame_jacobians(&mb, &q));
        let acc = algo::frame_jacobians_dot_v(&mb, &q, &qd);
        prop_assert_eq!(mb.frames.len(), d.joints.len() + 1);
        for (k, f) in mb.frames.iter().enumerate() {
            if f.body.is_none() {
                prop_assert!(jac[k].iter().flatten().chain(&acc[k]).all(|x| *x == 0.0), "{} moves", f.name);
                continue;
            }
            let tip = d.multibody(&Options { tip: Some(f.name.clone()), ..options.clone() }).unwrap();
            prop_assert!(rel_err(&place[k].concat(), &algo::forward_kinematics(&tip, &q).concat()) < 1e-13);
            prop_assert!(rel_err(&jac[k].concat(), &algo::jacobian(&tip, &q).concat()) < 1e-13);
            // J̇ q̇ of the forward pass = the dual-number J̇ of the Jacobian, times q̇.
            let jdot_qd = mat_vec(&algo::jacobian_dot(&tip, &q, &qd), &qd);
            prop_assert!(rel_err(&acc[k], &jdot_qd) < 1e-11, "{}: {:e}", f.name, rel_err(&acc[k], &jdot_qd));
        }
    }

    #[test]
    fn dynamics_identities(seed in any::<u64>(), n in 1usize..=12, tree in any::<bool>(), drive in any::<bool>()) {
        let mb = random_robot(seed, n, tree, drive);
        let (q, qd, qdd) = state(seed, n);
        let m = algo::mass_matrix(&mb, &q);
        // Symmetric positive definite: exact symmetry, positive LDLᵀ pivots.
        let mut l = vec![vec![0.0; n]; n];
        let mut d = vec![0.0; n];
        // M's symmetry is structural (one node for M_ij and M_ji); check the
        // inertia matrix Newton–Euler sees, τ(q, 0, e_j) − τ(q, 0, 0), instead.
        let zeros = vec![0.0; n];
        let g = algo::rnea(&mb, &q, &zeros, &zeros);
        let cols: Vec<Vec<f64>> = (0..n)
            .map(|j| {
                let e: Vec<f64> = (0..n).map(|k| if k == j { 1.0 } else { 0.0 }).collect();
                algo::rnea(&mb, &q, &zeros, &e).iter().zip(&g).map(|(t, g)| t - g).collect()
            })
            .collect();
        let scale = (0..n).map(|i| m[i][i].abs()).fold(1.0, f64::max);
        for j in 0..n {
            for i in 0..n {
                prop_assert!((cols[j][i] - cols[i][j]).abs() < 1e-12 * scale, "RNEA inertia asymmetric at ({}, {})", i, j);
                prop_assert!((cols[j][i] - m[i][j]).abs() < 1e-12 * scale, "CRBA vs RNEA at ({}, {})", i, j);
            }
            d[j] = m[j][j] - (0..j).map(|k| l[j][k] * l[j][k] * d[k]).sum::<f64>();
            prop_assert!(d[j] > 0.0, "pivot {} = {:e}", j, d[j]);
            for i in (j + 1)..n {
                l[i][j] = (m[i][j] - (0..j).map(|k| l[i][k] * l[j][k] * d[k]).sum::<f64>()) / d[j];
            }
        }
        let tau = algo::rnea(&mb, &q, &qd, &qdd);
        let b = algo::bias(&mb, &q, &qd);
        let mqb: Vec<f64> = (0..n).map(|i| (0..n).map(|j| m[i][j] * qdd[j]).sum::<f64>() + b[i]).collect();
        prop_assert!(rel_err(&mqb, &tau) < 1e-11, "τ vs Mq̈ + b: {:e}", rel_err(&mqb, &tau));
        let back = algo::forward_dynamics(&mb, &q, &qd, &tau);
        prop_assert!(rel_err(&back, &qdd) < 1e-7, "FD∘ID: {:e}", rel_err(&back, &qdd));
        // Against the same robot without friction and armature: τ − τ_rigid =
        // F_v q̇ + F_c sign(q̇) + I_a q̈ and M − M_rigid = diag(I_a), per joint.
        let rigid = random_robot(seed, n, tree, false);
        let tau_rigid = algo::rnea(&rigid, &q, &qd, &qdd);
        let m_rigid = algo::mass_matrix(&rigid, &q);
        for (i, b) in mb.bodies.iter().enumerate() {
            let want = b.friction.viscous * qd[i] + b.friction.coulomb * kanegen_codegen::scalar::sign(qd[i]) + b.armature * qdd[i];
            let scale = tau[i].abs().max(1.0);
            prop_assert!((tau[i] - tau_rigid[i] - want).abs() < 1e-12 * scale, "joint {} terms: {} vs {}", i, tau[i] - tau_rigid[i], want);
            for j in 0..n {
                let want = if i == j { b.armature } else { 0.0 };
                prop_assert!((m[i][j] - m_rigid[i][j] - want).abs() < 1e-12 * scale, "M − M_rigid at ({}, {})", i, j);
            }
        }
    }

    #[test]
    fn power_balance(seed in any::<u64>(), n in 1usize..=12, tree in any::<bool>(), drive in any::<bool>()) {
        let mb = random_robot(seed, n, tree, drive);
        let (q0, amp, w) = state(seed, n);
        let at = |t: f64| {
            let q: Vec<f64> = (0..n).map(|i| q0[i] + amp[i] * (w[i] * t).sin()).collect();
            let qd: Vec<f64> = (0..n).map(|i| amp[i] * w[i] * (w[i] * t).cos()).collect();
            let qdd: Vec<f64> = (0..n).map(|i| -amp[i] * w[i] * w[i] * (w[i] * t).sin()).collect();
            (q, qd, qdd)
        };
        let energy = |t: f64| {
            let (q, qd, _) = at(t);
            algo::kinetic_energy(&mb, &q, &qd) + algo::potential_energy(&mb, &q)
        };
        let h = 1e-4;
        for k in 0..5 {
            let t = 0.37 * k as f64;
            let (q, qd, qdd) = at(t);
            // The power into the arm and its rotors (energy with ½ I_a q̇²):
            // what the friction dissipates, q̇ · (F_v q̇ + F_c sign q̇), is not.
            let lost = algo::joint_terms::friction_torques(&mb, &qd);
            let power: f64 =
                algo::rnea(&mb, &q, &qd, &qdd).iter().zip(lost).zip(&qd).map(|((a, f), b)| (a - f) * b).sum();
            let de = (energy(t - 2.0 * h) - 8.0 * energy(t - h) + 8.0 * energy(t + h) - energy(t + 2.0 * h)) / (12.0 * h);
            let scale = power.abs().max(energy(t).abs()).max(1.0);
            prop_assert!((power - de).abs() < 1e-6 * scale, "τ·q̇ = {} vs dE/dt = {}", power, de);
        }
    }
}

/// The central-difference Jacobian of `f` at `x` with step `h`:
/// `[i][j] = ∂f_i/∂x_j`.
fn central_jacobian(f: impl Fn(&[f64]) -> Vec<f64>, x: &[f64], h: f64) -> Vec<Vec<f64>> {
    let cols: Vec<Vec<f64>> = (0..x.len())
        .map(|j| {
            let mut p = x.to_vec();
            p[j] += h;
            let mut m = x.to_vec();
            m[j] -= h;
            f(&p).iter().zip(f(&m)).map(|(a, b)| (a - b) / (2.0 * h)).collect()
        })
        .collect();
    (0..cols[0].len()).map(|i| (0..x.len()).map(|j| cols[j][i]).collect()).collect()
}

/// The central difference of `f` along `d` at `x`: `d/dt f(x + t d)`.
fn central_along(f: impl Fn(&[f64]) -> Vec<f64>, x: &[f64], d: &[f64], h: f64) -> Vec<f64> {
    let p: Vec<f64> = x.iter().zip(d).map(|(x, d)| x + h * d).collect();
    let m: Vec<f64> = x.iter().zip(d).map(|(x, d)| x - h * d).collect();
    f(&p).iter().zip(f(&m)).map(|(a, b)| (a - b) / (2.0 * h)).collect()
}

fn mat_vec(a: &[Vec<f64>], x: &[f64]) -> Vec<f64> {
    a.iter().map(|row| row.iter().zip(x).map(|(a, b)| a * b).sum()).collect()
}

/// The controller functions of the recursive reference (dual numbers over
/// `f64`) on random robots, against central differences and the identities
/// they must satisfy. Written with an explicit `TestRunner` (the strategy
/// of the `proptest!` tests above) so the worst errors over all cases can be
/// printed at the end; 1024 cases take ≈ 0.4 s in release.
#[test]
fn reference_derivatives_and_identities() {
    use proptest::test_runner::{Config, TestRunner};
    use std::cell::RefCell;

    /// Step in q (rad or m): central differences have truncation error
    /// `h²/6 |f'''|` and rounding error `≈ ε |f| / h`, smallest together
    /// near `h = (3ε)^{1/3} ≈ 9e-6`, both `≈ 1e-11 |f|` there.
    const H: f64 = 1e-5;
    /// Step in q̇, τ: τ is quadratic in q̇, q̈ = M⁻¹(τ − b) quadratic in q̇ and
    /// linear in τ, so their central differences are exact (no truncation
    /// term) and only rounding, `ε |f| / h`, is left: a large step is best.
    const H_POLY: f64 = 1.0;
    /// With Coulomb friction τ is quadratic in q̇ only within each orthant:
    /// every |q̇_i| is moved to at least `QD_MIN`, and the q̇ step is smaller,
    /// so that no difference crosses q̇_i = 0.
    const QD_MIN: f64 = 0.2;
    const H_QD_DRIVE: f64 = 0.1;
    /// Finite differences vs the exact derivatives, relative (floor 1).
    const TOL_FD: f64 = 1e-6;
    const NAMES: [&str; 11] = [
        "∂τ/∂q vs FD",
        "∂τ/∂q̇ vs FD",
        "∂q̈/∂q vs FD",
        "∂q̈/∂q̇ vs FD",
        "∂q̈/∂τ vs FD",
        "Ṁ − 2C skew",
        "C q̇ vs b − g − friction",
        "M⁻¹ M vs I",
        "J̇ vs FD of J",
        "J̇q̇ vs J̇ · q̇",
        "J̇q̇ vs FD of J q̇",
    ];
    let tols = [TOL_FD, TOL_FD, TOL_FD, TOL_FD, TOL_FD, 1e-6, 1e-11, 1e-9, TOL_FD, 1e-12, TOL_FD];
    let worst = RefCell::new([0.0f64; 11]);

    let mut runner = TestRunner::new(Config { cases: 1024, failure_persistence: None, ..Config::default() });
    let result = runner.run(&(any::<u64>(), 1usize..=12, any::<bool>(), any::<bool>()), |(seed, n, tree, drive)| {
        let mb = random_robot(seed, n, tree, drive);
        let (q, mut qd, qdd) = state(seed, n);
        let h_qd = if drive { H_QD_DRIVE } else { H_POLY };
        if drive {
            qd = qd.iter().map(|v| v + QD_MIN.copysign(*v)).collect();
        }
        // τ = ID(q, q̇, q̈), so the forward dynamics is evaluated where q̈ is moderate.
        let tau = algo::rnea(&mb, &q, &qd, &qdd);
        let flat = |m: &[Vec<f64>]| m.concat();

        let (_, dq, dqd) = algo::torques_derivatives(&mb, &q, &qd, &qdd);
        let fd_dq = central_jacobian(|x| algo::rnea(&mb, x, &qd, &qdd), &q, H);
        let fd_dqd = central_jacobian(|x| algo::rnea(&mb, &q, x, &qdd), &qd, h_qd);

        let (_, aq, aqd, at) = algo::forward_dynamics_derivatives(&mb, &q, &qd, &tau);
        let fd_aq = central_jacobian(|x| algo::forward_dynamics(&mb, x, &qd, &tau), &q, H);
        let fd_aqd = central_jacobian(|x| algo::forward_dynamics(&mb, &q, x, &tau), &qd, h_qd);
        let fd_at = central_jacobian(|x| algo::forward_dynamics(&mb, &q, &qd, x), &tau, H_POLY);

        // Ṁ − 2C skew, Ṁ = (M(q + h q̇) − M(q − h q̇)) / 2h; ‖S + Sᵀ‖ relative to ‖Ṁ‖ (floor 1).
        let c = algo::coriolis_matrix(&mb, &q, &qd);
        let md = central_along(|x| flat(&algo::mass_matrix(&mb, x)), &q, &qd, H);
        let sym: Vec<f64> = (0..n * n)
            .map(|k| (md[k] - 2.0 * c[k / n][k % n]) + (md[(k % n) * n + k / n] - 2.0 * c[k % n][k / n]))
            .collect();
        let md_scale = md.iter().fold(1.0f64, |a, x| a.max(x.abs()));
        let skew = sym.iter().fold(0.0f64, |a, x| a.max(x.abs())) / md_scale;

        // C is the rigid-body Coriolis matrix: C q̇ = b − g − (F_v q̇ + F_c sign q̇).
        let friction = algo::joint_terms::friction_torques(&mb, &qd);
        let b_g: Vec<f64> = algo::bias(&mb, &q, &qd)
            .iter()
            .zip(algo::gravity(&mb, &q))
            .zip(friction)
            .map(|((b, g), f)| b - g - f)
            .collect();
        let (m, minv) = (algo::mass_matrix(&mb, &q), algo::mass_matrix_inverse(&mb, &q));
        let minv_m: Vec<f64> = (0..n * n).map(|k| (0..n).map(|l| minv[k / n][l] * m[l][k % n]).sum::<f64>()).collect();
        let eye: Vec<f64> = (0..n * n).map(|k| if k / n == k % n { 1.0 } else { 0.0 }).collect();

        let jd = algo::jacobian_dot(&mb, &q, &qd);
        let fd_jd = central_along(|x| algo::jacobian(&mb, x).concat(), &q, &qd, H);
        let jdqd = algo::jacobian_dot_qd(&mb, &q, &qd);

        let errs = [
            rel_err(&flat(&fd_dq), &flat(&dq)),
            rel_err(&flat(&fd_dqd), &flat(&dqd)),
            rel_err(&flat(&fd_aq), &flat(&aq)),
            rel_err(&flat(&fd_aqd), &flat(&aqd)),
            rel_err(&flat(&fd_at), &flat(&at)),
            skew,
            rel_err(&mat_vec(&c, &qd), &b_g),
            rel_err(&minv_m, &eye),
            rel_err(&fd_jd, &jd.concat()),
            rel_err(&jdqd, &mat_vec(&jd, &qd)),
            rel_err(&central_along(|x| mat_vec(&algo::jacobian(&mb, x), &qd), &q, &qd, H), &jdqd),
        ];
        {
            let mut w = worst.borrow_mut();
            for (w, e) in w.iter_mut().zip(errs) {
                *w = w.max(e);
            }
        }
        for ((name, e), tol) in NAMES.iter().zip(errs).zip(tols) {
            prop_assert!(e < tol, "{} (n = {}, tree = {}): {:e} > {:e}", name, n, tree, e, tol);
        }
        Ok(())
    });
    let worst = worst.into_inner();
    eprintln!(
        "reference on random robots, worst over the cases run: {}",
        NAMES.iter().zip(worst).map(|(n, e)| format!("{n} {e:.2e}")).collect::<Vec<_>>().join(", ")
    );
    if let Err(e) = result {
        panic!("{e}");
    }
}

/// `Y x`.
fn matvec(y: &[Vec<f64>], x: &[f64]) -> Vec<f64> {
    y.iter().map(|row| row.iter().zip(x).map(|(a, b)| a * b).sum()).collect()
}

/// Whether ten parameters per body are those of rigid bodies: mass > 0,
/// and the inertia about the centre of mass passes [`Link::check`].
fn physical(pi: &[f64]) -> bool {
    pi.chunks(10).all(|p| {
        let m = p[0];
        if m <= 0.0 {
            return false;
        }
        let c = [p[1] / m, p[2] / m, p[3] / m];
        let shift =
            |i: usize, j: usize| m * (if i == j { c[0] * c[0] + c[1] * c[1] + c[2] * c[2] } else { 0.0 } - c[i] * c[j]);
        let idx = [(0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2)];
        let inertia = std::array::from_fn(|k| p[4 + k] - shift(idx[k].0, idx[k].1));
        Link { mass: m, com: c, inertia }.check().is_ok()
    })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    /// τ = Y π and τ = Y_b K π for random parameters; parameters with equal
    /// base parameters give equal torques; a payload is a rigid link fixed
    /// at the tip.
    #[test]
    fn inertial_parameters_are_data(seed in any::<u64>(), n in 1usize..=8, tree in any::<bool>(), drive in any::<bool>()) {
        let (description, options) = random_description(seed, n, tree, drive);
        let mb = description.multibody(&options).unwrap();
        let mut rigid = mb.clone();
        for b in &mut rigid.bodies {
            b.friction = Friction::default();
            b.armature = 0.0;
        }
        let base = BaseParameters::of(&mb);
        let pi = standard_parameters(&mb);
        let mut rng = SplitMix64::new(seed ^ 0x9E37);
        let random: Vec<f64> = (0..10 * n).map(|_| rng.uniform(-1.0, 1.0)).collect();
        // A direction K cannot see: a dependent parameter, minus what its
        // base parameters carry of it.
        let mut unseen = vec![0.0; 10 * n];
        for (d, _) in (0..10 * n).map(|c| (c, ())).filter(|(c, _)| !base.kept.contains(c)) {
            unseen[d] += rng.uniform(-1.0, 1.0);
        }
        let shadow: Vec<f64> = base.of_parameters(&unseen);
        for (b, k) in base.kept.iter().enumerate() {
            unseen[*k] -= shadow[b];
        }
        // Small enough that the robot stays physical.
        let scale = 1e-3 * pi.iter().fold(0.0f64, |a, p| a.max(p.abs()));
        let moved: Vec<f64> = pi.iter().zip(&unseen).map(|(p, u)| p + scale * u).collect();
        prop_assume!(physical(&pi) && physical(&moved));
        let (a, b) = (rigid.with_parameters(&pi).unwrap(), rigid.with_parameters(&moved).unwrap());
        prop_assert!(rel_err(&base.of_parameters(&moved), &base.of_parameters(&pi)) < 1e-12);
        // The payload as a link fixed at the tip, merged by the lowering.
        let payload_link = random_link(&mut Rng(SplitMix64::new(seed ^ 0x51)));
        let payload = payload_link.spatial_inertia::<f64>().parameters();
        let mut extended = description.clone();
        let tip = options.tip.clone().unwrap();
        extended.joints.push(JointSpec {
            name: "payload_joint".into(),
            parent: tip,
            child: "payload".into(),
            kind: JointKind::Fixed,
            placement: Placement::Origin { xyz: [0.0; 3], rpy: [0.0; 3], axis: [0.0, 0.0, 1.0] },
            offset: 0.0,
            limits: Limits::default(),
            link: payload_link,
            mimic: false,
            friction: Friction::default(),
            armature: 0.0,
        });
        let with_link = extended.multibody(&options).unwrap();
        for k in 0..5 {
            let (q, qd, qdd) = state(seed.wrapping_add(k), n);
            let tau = algo::rnea(&rigid, &q, &qd, &qdd);
            let y = algo::regressor(&mb, &q, &qd, &qdd);
            prop_assert!(rel_err(&matvec(&y, &pi), &tau) < 1e-12);
            let other = algo::rnea(&rigid.with_parameters(&random).unwrap(), &q, &qd, &qdd);
            prop_assert!(rel_err(&matvec(&y, &random), &other) < 1e-12);
            let yb: Vec<Vec<f64>> = y.iter().map(|r| base.columns(r)).collect();
            prop_assert!(rel_err(&matvec(&yb, &base.of_parameters(&random)), &other) < 1e-10);
            let (ta, tb) = (algo::rnea(&a, &q, &qd, &qdd), algo::rnea(&b, &q, &qd, &qdd));
            prop_assert!(rel_err(&ta, &tb) < 1e-10, "equal base parameters, torques differ: {:e}", rel_err(&ta, &tb));
            let want = algo::rnea(&with_link, &q, &qd, &qdd);
            let got = algo::torques_with_payload(&mb, &q, &qd, &qdd, &payload);
            prop_assert!(rel_err(&got, &want) < 1e-12, "payload torques: {:e}", rel_err(&got, &want));
            let (mp, ml) = (algo::mass_matrix_with_payload(&mb, &q, &payload), algo::mass_matrix(&with_link, &q));
            prop_assert!(rel_err(&mp.concat(), &ml.concat()) < 1e-12);
            prop_assert_eq!(algo::torques_with_payload(&mb, &q, &qd, &qdd, &[0.0; 10]), algo::rnea(&mb, &q, &qd, &qdd));
        }
    }
}
