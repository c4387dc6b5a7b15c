//! `identified.toml`: what `kanegen identify` found, read back by
//! `torques --parameters` and `generate --parameters`.
//!
//! # Format
//!
//! ```toml
//! robot = "ur10"                      # the robot's name in its description
//! tip = "tool0"                       # only if identified with --tip
//! lock = ["gripper=0.0"]              # only if identified with --lock
//! fit = "consistent"                  # or "unconstrained" (--unconstrained)
//!
//! [[base]]                            # every base parameter, in order
//! name = "Izz1 + Iyy2 + …"            # exactly BaseParameters::names
//! value = 1.2345                      # kg, kg·m or kg·m² (by its terms)
//! sigma_percent = 0.12                # relative standard deviation, %
//!
//! [[body]]                            # per moving joint's body, in order,
//! joint = "base"                      # with fit = "consistent": its full
//! mass = 7.3                          # standard parameters, kg
//! first_moment = [0.15, 0.0, 0.19]    # m·c, kg·m, in its link frame
//! inertia = [0.1, 0.0, -0.01, 0.1, 0.0, 0.03]  # Ixx Ixy Ixz Iyy Iyz Izz, kg·m², about the frame's origin
//!
//! [[friction]]                        # per moving joint, in order, when
//! joint = "base"                      # identified with --friction
//! viscous = 3.1                       # F_v, N·m·s/rad (N·s/m)
//! coulomb = 7.9                       # F_c, N·m (N)
//! ```
//!
//! The base parameters are those of [`BaseParameters::of`] for the robot as
//! loaded (with its locks): their names, count and order must match, and
//! so must the joint names of the bodies and the friction. With `[[body]]`
//! entries the file's model is those bodies (whose base parameters must be
//! the `[[base]]` values, `K π = π_B`, to 1e-9); without them,
//! [`Identified::model`] turns the base parameters into standard
//! parameters, `π = BaseParameters::standard_of(π_B)` (so that `Y π = Y_b
//! π_B` for every state).
//!
//! # Checks before use
//!
//! [`load`] refuses a model that no physical robot has
//! ([`crate::consistency`]): with `[[body]]` entries, a body whose
//! pseudo-inertia is not positive semi-definite (named); for every file, a
//! mass matrix that is not positive definite at one of 1,000 seeded poses
//! within the limits (named, with its smallest eigenvalue; for a file of
//! base parameters only this is necessary, not sufficient); and a negative
//! friction or armature (the joint named).
//! `--allow-inconsistent` uses it anyway, with a warning on stderr.

use crate::consistency::{self, Inconsistency};
use kanegen_codegen::parameters::base::BaseParameters;
use kanegen_codegen::{Friction, MultiBody};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// One base parameter.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BaseValue {
    /// Its combination of standard parameters ([`BaseParameters::names`]).
    pub name: String,
    /// Its identified value.
    pub value: f64,
    /// Its relative standard deviation `100 σ / |value|` (%).
    pub sigma_percent: f64,
}

/// One joint's identified friction.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JointFriction {
    /// The joint's name.
    pub joint: String,
    /// `F_v` (N·m·s/rad; N·s/m).
    pub viscous: f64,
    /// `F_c` (N·m; N).
    pub coulomb: f64,
}

/// One body's ten standard parameters ([`kanegen_codegen::parameters`]).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BodyParameters {
    /// The body's joint.
    pub joint: String,
    /// `m` (kg).
    pub mass: f64,
    /// `m·c` (kg·m), in the body's link frame.
    pub first_moment: [f64; 3],
    /// `[Ixx, Ixy, Ixz, Iyy, Iyz, Izz]` (kg·m²) about the link frame's origin.
    pub inertia: [f64; 6],
}

impl BodyParameters {
    /// The body's ten parameters `[m, mx, my, mz, Ixx, Ixy, Ixz, Iyy, Iyz, Izz]`.
    pub fn parameters(&self) -> [f64; 10] {
        let (h, i) = (self.first_moment, self.inertia);
        [self.mass, h[0], h[1], h[2], i[0], i[1], i[2], i[3], i[4], i[5]]
    }

    /// The entry of the body of joint `joint` with parameters `p`.
    pub fn of(joint: &str, p: &[f64]) -> BodyParameters {
        BodyParameters {
            joint: joint.to_string(),
            mass: p[0],
            first_moment: [p[1], p[2], p[3]],
            inertia: [p[4], p[5], p[6], p[7], p[8], p[9]],
        }
    }
}

