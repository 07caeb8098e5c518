//! The suggested profile of a part: its shape across the slab, from its outline and the
//! depth the solver gave it.
//!
//! A rule on shape measures (no learned head predicts profiles yet). Round is right only
//! where the part's cross-section across the view axis is round: a rod, a leg or a tube
//! seen from the side (a bar, whatever its corners) or a ball or a blob (a smooth disc),
//! each about as deep as it is wide. A disc much shallower than it is wide is a wheel or a
//! plate seen face-on: a cylinder along the view axis, which a flat extrusion is exactly.
//! A thick rounded rectangle (a cushion, a housing) is bevelled a little; everything else
//! stays flat, its edges as drawn (the benchmark's box-built truths score it best).

use clipflip_geom::Region;
use clipflip_structure::Profile;

/// A turn of the outline sharper than this (degrees) is a corner.
const CORNER_DEG: f64 = 50.0;
/// Slab depth over the part's width above which a part is thick.
const THICK: f64 = 0.6;
/// Slab depth over width up to which a thick part may be round (as deep as wide).
const ROUND_MAX: f64 = 1.8;
/// Length over width from which a part is a bar.
const ROD_ASPECT: f64 = 3.5;
/// Circularity (4πA/P²) from which a part is a disc or a blob.
const BLOB_CIRCULARITY: f64 = 0.7;
/// Slab depth over width above which a part is a long bar seen end-on, kept flat.
const TOO_DEEP: f64 = 4.0;

/// The learned `round` head's probability from which a part is suggested round. On
/// generated cases it never saw (`cargo run -p clipflip-eval --release --example
/// profiles -- 2 learned`) 0.5 gives precision 1.00 and recall 0.23, 0.2 gives 0.94 and
/// 0.54, 0.1 gives 0.91 and 0.72; on the real clipart of the corpus 0.2 also rounded
/// wings, seats and a tent (judged by eye), so the cautious 0.5 it is.
pub const LEARNED_ROUND: f64 = 0.5;

/// Why a profile was suggested, for listings.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ProfileReason {
    /// Less than [`THICK`]× as deep as it is wide: a board, a panel, a wheel seen
    /// face-on (a cylinder along the view axis is a flat extrusion).
    Thin,
    /// A bar about as deep as it is wide: a rod, a leg, a tube seen from the side.
    Rod,
    /// A disc or blob about as deep as it is wide: a ball, a bulb, a head.
    Blob,
    /// A thick rounded rectangle: a cushion, a housing, a body.
    Cushion,
    /// Thick, but neither: its edges are meant as drawn.
    Other,
    /// Much deeper than wide: a bar seen end-on.
    Deep,
    /// The learned guide reads it as round across the view axis.
    LearnedRound,
    /// The learned guide reads it as not round; the rule's other shapes apply.
    LearnedNotRound,
}

impl ProfileReason {
    pub fn describe(self) -> &'static str {
        match self {
            ProfileReason::Thin => "thinner than wide: a board, panel or wheel",
            ProfileReason::Rod => "a bar as deep as wide: a rod or tube",
            ProfileReason::Blob => "a disc or blob as deep as wide",
            ProfileReason::Cushion => "a thick rounded rectangle",
            ProfileReason::Other => "thick, with its edges as drawn",
            ProfileReason::Deep => "much deeper than wide",
            ProfileReason::LearnedRound => "the learned guide reads it as round",
            ProfileReason::LearnedNotRound => "the learned guide reads it as not round",
        }
    }
}

/// The profile suggested for a region extruded `depth` deep, given the learned guide's
/// probability that the part is round across the view axis where it has one: round from
/// [`LEARNED_ROUND`] up, else the rule's bevel for a thick rounded rectangle, else flat.
/// Without a probability, [`suggest_profile`].
pub fn suggest_profile_with(
    region: &Region,
    depth: f64,
    round: Option<f64>,
) -> (Profile, ProfileReason) {
    let Some(p) = round.filter(|p| p.is_finite()) else {
        return suggest_profile(region, depth);
    };
    if p >= LEARNED_ROUND {
        return (Profile::Round, ProfileReason::LearnedRound);
    }
    match suggest_profile(region, depth) {
        (Profile::Round, _) => (Profile::Flat, ProfileReason::LearnedNotRound),
        other => other,
    }
}

