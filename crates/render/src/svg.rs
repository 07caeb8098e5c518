//! The vector scaffold: exact visible regions as SVG paths, one `<g>` per instance.

use std::fmt::Write as _;

use clipflip_geom::Rgba;
use clipflip_model::{Model, Tone};
use i_overlay::core::fill_rule::FillRule;
use i_overlay::core::overlay_rule::OverlayRule;
use i_overlay::float::simplify::SimplifyShape;
use i_overlay::float::single::SingleFloatOverlay;
use i_overlay::mesh::float::outline::offset::OutlineOffset;
use i_overlay::mesh::float::style::OutlineStyle;

use crate::scene::{signed_area, Contour, Scene};
use crate::style::{RenderOptions, Style, HIGHLIGHT};
use crate::visibility::{visible_edges, visible_faces};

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

struct Num {
    decimals: usize,
}

impl Num {
    fn new(extent: f64) -> Num {
        // 1/10000 of the drawing's size is far below a pixel at any sane size.
        let decimals = (4.0 - extent.max(1e-9).log10().floor()).clamp(0.0, 12.0) as usize;
        Num { decimals }
    }

    /// Writes `v` with at most `decimals` decimals, trailing zeros dropped. Integer
    /// arithmetic for the usual magnitudes (formatting floats is otherwise the bulk of
    /// writing an SVG); the last digit may differ from `format!`'s exact decimal rounding
    /// by one unit, far below a pixel.
    fn write(&self, out: &mut String, v: f64) {
        const POW10: [u64; 13] = [
            1,
            10,
            100,
            1_000,
            10_000,
            100_000,
            1_000_000,
            10_000_000,
            100_000_000,
            1_000_000_000,
            10_000_000_000,
            100_000_000_000,
            1_000_000_000_000,
        ];
        let scale = POW10[self.decimals];
        let scaled = v.abs() * scale as f64 + 0.5;
        if scaled < 1e15 {
            let m = scaled as u64;
            if m == 0 {
                out.push('0');
                return;
            }
            if v < 0.0 {
                out.push('-');
            }
            let mut buf = [0u8; 24];
            let mut k = buf.len();
            let (mut int, mut frac) = (m / scale, m % scale);
            let mut digits = self.decimals;
            while digits > 0 && frac % 10 == 0 {
                frac /= 10;
                digits -= 1;
            }
            if digits > 0 {
                for _ in 0..digits {
                    k -= 1;
                    buf[k] = b'0' + (frac % 10) as u8;
                    frac /= 10;
                }
                k -= 1;
                buf[k] = b'.';
            }
            loop {
                k -= 1;
                buf[k] = b'0' + (int % 10) as u8;
                int /= 10;
                if int == 0 {
                    break;
                }
            }
            out.push_str(std::str::from_utf8(&buf[k..]).expect("ASCII digits"));
            return;
        }
        let s = format!("{:.*}", self.decimals, v);
        let s = if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.')
        } else {
            &s
        };
        out.push_str(if s == "-0" { "0" } else { s });
    }
}

fn color_attrs(out: &mut String, attr: &str, c: Rgba) {
    let _ = write!(out, " {attr}=\"{}\"", c.hex());
    if c.a < 255 {
        let _ = write!(out, " {attr}-opacity=\"{:.3}\"", c.opacity());
    }
}

fn path_data(out: &mut String, num: &Num, shapes: &[Vec<Contour>]) {
    for shape in shapes {
        for (k, c) in shape.iter().enumerate() {
            if c.len() < 3 {
                continue;
            }
            // Non-zero fill over every path of one group: outer rings one way, holes the
            // other, whatever orientation the boolean operation returned.
            let want_positive = k == 0;
            let positive = signed_area(c) > 0.0;
            let pts: Box<dyn Iterator<Item = &[f64; 2]>> = if positive == want_positive {
                Box::new(c.iter())
            } else {
                Box::new(c.iter().rev())
            };
            for (i, p) in pts.enumerate() {
                out.push(if i == 0 { 'M' } else { 'L' });
                num.write(out, p[0]);
                out.push(' ');
                num.write(out, p[1]);
            }
            out.push('Z');
        }
    }
}

