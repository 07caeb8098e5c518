//! Writes the drawings of a few objects of a category, with their truth and a PNG of
//! each, for looking at: `cargo run -p clipflip-synth --example gallery -- CATEGORY N OUT`.

use std::path::Path;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if args.len() < 4 {
        eprintln!("usage: gallery CATEGORY|all N OUT");
        std::process::exit(2);
    }
    let n: u64 = args[2].parse().expect("N");
    let out = Path::new(&args[3]);
    std::fs::create_dir_all(out).expect("out");
    let cats: Vec<_> = if args[1] == "all" {
        clipflip_synth::categories()
    } else {
        vec![clipflip_synth::category(&args[1]).expect("category")]
    };
    let opts = clipflip_synth::DatasetOptions::default();
    for cat in &cats {
        for i in 0..n {
            for (k, d) in clipflip_synth::dataset_drawings(cat, i, &opts)
                .iter()
                .enumerate()
            {
                let c = &d.truth.camera;
                let name = if c.turn == 0.0 && c.raise == 0.0 {
                    format!("{}_{i}_{k}_{}", cat.name, c.view)
                } else {
                    format!(
                        "{}_{i}_{k}_{}_t{:.0}_r{:.0}",
                        cat.name, c.view, c.turn, c.raise
                    )
                };
                std::fs::write(out.join(format!("{name}.svg")), &d.svg).expect("write");
                std::fs::write(
                    out.join(format!("{name}.json")),
                    serde_json::to_string_pretty(&d.truth).expect("json"),
                )
                .expect("write");
                let tree = usvg::Tree::from_data(d.svg.as_bytes(), &usvg::Options::default())
                    .expect("svg");
                let size = 160u32;
                let mut pm = tiny_skia::Pixmap::new(size, size).expect("pixmap");
                pm.fill(tiny_skia::Color::WHITE);
                let s = size as f32 / tree.size().width();
                resvg::render(
                    &tree,
                    tiny_skia::Transform::from_scale(s, s),
                    &mut pm.as_mut(),
                );
                pm.save_png(out.join(format!("{name}.png"))).expect("png");
            }
        }
    }
}
