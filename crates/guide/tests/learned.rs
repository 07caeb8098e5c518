//! The learned guide: the built-in model, its predictions on real clipart, the slabs and
//! samples it gives instances, and suggested annotations.

use std::path::PathBuf;

use clipflip_clipart::{Clipart, ParseOptions};
use clipflip_guide::learned::{
    self, apply, features, predict, slabs, suggest, Ensemble, Link, Model, SuggestionValue, Tree,
};
use clipflip_structure::{Annotations, PartAnnotation, Role, Structure};

fn corpus() -> Vec<(String, Clipart)> {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/corpus");
    let mut out = Vec::new();
    for set in ["twemoji", "openmoji"] {
        let mut files: Vec<PathBuf> = std::fs::read_dir(root.join(set))
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|e| e == "svg"))
            .collect();
        files.sort();
        for f in files {
            let c =
                Clipart::from_svg(&std::fs::read(&f).unwrap(), &ParseOptions::default()).unwrap();
            out.push((f.display().to_string(), c));
        }
    }
    out
}

#[test]
fn the_built_in_model_is_trained_on_the_generated_categories() {
    let m = Model::builtin();
    assert!(
        m.training.categories.len() >= 30,
        "{:?}",
        m.training.categories
    );
    assert!(m.training.drawings > 1000);
    for h in learned::HEADS {
        assert!(!m.heads[*h].trees.is_empty(), "head {h} has no trees");
    }
    // The file round-trips byte for byte: what `clipflip train` writes is what loads
    // (floats parsed exactly: serde_json's `float_roundtrip`).
    let again = Model::from_json(&m.to_json()).unwrap();
    assert_eq!(&again, m);
    let file = std::fs::read_to_string(
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("model/learned.json"),
    )
    .unwrap();
    assert!(m.to_json() == file, "the weights file does not round-trip");
}

#[test]
fn predictions_on_real_clipart_are_slabs_inside_the_object() {
    let m = Model::builtin();
    for (name, c) in corpus() {
        let f = features(&c);
        let p = predict(m, &c, &f, None);
        assert_eq!(p.parts.len(), c.parts.len(), "{name}");
        assert!(
            p.depth.is_finite() && p.depth > 0.0,
            "{name}: depth {}",
            p.depth
        );
        assert!(
            (p.view_probabilities.iter().sum::<f64>() - 1.0).abs() < 1e-9,
            "{name}"
        );
        for (part, q) in c.parts.iter().zip(&p.parts) {
            let id = part.id.as_str();
            assert!((0.0..=1.0).contains(&q.shading), "{name} {id}");
            assert!(q.back < q.front, "{name} {id}: {} ≥ {}", q.back, q.front);
            assert!(
                q.front.abs() <= p.depth && q.back.abs() <= p.depth,
                "{name} {id}"
            );
            assert!(
                q.thickness > 0.0 && q.thickness <= q.front - q.back + 1e-9,
                "{name} {id}"
            );
            assert!((1..=3).contains(&q.copies), "{name} {id}");
        }
        // Deterministic: the same clipart gives the same prediction.
        assert_eq!(p, predict(m, &c, &features(&c), None), "{name}");
    }
}

#[test]
fn features_do_not_depend_on_the_drawing_size() {
    let svg = std::fs::read_to_string(
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/corpus/twemoji/1fa91.svg"),
    )
    .unwrap();
    let small = Clipart::from_svg(svg.as_bytes(), &ParseOptions::default()).unwrap();
    // The same drawing five times larger.
    let big_svg = svg
        .replacen("viewBox=\"0 0 36 36\"", "viewBox=\"0 0 180 180\"", 1)
        .replacen('>', "><g transform=\"scale(5)\">", 1)
        .replace("</svg>", "</g></svg>");
    let big = Clipart::from_svg(big_svg.as_bytes(), &ParseOptions::default()).unwrap();
    let (a, b) = (features(&small), features(&big));
    assert!((b.scale / a.scale - 5.0).abs() < 1e-6);
    for (ra, rb) in a.parts.iter().zip(&b.parts) {
        for (k, (x, y)) in ra.iter().zip(rb).enumerate() {
            let name = learned::features::PART_FEATURES[k];
            // Shares of outline samples covered by other parts count points that can lie
            // on a shared edge, where the flattening's rounding (its tolerance is in user
            // units) decides: a few samples may flip, nothing more.
            let tolerance = if name == "outline_free" {
                0.1
            } else {
                1e-6 * (1.0 + x.abs())
            };
            assert!(
                (x.is_nan() && y.is_nan()) || (x - y).abs() <= tolerance,
                "{name}: {x} vs {y}"
            );
        }
    }
}

