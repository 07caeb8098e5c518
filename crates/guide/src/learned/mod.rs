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
//! - `front`, `back`: its front and back faces along the view axis (the span of all its
//!   copies), as fractions of the object depth `D` with the object's depth centred on
//!   0.5; `thickness`: one copy's thickness, as a fraction of `D`;
//! - `depth`: `ln(D / S)`, the object's depth relative to the silhouette's size `S`;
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
mod suggest;

use std::collections::BTreeMap;
use std::sync::OnceLock;

use clipflip_clipart::Clipart;
use clipflip_geom::{Rng, View};
use clipflip_structure::{Role, Structure};
use serde::{Deserialize, Serialize};

pub use features::{features, Features, ViewClass};
pub use forest::{Ensemble, Link, Tree};
pub use suggest::{apply, suggest, Suggestion, SuggestionValue};

use crate::{Error, GuideSample};

/// The weights file built into the binary.
const BUILTIN_MODEL: &str = include_str!("../../model/learned.json");

/// Format tag of a weights file.
pub const FORMAT: &str = "clipflip-learned";
/// Version of the weights file format and of the feature set.
pub const FORMAT_VERSION: u32 = 1;

/// Head names, in the order the weights file lists them.
pub const HEADS: &[&str] = &[
    "role",
    "copies2",
    "copies3",
    "front",
    "back",
    "thickness",
    "depth",
    "view_front",
    "view_side",
    "view_top",
];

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
    pub heads: BTreeMap<String, Ensemble>,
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
        if m.format != FORMAT || m.version != FORMAT_VERSION {
            return Err(bad(format!(
                "format `{}` version {}, this build reads `{FORMAT}` version {FORMAT_VERSION}",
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
        for &h in HEADS {
            let e = m
                .heads
                .get(h)
                .ok_or_else(|| bad(format!("head `{h}` is missing")))?;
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
    /// One copy's thickness, user units.
    pub thickness: f64,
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
fn view_probabilities(model: &Model, f: &Features) -> [f64; 3] {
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

/// A view other than front is predicted only at this probability or above; below it the
/// clipart counts as drawn from the front, the default a user expects.
pub const VIEW_CONFIDENCE: f64 = 0.6;

/// Predicts every part of a clipart from its features, assuming the input view `view`
/// when given, else the predicted one (front unless another is at least
/// [`VIEW_CONFIDENCE`] likely).
pub fn predict(model: &Model, f: &Features, view: Option<View>) -> Prediction {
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
    let s = f.scale;
    let depth = (model
        .head("depth")
        .predict(&f.object_row(class))
        .clamp(-4.0, 2.0))
    .exp()
        * s;
    let parts = (0..f.parts.len())
        .map(|i| {
            let row = f.part_row(i, class);
            let shading = model.head("role").predict(&row);
            let c2 = model.head("copies2").predict(&row);
            let c3 = model.head("copies3").predict(&row);
            let (copies, copies_confidence) = if c3 >= 0.5 {
                (3, c3)
            } else if c2 >= 0.5 {
                (2, c2)
            } else {
                (1, 1.0 - c2)
            };
            let mut fr = model.head("front").predict(&row).clamp(0.0, 1.0);
            let mut bk = model.head("back").predict(&row).clamp(0.0, 1.0);
            let min = 0.01;
            if fr - bk < min {
                let mid = (0.5 * (fr + bk)).clamp(min / 2.0, 1.0 - min / 2.0);
                fr = mid + min / 2.0;
                bk = mid - min / 2.0;
            }
            let span = fr - bk;
            let t = model.head("thickness").predict(&row).clamp(min, span);
            PartPrediction {
                shading,
                copies,
                copies_confidence,
                front: (fr - 0.5) * depth,
                back: (bk - 0.5) * depth,
                thickness: t * depth,
            }
        })
        .collect();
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
/// copy 0 at the front.
pub fn slabs(prediction: &Prediction, structure: &Structure) -> Vec<(f64, f64)> {
    structure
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
        .collect()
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
        for h in HEADS {
            assert!(!m.heads[*h].trees.is_empty(), "{h}");
        }
    }
}
