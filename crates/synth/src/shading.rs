//! Drawn shading: the paths real clipart lays on a part that are not parts themselves —
//! shadow bands along an edge, highlight blobs, glints, reflections on glass, the darker
//! and lighter faces of a three-quarter view, a shadow on the ground. Their truth role is
//! `shading`; the model learns to tell them from details (a window is geometry, the glare
//! on it is not).

use clipflip_geom::{Rgba, Rng};

use crate::camera::Camera;
use crate::draw::{part_solid, Element, Style};
use crate::object::Object;
use crate::palette::{mix, Mat};
use crate::plane::{convex_hull, Shape2, P2};
use crate::solid::{dot, Profile, Projected, Solid, W3};
use crate::truth::ElementRole;

/// Normals within this angle of the face turned most towards the viewer count as that
/// face (the lit side of a cylinder is one band, not one tone per facet).
const MAIN_FACE_COS: f64 = 0.64;

fn element(shape: Shape2, fill: Rgba, what: &str) -> Element {
    let area = shape.area();
    Element {
        outline: Projected::Shape(shape.clone()),
        shape,
        area,
        fill,
        role: ElementRole::Shading,
        what: what.to_string(),
        instances: Vec::new(),
        round: false,
        parts: Vec::new(),
        mat: None,
        visible: None,
    }
}

/// The shadow under the object: a flat ellipse at the foot of the drawing.
pub(crate) fn ground(geometry: &[Element], canvas: f64, rng: &mut Rng) -> Option<Element> {
    let mut b = [f64::INFINITY, f64::INFINITY, -f64::INFINITY, -f64::INFINITY];
    for e in geometry {
        let s = e.shape.bbox();
        b = [
            b[0].min(s[0]),
            b[1].min(s[1]),
            b[2].max(s[2]),
            b[3].max(s[3]),
        ];
    }
    if !b[0].is_finite() {
        return None;
    }
    let w = b[2] - b[0];
    let rx = w * rng.range(0.4, 0.58);
    let ry = canvas * rng.range(0.025, 0.06);
    let cx = 0.5 * (b[0] + b[2]);
    let cy = (b[3] - 0.3 * ry).min(canvas - ry);
    let fill = if rng.unit() < 0.5 {
        Rgba::new(0, 0, 0, (255.0 * rng.range(0.1, 0.25)) as u8)
    } else {
        Rgba::rgb(0xCC, 0xD6, 0xDD).scaled(rng.range(0.9, 1.05))
    };
    let outline = Projected::Ellipse { cx, cy, rx, ry };
    let shape = outline.shape();
    let mut e = element(shape, fill, "ground");
    e.outline = outline;
    Some(e)
}

/// The shading laid on one drawn element.
pub(crate) fn shade(
    e: &Element,
    object: &Object,
    camera: &Camera,
    style: &Style,
    scale: f64,
    t: P2,
    rng: &mut Rng,
) -> Vec<Element> {
    let mut out = Vec::new();
    if e.role != ElementRole::Geometry {
        return out;
    }
    let canvas = style.canvas;
    let min_area = (0.012 * canvas).powi(2);
    if !camera.is_axis() && style.side_tones {
        if let Some(solid) = part_solid(object, e) {
            out.extend(side_tones(e, solid, camera, scale, t, rng));
        }
    }
    let big = e.area >= 0.008 * canvas * canvas;
    if !big || rng.unit() >= style.shading {
        return out;
    }
    let b = e.shape.bbox();
    let (w, h) = (b[2] - b[0], b[3] - b[1]);
    let glass = e.mat == Some(Mat::Glass);
    let roll = rng.unit();
    let made: Option<Element> = if glass && roll < 0.7 {
        // One or two diagonal bands of glare across the glass.
        let mut bands = Shape2::default();
        let n = 1 + rng.below(2);
        let mut a = rng.range(0.05, 0.4);
        for _ in 0..n {
            let bw = rng.range(0.08, 0.22);
            let sk = rng.range(0.15, 0.5) * h / w.max(1e-9);
            let x = |f: f64| b[0] + f * w;
            let band = Shape2::polygon(vec![
                [x(a), b[3] + 1.0],
                [x(a + bw), b[3] + 1.0],
                [x(a + bw + sk), b[1] - 1.0],
                [x(a + sk), b[1] - 1.0],
            ]);
            bands = bands.union(&band);
            a += bw + rng.range(0.05, 0.2);
        }
        let fill = if rng.unit() < 0.5 {
            Rgba::new(255, 255, 255, (255.0 * rng.range(0.45, 0.8)) as u8)
        } else {
            mix(e.fill, Rgba::WHITE, rng.range(0.35, 0.6))
        };
        Some(element(bands.intersect(&e.shape), fill, "reflection"))
    } else if roll < 0.45 {
        // A shadow band along the bottom or one side.
        let f = rng.range(0.15, 0.4);
        let side = rng.unit();
        let strip = if side < 0.6 {
            [b[0] - 1.0, b[3] - f * h, b[2] + 1.0, b[3] + 1.0]
        } else if side < 0.85 {
            [b[2] - f * w, b[1] - 1.0, b[2] + 1.0, b[3] + 1.0]
        } else {
            [b[0] - 1.0, b[1] - 1.0, b[0] + f * w, b[3] + 1.0]
        };
        let strip = Profile::rect(strip[0], strip[1], strip[2], strip[3]).shape();
        let fill = e.fill.scaled(rng.range(0.72, 0.88));
        Some(element(strip.intersect(&e.shape), fill, "shadow"))
    } else if roll < 0.8 {
        // A highlight blob towards the upper left.
        let cx = b[0] + rng.range(0.2, 0.45) * w;
        let cy = b[1] + rng.range(0.2, 0.45) * h;
        let blob = Profile::Ellipse {
            c: [cx, cy],
            rx: rng.range(0.1, 0.3) * w,
            ry: rng.range(0.08, 0.25) * h,
        }
        .shape();
        let fill = mix(e.fill, Rgba::WHITE, rng.range(0.25, 0.55));
        Some(element(blob.intersect(&e.shape), fill, "highlight"))
    } else {
        // A glint: a small white spot wholly inside.
        let r = rng.range(0.04, 0.1) * w.min(h);
        let c = [
            b[0] + rng.range(0.15, 0.4) * w,
            b[1] + rng.range(0.15, 0.4) * h,
        ];
        let outline = Projected::Ellipse {
            cx: c[0],
            cy: c[1],
            rx: r,
            ry: r,
        };
        let spot = outline.shape();
        if spot.intersect(&e.shape).area() >= 0.97 * spot.area() {
            let mut g = element(spot, Rgba::WHITE, "glint");
            g.outline = outline;
            Some(g)
        } else {
            None
        }
    };
    if let Some(m) = made {
        if m.area >= min_area && m.area <= 0.9 * e.area && !m.shape.is_empty() {
            out.push(m);
        }
    }
    out
}

