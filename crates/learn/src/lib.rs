//! Training ClipFlip's learned guide.
//!
//! [`train`] is the one command's work: generate the dataset ([`dataset::generate`],
//! `clipflip-synth` drawings read back through the clipart parser), fit every head of
//! the model ([`fit`]) and return the [`Model`], whose JSON is the weights file. The
//! same options give the same bytes: the generator is seeded, the dataset's order is
//! fixed, and each head is fitted on one thread.
//!
//! [`evaluate`] measures a model on drawings it never saw, by category group: whole
//! groups held out of training (train on the others), or fresh objects of the trained
//! groups (in distribution).

pub mod dataset;
pub mod fit;

use std::collections::BTreeMap;

use clipflip_guide::learned::{
    features, predict_with, view_probabilities, Ensemble, Link, Model, TrainingInfo, ViewClass,
    FACE, FORMAT, FORMAT_VERSION, HEADS, OPTIONAL_HEADS,
};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

pub use dataset::{DataOptions, GeometryTarget, Sample};
pub use fit::{FitError, TreeParams};

/// Everything `clipflip train` can be asked.
#[derive(Clone, Debug, PartialEq)]
pub struct TrainOptions {
    pub data: DataOptions,
    pub trees: TreeParams,
    /// Category groups left out of training.
    pub hold_out: Vec<String>,
    /// [`Model::depth_shrink`]. Default 0.5.
    pub depth_shrink: f64,
}

impl Default for TrainOptions {
    fn default() -> TrainOptions {
        TrainOptions {
            data: DataOptions::default(),
            trees: TreeParams::default(),
            hold_out: Vec::new(),
            depth_shrink: 0.5,
        }
    }
}

/// Why training failed.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    #[error("unknown category group `{0}` (groups: {1})")]
    UnknownGroup(String, String),
    #[error("no drawing to train on (every group held out?)")]
    Empty,
    #[error(transparent)]
    Fit(#[from] FitError),
}

/// Checks that every held-out group exists.
pub fn check_groups(groups: &[String]) -> Result<(), Error> {
    let known = clipflip_synth::categories::groups();
    for g in groups {
        if !known.contains(&g.as_str()) {
            return Err(Error::UnknownGroup(g.clone(), known.join(", ")));
        }
    }
    Ok(())
}

/// Generates the training set and fits the model.
pub fn train(opts: &TrainOptions) -> Result<Model, Error> {
    check_groups(&opts.hold_out)?;
    let samples = dataset::generate(&opts.data, |c| !opts.hold_out.iter().any(|g| g == c.group));
    if samples.is_empty() {
        return Err(Error::Empty);
    }
    let mut model = fit_model(&samples, &opts.trees)?;
    model.depth_shrink = opts.depth_shrink;
    let mut cats: Vec<String> = clipflip_synth::categories()
        .iter()
        .filter(|c| !opts.hold_out.iter().any(|g| g == c.group))
        .map(|c| c.name.to_string())
        .collect();
    cats.sort();
    let mut settings = BTreeMap::new();
    settings.insert("trainer".into(), "forust-ml 0.8 gradient boosting".into());
    settings.insert("trees".into(), opts.trees.trees.to_string());
    settings.insert("depth".into(), opts.trees.depth.to_string());
    settings.insert("learning_rate".into(), opts.trees.learning_rate.to_string());
    settings.insert("l2".into(), opts.trees.l2.to_string());
    settings.insert(
        "min_leaf_weight".into(),
        opts.trees.min_leaf_weight.to_string(),
    );
    settings.insert("bins".into(), opts.trees.bins.to_string());
    settings.insert("colsample".into(), opts.trees.colsample.to_string());
    settings.insert("three_quarter".into(), opts.data.three_quarter.to_string());
    model.training = TrainingInfo {
        seed: opts.data.seed,
        objects: opts.data.objects,
        drawings: samples.len() as u64,
        categories: cats,
        held_out: opts.hold_out.clone(),
        settings,
    };
    Ok(model)
}

