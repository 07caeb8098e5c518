//! Guide files: every format, both frames, the silhouette mask, the report per part.

mod common;

use clipflip_geom::{Frame, Point, View, P3, V3};
use clipflip_guide::format::{read_shape, write_ply_mesh, write_ply_points};
use clipflip_guide::mesh::unit_cube;
use clipflip_guide::{
    guide, part_counts, Error, Format, Guide, GuideFrame, GuideOptions, GuideSample, GuideSource,
    Mesh, Shape,
};
use common::*;

const SQUARE: &str = r##"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100">
  <rect id="body" x="0" y="0" width="100" height="100" fill="#888"/>
</svg>"##;

/// The unit cube scaled by 60 and moved to `X, −Y ∈ [20, 80]`, `Z ∈ [−30, 30]`: in the
/// world frame it projects inside the square clipart seen from the front.
fn world_cube() -> Mesh {
    let mut m = unit_cube();
    for p in &mut m.positions {
        *p = P3::new(20.0 + 60.0 * p.x, -80.0 + 60.0 * p.y, -30.0 + 60.0 * p.z);
    }
    m
}

fn file_guide(name: &str, bytes: &[u8], frame: GuideFrame) -> Result<Guide, Error> {
    let c = clipart(SQUARE);
    let s = structure(&c, "{}");
    guide(
        &GuideSource::File {
            name,
            bytes,
            format: None,
            frame,
        },
        &c,
        &s,
        &GuideOptions::default(),
    )
}

/// Fraction of samples on each face of the world cube, and the mean point.
fn stats(g: &Guide) -> ([f64; 6], P3) {
    let mut faces = [0.0; 6];
    let mut mean = V3::zeros();
    for s in &g.samples {
        let p = s.p;
        let n = s.n.expect("mesh samples have normals");
        let k = match (n.x.round() as i32, n.y.round() as i32, n.z.round() as i32) {
            (-1, 0, 0) => 0,
            (1, 0, 0) => 1,
            (0, -1, 0) => 2,
            (0, 1, 0) => 3,
            (0, 0, -1) => 4,
            (0, 0, 1) => 5,
            other => panic!("normal {other:?} is not a cube face's"),
        };
        // The normal points out of the cube centre (50, −50, 0).
        assert!(n.dot(&(p - P3::new(50.0, -50.0, 0.0))) > 0.0);
        faces[k] += 1.0;
        mean += p.coords;
    }
    let n = g.samples.len() as f64;
    (faces.map(|f| f / n), P3::from(mean / n))
}

#[test]
fn a_cube_in_every_format_gives_the_same_samples() {
    let m = world_cube();
    let files: Vec<(&str, Vec<u8>)> = vec![
        ("cube.obj", obj(&m)),
        ("cube.ply", ply_ascii(&m)),
        ("cube_binary.ply", write_ply_mesh(&m)),
        ("cube.stl", stl_ascii(&m)),
        ("cube_binary.stl", stl_binary(&m)),
        ("cube.off", off(&m)),
        ("cube.glb", glb(&m, [0.0; 3])),
        ("cube.gltf", gltf_embedded(&m, [0.0; 3])),
    ];
    let reference = file_guide("cube.obj", &obj(&m), GuideFrame::World).unwrap();
    let (ref_faces, ref_mean) = stats(&reference);
    // 6 · 3600 units² of surface on a 10 000 units² silhouette at 4000 per silhouette.
    assert_eq!(reference.samples.len(), 8640);
    for (name, bytes) in &files {
        for named in [*name, "guide"] {
            let g = file_guide(named, bytes, GuideFrame::World)
                .unwrap_or_else(|e| panic!("{name} (as `{named}`): {e}"));
            assert_eq!(g.samples.len(), reference.samples.len(), "{name}");
            assert_eq!(g.dropped, 0, "{name}");
            let (faces, mean) = stats(&g);
            for k in 0..6 {
                // Binomial noise on 8640 samples: σ ≈ 0.004.
                assert!(
                    (faces[k] - 1.0 / 6.0).abs() < 0.02,
                    "{name} face {k}: {}",
                    faces[k]
                );
                assert!((faces[k] - ref_faces[k]).abs() < 0.025, "{name} face {k}");
            }
            assert!(
                (mean - ref_mean).norm() < 1.5,
                "{name}: mean {mean} vs {ref_mean}"
            );
            assert!(
                (mean - P3::new(50.0, -50.0, 0.0)).norm() < 1.5,
                "{name}: {mean}"
            );
        }
    }
}

#[test]
fn the_same_seed_repeats_and_density_follows_the_silhouette() {
    let m = world_cube();
    let a = file_guide("c.obj", &obj(&m), GuideFrame::World).unwrap();
    let b = file_guide("c.obj", &obj(&m), GuideFrame::World).unwrap();
    assert_eq!(a, b);
    // A clipart twice as large, with the cube twice as large: the same sample count.
    let big = clipart(
        &SQUARE
            .replace("0 0 100 100", "0 0 200 200")
            .replace("100", "200"),
    );
    let s = structure(&big, "{}");
    let mut m2 = m.clone();
    m2.positions
        .iter_mut()
        .for_each(|p| *p = P3::from(p.coords * 2.0));
    let bytes = obj(&m2);
    let g = guide(
        &GuideSource::File {
            name: "c.obj",
            bytes: &bytes,
            format: None,
            frame: GuideFrame::World,
        },
        &big,
        &s,
        &GuideOptions::default(),
    )
    .unwrap();
    assert_eq!(g.samples.len(), a.samples.len());
}

