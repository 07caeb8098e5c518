//! A build's output files, replaced as a set.
//!
//! A build writes a few dozen files into one folder (models, layout, one scaffold per view
//! and step). Written one by one, a build killed halfway would leave old and new files
//! side by side, and a build with fewer step views would leave the previous build's extra
//! ones behind, both looking like one build. So the files are written into a staging
//! folder first, with a manifest (`.clipflip-outputs`, the names this build wrote), and
//! the staging folder then takes the output folder's place:
//!
//! - **A folder only ClipFlip writes** (new, empty, or holding nothing but the files its
//!   manifest lists): the staging folder is beside it (`.NAME.clipflip-staging-PID`) and
//!   the two are swapped in one atomic rename (Linux's `renameat2(RENAME_EXCHANGE)`; a
//!   plain rename when the folder is new). Killed at any moment, the folder holds all the
//!   old outputs or all the new ones. The old set, now in the staging folder, is deleted.
//! - **A folder that holds other files too** (the user's, or the input itself), or a
//!   system without the atomic swap: the staging folder is inside it
//!   (`.clipflip-staging-PID`), and once it is complete (its manifest written last) its
//!   files are renamed into place one by one, the manifest last. Files the previous
//!   manifest lists and this build did not write are then removed; no other file is ever
//!   touched. A build killed during the renames leaves a complete staging folder, which
//!   the next build of that folder finishes first (rolled forward), so the mix lasts only
//!   until then.
//!
//! Staging folders and temp files of processes that are gone are removed at the start of
//! every build.

use std::fs;
use std::io;
use std::path::Path;

use crate::files::{named, parent_dir, refuse_input, same_file};

/// The manifest's name inside an output folder.
pub const MANIFEST: &str = ".clipflip-outputs";
const MANIFEST_HEADER: &str = "clipflip-outputs 1";
const STAGING: &str = "clipflip-staging-";

/// How [`replace`] put the new set in place.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Replaced {
    /// The folder was new and the staging folder was renamed to it.
    Created,
    /// The staging folder and the output folder were swapped atomically.
    Swapped,
    /// File by file from a staging folder inside the output folder.
    FileByFile,
}

/// The names an output folder's manifest lists (none when it has no manifest).
pub fn manifest(dir: &Path) -> Vec<String> {
    read_manifest(&dir.join(MANIFEST)).unwrap_or_default()
}

fn read_manifest(path: &Path) -> Option<Vec<String>> {
    let text = fs::read_to_string(path).ok()?;
    let mut lines = text.lines();
    if lines.next() != Some(MANIFEST_HEADER) {
        return None;
    }
    let names: Vec<String> = lines.map(str::to_string).collect();
    // The last line is the end mark: a manifest cut short is no manifest.
    match names.split_last() {
        Some((end, names)) if end == "end" => Some(names.to_vec()),
        _ => None,
    }
}

fn manifest_bytes(names: &[&str]) -> Vec<u8> {
    let mut s = String::from(MANIFEST_HEADER);
    for n in names {
        s.push('\n');
        s.push_str(n);
    }
    s.push_str("\nend\n");
    s.into_bytes()
}

/// Whether `name` is a plain file name an output may have (no folder, no dot files).
fn check_name(name: &str) -> io::Result<()> {
    let bad = name.is_empty()
        || name.starts_with('.')
        || name.contains(['/', '\\', '\0'])
        || name.len() > 200;
    if bad {
        return Err(io::Error::new(
            io::ErrorKind::InvalidInput,
            format!("`{name}` is not a name for an output file"),
        ));
    }
    Ok(())
}

/// Whether the process `pid` is running (on systems without `/proc`, every other
/// process counts as running, so nothing of theirs is removed).
fn alive(pid: u32) -> bool {
    if pid == std::process::id() {
        return true;
    }
    let proc = Path::new("/proc");
    !proc.is_dir() || proc.join(pid.to_string()).exists()
}

