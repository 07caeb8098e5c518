//! SVG bytes → [`Clipart`].

use clipflip_geom::{Point, Rect, Region, Rgba, Ring};
use i_overlay::core::fill_rule::FillRule as OverlayFillRule;
use i_overlay::core::overlay_rule::OverlayRule;
use i_overlay::float::simplify::SimplifyShape;
use i_overlay::float::single::SingleFloatOverlay;
use kurbo::{Affine, BezPath, PathEl};
use usvg::tiny_skia_path::PathSegment;

use crate::limits::{crossings_exceed, exceeded, overlapping_pairs_exceed};
use crate::part::{
    Clipart, Fill, FillRule, Outline, Part, PartId, StrokeStyle, Warning, WarningKind,
};
use crate::{Error, Limits};

/// How finely curves are flattened into polylines.
///
/// The value is the largest distance allowed between a curve and the polyline that
/// replaces it (kurbo's flattening tolerance).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Tolerance {
    /// In SVG user units.
    Absolute(f64),
    /// As a fraction of the larger side of the viewBox, so that a clipart flattens the
    /// same whatever its units.
    Relative(f64),
}

impl Default for Tolerance {
    /// `Relative(2e-4)`: 0.0072 units on a 36-unit Twemoji, a tenth of a pixel when it is
    /// shown at 512 px; a circle of radius 2 units becomes about 40 segments. A flattened
    /// region loses at most `tolerance × perimeter` of area (chords cut inside convex arcs).
    fn default() -> Tolerance {
        Tolerance::Relative(2e-4)
    }
}

impl Tolerance {
    /// The tolerance in user units for a clipart with this viewBox.
    pub fn resolve(self, view_box: Rect) -> f64 {
        match self {
            Tolerance::Absolute(t) => t,
            Tolerance::Relative(f) => f * view_box.width().max(view_box.height()),
        }
    }
}

/// Options of [`Clipart::from_svg`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ParseOptions {
    /// Curve flattening tolerance; default [`Tolerance::default`].
    pub tolerance: Tolerance,
    /// Bounds on the work; default [`Limits::default`].
    pub limits: Limits,
}

/// A flattened subpath in user space.
struct Subpath {
    points: Vec<Point>,
    closed: bool,
}

/// Contours in i_overlay's form.
type Contours = Vec<Vec<[f64; 2]>>;
type Shapes = Vec<Contours>;

