//! `clipflip train`, `parts --suggest` and the learned guide from the command line.

use crate::util::*;

#[test]
fn train_writes_a_model_that_build_and_parts_take_and_repeats_exactly() {
    let dir = temp_dir("train");
    let a = dir.join("a.json");
    let b = dir.join("b.json");
    for (out, jobs) in [(&a, "1"), (&b, "2")] {
        let o = clipflip(&[
            "train",
            "-o",
            out.to_str().unwrap(),
            "--objects",
            "1",
            "--trees",
            "3",
            "--depth",
            "3",
            "--test-objects",
            "1",
            "--hold-out",
            "seats",
            "--jobs",
            jobs,
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
        assert!(stdout(&o).contains("(unseen)"), "{}", stdout(&o));
    }
    assert_eq!(std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap());
    let chair = fixture("corpus/twemoji/1fa91.svg");
    let o = clipflip(&[
        "parts",
        chair.to_str().unwrap(),
        "--suggest",
        "--model",
        a.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stdout(&o).contains("learned guide: drawn from"),
        "{}",
        stdout(&o)
    );
    let out = dir.join("build");
    let o = clipflip(&[
        "build",
        chair.to_str().unwrap(),
        "--model",
        a.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
}

#[test]
fn bad_training_input_is_named() {
    let o = clipflip(&["train", "--objects", "1", "--hold-out", "spaceships"]);
    assert_bad_input(&o, "spaceships");
    let dir = temp_dir("train-bad-model");
    let m = dir.join("m.json");
    std::fs::write(&m, "{\"format\": \"something else\"}").unwrap();
    let chair = fixture("corpus/twemoji/1fa91.svg");
    let o = clipflip(&[
        "parts",
        chair.to_str().unwrap(),
        "--suggest",
        "--model",
        m.to_str().unwrap(),
    ]);
    assert_bad_input(&o, "m.json");
    let o = clipflip(&[
        "build",
        chair.to_str().unwrap(),
        "--model",
        m.to_str().unwrap(),
        "-o",
        dir.join("o").to_str().unwrap(),
    ]);
    assert_bad_input(&o, "m.json");
}

#[test]
fn parts_suggest_lists_the_models_suggestions_with_confidence() {
    let car = fixture("corpus/twemoji/1f697.svg");
    let o = clipflip(&["parts", car.to_str().unwrap(), "--suggest", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let sugg = v["suggestions"].as_array().unwrap();
    let view = sugg
        .iter()
        .find(|s| s["key"] == "view")
        .expect("a view suggestion");
    assert_eq!(view["source"], "learned");
    assert!(view["confidence"].as_f64().unwrap() > 0.0);
    assert_eq!(
        v["prediction"]["parts"].as_array().unwrap().len(),
        v["parts"].as_array().unwrap().len()
    );
    // Table form: one line per suggestion, with its percentage.
    let o = clipflip(&["parts", car.to_str().unwrap(), "--suggest"]);
    let out = stdout(&o);
    assert!(out.contains("suggestions (source learned):"), "{out}");
    assert!(
        out.lines()
            .any(|l| l.trim_start().starts_with("view = ") && l.contains('%')),
        "{out}"
    );
}

#[test]
fn build_records_the_guide_and_takes_the_rules_guide_by_either_name() {
    let chair = fixture("corpus/twemoji/1fa91.svg");
    for (guide, source) in [
        ("learned", "learned"),
        ("rules", "rules"),
        ("builtin", "rules"),
    ] {
        let out = temp_dir(&format!("build-guide-{guide}"));
        let o = clipflip(&[
            "build",
            chair.to_str().unwrap(),
            "--guide",
            guide,
            "-o",
            out.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{guide}: {}", stderr(&o));
        let layout = read_layout(&out);
        assert_eq!(layout["guide"]["source"], source, "{guide}");
    }
    let out = temp_dir("build-no-suggestions");
    let o = clipflip(&[
        "build",
        chair.to_str().unwrap(),
        "--no-suggestions",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let layout = read_layout(&out);
    assert_eq!(layout["guide"]["suggestions"], serde_json::json!([]));
}
