//! Checks a lowered [`MultiBody`] must pass before some functions can be
//! generated, run as a stage of [`crate::Config`] (ISLE runs its overlap
//! check the same way). They read the model through the algorithms; the
//! model never imports them.

use crate::algo;
use crate::description::{invalid, DescriptionError, Problem};
use crate::multibody::MultiBody;
use crate::schedule::Schedule;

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

/// Checks that every live constant of `schedules` that is finite in `f64`
/// is finite in `f32` too, as the `f32` module prints each as an `f32`
/// literal (an overflow would print `<f32>::INFINITY`). Names the function
/// and the constant.
pub fn f32_range(schedules: &[Schedule]) -> Result<(), DescriptionError> {
    for s in schedules {
        let nodes = s.traced.graph.nodes();
        let constants = nodes.iter().zip(&s.live).filter(|(_, live)| **live).filter_map(|(n, _)| n.constant());
        if let Some(value) = constants.into_iter().find(|v| v.is_finite() && !(*v as f32).is_finite()) {
            let function = s.traced.function.name();
            return Err(DescriptionError {
                element: "f32 module".into(),
                problem: Problem::F32Overflow { function, value },
            });
        }
    }
    Ok(())
}
