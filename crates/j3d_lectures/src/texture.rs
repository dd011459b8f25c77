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

/// Bump mapping, **our addition** (Java 3D has none, and the lecture shows the method but no
/// program): a shiny red sphere whose normals a height map of 16 × 8 round bumps tilts by
/// the lecture's n' = (n + d)/|n + d|. The geometry stays a smooth sphere (look at its
/// outline); only the shading shows the bumps.
pub fn bump_map_example() -> Result<SimpleUniverse> {
    let app = Appearance::new();
    app.set_material(Material::with_colors(
        Color3f::new(0.2, 0.0, 0.0),
        Color3f::ZERO,
        Color3f::new(0.8, 0.1, 0.1),
        Color3f::ONE,
        64.0,
    )?)?;
    app.set_bump_map(BumpMap::height_map(&bump_heights()?, 0.02)?)?;
    let sphere = Sphere::with_divisions(
        0.5,
        Primitive::GENERATE_NORMALS | Primitive::GENERATE_TEXTURE_COORDS,
        100,
        Some(app),
    )?;
    let the_scene = BranchGroup::new();
    the_scene.add_child(&tg(&Transform3D::new(), &[&sphere])?)?;
    let bg_light = BranchGroup::new();
    bg_light.add_child(&directional(WHITE, 0.2, -0.1, -1.0, bounds_max())?)?;
    standard_universe(&the_scene, &bg_light)
}

/// The height map of [`bump_map_example`]: B(s, t) = |sin(16πs)·sin(8πt)| in the red
/// channel, 256 × 128 texels: 16 cushions around the sphere, 8 from pole to pole, with
/// grooves between them.
fn bump_heights() -> Result<ImageComponent2D> {
    let (w, h) = (256u32, 128u32);
    let pi = std::f32::consts::PI;
    let pixels = (0..h)
        .rev()
        .flat_map(|row| {
            (0..w).map(move |col| {
                let (s, t) = ((col as f32 + 0.5) / w as f32, (row as f32 + 0.5) / h as f32);
                let b = ((pi * 16.0 * s).sin() * (pi * 8.0 * t).sin()).abs();
                let v = (b * 255.0).round() as u8;
                [v, v, v, 255]
            })
        })
        .collect();
    ImageComponent2D::new(ImageComponent2D::FORMAT_RGB, w, h, pixels)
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
