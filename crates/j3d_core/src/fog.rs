//! Fog: `LinearFog` and `ExponentialFog` (javax.media.j3d.Fog and its subclasses).
//!
//! The blend factor `f` mixes a fragment's colour `C` with the fog colour:
//! `C' = f·C + (1 − f)·fog colour`, with
//! * linear fog: `f = (back − z)/(back − front)`,
//! * exponential fog: `f = e^(−density·z)`,
//!
//! clamped to [0, 1], where z is the fragment's eye-space depth in the fog node's local
//! units (Java 3D 1.6, and what Java 3D 1.5.2 measurably does; the renderer can use the
//! older physical metres instead). Like lights, a fog acts only inside its influencing
//! bounds, which default to `None`: nothing.

use crate::background::BoundingLeaf;
use crate::bounds::Bounds;
use crate::component::check_color;
use crate::error::{J3dError, Result};
use crate::node::{Node, NodeKind, WeakNode, check_cap_state, node_handle};
use crate::vecmath::Color3f;

/// The two fog laws.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum FogKind {
    /// `f = (back − z)/(back − front)`.
    Linear {
        /// Distance where the fog starts (default 0.1).
        front: f64,
        /// Distance where only fog remains (default 1.0).
        back: f64,
    },
    /// `f = e^(−density·z)`.
    Exponential {
        /// Density (default 1.0).
        density: f32,
    },
}

impl FogKind {
    /// The blend factor at eye-space depth `z`, clamped to [0, 1] (1: no fog).
    pub fn factor(&self, z: f32) -> f32 {
        let f = match *self {
            FogKind::Linear { front, back } => {
                let (front, back) = (front as f32, back as f32);
                if back == front {
                    if z < back { 1.0 } else { 0.0 }
                } else {
                    (back - z) / (back - front)
                }
            }
            FogKind::Exponential { density } => (-density * z).exp(),
        };
        f.clamp(0.0, 1.0)
    }
}

/// Everything a fog holds.
#[derive(Clone, Debug)]
pub struct FogValues {
    /// The fog colour (default black).
    pub color: Color3f,
    /// The law and its parameters.
    pub kind: FogKind,
    /// Influencing bounds in local coordinates (`None`: no effect).
    pub influencing_bounds: Option<Bounds>,
    /// Influencing bounding leaf (overrides the bounds).
    pub influencing_bounding_leaf: Option<BoundingLeaf>,
    /// Scoped groups; empty means every shape in the bounds.
    /// Weak, as Java's garbage collector would have it: a light is often a child of the very
    /// group it is scoped to, and a strong reference would keep that subgraph alive forever;
    /// a scoped group that no longer exists reaches no shape.
    pub scopes: Vec<WeakNode>,
}

node_handle!(
    /// `javax.media.j3d.Fog`: the common setters of LinearFog and ExponentialFog.
    Fog
);

impl Fog {
    /// `ALLOW_INFLUENCING_BOUNDS_WRITE`.
    pub const ALLOW_INFLUENCING_BOUNDS_WRITE: u32 = 13;
    /// `ALLOW_COLOR_WRITE`.
    pub const ALLOW_COLOR_WRITE: u32 = 15;
    /// `ALLOW_SCOPE_WRITE`.
    pub const ALLOW_SCOPE_WRITE: u32 = 17;

    fn create(class: &'static str, color: Color3f, kind: FogKind) -> Result<Fog> {
        let color = check_color(color, "fog colour")?;
        Ok(Fog(Node::create(
            class,
            NodeKind::Fog(FogValues {
                color,
                kind,
                influencing_bounds: None,
                influencing_bounding_leaf: None,
                scopes: Vec::new(),
            }),
            (1 << 12) | (1 << 14) | (1 << 16) | (1 << 18),
        )))
    }

    /// Everything the fog holds, without a capability check (for renderers).
    pub fn values(&self) -> FogValues {
        match &self.0.0.state.read().kind {
            NodeKind::Fog(f) => f.clone(),
            _ => unreachable!("a fog handle always holds a fog"),
        }
    }

    fn update(&self, bit: u32, method: &str, f: impl FnOnce(&mut FogValues)) -> Result<()> {
        let mut s = self.0.0.state.write();
        check_cap_state(&s, self.0.0.class, bit, method)?;
        if let NodeKind::Fog(v) = &mut s.kind {
            f(v);
        }
        Ok(())
    }

    /// `setInfluencingBounds(Bounds)`.
    pub fn set_influencing_bounds(&self, b: impl Into<Option<Bounds>>) -> Result<()> {
        let b = b.into();
        self.update(
            Self::ALLOW_INFLUENCING_BOUNDS_WRITE,
            "setInfluencingBounds",
            |v| v.influencing_bounds = b,
        )
    }

