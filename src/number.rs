//! How the command line writes numbers: in messages, with four significant
//! figures ([`sig4`]); in tables, with fixed decimals unless the number is
//! too large or too small for them ([`fixed`]); in CSV files, exactly
//! ([`exact`]). Large and tiny magnitudes go to scientific notation, so that
//! no number prints as hundreds of digits (Rust's `{}` writes `1e300` as 301
//! digits), and NaN prints as `NaN`.

use std::fmt::Write as _;

/// Four significant figures: `118.6`, `0.01234`, `-5`, `1.000e308`,
/// `2.500e-5`; scientific from 10⁴ up and below 10⁻³; `NaN`, `inf` and
/// `-inf` as such.
pub fn sig4(v: f64) -> String {
    if !v.is_finite() || v == 0.0 {
        return format!("{v}");
    }
    let a = v.abs();
    if !(1e-3..1e4).contains(&a) {
        return format!("{v:.3e}");
    }
    // Rounding to four figures can carry into a fifth (9999.5 → 1.000e4).
    let rounded: f64 = format!("{v:.3e}").parse().unwrap_or(v);
    if rounded.abs() >= 1e4 {
        return format!("{v:.3e}");
    }
    let decimals = (3 - rounded.abs().log10().floor() as i32).max(0) as usize;
    let s = format!("{rounded:.decimals$}");
    // `5.000` → `5`, `0.1200` → `0.12`: the trailing zeros say nothing here.
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// A table cell: `decimals` fixed decimals while the magnitude is below
/// 10⁶ (and zero or at least 10⁻³), else four significant figures in
/// scientific notation; `NaN` and `inf` as such.
pub fn fixed(v: f64, decimals: usize) -> String {
    let a = v.abs();
    if !v.is_finite() || a == 0.0 || (1e-3..1e6).contains(&a) {
        format!("{v:.decimals$}")
    } else {
        format!("{v:.3e}")
    }
}

/// Appends `v` as the shortest text that parses back to the same number:
/// Rust's `{}` for magnitudes from 10⁻⁵ to below 10¹⁶ (and zero), `{:e}`
/// beyond (`1e300`, `-2.5e-18`), where `{}` would write every digit.
pub fn exact(out: &mut String, v: f64) {
    let a = v.abs();
    // Writing to a String cannot fail.
    let _ =
        if !v.is_finite() || a == 0.0 || (1e-5..1e16).contains(&a) { write!(out, "{v}") } else { write!(out, "{v:e}") };
}

/// The largest of `values`, NaN if any is NaN (`f64::max` would drop it),
/// `-inf` for none.
pub fn max_or_nan(values: impl IntoIterator<Item = f64>) -> f64 {
    values.into_iter().fold(f64::NEG_INFINITY, |m, x| if m.is_nan() || x.is_nan() { f64::NAN } else { m.max(x) })
}

/// The smallest of `values`, NaN if any is NaN (`f64::min` would drop it),
/// `inf` for none.
pub fn min_or_nan(values: impl IntoIterator<Item = f64>) -> f64 {
    -max_or_nan(values.into_iter().map(|x| -x))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn four_significant_figures() {
        let cases = [
            (118.60226359208042, "118.6"),
            (1e308, "1.000e308"),
            (-1e308, "-1.000e308"),
            (0.012345, "0.01235"),
            (5.0, "5"),
            (-0.5, "-0.5"),
            (2.5e-5, "2.500e-5"),
            (9999.4, "9999"),
            (9999.6, "1.000e4"),
            (9.99951, "10"),
            (12345.6, "1.235e4"),
            (f64::NAN, "NaN"),
            (f64::INFINITY, "inf"),
            (0.0, "0"),
        ];
        for (v, want) in cases {
            assert_eq!(sig4(v), want, "{v:e}");
        }
    }

    #[test]
    fn table_cells_go_scientific_when_large() {
        assert_eq!(fixed(1234.56789, 3), "1234.568");
        assert_eq!(fixed(-3e300, 3), "-3.000e300");
        assert_eq!(fixed(1e-4, 4), "1.000e-4");
        assert_eq!(fixed(0.0, 4), "0.0000");
        assert_eq!(fixed(f64::NAN, 3), "NaN");
        assert_eq!(fixed(f64::INFINITY, 3), "inf");
    }

    #[test]
    fn exact_text_round_trips_and_stays_short() {
        for v in [1e300, -2.5e-18, 0.1 + 0.2, 123456789.12345679, 1e16, 9.999999999999998e15, 1e-5, 0.0, -0.0] {
            let mut s = String::new();
            exact(&mut s, v);
            assert!(s.len() <= 24, "{s}");
            assert_eq!(s.parse::<f64>().unwrap().to_bits(), v.to_bits(), "{s}");
        }
        let mut s = String::new();
        exact(&mut s, 1e300);
        assert_eq!(s, "1e300");
    }

    #[test]
    fn folds_keep_nan() {
        assert!(max_or_nan([1.0, f64::NAN, 3.0]).is_nan());
        assert!(min_or_nan([f64::NAN, 1.0]).is_nan());
        assert_eq!(max_or_nan([1.0, 3.0, 2.0]), 3.0);
        assert_eq!(min_or_nan([1.0, -3.0, f64::INFINITY]), -3.0);
        assert_eq!(min_or_nan([]), f64::INFINITY);
    }
}
