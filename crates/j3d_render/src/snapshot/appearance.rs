//! Appearance resolution: a Shape3D's Appearance and its node components turned into the
//! state the pipeline needs, with Java 3D's default filled in for every missing component
//! (no Material: unlit; no ColoringAttributes: white, Gouraud; no PolygonAttributes: filled,
//! back faces culled; and so on).

use super::image_cache::ImageCache;
use crate::shading::{BlendFactors, Bump, DEFAULT_FACTORS, SurfaceMaterial, Texturing};
use glam::{Vec3, Vec4};
use j3d_core::{
    Appearance, Material, PolygonAttributes, ShadeModel, TransparencyAttributes, TriangleMesh,
};
use std::sync::Arc;

/// Which faces are discarded.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Cull {
    /// Draw both sides.
    None,
    /// Discard faces whose vertices run clockwise on screen (the default).
    Back,
    /// Discard faces whose vertices run counter-clockwise on screen.
    Front,
}

/// How a shape's fragments combine with the frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Transparency {
    /// Opaque.
    Opaque,
    /// Alpha blending (`src·α + dst·(1−α)`), drawn after the opaque shapes.
    Blended,
    /// A screen-door stipple that keeps `level` of every 16 pixels.
    ScreenDoor {
        /// 0..=16.
        level: u8,
    },
}

/// A Shape3D's Appearance resolved into the state the pipeline needs (Java 3D's defaults
/// filled in for every missing component).
#[derive(Clone, Debug, PartialEq)]
pub struct ResolvedAppearance {
    /// Lighting on (a Material with lighting enabled, and the geometry has normals).
    pub lit: bool,
    /// The material (valid when lit).
    pub material: SurfaceMaterial,
    /// Which material colour per-vertex colours replace.
    pub color_target: i32,
    /// Use the per-vertex colours of the geometry.
    pub vertex_colors: bool,
    /// Unlit colour: ColoringAttributes colour or white.
    pub unlit_color: Vec3,
    /// 1 − transparency.
    pub alpha: f32,
    /// Flat, Gouraud or Phong.
    pub shade: ShadeModel,
    /// Face culling.
    pub cull: Cull,
    /// Two-sided lighting (lit shapes only: back faces lit with the flipped normal).
    pub two_sided: bool,
    /// Opaque, blended or screen door.
    pub transparency: Transparency,
    /// Blend factors (source, destination) of a blended shape.
    pub blend_factors: BlendFactors,
    /// Depth test on.
    pub depth_test: bool,
    /// Depth writes on (already off for blended shapes when the View freezes depth).
    pub depth_write: bool,
    /// POLYGON_FILL, POLYGON_LINE or POLYGON_POINT.
    pub polygon_mode: i32,
    /// The texture stage, if the appearance has an enabled texture with an image.
    pub texturing: Option<Texturing>,
    /// Texture coordinates computed from positions, if any.
    pub tex_coord_generation: Option<j3d_core::TexCoordGenerationValues>,
    /// Bump or normal mapping (lit shapes only; makes the shape Phong shaded).
    pub bump: Option<Arc<Bump>>,
    /// Line width in whole pixels (LineAttributes, rounded as OpenGL does, at least 1).
    pub line_width: u32,
    /// Point size in whole pixels (PointAttributes, rounded, at least 1).
    pub point_size: u32,
    /// Casts shadows (RenderingAttributes, our extension; never a BLENDED shape).
    pub casts_shadows: bool,
    /// Shadows fall on it (RenderingAttributes, our extension).
    pub receives_shadows: bool,
    /// Reflectivity, transmissivity and index of refraction for the ray tracer
    /// (OpticalAttributes; the defaults without one). The rasterizer ignores them.
    pub optics: j3d_core::OpticalValues,
}

/// A width in pixels as OpenGL rasterizes it without antialiasing: rounded, at least 1.
fn whole_pixels(w: f32) -> u32 {
    (w.round() as u32).max(1)
}

impl ResolvedAppearance {
    /// The shade model the shape is drawn with: the renderer's override (lit shapes only) or
    /// its own; a bump map needs per-pixel (Phong) shading, and an unlit shape has no
    /// lighting to evaluate per pixel, so Phong falls back to Gouraud there.
    pub fn effective_shade(&self, shade_override: Option<ShadeModel>) -> ShadeModel {
        if !self.lit {
            return match self.shade {
                ShadeModel::Phong => ShadeModel::Gouraud,
                own => own,
            };
        }
        if self.bump.is_some() {
            return ShadeModel::Phong;
        }
        shade_override.unwrap_or(self.shade)
    }
}

/// OpenGL accepts shininess in [0, 128] and ignores other values, keeping the previous one:
/// 0 in a fresh context. Java 3D 1.5.2's five-argument Material constructor passes any value
/// through, so a Material built with shininess 150 shows full-strength specular on every
/// lit vertex (StaticSceneExample). `set_shininess` clamps and never gets here.
pub fn gl_shininess(s: f32) -> f32 {
    if (0.0..=128.0).contains(&s) { s } else { 0.0 }
}

