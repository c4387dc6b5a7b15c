//! `kanegen simulate-recording ROBOT --trajectory FILE --out recorded.csv`:
//! a synthetic recording for identification, for any arm.
//!
//! The true robot is the description's, with each body's ten parameters
//! scaled by `1 + u`, `u` uniform in `±perturb %` (seeded; a positive
//! scale keeps every body physical), a payload rigidly fixed to the tip
//! (`--payload m,cx,cy,cz`, a point mass at `c` in the tip frame, or the
//! ten standard parameters about the tip frame's origin), and
//! `--friction FV,FC` on every joint (N·m·s/rad, N·m; else the
//! description's). The torques are that robot's inverse dynamics
//! ([`algo::rnea`], friction and armature included) along the trajectory
//! (its `q̇`, `q̈` if given, else the `torques` tool's differentiating fit),
//! plus Gaussian noise of standard deviation `--noise` % of each joint's
//! noise-free torque range (max − min), seeded. `--truth FILE.toml` writes
//! the true parameters in the `identified.toml` format, so that an
//! identification can be compared with them, or generated from.

use crate::error::Error;
use crate::identified::{BaseValue, BodyParameters, Identified, JointFriction};
use crate::identify::excitation::gaussian;
use kanegen_codegen::parameters::base::BaseParameters;
use kanegen_codegen::parameters::{standard_parameters, with_payload};
use kanegen_codegen::rng::SplitMix64;
use kanegen_codegen::{algo, Friction, MultiBody};
use std::fmt::Write as _;
use std::path::PathBuf;

/// `kanegen simulate-recording`'s options.
#[derive(Clone, Debug, clap::Args)]
pub struct Args {
    /// The robot description: `.toml` or `.urdf`.
    pub robot: PathBuf,
    /// The tip link (as for `generate`).
    #[arg(long)]
    pub tip: Option<String>,
    /// Lock a joint at a position (rad or m); repeatable.
    #[arg(long, value_name = "JOINT=VALUE")]
    pub lock: Vec<String>,
    /// The trajectory CSV (`t,q1..qN`, optionally `qd*`, `qdd*`), e.g. from `kanegen excite`.
    #[arg(long)]
    pub trajectory: PathBuf,
    /// A payload at the tip: `m,cx,cy,cz` (kg, m; a point mass) or ten standard parameters.
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    pub payload: Vec<f64>,
    /// Viscous and Coulomb friction of every joint, `FV,FC` (default: the description's).
    #[arg(long, value_delimiter = ',')]
    pub friction: Vec<f64>,
    /// Torque noise: standard deviation in % of each joint's torque range.
    #[arg(long, default_value_t = 1.0)]
    pub noise: f64,
    /// Scale each body's parameters by a seeded 1 ± u, |u| ≤ this %.
    #[arg(long, default_value_t = 0.0)]
    pub perturb: f64,
    /// The seed of the perturbation and the noise.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Also write `qd1..qdN`, `qdd1..qddN` (else `t, q, tau` only, as most logs are).
    #[arg(long)]
    pub full_state: bool,
    /// Write the true parameters here (the `identified.toml` format).
    #[arg(long)]
    pub truth: Option<PathBuf>,
    /// The recording CSV.
    #[arg(long)]
    pub out: PathBuf,
}

/// A payload's ten parameters from `--payload` (4 or 10 numbers).
pub fn payload(values: &[f64]) -> Result<Option<[f64; 10]>, Error> {
    if values.iter().any(|v| !v.is_finite()) {
        return Err(Error::Option(format!("--payload: every number must be finite: {values:?}")));
    }
    match *values {
        [] => Ok(None),
        [m, cx, cy, cz] => {
            if m < 0.0 {
                return Err(Error::Option(format!("--payload: mass {m} kg is negative")));
            }
            Ok(Some([
                m,
                m * cx,
                m * cy,
                m * cz,
                m * (cy * cy + cz * cz),
                -m * cx * cy,
                -m * cx * cz,
                m * (cx * cx + cz * cz),
                -m * cy * cz,
                m * (cx * cx + cy * cy),
            ]))
        }
        _ if values.len() == 10 => {
            let p: [f64; 10] = std::array::from_fn(|k| values[k]);
            let d = crate::consistency::scaling(crate::consistency::scale(&p, 1e-6));
            match crate::consistency::smallest_scaled_eigenvalue(&crate::consistency::pseudo_inertia(&p), &d) {
                Some(e) if e >= -crate::consistency::TOLERANCE && p[0] >= 0.0 => Ok(Some(p)),
                _ => Err(Error::Option(format!(
                    "--payload {values:?}: no rigid body has these parameters (its pseudo-inertia is not positive semi-definite)"
                ))),
            }
        }
        _ => Err(Error::Option(format!(
            "--payload takes 4 numbers (m,cx,cy,cz) or 10 standard parameters, not {}",
            values.len()
        ))),
    }
}

