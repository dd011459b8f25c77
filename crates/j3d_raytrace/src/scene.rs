//! The scene as the ray tracer sees it: every filled triangle of the [`Snapshot`]'s shapes
//! in eye coordinates (the frame the snapshot's lights and the illumination equation use),
//! in a two-level hierarchy ([`crate::two_level`]: a BVH per shape, kept from frame to
//! frame in a [`BvhCache`] while its geometry is the same, and one over the shapes), with
//! what shading a hit needs (normals, colours, texture coordinates).
//!
//! Strips, fans, quads (with Mesa's split) and indexed arrays are already triangles in the
//! snapshot's meshes. Lines and points, and shapes drawn as lines or points
//! (PolygonAttributes POLYGON_LINE / POLYGON_POINT), have no area for a ray to meet: they
//! are left out, with a note.

use crate::ray::{Hit, Ray};
use crate::two_level::{BvhCache, Instance, TwoLevel, triangles_of};
use glam::{Vec3, Vec4};
use j3d_core::PolygonAttributes;
use j3d_render::{Cull, ShapeSnapshot, Snapshot};
use rayon::prelude::*;

/// The per-vertex data of one shape, in eye coordinates.
struct ShapeVertices {
    eye: Vec<Vec3>,
    normal: Vec<Vec3>,
    tex_coord: Vec<Vec4>,
}

/// Which shape a triangle belongs to, its corners (mesh vertex indices) and which of its
/// faces a primary ray does not see (kept here so that the BVH's inner loop reads one small
/// record, not the shape's appearance).
#[derive(Clone, Copy)]
struct TriangleRef {
    shape: u32,
    corners: [u32; 3],
    cull: Cull,
}

/// The triangles of a snapshot in a BVH, ready for rays.
pub struct TraceScene<'a> {
    /// The snapshot the scene was built from.
    pub snapshot: &'a Snapshot,
    bvh: TwoLevel,
    triangles: Vec<TriangleRef>,
    shapes: Vec<ShapeVertices>,
    /// What the ray tracer leaves out of the picture (lines, points), one line each.
    pub notes: Vec<String>,
    /// How long building the scene (eye coordinates and the BVH) took, in seconds.
    pub build_seconds: f64,
    /// Shapes whose BVH was built for this scene (their geometry is new); the others'
    /// trees came from the cache and were only refitted.
    pub shapes_built: usize,
    /// Shapes with triangles in the scene (each refitted to the eye).
    pub shapes_traced: usize,
}

/// What a ray found where it hit: the shape, the point and the normals.
#[derive(Clone, Copy, Debug)]
pub struct SurfaceHit {
    /// Index into the snapshot's shapes.
    pub shape: usize,
    /// Eye-space point.
    pub p: Vec3,
    /// Unit geometric normal (the side the corners run counter-clockwise on).
    pub geometric_normal: Vec3,
    /// Unit shading normal: the interpolated vertex normal (the geometric one for a shape
    /// without normals), not flipped.
    pub normal: Vec3,
    /// The ray met the back of the triangle.
    pub back_facing: bool,
    /// The interpolated vertex colour, when the appearance uses vertex colours.
    pub vertex_color: Option<Vec4>,
    /// The interpolated texture coordinates (textured or bump-mapped shapes).
    pub tex_coord: Vec4,
    /// The triangle's corners in eye coordinates.
    pub corners: [Vec3; 3],
    /// The triangle's texture coordinates at its corners.
    pub corner_tex_coords: [Vec4; 3],
}

/// Whether a shape's triangles are traced (filled polygons).
fn filled(shape: &ShapeSnapshot) -> bool {
    shape.appearance.polygon_mode == PolygonAttributes::POLYGON_FILL
}

