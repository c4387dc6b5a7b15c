//! Stage 4 for Rust: print each [`Schedule`] as a flat, branch-free
//! `pub fn` with `quote!` (bindings as `let`, the outputs as an array
//! literal), add the private helpers the functions call, lay out the module
//! (`pub mod f32`, an optional wrapping module, the `@generated` header),
//! and stage 5: [`format`](fn@format) the tokens with `prettyplease`.
//!
//! Expressions get the fewest parentheses that keep their meaning *and*
//! their floating-point evaluation order: `a − (b − c)` and `a + (b + c)`
//! keep theirs, since IEEE 754 sums are not associative.

use super::{ModelConstants, Prec, Precision};
use crate::schedule::{Name, Needs, Schedule, SinCos, Step};
use crate::sym::{Graph, Id, Node, OpCount};
use crate::trace::{Function, Returns, Shape};
use proc_macro2::{Ident, Literal, TokenStream};
use quote::{format_ident, quote};

mod floating;
mod ik;
pub mod lanes;
mod math;
pub use math::{helpers, MathBackend};

/// [`Precision`] in Rust's words.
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

/// Renders nodes as Rust expressions: a bound node by its name, any other
/// node inlined.
struct ExprRenderer<'a> {
    graph: &'a Graph,
    prec: Precision,
    args: Vec<Ident>,
    names: Vec<Option<Ident>>,
}

impl<'a> ExprRenderer<'a> {
    fn new(graph: &'a Graph, prec: Precision, args: &[&str], names: &[Option<Name>]) -> Self {
        let args = args.iter().map(|a| format_ident!("{}", a)).collect();
        let names = names.iter().map(|n| n.map(|n| format_ident!("{}", n.to_string()))).collect();
        ExprRenderer { graph, prec, args, names }
    }

    /// The name bound to `id`.
    fn name(&self, id: Id) -> Option<&Ident> {
        self.names[id.0 as usize].as_ref()
    }

