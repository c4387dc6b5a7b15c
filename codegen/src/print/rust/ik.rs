//! The inverse-kinematics items of a module: `IkStatus`, `IkSolutions`
//! and `inverse_kinematics` around the traced closed form (its slots'
//! angles and reach flags, printed as `inverse_kinematics_closed_form`), and
//! `inverse_kinematics_near` for every arm, over the shared loops of
//! `ik/kernel_body.rs` (limits, statuses, the nearest slot, damped least
//! squares), which are printed into the module as `mod ik_kernel`.

use super::Precision;
use crate::ik::kernel::KERNEL_SOURCE;
use crate::print::ModelConstants;
use crate::schedule::Schedule;
use crate::trace::Function;
use proc_macro2::{Literal, TokenStream};
use quote::quote;

/// Whether `schedules` hold what `inverse_kinematics_near` calls: the closed
/// form, or `forward_kinematics` and `jacobian` for the numeric solver.
fn has(schedules: &[Schedule], f: Function) -> bool {
    schedules.iter().any(|s| s.traced.function == f)
}

/// The module's IK items in precision `prec`, or nothing if the model has
/// no IK ([`ModelConstants::ik`]) or lacks the functions it needs.
pub(super) fn items(model: &ModelConstants, schedules: &[Schedule], prec: Precision) -> TokenStream {
    let Some(ik) = &model.ik else { return TokenStream::new() };
    let closed = has(schedules, Function::InverseKinematics);
    let numeric = has(schedules, Function::ForwardKinematics) && has(schedules, Function::Jacobian);
    if !closed && !numeric {
        return TokenStream::new();
    }
    let ty = prec.ty();
    let lit = |v: f64| prec.literal_tokens(v);
    let n = Literal::usize_unsuffixed(model.joints.len());
    let lower = model.joints.iter().map(|j| lit(j.position[0]));
    let upper = model.joints.iter().map(|j| lit(j.position[1]));
    let revolute = model.joints.iter().map(|j| j.revolute);
    let mut kernel: syn::File = match syn::parse_str(KERNEL_SOURCE) {
        Ok(file) => file,
        Err(_) => return TokenStream::new(),
    };
    // `#[inline]`, as every generated function: compiled where it is called.
    for item in &mut kernel.items {
        if let syn::Item::Fn(f) = item {
            f.attrs.push(syn::parse_quote!(#[inline]));
        }
    }
    let kernel_items = &kernel.items;
    let family = ik.family;
    let summary = format!(" {}", ik.summary);
    let mut out = quote! {
        /// The inverse-kinematics family kanegen found for this arm, and so how
        /// `inverse_kinematics_near` solves (`"numeric"`: damped least squares).
        #[allow(dead_code)]
        pub const IK_FAMILY: &str = #family;
        /// Lower position limits (rad; m), as `POSITION_LIMITS`, in this precision.
        #[allow(clippy::approx_constant, clippy::excessive_precision, dead_code)]
        const IK_LOWER: [#ty; #n] = [#(#lower),*];
        /// Upper position limits (rad; m), as `POSITION_LIMITS`, in this precision.
        #[allow(clippy::approx_constant, clippy::excessive_precision, dead_code)]
        const IK_UPPER: [#ty; #n] = [#(#upper),*];
        /// Which joints are revolute (shifted by 2π into their limits) and which prismatic.
        #[allow(dead_code)]
        const IK_REVOLUTE: [bool; #n] = [#(#revolute),*];
        /// The loops of inverse kinematics (kanegen's `ik/kernel_body.rs`): limits,
        /// statuses, the nearest solution and damped least squares.
        #[allow(dead_code, clippy::all)]
        mod ik_kernel {
            use super::sqrt;
            type Real = #ty;
            #(#kernel_items)*
        }
    };
    if closed {
        let slots = format!(" {}", ik.slots);
        out.extend(quote! {
            /// What one slot of [`IkSolutions`] holds.
            #[repr(u8)]
            #[derive(Clone, Copy, Debug, PartialEq, Eq)]
            #[allow(dead_code)]
            pub enum IkStatus {
                /// A solution within the limits.
                Valid = 0,
                /// The pose is out of this branch's reach: the angles are its closest approach (finite).
                Unreachable = 1,
                /// A solution, but some angle fits no 2π shift into its limits (it is in [−π, π]).
                OutsideLimits = 2,
                /// The same angles as an earlier valid slot (a straight elbow, a wrist at 0).
                Duplicate = 3,
            }

            /// Every solution of [`inverse_kinematics`], one fixed branch per slot.
            #[doc = ""]
            #[doc = #summary]
            #[doc = ""]
            #[doc = #slots]
            #[derive(Clone, Copy, Debug, PartialEq)]
            #[allow(dead_code)]
            pub struct IkSolutions {
                /// The joint angles of each slot (rad; m), each revolute one shifted by the
                /// multiple of 2π nearest 0 that puts it within its limits.
                pub q: [[#ty; #n]; 8],
                /// `valid[k] == (status[k] == IkStatus::Valid)`.
                pub valid: [bool; 8],
                /// What each slot holds.
                pub status: [IkStatus; 8],
            }

            /// Inverse kinematics in closed form: every joint vector that puts the tip at `pose`
            /// (row-major, as `forward_kinematics` returns it; m), one fixed branch per slot
            /// ([`IkSolutions`]). No branch in the solution, no allocation, no panic; a rotation
            /// that is not orthonormal is used as given.
            #[must_use]
            #[inline]
            #[allow(dead_code)]
            pub fn inverse_kinematics(pose: &[[#ty; 4]; 4]) -> IkSolutions {
                let (mut q, reach) = inverse_kinematics_closed_form(pose);
                let codes = ik_kernel::statuses_of(
                    &mut q,
                    &reach,
                    &IK_LOWER,
                    &IK_UPPER,
                    &IK_REVOLUTE,
                    ik_kernel::IK_DUPLICATE_TOLERANCE,
                );
                let status = codes.map(|c| match c {
                    0 => IkStatus::Valid,
                    1 => IkStatus::Unreachable,
                    2 => IkStatus::OutsideLimits,
                    _ => IkStatus::Duplicate,
                });
                IkSolutions { q, valid: status.map(|s| s == IkStatus::Valid), status }
            }

            /// The valid solution of [`inverse_kinematics`] nearest `q` (rad; m), each revolute
            /// angle shifted by a multiple of 2π to lie nearest `q`'s within its limits, and
            /// whether there is one (`q` itself if not).
            #[must_use]
            #[inline]
            #[allow(dead_code)]
            pub fn inverse_kinematics_near(pose: &[[#ty; 4]; 4], q: &[#ty; #n]) -> ([#ty; #n], bool) {
                let s = inverse_kinematics(pose);
                let codes = s.status.map(|c| c as u8);
                ik_kernel::nearest_of(&s.q, &codes, q, &IK_LOWER, &IK_UPPER, &IK_REVOLUTE)
            }
        });
    } else {
        out.extend(quote! {
            /// Inverse kinematics by damped least squares on `forward_kinematics` and `jacobian`,
            /// seeded at `q` (rad; m): the joint vector whose tip pose is nearest `pose` within
            /// the limits, and whether its residual is within the tolerance (this arm has no
            /// closed form: see `IK_FAMILY`). A fixed iteration cap, no allocation, no panic.
            #[must_use]
            #[inline]
            #[allow(dead_code)]
            pub fn inverse_kinematics_near(pose: &[[#ty; 4]; 4], q: &[#ty; #n]) -> ([#ty; #n], bool) {
                // The kernel's slices as this module's arrays (no panic on a short slice).
                let array = |x: &[#ty]| {
                    let mut a = [0.0; #n];
                    for (d, s) in a.iter_mut().zip(x) {
                        *d = *s;
                    }
                    a
                };
                let fk = |x: &[#ty], out: &mut [[#ty; 4]; 4]| *out = forward_kinematics(&array(x));
                let jac = |x: &[#ty], out: &mut [#ty]| {
                    for (d, s) in out.iter_mut().zip(jacobian(&array(x)).as_flattened()) {
                        *d = *s;
                    }
                };
                let mut x = *q;
                let mut work = [0.0; 6 * #n];
                let r = ik_kernel::damped_least_squares(
                    &fk,
                    &jac,
                    pose,
                    &mut x,
                    &IK_LOWER,
                    &IK_UPPER,
                    &IK_REVOLUTE,
                    &mut work,
                    &ik_kernel::DlsSettings::DEFAULT,
                );
                (x, r.converged)
            }
        });
    }
    out
}
