//! The lighting equation of Java 3D (OpenGL 1.x fixed function), evaluated in eye coordinates:
//!
//! ```text
//! I = Ke + Ka·min(1, ΣAmbient)
//!       + Σ_i att_i · spot_i · Lc_i · ( Kd·max(n·l_i, 0) + [n·l_i > 0] · Ks·max(n·h_i, 0)^shininess )
//! ```
//!
//! * `h_i = normalize(l_i + e)` is Blinn's halfway vector; `e = (0, 0, 1)` for the infinite
//!   viewer Java 3D uses by default, or the unit vector to the eye with local eye lighting.
//! * `att_i = 1/(kc + kl·d + kq·d²)` for point and spot lights (1 for directional lights).
//! * `spot_i = max(−l_i·D, 0)^concentration` inside the cone, 0 outside.
//!
//! The lecture's variants are options: the reflection-vector specular `(r·v)^n` with
//! `r = 2(n·l)n − l`, and the attenuation clamp `min(att, 1)`.
//!
//! The same function serves per-vertex lighting (Gouraud, flat), per-pixel lighting (Phong)
//! and the term-by-term breakdown a pixel probe shows, so there is exactly one place where
//! the equation lives.

use glam::{Vec3, Vec4};

/// Which specular model to use.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum SpecularModel {
    /// Blinn's halfway vector: `(n·h)^n` (Java 3D and OpenGL).
    #[default]
    HalfVector,
    /// Phong's reflection vector, as in the lecture: `(r·v)^n`, `r = 2(n·l)n − l`.
    Reflection,
}

/// Switches of the lighting equation that Java 3D fixes and the lecture varies.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LightingOptions {
    /// The specular model.
    pub specular: SpecularModel,
    /// Clamp the attenuation factor to at most 1 (the lecture's `min(1/(c1+c2·d+c3·d²), 1)`).
    pub clamp_attenuation: bool,
    /// Local viewer: `e` points from the surface to the eye instead of along +Z.
    pub local_viewer: bool,
}

/// A light moved to eye coordinates, ready for the equation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EyeLight {
    /// The light colour `Lc`.
    pub color: Vec3,
    /// What kind of light, with its eye-space geometry.
    pub kind: EyeLightKind,
}

/// The eye-space geometry of a non-ambient light.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum EyeLightKind {
    /// A directional light: the unit vector towards the light (−direction).
    Directional {
        /// Unit vector from the surface towards the light.
        to_light: Vec3,
    },
    /// A point or spot light.
    Positional {
        /// Eye-space position.
        position: Vec3,
        /// (kc, kl, kq) with kl, kq already divided by the light's scale to the eye (so that
        /// distances count in the light's own units, as Java 3D arranges).
        attenuation: Vec3,
        /// The spot cone, if any.
        spot: Option<SpotCone>,
    },
}

/// A spot light's cone in eye coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpotCone {
    /// Unit axis of the cone.
    pub direction: Vec3,
    /// Cosine of the half-angle; a direction inside the cone has `−l·D ≥ cos_cutoff`.
    pub cos_cutoff: f32,
    /// The spot exponent (concentration).
    pub exponent: f32,
}

/// The reflection coefficients of a surface point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfaceMaterial {
    /// Ke.
    pub emissive: Vec3,
    /// Ka.
    pub ambient: Vec3,
    /// Kd.
    pub diffuse: Vec3,
    /// Ks.
    pub specular: Vec3,
    /// The shininess exponent.
    pub shininess: f32,
}

impl SurfaceMaterial {
    /// The material a lit vertex starts from when the geometry has per-vertex colours
    /// (OpenGL's GL_COLOR_MATERIAL): the vertex colour `c` takes the place of the material
    /// colour that `color_target` (Material's AMBIENT, EMISSIVE, DIFFUSE, SPECULAR or
    /// AMBIENT_AND_DIFFUSE) names. Without a vertex colour the material is unchanged.
    #[inline]
    pub fn with_vertex_color(mut self, color_target: i32, c: Option<Vec4>) -> SurfaceMaterial {
        use j3d_core::Material as M;
        if let Some(c) = c {
            let c = c.truncate();
            match color_target {
                M::AMBIENT => self.ambient = c,
                M::EMISSIVE => self.emissive = c,
                M::SPECULAR => self.specular = c,
                M::AMBIENT_AND_DIFFUSE => {
                    self.ambient = c;
                    self.diffuse = c;
                }
                _ => self.diffuse = c,
            }
        }
        self
    }
}