/// Which row of which sample a training row is.
#[derive(Clone, Copy)]
enum RowOf {
    Part(usize, usize),
    Object(usize),
    View(usize),
}

/// Fits every head on `samples`.
pub fn fit_model(samples: &[Sample], p: &TreeParams) -> Result<Model, Error> {
    let part_cols = features::part_row_names().len();
    let object_cols = features::object_row_names().len();
    let view_cols = features::OBJECT_FEATURES.len();
    let mut all_parts = Vec::new();
    let mut role_y = Vec::new();
    let mut geo = Vec::new();
    let (mut c2, mut c3, mut th) = (Vec::new(), Vec::new(), Vec::new());
    let (mut af, mut ab) = (Vec::new(), Vec::new());
    let (mut fronts, mut span_f, mut backs, mut span_b) =
        (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let (mut middle, mut centre, mut span) = (Vec::new(), Vec::new(), Vec::new());
    let (mut hosted, mut above) = (Vec::new(), Vec::new());
    let mut round = Vec::new();
    let mut objects = Vec::new();
    let mut depth_y = Vec::new();
    let mut views = Vec::new();
    let mut view_y: [Vec<f64>; 3] = [Vec::new(), Vec::new(), Vec::new()];
    for (si, s) in samples.iter().enumerate() {
        for (pi, (&sh, g)) in s.shading.iter().zip(&s.geometry).enumerate() {
            all_parts.push(RowOf::Part(si, pi));
            role_y.push(f64::from(u8::from(sh)));
            if let Some(g) = g {
                geo.push(RowOf::Part(si, pi));
                c2.push(f64::from(u8::from(g.copies >= 2)));
                c3.push(f64::from(u8::from(g.copies >= 3)));
                round.push(f64::from(u8::from(g.round)));
                let sp = (g.front - g.back).max(1e-3);
                let (at_f, at_b) = (g.front >= 1.0 - FACE, g.back <= FACE);
                af.push(f64::from(u8::from(at_f)));
                ab.push(f64::from(u8::from(at_b)));
                match (at_f, at_b) {
                    (true, false) => {
                        fronts.push(RowOf::Part(si, pi));
                        span_f.push(sp.ln());
                    }
                    (false, true) => {
                        backs.push(RowOf::Part(si, pi));
                        span_b.push(sp.ln());
                    }
                    (false, false) => {
                        middle.push(RowOf::Part(si, pi));
                        centre.push(0.5 * (g.front + g.back));
                        span.push(sp.ln());
                    }
                    (true, true) => {}
                }
                th.push((g.thickness / sp).clamp(1e-3, 1.0).ln());
                if let Some(a) = g.above {
                    hosted.push(RowOf::Part(si, pi));
                    above.push(a);
                }
            }
        }
        objects.push(RowOf::Object(si));
        depth_y.push(s.depth_log);
        views.push(RowOf::View(si));
        for v in ViewClass::ALL {
            view_y[v.index()].push(f64::from(u8::from(s.view == v)));
        }
    }
    let row = |r: RowOf, buf: &mut Vec<f64>| match r {
        RowOf::Part(si, pi) => buf.extend(samples[si].features.part_row(pi, &samples[si].prior)),
        RowOf::Object(si) => buf.extend(samples[si].features.object_row(&samples[si].prior)),
        RowOf::View(si) => buf.extend(samples[si].features.view_row()),
    };
    let weight = |r: &RowOf| match *r {
        RowOf::Part(si, _) | RowOf::Object(si) | RowOf::View(si) => samples[si].weight,
    };
    type Job<'a> = (&'static str, &'a [RowOf], usize, &'a [f64], Link);
    let jobs: Vec<Job> = vec![
        ("role", &all_parts, part_cols, &role_y, Link::Logistic),
        ("copies2", &geo, part_cols, &c2, Link::Logistic),
        ("copies3", &geo, part_cols, &c3, Link::Logistic),
        ("at_front", &geo, part_cols, &af, Link::Logistic),
        ("at_back", &geo, part_cols, &ab, Link::Logistic),
        ("span_front", &fronts, part_cols, &span_f, Link::Identity),
        ("span_back", &backs, part_cols, &span_b, Link::Identity),
        ("centre", &middle, part_cols, &centre, Link::Identity),
        ("span", &middle, part_cols, &span, Link::Identity),
        ("thickness", &geo, part_cols, &th, Link::Identity),
        ("above", &hosted, part_cols, &above, Link::Identity),
        ("depth", &objects, object_cols, &depth_y, Link::Identity),
        ("view_front", &views, view_cols, &view_y[0], Link::Logistic),
        ("view_side", &views, view_cols, &view_y[1], Link::Logistic),
        ("view_top", &views, view_cols, &view_y[2], Link::Logistic),
        ("round", &geo, part_cols, &round, Link::Logistic),
    ];
    debug_assert_eq!(jobs.len(), HEADS.len() + OPTIONAL_HEADS.len());
    let fitted: Vec<Result<(String, Ensemble), FitError>> = jobs
        .par_iter()
        .map(|(name, rows, cols, y, link)| {
            let fill = |i: usize, buf: &mut Vec<f64>| row(rows[i], buf);
            let w: Vec<f64> = rows.iter().map(weight).collect();
            fit::fit(name, rows.len(), *cols, &fill, y, &w, *link, p).map(|e| (name.to_string(), e))
        })
        .collect();
    let mut heads = BTreeMap::new();
    for f in fitted {
        let (k, e) = f?;
        heads.insert(k, e);
    }
    Ok(Model {
        format: FORMAT.to_string(),
        version: FORMAT_VERSION,
        part_features: features::part_row_names()
            .iter()
            .map(|s| s.to_string())
            .collect(),
        object_features: features::object_row_names()
            .iter()
            .map(|s| s.to_string())
            .collect(),
        training: TrainingInfo::default(),
        depth_shrink: 1.0,
        unsure: clipflip_guide::learned::UNSURE,
        heads,
    })
}

