//! BackgroundExample (EXAMPLES-SPEC.md §3.9): a red cube and a far green sphere in front of an
//! image Background, drawn at its own size from the top-left corner (SCALE_NONE) and cropped
//! to the canvas.

use crate::assets::lecture_clouds;
use crate::frame::*;
use j3d_core::*;
use j3d_utils::geometry::{Box, Sphere};
use j3d_utils::image::TextureLoader;
use j3d_utils::universe::SimpleUniverse;
use std::f64::consts::PI;

/// §3.9 "An image as a background".
pub fn background_example() -> Result<SimpleUniverse> {
    let f_box_app = app(
        c(0.4, 0.0, 0.0),
        BLACK,
        c(0.6, 0.0, 0.0),
        c(0.8, 0.0, 0.0),
        10.0,
    )?;
    let b_sphere_app = app(
        c(0.0, 0.4, 0.0),
        BLACK,
        c(0.0, 0.0, 0.0),
        c(0.0, 0.8, 0.0),
        128.0,
    )?;
    let mut tf_f_box = rot_y(PI / 6.0);
    tf_f_box.mul(&rot_x(-PI / 5.0));
    let the_scene = BranchGroup::new();
    let cube = Box::with_size(0.2, 0.2, 0.2, Some(f_box_app))?;
    the_scene.add_child(&tg(&tf_f_box, &[&cube])?)?;
    // 12.9 units from the eye: inside the 69-unit back clip distance of a 1024-pixel screen.
    let sphere = Sphere::with_appearance(0.4, Some(b_sphere_app))?;
    the_scene.add_child(&tg(&translation(0.0, 2.7, -10.5), &[&sphere])?)?;
    the_scene.add_child(&clouds_background()?)?;
    standard_universe(&the_scene, &clouds_lights()?)
}

/// The image Background of §3.9 (and §3.12): the clouds picture at its own size, bounds MAX.
pub(crate) fn clouds_background() -> Result<Background> {
    let texture_load =
        TextureLoader::from_image(&image::DynamicImage::ImageRgb8(lecture_clouds()), 0);
    let bg_image = Background::with_image(&texture_load.get_image()?);
    bg_image.set_application_bounds(bounds_max())?;
    Ok(bg_image)
}

/// The lights of §3.9 (and §3.12): a white directional light (−1, 0, −0.1) and ambient 0.5.
pub(crate) fn clouds_lights() -> Result<BranchGroup> {
    let bg_light = BranchGroup::new();
    bg_light.add_child(&directional(WHITE, -1.0, 0.0, -0.1, bounds_max())?)?;
    bg_light.add_child(&ambient(c(0.5, 0.5, 0.5), bounds_max())?)?;
    Ok(bg_light)
}
