//! Stage 3 of ClipFlip: the guide, an approximate 3D shape of the object, as samples.
//!
//! The guide's only job is to say how deep each part is and where (DESIGN.md §3). Every
//! source yields the same thing, a [`Guide`]: points in the clipart's view frame
//! `(u, v, w)` (see [`clipflip_geom::Frame`]) with unit outward normals where known,
//! masked by the clipart silhouette.
//!
//! Sources ([`GuideSource`]):
//! - [`GuideSource::Learned`] (the default): the slabs a model trained on generated
//!   multi-view clipart predicts for every part ([`learned`]).
//! - [`GuideSource::Rules`]: training-free, from the clipart and its structure alone;
//!   see [`rules`] for the design.
//! - [`GuideSource::File`]: a triangle mesh or point cloud in OBJ, PLY, STL, OFF or
//!   glTF/GLB ([`format`]). Meshes are sampled uniformly over their surface area
//!   ([`GuideOptions`] gives the density); point clouds are used as they are. The file is
//!   in the world frame ([`GuideFrame::World`]) or fitted to the clipart
//!   ([`GuideFrame::Fit`]).
//! - [`GuideSource::Maps`]: multi-view depth and normal maps in the format of Lun et al.
//!   2017, fused into an oriented point cloud ([`maps`]).
//!
//! Then the silhouette mask ([`silhouette`]) drops every sample whose projection falls
//! outside the union of the geometry parts (the paper's auxiliary foreground mask).
//!
//! Also here: Poisson surface reconstruction of oriented points ([`poisson`]), for viewing
//! and exporting any point guide as a closed mesh; the line drawing of a clipart that a
//! sketch network takes ([`sketch`]); PLY/OBJ writers.
//!
//! The library takes bytes and returns plain data: reading files is the caller's job.

mod error;
pub mod format;
pub mod learned;
pub mod maps;
pub mod mesh;
pub mod poisson;
pub mod profile;
mod report;
pub mod rules;
mod sample;
pub mod silhouette;
pub mod sketch;

pub use error::Error;
pub use format::Format;
pub use mesh::{Mesh, PointCloud, Shape};
pub use profile::{suggest_profile, suggest_profile_with, ProfileReason};
pub use report::{part_counts, PartCount};
pub use rules::RulesOptions;
pub use sample::{Guide, GuideSample};
pub use silhouette::Silhouette;

use clipflip_clipart::Clipart;
use clipflip_geom::{Frame, P3};
use clipflip_structure::Structure;

/// How a guide file relates to the clipart.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum GuideFrame {
    /// The file is in the world frame of DESIGN.md (+Y up, +Z front, SVG user units):
    /// it is only rotated into the clipart's view frame.
    World,
    /// The file is rotated as for `World`, then scaled uniformly and moved so that its
    /// projection onto the input view has the bounding box of the clipart silhouette
    /// (centres equal; the scale is the geometric mean of the width and height ratios,
    /// so both fit when the aspect ratios agree) and its depth extent is centred on the
    /// clipart plane `w = 0`. Point clouds are measured by a trimmed bounding box (0.5 %
    /// of the points cut at each end of each axis), so a few outliers do not shrink the
    /// fit. The default for files and maps.
    #[default]
    Fit,
}

impl std::str::FromStr for GuideFrame {
    type Err = Error;
    fn from_str(s: &str) -> Result<GuideFrame, Error> {
        match s {
            "world" => Ok(GuideFrame::World),
            "fit" => Ok(GuideFrame::Fit),
            _ => Err(Error::InvalidOption {
                name: "guide-frame",
                reason: format!("`{s}` is neither `world` nor `fit`"),
            }),
        }
    }
}

