//! kanegen's own `sin_cos`: a branch-free Cody–Waite reduction and
//! polynomial, described once as data ([`Kernel`]) for every printer, so
//! that the generated code needs neither `std` nor `libm` (the default,
//! [`super::rust::MathBackend::Poly`]).
//!
//! For an angle `x` (rad):
//!
//! 1. `t = x·(2/π) + 1.5·2^m` rounds `x·2/π` to the nearest integer `k`
//!    without a rounding instruction (`m` is the mantissa width: 52 for
//!    `f64`, 23 for `f32`; `f64::round` is a library call on baseline
//!    x86-64), and `k = t − 1.5·2^m`. The low bits of `t` are `k mod 4`.
//! 2. Cody–Waite: `r = (x − k·P₁) − k·P₂ …` with `P₁ + P₂ … = π/2`, `P₁`
//!    short enough that `k·P₁` is exact for the stated range, so that
//!    `x − k·P₁` is exact too; then |r| ≤ π/4. `f64`: two pieces, fdlibm's
//!    `pio2_1` (33 bits) and `pio2_1t` (the rest, to 3.5e-27); `f32`: three.
//! 3. With `z = r²`: `sin r = r + z·r·S(z)` and `cos r = (1 − z/2) +
//!    z²·C(z)`, where `S(z) = S₁ + z·S₂ + …` and `C(z) = C₁ + z·C₂ + …`
//!    (fdlibm's `__kernel_sin`/`__kernel_cos` for `f64`; Cephes'
//!    `sinf`/`cosf` for `f32`). Each polynomial is evaluated by Estrin's
//!    scheme ([`estrin`]): pairs `c₀ + z·c₁`, joined in pairs by `z²`, those
//!    by `z⁴`, … As many operations as Horner's rule (the powers `z²`, `z⁴`
//!    are shared by the two polynomials), but a dependency chain about
//!    log₂ n multiply–adds deep instead of n; for `f64`'s six coefficients
//!    it finishes one multiply–add before the two Horner halves it
//!    replaced (for `f32`'s three the two are the same tree). The UR10's functions wait on
//!    their angles, so this latency is their time: the 6 `sin_cos` of the
//!    UR10's `forward_kinematics` take 20 of its 30 ns (measured by
//!    replacing them with two operations).
//!
//!    fdlibm adds `(1 − w) − z/2` to `w = 1 − z/2`, the rounding error of
//!    `w`, before `z²·C(z)`; kanegen does not. Dropping it costs at most
//!    half an ulp of `w ∈ [0.69, 1]` (5.6e-17) and takes one addition off
//!    the end of the chain. Together with Estrin's scheme (the two halves
//!    of Horner's rule before) it took `forward_kinematics` from 30.9 to
//!    27.6 ns and `mass_matrix` from 44.8 to 41.5 inlined into the timing
//!    loop, from 31 to 29.5 and from 45.3 to 43.5 called (alternating runs,
//!    2026-12-16), and the max error from 1.1e-16 to 2.2e-16 (`f32`: from
//!    6.6e-8 to 9.4e-8).
//! 4. The quadrant `k mod 4` swaps sin and cos (bit 0: xor each with
//!    the bits in which they differ) and flips signs (bit 1 for sin, bit 1
//!    of `k + 1`, which is bit 1 xor bit 0, for cos) by masks on the bits:
//!    no branch, no table.
//!
//! Accuracy against `std` (over 10⁷ points per range, as `tests/sin_cos.rs`
//! draws them): `f64` max abs error 2.2e-16 for |x| ≤ 1e5 (and 1e6); `f32`
//! 9.4e-8 against the exact sine of the `f32` input for |x| ≤ 1e4.
//! Beyond that the error grows in proportion to |x|, as `k·P₁` stops being
//! exact (`f64`: 7.5e-9 for |x| ≤ 1e8, 9.5e-7 for |x| ≤ 1e10; `f32`: 9.6e-7
//! for |x| ≤ 1e5), and past |x| ≈ 2^(m−1)·π/2 (3.5e15 for `f64`, 6.6e6 for
//! `f32`) the rounding trick fails and the result is meaningless (possibly
//! infinite). NaN and ±∞ give NaN; `sin(−0)` gives `+0`.

/// One precision's reduction constants and polynomial coefficients.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Kernel {
    /// 2/π rounded to the precision.
    pub two_over_pi: f64,
    /// 1.5·2^m, m the mantissa width: adding it rounds to an integer.
    pub shift: f64,
    /// π/2 = P₁ + P₂ + …, each exact in the precision; `k·P₁` is exact
    /// for the stated range.
    pub pio2: &'static [f64],
    /// S₁, S₂, …: `sin r = r + z·r·(S₁ + z·(S₂ + …))`.
    pub sin: &'static [f64],
    /// C₁, C₂, …: `cos r = (1 − z/2) + z²·(C₁ + z·(C₂ + …))`.
    pub cos: &'static [f64],
    /// The position of the sign bit (63 or 31).
    pub sign_bit: u32,
}

