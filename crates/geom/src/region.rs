//! Simple polygons ([`Ring`]) and polygons with holes ([`Region`]) in SVG user space.
//!
//! Orientation is normalised once, when a region is built, so that every later stage can
//! rely on it: seen in the view frame `(u, v) = (x, −y)`, an outer ring runs
//! counter-clockwise and a hole clockwise ([`Ring::signed_area`] is positive for outer
//! rings and negative for holes). Rings are implicitly closed: the last point is not a
//! repeat of the first.

use serde::{Deserialize, Serialize};

use crate::{Point, Rect};

/// A closed polyline, implicitly closed, in SVG user units.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Ring(Vec<Point>);

impl Ring {
    /// A ring through `points`, with a repeated closing point and consecutive duplicates
    /// removed. Returns `None` when fewer than three distinct points remain.
    pub fn new(points: Vec<Point>) -> Option<Ring> {
        let mut pts: Vec<Point> = Vec::with_capacity(points.len());
        for p in points {
            if pts.last() != Some(&p) {
                pts.push(p);
            }
        }
        while pts.len() > 1 && pts.first() == pts.last() {
            pts.pop();
        }
        (pts.len() >= 3).then_some(Ring(pts))
    }

    pub fn points(&self) -> &[Point] {
        &self.0
    }

    pub fn len(&self) -> usize {
        self.0.len()
    }

    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }

    /// The edges `(p_i, p_{i+1})`, the closing edge included.
    pub fn edges(&self) -> impl Iterator<Item = (Point, Point)> + '_ {
        let n = self.0.len();
        (0..n).map(move |i| (self.0[i], self.0[(i + 1) % n]))
    }

    /// Signed area in the view frame `(u, v) = (x, −y)`: positive when the ring runs
    /// counter-clockwise there, which is also counter-clockwise as seen on screen (the
    /// screen's y-down and the flip of v cancel out).
    pub fn signed_area(&self) -> f64 {
        // Shoelace in SVG coordinates, negated for the y flip.
        -0.5 * self
            .edges()
            .map(|(a, b)| a.x * b.y - b.x * a.y)
            .sum::<f64>()
    }

    pub fn reversed(mut self) -> Ring {
        self.0.reverse();
        self
    }

    pub fn bbox(&self) -> Rect {
        bbox_of(self.0.iter().copied())
    }

    pub fn perimeter(&self) -> f64 {
        self.edges().map(|(a, b)| (b - a).hypot()).sum()
    }

    /// Winding-free point-in-polygon test (crossing number); points exactly on an edge
    /// may fall either way.
    pub fn contains(&self, p: Point) -> bool {
        let mut inside = false;
        for (a, b) in self.edges() {
            if (a.y > p.y) != (b.y > p.y) {
                let x = a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x);
                if p.x < x {
                    inside = !inside;
                }
            }
        }
        inside
    }

    /// Distance from `p` to the ring's outline.
    pub fn distance_to_outline(&self, p: Point) -> f64 {
        self.edges()
            .map(|(a, b)| segment_distance(p, a, b))
            .fold(f64::INFINITY, f64::min)
    }
}

/// A connected filled region: one outer ring and the holes inside it, in SVG user units.
/// Its bounding box is kept (point tests reject by it first, in the hot loops of the
/// guide and the solver); the serialised form is the rings alone.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(from = "RegionRings", into = "RegionRings")]
pub struct Region {
    outer: Ring,
    holes: Vec<Ring>,
    bbox: Rect,
}

/// How a [`Region`] is written: its rings.
#[derive(Serialize, Deserialize)]
struct RegionRings {
    outer: Ring,
    holes: Vec<Ring>,
}

impl From<RegionRings> for Region {
    fn from(r: RegionRings) -> Region {
        Region::new(r.outer, r.holes)
    }
}

impl From<Region> for RegionRings {
    fn from(r: Region) -> RegionRings {
        RegionRings {
            outer: r.outer,
            holes: r.holes,
        }
    }
}

