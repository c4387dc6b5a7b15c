//! Grouping the inertial parameters (the base inertial parameters of
//! Khalil & Dombre, *Modeling, Identification and Control of Robots*,
//! ch. 9; Gautier & Khalil, IEEE Trans. Robot. Autom. 6(3), 1990):
//! the part of a body's inertia that its own joint cannot move travels with
//! the parent instead, so the recursions carry fewer non-zero parameters.
//! The torques and the mass matrix are unchanged (exactly, up to rounding).
//!
//! Body `i`'s spatial inertia about its origin `(m, h, I_o)` (mass, first
//! moment, rotational inertia; [`SpatialInertia`]) splits as `I = K + P`,
//! where the part `P` is
//!
//! - invariant under the joint's motion, `X_J(q)ᵀ P X_J(q) = P`, and
//! - blind to it, `P S = 0` (the joint's motion gives it no momentum),
//!
//! so it moves exactly as if it were fixed to the parent, and `P` joins the
//! parent's inertia through the constant origin transform. For a revolute
//! joint about the unit axis `a` that is `P = (m, (h·a) a, α (E − a aᵀ))`,
//! for any `α`. For a coordinate axis `α` is the moment about the first
//! axis of the turn's plane (`x` for `z`, `y` for `x`, `z` for `y`), which
//! it zeroes (Khalil zeroes `YY` instead, `XXR = XX − YY`; zeroing `XX`
//! costs the UR10's mass matrix one operation less); for an axis off the
//! coordinate axes `α = 0`. For a prismatic joint `P = (0, 0, I_o)`. A
//! part moved onto the base moves nothing and is dropped. Bodies are grouped leaves first, so the part a child hands its
//! parent is grouped again with the parent's own.

use crate::inertia::SpatialInertia;
use crate::joint::JointModel;
use crate::math::{Pose, Sym3, Vec3};
use crate::multibody::MultiBody;

/// The part `P` of `inertia` that `joint` neither moves nor changes, in the
/// body frame (see the module documentation).
pub fn unmoved_part(inertia: &SpatialInertia<f64>, joint: &JointModel) -> SpatialInertia<f64> {
    match *joint {
        JointModel::Revolute { axis: a } => {
            let along = Vec3(a).dot(&inertia.first_moment);
            // The moment about the first axis of the turn's plane (x for z).
            let alpha = joint.coordinate_axis().map_or(0.0, |(k, _)| inertia.inertia.0[[0, 3, 5][(k + 1) % 3]]);
            let perp: [f64; 6] = {
                let idx = [(0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2)];
                idx.map(|(i, j)| alpha * (if i == j { 1.0 } else { 0.0 } - a[i] * a[j]))
            };
            SpatialInertia { mass: inertia.mass, first_moment: Vec3(a).scale(&along), inertia: Sym3(perp) }
        }
        JointModel::Prismatic { .. } => {
            SpatialInertia { mass: 0.0, first_moment: Vec3::zero(), inertia: inertia.inertia.clone() }
        }
    }
}

/// `a − b`, part by part.
fn minus(a: &SpatialInertia<f64>, b: &SpatialInertia<f64>) -> SpatialInertia<f64> {
    SpatialInertia {
        mass: a.mass - b.mass,
        first_moment: a.first_moment.sub(&b.first_moment),
        inertia: Sym3(std::array::from_fn(|k| a.inertia.0[k] - b.inertia.0[k])),
    }
}

/// Every body's grouped inertia about its origin, in its body frame: what
/// [`crate::algo::rnea`] and [`crate::algo::mass_matrix`] use in place of
/// [`crate::Link::spatial_inertia`]. The torques and the mass matrix they
/// give are those of the links' own inertias.
pub fn grouped_inertias(mb: &MultiBody) -> Vec<SpatialInertia<f64>> {
    let mut inertia: Vec<SpatialInertia<f64>> = mb.bodies.iter().map(|b| b.link.spatial_inertia()).collect();
    for i in (0..mb.dof()).rev() {
        let b = &mb.bodies[i];
        let moved = unmoved_part(&inertia[i], &b.joint);
        inertia[i] = minus(&inertia[i], &moved);
        if let Some(p) = b.parent {
            let up = moved.to_parent(&Pose::constant(&b.origin));
            inertia[p] = inertia[p].add(&up);
        }
    }
    inertia
}