/// The `f64` kernel: fdlibm's coefficients (max error < 1 ulp on |r| ≤ π/4),
/// π/2 in fdlibm's two pieces `pio2_1` (33 bits) and `pio2_1t`.
pub const F64: Kernel = Kernel {
    two_over_pi: std::f64::consts::FRAC_2_PI,
    shift: 6_755_399_441_055_744.0,
    pio2: &[1.570_796_326_734_125_6, 6.077_100_506_506_192e-11],
    sin: &[
        -1.666_666_666_666_663_2e-1,
        8.333_333_333_322_49e-3,
        -1.984_126_982_985_795e-4,
        2.755_731_370_707_007e-6,
        -2.505_076_025_340_686_3e-8,
        1.589_690_995_211_55e-10,
    ],
    cos: &[
        4.166_666_666_666_66e-2,
        -1.388_888_888_887_411e-3,
        2.480_158_728_947_673e-5,
        -2.755_731_435_139_066_3e-7,
        2.087_572_321_298_175e-9,
        -1.135_964_755_778_819_5e-11,
    ],
    sign_bit: 63,
};

/// The `f32` kernel: Cephes' `sinf`/`cosf` coefficients, π/2 in three
/// pieces of which the first two have 8 and 11 significant bits.
pub const F32: Kernel = Kernel {
    two_over_pi: std::f32::consts::FRAC_2_PI as f64,
    shift: 12_582_912.0,
    pio2: &[1.570_312_5, 4.837_512_969_970_703e-4, 7.549_789_954_891_882e-8],
    sin: &[-1.666_665_461_1e-1, 8.332_160_873_6e-3, -1.951_529_589_1e-4],
    cos: &[4.166_664_568_298_827e-2, -1.388_731_625_493_765e-3, 2.443_315_711_809_948e-5],
    sign_bit: 31,
};

/// A polynomial in `z` as the printers evaluate it: a coefficient, or
/// `low + z^power·high` ([`estrin`]).
#[derive(Clone, Debug, PartialEq)]
pub enum Term {
    /// A constant coefficient.
    Coef(f64),
    /// `low + z^power·high`, `power` a power of two.
    Join {
        /// The terms of the lower powers.
        low: Box<Term>,
        /// The power of `z` that multiplies `high`.
        power: u32,
        /// The terms of the higher powers, divided by `z^power`.
        high: Box<Term>,
    },
}

impl Term {
    /// The highest power of `z` the evaluation multiplies by (1 for a
    /// single pair, 0 for a constant).
    pub fn max_power(&self) -> u32 {
        match self {
            Term::Coef(_) => 0,
            Term::Join { low, power, high } => (*power).max(low.max_power()).max(high.max_power()),
        }
    }

    /// The term built bottom-up: `coef(c)` for a coefficient and
    /// `join(low, power, high)` for `low + z^power·high`, where a side that
    /// is itself a join is first passed through `group` (parentheses, in
    /// the printers). One grouping for every printer, so that the Rust and
    /// C kernels add in the same order and agree bit for bit.
    pub fn render<T>(&self, coef: &dyn Fn(f64) -> T, join: &dyn Fn(T, u32, T) -> T, group: &dyn Fn(T) -> T) -> T {
        match self {
            Term::Coef(v) => coef(*v),
            Term::Join { low, power, high } => {
                let side = |t: &Term| match t {
                    Term::Coef(_) => t.render(coef, join, group),
                    Term::Join { .. } => group(t.render(coef, join, group)),
                };
                join(side(low), *power, side(high))
            }
        }
    }
}

/// Estrin's scheme for `c₀ + c₁·z + c₂·z² + …`: adjacent terms joined in
/// pairs, `c₀ + z·c₁`, `c₂ + z·c₃`, …; those pairs joined by `z²`, then by
/// `z⁴`, until one term is left. An odd term out is carried up unchanged.
/// An empty polynomial is the coefficient 0.
pub fn estrin(c: &[f64]) -> Term {
    let mut level: Vec<Term> = c.iter().map(|v| Term::Coef(*v)).collect();
    let mut power = 1;
    while level.len() > 1 {
        let mut next = Vec::with_capacity(level.len().div_ceil(2));
        let mut it = level.into_iter();
        while let Some(low) = it.next() {
            next.push(match it.next() {
                Some(high) => Term::Join { low: Box::new(low), power, high: Box::new(high) },
                None => low,
            });
        }
        level = next;
        power *= 2;
    }
    level.pop().unwrap_or(Term::Coef(0.0))
}

/// The name the printed kernels give `z^power`: `z`, `z2`, `z4`, …
pub fn power_name(power: u32) -> String {
    if power == 1 {
        "z".to_string()
    } else {
        format!("z{power}")
    }
}

