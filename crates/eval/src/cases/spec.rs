//! Case specifications and what they generate.

use std::fmt::Write as _;

use clipflip_geom::{Frame, Point, Region, Ring, View};
use clipflip_structure::{Annotations, PartAnnotation};

use super::noisy::{noisy_guide, NoisyGuideOptions};
use crate::assembly::Assembly;
use crate::extrude::extrude_region;
use crate::Error;

/// Segments per quarter of a rounded corner and per full ellipse in the truth meshes,
/// as in the public cases.
const CORNER_SEGMENTS: usize = 12;
const ELLIPSE_SEGMENTS: usize = 48;

/// A filled shape in SVG user space.
#[derive(Clone, Debug, PartialEq)]
pub enum Shape {
    /// A rectangle with corner radius `r` (0 for sharp corners).
    Rect {
        x: f64,
        y: f64,
        w: f64,
        h: f64,
        r: f64,
    },
    Ellipse {
        cx: f64,
        cy: f64,
        rx: f64,
        ry: f64,
    },
    Polygon(Vec<[f64; 2]>),
    /// An outer shape with one hole (written as a two-subpath `path`, `evenodd`).
    Holed(Box<Shape>, Box<Shape>),
}

impl Shape {
    pub fn rect(x: f64, y: f64, w: f64, h: f64) -> Shape {
        Shape::Rect { x, y, w, h, r: 0.0 }
    }

    pub fn round_rect(x: f64, y: f64, w: f64, h: f64, r: f64) -> Shape {
        Shape::Rect { x, y, w, h, r }
    }

    pub fn ellipse(cx: f64, cy: f64, rx: f64, ry: f64) -> Shape {
        Shape::Ellipse { cx, cy, rx, ry }
    }

    pub fn circle(cx: f64, cy: f64, r: f64) -> Shape {
        Shape::Ellipse {
            cx,
            cy,
            rx: r,
            ry: r,
        }
    }

    pub fn polygon(points: &[[f64; 2]]) -> Shape {
        Shape::Polygon(points.to_vec())
    }

    pub fn holed(outer: Shape, hole: Shape) -> Shape {
        Shape::Holed(Box::new(outer), Box::new(hole))
    }

    /// The outline the truth is built from, clockwise on screen.
    fn outline(&self) -> Vec<[f64; 2]> {
        match *self {
            Shape::Rect { x, y, w, h, r } if r <= 0.0 => {
                vec![[x, y], [x + w, y], [x + w, y + h], [x, y + h]]
            }
            Shape::Rect { x, y, w, h, r } => {
                let r = r.min(w / 2.0).min(h / 2.0);
                // Corner centres and the angle each quarter starts at (y down).
                let corners = [
                    ([x + w - r, y + r], -90.0f64),
                    ([x + w - r, y + h - r], 0.0),
                    ([x + r, y + h - r], 90.0),
                    ([x + r, y + r], 180.0),
                ];
                let mut pts = Vec::new();
                for (c, a0) in corners {
                    for k in 0..=CORNER_SEGMENTS {
                        let a = (a0 + 90.0 * k as f64 / CORNER_SEGMENTS as f64).to_radians();
                        pts.push([c[0] + r * a.cos(), c[1] + r * a.sin()]);
                    }
                }
                pts
            }
            Shape::Ellipse { cx, cy, rx, ry } => (0..ELLIPSE_SEGMENTS)
                .map(|k| {
                    let a = std::f64::consts::TAU * k as f64 / ELLIPSE_SEGMENTS as f64;
                    [cx + rx * a.cos(), cy + ry * a.sin()]
                })
                .collect(),
            Shape::Polygon(ref p) => p.clone(),
            Shape::Holed(ref outer, _) => outer.outline(),
        }
    }

