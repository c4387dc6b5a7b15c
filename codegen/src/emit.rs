//! Stages 3 and 4 of the pipeline: schedule the live nodes of a traced
//! function (dead-code elimination, children before parents, single-use
//! nodes inlined into their one user, `sin` and `cos` of one argument
//! paired into one `sin_cos`) and emit them as a flat, branch-free Rust
//! function with `quote!`.

use crate::sym::{Graph, Id, Node};
use crate::trace::{Shape, Traced};
use proc_macro2::{Ident, Literal, TokenStream};
use quote::{format_ident, quote};

/// The floating-point type of a generated module.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Precision {
    /// `f64`.
    F64,
    /// `f32`, for single-precision FPUs.
    F32,
}

impl Precision {
    fn ty(self) -> TokenStream {
        match self {
            Precision::F64 => quote!(f64),
            Precision::F32 => quote!(f32),
        }
    }

    /// A literal that round-trips: the shortest decimal that reads back
    /// as the same `f64` (or the same `f32` after rounding).
    pub fn literal_tokens(self, v: f64) -> TokenStream {
        let ty = self.ty();
        let (finite, negative) = match self {
            Precision::F64 => (v.is_finite(), v.is_sign_negative()),
            Precision::F32 => ((v as f32).is_finite(), (v as f32).is_sign_negative()),
        };
        if !finite {
            return if v.is_nan() {
                quote!(<#ty>::NAN)
            } else if negative {
                quote!(<#ty>::NEG_INFINITY)
            } else {
                quote!(<#ty>::INFINITY)
            };
        }
        let lit = match self {
            Precision::F64 => Literal::f64_unsuffixed(v.abs()),
            Precision::F32 => Literal::f32_unsuffixed((v as f32).abs()),
        };
        if negative && v != 0.0 {
            quote!(-#lit)
        } else {
            quote!(#lit)
        }
    }
}

/// How generated code computes `sin` and `cos`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum MathBackend {
    /// `std`'s methods when the including crate's feature of this name is
    /// on, `libm` otherwise (for `no_std` targets). The crate must depend
    /// on `libm`.
    StdFeature(String),
    /// Always `std`'s methods.
    Std,
    /// Always `libm` (the crate must depend on `libm`).
    Libm,
}

/// Precedence of an emitted expression, for minimal parentheses.
#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Prec {
    Sum = 1,
    Product = 2,
    Unary = 3,
    Atom = 4,
}

struct Scheduler<'a> {
    graph: &'a Graph,
    prec: Precision,
    arg_names: Vec<Ident>,
    /// Name of each node that is bound by a `let` (or a `sin_cos` pair).
    names: Vec<Option<Ident>>,
}

impl Scheduler<'_> {
    /// The expression computing `id`, and its precedence.
    fn expr(&self, id: Id) -> (TokenStream, Prec) {
        if let Some(name) = &self.names[id.0 as usize] {
            return (quote!(#name), Prec::Atom);
        }
        let paren = |(t, p): (TokenStream, Prec), min: Prec| if p < min { quote!((#t)) } else { t };
        let bin = |a: Id, b: Id, op: TokenStream, p: Prec| {
            let l = paren(self.expr(a), p);
            // The right operand keeps its own grouping at equal precedence:
            // floating-point `a − (b − c)` and `a + (b + c)` are not `a − b − c`.
            let r = match self.expr(b) {
                (t, q) if q <= p => quote!((#t)),
                (t, _) => t,
            };
            (quote!(#l #op #r), p)
        };
        match self.graph.node(id) {
            Node::Const(bits) => {
                let v = f64::from_bits(bits);
                let p = if v.is_sign_negative() && v != 0.0 { Prec::Unary } else { Prec::Atom };
                (self.prec.literal_tokens(v), p)
            }
            Node::Input { arg, index } => {
                let a = &self.arg_names[arg as usize];
                let i = Literal::usize_unsuffixed(index as usize);
                (quote!(#a[#i]), Prec::Atom)
            }
            Node::Add(a, b) => bin(a, b, quote!(+), Prec::Sum),
            Node::Sub(a, b) => bin(a, b, quote!(-), Prec::Sum),
            Node::Mul(a, b) => bin(a, b, quote!(*), Prec::Product),
            Node::Div(a, b) => bin(a, b, quote!(/), Prec::Product),
            Node::Neg(a) => {
                let t = match self.expr(a) {
                    (t, Prec::Atom) => t,
                    (t, _) => quote!((#t)),
                };
                (quote!(-#t), Prec::Unary)
            }
            // Bound by their `sin_cos` let; reached only for a lone sin/cos.
            Node::Sin(a) => {
                let t = self.expr(a).0;
                (quote!(sin_cos(#t).0), Prec::Atom)
            }
            Node::Cos(a) => {
                let t = self.expr(a).0;
                (quote!(sin_cos(#t).1), Prec::Atom)
            }
        }
    }
}

/// What a generated function needs from the module around it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Needs {
    /// Calls `sin_cos`.
    pub sin_cos: bool,
}

/// Emits one traced function as a `pub fn`.
pub fn function(traced: &Traced, prec: Precision) -> (TokenStream, Needs) {
    let graph = &traced.graph;
    let nodes = graph.nodes();
    let live = graph.live(&traced.outputs);
    let mut uses = vec![0usize; nodes.len()];
    for (i, node) in nodes.iter().enumerate() {
        if live[i] {
            for c in node.children() {
                uses[c.0 as usize] += 1;
            }
        }
    }
    for o in &traced.outputs {
        uses[o.0 as usize] += 1;
    }
    let mut s = Scheduler {
        graph,
        prec,
        arg_names: traced.function.args().iter().map(|a| format_ident!("{}", a)).collect(),
        names: vec![None; nodes.len()],
    };
    let mut needs = Needs::default();
    let mut stmts = Vec::new();
    let mut counter = 0usize;
    let mut trig_pairs: Vec<(Id, Option<Id>, Option<Id>)> = Vec::new();
    for (i, node) in nodes.iter().enumerate() {
        if let (true, Node::Sin(a) | Node::Cos(a)) = (live[i], node) {
            let slot = match trig_pairs.iter().position(|(arg, _, _)| arg == a) {
                Some(k) => k,
                None => {
                    trig_pairs.push((*a, None, None));
                    trig_pairs.len() - 1
                }
            };
            if matches!(node, Node::Sin(_)) {
                trig_pairs[slot].1 = Some(Id(i as u32));
            } else {
                trig_pairs[slot].2 = Some(Id(i as u32));
            }
        }
    }
    for (i, node) in nodes.iter().enumerate() {
        let bind = live[i]
            && match node {
                Node::Const(_) | Node::Input { .. } => false,
                Node::Sin(_) | Node::Cos(_) => true,
                _ => uses[i] > 1,
            };
        if !bind || s.names[i].is_some() {
            continue;
        }
        if let Node::Sin(a) | Node::Cos(a) = node {
            needs.sin_cos = true;
            let (_, sin, cos) = trig_pairs.iter().find(|(arg, _, _)| arg == a).copied().unwrap_or((*a, None, None));
            let arg = s.expr(*a).0;
            // sin/cos of joint variable q[i] are s{i+1}, c{i+1}, as in the paper.
            let (sn, cn) = match graph.node(*a) {
                Node::Input { arg: 0, index } => (format_ident!("s{}", index + 1), format_ident!("c{}", index + 1)),
                _ => {
                    counter += 1;
                    (format_ident!("sa{}", counter - 1), format_ident!("ca{}", counter - 1))
                }
            };
            let (sp, cp) = (
                if sin.is_some() { quote!(#sn) } else { quote!(_) },
                if cos.is_some() { quote!(#cn) } else { quote!(_) },
            );
            stmts.push(quote!(let (#sp, #cp) = sin_cos(#arg);));
            if let Some(sid) = sin {
                s.names[sid.0 as usize] = Some(sn);
            }
            if let Some(cid) = cos {
                s.names[cid.0 as usize] = Some(cn);
            }
            continue;
        }
        let (e, _) = s.expr(Id(i as u32));
        let name = format_ident!("x{}", counter);
        counter += 1;
        stmts.push(quote!(let #name = #e;));
        s.names[i] = Some(name);
    }
    let out: Vec<TokenStream> = traced.outputs.iter().map(|o| s.expr(*o).0).collect();
    let ty = prec.ty();
    let n = Literal::usize_unsuffixed(traced.dof);
    let (ret_ty, ret) = match traced.shape {
        Shape::Vector(len) => {
            let len = Literal::usize_unsuffixed(len);
            (quote!([#ty; #len]), quote!([#(#out),*]))
        }
        Shape::Matrix(rows, cols) => {
            let rows_tokens: Vec<TokenStream> = out.chunks(cols.max(1)).map(|row| quote!([#(#row),*])).collect();
            let (r, c) = (Literal::usize_unsuffixed(rows), Literal::usize_unsuffixed(cols));
            (quote!([[#ty; #c]; #r]), quote!([#(#rows_tokens),*]))
        }
    };
    let params = s.arg_names.iter().map(|a| quote!(#a: &[#ty; #n]));
    let name = format_ident!("{}", traced.function.name());
    let ops = traced.op_count();
    let doc = format!(" {}", traced.function.doc());
    let cost = format!(" Cost: {ops} (kanegen op count, after simplification and sharing).");
    let tokens = quote! {
        #[doc = #doc]
        #[doc = ""]
        #[doc = #cost]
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
            unused_variables
        )]
        pub fn #name(#(#params),*) -> #ret_ty {
            #(#stmts)*
            #ret
        }
    };
    (tokens, needs)
}

/// The private `sin_cos` helper a module's functions call.
pub fn helpers(needs: Needs, prec: Precision, math: &MathBackend) -> TokenStream {
    let ty = prec.ty();
    let libm_sc = match prec {
        Precision::F64 => quote!(::libm::sincos),
        Precision::F32 => quote!(::libm::sincosf),
    };
    let body = |std: TokenStream, libm: TokenStream| match math {
        MathBackend::Std => std,
        MathBackend::Libm => libm,
        MathBackend::StdFeature(feature) => quote! {
            #[cfg(feature = #feature)]
            { #std }
            #[cfg(not(feature = #feature))]
            { #libm }
        },
    };
    let mut out = TokenStream::new();
    if needs.sin_cos {
        let b = body(quote!(x.sin_cos()), quote!(#libm_sc(x)));
        out.extend(quote! {
            /// `(sin x, cos x)`, computed together.
            #[inline(always)]
            fn sin_cos(x: #ty) -> (#ty, #ty) { #b }
        });
    }
    out
}

/// A module's functions and helpers for one precision.
pub fn module_items(traced: &[Traced], prec: Precision, math: &MathBackend) -> TokenStream {
    let mut needs = Needs::default();
    let mut items = TokenStream::new();
    for t in traced {
        let (f, n) = function(t, prec);
        needs.sin_cos |= n.sin_cos;
        items.extend(f);
    }
    let mut out = helpers(needs, prec, math);
    out.extend(items);
    out
}

/// Formats tokens as a Rust file with `prettyplease`.
pub fn format(tokens: TokenStream) -> Result<String, syn::Error> {
    let file: syn::File = syn::parse2(tokens)?;
    Ok(prettyplease::unparse(&file))
}
