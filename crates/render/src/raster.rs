//! The raster scaffold: an adaptively supersampled z-buffer.
//!
//! Every front-facing triangle is scan-converted into a depth buffer of one sample per
//! pixel (a sample takes the nearest surface; ties within the scene's depth tolerance go
//! to the later-painted part, as in the vector output). Pixels whose 8 neighbours do not
//! all show the same colour are edge pixels; they are scan-converted again with
//! `samples × samples` samples each, and only they (each triangle visits only the edge
//! pixels of the rows it spans), so interiors cost one sample while every edge is
//! anti-aliased as with full supersampling. Edges between surfaces of one colour (the
//! strips of a curved wall) are no edges here: supersampling them could not change a
//! pixel. Shading parts are laid onto the samples of their host caps. Outlines are
//! stroked (tiny-skia, anti-aliased) along the visible stretches of every silhouette and
//! crease edge, computed exactly as for the vector output: a depth-buffer test at pixel
//! resolution misjudges lines that run along a face boundary, and lines are what a
//! designer traces. Translucent parts (fill opacity below 1) are rendered as the vector
//! output draws them: the opaque parts first, then each translucent part on its own, with
//! the opaque parts as colourless occluders, laid over them back to front, so what lies
//! behind a translucent part shows through it.

use clipflip_clipart::StrokeStyle;
use tiny_skia::{FillRule, LineCap, LineJoin, Paint, PathBuilder, Pixmap, Stroke, Transform};

use crate::drawing::highlight_width;
use crate::scene::{lay_over, premultiplied, Scene, Viewport};
use crate::style::{RenderOptions, HIGHLIGHT};
use crate::visibility::visible_edges;

const EMPTY: u32 = u32::MAX;

/// Maps image coordinates to sample coordinates.
#[derive(Clone, Copy)]
struct ToSamples {
    s: f64,
    dx: f64,
    dy: f64,
}

impl ToSamples {
    fn apply(&self, p: [f64; 2]) -> [f64; 2] {
        [p[0] * self.s + self.dx, p[1] * self.s + self.dy]
    }
}

/// A triangle in sample coordinates, with depth.
type SampleTri = [[f64; 3]; 3];
/// A decal's triangles in image coordinates: (host surface, colour class, triangles).
type DecalTris = (u32, u32, Vec<[[f64; 2]; 3]>);

/// `⌊x⌋` without a libm call (x86-64's baseline has no rounding instruction); `x` must be
/// finite and within `i64`.
#[inline(always)]
fn floor_i(x: f64) -> i64 {
    let t = x as i64;
    t - i64::from((t as f64) > x)
}

/// `⌈x⌉`, as [`floor_i`].
#[inline(always)]
fn ceil_i(x: f64) -> i64 {
    let t = x as i64;
    t + i64::from((t as f64) < x)
}

/// A triangle set up for scan conversion on a grid of `w × h` samples: its bounding rows
/// and columns, barycentric weights and depth as affine functions of the sample position.
struct Setup {
    x0: i64,
    x1: i64,
    y0: i64,
    y1: i64,
    e: [[f64; 3]; 3],
    dz: [f64; 3],
}

impl Setup {
    fn new(p: &SampleTri, w: usize, h: usize) -> Option<Setup> {
        let [a, b, c] = *p;
        let area = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
        if area.is_nan() || area.abs() < 1e-12 {
            return None;
        }
        let clamp = |v: f64, hi: f64| v.clamp(-1.0, hi);
        let (wf, hf) = (w as f64, h as f64);
        let x0 = ceil_i(clamp(a[0].min(b[0]).min(c[0]) - 0.5, wf)).max(0);
        let x1 = floor_i(clamp(a[0].max(b[0]).max(c[0]) - 0.5, wf)).min(w as i64 - 1);
        let y0 = ceil_i(clamp(a[1].min(b[1]).min(c[1]) - 0.5, hf)).max(0);
        let y1 = floor_i(clamp(a[1].max(b[1]).max(c[1]) - 0.5, hf)).min(h as i64 - 1);
        if x0 > x1 || y0 > y1 {
            return None;
        }
        let inv = 1.0 / area;
        let edge = |p: [f64; 3], q: [f64; 3]| {
            let (ex, ey) = (q[0] - p[0], q[1] - p[1]);
            [-ey * inv, ex * inv, (ey * p[0] - ex * p[1]) * inv]
        };
        let e = [edge(b, c), edge(c, a), edge(a, b)];
        let dz = [0, 1, 2].map(|k| e[0][k] * a[2] + e[1][k] * b[2] + e[2][k] * c[2]);
        Some(Setup {
            x0,
            x1,
            y0,
            y1,
            e,
            dz,
        })
    }

