//! Issue 14 from the command line: annotations that used to dead-end. The user's groups
//! outrank default paint-order pairs (sofa arms and base, a screen in its bezel); locks
//! belong to an instance (schema version 2) while version 1 files read as they did; a
//! conflict of the user's own constraints is one line in their words.

use crate::util::*;

/// Writes `json` as an annotation file in `dir`.
fn annotations(dir: &std::path::Path, json: &str) -> String {
    let p = dir.join("a.json");
    std::fs::write(&p, json).unwrap();
    p.display().to_string()
}

fn front(layout: &serde_json::Value, id: &str) -> f64 {
    let i = layout["instances"]
        .as_array()
        .unwrap()
        .iter()
        .find(|i| i["id"] == id)
        .unwrap_or_else(|| panic!("no {id}"));
    i["z"].as_f64().unwrap() + 0.5 * i["d"].as_f64().unwrap()
}

#[test]
fn sofa_arms_and_base_marked_one_depth_and_thickness_build_with_a_warning() {
    let dir = temp_dir("ann-sofa");
    let a = annotations(
        &dir,
        r#"{"version": 2, "same_depth": [["arm_l", "arm_r", "base"]],
            "same_thickness": [["arm_l", "arm_r", "base"]]}"#,
    );
    let out = dir.join("out");
    let svg = fixture("annotations/sofa.svg").display().to_string();
    let o = clipflip(&[
        "build",
        &svg,
        "-a",
        &a,
        "-o",
        out.to_str().unwrap(),
        "--views",
        "front,top",
    ]);
    let err = stderr(&o);
    assert!(o.status.success(), "{err}");
    // Warned, naming the parts, on stderr and in layout.json.
    assert!(
        err.contains("paint order: arm_l and base share their front face"),
        "{err}"
    );
    let layout = read_layout(&out);
    let warnings = layout["warnings"].to_string();
    assert!(
        warnings.contains("arm_r") && warnings.contains("same_depth[0]"),
        "{warnings}"
    );
    assert!((front(&layout, "arm_l") - front(&layout, "base")).abs() < 1e-6);
    // The tie is the layout's constraint with no margin.
    let tie = layout["constraints"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["kind"] == "in_front" && c["front"] == "arm_l" && c["back"] == "base")
        .expect("the relaxed pair is still in force, as a tie");
    assert_eq!(tie["margin"], 0.0);
    // `parts` shows the relaxed pairs too.
    let o = clipflip(&["parts", &svg, "-a", &a, "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let relaxed = v["structure"]["relaxed"].as_array().unwrap();
    assert_eq!(relaxed.len(), 2, "{relaxed:?}");
    assert!(relaxed
        .iter()
        .all(|r| r["kind"] == "tie" && r["back"] == "base"));
}

#[test]
fn a_monitor_screen_flush_in_its_bezel_builds() {
    let dir = temp_dir("ann-monitor");
    let a = annotations(
        &dir,
        r#"{"same_depth": [["screen", "bezel"]], "same_thickness": [["screen", "bezel"]]}"#,
    );
    let out = dir.join("out");
    let svg = fixture("annotations/monitor.svg").display().to_string();
    let o = clipflip(&[
        "build",
        &svg,
        "-a",
        &a,
        "-o",
        out.to_str().unwrap(),
        "--views",
        "front",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let layout = read_layout(&out);
    assert!((front(&layout, "screen") - front(&layout, "bezel")).abs() < 1e-6);
}

#[test]
fn a_version_2_depth_lock_on_copies_asks_for_the_instance_and_version_1_still_reads() {
    let dir = temp_dir("ann-copies");
    let svg = fixture("annotations/sofa.svg").display().to_string();
    let a = annotations(
        &dir,
        r#"{"version": 2, "parts": {"leg": {"copies": 2, "depth": -4}}}"#,
    );
    let o = clipflip(&["parts", &svg, "-a", &a]);
    assert_bad_input(&o, "parts.leg.depth");
    assert!(stderr(&o).contains("`leg@0` (front)"), "{}", stderr(&o));
    // The same lock in a version 1 file means what it meant.
    let v1 = fixture("annotations/sofa.v1.annotations.json")
        .display()
        .to_string();
    let out = dir.join("out");
    let o = clipflip(&[
        "build",
        &svg,
        "-a",
        &v1,
        "-o",
        out.to_str().unwrap(),
        "--views",
        "front",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let layout = read_layout(&out);
    for id in ["leg@0", "leg@1"] {
        let i = layout["instances"]
            .as_array()
            .unwrap()
            .iter()
            .find(|i| i["id"] == id)
            .unwrap();
        assert_eq!(i["z"], -4.0, "{id}");
    }
    // Version 2 keys in a version 1 file say what they need.
    let a = annotations(
        &dir,
        r#"{"version": 1, "parts": {"leg": {"label": "Leg"}}}"#,
    );
    assert_bad_input(
        &clipflip(&["parts", &svg, "-a", &a]),
        "parts.leg.label: needs `\"version\": 2`",
    );
}

#[test]
fn the_users_own_conflict_is_one_line_in_their_words() {
    let dir = temp_dir("ann-conflict");
    let svg = fixture("annotations/sofa.svg").display().to_string();
    let a = annotations(
        &dir,
        r#"{"version": 2, "parts": {
            "arm_l": {"label": "Left arm", "depth": -10, "thickness": 4},
            "base": {"label": "Seat base", "depth": 10, "thickness": 4}},
            "in_front": [["arm_l", "base"]]}"#,
    );
    let out = dir.join("out");
    let o = clipflip(&["build", &svg, "-a", &a, "-o", out.to_str().unwrap()]);
    assert_bad_input(&o, "Left arm in front of Seat base (in_front[0])");
    let err = stderr(&o);
    assert!(err.contains("the depth of Left arm locked at -10"), "{err}");
    assert!(err.contains("the depth of Seat base locked at 10"), "{err}");
    assert!(!err.contains("paint order"), "{err}");
    assert!(!out.exists(), "a failed build writes nothing");
}
