//! The first pass of the lecture's two-pass z-buffer algorithm: "apply the standard
//! z-buffer algorithm for each light source, the light source as the viewer; use only the
//! z-buffer". Each shadowing light's casters go through the rasterizer's own stages (vertex
//! stage, clipping, binning, tiles in parallel) with a depth-only draw state, into its
//! [`ShadowMap`], which the second pass reads through [`crate::shading::shadow_factor`].
//!
//! The light as a viewer:
//!
//! * a **DirectionalLight** looks along its direction through a parallel projection whose
//!   square fits the bounds of the shapes it shadows (its casters), and whose depth range
//!   covers every shape it reaches;
//! * a **SpotLight** with a spread angle up to [`MAX_SPOT_SPREAD`] looks along its axis
//!   through a perspective projection over the cone;
//! * a **PointLight** (and a wider spot light) renders six perspective faces of a cube
//!   around it, one per axis direction.
//!
//! Which shapes take part is the light's reach (influencing bounds, scopes, as the snapshot
//! found it): a shape the light does not reach neither casts for it nor receives from it.
//! A caster is a shape, lit or unlit, whose RenderingAttributes let it cast and that is not
//! BLENDED (an unlit shape receives no shadow: nothing lights it);
//! its triangles cast (lines and points do not), the faces it shows (culled as its
//! PolygonAttributes say, from the light's side). A light with nothing
//! to cast or nothing to receive gets no map, and costs nothing.
//!
//! With reuse on ([`ShadowPass::draw`]), a face whose light view, size and casters (their
//! meshes, transforms and culling) are exactly those of the last frame keeps its depths
//! instead of being drawn again, as real-time engines cache the maps of static lights:
//! any change (the light or a caster moves, a geometry is edited, a shape is added or
//! removed) draws it anew.

use crate::framebuffer::{TILE, TILE_PIXELS};
use crate::raster::assembly::{ShapeBuffers, process_shape};
use crate::raster::binning::Bins;
use crate::raster::fragment::{RasterInput, TilePass, TileTarget};
use crate::raster::span_simd::{Row, SpanLoop};
use crate::raster::state::DrawState;
use crate::raster::tile::raster_tile;
use crate::raster::vertex::VertexContext;
use crate::shading::LightingOptions;
use crate::shading::shadow::{ShadowFace, ShadowMap, ShadowProjection};
use crate::snapshot::appearance::{Cull, Transparency};
use crate::snapshot::light_reach::{LightReach, LightSnapshot};
use crate::snapshot::{ShapeSnapshot, Snapshot};
use glam::dcamera::rh::proj::opengl;
use glam::dcamera::rh::view::look_to_mat4;
use glam::{DMat4, DVec3, Mat3, Vec3};
use j3d_core::lights::LightKind;
use j3d_core::{BoundingBox, PolygonAttributes, ShadowValues, TriangleMesh};
use rayon::prelude::*;
use std::sync::Arc;

/// The widest spread angle (half-angle, radians) a SpotLight's map covers with one
/// perspective face; a wider cone gets a point light's cube map.
pub const MAX_SPOT_SPREAD: f32 = 1.3;

/// The largest face of a cube map: six faces of 8192² depths would be 1.5 GB, six of 2048²
/// are 96 MB. A larger map size is drawn at this size, with a warning.
pub const MAX_CUBE_FACE: u32 = 2048;

/// The shadow maps of a frame and the rasterizer's buffers that draw them, kept between
/// frames so that their memory is reused.
#[derive(Default)]
pub struct ShadowPass {
    /// Each light's map, by the snapshot's light index.
    maps: Vec<Option<ShadowMap>>,
    /// Depth buffers of earlier frames, reused.
    spare: Vec<(Vec<f32>, Vec<bool>)>,
    casters: Vec<ShapeSnapshot>,
    buffers: Vec<ShapeBuffers>,
    states: Vec<DrawState>,
    bins: Bins,
    rows: Vec<Vec<Row>>,
    /// What the last frame's maps were drawn otherwise than asked.
    warnings: Vec<String>,
    /// What each light's map of the last frame was drawn from, by the snapshot's light
    /// index.
    keys: Vec<Option<MapKey>>,
    /// The lists the last frame's maps and keys move to while a frame is drawn (kept, so
    /// that a frame allocates no new list).
    last: (Vec<Option<ShadowMap>>, Vec<Option<MapKey>>),
}

/// What a shadow map's depths depend on: the light's views, the map size and the casters.
#[derive(Clone, PartialEq)]
struct MapKey {
    /// View and projection of every face.
    views: Vec<(DMat4, DMat4)>,
    size: u32,
    casters: Vec<CasterKey>,
}

