//! Runs one stage of a view `N` times, for instruction counts under callgrind:
//! `valgrind --tool=callgrind target/release/examples/profile_view FILE.svg VIEW
//! svg|png|both|resvg|resvg-png|resvg-fast [N] [SIZE]` (FILE relative to `fixtures/corpus` or absolute;
//! `PROFILED=1` for the suggested profiles).

#[path = "../tests/common/mod.rs"]
mod common;

use clipflip_render::{render, render_pixmap, render_svg, Camera, RenderOptions};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let path = std::path::Path::new(&args[1]);
    let rel = path.canonicalize().unwrap();
    let mut case = common::load_corpus(rel.to_str().unwrap());
    // PROFILED=1: the parts in the profiles the guide suggests.
    if std::env::var_os("PROFILED").is_some() {
        case = common::with_suggested_profiles(&case, &common::corpus_layout(&case));
    }
    if std::env::var_os("COUNT").is_some() {
        let facets: usize = case
            .model
            .instances
            .iter()
            .map(|m| m.mesh.facets.len())
            .sum();
        let walls: usize = case
            .model
            .instances
            .iter()
            .map(|m| m.mesh.walls.len())
            .sum();
        let verts: usize = case
            .model
            .instances
            .iter()
            .map(|m| m.mesh.positions.len())
            .sum();
        eprintln!("facets {facets} walls {walls} vertices {verts}");
        if std::env::var("COUNT").as_deref() == Ok("2") {
            for m in &case.model.instances {
                if !m.mesh.facets.is_empty() {
                    eprintln!(
                        "  {} {:?} levels {} facets {} outline {} convex {}",
                        m.id,
                        m.profile,
                        m.levels.0.len(),
                        m.mesh.facets.len(),
                        m.region.outer().points().len(),
                        m.mesh.convex
                    );
                }
            }
        }
    }
    let cam = Camera::named(&args[2]).unwrap();
    let what = args[3].as_str();
    let n: usize = args.get(4).map_or(1, |s| s.parse().unwrap());
    let opts = RenderOptions {
        size: args.get(5).map_or(512, |s| s.parse().unwrap()),
        ..RenderOptions::default()
    };
    let tree = usvg::Tree::from_data(&case.svg, &usvg::Options::default()).unwrap();
    for _ in 0..n {
        match what {
            "svg" => drop(render_svg(&case.model, &case.style, &cam, &opts)),
            "png" => drop(render_pixmap(&case.model, &case.style, &cam, &opts)),
            "both" => drop(render(&case.model, &case.style, &cam, &opts).unwrap()),
            "resvg" => drop(common::resvg_peer(&tree, opts.size)),
            // As the resvg command line does: rendered, then saved as PNG.
            "resvg-png" => drop(common::resvg_peer(&tree, opts.size).encode_png().unwrap()),
            // Rendered, then encoded as the scaffolds' PNGs are.
            "resvg-fast" => drop(common::encode_like_scaffolds(&common::resvg_peer(
                &tree, opts.size,
            ))),
            _ => panic!("svg, png, both, resvg, resvg-png or resvg-fast"),
        }
    }
}
