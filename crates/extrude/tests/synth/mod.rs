//! Synthetic cliparts of rectangles with a hidden true layout, and guides sampled from it
//! like a perfect mesh guide (caps and walls, with normals).
#![allow(dead_code)]

use clipflip_clipart::{Clipart, ParseOptions};
pub use clipflip_geom::Rng;
use clipflip_geom::{P3, V3};
use clipflip_guide::{Guide, GuideSample};
use clipflip_structure::{Annotations, Structure};

/// `(x, y, w, h)` rectangles in SVG units.
pub type Rects = Vec<(f64, f64, f64, f64)>;

/// A rectangle extruded over `[z − d/2, z + d/2]`: `(rect, z, d)`.
pub type Box3 = ((f64, f64, f64, f64), f64, f64);

pub fn svg(rects: &Rects, scale: f64) -> Clipart {
    let mut s = format!(
        r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 {0} {0}">"#,
        100.0 * scale
    );
    for (i, &(x, y, w, h)) in rects.iter().enumerate() {
        s += &format!(
            r##"<rect id="p{i}" x="{}" y="{}" width="{}" height="{}" fill="#808080"/>"##,
            x * scale,
            y * scale,
            w * scale,
            h * scale
        );
    }
    s += "</svg>";
    Clipart::from_svg(s.as_bytes(), &ParseOptions::default()).unwrap()
}

pub fn structure(clipart: &Clipart, annotations: &str) -> Option<Structure> {
    let a = Annotations::from_json(annotations).ok()?;
    Structure::resolve(&a, clipart).ok()
}

/// Samples of instance boxes `(rect, z, d)` (SVG units), `per_unit_area` samples per unit
/// of surface area, caps and walls with outward normals, scaled by `scale`.
pub fn guide(boxes: &[Box3], per_area: f64, seed: u64, scale: f64) -> Guide {
    let mut rng = Rng::new(seed);
    let mut samples = Vec::new();
    for &((x, y, w, h), z, d) in boxes {
        let faces: [(f64, u8); 6] = [
            (w * h, 0),
            (w * h, 1),
            (w * d, 2),
            (w * d, 3),
            (h * d, 4),
            (h * d, 5),
        ];
        for (area, kind) in faces {
            let n = (area * per_area).round() as usize;
            for _ in 0..n {
                let (u, t, s) = (rng.unit(), rng.unit(), rng.range(-0.5, 0.5));
                let (px, py, pw, nv) = match kind {
                    0 => (x + u * w, y + t * h, z + 0.5 * d, V3::z()),
                    1 => (x + u * w, y + t * h, z - 0.5 * d, -V3::z()),
                    2 => (x + u * w, y, z + s * d, V3::y()), // top edge: view +v
                    3 => (x + u * w, y + h, z + s * d, -V3::y()),
                    4 => (x, y + t * h, z + s * d, -V3::x()),
                    _ => (x + w, y + t * h, z + s * d, V3::x()),
                };
                samples.push(GuideSample {
                    p: P3::new(px * scale, -py * scale, pw * scale),
                    n: Some(nv),
                });
            }
        }
    }
    Guide {
        samples,
        dropped: 0,
    }
}
