//! Axis ticks: where they go and how they are labelled.
//!
//! A linear axis over `[lo, hi]` gets ticks at the integer multiples
//! `k · step` inside it, with `step = m · 10ᵉ`, `m ∈ {1, 2, 5}`, the
//! smallest such step that gives at most `max` ticks. A label carries just
//! the decimals the step needs (`step = 0.005` → 3, `step = 20000` → 0), so
//! there is no "90000.0"; negative numbers get a true minus sign (−, U+2212)
//! and a rounded −0 ("−0.00") loses its sign.
//!
//! A log axis is drawn as a linear axis over `log₁₀ y`; its ticks sit at
//! the integer decades `e` and are labelled `10ᵉ` in superscript digits.
//! A symmetric log axis ([`super::Scale::SymLog`]) gets 0 and ±10ᵉ.

/// The ticks of one axis, in axis coordinates.
#[derive(Clone, Debug, PartialEq)]
pub struct Ticks {
    /// Labelled tick positions, ascending.
    pub major: Vec<f64>,
    /// Positions of the light grid lines between them, ascending.
    pub minor: Vec<f64>,
    /// The labels of `major`, in the same order.
    pub labels: Vec<String>,
}

/// The smallest step `m · 10ᵉ`, `m ∈ {1, 2, 5}`, with at most `max` ticks
/// on a span `span` (`span / step ≤ max − 1`). `span > 0`, `max ≥ 2`.
pub fn nice_step(span: f64, max: usize) -> f64 {
    let intervals = (max.max(2) - 1) as f64;
    let raw = span / intervals;
    let decade = 10f64.powf(raw.log10().floor());
    // `raw / decade` is in [1, 10); allow for rounding in log10/powf.
    [1.0, 2.0, 5.0, 10.0].into_iter().map(|m| m * decade).find(|s| *s >= raw * (1.0 - 1e-12)).unwrap_or(10.0 * decade)
}

/// The number of decimals that labels of multiples of `step` need:
/// 0 for `step ≥ 1`, else `⌈−log₁₀ step⌉` (0.5 → 1, 0.02 → 2, 0.005 → 3).
pub fn decimals(step: f64) -> usize {
    if step >= 1.0 {
        0
    } else {
        (-step.log10() - 1e-9).ceil().max(0.0) as usize
    }
}

/// `v` with `decimals` decimals, a minus sign (U+2212) for negative values
/// and no "−0".
pub fn label(v: f64, decimals: usize) -> String {
    let s = format!("{v:.decimals$}");
    match s.strip_prefix('-') {
        Some(abs) if abs.chars().all(|c| c == '0' || c == '.') => abs.to_string(),
        Some(abs) => format!("\u{2212}{abs}"),
        None => s,
    }
}

/// `10ᵉ` with the exponent in superscript digits (`10⁻³`, `10⁰`, `10⁵`).
pub fn power_of_ten(e: i32) -> String {
    const SUP: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    let mut s = String::from("10");
    if e < 0 {
        s.push('⁻');
    }
    for d in e.unsigned_abs().to_string().bytes() {
        s.push(SUP[(d - b'0') as usize]);
    }
    s
}

/// Ticks of a linear axis over `[lo, hi]`: at most `max` labelled ones and
/// light lines at a fifth of the step (a quarter for `m = 2`).
pub fn linear(lo: f64, hi: f64, max: usize) -> Ticks {
    let span = hi - lo;
    if span <= 0.0 || !span.is_finite() {
        return Ticks { major: vec![lo], minor: vec![], labels: vec![label(lo, 3)] };
    }
    let step = nice_step(span, max);
    let multiples = |step: f64| {
        let (k0, k1) = ((lo / step - 1e-9).ceil() as i64, (hi / step + 1e-9).floor() as i64);
        (k0..=k1).map(move |k| k as f64 * step).collect::<Vec<_>>()
    };
    let major = multiples(step);
    let mantissa = (step / 10f64.powf(step.log10().floor())).round();
    let minor = multiples(step / if mantissa == 2.0 { 4.0 } else { 5.0 });
    let d = decimals(step);
    let labels = major.iter().map(|v| label(*v, d)).collect();
    Ticks { major, minor, labels }
}

