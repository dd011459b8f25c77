//! `com.sun.j3d.loaders.objectfile.ObjectFile`: Wavefront OBJ files (with their MTL
//! materials), parsed by the `tobj` crate.
//!
//! Each `g` group becomes one Shape3D child of the scene group, listed in the named objects
//! under its group name. Normals come from the file when it has them; otherwise the
//! NormalGenerator runs per group with Java 3D's real default crease angle of **1 radian**
//! (ObjectFile passes −1 to NormalGenerator, which compares against cos(−1)); pass an explicit
//! angle for another. Faces are split by ear clipping; RESIZE centres the model and scales it into
//! [−1, 1]³. A missing or malformed file is `Err(J3dError::FileLoad)` naming it.

use super::Scene;
use crate::geometry::{GeometryInfo, NormalGenerator};
use glam::DVec3;
use j3d_core::{
    Appearance, BranchGroup, Color3f, GroupNode, J3dError, Material, Point3f, Result, Shape3D,
};
use std::collections::HashSet;
use std::path::Path;

/// One index per vertex; faces as they are (split by ear clipping below).
const OPTIONS: tobj::LoadOptions = tobj::LoadOptions {
    single_index: true,
    triangulate: false,
    ignore_points: true,
    ignore_lines: true,
};

/// `com.sun.j3d.loaders.objectfile.ObjectFile`.
#[derive(Clone, Copy, Debug)]
pub struct ObjectFile {
    flags: i32,
    crease_angle: f64,
}

impl Default for ObjectFile {
    fn default() -> Self {
        Self::new(0)
    }
}

impl ObjectFile {
    /// `RESIZE`: centre the model on the origin and scale it into [−1, 1]³.
    pub const RESIZE: i32 = 64;
    /// `TRIANGULATE`: accepted; faces are always split into triangles, by ear clipping (so
    /// concave faces come out right).
    pub const TRIANGULATE: i32 = 128;
    /// `REVERSE`: flip the winding of every face.
    pub const REVERSE: i32 = 256;
    /// `STRIPIFY`: accepted and ignored (the renderer draws triangles either way).
    pub const STRIPIFY: i32 = 512;

    /// `new ObjectFile(int flags)`: crease angle 1 rad, as Java 3D really uses.
    pub fn new(flags: i32) -> Self {
        Self {
            flags,
            crease_angle: 1.0,
        }
    }

    /// `new ObjectFile(int flags, float creaseAngle)`.
    pub fn with_crease_angle(flags: i32, radians: f64) -> Self {
        Self {
            flags,
            crease_angle: radians,
        }
    }

    /// `load(String fileName)`: the OBJ file and the MTL files it names (relative to it).
    pub fn load(&self, path: impl AsRef<Path>) -> Result<Scene> {
        let path = path.as_ref();
        let name = path.display().to_string();
        let bytes = std::fs::read(path).map_err(|e| J3dError::FileLoad(format!("{name}: {e}")))?;
        let dir = path.parent().unwrap_or(Path::new(""));
        self.build(&bytes, &name, &|mtl: &Path| {
            let text = std::fs::read(dir.join(mtl)).map_err(|_| tobj::LoadError::OpenFileFailed)?;
            load_mtl(&String::from_utf8_lossy(&text))
        })
    }

    /// Loads OBJ text with the MTL text its `mtllib` lines refer to (one material library),
    /// for models kept in memory; `name` names them in errors.
    pub fn load_str(&self, obj: &str, mtl: &str, name: &str) -> Result<Scene> {
        self.build(obj.as_bytes(), name, &|_: &Path| load_mtl(mtl))
    }