/// The staging folders beside `dir` are `.NAME.clipflip-staging-PID` in its parent:
/// `(parent, ".NAME.clipflip-staging-")`; none for a path without a name (`/`).
fn beside(dir: &Path) -> Option<(&Path, String)> {
    let name = dir.file_name()?;
    Some((
        parent_dir(dir),
        format!(".{}.{STAGING}", name.to_string_lossy()),
    ))
}

/// Removes what killed builds left: staging folders beside `dir` and inside it, and temp
/// files of [`write_atomic`](crate::files::write_atomic) inside it, of processes that are
/// gone. A complete staging folder inside `dir` is first rolled forward.
pub fn clean_stale(dir: &Path, inputs: &[&Path]) -> io::Result<()> {
    if let Some((parent, prefix)) = beside(dir) {
        if let Ok(entries) = fs::read_dir(parent) {
            for e in entries.flatten() {
                let n = e.file_name().to_string_lossy().into_owned();
                if let Some(pid) = n.strip_prefix(&prefix).and_then(|r| r.parse::<u32>().ok()) {
                    if !alive(pid) {
                        let _ = fs::remove_dir_all(e.path());
                    }
                }
            }
        }
    }
    let Ok(entries) = fs::read_dir(dir) else {
        return Ok(());
    };
    for e in entries.flatten() {
        let n = e.file_name().to_string_lossy().into_owned();
        if let Some(pid) = n
            .strip_prefix('.')
            .and_then(|r| r.strip_prefix(STAGING))
            .and_then(|r| r.parse::<u32>().ok())
        {
            if !alive(pid) {
                let staged = e.path();
                if read_manifest(&staged.join(MANIFEST)).is_some() {
                    move_into(dir, &staged, inputs)?;
                }
                let _ = fs::remove_dir_all(&staged);
            }
        }
    }
    remove_stale_temps(dir);
    Ok(())
}

/// Removes the temp files (`.NAME.tmpPID`, `.NAME.tmpPID-N`) that processes now gone left
/// in `dir` while writing a file atomically. Other files are never touched.
pub fn remove_stale_temps(dir: &Path) {
    let Ok(entries) = fs::read_dir(dir) else {
        return;
    };
    for e in entries.flatten() {
        let n = e.file_name().to_string_lossy().into_owned();
        if !n.starts_with('.') {
            continue;
        }
        let Some(at) = n.rfind(".tmp") else {
            continue;
        };
        let tail = &n[at + 4..];
        let (pid, rest) = tail.split_once('-').unwrap_or((tail, "0"));
        let ours = !pid.is_empty()
            && pid.bytes().all(|b| b.is_ascii_digit())
            && rest.bytes().all(|b| b.is_ascii_digit());
        if let (true, Ok(pid)) = (ours, pid.parse::<u32>()) {
            if !alive(pid) && e.file_type().is_ok_and(|t| t.is_file()) {
                let _ = fs::remove_file(e.path());
            }
        }
    }
}

/// Whether every entry of `dir` is ClipFlip's: listed in its manifest, the manifest, or
/// a staging folder; and no input is in it.
fn owned(dir: &Path, inputs: &[&Path]) -> io::Result<bool> {
    let listed = manifest(dir);
    for e in fs::read_dir(dir).map_err(|e| named(dir, "read", e))? {
        let e = e.map_err(|e| named(dir, "read", e))?;
        let n = e.file_name().to_string_lossy().into_owned();
        let ours = n == MANIFEST
            || (listed.contains(&n) && e.file_type().is_ok_and(|t| t.is_file()))
            || n.starts_with(&format!(".{STAGING}"));
        if !ours || inputs.iter().any(|i| same_file(&e.path(), i)) {
            return Ok(false);
        }
    }
    Ok(true)
}

