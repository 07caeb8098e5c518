//! Paint order: which of two overlapping elements is in front, measured where they
//! overlap.
//!
//! Sorting by the depth of each element's nearest point (the painter's rule of the
//! public benchmark) is right for axis views of boxes but wrong wherever a part's nearest
//! point lies outside the overlap: in a three-quarter view a box's near corner is nearer
//! than the window on its face, so the window would be painted first and hidden. So for
//! every pair whose outlines overlap, the two solids' front surfaces are compared at
//! points of the overlap (rays cast through the solids' triangles), and the elements are
//! painted in a topological order of those relations, ties and cycles broken by the
//! nearest-point rule.

use crate::camera::Camera;
use crate::mesh::triangles;
use crate::object::Object;
use crate::plane::{Shape2, P2};

/// Sample points per overlap: a grid of this many on a side over its bounding box.
const SAMPLES: usize = 5;

/// One element's front surface: its instances' triangles in image coordinates.
pub(crate) struct Surface {
    /// `(x, y, w)` corners, SVG units, with the triangle's 2D bounding box.
    tris: Vec<([[f64; 3]; 3], [f64; 4])>,
}

impl Surface {
    pub(crate) fn new(
        object: &Object,
        parts: &[usize],
        camera: &Camera,
        scale: f64,
        t: P2,
    ) -> Surface {
        let mut tris = Vec::new();
        for &p in parts {
            for tri in triangles(&object.parts[p].solid) {
                let c = tri.map(|q| {
                    let i = camera.image(q);
                    [
                        scale * i[0] + t[0],
                        scale * i[1] + t[1],
                        scale * camera.depth(q),
                    ]
                });
                let b = [
                    c[0][0].min(c[1][0]).min(c[2][0]),
                    c[0][1].min(c[1][1]).min(c[2][1]),
                    c[0][0].max(c[1][0]).max(c[2][0]),
                    c[0][1].max(c[1][1]).max(c[2][1]),
                ];
                tris.push((c, b));
            }
        }
        Surface { tris }
    }

    /// The depth of the nearest surface point over image point `p`, if the ray hits.
    fn depth_at(&self, p: P2) -> Option<f64> {
        let mut best: Option<f64> = None;
        for (c, b) in &self.tris {
            if p[0] < b[0] || p[0] > b[2] || p[1] < b[1] || p[1] > b[3] {
                continue;
            }
            let (a, bb, cc) = (c[0], c[1], c[2]);
            let det = (bb[1] - cc[1]) * (a[0] - cc[0]) + (cc[0] - bb[0]) * (a[1] - cc[1]);
            if det.abs() < 1e-12 {
                continue;
            }
            let l1 = ((bb[1] - cc[1]) * (p[0] - cc[0]) + (cc[0] - bb[0]) * (p[1] - cc[1])) / det;
            let l2 = ((cc[1] - a[1]) * (p[0] - cc[0]) + (a[0] - cc[0]) * (p[1] - cc[1])) / det;
            let l3 = 1.0 - l1 - l2;
            let eps = -1e-9;
            if l1 < eps || l2 < eps || l3 < eps {
                continue;
            }
            let w = l1 * a[2] + l2 * bb[2] + l3 * cc[2];
            best = Some(best.map_or(w, |x: f64| x.max(w)));
        }
        best
    }
}

/// Whether `a` is in front of `b` where their outlines overlap: `Some(true)` or
/// `Some(false)` by a majority of the overlap's sample points, `None` when they do not
/// overlap (beyond `min_area`) or no sample tells.
pub(crate) fn in_front(
    a: &Shape2,
    sa: &Surface,
    b: &Shape2,
    sb: &Surface,
    min_area: f64,
) -> Option<bool> {
    let ba = a.bbox();
    let bb = b.bbox();
    if ba[2] <= bb[0] || bb[2] <= ba[0] || ba[3] <= bb[1] || bb[3] <= ba[1] {
        return None;
    }
    let overlap = a.intersect(b);
    if overlap.area() < min_area {
        return None;
    }
    let ob = overlap.bbox();
    let (mut front, mut behind) = (0usize, 0usize);
    for j in 0..SAMPLES {
        for i in 0..SAMPLES {
            let p = [
                ob[0] + (i as f64 + 0.5) / SAMPLES as f64 * (ob[2] - ob[0]),
                ob[1] + (j as f64 + 0.5) / SAMPLES as f64 * (ob[3] - ob[1]),
            ];
            if !contains(&overlap, p) {
                continue;
            }
            if let (Some(da), Some(db)) = (sa.depth_at(p), sb.depth_at(p)) {
                if da > db + 1e-9 {
                    front += 1;
                } else if db > da + 1e-9 {
                    behind += 1;
                }
            }
        }
    }
    match front.cmp(&behind) {
        std::cmp::Ordering::Greater => Some(true),
        std::cmp::Ordering::Less => Some(false),
        std::cmp::Ordering::Equal => None,
    }
}

/// Even-odd point test over every contour of a shape.
pub(crate) fn contains(s: &Shape2, p: P2) -> bool {
    let mut inside = false;
    for c in &s.contours {
        let n = c.len();
        for i in 0..n {
            let (a, b) = (c[i], c[(i + 1) % n]);
            if (a[1] > p[1]) != (b[1] > p[1]) {
                let x = a[0] + (p[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0]);
                if x > p[0] {
                    inside = !inside;
                }
            }
        }
    }
    inside
}

/// A paint order (back to front) of `n` elements already sorted by the fallback rule:
/// every measured "i in front of j" puts j before i; among the elements free to go next
/// the one earliest in the fallback order goes; a cycle is broken by the same rule.
pub(crate) fn topological(n: usize, front_of: &[(usize, usize)]) -> Vec<usize> {
    // Edges back → front.
    let mut succ: Vec<Vec<usize>> = vec![Vec::new(); n];
    let mut indeg = vec![0usize; n];
    for &(front, back) in front_of {
        succ[back].push(front);
        indeg[front] += 1;
    }
    let mut done = vec![false; n];
    let mut out = Vec::with_capacity(n);
    while out.len() < n {
        let next = (0..n)
            .find(|&k| !done[k] && indeg[k] == 0)
            .or_else(|| (0..n).find(|&k| !done[k]))
            .expect("some element is left");
        done[next] = true;
        out.push(next);
        for &s in &succ[next] {
            indeg[s] = indeg[s].saturating_sub(1);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn topological_order_respects_relations_and_breaks_cycles() {
        // 2 in front of 0, 0 in front of 1: 1, 0, 2.
        assert_eq!(topological(3, &[(2, 0), (0, 1)]), vec![1, 0, 2]);
        // A cycle 0 > 1 > 0 falls back to the given order.
        assert_eq!(topological(2, &[(0, 1), (1, 0)]), vec![0, 1]);
        assert_eq!(topological(3, &[]), vec![0, 1, 2]);
    }
}
