//! Checks a lowered [`MultiBody`] must pass before some functions can be
//! generated, run as a stage of [`crate::Config`] (ISLE runs its overlap
//! check the same way). They read the model through the algorithms; the
//! model never imports them.

use crate::algo;
use crate::description::{invalid, DescriptionError};
use crate::multibody::MultiBody;

/// Checks that `M(q)` is invertible, as every function that divides by it
/// needs (forward dynamics, its derivatives, `M⁻¹`: the rows of
/// [`crate::trace::SPECS`] marked `inverts_mass_matrix`): a moving
/// joint with nothing massive beyond it makes `M` singular. Factors `M`
/// (by [`algo::ldlt`], the factorisation the generated solve traces) at a
/// generic configuration and names the first joint whose pivot vanishes
/// (relative to the largest diagonal entry).
pub fn invertible_mass_matrix(mb: &MultiBody) -> Result<(), DescriptionError> {
    let q: Vec<f64> = (0..mb.dof()).map(|i| 0.31 + 0.57 * i as f64).collect();
    let m = algo::mass_matrix(mb, &q);
    if let Some(k) = m.iter().flatten().position(|x| !x.is_finite()) {
        let j = k / mb.dof();
        return Err(invalid(
            format!("joint `{}`", mb.bodies[j].name),
            "the mass matrix is not finite (are the masses or inertias too large?)",
        ));
    }
    let scale = (0..mb.dof()).map(|i| m[i][i].abs()).fold(0.0, f64::max);
    let (_, d, _) = algo::ldlt(&m);
    if let Some(j) = d.iter().position(|dj| dj.is_nan() || *dj <= 1e-12 * scale.max(f64::MIN_POSITIVE)) {
        return Err(invalid(
            format!("joint `{}`", mb.bodies[j].name),
            "has nothing massive beyond it: the mass matrix is singular, so forward dynamics cannot be generated",
        ));
    }
    Ok(())
}
