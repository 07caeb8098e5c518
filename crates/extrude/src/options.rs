//! What [`solve`](crate::solve) can be asked to do, with documented defaults.

use serde::{Deserialize, Serialize};

use crate::denoise::DenoiseOptions;
use crate::Error;

/// Which solver minimises the cost.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Solver {
    /// The global optimum of the convex problem (the default); see [`crate::exact`].
    #[default]
    Exact,
    /// The paper's method: oriented bounding box of each point set, then the constraints
    /// resolved one by one; see [`crate::greedy`]. Kept for comparison.
    Greedy,
}

impl Solver {
    pub fn name(self) -> &'static str {
        match self {
            Solver::Exact => "exact",
            Solver::Greedy => "greedy",
        }
    }
}

impl std::str::FromStr for Solver {
    type Err = String;
    fn from_str(s: &str) -> Result<Solver, String> {
        match s {
            "exact" => Ok(Solver::Exact),
            "greedy" => Ok(Solver::Greedy),
            _ => Err(format!("unknown solver `{s}` (expected exact or greedy)")),
        }
    }
}

/// Which guide samples count for which part instance.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Attribution {
    /// Each sample counts once, for the instance that explains it best, alternating with
    /// the solve until no sample moves (the default); see [`crate::attribute`].
    #[default]
    Attributed,
    /// The paper's point sets: every sample whose projection lies in the part's region
    /// counts for the part (a sample may count for several parts).
    Paper,
}

impl Attribution {
    pub fn name(self) -> &'static str {
        match self {
            Attribution::Attributed => "attributed",
            Attribution::Paper => "paper",
        }
    }
}

impl std::str::FromStr for Attribution {
    type Err = String;
    fn from_str(s: &str) -> Result<Attribution, String> {
        match s {
            "attributed" | "default" => Ok(Attribution::Attributed),
            "paper" => Ok(Attribution::Paper),
            _ => Err(format!(
                "unknown attribution `{s}` (expected attributed or paper)"
            )),
        }
    }
}

