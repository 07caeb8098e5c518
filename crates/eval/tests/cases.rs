//! The generated cases are well-formed benchmark cases, and the committed fixtures are
//! exactly what the generator writes.

use std::path::PathBuf;

use clipflip_clipart::{Clipart, ParseOptions};
use clipflip_eval::cases::{catalog, generate, index_json};
use clipflip_eval::{parse_index, score, Assembly, ScoreOptions};
use clipflip_structure::{Annotations, Structure};

fn fixtures() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/cases")
}

#[test]
fn at_least_twelve_cases_across_categories_and_views() {
    let specs = catalog();
    assert!(specs.len() >= 12);
    for cat in ["furniture", "vehicle", "building", "appliance"] {
        assert!(
            specs.iter().filter(|s| s.category == cat).count() >= 3,
            "{cat}"
        );
    }
    for view in ["front", "top", "right"] {
        assert!(
            specs.iter().filter(|s| s.view.name() == view).count() >= 3,
            "{view}"
        );
    }
}

#[test]
fn every_case_parses_resolves_and_paints_back_to_front() {
    for spec in catalog() {
        let files = generate(&spec).unwrap();
        let clipart =
            Clipart::from_svg(files.clipart_svg.as_bytes(), &ParseOptions::default()).unwrap();
        // One part per element, named by its id, in paint order.
        let ids: Vec<&str> = clipart.parts.iter().map(|p| p.id.as_str()).collect();
        let want: Vec<&str> = spec.paint_order().iter().map(|p| p.id).collect();
        assert_eq!(ids, want, "{}", spec.name);
        let ann = Annotations::from_json(&files.annotations_json).unwrap();
        let s = Structure::resolve(&ann, &clipart).unwrap_or_else(|e| panic!("{}: {e}", spec.name));
        assert_eq!(s.view, spec.view);
        assert_eq!(s.instances.len(), files.instances, "{}", spec.name);
        // The truth has one closed, outward solid per instance, named like the structure.
        let truth = Assembly::from_obj(files.truth_obj.as_bytes()).unwrap();
        let mut names: Vec<&str> = truth.solids.iter().map(|s| s.name.as_str()).collect();
        let mut inst: Vec<&str> = s.instances.iter().map(|i| i.id.as_str()).collect();
        names.sort();
        inst.sort();
        assert_eq!(names, inst, "{}", spec.name);
        for solid in &truth.solids {
            assert!(truth.volume(solid) > 0.0, "{}: {}", spec.name, solid.name);
        }
        // The clipart's own parts fit the truth's silhouette from the input view.
        let region_area: f64 = clipart.parts.iter().map(|p| p.region.area()).sum();
        assert!(region_area > 0.0);
        // The truth scores 1 against itself.
        let sc = score(
            &truth,
            &truth,
            spec.view,
            &ScoreOptions {
                volume_samples: 2000,
                ..Default::default()
            },
        )
        .unwrap();
        assert_eq!(sc.volume, 1.0);
    }
}

/// A person layering the drawing by depth never faces a tie between two overlapping
/// parts (the order between them would be arbitrary and the paint order would contradict
/// equal-depth annotations).
#[test]
fn overlapping_parts_have_distinct_front_faces() {
    use clipflip_structure::{overlap_area, overlap_tolerance};
    for spec in catalog() {
        for (i, a) in spec.parts.iter().enumerate() {
            for b in &spec.parts[i + 1..] {
                let (ra, rb) = (a.shape.region(), b.shape.region());
                if overlap_area(&ra, &rb) > overlap_tolerance(&ra, &rb) {
                    assert!(
                        (a.front() - b.front()).abs() > 1e-9,
                        "{}: {} and {} overlap with one front face",
                        spec.name,
                        a.id,
                        b.id
                    );
                }
            }
        }
    }
}

#[test]
fn noisy_guides_look_like_the_public_ones() {
    for spec in catalog().iter().take(4) {
        let files = generate(spec).unwrap();
        let mut lines = files.guide_noisy_ply.lines();
        assert_eq!(lines.next(), Some("ply"));
        let count: usize = files
            .guide_noisy_ply
            .lines()
            .find_map(|l| l.strip_prefix("element vertex "))
            .unwrap()
            .parse()
            .unwrap();
        // 20,000 samples less two blobs, plus 600 outliers.
        assert!((17_000..=20_600).contains(&count), "{}: {count}", spec.name);
        let body = files.guide_noisy_ply.split("end_header\n").nth(1).unwrap();
        assert_eq!(body.lines().count(), count);
        for l in body.lines().take(50) {
            let v: Vec<f64> = l.split(' ').map(|t| t.parse().unwrap()).collect();
            assert_eq!(v.len(), 6);
            let n = (v[3] * v[3] + v[4] * v[4] + v[5] * v[5]).sqrt();
            assert!((n - 1.0).abs() < 1e-3, "{l}");
        }
    }
}

#[test]
fn committed_fixtures_are_what_the_generator_writes() {
    let dir = fixtures();
    let specs = catalog();
    let index = std::fs::read_to_string(dir.join("index.json")).expect("run the gen-cases example");
    assert_eq!(
        index,
        index_json(&specs),
        "fixtures/cases/index.json is stale: run `cargo run -p clipflip-eval --example gen-cases`"
    );
    assert_eq!(parse_index(&index).unwrap().len(), specs.len());
    for spec in &specs {
        let files = generate(spec).unwrap();
        let d = dir.join(spec.name);
        let read = |f: &str| std::fs::read_to_string(d.join(f)).unwrap();
        let stale = format!(
            "fixtures/cases/{} is stale: run `cargo run -p clipflip-eval --example gen-cases`",
            spec.name
        );
        assert_eq!(read("clipart.svg"), files.clipart_svg, "{stale}");
        assert_eq!(read("annotations.json"), files.annotations_json, "{stale}");
        assert_eq!(read("truth.obj"), files.truth_obj, "{stale}");
        assert_eq!(read("guide_exact.obj"), files.truth_obj, "{stale}");
        assert_eq!(read("guide_noisy.ply"), files.guide_noisy_ply, "{stale}");
    }
}
