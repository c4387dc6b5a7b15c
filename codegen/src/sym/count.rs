//! What generated code costs: [`OpCount`], as [`super::Graph::op_count`]
//! counts it.

/// Operation counts of generated code. A `sin` and a `cos` of the same
/// argument count as one `sin_cos`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct OpCount {
    /// Additions and subtractions.
    pub add: usize,
    /// Multiplications.
    pub mul: usize,
    /// Negations.
    pub neg: usize,
    /// Divisions.
    pub div: usize,
    /// Sine/cosine pairs (or lone sines or cosines).
    pub sin_cos: usize,
    /// Branch-free signs, `(x > 0) − (x < 0)` (Coulomb friction).
    pub sign: usize,
    /// Square roots (inverse kinematics).
    pub sqrt: usize,
    /// Arc tangents `atan2` (inverse kinematics).
    pub atan2: usize,
    /// How many of the `mul` and `add` pairs are printed as one fused
    /// multiply–add (each is counted in both): 0 unless
    /// [`Config::fused_multiply_add`](crate::Config::fused_multiply_add).
    pub fma: usize,
}

impl OpCount {
    /// All arithmetic operations: add + mul + neg + div.
    pub fn arithmetic(&self) -> usize {
        self.add + self.mul + self.neg + self.div
    }
}

/// `64 mul, 34 add, 4 neg, 0 div, 0 sqrt, 6 sin_cos`, then `, 2 sign` only
/// when there are signs (a robot with Coulomb friction) and `, 8 atan2`
/// only when there are arc tangents (inverse kinematics), and `(141 mul +
/// add pairs fused)` only with fused multiply–adds.
impl std::fmt::Display for OpCount {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} mul, {} add, {} neg, {} div, {} sqrt, {} sin_cos",
            self.mul, self.add, self.neg, self.div, self.sqrt, self.sin_cos
        )?;
        if self.sign > 0 {
            write!(f, ", {} sign", self.sign)?;
        }
        if self.atan2 > 0 {
            write!(f, ", {} atan2", self.atan2)?;
        }
        if self.fma > 0 {
            write!(f, " ({} mul + add pairs fused)", self.fma)?;
        }
        Ok(())
    }
}
