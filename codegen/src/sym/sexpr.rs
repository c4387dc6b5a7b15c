//! A tiny s-expression reader, to state simplification and printing
//! rules as one-line tests.

use super::{Graph, Id, Node};

/// Parses a tiny s-expression language into `graph` through the
/// simplifying constructors: numbers, symbols (`x`, `y`, `z`, … become
/// inputs of argument 0, numbered in order of first use within `names`),
/// and `(+ a b)`, `(- a b)`, `(* a b)`, `(/ a b)`, `(neg a)`, `(sin a)`,
/// `(cos a)`, `(sign a)`. Used to state simplification rules as one-line
/// tests: `"(* x 1)" => "x"`.
pub fn parse_sexpr(graph: &mut Graph, names: &mut Vec<String>, src: &str) -> Result<Id, String> {
    let tokens: Vec<String> =
        src.replace('(', " ( ").replace(')', " ) ").split_whitespace().map(str::to_string).collect();
    let mut pos = 0;
    let id = parse_tokens(graph, names, &tokens, &mut pos)?;
    if pos != tokens.len() {
        return Err(format!("trailing input after token {pos} in `{src}`"));
    }
    Ok(id)
}

fn parse_tokens(g: &mut Graph, names: &mut Vec<String>, t: &[String], pos: &mut usize) -> Result<Id, String> {
    let tok = t.get(*pos).ok_or("unexpected end of input")?.clone();
    *pos += 1;
    if tok != "(" {
        if let Ok(v) = tok.parse::<f64>() {
            return Ok(g.constant_node(v));
        }
        let index = names.iter().position(|n| *n == tok).unwrap_or_else(|| {
            names.push(tok.clone());
            names.len() - 1
        });
        return Ok(g.input(0, index as u16));
    }
    let op = t.get(*pos).ok_or("missing operator")?.clone();
    *pos += 1;
    let mut args = Vec::new();
    while t.get(*pos).map(String::as_str) != Some(")") {
        if *pos >= t.len() {
            return Err("missing `)`".into());
        }
        args.push(parse_tokens(g, names, t, pos)?);
    }
    *pos += 1;
    let node = match (op.as_str(), args.as_slice()) {
        ("+", [a, b]) => Node::Add(*a, *b),
        ("-", [a, b]) => Node::Sub(*a, *b),
        ("*", [a, b]) => Node::Mul(*a, *b),
        ("/", [a, b]) => Node::Div(*a, *b),
        ("neg", [a]) => Node::Neg(*a),
        ("sin", [a]) => Node::Sin(*a),
        ("cos", [a]) => Node::Cos(*a),
        ("sign", [a]) => Node::Sign(*a),
        ("atan2", [y, x]) => Node::Atan2(*y, *x),
        ("sqrt", [a]) => Node::Sqrt(*a),
        _ => return Err(format!("unknown form `({op} …)` with {} arguments", args.len())),
    };
    Ok(g.add_node(node))
}
