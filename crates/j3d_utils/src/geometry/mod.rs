//! `com.sun.j3d.utils.geometry`: the primitives Box, Sphere, Cylinder, Cone and ColorCube,
//! and GeometryInfo with NormalGenerator.
//!
//! The primitives are tessellated exactly as Java 3D 1.5.2 tessellates them (same vertex
//! order, strip layout and single-precision values), checked against OBJ dumps of the real
//! Java 3D. Each is a group node (it dereferences to [`j3d_core::Group`]) whose children are
//! its Shape3D parts:
//!
//! ```
//! use j3d_core::*;
//! use j3d_utils::geometry::{Primitive, Sphere};
//! # fn main() -> Result<()> {
//! let tg = TransformGroup::new();
//! let sphere = Sphere::with_flags(0.5, Primitive::GENERATE_NORMALS, None)?;
//! tg.add_child(&sphere)?;
//! assert_eq!(sphere.get_num_triangles(), 128);
//! # Ok(()) }
//! ```
//!
//! Unlike Java 3D there is no static geometry cache: every primitive gets its own
//! `GeometryArray` (see [`Primitive`]).

mod box_shape;
mod color_cube;
mod cone;
mod cylinder;
mod geom_buffer;
mod geometry_info;
mod normal_generator;
mod primitive;
mod quadrics;
mod sphere;
pub mod triangulate;

pub use box_shape::{Box, BoxShape};
pub use color_cube::ColorCube;
pub use cone::Cone;
pub use cylinder::Cylinder;
pub use geometry_info::GeometryInfo;
pub use normal_generator::NormalGenerator;
pub use primitive::Primitive;
pub use sphere::Sphere;
