//! Stage 2: the annotation schema, its defaults and every error naming its culprit.

use clipflip_clipart::{Clipart, ParseOptions};
use clipflip_geom::{View, P3};
use clipflip_structure::{Annotations, Error, OrderSource, Role, Structure};

/// back (painted first) is overlapped by post and seat; leg touches seat only along an edge.
fn chair() -> Clipart {
    let svg = r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100">
        <rect id="back" x="20" y="0" width="60" height="40"/>
        <rect id="post" x="20" y="0" width="5" height="60"/>
        <rect id="leg" x="20" y="60" width="5" height="40"/>
        <rect id="seat" x="10" y="50" width="80" height="10"/>
        <rect id="shine" x="30" y="5" width="5" height="5"/>
    </svg>"#;
    Clipart::from_svg(svg.as_bytes(), &ParseOptions::default()).unwrap()
}

fn resolve(json: &str) -> Result<Structure, Error> {
    let a = Annotations::from_json(json)?;
    Structure::resolve(&a, &chair())
}

fn err(json: &str) -> String {
    resolve(json).expect_err("should be rejected").to_string()
}

fn pairs(s: &Structure) -> Vec<(String, String, OrderSource)> {
    s.order
        .iter()
        .map(|p| {
            (
                s.instances[p.front].id.clone(),
                s.instances[p.back].id.clone(),
                p.source.clone(),
            )
        })
        .collect()
}

#[test]
fn defaults_order_overlapping_parts_by_paint_order() {
    let s = Structure::defaults(&chair());
    assert_eq!(s.view, View::Front);
    assert_eq!(s.omega, 100.0);
    let ids: Vec<&str> = s.instances.iter().map(|i| i.id.as_str()).collect();
    assert_eq!(ids, ["back", "post", "leg", "seat", "shine"]);
    let p = pairs(&s);
    let has = |f: &str, b: &str| {
        p.iter()
            .any(|(x, y, src)| x == f && y == b && *src == OrderSource::Default)
    };
    assert!(has("post", "back"));
    assert!(has("seat", "post"));
    assert!(has("shine", "back"));
    // Leg and seat share an edge only; leg and post likewise.
    assert!(!p.iter().any(|(x, y, _)| x == "leg" || y == "leg"));
    assert_eq!(p.len(), 3, "{p:?}");
}

#[test]
fn the_design_md_example_parses() {
    let text = include_str!("design_example.json");
    let a = Annotations::from_json(text).unwrap();
    assert_eq!(a.parts["leg_l"].copies, Some(2));
    assert_eq!(a.parts["highlight"].role, Some(Role::Shading));
    assert_eq!(a.same_depth[1], ["leg_l@1", "leg_r@1", "backrest"]);
    assert_eq!(a.omega, Some(100.0));
    // It round-trips, and so do the defaults.
    assert_eq!(Annotations::from_json(&a.to_json()).unwrap(), a);
    let d = Annotations::default();
    assert_eq!(Annotations::from_json(&d.to_json()).unwrap(), d);
    assert_eq!(Annotations::from_json("{}").unwrap(), d);
}

#[test]
fn copies_roles_groups_and_locks_resolve() {
    let s = resolve(
        r#"{"version": 1, "view": "side", "roll": 15,
            "parts": {"leg": {"copies": 2}, "shine": {"role": "shading"},
                      "post": {"thickness": 4}, "leg@1": {"depth": -10}},
            "same_thickness": [["leg", "post"]],
            "same_depth": [["leg@1", "back"]]}"#,
    )
    .unwrap();
    assert_eq!(s.view, View::Right);
    assert_eq!(s.roll, 15.0);
    let ids: Vec<&str> = s.instances.iter().map(|i| i.id.as_str()).collect();
    assert_eq!(ids, ["back", "post", "leg@0", "leg@1", "seat"]);
    assert_eq!(s.parts[4].role, Role::Shading);
    assert_eq!(s.parts[4].copies, 0);
    assert_eq!(
        s.instances[s.instance("post").unwrap()].thickness,
        Some(4.0)
    );
    assert_eq!(s.instances[s.instance("leg@1").unwrap()].depth, Some(-10.0));
    assert_eq!(s.instances[s.instance("leg@0").unwrap()].depth, None);
    assert_eq!(s.same_thickness[0].members.len(), 3);
    assert_eq!(s.same_depth[0].key, "same_depth[0]");
    assert!(pairs(&s).contains(&("leg@0".into(), "leg@1".into(), OrderSource::Copies)));
    // The frame follows view and roll.
    let w = s.frame().to_world(P3::new(0.0, 0.0, 1.0));
    assert!((w - P3::new(1.0, 0.0, 0.0)).norm() < 1e-12);
}

