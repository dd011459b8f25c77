//! Whitted's recursive ray tracing, as the lecture writes it:
//!
//! ```text
//! I(ray) = I_local(hit) + k_r · I(reflected ray) + k_t · I(refracted ray)
//! I_local = Ke + Ka·ΣAmbient + Σ_j S_j · att_j · spot_j · Lc_j · (diffuse_j + specular_j)
//! ```
//!
//! * `I_local` is the rasterizer's illumination equation itself
//!   ([`j3d_render::illuminate_shadowed`], in j3d_render's `shading/lighting.rs`), with the
//!   lights that reach the shape (bounds, scopes) and the shadow factor `S_j` from a shadow
//!   ray towards light `j` (1 when nothing lies between, 0 otherwise). Textures, texture
//!   coordinate generation and bump maps apply at the hit as in the rasterizer's per-pixel
//!   path; fog applies to what the eye sees directly.
//! * The reflected and refracted directions, total internal reflection and Schlick's
//!   Fresnel weight are in [`crate::optics`]. With Fresnel on, the transmitted share `k_t`
//!   is split into `k_t·F` reflected and `k_t·(1 − F)` refracted; under total internal
//!   reflection all of it is reflected.
//! * A BLENDED shape without transmissivity lets the ray go straight on, weighted by its
//!   transparency: `α·I_local + (1 − α)·I(ray continued)`, which is what blending one layer
//!   over the frame gives in the rasterizer. It does not count as a bounce. A SCREEN_DOOR
//!   shape shows the rasterizer's stipple pattern to the eye (the ray goes on where the
//!   pattern drops the pixel) and acts as blended with `α = kept/16` for deeper rays.
//! * The recursion stops at the depth limit (depth 1: primary rays only) and where a ray's
//!   weight (the product of the `k`s on its way from the eye) falls below the minimum
//!   contribution. Rays that leave the scene see the Background: a primary ray its image at
//!   its pixel (or its colour), a deeper ray the image where a ray from the eye in its
//!   direction would see it ([`TraceScene::background_towards`]).
//! * Fog applies at every hit, to the local colour and to the rays the hit spawns alike:
//!   at the eye depth of the point for what the eye sees, as the rasterizer fogs it; over
//!   the length of the ray for deeper rays, so that a reflection is fogged along its whole
//!   path from the eye.

use crate::optics::{reflect, refract, schlick};
use crate::ray::Ray;
use crate::ray_tree::{Branch, NoRecord, Optics, Recorder};
use crate::scene::{SurfaceHit, TraceScene};
use glam::{Vec3, Vec4, Vec4Swizzles};
use j3d_render::{
    LightingOptions, ResolvedAppearance, SurfacePoint, Transparency, illuminate_shadowed,
    screen_door_keeps, surface_derivatives,
};
use std::cell::Cell;

/// How far from its surface a secondary ray starts to look, relative to the size of the
/// coordinates (so that it does not hit the surface it leaves): reflected, refracted and
/// straight-through rays start at the hit and ignore hits nearer than this along the ray;
/// shadow rays start this far off the surface along its geometric normal.
const OFFSET: f32 = 1e-4;
/// The most straight-through (BLENDED) surfaces one ray passes.
const MAX_LAYERS: u32 = 64;

/// What the recursion needs besides the ray.
pub struct Whitted<'s, 'a> {
    /// The scene.
    pub scene: &'s TraceScene<'a>,
    /// The lighting switches (specular model, attenuation clamp, local viewer for primary
    /// rays).
    pub lighting: LightingOptions,
    /// The deepest level of the ray tree (1: the primary ray only).
    pub max_depth: u32,
    /// Rays weighing less than this are not cast.
    pub min_contribution: f32,
    /// Cast shadow rays (`S_j`); without them every light that reaches a shape lights it.
    pub shadows: bool,
    /// Rays cast so far by this task: primary, secondary (reflected, refracted, through),
    /// shadow.
    pub counts: Cell<[u64; 3]>,
}

