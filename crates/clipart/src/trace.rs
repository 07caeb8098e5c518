//! Which stroke-only subpaths trace the boundaries of fills (a line layer over a colour
//! layer, as OpenMoji draws everything), and which parts they trace.
//!
//! A subpath's centreline is sampled at most [`MAX_SAMPLES`] times; a sample traces a
//! part when it lies within [`NEAR`] × the stroke width of that part's boundary. A
//! subpath of which at least [`TRACED_SHARE`] of the samples trace some part is an
//! outline, not geometry; each part it traces collects the length it traced, and a part
//! traced along at least [`OUTLINED_SHARE`] of its perimeter takes that stroke as its
//! outline style.

use std::collections::HashMap;

use clipflip_geom::{segment_distance, Point, Rect, Region};

/// A sample within this many stroke widths of a boundary lies on it: half a width is
/// where the stroke's own edge is, and a line layer drawn over a fill widened by its own
/// stroke of the same width sits that far from the widened boundary.
pub(crate) const NEAR: f64 = 0.55;
/// Share of a subpath's samples that must trace a boundary for it to be an outline.
pub(crate) const TRACED_SHARE: f64 = 0.75;
/// Share of a part's perimeter that a stroke must trace to be its outline style.
pub(crate) const OUTLINED_SHARE: f64 = 0.3;
/// Samples per subpath at most (and one every half stroke width at least as far apart):
/// the classification costs by the sample, not by the path's length.
pub(crate) const MAX_SAMPLES: usize = 400;
/// Grid cells per side at most, so that a tiny stroke width cannot make the grid huge.
const MAX_CELLS_PER_SIDE: f64 = 512.0;

/// The boundaries of the fill parts, bucketed on a grid.
pub(crate) struct Boundaries {
    origin: Point,
    cell: f64,
    /// Segments with the index of the part they bound.
    segments: Vec<(Point, Point, usize)>,
    cells: HashMap<(i64, i64), Vec<u32>>,
}

impl Boundaries {
    /// `regions`: (part index, region); `reach`: the largest distance a query asks for.
    pub fn new<'a>(
        regions: impl IntoIterator<Item = (usize, &'a Region)>,
        extent: Rect,
        reach: f64,
    ) -> Boundaries {
        let side = extent.width().max(extent.height()).max(1e-9);
        let cell = reach.max(side / MAX_CELLS_PER_SIDE).max(1e-12);
        let mut b = Boundaries {
            origin: Point::new(extent.x0, extent.y0),
            cell,
            segments: Vec::new(),
            cells: HashMap::new(),
        };
        for (part, region) in regions {
            for ring in region.rings() {
                for (p, q) in ring.edges() {
                    let k = b.segments.len() as u32;
                    b.segments.push((p, q, part));
                    // Listed in the cells along it, a cell's length at a time: a long
                    // diagonal edge visits as many cells as it is long (at most
                    // √2 · MAX_CELLS_PER_SIDE stretches), not every cell of its box.
                    let pieces = ((q - p).hypot() / cell)
                        .ceil()
                        .clamp(1.0, 2.0 * MAX_CELLS_PER_SIDE);
                    let n = pieces as usize;
                    for t in 0..n {
                        let a = p + (q - p) * (t as f64 / pieces);
                        let c = p + (q - p) * ((t + 1) as f64 / pieces);
                        let (i0, j0) = b.key(Point::new(a.x.min(c.x), a.y.min(c.y)));
                        let (i1, j1) = b.key(Point::new(a.x.max(c.x), a.y.max(c.y)));
                        for i in i0..=i1 {
                            for j in j0..=j1 {
                                let list = b.cells.entry((i, j)).or_default();
                                if list.last() != Some(&k) {
                                    list.push(k);
                                }
                            }
                        }
                    }
                }
            }
        }
        b
    }

    fn key(&self, p: Point) -> (i64, i64) {
        let f = |v: f64, o: f64| {
            let c = ((v - o) / self.cell).floor();
            c.clamp(-1e6, 1e6) as i64
        };
        (f(p.x, self.origin.x), f(p.y, self.origin.y))
    }

    /// The parts with a boundary within `r` of `p` (`r` at most the grid's reach), into
    /// `out` (cleared first).
    pub fn near(&self, p: Point, r: f64, out: &mut Vec<usize>) {
        out.clear();
        let (i, j) = self.key(p);
        let span = (r / self.cell).ceil().max(1.0) as i64;
        for di in -span..=span {
            for dj in -span..=span {
                let Some(list) = self.cells.get(&(i + di, j + dj)) else {
                    continue;
                };
                for &k in list {
                    let (a, b, part) = self.segments[k as usize];
                    if !out.contains(&part) && segment_distance(p, a, b) <= r {
                        out.push(part);
                    }
                }
            }
        }
    }
}

