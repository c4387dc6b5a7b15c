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
use crate::scalar::Scalar;

/// The part `P` of `inertia` that `joint` neither moves nor changes, in the
/// body frame (see the module documentation). It is linear in `inertia`.
pub fn unmoved_part<S: Scalar>(inertia: &SpatialInertia<S>, joint: &JointModel) -> SpatialInertia<S> {
    match *joint {
        JointModel::Revolute { axis: a } => {
            let along = Vec3::constant(a).dot(&inertia.first_moment);
            let idx = [(0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2)];
            let perp: [S; 6] = match joint.coordinate_axis() {
                // The moment about the first axis of the turn's plane (x for z).
                Some((k, _)) => {
                    let alpha = &inertia.inertia.0[[0, 3, 5][(k + 1) % 3]];
                    idx.map(|(i, j)| S::from_f64(if i == j { 1.0 } else { 0.0 } - a[i] * a[j]) * alpha.clone())
                }
                None => std::array::from_fn(|_| S::zero()),
            };
            SpatialInertia {
                mass: inertia.mass.clone(),
                first_moment: Vec3::constant(a).scale(&along),
                inertia: Sym3(perp),
            }
        }
        JointModel::Prismatic { .. } => {
            SpatialInertia { mass: S::zero(), first_moment: Vec3::zero(), inertia: inertia.inertia.clone() }
        }
    }
}

/// `a − b`, part by part.
fn minus<S: Scalar>(a: &SpatialInertia<S>, b: &SpatialInertia<S>) -> SpatialInertia<S> {
    SpatialInertia {
        mass: a.mass.clone() - b.mass.clone(),
        first_moment: a.first_moment.sub(&b.first_moment),
        inertia: Sym3(std::array::from_fn(|k| a.inertia.0[k].clone() - b.inertia.0[k].clone())),
    }
}

/// Every body's grouped inertia about its origin, in its body frame, from
/// the bodies' own inertias `inertia` (one per body, body frames): what
/// [`crate::algo::rnea`] and [`crate::algo::mass_matrix`] use in place of
/// them. The torques and the mass matrix they give are those of `inertia`.
/// Grouping is linear, so it runs over symbolic parameters too (a payload).
pub fn grouped<S: Scalar>(mb: &MultiBody, mut inertia: Vec<SpatialInertia<S>>) -> Vec<SpatialInertia<S>> {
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

/// [`grouped`] of the model's own inertias ([`crate::Body::inertia`]).
pub fn grouped_inertias(mb: &MultiBody) -> Vec<SpatialInertia<f64>> {
    grouped(mb, mb.bodies.iter().map(|b| b.inertia.clone()).collect())
}
