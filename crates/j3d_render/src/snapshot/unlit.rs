//! Snapshots built by hand rather than walked from a graph, for renderers that precompute
//! their colours: a world-space mesh drawn with its own vertex colours and no lighting,
//! through a camera placed anywhere. The radiosity solver draws its hemicube faces this way
//! (an item buffer: each triangle flat in a colour that encodes its id) and its solution too
//! (vertex radiosities as Gouraud colours).

use super::ShapeSnapshot;
use super::appearance::{Cull, ResolvedAppearance, Transparency};
use super::camera::Camera;
use crate::shading::{DEFAULT_FACTORS, SurfaceMaterial};
use glam::{DMat4, DVec3, Mat3, Vec3};
use j3d_core::{Frustum, PolygonAttributes, ShadeModel, Shape3D, Transform3D, TriangleMesh};
use std::sync::Arc;

impl Camera {
    /// A perspective camera at `eye` looking along `forward` with `up` up (both in virtual
    /// world coordinates, `up` not parallel to `forward`), seeing the window
    /// `[left, right] × [bottom, top]` of the plane at distance 1 in front of it (a
    /// hemicube's full face is `[-1, 1] × [-1, 1]`, its side faces `[-1, 1] × [0, 1]`),
    /// between the `near` and `far` planes, on a `width × height` canvas.
    #[allow(clippy::too_many_arguments)]
    pub fn looking(
        eye: DVec3,
        forward: DVec3,
        up: DVec3,
        [left, right, bottom, top]: [f64; 4],
        near: f64,
        far: f64,
        width: u32,
        height: u32,
    ) -> Camera {
        // The eye's axes: x right, y up, looking down −z (OpenGL's eye space).
        let f = forward.normalize();
        let x = f.cross(up).normalize();
        let y = x.cross(f);
        let view = Transform3D::from_matrix(DMat4::from_cols(
            [x.x, y.x, -f.x, 0.0].into(),
            [x.y, y.y, -f.y, 0.0].into(),
            [x.z, y.z, -f.z, 0.0].into(),
            [-x.dot(eye), -y.dot(eye), f.dot(eye), 1.0].into(),
        ));
        let (l, r, b, t) = (left * near, right * near, bottom * near, top * near);
        // glFrustum(l, r, b, t, near, far).
        let depth = far - near;
        let projection = DMat4::from_cols(
            [2.0 * near / (r - l), 0.0, 0.0, 0.0].into(),
            [0.0, 2.0 * near / (t - b), 0.0, 0.0].into(),
            [
                (r + l) / (r - l),
                (t + b) / (t - b),
                -(far + near) / depth,
                -1.0,
            ]
            .into(),
            [0.0, 0.0, -2.0 * far * near / depth, 0.0].into(),
        );
        let frustum = Frustum {
            parallel: false,
            half_width: (right - left) * 0.5,
            half_height: (top - bottom) * 0.5,
            near,
            far,
        };
        Camera {
            view,
            projection: projection.as_mat4(),
            frustum,
            eye_vworld: eye,
            width,
            height,
            local_viewer: false,
        }
    }
}

impl ShapeSnapshot {
    /// `mesh`, in virtual-world coordinates, drawn through `camera` with its vertex colours
    /// and no lighting (`mesh.colors` must have one colour per position), in `shade` (flat:
    /// each triangle in the colour of its last vertex; Gouraud: interpolated), with faces
    /// culled as `cull_face` says (a PolygonAttributes CULL_ constant). `node` is the shape
    /// it stands for (the probe and the viewer name it).
    pub fn unlit(
        node: Shape3D,
        mesh: Arc<TriangleMesh>,
        camera: &Camera,
        shade: ShadeModel,
        cull_face: i32,
    ) -> ShapeSnapshot {
        let vworld_bounds = mesh.bounds();
        let cull = match cull_face {
            PolygonAttributes::CULL_NONE => Cull::None,
            PolygonAttributes::CULL_FRONT => Cull::Front,
            _ => Cull::Back,
        };
        ShapeSnapshot {
            node,
            mesh,
            local_to_vworld: DMat4::IDENTITY,
            model_view: camera.view.matrix().as_mat4(),
            normal_matrix: Mat3::IDENTITY,
            renormalize: false,
            appearance: ResolvedAppearance {
                lit: false,
                material: SurfaceMaterial {
                    emissive: Vec3::ZERO,
                    ambient: Vec3::ZERO,
                    diffuse: Vec3::ZERO,
                    specular: Vec3::ZERO,
                    shininess: 1.0,
                },
                color_target: j3d_core::Material::DIFFUSE,
                vertex_colors: true,
                unlit_color: Vec3::ONE,
                alpha: 1.0,
                shade,
                cull,
                two_sided: false,
                transparency: Transparency::Opaque,
                blend_factors: DEFAULT_FACTORS,
                depth_test: true,
                depth_write: true,
                polygon_mode: PolygonAttributes::POLYGON_FILL,
                texturing: None,
                tex_coord_generation: None,
                bump: None,
                line_width: 1,
                point_size: 1,
                // Lit by nothing: no shadows to cast or receive, plain for the ray tracer.
                casts_shadows: false,
                receives_shadows: false,
                optics: j3d_core::OpticalValues::default(),
            },
            lights: Vec::new(),
            light_ids: Vec::new(),
            reach: Vec::new(),
            ambient: Vec3::ZERO,
            vworld_bounds,
            fog: None,
        }
    }
}
