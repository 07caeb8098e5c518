//! File I/O for the front ends (the CLI and the server): reading inputs with the file
//! named in every error, and atomic writes (temp file + rename) that never leave a
//! half-written output and never touch an input. The pipeline itself never does I/O.

use std::fs;
use std::io::{self, Write};
use std::path::Path;

pub(crate) fn named(path: &Path, what: &str, e: io::Error) -> io::Error {
    io::Error::new(e.kind(), format!("cannot {what} {}: {e}", path.display()))
}

/// Reads a whole file; the error names it.
pub fn read(path: &Path) -> io::Result<Vec<u8>> {
    fs::read(path).map_err(|e| named(path, "read", e))
}

/// Reads a UTF-8 text file; the error names it.
pub fn read_text(path: &Path) -> io::Result<String> {
    let bytes = read(path)?;
    String::from_utf8(bytes).map_err(|e| {
        io::Error::new(
            io::ErrorKind::InvalidData,
            format!("{} is not UTF-8 text ({e})", path.display()),
        )
    })
}

/// Whether two paths name the same existing file (after following symbolic links: two
/// hard links are two names, and writing one by renaming over it leaves the other).
pub fn same_file(a: &Path, b: &Path) -> bool {
    // A path that does not exist names no file: one failed `stat` settles it, where
    // resolving it would read every directory link on the way (the usual case: outputs
    // are new).
    if fs::metadata(a).is_err() {
        return false;
    }
    match (fs::canonicalize(a), fs::canonicalize(b)) {
        (Ok(a), Ok(b)) => a == b,
        _ => false,
    }
}

/// The error for a write that would replace the input file `input`.
pub(crate) fn refuse_input(input: &Path) -> io::Error {
    io::Error::new(
        io::ErrorKind::AlreadyExists,
        format!("refusing to overwrite the input file {}", input.display()),
    )
}

/// The folder `path` is in (`.` for a bare name).
pub(crate) fn parent_dir(path: &Path) -> &Path {
    match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    }
}

/// What a crash of the machine may leave of a file [`write_atomic`] writes. A crash of the
/// program cannot leave half a file either way: the rename is atomic, and what was written
/// is in the kernel's cache.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Durability {
    /// Synced before the rename: after a crash the path holds the old file (or none) or the
    /// whole new one.
    Synced,
    /// Synced only when it replaces a file, whose old contents are then at stake; a new
    /// file is not synced, and a crash of the machine soon after may leave it empty. For
    /// outputs that running again remakes (a build's scaffolds and models), where a sync
    /// costs more than the rest of writing the file.
    Remade,
}

/// Writes `bytes` to `path` atomically: into a temp file beside it, then renamed over it,
/// so a reader sees the old file or the new one, never half of one; `durability` says
/// whether it is synced first. Refuses to write over any of `inputs`.
pub fn write_atomic(
    path: &Path,
    bytes: &[u8],
    inputs: &[&Path],
    durability: Durability,
) -> io::Result<()> {
    if let Some(input) = inputs.iter().find(|i| same_file(path, i)) {
        return Err(refuse_input(input));
    }
    let dir = parent_dir(path).to_path_buf();
    let name = path.file_name().ok_or_else(|| {
        io::Error::new(
            io::ErrorKind::InvalidInput,
            format!("{} is not a file path", path.display()),
        )
    })?;
    let tmp = dir.join(format!(
        ".{}.tmp{}",
        name.to_string_lossy(),
        std::process::id()
    ));
    let sync = match durability {
        Durability::Synced => true,
        Durability::Remade => fs::symlink_metadata(path).is_ok(),
    };
    let result = (|| -> io::Result<()> {
        let mut f = fs::File::create(&tmp)?;
        f.write_all(bytes)?;
        if sync {
            f.sync_all()?;
        }
        fs::rename(&tmp, path)
    })();
    if let Err(e) = result {
        let _ = fs::remove_file(&tmp);
        return Err(named(path, "write", e));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writes_atomically_and_never_over_an_input() {
        let dir = std::env::temp_dir().join(format!("clipflip-files-{}", std::process::id()));
        fs::create_dir_all(&dir).unwrap();
        let input = dir.join("in.svg");
        fs::write(&input, b"<svg/>").unwrap();
        let err = write_atomic(&input, b"x", &[&input], Durability::Synced).unwrap_err();
        assert!(err.to_string().contains("in.svg"), "{err}");
        assert_eq!(fs::read(&input).unwrap(), b"<svg/>");
        let out = dir.join("out.txt");
        write_atomic(&out, b"hello", &[&input], Durability::Remade).unwrap();
        assert_eq!(fs::read(&out).unwrap(), b"hello");
        // Written again: replaced whole.
        write_atomic(&out, b"hi", &[&input], Durability::Remade).unwrap();
        assert_eq!(fs::read(&out).unwrap(), b"hi");
        // The same file by another name is still the input.
        let other = dir.join(".").join("in.svg");
        assert!(same_file(&other, &input));
        assert!(write_atomic(&other, b"x", &[&input], Durability::Remade).is_err());
        assert!(!same_file(&dir.join("missing.svg"), &input));
        assert_eq!(fs::read(&input).unwrap(), b"<svg/>");
        let names: Vec<_> = fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(names.len(), 2, "no temp file left: {names:?}");
        // A symbolic link to the input is the input; a hard link is another name, and
        // renaming over it leaves the input as it was.
        #[cfg(unix)]
        {
            let sym = dir.join("sym.svg");
            std::os::unix::fs::symlink(&input, &sym).unwrap();
            assert!(same_file(&sym, &input));
            assert!(write_atomic(&sym, b"x", &[&input], Durability::Remade).is_err());
            let hard = dir.join("hard.svg");
            fs::hard_link(&input, &hard).unwrap();
            assert!(!same_file(&hard, &input));
            write_atomic(&hard, b"new", &[&input], Durability::Remade).unwrap();
            assert_eq!(fs::read(&hard).unwrap(), b"new");
            assert_eq!(fs::read(&input).unwrap(), b"<svg/>");
        }
        let e = read(&dir.join("missing.svg")).unwrap_err();
        assert!(e.to_string().contains("missing.svg"));
        fs::remove_dir_all(&dir).unwrap();
    }
}
