//! tiny-skia's stroker (what resvg paints strokes with, and what stage 1 uses) against
//! kurbo's stroke expansion, on every stroked path of a folder of SVGs: time, and how far
//! kurbo's outline is from tiny-skia's (area of their symmetric difference over the area
//! tiny-skia's covers, both flattened within the same tolerance).
//!
//! ```text
//! cargo run -p clipflip-clipart --release --example stroke-compare -- DIR
//! ```

use std::time::{Duration, Instant};

use i_overlay::core::fill_rule::FillRule;
use i_overlay::core::overlay_rule::OverlayRule;
use i_overlay::float::simplify::SimplifyShape;
use i_overlay::float::single::SingleFloatOverlay;
use kurbo::{BezPath, PathEl, Shape};
use usvg::tiny_skia_path::{self as tsp, PathSegment};

type Contours = Vec<Vec<[f64; 2]>>;

fn bez_of(data: &tsp::Path) -> BezPath {
    let mut bez = BezPath::new();
    let p = |pt: tsp::Point| kurbo::Point::new(f64::from(pt.x), f64::from(pt.y));
    for seg in data.segments() {
        match seg {
            PathSegment::MoveTo(a) => bez.move_to(p(a)),
            PathSegment::LineTo(a) => bez.line_to(p(a)),
            PathSegment::QuadTo(a, b) => bez.quad_to(p(a), p(b)),
            PathSegment::CubicTo(a, b, c) => bez.curve_to(p(a), p(b), p(c)),
            PathSegment::Close => bez.close_path(),
        }
    }
    bez
}

fn contours(bez: &BezPath, tol: f64) -> Contours {
    let mut out: Contours = Vec::new();
    kurbo::flatten(bez.elements().iter().copied(), tol, |el| match el {
        PathEl::MoveTo(a) => out.push(vec![[a.x, a.y]]),
        PathEl::LineTo(a) => {
            if let Some(c) = out.last_mut() {
                c.push([a.x, a.y]);
            }
        }
        _ => {}
    });
    // i_overlay refuses coordinates it cannot snap (a stroker's NaN or a huge value).
    out.retain(|c| c.len() >= 3 && c.iter().flatten().all(|v| v.is_finite() && v.abs() < 1e9));
    out
}

fn area(shapes: &[Contours]) -> f64 {
    shapes
        .iter()
        .flatten()
        .map(|c| clipflip_geom::ring_area(c))
        .sum::<f64>()
        .abs()
}

fn walk(g: &usvg::Group, out: &mut Vec<usvg::Path>) {
    for n in g.children() {
        match n {
            usvg::Node::Group(c) => walk(c, out),
            usvg::Node::Path(p) if p.stroke().is_some() => out.push(p.as_ref().clone()),
            _ => {}
        }
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let dir = std::env::args().nth(1).ok_or("usage: stroke-compare DIR")?;
    let mut files: Vec<_> = std::fs::read_dir(&dir)?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "svg"))
        .collect();
    files.sort();
    let (mut t_skia, mut t_kurbo) = (Duration::ZERO, Duration::ZERO);
    let (mut a_skia, mut a_xor) = (0.0, 0.0);
    let mut paths = 0usize;
    let mut worst: Vec<(f64, String)> = Vec::new();
    for f in &files {
        let data = std::fs::read(f)?;
        let Ok(tree) = usvg::Tree::from_data(&data, &usvg::Options::default()) else {
            continue;
        };
        let size = tree.size();
        // Stage 1's default tolerance on the drawing's own units.
        let tol = 2e-4 * f64::from(size.width().max(size.height()));
        let mut list = Vec::new();
        walk(tree.root(), &mut list);
        for p in list {
            let s = p.stroke().expect("stroked");
            let t = Instant::now();
            let ts = s.to_tiny_skia();
            let res = (1.0 / (4.0 * tol)) as f32;
            let dashed = match &ts.dash {
                Some(d) => p.data().dash(d, res),
                None => Some(p.data().clone()),
            };
            let skia = dashed.and_then(|d| d.stroke(&ts, res));
            t_skia += t.elapsed();
            let t = Instant::now();
            let mut ks = kurbo::Stroke::new(f64::from(s.width().get()))
                .with_miter_limit(f64::from(s.miterlimit().get()))
                .with_join(match s.linejoin() {
                    usvg::LineJoin::Round => kurbo::Join::Round,
                    usvg::LineJoin::Bevel => kurbo::Join::Bevel,
                    _ => kurbo::Join::Miter,
                })
                .with_caps(match s.linecap() {
                    usvg::LineCap::Round => kurbo::Cap::Round,
                    usvg::LineCap::Square => kurbo::Cap::Square,
                    usvg::LineCap::Butt => kurbo::Cap::Butt,
                });
            if let Some(d) = s.dasharray() {
                let pattern: Vec<f64> = d.iter().map(|&v| f64::from(v)).collect();
                ks = ks.with_dashes(f64::from(s.dashoffset()), pattern);
            }
            let kurbo_out = kurbo::stroke(
                bez_of(p.data()).path_elements(tol),
                &ks,
                &kurbo::StrokeOpts::default(),
                tol,
            );
            t_kurbo += t.elapsed();
            let Some(skia) = skia else { continue };
            let a = contours(&bez_of(&skia), tol).simplify_shape(FillRule::NonZero);
            let b = contours(&kurbo_out, tol).simplify_shape(FillRule::NonZero);
            let x = a.overlay(&b, OverlayRule::Xor, FillRule::NonZero);
            let (aa, xa) = (area(&a), area(&x));
            a_skia += aa;
            a_xor += xa;
            paths += 1;
            if aa > 0.0 {
                worst.push((xa / aa, f.display().to_string()));
            }
        }
    }
    worst.sort_by(|a, b| b.0.total_cmp(&a.0));
    println!(
        "{} files, {paths} stroked paths: tiny-skia {:.1} ms, kurbo {:.1} ms ({:.2}x); \
         kurbo's outline differs from tiny-skia's by {:.4} % of its area",
        files.len(),
        t_skia.as_secs_f64() * 1e3,
        t_kurbo.as_secs_f64() * 1e3,
        t_kurbo.as_secs_f64() / t_skia.as_secs_f64().max(1e-12),
        100.0 * a_xor / a_skia.max(1e-12)
    );
    for (r, f) in worst.iter().take(5) {
        println!("  {:.4} % {f}", 100.0 * r);
    }
    Ok(())
}
