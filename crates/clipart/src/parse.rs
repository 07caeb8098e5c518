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
    Clipart, Fill, FillRule, Outline, Part, PartId, PartSource, StrokePaint, StrokeRole,
    StrokeStyle, StrokeUse, Warning, WarningKind,
};
use crate::{trace, Error, Limits};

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
pub(crate) struct Subpath {
    pub(crate) points: Vec<Point>,
    pub(crate) closed: bool,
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
            items: Vec::new(),
            outlines: Vec::new(),
            warnings: &mut warnings,
            dashes: 0.0,
            limits: options.limits,
            vertices: 0,
            exceeded: None,
        };
        walker.group(tree.root(), user_from_px, 1.0, &[]);
        if let Some(e) = walker.exceeded.take() {
            return Err(e);
        }
        let (mut parts, strokes, stroke_paint) = walker.finish(view_box);
        let outlines = std::mem::take(&mut walker.outlines);

        if !parts.is_empty() {
            crate::duplicates::drop_hidden_duplicates(&mut parts, &mut warnings);
            for (i, p) in parts.iter_mut().enumerate() {
                p.paint_index = i;
            }
        }
        // Logged before a "no parts" error too: a stroke left out at a limit says why.
        for w in &warnings {
            log::warn!("{w}");
        }
        if parts.is_empty() {
            return Err(Error::NoParts);
        }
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
        Ok(Clipart {
            view_box,
            width,
            height,
            parts,
            outlines,
            strokes,
            stroke_paint,
            warnings,
        })
    }
}

/// The most dashes one element's stroke may be cut into. A dash array of tiny dashes on a
/// long path would otherwise make millions of pieces (tiny-skia itself gives up at a
/// million), each a part; above this the stroke is drawn solid, with a warning.
pub const MAX_DASHES: usize = 1_000;

/// The most dashes all of a clipart's strokes together may be cut into (each dash is a
/// part, and a clipart has at most [`Limits::parts`](crate::Limits) parts by default);
/// past it, further dashed strokes are drawn solid, with a warning.
pub const MAX_CLIPART_DASHES: usize = 1_000;

/// The most vertices one element's flattened stroke outline may have; above this the
/// stroke is left out, with a warning (a hand-drawn icon's whole line layer has a few
/// thousand).
pub const MAX_STROKE_VERTICES: usize = 200_000;

/// One painted element's contribution, in paint order, before the strokes that need
/// every fill to be known are classified.
enum Item {
    /// The parts of a filled path, what its own stroke did, and that stroke's paint when
    /// it is style (another colour than the fill).
    Filled {
        parts: Vec<Part>,
        stroke: Option<StrokeUse>,
        paint: Option<(String, Rgba, Shapes)>,
    },
    /// A stroke-only path.
    Stroke(PendingStroke),
}

struct PendingStroke {
    element: String,
    index: usize,
    style: StrokeStyle,
    /// Per subpath: its flattened centreline and its stroke outline's contours.
    pieces: Vec<(Subpath, Contours)>,
    clips: Vec<Shapes>,
}

