//! # j3d_output: picture files that an error never destroys
//!
//! Every picture the `j3d` command writes (`render -o`, `bench -o`, `view --screenshot`)
//! goes through a [`PictureFile`]. Its format comes from the extension and is checked when
//! the path is given, before anything is rendered ([`SUPPORTED`] lists the extensions).
//! [`PictureFile::write`] encodes the picture into a temporary file in the target's folder
//! and renames that file over the target only once it is complete, so a failure at any step
//! (an unwritable folder, a full disk, a target that is a folder) leaves an existing file
//! as it was, byte for byte.

use image::{DynamicImage, ImageFormat};
use std::fs;
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};

/// The extensions of the formats a picture file can have (in any case), as messages and
/// help texts list them.
pub const SUPPORTED: &str = ".png, .jpg or .jpeg";

/// The format of a picture file.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// `.png`: lossless, with the picture's alpha channel if it has one.
    Png,
    /// `.jpg` or `.jpeg`: the image crate's JPEG encoder at its default quality (75); an
    /// alpha channel is dropped.
    Jpeg,
}

impl Format {
    /// The format `path`'s extension names, if it is one of [`SUPPORTED`].
    pub fn of(path: &Path) -> Result<Format, OutputError> {
        let extension = path
            .extension()
            .map(|e| e.to_string_lossy().to_ascii_lowercase());
        match extension.as_deref() {
            Some("png") => Ok(Format::Png),
            Some("jpg" | "jpeg") => Ok(Format::Jpeg),
            _ => Err(OutputError::Unsupported {
                path: path.to_path_buf(),
                extension,
            }),
        }
    }

    fn image_format(self) -> ImageFormat {
        match self {
            Format::Png => ImageFormat::Png,
            Format::Jpeg => ImageFormat::Jpeg,
        }
    }
}

/// Why a picture file cannot be written.
#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    /// The path's extension names no format of [`SUPPORTED`] (or there is none).
    #[error("cannot write {}: {}", path.display(), unsupported(extension.as_deref()))]
    Unsupported {
        /// The path given.
        path: PathBuf,
        /// Its extension, lower case, if it has one.
        extension: Option<String>,
    },
    /// Creating, encoding or renaming the file failed; the target was left as it was.
    #[error("cannot write {}: {source}", path.display())]
    Write {
        /// The path given.
        path: PathBuf,
        /// What failed.
        #[source]
        source: image::ImageError,
    },
}

fn unsupported(extension: Option<&str>) -> String {
    match extension {
        Some(e) => format!(".{e} is not a format j3d writes (use {SUPPORTED})"),
        None => format!("the file name has no extension to choose the format by (use {SUPPORTED})"),
    }
}

/// A file to write a picture to, its format known from its extension.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PictureFile {
    path: PathBuf,
    format: Format,
}

impl PictureFile {
    /// The picture file at `path`; an extension outside [`SUPPORTED`] is an error. Nothing
    /// is created yet.
    pub fn new(path: impl Into<PathBuf>) -> Result<PictureFile, OutputError> {
        let path = path.into();
        let format = Format::of(&path)?;
        Ok(PictureFile { path, format })
    }

    /// The path given.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The format its extension names.
    pub fn format(&self) -> Format {
        self.format
    }

    /// Writes `picture`, replacing the file if it exists (and keeping its permissions; a
    /// read-only file is refused, as creating it would be; a symbolic link is written
    /// through). The picture is encoded as by `image`'s `save` (the same bytes) into a
    /// temporary file beside the target, which is renamed over the target once complete:
    /// on any error the target is as it was and the temporary file is gone.
    pub fn write(&self, picture: &DynamicImage) -> Result<(), OutputError> {
        self.replace(picture).map_err(|source| OutputError::Write {
            path: self.path.clone(),
            source,
        })
    }

