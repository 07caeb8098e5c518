//! Runs one stage of a view `N` times, for instruction counts under callgrind:
//! `valgrind --tool=callgrind target/release/examples/profile_view FILE.svg VIEW
//! svg|png|both|resvg|resvg-png|resvg-fast [N] [SIZE]` (FILE relative to `fixtures/corpus` or absolute).

#[path = "../tests/common/mod.rs"]
mod common;

use clipflip_render::{render, render_pixmap, render_svg, Camera, RenderOptions};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let path = std::path::Path::new(&args[1]);
    let rel = path.canonicalize().unwrap();
    let case = common::load_corpus(rel.to_str().unwrap());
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
