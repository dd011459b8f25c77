//! Patches and elements: every shape's world-space triangles meshed into patches no larger
//! than a chosen area (the shooters, each with one hemicube) and each patch into finer
//! elements (the receivers), the substructuring of Cohen, Greenberg, Immel and Brock (1986).
//!
//! The mesh conforms: a triangle is cut into n² equal triangles (its edges into n equal
//! parts), and every triangle of one connected surface (triangles that share a vertex
//! position) takes the same n, so two neighbours cut their common edge at the same points
//! and vertex radiosities interpolate across it without cracks. Points on an edge are
//! computed from the edge's end points in one fixed order, so both neighbours get them bit
//! for bit.
//!
//! Reflectance ρ is the Material's diffuse colour, times the texture's average colour when
//! the shape is textured ([`texture_average`]: whatever the texture mode, the surface's
//! mean diffuse reflectance), emission E its emissive colour: an emissive shape is a light
//! source. A shape without lighting (no Material, or no normals)
//! is an occluder that absorbs everything (ρ = 0, E = 0) and is drawn as it was.
//! Transparent shapes count as opaque; lines and points are left out.

use crate::RadiosityError;
use glam::{DVec3, Vec3};
use j3d_render::Snapshot;
use std::collections::HashMap;
use std::ops::Range;

/// The largest reflectance kept: ρ ≥ 1 reflects all light forever and cannot converge.
pub const MAX_REFLECTANCE: f32 = 0.99;
/// The most patches a scene may be meshed into.
pub const MAX_PATCHES: usize = 200_000;
/// The most elements a scene may be meshed into (and an item buffer can name: 24 bits).
pub const MAX_ELEMENTS: usize = 1 << 22;
/// The most an element subdivision may be (elements per patch edge).
pub const MAX_ELEMENT_SUBDIVISION: u32 = 16;

/// How a snapshot is meshed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MeshOptions {
    /// The largest area of a patch, in virtual-world units squared.
    pub patch_area: f32,
    /// Each patch edge is cut into this many element edges (1: elements are the patches).
    pub element_subdivision: u32,
}

impl Default for MeshOptions {
    fn default() -> Self {
        MeshOptions {
            patch_area: 0.01,
            element_subdivision: 2,
        }
    }
}

/// A shooting patch: one hemicube is placed at its centre.
#[derive(Clone, Debug, PartialEq)]
pub struct Patch {
    /// Its corners, counter-clockwise seen from its front.
    pub corners: [Vec3; 3],
    /// Its centroid, in virtual-world coordinates.
    pub center: Vec3,
    /// Its unit normal (the side its vertices run counter-clockwise on).
    pub normal: Vec3,
    /// Its area.
    pub area: f32,
    /// Reflectance ρ per RGB channel, in [0, MAX_REFLECTANCE].
    pub reflectance: Vec3,
    /// Emission E per RGB channel (radiosity units).
    pub emission: Vec3,
    /// Its elements, indices into [`PatchMesh::elements`].
    pub elements: Range<u32>,
}

/// A receiving element: a triangle of a patch.
#[derive(Clone, Debug, PartialEq)]
pub struct Element {
    /// Its corners, counter-clockwise seen from its front.
    pub vertices: [Vec3; 3],
    /// Its unit normal.
    pub normal: Vec3,
    /// Its area.
    pub area: f32,
    /// The patch it belongs to.
    pub patch: u32,
}

/// The meshed elements of one shape of the snapshot.
#[derive(Clone, Debug, PartialEq)]
pub struct Surface {
    /// Index into [`Snapshot::shapes`].
    pub shape: usize,
    /// Its elements.
    pub elements: Range<u32>,
    /// False for an occluder without lighting (drawn as it was, not with radiosities).
    pub lit: bool,
}

/// A snapshot meshed for radiosity.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PatchMesh {
    /// The patches (shooters).
    pub patches: Vec<Patch>,
    /// The elements (receivers).
    pub elements: Vec<Element>,
    /// The shapes meshed, in snapshot order.
    pub surfaces: Vec<Surface>,
    /// Triangles skipped because they have no area (degenerate or not finite).
    pub degenerate_triangles: usize,
    /// What was changed to make the scene solvable (reflectances clamped, degenerate
    /// triangles skipped), one line each.
    pub warnings: Vec<String>,
}

