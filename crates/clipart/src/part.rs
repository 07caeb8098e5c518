use std::fmt;

use clipflip_geom::{Point, Rect, Region, Rgba};
use serde::{Deserialize, Serialize};

/// A clipart: its size, its parts in paint order, its outlines and what was skipped.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Clipart {
    /// The SVG's viewBox in user units (the whole viewport when there is none).
    pub view_box: Rect,
    /// The viewport size in pixels (`width`/`height`, else the viewBox size).
    pub width: f64,
    pub height: f64,
    /// Every part, in paint order: `parts[i].paint_index == i`, so later parts paint over
    /// earlier ones (the default depth order between overlapping parts).
    pub parts: Vec<Part>,
    /// Stroke-only paths, one entry per subpath, in paint order (their centrelines,
    /// whatever their strokes became).
    pub outlines: Vec<Outline>,
    /// What every stroke became: parts (rods), a widening of its own fill, or the outline
    /// style of the parts it traces; in paint order.
    #[serde(default)]
    pub strokes: Vec<StrokeUse>,
    /// The strokes that are style rather than geometry (outline layers, a fill's own
    /// stroke in another colour) as the clipart paints them: each the stroke's outline
    /// less the opaque parts painted over it, so that drawn over the parts in the input
    /// view they paint like the clipart.
    #[serde(default)]
    pub stroke_paint: Vec<StrokePaint>,
    /// Elements and effects that were skipped or approximated, each named.
    pub warnings: Vec<Warning>,
}

impl Clipart {
    /// The part with this id.
    pub fn part(&self, id: &str) -> Option<&Part> {
        self.parts.iter().find(|p| p.id.as_str() == id)
    }

    /// The outline style of the clipart: the stroke that covers the greatest length among
    /// its outlines and its filled parts' own strokes, if it has any.
    pub fn outline_style(&self) -> Option<StrokeStyle> {
        let mut tally: Vec<(StrokeStyle, f64)> = Vec::new();
        let mut add = |s: StrokeStyle, len: f64| match tally.iter_mut().find(|(t, _)| *t == s) {
            Some((_, l)) => *l += len,
            None => tally.push((s, len)),
        };
        for o in &self.outlines {
            add(o.style, polyline_length(&o.points, o.closed));
        }
        for p in &self.parts {
            if let Some(s) = p.stroke {
                add(s, p.region.perimeter());
            }
        }
        tally
            .into_iter()
            .max_by(|a, b| a.1.total_cmp(&b.1))
            .map(|(s, _)| s)
    }

    /// The clipart's colours, most used (by area) first: fills, then outline colours.
    pub fn palette(&self) -> Vec<Rgba> {
        let mut tally: Vec<(Rgba, f64)> = Vec::new();
        let mut add = |c: Rgba, w: f64| match tally.iter_mut().find(|(t, _)| *t == c) {
            Some((_, x)) => *x += w,
            None => tally.push((c, w)),
        };
        for p in &self.parts {
            if let Some(f) = p.fill {
                add(f.color, p.region.area());
            }
        }
        tally.sort_by(|a, b| b.1.total_cmp(&a.1));
        let mut colors: Vec<Rgba> = tally.into_iter().map(|(c, _)| c).collect();
        for o in self.outlines.iter().map(|o| o.style.color) {
            if !colors.contains(&o) {
                colors.push(o);
            }
        }
        colors
    }

    /// The bounding box of every part.
    pub fn parts_bbox(&self) -> Rect {
        self.parts
            .iter()
            .map(|p| p.region.bbox())
            .reduce(|a, b| a.union(b))
            .unwrap_or(Rect::ZERO)
    }
}

pub(crate) fn polyline_length(points: &[Point], closed: bool) -> f64 {
    let open: f64 = points.windows(2).map(|w| (w[1] - w[0]).hypot()).sum();
    match (closed, points.first(), points.last()) {
        (true, Some(a), Some(b)) => open + (*a - *b).hypot(),
        _ => open,
    }
}

/// The id of a part.
///
/// The element's `id` if it has one, else `path{N}` with `N` the element's 0-based index
/// among the clipart's path elements in paint order (every shape element counts, filled
/// or not, as usvg's tree holds them: elements that draw nothing at all, such as a
/// `fill="none"` path without stroke, are not in it and do not count). When one element
/// yields several connected regions, `/k` is appended, `k` from 0, numbering the regions
/// by the position in the path data of the first subpath that contributes to each. An id
/// used by an earlier element (a second `use` of a shape) gets `~N` appended, so ids are
/// unique.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(transparent)]
pub struct PartId(String);

impl PartId {
    pub fn new(id: impl Into<String>) -> PartId {
        PartId(id.into())
    }

    pub fn as_str(&self) -> &str {
        &self.0
    }
}

