//! Frames and point-contact dynamics of a floating base (issue 23, items 2
//! and 5) on Solo12 with its four feet: against Pinocchio 4.1.0
//! (`benches/pinocchio/data/solo12_contacts.toml`: `oMf`,
//! `getFrameJacobian(LOCAL_WORLD_ALIGNED)`, `getFrameClassicalAcceleration`,
//! `forwardDynamics` with the stacked 12×18 Jacobian) to 1e-9 relative,
//! against central differences along `integrate`, the KKT equations to
//! 1e-10, and the errors of bad contacts.

use crate::common::solo12;

use kanegen_codegen::{trace, Config, Function, MultiBody};
use solo12::{flat, max_abs, rel_err, robot, states, FEET, SOLO};

const TOL: f64 = 1e-9;

fn call(mb: &MultiBody, f: Function, args: &[&[f64]]) -> Vec<f64> {
    f.reference(mb, args)
}

#[test]
fn frames_and_contact_dynamics_equal_pinocchio() {
    let cases: [(Function, &[&str], &[&str]); 5] = [
        (Function::FramePlacements, &["q"], &["frame_placements"]),
        (Function::FrameJacobians, &["q"], &["frame_jacobians"]),
        (Function::FrameJacobiansDotV, &["q", "v"], &["frame_jacobians_dot_v"]),
        (Function::ContactDynamics, &["q", "v", "tau"], &["contact_accelerations", "contact_forces"]),
        (Function::ImpulseDynamics, &["q", "v"], &["impulse_velocities", "impulses"]),
    ];
    let mut worst = Vec::new();
    for (f, args, keys) in cases {
        let mut w = (0.0f64, 0.0f64);
        for s in states() {
            let kd = s["baumgarte_kd"].as_float().unwrap();
            let mb = robot(kd);
            let traced = trace::trace(&mb, f);
            let values: Vec<Vec<f64>> = args.iter().map(|a| flat(&s[*a])).collect();
            let slices: Vec<&[f64]> = values.iter().map(Vec::as_slice).collect();
            let want: Vec<f64> = keys.iter().flat_map(|k| flat(&s[*k])).collect();
            w.0 = w.0.max(rel_err(&call(&mb, f, &slices), &want));
            w.1 = w.1.max(rel_err(&traced.eval(&slices), &want));
        }
        worst.push((f.name(), w));
    }
    eprintln!("max relative error against Pinocchio (reference, graph): {worst:?}");
    for (name, (r, g)) in worst {
        assert!(r < TOL && g < TOL, "{name}: reference {r:e}, graph {g:e}");
    }
}

/// The configuration after moving along `v` for `t` seconds.
fn moved(mb: &MultiBody, q: &[f64], v: &[f64], t: f64) -> Vec<f64> {
    call(mb, Function::Integrate, &[q, v, &[t]])
}

/// Each frame's origin (m, world) and `J v` (its classical velocity).
fn origins(mb: &MultiBody, q: &[f64]) -> Vec<f64> {
    let t = call(mb, Function::FramePlacements, &[q]);
    t.chunks(16).flat_map(|m| [m[3], m[7], m[11]]).collect()
}

fn j_times(mb: &MultiBody, q: &[f64], v: &[f64]) -> Vec<f64> {
    let jac = call(mb, Function::FrameJacobians, &[q]);
    jac.chunks(v.len()).map(|row| row.iter().zip(v).map(|(a, b)| a * b).sum()).collect()
}

/// `J v = d/dt p(q ⊕ v t)` (linear rows), and `J̇ v = d/dt (J v)` along the
/// same curve (both rows: `d/dt [ṗ; ω]` at constant `v`), by central
/// differences of step 1e-6 s, to 1e-7 relative.
#[test]
fn frame_jacobians_and_their_rates_are_derivatives_along_integrate() {
    let mb = robot(0.0);
    let h = 1e-6;
    for s in states() {
        let (q, v) = (flat(&s["q"]), flat(&s["v"]));
        let (plus, minus) = (moved(&mb, &q, &v, h), moved(&mb, &q, &v, -h));
        let (op, om) = (origins(&mb, &plus), origins(&mb, &minus));
        let fd: Vec<f64> = op.iter().zip(&om).map(|(a, b)| (a - b) / (2.0 * h)).collect();
        let jv = j_times(&mb, &q, &v);
        let linear: Vec<f64> = jv.chunks(6).flat_map(|r| r[..3].to_vec()).collect();
        let e = rel_err(&linear, &fd);
        assert!(e < 1e-7, "J v against d/dt p: {e:e}");
        let (jp, jm) = (j_times(&mb, &plus, &v), j_times(&mb, &minus, &v));
        let fd: Vec<f64> = jp.iter().zip(&jm).map(|(a, b)| (a - b) / (2.0 * h)).collect();
        let e = rel_err(&call(&mb, Function::FrameJacobiansDotV, &[&q, &v]), &fd);
        assert!(e < 1e-7, "J̇ v against d/dt (J v): {e:e}");
    }
}

