//! Input-view fidelity: the scaffold from the clipart's own view, framed like the clipart,
//! paints like the clipart itself (resvg's rendering at the same size).

mod common;

use clipflip_render::{render, Camera, Raster, RenderOptions};

#[test]
fn the_input_view_overlays_the_clipart_pixel_for_pixel() {
    for name in common::CASES {
        let case = common::load_case(name);
        let cam = Camera::input(&case.model.frame);
        // Both rasters: the default fill of the visible regions and the z-buffer.
        for raster in [Raster::Vector, Raster::ZBuffer] {
            let options = RenderOptions {
                raster,
                ..RenderOptions::default()
            };
            let s = render(&case.model, &case.style, &cam, &options).unwrap();
            let png = tiny_skia::Pixmap::decode_png(&s.png).unwrap();
            let longer = png.width().max(png.height());
            assert_eq!(longer, 512, "{name}");
            let clip = common::resvg_render(&case.svg, png.width(), png.height());
            let (agree, covered) = common::agreement(&png, &clip, 40);
            println!(
                "{name} {raster:?}: {agree:.4} of {covered} covered pixels agree with the clipart"
            );
            if agree < 0.99 {
                let dir = common::artefacts();
                common::diff_image(&png, &clip, 40)
                    .save_png(dir.join(format!("fidelity-{name}-{raster:?}-diff.png")))
                    .unwrap();
            }
            assert!(agree >= 0.99, "{name} {raster:?}: {agree:.4}");
            // The vector scaffold of the input view keeps the clipart's frame exactly.
            let vb = case.clipart.view_box;
            let want = format!(
                "viewBox=\"{} {} {} {}\"",
                vb.x0,
                vb.y0,
                vb.width(),
                vb.height()
            );
            assert!(s.svg.contains(&want), "{name}: {}", &s.svg[..200]);
        }
    }
}

/// With round and bevelled parts, the input view still paints like the clipart: each
/// profiled part's silhouette from the input view is its region, and every facet facing
/// the input viewer keeps the fill.
#[test]
fn profiled_parts_keep_the_input_view() {
    for rel in [
        "twemoji/1fa91.svg",
        "twemoji/1f4a1.svg",
        "twemoji/1f6b2.svg",
    ] {
        let flat = common::load_corpus(rel);
        let case = common::with_suggested_profiles(&flat, &common::corpus_layout(&flat));
        let cam = Camera::input(&case.model.frame);
        for raster in [Raster::Vector, Raster::ZBuffer] {
            let options = RenderOptions {
                raster,
                ..RenderOptions::default()
            };
            let s = render(&case.model, &case.style, &cam, &options).unwrap();
            let png = tiny_skia::Pixmap::decode_png(&s.png).unwrap();
            let clip = common::resvg_render(&case.svg, png.width(), png.height());
            let (agree, covered) = common::agreement(&png, &clip, 40);
            println!("{rel} profiled {raster:?}: {agree:.4} of {covered} agree");
            if agree < 0.99 {
                let dir = common::artefacts();
                common::diff_image(&png, &clip, 40)
                    .save_png(dir.join(format!(
                        "fidelity-profiled-{}-{raster:?}-diff.png",
                        case.name
                    )))
                    .unwrap();
            }
            assert!(agree >= 0.99, "{rel} {raster:?}: {agree:.4}");
        }
    }
}

/// A translucent part (the scientist's goggles, 40% white) hides nothing: the eyes behind
/// it stay in the scaffold and show through it as in the clipart.
#[test]
fn translucent_parts_show_what_is_behind_them() {
    let case = common::load_corpus("twemoji/1f9d1-200d-1f52c.svg");
    let cam = Camera::input(&case.model.frame);
    let s = render(&case.model, &case.style, &cam, &RenderOptions::default()).unwrap();
    for eye in ["path6/0", "path6/1"] {
        assert!(s.svg.contains(&format!("<g id=\"{eye}\"")), "{eye} hidden");
    }
    let png = tiny_skia::Pixmap::decode_png(&s.png).unwrap();
    let clip = common::resvg_render(&case.svg, png.width(), png.height());
    let (agree, covered) = common::agreement(&png, &clip, 40);
    assert!(agree >= 0.99, "PNG: {agree:.4} of {covered}");
    // The SVG too, as a browser would show it.
    let svg = common::resvg_render(s.svg.as_bytes(), png.width(), png.height());
    let (agree, covered) = common::agreement(&svg, &clip, 40);
    assert!(agree >= 0.99, "SVG: {agree:.4} of {covered}");
    // And the independent z-buffer, from the input view and from above at 45°, where the
    // goggles lie over the face and over each other's frame.
    let zbuffer = RenderOptions {
        raster: Raster::ZBuffer,
        ..RenderOptions::default()
    };
    let z = render(&case.model, &case.style, &cam, &zbuffer).unwrap();
    let z = tiny_skia::Pixmap::decode_png(&z.png).unwrap();
    let (agree, covered) = common::agreement(&z, &clip, 40);
    assert!(agree >= 0.99, "z-buffer: {agree:.4} of {covered}");
    let up = Camera::named("upper45").unwrap();
    let v = render(&case.model, &case.style, &up, &RenderOptions::default()).unwrap();
    let z = render(&case.model, &case.style, &up, &zbuffer).unwrap();
    let (v, z) = (
        tiny_skia::Pixmap::decode_png(&v.png).unwrap(),
        tiny_skia::Pixmap::decode_png(&z.png).unwrap(),
    );
    let (agree, covered) = common::agreement(&z, &v, 40);
    assert!(
        agree >= 0.99,
        "upper45, z-buffer vs vector: {agree:.4} of {covered}"
    );
}

#[test]
fn every_front_cap_keeps_its_fill_exactly() {
    let case = common::load_case("kitchen_chair_front");
    let cam = Camera::input(&case.model.frame);
    let svg =
        clipflip_render::render_svg(&case.model, &case.style, &cam, &RenderOptions::default());
    for m in &case.model.instances {
        let hex = m.fill.hex();
        assert!(
            svg.contains(&format!("fill=\"{hex}\" data-tone=\"fill\"")),
            "{}: {hex} missing",
            m.id
        );
    }
}
