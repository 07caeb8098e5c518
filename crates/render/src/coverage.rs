//! Exact-area anti-aliased filling of many disjoint coloured polygons at once, by signed
//! area accumulation (the method of font rasterisers such as font-rs and stb_truetype,
//! after Levien, "Inside the fastest font renderer in the world", 2016).
//!
//! Every polygon edge adds, to the cells it crosses, its signed area contribution times
//! the polygon's premultiplied colour; a running sum along each row then yields, per
//! pixel, Σ coverage × colour over all polygons. For polygons that do not overlap (the
//! visible regions of a scaffold tile the image) that is exactly their coverage-weighted
//! composite, seam-free where they meet, at the cost of one pass over the edges and one
//! over the image, whatever the number of polygons.

use crate::scene::{point_key, PointKey};

/// An accumulation buffer of `w × h` pixels, four premultiplied channels each.
pub(crate) struct Accumulator {
    w: usize,
    h: usize,
    /// Row stride `w + 2`: contributions right of the image land in the padding.
    acc: Vec<[f32; 4]>,
    /// Per row, the first and one past the last cell touched: the running sum is zero
    /// outside (every ring is closed).
    span: Vec<(usize, usize)>,
    /// Whether [`Accumulator::write_rgba8`] has run: it leaves every cell zero.
    flushed: bool,
    /// One bit per cell of `acc`: whether an edge added to it. Only edge cells hold
    /// anything, so reading the image visits these and fills the runs between them.
    touched: Vec<u64>,
}

/// The largest buffer kept for reuse (a 1024 px view; 16 MB): a rare huge render does
/// not pin its memory to the thread.
const MAX_SPARE_CELLS: usize = 1026 * 1024;

thread_local! {
    /// A zeroed buffer kept from the last accumulator of this thread: a 512 px view needs
    /// 4 MB, and a fresh allocation costs a page fault per 4 kB on first touch, more than
    /// the filling itself. Every cell an accumulator touches is zeroed again when it drops.
    static SPARE: std::cell::RefCell<Vec<[f32; 4]>> = const { std::cell::RefCell::new(Vec::new()) };
}

impl Accumulator {
    pub fn new(w: u32, h: u32) -> Accumulator {
        let (w, h) = (w as usize, h as usize);
        let n = (w + 2) * h;
        let mut acc = SPARE.with(|s| std::mem::take(&mut *s.borrow_mut()));
        // All zero on entry: shorten, or grow with zeros.
        acc.truncate(n);
        acc.resize(n, [0.0; 4]);
        Accumulator {
            w,
            h,
            acc,
            span: vec![(usize::MAX, 0); h],
            flushed: false,
            touched: vec![0; n.div_ceil(64)],
        }
    }

    /// Adds a closed ring (pixel coordinates, y down) filled with premultiplied colour `c`
    /// (channels 0–1): outer rings with positive shoelace area, holes negative.
    #[cfg(test)]
    pub fn ring(&mut self, pts: &[[f64; 2]], c: [f32; 4]) {
        // In 8-bit units, and negated: positive rings accumulate negative sums (downward
        // edges add on their right).
        let c = c.map(|v| -255.0 * v);
        let n = pts.len();
        for i in 0..n {
            self.line(pts[i], pts[(i + 1) % n], c);
        }
    }

    /// Adds the edges of `edges` (see [`Edges`]), each once with its summed colour.
    pub fn edges(&mut self, edges: &mut Edges) {
        let e = &mut edges.0;
        e.sort_unstable_by_key(|x| (x.0, x.1));
        let mut i = 0;
        while i < e.len() {
            let (a, b) = (e[i].0, e[i].1);
            let mut c = [0.0f32; 4];
            while i < e.len() && (e[i].0, e[i].1) == (a, b) {
                for (sum, v) in c.iter_mut().zip(e[i].2) {
                    *sum += v;
                }
                i += 1;
            }
            if c.iter().any(|v| v.abs() > 1e-6) {
                let p = |k: PointKey| [f64::from_bits(k.0), f64::from_bits(k.1)];
                self.line(p(a), p(b), c.map(|v| -255.0 * v));
            }
        }
        e.clear();
    }

