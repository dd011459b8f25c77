//! `javax.media.j3d.Material`: the ambient, emissive, diffuse and specular reflection
//! coefficients and the shininess of the lighting equation, and which of them a per-vertex
//! colour replaces.

use crate::component::{Component, bits, check_color, component_capabilities};
use crate::error::{J3dError, Result};
use crate::vecmath::Color3f;

/// The fields of a [`Material`] (`javax.media.j3d.Material`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MaterialValues {
    /// Ambient reflection colour Ka (default 0.2 grey).
    pub ambient: Color3f,
    /// Emissive colour Ke (default black).
    pub emissive: Color3f,
    /// Diffuse reflection colour Kd (default white).
    pub diffuse: Color3f,
    /// Specular reflection colour Ks (default white).
    pub specular: Color3f,
    /// Shininess n of the highlight (n·h)^n. `set_shininess` clamps to [1, 128]; the
    /// five-argument constructor stores any value, as Java 3D 1.5.2 does.
    pub shininess: f32,
    /// Whether lighting is enabled (default true).
    pub lighting_enable: bool,
    /// Which component a per-vertex colour replaces (default [`Material::DIFFUSE`]).
    pub color_target: i32,
}

impl Default for MaterialValues {
    fn default() -> Self {
        Self {
            ambient: Color3f::splat(0.2),
            emissive: Color3f::ZERO,
            diffuse: Color3f::ONE,
            specular: Color3f::ONE,
            shininess: 64.0,
            lighting_enable: true,
            color_target: Material::DIFFUSE,
        }
    }
}

/// `javax.media.j3d.Material`: the reflection coefficients of the lighting equation.
#[derive(Clone)]
pub struct Material(pub(crate) Component<MaterialValues>);
component_capabilities!(Material);

impl Default for Material {
    fn default() -> Self {
        Self::new()
    }
}

impl Material {
    /// `ALLOW_COMPONENT_READ`.
    pub const ALLOW_COMPONENT_READ: u32 = 0;
    /// `ALLOW_COMPONENT_WRITE`: needed for every setter on a live material.
    pub const ALLOW_COMPONENT_WRITE: u32 = 1;
    /// colorTarget: per-vertex colours replace the ambient colour.
    pub const AMBIENT: i32 = 0;
    /// colorTarget: per-vertex colours replace the emissive colour.
    pub const EMISSIVE: i32 = 1;
    /// colorTarget: per-vertex colours replace the diffuse colour (the default).
    pub const DIFFUSE: i32 = 2;
    /// colorTarget: per-vertex colours replace the specular colour.
    pub const SPECULAR: i32 = 3;
    /// colorTarget: per-vertex colours replace ambient and diffuse.
    pub const AMBIENT_AND_DIFFUSE: i32 = 4;

    fn wrap(v: MaterialValues) -> Self {
        Self(Component::new(
            "Material",
            v,
            bits(&[Self::ALLOW_COMPONENT_READ]),
        ))
    }

    /// `new Material()`: ambient 0.2, emissive 0, diffuse 1, specular 1, shininess 64.
    pub fn new() -> Self {
        Self::wrap(MaterialValues::default())
    }

    /// `new Material(ambient, emissive, diffuse, specular, shininess)`: note Java's order.
    /// The shininess is stored as given (Java 3D 1.5.2 does not clamp it here; a value
    /// outside [1, 128] then reaches OpenGL, which rejects it: see the renderer's docs).
    pub fn with_colors(
        ambient: Color3f,
        emissive: Color3f,
        diffuse: Color3f,
        specular: Color3f,
        shininess: f32,
    ) -> Result<Self> {
        if !shininess.is_finite() {
            return Err(J3dError::IllegalArgument(format!(
                "shininess must be finite, got {shininess}"
            )));
        }
        Ok(Self::wrap(MaterialValues {
            ambient: check_color(ambient, "ambient colour")?,
            emissive: check_color(emissive, "emissive colour")?,
            diffuse: check_color(diffuse, "diffuse colour")?,
            specular: check_color(specular, "specular colour")?,
            shininess,
            ..MaterialValues::default()
        }))
    }

    /// A copy of every field, read without a capability check (for renderers).
    pub fn values(&self) -> MaterialValues {
        *self.0.read()
    }

    /// `getAmbientColor` etc. in one call, with the READ capability check.
    pub fn get(&self) -> Result<MaterialValues> {
        Ok(*self.0.read_checked(Self::ALLOW_COMPONENT_READ, "get")?)
    }

    /// `setAmbientColor(Color3f)`.
    pub fn set_ambient_color(&self, c: Color3f) -> Result<()> {
        let c = check_color(c, "ambient colour")?;
        self.0
            .write_checked(Self::ALLOW_COMPONENT_WRITE, "setAmbientColor")?
            .ambient = c;
        Ok(())
    }

    /// `setEmissiveColor(Color3f)`.
    pub fn set_emissive_color(&self, c: Color3f) -> Result<()> {
        let c = check_color(c, "emissive colour")?;
        self.0
            .write_checked(Self::ALLOW_COMPONENT_WRITE, "setEmissiveColor")?
            .emissive = c;
        Ok(())
    }

    /// `setDiffuseColor(Color3f)`.
    pub fn set_diffuse_color(&self, c: Color3f) -> Result<()> {
        let c = check_color(c, "diffuse colour")?;
        self.0
            .write_checked(Self::ALLOW_COMPONENT_WRITE, "setDiffuseColor")?
            .diffuse = c;
        Ok(())
    }

    /// `setSpecularColor(Color3f)`.
    pub fn set_specular_color(&self, c: Color3f) -> Result<()> {
        let c = check_color(c, "specular colour")?;
        self.0
            .write_checked(Self::ALLOW_COMPONENT_WRITE, "setSpecularColor")?
            .specular = c;
        Ok(())
    }

    /// `setShininess(float)`: clamped to [1, 128] as Java 3D does; NaN is rejected.
    pub fn set_shininess(&self, s: f32) -> Result<()> {
        if s.is_nan() {
            return Err(J3dError::IllegalArgument(
                "shininess must not be NaN".into(),
            ));
        }
        self.0
            .write_checked(Self::ALLOW_COMPONENT_WRITE, "setShininess")?
            .shininess = s.clamp(1.0, 128.0);
        Ok(())
    }

    /// `setLightingEnable(boolean)`.
    pub fn set_lighting_enable(&self, on: bool) -> Result<()> {
        self.0
            .write_checked(Self::ALLOW_COMPONENT_WRITE, "setLightingEnable")?
            .lighting_enable = on;
        Ok(())
    }

    /// `setColorTarget(int)`: one of AMBIENT, EMISSIVE, DIFFUSE, SPECULAR, AMBIENT_AND_DIFFUSE.
    pub fn set_color_target(&self, target: i32) -> Result<()> {
        if !(0..=4).contains(&target) {
            return Err(J3dError::IllegalArgument(format!(
                "Material colorTarget {target} is not in 0..4"
            )));
        }
        self.0
            .write_checked(Self::ALLOW_COMPONENT_WRITE, "setColorTarget")?
            .color_target = target;
        Ok(())
    }
}
