//! `clipflip guide`: make a guide and write it out for a person (or another tool) to
//! look at.
//!
//! ```text
//! clipflip guide --maps DIR [--views view.off] -o guide.ply [--mesh]
//! clipflip guide --guide scan.ply -o surface.obj --mesh
//! clipflip guide FILE.svg [-a A.json] [--maps DIR | --guide FILE] [--guide-frame fit|world]
//!                -o guide.ply [--mesh] [--report]
//! ```
//! Without a clipart the points stay in the source's own frame (no fit, no mask). With a
//! clipart they are fitted (or not, `--guide-frame world`), masked by its silhouette and
//! written in the world frame, like the models `build` exports; with only the clipart,
//! the rules guide is written. `--mesh` writes the Poisson surface of the points instead.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{bail, Context, Result};
use clipflip_guide::format::{
    read_shape, write_obj_mesh, write_obj_points, write_ply_mesh, write_ply_points,
};
use clipflip_guide::maps::{fuse, MapOptions};
use clipflip_guide::poisson::{reconstruct, PoissonOptions};
use clipflip_guide::{
    guide, part_counts, GuideFrame, GuideOptions, GuideSample, GuideSource, RulesOptions, Shape,
};
use clipflip_pipeline::files::Durability;

use crate::cmd::parts::{load_clipart, load_structure};
use crate::io;

#[derive(clap::Args)]
pub struct Args {
    /// The clipart (SVG): fits the guide to it and masks it by its silhouette. Alone, it
    /// gives the rules guide.
    pub svg: Option<PathBuf>,
    /// Annotation file (JSON) of the clipart.
    #[arg(short, long, requires = "svg")]
    pub annotations: Option<PathBuf>,
    /// A folder of Lun et al. 16-bit RGBA depth/normal maps (*.png).
    #[arg(long, conflicts_with = "guide")]
    pub maps: Option<PathBuf>,
    /// The cameras of the maps (an OFF of camera positions); default DIR/view.off.
    #[arg(long, requires = "maps")]
    pub views: Option<PathBuf>,
    /// A guide mesh or point cloud (OBJ, PLY, STL, OFF, glTF/GLB).
    #[arg(long)]
    pub guide: Option<PathBuf>,
    /// How the guide file or maps relate to the clipart: `fit` (scale and move onto the
    /// silhouette) or `world` (already in the world frame).
    #[arg(long, default_value = "fit", value_parser = ["fit", "world"])]
    pub guide_frame: String,
    /// Output file: .ply or .obj.
    #[arg(short, long)]
    pub output: PathBuf,
    /// Write the Poisson surface of the points (a closed mesh) instead of the points.
    #[arg(long)]
    pub mesh: bool,
    /// Poisson grid: cells per side (a power of two).
    #[arg(long, default_value_t = 128)]
    pub grid: usize,
    /// Sampling seed.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Samples drawn from a mesh file when there is no clipart to set the density.
    #[arg(long, default_value_t = 20_000)]
    pub samples: usize,
    /// Print how many samples fall in each part.
    #[arg(long, requires = "svg")]
    pub report: bool,
}

enum Out {
    Ply,
    Obj,
}

