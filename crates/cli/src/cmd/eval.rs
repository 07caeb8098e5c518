//! `clipflip eval DIR [--guide learned|rules|exact|noisy] [--only-view] [--model FILE]
//! [--solver exact|greedy] [--profiles suggested|annotated|flat] [--json]`: builds every case of a benchmark folder (the format
//! of `shared/benchmark`) and scores it against its truth as the benchmark's README
//! defines, beside the flat baseline. `--only-view` builds each case from its view alone
//! (every other annotation dropped), as a user who gives nothing else would.
//!
//! Exit 0 when every case was built and scored, 1 when some case failed (each is listed
//! with its reason; the others are still scored), 2 for a folder that is not a benchmark.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{bail, Context, Result};
use clap::ValueEnum;
use clipflip_clipart::{Clipart, ParseOptions};
use clipflip_eval::retrieval::RetrievalIndex;
use clipflip_eval::{
    drawing_size, flat_baseline, parse_index, score, table, Assembly, BaselineScores, CaseEntry,
    CaseReport, ScoreOptions, Scores, Summary, BASELINE_DEPTHS,
};
use clipflip_geom::View;
use clipflip_pipeline::{
    Attribution, BuildOptions, GuideFrame, GuideInput, Profiles, Project, Solver,
};
use clipflip_structure::{Annotations, Structure};
use rayon::prelude::*;

use crate::io;

