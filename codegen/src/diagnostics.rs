//! The checks [`Config`] adds to the pipeline: what it does with a robot
//! file's [`Warning`]s (strict mode refuses them), with joint friction
//! ([`Config::joint_friction`]), and the `f32` range of the constants.

use crate::load::{self, LoadError, Loaded, Warning, WarningKind};
use crate::schedule::{self, Schedule};
use crate::trace::Traced;
use crate::{check, Config, Error, Friction, MultiBody};
use std::path::Path;

/// The choices of [`Config::strict`] and [`Config::joint_friction`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) struct Checks {
    /// Warnings are errors.
    strict: bool,
    /// Leave joint friction out.
    no_friction: bool,
}

impl Config {
    /// Strict mode: every warning about the robot file
    /// ([`Config::warnings`]: unknown URDF elements and attributes, angles
    /// that look like degrees) is an error instead. The friction notice is
    /// not refused. Off by default.
    #[must_use = "the changed Config is returned, not kept in place"]
    pub fn strict(mut self, on: bool) -> Self {
        self.checks.strict = on;
        self
    }

    /// Whether the generated dynamics include joint friction (on by
    /// default): the description's (TOML `friction`, URDF `<dynamics damping
    /// friction>`) and any given by [`Config::friction`]. Off, the torques
    /// are rigid-body ones, as Pinocchio's, RBDL's and KDL's inverse
    /// dynamics compute them.
    #[must_use = "the changed Config is returned, not kept in place"]
    pub fn joint_friction(mut self, on: bool) -> Self {
        self.checks.no_friction = !on;
        self
    }

    /// What loading the robot file reports without refusing it, each with
    /// its file and line: unknown URDF elements and attributes (ignored),
    /// angles beyond 2π + 10⁻³ rad (degrees?), and, as notices
    /// ([`WarningKind::FrictionTaken`]), the URDF friction of each moving
    /// joint that the generated code will include. Empty for a robot built
    /// in code or a file that does not load ([`Config::generate`] says
    /// why); in strict mode, only what strict mode does not refuse. The CLI
    /// prints them on stderr, [`Config::write_to_out_dir`] as `cargo:warning=`.
    pub fn warnings(&self) -> Vec<Warning> {
        let Some(Ok(loaded)) = self.file().map(load::load) else { return Vec::new() };
        let locked = |element: &str| self.options.lock.iter().any(|(j, _)| element == format!("joint `{j}`"));
        let friction_used = !self.checks.no_friction && self.friction.is_none();
        loaded
            .warnings
            .into_iter()
            .filter(|w| !(self.checks.strict && w.refused_when_strict()))
            .filter(|w| w.kind != WarningKind::FrictionTaken || (friction_used && !locked(&w.element)))
            .collect()
    }

    /// Loads the robot file; in strict mode its first refused warning is the error.
    pub(crate) fn load_file(&self, path: &Path) -> Result<Loaded, Error> {
        let loaded = load::load(path)?;
        if self.checks.strict {
            if let Some(w) = loaded.warnings.iter().find(|w| w.refused_when_strict()) {
                return Err(w.clone().into_error().into());
            }
        }
        Ok(loaded)
    }

    /// `mb` without joint friction if [`Config::joint_friction`] is off.
    pub(crate) fn without_friction(&self, mut mb: MultiBody) -> MultiBody {
        if self.checks.no_friction {
            for b in &mut mb.bodies {
                b.friction = Friction::default();
            }
        }
        mb
    }

    /// Stage 3, schedule, then (with the `f32` module) [`check::f32_range`];
    /// for a file the error names it.
    pub(crate) fn scheduled<'t>(&self, traced: &'t [Traced]) -> Result<Vec<Schedule<'t>>, Error> {
        let schedules: Vec<Schedule> = traced.iter().map(schedule::schedule).collect();
        if self.f32 {
            check::f32_range(&schedules).map_err(|e| match self.file() {
                Some(file) => {
                    LoadError { file: file.into(), line: None, element: e.element, reason: e.problem.to_string() }
                        .into()
                }
                None => Error::from(e),
            })?;
        }
        Ok(schedules)
    }
}