/// A caster as its depths depend on it. The mesh is held, so that its address cannot be
/// reused by another mesh while the key lives.
#[derive(Clone)]
struct CasterKey {
    mesh: Arc<TriangleMesh>,
    local_to_vworld: DMat4,
    cull: Cull,
}

impl PartialEq for CasterKey {
    fn eq(&self, other: &CasterKey) -> bool {
        Arc::ptr_eq(&self.mesh, &other.mesh)
            && self.local_to_vworld == other.local_to_vworld
            && self.cull == other.cull
    }
}

/// How many shadow-map faces a frame uses, and how many of them kept the last frame's
/// depths.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ShadowFaces {
    /// Faces of every map of the frame (one per directional or spot light, six per point
    /// light).
    pub total: u32,
    /// Of those, the faces reused from the last frame instead of drawn.
    pub reused: u32,
}

/// A light as a viewer: its view matrix (virtual world to the light's eye) and projection.
struct LightView {
    view: DMat4,
    projection: DMat4,
}

impl ShadowPass {
    /// Draws the map of every shadowing light of `snap`: each light with ShadowAttributes,
    /// and with `every_light` each other directional, spot or point light too (with the
    /// default attributes). With `reuse`, a map whose light views, size and casters equal
    /// the last frame's keeps its depths.
    pub fn draw(
        &mut self,
        snap: &Snapshot,
        every_light: bool,
        span_loop: SpanLoop,
        reuse: bool,
    ) -> ShadowFaces {
        // The last frame's maps and keys move to `previous` and `keys`; the lists they
        // leave are the emptied ones of the frame before.
        let (mut previous, mut keys) = std::mem::take(&mut self.last);
        std::mem::swap(&mut previous, &mut self.maps);
        std::mem::swap(&mut keys, &mut self.keys);
        self.maps.clear();
        self.keys.clear();
        if !reuse {
            keys.clear();
        }
        self.warnings.clear();
        let mut faces = ShadowFaces::default();
        for (j, light) in snap.lights.iter().enumerate() {
            let attributes = light
                .values
                .shadow
                .as_ref()
                .map(|s| s.values())
                .or(every_light.then(ShadowValues::default));
            let last = previous.get_mut(j).and_then(Option::take);
            let last_key = keys.get_mut(j).and_then(Option::take);
            let cached = match (last, last_key) {
                (Some(map), Some(key)) if attributes.is_some() => Some((map, key)),
                (map, _) => {
                    map.into_iter().for_each(|m| self.retire(m));
                    None
                }
            };
            let drawn =
                attributes.and_then(|a| self.light_map(snap, j, light, a, span_loop, cached));
            let (map, key, reused) = match drawn {
                Some((map, key, reused)) => (Some(map), Some(key), reused),
                None => (None, None, false),
            };
            let n = map.as_ref().map_or(0, |m| m.faces.len() as u32);
            faces.total += n;
            faces.reused += if reused { n } else { 0 };
            self.maps.push(map);
            self.keys.push(reuse.then_some(key).flatten());
        }
        // The depths of maps no longer in use go to the spares.
        previous.drain(..).flatten().for_each(|m| self.retire(m));
        keys.clear();
        self.last = (previous, keys);
        faces
    }

    /// Keeps the depth buffers of a map no longer in use for the next maps.
    fn retire(&mut self, map: ShadowMap) {
        for face in map.faces {
            self.spare.push((face.depth, face.drawn));
        }
    }

    /// What the last [`ShadowPass::draw`] drew otherwise than asked (a cube map's faces
    /// reduced to [`MAX_CUBE_FACE`]).
    pub fn warnings(&self) -> &[String] {
        &self.warnings
    }

    /// Each light's map of the last [`ShadowPass::draw`], by the snapshot's light index.
    pub fn maps(&self) -> &[Option<ShadowMap>] {
        &self.maps
    }

    /// The map of light `j` with what it was drawn from and whether it kept the depths of
    /// `last` (the light's map of the last frame and its key), or `None` when it casts
    /// nothing onto anything. A `last` not reused goes to the spares.
    fn light_map(
        &mut self,
        snap: &Snapshot,
        j: usize,
        light: &LightSnapshot,
        a: ShadowValues,
        span_loop: SpanLoop,
        last: Option<(ShadowMap, MapKey)>,
    ) -> Option<(ShadowMap, MapKey, bool)> {
        let mut last = last;
        let map = self.light_map_reusing(snap, j, light, a, span_loop, &mut last);
        if let Some((old, _)) = last {
            self.retire(old);
        }
        map
    }

