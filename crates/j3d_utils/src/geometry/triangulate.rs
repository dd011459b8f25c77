//! Triangulating a polygon by ear clipping, for GeometryInfo's POLYGON_ARRAY and the faces
//! of OBJ files: concave polygons come out right, and a convex polygon gives exactly the
//! fan from its first vertex (the first ear is always at the second vertex).

use j3d_core::Point3f;

/// Beyond this many vertices the O(n³) search is not worth it: the polygon is fanned.
const MAX_EAR_CLIPPING: usize = 2_000;

/// The triangles of a simple polygon given by its corners in order (roughly planar, either
/// winding), as positions into `corners`, each in the polygon's own winding. A polygon the
/// search cannot split (self-intersecting, degenerate) is fanned from what is left.
pub fn triangulate(corners: &[Point3f]) -> Vec<[usize; 3]> {
    let n = corners.len();
    if n < 3 {
        return Vec::new();
    }
    let fan = |rest: &[usize], out: &mut Vec<[usize; 3]>| {
        for k in 1..rest.len().saturating_sub(1) {
            out.push([rest[0], rest[k], rest[k + 1]]);
        }
    };
    let mut out = Vec::with_capacity(n - 2);
    let normal = newell_normal(corners);
    if n == 3 || n > MAX_EAR_CLIPPING || normal.length_squared() == 0.0 || !normal.is_finite() {
        fan(&(0..n).collect::<Vec<_>>(), &mut out);
        return out;
    }
    // Project onto the plane most facing the normal; `flat` is then counter-clockwise.
    let axis = normal.abs().max_position();
    let (a, b) = match axis {
        0 => (1, 2),
        1 => (2, 0),
        _ => (0, 1),
    };
    let sign = normal[axis].signum();
    let flat: Vec<(f64, f64)> = corners
        .iter()
        .map(|p| (p[a] as f64, p[b] as f64 * sign as f64))
        .collect();
    let cross = |o: usize, p: usize, q: usize| {
        let (o, p, q) = (flat[o], flat[p], flat[q]);
        (p.0 - o.0) * (q.1 - o.1) - (p.1 - o.1) * (q.0 - o.0)
    };
    let mut rest: Vec<usize> = (0..n).collect();
    while rest.len() > 3 {
        let m = rest.len();
        let ear = (1..m).find(|&k| {
            let (p, c, q) = (rest[k - 1], rest[k], rest[(k + 1) % m]);
            cross(p, c, q) > 0.0
                && rest.iter().all(|&r| {
                    r == p
                        || r == c
                        || r == q
                        || !(cross(p, c, r) >= 0.0
                            && cross(c, q, r) >= 0.0
                            && cross(q, p, r) >= 0.0)
                })
        });
        match ear {
            Some(k) => {
                out.push([rest[k - 1], rest[k], rest[(k + 1) % m]]);
                rest.remove(k);
            }
            None => break,
        }
    }
    fan(&rest, &mut out);
    out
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

    fn area(p: &[Point3f], tris: &[[usize; 3]]) -> f32 {
        tris.iter()
            .map(|t| (p[t[1]] - p[t[0]]).cross(p[t[2]] - p[t[0]]).z * 0.5)
            .sum()
    }

    #[test]
    fn a_convex_polygon_gives_the_fan_from_its_first_vertex() {
        let hexagon: Vec<Point3f> = (0..6)
            .map(|k| {
                let a = k as f32 * std::f32::consts::TAU / 6.0;
                Point3f::new(a.cos(), a.sin(), 0.0)
            })
            .collect();
        assert_eq!(
            triangulate(&hexagon),
            vec![[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 5]]
        );
    }

    #[test]
    fn a_concave_polygon_is_covered_exactly_once() {
        // An L: the fan from vertex 0 would cover the notch (wrong area, overlapping
        // triangles); ear clipping keeps every triangle inside, with the polygon's winding.
        let l = [
            Point3f::new(0.0, 0.0, 0.0),
            Point3f::new(2.0, 0.0, 0.0),
            Point3f::new(2.0, 1.0, 0.0),
            Point3f::new(1.0, 1.0, 0.0),
            Point3f::new(1.0, 2.0, 0.0),
            Point3f::new(0.0, 2.0, 0.0),
        ];
        let tris = triangulate(&l);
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
        let tris = triangulate(&cw);
        let a: f32 = tris
            .iter()
            .map(|t| (cw[t[1]] - cw[t[0]]).cross(cw[t[2]] - cw[t[0]]).length() * 0.5)
            .sum();
        assert_eq!(tris.len(), 4);
        assert!((a - 3.0).abs() < 1e-6);
    }

    #[test]
    fn degenerate_polygons_do_not_panic() {
        assert!(triangulate(&[]).is_empty());
        assert!(triangulate(&[Point3f::ZERO, Point3f::X]).is_empty());
        // All on a line: fanned.
        let line = [
            Point3f::ZERO,
            Point3f::X,
            Point3f::X * 2.0,
            Point3f::X * 3.0,
        ];
        assert_eq!(triangulate(&line).len(), 2);
        let nan = [Point3f::ZERO, Point3f::X, Point3f::NAN, Point3f::Y];
        assert_eq!(triangulate(&nan).len(), 2);
    }
}
