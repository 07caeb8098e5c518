//! A model seen from one camera: its front-facing planar faces, triangles and candidate
//! outline edges in image coordinates, shared by the vector and the raster renderer.

use std::collections::HashMap;

use clipflip_clipart::StrokeStyle;
use clipflip_geom::{Frame, Point, Rect, Rgba, P3, V3};
use clipflip_model::{FaceKind, Model, Tone};

use crate::style::{Raster, RenderOptions, Style};
use crate::Camera;

/// A closed polygon in image coordinates.
pub(crate) type Contour = Vec<[f64; 2]>;

/// Where the image lies: a rectangle of image coordinates (x right, y down, SVG user
/// units) shown in a viewport of `width × height` (CSS pixels for SVG).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Viewport {
    pub view_box: Rect,
    pub width: f64,
    pub height: f64,
}

impl Viewport {
    /// The affine map image coordinates → pixels of an image `pw × ph`, fitting the
    /// view box centred with one scale (SVG's `xMidYMid meet`): `(scale, dx, dy)`.
    pub fn to_pixels(&self, pw: u32, ph: u32) -> (f64, f64, f64) {
        let vb = self.view_box;
        let s = (f64::from(pw) / vb.width()).min(f64::from(ph) / vb.height());
        let dx = 0.5 * (f64::from(pw) - vb.width() * s) - vb.x0 * s;
        let dy = 0.5 * (f64::from(ph) - vb.height() * s) - vb.y0 * s;
        (s, dx, dy)
    }

    /// The raster size for `size` pixels on the longer side.
    pub fn pixel_size(&self, size: u32) -> (u32, u32) {
        let k = f64::from(size) / self.width.max(self.height);
        (
            ((self.width * k).round() as u32).max(1),
            ((self.height * k).round() as u32).max(1),
        )
    }
}

/// A surface: one cap or one wall of one instance; the unit of colour.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Surface {
    /// Index into `Model::instances`.
    pub instance: usize,
    pub tone: Tone,
    pub color: Rgba,
    /// Tie-break between coplanar surfaces of different instances: the later-painted
    /// part wins, as in the clipart.
    pub prio: usize,
}

/// A front-facing planar face.
#[derive(Clone, Debug)]
pub(crate) struct Face {
    pub surface: u32,
    /// Outer ring(s) with positive shoelace area in image coordinates, holes negative.
    pub contours: Vec<Contour>,
    /// Depth `a x + b y + c` over the image.
    pub plane: [f64; 3],
    pub bbox: [f64; 4],
}

/// A front-facing triangle: image x, y and depth per corner.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Tri {
    pub p: [[f64; 3]; 3],
    pub surface: u32,
}

/// A silhouette or crease edge whose visible parts get outlined.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Edge {
    pub a: [f64; 3],
    pub b: [f64; 3],
    /// The two surfaces that meet along it.
    pub adj: [u32; 2],
    pub instance: usize,
}

/// A shading part laid onto its host's front cap.
#[derive(Clone, Debug)]
pub(crate) struct DecalFace {
    /// The host's front cap surface.
    pub host: u32,
    pub instance: usize,
    pub contours: Vec<Contour>,
    pub color: Rgba,
}

