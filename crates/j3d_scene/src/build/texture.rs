//! Textures and TextureAttributes.

use super::transform::transform;
use super::{Builder, Built, image_failure, invalid, v4};
use crate::format::*;
use j3d_core::{ImageComponent2D, Texture, Texture2D, TextureAttributes, TextureCubeMap};
use j3d_utils::image::TextureLoader;

impl Builder<'_> {
    /// A TextureLoader for `file` (of the field `what`), with the format string and flags of
    /// `t`.
    fn loader(
        &self,
        what: &'static str,
        file: &str,
        t: &TextureDesc,
        mipmap: bool,
    ) -> Built<TextureLoader> {
        let flags = if mipmap {
            TextureLoader::GENERATE_MIPMAP
        } else {
            0
        } | if t.y_up { TextureLoader::Y_UP } else { 0 };
        let path = self.resolve(what, file)?;
        match &t.format {
            Some(f) => TextureLoader::from_file_with_format(path, f, flags),
            None => TextureLoader::from_file(path, flags),
        }
        .map_err(image_failure(file))
    }

    /// The Texture2D of a single file, as `getTexture()` makes it.
    fn texture_2d(&self, file: &str, t: &TextureDesc) -> Built<Texture2D> {
        self.loader("file", file, t, t.generate_mipmap)?
            .get_texture()
            .map_err(image_failure(file))
    }

    /// The image of one file.
    fn image(&self, file: &str, t: &TextureDesc) -> Built<ImageComponent2D> {
        self.loader("cube_faces", file, t, false)?
            .get_image()
            .map_err(image_failure(file))
    }

    /// The Texture2D or TextureCubeMap of a texture entry, with its modes.
    pub(super) fn texture(&self, t: &TextureDesc) -> Built<Texture> {
        let tex: Texture = match (&t.file, &t.cube_faces) {
            (Some(file), None) => self.texture_2d(file, t)?.into(),
            (None, Some(faces)) => {
                if faces.len() != 6 {
                    return Err(invalid(
                        "cube_faces",
                        format!(
                            "needs six files (POSITIVE_X … NEGATIVE_Z), got {}",
                            faces.len()
                        ),
                    ));
                }
                if t.generate_mipmap {
                    return Err(invalid(
                        "generate_mipmap",
                        "works for a single file (TextureLoader.getTexture), not for cube_faces",
                    ));
                }
                let images = faces
                    .iter()
                    .map(|f| self.image(f, t))
                    .collect::<Built<Vec<_>>>()?;
                let size = images[0].get_width();
                let alpha = images
                    .iter()
                    .any(|i| ImageComponent2D::format_has_alpha(i.get_format()));
                let format = match t.format.as_deref() {
                    Some(f) => TextureLoader::formats(f)?.1,
                    None if alpha => Texture::RGBA,
                    None => Texture::RGB,
                };
                let cube = TextureCubeMap::new(Texture::BASE_LEVEL, format, size as i32)?;
                for (face, image) in images.iter().enumerate() {
                    cube.set_image(0, face, image)
                        .map_err(image_failure(&faces[face]))?;
                }
                cube.into()
            }
            _ => return Err(invalid("texture", "needs either `file` or `cube_faces`")),
        };
        let boundary = |m: BoundaryModeDesc| match m {
            BoundaryModeDesc::WRAP => Texture::WRAP,
            BoundaryModeDesc::CLAMP => Texture::CLAMP,
            BoundaryModeDesc::CLAMP_TO_EDGE => Texture::CLAMP_TO_EDGE,
            BoundaryModeDesc::CLAMP_TO_BOUNDARY => Texture::CLAMP_TO_BOUNDARY,
        };
        let filter = |f: FilterDesc| match f {
            FilterDesc::FASTEST => Texture::FASTEST,
            FilterDesc::NICEST => Texture::NICEST,
            FilterDesc::BASE_LEVEL_POINT => Texture::BASE_LEVEL_POINT,
            FilterDesc::BASE_LEVEL_LINEAR => Texture::BASE_LEVEL_LINEAR,
            FilterDesc::MULTI_LEVEL_POINT => Texture::MULTI_LEVEL_POINT,
            FilterDesc::MULTI_LEVEL_LINEAR => Texture::MULTI_LEVEL_LINEAR,
        };
        tex.set_boundary_mode_s(boundary(t.boundary_mode_s))?;
        tex.set_boundary_mode_t(boundary(t.boundary_mode_t))?;
        if let Some(c) = t.boundary_color {
            tex.set_boundary_color(v4(c))?;
        }
        if let Some(f) = t.min_filter {
            tex.set_min_filter(filter(f))?;
        }
        if let Some(f) = t.mag_filter {
            tex.set_mag_filter(filter(f))?;
        }
        Ok(tex)
    }
}

