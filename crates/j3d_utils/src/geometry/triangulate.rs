//! Triangulating polygons, with holes, for GeometryInfo's POLYGON_ARRAY and the faces of
//! OBJ files: the corners are projected onto the plane the polygon faces most, and the
//! `earcut` crate (a port of Mapbox's earcut) cuts the outline, with its holes, into
//! triangles. Concave outlines come out right, and every triangle keeps the outline's
//! winding, so the front face stays in front.

use j3d_core::Point3f;

/// The triangles of a polygon: `contours[0]` is its outline and the other contours are holes
/// in it, each a ring of corners in order (roughly coplanar with the outline, either
/// winding). The triangles index the corners of all contours counted one after the other
/// (the first hole's first corner comes right after the outline's last), and each is wound
/// like the outline. A polygon with no area (all corners on a line, or not finite) is fanned
/// from its first corner, holes ignored; a hole with a corner that is not finite is left
/// out. (A self-intersecting outline may come out partly covered: earcut keeps what it can
/// cut.)
pub fn triangulate(contours: &[&[Point3f]]) -> Vec<[usize; 3]> {
    let Some(outline) = contours.first() else {
        return Vec::new();
    };
    let n = outline.len();
    if n < 3 {
        return Vec::new();
    }
    let fan = || (1..n - 1).map(|k| [0, k, k + 1]).collect::<Vec<_>>();
    let normal = newell_normal(outline);
    if normal.length_squared() == 0.0 || !normal.is_finite() {
        return fan();
    }
    if n == 3 && contours.len() == 1 {
        return vec![[0, 1, 2]];
    }
    // Project onto the plane most facing the normal, turned so that the outline runs
    // counter-clockwise there.
    let axis = normal.abs().max_position();
    let (a, b) = match axis {
        0 => (1, 2),
        1 => (2, 0),
        _ => (0, 1),
    };
    let sign = normal[axis].signum() as f64;
    let project = |p: &Point3f| [p[a] as f64, p[b] as f64 * sign];
    // The outline, then the holes whose corners are all finite (a hole with a NaN corner
    // is left out: there is no telling where it is). `index` maps back to the corners as
    // counted in `contours`.
    let mut flat: Vec<[f64; 2]> = outline.iter().map(project).collect();
    let mut index: Vec<usize> = (0..n).collect();
    let mut holes = Vec::with_capacity(contours.len() - 1);
    let mut start = n;
    for hole in &contours[1..] {
        if hole.iter().all(|p| p.is_finite()) {
            holes.push(flat.len());
            flat.extend(hole.iter().map(project));
            index.extend(start..start + hole.len());
        }
        start += hole.len();
    }
    let mut indices: Vec<usize> = Vec::new();
    earcut::Earcut::new().earcut_slice(&flat, &holes, &mut indices);
    if indices.is_empty() {
        return fan();
    }
    let ccw = |t: &[usize]| {
        let (o, p, q) = (flat[t[0]], flat[t[1]], flat[t[2]]);
        (p[0] - o[0]) * (q[1] - o[1]) - (p[1] - o[1]) * (q[0] - o[0]) >= 0.0
    };
    indices
        .chunks_exact(3)
        .map(|t| {
            if ccw(t) {
                [t[0], t[1], t[2]]
            } else {
                [t[0], t[2], t[1]]
            }
        })
        .map(|t| t.map(|k| index[k]))
        .collect()
}