/// One light's share of the colour at a point, for explaining a pixel.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightTerm {
    /// Unit vector towards the light.
    pub l: Vec3,
    /// The vector the specular term uses: h (halfway) or r (reflection).
    pub specular_vector: Vec3,
    /// n·l before clamping.
    pub n_dot_l: f32,
    /// The attenuation factor (1 for directional lights).
    pub attenuation: f32,
    /// The spot factor (1 outside spot lights, 0 outside the cone).
    pub spot: f32,
    /// `att·spot·Lc·Kd·max(n·l, 0)`.
    pub diffuse: Vec3,
    /// `att·spot·Lc·Ks·(…)^n`, or zero when n·l ≤ 0.
    pub specular: Vec3,
}

/// The colour at a point in OpenGL's two parts. With `GL_SEPARATE_SPECULAR_COLOR`, which
/// Java 3D switches on, the primary colour (emissive + ambient + diffuse) and the secondary
/// colour (specular) are clamped and interpolated **separately** and added per fragment
/// (after texturing), so a highlight on a saturated surface differs from clamping the sum
/// at the vertices.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Illumination {
    /// Emissive + ambient + diffuse terms.
    pub primary: Vec3,
    /// Specular terms.
    pub specular: Vec3,
}

impl Illumination {
    /// Both parts clamped to [0, 1], as OpenGL clamps vertex colours.
    pub fn clamped(self) -> Illumination {
        Illumination {
            primary: self.primary.clamp(Vec3::ZERO, Vec3::ONE),
            specular: self.specular.clamp(Vec3::ZERO, Vec3::ONE),
        }
    }

    /// The fragment colour: the clamped sum.
    pub fn total(self) -> Vec3 {
        (self.primary + self.specular).clamp(Vec3::ZERO, Vec3::ONE)
    }
}

/// `cos^n` for the highlight. Whole exponents (the usual case) use repeated multiplication,
/// which is several times faster than `powf` and agrees with it to a few units in the last
/// place.
#[inline]
pub fn shine(cos: f32, n: f32) -> f32 {
    if n.fract() == 0.0 && (0.0..=128.0).contains(&n) {
        cos.powi(n as i32)
    } else {
        cos.powf(n)
    }
}

/// Evaluates the equation at eye-space point `p` with unit normal `n` (not clamped: the
/// caller clamps, as OpenGL does). `each` sees every light's term; pass `|_, _| {}` when
/// only the sum is wanted (it compiles away).
#[inline]
pub fn illuminate(
    m: &SurfaceMaterial,
    ambient_sum: Vec3,
    lights: &[EyeLight],
    n: Vec3,
    p: Vec3,
    opts: &LightingOptions,
    each: impl FnMut(usize, &LightTerm),
) -> Illumination {
    let e = if opts.local_viewer {
        (-p).normalize_or_zero()
    } else {
        Vec3::Z
    };
    let at = SurfacePoint { p, n, e };
    illuminate_shadowed(m, ambient_sum, lights, &at, opts, |_, _, _| 1.0, each)
}

/// A point being lit, as a ray tracer meets it: position, unit normal and the unit vector
/// `e` towards the viewer (for a reflected or refracted ray, back along that ray).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfacePoint {
    /// Eye-space position.
    pub p: Vec3,
    /// Unit normal.
    pub n: Vec3,
    /// Unit vector towards the viewer.
    pub e: Vec3,
}

