//! The raster scaffold: a supersampled z-buffer.
//!
//! Every front-facing triangle is scan-converted into a grid of `samples × samples` depth
//! samples per pixel (a sample takes the nearest surface; ties within the scene's depth
//! tolerance go to the later-painted part, as in the vector output); the samples are
//! averaged into pixels, shading parts are laid onto the samples of their host caps, and
//! outlines are stroked (tiny-skia, anti-aliased) along the stretches of every silhouette
//! and crease edge that the depth buffer shows, independently of the vector renderer's
//! exact visibility.

use tiny_skia::{LineCap, LineJoin, Paint, PathBuilder, Pixmap, Stroke, Transform};

use crate::scene::{Scene, Viewport};
use crate::style::{RenderOptions, Style, HIGHLIGHT};
use crate::svg::highlight_width;

const EMPTY: u32 = u32::MAX;

struct Buffer {
    w: usize,
    h: usize,
    depth: Vec<f32>,
    id: Vec<u32>,
}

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

/// Scan-converts a triangle (sample coordinates, with depth) and calls `hit(index, depth)`
/// for every sample centre inside it (edges inclusive).
fn scan(p: [[f64; 3]; 3], w: usize, h: usize, mut hit: impl FnMut(usize, f64)) {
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
        // w(x, y) = ((q − p) × (s − p)) / area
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
        let xa = ((lo - 0.5).ceil() as i64).max(x0);
        let xb = ((hi - 0.5).floor() as i64).min(x1);
        let row = y as usize * w;
        for x in xa..=xb {
            let sx = x as f64 + 0.5;
            hit(row + x as usize, dz[0] * sx + dz[1] * sy + dz[2]);
        }
    }
}

/// Renders the scene into a pixmap `pw × ph`.
pub(crate) fn render_pixmap(
    style: &Style,
    scene: &Scene,
    options: &RenderOptions,
    pw: u32,
    ph: u32,
) -> Pixmap {
    let n = options.samples.clamp(1, 16) as usize;
    let (s, dx, dy) = scene.viewport.to_pixels(pw, ph);
    let ts = ToSamples {
        s: s * n as f64,
        dx: dx * n as f64,
        dy: dy * n as f64,
    };
    let (w, h) = (pw as usize * n, ph as usize * n);
    let mut buf = Buffer {
        w,
        h,
        depth: vec![f32::NEG_INFINITY; w * h],
        id: vec![EMPTY; w * h],
    };
    let eps = scene.eps;
    let prio: Vec<(usize, usize)> = scene
        .surfaces
        .iter()
        .map(|s| (s.prio, s.instance))
        .collect();
    for t in &scene.tris {
        let p = t.p.map(|q| {
            let xy = ts.apply([q[0], q[1]]);
            [xy[0], xy[1], q[2]]
        });
        let surf = t.surface;
        let my = prio[surf as usize];
        let Buffer { depth, id, .. } = &mut buf;
        scan(p, w, h, |i, d| {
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

    // Colours: surfaces, then decals.
    let mut colors: Vec<[f32; 4]> = scene.surfaces.iter().map(|s| premul(s.color)).collect();
    // Decals repaint samples of their host cap; without decals the ids are the paint.
    let mut decal_paint: Option<Vec<u32>> = None;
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
                let q = ts.apply(*p);
                flat.extend(q);
            }
        }
        let Ok(idx) = earcutr::earcut(&flat, &holes, 2) else {
            continue;
        };
        for t in idx.chunks_exact(3) {
            let p = [t[0], t[1], t[2]].map(|i| [flat[2 * i], flat[2 * i + 1], 0.0]);
            let id = &buf.id;
            let paint = decal_paint.get_or_insert_with(|| id.clone());
            scan(p, w, h, |i, _| {
                if id[i] == d.host {
                    paint[i] = k;
                }
            });
        }
    }

    let paint: &[u32] = decal_paint.as_deref().unwrap_or(&buf.id);
    // Premultiplied colours in 8-bit fixed point, summed over a pixel's samples in u32.
    let fixed: Vec<[u32; 4]> = colors
        .iter()
        .map(|c| c.map(|v| (v * 255.0 + 0.5) as u32))
        .collect();
    let mut pixmap = Pixmap::new(pw, ph).expect("a non-empty raster");
    let data = pixmap.data_mut();
    let nn = (n * n) as u32;
    for py in 0..ph as usize {
        for px in 0..pw as usize {
            let mut acc = [0u32; 4];
            let mut any = false;
            for sy in 0..n {
                let row = (py * n + sy) * w + px * n;
                for &k in &paint[row..row + n] {
                    if k != EMPTY {
                        any = true;
                        let c = &fixed[k as usize];
                        acc[0] += c[0];
                        acc[1] += c[1];
                        acc[2] += c[2];
                        acc[3] += c[3];
                    }
                }
            }
            if any {
                let o = (py * pw as usize + px) * 4;
                for j in 0..4 {
                    data[o + j] = ((acc[j] + nn / 2) / nn).min(255) as u8;
                }
            }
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
        for e in &scene.edges {
            let pb = if scene.highlight[e.instance] {
                &mut high
            } else {
                &mut normal
            };
            edge_runs(&buf, ts, e, eps, s / ts.s, pb);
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

/// Appends the stretches of `e` that the depth buffer shows, in pixel coordinates.
fn edge_runs(
    buf: &Buffer,
    ts: ToSamples,
    e: &crate::scene::Edge,
    eps: f64,
    sample_to_px: f64,
    pb: &mut PathBuilder,
) {
    let a = ts.apply([e.a[0], e.a[1]]);
    let b = ts.apply([e.b[0], e.b[1]]);
    let len = (b[0] - a[0]).hypot(b[1] - a[1]);
    let steps = ((len * 2.0).ceil() as usize).max(1);
    let visible_at = |t: f64| -> bool {
        let x = a[0] + t * (b[0] - a[0]);
        let y = a[1] + t * (b[1] - a[1]);
        let d = e.a[2] + t * (e.b[2] - e.a[2]);
        let (ix, iy) = ((x - 0.5).floor() as i64, (y - 0.5).floor() as i64);
        for (qx, qy) in [(ix, iy), (ix + 1, iy), (ix, iy + 1), (ix + 1, iy + 1)] {
            if qx < 0 || qy < 0 || qx >= buf.w as i64 || qy >= buf.h as i64 {
                return true;
            }
            let i = qy as usize * buf.w + qx as usize;
            let id = buf.id[i];
            if id == EMPTY || e.adj.contains(&id) || f64::from(buf.depth[i]) <= d + 1e3 * eps {
                return true;
            }
        }
        false
    };
    let px = |t: f64| {
        [
            ((a[0] + t * (b[0] - a[0])) * sample_to_px) as f32,
            ((a[1] + t * (b[1] - a[1])) * sample_to_px) as f32,
        ]
    };
    let mut run_start: Option<f64> = None;
    for k in 0..=steps {
        let t = k as f64 / steps as f64;
        let vis = visible_at(t);
        match (vis, run_start) {
            (true, None) => run_start = Some(t),
            (false, Some(t0)) => {
                let t1 = (k as f64 - 0.5) / steps as f64;
                let (p, q) = (px(t0), px(t1.max(t0)));
                pb.move_to(p[0], p[1]);
                pb.line_to(q[0], q[1]);
                run_start = None;
            }
            _ => {}
        }
    }
    if let Some(t0) = run_start {
        let (p, q) = (px(t0), px(1.0));
        pb.move_to(p[0], p[1]);
        pb.line_to(q[0], q[1]);
    }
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
