//! Whether two parts overlap, for the default depth order.

use clipflip_geom::Region;
use i_overlay::core::fill_rule::FillRule;
use i_overlay::core::overlay_rule::OverlayRule;
use i_overlay::float::single::SingleFloatOverlay;

/// The area two regions share.
pub fn overlap_area(a: &Region, b: &Region) -> f64 {
    if !a.bbox().overlaps(b.bbox()) {
        return 0.0;
    }
    let contours = |r: &Region| -> Vec<Vec<[f64; 2]>> {
        r.rings()
            .map(|ring| ring.points().iter().map(|p| [p.x, p.y]).collect())
            .collect()
    };
    let shapes = contours(a).overlay(&contours(b), OverlayRule::Intersect, FillRule::EvenOdd);
    shapes
        .iter()
        .map(|shape| {
            shape
                .iter()
                .map(|c| {
                    let n = c.len();
                    0.5 * (0..n)
                        .map(|i| {
                            let (p, q) = (c[i], c[(i + 1) % n]);
                            p[0] * q[1] - q[0] * p[1]
                        })
                        .sum::<f64>()
                })
                .sum::<f64>()
                .abs()
        })
        .sum()
}

/// The shared area above which two parts count as overlapping: 0.1% of the smaller
/// part's area. Parts that merely share an edge intersect in numerical dust (or a
/// hairline seam a drawing program left), far below this; a real overlap, even a leg
/// tucked 1% under a seat, is above it.
pub fn overlap_tolerance(a: &Region, b: &Region) -> f64 {
    1e-3 * a.area().min(b.area())
}

#[cfg(test)]
mod tests {
    use super::*;
    use clipflip_geom::Rect;

    #[test]
    fn touching_rects_do_not_overlap_and_crossing_ones_do() {
        let a = Region::rect(Rect::new(0.0, 0.0, 10.0, 10.0));
        let b = Region::rect(Rect::new(10.0, 0.0, 20.0, 10.0));
        let c = Region::rect(Rect::new(5.0, 5.0, 15.0, 15.0));
        assert!(overlap_area(&a, &b) <= overlap_tolerance(&a, &b));
        assert!((overlap_area(&a, &c) - 25.0).abs() < 1e-6);
    }
}
