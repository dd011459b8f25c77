//! Converted textures kept from one snapshot to the next.
//!
//! Turning a texture's images into [`Texels`] (flipped rows, floats, the format's channels)
//! costs time in proportion to its texels: about 1 ms for a 6 × 256² cube map, and it was
//! paid once per shape that uses the texture (six for a Box), every frame. The cache keeps
//! each conversion for as long as the texture is in the scene, stamped with the change counts of
//! the texture and of its images, and converts again only when a stamp differs, the way an
//! OpenGL driver keeps a texture object until its image is replaced.

use crate::texturing::Texels;
use j3d_core::Texture;
use std::collections::HashMap;
use std::sync::Arc;

/// The object ids and change counts of a texture and its images.
type Stamp = Vec<(usize, u64)>;

struct Entry {
    /// Held so that the id cannot be reused by another texture while the entry lives.
    _texture: Texture,
    stamp: Stamp,
    texels: Option<Arc<Texels>>,
    used: bool,
}

/// The converted textures of the last snapshots, by texture.
#[derive(Default)]
pub struct TextureCache {
    entries: HashMap<usize, Entry>,
}

impl TextureCache {
    /// The texels of `texture` (`None` when it is disabled or lacks an image), converted
    /// now or kept from before when neither the texture nor its images changed since.
    pub fn texels(&mut self, texture: &Texture) -> Option<Arc<Texels>> {
        let stamp = stamp(texture);
        let id = texture.object_id();
        let entry = match self.entries.get_mut(&id) {
            Some(e) if e.stamp == stamp => e,
            _ => {
                self.entries.insert(
                    id,
                    Entry {
                        _texture: texture.clone(),
                        stamp,
                        texels: Texels::from_texture(texture),
                        used: false,
                    },
                );
                self.entries.get_mut(&id).expect("just inserted")
            }
        };
        entry.used = true;
        entry.texels.clone()
    }

    /// Forgets the textures not asked for since the last sweep (a snapshot sweeps when it
    /// is done, so the cache holds the textures of the scene on screen).
    pub fn sweep(&mut self) {
        self.entries.retain(|_, e| std::mem::take(&mut e.used));
    }

    /// How many textures the cache holds.
    pub fn len(&self) -> usize {
        self.entries.len()
    }

    /// True when the cache holds none.
    pub fn is_empty(&self) -> bool {
        self.entries.is_empty()
    }
}

fn stamp(texture: &Texture) -> Stamp {
    let v = texture.values();
    std::iter::once((texture.object_id(), texture.change_count()))
        .chain(
            v.images
                .iter()
                .flatten()
                .flatten()
                .map(|i| (i.object_id(), i.change_count())),
        )
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use j3d_core::{ImageComponent2D, Texture2D};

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
        let mut cache = TextureCache::default();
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
    fn sweeping_forgets_textures_no_longer_used() {
        let (t, _) = texture();
        let (u, _) = texture();
        let mut cache = TextureCache::default();
        cache.texels(&t);
        cache.texels(&u);
        cache.sweep();
        assert_eq!(cache.len(), 2);
        cache.texels(&u);
        cache.sweep();
        assert_eq!(cache.len(), 1, "t was not used since the last sweep");
        cache.sweep();
        assert!(cache.is_empty());
    }
}