impl Clipart {
    /// Parses an SVG document into a clipart.
    ///
    /// Never panics on any input; returns [`Error`] when the bytes are not an SVG or the
    /// SVG has no parts. Skipped elements (text, images, filters, masks, patterns) are
    /// listed in [`Clipart::warnings`] and logged.
    pub fn from_svg(data: &[u8], options: &ParseOptions) -> Result<Clipart, Error> {
        if data.iter().all(u8::is_ascii_whitespace) {
            return Err(Error::Empty);
        }
        let text = std::str::from_utf8(data)
            .map_err(|e| Error::NotSvg(format!("the file is not UTF-8 text ({e})")))?;
        let doc = roxmltree::Document::parse(text)
            .map_err(|e| Error::NotSvg(format!("malformed XML: {e}")))?;
        let root = doc.root_element();
        if root.tag_name().name() != "svg" {
            return Err(Error::NotSvg(format!(
                "the root element is <{}>, not <svg>",
                root.tag_name().name()
            )));
        }
        check_arcs(&doc)?;
        check_nesting(&doc)?;
        let mut warnings = scan_unsupported(&doc);

        let refused = std::sync::Mutex::new(Vec::new());
        let tree = usvg::Tree::from_str(text, &usvg_options(&refused))
            .map_err(|e| Error::NotSvg(e.to_string()))?;
        let refused = refused
            .into_inner()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        warnings.extend(refused_images(&doc, refused));
        let size = tree.size();
        let (width, height) = (f64::from(size.width()), f64::from(size.height()));
        let view_box = parse_view_box(root.attribute("viewBox"))
            .unwrap_or_else(|| Rect::new(0.0, 0.0, width, height));
        let tolerance = options.tolerance.resolve(view_box);
        if !(tolerance.is_finite() && tolerance > 0.0) {
            return Err(Error::InvalidOption {
                name: "tolerance",
                reason: format!("must be a positive number of user units, got {tolerance}"),
            });
        }
        // usvg bakes the viewBox into the root transform (user units → pixels); undo it
        // so that every coordinate we keep is in user units.
        let user_from_px = viewbox_transform(
            view_box,
            width,
            height,
            root.attribute("preserveAspectRatio").unwrap_or(""),
        )
        .inverse();

        let reach = 1000.0 * view_box.width().max(view_box.height());
        let mut walker = Walker {
            tolerance,
            bound: view_box.inflate(reach, reach),
            size_eps: 1e-9 * view_box.width().max(view_box.height()).max(1e-9),
            element_count: 0,
            used_ids: Vec::new(),
            parts: Vec::new(),
            outlines: Vec::new(),
            closed_outlines: Vec::new(),
            warnings: &mut warnings,
            limits: options.limits,
            vertices: 0,
            exceeded: None,
        };
        walker.group(tree.root(), user_from_px, 1.0, &[]);
        let Walker {
            mut parts,
            outlines,
            closed_outlines,
            exceeded: passed,
            ..
        } = walker;
        if let Some(e) = passed {
            return Err(e);
        }

        if parts.is_empty() {
            // A line-art clipart: its closed outlines are the parts.
            parts = closed_outlines;
        }
        if parts.is_empty() {
            return Err(Error::NoParts);
        }
        crate::duplicates::drop_hidden_duplicates(&mut parts, &mut warnings);
        let limits = options.limits;
        if parts.len() > limits.parts {
            return Err(exceeded(
                format!("{} parts", parts.len()),
                None,
                limits.parts,
            ));
        }
        let boxes: Vec<Rect> = parts.iter().map(|p| p.region.bbox()).collect();
        if overlapping_pairs_exceed(&boxes, limits.overlapping_pairs) {
            return Err(exceeded(
                format!(
                    "over {} pairs of parts overlap (by bounding box)",
                    limits.overlapping_pairs
                ),
                None,
                limits.overlapping_pairs,
            ));
        }
        for (i, p) in parts.iter_mut().enumerate() {
            p.paint_index = i;
        }
        for w in &warnings {
            log::warn!("{w}");
        }
        Ok(Clipart {
            view_box,
            width,
            height,
            parts,
            outlines,
            warnings,
        })
    }
}

struct Walker<'a> {
    tolerance: f64,
    /// Paths reaching outside this box are skipped (see [`flatten`]).
    bound: Rect,
    /// Areas below `size_eps²` are numerical dust.
    size_eps: f64,
    element_count: usize,
    used_ids: Vec<String>,
    parts: Vec<Part>,
    outlines: Vec<Outline>,
    /// Closed stroke-only subpaths as unfilled parts, used when nothing is filled.
    closed_outlines: Vec<Part>,
    warnings: &'a mut Vec<Warning>,
    limits: Limits,
    /// Flattened points so far.
    vertices: usize,
    /// The first limit passed: the walk stops there.
    exceeded: Option<Error>,
}