/// The TextureAttributes of an entry: mode, blend colour, transform and COMBINE.
pub(super) fn texture_attributes(t: &TextureAttributesDesc) -> Built<TextureAttributes> {
    let ta = TextureAttributes::new();
    ta.set_texture_mode(match t.texture_mode {
        TextureModeDesc::MODULATE => TextureAttributes::MODULATE,
        TextureModeDesc::DECAL => TextureAttributes::DECAL,
        TextureModeDesc::BLEND => TextureAttributes::BLEND,
        TextureModeDesc::REPLACE => TextureAttributes::REPLACE,
        TextureModeDesc::COMBINE => TextureAttributes::COMBINE,
    })?;
    if let Some(c) = t.blend_color {
        ta.set_texture_blend_color(v4(c))?;
    }
    if !t.transform.is_empty() {
        ta.set_texture_transform(&transform(&t.transform)?)?;
    }
    if let Some(c) = &t.combine {
        use TextureAttributes as T;
        let mode = |m: CombineModeDesc| match m {
            CombineModeDesc::COMBINE_REPLACE => T::COMBINE_REPLACE,
            CombineModeDesc::COMBINE_MODULATE => T::COMBINE_MODULATE,
            CombineModeDesc::COMBINE_ADD => T::COMBINE_ADD,
            CombineModeDesc::COMBINE_ADD_SIGNED => T::COMBINE_ADD_SIGNED,
            CombineModeDesc::COMBINE_SUBTRACT => T::COMBINE_SUBTRACT,
            CombineModeDesc::COMBINE_INTERPOLATE => T::COMBINE_INTERPOLATE,
            CombineModeDesc::COMBINE_DOT3 => T::COMBINE_DOT3,
        };
        let source = |s: CombineSourceDesc| match s {
            CombineSourceDesc::COMBINE_OBJECT_COLOR => T::COMBINE_OBJECT_COLOR,
            CombineSourceDesc::COMBINE_TEXTURE_COLOR => T::COMBINE_TEXTURE_COLOR,
            CombineSourceDesc::COMBINE_CONSTANT_COLOR => T::COMBINE_CONSTANT_COLOR,
            CombineSourceDesc::COMBINE_PREVIOUS_TEXTURE_UNIT_STATE => {
                T::COMBINE_PREVIOUS_TEXTURE_UNIT_STATE
            }
        };
        let function = |f: CombineFunctionDesc| match f {
            CombineFunctionDesc::COMBINE_SRC_COLOR => T::COMBINE_SRC_COLOR,
            CombineFunctionDesc::COMBINE_ONE_MINUS_SRC_COLOR => T::COMBINE_ONE_MINUS_SRC_COLOR,
            CombineFunctionDesc::COMBINE_SRC_ALPHA => T::COMBINE_SRC_ALPHA,
            CombineFunctionDesc::COMBINE_ONE_MINUS_SRC_ALPHA => T::COMBINE_ONE_MINUS_SRC_ALPHA,
        };
        let three = |what: &str, n: usize| {
            if n == 3 {
                Ok(())
            } else {
                Err(invalid(
                    "combine",
                    format!("{what} needs three entries, got {n}"),
                ))
            }
        };
        three("rgb_source", c.rgb_source.len())?;
        three("alpha_source", c.alpha_source.len())?;
        three("rgb_function", c.rgb_function.len())?;
        three("alpha_function", c.alpha_function.len())?;
        ta.set_combine_rgb_mode(mode(c.rgb_mode))?;
        ta.set_combine_alpha_mode(mode(c.alpha_mode))?;
        for i in 0..3 {
            ta.set_combine_rgb_source(i, source(c.rgb_source[i]))?;
            ta.set_combine_alpha_source(i, source(c.alpha_source[i]))?;
            ta.set_combine_rgb_function(i, function(c.rgb_function[i]))?;
            ta.set_combine_alpha_function(i, function(c.alpha_function[i]))?;
        }
        ta.set_combine_rgb_scale(c.rgb_scale)?;
        ta.set_combine_alpha_scale(c.alpha_scale)?;
    }
    Ok(ta)
}
