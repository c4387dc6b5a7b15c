//! The inertial parameters as data: the standard parameters of every body,
//! the bodies' inertias they give, a payload at the tip, and a model with
//! other parameters (identified ones). The dynamics are linear in them
//! (Atkeson, An & Hollerbach, *Int. J. Robot. Res.* 5(3), 1986), which the
//! regressor ([`crate::algo::regressor`]) and the base parameters
//! ([`base`]) rest on.
//!
//! # Convention
//!
//! Each moving body, in joint order, has ten standard parameters
//!
//! `π_i = [m, m·c_x, m·c_y, m·c_z, I_xx, I_xy, I_xz, I_yy, I_yz, I_zz]`
//!
//! (kg, kg·m, kg·m²): the mass, the first moment and the inertia tensor
//! about the origin of the link frame in which the description gives the
//! link's mass properties, in that frame's axes. For a D-H table that frame
//! is D-H frame i; for URDF or `xyz`/`rpy` joints it is the child link's
//! frame. It is the frame forward kinematics reports for the link
//! ([`crate::Body::frame`] from the body frame). A fixed link merged into
//! its parent adds to the parent's parameters. `π` stacks the bodies:
//! `π[10 i + k]`.
//!
//! A payload uses the same ten numbers, in the tip frame
//! ([`crate::MultiBody::tip`]) and about its origin.

pub mod base;

use crate::algo::payload_inertias;
use crate::inertia::SpatialInertia;
use crate::math::Pose;
use crate::multibody::MultiBody;
use crate::scalar::Scalar;

/// The names of the ten parameters of one body, suffixed by its 1-based
/// index in [`parameter_names`].
pub const NAMES: [&str; 10] = ["m", "mx", "my", "mz", "Ixx", "Ixy", "Ixz", "Iyy", "Iyz", "Izz"];

/// `m1, mx1, …, Izz1, m2, …`: the name of every standard parameter.
pub fn parameter_names(mb: &MultiBody) -> Vec<String> {
    (1..=mb.dof()).flat_map(|i| NAMES.iter().map(move |n| format!("{n}{i}"))).collect()
}

/// The model's standard parameters `π` (10 per body, see the module
/// documentation): each body's inertia ([`crate::Body::inertia`]) carried
/// from the body frame to its link frame.
pub fn standard_parameters(mb: &MultiBody) -> Vec<f64> {
    mb.bodies
        .iter()
        .flat_map(|b| {
            // x_body = F x_link, so the link frame sees the body's inertia
            // through F⁻¹ = (Rᵀ, −Rᵀ t).
            let r = b.frame.rot;
            let rt: [[f64; 3]; 3] = std::array::from_fn(|i| std::array::from_fn(|j| r[j][i]));
            let t = b.frame.trans;
            let back = crate::math::Iso {
                rot: rt,
                trans: std::array::from_fn(|i| -(0..3).map(|k| rt[i][k] * t[k]).sum::<f64>()),
            };
            b.inertia.to_parent(&Pose::constant(&back)).parameters()
        })
        .collect()
}

/// The inertia of body `i` in its body frame from its ten parameters `p`
/// (link frame): `I_body = X_Fᵀ I_link X_F` ([`SpatialInertia::to_parent`]
/// through the constant link frame `F`). Linear in `p`.
pub fn body_inertia<S: Scalar>(mb: &MultiBody, i: usize, p: &[S]) -> SpatialInertia<S> {
    SpatialInertia::from_parameters(p).to_parent(&Pose::constant(&mb.bodies[i].frame))
}

/// Every body's inertia in its body frame from the stacked parameters `pi`
/// (`10 · dof` of them).
pub fn body_inertias<S: Scalar>(mb: &MultiBody, pi: &[S]) -> Vec<SpatialInertia<S>> {
    (0..mb.dof()).map(|i| body_inertia(mb, i, &pi[10 * i..10 * i + 10])).collect()
}

/// The model's own inertias as constants of any scalar.
pub fn model_inertias<S: Scalar>(mb: &MultiBody) -> Vec<SpatialInertia<S>> {
    mb.bodies.iter().map(|b| constant(&b.inertia)).collect()
}

/// A constant inertia as one of any scalar.
pub fn constant<S: Scalar>(i: &SpatialInertia<f64>) -> SpatialInertia<S> {
    SpatialInertia::from_parameters(&i.parameters().map(S::from_f64))
}

/// The model's inertias with a rigid payload fixed at the tip: its ten
/// parameters `payload` (tip frame, about its origin) carried into the tip
/// body's frame ([`payload_inertias`]) and added to that body's inertia.
pub fn with_payload<S: Scalar>(mb: &MultiBody, payload: &[S]) -> Vec<SpatialInertia<S>> {
    model_inertias(mb).iter().zip(payload_inertias(mb, payload)).map(|(a, b)| a.add(&b)).collect()
}

/// The ten parameters of a solid box payload of `mass` (kg) and edge
/// lengths `size` (m, along the tip frame's axes), its centre at `com` (m,
/// tip frame): `[m, m c, I_c + m(|c|²E − c cᵀ)]`.
pub fn box_payload(mass: f64, size: [f64; 3], com: [f64; 3]) -> [f64; 10] {
    box_link(mass, size, com).spatial_inertia::<f64>().parameters()
}

/// A solid box of `mass` (kg) and edge lengths `size` (m, along the frame's
/// axes), its centre at `com` (m): its mass properties as a [`crate::Link`].
pub fn box_link(mass: f64, size: [f64; 3], com: [f64; 3]) -> crate::Link {
    let [x, y, z] = size;
    let diag = [mass * (y * y + z * z) / 12.0, mass * (x * x + z * z) / 12.0, mass * (x * x + y * y) / 12.0];
    crate::Link { mass, com, inertia: [diag[0], 0.0, 0.0, diag[1], 0.0, diag[2]] }
}

impl MultiBody {
    /// The same robot with the standard parameters `pi` (10 per body, see
    /// [`crate::parameters`]) in place of its own. They need not be those of
    /// a rigid body (identified parameters often are not): only Kane's
    /// formulation, which reads the described links, keeps the old ones.
    ///
    /// Returns `None` when `pi` does not hold `10 · dof` numbers.
    pub fn with_parameters(&self, pi: &[f64]) -> Option<MultiBody> {
        if pi.len() != 10 * self.dof() {
            return None;
        }
        let mut mb = self.clone();
        for (i, inertia) in body_inertias(self, pi).into_iter().enumerate() {
            mb.bodies[i].inertia = inertia;
        }
        Some(mb)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Robot;

    #[test]
    fn parameters_round_trip_through_the_body_frames() {
        let mb = crate::Config::new(Robot::ur10()).multibody().unwrap();
        let pi = standard_parameters(&mb);
        assert_eq!(pi.len(), 60);
        // The UR10's links are given in the D-H frames: mass, then m·c.
        let ur10 = Robot::ur10();
        for (i, j) in ur10.joints.iter().enumerate() {
            assert_eq!(pi[10 * i], j.link.mass);
            for k in 0..3 {
                assert!((pi[10 * i + 1 + k] - j.link.mass * j.link.com[k]).abs() < 1e-15, "{i} {k}");
            }
        }
        let back = mb.with_parameters(&pi).unwrap();
        for (a, b) in back.bodies.iter().zip(&mb.bodies) {
            for (x, y) in a.inertia.parameters().iter().zip(b.inertia.parameters()) {
                assert!((x - y).abs() < 1e-14, "{}: {x} vs {y}", a.name);
            }
        }
        assert!(mb.with_parameters(&pi[1..]).is_none());
    }
}
