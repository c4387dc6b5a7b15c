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
///
/// For a floating base ([`crate::multibody::Root::Free`]) `M` is `NV × NV`
/// at the identity base pose, and a pivot of the base's six names the
/// floating base (a robot with too little mass or inertia as a whole).
pub fn invertible_mass_matrix(mb: &MultiBody) -> Result<(), DescriptionError> {
    let joints = (0..mb.dof()).map(|i| 0.31 + 0.57 * i as f64);
    let (q, base): (Vec<f64>, usize) = if mb.is_floating() {
        ([0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0].into_iter().chain(joints).collect(), 6)
    } else {
        (joints.collect(), 0)
    };
    let element = |k: usize| match k.checked_sub(base) {
        Some(j) => format!("joint `{}`", mb.bodies[j].name),
        None => "the floating base".to_string(),
    };
    let m = algo::root::mass_matrix(mb, &q);
    let nv = m.len();
    if let Some(k) = m.iter().flatten().position(|x| !x.is_finite()) {
        return Err(invalid(element(k / nv), "the mass matrix is not finite (are the masses or inertias too large?)"));
    }
    let scale = (0..nv).map(|i| m[i][i].abs()).fold(0.0, f64::max);
    let (_, d, _) = algo::ldlt(&m);
    if let Some(j) = d.iter().position(|dj| dj.is_nan() || *dj <= 1e-12 * scale.max(f64::MIN_POSITIVE)) {
        let why = if j < base {
            "has too little mass or inertia as a whole: the mass matrix is singular, so forward dynamics cannot be \
             generated"
        } else {
            "has nothing massive beyond it: the mass matrix is singular, so forward dynamics cannot be generated"
        };
        return Err(invalid(element(j), why));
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
