//! The suggested profile of a part: its shape across the slab, from its outline and the
//! depth the solver gave it.
//!
//! A rule on shape measures (no learned head predicts profiles yet): a part is *thick*
//! when its slab is at least 0.4× as deep as the part is wide (twice its inscribed
//! radius, estimated from area and perimeter); a thin part is a board or a panel and
//! stays flat. A thick part whose outline has no sharp corner (a curve: a rod, a tube, a
//! wheel, a blob) is round, unless it is a rounded rectangle that is not a bar (a
//! screen's housing, a cushion: bevelled); a thick part drawn as a rectangle with sharp
//! corners (a seat, a cabinet) is bevelled a little; any other polygon (a roof, a fin, a
//! triangle) stays flat, as its corners are meant sharp.

use clipflip_geom::Region;
use clipflip_structure::Profile;

/// A turn of the outline sharper than this (degrees) is a corner.
const CORNER_DEG: f64 = 50.0;
/// Slab depth over the part's width above which a part is thick.
const THICK: f64 = 0.4;
/// Slab depth over width above which a part is a long bar seen end-on, kept flat.
const TOO_DEEP: f64 = 4.0;

/// Why a profile was suggested, for listings.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ProfileReason {
    /// Thinner than [`THICK`]× its width: a board or a panel.
    Thin,
    /// Thick, with a smooth outline.
    Smooth,
    /// Thick, a rectangle with sharp corners.
    Boxy,
    /// Thick, a polygon with sharp corners other than a rectangle.
    Angular,
    /// Much deeper than wide.
    Deep,
}

impl ProfileReason {
    pub fn describe(self) -> &'static str {
        match self {
            ProfileReason::Thin => "thin: a board or panel",
            ProfileReason::Smooth => "thick with a smooth outline",
            ProfileReason::Boxy => "thick rectangle",
            ProfileReason::Angular => "sharp-cornered polygon",
            ProfileReason::Deep => "much deeper than wide",
        }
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
    let ratio = depth / width;
    if ratio < THICK {
        return (Profile::Flat, ProfileReason::Thin);
    }
    if ratio > TOO_DEEP {
        return (Profile::Flat, ProfileReason::Deep);
    }
    let corners: usize = region.rings().map(|r| corners(r.points())).sum();
    let outer = region.outer();
    let bbox = outer.bbox();
    let (bw, bh) = (bbox.width(), bbox.height());
    let rectangular = region.holes().is_empty() && outer.signed_area().abs() > 0.9 * bw * bh;
    let elongated = bw.max(bh) > 2.5 * bw.min(bh);
    if corners == 0 {
        // A rounded rectangle that is not a bar (a screen's housing, a cushion) keeps
        // its flat faces, rounded at the edges; a rod, a wheel or a blob is round.
        if rectangular && !elongated {
            return (Profile::Bevel { radius: 0.25 }, ProfileReason::Boxy);
        }
        return (Profile::Round, ProfileReason::Smooth);
    }
    if corners == 4 && region.holes().is_empty() && outer.signed_area().abs() > 0.97 * bw * bh {
        (Profile::Bevel { radius: 0.15 }, ProfileReason::Boxy)
    } else {
        (Profile::Flat, ProfileReason::Angular)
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
    fn rods_and_blobs_are_round_boards_flat_cushions_bevelled() {
        // A wheel 10 wide, 4 deep.
        assert_eq!(suggest_profile(&ellipse(5.0, 5.0), 4.0).0, Profile::Round);
        // A tube 40 × 6, 6 deep.
        assert_eq!(suggest_profile(&ellipse(20.0, 3.0), 6.0).0, Profile::Round);
        // A table top: a disc 40 wide, 2 deep.
        assert_eq!(
            suggest_profile(&ellipse(20.0, 20.0), 2.0).1,
            ProfileReason::Thin
        );
        let cushion = ring(&[(0.0, 0.0), (30.0, 0.0), (30.0, 10.0), (0.0, 10.0)]);
        assert_eq!(suggest_profile(&cushion, 12.0).1, ProfileReason::Boxy);
        assert_eq!(suggest_profile(&cushion, 1.0).0, Profile::Flat);
        let mut rounded = Vec::new();
        for (cx, cy, a0) in [
            (28.0, 8.0, 0.0),
            (2.0, 8.0, 90.0),
            (2.0, 2.0, 180.0),
            (28.0, 2.0, 270.0),
        ] {
            for k in 0..=8 {
                let t = (a0 + 90.0 * k as f64 / 8.0f64).to_radians();
                rounded.push((cx + 2.0 * t.cos(), cy + 2.0 * t.sin()));
            }
        }
        let housing = ring(
            &rounded
                .iter()
                .map(|&(x, y)| (x * 0.5, y * 1.5))
                .collect::<Vec<_>>(),
        );
        assert_eq!(suggest_profile(&housing, 10.0).1, ProfileReason::Boxy);
        assert_eq!(suggest_profile(&ring(&rounded), 8.0).0, Profile::Round);
        let roof = ring(&[(0.0, 10.0), (15.0, 0.0), (30.0, 10.0)]);
        assert_eq!(suggest_profile(&roof, 20.0).1, ProfileReason::Angular);
    }
}
