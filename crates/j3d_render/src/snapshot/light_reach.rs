//! Which lights reach a shape, and each light moved to eye coordinates.
//!
//! A light reaches a shape when it is on, its influencing region (bounds or bounding leaf,
//! in virtual-world coordinates) meets the shape's bounds, and, if it has scopes, the shape
//! lies below one of the scoped groups (JAVA3D-REFERENCE.md §2).

use super::camera::Camera;
use crate::shading::{EyeLight, EyeLightKind, SpotCone};
use glam::Vec3;
use j3d_core::lights::{LightKind, LightValues};
use j3d_core::{Bounds, Transform3D, WeakNode};
use std::f32::consts::PI;

/// A light as the snapshot found it.
#[derive(Clone, Debug)]
pub struct LightSnapshot {
    /// The light's values.
    pub values: LightValues,
    /// Its local-to-vworld transform.
    pub local_to_vworld: Transform3D,
    /// Its influencing region in virtual-world coordinates (`None` reaches nothing).
    pub vworld_region: Option<Bounds>,
    /// The light node's object id (`Node::object_id`), to find it in the graph.
    pub node_id: usize,
}

/// Whether a light reaches a shape, and if not, why.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LightReach {
    /// It lights the shape.
    Reaches,
    /// The light is switched off (`setEnable(false)`).
    Disabled,
    /// Its influencing region does not meet the shape's bounds (or it has none).
    OutsideBounds,
    /// It has scopes and the shape is under none of them.
    OutOfScope,
}

impl LightReach {
    /// Whether a light that is on, with its region and scopes, reaches a shape with bounds
    /// `shape_bounds` below the groups `ancestors` (object ids).
    pub fn of(light: &LightSnapshot, shape_bounds: &Bounds, ancestors: &[usize]) -> LightReach {
        let v = &light.values;
        if !v.enable {
            LightReach::Disabled
        } else if !light
            .vworld_region
            .as_ref()
            .is_some_and(|r| r.intersect(shape_bounds))
        {
            LightReach::OutsideBounds
        } else if !in_scope(&v.scopes, ancestors) {
            LightReach::OutOfScope
        } else {
            LightReach::Reaches
        }
    }
}

/// Whether a shape below the groups `ancestors` (object ids) is in the scope of a light or
/// fog with these scoped groups (no scopes: every shape is; a scoped group that no longer
/// exists holds no shape).
pub fn in_scope(scopes: &[WeakNode], ancestors: &[usize]) -> bool {
    scopes.is_empty()
        || scopes
            .iter()
            .filter_map(WeakNode::upgrade)
            .any(|g| ancestors.contains(&g.object_id()))
}

/// A light in eye coordinates (`None` for an ambient light).
pub fn eye_light(l: &LightSnapshot, cam: &Camera) -> Option<EyeLight> {
    let to_eye = cam.view.matrix() * l.local_to_vworld.matrix();
    let point = |p: Vec3| to_eye.transform_point3(p.as_dvec3()).as_vec3();
    let dir = |d: Vec3| {
        to_eye
            .transform_vector3(d.as_dvec3())
            .as_vec3()
            .normalize_or_zero()
    };
    // Distances count in the light's own units: kl and kq are divided by its scale to the eye.
    let s = Transform3D::from_matrix(to_eye).get_scale() as f32;
    let atten = |a: Vec3| Vec3::new(a.x, a.y / s, a.z / (s * s));
    let kind = match l.values.kind {
        LightKind::Ambient => return None,
        LightKind::Directional { direction } => EyeLightKind::Directional {
            to_light: -dir(direction),
        },
        LightKind::Point {
            position,
            attenuation,
        } => EyeLightKind::Positional {
            position: point(position),
            attenuation: atten(attenuation),
            spot: None,
        },
        LightKind::Spot {
            position,
            attenuation,
            direction,
            spread_angle,
            concentration,
        } => EyeLightKind::Positional {
            position: point(position),
            attenuation: atten(attenuation),
            spot: (spread_angle < PI).then(|| SpotCone {
                direction: dir(direction),
                cos_cutoff: spread_angle.cos(),
                exponent: concentration,
            }),
        },
    };
    Some(EyeLight {
        color: l.values.color,
        kind,
    })
}
