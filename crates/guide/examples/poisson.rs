//! The Poisson reconstruction's targets, measured: 20k oriented points of a sphere and of
//! a box on the default 128³ grid; prints the time, the components, the Euler
//! characteristic and the mean surface error as a fraction of the object's size.
//!
//! `cargo run --release -p clipflip-guide --example poisson [PLY]`: with a PLY of
//! oriented points (x y z nx ny nz), reconstructs that instead and prints its time.

use std::collections::HashSet;
use std::time::Instant;

use clipflip_geom::{P3, V3};
use clipflip_guide::format::read_shape;
use clipflip_guide::mesh::{unit_cube, uv_sphere, Mesh};
use clipflip_guide::poisson::{components, reconstruct, PoissonOptions};
use clipflip_guide::{GuideSample, Shape};

fn euler(m: &Mesh) -> i64 {
    let mut edges = HashSet::new();
    for t in &m.triangles {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            edges.insert((a.min(b), a.max(b)));
        }
    }
    m.positions.len() as i64 - edges.len() as i64 + m.triangles.len() as i64
}

fn run(name: &str, samples: &[GuideSample], size: f64, dist: impl Fn(&P3) -> f64) {
    let opts = PoissonOptions::default();
    let mut times = Vec::new();
    let mut mesh = Mesh::default();
    for _ in 0..5 {
        let t = Instant::now();
        mesh = reconstruct(samples, &opts).expect("reconstruction");
        times.push(t.elapsed().as_secs_f64());
    }
    times.sort_by(f64::total_cmp);
    let err = mesh.positions.iter().map(&dist).sum::<f64>() / mesh.positions.len() as f64;
    println!(
        "{name}: {} points, grid {}³: median {:.3} s; {} vertices, {} triangles, {} component(s), closed {}, Euler characteristic {}, mean error {:.4} % of size",
        samples.len(),
        opts.grid,
        times[2],
        mesh.positions.len(),
        mesh.triangles.len(),
        components(&mesh).0,
        mesh.is_closed(),
        euler(&mesh),
        100.0 * err / size
    );
}

fn main() {
    if let Some(path) = std::env::args().nth(1) {
        let bytes = std::fs::read(&path).expect("readable file");
        let Shape::Points(c) = read_shape(&path, &bytes, None).expect("a point cloud") else {
            panic!("{path} is a mesh, not a point cloud");
        };
        run(&path, &c.samples(), 1.0, |_| 0.0);
        return;
    }
    let r = 10.0;
    let sphere = uv_sphere(P3::origin(), r, 64, 128).sample(20_000, 1);
    run("sphere r = 10", &sphere, 2.0 * r, |p| {
        (p.coords.norm() - r).abs()
    });
    let mut cube = unit_cube();
    cube.positions
        .iter_mut()
        .for_each(|p| *p = P3::new(p.x * 4.0, p.y * 2.0, p.z));
    let samples = cube.sample(20_000, 2);
    run("box 4 × 2 × 1", &samples, 4.0, |p| {
        let q = V3::new(
            (p.x - 2.0).abs() - 2.0,
            (p.y - 1.0).abs() - 1.0,
            (p.z - 0.5).abs() - 0.5,
        );
        V3::new(q.x.max(0.0), q.y.max(0.0), q.z.max(0.0)).norm() + q.max().min(0.0).abs()
    });
}
