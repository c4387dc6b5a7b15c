//! The two engines behind one API: the recursive `f64` reference of
//! `kanegen-codegen` (any robot, no compiler), and the robot's generated C
//! compiled into a shared library ([`crate::compiled`]). Both fill one flat
//! output buffer per state, in the order of the function's parts
//! (row-major), so that the Python face is the same for both.

use crate::compiled::Library;
use crate::layout::output_len;
use kanegen_codegen::ik::{self, kernel};
use kanegen_codegen::{Function, MultiBody};
use std::sync::Arc;

/// Which engine computes.
#[derive(Clone)]
pub enum Engine {
    /// The recursive reference over `f64`.
    Reference,
    /// The generated C, compiled and loaded.
    Compiled(Arc<Library>),
}

impl Engine {
    /// The name Python reports (`"reference"`, `"compiled"`).
    pub fn name(&self) -> &'static str {
        match self {
            Engine::Reference => "reference",
            Engine::Compiled(_) => "compiled",
        }
    }

    /// `f` at one state: `args` one slice per argument (in the order of
    /// [`Function::args`], each of its length), `out` of [`output_len`].
    pub fn eval(&self, mb: &MultiBody, f: Function, args: &[&[f64]], out: &mut [f64]) {
        if let Engine::Compiled(lib) = self {
            if lib.call(f, args, out) {
                return;
            }
        }
        match f {
            Function::InverseKinematics => {
                let raw = f.reference(mb, args);
                let (slots, status) = ik::numeric::finish(mb, &raw);
                let n = mb.dof();
                for (k, slot) in slots.iter().enumerate() {
                    out[k * n..(k + 1) * n].copy_from_slice(slot);
                }
                for k in 0..ik::SLOTS {
                    out[ik::SLOTS * n + k] = f64::from(u8::from(status[k] == kernel::IK_VALID));
                    out[ik::SLOTS * n + ik::SLOTS + k] = f64::from(status[k]);
                }
            }
            _ => out.copy_from_slice(&f.reference(mb, args)),
        }
    }

    /// The joint vector nearest `seed` that puts the tip at `pose`, and
    /// whether there is one: for an arm of a closed-form family the valid
    /// slot of `inverse_kinematics` nearest `seed` (each revolute angle
    /// shifted by 2π toward it within the limits), else damped least
    /// squares from `seed` over this engine's `forward_kinematics` and
    /// `jacobian` (the generated module's `inverse_kinematics_near`).
    pub fn near(&self, mb: &MultiBody, pose: &[f64], seed: &[f64], out: &mut [f64]) -> bool {
        let n = mb.dof();
        if ik::classify(mb).geometry().is_some() {
            let mut raw = vec![0.0; output_len(Function::InverseKinematics, mb)];
            self.eval(mb, Function::InverseKinematics, &[pose], &mut raw);
            let slots: Vec<Vec<f64>> = raw[..ik::SLOTS * n].chunks(n.max(1)).map(<[f64]>::to_vec).collect();
            let status: Vec<u8> = raw[ik::SLOTS * n + ik::SLOTS..].iter().map(|s| *s as u8).collect();
            return match ik::numeric::nearest_of(mb, &slots, &status, seed) {
                Some(q) => {
                    out.copy_from_slice(&q);
                    true
                }
                None => {
                    out.copy_from_slice(seed);
                    false
                }
            };
        }
        let mut target = [[0.0; 4]; 4];
        for (k, v) in pose.iter().enumerate() {
            target[k / 4][k % 4] = *v;
        }
        let fk_len = output_len(Function::ForwardKinematics, mb);
        let fk = |x: &[f64], pose_out: &mut [[f64; 4]; 4]| {
            let mut flat = vec![0.0; fk_len];
            self.eval(mb, Function::ForwardKinematics, &[x], &mut flat);
            for (k, v) in flat.iter().enumerate() {
                pose_out[k / 4][k % 4] = *v;
            }
        };
        let jac = |x: &[f64], j: &mut [f64]| self.eval(mb, Function::Jacobian, &[x], j);
        let (lower, upper) = ik::numeric::limits(mb);
        let revolute = ik::numeric::revolute(mb);
        out.copy_from_slice(seed);
        let mut work = vec![0.0; 6 * n];
        let settings = kernel::DlsSettings::DEFAULT;
        let r = kernel::damped_least_squares(&fk, &jac, &target, out, &lower, &upper, &revolute, &mut work, &settings);
        r.converged
    }
}
