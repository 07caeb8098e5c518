//! The training set: generated drawings read back through the clipart parser, each part
//! a row of the learned guide's features with its truth.

use clipflip_clipart::{Clipart, ParseOptions};
use clipflip_guide::learned::{features, prior, Features, Prior, ViewClass};
use clipflip_synth::{categories, dataset_drawings, Category, DatasetOptions, ElementRole};
use rayon::prelude::*;

/// What one geometry part should be predicted as.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GeometryTarget {
    /// Front and back faces of the span of its copies, as fractions of the object depth,
    /// the object's depth extent being `[0, 1]`.
    pub front: f64,
    pub back: f64,
    /// One copy's thickness, as a fraction of the object depth.
    pub thickness: f64,
    pub copies: usize,
    /// For a part drawn on a geometry host: its front minus the host's, over the depth.
    pub above: Option<f64>,
    /// Round across the view axis (a cylinder seen from the side, a ball): the profile
    /// truth.
    pub round: bool,
}

/// One drawing's rows and truth.
#[derive(Clone, Debug, PartialEq)]
pub struct Sample {
    pub category: &'static str,
    pub group: &'static str,
    /// Object index within its category.
    pub object: u64,
    pub view: ViewClass,
    /// Drawn from a three-quarter view.
    pub three_quarter: bool,
    /// Training weight: how often clipart shows this category from this view
    /// ([`clipflip_synth::view_weight`]; 1 for three-quarter views).
    pub weight: f64,
    /// The clipart's features, and the rules guide's prior for the true view.
    pub features: Features,
    pub prior: Prior,
    /// Per part, its truth.
    pub shading: Vec<bool>,
    pub geometry: Vec<Option<GeometryTarget>>,
    /// `ln(D / D₀)`: the object's depth over the rules guide's prior.
    pub depth_log: f64,
}

impl Sample {
    pub fn parts(&self) -> usize {
        self.shading.len()
    }
}

/// Which drawings a dataset holds.
#[derive(Clone, Debug, PartialEq)]
pub struct DataOptions {
    /// The generator's seed.
    pub seed: u64,
    /// Objects per category, indices `first..first + objects`.
    pub first: u64,
    pub objects: u64,
    /// Share of objects also drawn from three-quarter views.
    pub three_quarter: f64,
}

impl Default for DataOptions {
    fn default() -> DataOptions {
        DataOptions {
            seed: 1,
            first: 0,
            objects: 200,
            three_quarter: DatasetOptions::default().three_quarter,
        }
    }
}

/// The drawings of every category `keep` accepts, in a fixed order whatever the number
/// of threads (category, then object, then camera).
pub fn generate(opts: &DataOptions, keep: impl Fn(&Category) -> bool + Sync) -> Vec<Sample> {
    let cats: Vec<Category> = categories().into_iter().filter(|c| keep(c)).collect();
    let jobs: Vec<(usize, u64)> = cats
        .iter()
        .enumerate()
        .flat_map(|(ci, _)| (opts.first..opts.first + opts.objects).map(move |i| (ci, i)))
        .collect();
    let synth = DatasetOptions {
        seed: opts.seed,
        three_quarter: opts.three_quarter,
    };
    let per_job: Vec<Vec<Sample>> = jobs
        .par_iter()
        .map(|&(ci, i)| {
            let cat = &cats[ci];
            dataset_drawings(cat, i, &synth)
                .into_iter()
                .filter_map(|d| sample(cat, i, &d))
                .collect()
        })
        .collect();
    per_job.into_iter().flatten().collect()
}

/// The rows of one drawing; `None` when the parser finds nothing to learn from (which
/// the generator's tests rule out, but a dataset must not stop on it).
fn sample(cat: &Category, object: u64, d: &clipflip_synth::Drawing) -> Option<Sample> {
    let clipart = Clipart::from_svg(d.svg.as_bytes(), &ParseOptions::default()).ok()?;
    if clipart.parts.is_empty() || d.truth.depth <= 0.0 {
        return None;
    }
    let f = features(&clipart);
    let view = ViewClass::of(d.truth.camera.view);
    let pr = prior(&clipart, view, f.scale);
    let depth = d.truth.depth;
    let mut shading = Vec::with_capacity(clipart.parts.len());
    let mut geometry: Vec<Option<GeometryTarget>> = Vec::with_capacity(clipart.parts.len());
    for (i, p) in clipart.parts.iter().enumerate() {
        let t = d.truth.elements.get(p.element_index)?;
        shading.push(t.role == ElementRole::Shading);
        let g = t.span().map(|(b, fr)| {
            let front = fr / depth + 0.5;
            let above = match f.hosts[i] {
                Some((h, share)) if share >= clipflip_guide::learned::features::INSIDE => {
                    geometry[h].map(|host| front - host.front)
                }
                _ => None,
            };
            GeometryTarget {
                front,
                back: b / depth + 0.5,
                thickness: t.instances.iter().map(|s| s.d).sum::<f64>()
                    / t.instances.len() as f64
                    / depth,
                copies: t.copies(),
                above,
                round: t.round,
            }
        });
        geometry.push(g);
    }
    Some(Sample {
        category: cat.name,
        group: cat.group,
        object,
        view,
        three_quarter: d.truth.camera.turn != 0.0 || d.truth.camera.raise != 0.0,
        weight: if d.truth.camera.turn != 0.0 || d.truth.camera.raise != 0.0 {
            1.0
        } else {
            clipflip_synth::view_weight(cat.group, d.truth.camera.view)
        },
        depth_log: (depth / pr.depth).ln(),
        prior: pr,
        features: f,
        shading,
        geometry,
    })
}
