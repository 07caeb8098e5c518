//! The project folder: the only place the server reads or writes.
//!
//! Every file is named by a plain file name inside the folder: no separators, no `..`, no
//! hidden names, and a name whose real path (symlinks followed) leaves the folder is
//! refused. Writes go to a temp file beside the target and are renamed over it, so a crash
//! never leaves half a file; the SVG files the project reads are never written over.

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

use crate::reply::ApiError;
use crate::Error;

/// The longest file name a file system takes, in bytes (the common limit).
pub const FS_NAME_BYTES: usize = 255;

/// What the temp name of an atomic write adds to a name: `.NAME.tmpPID-N`, with a pid of
/// up to 10 digits and a counter of up to 20.
pub const TEMP_NAME_EXTRA: usize = 1 + 4 + 10 + 1 + 20;

/// The longest file name accepted, in bytes: room is left for the temp name of an atomic
/// write, so that a name accepted can always be written.
pub const MAX_NAME_BYTES: usize = FS_NAME_BYTES - TEMP_NAME_EXTRA;

#[derive(Debug, Clone)]
pub struct ProjectFolder {
    root: PathBuf,
}

static TEMP_COUNTER: AtomicU64 = AtomicU64::new(0);

impl ProjectFolder {
    /// The folder at `path`, which must exist.
    pub fn new(path: &Path) -> Result<ProjectFolder, Error> {
        let root = fs::canonicalize(path).map_err(|source| Error::Io {
            path: path.to_path_buf(),
            source,
        })?;
        if !root.is_dir() {
            return Err(Error::NotProject(path.to_path_buf()));
        }
        Ok(ProjectFolder { root })
    }

    pub fn root(&self) -> &Path {
        &self.root
    }

    /// The path of the file `name` in the folder, or a 400 that says why the name is refused.
    pub fn path(&self, name: &str) -> Result<PathBuf, ApiError> {
        check_name(name)?;
        let path = self.root.join(name);
        // A symlink (or anything else) whose real path is outside the folder is refused.
        if let Ok(real) = fs::canonicalize(&path) {
            if !real.starts_with(&self.root) {
                return Err(ApiError::bad_request(format!(
                    "`{name}` leads outside the project folder"
                )));
            }
        }
        Ok(path)
    }

    /// Reads `name`; a 404 when it does not exist.
    pub fn read(&self, name: &str) -> Result<Vec<u8>, ApiError> {
        let path = self.path(name)?;
        fs::read(&path).map_err(|e| match e.kind() {
            std::io::ErrorKind::NotFound => {
                ApiError::not_found(format!("no file `{name}` in the project folder"))
            }
            _ => ApiError::internal(format!("cannot read `{name}`: {e}")),
        })
    }

    /// Reads `name` if it exists.
    pub fn read_optional(&self, name: &str) -> Result<Option<Vec<u8>>, ApiError> {
        match self.read(name) {
            Ok(b) => Ok(Some(b)),
            Err(e) if e.status == axum::http::StatusCode::NOT_FOUND => Ok(None),
            Err(e) => Err(e),
        }
    }

    /// Writes `name` atomically (temp file + rename). Refuses SVG files: the server never
    /// writes over a clipart.
    pub fn write(&self, name: &str, bytes: &[u8]) -> Result<(), ApiError> {
        if is_svg_name(name) {
            return Err(ApiError::bad_request(format!(
                "refusing to write over the SVG file `{name}`"
            )));
        }
        let path = self.path(name)?;
        let tmp = self.temp_path(name);
        let result = write_synced(&tmp, bytes).and_then(|()| fs::rename(&tmp, &path));
        if let Err(e) = result {
            let _ = fs::remove_file(&tmp);
            return Err(ApiError::internal(format!("cannot write `{name}`: {e}")));
        }
        Ok(())
    }

    /// Removes `name` if it is there. Refuses SVG files, like [`ProjectFolder::write`].
    pub fn remove(&self, name: &str) -> Result<(), ApiError> {
        if is_svg_name(name) {
            return Err(ApiError::bad_request(format!(
                "refusing to remove the SVG file `{name}`"
            )));
        }
        match fs::remove_file(self.path(name)?) {
            Ok(()) => Ok(()),
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(()),
            Err(e) => Err(ApiError::internal(format!("cannot remove `{name}`: {e}"))),
        }
    }

    /// Writes a new file: `name`, or `stem-1.ext`, `stem-2.ext`… when that exists. Never
    /// replaces a file (the final name is linked, which fails if it exists). Returns the
    /// name used.
    pub fn create_new(&self, name: &str, bytes: &[u8]) -> Result<String, ApiError> {
        check_name(name)?;
        let (stem, ext) = split_ext(name);
        let tmp = self.temp_path(name);
        write_synced(&tmp, bytes)
            .map_err(|e| ApiError::internal(format!("cannot write `{name}`: {e}")))?;
        let mut result = Err(ApiError::internal(format!(
            "no free name for `{name}` in the project folder"
        )));
        for k in 0..1000 {
            let candidate = if k == 0 {
                name.to_string()
            } else {
                format!("{stem}-{k}{ext}")
            };
            if check_name(&candidate).is_err() {
                continue;
            }
            match fs::hard_link(&tmp, self.root.join(&candidate)) {
                Ok(()) => {
                    result = Ok(candidate);
                    break;
                }
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => continue,
                Err(e) => {
                    result = Err(ApiError::internal(format!(
                        "cannot write `{candidate}`: {e}"
                    )));
                    break;
                }
            }
        }
        let _ = fs::remove_file(&tmp);
        result
    }

