//! The module-level helpers the printed functions call: `sin_cos` in the
//! chosen [`MathBackend`], and the branch-free `sign` of Coulomb friction.

use super::Precision;
use crate::print::trig::{self, Kernel};
use crate::schedule::Needs;
use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

/// How generated code computes `sin` and `cos`.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub enum MathBackend {
    /// kanegen's own branch-free reduction and polynomial
    /// ([`crate::print::trig`]): no dependency, no feature, no `std`.
    /// `f64` max abs error 2.2e-16 for |x| ≤ 1e5; `f32` 9.4e-8 for
    /// |x| ≤ 1e4.
    #[default]
    Poly,
    /// `std`'s methods when the including crate's feature of this name is
    /// on, `libm` otherwise (for `no_std` targets). The crate must depend
    /// on `libm`.
    StdFeature(String),
    /// Always `std`'s methods.
    Std,
    /// Always `libm` (the crate must depend on `libm`).
    Libm,
}

/// The kernel of `prec`, and its unsigned integer type of the same width.
fn kernel(prec: Precision) -> (&'static Kernel, TokenStream) {
    match prec {
        Precision::F64 => (&trig::F64, quote!(u64)),
        Precision::F32 => (&trig::F32, quote!(u32)),
    }
}

/// Statements binding `t` (x·2/π + 1.5·2^m), `s` and `c` (sine and cosine
/// of the reduced angle) from `x`, in any type with `+ − ×` against the
/// precision's constants: the scalar, or the x4 lanes. The C printer
/// (`print::c::math`) prints the same operations in the same order.
pub(super) fn poly_reduce(prec: Precision) -> TokenStream {
    let (k, _) = kernel(prec);
    let lit = |v: f64| prec.literal_tokens(v);
    let (two_over_pi, shift) = (lit(k.two_over_pi), lit(k.shift));
    let pieces = k.pio2.iter().map(|p| {
        let p = lit(*p);
        quote!(- k * #p)
    });
    let power = trig::higher_powers(k).into_iter().map(|(p, root)| {
        let (p, root) = (format_ident!("{}", p), format_ident!("{}", root));
        quote!(let #p = #root * #root;)
    });
    let (ps, pc) = (estrin(&trig::estrin(k.sin), &lit), estrin(&trig::estrin(k.cos), &lit));
    quote! {
        // Round x·2/π to the integer k by adding 1.5·2^m; k mod 4 is in t's low bits.
        let t = x * #two_over_pi + #shift;
        let k = t - #shift;
        // Cody–Waite: r = x − k·π/2 with π/2 in pieces, |r| ≤ π/4.
        let r = x #(#pieces)*;
        let z = r * r;
        let z2 = z * z;
        #(#power)*
        // Each polynomial by Estrin's scheme: pairs c₀ + z·c₁, joined by z², z⁴, ….
        let s = r + z * r * (#ps);
        let hz = 0.5 * z;
        let w = 1.0 - hz;
        let c = w + z2 * (#pc);
    }
}

/// `term` as an expression: `low + zᵖ * high`, grouped by
/// [`trig::Term::render`] (as the C printer groups it).
fn estrin(term: &trig::Term, lit: &dyn Fn(f64) -> TokenStream) -> TokenStream {
    term.render(
        lit,
        &|low, power, high| {
            let p = format_ident!("{}", trig::power_name(power));
            quote!(#low + #p * #high)
        },
        &|e| quote!((#e)),
    )
}

/// `sin_cos_quadrant(t, s, c)`: the quadrant k mod 4, read from `t`'s low
/// bits, swaps sin and cos (bit 0, by xor with their differing bits) and
/// flips their signs (bit 1 of k, of k + 1) by masks on the bits. Swapping
/// by xor takes 4 bit operations where a blend by `and`/`andnot`/`or`
/// takes 6 and the inverted mask: on the UR10 6 fewer instructions per
/// pair of angles, `forward_kinematics` 29.4 → 28.5 ns and `mass_matrix`
/// 44.1 → 42.7 (alternating runs, 2026-12-16).
fn quadrant(prec: Precision) -> TokenStream {
    let (k, bits) = kernel(prec);
    let ty = prec.ty();
    let sign = Literal::u32_unsuffixed(k.sign_bit - 1);
    let top = Literal::u32_unsuffixed(k.sign_bit);
    quote! {
        /// The quadrant step of [`sin_cos`]: from `t` (whose low bits hold k mod 4) and the
        /// sine `s` and cosine `c` of the reduced angle, `(sin x, cos x)`, without a branch.
        #[inline(always)]
        #[allow(dead_code)]
        fn sin_cos_quadrant(t: #ty, s: #ty, c: #ty) -> (#ty, #ty) {
            let n: #bits = t.to_bits();
            let swap = (n & 1).wrapping_neg();
            let (sb, cb) = (s.to_bits(), c.to_bits());
            // The bits that differ between s and c, where k is odd: xor swaps them.
            let m = (sb ^ cb) & swap;
            // sin flips its sign with bit 1 of k; cos with bit 1 of k + 1, which is bit 1 xor bit 0.
            let flip = (n & 2) << #sign;
            (<#ty>::from_bits(sb ^ m ^ flip), <#ty>::from_bits(cb ^ m ^ flip ^ (n << #top)))
        }
    }
}

/// `sign(x)`, without a branch: `(x > 0) − (x < 0)` as an integer, then a
/// float (on x86-64, two `cmp`/`set` pairs, a `sub` and a `cvtsi2sd`).
fn sign(prec: Precision) -> TokenStream {
    let ty = prec.ty();
    quote! {
        /// The sign of `x`, without a branch: `1` for `x > 0`, `-1` for `x < 0`, and `0` for `±0`
        /// and NaN, so the Coulomb friction `F_c sign(q̇)` is zero at `q̇ = 0` exactly.
        #[must_use]
        #[inline(always)]
        #[allow(dead_code)]
        pub fn sign(x: #ty) -> #ty { <#ty>::from(i8::from(x > 0.0) - i8::from(x < 0.0)) }
    }
}

/// The helpers a module's functions call: `sin_cos`, and `sign` if any needs it.
pub fn helpers(needs: Needs, prec: Precision, math: &MathBackend) -> TokenStream {
    let ty = prec.ty();
    let libm_sc = match prec {
        Precision::F64 => quote!(::libm::sincos),
        Precision::F32 => quote!(::libm::sincosf),
    };
    let (body, doc) = match math {
        MathBackend::Poly => {
            let reduce = poly_reduce(prec);
            (quote!(#reduce sin_cos_quadrant(t, s, c)), poly_doc(prec))
        }
        MathBackend::Std => (quote!(x.sin_cos()), " `std`'s `sin_cos`.".to_string()),
        MathBackend::Libm => (quote!(#libm_sc(x)), " `libm`'s `sincos`.".to_string()),
        MathBackend::StdFeature(feature) => (
            quote! {
                #[cfg(feature = #feature)]
                { x.sin_cos() }
                #[cfg(not(feature = #feature))]
                { #libm_sc(x) }
            },
            format!(" `std`'s `sin_cos` with the crate feature `{feature}`, `libm`'s `sincos` without."),
        ),
    };
    let mut out = TokenStream::new();
    if needs.sin_cos && *math == MathBackend::Poly {
        out.extend(quadrant(prec));
    }
    if needs.sin_cos {
        out.extend(quote! {
            /// `(sin x, cos x)` of an angle `x` (rad), as this module's functions compute them:
            #[doc = #doc]
            #[must_use]
            #[inline(always)]
            #[allow(clippy::excessive_precision, clippy::unreadable_literal, clippy::approx_constant, dead_code)]
            pub fn sin_cos(x: #ty) -> (#ty, #ty) { #body }
        });
    }
    if needs.sin_cos && *math == MathBackend::Poly {
        out.extend(sin_cos_all(prec));
    }
    if needs.sign {
        out.extend(sign(prec));
    }
    if needs.atan2_sqrt {
        out.extend(atan2_sqrt(prec));
    }
    out
}

/// `mul_add(a, b, c)`, `a · b + c` rounded once, which the functions call
/// with fused multiply–adds on ([`crate::schedule::fused`]): `std`'s
/// `mul_add` (`libm`'s `fma` in the `libm` backends without `std`). It is
/// one instruction only where the target has FMA (`-C target-cpu=x86-64-v3`,
/// AArch64, a Cortex-M4F's `vfma` for `f32`); elsewhere a software routine.
pub(super) fn mul_add(prec: Precision, math: &MathBackend) -> TokenStream {
    let ty = prec.ty();
    let libm = match prec {
        Precision::F64 => quote!(::libm::fma),
        Precision::F32 => quote!(::libm::fmaf),
    };
    let (body, doc) = match math {
        MathBackend::Poly | MathBackend::Std => (quote!(a.mul_add(b, c)), " `std`'s `mul_add`.".to_string()),
        MathBackend::Libm => (quote!(#libm(a, b, c)), " `libm`'s `fma`.".to_string()),
        MathBackend::StdFeature(feature) => (
            quote! {
                #[cfg(feature = #feature)]
                { a.mul_add(b, c) }
                #[cfg(not(feature = #feature))]
                { #libm(a, b, c) }
            },
            format!(" `std`'s `mul_add` with the crate feature `{feature}`, `libm`'s `fma` without."),
        ),
    };
    quote! {
        /// `a · b + c` rounded once (IEEE 754 fused multiply–add), as this module's functions compute it:
        #[doc = #doc]
        #[must_use]
        #[inline(always)]
        #[allow(dead_code)]
        fn mul_add(a: #ty, b: #ty, c: #ty) -> #ty { #body }
    }
}

/// `atan2(y, x)` and `sqrt(x)` ([`crate::print::atan2_sqrt`]), in every
/// backend: the operations the C printer prints, in the same order.
fn atan2_sqrt(prec: Precision) -> TokenStream {
    use crate::print::atan2_sqrt::{ATAN2_DOC, ATAN_F32, ATAN_F64, SQRT_DOC, SQRT_F32, SQRT_F64};
    let ty = prec.ty();
    let lit = |v: f64| prec.literal_tokens(v);
    let (atan, root, bits, sign_bit) = match prec {
        Precision::F64 => (&ATAN_F64, &SQRT_F64, quote!(u64), 63u32),
        Precision::F32 => (&ATAN_F32, &SQRT_F32, quote!(u32), 31u32),
    };
    let magic = match prec {
        Precision::F64 => Literal::u64_unsuffixed(root.magic),
        Precision::F32 => Literal::u32_unsuffixed(root.magic as u32),
    };
    let steps = (0..root.steps).map(|_| quote!(let h = x * y; let y = y * (1.5 - 0.5 * h * y);));
    // Horner's rule, highest power first; a monic polynomial starts at `z + c₀`.
    let horner = |coefs: &[f64], monic: bool| {
        let mut it = coefs.iter();
        let first = lit(*it.next().unwrap_or(&0.0));
        let mut e = if monic { quote!(z + #first) } else { first };
        for c in it {
            let c = lit(*c);
            e = quote!((#e) * z + #c);
        }
        e
    };
    let p = horner(atan.p, false);
    let kernel = if atan.q.is_empty() {
        quote!(let a = r + r * (z * (#p));)
    } else {
        let q = horner(atan.q, true);
        quote!(let a = r + r * (z * (#p) / (#q));)
    };
    let (split, pio2, more) = (lit(atan.split), lit(atan.pio2.0), lit(atan.pio2.1));
    let (pio4, half_more, pi, twice_more) =
        (lit(atan.pio2.0 / 2.0), lit(atan.pio2.1 / 2.0), lit(atan.pio2.0 * 2.0), lit(atan.pio2.1 * 2.0));
    let top = Literal::u32_unsuffixed(sign_bit);
    quote! {
        #[doc = #ATAN2_DOC]
        #[must_use]
        #[inline]
        #[allow(clippy::excessive_precision, clippy::unreadable_literal, clippy::approx_constant, dead_code)]
        pub fn atan2(y: #ty, x: #ty) -> #ty {
            let sign: #bits = 1 << #top;
            let (ax, ay) = (<#ty>::from_bits(x.to_bits() & !sign), <#ty>::from_bits(y.to_bits() & !sign));
            // t = min(|x|, |y|) / max(|x|, |y|), by multiplications with 0 and 1; 0/0 is 0.
            let swap = <#ty>::from(u8::from(ay > ax));
            let num = swap * ax + (1.0 - swap) * ay;
            let den = swap * ay + (1.0 - swap) * ax;
            let t = num / (den + <#ty>::from(u8::from(den == 0.0)));
            // Beyond the split, atan t = π/4 + atan((t − 1)/(t + 1)).
            let m = <#ty>::from(u8::from(t > #split));
            let r = (t - m) / (1.0 + m * t);
            let z = r * r;
            #kernel
            let a = m * #pio4 + (a + m * #half_more);
            // π/2 − a where swapped, π − a where x < 0 (π's rounding error added back), then y's sign.
            let a = swap * #pio2 + ((1.0 - 2.0 * swap) * a + swap * #more);
            let neg = <#ty>::from(u8::from(x < 0.0));
            let a = neg * #pi + ((1.0 - 2.0 * neg) * a + neg * #twice_more);
            <#ty>::from_bits(a.to_bits() | (y.to_bits() & sign))
        }

        #[doc = #SQRT_DOC]
        #[must_use]
        #[inline]
        #[allow(clippy::neg_cmp_op_on_partial_ord, clippy::unreadable_literal, dead_code)]
        pub fn sqrt(x: #ty) -> #ty {
            // x < 0 becomes (−)0; NaN stays NaN.
            let x = x * <#ty>::from(u8::from(!(x < 0.0)));
            // 1/√x from the bits, then Newton's steps y ← y (3/2 − (x y) y / 2).
            let y = <#ty>::from_bits(#magic - (x.to_bits() >> 1));
            #(#steps)*
            // √x = x/√x, one Newton step on it, and −0 made +0.
            let s = x * y;
            s + 0.5 * y * (x - s * s) + 0.0
        }
    }
}

/// `sin_cos_all(x)`: [`sin_cos`] of several angles side by side, which
/// the compiler evaluates two (`f64`) or four (`f32`) to an SSE register.
/// Each lane is `sin_cos` of its angle, bit for bit.
///
/// Each step computes two angles, as two calls (`x.len()` is even: the
/// printer pads to whole registers). A plain loop over the angles measured
/// the same on baseline x86-64, but with AVX (`-C target-cpu=native`) the
/// compiler vectorised it four angles at a time from a stack copy of `x`,
/// which its stores could not forward to the wide load: the UR10's
/// `forward_kinematics` took 40.8 instead of 30.6 ns, `mass_matrix` 51.6
/// instead of 45.8 and `torques` 71.6 instead of 64.8 (alternating runs,
/// 2026-12-16). Four calls per step (an `f32` register's worth) cost the
/// `f32` functions 9–28 % more instructions; two cost them within ±0.4 %.
///
/// On x86-64 the printed `sin_cos_all` is that loop: LLVM vectorises its
/// body (seeded by the stores to `s` and `c`) and then unrolls it. On
/// other targets it is the same steps printed unrolled, one per pair of
/// the [`ANGLES_PER_CALL`](crate::schedule::ANGLES_PER_CALL) angles, each
/// under `if 2k + 1 < N`, a constant of the instance that the compiler
/// folds: on `thumbv7em-none-eabihf` (Cortex-M4F, no SIMD, so nothing
/// shrinks the body) LLVM kept the loop, a backward branch in every `f32`
/// function that computes angles (`benches/thumbv7em.rs` checks the
/// compiled code). The unrolled steps on x86-64 instead gave the arrays
/// to SROA before the vectoriser saw a store: `forward_kinematics` took
/// 512 instructions per call instead of 344, `torques` 1,191 instead of
/// 1,025, `f32::mass_matrix` 691 instead of 481 (`cargo bench --bench
/// instructions`, 2026-12-21).
fn sin_cos_all(prec: Precision) -> TokenStream {
    let ty = prec.ty();
    let most = crate::schedule::ANGLES_PER_CALL;
    let steps = (0..most / 2).map(|k| {
        let (a, b) = (Literal::usize_unsuffixed(2 * k), Literal::usize_unsuffixed(2 * k + 1));
        quote! {
            if #b < N {
                let (s0, c0) = sin_cos(x[#a]);
                let (s1, c1) = sin_cos(x[#b]);
                (s[#a], c[#a], s[#b], c[#b]) = (s0, c0, s1, c1);
            }
        }
    });
    let most = Literal::usize_unsuffixed(most);
    quote! {
        /// [`sin_cos`] of each of `x`'s angles (an even number), side by side: the compiler
        /// unrolls the loop and evaluates the polynomials in SIMD lanes, two angles per step.
        /// The values are `sin_cos`'s, bit for bit.
        #[cfg(target_arch = "x86_64")]
        #[must_use]
        #[inline(always)]
        #[allow(dead_code)]
        fn sin_cos_all<const N: usize>(x: [#ty; N]) -> ([#ty; N], [#ty; N]) {
            let (mut s, mut c) = ([0.0; N], [0.0; N]);
            for k in 0..N / 2 {
                let (s0, c0) = sin_cos(x[2 * k]);
                let (s1, c1) = sin_cos(x[2 * k + 1]);
                (s[2 * k], c[2 * k], s[2 * k + 1], c[2 * k + 1]) = (s0, c0, s1, c1);
            }
            (s, c)
        }

        /// [`sin_cos`] of each of `x`'s angles (an even number, at most eight), two per step,
        /// the steps unrolled: each `if` is on the constant `N`, decided at compile time, so
        /// that targets without SIMD (a Cortex-M4F) keep no loop. The values are
        /// `sin_cos`'s, bit for bit.
        #[cfg(not(target_arch = "x86_64"))]
        #[must_use]
        #[inline(always)]
        #[allow(dead_code)]
        fn sin_cos_all<const N: usize>(x: [#ty; N]) -> ([#ty; N], [#ty; N]) {
            const { assert!(N % 2 == 0 && N <= #most) };
            let (mut s, mut c) = ([0.0; N], [0.0; N]);
            #(#steps)*
            (s, c)
        }
    }
}

/// The doc line of the polynomial `sin_cos`.
fn poly_doc(prec: Precision) -> String {
    match prec {
        Precision::F64 => " kanegen's branch-free Cody–Waite reduction and polynomial, max abs error 2.2e-16 \
                           for |x| ≤ 1e5 (measured against `std` at 10⁷ points); NaN for NaN or ±∞."
            .to_string(),
        Precision::F32 => " kanegen's branch-free Cody–Waite reduction and polynomial, max abs error 9.4e-8 \
                           for |x| ≤ 1e4 (measured against the exact sine at 10⁷ points); NaN for NaN or ±∞."
            .to_string(),
    }
}