    /// [`ShadowPass::light_map`]; takes `last` when its depths are reused.
    fn light_map_reusing(
        &mut self,
        snap: &Snapshot,
        j: usize,
        light: &LightSnapshot,
        a: ShadowValues,
        span_loop: SpanLoop,
        last: &mut Option<(ShadowMap, MapKey)>,
    ) -> Option<(ShadowMap, MapKey, bool)> {
        if !light.values.enable {
            return None;
        }
        let reached = |s: &&ShapeSnapshot| s.reach.get(j) == Some(&LightReach::Reaches);
        let casters: Vec<&ShapeSnapshot> = snap
            .shapes
            .iter()
            .filter(reached)
            .filter(|s| s.appearance.casts_shadows)
            .collect();
        // Unlit shapes cast (opaque geometry blocks light) but receive nothing.
        let receives = snap
            .shapes
            .iter()
            .filter(reached)
            .any(|s| s.appearance.lit && s.appearance.receives_shadows);
        if casters.is_empty() || !receives {
            return None;
        }
        let all = union(snap.shapes.iter().filter(reached).map(|s| s.vworld_bounds))?;
        let cast = union(casters.iter().map(|s| s.vworld_bounds))?;
        let l2w = &light.local_to_vworld;
        let cube = match light.values.kind {
            LightKind::Point { .. } => true,
            LightKind::Spot { spread_angle, .. } => spread_angle > MAX_SPOT_SPREAD,
            _ => false,
        };
        let size = if cube && a.map_size > MAX_CUBE_FACE {
            self.warnings.push(format!(
                "light {j}: a cube map of six {0}² faces would need {1} MB; drawn at {MAX_CUBE_FACE}² per face",
                a.map_size,
                (6 * 4 * (a.map_size as u64).pow(2)) >> 20
            ));
            MAX_CUBE_FACE
        } else {
            a.map_size
        };
        // A cube face is wider than 90° by enough that the filter's taps (16 texels at most,
        // plus rounding) near its edge still read real depths.
        let cube_half_tan = 1.0 + 36.0 / size as f64;
        let (views, projection, near, far, width) = match light.values.kind {
            LightKind::Ambient => return None,
            LightKind::Directional { direction } => {
                let dir = l2w
                    .transform_vector(direction.as_dvec3())
                    .normalize_or_zero();
                if dir == DVec3::ZERO {
                    return None;
                }
                let view = look_to_mat4(DVec3::ZERO, dir, up_for(dir));
                let (lo, hi) = light_box(&view, &cast);
                let (zlo, zhi) = light_box(&view, &all);
                // A square a little larger than the casters; depths a little beyond the
                // reached shapes (the view looks down −z).
                let half = 0.5 * (hi.x - lo.x).max(hi.y - lo.y).max(1e-6) * 1.02;
                let (cx, cy) = (0.5 * (lo.x + hi.x), 0.5 * (lo.y + hi.y));
                let depth = (zhi.z - zlo.z).max(1e-6);
                let (near, far) = (-zhi.z - 0.01 * depth, -zlo.z + 0.01 * depth);
                let projection =
                    opengl::orthographic(cx - half, cx + half, cy - half, cy + half, near, far);
                (
                    vec![LightView { view, projection }],
                    ShadowProjection::Orthographic,
                    near,
                    far,
                    2.0 * half,
                )
            }
            LightKind::Spot {
                position,
                direction,
                spread_angle,
                ..
            } if spread_angle <= MAX_SPOT_SPREAD => {
                let pos = l2w.transform_point(position.as_dvec3());
                let dir = l2w
                    .transform_vector(direction.as_dvec3())
                    .normalize_or_zero();
                if dir == DVec3::ZERO {
                    return None;
                }
                let (near, far) = depth_range(pos, &all)?;
                let half_tan = ((spread_angle as f64).max(0.01).tan() * 1.02).max(1e-3);
                let view = look_to_mat4(pos, dir, up_for(dir));
                let projection = opengl::frustum(
                    -half_tan * near,
                    half_tan * near,
                    -half_tan * near,
                    half_tan * near,
                    near,
                    far,
                );
                (
                    vec![LightView { view, projection }],
                    ShadowProjection::Perspective {
                        width_at_unit: 2.0 * half_tan as f32,
                    },
                    near,
                    far,
                    0.0,
                )
            }
            LightKind::Point { position, .. } | LightKind::Spot { position, .. } => {
                let pos = l2w.transform_point(position.as_dvec3());
                let (near, far) = depth_range(pos, &all)?;
                // Six 90° faces, each a little wider so that the filter's taps near an edge
                // still read real depths.
                let h = cube_half_tan * near;
                let views = cube_axes()
                    .map(|dir| LightView {
                        view: look_to_mat4(pos, dir, up_for(dir)),
                        projection: opengl::frustum(-h, h, -h, h, near, far),
                    })
                    .into();
                (
                    views,
                    ShadowProjection::Perspective {
                        width_at_unit: 2.0 * cube_half_tan as f32,
                    },
                    near,
                    far,
                    0.0,
                )
            }
        };
        let eye_from_world = snap.camera.view.matrix();
        let world_from_eye = eye_from_world.inverse();
        let light_eye = match light.values.kind {
            LightKind::Point { position, .. } | LightKind::Spot { position, .. } => {
                (eye_from_world * l2w.matrix()).transform_point3(position.as_dvec3())
            }
            _ => DVec3::ZERO,
        };
        let key = MapKey {
            views: views.iter().map(|v| (v.view, v.projection)).collect(),
            size,
            casters: casters
                .iter()
                .map(|s| CasterKey {
                    mesh: s.mesh.clone(),
                    local_to_vworld: s.local_to_vworld,
                    cull: s.appearance.cull,
                })
                .collect(),
        };
        let mut kept = match last.take() {
            Some((old, old_key)) if old_key == key => Some(old.faces.into_iter()),
            other => {
                *last = other;
                None
            }
        };
        let reused = kept.is_some();
        let faces = views
            .iter()
            .map(|v| {
                let (depth, drawn) = match kept.as_mut().and_then(Iterator::next) {
                    Some(face) => (face.depth, face.drawn),
                    None => self.depth_face(&casters, v, size, span_loop),
                };
                // The view axis (−z of the light's eye) in the viewer's eye space.
                let axis = v.view.inverse().transform_vector3(DVec3::NEG_Z);
                ShadowFace {
                    // T_L · T_V⁻¹: the viewer's eye to the light's clip space.
                    eye_to_light: (v.projection * v.view * world_from_eye).as_mat4(),
                    axis: eye_from_world.transform_vector3(axis).as_vec3(),
                    depth,
                    drawn,
                }
            })
            .collect();
        let map = ShadowMap {
            size,
            tile: TILE as u32,
            faces,
            projection,
            near: near as f32,
            far: far as f32,
            width: width as f32,
            light_eye: light_eye.as_vec3(),
            constant_bias: a.constant_bias,
            slope_bias: a.slope_bias,
            filter: a.filter,
        };
        Some((map, key, reused))
    }