/// Writes the SVG scaffold of a scene. `order` lists the model instances back to front.
pub(crate) fn write_svg(
    model: &Model,
    style: &Style,
    scene: &Scene,
    options: &RenderOptions,
    title: &str,
    order: &[usize],
) -> String {
    let vb = scene.viewport.view_box;
    let num = Num::new(vb.width().max(vb.height()));
    let visible = visible_faces(scene);
    // Image units per CSS pixel of the SVG's own size.
    let px = (vb.width() / scene.viewport.width).max(vb.height() / scene.viewport.height);
    let inset = 0.6 * px;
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

    // Visible shapes per instance and tone.
    let n = model.instances.len();
    let mut groups: Vec<[Vec<Vec<Contour>>; 4]> = (0..n).map(|_| Default::default()).collect();
    let mut host_visible: Vec<Vec<Vec<Contour>>> = vec![Vec::new(); scene.surfaces.len()];
    for (face, shapes) in scene.faces.iter().zip(visible) {
        let s = scene.surfaces[face.surface as usize];
        let slot = Tone::ALL.iter().position(|t| *t == s.tone).unwrap_or(0);
        if s.tone == Tone::Fill && scene.decals.iter().any(|d| d.host == face.surface) {
            host_visible[face.surface as usize] = shapes.clone();
        }
        groups[s.instance][slot].extend(shapes);
    }
    // The same underpaint under the whole model, against seams between instances.
    {
        let all: Vec<Contour> = groups
            .iter()
            .flatten()
            .flatten()
            .flatten()
            .cloned()
            .collect();
        let opaque = model.instances.iter().all(|m| m.fill.a == 255);
        let largest = model
            .instances
            .iter()
            .max_by(|a, b| a.region.area().total_cmp(&b.region.area()));
        if let (true, false, Some(m)) = (opaque, all.is_empty(), largest) {
            let union = all.simplify_shape(FillRule::NonZero);
            let base: Vec<Vec<Contour>> = union.outline(&OutlineStyle::new(-inset));
            if !base.is_empty() {
                out.push_str("<path id=\"clipflip-underpaint\"");
                color_attrs(&mut out, "fill", model.color(m, Tone::Mid));
                out.push_str(" d=\"");
                path_data(&mut out, &num, &base);
                out.push_str("\"/>\n");
            }
        }
    }
    for &mi in order {
        let m = &model.instances[mi];
        let has_any = groups[mi].iter().any(|g| !g.is_empty());
        if !has_any {
            continue;
        }
        let _ = write!(
            out,
            "<g id=\"{}\" data-part=\"{}\">",
            xml_escape(&m.id),
            xml_escape(m.part_id.as_str())
        );
        // Underpaint: the instance's visible region, inset by a little over half a pixel,
        // in its middle tone. Renderers anti-alias each path on its own, so where two
        // tones meet, both half-covered edge pixels would let the background show through
        // (a seam); over the underpaint they blend with it instead. The inset keeps it off
        // the silhouette, whose edge pixels it would otherwise darken. Opaque parts only:
        // under a translucent fill it would show.
        let tones_present = groups[mi].iter().filter(|g| !g.is_empty()).count();
        if tones_present > 1 && m.fill.a == 255 {
            let all: Vec<Contour> = groups[mi].iter().flatten().flatten().cloned().collect();
            let union = all.simplify_shape(FillRule::NonZero);
            let base: Vec<Vec<Contour>> = union.outline(&OutlineStyle::new(-inset));
            if !base.is_empty() {
                let mut c = model.color(m, Tone::Mid);
                if scene.highlight[mi] {
                    c = crate::scene::tint(c);
                }
                out.push_str("\n<path");
                color_attrs(&mut out, "fill", c);
                out.push_str(" data-tone=\"base\" d=\"");
                path_data(&mut out, &num, &base);
                out.push_str("\"/>");
            }
        }
        // Darker tones first: they never overlap the others, this only settles which
        // side of a shared edge anti-aliasing favours.
        for tone in [Tone::Dark, Tone::Mid, Tone::Light, Tone::Fill] {
            let slot = Tone::ALL.iter().position(|t| *t == tone).unwrap_or(0);
            let shapes = &groups[mi][slot];
            if shapes.is_empty() {
                continue;
            }
            let mut c = model.color(m, tone);
            if scene.highlight[mi] {
                c = crate::scene::tint(c);
            }
            out.push_str("\n<path");
            color_attrs(&mut out, "fill", c);
            let _ = write!(out, " data-tone=\"{}\" d=\"", tone.name());
            path_data(&mut out, &num, shapes);
            out.push_str("\"/>");
        }
        for d in scene.decals.iter().filter(|d| d.instance == mi) {
            let host = &host_visible[d.host as usize];
            if host.is_empty() {
                continue;
            }
            let clip: Vec<Contour> = host.iter().flatten().cloned().collect();
            let shapes = d
                .contours
                .overlay(&clip, OverlayRule::Intersect, FillRule::NonZero);
            if shapes.is_empty() {
                continue;
            }
            out.push_str("\n<path data-shading=\"true\"");
            color_attrs(&mut out, "fill", d.color);
            out.push_str(" d=\"");
            path_data(&mut out, &num, &shapes);
            out.push_str("\"/>");
        }
        out.push_str("\n</g>\n");
    }

    // Outlines on top of every fill, as clipart draws its line layer.
    let outline = style.outline.filter(|_| options.outlines);
    let any_highlight = scene.highlight.iter().any(|&h| h);
    if outline.is_some() || any_highlight {
        let stretches = visible_edges(scene);
        let mut lines: Vec<String> = vec![String::new(); n];
        for (e, st) in scene.edges.iter().zip(&stretches) {
            let line = &mut lines[e.instance];
            for s in st {
                let p = |t: f64| {
                    [
                        e.a[0] + t * (e.b[0] - e.a[0]),
                        e.a[1] + t * (e.b[1] - e.a[1]),
                    ]
                };
                let (a, b) = (p(s[0]), p(s[1]));
                line.push('M');
                num.write(line, a[0]);
                line.push(' ');
                num.write(line, a[1]);
                line.push('L');
                num.write(line, b[0]);
                line.push(' ');
                num.write(line, b[1]);
            }
        }
        let extent = vb.width().max(vb.height());
        if let Some(o) = outline {
            out.push_str("<g id=\"clipflip-outlines\" fill=\"none\"");
            color_attrs(&mut out, "stroke", o.color);
            out.push_str(" stroke-width=\"");
            num.write(&mut out, o.width);
            out.push_str("\" stroke-linecap=\"round\" stroke-linejoin=\"round\">");
            for &mi in order {
                if lines[mi].is_empty() || scene.highlight[mi] {
                    continue;
                }
                let _ = write!(
                    out,
                    "\n<path data-instance=\"{}\" d=\"{}\"/>",
                    xml_escape(&model.instances[mi].id),
                    lines[mi]
                );
            }
            out.push_str("\n</g>\n");
        }
        if any_highlight {
            let w = highlight_width(outline.map(|o| o.width), extent);
            out.push_str("<g id=\"clipflip-highlight\" fill=\"none\"");
            color_attrs(&mut out, "stroke", HIGHLIGHT);
            out.push_str(" stroke-width=\"");
            num.write(&mut out, w);
            out.push_str("\" stroke-linecap=\"round\" stroke-linejoin=\"round\">");
            for &mi in order {
                if lines[mi].is_empty() || !scene.highlight[mi] {
                    continue;
                }
                let _ = write!(
                    out,
                    "\n<path data-instance=\"{}\" d=\"{}\"/>",
                    xml_escape(&model.instances[mi].id),
                    lines[mi]
                );
            }
            out.push_str("\n</g>\n");
        }
    }
    out.push_str("</svg>\n");
    out
}