/// Which guide each case is built with.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum GuideChoice {
    /// The case's `guide_exact.obj`: the truth itself.
    Exact,
    /// The case's `guide_noisy.ply`: a poor point cloud.
    Noisy,
    /// The learned guide (the default of `clipflip build`), with its suggestions.
    Learned,
    /// The training-free rules guide (`builtin` is its former name).
    #[value(alias = "builtin")]
    Rules,
    /// The paper's retrieval baseline: the generated object whose silhouette is nearest
    /// the clipart's (same view), fitted onto it.
    Retrieval,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum SolverChoice {
    Exact,
    Greedy,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum AttributionChoice {
    Attributed,
    Paper,
}

#[derive(clap::Args)]
pub struct Args {
    /// A benchmark folder: `index.json` and one folder per case.
    pub dir: PathBuf,
    /// The guide to build with.
    #[arg(long, value_enum, default_value = "learned")]
    pub guide: GuideChoice,
    /// Build each case from its annotations' view alone, every other annotation dropped.
    #[arg(long)]
    pub only_view: bool,
    /// The learned guide's weights file; default: the model built into the binary.
    #[arg(long)]
    pub model: Option<PathBuf>,
    /// The layout solver.
    #[arg(long, value_enum, default_value = "exact")]
    pub solver: SolverChoice,
    /// Which guide samples count for which part.
    #[arg(long, value_enum, default_value = "attributed")]
    pub attribution: AttributionChoice,
    /// Parts' profiles, as `clipflip build --profiles`: `suggested`, `annotated` or
    /// `flat` (straight extrusions, the paper's). Unlike `build`, `annotated` by default:
    /// the scores measure the slabs the guide and the solver find, against truths that
    /// are boxes and prisms (`--profiles suggested` scores what `build` makes).
    #[arg(long, default_value = "annotated")]
    pub profiles: Profiles,
    /// Print JSON instead of the table.
    #[arg(long)]
    pub json: bool,
    /// Cases built at once.
    #[arg(long, short, default_value_t = 2)]
    pub jobs: usize,
}

pub fn run(args: Args) -> Result<ExitCode> {
    let index_path = args.dir.join("index.json");
    let index = parse_index(&io::read_text(&index_path)?)
        .with_context(|| args.dir.display().to_string())?;
    if index.is_empty() {
        bail!("{}: the benchmark has no cases", index_path.display());
    }
    let mut options = BuildOptions::default();
    options.solve.solver = match args.solver {
        SolverChoice::Exact => Solver::Exact,
        SolverChoice::Greedy => Solver::Greedy,
    };
    options.solve.attribution = match args.attribution {
        AttributionChoice::Attributed => Attribution::Attributed,
        AttributionChoice::Paper => Attribution::Paper,
    };
    options.profiles = args.profiles;
    if let Some(path) = &args.model {
        let m = clipflip_guide::learned::Model::from_json(&io::read_text(path)?)
            .with_context(|| path.display().to_string())?;
        options.learned.model = Some(std::sync::Arc::new(m));
    }
    let only_view = args.only_view;
    let retrieval = (args.guide == GuideChoice::Retrieval).then(pool_index);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(args.jobs.max(1))
        .build()
        .context("cannot start the worker threads")?;
    let reports: Vec<CaseReport> = pool.install(|| {
        index
            .par_iter()
            .map(|case| {
                evaluate(
                    &args.dir,
                    case,
                    args.guide,
                    only_view,
                    retrieval.as_ref(),
                    &options,
                )
            })
            .collect()
    });
    let summary = Summary::of(&reports);
    if args.json {
        let doc = serde_json::json!({
            "dir": args.dir.display().to_string(),
            "guide": format!("{:?}", args.guide).to_lowercase(),
            "only_view": only_view,
            "solver": format!("{:?}", args.solver).to_lowercase(),
            "attribution": format!("{:?}", args.attribution).to_lowercase(),
            "profiles": args.profiles.to_string(),
            "cases": reports,
            "summary": summary,
        });
        println!("{}", serde_json::to_string_pretty(&doc)?);
    } else {
        println!(
            "{}: guide {:?}, solver {:?}, attribution {:?}, profiles {}{}",
            args.dir.display(),
            args.guide,
            args.solver,
            args.attribution,
            args.profiles,
            if only_view {
                ", only the view given"
            } else {
                ""
            }
        );
        print!("{}", table(&reports));
    }
    Ok(if summary.failed == 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}

/// One case: its reconstruction's scores (or the reason it has none) and the baseline's.
fn evaluate(
    dir: &Path,
    case: &CaseEntry,
    guide: GuideChoice,
    only_view: bool,
    index: Option<&RetrievalIndex>,
    options: &BuildOptions,
) -> CaseReport {
    let view = case.view.parse::<View>().unwrap_or_default();
    let mut report = CaseReport {
        name: case.name.clone(),
        view,
        category: case.category.clone(),
        group: case.group.clone(),
        scores: None,
        error: None,
        baseline: Vec::new(),
    };
    let d = dir.join(&case.name);
    let inputs = (|| -> Result<(Vec<u8>, String, Assembly)> {
        let svg = io::read(&d.join("clipart.svg"))?;
        let ann_path = d.join("annotations.json");
        let ann = io::read_text(&ann_path)?;
        let truth_path = d.join("truth.obj");
        let truth = Assembly::from_obj(&io::read(&truth_path)?)
            .with_context(|| truth_path.display().to_string())?;
        Ok((svg, ann, truth))
    })();
    let inputs = inputs.and_then(|(svg, ann, truth)| {
        if !only_view {
            return Ok((svg, ann, truth));
        }
        let a = Annotations::from_json(&ann).context("annotations.json")?;
        let view_only = Annotations {
            view: a.view,
            ..Annotations::default()
        };
        Ok((svg, view_only.to_json(), truth))
    });
    let (svg, ann, truth) = match inputs {
        Ok(x) => x,
        Err(e) => {
            report.error = Some(chain(&e));
            return report;
        }
    };
    match baseline(&svg, &ann, &truth) {
        Ok((v, b)) => {
            report.view = v;
            report.baseline = b;
        }
        Err(e) => {
            report.error = Some(format!("{}: {}", d.display(), chain(&e)));
            return report;
        }
    }
    match reconstruct(&d, &svg, &ann, guide, index, options).and_then(|recon| {
        Ok(score(
            &truth,
            &recon,
            report.view,
            &ScoreOptions::default(),
        )?)
    }) {
        Ok(s) => report.scores = Some(s),
        Err(e) => report.error = Some(chain(&e)),
    }
    report
}

/// The retrieval baseline's collection: 20 objects of every category (indices from 2³⁰,
/// apart from the training sets and the synthetic cases), axis views.
fn pool_index() -> RetrievalIndex {
    RetrievalIndex::build(1, 1 << 30, 20)
}

/// The flat baseline's scores at every depth of [`BASELINE_DEPTHS`].
fn baseline(svg: &[u8], ann: &str, truth: &Assembly) -> Result<(View, Vec<BaselineScores>)> {
    let clipart = Clipart::from_svg(svg, &ParseOptions::default()).context("clipart.svg")?;
    let a = Annotations::from_json(ann).context("annotations.json")?;
    let structure = Structure::resolve(&a, &clipart).context("annotations.json")?;
    let mut out = Vec::new();
    for f in BASELINE_DEPTHS {
        let b = flat_baseline(&clipart, &structure.frame(), f * drawing_size(&clipart))?;
        let scores: Scores = score(truth, &b, structure.view, &ScoreOptions::default())?;
        out.push(BaselineScores {
            depth_fraction: f,
            scores,
        });
    }
    Ok((structure.view, out))
}

/// Builds the case with the chosen guide and reads its model back as an assembly.
fn reconstruct(
    dir: &Path,
    svg: &[u8],
    ann: &str,
    guide: GuideChoice,
    index: Option<&RetrievalIndex>,
    options: &BuildOptions,
) -> Result<Assembly> {
    let file_guide = |name: &str| -> Result<GuideInput> {
        Ok(GuideInput::File {
            name: name.to_string(),
            bytes: io::read(&dir.join(name))?,
            frame: GuideFrame::World,
        })
    };
    let input = match guide {
        GuideChoice::Exact => file_guide("guide_exact.obj")?,
        GuideChoice::Noisy => file_guide("guide_noisy.ply")?,
        GuideChoice::Learned => GuideInput::Learned,
        GuideChoice::Rules => GuideInput::Rules,
        GuideChoice::Retrieval => {
            let clipart =
                Clipart::from_svg(svg, &ParseOptions::default()).context("clipart.svg")?;
            let a = Annotations::from_json(ann).context("annotations.json")?;
            let view = Structure::resolve(&a, &clipart)
                .context("annotations.json")?
                .view;
            let e = index
                .and_then(|i| i.nearest(&clipart, view))
                .context("no generated drawing of this view to retrieve")?;
            GuideInput::File {
                name: format!("retrieved-{}.obj", e.category),
                bytes: e.obj.clone().into_bytes(),
                frame: GuideFrame::Fit,
            }
        }
    };
    let project = Project::open(svg, Some(ann), input, options).context("build")?;
    let obj = clipflip_model::to_obj(project.model(), "model.mtl");
    Assembly::from_obj(obj.as_bytes()).context("the built model.obj")
}

fn chain(e: &anyhow::Error) -> String {
    e.chain()
        .map(|c| c.to_string())
        .collect::<Vec<_>>()
        .join(": ")
}
