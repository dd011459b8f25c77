//! Lights: AmbientLight, DirectionalLight, PointLight and SpotLight.
//!
//! A light lights a shape only when it is enabled **and** its influencing region (bounds or
//! bounding leaf, moved to virtual-world coordinates) meets the shape's bounds. The default
//! region is `None`, which reaches nothing: a light without `set_influencing_bounds` is dark,
//! as in Java 3D. Where a light sits in the tree only decides its transform.

use crate::background::BoundingLeaf;
use crate::bounds::Bounds;
use crate::component::check_color;
use crate::error::{J3dError, Result};
use crate::node::{Mark, Node, NodeKind, WeakNode, check_cap_state};
use crate::shadow_attributes::ShadowAttributes;
use crate::vecmath::{Color3f, Point3f, Vector3f};
use std::f32::consts::{FRAC_PI_2, PI};

/// The type-specific fields of a light.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LightKind {
    /// Adds `Ka · colour` to every shape it reaches.
    Ambient,
    /// Parallel light travelling along `direction`.
    Directional {
        /// The direction the light travels (default (0,0,−1)); L = −direction.
        direction: Vector3f,
    },
    /// A point source.
    Point {
        /// Position in the light's local coordinates.
        position: Point3f,
        /// (constant, linear, quadratic) attenuation; factor 1/(c + l·d + q·d²).
        attenuation: Point3f,
    },
    /// A spot light: a point light with a cone.
    Spot {
        /// Position in the light's local coordinates.
        position: Point3f,
        /// (constant, linear, quadratic) attenuation.
        attenuation: Point3f,
        /// The cone's axis (default (0,0,−1)).
        direction: Vector3f,
        /// Half-angle of the cone in radians, in [0, π/2] or π (no cone).
        spread_angle: f32,
        /// Spot exponent in [0, 128]; 0 gives a hard-edged uniform cone.
        concentration: f32,
    },
}

/// Everything a light holds, as the renderer reads it.
#[derive(Clone, Debug)]
pub struct LightValues {
    /// Whether the light is on.
    pub enable: bool,
    /// Its colour.
    pub color: Color3f,
    /// Its influencing bounds, in the light's local coordinates.
    pub influencing_bounds: Option<Bounds>,
    /// Its influencing bounding leaf (overrides the bounds when set).
    pub influencing_bounding_leaf: Option<BoundingLeaf>,
    /// Scoped groups; empty means "the whole universe".
    /// Weak, as Java's garbage collector would have it: a light is often a child of the very
    /// group it is scoped to, and a strong reference would keep that subgraph alive forever;
    /// a scoped group that no longer exists reaches no shape.
    pub scopes: Vec<WeakNode>,
    /// The type-specific fields.
    pub kind: LightKind,
    /// How it casts shadows (our extension); `None` casts none.
    pub shadow: Option<ShadowAttributes>,
}

pub(crate) struct LightData {
    pub(crate) values: LightValues,
}

/// Any light (`javax.media.j3d.Light`): the setters every light shares.
#[derive(Clone, Debug)]
pub struct Light(pub(crate) Node);

impl std::ops::Deref for Light {
    type Target = Node;
    fn deref(&self) -> &Node {
        &self.0
    }
}
impl AsRef<Node> for Light {
    fn as_ref(&self) -> &Node {
        &self.0
    }
}

fn check_finite3(v: Vector3f, what: &str) -> Result<Vector3f> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(J3dError::IllegalArgument(format!(
            "{what} must be finite, got {v:?}"
        )))
    }
}

/// Java 3D's SpotLight clamp: below 0 becomes 0, above π/2 becomes π (no cone).
pub fn clamp_spread_angle(a: f32) -> f32 {
    if a < 0.0 {
        0.0
    } else if a > FRAC_PI_2 {
        PI
    } else {
        a
    }
}

