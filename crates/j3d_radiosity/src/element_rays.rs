//! Rays against the elements, through the ray tracer's bounding volume hierarchy
//! ([`j3d_raytrace::Bvh`]): which element a pixel of the solved picture shows (the probe).

use crate::patches::PatchMesh;
use glam::{Vec2, Vec3};
use j3d_raytrace::camera_rays::primary_ray;
use j3d_raytrace::triangle::TriangleEdges;
use j3d_raytrace::{Bvh, Ray};
use j3d_render::Camera;

/// The elements of a mesh in a BVH, in virtual-world coordinates (triangle ids are element
/// indices).
#[derive(Debug)]
pub struct ElementRays {
    bvh: Bvh,
}

impl ElementRays {
    /// The BVH over `mesh`'s elements.
    pub fn new(mesh: &PatchMesh) -> ElementRays {
        let triangles: Vec<TriangleEdges> = mesh
            .elements
            .iter()
            .map(|e| TriangleEdges::new(e.vertices[0], e.vertices[1], e.vertices[2]))
            .collect();
        ElementRays {
            bvh: Bvh::build(&triangles),
        }
    }

    /// The element whose front `ray` (in virtual-world coordinates) meets first, and the ray
    /// parameter there.
    pub fn closest_front(&self, ray: &Ray) -> Option<(usize, f32)> {
        self.bvh
            .closest(ray, |_, front| front)
            .map(|h| (h.triangle as usize, h.t))
    }

    /// The element `ray` (in virtual-world coordinates) meets first, front or back, and the
    /// ray parameter there.
    pub fn closest(&self, ray: &Ray) -> Option<(usize, f32)> {
        self.bvh
            .closest(ray, |_, _| true)
            .map(|h| (h.triangle as usize, h.t))
    }

    /// Whether anything lies on `ray` within its range (a shadow ray).
    pub fn occluded(&self, ray: &Ray) -> bool {
        self.bvh.occluded(ray)
    }

    /// The element pixel (`x`, `y`) of a picture through `camera` shows at its centre: the
    /// first element front on the pixel's primary ray (back faces are culled in the picture
    /// as here).
    pub fn at_pixel(&self, camera: &Camera, x: u32, y: u32) -> Option<usize> {
        let eye = primary_ray(camera, Vec2::new(x as f32 + 0.5, y as f32 + 0.5));
        // The view maps the virtual world to the eye; its inverse takes the ray back. The
        // map is affine, so the ray parameter (and its near and far bounds) is unchanged.
        let to_world = camera.view.matrix().inverse();
        let origin = to_world.transform_point3(eye.origin.as_dvec3()).as_vec3();
        let dir: Vec3 = to_world.transform_vector3(eye.dir.as_dvec3()).as_vec3();
        let ray = Ray::new(origin, dir, eye.t_min, eye.t_max);
        self.closest_front(&ray).map(|(e, _)| e)
    }
}
