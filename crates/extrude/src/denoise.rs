//! Cleaning a noisy oriented point cloud before it guides the layout.
//!
//! A learned reconstruction (or the benchmark's noisy guide) jitters every point along its
//! normal and scatters a few outliers through the volume. Both hurt thin parts most: a
//! 2-unit board whose faces are jittered by ±1 unit looks 4 units thick, and a wall sample
//! pushed 1.5 units sideways lands in the neighbouring part's region. This pass undoes the
//! jitter the way point-set smoothing does (a robust local plane fit along the normal,
//! cf. Alexa et al. 2003, "Computing and rendering point set surfaces", and the bilateral
//! filter of Fleishman et al. 2003): each point moves along its own normal to the mode of
//! the offsets (along that normal) of its neighbours that face the same way, which shrinks
//! the jitter by about √k for k such neighbours. A point with too few neighbours facing its
//! way is an outlier and is dropped.
//!
//! Two choices matter, both measured on the noisy guides:
//! - The neighbourhood is a *cylinder* around the normal (radius `r` across it, `h` along
//!   it), not the k nearest points: at the benchmark's density the 40 nearest points lie
//!   within about 2 units, as close as the jitter is large, so they are the points
//!   jittered the same way and the median barely moves a point.
//! - The offset is the *mode nearest the point* (a mean shift started at 0, kernel width
//!   `b`), not the median: a tail fin 3.75 units below the body's top faces the same way
//!   as that top, and a median over both lands between them.
//!
//! When: the pipeline runs this pass once when it makes a guide from a point cloud
//! (PLY/XYZ without faces, fused depth/normal maps), not for meshes, whose exact samples it
//! would only blur; [`solve`](crate::solve) runs it first when
//! [`SolveOptions::denoise`](crate::SolveOptions::denoise) is set.
//!
//! Parameters (the defaults of [`DenoiseOptions`], on a drawing of size `L`): `r` = `h` =
//! 0.04 `L`, `b` = 0.015 `L`, same-facing within 30°, at least 4 neighbours, 3 passes. `b`
//! is about the benchmark's jitter (σ ≈ 0.0137 of the model's size, see
//! `shared/benchmark/README.md`), `h` about three times it, so the jittered points of one
//! face all count; `r` holds enough same-facing points for the mode to be sharp and stays
//! on one face of a 4-unit leg; 30° keeps the two faces of a thin board (opposite normals)
//! and a box's adjacent faces (90°) apart, so smoothing never pulls one face onto another.
//! Measured on the noisy guides (mean volume IoU of the extrusions, default solve, see
//! `tests/benchmark.rs`): public cases 0.624 raw → 0.828 with 40 nearest neighbours and
//! the median → 0.866 with the cylinder and the mode; our 16 cases 0.764 → 0.921 → 0.935.
//! Cost: about 0.4–0.7 s for 15,000 samples (release build, one core).
//!
//! Limits, stated honestly: on a curved surface the plane fit pulls points inwards by about
//! r²/(2R) for a neighbourhood radius r and a curvature radius R, so the pass is meant for
//! noisy point clouds, not for samples of an exact mesh; two same-facing surfaces closer
//! than about the jitter merge; and points without a normal are kept as they are.

use clipflip_guide::GuideSample;
use kiddo::{ImmutableKdTree, SquaredEuclidean};
use serde::{Deserialize, Serialize};

use crate::Error;

/// Options of [`denoise`]; sizes are fractions of the drawing size `L`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct DenoiseOptions {
    /// Radius of the neighbourhood across the normal (in the tangent plane), as a
    /// fraction of `L`. Default 0.04.
    pub radius: f64,
    /// Neighbours farther than this along the normal are ignored, as a fraction of `L`.
    /// Default 0.04.
    pub height: f64,
    /// Width of the kernel of the mean shift along the normal, as a fraction of `L`.
    /// Default 0.015.
    pub bandwidth: f64,
    /// Normals closer than this cosine face the same way. Default cos 30° ≈ 0.866.
    pub same_facing: f64,
    /// A point with fewer same-facing neighbours than this is an outlier. Default 4.
    pub min_support: usize,
    /// Smoothing passes; 0 leaves the samples as they are. Default 3.
    pub passes: usize,
}

