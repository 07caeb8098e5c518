//! The public behaviour a caller relies on: known answers, errors that name the
//! constraints in conflict, parts the guide misses, copies, and `layout.json`.

mod common;
mod synth;

use clipflip_extrude::{
    drawing_size, solve, Attribution, Error, LayoutSource, SolveOptions, Solver,
};
use clipflip_geom::{P3, V3};
use clipflip_guide::{Guide, GuideSample};

fn uniform_guide(x: (f64, f64), y: (f64, f64), w: (f64, f64), n: usize) -> Guide {
    // Stratified: a grid in the plane, depths evenly over [a, b] in a shuffled order.
    let side = (n as f64).sqrt().ceil() as usize;
    let samples = (0..n)
        .map(|k| {
            let (i, j) = (k % side, k / side);
            let u = x.0 + (x.1 - x.0) * (i as f64 + 0.5) / side as f64;
            let v = y.0 + (y.1 - y.0) * (j as f64 + 0.5) / side as f64;
            let t = ((k * 7919) % n) as f64 / (n - 1) as f64;
            GuideSample {
                p: P3::new(u, -v, w.0 + (w.1 - w.0) * t),
                n: None,
            }
        })
        .collect();
    Guide {
        samples,
        dropped: 0,
    }
}

#[test]
fn one_part_with_uniform_depths_gets_the_closed_form() {
    let clipart = synth::svg(&vec![(10.0, 20.0, 80.0, 40.0)], 1.0);
    let structure = clipflip_structure::Structure::defaults(&clipart);
    let (a, b) = (-7.0, 13.0);
    let n = 4000;
    let guide = uniform_guide((10.0, 90.0), (20.0, 60.0), (a, b), n);
    for omega in [10.0, 100.0, 1000.0] {
        for solver in [Solver::Exact, Solver::Greedy] {
            let o = SolveOptions {
                omega: Some(omega),
                attribution: Attribution::Paper,
                solver,
                ..SolveOptions::default()
            };
            let l = solve(&clipart, &structure, &guide, &o).unwrap();
            let i = &l.instances[0];
            assert!(
                (i.z - 0.5 * (a + b)).abs() < 1e-6 * 80.0,
                "{solver:?} z {}",
                i.z
            );
            if solver == Solver::Exact {
                // d = (b − a) / (1 + 4ω (b − a) N / (K n L)), here N = n and L = 80.
                let k = clipflip_extrude::cost::REFERENCE_SAMPLES;
                let h = b - a;
                let expect = h / (1.0 + 4.0 * omega * h / (k * 80.0));
                assert!(
                    (i.d - expect).abs() < 2.0 * h / n as f64,
                    "ω {omega}: d {} vs closed form {expect}",
                    i.d
                );
            }
        }
    }
}

/// A few stray samples far in front of a board (a learned guide's outliers) count for
/// nothing once the board's volume is known; with `outlier_distance` infinite they pull
/// its front face out towards them.
#[test]
fn stray_samples_far_from_every_volume_count_for_none() {
    let clipart = synth::svg(&vec![(10.0, 20.0, 80.0, 40.0)], 1.0);
    let structure = clipflip_structure::Structure::defaults(&clipart);
    // A 4-deep board, caps only: 2000 samples on each face w = ±2 (normals ±w).
    let mut guide = uniform_guide((10.0, 90.0), (20.0, 60.0), (0.0, 0.0), 4000);
    for (k, s) in guide.samples.iter_mut().enumerate() {
        let w = if k % 2 == 0 { 2.0 } else { -2.0 };
        s.p.z = w;
        s.n = Some(V3::new(0.0, 0.0, w / 2.0));
    }
    // 10 strays 30 units in front of it, facing backwards: enough to pull the front face
    // several units out while they count.
    for k in 0..10 {
        guide.samples.push(GuideSample {
            p: P3::new(12.0 + 6.0 * k as f64, -30.0, 32.0),
            n: Some(V3::new(0.0, 0.0, -1.0)),
        });
    }
    let robust = solve(&clipart, &structure, &guide, &SolveOptions::default()).unwrap();
    let i = &robust.instances[0];
    assert!(
        (i.z - 0.0).abs() < 0.05 && (i.d - 4.0).abs() < 0.1,
        "z {} d {}",
        i.z,
        i.d
    );
    assert_eq!(robust.unattributed, 10);
    let all = SolveOptions {
        outlier_distance: f64::INFINITY,
        ..SolveOptions::default()
    };
    let pulled = solve(&clipart, &structure, &guide, &all).unwrap();
    assert!(
        pulled.instances[0].front() > 3.0,
        "{:?}",
        pulled.instances[0]
    );
    assert_eq!(pulled.unattributed, 0);
}

fn two_overlapping() -> clipflip_clipart::Clipart {
    // `front` is painted after `back` and overlaps it: a default order pair.
    let svg = r##"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100">
        <rect id="back" x="10" y="10" width="60" height="60" fill="#800"/>
        <rect id="front" x="40" y="40" width="50" height="50" fill="#080"/></svg>"##;
    clipflip_clipart::Clipart::from_svg(svg.as_bytes(), &Default::default()).unwrap()
}

