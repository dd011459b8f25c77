//! Textures: `ImageComponent2D`, `Texture` and `Texture2D`, `TextureAttributes`, and our
//! `BumpMap`. (`TextureCubeMap` is in [`crate::cube_map`], `TexCoordGeneration` in
//! [`crate::tex_coord_generation`].)
//!
//! A texel is looked up at (s, t) ∈ [0, 1]², with t = 0 at the **bottom** row of the image
//! (Java 3D's default `yUp = false` flips the rows of a top-down picture). The default
//! filter is nearest (`BASE_LEVEL_POINT`), the default boundary mode WRAP, and the default
//! texture mode REPLACE: the surface shows the texel, and the separate specular highlight is
//! added on top of it.

use crate::component::{Component, bits, component_capabilities};
use crate::error::{J3dError, Result};
use crate::transform3d::Transform3D;
use crate::vecmath::Color4f;

/// The largest magnitude of a texture coordinate (`GeometryArray.setTextureCoordinates`)
/// and of an entry of a texture transform: 2^24. The renderer works in single precision,
/// which has no fraction left beyond it to address a texel; and within it, no product of a
/// coordinate and a transform entry can overflow.
pub const MAX_TEXTURE_COORDINATE: f32 = 16_777_216.0;

// ---------------------------------------------------------------------------------------------
// ImageComponent2D

/// The pixels of an [`ImageComponent2D`]: RGBA8, rows from the **top** of the picture.
#[derive(Clone, Debug, PartialEq)]
pub struct ImageData {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// `width · height` RGBA pixels, row 0 at the top of the picture.
    pub pixels: Vec<[u8; 4]>,
    /// One of the FORMAT_ constants (FORMAT_RGB: alpha ignored).
    pub format: i32,
    /// Whether row 0 is the bottom of the picture (`yUp`; default false).
    pub y_up: bool,
}

/// `javax.media.j3d.ImageComponent2D`: an image for textures and backgrounds.
#[derive(Clone)]
pub struct ImageComponent2D(pub(crate) Component<ImageData>);
component_capabilities!(ImageComponent2D);

impl std::fmt::Debug for ImageComponent2D {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let d = self.0.read();
        write!(f, "ImageComponent2D({}x{})", d.width, d.height)
    }
}

impl ImageComponent2D {
    /// `FORMAT_RGB`: red, green, blue.
    pub const FORMAT_RGB: i32 = 1;
    /// `FORMAT_RGBA`: red, green, blue, alpha.
    pub const FORMAT_RGBA: i32 = 2;
    /// `FORMAT_RGB5` (stored with 8 bits per channel here, as the texture's own format
    /// decides the precision in Java 3D's pipeline).
    pub const FORMAT_RGB5: i32 = 3;
    /// `FORMAT_RGB5_A1` (with alpha; 8 bits per channel here).
    pub const FORMAT_RGB5_A1: i32 = 4;
    /// `FORMAT_RGB4` (8 bits per channel here).
    pub const FORMAT_RGB4: i32 = 5;
    /// `FORMAT_RGBA4` (with alpha; 8 bits per channel here).
    pub const FORMAT_RGBA4: i32 = 6;
    /// `FORMAT_LUM4_ALPHA4`: luminance (the red) and alpha (8 bits each here).
    pub const FORMAT_LUM4_ALPHA4: i32 = 7;
    /// `FORMAT_LUM8_ALPHA8`: luminance (the red) and alpha.
    pub const FORMAT_LUM8_ALPHA8: i32 = 8;
    /// `FORMAT_R3_G3_B2` (8 bits per channel here).
    pub const FORMAT_R3_G3_B2: i32 = 9;
    /// `FORMAT_CHANNEL8`: one 8-bit channel (kept as the red, and as the alpha), for
    /// LUMINANCE, INTENSITY or ALPHA textures.
    pub const FORMAT_CHANNEL8: i32 = 10;

    /// Whether images of `format` carry an alpha channel (CHANNEL8's one channel can serve
    /// as alpha).
    pub fn format_has_alpha(format: i32) -> bool {
        matches!(
            format,
            Self::FORMAT_RGBA
                | Self::FORMAT_RGB5_A1
                | Self::FORMAT_RGBA4
                | Self::FORMAT_LUM4_ALPHA4
                | Self::FORMAT_LUM8_ALPHA8
                | Self::FORMAT_CHANNEL8
        )
    }
    /// The largest image edge accepted.
    pub const MAX_EDGE: u32 = 16_384;

