//! The C helpers: `sign` (Coulomb friction, branch-free) and `sin_cos`,
//! kanegen's branch-free Cody–Waite reduction and
//! polynomial ([`crate::print::trig`]), printed as a `static inline`
//! function with the same operations in the same order as the Rust
//! printer's (`print::rust::math`), so the two agree bit for bit. The bits
//! of a float move through `memcpy` (defined in C99 and C++ alike; the
//! compiler turns it into a register move).

use super::{literal, suffix, ty};
use crate::print::trig::{self, Kernel};
use crate::print::Precision;
use std::cell::Cell;

/// `term` as an expression, `low + zP * high`, grouped by
/// [`trig::Term::render`] (as the Rust printer groups it).
fn estrin(prec: Precision, term: &trig::Term, math_h: &Cell<bool>) -> String {
    term.render(
        &|v| literal(prec, v, math_h),
        &|low, power, high| format!("{low} + {} * {high}", trig::power_name(power)),
        &|e| format!("({e})"),
    )
}

/// The struct the helper returns: `PREFIX_SinCos[_f32]`, members `s` and `c`.
pub(super) fn result_type(prefix: &str, prec: Precision) -> String {
    format!("{prefix}_SinCos{}", suffix(prec))
}

/// `static inline PREFIX_SinCos[_f32] PREFIX_sin_cos[_f32](T x)` and its
/// result type.
pub(super) fn sin_cos(prefix: &str, prec: Precision) -> String {
    let (k, bits, one): (&Kernel, &str, &str) = match prec {
        Precision::F64 => (&trig::F64, "uint64_t", "1.0"),
        Precision::F32 => (&trig::F32, "uint32_t", "1.0f"),
    };
    let unused = Cell::new(false);
    let lit = |v: f64| literal(prec, v, &unused);
    let (t, sfx) = (ty(prec), suffix(prec));
    let (two_over_pi, shift) = (lit(k.two_over_pi), lit(k.shift));
    let pieces: String = k.pio2.iter().map(|p| format!(" - k * {}", lit(*p))).collect();
    let higher = trig::higher_powers(k);
    let power: String = higher.iter().map(|(p, root)| format!("    const {t} {p} = {root} * {root};\n")).collect();
    let ps = estrin(prec, &trig::estrin(k.sin), &unused);
    let pc = estrin(prec, &trig::estrin(k.cos), &unused);
    let half = lit(0.5);
    let joins: Vec<&str> = std::iter::once("z2").chain(higher.iter().map(|(p, _)| p.as_str())).collect();
    let joins = joins.join(", ");
    let (sign, top) = (k.sign_bit - 1, k.sign_bit);
    let rt = result_type(prefix, prec);
    format!(
        "/* (sin x, cos x) of an angle x (rad): kanegen's branch-free Cody-Waite reduction and polynomial\n \
         * (fdlibm's kernels for double, Cephes' for float), the same operations as the Rust output's\n \
         * sin_cos. double: max abs error 2.2e-16 for |x| <= 1e5; float: 9.4e-8 for |x| <= 1e4. */\n\
         typedef struct {rt} {{\n    {t} s;\n    {t} c;\n}} {rt};\n\n\
         static inline {rt} {prefix}_sin_cos{sfx}({t} x)\n{{\n\
         \x20   /* Round x*2/pi to the integer k by adding 1.5*2^m; k mod 4 is in t's low bits. */\n\
         \x20   const {t} t = x * {two_over_pi} + {shift};\n\
         \x20   const {t} k = t - {shift};\n\
         \x20   /* Cody-Waite: r = x - k*pi/2 with pi/2 in pieces, |r| <= pi/4. */\n\
         \x20   const {t} r = x{pieces};\n\
         \x20   const {t} z = r * r;\n\
         \x20   const {t} z2 = z * z;\n\
         {power}\
         \x20   /* Each polynomial by Estrin's scheme: pairs c0 + z*c1, joined by {joins}. */\n\
         \x20   const {t} s = r + z * r * ({ps});\n\
         \x20   const {t} hz = {half} * z;\n\
         \x20   const {t} w = {one} - hz;\n\
         \x20   const {t} c = w + z2 * ({pc});\n\
         \x20   /* Quadrant k mod 4: bit 0 swaps sin and cos (xor with their differing bits), bit 1 of k (of k + 1:\n     * bit 1 xor bit 0) flips the sign of sin (of cos). */\n\
         \x20   {bits} n, sb, cb, swap, m, flip, sin_bits, cos_bits;\n\
         \x20   {rt} out;\n\
         \x20   memcpy(&n, &t, sizeof n);\n\
         \x20   memcpy(&sb, &s, sizeof sb);\n\
         \x20   memcpy(&cb, &c, sizeof cb);\n\
         \x20   swap = ({bits})0 - (n & 1u);\n\
         \x20   m = (sb ^ cb) & swap;\n\
         \x20   flip = (n & 2u) << {sign};\n\
         \x20   sin_bits = sb ^ m ^ flip;\n\
         \x20   cos_bits = cb ^ m ^ flip ^ (n << {top});\n\
         \x20   memcpy(&out.s, &sin_bits, sizeof out.s);\n\
         \x20   memcpy(&out.c, &cos_bits, sizeof out.c);\n\
         \x20   return out;\n\
         }}\n"
    )
}