/// The contents of an `identified.toml`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Identified {
    /// The robot's name.
    pub robot: String,
    /// The `--tip` it was identified with, if any.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tip: Option<String>,
    /// The `--lock JOINT=VALUE`s it was identified with, in order.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub lock: Vec<String>,
    /// How the parameters were fitted: `consistent` (with `[[body]]`
    /// entries) or `unconstrained` (base parameters only); absent in files
    /// from before the consistent fit.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fit: Option<String>,
    /// The base parameters, in order.
    pub base: Vec<BaseValue>,
    /// Every body's full standard parameters, from the consistent fit.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub body: Vec<BodyParameters>,
    /// The friction per joint, when identified.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub friction: Vec<JointFriction>,
}

/// A robot's model from an identified file.
#[derive(Clone, Debug)]
pub struct Model {
    /// Standard parameters with the identified base parameters
    /// ([`BaseParameters::standard_of`]).
    pub standard: Vec<f64>,
    /// The identified friction per joint, if the file has it.
    pub friction: Option<Vec<Friction>>,
    /// Whether `standard` is the file's own full parameters (`[[body]]`),
    /// rather than standard parameters made from base parameters.
    pub full: bool,
}

/// Why an identified file cannot be used.
#[derive(Debug, thiserror::Error)]
pub enum IdentifiedError {
    /// The file could not be read.
    #[error("{path}: cannot read: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// The file is not valid TOML of this format (a robot description
    /// given by mistake, say): the message says which file was expected.
    #[error(
        "{path}: {message}\n  expected the identified.toml that `kanegen identify` writes (robot = \"NAME\", then \
         [[base]] entries of name, value and sigma_percent), not a robot description"
    )]
    Syntax {
        /// The file.
        path: PathBuf,
        /// The parser's message (with line and column).
        message: String,
    },
    /// The file does not fit the robot.
    #[error("{path}: {message}")]
    Mismatch {
        /// The file.
        path: PathBuf,
        /// What does not fit.
        message: String,
    },
    /// The parameters are not a physical robot's.
    #[error("{path}: {source}; refused (--allow-inconsistent uses it anyway)")]
    Inconsistent {
        /// The file.
        path: PathBuf,
        /// What is impossible.
        source: Inconsistency,
    },
}

impl Identified {
    /// Checks that the file is used with the `--tip` and `--lock`s it was
    /// identified with (locks compared as joint and value): a joint locked
    /// elsewhere moves the base parameters' values even when their names
    /// agree.
    pub fn check_options(&self, path: &Path, tip: Option<&str>, lock: &[String]) -> Result<(), IdentifiedError> {
        let mismatch = |message: String| IdentifiedError::Mismatch { path: path.to_path_buf(), message };
        if self.tip.as_deref() != tip {
            return Err(mismatch(format!(
                "identified with tip {}, but used with tip {}",
                self.tip.as_deref().map_or("(none)".to_string(), |t| format!("`{t}`")),
                tip.map_or("(none)".to_string(), |t| format!("`{t}`"))
            )));
        }
        let parse = |ls: &[String]| -> Vec<Option<(String, f64)>> {
            ls.iter().map(|l| crate::lock::parse_lock(l).ok()).collect()
        };
        if parse(&self.lock) != parse(lock) {
            return Err(mismatch(format!(
                "identified with locks [{}], but used with [{}]",
                self.lock.join(", "),
                lock.join(", ")
            )));
        }
        Ok(())
    }

    /// The TOML text, after a comment block that gives the units.
    pub fn to_toml(&self) -> Result<String, toml::ser::Error> {
        Ok(format!("{HEADER}{}", toml::to_string(self)?))
    }

    /// Reads an identified file.
    pub fn read(path: &Path) -> Result<Identified, IdentifiedError> {
        let text =
            std::fs::read_to_string(path).map_err(|source| IdentifiedError::Io { path: path.to_path_buf(), source })?;
        Identified::parse(path, &text)
    }

    /// Parses identified-file text (`path` names it in errors).
    pub fn parse(path: &Path, text: &str) -> Result<Identified, IdentifiedError> {
        toml::from_str(text).map_err(|e| IdentifiedError::Syntax {
            path: path.to_path_buf(),
            message: e.to_string().trim_end().replace('\n', "\n  "),
        })
    }

