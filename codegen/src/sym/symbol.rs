//! [`Sym`], the [`Scalar`] that traces the recursions into a [`Graph`].

use super::{Graph, Id, Node};
use crate::scalar::{exact_sin_cos, Scalar};
use std::cell::RefCell;
use std::rc::Rc;

/// A symbolic scalar: a free constant, or a node of a shared graph.
#[derive(Clone, Debug)]
pub enum Sym {
    /// A constant not yet in any graph.
    Const(f64),
    /// A node of the graph it points to.
    Node(Id, Rc<RefCell<Graph>>),
}

impl Sym {
    /// Input `index` of argument `arg` of `graph`.
    pub fn input(graph: &Rc<RefCell<Graph>>, arg: u16, index: u16) -> Sym {
        let id = graph.borrow_mut().input(arg, index);
        Sym::Node(id, graph.clone())
    }

    /// This value's node in `graph` (inserting a free constant).
    pub fn id_in(&self, graph: &Rc<RefCell<Graph>>) -> Id {
        match self {
            Sym::Const(c) => graph.borrow_mut().constant_node(*c),
            Sym::Node(id, _) => *id,
        }
    }

    pub(crate) fn graph(&self) -> Option<&Rc<RefCell<Graph>>> {
        match self {
            Sym::Const(_) => None,
            Sym::Node(_, g) => Some(g),
        }
    }

    fn binary(self, o: Sym, f: fn(f64, f64) -> f64, make: fn(Id, Id) -> Node) -> Sym {
        if let (Sym::Const(a), Sym::Const(b)) = (&self, &o) {
            return Sym::Const(f(*a, *b));
        }
        let g = self.graph().or(o.graph()).cloned().unwrap_or_default();
        let (a, b) = (self.id_in(&g), o.id_in(&g));
        let id = g.borrow_mut().add_node(make(a, b));
        Sym::from_id(id, g)
    }

    fn unary(self, f: fn(f64) -> f64, make: fn(Id) -> Node) -> Sym {
        match self {
            Sym::Const(a) => Sym::Const(f(a)),
            Sym::Node(a, g) => {
                let id = g.borrow_mut().add_node(make(a));
                Sym::from_id(id, g)
            }
        }
    }

    pub(crate) fn from_id(id: Id, g: Rc<RefCell<Graph>>) -> Sym {
        let c = g.borrow().constant(id);
        match c {
            Some(c) => Sym::Const(c),
            None => Sym::Node(id, g),
        }
    }
}

macro_rules! sym_op {
    ($trait:ident, $method:ident, $op:tt, $node:ident) => {
        impl core::ops::$trait for Sym {
            type Output = Sym;
            fn $method(self, o: Sym) -> Sym {
                self.binary(o, |a, b| a $op b, Node::$node)
            }
        }
    };
}
sym_op!(Add, add, +, Add);
sym_op!(Sub, sub, -, Sub);
sym_op!(Mul, mul, *, Mul);
sym_op!(Div, div, /, Div);

impl core::ops::Neg for Sym {
    type Output = Sym;
    fn neg(self) -> Sym {
        self.unary(|a| -a, Node::Neg)
    }
}

impl Scalar for Sym {
    fn from_f64(value: f64) -> Self {
        Sym::Const(value)
    }
    fn sin(&self) -> Self {
        self.clone().unary(|a| exact_sin_cos(a).0, Node::Sin)
    }
    fn cos(&self) -> Self {
        self.clone().unary(|a| exact_sin_cos(a).1, Node::Cos)
    }
    fn sign(&self) -> Self {
        self.clone().unary(crate::scalar::sign, Node::Sign)
    }
    fn atan2(&self, x: &Self) -> Self {
        self.clone().binary(x.clone(), crate::scalar::atan2, Node::Atan2)
    }
    fn sqrt(&self) -> Self {
        self.clone().unary(crate::scalar::sqrt_positive, Node::Sqrt)
    }
}
