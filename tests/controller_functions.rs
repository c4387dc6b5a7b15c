//! The seven controller functions of the generated UR10 (`torques_derivatives`,
//! `forward_dynamics_derivatives`, `mass_matrix_inverse`, `coriolis_matrix`,
//! `jacobian_dot`, `jacobian_dot_qd`, `all_terms`) on seeded random states:
//! generated = recursive reference (dual numbers over `f64`), `all_terms` =
//! the separate functions, the derivatives = central differences of the
//! generated `torques` / `forward_dynamics` / `mass_matrix` / `jacobian`,
//! the identities `Ṁ − 2C` skew, `C q̇ = b − g`, `M⁻¹ M = I`, and the `f32`
//! module within single precision.
//!
//! Every test prints its worst errors (`cargo test --release --test
//! suite controller_functions:: -- --nocapture`).
use crate::common;

use common::*;
use kanegen::codegen::trace::Arguments;
use kanegen::codegen::Function;
use kanegen::summary::generated;
use kanegen::ur10;

type M6 = [[f64; 6]; 6];

/// Random states per test.
const STATES: usize = 2000;
/// Generated vs recursive reference (f64), relative, floor 1.
const TOL: f64 = 1e-12;

/// A random torque, N·m (the UR10's joint torque limits are 330/150/56 N·m).
fn torque(rng: &mut Rng) -> [f64; 6] {
    rng.vec6(100.0)
}

fn sci(v: &[f64]) -> String {
    v.iter().map(|e| format!("{e:.2e}")).collect::<Vec<_>>().join(", ")
}

fn update(worst: &mut [f64], errs: &[f64]) {
    for (w, e) in worst.iter_mut().zip(errs) {
        *w = w.max(*e);
    }
}

fn mat_mul(a: &M6, b: &M6) -> M6 {
    std::array::from_fn(|i| std::array::from_fn(|j| (0..6).map(|k| a[i][k] * b[k][j]).sum()))
}

fn mat_vec(a: &M6, x: &[f64; 6]) -> [f64; 6] {
    std::array::from_fn(|i| (0..6).map(|k| a[i][k] * x[k]).sum())
}

fn axpy(x: &[f64; 6], h: f64, d: &[f64; 6]) -> [f64; 6] {
    std::array::from_fn(|i| x[i] + h * d[i])
}

fn unit(j: usize) -> [f64; 6] {
    std::array::from_fn(|i| if i == j { 1.0 } else { 0.0 })
}

/// Central-difference step in q (rad). Central differences have truncation
/// error `h²/6 · |f'''|` and rounding error `≈ ε |f| / h`; with `|f'''| ≈ |f|`
/// (trigonometric in q) the sum is smallest near `h = (3ε)^{1/3} ≈ 9e-6`,
/// where both are `≈ 1e-11 |f|`. `h = 1e-5` keeps both five orders of
/// magnitude below the 1e-6 tolerance.
const H: f64 = 1e-5;
/// Central-difference step in q̇ (rad/s), q̈ (rad/s²) and τ (N·m). τ is
/// quadratic in q̇ and linear in q̈, and q̈ = M⁻¹(τ − b) is quadratic in q̇
/// and linear in τ: a central difference of a polynomial of degree ≤ 2 is
/// exact (no truncation term), so the only error is rounding, `ε |f| / h`,
/// and a large step is best. (With h = 1e-5 the rounding of q̈ ≈ 2·10⁵ rad/s²,
/// a wrist driven by 100 N·m, alone gives 4e-6 relative on ∂q̈/∂q̇; the
/// error measured there is ∝ 1/h from h = 1 to 1e-7.)
const H_POLY: f64 = 1.0;
/// Finite differences vs the exact derivatives, relative, floor 1.
const TOL_FD: f64 = 1e-6;

/// The central-difference Jacobian of `f` at `x`: `[i][j] = ∂f_i/∂x_j`.
fn central_jacobian(f: impl Fn(&[f64; 6]) -> Vec<f64>, x: &[f64; 6], h: f64) -> Vec<Vec<f64>> {
    let cols: Vec<Vec<f64>> = (0..6)
        .map(|j| {
            let (p, m) = (f(&axpy(x, h, &unit(j))), f(&axpy(x, -h, &unit(j))));
            p.iter().zip(&m).map(|(a, b)| (a - b) / (2.0 * h)).collect()
        })
        .collect();
    (0..cols[0].len()).map(|i| (0..6).map(|j| cols[j][i]).collect()).collect()
}

