//! One instance's guide samples reduced to what the cost needs: their depths, sorted.
//!
//! With the samples `w_0 ≤ … ≤ w_{n−1}` of an instance, the coverage term of the cost
//! splits into a function of the front face `f` and one of the back face `b`:
//!
//! `Σ_k dist(w_k, [b, f]) = F(f) + B(b)`, `F(f) = Σ_{w_k > f} (w_k − f)`,
//! `B(b) = Σ_{w_k < b} (b − w_k)` (for `b ≤ f`).
//!
//! Both are convex and piecewise linear, with a breakpoint at every sample. `F` is the
//! maximum of the lines `A_j − (n − j) f` (`A_j = Σ_{k ≥ j} w_k`, `j = 0..=n`) and `B` the
//! maximum of `j b − P_j` (`P_j = Σ_{k < j} w_k`); line `j` is exact between `w_{j−1}` and
//! `w_j`. Prefix sums make every value, slope and line O(log n).

/// Sorted depths with prefix sums.
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct Depths {
    w: Vec<f64>,
    /// `prefix[j] = Σ_{k < j} w_k`, `j = 0..=n`.
    prefix: Vec<f64>,
}

impl Depths {
    pub fn new(mut w: Vec<f64>) -> Depths {
        w.retain(|v| v.is_finite());
        w.sort_unstable_by(f64::total_cmp);
        let mut prefix = Vec::with_capacity(w.len() + 1);
        let mut s = 0.0;
        prefix.push(0.0);
        for &v in &w {
            s += v;
            prefix.push(s);
        }
        Depths { w, prefix }
    }

    pub fn len(&self) -> usize {
        self.w.len()
    }

    pub fn is_empty(&self) -> bool {
        self.w.is_empty()
    }

    pub fn values(&self) -> &[f64] {
        &self.w
    }

    pub fn get(&self, k: usize) -> f64 {
        self.w[k]
    }

    /// `#{w ≤ x}`.
    pub fn count_le(&self, x: f64) -> usize {
        self.w.partition_point(|&v| v <= x)
    }

    /// `#{w < x}`.
    pub fn count_lt(&self, x: f64) -> usize {
        self.w.partition_point(|&v| v < x)
    }

    /// `F(f)`: how far the samples in front of the front face stick out, summed.
    pub fn front_cost(&self, f: f64) -> f64 {
        let j = self.count_le(f);
        let (a, s) = self.front_line(j);
        (a + s * f).max(0.0)
    }

    /// `B(b)`: how far the samples behind the back face stick out, summed.
    pub fn back_cost(&self, b: f64) -> f64 {
        let j = self.count_lt(b);
        let (a, s) = self.back_line(j);
        (a + s * b).max(0.0)
    }

    /// Line `j` of `F` as `(intercept, slope)`: `A_j − (n − j) f`.
    pub fn front_line(&self, j: usize) -> (f64, f64) {
        let n = self.w.len();
        (self.prefix[n] - self.prefix[j], -((n - j) as f64))
    }

    /// Line `j` of `B` as `(intercept, slope)`: `j b − P_j`.
    pub fn back_line(&self, j: usize) -> (f64, f64) {
        (-self.prefix[j], j as f64)
    }

    /// The mean depth.
    pub fn mean(&self) -> f64 {
        if self.w.is_empty() {
            0.0
        } else {
            self.prefix[self.w.len()] / self.w.len() as f64
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn brute_front(w: &[f64], f: f64) -> f64 {
        w.iter().map(|&v| (v - f).max(0.0)).sum()
    }
    fn brute_back(w: &[f64], b: f64) -> f64 {
        w.iter().map(|&v| (b - v).max(0.0)).sum()
    }

    #[test]
    fn costs_and_lines_match_the_sums() {
        let w = vec![3.0, -1.0, 2.0, 2.0, 0.5, 7.0];
        let d = Depths::new(w.clone());
        for x in [-3.0, -1.0, 0.0, 0.5, 1.0, 2.0, 2.5, 7.0, 9.0] {
            assert!((d.front_cost(x) - brute_front(&w, x)).abs() < 1e-12, "{x}");
            assert!((d.back_cost(x) - brute_back(&w, x)).abs() < 1e-12, "{x}");
            // Every line is a lower bound of its function.
            for j in 0..=w.len() {
                let (a, s) = d.front_line(j);
                assert!(a + s * x <= brute_front(&w, x) + 1e-12);
                let (a, s) = d.back_line(j);
                assert!(a + s * x <= brute_back(&w, x) + 1e-12);
            }
        }
    }
}
