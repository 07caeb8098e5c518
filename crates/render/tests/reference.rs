//! Reference images: scaffolds of benchmark cases and corpus files compared with PNGs
//! checked in under `tests/reference/`, for both rasters (`NAME-VIEW.png` the z-buffer,
//! `NAME-VIEW-vector.png` the default fill of the visible regions). `CLIPFLIP_BLESS=1 cargo test -p clipflip-render
//! --test reference` rewrites them; a failure writes the actual image and a diff next to
//! the test binary's temp folder.

mod common;

use std::path::PathBuf;

use clipflip_render::{render_pixmap, Camera, Raster, RenderOptions};

/// Per-channel tolerance and the fraction of pixels that must be within it: the raster is
/// deterministic, this only absorbs floating-point differences between machines.
const TOL: u8 = 24;
const MIN_SAME: f64 = 0.995;

fn reference_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/reference")
}

fn check(case: &common::Case, view: &str, options: &RenderOptions) -> Result<(), String> {
    let cam = if view == "input" {
        Camera::input(&case.model.frame)
    } else {
        Camera::named(view).unwrap()
    };
    let actual = render_pixmap(&case.model, &case.style, &cam, options);
    let suffix = match options.raster {
        Raster::ZBuffer => "",
        Raster::Vector => "-vector",
    };
    let file = reference_dir().join(format!("{}-{}{suffix}.png", case.name, cam.name));
    if std::env::var_os("CLIPFLIP_BLESS").is_some() {
        actual.save_png(&file).unwrap();
        return Ok(());
    }
    let Ok(expected) = tiny_skia::Pixmap::load_png(&file) else {
        return Err(format!(
            "{}: missing; run with CLIPFLIP_BLESS=1 to create it",
            file.display()
        ));
    };
    let same = if (expected.width(), expected.height()) == (actual.width(), actual.height()) {
        let n = actual.data().len() / 4;
        let ok = actual
            .data()
            .chunks_exact(4)
            .zip(expected.data().chunks_exact(4))
            .filter(|(p, q)| p.iter().zip(q.iter()).all(|(a, b)| a.abs_diff(*b) <= TOL))
            .count();
        ok as f64 / n as f64
    } else {
        0.0
    };
    if same < MIN_SAME {
        let dir = common::artefacts();
        let stem = format!("reference-{}-{}{suffix}", case.name, cam.name);
        actual
            .save_png(dir.join(format!("{stem}-actual.png")))
            .unwrap();
        if (expected.width(), expected.height()) == (actual.width(), actual.height()) {
            common::diff_image(&actual, &expected, TOL)
                .save_png(dir.join(format!("{stem}-diff.png")))
                .unwrap();
        }
        return Err(format!(
            "{}: only {same:.4} of pixels match (actual and diff in {})",
            file.display(),
            dir.display()
        ));
    }
    Ok(())
}

#[test]
fn scaffolds_match_the_reference_images() {
    let mut failures = Vec::new();
    let mut run = |case: &common::Case, views: &[&str]| {
        for raster in [Raster::ZBuffer, Raster::Vector] {
            let options = RenderOptions {
                size: 256,
                raster,
                ..RenderOptions::default()
            };
            for v in views {
                if let Err(e) = check(case, v, &options) {
                    failures.push(e);
                }
            }
        }
    };
    run(
        &common::load_case("kitchen_chair_front"),
        &["upper45", "right", "top"],
    );
    run(&common::load_case("van_right"), &["upper45", "front"]);
    run(&common::load_case("jet_top"), &["input", "az-30,el20"]);
    // Real clipart: Twemoji (no outlines) and OpenMoji (black outlines), slab layouts.
    run(
        &common::load_corpus("twemoji/1fa91.svg"),
        &["upper45", "input"],
    );
    run(
        &common::load_corpus("openmoji/1FA91.svg"),
        &["upper45", "input"],
    );
    run(&common::load_corpus("twemoji/1f697.svg"), &["upper45"]);
    assert!(failures.is_empty(), "{failures:#?}");
}
