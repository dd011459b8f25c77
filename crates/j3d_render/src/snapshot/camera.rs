//! The camera of a frame: the view matrix (virtual world to eye) from the view platform, and
//! the projection (eye to clip space, OpenGL conventions) from the View's policies.

use glam::{DMat4, DVec3, Mat4, Vec2, Vec3};
use j3d_core::{Frustum, Transform3D, View};

/// Where the eye is and how it projects.
#[derive(Clone, Copy, Debug)]
pub struct Camera {
    /// Virtual world to eye coordinates: the inverse of the view platform's transform.
    pub view: Transform3D,
    /// Eye to clip coordinates (OpenGL: the visible depth range is z_ndc ∈ [−1, 1]).
    pub projection: Mat4,
    /// The frustum the projection was built from.
    pub frustum: Frustum,
    /// The eye position in virtual-world coordinates.
    pub eye_vworld: DVec3,
    /// Canvas width in pixels.
    pub width: u32,
    /// Canvas height in pixels.
    pub height: u32,
    /// Local eye lighting (View.setLocalEyeLightingEnable); ignored for parallel projection.
    pub local_viewer: bool,
}

impl Camera {
    /// The camera of `view` on a `width × height` canvas.
    pub fn new(view: &View, width: u32, height: u32) -> Camera {
        let vp = view.view_platform_transform();
        let inverse = vp.inverse().unwrap_or_default();
        let frustum = view.frustum(width, height, vp.get_scale());
        Camera {
            view: inverse,
            projection: projection_matrix(&frustum),
            frustum,
            eye_vworld: vp.transform_point(DVec3::ZERO),
            width,
            height,
            local_viewer: view.values().local_eye_lighting && !frustum.parallel,
        }
    }

    /// Where eye-space point `p` lands on the canvas, in pixels from the top left; `None`
    /// for a point at or behind the eye plane.
    pub fn eye_to_window(&self, p: Vec3) -> Option<Vec2> {
        let c = self.projection * p.extend(1.0);
        (c.w > 1e-6).then(|| {
            let inv_w = 1.0 / c.w;
            viewport(c.x * inv_w, c.y * inv_w, self.width, self.height)
        })
    }

    /// The full transform from virtual-world to clip coordinates.
    pub fn vworld_to_clip(&self) -> DMat4 {
        self.projection.as_dmat4() * self.view.matrix()
    }
}

/// The viewport transform: normalized device coordinates (x, y ∈ [−1, 1], y up) to window
/// pixels from the top left of a `width × height` canvas.
#[inline]
pub fn viewport(ndc_x: f32, ndc_y: f32, width: u32, height: u32) -> Vec2 {
    Vec2::new(
        (ndc_x + 1.0) * 0.5 * width as f32,
        (1.0 - ndc_y) * 0.5 * height as f32,
    )
}

/// The OpenGL projection for a frustum: `glFrustum` for perspective (horizontal half-extent
/// `half_width` at distance 1), `glOrtho` for parallel projection.
pub fn projection_matrix(f: &Frustum) -> Mat4 {
    let (n, far) = (f.near, f.far);
    let depth = far - n;
    let m = if f.parallel {
        DMat4::from_cols(
            [1.0 / f.half_width, 0.0, 0.0, 0.0].into(),
            [0.0, 1.0 / f.half_height, 0.0, 0.0].into(),
            [0.0, 0.0, -2.0 / depth, 0.0].into(),
            [0.0, 0.0, -(far + n) / depth, 1.0].into(),
        )
    } else {
        DMat4::from_cols(
            [1.0 / f.half_width, 0.0, 0.0, 0.0].into(),
            [0.0, 1.0 / f.half_height, 0.0, 0.0].into(),
            [0.0, 0.0, -(far + n) / depth, -1.0].into(),
            [0.0, 0.0, -2.0 * far * n / depth, 0.0].into(),
        )
    };
    m.as_mat4()
}
