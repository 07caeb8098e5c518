//! `clipflip batch`: every SVG of a folder into its own output folder; failures listed,
//! never stopping the batch; the summary line and the exit code.

use crate::util::{assert_bad_input, clipflip, fixture, stderr, stdout, temp_dir};

#[test]
fn builds_every_svg_lists_failures_and_skips() {
    let dir = temp_dir("batch-mixed");
    let input = dir.join("in");
    let out = dir.join("out");
    std::fs::create_dir_all(&input).unwrap();
    std::fs::copy(fixture("corpus/twemoji/1fa91.svg"), input.join("chair.svg")).unwrap();
    std::fs::copy(fixture("corpus/openmoji/1F697.svg"), input.join("car.svg")).unwrap();
    std::fs::write(
        input.join("broken.svg"),
        "<svg xmlns=\"http://www.w3.org/2000/svg\"><rect",
    )
    .unwrap();
    std::fs::write(
        input.join("words.svg"),
        r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 10 10"><text x="1" y="5">hi</text></svg>"#,
    )
    .unwrap();
    std::fs::write(input.join("notes.txt"), "not an svg").unwrap();
    let o = clipflip(&[
        "batch",
        input.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
        "--jobs",
        "2",
    ]);
    let text = stdout(&o);
    assert_eq!(o.status.code(), Some(1), "{text}\n{}", stderr(&o));
    assert_eq!(
        text.trim_end().lines().last(),
        Some("2 ok, 1 failed, 1 skipped"),
        "{text}"
    );
    assert!(
        text.contains("FAILED  ") && text.contains("broken.svg"),
        "{text}"
    );
    assert!(
        text.contains("SKIPPED ") && text.contains("words.svg"),
        "{text}"
    );
    assert!(!stderr(&o).contains("panicked"), "{}", stderr(&o));
    for name in ["chair", "car"] {
        for f in [
            "model.glb",
            "model.obj",
            "layout.json",
            "scaffold-front.svg",
            "scaffold-upper45.png",
        ] {
            let p = out.join(name).join(f);
            assert!(
                p.is_file() && std::fs::metadata(&p).unwrap().len() > 0,
                "{}",
                p.display()
            );
        }
    }
    assert!(!out.join("broken").join("model.glb").exists());
    let report: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("batch.json")).unwrap()).unwrap();
    assert_eq!(report["ok"], 2);
    assert_eq!(report["items"].as_array().unwrap().len(), 4);
    let broken = report["items"]
        .as_array()
        .unwrap()
        .iter()
        .find(|i| i["file"].as_str().unwrap().ends_with("broken.svg"))
        .unwrap();
    assert_eq!(broken["status"], "failed");
    assert!(!broken["reason"].as_str().unwrap().is_empty());
    // Inputs are untouched.
    assert_eq!(std::fs::read_dir(&input).unwrap().count(), 5);
}

#[test]
fn all_good_exits_zero_and_views_are_honoured() {
    let dir = temp_dir("batch-good");
    let out = dir.join("out");
    let o = clipflip(&[
        "batch",
        fixture("corpus/twemoji").to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
        "--views",
        "right,az30,el20",
    ]);
    let text = stdout(&o);
    assert_eq!(o.status.code(), Some(0), "{text}\n{}", stderr(&o));
    let n = std::fs::read_dir(fixture("corpus/twemoji"))
        .unwrap()
        .filter(|e| {
            e.as_ref()
                .unwrap()
                .path()
                .extension()
                .is_some_and(|x| x == "svg")
        })
        .count();
    assert_eq!(
        text.trim_end().lines().last(),
        Some(format!("{n} ok, 0 failed, 0 skipped").as_str()),
        "{text}"
    );
    assert!(out.join("1fa91/scaffold-right.svg").is_file());
    assert!(!out.join("1fa91/scaffold-top.svg").exists());
}

#[test]
fn unusable_folders_are_bad_input() {
    let dir = temp_dir("batch-bad");
    let missing = dir.join("missing");
    let o = clipflip(&[
        "batch",
        missing.to_str().unwrap(),
        "-o",
        dir.join("out").to_str().unwrap(),
    ]);
    assert_bad_input(&o, "missing");
    let o = clipflip(&[
        "batch",
        dir.to_str().unwrap(),
        "-o",
        dir.join("out").to_str().unwrap(),
        "--jobs",
        "0",
    ]);
    assert_bad_input(&o, "--jobs");
}

/// Every input the fuzzers found (`fuzz/regressions/parts/`) goes through `batch`: each
/// builds or fails with a reason, nothing panics, nothing runs away with the memory
/// (the run is capped at 4 GB of address space and two minutes).
#[test]
fn fuzz_regressions_never_panic_or_run_away() {
    let dir = temp_dir("batch-fuzz-regressions");
    let regressions = crate::util::root().join("fuzz/regressions/parts");
    let bin = env!("CARGO_BIN_EXE_clipflip");
    let o = std::process::Command::new("sh")
        .arg("-c")
        .arg("ulimit -v 4000000; exec timeout 120 \"$0\" batch \"$1\" -o \"$2\" --jobs 1")
        .arg(bin)
        .arg(&regressions)
        .arg(dir.join("out"))
        .output()
        .unwrap();
    let text = stdout(&o);
    assert!(
        matches!(o.status.code(), Some(0) | Some(1)),
        "{:?}\n{text}\n{}",
        o.status,
        stderr(&o)
    );
    assert!(!text.contains("panic:"), "{text}");
    let n = std::fs::read_dir(&regressions).unwrap().count();
    let last = text
        .trim_end()
        .lines()
        .last()
        .unwrap_or_default()
        .to_string();
    let counts: Vec<usize> = last
        .split(|c: char| !c.is_ascii_digit())
        .filter(|t| !t.is_empty())
        .map(|t| t.parse().unwrap())
        .collect();
    assert_eq!(counts.iter().sum::<usize>(), n, "{last}");
}