    /// `setInfluencingBoundingLeaf(BoundingLeaf)`.
    pub fn set_influencing_bounding_leaf(&self, leaf: Option<&BoundingLeaf>) -> Result<()> {
        let leaf = leaf.cloned();
        self.update(
            Self::ALLOW_INFLUENCING_BOUNDS_WRITE,
            "setInfluencingBoundingLeaf",
            |v| v.influencing_bounding_leaf = leaf,
        )
    }

    /// `setColor(Color3f)`.
    pub fn set_color(&self, c: Color3f) -> Result<()> {
        let c = check_color(c, "fog colour")?;
        self.update(Self::ALLOW_COLOR_WRITE, "setColor", |v| v.color = c)
    }

    /// `addScope(Group)`: limits the fog to shapes under the scoped groups (and in its
    /// bounds).
    pub fn add_scope(&self, g: &impl AsRef<Node>) -> Result<()> {
        let g = WeakNode::new(g.as_ref());
        self.update(Self::ALLOW_SCOPE_WRITE, "addScope", |v| v.scopes.push(g))
    }

    /// `removeAllScopes()`.
    pub fn remove_all_scopes(&self) -> Result<()> {
        self.update(Self::ALLOW_SCOPE_WRITE, "removeAllScopes", |v| {
            v.scopes.clear()
        })
    }

    /// `numScopes()`.
    pub fn num_scopes(&self) -> usize {
        self.values().scopes.len()
    }
}

/// The check of a linear fog's distances: finite, and within single precision, which the
/// renderer computes the fog in, together with their difference (beyond it the blend factor
/// is NaN and the fragments turn to the fog colour).
fn check_distances(front: f64, back: f64) -> Result<FogKind> {
    for (what, d) in [("front distance", front), ("back distance", back)] {
        if !d.is_finite() {
            return Err(J3dError::IllegalArgument(format!(
                "LinearFog: {what} must be finite, got {d:?}"
            )));
        }
        if !(d as f32).is_finite() {
            return Err(J3dError::IllegalArgument(format!(
                "LinearFog: {what} {d:?} is beyond single precision (±{:e}), which the fog is computed in",
                f32::MAX
            )));
        }
    }
    if !(back as f32 - front as f32).is_finite() {
        return Err(J3dError::IllegalArgument(format!(
            "LinearFog: front distance {front:?} and back distance {back:?} are too far apart for single precision, which the fog is computed in"
        )));
    }
    Ok(FogKind::Linear { front, back })
}

/// `javax.media.j3d.LinearFog`.
pub struct LinearFog;

/// `javax.media.j3d.ExponentialFog`.
pub struct ExponentialFog;

// Both Java subclasses are one Fog handle here, so their constructors return that.
#[allow(clippy::new_ret_no_self)]
impl LinearFog {
    /// `new LinearFog()`: black, front 0.1, back 1.0.
    pub fn new() -> Fog {
        Self::with_distances(Color3f::ZERO, 0.1, 1.0).expect("valid defaults")
    }

    /// `new LinearFog(Color3f color)`.
    pub fn with_color(color: Color3f) -> Result<Fog> {
        Self::with_distances(color, 0.1, 1.0)
    }

    /// `new LinearFog(Color3f color, double frontDistance, double backDistance)`: the
    /// distances must be finite in single precision, and so must their difference.
    pub fn with_distances(color: Color3f, front: f64, back: f64) -> Result<Fog> {
        Fog::create("LinearFog", color, check_distances(front, back)?)
    }
}

#[allow(clippy::new_ret_no_self)]
impl ExponentialFog {
    /// `new ExponentialFog()`: black, density 1.
    pub fn new() -> Fog {
        Self::with_density(Color3f::ZERO, 1.0).expect("valid defaults")
    }

    /// `new ExponentialFog(Color3f color)`.
    pub fn with_color(color: Color3f) -> Result<Fog> {
        Self::with_density(color, 1.0)
    }

    /// `new ExponentialFog(Color3f color, float density)`: the density must be finite and not
    /// negative.
    pub fn with_density(color: Color3f, density: f32) -> Result<Fog> {
        if !(density.is_finite() && density >= 0.0) {
            return Err(J3dError::IllegalArgument(format!(
                "fog density must be finite and not negative, got {density}"
            )));
        }
        Fog::create("ExponentialFog", color, FogKind::Exponential { density })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn factors_at_known_distances() {
        // LECTURES.md finding 3: linear 0.1 / 4.0 at depth 1.414 gives 0.6374 → grey 0.5 + 0.5·f.
        let lin = FogKind::Linear {
            front: 0.1,
            back: 4.0,
        };
        assert!((lin.factor(1.414) - (4.0 - 1.414) / 3.9).abs() < 1e-6);
        assert_eq!(lin.factor(0.05), 1.0);
        assert_eq!(lin.factor(9.0), 0.0);
        let exp = FogKind::Exponential { density: 0.5 };
        assert!((exp.factor(2.0) - (-1.0f32).exp()).abs() < 1e-6);
    }
}