    fn line(&mut self, p0: [f64; 2], p1: [f64; 2], c: [f32; 4]) {
        if p0[1] == p1[1] || !(p0[1].is_finite() && p1[1].is_finite()) {
            return;
        }
        let (dir, p0, p1) = if p0[1] < p1[1] {
            (1.0, p0, p1)
        } else {
            (-1.0, p1, p0)
        };
        let hf = self.h as f64;
        if p1[1] <= 0.0 || p0[1] >= hf {
            return;
        }
        let wf = self.w as f64;
        let stride = self.w + 2;
        let dxdy = (p1[0] - p0[0]) / (p1[1] - p0[1]);
        let y_start = p0[1].max(0.0);
        let y_end = p1[1].min(hf);
        let mut x = p0[0] + (y_start - p0[1]) * dxdy;
        let mut y = y_start;
        // Left of the image, an edge still covers every pixel to its right: clamping x to
        // [0, w] keeps the coverage of the pixels inside exact.
        let clamp = |x: f64| x.clamp(0.0, wf);
        while y < y_end {
            let row = y.floor();
            let y_next = (row + 1.0).min(y_end);
            let dy = y_next - y;
            let x_next = x + dxdy * dy;
            let d = dy * dir;
            let base = row as usize * stride;
            let span = &mut self.span[row as usize];
            let (xa, xb) = if x < x_next {
                (clamp(x), clamp(x_next))
            } else {
                (clamp(x_next), clamp(x))
            };
            let xa_floor = xa.floor();
            let xa_i = xa_floor as usize;
            let xb_ceil = xb.ceil();
            let xb_i = xb_ceil as usize;
            *span = (span.0.min(xa_i), span.1.max(xb_i + 2));
            if xb_i <= xa_i + 1 {
                // Within one cell: split d between it and the next by the mean x.
                let xm = 0.5 * (xa + xb) - xa_floor;
                self.add(base + xa_i, d * (1.0 - xm), c);
                self.add(base + xa_i + 1, d * xm, c);
            } else {
                // Across cells: the trapezoid's area in each, as fractions of d.
                let s = 1.0 / (xb - xa);
                let xa_f = xa - xa_floor;
                let a0 = 0.5 * s * (1.0 - xa_f) * (1.0 - xa_f);
                let xb_f = xb - xb_ceil + 1.0;
                let am = 0.5 * s * xb_f * xb_f;
                self.add(base + xa_i, d * a0, c);
                if xb_i == xa_i + 2 {
                    self.add(base + xa_i + 1, d * (1.0 - a0 - am), c);
                } else {
                    let a1 = s * (1.5 - xa_f);
                    self.add(base + xa_i + 1, d * (a1 - a0), c);
                    for xi in xa_i + 2..xb_i - 1 {
                        self.add(base + xi, d * s, c);
                    }
                    let a2 = a1 + (xb_i - xa_i - 3) as f64 * s;
                    self.add(base + xb_i - 1, d * (1.0 - a2 - am), c);
                }
                self.add(base + xb_i, d * am, c);
            }
            x = x_next;
            y = y_next;
        }
    }

    #[inline(always)]
    fn add(&mut self, i: usize, a: f64, c: [f32; 4]) {
        self.touched[i >> 6] |= 1 << (i & 63);
        let a = a as f32;
        let cell = &mut self.acc[i];
        for k in 0..4 {
            cell[k] += a * c[k];
        }
    }

