//! `javax.media.j3d.Shape3D`: a leaf that draws geometry with an appearance.

use crate::appearance::Appearance;
use crate::bounds::BoundingBox;
use crate::error::Result;
use crate::geometry::GeometryArray;
use crate::node::{
    Mark, Node, NodeKind, ShapeData, check_cap_state, mark_shape_components, node_handle,
};

node_handle!(
    /// `javax.media.j3d.Shape3D`.
    Shape3D
);

impl Default for Shape3D {
    fn default() -> Self {
        Self::new(None, None)
    }
}

impl Shape3D {
    /// `ALLOW_GEOMETRY_READ`.
    pub const ALLOW_GEOMETRY_READ: u32 = 12;
    /// `ALLOW_GEOMETRY_WRITE`.
    pub const ALLOW_GEOMETRY_WRITE: u32 = 13;
    /// `ALLOW_APPEARANCE_READ`.
    pub const ALLOW_APPEARANCE_READ: u32 = 14;
    /// `ALLOW_APPEARANCE_WRITE`.
    pub const ALLOW_APPEARANCE_WRITE: u32 = 15;

    /// `new Shape3D(Geometry, Appearance)`; either may be `None` (Java's null).
    pub fn new(geometry: Option<GeometryArray>, appearance: Option<Appearance>) -> Self {
        Shape3D(Node::create(
            "Shape3D",
            NodeKind::Shape(ShapeData {
                geometries: geometry.into_iter().collect(),
                appearance,
            }),
            (1 << 12) | (1 << 14) | (1 << 16) | (1 << 18),
        ))
    }

    /// `new Shape3D(Geometry)`.
    pub fn with_geometry(geometry: GeometryArray) -> Self {
        Self::new(Some(geometry), None)
    }

    fn with_data<R>(&self, f: impl FnOnce(&ShapeData) -> R) -> R {
        match &self.0.0.state.read().kind {
            NodeKind::Shape(s) => f(s),
            _ => unreachable!("a Shape3D handle always holds a shape"),
        }
    }

    fn update(&self, bit: u32, method: &str, f: impl FnOnce(&mut ShapeData)) -> Result<()> {
        let mut s = self.0.0.state.write();
        check_cap_state(&s, "Shape3D", bit, method)?;
        let live = s.live;
        if let NodeKind::Shape(sh) = &mut s.kind {
            // A live shape stops using its old components and starts using the new ones.
            if live {
                mark_shape_components(sh, Mark::NotLive);
            }
            f(sh);
            if live {
                mark_shape_components(sh, Mark::Live);
            }
        }
        Ok(())
    }

    /// `setAppearance(Appearance)`.
    pub fn set_appearance(&self, app: Option<Appearance>) -> Result<()> {
        self.update(Self::ALLOW_APPEARANCE_WRITE, "setAppearance", |s| {
            s.appearance = app
        })
    }

    /// `getAppearance()`.
    pub fn get_appearance(&self) -> Result<Option<Appearance>> {
        self.0
            .check_cap(Self::ALLOW_APPEARANCE_READ, "getAppearance")?;
        Ok(self.appearance_unchecked())
    }

    /// The appearance without a capability check (for renderers).
    pub fn appearance_unchecked(&self) -> Option<Appearance> {
        self.with_data(|s| s.appearance.clone())
    }

    /// `setGeometry(Geometry)`: replaces the geometry list by this one geometry.
    pub fn set_geometry(&self, g: Option<GeometryArray>) -> Result<()> {
        self.update(Self::ALLOW_GEOMETRY_WRITE, "setGeometry", |s| {
            s.geometries = g.into_iter().collect()
        })
    }

    /// `addGeometry(Geometry)`.
    pub fn add_geometry(&self, g: GeometryArray) -> Result<()> {
        self.update(Self::ALLOW_GEOMETRY_WRITE, "addGeometry", |s| {
            s.geometries.push(g)
        })
    }

    /// `getGeometry()`: the first geometry.
    pub fn get_geometry(&self) -> Result<Option<GeometryArray>> {
        self.0.check_cap(Self::ALLOW_GEOMETRY_READ, "getGeometry")?;
        Ok(self.geometries_unchecked().into_iter().next())
    }

    /// Every geometry, without a capability check (for renderers).
    pub fn geometries_unchecked(&self) -> Vec<GeometryArray> {
        self.with_data(|s| s.geometries.clone())
    }

    /// `cloneTree()` of a leaf: a new Shape3D, not in any graph, that shares this one's
    /// geometry and appearance (Java's default for node components).
    pub fn clone_tree(&self) -> Shape3D {
        let (geometries, appearance) =
            self.with_data(|s| (s.geometries.clone(), s.appearance.clone()));
        let copy = Shape3D::new(None, appearance);
        if let NodeKind::Shape(sh) = &mut copy.0.0.state.write().kind {
            sh.geometries = geometries;
        }
        copy
    }

    /// The automatically computed local bounds: the box around all geometry.
    pub fn local_bounds(&self) -> BoundingBox {
        let mut b = BoundingBox::empty();
        for g in self.geometries_unchecked() {
            b.combine(&g.bounds());
        }
        b
    }
}
