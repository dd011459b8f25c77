//! `OpticalAttributes` (our extension; Java 3D has no ray tracer): how a surface reflects
//! and transmits the rays of a recursive (Whitted) ray tracer. The lecture's
//!
//! ```text
//! I = I_local + k_r · I_reflected + k_t · I_transmitted
//! ```
//!
//! takes `k_r` (reflectivity), `k_t` (transmissivity) and the index of refraction `η` of the
//! material behind the surface (Snell's law `η₁ sin θ₁ = η₂ sin θ₂`) from here. The
//! defaults (0, 0, 1) make a surface show its local illumination only, so every scene
//! without this component ray traces as the rasterizer draws it; the rasterizer ignores the
//! component altogether.
//!
//! Values are refused, as Java 3D's IllegalArgumentException would refuse them: a
//! reflectivity or transmissivity outside [0, 1] or NaN, an index of refraction below 1
//! (vacuum), above 10 or NaN.

use crate::component::{Component, bits, component_capabilities};
use crate::error::{J3dError, Result};

/// The largest index of refraction accepted (diamond is 2.42; 10 leaves room for
/// experiments and keeps the numbers sane).
pub const MAX_INDEX_OF_REFRACTION: f32 = 10.0;

/// The fields of an [`OpticalAttributes`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OpticalValues {
    /// `k_r` ∈ [0, 1]: the weight of the mirror-reflected ray.
    pub reflectivity: f32,
    /// `k_t` ∈ [0, 1]: the weight of the refracted (transmitted) ray.
    pub transmissivity: f32,
    /// `η` ∈ [1, 10]: the index of refraction inside the surface (outside is air, 1).
    pub index_of_refraction: f32,
    /// Weight `k_r` and `k_t` by Schlick's approximation of the Fresnel reflectance.
    pub fresnel: bool,
}

impl Default for OpticalValues {
    fn default() -> Self {
        OpticalValues {
            reflectivity: 0.0,
            transmissivity: 0.0,
            index_of_refraction: 1.0,
            fresnel: false,
        }
    }
}

/// `OpticalAttributes`: reflectivity, transmissivity and index of refraction of a surface,
/// for the ray tracer (j3d_raytrace). A node component on an [`crate::Appearance`].
#[derive(Clone)]
pub struct OpticalAttributes(pub(crate) Component<OpticalValues>);
component_capabilities!(OpticalAttributes);

impl Default for OpticalAttributes {
    fn default() -> Self {
        Self::new()
    }
}

/// Checks a weight in [0, 1].
fn weight(name: &str, v: f32) -> Result<f32> {
    if (0.0..=1.0).contains(&v) {
        Ok(v)
    } else {
        Err(J3dError::IllegalArgument(format!(
            "{name} must lie in [0, 1], got {v}"
        )))
    }
}

/// Checks an index of refraction in [1, MAX_INDEX_OF_REFRACTION].
fn index(v: f32) -> Result<f32> {
    if (1.0..=MAX_INDEX_OF_REFRACTION).contains(&v) {
        Ok(v)
    } else {
        Err(J3dError::IllegalArgument(format!(
            "index of refraction must lie in [1, {MAX_INDEX_OF_REFRACTION}], got {v}"
        )))
    }
}

impl OpticalAttributes {
    /// `ALLOW_REFLECTIVITY_READ`.
    pub const ALLOW_REFLECTIVITY_READ: u32 = 0;
    /// `ALLOW_REFLECTIVITY_WRITE`.
    pub const ALLOW_REFLECTIVITY_WRITE: u32 = 1;
    /// `ALLOW_TRANSMISSIVITY_READ`.
    pub const ALLOW_TRANSMISSIVITY_READ: u32 = 2;
    /// `ALLOW_TRANSMISSIVITY_WRITE`.
    pub const ALLOW_TRANSMISSIVITY_WRITE: u32 = 3;
    /// `ALLOW_INDEX_OF_REFRACTION_READ`.
    pub const ALLOW_INDEX_OF_REFRACTION_READ: u32 = 4;
    /// `ALLOW_INDEX_OF_REFRACTION_WRITE`.
    pub const ALLOW_INDEX_OF_REFRACTION_WRITE: u32 = 5;
    /// `ALLOW_FRESNEL_READ`.
    pub const ALLOW_FRESNEL_READ: u32 = 6;
    /// `ALLOW_FRESNEL_WRITE`.
    pub const ALLOW_FRESNEL_WRITE: u32 = 7;