    /// Checks the file against the robot `mb` (its name, the base
    /// parameters' names in order and count, the friction's joints, every
    /// value finite) and returns the model it gives.
    pub fn model(&self, path: &Path, mb: &MultiBody) -> Result<Model, IdentifiedError> {
        let bad = |message: String| IdentifiedError::Mismatch { path: path.to_path_buf(), message };
        if self.robot != mb.name {
            return Err(bad(format!(
                "identified for the robot `{}`, but the robot given is `{}`",
                self.robot, mb.name
            )));
        }
        let base = BaseParameters::of(mb);
        if self.base.len() != base.len() {
            return Err(bad(format!(
                "{} base parameters, but the robot `{}` has {} (as loaded, with its locks)",
                self.base.len(),
                mb.name,
                base.len()
            )));
        }
        for (k, (entry, name)) in self.base.iter().zip(&base.names).enumerate() {
            if entry.name != *name {
                return Err(bad(format!(
                    "base parameter {}: the file names it `{}`, the robot's is `{name}`",
                    k + 1,
                    entry.name
                )));
            }
            if !entry.value.is_finite() {
                return Err(bad(format!("base parameter {} (`{name}`): value {} is not finite", k + 1, entry.value)));
            }
        }
        let friction = if self.friction.is_empty() {
            None
        } else {
            if self.friction.len() != mb.dof() {
                return Err(bad(format!(
                    "friction of {} joints, but the robot `{}` has {} moving joints",
                    self.friction.len(),
                    mb.name,
                    mb.dof()
                )));
            }
            for (f, b) in self.friction.iter().zip(&mb.bodies) {
                if f.joint != b.name {
                    return Err(bad(format!("friction of joint `{}` where the robot has `{}`", f.joint, b.name)));
                }
                if !f.viscous.is_finite() || !f.coulomb.is_finite() {
                    return Err(bad(format!("friction of joint `{}` is not finite", f.joint)));
                }
            }
            Some(self.friction.iter().map(|f| Friction { viscous: f.viscous, coulomb: f.coulomb }).collect())
        };
        let values: Vec<f64> = self.base.iter().map(|b| b.value).collect();
        if self.body.is_empty() {
            return Ok(Model { standard: base.standard_of(&values), friction, full: false });
        }
        if self.body.len() != mb.dof() {
            return Err(bad(format!(
                "{} [[body]] entries, but the robot `{}` has {} moving joints",
                self.body.len(),
                mb.name,
                mb.dof()
            )));
        }
        for (entry, b) in self.body.iter().zip(&mb.bodies) {
            if entry.joint != b.name {
                return Err(bad(format!("[[body]] of joint `{}` where the robot has `{}`", entry.joint, b.name)));
            }
        }
        let standard: Vec<f64> = self.body.iter().flat_map(|b| b.parameters()).collect();
        // The bodies must give the file's base parameters.
        for (k, (row, v)) in base.combination.iter().zip(&values).enumerate() {
            let (sum, size) =
                row.iter().zip(&standard).fold((0.0, 0.0_f64), |(s, m), (c, p)| (s + c * p, m.max((c * p).abs())));
            if sum.is_finite() && (sum - v).abs() > 1e-9 * size.max(v.abs()).max(f64::MIN_POSITIVE) {
                return Err(bad(format!(
                    "base parameter {} (`{}`) is {v:e}, but the [[body]] entries give {sum:e}",
                    k + 1,
                    base.names[k]
                )));
            }
        }
        Ok(Model { standard, friction, full: true })
    }
}

/// The comment block at the head of every `identified.toml`.
pub const HEADER: &str = "\
# Identified by `kanegen identify`. Units: kg, m, s; N·m and rad for revolute
# joints, N and m for prismatic ones. [[base]]: the base parameters, each
# named by the standard parameters it combines (value in kg, kg·m or kg·m²
# by its terms; sigma_percent its relative standard deviation, %).
# [[body]] (fit = \"consistent\"): each body's mass (kg), first moment m·c
# (kg·m) in its link frame, and inertia [Ixx, Ixy, Ixz, Iyy, Iyz, Izz]
# (kg·m²) about the frame's origin. [[friction]]: viscous (N·m·s/rad) and
# Coulomb (N·m) friction per joint.
";

/// Reads the identified file `path` for the robot `mb` (as loaded, with
/// `tip` and `lock`), checks it ([`Identified::check_options`],
/// [`Identified::model`], then [`crate::consistency`]) and returns `mb`
/// with its model. With `allow_inconsistent`, an impossible model is used
/// with a warning on stderr instead of refused.
pub fn load(
    path: &Path,
    mb: &MultiBody,
    tip: Option<&str>,
    lock: &[String],
    allow_inconsistent: bool,
) -> Result<(MultiBody, Model), IdentifiedError> {
    let identified = Identified::read(path)?;
    identified.check_options(path, tip, lock)?;
    let model = identified.model(path, mb)?;
    let applied = apply(mb, &model);
    // Every body of a full file, then (for every file) M(q) at the seeded
    // poses, which also catches a zero body at the tip; then the drives.
    let checked = if model.full { consistency::check_bodies(mb, &model.standard) } else { Ok(()) }
        .and_then(|()| consistency::check_mass_matrix(&applied))
        .and_then(|()| consistency::check_drives(&applied));
    match checked {
        Ok(()) => Ok((applied, model)),
        Err(source) if allow_inconsistent => {
            eprintln!("warning: {}: {source}; used anyway (--allow-inconsistent)", path.display());
            Ok((applied, model))
        }
        Err(source) => Err(IdentifiedError::Inconsistent { path: path.to_path_buf(), source }),
    }
}

