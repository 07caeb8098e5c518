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
//! Limits, stated honestly: on a curved surface the plane fit pulls points inwards by about
//! r²/(2R) for a neighbourhood radius r and a curvature radius R, so the pass is meant for
//! noisy point clouds, not for samples of an exact mesh; and points without a normal are
//! kept as they are.

use std::num::NonZero;

use clipflip_guide::GuideSample;
use kiddo::{ImmutableKdTree, SquaredEuclidean};

/// Options of [`denoise`]; sizes are fractions of the drawing size `L`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DenoiseOptions {
    /// Neighbours looked at per point. Default 40.
    pub neighbours: usize,
    /// Neighbours farther than this are ignored, as a fraction of `L`. Default 0.08.
    pub radius: f64,
    /// Normals closer than this cosine face the same way. Default cos 30° ≈ 0.866.
    pub same_facing: f64,
    /// A point with fewer same-facing neighbours than this is an outlier. Default 4.
    pub min_support: usize,
    /// Smoothing passes. Default 3.
    pub passes: usize,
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
    for pass in 0..o.passes.max(1) {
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