    /// An image of `width × height` RGBA pixels given top row first (what a decoded PNG
    /// holds), in one of the ten FORMAT_ constants, with `yUp = false`. The format says
    /// which channels the image has: a luminance format keeps the red as L (copied into
    /// green and blue), CHANNEL8 keeps the red as its one channel (copied into all four, so
    /// it serves an ALPHA texture too), and the texture stage takes the alpha of a format
    /// without alpha as 1, whatever the pixels hold.
    pub fn new(format: i32, width: u32, height: u32, pixels: Vec<[u8; 4]>) -> Result<Self> {
        if !(Self::FORMAT_RGB..=Self::FORMAT_CHANNEL8).contains(&format) {
            return Err(J3dError::IllegalArgument(format!(
                "ImageComponent2D format {format} is not one of FORMAT_RGB (1) … FORMAT_CHANNEL8 (10)"
            )));
        }
        let mut pixels = pixels;
        match format {
            // One channel: it is both the red (for L and I) and the alpha (for ALPHA).
            Self::FORMAT_CHANNEL8 => pixels.iter_mut().for_each(|p| *p = [p[0]; 4]),
            // Luminance and alpha: L is the red.
            Self::FORMAT_LUM4_ALPHA4 | Self::FORMAT_LUM8_ALPHA8 => pixels
                .iter_mut()
                .for_each(|p| *p = [p[0], p[0], p[0], p[3]]),
            _ => {}
        }
        if width == 0 || height == 0 || width > Self::MAX_EDGE || height > Self::MAX_EDGE {
            return Err(J3dError::IllegalArgument(format!(
                "ImageComponent2D size {width}x{height} is not in 1..={}",
                Self::MAX_EDGE
            )));
        }
        if pixels.len() != (width * height) as usize {
            return Err(J3dError::IllegalArgument(format!(
                "ImageComponent2D: {} pixels given for {width}x{height}",
                pixels.len()
            )));
        }
        Ok(Self(Component::new(
            "ImageComponent2D",
            ImageData {
                width,
                height,
                pixels,
                format,
                y_up: false,
            },
            bits(&[0, 1, 2]),
        )))
    }

    /// `getWidth()`.
    pub fn get_width(&self) -> u32 {
        self.0.read().width
    }

    /// `getHeight()`.
    pub fn get_height(&self) -> u32 {
        self.0.read().height
    }

    /// `getFormat()`.
    pub fn get_format(&self) -> i32 {
        self.0.read().format
    }

    /// `setYUp(boolean)`: row 0 of the pixels is the bottom of the picture.
    pub fn set_y_up(&self, y_up: bool) {
        self.0.write_unchecked().y_up = y_up;
    }

    /// The pixels, without a capability check (for renderers).
    pub fn data(&self) -> ImageData {
        self.0.read().clone()
    }
}

// ---------------------------------------------------------------------------------------------
// Texture, Texture2D

/// Which kind of texture a [`Texture`] is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TextureKind {
    /// A [`Texture2D`]: one image per level, looked up at (s, t).
    Texture2D,
    /// A [`TextureCubeMap`](crate::TextureCubeMap): six square images per level, looked up
    /// by a direction (s, t, r).
    CubeMap,
}

/// The fields of a [`Texture`].
#[derive(Clone)]
pub struct TextureValues {
    /// A 2D texture or a cube map.
    pub kind: TextureKind,
    /// Whether texturing is on (default true).
    pub enable: bool,
    /// BASE_LEVEL or MULTI_LEVEL_MIPMAP.
    pub mipmap_mode: i32,
    /// RGB, RGBA, …
    pub format: i32,
    /// Width of level 0.
    pub width: u32,
    /// Height of level 0.
    pub height: u32,
    /// WRAP (default), CLAMP, CLAMP_TO_EDGE or CLAMP_TO_BOUNDARY along s.
    pub boundary_mode_s: i32,
    /// The same along t.
    pub boundary_mode_t: i32,
    /// Minification filter (default BASE_LEVEL_POINT).
    pub min_filter: i32,
    /// Magnification filter (default BASE_LEVEL_POINT).
    pub mag_filter: i32,
    /// The boundary colour for CLAMP_TO_BOUNDARY (default transparent black).
    pub boundary_color: Color4f,
    /// The images, `images[face][level]`: one face for a Texture2D, six for a cube map
    /// (in the order POSITIVE_X, NEGATIVE_X, POSITIVE_Y, NEGATIVE_Y, POSITIVE_Z,
    /// NEGATIVE_Z), level 0 first.
    pub images: Vec<Vec<Option<ImageComponent2D>>>,
}