struct Walker<'a> {
    tolerance: f64,
    /// Paths reaching outside this box are skipped (see [`flatten`]).
    bound: Rect,
    /// Areas below `size_eps²` are numerical dust.
    size_eps: f64,
    element_count: usize,
    used_ids: Vec<String>,
    items: Vec<Item>,
    outlines: Vec<Outline>,
    warnings: &'a mut Vec<Warning>,
    /// Dashes made so far, against [`MAX_CLIPART_DASHES`].
    dashes: f64,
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
            self.too_many_points("its curves flatten into", element);
            return Shapes::new();
        }
        let points: Vec<Vec<Point>> = contours
            .iter()
            .map(|c| c.iter().map(|q| Point::new(q[0], q[1])).collect())
            .collect();
        let rings: Vec<&[Point]> = points.iter().map(Vec::as_slice).collect();
        if self.tangled(&rings, "the clip path", element) {
            return Shapes::new();
        }
        let mut shapes = contours.simplify_shape(OverlayFillRule::NonZero);
        if let Some(inner) = clip.clip_path() {
            let inner = self.clip_shapes(inner, ts);
            shapes = shapes.overlay(&inner, OverlayRule::Intersect, OverlayFillRule::NonZero);
        }
        shapes
    }

    /// Records that `element` passed the limit on flattened points (the first limit
    /// passed is the one reported: the walk stops there).
    fn too_many_points(&mut self, what: &str, element: String) {
        let message = format!("{what} more points than the limit for a clipart");
        self.exceeded
            .get_or_insert(exceeded(message, Some(element), self.limits.vertices));
    }

    /// Whether `rings` (of `what`, e.g. "the path") cross themselves more often than the
    /// limit allows; if so, records it against `element`.
    fn tangled(&mut self, rings: &[&[Point]], what: &str, element: String) -> bool {
        let limit = self.limits.crossings;
        if !crossings_exceed(rings, limit) {
            return false;
        }
        self.exceeded.get_or_insert(exceeded(
            format!("{what} crosses itself over {limit} times"),
            Some(element),
            limit,
        ));
        true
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
        let flat = match flatten_within(path.data(), ts, self.tolerance, self.bound, budget) {
            Err(Exceeded) => {
                self.too_many_points("its curves flatten into", element);
                return;
            }
            Ok(f) => f,
        };
        if let Some(subpaths) = &flat {
            self.vertices += subpaths.iter().map(|s| s.points.len()).sum::<usize>();
            let rings: Vec<&[Point]> = subpaths
                .iter()
                .filter(|s| s.points.len() >= 3)
                .map(|s| s.points.as_slice())
                .collect();
            // Only a filled path's subpaths go through the fill rule.
            if path.fill().is_some() && self.tangled(&rings, "the path", element.clone()) {
                return;
            }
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
        let stroke = path.stroke().map(|s| {
            let style = StrokeStyle {
                color: self.paint_color(
                    s.paint(),
                    f64::from(s.opacity().get()) * opacity,
                    &element,
                ),
                width: f64::from(s.width().get()) * scale,
            };
            (s, style)
        });
        let pieces = match &stroke {
            Some((s, _)) => self.stroke_pieces(path.data(), s, ts, &subpaths, &element),
            None => Vec::new(),
        };

        let Some(fill) = path.fill() else {
            if let Some((_, style)) = stroke {
                for s in &subpaths {
                    self.outlines.push(Outline {
                        element: element.clone(),
                        element_index: index,
                        style,
                        points: s.points.clone(),
                        closed: s.closed,
                    });
                }
                self.items.push(Item::Stroke(PendingStroke {
                    element,
                    index,
                    style,
                    pieces,
                    clips: clips.to_vec(),
                }));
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
        let fill_shapes = shapes_of(&subpaths, rule);
        let stroke_contours: Contours = pieces.into_iter().flat_map(|(_, c)| c).collect();
        let stroke_shapes = if stroke_contours.is_empty() {
            Shapes::new()
        } else {
            stroke_contours.simplify_shape(OverlayFillRule::NonZero)
        };
        let widened = !stroke_shapes.is_empty();
        let shapes = if widened {
            fill_shapes.overlay(&stroke_shapes, OverlayRule::Union, OverlayFillRule::NonZero)
        } else {
            fill_shapes.clone()
        };
        // Regions are numbered by the fill's subpaths, then the stroke outline's (a
        // widened region's outline runs along the stroke's, outside the fill's).
        let mut key_paths: Vec<&[Point]> = subpaths.iter().map(|s| &s.points[..]).collect();
        let stroke_points: Vec<Vec<Point>> = stroke_contours
            .iter()
            .map(|c| c.iter().map(|p| Point::new(p[0], p[1])).collect())
            .collect();
        key_paths.extend(stroke_points.iter().map(|v| &v[..]));
        let regions = self.regions_of(shapes, clips, &key_paths);
        if regions.is_empty() {
            self.warn(
                WarningKind::Degenerate,
                element.clone(),
                "the filled path encloses no area; no part made",
            );
        }
        // A stroke in the fill's own colour only widens the part; in another colour it is
        // the part's outline style, and its band is painted over the fill as the clipart
        // paints it (under the fill where paint-order puts the stroke first).
        let style = stroke.map(|(_, st)| st);
        let own_outline = style.filter(|st| widened && st.color != fill.color);
        let paint = own_outline.map(|st| {
            let mut band = clip_all(stroke_shapes, clips);
            if path.paint_order() == usvg::PaintOrder::StrokeAndFill {
                let fill = clip_all(fill_shapes, clips);
                band = band.overlay(&fill, OverlayRule::Difference, OverlayFillRule::NonZero);
            }
            (element.clone(), st.color, band)
        });
        let many = regions.len() > 1;
        let parts: Vec<Part> = regions
            .into_iter()
            .enumerate()
            .map(|(k, region)| Part {
                id: PartId::new(if many {
                    format!("{element}/{k}")
                } else {
                    element.clone()
                }),
                element: element.clone(),
                element_index: index,
                paint_index: 0,
                region,
                fill: Some(fill),
                stroke: style,
                source: if widened {
                    PartSource::FillAndStroke
                } else {
                    PartSource::Fill
                },
                outline: own_outline,
            })
            .collect();
        let stroke = style.map(|st| StrokeUse {
            element: element.clone(),
            element_index: index,
            style: st,
            role: if widened {
                StrokeRole::Widens
            } else {
                StrokeRole::Dropped
            },
            parts: if widened {
                parts.iter().map(|p| p.id.clone()).collect()
            } else {
                Vec::new()
            },
        });
        self.items.push(Item::Filled {
            parts,
            stroke,
            paint,
        });
    }

    /// The stroke outline of each subpath of `data` (the element's own coordinates), as
    /// tiny-skia strokes it for resvg: dashed first when the stroke is dashed, then
    /// expanded with the stroke's width, caps, joins and miter limit; flattened in user
    /// space. `centres` are the subpaths flattened (for the dash count). Empty (with a
    /// warning) past [`MAX_STROKE_VERTICES`].
    fn stroke_pieces(
        &mut self,
        data: &usvg::tiny_skia_path::Path,
        stroke: &usvg::Stroke,
        ts: Affine,
        centres: &[Subpath],
        element: &str,
    ) -> Vec<(Subpath, Contours)> {
        let scale = ts.determinant().abs().sqrt();
        if !(scale.is_finite() && scale > 0.0) {
            return Vec::new();
        }
        let mut ts_stroke = stroke.to_tiny_skia();
        if let (Some(array), Some(_)) = (stroke.dasharray(), &ts_stroke.dash) {
            let period: f64 = array.iter().map(|&v| f64::from(v)).sum();
            let length: f64 = centres
                .iter()
                .map(|s| crate::part::polyline_length(&s.points, s.closed))
                .sum::<f64>()
                / scale;
            let dashes = length / period * (array.len() / 2) as f64;
            if !(dashes.is_finite() && dashes <= MAX_DASHES as f64) {
                self.warn(
                    WarningKind::StrokeLimit,
                    element.to_string(),
                    &format!(
                        "the dash pattern would cut the stroke into {dashes:.0} dashes (at \
                         most {MAX_DASHES}); stroked solid"
                    ),
                );
                ts_stroke.dash = None;
            } else if self.dashes + dashes > MAX_CLIPART_DASHES as f64 {
                self.warn(
                    WarningKind::StrokeLimit,
                    element.to_string(),
                    &format!(
                        "the clipart's dashed strokes would make more than \
                         {MAX_CLIPART_DASHES} dashes in all; stroked solid"
                    ),
                );
                ts_stroke.dash = None;
            } else {
                self.dashes += dashes;
            }
        }
        // tiny-skia approximates curves within about a quarter of a unit over the
        // resolution scale: this keeps the offset curves as close as our own flattening.
        let res_scale = (scale / (4.0 * self.tolerance)).clamp(1e-3, 1e6) as f32;
        let mut stroker = usvg::tiny_skia_path::PathStroker::new();
        let mut out = Vec::new();
        let mut vertices = 0usize;
        for piece in split_subpaths(data) {
            let Some(centre) =
                flatten(&piece, ts, self.tolerance, self.bound).and_then(|v| v.into_iter().next())
            else {
                continue;
            };
            let dashed;
            let source = match &ts_stroke.dash {
                Some(dash) => match piece.dash(dash, res_scale) {
                    Some(d) => {
                        dashed = d;
                        &dashed
                    }
                    // Every dash fell on a gap.
                    None => continue,
                },
                None => &piece,
            };
            let Some(outline) = stroker.stroke(source, &ts_stroke, res_scale) else {
                continue;
            };
            let Some(flat) = flatten(&outline, ts, self.tolerance, self.bound) else {
                self.warn(
                    WarningKind::OutOfRange,
                    element.to_string(),
                    "the stroke reaches more than 1000 drawing sizes outside the viewBox; \
                     the stroke is left out",
                );
                return Vec::new();
            };
            let contours: Contours = flat
                .into_iter()
                .filter(|s| s.points.len() >= 3)
                .map(|s| s.points.iter().map(|p| [p.x, p.y]).collect())
                .collect();
            let n = contours.iter().map(Vec::len).sum::<usize>();
            vertices += n;
            self.vertices += n;
            if self.vertices > self.limits.vertices {
                self.too_many_points("its stroke outline has", element.to_string());
                return Vec::new();
            }
            if vertices > MAX_STROKE_VERTICES {
                self.warn(
                    WarningKind::StrokeLimit,
                    element.to_string(),
                    &format!(
                        "the stroke outline has more than {MAX_STROKE_VERTICES} vertices; \
                         the stroke is left out"
                    ),
                );
                return Vec::new();
            }
            out.push((centre, contours));
        }
        out
    }

    /// Turns the items into the clipart's parts, in paint order: classifies every
    /// stroke-only subpath as an outline of the fills it traces or as geometry (see
    /// [`crate::trace`]), gives traced parts their outline style, and cuts the style
    /// strokes' paint by the opaque parts painted over them.
    fn finish(&mut self, view_box: Rect) -> (Vec<Part>, Vec<StrokeUse>, Vec<StrokePaint>) {
        let items = std::mem::take(&mut self.items);
        // The fills every stroke is checked against, by position in `fills`.
        let fills: Vec<&Part> = items
            .iter()
            .filter_map(|it| match it {
                Item::Filled { parts, .. } => Some(parts.iter()),
                Item::Stroke(_) => None,
            })
            .flatten()
            .collect();
        let widest = items
            .iter()
            .filter_map(|it| match it {
                Item::Stroke(p) => Some(p.style.width),
                Item::Filled { .. } => None,
            })
            .fold(0.0, f64::max);
        let extent = fills
            .iter()
            .map(|p| p.region.bbox())
            .fold(view_box, |a, b| a.union(b));
        let index = (widest > 0.0 && !fills.is_empty()).then(|| {
            trace::Boundaries::new(
                fills.iter().enumerate().map(|(i, p)| (i, &p.region)),
                extent,
                trace::NEAR * widest,
            )
        });
        // Per fill: (style, length traced) of every stroke that traced it.
        let mut traced: Vec<Vec<(StrokeStyle, f64)>> = vec![Vec::new(); fills.len()];
        // Per stroke item: which subpaths are outlines, and the fills they traced.
        let mut outline_pieces: Vec<(Vec<bool>, Vec<usize>)> = Vec::new();
        let mut near = Vec::new();
        let strokes: Vec<&PendingStroke> = items
            .iter()
            .filter_map(|it| match it {
                Item::Stroke(p) => Some(p),
                Item::Filled { .. } => None,
            })
            .collect();
        for p in &strokes {
            let mut flags = Vec::with_capacity(p.pieces.len());
            let mut touched = Vec::new();
            for (centre, _) in &p.pieces {
                let Some(index) = &index else {
                    flags.push(false);
                    continue;
                };
                let (is_outline, hits) =
                    trace::trace(index, centre, p.style.width, |_| true, &mut near);
                if is_outline {
                    for (f, len) in hits {
                        if !touched.contains(&f) {
                            touched.push(f);
                        }
                        add_length(&mut traced[f], p.style, len);
                    }
                }
                flags.push(is_outline);
            }
            outline_pieces.push((flags, touched));
        }
        // Then a stroke that traces no fill may trace a rod painted over it: the dark rim
        // of a coloured stroke drawn on the same centreline (OpenMoji draws coloured
        // strokes over a black line layer so), or the outline of a stroke drawn over it.
        // It is that rod's outline style. Only rods painted later count, and only those
        // that stay rods (checked from the last painted down), so no two strokes make
        // each other vanish.
        let mut rod_traced: Vec<Vec<(StrokeStyle, f64)>> = vec![Vec::new(); strokes.len()];
        let mut rods_touched: Vec<Vec<usize>> = vec![Vec::new(); strokes.len()];
        let candidates: Vec<(usize, usize, Vec<Region>)> = strokes
            .iter()
            .enumerate()
            .flat_map(|(k, p)| {
                let flags = &outline_pieces[k].0;
                p.pieces
                    .iter()
                    .enumerate()
                    .filter(move |(j, _)| !flags[*j])
                    .map(move |(j, (_, contours))| {
                        let regions = contours
                            .simplify_shape(OverlayFillRule::NonZero)
                            .iter()
                            .filter_map(shape_to_region)
                            .collect();
                        (k, j, regions)
                    })
            })
            .collect();
        if candidates.len() >= 2 {
            let extent = candidates
                .iter()
                .flat_map(|c| c.2.iter().map(Region::bbox))
                .fold(extent, |a, b| a.union(b));
            let index = trace::Boundaries::new(
                candidates
                    .iter()
                    .enumerate()
                    .flat_map(|(c, (_, _, rs))| rs.iter().map(move |r| (c, r))),
                extent,
                trace::NEAR * widest,
            );
            let mut stays = vec![true; candidates.len()];
            for c in (0..candidates.len()).rev() {
                let (k, j, _) = candidates[c];
                let p = strokes[k];
                let later = |o: usize| stays[o] && candidates[o].0 > k;
                let (is_outline, hits) =
                    trace::trace(&index, &p.pieces[j].0, p.style.width, later, &mut near);
                if is_outline {
                    stays[c] = false;
                    outline_pieces[k].0[j] = true;
                    for (o, len) in hits {
                        let rod = candidates[o].0;
                        // Under a rod on the same centreline, only what reaches beyond
                        // the rod shows: a rim of half the difference of the widths
                        // each side, which an outline that much wider draws (none when
                        // the rod is as wide: the stroke is hidden).
                        let rim = p.style.width - strokes[rod].style.width;
                        if rim > 0.05 * p.style.width {
                            let style = StrokeStyle {
                                color: p.style.color,
                                width: rim,
                            };
                            add_length(&mut rod_traced[rod], style, len);
                        }
                        if !rods_touched[k].contains(&rod) {
                            rods_touched[k].push(rod);
                        }
                    }
                }
            }
        }
        // The outline style a traced fill takes (its own stroke's first).
        let traced_style: Vec<Option<StrokeStyle>> = fills
            .iter()
            .zip(&traced)
            .map(|(p, t)| {
                let perimeter = p.region.perimeter();
                t.iter()
                    .filter(|(_, len)| *len >= trace::OUTLINED_SHARE * perimeter)
                    .max_by(|a, b| a.1.total_cmp(&b.1))
                    .map(|(s, _)| *s)
            })
            .collect();
        drop(fills);

        let mut parts: Vec<Part> = Vec::new();
        let mut uses: Vec<StrokeUse> = Vec::new();
        // Paint with the number of parts painted before it.
        let mut paints: Vec<(usize, String, Rgba, Shapes)> = Vec::new();
        let mut fill_no = 0;
        // Final part index of each fill.
        let mut fill_part: Vec<usize> = Vec::new();
        // (use index, fills the stroke traced).
        let mut outline_of: Vec<(usize, Vec<usize>)> = Vec::new();
        let mut flags = outline_pieces.into_iter();
        // Per stroke item: the parts it made.
        let mut stroke_parts: Vec<Vec<usize>> = Vec::new();
        // (use index, stroke items whose rods it traced).
        let mut rod_outline_of: Vec<(usize, Vec<usize>)> = Vec::new();
        let mut stroke_no = 0;
        for it in items {
            match it {
                Item::Filled {
                    parts: ps,
                    stroke,
                    paint,
                } => {
                    for mut p in ps {
                        if p.outline.is_none() {
                            p.outline = traced_style[fill_no];
                        }
                        fill_no += 1;
                        fill_part.push(parts.len());
                        parts.push(p);
                    }
                    if let Some((e, c, shapes)) = paint {
                        paints.push((parts.len(), e, c, shapes));
                    }
                    uses.extend(stroke);
                }
                Item::Stroke(p) => {
                    let k = stroke_no;
                    stroke_no += 1;
                    stroke_parts.push(Vec::new());
                    let (flags, touched) = flags.next().unwrap_or_default();
                    let (mut rods, mut lines) = (Contours::new(), Contours::new());
                    for ((_, contours), is_outline) in p.pieces.into_iter().zip(&flags) {
                        if *is_outline {
                            lines.extend(contours);
                        } else {
                            rods.extend(contours);
                        }
                    }
                    if !lines.is_empty() {
                        let shapes =
                            clip_all(lines.simplify_shape(OverlayFillRule::NonZero), &p.clips);
                        paints.push((parts.len(), p.element.clone(), p.style.color, shapes));
                        uses.push(StrokeUse {
                            element: p.element.clone(),
                            element_index: p.index,
                            style: p.style,
                            role: StrokeRole::Outline,
                            parts: Vec::new(),
                        });
                        outline_of.push((uses.len() - 1, touched));
                        rod_outline_of.push((uses.len() - 1, std::mem::take(&mut rods_touched[k])));
                    }
                    let key: Vec<Vec<Point>> = rods
                        .iter()
                        .map(|c| c.iter().map(|q| Point::new(q[0], q[1])).collect())
                        .collect();
                    let key: Vec<&[Point]> = key.iter().map(|v| &v[..]).collect();
                    let regions = if rods.is_empty() {
                        Vec::new()
                    } else {
                        let shapes = rods.simplify_shape(OverlayFillRule::NonZero);
                        self.regions_of(shapes, &p.clips, &key)
                    };
                    if regions.is_empty() && lines.is_empty() {
                        uses.push(StrokeUse {
                            element: p.element.clone(),
                            element_index: p.index,
                            style: p.style,
                            role: StrokeRole::Dropped,
                            parts: Vec::new(),
                        });
                        continue;
                    }
                    if regions.is_empty() {
                        continue;
                    }
                    let many = regions.len() > 1;
                    let first = parts.len();
                    // The stroke that traces these rods along enough of their outline.
                    let perimeter: f64 = regions.iter().map(Region::perimeter).sum();
                    let outline = rod_traced[k]
                        .iter()
                        .filter(|(_, len)| *len >= trace::OUTLINED_SHARE * perimeter)
                        .max_by(|a, b| a.1.total_cmp(&b.1))
                        .map(|(s, _)| *s);
                    for (n, region) in regions.into_iter().enumerate() {
                        stroke_parts[k].push(parts.len());
                        parts.push(Part {
                            id: PartId::new(if many {
                                format!("{}/{n}", p.element)
                            } else {
                                p.element.clone()
                            }),
                            element: p.element.clone(),
                            element_index: p.index,
                            paint_index: 0,
                            region,
                            fill: Some(Fill {
                                color: p.style.color,
                                rule: FillRule::NonZero,
                                from_gradient: false,
                            }),
                            stroke: Some(p.style),
                            source: PartSource::Stroke,
                            outline,
                        });
                    }
                    uses.push(StrokeUse {
                        element: p.element,
                        element_index: p.index,
                        style: p.style,
                        role: StrokeRole::Part,
                        parts: parts[first..].iter().map(|q| q.id.clone()).collect(),
                    });
                }
            }
        }
        for (i, p) in parts.iter_mut().enumerate() {
            p.paint_index = i;
        }
        // Which parts each outline layer is the outline style of: those it traced that
        // took its style.
        for (u, touched) in outline_of {
            let style = uses[u].style;
            let mut list: Vec<usize> = touched
                .into_iter()
                .map(|f| fill_part[f])
                .filter(|&i| parts[i].outline == Some(style))
                .collect();
            if let Some((_, rods)) = rod_outline_of.iter().find(|(v, _)| *v == u) {
                list.extend(
                    rods.iter()
                        .flat_map(|&k| stroke_parts[k].iter().copied())
                        .filter(|&i| parts[i].outline.is_some_and(|o| o.color == style.color)),
                );
            }
            list.sort_unstable();
            list.dedup();
            uses[u].parts = list.into_iter().map(|i| parts[i].id.clone()).collect();
        }
        let min_area = self.size_eps * self.size_eps;
        let stroke_paint = paints
            .into_iter()
            .filter_map(|(before, element, color, shapes)| {
                let shapes = cut_by_later(shapes, &parts[before..]);
                let regions: Vec<Region> = shapes
                    .iter()
                    .filter_map(shape_to_region)
                    .filter(|r| r.area() > min_area)
                    .collect();
                (!regions.is_empty()).then_some(StrokePaint {
                    element,
                    color,
                    regions,
                })
            })
            .collect();
        (parts, uses, stroke_paint)
    }

    /// The connected regions of `shapes`, clipped, ordered by the first of `key_paths`
    /// that contributes to each (then by the first of its points that does).
    fn regions_of(&self, shapes: Shapes, clips: &[Shapes], key_paths: &[&[Point]]) -> Vec<Region> {
        let shapes = clip_all(shapes, clips);
        let min_area = self.size_eps * self.size_eps;
        let mut keyed: Vec<((usize, usize), Region)> = shapes
            .into_iter()
            .filter_map(|shape| shape_to_region(&shape))
            .filter(|r| r.area() > min_area)
            .map(|r| (self.contribution_key(&r, key_paths), r))
            .collect();
        keyed.sort_by_key(|(k, _)| *k);
        keyed.into_iter().map(|(_, r)| r).collect()
    }

    /// `(subpath index, point index)` of the first subpath point that lies on the
    /// region's outline: the first subpath that contributes to the region.
    fn contribution_key(&self, region: &Region, subpaths: &[&[Point]]) -> (usize, usize) {
        // i_overlay snaps to a fine integer grid; anything within a few grid steps of the
        // outline is on it.
        let eps = self.size_eps * 1e3 + self.tolerance * 1e-3;
        let bbox = region.bbox().inflate(eps, eps);
        for (j, s) in subpaths.iter().enumerate() {
            let n = s.len();
            for i in 0..n {
                let a = s[i];
                let b = s[(i + 1) % n];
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

/// Adds `len` to the length traced in `style`.
fn add_length(t: &mut Vec<(StrokeStyle, f64)>, style: StrokeStyle, len: f64) {
    match t.iter_mut().find(|(s, _)| *s == style) {
        Some(x) => x.1 += len,
        None => t.push((style, len)),
    }
}

/// The shapes `subpaths` fill under `rule` (subpaths of fewer than three points fill
/// nothing).
fn shapes_of(subpaths: &[Subpath], rule: FillRule) -> Shapes {
    let contours: Contours = subpaths
        .iter()
        .filter(|s| s.points.len() >= 3)
        .map(|s| s.points.iter().map(|p| [p.x, p.y]).collect())
        .collect();
    if contours.is_empty() {
        return Shapes::new();
    }
    let rule = match rule {
        FillRule::NonZero => OverlayFillRule::NonZero,
        FillRule::EvenOdd => OverlayFillRule::EvenOdd,
    };
    contours.simplify_shape(rule)
}

fn clip_all(mut shapes: Shapes, clips: &[Shapes]) -> Shapes {
    for clip in clips {
        if shapes.is_empty() {
            break;
        }
        shapes = shapes.overlay(clip, OverlayRule::Intersect, OverlayFillRule::NonZero);
    }
    shapes
}

/// `shapes` less the opaque parts among `later` (painted over them) whose boxes meet
/// theirs: what of a style stroke the clipart shows.
fn cut_by_later(shapes: Shapes, later: &[Part]) -> Shapes {
    if shapes.is_empty() {
        return shapes;
    }
    let mut b = [
        f64::INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NEG_INFINITY,
    ];
    for p in shapes.iter().flatten().flatten() {
        b = [
            b[0].min(p[0]),
            b[1].min(p[1]),
            b[2].max(p[0]),
            b[3].max(p[1]),
        ];
    }
    let bbox = Rect::new(b[0], b[1], b[2], b[3]);
    let cover: Contours = later
        .iter()
        .filter(|p| p.fill.is_some_and(|f| f.color.a == 255))
        .filter(|p| p.region.bbox().overlaps(bbox))
        .flat_map(|p| {
            p.region
                .rings()
                .map(|r| r.points().iter().map(|q| [q.x, q.y]).collect::<Vec<_>>())
                .collect::<Vec<_>>()
        })
        .collect();
    if cover.is_empty() {
        return shapes;
    }
    shapes.overlay(&cover, OverlayRule::Difference, OverlayFillRule::NonZero)
}

/// Each subpath of `data` as a path of its own (tiny-skia dashes and strokes whole paths;
/// a subpath at a time lets each be classified on its own, and dashing restarts at every
/// subpath either way).
fn split_subpaths(data: &usvg::tiny_skia_path::Path) -> Vec<usvg::tiny_skia_path::Path> {
    let mut out = Vec::new();
    let mut pb = usvg::tiny_skia_path::PathBuilder::new();
    for seg in data.segments() {
        match seg {
            PathSegment::MoveTo(a) => {
                if let Some(p) = std::mem::take(&mut pb).finish() {
                    out.push(p);
                }
                pb.move_to(a.x, a.y);
            }
            PathSegment::LineTo(a) => pb.line_to(a.x, a.y),
            PathSegment::QuadTo(a, b) => pb.quad_to(a.x, a.y, b.x, b.y),
            PathSegment::CubicTo(a, b, c) => pb.cubic_to(a.x, a.y, b.x, b.y, c.x, c.y),
            PathSegment::Close => pb.close(),
        }
    }
    if let Some(p) = pb.finish() {
        out.push(p);
    }
    out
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
                let subpaths = flatten_within(p.data(), ts, tolerance, bound, *budget)?;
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
) -> Option<Vec<Subpath>> {
    flatten_within(data, ts, tolerance, bound, usize::MAX)
        .ok()
        .flatten()
}

/// As [`flatten`], stopping with [`Exceeded`] past `budget` points.
fn flatten_within(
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
