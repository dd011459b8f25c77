//! `com.sun.j3d.utils.geometry.Primitive`: the flags and the machinery every primitive shares.
//!
//! A primitive is a `Group` whose children are its Shape3D parts, in part-id order. Box,
//! Sphere, Cylinder and Cone are handles that dereference to that group (so
//! `tg.add_child(&sphere)?` works) and carry the part methods of Java's `Primitive`.
//!
//! **Geometry is never shared.** Java 3D keeps a static cache so that primitives with the
//! same parameters share one `GeometryArray` (unless `GEOMETRY_NOT_SHARED` is given). Here
//! every primitive gets its own `GeometryArray`; the vertex data is identical, so rendering is
//! the same. The only observable difference is that changing one primitive's geometry does
//! not change its twins.

use super::geom_buffer::BuiltGeometry;
use j3d_core::{Appearance, Color3f, Group, GroupNode, J3dError, Material, Node, Result, Shape3D};

/// `Node.ENABLE_PICK_REPORTING`, which every Java 3D primitive sets on itself.
const ENABLE_PICK_REPORTING: u32 = 1;

/// The state common to all primitives: the group, its parts and the counts Java 3D reports.
///
/// The flag constants live here, as in Java: `Primitive::GENERATE_NORMALS`.
#[derive(Clone, Debug)]
pub struct Primitive {
    group: Group,
    parts: Vec<Shape3D>,
    flags: i32,
    num_vertices: usize,
    num_triangles: usize,
}

impl Primitive {
    /// Generate normals (the default of every convenience constructor).
    pub const GENERATE_NORMALS: i32 = 0x01;
    /// Generate 2D texture coordinates.
    pub const GENERATE_TEXTURE_COORDS: i32 = 0x02;
    /// Point the normals inward (and adapt the winding), for viewing from inside.
    pub const GENERATE_NORMALS_INWARD: i32 = 0x04;
    /// Flip t to `1 − t`, for images loaded Y-up.
    pub const GENERATE_TEXTURE_COORDS_Y_UP: i32 = 0x08;
    /// Do not share the geometry with other primitives (here geometry is never shared).
    pub const GEOMETRY_NOT_SHARED: i32 = 0x10;
    /// Set `ALLOW_GEOMETRY_READ` on the parts, for geometry-based picking.
    pub const ENABLE_GEOMETRY_PICKING: i32 = 0x20;
    /// Set `ALLOW_APPEARANCE_READ` and `ALLOW_APPEARANCE_WRITE` on the parts.
    pub const ENABLE_APPEARANCE_MODIFY: i32 = 0x40;

    /// Builds the group `class` with one Shape3D per entry of `parts` (each part holding one or
    /// more geometries), applies the flag capabilities and installs `appearance`, or the
    /// default appearance when it is `None`.
    pub(crate) fn assemble(
        class: &'static str,
        flags: i32,
        parts: Vec<Vec<BuiltGeometry>>,
        appearance: Option<Appearance>,
    ) -> Result<Self> {
        let group = Group::with_class_name(class);
        group.set_capability(ENABLE_PICK_REPORTING)?;
        let mut shapes = Vec::with_capacity(parts.len());
        let (mut num_vertices, mut num_triangles) = (0, 0);
        for part in parts {
            let shape = Shape3D::new(None, None);
            for built in part {
                shape.add_geometry(built.geometry)?;
                num_vertices += built.vertices;
                num_triangles += built.triangles;
            }
            if flags & Self::ENABLE_APPEARANCE_MODIFY != 0 {
                shape.set_capability(Shape3D::ALLOW_APPEARANCE_READ)?;
                shape.set_capability(Shape3D::ALLOW_APPEARANCE_WRITE)?;
            }
            if flags & Self::ENABLE_GEOMETRY_PICKING != 0 {
                shape.set_capability(Shape3D::ALLOW_GEOMETRY_READ)?;
            }
            group.add_child(&shape)?;
            shapes.push(shape);
        }
        let primitive = Self {
            group,
            parts: shapes,
            flags,
            num_vertices,
            num_triangles,
        };
        match appearance {
            Some(app) => primitive.set_appearance(&app)?,
            None => primitive.set_default_appearance()?,
        }
        Ok(primitive)
    }

    /// The group node that is the primitive in the scene graph.
    pub fn group(&self) -> &Group {
        &self.group
    }

    /// `getShape(partId)`: the Shape3D of a part, or `None` for an unknown part id.
    pub fn get_shape(&self, part_id: usize) -> Option<Shape3D> {
        self.parts.get(part_id).cloned()
    }

    /// The number of parts (Shape3D children).
    pub fn num_parts(&self) -> usize {
        self.parts.len()
    }

    /// `setAppearance(Appearance)`: gives every part the same appearance.
    pub fn set_appearance(&self, appearance: &Appearance) -> Result<()> {
        self.parts
            .iter()
            .try_for_each(|s| s.set_appearance(Some(appearance.clone())))
    }

    /// `setAppearance(int partId, Appearance)`: IllegalArgument for an unknown part id.
    pub fn set_appearance_part(&self, part_id: usize, appearance: &Appearance) -> Result<()> {
        self.part(part_id)?.set_appearance(Some(appearance.clone()))
    }

