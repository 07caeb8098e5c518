//! The noisy guide: a point cloud like a learned single-view reconstruction
//! (`shared/benchmark/README.md`): surface samples jittered along their normal, two
//! blobs of surface missing, a few outliers, normals kept.
//!
//! The parameters were measured on the public cases (their boxes make the distance to
//! the truth exact): the jitter along the normal has a standard deviation of 1.15–1.17
//! units on 84–86-unit models, the outliers fill the bounding box grown by 5% of its
//! largest side, and the missing blobs are about a tenth of the size across.

use std::fmt::Write as _;

use crate::assembly::{Assembly, Vec3};
use clipflip_geom::Rng;

/// How a noisy guide is made; sizes are fractions of the truth's largest side.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NoisyGuideOptions {
    /// Surface samples before the blobs are cut out; default 20,000.
    pub samples: usize,
    /// Standard deviation of the jitter along the normal; default 0.0137 (1.17 of 86).
    pub jitter: f64,
    /// Missing blobs (balls around surface points); default 2.
    pub blobs: usize,
    /// Their radius; default 0.12.
    pub blob_radius: f64,
    /// Outliers as a fraction of `samples`; default 0.03.
    pub outliers: f64,
    /// Margin of the box the outliers fill; default 0.05.
    pub outlier_margin: f64,
}

impl Default for NoisyGuideOptions {
    fn default() -> NoisyGuideOptions {
        NoisyGuideOptions {
            samples: 20_000,
            jitter: 0.0137,
            blobs: 2,
            blob_radius: 0.12,
            outliers: 0.03,
            outlier_margin: 0.05,
        }
    }
}

/// The noisy guide of `truth` as an ASCII PLY (x y z nx ny nz, world frame).
pub fn noisy_guide(truth: &Assembly, o: &NoisyGuideOptions, seed: u64) -> String {
    let mut rng = Rng::new(seed);
    let bbox = truth.bbox();
    let size = bbox.extent();
    // Area-weighted triangle sampling.
    let tris: Vec<[Vec3; 3]> = truth
        .solids
        .iter()
        .flat_map(|s| {
            s.triangles
                .iter()
                .map(|t| t.map(|i| truth.vertices[i as usize]))
        })
        .collect();
    let mut cumulative = Vec::with_capacity(tris.len());
    let mut total = 0.0;
    for t in &tris {
        total += area(t);
        cumulative.push(total);
    }
    let mut points: Vec<(Vec3, Vec3)> = Vec::with_capacity(o.samples);
    for _ in 0..o.samples {
        let r = rng.unit() * total;
        let i = cumulative.partition_point(|&c| c <= r).min(tris.len() - 1);
        let [a, b, c] = tris[i];
        let (mut u, mut v) = (rng.unit(), rng.unit());
        if u + v > 1.0 {
            (u, v) = (1.0 - u, 1.0 - v);
        }
        let n = normal(&tris[i]);
        let j = rng.gaussian() * o.jitter * size;
        let p = [0, 1, 2].map(|k| a[k] + u * (b[k] - a[k]) + v * (c[k] - a[k]) + j * n[k]);
        points.push((p, n));
    }
    let centres: Vec<Vec3> = (0..o.blobs)
        .map(|_| points[index(&mut rng, points.len())].0)
        .collect();
    let radius = o.blob_radius * size;
    points.retain(|(p, _)| centres.iter().all(|c| dist2(*p, *c) > radius * radius));
    let margin = o.outlier_margin * size;
    for _ in 0..(o.outliers * o.samples as f64).round() as usize {
        let p = [0, 1, 2].map(|k| rng.range(bbox.min[k] - margin, bbox.max[k] + margin));
        points.push((p, rng.unit_vector()));
    }
    // Shuffle (Fisher–Yates) so that outliers are not all at the end.
    for i in (1..points.len()).rev() {
        let j = index(&mut rng, i + 1);
        points.swap(i, j);
    }
    let mut s = format!(
        "ply\nformat ascii 1.0\nelement vertex {}\nproperty float x\nproperty float y\nproperty float z\nproperty float nx\nproperty float ny\nproperty float nz\nend_header\n",
        points.len()
    );
    for (p, n) in &points {
        let _ = writeln!(
            s,
            "{:.4} {:.4} {:.4} {:.4} {:.4} {:.4}",
            p[0],
            p[1],
            p[2],
            n[0] + 0.0,
            n[1] + 0.0,
            n[2] + 0.0
        );
    }
    s
}

fn sub(a: Vec3, b: Vec3) -> Vec3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn cross(a: Vec3, b: Vec3) -> Vec3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn area(t: &[Vec3; 3]) -> f64 {
    let c = cross(sub(t[1], t[0]), sub(t[2], t[0]));
    0.5 * (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt()
}

fn normal(t: &[Vec3; 3]) -> Vec3 {
    let c = cross(sub(t[1], t[0]), sub(t[2], t[0]));
    let l = (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt().max(1e-300);
    c.map(|x| x / l)
}

fn dist2(a: Vec3, b: Vec3) -> f64 {
    let d = sub(a, b);
    d[0] * d[0] + d[1] * d[1] + d[2] * d[2]
}

/// A uniform index in `0..n` (`n > 0`) drawn as `⌊unit · n⌋`, not by
/// [`Rng::below`]'s multiply-shift: the checked-in noisy guides were generated this way,
/// and regenerating them must give the same files.
fn index(rng: &mut Rng, n: usize) -> usize {
    (rng.unit() * n as f64) as usize % n.max(1)
}