    /// The accumulated image as RGBA8 (`w × h × 4` bytes, row-major, all zero on entry),
    /// premultiplied or with straight alpha. Empties the accumulator (each cell is cleared
    /// as it is read, for the next user of the buffer).
    pub fn write_rgba8(&mut self, out: &mut [u8], alpha: Alpha) {
        self.flushed = true;
        let stride = self.w + 2;
        for (y, &(x0, x1)) in self.span.iter().enumerate() {
            let x1 = x1.min(self.w);
            if x0 >= x1 {
                continue;
            }
            let base = y * stride;
            let px = &mut out[y * self.w * 4..(y + 1) * self.w * 4];
            let mut sum = [0.0f32; 4];
            let mut last = [0u8; 4];
            // Between edge cells the running sum, and so the pixel, stays that of the
            // last edge cell: those runs are filled without reading their cells.
            let mut from = x0;
            let (lo, hi) = (base + x0, base + x1);
            for wi in lo >> 6..hi.div_ceil(64) {
                let mut word = self.touched[wi];
                let start = wi << 6;
                if start < lo {
                    word &= u64::MAX << (lo - start);
                }
                if hi - start < 64 {
                    word &= (1u64 << (hi - start)) - 1;
                }
                while word != 0 {
                    let i = start + word.trailing_zeros() as usize;
                    word &= word - 1;
                    let x = i - base;
                    fill_run(&mut px[from * 4..x * 4], last);
                    let cell = &mut self.acc[i];
                    for k in 0..4 {
                        sum[k] += cell[k];
                    }
                    *cell = [0.0; 4];
                    // `as u8` saturates; premultiplied, so no channel above alpha.
                    let a = sum[3].clamp(0.0, 255.0);
                    last[3] = (a + 0.5) as u8;
                    // Straight: divided by the alpha the pixel is stored with.
                    let k = match alpha {
                        Alpha::Straight if last[3] > 0 => 255.0 / f32::from(last[3]),
                        _ => 1.0,
                    };
                    for c in 0..3 {
                        last[c] = (sum[c].max(0.0).min(a) * k + 0.5).min(255.0) as u8;
                    }
                    px[x * 4..x * 4 + 4].copy_from_slice(&last);
                    from = x + 1;
                }
            }
            fill_run(&mut px[from * 4..x1 * 4], last);
        }
    }
}

/// Sets every pixel of `px` (RGBA8, zero on entry) to `c`.
fn fill_run(px: &mut [u8], c: [u8; 4]) {
    if c != [0; 4] {
        for o in px.chunks_exact_mut(4) {
            o.copy_from_slice(&c);
        }
    }
}

/// How [`Accumulator::write_rgba8`] stores colour.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Alpha {
    /// As tiny-skia's pixmaps hold it.
    Premultiplied,
    /// As PNG holds it.
    Straight,
}

/// Coloured edges of rings to accumulate, where an edge that two rings share (the same two
/// points, bit for bit, either way round) is walked once with the two colours summed:
/// coverage is linear in the edges, so this is exact. Where two shapes of one colour meet
/// (the strips of a curved wall) the edge cancels and costs nothing; where two colours
/// meet it costs one walk instead of two.
#[derive(Default)]
pub(crate) struct Edges(Vec<(PointKey, PointKey, [f32; 4])>);

impl Edges {
    /// Adds a closed ring (pixel coordinates, y down) filled with premultiplied colour `c`
    /// (channels 0–1): outer rings with positive shoelace area, holes negative.
    pub fn ring(&mut self, pts: &[[f64; 2]], c: [f32; 4]) {
        let n = pts.len();
        for i in 0..n {
            let (a, b) = (pts[i], pts[(i + 1) % n]);
            if a[1] == b[1] {
                // Horizontal: adds nothing to any cell.
                continue;
            }
            // One direction per edge, the colour negated for the other.
            if (a[1], a[0]) < (b[1], b[0]) {
                self.0.push((point_key(a), point_key(b), c));
            } else {
                self.0.push((point_key(b), point_key(a), c.map(|v| -v)));
            }
        }
    }
}

impl Drop for Accumulator {
    fn drop(&mut self) {
        let stride = self.w + 2;
        for (y, &(x0, x1)) in self.span.iter().enumerate() {
            // Cells right of the image (`x ≥ w`, the padding) are never read.
            let x0 = if self.flushed { x0.max(self.w) } else { x0 };
            if x0 < x1 {
                self.acc[y * stride + x0..y * stride + x1.min(stride)].fill([0.0; 4]);
            }
        }
        let acc = std::mem::take(&mut self.acc);
        SPARE.with(|s| {
            let mut spare = s.borrow_mut();
            if acc.capacity() > spare.capacity() && acc.capacity() <= MAX_SPARE_CELLS {
                *spare = acc;
            }
        });
    }
}

#[cfg(test)]
mod tests {
    use super::Accumulator;