/// The illumination equation with the lecture's shadow factor `S_j` per light:
///
/// ```text
/// I = Ke + Ka·min(1, ΣAmbient) + Σ_j S_j · att_j · spot_j · Lc_j · (diffuse_j + specular_j)
/// ```
///
/// `shadow(j, l, d)` gives `S_j` for light `j` seen in unit direction `l` at distance `d`
/// (infinite for a directional light); it is asked only for a light that would light the
/// point (`n·l > 0` and inside its cone), so a ray tracer casts no shadow ray in vain.
/// [`illuminate`] is this with `S_j = 1` and the viewer of [`LightingOptions`].
#[inline]
pub fn illuminate_shadowed(
    m: &SurfaceMaterial,
    ambient_sum: Vec3,
    lights: &[EyeLight],
    at: &SurfacePoint,
    opts: &LightingOptions,
    mut shadow: impl FnMut(usize, Vec3, f32) -> f32,
    mut each: impl FnMut(usize, &LightTerm),
) -> Illumination {
    let SurfacePoint { p, n, e } = *at;
    let mut c = Illumination {
        primary: m.emissive + m.ambient * ambient_sum.min(Vec3::ONE),
        specular: Vec3::ZERO,
    };
    for (i, light) in lights.iter().enumerate() {
        let (l, distance, attenuation, spot) = match light.kind {
            EyeLightKind::Directional { to_light } => (to_light, f32::INFINITY, 1.0, 1.0),
            EyeLightKind::Positional {
                position,
                attenuation: k,
                spot,
            } => {
                let to = position - p;
                let d = to.length();
                let l = if d > 0.0 { to / d } else { Vec3::ZERO };
                let mut att = 1.0 / (k.x + k.y * d + k.z * d * d);
                if opts.clamp_attenuation {
                    att = att.min(1.0);
                }
                let spot = match spot {
                    None => 1.0,
                    Some(cone) => {
                        let cos = (-l).dot(cone.direction);
                        if cos >= cone.cos_cutoff {
                            cos.max(0.0).powf(cone.exponent)
                        } else {
                            0.0
                        }
                    }
                };
                (l, d, att, spot)
            }
        };
        let n_dot_l = n.dot(l);
        let mut scale = attenuation * spot;
        let lit = !attenuation.is_finite() || (n_dot_l > 0.0 && scale > 0.0);
        let s_j = if lit { shadow(i, l, distance) } else { 1.0 };
        if s_j != 1.0 {
            scale *= s_j;
        }
        let mut term = LightTerm {
            l,
            specular_vector: Vec3::ZERO,
            n_dot_l,
            attenuation,
            spot,
            diffuse: Vec3::ZERO,
            specular: Vec3::ZERO,
        };
        if s_j <= 0.0 {
            // In the shadow of another surface: the light adds nothing.
        } else if !attenuation.is_finite() {
            // Attenuation (0, 0, 0), or a denominator that reaches 0: OpenGL multiplies by
            // +∞ (and 0·∞), and real Java 3D on Mesa shows every point the light reaches as
            // white (ZeroAttenuation reference). The saturated term reproduces that.
            term.diffuse = Vec3::ONE;
            c.primary += term.diffuse;
        } else if n_dot_l > 0.0 && scale > 0.0 {
            term.diffuse = light.color * m.diffuse * (n_dot_l * scale);
            let (v, cos) = match opts.specular {
                SpecularModel::HalfVector => {
                    let h = (l + e).normalize_or_zero();
                    (h, n.dot(h))
                }
                SpecularModel::Reflection => {
                    let r = 2.0 * n_dot_l * n - l;
                    (r, r.dot(e))
                }
            };
            term.specular_vector = v;
            if cos > 0.0 && m.specular != Vec3::ZERO {
                term.specular = light.color * m.specular * (shine(cos, m.shininess) * scale);
            } else if m.shininess == 0.0 && m.specular != Vec3::ZERO {
                // 0⁰ = 1: with shininess 0 every lit point gets the whole specular colour.
                term.specular = light.color * m.specular * scale;
            }
            c.primary += term.diffuse;
            c.specular += term.specular;
        }
        each(i, &term);
    }
    c
}

#[cfg(test)]
mod tests {
    use super::*;

    fn white_diffuse() -> SurfaceMaterial {
        SurfaceMaterial {
            emissive: Vec3::ZERO,
            ambient: Vec3::ZERO,
            diffuse: Vec3::splat(0.8),
            specular: Vec3::ZERO,
            shininess: 1.0,
        }
    }

    #[test]
    fn directional_diffuse_follows_lambert() {
        let l = Vec3::ONE.normalize();
        let lights = [EyeLight {
            color: Vec3::ONE,
            kind: EyeLightKind::Directional { to_light: l },
        }];
        let c = illuminate(
            &white_diffuse(),
            Vec3::ZERO,
            &lights,
            Vec3::Z,
            Vec3::ZERO,
            &LightingOptions::default(),
            |_, _| {},
        )
        .total();
        assert!((c.x - 0.8 * 0.577_350_3).abs() < 1e-6);
    }

    #[test]
    fn ambient_sum_is_clamped_before_ka() {
        let m = SurfaceMaterial {
            ambient: Vec3::splat(0.5),
            ..white_diffuse()
        };
        let c = illuminate(
            &m,
            Vec3::splat(3.0),
            &[],
            Vec3::Z,
            Vec3::ZERO,
            &LightingOptions::default(),
            |_, _| {},
        )
        .total();
        assert_eq!(c, Vec3::splat(0.5));
    }

    #[test]
    fn outside_the_cone_is_dark() {
        let spot = SpotCone {
            direction: Vec3::new(0.0, 0.0, -1.0),
            cos_cutoff: (0.1f32).cos(),
            exponent: 0.0,
        };
        let lights = [EyeLight {
            color: Vec3::ONE,
            kind: EyeLightKind::Positional {
                position: Vec3::new(0.0, 0.0, 1.0),
                attenuation: Vec3::X,
                spot: Some(spot),
            },
        }];
        let inside = illuminate(
            &white_diffuse(),
            Vec3::ZERO,
            &lights,
            Vec3::Z,
            Vec3::ZERO,
            &LightingOptions::default(),
            |_, _| {},
        )
        .total();
        let outside = illuminate(
            &white_diffuse(),
            Vec3::ZERO,
            &lights,
            Vec3::Z,
            Vec3::new(0.5, 0.0, 0.0),
            &LightingOptions::default(),
            |_, _| {},
        )
        .total();
        assert!((inside.x - 0.8).abs() < 1e-6);
        assert_eq!(outside, Vec3::ZERO);
    }
}
