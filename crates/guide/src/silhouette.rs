//! The clipart silhouette (the union of its geometry parts) and a grid index over part
//! regions, so that masking 100k samples and counting samples per part stay fast.
//!
//! The index is a regular grid over the regions' bounding box, at most [`GRID`] cells on
//! its long side. For every region and cell it records whether the cell lies wholly
//! inside the region (no edge of the region crosses it and its centre is inside), or is
//! crossed by the region's outline (then the exact point-in-region test decides). Most
//! samples fall in whole cells and cost one lookup.

use clipflip_clipart::Clipart;
use clipflip_geom::{Point, Rect, Region};
use clipflip_structure::{Role, Structure};

/// Cells on the long side of the grid.
pub const GRID: usize = 128;

/// A grid index over some regions (SVG user space).
#[derive(Clone, Debug)]
pub struct PartIndex {
    regions: Vec<Region>,
    bbox: Rect,
    nx: usize,
    ny: usize,
    cell: f64,
    /// Per cell: `(region, whole)` for every region that covers or crosses the cell.
    cells: Vec<Vec<(u32, bool)>>,
}

impl PartIndex {
    /// Indexes `regions`; query results are indices into this list.
    pub fn new(regions: Vec<Region>) -> PartIndex {
        let bbox = regions
            .iter()
            .map(|r| r.bbox())
            .reduce(|a, b| a.union(b))
            .unwrap_or(Rect::ZERO);
        let long = bbox.width().max(bbox.height());
        let cell = if long > 0.0 { long / GRID as f64 } else { 1.0 };
        let nx = ((bbox.width() / cell).ceil() as usize).clamp(1, GRID);
        let ny = ((bbox.height() / cell).ceil() as usize).clamp(1, GRID);
        let mut index = PartIndex {
            regions: Vec::new(),
            bbox,
            nx,
            ny,
            cell,
            cells: vec![Vec::new(); nx * ny],
        };
        for (ri, r) in regions.iter().enumerate() {
            index.add(ri as u32, r);
        }
        index.regions = regions;
        index
    }

    fn cell_rect(&self, i: usize, j: usize) -> Rect {
        let x0 = self.bbox.x0 + i as f64 * self.cell;
        let y0 = self.bbox.y0 + j as f64 * self.cell;
        Rect::new(x0, y0, x0 + self.cell, y0 + self.cell)
    }

    fn cell_range(&self, lo: f64, hi: f64, origin: f64, n: usize) -> (usize, usize) {
        let a = ((lo - origin) / self.cell).floor().max(0.0) as usize;
        let b = ((hi - origin) / self.cell).floor().max(0.0) as usize;
        (a.min(n - 1), b.min(n - 1))
    }

    fn add(&mut self, ri: u32, region: &Region) {
        let b = region.bbox();
        let (i0, i1) = self.cell_range(b.x0, b.x1, self.bbox.x0, self.nx);
        let (j0, j1) = self.cell_range(b.y0, b.y1, self.bbox.y0, self.ny);
        let w = i1 - i0 + 1;
        let mut crossed = vec![false; w * (j1 - j0 + 1)];
        for ring in region.rings() {
            for (p, q) in ring.edges() {
                let (a0, a1) = self.cell_range(p.x.min(q.x), p.x.max(q.x), self.bbox.x0, self.nx);
                let (c0, c1) = self.cell_range(p.y.min(q.y), p.y.max(q.y), self.bbox.y0, self.ny);
                for j in c0.max(j0)..=c1.min(j1) {
                    for i in a0.max(i0)..=a1.min(i1) {
                        if segment_hits_rect(p, q, self.cell_rect(i, j)) {
                            crossed[(j - j0) * w + (i - i0)] = true;
                        }
                    }
                }
            }
        }
        for j in j0..=j1 {
            // Inside intervals along the row's centre line (crossing number over all rings).
            let yc = self.bbox.y0 + (j as f64 + 0.5) * self.cell;
            let mut xs: Vec<f64> = Vec::new();
            for ring in region.rings() {
                for (p, q) in ring.edges() {
                    if (p.y > yc) != (q.y > yc) {
                        xs.push(p.x + (yc - p.y) / (q.y - p.y) * (q.x - p.x));
                    }
                }
            }
            xs.sort_by(f64::total_cmp);
            for i in i0..=i1 {
                let cell = &mut self.cells[j * self.nx + i];
                if crossed[(j - j0) * w + (i - i0)] {
                    cell.push((ri, false));
                } else {
                    let xc = self.bbox.x0 + (i as f64 + 0.5) * self.cell;
                    let left = xs.partition_point(|&x| x < xc);
                    if left % 2 == 1 {
                        cell.push((ri, true));
                    }
                }
            }
        }
    }

