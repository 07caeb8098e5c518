//! Cleaning a noisy oriented point cloud before it guides the layout.
//!
//! A learned reconstruction (or the benchmark's noisy guide) jitters every point along its
//! normal and scatters a few outliers through the volume. Both hurt thin parts most: a
//! 2-unit board whose faces are jittered by ±1 unit looks 4 units thick, and a wall sample
//! pushed 1.5 units sideways lands in the neighbouring part's region. This pass undoes the
//! jitter the way point-set smoothing does (a robust local plane fit along the normal,
//! cf. Alexa et al. 2003, "Computing and rendering point set surfaces", and the bilateral
//! filter of Fleishman et al. 2003): each point moves along its own normal to the median
//! offset of its neighbours that face the same way, which shrinks the jitter by about √k
//! for k such neighbours. A point with too few neighbours facing its way is an outlier
//! and is dropped.
//!
//! When: [`solve`](crate::solve) runs this pass first when
//! [`SolveOptions::denoise`](crate::SolveOptions::denoise) is set, which the pipeline does
//! for guides read from point clouds (PLY/XYZ without faces, fused depth/normal maps) and
//! not for meshes, whose exact samples it would only blur.
//!
//! Parameters (the defaults of [`DenoiseOptions`], on a drawing of size `L`): 40
//! neighbours within 0.08 `L`, same-facing within 30°, at least 4 of them, 3 passes. The
//! radius is about six times the benchmark's jitter (σ ≈ 0.0137 of the model's size, see
//! `shared/benchmark/README.md`) so that a neighbourhood holds enough same-facing points
//! for the median to shrink the jitter, and small enough to stay on one face of a
//! 4-unit leg; 30° keeps the two faces of a thin board (opposite normals) and a box's
//! adjacent faces (90°) apart, so smoothing never pulls one face onto another. Measured
//! on the noisy guides (mean volume IoU of the extrusions, default solve): public cases
//! 0.624 raw → 0.828, our 16 cases 0.764 → 0.921 (`tests/benchmark.rs`).
//!
//! Limits, stated honestly: on a curved surface the plane fit pulls points inwards by about
//! r²/(2R) for a neighbourhood radius r and a curvature radius R, so the pass is meant for
//! noisy point clouds, not for samples of an exact mesh; and points without a normal are
//! kept as they are.

use std::num::NonZero;

use clipflip_guide::GuideSample;
use kiddo::{ImmutableKdTree, SquaredEuclidean};
use serde::{Deserialize, Serialize};

use crate::Error;

/// Options of [`denoise`]; sizes are fractions of the drawing size `L`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct DenoiseOptions {
    /// Neighbours looked at per point. Default 40.
    pub neighbours: usize,
    /// Neighbours farther than this are ignored, as a fraction of `L`. Default 0.08.
    pub radius: f64,
    /// Normals closer than this cosine face the same way. Default cos 30° ≈ 0.866.
    pub same_facing: f64,
    /// A point with fewer same-facing neighbours than this is an outlier. Default 4.
    pub min_support: usize,
    /// Smoothing passes; 0 leaves the samples as they are. Default 3.
    pub passes: usize,
}

impl DenoiseOptions {
    pub(crate) fn check(&self) -> Result<(), Error> {
        if !(self.radius.is_finite() && self.radius > 0.0) {
            return Err(Error::Option {
                key: "denoise.radius",
                message: format!("must be a finite number > 0, got {}", self.radius),
            });
        }
        if !(-1.0..=1.0).contains(&self.same_facing) {
            return Err(Error::Option {
                key: "denoise.same_facing",
                message: format!("must lie in [-1, 1], got {}", self.same_facing),
            });
        }
        if self.neighbours == 0 {
            return Err(Error::Option {
                key: "denoise.neighbours",
                message: "must be at least 1".into(),
            });
        }
        Ok(())
    }
}

impl Default for DenoiseOptions {
    fn default() -> DenoiseOptions {
        DenoiseOptions {
            neighbours: 40,
            radius: 0.08,
            same_facing: 0.866,
            min_support: 4,
            passes: 3,
        }
    }
}

/// The samples with their jitter along the normal smoothed out and outliers dropped.
/// `size` is the drawing size `L` (user units).
pub fn denoise(samples: &[GuideSample], o: &DenoiseOptions, size: f64) -> Vec<GuideSample> {
    let mut pts: Vec<GuideSample> = samples.to_vec();
    for pass in 0..o.passes {
        if pts.len() < 2 {
            break;
        }
        let entries: Vec<[f64; 3]> = pts.iter().map(|s| [s.p.x, s.p.y, s.p.z]).collect();
        let Ok(tree) = ImmutableKdTree::<f64, 3>::new_from_slice(&entries) else {
            break;
        };
        let k = NonZero::new(o.neighbours.clamp(1, pts.len())).expect("k ≥ 1");
        let r2 = (o.radius * size).powi(2);
        let mut out = Vec::with_capacity(pts.len());
        let mut offsets: Vec<f64> = Vec::with_capacity(o.neighbours);
        for (i, s) in pts.iter().enumerate() {
            let Some(n) = s.n else {
                out.push(*s);
                continue;
            };
            offsets.clear();
            for nb in tree
                .query(&entries[i])
                .nearest_n::<SquaredEuclidean<f64>>(k)
                .execute()
            {
                let j = nb.item as usize;
                if j == i || nb.distance > r2 {
                    continue;
                }
                let q = &pts[j];
                if q.n.is_some_and(|m| m.dot(&n) >= o.same_facing) {
                    offsets.push(n.dot(&(q.p - s.p)));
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
            let mid = offsets.len() / 2;
            let (_, median, _) = offsets.select_nth_unstable_by(mid, f64::total_cmp);
            out.push(GuideSample {
                p: s.p + n * *median,
                n: s.n,
            });
        }
        pts = out;
    }
    pts
}
