//! `clipflip eval`: a benchmark whose answer is known by hand, failures that do not stop
//! the run, bad folders.

use std::path::Path;

use crate::util::{assert_bad_input, clipflip, fixture, stdout, temp_dir};

/// A case: one 40×40 square drawn from the front; the truth is the square 20 deep; the
/// annotations lock the thickness to 10. So, whatever the guide: volume IoU 0.5, right
/// and top 0.5 (a 10-wide band in a 20-wide one), upper45 the ratio of the boxes'
/// projected areas along (½, √2/2, ½): (200 + 282.84 + 800) / (400 + 565.69 + 800) =
/// 0.7266, input view 1. The flat baseline at 10, 20 and 30 units deep scores 0.5, 1
/// and 2/3 in volume.
fn write_square_case(dir: &Path, name: &str) {
    let d = dir.join(name);
    std::fs::create_dir_all(&d).unwrap();
    std::fs::write(
        d.join("clipart.svg"),
        r##"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100"><rect id="block" x="30" y="30" width="40" height="40" fill="#607D8B"/></svg>"##,
    )
    .unwrap();
    std::fs::write(
        d.join("annotations.json"),
        r#"{"version": 1, "view": "front", "parts": {"block": {"thickness": 10}}}"#,
    )
    .unwrap();
    // The box x 30..70, y −70..−30 (svg y 30..70), z −10..10, outward.
    let mut obj = String::from("o block\n");
    for i in 0..8 {
        let x = if i & 1 == 0 { 30 } else { 70 };
        let y = if i & 2 == 0 { -70 } else { -30 };
        let z = if i & 4 == 0 { -10 } else { 10 };
        obj.push_str(&format!("v {x} {y} {z}\n"));
    }
    for q in [
        [1, 3, 4, 2],
        [5, 6, 8, 7],
        [1, 2, 6, 5],
        [3, 7, 8, 4],
        [1, 5, 7, 3],
        [2, 4, 8, 6],
    ] {
        obj.push_str(&format!("f {} {} {} {}\n", q[0], q[1], q[2], q[3]));
    }
    std::fs::write(d.join("truth.obj"), &obj).unwrap();
    std::fs::write(d.join("guide_exact.obj"), &obj).unwrap();
}

fn write_index(dir: &Path, names: &[&str]) {
    let entries: Vec<String> = names
        .iter()
        .map(|n| format!(r#"{{"name": "{n}", "view": "front", "instances": 1}}"#))
        .collect();
    std::fs::write(dir.join("index.json"), format!("[{}]", entries.join(","))).unwrap();
}

#[test]
fn scores_a_case_known_by_hand() {
    let dir = temp_dir("eval-square");
    write_square_case(&dir, "square");
    write_index(&dir, &["square"]);
    for guide in ["builtin", "exact"] {
        let o = clipflip(&["eval", dir.to_str().unwrap(), "--guide", guide, "--json"]);
        assert_eq!(o.status.code(), Some(0), "{}", crate::util::stderr(&o));
        let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
        let case = &v["cases"][0];
        let s = &case["scores"];
        let close = |x: &serde_json::Value, want: f64| {
            let x = x.as_f64().unwrap();
            assert!((x - want).abs() < 0.015, "{guide}: {x} vs {want}\n{v:#}");
        };
        close(&s["input_view"]["iou"], 1.0);
        close(&s["volume"], 0.5);
        let novel = s["novel"].as_array().unwrap();
        let names: Vec<&str> = novel.iter().map(|n| n["view"].as_str().unwrap()).collect();
        assert_eq!(names, ["right", "top", "upper45"]);
        close(&novel[0]["iou"], 0.5);
        close(&novel[1]["iou"], 0.5);
        close(&novel[2]["iou"], 0.7266);
        close(&s["novel_mean"], (0.5 + 0.5 + 0.7266) / 3.0);
        let base = case["baseline"].as_array().unwrap();
        close(&base[0]["scores"]["volume"], 0.5);
        close(&base[1]["scores"]["volume"], 1.0);
        close(&base[2]["scores"]["volume"], 2.0 / 3.0);
        close(&v["summary"]["scored"]["volume"], 0.5);
    }
    // The table says the same.
    let o = clipflip(&["eval", dir.to_str().unwrap()]);
    let out = stdout(&o);
    assert!(out.contains("square"), "{out}");
    let row = out.lines().find(|l| l.starts_with("square ")).unwrap();
    assert!(row.contains(" 1.000 ") && row.contains(" 0.500 "), "{out}");
    assert!(
        out.contains("flat baseline  20%: novel_mean 1.000, volume 1.000"),
        "{out}"
    );
}

#[test]
fn a_broken_case_is_listed_and_the_others_still_score() {
    let dir = temp_dir("eval-broken");
    write_square_case(&dir, "good");
    write_square_case(&dir, "bad");
    std::fs::write(dir.join("bad/truth.obj"), "v 0 0 0\nf 1 2 3\n").unwrap();
    write_index(&dir, &["good", "bad"]);
    let o = clipflip(&["eval", dir.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1));
    let out = stdout(&o);
    assert!(
        out.contains("bad")
            && out.contains("FAILED")
            && out.contains("truth.obj")
            && out.contains("line 2"),
        "{out}"
    );
    assert!(out.contains("mean (1 cases)"), "{out}");
}

#[test]
fn not_a_benchmark_folder_is_bad_input() {
    let dir = temp_dir("eval-empty");
    let o = clipflip(&["eval", dir.to_str().unwrap()]);
    assert_bad_input(&o, "index.json");
    std::fs::write(
        dir.join("index.json"),
        r#"[{"name": "../up", "view": "front", "instances": 1}]"#,
    )
    .unwrap();
    let o = clipflip(&["eval", dir.to_str().unwrap()]);
    assert_bad_input(&o, "../up");
    let o = clipflip(&["eval", dir.to_str().unwrap(), "--guide", "perfect"]);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn public_benchmark_with_the_exact_guide_beats_the_baseline() {
    let o = clipflip(&[
        "eval",
        fixture("benchmark").to_str().unwrap(),
        "--guide",
        "exact",
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", crate::util::stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    let vol = v["summary"]["scored"]["volume"].as_f64().unwrap();
    let best_base = v["summary"]["baseline"]
        .as_array()
        .unwrap()
        .iter()
        .map(|b| b[1]["volume"].as_f64().unwrap())
        .fold(0.0, f64::max);
    assert_eq!(v["cases"].as_array().unwrap().len(), 4);
    assert!(
        vol > best_base + 0.3,
        "exact guide volume {vol} vs baseline {best_base}"
    );
}
