//! The ray tree of one pixel, recorded while the pixel is traced: the lecture's picture of
//! Whitted's recursion, primary ray → reflected / refracted / straight-through rays → …,
//! with the shadow rays of every hit.
//!
//! The recursion in [`crate::whitted`] reports what it does to a [`Recorder`]. Rendering
//! passes [`NoRecord`], whose methods do nothing and are compiled away (the recursion is
//! generic over the recorder), so a frame pays nothing for the probe; the probe passes a
//! [`TreeRecorder`], which keeps every node. The tree is therefore exactly what rendering
//! computed for the pixel, not a second tracer's opinion of it.
//!
//! Each node's **contribution** to the pixel is its own term times the product of the
//! weights on its way from the eye:
//!
//! ```text
//! contribution(node) = w(node) · share(node) · I_local(node)      (a hit)
//! contribution(node) = w(node) · background                        (a ray that leaves)
//! w(child) = w(parent) · k_r, · k_t or · (1 − α)
//! ```
//!
//! where `I_local` is the clamped (and, for the eye, fogged) local colour and `share` is 1,
//! or `α` for a BLENDED surface the ray also goes straight through. Since
//! `I = I_local + k_r·I_r + k_t·I_t` unrolls into exactly this sum, the contributions add
//! up to the pixel's colour ([`RayTree::sum`]).

use crate::ray::Ray;
use crate::scene::SurfaceHit;
use glam::Vec3;
use j3d_render::unorm8;

/// Why a ray of the tree was cast.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Branch {
    /// From the eye through the pixel.
    Primary,
    /// The mirror reflection `r = d − 2(d·n)n`, weighted by `k_r` (plus `k_t·F` with Fresnel,
    /// plus all of `k_t` under total internal reflection).
    Reflected,
    /// The refracted ray of Snell's law, weighted by `k_t` (times `1 − F` with Fresnel).
    Refracted,
    /// Straight on through a BLENDED (or SCREEN_DOOR) surface, weighted by `1 − α`.
    Through,
}

/// The reflection and refraction weights at a hit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Optics {
    /// The weight of the reflected ray.
    pub k_r: f32,
    /// The weight of the refracted ray (0 under total internal reflection).
    pub k_t: f32,
    /// Schlick's reflectance `F`, when the material asks for Fresnel weighting.
    pub fresnel: Option<f32>,
    /// The material transmits, but the ray meets the surface beyond the critical angle:
    /// no refracted ray, all of `k_t` goes to the reflected one.
    pub total_internal_reflection: bool,
}

/// A shadow ray towards one light, from a hit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShadowRay {
    /// The light's index in the shape's list of lights ([`j3d_render::ShapeSnapshot::lights`]).
    pub light: usize,
    /// The ray, from just off the surface towards the light (its `t_max` ends before the
    /// light; infinite for a directional light).
    pub ray: Ray,
    /// Something lies between: `S_j = 0`.
    pub blocked: bool,
}

impl ShadowRay {
    /// The lecture's shadow factor `S_j`.
    pub fn s_j(&self) -> f32 {
        if self.blocked { 0.0 } else { 1.0 }
    }
}

/// One ray of the tree and what it found.
#[derive(Clone, Debug)]
pub struct RayNode {
    /// The node that cast it (`None` for the primary ray).
    pub parent: Option<usize>,
    /// The rays it cast, in the order they were traced.
    pub children: Vec<usize>,
    /// Why it was cast.
    pub branch: Branch,
    /// 1 for the primary ray, 2 for a ray it spawned, and so on (a straight-through ray
    /// keeps its parent's depth: it is not a bounce).
    pub depth: u32,
    /// The ray (eye coordinates).
    pub ray: Ray,
    /// The product of the weights on its way from the eye.
    pub weight: f32,
    /// Where it hit, or `None` when it left the scene.
    pub hit: Option<SurfaceHit>,
    /// What it sees when it leaves the scene (the background).
    pub background: Vec3,
    /// The local colour at the hit, clamped (and fogged for what the eye sees).
    pub local: Vec3,
    /// How much of the local colour counts: 1, `α` for a BLENDED surface, 0 where the
    /// screen-door pattern lets the ray through.
    pub share: f32,
    /// The reflection and refraction weights, when the hit spawns such rays (below the
    /// depth limit, on a reflective or transmissive material).
    pub optics: Option<Optics>,
    /// The shadow rays cast at the hit, one per light that would light it.
    pub shadow_rays: Vec<ShadowRay>,
}

