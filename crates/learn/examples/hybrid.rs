//! Which guide for which case: for every case of a benchmark folder, the learned guide,
//! the rules guide, and mixes — the rules guide on the learned guide's structure
//! (suggestions applied), and the learned slabs where the model is sure of the form,
//! the rules slabs elsewhere. `hybrid -- DIR MODEL.json`
use clipflip_clipart::{Clipart, ParseOptions};
use clipflip_eval::{score, Assembly, ScoreOptions};
use clipflip_guide::learned::Model;
use clipflip_guide::{rules, GuideOptions, GuideSample};
use clipflip_pipeline::{BuildOptions, GuideInput, Project};
use std::sync::Arc;

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let dir = std::path::Path::new(&a[1]);
    let model = Arc::new(Model::from_json(&std::fs::read_to_string(&a[2]).unwrap()).unwrap());
    let index: Vec<serde_json::Value> =
        serde_json::from_str(&std::fs::read_to_string(dir.join("index.json")).unwrap()).unwrap();
    let mut opts = BuildOptions::default();
    opts.learned.model = Some(model);
    let mut sums = [0.0f64; 6];
    let mut n = 0.0;
    for c in index {
        let name = c["name"].as_str().unwrap();
        let d = dir.join(name);
        let svg = std::fs::read(d.join("clipart.svg")).unwrap();
        let ann = std::fs::read_to_string(d.join("annotations.json")).unwrap();
        let truth = Assembly::from_obj(&std::fs::read(d.join("truth.obj")).unwrap()).unwrap();
        let sc = |p: &Project| {
            let recon =
                Assembly::from_obj(clipflip_model::to_obj(p.model(), "m.mtl").as_bytes()).unwrap();
            let s = score(&truth, &recon, p.structure().view, &ScoreOptions::default()).unwrap();
            (s.novel_mean, s.volume)
        };
        let learned = Project::open(&svg, Some(&ann), GuideInput::Learned, &opts).unwrap();
        let rules_p = Project::open(&svg, Some(&ann), GuideInput::Rules, &opts).unwrap();
        // Rules samples on the learned structure.
        let clip = Clipart::from_svg(&svg, &ParseOptions::default()).unwrap();
        let st = learned.structure();
        let rs = rules::samples(&clip, st, &rules::RulesOptions::default(), 0).unwrap();
        let g = clipflip_guide::mask(
            rs.clone(),
            &clipflip_guide::Silhouette::new(&clip, st),
            Some(0.01),
        )
        .unwrap();
        let mut merged_ann: clipflip_structure::Annotations =
            clipflip_structure::Annotations::from_json(&ann).unwrap();
        merged_ann = clipflip_guide::learned::apply(
            &merged_ann,
            learned
                .suggestions()
                .iter()
                .filter(|s| s.applied)
                .cloned()
                .collect::<Vec<_>>()
                .as_slice(),
        );
        let hyb = Project::open(
            &svg,
            Some(&merged_ann.to_json()),
            GuideInput::Samples(g),
            &opts,
        )
        .unwrap();
        // Half rules samples, half learned samples.
        let mut both: Vec<GuideSample> = rs;
        both.extend(learned.guide().samples.iter().cloned());
        let g2 = clipflip_guide::mask(
            both,
            &clipflip_guide::Silhouette::new(&clip, st),
            Some(0.01),
        )
        .unwrap();
        let mix = Project::open(
            &svg,
            Some(&merged_ann.to_json()),
            GuideInput::Samples(g2),
            &opts,
        )
        .unwrap();
        let (l, r, h, m) = (sc(&learned), sc(&rules_p), sc(&hyb), sc(&mix));
        println!("{name:<22} learned {:.3}/{:.3}  rules {:.3}/{:.3}  rules+sugg {:.3}/{:.3}  mix {:.3}/{:.3}", l.0, l.1, r.0, r.1, h.0, h.1, m.0, m.1);
        for (k, v) in [l.0, r.0, h.0, m.0, l.1, h.1].iter().enumerate() {
            sums[k] += v;
        }
        n += 1.0;
        let _ = GuideOptions::default();
    }
    println!(
        "mean novel: learned {:.3} rules {:.3} rules+sugg {:.3} mix {:.3}",
        sums[0] / n,
        sums[1] / n,
        sums[2] / n,
        sums[3] / n
    );
}
