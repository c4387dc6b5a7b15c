//! Excitation trajectories and simulated recordings, for `kanegen excite`
//! ([`crate::excite`]), `kanegen simulate-recording` ([`crate::simulate`])
//! and the identification tests: a finite
//! Fourier series per joint (Swevers et al., *IEEE Trans. Robot. Autom.*
//! 13(5), 1997),
//!
//! `q_i(t) = q0_i + Σ_{l=1..L} a_il/(l ω) sin(l ω t) − b_il/(l ω) cos(l ω t)`,
//!
//! `q̇_i = Σ a_il cos(l ω t) + b_il sin(l ω t)`,
//! `q̈_i = Σ l ω (b_il cos(l ω t) − a_il sin(l ω t))`,
//!
//! periodic with period `2π/ω`, and the torques a robot needs along it
//! with Gaussian noise.

use kanegen_codegen::rng::SplitMix64;
use kanegen_codegen::{algo, MultiBody};
use std::io::Write;

/// A Fourier-series trajectory (rad, rad/s, rad/s²).
#[derive(Clone, Debug)]
pub struct Fourier {
    /// The fundamental `ω` (rad/s).
    pub omega: f64,
    /// The offsets `q0_i`.
    pub q0: Vec<f64>,
    /// `a_il` (rad/s), one vector of `L` per joint.
    pub a: Vec<Vec<f64>>,
    /// `b_il` (rad/s).
    pub b: Vec<Vec<f64>>,
}

impl Fourier {
    /// `n` joints, `harmonics` terms, fundamental `omega`; every `a_il`,
    /// `b_il` uniform in `±speed / (2 L)` (so `|q̇_i| ≤ speed`), every `q0_i`
    /// uniform in `±offset`; from `seed`. Joints in `hold` do not move.
    pub fn random(
        n: usize,
        harmonics: usize,
        omega: f64,
        speed: f64,
        offset: f64,
        seed: u64,
        hold: &[usize],
    ) -> Fourier {
        let mut rng = SplitMix64::new(seed);
        let c = speed / (2.0 * harmonics as f64);
        let q0 = rng.vec(n, offset);
        let mut coefficients = || -> Vec<Vec<f64>> {
            (0..n)
                .map(|i| (0..harmonics).map(|_| if hold.contains(&i) { 0.0 } else { rng.uniform(-c, c) }).collect())
                .collect()
        };
        let a = coefficients();
        let b = coefficients();
        Fourier { omega, q0, a, b }
    }

    /// `(q, q̇, q̈)` at time `t` (s).
    pub fn state(&self, t: f64) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let n = self.q0.len();
        let (mut q, mut qd, mut qdd) = (self.q0.clone(), vec![0.0; n], vec![0.0; n]);
        for i in 0..n {
            for (l, (a, b)) in self.a[i].iter().zip(&self.b[i]).enumerate() {
                let w = (l + 1) as f64 * self.omega;
                let (s, c) = (w * t).sin_cos();
                q[i] += (a * s - b * c) / w;
                qd[i] += a * c + b * s;
                qdd[i] += w * (b * c - a * s);
            }
        }
        (q, qd, qdd)
    }
}

/// The simulated arm of the end-to-end test and the timing data: the
/// UR10 with every body's ten parameters scaled by `1 + u`, `u` uniform in
/// ±20 % (a mass change with the centre of mass kept), a 2 kg box of
/// 10 cm edges centred 5 cm beyond the flange, and friction
/// `F_v = 2 + j` N·m·s/rad, `F_c = 4 + 1.5 j` N·m for joint j = 0..5.
pub fn perturbed_ur10(seed: u64) -> Result<MultiBody, kanegen_codegen::Error> {
    use kanegen_codegen::parameters::{box_payload, standard_parameters, with_payload};
    let mb = kanegen_codegen::Config::new(kanegen_codegen::Robot::ur10()).multibody()?;
    let mut rng = SplitMix64::new(seed);
    let mut pi = standard_parameters(&mb);
    for body in pi.chunks_mut(10) {
        let scale = 1.0 + rng.uniform(-0.2, 0.2);
        body.iter_mut().for_each(|p| *p *= scale);
    }
    // with_parameters takes 10 · dof values, which `pi` has.
    let mut truth = mb.with_parameters(&pi).unwrap_or(mb);
    let payload = box_payload(2.0, [0.1, 0.1, 0.1], [0.0, 0.0, 0.05]);
    let loaded = with_payload(&truth, &payload);
    for (b, inertia) in truth.bodies.iter_mut().zip(loaded) {
        b.inertia = inertia;
    }
    for (j, b) in truth.bodies.iter_mut().enumerate() {
        b.friction = kanegen_codegen::Friction { viscous: 2.0 + j as f64, coulomb: 4.0 + 1.5 * j as f64 };
    }
    Ok(truth)
}

