//! The raster scaffold from the vector one ([`crate::style::Raster::Vector`]): the
//! drawing's exact visible shapes filled with exact-area anti-aliasing, then its shading
//! parts and outline stretches drawn over them by tiny-skia, so the PNG shows the SVG's
//! geometry without writing and parsing it. The visible shapes tile the image without
//! overlap, so they are accumulated rather than composited over each other (see
//! [`crate::coverage`]): where two meet, their coverages sum to one and no seam shows,
//! which is what the SVG's underpaints approximate for renderers that composite every
//! path with source-over (and what the z-buffer's supersampling gives).

use tiny_skia::{FillRule, LineCap, LineJoin, Paint, Path, PathBuilder, Pixmap, Stroke, Transform};

use crate::coverage::{Accumulator, Alpha, Edges};
use crate::drawing::{Drawing, Group, LayerKind, Shapes};
use crate::scene::{lay_over, premultiplied, signed_area, Scene};

/// The PNG of `drawing`, `pw × ph`. A drawing of opaque tones only (no outlines, shading
/// parts or translucent parts: most Twemoji) is accumulated band by band straight into
/// the encoder, with straight alpha; the rest is filled as a pixmap and converted.
pub(crate) fn fill_png(
    drawing: &Drawing,
    scene: &Scene,
    pw: u32,
    ph: u32,
) -> Result<Vec<u8>, crate::Error> {
    let tones_only = drawing.lines.iter().all(|l| l.paths.is_empty())
        && drawing.strokes.is_empty()
        && drawing.groups.iter().all(|g| {
            scene.opaque[g.instance] && g.layers.iter().all(|l| l.kind != LayerKind::Shading)
        });
    if !tones_only {
        return crate::encode_rgba(pw, ph, &straight(fill_pixmap(drawing, scene, pw, ph)));
    }
    let mut edges = tone_edges(&drawing.groups, scene, pw, ph);
    crate::encode_rows(pw, ph, |rows| {
        Accumulator::new(pw, ph).fill_rows(&mut edges, Alpha::Straight, rows)
    })
}

/// The edges of the tone layers of `groups`, in pixels of a `pw × ph` raster.
fn tone_edges<'a>(
    groups: impl IntoIterator<Item = &'a Group>,
    scene: &Scene,
    pw: u32,
    ph: u32,
) -> Edges {
    let to_pixels = scene.viewport.to_pixels(pw, ph);
    let mut edges = Edges::default();
    for g in groups {
        add_tones(&mut edges, g, to_pixels);
    }
    edges
}

/// Accumulates the tone layers of `groups` into `out` (RGBA8 `pw × ph`, zero on entry).
fn fill_tones<'a>(
    groups: impl IntoIterator<Item = &'a Group>,
    scene: &Scene,
    pw: u32,
    ph: u32,
    out: &mut [u8],
    alpha: Alpha,
) {
    let mut edges = tone_edges(groups, scene, pw, ph);
    Accumulator::new(pw, ph).fill_image(&mut edges, out, alpha);
}

/// A premultiplied pixmap's bytes with straight alpha, converted in place.
pub(crate) fn straight(p: Pixmap) -> Vec<u8> {
    let mut data = p.take();
    for px in data.chunks_exact_mut(4) {
        let a = u16::from(px[3]);
        if a != 0 && a != 255 {
            for c in &mut px[..3] {
                *c = ((u16::from(*c) * 255 + a / 2) / a).min(255) as u8;
            }
        }
    }
    data
}

/// Adds the tone layers of a group, in pixels `(scale, dx, dy)`, to `edges`.
fn add_tones(edges: &mut Edges, g: &Group, (s, dx, dy): (f64, f64, f64)) {
    let mut ring = Vec::new();
    for layer in g.layers.iter() {
        if let LayerKind::Tone(_) = layer.kind {
            let c = premultiplied(layer.color);
            for shape in &layer.shapes {
                for (k, r) in shape.iter().enumerate() {
                    if r.len() < 3 {
                        continue;
                    }
                    ring.clear();
                    ring.extend(r.iter().map(|p| [p[0] * s + dx, p[1] * s + dy]));
                    // Outer rings positive, holes negative (pixels keep the image's
                    // orientation: the map is a positive scale and a shift).
                    if (signed_area(&ring) > 0.0) != (k == 0) {
                        ring.reverse();
                    }
                    edges.ring(&ring, c);
                }
            }
        }
    }
}

