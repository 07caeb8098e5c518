//! Exact minimisers for one instance alone (no constraint couples it to another), used by
//! the exact solver wherever an instance is on its own, which on real clipart is most of
//! them.
//!
//! The instance's cost is `c (F(f) + B(b)) + α d²` with `f = z + d/2`, `b = z − d/2` (see
//! [`Depths`]). Its subgradient conditions say that the faces sit at sample quantiles:
//! with `μ = 2αd / c`, `#{w > f} ≤ μ ≤ #{w ≥ f}` and `#{w < b} ≤ μ ≤ #{w ≤ b}`. So the
//! optimum is the crossing of the increasing line `d = μ c / 2α` with the decreasing step
//! function `μ ↦ w_{n−1−⌊μ⌋} − w_{⌊μ⌋}`, found by a binary search over the sorted depths.
//! Where the optimum is not unique (the faces may slide between two samples), the middle
//! of the optimal range is taken.

use crate::depths::Depths;

/// The optimal `(z, d)` of an instance with samples, neither locked, `d ≥ d_min`.
pub(crate) fn best_free(depths: &Depths, c: f64, alpha: f64, d_min: f64) -> (f64, f64) {
    let n = depths.len();
    debug_assert!(n > 0 && alpha > 0.0 && c > 0.0);
    let w = |k: usize| depths.get(k);
    let line = |k: usize| k as f64 * c / (2.0 * alpha);
    let h = |k: usize| w(n - 1 - k) - w(k);
    let k_max = n / 2;
    // Smallest k with line(k) ≥ h(k); true at k_max.
    let (mut lo, mut hi) = (0usize, k_max);
    while lo < hi {
        let mid = (lo + hi) / 2;
        if line(mid) >= h(mid) {
            hi = mid;
        } else {
            lo = mid + 1;
        }
    }
    let k = lo;
    let (f, b) = if k == 0 {
        (w(0), w(0))
    } else if line(k) <= h(k - 1) {
        // μ = k: both faces may slide in a range; keep d and take the middle.
        let d = line(k);
        let b_lo = w(k - 1).max(w(n - 1 - k) - d);
        let b_hi = w(k).min(w(n - k) - d);
        let b = 0.5 * (b_lo + b_hi);
        (b + d, b)
    } else {
        (w(n - k), w(k - 1))
    };
    if f - b >= d_min {
        (0.5 * (f + b), f - b)
    } else {
        (best_z_given_d(depths, d_min), d_min)
    }
}

/// The optimal `z` for a fixed thickness `d` (the middle of the optimal range).
pub(crate) fn best_z_given_d(depths: &Depths, d: f64) -> f64 {
    let n = depths.len();
    debug_assert!(n > 0);
    let h = 0.5 * d;
    // Breakpoints of z ↦ F(z + h) + B(z − h), merged: every w_k − h and w_k + h.
    let w = depths.values();
    let mut t = Vec::with_capacity(2 * n);
    let (mut i, mut j) = (0, 0);
    while i < n || j < n {
        let a = if i < n { w[i] - h } else { f64::INFINITY };
        let b = if j < n { w[j] + h } else { f64::INFINITY };
        if a <= b {
            t.push(a);
            i += 1;
        } else {
            t.push(b);
            j += 1;
        }
    }
    // Its slope on region r (r = 0: before t_0; r = 2n: after the last), evaluated
    // inside the region so that no breakpoint is recomputed in floating point.
    let slope = |r: usize| -> f64 {
        if r == 0 {
            return -(n as f64);
        }
        if r == t.len() {
            return n as f64;
        }
        let z = 0.5 * (t[r - 1] + t[r]);
        depths.count_le(z - h) as f64 - (n - depths.count_le(z + h)) as f64
    };
    let first = |pred: &dyn Fn(f64) -> bool| -> usize {
        let (mut lo, mut hi) = (0usize, t.len());
        while lo < hi {
            let mid = (lo + hi) / 2;
            if pred(slope(mid)) {
                hi = mid;
            } else {
                lo = mid + 1;
            }
        }
        lo
    };
    let a = first(&|s| s >= 0.0);
    let b = first(&|s| s > 0.0);
    // Regions a..b have slope 0 (a flat optimum); else the optimum is the breakpoint
    // between regions a − 1 and a.
    0.5 * (t[a - 1] + t[b - 1])
}

