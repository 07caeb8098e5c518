//! The pipeline on the public benchmark, scored with the benchmark's own rules
//! (`clipflip_eval::score`): the model of the true layout reproduces the truth, and the
//! exact guide in the world frame gets close to it.

#[path = "../../render/tests/common/mod.rs"]
mod common;

use clipflip_pipeline::{BuildOptions, GuideFrame, GuideInput, Profiles, Project};

/// The benchmark's truths are extrusions (boxes and prisms): the solver and the guides are
/// scored with flat parts, as the truth was built. What the suggested profiles do to these
/// scores is measured in BENCHMARKS.md ("Profiles").
fn flat() -> BuildOptions {
    BuildOptions {
        profiles: Profiles::Flat,
        ..BuildOptions::default()
    }
}

fn score(name: &str, project: &Project, view: &str) -> clipflip_eval::Scores {
    let dir = common::root().join("fixtures/benchmark").join(name);
    let truth =
        clipflip_eval::Assembly::from_obj(&std::fs::read(dir.join("truth.obj")).unwrap()).unwrap();
    let obj = clipflip_model::to_obj(project.model(), "model.mtl");
    let recon = clipflip_eval::Assembly::from_obj(obj.as_bytes()).unwrap();
    clipflip_eval::score(
        &truth,
        &recon,
        view.parse().unwrap(),
        &clipflip_eval::ScoreOptions::default(),
    )
    .unwrap()
}

fn views() -> Vec<(String, String)> {
    let text =
        std::fs::read_to_string(common::root().join("fixtures/benchmark/index.json")).unwrap();
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    v.as_array()
        .unwrap()
        .iter()
        .map(|e| {
            (
                e["name"].as_str().unwrap().to_string(),
                e["view"].as_str().unwrap().to_string(),
            )
        })
        .collect()
}

#[test]
fn the_model_of_the_true_layout_is_the_truth() {
    for (name, view) in views() {
        let dir = common::root().join("fixtures/benchmark").join(&name);
        let case = common::load_case(&name);
        let truth = std::fs::read_to_string(dir.join("truth.obj")).unwrap();
        let layout = common::truth_layout(&case.clipart, &case.structure, &truth);
        let ann = std::fs::read_to_string(dir.join("annotations.json")).unwrap();
        let p = Project::with_layout(&case.svg, Some(&ann), layout, &flat()).unwrap();
        let s = score(&name, &p, &view);
        println!(
            "{name} (true layout): novel {:.4}, volume {:.4}",
            s.novel_mean, s.volume
        );
        assert!(s.novel_mean >= 0.995 && s.volume >= 0.99, "{name}: {s:?}");
    }
}

#[test]
fn the_exact_guide_in_the_world_frame_scores_on_the_benchmark() {
    let mut report = Vec::new();
    for (name, view) in views() {
        let dir = common::root().join("fixtures/benchmark").join(&name);
        let svg = std::fs::read(dir.join("clipart.svg")).unwrap();
        let ann = std::fs::read_to_string(dir.join("annotations.json")).unwrap();
        let guide = GuideInput::File {
            name: "guide_exact.obj".into(),
            bytes: std::fs::read(dir.join("guide_exact.obj")).unwrap(),
            frame: GuideFrame::World,
        };
        let p = Project::open(&svg, Some(&ann), guide.clone(), &flat()).unwrap();
        let s = score(&name, &p, &view);
        println!(
            "{name} (exact guide): novel {:.4}, volume {:.4}",
            s.novel_mean, s.volume
        );
        // With the suggested profiles (rounder than these box-built truths), the same
        // layout: the input view unchanged, the solids inside their slabs.
        let suggested = BuildOptions {
            profiles: Profiles::Suggested,
            ..BuildOptions::default()
        };
        let q = Project::open(&svg, Some(&ann), guide, &suggested).unwrap();
        assert_eq!(
            q.layout(),
            p.layout(),
            "{name}: profiles changed the layout"
        );
        let r = score(&name, &q, &view);
        println!(
            "{name} (exact guide, suggested profiles): input {:.4}, novel {:.4}, volume {:.4}",
            r.input_view.iou, r.novel_mean, r.volume
        );
        assert!(r.input_view.iou >= 0.99, "{name}: {r:?}");
        assert!(
            r.volume >= 0.75 && r.volume <= s.volume + 1e-9,
            "{name}: {r:?}"
        );
        report.push((name, s));
    }
    for (name, s) in &report {
        assert!(s.volume >= 0.97, "{name}: volume IoU {:.4}", s.volume);
        assert!(
            s.novel_mean >= 0.98,
            "{name}: novel-view IoU {:.4}",
            s.novel_mean
        );
    }
}