    /// `setAppearance()`: the default "white" appearance, a lit Material with ambient 0.1,
    /// emissive 0, diffuse 0.6, specular 1 and shininess 100. Without lights it renders black.
    pub fn set_default_appearance(&self) -> Result<()> {
        let material = Material::with_colors(
            Color3f::splat(0.1),
            Color3f::ZERO,
            Color3f::splat(0.6),
            Color3f::ONE,
            100.0,
        )?;
        material.set_lighting_enable(true)?;
        let appearance = Appearance::new();
        appearance.set_material(material)?;
        self.set_appearance(&appearance)
    }

    /// `getAppearance()`: the appearance of part 0.
    pub fn get_appearance(&self) -> Result<Option<Appearance>> {
        self.get_appearance_part(0)
    }

    /// `getAppearance(int partId)`: `None` for an unknown part id or a part without one.
    pub fn get_appearance_part(&self, part_id: usize) -> Result<Option<Appearance>> {
        match self.parts.get(part_id) {
            Some(shape) => shape.get_appearance(),
            None => Ok(None),
        }
    }

    /// `getNumTriangles()`: the triangles of all parts.
    ///
    /// (Java 3D 1.5.2's Box assigns instead of adding for a Box whose geometry is not yet
    /// cached, so there it reports one face's count, 2; this is the total, 12, that a cached
    /// Box reports.)
    pub fn get_num_triangles(&self) -> usize {
        self.num_triangles
    }

    /// `getNumVertices()`: the vertices of all parts (see [`Primitive::get_num_triangles`]).
    pub fn get_num_vertices(&self) -> usize {
        self.num_vertices
    }

    /// `getPrimitiveFlags()`: the flags given to the constructor.
    pub fn get_primitive_flags(&self) -> i32 {
        self.flags
    }

    fn part(&self, part_id: usize) -> Result<&Shape3D> {
        self.parts.get(part_id).ok_or_else(|| {
            J3dError::IllegalArgument(format!(
                "{}: no part {part_id} (it has {})",
                self.group.class_name(),
                self.parts.len()
            ))
        })
    }
}

impl std::ops::Deref for Primitive {
    type Target = Group;
    fn deref(&self) -> &Group {
        &self.group
    }
}

impl AsRef<Node> for Primitive {
    fn as_ref(&self) -> &Node {
        self.group.as_ref()
    }
}

/// Err(IllegalArgument) unless `value` is finite and not negative.
pub(crate) fn check_size(class: &str, what: &str, value: f32) -> Result<()> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(J3dError::IllegalArgument(format!(
            "{class}: the {what} must be finite and not negative, got {value}"
        )))
    }
}

/// Err(IllegalArgument) unless `value` is at least 1.
pub(crate) fn check_divisions(class: &str, what: &str, value: i32) -> Result<()> {
    if value >= 1 {
        Ok(())
    } else {
        Err(J3dError::IllegalArgument(format!(
            "{class}: {what} must be at least 1, got {value}"
        )))
    }
}

/// Declares the scene-graph glue and the `Primitive` methods of a primitive handle type whose
/// `primitive` field holds its [`Primitive`].
macro_rules! primitive_handle {
    ($name:ident) => {
        impl std::ops::Deref for $name {
            type Target = j3d_core::Group;
            fn deref(&self) -> &j3d_core::Group {
                self.primitive.group()
            }
        }

        impl AsRef<j3d_core::Node> for $name {
            fn as_ref(&self) -> &j3d_core::Node {
                self.primitive.as_ref()
            }
        }

        impl From<&$name> for j3d_core::Node {
            fn from(p: &$name) -> j3d_core::Node {
                p.primitive.as_ref().clone()
            }
        }

        impl $name {
            /// The shared primitive state (flags, parts, counts).
            pub fn primitive(&self) -> &$crate::geometry::Primitive {
                &self.primitive
            }

            /// `getShape(partId)`: the Shape3D of a part, or `None` for an unknown part id.
            pub fn get_shape(&self, part_id: usize) -> Option<j3d_core::Shape3D> {
                self.primitive.get_shape(part_id)
            }

            /// `setAppearance(Appearance)`: gives every part the same appearance.
            pub fn set_appearance(
                &self,
                appearance: &j3d_core::Appearance,
            ) -> j3d_core::Result<()> {
                self.primitive.set_appearance(appearance)
            }

            /// `setAppearance(int partId, Appearance)`: IllegalArgument for an unknown part id.
            pub fn set_appearance_part(
                &self,
                part_id: usize,
                appearance: &j3d_core::Appearance,
            ) -> j3d_core::Result<()> {
                self.primitive.set_appearance_part(part_id, appearance)
            }

            /// `getAppearance(int partId)`: `None` for an unknown part id.
            pub fn get_appearance_part(
                &self,
                part_id: usize,
            ) -> j3d_core::Result<Option<j3d_core::Appearance>> {
                self.primitive.get_appearance_part(part_id)
            }

            /// `getNumTriangles()`: the triangles of all parts.
            pub fn get_num_triangles(&self) -> usize {
                self.primitive.get_num_triangles()
            }

            /// `getNumVertices()`: the vertices of all parts.
            pub fn get_num_vertices(&self) -> usize {
                self.primitive.get_num_vertices()
            }

            /// `getPrimitiveFlags()`: the flags given to the constructor.
            pub fn get_primitive_flags(&self) -> i32 {
                self.primitive.get_primitive_flags()
            }
        }
    };
}
pub(crate) use primitive_handle;