impl Region {
    /// A region from an outer ring and its holes; orientations are normalised (outer
    /// counter-clockwise in the view frame, holes clockwise). The caller guarantees that
    /// the holes lie inside the outer ring and do not overlap each other.
    pub fn new(outer: Ring, holes: Vec<Ring>) -> Region {
        let outer = if outer.signed_area() < 0.0 {
            outer.reversed()
        } else {
            outer
        };
        let holes = holes
            .into_iter()
            .map(|h| {
                if h.signed_area() > 0.0 {
                    h.reversed()
                } else {
                    h
                }
            })
            .collect();
        let bbox = outer.bbox();
        Region { outer, holes, bbox }
    }

    /// An axis-aligned rectangle, handy in tests.
    pub fn rect(r: Rect) -> Region {
        let outer = Ring::new(vec![
            Point::new(r.x0, r.y0),
            Point::new(r.x1, r.y0),
            Point::new(r.x1, r.y1),
            Point::new(r.x0, r.y1),
        ])
        .expect("a rectangle has four corners");
        Region::new(outer, Vec::new())
    }

    pub fn outer(&self) -> &Ring {
        &self.outer
    }

    pub fn holes(&self) -> &[Ring] {
        &self.holes
    }

    /// The outer ring, then every hole.
    pub fn rings(&self) -> impl Iterator<Item = &Ring> {
        std::iter::once(&self.outer).chain(self.holes.iter())
    }

    /// Filled area (outer minus holes), always ≥ 0.
    pub fn area(&self) -> f64 {
        self.rings().map(Ring::signed_area).sum::<f64>().max(0.0)
    }

    pub fn bbox(&self) -> Rect {
        self.bbox
    }

    /// Total length of every ring.
    pub fn perimeter(&self) -> f64 {
        self.rings().map(Ring::perimeter).sum()
    }

    /// Whether `p` lies in the filled area (inside the outer ring, outside every hole).
    pub fn contains(&self, p: Point) -> bool {
        let b = self.bbox;
        if p.x < b.x0 || p.x > b.x1 || p.y < b.y0 || p.y > b.y1 {
            return false;
        }
        self.outer.contains(p) && !self.holes.iter().any(|h| h.contains(p))
    }

    /// Distance from `p` to the nearest ring, outer or hole.
    pub fn distance_to_outline(&self, p: Point) -> f64 {
        self.rings()
            .map(|r| r.distance_to_outline(p))
            .fold(f64::INFINITY, f64::min)
    }

    /// Whether some ring passes within `tol` of `p`: [`Region::distance_to_outline`]
    /// `≤ tol`, without visiting every edge when one is near or the region is far.
    pub fn outline_within(&self, p: Point, tol: f64) -> bool {
        let b = self.bbox;
        if p.x < b.x0 - tol || p.x > b.x1 + tol || p.y < b.y0 - tol || p.y > b.y1 + tol {
            return false;
        }
        self.rings().any(|r| {
            r.edges().any(|(a, q)| {
                let far = (p.x < a.x.min(q.x) - tol)
                    || (p.x > a.x.max(q.x) + tol)
                    || (p.y < a.y.min(q.y) - tol)
                    || (p.y > a.y.max(q.y) + tol);
                !far && segment_distance(p, a, q) <= tol
            })
        })
    }

    /// The region with every point mapped by `f` (an affine map in practice);
    /// orientation is normalised again.
    pub fn map(&self, mut f: impl FnMut(Point) -> Point) -> Region {
        let mut map_ring = |r: &Ring| Ring(r.points().iter().map(|&p| f(p)).collect());
        let outer = map_ring(&self.outer);
        let holes = self.holes.iter().map(map_ring).collect();
        Region::new(outer, holes)
    }
}

/// The bounding box of some points (a zero rect at the origin when there are none).
pub fn bbox_of(points: impl IntoIterator<Item = Point>) -> Rect {
    let mut it = points.into_iter();
    let Some(first) = it.next() else {
        return Rect::ZERO;
    };
    it.fold(Rect::from_points(first, first), |r, p| r.union_pt(p))
}

