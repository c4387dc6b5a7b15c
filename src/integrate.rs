//! Fixed-step integration of `ẋ = f(x, t)` for a state of any size `N`.

/// One classical fourth-order Runge–Kutta step of size `h` from `x` at
/// time `t`:
///
/// ```text
/// k₁ = f(x, t)
/// k₂ = f(x + h/2 k₁, t + h/2)
/// k₃ = f(x + h/2 k₂, t + h/2)
/// k₄ = f(x + h k₃, t + h)
/// x(t + h) ≈ x + h/6 (k₁ + 2k₂ + 2k₃ + k₄)
/// ```
///
/// The local error is O(h⁵), the global error over a fixed interval O(h⁴).
/// `x` and `f` carry whatever units the state has (`f` in state units per
/// unit of `t`); `h` is in units of `t`. The first error of `f` ends the
/// step and is returned.
pub fn rk4_step<const N: usize, E>(
    mut f: impl FnMut(&[f64; N], f64) -> Result<[f64; N], E>,
    x: &[f64; N],
    t: f64,
    h: f64,
) -> Result<[f64; N], E> {
    let axpy = |a: f64, k: &[f64; N]| -> [f64; N] { std::array::from_fn(|i| x[i] + a * k[i]) };
    let k1 = f(x, t)?;
    let k2 = f(&axpy(h / 2.0, &k1), t + h / 2.0)?;
    let k3 = f(&axpy(h / 2.0, &k2), t + h / 2.0)?;
    let k4 = f(&axpy(h, &k3), t + h)?;
    Ok(std::array::from_fn(|i| x[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `ẋ = −x` from 1 for 1 s: e⁻¹ with a global error O(h⁴).
    #[test]
    fn decays_exponentially_to_fourth_order() {
        let error = |steps: usize| {
            let h = 1.0 / steps as f64;
            let mut x = [1.0];
            for s in 0..steps {
                x = rk4_step(|x, _| Ok::<_, ()>([-x[0]]), &x, s as f64 * h, h).unwrap();
            }
            (x[0] - (-1.0_f64).exp()).abs()
        };
        let (coarse, fine) = (error(10), error(20));
        assert!(coarse < 1e-6, "{coarse:e}");
        // Halving h divides the error by about 2⁴ = 16.
        assert!((coarse / fine - 16.0).abs() < 1.0, "{}", coarse / fine);
    }

    #[test]
    fn passes_the_time_and_the_error_on() {
        let mut times = Vec::new();
        let x = rk4_step(
            |_, t| {
                times.push(t);
                Ok::<_, ()>([1.0, t])
            },
            &[0.0, 0.0],
            2.0,
            0.5,
        )
        .unwrap();
        assert_eq!(times, [2.0, 2.25, 2.25, 2.5]);
        // ẋ₀ = 1, ẋ₁ = t: exact for both.
        assert!((x[0] - 0.5).abs() < 1e-15 && (x[1] - (2.5 * 2.5 - 2.0 * 2.0) / 2.0).abs() < 1e-15, "{x:?}");
        assert_eq!(rk4_step(|_, _| Err::<[f64; 1], _>("no"), &[0.0], 0.0, 1.0), Err("no"));
    }
}