impl Walker<'_> {
    fn group(&mut self, g: &usvg::Group, ts: Affine, opacity: f64, clips: &[Shapes]) {
        let ts = ts * to_affine(g.transform());
        let opacity = opacity * f64::from(g.opacity().get());
        let name = || element_name("g", g.id());
        if !g.filters().is_empty() {
            self.warn(
                WarningKind::Filter,
                name(),
                "filter effect skipped; its content is kept unfiltered",
            );
        }
        if g.mask().is_some() {
            self.warn(
                WarningKind::Mask,
                name(),
                "mask skipped; its content is kept unmasked",
            );
        }
        let mut clips = clips.to_vec();
        if let Some(clip) = g.clip_path() {
            clips.push(self.clip_shapes(clip, ts));
        }
        for node in g.children() {
            match node {
                usvg::Node::Group(child) => self.group(child, ts, opacity, &clips),
                usvg::Node::Path(path) => self.path(path, ts, opacity, &clips),
                usvg::Node::Image(img) => self.warn(
                    WarningKind::Image,
                    element_name("image", img.id()),
                    "image skipped",
                ),
                usvg::Node::Text(t) => self.warn(
                    WarningKind::Text,
                    element_name("text", t.id()),
                    "text skipped",
                ),
            }
        }
    }

    /// The area a clip path lets through, in user space.
    fn clip_shapes(&mut self, clip: &usvg::ClipPath, ts: Affine) -> Shapes {
        let ts = ts * to_affine(clip.transform());
        let mut contours = Contours::new();
        // Clip paths count towards the limits like drawn paths (a clip can be used by
        // every element, and is flattened for each).
        let mut budget = self.limits.vertices.saturating_sub(self.vertices);
        let start = budget;
        let within = collect_clip_contours(
            clip.root(),
            ts,
            self.tolerance,
            self.bound,
            &mut budget,
            &mut contours,
        );
        self.vertices += start - budget;
        let element = element_name("clipPath", clip.id());
        if within.is_err() {
            self.exceeded.get_or_insert(exceeded(
                "its curves flatten into more points than the limit for a clipart".to_string(),
                Some(element),
                self.limits.vertices,
            ));
            return Shapes::new();
        }
        let points: Vec<Vec<Point>> = contours
            .iter()
            .map(|c| c.iter().map(|q| Point::new(q[0], q[1])).collect())
            .collect();
        let rings: Vec<&[Point]> = points.iter().map(Vec::as_slice).collect();
        if crossings_exceed(&rings, self.limits.crossings) {
            self.exceeded.get_or_insert(exceeded(
                format!(
                    "the clip path crosses itself over {} times",
                    self.limits.crossings
                ),
                Some(element),
                self.limits.crossings,
            ));
            return Shapes::new();
        }
        let mut shapes = contours.simplify_shape(OverlayFillRule::NonZero);
        if let Some(inner) = clip.clip_path() {
            let inner = self.clip_shapes(inner, ts);
            shapes = shapes.overlay(&inner, OverlayRule::Intersect, OverlayFillRule::NonZero);
        }
        shapes
    }

    fn path(&mut self, path: &usvg::Path, ts: Affine, opacity: f64, clips: &[Shapes]) {
        let index = self.element_count;
        self.element_count += 1;
        if !path.is_visible() {
            return;
        }
        if self.exceeded.is_some() {
            return;
        }
        let element = self.unique_element_name(path.id(), index);
        let budget = self.limits.vertices.saturating_sub(self.vertices);
        let flat = flatten(path.data(), ts, self.tolerance, self.bound, budget);
        let flat = match flat {
            Err(Exceeded) => {
                self.exceeded = Some(exceeded(
                    "its curves flatten into more points than the limit for a clipart".to_string(),
                    Some(element),
                    self.limits.vertices,
                ));
                return;
            }
            Ok(f) => f,
        };
        if let Some(subpaths) = &flat {
            self.vertices += subpaths.iter().map(|s| s.points.len()).sum::<usize>();
        }
        let Some(subpaths) = flat else {
            self.warn(
                WarningKind::OutOfRange,
                element,
                "coordinates reach more than 1000 drawing sizes outside the viewBox; skipped",
            );
            return;
        };
        let scale = ts.determinant().abs().sqrt();
        let stroke = path.stroke().map(|s| StrokeStyle {
            color: self.paint_color(s.paint(), f64::from(s.opacity().get()) * opacity, &element),
            width: f64::from(s.width().get()) * scale,
        });

        let Some(fill) = path.fill() else {
            if let Some(style) = stroke {
                self.outline(&element, index, style, subpaths, clips);
            }
            return;
        };
        let rule = match fill.rule() {
            usvg::FillRule::NonZero => FillRule::NonZero,
            usvg::FillRule::EvenOdd => FillRule::EvenOdd,
        };
        let fill = Fill {
            color: self.paint_color(
                fill.paint(),
                f64::from(fill.opacity().get()) * opacity,
                &element,
            ),
            rule,
            from_gradient: !matches!(fill.paint(), usvg::Paint::Color(_)),
        };
        let regions = self.resolve(&element, &subpaths, rule, clips);
        if regions.is_empty() {
            self.warn(
                WarningKind::Degenerate,
                element.clone(),
                "the filled path encloses no area; no part made",
            );
        }
        let many = regions.len() > 1;
        for (k, region) in regions.into_iter().enumerate() {
            let id = if many {
                format!("{element}/{k}")
            } else {
                element.clone()
            };
            self.parts.push(Part {
                id: PartId::new(id),
                element: element.clone(),
                element_index: index,
                paint_index: 0,
                region,
                fill: Some(fill),
                stroke,
            });
        }
    }

    fn outline(
        &mut self,
        element: &str,
        index: usize,
        style: StrokeStyle,
        subpaths: Vec<Subpath>,
        clips: &[Shapes],
    ) {
        let closed: Vec<Subpath> = subpaths
            .iter()
            .filter(|s| s.closed)
            .map(|s| Subpath {
                points: s.points.clone(),
                closed: true,
            })
            .collect();
        let regions = self.resolve(element, &closed, FillRule::NonZero, clips);
        let many = regions.len() > 1;
        for (k, region) in regions.into_iter().enumerate() {
            let id = if many {
                format!("{element}/{k}")
            } else {
                element.to_string()
            };
            self.closed_outlines.push(Part {
                id: PartId::new(id),
                element: element.to_string(),
                element_index: index,
                paint_index: 0,
                region,
                fill: None,
                stroke: Some(style),
            });
        }
        for s in subpaths {
            self.outlines.push(Outline {
                element: element.to_string(),
                element_index: index,
                style,
                points: s.points,
                closed: s.closed,
            });
        }
    }

    /// The connected regions a set of subpaths fills under `rule`, clipped, ordered by the
    /// first subpath that contributes to each (then by the first of its points that does).
    /// The regions a path's subpaths fill; none when the path crosses itself more often
    /// than the limit allows (then `self.exceeded` says so, naming `element`).
    fn resolve(
        &mut self,
        element: &str,
        subpaths: &[Subpath],
        rule: FillRule,
        clips: &[Shapes],
    ) -> Vec<Region> {
        let rings: Vec<&[Point]> = subpaths
            .iter()
            .filter(|s| s.points.len() >= 3)
            .map(|s| s.points.as_slice())
            .collect();
        if crossings_exceed(&rings, self.limits.crossings) {
            self.exceeded = Some(exceeded(
                format!(
                    "the path crosses itself over {} times",
                    self.limits.crossings
                ),
                Some(element.to_string()),
                self.limits.crossings,
            ));
            return Vec::new();
        }
        let contours: Contours = subpaths
            .iter()
            .filter(|s| s.points.len() >= 3)
            .map(|s| s.points.iter().map(|p| [p.x, p.y]).collect())
            .collect();
        if contours.is_empty() {
            return Vec::new();
        }
        let rule = match rule {
            FillRule::NonZero => OverlayFillRule::NonZero,
            FillRule::EvenOdd => OverlayFillRule::EvenOdd,
        };
        let mut shapes = contours.simplify_shape(rule);
        for clip in clips {
            shapes = shapes.overlay(clip, OverlayRule::Intersect, OverlayFillRule::NonZero);
        }
        let min_area = self.size_eps * self.size_eps;
        let mut keyed: Vec<((usize, usize), Region)> = shapes
            .into_iter()
            .filter_map(|shape| shape_to_region(&shape))
            .filter(|r| r.area() > min_area)
            .map(|r| (self.contribution_key(&r, subpaths), r))
            .collect();
        keyed.sort_by_key(|(k, _)| *k);
        keyed.into_iter().map(|(_, r)| r).collect()
    }

    /// `(subpath index, point index)` of the first subpath point that lies on the
    /// region's outline: the first subpath that contributes to the region.
    fn contribution_key(&self, region: &Region, subpaths: &[Subpath]) -> (usize, usize) {
        // i_overlay snaps to a fine integer grid; anything within a few grid steps of the
        // outline is on it.
        let eps = self.size_eps * 1e3 + self.tolerance * 1e-3;
        let bbox = region.bbox().inflate(eps, eps);
        for (j, s) in subpaths.iter().enumerate() {
            let n = s.points.len();
            for i in 0..n {
                let a = s.points[i];
                let b = s.points[(i + 1) % n];
                for p in [a, a.midpoint(b)] {
                    if bbox.contains(p) && region.distance_to_outline(p) <= eps {
                        return (j, i);
                    }
                }
            }
        }
        (usize::MAX, 0)
    }

    fn paint_color(&mut self, paint: &usvg::Paint, opacity: f64, element: &str) -> Rgba {
        let (rgb, stop_alpha) = match paint {
            usvg::Paint::Color(c) => ([c.red, c.green, c.blue].map(f64::from), 1.0),
            usvg::Paint::LinearGradient(g) => average_stops(g.stops()),
            usvg::Paint::RadialGradient(g) => average_stops(g.stops()),
            usvg::Paint::Pattern(_) => {
                self.warn(
                    WarningKind::Pattern,
                    element.to_string(),
                    "pattern paint replaced by mid grey",
                );
                ([128.0; 3], 1.0)
            }
        };
        let to_u8 = |v: f64| v.round().clamp(0.0, 255.0) as u8;
        Rgba::new(
            to_u8(rgb[0]),
            to_u8(rgb[1]),
            to_u8(rgb[2]),
            to_u8(255.0 * opacity * stop_alpha),
        )
    }

    /// The element's id, or `path{N}`; an id already taken by an earlier element (a `use`
    /// copy, a duplicate id) gets `~N` appended so part ids stay unique.
    fn unique_element_name(&mut self, id: &str, index: usize) -> String {
        let base = if id.is_empty() {
            format!("path{index}")
        } else {
            id.to_string()
        };
        let name = if self.used_ids.contains(&base) {
            format!("{base}~{index}")
        } else {
            base
        };
        self.used_ids.push(name.clone());
        name
    }

    fn warn(&mut self, kind: WarningKind, element: String, message: &str) {
        self.warnings.push(Warning {
            kind,
            element,
            message: message.to_string(),
        });
    }
}

