//! The illumination equation of [`lighting`](super::lighting) for [`LANES`] points at once,
//! light by light, as a struct of arrays the compiler turns into SIMD instructions. It is
//! the same equation with the same floating-point operations in the same order as
//! [`illuminate_shadowed`](super::lighting::illuminate_shadowed) (so every pixel is byte for
//! byte what the one-point version gives), for the common case [`LaneLighting::new`]
//! accepts: Blinn's halfway vector with the infinite viewer, no shadow on the shape and a
//! material that does not vary per point. Per-pixel shading (forward and deferred) shades
//! its fragments in batches through it; one point at a time, the chains of square roots and
//! divisions of one light wait on each other, eight points side by side keep the units busy.

use super::lighting::{
    EyeLight, EyeLightKind, LightingOptions, SpecularModel, SurfaceMaterial, shine,
};
use glam::Vec3;

/// Points per batch: one AVX register of f32, two SSE registers.
pub const LANES: usize = 8;

/// One f32 per lane.
type Lane = [f32; LANES];

/// A batch of eye-space points with their unit normals, component by component.
#[derive(Clone, Copy, Debug, Default)]
pub struct LanePoints {
    /// Positions: x, y and z of every lane.
    pub p: [Lane; 3],
    /// Unit normals: x, y and z of every lane.
    pub n: [Lane; 3],
}

impl LanePoints {
    /// Puts point `p` with normal `n` in lane `j`.
    #[inline]
    pub fn set(&mut self, j: usize, p: Vec3, n: Vec3) {
        for (c, (pc, nc)) in self.p.iter_mut().zip(self.n.iter_mut()).enumerate() {
            pc[j] = p[c];
            nc[j] = n[c];
        }
    }
}

/// The equation's inputs that are the same for every point of a shape: its material, the
/// ambient sum, its lights and the options.
#[derive(Clone, Copy, Debug)]
pub struct LaneLighting<'a> {
    material: SurfaceMaterial,
    ambient_sum: Vec3,
    lights: &'a [EyeLight],
    clamp_attenuation: bool,
}

