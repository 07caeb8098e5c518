//! Lun et al. multi-view maps: rendered here from known meshes, fused back, measured.

mod common;

use clipflip_geom::{P3, V3};
use clipflip_guide::maps::{decode_map, fuse, render_map, MapOptions};
use clipflip_guide::mesh::{unit_cube, uv_sphere};
use clipflip_guide::{guide, Error, GuideFrame, GuideOptions, GuideSource, Mesh};
use common::*;

/// 14 cameras at radius 2.5: the 6 axis directions (±Y exercises the up-vector rule)
/// and the 8 cube diagonals.
fn views() -> (Vec<P3>, Vec<u8>) {
    let mut eyes = Vec::new();
    for a in 0..3 {
        for s in [1.0, -1.0] {
            let mut v = V3::zeros();
            v[a] = 2.5 * s;
            eyes.push(P3::from(v));
        }
    }
    for k in 0..8 {
        let v = V3::new(
            if k & 1 == 0 { 1.0 } else { -1.0 },
            if k & 2 == 0 { 1.0 } else { -1.0 },
            if k & 4 == 0 { 1.0 } else { -1.0 },
        );
        eyes.push(P3::from(v.normalize() * 2.5));
    }
    let mut off = format!("OFF\n{} 0 0\n", eyes.len());
    for e in &eyes {
        off.push_str(&format!("{} {} {}\n", e.x, e.y, e.z));
    }
    (eyes, off.into_bytes())
}

fn render_all(mesh: &Mesh, size: usize) -> (Vec<(String, Vec<u8>)>, Vec<u8>) {
    let (eyes, off) = views();
    let maps = eyes
        .iter()
        .enumerate()
        .map(|(k, &e)| {
            (
                format!("shape-dn14--{k}.png"),
                render_map(mesh, e, size, &MapOptions::default()),
            )
        })
        .collect();
    (maps, off)
}

/// A box of half-sizes `h` about the origin.
fn box_mesh(h: V3) -> Mesh {
    let mut m = unit_cube();
    for p in &mut m.positions {
        *p = P3::new(
            (2.0 * p.x - 1.0) * h.x,
            (2.0 * p.y - 1.0) * h.y,
            (2.0 * p.z - 1.0) * h.z,
        );
    }
    m
}

fn box_distance(p: &P3, h: V3) -> f64 {
    let q = V3::new(p.x.abs() - h.x, p.y.abs() - h.y, p.z.abs() - h.z);
    let out = V3::new(q.x.max(0.0), q.y.max(0.0), q.z.max(0.0)).norm();
    out + q.max().min(0.0).abs()
}

/// Mean distance from each of `b` to its nearest point of `a` (brute force).
fn mean_nearest(a: &[P3], b: &[P3]) -> f64 {
    b.iter()
        .map(|q| {
            a.iter()
                .map(|p| (p - q).norm_squared())
                .fold(f64::MAX, f64::min)
                .sqrt()
        })
        .sum::<f64>()
        / b.len() as f64
}

#[test]
fn fused_box_maps_are_within_a_pixel_of_the_box() {
    let h = V3::new(0.6, 0.4, 0.3);
    let mesh = box_mesh(h);
    let (maps, off) = render_all(&mesh, 128);
    let cloud = fuse(&maps, &off, &MapOptions::default()).unwrap();
    let normals = cloud.normals.as_ref().unwrap();
    // Thinned to about one point per pixel² of surface (4.32 / 0.039² ≈ 2800).
    assert!(cloud.points.len() > 2000, "{}", cloud.points.len());
    // Pixel size: 5 / 128 ≈ 0.039.
    let pixel = 5.0 / 128.0;
    let to_mesh =
        cloud.points.iter().map(|p| box_distance(p, h)).sum::<f64>() / cloud.points.len() as f64;
    let truth: Vec<P3> = mesh.sample(3000, 9).into_iter().map(|s| s.p).collect();
    let sub: Vec<P3> = cloud.points.iter().step_by(3).copied().collect();
    let to_cloud = mean_nearest(&sub, &truth);
    let chamfer = to_mesh + to_cloud;
    println!("box maps 128²: {} points, to mesh {to_mesh:.5}, to cloud {to_cloud:.5}, Chamfer {chamfer:.5} (pixel {pixel:.4})", cloud.points.len());
    assert!(to_mesh < 0.01 * pixel + 1e-3, "points to mesh {to_mesh}");
    assert!(
        chamfer < pixel,
        "Chamfer {chamfer} (to mesh {to_mesh}, to cloud {to_cloud})"
    );
    // Normals are outward: they point along the face a point lies on.
    let outward = cloud
        .points
        .iter()
        .zip(normals)
        .filter(|(p, n)| n.dot(&p.coords) > 0.0)
        .count();
    assert!(outward as f64 > 0.99 * cloud.points.len() as f64);
}

