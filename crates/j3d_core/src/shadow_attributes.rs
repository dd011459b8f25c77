//! `ShadowAttributes` (our extension, not Java 3D): how a light casts shadows by the
//! lecture's two-pass z-buffer algorithm. Set on a DirectionalLight, SpotLight or PointLight
//! with `light.set_shadow(Some(&attributes))`; a light without one casts no shadow (unless
//! the renderer's global switch gives every light the defaults).
//!
//! * the **map size**: the shadow map is `size × size` texels (six faces of it for a point
//!   light), a power of two in [`ShadowAttributes::MIN_MAP_SIZE`]`..=`[`ShadowAttributes::MAX_MAP_SIZE`];
//! * the **depth bias**, in shadow-map texels: a point counts as lit while its depth from the
//!   light is at most the stored depth plus `texel · (constant + slope · tan θ)`, θ the angle
//!   between the normal and the light. Too little bias gives shadow acne (a lit surface
//!   shadowing itself in stripes), too much detaches shadows from their casters
//!   (peter-panning);
//! * the **filter**: one tap (hard edges), percentage-closer filtering over k×k taps, or
//!   Poisson-disk PCF (soft-looking edges from 16 scattered taps).

use crate::component::{Component, bits, component_capabilities};
use crate::error::{J3dError, Result};

/// How the shadow map is sampled.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ShadowFilter {
    /// One tap: the point is lit or not (hard, aliased edges).
    Hard,
    /// Percentage-closer filtering: the fraction of `k × k` neighbouring texels (k odd,
    /// 1..=9) whose depth test passes.
    Pcf(u32),
    /// Percentage-closer filtering over 16 Poisson-disk taps spread over `radius` texels
    /// (finite, in (0, 16]).
    Poisson(f32),
}

/// The fields of a [`ShadowAttributes`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShadowValues {
    /// Edge of the (square) shadow map in texels (default 1024).
    pub map_size: u32,
    /// Constant depth bias in texels (default 1.5).
    pub constant_bias: f32,
    /// Slope-scaled depth bias: texels per unit of tan θ (default 1.5).
    pub slope_bias: f32,
    /// The filter (default PCF 3×3).
    pub filter: ShadowFilter,
}

impl Default for ShadowValues {
    fn default() -> Self {
        ShadowValues {
            map_size: 1024,
            constant_bias: 1.5,
            slope_bias: 1.5,
            filter: ShadowFilter::Pcf(3),
        }
    }
}

/// How a light casts shadows (our extension, in the style of a Java 3D node component):
/// map size, depth bias, filter. See the module documentation and docs/shadows.md.
#[derive(Clone)]
pub struct ShadowAttributes(pub(crate) Component<ShadowValues>);
component_capabilities!(ShadowAttributes);

impl std::fmt::Debug for ShadowAttributes {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_tuple("ShadowAttributes")
            .field(&self.values())
            .finish()
    }
}

impl Default for ShadowAttributes {
    fn default() -> Self {
        Self::new()
    }
}

impl ShadowAttributes {
    /// `ALLOW_MAP_SIZE_READ`.
    pub const ALLOW_MAP_SIZE_READ: u32 = 0;
    /// `ALLOW_MAP_SIZE_WRITE`.
    pub const ALLOW_MAP_SIZE_WRITE: u32 = 1;
    /// `ALLOW_BIAS_READ`.
    pub const ALLOW_BIAS_READ: u32 = 2;
    /// `ALLOW_BIAS_WRITE`.
    pub const ALLOW_BIAS_WRITE: u32 = 3;
    /// `ALLOW_FILTER_READ`.
    pub const ALLOW_FILTER_READ: u32 = 4;
    /// `ALLOW_FILTER_WRITE`.
    pub const ALLOW_FILTER_WRITE: u32 = 5;
    /// The smallest map size accepted.
    pub const MIN_MAP_SIZE: u32 = 16;
    /// The largest map size accepted (a 8192² map of f32 depths is 256 MB). A point light's
    /// six cube faces are drawn at most 2048² each (the renderer warns when it reduces them).
    pub const MAX_MAP_SIZE: u32 = 8192;

    /// The defaults: a 1024² map, bias 1.5 + 1.5·tan θ texels, PCF 3×3.
    pub fn new() -> Self {
        Self(Component::new(
            "ShadowAttributes",
            ShadowValues::default(),
            bits(&[
                Self::ALLOW_MAP_SIZE_READ,
                Self::ALLOW_BIAS_READ,
                Self::ALLOW_FILTER_READ,
            ]),
        ))
    }

    /// Every field at once, each checked as its setter checks it.
    pub fn with_values(v: ShadowValues) -> Result<Self> {
        let s = Self::new();
        s.set_map_size(v.map_size)?;
        s.set_bias(v.constant_bias, v.slope_bias)?;
        s.set_filter(v.filter)?;
        Ok(s)
    }

    /// A copy of the fields, without a capability check (for renderers).
    pub fn values(&self) -> ShadowValues {
        *self.0.read()
    }