impl PatchMesh {
    /// Meshes every shape of `snap` into patches of at most `options.patch_area` and each
    /// patch into `element_subdivision²` elements. Errors: a patch area that is not a
    /// positive finite number, a subdivision out of 1..=[`MAX_ELEMENT_SUBDIVISION`], or more
    /// than [`MAX_PATCHES`] patches or [`MAX_ELEMENTS`] elements (refused before meshing).
    pub fn new(snap: &Snapshot, options: MeshOptions) -> Result<PatchMesh, RadiosityError> {
        let area = options.patch_area;
        if !area.is_finite() || area <= 0.0 {
            return Err(RadiosityError::PatchArea(area));
        }
        let m = options.element_subdivision;
        if !(1..=MAX_ELEMENT_SUBDIVISION).contains(&m) {
            return Err(RadiosityError::ElementSubdivision(m));
        }
        let mut mesh = PatchMesh::default();
        let mut clamped = 0usize;
        let mut shapes = Vec::new();
        let mut patch_count = 0usize;
        for (index, shape) in snap.shapes.iter().enumerate() {
            let l2w = shape.local_to_vworld;
            let world: Vec<Vec3> = shape
                .mesh
                .positions
                .iter()
                .map(|p| l2w.transform_point3(p.as_dvec3()).as_vec3())
                .collect();
            let mut triangles = Vec::new();
            for t in &shape.mesh.triangles {
                let corners = t.map(|i| world[i as usize]);
                if triangle_area(&corners) > 0.0 {
                    triangles.push(corners);
                } else {
                    mesh.degenerate_triangles += 1;
                }
            }
            let cuts = surface_cuts(&triangles, area);
            patch_count = cuts
                .iter()
                .fold(patch_count, |sum, &n| sum.saturating_add(n * n));
            if patch_count > MAX_PATCHES {
                return Err(RadiosityError::TooManyPatches {
                    patch_area: area,
                    limit: MAX_PATCHES,
                });
            }
            shapes.push((index, triangles, cuts));
        }
        if patch_count.saturating_mul((m * m) as usize) > MAX_ELEMENTS {
            return Err(RadiosityError::TooManyElements {
                patch_area: area,
                element_subdivision: m,
                limit: MAX_ELEMENTS,
            });
        }
        for (index, triangles, cuts) in shapes {
            let appearance = &snap.shapes[index].appearance;
            let lit = appearance.lit;
            let (mut rho, emission) = if lit {
                let texture = appearance
                    .texturing
                    .as_ref()
                    .map_or(Vec3::ONE, texture_average);
                (
                    appearance.material.diffuse * texture,
                    appearance.material.emissive,
                )
            } else {
                (Vec3::ZERO, Vec3::ZERO)
            };
            let bad = !rho.is_finite() || rho.cmpge(Vec3::splat(MAX_REFLECTANCE)).any();
            if bad || rho.cmplt(Vec3::ZERO).any() {
                clamped += 1;
                rho = Vec3::select(rho.is_nan_mask(), Vec3::ZERO, rho)
                    .clamp(Vec3::ZERO, Vec3::splat(MAX_REFLECTANCE));
            }
            let emission = Vec3::select(emission.is_nan_mask(), Vec3::ZERO, emission)
                .clamp(Vec3::ZERO, Vec3::splat(f32::MAX));
            let first = mesh.elements.len() as u32;
            for (corners, n) in triangles.iter().zip(cuts) {
                for p in subdivide(corners, n) {
                    mesh.add_patch(&p, m as usize, rho, emission);
                }
            }
            mesh.surfaces.push(Surface {
                shape: index,
                elements: first..mesh.elements.len() as u32,
                lit,
            });
        }
        if clamped > 0 {
            mesh.warnings.push(format!(
                "radiosity: the diffuse colour of {clamped} shape(s) is outside [0, 1) and was clamped to [0, {MAX_REFLECTANCE}] (a reflectance of 1 or more never converges)"
            ));
        }
        if mesh.degenerate_triangles > 0 {
            mesh.warnings.push(format!(
                "radiosity: {} triangle(s) without area skipped",
                mesh.degenerate_triangles
            ));
        }
        Ok(mesh)
    }

    fn add_patch(&mut self, corners: &[Vec3; 3], m: usize, rho: Vec3, emission: Vec3) {
        let patch = self.patches.len() as u32;
        let first = self.elements.len() as u32;
        for e in subdivide(corners, m) {
            let (normal, area) = normal_and_area(&e);
            self.elements.push(Element {
                vertices: e,
                normal,
                area,
                patch,
            });
        }
        let (normal, area) = normal_and_area(corners);
        self.patches.push(Patch {
            corners: *corners,
            center: (corners[0] + corners[1] + corners[2]) / 3.0,
            normal,
            area,
            reflectance: rho,
            emission,
            elements: first..self.elements.len() as u32,
        });
    }

    /// The total emitted power Σ E_i A_i, per channel.
    pub fn emitted_power(&self) -> glam::DVec3 {
        self.patches
            .iter()
            .map(|p| p.emission.as_dvec3() * p.area as f64)
            .sum()
    }
}

