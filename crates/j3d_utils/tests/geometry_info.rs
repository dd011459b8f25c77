//! GeometryInfo and NormalGenerator without the Java 3D oracle: facet and smooth normals,
//! merging of equal positions, conversion back to quads, fans and strips, and bad input.

use glam::{Vec2, Vec3, Vec4};
use j3d_core::{GeometryArray, GeometryKind, J3dError, Result};
use j3d_utils::geometry::{GeometryInfo, NormalGenerator};
use std::f64::consts::PI;

fn close(a: Vec3, b: Vec3) -> bool {
    (a - b).length() < 1e-6
}

const TETRA: [Vec3; 4] = [
    Vec3::new(0.5, 0.0, 0.0),
    Vec3::new(-0.5, 0.0, 0.0),
    Vec3::new(0.0, 0.0, -0.6),
    Vec3::new(0.0, 0.7, 0.0),
];
const TETRA_INDICES: [i32; 12] = [0, 3, 1, 0, 2, 3, 0, 1, 2, 1, 3, 2];

fn facet(a: Vec3, b: Vec3, c: Vec3) -> Vec3 {
    (c - b).cross(a - b).normalize()
}

fn tetra_info() -> Result<GeometryInfo> {
    let mut gi = GeometryInfo::new(GeometryInfo::TRIANGLE_ARRAY)?;
    gi.set_coordinates(&TETRA);
    gi.set_coordinate_indices(&TETRA_INDICES)?;
    Ok(gi)
}

/// The triangles a geometry array draws, as position triples in GL order.
fn triangles(g: &GeometryArray) -> Vec<[Vec3; 3]> {
    let m = g.to_mesh();
    m.triangles
        .iter()
        .map(|t| t.map(|i| m.positions[i as usize]))
        .collect()
}

#[test]
fn tetrahedron_facet_and_smooth_normals() -> Result<()> {
    let facets: Vec<Vec3> = TETRA_INDICES
        .chunks(3)
        .map(|t| {
            facet(
                TETRA[t[0] as usize],
                TETRA[t[1] as usize],
                TETRA[t[2] as usize],
            )
        })
        .collect();
    assert!(close(facets[0], Vec3::Z) && close(facets[2], Vec3::NEG_Y));

    let mut gi = tetra_info()?;
    NormalGenerator::new().generate_normals(&mut gi)?;
    let g = gi.get_geometry_array()?;
    assert_eq!((g.kind(), g.vertex_count()), (GeometryKind::Triangles, 12));
    let raw = g.raw();
    for (k, n) in raw.normals.iter().enumerate() {
        assert!(
            close(*n, facets[k / 3]),
            "corner {k}: {n} is not the facet normal"
        );
    }
    // The vertices come in index order.
    assert!(
        raw.coords
            .iter()
            .zip(TETRA_INDICES)
            .all(|(p, i)| *p == TETRA[i as usize])
    );

    let mut gi = tetra_info()?;
    let mut ng = NormalGenerator::new();
    ng.set_crease_angle(PI);
    ng.generate_normals(&mut gi)?;
    assert_eq!(
        gi.get_normals().map(<[Vec3]>::len),
        Some(4),
        "one normal per position"
    );
    let raw = gi.get_geometry_array()?.raw();
    for (k, n) in raw.normals.iter().enumerate() {
        let v = TETRA_INDICES[k] as usize;
        let sum: Vec3 = (0..4)
            .filter(|&f| TETRA_INDICES[f * 3..f * 3 + 3].contains(&(v as i32)))
            .map(|f| facets[f])
            .sum();
        assert!(close(*n, sum.normalize()), "corner {k}: {n}");
    }
    Ok(())
}

#[test]
fn crease_zero_gives_facet_normals_per_triangle() -> Result<()> {
    let mut gi = tetra_info()?;
    NormalGenerator::with_crease_angle(0.0).generate_normals(&mut gi)?;
    assert_eq!(
        gi.get_normal_indices(),
        Some(&[0, 0, 0, 1, 1, 1, 2, 2, 2, 3, 3, 3][..])
    );
    Ok(())
}

/// Two triangles of a unit square in z = 0 and a third one folded up along its right edge,
/// not indexed: equal positions must be merged to find the neighbours.
fn folded_square() -> Vec<Vec3> {
    let (a, b, c, d) = (Vec3::ZERO, Vec3::X, Vec3::new(1.0, 1.0, 0.0), Vec3::Y);
    let up = Vec3::new(1.0, 0.5, 1.0);
    vec![a, b, c, a, c, d, b, up, c]
}