    /// Parses the OBJ text `bytes` (`name` in errors, with the line where the text is
    /// wrong) and builds the scene: one Shape3D per group that has faces.
    fn build(&self, bytes: &[u8], name: &str, mtl: &MtlLoader<'_>) -> Result<Scene> {
        let fail = |what: String| J3dError::FileLoad(format!("{name}: {what}"));
        let text = std::str::from_utf8(bytes).map_err(|e| {
            let line = line_of(&bytes[..e.valid_up_to()]);
            fail(format!("{line}: not UTF-8 text (byte {})", e.valid_up_to()))
        })?;
        // A byte order mark (some Windows editors write one) is not part of the first line.
        let text = text.strip_prefix('\u{FEFF}').unwrap_or(text);
        check_face_sizes(text).map_err(|(line, what)| fail(format!("{line}: {what}")))?;
        let (models, materials) =
            tobj::load_obj_buf(&mut text.as_bytes(), &OPTIONS, mtl).map_err(|e| {
                match first_failing_line(text, mtl) {
                    Some(line) => fail(format!("{line}: {e}")),
                    None => fail(e.to_string()),
                }
            })?;
        // A missing MTL file leaves the parts with the default material, as in Java 3D.
        let materials = materials.unwrap_or_default();
        let mut all = Vec::new();
        for m in &models {
            all.extend(
                m.mesh
                    .positions
                    .chunks_exact(3)
                    .map(|p| Point3f::new(p[0], p[1], p[2])),
            );
        }
        if all.iter().any(|p| !p.is_finite()) {
            return Err(fail("a vertex is not a finite number".into()));
        }
        let (centre, scale) = if self.flags & Self::RESIZE != 0 {
            resize_of(&all)
        } else {
            (DVec3::ZERO, 1.0)
        };
        let scene_group = BranchGroup::new();
        let mut named_objects = Vec::new();
        for m in &models {
            // A group without faces (a trailing `g`, `o` or `usemtl`) makes no shape.
            let Some(shape) = self
                .shape(&m.mesh, &materials, centre, scale)
                .map_err(|e| fail(e.to_string()))?
            else {
                continue;
            };
            scene_group.add_child(&shape)?;
            let name = if m.name.is_empty() || m.name == "unnamed_object" {
                "default".to_string()
            } else {
                m.name.clone()
            };
            named_objects.push((name, shape));
        }
        Ok(Scene {
            scene_group,
            named_objects,
        })
    }

    /// The group's Shape3D, `None` when it has no triangles.
    fn shape(
        &self,
        mesh: &tobj::Mesh,
        materials: &[tobj::Material],
        centre: DVec3,
        scale: f64,
    ) -> Result<Option<Shape3D>> {
        // In double precision: the extent of a model at ±3e38 overflows a float.
        let coords: Vec<Point3f> = mesh
            .positions
            .chunks_exact(3)
            .map(|p| {
                ((DVec3::new(p[0].into(), p[1].into(), p[2].into()) - centre) * scale).as_vec3()
            })
            .collect();
        let mut indices: Vec<i32> = face_triangles(mesh, &coords)
            .into_iter()
            .map(|i| i as i32)
            .collect();
        if indices.is_empty() {
            return Ok(None);
        }
        if self.flags & Self::REVERSE != 0 {
            for t in indices.chunks_exact_mut(3) {
                t.swap(1, 2);
            }
        }
        let mut gi = GeometryInfo::new(GeometryInfo::TRIANGLE_ARRAY)?;
        gi.set_coordinates(&coords);
        gi.set_coordinate_indices(&indices)?;
        if mesh.normals.len() == mesh.positions.len() && !mesh.normals.is_empty() {
            let normals: Vec<j3d_core::Vector3f> = mesh
                .normals
                .chunks_exact(3)
                .map(|n| j3d_core::Vector3f::new(n[0], n[1], n[2]))
                .collect();
            gi.set_normals(&normals);
            gi.set_normal_indices(&indices)?;
        } else {
            NormalGenerator::with_crease_angle(self.crease_angle).generate_normals(&mut gi)?;
        }
        let ap = Appearance::new();
        ap.set_material(material(mesh.material_id.and_then(|i| materials.get(i)))?)?;
        Ok(Some(Shape3D::new(Some(gi.get_geometry_array()?), Some(ap))))
    }
}

/// Where an OBJ file's `mtllib` lines are read from.
type MtlLoader<'a> = dyn Fn(&Path) -> tobj::MTLLoadResult + 'a;

/// Parses MTL text with tobj, after refusing what tobj 4.0.5 would panic on: a colour
/// (`Ka`, `Kd`, `Ks`, `Ke`) with fewer than three numbers.
fn load_mtl(text: &str) -> tobj::MTLLoadResult {
    for line in text.lines() {
        let mut words = line.split_whitespace();
        if matches!(words.next(), Some("Ka" | "Kd" | "Ks" | "Ke")) && words.count() < 3 {
            return Err(tobj::LoadError::MaterialParseError);
        }
    }
    tobj::load_mtl_buf(&mut text.as_bytes())
}

/// The 1-based line on which the text `before` ends.
fn line_of(before: &[u8]) -> usize {
    before.iter().filter(|&&b| b == b'\n').count() + 1
}

/// Err((line, why)) for the first face with fewer than 3 corners (tobj would drop it as a
/// point or a line, leaving its group silently short of a face).
fn check_face_sizes(text: &str) -> std::result::Result<(), (usize, String)> {
    for (i, line) in text.lines().enumerate() {
        let mut words = line.split_whitespace();
        if words.next() == Some("f") {
            let corners = words.take_while(|w| !w.starts_with('#')).count();
            if corners < 3 {
                return Err((
                    i + 1,
                    format!("a face needs at least 3 corners, this one has {corners}"),
                ));
            }
        }
    }
    Ok(())
}

