//! Planar shapes of the drawing: sets of contours, their areas, and the booleans the
//! drawing needs (union of a solid's pieces, what later paint hides, clipping a shading
//! shape to its part), through `i_overlay`.

use clipflip_geom::ring_contains as point_in;
use i_overlay::core::fill_rule::FillRule;
use i_overlay::core::overlay_rule::OverlayRule;
use i_overlay::float::single::SingleFloatOverlay;

/// A point of the drawing plane, SVG user units (x right, y down).
pub type P2 = [f64; 2];

/// A planar shape: outer contours and holes. Shapes out of a boolean have their outers
/// counter-clockwise in (x, y) (the orientation `i_overlay` returns, positive
/// [`signed_area`]) and holes the other way, so the non-zero and even-odd rules fill
/// them alike.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Shape2 {
    pub contours: Vec<Vec<P2>>,
}

impl Shape2 {
    pub fn new(contours: Vec<Vec<P2>>) -> Shape2 {
        Shape2 { contours }
    }

    pub fn polygon(points: Vec<P2>) -> Shape2 {
        Shape2 {
            contours: vec![points],
        }
    }

    pub fn is_empty(&self) -> bool {
        self.contours.is_empty()
    }

    /// Area, holes subtracted (signed areas summed; the sign of the outers is taken as
    /// positive whatever the orientation the shape was built with).
    pub fn area(&self) -> f64 {
        let total: f64 = self.contours.iter().map(|c| signed_area(c)).sum();
        total.abs()
    }

    /// `[x0, y0, x1, y1]`; all zero when empty.
    pub fn bbox(&self) -> [f64; 4] {
        let mut b = [f64::INFINITY, f64::INFINITY, -f64::INFINITY, -f64::INFINITY];
        for p in self.contours.iter().flatten() {
            b[0] = b[0].min(p[0]);
            b[1] = b[1].min(p[1]);
            b[2] = b[2].max(p[0]);
            b[3] = b[3].max(p[1]);
        }
        if b[0].is_finite() {
            b
        } else {
            [0.0; 4]
        }
    }

    pub fn perimeter(&self) -> f64 {
        self.contours
            .iter()
            .map(|c| {
                (0..c.len())
                    .map(|i| dist(c[i], c[(i + 1) % c.len()]))
                    .sum::<f64>()
            })
            .sum()
    }

    pub fn map(&self, f: impl Fn(P2) -> P2) -> Shape2 {
        Shape2 {
            contours: self
                .contours
                .iter()
                .map(|c| c.iter().map(|&p| f(p)).collect())
                .collect(),
        }
    }

    fn op(&self, other: &Shape2, rule: OverlayRule) -> Shape2 {
        if self.is_empty() {
            return match rule {
                OverlayRule::Union | OverlayRule::Xor => other.clone(),
                _ => Shape2::default(),
            };
        }
        if other.is_empty() {
            return match rule {
                OverlayRule::Intersect => Shape2::default(),
                _ => self.clone(),
            };
        }
        let shapes = self
            .contours
            .overlay(&other.contours, rule, FillRule::NonZero);
        Shape2 {
            contours: shapes.into_iter().flatten().collect(),
        }
    }

    pub fn union(&self, other: &Shape2) -> Shape2 {
        self.op(other, OverlayRule::Union)
    }

    pub fn intersect(&self, other: &Shape2) -> Shape2 {
        self.op(other, OverlayRule::Intersect)
    }

    pub fn difference(&self, other: &Shape2) -> Shape2 {
        self.op(other, OverlayRule::Difference)
    }

    pub fn xor(&self, other: &Shape2) -> Shape2 {
        self.op(other, OverlayRule::Xor)
    }

    /// The union of many shapes, in one overlay.
    pub fn union_all(shapes: &[Shape2]) -> Shape2 {
        let contours: Vec<Vec<P2>> = shapes.iter().flat_map(|s| s.contours.clone()).collect();
        if contours.is_empty() {
            return Shape2::default();
        }
        let empty: Vec<Vec<P2>> = Vec::new();
        let out = contours.overlay(&empty, OverlayRule::Subject, FillRule::NonZero);
        Shape2 {
            contours: out.into_iter().flatten().collect(),
        }
    }

