//! Robot description files: kanegen's TOML format and URDF (via
//! `urdf-rs`), read into a [`Description`]. Every error names the file,
//! the line where it can be found, the element and the reason.

use crate::description::{Description, DescriptionError, JointSpec, Placement};
use crate::model::{Convention, DhParams, Friction, JointKind, Limits, Link};
use serde::Deserialize;

mod angle;
mod snap;
mod urdf;
mod urdf_scan;
mod urdf_spec;
mod warning;
mod xml_check;
pub use angle::parse_angle;
use angle::Angle;
pub use snap::{Angles, SnapToleranceError, MAX_SNAP_TOLERANCE, ROUNDED_RIGHT_ANGLE};
use std::path::{Path, PathBuf};
pub(crate) use warning::short;
pub use warning::{Warning, WarningKind, DEGREES_THRESHOLD};
pub use xml_check::xml_error;

/// A description file could not be used.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{}{}: {element}: {reason}", file.display(), line.map(|l| format!(":{l}")).unwrap_or_default())]
pub struct LoadError {
    /// The file.
    pub file: PathBuf,
    /// The 1-based line of the element, where known.
    pub line: Option<usize>,
    /// The element: ``joint `elbow` ``, ``link `tool0` ``, `TOML`, `XML`, …
    pub element: String,
    /// What is wrong.
    pub reason: String,
}

/// The formats kanegen reads.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// kanegen's TOML description.
    Toml,
    /// The ROS Unified Robot Description Format.
    Urdf,
}

impl Format {
    /// By extension: `.toml` or `.urdf` (also `.xml`).
    pub fn of(path: &Path) -> Option<Format> {
        match path.extension()?.to_str()?.to_ascii_lowercase().as_str() {
            "toml" => Some(Format::Toml),
            "urdf" | "xml" => Some(Format::Urdf),
            _ => None,
        }
    }
}

/// A loaded description and where its elements are, for error messages.
#[derive(Clone, Debug)]
pub struct Loaded {
    /// The description.
    pub description: Description,
    /// The file it came from.
    pub file: PathBuf,
    /// What the file holds that kanegen ignores or doubts ([`Warning`]).
    pub warnings: Vec<Warning>,
    source: String,
    format: Format,
}

impl Loaded {
    /// Turns a [`DescriptionError`] about this description into a
    /// [`LoadError`] with the element's line.
    pub fn locate(&self, e: &DescriptionError) -> LoadError {
        LoadError {
            file: self.file.clone(),
            line: find_element(&self.source, self.format, &e.element),
            element: e.element.clone(),
            reason: e.problem.to_string(),
        }
    }
}

/// Reads a `.toml` or `.urdf` file, its right angles snapped at the default
/// tolerance ([`Angles::default`]).
pub fn load(path: &Path) -> Result<Loaded, LoadError> {
    load_with(path, Angles::default())
}

/// Reads a `.toml` or `.urdf` file, its angles read as `angles` says: the
/// one place a robot file is read ([`crate::Config`] reads through it).
/// Snapping adds a [`WarningKind::Snapped`] notice per joint it changed and
/// a [`WarningKind::RoundedRightAngle`] warning per value it did not snap
/// that looks like a rounded right angle (`1.5708`).
pub fn load_with(path: &Path, angles: Angles) -> Result<Loaded, LoadError> {
    let err = |element: &str, reason: String| LoadError {
        file: path.to_path_buf(),
        line: None,
        element: element.into(),
        reason,
    };
    let format = Format::of(path)
        .ok_or_else(|| err("file", "unknown format: the file name must end in .toml or .urdf".into()))?;
    let source = std::fs::read_to_string(path).map_err(|e| err("file", e.to_string()))?;
    let (description, warnings) = match format {
        Format::Toml => toml_with_warnings(&source, path)?,
        Format::Urdf => urdf::parse_urdf(&source, path)?,
    };
    let mut loaded = Loaded { description, file: path.to_path_buf(), warnings, source, format };
    if let Angles::Snap(tolerance) = angles {
        snap::apply(&mut loaded, tolerance);
    }
    Ok(loaded)
}

/// Parses a URDF document, its numbers as written (its warnings are
/// dropped and its angles not snapped: [`load`] does both).
pub fn parse_urdf(source: &str, file: &Path) -> Result<Description, LoadError> {
    urdf::parse_urdf(source, file).map(|(d, _)| d)
}

/// Parses kanegen's TOML format (see the README), its numbers as written;
/// its warnings are dropped and its angles not snapped ([`load`] does both).
pub fn parse_toml(source: &str, file: &Path) -> Result<Description, LoadError> {
    toml_with_warnings(source, file).map(|(d, _)| d)
}