/// Fills `drawing` into a pixmap `pw × ph` framed by the scene's viewport.
pub(crate) fn fill_pixmap(drawing: &Drawing, scene: &Scene, pw: u32, ph: u32) -> Pixmap {
    let (s, dx, dy) = scene.viewport.to_pixels(pw, ph);
    // Into pixels in f64 first: tiny-skia is f32, and view boxes may sit far from 0.
    let px = |p: &[f64; 2]| ((p[0] * s + dx) as f32, (p[1] * s + dy) as f32);
    let mut pixmap = Pixmap::new(pw, ph).expect("a non-empty raster");
    let mut paint = Paint {
        anti_alias: true,
        ..Paint::default()
    };
    // The visible regions of all faces are disjoint and tile what is seen, so adding
    // their coverage-weighted colours is exact where they meet: no seam, and no
    // underpaint needed (the SVG needs one because SVG renderers composite every path
    // with source-over).
    let opaque = &scene.opaque;
    let opaque_groups = drawing.groups.iter().filter(|g| opaque[g.instance]);
    fill_tones(
        opaque_groups,
        scene,
        pw,
        ph,
        pixmap.data_mut(),
        Alpha::Premultiplied,
    );
    // Translucent parts hide nothing of other parts (see `Scene::opaque`): each is
    // filled on its own, its tones seam-free, and laid over what is behind it, back to
    // front.
    for g in drawing.groups.iter().filter(|g| !opaque[g.instance]) {
        lay_over(&mut pixmap, |layer| {
            fill_tones([g], scene, pw, ph, layer, Alpha::Premultiplied)
        });
    }
    let mut fill = |pixmap: &mut Pixmap, color: clipflip_geom::Rgba, shapes: &Shapes| {
        if let Some(path) = shapes_path(shapes, &px) {
            paint.set_color_rgba8(color.r, color.g, color.b, color.a);
            pixmap.fill_path(
                &path,
                &paint,
                FillRule::Winding,
                Transform::identity(),
                None,
            );
        }
    };
    // Shading parts lie over their cap.
    for g in &drawing.groups {
        for layer in g.layers.iter().filter(|l| l.kind == LayerKind::Shading) {
            fill(&mut pixmap, layer.color, &layer.shapes);
        }
    }
    // The clipart's style strokes over every fill (input view).
    for (color, shapes) in &drawing.strokes {
        fill(&mut pixmap, *color, shapes);
    }
    for lines in &drawing.lines {
        let mut paint = Paint {
            anti_alias: true,
            ..Paint::default()
        };
        let c = lines.color;
        paint.set_color_rgba8(c.r, c.g, c.b, c.a);
        let stroke = Stroke {
            width: (lines.width * s) as f32,
            line_cap: LineCap::Round,
            line_join: LineJoin::Round,
            ..Stroke::default()
        };
        for (_, polylines) in &lines.paths {
            let mut pb = PathBuilder::new();
            for line in polylines {
                for (i, p) in line.iter().enumerate() {
                    let (x, y) = px(p);
                    if i == 0 {
                        pb.move_to(x, y);
                    } else {
                        pb.line_to(x, y);
                    }
                }
            }
            if let Some(path) = pb.finish() {
                pixmap.stroke_path(&path, &paint, &stroke, Transform::identity(), None);
            }
        }
    }
    pixmap
}

/// One path of shapes, outer rings one way and holes the other (as the SVG writes them),
/// for the non-zero rule.
fn shapes_path(shapes: &Shapes, px: &impl Fn(&[f64; 2]) -> (f32, f32)) -> Option<Path> {
    let mut pb = PathBuilder::new();
    for shape in shapes {
        for (k, c) in shape.iter().enumerate() {
            if c.len() < 3 {
                continue;
            }
            let forward = (signed_area(c) > 0.0) == (k == 0);
            let mut put = |i: usize, p: &[f64; 2]| {
                let (x, y) = px(p);
                if i == 0 {
                    pb.move_to(x, y);
                } else {
                    pb.line_to(x, y);
                }
            };
            if forward {
                c.iter().enumerate().for_each(|(i, p)| put(i, p));
            } else {
                c.iter().rev().enumerate().for_each(|(i, p)| put(i, p));
            }
            pb.close();
        }
    }
    pb.finish()
}