/// The warning for the shininess values among `shininess` that [`gl_shininess`] does not
/// draw as written, one per value, smallest first: the picture is Java 3D's on Mesa, and
/// the warning says so and what `setShininess` would have made of the value.
pub fn shininess_warnings(shininess: impl IntoIterator<Item = f32>) -> Vec<String> {
    let mut odd: Vec<f32> = shininess
        .into_iter()
        .filter(|&s| gl_shininess(s) != s)
        .collect();
    odd.sort_by(f32::total_cmp);
    odd.dedup();
    odd.iter()
        .map(|s| {
            format!(
                "Material shininess {s} lies outside [1, 128]: drawn as Java 3D on Mesa draws it \
                 (OpenGL refuses an exponent outside [0, 128] and keeps its previous one, 0: \
                 full-strength specular on every lit point); setShininess would clamp it to {}",
                s.clamp(1.0, 128.0)
            )
        })
        .collect()
}

pub fn resolve_appearance(
    app: Option<&Appearance>,
    mesh: &TriangleMesh,
    freeze_transparent: bool,
    images: &mut ImageCache,
) -> ResolvedAppearance {
    let v = app.map(|a| a.values()).unwrap_or_default();
    let mat = v.material.as_ref().map(Material::values);
    let lit = mat.is_some_and(|m| m.lighting_enable) && !mesh.normals.is_empty();
    let m = mat.unwrap_or_default();
    let coloring = v.coloring_attributes.as_ref().map(|c| c.values());
    let polygon = v
        .polygon_attributes
        .as_ref()
        .map(|p| p.values())
        .unwrap_or_default();
    let rendering = v
        .rendering_attributes
        .as_ref()
        .map(|r| r.values())
        .unwrap_or_default();
    let transp = v
        .transparency_attributes
        .as_ref()
        .map(TransparencyAttributes::values);
    let (transparency, alpha) = match transp {
        None => (Transparency::Opaque, 1.0),
        Some(t) if t.mode == TransparencyAttributes::NONE => (Transparency::Opaque, 1.0),
        Some(t) if t.mode == TransparencyAttributes::SCREEN_DOOR => {
            let level = ((1.0 - t.transparency) * 16.0).clamp(0.0, 16.0) as u8;
            (Transparency::ScreenDoor { level }, 1.0)
        }
        Some(t) => (
            Transparency::Blended,
            (1.0 - t.transparency).clamp(0.0, 1.0),
        ),
    };
    let cull = match polygon.cull_face {
        PolygonAttributes::CULL_NONE => Cull::None,
        PolygonAttributes::CULL_FRONT => Cull::Front,
        _ => Cull::Back,
    };
    ResolvedAppearance {
        lit,
        material: SurfaceMaterial {
            emissive: m.emissive,
            ambient: m.ambient,
            diffuse: m.diffuse,
            specular: m.specular,
            shininess: gl_shininess(m.shininess),
        },
        color_target: m.color_target,
        vertex_colors: !mesh.colors.is_empty() && !rendering.ignore_vertex_colors,
        unlit_color: coloring.map_or(Vec3::ONE, |c| c.color),
        alpha,
        shade: coloring.map_or(ShadeModel::Gouraud, |c| c.effective_shade_model()),
        cull,
        two_sided: lit && polygon.back_face_normal_flip && cull != Cull::Back,
        transparency,
        blend_factors: transp.map_or(DEFAULT_FACTORS, |t| (t.src_blend, t.dst_blend)),
        depth_test: rendering.depth_buffer_enable,
        depth_write: rendering.depth_buffer_write_enable
            && !(transparency == Transparency::Blended && freeze_transparent),
        polygon_mode: polygon.polygon_mode,
        texturing: v
            .texture
            .as_ref()
            .and_then(|t| images.texels(t))
            .map(|texels| {
                let ta = v.texture_attributes.as_ref().map(|t| t.values());
                let transform = ta
                    .map(|t| t.transform.matrix().as_mat4())
                    .filter(|m| *m != glam::Mat4::IDENTITY);
                Texturing {
                    texels,
                    transform,
                    mode: ta.map_or(j3d_core::TextureAttributes::REPLACE, |t| t.mode),
                    blend_color: ta.map_or(Vec4::ZERO, |t| t.blend_color),
                    combine: ta.map(|t| t.combine).unwrap_or_default(),
                }
            }),
        tex_coord_generation: v
            .tex_coord_generation
            .as_ref()
            .map(|t| t.values())
            .filter(|t| t.enable),
        bump: v
            .bump_map
            .as_ref()
            .filter(|_| lit)
            .map(|b| Arc::new(Bump::new(b))),
        line_width: whole_pixels(v.line_attributes.map_or(1.0, |l| l.values().line_width)),
        point_size: whole_pixels(v.point_attributes.map_or(1.0, |p| p.values().point_size)),
        // A BLENDED shape lets light through: it does not cast (docs/shadows.md).
        casts_shadows: rendering.casts_shadows && transparency != Transparency::Blended,
        receives_shadows: rendering.receives_shadows,
        optics: v.optical_attributes.map(|o| o.values()).unwrap_or_default(),
    }
}