    /// The columns of row `y` whose sample centres `x + 0.5` are inside the triangle
    /// (edges inclusive): each barycentric weight is affine in x, so each bounds x from
    /// one side, and long thin triangles (walls seen at a grazing angle) cost their span,
    /// not their bounding box.
    #[inline]
    fn span(&self, y: i64) -> Option<(usize, usize)> {
        const TOL: f64 = -1e-9;
        let sy = y as f64 + 0.5;
        let (mut lo, mut hi) = (self.x0 as f64 + 0.5, self.x1 as f64 + 0.5);
        for e in &self.e {
            let c = e[1] * sy + e[2] - TOL;
            if e[0] > 0.0 {
                lo = lo.max(-c / e[0]);
            } else if e[0] < 0.0 {
                hi = hi.min(-c / e[0]);
            } else if c < 0.0 {
                return None;
            }
        }
        if lo.is_nan() || hi.is_nan() || lo > hi {
            return None;
        }
        let xa = ceil_i(lo - 0.5).max(self.x0);
        let xb = floor_i(hi - 0.5).min(self.x1);
        (xa <= xb).then_some((xa as usize, xb as usize))
    }

    #[inline(always)]
    fn depth(&self, x: usize, y: i64) -> f64 {
        self.dz[0] * (x as f64 + 0.5) + self.dz[1] * (y as f64 + 0.5) + self.dz[2]
    }
}

/// The depth test of both passes: the nearer surface wins; within the scene's tolerance
/// the later-painted part of another instance does, as in the vector output.
struct DepthTest {
    eps: f64,
    /// Per surface: (paint order, instance).
    prio: Vec<(usize, usize)>,
}

impl DepthTest {
    #[inline(always)]
    fn wins(&self, d: f64, zb: f32, old: u32, surf: u32) -> bool {
        let zb = f64::from(zb);
        if d > zb + self.eps {
            return true;
        }
        if d < zb - self.eps || old == EMPTY {
            return false;
        }
        let (mine, theirs) = (self.prio[surf as usize], self.prio[old as usize]);
        theirs.1 != mine.1 && mine > theirs
    }
}

/// The edge pixels, row by row: `xs[rows[y]..rows[y + 1]]` are the sorted columns of
/// row `y`'s edge pixels, and a pixel's index in `xs` is its slot of `n × n` samples.
struct EdgePixels {
    rows: Vec<u32>,
    xs: Vec<u32>,
}

impl EdgePixels {
    /// Pixels on an edge: one of its 8 neighbours shows another colour. Marking both
    /// ends of every unequal pair among the four forward neighbours finds exactly those.
    fn find(cls: &[u32], pw: usize, ph: usize, bbox: [usize; 4]) -> EdgePixels {
        let mut mark = vec![false; pw * ph];
        if bbox[0] <= bbox[2] {
            let (xa, xb) = (bbox[0].saturating_sub(1), (bbox[2] + 1).min(pw - 1));
            let (ya, yb) = (bbox[1].saturating_sub(1), (bbox[3] + 1).min(ph - 1));
            for y in ya..=yb {
                let row = y * pw;
                let below = y + 1 < ph;
                for x in xa..=xb {
                    let i = row + x;
                    let c = cls[i];
                    if x + 1 < pw && cls[i + 1] != c {
                        mark[i] = true;
                        mark[i + 1] = true;
                    }
                    if below {
                        let j = i + pw;
                        if cls[j] != c {
                            mark[i] = true;
                            mark[j] = true;
                        }
                        if x + 1 < pw && cls[j + 1] != c {
                            mark[i] = true;
                            mark[j + 1] = true;
                        }
                        if x > 0 && cls[j - 1] != c {
                            mark[i] = true;
                            mark[j - 1] = true;
                        }
                    }
                }
            }
        }
        let mut rows = Vec::with_capacity(ph + 1);
        let mut xs = Vec::new();
        for y in 0..ph {
            rows.push(xs.len() as u32);
            let row = &mark[y * pw..(y + 1) * pw];
            xs.extend(
                row.iter()
                    .enumerate()
                    .filter(|(_, &m)| m)
                    .map(|(x, _)| x as u32),
            );
        }
        rows.push(xs.len() as u32);
        EdgePixels { rows, xs }
    }

