//! `pub mod x4`: the functions marked `batch` in the table, for four
//! states at once, from the same schedules as the scalar functions.
//!
//! Each joint vector is `[[f64; 4]; N]`, indexed `[joint][lane]`, and each
//! output keeps its shape with the lane innermost. The body is the scalar
//! body, printed once as a function generic over the lane count `L`, over
//! a private `Lanes<L>` type (`[f64; L]` with lane-wise `+ − × ÷`, also
//! against `f64` constants) whose arrays LLVM vectorises. With AVX (one
//! register holds four `f64`) the public function runs it on all four
//! lanes; without (SSE2: two `f64` per register and 16 registers, where
//! four lanes spill), on two halves of two lanes, which measured faster.
//! Every lane runs the scalar function's operations in the scalar
//! function's order, so each lane equals the scalar result bit for bit.

use super::math::poly_reduce;
use super::{array_nest, array_type, function_allows, ExprRenderer, MathBackend, Precision, Texts};
use crate::schedule::Schedule;
use crate::sym::Node;
use crate::trace::Shape;
use proc_macro2::{Ident, Literal, TokenStream};
use quote::{format_ident, quote};

/// The number of states a batch function evaluates at once.
pub const LANES: usize = 4;

/// The `Lanes<L>` type, its arithmetic, the lane-wise `sin_cos`, and the
/// helpers that split four lanes into two halves and join them again.
fn lanes_type(sin_cos: bool, sign: bool, math: &MathBackend) -> TokenStream {
    let op = |tr: TokenStream, method: TokenStream, sym: TokenStream| {
        quote! {
            impl<const L: usize> core::ops::#tr for Lanes<L> {
                type Output = Lanes<L>;
                #[inline(always)]
                fn #method(self, b: Lanes<L>) -> Lanes<L> { Lanes(core::array::from_fn(|i| self.0[i] #sym b.0[i])) }
            }
            impl<const L: usize> core::ops::#tr<f64> for Lanes<L> {
                type Output = Lanes<L>;
                #[inline(always)]
                fn #method(self, b: f64) -> Lanes<L> { Lanes(self.0.map(|a| a #sym b)) }
            }
            impl<const L: usize> core::ops::#tr<Lanes<L>> for f64 {
                type Output = Lanes<L>;
                #[inline(always)]
                fn #method(self, b: Lanes<L>) -> Lanes<L> { Lanes(b.0.map(|b| self #sym b)) }
            }
        }
    };
    let add = op(quote!(Add), quote!(add), quote!(+));
    let sub = op(quote!(Sub), quote!(sub), quote!(-));
    let mul = op(quote!(Mul), quote!(mul), quote!(*));
    let div = op(quote!(Div), quote!(div), quote!(/));
    let trig = sin_cos.then(|| match math {
        // The polynomial's arithmetic over the lanes, the quadrant's bits per lane.
        MathBackend::Poly => {
            let reduce = poly_reduce(Precision::F64);
            quote! {
                /// [`super::sin_cos`] of each lane: its reduction and polynomial over the lanes.
                #[inline(always)]
                #[allow(clippy::excessive_precision, clippy::unreadable_literal, clippy::approx_constant)]
                fn sin_cos<const L: usize>(x: Lanes<L>) -> (Lanes<L>, Lanes<L>) {
                    #reduce
                    let sc: [(f64, f64); L] = core::array::from_fn(|i| super::sin_cos_quadrant(t.0[i], s.0[i], c.0[i]));
                    (Lanes(sc.map(|p| p.0)), Lanes(sc.map(|p| p.1)))
                }
            }
        }
        _ => quote! {
            /// The scalar [`super::sin_cos`] of each lane.
            #[inline(always)]
            fn sin_cos<const L: usize>(x: Lanes<L>) -> (Lanes<L>, Lanes<L>) {
                let sc = x.0.map(super::sin_cos);
                (Lanes(sc.map(|p| p.0)), Lanes(sc.map(|p| p.1)))
            }
        },
    });
    let sign = sign.then(|| {
        quote! {
            /// The scalar [`super::sign`] of each lane.
            #[inline(always)]
            fn sign<const L: usize>(x: Lanes<L>) -> Lanes<L> {
                Lanes(x.0.map(super::sign))
            }
        }
    });
    quote! {
        /// `L` `f64` lanes with lane-wise arithmetic.
        #[derive(Clone, Copy)]
        struct Lanes<const L: usize>([f64; L]);
        #add
        #sub
        #mul
        #div
        impl<const L: usize> core::ops::Neg for Lanes<L> {
            type Output = Lanes<L>;
            #[inline(always)]
            fn neg(self) -> Lanes<L> { Lanes(self.0.map(|a| -a)) }
        }
        #trig
        #sign
        /// A joint vector's lanes as [`Lanes`].
        #[inline(always)]
        fn a_lanes<const L: usize, const N: usize>(x: &[[f64; L]; N]) -> [Lanes<L>; N] {
            (*x).map(Lanes)
        }
        /// Lanes 0 and 1 of a joint vector.
        #[inline(always)]
        fn low<const N: usize>(x: &[[f64; 4]; N]) -> [[f64; 2]; N] {
            x.map(|l| [l[0], l[1]])
        }
        /// Lanes 2 and 3 of a joint vector.
        #[inline(always)]
        fn high<const N: usize>(x: &[[f64; 4]; N]) -> [[f64; 2]; N] {
            x.map(|l| [l[2], l[3]])
        }
        /// Lanes 0, 1 of `low` and 2, 3 of `high` as four lanes.
        #[inline(always)]
        fn join(low: [f64; 2], high: [f64; 2]) -> [f64; 4] {
            [low[0], low[1], high[0], high[1]]
        }
    }
}