#[test]
fn re_annotating_reuses_the_guide_and_moves_the_part() {
    let dir = common::root().join("fixtures/benchmark/park_bench_front");
    let svg = std::fs::read(dir.join("clipart.svg")).unwrap();
    let guide = GuideInput::File {
        name: "guide_exact.obj".into(),
        bytes: std::fs::read(dir.join("guide_exact.obj")).unwrap(),
        frame: GuideFrame::World,
    };
    let mut p = Project::open(&svg, None, guide, &BuildOptions::default()).unwrap();
    let id = p.structure().instances[0].id.clone();
    let samples = p.guide().samples.clone();
    p.annotate(Some(&format!(
        r#"{{"version": 1, "parts": {{"{id}": {{"depth": 7.5, "thickness": 2}}}}}}"#
    )))
    .unwrap();
    assert_eq!(p.guide().samples, samples, "the guide is reused");
    let l = p.layout().instance(&id).unwrap();
    assert!(
        (l.z - 7.5).abs() < 1e-6 && (l.d - 2.0).abs() < 1e-6,
        "{l:?}"
    );
    let m = p.model().instance(&id).unwrap();
    assert!((m.front - 8.5).abs() < 1e-6);
    // A bad annotation leaves the project as it was.
    let before = p.layout().clone();
    assert!(p
        .annotate(Some(r#"{"version": 1, "parts": {"nope": {}}}"#))
        .is_err());
    assert_eq!(p.layout(), &before);
    // Outputs hold every file build writes.
    let names: Vec<String> = p.outputs().unwrap().into_iter().map(|o| o.name).collect();
    for n in [
        "model.glb",
        "model.obj",
        "model.mtl",
        "model.ply",
        "layout.json",
    ] {
        assert!(names.contains(&n.to_string()), "{names:?}");
    }
    assert!(names.contains(&"scaffold-front.svg".to_string()));
    assert!(names.contains(&"scaffold-upper45.png".to_string()));
}

/// A point-cloud guide file is denoised before the solve (an exact mesh is not): the
/// public noisy guides score well above what the raw cloud gives, and
/// `denoise: Some(passes: 0)` keeps the raw cloud.
#[test]
fn point_cloud_guides_are_denoised() {
    let mut mean = [0.0; 2];
    let cases = views();
    for (name, view) in &cases {
        let dir = common::root().join("fixtures/benchmark").join(name);
        let svg = std::fs::read(dir.join("clipart.svg")).unwrap();
        let ann = std::fs::read_to_string(dir.join("annotations.json")).unwrap();
        let guide = GuideInput::File {
            name: "guide_noisy.ply".into(),
            bytes: std::fs::read(dir.join("guide_noisy.ply")).unwrap(),
            frame: GuideFrame::World,
        };
        let mut raw = flat();
        raw.solve.denoise = Some(clipflip_extrude::denoise::DenoiseOptions {
            passes: 0,
            ..Default::default()
        });
        for (k, o) in [flat(), raw].iter().enumerate() {
            let p = Project::open(&svg, Some(&ann), guide.clone(), o).unwrap();
            let s = score(name, &p, view);
            println!(
                "{name} (noisy guide, {}): novel {:.4}, volume {:.4}",
                ["denoised", "raw"][k],
                s.novel_mean,
                s.volume
            );
            mean[k] += s.volume / cases.len() as f64;
        }
    }
    println!(
        "mean volume IoU: denoised {:.4}, raw {:.4}",
        mean[0], mean[1]
    );
    assert!(mean[0] >= 0.88, "denoised {:.4}", mean[0]);
    assert!(mean[0] >= mean[1] + 0.2, "{mean:?}");
}
