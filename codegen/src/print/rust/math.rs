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
    out
}

/// `sin_cos_all(x)`: [`sin_cos`] of several angles side by side, which
/// the compiler unrolls and evaluates two (`f64`) or four (`f32`) to an
/// SSE register. Each lane is `sin_cos` of its angle, bit for bit.
///
/// Each step of its loop computes two angles, as two calls (`x.len()` is
/// even: the printer pads to whole registers). A plain loop over the
/// angles measured the same on baseline x86-64, but with AVX (`-C
/// target-cpu=native`) the compiler vectorised it four angles at a time
/// from a stack copy of `x`, which its stores could not forward to the
/// wide load: the UR10's `forward_kinematics` took 40.8 instead of 30.6
/// ns, `mass_matrix` 51.6 instead of 45.8 and `torques` 71.6 instead of
/// 64.8 (alternating runs, 2026-12-16). Four calls per step (an `f32`
/// register's worth) cost the `f32` functions 9–28 % more instructions;
/// two cost them within ±0.4 %.
fn sin_cos_all(prec: Precision) -> TokenStream {
    let ty = prec.ty();
    quote! {
        /// [`sin_cos`] of each of `x`'s angles, side by side: the compiler unrolls the loop and
        /// evaluates the polynomials in SIMD lanes, two angles per step. The values are
        /// `sin_cos`'s, bit for bit.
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