impl Light {
    /// `ALLOW_STATE_READ`.
    pub const ALLOW_STATE_READ: u32 = 12;
    /// `ALLOW_STATE_WRITE`: needed for `set_enable` on a live light.
    pub const ALLOW_STATE_WRITE: u32 = 13;
    /// `ALLOW_COLOR_READ`.
    pub const ALLOW_COLOR_READ: u32 = 14;
    /// `ALLOW_COLOR_WRITE`.
    pub const ALLOW_COLOR_WRITE: u32 = 15;
    /// `ALLOW_INFLUENCING_BOUNDS_READ`.
    pub const ALLOW_INFLUENCING_BOUNDS_READ: u32 = 16;
    /// `ALLOW_INFLUENCING_BOUNDS_WRITE`.
    pub const ALLOW_INFLUENCING_BOUNDS_WRITE: u32 = 17;
    /// `ALLOW_SCOPE_READ`.
    pub const ALLOW_SCOPE_READ: u32 = 28;
    /// `ALLOW_SCOPE_WRITE`.
    pub const ALLOW_SCOPE_WRITE: u32 = 29;
    /// `ALLOW_SHADOW_READ` (our extension; set by default, like Java 3D's READ bits).
    pub const ALLOW_SHADOW_READ: u32 = 40;
    /// `ALLOW_SHADOW_WRITE` (our extension): needed for `set_shadow` on a live light.
    pub const ALLOW_SHADOW_WRITE: u32 = 41;

    pub(crate) fn create(
        class: &'static str,
        on: bool,
        color: Color3f,
        kind: LightKind,
    ) -> Result<Light> {
        let color = check_color(color, "light colour")?;
        let read = (1 << 12)
            | (1 << 14)
            | (1 << 16)
            | (1 << 18)
            | (1 << 20)
            | (1 << 23)
            | (1 << 25)
            | (1 << 27)
            | (1 << 28)
            | (1 << Self::ALLOW_SHADOW_READ);
        Ok(Light(Node::create(
            class,
            NodeKind::Light(LightData {
                values: LightValues {
                    enable: on,
                    color,
                    influencing_bounds: None,
                    influencing_bounding_leaf: None,
                    scopes: Vec::new(),
                    kind,
                    shadow: None,
                },
            }),
            read,
        )))
    }

    /// Everything the light holds, without a capability check (for renderers).
    pub fn values(&self) -> LightValues {
        match &self.0.0.state.read().kind {
            NodeKind::Light(l) => l.values.clone(),
            _ => unreachable!("a light handle always holds a light"),
        }
    }

    pub(crate) fn update(
        &self,
        bit: u32,
        method: &str,
        f: impl FnOnce(&mut LightValues) -> Result<()>,
    ) -> Result<()> {
        let mut s = self.0.0.state.write();
        check_cap_state(&s, self.0.0.class, bit, method)?;
        match &mut s.kind {
            NodeKind::Light(l) => f(&mut l.values),
            _ => unreachable!("a light handle always holds a light"),
        }
    }

    /// `setEnable(boolean)`.
    pub fn set_enable(&self, on: bool) -> Result<()> {
        self.update(Self::ALLOW_STATE_WRITE, "setEnable", |v| {
            v.enable = on;
            Ok(())
        })
    }

    /// `getEnable()`.
    pub fn get_enable(&self) -> Result<bool> {
        self.0.check_cap(Self::ALLOW_STATE_READ, "getEnable")?;
        Ok(self.values().enable)
    }

    /// `setColor(Color3f)`.
    pub fn set_color(&self, c: Color3f) -> Result<()> {
        let c = check_color(c, "light colour")?;
        self.update(Self::ALLOW_COLOR_WRITE, "setColor", |v| {
            v.color = c;
            Ok(())
        })
    }

    /// `getColor(Color3f)`.
    pub fn get_color(&self) -> Result<Color3f> {
        self.0.check_cap(Self::ALLOW_COLOR_READ, "getColor")?;
        Ok(self.values().color)
    }

    /// `setInfluencingBounds(Bounds)`: the region, in the light's local coordinates, that the
    /// light reaches. `None` reaches nothing.
    pub fn set_influencing_bounds(&self, b: impl Into<Option<Bounds>>) -> Result<()> {
        let b = b.into();
        self.update(
            Self::ALLOW_INFLUENCING_BOUNDS_WRITE,
            "setInfluencingBounds",
            |v| {
                v.influencing_bounds = b;
                Ok(())
            },
        )
    }

    /// `getInfluencingBounds()`.
    pub fn get_influencing_bounds(&self) -> Result<Option<Bounds>> {
        self.0
            .check_cap(Self::ALLOW_INFLUENCING_BOUNDS_READ, "getInfluencingBounds")?;
        Ok(self.values().influencing_bounds)
    }

