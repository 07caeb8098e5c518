//! Times one view of a clipart extruded as slabs: `cargo run --release -p clipflip-render
//! --example time_view -- FILE.svg VIEW [SIZE]`.

#[path = "../tests/common/mod.rs"]
mod common;

use clipflip_render::{render, render_pixmap, render_svg, Camera, Raster, RenderOptions};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let path = std::path::Path::new(&args[1]);
    let rel = path.canonicalize().unwrap();
    let case = common::load_corpus(rel.to_str().unwrap());
    let cam = Camera::named(args.get(2).map_or("upper45", |s| s.as_str())).unwrap();
    let opts = RenderOptions {
        size: args.get(3).map_or(512, |s| s.parse().unwrap()),
        ..RenderOptions::default()
    };
    let faces: usize = case
        .model
        .instances
        .iter()
        .map(|m| m.mesh.walls.len() + 2)
        .sum();
    // The fastest of ten runs: the machine is shared.
    let min_of = |f: &dyn Fn()| {
        (0..10)
            .map(|_| {
                let t = std::time::Instant::now();
                f();
                t.elapsed()
            })
            .min()
            .unwrap()
    };
    let svg = render_svg(&case.model, &case.style, &cam, &opts);
    let t_svg = min_of(&|| {
        render_svg(&case.model, &case.style, &cam, &opts);
    });
    let t_png = min_of(&|| {
        render_pixmap(&case.model, &case.style, &cam, &opts);
    });
    let zopts = RenderOptions {
        raster: Raster::ZBuffer,
        ..opts.clone()
    };
    let t_zbuf = min_of(&|| {
        render_pixmap(&case.model, &case.style, &cam, &zopts);
    });
    let t_both = min_of(&|| {
        render(&case.model, &case.style, &cam, &opts).unwrap();
    });
    let tree = usvg::Tree::from_data(&case.svg, &usvg::Options::default()).unwrap();
    let t_resvg = min_of(&|| {
        common::resvg_peer(&tree, opts.size);
    });
    println!(
        "{}: {} instances, {faces} faces; svg {t_svg:?} ({} bytes), pixmap {t_png:?} (z-buffer \
         {t_zbuf:?}), svg + png encoded {t_both:?}, resvg of the input {t_resvg:?}",
        args[1],
        case.model.instances.len(),
        svg.len()
    );
}
