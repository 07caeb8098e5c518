//! Drawing an object as clipart from one camera, with its truth.
//!
//! The way a person draws clipart of a 3D object, and what the truth records:
//! 1. Every part is projected ([`Solid::project`]) and the drawing is framed on the
//!    canvas with a margin. Parts that come out smaller than a hair (a panel seen edge on)
//!    are not drawn.
//! 2. Parts whose outlines coincide in this view and share a colour are *one* element
//!    standing for several instances (the "multiple objects" of the paper: a side-drawn
//!    car's wheel, a front-drawn chair's leg), instances listed front to back.
//! 3. Elements are painted back to front by the depth of their front face (ties: the
//!    larger first), and an element the later paint hides (all but a sliver) is not
//!    drawn at all.
//! 4. Shading is laid on some elements right after them ([`crate::shading`]): shadow
//!    bands, highlights, glints, reflections on glass, the darker and lighter faces of a
//!    three-quarter view; and, on some drawings, a shadow on the ground under the object.
//! 5. Some drawings get a black line layer over the fills, as OpenMoji draws.
//!
//! The truth of each element is its index in paint order, its role and, for geometry,
//! every instance's slab along the view axis in the drawing's own units with the depth
//! extent of the drawn object centred on 0.

use clipflip_geom::{Rgba, Rng};

use crate::camera::Camera;
use crate::object::Object;
use crate::order::{self, Surface};
use crate::palette::Mat;
use crate::plane::Shape2;
use crate::shading;
use crate::solid::{Projected, Solid};
use crate::svg;
use crate::truth::{ElementRole, ElementTruth, Slab, Truth};

/// Share of the drawn area above which an element is one of the object's main masses,
/// whose extent along the view axis is the object's depth.
const MAJOR: f64 = 0.05;

/// How one drawing is drawn. [`Style::random`] draws the mix the training set uses.
#[derive(Clone, Debug, PartialEq)]
pub struct Style {
    /// The viewBox side: the drawing is `0 0 canvas canvas`.
    pub canvas: f64,
    /// Margin around the object, as a fraction of the canvas.
    pub margin: f64,
    /// A black line layer over the fills (OpenMoji).
    pub outlines: bool,
    /// Probability that an element large enough gets shading (0: flat clipart).
    pub shading: f64,
    /// Faces turned away get their own tone in three-quarter views.
    pub side_tones: bool,
    /// A shadow ellipse on the ground under the object.
    pub ground_shadow: bool,
    /// Elements carry ids (the part names), as the benchmark's cliparts do.
    pub ids: bool,
    /// Details (parts drawn within earlier ones) smaller than this share of the drawing's
    /// square (its longer side squared) are left out: simple clipart draws the main
    /// masses only.
    pub min_part: f64,
}

impl Default for Style {
    fn default() -> Style {
        Style {
            canvas: 100.0,
            margin: 0.06,
            outlines: false,
            shading: 0.0,
            side_tones: true,
            ground_shadow: false,
            ids: true,
            min_part: 0.0,
        }
    }
}

impl Style {
    /// A random style: canvas sizes of real sets (36 Twemoji, 72 OpenMoji, 100, 128,
    /// 512), a quarter with line layers, a third flat, the rest shaded to various degrees.
    pub fn random(rng: &mut Rng) -> Style {
        let canvas = [36.0, 36.0, 72.0, 72.0, 100.0, 128.0, 512.0][rng.below(7)];
        let shading = if rng.unit() < 0.35 {
            0.0
        } else {
            rng.range(0.15, 0.6)
        };
        Style {
            canvas,
            margin: rng.range(0.0, 0.12),
            outlines: rng.unit() < 0.25,
            shading,
            side_tones: rng.unit() < 0.75,
            ground_shadow: rng.unit() < 0.08,
            ids: rng.unit() < 0.3,
            min_part: [0.0, 0.0, 0.0, 0.004, 0.015, 0.04][rng.below(6)],
        }
    }
}

/// A drawn element, in SVG user units.
#[derive(Clone, Debug)]
pub(crate) struct Element {
    pub outline: Projected,
    pub shape: Shape2,
    pub area: f64,
    pub fill: Rgba,
    pub role: ElementRole,
    pub what: String,
    /// Geometry: `[w0, w1]` of each instance, front to back.
    pub instances: Vec<[f64; 2]>,
    pub round: bool,
    /// Geometry: the object parts of its instances, in the order of `instances`.
    pub parts: Vec<usize>,
    pub mat: Option<Mat>,
    /// Geometry: the part of its outline no later geometry covers (what the line layer
    /// strokes), once the paint order is known.
    pub visible: Option<Shape2>,
}

/// How the camera's image was put on the canvas: SVG `(x, y) = scale · image + translate`,
/// and the view-frame depth `w = scale · depth − centre` (the drawn object's depth extent
/// centred on 0).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Framing {
    pub scale: f64,
    pub translate: [f64; 2],
    pub centre: f64,
}

