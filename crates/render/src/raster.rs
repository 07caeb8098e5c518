//! The raster scaffold: an adaptively supersampled z-buffer.
//!
//! Every front-facing triangle is scan-converted into a depth buffer of one sample per
//! pixel (a sample takes the nearest surface; ties within the scene's depth tolerance go
//! to the later-painted part, as in the vector output). Pixels whose 8 neighbours do not
//! all show the same surface are edge pixels; they are scan-converted again with
//! `samples × samples` samples each, and only they, so interiors cost one sample while
//! every edge is anti-aliased as with full supersampling. Shading parts are laid onto the
//! samples of their host caps. Outlines are stroked (tiny-skia, anti-aliased) along the
//! visible stretches of every silhouette and crease edge, computed exactly as for the
//! vector output: a depth-buffer test at pixel resolution misjudges lines that run along
//! a face boundary, and lines are what a designer traces.

use tiny_skia::{LineCap, LineJoin, Paint, PathBuilder, Pixmap, Stroke, Transform};

use crate::scene::{Scene, Viewport};
use crate::style::{RenderOptions, Style, HIGHLIGHT};
use crate::svg::highlight_width;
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
/// A decal's triangles: (host surface, paint id, triangles).
type DecalTris<T> = (u32, u32, Vec<T>);

/// The sample grid of one pass: `n × n` samples per pixel over `pw × ph` pixels, either
/// dense (`slots` is `None`: sample index `y · pw·n + x`) or only in the pixels that have
/// a slot (index `slot · n² + sub-sample`).
#[derive(Clone, Copy)]
struct Grid<'a> {
    pw: usize,
    ph: usize,
    n: usize,
    slots: Option<&'a [u32]>,
}

/// Scan-converts a triangle (sample coordinates, with depth) and calls `hit(index, depth)`
/// for every sample centre of `grid` inside it (edges inclusive).
fn scan(p: [[f64; 3]; 3], grid: Grid, mut hit: impl FnMut(usize, f64)) {
    let (w, h, n) = (grid.pw * grid.n, grid.ph * grid.n, grid.n);
    let [a, b, c] = p;
    let area = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
    if area.abs() < 1e-12 {
        return;
    }
    let x0 = (a[0].min(b[0]).min(c[0]) - 0.5).ceil().max(0.0) as i64;
    let x1 = (a[0].max(b[0]).max(c[0]) - 0.5).floor().min(w as f64 - 1.0) as i64;
    let y0 = (a[1].min(b[1]).min(c[1]) - 0.5).ceil().max(0.0) as i64;
    let y1 = (a[1].max(b[1]).max(c[1]) - 0.5).floor().min(h as f64 - 1.0) as i64;
    if x0 > x1 || y0 > y1 {
        return;
    }
    let inv = 1.0 / area;
    // Barycentric weights as affine functions of (x, y).
    let edge = |p: [f64; 3], q: [f64; 3]| {
        let (ex, ey) = (q[0] - p[0], q[1] - p[1]);
        [-ey * inv, ex * inv, (ey * p[0] - ex * p[1]) * inv]
    };
    let (ea, eb, ec) = (edge(b, c), edge(c, a), edge(a, b));
    let dz = [
        ea[0] * a[2] + eb[0] * b[2] + ec[0] * c[2],
        ea[1] * a[2] + eb[1] * b[2] + ec[1] * c[2],
        ea[2] * a[2] + eb[2] * b[2] + ec[2] * c[2],
    ];
    const TOL: f64 = -1e-9;
    let (x0f, x1f) = (x0 as f64, x1 as f64);
    for y in y0..=y1 {
        let sy = y as f64 + 0.5;
        // The span of sample centres x + 0.5 where all three weights are ≥ TOL: each
        // weight is affine in x, so each bounds x from one side. Scanning only the span
        // keeps long thin triangles (walls seen at a grazing angle) from costing their
        // whole bounding box.
        let (mut lo, mut hi) = (x0f + 0.5, x1f + 0.5);
        for e in [&ea, &eb, &ec] {
            let c = e[1] * sy + e[2] - TOL;
            if e[0] > 0.0 {
                lo = lo.max(-c / e[0]);
            } else if e[0] < 0.0 {
                hi = hi.min(-c / e[0]);
            } else if c < 0.0 {
                lo = f64::INFINITY;
            }
        }
        if lo.is_nan() || hi.is_nan() || lo > hi {
            continue;
        }
        let xa = ((lo - 0.5).ceil() as i64).max(x0) as usize;
        let xb = ((hi - 0.5).floor() as i64).min(x1);
        if xb < xa as i64 {
            continue;
        }
        let xb = xb as usize;
        let depth_at = |x: usize| dz[0] * (x as f64 + 0.5) + dz[1] * sy + dz[2];
        match grid.slots {
            None => {
                let row = y as usize * w;
                for x in xa..=xb {
                    hit(row + x, depth_at(x));
                }
            }
            Some(slots) => {
                let (py, sub_y) = (y as usize / n, y as usize % n);
                for px in xa / n..=xb / n {
                    let slot = slots[py * grid.pw + px];
                    if slot == EMPTY {
                        continue;
                    }
                    let base = slot as usize * n * n + sub_y * n;
                    for x in xa.max(px * n)..=xb.min(px * n + n - 1) {
                        hit(base + x - px * n, depth_at(x));
                    }
                }
            }
        }
    }
}

