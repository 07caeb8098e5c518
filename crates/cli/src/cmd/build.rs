//! `clipflip build FILE.svg [-a A.json] [--guide learned|rules|FILE|DIR] [--model M.json]
//! [--no-suggestions] [--guide-frame fit|world]
//! [--solver exact|greedy] [--attribution attributed|paper] [--views right,top,upper45]
//! [--size 512] [--steps] [--profiles suggested|annotated|flat] [--save-guide g.ply]
//! [--report] -o OUT/`
//!
//! Everything into one folder: `model.glb`, `model.obj`, `model.mtl`, `model.ply`,
//! `layout.json`, and `scaffold-<view>.svg` + `.png` for the input view and each target
//! view (with `--steps`, also `scaffold-<view>-step<k>.svg`). The files are replaced as
//! one set (`clipflip_pipeline::output_set`: a kill leaves the old set or the new one, and
//! the previous build's extra files go); none goes over an input.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{bail, Context, Result};
use clipflip_pipeline::files::Durability;
use clipflip_pipeline::{
    files, output_set, Attribution, BuildOptions, Error as BuildError, GuideFrame, GuideInput,
    Input, Profiles, Project, Raster, Solver,
};

#[derive(clap::Args)]
pub struct Args {
    /// The clipart (SVG).
    pub file: PathBuf,
    /// Annotation file (JSON); default: no annotations.
    #[arg(short, long)]
    pub annotations: Option<PathBuf>,
    /// The guide: `learned` (a model trained on generated clipart, with suggested
    /// annotations), `rules` (training-free heuristics; `builtin` is its former name), a
    /// mesh or point cloud (OBJ, PLY, STL, OFF, glTF/GLB) or a folder of Lun et al.
    /// depth/normal maps (*.png and view.off).
    #[arg(short, long, default_value = "learned")]
    pub guide: String,
    /// The learned guide's weights file (from `clipflip train`); default: the model
    /// built into the binary.
    #[arg(long)]
    pub model: Option<PathBuf>,
    /// Do not apply the learned guide's suggested annotations (role, copies, view).
    #[arg(long)]
    pub no_suggestions: bool,
    /// How a guide file or maps relate to the clipart: `fit` (scaled and moved onto the
    /// silhouette) or `world` (already in the world frame).
    #[arg(long, default_value = "fit", value_parser = ["fit", "world"])]
    pub guide_frame: String,
    /// `exact` (the global optimum) or `greedy` (the paper's method).
    #[arg(long, default_value = "exact", value_parser = ["exact", "greedy"])]
    pub solver: String,
    /// Which samples count for which part: `attributed` (each sample once) or `paper`.
    #[arg(long, default_value = "attributed", value_parser = ["attributed", "paper"])]
    pub attribution: String,
    /// Target views besides the input view, comma-separated: front back left right side
    /// top bottom upper45 or azA,elE; default front, right, top, upper45 less the input.
    #[arg(long, value_delimiter = ';')]
    pub views: Option<Vec<String>>,
    /// PNG size: pixels on the longer side.
    #[arg(long, default_value_t = 512)]
    pub size: u32,
    /// Also write step views `scaffold-<view>-step<k>.svg`, parts back to front.
    #[arg(long)]
    pub steps: bool,
    /// Write the guide samples (world frame, with normals) to this PLY file.
    #[arg(long)]
    pub save_guide: Option<PathBuf>,
    /// Print the layout (every instance's z and d), the cost and the stage timings.
    #[arg(long)]
    pub report: bool,
    /// How the PNG scaffolds are made: `vector` fills the SVG's exact visible regions
    /// (the PNG shows exactly what the SVG shows); `zbuffer` renders the meshes with an
    /// adaptively supersampled z-buffer, independently of the vector visibility.
    #[arg(long, default_value = "vector", value_parser = ["vector", "zbuffer"])]
    pub raster: String,
    /// Parts' shapes across their slabs: `suggested` (the annotation's `profile`, else
    /// the guide's suggestion: rods and blobs round, thick rounded rectangles bevelled,
    /// the rest flat), `annotated` (the annotation's, else flat; the guide's suggestions
    /// are listed in layout.json) or `flat` (straight extrusions only, the annotations'
    /// profiles ignored).
    #[arg(long, default_value = "suggested")]
    pub profiles: Profiles,
    /// Lay shading parts onto their caps (`--shading false` to leave them out).
    #[arg(long, default_value_t = true, action = clap::ArgAction::Set)]
    pub shading: bool,
    /// The output folder (created if missing).
    #[arg(short, long)]
    pub output: PathBuf,
}

