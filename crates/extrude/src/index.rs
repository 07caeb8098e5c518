//! A spatial index of the part regions: which parts contain a point of the clipart plane,
//! and on which part outlines it lies.
//!
//! A uniform grid over the parts' bounding boxes lists, per cell, the parts whose box
//! (grown by the outline tolerance) meets the cell. Each part cuts its own box into
//! horizontal slabs, each listing the edges whose vertical extent (grown alike) meets it,
//! so a containment test (crossing number) or an outline distance looks only at the few
//! edges near the point's height. 100,000 samples against 100 parts take a few
//! milliseconds.

use clipflip_geom::{segment_distance, Point, Rect, Region};

/// One part's edges, sliced into slabs.
struct Shape {
    bbox: Rect,
    edges: Vec<(Point, Point)>,
    slab_y0: f64,
    slab_h: f64,
    slabs: Vec<Vec<u32>>,
}

/// The nearest outline edge of a part to a point.
#[derive(Clone, Copy, Debug)]
pub(crate) struct OutlineHit {
    pub distance: f64,
    /// Unit outward normal of the region at the edge, SVG coordinates.
    pub outward: (f64, f64),
}

pub(crate) struct RegionIndex {
    /// `(part index, shape)` for every indexed part.
    shapes: Vec<(usize, Shape)>,
    x0: f64,
    y0: f64,
    cell: f64,
    nx: usize,
    ny: usize,
    cells: Vec<Vec<u32>>,
    tol: f64,
}

impl RegionIndex {
    /// Indexes `parts` (`(part index, region)`), answering outline queries up to `tol`.
    pub fn new<'a>(parts: impl IntoIterator<Item = (usize, &'a Region)>, tol: f64) -> Self {
        let shapes: Vec<(usize, Shape)> = parts
            .into_iter()
            .map(|(i, r)| (i, Shape::new(r, tol)))
            .collect();
        let bbox = shapes
            .iter()
            .map(|(_, s)| s.bbox.inflate(tol, tol))
            .reduce(|a, b| a.union(b))
            .unwrap_or(Rect::ZERO);
        // About 16 cells per part: a point meets few parts' boxes.
        let side = (shapes.len() as f64).sqrt().ceil() as usize * 4;
        let side = side.clamp(1, 256);
        let cell = (bbox.width().max(bbox.height()) / side as f64).max(1e-12);
        let nx = ((bbox.width() / cell).ceil() as usize).max(1);
        let ny = ((bbox.height() / cell).ceil() as usize).max(1);
        let mut cells = vec![Vec::new(); nx * ny];
        for (k, (_, s)) in shapes.iter().enumerate() {
            let b = s.bbox.inflate(tol, tol);
            let cx = |x: f64| (((x - bbox.x0) / cell).floor().max(0.0) as usize).min(nx - 1);
            let cy = |y: f64| (((y - bbox.y0) / cell).floor().max(0.0) as usize).min(ny - 1);
            for y in cy(b.y0)..=cy(b.y1) {
                for x in cx(b.x0)..=cx(b.x1) {
                    cells[y * nx + x].push(k as u32);
                }
            }
        }
        RegionIndex {
            shapes,
            x0: bbox.x0,
            y0: bbox.y0,
            cell,
            nx,
            ny,
            cells,
            tol,
        }
    }

    /// Indices into the index's shapes that may contain `q` or have it near their outline.
    fn near(&self, q: Point) -> &[u32] {
        let x = ((q.x - self.x0) / self.cell).floor();
        let y = ((q.y - self.y0) / self.cell).floor();
        if !(x >= 0.0 && y >= 0.0 && (x as usize) < self.nx && (y as usize) < self.ny) {
            return &[];
        }
        &self.cells[y as usize * self.nx + x as usize]
    }

    /// The parts (clipart part indices) whose region contains `q`.
    pub fn containing(&self, q: Point, out: &mut Vec<usize>) {
        out.clear();
        for &k in self.near(q) {
            let (part, s) = &self.shapes[k as usize];
            if s.contains(q) {
                out.push(*part);
            }
        }
    }

    /// The parts whose outline passes within the tolerance of `q`, with the nearest edge.
    pub fn outlines(&self, q: Point, out: &mut Vec<(usize, OutlineHit)>) {
        out.clear();
        for &k in self.near(q) {
            let (part, s) = &self.shapes[k as usize];
            if let Some(hit) = s.nearest_edge(q, self.tol) {
                out.push((*part, hit));
            }
        }
    }
}