impl<'a> TraceScene<'a> {
    /// The scene of `snapshot`: its filled triangles in eye coordinates, in BVHs built with
    /// the surface area heuristic.
    pub fn new(snapshot: &'a Snapshot) -> TraceScene<'a> {
        TraceScene::with_cache(snapshot, &mut BvhCache::default())
    }

    /// [`TraceScene::new`], taking the BVH of every shape whose geometry `cache` has from
    /// the last frame (refitted to where the shape is now) and building only the others;
    /// `cache` then holds this frame's. The scene is the same as [`TraceScene::new`]'s.
    pub fn with_cache(snapshot: &'a Snapshot, cache: &mut BvhCache) -> TraceScene<'a> {
        let start = std::time::Instant::now();
        let shapes: Vec<ShapeVertices> = snapshot
            .shapes
            .par_iter()
            .map(|s| {
                let textured = s.appearance.texturing.is_some() || s.appearance.bump.is_some();
                let positions = &s.mesh.positions;
                ShapeVertices {
                    eye: positions
                        .iter()
                        .map(|&p| s.model_view.transform_point3(p))
                        .collect(),
                    normal: (0..positions.len()).map(|i| s.eye_normal(i)).collect(),
                    tex_coord: if textured {
                        positions
                            .iter()
                            .enumerate()
                            .map(|(i, &p)| s.texture_coordinate(i, p))
                            .collect()
                    } else {
                        Vec::new()
                    },
                }
            })
            .collect();
        let mut triangles = Vec::new();
        let mut firsts = Vec::with_capacity(shapes.len());
        let (mut lines, mut points, mut outlined) = (0usize, 0usize, 0usize);
        for (k, s) in snapshot.shapes.iter().enumerate() {
            lines += s.mesh.lines.len();
            points += s.mesh.points.len();
            firsts.push(triangles.len() as u32);
            if !filled(s) {
                outlined += s.mesh.triangles.len();
                continue;
            }
            triangles.extend(s.mesh.triangles.iter().map(|t| TriangleRef {
                shape: k as u32,
                corners: *t,
                cull: s.appearance.cull,
            }));
        }
        // Each filled shape's tree: from the cache, or built from its object coordinates;
        // then refitted to its eye coordinates.
        let trees: Vec<_> = snapshot
            .shapes
            .par_iter()
            .zip(&shapes)
            .zip(&firsts)
            .filter(|((s, _), _)| filled(s) && !s.mesh.triangles.is_empty())
            .map(|((s, v), &first)| {
                let (tree, built) = cache.tree_of(&s.mesh, || {
                    triangles_of(&s.mesh.positions, &s.mesh.triangles)
                });
                let instance = Instance {
                    bvh: tree.refit(&triangles_of(&v.eye, &s.mesh.triangles)),
                    first,
                };
                ((s.mesh.clone(), tree), built, instance)
            })
            .collect();
        let shapes_traced = trees.len();
        let shapes_built = trees.iter().filter(|t| t.1).count();
        let (used, instances): (Vec<_>, Vec<_>) =
            trees.into_iter().map(|(used, _, i)| (used, i)).unzip();
        cache.keep(used);
        let mut notes = Vec::new();
        if lines + points > 0 {
            notes.push(format!(
                "the ray tracer leaves out {lines} line segments and {points} points (rays meet surfaces only)"
            ));
        }
        if outlined > 0 {
            notes.push(format!(
                "the ray tracer leaves out {outlined} triangles drawn as lines or points (PolygonAttributes POLYGON_LINE / POLYGON_POINT)"
            ));
        }
        let bvh = TwoLevel::new(instances);
        TraceScene {
            snapshot,
            bvh,
            triangles,
            shapes,
            notes,
            build_seconds: start.elapsed().as_secs_f64(),
            shapes_built,
            shapes_traced,
        }
    }

    /// What a primary ray through pixel (x, y) sees where it meets nothing: the Background
    /// image at the pixel, or the Background colour.
    pub fn background_at(&self, x: u32, y: u32) -> Vec3 {
        let snap = self.snapshot;
        let cam = &snap.camera;
        snap.background_image
            .as_deref()
            .and_then(|img| img.at(x, y, cam.width, cam.height))
            .map_or(snap.clear_color, |rgba| {
                let [r, g, b, _] = rgba.to_le_bytes();
                Vec3::new(r as f32, g as f32, b as f32) / 255.0
            })
    }

    /// What a ray in direction `dir` sees where it meets nothing: the Background image is
    /// drawn behind the scene, at infinity, so the ray sees what a ray from the eye in the
    /// same direction sees, the image at the pixel that direction goes through (a
    /// perspective view, a direction in front of the eye, on the canvas); otherwise the
    /// Background colour.
    pub fn background_towards(&self, dir: Vec3) -> Vec3 {
        let snap = self.snapshot;
        let cam = &snap.camera;
        if snap.background_image.is_none() || cam.frustum.parallel || dir.z >= 0.0 {
            return snap.clear_color;
        }
        let Some(at) = cam.eye_to_window(dir / -dir.z) else {
            return snap.clear_color;
        };
        let (x, y) = (at.x.floor(), at.y.floor());
        if x >= 0.0 && y >= 0.0 && x < cam.width as f32 && y < cam.height as f32 {
            self.background_at(x as u32, y as u32)
        } else {
            snap.clear_color
        }
    }

    /// Triangles in the scene's hierarchy (degenerate ones are left out).
    pub fn triangle_count(&self) -> usize {
        self.bvh.triangle_count()
    }

    /// The closest hit of `ray`. A primary ray (`cull`) does not see the faces its shape's
    /// PolygonAttributes cull, as the rasterizer does not draw them; secondary and shadow
    /// rays see both sides (a ray leaving a glass sphere meets its inside).
    pub fn closest(&self, ray: &Ray, cull: bool) -> Option<Hit> {
        if !cull {
            return self.bvh.closest(ray, |_, _| true);
        }
        self.bvh
            .closest(ray, |id, front| match self.triangles[id as usize].cull {
                Cull::None => true,
                Cull::Back => front,
                Cull::Front => !front,
            })
    }

    /// Whether anything lies on `ray` within its range.
    pub fn occluded(&self, ray: &Ray) -> bool {
        self.bvh.occluded(ray)
    }

    /// The surface at `hit` of `ray`: point, normals and interpolated vertex attributes.
    pub fn surface(&self, ray: &Ray, hit: &Hit) -> SurfaceHit {
        let tri = self.triangles[hit.triangle as usize];
        let shape = tri.shape as usize;
        let snap = &self.snapshot.shapes[shape];
        let v = &self.shapes[shape];
        let idx = tri.corners.map(|i| i as usize);
        let (w0, w1, w2) = (1.0 - hit.u - hit.v, hit.u, hit.v);
        let corners = idx.map(|i| v.eye[i]);
        let geometric_normal = (corners[1] - corners[0])
            .cross(corners[2] - corners[0])
            .normalize_or_zero();
        let interpolated = v.normal[idx[0]] * w0 + v.normal[idx[1]] * w1 + v.normal[idx[2]] * w2;
        let normal = if snap.mesh.normals.is_empty() {
            geometric_normal
        } else {
            interpolated.normalize_or_zero()
        };
        let vertex_color = snap.appearance.vertex_colors.then(|| {
            let c = idx.map(|i| snap.vertex_color(i).unwrap_or(Vec4::ONE));
            c[0] * w0 + c[1] * w1 + c[2] * w2
        });
        let corner_tex_coords = if v.tex_coord.is_empty() {
            [Vec4::W; 3]
        } else {
            idx.map(|i| v.tex_coord[i])
        };
        SurfaceHit {
            shape,
            p: ray.at(hit.t),
            geometric_normal,
            normal,
            back_facing: geometric_normal.dot(ray.dir) > 0.0,
            vertex_color,
            tex_coord: corner_tex_coords[0] * w0
                + corner_tex_coords[1] * w1
                + corner_tex_coords[2] * w2,
            corners,
            corner_tex_coords,
        }
    }
}
