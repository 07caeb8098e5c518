//! The vector scaffold: exact visible regions as SVG paths, one `<g>` per instance.

use std::fmt::Write as _;

use clipflip_geom::Decimals;
use clipflip_geom::Rgba;
use clipflip_model::Model;

use crate::drawing::{Drawing, LayerKind};
use crate::scene::{signed_area, Contour, Scene};

/// Escapes text for an XML attribute value.
pub(crate) fn xml_escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            _ => out.push(c),
        }
    }
    out
}

/// Numbers of a scaffold: as many decimals as 1/10000 of the drawing's size needs.
struct Num(Decimals);

impl Num {
    fn new(extent: f64) -> Num {
        // 1/10000 of the drawing's size is far below a pixel at any sane size.
        let decimals = (4.0 - extent.max(1e-9).log10().floor()).clamp(0.0, 12.0) as usize;
        Num(Decimals::new(decimals))
    }

    fn write(&self, out: &mut String, v: f64) {
        self.0.write(out, v);
    }
}

fn color_attrs(out: &mut String, attr: &str, c: Rgba) {
    let _ = write!(out, " {attr}=\"{}\"", c.hex());
    if c.a < 255 {
        let _ = write!(out, " {attr}-opacity=\"{:.3}\"", c.opacity());
    }
}

fn path_data(out: &mut String, num: &Num, shapes: &[Vec<Contour>]) {
    // Bytes first, checked as UTF-8 once: the numbers are most of an SVG scaffold.
    let mut d: Vec<u8> = Vec::new();
    for shape in shapes {
        let shape_start = d.len();
        for (k, c) in shape.iter().enumerate() {
            if c.len() < 3 {
                continue;
            }
            // Non-zero fill over every path of one group: outer rings one way, holes the
            // other, whatever orientation the boolean operation returned.
            let want_positive = k == 0;
            let positive = signed_area(c) > 0.0;
            let ring_start = d.len();
            let written = if positive == want_positive {
                points_data(&mut d, num, c.iter(), true)
            } else {
                points_data(&mut d, num, c.iter().rev(), true)
            };
            if written < 3 {
                // Smaller than the last decimal: nothing to draw. Without its outer ring a
                // shape's holes would fill, so they go with it.
                d.truncate(if k == 0 { shape_start } else { ring_start });
                if k == 0 {
                    break;
                }
                continue;
            }
            d.push(b'Z');
        }
    }
    out.push_str(std::str::from_utf8(&d).expect("ASCII path data"));
}

/// `M x y L x y …` for the points, as bytes (numbers are most of an SVG scaffold), and
/// how many were written: a point written as the one before it (closer than the last
/// decimal kept) is left out, and so is a last point written as the first when `closed`
/// (the path's `Z` goes back there). Curves flattened finely, and the cuts of hidden
/// surfaces, leave many such points, each a node a designer would have to delete.
fn points_data<'a>(
    d: &mut Vec<u8>,
    num: &Num,
    pts: impl Iterator<Item = &'a [f64; 2]>,
    closed: bool,
) -> usize {
    // Where the first and the last written point's numbers are in `d`.
    let (mut first, mut last) = (0..0, 0..0);
    let mut count = 0;
    for p in pts {
        let at = d.len();
        d.push(if count == 0 { b'M' } else { b'L' });
        let text = d.len();
        point_data(d, num, p);
        if count > 0 && d[text..] == d[last.clone()] {
            d.truncate(at);
            continue;
        }
        last = text..d.len();
        if count == 0 {
            first = last.clone();
        }
        count += 1;
    }
    if closed && count > 1 && d[first.clone()] == d[last.clone()] {
        // Back to `L` of the last point.
        d.truncate(last.start - 1);
        count -= 1;
    }
    count
}

/// `M x y L x y …` for an open polyline (see [`points_data`]). A line shorter than the
/// last decimal is still written as a zero-length segment: its round caps draw a dot, as
/// they would have for the line.
fn polyline_data(d: &mut Vec<u8>, num: &Num, line: &[[f64; 2]]) {
    if points_data(d, num, line.iter(), false) == 1 {
        d.push(b'L');
        point_data(d, num, &line[0]);
    }
}

/// `x y` of one point.
fn point_data(d: &mut Vec<u8>, num: &Num, p: &[f64; 2]) {
    num.0.write_bytes(d, p[0]);
    d.push(b' ');
    num.0.write_bytes(d, p[1]);
}