    /// The expression computing `id` (its name, if bound), and its precedence.
    fn expr(&self, id: Id) -> (TokenStream, Prec) {
        match self.name(id) {
            Some(name) => (quote!(#name), Prec::Atom),
            None => self.definition(id),
        }
    }

    /// The expression computing `id` from its children, and its precedence.
    fn definition(&self, id: Id) -> (TokenStream, Prec) {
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
                let a = &self.args[arg as usize];
                if crate::trace::is_scalar_arg(&a.to_string()) {
                    return (quote!(#a), Prec::Atom);
                }
                if a == "pose" {
                    let (r, c) =
                        (Literal::usize_unsuffixed(index as usize / 4), Literal::usize_unsuffixed(index as usize % 4));
                    return (quote!(#a[#r][#c]), Prec::Atom);
                }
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
            Node::Sign(a) => {
                let t = self.expr(a).0;
                (quote!(sign(#t)), Prec::Atom)
            }
            Node::Atan2(y, x) => {
                let (y, x) = (self.expr(y).0, self.expr(x).0);
                (quote!(atan2(#y, #x)), Prec::Atom)
            }
            Node::Sqrt(a) => {
                let t = self.expr(a).0;
                (quote!(sqrt(#t)), Prec::Atom)
            }
        }
    }

    /// The name bound to a `sin`/`cos` node, or `_` if it is unused.
    fn bound(&self, id: Option<Id>) -> TokenStream {
        match id.and_then(|id| self.name(id)) {
            Some(name) => quote!(#name),
            None => quote!(_),
        }
    }

    /// `let ([s1, s2, s3, _], [c1, c2, c3, _]) = sin_cos_all([q[0], q[1], q[2], 0.0]);`:
    /// one call of [`Schedule::angle_calls`], a `None` as a zero angle.
    fn angles(&self, call: &[Option<SinCos>]) -> TokenStream {
        let (mut args, mut sins, mut coss) = (Vec::new(), Vec::new(), Vec::new());
        for angle in call {
            match angle {
                Some(a) => {
                    args.push(self.expr(a.arg).0);
                    sins.push(self.bound(a.sin));
                    coss.push(self.bound(a.cos));
                }
                None => {
                    args.push(self.prec.literal_tokens(0.0));
                    sins.push(quote!(_));
                    coss.push(quote!(_));
                }
            }
        }
        quote!(let ([#(#sins),*], [#(#coss),*]) = sin_cos_all([#(#args),*]);)
    }

    /// One binding: `let x3 = …;` or `let (s1, c1) = sin_cos(q[0]);`.
    fn step(&self, step: Step) -> TokenStream {
        match step {
            Step::Let(id) => {
                let name = self.name(id);
                let e = self.definition(id).0;
                quote!(let #name = #e;)
            }
            Step::SinCos(a) => {
                let arg = self.expr(a.arg).0;
                let (s, c) = (self.bound(a.sin), self.bound(a.cos));
                quote!(let (#s, #c) = sin_cos(#arg);)
            }
        }
    }
}

/// The lints a printed function body allows: its literals are exact
/// constants, its bindings are many and short-named, and its arithmetic
/// keeps the traced order (no `mul_add`, no `-x` for `-1 * x`).
fn function_allows() -> TokenStream {
    quote! {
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
    }
}

/// The doc line of a function with Coulomb friction (one that calls `sign`).
const SIGN_DOC: &str = " Joint friction `F_v q̇ + F_c sign(q̇)` is in it: `sign(0) = 0`, so at `q̇ = 0` exactly \
                        the Coulomb term is zero (see [`sign`]).";

/// Prints one scheduled function as a `pub fn`. With `batch_angles`, the
/// `sin_cos` of its joint variables are `sin_cos_all` calls of up to
/// [`ANGLES_PER_CALL`](crate::schedule::ANGLES_PER_CALL) (8) angles, padded with zero angles to whole SSE
/// registers: the polynomials then run two (`f64`) or four (`f32`) at a
/// time. In the UR10's `forward_kinematics` this took 451 instructions per
/// call to 386, in `mass_matrix` 667 to 603 and in `torques` 1,148 to 1,040
/// (`cargo bench --bench instructions`, baseline x86-64); unpadded, five
/// angles became a loop, and pairs of calls cost more than they saved.
pub fn function(schedule: &Schedule, prec: Precision, batch_angles: bool) -> TokenStream {
    let traced = schedule.traced;
    let f = traced.function;
    let r = ExprRenderer::new(&traced.graph, prec, f.args(), &schedule.names);
    let (before, calls, after) = schedule.batched(batch_angles, prec.sse_lanes());
    let before = before.iter().map(|s| r.step(*s));
    let batch = calls.iter().map(|call| r.angles(call));
    let after = after.iter().map(|s| r.step(*s));
    let stmts = before.chain(batch).chain(after);
    let out: Vec<TokenStream> = traced.outputs.iter().map(|o| r.expr(*o).0).collect();
    let ty = prec.ty();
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
    let (ret_ty, ret) = match &traced.shape {
        Returns::One(shape) => (array_type(*shape, &ty), quote!(#(#parts)*)),
        Returns::Tuple(shapes) => {
            let types = shapes.iter().map(|s| array_type(*s, &ty));
            (quote!((#(#types),*)), quote!((#(#parts),*)))
        }
        Returns::Struct { name, fields } => {
            let name = format_ident!("{}", name);
            let names = fields.iter().map(|(f, _)| format_ident!("{}", f));
            (quote!(#name), quote!(#name { #(#names: #parts),* }))
        }
    };
    let params = r.args.iter().zip(&traced.arg_lens).map(|(a, n)| {
        if a == "pose" {
            return quote!(#a: &[[#ty; 4]; 4]);
        }
        if crate::trace::is_scalar_arg(&a.to_string()) {
            return quote!(#a: #ty);
        }
        let n = Literal::usize_unsuffixed(*n);
        quote!(#a: &[#ty; #n])
    });
    let name = format_ident!("{}", f.printed_name());
    let doc = format!(" {}", f.doc());
    let cost = format!(" Cost: {} (kanegen op count, after simplification and sharing).", schedule.ops);
    let friction = schedule.needs.sign.then(|| quote!(#[doc = ""] #[doc = #SIGN_DOC]));
    // A tuple of arrays is the documented return type, not a type to name.
    let tuple_allow = matches!(traced.shape, Returns::Tuple(_)).then(|| quote!(#[allow(clippy::type_complexity)]));
    let allows = function_allows();
    quote! {
        #[doc = #doc]
        #[doc = ""]
        #[doc = #cost]
        #friction
        #[must_use]
        #[inline]
        #allows
        #[allow(dead_code)]
        #tuple_allow
        pub fn #name(#(#params),*) -> #ret_ty {
            #(#stmts)*
            #ret
        }
    }
}

/// The type of one output array: `[T; n]` or `[[T; cols]; rows]`.
fn array_type(shape: Shape, ty: &TokenStream) -> TokenStream {
    match shape {
        Shape::Vector(len) => {
            let len = Literal::usize_unsuffixed(len);
            quote!([#ty; #len])
        }
        Shape::Matrix(rows, cols) => {
            let (r, c) = (Literal::usize_unsuffixed(rows), Literal::usize_unsuffixed(cols));
            quote!([[#ty; #c]; #r])
        }
        Shape::Stack(count, rows, cols) => {
            let (k, r, c) =
                (Literal::usize_unsuffixed(count), Literal::usize_unsuffixed(rows), Literal::usize_unsuffixed(cols));
            quote!([[[#ty; #c]; #r]; #k])
        }
        Shape::Scalar => quote!(#ty),
    }
}

/// The array literal of one output, row-major.
fn array_expr(shape: Shape, out: &[TokenStream]) -> TokenStream {
    match shape {
        Shape::Vector(_) => quote!([#(#out),*]),
        Shape::Scalar => quote!(#(#out)*),
        Shape::Matrix(_, cols) => {
            let rows: Vec<TokenStream> = out.chunks(cols.max(1)).map(|row| quote!([#(#row),*])).collect();
            quote!([#(#rows),*])
        }
        Shape::Stack(_, rows, cols) => {
            let each = (rows * cols).max(1);
            let mats: Vec<TokenStream> = out.chunks(each).map(|m| array_expr(Shape::Matrix(rows, cols), m)).collect();
            quote!([#(#mats),*])
        }
    }
}

/// The definition of each struct the functions return, once per name.
fn structs(schedules: &[Schedule], prec: Precision) -> TokenStream {
    let ty = prec.ty();
    let mut seen: Vec<&str> = Vec::new();
    let mut out = TokenStream::new();
    for s in schedules {
        if let Returns::Struct { name, fields } = &s.traced.shape {
            if seen.contains(name) {
                debug_assert!(
                    schedules.iter().all(|o| match &o.traced.shape {
                        Returns::Struct { name: n, fields: f } => n != name || f == fields,
                        _ => true,
                    }),
                    "two functions return a struct `{name}` with different fields"
                );
                continue;
            }
            seen.push(name);
            let doc = format!(
                " What `{}` returns: each field as the function of that name returns it.",
                s.traced.function.name()
            );
            let ident = format_ident!("{}", name);
            let fields = fields.iter().map(|(f, shape)| {
                let (field, t) = (format_ident!("{}", f), array_type(*shape, &ty));
                let doc = format!(" As `{f}` returns it.");
                quote!(#[doc = #doc] pub #field: #t)
            });
            out.extend(quote! {
                #[doc = #doc]
                #[derive(Clone, Copy, Debug, PartialEq)]
                #[allow(dead_code)]
                pub struct #ident { #(#fields),* }
            });
        }
    }
    out
}

/// `DOF`, `JOINT_NAMES`, the limits and the inertial parameters as `pub const`s (in `f64`).
pub fn constants(model: &ModelConstants) -> TokenStream {
    let joints = &model.joints;
    let n = Literal::usize_unsuffixed(joints.len());
    let names = joints.iter().map(|j| j.name);
    let lit = |v: f64| Precision::F64.literal_tokens(v);
    let pos = joints.iter().map(|j| {
        let (lo, hi) = (lit(j.position[0]), lit(j.position[1]));
        quote!([#lo, #hi])
    });
    let vel = joints.iter().map(|j| lit(j.velocity));
    let tor = joints.iter().map(|j| lit(j.torque));
    let p = Literal::usize_unsuffixed(model.parameters.len());
    let params = model.parameters.iter().map(|v| lit(*v));
    let nb = Literal::usize_unsuffixed(model.base_parameters.len());
    let base = model.base_parameters.iter().map(|v| lit(*v));
    let base_names = &model.base_names;
    let frames = frame_constants(&model.frames);
    let sizes = model.floating_base.then(|| floating::sizes(joints.len(), &model.contacts, model.baumgarte_kd));
    quote! {
        /// Number of moving joints: the length of every joint vector.
        #[allow(dead_code)]
        pub const DOF: usize = #n;
        #sizes
        /// The joint names, in the order of every joint vector.
        #[allow(dead_code)]
        pub const JOINT_NAMES: [&str; #n] = [#(#names),*];
        /// Position limits `[lower, upper]` (rad; m for prismatic joints); infinite where none is given.
        #[allow(clippy::approx_constant, dead_code)]
        pub const POSITION_LIMITS: [[f64; 2]; #n] = [#(#pos),*];
        /// Velocity limits, max |q̇| (rad/s; m/s); infinite where none is given.
        #[allow(clippy::approx_constant, dead_code)]
        pub const VELOCITY_LIMITS: [f64; #n] = [#(#vel),*];
        /// Torque limits, max |τ| (N·m; N); infinite where none is given.
        #[allow(clippy::approx_constant, dead_code)]
        pub const TORQUE_LIMITS: [f64; #n] = [#(#tor),*];
        /// The standard inertial parameters, ten per body in joint order:
        /// `[m, m·cx, m·cy, m·cz, Ixx, Ixy, Ixz, Iyy, Iyz, Izz]` (kg, kg·m, kg·m²),
        /// the first moment and inertia about the origin of the link's frame
        /// (the frame the description gives its mass properties in), in its axes.
        #[allow(clippy::approx_constant, clippy::excessive_precision, clippy::unreadable_literal, dead_code)]
        pub const PARAMETERS: [f64; #p] = [#(#params),*];
        /// The number of base parameters: the rank of `regressor`.
        #[allow(dead_code)]
        pub const NUM_BASE_PARAMETERS: usize = #nb;
        /// The model's base parameters, `base_parameters_of(&PARAMETERS)`.
        #[allow(clippy::approx_constant, clippy::excessive_precision, clippy::unreadable_literal, dead_code)]
        pub const BASE_PARAMETERS: [f64; #nb] = [#(#base),*];
        /// The combination of standard parameters (`m2`, `mx3`, …, `Izz6`, 1-based
        /// body index) each base parameter stands for.
        #[allow(dead_code)]
        pub const BASE_PARAMETER_NAMES: [&str; #nb] = [#(#base_names),*];
        #frames
    }
}

/// `NUM_FRAMES` and `FRAME_NAMES`, for a module with frames (nothing otherwise).
fn frame_constants(frames: &[&str]) -> TokenStream {
    if frames.is_empty() {
        return TokenStream::new();
    }
    let k = Literal::usize_unsuffixed(frames.len());
    quote! {
        /// The number of frames of `frame_placements`, `frame_jacobians` and `frame_jacobians_dot_v`.
        #[allow(dead_code)]
        pub const NUM_FRAMES: usize = #k;
        /// The links whose frames `frame_placements`, `frame_jacobians` and
        /// `frame_jacobians_dot_v` report, in the order of their results.
        #[allow(dead_code)]
        pub const FRAME_NAMES: [&str; #k] = [#(#frames),*];
    }
}

/// A module's helpers and functions for one precision.
pub fn module_items(
    model: &ModelConstants,
    schedules: &[Schedule],
    prec: Precision,
    math: &MathBackend,
) -> TokenStream {
    let mut needs = schedules.iter().fold(Needs::default(), |n, s| n | s.needs);
    let ik = ik::items(model, schedules, prec);
    needs.atan2_sqrt |= !ik.is_empty();
    let mut out = helpers(needs, prec, math);
    out.extend(structs(schedules, prec));
    out.extend(schedules.iter().map(|s| function(s, prec, *math == MathBackend::Poly)));
    out.extend(ik);
    out
}

/// How a generated Rust file is laid out around its functions.
#[derive(Clone, Copy, Debug)]
pub struct Layout<'a> {
    /// Also print `pub mod f32` with the same functions in single precision.
    pub f32: bool,
    /// How the functions compute `sin` and `cos`.
    pub math: &'a MathBackend,
    /// Also print `pub mod x4` with the batch functions (four states at once).
    pub x4: bool,
    /// Wrap everything in `pub mod NAME { … }`.
    pub module: Option<&'a str>,
    /// Also print `#[cfg(feature = "nalgebra")] pub mod na` ([`super::nalgebra`]).
    pub nalgebra: bool,
}

/// The whole module: the [`constants`] of `joints`, the `f64` helpers and
/// functions, then per `layout` `pub mod f32` and a wrapping module whose
/// doc names `robot`.
pub fn module(
    robot: &str,
    model: &ModelConstants,
    schedules: &[Schedule],
    layout: Layout,
) -> Result<TokenStream, syn::Error> {
    let mut tokens = constants(model);
    tokens.extend(module_items(model, schedules, Precision::F64, layout.math));
    if layout.x4 {
        tokens.extend(lanes::module(schedules, layout.math));
    }
    if layout.f32 {
        let items = module_items(model, schedules, Precision::F32, layout.math);
        tokens.extend(quote! {
            /// The same functions in single precision, for microcontrollers
            /// with a single-precision FPU.
            #[allow(dead_code)]
            pub mod f32 {
                #items
            }
        });
    }
    if layout.nalgebra {
        tokens.extend(super::nalgebra::module(schedules, model.ik.is_some(), layout.f32));
    }
    if let Some(name) = layout.module {
        let name = syn::parse_str::<syn::Ident>(name)?;
        let doc = format!(" Kinematics and dynamics of `{robot}`, generated by kanegen.");
        tokens = quote! {
            #[doc = #doc]
            pub mod #name {
                #tokens
            }
        };
    }
    Ok(tokens)
}

/// The `@generated` header: the version, the robot, each function's cost.
pub fn header(robot: &str, op_counts: &[(Function, OpCount)]) -> String {
    let mut code = format!(
        "// @generated by kanegen-codegen {} for robot `{robot}`. Do not edit by hand.\n//\n",
        env!("CARGO_PKG_VERSION"),
    );
    code.push_str("// Operation counts (after simplification and common-subexpression sharing):\n");
    for (f, ops) in op_counts {
        code.push_str(&format!("//   {:<20} {ops}\n", f.name()));
    }
    code.push('\n');
    code
}

/// Stage 5: formats tokens as a Rust file with `prettyplease`.
pub fn format(tokens: TokenStream) -> Result<String, syn::Error> {
    let file: syn::File = syn::parse2(tokens)?;
    Ok(prettyplease::unparse(&file))
}

#[cfg(test)]
mod tests;
