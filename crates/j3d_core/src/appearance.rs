//! `Appearance` and the node components it groups: Material, ColoringAttributes,
//! PolygonAttributes, RenderingAttributes and TransparencyAttributes.
//!
//! Every component is a shared handle: two shapes given the same `Material` see the same
//! changes, as in Java. Getters and setters check the capability bits once the component is
//! live or compiled. `values()` returns a plain copy of the fields for the renderer.

use crate::component::{Component, bits, check_color, component_capabilities};
use crate::error::{J3dError, Result};
use crate::vecmath::Color3f;

// ---------------------------------------------------------------------------------------------
// Material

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

// ---------------------------------------------------------------------------------------------
// ColoringAttributes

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

// ---------------------------------------------------------------------------------------------
// PolygonAttributes

/// The fields of a [`PolygonAttributes`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PolygonValues {
    /// POLYGON_POINT, POLYGON_LINE or POLYGON_FILL (default).
    pub polygon_mode: i32,
    /// CULL_NONE, CULL_BACK (default) or CULL_FRONT.
    pub cull_face: i32,
    /// Whether back faces are lit with a flipped normal (default false).
    pub back_face_normal_flip: bool,
    /// Polygon offset (bias), default 0.
    pub polygon_offset: f32,
    /// Polygon offset factor, default 0.
    pub polygon_offset_factor: f32,
}

impl Default for PolygonValues {
    fn default() -> Self {
        Self {
            polygon_mode: PolygonAttributes::POLYGON_FILL,
            cull_face: PolygonAttributes::CULL_BACK,
            back_face_normal_flip: false,
            polygon_offset: 0.0,
            polygon_offset_factor: 0.0,
        }
    }
}

/// `javax.media.j3d.PolygonAttributes`: culling and fill mode.
#[derive(Clone)]
pub struct PolygonAttributes(pub(crate) Component<PolygonValues>);
component_capabilities!(PolygonAttributes);

impl Default for PolygonAttributes {
    fn default() -> Self {
        Self::new()
    }
}

impl PolygonAttributes {
    /// `POLYGON_POINT`: vertices only.
    pub const POLYGON_POINT: i32 = 0;
    /// `POLYGON_LINE`: wire frame.
    pub const POLYGON_LINE: i32 = 1;
    /// `POLYGON_FILL` (the default).
    pub const POLYGON_FILL: i32 = 2;
    /// `CULL_NONE`.
    pub const CULL_NONE: i32 = 0;
    /// `CULL_BACK` (the default).
    pub const CULL_BACK: i32 = 1;
    /// `CULL_FRONT`.
    pub const CULL_FRONT: i32 = 2;
    /// `ALLOW_CULL_FACE_READ`.
    pub const ALLOW_CULL_FACE_READ: u32 = 0;
    /// `ALLOW_CULL_FACE_WRITE`.
    pub const ALLOW_CULL_FACE_WRITE: u32 = 1;
    /// `ALLOW_MODE_READ`.
    pub const ALLOW_MODE_READ: u32 = 2;
    /// `ALLOW_MODE_WRITE`.
    pub const ALLOW_MODE_WRITE: u32 = 3;

    /// `new PolygonAttributes()`: POLYGON_FILL, CULL_BACK.
    pub fn new() -> Self {
        Self::wrap(PolygonValues::default())
    }

    fn wrap(v: PolygonValues) -> Self {
        Self(Component::new("PolygonAttributes", v, bits(&[0, 2, 4, 6])))
    }

    fn check(mode: i32, cull: i32) -> Result<()> {
        if !(0..=2).contains(&mode) {
            return Err(J3dError::IllegalArgument(format!(
                "polygon mode {mode} is not POINT, LINE or FILL"
            )));
        }
        if !(0..=2).contains(&cull) {
            return Err(J3dError::IllegalArgument(format!(
                "cull face {cull} is not CULL_NONE, CULL_BACK or CULL_FRONT"
            )));
        }
        Ok(())
    }

    /// `new PolygonAttributes(int polygonMode, int cullFace, float polygonOffset)`.
    pub fn with_modes(polygon_mode: i32, cull_face: i32, polygon_offset: f32) -> Result<Self> {
        Self::check(polygon_mode, cull_face)?;
        Ok(Self::wrap(PolygonValues {
            polygon_mode,
            cull_face,
            polygon_offset,
            ..Default::default()
        }))
    }

