//! The learned guide: a model trained on procedurally generated multi-view clipart
//! (`clipflip-synth`) that predicts, from the clipart alone, each part's role, copies and
//! depth slab and the object's depth and view.
//!
//! # Why
//! The paper's guide is a network pretrained on 3D shapes; it breaks on clipart because
//! "the geometric styles of clipart and the shapes in their training dataset differ",
//! and the paper names the fix it could not afford: "re-train their model with a huge
//! clipart dataset". We generate that dataset (3D part assemblies of ~50 categories drawn
//! the way clipart is drawn, with the truth of every drawn element) and learn what the
//! rules guide ([`crate::rules`]) guesses.
//!
//! # The model
//! Gradient-boosted trees over hand-made features ([`features`]): the regions' shape
//! measures, where each part sits in the silhouette, what it is drawn on (its *host*) and
//! how its colour relates to the host's, paint order, look-alike parts, and the input
//! view. Heads ([`Model`]):
//! - `role`: the probability that the part is drawn shading (a shadow band, a highlight,
//!   a glint, a reflection, a side tone) rather than a 3D part;
//! - `copies2`, `copies3`: the probabilities that it stands for at least 2 (3) objects;
//! - `at_front`, `at_back`: the probabilities that its span (the span of all its copies
//!   along the view axis) reaches the object's front face, and its back face (within
//!   [`FACE`] of the object depth `D`, the object's depth being `[0, 1]`) — which
//!   decides the form of its slab: spanning the object, at the front, at the back, or
//!   inside; `span_front`, `span_back`: `ln` of the span over `D` of a part at the front
//!   (back) only; `centre`, `span`: the centre of the span over `D` and `ln` of the span
//!   over `D` of a part inside; `thickness`: `ln` of one copy's thickness over the span;
//! - `above`: for a part drawn on another (its host holds at least 90 % of it: a window
//!   on a wall, a screen in its bezel), how far its front face is in front of the host's,
//!   over `D` — details are placed on what they are drawn on, host first;
//! - `depth`: `ln(D / D₀)`, the object's depth over the rules guide's prior `D₀ = κ s`
//!   ([`prior`]), so that the model falls back to the prior where it knows nothing;
//! - `view_front`, `view_side`, `view_top`: which view the clipart is drawn from.
//!
//! Trees suit this: the features are heterogeneous and relational, the data is tabular,
//! training on 2 cores takes minutes, and evaluation is a few comparisons per tree
//! (pure Rust, [`forest`]). The weights file (`model/learned.json`, built into the
//! binary) is written by `clipflip train`, which rebuilds it bit for bit from its seed.
//!
//! # From prediction to guide
//! [`predict`] gives a [`Prediction`]; [`suggest`] turns its role, copies and view
//! into *suggested annotations* (applied only where the user's annotations say nothing,
//! never making a build fail); [`slabs`] gives every instance of the resolved structure
//! its slab, and [`samples`] the guide samples on those slabs' surfaces, which the solver
//! then fits under the structure's constraints.

pub mod features;
pub mod forest;
pub mod prior;
mod suggest;

use std::collections::BTreeMap;
use std::sync::OnceLock;

use clipflip_clipart::Clipart;
use clipflip_geom::{Rng, View};
use clipflip_structure::{Role, Structure};
use serde::{Deserialize, Serialize};

pub use features::{features, Features, ViewClass};
pub use forest::{Ensemble, Link, Tree};
pub use prior::{prior, Prior};
pub use suggest::{apply, suggest, Suggestion, SuggestionValue};

use crate::{Error, GuideSample};

/// The weights file built into the binary.
const BUILTIN_MODEL: &str = include_str!("../../model/learned.json");

/// Format tag of a weights file.
pub const FORMAT: &str = "clipflip-learned";
/// Version of the weights file format and of the feature set.
pub const FORMAT_VERSION: u32 = 2;

/// How many of [`HEADS`], from the first, are read per part (the rest per object);
/// `above` is the last of them.
const PART_HEADS: usize = 11;

