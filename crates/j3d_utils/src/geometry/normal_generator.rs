//! `com.sun.j3d.utils.geometry.NormalGenerator`: vertex normals from the shape of the mesh.

use super::geometry_info::{Channel, GeometryInfo, OldPrimitive};
use j3d_core::{J3dError, Point3f, Result, Vector3f};
use std::collections::HashMap;
use std::f64::consts::PI;

/// `com.sun.j3d.utils.geometry.NormalGenerator`.
///
/// [`NormalGenerator::generate_normals`] converts the GeometryInfo to indexed triangles
/// (merging exactly equal positions when the data was not indexed), then:
///
/// * the facet normal of triangle (v0, v1, v2) is `normalize((v2 − v1) × (v0 − v1))`, so a
///   counter-clockwise triangle faces the viewer; a degenerate one gets (1, 0, 0). The two
///   triangles of a quad both get the normalised cross product of its diagonals.
/// * Around each corner it walks from triangle to neighbour across shared edges (first one
///   way, then the other), as long as the neighbouring facet normals satisfy
///   `dot > cos(creaseAngle)`; it stops at a mesh border or a crease.
/// * The vertex normal of such a group is the normalised sum of its **distinct** facet
///   normals (neither area- nor angle-weighted; equal facet normals count once).
/// * With crease angle 0 the facet normals are used as they are (flat shading); π is fully
///   smooth.
///
/// All of it runs in single precision, as in Java 3D. Afterwards
/// `GeometryInfo::get_geometry_array` converts quads, fans and strips back to the
/// original primitive (splitting fans and strips at creases).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NormalGenerator {
    crease_angle: f64,
}

impl Default for NormalGenerator {
    fn default() -> Self {
        Self::new()
    }
}

impl NormalGenerator {
    /// `new NormalGenerator()`: crease angle 44° (0.767944871 rad).
    pub fn new() -> Self {
        Self::with_crease_angle(44.0 * PI / 180.0)
    }

    /// `new NormalGenerator(double radians)`: the crease angle is stored as given (no clamp).
    pub fn with_crease_angle(radians: f64) -> Self {
        Self {
            crease_angle: radians,
        }
    }

    /// `setCreaseAngle(double radians)`: clamped to [0, π].
    pub fn set_crease_angle(&mut self, radians: f64) {
        // Like Java's two comparisons, a NaN passes through unchanged.
        self.crease_angle = radians.clamp(0.0, PI);
    }

    /// `getCreaseAngle()`, in radians.
    pub fn get_crease_angle(&self) -> f64 {
        self.crease_angle
    }

    /// `generateNormals(GeometryInfo)`: replaces any normals of `gi` by generated ones.
    /// Fails (IllegalArgument, IndexOutOfBounds) when the GeometryInfo's data is inconsistent.
    pub fn generate_normals(&self, gi: &mut GeometryInfo) -> Result<()> {
        gi.normals = Channel::default();
        let old = OldPrimitive {
            primitive: gi.primitive,
            strip_counts: gi.strip_counts.clone(),
        };
        gi.convert_to_indexed_triangles()?;
        let quads = old.primitive == GeometryInfo::QUAD_ARRAY;
        if old.primitive != GeometryInfo::POLYGON_ARRAY {
            gi.old = Some(old);
        }
        let (Some(coords), Some(corners)) = (&gi.coords.data, &gi.coords.indices) else {
            return Err(J3dError::IllegalState(
                "GeometryInfo: no indexed coordinates after triangulation".into(),
            ));
        };
        let facets = facet_normals(coords, corners, quads);
        let (normals, indices) = if self.crease_angle != 0.0 {
            let threshold = self.crease_angle.cos() as f32;
            let groups = smoothing_groups(corners, &facets, threshold);
            vertex_normals(&groups, &facets, corners.len())
        } else {
            (facets, (0..corners.len()).map(|c| c / 3).collect())
        };
        gi.normals = Channel {
            data: Some(normals),
            indices: Some(indices),
        };
        Ok(())
    }
}