/// Where the guide comes from.
#[derive(Clone, Debug)]
pub enum GuideSource<'a> {
    /// The learned model's prediction for this clipart ([`learned::predict`]), sampled on
    /// every instance's slab: `samples` in all.
    Learned {
        prediction: &'a learned::Prediction,
        samples: usize,
    },
    /// The training-free guide computed from the clipart.
    Rules(RulesOptions),
    /// A mesh or point cloud file. `name` (a file name) tells the format when `format`
    /// is `None` and names the file in errors.
    File {
        name: &'a str,
        bytes: &'a [u8],
        format: Option<Format>,
        frame: GuideFrame,
    },
    /// Multi-view maps (`(file name, PNG bytes)`, in view order) and the `view.off`
    /// whose vertices are the camera positions, one per map.
    Maps {
        maps: &'a [(String, Vec<u8>)],
        views: &'a [u8],
        frame: GuideFrame,
    },
}

impl Default for GuideSource<'_> {
    fn default() -> Self {
        GuideSource::Rules(RulesOptions::default())
    }
}

/// Options common to every source.
#[derive(Clone, Debug, PartialEq)]
pub struct GuideOptions {
    /// Seed of the surface sampling (runs with one seed repeat exactly). Default 0.
    pub seed: u64,
    /// Mesh sampling density, in samples per *silhouette area*: a mesh of surface area
    /// `A` (after framing, SVG units²) gets `density · A / A_sil` samples, where `A_sil`
    /// is the area of the clipart's geometry parts, clamped to
    /// `[min_samples, max_samples]`. Tying the density to the clipart, not to absolute
    /// units, makes the count the same for any clipart size; the extrude stage
    /// normalises its cost by sample count, so results do not depend on it beyond
    /// sampling noise. Default 4000 (a closed object about as deep as it is wide has a
    /// surface of 3–6 silhouettes, so 12k–24k samples).
    pub density: f64,
    /// Default 2000.
    pub min_samples: usize,
    /// Default 100 000.
    pub max_samples: usize,
    /// Drop samples outside the silhouette. Default true.
    pub mask: bool,
    /// Samples this close to the silhouette's outline are kept, as a fraction of the
    /// longer side of the silhouette's bounding box. The side walls of a perfect guide
    /// project exactly onto the outline and must not fall either way by rounding, and a
    /// learned guide's walls jitter across it; the extrude stage takes wall samples
    /// within 1 % of that length of a part's outline, so the mask keeps them too.
    /// Default 0.01 (one unit on a 100-unit drawing, 2.5 pixels of a 256² sketch).
    pub mask_tolerance: f64,
}

impl Default for GuideOptions {
    fn default() -> Self {
        GuideOptions {
            seed: 0,
            density: 4000.0,
            min_samples: 2000,
            max_samples: 100_000,
            mask: true,
            mask_tolerance: 0.01,
        }
    }
}

impl GuideOptions {
    fn check(&self) -> Result<(), Error> {
        if !(self.density.is_finite() && self.density > 0.0) {
            return Err(Error::InvalidOption {
                name: "density",
                reason: format!("must be a finite number > 0, got {}", self.density),
            });
        }
        if !(self.mask_tolerance.is_finite() && self.mask_tolerance >= 0.0) {
            return Err(Error::InvalidOption {
                name: "mask_tolerance",
                reason: format!("must be a finite number ≥ 0, got {}", self.mask_tolerance),
            });
        }
        if self.min_samples == 0 || self.min_samples > self.max_samples {
            return Err(Error::InvalidOption {
                name: "min_samples",
                reason: format!(
                    "need 0 < min_samples ≤ max_samples, got {} and {}",
                    self.min_samples, self.max_samples
                ),
            });
        }
        Ok(())
    }
}

/// The guide of a clipart from `source`: samples in the view frame, masked by the
/// silhouette of the geometry parts.
pub fn guide(
    source: &GuideSource,
    clipart: &Clipart,
    structure: &Structure,
    opts: &GuideOptions,
) -> Result<Guide, Error> {
    opts.check()?;
    let silhouette = Silhouette::new(clipart, structure);
    if silhouette.is_empty() {
        return Err(Error::NoSilhouette);
    }
    let frame = structure.frame();
    let samples = match source {
        GuideSource::Learned {
            prediction,
            samples,
        } => learned::samples(clipart, structure, prediction, *samples, opts.seed)?,
        GuideSource::Rules(b) => rules::samples_in(clipart, structure, &silhouette, b, opts.seed)?,
        GuideSource::File {
            name,
            bytes,
            format,
            frame: gf,
        } => {
            let shape = format::read_shape(name, bytes, *format)?;
            shape_samples(shape, &frame, *gf, &silhouette, opts)
        }
        GuideSource::Maps {
            maps,
            views,
            frame: gf,
        } => {
            let cloud = maps::fuse(maps, views, &maps::MapOptions::default())?;
            shape_samples(Shape::Points(cloud), &frame, *gf, &silhouette, opts)
        }
    };
    mask(
        samples,
        &silhouette,
        opts.mask.then_some(opts.mask_tolerance),
    )
}

