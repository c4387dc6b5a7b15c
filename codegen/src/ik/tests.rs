//! Classification and closed-form unit tests.

use super::*;
use crate::algo::forward_kinematics;
use crate::rng::SplitMix64;
use crate::{Config, MultiBody, Robot};

fn ur10() -> MultiBody {
    Config::new(Robot::ur10()).multibody().unwrap()
}

fn flat(m: [[f64; 4]; 4]) -> Vec<f64> {
    m.iter().flatten().copied().collect()
}

#[test]
fn ur10_round_trip_every_reached_slot_and_q_among_them() {
    let mb = ur10();
    let c = classify(&mb);
    assert_eq!(c.family, Family::ThreeParallel, "{}", c.summary());
    let g = c.geometry().unwrap();
    let mut rng = SplitMix64::new(3);
    for _ in 0..100 {
        let q = rng.vec(6, 3.0);
        let pose = flat(forward_kinematics(&mb, &q));
        let out = closed_form(g, &pose);
        let mut best = f64::INFINITY;
        for k in 0..SLOTS {
            let qk = &out[6 * k..6 * k + 6];
            let back = flat(forward_kinematics(&mb, qk));
            let err = back.iter().zip(&pose).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
            if out[48 + k] == 1.0 {
                assert!(err < 1e-12, "slot {k}: {err:e} q={q:?} got {qk:?}");
            }
            let dq = qk
                .iter()
                .zip(&q)
                .map(|(a, b)| {
                    (a - b + std::f64::consts::PI).rem_euclid(2.0 * std::f64::consts::PI) - std::f64::consts::PI
                })
                .map(f64::abs)
                .fold(0.0, f64::max);
            best = best.min(dq);
        }
        assert!(best < 1e-9, "{best:e}");
    }
}
