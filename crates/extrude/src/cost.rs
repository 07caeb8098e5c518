//! The cost a layout minimises, and why ω means the same for every clipart and guide.
//!
//! DESIGN.md §4 (after Shen et al., "ClipFlip: Multi-view Clipart Design", CGF) writes
//!
//! `E = Σ_i Σ_{p ∈ P_i} max(0, |p_w − z_i| − d_i/2) + ω Σ_i d_i²`.
//!
//! As written, the first term grows with the guide's density (twice the samples, twice
//! the sum) and linearly with the clipart's size, the second quadratically with the size,
//! so one ω cannot mean the same for a 36-unit emoji and a 1000-unit drawing, nor for a
//! guide of 2,000 and one of 200,000 samples. ClipFlip minimises instead
//!
//! `E = (K / N) Σ_i Σ_{p ∈ P_i} dist(p, V_i) / L  +  ω Σ_i (d_i / L)²`
//!
//! with `L` the drawing size (the longer side of the bounding box of the geometry parts),
//! `N` the number of samples in the guide and `K` = [`REFERENCE_SAMPLES`] = 10,000. Both
//! terms are then dimensionless and invariant under scaling the clipart and guide together
//! and (in expectation) under resampling the guide at another density. The meaning of ω:
//! at the optimum each face of an instance leaves out of its volume a number of its
//! samples `μ = 2ω (d/L) N / K`, i.e. a fraction `2ω (d/L) / (ρ K)` of them, where `ρ` is
//! the instance's share of the guide's samples. With ω = 100 (the paper's value), a part
//! holding a tenth of the guide and a tenth of the drawing deep leaves 2% of its samples
//! beyond each face: enough to ignore a learned guide's jitter and outliers, while a
//! perfect guide's faces, where a whole cap of samples sits at one depth, stay exact. One part with `n` samples uniform in
//! `w ∈ [a, b]` gets `z = (a + b)/2` and `d = (b − a) / (1 + 4ω (b − a) N / (K n L))`.
//!
//! Two small additions keep the problem well posed without changing it where it already
//! is: an instance depth class with no samples at all is pulled to a target depth (the
//! guide's median depth, or a spread copy's slot) with the weight [`PRIOR_WEIGHT`],
//! reported as [`Cost::prior`](crate::Cost::prior); and ω = 0 is raised to [`MIN_OMEGA`],
//! which picks the thinnest of the equally good layouts.

/// `K` (see the module docs). Measured on the public benchmark (mean volume IoU with the
/// default attribution, perfect guide / noisy guide): 1.000 / 0.624 at `K` = 10,000,
/// 1.000 / 0.676 at 6,000, 0.993 / 0.699 at 3,500, 0.922 / 0.742 at 1,700. A smaller `K`
/// trims a learned guide's jitter and outliers harder, but leaves the small caps of deep,
/// narrow parts (a bench's side frames, a small deep box) outside their faces, where the
/// faces then sit among the wall samples and move with the sampling: at 6,000 random
/// scenes moved by more than 1% of the drawing size when the guide was resampled at twice
/// the density. 10,000 keeps every perfect-guide face on its cap and the answers stable.
pub const REFERENCE_SAMPLES: f64 = 10_000.0;

/// Weight of the pull of an unobserved depth towards its target, in normalised units:
/// moving such a depth by the whole drawing size costs what 1/1000 of a guide sample
/// sticking out by the drawing size costs at the reference density.
pub const PRIOR_WEIGHT: f64 = 1e-3;

/// The least ω used (ω = 0 would leave the thickness of a fully covered part undecided).
pub const MIN_OMEGA: f64 = 1e-6;

/// The weights of the normalised cost.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Weights {
    /// `K / N`, per normalised unit of distance.
    pub cover: f64,
    /// ω.
    pub alpha: f64,
    pub omega: f64,
}

impl Weights {
    pub fn new(omega: f64, guide_samples: usize) -> Weights {
        Weights {
            cover: REFERENCE_SAMPLES / guide_samples.max(1) as f64,
            alpha: omega.max(MIN_OMEGA),
            omega,
        }
    }
}