/// Head names, in the order the weights file lists them.
pub const HEADS: &[&str] = &[
    "role",
    "copies2",
    "copies3",
    "at_front",
    "at_back",
    "span_front",
    "span_back",
    "centre",
    "span",
    "thickness",
    "above",
    "depth",
    "view_front",
    "view_side",
    "view_top",
];

/// Heads a weights file may lack (an older file reads as before): `round`, the
/// probability that a geometry part is round across the view axis (its profile).
pub const OPTIONAL_HEADS: &[&str] = &["round"];

/// How the model was trained, as recorded in its file.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct TrainingInfo {
    pub seed: u64,
    /// Objects per category.
    pub objects: u64,
    pub drawings: u64,
    pub categories: Vec<String>,
    /// Category groups left out of training.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub held_out: Vec<String>,
    /// Trainer settings (trees, depth, learning rate…), as text.
    #[serde(default)]
    pub settings: BTreeMap<String, String>,
}

/// A trained model: one ensemble per head.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Model {
    pub format: String,
    pub version: u32,
    /// Column names of the per-part rows, checked against this build's features.
    pub part_features: Vec<String>,
    /// Column names of the object rows.
    pub object_features: Vec<String>,
    pub training: TrainingInfo,
    /// How far the object depth follows the `depth` head rather than the rules prior
    /// `D₀`: `D = D₀ · exp(shrink · head)`. Measured on category groups held out of
    /// training, the head alone misses unseen categories' depth by more than the prior
    /// does (median factor 1.7 against 1.45) while halving the error on seen ones; half
    /// way is as good as the prior on unseen categories and better on seen ones (see
    /// BENCHMARKS.md, "Learned guide").
    #[serde(default = "one")]
    pub depth_shrink: f64,
    /// Where either face's probability of lying on the object's face is within this of
    /// one half, the model is unsure of the part's form and the rules guide's slab is
    /// used for it (0 never; the default [`UNSURE`]).
    #[serde(default = "unsure")]
    pub unsure: f64,
    pub heads: BTreeMap<String, Ensemble>,
}

fn one() -> f64 {
    1.0
}

fn unsure() -> f64 {
    UNSURE
}

impl Model {
    /// The model built into the binary (parsed once).
    pub fn builtin() -> &'static Model {
        static MODEL: OnceLock<Model> = OnceLock::new();
        MODEL.get_or_init(|| {
            Model::from_json(BUILTIN_MODEL)
                .expect("the built-in weights file is valid (a test checks it)")
        })
    }

    /// Parses and checks a weights file: its format, version, feature names and every
    /// tree.
    pub fn from_json(text: &str) -> Result<Model, Error> {
        let bad = |reason: String| Error::InvalidModel { reason };
        let m: Model = serde_json::from_str(text).map_err(|e| bad(e.to_string()))?;
        if !(m.depth_shrink.is_finite() && (0.0..=1.0).contains(&m.depth_shrink)) {
            return Err(bad(format!(
                "depth_shrink {} is not in [0, 1]",
                m.depth_shrink
            )));
        }
        if !(m.unsure.is_finite() && (0.0..=0.5).contains(&m.unsure)) {
            return Err(bad(format!("unsure {} is not in [0, 0.5]", m.unsure)));
        }
        if m.format != FORMAT || !(1..=FORMAT_VERSION).contains(&m.version) {
            return Err(bad(format!(
                "format `{}` version {}, this build reads `{FORMAT}` versions 1 to {FORMAT_VERSION}",
                m.format, m.version
            )));
        }
        let part = features::part_row_names();
        if m.part_features != part {
            return Err(bad(
                "its per-part features are not this build's (retrain it)".into(),
            ));
        }
        let object = features::object_row_names();
        if m.object_features != object {
            return Err(bad(
                "its object features are not this build's (retrain it)".into()
            ));
        }
        for &h in HEADS.iter().chain(OPTIONAL_HEADS) {
            let Some(e) = m.heads.get(h) else {
                if OPTIONAL_HEADS.contains(&h) {
                    continue;
                }
                return Err(bad(format!("head `{h}` is missing")));
            };
            let want = match h {
                "depth" => object.len(),
                "view_front" | "view_side" | "view_top" => features::OBJECT_FEATURES.len(),
                _ => part.len(),
            };
            if e.features != want {
                return Err(bad(format!(
                    "head `{h}` takes {} columns, not {want}",
                    e.features
                )));
            }
            e.validate().map_err(|r| bad(format!("head `{h}`: {r}")))?;
        }
        Ok(m)
    }

    /// The weights file: compact JSON, the same bytes for the same model.
    pub fn to_json(&self) -> String {
        serde_json::to_string(self).expect("models serialise") + "\n"
    }

    fn head(&self, name: &str) -> &Ensemble {
        &self.heads[name]
    }
}

