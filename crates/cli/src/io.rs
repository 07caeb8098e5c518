#![allow(dead_code)] // used by the commands as they land

//! File I/O at the edge: reading inputs with the file named in every error, and atomic
//! writes (temp file + rename) that never leave a half-written output or touch an input.
//! Thin `anyhow` wrappers over [`clipflip_pipeline::files`], which the server shares.

use std::path::Path;

use anyhow::Result;
use clipflip_pipeline::files;

/// Reads a whole file; the error names it.
pub fn read(path: &Path) -> Result<Vec<u8>> {
    Ok(files::read(path)?)
}

/// Reads a UTF-8 text file; the error names it.
pub fn read_text(path: &Path) -> Result<String> {
    Ok(files::read_text(path)?)
}

/// Writes `bytes` to `path` atomically: into a temp file beside it, then renamed over it
/// (see [`files::Durability`] for what is synced). Refuses to write over any of `inputs`.
pub fn write_atomic(
    path: &Path,
    bytes: &[u8],
    inputs: &[&Path],
    durability: files::Durability,
) -> Result<()> {
    Ok(files::write_atomic(path, bytes, inputs, durability)?)
}