/// `mul_add` over lanes: the scalar [`super::mul_add`] of each lane, for
/// any mix of lanes and `f64` constants.
fn lanes_mul_add() -> TokenStream {
    quote! {
        /// A [`Lanes`] or an `f64` constant (the same in every lane).
        trait Lane<const L: usize>: Copy {
            /// The value in each lane.
            fn lanes(self) -> Lanes<L>;
        }
        impl<const L: usize> Lane<L> for Lanes<L> {
            #[inline(always)]
            fn lanes(self) -> Lanes<L> { self }
        }
        impl<const L: usize> Lane<L> for f64 {
            #[inline(always)]
            fn lanes(self) -> Lanes<L> { Lanes([self; L]) }
        }
        /// [`super::mul_add`] of each lane: `a · b + c` rounded once.
        #[inline(always)]
        fn mul_add<const L: usize>(a: impl Lane<L>, b: impl Lane<L>, c: impl Lane<L>) -> Lanes<L> {
            let (a, b, c) = (a.lanes(), b.lanes(), c.lanes());
            Lanes(core::array::from_fn(|i| super::mul_add(a.0[i], b.0[i], c.0[i])))
        }
    }
}

/// One scheduled function: the body generic over the lane count, and the
/// public four-lane function.
fn function(schedule: &Schedule, fma: bool, texts: &mut Texts) -> Result<TokenStream, syn::Error> {
    let traced = schedule.traced;
    let f = traced.function;
    let r = ExprRenderer::new(&traced.graph, Precision::F64, f.args(), &schedule.names).fused(fma);
    // An output is a bound or inlined `Lanes` expression, or a constant (every lane the same).
    let out: Vec<String> = traced
        .outputs
        .iter()
        .map(|o| match traced.graph.node(*o) {
            Node::Const(bits) => format!("[{}; L]", Precision::F64.literal_text(f64::from_bits(bits))),
            _ => format!("({}).0", r.expr(*o)),
        })
        .collect();
    // Batch functions return one array (the table marks only those).
    let [shape] = traced.shape.parts()[..] else { return Ok(TokenStream::new()) };
    let args: Vec<Ident> = r.args.iter().map(|a| format_ident!("{a}")).collect();
    let lanes = args.iter().map(|a| quote!(let #a = a_lanes(#a);));
    let mut lines = texts.body();
    lines.tokens(quote!(#(#lanes)*));
    for step in &schedule.steps {
        lines.statement(&r.step(*step))?;
    }
    let ret = array_nest(shape, &out);
    lines.tail(&ret, || ret.tokens())?;
    let lines = lines.finish();
    let (ret_l, ret_4) = (array_type(shape, &quote!([f64; L])), array_type(shape, &quote!([f64; 4])));
    // The four-lane output from the halves `a` and `b`, element by element, row-major.
    let joined: Vec<String> = (0..shape.len())
        .map(|k| {
            let index = match shape {
                Shape::Scalar => String::new(),
                Shape::Vector(_) => format!("[{k}]"),
                Shape::Matrix(_, cols) => format!("[{}][{}]", k / cols, k % cols),
                Shape::Stack(_, rows, cols) => {
                    let each = rows * cols;
                    format!("[{}][{}][{}]", k / each, (k % each) / cols, k % cols)
                }
            };
            format!("join(a{index}, b{index})")
        })
        .collect();
    let joined = array_nest(shape, &joined).tokens()?;
    let args = &args;
    // Each argument's length: N, or NQ and NV on a floating base.
    let lens: Vec<Literal> = traced.arg_lens.iter().map(|n| Literal::usize_unsuffixed(*n)).collect();
    let params_l = args.iter().zip(&lens).map(|(a, n)| quote!(#a: &[[f64; L]; #n]));
    let params_4 = args.iter().zip(&lens).map(|(a, n)| quote!(#a: &[[f64; 4]; #n]));
    let name = format_ident!("{}", f.name());
    let body = format_ident!("{}_lanes", f.name());
    let allows = function_allows();
    let doc = format!(
        " [`super::{}`] of four states at once: every joint vector is `[joint][lane]`, every output has the lane innermost.",
        f.name()
    );
    Ok(quote! {
        #[inline(never)]
        #allows
        #[allow(clippy::double_parens, unused_parens)]
        fn #body<const L: usize>(#(#params_l),*) -> #ret_l {
            #lines
        }
        #[doc = #doc]
        #[must_use]
        #[inline]
        pub fn #name(#(#params_4),*) -> #ret_4 {
            #[cfg(target_feature = "avx")]
            {
                #body::<4>(#(#args),*)
            }
            #[cfg(not(target_feature = "avx"))]
            {
                let (a, b) = (#body::<2>(#(&low(#args)),*), #body::<2>(#(&high(#args)),*));
                #joined
            }
        }
    })
}

/// `pub mod x4` for the schedules whose function is marked `batch`, or
/// nothing if there are none.
pub fn module(
    schedules: &[Schedule],
    math: &MathBackend,
    fma: bool,
    texts: &mut Texts,
) -> Result<TokenStream, syn::Error> {
    let batch: Vec<&Schedule> = schedules.iter().filter(|s| s.traced.function.batch()).collect();
    if batch.is_empty() {
        return Ok(TokenStream::new());
    }
    let sin_cos = batch.iter().any(|s| s.needs.sin_cos);
    let sign = batch.iter().any(|s| s.needs.sign);
    let mut ty = lanes_type(sin_cos, sign, math);
    if fma {
        ty.extend(lanes_mul_add());
    }
    let functions = batch.iter().map(|s| function(s, fma, texts)).collect::<Result<Vec<_>, _>>()?;
    Ok(quote! {
        /// The batch functions: four states at once, for sampling-based MPC,
        /// trajectory checks and data generation. Each lane equals the
        /// scalar function bit for bit.
        #[allow(dead_code)]
        pub mod x4 {
            #ty
            #(#functions)*
        }
    })
}