/// A standard normal number (Box–Muller).
pub fn gaussian(rng: &mut SplitMix64) -> f64 {
    let u = 1.0 - rng.unit();
    let v = rng.unit();
    (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
}

/// The largest `|τ_i|` of `mb` (its [`algo::rnea`], friction included)
/// along `f` over `[0, duration]`, at `samples` times.
pub fn peak_torques(mb: &MultiBody, f: &Fourier, duration: f64, samples: usize) -> Vec<f64> {
    let mut peak = vec![0.0_f64; mb.dof()];
    for k in 0..samples {
        let (q, qd, qdd) = f.state(duration * k as f64 / samples.max(1) as f64);
        for (p, t) in peak.iter_mut().zip(algo::rnea(mb, &q, &qd, &qdd)) {
            *p = p.max(t.abs());
        }
    }
    peak
}

/// What [`record`] writes.
#[derive(Clone, Debug)]
pub struct Recording<'a> {
    /// The simulated robot.
    pub mb: &'a MultiBody,
    /// Its motion.
    pub trajectory: &'a Fourier,
    /// The number of samples.
    pub samples: usize,
    /// The time step (s).
    pub dt: f64,
    /// The standard deviation of the torque noise per joint (N·m or N).
    pub noise: Vec<f64>,
    /// The noise's seed.
    pub seed: u64,
    /// Write `qd1..qdN`, `qdd1..qddN` too (else only `t`, `q`, `tau`).
    pub full_state: bool,
}

/// Writes the recording as CSV: `t,q1..qN[,qd1..qdN,qdd1..qddN],tau1..tauN`,
/// `τ = rnea(q, q̇, q̈) + noise`, streamed row by row.
pub fn record(rec: &Recording, out: &mut impl Write) -> std::io::Result<()> {
    let n = rec.mb.dof();
    let mut header = vec!["t".to_string()];
    header.extend(crate::csv::numbered("q", n));
    if rec.full_state {
        header.extend(crate::csv::numbered("qd", n));
        header.extend(crate::csv::numbered("qdd", n));
    }
    header.extend(crate::csv::numbered("tau", n));
    writeln!(out, "{}", header.join(","))?;
    let mut rng = SplitMix64::new(rec.seed);
    let mut line = String::new();
    for k in 0..rec.samples {
        use std::fmt::Write as _;
        let t = k as f64 * rec.dt;
        let (q, qd, qdd) = rec.trajectory.state(t);
        let tau = algo::rnea(rec.mb, &q, &qd, &qdd);
        line.clear();
        let _ = write!(line, "{t}");
        let state = if rec.full_state { [&q[..], &qd[..], &qdd[..]].concat() } else { q.clone() };
        for v in state {
            let _ = write!(line, ",{v}");
        }
        for (i, v) in tau.iter().enumerate() {
            let _ = write!(line, ",{}", v + rec.noise[i] * gaussian(&mut rng));
        }
        writeln!(out, "{line}")?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_derivatives_are_those_of_q() {
        let f = Fourier::random(3, 5, 0.6, 1.5, 0.5, 7, &[2]);
        let (t, h) = (1.3, 1e-5);
        let (q, qd, qdd) = f.state(t);
        let (qp, qdp, _) = f.state(t + h);
        let (qm, qdm, _) = f.state(t - h);
        for i in 0..3 {
            assert!(((qp[i] - qm[i]) / (2.0 * h) - qd[i]).abs() < 1e-8, "qd{i}");
            assert!(((qdp[i] - qdm[i]) / (2.0 * h) - qdd[i]).abs() < 1e-8, "qdd{i}");
        }
        assert_eq!((qd[2], qdd[2]), (0.0, 0.0));
        assert_eq!(q[2], f.q0[2]);
    }
}