/// The line at which tobj, given the lines of `text` one more at a time, first fails (by
/// bisection: log₂(lines) parses, only once a load has failed). `None` when every prefix
/// parses (the fault is in the whole, e.g. a material library).
fn first_failing_line(text: &str, mtl: &MtlLoader<'_>) -> Option<usize> {
    let ends: Vec<usize> = text
        .match_indices('\n')
        .map(|(i, _)| i + 1)
        .chain((!text.ends_with('\n')).then_some(text.len()))
        .collect();
    let fails = |lines: usize| {
        let prefix = &text[..ends[lines - 1]];
        tobj::load_obj_buf(&mut prefix.as_bytes(), &OPTIONS, mtl).is_err()
    };
    // The first `lo` lines parse; the first `hi` lines fail.
    let (mut lo, mut hi) = (0, ends.len());
    if hi == 0 || !fails(hi) {
        return None;
    }
    while hi - lo > 1 {
        let mid = (lo + hi) / 2;
        if fails(mid) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    Some(hi)
}

/// The mesh's faces as triangles (indices into its vertices), each face split by ear
/// clipping; without face sizes (tobj omits them when every face is a triangle) the indices
/// already are triangles.
fn face_triangles(mesh: &tobj::Mesh, coords: &[Point3f]) -> Vec<u32> {
    if mesh.face_arities.is_empty() {
        return mesh.indices.clone();
    }
    let mut out = Vec::with_capacity(mesh.indices.len() * 3 / 2);
    let mut base = 0;
    for &n in &mesh.face_arities {
        let n = n as usize;
        let Some(face) = mesh.indices.get(base..base + n) else {
            break;
        };
        // A corner that repeats an earlier one (its vertex or its position) is left out:
        // `f 1 2 3 1 2 3 …` is the triangle 1 2 3, not thousands of overlapping corners
        // that ear clipping takes cubic time over.
        let mut seen = HashSet::with_capacity(n);
        let face: Vec<u32> = face
            .iter()
            .copied()
            .filter(|&i| {
                let p = coords.get(i as usize).copied().unwrap_or(Point3f::NAN);
                seen.insert(p.to_array().map(f32::to_bits))
            })
            .collect();
        let corners: Vec<Point3f> = face
            .iter()
            .map(|&i| coords.get(i as usize).copied().unwrap_or(Point3f::NAN))
            .collect();
        for t in crate::geometry::triangulate::triangulate(&[&corners]) {
            out.extend(t.map(|k| face[k]));
        }
        base += n;
    }
    out
}

/// Java 3D's "default" material (Ka 0.4, Kd 0.7102 0.7020 0.6531, Ks 0.3, Ns 128), or the
/// file's: Ka, Kd, Ks, and Ns clamped to [1, 128].
fn material(m: Option<&tobj::Material>) -> Result<Material> {
    let c = |v: Option<[f32; 3]>, d: [f32; 3]| Color3f::from(v.unwrap_or(d));
    let ambient = c(m.and_then(|m| m.ambient), [0.4; 3]);
    let diffuse = c(m.and_then(|m| m.diffuse), [0.7102, 0.7020, 0.6531]);
    let mut specular = c(m.and_then(|m| m.specular), [0.3; 3]);
    let shininess = m
        .and_then(|m| m.shininess)
        .unwrap_or(128.0)
        .clamp(1.0, 128.0);
    let illum = m.and_then(|m| m.illumination_model).unwrap_or(2);
    if illum == 1 {
        specular = Color3f::ZERO;
    }
    let mat = Material::with_colors(ambient, Color3f::ZERO, diffuse, specular, shininess)?;
    if illum == 0 {
        mat.set_lighting_enable(false)?;
    }
    Ok(mat)
}

/// The centre of the bounding box and the factor that maps half its largest extent to 1,
/// in double precision (a float extent of ±3e38 would overflow to infinity, the scale to 0).
fn resize_of(points: &[Point3f]) -> (DVec3, f64) {
    let (lo, hi) = points.iter().fold(
        (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY)),
        |(lo, hi), p| (lo.min(p.as_dvec3()), hi.max(p.as_dvec3())),
    );
    if points.is_empty() {
        return (DVec3::ZERO, 1.0);
    }
    let half = ((hi - lo) * 0.5).max_element();
    ((lo + hi) * 0.5, if half > 0.0 { 1.0 / half } else { 1.0 })
}