#[test]
fn an_explicit_pair_replaces_the_default_one() {
    let s = resolve(r#"{"in_front": [["back", "post"]]}"#).unwrap();
    let p = pairs(&s);
    assert!(p.contains(&(
        "back".into(),
        "post".into(),
        OrderSource::Explicit {
            key: "in_front[0]".into()
        }
    )));
    assert!(!p.iter().any(|(f, b, _)| f == "post" && b == "back"));
    // Other defaults stay.
    assert!(p
        .iter()
        .any(|(f, b, src)| f == "seat" && b == "post" && *src == OrderSource::Default));
}

#[test]
fn shading_parts_leave_the_order_and_groups_with_a_warning() {
    let s = resolve(
        r#"{"parts": {"shine": {"role": "shading"}}, "same_depth": [["shine", "back", "post"]]}"#,
    )
    .unwrap();
    assert!(!pairs(&s).iter().any(|(f, _, _)| f == "shine"));
    assert_eq!(s.same_depth[0].members.len(), 2);
    assert!(
        s.warnings.iter().any(|w| w.contains("shine")),
        "{:?}",
        s.warnings
    );
}

#[test]
fn unknown_keys_are_named_with_their_path() {
    let e = err(r#"{"version": 1, "colour": "red"}"#);
    assert!(e.contains("colour"), "{e}");
    let e = err(r#"{"parts": {"leg": {"copies": 2, "thikness": 3}}}"#);
    assert!(e.contains("parts.leg") && e.contains("thikness"), "{e}");
    let e = err(r#"{"same_depth": [["leg", 3]]}"#);
    assert!(e.contains("same_depth[0][1]"), "{e}");
    let e = err("{ not json");
    assert!(
        e.contains("key must be a string") || e.contains("expected"),
        "{e}"
    );
    let e = err(r#"{"version": 3}"#);
    assert!(e.contains("version") && e.contains('3'), "{e}");
}

#[test]
fn unknown_ids_are_named_with_their_key() {
    let e = err(r#"{"parts": {"wheel": {"copies": 2}}}"#);
    assert!(e.contains("parts.wheel") && e.contains("`wheel`"), "{e}");
    let e = err(r#"{"same_thickness": [["leg", "armrest"]]}"#);
    assert!(
        e.contains("same_thickness[0]") && e.contains("`armrest`"),
        "{e}"
    );
    let e = err(r#"{"in_front": [["seat", "back@1"]]}"#);
    assert!(e.contains("in_front[0]") && e.contains("`back@1`"), "{e}");
    let e = err(r#"{"parts": {"leg": {"copies": 2}}, "same_depth": [["leg@2", "back"]]}"#);
    assert!(e.contains("`leg@2`"), "{e}");
}

#[test]
fn copies_below_one_are_rejected() {
    let e = err(r#"{"parts": {"leg": {"copies": 0}}}"#);
    assert!(e.contains("parts.leg.copies") && e.contains('0'), "{e}");
    let e = err(r#"{"parts": {"leg": {"copies": -3}}}"#);
    assert!(e.contains("-3"), "{e}");
}

#[test]
fn a_group_naming_an_instance_twice_is_rejected() {
    let e = err(r#"{"same_depth": [["back", "seat", "back"]]}"#);
    assert!(
        e.contains("same_depth[0]") && e.contains("`back` twice"),
        "{e}"
    );
    // A bare id and one of its instances name that instance twice.
    let e = err(r#"{"parts": {"leg": {"copies": 2}}, "same_thickness": [["leg", "leg@1"]]}"#);
    assert!(
        e.contains("same_thickness[0]") && e.contains("leg@1"),
        "{e}"
    );
}

#[test]
fn an_order_cycle_is_printed() {
    let e = err(r#"{"in_front": [["back", "seat"], ["seat", "leg"], ["leg", "back"]]}"#);
    assert!(e.contains("cycle"), "{e}");
    for id in ["back", "seat", "leg"] {
        assert!(e.contains(id), "{e}");
    }
    // Copies are ordered front to back, so reversing them is a cycle too.
    let e = err(r#"{"parts": {"leg": {"copies": 2}}, "in_front": [["leg@1", "leg@0"]]}"#);
    assert!(e.contains("leg@1") && e.contains("leg@0"), "{e}");
    let e = err(r#"{"in_front": [["seat", "seat"]]}"#);
    assert!(e.contains("in_front[0]") && e.contains("`seat`"), "{e}");
}

#[test]
fn a_lock_that_contradicts_a_group_is_rejected() {
    let e = err(
        r#"{"parts": {"back": {"depth": 1}, "seat": {"depth": 2}}, "same_depth": [["back", "seat"]]}"#,
    );
    assert!(
        e.contains("same_depth[0]") && e.contains("`back`") && e.contains("`seat`"),
        "{e}"
    );
    // Through two groups that share a member.
    let e = err(
        r#"{"parts": {"back": {"thickness": 1}, "seat": {"thickness": 2}},
            "same_thickness": [["back", "post"], ["post", "seat"]]}"#,
    );
    assert!(e.contains("`back`") && e.contains("`seat`"), "{e}");
    // Equal locks agree.
    assert!(resolve(r#"{"parts": {"back": {"depth": 1}, "seat": {"depth": 1}}, "same_depth": [["back", "seat"]]}"#).is_ok());
    let e = err(r#"{"parts": {"back": {"thickness": -1}}}"#);
    assert!(e.contains("parts.back.thickness"), "{e}");
}

#[test]
fn an_unknown_view_is_rejected() {
    let e = err(r#"{"view": "diagonal"}"#);
    assert!(e.contains("view") && e.contains("diagonal"), "{e}");
    let e = err(r#"{"role": "shading"}"#);
    assert!(e.contains("role"), "{e}");
    let e = err(r#"{"parts": {"shine": {"role": "shadow"}}}"#);
    assert!(
        e.contains("parts.shine.role") && e.contains("shadow"),
        "{e}"
    );
}

#[test]
fn benchmark_annotations_resolve() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../fixtures/benchmark/");
    for case in [
        "kitchen_chair_front",
        "park_bench_front",
        "jet_top",
        "van_right",
    ] {
        let svg = std::fs::read(format!("{dir}{case}/clipart.svg")).unwrap();
        let c = Clipart::from_svg(&svg, &ParseOptions::default()).unwrap();
        let a = Annotations::from_json(
            &std::fs::read_to_string(format!("{dir}{case}/annotations.json")).unwrap(),
        )
        .unwrap();
        let s = Structure::resolve(&a, &c).unwrap_or_else(|e| panic!("{case}: {e}"));
        assert!(s.view.name() == case.rsplit('_').next().unwrap(), "{case}");
    }
}

fn stack(n: usize) -> Clipart {
    let rects: String = (0..n)
        .map(|k| format!(r#"<rect id="r{k}" x="{k}" y="{k}" width="100" height="100"/>"#))
        .collect();
    let svg =
        format!(r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 200 200">{rects}</svg>"#);
    Clipart::from_svg(svg.as_bytes(), &ParseOptions::default()).unwrap()
}

#[test]
fn a_stack_of_overlapping_shapes_gets_a_chain_of_pairs_not_every_pair() {
    let c = stack(60);
    let s = Structure::defaults(&c);
    // Each rect over the one before it: the rest follows.
    assert_eq!(s.order.len(), 59);
    for (k, p) in s.order.iter().enumerate() {
        let f: usize = s.instances[p.front].id[1..].parse().unwrap();
        let b: usize = s.instances[p.back].id[1..].parse().unwrap();
        assert_eq!((f, b), (k + 1, k), "{k}");
    }
    // Every overlapping pair is still known, for the guides.
    assert_eq!(s.overlaps.len(), 60 * 59 / 2);
    assert_eq!(s.order_with_implied().len(), 60 * 59 / 2);
    // An explicit pair against the paint order of two far-apart parts still meets the
    // chain of default pairs between them: a cycle, as with every pair.
    let a = Annotations::from_json(r#"{"in_front": [["r2", "r40"]]}"#).unwrap();
    let e = Structure::resolve(&a, &c).unwrap_err().to_string();
    assert!(e.contains("cycle") && e.contains("paint order"), "{e}");
    // One the user flips between neighbours replaces that default pair, and what the
    // chain no longer implies gets its own pair (r2 over r0).
    let a = Annotations::from_json(r#"{"in_front": [["r0", "r1"]]}"#).unwrap();
    let s = Structure::resolve(&a, &c).unwrap();
    let p = pairs(&s);
    let has = |f: &str, b: &str, default: bool| {
        p.iter()
            .any(|(x, y, src)| x == f && y == b && (*src == OrderSource::Default) == default)
    };
    assert!(has("r0", "r1", false));
    assert!(!has("r1", "r0", true));
    assert!(has("r2", "r1", true) && has("r2", "r0", true));
    assert_eq!(p.len(), 60, "{p:?}");
}

#[test]
fn copies_are_bounded_in_all_not_only_per_part() {
    let c = stack(6);
    let many: String = (0..6)
        .map(|k| format!(r#""r{k}": {{"copies": 100}}"#))
        .collect::<Vec<_>>()
        .join(",");
    let a = Annotations::from_json(&format!(r#"{{"parts": {{{many}}}}}"#)).unwrap();
    let e = Structure::resolve(&a, &c).unwrap_err().to_string();
    assert!(
        e.contains("600 3D objects") && e.contains("at most 500"),
        "{e}"
    );
    let a = Annotations::from_json(r#"{"parts": {"r0": {"copies": 101}}}"#).unwrap();
    let e = Structure::resolve(&a, &c).unwrap_err().to_string();
    assert!(
        e.contains("parts.r0.copies") && e.contains("at most 100"),
        "{e}"
    );
    // A byte-order mark before the JSON is not content.
    let a = Annotations::from_json("\u{feff}{\"parts\": {\"r0\": {\"copies\": 2}}}").unwrap();
    assert_eq!(Structure::resolve(&a, &c).unwrap().instances.len(), 7);
}
