//! Inverse kinematics.

pub mod kernel;
pub mod numeric;