/// Where a ray is in the ray tree.
#[derive(Clone, Copy, Debug)]
pub struct Level {
    /// 1 for a primary ray, 2 for a ray it spawned, and so on.
    pub depth: u32,
    /// The product of the weights on the way from the eye.
    pub weight: f32,
    /// Straight-through surfaces left.
    pub layers: u32,
    /// The pixel (x, y from the top left) the ray tree belongs to, for screen-door
    /// transparency's stipple pattern.
    pub pixel: (u32, u32),
}

impl Level {
    /// The level of a primary ray through pixel (x, y).
    pub fn primary(pixel: (u32, u32)) -> Level {
        Level {
            depth: 1,
            weight: 1.0,
            layers: MAX_LAYERS,
            pixel,
        }
    }
}

/// A small offset for points near `p`.
fn offset_at(p: Vec3) -> f32 {
    OFFSET * (1.0 + p.abs().max_element())
}

impl Whitted<'_, '_> {
    fn count(&self, k: usize) {
        let mut c = self.counts.get();
        c[k] += 1;
        self.counts.set(c);
    }

    /// The colour (linear, not clamped) seen along `ray`; `background` is what it sees if
    /// it leaves the scene. A ray of depth 1 (from the eye, or on through a BLENDED
    /// surface) culls faces as the rasterizer does and is fogged.
    pub fn radiance(&self, ray: &Ray, level: Level, background: Vec3) -> Vec3 {
        self.radiance_recorded(&mut NoRecord, Branch::Primary, ray, level, background)
    }

    /// [`Whitted::radiance`], reporting every ray of the tree (cast for `branch`) to `rec`
    /// ([`crate::ray_tree`]); rendering passes [`NoRecord`], which costs nothing.
    pub fn radiance_recorded<R: Recorder>(
        &self,
        rec: &mut R,
        branch: Branch,
        ray: &Ray,
        level: Level,
        background: Vec3,
    ) -> Vec3 {
        rec.enter(branch, ray, level.depth, level.weight);
        let c = self.ray_colour(rec, ray, level, background);
        rec.leave();
        c
    }

    /// The body of [`Whitted::radiance_recorded`], between the recorder's `enter` and
    /// `leave`.
    fn ray_colour<R: Recorder>(
        &self,
        rec: &mut R,
        ray: &Ray,
        level: Level,
        background: Vec3,
    ) -> Vec3 {
        // What the eye sees directly, also through BLENDED surfaces: culled and fogged as
        // the rasterizer draws it.
        let primary = level.depth == 1;
        self.count(if primary && level.layers == MAX_LAYERS {
            0
        } else {
            1
        });
        let Some(hit) = self.scene.closest(ray, primary) else {
            rec.background(background);
            return background;
        };
        let s = self.scene.surface(ray, &hit);
        let shape = &self.scene.snapshot.shapes[s.shape];
        let app = &shape.appearance;
        let d = ray.dir.normalize();
        let eps = offset_at(s.p);
        let behind = Ray::new(s.p, d, eps, f32::INFINITY);
        let mut see_through = app.transparency == Transparency::Blended;
        if let Transparency::ScreenDoor { level: kept } = app.transparency {
            // The eye sees the rasterizer's stipple pattern; deeper rays see the surface as
            // blended with alpha = kept / 16.
            if primary {
                let (x, y) = level.pixel;
                let height = self.scene.snapshot.camera.height;
                if !screen_door_keeps(kept, x as i64, height as i64 - 1 - y as i64) {
                    if level.layers == 0 {
                        rec.background(background);
                        return background;
                    }
                    rec.surface(&s, Vec3::ZERO, 0.0);
                    let next = Level {
                        layers: level.layers - 1,
                        ..level
                    };
                    return self.radiance_recorded(rec, Branch::Through, &behind, next, background);
                }
            } else {
                see_through = true;
            }
        }
        let local = self.local(rec, &s, d, primary);
        let mut color = local.xyz().clamp(Vec3::ZERO, Vec3::ONE);
        // The shape's fog between the hit and where the ray comes from: at the eye depth
        // of the point for what the eye sees (the rasterizer's fog), over the length of
        // the ray for a deeper one (so that fog grows with the whole path from the eye).
        // It mixes the local colour towards the fog colour and weakens the rays the hit
        // spawns by the same factor f: f·(I_local + k_r·I_r + k_t·I_t) + (1 − f)·C_fog.
        let mut fog_factor = 1.0;
        if let Some(fog) = &shape.fog {
            let depth = if primary {
                -s.p.z * fog.per_eye_unit
            } else {
                hit.t * ray.dir.length() * fog.per_eye_unit
            };
            color = fog.apply((color * 255.0).extend(1.0), depth).xyz() / 255.0;
            fog_factor = fog.kind.factor(depth);
        }
        let optics = app.optics;
        let mut share = 1.0;
        let mut beyond = None;
        if see_through && optics.transmissivity == 0.0 {
            let alpha = match app.transparency {
                Transparency::ScreenDoor { level } => level as f32 / 16.0,
                _ => local.w.clamp(0.0, 1.0),
            };
            share = alpha;
            let through = level.weight * (1.0 - alpha);
            if level.layers > 0 && through >= self.min_contribution {
                beyond = Some((
                    alpha,
                    Level {
                        weight: through,
                        layers: level.layers - 1,
                        ..level
                    },
                ));
            }
        }
        rec.surface(&s, color, share);
        color = match beyond {
            Some((alpha, next)) => {
                let beyond =
                    self.radiance_recorded(rec, Branch::Through, &behind, next, background);
                color * alpha + beyond * (1.0 - alpha)
            }
            None => color * share,
        };
        if level.depth >= self.max_depth {
            return color;
        }
        color + self.secondary(rec, &s, d, app, (level, fog_factor))
    }