    /// Whether the folder has an entry named `name` (a broken symlink counts: a write
    /// there would fail).
    pub fn exists(&self, name: &str) -> Result<bool, ApiError> {
        Ok(fs::symlink_metadata(self.path(name)?).is_ok())
    }

    /// The name [`ProjectFolder::create_new`] would use now: `name`, else the first free
    /// `stem-K.ext`. Another writer may take it first; `create_new` never overwrites, so
    /// the worst case is a higher number.
    pub fn free_name(&self, name: &str) -> Result<String, ApiError> {
        check_name(name)?;
        let (stem, ext) = split_ext(name);
        for k in 0..1000 {
            let candidate = if k == 0 {
                name.to_string()
            } else {
                format!("{stem}-{k}{ext}")
            };
            if check_name(&candidate).is_ok() && !self.exists(&candidate)? {
                return Ok(candidate);
            }
        }
        Err(ApiError::internal(format!(
            "no free name for `{name}` in the project folder"
        )))
    }

    /// The SVG files of the folder, sorted by name.
    pub fn svg_files(&self) -> Vec<String> {
        let mut names: Vec<String> = fs::read_dir(&self.root)
            .into_iter()
            .flatten()
            .flatten()
            .filter(|e| e.file_type().map(|t| t.is_file()).unwrap_or(false))
            .filter_map(|e| e.file_name().into_string().ok())
            .filter(|n| is_svg_name(n) && check_name(n).is_ok())
            .collect();
        names.sort();
        names
    }

    fn temp_path(&self, name: &str) -> PathBuf {
        let n = TEMP_COUNTER.fetch_add(1, Ordering::Relaxed);
        self.root
            .join(format!(".{name}.tmp{}-{n}", std::process::id()))
    }
}

fn write_synced(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let mut f = fs::OpenOptions::new()
        .write(true)
        .create_new(true)
        .open(path)?;
    f.write_all(bytes)?;
    f.sync_all()
}

/// A plain file name: not empty, not hidden, no separator, no `..`, no control character.
pub fn check_name(name: &str) -> Result<(), ApiError> {
    let refuse = |why: &str| {
        Err(ApiError::bad_request(format!(
            "file name `{name}` refused: {why}"
        )))
    };
    if name.is_empty() {
        return refuse("empty");
    }
    if name.len() > MAX_NAME_BYTES {
        return refuse(&format!(
            "{} bytes long, at most {MAX_NAME_BYTES} (the file system's {FS_NAME_BYTES} less room for the temp name of a safe write)",
            name.len()
        ));
    }
    // A clipart's annotation file (its longest companion name) must fit too.
    if is_svg_name(name) && annotations_name(name).len() > MAX_NAME_BYTES {
        return refuse(&format!(
            "{} bytes long; a clipart's name may have at most {} bytes, so that its annotation file `….annotations.json` fits the file system's limit",
            name.len(),
            MAX_NAME_BYTES - (".annotations.json".len() - ".svg".len())
        ));
    }
    if name.contains(['/', '\\']) {
        return refuse("a file name cannot contain a path separator");
    }
    if name.starts_with('.') {
        return refuse("names starting with `.` (hidden files, `..`) are not project files");
    }
    if name.chars().any(|c| c.is_control() || c == ':') {
        return refuse("control characters and `:` are not allowed");
    }
    Ok(())
}

pub fn is_svg_name(name: &str) -> bool {
    name.to_ascii_lowercase().ends_with(".svg")
}

/// `("chair", ".svg")` for `chair.svg`.
pub fn split_ext(name: &str) -> (&str, &str) {
    match name.rfind('.') {
        Some(i) if i > 0 => (&name[..i], &name[i..]),
        _ => (name, ""),
    }
}

/// The annotation file of a clipart: `chair.svg` → `chair.annotations.json`.
pub fn annotations_name(svg: &str) -> String {
    format!("{}.annotations.json", split_ext(svg).0)
}

/// The drawing file of a clipart: `chair.svg` → `chair.drawing.json`.
/// `chair.svg` → `chair.last-good.json`: the last annotations that built, kept while the
/// current ones do not (shorter than the annotation file's name, so it always fits).
pub fn last_good_name(svg: &str) -> String {
    format!("{}.last-good.json", split_ext(svg).0)
}

pub fn drawing_name(svg: &str) -> String {
    format!("{}.drawing.json", split_ext(svg).0)
}
