//! # j3d_lectures: the lecture's Java 3D example programs, ported
//!
//! Every example of the illumination and shading course (Klawonn's programs, specified scene
//! by scene in EXAMPLES-SPEC.md) as a function that builds its universe, with the Java 3D
//! traps of the original kept (the lost `rotY`, the unclamped shininess 150, …). A lecture's
//! id is its Java class name in snake_case.

pub mod assets;
pub mod background;
pub mod collision;
pub mod environment;
pub mod fog;
pub mod frame;
pub mod geometry;
pub mod interaction;
pub mod lighting;
pub mod models;
pub mod radiosity;
pub mod ray_tracing;
pub mod scene;
pub mod shading;
pub mod shadows;
pub mod sound;
pub mod texture;
pub mod transparency;

use j3d_core::Result;
use j3d_utils::universe::SimpleUniverse;

/// The course topic an example belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Topic {
    /// Light sources and reflection.
    Lighting,
    /// Flat, Gouraud and Phong shading, tessellation.
    Shading,
    /// Scenes, views and projections.
    Scene,
    /// Blended and screen-door transparency.
    Transparency,
    /// Fog.
    Fog,
    /// Textures.
    Textures,
    /// Models loaded from files.
    Models,
    /// Alpha and interpolators.
    Animation,
    /// Geometry arrays and normals.
    Geometry,
    /// Picking, collisions and other reactions to the user.
    Interaction,
    /// Our own additions and reconstructions, not programs of the lecture.
    Additions,
}

/// One ported example program.
#[derive(Clone, Copy, Debug)]
pub struct Lecture {
    /// The id: the Java class name in snake_case (`lighting_example`).
    pub id: &'static str,
    /// The Java class name (`LightingExample`).
    pub java_name: &'static str,
    /// The window title of the original program.
    pub title: &'static str,
    /// Its topic.
    pub topic: Topic,
    /// Whether it animates (then the time matters).
    pub animated: bool,
    /// The original window size.
    pub window: (u32, u32),
    /// Builds the universe.
    pub build: fn() -> Result<SimpleUniverse>,
    /// Whether the example installs Java's OrbitBehavior on its view (all but
    /// CollisionExample).
    pub orbit: bool,
    /// The example's own mouse and keyboard behaviours, if it has any.
    pub interaction: Option<interaction::Interaction>,
}

macro_rules! lecture {
    ($id:literal, $java:literal, $title:literal, $topic:ident, $anim:literal, $build:path) => {
        Lecture {
            id: $id,
            java_name: $java,
            title: $title,
            topic: Topic::$topic,
            animated: $anim,
            window: (700, 700),
            build: $build,
            orbit: true,
            interaction: None,
        }
    };
}