#[test]
fn locks_that_break_the_paint_order_drop_the_default_pair() {
    // What the user says outranks a default (DESIGN.md §2): the locks put `front`
    // behind `back`, so the paint-order pair gives way, with a warning.
    let clipart = two_overlapping();
    let ann = r#"{"version": 1, "parts": {
        "back": {"depth": 10, "thickness": 4},
        "front": {"depth": -10, "thickness": 4}}}"#;
    let structure = synth::structure(&clipart, ann).unwrap();
    assert!(structure.warnings.iter().any(|w| w.contains("dropped")));
    let guide = uniform_guide((10.0, 90.0), (10.0, 90.0), (-5.0, 5.0), 2000);
    for solver in [Solver::Exact, Solver::Greedy] {
        let o = SolveOptions {
            solver,
            ..SolveOptions::default()
        };
        let l = solve(&clipart, &structure, &guide, &o).unwrap();
        assert_eq!(l.instance("front").unwrap().z, -10.0);
        assert_eq!(l.instance("back").unwrap().z, 10.0);
    }
}

#[test]
fn the_users_own_conflicting_constraints_are_named_in_their_words() {
    let clipart = two_overlapping();
    let ann = r#"{"version": 2, "parts": {
        "back": {"depth": 10, "thickness": 4, "label": "Wall"},
        "front": {"depth": -10, "thickness": 4, "label": "Door"}},
        "in_front": [["front", "back"]]}"#;
    let structure = synth::structure(&clipart, ann).unwrap();
    let guide = uniform_guide((10.0, 90.0), (10.0, 90.0), (-5.0, 5.0), 2000);
    for solver in [Solver::Exact, Solver::Greedy] {
        let o = SolveOptions {
            solver,
            ..SolveOptions::default()
        };
        let err = solve(&clipart, &structure, &guide, &o).unwrap_err();
        let Error::Infeasible {
            conflict,
            constraints,
        } = &err
        else {
            panic!("{err}")
        };
        let text = err.to_string();
        assert!(
            text.contains("Door in front of Wall (in_front[0])"),
            "{text}"
        );
        assert!(text.contains("the depth of Wall locked at 10"), "{text}");
        assert!(text.contains("the depth of Door locked at -10"), "{text}");
        assert!(!text.contains("paint order"), "{text}");
        assert!(conflict.len() <= 5, "{conflict:?}");
        // Structured, for a front end to mark the parts and controls.
        let pair = constraints.iter().find(|c| c.kind == "in_front").unwrap();
        assert_eq!(pair.key.as_deref(), Some("in_front[0]"));
        assert_eq!(pair.parts, ["front", "back"]);
        let lock = constraints
            .iter()
            .find(|c| c.kind == "depth_lock" && c.parts == ["front"])
            .unwrap();
        assert_eq!(lock.key.as_deref(), Some("parts.front.depth"));
    }
}

#[test]
fn groups_that_make_front_faces_one_surface_tie_the_default_pair() {
    // A screen in its bezel: same depth and same thickness.
    let clipart = two_overlapping();
    let ann = r#"{"version": 1, "same_depth": [["back", "front"]],
                  "same_thickness": [["back", "front"]]}"#;
    let structure = synth::structure(&clipart, ann).unwrap();
    let guide = uniform_guide((10.0, 90.0), (10.0, 90.0), (-5.0, 5.0), 2000);
    for solver in [Solver::Exact, Solver::Greedy] {
        let o = SolveOptions {
            solver,
            ..SolveOptions::default()
        };
        let l = solve(&clipart, &structure, &guide, &o).unwrap();
        let (f, b) = (l.instance("front").unwrap(), l.instance("back").unwrap());
        assert!((f.front() - b.front()).abs() < 1e-9, "{f:?} {b:?}");
    }
}

#[test]
fn a_chain_of_default_pairs_gives_way_to_the_users_groups_in_the_solver() {
    // a, b, c stacked: c over b over a. The groups put a and c on one front plane; the
    // strict chain c > b > a cannot hold, though no single pair is impossible by itself.
    let svg = r##"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100">
        <rect id="a" x="10" y="10" width="60" height="60"/>
        <rect id="b" x="20" y="20" width="60" height="60"/>
        <rect id="c" x="30" y="30" width="60" height="60"/></svg>"##;
    let clipart = clipflip_clipart::Clipart::from_svg(svg.as_bytes(), &Default::default()).unwrap();
    let ann = r#"{"version": 1, "same_depth": [["a", "c"]], "same_thickness": [["a", "c"]]}"#;
    let structure = synth::structure(&clipart, ann).unwrap();
    let guide = uniform_guide((10.0, 90.0), (10.0, 90.0), (-5.0, 5.0), 2000);
    let l = solve(&clipart, &structure, &guide, &SolveOptions::default()).unwrap();
    assert!(
        !l.warnings.is_empty(),
        "the solver must say what it relaxed"
    );
    assert!(
        l.warnings.iter().all(|w| w.starts_with("paint order:")),
        "{:?}",
        l.warnings
    );
    let front = |id: &str| l.instance(id).unwrap().front();
    assert!((front("a") - front("c")).abs() < 1e-6);
    // b is not behind a, nor in front of c: the ties keep the paint order's direction.
    assert!(front("b") >= front("a") - 1e-6 && front("b") <= front("c") + 1e-6);
}

