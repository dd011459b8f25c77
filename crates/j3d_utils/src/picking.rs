//! `com.sun.j3d.utils.picking`: which object lies under a pixel.
//!
//! [`PickCanvas`] casts the ray from the eye through a pixel of the canvas (a cone when
//! the tolerance is above 0, as Java's PickConeRay) into the virtual world and tests it
//! against every Shape3D under a root. In BOUNDS mode, the mode the lecture examples use,
//! a shape is hit where the cone meets its bounds (its geometry's bounding box moved to
//! the virtual world); [`PickCanvas::pick_closest`] returns the hit nearest to the eye.

use glam::DVec3;
use j3d_core::node::caps::ENABLE_PICK_REPORTING;
use j3d_core::traverse::{Children, walk};
use j3d_core::{Bounds, Node, NodeRef, Shape3D, Transform3D, View};

/// What a pick result holds, and how to ask for one of its nodes (`PickResult.PRIMITIVE`, …).
#[derive(Clone, Debug)]
pub struct PickResult {
    /// The nodes from the root down to the shape.
    pub path: Vec<Node>,
    /// The shape hit.
    pub shape: Shape3D,
    /// Distance from the eye to where the ray enters the shape's bounds.
    pub distance: f64,
}

impl PickResult {
    /// `PickResult.PRIMITIVE`: the utility primitive (Box, Sphere, …) the shape belongs to.
    pub const PRIMITIVE: i32 = 0x1;
    /// `PickResult.SHAPE3D`.
    pub const SHAPE3D: i32 = 0x2;
    /// `PickResult.TRANSFORM_GROUP`: the closest pick-reporting TransformGroup above the shape.
    pub const TRANSFORM_GROUP: i32 = 0x8;
    /// `PickResult.GROUP`: the closest pick-reporting Group above the shape.
    pub const GROUP: i32 = 0x40;

    /// `getNode(flag)`: the closest node of that kind on the path, from the shape up. As in
    /// Java 3D, groups (TRANSFORM_GROUP, GROUP) are reported only when they have
    /// ENABLE_PICK_REPORTING.
    pub fn get_node(&self, flag: i32) -> Option<Node> {
        let primitive = |n: &Node| {
            matches!(
                n.class_name(),
                "Box" | "Sphere" | "Cylinder" | "Cone" | "ColorCube"
            )
        };
        self.path.iter().rev().find_map(|n| {
            let kind = n.as_ref_kind();
            let wanted = match flag {
                Self::SHAPE3D => matches!(kind, NodeRef::Shape3D(_)),
                Self::PRIMITIVE => primitive(n),
                Self::TRANSFORM_GROUP => {
                    matches!(kind, NodeRef::TransformGroup(_))
                        && n.get_capability(ENABLE_PICK_REPORTING)
                }
                Self::GROUP => {
                    matches!(kind, NodeRef::Group(_)) && n.get_capability(ENABLE_PICK_REPORTING)
                }
                _ => false,
            };
            wanted.then(|| n.clone())
        })
    }
}

/// `com.sun.j3d.utils.picking.PickCanvas`: picking through a canvas of a given size.
#[derive(Clone, Debug)]
pub struct PickCanvas {
    view: View,
    size: (u32, u32),
    root: Node,
    mode: i32,
    tolerance: f64,
    pixel: (f64, f64),
}

impl PickCanvas {
    /// `PickTool.BOUNDS`: test the shapes' bounds.
    pub const BOUNDS: i32 = 0x200;
    /// `PickTool.GEOMETRY`: test the geometry (not supported: picks as BOUNDS).
    pub const GEOMETRY: i32 = 0x100;

    /// `new PickCanvas(canvas, root)`: a `width × height` canvas showing `view`, picking
    /// under `root` (BOUNDS mode, tolerance 2 pixels, Java's defaults).
    pub fn new(view: &View, width: u32, height: u32, root: &impl AsRef<Node>) -> PickCanvas {
        PickCanvas {
            view: view.clone(),
            size: (width.max(1), height.max(1)),
            root: root.as_ref().clone(),
            mode: Self::BOUNDS,
            tolerance: 2.0,
            pixel: (0.0, 0.0),
        }
    }