impl<'a> LaneLighting<'a> {
    /// The lane-wise equation for material `m`, or `None` where it does not apply (the
    /// reflection-vector specular or local eye lighting: then the one-point version runs).
    pub fn new(
        m: SurfaceMaterial,
        ambient_sum: Vec3,
        lights: &'a [EyeLight],
        opts: &LightingOptions,
    ) -> Option<LaneLighting<'a>> {
        (opts.specular == SpecularModel::HalfVector && !opts.local_viewer).then_some(LaneLighting {
            material: m,
            ambient_sum,
            lights,
            clamp_attenuation: opts.clamp_attenuation,
        })
    }

    /// The clamped colour `(primary + specular)` clamped to [0, 1] (what
    /// [`Illumination::total`](super::lighting::Illumination::total) gives) at every lane
    /// of `pts`: eight lanes per instruction where the CPU has AVX2, four otherwise.
    pub fn total(&self, pts: &LanePoints) -> [Lane; 3] {
        #[cfg(target_arch = "x86_64")]
        if std::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has AVX2, what total_avx2 is compiled for.
            return unsafe { self.total_avx2(pts) };
        }
        self.total_lanes(pts)
    }

    /// [`LaneLighting::total`] compiled for AVX2 (without FMA: the same roundings).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn total_avx2(&self, pts: &LanePoints) -> [Lane; 3] {
        self.total_lanes(pts)
    }

    /// The equation lane by lane: each loop over the lanes is straight-line arithmetic and
    /// selects, which the compiler vectorises.
    #[inline(always)]
    fn total_lanes(&self, pts: &LanePoints) -> [Lane; 3] {
        let m = &self.material;
        let base = m.emissive + m.ambient * self.ambient_sum.min(Vec3::ONE);
        let mut primary = [[base.x; LANES], [base.y; LANES], [base.z; LANES]];
        let mut specular = [[0.0; LANES]; 3];
        let [nx, ny, nz] = &pts.n;
        let has_specular = m.specular != Vec3::ZERO;
        for light in self.lights {
            let dc = light.color * m.diffuse;
            let sc = light.color * m.specular;
            let [mut lx, mut ly, mut lz] = [[0.0; LANES]; 3];
            let mut att = [1.0; LANES];
            let mut spot = [1.0; LANES];
            match light.kind {
                EyeLightKind::Directional { to_light } => {
                    (lx, ly, lz) = (
                        [to_light.x; LANES],
                        [to_light.y; LANES],
                        [to_light.z; LANES],
                    );
                }
                EyeLightKind::Positional {
                    position,
                    attenuation: k,
                    spot: cone,
                } => {
                    let [px, py, pz] = &pts.p;
                    for j in 0..LANES {
                        let (tx, ty, tz) =
                            (position.x - px[j], position.y - py[j], position.z - pz[j]);
                        let d = ((tx * tx) + (ty * ty) + (tz * tz)).sqrt();
                        let far = d > 0.0;
                        lx[j] = if far { tx / d } else { 0.0 };
                        ly[j] = if far { ty / d } else { 0.0 };
                        lz[j] = if far { tz / d } else { 0.0 };
                        let a = 1.0 / (k.x + k.y * d + k.z * d * d);
                        att[j] = if self.clamp_attenuation {
                            a.min(1.0)
                        } else {
                            a
                        };
                    }
                    if let Some(cone) = cone {
                        // The cone's power is a call to powf, lane by lane; a lane facing
                        // away from the light (n·l ≤ 0, unlit whatever the spot factor)
                        // skips it.
                        for j in 0..LANES {
                            let cos = (-lx[j] * cone.direction.x)
                                + (-ly[j] * cone.direction.y)
                                + (-lz[j] * cone.direction.z);
                            let faces = (nx[j] * lx[j]) + (ny[j] * ly[j]) + (nz[j] * lz[j]) > 0.0;
                            spot[j] = if faces && cos >= cone.cos_cutoff {
                                cos.max(0.0).powf(cone.exponent)
                            } else {
                                0.0
                            };
                        }
                    }
                }
            }
            let mut n_dot_l = [0.0; LANES];
            let mut scale = [0.0; LANES];
            let mut cos_h = [0.0; LANES];
            for j in 0..LANES {
                let ndl = (nx[j] * lx[j]) + (ny[j] * ly[j]) + (nz[j] * lz[j]);
                let s = att[j] * spot[j];
                let finite = att[j].is_finite();
                let lit = finite && ndl > 0.0 && s > 0.0;
                // A non-finite attenuation saturates the diffuse term (see illuminate_shadowed).
                let f = ndl * s;
                let add = |c: f32| {
                    if !finite {
                        1.0
                    } else if lit {
                        c * f
                    } else {
                        0.0
                    }
                };
                primary[0][j] += add(dc.x);
                primary[1][j] += add(dc.y);
                primary[2][j] += add(dc.z);
                // Blinn's halfway vector h = normalize(l + e), e = +Z.
                let (hx, hy, hz) = (lx[j] + 0.0, ly[j] + 0.0, lz[j] + 1.0);
                let rcp = 1.0 / ((hx * hx) + (hy * hy) + (hz * hz)).sqrt();
                let ok = rcp.is_finite() && rcp > 0.0;
                let (hx, hy, hz) = if ok {
                    (hx * rcp, hy * rcp, hz * rcp)
                } else {
                    (0.0, 0.0, 0.0)
                };
                cos_h[j] = (nx[j] * hx) + (ny[j] * hy) + (nz[j] * hz);
                n_dot_l[j] = ndl;
                scale[j] = s;
            }
            if !has_specular {
                continue;
            }
            let highlight = if m.shininess == 0.0 {
                // 0⁰ = 1: every lit point gets the whole specular colour.
                [1.0; LANES]
            } else {
                shine_lanes(cos_h, m.shininess)
            };
            for j in 0..LANES {
                let lit = att[j].is_finite() && n_dot_l[j] > 0.0 && scale[j] > 0.0;
                let on = lit && (cos_h[j] > 0.0 || m.shininess == 0.0);
                let g = highlight[j] * scale[j];
                specular[0][j] += if on { sc.x * g } else { 0.0 };
                specular[1][j] += if on { sc.y * g } else { 0.0 };
                specular[2][j] += if on { sc.z * g } else { 0.0 };
            }
        }
        let mut total = [[0.0; LANES]; 3];
        for c in 0..3 {
            for j in 0..LANES {
                let t = primary[c][j] + specular[c][j];
                let t = if t > 0.0 { t } else { 0.0 };
                total[c][j] = if t < 1.0 { t } else { 1.0 };
            }
        }
        total
    }
}

