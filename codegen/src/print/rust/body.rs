//! Function bodies written as text, past the parser and the formatter.
//!
//! A generated module is mostly `let x12 = x3 * x4;`: thousands of short
//! statements. Printed as tokens, parsed by `syn` and formatted by
//! `prettyplease`, they took 80 % of the UR10's generation unoptimised
//! (the usual case in a build script). A statement that fits on one line
//! at any depth it can be printed at is already in `prettyplease`'s
//! spelling ([`super::expr`]), so each run of them goes into the token
//! stream as one placeholder statement, `__kanegen_text!(k);`, and
//! [`Texts::splice`] writes run `k` in its place after formatting, at the
//! placeholder's indentation. Longer statements, which `prettyplease`
//! may break across lines, go through it as before. The file is the same
//! byte for byte as formatting every statement
//! ([`Texts::formatted_only`]; `tests::spliced_equals_formatted`).

use proc_macro2::{Literal, Span, TokenStream};
use quote::{format_ident, quote};

/// The macro name of a placeholder statement.
const PLACEHOLDER: &str = "__kanegen_text";

/// The longest line written as text, indentation included:
/// `prettyplease`'s margin (89 columns) less a safety margin of 3.
const WIDTH: usize = 86;

/// The shortest line `prettyplease` certainly breaks: its margin, plus
/// the closing bracket and comma it does not count. A line between
/// [`WIDTH`] and this is left to `prettyplease`.
const BROKEN: usize = 92;

/// The runs of statements written as text, in placeholder order.
#[derive(Debug)]
pub struct Texts {
    runs: Vec<String>,
    direct: bool,
    indent: usize,
}

impl Default for Texts {
    fn default() -> Self {
        Texts { runs: Vec::new(), direct: true, indent: 4 }
    }
}

impl Texts {
    /// Every statement through `prettyplease`, none as text: the reference
    /// [`Texts::default`]'s output equals.
    pub fn formatted_only() -> Self {
        Texts { direct: false, ..Texts::default() }
    }

    /// The bodies that follow are `depth` levels deep (1 at the top of
    /// the file), four spaces a level.
    pub fn at_depth(&mut self, depth: usize) {
        self.indent = 4 * depth;
    }

    /// A function body, built statement by statement.
    pub fn body(&mut self) -> Body<'_> {
        Body { texts: self, run: String::new(), tokens: TokenStream::new() }
    }

    /// `formatted` with each placeholder line replaced by its run, every
    /// line of it at the placeholder's indentation.
    pub fn splice(&self, formatted: &str) -> String {
        let mut out = String::with_capacity(formatted.len() + self.runs.iter().map(String::len).sum::<usize>() * 5 / 4);
        for line in formatted.split_inclusive('\n') {
            let code = line.trim_start();
            let indent = &line[..line.len() - code.len()];
            match self.run_of(code) {
                Some(run) => {
                    for stmt in run.lines() {
                        out.push_str(indent);
                        out.push_str(stmt);
                        out.push('\n');
                    }
                }
                None => out.push_str(line),
            }
        }
        out
    }

    /// The run a formatted placeholder line `__kanegen_text!(k);` stands for.
    fn run_of(&self, code: &str) -> Option<&str> {
        let k = code.strip_prefix(PLACEHOLDER)?.strip_prefix("!(")?.trim_end().strip_suffix(");")?;
        self.runs.get(k.parse::<usize>().ok()?).map(String::as_str)
    }
}

/// One function body: runs of text between statements as tokens.
pub struct Body<'a> {
    texts: &'a mut Texts,
    run: String,
    tokens: TokenStream,
}