    /// `new PolygonAttributes(polygonMode, cullFace, polygonOffset, backFaceNormalFlip)`.
    pub fn with_normal_flip(
        polygon_mode: i32,
        cull_face: i32,
        polygon_offset: f32,
        flip: bool,
    ) -> Result<Self> {
        Self::check(polygon_mode, cull_face)?;
        Ok(Self::wrap(PolygonValues {
            polygon_mode,
            cull_face,
            polygon_offset,
            back_face_normal_flip: flip,
            ..Default::default()
        }))
    }

    /// A copy of the fields, without a capability check.
    pub fn values(&self) -> PolygonValues {
        *self.0.read()
    }

    /// `setPolygonMode(int)`.
    pub fn set_polygon_mode(&self, mode: i32) -> Result<()> {
        Self::check(mode, Self::CULL_NONE)?;
        self.0
            .write_checked(Self::ALLOW_MODE_WRITE, "setPolygonMode")?
            .polygon_mode = mode;
        Ok(())
    }

    /// `setCullFace(int)`.
    pub fn set_cull_face(&self, cull: i32) -> Result<()> {
        Self::check(Self::POLYGON_FILL, cull)?;
        self.0
            .write_checked(Self::ALLOW_CULL_FACE_WRITE, "setCullFace")?
            .cull_face = cull;
        Ok(())
    }

    /// `setBackFaceNormalFlip(boolean)`.
    pub fn set_back_face_normal_flip(&self, flip: bool) -> Result<()> {
        self.0
            .write_checked(7, "setBackFaceNormalFlip")?
            .back_face_normal_flip = flip;
        Ok(())
    }
}

// ---------------------------------------------------------------------------------------------
// RenderingAttributes

/// The fields of a [`RenderingAttributes`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RenderingValues {
    /// Depth test on (default true).
    pub depth_buffer_enable: bool,
    /// Depth writes on (default true).
    pub depth_buffer_write_enable: bool,
    /// Whether per-vertex colours are ignored (default false).
    pub ignore_vertex_colors: bool,
    /// Whether the geometry is drawn at all (default true).
    pub visible: bool,
}

impl Default for RenderingValues {
    fn default() -> Self {
        Self {
            depth_buffer_enable: true,
            depth_buffer_write_enable: true,
            ignore_vertex_colors: false,
            visible: true,
        }
    }
}

/// `javax.media.j3d.RenderingAttributes` (the parts that lighting and depth need).
#[derive(Clone)]
pub struct RenderingAttributes(pub(crate) Component<RenderingValues>);
component_capabilities!(RenderingAttributes);

impl Default for RenderingAttributes {
    fn default() -> Self {
        Self::new()
    }
}

impl RenderingAttributes {
    /// `ALLOW_IGNORE_VERTEX_COLORS_READ`.
    pub const ALLOW_IGNORE_VERTEX_COLORS_READ: u32 = 8;
    /// `ALLOW_IGNORE_VERTEX_COLORS_WRITE`.
    pub const ALLOW_IGNORE_VERTEX_COLORS_WRITE: u32 = 9;
    /// `ALLOW_VISIBLE_READ`.
    pub const ALLOW_VISIBLE_READ: u32 = 10;
    /// `ALLOW_VISIBLE_WRITE`.
    pub const ALLOW_VISIBLE_WRITE: u32 = 11;
    /// `ALLOW_DEPTH_ENABLE_READ`.
    pub const ALLOW_DEPTH_ENABLE_READ: u32 = 12;
    /// `ALLOW_DEPTH_ENABLE_WRITE`.
    pub const ALLOW_DEPTH_ENABLE_WRITE: u32 = 13;

    /// `new RenderingAttributes()`: depth test and writes on, vertex colours used.
    pub fn new() -> Self {
        Self(Component::new(
            "RenderingAttributes",
            RenderingValues::default(),
            bits(&[8, 10, 12]),
        ))
    }

    /// A copy of the fields, without a capability check.
    pub fn values(&self) -> RenderingValues {
        *self.0.read()
    }