/// Ticks of a log axis drawn over `[lo, hi] = [log₁₀ y_lo, log₁₀ y_hi]`:
/// the decades inside it (every second or fifth one when there would be
/// more than `max`), labelled `10ᵉ`, and light lines at 2…9 × 10ᵉ. A span
/// of less than one decade falls back to [`linear`] ticks of `log₁₀ y`.
pub fn log(lo: f64, hi: f64, max: usize) -> Ticks {
    let (e0, e1) = ((lo - 1e-9).ceil() as i32, (hi + 1e-9).floor() as i32);
    if hi <= lo || e1 <= e0 {
        return linear(lo, hi, max);
    }
    let every = [1, 2, 5, 10].into_iter().find(|n| ((e1 - e0) / n + 1) as usize <= max.max(2)).unwrap_or(10);
    let major: Vec<f64> = (e0..=e1).filter(|e| e.rem_euclid(every) == 0).map(f64::from).collect();
    let minor = (e0 - 1..=e1)
        .flat_map(|e| (1..10).map(move |m| f64::from(e) + f64::from(m).log10()))
        .filter(|v| *v >= lo && *v <= hi)
        .collect();
    let labels = major.iter().map(|e| power_of_ten(*e as i32)).collect();
    Ticks { major, minor, labels }
}

