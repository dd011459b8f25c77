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
    let mat = Material::new();
    mat.set_shininess(120.0)?;
    textured_sphere(
        TextureAttributes::REPLACE,
        mat,
        TexCoordGeneration::OBJECT_LINEAR,
    )
}

/// §4.1 environment mapping, a **reconstruction** (EXAMPLES-SPEC.md proposes it; no Klawonn
/// program exists): TextureExample's sphere, light and texture with
/// TexCoordGeneration SPHERE_MAP, MODULATE and the default Material. SPHERE_MAP looks the
/// texture up by the reflection of the view direction, so the picture seems painted on a
/// mirror ball around the viewer rather than on the sphere: its centre (s = t = 0.5) lies
/// where the sphere faces the eye, and the edge of the disc reflects what is behind.
pub fn environment_map_example() -> Result<SimpleUniverse> {
    textured_sphere(
        TextureAttributes::MODULATE,
        Material::new(),
        TexCoordGeneration::SPHERE_MAP,
    )
}

/// The sphere of radius 0.5 (100 divisions) with the lecture texture scaled to 64×128,
/// lit by one white directional light (0.2, −0.1, −1), in the standard frame.
fn textured_sphere(mode: i32, mat: Material, generation: i32) -> Result<SimpleUniverse> {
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
    texture_attr.set_texture_mode(mode)?;
    texture_app.set_texture_attributes(texture_attr)?;
    texture_app.set_material(mat)?;
    let tcg = TexCoordGeneration::with_mode(generation, TexCoordGeneration::TEXTURE_COORDINATE_2)?;
    texture_app.set_tex_coord_generation(tcg)?;
    let the_scene = BranchGroup::new();
    let sphere = Sphere::with_divisions(0.5, Primitive::GENERATE_NORMALS, 100, Some(texture_app))?;
    the_scene.add_child(&tg(&Transform3D::new(), &[&sphere])?)?;
    let bg_light = BranchGroup::new();
    bg_light.add_child(&directional(WHITE, 0.2, -0.1, -1.0, bounds_max())?)?;
    standard_universe(&the_scene, &bg_light)
}