/// The faces of a convex prism turned away from the one most facing the viewer: the
/// sides in a darker tone, the faces looking up in a lighter one.
fn side_tones(
    e: &Element,
    solid: &Solid,
    camera: &Camera,
    scale: f64,
    t: P2,
    rng: &mut Rng,
) -> Vec<Element> {
    let Solid::Prism { .. } = solid else {
        return Vec::new();
    };
    let pieces = solid.pieces();
    if pieces.len() != 1 {
        return Vec::new();
    }
    let piece = &pieces[0];
    let n = piece.len() / 2;
    let centroid = {
        let mut c = [0.0; 3];
        for p in piece {
            for k in 0..3 {
                c[k] += p[k] / piece.len() as f64;
            }
        }
        c
    };
    let mut faces: Vec<Vec<W3>> = vec![piece[..n].to_vec(), piece[n..].to_vec()];
    for i in 0..n {
        let j = (i + 1) % n;
        faces.push(vec![piece[i], piece[j], piece[n + j], piece[n + i]]);
    }
    let w = camera.w();
    let oriented: Vec<(Vec<W3>, W3)> = faces
        .into_iter()
        .filter_map(|f| {
            let nrm = newell(&f)?;
            let fc = mean(&f);
            let out = [
                fc[0] - centroid[0],
                fc[1] - centroid[1],
                fc[2] - centroid[2],
            ];
            let nrm = if dot(nrm, out) < 0.0 {
                [-nrm[0], -nrm[1], -nrm[2]]
            } else {
                nrm
            };
            Some((f, nrm))
        })
        .collect();
    let Some(main) = oriented
        .iter()
        .map(|(_, nrm)| *nrm)
        .max_by(|a, b| dot(*a, w).total_cmp(&dot(*b, w)))
    else {
        return Vec::new();
    };
    let mut side = Vec::new();
    let mut top = Vec::new();
    for (f, nrm) in &oriented {
        if dot(*nrm, w) < 0.08 || dot(*nrm, main) > MAIN_FACE_COS {
            continue;
        }
        let pts: Vec<P2> = f
            .iter()
            .map(|&p| {
                let i = camera.image(p);
                [scale * i[0] + t[0], scale * i[1] + t[1]]
            })
            .collect();
        let hull = convex_hull(&pts);
        if hull.len() < 3 {
            continue;
        }
        if nrm[1] > 0.6 {
            top.push(Shape2::polygon(hull));
        } else {
            side.push(Shape2::polygon(hull));
        }
    }
    let mut out = Vec::new();
    let dark = rng.range(0.72, 0.86);
    let light = rng.range(0.12, 0.3);
    for (faces, what) in [(side, "side"), (top, "top")] {
        if faces.is_empty() {
            continue;
        }
        let s = Shape2::union_all(&faces).intersect(&e.shape);
        let a = s.area();
        if a < 0.06 * e.area || a > 0.85 * e.area {
            continue;
        }
        let fill = if what == "side" {
            e.fill.scaled(dark)
        } else {
            mix(e.fill, Rgba::WHITE, light)
        };
        out.push(element(s, fill, what));
    }
    out
}

fn mean(f: &[W3]) -> W3 {
    let mut c = [0.0; 3];
    for p in f {
        for k in 0..3 {
            c[k] += p[k] / f.len() as f64;
        }
    }
    c
}

/// Unit normal of a planar polygon by Newell's method; `None` when degenerate.
fn newell(f: &[W3]) -> Option<W3> {
    let mut n = [0.0; 3];
    for i in 0..f.len() {
        let (a, b) = (f[i], f[(i + 1) % f.len()]);
        n[0] += (a[1] - b[1]) * (a[2] + b[2]);
        n[1] += (a[2] - b[2]) * (a[0] + b[0]);
        n[2] += (a[0] - b[0]) * (a[1] + b[1]);
    }
    let l = dot(n, n).sqrt();
    (l > 1e-12).then(|| [n[0] / l, n[1] / l, n[2] / l])
}
