//! `javax.media.j3d.ColoringAttributes`: the colour of unlit geometry and the shade model
//! (flat, Gouraud, or our per-pixel Phong).

use crate::component::{Component, bits, check_color, component_capabilities};
use crate::error::{J3dError, Result};
use crate::vecmath::Color3f;

/// How colours are interpolated across a primitive.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ShadeModel {
    /// `SHADE_FLAT`: one colour per triangle, that of its last (provoking) vertex.
    Flat,
    /// `SHADE_GOURAUD` (and FASTEST, NICEST): lighting per vertex, colours interpolated.
    Gouraud,
    /// Not in Java 3D: the lighting equation evaluated per pixel with interpolated normals
    /// (the lecture's Phong shading).
    Phong,
}

/// The fields of a [`ColoringAttributes`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ColoringValues {
    /// The colour of unlit geometry (default white).
    pub color: Color3f,
    /// The Java constant given (FASTEST, NICEST, SHADE_FLAT, SHADE_GOURAUD) or [`ColoringAttributes::SHADE_PHONG`].
    pub shade_model: i32,
}

impl ColoringValues {
    /// The shade model the pipeline carries out: only SHADE_FLAT is flat, and FASTEST,
    /// NICEST and SHADE_GOURAUD are all Gouraud, as in Java 3D's OpenGL pipeline.
    pub fn effective_shade_model(&self) -> ShadeModel {
        match self.shade_model {
            ColoringAttributes::SHADE_FLAT => ShadeModel::Flat,
            ColoringAttributes::SHADE_PHONG => ShadeModel::Phong,
            _ => ShadeModel::Gouraud,
        }
    }
}

/// `javax.media.j3d.ColoringAttributes`: the unlit colour and the shade model.
#[derive(Clone)]
pub struct ColoringAttributes(pub(crate) Component<ColoringValues>);
component_capabilities!(ColoringAttributes);

impl Default for ColoringAttributes {
    fn default() -> Self {
        Self::new()
    }
}

impl ColoringAttributes {
    /// `FASTEST` (carried out as Gouraud).
    pub const FASTEST: i32 = 0;
    /// `NICEST` (carried out as Gouraud).
    pub const NICEST: i32 = 1;
    /// `SHADE_FLAT`.
    pub const SHADE_FLAT: i32 = 2;
    /// `SHADE_GOURAUD` (the default).
    pub const SHADE_GOURAUD: i32 = 3;
    /// Our extension: per-pixel Phong shading (the lecture's third shading method).
    pub const SHADE_PHONG: i32 = 100;
    /// `ALLOW_COLOR_READ`.
    pub const ALLOW_COLOR_READ: u32 = 0;
    /// `ALLOW_COLOR_WRITE`.
    pub const ALLOW_COLOR_WRITE: u32 = 1;
    /// `ALLOW_SHADE_MODEL_READ`.
    pub const ALLOW_SHADE_MODEL_READ: u32 = 2;
    /// `ALLOW_SHADE_MODEL_WRITE`.
    pub const ALLOW_SHADE_MODEL_WRITE: u32 = 3;

    /// `new ColoringAttributes()`: white, SHADE_GOURAUD.
    pub fn new() -> Self {
        Self::wrap(ColoringValues {
            color: Color3f::ONE,
            shade_model: Self::SHADE_GOURAUD,
        })
    }

    fn wrap(v: ColoringValues) -> Self {
        Self(Component::new(
            "ColoringAttributes",
            v,
            bits(&[Self::ALLOW_COLOR_READ, Self::ALLOW_SHADE_MODEL_READ]),
        ))
    }

    fn check_model(m: i32) -> Result<i32> {
        match m {
            0..=3 | Self::SHADE_PHONG => Ok(m),
            _ => Err(J3dError::IllegalArgument(format!(
                "ColoringAttributes shade model {m} is not FASTEST, NICEST, SHADE_FLAT, SHADE_GOURAUD or SHADE_PHONG"
            ))),
        }
    }

    /// `new ColoringAttributes(Color3f color, int shadeModel)`.
    pub fn with_color(color: Color3f, shade_model: i32) -> Result<Self> {
        Ok(Self::wrap(ColoringValues {
            color: check_color(color, "ColoringAttributes colour")?,
            shade_model: Self::check_model(shade_model)?,
        }))
    }

    /// A copy of the fields, without a capability check.
    pub fn values(&self) -> ColoringValues {
        *self.0.read()
    }

    /// `setShadeModel(int)`.
    pub fn set_shade_model(&self, m: i32) -> Result<()> {
        let m = Self::check_model(m)?;
        self.0
            .write_checked(Self::ALLOW_SHADE_MODEL_WRITE, "setShadeModel")?
            .shade_model = m;
        Ok(())
    }

    /// `getShadeModel()`.
    pub fn get_shade_model(&self) -> Result<i32> {
        Ok(self
            .0
            .read_checked(Self::ALLOW_SHADE_MODEL_READ, "getShadeModel")?
            .shade_model)
    }

    /// `setColor(Color3f)`.
    pub fn set_color(&self, c: Color3f) -> Result<()> {
        let c = check_color(c, "ColoringAttributes colour")?;
        self.0
            .write_checked(Self::ALLOW_COLOR_WRITE, "setColor")?
            .color = c;
        Ok(())
    }
}