    /// The connected pieces of the shape (each outer with the holes inside it).
    pub fn pieces(&self) -> Vec<Shape2> {
        let mut outers: Vec<Shape2> = Vec::new();
        let mut holes: Vec<&Vec<P2>> = Vec::new();
        for c in &self.contours {
            if signed_area(c) > 0.0 {
                outers.push(Shape2::polygon(c.clone()));
            } else {
                holes.push(c);
            }
        }
        for h in holes {
            if let Some(o) = outers
                .iter_mut()
                .find(|o| !h.is_empty() && point_in(&o.contours[0], h[0]))
            {
                o.contours.push(h.clone());
            }
        }
        outers
    }
}

/// Signed area, positive for counter-clockwise in (x, y) (clockwise on screen, y down).
pub use clipflip_geom::ring_area as signed_area;

pub fn dist(a: P2, b: P2) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt()
}

/// Convex hull (Andrew's monotone chain), counter-clockwise in (x, y); collinear points
/// dropped. Fewer than three distinct points give what is there.
pub fn convex_hull(points: &[P2]) -> Vec<P2> {
    let mut p: Vec<P2> = points.to_vec();
    p.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    p.dedup_by(|a, b| (a[0] - b[0]).abs() < 1e-12 && (a[1] - b[1]).abs() < 1e-12);
    if p.len() < 3 {
        return p;
    }
    let cross = |o: P2, a: P2, b: P2| (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
    let mut lower: Vec<P2> = Vec::new();
    for &q in &p {
        while lower.len() >= 2 && cross(lower[lower.len() - 2], lower[lower.len() - 1], q) <= 0.0 {
            lower.pop();
        }
        lower.push(q);
    }
    let mut upper: Vec<P2> = Vec::new();
    for &q in p.iter().rev() {
        while upper.len() >= 2 && cross(upper[upper.len() - 2], upper[upper.len() - 1], q) <= 0.0 {
            upper.pop();
        }
        upper.push(q);
    }
    lower.pop();
    upper.pop();
    lower.extend(upper);
    lower
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square(x: f64, y: f64, s: f64) -> Shape2 {
        Shape2::polygon(vec![[x, y], [x + s, y], [x + s, y + s], [x, y + s]])
    }

    #[test]
    fn areas_and_booleans() {
        let a = square(0.0, 0.0, 10.0);
        let b = square(5.0, 5.0, 10.0);
        assert!((a.area() - 100.0).abs() < 1e-9);
        assert!((a.union(&b).area() - 175.0).abs() < 1e-6);
        assert!((a.intersect(&b).area() - 25.0).abs() < 1e-6);
        assert!((a.difference(&b).area() - 75.0).abs() < 1e-6);
        assert!((a.xor(&b).area() - 150.0).abs() < 1e-6);
        let holed = a.difference(&square(2.0, 2.0, 2.0));
        assert!((holed.area() - 96.0).abs() < 1e-6);
        assert_eq!(holed.pieces().len(), 1);
        assert_eq!(holed.pieces()[0].contours.len(), 2);
        let two = square(0.0, 0.0, 1.0).union(&square(5.0, 0.0, 1.0));
        assert_eq!(two.pieces().len(), 2);
    }

    #[test]
    fn hull_of_a_square_with_inner_points() {
        let pts = [
            [0.0, 0.0],
            [1.0, 0.0],
            [1.0, 1.0],
            [0.0, 1.0],
            [0.5, 0.5],
            [0.5, 0.0],
        ];
        let h = convex_hull(&pts);
        assert_eq!(h.len(), 4);
        assert!(signed_area(&h) > 0.0);
        assert!((signed_area(&h) - 1.0).abs() < 1e-12);
    }
}
