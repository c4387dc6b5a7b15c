//! The loops of inverse kinematics, over `f64`: statuses and the shift of
//! angles into the limits for the closed-form solvers, the nearest solution
//! to a seed, and numeric inverse kinematics by damped least squares.
//!
//! The source is `kernel_body.rs`, written over a scalar `Real` and a
//! `sqrt` of the including scope, without std, allocation or panics; this
//! module includes it with `Real = f64` (the reference the command line and
//! the tests use), and the printer copies it into every generated module
//! (`f64` and `f32`, `no_std`).

/// The scalar of this instance of the kernel.
pub type Real = f64;

/// `√max(x, 0)`, NaN for NaN ([`crate::scalar::sqrt_positive`]).
fn sqrt(x: Real) -> Real {
    crate::scalar::sqrt_positive(x)
}

include!("kernel_body.rs");

/// The kernel's source, which the Rust printer copies into every generated
/// module as `mod ik_kernel` (with `Real` the module's precision).
pub const KERNEL_SOURCE: &str = include_str!("kernel_body.rs");

#[cfg(test)]
#[path = "kernel_tests.rs"]
mod tests;
