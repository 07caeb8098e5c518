//! Helpers shared by the integration tests.

#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The `layout.json` a build wrote into `out`.
pub fn read_layout(out: &Path) -> serde_json::Value {
    serde_json::from_slice(&std::fs::read(out.join("layout.json")).unwrap()).unwrap()
}

/// The repository root.
pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// A file under `fixtures/`.
pub fn fixture(rel: &str) -> PathBuf {
    root().join("fixtures").join(rel)
}

/// Runs the binary with `args`.
pub fn clipflip(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_clipflip"))
        .args(args)
        .output()
        .expect("the clipflip binary runs")
}

pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// A fresh, empty temporary directory for one test.
pub fn temp_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("clipflip-test-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir
}

/// Asserts a bad-input failure: exit code 2, one line on stderr naming `culprit`.
pub fn assert_bad_input(o: &Output, culprit: &str) {
    let err = stderr(o);
    assert_eq!(o.status.code(), Some(2), "stderr: {err}");
    assert!(
        err.contains(culprit),
        "stderr should name `{culprit}`: {err}"
    );
    assert_eq!(
        err.trim_end().lines().count(),
        1,
        "one line on stderr: {err}"
    );
    assert!(!err.contains("panicked"), "{err}");
}

/// `(width, height, RGBA bytes)` of an 8-bit RGBA PNG.
pub fn read_rgba(path: &std::path::Path) -> (u32, u32, Vec<u8>) {
    let data = std::fs::read(path).unwrap();
    let mut r = png::Decoder::new(std::io::Cursor::new(data))
        .read_info()
        .unwrap();
    let mut buf = vec![0; r.output_buffer_size().unwrap()];
    let info = r.next_frame(&mut buf).unwrap();
    assert_eq!(info.color_type, png::ColorType::Rgba, "{}", path.display());
    buf.truncate(info.buffer_size());
    (info.width, info.height, buf)
}