    /// `setIgnoreVertexColors(boolean)`.
    pub fn set_ignore_vertex_colors(&self, on: bool) -> Result<()> {
        self.0
            .write_checked(
                Self::ALLOW_IGNORE_VERTEX_COLORS_WRITE,
                "setIgnoreVertexColors",
            )?
            .ignore_vertex_colors = on;
        Ok(())
    }

    /// `setVisible(boolean)`.
    pub fn set_visible(&self, on: bool) -> Result<()> {
        self.0
            .write_checked(Self::ALLOW_VISIBLE_WRITE, "setVisible")?
            .visible = on;
        Ok(())
    }

    /// `setDepthBufferEnable(boolean)`.
    pub fn set_depth_buffer_enable(&self, on: bool) -> Result<()> {
        self.0
            .write_checked(Self::ALLOW_DEPTH_ENABLE_WRITE, "setDepthBufferEnable")?
            .depth_buffer_enable = on;
        Ok(())
    }

    /// `setDepthBufferWriteEnable(boolean)`.
    pub fn set_depth_buffer_write_enable(&self, on: bool) -> Result<()> {
        self.0
            .write_checked(Self::ALLOW_DEPTH_ENABLE_WRITE, "setDepthBufferWriteEnable")?
            .depth_buffer_write_enable = on;
        Ok(())
    }
}

// ---------------------------------------------------------------------------------------------
// TransparencyAttributes

/// The fields of a [`TransparencyAttributes`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TransparencyValues {
    /// FASTEST, NICEST, BLENDED, SCREEN_DOOR or NONE (default).
    pub mode: i32,
    /// 0 = opaque, 1 = fully transparent; alpha = 1 − transparency.
    pub transparency: f32,
    /// Source blend factor (default BLEND_SRC_ALPHA).
    pub src_blend: i32,
    /// Destination blend factor (default BLEND_ONE_MINUS_SRC_ALPHA).
    pub dst_blend: i32,
}

impl TransparencyValues {
    /// True for FASTEST, NICEST and BLENDED: alpha blending in the transparent pass,
    /// whatever the transparency value (Java 3D's `useAlpha`).
    pub fn is_blended(&self) -> bool {
        self.mode < TransparencyAttributes::SCREEN_DOOR
    }
}

/// `javax.media.j3d.TransparencyAttributes`.
#[derive(Clone)]
pub struct TransparencyAttributes(pub(crate) Component<TransparencyValues>);
component_capabilities!(TransparencyAttributes);

impl Default for TransparencyAttributes {
    fn default() -> Self {
        Self::new()
    }
}

impl TransparencyAttributes {
    /// `FASTEST` (blended).
    pub const FASTEST: i32 = 0;
    /// `NICEST` (blended).
    pub const NICEST: i32 = 1;
    /// `BLENDED`.
    pub const BLENDED: i32 = 2;
    /// `SCREEN_DOOR`: a stipple pattern, drawn as opaque.
    pub const SCREEN_DOOR: i32 = 3;
    /// `NONE` (the default).
    pub const NONE: i32 = 4;
    /// `BLEND_ZERO`.
    pub const BLEND_ZERO: i32 = 0;
    /// `BLEND_ONE`.
    pub const BLEND_ONE: i32 = 1;
    /// `BLEND_SRC_ALPHA`.
    pub const BLEND_SRC_ALPHA: i32 = 2;
    /// `BLEND_ONE_MINUS_SRC_ALPHA`.
    pub const BLEND_ONE_MINUS_SRC_ALPHA: i32 = 3;
    /// `BLEND_DST_COLOR` (source factor only).
    pub const BLEND_DST_COLOR: i32 = 4;
    /// `BLEND_ONE_MINUS_DST_COLOR` (source factor only).
    pub const BLEND_ONE_MINUS_DST_COLOR: i32 = 5;
    /// `BLEND_SRC_COLOR` (destination factor only).
    pub const BLEND_SRC_COLOR: i32 = 6;
    /// `BLEND_ONE_MINUS_SRC_COLOR` (destination factor only).
    pub const BLEND_ONE_MINUS_SRC_COLOR: i32 = 7;
    /// `ALLOW_MODE_WRITE`.
    pub const ALLOW_MODE_WRITE: u32 = 1;
    /// `ALLOW_VALUE_WRITE`.
    pub const ALLOW_VALUE_WRITE: u32 = 3;
    /// `ALLOW_BLEND_FUNCTION_WRITE`.
    pub const ALLOW_BLEND_FUNCTION_WRITE: u32 = 5;

