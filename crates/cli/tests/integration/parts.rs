//! `clipflip parts`.

use serde_json::Value;

use crate::util::*;

fn json(args: &[&str]) -> Value {
    let o = clipflip(args);
    assert!(o.status.success(), "{}", stderr(&o));
    serde_json::from_slice(&o.stdout).expect("stdout is JSON")
}

#[test]
fn twemoji_chair_table_lists_nineteen_parts() {
    let o = clipflip(&[
        "parts",
        fixture("corpus/twemoji/1fa91.svg").to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    assert!(out.contains("19 parts"), "{out}");
    let header = out.lines().next().unwrap();
    for col in [
        "id", "element", "fill", "bbox", "area", "holes", "paint", "role",
    ] {
        assert!(header.contains(col), "{header}");
    }
    let leg = out
        .lines()
        .find(|l| l.starts_with("path0/1 "))
        .expect("a row for path0/1");
    assert!(leg.contains("#a4523a") && leg.contains("geometry"), "{leg}");
}

#[test]
fn json_lists_parts_with_their_fields() {
    let v = json(&[
        "parts",
        "--json",
        fixture("corpus/twemoji/1fa91.svg").to_str().unwrap(),
    ]);
    let parts = v["parts"].as_array().unwrap();
    assert_eq!(parts.len(), 19);
    assert_eq!(parts[0]["id"], "path0/0");
    assert_eq!(parts[0]["element"], "path0");
    assert_eq!(parts[0]["fill"], "#a4523a");
    assert_eq!(parts[0]["paint_index"], 0);
    assert_eq!(parts[0]["holes"], 0);
    assert_eq!(parts[0]["role"], "geometry");
    let bbox: Vec<f64> = parts[2]["bbox"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    assert_eq!(bbox, [13.0, 2.0, 29.0, 10.0]);
    assert!((parts[2]["area"].as_f64().unwrap() - 128.0).abs() < 1e-6);
    assert!(v.get("structure").is_none());
}

#[test]
fn openmoji_json_has_its_outline_style() {
    let v = json(&[
        "parts",
        "--json",
        fixture("corpus/openmoji/1FA91.svg").to_str().unwrap(),
    ]);
    assert_eq!(
        v["outline"]["color"],
        serde_json::json!({"r": 0, "g": 0, "b": 0, "a": 255})
    );
    assert_eq!(v["outline"]["width"], 2.0);
}

/// Which strokes became parts and which became outline style: a column per part and a
/// line per stroke in the table, the same in JSON.
#[test]
fn the_floor_lamps_strokes_say_what_they_became() {
    let file = fixture("corpus/openmoji/1F6CB.svg");
    let o = clipflip(&["parts", file.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    let header = out.lines().next().unwrap();
    assert!(
        header.contains("from") && header.contains("outline"),
        "{header}"
    );
    let pole = out.lines().find(|l| l.starts_with("path16 ")).unwrap();
    assert!(pole.contains("stroke"), "{pole}");
    let shade = out.lines().find(|l| l.starts_with("path8 ")).unwrap();
    assert!(
        shade.contains(" fill ") && shade.contains("#000000 2"),
        "{shade}"
    );
    assert!(
        out.contains("stroke path16 (#000000 width 2): parts path16"),
        "{out}"
    );
    assert!(
        out.contains("stroke path12 (#000000 width 2): outline of path8"),
        "{out}"
    );
    let v = json(&["parts", "--json", file.to_str().unwrap()]);
    let parts = v["parts"].as_array().unwrap();
    let pole = parts.iter().find(|p| p["id"] == "path16").unwrap();
    assert_eq!(pole["source"], "stroke");
    assert!(pole["outline"].is_null());
    let strokes = v["strokes"].as_array().unwrap();
    let s12 = strokes.iter().find(|s| s["element"] == "path12").unwrap();
    assert_eq!(s12["role"], "outline");
    assert_eq!(s12["parts"], serde_json::json!(["path8"]));
}

#[test]
fn annotations_add_the_resolved_structure() {
    let case = fixture("benchmark/kitchen_chair_front");
    let svg = case.join("clipart.svg");
    let ann = case.join("annotations.json");
    let v = json(&[
        "parts",
        "--json",
        svg.to_str().unwrap(),
        "-a",
        ann.to_str().unwrap(),
    ]);
    let s = &v["structure"];
    let ids: Vec<&str> = s["instances"]
        .as_array()
        .unwrap()
        .iter()
        .map(|i| i["id"].as_str().unwrap())
        .collect();
    assert!(
        ids.contains(&"leg_l@0") && ids.contains(&"leg_r@1"),
        "{ids:?}"
    );
    assert_eq!(s["same_depth"][0]["key"], "same_depth[0]");
    let order = s["order"].as_array().unwrap();
    assert!(order.iter().any(|p| p["front"] == "post_l"
        && p["back"] == "back"
        && p["source"]["kind"] == "default"));
    assert!(order.iter().any(|p| p["front"] == "leg_l@0"
        && p["back"] == "leg_l@1"
        && p["source"]["kind"] == "copies"));

    let o = clipflip(&[
        "parts",
        svg.to_str().unwrap(),
        "--annotations",
        ann.to_str().unwrap(),
    ]);
    let out = stdout(&o);
    assert!(
        out.contains("post_l > back  default (paint order)"),
        "{out}"
    );

    let jet = fixture("benchmark/jet_top");
    let v = json(&[
        "parts",
        "--json",
        jet.join("clipart.svg").to_str().unwrap(),
        "-a",
        jet.join("annotations.json").to_str().unwrap(),
    ]);
    let order = v["structure"]["order"].as_array().unwrap();
    let canopy = order
        .iter()
        .find(|p| p["front"] == "canopy" && p["back"] == "body")
        .unwrap();
    assert_eq!(canopy["source"]["kind"], "explicit");
    assert_eq!(canopy["source"]["key"], "in_front[0]");
}

#[test]
fn bad_inputs_exit_2_with_one_line_naming_the_file() {
    let dir = temp_dir("parts-bad");
    let empty = dir.join("empty.svg");
    std::fs::write(&empty, "").unwrap();
    let text = dir.join("notes.svg");
    std::fs::write(&text, "just some words").unwrap();
    let html = dir.join("page.svg");
    std::fs::write(&html, "<html><body>hi</body></html>").unwrap();
    let none = dir.join("blank.svg");
    std::fs::write(
        &none,
        r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 10 10"/>"#,
    )
    .unwrap();
    let missing = dir.join("missing.svg");

    assert_bad_input(
        &clipflip(&["parts", missing.to_str().unwrap()]),
        "missing.svg",
    );
    let o = clipflip(&["parts", empty.to_str().unwrap()]);
    assert_bad_input(&o, "empty.svg");
    assert!(stderr(&o).contains("empty"));
    assert_bad_input(&clipflip(&["parts", text.to_str().unwrap()]), "notes.svg");
    let o = clipflip(&["parts", html.to_str().unwrap()]);
    assert_bad_input(&o, "page.svg");
    assert!(stderr(&o).contains("<html>"));
    let o = clipflip(&["parts", none.to_str().unwrap()]);
    assert_bad_input(&o, "blank.svg");
    assert!(stderr(&o).contains("no parts"));
}

#[test]
fn bad_annotations_exit_2_naming_the_file_and_key() {
    let dir = temp_dir("parts-ann");
    let svg = fixture("benchmark/kitchen_chair_front/clipart.svg");
    let cases = [
        ("malformed.json", "{ \"parts\": ", "annotations"),
        (
            "unknown_key.json",
            r#"{"parts": {"seat": {"colour": 1}}}"#,
            "parts.seat",
        ),
        (
            "unknown_id.json",
            r#"{"same_depth": [["seat", "armrest"]]}"#,
            "armrest",
        ),
        (
            "copies.json",
            r#"{"parts": {"seat": {"copies": 0}}}"#,
            "parts.seat.copies",
        ),
        (
            "twice.json",
            r#"{"same_depth": [["seat", "rail", "seat"]]}"#,
            "same_depth[0]",
        ),
        (
            "cycle.json",
            r#"{"in_front": [["seat", "rail"], ["rail", "seat"]]}"#,
            "cycle",
        ),
        (
            "lock.json",
            r#"{"parts": {"seat": {"depth": 1}, "rail": {"depth": 3}}, "same_depth": [["seat", "rail"]]}"#,
            "same_depth[0]",
        ),
        ("view.json", r#"{"view": "isometric"}"#, "isometric"),
    ];
    for (name, text, culprit) in cases {
        let path = dir.join(name);
        std::fs::write(&path, text).unwrap();
        let o = clipflip(&["parts", svg.to_str().unwrap(), "-a", path.to_str().unwrap()]);
        assert_bad_input(&o, name);
        assert!(stderr(&o).contains(culprit), "{name}: {}", stderr(&o));
    }
    let o = clipflip(&[
        "parts",
        svg.to_str().unwrap(),
        "-a",
        dir.join("absent.json").to_str().unwrap(),
    ]);
    assert_bad_input(&o, "absent.json");
}

#[test]
fn usage_errors_exit_2() {
    let o = clipflip(&["parts"]);
    assert_eq!(o.status.code(), Some(2));
    let o = clipflip(&["frobnicate"]);
    assert_eq!(o.status.code(), Some(2));
    let o = clipflip(&["--help"]);
    assert_eq!(o.status.code(), Some(0));
}