    /// `setMode(mode)`.
    pub fn set_mode(&mut self, mode: i32) {
        self.mode = mode;
    }

    /// `getMode()`.
    pub fn get_mode(&self) -> i32 {
        self.mode
    }

    /// `setTolerance(pixels)`: the cone's radius at the canvas, in pixels (≥ 0).
    pub fn set_tolerance(&mut self, pixels: f32) -> j3d_core::Result<()> {
        if !(pixels >= 0.0 && pixels.is_finite()) {
            return Err(j3d_core::J3dError::IllegalArgument(format!(
                "PickCanvas.setTolerance: {pixels} is not a finite number of pixels ≥ 0"
            )));
        }
        self.tolerance = pixels as f64;
        Ok(())
    }

    /// `setShapeLocation(x, y)`: the pixel to pick through (from the top left).
    pub fn set_shape_location(&mut self, x: i32, y: i32) {
        self.pixel = (x as f64, y as f64);
    }

    /// The pick ray in the virtual world: origin, unit direction, and the cone's spread
    /// (radius growth per unit of distance; constant radius for parallel projection).
    fn ray(&self) -> (DVec3, DVec3, f64, f64) {
        let vp = self
            .view
            .get_view_platform()
            .and_then(|p| p.get_local_to_vworld().ok())
            .unwrap_or_default();
        let (w, h) = (self.size.0 as f64, self.size.1 as f64);
        let f = self.view.frustum(self.size.0, self.size.1, vp.get_scale());
        let x = 2.0 * (self.pixel.0 + 0.5) / w - 1.0;
        let y = 1.0 - 2.0 * (self.pixel.1 + 0.5) / h;
        // The tolerance in eye units at distance 1 (perspective) or absolute (parallel).
        let per_pixel = 2.0 * f.half_width / w;
        let (origin, dir) = if f.parallel {
            (
                DVec3::new(x * f.half_width, y * f.half_height, 0.0),
                DVec3::NEG_Z,
            )
        } else {
            (
                DVec3::ZERO,
                DVec3::new(x * f.half_width, y * f.half_height, -1.0),
            )
        };
        let o = vp.transform_point(origin);
        let d = vp.transform_vector(dir);
        let len = d.length();
        let scale = vp.get_scale();
        // Radius per unit of virtual-world distance along the ray: the eye-space radius
        // per unit of `dir`, scaled to the virtual world, over the ray's length per unit.
        if f.parallel {
            (o, d / len, 0.0, self.tolerance * per_pixel * scale)
        } else {
            (o, d / len, self.tolerance * per_pixel * scale / len, 0.0)
        }
    }

    /// `pickClosest()`: the shape whose bounds the ray enters first, if any.
    pub fn pick_closest(&self) -> Option<PickResult> {
        self.pick_all().into_iter().next()
    }

    /// `pickAllSorted()`: every shape the ray meets, nearest first.
    pub fn pick_all(&self) -> Vec<PickResult> {
        let (origin, dir, spread, radius) = self.ray();
        let mut hits = Vec::new();
        // The root's own place in the virtual world (identity for a branch graph's root).
        let top = self.root.get_local_to_vworld().unwrap_or_default();
        walk(&self.root, &top, Children::Shown, &mut |v| {
            let NodeRef::Shape3D(shape) = v.node().as_ref_kind() else {
                return true;
            };
            let local = shape
                .geometries_unchecked()
                .iter()
                .map(|g| g.to_mesh().bounds())
                .reduce(|mut a, b| {
                    a.combine(&b);
                    a
                });
            if let Some(local) = local {
                let b = Bounds::from(local)
                    .transform(v.local_to_vworld)
                    .bounding_box();
                if let Some(t) = enter_box(origin, dir, spread, radius, b.lower, b.upper) {
                    hits.push(PickResult {
                        path: v.path.to_vec(),
                        shape: shape.clone(),
                        distance: t,
                    });
                }
            }
            false
        });
        hits.sort_by(|a, b| a.distance.total_cmp(&b.distance));
        hits
    }
}