/// `J_c` (12 × 18, the feet's linear rows) and `J̇_c v` of the reference.
fn contact_rows(mb: &MultiBody, q: &[f64], v: &[f64]) -> (Vec<Vec<f64>>, Vec<f64>) {
    let jac = call(mb, Function::FrameJacobians, &[q]);
    let rows: Vec<Vec<f64>> = jac.chunks(mb.nv()).map(<[f64]>::to_vec).collect();
    let jc = (0..4).flat_map(|k| rows[6 * k..6 * k + 3].to_vec()).collect();
    let dv = call(mb, Function::FrameJacobiansDotV, &[q, v]);
    (jc, (0..4).flat_map(|k| dv[6 * k..6 * k + 3].to_vec()).collect())
}

/// `J_c v̇ + J̇_c v = −K_d J_c v` to 1e-10 (K_d = 0 and 20 /s), and
/// `M v̇ + b = Sᵀ τ + J_cᵀ f` to 1e-10 relative to the largest of `|b|`,
/// `|τ|` and `|J_cᵀ f|`, at the seeded states, on the recursion and the graph.
#[test]
fn contact_dynamics_holds_the_contacts_and_the_equations_of_motion() {
    for kd in [0.0, 20.0] {
        let mb = robot(kd);
        let traced = trace::trace(&mb, Function::ContactDynamics);
        for s in states() {
            let (q, v, tau) = (flat(&s["q"]), flat(&s["v"]), flat(&s["tau"]));
            for out in [call(&mb, Function::ContactDynamics, &[&q, &v, &tau]), traced.eval(&[&q, &v, &tau])] {
                let (vd, f) = out.split_at(mb.nv());
                let (jc, drift) = contact_rows(&mb, &q, &v);
                let residual: Vec<f64> = (0..12)
                    .map(|i| {
                        let dot = |x: &[f64]| jc[i].iter().zip(x).map(|(a, b)| a * b).sum::<f64>();
                        dot(vd) + drift[i] + kd * dot(&v)
                    })
                    .collect();
                assert!(max_abs(&residual) < 1e-10, "K_d {kd}: constraint residual {:e}", max_abs(&residual));
                let m = call(&mb, Function::MassMatrix, &[&q]);
                let b = call(&mb, Function::Bias, &[&q, &v]);
                let nv = mb.nv();
                let jtf: Vec<f64> = (0..nv).map(|k| (0..12).map(|i| jc[i][k] * f[i]).sum()).collect();
                let st: Vec<f64> = (0..nv).map(|k| if k < 6 { 0.0 } else { tau[k - 6] }).collect();
                let eom: Vec<f64> = (0..nv)
                    .map(|i| (0..nv).map(|j| m[i * nv + j] * vd[j]).sum::<f64>() + b[i] - st[i] - jtf[i])
                    .collect();
                let scale = [max_abs(&b), max_abs(&tau), max_abs(&jtf), 1.0].into_iter().fold(0.0, f64::max);
                assert!(max_abs(&eom) < 1e-10 * scale, "K_d {kd}: M v̇ + b − Sᵀτ − J_cᵀ f = {:e}", max_abs(&eom));
            }
        }
    }
}

/// A landing: `J_c v⁺ = 0` and `M (v⁺ − v) = J_cᵀ Λ`, at the seeded states,
/// on the recursion and the graph; and the impact takes kinetic energy,
/// never gives it (`½ v⁺ᵀ M v⁺ ≤ ½ vᵀ M v`).
#[test]
fn impulse_dynamics_stops_the_feet_and_conserves_momentum_through_them() {
    let mb = robot(0.0);
    let nv = mb.nv();
    let traced = trace::trace(&mb, Function::ImpulseDynamics);
    for s in states() {
        let (q, v) = (flat(&s["q"]), flat(&s["v"]));
        for out in [call(&mb, Function::ImpulseDynamics, &[&q, &v]), traced.eval(&[&q, &v])] {
            let (after, impulses) = out.split_at(nv);
            let (jc, _) = contact_rows(&mb, &q, &v);
            let feet: Vec<f64> = jc.iter().map(|row| row.iter().zip(after).map(|(a, b)| a * b).sum()).collect();
            assert!(max_abs(&feet) < 1e-10, "J_c v⁺ = {:e}", max_abs(&feet));
            let m = call(&mb, Function::MassMatrix, &[&q]);
            let jtl: Vec<f64> = (0..nv).map(|k| (0..12).map(|i| jc[i][k] * impulses[i]).sum()).collect();
            let momentum: Vec<f64> =
                (0..nv).map(|i| (0..nv).map(|j| m[i * nv + j] * (after[j] - v[j])).sum::<f64>() - jtl[i]).collect();
            let scale = max_abs(&jtl).max(1.0);
            assert!(max_abs(&momentum) < 1e-10 * scale, "M (v⁺ − v) − J_cᵀ Λ = {:e}", max_abs(&momentum));
            let energy =
                |x: &[f64]| (0..nv).map(|i| (0..nv).map(|j| x[i] * m[i * nv + j] * x[j]).sum::<f64>()).sum::<f64>();
            assert!(energy(after) <= energy(&v) * (1.0 + 1e-12), "the impact gave energy");
        }
    }
}