pub(crate) struct Scene {
    pub viewport: Viewport,
    pub surfaces: Vec<Surface>,
    pub faces: Vec<Face>,
    /// Only for a scene made for the z-buffer ([`Raster::ZBuffer`]): the vector path
    /// works on `faces`.
    pub tris: Vec<Tri>,
    pub edges: Vec<Edge>,
    pub decals: Vec<DecalFace>,
    /// Depth tolerance (user units): faces closer than this are tied.
    pub eps: f64,
    /// Highlighted instances (model indices).
    pub highlight: Vec<bool>,
    /// Per instance, its depth range `[back, front]` along the clipart's view axis (the
    /// axis every part is extruded along).
    pub slab: Vec<[f64; 2]>,
    /// How much the camera looks along that axis: the component, towards the viewer of
    /// the clipart, of the direction towards the camera.
    pub toward_w: f64,
    /// Per instance, whether its faces hide what lies behind them. A translucent part
    /// (fill opacity below 1) shows what is behind it, as in the clipart: it hides only
    /// the rest of its own slab, so that it reads as one translucent layer.
    pub opaque: Vec<bool>,
    /// Per instance, the stroke of its visible outline edges in this view (`None`: no
    /// outline; in the input view a part outlined by the clipart's strokes has none, the
    /// strokes themselves are drawn).
    pub outline: Vec<Option<StrokeStyle>>,
    /// The input view only: the clipart's style strokes as it paints them, in image
    /// units, drawn over every part.
    pub strokes: Vec<(Rgba, Vec<Vec<Contour>>)>,
    /// Per instance, whether its slab is convex (one convex outline, no hole): its front
    /// faces then tile its silhouette without overlapping, so none hides another (a ray
    /// enters a convex solid once) and they need no tests against each other.
    pub convex: Vec<bool>,
    /// Per surface, the surface a shading part names as its host when it lies on this
    /// one: itself, except that every facet of a profiled part in its fill tone stands
    /// for the first of them.
    pub host_of: Vec<u32>,
    /// The clipart's own view: its regions are drawn exactly (never simplified).
    pub input: bool,
}

/// Premultiplied channels in 0–1, as both rasters accumulate them.
pub(crate) fn premultiplied(c: Rgba) -> [f32; 4] {
    let a = f32::from(c.a) / 255.0;
    [
        f32::from(c.r) / 255.0 * a,
        f32::from(c.g) / 255.0 * a,
        f32::from(c.b) / 255.0 * a,
        a,
    ]
}

/// Lays a layer over `base` (premultiplied, source-over): a translucent part, which both
/// rasters fill on its own, `draw` writing its premultiplied pixels into a clear pixmap of
/// `base`'s size.
pub(crate) fn lay_over(base: &mut tiny_skia::Pixmap, draw: impl FnOnce(&mut [u8])) {
    let mut layer =
        tiny_skia::Pixmap::new(base.width(), base.height()).expect("a non-empty raster");
    draw(layer.data_mut());
    base.draw_pixmap(
        0,
        0,
        layer.as_ref(),
        &tiny_skia::PixmapPaint::default(),
        tiny_skia::Transform::identity(),
        None,
    );
}

/// The colour a highlighted face takes: half way to red.
pub(crate) fn tint(c: Rgba) -> Rgba {
    let mix = |a: u8, b: u8| ((u16::from(a) + u16::from(b)) / 2) as u8;
    Rgba::new(mix(c.r, 230), mix(c.g, 30), mix(c.b, 30), c.a.max(200))
}

fn plane_of(cam: &Camera, normal: V3, p0: &P3) -> Option<[f64; 3]> {
    let n = normal.normalize();
    let (ns, nt, nd) = (n.dot(&cam.right), n.dot(&cam.up), n.dot(&cam.toward));
    if nd.is_nan() || nd <= 1e-9 {
        return None;
    }
    let (x0, y0, d0) = cam.project(p0);
    // n_s (s − s0) + n_t (t − t0) + n_d (d − d0) = 0 with x = s, y = −t.
    let a = -ns / nd;
    let b = nt / nd;
    Some([a, b, d0 - a * x0 - b * y0])
}

/// Earcut's triangles of `contours` (the outer ring first, then holes), in their own
/// coordinates; `None` where earcut fails.
pub(crate) fn triangulate(contours: &[Contour]) -> Option<Vec<[[f64; 2]; 3]>> {
    let mut flat: Vec<f64> = Vec::new();
    let mut holes = Vec::new();
    for (i, c) in contours.iter().enumerate() {
        if i > 0 {
            holes.push(flat.len() / 2);
        }
        for p in c {
            flat.extend(p);
        }
    }
    let idx = earcutr::earcut(&flat, &holes, 2).ok()?;
    Some(
        idx.chunks_exact(3)
            .map(|t| [t[0], t[1], t[2]].map(|i| [flat[2 * i], flat[2 * i + 1]]))
            .collect(),
    )
}

