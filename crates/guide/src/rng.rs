//! A tiny seeded random number generator (SplitMix64, Steele et al. 2014).
//!
//! Guide sampling must repeat exactly from run to run and from version to version, so the
//! generator is written here rather than taken from a crate whose streams may change.

#[derive(Clone, Debug)]
pub(crate) struct Rng(u64);

impl Rng {
    pub(crate) fn new(seed: u64) -> Rng {
        Rng(seed ^ 0x5851_f42d_4c95_7f2d)
    }

    pub(crate) fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in `[0, 1)`.
    pub(crate) fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn repeats_and_is_roughly_uniform() {
        let a: Vec<f64> = {
            let mut r = Rng::new(7);
            (0..1000).map(|_| r.unit()).collect()
        };
        let mut r = Rng::new(7);
        assert!(a.iter().all(|&x| x == r.unit()));
        let mean = a.iter().sum::<f64>() / a.len() as f64;
        assert!((mean - 0.5).abs() < 0.03, "{mean}");
        assert!(a.iter().all(|&x| (0.0..1.0).contains(&x)));
    }
}