    /// `new TransparencyAttributes(int tMode, float tVal, int srcBlendFunction, int dstBlendFunction)`.
    pub fn with_blend_functions(mode: i32, transparency: f32, src: i32, dst: i32) -> Result<Self> {
        let t = Self::with_mode(mode, transparency)?;
        t.set_src_blend_function(src)?;
        t.set_dst_blend_function(dst)?;
        Ok(t)
    }

    /// `setSrcBlendFunction(int)`: ZERO, ONE, SRC_ALPHA, ONE_MINUS_SRC_ALPHA, DST_COLOR or
    /// ONE_MINUS_DST_COLOR.
    pub fn set_src_blend_function(&self, f: i32) -> Result<()> {
        if !(0..=5).contains(&f) {
            return Err(J3dError::IllegalArgument(format!(
                "source blend function {f} is not allowed"
            )));
        }
        self.0
            .write_checked(Self::ALLOW_BLEND_FUNCTION_WRITE, "setSrcBlendFunction")?
            .src_blend = f;
        Ok(())
    }

    /// `setDstBlendFunction(int)`: ZERO, ONE, SRC_ALPHA, ONE_MINUS_SRC_ALPHA, SRC_COLOR or
    /// ONE_MINUS_SRC_COLOR.
    pub fn set_dst_blend_function(&self, f: i32) -> Result<()> {
        if !matches!(f, 0..=3 | 6 | 7) {
            return Err(J3dError::IllegalArgument(format!(
                "destination blend function {f} is not allowed"
            )));
        }
        self.0
            .write_checked(Self::ALLOW_BLEND_FUNCTION_WRITE, "setDstBlendFunction")?
            .dst_blend = f;
        Ok(())
    }

    /// `new TransparencyAttributes()`: NONE, 0.0.
    pub fn new() -> Self {
        Self::wrap(TransparencyValues {
            mode: Self::NONE,
            transparency: 0.0,
            src_blend: Self::BLEND_SRC_ALPHA,
            dst_blend: Self::BLEND_ONE_MINUS_SRC_ALPHA,
        })
    }

    fn wrap(v: TransparencyValues) -> Self {
        Self(Component::new(
            "TransparencyAttributes",
            v,
            bits(&[0, 2, 4]),
        ))
    }

    /// `new TransparencyAttributes(int tMode, float tVal)`.
    pub fn with_mode(mode: i32, transparency: f32) -> Result<Self> {
        if !(0..=4).contains(&mode) {
            return Err(J3dError::IllegalArgument(format!(
                "transparency mode {mode} is not in 0..4"
            )));
        }
        if !transparency.is_finite() {
            return Err(J3dError::IllegalArgument(format!(
                "transparency must be finite, got {transparency}"
            )));
        }
        let t = Self::new();
        {
            let mut v = t.0.write_unchecked();
            v.mode = mode;
            v.transparency = transparency;
        }
        Ok(t)
    }

    /// A copy of the fields, without a capability check.
    pub fn values(&self) -> TransparencyValues {
        *self.0.read()
    }

    /// `setTransparency(float)` (not clamped, as in Java 3D; NaN is rejected).
    pub fn set_transparency(&self, t: f32) -> Result<()> {
        if !t.is_finite() {
            return Err(J3dError::IllegalArgument(format!(
                "transparency must be finite, got {t}"
            )));
        }
        self.0
            .write_checked(Self::ALLOW_VALUE_WRITE, "setTransparency")?
            .transparency = t;
        Ok(())
    }

    /// `setTransparencyMode(int)`.
    pub fn set_transparency_mode(&self, mode: i32) -> Result<()> {
        if !(0..=4).contains(&mode) {
            return Err(J3dError::IllegalArgument(format!(
                "transparency mode {mode} is not in 0..4"
            )));
        }
        self.0
            .write_checked(Self::ALLOW_MODE_WRITE, "setTransparencyMode")?
            .mode = mode;
        Ok(())
    }
}