/// The constants every texture class has (Java's `Texture` fields, inherited by its
/// subclasses).
macro_rules! texture_constants {
    () => {
        /// `BASE_LEVEL`: one image.
        pub const BASE_LEVEL: i32 = 1;
        /// `MULTI_LEVEL_MIPMAP`.
        pub const MULTI_LEVEL_MIPMAP: i32 = 2;
        /// `RGB`.
        pub const RGB: i32 = 5;
        /// `INTENSITY`: one channel I (the image's red), used as (I, I, I, I).
        pub const INTENSITY: i32 = 1;
        /// `LUMINANCE`: one channel L (the image's red), used as (L, L, L) with no alpha.
        pub const LUMINANCE: i32 = 2;
        /// `ALPHA`: the image's alpha only; the colour is left as it is.
        pub const ALPHA: i32 = 3;
        /// `LUMINANCE_ALPHA`: L (the image's red) and the image's alpha.
        pub const LUMINANCE_ALPHA: i32 = 4;
        /// `RGBA`.
        pub const RGBA: i32 = 6;
        /// `CLAMP`.
        pub const CLAMP: i32 = 2;
        /// `WRAP` (the default).
        pub const WRAP: i32 = 3;
        /// `CLAMP_TO_EDGE`.
        pub const CLAMP_TO_EDGE: i32 = 4;
        /// `CLAMP_TO_BOUNDARY`.
        pub const CLAMP_TO_BOUNDARY: i32 = 5;
        /// `FASTEST` filter (nearest).
        pub const FASTEST: i32 = 0;
        /// `NICEST` filter (linear).
        pub const NICEST: i32 = 1;
        /// `BASE_LEVEL_POINT`: nearest texel (the default).
        pub const BASE_LEVEL_POINT: i32 = 2;
        /// `BASE_LEVEL_LINEAR`: bilinear.
        pub const BASE_LEVEL_LINEAR: i32 = 3;
        /// `MULTI_LEVEL_POINT`: the nearest texel of the nearest mipmap level (minification).
        pub const MULTI_LEVEL_POINT: i32 = 4;
        /// `MULTI_LEVEL_LINEAR`: bilinear in the two nearest levels, mixed (trilinear).
        pub const MULTI_LEVEL_LINEAR: i32 = 5;
    };
}
pub(crate) use texture_constants;

/// `javax.media.j3d.Texture`: what every texture has (its modes, filters and images).
/// [`Texture2D`] and [`TextureCubeMap`](crate::TextureCubeMap) are its two kinds, and each
/// turns into a `Texture` for `Appearance::set_texture`; both give access to these methods.
#[derive(Clone)]
pub struct Texture(pub(crate) Component<TextureValues>);
component_capabilities!(Texture);

impl Texture {
    texture_constants!();

    /// A texture of `kind` (one face, or six for a cube map) of `width × height` texels,
    /// after Java's constructor checks (`class` names the Java class in the messages).
    pub(crate) fn with_kind(
        kind: TextureKind,
        class: &'static str,
        mipmap_mode: i32,
        format: i32,
        (width, height): (i32, i32),
    ) -> Result<Self> {
        if !(1..=2).contains(&mipmap_mode) {
            return Err(J3dError::IllegalArgument(format!(
                "{class} mipmap mode {mipmap_mode} is not BASE_LEVEL or MULTI_LEVEL_MIPMAP"
            )));
        }
        if !(1..=6).contains(&format) {
            return Err(J3dError::IllegalArgument(format!(
                "{class} format {format} is not in 1..6"
            )));
        }
        if width < 1
            || height < 1
            || width as u32 > ImageComponent2D::MAX_EDGE
            || height as u32 > ImageComponent2D::MAX_EDGE
        {
            return Err(J3dError::IllegalArgument(format!(
                "{class} size {width}x{height} is not in 1..={}",
                ImageComponent2D::MAX_EDGE
            )));
        }
        let faces = match kind {
            TextureKind::Texture2D => 1,
            TextureKind::CubeMap => 6,
        };
        Ok(Self(Component::new(
            class,
            TextureValues {
                kind,
                enable: true,
                mipmap_mode,
                format,
                width: width as u32,
                height: height as u32,
                boundary_mode_s: Self::WRAP,
                boundary_mode_t: Self::WRAP,
                min_filter: Self::BASE_LEVEL_POINT,
                mag_filter: Self::BASE_LEVEL_POINT,
                boundary_color: Color4f::ZERO,
                images: vec![vec![None]; faces],
            },
            bits(&[0, 2, 4, 6, 8, 10, 12]),
        )))
    }

