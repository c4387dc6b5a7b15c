//! Solo12 on a floating base with its four feet as frames and point
//! contacts, and Pinocchio's values of `benches/pinocchio/data/solo12_contacts.toml`
//! (written by `benches/pinocchio/contact_reference.py`).
#![allow(dead_code)]

use super::reference_values::states_in;
pub use super::reference_values::{flat, rel_err};
use kanegen_codegen::{Config, MultiBody};

pub const SOLO: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/solo12.urdf");
pub const FEET: [&str; 4] = ["FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"];
pub const VALUES: &str = include_str!("../../../benches/pinocchio/data/solo12_contacts.toml");

/// Solo12 floating, the feet as frames and contacts, Baumgarte gain `kd` (1/s).
pub fn config(kd: f64) -> Config {
    Config::from_file(SOLO).floating_base(true).tip("FL_FOOT").frames(&FEET).contacts(&FEET).baumgarte(kd)
}

pub fn robot(kd: f64) -> MultiBody {
    config(kd).multibody().expect("Solo12 loads floating with its feet")
}

/// The states: each key's values, flat (a matrix row-major).
pub fn states() -> Vec<toml::Table> {
    states_in(VALUES)
}

pub fn total_mass() -> f64 {
    let doc: toml::Table = VALUES.parse().unwrap();
    doc["total_mass"].as_float().unwrap()
}

/// The largest absolute entry.
pub fn max_abs(x: &[f64]) -> f64 {
    x.iter().map(|v| v.abs()).fold(0.0, super::reference_values::nan_max)
}
