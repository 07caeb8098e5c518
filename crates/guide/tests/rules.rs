//! The rules guide's layout: the depth each kind of part gets from its 2D shape and the
//! paint order, on small cliparts whose reading is unambiguous, and its invariants on
//! every benchmark case of the repository.

mod common;

use clipflip_guide::rules::{layout, object_depth, DepthRule, InstanceDepth, RulesOptions};
use clipflip_structure::Structure;
use common::*;

fn slabs(svg: &str, json: &str) -> (Vec<InstanceDepth>, Structure, f64) {
    let c = clipart(svg);
    let s = structure(&c, json);
    let sil = clipflip_guide::Silhouette::new(&c, &s);
    let depth = object_depth(sil.bbox(), s.view, &RulesOptions::default());
    (layout(&c, &s, &RulesOptions::default()), s, depth)
}

fn get<'a>(slabs: &'a [InstanceDepth], id: &str) -> &'a InstanceDepth {
    slabs
        .iter()
        .find(|s| s.id == id)
        .unwrap_or_else(|| panic!("no {id}"))
}

fn front(s: &InstanceDepth) -> f64 {
    s.z + s.d / 2.0
}

fn back(s: &InstanceDepth) -> f64 {
    s.z - s.d / 2.0
}

const SHELF: &str = r##"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100">
  <rect id="back" x="20" y="10" width="60" height="80" fill="#a1887f"/>
  <rect id="book" x="30" y="14" width="6" height="20" fill="#e53935"/>
  <rect id="shelf" x="20" y="34" width="60" height="3" fill="#795548"/>
  <rect id="side_l" x="16" y="8" width="4" height="84" fill="#6d4c41"/>
  <rect id="side_r" x="80" y="8" width="4" height="84" fill="#6d4c41"/>
  <rect id="top" x="14" y="5" width="72" height="4" fill="#795548"/>
</svg>"##;