#[test]
fn parts_the_guide_misses_get_their_shape_and_the_paint_order() {
    let clipart = two_overlapping();
    let structure = clipflip_structure::Structure::defaults(&clipart);
    let length = drawing_size(&clipart, &structure);
    for guide in [
        Guide::default(),
        // Only `back` is seen.
        uniform_guide((10.0, 35.0), (10.0, 35.0), (-3.0, 3.0), 500),
    ] {
        for solver in [Solver::Exact, Solver::Greedy] {
            let o = SolveOptions {
                solver,
                ..SolveOptions::default()
            };
            let l = solve(&clipart, &structure, &guide, &o).unwrap();
            let front = l.instance("front").unwrap();
            let back = l.instance("back").unwrap();
            assert_eq!(front.source, LayoutSource::Shape);
            // 2 · area / perimeter of a 50 × 50 square.
            assert!((front.d - 25.0).abs() < 1e-6, "{}", front.d);
            assert!(front.front() >= back.front() + o.order_margin * length * (1.0 - 1e-6));
        }
    }
}

#[test]
fn copies_split_front_to_back_or_spread_when_the_guide_shows_one() {
    let clipart = synth::svg(&vec![(10.0, 10.0, 30.0, 30.0)], 1.0);
    let ann = r#"{"version": 1, "parts": {"p0": {"copies": 2}}}"#;
    let structure = synth::structure(&clipart, ann).unwrap();
    let r = (10.0, 10.0, 30.0, 30.0);
    let two = synth::guide(&[(r, 20.0, 4.0), (r, -20.0, 4.0)], 2.0, 3, 1.0);
    let l = solve(&clipart, &structure, &two, &SolveOptions::default()).unwrap();
    let (a, b) = (&l.instances[0], &l.instances[1]);
    assert_eq!((a.id.as_str(), b.id.as_str()), ("p0@0", "p0@1"));
    assert!(
        (a.z - 20.0).abs() < 0.3 && (b.z + 20.0).abs() < 0.3,
        "{} {}",
        a.z,
        b.z
    );
    assert!(
        (a.d - 4.0).abs() < 0.3 && (b.d - 4.0).abs() < 0.3,
        "{} {}",
        a.d,
        b.d
    );
    assert_eq!(a.source, LayoutSource::Guide);

    let one = synth::guide(&[(r, 0.0, 4.0)], 2.0, 3, 1.0);
    let l = solve(&clipart, &structure, &one, &SolveOptions::default()).unwrap();
    assert!(l.instances.iter().all(|i| i.source == LayoutSource::Spread));
    assert!(l.instances[0].front() > l.instances[1].front());
}

#[test]
fn layout_json_has_the_documented_shape() {
    let clipart = two_overlapping();
    let ann = r#"{"version": 1, "parts": {"back": {"thickness": 6}}}"#;
    let structure = synth::structure(&clipart, ann).unwrap();
    let guide = synth::guide(
        &[
            ((10.0, 10.0, 60.0, 60.0), -5.0, 6.0),
            ((40.0, 40.0, 50.0, 50.0), 3.0, 8.0),
        ],
        1.0,
        5,
        1.0,
    );
    let l = solve(&clipart, &structure, &guide, &SolveOptions::default()).unwrap();
    let v: serde_json::Value = serde_json::from_str(&l.to_json()).unwrap();
    assert_eq!(v["solver"], "exact");
    assert_eq!(v["attribution"], "attributed");
    assert_eq!(v["omega"], 100.0);
    for k in ["cover", "thickness", "total"] {
        assert!(v["cost"][k].is_number(), "cost.{k}");
    }
    let inst = &v["instances"][0];
    for k in ["id", "part", "z", "d", "samples", "source"] {
        assert!(!inst[k].is_null(), "instances[0].{k}");
    }
    assert_eq!(inst["source"], "guide");
    let kinds: Vec<&str> = v["constraints"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["kind"].as_str().unwrap())
        .collect();
    assert!(
        kinds.contains(&"in_front") && kinds.contains(&"thickness_lock"),
        "{kinds:?}"
    );
    assert_eq!(
        clipflip_extrude::Layout::from_json(&l.to_json()).unwrap(),
        l
    );
    // The truth is recovered: front z 3 d 8, back d 6 (locked) z −5.
    let f = l.instance("front").unwrap();
    assert!((f.z - 3.0).abs() < 0.2 && (f.d - 8.0).abs() < 0.3, "{f:?}");
    let _ = V3::z();
}
