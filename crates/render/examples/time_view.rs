//! Times one view of a clipart extruded as slabs: `cargo run --release -p clipflip-render
//! --example time_view -- FILE.svg VIEW [SIZE]`.

#[path = "../tests/common/mod.rs"]
mod common;

use clipflip_render::{render_pixmap, render_svg, Camera, RenderOptions};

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
    let t = std::time::Instant::now();
    let svg = render_svg(&case.model, &case.style, &cam, &opts);
    let t_svg = t.elapsed();
    let t = std::time::Instant::now();
    let _p = render_pixmap(&case.model, &case.style, &cam, &opts);
    let t_png = t.elapsed();
    println!(
        "{}: {} instances, {faces} faces; svg {t_svg:?} ({} bytes), pixmap {t_png:?}",
        args[1],
        case.model.instances.len(),
        svg.len()
    );
}