    fn cell_of(&self, p: Point) -> Option<&[(u32, bool)]> {
        let b = self.bbox;
        if !(p.x >= b.x0 && p.x <= b.x1 && p.y >= b.y0 && p.y <= b.y1) {
            return None;
        }
        let i = (((p.x - b.x0) / self.cell) as usize).min(self.nx - 1);
        let j = (((p.y - b.y0) / self.cell) as usize).min(self.ny - 1);
        Some(&self.cells[j * self.nx + i])
    }

    /// Whether any region contains `p`.
    pub fn contains(&self, p: Point) -> bool {
        self.cell_of(p).is_some_and(|c| {
            c.iter()
                .any(|&(r, whole)| whole || self.regions[r as usize].contains(p))
        })
    }

    /// Whether `p` lies in a region or within `tol` of one.
    pub fn contains_within(&self, p: Point, tol: f64) -> bool {
        if self.contains(p) {
            return true;
        }
        let b = self.bbox;
        if tol <= 0.0
            || p.x < b.x0 - tol
            || p.x > b.x1 + tol
            || p.y < b.y0 - tol
            || p.y > b.y1 + tol
        {
            return false;
        }
        let fi = ((p.x - b.x0) / self.cell).floor() as i64;
        let fj = ((p.y - b.y0) / self.cell).floor() as i64;
        let k = (tol / self.cell).ceil() as i64;
        let near = |i: i64, j: i64| -> bool {
            if i < 0 || j < 0 || i >= self.nx as i64 || j >= self.ny as i64 {
                return false;
            }
            self.cells[j as usize * self.nx + i as usize]
                .iter()
                .any(|&(r, whole)| !whole && self.regions[r as usize].outline_within(p, tol))
        };
        // The point's own cell first: a sample on an outline almost always lies in a cell
        // that outline crosses.
        if near(fi, fj) {
            return true;
        }
        for j in fj - k..=fj + k {
            for i in fi - k..=fi + k {
                if (i, j) != (fi, fj) && near(i, j) {
                    return true;
                }
            }
        }
        false
    }

    /// The regions that contain `p`, in index order.
    pub fn containing(&self, p: Point) -> impl Iterator<Item = usize> + '_ {
        self.cell_of(p)
            .unwrap_or(&[])
            .iter()
            .filter(move |&&(r, whole)| whole || self.regions[r as usize].contains(p))
            .map(|&(r, _)| r as usize)
    }

    /// Area of the union of the regions (see [`Silhouette::area`]).
    pub fn union_area(&self) -> f64 {
        // Midpoint rule over scanlines, 8 per cell row: on each line, the union of the
        // regions' inside intervals (crossing number over all rings of a region).
        const SUB: usize = 8;
        let lines = self.ny * SUB;
        let dy = self.bbox.height() / lines as f64;
        if lines == 0 || dy.is_nan() || dy <= 0.0 {
            return 0.0;
        }
        // Every edge's crossings with the scanlines it spans, bucketed by line: each
        // edge is visited once rather than once per line.
        let mut crossings: Vec<Vec<(u32, f64)>> = vec![Vec::new(); lines];
        let line_of = |y: f64| (y - self.bbox.y0) / dy - 0.5;
        for (r, region) in self.regions.iter().enumerate() {
            for ring in region.rings() {
                for (p, q) in ring.edges() {
                    let (lo, hi) = if p.y < q.y { (p.y, q.y) } else { (q.y, p.y) };
                    // The lines near [lo, hi]; the crossing rule below decides exactly.
                    let first = (line_of(lo).floor() as i64).max(0);
                    let last = (line_of(hi).ceil() as i64).min(lines as i64 - 1);
                    for l in first..=last {
                        let y = self.bbox.y0 + (l as f64 + 0.5) * dy;
                        if (p.y > y) != (q.y > y) {
                            let x = p.x + (y - p.y) / (q.y - p.y) * (q.x - p.x);
                            crossings[l as usize].push((r as u32, x));
                        }
                    }
                }
            }
        }
        let mut area = 0.0;
        let mut spans: Vec<(f64, f64)> = Vec::new();
        for xs in &mut crossings {
            // Inside intervals of each region (crossing number over its rings), then
            // their union on the line.
            xs.sort_by(|a, b| a.0.cmp(&b.0).then(a.1.total_cmp(&b.1)));
            spans.clear();
            for run in xs.chunk_by(|a, b| a.0 == b.0) {
                spans.extend(run.chunks_exact(2).map(|c| (c[0].1, c[1].1)));
            }
            spans.sort_by(|a, b| a.0.total_cmp(&b.0));
            let mut end = f64::NEG_INFINITY;
            for &(a, b) in &spans {
                let a = a.max(end);
                if b > a {
                    area += (b - a) * dy;
                    end = b;
                }
            }
        }
        area
    }

    pub fn regions(&self) -> &[Region] {
        &self.regions
    }

    /// The bounding box of every region.
    pub fn bbox(&self) -> Rect {
        self.bbox
    }
}

