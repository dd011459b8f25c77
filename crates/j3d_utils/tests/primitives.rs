//! Behaviour of the primitives that the Java 3D dumps do not cover: winding, inward normals,
//! texture coordinates, appearances, capabilities and bad input.

use glam::{Vec2, Vec3};
use j3d_core::{
    Appearance, GeometryArray, GroupNode, J3dError, Material, Result, Shape3D, TransformGroup,
};
use j3d_utils::geometry::{Box as J3dBox, BoxShape, ColorCube, Cone, Cylinder, Primitive, Sphere};
use proptest::prelude::*;
use std::f32::consts::PI;

const N: i32 = Primitive::GENERATE_NORMALS;
const TEX: i32 = Primitive::GENERATE_TEXTURE_COORDS;
const IN: i32 = Primitive::GENERATE_NORMALS_INWARD;
const Y_UP: i32 = Primitive::GENERATE_TEXTURE_COORDS_Y_UP;

fn parts(p: &Primitive) -> Vec<Shape3D> {
    (0..p.num_parts()).filter_map(|i| p.get_shape(i)).collect()
}

fn geometries(p: &Primitive) -> Vec<GeometryArray> {
    parts(p)
        .iter()
        .flat_map(Shape3D::geometries_unchecked)
        .collect()
}

/// For every non-degenerate triangle in GL order, the sign of the dot product between its
/// counter-clockwise face normal and the sum of its vertex normals (+1 when they agree).
fn winding_signs(p: &Primitive) -> Vec<f32> {
    let mut signs = Vec::new();
    for g in geometries(p) {
        let m = g.to_mesh();
        for t in &m.triangles {
            let [a, b, c] = t.map(|i| m.positions[i as usize]);
            let face = (b - a).cross(c - a);
            if face.length() < 1e-7 {
                continue;
            }
            let n: Vec3 = t.iter().map(|&i| m.normals[i as usize]).sum();
            signs.push(face.dot(n).signum());
        }
    }
    signs
}

fn all_positive(signs: &[f32]) -> bool {
    !signs.is_empty() && signs.iter().all(|&s| s > 0.0)
}

fn all_negative(signs: &[f32]) -> bool {
    !signs.is_empty() && signs.iter().all(|&s| s < 0.0)
}

#[test]
fn front_faces_follow_the_normals_outward_and_inward() -> Result<()> {
    for flags in [N, N | IN] {
        for div in [4, 10, 16, 31] {
            let s = Sphere::with_divisions(0.7, flags, div, None)?;
            assert!(
                all_positive(&winding_signs(s.primitive())),
                "sphere {div} flags {flags}"
            );
        }
        for (xd, yd) in [(15, 1), (7, 3), (3, 1)] {
            let c = Cylinder::with_divisions(0.3, 1.2, flags, xd, yd, None)?;
            assert!(
                all_positive(&winding_signs(c.primitive())),
                "cylinder {xd}x{yd} flags {flags}"
            );
            let k = Cone::with_divisions(0.3, 1.2, flags, xd, yd, None)?;
            assert!(
                all_positive(&winding_signs(k.primitive())),
                "cone {xd}x{yd} flags {flags}"
            );
        }
    }
    // Box is the exception: Java 3D flips only its normals for INWARD, not the winding.
    assert!(all_positive(&winding_signs(J3dBox::new()?.primitive())));
    let inward = J3dBox::with_flags(1.0, 2.0, 3.0, N | IN, None)?;
    assert!(all_negative(&winding_signs(inward.primitive())));
    Ok(())
}

#[test]
fn inward_normals_point_to_the_axis() -> Result<()> {
    let s = Sphere::with_divisions(2.0, N | IN, 12, None)?;
    for g in geometries(s.primitive()) {
        let raw = g.raw();
        for (p, n) in raw.coords.iter().zip(&raw.normals) {
            assert!((*n + *p / 2.0).length() < 1e-6, "sphere normal {n} at {p}");
        }
    }
    let c = Cylinder::with_flags(1.0, 2.0, N | IN, None)?;
    let body = c
        .get_shape(Cylinder::BODY)
        .map(|s| s.geometries_unchecked()[0].raw());
    let Some(body) = body else { panic!("no body") };
    for (p, n) in body.coords.iter().zip(&body.normals) {
        assert!(
            (*n + Vec3::new(p.x, 0.0, p.z)).length() < 1e-6,
            "cylinder normal {n} at {p}"
        );
    }
    let top = c
        .get_shape(Cylinder::TOP)
        .map(|s| s.geometries_unchecked()[0].raw());
    assert!(top.is_some_and(|t| t.normals.iter().all(|&n| n == Vec3::NEG_Y)));
    Ok(())
}