fn bbox(contours: &[Contour]) -> [f64; 4] {
    let mut b = [
        f64::INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NEG_INFINITY,
    ];
    for c in contours {
        for p in c {
            b[0] = b[0].min(p[0]);
            b[1] = b[1].min(p[1]);
            b[2] = b[2].max(p[0]);
            b[3] = b[3].max(p[1]);
        }
    }
    b
}

/// A point as a hashable, orderable key: the same point bit for bit (+0.0 and −0.0 alike),
/// for joining shapes and lines at the points they share exactly.
pub(crate) type PointKey = (u64, u64);

pub(crate) fn point_key(p: [f64; 2]) -> PointKey {
    ((p[0] + 0.0).to_bits(), (p[1] + 0.0).to_bits())
}

pub(crate) use clipflip_geom::{ring_area as signed_area, ring_contains};

/// Orients contours of one planar face: the first (outer) ring positive, flipping every
/// ring together (the projection is affine, so it flips all rings alike).
fn orient(mut contours: Vec<Contour>) -> Vec<Contour> {
    if contours.first().is_some_and(|c| signed_area(c) < 0.0) {
        for c in &mut contours {
            c.reverse();
        }
    }
    contours
}

impl Scene {
    /// The widest outline any instance has (what a highlight is sized from).
    pub(crate) fn widest_outline(&self) -> Option<f64> {
        self.outline
            .iter()
            .flatten()
            .map(|o| o.width)
            .reduce(f64::max)
    }

