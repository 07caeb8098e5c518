//! `clipflip train [-o learned.json] [--objects N] [--seed S] [--hold-out GROUPS]
//! [--trees N] [--depth D] [--jobs N] [--json]`: trains the learned guide.
//!
//! Generates the training set (`--objects` objects of every category, each drawn from
//! the axis views and, for a share, three-quarter views), fits the model's heads and
//! writes the weights file. The same options give the same bytes on any machine and any
//! number of threads. Then scores the model on drawings it never saw: fresh objects of
//! every trained category, and with `--hold-out`, whole category groups it was not
//! trained on.
//!
//! The weights built into the binary are `crates/guide/model/learned.json`, made by
//! `clipflip train -o crates/guide/model/learned.json` with the defaults.

use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

use anyhow::{Context, Result};
use clipflip_learn::{dataset, evaluate, DataOptions, Scores, TrainOptions, TreeParams};
use clipflip_pipeline::files::Durability;

use crate::io;

#[derive(clap::Args)]
pub struct Args {
    /// Where to write the weights file; without it the model is only scored.
    #[arg(short, long)]
    pub output: Option<PathBuf>,
    /// Objects per category in the training set.
    #[arg(long, default_value_t = DataOptions::default().objects)]
    pub objects: u64,
    /// The generator's seed.
    #[arg(long, default_value_t = DataOptions::default().seed)]
    pub seed: u64,
    /// Category groups left out of training (comma-separated), scored as unseen.
    #[arg(long, value_delimiter = ',')]
    pub hold_out: Vec<String>,
    /// Trees per head.
    #[arg(long, default_value_t = TreeParams::default().trees)]
    pub trees: usize,
    /// Depth of each tree.
    #[arg(long, default_value_t = TreeParams::default().depth)]
    pub depth: usize,
    /// Smallest hessian sum in a leaf (rows, for squared loss).
    #[arg(long, default_value_t = TreeParams::default().min_leaf_weight)]
    pub min_leaf: f32,
    /// Share of the feature columns each tree may split on.
    #[arg(long, default_value_t = TreeParams::default().colsample)]
    pub colsample: f64,
    /// How far the object depth follows the model rather than the rules prior (0–1).
    #[arg(long, default_value_t = TrainOptions::default().depth_shrink)]
    pub depth_shrink: f64,
    /// Objects per category of the fresh test set.
    #[arg(long, default_value_t = 40)]
    pub test_objects: u64,
    /// Worker threads (the result does not depend on it).
    #[arg(long, short, default_value_t = 2)]
    pub jobs: usize,
    /// Print the scores as JSON.
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: Args) -> Result<ExitCode> {
    clipflip_learn::check_groups(&args.hold_out)?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(args.jobs.max(1))
        .build()
        .context("cannot start the worker threads")?;
    let opts = TrainOptions {
        data: DataOptions {
            seed: args.seed,
            objects: args.objects,
            ..DataOptions::default()
        },
        trees: TreeParams {
            trees: args.trees,
            depth: args.depth,
            min_leaf_weight: args.min_leaf,
            colsample: args.colsample,
            ..TreeParams::default()
        },
        hold_out: args.hold_out.clone(),
        depth_shrink: args.depth_shrink,
    };
    if !(0.0..=1.0).contains(&args.depth_shrink) {
        anyhow::bail!(
            "--depth-shrink must be within 0 and 1, got {}",
            args.depth_shrink
        );
    }
    let t = Instant::now();
    let model = pool.install(|| clipflip_learn::train(&opts))?;
    eprintln!(
        "trained on {} drawings of {} categories in {:.0?}",
        model.training.drawings,
        model.training.categories.len(),
        t.elapsed()
    );
    if let Some(out) = &args.output {
        io::write_atomic(out, model.to_json().as_bytes(), &[], Durability::Synced)?;
        eprintln!("wrote {}", out.display());
    }
    // Fresh objects: indices past every training object.
    let test = DataOptions {
        seed: args.seed,
        first: 1 << 40,
        objects: args.test_objects,
        ..DataOptions::default()
    };
    let t = Instant::now();
    let samples = pool.install(|| dataset::generate(&test, |_| true));
    let scores = evaluate(&model, &samples);
    eprintln!(
        "scored {} fresh drawings in {:.0?}",
        samples.len(),
        t.elapsed()
    );
    if args.json {
        println!("{}", serde_json::to_string_pretty(&scores)?);
    } else {
        print_table(&scores, &args.hold_out);
    }
    Ok(ExitCode::SUCCESS)
}

fn print_table(scores: &std::collections::BTreeMap<String, Scores>, held: &[String]) {
    println!(
        "{:<32} {:>6} {:>7} {:>7} {:>7} {:>7} {:>7} {:>7} {:>7} {:>7} {:>7} {:>7}",
        "drawings of",
        "n",
        "shade P",
        "shade R",
        "copies",
        "cop R",
        "cop P",
        "slab",
        "D err",
        "view",
        "round P",
        "round R"
    );
    for (k, v) in scores {
        let unseen = held.iter().any(|g| k == &format!("group {g}"))
            || k.strip_prefix("category ").is_some_and(|c| {
                clipflip_synth::category(c).is_some_and(|c| held.iter().any(|g| g == c.group))
            });
        println!(
            "{:<32} {:>6} {:>7.3} {:>7.3} {:>7.3} {:>7.3} {:>7.3} {:>7.3} {:>7.3} {:>7.3} {:>7.3} {:>7.3}",
            format!("{k}{}", if unseen { " (unseen)" } else { "" }),
            v.drawings,
            v.shading_precision,
            v.shading_recall,
            v.copies_accuracy,
            v.copies_recall,
            v.copies_precision,
            v.slab_iou,
            v.depth_log_error,
            v.view_accuracy,
            v.round_precision,
            v.round_recall
        );
    }
}
