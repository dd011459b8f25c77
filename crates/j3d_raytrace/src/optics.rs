//! The directions and weights of the secondary rays, as the lecture gives them:
//!
//! * mirror reflection `r = d − 2(d·n)n` ([`reflect`]);
//! * refraction by Snell's law `η₁ sin θ₁ = η₂ sin θ₂` ([`refract`]): with `η = η₁/η₂`,
//!   `cos θ₁ = −d·n` and `k = 1 − η²(1 − cos²θ₁)`, the refracted direction is
//!   `t = η·d + (η·cos θ₁ − √k)·n`; `k < 0` is total internal reflection (no refracted
//!   ray: beyond the critical angle `sin θ_c = η₂/η₁`);
//! * Schlick's approximation of the Fresnel reflectance ([`schlick`]):
//!   `F(θ) = F₀ + (1 − F₀)(1 − cos θ)⁵`, `F₀ = ((η₁ − η₂)/(η₁ + η₂))²`.
//!
//! `d` is the unit direction of the incoming ray and `n` the unit normal on the side the ray
//! comes from (`d·n < 0`).

use glam::Vec3;

/// The mirror direction of unit direction `d` at a surface with unit normal `n`.
#[inline]
pub fn reflect(d: Vec3, n: Vec3) -> Vec3 {
    d - 2.0 * d.dot(n) * n
}

/// The refracted direction of unit direction `d` entering, through a surface with unit
/// normal `n` facing the ray, from index `eta_from` into index `eta_to`; `None` for total
/// internal reflection.
#[inline]
pub fn refract(d: Vec3, n: Vec3, eta_from: f32, eta_to: f32) -> Option<Vec3> {
    let eta = eta_from / eta_to;
    let cos_i = (-d.dot(n)).clamp(-1.0, 1.0);
    let k = 1.0 - eta * eta * (1.0 - cos_i * cos_i);
    (k >= 0.0).then(|| (eta * d + (eta * cos_i - k.sqrt()) * n).normalize_or_zero())
}

/// Schlick's Fresnel reflectance for a ray meeting the surface at `cos_i = −d·n`, from
/// index `eta_from` into `eta_to`. Going into a thinner medium the angle inside the thinner
/// one counts (`cos θ_t`), and beyond the critical angle the reflectance is 1.
#[inline]
pub fn schlick(cos_i: f32, eta_from: f32, eta_to: f32) -> f32 {
    let f0 = ((eta_from - eta_to) / (eta_from + eta_to)).powi(2);
    let cos = if eta_from > eta_to {
        let sin2_t = (eta_from / eta_to).powi(2) * (1.0 - cos_i * cos_i);
        if sin2_t > 1.0 {
            return 1.0;
        }
        (1.0 - sin2_t).sqrt()
    } else {
        cos_i
    };
    f0 + (1.0 - f0) * (1.0 - cos.clamp(0.0, 1.0)).powi(5)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reflection_keeps_the_angle() {
        let d = Vec3::new(1.0, -1.0, 0.0).normalize();
        let r = reflect(d, Vec3::Y);
        assert!((r - Vec3::new(1.0, 1.0, 0.0).normalize()).length() < 1e-6);
    }

    #[test]
    fn refraction_follows_snell() {
        let theta1 = 40f32.to_radians();
        let d = Vec3::new(theta1.sin(), -theta1.cos(), 0.0);
        let t = refract(d, Vec3::Y, 1.0, 1.5).unwrap();
        let sin_t = t.x;
        assert!((sin_t - theta1.sin() / 1.5).abs() < 1e-6);
        assert!((t.length() - 1.0).abs() < 1e-6);
    }

    #[test]
    fn total_internal_reflection_beyond_the_critical_angle() {
        let critical = (1.0f32 / 1.5).asin();
        for (angle, tir) in [(critical - 0.01, false), (critical + 0.01, true)] {
            let d = Vec3::new(angle.sin(), -angle.cos(), 0.0);
            assert_eq!(
                refract(d, Vec3::Y, 1.5, 1.0).is_none(),
                tir,
                "angle {angle}"
            );
            assert_eq!(schlick(angle.cos(), 1.5, 1.0) == 1.0, tir);
        }
    }

    #[test]
    fn schlick_at_normal_incidence_is_f0() {
        assert!((schlick(1.0, 1.0, 1.5) - 0.04).abs() < 1e-6);
        assert!((schlick(0.0, 1.0, 1.5) - 1.0).abs() < 1e-6);
    }
}