/// One generated clipart and its truth.
#[derive(Clone, Debug, PartialEq)]
pub struct Drawing {
    pub svg: String,
    pub truth: Truth,
    pub framing: Framing,
    /// For each object part, the instance id of the element drawing it (`id`, or `id@k`
    /// for copy k), `None` where it is hidden: the names of a truth model that matches
    /// the drawing.
    pub part_elements: Vec<Option<String>>,
}

/// Draws `object` from `camera` in `style`; `seed` drives the shading and is recorded as
/// the object's seed in the truth.
pub fn draw(object: &Object, camera: &Camera, style: &Style, seed: u64) -> Drawing {
    let mut rng = Rng::new(seed ^ 0x5eed_d2a3_0000_0000 ^ hash_camera(camera));
    let canvas = style.canvas;

    // 1. Project and frame.
    let projected: Vec<(Projected, f64, f64)> = object
        .parts
        .iter()
        .map(|p| p.solid.project(camera))
        .collect();
    let mut bb = [f64::INFINITY, f64::INFINITY, -f64::INFINITY, -f64::INFINITY];
    for (p, _, _) in &projected {
        let s = p.shape();
        if s.area() <= 0.0 {
            continue;
        }
        let b = s.bbox();
        bb = [
            bb[0].min(b[0]),
            bb[1].min(b[1]),
            bb[2].max(b[2]),
            bb[3].max(b[3]),
        ];
    }
    let extent = (bb[2] - bb[0]).max(bb[3] - bb[1]);
    let scale = if extent.is_finite() && extent > 0.0 {
        canvas * (1.0 - 2.0 * style.margin) / extent
    } else {
        1.0
    };
    let t = [
        0.5 * canvas - scale * 0.5 * (bb[0] + bb[2]),
        0.5 * canvas - scale * 0.5 * (bb[1] + bb[3]),
    ];
    let min_area = (0.01 * canvas).powi(2);
    let min_width = 0.006 * canvas;
    let mut elements: Vec<Element> = Vec::new();
    for (i, ((p, w0, w1), part)) in projected.iter().zip(&object.parts).enumerate() {
        let outline = p.scaled(scale, t);
        let shape = outline.shape();
        let area = shape.area();
        if area < min_area || 2.0 * area / shape.perimeter().max(1e-12) < min_width {
            continue;
        }
        elements.push(Element {
            outline,
            shape,
            area,
            fill: object.palette.color(part.mat),
            role: ElementRole::Geometry,
            what: part.name.clone(),
            instances: vec![[scale * w0, scale * w1]],
            round: part.solid.is_round_in(camera),
            parts: vec![i],
            mat: Some(part.mat),
            visible: None,
        });
    }

    // 2. Coinciding copies become one element.
    let elements = merge_copies(elements, canvas);

    // 3. Paint order and what stays hidden.
    let mut elements = elements;
    elements.sort_by(|a, b| {
        let fa = a.instances[0][1];
        let fb = b.instances[0][1];
        fa.total_cmp(&fb)
            .then(b.area.total_cmp(&a.area))
            .then(a.parts.cmp(&b.parts))
    });
    // Where outlines overlap, the surfaces decide (a window on the face of a box seen
    // from three quarters is in front of the box though the box's corner is nearer).
    let surfaces: Vec<Surface> = elements
        .iter()
        .map(|e| Surface::new(object, &e.parts, camera, scale, t))
        .collect();
    let mut relations = Vec::new();
    for i in 0..elements.len() {
        for j in i + 1..elements.len() {
            let tol = 1e-3 * elements[i].area.min(elements[j].area);
            match order::in_front(
                &elements[i].shape,
                &surfaces[i],
                &elements[j].shape,
                &surfaces[j],
                tol,
            ) {
                Some(true) => relations.push((i, j)),
                Some(false) => relations.push((j, i)),
                None => {}
            }
        }
    }
    let sequence = order::topological(elements.len(), &relations);
    let mut slots: Vec<Option<Element>> = elements.into_iter().map(Some).collect();
    let mut elements: Vec<Element> = sequence
        .iter()
        .map(|&k| slots[k].take().expect("each element once"))
        .collect();
    let mut keep = vec![true; elements.len()];
    if style.min_part > 0.0 {
        let small = style.min_part * (canvas * (1.0 - 2.0 * style.margin)).powi(2);
        let mut earlier = Shape2::default();
        for (k, e) in elements.iter().enumerate() {
            if e.area < small && e.shape.difference(&earlier).area() < 0.1 * e.area {
                keep[k] = false;
                continue;
            }
            earlier = earlier.union(&e.shape);
        }
    }
    let mut later = Shape2::default();
    for k in (0..elements.len()).rev() {
        if !keep[k] {
            continue;
        }
        let e = &mut elements[k];
        let visible = e.shape.difference(&later);
        let va = visible.area();
        if va < 0.03 * e.area || va < (0.008 * canvas).powi(2) {
            keep[k] = false;
            continue;
        }
        later = later.union(&e.shape);
        e.visible = Some(visible);
    }
    let geometry: Vec<Element> = elements
        .into_iter()
        .zip(keep)
        .filter_map(|(e, k)| k.then_some(e))
        .collect();

    // Depth extent of the drawn object: of its main masses, the elements covering at
    // least [`MAJOR`] of the drawn area, so that a door knob or a mirror standing out of
    // a body does not set the object's depth (details stand out of it a little).
    let total: f64 = geometry.iter().map(|e| e.area).sum();
    let extent = |major: bool| {
        geometry
            .iter()
            .filter(|e| !major || e.area >= MAJOR * total)
            .flat_map(|e| e.instances.iter())
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), w| {
                (lo.min(w[0]), hi.max(w[1]))
            })
    };
    let (lo, hi) = match extent(true) {
        (lo, hi) if lo.is_finite() && hi > lo => (lo, hi),
        _ => extent(false),
    };
    let centre = if lo.is_finite() { 0.5 * (lo + hi) } else { 0.0 };

    // 4. Shading after its element.
    let mut painted: Vec<Element> = Vec::new();
    if style.ground_shadow && camera.view != clipflip_geom::View::Top && !geometry.is_empty() {
        if let Some(g) = shading::ground(&geometry, canvas, &mut rng) {
            painted.push(g);
        }
    }
    for e in geometry {
        let extra = shading::shade(&e, object, camera, style, scale, t, &mut rng);
        painted.push(e);
        painted.extend(extra);
    }

    // 5. Written, with the truth.
    let mut truth = Vec::with_capacity(painted.len());
    let mut used: Vec<String> = Vec::new();
    let mut ids = Vec::with_capacity(painted.len());
    for (index, e) in painted.iter().enumerate() {
        let id = style.ids.then(|| {
            let base = if e.role == ElementRole::Geometry {
                e.what.clone()
            } else {
                format!("{}_{index}", e.what)
            };
            let mut id = base.clone();
            let mut k = 2;
            while used.contains(&id) {
                id = format!("{base}_{k}");
                k += 1;
            }
            used.push(id.clone());
            id
        });
        ids.push(id.clone());
        truth.push(ElementTruth {
            index,
            id,
            role: e.role,
            what: e.what.clone(),
            instances: e
                .instances
                .iter()
                .map(|w| Slab {
                    z: 0.5 * (w[0] + w[1]) - centre,
                    d: w[1] - w[0],
                })
                .collect(),
            round: e.round,
        });
    }
    let svg = svg::write(&painted, &ids, style);
    let mut part_elements = vec![None; object.parts.len()];
    for (e, t) in painted.iter().zip(&truth) {
        let id = t.id.clone().unwrap_or_else(|| format!("path{}", t.index));
        for (k, &p) in e.parts.iter().enumerate() {
            part_elements[p] = Some(if e.parts.len() > 1 {
                format!("{id}@{k}")
            } else {
                id.clone()
            });
        }
    }
    Drawing {
        svg,
        framing: Framing {
            scale,
            translate: t,
            centre,
        },
        part_elements,
        truth: Truth {
            category: object.category.to_string(),
            group: object.group.to_string(),
            seed,
            camera: camera.spec(),
            canvas,
            depth: if lo.is_finite() { hi - lo } else { 0.0 },
            elements: truth,
        },
    }
}

