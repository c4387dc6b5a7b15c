//! Expressions and bindings as Rust text, in `prettyplease`'s spelling
//! (`a * b`, `-x`, `q[0]`, `f(a, b)`), so that a statement that fits on
//! one line can be written into the formatted file as it is
//! ([`super::body`]) instead of being parsed and formatted again.
//!
//! Expressions get the fewest parentheses that keep their meaning *and*
//! their floating-point evaluation order: `a − (b − c)` and `a + (b + c)`
//! keep theirs, since IEEE 754 sums are not associative.

use super::{Prec, Precision};
use crate::schedule::fused::{self, MulAdd};
use crate::schedule::{Name, SinCos, Step};
use crate::sym::{Graph, Id, Node};
use proc_macro2::Literal;
use std::fmt::Write;

impl Precision {
    /// The Rust type's name.
    pub(super) fn name(self) -> &'static str {
        match self {
            Precision::F64 => "f64",
            Precision::F32 => "f32",
        }
    }

    /// `v` as a literal of this precision: the shortest decimal that reads
    /// back as the same `f64` (or the same `f32` after rounding) and its
    /// sign, or the name of the constant (`NAN`, `INFINITY`, `NEG_INFINITY`)
    /// that is not finite.
    pub(super) fn literal(self, v: f64) -> Result<(Literal, bool), &'static str> {
        let (finite, negative) = match self {
            Precision::F64 => (v.is_finite(), v.is_sign_negative()),
            Precision::F32 => ((v as f32).is_finite(), (v as f32).is_sign_negative()),
        };
        if !finite {
            return Err(if v.is_nan() {
                "NAN"
            } else if negative {
                "NEG_INFINITY"
            } else {
                "INFINITY"
            });
        }
        let lit = match self {
            Precision::F64 => Literal::f64_unsuffixed(v.abs()),
            Precision::F32 => Literal::f32_unsuffixed((v as f32).abs()),
        };
        Ok((lit, negative && v != 0.0))
    }

    /// The literal of `v` as text: `0.25`, `-2.0`, `<f64>::NAN` (the shortest
    /// decimal that reads back as the same value in this precision).
    pub fn literal_text(self, v: f64) -> String {
        match self.literal(v) {
            Ok((lit, true)) => format!("-{lit}"),
            Ok((lit, false)) => lit.to_string(),
            Err(name) => format!("<{}>::{name}", self.name()),
        }
    }
}

/// Renders nodes as Rust text: a bound node by its name, any other node
/// inlined.
pub(super) struct ExprRenderer<'a> {
    graph: &'a Graph,
    prec: Precision,
    /// The function's argument names, in order.
    pub args: Vec<String>,
    names: Vec<Option<String>>,
    bound: &'a [Option<Name>],
    /// Whether sums with an inlined product are written `mul_add(a, b, c)`
    /// ([`crate::schedule::fused`]).
    fma: bool,
}

impl<'a> ExprRenderer<'a> {
    pub fn new(graph: &'a Graph, prec: Precision, args: &[&str], names: &'a [Option<Name>]) -> Self {
        let args = args.iter().map(|a| a.to_string()).collect();
        ExprRenderer {
            graph,
            prec,
            args,
            names: names.iter().map(|n| n.map(|n| n.to_string())).collect(),
            bound: names,
            fma: false,
        }
    }

    /// Writes the sums that [`crate::schedule::fused`] fuses as
    /// `mul_add(a, b, c)` if `on`.
    pub fn fused(mut self, on: bool) -> Self {
        self.fma = on;
        self
    }

    /// The name bound to `id`.
    fn name(&self, id: Id) -> Option<&str> {
        self.names[id.0 as usize].as_deref()
    }

    /// The precedence of `id`'s expression as [`Self::write`] writes it.
    fn precedence(&self, id: Id) -> Prec {
        if self.name(id).is_some() || self.mul_add(id).is_some() {
            return Prec::Atom;
        }
        match self.graph.node(id) {
            Node::Const(bits) => {
                let v = f64::from_bits(bits);
                if v.is_sign_negative() && v != 0.0 {
                    Prec::Unary
                } else {
                    Prec::Atom
                }
            }
            Node::Add(..) | Node::Sub(..) => Prec::Sum,
            Node::Mul(..) | Node::Div(..) => Prec::Product,
            Node::Neg(_) => Prec::Unary,
            _ => Prec::Atom,
        }
    }

    /// The expression computing `id` (its name, if bound).
    pub fn expr(&self, id: Id) -> String {
        let mut out = String::new();
        self.write(id, &mut out);
        out
    }

    /// Writes the expression computing `id`: its name, if bound.
    fn write(&self, id: Id, out: &mut String) {
        match self.name(id) {
            Some(name) => out.push_str(name),
            None => self.write_definition(id, out),
        }
    }

    /// Writes `id`, in parentheses if `parens`.
    fn write_grouped(&self, id: Id, parens: bool, out: &mut String) {
        if parens {
            out.push('(');
            self.write(id, out);
            out.push(')');
        } else {
            self.write(id, out);
        }
    }