    pub fn new(
        model: &Model,
        style: &Style,
        camera: &Camera,
        viewport: Viewport,
        options: &RenderOptions,
    ) -> Scene {
        let frame: &Frame = &model.frame;
        let towards = frame.towards_viewer();
        let extent = model
            .bounds()
            .map_or(1.0, |(lo, hi)| (hi - lo).amax().max(1e-9));
        let eps = 1e-6 * extent.max(viewport.view_box.width().max(viewport.view_box.height()));
        let cos_crease = options.crease_angle_deg.to_radians().cos();
        let highlight: Vec<bool> = (0..model.instances.len())
            .map(|i| options.highlight.contains(&i))
            .collect();
        let mut s = Scene {
            viewport,
            surfaces: Vec::new(),
            faces: Vec::new(),
            tris: Vec::new(),
            edges: Vec::new(),
            decals: Vec::new(),
            eps,
            highlight,
            slab: model
                .instances
                .iter()
                .map(|m| [m.back.min(m.front), m.back.max(m.front)])
                .collect(),
            toward_w: camera.toward.normalize().dot(&towards.normalize()),
            opaque: model.instances.iter().map(|m| m.fill.a == 255).collect(),
            outline: model
                .instances
                .iter()
                .map(|m| {
                    let own = style.part_outlines.iter().any(|(p, _)| *p == m.part_id);
                    if !options.outlines || (camera.input && own) {
                        None
                    } else {
                        style.outline_of(&m.part_id)
                    }
                })
                .collect(),
            strokes: Vec::new(),
            convex: model
                .instances
                .iter()
                .map(|m| {
                    // No tolerance: a dent however slight keeps the face tests. A profiled
                    // part is convex when its mesh is (checked plane by plane when it was
                    // built), not by its outline: facets drawn twice where a band folds
                    // would not tile.
                    if !m.mesh.facets.is_empty() {
                        return m.mesh.convex;
                    }
                    m.region.holes().is_empty() && {
                        let ring: Vec<[f64; 2]> = m
                            .region
                            .outer()
                            .points()
                            .iter()
                            .map(|p| [p.x, p.y])
                            .collect();
                        crate::convex::is_convex(&ring, 0.0)
                    }
                })
                .collect(),
            host_of: Vec::new(),
            input: camera.input,
        };
        let mut front_surface = vec![0u32; model.instances.len()];
        let mut front_plane = vec![None; model.instances.len()];
        for (mi, m) in model.instances.iter().enumerate() {
            // From the input view a profiled part is drawn as its prism's front cap: the
            // clipart draws it flat, and its curved surface, dipping to the slab's middle
            // at the outline, would let a flat part behind show through along its rim.
            let profiled = !m.mesh.facets.is_empty();
            if profiled && !camera.input {
                if let Some(host) = s.add_profiled(model, mi, camera, cos_crease, options) {
                    front_surface[mi] = host;
                    front_plane[mi] = Some([0.0; 3]);
                }
                continue;
            }
            let lit = s.highlight[mi];
            let color = |tone| {
                let c = model.color(m, tone);
                if lit {
                    tint(c)
                } else {
                    c
                }
            };
            let add_surface = |s: &mut Scene, tone| {
                s.surfaces.push(Surface {
                    instance: mi,
                    tone,
                    color: color(tone),
                    prio: m.part,
                });
                (s.surfaces.len() - 1) as u32
            };
            let cap_contours = |w: f64| -> Vec<Contour> {
                m.region
                    .rings()
                    .map(|r| {
                        r.points()
                            .iter()
                            .map(|&p| {
                                let q = frame.to_world(Frame::svg_to_view(p, w));
                                let (x, y, _) = camera.project(&q);
                                [x, y]
                            })
                            .collect()
                    })
                    .collect()
            };
            let p0 = m.region.outer().points()[0];
            let fs = add_surface(&mut s, Tone::Fill);
            let bs = add_surface(&mut s, Tone::Dark);
            front_surface[mi] = fs;
            // Whether each of this instance's surfaces faces the camera, by surface index
            // less `fs`.
            let mut facing: Vec<bool> = Vec::with_capacity(m.mesh.walls.len() + 2);
            let front_pt = frame.to_world(Frame::svg_to_view(p0, m.front));
            let back_pt = frame.to_world(Frame::svg_to_view(p0, m.back));
            for (surf, normal, pt, w) in [
                (fs, towards, front_pt, m.front),
                (bs, -towards, back_pt, m.back),
            ] {
                let plane = plane_of(camera, normal, &pt);
                facing.push(plane.is_some());
                if let Some(plane) = plane {
                    if surf == fs {
                        front_plane[mi] = Some(plane);
                    }
                    let contours = orient(cap_contours(w));
                    let bbox = bbox(&contours);
                    s.faces.push(Face {
                        surface: surf,
                        contours,
                        plane,
                        bbox,
                    });
                }
            }
            let pos = &m.mesh.positions;
            let wall0 = s.surfaces.len() as u32;
            let mut wall_normals = Vec::with_capacity(m.mesh.walls.len());
            for q in &m.mesh.walls {
                let [a, b, c, d] = q.map(|i| pos[i as usize]);
                let n = (b - a).cross(&(d - a));
                let nu = frame.vector_to_view(n);
                let len = nu.xy().norm();
                let tone = if len > 0.0 {
                    Tone::of_wall(nu.x / len, nu.y / len)
                } else {
                    Tone::Mid
                };
                let surf = add_surface(&mut s, tone);
                let unit = if n.norm() > 0.0 { n.normalize() } else { n };
                wall_normals.push(unit);
                let plane = if n.norm() > 1e-12 * (b - a).norm() * (d - a).norm() {
                    plane_of(camera, n, &a)
                } else {
                    None
                };
                facing.push(plane.is_some());
                if let Some(plane) = plane {
                    let contour: Contour = [a, b, c, d]
                        .iter()
                        .map(|p| {
                            let (x, y, _) = camera.project(p);
                            [x, y]
                        })
                        .collect();
                    let contours = orient(vec![contour]);
                    let bbox = bbox(&contours);
                    s.faces.push(Face {
                        surface: surf,
                        contours,
                        plane,
                        bbox,
                    });
                }
            }
            let faces_camera = |surf: u32| facing[(surf - fs) as usize];
            // Triangles of the front-facing surfaces, for the z-buffer only.
            let triangles = if options.raster == Raster::ZBuffer {
                &m.mesh.triangles[..]
            } else {
                &[]
            };
            if profiled && options.raster == Raster::ZBuffer {
                // A profiled part from the input view: its front cap, the region as drawn
                // (the mesh's outline is simplified to the profile's tolerance), by
                // earcut over the cap face made above.
                if let Some(cap) = s.faces.iter().rev().find(|f| f.surface == fs) {
                    let q = cap.plane;
                    let corner = |[x, y]: [f64; 2]| [x, y, q[0] * x + q[1] * y + q[2]];
                    for t in triangulate(&cap.contours).unwrap_or_default() {
                        s.tris.push(Tri {
                            p: t.map(corner),
                            surface: fs,
                        });
                    }
                }
            }
            for (t, tag) in triangles.iter().zip(&m.mesh.tags) {
                let surf = match tag.kind {
                    // A profiled part's facets: its front cap stands for them (above).
                    _ if profiled => continue,
                    FaceKind::Front => fs,
                    FaceKind::Back => bs,
                    FaceKind::Wall | FaceKind::Band => wall0 + tag.wall,
                };
                if faces_camera(surf) {
                    let p = t.map(|i| {
                        let (x, y, d) = camera.project(&pos[i as usize]);
                        [x, y, d]
                    });
                    s.tris.push(Tri { p, surface: surf });
                }
            }
            // Edges: cap boundaries (always creases) and the vertical edges between walls
            // that are silhouettes or creases.
            let next: HashMap<u32, usize> = m
                .mesh
                .walls
                .iter()
                .enumerate()
                .map(|(k, q)| (q[3], k))
                .collect();
            let proj = |i: u32| {
                let (x, y, d) = camera.project(&pos[i as usize]);
                [x, y, d]
            };
            for (k, q) in m.mesh.walls.iter().enumerate() {
                let ws = wall0 + k as u32;
                let wf = faces_camera(ws);
                for (cap, (i, j)) in [(fs, (q[3], q[2])), (bs, (q[0], q[1]))] {
                    if wf || faces_camera(cap) {
                        s.edges.push(Edge {
                            a: proj(i),
                            b: proj(j),
                            adj: [cap, ws],
                            instance: mi,
                        });
                    }
                }
                if let Some(&k2) = next.get(&q[2]) {
                    let ws2 = wall0 + k2 as u32;
                    let wf2 = faces_camera(ws2);
                    let crease = wall_normals[k].dot(&wall_normals[k2]) < cos_crease;
                    if (wf != wf2) || (wf && wf2 && crease) {
                        s.edges.push(Edge {
                            a: proj(q[1]),
                            b: proj(q[2]),
                            adj: [ws, ws2],
                            instance: mi,
                        });
                    }
                }
            }
        }
        // Surfaces of prisms host shading parts on themselves.
        s.host_of.resize(s.surfaces.len(), u32::MAX);
        for (k, h) in s.host_of.iter_mut().enumerate() {
            if *h == u32::MAX {
                *h = k as u32;
            }
        }
        if camera.input && options.outlines {
            for stroke in &style.strokes {
                let shapes: Vec<Vec<Contour>> = stroke
                    .regions
                    .iter()
                    .map(|region| {
                        let contours = region
                            .rings()
                            .map(|r| {
                                r.points()
                                    .iter()
                                    .map(|&p: &Point| {
                                        let q = frame.to_world(Frame::svg_to_view(p, 0.0));
                                        let (x, y, _) = camera.project(&q);
                                        [x, y]
                                    })
                                    .collect()
                            })
                            .collect();
                        orient(contours)
                    })
                    .collect();
                s.strokes.push((stroke.color, shapes));
            }
        }
        if options.shading {
            for decal in &style.decals {
                let Some(mi) = model.instances.iter().position(|m| m.id == decal.host) else {
                    continue;
                };
                if front_plane[mi].is_none() {
                    continue;
                }
                let m = &model.instances[mi];
                for region in &decal.regions {
                    let contours: Vec<Contour> = region
                        .rings()
                        .map(|r| {
                            r.points()
                                .iter()
                                .map(|&p: &Point| {
                                    // On the part's front surface: its cap, or its
                                    // profile's height there.
                                    let w = if m.levels.0.is_empty() {
                                        m.front
                                    } else {
                                        m.front_at(p)
                                    };
                                    let q = frame.to_world(Frame::svg_to_view(p, w));
                                    let (x, y, _) = camera.project(&q);
                                    [x, y]
                                })
                                .collect()
                        })
                        .collect();
                    s.decals.push(DecalFace {
                        host: front_surface[mi],
                        instance: mi,
                        contours: orient(contours),
                        color: if s.highlight[mi] {
                            tint(decal.color)
                        } else {
                            decal.color
                        },
                    });
                }
            }
        }
        s
    }

