//! Hostile and huge input through the CLI: images never opened, limits that stop work
//! early with their own message, and build outputs replaced as a set even when a build is
//! killed.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

use crate::util::*;

fn chair() -> PathBuf {
    root().join("crates/server/assets/example/chair.svg")
}

/// Every regular file of `dir` with its bytes (staging folders are hidden dot-folders
/// of ClipFlip's and would fail the comparison if one were left inside).
fn snapshot(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    let mut m = BTreeMap::new();
    for e in std::fs::read_dir(dir).unwrap() {
        let e = e.unwrap();
        let name = e.file_name().to_string_lossy().into_owned();
        assert!(
            e.file_type().unwrap().is_file(),
            "{name}: only output files in the folder"
        );
        m.insert(name, std::fs::read(e.path()).unwrap());
    }
    m
}

fn build_into(out: &Path, steps: bool) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_clipflip"));
    c.args([
        "build",
        chair().to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
    ]);
    if steps {
        c.arg("--steps");
    }
    c.stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null());
    c
}

#[test]
fn a_killed_build_leaves_the_old_outputs_or_the_new_ones_never_a_mix() {
    let dir = temp_dir("kill");
    // The two sets: with step views (many more files) and without.
    let (a, b) = (dir.join("a"), dir.join("b"));
    assert!(build_into(&a, false).status().unwrap().success());
    assert!(build_into(&b, true).status().unwrap().success());
    let sets = [snapshot(&a), snapshot(&b)];
    assert!(sets[1].len() > sets[0].len() + 10);
    let t0 = Instant::now();
    assert!(build_into(&dir.join("timing"), true)
        .status()
        .unwrap()
        .success());
    let full = t0.elapsed();

    let out = dir.join("out");
    assert!(build_into(&out, false).status().unwrap().success());
    let mut state = 0usize;
    let mut seed = 0x2545_f491_4f6c_dd1du64;
    let mut seen = [0usize; 2];
    for round in 0..24 {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        let next = 1 - state;
        // Delays over the whole build, a little past its end too.
        let delay = full.mul_f64((seed % 1000) as f64 / 900.0);
        let mut child = build_into(&out, next == 1).spawn().unwrap();
        std::thread::sleep(delay);
        let _ = child.kill();
        let _ = child.wait();
        let now = snapshot(&out);
        let which = sets.iter().position(|s| *s == now).unwrap_or_else(|| {
            panic!(
                "round {round} (killed after {delay:?}): the folder is neither set: {:?}",
                now.keys().collect::<Vec<_>>()
            )
        });
        seen[which] += 1;
        state = which;
        // Only ClipFlip's staging folders may be left beside it, and the next build
        // removes them.
        for e in std::fs::read_dir(&dir).unwrap() {
            let n = e.unwrap().file_name().to_string_lossy().into_owned();
            assert!(
                ["a", "b", "timing", "out"].contains(&n.as_str())
                    || n.starts_with(".out.clipflip-staging-"),
                "{n}"
            );
        }
    }
    // A finished build cleans what the killed ones left.
    assert!(build_into(&out, false).status().unwrap().success());
    assert_eq!(snapshot(&out), sets[0]);
    let left: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with('.'))
        .collect();
    assert!(left.is_empty(), "{left:?}");
    eprintln!("sets seen after the kills (without steps, with): {seen:?}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_build_with_fewer_outputs_removes_the_previous_ones_but_no_other_file() {
    let dir = temp_dir("stale-outputs");
    let out = dir.join("out");
    assert!(build_into(&out, true).status().unwrap().success());
    assert!(out.join("scaffold-top-step1.svg").exists());
    std::fs::write(out.join("notes.txt"), b"mine").unwrap();
    assert!(build_into(&out, false).status().unwrap().success());
    let names: Vec<String> = snapshot(&out).into_keys().collect();
    assert!(!names.iter().any(|n| n.contains("-step")), "{names:?}");
    assert!(names.contains(&"notes.txt".to_string()));
    assert_eq!(std::fs::read(out.join("notes.txt")).unwrap(), b"mine");
    std::fs::remove_dir_all(&dir).unwrap();
}