impl Body<'_> {
    /// One statement (`let …;`, one line): text if it fits, lexed otherwise.
    pub fn statement(&mut self, stmt: &str) -> Result<(), syn::Error> {
        if self.texts.direct && stmt.len() + self.texts.indent <= WIDTH {
            self.run.push_str(stmt);
            self.run.push('\n');
            Ok(())
        } else {
            self.tokens(lex(stmt)?);
            Ok(())
        }
    }

    /// The body's last expression, `tail`: text, laid out as `prettyplease`
    /// lays it out, where each line fits; else `fallback`'s tokens.
    pub fn tail(
        &mut self,
        tail: &Nest,
        fallback: impl FnOnce() -> Result<TokenStream, syn::Error>,
    ) -> Result<(), syn::Error> {
        let mut lines = Vec::new();
        if self.texts.direct && tail.lay_out(self.texts.indent, 0, "", &mut lines) {
            for line in lines {
                self.run.push_str(&line);
                self.run.push('\n');
            }
            return Ok(());
        }
        self.tokens(fallback()?);
        Ok(())
    }

    /// Tokens, after the run so far.
    pub fn tokens(&mut self, tokens: TokenStream) {
        self.flush();
        self.tokens.extend(tokens);
    }

    /// Ends a run: its placeholder into the tokens, its text kept.
    fn flush(&mut self) {
        if self.run.is_empty() {
            return;
        }
        let (name, k) = (format_ident!("{PLACEHOLDER}"), Literal::usize_unsuffixed(self.texts.runs.len()));
        self.tokens.extend(quote!(#name!(#k);));
        self.texts.runs.push(std::mem::take(&mut self.run));
    }

    /// The body's tokens, placeholders included.
    pub fn finish(mut self) -> TokenStream {
        self.flush();
        self.tokens
    }
}

/// An array or tuple literal of expressions, nested: the outputs of a
/// function as it returns them.
#[derive(Debug)]
pub enum Nest {
    /// One expression, as text.
    Leaf(String),
    /// `[a, b, …]`.
    Array(Vec<Nest>),
    /// `(a, b, …)`, of two or more.
    Tuple(Vec<Nest>),
}

impl Nest {
    /// On one line.
    fn flat(&self, out: &mut String) {
        let (open, close, items) = match self {
            Nest::Leaf(s) => return out.push_str(s),
            Nest::Array(items) => ('[', ']', items),
            Nest::Tuple(items) => ('(', ')', items),
        };
        out.push(open);
        for (k, item) in items.iter().enumerate() {
            if k > 0 {
                out.push_str(", ");
            }
            item.flat(out);
        }
        out.push(close);
    }

    /// Appends the lines of `self` followed by `trailing` to `lines`, each
    /// indented by `depth` (relative to the body): on one line if that fits
    /// at the body's `indent`, else one item a line with a trailing comma,
    /// each laid out the same way (`prettyplease`'s consistent breaking of
    /// array and tuple literals). False if some leaf does not fit, if a
    /// line is too near the margin to be sure how `prettyplease` would lay
    /// it out, or for a one-element tuple (which needs its comma).
    fn lay_out(&self, indent: usize, depth: usize, trailing: &str, lines: &mut Vec<String>) -> bool {
        let mut line = " ".repeat(depth);
        self.flat(&mut line);
        line.push_str(trailing);
        match indent + line.len() {
            len if len <= WIDTH => {
                lines.push(line);
                return true;
            }
            len if len < BROKEN => return false,
            _ => {}
        }
        let (open, close, items) = match self {
            Nest::Leaf(_) => return false,
            Nest::Tuple(items) if items.len() < 2 => return false,
            Nest::Array(items) => ('[', ']', items),
            Nest::Tuple(items) => ('(', ')', items),
        };
        lines.push(format!("{}{open}", " ".repeat(depth)));
        if !items.iter().all(|item| item.lay_out(indent, depth + 4, ",", lines)) {
            return false;
        }
        lines.push(format!("{}{close}{trailing}", " ".repeat(depth)));
        true
    }

    /// As tokens.
    pub fn tokens(&self) -> Result<TokenStream, syn::Error> {
        Ok(match self {
            Nest::Leaf(s) => lex(s)?,
            Nest::Array(items) => {
                let items = items.iter().map(Nest::tokens).collect::<Result<Vec<_>, _>>()?;
                quote!([#(#items),*])
            }
            Nest::Tuple(items) => {
                let items = items.iter().map(Nest::tokens).collect::<Result<Vec<_>, _>>()?;
                quote!((#(#items),*))
            }
        })
    }
}

/// Tokens of one line of generated Rust.
pub fn lex(text: &str) -> Result<TokenStream, syn::Error> {
    text.parse().map_err(|e| syn::Error::new(Span::call_site(), format!("generated `{text}` does not lex: {e}")))
}