/// The profile suggested for a region extruded `depth` deep (SVG user units).
pub fn suggest_profile(region: &Region, depth: f64) -> (Profile, ProfileReason) {
    let (a, p) = (region.area(), region.perimeter());
    if !(a > 0.0 && p > 0.0 && depth > 0.0) {
        return (Profile::Flat, ProfileReason::Thin);
    }
    // Inscribed radius: A/P for a long strip, 2A/P for a disc; between by circularity.
    let circularity = (4.0 * std::f64::consts::PI * a / (p * p)).clamp(0.0, 1.0);
    let width = 2.0 * a / p * (1.0 + circularity);
    // A strip's length is about half its perimeter, whatever its direction.
    let aspect = (0.5 * p / width).max(1.0);
    let ratio = depth / width;
    if ratio < THICK {
        return (Profile::Flat, ProfileReason::Thin);
    }
    if ratio > TOO_DEEP {
        return (Profile::Flat, ProfileReason::Deep);
    }
    let corners: usize = region.rings().map(|r| corners(r.points())).sum();
    let solid = region.holes().is_empty();
    let as_deep_as_wide = ratio <= ROUND_MAX;
    if as_deep_as_wide && solid && aspect >= ROD_ASPECT && corners <= 4 {
        // A cylinder seen from the side is a rectangle: sharp corners are no objection.
        return (Profile::Round, ProfileReason::Rod);
    }
    let outer = region.outer();
    let bbox = outer.bbox();
    // A disc fills π/4 of its box; a rounded rectangle nearly all of it.
    let rectangular = solid && outer.signed_area().abs() > 0.9 * bbox.width() * bbox.height();
    if as_deep_as_wide && circularity >= BLOB_CIRCULARITY && corners == 0 && !rectangular {
        return (Profile::Round, ProfileReason::Blob);
    }
    if rectangular && corners == 0 {
        (Profile::Bevel { radius: 0.15 }, ProfileReason::Cushion)
    } else {
        (Profile::Flat, ProfileReason::Other)
    }
}

/// The number of sharp corners of a closed ring: turns over [`CORNER_DEG`] between
/// segments (a curve flattened finely turns a little at each point).
fn corners(pts: &[clipflip_geom::Point]) -> usize {
    let n = pts.len();
    if n < 3 {
        return 0;
    }
    let cos_max = CORNER_DEG.to_radians().cos();
    (0..n)
        .filter(|&i| {
            let (a, b, c) = (pts[(i + n - 1) % n], pts[i], pts[(i + 1) % n]);
            let (u, v) = (b - a, c - b);
            let (lu, lv) = (u.hypot(), v.hypot());
            lu > 0.0 && lv > 0.0 && (u.x * v.x + u.y * v.y) / (lu * lv) < cos_max
        })
        .count()
}

#[cfg(test)]
mod tests {
    use super::*;
    use clipflip_geom::{Point, Ring};

    fn ring(pts: &[(f64, f64)]) -> Region {
        Region::new(
            Ring::new(pts.iter().map(|&(x, y)| Point::new(x, y)).collect()).unwrap(),
            vec![],
        )
    }

    fn ellipse(rx: f64, ry: f64) -> Region {
        let pts: Vec<(f64, f64)> = (0..64)
            .map(|i| {
                let t = std::f64::consts::TAU * i as f64 / 64.0;
                (rx * t.cos(), ry * t.sin())
            })
            .collect();
        ring(&pts)
    }

    #[test]
    fn rods_and_blobs_are_round_wheels_and_boards_flat_cushions_bevelled() {
        // A ball 10 wide, 9 deep; a wheel 10 wide, 4 deep (a cylinder along the view).
        assert_eq!(
            suggest_profile(&ellipse(5.0, 5.0), 9.0).1,
            ProfileReason::Blob
        );
        assert_eq!(suggest_profile(&ellipse(5.0, 5.0), 4.0).0, Profile::Flat);
        // A tube 40 × 6, 6 deep; a leg drawn as a sharp rectangle 4 × 30, 4 deep.
        assert_eq!(
            suggest_profile(&ellipse(20.0, 3.0), 6.0).1,
            ProfileReason::Rod
        );
        let leg = ring(&[(0.0, 0.0), (4.0, 0.0), (4.0, 30.0), (0.0, 30.0)]);
        assert_eq!(suggest_profile(&leg, 4.0).1, ProfileReason::Rod);
        // A table top: a disc 40 wide, 2 deep.
        assert_eq!(
            suggest_profile(&ellipse(20.0, 20.0), 2.0).1,
            ProfileReason::Thin
        );
        let mut rounded = Vec::new();
        for (cx, cy, a0) in [
            (28.0, 18.0, 0.0),
            (2.0, 18.0, 90.0),
            (2.0, 2.0, 180.0),
            (28.0, 2.0, 270.0),
        ] {
            for k in 0..=8 {
                let t = (a0 + 90.0 * k as f64 / 8.0f64).to_radians();
                rounded.push((cx + 2.0 * t.cos(), cy + 2.0 * t.sin()));
            }
        }
        let cushion = ring(&rounded);
        assert_eq!(suggest_profile(&cushion, 20.0).1, ProfileReason::Cushion);
        assert_eq!(suggest_profile(&cushion, 3.0).0, Profile::Flat);
        // A box drawn with sharp corners keeps them; so does a roof.
        let crate_ = ring(&[(0.0, 0.0), (30.0, 0.0), (30.0, 20.0), (0.0, 20.0)]);
        assert_eq!(suggest_profile(&crate_, 20.0).1, ProfileReason::Other);
        let roof = ring(&[(0.0, 10.0), (15.0, 0.0), (30.0, 10.0)]);
        assert_eq!(suggest_profile(&roof, 20.0).0, Profile::Flat);
    }
}
