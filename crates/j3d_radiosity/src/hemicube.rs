//! Form factors by the hemicube (Cohen and Greenberg 1985).
//!
//! A half cube of edge 2 is put over the shooting patch's centre, its top face at distance 1
//! along the normal, four half faces around it. The scene is drawn onto each face by the
//! project's own rasterizer as an item buffer: every element flat in a colour that encodes
//! its index, lighting off, depth test on, so each cell sees the nearest element in its
//! direction (the visibility term H_ij). The form factor from the patch to an element is the
//! sum of the delta form factors of the cells that see it:
//!
//! ```text
//! ΔF(cell) = cos θ_i · cos θ_cell / (π r²) · ΔA = (p·n)(p·f) / (π |p|⁴) · ΔA
//! ```
//!
//! with p the cell's centre seen from the patch centre, n the patch normal, f the face's
//! outward normal and ΔA = (2/resolution)² the cell's area: 1 / (π (x² + y² + 1)²) · ΔA on the
//! top face, z / (π (x² + z² + 1)²) · ΔA on a side face ([`delta_form_factor`]). The cells'
//! values at the cell centres sum to 1 only up to the discretisation (1.00013 at resolution
//! 64, 1.00003 at 128); the table is scaled so they sum to 1 exactly, so that a closed scene
//! neither gains nor loses energy.

use crate::RadiosityError;
use crate::patches::PatchMesh;
use glam::{DVec3, Vec3, Vec4};
use j3d_core::{PolygonAttributes, ShadeModel, Shape3D, TriangleMesh};
use j3d_render::{Camera, RenderOptions, Renderer, ShapeSnapshot, Snapshot};
use std::f64::consts::PI;
use std::sync::Arc;

/// The element each cell of a hemicube's five faces sees (`None`: nothing), face by face
/// ([`ItemBuffer::faces`]).
pub type HemicubeFaces = [Vec<Option<u32>>; 5];

/// The largest hemicube resolution (cells along the full face's edge).
pub const MAX_RESOLUTION: u32 = 2048;

/// The delta form factor of a hemicube cell of area `cell_area` centred at `p` (seen from
/// the patch centre, on a face at distance 1 whose outward normal is `face`), for the patch
/// normal `normal`: (p·n)(p·f) / (π |p|⁴) · ΔA.
pub fn delta_form_factor(p: DVec3, normal: DVec3, face: DVec3, cell_area: f64) -> f64 {
    let r2 = p.length_squared();
    p.dot(normal) * p.dot(face) / (PI * r2 * r2) * cell_area
}

/// The hemicube's delta form factors, cell by cell.
#[derive(Clone, Debug)]
pub struct Hemicube {
    resolution: u32,
    /// The top face, `resolution²` cells, row by row from the top of the picture.
    top: Vec<f32>,
    /// A side face, `resolution × resolution/2` cells (the four are alike).
    side: Vec<f32>,
}

impl Hemicube {
    /// The hemicube with `resolution` cells along the top face's edge (an even number of
    /// 2..=[`MAX_RESOLUTION`]).
    pub fn new(resolution: u32) -> Result<Hemicube, RadiosityError> {
        if !(2..=MAX_RESOLUTION).contains(&resolution) || !resolution.is_multiple_of(2) {
            return Err(RadiosityError::HemicubeResolution(resolution));
        }
        let r = resolution as usize;
        let cell = 2.0 / resolution as f64;
        let coord = |k: usize| -1.0 + (k as f64 + 0.5) * cell;
        let normal = DVec3::Z;
        // A picture's row 0 is its top: y = 1 on the top face, z = 1 on a side face.
        let mut top = Vec::with_capacity(r * r);
        for row in 0..r {
            for col in 0..r {
                let p = DVec3::new(coord(col), -coord(row), 1.0);
                top.push(delta_form_factor(p, normal, DVec3::Z, cell * cell));
            }
        }
        let mut side = Vec::with_capacity(r * r / 2);
        for row in 0..r / 2 {
            for col in 0..r {
                let p = DVec3::new(coord(col), 1.0, -coord(row));
                side.push(delta_form_factor(p, normal, DVec3::Y, cell * cell));
            }
        }
        let total: f64 = top.iter().sum::<f64>() + 4.0 * side.iter().sum::<f64>();
        Ok(Hemicube {
            resolution,
            top: top.iter().map(|f| (f / total) as f32).collect(),
            side: side.iter().map(|f| (f / total) as f32).collect(),
        })
    }