#[test]
fn fused_sphere_maps_are_within_a_pixel_of_the_sphere() {
    let mesh = uv_sphere(P3::origin(), 0.8, 48, 96);
    let (maps, off) = render_all(&mesh, 128);
    let cloud = fuse(&maps, &off, &MapOptions::default()).unwrap();
    let err = cloud
        .points
        .iter()
        .map(|p| (p.coords.norm() - 0.8).abs())
        .sum::<f64>()
        / cloud.points.len() as f64;
    println!(
        "sphere maps 128²: {} points, mean radial error {err:.5}",
        cloud.points.len()
    );
    // The mesh is a polygon approximation (sagitta ≈ 0.8 (1 − cos(π/96)) ≈ 4e-4).
    assert!(err < 2e-3, "mean radial error {err}");
    let n = cloud.normals.unwrap();
    let cos = cloud
        .points
        .iter()
        .zip(&n)
        .map(|(p, n)| n.dot(&p.coords.normalize()))
        .sum::<f64>()
        / n.len() as f64;
    assert!(
        cos > 0.99,
        "normals agree with the sphere's: mean cos {cos}"
    );
}

#[test]
fn maps_are_matched_to_views_by_the_number_in_their_name() {
    let mesh = box_mesh(V3::new(0.6, 0.4, 0.3));
    let (mut maps, off) = render_all(&mesh, 64);
    let a = fuse(&maps, &off, &MapOptions::default()).unwrap();
    maps.reverse();
    let b = fuse(&maps, &off, &MapOptions::default()).unwrap();
    assert_eq!(a.points.len(), b.points.len());
}

#[test]
fn a_maps_guide_is_fitted_to_the_clipart_and_masked() {
    // The box seen from the front is 1.2 × 0.8; the clipart is a 60 × 40 rectangle.
    let c = clipart(
        r##"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100">
        <rect id="body" x="20" y="30" width="60" height="40" fill="#888"/></svg>"##,
    );
    let s = structure(&c, "{}");
    let (maps, off) = render_all(&box_mesh(V3::new(0.6, 0.4, 0.3)), 128);
    let g = guide(
        &GuideSource::Maps {
            maps: &maps,
            views: &off,
            frame: GuideFrame::Fit,
        },
        &c,
        &s,
        &GuideOptions::default(),
    )
    .unwrap();
    assert!(g.samples.len() > 2000);
    // Depth ±15 (0.3 × 50), centred.
    let (lo, hi) = g.samples.iter().fold((f64::MAX, f64::MIN), |(l, h), s| {
        (l.min(s.p.z), h.max(s.p.z))
    });
    assert!(
        (lo + 15.0).abs() < 1.5 && (hi - 15.0).abs() < 1.5,
        "{lo} {hi}"
    );
    assert!(g.dropped < g.samples.len() / 50, "dropped {}", g.dropped);
}

#[test]
fn bad_maps_are_errors_that_name_the_map() {
    let (eyes, off) = views();
    // An 8-bit PNG.
    let mut png8 = Vec::new();
    {
        let mut e = png::Encoder::new(&mut png8, 2, 2);
        e.set_color(png::ColorType::Rgba);
        e.set_depth(png::BitDepth::Eight);
        e.write_header()
            .unwrap()
            .write_image_data(&[0u8; 16])
            .unwrap();
    }
    let e = decode_map("eight.png", &png8).unwrap_err();
    assert!(
        matches!(e, Error::Map { .. })
            && e.to_string().contains("eight.png")
            && e.to_string().contains("16-bit"),
        "{e}"
    );
    let e = decode_map("junk.png", b"not a png").unwrap_err();
    assert!(e.to_string().contains("junk.png"));
    // Sizes must agree.
    let mesh = box_mesh(V3::new(0.5, 0.5, 0.5));
    let maps = vec![
        (
            "m-0.png".to_string(),
            render_map(&mesh, eyes[0], 32, &MapOptions::default()),
        ),
        (
            "m-1.png".to_string(),
            render_map(&mesh, eyes[1], 16, &MapOptions::default()),
        ),
    ];
    let e = fuse(&maps, &off, &MapOptions::default()).unwrap_err();
    assert!(e.to_string().contains("m-1.png"), "{e}");
    // More maps than cameras.
    let maps = vec![(
        "m-20.png".to_string(),
        render_map(&mesh, eyes[0], 16, &MapOptions::default()),
    )];
    let e = fuse(&maps, &off, &MapOptions::default()).unwrap_err();
    assert!(
        e.to_string().contains("m-20.png") && e.to_string().contains("14 cameras"),
        "{e}"
    );
    // A camera at the origin.
    let e = fuse(&maps, b"OFF\n1 0 0\n0 0 0\n", &MapOptions::default()).unwrap_err();
    assert!(matches!(e, Error::Views { .. }), "{e}");
}