    /// `setInfluencingBoundingLeaf(BoundingLeaf)`: overrides the bounds while set.
    pub fn set_influencing_bounding_leaf(&self, leaf: Option<&BoundingLeaf>) -> Result<()> {
        let leaf = leaf.cloned();
        self.update(
            Self::ALLOW_INFLUENCING_BOUNDS_WRITE,
            "setInfluencingBoundingLeaf",
            |v| {
                v.influencing_bounding_leaf = leaf;
                Ok(())
            },
        )
    }

    /// `addScope(Group)`: limits the light to shapes under the scoped groups.
    pub fn add_scope(&self, g: &impl AsRef<Node>) -> Result<()> {
        let g = WeakNode::new(g.as_ref());
        self.update(Self::ALLOW_SCOPE_WRITE, "addScope", |v| {
            v.scopes.push(g);
            Ok(())
        })
    }

    /// `removeAllScopes()`.
    pub fn remove_all_scopes(&self) -> Result<()> {
        self.update(Self::ALLOW_SCOPE_WRITE, "removeAllScopes", |v| {
            v.scopes.clear();
            Ok(())
        })
    }

    /// `numScopes()`.
    pub fn num_scopes(&self) -> usize {
        self.values().scopes.len()
    }

    /// The type of light and its own fields.
    pub fn kind(&self) -> LightKind {
        self.values().kind
    }

    /// `setShadow(ShadowAttributes)` (our extension): the light casts shadows by the
    /// two-pass z-buffer algorithm with these attributes; `None` (the default) casts none.
    /// An AmbientLight has no direction to cast along: IllegalArgument.
    pub fn set_shadow(&self, shadow: Option<&ShadowAttributes>) -> Result<()> {
        let shadow = shadow.cloned();
        let mut s = self.0.0.state.write();
        check_cap_state(&s, self.0.0.class, Self::ALLOW_SHADOW_WRITE, "setShadow")?;
        let live = s.live;
        match &mut s.kind {
            NodeKind::Light(l) if l.values.kind == LightKind::Ambient => {
                Err(J3dError::IllegalArgument(
                    "AmbientLight.setShadow: an ambient light casts no shadow".into(),
                ))
            }
            NodeKind::Light(l) => {
                // A live light stops using its old attributes and starts using the new ones.
                if live {
                    if let Some(old) = &l.values.shadow {
                        Mark::NotLive.apply(&old.0);
                    }
                    if let Some(new) = &shadow {
                        Mark::Live.apply(&new.0);
                    }
                }
                l.values.shadow = shadow;
                Ok(())
            }
            _ => unreachable!("a light handle always holds a light"),
        }
    }

    /// `getShadow()` (our extension).
    pub fn get_shadow(&self) -> Result<Option<ShadowAttributes>> {
        self.0.check_cap(Self::ALLOW_SHADOW_READ, "getShadow")?;
        Ok(self.values().shadow)
    }
}