    /// The region the truth is built from.
    pub fn region(&self) -> Region {
        let ring = |pts: Vec<[f64; 2]>| {
            Ring::new(pts.into_iter().map(|p| Point::new(p[0], p[1])).collect())
                .expect("catalogue shapes have at least three corners")
        };
        match self {
            Shape::Holed(outer, hole) => {
                Region::new(ring(outer.outline()), vec![ring(hole.outline())])
            }
            s => Region::new(ring(s.outline()), Vec::new()),
        }
    }

    /// Path data, in coordinates mapped by `f`.
    fn path_data(&self, f: &dyn Fn([f64; 2]) -> [f64; 2], s: f64) -> String {
        match *self {
            Shape::Ellipse { cx, cy, rx, ry } => {
                let a = f([cx - rx, cy]);
                let (rx, ry) = (rx / s, ry / s);
                format!(
                    "M{} {}a{} {} 0 1 0 {} 0a{} {} 0 1 0 {} 0z",
                    n(a[0]),
                    n(a[1]),
                    n(rx),
                    n(ry),
                    n(2.0 * rx),
                    n(rx),
                    n(ry),
                    n(-2.0 * rx)
                )
            }
            Shape::Rect { r, .. } if r > 0.0 => {
                let Shape::Rect { x, y, w, h, r } = *self else {
                    unreachable!()
                };
                let r = r.min(w / 2.0).min(h / 2.0);
                let p = |x: f64, y: f64| {
                    let q = f([x, y]);
                    format!("{} {}", n(q[0]), n(q[1]))
                };
                let rs = n(r / s);
                format!(
                    "M{}L{}A{rs} {rs} 0 0 1 {}L{}A{rs} {rs} 0 0 1 {}L{}A{rs} {rs} 0 0 1 {}L{}A{rs} {rs} 0 0 1 {}Z",
                    p(x + r, y), p(x + w - r, y), p(x + w, y + r), p(x + w, y + h - r),
                    p(x + w - r, y + h), p(x + r, y + h), p(x, y + h - r), p(x, y + r), p(x + r, y)
                )
            }
            Shape::Holed(ref outer, ref hole) => {
                format!("{} {}", outer.path_data(f, s), hole.path_data(f, s))
            }
            _ => {
                let pts: Vec<String> = self
                    .outline()
                    .into_iter()
                    .map(|p| {
                        let q = f(p);
                        format!("{} {}", n(q[0]), n(q[1]))
                    })
                    .collect();
                format!("M{}Z", pts.join("L"))
            }
        }
    }
}

/// A map of SVG points (into a group's frame).
type MapPoint = dyn Fn([f64; 2]) -> [f64; 2];

/// How a part's element is written in the SVG.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Element {
    /// The shape's own element: `rect`, `ellipse` (`circle` when round), `polygon`.
    Native,
    /// A `path` (with arcs for ellipses and rounded corners).
    Path,
}

/// The group a part's element sits in; its coordinates are written in the group's frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Group {
    None,
    Translate(f64, f64),
    Scale(f64),
}

/// One part of a case.
#[derive(Clone, Debug, PartialEq)]
pub struct PartSpec {
    pub id: &'static str,
    pub fill: &'static str,
    pub shape: Shape,
    pub element: Element,
    pub group: Group,
    /// The depth range `[w0, w1]` of each copy along the view axis (w towards the
    /// viewer), front to back.
    pub copies: Vec<[f64; 2]>,
}

impl PartSpec {
    /// A part with one copy over `[w0, w1]`, written natively outside any group.
    pub fn new(id: &'static str, fill: &'static str, shape: Shape, w0: f64, w1: f64) -> PartSpec {
        PartSpec {
            id,
            fill,
            shape,
            element: Element::Native,
            group: Group::None,
            copies: vec![[w0, w1]],
        }
    }

    /// More copies, each `[w0, w1]`, front to back after the first.
    pub fn copy(mut self, w0: f64, w1: f64) -> PartSpec {
        self.copies.push([w0, w1]);
        self
    }

    pub fn path(mut self) -> PartSpec {
        self.element = Element::Path;
        self
    }

    pub fn translate(mut self, dx: f64, dy: f64) -> PartSpec {
        self.group = Group::Translate(dx, dy);
        self
    }

