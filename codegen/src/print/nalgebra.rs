//! The `na` module of a generated Rust module: the same functions over
//! [nalgebra](https://nalgebra.org) types, each a thin wrapper that converts
//! its arguments once, calls the array function and converts the result
//! once, without changing a value (bit for bit).
//!
//! | array function | `na` |
//! |---|---|
//! | `&[T; N]` joint vectors | `&SVector<T, N>` |
//! | `[T; n]` results | `SVector<T, n>` |
//! | `[[T; C]; R]`, row-major (M, ∂τ/∂q, the 6×N Jacobian, J̇, …) | `SMatrix<T, R, C>`, element `(i, j)` = `[i][j]` |
//! | the 4×4 pose of `forward_kinematics` (also the `all_terms` field) | `IsometryMatrix3<T>` |
//!
//! The matrices are built with `SMatrix::from_fn(|i, j| m[i][j])`, never
//! with `SMatrix::from([[T; C]; R])`, which reads each inner array as a
//! *column* and would silently transpose the row-major result.
//!
//! The pose is an `IsometryMatrix3` (nalgebra's isometry that stores the
//! rotation as a `Rotation3` matrix), not an `Isometry3` (which stores a
//! unit quaternion): converting the rotation matrix to a quaternion
//! rounds, and the wrappers promise the array function's values. Convert
//! with `UnitQuaternion::from_rotation_matrix(&pose.rotation)` where a
//! quaternion is wanted.
//!
//! The module is behind `#[cfg(feature = "nalgebra")]`, so the including
//! crate declares a `nalgebra` feature that enables its `nalgebra`
//! dependency, and the default build stays dependency-free.

use super::Precision;
use crate::schedule::Schedule;
use crate::trace::{Function, Returns, Shape};
use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

/// The name of the function, or struct field, whose 4×4 result is a pose.
const POSE: &str = "forward_kinematics";

/// The name of the function whose stack of 4×4 results are poses.
const POSES: &str = "frame_placements";

/// Whether the result array `shape` of `name` is, or holds, poses.
fn is_pose(name: &str, shape: Shape) -> bool {
    matches!((name, shape), (POSE, Shape::Matrix(4, 4)) | (POSES, Shape::Stack(_, 4, 4)))
}