    /// Cells along the top face's edge.
    pub fn resolution(&self) -> u32 {
        self.resolution
    }

    /// The top face's delta form factors, row by row from the top of its picture.
    pub fn top(&self) -> &[f32] {
        &self.top
    }

    /// A side face's delta form factors (`resolution × resolution/2`), row by row from the
    /// top of its picture (the row next to the top face).
    pub fn side(&self) -> &[f32] {
        &self.side
    }
}

/// Where a hemicube stands: the centre and normal of the patch (or part of a patch) it
/// belongs to, and that part's area, which bounds the near plane.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Placement {
    /// The centre, in virtual-world coordinates.
    pub center: Vec3,
    /// The unit normal: the top face's direction.
    pub normal: Vec3,
    /// The area of the part of the patch the hemicube stands for.
    pub area: f32,
}

/// The item buffer: the elements as one world-space mesh, each triangle flat in the colour
/// of its index + 1 (0, the clear colour, is "nothing"), drawn through the public Renderer.
pub struct ItemBuffer {
    hemicube: Arc<Hemicube>,
    mesh: Arc<TriangleMesh>,
    node: Shape3D,
    /// The scene's bounding-box diagonal.
    diagonal: f64,
    renderer: Renderer,
}

/// The element an item-buffer pixel shows (its colour is the index + 1), `None` for the
/// clear colour.
fn element_id([r, g, b, _]: [u8; 4]) -> Option<u32> {
    let id = u32::from(r) | u32::from(g) << 8 | u32::from(b) << 16;
    id.checked_sub(1)
}

/// An element index + 1 as an RGB colour (8 bits a channel).
fn id_color(id: u32) -> Vec4 {
    let byte = |s: u32| ((id >> s) & 0xff) as f32 / 255.0;
    Vec4::new(byte(0), byte(8), byte(16), 1.0)
}

impl ItemBuffer {
    /// The item buffer of `mesh`'s elements for `hemicube`.
    pub fn new(mesh: &PatchMesh, hemicube: Arc<Hemicube>) -> ItemBuffer {
        let mut items = TriangleMesh::default();
        let mut bounds = j3d_core::BoundingBox::empty();
        for (i, e) in mesh.elements.iter().enumerate() {
            let base = items.positions.len() as u32;
            items.positions.extend(e.vertices);
            items.colors.extend([id_color(i as u32 + 1); 3]);
            items.triangles.push([base, base + 1, base + 2]);
            for v in e.vertices {
                bounds.combine_point(v.as_dvec3());
            }
        }
        let diagonal = if mesh.elements.is_empty() {
            1.0
        } else {
            (bounds.upper - bounds.lower).length().max(1e-6)
        };
        ItemBuffer {
            hemicube,
            mesh: Arc::new(items),
            node: Shape3D::new(None, None),
            diagonal,
            renderer: Renderer::new(RenderOptions::default()),
        }
    }

    /// The hemicube it draws.
    pub fn hemicube(&self) -> &Hemicube {
        &self.hemicube
    }

    /// The cameras of the five faces of the hemicube at `at`: the top face, then the four
    /// sides. The near plane is 10⁻³ of the scene's size (the f32 depth buffer then tells
    /// apart surfaces 10⁻⁴ of the scene's size apart at its far end, such as a lamp under a
    /// ceiling), but no more than a tenth of the patch part's edge, so that nothing next to
    /// the patch is clipped away.
    fn face_cameras(&self, at: &Placement) -> [Camera; 5] {
        let d = self.diagonal;
        let near = (0.1 * f64::from(at.area).sqrt()).clamp(d * 1e-7, d * 1e-3);
        let far = d * 2.0;
        let (center, normal) = (at.center, at.normal);
        let n = normal.as_dvec3().normalize();
        let helper = if n.x.abs() < 0.6 { DVec3::X } else { DVec3::Y };
        let t = n.cross(helper).normalize();
        let b = n.cross(t);
        let eye = center.as_dvec3();
        let r = self.hemicube.resolution;
        let top = Camera::looking(eye, n, b, [-1.0, 1.0, -1.0, 1.0], near, far, r, r);
        let side =
            |f: DVec3| Camera::looking(eye, f, n, [-1.0, 1.0, 0.0, 1.0], near, far, r, r / 2);
        [top, side(t), side(b), side(-t), side(-b)]
    }