/// The largest PNG side `--size` takes.
const MAX_SIZE: u32 = 8192;

/// Splits `right,top,az30,el20` into views, keeping `azA,elE` pairs together.
fn split_views(raw: &[String]) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    for part in raw.iter().flat_map(|s| s.split(',')) {
        let part = part.trim();
        if part.is_empty() {
            continue;
        }
        match out.last_mut() {
            Some(last)
                if last.starts_with("az") && !last.contains("el") && part.starts_with("el") =>
            {
                last.push(',');
                last.push_str(part);
            }
            _ => out.push(part.to_string()),
        }
    }
    out
}

fn file_name(p: &Path) -> String {
    p.file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| p.display().to_string())
}

/// Map files as (file name, PNG bytes).
type Maps = Vec<(String, Vec<u8>)>;

/// The `*.png` maps of a folder (name order), its `view.off`, and every path read.
fn read_maps(dir: &Path) -> Result<(Maps, Vec<u8>, Vec<PathBuf>)> {
    let entries = std::fs::read_dir(dir)
        .with_context(|| format!("cannot read the guide folder {}", dir.display()))?;
    let mut names: Vec<String> = entries
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.to_ascii_lowercase().ends_with(".png"))
        .collect();
    names.sort();
    if names.is_empty() {
        bail!("{}: no .png maps in the guide folder", dir.display());
    }
    let mut paths = Vec::new();
    let mut maps = Vec::with_capacity(names.len());
    for n in names {
        let p = dir.join(&n);
        maps.push((n, files::read(&p)?));
        paths.push(p);
    }
    let views = dir.join("view.off");
    let bytes = files::read(&views)?;
    paths.push(views);
    Ok((maps, bytes, paths))
}