pub fn run(args: Args) -> Result<ExitCode> {
    let out = match args
        .output
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
    {
        Some(e) if e == "ply" => Out::Ply,
        Some(e) if e == "obj" => Out::Obj,
        _ => bail!(
            "{}: the output must be a .ply or .obj file",
            args.output.display()
        ),
    };
    if args.svg.is_none() && args.maps.is_none() && args.guide.is_none() {
        bail!("give a clipart (FILE.svg), --maps DIR or --guide FILE");
    }
    let frame: GuideFrame = args.guide_frame.parse()?;
    let mut inputs: Vec<PathBuf> = Vec::new();
    let maps = match &args.maps {
        Some(dir) => {
            let views_path = args.views.clone().unwrap_or_else(|| dir.join("view.off"));
            let (maps, views) = read_maps(dir, &views_path)?;
            inputs.extend(maps.iter().map(|(n, _)| dir.join(n)));
            inputs.push(views_path.clone());
            Some((maps, views, views_path))
        }
        None => None,
    };
    let guide_bytes = match &args.guide {
        Some(p) => {
            inputs.push(p.clone());
            Some(io::read(p)?)
        }
        None => None,
    };

    let samples: Vec<GuideSample> = match &args.svg {
        None => {
            // The source's own frame: no fit, no mask.
            if let Some((maps, views, views_path)) = &maps {
                fuse(maps, views, &MapOptions::default())
                    .with_context(|| {
                        format!(
                            "{} with {}",
                            args.maps.as_ref().unwrap().display(),
                            views_path.display()
                        )
                    })?
                    .samples()
            } else {
                let path = args.guide.as_ref().expect("checked above");
                let name = file_name(path);
                let bytes = guide_bytes.as_deref().expect("read above");
                match read_shape(&name, bytes, None).with_context(|| path.display().to_string())? {
                    Shape::Mesh(m) => m.sample(args.samples.max(1), args.seed),
                    Shape::Points(c) => c.samples(),
                }
            }
        }
        Some(svg) => {
            inputs.push(svg.clone());
            let clipart = load_clipart(svg)?;
            let structure = match &args.annotations {
                Some(a) => {
                    inputs.push(a.clone());
                    load_structure(a, &clipart)?
                }
                None => clipflip_structure::Structure::defaults(&clipart),
            };
            let name;
            let source = if let Some((maps, views, _)) = &maps {
                GuideSource::Maps { maps, views, frame }
            } else if let (Some(path), Some(bytes)) = (&args.guide, &guide_bytes) {
                name = file_name(path);
                GuideSource::File {
                    name: &name,
                    bytes,
                    format: None,
                    frame,
                }
            } else {
                GuideSource::Rules(RulesOptions::default())
            };
            let opts = GuideOptions {
                seed: args.seed,
                ..GuideOptions::default()
            };
            let g = guide(&source, &clipart, &structure, &opts).with_context(|| {
                args.guide
                    .as_ref()
                    .or(args.maps.as_ref())
                    .unwrap_or(svg)
                    .display()
                    .to_string()
            })?;
            println!(
                "{} samples kept, {} dropped by the silhouette mask",
                g.kept(),
                g.dropped
            );
            if args.report {
                for c in part_counts(&g, &clipart, &structure) {
                    println!("  {:<24} {}", c.id, c.samples);
                }
            }
            g.world_samples(&structure.frame())
        }
    };

    let refs: Vec<&Path> = inputs.iter().map(PathBuf::as_path).collect();
    let bytes = if args.mesh {
        let mesh = reconstruct(
            &samples,
            &PoissonOptions {
                grid: args.grid,
                ..PoissonOptions::default()
            },
        )
        .context("Poisson reconstruction")?;
        println!(
            "surface: {} vertices, {} triangles",
            mesh.positions.len(),
            mesh.triangles.len()
        );
        match out {
            Out::Ply => write_ply_mesh(&mesh),
            Out::Obj => write_obj_mesh(&mesh),
        }
    } else {
        println!("{} points", samples.len());
        match out {
            Out::Ply => write_ply_points(&samples),
            Out::Obj => write_obj_points(&samples),
        }
    };
    io::write_atomic(&args.output, &bytes, &refs, Durability::Synced)?;
    Ok(ExitCode::SUCCESS)
}

fn file_name(p: &Path) -> String {
    p.file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| p.display().to_string())
}

/// Named file contents: `(file name, bytes)`.
type NamedFiles = Vec<(String, Vec<u8>)>;

/// The `*.png` files of a folder (name order) and the views file.
fn read_maps(dir: &Path, views: &Path) -> Result<(NamedFiles, Vec<u8>)> {
    let entries = std::fs::read_dir(dir)
        .with_context(|| format!("cannot read the folder {}", dir.display()))?;
    let mut names: Vec<String> = entries
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.to_ascii_lowercase().ends_with(".png"))
        .collect();
    names.sort();
    if names.is_empty() {
        bail!("{}: no .png maps in the folder", dir.display());
    }
    let mut maps = Vec::with_capacity(names.len());
    for n in names {
        let bytes = io::read(&dir.join(&n))?;
        maps.push((n, bytes));
    }
    Ok((maps, io::read(views)?))
}