    /// Rasterizes the depth of `casters` seen by the light through `v` into a
    /// `size × size` face: its depths, tile by tile, and which tiles were drawn.
    fn depth_face(
        &mut self,
        casters: &[&ShapeSnapshot],
        v: &LightView,
        size: u32,
        span_loop: SpanLoop,
    ) -> (Vec<f32>, Vec<bool>) {
        self.casters.clear();
        self.casters
            .extend(casters.iter().map(|s| depth_only(s, &v.view)));
        let n = self.casters.len();
        if self.buffers.len() < n {
            self.buffers.resize_with(n, ShapeBuffers::default);
        }
        self.states.clear();
        self.states.extend(self.casters.iter().map(|s| DrawState {
            depth_only: true,
            ..DrawState::for_shape(s, None)
        }));
        let ctx = VertexContext {
            projection: v.projection.as_mat4(),
            width: size,
            height: size,
            lighting: LightingOptions::default(),
            fog_unit: 1.0,
            shadows: &[],
        };
        self.buffers[..n]
            .par_iter_mut()
            .zip(self.casters.par_iter().zip(self.states.par_iter()))
            .for_each(|(buf, (shape, state))| {
                process_shape(shape, state, &ctx, buf);
                // Only triangles cast.
                buf.lines.clear();
                buf.points.clear();
            });
        let buffers = &self.buffers[..n];
        self.bins.fill(buffers, &self.states, size, size);
        let tiles_x = (size as usize).div_ceil(TILE);
        let tiles = tiles_x * tiles_x;
        self.rows.resize_with(tiles, || Vec::with_capacity(TILE));
        let (mut depth, mut drawn) = self
            .spare
            .iter()
            .position(|(d, _)| d.len() == tiles * TILE_PIXELS)
            .map(|i| self.spare.swap_remove(i))
            .unwrap_or_else(|| (vec![1.0; tiles * TILE_PIXELS], vec![false; tiles]));
        let input = RasterInput {
            shapes: &self.casters,
            buffers,
            states: &self.states,
            width: size,
            height: size,
            lighting: LightingOptions::default(),
            span_loop,
            shadows: &[],
        };
        let bins = &self.bins;
        depth
            .par_chunks_mut(TILE_PIXELS)
            .zip(drawn.par_iter_mut())
            .zip(self.rows.par_iter_mut())
            .enumerate()
            .for_each(|(t, ((depth, drawn), rows))| {
                let lists = bins.tile(t);
                *drawn = lists.iter().any(|l| !l.is_empty());
                if !*drawn {
                    return;
                }
                depth.fill(1.0);
                let mut tile = TileTarget {
                    x0: ((t % tiles_x) * TILE) as u32,
                    y0: ((t / tiles_x) * TILE) as u32,
                    color: &mut [],
                    depth,
                    rows,
                    pass: TilePass::Forward,
                };
                raster_tile(&input, &lists, &mut tile, &mut 1.0);
            });
        (depth, drawn)
    }
}

