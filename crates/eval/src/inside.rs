//! Point-in-solid by the generalised winding number (Jacobson, Kavan & Sorkine-Hornung,
//! "Robust inside-outside segmentation using generalized winding numbers", SIGGRAPH 2013).
//!
//! For a closed mesh the winding number is an integer everywhere off the surface, whatever
//! the triangulation, duplicated vertices or T-junctions, and it needs no ray that could
//! graze an edge or a vertex (the weak spot of ray parity on the axis-aligned boxes this
//! benchmark is full of). Each triangle adds its signed solid angle (Van Oosterom &
//! Strackee, IEEE Trans. Biomed. Eng. 1983). A point is inside when `|w| > ½`, so a solid
//! oriented inside out still counts. Points outside a solid's bounding box are outside
//! it without any sum.

use crate::assembly::{Aabb, Assembly, Vec3};

/// An assembly prepared for inside tests.
pub struct InsideTest {
    solids: Vec<(Aabb, Vec<[Vec3; 3]>)>,
}

impl InsideTest {
    pub fn new(a: &Assembly) -> InsideTest {
        InsideTest {
            solids: a
                .solids
                .iter()
                .map(|s| {
                    let tris = s
                        .triangles
                        .iter()
                        .map(|t| t.map(|i| a.vertices[i as usize]))
                        .collect();
                    (a.solid_bbox(s), tris)
                })
                .collect(),
        }
    }

    /// Whether `p` lies inside any solid.
    pub fn contains(&self, p: Vec3) -> bool {
        self.solids
            .iter()
            .any(|(b, tris)| b.contains(p) && winding_number(tris, p).abs() > 0.5)
    }
}

/// The winding number of the triangles around `p`.
pub fn winding_number(tris: &[[Vec3; 3]], p: Vec3) -> f64 {
    let mut sum = 0.0;
    for t in tris {
        let [a, b, c] = t.map(|q| [q[0] - p[0], q[1] - p[1], q[2] - p[2]]);
        let (la, lb, lc) = (norm(a), norm(b), norm(c));
        let det = a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
            + a[2] * (b[0] * c[1] - b[1] * c[0]);
        let den = la * lb * lc + dot(a, b) * lc + dot(a, c) * lb + dot(b, c) * la;
        sum += 2.0 * det.atan2(den);
    }
    sum / (4.0 * std::f64::consts::PI)
}

fn norm(a: Vec3) -> f64 {
    dot(a, a).sqrt()
}

fn dot(a: Vec3, b: Vec3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::extrude::box_solid;

    #[test]
    fn box_inside_and_outside_including_grazing_points() {
        let mut a = Assembly::default();
        box_solid(&mut a, "b", [0.0, 0.0, 0.0], [2.0, 3.0, 4.0]);
        let t = InsideTest::new(&a);
        assert!(t.contains([1.0, 1.5, 2.0]));
        // On the plane of a face (ray parity's weak spot), beyond an edge.
        assert!(t.contains([1.0, 1.0, 1.0]));
        assert!(!t.contains([2.5, 1.0, 1.0]));
        assert!(!t.contains([1.0, 3.0 + 1e-9, 4.0 + 1e-9]));
        let tris: Vec<[Vec3; 3]> = a.solids[0]
            .triangles
            .iter()
            .map(|t| t.map(|i| a.vertices[i as usize]))
            .collect();
        let w = winding_number(&tris, [1.0, 1.0, 1.0]);
        assert!((w - 1.0).abs() < 1e-9, "{w}");
    }
}
