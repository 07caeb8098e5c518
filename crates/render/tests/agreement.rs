//! The vector and the raster scaffold agree: the SVG rasterised by resvg and the PNG
//! match on nearly every covered pixel, for every public benchmark case and view. Checked
//! for both rasters: the z-buffer, which shares no visibility code with the SVG (so this
//! checks the exact visibility), and the default fill of the SVG's own visible regions.

mod common;

use clipflip_render::{render, Camera, Raster, RenderOptions};

/// Per-channel tolerance (premultiplied, 0–255): anti-aliasing of a 4×4-sample z-buffer
/// against resvg's exact coverage differs by up to about 1/8 of full contrast at an edge.
pub const TOLERANCE: u8 = 40;
/// Fraction of covered pixels that must agree.
pub const MIN_AGREEMENT: f64 = 0.99;

/// Renders `cam` with both rasters and records every one that agrees less than
/// [`MIN_AGREEMENT`] with resvg's rendering of the SVG.
fn check(case: &common::Case, label: &str, cam: &Camera, failures: &mut Vec<String>) {
    for raster in [Raster::ZBuffer, Raster::Vector] {
        let options = RenderOptions {
            raster,
            ..RenderOptions::default()
        };
        let s = render(&case.model, &case.style, cam, &options).unwrap();
        let png = tiny_skia::Pixmap::decode_png(&s.png).unwrap();
        let svg = common::resvg_render(s.svg.as_bytes(), png.width(), png.height());
        let (agree, covered) = common::agreement(&png, &svg, TOLERANCE);
        assert!(covered > 1000, "{label}: only {covered} covered pixels");
        println!("{label} {raster:?}: {agree:.4} of {covered} covered pixels agree");
        if agree < MIN_AGREEMENT {
            let dir = common::artefacts();
            let stem = format!("agreement-{}-{}-{raster:?}", case.name, cam.name);
            common::diff_image(&png, &svg, TOLERANCE)
                .save_png(dir.join(format!("{stem}-diff.png")))
                .unwrap();
            std::fs::write(dir.join(format!("{stem}.svg")), &s.svg).unwrap();
            failures.push(format!(
                "{label} {raster:?}: {agree:.4} (see {})",
                dir.display()
            ));
        }
    }
}

#[test]
fn svg_and_png_agree_on_every_benchmark_case_and_view() {
    let views = [
        "input",
        "front",
        "back",
        "left",
        "right",
        "top",
        "bottom",
        "upper45",
        "az-30,el20",
    ];
    let mut failures = Vec::new();
    for name in common::CASES {
        let case = common::load_case(name);
        for v in views {
            let cam = if v == "input" {
                Camera::input(&case.model.frame)
            } else {
                Camera::named(v).unwrap()
            };
            check(&case, &format!("{name} {v}"), &cam, &mut failures);
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}

/// The same with outlines (OpenMoji's black line layer) and curved parts.
#[test]
fn svg_and_png_agree_with_outlines() {
    let mut failures = Vec::new();
    for rel in [
        "openmoji/1FA91.svg",
        "openmoji/1F697.svg",
        "twemoji/1f697.svg",
    ] {
        let case = common::load_corpus(rel);
        for v in ["upper45", "right", "top", "az-30,el20"] {
            let cam = Camera::named(v).unwrap();
            check(&case, &format!("{rel} {v}"), &cam, &mut failures);
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}

/// The same with round and bevelled parts (the profiles the guide suggests): curved
/// surfaces of many facets, silhouettes through them and shading parts on them.
#[test]
fn svg_and_png_agree_with_profiled_parts() {
    let mut failures = Vec::new();
    for rel in [
        "twemoji/1fa91.svg",
        "twemoji/1f4a1.svg",
        "twemoji/1f6b2.svg",
        "openmoji/1F697.svg",
    ] {
        let flat = common::load_corpus(rel);
        let case = common::with_suggested_profiles(&flat, &common::corpus_layout(&flat));
        let curved = case
            .model
            .instances
            .iter()
            .filter(|m| !m.mesh.facets.is_empty())
            .count();
        assert!(curved > 0, "{rel}: no part was profiled");
        for v in ["input", "upper45", "right", "top", "az-30,el20"] {
            let cam = if v == "input" {
                Camera::input(&case.model.frame)
            } else {
                Camera::named(v).unwrap()
            };
            check(&case, &format!("{rel} profiled {v}"), &cam, &mut failures);
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}
