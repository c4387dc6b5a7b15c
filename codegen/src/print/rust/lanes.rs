//! `pub mod x4`: the functions marked `batch` in the table, for four
//! states at once, from the same schedules as the scalar functions.
//!
//! Each joint vector is `[[f64; 4]; N]`, indexed `[joint][lane]`, and each
//! output keeps its shape with the lane innermost. The body is the scalar
//! body, printed over a private `Lanes` type (`[f64; 4]` with lane-wise
//! `+ − × ÷`, also against `f64` constants), whose arrays LLVM
//! vectorises. Every lane runs the scalar function's operations in the
//! scalar function's order, so each lane equals the scalar result bit for
//! bit.

use super::{array_expr, array_type, ExprRenderer, Precision};
use crate::schedule::Schedule;
use crate::sym::Node;
use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

/// The number of states a batch function evaluates at once.
pub const LANES: usize = 4;

/// The `Lanes` type, its arithmetic and the lane-wise `sin_cos`.
fn lanes_type(sin_cos: bool) -> TokenStream {
    let idx: Vec<Literal> = (0..LANES).map(Literal::usize_unsuffixed).collect();
    let op = |tr: TokenStream, method: TokenStream, sym: TokenStream| {
        quote! {
            impl core::ops::#tr for Lanes {
                type Output = Lanes;
                #[inline(always)]
                fn #method(self, b: Lanes) -> Lanes { Lanes([#(self.0[#idx] #sym b.0[#idx]),*]) }
            }
            impl core::ops::#tr<f64> for Lanes {
                type Output = Lanes;
                #[inline(always)]
                fn #method(self, b: f64) -> Lanes { Lanes([#(self.0[#idx] #sym b),*]) }
            }
            impl core::ops::#tr<Lanes> for f64 {
                type Output = Lanes;
                #[inline(always)]
                fn #method(self, b: Lanes) -> Lanes { Lanes([#(self #sym b.0[#idx]),*]) }
            }
        }
    };
    let add = op(quote!(Add), quote!(add), quote!(+));
    let sub = op(quote!(Sub), quote!(sub), quote!(-));
    let mul = op(quote!(Mul), quote!(mul), quote!(*));
    let div = op(quote!(Div), quote!(div), quote!(/));
    let trig = sin_cos.then(|| {
        let pairs: Vec<_> = (0..LANES).map(|i| (format_ident!("s{}", i), format_ident!("c{}", i))).collect();
        let (s, c): (Vec<_>, Vec<_>) = pairs.into_iter().unzip();
        quote! {
            /// The scalar [`super::sin_cos`] of each lane.
            #[inline(always)]
            fn sin_cos(x: Lanes) -> (Lanes, Lanes) {
                #(let (#s, #c) = super::sin_cos(x.0[#idx]);)*
                (Lanes([#(#s),*]), Lanes([#(#c),*]))
            }
        }
    });
    quote! {
        /// Four `f64` lanes with lane-wise arithmetic.
        #[derive(Clone, Copy)]
        struct Lanes([f64; 4]);
        #add
        #sub
        #mul
        #div
        impl core::ops::Neg for Lanes {
            type Output = Lanes;
            #[inline(always)]
            fn neg(self) -> Lanes { Lanes([#(-self.0[#idx]),*]) }
        }
        #trig
    }
}

/// One scheduled function over four lanes.
fn function(schedule: &Schedule) -> TokenStream {
    let traced = schedule.traced;
    let f = traced.function;
    let r = ExprRenderer::new(&traced.graph, Precision::F64, f.args(), &schedule.names);
    let stmts = schedule.steps.iter().map(|s| r.step(*s));
    // An output is a bound or inlined `Lanes` expression, or a constant (every lane the same).
    let out: Vec<TokenStream> = traced
        .outputs
        .iter()
        .map(|o| match traced.graph.node(*o) {
            Node::Const(bits) => {
                let c = Precision::F64.literal_tokens(f64::from_bits(bits));
                quote!([#c; 4])
            }
            _ => {
                let e = r.expr(*o).0;
                quote!((#e).0)
            }
        })
        .collect();
    let n = Literal::usize_unsuffixed(traced.dof);
    let lane = quote!([f64; 4]);
    let mut rest = out.as_slice();
    let parts: Vec<TokenStream> = traced
        .shape
        .parts()
        .iter()
        .map(|shape| {
            let (part, tail) = rest.split_at(shape.len());
            rest = tail;
            array_expr(*shape, part)
        })
        .collect();
    let types: Vec<TokenStream> = traced.shape.parts().iter().map(|s| array_type(*s, &lane)).collect();
    let (ret_ty, ret) = match types.len() {
        1 => (quote!(#(#types)*), quote!(#(#parts)*)),
        _ => (quote!((#(#types),*)), quote!((#(#parts),*))),
    };
    let params = r.args.iter().map(|a| quote!(#a: &[[f64; 4]; #n]));
    let lanes = r.args.iter().map(|a| quote!(let #a = a_lanes(#a);));
    let name = format_ident!("{}", f.name());
    let doc = format!(" [`super::{}`] of four states at once: every joint vector is `[joint][lane]`, every output has the lane innermost.", f.name());
    quote! {
        #[doc = #doc]
        #[must_use]
        #[inline]
        #[allow(
            clippy::approx_constant,
            clippy::excessive_precision,
            clippy::unreadable_literal,
            clippy::too_many_lines,
            clippy::many_single_char_names,
            clippy::neg_multiply,
            clippy::suboptimal_flops,
            clippy::double_parens,
            unused_parens,
            unused_variables,
            dead_code
        )]
        pub fn #name(#(#params),*) -> #ret_ty {
            #(#lanes)*
            #(#stmts)*
            #ret
        }
    }
}

/// `pub mod x4` for the schedules whose function is marked `batch`, or
/// nothing if there are none.
pub fn module(schedules: &[Schedule]) -> TokenStream {
    let batch: Vec<&Schedule> = schedules.iter().filter(|s| s.traced.function.batch()).collect();
    if batch.is_empty() {
        return TokenStream::new();
    }
    let sin_cos = batch.iter().any(|s| s.needs.sin_cos);
    let ty = lanes_type(sin_cos);
    let functions = batch.iter().map(|s| function(s));
    quote! {
        /// The batch functions: four states at once, for sampling-based MPC,
        /// trajectory checks and data generation. Each lane equals the
        /// scalar function bit for bit.
        #[allow(dead_code)]
        pub mod x4 {
            #ty
            /// A joint vector's lanes as [`Lanes`].
            #[inline(always)]
            fn a_lanes<const N: usize>(x: &[[f64; 4]; N]) -> [Lanes; N] {
                (*x).map(Lanes)
            }
            #(#functions)*
        }
    }
}