    /// `setMapSize(int)`: a power of two in 16..=8192; any other size is refused
    /// (IllegalArgument), never rounded.
    pub fn set_map_size(&self, size: u32) -> Result<()> {
        check_map_size(size)?;
        self.0
            .write_checked(Self::ALLOW_MAP_SIZE_WRITE, "setMapSize")?
            .map_size = size;
        Ok(())
    }

    /// `getMapSize()`.
    pub fn get_map_size(&self) -> Result<u32> {
        Ok(self
            .0
            .read_checked(Self::ALLOW_MAP_SIZE_READ, "getMapSize")?
            .map_size)
    }

    /// `setBias(constant, slope)`: the depth bias in texels, `constant + slope · tan θ`.
    /// Both finite and not negative, else IllegalArgument.
    pub fn set_bias(&self, constant: f32, slope: f32) -> Result<()> {
        for (v, what) in [(constant, "constant"), (slope, "slope-scaled")] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(J3dError::IllegalArgument(format!(
                    "ShadowAttributes.setBias: the {what} bias must be finite and not negative, got {v}"
                )));
            }
        }
        let mut w = self.0.write_checked(Self::ALLOW_BIAS_WRITE, "setBias")?;
        w.constant_bias = constant;
        w.slope_bias = slope;
        Ok(())
    }

    /// `getBias()`: (constant, slope).
    pub fn get_bias(&self) -> Result<(f32, f32)> {
        let v = self.0.read_checked(Self::ALLOW_BIAS_READ, "getBias")?;
        Ok((v.constant_bias, v.slope_bias))
    }

    /// `setFilter(filter)`: PCF with an odd kernel 1..=9, Poisson with a finite radius in
    /// (0, 16] texels; others are refused (IllegalArgument).
    pub fn set_filter(&self, filter: ShadowFilter) -> Result<()> {
        match filter {
            ShadowFilter::Pcf(k) if !(1..=9).contains(&k) || k % 2 == 0 => {
                return Err(J3dError::IllegalArgument(format!(
                    "ShadowAttributes.setFilter: a PCF kernel must be odd and 1..=9, got {k}"
                )));
            }
            ShadowFilter::Poisson(r) if !(r.is_finite() && r > 0.0 && r <= 16.0) => {
                return Err(J3dError::IllegalArgument(format!(
                    "ShadowAttributes.setFilter: a Poisson radius must be in (0, 16] texels, got {r}"
                )));
            }
            _ => {}
        }
        self.0
            .write_checked(Self::ALLOW_FILTER_WRITE, "setFilter")?
            .filter = filter;
        Ok(())
    }

    /// `getFilter()`.
    pub fn get_filter(&self) -> Result<ShadowFilter> {
        Ok(self
            .0
            .read_checked(Self::ALLOW_FILTER_READ, "getFilter")?
            .filter)
    }
}

/// Err(IllegalArgument) unless `size` is a power of two in
/// [`ShadowAttributes::MIN_MAP_SIZE`]`..=`[`ShadowAttributes::MAX_MAP_SIZE`].
pub fn check_map_size(size: u32) -> Result<()> {
    if size.is_power_of_two()
        && (ShadowAttributes::MIN_MAP_SIZE..=ShadowAttributes::MAX_MAP_SIZE).contains(&size)
    {
        Ok(())
    } else {
        Err(J3dError::IllegalArgument(format!(
            "ShadowAttributes.setMapSize: the map size must be a power of two in {}..={}, got {size}",
            ShadowAttributes::MIN_MAP_SIZE,
            ShadowAttributes::MAX_MAP_SIZE
        )))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_map_sizes_are_refused() {
        let s = ShadowAttributes::new();
        for bad in [0, 8, 1000, 16384, u32::MAX] {
            assert!(s.set_map_size(bad).is_err(), "{bad}");
        }
        s.set_map_size(2048).unwrap();
        assert_eq!(s.get_map_size().unwrap(), 2048);
    }

    #[test]
    fn bad_biases_and_filters_are_refused() {
        let s = ShadowAttributes::new();
        assert!(s.set_bias(f32::NAN, 1.0).is_err());
        assert!(s.set_bias(1.0, -0.5).is_err());
        assert!(s.set_bias(f32::INFINITY, 0.0).is_err());
        for bad in [
            ShadowFilter::Pcf(0),
            ShadowFilter::Pcf(4),
            ShadowFilter::Pcf(11),
            ShadowFilter::Poisson(0.0),
            ShadowFilter::Poisson(f32::NAN),
            ShadowFilter::Poisson(17.0),
        ] {
            assert!(s.set_filter(bad).is_err(), "{bad:?}");
        }
        assert_eq!(s.values(), ShadowValues::default());
        s.set_bias(0.0, 0.0).unwrap();
        s.set_filter(ShadowFilter::Poisson(2.5)).unwrap();
        assert_eq!(s.get_bias().unwrap(), (0.0, 0.0));
    }
}