fn collect_clip_contours(
    g: &usvg::Group,
    ts: Affine,
    tolerance: f64,
    bound: Rect,
    budget: &mut usize,
    out: &mut Contours,
) -> Result<(), Exceeded> {
    for node in g.children() {
        match node {
            usvg::Node::Path(p) if p.is_visible() => {
                let subpaths = flatten(p.data(), ts, tolerance, bound, *budget)?;
                for s in subpaths.unwrap_or_default() {
                    *budget = budget.saturating_sub(s.points.len());
                    if s.points.len() >= 3 {
                        out.push(s.points.iter().map(|q| [q.x, q.y]).collect());
                    }
                }
            }
            usvg::Node::Group(child) => {
                let ts = ts * to_affine(child.transform());
                collect_clip_contours(child, ts, tolerance, bound, budget, out)?;
            }
            _ => {}
        }
    }
    Ok(())
}

/// An i_overlay shape (outer contour, then holes) as a region.
fn shape_to_region(shape: &Contours) -> Option<Region> {
    let ring = |c: &Vec<[f64; 2]>| Ring::new(c.iter().map(|p| Point::new(p[0], p[1])).collect());
    let (outer, holes) = shape.split_first()?;
    let outer = ring(outer)?;
    let holes = holes.iter().filter_map(ring).collect();
    Some(Region::new(outer, holes))
}

