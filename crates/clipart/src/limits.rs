//! Bounds on what a clipart may cost, checked before the work they bound.
//!
//! A few hundred bytes of SVG can ask for unbounded work: curves that flatten into
//! millions of points, one path that crosses itself millions of times (the fill rule's
//! resolution makes a vertex of every crossing), thousands of shapes stacked on each
//! other (every later stage looks at each overlapping pair). Each limit stops such input
//! with its own message in well under a second, far above anything real clipart needs:
//! the largest Twemoji and OpenMoji files have under 100 elements, under 100,000
//! flattened points and under 5,000 overlapping pairs.

use clipflip_geom::{Point, Rect};

use crate::Error;

/// The limits of [`Clipart::from_svg`](crate::Clipart::from_svg) (in
/// [`ParseOptions::limits`](crate::ParseOptions)).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Limits {
    /// Parts (regions after the fill rule). Default 2,000.
    pub parts: usize,
    /// Points of all flattened paths together. Default 1,000,000 (16 MB of points).
    pub vertices: usize,
    /// Self-crossings of one path's edges before its fill rule is resolved. Default
    /// 100,000: each becomes a vertex of the resolved region, and their number can grow
    /// with the square of the path's size.
    pub crossings: usize,
    /// Pairs of parts whose bounding boxes overlap: the pairs the structure stage tests
    /// exactly and the guides and the solver relate. Default 20,000.
    pub overlapping_pairs: usize,
}

impl Default for Limits {
    fn default() -> Limits {
        Limits {
            parts: 2_000,
            vertices: 1_000_000,
            crossings: 100_000,
            overlapping_pairs: 20_000,
        }
    }
}

impl Limits {
    /// No limits (for benchmarks of the stages at scale).
    pub fn none() -> Limits {
        Limits {
            parts: usize::MAX,
            vertices: usize::MAX,
            crossings: usize::MAX,
            overlapping_pairs: usize::MAX,
        }
    }
}

/// The error for a limit passed.
pub(crate) fn exceeded(what: String, element: Option<String>, limit: usize) -> Error {
    Error::Limit {
        what,
        element,
        limit,
    }
}

/// Whether more than `limit` pairs of `boxes` overlap, by a sweep along x that stops at
/// the first pair past the limit: O(n log n + min(pairs, limit)).
pub(crate) fn overlapping_pairs_exceed(boxes: &[Rect], limit: usize) -> bool {
    let mut order: Vec<usize> = (0..boxes.len()).collect();
    order.sort_by(|&a, &b| boxes[a].x0.total_cmp(&boxes[b].x0));
    let mut active: Vec<usize> = Vec::new();
    let mut pairs = 0usize;
    for &i in &order {
        let b = boxes[i];
        active.retain(|&j| boxes[j].x1 >= b.x0);
        for &j in &active {
            let o = boxes[j];
            if o.y0 <= b.y1 && b.y0 <= o.y1 {
                pairs += 1;
                if pairs > limit {
                    return true;
                }
            }
        }
        active.push(i);
    }
    false
}