    /// Writes `name(a, b, …)`.
    fn write_call(&self, name: &str, args: &[Id], out: &mut String) {
        out.push_str(name);
        out.push('(');
        for (k, a) in args.iter().enumerate() {
            if k > 0 {
                out.push_str(", ");
            }
            self.write(*a, out);
        }
        out.push(')');
    }

    /// The fused form of `id`, if fused multiply–adds are on and it has one.
    fn mul_add(&self, id: Id) -> Option<MulAdd> {
        if !self.fma {
            return None;
        }
        fused::mul_add(self.graph, self.bound, id)
    }

    /// Writes `−x`: a constant as its negated literal.
    fn write_negated(&self, id: Id, out: &mut String) {
        match (self.name(id), self.graph.node(id)) {
            (None, Node::Const(bits)) => out.push_str(&self.prec.literal_text(-f64::from_bits(bits))),
            _ => {
                out.push('-');
                self.write_grouped(id, self.precedence(id) != Prec::Atom, out);
            }
        }
    }

    /// Writes `mul_add(±a, b, ±c)`.
    fn write_mul_add(&self, m: MulAdd, out: &mut String) {
        out.push_str("mul_add(");
        if m.negate_product {
            self.write_negated(m.a, out);
        } else {
            self.write(m.a, out);
        }
        out.push_str(", ");
        self.write(m.b, out);
        out.push_str(", ");
        if m.negate_addend {
            self.write_negated(m.c, out);
        } else {
            self.write(m.c, out);
        }
        out.push(')');
    }

    /// Writes the expression computing `id` from its children.
    fn write_definition(&self, id: Id, out: &mut String) {
        if let Some(m) = self.mul_add(id) {
            return self.write_mul_add(m, out);
        }
        let bin = |a: Id, b: Id, op: &str, p: Prec, out: &mut String| {
            self.write_grouped(a, self.precedence(a) < p, out);
            out.push_str(op);
            // The right operand keeps its own grouping at equal precedence:
            // floating-point `a − (b − c)` and `a + (b + c)` are not `a − b − c`.
            self.write_grouped(b, self.precedence(b) <= p, out);
        };
        match self.graph.node(id) {
            Node::Const(bits) => out.push_str(&self.prec.literal_text(f64::from_bits(bits))),
            Node::Input { arg, index } => {
                let a = &self.args[arg as usize];
                out.push_str(a);
                if crate::trace::is_scalar_arg(a) {
                    return;
                }
                // Writing to a String cannot fail.
                let _ =
                    if a == "pose" { write!(out, "[{}][{}]", index / 4, index % 4) } else { write!(out, "[{index}]") };
            }
            Node::Add(a, b) => bin(a, b, " + ", Prec::Sum, out),
            Node::Sub(a, b) => bin(a, b, " - ", Prec::Sum, out),
            Node::Mul(a, b) => bin(a, b, " * ", Prec::Product, out),
            Node::Div(a, b) => bin(a, b, " / ", Prec::Product, out),
            Node::Neg(a) => {
                out.push('-');
                self.write_grouped(a, self.precedence(a) != Prec::Atom, out);
            }
            // Bound by their `sin_cos` let; reached only for a lone sin/cos.
            Node::Sin(a) => {
                self.write_call("sin_cos", &[a], out);
                out.push_str(".0");
            }
            Node::Cos(a) => {
                self.write_call("sin_cos", &[a], out);
                out.push_str(".1");
            }
            Node::Sign(a) => self.write_call("sign", &[a], out),
            Node::Atan2(y, x) => self.write_call("atan2", &[y, x], out),
            Node::Sqrt(a) => self.write_call("sqrt", &[a], out),
        }
    }

    /// The name bound to a `sin`/`cos` node, or `_` if it is unused.
    fn bound(&self, id: Option<Id>) -> &str {
        id.and_then(|id| self.name(id)).unwrap_or("_")
    }

    /// `let ([s1, s2, s3, _], [c1, c2, c3, _]) = sin_cos_all([q[0], q[1], q[2], 0.0]);`:
    /// one call of [`crate::schedule::Schedule::angle_calls`], a `None` as a zero angle.
    pub fn angles(&self, call: &[Option<SinCos>]) -> String {
        let (mut args, mut sins, mut coss) = (Vec::new(), Vec::new(), Vec::new());
        for angle in call {
            match angle {
                Some(a) => {
                    args.push(self.expr(a.arg));
                    sins.push(self.bound(a.sin));
                    coss.push(self.bound(a.cos));
                }
                None => {
                    args.push(self.prec.literal_text(0.0));
                    sins.push("_");
                    coss.push("_");
                }
            }
        }
        format!("let ([{}], [{}]) = sin_cos_all([{}]);", sins.join(", "), coss.join(", "), args.join(", "))
    }

    /// One binding: `let x3 = …;` or `let (s1, c1) = sin_cos(q[0]);`.
    pub fn step(&self, step: Step) -> String {
        let mut out = String::from("let ");
        match step {
            Step::Let(id) => {
                out.push_str(self.name(id).unwrap_or("_"));
                out.push_str(" = ");
                self.write_definition(id, &mut out);
            }
            Step::SinCos(a) => {
                let _ = write!(out, "({}, {}) = ", self.bound(a.sin), self.bound(a.cos));
                self.write_call("sin_cos", &[a.arg], &mut out);
            }
        }
        out.push(';');
        out
    }
}