    /// `setImage` of face `face` (0 for a Texture2D): the image must measure exactly
    /// `(width >> level) × (height >> level)` (at least 1).
    pub(crate) fn set_face_image(
        &self,
        level: usize,
        face: usize,
        image: &ImageComponent2D,
    ) -> Result<()> {
        let class = self.0.class_name();
        // Checked before the write, so that a refused image changes nothing (not even the
        // change count a renderer keys its conversions by).
        let (width, height, mode) = {
            let v = self.0.read();
            (v.width, v.height, v.mipmap_mode)
        };
        let levels = match mode {
            Texture::MULTI_LEVEL_MIPMAP => width.max(height).ilog2() as usize + 1,
            _ => 1,
        };
        if level >= levels {
            return Err(J3dError::IllegalArgument(format!(
                "{class}.setImage: level {level} is not in 0..{levels} (a {width}x{height} {} texture has {levels} level{})",
                if levels == 1 {
                    "BASE_LEVEL"
                } else {
                    "MULTI_LEVEL_MIPMAP"
                },
                if levels == 1 { "" } else { "s" }
            )));
        }
        let (w, h) = ((width >> level).max(1), (height >> level).max(1));
        let d = image.0.read();
        if d.width != w || d.height != h {
            return Err(J3dError::IllegalArgument(format!(
                "{class}.setImage: level {level} needs a {w}x{h} image, got {}x{}",
                d.width, d.height
            )));
        }
        drop(d);
        let mut v = self.0.write_checked(1, "setImage")?;
        let levels = &mut v.images[face];
        if levels.len() <= level {
            levels.resize(level + 1, None);
        }
        levels[level] = Some(image.clone());
        Ok(())
    }

    fn check_mode(mode: i32) -> Result<i32> {
        if (2..=5).contains(&mode) {
            Ok(mode)
        } else {
            Err(J3dError::IllegalArgument(format!(
                "boundary mode {mode} is not CLAMP, WRAP, CLAMP_TO_EDGE or CLAMP_TO_BOUNDARY"
            )))
        }
    }

    /// `setBoundaryModeS(int)`.
    pub fn set_boundary_mode_s(&self, mode: i32) -> Result<()> {
        let mode = Self::check_mode(mode)?;
        self.0.write_checked(3, "setBoundaryModeS")?.boundary_mode_s = mode;
        Ok(())
    }

    /// `setBoundaryModeT(int)`.
    pub fn set_boundary_mode_t(&self, mode: i32) -> Result<()> {
        let mode = Self::check_mode(mode)?;
        self.0.write_checked(3, "setBoundaryModeT")?.boundary_mode_t = mode;
        Ok(())
    }

    fn check_filter(f: i32) -> Result<i32> {
        if (0..=5).contains(&f) {
            Ok(f)
        } else {
            Err(J3dError::IllegalArgument(format!(
                "texture filter {f} is not FASTEST, NICEST, BASE_LEVEL_POINT, BASE_LEVEL_LINEAR, MULTI_LEVEL_POINT or MULTI_LEVEL_LINEAR"
            )))
        }
    }

    /// `setMinFilter(int)`.
    pub fn set_min_filter(&self, f: i32) -> Result<()> {
        let f = Self::check_filter(f)?;
        self.0.write_checked(5, "setMinFilter")?.min_filter = f;
        Ok(())
    }

    /// `setMagFilter(int)`: FASTEST, NICEST, BASE_LEVEL_POINT or BASE_LEVEL_LINEAR (a
    /// magnified texture has no smaller level to go to, and Java 3D refuses the MULTI_LEVEL
    /// filters here).
    pub fn set_mag_filter(&self, f: i32) -> Result<()> {
        let f = Self::check_filter(f)?;
        if f > Self::BASE_LEVEL_LINEAR {
            return Err(J3dError::IllegalArgument(format!(
                "setMagFilter: {f} is a MULTI_LEVEL filter, for minification only"
            )));
        }
        self.0.write_checked(5, "setMagFilter")?.mag_filter = f;
        Ok(())
    }

    /// `setBoundaryColor(Color4f)`.
    pub fn set_boundary_color(&self, c: Color4f) -> Result<()> {
        if !c.is_finite() {
            return Err(J3dError::IllegalArgument(format!(
                "boundary colour must be finite, got {c:?}"
            )));
        }
        self.0.write_checked(3, "setBoundaryColor")?.boundary_color = c;
        Ok(())
    }

    /// `setEnable(boolean)`.
    pub fn set_enable(&self, on: bool) -> Result<()> {
        self.0.write_checked(13, "setEnable")?.enable = on;
        Ok(())
    }

    /// `getWidth()`.
    pub fn get_width(&self) -> u32 {
        self.0.read().width
    }