/// Whether the closed polylines' edges cross each other more than `limit` times (a lower
/// bound is enough: it stops at the first crossing past the limit).
///
/// Edges are binned on a uniform grid of about one cell per edge over the rings' box, and
/// pairs are tested within a cell (a pair sharing several cells is counted once, in the
/// first cell both reach). Real outlines have short edges, a few cells each and a few per
/// cell, so this is near-linear. The work is capped — cell entries at `8 × edges + 4M`
/// (at most ~50 MB), pair tests at `64 × edges + 50M` (a fraction of a second) — and a
/// path past a cap counts as too complex: only many long edges crossing one area reach
/// it, and those cross each other a number of times quadratic in their count.
pub(crate) fn crossings_exceed(rings: &[&[Point]], limit: usize) -> bool {
    let edges: Vec<(Point, Point)> = rings
        .iter()
        .flat_map(|r| (0..r.len()).map(move |i| (r[i], r[(i + 1) % r.len()])))
        .filter(|(a, b)| a != b)
        .collect();
    let n = edges.len();
    if n < 4 {
        return false;
    }
    let mut bb = Rect::new(f64::INFINITY, f64::INFINITY, -f64::INFINITY, -f64::INFINITY);
    for (a, b) in &edges {
        bb = bb.union_pt(*a).union_pt(*b);
    }
    let side = ((n as f64).sqrt().ceil() as usize).clamp(1, 2048);
    let (w, h) = (bb.width().max(1e-12), bb.height().max(1e-12));
    let cell = |p: Point| -> (usize, usize) {
        let cx = ((p.x - bb.x0) / w * side as f64) as usize;
        let cy = ((p.y - bb.y0) / h * side as f64) as usize;
        (cx.min(side - 1), cy.min(side - 1))
    };
    let mut bins: Vec<Vec<u32>> = vec![Vec::new(); side * side];
    let mut entries = 0usize;
    for (k, (a, b)) in edges.iter().enumerate() {
        let (ca, cb) = (cell(*a), cell(*b));
        for cx in ca.0.min(cb.0)..=ca.0.max(cb.0) {
            for cy in ca.1.min(cb.1)..=ca.1.max(cb.1) {
                bins[cy * side + cx].push(k as u32);
                entries += 1;
                if entries > ENTRY_CAP_PER_EDGE * n + ENTRY_CAP {
                    return true;
                }
            }
        }
    }
    let cap = TEST_CAP_PER_EDGE * n + TEST_CAP;
    let (mut tests, mut found) = (0usize, 0usize);
    for (c, bin) in bins.iter().enumerate() {
        let (cx, cy) = (c % side, c / side);
        for (x, &i) in bin.iter().enumerate() {
            for &j in &bin[x + 1..] {
                let (i, j) = (i as usize, j as usize);
                // Neighbours along a ring share an end point, not a crossing.
                if j == i + 1 || (i == 0 && j == n - 1) {
                    continue;
                }
                tests += 1;
                if tests > cap {
                    return true;
                }
                let (p, q) = (edges[i], edges[j]);
                // Counted in the first cell both edges' boxes reach.
                let lo = |e: (Point, Point)| cell(Point::new(e.0.x.min(e.1.x), e.0.y.min(e.1.y)));
                let (li, lj) = (lo(p), lo(q));
                if (li.0.max(lj.0), li.1.max(lj.1)) != (cx, cy) {
                    continue;
                }
                if proper_cross(p, q) {
                    found += 1;
                    if found > limit {
                        return true;
                    }
                }
            }
        }
    }
    false
}

const ENTRY_CAP_PER_EDGE: usize = 8;
const ENTRY_CAP: usize = 4_000_000;
const TEST_CAP_PER_EDGE: usize = 64;
const TEST_CAP: usize = 50_000_000;

/// Whether two segments cross at a point inside both.
fn proper_cross((a, b): (Point, Point), (c, d): (Point, Point)) -> bool {
    let orient = |p: Point, q: Point, r: Point| (q - p).cross(r - p);
    let (d1, d2) = (orient(a, b, c), orient(a, b, d));
    let (d3, d4) = (orient(c, d, a), orient(c, d, b));
    d1 * d2 < 0.0 && d3 * d4 < 0.0
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lcg(seed: &mut u64) -> f64 {
        *seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (*seed >> 11) as f64 / (1u64 << 53) as f64
    }

    #[test]
    fn a_random_polygon_crosses_itself_quadratically_and_a_circle_never() {
        let mut seed = 7;
        let random: Vec<Point> = (0..2_000)
            .map(|_| Point::new(lcg(&mut seed) * 100.0, lcg(&mut seed) * 100.0))
            .collect();
        assert!(crossings_exceed(&[&random], 10_000));
        let circle: Vec<Point> = (0..20_000)
            .map(|k| {
                let t = k as f64 / 20_000.0 * std::f64::consts::TAU;
                Point::new(50.0 + 40.0 * t.cos(), 50.0 + 40.0 * t.sin())
            })
            .collect();
        assert!(!crossings_exceed(&[&circle], 0));
        // A figure eight crosses once.
        let eight =
            [(0.0, 0.0), (10.0, 10.0), (10.0, 0.0), (0.0, 10.0)].map(|(x, y)| Point::new(x, y));
        assert!(!crossings_exceed(&[&eight], 1));
        assert!(crossings_exceed(&[&eight], 0));
    }

    #[test]
    fn overlapping_boxes_are_counted_up_to_the_limit() {
        let stack: Vec<Rect> = (0..100)
            .map(|i| Rect::new(i as f64, 0.0, i as f64 + 200.0, 10.0))
            .collect();
        assert!(overlapping_pairs_exceed(&stack, 4_949));
        assert!(!overlapping_pairs_exceed(&stack, 4_950));
        let row: Vec<Rect> = (0..100)
            .map(|i| Rect::new(2.0 * i as f64, 0.0, 2.0 * i as f64 + 1.0, 1.0))
            .collect();
        assert!(!overlapping_pairs_exceed(&row, 0));
    }
}