/// The stroke width of step highlights: a little wider than the outlines, and visible
/// when the clipart has none.
pub(crate) fn highlight_width(outline: Option<f64>, extent: f64) -> f64 {
    let min = 0.008 * extent;
    outline.map_or(min, |w| (1.5 * w).max(min))
}

#[cfg(test)]
mod tests {
    use super::Num;

    /// The integer fast path writes what `format!` does, up to one unit of the last
    /// decimal where the two round a tie differently.
    #[test]
    fn numbers_are_written_like_format_does() {
        let reference = |decimals: usize, v: f64| {
            let s = format!("{:.*}", decimals, v);
            let s = if s.contains('.') {
                s.trim_end_matches('0').trim_end_matches('.').to_string()
            } else {
                s
            };
            if s == "-0" {
                "0".to_string()
            } else {
                s
            }
        };
        let mut x = 0x2545_f491_4f6c_dd1d_u64;
        for extent in [0.5, 1.0, 36.0, 512.0, 1e4, 3e7] {
            let num = Num::new(extent);
            for _ in 0..2000 {
                x ^= x << 13;
                x ^= x >> 7;
                x ^= x << 17;
                let v = ((x >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 4.0 * extent;
                for v in [v, v.round(), 0.0, -0.0, 1e-9, -1e-9] {
                    let mut out = String::new();
                    num.write(&mut out, v);
                    let want = reference(num.decimals, v);
                    let unit = 0.1f64.powi(num.decimals as i32);
                    let (a, b): (f64, f64) = (out.parse().unwrap(), want.parse().unwrap());
                    assert!((a - b).abs() <= 1.01 * unit, "{v}: {out} vs {want}");
                    assert!(!out.ends_with('.') && out != "-0", "{out}");
                    if out.contains('.') {
                        assert!(!out.ends_with('0'), "{out}");
                    }
                }
            }
        }
    }
}