/// The optimal `d ≥ d_min` for a fixed depth centre `z`.
pub(crate) fn best_d_given_z(depths: &Depths, z: f64, c: f64, alpha: f64, d_min: f64) -> f64 {
    let w = depths.values();
    // r_k = 2 |w_k − z|, ascending, by merging the two sides of z.
    let split = w.partition_point(|&v| v < z);
    let (below, above) = w.split_at(split);
    let mut r = Vec::with_capacity(w.len());
    let (mut i, mut j) = (below.len(), 0);
    while i > 0 || j < above.len() {
        let rb = if i > 0 {
            2.0 * (z - below[i - 1])
        } else {
            f64::INFINITY
        };
        let ra = if j < above.len() {
            2.0 * (above[j] - z)
        } else {
            f64::INFINITY
        };
        if rb <= ra {
            r.push(rb);
            i -= 1;
        } else {
            r.push(ra);
            j += 1;
        }
    }
    // g(d) = 2αd − (c/2) #{r > d}: the right derivative of the cost in d.
    let n = r.len();
    let g = |d: f64| 2.0 * alpha * d - 0.5 * c * (n - r.partition_point(|&x| x <= d)) as f64;
    let k = r.partition_point(|&x| g(x) < 0.0);
    let d = if k < n {
        let m = n - r.partition_point(|&x| x < r[k]);
        (c * m as f64 / (4.0 * alpha)).min(r[k])
    } else {
        0.0
    };
    d.max(d_min)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cost(w: &[f64], z: f64, d: f64, c: f64, a: f64) -> f64 {
        c * w
            .iter()
            .map(|&v| ((v - z).abs() - 0.5 * d).max(0.0))
            .sum::<f64>()
            + a * d * d
    }

    fn samples(seed: u64, n: usize) -> Vec<f64> {
        let mut s = seed;
        (0..n)
            .map(|_| {
                s = s
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                ((s >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 0.5 + ((s & 3) as f64) * 0.1
            })
            .collect()
    }

    #[test]
    fn single_solves_beat_a_fine_grid() {
        for seed in 0..30u64 {
            let n = 1 + (seed as usize * 7) % 40;
            let w = samples(seed, n);
            let d = Depths::new(w.clone());
            let (c, a, dmin) = (1.0 + seed as f64 * 0.3, 0.5 + (seed % 5) as f64, 0.01);
            let (z, t) = best_free(&d, c, a, dmin);
            let best = cost(&w, z, t, c, a);
            let mut grid = f64::INFINITY;
            for i in 0..=300 {
                for j in 0..=150 {
                    let (zz, dd) = (-1.0 + i as f64 * 0.01, dmin + j as f64 * 0.01);
                    grid = grid.min(cost(&w, zz, dd, c, a));
                }
            }
            assert!(best <= grid + 1e-9, "seed {seed}: {best} > {grid}");
            assert!(t >= dmin - 1e-12);

            let zl = 0.3;
            let t = best_d_given_z(&d, zl, c, a, dmin);
            let best = cost(&w, zl, t, c, a);
            let grid = (0..=3000)
                .map(|j| cost(&w, zl, dmin + j as f64 * 0.001, c, a))
                .fold(f64::INFINITY, f64::min);
            assert!(best <= grid + 1e-9, "seed {seed} d|z: {best} > {grid}");

            let dl = 0.4;
            let z = best_z_given_d(&d, dl);
            let best = cost(&w, z, dl, c, a);
            let grid = (0..=3000)
                .map(|i| cost(&w, -1.0 + i as f64 * 0.001, dl, c, a))
                .fold(f64::INFINITY, f64::min);
            assert!(best <= grid + 1e-9, "seed {seed} z|d: {best} > {grid}");
        }
    }

    #[test]
    fn uniform_samples_give_the_closed_form() {
        // n samples uniform on [a, b]: the faces sit where the samples beyond each face
        // number μ = 2αd/c, i.e. d = (b − a)(1 − 2μ/n), so d = (b−a) / (1 + 4α(b−a)/(cn)).
        let (a, b, n) = (-2.0, 6.0, 4001usize);
        let w: Vec<f64> = (0..n)
            .map(|k| a + (b - a) * k as f64 / (n - 1) as f64)
            .collect();
        let d = Depths::new(w);
        let (c, alpha) = (0.01, 0.5);
        let (z, t) = best_free(&d, c, alpha, 1e-3);
        let expect = (b - a) / (1.0 + 4.0 * alpha * (b - a) / (c * (n - 1) as f64));
        assert!((z - 2.0).abs() < 1e-9, "{z}");
        assert!(
            (t - expect).abs() < 2.0 * (b - a) / n as f64,
            "{t} vs {expect}"
        );
    }
}