    /// `f·(k_r·I(reflected) + k_t·I(refracted))` at `s` for a ray in unit direction `d`,
    /// `f` the fog factor between the hit and where the ray came from (1 without fog).
    /// Rays that leave the scene see the background in their direction
    /// ([`TraceScene::background_towards`]).
    fn secondary<R: Recorder>(
        &self,
        rec: &mut R,
        s: &SurfaceHit,
        d: Vec3,
        app: &ResolvedAppearance,
        (level, fog): (Level, f32),
    ) -> Vec3 {
        let o = app.optics;
        if o.reflectivity == 0.0 && o.transmissivity == 0.0 {
            return Vec3::ZERO;
        }
        // The normal on the side the ray comes from, and which way it crosses the surface:
        // from air into the material on the front (outward) side, back out from behind.
        let entering = s.geometric_normal.dot(d) <= 0.0;
        let mut n = if s.normal == Vec3::ZERO {
            s.geometric_normal
        } else {
            s.normal
        };
        if n.dot(d) > 0.0 {
            n = -n;
        }
        let (from, to) = if entering {
            (1.0, o.index_of_refraction)
        } else {
            (o.index_of_refraction, 1.0)
        };
        let refracted = (o.transmissivity > 0.0)
            .then(|| refract(d, n, from, to))
            .flatten();
        let fresnel = if !o.fresnel {
            0.0
        } else {
            schlick((-d.dot(n)).clamp(0.0, 1.0), from, to)
        };
        let (k_r, k_t) = match refracted {
            None => (o.reflectivity + o.transmissivity, 0.0),
            Some(_) => (
                o.reflectivity + o.transmissivity * fresnel,
                o.transmissivity * (1.0 - fresnel),
            ),
        };
        rec.optics(Optics {
            k_r,
            k_t,
            fresnel: o.fresnel.then_some(fresnel),
            total_internal_reflection: o.transmissivity > 0.0 && refracted.is_none(),
        });
        let eps = offset_at(s.p);
        let mut out = Vec3::ZERO;
        let next = |k: f32| Level {
            depth: level.depth + 1,
            weight: level.weight * k,
            ..level
        };
        let (k_r, k_t) = (k_r * fog, k_t * fog);
        if k_r > 0.0 && level.weight * k_r >= self.min_contribution {
            let r = Ray::new(s.p, reflect(d, n), eps, f32::INFINITY);
            let sky = self.scene.background_towards(r.dir);
            out += k_r * self.radiance_recorded(rec, Branch::Reflected, &r, next(k_r), sky);
        }
        if let Some(t) = refracted
            && k_t > 0.0
            && level.weight * k_t >= self.min_contribution
        {
            let r = Ray::new(s.p, t, eps, f32::INFINITY);
            let sky = self.scene.background_towards(r.dir);
            out += k_t * self.radiance_recorded(rec, Branch::Refracted, &r, next(k_t), sky);
        }
        out
    }