#[test]
fn shelves_span_the_object_and_the_back_panel_is_thin_at_the_back() {
    let (l, _, depth) = slabs(SHELF, r#"{"version": 1}"#);
    for id in ["shelf", "side_l", "side_r", "top"] {
        let s = get(&l, id);
        assert_eq!(s.rule, DepthRule::Board, "{id}");
        assert!(
            (s.d - depth).abs() < 1e-9 && s.z.abs() < 1e-9,
            "{id}: {s:?}"
        );
    }
    let b = get(&l, "back");
    assert_eq!(b.rule, DepthRule::Plate);
    assert!(b.d <= 0.1 * depth + 1e-9, "{b:?}");
    assert!((back(b) + depth / 2.0).abs() < 1e-9, "at the back: {b:?}");
    // The book is drawn on the back panel: it rests on its front face.
    let book = get(&l, "book");
    assert_eq!(book.rule, DepthRule::Detail);
    assert!((back(book) - front(b)).abs() < 1e-9, "{book:?} on {b:?}");
}

const HOUSE: &str = r##"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100">
  <rect id="walls" x="18" y="44" width="64" height="46" fill="#ffe0b2"/>
  <rect id="window" x="24" y="54" width="14" height="12" fill="#90caf9"/>
  <rect id="pane" x="26" y="56" width="4" height="8" fill="#ffffff"/>
  <polygon id="roof" fill="#c62828" points="10,46 50,14 90,46"/>
</svg>"##;

#[test]
fn details_are_reliefs_resting_on_what_they_are_drawn_on_and_a_roof_spans_its_walls() {
    let (l, _, depth) = slabs(HOUSE, r#"{"version": 1}"#);
    let walls = get(&l, "walls");
    let window = get(&l, "window");
    let pane = get(&l, "pane");
    // Most of the silhouette: the main body, as deep as the object.
    assert_eq!(walls.rule, DepthRule::Body);
    assert!((walls.d - depth).abs() < 1e-9, "{walls:?}");
    for (detail, on) in [(window, walls), (pane, window)] {
        assert_eq!(detail.rule, DepthRule::Detail, "{detail:?}");
        assert!(detail.d <= 0.05 * depth + 1e-9, "thin: {detail:?}");
        assert!(
            (back(detail) - front(on)).abs() < 1e-9,
            "{detail:?} on {on:?}"
        );
    }
    let roof = get(&l, "roof");
    assert_eq!(roof.rule, DepthRule::Joined);
    assert!((roof.d - walls.d).abs() < 1e-9, "{roof:?}");
    // Painted over the walls, so its front face is (just) in front of theirs.
    assert!(front(roof) > front(walls), "{roof:?} {walls:?}");
}

const BICYCLE: &str = r##"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100">
  <path id="wheel_f" fill="#263238" fill-rule="evenodd" d="M8 66a16 16 0 1 0 32 0a16 16 0 1 0 -32 0z M11 66a13 13 0 1 0 26 0a13 13 0 1 0 -26 0z"/>
  <path id="wheel_r" fill="#263238" fill-rule="evenodd" d="M62 66a16 16 0 1 0 32 0a16 16 0 1 0 -32 0z M65 66a13 13 0 1 0 26 0a13 13 0 1 0 -26 0z"/>
  <polygon id="frame" fill="#1565c0" points="24,66 28,66 52,40 76,66 80,66 54,36 50,36"/>
  <path id="crank" fill="#90a4ae" d="M46 67a4 4 0 1 0 8 0a4 4 0 1 0 -8 0z"/>
  <rect id="pedal" x="46" y="66" width="8" height="3" fill="#37474f"/>
</svg>"##;

#[test]
fn loops_are_rods_and_copies_spread_through_the_part_holding_them() {
    let (l, _, depth) = slabs(
        BICYCLE,
        r#"{"version": 1, "view": "right", "parts": {"pedal": {"copies": 2}}}"#,
    );
    for id in ["wheel_f", "wheel_r"] {
        let w = get(&l, id);
        assert!(
            (w.d - 3.0).abs() < 0.1,
            "a rim 3 wide is a rod 3 deep: {w:?}"
        );
    }
    // The pedals hang on the crank, 8 across: they stay within its depth, not the
    // object's, and the crank reaches both.
    let crank = get(&l, "crank");
    assert_eq!(crank.rule, DepthRule::Support);
    let (p0, p1) = (get(&l, "pedal@0"), get(&l, "pedal@1"));
    assert!(p0.z > p1.z, "copies front to back");
    assert!(front(p0) - back(p1) <= 8.0 + 1e-6, "{p0:?} {p1:?}");
    assert!(front(p0) - back(p1) < 0.5 * depth);
    assert!(back(crank) <= back(p1) + 1e-9 && front(crank) >= front(p0) - 1e-9);
}

const TABLE: &str = r##"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100">
  <rect id="leg" x="10" y="30" width="5" height="46" fill="#5d4037"/>
  <rect id="top" x="8" y="24" width="84" height="6" fill="#8d6e63"/>
</svg>"##;

#[test]
fn legs_are_spread_through_the_object_under_a_board() {
    let (l, _, depth) = slabs(TABLE, r#"{"version": 1, "parts": {"leg": {"copies": 2}}}"#);
    let top = get(&l, "top");
    assert!(matches!(top.rule, DepthRule::Board | DepthRule::Support));
    assert!((top.d - depth).abs() < 1e-6, "{top:?}");
    let (l0, l1) = (get(&l, "leg@0"), get(&l, "leg@1"));
    assert!((front(l0) - depth / 2.0).abs() < 1e-6 && (back(l1) + depth / 2.0).abs() < 1e-6);
}

const DESK: &str = r##"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100">
  <rect id="desk" x="8" y="28" width="84" height="44" fill="#8d6e63"/>
  <rect id="paper" x="14" y="34" width="18" height="12" fill="#ffffff"/>
  <rect id="monitor" x="30" y="32" width="40" height="3" fill="#212121"/>
</svg>"##;

#[test]
fn seen_from_above_things_stand_on_what_they_are_drawn_on() {
    let (l, _, depth) = slabs(DESK, r#"{"version": 1, "view": "top"}"#);
    let desk = get(&l, "desk");
    let paper = get(&l, "paper");
    let monitor = get(&l, "monitor");
    for s in [paper, monitor] {
        assert_eq!(s.rule, DepthRule::Detail, "{s:?}");
        assert!((back(s) - front(desk)).abs() < 1e-9, "{s:?} on {desk:?}");
    }
    // A long thin band seen from above is a panel standing on its edge.
    assert!((monitor.d - depth).abs() < 1e-9, "{monitor:?}");
    assert!(paper.d < monitor.d);
}

/// On every case of the repository: finite slabs, thickness within the object depth
/// bounds a lock does not set, and every order pair whose front part the paint-order
/// pass may move painted consistently (front face not behind the covered part's).
#[test]
fn benchmark_layouts_are_finite_and_consistent_with_the_paint_order() {
    let mut cases = 0;
    for set in ["benchmark", "cases"] {
        let dir = fixture(set);
        let Ok(entries) = std::fs::read_dir(&dir) else {
            continue;
        };
        for e in entries.flatten() {
            let path = e.path();
            if !path.join("clipart.svg").exists() {
                continue;
            }
            let svg = std::fs::read_to_string(path.join("clipart.svg")).unwrap();
            let json = std::fs::read_to_string(path.join("annotations.json")).unwrap();
            let c = clipart(&svg);
            let s = structure(&c, &json);
            let l = layout(&c, &s, &RulesOptions::default());
            assert_eq!(l.len(), s.instances.len());
            let sil = clipflip_guide::Silhouette::new(&c, &s);
            let depth = object_depth(sil.bbox(), s.view, &RulesOptions::default());
            for x in &l {
                assert!(
                    x.z.is_finite() && x.d > 0.0 && x.d <= depth + 1e-6,
                    "{path:?} {x:?}"
                );
            }
            for p in &s.order {
                let (f, b) = (&l[p.front], &l[p.back]);
                if matches!(
                    f.rule,
                    DepthRule::Shape
                        | DepthRule::Body
                        | DepthRule::Detail
                        | DepthRule::Joined
                        | DepthRule::Plate
                ) {
                    assert!(front(f) >= front(b) - 1e-9, "{path:?}: {f:?} behind {b:?}");
                }
            }
            cases += 1;
        }
    }
    assert!(cases >= 4, "the repository's benchmark cases are missing");
}

/// A rod (a part made of a stroke) is as deep as its stroke is wide, even drawn over a
/// broad part it would otherwise be a relief on.
#[test]
fn a_rod_is_as_deep_as_its_stroke_is_wide() {
    let (s, _, depth) = slabs(
        r##"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100">
  <rect id="body" x="10" y="10" width="80" height="60" fill="#92d3f5"/>
  <path id="pole" d="M50 20V90" fill="none" stroke="#000" stroke-width="4"/>
</svg>"##,
        r#"{"version": 1}"#,
    );
    let pole = get(&s, "pole");
    assert_eq!(pole.rule, DepthRule::Rod);
    assert!((pole.d - 4.0).abs() < 1e-9, "{pole:?}");
    assert!(pole.d < depth);
    // Paint order still puts it in front of the body it is drawn over.
    assert!(front(pole) > front(get(&s, "body")));
}
