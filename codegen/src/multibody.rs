//! The canonical kinematic tree every algorithm runs over: bodies in
//! depth-first order, parents before children, one moving joint each.
//! It is plain data: [`crate::lower`] builds it from a description and
//! [`crate::algo`] reads it.

use crate::inertia::{Link, SpatialInertia};
use crate::joint::JointModel;
use crate::math::Iso;
use crate::model::{Friction, Limits};

/// One body of the canonical tree and the joint that moves it.
///
/// The body frame is the joint frame after the joint's motion:
/// `X_parent←body(q) = origin · X_J(q + offset)`, with `X_J` from
/// [`JointModel::transform`].
#[derive(Clone, Debug, PartialEq)]
pub struct Body {
    /// The joint's name.
    pub name: String,
    /// Index of the parent body; `None` for a body attached to the base.
    pub parent: Option<usize>,
    /// Fixed transform from the parent's body frame to this joint's frame.
    pub origin: Iso,
    /// How the joint moves.
    pub joint: JointModel,
    /// Added to `q` before the motion (rad or m).
    pub offset: f64,
    /// The body's mass properties in its body frame, as described (fixed
    /// children merged in).
    pub link: Link,
    /// The body's spatial inertia about its origin in its body frame: the
    /// inertial parameters every dynamics recursion reads. It is
    /// `link.spatial_inertia()` unless [`MultiBody::with_parameters`]
    /// replaced it (with identified parameters, which need not be those of
    /// any rigid body); only Kane's formulation ([`crate::algo::kane`])
    /// reads `link`.
    pub inertia: SpatialInertia<f64>,
    /// Fixed transform from the body frame to the frame the user named for
    /// this link (for a D-H table, frame i); reported by forward kinematics.
    pub frame: Iso,
    /// The joint's limits.
    pub limits: Limits,
    /// The joint's friction, `F_v q̇ + F_c sign(q̇)` added to its torque.
    pub friction: Friction,
    /// The reflected rotor inertia `I_a` (kg·m²; kg for a prismatic joint):
    /// `I_a q̈` added to its torque, `I_a` to `M_ii`.
    pub armature: f64,
}

/// The canonical kinematic tree.
#[derive(Clone, Debug, PartialEq)]
pub struct MultiBody {
    /// Name.
    pub name: String,
    /// Gravity in the base frame (m/s²).
    pub gravity: [f64; 3],
    /// The bodies; `bodies[i].parent < Some(i)`.
    pub bodies: Vec<Body>,
    /// The tip frame for forward kinematics and the Jacobian: a body and a
    /// fixed transform from its body frame.
    pub tip: (usize, Iso),
    /// The frames of `frame_placements`, `frame_jacobians` and
    /// `frame_jacobians_dot_v` ([`crate::Config::frames`]), in the order
    /// given; empty unless frames were asked for.
    pub frames: Vec<Frame>,
    /// The point contacts of `contact_dynamics` ([`crate::Config::contacts`]),
    /// in the order given; empty unless contacts were asked for (a floating
    /// base only).
    pub contacts: Vec<Frame>,
    /// The Baumgarte velocity gain `K_d` (1/s) of `contact_dynamics`
    /// ([`crate::Config::baumgarte`]): `J_c v̇ + J̇_c v = −K_d J_c v`; 0 by default.
    pub contact_damping: f64,
    /// How the root (the base link) moves: fixed to the world, or free.
    pub root: Root,
}

/// One named frame of [`MultiBody::frames`]: a link's frame, on a moving
/// body or fixed to the base.
#[derive(Clone, Debug, PartialEq)]
pub struct Frame {
    /// The link's name.
    pub name: String,
    /// The body it is part of; `None` for a link fixed to the base.
    pub body: Option<usize>,
    /// Its frame in that body's frame (in the base frame when `body` is
    /// `None`), fixed offsets of merged links included.
    pub placement: Iso,
}

/// How the root of the tree moves.
#[derive(Clone, Debug, Default, PartialEq)]
pub enum Root {
    /// The base link is the world: `q`, `q̇` and `τ` have one entry per
    /// moving joint.
    #[default]
    Fixed,
    /// A floating base (Pinocchio's `JointModelFreeFlyer`): the base link is
    /// a free rigid body. `q = [x, y, z, qx, qy, qz, qw, joints…]` (its
    /// position in the world, m, and its orientation as a quaternion, then
    /// the joints; `NQ = 7 + N`), `v = [v; ω, joint rates…]` (its twist in
    /// its own axes, `NV = 6 + N`); the actuated joints are `NU = N`.
    Free {
        /// The base link's mass properties in its frame, its fixed children
        /// merged in.
        link: Link,
    },
}

impl MultiBody {
    /// Number of moving joints.
    pub fn dof(&self) -> usize {
        self.bodies.len()
    }
    /// Whether the root is free ([`Root::Free`]).
    pub fn is_floating(&self) -> bool {
        matches!(self.root, Root::Free { .. })
    }
    /// The length of a configuration `q`: [`MultiBody::dof`], plus 7 for a
    /// floating base (its position and quaternion).
    pub fn nq(&self) -> usize {
        self.dof() + if self.is_floating() { 7 } else { 0 }
    }
    /// The length of a velocity, an acceleration, and of `torques`' result:
    /// [`MultiBody::dof`], plus 6 for a floating base (its twist).
    pub fn nv(&self) -> usize {
        self.dof() + if self.is_floating() { 6 } else { 0 }
    }
    /// The number of actuated joints, the length of `forward_dynamics`'
    /// `tau`: [`MultiBody::dof`].
    pub fn nu(&self) -> usize {
        self.dof()
    }
    /// Whether the tree branches: some body, or the base, carries two moving
    /// bodies or more (a chain does not).
    pub fn branches(&self) -> bool {
        let roots = self.bodies.iter().filter(|b| b.parent.is_none()).count();
        roots > 1 || self.children().iter().any(|c| c.len() > 1)
    }
    /// The children of each body, in order.
    pub fn children(&self) -> Vec<Vec<usize>> {
        let mut c = vec![Vec::new(); self.bodies.len()];
        for (i, b) in self.bodies.iter().enumerate() {
            if let Some(p) = b.parent {
                c[p].push(i);
            }
        }
        c
    }
    /// `j` and its ancestors, root first.
    pub fn path_to(&self, j: usize) -> Vec<usize> {
        let mut path = vec![j];
        let mut k = j;
        while let Some(p) = self.bodies[k].parent {
            path.push(p);
            k = p;
        }
        path.reverse();
        path
    }
}
