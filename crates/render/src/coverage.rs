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
//!
//! The image is accumulated in bands of [`BAND`] rows, top to bottom, each read out and
//! cleared before the next: a band's cells (a quarter of a megabyte at 512 px) stay in
//! the cache while edges are walked across them, and a view never touches a buffer the
//! size of the image, which costs a page fault per 4 kB when fresh. Each edge is walked
//! once, resuming at the next band exactly where it stopped: every contribution is the one
//! accumulating the whole image at once would add, only the order of the `f32` sums in a
//! cell may differ (a pixel off by one where a sum ties at one half).

use crate::scene::{point_key, PointKey};

/// Rows per band.
const BAND: usize = 32;

/// An accumulation band `w` pixels wide and [`BAND`] rows high, four premultiplied
/// channels each, for an image of `w × h` pixels.
pub(crate) struct Accumulator {
    w: usize,
    h: usize,
    /// Row stride `w + 2`: contributions right of the image land in the padding.
    acc: Vec<[f32; 4]>,
    /// Per row of the band, the first and one past the last cell touched: the running
    /// sum is zero outside (every ring is closed).
    span: [(usize, usize); BAND],
    /// One bit per cell of `acc`: whether an edge added to it. Only edge cells hold
    /// anything, so reading the image visits these and fills the runs between them.
    touched: Vec<u64>,
    /// Whether every cell is zero (a band read out clears what it read): only then is the
    /// buffer kept for the next accumulator of the thread.
    clean: bool,
}

/// The largest band kept for reuse (4,096 px wide, 2 MB): a rare huge render does not pin
/// its memory to the thread.
const MAX_SPARE_CELLS: usize = (4096 + 2) * BAND;

thread_local! {
    /// A zeroed band kept from the last accumulator of this thread: a fresh allocation
    /// costs a page fault per 4 kB on first touch.
    static SPARE: std::cell::RefCell<Vec<[f32; 4]>> = const { std::cell::RefCell::new(Vec::new()) };
}

/// An edge going down, in pixels, and where its walk has got to.
struct Line {
    /// Where the walk resumes (on the first row inside the image at first).
    x: f64,
    y: f64,
    /// The bottom end, clamped to the image.
    y_end: f64,
    dxdy: f64,
    /// The colour in 8-bit units, negated: positive rings accumulate negative sums
    /// (downward edges add on their right).
    c: [f32; 4],
}

impl Accumulator {
    pub fn new(w: u32, h: u32) -> Accumulator {
        let (w, h) = (w as usize, h as usize);
        let n = (w + 2) * BAND;
        let mut acc = SPARE.with(|s| std::mem::take(&mut *s.borrow_mut()));
        // All zero on entry: shorten, or grow with zeros.
        acc.truncate(n);
        acc.resize(n, [0.0; 4]);
        Accumulator {
            w,
            h,
            acc,
            span: [(usize::MAX, 0); BAND],
            touched: vec![0; n.div_ceil(64)],
            clean: true,
        }
    }

    /// Fills `edges` (see [`Edges`]) into `out`: RGBA8 `w × h × 4` bytes, row-major, all
    /// zero on entry.
    pub fn fill_image(&mut self, edges: &mut Edges, out: &mut [u8], alpha: Alpha) {
        let row = self.w * 4;
        self.fill(edges, |acc, y0, y1| {
            acc.read_band(&mut out[y0 * row..y1 * row], true, alpha);
            true
        });
    }

    /// Fills `edges` and hands the image to `rows`, a band of whole rows (RGBA8, `w × 4`
    /// bytes each) at a time, top to bottom; stops at the first error.
    pub fn fill_rows<E>(
        &mut self,
        edges: &mut Edges,
        alpha: Alpha,
        mut rows: impl FnMut(&[u8]) -> Result<(), E>,
    ) -> Result<(), E> {
        let row = self.w * 4;
        let mut band = vec![0u8; row * BAND.min(self.h)];
        let mut result = Ok(());
        self.fill(edges, |acc, y0, y1| {
            let px = &mut band[..(y1 - y0) * row];
            acc.read_band(px, false, alpha);
            result = rows(px);
            result.is_ok()
        });
        result
    }