/// The central difference of `f` along `direction` at `x`: `d/dt f(x + t d)`.
fn central_along(f: impl Fn(&[f64; 6]) -> Vec<f64>, x: &[f64; 6], direction: &[f64; 6]) -> Vec<f64> {
    let (p, m) = (f(&axpy(x, H, direction)), f(&axpy(x, -H, direction)));
    p.iter().zip(&m).map(|(a, b)| (a - b) / (2.0 * H)).collect()
}

/// The seven controller functions, in table order.
const NEW: [Function; 7] = [
    Function::TorquesDerivatives,
    Function::ForwardDynamicsDerivatives,
    Function::MassMatrixInverse,
    Function::CoriolisMatrix,
    Function::JacobianDot,
    Function::JacobianDotQd,
    Function::AllTerms,
];

#[test]
fn new_functions_match_reference() {
    let mb = ur10();
    let mut rng = Rng::new(81);
    let mut worst = [0.0f64; 7];
    for _ in 0..STATES {
        let (q, qd, qdd) = state(&mut rng);
        let tau = torque(&mut rng);
        let errs = NEW.map(|f| {
            let a = Arguments {
                q: &q,
                qd: &qd,
                qdd: &qdd,
                tau: &tau,
                payload: &[0.0; 10],
                pi: &ur10::PARAMETERS,
                pose: &[],
                lambda: &[0.1],
            };
            let want = f.reference(&mb, &f.arguments(&a));
            rel_err(&generated(f, &a), &want, 1.0)
        });
        update(&mut worst, &errs);
    }
    let names = NEW.map(|f| f.name());
    eprintln!(
        "generated vs reference over {STATES} states, max relative error ({}): {}",
        names.join(", "),
        sci(&worst)
    );
    for (name, e) in names.iter().zip(&worst) {
        assert!(*e < TOL, "{name}: generated vs reference {e:e} > {TOL:e}");
    }
}

#[test]
fn all_terms_equals_the_separate_functions() {
    let mut rng = Rng::new(82);
    let (mut worst, mut differing) = (0.0f64, 0usize);
    for _ in 0..STATES {
        let (q, qd, _) = state(&mut rng);
        let t = ur10::all_terms(&q, &qd);
        let fields = [
            (flat(&t.forward_kinematics), flat(&ur10::forward_kinematics(&q))),
            (flat(&t.jacobian), flat(&ur10::jacobian(&q))),
            (t.jacobian_dot_qd.to_vec(), ur10::jacobian_dot_qd(&q, &qd).to_vec()),
            (flat(&t.mass_matrix), flat(&ur10::mass_matrix(&q))),
            (t.bias.to_vec(), ur10::bias(&q, &qd).to_vec()),
            (t.gravity.to_vec(), ur10::gravity(&q).to_vec()),
        ];
        for (got, want) in &fields {
            differing += got.iter().zip(want).filter(|(a, b)| a.to_bits() != b.to_bits()).count();
            worst = worst.max(rel_err(got, want, 1.0));
        }
    }
    eprintln!(
        "all_terms vs the separate functions over {STATES} states: {differing} outputs not bit-identical, \
         max relative difference {worst:.2e}"
    );
    // Bit for bit holds (each field is traced from the same recursion as the
    // function of that name, and the shared subexpressions are the same
    // operations in the same order), so that is what is asserted.
    assert_eq!(differing, 0, "all_terms vs separate functions: max relative difference {worst:e}");
}

