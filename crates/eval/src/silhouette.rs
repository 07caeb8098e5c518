//! Silhouettes: an assembly's triangles projected by an orthographic camera and
//! rasterised into a bit mask, one sample at each pixel centre (no anti-aliasing, so that
//! the IoU is a plain ratio of pixel counts).

use crate::assembly::{Assembly, Vec3};
use crate::camera::{dot, ScoreView};

/// A square window of the image plane: `origin` is the lower-left corner, `size` the side.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Window {
    pub origin: [f64; 2],
    pub size: f64,
}

impl Window {
    /// The square window holding `points`, centred on their bounding box, whose side is
    /// the larger side of that box plus `padding` of it on every side (0.12 is 12%).
    pub fn around(points: impl IntoIterator<Item = [f64; 2]>, padding: f64) -> Window {
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for p in points {
            for k in 0..2 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
        if lo[0] > hi[0] {
            return Window {
                origin: [0.0, 0.0],
                size: 1.0,
            };
        }
        let side = (hi[0] - lo[0]).max(hi[1] - lo[1]);
        let size = if side > 0.0 {
            side * (1.0 + 2.0 * padding)
        } else {
            1.0
        };
        let c = [(lo[0] + hi[0]) * 0.5, (lo[1] + hi[1]) * 0.5];
        Window {
            origin: [c[0] - size * 0.5, c[1] - size * 0.5],
            size,
        }
    }
}

/// A `res × res` bit mask, row 0 at the bottom.
#[derive(Clone, Debug, PartialEq)]
pub struct Mask {
    pub res: usize,
    pub bits: Vec<bool>,
}

impl Mask {
    pub fn count(&self) -> usize {
        self.bits.iter().filter(|&&b| b).count()
    }

    /// Intersection over union of two masks of one size; 1 when both are empty.
    pub fn iou(&self, other: &Mask) -> f64 {
        let (mut i, mut u) = (0usize, 0usize);
        for (a, b) in self.bits.iter().zip(&other.bits) {
            i += usize::from(*a && *b);
            u += usize::from(*a || *b);
        }
        if u == 0 {
            1.0
        } else {
            i as f64 / u as f64
        }
    }
}

/// The projection of every vertex of `a` onto the image plane of `view`.
pub fn project(a: &Assembly, view: ScoreView) -> Vec<[f64; 2]> {
    let (r, u) = view.image_axes();
    a.vertices
        .iter()
        .map(|&p: &Vec3| [dot(p, r), dot(p, u)])
        .collect()
}

/// The silhouette of `a` seen from `view` in `window`, `res` pixels a side.
pub fn silhouette(a: &Assembly, view: ScoreView, window: Window, res: usize) -> Mask {
    let pts = project(a, view);
    let scale = res as f64 / window.size;
    let px: Vec<[f64; 2]> = pts
        .iter()
        .map(|p| {
            [
                (p[0] - window.origin[0]) * scale,
                (p[1] - window.origin[1]) * scale,
            ]
        })
        .collect();
    let mut bits = vec![false; res * res];
    for s in &a.solids {
        for t in &s.triangles {
            fill_triangle(&mut bits, res, t.map(|i| px[i as usize]));
        }
    }
    Mask { res, bits }
}

/// Sets every pixel whose centre lies in the closed triangle. Triangles seen edge-on
/// (zero area) are skipped: a closed solid's silhouette is covered by its other faces.
fn fill_triangle(bits: &mut [bool], res: usize, [a, b, c]: [[f64; 2]; 3]) {
    let area = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    if area.abs() < 1e-12 {
        return;
    }
    let (a, b, c) = if area < 0.0 { (a, c, b) } else { (a, b, c) };
    let x0 = (a[0].min(b[0]).min(c[0]) - 0.5).ceil().max(0.0) as usize;
    let x1 = (a[0].max(b[0]).max(c[0]) - 0.5)
        .floor()
        .min(res as f64 - 1.0);
    let y0 = (a[1].min(b[1]).min(c[1]) - 0.5).ceil().max(0.0) as usize;
    let y1 = (a[1].max(b[1]).max(c[1]) - 0.5)
        .floor()
        .min(res as f64 - 1.0);
    if x1 < 0.0 || y1 < 0.0 {
        return;
    }
    let edge = |p: [f64; 2], q: [f64; 2], x: f64, y: f64| {
        (q[0] - p[0]) * (y - p[1]) - (q[1] - p[1]) * (x - p[0])
    };
    // A relative slack so that pixel centres exactly on an edge shared by two triangles
    // are not lost to rounding on both.
    let eps = -1e-9 * area.abs();
    for y in y0..=y1 as usize {
        let yc = y as f64 + 0.5;
        for x in x0..=x1 as usize {
            let xc = x as f64 + 0.5;
            if edge(a, b, xc, yc) >= eps && edge(b, c, xc, yc) >= eps && edge(c, a, xc, yc) >= eps {
                bits[y * res + x] = true;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_square_covers_its_pixels() {
        let mut a = Assembly::default();
        a.push_solid(
            "sq",
            &[
                [0.0, 0.0, 0.0],
                [4.0, 0.0, 0.0],
                [4.0, 4.0, 0.0],
                [0.0, 4.0, 0.0],
            ],
            &[[0, 1, 2], [0, 2, 3]],
        );
        let w = Window {
            origin: [0.0, 0.0],
            size: 8.0,
        };
        let m = silhouette(&a, ScoreView::Canonical(clipflip_geom::View::Front), w, 8);
        assert_eq!(m.count(), 16);
        assert!(m.bits[0] && m.bits[3 * 8 + 3] && !m.bits[4]);
    }

    #[test]
    fn window_pads_the_larger_side() {
        let w = Window::around([[0.0, 0.0], [10.0, 5.0]], 0.12);
        assert!((w.size - 12.4).abs() < 1e-12);
        assert!((w.origin[0] + 1.2).abs() < 1e-12 && (w.origin[1] - (2.5 - 6.2)).abs() < 1e-12);
    }
}
