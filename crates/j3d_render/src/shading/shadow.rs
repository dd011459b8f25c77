//! The shadow factor `S_j` of the lecture's illumination equation with shadows,
//!
//! ```text
//! I = Ke + Ka·ΣAmbient + Σ_j S_j · att_j · spot_j · Lc_j · (diffuse_j + specular_j)
//! ```
//!
//! by the second pass of the two-pass z-buffer algorithm: a point seen by the viewer at
//! eye-space position `p_V` is taken to the light's space with `p_L = T_L · T_V⁻¹ · p_V`
//! (T_V: virtual world to the viewer's eye; T_L: virtual world to the light's clip space),
//! and its depth from the light is compared with the depth the light's z-buffer `Z_L` holds
//! at `(x_L, y_L)`: if something nearer is stored there, the point is in shadow.
//!
//! The comparison is biased (a point is lit while `d − bias ≤ Z_L`) so that a surface does
//! not shadow itself where the map's texels are coarser than the screen's pixels (shadow
//! acne): `bias = texel · (constant + slope · (1 + r) · tan θ)`, with `texel` the size of one
//! map texel at the point, θ the angle between the normal and the light and `r` the filter's
//! reach in texels. The filters average the test over several texels (percentage-closer
//! filtering), which turns the hard, stair-stepped edge into a ramp.
//!
//! [`shadow_factor`] is the one function; the maps it reads are drawn by the rasterizer's
//! shadow pass (`passes::shadow_map`), as plain depth arrays, so any renderer can read them.

use glam::{Mat4, Vec2, Vec3, Vec4Swizzles};
use j3d_core::ShadowFilter;

/// How depth is stored in a shadow map face (it decides how the window depth the rasterizer
/// wrote is turned back into a distance from the light).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ShadowProjection {
    /// A directional light's parallel projection: depth is linear in the distance.
    Orthographic,
    /// A spot light's or a cube face's perspective projection (OpenGL's hyperbolic depth).
    Perspective {
        /// `2·tan(fov/2)`: the map's width at distance 1 from the light.
        width_at_unit: f32,
    },
}

/// One depth image of a shadow map (a spot or directional light has one, a point light six:
/// the faces of a cube around it).
#[derive(Clone, Debug)]
pub struct ShadowFace {
    /// The lecture's `T_L · T_V⁻¹`: the viewer's eye space to the light's clip space.
    pub eye_to_light: Mat4,
    /// The face's view axis in the viewer's eye space (a point light picks the face whose
    /// axis is nearest the direction from the light to the point).
    pub axis: Vec3,
    /// Window depths in [0, 1] (1: nothing), in the rasterizer's tiles of `tile × tile`
    /// texels, row-major tiles of row-major texels.
    pub depth: Vec<f32>,
    /// Whether each tile was drawn into (an untouched tile holds no depth: 1 everywhere).
    pub drawn: Vec<bool>,
}

/// A light's shadow map: what the first pass drew, and how the second pass reads it.
#[derive(Clone, Debug)]
pub struct ShadowMap {
    /// Edge of every face in texels.
    pub size: u32,
    /// Edge of the rasterizer's tiles the depths are stored in (a power of two).
    pub tile: u32,
    /// One face (directional, spot) or six (point: +x, −x, +y, −y, +z, −z of the world).
    pub faces: Vec<ShadowFace>,
    /// The projection of every face.
    pub projection: ShadowProjection,
    /// The distance from the light (along its axis) of the near and far planes; for the
    /// orthographic map, the width of a texel is `width / size`.
    pub near: f32,
    /// See `near`.
    pub far: f32,
    /// The width of the orthographic map (world units); unused for perspective maps.
    pub width: f32,
    /// The light's position in the viewer's eye space (point and spot lights).
    pub light_eye: Vec3,
    /// The constant bias, in texels.
    pub constant_bias: f32,
    /// The slope-scaled bias, in texels per unit of tan θ.
    pub slope_bias: f32,
    /// The filter.
    pub filter: ShadowFilter,
}

/// 16 points of a Poisson disk in the unit circle (no two closer than about 0.3), the taps
/// of [`ShadowFilter::Poisson`].
const POISSON: [Vec2; 16] = [
    Vec2::new(-0.942_016, -0.399_062),
    Vec2::new(0.945_586, -0.768_907),
    Vec2::new(-0.094_184, -0.929_389),
    Vec2::new(0.344_959, 0.293_878),
    Vec2::new(-0.915_886, 0.457_714),
    Vec2::new(-0.815_442, -0.879_125),
    Vec2::new(-0.382_775, 0.276_768),
    Vec2::new(0.974_844, 0.756_484),
    Vec2::new(0.443_233, -0.975_116),
    Vec2::new(0.537_43, -0.473_734),
    Vec2::new(-0.264_969, -0.418_93),
    Vec2::new(0.791_975, 0.190_909),
    Vec2::new(-0.241_888, 0.997_065),
    Vec2::new(-0.814_1, 0.914_376),
    Vec2::new(0.199_841, 0.786_414),
    Vec2::new(0.143_832, -0.141_008),
];