#[test]
fn equal_positions_are_merged_and_equal_facets_count_once() -> Result<()> {
    let mut gi = GeometryInfo::new(GeometryInfo::TRIANGLE_ARRAY)?;
    gi.set_coordinates(&folded_square());
    let mut ng = NormalGenerator::new();
    ng.set_crease_angle(PI);
    ng.generate_normals(&mut gi)?;
    let raw = gi.get_geometry_array()?.raw();
    let fold = facet(Vec3::X, Vec3::new(1.0, 0.5, 1.0), Vec3::new(1.0, 1.0, 0.0));
    // Corner c (index 2) touches both flat triangles and the fold: the two equal flat
    // normals count once.
    assert!(
        close(raw.normals[2], (Vec3::Z + fold).normalize()),
        "{}",
        raw.normals[2]
    );
    // Corner a touches only the flat triangles.
    assert!(close(raw.normals[0], Vec3::Z) && close(raw.normals[3], Vec3::Z));

    // With the default crease (44°) the 90° fold is a crease: flat normals everywhere.
    let mut gi = GeometryInfo::new(GeometryInfo::TRIANGLE_ARRAY)?;
    gi.set_coordinates(&folded_square());
    NormalGenerator::new().generate_normals(&mut gi)?;
    let raw = gi.get_geometry_array()?.raw();
    assert!(raw.normals[..6].iter().all(|&n| close(n, Vec3::Z)));
    assert!(raw.normals[6..].iter().all(|&n| close(n, fold)));
    Ok(())
}

/// The 6 faces of the cube [−1, 1]³ as quads, counter-clockwise from outside.
fn cube_quads() -> Vec<Vec3> {
    let mut v = Vec::new();
    for axis in 0..3 {
        for sign in [1.0f32, -1.0] {
            let n = Vec3::from_array(std::array::from_fn(|i| if i == axis { sign } else { 0.0 }));
            let u = Vec3::from_array(std::array::from_fn(|i| {
                if i == (axis + 1) % 3 { 1.0 } else { 0.0 }
            }));
            let w = n.cross(u);
            v.extend([n - u - w, n + u - w, n + u + w, n - u + w]);
        }
    }
    v
}

#[test]
fn quads_come_back_as_quads_with_flat_normals() -> Result<()> {
    let quads = cube_quads();
    let mut gi = GeometryInfo::new(GeometryInfo::QUAD_ARRAY)?;
    gi.set_coordinates(&quads);
    NormalGenerator::new().generate_normals(&mut gi)?;
    assert_eq!(gi.get_primitive(), GeometryInfo::TRIANGLE_ARRAY);
    let g = gi.get_geometry_array()?;
    assert_eq!(g.kind(), GeometryKind::Quads);
    let raw = g.raw();
    assert_eq!(raw.coords, quads);
    for (k, n) in raw.normals.iter().enumerate() {
        let q = &quads[k / 4 * 4..k / 4 * 4 + 4];
        let expected = (q[0] + q[1] + q[2] + q[3]).normalize();
        assert!(close(*n, expected), "vertex {k}: {n}");
    }
    // Fully smooth: every corner normal points along its corner.
    let mut gi = GeometryInfo::new(GeometryInfo::QUAD_ARRAY)?;
    gi.set_coordinates(&quads);
    NormalGenerator::with_crease_angle(PI).generate_normals(&mut gi)?;
    let raw = gi.get_geometry_array()?.raw();
    assert!(
        raw.coords
            .iter()
            .zip(&raw.normals)
            .all(|(p, n)| close(*n, p.normalize()))
    );
    Ok(())
}

/// A strip of 4 triangles: a flat square (z = 0) then a square folded up by 90°.
fn folded_strip() -> Vec<Vec3> {
    vec![
        Vec3::new(0.0, 1.0, 0.0),
        Vec3::new(0.0, 0.0, 0.0),
        Vec3::new(1.0, 1.0, 0.0),
        Vec3::new(1.0, 0.0, 0.0),
        Vec3::new(1.0, 1.0, 1.0),
        Vec3::new(1.0, 0.0, 1.0),
    ]
}

