//! A uniform grid over axis-aligned boxes, for finding the boxes that may meet a given
//! one without looking at every box.
//!
//! Hidden-surface removal tests every face against the faces whose image boxes overlap
//! its own. A sweep by the boxes' left sides still visits, for each face, every face that
//! starts left of its right side: about half of them, so the scan grows with the square
//! of the face count (24,000 steps for 1,400 overlapping pairs on a 195-face view). The
//! grid visits only the faces registered in the cells a box covers.

/// Whether two boxes `[x0, y0, x1, y1]` overlap (touching counts).
pub(crate) fn overlaps(a: &[f64; 4], b: &[f64; 4]) -> bool {
    a[0] <= b[2] && b[0] <= a[2] && a[1] <= b[3] && b[1] <= a[3]
}

/// Boxes `[x0, y0, x1, y1]` by the cells of a uniform grid they cover, stored flat
/// (compressed rows: `items[starts[c]..starts[c + 1]]` are the boxes of cell `c`).
pub(crate) struct BoxGrid {
    origin: [f64; 2],
    /// Cells per unit length along x and y.
    scale: [f64; 2],
    cols: usize,
    rows: usize,
    starts: Vec<u32>,
    items: Vec<u32>,
    /// Boxes over many cells, reported by every query.
    large: Vec<u32>,
    /// Per box, the query that last reported it (so that a box in several cells is
    /// reported once).
    seen: Vec<u32>,
    query: u32,
}

impl BoxGrid {
    /// The grid of `boxes`, with about as many cells as boxes (at most 64 × 64). Boxes
    /// with a NaN side, or inverted, are never reported; boxes reaching to infinity
    /// are, in the cells at the grid's edge.
    pub fn new(boxes: &[[f64; 4]]) -> BoxGrid {
        let valid = |b: &[f64; 4]| !b.iter().any(|v| v.is_nan()) && b[0] <= b[2] && b[1] <= b[3];
        // The extent of the finite boxes: the cells cover it, the rest go to the edges.
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for b in boxes
            .iter()
            .filter(|b| valid(b) && b.iter().all(|v| v.is_finite()))
        {
            for k in 0..2 {
                lo[k] = lo[k].min(b[k]);
                hi[k] = hi[k].max(b[k + 2]);
            }
        }
        let extent = [hi[0] - lo[0], hi[1] - lo[1]];
        // An axis is divided only when its extent is a positive finite number (it is
        // not when every box is on one line, or the spread overflows).
        let divided = |e: f64| e > 0.0 && e.is_finite();
        let count = |v: f64| {
            if v.is_nan() {
                1
            } else {
                v.round().clamp(1.0, 64.0) as usize
            }
        };
        // Square-ish cells, about one per box.
        let n = boxes.len().max(1) as f64;
        let (cols, rows) = match (divided(extent[0]), divided(extent[1])) {
            (true, true) => {
                let aspect = extent[0] / extent[1];
                (count((n * aspect).sqrt()), count((n / aspect).sqrt()))
            }
            // Every box on one line: cells along it.
            (true, false) => (count(n), 1),
            (false, true) => (1, count(n)),
            (false, false) => (1, 1),
        };
        let scale = |k: usize, cells: usize| {
            if divided(extent[k]) {
                cells as f64 / extent[k]
            } else {
                0.0
            }
        };
        let mut grid = BoxGrid {
            origin: if lo[0].is_finite() && lo[1].is_finite() {
                lo
            } else {
                [0.0; 2]
            },
            scale: [scale(0, cols), scale(1, rows)],
            cols,
            rows,
            starts: vec![0; cols * rows + 1],
            items: Vec::new(),
            large: Vec::new(),
            seen: vec![0; boxes.len()],
            query: 0,
        };
        // A box over more than a quarter of the cells is tested on every query instead:
        // registered in each, it would be walked once per cell a query covers.
        let large_from = (cols * rows / 4).max(16);
        // Each valid box's cells, once: `None` for the rest (large ones set aside).
        let spans: Vec<Option<([usize; 2], [usize; 2])>> = boxes
            .iter()
            .enumerate()
            .map(|(i, b)| {
                if !valid(b) {
                    return None;
                }
                let span @ ([c0, r0], [c1, r1]) = grid.span(b);
                if (c1 - c0 + 1) * (r1 - r0 + 1) > large_from {
                    grid.large.push(i as u32);
                    return None;
                }
                Some(span)
            })
            .collect();
        let cells = |([c0, r0], [c1, r1]): ([usize; 2], [usize; 2])| {
            (r0..=r1).flat_map(move |r| (c0..=c1).map(move |c| r * cols + c))
        };
        // Count per cell, then place: two passes, no per-cell vectors.
        for &span in spans.iter().flatten() {
            for cell in cells(span) {
                grid.starts[cell + 1] += 1;
            }
        }
        for c in 0..cols * rows {
            grid.starts[c + 1] += grid.starts[c];
        }
        grid.items = vec![0; grid.starts[cols * rows] as usize];
        let mut fill: Vec<u32> = grid.starts[..cols * rows].to_vec();
        for (i, span) in spans.iter().enumerate() {
            for cell in span.iter().flat_map(|&s| cells(s)) {
                grid.items[fill[cell] as usize] = i as u32;
                fill[cell] += 1;
            }
        }
        grid
    }

    /// The cells a box covers, first and last column and row (clamped to the grid).
    fn span(&self, b: &[f64; 4]) -> ([usize; 2], [usize; 2]) {
        // `as usize` saturates: below the origin (or not a number) is cell 0.
        let cell = |v: f64, k: usize, n: usize| {
            (((v - self.origin[k]) * self.scale[k]).floor() as usize).min(n - 1)
        };
        (
            [cell(b[0], 0, self.cols), cell(b[1], 1, self.rows)],
            [cell(b[2], 0, self.cols), cell(b[3], 1, self.rows)],
        )
    }