// ---------------------------------------------------------------------------------------------
// Appearance

/// What a LineAttributes holds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LineValues {
    /// The width in pixels (1).
    pub line_width: f32,
}

/// `javax.media.j3d.LineAttributes`: how wide lines are drawn (LineArrays, and the edges of
/// POLYGON_LINE polygons). As in OpenGL without antialiasing, the width is rounded to whole
/// pixels (at least 1) and a line is widened across its minor axis.
#[derive(Clone)]
pub struct LineAttributes(pub(crate) Component<LineValues>);
component_capabilities!(LineAttributes);

impl Default for LineAttributes {
    fn default() -> Self {
        Self::new()
    }
}

impl LineAttributes {
    /// `ALLOW_WIDTH_READ`.
    pub const ALLOW_WIDTH_READ: u32 = 0;
    /// `ALLOW_WIDTH_WRITE`.
    pub const ALLOW_WIDTH_WRITE: u32 = 1;

    /// `new LineAttributes()`: width 1.
    pub fn new() -> Self {
        Self(Component::new(
            "LineAttributes",
            LineValues { line_width: 1.0 },
            bits(&[Self::ALLOW_WIDTH_READ, 2, 4]),
        ))
    }

    /// `new LineAttributes(width, PATTERN_SOLID, false)`.
    pub fn with_width(width: f32) -> Result<Self> {
        let l = Self::new();
        l.set_line_width(width)?;
        Ok(l)
    }

    /// A copy of the fields, without a capability check.
    pub fn values(&self) -> LineValues {
        *self.0.read()
    }

    /// `setLineWidth(float)`: a finite width > 0 (OpenGL refuses others).
    pub fn set_line_width(&self, width: f32) -> Result<()> {
        let width = check_pixels(width, "LineAttributes.setLineWidth")?;
        self.0
            .write_checked(Self::ALLOW_WIDTH_WRITE, "setLineWidth")?
            .line_width = width;
        Ok(())
    }
}

/// What a PointAttributes holds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointValues {
    /// The size in pixels (1).
    pub point_size: f32,
}

/// `javax.media.j3d.PointAttributes`: how big points are drawn (PointArrays, and the vertices
/// of POLYGON_POINT polygons): squares of the size rounded to whole pixels (at least 1),
/// centred on the vertex, as OpenGL draws points without antialiasing.
#[derive(Clone)]
pub struct PointAttributes(pub(crate) Component<PointValues>);
component_capabilities!(PointAttributes);

impl Default for PointAttributes {
    fn default() -> Self {
        Self::new()
    }
}

impl PointAttributes {
    /// `ALLOW_SIZE_READ`.
    pub const ALLOW_SIZE_READ: u32 = 0;
    /// `ALLOW_SIZE_WRITE`.
    pub const ALLOW_SIZE_WRITE: u32 = 1;

    /// `new PointAttributes()`: size 1.
    pub fn new() -> Self {
        Self(Component::new(
            "PointAttributes",
            PointValues { point_size: 1.0 },
            bits(&[Self::ALLOW_SIZE_READ, 2]),
        ))
    }

    /// `new PointAttributes(size, false)`.
    pub fn with_size(size: f32) -> Result<Self> {
        let p = Self::new();
        p.set_point_size(size)?;
        Ok(p)
    }

    /// A copy of the fields, without a capability check.
    pub fn values(&self) -> PointValues {
        *self.0.read()
    }

    /// `setPointSize(float)`: a finite size > 0.
    pub fn set_point_size(&self, size: f32) -> Result<()> {
        let size = check_pixels(size, "PointAttributes.setPointSize")?;
        self.0
            .write_checked(Self::ALLOW_SIZE_WRITE, "setPointSize")?
            .point_size = size;
        Ok(())
    }
}

/// The largest line width and point size drawn (Mesa's limit); larger values are clamped.
pub const MAX_PIXEL_WIDTH: f32 = 255.0;

