//! Seeded random trees and states for the recursion tests, fixed or
//! floating (`articulated_body.rs`, `centroidal.rs`, `floating_identities.rs`,
//! `floating_derivatives.rs`): revolute and prismatic joints, rotated origins
//! and skew axes, fixed joints carrying mass (some onto the base), joint
//! friction and armature.
#![allow(dead_code)]

pub use super::reference_values::rel_err;
use kanegen_codegen::description::{Description, JointSpec, Options, Placement};
use kanegen_codegen::model::{Friction, JointKind, Limits, Link};
use kanegen_codegen::rng::SplitMix64;
use kanegen_codegen::MultiBody;

/// A random link: 0.3–4 kg, a box's inertia turned at random, its centre of mass within 0.2 m.
pub fn link(rng: &mut SplitMix64) -> Link {
    let mass = rng.uniform(0.3, 4.0);
    let [x, y, z] = [rng.uniform(0.02, 0.3), rng.uniform(0.02, 0.3), rng.uniform(0.02, 0.3)];
    let diag = [mass * (y * y + z * z) / 12.0, mass * (x * x + z * z) / 12.0, mass * (x * x + y * y) / 12.0];
    let r = kanegen_codegen::math::Iso::from_xyz_rpy([0.0; 3], rng.array(3.0)).rot;
    let inertia = kanegen_codegen::math::rotate_inertia(&r, [diag[0], 0.0, 0.0, diag[1], 0.0, diag[2]]);
    Link { mass, com: rng.array(0.2), inertia }
}

/// A random tree of `n` moving joints: revolute and prismatic, rotated
/// origins and skew axes, fixed joints carrying mass, viscous friction and
/// armature on some joints; its base floats if `floating`.
pub fn random_tree(seed: u64, n: usize, floating: bool) -> MultiBody {
    let mut rng = SplitMix64::new(seed);
    let mut joints: Vec<JointSpec> = Vec::new();
    let (mut moving, mut k) = (0, 0);
    while moving < n {
        let p = (rng.unit() * (joints.len() + 1) as f64) as usize;
        let parent = joints.get(p).map_or("base".to_string(), |j: &JointSpec| j.child.clone());
        let u = rng.unit();
        let kind = if k > 0 && u < 0.15 {
            JointKind::Fixed
        } else if u < 0.35 {
            JointKind::Prismatic
        } else {
            JointKind::Revolute
        };
        let axis =
            if rng.unit() < 0.5 { [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]][k % 3] } else { rng.array(1.0) };
        moving += usize::from(kind != JointKind::Fixed);
        let coefficient = |rng: &mut SplitMix64, hi: f64| if rng.unit() < 0.5 { rng.uniform(0.0, hi) } else { 0.0 };
        joints.push(JointSpec {
            name: format!("j{k}"),
            parent,
            child: format!("l{k}"),
            kind,
            placement: Placement::Origin { xyz: rng.array(0.3), rpy: rng.array(3.0), axis },
            offset: 0.0,
            limits: Limits::default(),
            link: link(&mut rng),
            mimic: false,
            friction: Friction { viscous: coefficient(&mut rng, 2.0), coulomb: 0.0 },
            armature: coefficient(&mut rng, 0.5),
        });
        k += 1;
    }
    let base_link = link(&mut rng);
    // A tip for a fixed base with several leaves (a floating base needs none).
    let tip = joints.last().map(|j| j.child.clone());
    let d = Description {
        name: "random".into(),
        gravity: [0.1, -0.3, -9.81],
        base: "base".into(),
        joints,
        base_link,
        floating,
    };
    d.multibody(&Options { tip, ..Options::default() }).expect("random trees are valid")
}

/// A random state: `q` (with a unit quaternion for a floating base), `v`,
/// `a` (NV), `tau` (NU).
pub fn state(mb: &MultiBody, seed: u64) -> (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>) {
    let mut rng = SplitMix64::new(seed ^ 0x5EED);
    let quat: [f64; 4] = rng.array(1.0);
    let norm = quat.iter().map(|x| x * x).sum::<f64>().sqrt();
    let mut q: Vec<f64> = Vec::new();
    if mb.is_floating() {
        q.extend(rng.array::<3>(1.0));
        q.extend(quat.map(|x| x / norm));
    }
    q.extend(rng.vec(mb.dof(), 1.5));
    (q, rng.vec(mb.nv(), 1.0), rng.vec(mb.nv(), 3.0), rng.vec(mb.nu(), 10.0))
}