/// A caster as the light sees it: its triangles, culled as its PolygonAttributes say (a
/// closed shape casts the same shadow from its front faces alone, at half the work),
/// nothing but depth.
fn depth_only(s: &ShapeSnapshot, light_view: &DMat4) -> ShapeSnapshot {
    let mut appearance = s.appearance.clone();
    appearance.lit = false;
    appearance.vertex_colors = false;
    appearance.texturing = None;
    appearance.tex_coord_generation = None;
    appearance.bump = None;
    appearance.polygon_mode = PolygonAttributes::POLYGON_FILL;
    appearance.transparency = Transparency::Opaque;
    appearance.depth_test = true;
    appearance.depth_write = true;
    ShapeSnapshot {
        node: s.node.clone(),
        mesh: s.mesh.clone(),
        local_to_vworld: s.local_to_vworld,
        model_view: (*light_view * s.local_to_vworld).as_mat4(),
        normal_matrix: Mat3::IDENTITY,
        renormalize: false,
        appearance,
        lights: Vec::new(),
        light_ids: Vec::new(),
        reach: Vec::new(),
        ambient: Vec3::ZERO,
        vworld_bounds: s.vworld_bounds,
        fog: None,
    }
}

/// The smallest box holding every box of `boxes` (`None` for none).
fn union(boxes: impl Iterator<Item = BoundingBox>) -> Option<(DVec3, DVec3)> {
    boxes.fold(None, |acc, b| {
        let (lo, hi) = (b.lower, b.upper);
        Some(match acc {
            None => (lo, hi),
            Some((l, h)) => (l.min(lo), h.max(hi)),
        })
    })
}

/// The eight corners of a box.
fn corners((lo, hi): &(DVec3, DVec3)) -> [DVec3; 8] {
    std::array::from_fn(|i| {
        DVec3::new(
            if i & 1 == 0 { lo.x } else { hi.x },
            if i & 2 == 0 { lo.y } else { hi.y },
            if i & 4 == 0 { lo.z } else { hi.z },
        )
    })
}

/// The bounds, in the light's eye space (`view`), of a virtual-world box.
fn light_box(view: &DMat4, b: &(DVec3, DVec3)) -> (DVec3, DVec3) {
    let mut lo = DVec3::INFINITY;
    let mut hi = DVec3::NEG_INFINITY;
    for c in corners(b) {
        let p = view.transform_point3(c);
        (lo, hi) = (lo.min(p), hi.max(p));
    }
    (lo, hi)
}

/// Near and far distances from a light at `pos` that hold every point of box `b`: far
/// beyond its farthest corner, near at its nearest point (or, for a box around the light,
/// a thousandth of far). `None` when the box is degenerate or not finite.
fn depth_range(pos: DVec3, b: &(DVec3, DVec3)) -> Option<(f64, f64)> {
    let far = corners(b)
        .iter()
        .map(|c| c.distance(pos))
        .fold(0.0, f64::max)
        * 1.01;
    let nearest = pos.clamp(b.0, b.1).distance(pos) * 0.99;
    let near = nearest.max(far * 1e-3);
    (far.is_finite() && far > near && near > 0.0).then_some((near, far))
}

/// An up vector not parallel to `dir`.
fn up_for(dir: DVec3) -> DVec3 {
    if dir.y.abs() < 0.99 {
        DVec3::Y
    } else {
        DVec3::Z
    }
}

/// The six view directions of a cube map: +x, −x, +y, −y, +z, −z.
fn cube_axes() -> [DVec3; 6] {
    [
        DVec3::X,
        DVec3::NEG_X,
        DVec3::Y,
        DVec3::NEG_Y,
        DVec3::Z,
        DVec3::NEG_Z,
    ]
}