#[test]
fn copies_are_spread_front_to_back_within_the_span() {
    let c = &corpus()
        .into_iter()
        .find(|(n, _)| n.ends_with("twemoji/1fa91.svg"))
        .unwrap()
        .1;
    let m = Model::builtin();
    let p = predict(m, c, &features(c), None);
    let mut a = Annotations::default();
    a.parts.insert(
        c.parts[0].id.to_string(),
        PartAnnotation {
            copies: Some(3),
            ..PartAnnotation::default()
        },
    );
    let s = Structure::resolve(&a, c).unwrap();
    let sl = slabs(&p, &s);
    assert_eq!(sl.len(), s.instances.len());
    let mine: Vec<(f64, f64)> = s
        .instances
        .iter()
        .zip(&sl)
        .filter(|(i, _)| i.part == 0)
        .map(|(_, &z)| z)
        .collect();
    assert_eq!(mine.len(), 3);
    let q = &p.parts[0];
    for w in mine.windows(2) {
        assert!(w[0].0 > w[1].0, "copy 0 is the front-most: {mine:?}");
    }
    for (z, d) in &mine {
        assert!(
            z + d / 2.0 <= q.front + 1e-9 && z - d / 2.0 >= q.back - 1e-9,
            "{mine:?}"
        );
    }
}

/// A model whose every part is confidently shading and a pair of copies.
fn eager_model() -> Model {
    let mut m = Model::builtin().clone();
    let constant = |base: f64, features: usize| Ensemble {
        features,
        link: Link::Logistic,
        base,
        trees: vec![{
            let mut t = Tree::default();
            t.push_leaf(0.0);
            t
        }],
    };
    let cols = m.heads["role"].features;
    m.heads.insert("role".into(), constant(6.0, cols));
    m.heads.insert("copies2".into(), constant(6.0, cols));
    m.heads.insert("copies3".into(), constant(-6.0, cols));
    m
}

#[test]
fn suggestions_fill_only_what_the_annotations_leave_unset_and_keep_some_geometry() {
    let c = &corpus()
        .into_iter()
        .find(|(n, _)| n.ends_with("twemoji/1f697.svg"))
        .unwrap()
        .1;
    let m = eager_model();
    let f = features(c);
    let mut user = Annotations::default();
    let first = c.parts[0].id.to_string();
    user.parts.insert(
        first.clone(),
        PartAnnotation {
            role: Some(Role::Geometry),
            ..PartAnnotation::default()
        },
    );
    user.view = Some("right".into());
    let p = predict(&m, c, &f, Some(clipflip_geom::View::Right));
    let sugg = suggest(c, &p, &user);
    // No view suggestion (given), no role suggestion for the part the user set.
    assert!(!sugg
        .iter()
        .any(|s| matches!(s.value, SuggestionValue::View(_))));
    assert!(!sugg
        .iter()
        .any(|s| s.part.as_deref() == Some(first.as_str())
            && matches!(s.value, SuggestionValue::Role(_))));
    // The part the user kept as geometry may get copies; the others are shading.
    let merged = apply(&user, &sugg);
    assert_eq!(merged.parts[&first].role, Some(Role::Geometry));
    assert_eq!(merged.view.as_deref(), Some("right"));
    for part in &c.parts[1..] {
        assert_eq!(
            merged.parts[part.id.as_str()].role,
            Some(Role::Shading),
            "{}",
            part.id
        );
    }
    // With no annotation at all, one part (the largest) stays geometry.
    let p = predict(&m, c, &f, None);
    let sugg = suggest(c, &p, &Annotations::default());
    let merged = apply(&Annotations::default(), &sugg);
    let geometry = c
        .parts
        .iter()
        .filter(|part| {
            merged.parts.get(part.id.as_str()).and_then(|a| a.role) != Some(Role::Shading)
        })
        .count();
    assert_eq!(geometry, 1);
    assert!(
        merged.view.is_some(),
        "the view is suggested when not given"
    );
    assert!(Structure::resolve(&merged, c).is_ok());
}