    /// The edge pixels of row `y` with columns in `xa..=xb`: (slot, column).
    #[inline]
    fn in_row(&self, y: usize, xa: usize, xb: usize) -> impl Iterator<Item = (usize, usize)> + '_ {
        let (r0, r1) = (self.rows[y] as usize, self.rows[y + 1] as usize);
        let row = &self.xs[r0..r1];
        let k = row.partition_point(|&x| (x as usize) < xa);
        row[k..]
            .iter()
            .take_while(move |&&x| (x as usize) <= xb)
            .enumerate()
            .map(move |(j, &x)| (r0 + k + j, x as usize))
    }
}

/// Calls `hit(slot, sub-sample, column, row)` (sample coordinates) for every sample of
/// an edge pixel inside the triangle of `setup` on a grid of `n × n` samples per pixel.
#[inline]
fn scan_edges(
    setup: &Setup,
    n: usize,
    edges: &EdgePixels,
    mut hit: impl FnMut(usize, usize, usize, i64),
) {
    let (py0, py1) = (setup.y0 as usize / n, setup.y1 as usize / n);
    let mut spans = [(0usize, 0usize); 16];
    for py in py0..=py1 {
        if edges.rows[py] == edges.rows[py + 1] {
            continue;
        }
        // The spans of the pixel row's n sample rows, and their union.
        let (mut lo, mut hi) = (usize::MAX, 0);
        let mut any = false;
        for (sub, span) in spans[..n].iter_mut().enumerate() {
            let y = (py * n + sub) as i64;
            *span = match (y >= setup.y0 && y <= setup.y1)
                .then(|| setup.span(y))
                .flatten()
            {
                Some((a, b)) => {
                    lo = lo.min(a);
                    hi = hi.max(b);
                    any = true;
                    (a, b + 1)
                }
                None => (1, 0),
            };
        }
        if !any {
            continue;
        }
        for (slot, px) in edges.in_row(py, lo / n, hi / n) {
            let (c0, c1) = (px * n, px * n + n);
            for (sub, &(a, b)) in spans[..n].iter().enumerate() {
                let y = (py * n + sub) as i64;
                for x in a.max(c0)..b.min(c1) {
                    hit(slot, sub * n + (x - c0), x, y);
                }
            }
        }
    }
}

/// What every z-buffer pass shares: the sample grids, the depth test, the colour
/// classes and the decals.
struct Passes {
    n: usize,
    pw: usize,
    ph: usize,
    ts1: ToSamples,
    tsn: ToSamples,
    test: DepthTest,
    /// Per colour class, its premultiplied colour in 8-bit units.
    fixed: Vec<[u32; 4]>,
    surface_class: Vec<u32>,
    decal_tris: Vec<DecalTris>,
}