#[test]
fn derivatives_match_central_differences() {
    let mut rng = Rng::new(83);
    // ∂τ/∂q, ∂τ/∂q̇, ∂τ/∂q̈ (= M), ∂q̈/∂q, ∂q̈/∂q̇, ∂q̈/∂τ (= M⁻¹).
    let mut worst = [0.0f64; 6];
    for _ in 0..STATES {
        let (q, qd, qdd) = state(&mut rng);
        let tau = torque(&mut rng);
        let (_, dq, dqd) = ur10::torques_derivatives(&q, &qd, &qdd);
        let fd_dq = central_jacobian(|x| ur10::torques(x, &qd, &qdd).to_vec(), &q, H);
        let fd_dqd = central_jacobian(|x| ur10::torques(&q, x, &qdd).to_vec(), &qd, H_POLY);
        let fd_dqdd = central_jacobian(|x| ur10::torques(&q, &qd, x).to_vec(), &qdd, H_POLY);

        let (_, aq, aqd, at) = ur10::forward_dynamics_derivatives(&q, &qd, &tau);
        let fd_aq = central_jacobian(|x| ur10::forward_dynamics(x, &qd, &tau).to_vec(), &q, H);
        let fd_aqd = central_jacobian(|x| ur10::forward_dynamics(&q, x, &tau).to_vec(), &qd, H_POLY);
        let fd_at = central_jacobian(|x| ur10::forward_dynamics(&q, &qd, x).to_vec(), &tau, H_POLY);
        update(
            &mut worst,
            &[
                rel_err(&flat_vec(&fd_dq), &flat(&dq), 1.0),
                rel_err(&flat_vec(&fd_dqd), &flat(&dqd), 1.0),
                rel_err(&flat_vec(&fd_dqdd), &flat(&ur10::mass_matrix(&q)), 1.0),
                rel_err(&flat_vec(&fd_aq), &flat(&aq), 1.0),
                rel_err(&flat_vec(&fd_aqd), &flat(&aqd), 1.0),
                rel_err(&flat_vec(&fd_at), &flat(&at), 1.0),
            ],
        );
    }
    let names = ["∂τ/∂q", "∂τ/∂q̇", "∂τ/∂q̈ = M", "∂q̈/∂q", "∂q̈/∂q̇", "∂q̈/∂τ"];
    eprintln!(
        "central differences (h = {H:e} in q, {H_POLY:e} in q̇, q̈, τ) vs generated derivatives over {STATES} states, max relative error ({}): {}",
        names.join(", "),
        sci(&worst)
    );
    for (name, e) in names.iter().zip(&worst) {
        assert!(*e < TOL_FD, "{name}: max relative error {e:e} > {TOL_FD:e}");
    }
}

/// `Ṁ − 2C` skew-symmetric (equivalently `Ṁ = C + Cᵀ`), `Ṁ` the central
/// difference of the generated `mass_matrix` along q̇:
/// `(M(q + h q̇) − M(q − h q̇)) / 2h` (h = [`H`]). The bound is the
/// difference's error budget, `h² |q̇|³ |M'''| / 6 + ε |M| / h ≈ 1e-9`
/// (measured worst 2.5e-9 relative to ‖Ṁ‖), with a margin of 40.
const TOL_SKEW: f64 = 1e-7;

#[test]
fn m_dot_minus_two_c_is_skew() {
    let mut rng = Rng::new(84);
    let (mut worst_skew, mut worst_sum) = (0.0f64, 0.0f64);
    for _ in 0..STATES {
        let (q, qd, _) = state(&mut rng);
        let c = ur10::coriolis_matrix(&q, &qd);
        let md = central_along(|x| flat(&ur10::mass_matrix(x)), &q, &qd);
        let md: M6 = std::array::from_fn(|i| std::array::from_fn(|j| md[i * 6 + j]));
        let s: M6 = std::array::from_fn(|i| std::array::from_fn(|j| md[i][j] - 2.0 * c[i][j]));
        // ‖S + Sᵀ‖∞ relative to ‖Ṁ‖ (floor 1).
        let sym: Vec<f64> = (0..36).map(|k| s[k / 6][k % 6] + s[k % 6][k / 6]).collect();
        worst_skew = worst_skew.max(rel_err(
            &sym,
            &vec![0.0; 36],
            1.0f64.max(flat(&md).iter().fold(0.0, |a, x| a.max(x.abs()))),
        ));
        let c_ct: Vec<f64> = (0..36).map(|k| c[k / 6][k % 6] + c[k % 6][k / 6]).collect();
        worst_sum = worst_sum.max(rel_err(&c_ct, &flat(&md), 1.0));
    }
    eprintln!(
        "Ṁ − 2C (Ṁ by central difference, h = {H:e}) over {STATES} states: max ‖S + Sᵀ‖/‖Ṁ‖ {worst_skew:.2e}, \
         max relative error C + Cᵀ vs Ṁ {worst_sum:.2e}"
    );
    assert!(worst_skew < TOL_SKEW, "Ṁ − 2C not skew: {worst_skew:e}");
    assert!(worst_sum < TOL_SKEW, "C + Cᵀ vs Ṁ: {worst_sum:e}");
}

