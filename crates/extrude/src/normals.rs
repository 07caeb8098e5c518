//! Normals for bare point clouds: the direction of least variance of each point's
//! neighbourhood (Hoppe et al. 1992), from a k-d tree (`kiddo`). Such normals have no
//! sign; the attribution treats them as unoriented.

use std::num::NonZero;

use clipflip_geom::{P3, V3};
use kiddo::{ImmutableKdTree, SquaredEuclidean};
use nalgebra::{Matrix3, SymmetricEigen};

/// Neighbours per estimate.
pub const NEIGHBOURS: usize = 12;

/// One unit normal (unsigned) per point; `None` where the neighbourhood is degenerate.
pub(crate) fn estimate(points: &[P3]) -> Vec<Option<V3>> {
    if points.len() < 3 {
        return vec![None; points.len()];
    }
    let entries: Vec<[f64; 3]> = points.iter().map(|p| [p.x, p.y, p.z]).collect();
    let Ok(tree) = ImmutableKdTree::<f64, 3>::new_from_slice(&entries) else {
        return vec![None; points.len()];
    };
    let k = NonZero::new(NEIGHBOURS.min(points.len())).expect("at least 3 points");
    entries
        .iter()
        .map(|q| {
            let near = tree
                .query(q)
                .nearest_n::<SquaredEuclidean<f64>>(k)
                .execute();
            let nb: Vec<V3> = near
                .iter()
                .map(|r| points[r.item as usize].coords)
                .collect();
            let mean = nb.iter().fold(V3::zeros(), |m, p| m + p) / nb.len() as f64;
            let mut cov = Matrix3::zeros();
            for p in &nb {
                let d = p - mean;
                cov += d * d.transpose();
            }
            let eig = SymmetricEigen::new(cov);
            // nalgebra leaves eigenvalues unsorted: take the smallest explicitly.
            let (imin, _) = eig
                .eigenvalues
                .iter()
                .enumerate()
                .min_by(|a, b| a.1.total_cmp(b.1))?;
            let (_, vmax) = eig
                .eigenvalues
                .iter()
                .enumerate()
                .max_by(|a, b| a.1.total_cmp(b.1))?;
            if *vmax <= 0.0 {
                return None;
            }
            let n = eig.eigenvectors.column(imin).into_owned();
            let len = n.norm();
            (len > 0.0).then(|| n / len)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_plane_gets_its_normal() {
        let pts: Vec<P3> = (0..100)
            .map(|i| P3::new((i % 10) as f64, (i / 10) as f64, 2.0))
            .collect();
        for n in estimate(&pts) {
            assert!(n.unwrap().z.abs() > 0.999);
        }
    }
}