    /// Draws one face into the item buffer: each pixel holds the index + 1 of the element it
    /// sees in its red, green and blue bytes (0: nothing).
    fn draw_face(&mut self, camera: Camera) -> &image::RgbaImage {
        let shape = ShapeSnapshot::unlit(
            self.node.clone(),
            self.mesh.clone(),
            &camera,
            ShadeModel::Flat,
            PolygonAttributes::CULL_NONE,
        );
        let snap = Snapshot {
            camera,
            clear_color: Vec3::ZERO,
            background_image: None,
            shapes: vec![shape],
            lights: Vec::new(),
            warnings: Vec::new(),
            over_budget: None,
        };
        self.renderer.render_snapshot(&snap).image
    }

    /// The element index seen in each cell of the five faces of the hemicube at `at`, `None`
    /// where nothing is seen: the top face (`resolution²` cells),
    /// then the four side faces (`resolution × resolution/2` each), row by row from the top
    /// of each face's picture (a side face's top row touches the top face).
    pub fn faces(&mut self, at: &Placement) -> HemicubeFaces {
        self.face_cameras(at).map(|camera| {
            self.draw_face(camera)
                .pixels()
                .map(|p| element_id(p.0))
                .collect()
        })
    }

    /// Adds, for each element visible from the hemicube at `at`, the delta form factors of
    /// the cells that see it, times `weight`, to `row[element]` (`row` has one entry per
    /// element). Elements whose back faces the centre receive nothing: they only block.
    pub fn gather(&mut self, at: &Placement, weight: f32, elements: &PatchMesh, row: &mut [f32]) {
        let hemicube = self.hemicube.clone();
        let center = at.center;
        for (face, camera) in self.face_cameras(at).into_iter().enumerate() {
            let deltas = if face == 0 {
                &hemicube.top
            } else {
                &hemicube.side
            };
            for (pixel, delta) in self.draw_face(camera).pixels().zip(deltas) {
                let Some(e) = element_id(pixel.0) else {
                    continue;
                };
                let e = e as usize;
                if let Some(el) = elements.elements.get(e)
                    && el.normal.dot(center - el.vertices[0]) > 0.0
                {
                    row[e] += delta * weight;
                }
            }
        }
    }
}

/// The five faces of [`ItemBuffer::faces`] unfolded into a cross on a `2r × 2r` picture
/// (r the resolution): the top face in the middle, the four half faces folded out around
/// it (side(b) above, turned 180°; side(−b) below; side(t) left; side(−t) right), each cell
/// in `colour(id)`. The corners, outside every face, are in `colour(None)`.
pub fn unfold(
    faces: &HemicubeFaces,
    resolution: u32,
    colour: impl Fn(Option<u32>) -> [u8; 3],
) -> image::RgbImage {
    let (r, h) = (resolution, resolution / 2);
    let mut img = image::RgbImage::from_pixel(2 * r, 2 * r, image::Rgb(colour(None)));
    for (face, cells) in faces.iter().enumerate() {
        for (k, id) in cells.iter().enumerate() {
            let (c, row) = (k as u32 % r, k as u32 / r);
            let (x, y) = match face {
                0 => (h + c, h + row),
                1 => (h - 1 - row, h + c),
                2 => (3 * h - 1 - c, h - 1 - row),
                3 => (3 * h + row, 3 * h - 1 - c),
                _ => (h + c, 3 * h + row),
            };
            if x < 2 * r && y < 2 * r {
                img.put_pixel(x, y, image::Rgb(colour(*id)));
            }
        }
    }
    img
}
