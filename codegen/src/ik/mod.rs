//! Inverse kinematics.

pub mod kernel;