/// The powers of `z` a kernel binds beyond `z` and `z2` (always bound),
/// each the square of the one before: `[("z4", "z2"), ("z8", "z4"), …]` up
/// to the highest power `sin` and `cos` use.
pub fn higher_powers(k: &Kernel) -> Vec<(String, String)> {
    let top = estrin(k.sin).max_power().max(estrin(k.cos).max_power());
    std::iter::successors(Some(4u32), |p| Some(p * 2))
        .take_while(|p| *p <= top)
        .map(|p| (power_name(p), power_name(p / 2)))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The `f64` kernel evaluated as the printed code evaluates it, except
    /// the quadrant, taken by the blend that the printers' xor replaces
    /// (the two give the same bits).
    fn sin_cos_f64(x: f64) -> (f64, f64) {
        let k = &F64;
        let t = x * k.two_over_pi + k.shift;
        let n = t - k.shift;
        let r = (x - n * k.pio2[0]) - n * k.pio2[1];
        let z = r * r;
        let (z2, z4) = (z * z, (z * z) * (z * z));
        let powers = [z, z2, z4];
        let eval = |t: &Term| {
            t.render(&|v| v, &|low, power, high| low + powers[power.trailing_zeros() as usize] * high, &|e| e)
        };
        let s = r + z * r * eval(&estrin(k.sin));
        let c = (1.0 - 0.5 * z) + z2 * eval(&estrin(k.cos));
        let bits = t.to_bits();
        let swap = (bits & 1).wrapping_neg();
        let (sb, cb) = (s.to_bits(), c.to_bits());
        // The blend by and/andnot/or and k + 1 that the xor form of the printers replaces.
        let sin = (sb & !swap) | (cb & swap);
        let cos = (cb & !swap) | (sb & swap);
        (f64::from_bits(sin ^ ((bits & 2) << 62)), f64::from_bits(cos ^ ((bits.wrapping_add(1) & 2) << 62)))
    }

    #[test]
    fn estrin_joins_pairs_by_z_then_z2_then_z4() {
        let c = |v: f64| Box::new(Term::Coef(v));
        let join = |low, power, high| Box::new(Term::Join { low, power, high });
        // (1 + z·2) + z²·(3 + z·4) + z⁴·(5 + z·6)
        let six = join(join(join(c(1.0), 1, c(2.0)), 2, join(c(3.0), 1, c(4.0))), 4, join(c(5.0), 1, c(6.0)));
        assert_eq!(estrin(&[1.0, 2.0, 3.0, 4.0, 5.0, 6.0]), *six);
        // An odd term is carried up: (1 + z·2) + z²·3.
        assert_eq!(estrin(&[1.0, 2.0, 3.0]), *join(join(c(1.0), 1, c(2.0)), 2, c(3.0)));
        assert_eq!(estrin(&[7.0]), Term::Coef(7.0));
        assert_eq!(estrin(&[]), Term::Coef(0.0));
        assert_eq!(six.max_power(), 4);
        assert_eq!(higher_powers(&F64), [("z4".to_string(), "z2".to_string())]);
        assert!(higher_powers(&F32).is_empty());
        assert_eq!((power_name(1), power_name(8)), ("z".to_string(), "z8".to_string()));
    }

    #[test]
    fn the_pieces_of_pi_over_2_add_up() {
        let sum = F64.pio2[0] + F64.pio2[1];
        assert_eq!(sum, std::f64::consts::FRAC_PI_2);
        let sum32 = (F32.pio2[0] as f32) + (F32.pio2[1] as f32) + (F32.pio2[2] as f32);
        assert_eq!(sum32, std::f32::consts::FRAC_PI_2);
    }

    #[test]
    fn the_first_pieces_are_short_enough_for_exact_products() {
        // k·P is exact when k has at most 53 − bits(P) bits (24 − bits(P) in f32).
        let bits = |v: f64| 53 - v.to_bits().trailing_zeros().min(52);
        assert!(bits(F64.pio2[0]) <= 33);
        let bits32 = |v: f64| 24 - (v as f32).to_bits().trailing_zeros().min(23);
        assert!(bits32(F32.pio2[0]) <= 8 && bits32(F32.pio2[1]) <= 11);
    }

    #[test]
    fn the_reference_evaluation_matches_std_within_one_ulp_of_one() {
        for i in -2000..=2000 {
            let x = f64::from(i) * 0.0137;
            let (s, c) = sin_cos_f64(x);
            assert!((s - x.sin()).abs() <= 2.3e-16 && (c - x.cos()).abs() <= 2.3e-16, "x = {x}");
        }
        let (s, c) = sin_cos_f64(f64::NAN);
        assert!(s.is_nan() && c.is_nan());
        let (s, c) = sin_cos_f64(f64::INFINITY);
        assert!(s.is_nan() && c.is_nan());
    }
}
