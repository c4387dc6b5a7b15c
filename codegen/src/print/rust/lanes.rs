//! The batch modules: the functions marked `batch` in the table for as
//! many states at once as one AVX register holds, from the same schedules
//! as the scalar functions: `pub mod x4` (four `f64` states) beside the
//! `f64` functions, and `pub mod x8` (eight `f32` states) inside `pub mod
//! f32`.
//!
//! Each joint vector is `[[T; LANES]; N]`, indexed `[joint][lane]`, and
//! each output keeps its shape with the lane innermost. The body is the
//! scalar body, printed once as a function generic over the lane count
//! `L`, over a private `Lanes<L>` type (`[T; L]` with lane-wise `+ − × ÷`,
//! also against `T` constants) whose arrays LLVM vectorises. With AVX (one
//! 256-bit register holds four `f64` or eight `f32`) the public function
//! runs it on all the lanes; without (SSE2: 128-bit registers, 16 of them,
//! where the whole batch spills), on two halves, which measured faster for
//! `x4`. Every lane runs the scalar function's operations in the scalar
//! function's order, so each lane equals the scalar result (of the same
//! precision) bit for bit.

use super::math::poly_reduce;
use super::{array_nest, array_type, function_allows, ExprRenderer, MathBackend, Precision, Texts};
use crate::schedule::Schedule;
use crate::sym::Node;
use crate::trace::Shape;
use proc_macro2::{Ident, Literal, TokenStream};
use quote::{format_ident, quote};

/// The number of states a batch function of `prec` evaluates at once: one
/// AVX register's worth, two SSE registers (4 `f64`, 8 `f32`).
fn lanes(prec: Precision) -> usize {
    2 * prec.sse_lanes()
}

/// A lane count in words, for the docs.
fn words(n: usize) -> String {
    match n {
        4 => "four".into(),
        8 => "eight".into(),
        _ => n.to_string(),
    }
}

/// The batch module's name: `x4`, `x8`.
fn module_name(prec: Precision) -> String {
    format!("x{}", lanes(prec))
}