    fn render(rings: &[Vec<[f64; 2]>], w: u32, h: u32) -> Vec<u8> {
        let mut acc = Accumulator::new(w, h);
        for r in rings {
            acc.ring(r, [1.0, 1.0, 1.0, 1.0]);
        }
        let mut out = vec![0; (w * h * 4) as usize];
        acc.write_rgba8(&mut out, super::Alpha::Premultiplied);
        out.chunks_exact(4).map(|p| p[3]).collect()
    }

    /// Coverage is the exact area of the polygon in each pixel.
    #[test]
    fn coverage_is_area() {
        // A square from (0.5, 0.5) to (2.5, 2.5).
        let sq = vec![[0.5, 0.5], [2.5, 0.5], [2.5, 2.5], [0.5, 2.5]];
        let a = render(&[sq], 3, 3);
        assert_eq!(a, vec![64, 128, 64, 128, 255, 128, 64, 128, 64]);
        // A triangle covering the lower-left half of a 2 × 2 image.
        let tri = vec![[0.0, 0.0], [2.0, 2.0], [0.0, 2.0]];
        let a = render(&[tri], 2, 2);
        assert_eq!(a, vec![128, 0, 255, 128]);
    }

    /// Two polygons sharing an edge add up to full coverage along it: no seam.
    #[test]
    fn shared_edges_leave_no_seam() {
        let left = vec![[0.0, 0.0], [1.3, 0.0], [1.7, 3.0], [0.0, 3.0]];
        let right = vec![[1.3, 0.0], [3.0, 0.0], [3.0, 3.0], [1.7, 3.0]];
        assert!(render(&[left, right], 3, 3).iter().all(|&a| a == 255));
    }

    /// Edges summed before they are walked give the same image as rings walked one by
    /// one: shared edges of one colour cancel, of two colours combine.
    #[test]
    fn summed_edges_are_the_rings() {
        let left = vec![[0.2, 0.1], [1.3, 0.0], [1.7, 3.0], [0.0, 2.9]];
        let right = vec![[1.3, 0.0], [3.0, 0.4], [2.8, 3.0], [1.7, 3.0]];
        let (red, blue) = ([0.8, 0.1, 0.1, 1.0], [0.1, 0.2, 0.7, 0.9]);
        for colours in [(red, red), (red, blue)] {
            let mut one = Accumulator::new(4, 4);
            one.ring(&left, colours.0);
            one.ring(&right, colours.1);
            let mut a = vec![0; 64];
            one.write_rgba8(&mut a, super::Alpha::Premultiplied);
            drop(one);
            let mut edges = super::Edges::default();
            edges.ring(&left, colours.0);
            edges.ring(&right, colours.1);
            let mut two = Accumulator::new(4, 4);
            two.edges(&mut edges);
            let mut b = vec![0; 64];
            two.write_rgba8(&mut b, super::Alpha::Premultiplied);
            let worst = a.iter().zip(&b).map(|(x, y)| x.abs_diff(*y)).max();
            assert!(worst <= Some(1), "{a:?}\n{b:?}");
        }
    }

    /// A buffer handed on to the next accumulator is clean: the second image does not see
    /// the first.
    #[test]
    fn a_reused_buffer_starts_empty() {
        let big = vec![[-1.0, -1.0], [9.0, -1.0], [9.0, 9.0], [-1.0, 9.0]];
        assert!(render(&[big], 8, 8).iter().all(|&a| a == 255));
        let dot = vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
        let a = render(&[dot], 6, 9);
        assert_eq!(a.iter().filter(|&&a| a > 0).count(), 1, "{a:?}");
    }

    /// Parts outside the image (any side) and holes are handled.
    #[test]
    fn clipping_and_holes() {
        let big = vec![[-5.0, -5.0], [8.0, -5.0], [8.0, 8.0], [-5.0, 8.0]];
        let hole = vec![[1.0, 1.0], [1.0, 2.0], [2.0, 2.0], [2.0, 1.0]];
        let a = render(&[big, hole], 3, 3);
        assert_eq!(a, vec![255, 255, 255, 255, 0, 255, 255, 255, 255]);
    }
}
