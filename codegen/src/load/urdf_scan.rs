//! A located pass over a URDF before `urdf-rs` reads it. `urdf-rs`'s serde
//! errors name neither the line nor the element (`missing field 'mass'`,
//! `invalid float literal`), and it ignores what it does not know
//! (`<axsi>` keeps the default axis, `<inertail>` makes a link massless).
//! This pass, by `xml-rs` (which knows where each element starts), checks
//! what `urdf-rs` needs of `<joint>`, `<link>` and `<inertial>` — required
//! attributes and elements, each given once, numbers that parse and, where
//! physical, are finite, known joint types — and of `<visual>`,
//! `<collision>` and `<material>` (one shape per `<geometry>`, vectors of
//! the right length), and returns the first problem as a [`LoadError`] with
//! its line, or the [`Warning`]s: unknown elements and attributes (outside
//! the display geometry), angles that look like degrees, and the friction
//! taken from `<dynamics>`. What each element holds is in
//! [`super::urdf_spec`].

use super::urdf_spec::{attributes, context, required_children, Attr, Ctx, Kind, JOINT_CHILDREN, SHAPES};
use super::warning::{degrees, Warning, WarningKind};
use super::LoadError;
use std::path::Path;
use xml::attribute::OwnedAttribute;
use xml::name::OwnedName;

struct Frame {
    ctx: Ctx,
    tag: String,
    line: usize,
    /// The child elements seen so far.
    seen: Vec<String>,
}

/// The joint or link being read: its element (``joint `j1` ``) and joint type.
struct Owner {
    element: String,
    joint_type: String,
}

struct Scanner<'a> {
    file: &'a Path,
    stack: Vec<Frame>,
    owner: Option<Owner>,
    version: (u32, u32),
    warnings: Vec<Warning>,
}

/// Checks `source` (see the module doc): the first problem with its line,
/// or the warnings.
pub(super) fn scan(source: &str, file: &Path) -> Result<Vec<Warning>, LoadError> {
    use xml::common::Position;
    use xml::reader::XmlEvent;
    let config = xml::ParserConfig::new().ignore_comments(true).coalesce_characters(false);
    let mut reader = xml::reader::EventReader::new_with_config(source.as_bytes(), config);
    let mut s = Scanner { file, stack: Vec::new(), owner: None, version: (1, 0), warnings: Vec::new() };
    loop {
        match reader.next() {
            Ok(XmlEvent::StartElement { name, attributes, .. }) => {
                s.start(&name, &attributes, reader.position().row as usize + 1)?
            }
            Ok(XmlEvent::EndElement { .. }) => s.end()?,
            Ok(XmlEvent::Characters(text)) => s.text(&text, reader.position().row as usize + 1)?,
            Ok(XmlEvent::EndDocument) => return Ok(s.warnings),
            Ok(_) => {}
            Err(e) => {
                let p = e.position();
                return Err(LoadError {
                    file: file.to_path_buf(),
                    line: Some(p.row as usize + 1),
                    element: "XML".into(),
                    reason: format!("{} (column {})", e.msg(), p.column + 1),
                });
            }
        }
    }
}

fn display(name: &OwnedName) -> String {
    match &name.prefix {
        Some(p) => format!("{p}:{}", name.local_name),
        None => name.local_name.clone(),
    }
}