/// Drops the samples outside the silhouette, keeping those within the relative
/// tolerance of its outline (see [`GuideOptions::mask_tolerance`]); `None` keeps all.
/// An error when no sample is left.
pub fn mask(
    samples: Vec<GuideSample>,
    silhouette: &Silhouette,
    tolerance: Option<f64>,
) -> Result<Guide, Error> {
    let Some(rel) = tolerance else {
        return Ok(Guide {
            samples,
            dropped: 0,
        });
    };
    let tol = silhouette.tolerance(rel);
    let total = samples.len();
    let kept: Vec<GuideSample> = samples
        .into_iter()
        .filter(|s| silhouette.contains_within(Frame::view_to_svg(&s.p), tol))
        .collect();
    let dropped = total - kept.len();
    if kept.is_empty() && total > 0 {
        return Err(Error::AllMasked { dropped });
    }
    Ok(Guide {
        samples: kept,
        dropped,
    })
}

/// A shape (world frame or to be fitted) as view-frame samples: meshes sampled at the
/// density of `opts`, clouds as they are.
pub fn shape_samples(
    mut shape: Shape,
    frame: &Frame,
    guide_frame: GuideFrame,
    silhouette: &Silhouette,
    opts: &GuideOptions,
) -> Vec<GuideSample> {
    shape.map(|p| frame.to_view(p), |n| frame.vector_to_view(n));
    if guide_frame == GuideFrame::Fit {
        fit(&mut shape, silhouette);
    }
    match shape {
        Shape::Mesh(m) => {
            let area = m.area();
            let n = (opts.density * area / silhouette.area().max(f64::MIN_POSITIVE))
                .round()
                .clamp(opts.min_samples as f64, opts.max_samples as f64)
                as usize;
            m.sample(n, opts.seed)
        }
        Shape::Points(c) => c.samples(),
    }
}

/// Scales and moves a view-frame shape onto the silhouette (see [`GuideFrame::Fit`]).
fn fit(shape: &mut Shape, silhouette: &Silhouette) {
    let trim = matches!(shape, Shape::Points(_));
    let pts = shape.points();
    let range = |k: usize| -> (f64, f64) {
        let mut c: Vec<f64> = pts.iter().map(|p| p[k]).collect();
        c.sort_by(f64::total_cmp);
        let cut = if trim { c.len() / 200 } else { 0 };
        (c[cut], c[c.len() - 1 - cut])
    };
    let (u0, u1) = range(0);
    let (v0, v1) = range(1);
    let (w0, w1) = range(2);
    let b = silhouette.bbox();
    // Silhouette in the view frame: u = x, v = −y.
    let (su0, su1, sv0, sv1) = (b.x0, b.x1, -b.y1, -b.y0);
    let rw = (su1 - su0) / (u1 - u0);
    let rh = (sv1 - sv0) / (v1 - v0);
    let ok = |r: f64| r.is_finite() && r > 0.0;
    let s = match (ok(rw), ok(rh)) {
        (true, true) => (rw * rh).sqrt(),
        (true, false) => rw,
        (false, true) => rh,
        (false, false) => 1.0,
    };
    let from = P3::new(0.5 * (u0 + u1), 0.5 * (v0 + v1), 0.5 * (w0 + w1));
    let to = P3::new(0.5 * (su0 + su1), 0.5 * (sv0 + sv1), 0.0);
    shape.map(|p| to + (p - from) * s, |n| n);
}
