//! `clipflip batch IN_DIR -o OUT_DIR [--views …] [--jobs N]`: every SVG of a folder
//! built with the defaults (learned guide, no annotations) into its own output folder
//! `OUT_DIR/<file stem>/`, in parallel, with a progress bar.
//!
//! A failure never stops the batch: each is listed with its reason, and so is a panic
//! inside one item (caught and reported as a failure). An SVG with nothing to build
//! (nothing in it fills or strokes any area) is skipped. The last line is
//! `N ok, F failed, S skipped`; `OUT_DIR/batch.json` lists every item. Exit 0 when none
//! failed, 1 otherwise, 2 when the folders themselves are unusable.

use std::cell::RefCell;
use std::panic::{self, AssertUnwindSafe};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

use anyhow::{bail, Context, Result};
use clipflip_pipeline::files::Durability;
use clipflip_pipeline::{BuildOptions, Error as BuildError, GuideInput, Profiles, Project};
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use serde::Serialize;

use crate::io;

#[derive(clap::Args)]
pub struct Args {
    /// The folder of SVG files (not searched recursively).
    pub in_dir: PathBuf,
    /// The output folder; each SVG gets `OUT_DIR/<file stem>/`.
    #[arg(short, long = "out")]
    pub out_dir: PathBuf,
    /// Target views besides the input view, comma-separated or repeated
    /// (`right,top,az30,el20`: a custom camera keeps its comma); default front, right,
    /// top, upper45 less the input view.
    #[arg(long, num_args = 1..)]
    pub views: Option<Vec<String>>,
    /// Files built at once.
    #[arg(short, long, default_value_t = 2)]
    pub jobs: usize,
    /// Parts' profiles, as `clipflip build --profiles`: `suggested`, `annotated` or `flat`.
    #[arg(long, default_value = "suggested")]
    pub profiles: Profiles,
}

/// What became of one SVG.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "lowercase", tag = "status", content = "reason")]
enum Outcome {
    Ok,
    Failed(String),
    Skipped(String),
}

#[derive(Clone, Debug, Serialize)]
struct Item {
    file: String,
    #[serde(flatten)]
    outcome: Outcome,
    millis: f64,
}