macro_rules! light_handle {
    ($(#[$m:meta])* $name:ident) => {
        $(#[$m])*
        #[derive(Clone, Debug)]
        pub struct $name(pub(crate) Light);
        impl std::ops::Deref for $name {
            type Target = Light;
            fn deref(&self) -> &Light {
                &self.0
            }
        }
        impl AsRef<Node> for $name {
            fn as_ref(&self) -> &Node {
                &self.0 .0
            }
        }
        impl From<$name> for Light {
            fn from(l: $name) -> Light {
                l.0
            }
        }
        /// Java's cast `(ClassName) light`: the light back when it is of another class.
        impl TryFrom<Light> for $name {
            type Error = Light;
            fn try_from(l: Light) -> std::result::Result<$name, Light> {
                if l.class_name() == stringify!($name) {
                    Ok($name(l))
                } else {
                    Err(l)
                }
            }
        }
    };
}

light_handle!(
    /// `javax.media.j3d.AmbientLight`: adds to the ambient term only. All ambient lights
    /// reaching a shape are summed and the sum is clamped to 1 per channel.
    AmbientLight
);

impl AmbientLight {
    /// `new AmbientLight()`: white.
    pub fn new() -> Self {
        Self::with_color(Color3f::ONE).expect("white is a valid colour")
    }

    /// `new AmbientLight(Color3f)`.
    pub fn with_color(color: Color3f) -> Result<Self> {
        Self::with_state(true, color)
    }

    /// `new AmbientLight(boolean lightOn, Color3f)`.
    pub fn with_state(on: bool, color: Color3f) -> Result<Self> {
        Ok(AmbientLight(Light::create(
            "AmbientLight",
            on,
            color,
            LightKind::Ambient,
        )?))
    }
}

impl Default for AmbientLight {
    fn default() -> Self {
        Self::new()
    }
}

light_handle!(
    /// `javax.media.j3d.DirectionalLight`: parallel light, never attenuated.
    DirectionalLight
);

impl DirectionalLight {
    /// `ALLOW_DIRECTION_WRITE`.
    pub const ALLOW_DIRECTION_WRITE: u32 = 19;

    /// `new DirectionalLight()`: white, direction (0, 0, −1).
    pub fn new() -> Self {
        Self::with_direction(Color3f::ONE, Vector3f::new(0.0, 0.0, -1.0)).expect("valid defaults")
    }

    /// `new DirectionalLight(Color3f color, Vector3f direction)`. The direction is the way the
    /// light travels and need not be unit length.
    pub fn with_direction(color: Color3f, direction: Vector3f) -> Result<Self> {
        Self::with_state(true, color, direction)
    }

    /// `new DirectionalLight(boolean lightOn, Color3f color, Vector3f direction)`.
    pub fn with_state(on: bool, color: Color3f, direction: Vector3f) -> Result<Self> {
        let direction = check_finite3(direction, "light direction")?;
        Ok(DirectionalLight(Light::create(
            "DirectionalLight",
            on,
            color,
            LightKind::Directional { direction },
        )?))
    }

    /// `setDirection(Vector3f)`.
    pub fn set_direction(&self, d: Vector3f) -> Result<()> {
        let d = check_finite3(d, "light direction")?;
        self.update(Self::ALLOW_DIRECTION_WRITE, "setDirection", |v| {
            if let LightKind::Directional { direction } = &mut v.kind {
                *direction = d;
            }
            Ok(())
        })
    }
}

impl Default for DirectionalLight {
    fn default() -> Self {
        Self::new()
    }
}

light_handle!(
    /// `javax.media.j3d.PointLight`: a point source with attenuation 1/(c + l·d + q·d²).
    PointLight
);

fn check_attenuation(a: Point3f) -> Result<Point3f> {
    let a = check_finite3(a, "attenuation")?;
    if a.min_element() < 0.0 {
        return Err(J3dError::IllegalArgument(format!(
            "attenuation coefficients must not be negative, got {a:?}"
        )));
    }
    Ok(a)
}

impl PointLight {
    /// `ALLOW_POSITION_WRITE`.
    pub const ALLOW_POSITION_WRITE: u32 = 19;
    /// `ALLOW_ATTENUATION_WRITE`.
    pub const ALLOW_ATTENUATION_WRITE: u32 = 21;

    /// `new PointLight()`: white, at the origin, attenuation (1, 0, 0).
    pub fn new() -> Self {
        Self::with_position(Color3f::ONE, Point3f::ZERO, Point3f::new(1.0, 0.0, 0.0))
            .expect("valid defaults")
    }

    /// `new PointLight(Color3f color, Point3f position, Point3f attenuation)`.
    pub fn with_position(color: Color3f, position: Point3f, attenuation: Point3f) -> Result<Self> {
        let position = check_finite3(position, "light position")?;
        let attenuation = check_attenuation(attenuation)?;
        Ok(PointLight(Light::create(
            "PointLight",
            true,
            color,
            LightKind::Point {
                position,
                attenuation,
            },
        )?))
    }

    /// `setPosition(Point3f)`.
    pub fn set_position(&self, p: Point3f) -> Result<()> {
        let p = check_finite3(p, "light position")?;
        self.update(Self::ALLOW_POSITION_WRITE, "setPosition", |v| {
            if let LightKind::Point { position, .. } | LightKind::Spot { position, .. } =
                &mut v.kind
            {
                *position = p;
            }
            Ok(())
        })
    }

    /// `setAttenuation(Point3f)`.
    pub fn set_attenuation(&self, a: Point3f) -> Result<()> {
        let a = check_attenuation(a)?;
        self.update(Self::ALLOW_ATTENUATION_WRITE, "setAttenuation", |v| {
            if let LightKind::Point { attenuation, .. } | LightKind::Spot { attenuation, .. } =
                &mut v.kind
            {
                *attenuation = a;
            }
            Ok(())
        })
    }
}

impl Default for PointLight {
    fn default() -> Self {
        Self::new()
    }
}

light_handle!(
    /// `javax.media.j3d.SpotLight`: a point light limited to a cone.
    SpotLight
);

impl SpotLight {
    /// `ALLOW_SPREAD_ANGLE_WRITE`.
    pub const ALLOW_SPREAD_ANGLE_WRITE: u32 = 22;
    /// `ALLOW_CONCENTRATION_WRITE`.
    pub const ALLOW_CONCENTRATION_WRITE: u32 = 24;
    /// `ALLOW_DIRECTION_WRITE`.
    pub const ALLOW_DIRECTION_WRITE: u32 = 26;
    /// `ALLOW_POSITION_WRITE`.
    pub const ALLOW_POSITION_WRITE: u32 = 19;

    /// `new SpotLight()`: white, at the origin, pointing along −Z, spread π, concentration 0.
    pub fn new() -> Self {
        Self::with_cone(
            Color3f::ONE,
            Point3f::ZERO,
            Point3f::new(1.0, 0.0, 0.0),
            Vector3f::new(0.0, 0.0, -1.0),
            PI,
            0.0,
        )
        .expect("valid defaults")
    }

    /// `new SpotLight(color, position, attenuation, direction, spreadAngle, concentration)`.
    /// The spread angle is clamped as Java 3D does (below 0 → 0, above π/2 → π); the
    /// concentration is clamped to [0, 128] (Java 3D passes it to OpenGL, which rejects
    /// values above 128).
    pub fn with_cone(
        color: Color3f,
        position: Point3f,
        attenuation: Point3f,
        direction: Vector3f,
        spread_angle: f32,
        concentration: f32,
    ) -> Result<Self> {
        let position = check_finite3(position, "light position")?;
        let attenuation = check_attenuation(attenuation)?;
        let direction = check_finite3(direction, "spot direction")?;
        if !spread_angle.is_finite() || !concentration.is_finite() {
            return Err(J3dError::IllegalArgument(format!(
                "spread angle and concentration must be finite, got {spread_angle}, {concentration}"
            )));
        }
        Ok(SpotLight(Light::create(
            "SpotLight",
            true,
            color,
            LightKind::Spot {
                position,
                attenuation,
                direction,
                spread_angle: clamp_spread_angle(spread_angle),
                concentration: concentration.clamp(0.0, 128.0),
            },
        )?))
    }

    /// `setSpreadAngle(float)`, clamped as in the constructor.
    pub fn set_spread_angle(&self, a: f32) -> Result<()> {
        if !a.is_finite() {
            return Err(J3dError::IllegalArgument(format!(
                "spread angle must be finite, got {a}"
            )));
        }
        self.update(Self::ALLOW_SPREAD_ANGLE_WRITE, "setSpreadAngle", |v| {
            if let LightKind::Spot { spread_angle, .. } = &mut v.kind {
                *spread_angle = clamp_spread_angle(a);
            }
            Ok(())
        })
    }

    /// `setConcentration(float)`, clamped to [0, 128].
    pub fn set_concentration(&self, c: f32) -> Result<()> {
        if !c.is_finite() {
            return Err(J3dError::IllegalArgument(format!(
                "concentration must be finite, got {c}"
            )));
        }
        self.update(Self::ALLOW_CONCENTRATION_WRITE, "setConcentration", |v| {
            if let LightKind::Spot { concentration, .. } = &mut v.kind {
                *concentration = c.clamp(0.0, 128.0);
            }
            Ok(())
        })
    }

    /// `setDirection(Vector3f)`.
    pub fn set_direction(&self, d: Vector3f) -> Result<()> {
        let d = check_finite3(d, "spot direction")?;
        self.update(Self::ALLOW_DIRECTION_WRITE, "setDirection", |v| {
            if let LightKind::Spot { direction, .. } = &mut v.kind {
                *direction = d;
            }
            Ok(())
        })
    }

    /// `setPosition(Point3f)`, inherited from PointLight.
    pub fn set_position(&self, p: Point3f) -> Result<()> {
        self.as_point_light().set_position(p)
    }

    /// `setAttenuation(Point3f)`, inherited from PointLight.
    pub fn set_attenuation(&self, a: Point3f) -> Result<()> {
        self.as_point_light().set_attenuation(a)
    }

    /// The PointLight methods SpotLight inherits work on both kinds of light.
    fn as_point_light(&self) -> PointLight {
        PointLight(self.0.clone())
    }
}

impl Default for SpotLight {
    fn default() -> Self {
        Self::new()
    }
}
