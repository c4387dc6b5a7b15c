//! TEMPORARY PLACEHOLDER (lead's tree only, never committed): the API the ik-analytic
//! and ik-numeric branches provide, so the printers compile before they merge.
use crate::multibody::MultiBody;
use crate::scalar::Scalar;
pub mod kernel;
pub const SLOTS: usize = 8;
pub const ANGLE_TOLERANCE: f64 = 1e-8;
#[derive(Clone, Debug)]
pub struct Geometry;
#[derive(Clone, Debug)]
pub enum Family {
    ThreeParallel,
    SphericalWrist,
    Numeric { reason: String },
}
#[derive(Clone, Debug)]
pub struct Classification {
    pub family: Family,
}
impl Classification {
    pub fn summary(&self) -> String {
        "inverse kinematics: numeric (placeholder)".into()
    }
    pub fn name(&self) -> &'static str {
        "numeric"
    }
    pub fn geometry(&self) -> Option<&Geometry> {
        None
    }
    pub fn slot_doc(&self) -> String {
        String::new()
    }
}
pub fn classify(_mb: &MultiBody) -> Classification {
    Classification { family: Family::Numeric { reason: "placeholder".into() } }
}
pub fn closed_form<S: Scalar>(_g: &Geometry, _pose: &[S]) -> Vec<S> {
    Vec::new()
}