/// Every ported example, in the order of the lecture.
pub const LECTURES: &[Lecture] = &[
    lecture!(
        "lighting_example",
        "LightingExample",
        "Various illumination effects",
        Lighting,
        false,
        lighting::lighting_example
    ),
    lecture!(
        "lighting_example2",
        "LightingExample2",
        "Unrealistic illumination effects",
        Lighting,
        true,
        lighting::lighting_example2
    ),
    lecture!(
        "moving_light",
        "MovingLight",
        "A moving light source",
        Lighting,
        true,
        lighting::moving_light
    ),
    lecture!(
        "moving_spot_light",
        "MovingSpotLight",
        "A moving light spotlight",
        Lighting,
        true,
        lighting::moving_spot_light
    ),
    lecture!(
        "shading_example",
        "ShadingExample",
        "Sphere rendered with constant shading in different tesselations",
        Shading,
        false,
        shading::shading_example
    ),
    lecture!(
        "tesselation_resolution",
        "TesselationResolution",
        "Sphere with different tesselations",
        Shading,
        false,
        shading::tesselation_resolution
    ),
    lecture!(
        "static_scene_example",
        "StaticSceneExample",
        "Static scene composed of elementary objects",
        Scene,
        false,
        scene::static_scene_example
    ),
    lecture!(
        "simple_animation3d",
        "SimpleAnimation3d",
        "A simple animation",
        Animation,
        true,
        scene::simple_animation3d
    ),
    lecture!(
        "view_parallel_projection",
        "ViewParallelProjection",
        "Parallel projection",
        Scene,
        false,
        scene::view_parallel_projection
    ),
    lecture!(
        "clipping_planes",
        "ClippingPlanes",
        "Static scene with elementary objects badly clipped",
        Scene,
        false,
        scene::clipping_planes
    ),
    lecture!(
        "geom_array_example",
        "GeomArrayExample",
        "A tetrahedron",
        Geometry,
        false,
        geometry::geom_array_example
    ),
    lecture!(
        "normals_for_geom_arrays",
        "NormalsForGeomArrays",
        "Statische Szene aus elementaren Objekten",
        Geometry,
        false,
        geometry::normals_for_geom_arrays
    ),
    lecture!(
        "transparency_example",
        "TransparencyExample",
        "Interpolated and screen door transparency",
        Transparency,
        false,
        transparency::transparency_example
    ),
    lecture!(
        "lin_fog_example",
        "LinFogExample",
        "Linear fog",
        Fog,
        false,
        fog::lin_fog_example
    ),
    lecture!(
        "exp_fog_example",
        "ExpFogExample",
        "Exponential fog",
        Fog,
        false,
        fog::exp_fog_example
    ),
    lecture!(
        "tesselation_example",
        "TesselationExample",
        "Some objects as wire frame models",
        Shading,
        false,
        scene::tesselation_example
    ),
    lecture!(
        "tesselation_bw_example",
        "TesselationBWExample",
        "Objects as wire frame models",
        Shading,
        false,
        scene::tesselation_bw_example
    ),
    lecture!(
        "texture_example",
        "TextureExample",
        "Use of texture",
        Textures,
        false,
        texture::texture_example
    ),
    lecture!(
        "environment_map_example",
        "EnvironmentMapExample",
        "Environment mapping (reconstruction, not a lecture program)",
        Additions,
        false,
        texture::environment_map_example
    ),
    Lecture {
        interaction: Some(environment::CUBE_MAP),
        ..lecture!(
            "cube_map_example",
            "CubeMapExample",
            "Environment mapping with a cube map (our addition)",
            Additions,
            false,
            environment::cube_map_example
        )
    },
    lecture!(
        "bump_map_example",
        "BumpMapExample",
        "Bump mapping by the lecture's formula (our addition)",
        Additions,
        false,
        texture::bump_map_example
    ),
    lecture!(
        "shadow_example",
        "ShadowExample",
        "Shadows by the two-pass z-buffer algorithm (our addition)",
        Additions,
        true,
        shadows::shadow_example
    ),
    lecture!(
        "ray_tracing_example",
        "RayTracingExample",
        "Mirror and glass spheres over a checkered floor, for the ray tracer (our addition)",
        Additions,
        false,
        ray_tracing::ray_tracing_example
    ),
    lecture!(
        "radiosity_example",
        "RadiosityExample",
        "The Cornell box for radiosity (our addition)",
        Additions,
        false,
        radiosity::radiosity_example
    ),
    Lecture {
        window: (1000, 700),
        ..lecture!(
            "background_example",
            "BackgroundExample",
            "An image as a background",
            Textures,
            false,
            background::background_example
        )
    },
    Lecture {
        interaction: Some(interaction::PICKING),
        ..lecture!(
            "interaction_test",
            "InteractionTest",
            "Which object is selected?",
            Interaction,
            false,
            interaction::interaction_test
        )
    },
    Lecture {
        interaction: Some(interaction::PICKING),
        ..lecture!(
            "interaction_example",
            "InteractionExample",
            "Click the objects with the left mouse button.",
            Interaction,
            true,
            interaction::interaction_example
        )
    },
    Lecture {
        orbit: false,
        interaction: Some(collision::COLLISION),
        ..lecture!(
            "collision_example",
            "CollisionExample",
            "Move the cube with the right mouse button.",
            Interaction,
            true,
            collision::collision_example
        )
    },
    Lecture {
        window: (1000, 700),
        ..lecture!(
            "sound_example",
            "SoundExample",
            "Background and point sound",
            Animation,
            true,
            sound::sound_example
        )
    },
    lecture!(
        "load3d_example",
        "Load3DExample",
        "An object loaded from a file",
        Models,
        false,
        models::load3d_example
    ),
    lecture!(
        "extract3d_example",
        "Extract3DExample",
        "A part of an object loaded from a file",
        Models,
        false,
        models::extract3d_example
    ),
];

/// The example with this id (snake_case) or Java class name.
pub fn find(name: &str) -> Option<&'static Lecture> {
    LECTURES
        .iter()
        .find(|l| l.id == name || l.java_name == name)
}
