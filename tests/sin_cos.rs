//! The generated modules' own `sin_cos` (kanegen's branch-free Cody–Waite
//! reduction and polynomial, the default math backend) against `std`, over
//! 10⁷ points per range: half drawn at random, half on a uniform grid.
use kanegen::codegen::rng::SplitMix64;
use kanegen::ur10;

const POINTS: usize = 10_000_000;

/// The abs error of the `f64` `sin_cos` at `x`, against `std`.
fn f64_error(x: f64) -> f64 {
    let (s, c) = ur10::sin_cos(x);
    (s - x.sin()).abs().max((c - x.cos()).abs())
}

/// The abs error of the `f32` `sin_cos` at `x` rounded to `f32`, against
/// the sine and cosine of that rounded input in `f64`.
fn f32_error(x: f64) -> f64 {
    let x = x as f32;
    let (s, c) = ur10::f32::sin_cos(x);
    let (es, ec) = f64::from(x).sin_cos();
    (f64::from(s) - es).abs().max((f64::from(c) - ec).abs())
}

/// The worst of `error(x)` over |x| ≤ `range`, and where it occurs.
fn worst(range: f64, error: impl Fn(f64) -> f64) -> (f64, f64) {
    let mut rng = SplitMix64::new(0x5eed_0f5c);
    let (mut err, mut at) = (0.0f64, 0.0);
    for i in 0..POINTS {
        let x = if i % 2 == 0 { rng.uniform(-range, range) } else { (i as f64 / POINTS as f64 * 2.0 - 1.0) * range };
        let e = error(x);
        if e > err || e.is_nan() {
            (err, at) = (e, x);
        }
    }
    (err, at)
}

#[test]
fn f64_sin_cos_is_within_1e_15_of_std_up_to_1e5() {
    for range in [1.0, std::f64::consts::PI, 100.0, 1e5] {
        let (err, at) = worst(range, f64_error);
        assert!(err <= 1e-15, "|x| ≤ {range}: max abs error {err:e} at x = {at}");
    }
}

#[test]
fn f32_sin_cos_is_within_2e_7_of_the_exact_value_up_to_1e4() {
    for range in [1.0, 100.0, 1e4] {
        let (err, at) = worst(range, f32_error);
        assert!(err <= 2e-7, "|x| ≤ {range}: max abs error {err:e} at x = {at}");
    }
}

#[test]
fn special_values_give_nan_and_zero_gives_exact_values() {
    for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let (s, c) = ur10::sin_cos(x);
        assert!(s.is_nan() && c.is_nan(), "sin_cos({x}) = ({s}, {c})");
        let (s, c) = ur10::f32::sin_cos(x as f32);
        assert!(s.is_nan() && c.is_nan(), "f32 sin_cos({x}) = ({s}, {c})");
    }
    assert_eq!(ur10::sin_cos(0.0), (0.0, 1.0));
    assert_eq!(ur10::f32::sin_cos(0.0), (0.0, 1.0));
    // Quadrant boundaries: exact signs and near-exact values.
    for k in -8..=8 {
        let x = f64::from(k) * std::f64::consts::FRAC_PI_2;
        let (s, c) = ur10::sin_cos(x);
        assert!((s - x.sin()).abs() <= 2.3e-16 && (c - x.cos()).abs() <= 2.3e-16, "k = {k}: ({s}, {c})");
    }
}

#[test]
fn beyond_the_range_the_error_grows_but_stays_bounded_up_to_1e8() {
    let (err, at) = worst(1e8, f64_error);
    assert!(err <= 1e-7, "|x| ≤ 1e8: max abs error {err:e} at x = {at}");
}
