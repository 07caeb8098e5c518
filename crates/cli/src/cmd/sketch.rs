//! `clipflip sketch FILE.svg -o sketch.png [--size 256] [-a A.json]`: the clipart as the
//! black-on-white line drawing a sketch network takes (outlines of the geometry parts and
//! the clipart's outline strokes; shading parts and colour removed), centred.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{bail, Context, Result};
use clipflip_guide::sketch::{render_sketch, SketchOptions};
use clipflip_pipeline::files::Durability;

use crate::cmd::parts::{load_clipart, load_structure};
use crate::io;

#[derive(clap::Args)]
pub struct Args {
    /// The clipart.
    pub file: PathBuf,
    /// Output PNG.
    #[arg(short, long)]
    pub output: PathBuf,
    /// Side of the square image in pixels.
    #[arg(long, default_value_t = 256)]
    pub size: u32,
    /// Annotation file (JSON): shading and ignored parts are left out.
    #[arg(short, long)]
    pub annotations: Option<PathBuf>,
    /// Line width in pixels at 256 px (scaled with --size).
    #[arg(long, default_value_t = 1.5)]
    pub line_width: f64,
}

pub fn run(args: Args) -> Result<ExitCode> {
    if !args
        .output
        .extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("png"))
    {
        bail!("{}: the output must be a .png file", args.output.display());
    }
    let clipart = load_clipart(&args.file)?;
    let mut inputs = vec![args.file.as_path()];
    let structure = match &args.annotations {
        Some(a) => {
            inputs.push(a.as_path());
            load_structure(a, &clipart)?
        }
        None => clipflip_structure::Structure::defaults(&clipart),
    };
    let opts = SketchOptions {
        size: args.size,
        line_width: args.line_width,
        ..SketchOptions::default()
    };
    let png = render_sketch(&clipart, &structure, &opts)
        .with_context(|| args.file.display().to_string())?;
    io::write_atomic(&args.output, &png, &inputs, Durability::Synced)?;
    Ok(ExitCode::SUCCESS)
}