fn raw_of(p: &Primitive, part: usize, geometry: usize) -> j3d_core::RawGeometry {
    let Some(shape) = p.get_shape(part) else {
        panic!("no part {part}")
    };
    shape.geometries_unchecked()[geometry].raw()
}

fn close(a: f32, b: f32) -> bool {
    (a - b).abs() < 1e-5
}

#[test]
fn sphere_texture_coordinates() -> Result<()> {
    let r = 1.5;
    let s = Sphere::with_divisions(r, N | TEX, 12, None)?;
    let raw = raw_of(s.primitive(), Sphere::BODY, 0);
    for (p, t) in raw.coords.iter().zip(&raw.texcoords) {
        let theta = (p.y / r).clamp(-1.0, 1.0).acos();
        assert!(close(t.y, 1.0 - theta / PI), "t at {p}: {t}");
        if p.x.hypot(p.z) > 1e-4 {
            let delta = p.z.atan2(p.x);
            // s = 0.75 − δ/2π, with δ in [0, 2π] (so s in [−0.25, 0.75]; WRAP repeats it).
            let diff = t.x - (0.75 - delta / (2.0 * PI));
            assert!(close(diff - diff.round(), 0.0), "s at {p}: {t}");
        }
    }
    // Front point (0,0,r): s = 0.5, t = 0.5.
    let front = raw
        .coords
        .iter()
        .position(|p| (*p - Vec3::new(0.0, 0.0, r)).length() < 1e-5);
    let Some(front) = front else {
        panic!("no vertex at the front")
    };
    assert!(close(raw.texcoords[front].x, 0.5) && close(raw.texcoords[front].y, 0.5));
    // Y_UP flips t exactly; INWARD uses t = θ/π.
    let up = raw_of(
        Sphere::with_divisions(r, N | TEX | Y_UP, 12, None)?.primitive(),
        0,
        0,
    );
    assert!(
        raw.texcoords
            .iter()
            .zip(&up.texcoords)
            .all(|(a, b)| b.x == a.x && b.y == 1.0 - a.y)
    );
    let inward = raw_of(
        Sphere::with_divisions(r, N | TEX | IN, 12, None)?.primitive(),
        0,
        0,
    );
    for (p, t) in inward.coords.iter().zip(&inward.texcoords) {
        assert!(
            close(t.y, (p.y / r).clamp(-1.0, 1.0).acos() / PI),
            "inward t at {p}: {t}"
        );
    }
    // Without the flag there are none.
    assert!(
        raw_of(Sphere::new()?.primitive(), 0, 0)
            .texcoords
            .is_empty()
    );
    Ok(())
}

/// s around the axis as the reference describes it: 0 at −Z, 0.25 at −X, 0.5 at +Z, 0.75 at
/// +X (the seam vertex at −Z may read 0 or 1).
fn ring_s(p: Vec3) -> f32 {
    let a = p.z.atan2(p.x); // angle from +X toward +Z
    (1.0 - (a + PI / 2.0) / (2.0 * PI)).rem_euclid(1.0)
}

fn same_s(s: f32, p: Vec3) -> bool {
    let d = s - ring_s(p);
    close(d - d.round(), 0.0)
}

#[test]
fn cylinder_texture_coordinates() -> Result<()> {
    let (r, h) = (0.5, 3.0);
    let c = Cylinder::with_divisions(r, h, N | TEX, 12, 2, None)?;
    let body = raw_of(c.primitive(), Cylinder::BODY, 0);
    for (p, t) in body.coords.iter().zip(&body.texcoords) {
        assert!(same_s(t.x, *p), "body s at {p}: {t}");
        assert!(close(t.y, (p.y + h / 2.0) / h), "body t at {p}: {t}");
    }
    // Each row runs from s = 0 to s = 1 at −Z.
    assert!(close(body.texcoords[0].x, 0.0) && close(body.texcoords[25].x, 1.0));
    for (part, sign) in [(Cylinder::TOP, -1.0), (Cylinder::BOTTOM, 1.0)] {
        let disk = raw_of(c.primitive(), part, 0);
        assert_eq!(disk.texcoords[0], Vec2::splat(0.5));
        for (p, t) in disk.coords.iter().zip(&disk.texcoords) {
            assert!(
                close(t.x, 0.5 + p.x / (2.0 * r)) && close(t.y, 0.5 + sign * p.z / (2.0 * r)),
                "cap {part} at {p}: {t}"
            );
        }
    }
    let up = Cylinder::with_divisions(r, h, N | TEX | Y_UP, 12, 2, None)?;
    let up_body = raw_of(up.primitive(), Cylinder::BODY, 0);
    assert!(
        body.texcoords
            .iter()
            .zip(&up_body.texcoords)
            .all(|(a, b)| close(b.x, a.x) && close(b.y, 1.0 - a.y))
    );
    Ok(())
}