/// How well a model reads drawings, for one set of them.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Scores {
    pub drawings: usize,
    pub parts: usize,
    /// Shading suggestions (probability ≥ 0.5): precision and recall against the truth.
    pub shading_precision: f64,
    pub shading_recall: f64,
    pub shading_truth: usize,
    /// Copies (1, 2, 3+) right, over geometry parts; recall and precision of "2 or more".
    pub copies_accuracy: f64,
    pub copies_recall: f64,
    pub copies_precision: f64,
    /// Mean 1D IoU of the predicted span `[back, front]` with the true one (geometry
    /// parts, in user units: the object depth's error counts).
    pub slab_iou: f64,
    /// Mean absolute error of front and back, in true object depths.
    pub face_error: f64,
    /// Median of |ln(predicted D / true D)|.
    pub depth_log_error: f64,
    /// Share of drawings whose view class is right.
    pub view_accuracy: f64,
    /// Round profiles (probability ≥ 0.5, geometry parts): precision and recall against
    /// the generator's profile truth; NaN for a model without the `round` head.
    #[serde(default)]
    pub round_precision: f64,
    #[serde(default)]
    pub round_recall: f64,
}

/// Scores of `model` on `samples`, overall and per group and per category.
pub fn evaluate(model: &Model, samples: &[Sample]) -> BTreeMap<String, Scores> {
    let mut out = BTreeMap::new();
    out.insert("all".to_string(), scores(model, samples.iter().collect()));
    let mut groups: BTreeMap<String, Vec<&Sample>> = BTreeMap::new();
    for s in samples {
        groups
            .entry(format!("group {}", s.group))
            .or_default()
            .push(s);
        groups
            .entry(format!("category {}", s.category))
            .or_default()
            .push(s);
        if s.three_quarter {
            groups
                .entry("three-quarter views".into())
                .or_default()
                .push(s);
        }
    }
    for (k, v) in groups {
        out.insert(k, scores(model, v));
    }
    out
}

