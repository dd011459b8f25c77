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
use j3d_core::{
    Appearance, BranchGroup, Color3f, GroupNode, J3dError, Material, Point3f, Result, Shape3D,
};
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
        let loaded = tobj::load_obj(path, &OPTIONS);
        self.build(loaded, &path.display().to_string())
    }

    /// Loads OBJ text with the MTL text its `mtllib` lines refer to (one material library),
    /// for models kept in memory; `name` names them in errors.
    pub fn load_str(&self, obj: &str, mtl: &str, name: &str) -> Result<Scene> {
        let loaded = tobj::load_obj_buf(&mut obj.as_bytes(), &OPTIONS, |_| {
            tobj::load_mtl_buf(&mut mtl.as_bytes())
        });
        self.build(loaded, name)
    }

    fn build(&self, loaded: tobj::LoadResult, name: &str) -> Result<Scene> {
        let fail = |what: String| J3dError::FileLoad(format!("{name}: {what}"));
        let (models, materials) = loaded.map_err(|e| fail(e.to_string()))?;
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
            (Point3f::ZERO, 1.0)
        };
        let scene_group = BranchGroup::new();
        let mut named_objects = Vec::new();
        for m in &models {
            let shape = self
                .shape(&m.mesh, &materials, centre, scale)
                .map_err(|e| fail(e.to_string()))?;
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

    fn shape(
        &self,
        mesh: &tobj::Mesh,
        materials: &[tobj::Material],
        centre: Point3f,
        scale: f32,
    ) -> Result<Shape3D> {
        let coords: Vec<Point3f> = mesh
            .positions
            .chunks_exact(3)
            .map(|p| (Point3f::new(p[0], p[1], p[2]) - centre) * scale)
            .collect();
        let mut indices: Vec<i32> = face_triangles(mesh, &coords)
            .into_iter()
            .map(|i| i as i32)
            .collect();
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
        Ok(Shape3D::new(Some(gi.get_geometry_array()?), Some(ap)))
    }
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

/// The centre of the bounding box and the factor that maps half its largest extent to 1.
fn resize_of(points: &[Point3f]) -> (Point3f, f32) {
    let (lo, hi) = points.iter().fold(
        (
            Point3f::splat(f32::INFINITY),
            Point3f::splat(f32::NEG_INFINITY),
        ),
        |(lo, hi), p| (lo.min(*p), hi.max(*p)),
    );
    if points.is_empty() {
        return (Point3f::ZERO, 1.0);
    }
    let half = ((hi - lo) * 0.5).max_element();
    ((lo + hi) * 0.5, if half > 0.0 { 1.0 / half } else { 1.0 })
}