#[test]
fn cone_texture_coordinates() -> Result<()> {
    let (r, h) = (1.0, 2.0);
    let c = Cone::with_divisions(r, h, N | TEX, 10, 4, None)?;
    let fan = raw_of(c.primitive(), Cone::BODY, 0);
    assert_eq!(fan.coords[0], Vec3::new(0.0, 1.0, 0.0));
    assert_eq!(fan.texcoords[0], Vec2::new(0.5, 1.0));
    assert!(fan.texcoords[1..].iter().all(|t| close(t.y, 0.75)));
    assert!(
        fan.coords[1..]
            .iter()
            .zip(&fan.texcoords[1..])
            .all(|(p, t)| same_s(t.x, *p))
    );
    let strip = raw_of(c.primitive(), Cone::BODY, 1);
    for (p, t) in strip.coords.iter().zip(&strip.texcoords) {
        assert!(
            same_s(t.x, *p) && close(t.y, (p.y + 1.0) / 2.0),
            "body at {p}: {t}"
        );
        // The side is a straight cone: the radius shrinks linearly to the apex.
        assert!(
            close(p.x.hypot(p.z), r * (1.0 - p.y) / 2.0),
            "radius at {p}"
        );
    }
    let cap = raw_of(c.primitive(), Cone::CAP, 0);
    assert!(cap.normals.iter().all(|&n| n == Vec3::NEG_Y));
    assert!(cap.coords.iter().all(|p| p.y == -1.0));
    Ok(())
}

#[test]
fn box_texture_coordinates_cover_each_face() -> Result<()> {
    let b = BoxShape::with_flags(1.0, 2.0, 3.0, N | TEX, None)?;
    let up = J3dBox::with_flags(1.0, 2.0, 3.0, N | TEX | Y_UP, None)?;
    for face in 0..6 {
        let raw = raw_of(b.primitive(), face, 0);
        let mut seen: Vec<[f32; 2]> = raw.texcoords.iter().map(|t| t.to_array()).collect();
        seen.sort_by(|a, b| a.partial_cmp(b).unwrap_or(std::cmp::Ordering::Equal));
        assert_eq!(
            seen,
            vec![[0.0, 0.0], [0.0, 1.0], [1.0, 0.0], [1.0, 1.0]],
            "face {face}"
        );
        let flipped = raw_of(up.primitive(), face, 0);
        assert!(
            raw.texcoords
                .iter()
                .zip(&flipped.texcoords)
                .all(|(a, b)| b.x == a.x && b.y == 1.0 - a.y)
        );
    }
    // FRONT: s rises with +x, t with +y.
    let front = raw_of(b.primitive(), J3dBox::FRONT, 0);
    for (p, t) in front.coords.iter().zip(&front.texcoords) {
        assert_eq!((t.x, t.y), (f32::from(p.x > 0.0), f32::from(p.y > 0.0)));
    }
    Ok(())
}

#[test]
fn default_appearance_and_part_access() -> Result<()> {
    let c = Cylinder::new()?;
    let app = c.get_appearance_part(Cylinder::TOP)?;
    let Some(m) = app.as_ref().and_then(|a| a.values().material) else {
        panic!("no default material")
    };
    let v = m.values();
    assert_eq!(
        (v.ambient, v.emissive, v.diffuse, v.specular),
        (Vec3::splat(0.1), Vec3::ZERO, Vec3::splat(0.6), Vec3::ONE)
    );
    assert_eq!(v.shininess, 100.0);
    assert!(v.lighting_enable);
    // All parts share one appearance object.
    let body = c.get_appearance_part(Cylinder::BODY)?;
    assert!(body.zip(app).is_some_and(|(a, b)| a.ptr_eq(&b)));
    assert!(c.get_appearance_part(7)?.is_none());
    assert!(c.get_shape(3).is_none());

    let red = Appearance::new();
    red.set_material(Material::new())?;
    c.set_appearance_part(Cylinder::BOTTOM, &red)?;
    assert!(
        c.get_appearance_part(Cylinder::BOTTOM)?
            .is_some_and(|a| a.ptr_eq(&red))
    );
    assert!(matches!(
        c.set_appearance_part(3, &red),
        Err(J3dError::IllegalArgument(_))
    ));
    c.set_appearance(&red)?;
    assert!((0..3).all(|p| {
        c.get_appearance_part(p)
            .is_ok_and(|a| a.is_some_and(|a| a.ptr_eq(&red)))
    }));

    let given = Appearance::new();
    let s = Sphere::with_appearance(1.0, Some(given.clone()))?;
    assert!(
        s.primitive()
            .get_appearance()?
            .is_some_and(|a| a.ptr_eq(&given))
    );
    Ok(())
}

