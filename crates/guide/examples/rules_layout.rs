//! Prints the rules guide's layout (every instance's slab and the rule that fixed it)
//! of benchmark case folders, or times it on bare SVG files (default structure):
//!
//! ```text
//! cargo run --release -p clipflip-guide --example rules_layout -- fixtures/cases/tv_front
//! cargo run --release -p clipflip-guide --example rules_layout -- /path/to/*.svg
//! ```

use std::time::Instant;

use clipflip_clipart::{Clipart, ParseOptions};
use clipflip_guide::rules::{layout, RulesOptions};
use clipflip_structure::{Annotations, Structure};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut times = Vec::new();
    let mut skipped = 0;
    for arg in std::env::args().skip(1) {
        let path = std::path::Path::new(&arg);
        if path.extension().is_some_and(|e| e == "svg") {
            let Ok(clipart) = Clipart::from_svg(&std::fs::read(path)?, &ParseOptions::default())
            else {
                skipped += 1;
                continue;
            };
            let structure = Structure::defaults(&clipart);
            let t = Instant::now();
            let slabs = layout(&clipart, &structure, &RulesOptions::default());
            times.push((t.elapsed().as_secs_f64() * 1e3, arg.clone()));
            assert!(slabs.iter().all(|s| s.z.is_finite() && s.d > 0.0), "{arg}");
            continue;
        }
        let svg = std::fs::read(path.join("clipart.svg"))?;
        let clipart = Clipart::from_svg(&svg, &ParseOptions::default())?;
        let text = std::fs::read_to_string(path.join("annotations.json"))?;
        let structure = Structure::resolve(&Annotations::from_json(&text)?, &clipart)?;
        for s in layout(&clipart, &structure, &RulesOptions::default()) {
            println!(
                "{} {} {:.3} {:.3} {:?}",
                path.display(),
                s.id,
                s.z,
                s.d,
                s.rule
            );
        }
    }
    if !times.is_empty() {
        times.sort_by(|a, b| a.0.total_cmp(&b.0));
        let n = times.len();
        println!(
            "{n} files ({skipped} not parsed): layout median {:.2} ms, p99 {:.2} ms, max {:.2} ms ({})",
            times[n / 2].0,
            times[(n * 99) / 100].0,
            times[n - 1].0,
            times[n - 1].1
        );
    }
    Ok(())
}
