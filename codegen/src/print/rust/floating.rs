//! The constants of a floating base's module (`NQ`, `NV`, `NU`) and the
//! conventions they document ([`crate::algo::floating`]).

use proc_macro2::{Literal, TokenStream};
use quote::quote;

/// A floating base's `NQ`, `NV` and `NU`, with the conventions, and its
/// contacts' constants ([`contact_constants`]).
pub(super) fn sizes(n: usize, contacts: &[&str], kd: f64) -> TokenStream {
    let contacts = contact_constants(contacts, kd);
    let (nq, nv, nu) =
        (Literal::usize_unsuffixed(n + 7), Literal::usize_unsuffixed(n + 6), Literal::usize_unsuffixed(n));
    quote! {
        /// A floating base (Pinocchio's `JointModelFreeFlyer` conventions): the length of a configuration
        /// `q = [x, y, z, qx, qy, qz, qw, joints…]`, the base origin in the world (m), the base orientation as
        /// a quaternion (`x_world = R x_base + p`; `R` by Eigen's `toRotationMatrix` formula, not normalised:
        /// keep it unit, a non-unit one deforms the base), then the joints (rad; m).
        #[allow(dead_code)]
        pub const NQ: usize = #nq;
        /// The length of a velocity `[v; ω, joint rates…]` (the base twist in base axes: m/s, rad/s), of an
        /// acceleration (the base's spatial acceleration in base axes, m/s², rad/s²: its origin's classical
        /// acceleration is `v̇ + ω × v`) and of `torques`, `bias` and `gravity` (the base wrench `[f; n]` about
        /// the base origin in base axes, N, N·m, then the joint torques), with `mass_matrix` `NV × NV`.
        /// `forward_kinematics` and `jacobian` (`NV` columns) give the tip in the world frame.
        ///
        /// Derivatives with respect to `q` (`torques_derivatives`, `forward_dynamics_derivatives`) are in the
        /// tangent space, as Pinocchio's: `NV` columns, column j is `d/dε f(integrate(q, ε e_j, 1))` at `ε = 0`
        /// (the base's in base axes); the last part of `forward_dynamics_derivatives` is `∂v̇/∂τ`, the `NU` joint
        /// columns of `M⁻¹` (`[[T; NU]; NV]`). `coriolis_matrix` is Pinocchio's `computeCoriolisMatrix`
        /// (`C v = b − g` without friction, `Ṁ − 2C` skew); `jacobian_dot` is the derivative of `jacobian` along
        /// the motion and `jacobian_dot_qd` the tip's classical acceleration at `v̇ = 0` without gravity, both in
        /// world axes; `all_terms` has these shapes.
        #[allow(dead_code)]
        pub const NV: usize = #nv;
        /// The number of actuated joints, the length of `forward_dynamics`' `tau` (the base is unactuated).
        #[allow(dead_code)]
        pub const NU: usize = #nu;
        #contacts
    }
}

/// `NUM_CONTACTS`, `CONTACT_NAMES` and `BAUMGARTE_KD`, for a module with
/// contacts (nothing otherwise).
fn contact_constants(contacts: &[&str], kd: f64) -> TokenStream {
    if contacts.is_empty() {
        return TokenStream::new();
    }
    let c = Literal::usize_unsuffixed(contacts.len());
    let kd = Literal::f64_suffixed(kd);
    quote! {
        /// The number of point contacts of `contact_dynamics` (C: its forces are `[[T; 3]; C]`).
        #[allow(dead_code)]
        pub const NUM_CONTACTS: usize = #c;
        /// The links at whose frame origins `contact_dynamics` holds a point contact, in the order of its forces.
        #[allow(dead_code)]
        pub const CONTACT_NAMES: [&str; #c] = [#(#contacts),*];
        /// The Baumgarte velocity gain `K_d` (1/s) of `contact_dynamics`: `J_c v̇ + J̇_c v = −K_d J_c v`.
        #[allow(dead_code)]
        pub const BAUMGARTE_KD: f64 = #kd;
    }
}
