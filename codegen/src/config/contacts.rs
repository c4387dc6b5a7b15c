//! The point contacts of `contact_dynamics` ([`Config::contacts`]) and
//! their Baumgarte gain ([`Config::baumgarte`]).

use super::Config;

impl Config {
    /// Point contacts at these links' frame origins, in this order (C =
    /// `links.len()`), for `contact_dynamics(q, v, tau) -> ([T; NV], [[T;
    /// 3]; C])` (the constrained forward dynamics of Pinocchio's
    /// `forwardDynamics(…, J_c, γ)`, [`crate::algo::contact`]): each contact
    /// holds its point's acceleration at zero (`J_c v̇ + J̇_c v = −K_d J_c v`)
    /// with a force of any direction (no friction cone, no unilateral
    /// check). Only for a floating base ([`Config::floating_base`]); with
    /// contacts `contact_dynamics` is added to the functions generated
    /// (as [`Config::frames`] adds the frame functions). An empty name, a
    /// name given twice, one that names no link, or contacts on a fixed base
    /// are errors of [`Config::generate`] naming the link. Independent of
    /// [`Config::frames`].
    ///
    /// ```
    /// use kanegen_codegen::{Config, Function};
    /// let solo = concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/solo12.urdf");
    /// let feet = ["FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"];
    /// let g = Config::from_file(solo)
    ///     .floating_base(true)
    ///     .contacts(&feet)
    ///     .functions(&[Function::ContactDynamics])
    ///     .generate()
    ///     .unwrap();
    /// assert!(g.code.contains("pub const NUM_CONTACTS: usize = 4;"));
    /// ```
    #[must_use = "the changed Config is returned, not kept in place"]
    pub fn contacts(mut self, links: &[&str]) -> Self {
        self.options.contacts = links.iter().map(|l| l.to_string()).collect();
        self
    }

    /// The Baumgarte stabilisation of the contacts (Baumgarte 1972), its
    /// velocity term only: `contact_dynamics` solves `J_c v̇ + J̇_c v = −K_d
    /// J_c v` with `kd` = `K_d` (1/s; 0, the default, is Pinocchio's plain
    /// `γ = J̇_c v`), so a contact point's velocity decays as `e^(−K_d t)`.
    /// There is no position term: a point contact has no reference position
    /// among the arguments, so a drifted foot is held where it is. `kd` must
    /// be finite and ≥ 0 (else [`Config::generate`] fails naming it).
    #[must_use = "the changed Config is returned, not kept in place"]
    pub fn baumgarte(mut self, kd: f64) -> Self {
        self.options.contact_damping = kd;
        self
    }
}