/// Whether the centreline of a stroke `width` wide traces the boundaries in `index`
/// (those of the parts `keep` accepts), and the length it traced along each part.
pub(crate) fn trace(
    index: &Boundaries,
    centre: &crate::parse::Subpath,
    width: f64,
    keep: impl Fn(usize) -> bool,
    near: &mut Vec<usize>,
) -> (bool, Vec<(usize, f64)>) {
    let r = NEAR * width;
    let mut hits: Vec<(usize, f64)> = Vec::new();
    let (mut on, mut total) = (0.0, 0.0);
    // Counts too: a zero-length subpath (the dot of a round cap) is one sample of no
    // length.
    let (mut n_on, mut n) = (0usize, 0usize);
    for (q, len) in samples(&centre.points, centre.closed, 0.5 * width) {
        total += len;
        n += 1;
        index.near(q, r, near);
        near.retain(|&f| keep(f));
        if !near.is_empty() {
            on += len;
            n_on += 1;
        }
        for &f in near.iter() {
            match hits.iter_mut().find(|h| h.0 == f) {
                Some(h) => h.1 += len,
                None => hits.push((f, len)),
            }
        }
    }
    let is_outline = if total > 0.0 {
        on >= TRACED_SHARE * total
    } else {
        n > 0 && n_on as f64 >= TRACED_SHARE * n as f64
    };
    (is_outline, hits)
}

/// Points along a polyline about `step` apart (at most [`MAX_SAMPLES`]), each with the
/// length it stands for.
pub(crate) fn samples(points: &[Point], closed: bool, step: f64) -> Vec<(Point, f64)> {
    let mut segs: Vec<(Point, Point)> = points.windows(2).map(|w| (w[0], w[1])).collect();
    if closed && points.len() > 2 {
        segs.push((points[points.len() - 1], points[0]));
    }
    let length: f64 = segs.iter().map(|(a, b)| (*b - *a).hypot()).sum();
    if !(length.is_finite() && length > 0.0) {
        return points.first().map(|p| vec![(*p, 0.0)]).unwrap_or_default();
    }
    let n = ((length / step.max(1e-12)).ceil() as usize).clamp(1, MAX_SAMPLES);
    let each = length / n as f64;
    let mut out = Vec::with_capacity(n);
    // Sample at the middle of each of n equal stretches.
    let mut target = 0.5 * each;
    let mut walked = 0.0;
    for (a, b) in segs {
        let len = (b - a).hypot();
        while target <= walked + len && out.len() < n {
            let t = if len > 0.0 {
                (target - walked) / len
            } else {
                0.0
            };
            out.push((a + (b - a) * t, each));
            target += each;
        }
        walked += len;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use clipflip_geom::Ring;

    fn square(x: f64, y: f64, s: f64) -> Region {
        let pts = vec![
            Point::new(x, y),
            Point::new(x + s, y),
            Point::new(x + s, y + s),
            Point::new(x, y + s),
        ];
        Region::new(Ring::new(pts).unwrap(), Vec::new())
    }

    #[test]
    fn near_finds_the_parts_whose_boundary_is_close() {
        let a = square(0.0, 0.0, 10.0);
        let b = square(10.0, 0.0, 10.0);
        let idx = Boundaries::new([(0, &a), (1, &b)], Rect::new(0.0, 0.0, 20.0, 10.0), 1.0);
        let mut out = Vec::new();
        idx.near(Point::new(10.2, 5.0), 0.5, &mut out);
        out.sort();
        assert_eq!(out, [0, 1], "the shared edge bounds both");
        idx.near(Point::new(5.0, 5.0), 0.5, &mut out);
        assert!(out.is_empty());
        idx.near(Point::new(15.0, 9.8), 0.5, &mut out);
        assert_eq!(out, [1]);
    }

    #[test]
    fn a_long_diagonal_edge_is_found_along_its_length() {
        let pts = vec![
            Point::new(0.0, 0.0),
            Point::new(100.0, 100.0),
            Point::new(0.0, 100.0),
        ];
        let tri = Region::new(Ring::new(pts).unwrap(), Vec::new());
        let idx = Boundaries::new([(0, &tri)], Rect::new(0.0, 0.0, 100.0, 100.0), 0.1);
        // Far fewer cells than the diagonal's box (512 × 512).
        assert!(idx.cells.len() < 5_000, "{}", idx.cells.len());
        let mut out = Vec::new();
        idx.near(Point::new(37.05, 37.0), 0.1, &mut out);
        assert_eq!(out, [0]);
        idx.near(Point::new(60.0, 50.0), 0.1, &mut out);
        assert!(out.is_empty());
    }

    #[test]
    fn samples_are_spread_evenly_and_bounded() {
        let line = [Point::new(0.0, 0.0), Point::new(10.0, 0.0)];
        let s = samples(&line, false, 1.0);
        assert_eq!(s.len(), 10);
        assert!((s[0].0.x - 0.5).abs() < 1e-9 && (s[9].0.x - 9.5).abs() < 1e-9);
        assert!((s.iter().map(|x| x.1).sum::<f64>() - 10.0).abs() < 1e-9);
        let long = [Point::new(0.0, 0.0), Point::new(1e6, 0.0)];
        assert_eq!(samples(&long, false, 1e-3).len(), MAX_SAMPLES);
    }
}