/// The model's reading of one part.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PartPrediction {
    /// Probability that the part is drawn shading.
    pub shading: f64,
    /// Most likely number of objects it stands for (1–3), and its probability.
    pub copies: usize,
    pub copies_confidence: f64,
    /// Front and back faces of the span of all its copies, view frame (user units, the
    /// object's depth extent centred on 0).
    pub front: f64,
    pub back: f64,
    /// One copy's thickness when it has copies (else the span), user units.
    pub thickness: f64,
    /// Probability that the part is round across the view axis (a rod or a tube seen
    /// from the side, a ball): the suggested profile. `None` for a weights file without
    /// the `round` head.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub round: Option<f64>,
}

/// The model's reading of a clipart.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Prediction {
    /// The view the per-part predictions assume: the given one, else the predicted one.
    pub view: View,
    /// Whether `view` was given (by the annotations) rather than predicted.
    pub view_given: bool,
    /// The predicted view class and its probability (whatever was given).
    pub predicted_view: View,
    pub view_confidence: f64,
    /// The probabilities of the view classes front, side and top.
    pub view_probabilities: [f64; 3],
    /// The object's depth `D`, user units.
    pub depth: f64,
    /// One entry per clipart part.
    pub parts: Vec<PartPrediction>,
}

/// The view classes' probabilities for a clipart, normalised to sum to 1.
pub fn view_probabilities(model: &Model, f: &Features) -> [f64; 3] {
    let row = f.view_row();
    let mut p = [
        model.head("view_front").predict(&row),
        model.head("view_side").predict(&row),
        model.head("view_top").predict(&row),
    ];
    let sum: f64 = p.iter().sum();
    if sum > 0.0 {
        for x in &mut p {
            *x /= sum;
        }
    } else {
        p = [1.0, 0.0, 0.0];
    }
    p
}

/// A detail stands at most this fraction of the object depth in front of its host's
/// front face (and never behind it: it is painted later). The `above` head alone put a
/// television's knobs two thirds of the depth in front of the set.
pub const ABOVE: f64 = 0.1;

/// The default of [`Model::unsure`].
pub const UNSURE: f64 = 0.3;

/// A face of a part within this fraction of the object depth from the object's own
/// front (back) face counts as on it (the `at_front` and `at_back` heads).
pub const FACE: f64 = 0.1;

/// A view other than front is predicted only at this probability or above; below it the
/// clipart counts as drawn from the front, the default a user expects.
pub const VIEW_CONFIDENCE: f64 = 0.6;

/// Predicts every part of a clipart from its features, assuming the input view `view`
/// when given, else the predicted one (front unless another is at least
/// [`VIEW_CONFIDENCE`] likely).
pub fn predict(model: &Model, clipart: &Clipart, f: &Features, view: Option<View>) -> Prediction {
    let probs = view_probabilities(model, f);
    let best = (0..3)
        .max_by(|&a, &b| probs[a].total_cmp(&probs[b]))
        .unwrap_or(0);
    let predicted = ViewClass::ALL[best];
    let chosen = if probs[best] >= VIEW_CONFIDENCE {
        predicted
    } else {
        ViewClass::Front
    };
    let class = view.map(ViewClass::of).unwrap_or(chosen);
    let pr = prior(clipart, class, f.scale);
    let mut p = predict_with(model, f, &pr, view, probs, predicted, chosen);
    rods_are_round(clipart, &mut p);
    p
}

