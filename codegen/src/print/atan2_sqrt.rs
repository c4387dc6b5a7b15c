//! kanegen's own `atan2` and `sqrt`, for inverse kinematics: branch-free,
//! with no `std` and no `libm`, described once as data ([`AtanKernel`],
//! [`SqrtKernel`]) for the Rust and the C printers, which print the same
//! operations in the same order.
//!
//! **`sqrt(x)` = √max(x, 0)** (a discriminant a rounding below zero gives
//! 0, NaN stays NaN):
//!
//! 1. `x ← x · (x ≥ 0 or NaN)`, a multiplication by 0 or 1;
//! 2. `y ≈ 1/√x` from the bits: `MAGIC − (bits(x) >> 1)` (Lomont's
//!    constant for `f64`, Robertson's for `f32`), relative error ≤ 3.4e-2;
//! 3. Newton's steps on `1/√x`, `y ← y·(3/2 − (x·y)·y/2)` (written so that
//!    `x = 0` gives `0·y`, not `0·∞`): 3 for `f64` (3.2e-11), 2 for `f32`
//!    (4.6e-6);
//! 4. `s = x·y`, and one Newton step on `√x` itself, `s + y·(x − s²)/2`,
//!    then `+ 0` (so `−0` becomes `+0`).
//!
//! Max relative error against `std` (10⁶ points over 10^±300, as
//! `tests/atan2_sqrt.rs` draws them): `f64` 2.2e-16 (1 ulp), `f32` 8.8e-8.
//! Subnormal `x` (below 2.2e-308, or 1.2e-38 for `f32`) is not reduced
//! correctly by step 2 and gives a wrong root of the same tiny magnitude.
//!
//! **`atan2(y, x)`**, in [−π, π], `atan2(±0, ±0) = ±0`:
//!
//! 1. `t = min(|x|, |y|)/max(|x|, |y|)` ∈ [0, 1] by multiplications with
//!    `swap = (|y| > |x|)` (a denominator of 0 becomes 1, so 0/0 is 0);
//! 2. Cephes' reduction: beyond `split` = tan(π/8), `atan t = π/4 +
//!    atan r` with `r = (t − 1)/(t + 1)`; `r = (t − m)/(1 + m·t)` for `m` =
//!    0 or 1 (the one-division form `(num − m·den)/(den + m·num)` made LLVM
//!    emit a `jne` in the UR10's closed form, 2026-12-20, so it is not
//!    used);
//! 3. `atan r = r + r·z·P(z)`, `z = r² ≤ tan²(π/8)`, by Horner's rule: P
//!    of degree 9 fitted here ([`ATAN_F64`]; Cephes' rational `P/Q` on its
//!    0.66 split cost one division more, and the UR10's inverse kinematics
//!    38 of them), or Cephes' `atanf` polynomial (`f32`);
//! 4. `π/2 − a` where swapped, `π − a` where `x < 0` (each with π's
//!    rounding error added back, Cephes' `MOREBITS`), then `y`'s sign.
//!
//! Max abs error against `std` (10⁶ points, |x|, |y| over 10^±5): `f64`
//! 4.4e-16 (1 ulp of π), `f32` 2.9e-7 (1.2 ulp of π). NaN in either argument gives NaN.

/// One precision's `atan` kernel: `atan r = r + r·z·P(z) / Q(z)` on
/// |r| ≤ `split` reduced, `z = r²`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AtanKernel {
    /// Above this `t`, reduce by π/4: tan(π/8).
    pub split: f64,
    /// P's coefficients, highest power first.
    pub p: &'static [f64],
    /// Q's coefficients below the leading 1, highest power first; empty for
    /// a plain polynomial (`Q = 1`).
    pub q: &'static [f64],
    /// π/2 rounded, and its rounding error (Cephes' `MOREBITS`).
    pub pio2: (f64, f64),
}

/// `atan` (double) on |r| ≤ tan(π/8): `r + r·z·P(z)` with P of degree 9,
/// a least-squares fit at 400 Chebyshev nodes of `(atan √z/√z − 1)/z`
/// (50 digits, mpmath), weighted by `z`: max relative error 1.4e-16 on
/// [0, tan(π/8)] evaluated in `f64` by Horner's rule (Cephes' rational
/// form on Cephes' 0.66 split costs one division more).
pub const ATAN_F64: AtanKernel = AtanKernel {
    split: 0.414_213_562_373_095_05,
    p: &[
        2.123_880_364_848_641e-2,
        -4.357_253_738_852_811e-2,
        5.691_851_840_917_154e-2,
        -6.640_978_676_645_641e-2,
        7.690_050_350_453_657e-2,
        -9.090_781_004_487_85e-2,
        1.111_110_658_583_805_7e-1,
        -1.428_571_419_337_301_1e-1,
        1.999_999_999_906_213_2e-1,
        -3.333_333_333_333_001e-1,
    ],
    q: &[],
    pio2: (std::f64::consts::FRAC_PI_2, 6.123_233_995_736_766e-17),
};

/// Cephes' `atanf` (float): max relative error 1.9e-7 on [−10, 10].
pub const ATAN_F32: AtanKernel = AtanKernel {
    split: 0.414_213_562_373_095_05,
    p: &[8.053_744_495_38e-2, -1.387_768_560_32e-1, 1.997_771_064_78e-1, -3.333_294_915_39e-1],
    q: &[],
    pio2: (std::f32::consts::FRAC_PI_2 as f64, -4.371_139e-8),
};

/// One precision's `sqrt`: the magic constant of `1/√x` and the number of
/// Newton steps on it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SqrtKernel {
    /// `bits(1/√x) ≈ MAGIC − (bits(x) >> 1)`.
    pub magic: u64,
    /// Newton steps on `1/√x` before the last one on `√x`.
    pub steps: usize,
}

/// `f64`: Lomont's constant, three steps.
pub const SQRT_F64: SqrtKernel = SqrtKernel { magic: 0x5fe6_eb50_c7b5_37a9, steps: 3 };

/// `f32`: Robertson's constant, two steps.
pub const SQRT_F32: SqrtKernel = SqrtKernel { magic: 0x5f37_5a86, steps: 2 };

/// The doc line of the printed `atan2`.
pub const ATAN2_DOC: &str = "The four-quadrant arc tangent of `y/x` (rad, in [−π, π]), without a branch: Cephes' \
                             reduction and a polynomial kernel. `atan2(±0, ±0) = ±0` (a free angle at a singular pose is 0, never \
                             π); max abs error 4.4e-16 (`f64`), 2.9e-7 (`f32`); NaN for NaN.";

/// The doc line of the printed `sqrt`.
pub const SQRT_DOC: &str = "`√max(x, 0)` without a branch: `0` for `x < 0` (a discriminant a rounding below zero), \
                            NaN for NaN. `1/√x` from the bits and Newton's steps, then one on `√x`: max relative \
                            error 2.2e-16 (`f64`), 8.8e-8 (`f32`) for normal `x`.";