/// Writes `outputs` (name, bytes) into the folder `dir` as one set (see the module
/// documentation), creating it if needed. Refuses, before writing anything, a name that
/// would replace one of `inputs`.
pub fn replace(dir: &Path, outputs: &[(&str, &[u8])], inputs: &[&Path]) -> io::Result<Replaced> {
    for (name, _) in outputs {
        check_name(name)?;
        let target = dir.join(name);
        if let Some(input) = inputs.iter().find(|i| same_file(&target, i)) {
            return Err(refuse_input(input));
        }
    }
    if dir.exists() && !dir.is_dir() {
        return Err(io::Error::new(
            io::ErrorKind::AlreadyExists,
            format!("{}: the output exists and is not a folder", dir.display()),
        ));
    }
    clean_stale(dir, inputs)?;
    let pid = std::process::id();
    let staging_beside = beside(dir).map(|(parent, prefix)| parent.join(format!("{prefix}{pid}")));
    let whole = !dir.exists() || owned(dir, inputs)?;
    if let (true, Some(staging)) = (whole, &staging_beside) {
        if let Ok(()) = stage(staging, outputs) {
            if !dir.exists() {
                fs::rename(staging, dir).map_err(|e| named(dir, "create", e))?;
                return Ok(Replaced::Created);
            }
            if exchange(staging, dir).is_ok() {
                // The old set is now in the staging folder.
                let _ = fs::remove_dir_all(staging);
                return Ok(Replaced::Swapped);
            }
        }
        // No folder beside it can be written, or no atomic swap: file by file.
        let _ = fs::remove_dir_all(staging);
    }
    fs::create_dir_all(dir).map_err(|e| named(dir, "create the output folder", e))?;
    let staging = dir.join(format!(".{STAGING}{pid}"));
    stage(&staging, outputs)?;
    move_into(dir, &staging, inputs)?;
    let _ = fs::remove_dir_all(&staging);
    Ok(Replaced::FileByFile)
}

/// Writes the files and then the manifest (last: a staging folder with a manifest is
/// complete) into a new folder `staging`.
fn stage(staging: &Path, outputs: &[(&str, &[u8])]) -> io::Result<()> {
    let _ = fs::remove_dir_all(staging);
    fs::create_dir(staging).map_err(|e| named(staging, "create", e))?;
    for (name, bytes) in outputs {
        let p = staging.join(name);
        fs::write(&p, bytes).map_err(|e| named(&p, "write", e))?;
    }
    let names: Vec<&str> = outputs.iter().map(|(n, _)| *n).collect();
    let m = staging.join(MANIFEST);
    fs::write(&m, manifest_bytes(&names)).map_err(|e| named(&m, "write", e))
}

/// Moves a complete staging folder's files into `dir`, the manifest last, then removes
/// the files the old manifest listed that the new one does not (never an input, never a
/// file the old manifest does not list).
fn move_into(dir: &Path, staging: &Path, inputs: &[&Path]) -> io::Result<()> {
    let new = read_manifest(&staging.join(MANIFEST)).ok_or_else(|| {
        io::Error::new(
            io::ErrorKind::InvalidData,
            format!("{}: incomplete staging folder", staging.display()),
        )
    })?;
    let old = manifest(dir);
    for name in &new {
        let from = staging.join(name);
        if from.exists() {
            let to = dir.join(name);
            fs::rename(&from, &to).map_err(|e| named(&to, "write", e))?;
        }
    }
    fs::rename(staging.join(MANIFEST), dir.join(MANIFEST))
        .map_err(|e| named(&dir.join(MANIFEST), "write", e))?;
    for name in old.iter().filter(|n| !new.contains(n)) {
        if check_name(name).is_err() {
            continue;
        }
        let p = dir.join(name);
        if !inputs.iter().any(|i| same_file(&p, i)) && p.is_file() {
            let _ = fs::remove_file(&p);
        }
    }
    Ok(())
}

/// Swaps two folders in one atomic step.
#[cfg(target_os = "linux")]
fn exchange(a: &Path, b: &Path) -> io::Result<()> {
    use std::ffi::CString;
    use std::os::unix::ffi::OsStrExt;
    let c = |p: &Path| {
        CString::new(p.as_os_str().as_bytes())
            .map_err(|_| io::Error::new(io::ErrorKind::InvalidInput, "a NUL in a path"))
    };
    let (ca, cb) = (c(a)?, c(b)?);
    // SAFETY: both are valid NUL-terminated paths that live across the call.
    let r = unsafe {
        libc::renameat2(
            libc::AT_FDCWD,
            ca.as_ptr(),
            libc::AT_FDCWD,
            cb.as_ptr(),
            libc::RENAME_EXCHANGE,
        )
    };
    if r == 0 {
        Ok(())
    } else {
        Err(io::Error::last_os_error())
    }
}

