//! Scores the flat-extrusion baseline on every case of a benchmark folder (a check of
//! the scorer against the range the benchmark's README states):
//!
//! ```text
//! cargo run -p clipflip-eval --release --example baseline -- fixtures/benchmark
//! ```

use clipflip_clipart::{Clipart, ParseOptions};
use clipflip_eval::{
    drawing_size, flat_baseline, parse_index, score, Assembly, ScoreOptions, BASELINE_DEPTHS,
};
use clipflip_structure::{Annotations, Structure};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let dir = std::path::PathBuf::from(std::env::args().nth(1).ok_or("usage: baseline DIR")?);
    let index = parse_index(&std::fs::read_to_string(dir.join("index.json"))?)?;
    for case in index {
        let d = dir.join(&case.name);
        let clipart = Clipart::from_svg(
            &std::fs::read(d.join("clipart.svg"))?,
            &ParseOptions::default(),
        )?;
        let ann = Annotations::from_json(&std::fs::read_to_string(d.join("annotations.json"))?)?;
        let structure = Structure::resolve(&ann, &clipart)?;
        let truth = Assembly::from_obj(&std::fs::read(d.join("truth.obj"))?)?;
        for f in BASELINE_DEPTHS {
            let b = flat_baseline(&clipart, &structure.frame(), f * drawing_size(&clipart))?;
            let s = score(&truth, &b, structure.view, &ScoreOptions::default())?;
            let novel: Vec<String> = s
                .novel
                .iter()
                .map(|v| format!("{} {:.3}", v.view, v.iou))
                .collect();
            println!(
                "{:<22} {:>3.0}%  input {:.3}  {}  novel_mean {:.3}  volume {:.3}",
                case.name,
                f * 100.0,
                s.input_view.iou,
                novel.join("  "),
                s.novel_mean,
                s.volume
            );
        }
    }
    Ok(())
}