    /// `getHeight()`.
    pub fn get_height(&self) -> u32 {
        self.0.read().height
    }

    /// A 2D texture or a cube map.
    pub fn kind(&self) -> TextureKind {
        self.0.read().kind
    }

    /// The fields, without a capability check (for renderers).
    pub fn values(&self) -> TextureValues {
        self.0.read().clone()
    }
}

/// `javax.media.j3d.Texture2D`: an image (per mipmap level) looked up at (s, t). The
/// methods every texture has are [`Texture`]'s.
#[derive(Clone)]
pub struct Texture2D(Texture);

/// A kind of texture (Java's subclasses of `Texture`): it dereferences to the [`Texture`]
/// it wraps, for the methods all textures share, and turns into one for
/// `Appearance::set_texture`.
macro_rules! texture_subclass {
    ($kind:ident) => {
        impl std::ops::Deref for $kind {
            type Target = $crate::texture::Texture;
            fn deref(&self) -> &$crate::texture::Texture {
                &self.0
            }
        }

        impl From<$kind> for $crate::texture::Texture {
            fn from(t: $kind) -> $crate::texture::Texture {
                t.0
            }
        }

        impl From<$kind> for Option<$crate::texture::Texture> {
            fn from(t: $kind) -> Option<$crate::texture::Texture> {
                Some(t.0)
            }
        }
    };
}
pub(crate) use texture_subclass;

texture_subclass!(Texture2D);

impl Texture2D {
    texture_constants!();

    /// `new Texture2D(int mipMapMode, int format, int width, int height)`.
    pub fn new(mipmap_mode: i32, format: i32, width: i32, height: i32) -> Result<Self> {
        Texture::with_kind(
            TextureKind::Texture2D,
            "Texture2D",
            mipmap_mode,
            format,
            (width, height),
        )
        .map(Self)
    }

    /// `setImage(int level, ImageComponent2D image)`: the image must measure exactly
    /// `(width >> level) × (height >> level)` (at least 1).
    pub fn set_image(&self, level: usize, image: &ImageComponent2D) -> Result<()> {
        self.0.set_face_image(level, 0, image)
    }
}

// ---------------------------------------------------------------------------------------------
// TextureAttributes

/// The fields of a [`TextureAttributes`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TextureAttributesValues {
    /// MODULATE, DECAL, BLEND, REPLACE (default) or COMBINE.
    pub mode: i32,
    /// The colour BLEND mixes towards (and COMBINE's constant colour).
    pub blend_color: Color4f,
    /// What COMBINE computes.
    pub combine: Combine,
    /// The texture transform, applied to (s, t, r, q) before the lookup (default identity).
    pub transform: Transform3D,
}

/// The COMBINE settings of a TextureAttributes: for the colour and for the alpha, an
/// operation on up to three arguments, each a source (fragment, texel, constant colour)
/// through a function (its colour or alpha, or one minus either), then a scale.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Combine {
    /// COMBINE_REPLACE … COMBINE_DOT3 for the colour (COMBINE_MODULATE).
    pub rgb_mode: i32,
    /// The same for the alpha (COMBINE_MODULATE).
    pub alpha_mode: i32,
    /// The sources of arguments 0, 1, 2 of the colour (texture, previous, constant).
    pub rgb_source: [i32; 3],
    /// The sources of the alpha's arguments.
    pub alpha_source: [i32; 3],
    /// The functions of the colour's arguments (COMBINE_SRC_COLOR).
    pub rgb_function: [i32; 3],
    /// The functions of the alpha's arguments (COMBINE_SRC_ALPHA).
    pub alpha_function: [i32; 3],
    /// 1, 2 or 4.
    pub rgb_scale: i32,
    /// 1, 2 or 4.
    pub alpha_scale: i32,
}

impl Default for Combine {
    fn default() -> Combine {
        use TextureAttributes as T;
        let sources = [
            T::COMBINE_TEXTURE_COLOR,
            T::COMBINE_PREVIOUS_TEXTURE_UNIT_STATE,
            T::COMBINE_CONSTANT_COLOR,
        ];
        Combine {
            rgb_mode: T::COMBINE_MODULATE,
            alpha_mode: T::COMBINE_MODULATE,
            rgb_source: sources,
            alpha_source: sources,
            rgb_function: [T::COMBINE_SRC_COLOR; 3],
            alpha_function: [T::COMBINE_SRC_ALPHA; 3],
            rgb_scale: 1,
            alpha_scale: 1,
        }
    }
}

/// `javax.media.j3d.TextureAttributes`: how the texel combines with the lit colour.
#[derive(Clone)]
pub struct TextureAttributes(pub(crate) Component<TextureAttributesValues>);
component_capabilities!(TextureAttributes);

