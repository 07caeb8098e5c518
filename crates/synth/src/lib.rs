//! Procedural multi-view clipart with ground truth, for ClipFlip's learned guide.
//!
//! The paper's guide breaks on clipart because "the geometric styles of clipart and the
//! shapes in their training dataset differ", and names the fix it could not afford:
//! "re-train their model with a huge clipart dataset; however, collecting large numbers
//! of clipart with multiple viewpoints is expensive". We know how to turn a 3D assembly
//! into clipart, so we make that dataset:
//!
//! 1. An [`Object`] is an assembly of 3D parts ([`Solid`]: prisms of any profile along a
//!    world axis, tapered or not, and ellipsoids) made by a per-category part grammar
//!    ([`categories`]) with random proportions, optional parts and part counts, painted
//!    from a per-object [`Palette`].
//! 2. [`draw`] draws it from a [`Camera`] — the axis views and three-quarter views —
//!    the way clipart is drawn (see [`draw`](crate::draw) for the rules): back-to-front
//!    paint order, coinciding copies drawn once, hidden parts left out, shading paths,
//!    details on faces, optional black line layers.
//! 3. Each [`Drawing`] carries its [`Truth`]: per element its role (geometry or shading),
//!    the instances it stands for and each instance's slab `[z − d/2, z + d/2]` along the
//!    view axis; per drawing the object's depth and the view.
//!
//! Everything is deterministic from a seed: [`dataset_drawings`] gives the drawings of
//! object `index` of a category, so a dataset of any size is a range of indices, made in
//! any order on any number of threads with the same result.

pub mod camera;
pub mod categories;
mod draw;
pub mod mesh;
pub mod object;
mod order;
pub mod palette;
pub mod plane;
mod shading;
pub mod solid;
mod svg;
pub mod truth;

pub use camera::{Camera, CameraSpec};
pub use categories::{categories, category, view_weight, Category};
pub use draw::{draw, Drawing, Framing, Style};
pub use object::{Builder, Face, Object, Part};
pub use palette::{Mat, Palette, Theme};
pub use solid::{Axis, Profile, Solid};
pub use truth::{ElementRole, ElementTruth, Slab, Truth};

use clipflip_geom::{Rng, View};

/// What a dataset holds.
#[derive(Clone, Debug, PartialEq)]
pub struct DatasetOptions {
    /// The dataset's seed: every object's seed derives from it, its category and index.
    pub seed: u64,
    /// Share of objects also drawn from three-quarter views (one or two of them).
    /// Default 0.4.
    pub three_quarter: f64,
}

impl Default for DatasetOptions {
    fn default() -> DatasetOptions {
        DatasetOptions {
            seed: 1,
            three_quarter: 0.4,
        }
    }
}

/// The seed of object `index` of `category` in a dataset seeded `seed`.
pub fn object_seed(seed: u64, category: &str, index: u64) -> u64 {
    // FNV-1a of the name, then mixed with the seed and index through SplitMix64.
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in category.bytes() {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x100_0000_01b3);
    }
    let mut r = Rng::new(h ^ seed.rotate_left(32) ^ index.wrapping_mul(0x9e37_79b9_7f4a_7c15));
    r.next_u64()
}

/// The cameras object drawings are made from: the five axis views (front, back, left,
/// right, top) and, for a share of objects, one or two three-quarter views (a horizontal
/// view turned 15–35° either way and raised 10–30°).
pub fn cameras(rng: &mut Rng, three_quarter: f64) -> Vec<Camera> {
    let mut out: Vec<Camera> = [View::Front, View::Back, View::Left, View::Right, View::Top]
        .into_iter()
        .map(Camera::axis)
        .collect();
    if rng.unit() < three_quarter {
        let n = 1 + rng.below(2);
        for _ in 0..n {
            let base = [
                View::Front,
                View::Front,
                View::Right,
                View::Left,
                View::Back,
            ][rng.below(5)];
            let sign = if rng.unit() < 0.5 { -1.0 } else { 1.0 };
            let turn = sign * rng.range(15.0, 35.0);
            let raise = rng.range(10.0, 30.0);
            out.push(Camera::turned(base, turn, raise));
        }
    }
    out
}

/// Every drawing of object `index` of `category`: the object, each of its cameras, each
/// drawing in its own random [`Style`].
pub fn dataset_drawings(category: &Category, index: u64, opts: &DatasetOptions) -> Vec<Drawing> {
    let seed = object_seed(opts.seed, category.name, index);
    let object = category.object(seed);
    let mut rng = Rng::new(seed ^ 0xca3e_7a5c_0000_0001);
    let cams = cameras(&mut rng, opts.three_quarter);
    cams.iter()
        .map(|c| {
            let style = Style::random(&mut rng);
            draw(&object, c, &style, seed)
        })
        .collect()
}
