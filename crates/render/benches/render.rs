//! One view of a ~20-part model (Twemoji 1fa91, 19 parts, slab layout) as SVG, as a
//! 512 px PNG (the default fill of the visible regions, and the z-buffer), and both at
//! once as `build` makes them, next to resvg rendering the input SVG at 512 px (the peer:
//! the target is that a new view costs no more than that).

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
    let tree = usvg::Tree::from_data(&case.svg, &usvg::Options::default()).unwrap();
    g.bench_function("resvg_input_512", |b| {
        b.iter(|| {
            let mut p = tiny_skia::Pixmap::new(512, 512).unwrap();
            let s = 512.0 / tree.size().width();
            resvg::render(
                &tree,
                tiny_skia::Transform::from_scale(s, s),
                &mut p.as_mut(),
            );
            p
        })
    });
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20);
    targets = bench
}
criterion_main!(benches);