/// The smallest cos θ the slope-scaled bias uses (tan θ ≤ 50): nearer grazing, the diffuse
/// term `n·l` is almost 0 anyway.
const MIN_COS: f32 = 0.02;

impl ShadowMap {
    /// The distance from the light, along the face's axis, of window depth `z`.
    #[inline]
    fn distance(&self, z: f32) -> f32 {
        match self.projection {
            ShadowProjection::Orthographic => self.near + z * (self.far - self.near),
            ShadowProjection::Perspective { .. } => {
                self.far * self.near / (self.far - z * (self.far - self.near))
            }
        }
    }

    /// The window depth of distance `d` from the light (the inverse of `distance`).
    #[inline]
    fn window_depth(&self, d: f32) -> f32 {
        let (n, f) = (self.near, self.far);
        match self.projection {
            ShadowProjection::Orthographic => (d - n) / (f - n),
            ShadowProjection::Perspective { .. } => f * (d - n) / (d * (f - n)),
        }
    }

    /// The width of one texel at distance `d` from the light.
    #[inline]
    fn texel(&self, d: f32) -> f32 {
        match self.projection {
            ShadowProjection::Orthographic => self.width / self.size as f32,
            ShadowProjection::Perspective { width_at_unit } => d * width_at_unit / self.size as f32,
        }
    }

    /// The face a point at eye-space `p` is looked up in: the only one, or for a cube map
    /// the one whose axis is nearest the direction from the light.
    #[inline]
    fn face_of(&self, p: Vec3) -> &ShadowFace {
        if self.faces.len() == 1 {
            return &self.faces[0];
        }
        let to = p - self.light_eye;
        let mut best = &self.faces[0];
        let mut best_dot = f32::NEG_INFINITY;
        for f in &self.faces {
            let d = to.dot(f.axis);
            if d > best_dot {
                (best, best_dot) = (f, d);
            }
        }
        best
    }

    /// The window depth stored at texel (x, y) of `face` (clamped to the map's edge).
    #[inline]
    fn stored(&self, face: &ShadowFace, x: i32, y: i32) -> f32 {
        let last = self.size as i32 - 1;
        let (x, y) = (x.clamp(0, last) as u32, y.clamp(0, last) as u32);
        // The tile edge is a power of two: shifts and masks.
        let (shift, mask) = (self.tile.trailing_zeros(), self.tile - 1);
        let tiles_x = self.size.div_ceil(self.tile);
        let t = ((y >> shift) * tiles_x + (x >> shift)) as usize;
        if !face.drawn[t] {
            return 1.0;
        }
        let i = (t << (2 * shift)) + (((y & mask) << shift) | (x & mask)) as usize;
        face.depth[i]
    }

    /// The window depth face `face` stores at texel (x, y), row 0 at the top (clamped to
    /// the map's edge; 1 where nothing was drawn, or for a face the map does not have): to
    /// show the map.
    pub fn stored_depth(&self, face: usize, x: u32, y: u32) -> f32 {
        self.faces.get(face).map_or(1.0, |f| {
            self.stored(
                f,
                x.min(i32::MAX as u32) as i32,
                y.min(i32::MAX as u32) as i32,
            )
        })
    }

    /// How far, in texels, the filter's taps reach from the point's texel.
    fn filter_reach(&self) -> f32 {
        match self.filter {
            ShadowFilter::Hard => 0.0,
            ShadowFilter::Pcf(k) => (k / 2) as f32 * std::f32::consts::SQRT_2,
            ShadowFilter::Poisson(r) => r,
        }
    }
}

/// Where a point falls in a shadow map, and the depth it is compared with: what
/// [`shadow_factor`] finds before its filter runs.
#[derive(Clone, Copy, Debug)]
struct Located<'a> {
    /// The face the point is looked up in.
    face: &'a ShadowFace,
    /// The point's texel (fractional: 0 is the first texel's centre), x to the right.
    x: f32,
    /// See `x`, y down.
    y: f32,
    /// The point's distance from the light along the face's axis.
    distance: f32,
    /// The depth bias there, in the same units.
    bias: f32,
    /// The window depth a tap must hold at least for the point to be lit by it.
    z_lit: f32,
}