#[test]
fn strips_are_cut_at_creases_and_keep_their_triangles() -> Result<()> {
    let pts = folded_strip();
    let mut input = GeometryInfo::new(GeometryInfo::TRIANGLE_STRIP_ARRAY)?;
    input.set_coordinates(&pts);
    input.set_strip_counts(&[6])?;
    let before = triangles(&input.clone().get_geometry_array()?);

    let mut gi = input.clone();
    NormalGenerator::new().generate_normals(&mut gi)?;
    let g = gi.get_geometry_array()?;
    let GeometryKind::TriangleStrips(counts) = g.kind() else {
        panic!("not a strip array: {:?}", g.kind())
    };
    assert_eq!(
        counts,
        vec![4, 4],
        "the 90° fold cuts the strip between triangles 1 and 2"
    );
    assert_eq!(
        triangles(&g),
        before,
        "the same triangles in the same order and winding"
    );
    let m = g.to_mesh();
    for (t, n) in triangles(&g).iter().zip(m.triangles.iter()) {
        let face = (t[1] - t[0]).cross(t[2] - t[0]).normalize();
        assert!(
            n.iter().all(|&i| close(m.normals[i as usize], face)),
            "flat normals across the crease"
        );
    }

    let mut smooth = input;
    NormalGenerator::with_crease_angle(PI).generate_normals(&mut smooth)?;
    assert_eq!(
        smooth.get_geometry_array()?.kind(),
        GeometryKind::TriangleStrips(vec![6])
    );
    Ok(())
}

#[test]
fn fans_and_polygons() -> Result<()> {
    let ring: Vec<Vec3> = (0..6)
        .map(|i| {
            let a = i as f32 * std::f32::consts::TAU / 6.0;
            Vec3::new(a.cos(), a.sin(), 0.0)
        })
        .collect();
    let mut fan = GeometryInfo::new(GeometryInfo::TRIANGLE_FAN_ARRAY)?;
    fan.set_coordinates(&ring);
    fan.set_strip_counts(&[6])?;
    NormalGenerator::new().generate_normals(&mut fan)?;
    let g = fan.clone().get_geometry_array()?;
    assert_eq!(g.kind(), GeometryKind::TriangleFans(vec![6]));
    assert!(g.raw().normals.iter().all(|&n| close(n, Vec3::Z)));
    // Indexed output: fans become indexed triangles.
    let ig = fan.get_indexed_geometry_array()?;
    assert_eq!(ig.kind(), GeometryKind::IndexedTriangles);
    assert_eq!(triangles(&ig), triangles(&g));

    let mut poly = GeometryInfo::new(GeometryInfo::POLYGON_ARRAY)?;
    poly.set_coordinates(&ring);
    poly.set_strip_counts(&[6])?;
    let g = poly.get_geometry_array()?;
    assert_eq!((g.kind(), g.vertex_count()), (GeometryKind::Triangles, 12));
    assert_eq!(poly.get_primitive(), GeometryInfo::TRIANGLE_ARRAY);
    Ok(())
}

#[test]
fn indexed_output_shares_the_data() -> Result<()> {
    let mut gi = tetra_info()?;
    let mut ng = NormalGenerator::new();
    ng.set_crease_angle(PI);
    ng.generate_normals(&mut gi)?;
    let ig = gi.clone().get_indexed_geometry_array()?;
    assert_eq!(
        (ig.kind(), ig.vertex_count()),
        (GeometryKind::IndexedTriangles, 4)
    );
    let g = gi.get_geometry_array()?;
    assert_eq!(triangles(&ig), triangles(&g));
    let (im, m) = (ig.to_mesh(), g.to_mesh());
    for (ti, t) in im.triangles.iter().zip(&m.triangles) {
        for (a, b) in ti.iter().zip(t) {
            assert!(close(im.normals[*a as usize], m.normals[*b as usize]));
        }
    }
    Ok(())
}

#[test]
fn colours_and_texture_coordinates_pass_through() -> Result<()> {
    let mut gi = GeometryInfo::new(GeometryInfo::TRIANGLE_ARRAY)?;
    gi.set_coordinates(&TETRA[..3]);
    gi.set_colors(&[Vec4::new(1.0, 0.0, 0.0, 0.5); 3]);
    gi.set_texture_coordinates(&[Vec2::ZERO, Vec2::X, Vec2::Y]);
    NormalGenerator::new().generate_normals(&mut gi)?;
    let g = gi.get_geometry_array()?;
    let format = GeometryArray::COORDINATES
        | GeometryArray::COLOR_4
        | GeometryArray::NORMALS
        | GeometryArray::TEXTURE_COORDINATE_2;
    assert_eq!(g.vertex_format(), format);
    let raw = g.raw();
    assert_eq!(raw.texcoords, vec![Vec2::ZERO, Vec2::X, Vec2::Y]);
    assert!(
        raw.colors
            .iter()
            .all(|&c| c == Vec4::new(1.0, 0.0, 0.0, 0.5))
    );

    let mut gi = GeometryInfo::new(GeometryInfo::TRIANGLE_ARRAY)?;
    gi.set_coordinates(&TETRA[..3]);
    gi.set_colors3(&[Vec3::ONE; 3]);
    assert_eq!(
        gi.get_geometry_array()?.vertex_format(),
        GeometryArray::COORDINATES | GeometryArray::COLOR_3
    );
    Ok(())
}