    /// The faces and outline edges of a profiled instance (its mesh has facets): one
    /// surface per facet and per wall, each in its own tone; edges where a facing facet
    /// meets one turned away (silhouettes) or meets another at more than the crease
    /// angle. The first facet in the fill tone that faces the camera, if any: the host
    /// of the shading parts laid on the part (every such facet maps to it in `host_of`).
    fn add_profiled(
        &mut self,
        model: &Model,
        mi: usize,
        camera: &Camera,
        cos_crease: f64,
        options: &RenderOptions,
    ) -> Option<u32> {
        let m = &model.instances[mi];
        let lit = self.highlight[mi];
        let pos = &m.mesh.positions;
        let proj = |i: u32| {
            let (x, y, d) = camera.project(&pos[i as usize]);
            [x, y, d]
        };
        // Polygons (vertex rings), tones and normals of the facets, then of the walls.
        let mut polys: Vec<(&[Vec<u32>], Tone)> = Vec::new();
        for f in &m.mesh.facets {
            polys.push((&f.rings, f.tone));
        }
        let wall_rings: Vec<Vec<Vec<u32>>> =
            m.mesh.walls.iter().map(|q| vec![q.to_vec()]).collect();
        let wall_tones: Vec<Tone> = {
            let mut t = vec![Tone::Mid; m.mesh.walls.len()];
            for tag in &m.mesh.tags {
                if tag.kind == FaceKind::Wall {
                    t[tag.wall as usize] = tag.tone;
                }
            }
            t
        };
        for (k, r) in wall_rings.iter().enumerate() {
            polys.push((r, wall_tones[k]));
        }
        let first = self.surfaces.len() as u32;
        let mut facing = Vec::with_capacity(polys.len());
        let mut normals = Vec::with_capacity(polys.len());
        let mut host: Option<u32> = None;
        for (rings, tone) in &polys {
            let outer = &rings[0];
            let n = m.mesh.normal_of(outer);
            let c = model.color(m, *tone);
            self.surfaces.push(Surface {
                instance: mi,
                tone: *tone,
                color: if lit { tint(c) } else { c },
                prio: m.part,
            });
            let surface = self.surfaces.len() as u32 - 1;
            self.host_of.resize(self.surfaces.len(), u32::MAX);
            let plane = if n.norm() > 0.0 {
                plane_of(camera, n, &pos[outer[0] as usize])
            } else {
                None
            };
            facing.push(plane.is_some());
            normals.push(if n.norm() > 0.0 { n.normalize() } else { n });
            if let Some(plane) = plane {
                if *tone == Tone::Fill {
                    host.get_or_insert(surface);
                }
                let contours = orient(
                    rings
                        .iter()
                        .map(|r| {
                            r.iter()
                                .map(|&i| {
                                    let p = proj(i);
                                    [p[0], p[1]]
                                })
                                .collect()
                        })
                        .collect(),
                );
                let bbox = bbox(&contours);
                self.faces.push(Face {
                    surface,
                    contours,
                    plane,
                    bbox,
                });
            }
        }
        if options.raster == Raster::ZBuffer {
            for (t, tag) in m.mesh.triangles.iter().zip(&m.mesh.tags) {
                let k = match tag.kind {
                    FaceKind::Wall => m.mesh.facets.len() + tag.wall as usize,
                    _ => tag.wall as usize,
                };
                if facing.get(k) == Some(&true) {
                    self.tris.push(Tri {
                        p: t.map(proj),
                        surface: first + k as u32,
                    });
                }
            }
        }
        // Edges shared by two polygons: silhouettes and creases.
        // Each directed ring edge as (low, high, forward, polygon), sorted: an edge two
        // polygons share is two neighbours, one in each direction (a sort rather than a
        // hash map: this runs per view over every facet).
        let mut directed: Vec<(u32, u32, bool, u32)> = Vec::new();
        for (k, (rings, _)) in polys.iter().enumerate() {
            for r in rings.iter() {
                for i in 0..r.len() {
                    let (a, b) = (r[i], r[(i + 1) % r.len()]);
                    directed.push((a.min(b), a.max(b), a < b, k as u32));
                }
            }
        }
        directed.sort_unstable();
        for w in directed.windows(2) {
            let ((a, b, fwd1, k2), (a2, b2, fwd2, k1)) = (w[0], w[1]);
            // (a, b) forward in k1 and backward in k2, as the map had them.
            if (a, b) != (a2, b2) || fwd1 || !fwd2 {
                continue;
            }
            let (k1, k2) = (k1 as usize, k2 as usize);
            let (f1, f2) = (facing[k1], facing[k2]);
            // The profile is smooth across its levels (its samples are points of one
            // curved surface, whatever angle two neighbouring facets make): only the
            // corners of the outline, between walls, are creases, as on a prism.
            let walls = m.mesh.facets.len();
            let crease = k1 >= walls && k2 >= walls && normals[k1].dot(&normals[k2]) < cos_crease;
            if f1 != f2 || (f1 && f2 && crease) {
                self.edges.push(Edge {
                    a: proj(a),
                    b: proj(b),
                    adj: [first + k1 as u32, first + k2 as u32],
                    instance: mi,
                });
            }
        }
        let key = host.unwrap_or(u32::MAX);
        for (k, (_, tone)) in polys.iter().enumerate() {
            let sidx = (first as usize) + k;
            self.host_of[sidx] = if *tone == Tone::Fill {
                key
            } else {
                sidx as u32
            };
        }
        host
    }