fn check_pixels(v: f32, method: &str) -> Result<f32> {
    if v.is_finite() && v > 0.0 {
        Ok(v.min(MAX_PIXEL_WIDTH))
    } else {
        Err(J3dError::IllegalArgument(format!(
            "{method}: {v} is not a finite number of pixels > 0"
        )))
    }
}

/// The components of an [`Appearance`]; `None` means "that component's defaults".
#[derive(Clone, Default)]
pub struct AppearanceValues {
    /// The material; `None` switches lighting off.
    pub material: Option<Material>,
    /// Unlit colour and shade model.
    pub coloring_attributes: Option<ColoringAttributes>,
    /// Cull face and polygon mode.
    pub polygon_attributes: Option<PolygonAttributes>,
    /// Depth and vertex-colour switches.
    pub rendering_attributes: Option<RenderingAttributes>,
    /// Transparency mode and value.
    pub transparency_attributes: Option<TransparencyAttributes>,
    /// The texture.
    pub texture: Option<crate::texture::Texture>,
    /// How the texture combines with the colour (REPLACE when `None`).
    pub texture_attributes: Option<crate::texture::TextureAttributes>,
    /// Texture coordinates computed from positions.
    pub tex_coord_generation: Option<crate::tex_coord_generation::TexCoordGeneration>,
    /// Bump or normal map (our extension).
    pub bump_map: Option<crate::texture::BumpMap>,
    /// Line width.
    pub line_attributes: Option<LineAttributes>,
    /// Point size.
    pub point_attributes: Option<PointAttributes>,
}

/// `javax.media.j3d.Appearance`: the bundle of node components a Shape3D is drawn with.
#[derive(Clone)]
pub struct Appearance(pub(crate) Component<AppearanceValues>);
component_capabilities!(Appearance);

impl Default for Appearance {
    fn default() -> Self {
        Self::new()
    }
}

macro_rules! appearance_slot {
    ($set:ident, $get:ident, $field:ident, $ty:ty, $read:expr, $write:expr, $jset:literal, $jget:literal) => {
        #[doc = concat!("`", $jset, "`: installs (or with `None` removes) the component.")]
        pub fn $set(&self, c: impl Into<Option<$ty>>) -> Result<()> {
            let c = c.into();
            let mut v = self.0.write_checked($write, $jset)?;
            // The live users of this appearance now use the new component instead of the old.
            let users = self.0.live_count();
            if let Some(old) = &v.$field {
                old.0.adjust_live(users, false);
            }
            if let Some(new) = &c {
                new.0.adjust_live(users, true);
            }
            v.$field = c;
            Ok(())
        }
        #[doc = concat!("`", $jget, "`.")]
        pub fn $get(&self) -> Result<Option<$ty>> {
            Ok(self.0.read_checked($read, $jget)?.$field.clone())
        }
    };
}

impl Appearance {
    /// `ALLOW_MATERIAL_READ`.
    pub const ALLOW_MATERIAL_READ: u32 = 0;
    /// `ALLOW_MATERIAL_WRITE`.
    pub const ALLOW_MATERIAL_WRITE: u32 = 1;
    /// `ALLOW_COLORING_ATTRIBUTES_READ`.
    pub const ALLOW_COLORING_ATTRIBUTES_READ: u32 = 8;
    /// `ALLOW_COLORING_ATTRIBUTES_WRITE`.
    pub const ALLOW_COLORING_ATTRIBUTES_WRITE: u32 = 9;
    /// `ALLOW_TRANSPARENCY_ATTRIBUTES_READ`.
    pub const ALLOW_TRANSPARENCY_ATTRIBUTES_READ: u32 = 10;
    /// `ALLOW_TRANSPARENCY_ATTRIBUTES_WRITE`.
    pub const ALLOW_TRANSPARENCY_ATTRIBUTES_WRITE: u32 = 11;
    /// `ALLOW_RENDERING_ATTRIBUTES_READ`.
    pub const ALLOW_RENDERING_ATTRIBUTES_READ: u32 = 12;
    /// `ALLOW_RENDERING_ATTRIBUTES_WRITE`.
    pub const ALLOW_RENDERING_ATTRIBUTES_WRITE: u32 = 13;
    /// `ALLOW_POLYGON_ATTRIBUTES_READ`.
    pub const ALLOW_POLYGON_ATTRIBUTES_READ: u32 = 14;
    /// `ALLOW_POLYGON_ATTRIBUTES_WRITE`.
    pub const ALLOW_POLYGON_ATTRIBUTES_WRITE: u32 = 15;

