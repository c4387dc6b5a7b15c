//! What one function of one robot looks like from Python, worked out once
//! when the robot is loaded: each argument's name and per-state shape,
//! and the parts of the flat output (their shapes and where they start).

use crate::args::state_dims;
use kanegen_codegen::trace::{Returns, Shape};
use kanegen_codegen::{ik, Function, MultiBody};

/// The number of `f64` outputs of `f` per state: its parts, and for
/// `inverse_kinematics` the 8 slots' angles, then 8 valid flags and 8
/// status codes.
pub fn output_len(f: Function, mb: &MultiBody) -> usize {
    match f {
        Function::InverseKinematics => ik::SLOTS * mb.dof() + 2 * ik::SLOTS,
        _ => f.shape(mb).len(),
    }
}

/// The most arguments a function takes.
pub const MAX_ARGS: usize = 4;

/// One argument.
#[derive(Clone, Debug)]
pub struct Arg {
    /// Its Python name.
    pub name: &'static str,
    /// One state's shape.
    pub dims: Vec<usize>,
    /// One state's number of values.
    pub len: usize,
}

/// One part of the output.
#[derive(Clone, Debug)]
pub struct Part {
    /// The struct field's name (none for a tuple element or a single array).
    pub name: &'static str,
    /// One state's shape (`[]` for a scalar).
    pub dims: Vec<usize>,
    /// Where it starts in one state's flat output.
    pub start: usize,
    /// Its number of values.
    pub len: usize,
}

/// How the parts are returned.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// One array.
    One,
    /// A tuple, in Rust's order.
    Tuple,
    /// A `SimpleNamespace` with the Rust field names.
    Struct,
    /// `inverse_kinematics`: `q`, `valid` (bool), `status` (uint8).
    Ik,
}

/// A function's layout for one robot.
#[derive(Clone, Debug)]
pub struct Layout {
    /// Its arguments, in order.
    pub args: Vec<Arg>,
    /// One state's flat output length ([`output_len`]).
    pub out_len: usize,
    /// The output's parts.
    pub parts: Vec<Part>,
    /// How they are returned.
    pub kind: Kind,
}

/// The Python name of an argument (`lambda` is a keyword there).
pub fn python_name(name: &'static str) -> &'static str {
    if name == "lambda" {
        "lambda_"
    } else {
        name
    }
}

fn dims(shape: Shape) -> Vec<usize> {
    match shape {
        Shape::Vector(n) => vec![n],
        Shape::Matrix(r, c) => vec![r, c],
        Shape::Scalar => vec![],
        Shape::Stack(k, r, c) => vec![k, r, c],
    }
}

impl Layout {
    /// `f`'s layout for `mb`.
    pub fn of(f: Function, mb: &MultiBody) -> Layout {
        let args = f
            .args()
            .iter()
            .map(|a| (a, kanegen_codegen::trace::model_arg_len(a, mb)))
            .map(|(a, len)| Arg { name: python_name(a), dims: state_dims(a, len), len })
            .collect();
        let mut start = 0;
        let mut part = |name: &'static str, dims: Vec<usize>| {
            let len = dims.iter().product::<usize>();
            let p = Part { name, dims, start, len };
            start += len;
            p
        };
        let (kind, parts) = if f == Function::InverseKinematics {
            let (n, s) = (mb.dof(), ik::SLOTS);
            (Kind::Ik, vec![part("q", vec![s, n]), part("valid", vec![s]), part("status", vec![s])])
        } else {
            match f.shape(mb) {
                Returns::One(shape) => (Kind::One, vec![part("", dims(shape))]),
                Returns::Tuple(shapes) => (Kind::Tuple, shapes.into_iter().map(|s| part("", dims(s))).collect()),
                Returns::Struct { fields, .. } => {
                    (Kind::Struct, fields.into_iter().map(|(name, s)| part(name, dims(s))).collect())
                }
            }
        };
        Layout { args, out_len: output_len(f, mb), parts, kind }
    }
}