/// Writes the SVG scaffold of a drawing.
pub(crate) fn write_svg(model: &Model, scene: &Scene, drawing: &Drawing, title: &str) -> String {
    let vb = scene.viewport.view_box;
    let num = Num::new(vb.width().max(vb.height()));
    let mut out = String::new();
    out.push_str("<svg xmlns=\"http://www.w3.org/2000/svg\"");
    let _ = write!(out, " width=\"");
    num.write(&mut out, scene.viewport.width);
    out.push_str("\" height=\"");
    num.write(&mut out, scene.viewport.height);
    out.push_str("\" viewBox=\"");
    for (i, v) in [vb.x0, vb.y0, vb.width(), vb.height()]
        .into_iter()
        .enumerate()
    {
        if i > 0 {
            out.push(' ');
        }
        num.write(&mut out, v);
    }
    out.push_str("\">\n");
    let _ = writeln!(out, "<title>{}</title>", xml_escape(title));

    if let Some(u) = &drawing.underpaint {
        // The clip path and the base underpaint are the same shape: written once.
        let mut inset = String::new();
        path_data(&mut inset, &num, &u.inset);
        if !u.instances.is_empty() {
            out.push_str("<defs><clipPath id=\"clipflip-inset\"><path d=\"");
            out.push_str(&inset);
            out.push_str("\"/></clipPath></defs>\n");
        }
        if let Some(color) = u.base {
            out.push_str("<path id=\"clipflip-underpaint\"");
            color_attrs(&mut out, "fill", color);
            out.push_str(" d=\"");
            out.push_str(&inset);
            out.push_str("\"/>\n");
        }
        if !u.instances.is_empty() {
            out.push_str("<g id=\"clipflip-underpaints\" clip-path=\"url(#clipflip-inset)\">");
            for (mi, color, shapes) in &u.instances {
                let _ = write!(
                    out,
                    "\n<path data-instance=\"{}\"",
                    xml_escape(&model.instances[*mi].id)
                );
                color_attrs(&mut out, "fill", *color);
                out.push_str(" d=\"");
                path_data(&mut out, &num, shapes);
                out.push_str("\"/>");
            }
            out.push_str("\n</g>\n");
        }
    }
    for g in &drawing.groups {
        let m = &model.instances[g.instance];
        let _ = write!(
            out,
            "<g id=\"{}\" data-part=\"{}\">",
            xml_escape(&m.id),
            xml_escape(m.part_id.as_str())
        );
        for layer in &g.layers {
            match layer.kind {
                LayerKind::Tone(tone) => {
                    out.push_str("\n<path");
                    color_attrs(&mut out, "fill", layer.color);
                    let _ = write!(out, " data-tone=\"{}\" d=\"", tone.name());
                }
                LayerKind::Shading => {
                    out.push_str("\n<path data-shading=\"true\"");
                    color_attrs(&mut out, "fill", layer.color);
                    out.push_str(" d=\"");
                }
            }
            path_data(&mut out, &num, &layer.shapes);
            out.push_str("\"/>");
        }
        out.push_str("\n</g>\n");
    }

    if !drawing.strokes.is_empty() {
        out.push_str("<g id=\"clipflip-strokes\">");
        for (color, shapes) in &drawing.strokes {
            out.push_str("\n<path");
            color_attrs(&mut out, "fill", *color);
            out.push_str(" d=\"");
            path_data(&mut out, &num, shapes);
            out.push_str("\"/>");
        }
        out.push_str("\n</g>\n");
    }
    for lines in &drawing.lines {
        let _ = write!(out, "<g id=\"{}\" fill=\"none\"", lines.id);
        color_attrs(&mut out, "stroke", lines.color);
        out.push_str(" stroke-width=\"");
        num.write(&mut out, lines.width);
        out.push_str("\" stroke-linecap=\"round\" stroke-linejoin=\"round\">");
        for (mi, polylines) in &lines.paths {
            let _ = write!(
                out,
                "\n<path data-instance=\"{}\" d=\"",
                xml_escape(&model.instances[*mi].id)
            );
            let mut d = Vec::new();
            for line in polylines {
                polyline_data(&mut d, &num, line);
            }
            out.push_str(std::str::from_utf8(&d).expect("ASCII path data"));
            out.push_str("\"/>");
        }
        out.push_str("\n</g>\n");
    }
    out.push_str("</svg>\n");
    out
}

#[cfg(test)]
mod tests {
    use super::{path_data, points_data, polyline_data, Num};

    /// Points that the kept decimals cannot tell apart are written once; a shape that
    /// shrinks below three points is left out with its holes, and the rest stays.
    #[test]
    fn points_closer_than_the_last_decimal_are_written_once() {
        // 512 units: two decimals.
        let num = Num::new(512.0);
        let square = vec![
            [0.0, 0.0],
            [10.0, 0.0],
            [10.001, 0.002],
            [10.0, 10.0],
            [0.0, 10.0],
            [0.001, 0.0],
        ];
        let hole = vec![[2.0, 2.0], [2.0, 8.0], [8.0, 8.0], [8.0, 2.0]];
        let speck = vec![[50.0, 50.0], [50.001, 50.0], [50.0, 50.002]];
        let speck_hole = vec![[50.0, 50.0], [50.0, 50.001], [50.001, 50.0]];
        let mut out = String::new();
        path_data(
            &mut out,
            &num,
            &[vec![square, hole], vec![speck, speck_hole]],
        );
        assert_eq!(out, "M0 0L10 0L10 10L0 10ZM2 2L2 8L8 8L8 2Z");
        // An open polyline keeps its last point even where it is the first.
        let mut d = Vec::new();
        let n = points_data(
            &mut d,
            &num,
            [[0.0, 0.0], [0.001, 0.0], [1.0, 1.0], [0.0, 0.0]].iter(),
            false,
        );
        assert_eq!(
            (n, String::from_utf8(d).unwrap().as_str()),
            (3, "M0 0L1 1L0 0")
        );
        // An outline shorter than the last decimal stays a dot; an empty one is nothing.
        let mut d = Vec::new();
        polyline_data(&mut d, &num, &[[3.0, 4.0], [3.001, 4.002]]);
        polyline_data(&mut d, &num, &[]);
        polyline_data(&mut d, &num, &[[5.0, 5.0], [6.0, 5.0]]);
        assert_eq!(String::from_utf8(d).unwrap(), "M3 4L3 4M5 5L6 5");
    }

    /// Coarser drawings get fewer decimals: 1/10000 of the size is kept.
    #[test]
    fn decimals_follow_the_drawing_size() {
        let written = |extent: f64, v: f64| {
            let mut out = String::new();
            Num::new(extent).write(&mut out, v);
            out
        };
        assert_eq!(written(0.5, 1.234_567_89), "1.23457");
        assert_eq!(written(36.0, 1.234_567_89), "1.235");
        assert_eq!(written(512.0, 1.234_567_89), "1.23");
        assert_eq!(written(3e7, 1_234.567), "1235");
    }
}
