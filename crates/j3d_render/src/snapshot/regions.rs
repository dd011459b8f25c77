//! The nodes a region selects: the Background that is active for the viewer, and the Fog
//! that reaches a shape. Both choose, among the nodes whose region (bounds or bounding leaf)
//! meets what they apply to, the one whose region is closest (centre to centre, the first
//! of equals in graph order), as Java 3D does. For the Background, Java 3D's
//! `BoundingSphere.closestIntersection` on the activation sphere first prefers the regions
//! that lie wholly inside that sphere, and only then compares distances.

use super::camera::Camera;
use super::image_cache::ImageCache;
use super::light_reach::in_scope;
use crate::shading::{BackgroundImage, EyeFog};
use glam::Vec3;
use j3d_core::{
    Background, BoundingBox, BoundingLeaf, BoundingSphere, Bounds, FogValues, Point3d, Transform3D,
};
use std::sync::Arc;

/// A region in virtual-world coordinates: the bounding leaf's, which wins when there is
/// one, or the bounds carried by the node's local-to-vworld transform `m` (`None`: the node
/// has neither, and reaches nothing).
pub fn vworld_region(
    bounds: Option<&Bounds>,
    leaf: Option<&BoundingLeaf>,
    m: &Transform3D,
) -> Option<Bounds> {
    match leaf {
        Some(leaf) => leaf.vworld_region(),
        None => bounds.map(|b| b.transform(m)),
    }
}

/// The active Background of the viewer whose activation sphere is `activation`, among
/// `bgs` (each with its local-to-vworld transform): its colour and image.
pub fn active_background(
    bgs: &[(Background, Transform3D)],
    activation: &Bounds,
    images: &mut ImageCache,
) -> (Vec3, Option<Arc<BackgroundImage>>) {
    let sphere = match activation {
        Bounds::Sphere(s) => Some(*s),
        _ => None,
    };
    let centre = sphere.map_or(Point3d::ZERO, |s| s.center);
    // (lies inside the activation sphere, distance, the background)
    let mut best: Option<(bool, f64, &Background)> = None;
    for (bg, m) in bgs {
        let v = bg.values();
        let region = vworld_region(
            v.application_bounds.as_ref(),
            v.application_bounding_leaf.as_ref(),
            m,
        );
        let Some(region) = region else { continue };
        if !region.intersect(activation) {
            continue;
        }
        let d = (region.bounding_box().center() - centre).length();
        let d = if d.is_finite() { d } else { 0.0 };
        let inside = sphere.is_some_and(|s| lies_inside(&region, &s));
        let better = best.is_none_or(|(best_inside, best_d, _)| {
            (inside && !best_inside) || (inside == best_inside && d < best_d)
        });
        if better {
            best = Some((inside, d, bg));
        }
    }
    match best {
        None => (Vec3::ZERO, None),
        Some((_, _, bg)) => {
            let v = bg.values();
            (
                v.color,
                v.image
                    .as_ref()
                    .map(|i| images.background(i, v.image_scale_mode)),
            )
        }
    }
}

/// Whether `region` lies wholly inside `sphere`: a sphere whose far side is within the
/// radius, a box whose farthest corner is. A polytope is judged by its bounding box (inside
/// when the box is; Java 3D tests the polytope's vertices, which its box encloses).
fn lies_inside(region: &Bounds, sphere: &BoundingSphere) -> bool {
    let c = sphere.center;
    match region {
        Bounds::Sphere(s) => (s.center - c).length() + s.radius <= sphere.radius,
        Bounds::Box(b) => box_inside(b, sphere),
        Bounds::Polytope(_) => box_inside(&region.bounding_box(), sphere),
    }
}

/// Whether the box's farthest corner from the sphere's centre is within the radius.
fn box_inside(b: &BoundingBox, sphere: &BoundingSphere) -> bool {
    let c = sphere.center;
    let far = (c - b.lower).abs().max((c - b.upper).abs());
    far.length_squared() <= sphere.radius * sphere.radius
}

/// The fog that reaches a shape, in eye units: of the fogs whose regions meet its bounds
/// and whose scopes (if any) hold it,
/// the one whose region is closest (centre to centre; the first of equals, in graph order).
pub fn shape_fog(
    bounds: &BoundingBox,
    ancestors: &[usize],
    fogs: &[(FogValues, Transform3D, Option<Bounds>)],
    cam: &Camera,
) -> Option<EyeFog> {
    let shape = Bounds::from(*bounds);
    let centre = bounds.center();
    let distance = |r: &Bounds| {
        let d = (r.bounding_box().center() - centre).length();
        if d.is_finite() { d } else { 0.0 }
    };
    let (values, m, _) = fogs
        .iter()
        .filter_map(|f| {
            let r =
                f.2.as_ref()
                    .filter(|r| r.intersect(&shape) && in_scope(&f.0.scopes, ancestors))?;
            Some((distance(r), f))
        })
        .fold(None, |best: Option<(f64, _)>, (d, f)| match best {
            Some((bd, _)) if bd <= d => best,
            _ => Some((d, f)),
        })?
        .1;
    // Depths count in the fog node's own units: divide by its scale to the eye.
    let scale = Transform3D::from_matrix(cam.view.matrix() * m.matrix()).get_scale() as f32;
    Some(EyeFog {
        color: values.color,
        kind: values.kind,
        per_eye_unit: if scale > 0.0 { 1.0 / scale } else { 1.0 },
    })
}
