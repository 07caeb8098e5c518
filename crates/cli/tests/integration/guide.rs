//! `clipflip guide`: guide files, maps and the rules guide, written out.

use std::path::Path;

use clipflip_geom::{P3, V3};
use clipflip_guide::maps::{render_map, MapOptions};
use clipflip_guide::mesh::unit_cube;

use crate::util::*;

const CASES: [&str; 4] = [
    "kitchen_chair_front",
    "park_bench_front",
    "jet_top",
    "van_right",
];

/// The per-part lines of `--report` output: `(id, samples)`.
fn report_lines(out: &str) -> Vec<(String, usize)> {
    out.lines()
        .filter(|l| l.starts_with("  "))
        .filter_map(|l| {
            let mut it = l.split_whitespace();
            Some((it.next()?.to_string(), it.next()?.parse().ok()?))
        })
        .collect()
}

/// Reads the vertex count of a PLY header.
fn ply_vertices(path: &Path) -> usize {
    let bytes = std::fs::read(path).unwrap();
    let text = String::from_utf8_lossy(&bytes[..bytes.len().min(400)]).into_owned();
    assert!(text.starts_with("ply\n"), "{}", path.display());
    text.lines()
        .find_map(|l| l.strip_prefix("element vertex "))
        .and_then(|n| n.trim().parse().ok())
        .unwrap()
}

#[test]
fn samples_per_part_for_the_benchmark_guides() {
    let dir = temp_dir("guide-report");
    for case in CASES {
        let d = fixture(&format!("benchmark/{case}"));
        for g in ["guide_exact.obj", "guide_noisy.ply"] {
            let out = dir.join(format!("{case}-{g}.ply"));
            let o = clipflip(&[
                "guide",
                d.join("clipart.svg").to_str().unwrap(),
                "-a",
                d.join("annotations.json").to_str().unwrap(),
                "--guide",
                d.join(g).to_str().unwrap(),
                "--guide-frame",
                "world",
                "-o",
                out.to_str().unwrap(),
                "--report",
            ]);
            let text = stdout(&o);
            assert!(o.status.success(), "{case} {g}: {}", stderr(&o));
            println!("{case} / {g}:\n{text}");
            let parts = report_lines(&text);
            assert!(!parts.is_empty(), "{text}");
            for (id, n) in &parts {
                assert!(*n > 0, "{case} {g}: part {id} got no samples");
            }
            let kept: usize = text.split_whitespace().next().unwrap().parse().unwrap();
            assert_eq!(ply_vertices(&out), kept);
            // The noisy guide has 3% outliers: some fall outside; the exact one projects
            // inside (its walls onto the outline) up to sampling on the outline.
            let dropped: usize = text
                .split(", ")
                .nth(1)
                .unwrap()
                .split_whitespace()
                .next()
                .unwrap()
                .parse()
                .unwrap();
            if g == "guide_exact.obj" {
                assert!(dropped * 100 <= kept, "{case}: dropped {dropped} of {kept}");
            } else {
                assert!(
                    dropped > 0,
                    "{case}: the outliers of the noisy guide are masked"
                );
            }
        }
    }
}