#[test]
fn the_generated_module_has_the_contact_constants_in_rust_and_c() {
    let both = [Function::ContactDynamics, Function::ImpulseDynamics];
    let g = solo12::config(5.0).functions(&both).f32(false).generate().unwrap();
    for needle in [
        "pub const NUM_CONTACTS: usize = 4;",
        r#"pub const CONTACT_NAMES: [&str; 4] = ["FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"];"#,
        "pub const BAUMGARTE_KD: f64 = 5f64;",
        "pub const NV: usize = 18;",
        "pub const NU: usize = 12;",
        "pub fn contact_dynamics(",
        "-> ([f64; 18], [[f64; 3]; 4])",
        "pub fn impulse_dynamics(q: &[f64; 19], qd: &[f64; 18]) -> ([f64; 18], [[f64; 3]; 4])",
    ] {
        assert!(g.code.contains(needle), "no `{needle}` in the Rust module");
    }
    let na = solo12::config(5.0).functions(&[Function::ContactDynamics]).f32(false).nalgebra(true).generate().unwrap();
    let na = &na.code[na.code.find("pub mod na").expect("an na module")..];
    assert!(na.contains("pub fn contact_dynamics("), "no contact_dynamics in the na module");
    let c = solo12::config(5.0).functions(&both).lang(kanegen_codegen::Lang::C).generate().unwrap();
    let header = c.header.unwrap();
    for needle in [
        "_NUM_CONTACTS 4",
        "_contact_names[",
        "_BAUMGARTE_KD 5.0",
        "contact_dynamics(",
        "forces[4][3]",
        "impulse_dynamics(",
        "impulses[4][3]",
    ] {
        assert!(header.contains(needle), "no `{needle}` in the C header");
    }
}

fn problem(config: Config) -> String {
    config.generate().map(|_| ()).expect_err("an error").to_string()
}

#[test]
fn bad_contacts_are_errors_naming_the_link() {
    let floating = || Config::from_file(SOLO).floating_base(true).tip("FL_FOOT");
    let e = problem(floating().contacts(&["FL_FOOT", "NO_SUCH_FOOT"]));
    assert!(e.contains("link `NO_SUCH_FOOT`") && e.contains("cannot be a contact: no link has this name"), "{e}");
    let e = problem(floating().contacts(&["FL_FOOT", "FL_FOOT"]));
    assert!(e.contains("link `FL_FOOT`") && e.contains("named twice as a contact"), "{e}");
    let e = problem(floating().contacts(&["FL_KFE"]));
    assert!(e.contains("is a joint, and a contact is a link"), "{e}");
    let e = problem(Config::from_file(SOLO).tip("FL_FOOT").contacts(&FEET));
    assert!(e.contains("link `FL_FOOT`") && e.contains("fixed base"), "{e}");
    let e = problem(floating().contacts(&FEET).baumgarte(-1.0));
    assert!(e.contains("baumgarte") && e.contains("-1"), "{e}");
    let e = problem(floating().contacts(&FEET).baumgarte(f64::NAN));
    assert!(e.contains("baumgarte"), "{e}");
    let e = problem(floating().functions(&[Function::ImpulseDynamics]));
    assert!(e.contains("`impulse_dynamics` needs contacts") && e.contains("--contacts"), "{e}");
    let e = problem(floating().functions(&[Function::ContactDynamics]));
    assert!(e.contains("needs contacts") && e.contains("--contacts"), "{e}");
}

#[test]
fn contacts_add_contact_dynamics_to_the_functions() {
    let g = solo12::config(0.0).functions(&[Function::Torques]).f32(false).generate().unwrap();
    let names: Vec<&str> = g.op_counts.iter().map(|(f, _)| f.name()).collect();
    assert!(names.contains(&"contact_dynamics") && names.contains(&"frame_jacobians"), "{names:?}");
    assert_eq!(FEET.len(), 4);
}