impl Default for DenoiseOptions {
    fn default() -> DenoiseOptions {
        DenoiseOptions {
            radius: 0.04,
            height: 0.04,
            bandwidth: 0.015,
            same_facing: 0.866,
            min_support: 4,
            passes: 3,
        }
    }
}

impl DenoiseOptions {
    pub(crate) fn check(&self) -> Result<(), Error> {
        for (key, v) in [
            ("denoise.radius", self.radius),
            ("denoise.height", self.height),
            ("denoise.bandwidth", self.bandwidth),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(Error::Option {
                    key,
                    message: format!("must be a finite number > 0, got {v}"),
                });
            }
        }
        if !(-1.0..=1.0).contains(&self.same_facing) {
            return Err(Error::Option {
                key: "denoise.same_facing",
                message: format!("must lie in [-1, 1], got {}", self.same_facing),
            });
        }
        Ok(())
    }
}

/// The samples with their jitter along the normal smoothed out and outliers dropped.
/// `size` is the drawing size `L` (user units).
pub fn denoise(samples: &[GuideSample], o: &DenoiseOptions, size: f64) -> Vec<GuideSample> {
    let mut pts: Vec<GuideSample> = samples.to_vec();
    let (r, h) = (o.radius * size, o.height * size);
    for pass in 0..o.passes {
        if pts.len() < 2 {
            break;
        }
        let entries: Vec<[f64; 3]> = pts.iter().map(|s| [s.p.x, s.p.y, s.p.z]).collect();
        let Ok(tree) = ImmutableKdTree::<f64, 3>::new_from_slice(&entries) else {
            break;
        };
        let mut out = Vec::with_capacity(pts.len());
        let mut offsets: Vec<f64> = Vec::new();
        for (i, s) in pts.iter().enumerate() {
            let Some(n) = s.n else {
                out.push(*s);
                continue;
            };
            offsets.clear();
            for nb in tree
                .query(&entries[i])
                .within::<SquaredEuclidean<f64>>(r * r + h * h)
                .unsorted()
                .execute()
            {
                let j = nb.item as usize;
                if j == i {
                    continue;
                }
                let q = &pts[j];
                if !q.n.is_some_and(|m| m.dot(&n) >= o.same_facing) {
                    continue;
                }
                let v = q.p - s.p;
                let along = n.dot(&v);
                // The cylinder, not the ball: a ball as narrow as the jitter keeps the
                // neighbours jittered the same way and barely moves a point.
                if along.abs() <= h && v.norm_squared() - along * along <= r * r {
                    offsets.push(along);
                }
            }
            if offsets.len() < o.min_support {
                // Only the first pass judges outliers: after it, points sit on surfaces.
                if pass == 0 {
                    continue;
                }
                out.push(*s);
                continue;
            }
            offsets.push(0.0);
            let shift = mode_near_zero(&offsets, o.bandwidth * size);
            out.push(GuideSample {
                p: s.p + n * shift,
                n: s.n,
            });
        }
        pts = out;
    }
    pts
}

/// The mode of `x` nearest 0: a mean shift with a kernel of width `b` (Epanechnikov,
/// support ±2.5 `b`, about a Gaussian's of width `b`) started at 0, so that a point between
/// two same-facing surfaces (a fin just below a body's top) goes to the nearer one instead
/// of to a median between them.
fn mode_near_zero(x: &[f64], b: f64) -> f64 {
    let c2 = (2.5 * b) * (2.5 * b);
    let mut m = 0.0;
    for _ in 0..20 {
        let (mut sw, mut swx) = (0.0, 0.0);
        for &v in x {
            let w = 1.0 - (v - m) * (v - m) / c2;
            if w > 0.0 {
                sw += w;
                swx += w * v;
            }
        }
        if sw <= 0.0 {
            break;
        }
        let next = swx / sw;
        if (next - m).abs() <= 1e-2 * b {
            return next;
        }
        m = next;
    }
    m
}