    /// The viewport that frames `model` for `camera`: the clipart's own for the input
    /// camera, else the projected bounds with `margin` (a fraction of the larger side) on
    /// every side, `size` pixels on the longer side.
    pub fn viewport(model: &Model, camera: &Camera, options: &RenderOptions) -> Viewport {
        if camera.input {
            return Viewport {
                view_box: model.view_box,
                width: model.width,
                height: model.height,
            };
        }
        let mut b = [
            f64::INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NEG_INFINITY,
        ];
        for m in &model.instances {
            for p in &m.mesh.positions {
                let (x, y, _) = camera.project(p);
                b = [b[0].min(x), b[1].min(y), b[2].max(x), b[3].max(y)];
            }
        }
        if !b[0].is_finite() {
            b = [0.0, 0.0, 1.0, 1.0];
        }
        let side = (b[2] - b[0]).max(b[3] - b[1]).max(1e-9);
        let pad = options.margin.max(0.0) * side;
        let view_box = Rect::new(b[0] - pad, b[1] - pad, b[2] + pad, b[3] + pad);
        let k = f64::from(options.size.max(1)) / view_box.width().max(view_box.height());
        Viewport {
            view_box,
            width: (view_box.width() * k).round().max(1.0),
            height: (view_box.height() * k).round().max(1.0),
        }
    }
}