/// Where eye-space point `p` (unit normal `n`, `l` towards the light) falls in `map`;
/// `None` where nothing can shadow it (outside the map, behind a spot light, nearer than
/// the near plane).
#[inline]
fn locate(map: &ShadowMap, p: Vec3, n: Vec3, l: Vec3) -> Option<Located<'_>> {
    let face = map.face_of(p);
    // p_L = T_L · T_V⁻¹ · p_V, then the perspective divide.
    let q = face.eye_to_light * p.extend(1.0);
    if q.w <= 0.0 {
        return None;
    }
    let ndc = q.xyz() / q.w;
    if !(ndc.x.abs() <= 1.0 && ndc.y.abs() <= 1.0 && ndc.z <= 1.0) {
        return None;
    }
    // The same viewport the rasterizer used for the map (y down, texel centres at +½).
    let size = map.size as f32;
    let x = (ndc.x + 1.0) * 0.5 * size - 0.5;
    let y = (1.0 - ndc.y) * 0.5 * size - 0.5;
    let d = map.distance((ndc.z + 1.0) * 0.5);
    let cos = n.dot(l).max(MIN_COS);
    let tan = (1.0 - cos * cos).max(0.0).sqrt() / cos;
    let bias =
        map.texel(d) * (map.constant_bias + map.slope_bias * (1.0 + map.filter_reach()) * tan);
    // Lit where `d − bias ≤ distance(Z_L)`: compared as window depths, which grow with the
    // distance, so the division is made once and not per tap. Nearer than the near plane
    // nothing can be in front.
    if d - bias <= map.near {
        return None;
    }
    Some(Located {
        face,
        x,
        y,
        distance: d,
        bias,
        z_lit: map.window_depth(d - bias),
    })
}

/// The fraction of the filter's taps around `at` that see the light.
#[inline]
fn filtered(map: &ShadowMap, at: &Located) -> f32 {
    let lit_at = |dx: f32, dy: f32| {
        map.stored(
            at.face,
            (at.x + dx).round() as i32,
            (at.y + dy).round() as i32,
        ) >= at.z_lit
    };
    match map.filter {
        ShadowFilter::Hard => f32::from(u8::from(lit_at(0.0, 0.0))),
        ShadowFilter::Pcf(k) => {
            let h = (k / 2) as i32;
            let mut lit = 0u32;
            for j in -h..=h {
                for i in -h..=h {
                    lit += u32::from(lit_at(i as f32, j as f32));
                }
            }
            lit as f32 / (k * k) as f32
        }
        ShadowFilter::Poisson(r) => {
            let lit = POISSON.iter().filter(|o| lit_at(o.x * r, o.y * r)).count();
            lit as f32 / POISSON.len() as f32
        }
    }
}

/// The shadow factor `S_j ∈ [0, 1]` of `map`'s light at eye-space point `p` with unit
/// normal `n`, `l` the unit vector from the point towards the light: 1 lit, 0 in shadow,
/// in between the fraction of the filter's taps that see the light. Outside the map (a
/// point no caster can be in front of, or behind a spot light) it is 1.
pub fn shadow_factor(map: &ShadowMap, p: Vec3, n: Vec3, l: Vec3) -> f32 {
    locate(map, p, n, l).map_or(1.0, |at| filtered(map, &at))
}

/// The depth test of [`shadow_factor`] spelled out, for the pixel probe: what the map
/// stores where the point falls and the point's own depth, both as distances from the light
/// along the face's axis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShadowTest {
    /// The cube face looked up (0 to 5: +x, −x, +y, −y, +z, −z) for a cube map; `None`
    /// for a map of one face (a directional or spot light).
    pub face: Option<usize>,
    /// The texel at the centre of the filter (column, row from the top).
    pub texel: [i32; 2],
    /// The distance the map stores there: the nearest caster's (`None`: nothing was drawn
    /// there, the map's far plane).
    pub stored: Option<f32>,
    /// The point's own distance from the light.
    pub fragment: f32,
    /// The bias subtracted from `fragment` before the comparison.
    pub bias: f32,
    /// `S_j`, as [`shadow_factor`] gives it.
    pub factor: f32,
}

/// [`shadow_factor`]'s comparison at eye-space point `p` (see [`ShadowTest`]); `None`
/// where the map does not cover the point (then `S_j` is 1).
pub fn shadow_test(map: &ShadowMap, p: Vec3, n: Vec3, l: Vec3) -> Option<ShadowTest> {
    let at = locate(map, p, n, l)?;
    let texel = [at.x.round() as i32, at.y.round() as i32];
    let z = map.stored(at.face, texel[0], texel[1]);
    Some(ShadowTest {
        face: (map.faces.len() > 1)
            .then(|| map.faces.iter().position(|f| std::ptr::eq(f, at.face)))
            .flatten(),
        texel,
        stored: (z < 1.0).then(|| map.distance(z)),
        fragment: at.distance,
        bias: at.bias,
        factor: filtered(map, &at),
    })
}