/// The mean RGB of a texture's base level (of all six faces of a cube map): what ρ is
/// multiplied by on a textured shape.
pub fn texture_average(t: &j3d_render::Texturing) -> Vec3 {
    let faces: Vec<&j3d_render::TextureImage> = match t.texels.as_ref() {
        j3d_render::Texels::Image(image) => vec![image],
        j3d_render::Texels::CubeMap(faces) => faces.iter().collect(),
    };
    let (sum, n) = faces
        .iter()
        .flat_map(|f| &f.texels)
        .fold((glam::DVec3::ZERO, 0usize), |(sum, n), texel| {
            (sum + texel.truncate().as_dvec3(), n + 1)
        });
    if n == 0 {
        Vec3::ONE
    } else {
        (sum / n as f64).as_vec3()
    }
}

/// The unit normal and the area of a triangle (counter-clockwise front).
pub fn normal_and_area(t: &[Vec3; 3]) -> (Vec3, f32) {
    let c = (t[1] - t[0]).cross(t[2] - t[0]);
    (c.normalize_or_zero(), 0.5 * c.length())
}

/// A triangle's area, 0 for one that is degenerate (its area vanishes against its longest
/// edge squared) or not finite.
fn triangle_area(t: &[Vec3; 3]) -> f32 {
    let (_, area) = normal_and_area(t);
    let longest = (t[1] - t[0])
        .length_squared()
        .max((t[2] - t[1]).length_squared())
        .max((t[0] - t[2]).length_squared());
    if area.is_finite() && area > 1e-6 * longest {
        area
    } else {
        0.0
    }
}

/// For each triangle, how many parts its edges are cut into: one n for all triangles of a
/// connected surface (triangles sharing a vertex position), the least that makes its largest
/// triangle's parts no larger than `patch_area`.
fn surface_cuts(triangles: &[[Vec3; 3]], patch_area: f32) -> Vec<usize> {
    let mut parent: Vec<usize> = (0..triangles.len()).collect();
    fn root(parent: &mut [usize], mut i: usize) -> usize {
        while parent[i] != i {
            parent[i] = parent[parent[i]];
            i = parent[i];
        }
        i
    }
    let mut first_at: HashMap<[u32; 3], usize> = HashMap::new();
    for (i, t) in triangles.iter().enumerate() {
        for p in t {
            let j = *first_at.entry(p.to_array().map(f32::to_bits)).or_insert(i);
            let (a, b) = (root(&mut parent, i), root(&mut parent, j));
            parent[a] = b;
        }
    }
    let mut largest: HashMap<usize, f32> = HashMap::new();
    for (i, t) in triangles.iter().enumerate() {
        let r = root(&mut parent, i);
        let a = largest.entry(r).or_insert(0.0);
        *a = a.max(triangle_area(t));
    }
    (0..triangles.len())
        .map(|i| {
            let a = largest[&root(&mut parent, i)];
            // At most MAX_PATCHES cuts per edge: the caller refuses anything near that.
            ((a / patch_area).sqrt().ceil() as usize).clamp(1, MAX_PATCHES)
        })
        .collect()
}

/// The point k/n of the way along the edge (p, q), computed from the end points in a fixed
/// order, so the triangles on both sides of an edge get the same bits.
fn edge_point(p: Vec3, q: Vec3, k: usize, n: usize) -> Vec3 {
    let key = |v: Vec3| v.to_array().map(f32::to_bits);
    let (a, b, k) = if key(p) <= key(q) {
        (p, q, k)
    } else {
        (q, p, n - k)
    };
    if k == 0 {
        a
    } else if k == n {
        b
    } else {
        (a.as_dvec3() + (b.as_dvec3() - a.as_dvec3()) * (k as f64 / n as f64)).as_vec3()
    }
}

/// A triangle cut into n² equal triangles of the same winding: its edges in n equal parts.
pub fn subdivide(t: &[Vec3; 3], n: usize) -> Vec<[Vec3; 3]> {
    if n == 1 {
        return vec![*t];
    }
    let [a, b, c] = *t;
    // Grid point (i, j) = a + (b − a)·i/n + (c − a)·j/n, i + j ≤ n.
    let point = |i: usize, j: usize| {
        if j == 0 {
            edge_point(a, b, i, n)
        } else if i == 0 {
            edge_point(a, c, j, n)
        } else if i + j == n {
            edge_point(b, c, j, n)
        } else {
            let (a, b, c) = (a.as_dvec3(), b.as_dvec3(), c.as_dvec3());
            let p: DVec3 = a + (b - a) * (i as f64 / n as f64) + (c - a) * (j as f64 / n as f64);
            p.as_vec3()
        }
    };
    let mut out = Vec::with_capacity(n * n);
    for j in 0..n {
        for i in 0..n - j {
            out.push([point(i, j), point(i + 1, j), point(i, j + 1)]);
            if i + j + 1 < n {
                out.push([point(i + 1, j), point(i + 1, j + 1), point(i, j + 1)]);
            }
        }
    }
    out
}
