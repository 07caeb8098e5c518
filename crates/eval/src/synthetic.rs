//! Benchmark cases from the clipart generator (`clipflip-synth`): one drawing per
//! object, in the format of the public cases, so that `clipflip eval` can score the
//! guides on categories a model was or was not trained on.
//!
//! Each case is one object of a category, drawn from one of its cameras (an axis view or
//! a three-quarter view, chosen from the object's seed) in a random style. Its files:
//! `clipart.svg`; `annotations.json` holding only the view, as a user who says nothing
//! else would give; `truth.obj`, the whole object (hidden parts too) in the world frame
//! of the drawing's view, one `o` per part named by its element (`id@k` for copies).
//! Objects are taken from index 2⁴⁰ up by default, far past any training set.

use clipflip_geom::Rng;
use clipflip_synth::{categories, dataset_drawings, mesh, object_seed, Category, DatasetOptions};

/// One generated case.
#[derive(Clone, Debug, PartialEq)]
pub struct SyntheticCase {
    /// `<category>_<index>_<view>` (`_tq` for a three-quarter view).
    pub name: String,
    pub category: String,
    pub group: String,
    pub view: String,
    pub clipart_svg: String,
    pub annotations_json: String,
    pub truth_obj: String,
    pub instances: usize,
    /// The truth's objects (OBJ names) whose part is round across the view axis (a
    /// cylinder seen from the side, a ball): the profile truth.
    pub round: Vec<String>,
}

/// What to generate.
#[derive(Clone, Debug, PartialEq)]
pub struct SyntheticOptions {
    pub seed: u64,
    /// Objects per category, indices `first..first + objects`.
    pub first: u64,
    pub objects: u64,
    /// Category groups to draw from; empty: every group.
    pub groups: Vec<String>,
}

impl Default for SyntheticOptions {
    fn default() -> SyntheticOptions {
        SyntheticOptions {
            seed: 1,
            first: 1 << 40,
            objects: 4,
            groups: Vec::new(),
        }
    }
}

/// The cases, category by category, object by object.
pub fn synthetic_cases(opts: &SyntheticOptions) -> Vec<SyntheticCase> {
    let keep = |c: &Category| opts.groups.is_empty() || opts.groups.iter().any(|g| g == c.group);
    let synth = DatasetOptions {
        seed: opts.seed,
        ..DatasetOptions::default()
    };
    let mut out = Vec::new();
    for cat in categories().into_iter().filter(keep) {
        for i in opts.first..opts.first + opts.objects {
            let drawings = dataset_drawings(&cat, i, &synth);
            if drawings.is_empty() {
                continue;
            }
            let seed = object_seed(opts.seed, cat.name, i);
            let pick = Rng::new(seed ^ 0xca5e).below(drawings.len());
            let d = &drawings[pick];
            let object = cat.object(seed);
            let cam = &d.truth.camera;
            let camera = if cam.turn == 0.0 && cam.raise == 0.0 {
                clipflip_synth::Camera::axis(cam.view)
            } else {
                clipflip_synth::Camera::turned(cam.view, cam.turn, cam.raise)
            };
            let truth_obj = mesh::obj(&object, &camera, &d.framing, &d.part_elements);
            let view = cam.view.name().to_string();
            let tq = if camera.is_axis() { "" } else { "_tq" };
            out.push(SyntheticCase {
                name: format!("{}_{}_{}{}", cat.name, i - opts.first, view, tq),
                category: cat.name.to_string(),
                group: cat.group.to_string(),
                view: view.clone(),
                clipart_svg: d.svg.clone(),
                annotations_json: format!("{{\n  \"version\": 1,\n  \"view\": \"{view}\"\n}}\n"),
                instances: object.parts.len(),
                round: d
                    .truth
                    .elements
                    .iter()
                    .filter(|e| e.round)
                    .flat_map(|e| {
                        let id = e.id.clone().unwrap_or_else(|| format!("path{}", e.index));
                        let n = e.instances.len();
                        (0..n).map(move |k| {
                            if n > 1 {
                                format!("{id}@{k}")
                            } else {
                                id.clone()
                            }
                        })
                    })
                    .collect(),
                truth_obj,
            });
        }
    }
    out
}

/// The `index.json` of a folder of synthetic cases.
pub fn synthetic_index_json(cases: &[SyntheticCase]) -> String {
    let entries: Vec<serde_json::Value> = cases
        .iter()
        .map(|c| {
            serde_json::json!({
                "name": c.name,
                "view": c.view,
                "instances": c.instances,
                "category": c.category,
                "group": c.group,
            })
        })
        .collect();
    serde_json::to_string_pretty(&entries).expect("plain JSON")
}