/// `javax.vecmath.Vector3f.normalize()`: single-precision squares, the reciprocal square root
/// in double; a zero vector becomes NaN, which the callers replace by (1, 0, 0).
fn java_normalize(v: Vector3f) -> Vector3f {
    let norm = (1.0 / f64::from(v.x * v.x + v.y * v.y + v.z * v.z).sqrt()) as f32;
    let n = v * norm;
    if n.x.is_nan() { Vector3f::X } else { n }
}

/// `Vector3f.cross(a, b)`, written out so the float operations are exactly Java's.
fn cross(a: Vector3f, b: Vector3f) -> Vector3f {
    Vector3f::new(
        a.y * b.z - a.z * b.y,
        b.x * a.z - b.z * a.x,
        a.x * b.y - a.y * b.x,
    )
}

fn dot(a: Vector3f, b: Vector3f) -> f32 {
    a.x * b.x + a.y * b.y + a.z * b.z
}

/// One unit normal per triangle of the corner list.
fn facet_normals(coords: &[Point3f], corners: &[usize], quads: bool) -> Vec<Vector3f> {
    let p = |k: usize| coords[corners[k]];
    if quads {
        // Both triangles of a quad (0,1,2)+(0,2,3) get the cross of its diagonals.
        (0..corners.len() / 6)
            .flat_map(|q| {
                let t = q * 6;
                let n = java_normalize(cross(p(t + 2) - p(t), p(t + 5) - p(t + 1)));
                [n, n]
            })
            .collect()
    } else {
        (0..corners.len() / 3)
            .map(|f| {
                let t = f * 3;
                java_normalize(cross(p(t + 2) - p(t + 1), p(t) - p(t + 1)))
            })
            .collect()
    }
}

/// The next corner of the same triangle.
fn next(k: usize) -> usize {
    if (k + 1).is_multiple_of(3) {
        k - 2
    } else {
        k + 1
    }
}

/// The previous corner of the same triangle.
fn prev(k: usize) -> usize {
    if k.is_multiple_of(3) { k + 2 } else { k - 1 }
}

/// `NormalGenerator.createHardEdges`: groups the corners that share one vertex normal.
/// Each group starts at the first unassigned corner and grows by walking around its vertex,
/// first across the edge to the next corner ("right"), then from the start across the edge
/// to the previous corner ("left"), while the facet normals of consecutive triangles differ
/// by less than the crease angle.
fn smoothing_groups(corners: &[usize], facets: &[Vector3f], threshold: f32) -> Vec<Vec<usize>> {
    // Directed edge (a, b) of a triangle → the corner opposite it (the first one wins).
    let mut edges: HashMap<(usize, usize), usize> = HashMap::with_capacity(corners.len());
    for t in (0..corners.len()).step_by(3) {
        for v in 0..3 {
            edges
                .entry((corners[t + v], corners[t + (v + 1) % 3]))
                .or_insert(t + (v + 2) % 3);
        }
    }
    let mut group_of = vec![usize::MAX; corners.len()];
    let mut groups: Vec<Vec<usize>> = Vec::new();
    for c in 0..corners.len() {
        if group_of[c] != usize::MAX {
            continue;
        }
        let group = groups.len();
        groups.push(vec![c]);
        group_of[c] = group;
        let center = corners[c];
        let end_vertex = corners[prev(c)];
        let mut going_right = true;
        let mut edge = (center, corners[next(c)]);
        let mut cur = c;
        loop {
            let mut smooth = false;
            if let Some(&n) = edges.get(&(edge.1, edge.0))
                && dot(facets[cur / 3], facets[n / 3]) > threshold
            {
                let mut centerv = next(n);
                if corners[centerv] != center {
                    centerv = prev(n);
                }
                // A corner that already has a normal means bad (inconsistent) data: stop.
                if group_of[centerv] == usize::MAX {
                    group_of[centerv] = group;
                    groups[group].push(centerv);
                    cur = n;
                    if going_right {
                        edge.1 = corners[cur];
                    } else {
                        edge.0 = corners[cur];
                    }
                    smooth = true;
                }
            }
            if !smooth && going_right {
                // Blocked going right: go left from the starting triangle.
                going_right = false;
                smooth = true;
                cur = c;
                edge = (corners[prev(c)], center);
            }
            if !(smooth && (!going_right || edge.1 != end_vertex)) {
                break;
            }
        }
    }
    groups
}