/// A rod (a part made of a stroke: a lamp's pole, a fender, a spoke) is as deep as it is
/// wide, centred where the model put it. A rule over the model's output: the training
/// drawings draw no strokes as parts (their line layers are outlines), so the trees have
/// never seen a rod's slab and give it the span of whatever it resembles.
fn rods_are_round(clipart: &Clipart, p: &mut Prediction) {
    for (part, q) in clipart.parts.iter().zip(&mut p.parts) {
        let Some(w) = crate::rules::rod_width(part) else {
            continue;
        };
        let d = w.min(p.depth);
        let c = 0.5 * (q.front + q.back);
        q.front = c + d / 2.0;
        q.back = c - d / 2.0;
        q.thickness = if q.copies > 1 { q.thickness.min(d) } else { d };
    }
}

/// [`predict`] once the view is chosen and its prior made: `probs` the view classes'
/// probabilities, `predicted` the most likely class, `chosen` the one used when no view
/// is given.
pub fn predict_with(
    model: &Model,
    f: &Features,
    pr: &Prior,
    view: Option<View>,
    probs: [f64; 3],
    predicted: ViewClass,
    chosen: ViewClass,
) -> Prediction {
    let best = predicted.index();
    // Drawn from the top, the model reads a drawing worse than the rules do (measured on
    // the public and own cases: desks, stoves, boats, jets; BENCHMARKS.md, "Learned
    // guide"), so there the rules' depth and slabs are kept and the model only suggests
    // roles and copies.
    let top = view.map(ViewClass::of).unwrap_or(chosen) == ViewClass::Top;
    let unsure_margin = if top { 0.5 } else { model.unsure };
    // The rules' own extent (their slabs' fractions are of it), where they give one.
    let rules_extent = pr.object[0] * f.scale;
    let depth = if top && rules_extent.is_finite() && rules_extent > 0.0 {
        rules_extent
    } else {
        (model.depth_shrink
            * model
                .head("depth")
                .predict(&f.object_row(pr))
                .clamp(-3.0, 3.0))
        .exp()
            * pr.depth
    };
    let n = f.parts.len();
    let mut parts: Vec<PartPrediction> = Vec::with_capacity(n);
    // Fronts as fractions of the depth (0 the object's back, 1 its front), for hosts.
    let mut fronts: Vec<f64> = Vec::with_capacity(n);
    // Every head's raw output per part, averaged over each group of look-alikes: the
    // wheels of a car, the windows of a wall, the mirror pair of a chair's posts are one
    // kind of part, and should not get two kinds of slab.
    let rows: Vec<Vec<f64>> = (0..n).map(|i| f.part_row(i, pr)).collect();
    let mut raw: Vec<[f64; PART_HEADS]> = vec![[0.0; PART_HEADS]; n];
    for (k, h) in HEADS[..PART_HEADS].iter().enumerate() {
        for (r, y) in raw.iter_mut().zip(model.head(h).predict_rows(&rows)) {
            r[k] = y;
        }
    }
    // Round, averaged over look-alikes like the rest.
    let round: Option<Vec<f64>> = model.heads.get("round").map(|h| {
        let y = h.predict_rows(&rows);
        let mut sums: std::collections::BTreeMap<usize, (f64, usize)> = Default::default();
        for (i, v) in y.iter().enumerate() {
            let e = sums
                .entry(f.alike.get(i).copied().unwrap_or(i))
                .or_default();
            e.0 += v;
            e.1 += 1;
        }
        (0..n)
            .map(|i| {
                let (s, c) = sums[&f.alike.get(i).copied().unwrap_or(i)];
                s / c as f64
            })
            .collect()
    });
    let mut sums: std::collections::BTreeMap<usize, ([f64; PART_HEADS], usize)> =
        Default::default();
    for (i, r) in raw.iter().enumerate() {
        let e = sums
            .entry(f.alike.get(i).copied().unwrap_or(i))
            .or_insert(([0.0; PART_HEADS], 0));
        for (acc, x) in e.0.iter_mut().zip(r) {
            *acc += x;
        }
        e.1 += 1;
    }
    for (i, r) in raw.iter_mut().enumerate() {
        let (s, c) = sums[&f.alike.get(i).copied().unwrap_or(i)];
        // `above` is relative to each part's own host, which look-alikes share or not.
        for (x, sum) in r.iter_mut().zip(&s).take(PART_HEADS - 1) {
            *x = sum / c as f64;
        }
    }
    for (i, r) in raw.iter().enumerate() {
        let shading = r[0];
        let (c2, c3) = (r[1], r[2]);
        let (copies, copies_confidence) = if c3 >= 0.5 {
            (3, c3)
        } else if c2 >= 0.5 {
            (2, c2)
        } else {
            (1, 1.0 - c2)
        };
        // Which faces lie on the object's own faces decides the slab's form (a crisp
        // choice: averaging "at the back" and "at the front" would put a part in the
        // middle, where it is neither); the spans and centres are regressed within it.
        let at_front = r[3] >= 0.5;
        let at_back = r[4] >= 0.5;
        let exp_span = |x: f64| x.clamp(-6.0, 0.0).exp();
        let (mut front, mut back) = match (at_front, at_back) {
            (true, true) => (1.0, 0.0),
            (true, false) => (1.0, 1.0 - exp_span(r[5]).min(1.0 - FACE)),
            (false, true) => (exp_span(r[6]).min(1.0 - FACE), 0.0),
            (false, false) => {
                let c = r[7].clamp(0.0, 1.0);
                let sp = exp_span(r[8]);
                (c + sp / 2.0, c - sp / 2.0)
            }
        };
        // Unsure of the form (either face's probability near one half): the rules
        // guide's slab for this part, as a fraction of the object depth.
        let unsure = (r[3] - 0.5).abs().min((r[4] - 0.5).abs()) <= unsure_margin;
        let rules_slab = pr.parts.get(i).and_then(|q| {
            let (c, sp) = (q[0], q[1]);
            (c.is_finite() && sp.is_finite() && sp > 0.0).then_some((c + sp / 2.0, c - sp / 2.0))
        });
        let mut hosted = true;
        if unsure {
            if let Some((fr, bk)) = rules_slab {
                (front, back) = (fr, bk);
                hosted = false;
            }
        }
        if let Some((h, share)) = f.hosts[i] {
            // A detail drawn on a part sits on that part's front face.
            if hosted && share >= features::INSIDE && parts[h].shading < 0.5 && !at_back {
                let span = front - back;
                front = fronts[h] + r[10].clamp(0.0, ABOVE);
                back = front - span;
            }
        }
        // NaN-safe: a model cannot make this panic.
        if !(front.is_finite() && back.is_finite() && front > back) {
            (front, back) = (1.0, 0.0);
        }
        let span = front - back;
        let ratio = r[9].clamp(-4.0, 0.0).exp();
        fronts.push(front);
        parts.push(PartPrediction {
            shading,
            copies,
            copies_confidence,
            front: (front - 0.5) * depth,
            back: (back - 0.5) * depth,
            thickness: if copies > 1 {
                ratio * span * depth
            } else {
                span * depth
            },
            round: round.as_ref().map(|r| r[i]),
        });
    }
    Prediction {
        view: view.unwrap_or(chosen.view()),
        view_given: view.is_some(),
        predicted_view: predicted.view(),
        view_confidence: probs[best],
        view_probabilities: probs,
        depth,
        parts,
    }
}