impl RayNode {
    fn new(parent: Option<usize>, branch: Branch, ray: Ray, depth: u32, weight: f32) -> RayNode {
        RayNode {
            parent,
            children: Vec::new(),
            branch,
            depth,
            ray,
            weight,
            hit: None,
            background: Vec3::ZERO,
            local: Vec3::ZERO,
            share: 0.0,
            optics: None,
            shadow_rays: Vec::new(),
        }
    }

    /// The node's share of the pixel's colour: `w · share · I_local`, or `w · background`.
    pub fn contribution(&self) -> Vec3 {
        match self.hit {
            Some(_) => self.weight * self.share * self.local,
            None => self.weight * self.background,
        }
    }
}

/// The ray tree of one pixel sample.
#[derive(Clone, Debug)]
pub struct RayTree {
    /// The pixel (x, y from the top left).
    pub pixel: (u32, u32),
    /// The nodes, in the order the rays were cast: the primary ray first.
    pub nodes: Vec<RayNode>,
    /// The radiance the recursion returned for the primary ray (not clamped).
    pub radiance: Vec3,
}

impl RayTree {
    /// The sum of every node's contribution: the radiance of the primary ray.
    pub fn sum(&self) -> Vec3 {
        self.nodes.iter().map(RayNode::contribution).sum()
    }

    /// The sum as the pixel stores it: clamped to [0, 1] and rounded to 8 bits.
    pub fn rgb8(&self) -> [u8; 3] {
        let c = self.sum().clamp(Vec3::ZERO, Vec3::ONE);
        [unorm8(c.x), unorm8(c.y), unorm8(c.z)]
    }
}

/// What the recursion reports, node by node. Every method does nothing by default.
pub trait Recorder {
    /// A ray is cast for `branch`, at `depth`, weighing `weight`; the calls up to the
    /// matching [`Recorder::leave`] are about it.
    #[inline(always)]
    fn enter(&mut self, _branch: Branch, _ray: &Ray, _depth: u32, _weight: f32) {}
    /// The ray leaves the scene and sees `background`.
    #[inline(always)]
    fn background(&mut self, _background: Vec3) {}
    /// The ray hit `hit`, whose local colour counts `share` times.
    #[inline(always)]
    fn surface(&mut self, _hit: &SurfaceHit, _local: Vec3, _share: f32) {}
    /// A shadow ray towards light `light` (blocked or not).
    #[inline(always)]
    fn shadow(&mut self, _light: usize, _ray: &Ray, _blocked: bool) {}
    /// The weights of the rays the hit spawns.
    #[inline(always)]
    fn optics(&mut self, _optics: Optics) {}
    /// The ray is done.
    #[inline(always)]
    fn leave(&mut self) {}
}

/// The recorder of rendering: records nothing.
#[derive(Clone, Copy, Debug, Default)]
pub struct NoRecord;

impl Recorder for NoRecord {}

/// The recorder of the probe: keeps every node.
#[derive(Clone, Debug, Default)]
pub struct TreeRecorder {
    nodes: Vec<RayNode>,
    /// The nodes entered and not yet left, innermost last.
    open: Vec<usize>,
}

impl TreeRecorder {
    /// The tree recorded for `pixel`, whose primary ray returned `radiance`.
    pub fn into_tree(self, pixel: (u32, u32), radiance: Vec3) -> RayTree {
        RayTree {
            pixel,
            nodes: self.nodes,
            radiance,
        }
    }

    fn current(&mut self) -> Option<&mut RayNode> {
        let k = *self.open.last()?;
        self.nodes.get_mut(k)
    }
}

impl Recorder for TreeRecorder {
    fn enter(&mut self, branch: Branch, ray: &Ray, depth: u32, weight: f32) {
        let k = self.nodes.len();
        let parent = self.open.last().copied();
        if let Some(p) = parent {
            self.nodes[p].children.push(k);
        }
        self.nodes
            .push(RayNode::new(parent, branch, *ray, depth, weight));
        self.open.push(k);
    }

    fn background(&mut self, background: Vec3) {
        if let Some(n) = self.current() {
            n.background = background;
        }
    }

    fn surface(&mut self, hit: &SurfaceHit, local: Vec3, share: f32) {
        if let Some(n) = self.current() {
            n.hit = Some(*hit);
            n.local = local;
            n.share = share;
        }
    }

    fn shadow(&mut self, light: usize, ray: &Ray, blocked: bool) {
        if let Some(n) = self.current() {
            n.shadow_rays.push(ShadowRay {
                light,
                ray: *ray,
                blocked,
            });
        }
    }

    fn optics(&mut self, optics: Optics) {
        if let Some(n) = self.current() {
            n.optics = Some(optics);
        }
    }

    fn leave(&mut self) {
        self.open.pop();
    }
}
