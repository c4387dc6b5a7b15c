//! A seeded pseudo-random chain of revolute joints in standard D-H, shared
//! by `codegen/tests/long_chains.rs` and `benches/generation.rs` (which
//! includes this file by path).
use kanegen_codegen::description::{Description, JointSpec, Placement};
use kanegen_codegen::model::{Convention, DhParams, Friction, JointKind, Limits, Link};
use kanegen_codegen::rng::SplitMix64;

/// `n` revolute joints, `chain{n}`, drawn from `seed`: joint `i` has
/// `α = alpha(i)`, `a = a_min + 0.3 u`, `d = 0.2 u` (m), a link of mass
/// `1 + u` (kg) with its centre of mass at `(0.1 u, 0.05 u, 0.02 u)` (m)
/// and a fixed inertia (kg m²), each `u` a fresh uniform draw in [0, 1).
pub fn dh_chain(n: usize, seed: u64, a_min: f64, alpha: impl Fn(usize) -> f64) -> Description {
    let mut rng = SplitMix64::new(seed);
    let mut r = move || rng.unit();
    let joints = (0..n)
        .map(|i| JointSpec {
            name: format!("j{i}"),
            parent: if i == 0 { "base".into() } else { format!("l{}", i - 1) },
            child: format!("l{i}"),
            kind: JointKind::Revolute,
            placement: Placement::Dh(DhParams {
                convention: Convention::Standard,
                a: a_min + 0.3 * r(),
                alpha: alpha(i),
                d: 0.2 * r(),
                theta: 0.0,
            }),
            offset: 0.0,
            limits: Limits::default(),
            link: Link {
                mass: 1.0 + r(),
                com: [0.1 * r(), 0.05 * r(), 0.02 * r()],
                inertia: [0.02, 0.001, 0.0, 0.03, 0.002, 0.025],
            },
            mimic: false,
            friction: Friction::default(),
            armature: 0.0,
        })
        .collect();
    Description {
        name: format!("chain{n}"),
        gravity: [0.0, 0.0, -9.81],
        base: "base".into(),
        joints,
        base_link: Default::default(),
        floating: false,
    }
}
