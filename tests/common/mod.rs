//! Shared helpers for the integration tests: a seeded RNG and tolerances.
#![allow(dead_code)]

pub mod svg;
pub mod torques_cli;

use kanegen::codegen::{Config, MultiBody, Robot};

pub use kanegen::codegen::rng::SplitMix64 as Rng;

/// A random state: q ∈ [−π, π], q̇ ∈ [−2, 2] rad/s, q̈ ∈ [−5, 5] rad/s².
pub fn state(rng: &mut Rng) -> ([f64; 6], [f64; 6], [f64; 6]) {
    (rng.vec6(std::f64::consts::PI), rng.vec6(2.0), rng.vec6(5.0))
}

pub fn ur10() -> MultiBody {
    Config::new(Robot::ur10()).multibody().expect("the built-in UR10 is valid")
}

/// `max(m, x)`, NaN if either is: a fold of errors with it is NaN when
/// any error is, so that `e < tol` fails (`f64::max` drops a NaN).
pub fn nan_max(m: f64, x: f64) -> f64 {
    if m.is_nan() || x.is_nan() {
        f64::NAN
    } else {
        m.max(x)
    }
}

/// `‖a − b‖∞ / max(‖b‖∞, floor)`: the norm-wise relative error.
pub fn rel_err(a: &[f64], b: &[f64], floor: f64) -> f64 {
    assert_eq!(a.len(), b.len());
    // NaN anywhere makes the error NaN, so that `e < tol` fails.
    let diff = a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, nan_max);
    let scale = b.iter().map(|y| y.abs()).fold(floor, f64::max);
    diff / scale
}

pub fn flat<const R: usize, const C: usize>(m: &[[f64; C]; R]) -> Vec<f64> {
    m.iter().flatten().copied().collect()
}

pub fn flat_vec(m: &[Vec<f64>]) -> Vec<f64> {
    m.iter().flatten().copied().collect()
}

pub fn to_f32(v: &[f64; 6]) -> [f32; 6] {
    v.map(|x| x as f32)
}

pub fn widen(v: &[f32]) -> Vec<f64> {
    v.iter().map(|x| f64::from(*x)).collect()
}
