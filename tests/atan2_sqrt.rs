//! The generated modules' own `atan2` and `sqrt` (branch-free, for inverse
//! kinematics; `codegen/src/print/atan2_sqrt.rs`) against `std`, over 10⁶
//! seeded points per test, and at the special values their docs promise.
use kanegen::codegen::rng::SplitMix64;
use kanegen::ur10;

const POINTS: usize = 1_000_000;

/// A number of magnitude 10^[−e, e] and random sign.
fn spread(rng: &mut SplitMix64, e: f64) -> f64 {
    let m = 10f64.powf(rng.uniform(-e, e));
    if rng.uniform(-1.0, 1.0) < 0.0 {
        -m
    } else {
        m
    }
}

#[test]
fn f64_atan2_is_within_4_5e_16_of_std() {
    let mut rng = SplitMix64::new(0xa7a2);
    let mut worst = (0.0f64, 0.0, 0.0);
    for _ in 0..POINTS {
        let (y, x) = (spread(&mut rng, 5.0), spread(&mut rng, 5.0));
        let e = (ur10::atan2(y, x) - y.atan2(x)).abs();
        if e > worst.0 || e.is_nan() {
            worst = (e, y, x);
        }
    }
    eprintln!("f64 atan2: max abs error {:e}", worst.0);
    assert!(worst.0 <= 4.5e-16, "max abs error {:e} at atan2({}, {})", worst.0, worst.1, worst.2);
}

#[test]
fn f32_atan2_is_within_3_2e_7_of_the_exact_value() {
    let mut rng = SplitMix64::new(0xa7a3);
    let mut worst = 0.0f64;
    for _ in 0..POINTS {
        let (y, x) = (spread(&mut rng, 5.0) as f32, spread(&mut rng, 5.0) as f32);
        let e = (f64::from(ur10::f32::atan2(y, x)) - f64::from(y).atan2(f64::from(x))).abs();
        worst = if e > worst || e.is_nan() { e } else { worst };
    }
    eprintln!("f32 atan2: max abs error {worst:e}");
    assert!(worst <= 3.2e-7, "max abs error {worst:e}");
}

#[test]
fn sqrt_is_within_one_ulp_of_std_for_normal_numbers() {
    let mut rng = SplitMix64::new(0x5a27);
    let (mut worst64, mut worst32) = (0.0f64, 0.0f64);
    for _ in 0..POINTS {
        let x = spread(&mut rng, 300.0).abs();
        worst64 = worst64.max((ur10::sqrt(x) - x.sqrt()).abs() / x.sqrt());
        let y = spread(&mut rng, 37.0).abs() as f32;
        let exact = f64::from(y).sqrt();
        worst32 = worst32.max((f64::from(ur10::f32::sqrt(y)) - exact).abs() / exact);
    }
    eprintln!("sqrt: max relative error f64 {worst64:e}, f32 {worst32:e}");
    assert!(worst64 <= 2.3e-16, "f64: max relative error {worst64:e}");
    assert!(worst32 <= 1.2e-7, "f32: max relative error {worst32:e}");
}

#[test]
fn special_values() {
    // atan2(±0, ±0) = ±0: a free angle at a singular pose is 0, never π.
    assert_eq!(ur10::atan2(0.0, -0.0).to_bits(), 0.0f64.to_bits());
    assert_eq!(ur10::atan2(-0.0, 0.0).to_bits(), (-0.0f64).to_bits());
    assert_eq!(ur10::atan2(0.0, -1.0), std::f64::consts::PI);
    assert_eq!(ur10::atan2(-0.0, -1.0), -std::f64::consts::PI);
    assert_eq!(ur10::atan2(1.0, 0.0), std::f64::consts::FRAC_PI_2);
    assert_eq!(ur10::f32::atan2(0.0, -0.0).to_bits(), 0.0f32.to_bits());
    assert!(ur10::atan2(f64::NAN, 1.0).is_nan() && ur10::atan2(1.0, f64::NAN).is_nan());
    assert!(ur10::f32::atan2(f32::NAN, 1.0).is_nan());
    // √max(x, 0): negatives give +0, NaN stays NaN, 0 is exact.
    for x in [-1e-18, -0.0, -5.0, 0.0] {
        assert_eq!(ur10::sqrt(x).to_bits(), 0.0f64.to_bits(), "sqrt({x})");
        assert_eq!(ur10::f32::sqrt(x as f32).to_bits(), 0.0f32.to_bits(), "f32 sqrt({x})");
    }
    assert!(ur10::sqrt(f64::NAN).is_nan() && ur10::f32::sqrt(f32::NAN).is_nan());
    for x in [1.0, 4.0, 9.0, 0.25, 1e300] {
        assert_eq!(ur10::sqrt(x), x.sqrt(), "sqrt({x})");
    }
}
