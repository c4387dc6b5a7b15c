//! Reading reference values (the TOML files the Pinocchio scripts of
//! `benches/pinocchio` write) and comparing against them.
#![allow(dead_code)]

/// The `[[state]]` tables of a values file's text.
pub fn states_in(text: &str) -> Vec<toml::Table> {
    let doc: toml::Table = text.parse().expect("the values parse");
    doc["state"].as_array().unwrap().iter().map(|s| s.as_table().unwrap().clone()).collect()
}

/// A number or a (nested) array of numbers, flat (a matrix row-major).
pub fn flat(v: &toml::Value) -> Vec<f64> {
    match v {
        toml::Value::Float(x) => vec![*x],
        toml::Value::Array(a) => a.iter().flat_map(flat).collect(),
        other => panic!("not a number: {other}"),
    }
}

/// `max |got − want| / max(1, max |want|)`, NaN if any difference is NaN.
#[track_caller]
pub fn rel_err(got: &[f64], want: &[f64]) -> f64 {
    assert_eq!(got.len(), want.len());
    let d = got.iter().zip(want).map(|(a, b)| (a - b).abs()).fold(0.0, nan_max);
    d / want.iter().map(|x| x.abs()).fold(1.0, f64::max)
}

/// `max(m, x)`, NaN if either is: a fold of errors with it is NaN when
/// any error is, so that `e < tol` fails (`f64::max` drops a NaN).
pub fn nan_max(m: f64, x: f64) -> f64 {
    if m.is_nan() || x.is_nan() {
        f64::NAN
    } else {
        m.max(x)
    }
}