/// The mean colour of a gradient over its offsets in `[0, 1]` (colour held constant before
/// the first stop and after the last), and the mean stop opacity.
fn average_stops(stops: &[usvg::Stop]) -> ([f64; 3], f64) {
    let val = |s: &usvg::Stop| {
        let c = s.color();
        [
            f64::from(c.red),
            f64::from(c.green),
            f64::from(c.blue),
            f64::from(s.opacity().get()),
        ]
    };
    let Some(first) = stops.first() else {
        return ([0.0; 3], 0.0);
    };
    let mut acc = [0.0; 4];
    let mut add = |v: [f64; 4], w: f64| {
        for (a, x) in acc.iter_mut().zip(v) {
            *a += x * w;
        }
    };
    let off = |s: &usvg::Stop| f64::from(s.offset().get()).clamp(0.0, 1.0);
    add(val(first), off(first));
    for w in stops.windows(2) {
        let (a, b) = (&w[0], &w[1]);
        let len = (off(b) - off(a)).max(0.0);
        let (va, vb) = (val(a), val(b));
        add(std::array::from_fn(|i| 0.5 * (va[i] + vb[i])), len);
    }
    let last = stops.last().unwrap_or(first);
    add(val(last), 1.0 - off(last));
    ([acc[0], acc[1], acc[2]], acc[3])
}

