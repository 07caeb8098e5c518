//! `clipflip sketch`: the clipart as a black-on-white line drawing.

use std::path::Path;

use crate::util::*;

/// `(width, height, grey values)` of an 8-bit RGBA PNG.
fn grey(path: &Path) -> (u32, u32, Vec<u8>) {
    let (w, h, buf) = read_rgba(path);
    let px = buf
        .chunks(4)
        .map(|c| ((c[0] as u32 + c[1] as u32 + c[2] as u32) / 3) as u8)
        .collect();
    (w, h, px)
}

#[test]
fn sketches_are_black_outlines_on_white_centred_at_the_size_asked() {
    let dir = temp_dir("sketch");
    for (svg, size) in [
        ("corpus/twemoji/1fa91.svg", 256u32),
        ("corpus/openmoji/1F697.svg", 128),
        ("benchmark/van_right/clipart.svg", 300),
    ] {
        let out = dir.join("s.png");
        let o = clipflip(&[
            "sketch",
            fixture(svg).to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
            "--size",
            &size.to_string(),
        ]);
        assert!(o.status.success(), "{svg}: {}", stderr(&o));
        let (w, h, px) = grey(&out);
        assert_eq!((w, h), (size, size));
        // Nearly all white, some black, nothing coloured in between but anti-aliasing.
        let dark = px.iter().filter(|&&g| g < 128).count();
        let white = px.iter().filter(|&&g| g == 255).count();
        assert!(
            dark > 0 && (white as f64) > 0.6 * px.len() as f64,
            "{svg}: {dark} dark, {white} white"
        );
        // Centred: the ink's bounding box has equal margins (± 2 px) on one axis and
        // fills the image less the 5% margin on the longer one.
        let (mut x0, mut x1, mut y0, mut y1) = (u32::MAX, 0, u32::MAX, 0);
        for (k, &g) in px.iter().enumerate() {
            if g < 200 {
                let (x, y) = (k as u32 % w, k as u32 / w);
                (x0, x1, y0, y1) = (x0.min(x), x1.max(x), y0.min(y), y1.max(y));
            }
        }
        let (l, r, t, b) = (
            x0 as i64,
            (w - 1 - x1) as i64,
            y0 as i64,
            (h - 1 - y1) as i64,
        );
        assert!(
            (l - r).abs() <= 2 && (t - b).abs() <= 2,
            "{svg}: margins {l} {r} {t} {b}"
        );
        let margin = 0.05 * size as f64;
        assert!(
            (l.min(t) as f64 - margin).abs() <= 3.0,
            "{svg}: margins {l} {r} {t} {b}"
        );
    }
}

#[test]
fn shading_parts_are_left_out() {
    let dir = temp_dir("sketch-shading");
    let svg = dir.join("two.svg");
    std::fs::write(
        &svg,
        r##"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100">
        <rect id="body" x="10" y="10" width="80" height="80" fill="#888"/>
        <rect id="shine" x="40" y="40" width="20" height="20" fill="#fff"/></svg>"##,
    )
    .unwrap();
    let ann = dir.join("a.json");
    std::fs::write(
        &ann,
        r#"{"version": 1, "parts": {"shine": {"role": "shading"}}}"#,
    )
    .unwrap();
    let (with, without) = (dir.join("with.png"), dir.join("without.png"));
    assert!(clipflip(&[
        "sketch",
        svg.to_str().unwrap(),
        "-o",
        with.to_str().unwrap()
    ])
    .status
    .success());
    let o = clipflip(&[
        "sketch",
        svg.to_str().unwrap(),
        "-a",
        ann.to_str().unwrap(),
        "-o",
        without.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let centre = |p: &Path| {
        let (w, _, px) = grey(p);
        // The shine's outline passes through the image centre's row, a quarter in.
        (0..w)
            .filter(|&x| px[(w / 2 * w + x) as usize] < 128)
            .count()
    };
    assert!(
        centre(&with) > centre(&without),
        "the shading outline is gone"
    );
}

#[test]
fn bad_sketch_input_is_named() {
    let dir = temp_dir("sketch-bad");
    let bad = dir.join("bad.svg");
    std::fs::write(&bad, "<svg").unwrap();
    let out = dir.join("s.png");
    assert_bad_input(
        &clipflip(&["sketch", bad.to_str().unwrap(), "-o", out.to_str().unwrap()]),
        "bad.svg",
    );
    let svg = fixture("benchmark/jet_top/clipart.svg");
    assert_bad_input(
        &clipflip(&[
            "sketch",
            svg.to_str().unwrap(),
            "-o",
            dir.join("s.jpg").to_str().unwrap(),
        ]),
        "s.jpg",
    );
    assert_bad_input(
        &clipflip(&[
            "sketch",
            svg.to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
            "--size",
            "0",
        ]),
        "size",
    );
    assert!(!out.exists());
}
