//! Issue 14: annotations that dead-end. What the user says outranks a default paint-order
//! pair; locks belong to the instance they were set on (schema version 2, version 1 still
//! read as it was); labels and dropped default pairs.

use clipflip_clipart::{Clipart, ParseOptions};
use clipflip_structure::{Annotations, Error, RelaxKind, Structure};

/// A sofa from the front: the base, then two arms painted over its ends.
fn sofa() -> Clipart {
    let svg = r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 60">
        <rect id="base" x="0" y="20" width="100" height="40"/>
        <rect id="arm_l" x="0" y="10" width="15" height="50"/>
        <rect id="arm_r" x="85" y="10" width="15" height="50"/>
    </svg>"#;
    Clipart::from_svg(svg.as_bytes(), &ParseOptions::default()).unwrap()
}

fn resolve(c: &Clipart, json: &str) -> Result<Structure, Error> {
    Structure::resolve(&Annotations::from_json(json)?, c)
}

/// (front, back, tie) of every default pair in force, by part id.
fn defaults(s: &Structure) -> Vec<(String, String, bool)> {
    s.order_with_implied()
        .iter()
        .filter(|p| p.source == clipflip_structure::OrderSource::Default)
        .map(|p| {
            (
                s.instances[p.front].id.clone(),
                s.instances[p.back].id.clone(),
                p.tie,
            )
        })
        .collect()
}

#[test]
fn same_depth_and_thickness_over_overlapping_parts_ties_their_default_pairs() {
    let c = sofa();
    let s = resolve(
        &c,
        r#"{"version": 2, "same_depth": [["arm_l", "arm_r", "base"]],
            "same_thickness": [["arm_l", "arm_r", "base"]]}"#,
    )
    .expect("the user's groups must win over the default pairs");
    let mut d = defaults(&s);
    d.sort();
    assert_eq!(
        d,
        [
            ("arm_l".to_string(), "base".to_string(), true),
            ("arm_r".to_string(), "base".to_string(), true)
        ]
    );
    assert_eq!(s.relaxed.len(), 2);
    assert!(s.relaxed.iter().all(|r| r.kind == RelaxKind::Tie));
    assert_eq!(s.relaxed[0].because, ["same_depth[0]", "same_thickness[0]"]);
    // The warning names both parts and the user's groups.
    let w = s.warnings.join("\n");
    assert!(w.contains("arm_l") && w.contains("base"), "{w}");
    assert!(
        w.contains("same_depth[0]") && w.contains("same_thickness[0]"),
        "{w}"
    );
    // The reduced order carries the tie too (what the API shows).
    assert!(s.order.iter().filter(|p| p.tie).count() == 2);
}

#[test]
fn one_group_alone_leaves_the_default_pair_strict() {
    let c = sofa();
    let s = resolve(&c, r#"{"same_depth": [["arm_l", "base"]]}"#).unwrap();
    assert!(s.relaxed.is_empty());
    assert!(defaults(&s).iter().all(|(_, _, tie)| !tie));
}

#[test]
fn locks_that_put_a_later_part_behind_drop_its_default_pair_with_a_warning() {
    let c = sofa();
    let s = resolve(
        &c,
        r#"{"parts": {"arm_l": {"depth": -10, "thickness": 4},
                      "base": {"depth": 0, "thickness": 4}}}"#,
    )
    .unwrap();
    assert_eq!(s.relaxed.len(), 1);
    assert_eq!(s.relaxed[0].kind, RelaxKind::Dropped);
    assert!(!defaults(&s).iter().any(|(f, _, _)| f == "arm_l"));
    assert!(s
        .warnings
        .iter()
        .any(|w| w.contains("dropped") && w.contains("arm_l")));
    // Locks with equal front faces are a tie.
    let s = resolve(
        &c,
        r#"{"parts": {"arm_l": {"depth": 1, "thickness": 2}, "base": {"depth": 0, "thickness": 4}}}"#,
    )
    .unwrap();
    assert_eq!(s.relaxed[0].kind, RelaxKind::Tie);
}

