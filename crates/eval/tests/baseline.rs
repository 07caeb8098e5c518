//! The scorer reproduces the benchmark README's figures for the flat baseline: on the
//! four public cases, at 10%, 20% and 30% of the drawing's size, 0.25–0.83 novel-view
//! IoU and 0.09–0.64 volume IoU.

use std::path::PathBuf;

use clipflip_clipart::{Clipart, ParseOptions};
use clipflip_eval::{
    drawing_size, flat_baseline, parse_index, score, Assembly, ScoreOptions, BASELINE_DEPTHS,
};
use clipflip_structure::{Annotations, Structure};

#[test]
fn flat_baseline_on_the_public_cases_scores_the_readme_range() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/benchmark");
    let index = parse_index(&std::fs::read_to_string(dir.join("index.json")).unwrap()).unwrap();
    assert_eq!(index.len(), 4);
    let (mut novel, mut volume) = (Vec::new(), Vec::new());
    for case in &index {
        let d = dir.join(&case.name);
        let clipart = Clipart::from_svg(
            &std::fs::read(d.join("clipart.svg")).unwrap(),
            &ParseOptions::default(),
        )
        .unwrap();
        let ann =
            Annotations::from_json(&std::fs::read_to_string(d.join("annotations.json")).unwrap())
                .unwrap();
        let structure = Structure::resolve(&ann, &clipart).unwrap();
        let truth = Assembly::from_obj(&std::fs::read(d.join("truth.obj")).unwrap()).unwrap();
        assert_eq!(truth.solids.len(), case.instances);
        for f in BASELINE_DEPTHS {
            let b =
                flat_baseline(&clipart, &structure.frame(), f * drawing_size(&clipart)).unwrap();
            let s = score(&truth, &b, structure.view, &ScoreOptions::default()).unwrap();
            // The baseline is the clipart itself seen from the input view.
            assert!(
                s.input_view.iou > 0.99,
                "{}: {}",
                case.name,
                s.input_view.iou
            );
            novel.push(s.novel_mean);
            volume.push(s.volume);
        }
    }
    let range = |v: &[f64]| {
        (
            v.iter().copied().fold(1.0, f64::min),
            v.iter().copied().fold(0.0, f64::max),
        )
    };
    let (nlo, nhi) = range(&novel);
    let (vlo, vhi) = range(&volume);
    assert!(
        (nlo - 0.25).abs() < 0.01 && (nhi - 0.83).abs() < 0.01,
        "novel {nlo}–{nhi}"
    );
    assert!(
        (vlo - 0.09).abs() < 0.01 && (vhi - 0.64).abs() < 0.01,
        "volume {vlo}–{vhi}"
    );
}
