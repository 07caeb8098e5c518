//! Writes the generated benchmark cases (`clipflip_eval::cases::catalog`) into a folder,
//! by default `fixtures/cases/` of the repository:
//!
//! ```text
//! cargo run -p clipflip-eval --example gen-cases [-- OUT_DIR]
//! ```
//!
//! Each case gets `clipart.svg`, `annotations.json`, `truth.obj`, `guide_exact.obj` and
//! `guide_noisy.ply`; the folder gets `index.json`. Output is deterministic.

use std::path::PathBuf;

use clipflip_eval::cases::{catalog, generate, index_json};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out = std::env::args_os()
        .nth(1)
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/cases"));
    let specs = catalog();
    for spec in &specs {
        let files = generate(spec)?;
        let dir = out.join(spec.name);
        std::fs::create_dir_all(&dir)?;
        std::fs::write(dir.join("clipart.svg"), &files.clipart_svg)?;
        std::fs::write(dir.join("annotations.json"), &files.annotations_json)?;
        std::fs::write(dir.join("truth.obj"), &files.truth_obj)?;
        std::fs::write(dir.join("guide_exact.obj"), &files.truth_obj)?;
        std::fs::write(dir.join("guide_noisy.ply"), &files.guide_noisy_ply)?;
        println!(
            "{:<22} {:<9} {:<6} {:>2} instances",
            spec.name, spec.category, spec.view, files.instances
        );
    }
    std::fs::write(out.join("index.json"), index_json(&specs))?;
    println!("{} cases written to {}", specs.len(), out.display());
    Ok(())
}