    pub fn scale(mut self, s: f64) -> PartSpec {
        self.group = Group::Scale(s);
        self
    }

    /// The front face of the front-most copy: what the paint order sorts by.
    pub fn front(&self) -> f64 {
        self.copies
            .iter()
            .map(|c| c[1])
            .fold(f64::NEG_INFINITY, f64::max)
    }

    fn instance_ids(&self) -> Vec<String> {
        if self.copies.len() == 1 {
            vec![self.id.to_string()]
        } else {
            (0..self.copies.len())
                .map(|k| format!("{}@{k}", self.id))
                .collect()
        }
    }

    /// The SVG element, in its group.
    fn svg(&self) -> String {
        let (f, s): (Box<MapPoint>, f64) = match self.group {
            Group::None => (Box::new(|p| p), 1.0),
            Group::Translate(dx, dy) => (Box::new(move |p: [f64; 2]| [p[0] - dx, p[1] - dy]), 1.0),
            Group::Scale(k) => (Box::new(move |p: [f64; 2]| [p[0] / k, p[1] / k]), k),
        };
        let id = self.id;
        let fill = self.fill;
        let el = match (&self.shape, self.element) {
            (Shape::Rect { x, y, w, h, r }, Element::Native) => {
                let q = f([*x, *y]);
                let rx = if *r > 0.0 {
                    format!(" rx=\"{}\"", n(r / s))
                } else {
                    String::new()
                };
                format!(
                    "<rect id=\"{id}\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"{rx} fill=\"{fill}\"/>",
                    n(q[0]), n(q[1]), n(w / s), n(h / s)
                )
            }
            (Shape::Ellipse { cx, cy, rx, ry }, Element::Native) => {
                let c = f([*cx, *cy]);
                if rx == ry {
                    format!(
                        "<circle id=\"{id}\" cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"{fill}\"/>",
                        n(c[0]),
                        n(c[1]),
                        n(rx / s)
                    )
                } else {
                    format!(
                        "<ellipse id=\"{id}\" cx=\"{}\" cy=\"{}\" rx=\"{}\" ry=\"{}\" fill=\"{fill}\"/>",
                        n(c[0]), n(c[1]), n(rx / s), n(ry / s)
                    )
                }
            }
            (Shape::Polygon(pts), Element::Native) => {
                let pts: Vec<String> = pts
                    .iter()
                    .map(|&p| {
                        let q = f(p);
                        format!("{},{}", n(q[0]), n(q[1]))
                    })
                    .collect();
                format!(
                    "<polygon id=\"{id}\" fill=\"{fill}\" points=\"{}\"/>",
                    pts.join(" ")
                )
            }
            (shape @ Shape::Holed(..), _) => format!(
                "<path id=\"{id}\" fill=\"{fill}\" fill-rule=\"evenodd\" d=\"{}\"/>",
                shape.path_data(&*f, s)
            ),
            (shape, _) => format!(
                "<path id=\"{id}\" fill=\"{fill}\" d=\"{}\"/>",
                shape.path_data(&*f, s)
            ),
        };
        match self.group {
            Group::None => el,
            Group::Translate(dx, dy) => {
                format!("<g transform=\"translate({} {})\">{el}</g>", n(dx), n(dy))
            }
            Group::Scale(k) => format!("<g transform=\"scale({})\">{el}</g>", n(k)),
        }
    }
}

/// A number as short as it can be written exactly enough (at most 4 decimals).
fn n(v: f64) -> String {
    let s = format!("{:.4}", v);
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" {
        "0".into()
    } else {
        s.to_string()
    }
}