/// Renders the scene into a pixmap `pw × ph`; `order` lists the model's instances back
/// to front (the order translucent parts are laid over what is behind them).
///
/// Adaptive supersampling: one sample per pixel first; the pixels where the colour
/// changes between neighbours (every edge, silhouette or crease between different tones)
/// then get `samples × samples` samples, and only those. Interiors cost one sample.
pub(crate) fn render_pixmap(
    scene: &Scene,
    options: &RenderOptions,
    order: &[usize],
    pw: u32,
    ph: u32,
) -> Pixmap {
    let n = options.samples.clamp(1, 16) as usize;
    let (s, dx, dy) = scene.viewport.to_pixels(pw, ph);
    let to = |k: f64| ToSamples {
        s: s * k,
        dx: dx * k,
        dy: dy * k,
    };
    let ts1 = to(1.0);
    let test = DepthTest {
        eps: scene.eps,
        prio: scene
            .surfaces
            .iter()
            .map(|s| (s.prio, s.instance))
            .collect(),
    };

    // Colour classes: surfaces and decals of the same colour share one, so that edges
    // between same-coloured surfaces (the strips of a curved wall) need no supersampling.
    let mut fixed: Vec<[u32; 4]> = Vec::new();
    let mut class_of = |c: clipflip_geom::Rgba| -> u32 {
        let f = premultiplied(c).map(|v| (v * 255.0 + 0.5) as u32);
        match fixed.iter().position(|g| *g == f) {
            Some(k) => k as u32,
            None => {
                fixed.push(f);
                (fixed.len() - 1) as u32
            }
        }
    };
    let surface_class: Vec<u32> = scene.surfaces.iter().map(|s| class_of(s.color)).collect();
    // Decals as triangles in image coordinates: (host surface, class, triangles).
    let mut decal_tris: Vec<DecalTris> = Vec::new();
    for d in &scene.decals {
        let k = class_of(d.color);
        let Some(tris) = crate::scene::triangulate(&d.contours) else {
            continue;
        };
        decal_tris.push((d.host, k, tris));
    }
    let passes = Passes {
        n,
        pw: pw as usize,
        ph: ph as usize,
        ts1,
        tsn: to(n as f64),
        test,
        fixed,
        surface_class,
        decal_tris,
    };
    let instance = |surf: usize| scene.surfaces[surf].instance;
    // The opaque parts, each sample its nearest surface. Translucent parts hide nothing
    // of other parts (see `Scene::opaque`): left out here, each is then rendered with the
    // opaque parts as colourless occluders (its own faces hide the rest of its own slab)
    // and laid over what is behind it, back to front, as the vector raster does.
    let mut pixmap = Pixmap::new(pw, ph).expect("a non-empty raster");
    passes.shade(
        scene,
        &scene.opaque,
        |surf| scene.opaque[instance(surf)],
        pixmap.data_mut(),
    );
    for &t in order.iter().filter(|&&i| !scene.opaque[i]) {
        let drawn: Vec<bool> = (0..scene.opaque.len())
            .map(|i| i == t || scene.opaque[i])
            .collect();
        lay_over(&mut pixmap, |layer| {
            passes.shade(scene, &drawn, |surf| instance(surf) == t, layer)
        });
    }

    // The clipart's style strokes over every fill (input view).
    let transform = Transform::identity();
    for (color, shapes) in &scene.strokes {
        let mut pb = PathBuilder::new();
        for c in shapes.iter().flatten().filter(|c| c.len() >= 3) {
            for (i, p) in c.iter().enumerate() {
                let q = ts1.apply(*p);
                if i == 0 {
                    pb.move_to(q[0] as f32, q[1] as f32);
                } else {
                    pb.line_to(q[0] as f32, q[1] as f32);
                }
            }
            pb.close();
        }
        if let Some(path) = pb.finish() {
            let mut paint = Paint {
                anti_alias: true,
                ..Paint::default()
            };
            paint.set_color_rgba8(color.r, color.g, color.b, color.a);
            pixmap.fill_path(&path, &paint, FillRule::Winding, transform, None);
        }
    }

    let any_outline = scene.outline.iter().any(Option::is_some);
    let any_highlight = scene.highlight.iter().any(|&h| h);
    if any_outline || any_highlight {
        let extent = scene
            .viewport
            .view_box
            .width()
            .max(scene.viewport.view_box.height());
        // One path per outline style, then the highlights.
        let mut styles: Vec<(StrokeStyle, PathBuilder)> = Vec::new();
        let mut high = PathBuilder::new();
        for (e, stretches) in scene.edges.iter().zip(visible_edges(scene)) {
            let pb = if scene.highlight[e.instance] {
                &mut high
            } else if let Some(o) = scene.outline[e.instance] {
                match styles.iter().position(|(s, _)| *s == o) {
                    Some(k) => &mut styles[k].1,
                    None => {
                        styles.push((o, PathBuilder::new()));
                        &mut styles.last_mut().expect("just pushed").1
                    }
                }
            } else {
                continue;
            };
            for [t0, t1] in stretches {
                let at = |t: f64| {
                    ts1.apply([
                        e.a[0] + t * (e.b[0] - e.a[0]),
                        e.a[1] + t * (e.b[1] - e.a[1]),
                    ])
                };
                let (p, q) = (at(t0), at(t1));
                pb.move_to(p[0] as f32, p[1] as f32);
                pb.line_to(q[0] as f32, q[1] as f32);
            }
        }
        for (o, pb) in styles {
            if let Some(path) = pb.finish() {
                stroke(&mut pixmap, &path, o.color, o.width * s, transform);
            }
        }
        if let Some(path) = high.finish() {
            let widest = scene.widest_outline();
            let w = highlight_width(widest, extent);
            stroke(&mut pixmap, &path, HIGHLIGHT, w * s, transform);
        }
    }
    pixmap
}