/// The polygon's normal by Newell's method (its length is twice the area).
fn newell_normal(p: &[Point3f]) -> glam::Vec3 {
    let mut n = glam::Vec3::ZERO;
    for (i, a) in p.iter().enumerate() {
        let b = p[(i + 1) % p.len()];
        n += glam::Vec3::new(
            (a.y - b.y) * (a.z + b.z),
            (a.z - b.z) * (a.x + b.x),
            (a.x - b.x) * (a.y + b.y),
        );
    }
    n
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The signed area along z of the triangles (positive when counter-clockwise).
    fn area(p: &[Point3f], tris: &[[usize; 3]]) -> f32 {
        tris.iter()
            .map(|t| (p[t[1]] - p[t[0]]).cross(p[t[2]] - p[t[0]]).z * 0.5)
            .sum()
    }

    fn square(half: f32, clockwise: bool) -> Vec<Point3f> {
        let mut s = vec![
            Point3f::new(-half, -half, 0.0),
            Point3f::new(half, -half, 0.0),
            Point3f::new(half, half, 0.0),
            Point3f::new(-half, half, 0.0),
        ];
        if clockwise {
            s.reverse();
        }
        s
    }

    #[test]
    fn a_convex_polygon_is_cut_into_n_minus_2_triangles() {
        let hexagon: Vec<Point3f> = (0..6)
            .map(|k| {
                let a = k as f32 * std::f32::consts::TAU / 6.0;
                Point3f::new(a.cos(), a.sin(), 0.0)
            })
            .collect();
        let tris = triangulate(&[&hexagon]);
        assert_eq!(tris.len(), 4);
        let exact = 1.5 * 3f32.sqrt();
        assert!((area(&hexagon, &tris) - exact).abs() < 1e-5, "{tris:?}");
    }

    #[test]
    fn a_concave_polygon_is_covered_exactly_once() {
        // An L: the fan from vertex 0 would cover the notch (wrong area, overlapping
        // triangles); every triangle here stays inside, with the polygon's winding.
        let l = [
            Point3f::new(0.0, 0.0, 0.0),
            Point3f::new(2.0, 0.0, 0.0),
            Point3f::new(2.0, 1.0, 0.0),
            Point3f::new(1.0, 1.0, 0.0),
            Point3f::new(1.0, 2.0, 0.0),
            Point3f::new(0.0, 2.0, 0.0),
        ];
        let tris = triangulate(&[&l]);
        assert_eq!(tris.len(), 4);
        assert!((area(&l, &tris) - 3.0).abs() < 1e-6, "{tris:?}");
        for t in &tris {
            let z = (l[t[1]] - l[t[0]]).cross(l[t[2]] - l[t[0]]).z;
            assert!(z > 0.0, "{t:?} keeps the counter-clockwise winding");
        }
        // The same L wound clockwise, in the x-z plane: still 4 triangles of area 3.
        let cw: Vec<Point3f> = l
            .iter()
            .rev()
            .map(|p| Point3f::new(p.x, 0.0, p.y))
            .collect();
        let tris = triangulate(&[&cw]);
        let a: f32 = tris
            .iter()
            .map(|t| (cw[t[1]] - cw[t[0]]).cross(cw[t[2]] - cw[t[0]]).length() * 0.5)
            .sum();
        assert_eq!(tris.len(), 4);
        assert!((a - 3.0).abs() < 1e-6);
    }

    #[test]
    fn a_hole_is_left_out_whichever_way_it_winds() {
        // A 4 × 4 square with a 2 × 2 hole: area 12, and no triangle covers the centre.
        for hole_clockwise in [true, false] {
            let outer = square(2.0, false);
            let hole = square(1.0, hole_clockwise);
            let tris = triangulate(&[&outer, &hole]);
            let all: Vec<Point3f> = outer.iter().chain(&hole).copied().collect();
            assert!((area(&all, &tris) - 12.0).abs() < 1e-5, "{tris:?}");
            assert!(tris.iter().all(|t| t.iter().all(|&i| i < 8)));
            assert!(
                tris.iter().any(|t| t.iter().any(|&i| i >= 4)),
                "the hole's corners are used"
            );
            let centre = Point3f::ZERO;
            let inside = |t: &[usize; 3]| {
                let [a, b, c] = t.map(|i| all[i]);
                let s = |p: Point3f, q: Point3f| (q - p).cross(centre - p).z;
                s(a, b) > 0.0 && s(b, c) > 0.0 && s(c, a) > 0.0
            };
            assert!(!tris.iter().any(inside), "the hole stays open");
        }
    }

    #[test]
    fn degenerate_polygons_do_not_panic() {
        assert!(triangulate(&[]).is_empty());
        assert!(triangulate(&[&[Point3f::ZERO, Point3f::X]]).is_empty());
        // All on a line: fanned.
        let line = [
            Point3f::ZERO,
            Point3f::X,
            Point3f::X * 2.0,
            Point3f::X * 3.0,
        ];
        assert_eq!(triangulate(&[&line]).len(), 2);
        let nan = [Point3f::ZERO, Point3f::X, Point3f::NAN, Point3f::Y];
        assert_eq!(triangulate(&[&nan]).len(), 2);
        // A hole with a NaN corner is left out: the square is cut as if it had none.
        let outer = square(1.0, false);
        let tris = triangulate(&[&outer, &[Point3f::ZERO, Point3f::NAN, Point3f::X]]);
        assert_eq!(tris.len(), 2);
        assert!(tris.iter().flatten().all(|&i| i < 4));
        assert!((area(&outer, &tris) - 4.0).abs() < 1e-6);
    }
}