    /// `new OpticalAttributes()`: reflectivity 0, transmissivity 0, index 1, no Fresnel.
    pub fn new() -> Self {
        Self(Component::new(
            "OpticalAttributes",
            OpticalValues::default(),
            bits(&[0, 2, 4, 6]),
        ))
    }

    /// `new OpticalAttributes(float reflectivity, float transmissivity, float index)`.
    pub fn with_values(
        reflectivity: f32,
        transmissivity: f32,
        index_of_refraction: f32,
    ) -> Result<Self> {
        let o = Self::new();
        {
            let mut v = o.0.write_unchecked();
            v.reflectivity = weight("reflectivity", reflectivity)?;
            v.transmissivity = weight("transmissivity", transmissivity)?;
            v.index_of_refraction = index(index_of_refraction)?;
        }
        Ok(o)
    }

    /// A copy of the fields, without a capability check (for renderers).
    pub fn values(&self) -> OpticalValues {
        *self.0.read()
    }

    /// `setReflectivity(float)`: `k_r` in [0, 1].
    pub fn set_reflectivity(&self, r: f32) -> Result<()> {
        let r = weight("reflectivity", r)?;
        self.0
            .write_checked(Self::ALLOW_REFLECTIVITY_WRITE, "setReflectivity")?
            .reflectivity = r;
        Ok(())
    }

    /// `getReflectivity()`.
    pub fn get_reflectivity(&self) -> Result<f32> {
        Ok(self
            .0
            .read_checked(Self::ALLOW_REFLECTIVITY_READ, "getReflectivity")?
            .reflectivity)
    }

    /// `setTransmissivity(float)`: `k_t` in [0, 1].
    pub fn set_transmissivity(&self, t: f32) -> Result<()> {
        let t = weight("transmissivity", t)?;
        self.0
            .write_checked(Self::ALLOW_TRANSMISSIVITY_WRITE, "setTransmissivity")?
            .transmissivity = t;
        Ok(())
    }

    /// `getTransmissivity()`.
    pub fn get_transmissivity(&self) -> Result<f32> {
        Ok(self
            .0
            .read_checked(Self::ALLOW_TRANSMISSIVITY_READ, "getTransmissivity")?
            .transmissivity)
    }

    /// `setIndexOfRefraction(float)`: `η` in [1, 10].
    pub fn set_index_of_refraction(&self, n: f32) -> Result<()> {
        let n = index(n)?;
        self.0
            .write_checked(
                Self::ALLOW_INDEX_OF_REFRACTION_WRITE,
                "setIndexOfRefraction",
            )?
            .index_of_refraction = n;
        Ok(())
    }

    /// `getIndexOfRefraction()`.
    pub fn get_index_of_refraction(&self) -> Result<f32> {
        Ok(self
            .0
            .read_checked(Self::ALLOW_INDEX_OF_REFRACTION_READ, "getIndexOfRefraction")?
            .index_of_refraction)
    }

    /// `setFresnelEnable(boolean)`: weight the reflected and refracted rays by Schlick's
    /// Fresnel reflectance instead of the constant `k_r`, `k_t`.
    pub fn set_fresnel_enable(&self, on: bool) -> Result<()> {
        self.0
            .write_checked(Self::ALLOW_FRESNEL_WRITE, "setFresnelEnable")?
            .fresnel = on;
        Ok(())
    }

    /// `getFresnelEnable()`.
    pub fn get_fresnel_enable(&self) -> Result<bool> {
        Ok(self
            .0
            .read_checked(Self::ALLOW_FRESNEL_READ, "getFresnelEnable")?
            .fresnel)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_plain_local_lighting() {
        let v = OpticalAttributes::new().values();
        assert_eq!(
            (v.reflectivity, v.transmissivity, v.index_of_refraction),
            (0.0, 0.0, 1.0)
        );
        assert!(!v.fresnel);
    }

    #[test]
    fn out_of_range_values_are_refused() {
        assert!(OpticalAttributes::with_values(1.5, 0.0, 1.0).is_err());
        assert!(OpticalAttributes::with_values(0.0, f32::NAN, 1.0).is_err());
        assert!(OpticalAttributes::with_values(0.0, 0.0, 0.5).is_err());
        assert!(OpticalAttributes::with_values(0.0, 0.0, f32::NAN).is_err());
        let o = OpticalAttributes::with_values(0.2, 0.7, 1.5).unwrap();
        assert!(o.set_reflectivity(-0.1).is_err());
        assert_eq!(o.get_reflectivity().unwrap(), 0.2);
        assert_eq!(o.get_index_of_refraction().unwrap(), 1.5);
    }
}
