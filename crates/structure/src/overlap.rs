//! Whether two parts overlap, for the default depth order.

use clipflip_geom::{Point, Region};
use i_overlay::core::fill_rule::FillRule;
use i_overlay::core::overlay_rule::OverlayRule;
use i_overlay::float::single::SingleFloatOverlay;

/// The area two regions share.
///
/// Two convex regions without holes (rects, ellipses, most of a clipart's parts) are
/// intersected by clipping one to the other's edges, O(n + m) with a small constant;
/// anything else by the general boolean (i_overlay).
pub fn overlap_area(a: &Region, b: &Region) -> f64 {
    if !a.bbox().overlaps(b.bbox()) {
        return 0.0;
    }
    if let (Some(pa), Some(pb)) = (convex(a), convex(b)) {
        return convex_overlap(pa, pb);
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

/// The outline of a region without holes whose turns all go one way.
fn convex(r: &Region) -> Option<&[Point]> {
    if !r.holes().is_empty() {
        return None;
    }
    let p = r.outer().points();
    let n = p.len();
    if n < 3 {
        return None;
    }
    let (mut pos, mut neg) = (false, false);
    for i in 0..n {
        let (a, b, c) = (p[i], p[(i + 1) % n], p[(i + 2) % n]);
        let t = (b - a).cross(c - b);
        pos |= t > 0.0;
        neg |= t < 0.0;
        if pos && neg {
            return None;
        }
    }
    Some(p)
}

/// The area of the intersection of two convex polygons (Sutherland–Hodgman).
fn convex_overlap(a: &[Point], b: &[Point]) -> f64 {
    let orient = signed_area(b).signum();
    let mut poly: Vec<Point> = a.to_vec();
    let mut next = Vec::with_capacity(a.len() + b.len());
    let m = b.len();
    for j in 0..m {
        let (e0, e1) = (b[j], b[(j + 1) % m]);
        let inside = |p: Point| orient * (e1 - e0).cross(p - e0) >= 0.0;
        next.clear();
        let k = poly.len();
        for i in 0..k {
            let (p, q) = (poly[i], poly[(i + 1) % k]);
            let (ip, iq) = (inside(p), inside(q));
            if ip {
                next.push(p);
            }
            if ip != iq {
                let (dp, dq) = ((e1 - e0).cross(p - e0), (e1 - e0).cross(q - e0));
                let t = dp / (dp - dq);
                next.push(p + (q - p) * t);
            }
        }
        std::mem::swap(&mut poly, &mut next);
        if poly.len() < 3 {
            return 0.0;
        }
    }
    signed_area(&poly).abs()
}

fn signed_area(p: &[Point]) -> f64 {
    let n = p.len();
    0.5 * (0..n)
        .map(|i| {
            let (a, b) = (p[i], p[(i + 1) % n]);
            a.x * b.y - b.x * a.y
        })
        .sum::<f64>()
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

    #[test]
    fn convex_clipping_agrees_with_the_general_boolean() {
        let ring = |n: usize, cx: f64, r: f64, cw: bool| {
            let mut pts: Vec<Point> = (0..n)
                .map(|k| {
                    let t = k as f64 / n as f64 * std::f64::consts::TAU;
                    Point::new(cx + r * t.cos(), 50.0 + r * t.sin())
                })
                .collect();
            if cw {
                pts.reverse();
            }
            Region::new(clipflip_geom::Ring::new(pts).unwrap(), Vec::new())
        };
        for (a, b) in [
            (ring(40, 40.0, 20.0, false), ring(7, 55.0, 15.0, true)),
            (ring(5, 40.0, 20.0, true), ring(64, 41.0, 30.0, false)),
            (ring(4, 0.0, 5.0, false), ring(4, 100.0, 5.0, false)),
        ] {
            let general = {
                let contours = |r: &Region| -> Vec<Vec<[f64; 2]>> {
                    r.rings()
                        .map(|ring| ring.points().iter().map(|p| [p.x, p.y]).collect())
                        .collect()
                };
                contours(&a)
                    .overlay(&contours(&b), OverlayRule::Intersect, FillRule::EvenOdd)
                    .iter()
                    .flatten()
                    .map(|c| {
                        let pts: Vec<Point> = c.iter().map(|q| Point::new(q[0], q[1])).collect();
                        signed_area(&pts).abs()
                    })
                    .sum::<f64>()
            };
            let fast = overlap_area(&a, &b);
            // i_overlay snaps to its integer grid: agreement to 1e-6.
            assert!(
                (fast - general).abs() <= 1e-6 * (1.0 + general),
                "{fast} vs {general}"
            );
        }
    }
}