/// Where a cone from `o` along unit `d` (radius `r0 + spread·t` at distance t) enters the
/// box, approximated by widening the box by the radius at the box's nearest distance.
fn enter_box(o: DVec3, d: DVec3, spread: f64, r0: f64, lo: DVec3, hi: DVec3) -> Option<f64> {
    let centre = (lo + hi) * 0.5;
    let near = ((centre - o).dot(d) - (hi - lo).length() * 0.5).max(0.0);
    let grow = DVec3::splat(r0 + spread * near);
    let (lo, hi) = (lo - grow, hi + grow);
    let (mut t0, mut t1) = (0.0f64, f64::INFINITY);
    for k in 0..3 {
        if d[k].abs() < 1e-12 {
            if o[k] < lo[k] || o[k] > hi[k] {
                return None;
            }
            continue;
        }
        let (a, b) = ((lo[k] - o[k]) / d[k], (hi[k] - o[k]) / d[k]);
        t0 = t0.max(a.min(b));
        t1 = t1.min(a.max(b));
        if t0 > t1 {
            return None;
        }
    }
    Some(t0)
}

/// `com.sun.j3d.utils.picking.behaviors.PickTranslateBehavior`: a right-button drag moves
/// the picked TransformGroup (one with ENABLE_PICK_REPORTING) in its parent's x-y plane,
/// 0.02 units per pixel (MouseTranslate's factors; jumps of 50 pixels or more are
/// ignored, as in Java).
#[derive(Clone, Debug)]
pub struct PickTranslateBehavior {
    canvas: PickCanvas,
    picked: Option<j3d_core::TransformGroup>,
    last: (i32, i32),
}

impl PickTranslateBehavior {
    /// Units per pixel of motion.
    pub const FACTOR: f64 = 0.02;

    /// `new PickTranslateBehavior(root, canvas, bounds)`: picks under `root` through a
    /// `width × height` canvas showing `view`.
    pub fn new(root: &impl AsRef<Node>, view: &View, width: u32, height: u32) -> Self {
        PickTranslateBehavior {
            canvas: PickCanvas::new(view, width, height, root),
            picked: None,
            last: (0, 0),
        }
    }

    /// The right button went down at (x, y): picks the TransformGroup to move. Returns
    /// whether one was picked.
    pub fn mouse_pressed(&mut self, x: i32, y: i32) -> bool {
        self.canvas.set_shape_location(x, y);
        self.picked = self
            .canvas
            .pick_closest()
            .and_then(|r| r.get_node(PickResult::TRANSFORM_GROUP))
            .and_then(|n| match n.as_ref_kind() {
                NodeRef::TransformGroup(tg) => Some(tg),
                _ => None,
            });
        self.last = (x, y);
        self.picked.is_some()
    }

    /// The mouse moved to (x, y) with the right button held: moves the picked group.
    pub fn mouse_dragged(&mut self, x: i32, y: i32) -> j3d_core::Result<()> {
        let (dx, dy) = (x - self.last.0, y - self.last.1);
        self.last = (x, y);
        let Some(tg) = &self.picked else {
            return Ok(());
        };
        if dx.abs() >= 50 || dy.abs() >= 50 {
            return Ok(());
        }
        let step = Transform3D::translation(DVec3::new(
            dx as f64 * Self::FACTOR,
            -dy as f64 * Self::FACTOR,
            0.0,
        ));
        let mut t = step;
        t.mul(&tg.get_transform()?);
        tg.set_transform(&t)
    }

    /// The button went up.
    pub fn mouse_released(&mut self) {
        self.picked = None;
    }
}
