//! The lecture's formulas, shared by every renderer and by the pixel probe. Each lives in
//! exactly one place and is named for what the lecture calls it:
//!
//! * [`lighting`]: the illumination equation (emissive, ambient, diffuse and specular terms
//!   of every light, attenuation, spot cone), Blinn's halfway vector or Phong's reflection
//!   vector; [`lighting_lanes`]: the same equation for eight points at once (SIMD);
//! * [`texture_image`]: texel lookup in one image (filters, boundary modes, mipmap levels);
//! * [`texels`]: 2D textures and cube maps (environment mapping);
//! * [`texture_stage`]: the texture modes that combine a texel with the lit colour;
//! * [`bump`]: bump and normal mapping (the perturbed normal);
//! * [`fog`]: the fog factor and the mix towards the fog colour;
//! * [`blend`]: blending a transparent fragment over the frame;
//! * [`screen_door`]: screen-door transparency's stipple patterns;
//! * [`shadow`]: the shadow factor S_j (the two-pass z-buffer algorithm's second pass);
//! * [`quantize`]: a colour to 8 bits, as OpenGL rounds it;
//! * [`background`]: a Background's image, scaled as Java 3D scales it.
//!
//! Nothing here knows about the scene graph's walk or the rasterizer: these are functions of
//! plain values (a material, lights in eye space, a normal, a texel), so the rasterizer, the
//! ray tracer and the probe evaluate the same equations.

pub mod background;
pub mod blend;
pub mod bump;
pub mod fog;
pub mod lighting;
pub mod lighting_lanes;
pub mod quantize;
pub mod screen_door;
pub mod shadow;
pub mod texels;
pub mod texture_image;
pub mod texture_stage;

pub use background::{BackgroundImage, BackgroundLayout};
pub use blend::{BlendFactors, DEFAULT_FACTORS};
pub use bump::{Bump, SurfaceDerivatives};
pub use fog::EyeFog;
pub use lighting::{
    EyeLight, EyeLightKind, Illumination, LightTerm, LightingOptions, SpecularModel, SpotCone,
    SurfaceMaterial, SurfacePoint, illuminate, illuminate_shadowed,
};
pub use shadow::{
    ReceiverShadows, ShadowFace, ShadowMap, ShadowProjection, ShadowTest, shadow_factor,
    shadow_test,
};
pub use texels::Texels;
pub use texture_image::{LevelChoice, MipLevel, TextureImage};
pub use texture_stage::Texturing;