/// The path data under `ts`, flattened within `tolerance`.
///
/// `None` when the path reaches outside `bound` (or is not finite): flattening a curve
/// 10^33 units long within a fraction of a unit would never end.
fn flatten(
    data: &usvg::tiny_skia_path::Path,
    ts: Affine,
    tolerance: f64,
    bound: Rect,
    budget: usize,
) -> Result<Option<Vec<Subpath>>, Exceeded> {
    // Every command is at least one point: too many commands fail before any work.
    if data.len() > budget {
        return Err(Exceeded);
    }
    let mut bez = BezPath::new();
    let p = |pt: usvg::tiny_skia_path::Point| kurbo::Point::new(f64::from(pt.x), f64::from(pt.y));
    for seg in data.segments() {
        match seg {
            PathSegment::MoveTo(a) => bez.move_to(p(a)),
            PathSegment::LineTo(a) => bez.line_to(p(a)),
            PathSegment::QuadTo(a, b) => bez.quad_to(p(a), p(b)),
            PathSegment::CubicTo(a, b, c) => bez.curve_to(p(a), p(b), p(c)),
            PathSegment::Close => bez.close_path(),
        }
    }
    bez.apply_affine(ts);
    let reach = bez.control_box();
    let inside = |v: f64, lo: f64, hi: f64| v.is_finite() && v >= lo && v <= hi;
    if !(inside(reach.x0, bound.x0, bound.x1)
        && inside(reach.x1, bound.x0, bound.x1)
        && inside(reach.y0, bound.y0, bound.y1)
        && inside(reach.y1, bound.y0, bound.y1))
    {
        return Ok(None);
    }
    let mut out: Vec<Subpath> = Vec::new();
    let mut points = 0usize;
    // Curves are flattened one at a time so that a path past the budget stops at the
    // curve that passes it (one curve flattens into at most a few thousand points).
    let mut last = kurbo::Point::ZERO;
    for el in bez.elements() {
        if points > budget {
            return Err(Exceeded);
        }
        match *el {
            PathEl::MoveTo(a) => {
                points += 1;
                out.push(Subpath {
                    points: vec![a],
                    closed: false,
                });
                last = a;
            }
            PathEl::LineTo(a) => {
                if let Some(s) = out.last_mut() {
                    points += 1;
                    s.points.push(a);
                }
                last = a;
            }
            PathEl::QuadTo(_, a) | PathEl::CurveTo(_, _, a) => {
                let s = out.last_mut();
                let mut pts = Vec::new();
                kurbo::flatten([PathEl::MoveTo(last), *el], tolerance, |fl| {
                    if let PathEl::LineTo(p) = fl {
                        pts.push(p);
                    }
                });
                if let Some(s) = s {
                    points += pts.len();
                    s.points.extend(pts);
                }
                last = a;
            }
            PathEl::ClosePath => {
                if let Some(s) = out.last_mut() {
                    s.closed = true;
                    last = s.points[0];
                    if s.points.len() > 1 && s.points.first() == s.points.last() {
                        s.points.pop();
                    }
                }
            }
        }
    }
    if points > budget {
        return Err(Exceeded);
    }
    out.retain(|s| s.points.iter().all(|p| p.x.is_finite() && p.y.is_finite()));
    Ok(Some(out))
}

/// A path's flattening passed the vertex budget.
struct Exceeded;

fn to_affine(t: usvg::Transform) -> Affine {
    Affine::new([t.sx, t.ky, t.kx, t.sy, t.tx, t.ty].map(f64::from))
}

fn parse_view_box(s: Option<&str>) -> Option<Rect> {
    let nums: Vec<f64> = s?
        .split(|c: char| c == ',' || c.is_whitespace())
        .filter(|t| !t.is_empty())
        .map(str::parse)
        .collect::<Result<_, _>>()
        .ok()?;
    match nums[..] {
        [x, y, w, h] if w > 0.0 && h > 0.0 && [x, y, w, h].iter().all(|v| v.is_finite()) => {
            Some(Rect::new(x, y, x + w, y + h))
        }
        _ => None,
    }
}

/// The transform from user units (the viewBox) to the viewport, as SVG's
/// `preserveAspectRatio` defines it (default `xMidYMid meet`).
fn viewbox_transform(vb: Rect, width: f64, height: f64, aspect: &str) -> Affine {
    let (sx, sy) = (width / vb.width(), height / vb.height());
    let mut words = aspect.split_whitespace();
    let align = words.next().unwrap_or("xMidYMid");
    let slice = words.next() == Some("slice");
    if align == "none" {
        return Affine::new([sx, 0.0, 0.0, sy, -vb.x0 * sx, -vb.y0 * sy]);
    }
    let s = if slice { sx.max(sy) } else { sx.min(sy) };
    let (w, h) = (vb.width() * s, vb.height() * s);
    let fx = if align.starts_with("xMin") {
        0.0
    } else if align.starts_with("xMax") {
        1.0
    } else {
        0.5
    };
    let fy = if align.ends_with("YMin") {
        0.0
    } else if align.ends_with("YMax") {
        1.0
    } else {
        0.5
    };
    let tx = (width - w) * fx - vb.x0 * s;
    let ty = (height - h) * fy - vb.y0 * s;
    Affine::new([s, 0.0, 0.0, s, tx, ty])
}

