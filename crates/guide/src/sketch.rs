//! The clipart as the line drawing a sketch-based modelling network takes (Lun et al.
//! 2017 take 256×256 black-on-white contour sketches): the outline of every geometry
//! part's region (outer ring and holes) and every outline stroke of the clipart, in
//! black on white, with shading and ignored parts and all colour removed, centred and
//! scaled to fill the square image less a margin.

use clipflip_clipart::Clipart;
use clipflip_geom::{Point, Rect};
use clipflip_structure::{Role, Structure};
use tiny_skia::{LineCap, LineJoin, Paint, PathBuilder, Pixmap, Stroke, Transform};

use crate::Error;

/// How the sketch is drawn.
#[derive(Clone, Debug, PartialEq)]
pub struct SketchOptions {
    /// Side of the square image in pixels. Default 256.
    pub size: u32,
    /// Empty margin on each side, as a fraction of the side. Default 0.05.
    pub margin: f64,
    /// Line width in pixels at 256 px; scaled with `size`. Default 1.5.
    pub line_width: f64,
}

impl Default for SketchOptions {
    fn default() -> Self {
        SketchOptions {
            size: 256,
            margin: 0.05,
            line_width: 1.5,
        }
    }
}

/// The polylines of the sketch, in SVG user space: `(points, closed)`.
pub fn sketch_lines(clipart: &Clipart, structure: &Structure) -> Vec<(Vec<Point>, bool)> {
    let mut lines = Vec::new();
    for (i, part) in clipart.parts.iter().enumerate() {
        let geometry = structure
            .parts
            .get(i)
            .is_none_or(|p| p.role == Role::Geometry);
        if geometry {
            for ring in part.region.rings() {
                lines.push((ring.points().to_vec(), true));
            }
        }
    }
    for o in &clipart.outlines {
        if o.points.len() >= 2 {
            lines.push((o.points.clone(), o.closed));
        }
    }
    lines
}

/// Renders the sketch as an RGBA PNG (black lines on opaque white).
pub fn render_sketch(
    clipart: &Clipart,
    structure: &Structure,
    opts: &SketchOptions,
) -> Result<Vec<u8>, Error> {
    if !(1..=8192).contains(&opts.size) {
        return Err(Error::InvalidOption {
            name: "size",
            reason: format!("must be in 1..=8192 pixels, got {}", opts.size),
        });
    }
    if !(0.0..0.5).contains(&opts.margin) {
        return Err(Error::InvalidOption {
            name: "margin",
            reason: format!("must be in [0, 0.5), got {}", opts.margin),
        });
    }
    if !(opts.line_width.is_finite() && opts.line_width > 0.0) {
        return Err(Error::InvalidOption {
            name: "line_width",
            reason: format!("must be > 0, got {}", opts.line_width),
        });
    }
    let lines = sketch_lines(clipart, structure);
    if lines.is_empty() {
        return Err(Error::NoSilhouette);
    }
    let bbox = lines
        .iter()
        .flat_map(|(pts, _)| pts.iter().copied())
        .fold(None::<Rect>, |r, p| {
            Some(r.map_or(Rect::from_points(p, p), |r| r.union_pt(p)))
        })
        .unwrap_or(Rect::ZERO);
    let size = opts.size as f64;
    let avail = size * (1.0 - 2.0 * opts.margin);
    let long = bbox.width().max(bbox.height());
    let scale = if long > 0.0 { avail / long } else { 1.0 };
    let centre = bbox.center();
    let map = |p: Point| {
        (
            (size / 2.0 + (p.x - centre.x) * scale) as f32,
            (size / 2.0 + (p.y - centre.y) * scale) as f32,
        )
    };
    let mut pixmap = Pixmap::new(opts.size, opts.size).ok_or(Error::InvalidOption {
        name: "size",
        reason: "cannot allocate the image".into(),
    })?;
    pixmap.fill(tiny_skia::Color::WHITE);
    let mut paint = Paint::default();
    paint.set_color_rgba8(0, 0, 0, 255);
    paint.anti_alias = true;
    let stroke = Stroke {
        width: (opts.line_width * size / 256.0) as f32,
        line_cap: LineCap::Round,
        line_join: LineJoin::Round,
        ..Stroke::default()
    };
    for (pts, closed) in &lines {
        let mut pb = PathBuilder::new();
        let (x, y) = map(pts[0]);
        pb.move_to(x, y);
        for &p in &pts[1..] {
            let (x, y) = map(p);
            pb.line_to(x, y);
        }
        if *closed {
            pb.close();
        }
        if let Some(path) = pb.finish() {
            pixmap.stroke_path(&path, &paint, &stroke, Transform::identity(), None);
        }
    }
    pixmap.encode_png().map_err(|e| Error::InvalidOption {
        name: "size",
        reason: format!("cannot encode the PNG: {e}"),
    })
}