/// `static inline void PREFIX_sin_cos_lanes[_f32](const T x[L], T s[L], T
/// c[L])`: [`sin_cos`] of the `L` angles of one SSE register (2 `double`s,
/// 4 `float`s), side by side. The loop's count is a constant, so the
/// compiler unrolls it and evaluates the polynomials in one vector
/// register, with no branch left: GCC 12 vectorises it at `-O2` and `-O3`
/// alike (a helper over `n` angles stayed a loop at `-O2`, and two plain
/// calls are not vectorised). The values are [`sin_cos`]'s, bit for bit.
pub(super) fn sin_cos_lanes(prefix: &str, prec: Precision) -> String {
    let (t, sfx, lanes) = (ty(prec), suffix(prec), prec.sse_lanes());
    let rt = result_type(prefix, prec);
    format!(
        "/* {prefix}_sin_cos{sfx} of the {lanes} angles of one SSE register, side by side: the compiler unrolls the loop\n \
         * and evaluates the polynomials in one vector register. The values are {prefix}_sin_cos{sfx}'s, bit for bit. */\n\
         static inline void {prefix}_sin_cos_lanes{sfx}(const {t} x[{lanes}], {t} s[{lanes}], {t} c[{lanes}])\n{{\n\
         \x20   int i;\n\
         \x20   for (i = 0; i < {lanes}; ++i) {{\n\
         \x20       const {rt} sc = {prefix}_sin_cos{sfx}(x[i]);\n\
         \x20       s[i] = sc.s;\n\
         \x20       c[i] = sc.c;\n\
         \x20   }}\n\
         }}\n"
    )
}

/// The comment on a function with Coulomb friction (one that calls `sign`).
pub(super) const SIGN_DOC: &str = "Joint friction `F_v qd + F_c sign(qd)` is in it: sign(0) = 0, so at qd = 0 \
                                   exactly the Coulomb term is zero.";

/// `static inline T PREFIX_sign[_f32](T x)`: `(x > 0) - (x < 0)` as an
/// `int`, then a float; the same values as the Rust output's `sign`.
pub(super) fn sign(prefix: &str, prec: Precision) -> String {
    let (t, sfx) = (ty(prec), suffix(prec));
    format!(
        "/* The sign of x without a branch: 1 for x > 0, -1 for x < 0, 0 for +-0 and NaN. */\n\
         static inline {t} {prefix}_sign{sfx}({t} x)\n{{\n    return ({t})((x > 0) - (x < 0));\n}}\n"
    )
}