fn scores(model: &Model, samples: Vec<&Sample>) -> Scores {
    let (mut tp, mut fp, mut fneg) = (0usize, 0usize, 0usize);
    let (mut c_ok, mut c_n, mut c_tp, mut c_fp, mut c_fn) =
        (0usize, 0usize, 0usize, 0usize, 0usize);
    let (mut iou, mut face, mut geo) = (0.0, 0.0, 0usize);
    let mut depth_err = Vec::new();
    let mut view_ok = 0usize;
    let mut parts = 0usize;
    let (mut r_tp, mut r_fp, mut r_fn) = (0usize, 0usize, 0usize);
    for s in &samples {
        let probs = view_probabilities(model, &s.features);
        let best = (0..3)
            .max_by(|&a, &b| probs[a].total_cmp(&probs[b]))
            .unwrap_or(0);
        let predicted = ViewClass::ALL[best];
        let p = predict_with(
            model,
            &s.features,
            &s.prior,
            Some(s.view.view()),
            probs,
            predicted,
            predicted,
        );
        let depth = s.depth_log.exp() * s.prior.depth;
        for ((pp, &sh), g) in p.parts.iter().zip(&s.shading).zip(&s.geometry) {
            parts += 1;
            match (pp.shading >= 0.5, sh) {
                (true, true) => tp += 1,
                (true, false) => fp += 1,
                (false, true) => fneg += 1,
                _ => {}
            }
            if let Some(g) = g {
                c_n += 1;
                c_ok += usize::from(pp.copies == g.copies.min(3));
                match (pp.copies >= 2, g.copies >= 2) {
                    (true, true) => c_tp += 1,
                    (true, false) => c_fp += 1,
                    (false, true) => c_fn += 1,
                    _ => {}
                }
                // Both in user units, the truth's object centred on 0.
                let (tf, tb) = ((g.front - 0.5) * depth, (g.back - 0.5) * depth);
                let inter = (pp.front.min(tf) - pp.back.max(tb)).max(0.0);
                let union = (pp.front.max(tf) - pp.back.min(tb)).max(1e-9);
                iou += inter / union;
                if let Some(r) = pp.round {
                    match (r >= 0.5, g.round) {
                        (true, true) => r_tp += 1,
                        (true, false) => r_fp += 1,
                        (false, true) => r_fn += 1,
                        _ => {}
                    }
                }
                face += 0.5 * ((pp.front - tf).abs() + (pp.back - tb).abs()) / depth;
                geo += 1;
            }
        }
        depth_err.push((p.depth / depth).ln().abs());
        let predicted = ViewClass::of(p.predicted_view);
        view_ok += usize::from(predicted == s.view);
    }
    depth_err.sort_by(f64::total_cmp);
    let ratio = |a: usize, b: usize| {
        if b == 0 {
            f64::NAN
        } else {
            a as f64 / b as f64
        }
    };
    Scores {
        drawings: samples.len(),
        parts,
        shading_precision: ratio(tp, tp + fp),
        shading_recall: ratio(tp, tp + fneg),
        shading_truth: tp + fneg,
        copies_accuracy: ratio(c_ok, c_n),
        copies_recall: ratio(c_tp, c_tp + c_fn),
        copies_precision: ratio(c_tp, c_tp + c_fp),
        slab_iou: if geo > 0 { iou / geo as f64 } else { f64::NAN },
        face_error: if geo > 0 { face / geo as f64 } else { f64::NAN },
        depth_log_error: depth_err
            .get(depth_err.len() / 2)
            .copied()
            .unwrap_or(f64::NAN),
        view_accuracy: ratio(view_ok, samples.len()),
        round_precision: ratio(r_tp, r_tp + r_fp),
        round_recall: ratio(r_tp, r_tp + r_fn),
    }
}