/// Ticks of a symmetric log axis with the linear part `|y| ≤ 10ᵏ`, drawn
/// over `[lo, hi]` in [`super::symlog`] coordinates: 0 and ±10ᵉ (e ≥ k,
/// at `±(1 + e − k)`; every second or fifth decade when there would be more
/// than `max`), labelled `0`, `10ᵉ` and `−10ᵉ`; light lines at 2…9 × 10ᵉ
/// and at the fifths of the linear part.
pub fn symlog(lo: f64, hi: f64, k: i32, max: usize) -> Ticks {
    if hi <= lo || !(hi - lo).is_finite() {
        return linear(lo, hi, max);
    }
    let inside = |v: &f64| *v >= lo - 1e-9 && *v <= hi + 1e-9;
    // Drawn positions of the decades beyond the linear part, 1 = 10ᵏ.
    let decades = (hi.abs().max(lo.abs()) - 1.0 + 1e-9).floor().max(0.0) as i32;
    let every = [1, 2, 5, 10].into_iter().find(|n| (2 * (decades / n + 1) + 1) as usize <= max.max(3)).unwrap_or(10);
    let mut major = vec![(0.0, "0".to_string())];
    for d in (0..=decades).filter(|d| d % every == 0) {
        let pos = f64::from(1 + d);
        major.push((pos, power_of_ten(k + d)));
        major.push((-pos, format!("\u{2212}{}", power_of_ten(k + d))));
    }
    major.retain(|(v, _)| inside(v));
    major.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut minor: Vec<f64> = (1..5).flat_map(|i| [0.2 * f64::from(i), -0.2 * f64::from(i)]).collect();
    for d in 0..=decades {
        for m in 2..10 {
            let pos = f64::from(1 + d) + f64::from(m).log10();
            minor.extend([pos, -pos]);
        }
    }
    minor.retain(inside);
    minor.sort_by(f64::total_cmp);
    let (major, labels) = major.into_iter().unzip();
    Ticks { major, minor, labels }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steps_are_one_two_five_times_a_power_of_ten() {
        assert_eq!(nice_step(6.0, 7), 1.0);
        assert_eq!(nice_step(90_000.0, 7), 20_000.0);
        assert_eq!(nice_step(0.05, 7), 0.01);
        assert_eq!(nice_step(73.5, 7), 20.0);
        assert_eq!(nice_step(1.0, 11), 0.1);
        // At most `max` ticks whatever the offset.
        for (lo, hi, max) in [(-0.0278, 0.0278, 7), (-3.7, 77.1, 6), (0.7601, 0.8512, 7), (-1.4, 0.36, 8)] {
            let t = linear(lo, hi, max);
            assert!(t.major.len() <= max && t.major.len() >= 3, "{lo}..{hi}: {:?}", t.major);
            assert!(t.major.iter().all(|v| *v >= lo && *v <= hi), "{lo}..{hi}: {:?}", t.major);
        }
    }

    #[test]
    fn labels_carry_only_the_decimals_the_step_needs() {
        assert_eq!(linear(-5000.0, 95_000.0, 7).labels, ["0", "20000", "40000", "60000", "80000"]);
        assert_eq!(linear(0.0, 6.0, 7).labels, ["0", "1", "2", "3", "4", "5", "6"]);
        assert_eq!(linear(-0.026, 0.026, 7).labels, ["\u{2212}0.02", "\u{2212}0.01", "0.00", "0.01", "0.02"]);
        assert_eq!(linear(0.761, 0.845, 6).labels, ["0.78", "0.80", "0.82", "0.84"]);
        assert_eq!(decimals(0.005), 3);
        assert_eq!(decimals(0.001), 3);
        assert_eq!(decimals(0.2), 1);
        assert_eq!(decimals(50.0), 0);
        // 3 × 0.1 is 0.30000000000000004; the label is still 0.3.
        assert_eq!(label(3.0 * 0.1, 1), "0.3");
        assert_eq!(label(-1e-17, 2), "0.00");
        assert_eq!(label(-2.5, 1), "\u{2212}2.5");
    }

    #[test]
    fn log_axes_are_labelled_in_powers_of_ten() {
        assert_eq!(power_of_ten(-3), "10⁻³");
        assert_eq!(power_of_ten(0), "10⁰");
        assert_eq!(power_of_ten(12), "10¹²");
        let t = log(-1.2, 5.1, 8);
        assert_eq!(t.labels, ["10⁻¹", "10⁰", "10¹", "10²", "10³", "10⁴", "10⁵"]);
        assert_eq!(t.major, [-1.0, 0.0, 1.0, 2.0, 3.0, 4.0, 5.0]);
        // Light lines at 2…9 × 10ᵉ: 8 per whole decade.
        assert_eq!(t.minor.iter().filter(|v| **v > 1.0 && **v < 2.0).count(), 8);
        assert!((t.minor.iter().find(|v| **v > 2.0).unwrap() - 200f64.log10()).abs() < 1e-12);
        // Too many decades: every second one.
        assert_eq!(log(-6.0, 6.0, 8).major, [-6.0, -4.0, -2.0, 0.0, 2.0, 4.0, 6.0]);
        // Less than a decade: linear ticks of log₁₀ y.
        assert_eq!(log(1.1, 1.9, 7), linear(1.1, 1.9, 7));
    }

    #[test]
    fn symlog_axes_are_labelled_zero_and_powers_of_ten() {
        // 0…50 rad/s linear below 1: drawn over −0.14…2.84.
        let (lo, hi) = (-0.14, 1.0 + 50f64.log10() + 0.14);
        let t = symlog(lo, hi, 0, 8);
        assert_eq!(t.labels, ["0", "10⁰", "10¹"]);
        assert_eq!(t.major, [0.0, 1.0, 2.0]);
        // Light lines: the linear part's fifths, then 2…9 and 20…50.
        assert_eq!(t.minor.iter().filter(|v| **v > 0.0 && **v < 1.0).count(), 4);
        assert!((t.minor.iter().find(|v| **v > 2.0).unwrap() - (1.0 + 20f64.log10())).abs() < 1e-12);
        assert!(t.minor.iter().all(|v| *v >= lo && *v <= hi));
        // Both signs, and every second decade when there are many.
        let t = symlog(-3.2, 3.2, -1, 8);
        assert_eq!(t.labels, ["\u{2212}10¹", "\u{2212}10⁰", "\u{2212}10⁻¹", "0", "10⁻¹", "10⁰", "10¹"]);
        // Seven decades each side would be 15 ticks: every fifth one.
        assert_eq!(symlog(-7.5, 7.5, 0, 8).major, [-6.0, -1.0, 0.0, 1.0, 6.0]);
    }
}
