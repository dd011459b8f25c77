//! # j3d_core: `javax.media.j3d` and `javax.vecmath` in Rust
//!
//! The scene graph of Java 3D with its node components, written so that a Java 3D program
//! translates line for line:
//!
//! ```
//! use j3d_core::*;
//! # fn main() -> Result<()> {
//! let mut t = Transform3D::new();
//! t.rot_x(std::f64::consts::PI / 9.0);
//! let tg = TransformGroup::with_transform(&t)?;
//! let light = DirectionalLight::with_direction(Color3f::new(0.8, 0.8, 0.8), Vector3f::new(0.0, 4.0, -1.0))?;
//! light.set_influencing_bounds(Bounds::from(BoundingSphere::max()))?;
//! tg.add_child(&light)?;
//! # Ok(()) }
//! ```
//!
//! Java's exceptions are the variants of [`J3dError`]; Java's `null` is `None`.

pub mod appearance;
pub mod background;
pub mod behavior;
pub mod bounds;
pub mod collision;
pub mod coloring_attributes;
mod component;
pub mod cube_map;
pub mod error;
pub mod fog;
pub mod geometry;
pub mod groups;
pub mod inspect;
pub mod lights;
pub mod limits;
pub mod line_attributes;
pub mod material;
pub mod node;
pub mod optical_attributes;
pub mod point_attributes;
pub mod polygon_attributes;
pub mod rendering_attributes;
pub mod shadow_attributes;
pub mod shape;
pub mod sound;
pub mod tex_coord_generation;
pub mod texture;
pub mod transform3d;
pub mod transparency_attributes;
pub mod traverse;
pub mod universe;
pub mod vecmath;
pub mod view;

pub use appearance::*;
pub use background::*;
pub use behavior::*;
pub use bounds::*;
pub use coloring_attributes::*;
pub use component::MAX_PIXEL_WIDTH;
pub use cube_map::*;
pub use error::{J3dError, Result};
pub use fog::*;
pub use geometry::*;
pub use groups::*;
pub use lights::*;
pub use limits::{Budget, VertexReservation};
pub use line_attributes::*;
pub use material::*;
pub use node::{Node, WeakNode};
pub use optical_attributes::*;
pub use point_attributes::*;
pub use polygon_attributes::*;
pub use rendering_attributes::*;
pub use shadow_attributes::*;
pub use shape::*;
pub use sound::*;
pub use tex_coord_generation::*;
pub use texture::*;
pub use transform3d::Transform3D;
pub use transparency_attributes::*;
pub use universe::*;
pub use vecmath::*;
pub use view::*;