impl Default for TextureAttributes {
    fn default() -> Self {
        Self::new()
    }
}

impl TextureAttributes {
    /// `MODULATE`: C·T.
    pub const MODULATE: i32 = 2;
    /// `DECAL`: C·(1 − Tα) + T·Tα.
    pub const DECAL: i32 = 3;
    /// `BLEND`: C·(1 − T) + Cb·T.
    pub const BLEND: i32 = 4;
    /// `REPLACE` (the default): T.
    pub const REPLACE: i32 = 5;
    /// `COMBINE`: the operations set with the `set_combine_*` methods.
    pub const COMBINE: i32 = 6;
    /// `COMBINE_REPLACE`: A0.
    pub const COMBINE_REPLACE: i32 = 0;
    /// `COMBINE_MODULATE`: A0·A1.
    pub const COMBINE_MODULATE: i32 = 1;
    /// `COMBINE_ADD`: A0 + A1.
    pub const COMBINE_ADD: i32 = 2;
    /// `COMBINE_ADD_SIGNED`: A0 + A1 − ½.
    pub const COMBINE_ADD_SIGNED: i32 = 3;
    /// `COMBINE_SUBTRACT`: A0 − A1.
    pub const COMBINE_SUBTRACT: i32 = 4;
    /// `COMBINE_INTERPOLATE`: A0·A2 + A1·(1 − A2).
    pub const COMBINE_INTERPOLATE: i32 = 5;
    /// `COMBINE_DOT3`: 4·((A0 − ½)·(A1 − ½)), the dot product of two encoded vectors, in
    /// every channel (the lecture's per-pixel bump mapping in one texture stage).
    pub const COMBINE_DOT3: i32 = 6;
    /// `COMBINE_OBJECT_COLOR`: the fragment's colour.
    pub const COMBINE_OBJECT_COLOR: i32 = 0;
    /// `COMBINE_TEXTURE_COLOR`: the texel.
    pub const COMBINE_TEXTURE_COLOR: i32 = 1;
    /// `COMBINE_CONSTANT_COLOR`: the texture blend colour.
    pub const COMBINE_CONSTANT_COLOR: i32 = 2;
    /// `COMBINE_PREVIOUS_TEXTURE_UNIT_STATE`: with one texture unit, the fragment's colour.
    pub const COMBINE_PREVIOUS_TEXTURE_UNIT_STATE: i32 = 3;
    /// `COMBINE_SRC_COLOR`.
    pub const COMBINE_SRC_COLOR: i32 = 0;
    /// `COMBINE_ONE_MINUS_SRC_COLOR`.
    pub const COMBINE_ONE_MINUS_SRC_COLOR: i32 = 1;
    /// `COMBINE_SRC_ALPHA`.
    pub const COMBINE_SRC_ALPHA: i32 = 2;
    /// `COMBINE_ONE_MINUS_SRC_ALPHA`.
    pub const COMBINE_ONE_MINUS_SRC_ALPHA: i32 = 3;
    /// `ALLOW_MODE_WRITE`.
    pub const ALLOW_MODE_WRITE: u32 = 1;
    /// `ALLOW_COMBINE_READ`.
    pub const ALLOW_COMBINE_READ: u32 = 8;
    /// `ALLOW_TRANSFORM_READ`.
    pub const ALLOW_TRANSFORM_READ: u32 = 4;
    /// `ALLOW_TRANSFORM_WRITE`.
    pub const ALLOW_TRANSFORM_WRITE: u32 = 5;
    /// `ALLOW_COMBINE_WRITE`.
    pub const ALLOW_COMBINE_WRITE: u32 = 9;

    /// `new TextureAttributes()`: REPLACE.
    pub fn new() -> Self {
        Self(Component::new(
            "TextureAttributes",
            TextureAttributesValues {
                mode: Self::REPLACE,
                blend_color: Color4f::ZERO,
                combine: Combine::default(),
                transform: Transform3D::new(),
            },
            bits(&[0, 2, 4, 6, Self::ALLOW_COMBINE_READ]),
        ))
    }

    /// `setTextureMode(int)`: MODULATE, DECAL, BLEND, REPLACE or COMBINE.
    pub fn set_texture_mode(&self, mode: i32) -> Result<()> {
        if !(2..=6).contains(&mode) {
            return Err(J3dError::IllegalArgument(format!(
                "texture mode {mode} is not MODULATE, DECAL, BLEND, REPLACE or COMBINE"
            )));
        }
        self.0
            .write_checked(Self::ALLOW_MODE_WRITE, "setTextureMode")?
            .mode = mode;
        Ok(())
    }

