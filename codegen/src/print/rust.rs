//! Stage 4 for Rust: print each [`Schedule`] as a flat, branch-free
//! `pub fn` with `quote!` (bindings as `let`, written as text by
//! `expr.rs`, the outputs as an array literal), add the private helpers the
//! functions call, lay out the module (`pub mod f32`, an optional wrapping
//! module, the `@generated` header), and stage 5: [`format`](fn@format)
//! the tokens with `prettyplease`, the short statements past it
//! (`body.rs`).

use super::{ModelConstants, Prec, Precision};
use crate::schedule::{Needs, Schedule};
use crate::sym::OpCount;
use crate::trace::{Function, Returns, Shape};
use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

mod body;
mod expr;
mod floating;
mod ik;
pub mod lanes;
mod math;
use body::Nest;
pub use body::Texts;
use expr::ExprRenderer;
pub use math::{helpers, MathBackend};

/// [`Precision`] in Rust's words.
impl Precision {
    fn ty(self) -> TokenStream {
        match self {
            Precision::F64 => quote!(f64),
            Precision::F32 => quote!(f32),
        }
    }

    /// The literal of `v` as tokens: `0.25`, `-2.0`, `<f64>::NAN` (the shortest
    /// decimal that reads back as the same value in this precision).
    pub fn literal_tokens(self, v: f64) -> TokenStream {
        let ty = self.ty();
        match self.literal(v) {
            Ok((lit, true)) => quote!(-#lit),
            Ok((lit, false)) => quote!(#lit),
            Err(name) => {
                let name = format_ident!("{name}");
                quote!(<#ty>::#name)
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
pub fn function(
    schedule: &Schedule,
    prec: Precision,
    batch_angles: bool,
    fma: bool,
    texts: &mut Texts,
) -> Result<TokenStream, syn::Error> {
    let traced = schedule.traced;
    let f = traced.function;
    let r = ExprRenderer::new(&traced.graph, prec, f.args(), &schedule.names).fused(fma);
    let (before, calls, after) = schedule.batched(batch_angles, prec.sse_lanes());
    let before = before.iter().map(|s| r.step(*s));
    let batch = calls.iter().map(|call| r.angles(call));
    let after = after.iter().map(|s| r.step(*s));
    let out: Vec<String> = traced.outputs.iter().map(|o| r.expr(*o)).collect();
    let ty = prec.ty();
    let mut rest = out.as_slice();
    let mut parts: Vec<Nest> = traced
        .shape
        .parts()
        .iter()
        .map(|shape| {
            let (part, tail) = rest.split_at(shape.len());
            rest = tail;
            array_nest(*shape, part)
        })
        .collect();
    let mut body = texts.body();
    for stmt in before.chain(batch).chain(after) {
        body.statement(&stmt)?;
    }
    let ret_ty = match &traced.shape {
        Returns::One(shape) => {
            let ret = parts.pop().unwrap_or(Nest::Array(Vec::new()));
            body.tail(&ret, || ret.tokens())?;
            array_type(*shape, &ty)
        }
        Returns::Tuple(shapes) => {
            let ret = Nest::Tuple(parts);
            body.tail(&ret, || ret.tokens())?;
            let types = shapes.iter().map(|s| array_type(*s, &ty));
            quote!((#(#types),*))
        }
        Returns::Struct { name, fields } => {
            let name = format_ident!("{}", name);
            let names = fields.iter().map(|(f, _)| format_ident!("{}", f));
            let parts = parts.iter().map(Nest::tokens).collect::<Result<Vec<_>, _>>()?;
            body.tokens(quote!(#name { #(#names: #parts),* }));
            quote!(#name)
        }
    };
    let body = body.finish();
    let params = r.args.iter().zip(&traced.arg_lens).map(|(a, n)| {
        let a = format_ident!("{a}");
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
    Ok(quote! {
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
            #body
        }
    })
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
fn array_nest(shape: Shape, out: &[String]) -> Nest {
    let leaves = |out: &[String]| Nest::Array(out.iter().map(|e| Nest::Leaf(e.clone())).collect());
    match shape {
        Shape::Vector(_) => leaves(out),
        Shape::Scalar => Nest::Leaf(out.concat()),
        Shape::Matrix(_, cols) => Nest::Array(out.chunks(cols.max(1)).map(leaves).collect()),
        Shape::Stack(_, rows, cols) => {
            let each = (rows * cols).max(1);
            Nest::Array(out.chunks(each).map(|m| array_nest(Shape::Matrix(rows, cols), m)).collect())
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
    fma: bool,
    texts: &mut Texts,
) -> Result<TokenStream, syn::Error> {
    let mut needs = schedules.iter().fold(Needs::default(), |n, s| n | s.needs);
    let ik = ik::items(model, schedules, prec);
    needs.atan2_sqrt |= !ik.is_empty();
    let mut out = helpers(needs, prec, math);
    if fma {
        out.extend(math::mul_add(prec, math));
    }
    out.extend(structs(schedules, prec));
    for s in schedules {
        out.extend(function(s, prec, *math == MathBackend::Poly, fma, texts)?);
    }
    out.extend(ik);
    Ok(out)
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
    /// Also print `pub mod x8` inside `pub mod f32` (if that is printed):
    /// the batch functions for eight `f32` states at once.
    pub x8: bool,
    /// Write `a · b ± c` as one fused multiply–add, `mul_add(a, b, c)`
    /// ([`crate::schedule::fused`]).
    pub fma: bool,
    /// Wrap everything in `pub mod NAME { … }`.
    pub module: Option<&'a str>,
    /// Also print `#[cfg(feature = "nalgebra")] pub mod na` ([`super::nalgebra`]).
    pub nalgebra: bool,
    /// Write the statements that fit on a line as text, past the parser and
    /// the formatter (`print/rust/body.rs`): the same file, several times faster. Off,
    /// every statement is formatted (the reference it is tested against).
    pub text_bodies: bool,
}

/// The whole module: the [`constants`] of `joints`, the `f64` helpers and
/// functions, then per `layout` `pub mod f32` and a wrapping module whose
/// doc names `robot`.
pub fn module(
    robot: &str,
    model: &ModelConstants,
    schedules: &[Schedule],
    layout: Layout,
) -> Result<Printed, syn::Error> {
    let mut texts = if layout.text_bodies { Texts::default() } else { Texts::formatted_only() };
    // A function body's depth: in the wrapping module, if any, then in `pub mod f32` or `x4`.
    let depth = 1 + usize::from(layout.module.is_some());
    texts.at_depth(depth);
    let mut tokens = constants(model);
    tokens.extend(module_items(model, schedules, Precision::F64, layout.math, layout.fma, &mut texts)?);
    texts.at_depth(depth + 1);
    if layout.x4 {
        tokens.extend(lanes::module(schedules, Precision::F64, layout.math, layout.fma, &mut texts)?);
    }
    if layout.f32 {
        let mut items = module_items(model, schedules, Precision::F32, layout.math, layout.fma, &mut texts)?;
        if layout.x8 {
            texts.at_depth(depth + 2);
            items.extend(lanes::module(schedules, Precision::F32, layout.math, layout.fma, &mut texts)?);
        }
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
    Ok(Printed { tokens, texts })
}

/// A printed module: its tokens, and the statements written as text that
/// their placeholders stand for (`print/rust/body.rs`).
#[derive(Debug)]
pub struct Printed {
    /// The module's items.
    pub tokens: TokenStream,
    texts: Texts,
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

/// Stage 5: formats the module as a Rust file with `prettyplease`, and
/// writes the statements kept as text in their placeholders' places.
pub fn format(printed: Printed) -> Result<String, syn::Error> {
    let file: syn::File = syn::parse2(printed.tokens)?;
    Ok(printed.texts.splice(&prettyplease::unparse(&file)))
}

#[cfg(test)]
mod tests;
