//! TextureExample (EXAMPLES-SPEC.md §3.8): a sphere with a texture projected straight along
//! Z by TexCoordGeneration OBJECT_LINEAR (s = x, t = y in object coordinates), in REPLACE
//! mode: the surface shows the texel, with the separate specular highlight on top.
//!
//! One repeat covers one object unit and WRAP repeats it, so the picture's lower-left
//! corner (s = t = 0) sits at the sphere's centre and its four quadrants appear swapped.

use crate::assets::lecture_texture;
use crate::frame::*;
use j3d_core::*;
use j3d_utils::geometry::{Primitive, Sphere};
use j3d_utils::image::TextureLoader;
use j3d_utils::universe::SimpleUniverse;

/// §3.8 "Use of texture".
pub fn texture_example() -> Result<SimpleUniverse> {
    let texture_load =
        TextureLoader::from_image(&image::DynamicImage::ImageRgb8(lecture_texture()), 0);
    // Power-of-two sizes, as the original's comment asks for.
    let texture_im = texture_load.get_scaled_image(64, 128)?;
    let a_texture = Texture2D::new(
        Texture2D::BASE_LEVEL,
        Texture2D::RGB,
        texture_im.get_width() as i32,
        texture_im.get_height() as i32,
    )?;
    a_texture.set_image(0, &texture_im)?;
    let texture_app = Appearance::new();
    texture_app.set_texture(a_texture)?;
    let texture_attr = TextureAttributes::new();
    texture_attr.set_texture_mode(TextureAttributes::REPLACE)?;
    texture_app.set_texture_attributes(texture_attr)?;
    let mat = Material::new();
    mat.set_shininess(120.0)?;
    texture_app.set_material(mat)?;
    let tcg = TexCoordGeneration::with_mode(
        TexCoordGeneration::OBJECT_LINEAR,
        TexCoordGeneration::TEXTURE_COORDINATE_2,
    )?;
    texture_app.set_tex_coord_generation(tcg)?;
    let the_scene = BranchGroup::new();
    let sphere = Sphere::with_divisions(0.5, Primitive::GENERATE_NORMALS, 100, Some(texture_app))?;
    the_scene.add_child(&tg(&Transform3D::new(), &[&sphere])?)?;
    let bg_light = BranchGroup::new();
    bg_light.add_child(&directional(WHITE, 0.2, -0.1, -1.0, bounds_max())?)?;
    standard_universe(&the_scene, &bg_light)
}