#[test]
fn world_frame_rotates_into_the_input_view() {
    // Seen from the top, view (u, v, w) = (X, −Z, Y): a box at X ∈ [20, 80],
    // Z ∈ [20, 80] (so v ∈ [−80, −20], y ∈ [20, 80]) and Y ∈ [0, 10].
    let mut m = unit_cube();
    for p in &mut m.positions {
        *p = P3::new(20.0 + 60.0 * p.x, 10.0 * p.y, 20.0 + 60.0 * p.z);
    }
    let c = clipart(SQUARE);
    let s = structure(&c, r#"{"view": "top"}"#);
    let bytes = obj(&m);
    let g = guide(
        &GuideSource::File {
            name: "b.obj",
            bytes: &bytes,
            format: None,
            frame: GuideFrame::World,
        },
        &c,
        &s,
        &GuideOptions::default(),
    )
    .unwrap();
    let f = Frame::new(View::Top, 0.0);
    for smp in &g.samples {
        let world = f.to_world(smp.p);
        assert!((-1e-9..=10.0 + 1e-9).contains(&world.y), "{world}");
        assert!((smp.p.z - world.y).abs() < 1e-9);
        let svg = Frame::view_to_svg(&smp.p);
        assert!((20.0 - 1e-9..=80.0 + 1e-9).contains(&svg.y));
    }
    // The top face (world +Y) faces the viewer (+w).
    let top = g.samples.iter().filter(|s| s.n.unwrap().z > 0.9).count();
    assert!(top > 0);
}

#[test]
fn fit_frame_matches_the_silhouette_box_and_centres_the_depth() {
    // A clipart whose silhouette is the box x ∈ [10, 70], y ∈ [20, 50].
    let c = clipart(
        r##"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100">
        <rect id="a" x="10" y="20" width="60" height="30" fill="#888"/></svg>"##,
    );
    let s = structure(&c, "{}");
    // A tiny box, far away, of the same 2:1 aspect: X 2 long, Y 1, Z 0.5.
    let mut m = unit_cube();
    for p in &mut m.positions {
        *p = P3::new(1000.0 + 2.0 * p.x, -7.0 + p.y, 300.0 + 0.5 * p.z);
    }
    let bytes = write_ply_mesh(&m);
    let g = guide(
        &GuideSource::File {
            name: "tiny.ply",
            bytes: &bytes,
            format: None,
            frame: GuideFrame::Fit,
        },
        &c,
        &s,
        &GuideOptions::default(),
    )
    .unwrap();
    let (mut lo, mut hi) = (
        P3::new(f64::MAX, f64::MAX, f64::MAX),
        P3::new(f64::MIN, f64::MIN, f64::MIN),
    );
    for smp in &g.samples {
        lo = lo.inf(&smp.p);
        hi = hi.sup(&smp.p);
    }
    // u ∈ [10, 70], v ∈ [−50, −20], w ∈ ±7.5 (scale 30), within sampling slack.
    let close = |a: f64, b: f64| (a - b).abs() < 0.5;
    assert!(close(lo.x, 10.0) && close(hi.x, 70.0), "{lo} {hi}");
    assert!(close(lo.y, -50.0) && close(hi.y, -20.0), "{lo} {hi}");
    assert!(close(lo.z, -7.5) && close(hi.z, 7.5), "{lo} {hi}");
    assert_eq!(g.dropped, 0, "samples on the outline are kept");
}

#[test]
fn the_mask_drops_samples_outside_the_geometry_parts() {
    // Two squares; the right one is shading, so only the left one is the silhouette.
    let c = clipart(
        r##"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100">
        <rect id="left" x="0" y="0" width="50" height="50" fill="#888"/>
        <rect id="shine" x="50" y="0" width="50" height="50" fill="#fff"/></svg>"##,
    );
    let s = structure(&c, r#"{"parts": {"shine": {"role": "shading"}}}"#);
    // A cloud on a 10×10 grid over x, y ∈ [0, 100): 25 inside `left`.
    let samples: Vec<GuideSample> = (0..100)
        .map(|k| GuideSample {
            p: Frame::svg_to_view(
                Point::new(5.0 + 10.0 * (k % 10) as f64, 5.0 + 10.0 * (k / 10) as f64),
                1.0,
            ),
            n: None,
        })
        .collect();
    let bytes = write_ply_points(&samples);
    let opts = GuideOptions::default();
    let g = guide(
        &GuideSource::File {
            name: "cloud.ply",
            bytes: &bytes,
            format: None,
            frame: GuideFrame::World,
        },
        &c,
        &s,
        &opts,
    )
    .unwrap();
    assert_eq!(g.samples.len(), 25);
    assert_eq!(g.dropped, 75);
    assert!(g
        .samples
        .iter()
        .all(|s| s.p.x < 50.0 && s.p.y > -50.0 && s.n.is_none()));
    let counts = part_counts(&g, &c, &s);
    assert_eq!(counts.len(), 1, "shading parts are not reported");
    assert_eq!((counts[0].id.as_str(), counts[0].samples), ("left", 25));
    // Without the mask everything stays.
    let all = guide(
        &GuideSource::File {
            name: "cloud.ply",
            bytes: &bytes,
            format: None,
            frame: GuideFrame::World,
        },
        &c,
        &s,
        &GuideOptions {
            mask: false,
            ..opts.clone()
        },
    )
    .unwrap();
    assert_eq!((all.samples.len(), all.dropped), (100, 0));
    // A cloud entirely outside is an error that says so.
    let far: Vec<GuideSample> = samples
        .iter()
        .map(|s| GuideSample {
            p: s.p + V3::new(500.0, 0.0, 0.0),
            n: None,
        })
        .collect();
    let bytes = write_ply_points(&far);
    let e = guide(
        &GuideSource::File {
            name: "far.ply",
            bytes: &bytes,
            format: None,
            frame: GuideFrame::World,
        },
        &c,
        &s,
        &opts,
    )
    .unwrap_err();
    assert_eq!(e, Error::AllMasked { dropped: 100 });
    assert!(e.to_string().contains("--guide-frame"));
}

#[test]
fn saved_guides_read_back_as_the_same_samples() {
    let c = clipart(SQUARE);
    let s = structure(&c, r#"{"view": "right", "roll": 30}"#);
    let m = world_cube();
    let bytes = obj(&m);
    let src = GuideSource::File {
        name: "c.obj",
        bytes: &bytes,
        format: None,
        frame: GuideFrame::Fit,
    };
    let g = guide(&src, &c, &s, &GuideOptions::default()).unwrap();
    let ply = g.to_ply(&s.frame());
    let back = guide(
        &GuideSource::File {
            name: "saved.ply",
            bytes: &ply,
            format: None,
            frame: GuideFrame::World,
        },
        &c,
        &s,
        &GuideOptions::default(),
    )
    .unwrap();
    assert_eq!(back.samples.len(), g.samples.len());
    for (a, b) in g.samples.iter().zip(&back.samples) {
        assert!((a.p - b.p).norm() < 1e-3, "{} {}", a.p, b.p);
        assert!((a.n.unwrap() - b.n.unwrap()).norm() < 1e-5);
    }
}

#[test]
fn gltf_node_transforms_apply() {
    let m = world_cube();
    let shape = read_shape("moved.glb", &glb(&m, [5.0, 0.0, 0.0]), None).unwrap();
    let Shape::Mesh(moved) = shape else {
        panic!("a mesh")
    };
    let min_x = moved.positions.iter().map(|p| p.x).fold(f64::MAX, f64::min);
    assert!((min_x - 25.0).abs() < 1e-4);
}

#[test]
fn point_clouds_keep_their_normals_in_every_text_format() {
    let obj_cloud = b"v 1 2 3\nv 4 5 6\nvn 0 0 2\nvn 0 1 0\n";
    let Shape::Points(c) = read_shape("p.obj", obj_cloud, None).unwrap() else {
        panic!()
    };
    assert_eq!(
        c.points,
        vec![P3::new(1.0, 2.0, 3.0), P3::new(4.0, 5.0, 6.0)]
    );
    assert_eq!(c.normals.unwrap()[0], V3::new(0.0, 0.0, 1.0), "normalised");
    let off_cloud = b"OFF\n2 0 0\n1 2 3\n4 5 6\n";
    let Shape::Points(c) = read_shape("p.off", off_cloud, None).unwrap() else {
        panic!()
    };
    assert_eq!(c.points.len(), 2);
    assert!(c.normals.is_none());
    assert_eq!(Format::detect("noext", off_cloud), Some(Format::Off));
}

#[test]
fn bad_files_are_errors_that_name_the_file() {
    let cases: Vec<(&str, &[u8])> = vec![
        ("empty.obj", b""),
        ("junk.ply", b"ply\nformat nonsense\n"),
        ("mystery.xyz", b"\x00\x01\x02"),
        ("short.off", b"OFF\n3 1 0\n0 0 0\n1 0 0\n"),
        (
            "badindex.off",
            b"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n",
        ),
        ("nan.obj", b"v 0 0 0\nv 1 0 nan\nv 0 1 0\nf 1 2 3\n"),
        (
            "trunc.stl",
            b"solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0\n",
        ),
        (
            "ext.gltf",
            br#"{"asset":{"version":"2.0"},"buffers":[{"byteLength":12,"uri":"a.bin"}]}"#,
        ),
    ];
    for (name, bytes) in cases {
        let e = read_shape(name, bytes, None).expect_err(name);
        assert!(e.to_string().contains(name), "{name}: {e}");
    }
}