    /// Appends to `out` (cleared first) every box, once, registered in a cell that `b`
    /// covers, and every large box: a superset of the boxes overlapping `b`, in no
    /// particular order.
    pub fn near(&mut self, b: &[f64; 4], out: &mut Vec<u32>) {
        out.clear();
        if b.iter().any(|v| v.is_nan()) {
            return;
        }
        out.extend_from_slice(&self.large);
        self.query = self.query.wrapping_add(1);
        if self.query == 0 {
            // Wrapped round: forget every earlier query.
            self.seen.fill(0);
            self.query = 1;
        }
        let ([c0, r0], [c1, r1]) = self.span(b);
        for r in r0..=r1 {
            for c in c0..=c1 {
                let cell = r * self.cols + c;
                for &i in &self.items[self.starts[cell] as usize..self.starts[cell + 1] as usize] {
                    let s = &mut self.seen[i as usize];
                    if *s != self.query {
                        *s = self.query;
                        out.push(i);
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every box overlapping the query box is reported, once, whatever the boxes' sizes
    /// (from points to the whole extent) and wherever the query lies (inside, across the
    /// border, far outside).
    #[test]
    fn reports_every_overlapping_box_once() {
        let mut rng = clipflip_geom::Rng::new(5);
        let mut next = move || rng.unit();
        for case in 0..200 {
            let n = 1 + case % 60;
            let boxes: Vec<[f64; 4]> = (0..n)
                .map(|_| {
                    let (x, y) = (next() * 100.0, next() * 40.0);
                    let size = if next() < 0.1 {
                        0.0
                    } else {
                        next().powi(3) * 80.0
                    };
                    [x, y, x + size * next(), y + size * next()]
                })
                .collect();
            let mut grid = BoxGrid::new(&boxes);
            let mut out = Vec::new();
            for _ in 0..50 {
                let (x, y) = (next() * 160.0 - 30.0, next() * 100.0 - 30.0);
                let q = [x, y, x + next() * 30.0, y + next() * 30.0];
                grid.near(&q, &mut out);
                let mut got = out.clone();
                got.sort_unstable();
                let len = got.len();
                got.dedup();
                assert_eq!(got.len(), len, "reported twice");
                for (i, b) in boxes.iter().enumerate() {
                    if overlaps(b, &q) {
                        assert!(
                            got.binary_search(&(i as u32)).is_ok(),
                            "missed {b:?} for {q:?}"
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn odd_boxes_are_reported_or_skipped_not_fatal() {
        let boxes = [
            [0.0, 0.0, 1.0, 1.0],
            [f64::NAN, 0.0, 1.0, 1.0],
            [5.0, 5.0, 4.0, 4.0],
            [f64::NEG_INFINITY, 0.0, 0.0, 1.0],
            [20.0, 20.0, 21.0, 21.0],
        ];
        let mut grid = BoxGrid::new(&boxes);
        let mut out = Vec::new();
        let mut near = |grid: &mut BoxGrid, q: [f64; 4]| {
            grid.near(&q, &mut out);
            let mut got: Vec<u32> = out
                .iter()
                .copied()
                .filter(|&i| overlaps(&boxes[i as usize], &q))
                .collect();
            got.sort_unstable();
            got
        };
        // NaN and inverted boxes never; one reaching to minus infinity where it overlaps.
        assert_eq!(near(&mut grid, [-10.0, -10.0, 10.0, 10.0]), [0, 3]);
        assert_eq!(near(&mut grid, [-1e300, 0.5, -1e299, 0.6]), [3]);
        assert!(near(&mut grid, [f64::NAN, 0.0, 1.0, 1.0]).is_empty());
        // Every box degenerate in one axis: one row of cells.
        let flat = [[0.0, 2.0, 1.0, 2.0], [3.0, 2.0, 4.0, 2.0]];
        let mut grid = BoxGrid::new(&flat);
        grid.near(&[0.5, 0.0, 3.5, 5.0], &mut out);
        out.sort_unstable();
        assert_eq!(out, [0, 1]);
        // A spread that overflows (1e308 − (−1e308) is infinite), and one far below a
        // unit: no panic, and every overlapping box found.
        for boxes in [
            vec![[-1e308; 4], [1e308; 4], [0.0, 0.0, 1.0, 1.0]],
            vec![[0.0, 0.0, 1e-300, 1e-300], [2e-300, 0.0, 3e-300, 1e-300]],
        ] {
            let mut grid = BoxGrid::new(&boxes);
            for (i, b) in boxes.iter().enumerate() {
                grid.near(b, &mut out);
                assert!(out.contains(&(i as u32)), "{b:?} not near itself");
            }
        }
    }

    /// Boxes that each cover most of the extent are kept apart, not registered in every
    /// cell: the grid stays as small as the boxes, and they are still reported.
    #[test]
    fn large_boxes_are_reported_without_filling_every_cell() {
        let mut boxes: Vec<[f64; 4]> = (0..1000)
            .map(|i| [0.0, 0.0, 100.0 + i as f64 * 1e-3, 100.0])
            .collect();
        boxes.push([50.0, 50.0, 50.5, 50.5]);
        let mut grid = BoxGrid::new(&boxes);
        assert!(grid.items.len() < 10, "{} cell entries", grid.items.len());
        let mut out = Vec::new();
        grid.near(&[50.2, 50.2, 50.3, 50.3], &mut out);
        assert_eq!(out.len(), 1001);
    }
}
