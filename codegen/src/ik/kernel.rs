//! TEMPORARY (lead's test copy)
pub type Real = f64;
fn sqrt(x: Real) -> Real {
    crate::scalar::sqrt_positive(x)
}
include!("kernel_body.rs");
/// The source.
pub const KERNEL_SOURCE: &str = include_str!("kernel_body.rs");
