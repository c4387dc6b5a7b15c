//! The articulated-body algorithm ([`algo::aba`]) against the composite
//! rigid-body algorithm with an LDLᵀ solve ([`algo::forward_dynamics`],
//! [`algo::floating::forward_dynamics`]) and against inverse dynamics, on
//! seeded random trees of 1 to 30 joints, fixed and floating (revolute and
//! prismatic joints, skew axes, rotated origins, fixed joints carrying
//! mass, viscous friction and armature).

use crate::common::dh_chain;
use crate::common::random_tree;

use kanegen_codegen::algo;
use random_tree::{random_tree, rel_err, state};

const SIZES: [usize; 9] = [1, 2, 3, 5, 8, 12, 17, 23, 30];

#[test]
fn fixed_base_aba_equals_crba_and_inverts_rnea() {
    for (k, n) in SIZES.into_iter().enumerate() {
        for seed in 0..3u64 {
            let mb = random_tree(1000 + 17 * seed + k as u64, n, false);
            let (q, v, _, tau) = state(&mb, seed);
            let aba = algo::aba::forward_dynamics(&mb, &q, &v, &tau);
            let crba = algo::forward_dynamics(&mb, &q, &v, &tau);
            assert!(rel_err(&aba, &crba) < 1e-9, "n {n} seed {seed}: {:e}", rel_err(&aba, &crba));
            // τ(q, q̇, q̈(τ)) = τ.
            let back = algo::rnea(&mb, &q, &v, &aba);
            assert!(rel_err(&back, &tau) < 1e-9, "n {n} seed {seed}: rnea∘aba {:e}", rel_err(&back, &tau));
        }
    }
}

#[test]
fn floating_base_aba_equals_crba_and_inverts_rnea() {
    for (k, n) in SIZES.into_iter().enumerate() {
        for seed in 0..3u64 {
            let mb = random_tree(2000 + 17 * seed + k as u64, n, true);
            let (q, v, _, tau) = state(&mb, seed);
            let aba = algo::aba::floating_forward_dynamics(&mb, &q, &v, &tau);
            let crba = algo::floating::forward_dynamics(&mb, &q, &v, &tau);
            assert!(rel_err(&aba, &crba) < 1e-9, "n {n} seed {seed}: {:e}", rel_err(&aba, &crba));
            // The base is unactuated: rnea gives a zero base wrench and τ.
            let back = algo::floating::rnea(&mb, &q, &v, &aba);
            let want: Vec<f64> = [0.0; 6].iter().copied().chain(tau.iter().copied()).collect();
            assert!(rel_err(&back, &want) < 1e-9, "n {n} seed {seed}: rnea∘aba {:e}", rel_err(&back, &want));
        }
    }
}

/// `forward_dynamics` keeps the cheaper of CRBA + LDLᵀ and ABA for each
/// robot (measured 2026-12-21, arithmetic ops): a 30-joint D-H chain takes
/// ABA (11,056 against 28,363), the UR10-sized 6-joint chain keeps CRBA
/// (995); either way the generated graph equals the recursive reference.
#[test]
fn forward_dynamics_keeps_the_cheaper_algorithm() {
    use kanegen_codegen::description::Options;
    use kanegen_codegen::{trace, Function};
    let alpha = [0.0, std::f64::consts::FRAC_PI_2, -std::f64::consts::FRAC_PI_2];
    for (n, most) in [(6, 1000), (30, 11_100)] {
        let d = dh_chain::dh_chain(n, 0x2545_F491_4F6C_DD1D, 0.0, |i| alpha[i % 3]);
        let mb = d.multibody(&Options::default()).expect("a valid chain");
        let t = trace::trace(&mb, Function::ForwardDynamics);
        let ops = t.op_count().arithmetic();
        assert!(ops <= most, "{n} joints: {ops} ops");
        let (q, v, _, tau) = state(&mb, 3);
        let (got, want) = (t.eval(&[&q, &v, &tau]), Function::ForwardDynamics.reference(&mb, &[&q, &v, &tau]));
        assert!(rel_err(&got, &want) < 1e-9, "{n} joints: {:e}", rel_err(&got, &want));
    }
}
