//! The checks [`Config`] adds to the pipeline: what it does with a robot
//! file's [`Warning`]s (strict mode refuses them), with joint friction
//! ([`Config::joint_friction`]), and the `f32` range of the constants.

use crate::load::{self, LoadError, Loaded, Warning, WarningKind};
use crate::schedule::{self, Schedule};
use crate::trace::Traced;
use crate::{check, Config, Error, Friction, MultiBody};
use std::path::Path;

/// The choices of [`Config::strict`], [`Config::joint_friction`],
/// [`Config::snap_angles`] and [`Config::exact_angles`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Checks {
    /// Warnings are errors.
    strict: bool,
    /// Leave joint friction out.
    no_friction: bool,
    /// The snapping tolerance given (rad), if one was.
    snap: Option<f64>,
    /// Keep the file's angles as written.
    exact_angles: bool,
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

    /// Snap the robot file's rotation angles (`rpy`, D-H `alpha` and
    /// `theta`) within `tolerance` rad of a multiple of π/2 to it, and its
    /// joint axes within `tolerance` of a coordinate axis to that axis,
    /// instead of within the default [`crate::scalar::ANGLE_TOLERANCE`] (1e-8
    /// rad), e.g. `1e-5` for a file that writes π/2 as `1.5708`. A
    /// tolerance that is NaN, negative or wider than
    /// [`load::MAX_SNAP_TOLERANCE`] (0.1 rad) is an error of
    /// [`Config::generate`] ([`Error::SnapTolerance`]). A robot built in
    /// code is used as given.
    #[must_use = "the changed Config is returned, not kept in place"]
    pub fn snap_angles(mut self, tolerance: f64) -> Self {
        self.checks.snap = Some(tolerance);
        self
    }

    /// Keep the robot file's angles and axes exactly as written (off by
    /// default): no snapping ([`Config::snap_angles`]), at the cost of the
    /// operations their tiny sines and cosines leave in the generated code.
    /// It wins over [`Config::snap_angles`].
    #[must_use = "the changed Config is returned, not kept in place"]
    pub fn exact_angles(mut self, on: bool) -> Self {
        self.checks.exact_angles = on;
        self
    }

    /// How the robot file's angles are read, or why the tolerance cannot be used.
    pub(crate) fn angles(&self) -> Result<load::Angles, Error> {
        let snap = match self.checks.snap {
            Some(tolerance) => load::Angles::snap(tolerance)?,
            None => load::Angles::default(),
        };
        Ok(if self.checks.exact_angles { load::Angles::Exact } else { snap })
    }

    /// What loading the robot file reports without refusing it, each with
    /// its file and line: unknown URDF elements and attributes (ignored),
    /// angles beyond 2π + 10⁻³ rad (degrees?), angles a little beyond the
    /// snapping tolerance of a right angle ([`WarningKind::RoundedRightAngle`]),
    /// and, as notices, the joints whose angles were snapped
    /// ([`WarningKind::Snapped`]) and the URDF friction of each moving
    /// joint that the generated code will include ([`WarningKind::FrictionTaken`]).
    /// Empty for a robot built in code or a file that does not load
    /// ([`Config::generate`] says why); in strict mode, only what strict mode
    /// does not refuse. The CLI prints them on stderr,
    /// [`Config::write_to_out_dir`] as `cargo:warning=`.
    pub fn warnings(&self) -> Vec<Warning> {
        let (Some(path), Ok(angles)) = (self.file(), self.angles()) else { return Vec::new() };
        let Ok(loaded) = load::load_with(path, angles) else { return Vec::new() };
        let locked = |element: &str| self.options.lock.iter().any(|(j, _)| element == format!("joint `{j}`"));
        let friction_used = !self.checks.no_friction && self.friction.is_none();
        loaded
            .warnings
            .into_iter()
            .filter(|w| !(self.checks.strict && w.refused_when_strict()))
            .filter(|w| w.kind != WarningKind::FrictionTaken || (friction_used && !locked(&w.element)))
            .collect()
    }

    /// Loads the robot file, its angles snapped or not ([`Config::angles`]);
    /// in strict mode its first refused warning is the error.
    pub(crate) fn load_file(&self, path: &Path) -> Result<Loaded, Error> {
        let loaded = load::load_with(path, self.angles()?)?;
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
        let mut schedules: Vec<Schedule> = traced.iter().map(schedule::schedule).collect();
        if self.fma {
            for s in &mut schedules {
                s.ops.fma = schedule::fused::count(s);
            }
        }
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