/// The shoelace area of a ring of `[x, y]` points: positive counter-clockwise (x right,
/// y up).
pub fn ring_area(c: &[[f64; 2]]) -> f64 {
    let n = c.len();
    (0..n)
        .map(|i| {
            let (p, q) = (c[i], c[(i + 1) % n]);
            p[0] * q[1] - q[0] * p[1]
        })
        .sum::<f64>()
        * 0.5
}

/// Whether `p` is inside a ring of `[x, y]` points (even–odd: the parity of its crossings
/// to the right).
pub fn ring_contains(ring: &[[f64; 2]], p: [f64; 2]) -> bool {
    let mut inside = false;
    let n = ring.len();
    for i in 0..n {
        let (a, b) = (ring[i], ring[(i + 1) % n]);
        if (a[1] > p[1]) != (b[1] > p[1]) {
            let x = a[0] + (p[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0]);
            if p[0] < x {
                inside = !inside;
            }
        }
    }
    inside
}

/// Distance from `p` to the segment `ab`.
pub fn segment_distance(p: Point, a: Point, b: Point) -> f64 {
    let ab = b - a;
    let len2 = ab.hypot2();
    let t = if len2 > 0.0 {
        ((p - a).dot(ab) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p - (a + ab * t)).hypot()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square(x: f64, y: f64, s: f64) -> Ring {
        Ring::new(vec![
            Point::new(x, y),
            Point::new(x + s, y),
            Point::new(x + s, y + s),
            Point::new(x, y + s),
        ])
        .unwrap()
    }

    #[test]
    fn ring_drops_closing_and_duplicate_points() {
        let r = Ring::new(vec![
            Point::new(0.0, 0.0),
            Point::new(1.0, 0.0),
            Point::new(1.0, 0.0),
            Point::new(1.0, 1.0),
            Point::new(0.0, 0.0),
        ])
        .unwrap();
        assert_eq!(r.len(), 3);
        assert!(Ring::new(vec![Point::new(0.0, 0.0), Point::new(1.0, 0.0)]).is_none());
    }

    #[test]
    fn region_normalises_orientation_and_measures_holes() {
        // Right, down, left on screen: clockwise there and in (u, v).
        let outer = square(0.0, 0.0, 10.0);
        assert!(outer.signed_area() < 0.0);
        let region = Region::new(outer, vec![square(2.0, 2.0, 2.0).reversed()]);
        assert!(region.outer().signed_area() > 0.0);
        assert!(region.holes()[0].signed_area() < 0.0);
        assert!((region.area() - 96.0).abs() < 1e-12);
        assert!(region.contains(Point::new(1.0, 1.0)));
        assert!(!region.contains(Point::new(3.0, 3.0)));
        assert!(!region.contains(Point::new(11.0, 3.0)));
        assert!((region.distance_to_outline(Point::new(3.0, 5.0)) - 1.0).abs() < 1e-12);
        assert!((region.perimeter() - 48.0).abs() < 1e-12);
    }

    #[test]
    fn outline_within_agrees_with_the_distance() {
        let region = Region::new(square(0.0, 0.0, 10.0), vec![square(2.0, 2.0, 3.0)]);
        let mut rng = crate::Rng::new(7);
        for _ in 0..5_000 {
            let p = Point::new(rng.unit() * 16.0 - 3.0, rng.unit() * 16.0 - 3.0);
            let tol = rng.unit() * 2.0;
            assert_eq!(
                region.outline_within(p, tol),
                region.distance_to_outline(p) <= tol,
                "{p:?} {tol}"
            );
        }
    }

    #[test]
    fn the_bounding_box_survives_serialisation() {
        let region = Region::new(square(1.0, 2.0, 3.0), vec![]);
        let json = serde_json::to_string(&region).unwrap();
        assert!(!json.contains("bbox"), "{json}");
        let back: Region = serde_json::from_str(&json).unwrap();
        assert_eq!(back, region);
        assert_eq!(back.bbox(), region.bbox());
    }
}
