//! What each URDF element may hold, as `urdf-rs` reads it: the attributes
//! of every element kanegen checks (their kind, whether required) and the
//! context an element opens for its children. [`super::urdf_scan`] walks a
//! document against these tables.

/// Where an element sits, which decides what it may hold.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Ctx {
    Robot,
    Joint,
    Link,
    Inertial,
    /// A known element with attributes only (`<origin>`, `<mass>`, …).
    Leaf,
    /// A link's `<visual>`.
    Visual,
    /// A link's `<collision>`.
    Collision,
    /// `<geometry>`: exactly one shape.
    Geometry,
    /// `<material>`, in a `<visual>` or in `<robot>`.
    Material,
    /// A known element of the visual subtree with attributes only
    /// (`<origin>` of a visual, `<box>`, `<color>`, …).
    Shape,
    /// Not checked: `<gazebo>`, `<transmission>`, … and what is inside, and
    /// unknown elements of the visual subtree (which `urdf-rs` ignores).
    Skip,
}

impl Ctx {
    /// Inside `<visual>` or `<collision>` (or a `<material>`): geometry for
    /// display and collision, which the dynamics never use. What `urdf-rs`
    /// refuses there is refused with its line; unknown elements and
    /// attributes there pass without a warning.
    pub(super) fn is_geometry(self) -> bool {
        matches!(self, Ctx::Visual | Ctx::Collision | Ctx::Geometry | Ctx::Material | Ctx::Shape)
    }
}

/// How an attribute's text is read.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Kind {
    Text,
    /// `n` numbers separated by spaces (one for a scalar); physical ones
    /// must be finite.
    Numbers {
        n: usize,
        physical: bool,
    },
}

const PHYSICAL: Kind = Kind::Numbers { n: 1, physical: true };
const NUMBER: Kind = Kind::Numbers { n: 1, physical: false };
const VECTOR3: Kind = Kind::Numbers { n: 3, physical: true };
/// Three numbers of display geometry: finite or not, as `urdf-rs` takes them.
const DISPLAY3: Kind = Kind::Numbers { n: 3, physical: false };
/// `(name, kind, required)`.
pub(super) type Attr = (&'static str, Kind, bool);
const ORIGIN: &[Attr] =
    &[("xyz", VECTOR3, false), ("rpy", VECTOR3, false), ("quat_xyzw", Kind::Numbers { n: 4, physical: true }, false)];
const DISPLAY_ORIGIN: &[Attr] = &[
    ("xyz", DISPLAY3, false),
    ("rpy", DISPLAY3, false),
    ("quat_xyzw", Kind::Numbers { n: 4, physical: false }, false),
];
pub(super) const JOINT_CHILDREN: &str =
    "origin, parent, child, axis, limit, dynamics, mimic, calibration, safety_controller";
/// The shapes a `<geometry>` may hold.
pub(super) const SHAPES: &str = "box, cylinder, capsule, sphere or mesh";

/// The attributes of `tag` inside `parent`, `None` for an unknown element.
pub(super) fn attributes(parent: Ctx, tag: &str, v1_2: bool) -> Option<&'static [Attr]> {
    Some(match (parent, tag) {
        (Ctx::Robot, "joint") => &[("name", Kind::Text, true), ("type", Kind::Text, true)],
        (Ctx::Robot, "link") => &[("name", Kind::Text, true)],
        (Ctx::Robot | Ctx::Visual, "material") => &[("name", Kind::Text, true)],
        (Ctx::Link, "inertial") => &[],
        (Ctx::Link, "visual" | "collision") => &[("name", Kind::Text, false)],
        (Ctx::Joint | Ctx::Inertial, "origin") => ORIGIN,
        (Ctx::Visual | Ctx::Collision, "origin") => DISPLAY_ORIGIN,
        (Ctx::Visual | Ctx::Collision, "geometry") => &[],
        (Ctx::Geometry, "box") => &[("size", DISPLAY3, true)],
        (Ctx::Geometry, "cylinder" | "capsule") => &[("radius", NUMBER, true), ("length", NUMBER, true)],
        (Ctx::Geometry, "sphere") => &[("radius", NUMBER, true)],
        (Ctx::Geometry, "mesh") => &[("filename", Kind::Text, true), ("scale", DISPLAY3, false)],
        (Ctx::Material, "color") => &[("rgba", Kind::Numbers { n: 4, physical: false }, true)],
        (Ctx::Material, "texture") => &[("filename", Kind::Text, true)],
        (Ctx::Joint, "parent" | "child") => &[("link", Kind::Text, true)],
        (Ctx::Joint, "axis") => &[("xyz", VECTOR3, true)],
        (Ctx::Joint, "limit") => {
            const LIMIT: [Attr; 7] = [
                ("lower", PHYSICAL, false),
                ("upper", PHYSICAL, false),
                ("effort", PHYSICAL, false),
                ("velocity", PHYSICAL, true),
                ("acceleration", NUMBER, false),
                ("deceleration", NUMBER, false),
                ("jerk", NUMBER, false),
            ];
            const LIMIT_1_2: [Attr; 7] = {
                let mut l = LIMIT;
                l[3].2 = false; // URDF 1.2: an omitted velocity limit is none
                l
            };
            if v1_2 {
                &LIMIT_1_2
            } else {
                &LIMIT
            }
        }
        (Ctx::Joint, "dynamics") => &[("damping", PHYSICAL, false), ("friction", PHYSICAL, false)],
        (Ctx::Joint, "mimic") => {
            &[("joint", Kind::Text, true), ("multiplier", NUMBER, false), ("offset", NUMBER, false)]
        }
        (Ctx::Joint, "calibration") => &[("rising", NUMBER, false), ("falling", NUMBER, false)],
        (Ctx::Joint, "safety_controller") => &[
            ("soft_lower_limit", NUMBER, false),
            ("soft_upper_limit", NUMBER, false),
            ("k_position", NUMBER, false),
            ("k_velocity", NUMBER, true),
        ],
        (Ctx::Inertial, "mass") => &[("value", PHYSICAL, true)],
        (Ctx::Inertial, "inertia") => &[
            ("ixx", PHYSICAL, true),
            ("ixy", PHYSICAL, true),
            ("ixz", PHYSICAL, true),
            ("iyy", PHYSICAL, true),
            ("iyz", PHYSICAL, true),
            ("izz", PHYSICAL, true),
        ],
        _ => return None,
    })
}

/// The context of a known `tag` inside `parent`.
pub(super) fn context(parent: Ctx, tag: &str) -> Ctx {
    match (parent, tag) {
        (Ctx::Robot, "joint") => Ctx::Joint,
        (Ctx::Robot, "link") => Ctx::Link,
        (Ctx::Robot | Ctx::Visual, "material") => Ctx::Material,
        (Ctx::Link, "inertial") => Ctx::Inertial,
        (Ctx::Link, "visual") => Ctx::Visual,
        (Ctx::Link, "collision") => Ctx::Collision,
        (Ctx::Visual | Ctx::Collision, "geometry") => Ctx::Geometry,
        (p, _) if p.is_geometry() => Ctx::Shape,
        (Ctx::Robot, _) | (Ctx::Skip, _) => Ctx::Skip,
        _ => Ctx::Leaf,
    }
}

/// The child elements a `Ctx` must hold (each once).
pub(super) fn required_children(ctx: Ctx) -> &'static [&'static str] {
    match ctx {
        Ctx::Joint => &["parent", "child"],
        Ctx::Inertial => &["mass", "inertia"],
        Ctx::Visual | Ctx::Collision => &["geometry"],
        _ => &[],
    }
}