/// Largest number an arc of path data may hold. usvg turns arcs into cubics at a fixed
/// tolerance, so an arc 10^33 long takes it minutes and gigabytes (found by fuzzing);
/// up to 10^12 it takes microseconds. Nothing drawable comes near.
const MAX_ARC_VALUE: f64 = 1e12;

/// Refuses path data whose arcs usvg could not convert in reasonable time.
fn check_arcs(doc: &roxmltree::Document) -> Result<(), Error> {
    let with_data = doc
        .descendants()
        .filter(|n| n.is_element() && n.has_attribute("d"));
    for (n, node) in with_data.enumerate() {
        let d = node.attribute("d").unwrap_or("");
        for seg in svgtypes::PathParser::from(d).flatten() {
            if let svgtypes::PathSegment::EllipticalArc { rx, ry, x, y, .. } = seg {
                let too_big = [rx, ry, x, y]
                    .into_iter()
                    .find(|v| v.is_nan() || v.abs() > MAX_ARC_VALUE);
                if let Some(v) = too_big {
                    let tag = node.tag_name().name();
                    let element = match node.attribute("id") {
                        Some(id) => element_name(tag, id),
                        None => format!("<{tag}> #{n} (counting elements with path data)"),
                    };
                    return Err(Error::NotSvg(format!(
                        "{element} has an arc with the value {v:e}, beyond what can be drawn \
                         (at most {MAX_ARC_VALUE:e})"
                    )));
                }
            }
        }
    }
    Ok(())
}

/// Text and foreign objects, which usvg (built without text support) drops silently.
/// Elements nested deeper than usvg follows, or more elements than it keeps: named here
/// with the limit, where usvg would only say "nodes limit reached".
fn check_nesting(doc: &roxmltree::Document) -> Result<(), Error> {
    let max_depth = usvg::Options::default().max_depth as usize;
    // Depth by node id, parents coming first in document order: linear.
    let mut depth_of = vec![0usize; doc.descendants().count() + 1];
    let mut elements = 0usize;
    for node in doc.descendants().filter(|n| n.is_element()) {
        elements += 1;
        if elements > MAX_ELEMENTS {
            return Err(exceeded(
                format!("over {MAX_ELEMENTS} elements"),
                None,
                MAX_ELEMENTS,
            ));
        }
        let parent = node.parent().map_or(0, |p| depth_of[p.id().get_usize()]);
        let depth = parent + 1;
        depth_of[node.id().get_usize()] = depth;
        if depth > max_depth {
            let tag = node.tag_name().name();
            let at = node.attribute("id").map_or_else(
                || format!("<{tag}> (line {})", doc.text_pos_at(node.range().start).row),
                |id| element_name(tag, id),
            );
            return Err(exceeded(
                format!("nested over {max_depth} elements deep"),
                Some(at),
                max_depth,
            ));
        }
    }
    Ok(())
}

/// usvg keeps at most a million nodes.
const MAX_ELEMENTS: usize = 1_000_000;

/// An image href usvg asked to resolve: a `data:` URI (with its MIME type) or another
/// string (a file path or URL).
enum Refused {
    Data(String),
    Other(String),
}

/// usvg's options with an image resolver that opens nothing.
///
/// usvg's default resolver opens any file an `<image>` (or `<feImage>`) names, relative
/// hrefs from the process's working directory: `href="/dev/zero"` would read without end
/// and a FIFO would block forever, and a server would read outside its folder. Images are
/// skipped anyway (a clipart's parts are its paths), so no href is resolved: a file or URL
/// is refused unopened and an embedded `data:` image is dropped undecoded (usvg has only
/// base64-decoded it, within the input's own size). Each is recorded in `refused`.
fn usvg_options(refused: &std::sync::Mutex<Vec<Refused>>) -> usvg::Options<'_> {
    let record = move |r: Refused| {
        refused
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
            .push(r);
    };
    usvg::Options {
        image_href_resolver: usvg::ImageHrefResolver {
            resolve_data: Box::new(move |mime, _data, _| {
                record(Refused::Data(mime.to_string()));
                None
            }),
            resolve_string: Box::new(move |href, _| {
                record(Refused::Other(href.to_string()));
                None
            }),
        },
        ..usvg::Options::default()
    }
}