/// The shadow maps that fall on one receiving shape, found by the shape's own light index
/// (the order of its `EyeLight`s).
#[derive(Clone, Copy, Debug)]
pub struct ReceiverShadows<'a> {
    /// Every light's map, by the snapshot's light index (`None`: the light casts no shadow).
    maps: &'a [Option<ShadowMap>],
    /// The snapshot's index of each of the shape's lights.
    light_ids: &'a [usize],
}

impl<'a> ReceiverShadows<'a> {
    /// The shadows on a shape whose lights are `light_ids` (indices into `maps`); `None`
    /// when it does not receive shadows or none of its lights has a map.
    pub fn new(
        maps: &'a [Option<ShadowMap>],
        light_ids: &'a [usize],
        receives: bool,
    ) -> Option<ReceiverShadows<'a>> {
        let any = light_ids
            .iter()
            .any(|&j| maps.get(j).is_some_and(Option::is_some));
        (receives && any).then_some(ReceiverShadows { maps, light_ids })
    }

    /// `S_j` of the shape's light `i` at eye-space point `p` (see [`shadow_factor`]).
    #[inline]
    pub fn factor(&self, i: usize, p: Vec3, n: Vec3, l: Vec3) -> f32 {
        self.map(i).map_or(1.0, |map| shadow_factor(map, p, n, l))
    }

    /// The depth test behind [`ReceiverShadows::factor`] (see [`shadow_test`]).
    pub fn test(&self, i: usize, p: Vec3, n: Vec3, l: Vec3) -> Option<ShadowTest> {
        shadow_test(self.map(i)?, p, n, l)
    }

    /// The map of the shape's light `i`, if it has one.
    #[inline]
    fn map(&self, i: usize) -> Option<&'a ShadowMap> {
        self.light_ids
            .get(i)
            .and_then(|&j| self.maps.get(j)?.as_ref())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 16² orthographic map looking down −z from z = 0 over [−1, 1]², depth 0..10, with
    /// an occluder at distance 5 over the left half.
    fn half_map(filter: ShadowFilter) -> ShadowMap {
        let size = 16u32;
        let mut depth = vec![1.0; 16 * 16];
        for y in 0..16 {
            for x in 0..8 {
                depth[y * 16 + x] = 0.5;
            }
        }
        ShadowMap {
            size,
            tile: 16,
            faces: vec![ShadowFace {
                eye_to_light: glam::camera::rh::proj::opengl::orthographic(
                    -1.0, 1.0, -1.0, 1.0, 0.0, 10.0,
                ),
                axis: Vec3::NEG_Z,
                depth,
                drawn: vec![true],
            }],
            projection: ShadowProjection::Orthographic,
            near: 0.0,
            far: 10.0,
            width: 2.0,
            light_eye: Vec3::ZERO,
            constant_bias: 1.0,
            slope_bias: 1.0,
            filter,
        }
    }

    #[test]
    fn a_point_behind_the_occluder_is_dark_and_one_beside_it_lit() {
        let m = half_map(ShadowFilter::Hard);
        let (n, l) = (Vec3::Z, Vec3::Z);
        assert_eq!(shadow_factor(&m, Vec3::new(-0.5, 0.0, -8.0), n, l), 0.0);
        assert_eq!(shadow_factor(&m, Vec3::new(0.5, 0.0, -8.0), n, l), 1.0);
        // In front of the occluder: lit.
        assert_eq!(shadow_factor(&m, Vec3::new(-0.5, 0.0, -2.0), n, l), 1.0);
        // Outside the map: lit.
        assert_eq!(shadow_factor(&m, Vec3::new(-3.0, 0.0, -8.0), n, l), 1.0);
    }

    #[test]
    fn pcf_ramps_across_the_edge() {
        let m = half_map(ShadowFilter::Pcf(3));
        let (n, l) = (Vec3::Z, Vec3::Z);
        // Texel 7 (dark) is at x = −0.0625; on it, one of three columns is lit.
        let at_edge = shadow_factor(&m, Vec3::new(-0.0625, 0.0, -8.0), n, l);
        assert!((at_edge - 1.0 / 3.0).abs() < 1e-6, "{at_edge}");
        let m = half_map(ShadowFilter::Poisson(2.0));
        let s = shadow_factor(&m, Vec3::new(0.0, 0.0, -8.0), n, l);
        assert!(s > 0.0 && s < 1.0, "{s}");
    }

    #[test]
    fn a_surface_at_its_own_depth_is_lit_thanks_to_the_bias() {
        // The stored depth equals the point's own depth, plus half a texel of error.
        let m = half_map(ShadowFilter::Hard);
        let own = 5.0 + 0.5 * m.texel(5.0);
        assert_eq!(
            shadow_factor(&m, Vec3::new(-0.5, 0.0, -own), Vec3::Z, Vec3::Z),
            1.0
        );
    }
}