    /// Walks every edge band by band, calling `read(self, y0, y1)` once rows `y0..y1`
    /// are accumulated; stops early when it returns false.
    fn fill(&mut self, edges: &mut Edges, mut read: impl FnMut(&mut Self, usize, usize) -> bool) {
        if self.w == 0 {
            // No pixel to fill (nor a row to hand on).
            edges.0.clear();
            return;
        }
        // By first row (see `lines`), so each band takes on the edges that start in it.
        let mut pending = self.lines(edges).into_iter().peekable();
        let mut active: Vec<Line> = Vec::new();
        self.clean = false;
        for y0 in (0..self.h).step_by(BAND) {
            let y1 = (y0 + BAND).min(self.h);
            let bottom = y1 as f64;
            while let Some(line) = pending.next_if(|l| l.y < bottom) {
                active.push(line);
            }
            let mut i = 0;
            while i < active.len() {
                self.walk(&mut active[i], y0, bottom);
                if active[i].y >= active[i].y_end {
                    active.swap_remove(i);
                } else {
                    i += 1;
                }
            }
            if !read(self, y0, y1) {
                // Left dirty: the buffer is not handed on.
                return;
            }
        }
        self.clean = true;
    }

    /// The edges of `edges`, each once with its summed colour, going down and clipped to
    /// the image's rows, in the order of their top ends.
    fn lines(&self, edges: &mut Edges) -> Vec<Line> {
        let e = &mut edges.0;
        // Top end's y first (as ordered bits: the same order as the numbers), then the
        // rest of both ends, so that copies of an edge come together.
        e.sort_unstable_by_key(|x| (ordered(x.0 .1), x.0 .0, x.1));
        let hf = self.h as f64;
        let mut lines = Vec::with_capacity(e.len());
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
            if !c.iter().any(|v| v.abs() > 1e-6) {
                // Cancelled (or not a number: nothing to add).
                continue;
            }
            let p = |k: PointKey| [f64::from_bits(k.0), f64::from_bits(k.1)];
            // `a` is above `b` (see `Edges::ring`).
            let (p0, p1) = (p(a), p(b));
            if !(p0[1].is_finite() && p1[1].is_finite()) || p1[1] <= 0.0 || p0[1] >= hf {
                continue;
            }
            let dxdy = (p1[0] - p0[0]) / (p1[1] - p0[1]);
            let y = p0[1].max(0.0);
            lines.push(Line {
                x: p0[0] + (y - p0[1]) * dxdy,
                y,
                y_end: p1[1].min(hf),
                dxdy,
                c: c.map(|v| -255.0 * v),
            });
        }
        e.clear();
        lines
    }

    /// Walks `line` over the band starting at row `y0`, up to `bottom` (the band's end).
    fn walk(&mut self, line: &mut Line, y0: usize, bottom: f64) {
        let wf = self.w as f64;
        let stride = self.w + 2;
        let (dxdy, c) = (line.dxdy, line.c);
        let y_end = line.y_end.min(bottom);
        let (mut x, mut y) = (line.x, line.y);
        // Left of the image, an edge still covers every pixel to its right: clamping x to
        // [0, w] keeps the coverage of the pixels inside exact.
        let clamp = |x: f64| x.clamp(0.0, wf);
        while y < y_end {
            let row = y.floor();
            let y_next = (row + 1.0).min(y_end);
            let dy = y_next - y;
            let x_next = x + dxdy * dy;
            let r = row as usize - y0;
            let base = r * stride;
            let (xa, xb) = if x < x_next {
                (clamp(x), clamp(x_next))
            } else {
                (clamp(x_next), clamp(x))
            };
            let xa_floor = xa.floor();
            let xa_i = xa_floor as usize;
            let xb_ceil = xb.ceil();
            let xb_i = xb_ceil as usize;
            let span = &mut self.span[r];
            *span = (span.0.min(xa_i), span.1.max(xb_i + 2));
            if xb_i <= xa_i + 1 {
                // Within one cell: split dy between it and the next by the mean x.
                let xm = 0.5 * (xa + xb) - xa_floor;
                self.add(base + xa_i, dy * (1.0 - xm), c);
                self.add(base + xa_i + 1, dy * xm, c);
            } else {
                // Across cells: the trapezoid's area in each, as fractions of dy.
                let s = 1.0 / (xb - xa);
                let xa_f = xa - xa_floor;
                let a0 = 0.5 * s * (1.0 - xa_f) * (1.0 - xa_f);
                let xb_f = xb - xb_ceil + 1.0;
                let am = 0.5 * s * xb_f * xb_f;
                self.add(base + xa_i, dy * a0, c);
                if xb_i == xa_i + 2 {
                    self.add(base + xa_i + 1, dy * (1.0 - a0 - am), c);
                } else {
                    let a1 = s * (1.5 - xa_f);
                    self.add(base + xa_i + 1, dy * (a1 - a0), c);
                    for xi in xa_i + 2..xb_i - 1 {
                        self.add(base + xi, dy * s, c);
                    }
                    let a2 = a1 + (xb_i - xa_i - 3) as f64 * s;
                    self.add(base + xb_i - 1, dy * (1.0 - a2 - am), c);
                }
                self.add(base + xb_i, dy * am, c);
            }
            x = x_next;
            y = y_next;
        }
        (line.x, line.y) = (x, y);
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

    /// Reads the band into `out` (its rows of RGBA8), premultiplied or with straight
    /// alpha, and clears it for the next band. Pixels nothing covers are written only
    /// when `out` is not `zeroed` on entry.
    fn read_band(&mut self, out: &mut [u8], zeroed: bool, alpha: Alpha) {
        let fill_run = |px: &mut [u8], c: [u8; 4]| {
            if c != [0; 4] || !zeroed {
                for o in px.chunks_exact_mut(4) {
                    o.copy_from_slice(&c);
                }
            }
        };
        let stride = self.w + 2;
        let rows = out.len() / (self.w * 4);
        for (r, span) in self.span.iter_mut().enumerate().take(rows) {
            let (x0, x1) = std::mem::replace(span, (usize::MAX, 0));
            let base = r * stride;
            // Cells right of the image (the padding) are never read, only cleared.
            if x1 > self.w {
                self.acc[base + x0.max(self.w)..base + x1.min(stride)].fill([0.0; 4]);
            }
            let x1 = x1.min(self.w);
            let px = &mut out[r * self.w * 4..(r + 1) * self.w * 4];
            if x0 >= x1 {
                fill_run(px, [0; 4]);
                continue;
            }
            fill_run(&mut px[..x0 * 4], [0; 4]);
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
            fill_run(&mut px[x1 * 4..], [0; 4]);
        }
        self.touched.fill(0);
    }
}