#[test]
fn the_builtin_guide_gives_every_part_samples() {
    let dir = temp_dir("guide-builtin");
    for case in CASES {
        let d = fixture(&format!("benchmark/{case}"));
        let out = dir.join(format!("{case}.ply"));
        let o = clipflip(&[
            "guide",
            d.join("clipart.svg").to_str().unwrap(),
            "-a",
            d.join("annotations.json").to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
            "--report",
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
        for (id, n) in report_lines(&stdout(&o)) {
            assert!(n > 50, "{case}: {id} has {n} builtin samples");
        }
    }
    // Real clipart too.
    for svg in ["twemoji/1fa91.svg", "openmoji/1F697.svg"] {
        let out = dir.join("corpus.obj");
        let o = clipflip(&[
            "guide",
            fixture(&format!("corpus/{svg}")).to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{svg}: {}", stderr(&o));
        let text = std::fs::read_to_string(&out).unwrap();
        assert!(
            text.lines().filter(|l| l.starts_with("v ")).count() > 1000,
            "{svg}"
        );
    }
}

fn write_maps(dir: &Path) {
    let mut m = unit_cube();
    for p in &mut m.positions {
        *p = P3::new(1.2 * p.x - 0.6, 0.8 * p.y - 0.4, 0.6 * p.z - 0.3);
    }
    let eyes: Vec<P3> = [
        V3::x(),
        -V3::x(),
        V3::y(),
        -V3::y(),
        V3::z(),
        -V3::z(),
        V3::new(1.0, 1.0, 1.0).normalize(),
        V3::new(-1.0, 1.0, -1.0).normalize(),
    ]
    .iter()
    .map(|v| P3::from(v * 2.5))
    .collect();
    let mut off = format!("OFF\n{} 0 0\n", eyes.len());
    for (k, e) in eyes.iter().enumerate() {
        off.push_str(&format!("{} {} {}\n", e.x, e.y, e.z));
        std::fs::write(
            dir.join(format!("box-dn14--{k}.png")),
            render_map(&m, *e, 96, &MapOptions::default()),
        )
        .unwrap();
    }
    std::fs::write(dir.join("view.off"), off).unwrap();
}

#[test]
fn maps_fuse_into_points_and_a_closed_surface() {
    let dir = temp_dir("guide-maps");
    let maps = dir.join("maps");
    std::fs::create_dir_all(&maps).unwrap();
    write_maps(&maps);
    let points = dir.join("points.ply");
    let o = clipflip(&[
        "guide",
        "--maps",
        maps.to_str().unwrap(),
        "-o",
        points.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(ply_vertices(&points) > 1000);
    let surface = dir.join("surface.obj");
    let o = clipflip(&[
        "guide",
        "--maps",
        maps.to_str().unwrap(),
        "--views",
        maps.join("view.off").to_str().unwrap(),
        "-o",
        surface.to_str().unwrap(),
        "--mesh",
        "--grid",
        "64",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(&surface).unwrap();
    let v: Vec<[f64; 3]> = text
        .lines()
        .filter_map(|l| l.strip_prefix("v "))
        .map(|l| {
            let c: Vec<f64> = l.split_whitespace().map(|s| s.parse().unwrap()).collect();
            [c[0], c[1], c[2]]
        })
        .collect();
    assert!(text.lines().filter(|l| l.starts_with("f ")).count() > 1000);
    // The surface spans the box: x within ±0.6 (a cell or two of rounding).
    let xmax = v.iter().map(|p| p[0]).fold(f64::MIN, f64::max);
    assert!((xmax - 0.6).abs() < 0.06, "{xmax}");
    // Fitted to a clipart and masked.
    let svg = dir.join("box.svg");
    std::fs::write(
        &svg,
        r##"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100"><rect id="box" x="20" y="30" width="60" height="40" fill="#888"/></svg>"##,
    )
    .unwrap();
    let fitted = dir.join("fitted.ply");
    let o = clipflip(&[
        "guide",
        svg.to_str().unwrap(),
        "--maps",
        maps.to_str().unwrap(),
        "-o",
        fitted.to_str().unwrap(),
        "--report",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).contains("samples kept"), "{}", stdout(&o));
}

#[test]
fn bad_guide_input_is_named() {
    let dir = temp_dir("guide-bad");
    let out = dir.join("g.ply");
    let o = clipflip(&[
        "guide",
        "--maps",
        dir.join("nowhere").to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_bad_input(&o, "nowhere");
    let empty = dir.join("empty");
    std::fs::create_dir_all(&empty).unwrap();
    let o = clipflip(&[
        "guide",
        "--maps",
        empty.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_bad_input(&o, "no .png maps");
    let junk = dir.join("junk.stl");
    std::fs::write(&junk, b"solid\nfacet nonsense").unwrap();
    let o = clipflip(&[
        "guide",
        "--guide",
        junk.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_bad_input(&o, "junk.stl");
    let svg = fixture("benchmark/jet_top/clipart.svg");
    let o = clipflip(&[
        "guide",
        svg.to_str().unwrap(),
        "-o",
        dir.join("g.xyz").to_str().unwrap(),
    ]);
    assert_bad_input(&o, "g.xyz");
    // A guide in the wrong frame misses the silhouette entirely.
    let far = dir.join("far.obj");
    std::fs::write(&far, "v 1000 1000 0\nv 1001 1000 0\nv 1000 1001 0\n").unwrap();
    let o = clipflip(&[
        "guide",
        svg.to_str().unwrap(),
        "--guide",
        far.to_str().unwrap(),
        "--guide-frame",
        "world",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_bad_input(&o, "far.obj");
    assert!(!out.exists(), "no output on failure");
    // The input is never overwritten.
    let o = clipflip(&[
        "guide",
        "--guide",
        far.to_str().unwrap(),
        "-o",
        far.to_str().unwrap(),
    ]);
    assert_bad_input(&o, "refusing to overwrite");
}
