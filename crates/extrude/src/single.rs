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

/// The first `k` in `0..n` where `pred(k)` holds (`pred` monotone), else `n`.
fn first(n: usize, pred: impl Fn(usize) -> bool) -> usize {
    let (mut lo, mut hi) = (0usize, n);
    while lo < hi {
        let mid = (lo + hi) / 2;
        if pred(mid) {
            hi = mid;
        } else {
            lo = mid + 1;
        }
    }
    lo
}

/// The optimal `z` for a fixed thickness `d` (the middle of the optimal range).
///
/// The breakpoints of `z ↦ F(z + d/2) + B(z − d/2)` are where a face meets a sample. The
/// right derivative is evaluated at each with the sample's own value for the face that
/// meets it (never a recomputed `w_k ± d/2 ∓ d/2`), so no sample is miscounted by
/// rounding.
pub(crate) fn best_z_given_d(depths: &Depths, d: f64) -> f64 {
    let n = depths.len();
    debug_assert!(n > 0);
    let w = depths.values();
    let ni = n as i64;
    let le = |x: f64| depths.count_le(x) as i64;
    // Right derivative with the front face on w_k, and with the back face on w_k.
    let front_on = |k: usize| le(w[k] - d) - (ni - le(w[k]));
    let back_on = |k: usize| le(w[k]) - (ni - le(w[k] + d));
    let at = |k: usize, off: f64| if k < n { w[k] + off } else { f64::INFINITY };
    let h = 0.5 * d;
    let z_lo = at(first(n, |k| front_on(k) >= 0), -h).min(at(first(n, |k| back_on(k) >= 0), h));
    let z_hi = at(first(n, |k| front_on(k) > 0), -h).min(at(first(n, |k| back_on(k) > 0), h));
    if z_hi.is_finite() {
        0.5 * (z_lo + z_hi)
    } else {
        z_lo
    }
}

/// The optimal `d ≥ d_min` for a fixed depth centre `z`.
pub(crate) fn best_d_given_z(depths: &Depths, z: f64, c: f64, alpha: f64, d_min: f64) -> f64 {
    let w = depths.values();
    let n = w.len();
    let split = depths.count_lt(z);
    let (le, lt) = (|x: f64| depths.count_le(x), |x: f64| depths.count_lt(x));
    // Breakpoints: the front face on an upper sample (d = 2(w_k − z), k ≥ split), or the
    // back face on a lower one (d = 2(z − w_k), k < split, ascending as k falls).
    // g(d) = 2αd − (c/2)·#outside is the right derivative of the cost in d.
    let g = |d: f64, out: usize| 2.0 * alpha * d - 0.5 * c * out as f64;
    let up = |j: usize| {
        let k = split + j;
        let d = 2.0 * (w[k] - z);
        let out_right = (n - le(w[k])) + lt(2.0 * z - w[k]);
        let out_left = (n - lt(w[k])) + le(2.0 * z - w[k]);
        (d, out_right, out_left)
    };
    let down = |j: usize| {
        let k = split - 1 - j;
        let d = 2.0 * (z - w[k]);
        let out_right = lt(w[k]) + (n - le(2.0 * z - w[k]));
        let out_left = le(w[k]) + (n - lt(2.0 * z - w[k]));
        (d, out_right, out_left)
    };
    let mut best: Option<(f64, usize)> = None;
    let ju = first(n - split, |j| {
        let (d, o, _) = up(j);
        g(d, o) >= 0.0
    });
    if ju < n - split {
        let (d, _, ol) = up(ju);
        best = Some((d, ol));
    }
    let jd = first(split, |j| {
        let (d, o, _) = down(j);
        g(d, o) >= 0.0
    });
    if jd < split {
        let (d, _, ol) = down(jd);
        if best.is_none_or(|(b, _)| d < b) {
            best = Some((d, ol));
        }
    }
    let d = match best {
        Some((r, out_left)) => (c * out_left as f64 / (4.0 * alpha)).min(r),
        None => 0.0,
    };
    d.max(d_min)
}

/// The optimal thickness `d ≥ d_min` for a fixed front face `f`: the back face's share
/// `c B(f − d) + α d²` of the cost.
pub(crate) fn best_d_given_front(depths: &Depths, f: f64, c: f64, alpha: f64, d_min: f64) -> f64 {
    let w = depths.values();
    let split = depths.count_lt(f);
    // Breakpoints d = f − w_k for k < split, ascending as k falls; the right derivative
    // there is 2αd − c·#{w < w_k}.
    let at = |j: usize| {
        let k = split - 1 - j;
        (f - w[k], depths.count_lt(w[k]), depths.count_le(w[k]))
    };
    let j = first(split, |j| {
        let (d, right, _) = at(j);
        2.0 * alpha * d - c * right as f64 >= 0.0
    });
    let d = if j < split {
        let (r, _, left) = at(j);
        (c * left as f64 / (2.0 * alpha)).min(r)
    } else {
        0.0
    };
    d.max(d_min)
}

/// The minimiser of a convex function on `[lo, hi]`, by golden-section search down to
/// `1e-11` of the bracket's scale (normalised units: 1e-9 of a unit on a 100-unit
/// drawing), far below anything the cost or a viewer can tell.
pub(crate) fn golden(mut lo: f64, mut hi: f64, f: impl Fn(f64) -> f64) -> f64 {
    const R: f64 = 0.618_033_988_749_894_8;
    let tol = 1e-11 * (1.0 + lo.abs().max(hi.abs()));
    let mut x1 = hi - R * (hi - lo);
    let mut x2 = lo + R * (hi - lo);
    let (mut f1, mut f2) = (f(x1), f(x2));
    for _ in 0..200 {
        if hi - lo <= tol {
            break;
        }
        if f1 <= f2 {
            hi = x2;
            x2 = x1;
            f2 = f1;
            x1 = hi - R * (hi - lo);
            f1 = f(x1);
        } else {
            lo = x1;
            x1 = x2;
            f1 = f2;
            x2 = lo + R * (hi - lo);
            f2 = f(x2);
        }
    }
    let mid = 0.5 * (lo + hi);
    [mid, x1, x2]
        .into_iter()
        .min_by(|a, b| f(*a).total_cmp(&f(*b)))
        .expect("three candidates")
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

            let fl = 1.1;
            let t = best_d_given_front(&d, fl, c, a, dmin);
            let back =
                |t: f64| c * w.iter().map(|&v| (fl - t - v).max(0.0)).sum::<f64>() + a * t * t;
            let grid = (0..=3000)
                .map(|j| back(dmin + j as f64 * 0.001))
                .fold(f64::INFINITY, f64::min);
            assert!(
                back(t) <= grid + 1e-9,
                "seed {seed} d|f: {} > {grid}",
                back(t)
            );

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
