//! Solo12 standing on its four feet (issue 23, item 5): the standing
//! torques hold it still (`v̇ = 0` to 1e-10, the feet carry `m g`), a 2 s
//! simulation at 1 kHz with them stays put, and the generated
//! `contact_dynamics` equals the recursion.
//!
//! The standing torques: `λ` the minimum-norm solution of the base rows
//! `g_b(q) = J_{c,b}ᵀ λ` (`J_{c,b}` the 12 × 6 base columns of the feet's
//! stacked linear Jacobian), `τ = g_j(q) − J_{c,j}ᵀ λ`.

use crate::common::generated_code;
use crate::common::solo12;

use crate::common::reference_values::nan_max;
use kanegen_codegen::{trace, Function, MultiBody};
use solo12::{flat, max_abs, rel_err, robot, states, total_mass};
use std::fmt::Write as _;

/// The Baumgarte gain of the simulation (1/s).
const KD: f64 = 50.0;
/// The simulation: 2 s at 1 kHz.
const DT: f64 = 1e-3;
const STEPS: usize = 2000;

fn call(mb: &MultiBody, f: Function, args: &[&[f64]]) -> Vec<f64> {
    f.reference(mb, args)
}

/// A standing pose: base level, front knees back, hind knees forward, the
/// feet on the ground `z = 0`.
fn standing_pose(mb: &MultiBody) -> Vec<f64> {
    let legs = [[0.0, 0.8, -1.6], [0.0, 0.8, -1.6], [0.0, -0.8, 1.6], [0.0, -0.8, 1.6]];
    let mut q: Vec<f64> = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0].into_iter().chain(legs.into_iter().flatten()).collect();
    let lowest = feet(mb, &q).iter().map(|p| p[2]).fold(f64::INFINITY, f64::min);
    q[2] = -lowest;
    q
}

/// The feet's positions in the world (m).
fn feet(mb: &MultiBody, q: &[f64]) -> Vec<[f64; 3]> {
    call(mb, Function::FramePlacements, &[q]).chunks(16).map(|m| [m[3], m[7], m[11]]).collect()
}

/// `x` solving the `n × n` system `a x = b` (Gaussian elimination, partial pivoting).
fn solve(mut a: Vec<Vec<f64>>, mut b: Vec<f64>) -> Vec<f64> {
    let n = b.len();
    for c in 0..n {
        let p = (c..n).max_by(|&i, &j| a[i][c].abs().total_cmp(&a[j][c].abs())).unwrap();
        a.swap(c, p);
        b.swap(c, p);
        for r in c + 1..n {
            let k = a[r][c] / a[c][c];
            for j in c..n {
                a[r][j] -= k * a[c][j];
            }
            b[r] -= k * b[c];
        }
    }
    let mut x = vec![0.0; n];
    for r in (0..n).rev() {
        x[r] = (b[r] - (r + 1..n).map(|j| a[r][j] * x[j]).sum::<f64>()) / a[r][r];
    }
    x
}

/// The standing torques at `q` and their `λ` (12: the feet's forces, N).
fn standing_torques(mb: &MultiBody, q: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let nv = mb.nv();
    let jac = call(mb, Function::FrameJacobians, &[q]);
    let rows: Vec<&[f64]> = jac.chunks(nv).collect();
    let jc: Vec<&[f64]> = (0..4).flat_map(|k| rows[6 * k..6 * k + 3].to_vec()).collect();
    let g = call(mb, Function::Gravity, &[q]);
    // λ = J_b (J_bᵀ J_b)⁻¹ g_b, J_b = jc[..][..6].
    let normal: Vec<Vec<f64>> =
        (0..6).map(|i| (0..6).map(|j| jc.iter().map(|r| r[i] * r[j]).sum()).collect()).collect();
    let y = solve(normal, g[..6].to_vec());
    let lambda: Vec<f64> = jc.iter().map(|r| (0..6).map(|k| r[k] * y[k]).sum()).collect();
    let tau = (6..nv).map(|k| g[k] - jc.iter().zip(&lambda).map(|(r, l)| r[k] * l).sum::<f64>()).collect();
    (tau, lambda)
}

