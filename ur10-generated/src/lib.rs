//! # ur10-generated
//!
//! The UR10's (CB3) kinematics and dynamics as flat, branch-free Rust,
//! generated at build time by `kanegen-codegen` from `Robot::ur10()`
//! (parameters and conventions: standard D-H, gravity `(0, 0, −9.81)` m/s²
//! in the base frame, SI units; see the repository's README).
//!
//! `no_std` (`std` with the `fma` feature), no allocation, no `unsafe`, no panics, no branches, no
//! dependencies: trigonometry is kanegen's own branch-free [`sin_cos`]
//! (max abs error 2.2e-16 for |x| ≤ 1e5). The [`f32`](mod@f32) module has
//! the same functions in single precision, and [`f32::x8`] its batch
//! functions for eight states at once (one AVX register), as [`x4`] has
//! for four `f64` states. With the `nalgebra` feature,
//! `na` (and `na::f32`) has them over nalgebra types (`SVector`, `SMatrix`,
//! `IsometryMatrix3`), bit for bit the same values; the default build has
//! no dependency.
//!
//! ```
//! let q = [0.0; 6];
//! let g = ur10_generated::gravity(&q);
//! assert!((g[1] + 119.172).abs() < 1e-3);
//! ```
#![cfg_attr(not(feature = "fma"), no_std)]
#![forbid(unsafe_code)]
#![warn(missing_docs)]

include!(concat!(env!("OUT_DIR"), "/ur10.rs"));
