//! What [`Config`] does for a floating base ([`crate::multibody::Root`]):
//! the setter, the functions such a robot gets, and why some are left out.

use super::Config;
use crate::description;
use crate::multibody::MultiBody;
use crate::trace::Function;
use crate::Error;

impl Config {
    /// A floating base (off by default): the robot file's root link becomes
    /// a free rigid body, as a URDF `floating` joint from a world link to it
    /// would make it (Pinocchio's `JointModelFreeFlyer`; `--floating-base`).
    /// Its mass properties (URDF `<inertial>`, its fixed children merged)
    /// are the base body's. The module then takes `q: [T; NQ]` (`NQ = 7 + N`:
    /// base position in the world, quaternion `[qx, qy, qz, qw]`, joints),
    /// velocities and accelerations `[T; NV]` (`NV = 6 + N`: base twist
    /// `[v; ω]` in base axes, joint rates) and returns the base wrench
    /// `[f; n]` before the joint torques; see [`crate::algo::floating`].
    /// It has `forward_kinematics` and `jacobian` (the tip in the world,
    /// `NV` columns), `torques`, `gravity`, `bias`, `mass_matrix`,
    /// `mass_matrix_inverse`, `forward_dynamics`, `torques_derivatives` and
    /// `forward_dynamics_derivatives` (`∂/∂q` in the tangent space, `NV`
    /// columns; `∂v̇/∂τ` `NV × NU`; [`crate::algo::floating_derivatives`]),
    /// `coriolis_matrix` (Pinocchio's, [`crate::algo::floating_coriolis`]),
    /// `jacobian_dot`, `jacobian_dot_qd`, `all_terms`, `integrate` and
    /// `difference`, the frame functions ([`Config::frames`], in the world),
    /// `contact_dynamics` ([`Config::contacts`]), and when named the
    /// centroidal functions ([`crate::algo::centroidal`]); the regressors,
    /// the payload, task-space and inverse kinematics functions and
    /// `kane_torques` are not written for a floating base yet (naming one in
    /// [`Config::functions`] is an error). A TOML
    /// file has no base link mass, so its floating base is massless and the
    /// tree alone gives the base inertia.
    #[must_use = "the changed Config is returned, not kept in place"]
    pub fn floating_base(mut self, on: bool) -> Self {
        self.options.floating_base = on;
        self
    }
}

/// For a floating base: the functions to generate, `integrate` and
/// `difference` added to the defaults; inverse kinematics asked for by name
/// is an error.
pub(super) fn floating_functions(mut functions: Vec<Function>, named: bool) -> Result<Vec<Function>, Error> {
    if functions.contains(&Function::InverseKinematics) {
        return Err(not_for_floating(&["inverse_kinematics"]));
    }
    if !named {
        functions.extend([Function::Integrate, Function::Difference]);
    }
    Ok(functions)
}

/// The error for functions named in [`Config::functions`] that a floating
/// base cannot have yet.
fn not_for_floating(names: &[&str]) -> Error {
    description::invalid("functions", format!("`{}`: not for a floating base yet", names.join("`, `"))).into()
}

/// Why `mb` cannot have the functions `out` ([`Function::available`]): no
/// mass for the centroidal functions, a floating base that they are not written for, `integrate` and
/// `difference` that are for a floating base only, or a tip Jacobian of
/// rank below 6 (the undamped task-space functions).
pub(super) fn why_unavailable(mb: &MultiBody, out: &[Function]) -> String {
    let centroidal = [
        Function::CenterOfMass,
        Function::CenterOfMassJacobian,
        Function::CentroidalMomentumMatrix,
        Function::CentroidalMomentumMatrixDotV,
    ];
    if out.iter().any(|f| centroidal.contains(f)) && !crate::algo::centroidal::has_mass(mb) {
        return format!("robot `{}` has no mass, so no centre of mass", mb.name);
    }
    if mb.is_floating() {
        return format!("not for a floating base yet (robot `{}`)", mb.name);
    }
    if out.iter().any(|f| matches!(f, Function::Integrate | Function::Difference)) {
        return format!("only for a floating base (`--floating-base`); robot `{}` has a fixed one", mb.name);
    }
    let joints = mb.path_to(mb.tip.0).len();
    format!(
        "the tip Jacobian of `{}` does not have rank 6 ({joints} joint{} move{} the tip), so Λ = (J M⁻¹ Jᵀ)⁻¹ \
         does not exist; `task_space_inertia_damped` is defined for every arm",
        mb.name,
        if joints == 1 { "" } else { "s" },
        if joints == 1 { "s" } else { "" },
    )
}