/// At the standing pose and at the seeded states' configurations (v = 0):
/// `v̇ = 0` to 1e-10, the forces are `λ` to 1e-10 relative, and they sum
/// to `(0, 0, m g)` to 1e-10 relative (`m` the model's mass, as Pinocchio's
/// `computeTotalMass`), on the recursion and the traced graph.
#[test]
fn the_standing_torques_hold_solo12_still() {
    let mb = robot(0.0);
    let traced = trace::trace(&mb, Function::ContactDynamics);
    let mut poses = vec![standing_pose(&mb)];
    poses.extend(states().iter().map(|s| flat(&s["q"])));
    let weight = total_mass() * 9.81;
    let zero = vec![0.0; mb.nv()];
    for q in &poses {
        let (tau, lambda) = standing_torques(&mb, q);
        for out in [call(&mb, Function::ContactDynamics, &[q, &zero, &tau]), traced.eval(&[q, &zero, &tau])] {
            let (vd, f) = out.split_at(mb.nv());
            assert!(max_abs(vd) < 1e-10, "v̇ = {vd:?}");
            assert!(rel_err(f, &lambda) < 1e-10, "f = {f:?}, λ = {lambda:?}");
            let sum: Vec<f64> = (0..3).map(|k| f.chunks(3).map(|c| c[k]).sum()).collect();
            assert!(rel_err(&sum, &[0.0, 0.0, weight]) < 1e-10, "Σ f = {sum:?}, m g = {weight}");
        }
    }
}

/// The drift of a standing run: the base position (m), the base rotation
/// (rad, `|log(R₀ᵀ R)|`), the feet's positions (m), the largest `|v|`.
#[derive(Debug)]
struct Drift {
    base: f64,
    rotation: f64,
    feet: f64,
    speed: f64,
}

fn drift(mb: &MultiBody, q0: &[f64], q: &[f64], v: &[f64]) -> Drift {
    let d = call(mb, Function::Difference, &[q0, q]);
    let (f0, f) = (feet(mb, q0), feet(mb, q));
    let feet = f0.iter().zip(&f).flat_map(|(a, b)| (0..3).map(move |k| (a[k] - b[k]).abs())).fold(0.0, nan_max);
    Drift {
        base: (0..3).map(|k| (q[k] - q0[k]).abs()).fold(0.0, nan_max),
        rotation: (d[3] * d[3] + d[4] * d[4] + d[5] * d[5]).sqrt(),
        feet,
        speed: max_abs(v),
    }
}

/// Semi-implicit Euler with `integrate`: `v ← v + v̇ dt`, `q ← q ⊕ v dt`,
/// 2000 steps of 1 ms with the standing torques held constant and
/// `K_d = 50 /s`; the base, its rotation and the feet stay within 1e-9
/// (m, rad) and `|v| < 1e-8`.
#[test]
fn solo12_stands_for_two_seconds() {
    let mb = robot(KD);
    let q0 = standing_pose(&mb);
    let (tau, _) = standing_torques(&mb, &q0);
    let (mut q, mut v) = (q0.clone(), vec![0.0; mb.nv()]);
    for _ in 0..STEPS {
        let out = call(&mb, Function::ContactDynamics, &[&q, &v, &tau]);
        for (v, a) in v.iter_mut().zip(&out[..mb.nv()]) {
            *v += a * DT;
        }
        q = call(&mb, Function::Integrate, &[&q, &v, &[DT]]);
    }
    let d = drift(&mb, &q0, &q, &v);
    eprintln!("Solo12 standing, 2 s at 1 kHz, K_d = {KD} /s (recursion): {d:?}");
    assert!(d.base < 1e-9 && d.rotation < 1e-9 && d.feet < 1e-9 && d.speed < 1e-8, "{d:?}");
}

/// A Rust array literal of `values`.
fn array(values: &[f64]) -> String {
    let items: Vec<String> = values.iter().map(|v| format!("{v:?}")).collect();
    format!("[{}]", items.join(", "))
}