    /// `setTextureBlendColor(Color4f)`.
    pub fn set_texture_blend_color(&self, c: Color4f) -> Result<()> {
        if !c.is_finite() {
            return Err(J3dError::IllegalArgument(format!(
                "blend colour must be finite, got {c:?}"
            )));
        }
        self.0.write_checked(3, "setTextureBlendColor")?.blend_color = c;
        Ok(())
    }

    /// `setTextureTransform(Transform3D)`: the matrix applied to the texture coordinates
    /// (s, t, r, q) before the lookup. With a cube map and REFLECTION_MAP it can turn the
    /// eye-space reflection vector back into the virtual world, so that the environment
    /// stays put when the viewer moves.
    /// Its entries must lie within ±[`MAX_TEXTURE_COORDINATE`].
    pub fn set_texture_transform(&self, t: &Transform3D) -> Result<()> {
        if !t.is_finite() {
            return Err(J3dError::IllegalArgument(
                "TextureAttributes.setTextureTransform: the matrix has a NaN or infinite entry"
                    .into(),
            ));
        }
        let m = t.to_row_major();
        if let Some(e) = m.iter().find(|e| e.abs() > MAX_TEXTURE_COORDINATE as f64) {
            return Err(J3dError::IllegalArgument(format!(
                "TextureAttributes.setTextureTransform: the entry {e:?} is beyond ±{MAX_TEXTURE_COORDINATE} \
                 (2^24): the texture coordinates it makes would have no fraction left in the \
                 single precision the renderer works in, or overflow it"
            )));
        }
        self.0
            .write_checked(Self::ALLOW_TRANSFORM_WRITE, "setTextureTransform")?
            .transform = *t;
        Ok(())
    }

    /// `getTextureTransform(Transform3D)`.
    pub fn get_texture_transform(&self) -> Result<Transform3D> {
        Ok(self
            .0
            .read_checked(Self::ALLOW_TRANSFORM_READ, "getTextureTransform")?
            .transform)
    }

    /// The fields, without a capability check.
    pub fn values(&self) -> TextureAttributesValues {
        *self.0.read()
    }

    fn combine(&self, method: &str, f: impl FnOnce(&mut Combine)) -> Result<()> {
        f(&mut self
            .0
            .write_checked(Self::ALLOW_COMBINE_WRITE, method)?
            .combine);
        Ok(())
    }

    /// `setCombineRgbMode(int)`: COMBINE_REPLACE … COMBINE_DOT3.
    pub fn set_combine_rgb_mode(&self, mode: i32) -> Result<()> {
        let mode = check_range(mode, 0..=6, "setCombineRgbMode", "a COMBINE_ mode")?;
        self.combine("setCombineRgbMode", |c| c.rgb_mode = mode)
    }

    /// `setCombineAlphaMode(int)`.
    pub fn set_combine_alpha_mode(&self, mode: i32) -> Result<()> {
        let mode = check_range(mode, 0..=6, "setCombineAlphaMode", "a COMBINE_ mode")?;
        self.combine("setCombineAlphaMode", |c| c.alpha_mode = mode)
    }

    /// `setCombineRgbSource(int index, int src)`: argument 0, 1 or 2 from a COMBINE_ source.
    pub fn set_combine_rgb_source(&self, index: usize, src: i32) -> Result<()> {
        let (i, src) = check_argument(index, src, "setCombineRgbSource", "a COMBINE_ source")?;
        self.combine("setCombineRgbSource", |c| c.rgb_source[i] = src)
    }

    /// `setCombineAlphaSource(int index, int src)`.
    pub fn set_combine_alpha_source(&self, index: usize, src: i32) -> Result<()> {
        let (i, src) = check_argument(index, src, "setCombineAlphaSource", "a COMBINE_ source")?;
        self.combine("setCombineAlphaSource", |c| c.alpha_source[i] = src)
    }

    /// `setCombineRgbFunction(int index, int function)`: COMBINE_SRC_COLOR … ONE_MINUS_SRC_ALPHA.
    pub fn set_combine_rgb_function(&self, index: usize, function: i32) -> Result<()> {
        let (i, f) = check_argument(
            index,
            function,
            "setCombineRgbFunction",
            "a COMBINE_ function",
        )?;
        self.combine("setCombineRgbFunction", |c| c.rgb_function[i] = f)
    }