/// Elements of one colour whose outlines coincide (within 1 % of the canvas at the box
/// and 3 % of the area between them) become one element with several instances.
fn merge_copies(elements: Vec<Element>, canvas: f64) -> Vec<Element> {
    let tol = 0.01 * canvas;
    let mut out: Vec<Element> = Vec::new();
    'next: for e in elements {
        let b = e.shape.bbox();
        for o in out.iter_mut() {
            if o.fill != e.fill || (o.area - e.area).abs() > 0.03 * o.area {
                continue;
            }
            let ob = o.shape.bbox();
            if (0..4).any(|k| (ob[k] - b[k]).abs() > tol) {
                continue;
            }
            if o.shape.xor(&e.shape).area() > 0.03 * o.area {
                continue;
            }
            let mut both: Vec<([f64; 2], usize)> = o
                .instances
                .iter()
                .copied()
                .zip(o.parts.iter().copied())
                .chain(e.instances.iter().copied().zip(e.parts.iter().copied()))
                .collect();
            both.sort_by(|a, b| b.0[1].total_cmp(&a.0[1]).then(a.1.cmp(&b.1)));
            o.instances = both.iter().map(|x| x.0).collect();
            o.parts = both.iter().map(|x| x.1).collect();
            o.round |= e.round;
            continue 'next;
        }
        out.push(e);
    }
    out
}

fn hash_camera(c: &Camera) -> u64 {
    let v = c.view as u64;
    v.wrapping_mul(0x9e37_79b9_7f4a_7c15)
        ^ c.turn.to_bits().rotate_left(17)
        ^ c.raise.to_bits().rotate_left(41)
}

/// The solid of an element's front-most instance, when it was made from parts.
pub(crate) fn part_solid<'a>(object: &'a Object, e: &Element) -> Option<&'a Solid> {
    e.parts.first().map(|&i| &object.parts[i].solid)
}