fn svg(body: &str) -> String {
    format!(r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 1000 1000">{body}</svg>"#)
}

/// Runs `clipflip build` on `text`, asserting it ends within `within`.
fn build_text(dir: &Path, name: &str, text: &str, within: Duration) -> std::process::Output {
    let file = dir.join(name);
    std::fs::write(&file, text).unwrap();
    let t = Instant::now();
    let o = clipflip(&[
        "build",
        file.to_str().unwrap(),
        "-o",
        dir.join(format!("{name}.out")).to_str().unwrap(),
    ]);
    assert!(t.elapsed() < within, "{name}: {:?}", t.elapsed());
    o
}

#[test]
fn huge_input_stops_early_with_the_limit_it_passed() {
    let dir = temp_dir("limits");
    let mut seed = 1u64;
    let mut rnd = move || {
        seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1);
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    // 2,000 mutually overlapping rects.
    let rects: String = (0..2000)
        .map(|_| {
            format!(
                r##"<rect x="{:.1}" y="{:.1}" width="500" height="500" fill="#c33"/>"##,
                100.0 + 200.0 * rnd(),
                100.0 + 200.0 * rnd()
            )
        })
        .collect();
    let o = build_text(&dir, "stack.svg", &svg(&rects), Duration::from_secs(10));
    assert_bad_input(&o, "pairs of parts overlap");
    assert!(stderr(&o).contains("limit is 20000"), "{}", stderr(&o));
    // One path of 20,000 random vertices.
    let pts: Vec<String> = (0..20_000)
        .map(|_| format!("{:.1},{:.1}", 1000.0 * rnd(), 1000.0 * rnd()))
        .collect();
    let o = build_text(
        &dir,
        "tangle.svg",
        &svg(&format!(
            r##"<path id="knot" d="M{}Z" fill="#3a3"/>"##,
            pts.join(" ")
        )),
        Duration::from_secs(10),
    );
    assert_bad_input(&o, "knot");
    assert!(stderr(&o).contains("crosses itself"), "{}", stderr(&o));
    // One path pasted 100 times in place: the hidden copies are dropped, named.
    let d = "M100,100 C200,50 300,150 400,100 L450,400 Q300,500 150,420 Z";
    let pasted: String = (0..100)
        .map(|_| format!(r##"<path d="{d}" fill="#c33"/>"##))
        .collect();
    let o = build_text(&dir, "pasted.svg", &svg(&pasted), Duration::from_secs(10));
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(
        stderr(&o).matches("drawn exactly under `path99`").count(),
        99
    );
    assert_eq!(
        read_layout(&dir.join("pasted.svg.out"))["instances"]
            .as_array()
            .unwrap()
            .len(),
        1
    );
    // Too many parts.
    let many: String = (0..2500)
        .map(|k| {
            let (x, y) = ((k % 50) * 20, (k / 50) * 20);
            format!(r##"<rect x="{x}" y="{y}" width="10" height="10"/>"##)
        })
        .collect();
    let o = build_text(&dir, "many.svg", &svg(&many), Duration::from_secs(10));
    assert_bad_input(&o, "2500 parts");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[cfg(unix)]
#[test]
fn an_image_href_is_never_opened_not_even_a_fifo() {
    let dir = temp_dir("image-href");
    let fifo = dir.join("pipe.png");
    assert!(Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .unwrap()
        .success());
    for href in [fifo.to_str().unwrap(), "/dev/zero", "pipe.png"] {
        let text = svg(&format!(
            r##"<rect width="400" height="300" fill="#36c"/><image id="photo" width="50" height="50" href="{href}"/>"##
        ));
        let o = build_text(&dir, "img.svg", &text, Duration::from_secs(30));
        assert!(o.status.success(), "{href}: {}", stderr(&o));
        assert!(
            stderr(&o).contains(r#"<image id="photo">"#) && stderr(&o).contains("not opened"),
            "{href}: {}",
            stderr(&o)
        );
        let parts = clipflip(&["parts", dir.join("img.svg").to_str().unwrap()]);
        assert!(parts.status.success(), "{}", stderr(&parts));
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