/// [`shine`] on every lane: a whole exponent by the same square-and-multiply steps as the
/// compiler's `powi` (so the same products), any other through `powf` lane by lane.
#[inline]
fn shine_lanes(cos: Lane, n: f32) -> Lane {
    if n.fract() == 0.0 && (0.0..=128.0).contains(&n) {
        let (mut base, mut r, mut bits) = (cos, [1.0f32; LANES], n as u32);
        loop {
            if bits & 1 != 0 {
                for j in 0..LANES {
                    r[j] *= base[j];
                }
            }
            bits >>= 1;
            if bits == 0 {
                break r;
            }
            for b in base.iter_mut() {
                *b *= *b;
            }
        }
    } else {
        cos.map(|c| shine(c, n))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shading::lighting::{SpotCone, SurfacePoint, illuminate_shadowed};

    /// Lanes of varied points and normals, lit by every kind of light, agree bit for bit
    /// with the one-point equation.
    #[test]
    fn lanes_equal_the_one_point_equation() {
        let lights = [
            EyeLight {
                color: Vec3::new(0.7, 0.6, 0.5),
                kind: EyeLightKind::Directional {
                    to_light: Vec3::new(0.3, 0.4, 1.0).normalize(),
                },
            },
            EyeLight {
                color: Vec3::splat(0.4),
                kind: EyeLightKind::Positional {
                    position: Vec3::new(-1.0, 0.5, 0.7),
                    attenuation: Vec3::new(1.0, 0.1, 0.8),
                    spot: None,
                },
            },
            EyeLight {
                color: Vec3::new(0.9, 0.9, 0.7),
                kind: EyeLightKind::Positional {
                    position: Vec3::new(0.8, 0.8, 1.2),
                    attenuation: Vec3::X,
                    spot: Some(SpotCone {
                        direction: Vec3::new(-0.5, -0.5, -1.0).normalize(),
                        cos_cutoff: 0.3f32.cos(),
                        exponent: 8.0,
                    }),
                },
            },
            // A light on the surface: attenuation (0, 0, 0) saturates.
            EyeLight {
                color: Vec3::ONE,
                kind: EyeLightKind::Positional {
                    position: Vec3::new(2.0, -2.0, 0.0),
                    attenuation: Vec3::ZERO,
                    spot: None,
                },
            },
        ];
        for shininess in [0.0, 1.0, 30.0, 40.5, 128.0] {
            let m = SurfaceMaterial {
                emissive: Vec3::new(0.05, 0.0, 0.0),
                ambient: Vec3::new(0.3, 0.2, 0.1),
                diffuse: Vec3::new(0.9, 0.3, 0.3),
                specular: Vec3::splat(0.5),
                shininess,
            };
            for opts in [
                LightingOptions::default(),
                LightingOptions {
                    clamp_attenuation: true,
                    ..LightingOptions::default()
                },
            ] {
                let lanes = LaneLighting::new(m, Vec3::splat(0.2), &lights, &opts).unwrap();
                for batch in 0..16 {
                    let mut pts = LanePoints::default();
                    let mut expected = [Vec3::ZERO; LANES];
                    for (j, e) in expected.iter_mut().enumerate() {
                        let t = (batch * LANES + j) as f32;
                        let p = Vec3::new((t * 0.37).sin(), (t * 0.21).cos(), -0.5 - 0.01 * t);
                        let n = Vec3::new((t * 0.9).sin(), (t * 0.5).cos(), 0.8).normalize();
                        pts.set(j, p, n);
                        let at = SurfacePoint { p, n, e: Vec3::Z };
                        *e = illuminate_shadowed(
                            &m,
                            Vec3::splat(0.2),
                            &lights,
                            &at,
                            &opts,
                            |_, _, _| 1.0,
                            |_, _| {},
                        )
                        .total();
                    }
                    let got = lanes.total(&pts);
                    for (j, e) in expected.iter().enumerate() {
                        let g = Vec3::new(got[0][j], got[1][j], got[2][j]);
                        assert_eq!(
                            g.to_array().map(f32::to_bits),
                            e.to_array().map(f32::to_bits)
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn the_reflection_vector_and_the_local_viewer_take_the_one_point_path() {
        let m = SurfaceMaterial {
            emissive: Vec3::ZERO,
            ambient: Vec3::ZERO,
            diffuse: Vec3::ONE,
            specular: Vec3::ONE,
            shininess: 1.0,
        };
        for opts in [
            LightingOptions {
                specular: SpecularModel::Reflection,
                ..LightingOptions::default()
            },
            LightingOptions {
                local_viewer: true,
                ..LightingOptions::default()
            },
        ] {
            assert!(LaneLighting::new(m, Vec3::ZERO, &[], &opts).is_none());
        }
    }
}