/// One generated case.
#[derive(Clone, Debug, PartialEq)]
pub struct CaseSpec {
    /// Folder name: `<object>_<view>`.
    pub name: &'static str,
    /// furniture, vehicle, building or appliance.
    pub category: &'static str,
    pub view: View,
    pub parts: Vec<PartSpec>,
    /// What a user would annotate beyond the copies (which come from the parts):
    /// equal thickness, equal depth, explicit order pairs.
    pub same_thickness: Vec<Vec<&'static str>>,
    pub same_depth: Vec<Vec<&'static str>>,
    pub in_front: Vec<[&'static str; 2]>,
}

/// The files of one case, as text.
#[derive(Clone, Debug, PartialEq)]
pub struct CaseFiles {
    pub clipart_svg: String,
    pub annotations_json: String,
    /// Also `guide_exact.obj`: a perfect guide is the truth itself.
    pub truth_obj: String,
    pub guide_noisy_ply: String,
    pub instances: usize,
}

impl CaseSpec {
    /// The parts in paint order: back to front by the depth of their front face (ties
    /// keep the catalogue's order, as a person layering the drawing would).
    pub fn paint_order(&self) -> Vec<&PartSpec> {
        let mut parts: Vec<&PartSpec> = self.parts.iter().collect();
        parts.sort_by(|a, b| a.front().total_cmp(&b.front()));
        parts
    }

    /// The truth in the world frame: one solid per instance, parts in catalogue order.
    pub fn truth(&self) -> Result<Assembly, Error> {
        let frame = Frame::new(self.view, 0.0);
        let mut a = Assembly::default();
        for p in &self.parts {
            let region = p.shape.region();
            for (id, c) in p.instance_ids().iter().zip(&p.copies) {
                extrude_region(&mut a, id, &region, c[0], c[1], &frame)?;
            }
        }
        Ok(a)
    }

    pub fn annotations(&self) -> Annotations {
        let own = |v: &[&str]| v.iter().map(|s| s.to_string()).collect::<Vec<_>>();
        Annotations {
            version: 1,
            view: Some(self.view.name().to_string()),
            parts: self
                .parts
                .iter()
                .filter(|p| p.copies.len() > 1)
                .map(|p| {
                    (
                        p.id.to_string(),
                        PartAnnotation {
                            copies: Some(p.copies.len() as i64),
                            ..Default::default()
                        },
                    )
                })
                .collect(),
            same_thickness: self.same_thickness.iter().map(|g| own(g)).collect(),
            same_depth: self.same_depth.iter().map(|g| own(g)).collect(),
            in_front: self
                .in_front
                .iter()
                .map(|[a, b]| [a.to_string(), b.to_string()])
                .collect(),
            ..Default::default()
        }
    }

    pub fn svg(&self) -> String {
        let mut s =
            String::from("<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 100 100\">\n");
        for p in self.paint_order() {
            let _ = writeln!(s, "  {}", p.svg());
        }
        s.push_str("</svg>\n");
        s
    }

    /// A seed derived from the name (FNV-1a), so each case's noise is its own and fixed.
    pub fn seed(&self) -> u64 {
        self.name.bytes().fold(0xcbf2_9ce4_8422_2325, |h, b| {
            (h ^ u64::from(b)).wrapping_mul(0x100_0000_01b3)
        })
    }

    pub fn instances(&self) -> usize {
        self.parts.iter().map(|p| p.copies.len()).sum()
    }
}

/// Generates every file of a case.
pub fn generate(spec: &CaseSpec) -> Result<CaseFiles, Error> {
    let truth = spec.truth()?;
    let guide = noisy_guide(&truth, &NoisyGuideOptions::default(), spec.seed());
    Ok(CaseFiles {
        clipart_svg: spec.svg(),
        annotations_json: spec.annotations().to_json(),
        truth_obj: truth.to_obj(),
        guide_noisy_ply: guide,
        instances: spec.instances(),
    })
}

/// `index.json` for these cases, in the public benchmark's format.
pub fn index_json(specs: &[CaseSpec]) -> String {
    let entries: Vec<serde_json::Value> = specs
        .iter()
        .map(|s| serde_json::json!({ "name": s.name, "view": s.view.name(), "instances": s.instances() }))
        .collect();
    serde_json::to_string_pretty(&entries).expect("plain JSON")
}