/// `mb` with an identified model: its standard parameters and, when given,
/// its friction (the armature stays the description's).
pub fn apply(mb: &MultiBody, model: &Model) -> MultiBody {
    // `standard` has 10 · dof entries by construction (standard_of).
    let mut out = mb.with_parameters(&model.standard).unwrap_or_else(|| mb.clone());
    if let Some(friction) = &model.friction {
        for (b, f) in out.bodies.iter_mut().zip(friction) {
            b.friction = *f;
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use kanegen_codegen::{Config, Robot};

    fn ur10_file() -> (MultiBody, Identified) {
        let mb = Config::new(Robot::ur10()).multibody().unwrap();
        let base = BaseParameters::of(&mb);
        let values = base.of_parameters(&kanegen_codegen::parameters::standard_parameters(&mb));
        let file = Identified {
            tip: None,
            lock: Vec::new(),
            robot: "ur10".into(),
            fit: None,
            body: Vec::new(),
            base: base
                .names
                .iter()
                .zip(&values)
                .map(|(n, v)| BaseValue { name: n.clone(), value: *v, sigma_percent: 0.5 })
                .collect(),
            friction: mb
                .bodies
                .iter()
                .map(|b| JointFriction { joint: b.name.clone(), viscous: 1.5, coulomb: 2.5 })
                .collect(),
        };
        (mb, file)
    }

    #[test]
    fn the_tip_and_locks_must_be_those_identified_with() {
        let (_, mut file) = ur10_file();
        file.tip = Some("tool0".into());
        file.lock = vec!["wrist3=0.5".into()];
        let p = Path::new("i.toml");
        assert!(file.check_options(p, Some("tool0"), &["wrist3=0.5".into()]).is_ok());
        let e = file.check_options(p, Some("tool0"), &["wrist3=0.25".into()]).unwrap_err().to_string();
        assert_eq!(e, "i.toml: identified with locks [wrist3=0.5], but used with [wrist3=0.25]");
        let e = file.check_options(p, None, &["wrist3=0.5".into()]).unwrap_err().to_string();
        assert_eq!(e, "i.toml: identified with tip `tool0`, but used with tip (none)");
        let back = Identified::parse(p, &file.to_toml().unwrap()).unwrap();
        assert_eq!(back, file, "tip and locks round-trip");
    }

    #[test]
    fn round_trips_and_gives_the_same_torques() {
        let (mb, file) = ur10_file();
        let text = file.to_toml().unwrap();
        let back = Identified::parse(Path::new("i.toml"), &text).unwrap();
        assert_eq!(back, file);
        let model = back.model(Path::new("i.toml"), &mb).unwrap();
        let identified = apply(&mb, &model);
        let (q, qd, qdd) = ([0.3, -1.0, 0.5, 0.2, -0.7, 1.1], [0.4, -0.2, 0.9, -1.0, 0.3, 0.5], [1.0; 6]);
        let a = kanegen_codegen::algo::rnea(&identified, &q, &qd, &qdd);
        let b = kanegen_codegen::algo::rnea(&mb, &q, &qd, &qdd);
        for i in 0..6 {
            let friction = 1.5 * qd[i] + 2.5 * qd[i].signum();
            assert!((a[i] - b[i] - friction).abs() < 1e-9 * (1.0 + b[i].abs()), "tau{}: {} vs {}", i + 1, a[i], b[i]);
        }
    }

    #[test]
    fn mismatches_are_named() {
        let (mb, file) = ur10_file();
        let p = Path::new("i.toml");
        let mut other = file.clone();
        other.robot = "panda".into();
        let e = other.model(p, &mb).unwrap_err().to_string();
        assert_eq!(e, "i.toml: identified for the robot `panda`, but the robot given is `ur10`");
        let mut short = file.clone();
        short.base.pop();
        let e = short.model(p, &mb).unwrap_err().to_string();
        assert_eq!(e, "i.toml: 35 base parameters, but the robot `ur10` has 36 (as loaded, with its locks)");
        let mut renamed = file.clone();
        renamed.base[2].name = "m1".into();
        let e = renamed.model(p, &mb).unwrap_err().to_string();
        assert!(e.starts_with("i.toml: base parameter 3: the file names it `m1`, the robot's is `"), "{e}");
        let mut joint = file;
        joint.friction[4].joint = "knee".into();
        let e = joint.model(p, &mb).unwrap_err().to_string();
        assert_eq!(e, "i.toml: friction of joint `knee` where the robot has `wrist2`");
        let e = Identified::parse(p, "robot = \"ur10\"\nbase = 3\n").unwrap_err();
        assert!(matches!(e, IdentifiedError::Syntax { .. }), "{e}");
    }
}