#[test]
fn indexify_compact_reverse_unindexify() -> Result<()> {
    let mut gi = GeometryInfo::new(GeometryInfo::TRIANGLE_ARRAY)?;
    // −0 and +0 are the same position.
    gi.set_coordinates(&[
        Vec3::ZERO,
        Vec3::X,
        Vec3::Y,
        Vec3::new(-0.0, 0.0, 0.0),
        Vec3::Y,
        Vec3::NEG_X,
    ]);
    gi.indexify()?;
    assert_eq!(gi.get_coordinate_indices(), Some(&[0, 1, 2, 0, 2, 5][..]));
    gi.compact()?;
    assert_eq!(gi.get_coordinates().map(<[Vec3]>::len), Some(4));
    assert_eq!(gi.get_coordinate_indices(), Some(&[0, 1, 2, 0, 2, 3][..]));
    gi.reverse()?;
    assert_eq!(gi.get_coordinate_indices(), Some(&[3, 2, 0, 2, 1, 0][..]));
    gi.unindexify()?;
    assert_eq!(gi.get_coordinate_indices(), None);
    assert_eq!(
        gi.get_coordinates(),
        Some(
            &[
                Vec3::NEG_X,
                Vec3::Y,
                Vec3::ZERO,
                Vec3::Y,
                Vec3::X,
                Vec3::ZERO
            ][..]
        )
    );
    Ok(())
}

#[test]
fn inconsistent_data_is_refused() -> Result<()> {
    let illegal = |r: Result<GeometryArray>| matches!(r, Err(J3dError::IllegalArgument(_)));
    assert!(GeometryInfo::new(0).is_err() && GeometryInfo::new(6).is_err());

    let mut none = GeometryInfo::new(GeometryInfo::TRIANGLE_ARRAY)?;
    assert!(illegal(none.get_geometry_array()));
    assert!(NormalGenerator::new().generate_normals(&mut none).is_err());

    let mut odd = GeometryInfo::new(GeometryInfo::TRIANGLE_ARRAY)?;
    odd.set_coordinates(&TETRA);
    assert!(
        illegal(odd.get_geometry_array()),
        "4 vertices are not triangles"
    );

    let mut gi = tetra_info()?;
    gi.set_normals(&[Vec3::Z]);
    assert!(
        illegal(gi.get_geometry_array()),
        "normals without normal indices"
    );
    gi.set_normal_indices(&[0; 9])?;
    assert!(
        illegal(gi.get_geometry_array()),
        "index lists of different lengths"
    );
    gi.set_normal_indices(&[1; 12])?;
    assert!(matches!(
        gi.get_geometry_array(),
        Err(J3dError::IndexOutOfBounds(_))
    ));

    let mut gi = GeometryInfo::new(GeometryInfo::TRIANGLE_STRIP_ARRAY)?;
    gi.set_coordinates(&folded_strip());
    assert!(illegal(gi.get_geometry_array()), "no strip counts");
    gi.set_strip_counts(&[4])?;
    assert!(
        illegal(gi.get_geometry_array()),
        "strip counts do not add up"
    );
    gi.set_strip_counts(&[2, 4])?;
    assert!(illegal(gi.get_geometry_array()), "a strip of 2");
    assert!(gi.set_strip_counts(&[-1]).is_err());
    assert!(gi.set_coordinate_indices(&[0, -2, 1]).is_err());
    Ok(())
}

#[test]
fn a_concave_polygon_array_is_triangulated_inside_its_outline() {
    use j3d_core::Point3f;
    use j3d_utils::geometry::GeometryInfo;
    let mut gi = GeometryInfo::new(GeometryInfo::POLYGON_ARRAY).unwrap();
    gi.set_coordinates(&[
        Point3f::new(0.0, 0.0, 0.0),
        Point3f::new(2.0, 0.0, 0.0),
        Point3f::new(2.0, 1.0, 0.0),
        Point3f::new(1.0, 1.0, 0.0),
        Point3f::new(1.0, 2.0, 0.0),
        Point3f::new(0.0, 2.0, 0.0),
    ]);
    gi.set_strip_counts(&[6]).unwrap();
    let mesh = gi.get_geometry_array().unwrap().to_mesh();
    assert_eq!(mesh.triangles.len(), 4);
    let area: f32 = mesh
        .triangles
        .iter()
        .map(|t| {
            let p = t.map(|i| mesh.positions[i as usize]);
            (p[1] - p[0]).cross(p[2] - p[0]).z * 0.5
        })
        .sum();
    assert!((area - 3.0).abs() < 1e-5, "{area}");
}