impl Scanner<'_> {
    fn element(&self, fallback: &str) -> String {
        self.owner.as_ref().map_or_else(|| fallback.to_string(), |o| o.element.clone())
    }

    fn error(&self, line: usize, element: String, reason: String) -> LoadError {
        LoadError { file: self.file.to_path_buf(), line: Some(line), element, reason }
    }

    fn warn(&mut self, line: usize, kind: WarningKind, message: String) {
        let element = self.element("robot");
        self.warnings.push(Warning { file: self.file.to_path_buf(), line: Some(line), element, message, kind });
    }

    fn start(&mut self, name: &OwnedName, attrs: &[OwnedAttribute], line: usize) -> Result<(), LoadError> {
        let tag = display(name);
        let Some(parent) = self.stack.last().map(|f| f.ctx) else {
            if let Some(v) = attrs.iter().find(|a| a.name.local_name == "version" && a.name.prefix.is_none()) {
                let parsed = v.value.trim().split_once('.').and_then(|(a, b)| Some((a.parse().ok()?, b.parse().ok()?)));
                self.version = parsed.unwrap_or((1, 0));
            }
            self.stack.push(Frame { ctx: Ctx::Robot, tag, line, seen: Vec::new() });
            return Ok(());
        };
        let known = if name.prefix.is_none() { attributes(parent, &tag, self.version >= (1, 2)) } else { None };
        let ctx = match known {
            Some(_) => context(parent, &tag),
            None if parent == Ctx::Geometry => {
                let reason = format!("unknown shape `<{tag}>` in `<geometry>`: expected {SHAPES}");
                return Err(self.error(line, self.element("robot"), reason));
            }
            None if matches!(parent, Ctx::Robot | Ctx::Skip) || parent.is_geometry() => Ctx::Skip,
            None => {
                let inside = &self.stack.last().map_or("", |f| f.tag.as_str()).to_string();
                let expected = match parent {
                    Ctx::Joint => format!(" (a joint holds {JOINT_CHILDREN})"),
                    Ctx::Link => " (a link holds inertial, visual, collision)".into(),
                    Ctx::Inertial => " (an inertial holds origin, mass, inertia)".into(),
                    _ => " (it holds no elements)".into(),
                };
                self.warn(
                    line,
                    WarningKind::Unknown,
                    format!("unknown element `<{tag}>` in `<{inside}>`: ignored{expected}"),
                );
                Ctx::Skip
            }
        };
        if let (Some(spec), true) = (known, ctx != Ctx::Skip) {
            if matches!(ctx, Ctx::Joint | Ctx::Link) {
                self.begin_owner(ctx, &tag, attrs, line)?;
            }
            let frame = self.stack.last_mut().expect("a parent frame");
            // Joints, links, visuals, collisions and the robot's materials repeat.
            let repeats = matches!(ctx, Ctx::Joint | Ctx::Link | Ctx::Visual | Ctx::Collision) || parent == Ctx::Robot;
            if frame.seen.contains(&tag) && !repeats {
                let inside = frame.tag.clone();
                return Err(self.error(
                    line,
                    self.element("robot"),
                    format!("`<{tag}>` is given twice in `<{inside}>`"),
                ));
            }
            if parent == Ctx::Geometry && !frame.seen.is_empty() {
                let reason = format!("`<geometry>` holds `<{}>` and `<{tag}>`: give one shape", frame.seen[0]);
                return Err(self.error(line, self.element("robot"), reason));
            }
            frame.seen.push(tag.clone());
            self.check_attributes(&tag, spec, attrs, line, parent, ctx.is_geometry())?;
        }
        self.stack.push(Frame { ctx, tag, line, seen: Vec::new() });
        Ok(())
    }

    /// A `<joint>` or `<link>` starts: its name (and type) are required.
    fn begin_owner(&mut self, ctx: Ctx, tag: &str, attrs: &[OwnedAttribute], line: usize) -> Result<(), LoadError> {
        let get = |n: &str| attrs.iter().find(|a| a.name.local_name == n && a.name.prefix.is_none());
        let Some(name) = get("name") else {
            return Err(self.error(line, tag.into(), format!("`<{tag}>` has no `name`")));
        };
        let element = format!("{tag} `{}`", name.value);
        let joint_type = match ctx {
            Ctx::Joint => {
                let Some(t) = get("type") else {
                    return Err(self.error(line, element, "`<joint>` has no `type`".into()));
                };
                match t.value.as_str() {
                    // A `floating` joint is checked where it sits ([`super::urdf`]).
                    "revolute" | "continuous" | "prismatic" | "fixed" | "floating" => {}
                    kind @ ("planar" | "spherical") => {
                        let reason =
                            format!("{kind} joints are not supported (only revolute, continuous, prismatic and fixed)");
                        return Err(self.error(line, element, reason));
                    }
                    other => {
                        let reason = format!(
                            "unknown joint type `{other}`: expected `revolute`, `continuous`, `prismatic` or `fixed`"
                        );
                        return Err(self.error(line, element, reason));
                    }
                }
                t.value.clone()
            }
            _ => String::new(),
        };
        self.owner = Some(Owner { element, joint_type });
        Ok(())
    }

    fn check_attributes(
        &mut self,
        tag: &str,
        spec: &[Attr],
        attrs: &[OwnedAttribute],
        line: usize,
        parent: Ctx,
        display: bool,
    ) -> Result<(), LoadError> {
        for a in attrs.iter().filter(|a| a.name.prefix.is_none() && !display) {
            if !spec.iter().any(|(n, ..)| *n == a.name.local_name) {
                let expected: Vec<&str> = spec.iter().map(|(n, ..)| *n).collect();
                let expected = if expected.is_empty() { "none".into() } else { expected.join(", ") };
                let message =
                    format!("unknown attribute `{}` of `<{tag}>`: ignored (expected {expected})", a.name.local_name);
                self.warn(line, WarningKind::Unknown, message);
            }
        }
        let joint_type = self.owner.as_ref().map_or(String::new(), |o| o.joint_type.clone());
        let moving = matches!(joint_type.as_str(), "revolute" | "continuous" | "prismatic");
        let mut friction = [0.0; 2];
        for &(name, kind, required) in spec {
            let what = format!("`<{tag} {name}>`");
            let Some(a) = attrs.iter().find(|a| a.name.local_name == name && a.name.prefix.is_none()) else {
                if required {
                    return Err(self.error(line, self.element("robot"), format!("`<{tag}>` has no `{name}`")));
                }
                continue;
            };
            let Kind::Numbers { n: count, physical } = kind else { continue };
            if name == "quat_xyzw" && self.version < (1, 1) {
                continue; // ignored before URDF 1.1, as by urdfdom
            }
            let values = numbers(&a.value, count)
                .map_err(|r| self.error(line, self.element("robot"), format!("{what}: {r}")))?;
            if physical {
                if let Some(v) = values.iter().find(|v| !v.is_finite()) {
                    let reason = format!("{what} is not finite ({v}): a physical number must be finite");
                    return Err(self.error(line, self.element("robot"), reason));
                }
            }
            match (tag, name) {
                ("origin", "rpy") if !display => {
                    if let Some(m) = values.iter().find_map(|v| degrees(&what, *v)) {
                        self.warn(line, WarningKind::LikelyDegrees, m);
                    }
                }
                ("limit", "lower" | "upper") if joint_type == "revolute" => {
                    if let Some(m) = degrees(&what, values[0]) {
                        self.warn(line, WarningKind::LikelyDegrees, m);
                    }
                }
                ("limit", "effort" | "velocity") if values[0] < 0.0 => {
                    let reason = format!("{what} must be ≥ 0, got {}", values[0]);
                    return Err(self.error(line, self.element("robot"), reason));
                }
                ("dynamics", "damping") => friction[0] = values[0],
                ("dynamics", "friction") => friction[1] = values[0],
                _ => {}
            }
        }
        if tag == "limit" {
            let value = |n: &str| {
                attrs.iter().find(|a| a.name.local_name == n).and_then(|a| a.value.trim().parse::<f64>().ok())
            };
            if let (Some(lo), Some(hi)) = (value("lower"), value("upper")) {
                if lo > hi {
                    let reason = format!("`<limit>`: lower {lo} must be ≤ upper {hi}");
                    return Err(self.error(line, self.element("robot"), reason));
                }
            }
        }
        if tag == "origin"
            && self.version >= (1, 1)
            && attrs.iter().any(|a| a.name.local_name == "quat_xyzw")
            && attrs.iter().any(|a| a.name.local_name == "rpy")
        {
            return Err(self.error(
                line,
                self.element("robot"),
                "`<origin>`: give `rpy` or `quat_xyzw`, not both".into(),
            ));
        }
        if tag == "dynamics" && parent == Ctx::Joint && moving && friction != [0.0; 2] {
            let (v, c) = if joint_type == "prismatic" { ("N·s/m", "N") } else { ("N·m·s/rad", "N·m") };
            let message = format!(
                "`<dynamics damping=\"{}\" friction=\"{}\">` taken as joint friction: viscous {} {v}, Coulomb {} {c} \
                 (Pinocchio, RBDL and KDL leave it out; `generate --no-friction` or `Config::joint_friction(false)` does too)",
                friction[0], friction[1], friction[0], friction[1]
            );
            self.warn(line, WarningKind::FrictionTaken, message);
        }
        Ok(())
    }

    /// Text inside an element: `urdf-rs` takes text in `<geometry>` for the
    /// name of a shape.
    fn text(&self, text: &str, line: usize) -> Result<(), LoadError> {
        match self.stack.last() {
            Some(f) if f.ctx == Ctx::Geometry && !text.trim().is_empty() => {
                let reason = format!("text `{}` in `<geometry>`: expected one of {SHAPES}", text.trim());
                Err(self.error(line, self.element("robot"), reason))
            }
            _ => Ok(()),
        }
    }

    fn end(&mut self) -> Result<(), LoadError> {
        let Some(frame) = self.stack.pop() else { return Ok(()) };
        let required = required_children(frame.ctx);
        if let Some(missing) = required.iter().find(|r| !frame.seen.iter().any(|s| s == *r)) {
            let reason = format!("`<{}>` has no `<{missing}>`", frame.tag);
            return Err(self.error(frame.line, self.element("robot"), reason));
        }
        if frame.ctx == Ctx::Geometry && frame.seen.is_empty() {
            let reason = format!("`<geometry>` holds no shape: expected one of {SHAPES}");
            return Err(self.error(frame.line, self.element("robot"), reason));
        }
        if matches!(frame.ctx, Ctx::Joint | Ctx::Link) {
            self.owner = None;
        }
        Ok(())
    }
}

/// `count` numbers separated by whitespace, each of which must parse.
fn numbers(text: &str, count: usize) -> Result<Vec<f64>, String> {
    let words: Vec<&str> = text.split_whitespace().collect();
    let mut values = Vec::with_capacity(words.len());
    for w in &words {
        values.push(w.parse::<f64>().map_err(|_| format!("`{w}` is not a number"))?);
    }
    if values.len() != count {
        let want = if count == 1 { "one number".to_string() } else { format!("{count} numbers") };
        return Err(format!("expected {want}, found {} in `{text}`", values.len()));
    }
    Ok(values)
}