    /// `S_j`: 0 when something lies between `p` and light `light` in direction `l` at
    /// `distance`, else 1.
    fn shadow<R: Recorder>(
        &self,
        rec: &mut R,
        s: &SurfaceHit,
        light: usize,
        l: Vec3,
        distance: f32,
    ) -> f32 {
        if !self.shadows {
            return 1.0;
        }
        self.count(2);
        let eps = offset_at(s.p);
        let side = if s.geometric_normal.dot(l) >= 0.0 {
            s.geometric_normal
        } else {
            -s.geometric_normal
        };
        let origin = s.p + side * eps;
        let far = if distance.is_finite() {
            distance - 2.0 * eps
        } else {
            f32::INFINITY
        };
        let ray = Ray::new(origin, l, 0.0, far);
        let blocked = self.scene.occluded(&ray);
        rec.shadow(light, &ray, blocked);
        if blocked { 0.0 } else { 1.0 }
    }

    /// The local colour (rgb, alpha) at `s` seen along unit direction `d`: the illumination
    /// equation of a lit shape, or its unlit colour, with its texture, as the rasterizer's
    /// per-pixel path computes a fragment.
    fn local<R: Recorder>(&self, rec: &mut R, s: &SurfaceHit, d: Vec3, primary: bool) -> Vec4 {
        let shape = &self.scene.snapshot.shapes[s.shape];
        let app = &shape.appearance;
        let texel = app.texturing.as_ref().map(|t| {
            let lod = self.level_of_detail(s, t);
            (t, t.sample(s.tex_coord, lod))
        });
        if !app.lit {
            let base = s.vertex_color.unwrap_or(app.unlit_color.extend(1.0));
            let base = base
                .xyz()
                .clamp(Vec3::ZERO, Vec3::ONE)
                .extend((base.w * app.alpha).clamp(0.0, 1.0));
            return match texel {
                Some((t, texel)) => t.apply(base, Vec3::ZERO, texel),
                None => base,
            };
        }
        let alpha = s.vertex_color.map_or(1.0, |c| c.w) * app.alpha;
        let base = s
            .vertex_color
            .map_or(Vec4::ONE, |c| c.xyz().extend(alpha))
            .with_w(alpha);
        let mut n = s.normal;
        if app.two_sided && s.back_facing {
            n = -n;
        }
        if let Some(bump) = &app.bump
            && let Some(deriv) = surface_derivatives(s.corners, s.corner_tex_coords.map(|c| c.xy()))
        {
            n = bump.normal(n, &deriv, s.tex_coord.xy());
        }
        let m = app
            .material
            .with_vertex_color(app.color_target, app.vertex_colors.then_some(base));
        // The eye of a primary ray is the camera's (Java 3D's infinite viewer unless the
        // View asks for local eye lighting); a secondary ray's viewer is where it came from.
        let e = if !primary {
            -d
        } else if self.lighting.local_viewer {
            (-s.p).normalize_or_zero()
        } else {
            Vec3::Z
        };
        let at = SurfacePoint { p: s.p, n, e };
        let c = illuminate_shadowed(
            &m,
            shape.ambient,
            &shape.lights,
            &at,
            &self.lighting,
            |light, l, distance| self.shadow(rec, s, light, l, distance),
            |_, _| {},
        );
        match texel {
            Some((t, texel)) => t.apply(c.primary.extend(base.w), c.specular, texel),
            None => c.total().extend(base.w),
        }
    }

    /// The triangle's texture level of detail, as the rasterizer computes it from the
    /// triangle's projection on the canvas ([`j3d_render::Texturing::level_of_detail`]).
    fn level_of_detail(&self, s: &SurfaceHit, t: &j3d_render::Texturing) -> f32 {
        let cam = &self.scene.snapshot.camera;
        let [p, q, r] = s.corners.map(|c| cam.eye_to_window(c));
        match (p, q, r) {
            (Some(p), Some(q), Some(r)) => t.level_of_detail(s.corner_tex_coords, [p, q, r]),
            _ => 0.0,
        }
    }
}