/// The true robot of `args` (see the module docs).
pub fn truth(mb: &MultiBody, args: &Args) -> Result<MultiBody, Error> {
    let mut rng = SplitMix64::new(args.seed);
    let mut pi = standard_parameters(mb);
    let u = args.perturb / 100.0;
    if !(u.is_finite() && (0.0..1.0).contains(&u)) {
        return Err(Error::Option(format!("--perturb must be in [0, 100) %, not {}", args.perturb)));
    }
    for body in pi.chunks_mut(10) {
        let scale = 1.0 + rng.uniform(-u, u);
        body.iter_mut().for_each(|p| *p *= scale);
    }
    let mut out = mb.with_parameters(&pi).unwrap_or_else(|| mb.clone());
    if let Some(p) = payload(&args.payload)? {
        let loaded = with_payload(&out, &p);
        for (b, inertia) in out.bodies.iter_mut().zip(loaded) {
            b.inertia = inertia;
        }
    }
    match *args.friction {
        [] => {}
        [fv, fc] if fv.is_finite() && fc.is_finite() && fv >= 0.0 && fc >= 0.0 => {
            out.bodies.iter_mut().for_each(|b| b.friction = Friction { viscous: fv, coulomb: fc });
        }
        _ => {
            return Err(Error::Option(format!(
                "--friction takes two finite numbers ≥ 0, FV,FC (N·m·s/rad, N·m), not {:?}",
                args.friction
            )))
        }
    }
    Ok(out)
}

/// The `identified.toml` of the true robot `truth` (σ = 0).
pub fn truth_file(truth: &MultiBody, args: &Args) -> Identified {
    let base = BaseParameters::of(truth);
    let pi = standard_parameters(truth);
    let values = base.of_parameters(&pi);
    Identified {
        robot: truth.name.clone(),
        tip: args.tip.clone(),
        lock: args.lock.clone(),
        fit: Some("consistent".into()),
        base: base
            .names
            .iter()
            .zip(values)
            .map(|(name, value)| BaseValue { name: name.clone(), value, sigma_percent: 0.0 })
            .collect(),
        body: truth.bodies.iter().zip(pi.chunks(10)).map(|(b, p)| BodyParameters::of(&b.name, p)).collect(),
        friction: truth
            .bodies
            .iter()
            .map(|b| JointFriction { joint: b.name.clone(), viscous: b.friction.viscous, coulomb: b.friction.coulomb })
            .collect(),
    }
}

/// Runs `simulate-recording`: writes the recording (and the truth), atomically.
pub fn run(args: &Args) -> Result<String, Error> {
    if !(args.noise.is_finite() && args.noise >= 0.0) {
        return Err(Error::Option(format!("--noise must be ≥ 0 %, not {}", args.noise)));
    }
    crate::output::check_file(&args.out, Some(&args.trajectory))?;
    if let Some(t) = &args.truth {
        if t.extension().is_none_or(|e| e != "toml") {
            return Err(Error::Option(format!("--truth {}: give a file ending in .toml", t.display())));
        }
        crate::output::check_file(t, Some(&args.trajectory))?;
    }
    let shown = if args.friction.is_empty() { crate::robot::Shown::All } else { crate::robot::Shown::NoFriction };
    let mb = crate::robot::load(&args.robot, args.tip.as_deref(), &args.lock, shown)?;
    let truth = truth(&mb, args)?;
    let table = crate::csv::read_selected(&args.trajectory, crate::trajectory::is_trajectory_column)?;
    let tr = crate::trajectory::from_table(&table, None, mb.dof(), &mb.name)?;
    let n = mb.dof();
    let tau: Vec<Vec<f64>> = (0..tr.t.len()).map(|k| algo::rnea(&truth, &tr.q[k], &tr.qd[k], &tr.qdd[k])).collect();
    let sigma: Vec<f64> = (0..n)
        .map(|j| {
            let (lo, hi) = tau.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), t| (l.min(t[j]), h.max(t[j])));
            args.noise / 100.0 * (hi - lo)
        })
        .collect();
    let mut rng = SplitMix64::new(args.seed.wrapping_add(0x5eed));
    let mut header = vec!["t".to_string()];
    header.extend(crate::csv::numbered("q", n));
    if args.full_state {
        header.extend(crate::csv::numbered("qd", n));
        header.extend(crate::csv::numbered("qdd", n));
    }
    header.extend(crate::csv::numbered("tau", n));
    let mut text = header.join(",");
    text.push('\n');
    for k in 0..tr.t.len() {
        let _ = write!(text, "{}", tr.t[k]);
        let state: Vec<&f64> = if args.full_state {
            tr.q[k].iter().chain(&tr.qd[k]).chain(&tr.qdd[k]).collect()
        } else {
            tr.q[k].iter().collect()
        };
        for v in state {
            let _ = write!(text, ",{v}");
        }
        for j in 0..n {
            let _ = write!(text, ",{}", tau[k][j] + sigma[j] * gaussian(&mut rng));
        }
        text.push('\n');
    }
    kanegen_codegen::write_atomic(&args.out, text.as_bytes()).map_err(Error::io(&args.out))?;
    // The truth after the recording; if it cannot be written, neither is kept.
    if let Some(path) = &args.truth {
        let body = truth_file(&truth, args)
            .to_toml()
            .map_err(|e| Error::Option(format!("{}: cannot write the truth as TOML: {e}", path.display())))?;
        if let Err(e) = kanegen_codegen::write_atomic(path, body.as_bytes()) {
            let _ = std::fs::remove_file(&args.out);
            return Err(Error::io(path)(e));
        }
    }
    let mut s = String::new();
    let _ = writeln!(
        s,
        "simulated `{}`: {} samples; bodies scaled within ±{} %, payload {}, torque noise {} % of each joint's range (σ = [{}]), seed {}",
        mb.name,
        tr.t.len(),
        args.perturb,
        if args.payload.is_empty() { "none".to_string() } else { format!("{:?}", args.payload) },
        args.noise,
        sigma.iter().map(|s| format!("{s:.3}")).collect::<Vec<_>>().join(", "),
        args.seed
    );
    if let Some(p) = &args.truth {
        let _ = writeln!(s, "wrote {}", p.display());
    }
    let _ = writeln!(s, "wrote {}", args.out.display());
    Ok(s)
}
