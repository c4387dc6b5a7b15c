//! TEMPORARY PLACEHOLDER
pub const KERNEL_SOURCE: &str = "pub struct DlsSettings; impl DlsSettings { pub const DEFAULT: DlsSettings = DlsSettings; } pub struct R { pub converged: bool } #[allow(clippy::too_many_arguments)] pub fn damped_least_squares(_f: &dyn Fn(&[Real], &mut [[Real; 4]; 4]), _j: &dyn Fn(&[Real], &mut [Real]), _p: &[[Real; 4]; 4], _q: &mut [Real], _l: &[Real], _u: &[Real], _w: &mut [Real], _s: &DlsSettings) -> R { let _ = sqrt(1.0); R { converged: false } }";
pub const DUPLICATE_TOLERANCE: f64 = 1e-9;