    /// `new Appearance()`: every component null.
    pub fn new() -> Self {
        Self(Component::new(
            "Appearance",
            AppearanceValues::default(),
            bits(&[0, 2, 4, 6, 8, 10, 12, 14, 16, 18, 20]),
        ))
    }

    /// The components, without a capability check (for renderers).
    pub fn values(&self) -> AppearanceValues {
        self.0.read().clone()
    }

    appearance_slot!(
        set_material,
        get_material,
        material,
        Material,
        0,
        1,
        "setMaterial",
        "getMaterial"
    );
    appearance_slot!(
        set_line_attributes,
        get_line_attributes,
        line_attributes,
        LineAttributes,
        16,
        17,
        "setLineAttributes",
        "getLineAttributes"
    );
    appearance_slot!(
        set_point_attributes,
        get_point_attributes,
        point_attributes,
        PointAttributes,
        18,
        19,
        "setPointAttributes",
        "getPointAttributes"
    );
    appearance_slot!(
        set_coloring_attributes,
        get_coloring_attributes,
        coloring_attributes,
        ColoringAttributes,
        8,
        9,
        "setColoringAttributes",
        "getColoringAttributes"
    );
    appearance_slot!(
        set_transparency_attributes,
        get_transparency_attributes,
        transparency_attributes,
        TransparencyAttributes,
        10,
        11,
        "setTransparencyAttributes",
        "getTransparencyAttributes"
    );
    appearance_slot!(
        set_rendering_attributes,
        get_rendering_attributes,
        rendering_attributes,
        RenderingAttributes,
        12,
        13,
        "setRenderingAttributes",
        "getRenderingAttributes"
    );
    appearance_slot!(
        set_polygon_attributes,
        get_polygon_attributes,
        polygon_attributes,
        PolygonAttributes,
        14,
        15,
        "setPolygonAttributes",
        "getPolygonAttributes"
    );

    appearance_slot!(
        set_texture,
        get_texture,
        texture,
        crate::texture::Texture,
        2,
        3,
        "setTexture",
        "getTexture"
    );
    appearance_slot!(
        set_texture_attributes,
        get_texture_attributes,
        texture_attributes,
        crate::texture::TextureAttributes,
        6,
        7,
        "setTextureAttributes",
        "getTextureAttributes"
    );
    appearance_slot!(
        set_tex_coord_generation,
        get_tex_coord_generation,
        tex_coord_generation,
        crate::tex_coord_generation::TexCoordGeneration,
        4,
        5,
        "setTexCoordGeneration",
        "getTexCoordGeneration"
    );

    appearance_slot!(
        set_bump_map,
        get_bump_map,
        bump_map,
        crate::texture::BumpMap,
        2,
        3,
        "setBumpMap",
        "getBumpMap"
    );

    /// Applies `mark` to the appearance and to every component it holds.
    pub(crate) fn mark(&self, mark: crate::node::Mark) {
        mark.apply(&self.0);
        let v = self.0.read();
        if let Some(c) = &v.material {
            mark.apply(&c.0)
        }
        if let Some(c) = &v.coloring_attributes {
            mark.apply(&c.0)
        }
        if let Some(c) = &v.polygon_attributes {
            mark.apply(&c.0)
        }
        if let Some(c) = &v.rendering_attributes {
            mark.apply(&c.0)
        }
        if let Some(c) = &v.transparency_attributes {
            mark.apply(&c.0)
        }
        if let Some(c) = &v.texture {
            mark.apply(&c.0)
        }
        if let Some(c) = &v.texture_attributes {
            mark.apply(&c.0)
        }
        if let Some(c) = &v.tex_coord_generation {
            mark.apply(&c.0)
        }
        if let Some(c) = &v.bump_map {
            mark.apply(&c.0)
        }
        if let Some(c) = &v.line_attributes {
            mark.apply(&c.0)
        }
        if let Some(c) = &v.point_attributes {
            mark.apply(&c.0)
        }
    }
}