#[test]
fn coriolis_inverse_and_jacobian_dot_identities() {
    let mut rng = Rng::new(85);
    // C q̇ = b − g, M⁻¹ M = I, M M⁻¹ = I, J̇ = d/dt J, J̇ q̇ = jacobian_dot_qd, jacobian_dot · q̇.
    let mut worst = [0.0f64; 6];
    let eye: M6 = std::array::from_fn(unit);
    for _ in 0..STATES {
        let (q, qd, _) = state(&mut rng);
        let (c, b, g) = (ur10::coriolis_matrix(&q, &qd), ur10::bias(&q, &qd), ur10::gravity(&q));
        let b_g: Vec<f64> = (0..6).map(|i| b[i] - g[i]).collect();
        let (m, minv) = (ur10::mass_matrix(&q), ur10::mass_matrix_inverse(&q));
        let jd = ur10::jacobian_dot(&q, &qd);
        let fd_jd = central_along(|x| flat(&ur10::jacobian(x)), &q, &qd);
        let jdqd = ur10::jacobian_dot_qd(&q, &qd);
        update(
            &mut worst,
            &[
                rel_err(&mat_vec(&c, &qd), &b_g, 1.0),
                rel_err(&flat(&mat_mul(&minv, &m)), &flat(&eye), 1.0),
                rel_err(&flat(&mat_mul(&m, &minv)), &flat(&eye), 1.0),
                rel_err(&fd_jd, &flat(&jd), 1.0),
                rel_err(&jdqd, &mat_vec(&jd, &qd), 1.0),
                rel_err(&central_along(|x| mat_vec(&ur10::jacobian(x), &qd).to_vec(), &q, &qd), &jdqd, 1.0),
            ],
        );
    }
    let names =
        ["C q̇ vs b − g", "M⁻¹ M vs I", "M M⁻¹ vs I", "J̇ vs d/dt J", "jacobian_dot_qd vs J̇ · q̇", "d/dt (J) q̇ vs J̇q̇"];
    eprintln!("identities over {STATES} states, max relative error ({}): {}", names.join(", "), sci(&worst));
    let tols = [1e-12, 1e-10, 1e-10, TOL_FD, 1e-12, TOL_FD];
    for ((name, e), tol) in names.iter().zip(&worst).zip(tols) {
        assert!(*e < tol, "{name}: max relative error {e:e} > {tol:e}");
    }
}

#[test]
fn forward_dynamics_derivatives_blocks() {
    let mut rng = Rng::new(86);
    let (mut worst_minv, mut worst_qdd) = (0.0f64, 0.0f64);
    let (mut bits_minv, mut bits_qdd) = (0usize, 0usize);
    for _ in 0..STATES {
        let (q, qd, _) = state(&mut rng);
        let tau = torque(&mut rng);
        let (qdd, _, _, minv) = ur10::forward_dynamics_derivatives(&q, &qd, &tau);
        let (minv_s, qdd_s) = (flat(&ur10::mass_matrix_inverse(&q)), ur10::forward_dynamics(&q, &qd, &tau));
        bits_minv += flat(&minv).iter().zip(&minv_s).filter(|(a, b)| a.to_bits() != b.to_bits()).count();
        bits_qdd += qdd.iter().zip(&qdd_s).filter(|(a, b)| a.to_bits() != b.to_bits()).count();
        worst_minv = worst_minv.max(rel_err(&flat(&minv), &minv_s, 1.0));
        worst_qdd = worst_qdd.max(rel_err(&qdd, &qdd_s, 1.0));
    }
    eprintln!(
        "forward_dynamics_derivatives over {STATES} states: ∂q̈/∂τ vs mass_matrix_inverse {worst_minv:.2e} \
         ({bits_minv} entries not bit-identical), q̈ vs forward_dynamics {worst_qdd:.2e} ({bits_qdd} not bit-identical)"
    );
    assert!(worst_minv < TOL, "∂q̈/∂τ vs mass_matrix_inverse: {worst_minv:e}");
    assert!(worst_qdd < TOL, "q̈ vs forward_dynamics: {worst_qdd:e}");
}

fn flat32<const C: usize>(m: &[[f32; C]]) -> Vec<f64> {
    m.iter().flatten().map(|x| f64::from(*x)).collect()
}

/// `f32` module vs the `f64` reference at the `f32`-rounded inputs,
/// relative (floor 1): ~800 f32 ulps (ε₃₂ = 1.2e-7). Measured worst over
/// 2000 states: 6e-7 (coriolis_matrix); the derivative outputs
/// (`torques_derivatives`, `forward_dynamics_derivatives` incl. M⁻¹) are no
/// worse (≤ 4e-7) relative to their own norms, so one bound serves all
/// seven, with a margin of > 100 for other states and compilers.
const TOL_F32: f64 = 1e-4;