/// `NormalGenerator.calculateVertexNormals`: one normal per group, the normalised sum of the
/// group's distinct facet normals, and the normal index of every corner.
fn vertex_normals(
    groups: &[Vec<usize>],
    facets: &[Vector3f],
    corners: usize,
) -> (Vec<Vector3f>, Vec<usize>) {
    let mut indices = vec![0; corners];
    let normals = groups
        .iter()
        .enumerate()
        .map(|(g, members)| {
            let mut seen: Vec<Vector3f> = Vec::new();
            let mut sum = Vector3f::ZERO;
            for &corner in members {
                indices[corner] = g;
                let f = facets[corner / 3];
                if !seen.contains(&f) {
                    sum += f;
                    seen.push(f);
                }
            }
            java_normalize(sum)
        })
        .collect();
    (normals, indices)
}

/// Converts the indexed triangles NormalGenerator made back into `old`'s primitive
/// (`NormalGenerator.convertBackToOldPrim`). Fans and strips are cut where the normal
/// indices of the shared edge differ. IllegalState when the index lists no longer match
/// the remembered primitive (they were replaced after the normals were generated).
pub(super) fn convert_back(gi: &mut GeometryInfo, old: &OldPrimitive) -> Result<()> {
    let old_counts = old.strip_counts.as_deref().unwrap_or_default();
    let corners = gi.coords.indices.as_ref().map_or(0, Vec::len);
    let expected = match old.primitive {
        GeometryInfo::QUAD_ARRAY => corners - corners % 6,
        GeometryInfo::TRIANGLE_FAN_ARRAY | GeometryInfo::TRIANGLE_STRIP_ARRAY => {
            3 * old_counts
                .iter()
                .map(|&n| n.saturating_sub(2))
                .sum::<usize>()
        }
        _ => return Ok(()),
    };
    if corners != expected || old_counts.iter().any(|&n| n < 3) {
        return Err(J3dError::IllegalState(format!(
            "GeometryInfo: {corners} triangle corners do not match the primitive the normals were generated for"
        )));
    }
    let ni = normal_indices(gi);
    let counts = match old.primitive {
        GeometryInfo::QUAD_ARRAY => {
            gi.map_index_lists(|l| {
                l.chunks_exact(6)
                    .flat_map(|t| [t[0], t[1], t[2], t[5]])
                    .collect()
            });
            None
        }
        GeometryInfo::TRIANGLE_FAN_ARRAY => {
            let counts = fan_counts(old_counts, &ni);
            gi.map_index_lists(|l| restitch(&counts, l, |_| 2));
            Some(counts)
        }
        _ => {
            let counts = strip_counts(old_counts, &ni);
            // Every other triangle was reversed: its new vertex is its middle one.
            gi.map_index_lists(|l| restitch(&counts, l, |t| 2 - t % 2));
            Some(counts)
        }
    };
    gi.primitive = old.primitive;
    gi.strip_counts = counts;
    Ok(())
}

/// The normal indices (the coordinate indices if there are none, which never splits).
fn normal_indices(gi: &GeometryInfo) -> Vec<usize> {
    gi.normals
        .indices
        .clone()
        .or_else(|| gi.coords.indices.clone())
        .unwrap_or_default()
}

/// `triToFanIndices` / `triToStripIndices`: each new fan or strip takes its first triangle
/// whole and then one vertex (`pick(t)` of the triangle's three) per further triangle.
fn restitch(counts: &[usize], tris: &[usize], pick: impl Fn(usize) -> usize) -> Vec<usize> {
    let mut out = Vec::with_capacity(counts.iter().sum());
    let mut v = 0;
    for &n in counts {
        out.extend_from_slice(&tris[v..v + 3]);
        v += 3;
        for t in 3..n {
            out.push(tris[v + pick(t)]);
            v += 3;
        }
    }
    out
}