/// One z-buffer pass: the nearest surface at every sample of `grid`, then the decals.
/// Returns (depth, surface id, paint id) per sample.
fn pass(
    scene: &Scene,
    tris: &[SampleTri],
    decals: &[DecalTris<SampleTri>],
    grid: Grid,
    len: usize,
) -> (Vec<f32>, Vec<u32>, Vec<u32>) {
    let eps = scene.eps;
    let prio: Vec<(usize, usize)> = scene
        .surfaces
        .iter()
        .map(|s| (s.prio, s.instance))
        .collect();
    let mut depth = vec![f32::NEG_INFINITY; len];
    let mut id = vec![EMPTY; len];
    for (t, p) in scene.tris.iter().zip(tris) {
        let surf = t.surface;
        let my = prio[surf as usize];
        scan(*p, grid, |i, d| {
            let zb = f64::from(depth[i]);
            let old = id[i];
            let wins = d > zb + eps
                || (d >= zb - eps
                    && old != EMPTY
                    && prio[old as usize].1 != my.1
                    && my > prio[old as usize]);
            if wins {
                depth[i] = d as f32;
                id[i] = surf;
            }
        });
    }
    let mut paint = id.clone();
    for (host, k, ts) in decals {
        for p in ts {
            scan(*p, grid, |i, _| {
                if id[i] == *host {
                    paint[i] = *k;
                }
            });
        }
    }
    (depth, id, paint)
}