/// The nalgebra type of one result array.
fn na_type(name: &str, shape: Shape, ty: &TokenStream) -> TokenStream {
    match shape {
        Shape::Matrix(4, 4) if name == POSE => quote!(IsometryMatrix3<#ty>),
        Shape::Scalar => quote!(#ty),
        Shape::Vector(n) => {
            let n = Literal::usize_unsuffixed(n);
            quote!(SVector<#ty, #n>)
        }
        Shape::Matrix(r, c) => {
            let (r, c) = (Literal::usize_unsuffixed(r), Literal::usize_unsuffixed(c));
            quote!(SMatrix<#ty, #r, #c>)
        }
        Shape::Stack(k, 4, 4) if name == POSES => {
            let k = Literal::usize_unsuffixed(k);
            quote!([IsometryMatrix3<#ty>; #k])
        }
        Shape::Stack(k, r, c) => {
            let (k, r, c) = (Literal::usize_unsuffixed(k), Literal::usize_unsuffixed(r), Literal::usize_unsuffixed(c));
            quote!([SMatrix<#ty, #r, #c>; #k])
        }
    }
}

/// The conversion of one result array `x` to its nalgebra type.
fn convert(name: &str, shape: Shape, x: TokenStream) -> TokenStream {
    match shape {
        Shape::Matrix(4, 4) if name == POSE => quote!(pose(&#x)),
        Shape::Scalar => x,
        Shape::Vector(_) => quote!(SVector::from(#x)),
        Shape::Matrix(..) => quote!(SMatrix::from_fn(|i, j| #x[i][j])),
        Shape::Stack(_, 4, 4) if name == POSES => quote!(#x.map(|t| pose(&t))),
        Shape::Stack(..) => quote!(#x.map(|m| SMatrix::from_fn(|i, j| m[i][j]))),
    }
}

/// One wrapper: `pub fn name(q: &SVector<T, N>, …) -> … { … }`, calling
/// `#path::name`.
fn wrapper(schedule: &Schedule, ty: &TokenStream, path: &TokenStream) -> TokenStream {
    let traced = schedule.traced;
    let f = traced.function;
    let name = format_ident!("{}", f.name());
    let args: Vec<_> = f.args().iter().map(|a| format_ident!("{}", a)).collect();
    // A scalar argument (`lambda`) is passed as it is, a vector converted.
    let values =
        args.iter()
            .map(|a| if crate::trace::is_scalar_arg(&a.to_string()) { quote!(#a) } else { quote!(&(*#a).into()) });
    let call = quote!(#path::#name(#(#values),*));
    let params = args.iter().zip(&traced.arg_lens).map(|(a, l)| {
        let l = Literal::usize_unsuffixed(*l);
        if crate::trace::is_scalar_arg(&a.to_string()) {
            quote!(#a: #ty)
        } else {
            quote!(#a: &SVector<#ty, #l>)
        }
    });
    let (ret_ty, body) = match &traced.shape {
        Returns::One(shape) => (na_type(f.name(), *shape, ty), convert(f.name(), *shape, quote!(r))),
        Returns::Tuple(shapes) => {
            let parts: Vec<_> = (0..shapes.len()).map(|k| format_ident!("r{}", k)).collect();
            let types = shapes.iter().map(|s| na_type("", *s, ty));
            let values = shapes.iter().zip(&parts).map(|(s, p)| convert("", *s, quote!(#p)));
            (quote!((#(#types),*)), quote!({ let (#(#parts),*) = r; (#(#values),*) }))
        }
        Returns::Struct { name: st, fields } => {
            let st = format_ident!("{}", st);
            let values = fields.iter().map(|(field, s)| {
                let id = format_ident!("{}", field);
                let v = convert(field, *s, quote!(r.#id));
                quote!(#id: #v)
            });
            (quote!(#st), quote!(#st { #(#values),* }))
        }
    };
    let doc = format!(" [`{path}::{}`] over nalgebra types: {}", f.name(), f.doc()).replace(" :: ", "::");
    let tuple_allow = matches!(traced.shape, Returns::Tuple(_)).then(|| quote!(#[allow(clippy::type_complexity)]));
    quote! {
        #[doc = #doc]
        #[must_use]
        #[inline]
        #tuple_allow
        pub fn #name(#(#params),*) -> #ret_ty {
            let r = #call;
            #body
        }
    }
}

/// With the module's inverse kinematics on (`ik`), `inverse_kinematics_near`
/// and (for a closed form) `inverse_kinematics` over an `IsometryMatrix3`
/// pose, converted to the row-major matrix unchanged.
fn inverse_kinematics(schedules: &[Schedule], ik: bool, ty: &TokenStream, path: &TokenStream) -> TokenStream {
    let has = |f: Function| schedules.iter().find(|s| s.traced.function == f);
    let closed = has(Function::InverseKinematics).is_some();
    let Some(fk) = has(Function::ForwardKinematics) else { return TokenStream::new() };
    if !ik || !(closed || has(Function::Jacobian).is_some()) {
        return TokenStream::new();
    }
    let n = Literal::usize_unsuffixed(fk.traced.dof);
    let doc = |f: &str, what: &str| format!(" [`{path}::{f}`] {what}.").replace(" :: ", "::");
    let (near_doc, all_doc) = (
        doc("inverse_kinematics_near", "over nalgebra types"),
        doc("inverse_kinematics", "of an `IsometryMatrix3` pose"),
    );
    let mut out = quote! {
        /// The row-major homogeneous matrix of an isometry: `[[R, p], [0, 1]]`, unchanged.
        #[inline]
        fn matrix(t: &IsometryMatrix3<#ty>) -> [[#ty; 4]; 4] {
            let (r, p) = (t.rotation.matrix(), &t.translation.vector);
            [
                [r[(0, 0)], r[(0, 1)], r[(0, 2)], p[0]],
                [r[(1, 0)], r[(1, 1)], r[(1, 2)], p[1]],
                [r[(2, 0)], r[(2, 1)], r[(2, 2)], p[2]],
                [0.0, 0.0, 0.0, 1.0],
            ]
        }

        #[doc = #near_doc]
        #[must_use]
        #[inline]
        pub fn inverse_kinematics_near(pose: &IsometryMatrix3<#ty>, q: &SVector<#ty, #n>) -> (SVector<#ty, #n>, bool) {
            let (q, found) = #path::inverse_kinematics_near(&matrix(pose), &(*q).into());
            (SVector::from(q), found)
        }
    };
    if closed {
        out.extend(quote! {
            #[doc = #all_doc]
            #[must_use]
            #[inline]
            pub fn inverse_kinematics(pose: &IsometryMatrix3<#ty>) -> #path::IkSolutions {
                #path::inverse_kinematics(&matrix(pose))
            }
        });
    }
    out
}

/// The items of `na` (or `na::f32`) for one precision, wrapping the
/// functions at `path`.
fn items(schedules: &[Schedule], ik: bool, prec: Precision, path: TokenStream) -> TokenStream {
    let ty = match prec {
        Precision::F64 => quote!(f64),
        Precision::F32 => quote!(f32),
    };
    let mut out = quote! {
        #[allow(unused_imports)]
        use ::nalgebra::{Isometry3, IsometryMatrix3, Matrix3, Rotation3, SMatrix, SVector, Translation3, UnitQuaternion};
    };
    let parts = |s: &Schedule| -> Vec<(&'static str, Shape)> {
        match &s.traced.shape {
            Returns::One(shape) => vec![(s.traced.function.name(), *shape)],
            Returns::Tuple(shapes) => shapes.iter().map(|s| ("", *s)).collect(),
            Returns::Struct { fields, .. } => fields.clone(),
        }
    };
    if schedules.iter().flat_map(parts).any(|(name, shape)| is_pose(name, shape)) {
        out.extend(quote! {
            /// The row-major homogeneous matrix `[[R, p], [0, 1]]` as an
            /// isometry: the rotation matrix `R` and translation `p`, unchanged.
            #[inline]
            fn pose(t: &[[#ty; 4]; 4]) -> IsometryMatrix3<#ty> {
                let rotation = Matrix3::new(
                    t[0][0], t[0][1], t[0][2],
                    t[1][0], t[1][1], t[1][2],
                    t[2][0], t[2][1], t[2][2],
                );
                IsometryMatrix3 {
                    rotation: Rotation3::from_matrix_unchecked(rotation),
                    translation: Translation3::new(t[0][3], t[1][3], t[2][3]),
                }
            }
        });
    }
    let mut seen: Vec<&str> = Vec::new();
    for s in schedules {
        if let Returns::Struct { name, fields } = &s.traced.shape {
            if seen.contains(name) {
                continue;
            }
            seen.push(name);
            let ident = format_ident!("{}", name);
            let doc = format!(
                " What `{}` returns: each field as the function of that name returns it.",
                s.traced.function.name()
            );
            let fields = fields.iter().map(|(f, shape)| {
                let (field, t) = (format_ident!("{}", f), na_type(f, *shape, &ty));
                let doc = format!(" As `{f}` returns it.");
                quote!(#[doc = #doc] pub #field: #t)
            });
            out.extend(quote! {
                #[doc = #doc]
                #[derive(Clone, Copy, Debug, PartialEq)]
                pub struct #ident { #(#fields),* }
            });
        }
    }
    let traced = schedules.iter().filter(|s| s.traced.function != Function::InverseKinematics);
    out.extend(traced.map(|s| wrapper(s, &ty, &path)));
    out.extend(inverse_kinematics(schedules, ik, &ty, &path));
    if let Some(fk) = schedules.iter().find(|s| s.traced.function == Function::ForwardKinematics) {
        let n = Literal::usize_unsuffixed(fk.traced.arg_lens[0]);
        out.extend(quote! {
            /// [`forward_kinematics`] as an `Isometry3` (rotation as a unit quaternion). The
            /// conversion rounds: the rotation matrix it gives back differs from the exact
            /// one by a few ulps (within 16·ε, 3.6e-15 for `f64`, tested); use `forward_kinematics`
            /// where the values must be the array function's bit for bit.
            #[must_use]
            #[inline]
            pub fn forward_kinematics_isometry(q: &SVector<#ty, #n>) -> Isometry3<#ty> {
                let pose = forward_kinematics(q);
                Isometry3::from_parts(pose.translation, UnitQuaternion::from_rotation_matrix(&pose.rotation))
            }
        });
    }
    out
}

/// `#[cfg(feature = "nalgebra")] pub mod na { … }`, with `pub mod f32`
/// inside when the module has `f32` functions.
pub fn module(schedules: &[Schedule], ik: bool, f32: bool) -> TokenStream {
    let f64_items = items(schedules, ik, Precision::F64, quote!(super));
    let f32_module = f32.then(|| {
        let items = items(schedules, ik, Precision::F32, quote!(super::super::f32));
        quote! {
            /// The `f32` functions over nalgebra types.
            pub mod f32 {
                #items
            }
        }
    });
    quote! {
        /// The same functions over nalgebra types (`SVector`, `SMatrix`,
        /// `IsometryMatrix3`), converting once and changing no value:
        /// matrices are indexed `(row, column)` exactly as the row-major
        /// arrays `[row][column]`.
        #[cfg(feature = "nalgebra")]
        #[allow(dead_code)]
        pub mod na {
            #f64_items
            #f32_module
        }
    }
}