/// Warnings for the refused images, each naming its element (`<image id="…">` when the
/// document has one with that href).
fn refused_images(doc: &roxmltree::Document, refused: Vec<Refused>) -> Vec<Warning> {
    fn href_of<'a>(n: &roxmltree::Node<'a, '_>) -> Option<&'a str> {
        n.attribute("href")
            .or_else(|| n.attribute(("http://www.w3.org/1999/xlink", "href")))
    }
    let element = |found: Option<roxmltree::Node>, href: &str| match found {
        Some(n) if n.attribute("id").is_some_and(|id| !id.is_empty()) => {
            element_name(n.tag_name().name(), n.attribute("id").unwrap_or(""))
        }
        Some(n) => format!("<{} href=\"{}\">", n.tag_name().name(), shorten(href, 80)),
        None => format!("<image href=\"{}\">", shorten(href, 80)),
    };
    let mut data_images = doc.descendants().filter(|n| {
        n.is_element() && href_of(n).is_some_and(|h| h.trim_start().starts_with("data:"))
    });
    refused
        .into_iter()
        .map(|r| match r {
            Refused::Other(href) => {
                let found = doc
                    .descendants()
                    .find(|n| n.is_element() && href_of(n).map(str::trim) == Some(href.trim()));
                Warning {
                    kind: WarningKind::Image,
                    element: element(found, &href),
                    message: format!(
                        "external image \"{}\" not opened (an SVG never makes ClipFlip read \
                         a file); skipped",
                        shorten(&href, 120)
                    ),
                }
            }
            Refused::Data(mime) => {
                // usvg resolves images in document order.
                let found = data_images.next();
                Warning {
                    kind: WarningKind::Image,
                    element: element(found, "data:…"),
                    message: format!("embedded image ({}) skipped", shorten(&mime, 40)),
                }
            }
        })
        .collect()
}

/// At most `max` characters of `s`, with `…` when cut, and no control characters: hrefs
/// come from the file and are echoed into messages.
fn shorten(s: &str, max: usize) -> String {
    let mut out: String = s
        .chars()
        .take(max)
        .map(|c| if c.is_control() { '?' } else { c })
        .collect();
    if s.chars().count() > max {
        out.push('…');
    }
    out
}

fn scan_unsupported(doc: &roxmltree::Document) -> Vec<Warning> {
    let mut out = Vec::new();
    for (n, node) in doc
        .descendants()
        .filter(|n| n.is_element() && matches!(n.tag_name().name(), "text" | "foreignObject"))
        .enumerate()
    {
        let tag = node.tag_name().name();
        let element = match node.attribute("id") {
            Some(id) => element_name(tag, id),
            None => format!("<{tag}> #{n}"),
        };
        let (kind, message) = if tag == "text" {
            (WarningKind::Text, "text skipped")
        } else {
            (WarningKind::Image, "foreign object skipped")
        };
        out.push(Warning {
            kind,
            element,
            message: message.to_string(),
        });
    }
    out
}

fn element_name(tag: &str, id: &str) -> String {
    if id.is_empty() {
        format!("<{tag}>")
    } else {
        format!("<{tag} id=\"{id}\">")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn view_box_parses_commas_and_rejects_junk() {
        assert_eq!(
            parse_view_box(Some("0,0 36 36")),
            Some(Rect::new(0.0, 0.0, 36.0, 36.0))
        );
        assert_eq!(parse_view_box(Some("0 0 -1 3")), None);
        assert_eq!(parse_view_box(Some("a b c d")), None);
    }

    #[test]
    fn viewbox_transform_meets_in_the_middle() {
        let t = viewbox_transform(Rect::new(0.0, 0.0, 10.0, 20.0), 100.0, 100.0, "");
        let p = t * kurbo::Point::new(10.0, 20.0);
        assert!((p.x - 75.0).abs() < 1e-9 && (p.y - 100.0).abs() < 1e-9);
    }
}