impl Shape {
    fn new(region: &Region, tol: f64) -> Shape {
        let edges: Vec<(Point, Point)> = region.rings().flat_map(|r| r.edges()).collect();
        let bbox = region.bbox();
        let n = edges.len().clamp(1, 256);
        let slab_y0 = bbox.y0 - tol;
        let slab_h = ((bbox.height() + 2.0 * tol) / n as f64).max(1e-12);
        let mut slabs = vec![Vec::new(); n];
        let slab = |y: f64| (((y - slab_y0) / slab_h).floor().max(0.0) as usize).min(n - 1);
        for (k, (a, b)) in edges.iter().enumerate() {
            let (lo, hi) = (a.y.min(b.y) - tol, a.y.max(b.y) + tol);
            for list in &mut slabs[slab(lo)..=slab(hi)] {
                list.push(k as u32);
            }
        }
        Shape {
            bbox,
            edges,
            slab_y0,
            slab_h,
            slabs,
        }
    }

    fn slab(&self, y: f64) -> Option<&[u32]> {
        let s = ((y - self.slab_y0) / self.slab_h).floor();
        (s >= 0.0 && (s as usize) < self.slabs.len()).then(|| self.slabs[s as usize].as_slice())
    }

    fn contains(&self, q: Point) -> bool {
        let b = self.bbox;
        if q.x < b.x0 || q.x > b.x1 || q.y < b.y0 || q.y > b.y1 {
            return false;
        }
        let Some(slab) = self.slab(q.y) else {
            return false;
        };
        let mut inside = false;
        for &k in slab {
            let (a, b) = self.edges[k as usize];
            if (a.y > q.y) != (b.y > q.y) {
                let x = a.x + (q.y - a.y) / (b.y - a.y) * (b.x - a.x);
                if q.x < x {
                    inside = !inside;
                }
            }
        }
        inside
    }

    fn nearest_edge(&self, q: Point, tol: f64) -> Option<OutlineHit> {
        if !self.bbox.inflate(tol, tol).contains(q) {
            return None;
        }
        let mut best: Option<(f64, usize)> = None;
        for &k in self.slab(q.y)? {
            let (a, b) = self.edges[k as usize];
            let dist = segment_distance(q, a, b);
            if dist <= tol && best.is_none_or(|(d, _)| dist < d) {
                best = Some((dist, k as usize));
            }
        }
        let (distance, k) = best?;
        let (a, b) = self.edges[k];
        // Rings run counter-clockwise in the view frame (clockwise for holes), so the
        // outward normal of an edge a→b is (−dy, dx) in SVG coordinates.
        let (dx, dy) = (b.x - a.x, b.y - a.y);
        let len = dx.hypot(dy).max(1e-300);
        Some(OutlineHit {
            distance,
            outward: (-dy / len, dx / len),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn containment_and_outlines_agree_with_the_region() {
        let outer = Region::rect(Rect::new(0.0, 0.0, 10.0, 10.0));
        let ring = |x: f64, y: f64, s: f64| {
            clipflip_geom::Ring::new(vec![
                Point::new(x, y),
                Point::new(x + s, y),
                Point::new(x + s, y + s),
                Point::new(x, y + s),
            ])
            .unwrap()
        };
        let holed = Region::new(ring(20.0, 0.0, 10.0), vec![ring(23.0, 3.0, 4.0)]);
        let idx = RegionIndex::new([(0, &outer), (1, &holed)], 0.5);
        let mut out = Vec::new();
        for (x, y) in [
            (1.0, 1.0),
            (5.0, 9.9),
            (21.0, 1.0),
            (25.0, 5.0),
            (15.0, 5.0),
        ] {
            let q = Point::new(x, y);
            idx.containing(q, &mut out);
            let want: Vec<usize> = [(0, &outer), (1, &holed)]
                .iter()
                .filter(|(_, r)| r.contains(q))
                .map(|(i, _)| *i)
                .collect();
            assert_eq!(out, want, "{q:?}");
        }
        let mut hits = Vec::new();
        // On the left side of the square: outward is −x.
        idx.outlines(Point::new(0.2, 5.0), &mut hits);
        assert_eq!(hits.len(), 1);
        assert!((hits[0].1.outward.0 + 1.0).abs() < 1e-12);
        // On the hole's left edge, inside the hole: outward (into the hole) is +x.
        idx.outlines(Point::new(23.1, 5.0), &mut hits);
        assert_eq!(hits[0].0, 1);
        assert!((hits[0].1.outward.0 - 1.0).abs() < 1e-12);
        // The bottom of the square (y = 10, down on screen): outward is +y.
        idx.outlines(Point::new(5.0, 10.3), &mut hits);
        assert!((hits[0].1.outward.1 - 1.0).abs() < 1e-12);
    }
}
