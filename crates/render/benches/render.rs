//! One view of a ~20-part model (Twemoji 1fa91, 19 parts, slab layout) as SVG, as a
//! 512 px PNG (the default fill of the visible regions, and the z-buffer), and both at
//! once as `build` makes them (and the right view, which shows fewer faces), next to
//! resvg rendering the input SVG at 512 px (the peer: the target is that a new view costs
//! no more than that), alone and then encoded as PNG the way scaffolds are.

use criterion::{criterion_group, criterion_main, Criterion};

#[path = "../tests/common/mod.rs"]
mod common;

use clipflip_render::{
    render, render_pixmap, render_png, render_svg, Camera, Raster, RenderOptions,
};

fn bench(c: &mut Criterion) {
    let case = common::load_corpus("twemoji/1fa91.svg");
    let cam = Camera::named("upper45").unwrap();
    let opts = RenderOptions::default();
    let mut g = c.benchmark_group("view_1fa91_upper45");
    g.bench_function("svg", |b| {
        b.iter(|| render_svg(&case.model, &case.style, &cam, &opts))
    });
    g.bench_function("png_512_pixmap", |b| {
        b.iter(|| render_pixmap(&case.model, &case.style, &cam, &opts))
    });
    g.bench_function("png_512_encoded", |b| {
        b.iter(|| render_png(&case.model, &case.style, &cam, &opts).unwrap())
    });
    let zbuffer = RenderOptions {
        raster: Raster::ZBuffer,
        ..RenderOptions::default()
    };
    g.bench_function("png_512_zbuffer_pixmap", |b| {
        b.iter(|| render_pixmap(&case.model, &case.style, &cam, &zbuffer))
    });
    g.bench_function("svg_and_png_512_encoded", |b| {
        b.iter(|| render(&case.model, &case.style, &cam, &opts).unwrap())
    });
    let right = Camera::named("right").unwrap();
    g.bench_function("svg_and_png_512_encoded_right_view", |b| {
        b.iter(|| render(&case.model, &case.style, &right, &opts).unwrap())
    });
    let tree = usvg::Tree::from_data(&case.svg, &usvg::Options::default()).unwrap();
    g.bench_function("resvg_input_512", |b| {
        b.iter(|| common::resvg_peer(&tree, 512))
    });
    // With the scaffolds' PNG settings, so that the pair compares like with like; resvg's
    // own `encode_png` uses the default level and costs several renders.
    g.bench_function("resvg_input_512_encoded", |b| {
        b.iter(|| common::encode_like_scaffolds(&common::resvg_peer(&tree, 512)))
    });
    g.finish();
}

/// A new view of cliparts with every part in the profile the rule suggests (most of them
/// round or bevelled: the worst case) next to the same cliparts all flat, on a layout of
/// overlapping slabs. The pipeline's `profiles_as_built` measures what a user gets.
fn profiles(c: &mut Criterion) {
    let opts = RenderOptions::default();
    for rel in [
        "twemoji/1fa91.svg",
        "twemoji/1f4a1.svg",
        "twemoji/1f6b2.svg",
    ] {
        let flat = common::load_corpus(rel);
        let shaped = common::with_suggested_profiles(&flat, &common::corpus_layout(&flat));
        let mut g = c.benchmark_group(format!("profiles_{}", flat.name));
        for view in ["upper45", "right", "top"] {
            let cam = Camera::named(view).unwrap();
            for (label, case) in [("flat", &flat), ("suggested", &shaped)] {
                g.bench_function(format!("{view}_{label}"), |b| {
                    b.iter(|| render(&case.model, &case.style, &cam, &opts).unwrap())
                });
            }
        }
        g.finish();
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20);
    targets = bench, profiles
}
criterion_main!(benches);