/// Every instance's slab `(z, d)` in the order of [`Structure::instances`]: a part of
/// one copy spans its predicted front to back; `K` copies of thickness
/// `min(thickness, span / K)` are spread evenly from the front face to the back face,
/// copy 0 at the front; then the user's locks and groups bind them as they bind the rules
/// guide.
pub fn slabs(prediction: &Prediction, structure: &Structure) -> Vec<(f64, f64)> {
    let slabs: Vec<(f64, f64)> = structure
        .instances
        .iter()
        .map(|inst| {
            let p = &prediction.parts[inst.part];
            let k = structure.parts[inst.part].copies.max(1);
            let span = p.front - p.back;
            if k == 1 {
                return (0.5 * (p.front + p.back), span);
            }
            let t = p.thickness.min(span / k as f64);
            let step = (span - t) / (k - 1) as f64;
            let z = p.front - t / 2.0 - inst.copy as f64 * step;
            (z, t)
        })
        .collect();
    let (mut z, mut d): (Vec<f64>, Vec<f64>) = slabs.into_iter().unzip();
    follow_the_user(structure, prediction.depth, &mut z, &mut d);
    z.into_iter().zip(d).collect()
}

/// What the user said binds the guide as it binds the rules guide (its rule 7): locks
/// are taken as given, a `same_thickness` group takes a locked member's thickness, else
/// its thinnest member's (a copy's limit binds the group), and a `same_depth` group
/// takes a locked member's depth, else a copy's (the copies' spread is the surest
/// position the model gives), else the group's mean. Without this the guide would hold
/// the members apart and the solver would cover both places with one thick slab (a
/// chair's posts grouped with its back legs and back panel).
fn follow_the_user(structure: &Structure, depth: f64, z: &mut [f64], d: &mut [f64]) {
    let inst = &structure.instances;
    for (i, it) in inst.iter().enumerate() {
        if let Some(t) = it.thickness {
            d[i] = t;
        }
        if let Some(c) = it.depth {
            z[i] = c;
        }
    }
    crate::rules::bind_same_thickness(structure, d);
    for g in &structure.same_depth {
        if g.members.is_empty() {
            continue;
        }
        let target = g
            .members
            .iter()
            .find_map(|&m| inst[m].depth)
            .or_else(|| {
                g.members
                    .iter()
                    .find(|&&m| structure.parts[inst[m].part].copies > 1)
                    .map(|&m| z[m])
            })
            .unwrap_or_else(|| {
                g.members.iter().map(|&m| z[m]).sum::<f64>() / g.members.len() as f64
            });
        for &m in &g.members {
            z[m] = target;
        }
    }
    // A slab moved out of the object gets thinner (never below a tenth of itself; a
    // locked thickness stays).
    let half = depth / 2.0;
    for (i, it) in inst.iter().enumerate() {
        let room = 2.0 * (half - z[i].abs());
        if it.thickness.is_none() && room < d[i] {
            d[i] = room.max(0.1 * d[i]);
        }
    }
}

