//! Stage 4 of the pipeline: printers. A printer turns the plain-data
//! [`crate::schedule::Schedule`]s of stage 3 into the source of one
//! language. It knows no robots (a schedule carries its function's name,
//! arguments, output shape and doc), and the schedule knows no syntax, so
//! printers for other targets are siblings of [`rust`].
//!
//! - [`rust`]: a flat, branch-free Rust module built with `quote!`, and
//!   stage 5, [`rust::format`], which formats it with `prettyplease`.

pub mod rust;