/// `static inline T PREFIX_atan2[_f32](T y, T x)` (if `with_atan2`) and
/// `PREFIX_sqrt[_f32](T x)` ([`crate::print::atan2_sqrt`]), with their
/// `PREFIX_one_if[_f32]`: the same operations, in the same order, as the
/// Rust output's `atan2` and `sqrt`. Without `with_atan2` (an arm whose
/// only use of them is `inverse_kinematics_near`'s damped least squares)
/// no `atan2` is printed, which clang would warn of as unused.
pub(super) fn atan2_sqrt(prefix: &str, prec: Precision, with_atan2: bool) -> String {
    use crate::print::atan2_sqrt::{ATAN_F32, ATAN_F64, SQRT_F32, SQRT_F64};
    let (atan, root, bits, top, magic) = match prec {
        Precision::F64 => (&ATAN_F64, &SQRT_F64, "uint64_t", 63, format!("0x{:x}u", SQRT_F64.magic)),
        Precision::F32 => (&ATAN_F32, &SQRT_F32, "uint32_t", 31, format!("0x{:x}u", SQRT_F32.magic)),
    };
    let unused = Cell::new(false);
    let lit = |v: f64| literal(prec, v, &unused);
    let (t, sfx) = (ty(prec), suffix(prec));
    // Horner's rule, highest power first; a monic polynomial starts at `z + c0`.
    let horner = |coefs: &[f64], monic: bool| {
        let mut it = coefs.iter();
        let first = lit(*it.next().unwrap_or(&0.0));
        let mut e = if monic { format!("z + {first}") } else { first };
        for c in it {
            e = format!("({e}) * z + {}", lit(*c));
        }
        e
    };
    let p = horner(atan.p, false);
    let kernel = if atan.q.is_empty() {
        format!("r + r * (z * ({p}))")
    } else {
        format!("r + r * (z * ({p}) / ({}))", horner(atan.q, true))
    };
    let (one, two, half, onehalf, zero) = (lit(1.0), lit(2.0), lit(0.5), lit(1.5), lit(0.0));
    let split = lit(atan.split);
    let (pio2, more) = (lit(atan.pio2.0), lit(atan.pio2.1));
    let (pio4, half_more) = (lit(atan.pio2.0 / 2.0), lit(atan.pio2.1 / 2.0));
    let (pi, twice_more) = (lit(atan.pio2.0 * 2.0), lit(atan.pio2.1 * 2.0));
    let steps: String = (0..root.steps)
        .map(|k| {
            format!(
                "    const {t} h{k} = x0 * y{k};\n    const {t} y{} = y{k} * ({onehalf} - {half} * h{k} * y{k});\n",
                k + 1
            )
        })
        .collect();
    let last = root.steps;
    let one_if = format!(
        "/* 1 if c, else 0, by a mask of the bits of 1: GCC 12 -O2 compiles a plain (T)(a > b) with a jbe. */\n\
         static inline {t} {prefix}_one_if{sfx}(int c)\n{{\n\
         \x20   const {t} one = {one};\n\
         \x20   {bits} b;\n\
         \x20   {t} r;\n\
         \x20   memcpy(&b, &one, sizeof b);\n\
         \x20   b &= -({bits})c;\n\
         \x20   memcpy(&r, &b, sizeof r);\n\
         \x20   return r;\n\
         }}\n\n"
    );
    let atan2 = format!(
        "/* The four-quadrant arc tangent of y/x (rad, in [-pi, pi]) without a branch: Cephes' reduction\n \
         * and a polynomial kernel, the same operations as the Rust output's atan2. atan2(+-0, +-0) = +-0 (a free angle\n \
         * at a singular pose is 0, never pi); max abs error 4.4e-16 (double), 2.9e-7 (float). */\n\
         static inline {t} {prefix}_atan2{sfx}({t} y, {t} x)\n{{\n\
         \x20   const {bits} sign = ({bits})1 << {top};\n\
         \x20   {bits} xb, yb, ab;\n\
         \x20   {t} ax, ay, a;\n\
         \x20   memcpy(&xb, &x, sizeof xb);\n\
         \x20   memcpy(&yb, &y, sizeof yb);\n\
         \x20   xb &= ~sign;\n\
         \x20   memcpy(&ax, &xb, sizeof ax);\n\
         \x20   ab = yb & ~sign;\n\
         \x20   memcpy(&ay, &ab, sizeof ay);\n\
         \x20   {{\n\
         \x20       /* t = min(|x|, |y|) / max(|x|, |y|), by multiplications with 0 and 1; 0/0 is 0. */\n\
         \x20       const {t} swap = {prefix}_one_if{sfx}(ay > ax);\n\
         \x20       const {t} num = swap * ax + ({one} - swap) * ay;\n\
         \x20       const {t} den = swap * ay + ({one} - swap) * ax;\n\
         \x20       const {t} t = num / (den + {prefix}_one_if{sfx}(den == {zero}));\n\
         \x20       /* Beyond the split, atan t = pi/4 + atan((t - 1)/(t + 1)). */\n\
         \x20       const {t} m = {prefix}_one_if{sfx}(t > {split});\n\
         \x20       const {t} r = (t - m) / ({one} + m * t);\n\
         \x20       const {t} z = r * r;\n\
         \x20       const {t} a0 = {kernel};\n\
         \x20       const {t} a1 = m * {pio4} + (a0 + m * {half_more});\n\
         \x20       /* pi/2 - a where swapped, pi - a where x < 0 (pi's rounding error added back), then y's sign. */\n\
         \x20       const {t} a2 = swap * {pio2} + (({one} - {two} * swap) * a1 + swap * {more});\n\
         \x20       const {t} neg = {prefix}_one_if{sfx}(x < {zero});\n\
         \x20       a = neg * {pi} + (({one} - {two} * neg) * a2 + neg * {twice_more});\n\
         \x20   }}\n\
         \x20   memcpy(&ab, &a, sizeof ab);\n\
         \x20   ab |= yb & sign;\n\
         \x20   memcpy(&a, &ab, sizeof a);\n\
         \x20   return a;\n\
         }}\n\n"
    );
    let sqrt = format!(
        "/* sqrt(max(x, 0)) without a branch: 0 for x < 0 (a discriminant a rounding below zero), NaN for NaN.\n \
         * 1/sqrt(x) from the bits and Newton's steps, then one on sqrt(x): the same operations as the Rust\n \
         * output's sqrt; max relative error 2.2e-16 (double), 8.8e-8 (float) for normal x. */\n\
         static inline {t} {prefix}_sqrt{sfx}({t} x)\n{{\n\
         \x20   const {t} x0 = x * {prefix}_one_if{sfx}(!(x < {zero}));\n\
         \x20   {bits} b;\n\
         \x20   {t} y0;\n\
         \x20   memcpy(&b, &x0, sizeof b);\n\
         \x20   b = {magic} - (b >> 1);\n\
         \x20   memcpy(&y0, &b, sizeof y0);\n\
         {steps}\
         \x20   {{\n\
         \x20       const {t} s = x0 * y{last};\n\
         \x20       return s + {half} * y{last} * (x0 - s * s) + {zero};\n\
         \x20   }}\n\
         }}\n"
    );
    if with_atan2 {
        one_if + &atan2 + &sqrt
    } else {
        one_if + &sqrt
    }
}