pub fn run(args: Args) -> Result<ExitCode> {
    if !args.in_dir.is_dir() {
        bail!("{}: not a folder", args.in_dir.display());
    }
    if args.jobs == 0 {
        bail!("--jobs: must be at least 1");
    }
    let mut files: Vec<PathBuf> = std::fs::read_dir(&args.in_dir)
        .with_context(|| format!("cannot list {}", args.in_dir.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.is_file() && p.extension().is_some_and(|x| x.eq_ignore_ascii_case("svg")))
        .collect();
    files.sort();
    std::fs::create_dir_all(&args.out_dir)
        .with_context(|| format!("cannot create {}", args.out_dir.display()))?;
    let options = BuildOptions {
        views: args.views.as_deref().map(split_views),
        profiles: args.profiles,
        ..BuildOptions::default()
    };

    let bar = ProgressBar::new(files.len() as u64);
    bar.set_style(
        ProgressStyle::with_template(
            "{elapsed_precise} [{bar:40}] {pos}/{len} {per_sec} eta {eta} {msg}",
        )
        .expect("a valid template")
        .progress_chars("=> "),
    );
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(args.jobs)
        .build()
        .context("cannot start the worker threads")?;

    // Panics are caught per item; the hook keeps their message and place for the report
    // instead of printing them over the progress bar.
    let previous_hook = panic::take_hook();
    panic::set_hook(Box::new(|info| {
        let place = info
            .location()
            .map(|l| format!(" at {}:{}", l.file(), l.line()))
            .unwrap_or_default();
        PANIC.with(|p| *p.borrow_mut() = Some(format!("{}{place}", payload_text(info.payload()))));
    }));
    let started = Instant::now();
    let items: Vec<Item> = pool.install(|| {
        files
            .par_iter()
            .map(|file| {
                let t = Instant::now();
                let outcome = match panic::catch_unwind(AssertUnwindSafe(|| {
                    build_one(file, &args.out_dir, &options)
                })) {
                    Ok(o) => o,
                    Err(payload) => {
                        let msg = PANIC
                            .with(|p| p.borrow_mut().take())
                            .unwrap_or_else(|| payload_text(&*payload));
                        Outcome::Failed(format!("panic: {msg}"))
                    }
                };
                bar.inc(1);
                Item {
                    file: file.display().to_string(),
                    outcome,
                    millis: t.elapsed().as_secs_f64() * 1e3,
                }
            })
            .collect()
    });
    let wall = started.elapsed();
    panic::set_hook(previous_hook);
    bar.finish_and_clear();

    let count = |f: fn(&Outcome) -> bool| items.iter().filter(|i| f(&i.outcome)).count();
    let ok = count(|o| matches!(o, Outcome::Ok));
    let failed = count(|o| matches!(o, Outcome::Failed(_)));
    let skipped = count(|o| matches!(o, Outcome::Skipped(_)));
    for i in &items {
        match &i.outcome {
            Outcome::Failed(r) => println!("FAILED  {}: {r}", i.file),
            Outcome::Skipped(r) => println!("SKIPPED {}: {r}", i.file),
            Outcome::Ok => {}
        }
    }
    let report = serde_json::json!({
        "in_dir": args.in_dir.display().to_string(),
        "ok": ok, "failed": failed, "skipped": skipped,
        "wall_seconds": wall.as_secs_f64(),
        "median_millis": median(items.iter().map(|i| i.millis).collect()),
        "items": items,
    });
    let report_path = args.out_dir.join("batch.json");
    io::write_atomic(
        &report_path,
        serde_json::to_string_pretty(&report)?.as_bytes(),
        &[],
        Durability::Synced,
    )?;
    eprintln!(
        "{} files in {:.1} s ({} jobs), median {:.1} ms per file; report: {}",
        files.len(),
        wall.as_secs_f64(),
        args.jobs,
        median(items.iter().map(|i| i.millis).collect()),
        report_path.display()
    );
    println!("{ok} ok, {failed} failed, {skipped} skipped");
    Ok(if failed == 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}

#[cfg(test)]
mod tests {
    #[test]
    fn views_split_at_commas_but_keep_custom_cameras() {
        let v =
            |a: &[&str]| super::split_views(&a.iter().map(|s| s.to_string()).collect::<Vec<_>>());
        assert_eq!(v(&["right,az30,el20,top"]), ["right", "az30,el20", "top"]);
        assert_eq!(v(&["az-10,el45", "upper45"]), ["az-10,el45", "upper45"]);
        assert_eq!(v(&["front,", ",top"]), ["front", "top"]);
    }
}

thread_local! {
    static PANIC: RefCell<Option<String>> = const { RefCell::new(None) };
}

fn payload_text(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        s.to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "(no message)".into()
    }
}

/// `right,top,az30,el20` → `right`, `top`, `az30,el20`: split at commas, except the one
/// inside a custom camera `azA,elE`.
fn split_views(args: &[String]) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    for tok in args
        .iter()
        .flat_map(|a| a.split(','))
        .map(str::trim)
        .filter(|t| !t.is_empty())
    {
        match out.last_mut() {
            Some(prev)
                if tok.starts_with("el") && prev.starts_with("az") && !prev.contains(',') =>
            {
                prev.push(',');
                prev.push_str(tok);
            }
            _ => out.push(tok.to_string()),
        }
    }
    out
}

fn median(mut v: Vec<f64>) -> f64 {
    if v.is_empty() {
        return 0.0;
    }
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

/// Builds one SVG into `out_dir/<stem>/`.
fn build_one(file: &Path, out_dir: &Path, options: &BuildOptions) -> Outcome {
    let svg = match io::read(file) {
        Ok(b) => b,
        Err(e) => return Outcome::Failed(format!("{e:#}")),
    };
    let project = match Project::open(&svg, None, GuideInput::Learned, options) {
        Ok(p) => p,
        Err(BuildError::Clipart(clipflip_clipart::Error::NoParts)) => {
            return Outcome::Skipped(clipflip_clipart::Error::NoParts.to_string())
        }
        Err(e) => return Outcome::Failed(e.to_string()),
    };
    let outputs = match project.outputs() {
        Ok(o) => o,
        Err(e) => return Outcome::Failed(e.to_string()),
    };
    let stem = file
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let dir = out_dir.join(stem);
    let set: Vec<(&str, &[u8])> = outputs
        .iter()
        .map(|o| (o.name.as_str(), o.bytes.as_slice()))
        .collect();
    match clipflip_pipeline::output_set::replace(&dir, &set, &[file]) {
        Ok(_) => Outcome::Ok,
        Err(e) => Outcome::Failed(e.to_string()),
    }
}