/// Parses kanegen's TOML format, with a warning for each angle that looks like degrees.
fn toml_with_warnings(source: &str, file: &Path) -> Result<(Description, Vec<Warning>), LoadError> {
    let doc: TomlRobot = toml::from_str(source).map_err(|e| LoadError {
        file: file.to_path_buf(),
        line: e.span().map(|s| line_of(source, s.start)),
        element: "TOML".into(),
        reason: e.message().to_string(),
    })?;
    let at = |span: std::ops::Range<usize>, element: String, reason: String| LoadError {
        file: file.to_path_buf(),
        line: Some(line_of(source, span.start)),
        element,
        reason,
    };
    let base = doc.base.unwrap_or_else(|| "base".into());
    let mut joints: Vec<JointSpec> = Vec::with_capacity(doc.joint.len());
    let mut warnings = Vec::new();
    let mut previous = base.clone();
    for spanned in doc.joint {
        let span = spanned.span();
        let j = spanned.into_inner();
        let element = format!("joint `{}`", j.name);
        let angle =
            |a: &Angle, what: &str| a.value().map_err(|r| at(span.clone(), element.clone(), format!("{what}: {r}")));
        let placement = match (&j.dh, &j.origin) {
            (Some(dh), None) => {
                if j.axis.is_some() {
                    return Err(at(
                        span,
                        element,
                        "`axis` is not allowed with `dh` (a D-H joint moves about z)".into(),
                    ));
                }
                Placement::Dh(DhParams {
                    convention: dh.convention,
                    a: dh.a,
                    alpha: angle(&dh.alpha, "dh.alpha")?,
                    d: dh.d,
                    theta: angle(&dh.theta, "dh.theta")?,
                })
            }
            (None, Some(o)) => Placement::Origin {
                xyz: o.xyz,
                rpy: [
                    angle(&o.rpy[0], "origin.rpy")?,
                    angle(&o.rpy[1], "origin.rpy")?,
                    angle(&o.rpy[2], "origin.rpy")?,
                ],
                axis: j.axis.unwrap_or([0.0, 0.0, 1.0]),
            },
            (Some(_), Some(_)) => return Err(at(span, element, "give either `dh` or `origin`, not both".into())),
            (None, None) => return Err(at(span, element, "missing `dh` or `origin`".into())),
        };
        let link = j.link.unwrap_or_default();
        let limits = j.limits.unwrap_or_default();
        let position = match &limits.position {
            Some([lo, hi]) => Some([angle(lo, "limits.position")?, angle(hi, "limits.position")?]),
            None => None,
        };
        let child = link.name.clone().unwrap_or_else(|| j.name.clone());
        let parent = j.parent.clone().unwrap_or_else(|| previous.clone());
        previous = child.clone();
        joints.push(JointSpec {
            name: j.name.clone(),
            parent,
            child,
            kind: j.kind,
            placement,
            offset: angle(&j.offset.unwrap_or(Angle::Number(0.0)), "offset")?,
            limits: Limits {
                position,
                velocity: limits.velocity.as_ref().map(|v| angle(v, "limits.velocity")).transpose()?,
                torque: limits.torque,
            },
            link: Link { mass: link.mass, com: link.com, inertia: link.inertia },
            mimic: false,
            friction: j
                .friction
                .map_or_else(Friction::default, |f| Friction { viscous: f.viscous, coulomb: f.coulomb }),
            armature: j.armature.unwrap_or(0.0),
        });
        warnings.extend(degree_warnings(source, file, span, joints.last().expect("just pushed")));
    }
    let description = Description {
        name: doc.name,
        gravity: doc.gravity.unwrap_or([0.0, 0.0, -9.81]),
        base,
        joints,
        base_link: Default::default(),
        floating: false,
    };
    Ok((description, warnings))
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct TomlRobot {
    name: String,
    gravity: Option<[f64; 3]>,
    base: Option<String>,
    #[serde(default)]
    joint: Vec<toml::Spanned<TomlJoint>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct TomlJoint {
    name: String,
    #[serde(rename = "type")]
    kind: JointKind,
    parent: Option<String>,
    dh: Option<TomlDh>,
    origin: Option<TomlOrigin>,
    axis: Option<[f64; 3]>,
    offset: Option<Angle>,
    limits: Option<TomlLimits>,
    link: Option<TomlLink>,
    friction: Option<TomlFriction>,
    armature: Option<f64>,
}

/// `friction = { viscous, coulomb }`: N·m·s/rad and N·m (N·s/m and N).
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct TomlFriction {
    #[serde(default)]
    viscous: f64,
    #[serde(default)]
    coulomb: f64,
}

impl<'de> Deserialize<'de> for JointKind {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let s = String::deserialize(d)?;
        match s.as_str() {
            "revolute" | "continuous" => Ok(JointKind::Revolute),
            "prismatic" => Ok(JointKind::Prismatic),
            "fixed" => Ok(JointKind::Fixed),
            other => Err(serde::de::Error::custom(format!(
                "unknown joint type `{other}`: expected `revolute`, `continuous`, `prismatic` or `fixed`"
            ))),
        }
    }
}

impl<'de> Deserialize<'de> for Convention {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let s = String::deserialize(d)?;
        match s.as_str() {
            "standard" => Ok(Convention::Standard),
            "modified" => Ok(Convention::Modified),
            other => Err(serde::de::Error::custom(format!(
                "unknown D-H convention `{other}`: expected `standard` or `modified`"
            ))),
        }
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct TomlDh {
    convention: Convention,
    #[serde(default)]
    a: f64,
    #[serde(default)]
    alpha: Angle,
    #[serde(default)]
    d: f64,
    #[serde(default)]
    theta: Angle,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct TomlOrigin {
    #[serde(default)]
    xyz: [f64; 3],
    #[serde(default)]
    rpy: [Angle; 3],
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct TomlLimits {
    position: Option<[Angle; 2]>,
    velocity: Option<Angle>,
    torque: Option<f64>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct TomlLink {
    name: Option<String>,
    #[serde(default)]
    mass: f64,
    #[serde(default)]
    com: [f64; 3],
    /// `[Ixx, Ixy, Ixz, Iyy, Iyz, Izz]` about the centre of mass.
    #[serde(default)]
    inertia: [f64; 6],
}

/// A warning for each angle of a TOML joint that looks like degrees
/// ([`warning::DEGREES_THRESHOLD`]), at the line of its key in the joint's table.
fn degree_warnings(source: &str, file: &Path, span: std::ops::Range<usize>, j: &JointSpec) -> Vec<Warning> {
    let mut angles: Vec<(&str, f64)> = match j.placement {
        Placement::Dh(dh) => vec![("alpha", dh.alpha), ("theta", dh.theta)],
        Placement::Origin { rpy, .. } => rpy.iter().map(|r| ("rpy", *r)).collect(),
        Placement::Transform(_) => Vec::new(),
    };
    if j.kind == JointKind::Revolute {
        angles.push(("offset", j.offset));
        if let Some([lo, hi]) = j.limits.position {
            angles.extend([("position", lo), ("position", hi)]);
        }
    }
    let mut warnings: Vec<Warning> = Vec::new();
    for (key, value) in angles {
        let Some(message) = warning::degrees(&format!("`{key}`"), value) else { continue };
        if warnings.iter().any(|w| w.message.starts_with(&format!("`{key}`"))) {
            continue;
        }
        // The key's line inside the joint's table (its span is the
        // `[[joint]]` header: up to the next table), else the table's.
        let rest = source.get(span.start..).unwrap_or_default();
        let text = rest.get(1..).and_then(|r| r.find("\n[").map(|e| &rest[..e + 1])).unwrap_or(rest);
        let at = text
            .match_indices(key)
            .find(|(i, _)| text[i + key.len()..].trim_start().starts_with('='))
            .map_or(span.start, |(i, _)| span.start + i);
        let (element, kind) = (j.element(), WarningKind::LikelyDegrees);
        warnings.push(Warning { file: file.to_path_buf(), line: Some(line_of(source, at)), element, message, kind });
    }
    warnings
}

fn line_of(source: &str, byte: usize) -> usize {
    // Bytes, not `str` slicing: a span need not fall on a character boundary.
    source.as_bytes()[..byte.min(source.len())].iter().filter(|b| **b == b'\n').count() + 1
}

/// The line of ``joint `x` `` / ``link `y` `` in the source.
fn find_element(source: &str, format: Format, element: &str) -> Option<usize> {
    if element == "robot" && format == Format::Urdf {
        // A loop, or no moving joint left: the `<robot>` element.
        return source.find("<robot").map(|i| line_of(source, i));
    }
    if element == "gravity" && format == Format::Toml {
        return source.lines().position(|l| l.trim_start().starts_with("gravity")).map(|i| i + 1);
    }
    let (kind, name) = element.split_once(" `")?;
    let name = name.strip_suffix('`')?;
    match format {
        Format::Urdf => {
            let open = format!("<{kind}");
            let mut from = 0;
            while let Some(i) = source[from..].find(&open) {
                let start = from + i;
                let end = source[start..].find('>').map_or(source.len(), |e| start + e);
                let tag = &source[start..end];
                if tag.contains(&format!("name=\"{name}\"")) || tag.contains(&format!("name='{name}'")) {
                    return Some(line_of(source, start));
                }
                from = start + open.len();
            }
            None
        }
        Format::Toml => {
            // `link = { name = "x", … }` of a link, else `name = "x"` of a
            // joint or of a link table.
            let quoted = format!("\"{name}\"");
            let named = |l: &str| {
                l.split_once("name").is_some_and(|(_, r)| {
                    r.trim_start().strip_prefix('=').is_some_and(|r| r.trim_start().starts_with(&quoted))
                })
            };
            let line = |keep: &dyn Fn(&str) -> bool| source.lines().position(|l| keep(l.trim())).map(|i| i + 1);
            let inline = (kind == "link").then(|| line(&|l| l.starts_with("link") && named(l))).flatten();
            inline.or_else(|| line(&|l| l.starts_with("name") && l.contains(&quoted)))
        }
    }
}