/// `f64` bits as a key in the order of the numbers (negative ones reversed below the
/// positive ones).
fn ordered(bits: u64) -> u64 {
    if bits >> 63 == 1 {
        !bits
    } else {
        bits | 1 << 63
    }
}

/// How [`Accumulator::fill_image`] and [`Accumulator::fill_rows`] store colour.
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
        if !self.clean {
            return;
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
    use super::{Accumulator, Alpha, Edges, BAND};

    fn image(rings: &[(Vec<[f64; 2]>, [f32; 4])], w: u32, h: u32) -> Vec<u8> {
        let mut edges = Edges::default();
        for (r, c) in rings {
            edges.ring(r, *c);
        }
        let mut out = vec![0; (w * h * 4) as usize];
        Accumulator::new(w, h).fill_image(&mut edges, &mut out, Alpha::Premultiplied);
        out
    }

    fn render(rings: &[Vec<[f64; 2]>], w: u32, h: u32) -> Vec<u8> {
        let white: Vec<_> = rings.iter().map(|r| (r.clone(), [1.0; 4])).collect();
        let out = image(&white, w, h);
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

    /// Edges crossing many bands resume where they stopped: a slanted quad over five
    /// bands covers its area, row by row as a whole, and the bands handed out one by one
    /// make the same image.
    #[test]
    fn bands_join_without_seams() {
        let h = 5 * BAND as u32 + 7;
        let quad = vec![
            [1.3, 0.4],
            [9.7, 2.0],
            [12.2, h as f64 - 0.3],
            [0.2, h as f64 - 3.1],
        ];
        let area = super::super::scene::signed_area(&quad).abs();
        let a = render(std::slice::from_ref(&quad), 14, h);
        let total: f64 = a.iter().map(|&v| f64::from(v) / 255.0).sum();
        assert!((total - area).abs() < 0.01 * area, "{total} vs {area}");
        // No row at a band's edge is lighter than its neighbours inside the quad.
        for y in (BAND..h as usize - 3).step_by(BAND) {
            assert_eq!(a[y * 14 + 6], 255, "row {y}");
            assert_eq!(a[(y - 1) * 14 + 6], 255, "row {}", y - 1);
        }
        let mut edges = Edges::default();
        edges.ring(&quad, [1.0; 4]);
        let mut rows = Vec::new();
        Accumulator::new(14, h)
            .fill_rows(&mut edges, Alpha::Premultiplied, |band| {
                assert_eq!(band.len() % (14 * 4), 0);
                rows.extend_from_slice(band);
                Ok::<(), ()>(())
            })
            .unwrap();
        let b: Vec<u8> = rows.chunks_exact(4).map(|p| p[3]).collect();
        assert_eq!(a, b);
    }

    /// Edges enter the band where they start, whatever their order and sign: rings from
    /// above the image and from its middle, given bottom one first.
    #[test]
    fn edges_start_in_their_band() {
        let w = 6;
        let low = vec![[0.0, 40.5], [3.0, 40.5], [3.0, 70.0], [0.0, 70.0]];
        let tall = vec![[3.0, -20.0], [6.0, -20.0], [6.0, 90.0], [3.0, 90.0]];
        let a = render(&[low, tall], w, 70);
        for y in 0..70 {
            let left = if y < 40 {
                0
            } else if y == 40 {
                128
            } else {
                255
            };
            assert_eq!(
                &a[y * 6..y * 6 + 6],
                &[left, left, left, 255, 255, 255],
                "row {y}"
            );
        }
        let values = [-1e9, -2.5, -1e-300, 0.0, 1e-300, 0.5, 3.0, 1e9];
        for pair in values.windows(2) {
            let (x, y): (f64, f64) = (pair[0], pair[1]);
            assert!(
                super::ordered(x.to_bits()) < super::ordered(y.to_bits()),
                "{x} {y}"
            );
        }
    }

    /// Random polygons on images of random sizes (heights below, at and across band
    /// boundaries, corners on band edges and far outside): the bands handed out one by
    /// one are the whole image, byte for byte, in both alpha modes.
    #[test]
    fn bands_are_the_image_on_random_polygons() {
        let mut rng = clipflip_geom::Rng::new(0x9e37_79b9_7f4a_7c15);
        let mut next = move || rng.unit();
        for case in 0..400 {
            let w = 1 + (next() * 40.0) as u32;
            let h = 1 + (next() * 100.0) as u32;
            let mut edges = Edges::default();
            let mut copy = Edges::default();
            for _ in 0..1 + (next() * 4.0) as usize {
                let ring: Vec<[f64; 2]> = (0..3 + (next() * 5.0) as usize)
                    .map(|_| {
                        let x = next() * (w as f64 + 20.0) - 10.0;
                        let y = match (next() * 3.0) as u32 {
                            // On a band's edge.
                            0 => (BAND * (next() * 4.0) as usize) as f64,
                            _ => next() * (h as f64 + 20.0) - 10.0,
                        };
                        [x, y]
                    })
                    .collect();
                let c = [next() as f32, next() as f32, next() as f32, 1.0];
                edges.ring(&ring, c);
                copy.ring(&ring, c);
            }
            for alpha in [Alpha::Premultiplied, Alpha::Straight] {
                let (mut e1, mut e2) = (Edges(edges.0.clone()), Edges(copy.0.clone()));
                let mut whole = vec![0u8; (w * h * 4) as usize];
                Accumulator::new(w, h).fill_image(&mut e1, &mut whole, alpha);
                let mut rows = Vec::new();
                Accumulator::new(w, h)
                    .fill_rows(&mut e2, alpha, |band| {
                        rows.extend_from_slice(band);
                        Ok::<(), ()>(())
                    })
                    .unwrap();
                assert!(rows == whole, "case {case}: {w} × {h}, {alpha:?}");
            }
        }
    }

    /// Two polygons sharing an edge add up to full coverage along it: no seam.
    #[test]
    fn shared_edges_leave_no_seam() {
        let left = vec![[0.0, 0.0], [1.3, 0.0], [1.7, 3.0], [0.0, 3.0]];
        let right = vec![[1.3, 0.0], [3.0, 0.0], [3.0, 3.0], [1.7, 3.0]];
        assert!(render(&[left, right], 3, 3).iter().all(|&a| a == 255));
    }

    /// Edges summed before they are walked give the image of the rings filled one by one
    /// and added: shared edges of one colour cancel, of two colours combine.
    #[test]
    fn summed_edges_are_the_rings() {
        let left = vec![[0.2, 0.1], [1.3, 0.0], [1.7, 3.0], [0.0, 2.9]];
        let right = vec![[1.3, 0.0], [3.0, 0.4], [2.8, 3.0], [1.7, 3.0]];
        let (red, blue) = ([0.8, 0.1, 0.1, 1.0], [0.1, 0.2, 0.7, 0.9]);
        for colours in [(red, red), (red, blue)] {
            let one = image(&[(left.clone(), colours.0)], 4, 4);
            let two = image(&[(right.clone(), colours.1)], 4, 4);
            let both = image(
                &[(left.clone(), colours.0), (right.clone(), colours.1)],
                4,
                4,
            );
            let worst = one
                .iter()
                .zip(&two)
                .zip(&both)
                .map(|((x, y), z)| (u16::from(*x) + u16::from(*y)).abs_diff(u16::from(*z)))
                .max();
            assert!(worst <= Some(1), "{one:?}\n{two:?}\n{both:?}");
        }
    }

    /// A buffer handed on to the next accumulator is clean: the second image does not see
    /// the first, even when the first stopped half way.
    #[test]
    fn a_reused_buffer_starts_empty() {
        let big = vec![[-1.0, -1.0], [9.0, -1.0], [9.0, 9.0], [-1.0, 9.0]];
        assert!(render(std::slice::from_ref(&big), 8, 8)
            .iter()
            .all(|&a| a == 255));
        let dot = vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
        let a = render(std::slice::from_ref(&dot), 6, 9);
        assert_eq!(a.iter().filter(|&&a| a > 0).count(), 1, "{a:?}");
        let tall = vec![[-1.0, -1.0], [9.0, -1.0], [9.0, 99.0], [-1.0, 99.0]];
        let mut edges = Edges::default();
        edges.ring(&tall, [1.0; 4]);
        let stopped = Accumulator::new(8, 100).fill_rows(&mut edges, Alpha::Straight, |_| Err(()));
        assert!(stopped.is_err());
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
