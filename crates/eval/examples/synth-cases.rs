//! Writes benchmark cases drawn by the clipart generator into a folder:
//!
//! ```text
//! cargo run -p clipflip-eval --release --example synth-cases -- OUT_DIR [OBJECTS] [GROUP,GROUP…]
//! ```
//!
//! One case per object (OBJECTS per category, default 4) of every category, or of the
//! listed groups; `index.json` names each case's category and group, so `clipflip eval`
//! reports by category. Output is deterministic.

use std::path::PathBuf;

use clipflip_eval::synthetic::{synthetic_cases, synthetic_index_json, SyntheticOptions};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let out = PathBuf::from(
        args.next()
            .ok_or("usage: synth-cases OUT_DIR [OBJECTS] [GROUPS]")?,
    );
    let objects = args.next().map(|s| s.parse()).transpose()?.unwrap_or(4);
    let groups = args
        .next()
        .map(|s| s.split(',').map(String::from).collect())
        .unwrap_or_default();
    let cases = synthetic_cases(&SyntheticOptions {
        objects,
        groups,
        ..SyntheticOptions::default()
    });
    for c in &cases {
        let dir = out.join(&c.name);
        std::fs::create_dir_all(&dir)?;
        std::fs::write(dir.join("clipart.svg"), &c.clipart_svg)?;
        std::fs::write(dir.join("annotations.json"), &c.annotations_json)?;
        std::fs::write(dir.join("truth.obj"), &c.truth_obj)?;
        // The truth is also a perfect guide, the upper bound of what extrusion can do.
        std::fs::write(dir.join("guide_exact.obj"), &c.truth_obj)?;
    }
    std::fs::write(out.join("index.json"), synthetic_index_json(&cases))?;
    println!("{} cases written to {}", cases.len(), out.display());
    Ok(())
}