impl Passes {
    /// One z-buffer pass into `data` (premultiplied RGBA8, zeroed): the triangles of the
    /// instances marked in `drawn` take part in the depth test, and the samples whose
    /// nearest surface is `coloured` take its colour (with its decals); the others stay
    /// empty.
    fn shade(
        &self,
        scene: &Scene,
        drawn: &[bool],
        coloured: impl Fn(usize) -> bool,
        data: &mut [u8],
    ) {
        let (n, pwu, phu, test) = (self.n, self.pw, self.ph, &self.test);
        let surface_class: Vec<u32> = self
            .surface_class
            .iter()
            .enumerate()
            .map(|(surf, &k)| if coloured(surf) { k } else { EMPTY })
            .collect();
        let tris = || {
            scene
                .tris
                .iter()
                .filter(|t| drawn[scene.surfaces[t.surface as usize].instance])
        };
        let decal_tris = || {
            self.decal_tris
                .iter()
                .filter(|(host, _, _)| surface_class[*host as usize] != EMPTY)
        };
        let tri_at = |ts: ToSamples, p: &[[f64; 3]; 3]| -> SampleTri {
            p.map(|q| {
                let xy = ts.apply([q[0], q[1]]);
                [xy[0], xy[1], q[2]]
            })
        };
        let decal_at = |ts: ToSamples, p: &[[f64; 2]; 3]| -> SampleTri {
            p.map(|q| {
                let xy = ts.apply(q);
                [xy[0], xy[1], 0.0]
            })
        };

        // Pass 1: pixel centres. Nearest surface per pixel, then decals, as colour classes.
        let len = pwu * phu;
        let mut depth = vec![f32::NEG_INFINITY; len];
        let mut id = vec![EMPTY; len];
        let mut bbox = [usize::MAX, usize::MAX, 0, 0];
        for t in tris() {
            let Some(st) = Setup::new(&tri_at(self.ts1, &t.p), pwu, phu) else {
                continue;
            };
            let surf = t.surface;
            bbox = [
                bbox[0].min(st.x0 as usize),
                bbox[1].min(st.y0 as usize),
                bbox[2].max(st.x1 as usize),
                bbox[3].max(st.y1 as usize),
            ];
            for y in st.y0..=st.y1 {
                let Some((xa, xb)) = st.span(y) else { continue };
                let row = y as usize * pwu;
                let (dxz, mut d) = (st.dz[0], st.depth(xa, y));
                for i in row + xa..=row + xb {
                    if test.wins(d, depth[i], id[i], surf) {
                        depth[i] = d as f32;
                        id[i] = surf;
                    }
                    d += dxz;
                }
            }
        }
        let mut cls = classes(&id, &surface_class);
        for (host, k, ts) in decal_tris() {
            for p in ts {
                let Some(st) = Setup::new(&decal_at(self.ts1, p), pwu, phu) else {
                    continue;
                };
                for y in st.y0..=st.y1 {
                    let Some((xa, xb)) = st.span(y) else { continue };
                    let row = y as usize * pwu;
                    for i in row + xa..=row + xb {
                        if id[i] != EMPTY && scene.host_of[id[i] as usize] == *host {
                            cls[i] = *k;
                        }
                    }
                }
            }
        }

        // Pass 2: n × n samples in the edge pixels only.
        let edges = if n > 1 {
            EdgePixels::find(&cls, pwu, phu, bbox)
        } else {
            EdgePixels {
                rows: vec![0; phu + 1],
                xs: Vec::new(),
            }
        };
        let nn = n * n;
        let slots = edges.xs.len();
        let mut sdepth = vec![f32::NEG_INFINITY; slots * nn];
        let mut sid = vec![EMPTY; slots * nn];
        let (ws, hs) = (pwu * n, phu * n);
        if slots > 0 {
            for t in tris() {
                let Some(st) = Setup::new(&tri_at(self.tsn, &t.p), ws, hs) else {
                    continue;
                };
                let surf = t.surface;
                scan_edges(&st, n, &edges, |slot, sub, x, y| {
                    let i = slot * nn + sub;
                    let d = st.depth(x, y);
                    if test.wins(d, sdepth[i], sid[i], surf) {
                        sdepth[i] = d as f32;
                        sid[i] = surf;
                    }
                });
            }
            let mut scls = classes(&sid, &surface_class);
            for (host, k, ts) in decal_tris() {
                for p in ts {
                    let Some(st) = Setup::new(&decal_at(self.tsn, p), ws, hs) else {
                        continue;
                    };
                    scan_edges(&st, n, &edges, |slot, sub, _, _| {
                        let i = slot * nn + sub;
                        if sid[i] != EMPTY && scene.host_of[sid[i] as usize] == *host {
                            scls[i] = *k;
                        }
                    });
                }
            }
            sid = scls;
        }

        // Premultiplied colours in 8-bit fixed point, summed over a pixel's samples in u32.
        for (i, &k) in cls.iter().enumerate() {
            if k != EMPTY {
                let c = &self.fixed[k as usize];
                for j in 0..4 {
                    data[4 * i + j] = c[j].min(255) as u8;
                }
            }
        }
        let nn32 = nn as u32;
        for y in 0..phu {
            for slot in edges.rows[y] as usize..edges.rows[y + 1] as usize {
                let i = y * pwu + edges.xs[slot] as usize;
                let mut acc = [0u32; 4];
                for &k in &sid[slot * nn..(slot + 1) * nn] {
                    if k != EMPTY {
                        let c = &self.fixed[k as usize];
                        for j in 0..4 {
                            acc[j] += c[j];
                        }
                    }
                }
                for j in 0..4 {
                    data[4 * i + j] = ((acc[j] + nn32 / 2) / nn32).min(255) as u8;
                }
            }
        }
    }
}

fn stroke(
    pixmap: &mut Pixmap,
    path: &tiny_skia::Path,
    color: clipflip_geom::Rgba,
    width: f64,
    ts: Transform,
) {
    let mut paint = Paint::default();
    paint.set_color_rgba8(color.r, color.g, color.b, color.a);
    paint.anti_alias = true;
    let stroke = Stroke {
        width: width as f32,
        line_cap: LineCap::Round,
        line_join: LineJoin::Round,
        ..Stroke::default()
    };
    pixmap.stroke_path(path, &paint, &stroke, ts, None);
}

/// The pixel size of a raster of `size` pixels on the longer side for this viewport.
pub(crate) fn raster_size(viewport: &Viewport, size: u32) -> (u32, u32) {
    viewport.pixel_size(size)
}

/// The colour class of every sample's surface (`EMPTY` stays empty): what edge detection
/// and the final colours compare.
fn classes(ids: &[u32], surface_class: &[u32]) -> Vec<u32> {
    ids.iter()
        .map(|&k| {
            if k == EMPTY {
                EMPTY
            } else {
                surface_class[k as usize]
            }
        })
        .collect()
}