#[test]
fn primitives_are_groups_in_the_scene_graph() -> Result<()> {
    let tg = TransformGroup::new();
    let s = Sphere::new()?;
    let b = J3dBox::new()?;
    let c = Cone::new()?;
    let cube = ColorCube::new()?;
    tg.add_child(&s)?;
    tg.add_child(&b)?;
    tg.add_child(&c)?;
    tg.add_child(&cube)?;
    assert_eq!(tg.num_children()?, 4);
    let names: Vec<&str> = tg
        .get_all_children()?
        .iter()
        .map(|n| n.class_name())
        .collect();
    assert_eq!(names, ["Sphere", "Box", "Cone", "Shape3D"]);
    assert_eq!(b.num_children()?, 6);
    assert_eq!(
        s.get_parent().map(|p| p.class_name()),
        Some("TransformGroup")
    );
    Ok(())
}

#[test]
fn flags_set_capabilities() -> Result<()> {
    let plain = Sphere::new()?;
    let modify = Sphere::with_flags(
        1.0,
        N | Primitive::ENABLE_APPEARANCE_MODIFY | Primitive::ENABLE_GEOMETRY_PICKING,
        None,
    )?;
    let (Some(p), Some(m)) = (plain.get_shape(0), modify.get_shape(0)) else {
        panic!("no body")
    };
    assert!(!p.get_capability(Shape3D::ALLOW_APPEARANCE_WRITE));
    assert!(
        m.get_capability(Shape3D::ALLOW_APPEARANCE_WRITE)
            && m.get_capability(Shape3D::ALLOW_APPEARANCE_READ)
    );
    assert!(m.get_capability(Shape3D::ALLOW_GEOMETRY_READ));
    assert_eq!(
        modify.get_primitive_flags(),
        N | Primitive::ENABLE_APPEARANCE_MODIFY | Primitive::ENABLE_GEOMETRY_PICKING
    );
    // Without GENERATE_NORMALS the geometry has coordinates only.
    let bare = Cone::with_flags(1.0, 1.0, 0, None)?;
    assert!(
        geometries(bare.primitive())
            .iter()
            .all(|g| g.vertex_format() == GeometryArray::COORDINATES)
    );
    Ok(())
}

#[test]
fn counts_match_the_java_formulas() -> Result<()> {
    for (div, n) in [(4, 4u64), (5, 8), (12, 12), (31, 32), (68, 68)] {
        let s = Sphere::with_divisions(0.15, N, div, None)?;
        let nstep = n / 4;
        assert_eq!(
            s.get_num_vertices() as u64,
            8 * nstep * (nstep + 2),
            "divisions {div}"
        );
        assert_eq!(
            s.get_num_triangles() as u64,
            8 * nstep * nstep,
            "divisions {div}"
        );
        assert_eq!(s.get_divisions(), div);
    }
    let c = Cone::with_divisions(1.0, 1.0, N, 6, 3, None)?;
    // Fan 8 vertices (6 triangles) + one strip of 2 rows × 2 × 7 = 28 vertices (26) + cap 8 (6).
    assert_eq!((c.get_num_vertices(), c.get_num_triangles()), (44, 38));
    Ok(())
}

#[test]
fn huge_resolutions_are_refused() {
    // Over the vertex budget: refused before a vertex is computed.
    let refused = |r: Result<()>| matches!(r, Err(J3dError::ResourceLimit(_)));
    assert!(refused(
        Sphere::with_divisions(1.0, N, 1 << 20, None).map(drop)
    ));
    assert!(refused(
        Cylinder::with_divisions(1.0, 1.0, N, 1 << 30, 1 << 30, None).map(drop)
    ));
    assert!(refused(
        Cone::with_divisions(1.0, 1.0, N, i32::MAX, 2, None).map(drop)
    ));
    assert!(matches!(
        ColorCube::with_scale(-1.0),
        Err(J3dError::IllegalArgument(_))
    ));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn constructors_never_panic(
        r in prop::num::f32::ANY,
        h in prop::num::f32::ANY,
        div in -8i32..40,
        xd in -3i32..24,
        yd in -3i32..5,
        flags in 0i32..0x80,
    ) {
        let valid = |v: f32| v.is_finite() && v >= 0.0;
        prop_assert_eq!(Sphere::with_divisions(r, flags, div, None).is_ok(), valid(r));
        prop_assert_eq!(J3dBox::with_flags(r, h, 1.0, flags, None).is_ok(), valid(r) && valid(h));
        let quadric_ok = valid(r) && valid(h) && xd >= 1 && yd >= 1;
        prop_assert_eq!(Cylinder::with_divisions(r, h, flags, xd, yd, None).is_ok(), quadric_ok);
        prop_assert_eq!(Cone::with_divisions(r, h, flags, xd, yd, None).is_ok(), quadric_ok);
    }
}
