//! The articulated-body algorithm ([`algo::aba`]) against the composite
//! rigid-body algorithm with an LDLᵀ solve ([`algo::forward_dynamics`],
//! [`algo::floating::forward_dynamics`]) and against inverse dynamics, on
//! seeded random trees of 1 to 30 joints, fixed and floating (revolute and
//! prismatic joints, skew axes, rotated origins, fixed joints carrying
//! mass, viscous friction and armature).

#[path = "common/random_tree.rs"]
mod random_tree;

use random_tree::{random_tree, state};
use kanegen_codegen::algo;

/// `max |a − b| / max(1, max |b|)`, NaN if any entry is NaN.
fn rel_err(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    let d = a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, |m: f64, d| if d.is_nan() { f64::NAN } else { m.max(d) });
    d / b.iter().map(|y| y.abs()).fold(1.0, f64::max)
}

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