/// Whether segment `pq` meets the closed rectangle `r` (Liang–Barsky clipping).
fn segment_hits_rect(p: Point, q: Point, r: Rect) -> bool {
    let d = q - p;
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (den, num) in [
        (-d.x, p.x - r.x0),
        (d.x, r.x1 - p.x),
        (-d.y, p.y - r.y0),
        (d.y, r.y1 - p.y),
    ] {
        if den == 0.0 {
            if num < 0.0 {
                return false;
            }
        } else {
            let t = num / den;
            if den < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
            if t0 > t1 {
                return false;
            }
        }
    }
    true
}

/// The clipart silhouette: the union of the geometry parts (shading and ignored parts
/// are left out), with the clipart part index of each region.
#[derive(Clone, Debug)]
pub struct Silhouette {
    index: PartIndex,
    area: f64,
    /// `parts[k]`: the clipart part of region `k`.
    parts: Vec<usize>,
}

impl Silhouette {
    pub fn new(clipart: &Clipart, structure: &Structure) -> Silhouette {
        let parts: Vec<usize> = (0..clipart.parts.len())
            .filter(|&i| {
                structure
                    .parts
                    .get(i)
                    .is_none_or(|p| p.role == Role::Geometry)
            })
            .collect();
        let regions = parts
            .iter()
            .map(|&i| clipart.parts[i].region.clone())
            .collect();
        let index = PartIndex::new(regions);
        let area = index.union_area();
        Silhouette { index, area, parts }
    }

    pub fn is_empty(&self) -> bool {
        self.parts.is_empty()
    }

    /// The bounding box of the geometry parts, SVG user space.
    pub fn bbox(&self) -> Rect {
        self.index.bbox()
    }

    /// Area of the silhouette (the union of the geometry parts: overlaps count once), by
    /// the midpoint rule over 8 scanlines per grid row (1024 on the long side).
    pub fn area(&self) -> f64 {
        self.area
    }

    /// Whether `p` (SVG user space) lies in the silhouette.
    pub fn contains(&self, p: Point) -> bool {
        self.index.contains(p)
    }

    /// Whether `p` lies in the silhouette or within `tol` of its outline.
    pub fn contains_within(&self, p: Point, tol: f64) -> bool {
        self.index.contains_within(p, tol)
    }

    /// The mask tolerance for a relative tolerance `rel`: `rel` times the longer side of
    /// the silhouette's bounding box.
    pub fn tolerance(&self, rel: f64) -> f64 {
        let b = self.bbox();
        rel * b.width().max(b.height())
    }

    /// The clipart parts (indices into `Clipart::parts`) whose region contains `p`.
    pub fn parts_at(&self, p: Point) -> impl Iterator<Item = usize> + '_ {
        self.index.containing(p).map(|k| self.parts[k])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use clipflip_geom::Ring;

    fn ring(pts: &[(f64, f64)]) -> Ring {
        Ring::new(pts.iter().map(|&(x, y)| Point::new(x, y)).collect()).unwrap()
    }

    #[test]
    fn index_agrees_with_the_exact_test() {
        let donut = Region::new(
            ring(&[(0.0, 0.0), (10.0, 0.0), (10.0, 10.0), (0.0, 10.0)]),
            vec![ring(&[(3.0, 3.0), (7.0, 3.0), (7.0, 7.0), (3.0, 7.0)])],
        );
        let tri = Region::new(ring(&[(5.0, 5.0), (20.0, 8.0), (9.0, 18.0)]), vec![]);
        let index = PartIndex::new(vec![donut.clone(), tri.clone()]);
        let mut rng = clipflip_geom::Rng::new(1);
        for _ in 0..20_000 {
            let p = Point::new(rng.unit() * 24.0 - 2.0, rng.unit() * 24.0 - 2.0);
            let want: Vec<usize> = [&donut, &tri]
                .iter()
                .enumerate()
                .filter(|(_, r)| r.contains(p))
                .map(|(i, _)| i)
                .collect();
            let got: Vec<usize> = index.containing(p).collect();
            assert_eq!(got, want, "{p:?}");
            assert_eq!(index.contains(p), !want.is_empty());
        }
        // Union area: 100 − 16 + the triangle (area 73.5) less its overlap with the
        // donut, measured by the lattice; compare with a fine Monte Carlo estimate.
        let mut inside = 0;
        let n = 200_000;
        for _ in 0..n {
            let p = Point::new(rng.unit() * 20.0, rng.unit() * 18.0);
            if donut.contains(p) || tri.contains(p) {
                inside += 1;
            }
        }
        let mc = 360.0 * inside as f64 / n as f64;
        assert!(
            (index.union_area() - mc).abs() < 0.01 * mc,
            "{} vs {mc}",
            index.union_area()
        );
    }
}