impl fmt::Display for PartId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl AsRef<str> for PartId {
    fn as_ref(&self) -> &str {
        &self.0
    }
}

/// One filled, connected region of the clipart.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Part {
    pub id: PartId,
    /// The element it comes from: its `id`, else `path{N}`.
    pub element: String,
    /// `N`: the element's index among the path elements, in paint order.
    pub element_index: usize,
    /// Position in the clipart's paint order of parts (0 is painted first, at the back).
    pub paint_index: usize,
    /// The region in SVG user units, holes included.
    pub region: Region,
    /// The fill; a rod ([`PartSource::Stroke`]) is filled with its stroke's paint.
    pub fill: Option<Fill>,
    /// The element's own stroke, if it is stroked too (for a rod: the stroke it is).
    pub stroke: Option<StrokeStyle>,
    /// What the part was made from.
    #[serde(default)]
    pub source: PartSource,
    /// The stroke its visible edges are drawn with in the scaffold: its own stroke when
    /// that differs from its fill, else the outline layer that traces it; `None` draws
    /// no outline.
    #[serde(default)]
    pub outline: Option<StrokeStyle>,
}

/// What a part was made from.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PartSource {
    /// A filled path's fill.
    #[default]
    Fill,
    /// A filled path's fill widened by its own stroke's outline.
    FillAndStroke,
    /// A stroke that traces no fill, by its stroke outline: a rod (a lamp's pole, a
    /// fender, a spoke), or a hoop when the stroke is closed.
    Stroke,
}

impl PartSource {
    /// `fill`, `fill+stroke` or `stroke`, as `clipflip parts` shows it.
    pub fn name(self) -> &'static str {
        match self {
            PartSource::Fill => "fill",
            PartSource::FillAndStroke => "fill+stroke",
            PartSource::Stroke => "stroke",
        }
    }
}

/// What one stroke (of one element; an element whose subpaths went different ways has
/// one entry per way) became.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct StrokeUse {
    /// The element: its `id`, else `path{N}`.
    pub element: String,
    pub element_index: usize,
    pub style: StrokeStyle,
    pub role: StrokeRole,
    /// The parts it made (`Part`), widened (`Widens`) or outlines (`Outline`).
    pub parts: Vec<PartId>,
}

/// See [`StrokeUse`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StrokeRole {
    /// Geometry of its own: the parts are its stroke outline.
    Part,
    /// A filled path's own stroke: it widens the path's parts (and, in another colour
    /// than the fill, is their outline style).
    Widens,
    /// It traces the boundaries of other fills (a line layer): their outline style.
    Outline,
    /// Left out (see the clipart's warnings).
    Dropped,
}

impl StrokeRole {
    pub fn name(self) -> &'static str {
        match self {
            StrokeRole::Part => "part",
            StrokeRole::Widens => "widens",
            StrokeRole::Outline => "outline",
            StrokeRole::Dropped => "dropped",
        }
    }
}

/// A stroke drawn as style, as the clipart paints it (see [`Clipart::stroke_paint`]).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct StrokePaint {
    pub element: String,
    pub color: Rgba,
    /// SVG user units.
    pub regions: Vec<Region>,
}

/// How a part is filled.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Fill {
    /// The colour; alpha is the fill opacity times the opacity of the element and every
    /// group around it.
    pub color: Rgba,
    /// The fill rule the region was resolved with.
    pub rule: FillRule,
    /// The colour is the average of a gradient's stops (or a pattern's stand-in).
    pub from_gradient: bool,
}

/// SVG fill rule.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum FillRule {
    NonZero,
    EvenOdd,
}

/// A stroke's colour and width (width in user units, scaled by the element's transform).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct StrokeStyle {
    pub color: Rgba,
    pub width: f64,
}

/// One subpath of a stroke-only path, flattened.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Outline {
    /// The element it comes from: its `id`, else `path{N}`.
    pub element: String,
    pub element_index: usize,
    pub style: StrokeStyle,
    pub points: Vec<Point>,
    /// The subpath was closed (`Z`).
    pub closed: bool,
}

/// Something in the SVG that ClipFlip skipped or approximated.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Warning {
    pub kind: WarningKind,
    /// The element: `<tag id="…">`, or `<tag>` #n when it has no id.
    pub element: String,
    pub message: String,
}

impl fmt::Display for Warning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.element, self.message)
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum WarningKind {
    Text,
    Image,
    Filter,
    Mask,
    Pattern,
    /// An element whose fill resolved to nothing (zero area).
    Degenerate,
    /// An element whose coordinates reach absurdly far outside the viewBox.
    OutOfRange,
    /// A part drawn exactly under an identical, opaque later part: never seen.
    Hidden,
    /// A stroke beyond a limit (dash count, outline vertices), drawn simpler or left out.
    StrokeLimit,
}
