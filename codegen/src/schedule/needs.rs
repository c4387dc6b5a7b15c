//! [`Needs`]: the helpers a scheduled function calls.

/// What a function needs from the module around it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Needs {
    /// Calls `sin_cos`.
    pub sin_cos: bool,
    /// Calls `sign` (Coulomb friction).
    pub sign: bool,
    /// Calls `atan2` and `sqrt` (inverse kinematics).
    pub atan2_sqrt: bool,
}

impl std::ops::BitOr for Needs {
    type Output = Needs;
    fn bitor(self, other: Needs) -> Needs {
        Needs {
            sin_cos: self.sin_cos || other.sin_cos,
            sign: self.sign || other.sign,
            atan2_sqrt: self.atan2_sqrt || other.atan2_sqrt,
        }
    }
}