#[cfg(not(target_os = "linux"))]
fn exchange(_: &Path, _: &Path) -> io::Result<()> {
    Err(io::Error::new(
        io::ErrorKind::Unsupported,
        "no atomic folder swap",
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::PathBuf;

    fn tmp(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("clipflip-set-{name}-{}", std::process::id()));
        let _ = fs::remove_dir_all(&d);
        fs::create_dir_all(&d).unwrap();
        d
    }

    fn listing(dir: &Path) -> Vec<String> {
        let mut v: Vec<String> = fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    }

    #[test]
    fn a_new_build_replaces_the_old_set_and_removes_its_extra_files() {
        let root = tmp("swap");
        let out = root.join("out");
        let r = replace(&out, &[("a.svg", b"1"), ("b.svg", b"1")], &[]).unwrap();
        assert_eq!(r, Replaced::Created);
        let r = replace(&out, &[("a.svg", b"2")], &[]).unwrap();
        assert_eq!(r, Replaced::Swapped);
        assert_eq!(listing(&out), [MANIFEST, "a.svg"]);
        assert_eq!(fs::read(out.join("a.svg")).unwrap(), b"2");
        // Nothing is left beside it.
        assert_eq!(listing(&root), ["out"]);
        fs::remove_dir_all(&root).unwrap();
    }

    #[test]
    fn files_clipflip_did_not_write_are_never_touched() {
        let root = tmp("foreign");
        let out = root.join("out");
        fs::create_dir_all(&out).unwrap();
        fs::write(out.join("notes.txt"), b"mine").unwrap();
        let input = out.join("chair.svg");
        fs::write(&input, b"<svg/>").unwrap();
        replace(&out, &[("a.svg", b"1"), ("b.svg", b"1")], &[&input]).unwrap();
        let r = replace(&out, &[("a.svg", b"2")], &[&input]).unwrap();
        assert_eq!(r, Replaced::FileByFile);
        assert_eq!(listing(&out), [MANIFEST, "a.svg", "chair.svg", "notes.txt"]);
        assert_eq!(fs::read(out.join("notes.txt")).unwrap(), b"mine");
        assert_eq!(fs::read(&input).unwrap(), b"<svg/>");
        // An output named like the input is refused before anything is written.
        let e = replace(&out, &[("z.svg", b"3"), ("chair.svg", b"3")], &[&input]).unwrap_err();
        assert!(e.to_string().contains("chair.svg"), "{e}");
        assert!(!out.join("z.svg").exists());
        fs::remove_dir_all(&root).unwrap();
    }

    #[test]
    fn what_a_dead_build_left_is_cleaned_or_finished() {
        let root = tmp("stale");
        let out = root.join("out");
        replace(&out, &[("a.svg", b"1")], &[]).unwrap();
        // A dead process's staging folder beside the output, a temp file inside it, and
        // a complete staging folder inside it (killed during the renames).
        let dead = 4_000_000_000u32;
        fs::create_dir_all(root.join(format!(".out.{STAGING}{dead}"))).unwrap();
        fs::write(out.join(format!(".a.svg.tmp{dead}")), b"x").unwrap();
        let inside = out.join(format!(".{STAGING}{dead}"));
        stage(&inside, &[("a.svg", b"9"), ("c.svg", b"9")]).unwrap();
        clean_stale(&out, &[]).unwrap();
        assert_eq!(listing(&root), ["out"]);
        assert_eq!(listing(&out), [MANIFEST, "a.svg", "c.svg"]);
        assert_eq!(fs::read(out.join("a.svg")).unwrap(), b"9");
        fs::remove_dir_all(&root).unwrap();
    }
}