    fn replace(&self, picture: &DynamicImage) -> image::ImageResult<()> {
        // An existing file (through any symbolic link) is replaced where it lies.
        let target = fs::canonicalize(&self.path).unwrap_or_else(|_| self.path.clone());
        let existing = fs::metadata(&target).ok();
        if existing
            .as_ref()
            .is_some_and(|m| m.is_file() && m.permissions().readonly())
        {
            return Err(
                io::Error::new(io::ErrorKind::PermissionDenied, "the file is read-only").into(),
            );
        }
        let folder = match target.parent() {
            Some(p) if !p.as_os_str().is_empty() => p,
            _ => Path::new("."),
        };
        let mut builder = tempfile::Builder::new();
        builder.prefix(".j3d-").suffix(".part");
        // Created as `File::create` creates a file: read-write for all, less the umask.
        #[cfg(unix)]
        builder.permissions(std::os::unix::fs::PermissionsExt::from_mode(0o666));
        let mut part = builder.tempfile_in(folder)?;
        if let Some(m) = existing.filter(|m| m.is_file()) {
            part.as_file().set_permissions(m.permissions())?;
        }
        {
            let mut w = BufWriter::new(part.as_file_mut());
            picture.write_to(&mut w, self.format.image_format())?;
            w.flush()?;
        }
        part.as_file().sync_all()?;
        part.persist(&target).map_err(|e| e.error)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use image::{Rgb, RgbImage, Rgba, RgbaImage};

    fn picture() -> RgbaImage {
        RgbaImage::from_fn(37, 21, |x, y| {
            Rgba([(x * 7) as u8, (y * 11) as u8, 200, 255])
        })
    }

    /// The files left in `dir` other than `keep`.
    fn others(dir: &Path, keep: &[&str]) -> Vec<String> {
        fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .filter(|n| !keep.contains(&n.as_str()))
            .collect()
    }

    #[test]
    fn formats_come_from_the_extension() {
        for (name, want) in [
            ("a.png", Format::Png),
            ("dir.x/A.PNG", Format::Png),
            ("a.jpg", Format::Jpeg),
            ("a.JPEG", Format::Jpeg),
        ] {
            assert_eq!(PictureFile::new(name).unwrap().format(), want, "{name}");
        }
        for (name, says) in [
            (
                "x.bmp",
                ".bmp is not a format j3d writes (use .png, .jpg or .jpeg)",
            ),
            ("x.gif", ".gif is not"),
            ("x.TIFF", ".tiff is not"),
            ("x.webp", ".webp is not"),
            ("picture", "no extension"),
        ] {
            let e = PictureFile::new(name).unwrap_err().to_string();
            assert!(e.starts_with("cannot write "), "{name}: {e}");
            assert!(e.contains(says), "{name}: {e:?} does not say {says:?}");
        }
    }

    /// The bytes are those `image`'s own `save` writes, for both formats.
    #[test]
    fn writes_what_image_save_writes() {
        let dir = tempfile::tempdir().unwrap();
        let rgba = picture();
        let rgb: RgbImage = DynamicImage::ImageRgba8(rgba.clone()).to_rgb8();
        for name in ["a.png", "a.jpg"] {
            let ours = dir.path().join(format!("ours_{name}"));
            let theirs = dir.path().join(format!("theirs_{name}"));
            PictureFile::new(&ours)
                .unwrap()
                .write(&DynamicImage::ImageRgb8(rgb.clone()))
                .unwrap();
            rgb.save(&theirs).unwrap();
            assert_eq!(
                fs::read(&ours).unwrap(),
                fs::read(&theirs).unwrap(),
                "{name}"
            );
        }
        let ours = dir.path().join("ours_rgba.png");
        let theirs = dir.path().join("theirs_rgba.png");
        PictureFile::new(&ours)
            .unwrap()
            .write(&DynamicImage::ImageRgba8(rgba.clone()))
            .unwrap();
        rgba.save(&theirs).unwrap();
        assert_eq!(fs::read(&ours).unwrap(), fs::read(&theirs).unwrap());
        // An RGBA picture as JPEG loses its alpha instead of failing.
        let jpg = dir.path().join("rgba.jpg");
        PictureFile::new(&jpg)
            .unwrap()
            .write(&DynamicImage::ImageRgba8(rgba))
            .unwrap();
        let back = image::open(&jpg).unwrap().to_rgb8();
        assert_eq!(back.dimensions(), (37, 21));
        let p = back.get_pixel(20, 10);
        assert!(
            p.0.iter()
                .zip([140, 110, 200])
                .all(|(a, b)| a.abs_diff(b) < 12),
            "{p:?}"
        );
        assert!(
            others(dir.path(), &[])
                .iter()
                .all(|n| !n.ends_with(".part"))
        );
    }

    #[test]
    fn replaces_an_existing_file_keeping_its_permissions() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("shot.png");
        fs::write(&path, b"old").unwrap();
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            fs::set_permissions(&path, fs::Permissions::from_mode(0o640)).unwrap();
        }
        let img = RgbImage::from_pixel(3, 2, Rgb([1, 2, 3]));
        PictureFile::new(&path)
            .unwrap()
            .write(&DynamicImage::ImageRgb8(img.clone()))
            .unwrap();
        assert_eq!(image::open(&path).unwrap().to_rgb8(), img);
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            let mode = fs::metadata(&path).unwrap().permissions().mode() & 0o777;
            assert_eq!(mode, 0o640);
        }
        assert_eq!(others(dir.path(), &["shot.png"]), Vec::<String>::new());
    }

    #[cfg(unix)]
    #[test]
    fn a_new_file_gets_the_permissions_file_create_gives() {
        use std::os::unix::fs::PermissionsExt;
        let dir = tempfile::tempdir().unwrap();
        let ours = dir.path().join("ours.png");
        let theirs = dir.path().join("theirs.png");
        let img = DynamicImage::ImageRgb8(RgbImage::new(2, 2));
        PictureFile::new(&ours).unwrap().write(&img).unwrap();
        fs::File::create(&theirs).unwrap();
        let mode = |p: &Path| fs::metadata(p).unwrap().permissions().mode() & 0o777;
        assert_eq!(mode(&ours), mode(&theirs));
    }

    #[cfg(unix)]
    #[test]
    fn a_symbolic_link_is_written_through() {
        let dir = tempfile::tempdir().unwrap();
        let real = dir.path().join("real.png");
        let link = dir.path().join("link.png");
        fs::write(&real, b"old").unwrap();
        std::os::unix::fs::symlink(&real, &link).unwrap();
        let img = RgbImage::from_pixel(2, 2, Rgb([9, 8, 7]));
        PictureFile::new(&link)
            .unwrap()
            .write(&DynamicImage::ImageRgb8(img.clone()))
            .unwrap();
        assert!(
            fs::symlink_metadata(&link)
                .unwrap()
                .file_type()
                .is_symlink()
        );
        assert_eq!(image::open(&real).unwrap().to_rgb8(), img);
    }

    /// Every failure leaves the old file byte for byte and no temporary file behind.
    #[test]
    fn failures_leave_the_old_file_and_nothing_else() {
        let dir = tempfile::tempdir().unwrap();
        let img = DynamicImage::ImageRgb8(RgbImage::new(4, 4));
        // The target is a folder: the rename fails.
        let folder = dir.path().join("folder.png");
        fs::create_dir(&folder).unwrap();
        fs::write(folder.join("inside"), b"kept").unwrap();
        let e = PictureFile::new(&folder).unwrap().write(&img).unwrap_err();
        assert!(matches!(e, OutputError::Write { .. }), "{e}");
        assert!(e.to_string().contains("folder.png"), "{e}");
        assert_eq!(fs::read(folder.join("inside")).unwrap(), b"kept");
        // The folder does not exist.
        let missing = dir.path().join("no/such/dir/x.png");
        let e = PictureFile::new(&missing).unwrap().write(&img).unwrap_err();
        assert!(
            e.to_string()
                .starts_with(&format!("cannot write {}: ", missing.display()))
        );
        // A read-only file stays read-only and unchanged.
        let ro = dir.path().join("ro.png");
        fs::write(&ro, b"read only").unwrap();
        let mut perms = fs::metadata(&ro).unwrap().permissions();
        perms.set_readonly(true);
        fs::set_permissions(&ro, perms).unwrap();
        let e = PictureFile::new(&ro).unwrap().write(&img).unwrap_err();
        assert!(e.to_string().contains("read-only"), "{e}");
        assert_eq!(fs::read(&ro).unwrap(), b"read only");
        assert_eq!(
            others(dir.path(), &["folder.png", "ro.png"]),
            Vec::<String>::new()
        );
    }
}