#[test]
fn malformed_weights_are_refused_with_the_reason() {
    let good = Model::builtin().to_json();
    // A tree whose first split points back at itself.
    let mut looped = Model::builtin().clone();
    looped.heads.get_mut("role").unwrap().trees[0].left[0] = 0;
    let cases: Vec<(String, &str)> = vec![
        ("{".into(), "learned model"),
        (
            good.replacen("\"version\":2", "\"version\":7", 1),
            "version 7",
        ),
        (good.replacen("\"area_s2\"", "\"area_x\"", 1), "features"),
        (looped.to_json(), "head `role`"),
        // Three more bytes in a column of 2-byte child indices.
        (
            good.replacen("\"l\":\"", "\"l\":\"AQAA", 1),
            "not of 2-byte values",
        ),
        (
            good.replacen("\"depth_shrink\":0.5", "\"depth_shrink\":2.0", 1),
            "depth_shrink",
        ),
    ];
    for (text, want) in cases {
        let e = Model::from_json(&text).unwrap_err().to_string();
        assert!(e.contains(want), "{want}: {e}");
    }
}

#[test]
fn details_never_stand_far_in_front_of_what_they_are_drawn_on() {
    // Every part as the model reads it (where it is unsure the rules' slab is used, which
    // follows its own rules).
    let mut m = Model::builtin().clone();
    m.unsure = 0.0;
    let mut checked = 0;
    for (name, c) in corpus() {
        let f = features(&c);
        let p = predict(&m, &c, &f, None);
        if p.view == clipflip_geom::View::Top {
            continue;
        }
        for (i, host) in f.hosts.iter().enumerate() {
            let Some((h, share)) = *host else { continue };
            if share < learned::features::INSIDE || p.parts[h].shading >= 0.5 {
                continue;
            }
            let (q, hq) = (&p.parts[i], &p.parts[h]);
            assert!(
                q.front <= hq.front + learned::ABOVE * p.depth + 1e-9
                    // At the object's back: not placed on its host.
                    || q.back <= -p.depth / 2.0 + 1e-9,
                "{name} {}: front {} over its host {}'s {} (depth {})",
                c.parts[i].id.as_str(),
                q.front,
                c.parts[h].id.as_str(),
                hq.front,
                p.depth
            );
            checked += 1;
        }
    }
    assert!(checked > 20, "{checked} hosted parts");
}

/// The floor lamp's pole and foot (open strokes) are rods: the learned guide makes them
/// as deep as their stroke is wide, whatever slab the trees would give them.
#[test]
fn a_floor_lamps_pole_is_as_deep_as_it_is_wide() {
    let path =
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/corpus/openmoji/1F6CB.svg");
    let c = Clipart::from_svg(&std::fs::read(path).unwrap(), &ParseOptions::default()).unwrap();
    let p = predict(Model::builtin(), &c, &features(&c), None);
    let mut rods = 0;
    for (part, q) in c.parts.iter().zip(&p.parts) {
        if part.source == clipflip_clipart::PartSource::Stroke {
            rods += 1;
            let w = part.stroke.unwrap().width;
            assert!((q.front - q.back - w).abs() < 1e-9, "{}: {q:?}", part.id);
            assert!((q.thickness - w).abs() < 1e-9, "{}", part.id);
        }
    }
    assert_eq!(rods, 2);
}
