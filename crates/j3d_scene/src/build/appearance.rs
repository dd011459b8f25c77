//! Appearances and their node components.

use super::texture::texture_attributes;
use super::{Builder, Built, v3, v4};
use crate::format::*;
use j3d_core::{
    Appearance, ColoringAttributes, LineAttributes, Material, OpticalAttributes, PointAttributes,
    PolygonAttributes, RenderingAttributes, TexCoordGeneration, TransparencyAttributes,
};

impl Builder<'_> {
    /// The Appearance of an entry, with every node component it gives.
    pub(super) fn appearance(&self, d: &AppearanceDesc) -> Built<Appearance> {
        let app = Appearance::new();
        if let Some(m) = &d.material {
            let mat = Material::with_colors(
                v3(m.ambient_color),
                v3(m.emissive_color),
                v3(m.diffuse_color),
                v3(m.specular_color),
                m.shininess,
            )?;
            mat.set_lighting_enable(m.lighting_enable)?;
            app.set_material(mat)?;
        }
        if let Some(c) = &d.coloring_attributes {
            let model = match c.shade_model {
                ShadeModelDesc::FASTEST => ColoringAttributes::FASTEST,
                ShadeModelDesc::NICEST => ColoringAttributes::NICEST,
                ShadeModelDesc::SHADE_FLAT => ColoringAttributes::SHADE_FLAT,
                ShadeModelDesc::SHADE_GOURAUD => ColoringAttributes::SHADE_GOURAUD,
                ShadeModelDesc::SHADE_PHONG => ColoringAttributes::SHADE_PHONG,
            };
            app.set_coloring_attributes(ColoringAttributes::with_color(v3(c.color), model)?)?;
        }
        if let Some(t) = &d.transparency_attributes {
            let mode = match t.transparency_mode {
                TransparencyModeDesc::FASTEST => TransparencyAttributes::FASTEST,
                TransparencyModeDesc::NICEST => TransparencyAttributes::NICEST,
                TransparencyModeDesc::SCREEN_DOOR => TransparencyAttributes::SCREEN_DOOR,
                TransparencyModeDesc::BLENDED => TransparencyAttributes::BLENDED,
                TransparencyModeDesc::NONE => TransparencyAttributes::NONE,
            };
            app.set_transparency_attributes(TransparencyAttributes::with_mode(
                mode,
                t.transparency,
            )?)?;
        }
        if let Some(p) = &d.polygon_attributes {
            let pa = PolygonAttributes::new();
            pa.set_polygon_mode(match p.polygon_mode {
                PolygonModeDesc::POLYGON_POINT => PolygonAttributes::POLYGON_POINT,
                PolygonModeDesc::POLYGON_LINE => PolygonAttributes::POLYGON_LINE,
                PolygonModeDesc::POLYGON_FILL => PolygonAttributes::POLYGON_FILL,
            })?;
            pa.set_cull_face(match p.cull_face {
                CullFaceDesc::CULL_NONE => PolygonAttributes::CULL_NONE,
                CullFaceDesc::CULL_BACK => PolygonAttributes::CULL_BACK,
                CullFaceDesc::CULL_FRONT => PolygonAttributes::CULL_FRONT,
            })?;
            pa.set_back_face_normal_flip(p.back_face_normal_flip)?;
            app.set_polygon_attributes(pa)?;
        }
        if let Some(r) = &d.rendering_attributes {
            let ra = RenderingAttributes::new();
            ra.set_depth_buffer_enable(r.depth_buffer_enable)?;
            ra.set_depth_buffer_write_enable(r.depth_buffer_write_enable)?;
            ra.set_ignore_vertex_colors(r.ignore_vertex_colors)?;
            ra.set_visible(r.visible)?;
            ra.set_casts_shadows(r.casts_shadows)?;
            ra.set_receives_shadows(r.receives_shadows)?;
            app.set_rendering_attributes(ra)?;
        }
        if let Some(t) = &d.texture {
            app.set_texture(t.build(|t| self.texture(t))?)?;
        }
        if let Some(t) = &d.texture_attributes {
            app.set_texture_attributes(t.build(texture_attributes)?)?;
        }
        if let Some(g) = &d.tex_coord_generation {
            let mode = match g.gen_mode {
                GenModeDesc::OBJECT_LINEAR => TexCoordGeneration::OBJECT_LINEAR,
                GenModeDesc::EYE_LINEAR => TexCoordGeneration::EYE_LINEAR,
                GenModeDesc::SPHERE_MAP => TexCoordGeneration::SPHERE_MAP,
                GenModeDesc::NORMAL_MAP => TexCoordGeneration::NORMAL_MAP,
                GenModeDesc::REFLECTION_MAP => TexCoordGeneration::REFLECTION_MAP,
            };
            let format = match g.format {
                CoordinatesDesc::TEXTURE_COORDINATE_2 => TexCoordGeneration::TEXTURE_COORDINATE_2,
                CoordinatesDesc::TEXTURE_COORDINATE_3 => TexCoordGeneration::TEXTURE_COORDINATE_3,
                CoordinatesDesc::TEXTURE_COORDINATE_4 => TexCoordGeneration::TEXTURE_COORDINATE_4,
            };
            let tcg = TexCoordGeneration::with_planes(
                mode,
                format,
                [g.plane_s, g.plane_t, g.plane_r, g.plane_q].map(v4),
            )?;
            app.set_tex_coord_generation(tcg)?;
        }
        if let Some(l) = &d.line_attributes {
            app.set_line_attributes(LineAttributes::with_width(l.line_width)?)?;
        }
        if let Some(p) = &d.point_attributes {
            app.set_point_attributes(PointAttributes::with_size(p.point_size)?)?;
        }
        if let Some(o) = &d.optical_attributes {
            let optics = OpticalAttributes::with_values(
                o.reflectivity,
                o.transmissivity,
                o.index_of_refraction,
            )?;
            optics.set_fresnel_enable(o.fresnel)?;
            app.set_optical_attributes(optics)?;
        }
        Ok(app)
    }
}
