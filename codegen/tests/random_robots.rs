//! Property tests on random robots — 1 to 12 joints, both D-H conventions,
//! random `xyz`/`rpy` origins and axes, revolute and prismatic joints,
//! chains and trees, fixed joints carrying mass — for the identities of the
//! core: generated (the traced expression graph, which the emitter prints
//! node for node) = recursive, M symmetric positive definite, τ = M q̈ + b,
//! forward dynamics inverts inverse dynamics, and the power balance.
use kanegen_codegen::description::{Description, JointSpec, Options, Placement};
use kanegen_codegen::model::{Convention, DhParams, JointKind, Limits, Link};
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

fn random_robot(seed: u64, n: usize, tree: bool) -> MultiBody {
    let mut rng = Rng(SplitMix64::new(seed));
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
        });
        k += 1;
    }
    let tip = joints.iter().rev().find(|j| j.kind != JointKind::Fixed).map(|j| j.child.clone());
    let d = Description { name: "random".into(), gravity: [0.0, 0.0, -9.81], base: "base".into(), joints };
    d.multibody(&Options { tip, lock: vec![] }).expect("random robots are valid")
}

fn rel_err(a: &[f64], b: &[f64]) -> f64 {
    let d = a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max);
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
    fn generated_equals_recursive(seed in any::<u64>(), n in 1usize..=12, tree in any::<bool>()) {
        let mb = random_robot(seed, n, tree);
        let (q, qd, qdd) = state(seed, n);
        for f in Function::EVERY {
            let t = trace::trace(&mb, f);
            let all: [&[f64]; 3] = [&q, &qd, &qdd];
            let args = &all[..f.args().len()];
            let (got, want) = (t.eval(args), f.reference(&mb, args));
            let tol = match f {
                Function::ForwardDynamics | Function::ForwardDynamicsDerivatives | Function::MassMatrixInverse => 1e-8,
                _ => 1e-11,
            };
            prop_assert!(rel_err(&got, &want) < tol, "{}: {:e}", f.name(), rel_err(&got, &want));
        }
        // Kane = Newton–Euler on every random robot too.
        prop_assert!(rel_err(&algo::kane(&mb, &q, &qd, &qdd), &algo::rnea(&mb, &q, &qd, &qdd)) < 1e-11);
    }

    #[test]
    fn dynamics_identities(seed in any::<u64>(), n in 1usize..=12, tree in any::<bool>()) {
        let mb = random_robot(seed, n, tree);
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
    }

    #[test]
    fn power_balance(seed in any::<u64>(), n in 1usize..=12, tree in any::<bool>()) {
        let mb = random_robot(seed, n, tree);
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
            let power: f64 = algo::rnea(&mb, &q, &qd, &qdd).iter().zip(&qd).map(|(a, b)| a * b).sum();
            let de = (energy(t - 2.0 * h) - 8.0 * energy(t - h) + 8.0 * energy(t + h) - energy(t + 2.0 * h)) / (12.0 * h);
            let scale = power.abs().max(energy(t).abs()).max(1.0);
            prop_assert!((power - de).abs() < 1e-6 * scale, "τ·q̇ = {} vs dE/dt = {}", power, de);
        }
    }
}
