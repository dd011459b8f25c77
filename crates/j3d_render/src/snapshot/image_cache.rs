//! Converted textures and background images kept from one snapshot to the next.
//!
//! Turning a texture's images into [`Texels`] (flipped rows, floats, the format's channels)
//! costs time in proportion to its texels: about 1 ms for a 6 × 256² cube map, and it was
//! paid once per shape that uses the texture (six for a Box), every frame; a 1024 × 768
//! background image cost about as much. The cache keeps each conversion for as long as the
//! scene uses it, stamped with the change counts of the node components it came from, and
//! converts again only when a stamp differs, the way an OpenGL driver keeps a texture
//! object until its image is replaced.

use crate::shading::{BackgroundImage, Texels};
use j3d_core::{ImageComponent2D, Texture};
use std::collections::HashMap;
use std::sync::Arc;

/// The object ids and change counts of the components a conversion read.
type Stamp = Vec<(usize, u64)>;

struct Entry<T, K> {
    /// Held so that the id cannot be reused by another component while the entry lives.
    _source: K,
    stamp: Stamp,
    converted: T,
    used: bool,
}

/// Conversions by the id of the component they came from.
struct Conversions<T, K>(HashMap<usize, Entry<T, K>>);

impl<T: Clone, K: Clone> Conversions<T, K> {
    /// The conversion of `source`, made now by `convert` or kept from before when `stamp`
    /// is unchanged.
    fn get(&mut self, id: usize, source: &K, stamp: Stamp, convert: impl FnOnce() -> T) -> T {
        let entry = match self.0.get_mut(&id) {
            Some(e) if e.stamp == stamp => e,
            _ => {
                self.0.insert(
                    id,
                    Entry {
                        _source: source.clone(),
                        stamp,
                        converted: convert(),
                        used: false,
                    },
                );
                self.0.get_mut(&id).expect("just inserted")
            }
        };
        entry.used = true;
        entry.converted.clone()
    }

    fn sweep(&mut self) {
        self.0.retain(|_, e| std::mem::take(&mut e.used));
    }
}

impl<T, K> Default for Conversions<T, K> {
    fn default() -> Self {
        Self(HashMap::new())
    }
}

/// The converted textures and background images of the last snapshots.
#[derive(Default)]
pub struct ImageCache {
    textures: Conversions<Option<Arc<Texels>>, Texture>,
    backgrounds: Conversions<Arc<BackgroundImage>, ImageComponent2D>,
}

impl ImageCache {
    /// The texels of `texture` (`None` when it is disabled or lacks an image), converted
    /// now or kept from before when neither the texture nor its images changed since.
    pub fn texels(&mut self, texture: &Texture) -> Option<Arc<Texels>> {
        let v = texture.values();
        let stamp = std::iter::once((texture.object_id(), texture.change_count()))
            .chain(
                v.images
                    .iter()
                    .flatten()
                    .flatten()
                    .map(|i| (i.object_id(), i.change_count())),
            )
            .collect();
        self.textures.get(texture.object_id(), texture, stamp, || {
            Texels::from_texture(texture)
        })
    }

    /// The background image of `image` in scale mode `mode`, converted now or kept.
    pub fn background(&mut self, image: &ImageComponent2D, mode: i32) -> Arc<BackgroundImage> {
        // The mode is part of the stamp: the same image may serve another mode later.
        let stamp = vec![
            (image.object_id(), image.change_count()),
            (mode as usize, 0),
        ];
        self.backgrounds.get(image.object_id(), image, stamp, || {
            BackgroundImage::new(image, mode)
        })
    }

    /// Forgets what was not asked for since the last sweep (a snapshot sweeps when it is
    /// done, so the cache holds what the scene on screen uses).
    pub fn sweep(&mut self) {
        self.textures.sweep();
        self.backgrounds.sweep();
    }

    /// How many textures and background images the cache holds.
    pub fn len(&self) -> usize {
        self.textures.0.len() + self.backgrounds.0.len()
    }

    /// True when the cache holds none.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use j3d_core::{Background, Texture2D};

    fn texture() -> (Texture2D, ImageComponent2D) {
        let t = Texture2D::new(Texture2D::BASE_LEVEL, Texture2D::RGB, 2, 2).unwrap();
        let image =
            ImageComponent2D::new(ImageComponent2D::FORMAT_RGB, 2, 2, vec![[9, 0, 0, 255]; 4])
                .unwrap();
        t.set_image(0, &image).unwrap();
        (t, image)
    }

    #[test]
    fn a_texture_is_converted_once_until_it_changes() {
        let (t, image) = texture();
        let mut cache = ImageCache::default();
        let a = cache.texels(&t).unwrap();
        let b = cache.texels(&t).unwrap();
        assert!(Arc::ptr_eq(&a, &b), "kept");
        t.set_mag_filter(Texture::BASE_LEVEL_LINEAR).unwrap();
        let c = cache.texels(&t).unwrap();
        assert!(
            !Arc::ptr_eq(&a, &c),
            "a setter on the texture converts again"
        );
        image.set_y_up(true);
        let d = cache.texels(&t).unwrap();
        assert!(!Arc::ptr_eq(&c, &d), "so does a change of its image");
        assert_eq!(cache.len(), 1);
    }

    #[test]
    fn a_background_image_is_converted_again_for_another_mode() {
        let (_, image) = texture();
        let mut cache = ImageCache::default();
        let a = cache.background(&image, Background::SCALE_REPEAT);
        assert!(Arc::ptr_eq(
            &a,
            &cache.background(&image, Background::SCALE_REPEAT)
        ));
        let b = cache.background(&image, Background::SCALE_FIT_ALL);
        assert_eq!(b.mode, Background::SCALE_FIT_ALL);
        image.set_y_up(true);
        assert!(!Arc::ptr_eq(
            &b,
            &cache.background(&image, Background::SCALE_FIT_ALL)
        ));
    }

    #[test]
    fn sweeping_forgets_what_is_no_longer_used() {
        let (t, _) = texture();
        let (u, image) = texture();
        let mut cache = ImageCache::default();
        cache.texels(&t);
        cache.texels(&u);
        cache.background(&image, Background::SCALE_NONE);
        cache.sweep();
        assert_eq!(cache.len(), 3);
        cache.texels(&u);
        cache.sweep();
        assert_eq!(
            cache.len(),
            1,
            "t and the background were not used since the last sweep"
        );
        cache.sweep();
        assert!(cache.is_empty());
    }
}
