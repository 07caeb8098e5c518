//! The learned guide in the pipeline: the default, its suggestions in layout.json, and
//! the promises that explicit annotations win and that a suggestion never fails a build.

#[path = "../../render/tests/common/mod.rs"]
mod common;

use std::sync::Arc;

use clipflip_guide::learned::{Ensemble, Link, Model, SuggestionValue, Tree};
use clipflip_pipeline::{BuildOptions, GuideInput, Project};
use clipflip_structure::Role;

fn chair() -> Vec<u8> {
    std::fs::read(common::root().join("fixtures/corpus/twemoji/1fa91.svg")).unwrap()
}

/// The built-in model, but sure that every part is shading (`role`) or a pair of copies
/// (`copies`), so that its suggestions are many and some conflict.
fn eager(role: bool, copies: bool) -> BuildOptions {
    let mut m = Model::builtin().clone();
    let cols = m.heads["role"].features;
    let constant = |base: f64| Ensemble {
        features: cols,
        link: Link::Logistic,
        base,
        trees: vec![{
            let mut t = Tree::default();
            t.push_leaf(0.0);
            t
        }],
    };
    if role {
        m.heads.insert("role".into(), constant(6.0));
    }
    if copies {
        m.heads.insert("role".into(), constant(-6.0));
        m.heads.insert("copies2".into(), constant(6.0));
        m.heads.insert("copies3".into(), constant(-6.0));
    }
    let mut o = BuildOptions::default();
    o.learned.model = Some(Arc::new(m));
    o
}

#[test]
fn the_learned_guide_is_the_default_and_layout_json_says_what_it_suggested() {
    let p = Project::open(
        &chair(),
        None,
        GuideInput::default(),
        &BuildOptions::default(),
    )
    .unwrap();
    assert_eq!(p.guide_source(), "learned");
    let pred = p.prediction().expect("the learned guide predicts");
    assert_eq!(pred.parts.len(), p.clipart().parts.len());
    let doc: serde_json::Value = serde_json::from_str(&p.layout_json()).unwrap();
    assert_eq!(doc["guide"]["source"], "learned");
    assert!(doc["guide"]["object_depth"].as_f64().unwrap() > 0.0);
    assert_eq!(doc["guide"]["view"]["given"], false);
    let sugg = doc["guide"]["suggestions"].as_array().unwrap();
    assert!(sugg
        .iter()
        .any(|s| s["key"] == "view" && s["source"] == "learned"));
    for s in sugg {
        let c = s["confidence"].as_f64().unwrap();
        assert!((0.0..=1.0).contains(&c), "{s}");
        assert!(s["applied"].is_boolean(), "{s}");
    }
    // layout.json still reads back as a layout.
    assert!(clipflip_pipeline::Layout::from_json(&p.layout_json()).is_ok());
    // The rules guide makes no suggestions.
    let r = Project::open(&chair(), None, GuideInput::Rules, &BuildOptions::default()).unwrap();
    assert_eq!(r.guide_source(), "rules");
    assert!(r.suggestions().is_empty());
}

#[test]
fn explicit_annotations_win_over_suggestions() {
    let opts = eager(true, false);
    let first = {
        let p = Project::open(&chair(), None, GuideInput::Learned, &opts).unwrap();
        // Every part but the largest is suggested shading.
        let shading = p
            .structure()
            .parts
            .iter()
            .filter(|q| q.role == Role::Shading)
            .count();
        assert_eq!(shading, p.clipart().parts.len() - 1);
        p.clipart().parts[0].id.to_string()
    };
    let ann = format!(
        r#"{{"version": 1, "view": "back", "parts": {{"{first}": {{"role": "geometry"}}}}}}"#
    );
    let p = Project::open(&chair(), Some(&ann), GuideInput::Learned, &opts).unwrap();
    assert_eq!(p.structure().parts[0].role, Role::Geometry);
    assert_eq!(p.structure().view, clipflip_geom::View::Back);
    assert!(!p
        .suggestions()
        .iter()
        .any(|s| matches!(s.value, SuggestionValue::View(_))
            || s.part.as_deref() == Some(first.as_str())));
    // Suggestions off: the user's structure alone.
    let mut off = opts.clone();
    off.learned.suggestions = false;
    let p = Project::open(&chair(), None, GuideInput::Learned, &off).unwrap();
    assert!(p.suggestions().is_empty());
    assert!(p.structure().parts.iter().all(|q| q.role == Role::Geometry));
}

#[test]
fn a_suggestion_never_makes_a_build_fail() {
    // The park bench's annotations put both frames in one same-depth group by their bare
    // ids: copies of them cannot all share one depth, so copies suggestions make the
    // solve infeasible. The build must still succeed, without them.
    let dir = common::root().join("fixtures/benchmark/park_bench_front");
    let svg = std::fs::read(dir.join("clipart.svg")).unwrap();
    let ann = std::fs::read_to_string(dir.join("annotations.json")).unwrap();
    let opts = eager(false, true);
    let mut p = Project::open(&svg, Some(&ann), GuideInput::Learned, &opts).unwrap();
    let copies: Vec<_> = p
        .suggestions()
        .iter()
        .filter(|s| matches!(s.value, SuggestionValue::Copies(_)))
        .collect();
    assert!(!copies.is_empty());
    assert!(copies.iter().all(|s| !s.applied), "{copies:?}");
    assert!(p.structure().parts.iter().all(|q| q.copies == 1));
    // The same through a re-annotation.
    p.annotate(Some(&ann)).unwrap();
    assert!(p.structure().parts.iter().all(|q| q.copies == 1));
    // The user's own contradiction is still an error, in the user's words.
    let bad = r#"{"version": 1, "parts": {"frame_l": {"thickness": -1}}}"#;
    let e = p.annotate(Some(bad)).unwrap_err().to_string();
    assert!(e.contains("frame_l"), "{e}");
}

#[test]
fn on_the_public_benchmark_the_learned_guide_beats_every_flat_extrusion() {
    let text =
        std::fs::read_to_string(common::root().join("fixtures/benchmark/index.json")).unwrap();
    let index: serde_json::Value = serde_json::from_str(&text).unwrap();
    let (mut learned, mut n) = (0.0, 0.0);
    for e in index.as_array().unwrap() {
        let name = e["name"].as_str().unwrap();
        let dir = common::root().join("fixtures/benchmark").join(name);
        let svg = std::fs::read(dir.join("clipart.svg")).unwrap();
        let ann = std::fs::read_to_string(dir.join("annotations.json")).unwrap();
        let p = Project::open(
            &svg,
            Some(&ann),
            GuideInput::Learned,
            &BuildOptions::default(),
        )
        .unwrap();
        let truth =
            clipflip_eval::Assembly::from_obj(&std::fs::read(dir.join("truth.obj")).unwrap())
                .unwrap();
        let recon = clipflip_eval::Assembly::from_obj(
            clipflip_model::to_obj(p.model(), "m.mtl").as_bytes(),
        )
        .unwrap();
        let s = clipflip_eval::score(
            &truth,
            &recon,
            p.structure().view,
            &clipflip_eval::ScoreOptions::default(),
        )
        .unwrap();
        learned += s.novel_mean;
        n += 1.0;
    }
    // The best flat baseline of the four cases (30 % depth) scores 0.576.
    assert!(learned / n > 0.6, "learned novel mean {}", learned / n);
}
