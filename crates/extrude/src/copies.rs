//! Copies ("multiple objects"): splitting one part's point set among its instances.
//!
//! k-means in 3D with k = copies, seeded k-means++ (Arthur & Vassilvitskii 2007) with a
//! fixed seed, so the same input always gives the same split; Lloyd iterations until no
//! point changes cluster. Clusters are numbered front to back (decreasing mean depth), as
//! the instances `id@0 …` are. When there are fewer than [`MIN_SAMPLES_PER_COPY`] samples
//! per copy, or two cluster centres lie within `coincide` of each other, there is no split
//! to trust and the caller spreads the copies instead.

use clipflip_geom::{Rng, P3};

/// Fewer samples per copy than this and the clusters are not trusted.
pub const MIN_SAMPLES_PER_COPY: usize = 8;

/// Splits `points` into `k` clusters, front to back; `None` when the split is not to be
/// trusted (too few points, or coinciding centres).
///
/// First k-means in 3D, as the paper does. Copies share one region, so a 3D split whose
/// centres coincide in depth has cut the region, not the copies (a wide part with copies
/// close in depth); then the depths alone are clustered, and only if that fails too are
/// the copies spread. A split is also refused when the clusters leave no empty depth of
/// at least `coincide` between them (one object cut in two, not two objects).
pub(crate) fn split(points: &[P3], k: usize, seed: u64, coincide: f64) -> Option<Vec<Vec<usize>>> {
    kmeans(points, k, seed, coincide).or_else(|| {
        let depths: Vec<P3> = points.iter().map(|p| P3::new(0.0, 0.0, p.z)).collect();
        kmeans(&depths, k, seed, coincide)
    })
}

fn kmeans(points: &[P3], k: usize, seed: u64, coincide: f64) -> Option<Vec<Vec<usize>>> {
    if k <= 1 {
        return Some(vec![(0..points.len()).collect()]);
    }
    if points.len() < k * MIN_SAMPLES_PER_COPY {
        return None;
    }
    let mut rng = Rng::new(seed);
    let d2 = |a: &P3, b: &P3| (a - b).norm_squared();
    // k-means++ seeding.
    let mut centres = vec![points[(rng.next_u64() % points.len() as u64) as usize]];
    let mut dist: Vec<f64> = points.iter().map(|p| d2(p, &centres[0])).collect();
    while centres.len() < k {
        let total: f64 = dist.iter().sum();
        if total <= 0.0 {
            return None;
        }
        let mut r = rng.unit() * total;
        let mut pick = points.len() - 1;
        for (i, &d) in dist.iter().enumerate() {
            if r < d {
                pick = i;
                break;
            }
            r -= d;
        }
        centres.push(points[pick]);
        for (i, p) in points.iter().enumerate() {
            dist[i] = dist[i].min(d2(p, &centres[centres.len() - 1]));
        }
    }
    // Lloyd.
    let mut label = vec![usize::MAX; points.len()];
    for _ in 0..200 {
        let mut moved = false;
        for (i, p) in points.iter().enumerate() {
            let best = (0..k)
                .min_by(|&a, &b| d2(p, &centres[a]).total_cmp(&d2(p, &centres[b])))
                .expect("k ≥ 2");
            if label[i] != best {
                label[i] = best;
                moved = true;
            }
        }
        let mut sum = vec![nalgebra::Vector3::zeros(); k];
        let mut count = vec![0usize; k];
        for (i, p) in points.iter().enumerate() {
            sum[label[i]] += p.coords;
            count[label[i]] += 1;
        }
        for c in 0..k {
            if count[c] > 0 {
                centres[c] = P3::from(sum[c] / count[c] as f64);
            }
        }
        if !moved {
            break;
        }
    }
    let mut clusters: Vec<(f64, Vec<usize>)> = (0..k)
        .map(|c| {
            let m: Vec<usize> = (0..points.len()).filter(|&i| label[i] == c).collect();
            (centres[c].z, m)
        })
        .collect();
    if clusters.iter().any(|(_, m)| m.len() < MIN_SAMPLES_PER_COPY) {
        return None;
    }
    for a in 0..k {
        for b in a + 1..k {
            if (centres[a].z - centres[b].z).abs() < coincide {
                return None;
            }
        }
    }
    clusters.sort_by(|a, b| b.0.total_cmp(&a.0));
    // Separate objects leave empty depth between them; one object cut in two does not
    // (its walls fill the depth between its caps). Quantiles keep a few outliers from
    // closing the gap.
    let quantile = |m: &[usize], t: f64| {
        let mut w: Vec<f64> = m.iter().map(|&i| points[i].z).collect();
        w.sort_by(f64::total_cmp);
        w[((w.len() - 1) as f64 * t).round() as usize]
    };
    for pair in clusters.windows(2) {
        if quantile(&pair[0].1, 0.02) - quantile(&pair[1].1, 0.98) < coincide {
            return None;
        }
    }
    Some(clusters.into_iter().map(|(_, m)| m).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_slabs_split_front_to_back_and_deterministically() {
        let mut rng = Rng::new(1);
        let pts: Vec<P3> = (0..400)
            .map(|i| {
                let w = if i % 2 == 0 { 10.0 } else { -10.0 };
                P3::new(rng.unit() * 5.0, rng.unit() * 5.0, w + rng.unit())
            })
            .collect();
        let a = split(&pts, 2, 7, 0.5).unwrap();
        assert_eq!(a, split(&pts, 2, 7, 0.5).unwrap());
        assert!(a[0].iter().all(|&i| pts[i].z > 0.0));
        assert!(a[1].iter().all(|&i| pts[i].z < 0.0));
        // One slab only: the "clusters" coincide or are too thin to trust.
        let one: Vec<P3> = (0..10)
            .map(|i| P3::new(i as f64 * 1e-3, 0.0, 0.0))
            .collect();
        assert!(split(&one, 2, 7, 0.5).is_none());
    }
}