/// The learned guide's samples: every geometry instance's slab surface (front cap, back
/// cap and walls), `total` samples spread by surface area (as the rules guide does).
pub fn samples(
    clipart: &Clipart,
    structure: &Structure,
    prediction: &Prediction,
    total: usize,
    seed: u64,
) -> Result<Vec<GuideSample>, Error> {
    if prediction.parts.len() != clipart.parts.len() {
        return Err(Error::InvalidOption {
            name: "prediction",
            reason: format!(
                "made for {} parts, the clipart has {}",
                prediction.parts.len(),
                clipart.parts.len()
            ),
        });
    }
    let slabs = slabs(prediction, structure);
    let geometry: Vec<bool> = structure
        .instances
        .iter()
        .map(|i| structure.parts[i.part].role == Role::Geometry)
        .collect();
    let mut rng = Rng::new(seed);
    Ok(crate::rules::slab_surface_samples(
        clipart, structure, &slabs, &geometry, total, &mut rng,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_builtin_weights_load() {
        let m = Model::builtin();
        assert_eq!(m.format, FORMAT);
        // The per-part heads come first, `above` (averaged apart) the last of them.
        assert_eq!(HEADS[PART_HEADS - 1], "above");
        for h in HEADS {
            assert!(!m.heads[*h].trees.is_empty(), "{h}");
        }
    }
}
