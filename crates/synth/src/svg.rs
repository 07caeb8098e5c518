//! Writing a drawing as SVG: one shape element per drawn element in paint order
//! (`rect`, `circle`, `ellipse` where the outline is one, else `path`), and for line-art
//! drawings a separate group of black strokes over the fills, as OpenMoji is drawn.

use std::fmt::Write as _;

use crate::draw::{Element, Style};
use crate::solid::Projected;
use crate::truth::ElementRole;

fn num(out: &mut String, v: f64) {
    let v = if v.abs() < 5e-3 { 0.0 } else { v };
    let s = format!("{v:.2}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    out.push_str(if s == "-0" { "0" } else { s });
}

fn attr(out: &mut String, name: &str, v: f64) {
    let _ = write!(out, " {name}=\"");
    num(out, v);
    out.push('"');
}

fn shape_element(out: &mut String, outline: &Projected, paint: &str, id: Option<&str>) {
    let id = id.map(|i| format!(" id=\"{i}\"")).unwrap_or_default();
    match outline {
        Projected::Rect { x, y, w, h, r } => {
            let _ = write!(out, "<rect{id}");
            attr(out, "x", *x);
            attr(out, "y", *y);
            attr(out, "width", *w);
            attr(out, "height", *h);
            if *r > 0.0 {
                attr(out, "rx", *r);
            }
            let _ = write!(out, " {paint}/>");
        }
        Projected::Ellipse { cx, cy, rx, ry } => {
            if (rx - ry).abs() < 1e-9 {
                let _ = write!(out, "<circle{id}");
                attr(out, "cx", *cx);
                attr(out, "cy", *cy);
                attr(out, "r", *rx);
            } else {
                let _ = write!(out, "<ellipse{id}");
                attr(out, "cx", *cx);
                attr(out, "cy", *cy);
                attr(out, "rx", *rx);
                attr(out, "ry", *ry);
            }
            let _ = write!(out, " {paint}/>");
        }
        Projected::Shape(s) => {
            let _ = write!(out, "<path{id} d=\"");
            for c in &s.contours {
                for (k, p) in c.iter().enumerate() {
                    out.push(if k == 0 { 'M' } else { 'L' });
                    num(out, p[0]);
                    out.push(' ');
                    num(out, p[1]);
                }
                out.push('Z');
            }
            let _ = write!(out, "\" {paint}/>");
        }
    }
}

/// The SVG of painted elements (`ids[k]` the id of element k, if any).
pub(crate) fn write(elements: &[Element], ids: &[Option<String>], style: &Style) -> String {
    let mut out = String::new();
    let c = style.canvas;
    let _ = write!(
        out,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 "
    );
    num(&mut out, c);
    out.push(' ');
    num(&mut out, c);
    out.push_str("\">\n");
    if style.outlines {
        out.push_str("<g id=\"color\">\n");
    }
    for (e, id) in elements.iter().zip(ids) {
        let mut paint = format!("fill=\"{}\"", e.fill.hex());
        if e.fill.a < 255 {
            let _ = write!(paint, " fill-opacity=\"{:.2}\"", e.fill.opacity());
        }
        if style.outlines {
            paint.push_str(" stroke=\"none\"");
        }
        shape_element(&mut out, &e.outline, &paint, id.as_deref());
        out.push('\n');
    }
    if style.outlines {
        out.push_str("</g>\n<g id=\"line\">\n");
        let mut w = String::new();
        num(&mut w, c / 36.0);
        let paint = format!(
            "fill=\"none\" stroke=\"#000000\" stroke-linecap=\"round\" stroke-linejoin=\"round\" stroke-width=\"{w}\""
        );
        for e in elements.iter().filter(|e| e.role == ElementRole::Geometry) {
            // The visible outline only: lines of hidden edges do not show through.
            match &e.visible {
                Some(v) if v.area() < 0.999 * e.area => {
                    shape_element(&mut out, &Projected::Shape(v.clone()), &paint, None)
                }
                _ => shape_element(&mut out, &e.outline, &paint, None),
            }
            out.push('\n');
        }
        out.push_str("</g>\n");
    }
    out.push_str("</svg>\n");
    out
}
