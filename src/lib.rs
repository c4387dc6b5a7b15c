//! # kanegen
//!
//! The facade of the kanegen toolchain: the symbolic engine and recursive
//! reference ([`codegen`]), the generated UR10 functions ([`ur10`]), and the
//! command line's simulations.
#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub use kanegen_codegen as codegen;
pub use ur10_generated as ur10;

pub mod arm;
pub mod consistency;
pub mod csv;
pub mod error;
pub mod excite;
pub mod generate;
pub mod identified;
pub mod identify;
pub mod ik;
pub mod integrate;
pub mod linalg;
pub mod lock;
pub mod number;
pub mod output;
pub mod paper;
pub mod plot;
pub mod rehab;
pub mod robot;
pub mod simulate;
pub mod summary;
pub mod trajectory;