/// Two polygons: a square ring (outline and a square hole, set by the contour counts) and a
/// plain triangle. The ring's triangles cover its area, 16 − 4 = 12, and leave the hole open;
/// NormalGenerator gives every vertex the polygon's normal +z.
#[test]
fn contour_counts_cut_holes_in_polygons() {
    use j3d_core::Point3f;
    use j3d_utils::geometry::{GeometryInfo, NormalGenerator};
    let square =
        |h: f32, z: f32| [(-h, -h), (h, -h), (h, h), (-h, h)].map(|(x, y)| Point3f::new(x, y, z));
    let mut hole = square(1.0, 0.0);
    hole.reverse();
    let mut coords: Vec<Point3f> = square(2.0, 0.0).into_iter().chain(hole).collect();
    coords.extend([
        Point3f::new(3.0, 0.0, 0.0),
        Point3f::new(4.0, 0.0, 0.0),
        Point3f::new(3.0, 1.0, 0.0),
    ]);
    let mut gi = GeometryInfo::new(GeometryInfo::POLYGON_ARRAY).unwrap();
    gi.set_coordinates(&coords);
    gi.set_strip_counts(&[4, 4, 3]).unwrap();
    gi.set_contour_counts(&[2, 1]).unwrap();
    assert_eq!(gi.get_contour_counts(), Some(&[2, 1][..]));
    NormalGenerator::new().generate_normals(&mut gi).unwrap();
    let mesh = gi.get_geometry_array().unwrap().to_mesh();
    let area = |t: &[u32; 3]| {
        let p = t.map(|i| mesh.positions[i as usize]);
        (p[1] - p[0]).cross(p[2] - p[0]).z * 0.5
    };
    let (ring, triangle): (Vec<_>, Vec<_>) = mesh
        .triangles
        .iter()
        .copied()
        .partition(|t| t.iter().all(|&i| mesh.positions[i as usize].x <= 2.0));
    assert_eq!(triangle.len(), 1);
    assert!((triangle.iter().map(&area).sum::<f32>() - 0.5).abs() < 1e-6);
    assert!(
        (ring.iter().map(&area).sum::<f32>() - 12.0).abs() < 1e-5,
        "{ring:?}"
    );
    assert!(
        ring.iter().all(|t| area(t) > 0.0),
        "every triangle keeps the outline's winding"
    );
    let covers_centre = |t: &[u32; 3]| {
        let [a, b, c] = t.map(|i| mesh.positions[i as usize]);
        let s = |p: Point3f, q: Point3f| (q - p).cross(-p).z;
        s(a, b) > 0.0 && s(b, c) > 0.0 && s(c, a) > 0.0
    };
    assert!(!ring.iter().any(covers_centre), "the hole stays open");
    assert!(
        mesh.normals
            .iter()
            .all(|n| (*n - glam::Vec3::Z).length() < 1e-6)
    );
}

#[test]
fn contour_counts_are_checked() {
    use j3d_core::Point3f;
    use j3d_utils::geometry::GeometryInfo;
    let mut gi = GeometryInfo::new(GeometryInfo::POLYGON_ARRAY).unwrap();
    assert!(
        gi.set_contour_counts(&[0]).is_err(),
        "a polygon needs its outline"
    );
    assert!(gi.set_contour_counts(&[-1]).is_err());
    gi.set_coordinates(&[Point3f::ZERO, Point3f::X, Point3f::Y]);
    gi.set_strip_counts(&[3]).unwrap();
    gi.set_contour_counts(&[2]).unwrap();
    let e = gi.get_geometry_array().err().unwrap().to_string();
    assert!(
        e.contains("contour counts add up to 2 but there are 1 strips"),
        "{e}"
    );
    let mut fans = GeometryInfo::new(GeometryInfo::TRIANGLE_FAN_ARRAY).unwrap();
    fans.set_coordinates(&[Point3f::ZERO, Point3f::X, Point3f::Y]);
    fans.set_strip_counts(&[3]).unwrap();
    fans.set_contour_counts(&[1]).unwrap();
    let e = fans.get_geometry_array().err().unwrap().to_string();
    assert!(e.contains("POLYGON_ARRAY only"), "{e}");
}