/// `convertTriToFan`'s strip counts: a fan continues while the next triangle shares the
/// centre's and the edge's normal indices.
fn fan_counts(old: &[usize], ni: &[usize]) -> Vec<usize> {
    let mut counts = Vec::with_capacity(old.len());
    let mut tri = 0;
    for &n in old {
        let mut count = 3;
        for _ in 0..n.saturating_sub(3) {
            if ni[tri * 3] == ni[(tri + 1) * 3] && ni[tri * 3 + 2] == ni[(tri + 1) * 3 + 1] {
                count += 1;
            } else {
                counts.push(count);
                count = 3;
            }
            tri += 1;
        }
        tri += 1;
        counts.push(count);
    }
    counts
}

/// `convertTriToStrip`'s strip counts. A strip cut after an even triangle cannot restart on
/// the odd one, which is emitted alone. (Java 3D 1.5.2 advances its triangle counter only
/// once for the two triangles this consumes; that is reproduced.)
fn strip_counts(old: &[usize], ni: &[usize]) -> Vec<usize> {
    let mut counts = Vec::with_capacity(old.len());
    let mut tri = 0;
    for &n in old {
        let mut count = 3;
        let mut t = 0;
        while t + 3 < n {
            let joins = if t % 2 == 0 {
                ni[tri * 3 + 1] == ni[(tri + 1) * 3] && ni[tri * 3 + 2] == ni[(tri + 1) * 3 + 2]
            } else {
                ni[tri * 3 + 1] == ni[(tri + 1) * 3 + 1] && ni[tri * 3 + 2] == ni[(tri + 1) * 3]
            };
            if joins {
                count += 1;
            } else {
                counts.push(count);
                count = 3;
                if t % 2 == 0 && t + 4 < n {
                    counts.push(3);
                    t += 1;
                }
            }
            tri += 1;
            t += 1;
        }
        tri += 1;
        counts.push(count);
    }
    counts
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn crease_angle_rules() {
        assert!((NormalGenerator::new().get_crease_angle() - 0.767944871).abs() < 1e-9);
        assert_eq!(
            NormalGenerator::with_crease_angle(7.0).get_crease_angle(),
            7.0
        );
        let mut ng = NormalGenerator::default();
        ng.set_crease_angle(7.0);
        assert_eq!(ng.get_crease_angle(), PI);
        ng.set_crease_angle(-1.0);
        assert_eq!(ng.get_crease_angle(), 0.0);
    }

    #[test]
    fn degenerate_triangle_gets_x_normal() {
        let coords = [Point3f::ZERO, Point3f::X, Point3f::X * 2.0];
        assert_eq!(facet_normals(&coords, &[0, 1, 2], false), vec![Vector3f::X]);
    }

    #[test]
    fn strip_counts_split_at_hard_edges() {
        // A smooth 6-vertex strip (4 triangles, every other one reversed) stays whole.
        let smooth = [0, 1, 2, 1, 3, 2, 2, 3, 4, 3, 5, 4];
        assert_eq!(strip_counts(&[6], &smooth), vec![6]);
        // A break between triangles 0 and 1: triangle 0 alone, triangle 1 alone (a strip
        // cannot restart on an odd triangle). Java 3D's lagging counter then compares
        // triangles 1 and 2 (which differ here) instead of 2 and 3, so 2 and 3 stay apart.
        let ni = [0, 1, 2, 9, 9, 9, 2, 3, 4, 3, 5, 4];
        assert_eq!(strip_counts(&[6], &ni), vec![3, 3, 3, 3]);
        // Fans join while centre and edge normals agree.
        let ni = [0, 1, 2, 0, 2, 3, 7, 3, 4];
        assert_eq!(fan_counts(&[5], &ni), vec![4, 3]);
    }
}