#[test]
fn version_2_depth_lock_on_a_part_with_copies_asks_for_the_instance() {
    let c = sofa();
    let e = resolve(
        &c,
        r#"{"version": 2, "parts": {"arm_l": {"copies": 2, "depth": 8}}}"#,
    )
    .expect_err("one depth for two copies one behind the other");
    let m = e.to_string();
    assert!(m.starts_with("parts.arm_l.depth:"), "{m}");
    assert!(m.contains("arm_l@0") && m.contains("arm_l@1"), "{m}");
    // Version 1 keeps its meaning: every copy's centre at the depth.
    let s = resolve(
        &c,
        r#"{"version": 1, "parts": {"arm_l": {"copies": 2, "depth": 8}}}"#,
    )
    .expect("a version 1 file reads as it always did");
    let locks: Vec<_> = s
        .instances
        .iter()
        .map(|i| (i.id.as_str(), i.depth))
        .collect();
    assert!(locks.contains(&("arm_l@0", Some(8.0))) && locks.contains(&("arm_l@1", Some(8.0))));
    // The instance lock of version 2 holds that copy only.
    let s = resolve(
        &c,
        r#"{"version": 2, "parts": {"arm_l": {"copies": 2, "thickness": 3}, "arm_l@0": {"depth": 8}}}"#,
    )
    .unwrap();
    let got: Vec<_> = s
        .instances
        .iter()
        .filter(|i| i.id.starts_with("arm_l"))
        .map(|i| (i.id.as_str(), i.depth, i.thickness))
        .collect();
    assert_eq!(
        got,
        [
            ("arm_l@0", Some(8.0), Some(3.0)),
            ("arm_l@1", None, Some(3.0))
        ]
    );
}

#[test]
fn labels_are_kept_and_checked() {
    let c = sofa();
    let s = resolve(
        &c,
        r#"{"version": 2, "parts": {"arm_l": {"label": " Left arm ", "copies": 2}}}"#,
    )
    .unwrap();
    let i = s.instance("arm_l@1").unwrap();
    assert_eq!(s.name(i), "Left arm (copy 2)");
    assert_eq!(s.name(s.instance("base").unwrap()), "base");
    let e = resolve(
        &c,
        r#"{"version": 1, "parts": {"arm_l": {"label": "Left arm"}}}"#,
    )
    .unwrap_err()
    .to_string();
    assert_eq!(e, "parts.arm_l.label: needs `\"version\": 2`");
    let e = resolve(&c, r#"{"version": 2, "parts": {"arm_l": {"label": "  "}}}"#)
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("parts.arm_l.label:"), "{e}");
    let e = resolve(
        &c,
        r#"{"version": 2, "parts": {"arm_l": {"copies": 2}, "arm_l@1": {"label": "x"}}}"#,
    )
    .unwrap_err()
    .to_string();
    assert!(e.starts_with("parts.arm_l@1.label:"), "{e}");
    let e = Annotations::from_json(r#"{"version": 3}"#)
        .unwrap_err()
        .to_string();
    assert!(e.contains("versions 1 and 2"), "{e}");
}

#[test]
fn an_unordered_pair_drops_the_default_pair() {
    let c = sofa();
    let s = resolve(&c, r#"{"version": 2, "unordered": [["base", "arm_l"]]}"#).unwrap();
    let d = defaults(&s);
    assert_eq!(d, [("arm_r".to_string(), "base".to_string(), false)]);
    assert!(s.order.iter().all(|p| s.instances[p.front].id != "arm_l"));
    // A pair that does not overlap is kept, with a warning; a part with itself is an error.
    let s = resolve(&c, r#"{"version": 2, "unordered": [["arm_r", "arm_l"]]}"#).unwrap();
    assert!(s.warnings.iter().any(|w| w.starts_with("unordered[0]:")));
    let e = resolve(&c, r#"{"version": 2, "unordered": [["base", "base"]]}"#).unwrap_err();
    assert!(e.to_string().starts_with("unordered[0]:"), "{e}");
    let e = resolve(&c, r#"{"version": 2, "unordered": [["base", "nope"]]}"#).unwrap_err();
    assert_eq!(
        e.to_string(),
        "unordered[0]: unknown part or instance `nope`"
    );
}

#[test]
fn many_relaxed_pairs_of_one_reason_are_one_warning() {
    // A stack of 30 overlapping shapes, all one surface.
    let mut svg = String::from(r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100">"#);
    for i in 0..30 {
        svg.push_str(&format!(
            r#"<rect id="r{i}" x="{i}" y="{i}" width="50" height="50"/>"#
        ));
    }
    svg.push_str("</svg>");
    let c = Clipart::from_svg(svg.as_bytes(), &ParseOptions::default()).unwrap();
    let ids: Vec<String> = (0..30).map(|i| format!("\"r{i}\"")).collect();
    let g = format!("[{}]", ids.join(","));
    let s = resolve(
        &c,
        &format!(r#"{{"same_depth": [{g}], "same_thickness": [{g}]}}"#),
    )
    .unwrap();
    assert_eq!(
        s.relaxed.len(),
        s.overlaps.len(),
        "every pair is one surface"
    );
    assert_eq!(s.warnings.len(), 1, "{:?}", s.warnings);
    assert!(s.warnings[0].contains(&format!(
        "{} overlapping pairs of 30 parts",
        s.overlaps.len()
    )));
    assert!(s
        .order
        .iter()
        .filter(|p| p.source == clipflip_structure::OrderSource::Default)
        .all(|p| p.tie));
}