    /// `setCombineAlphaFunction(int index, int function)`: COMBINE_SRC_ALPHA or
    /// COMBINE_ONE_MINUS_SRC_ALPHA.
    pub fn set_combine_alpha_function(&self, index: usize, function: i32) -> Result<()> {
        if function != Self::COMBINE_SRC_ALPHA && function != Self::COMBINE_ONE_MINUS_SRC_ALPHA {
            return Err(J3dError::IllegalArgument(format!(
                "setCombineAlphaFunction: {function} is not COMBINE_SRC_ALPHA or COMBINE_ONE_MINUS_SRC_ALPHA"
            )));
        }
        let (i, f) = check_argument(index, function, "setCombineAlphaFunction", "a function")?;
        self.combine("setCombineAlphaFunction", |c| c.alpha_function[i] = f)
    }

    /// `setCombineRgbScale(int)`: 1, 2 or 4.
    pub fn set_combine_rgb_scale(&self, scale: i32) -> Result<()> {
        let scale = check_scale(scale, "setCombineRgbScale")?;
        self.combine("setCombineRgbScale", |c| c.rgb_scale = scale)
    }

    /// `setCombineAlphaScale(int)`: 1, 2 or 4.
    pub fn set_combine_alpha_scale(&self, scale: i32) -> Result<()> {
        let scale = check_scale(scale, "setCombineAlphaScale")?;
        self.combine("setCombineAlphaScale", |c| c.alpha_scale = scale)
    }
}

fn check_range(
    v: i32,
    range: std::ops::RangeInclusive<i32>,
    method: &str,
    what: &str,
) -> Result<i32> {
    if range.contains(&v) {
        Ok(v)
    } else {
        Err(J3dError::IllegalArgument(format!(
            "TextureAttributes.{method}: {v} is not {what}"
        )))
    }
}

/// An argument index (0, 1, 2) and a source or function (0 … 3).
fn check_argument(index: usize, v: i32, method: &str, what: &str) -> Result<(usize, i32)> {
    if index > 2 {
        return Err(J3dError::IllegalArgument(format!(
            "TextureAttributes.{method}: argument {index} is not 0, 1 or 2"
        )));
    }
    Ok((index, check_range(v, 0..=3, method, what)?))
}

fn check_scale(scale: i32, method: &str) -> Result<i32> {
    if matches!(scale, 1 | 2 | 4) {
        Ok(scale)
    } else {
        Err(J3dError::IllegalArgument(format!(
            "TextureAttributes.{method}: {scale} is not 1, 2 or 4"
        )))
    }
}

// ---------------------------------------------------------------------------------------------
// BumpMap (our extension)

/// How a [`BumpMap`] perturbs the normal.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum BumpKind {
    /// The lecture's bump mapping: the image's red channel is a height B(s, t) (times
    /// `scale`), and the normal n becomes (n + d)/|n + d| with
    /// d = (∂B/∂s·(n × ∂P/∂t) − ∂B/∂t·(n × ∂P/∂s))/|n|.
    Height {
        /// Height per unit of the red channel (0..1).
        scale: f32,
    },
    /// A tangent-space normal map: the colour (r, g, b) is the normal 2·(r, g, b) − 1 in the
    /// frame (∂P/∂s, ∂P/∂t, n).
    Normal,
}

/// The fields of a [`BumpMap`].
#[derive(Clone, Debug)]
pub struct BumpMapValues {
    /// The height or normal image, looked up with the shape's texture coordinates.
    pub image: ImageComponent2D,
    /// Height map or normal map.
    pub kind: BumpKind,
}

/// Bump mapping (not in Java 3D, which has no direct equivalent: our extension on the
/// Appearance, `Appearance::set_bump_map`). It works per pixel, so a bump-mapped shape is
/// always Phong shaded.
#[derive(Clone)]
pub struct BumpMap(pub(crate) Component<BumpMapValues>);
component_capabilities!(BumpMap);

impl BumpMap {
    /// A height map: the red channel times `scale` is the height B(s, t).
    pub fn height_map(image: &ImageComponent2D, scale: f32) -> Result<Self> {
        if !scale.is_finite() {
            return Err(J3dError::IllegalArgument(format!(
                "bump scale must be finite, got {scale}"
            )));
        }
        Ok(Self(Component::new(
            "BumpMap",
            BumpMapValues {
                image: image.clone(),
                kind: BumpKind::Height { scale },
            },
            0,
        )))
    }

    /// A tangent-space normal map.
    pub fn normal_map(image: &ImageComponent2D) -> Self {
        Self(Component::new(
            "BumpMap",
            BumpMapValues {
                image: image.clone(),
                kind: BumpKind::Normal,
            },
            0,
        ))
    }

    /// The fields.
    pub fn values(&self) -> BumpMapValues {
        self.0.read().clone()
    }
}