/// Renders the scene into a pixmap `pw × ph`.
///
/// Adaptive supersampling: one sample per pixel first; the pixels where the surface
/// changes between neighbours (every edge, silhouette or crease) then get
/// `samples × samples` samples, and only those. Interiors cost one sample.
pub(crate) fn render_pixmap(
    style: &Style,
    scene: &Scene,
    options: &RenderOptions,
    pw: u32,
    ph: u32,
) -> Pixmap {
    let n = options.samples.clamp(1, 16) as usize;
    let (s, dx, dy) = scene.viewport.to_pixels(pw, ph);
    let (pwu, phu) = (pw as usize, ph as usize);
    let to = |k: f64| ToSamples {
        s: s * k,
        dx: dx * k,
        dy: dy * k,
    };
    let tri_at = |ts: ToSamples| -> Vec<SampleTri> {
        scene
            .tris
            .iter()
            .map(|t| {
                t.p.map(|q| {
                    let xy = ts.apply([q[0], q[1]]);
                    [xy[0], xy[1], q[2]]
                })
            })
            .collect()
    };
    let mut colors: Vec<[f32; 4]> = scene.surfaces.iter().map(|s| premul(s.color)).collect();
    let mut decal_tris: Vec<DecalTris<[[f64; 2]; 3]>> = Vec::new();
    for d in &scene.decals {
        let k = colors.len() as u32;
        colors.push(premul(d.color));
        let mut flat: Vec<f64> = Vec::new();
        let mut holes = Vec::new();
        for (i, c) in d.contours.iter().enumerate() {
            if i > 0 {
                holes.push(flat.len() / 2);
            }
            for p in c {
                flat.extend(p);
            }
        }
        let Ok(idx) = earcutr::earcut(&flat, &holes, 2) else {
            continue;
        };
        let tris = idx
            .chunks_exact(3)
            .map(|t| [t[0], t[1], t[2]].map(|i| [flat[2 * i], flat[2 * i + 1]]))
            .collect();
        decal_tris.push((d.host, k, tris));
    }
    let decals_at = |ts: ToSamples| -> Vec<DecalTris<SampleTri>> {
        decal_tris
            .iter()
            .map(|(h, k, tris)| {
                let t = tris
                    .iter()
                    .map(|t| {
                        t.map(|q| {
                            let xy = ts.apply(q);
                            [xy[0], xy[1], 0.0]
                        })
                    })
                    .collect();
                (*h, *k, t)
            })
            .collect()
    };

    // Pass 1: pixel centres.
    let ts1 = to(1.0);
    let dense = Grid {
        pw: pwu,
        ph: phu,
        n: 1,
        slots: None,
    };
    let (_, id1, paint1) = pass(scene, &tri_at(ts1), &decals_at(ts1), dense, pwu * phu);

    // Pixels on an edge: a neighbour (8-connected) shows another surface or paint.
    let mut slots = vec![EMPTY; pwu * phu];
    let mut edge_pixels: Vec<usize> = Vec::new();
    if n > 1 {
        for y in 0..phu {
            for x in 0..pwu {
                let i = y * pwu + x;
                let me = (id1[i], paint1[i]);
                let mut edge = false;
                'nb: for yy in y.saturating_sub(1)..=(y + 1).min(phu - 1) {
                    for xx in x.saturating_sub(1)..=(x + 1).min(pwu - 1) {
                        let j = yy * pwu + xx;
                        if (id1[j], paint1[j]) != me {
                            edge = true;
                            break 'nb;
                        }
                    }
                }
                if edge {
                    slots[i] = edge_pixels.len() as u32;
                    edge_pixels.push(i);
                }
            }
        }
    }
    // Pass 2: n × n samples in the edge pixels only.
    let tsn = to(n as f64);
    let sparse = Grid {
        pw: pwu,
        ph: phu,
        n,
        slots: Some(&slots),
    };
    let (_, _, paint_n) = if edge_pixels.is_empty() {
        (Vec::new(), Vec::new(), Vec::new())
    } else {
        pass(
            scene,
            &tri_at(tsn),
            &decals_at(tsn),
            sparse,
            edge_pixels.len() * n * n,
        )
    };

    // Premultiplied colours in 8-bit fixed point, summed over a pixel's samples in u32.
    let fixed: Vec<[u32; 4]> = colors
        .iter()
        .map(|c| c.map(|v| (v * 255.0 + 0.5) as u32))
        .collect();
    let mut pixmap = Pixmap::new(pw, ph).expect("a non-empty raster");
    let data = pixmap.data_mut();
    for (i, &k) in paint1.iter().enumerate() {
        if k != EMPTY && slots[i] == EMPTY {
            let c = &fixed[k as usize];
            for j in 0..4 {
                data[4 * i + j] = c[j].min(255) as u8;
            }
        }
    }
    let nn = (n * n) as u32;
    for (slot, &i) in edge_pixels.iter().enumerate() {
        let mut acc = [0u32; 4];
        for &k in &paint_n[slot * n * n..(slot + 1) * n * n] {
            if k != EMPTY {
                let c = &fixed[k as usize];
                for j in 0..4 {
                    acc[j] += c[j];
                }
            }
        }
        for j in 0..4 {
            data[4 * i + j] = ((acc[j] + nn / 2) / nn).min(255) as u8;
        }
    }

    let outline = style.outline.filter(|_| options.outlines);
    let any_highlight = scene.highlight.iter().any(|&h| h);
    if outline.is_some() || any_highlight {
        let extent = scene
            .viewport
            .view_box
            .width()
            .max(scene.viewport.view_box.height());
        let mut normal = PathBuilder::new();
        let mut high = PathBuilder::new();
        for (e, stretches) in scene.edges.iter().zip(visible_edges(scene)) {
            let pb = if scene.highlight[e.instance] {
                &mut high
            } else {
                &mut normal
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
        let transform = Transform::identity();
        if let (Some(o), Some(path)) = (outline, normal.finish()) {
            stroke(&mut pixmap, &path, o.color, o.width * s, transform);
        }
        if let Some(path) = high.finish() {
            let w = highlight_width(outline.map(|o| o.width), extent);
            stroke(&mut pixmap, &path, HIGHLIGHT, w * s, transform);
        }
    }
    pixmap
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

fn premul(c: clipflip_geom::Rgba) -> [f32; 4] {
    let a = f32::from(c.a) / 255.0;
    [
        f32::from(c.r) / 255.0 * a,
        f32::from(c.g) / 255.0 * a,
        f32::from(c.b) / 255.0 * a,
        a,
    ]
}

/// The pixel size of a raster of `size` pixels on the longer side for this viewport.
pub(crate) fn raster_size(viewport: &Viewport, size: u32) -> (u32, u32) {
    viewport.pixel_size(size)
}