/// Options of [`solve`](crate::solve). Lengths are fractions of the drawing size `L`
/// (the longer side of the bounding box of the geometry parts), so that the same options
/// mean the same for any clipart size.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SolveOptions {
    /// Default [`Solver::Exact`].
    pub solver: Solver,
    /// Default [`Attribution::Attributed`].
    pub attribution: Attribution,
    /// Weight of the thickness term; `None` (the default) takes the structure's `omega`
    /// (the annotation file's, else the paper's 100). See [`crate::cost`] for its units.
    pub omega: Option<f64>,
    /// ε of the order pairs "front face of a ≥ front face of b + ε", as a fraction of `L`.
    /// Default `1e-4` (0.01 units on a 100-unit drawing): a hundred times the resolution
    /// of the exported models (six decimals at `L` = 1) and far above rounding, so the
    /// model seen from the input view paints like the clipart, and far below anything a
    /// viewer or the benchmark's 256-pixel scores can see. Why not larger: parts that are
    /// truly flush (a chair's posts on its back panel, both at one depth, painted in
    /// order) must differ by ε, and when they share a depth the only way is a thickness
    /// 2ε larger for a whole `same_thickness` group; at `1e-3` the public kitchen chair's
    /// legs and posts came out 4.17 thick for a true 4 (novel-view IoU 0.976 with the
    /// exact guide, 1.000 at `1e-4`).
    pub order_margin: f64,
    /// Least thickness `d_min` of an instance that is not locked, as a fraction of `L`.
    /// Default `2e-3`.
    pub min_thickness: f64,
    /// How far a wall sample may lie from a part's outline and still count as that part's
    /// wall, as a fraction of `L`. Default `2e-2` (two units on a 100-unit drawing): above
    /// curve-flattening differences between a guide mesh and the clipart, and about the
    /// in-plane jitter of a learned reconstruction's walls (the benchmark's noisy guides:
    /// mean volume IoU 0.624 at 2e-2 against 0.605 at 1e-2, the perfect guide unchanged).
    pub wall_tolerance: f64,
    /// A sample is a wall sample when its unit normal's component along the view axis is
    /// at most this (the normal is within asin(0.5) = 30° of the clipart plane). Default 0.5.
    pub wall_normal: f64,
    /// Once the alternation of [`Attribution::Attributed`] has settled, a sample farther
    /// than this (along the view axis) from the volume of every instance it could count
    /// for counts for none, and the alternation goes on until it settles again: a stray
    /// point of a learned guide in front of a back panel would otherwise pull the panel's
    /// front face out to it. The second phase minimises
    /// `Σ min(distance, this)` over the samples plus the thickness term, and still never
    /// raises it. As a fraction of `L`; default 0.1 (`f64::INFINITY`: every sample
    /// counts). Measured (eval, mean volume IoU, noisy guide): public cases 0.856 without,
    /// 0.899 at 0.1 and at 0.05; our cases 0.937 without, 0.938 at 0.1, 0.896 at 0.03;
    /// exact guides unchanged.
    pub outlier_distance: f64,
    /// Most attribution / solve rounds of [`Attribution::Attributed`]; the alternation
    /// stops earlier when no sample changes instance. Default 20.
    pub max_rounds: usize,
    /// Seed of the k-means++ of copies. Default 0x5eed.
    pub seed: u64,
    /// Point-cloud denoising before attribution ([`crate::denoise`]). `None` (the default):
    /// the samples are used as given, right for samples of an exact mesh and for the
    /// rules guide, which smoothing would only blur. The pipeline (`clipflip build`,
    /// `clipflip eval`, the server) denoises guides read from point clouds (a PLY or XYZ
    /// file without faces, fused depth/normal maps) once when it makes the guide, with
    /// these options or, when `None`, [`DenoiseOptions::default`]; `Some` with
    /// `passes: 0` keeps such a guide as it is. (Denoising takes about 0.3–0.7 s for
    /// 15,000 samples, so a caller that re-solves should denoise once, as the pipeline
    /// does, rather than set this on every solve.)
    #[serde(default)]
    pub denoise: Option<DenoiseOptions>,
}

impl Default for SolveOptions {
    fn default() -> SolveOptions {
        SolveOptions {
            solver: Solver::Exact,
            attribution: Attribution::Attributed,
            omega: None,
            order_margin: 1e-4,
            min_thickness: 2e-3,
            wall_tolerance: 2e-2,
            wall_normal: 0.5,
            outlier_distance: 0.1,
            max_rounds: 20,
            seed: 0x5eed,
            denoise: None,
        }
    }
}

impl SolveOptions {
    pub(crate) fn check(&self) -> Result<(), Error> {
        let positive = |key: &'static str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(Error::Option {
                    key,
                    message: format!("must be a finite number > 0, got {v}"),
                })
            }
        };
        positive("order_margin", self.order_margin)?;
        positive("min_thickness", self.min_thickness)?;
        positive("wall_tolerance", self.wall_tolerance)?;
        if let Some(w) = self.omega {
            if !(w.is_finite() && w >= 0.0) {
                return Err(Error::Option {
                    key: "omega",
                    message: format!("must be a finite number ≥ 0, got {w}"),
                });
            }
        }
        if !(0.0..=1.0).contains(&self.wall_normal) {
            return Err(Error::Option {
                key: "wall_normal",
                message: format!("must lie in [0, 1], got {}", self.wall_normal),
            });
        }
        if self.outlier_distance.is_nan() || self.outlier_distance <= 0.0 {
            return Err(Error::Option {
                key: "outlier_distance",
                message: format!("must be a number > 0, got {}", self.outlier_distance),
            });
        }
        if let Some(d) = &self.denoise {
            d.check()?;
        }
        if self.max_rounds == 0 {
            return Err(Error::Option {
                key: "max_rounds",
                message: "must be at least 1".into(),
            });
        }
        Ok(())
    }
}
