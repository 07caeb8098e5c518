//! Ring simplification (Douglas & Peucker, "Algorithms for the reduction of the number of
//! points required to represent a digitized line or its caricature", 1973): corners are
//! dropped while the ring stays within a distance tolerance of the original.
//!
//! Used where a shape only has to be about right and its vertex count is a cost: the
//! SVG's underpaint, a silhouette inset by a little over half a pixel, whose flattened
//! curves carry far more corners than a tenth of a pixel needs. The result may in rare
//! cases cross itself where two parts of a ring run closer than the tolerance; what uses
//! it fills with the non-zero rule and tolerates that.

use crate::scene::Contour;

/// Each ring of `shapes` simplified to within `tol`; rings left with fewer than three
/// corners are dropped (a hole or an island narrower than the tolerance).
pub(crate) fn simplified(shapes: &[Vec<Contour>], tol: f64) -> Vec<Vec<Contour>> {
    shapes
        .iter()
        .filter_map(|shape| {
            let mut rings = shape.iter().map(|r| ring(r, tol));
            let outer = rings.next()?;
            (outer.len() >= 3).then(|| {
                std::iter::once(outer)
                    .chain(rings.filter(|r| r.len() >= 3))
                    .collect()
            })
        })
        .collect()
}

/// A closed ring simplified to within `tol`: split at its first corner and the corner
/// farthest from it, each half simplified as an open line.
fn ring(r: &[[f64; 2]], tol: f64) -> Contour {
    let n = r.len();
    if n <= 3 {
        return r.to_vec();
    }
    let d2 = |p: [f64; 2], q: [f64; 2]| (p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2);
    let far = (1..n)
        .max_by(|&a, &b| d2(r[0], r[a]).total_cmp(&d2(r[0], r[b])))
        .unwrap_or(n / 2);
    let mut keep = vec![false; n];
    keep[0] = true;
    keep[far] = true;
    let closed: Vec<[f64; 2]> = r.iter().copied().chain(std::iter::once(r[0])).collect();
    let mut stack = vec![(0, far), (far, n)];
    while let Some((a, b)) = stack.pop() {
        if b <= a + 1 {
            continue;
        }
        let (p, q) = (closed[a], closed[b]);
        let (dx, dy) = (q[0] - p[0], q[1] - p[1]);
        let len2 = dx * dx + dy * dy;
        let mut worst = (0.0, a);
        for (k, &v) in closed.iter().enumerate().take(b).skip(a + 1) {
            // Distance to the segment p q (to p when it has no length).
            let t = if len2 > 0.0 {
                (((v[0] - p[0]) * dx + (v[1] - p[1]) * dy) / len2).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let e = d2(v, [p[0] + t * dx, p[1] + t * dy]);
            if e > worst.0 {
                worst = (e, k);
            }
        }
        if worst.0 > tol * tol {
            keep[worst.1] = true;
            stack.push((a, worst.1));
            stack.push((worst.1, b));
        }
    }
    r.iter()
        .zip(&keep)
        .filter(|(_, &k)| k)
        .map(|(&p, _)| p)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::signed_area;

    /// A finely flattened circle keeps its shape within the tolerance with far fewer
    /// corners; a straight run loses its inner corners; a ring narrower than the
    /// tolerance goes.
    #[test]
    fn keeps_the_shape_within_the_tolerance() {
        let circle: Contour = (0..720)
            .map(|k| {
                let a = k as f64 * std::f64::consts::TAU / 720.0;
                [10.0 * a.cos(), 10.0 * a.sin()]
            })
            .collect();
        let s = simplified(&[vec![circle.clone()]], 0.01);
        let r = &s[0][0];
        assert!(r.len() < 200 && r.len() > 20, "{}", r.len());
        for p in r {
            assert!(((p[0].hypot(p[1])) - 10.0).abs() < 1e-9);
        }
        // Every original corner within the tolerance of the simplified ring's area: the
        // area is kept to within perimeter × tolerance.
        let lost = signed_area(&circle) - signed_area(r);
        assert!(lost > 0.0 && lost < 0.01 * 63.0, "{lost}");

        let square = vec![
            [0.0, 0.0],
            [1.0, 0.0],
            [2.0, 0.0],
            [2.0, 2.0],
            [1.0, 2.0],
            [0.0, 2.0],
        ];
        assert_eq!(simplified(&[vec![square]], 1e-6)[0][0].len(), 4);
        let sliver = vec![[0.0, 0.0], [5.0, 0.0], [5.0, 0.001], [0.0, 0.001]];
        let with_hole = vec![
            vec![[-1.0, -1.0], [6.0, -1.0], [6.0, 1.0], [-1.0, 1.0]],
            sliver,
        ];
        assert_eq!(simplified(&[with_hole], 0.01)[0].len(), 1);
    }
}
