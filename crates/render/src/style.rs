use clipflip_clipart::{Clipart, PartId, StrokeStyle};
use clipflip_geom::{Point, Region, Rgba, Ring};
use clipflip_model::Model;
use clipflip_structure::{Role, Structure};
use i_overlay::core::fill_rule::FillRule;
use i_overlay::core::overlay_rule::OverlayRule;
use i_overlay::float::single::SingleFloatOverlay;
use serde::{Deserialize, Serialize};

/// What a scaffold takes from the clipart besides the model: its outline styles, its
/// style strokes as painted and its shading parts.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Style {
    /// Stroke of the silhouette and crease edges of every part without an entry in
    /// `part_outlines`; `None` draws none. [`Style::from_clipart`] leaves it `None`: a
    /// clipart's outlines are per part.
    pub outline: Option<StrokeStyle>,
    /// Per part, the stroke of its visible edges in every view but the input view
    /// ([`clipflip_clipart::Part::outline`]: its own stroke, or the line layer that
    /// traces it).
    #[serde(default)]
    pub part_outlines: Vec<(PartId, StrokeStyle)>,
    /// The clipart's style strokes as it paints them ([`Clipart::stroke_paint`]), drawn
    /// over the parts in the input view instead of the parts' outlines there: in the view
    /// the clipart was drawn from the model's visible edges are the clipart's own
    /// boundaries, and these shapes are the clipart's own strokes along them (where a line
    /// layer leaves a boundary unstroked, or strokes inside a part, so does this).
    #[serde(default)]
    pub strokes: Vec<StrokeShape>,
    /// Shading parts laid back onto the front caps they sit on.
    pub decals: Vec<Decal>,
}

/// A style stroke as the clipart paints it, SVG user units.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct StrokeShape {
    /// The element it comes from.
    pub element: String,
    pub regions: Vec<Region>,
    pub color: Rgba,
}

/// A shading part (role `shading`), or the piece of it over one host part.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Decal {
    /// The shading part.
    pub part: PartId,
    /// The instance whose front cap it lies on (the front-most copy of the host part).
    pub host: String,
    /// The shading region clipped to the host's region, SVG user units.
    pub regions: Vec<Region>,
    pub color: Rgba,
}

impl Style {
    /// The outline stroke of the instances of `part` outside the input view.
    pub fn outline_of(&self, part: &PartId) -> Option<StrokeStyle> {
        self.part_outlines
            .iter()
            .find(|(p, _)| p == part)
            .map(|(_, s)| *s)
            .or(self.outline)
    }

    /// The clipart's outline style and its shading parts, each split over the parts it
    /// covers: a piece goes to the geometry part painted last before it under that piece
    /// (the cap it was drawn on), on that part's front-most instance.
    pub fn from_clipart(clipart: &Clipart, structure: &Structure, model: &Model) -> Style {
        let mut decals = Vec::new();
        for (si, sp) in structure.parts.iter().enumerate() {
            if sp.role != Role::Shading {
                continue;
            }
            let part = &clipart.parts[si];
            let Some(fill) = part.fill else { continue };
            let mut rest = vec![contours_of(&part.region)];
            for hi in (0..si).rev() {
                if rest.is_empty() {
                    break;
                }
                let hs = &structure.parts[hi];
                if hs.role != Role::Geometry || hs.copies == 0 {
                    continue;
                }
                let host_id = &structure.instances[hs.first_instance].id;
                if model.instance(host_id).is_none() {
                    continue;
                }
                let host = contours_of(&clipart.parts[hi].region);
                let on: Vec<Vec<Vec<[f64; 2]>>> =
                    rest.overlay(&host, OverlayRule::Intersect, FillRule::NonZero);
                let regions: Vec<Region> = on.iter().filter_map(|s| region_of(s)).collect();
                if regions.iter().map(Region::area).sum::<f64>() <= 1e-12 {
                    continue;
                }
                rest = rest.overlay(&host, OverlayRule::Difference, FillRule::NonZero);
                decals.push(Decal {
                    part: part.id.clone(),
                    host: host_id.clone(),
                    regions,
                    color: fill.color,
                });
            }
        }
        // Outlines of the parts in the model: a shading or ignored part has none.
        let part_outlines = clipart
            .parts
            .iter()
            .zip(&structure.parts)
            .filter(|(_, sp)| sp.role == Role::Geometry)
            .filter_map(|(p, _)| p.outline.map(|o| (p.id.clone(), o)))
            .collect();
        let strokes = clipart
            .stroke_paint
            .iter()
            .map(|s| StrokeShape {
                element: s.element.clone(),
                regions: s.regions.clone(),
                color: s.color,
            })
            .collect();
        Style {
            outline: None,
            part_outlines,
            strokes,
            decals,
        }
    }
}

fn contours_of(r: &Region) -> Vec<Vec<[f64; 2]>> {
    r.rings()
        .map(|ring| ring.points().iter().map(|p| [p.x, p.y]).collect())
        .collect()
}

fn region_of(shape: &[Vec<[f64; 2]>]) -> Option<Region> {
    let ring = |c: &Vec<[f64; 2]>| Ring::new(c.iter().map(|p| Point::new(p[0], p[1])).collect());
    let (outer, holes) = shape.split_first()?;
    Some(Region::new(
        ring(outer)?,
        holes.iter().filter_map(ring).collect(),
    ))
}

/// How the raster scaffold is made.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Raster {
    /// The exact visible regions of the vector scaffold, filled with analytic
    /// anti-aliasing (tiny-skia): the PNG shows exactly what the SVG shows, and when both
    /// are rendered ([`crate::render`]) the visibility is computed once.
    #[default]
    Vector,
    /// An adaptively supersampled z-buffer, independent of the vector output's visibility
    /// computation (it checks it: the two agree on ≥ 99% of pixels, see
    /// `tests/agreement.rs`). Translucent parts show what is behind them, as in the vector
    /// output.
    ZBuffer,
}

/// Options of a render.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RenderOptions {
    /// Raster size: pixels on the longer side; default 512. Views other than the input
    /// view are also this many CSS pixels on the longer side in SVG (the input view's SVG
    /// keeps the clipart's own size).
    pub size: u32,
    /// Space around the model in views other than the input view, as a fraction of the
    /// model's larger projected side; default 0.06.
    pub margin: f64,
    /// Draw outlines (when the style has outline strokes) and, in the input view, the
    /// clipart's style strokes; default true.
    pub outlines: bool,
    /// Lay shading parts onto their caps; default true.
    pub shading: bool,
    /// How the PNG is made; default [`Raster::Vector`].
    #[serde(default)]
    pub raster: Raster,
    /// Anti-aliasing of [`Raster::ZBuffer`]: `samples × samples` depth samples per pixel;
    /// default 4.
    pub samples: u32,
    /// Walls meeting at more than this angle (degrees) get an outline between them;
    /// default 30, so flattened curves stay smooth.
    pub crease_angle_deg: f64,
    /// Instances to highlight (indices into `Model::instances`): tinted red and outlined
    /// in red, for step views. Default none.
    pub highlight: Vec<usize>,
}

impl Default for RenderOptions {
    fn default() -> RenderOptions {
        RenderOptions {
            size: 512,
            margin: 0.06,
            outlines: true,
            shading: true,
            raster: Raster::default(),
            samples: 4,
            crease_angle_deg: 30.0,
            highlight: Vec::new(),
        }
    }
}

/// The red of step highlights.
pub const HIGHLIGHT: Rgba = Rgba::rgb(230, 30, 30);