/// The generated module (Rust, `rustc -O`) against the recursion at the
/// seeded states (`K_d` = 50 /s) to 1e-12 relative, and the same standing
/// simulation run on the generated `contact_dynamics` and `integrate`, to
/// the same drift bounds.
#[test]
fn generated_contact_dynamics_equals_the_recursion_and_stands() {
    let mb = robot(KD);
    let functions = [Function::ContactDynamics, Function::Integrate];
    let generated = solo12::config(KD).functions(&functions).f32(false).x4(false).module("solo").generate().unwrap();
    let q0 = standing_pose(&mb);
    let (tau0, _) = standing_torques(&mb, &q0);
    let mut main = String::from("fn main() {\n");
    for (k, s) in states().iter().enumerate() {
        let args = ["q", "v", "tau"].map(|key| array(&flat(&s[key])));
        let _ = writeln!(main, "    let (vd, f) = solo::contact_dynamics(&{}, &{}, &{});", args[0], args[1], args[2]);
        let _ = writeln!(main, "    println!(\"{{:?}}\", [vd.to_vec(), f.concat()].concat()); // state {k}");
    }
    let _ = writeln!(
        main,
        "    let (mut q, mut v, tau) = ({}, [0.0f64; 18], {});\n    for _ in 0..{STEPS} {{\n        \
         let (vd, _) = solo::contact_dynamics(&q, &v, &tau);\n        for k in 0..18 {{ v[k] += vd[k] * {DT:?}; }}\n        \
         q = solo::integrate(&q, &v, {DT:?});\n    }}\n    println!(\"{{:?}}\", [q.to_vec(), v.to_vec()].concat());",
        array(&q0),
        array(&tau0)
    );
    main.push_str("}\n");
    let dir = generated_code::scratch("contact-standing");
    generated_code::rustc(&dir, &format!("{}\n{main}", generated.code), &["-o", "standing"]);
    let out = std::process::Command::new(dir.join("standing")).output().unwrap();
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let rows: Vec<Vec<f64>> = text
        .lines()
        .map(|l| l.trim_matches(['[', ']']).split(", ").map(|x| x.parse().expect("a number")).collect())
        .collect();
    assert_eq!(rows.len(), states().len() + 1);
    let mut worst = 0.0f64;
    for (s, got) in states().iter().zip(&rows) {
        let want = call(&mb, Function::ContactDynamics, &[&flat(&s["q"]), &flat(&s["v"]), &flat(&s["tau"])]);
        worst = worst.max(rel_err(got, &want));
    }
    eprintln!("generated contact_dynamics against the recursion: max relative error {worst:.1e}");
    assert!(worst < 1e-12, "{worst:e}");
    let last = rows.last().unwrap();
    let d = drift(&mb, &q0, &last[..19], &last[19..]);
    eprintln!("Solo12 standing, 2 s at 1 kHz, K_d = {KD} /s (generated code): {d:?}");
    assert!(d.base < 1e-9 && d.rotation < 1e-9 && d.feet < 1e-9 && d.speed < 1e-8, "{d:?}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// The Baumgarte term: `J_c v̇ + J̇_c v = −K_d J_c v` makes the contact
/// velocities `J_c v` decay as `e^(−K_d t)`. From the standing pose with a
/// velocity that moves the feet (`|J_c v₀|` ≈ 0.1 m/s), 100 steps of 1 ms:
/// with `K_d = 50 /s` `|J_c v|` falls by `(1 − K_d dt)^100` = 5.9e-3 (semi-
/// implicit Euler's factor; `e^-5` = 6.7e-3) to 1 %, and with `K_d = 0` it
/// stays within 1 % of `|J_c v₀|` (measured 0.1 % and 0.00 %).
#[test]
fn baumgarte_damps_the_contact_velocities() {
    for (kd, want) in [(KD, (1.0 - KD * DT).powi(100)), (0.0, 1.0)] {
        let mb = robot(kd);
        let q0 = standing_pose(&mb);
        let (tau, _) = standing_torques(&mb, &q0);
        let contact_speed = |q: &[f64], v: &[f64]| {
            let jac = call(&mb, Function::FrameJacobians, &[q]);
            let rows: Vec<&[f64]> = jac.chunks(mb.nv()).collect();
            let jv: Vec<f64> = (0..4)
                .flat_map(|k| rows[6 * k..6 * k + 3].to_vec())
                .map(|r| r.iter().zip(v).map(|(a, b)| a * b).sum())
                .collect();
            jv.iter().map(|x| x * x).sum::<f64>().sqrt()
        };
        let mut v: Vec<f64> = (0..mb.nv()).map(|i| 0.05 * (0.7 * i as f64 + 0.3).cos()).collect();
        let mut q = q0.clone();
        let start = contact_speed(&q, &v);
        for _ in 0..100 {
            let out = call(&mb, Function::ContactDynamics, &[&q, &v, &tau]);
            for (v, a) in v.iter_mut().zip(&out[..mb.nv()]) {
                *v += a * DT;
            }
            q = call(&mb, Function::Integrate, &[&q, &v, &[DT]]);
        }
        let ratio = contact_speed(&q, &v) / start;
        eprintln!("K_d = {kd} /s: |J_c v| from {start:.3e} m/s, ratio after 0.1 s {ratio:.4e} (expected {want:.4e})");
        assert!(start > 0.05 && (ratio / want - 1.0).abs() < 0.01, "K_d {kd}: ratio {ratio:e}, expected {want:e}");
    }
}