#[test]
fn f32_new_functions_within_single_precision() {
    let mb = ur10();
    let mut rng = Rng::new(87);
    let mut worst = [0.0f64; 7];
    for _ in 0..STATES {
        let (q, qd, qdd) = state(&mut rng);
        let tau = torque(&mut rng);
        let (qf, qdf, qddf, tauf) = (to_f32(&q), to_f32(&qd), to_f32(&qdd), to_f32(&tau));
        let (q, qd, qdd, tau) = (qf.map(f64::from), qdf.map(f64::from), qddf.map(f64::from), tauf.map(f64::from));

        let (t, dq, dqd) = ur10::f32::torques_derivatives(&qf, &qdf, &qddf);
        let (a, aq, aqd, at) = ur10::f32::forward_dynamics_derivatives(&qf, &qdf, &tauf);
        let terms = ur10::f32::all_terms(&qf, &qdf);
        // The f32 outputs, flat in the order of each function's shape (as `NEW`).
        let got = [
            [widen(&t), flat32(&dq), flat32(&dqd)].concat(),
            [widen(&a), flat32(&aq), flat32(&aqd), flat32(&at)].concat(),
            flat32(&ur10::f32::mass_matrix_inverse(&qf)),
            flat32(&ur10::f32::coriolis_matrix(&qf, &qdf)),
            flat32(&ur10::f32::jacobian_dot(&qf, &qdf)),
            widen(&ur10::f32::jacobian_dot_qd(&qf, &qdf)),
            [
                flat32(&terms.forward_kinematics),
                flat32(&terms.jacobian),
                widen(&terms.jacobian_dot_qd),
                flat32(&terms.mass_matrix),
                widen(&terms.bias),
                widen(&terms.gravity),
            ]
            .concat(),
        ];
        let errs: Vec<f64> = NEW
            .iter()
            .zip(&got)
            .map(|(f, g)| {
                let a = Arguments {
                    q: &q,
                    qd: &qd,
                    qdd: &qdd,
                    tau: &tau,
                    payload: &[0.0; 10],
                    pi: &ur10::PARAMETERS,
                    pose: &[],
                    lambda: &[0.1],
                };
                rel_err(g, &f.reference(&mb, &f.arguments(&a)), 1.0)
            })
            .collect();
        update(&mut worst, &errs);
    }
    let names = NEW.map(|f| f.name());
    eprintln!("f32 vs f64 reference over {STATES} states, max relative error ({}): {}", names.join(", "), sci(&worst));
    for (name, e) in names.iter().zip(&worst) {
        assert!(*e < TOL_F32, "f32 {name}: max relative error {e:e} > {TOL_F32:e}");
    }
}

/// `J̇ q̇` is the tip origin's classical acceleration at `q̈ = 0`: its
/// linear part equals the second central difference of the tip position
/// of `forward_kinematics` along `q(t) = q + t q̇`,
/// `(p(q + h q̇) − 2 p(q) + p(q − h q̇)) / h²`. Truncation `h²/12 |p''''|`,
/// rounding `≈ 4 ε |p| / h²`: `h = 1e-4` gives ≈ 1e-9 and ≈ 1e-7 (m/s²,
/// |p| ≈ 1.5 m), so the bound is 1e-5 relative (floor 1).
#[test]
fn jacobian_dot_qd_is_the_tip_acceleration() {
    const H2: f64 = 1e-4;
    let mut rng = Rng::new(88);
    let mut worst = 0.0f64;
    for _ in 0..STATES {
        let (q, qd, _) = state(&mut rng);
        let p = |x: &[f64; 6]| {
            let t = ur10::forward_kinematics(x);
            [t[0][3], t[1][3], t[2][3]]
        };
        let (pp, p0, pm) = (p(&axpy(&q, H2, &qd)), p(&q), p(&axpy(&q, -H2, &qd)));
        let acc: Vec<f64> = (0..3).map(|i| (pp[i] - 2.0 * p0[i] + pm[i]) / (H2 * H2)).collect();
        worst = worst.max(rel_err(&acc, &ur10::jacobian_dot_qd(&q, &qd)[..3], 1.0));
    }
    eprintln!(
        "linear J̇q̇ vs second central difference of the tip position (h = {H2:e}) over {STATES} states: {worst:.2e}"
    );
    assert!(worst < 1e-5, "linear J̇q̇ vs p̈: {worst:e}");
}