pub fn run(args: Args) -> Result<ExitCode> {
    // 8192² RGBA is 256 MB per image: the pixel limit.
    if args.size == 0 || args.size > MAX_SIZE {
        bail!("--size: must be 1 to {MAX_SIZE} pixels, got {}", args.size);
    }
    let svg = files::read(&args.file)?;
    let annotations = match &args.annotations {
        Some(p) => Some(files::read_text(p)?),
        None => None,
    };
    let guide_frame = if args.guide_frame == "world" {
        GuideFrame::World
    } else {
        GuideFrame::Fit
    };
    let mut inputs: Vec<PathBuf> = vec![args.file.clone()];
    inputs.extend(args.annotations.iter().cloned());
    let keyword = match args.guide.as_str() {
        "learned" => Some(GuideInput::Learned),
        "rules" | "builtin" => Some(GuideInput::Rules),
        _ => None,
    };
    let guide_path = keyword.is_none().then(|| PathBuf::from(&args.guide));
    let guide = match &guide_path {
        None => keyword.unwrap_or_default(),
        Some(p) if p.is_dir() => {
            let (maps, views, paths) = read_maps(p)?;
            inputs.extend(paths);
            GuideInput::Maps {
                maps,
                views,
                frame: guide_frame,
            }
        }
        Some(p) => {
            inputs.push(p.clone());
            GuideInput::File {
                name: file_name(p),
                bytes: files::read(p)?,
                frame: guide_frame,
            }
        }
    };

    let mut options = BuildOptions::default();
    options.solve.solver = if args.solver == "greedy" {
        Solver::Greedy
    } else {
        Solver::Exact
    };
    options.solve.attribution = if args.attribution == "paper" {
        Attribution::Paper
    } else {
        Attribution::Attributed
    };
    options.render.size = args.size;
    options.render.shading = args.shading;
    options.render.raster = if args.raster == "zbuffer" {
        Raster::ZBuffer
    } else {
        Raster::Vector
    };
    options.steps = args.steps;
    options.profiles = args.profiles;
    options.views = args.views.as_deref().map(split_views);
    options.learned.suggestions = !args.no_suggestions;
    if let Some(path) = &args.model {
        inputs.push(path.clone());
        let m = clipflip_guide::learned::Model::from_json(&files::read_text(path)?)
            .with_context(|| path.display().to_string())?;
        options.learned.model = Some(std::sync::Arc::new(m));
    }

    let project = Project::open(&svg, annotations.as_deref(), guide, &options)
        .map_err(|e| name_input(e, &args, guide_path.as_deref()))?;
    for w in &project.warnings() {
        log::warn!("{}: {w}", args.file.display());
    }
    let outputs = project
        .outputs()
        .map_err(|e| name_input(e, &args, guide_path.as_deref()))?;

    let input_refs: Vec<&Path> = inputs.iter().map(PathBuf::as_path).collect();
    // Refuse before writing anything, so that a clash leaves no half-written folder.
    if let Some(p) = &args.save_guide {
        if let Some(input) = inputs.iter().find(|i| files::same_file(p, i)) {
            bail!("refusing to overwrite the input file {}", input.display());
        }
    }
    let set: Vec<(&str, &[u8])> = outputs
        .iter()
        .map(|o| (o.name.as_str(), o.bytes.as_slice()))
        .collect();
    output_set::replace(&args.output, &set, &input_refs)?;
    if let Some(p) = &args.save_guide {
        files::write_atomic(p, &project.guide_ply(), &input_refs, Durability::Remade)?;
    }
    if args.report {
        print_report(&project, &outputs);
    }
    println!(
        "{}: {} instances, {} files written to {}",
        args.file.display(),
        project.model().instances.len(),
        outputs.len() + usize::from(args.save_guide.is_some()),
        args.output.display()
    );
    Ok(ExitCode::SUCCESS)
}

/// The error with the file it is about.
fn name_input(e: BuildError, args: &Args, guide: Option<&Path>) -> anyhow::Error {
    let file = match e.input() {
        Input::Clipart => Some(args.file.clone()),
        Input::Annotations => Some(
            args.annotations
                .clone()
                .unwrap_or_else(|| args.file.clone()),
        ),
        Input::Guide => guide.map(Path::to_path_buf),
        Input::Options => None,
    };
    match file {
        Some(f) => anyhow::Error::new(e).context(f.display().to_string()),
        None => anyhow::Error::new(e),
    }
}

fn print_report(project: &Project, outputs: &[clipflip_pipeline::Output]) {
    let l = project.layout();
    println!(
        "layout: solver {}, attribution {}, omega {}, cost {:.6} (cover {:.6} + thickness {:.6}), {} guide samples ({} dropped by the mask, {} unattributed)",
        l.solver,
        l.attribution,
        l.omega,
        l.cost.total,
        l.cost.cover,
        l.cost.thickness,
        project.guide().samples.len(),
        project.guide().dropped,
        l.unattributed
    );
    let w = l
        .instances
        .iter()
        .map(|i| i.id.len())
        .max()
        .unwrap_or(2)
        .max(2);
    println!(
        "{:<w$}  {:>10}  {:>10}  {:>8}  source",
        "id", "z", "d", "samples"
    );
    for i in &l.instances {
        println!(
            "{:<w$}  {:>10.4}  {:>10.4}  {:>8}  {:?}",
            i.id, i.z, i.d, i.samples, i.source
        );
    }
    let t = project.timings();
    let ms = |d: std::time::Duration| d.as_secs_f64() * 1e3;
    println!(
        "time: clipart {:.2} ms, structure {:.2} ms, guide {:.2} ms, solve {:.2} ms, model {:.2} ms",
        ms(t.clipart),
        ms(t.structure),
        ms(t.guide),
        ms(t.solve),
        ms(t.model)
    );
    for o in outputs {
        println!("  {} ({} bytes)", o.name, o.bytes.len());
    }
}