/// The `Lanes<L>` type, its arithmetic, the lane-wise `sin_cos`, and the
/// helpers that split a batch into two halves (one SSE register each) and
/// join them again.
fn lanes_type(prec: Precision, sin_cos: bool, sign: bool, math: &MathBackend) -> TokenStream {
    let t = format_ident!("{}", prec.name());
    let (all, half) = (lanes(prec), prec.sse_lanes());
    let all_lit = Literal::usize_unsuffixed(all);
    let half_lit = Literal::usize_unsuffixed(half);
    let op = |tr: TokenStream, method: TokenStream, sym: TokenStream| {
        quote! {
            impl<const L: usize> core::ops::#tr for Lanes<L> {
                type Output = Lanes<L>;
                #[inline(always)]
                fn #method(self, b: Lanes<L>) -> Lanes<L> { Lanes(core::array::from_fn(|i| self.0[i] #sym b.0[i])) }
            }
            impl<const L: usize> core::ops::#tr<#t> for Lanes<L> {
                type Output = Lanes<L>;
                #[inline(always)]
                fn #method(self, b: #t) -> Lanes<L> { Lanes(self.0.map(|a| a #sym b)) }
            }
            impl<const L: usize> core::ops::#tr<Lanes<L>> for #t {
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
            let reduce = poly_reduce(prec);
            quote! {
                /// [`super::sin_cos`] of each lane: its reduction and polynomial over the lanes.
                #[inline(always)]
                #[allow(clippy::excessive_precision, clippy::unreadable_literal, clippy::approx_constant)]
                fn sin_cos<const L: usize>(x: Lanes<L>) -> (Lanes<L>, Lanes<L>) {
                    #reduce
                    let sc: [(#t, #t); L] = core::array::from_fn(|i| super::sin_cos_quadrant(t.0[i], s.0[i], c.0[i]));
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
    let doc = format!(" `L` `{}` lanes with lane-wise arithmetic.", prec.name());
    let (lo, hi): (Vec<Literal>, Vec<Literal>) =
        ((0..half).map(Literal::usize_unsuffixed).collect(), (half..all).map(Literal::usize_unsuffixed).collect());
    let span = |from: usize, to: usize| {
        if to == from + 1 {
            format!("{from} and {to}")
        } else {
            format!("{from} to {to}")
        }
    };
    let low_doc = format!(" Lanes {} of a joint vector.", span(0, half - 1));
    let high_doc = format!(" Lanes {} of a joint vector.", span(half, all - 1));
    let join_doc = if half == 2 {
        " Lanes 0, 1 of `low` and 2, 3 of `high` as four lanes.".to_string()
    } else {
        format!(" Lanes {} of `low` and {} of `high` as {} lanes.", span(0, half - 1), span(half, all - 1), words(all))
    };
    quote! {
        #[doc = #doc]
        #[derive(Clone, Copy)]
        struct Lanes<const L: usize>([#t; L]);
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
        fn a_lanes<const L: usize, const N: usize>(x: &[[#t; L]; N]) -> [Lanes<L>; N] {
            (*x).map(Lanes)
        }
        #[doc = #low_doc]
        #[inline(always)]
        fn low<const N: usize>(x: &[[#t; #all_lit]; N]) -> [[#t; #half_lit]; N] {
            x.map(|l| [#(l[#lo]),*])
        }
        #[doc = #high_doc]
        #[inline(always)]
        fn high<const N: usize>(x: &[[#t; #all_lit]; N]) -> [[#t; #half_lit]; N] {
            x.map(|l| [#(l[#hi]),*])
        }
        #[doc = #join_doc]
        #[inline(always)]
        fn join(low: [#t; #half_lit], high: [#t; #half_lit]) -> [#t; #all_lit] {
            [#(low[#lo]),*, #(high[#lo]),*]
        }
    }
}

/// `mul_add` over lanes: the scalar [`super::mul_add`] of each lane, for
/// any mix of lanes and constants of the precision.
fn lanes_mul_add(prec: Precision) -> TokenStream {
    let t = format_ident!("{}", prec.name());
    let doc = format!(" A [`Lanes`] or an `{t}` constant (the same in every lane).");
    quote! {
        #[doc = #doc]
        trait Lane<const L: usize>: Copy {
            /// The value in each lane.
            fn lanes(self) -> Lanes<L>;
        }
        impl<const L: usize> Lane<L> for Lanes<L> {
            #[inline(always)]
            fn lanes(self) -> Lanes<L> { self }
        }
        impl<const L: usize> Lane<L> for #t {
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
/// public function of [`lanes`] states.
fn function(schedule: &Schedule, prec: Precision, fma: bool, texts: &mut Texts) -> Result<TokenStream, syn::Error> {
    let traced = schedule.traced;
    let f = traced.function;
    let t = format_ident!("{}", prec.name());
    let (all, half) = (Literal::usize_unsuffixed(lanes(prec)), Literal::usize_unsuffixed(prec.sse_lanes()));
    let r = ExprRenderer::new(&traced.graph, prec, f.args(), &schedule.names).fused(fma);
    // An output is a bound or inlined `Lanes` expression, or a constant (every lane the same).
    let out: Vec<String> = traced
        .outputs
        .iter()
        .map(|o| match traced.graph.node(*o) {
            Node::Const(bits) => format!("[{}; L]", prec.literal_text(f64::from_bits(bits))),
            _ => format!("({}).0", r.expr(*o)),
        })
        .collect();
    // Batch functions return one array (the table marks only those).
    let [shape] = traced.shape.parts()[..] else { return Ok(TokenStream::new()) };
    let args: Vec<Ident> = r.args.iter().map(|a| format_ident!("{a}")).collect();
    let bind = args.iter().map(|a| quote!(let #a = a_lanes(#a);));
    let mut lines = texts.body();
    lines.tokens(quote!(#(#bind)*));
    for step in &schedule.steps {
        lines.statement(&r.step(*step))?;
    }
    let ret = array_nest(shape, &out);
    lines.tail(&ret, || ret.tokens())?;
    let lines = lines.finish();
    let (ret_l, ret_all) = (array_type(shape, &quote!([#t; L])), array_type(shape, &quote!([#t; #all])));
    // The whole batch's output from the halves `a` and `b`, element by element, row-major.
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
    let params_l = args.iter().zip(&lens).map(|(a, n)| quote!(#a: &[[#t; L]; #n]));
    let params_all = args.iter().zip(&lens).map(|(a, n)| quote!(#a: &[[#t; #all]; #n]));
    let name = format_ident!("{}", f.name());
    let body = format_ident!("{}_lanes", f.name());
    let allows = function_allows();
    let doc = format!(
        " [`super::{}`] of {} states at once: every joint vector is `[joint][lane]`, every output has the lane innermost.",
        f.name(),
        words(lanes(prec))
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
        pub fn #name(#(#params_all),*) -> #ret_all {
            #[cfg(target_feature = "avx")]
            {
                #body::<#all>(#(#args),*)
            }
            #[cfg(not(target_feature = "avx"))]
            {
                let (a, b) = (#body::<#half>(#(&low(#args)),*), #body::<#half>(#(&high(#args)),*));
                #joined
            }
        }
    })
}

/// The batch module of `prec` (`pub mod x4` of `f64`, `pub mod x8` of
/// `f32`, to be printed where that precision's scalar functions are) for
/// the schedules whose function is marked `batch`, or nothing if there are
/// none.
pub fn module(
    schedules: &[Schedule],
    prec: Precision,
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
    let mut ty = lanes_type(prec, sin_cos, sign, math);
    if fma {
        ty.extend(lanes_mul_add(prec));
    }
    let functions = batch.iter().map(|s| function(s, prec, fma, texts)).collect::<Result<Vec<_>, _>>()?;
    let name = format_ident!("{}", module_name(prec));
    let docs = match prec {
        Precision::F64 => [
            " The batch functions: four states at once, for sampling-based MPC,",
            " trajectory checks and data generation. Each lane equals the",
            " scalar function bit for bit.",
        ],
        Precision::F32 => [
            " The batch functions in single precision: eight states at once (one",
            " AVX register), for sampling-based MPC and data generation. Each lane",
            " equals the scalar `f32` function bit for bit.",
        ],
    };
    Ok(quote! {
        #(#[doc = #docs])*
        #[allow(dead_code)]
        pub mod #name {
            #ty
            #(#functions)*
        }
    })
}
