//! The learned guide's ceiling: every case of a benchmark folder built from the true
//! slabs put through the learned guide's sampling and the solver, scored as `clipflip
//! eval` does. `cargo run -p clipflip-learn --release --example oracle -- DIR [MODEL]`
//! (with MODEL, the model's prediction is used for whatever the truth lacks).
use clipflip_clipart::{Clipart, ParseOptions};
use clipflip_eval::{score, Assembly, ScoreOptions};
use clipflip_geom::Frame;
use clipflip_guide::learned::{self, PartPrediction, Prediction};
use clipflip_guide::{GuideOptions, GuideSource};
use clipflip_pipeline::{BuildOptions, GuideInput, Project};
use clipflip_structure::{Annotations, Structure};

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let dir = std::path::Path::new(&a[1]);
    let index: Vec<serde_json::Value> =
        serde_json::from_str(&std::fs::read_to_string(dir.join("index.json")).unwrap()).unwrap();
    let (mut nv, mut vo, mut n) = (0.0, 0.0, 0);
    for c in index {
        let name = c["name"].as_str().unwrap();
        let d = dir.join(name);
        let svg = std::fs::read(d.join("clipart.svg")).unwrap();
        let clip = Clipart::from_svg(&svg, &ParseOptions::default()).unwrap();
        let ann_text = std::fs::read_to_string(d.join("annotations.json")).unwrap();
        let ann = Annotations::from_json(&ann_text).unwrap();
        let structure = Structure::resolve(&ann, &clip).unwrap();
        let frame = Frame::new(structure.view, 0.0);
        let truth = Assembly::from_obj(&std::fs::read(d.join("truth.obj")).unwrap()).unwrap();
        let ext = truth.view_depth_ranges(&frame);
        let (lo, hi) = ext.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |a, e| {
            (a.0.min(e.1), a.1.max(e.2))
        });
        let mid = 0.5 * (lo + hi);
        let model_pred = a.get(2).map(|m| {
            let model = learned::Model::from_json(&std::fs::read_to_string(m).unwrap()).unwrap();
            let f = learned::features(&clip);
            learned::predict(&model, &clip, &f, Some(structure.view))
        });
        let parts: Vec<PartPrediction> = clip
            .parts
            .iter()
            .map(|p| {
                let id = p.id.as_str();
                let mine: Vec<&(String, f64, f64)> = ext
                    .iter()
                    .filter(|e| e.0 == id || e.0.starts_with(&format!("{id}@")))
                    .collect();
                let f = mine.iter().map(|e| e.2).fold(f64::NEG_INFINITY, f64::max);
                let b = mine.iter().map(|e| e.1).fold(f64::INFINITY, f64::min);
                let t = mine.first().map_or(1.0, |e| e.2 - e.1);
                PartPrediction {
                    shading: 0.0,
                    copies: mine.len().max(1),
                    copies_confidence: 1.0,
                    front: if f.is_finite() { f } else { 0.5 },
                    back: if b.is_finite() { b } else { -0.5 },
                    thickness: t,
                    round: None,
                }
            })
            .collect();
        // With a model: its slabs, rescaled to the true depth (what is left when the
        // object depth is right).
        let parts: Vec<PartPrediction> = match &model_pred {
            None => parts,
            Some(mp) => mp
                .parts
                .iter()
                .map(|q| {
                    let k = (hi - lo) / mp.depth;
                    PartPrediction {
                        front: mid + q.front * k,
                        back: mid + q.back * k,
                        thickness: q.thickness * k,
                        ..q.clone()
                    }
                })
                .collect(),
        };
        let pred = Prediction {
            view: structure.view,
            view_given: true,
            predicted_view: structure.view,
            view_confidence: 1.0,
            view_probabilities: [1.0, 0.0, 0.0],
            depth: 1.0,
            parts,
        };
        let guide = clipflip_guide::guide(
            &GuideSource::Learned {
                prediction: &pred,
                samples: 6000,
            },
            &clip,
            &structure,
            &GuideOptions::default(),
        )
        .unwrap();
        let project = Project::open(
            &svg,
            Some(&ann_text),
            GuideInput::Samples(guide),
            &BuildOptions::default(),
        )
        .unwrap();
        let obj = clipflip_model::to_obj(project.model(), "model.mtl");
        let recon = Assembly::from_obj(obj.as_bytes()).unwrap();
        let s = score(&truth, &recon, structure.view, &ScoreOptions::default()).unwrap();
        println!(
            "{name:<24} novel {:.3} volume {:.3}",
            s.novel_mean, s.volume
        );
        nv += s.novel_mean;
        vo += s.volume;
        n += 1;
        let _ = learned::HEADS;
    }
    println!(
        "mean ({n}) novel {:.3} volume {:.3}",
        nv / n as f64,
        vo / n as f64
    );
}
