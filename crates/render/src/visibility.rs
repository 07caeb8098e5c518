//! Exact hidden-surface removal for the vector output.
//!
//! Every face is planar, so where another face `G` hides a face `F` is exactly
//! `proj(G) ∩ proj(F) ∩ {depth_G > depth_F}`, and `{depth_G > depth_F}` is a half-plane of
//! the image (both depths are affine in image coordinates). The visible part of `F` is
//! therefore `proj(F)` minus the union, over every other face, of `proj(G)` clipped to that
//! half-plane: one polygon difference per face, with no depth sort at all, so it is right
//! for cyclic overlaps and interpenetrating parts too. For a convex face (most are), the
//! occluder rings wholly beyond one of its edge lines are dropped first; the difference is
//! then made by cutting ([`crate::convex`]) when every occluder left is convex, and by the
//! general boolean (i_overlay) otherwise, as for faces that are not convex. Faces are
//! paired through a grid of their boxes ([`crate::grid`]). Edges are clipped the same
//! way, against the same half-planes, as segments.

use i_overlay::core::fill_rule::FillRule;
use i_overlay::core::overlay_rule::OverlayRule;
use i_overlay::core::solver::Solver;
use i_overlay::float::overlay::{FloatOverlay, OverlayOptions};
use i_overlay::float::simplify::SimplifyShape;

use crate::convex::{self, Role};
use crate::grid::{overlaps, BoxGrid};
use crate::scene::{ring_contains, Contour, Edge, Face, Scene};

/// Sutherland–Hodgman clip of a ring to `h(x, y) = a x + b y + c ≥ 0`, into `out`
/// (cleared first, so that buffers are reused). For a ring that is not convex the result
/// may have zero-width bridges along the line; under the non-zero rule it covers exactly
/// the ring's part in the half-plane.
fn clip_half_plane_into(ring: &[[f64; 2]], h: [f64; 3], out: &mut Contour) {
    let f = |p: &[f64; 2]| h[0] * p[0] + h[1] * p[1] + h[2];
    let n = ring.len();
    out.clear();
    for i in 0..n {
        let (p, q) = (ring[i], ring[(i + 1) % n]);
        let (fp, fq) = (f(&p), f(&q));
        if fp >= 0.0 {
            out.push(p);
        }
        if (fp >= 0.0) != (fq >= 0.0) {
            let t = fp / (fp - fq);
            out.push([p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])]);
        }
    }
}

/// The depth difference `depth_G − depth_F − eps` as an affine function, or `None` when
/// the planes are parallel.
fn front_half_plane(g: &[f64; 3], f: &[f64; 3], eps: f64) -> Option<[f64; 3]> {
    let (da, db) = (g[0] - f[0], g[1] - f[1]);
    if da.abs() + db.abs() < 1e-12 {
        None
    } else {
        Some([da, db, g[2] - f[2] - eps])
    }
}

/// Whether face `g` hides some of face `f`, and the part of `g` that does.
fn occluder(scene: &Scene, g: &Face, f: &Face, out: &mut Rings) {
    let prio = |face: &Face| {
        let s = &scene.surfaces[face.surface as usize];
        (s.prio, s.instance)
    };
    match front_half_plane(&g.plane, &f.plane, scene.eps) {
        None => {
            let dc = g.plane[2] - f.plane[2];
            let g_wins = dc > scene.eps
                || (dc > -scene.eps
                    && scene.surfaces[g.surface as usize].instance
                        != scene.surfaces[f.surface as usize].instance
                    && prio(g) > prio(f));
            if g_wins {
                push_windowed(out, g, f, None);
            }
        }
        Some(h) => {
            // h is affine, so over proj(F) ∩ proj(G) it lies between its extremes over
            // any polygon holding that overlap. First the overlap of the bounding boxes
            // (four corners: cheap, and tight when the faces barely meet), then either
            // polygon's vertices: nowhere positive → G hides nothing of F; positive
            // throughout → G is in front wherever both are, no half-plane needed.
            let (x0, y0) = (f.bbox[0].max(g.bbox[0]), f.bbox[1].max(g.bbox[1]));
            let (x1, y1) = (f.bbox[2].min(g.bbox[2]), f.bbox[3].min(g.bbox[3]));
            let at = |x: f64, y: f64| h[0] * x + h[1] * y + h[2];
            let corners = [at(x0, y0), at(x1, y0), at(x0, y1), at(x1, y1)];
            let lo = corners.iter().copied().fold(f64::INFINITY, f64::min);
            let hi = corners.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            if hi <= 0.0 {
                return;
            }
            if lo >= 0.0 {
                push_windowed(out, g, f, None);
                return;
            }
            let range = |face: &Face| {
                face.contours
                    .iter()
                    .flatten()
                    .map(|p| h[0] * p[0] + h[1] * p[1] + h[2])
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, u), x| {
                        (l.min(x), u.max(x))
                    })
            };
            let (_, f_hi) = range(f);
            if f_hi <= 0.0 {
                return;
            }
            let (g_lo, g_hi) = range(g);
            if g_hi <= 0.0 {
                return;
            }
            push_windowed(out, g, f, (g_lo < 0.0).then_some(h));
        }
    }
}

/// Pushes G's contours, clipped to the half-plane `h ≥ 0` when given, and to F's bounding
/// box (only that part of G can hide anything of F, and smaller clips are cheaper).
fn push_windowed(out: &mut Rings, g: &Face, f: &Face, h: Option<[f64; 3]>) {
    out.push_clipped(&g.contours, Some(g.bbox), f.bbox, h);
}

/// The occluder rings of one face, their buffers kept from face to face (a view makes
/// thousands, each clipped twice or more on its way in).
#[derive(Default)]
struct Rings {
    rings: Vec<Contour>,
    len: usize,
    /// Scratch for the clips.
    cur: Contour,
    next: Contour,
}

impl Rings {
    fn clear(&mut self) {
        self.len = 0;
    }

    fn as_slice(&self) -> &[Contour] {
        &self.rings[..self.len]
    }

    /// Keeps the rings for which `keep` holds, in their order.
    fn retain(&mut self, mut keep: impl FnMut(&[[f64; 2]]) -> bool) {
        let mut w = 0;
        for i in 0..self.len {
            if keep(&self.rings[i]) {
                self.rings.swap(w, i);
                w += 1;
            }
        }
        self.len = w;
    }

    /// Adds a copy of `ring`.
    fn push(&mut self, ring: &[[f64; 2]]) {
        if self.len == self.rings.len() {
            self.rings.push(Vec::new());
        }
        let r = &mut self.rings[self.len];
        r.clear();
        r.extend_from_slice(ring);
        self.len += 1;
    }

    /// Pushes each contour, clipped to `h ≥ 0` when given, and to the box `b` grown by a hair
    /// (not needed when their own box `within` lies inside it).
    fn push_clipped(
        &mut self,
        contours: &[Contour],
        within: Option<[f64; 4]>,
        b: [f64; 4],
        h: Option<[f64; 3]>,
    ) {
        let pad = 1e-9 * (b[2] - b[0] + b[3] - b[1]).max(1e-300);
        let (lo, hi) = ([b[0] - pad, b[1] - pad], [b[2] + pad, b[3] + pad]);
        let inside =
            within.is_some_and(|w| w[0] >= b[0] && w[2] <= b[2] && w[1] >= b[1] && w[3] <= b[3]);
        let (mut cur, mut next) = (
            std::mem::take(&mut self.cur),
            std::mem::take(&mut self.next),
        );
        for c in contours {
            match h {
                Some(h) => clip_half_plane_into(c, h, &mut cur),
                None => {
                    cur.clear();
                    cur.extend_from_slice(c);
                }
            }
            if !inside && cur.len() >= 3 {
                // Only the sides of the window the ring crosses.
                let (mut rlo, mut rhi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
                for p in &cur {
                    for k in 0..2 {
                        rlo[k] = rlo[k].min(p[k]);
                        rhi[k] = rhi[k].max(p[k]);
                    }
                }
                if rlo[0] > hi[0] || rhi[0] < lo[0] || rlo[1] > hi[1] || rhi[1] < lo[1] {
                    continue;
                }
                for k in 0..2 {
                    let mut e = [0.0; 3];
                    if rlo[k] < lo[k] {
                        e[k] = 1.0;
                        e[2] = -lo[k];
                        clip_half_plane_into(&cur, e, &mut next);
                        std::mem::swap(&mut cur, &mut next);
                    }
                    if rhi[k] > hi[k] && cur.len() >= 3 {
                        e[k] = -1.0;
                        e[2] = hi[k];
                        clip_half_plane_into(&cur, e, &mut next);
                        std::mem::swap(&mut cur, &mut next);
                    }
                }
            }
            if cur.len() >= 3 {
                self.push(&cur);
            }
        }
        (self.cur, self.next) = (cur, next);
    }
}

/// How one instance stands to another along the camera's rays.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Stack {
    /// Wholly in front: wherever both are seen, it hides the other.
    Front,
    /// Wholly behind: it hides nothing of the other.
    Behind,
    /// Their slabs overlap in depth: face by face.
    Mixed,
}

/// How instance `b` stands to instance `a`. Every part is a slab along the clipart's view
/// axis `w`, and depth along a ray changes monotonically with `w` unless the ray is
/// square to it: when the camera sees that axis at all (`toward_w ≠ 0`), a slab wholly
/// on the camera's side of another in `w` is hit first by every ray that meets both.
fn stack(a: [f64; 2], b: [f64; 2], toward_w: f64, eps: f64) -> Stack {
    let ([a0, a1], [b0, b1]) = (a, b);
    if toward_w > 1e-9 {
        if b0 >= a1 - eps {
            return Stack::Front;
        }
        if b1 <= a0 + eps {
            return Stack::Behind;
        }
    } else if toward_w < -1e-9 {
        if b1 <= a0 + eps {
            return Stack::Front;
        }
        if b0 >= a1 - eps {
            return Stack::Behind;
        }
    }
    Stack::Mixed
}

/// How instance `b` stands to instance `a` by their depth along the camera's rays:
/// `a` and `b` are the `[lowest, highest]` depths over their front faces (higher is
/// nearer the camera), `b_wins_tie` whether `b` is drawn over `a` where their faces are
/// coplanar (the later-painted part, as [`occluder`] decides).
///
/// The camera is orthographic, so depth is a plane's distance: a range wholly above
/// another is in front along every ray that meets both, whatever the shapes (the
/// separating-axis test along the view direction). This orders what [`stack`] cannot: from
/// the side, where the camera is square to the slabs, parts apart along the clipart's
/// own x or y (a chair's legs, seen from its right) stand one behind the other. Ranges
/// that touch share at most a plane square to the rays, where the tie rule decides.
fn stack_by_depth(a: [f64; 2], b: [f64; 2], b_wins_tie: bool, eps: f64) -> Stack {
    let ([a0, a1], [b0, b1]) = (a, b);
    if b0 > a1 + eps || (b0 >= a1 - eps && b_wins_tie) {
        Stack::Front
    } else if b1 < a0 - eps || (b1 <= a0 + eps && !b_wins_tie) {
        Stack::Behind
    } else {
        Stack::Mixed
    }
}

/// The visible part of every face of the scene, as i_overlay shapes (outer contour
/// first, then holes), in the order of `scene.faces`.
///
/// An instance wholly in front of a face's instance (see [`stack`] and
/// [`stack_by_depth`]) hides it by its silhouette, the union of its faces, made once per
/// view: one occluder with no inner edges in place of its every face, and the pair tests
/// skipped. Instances wholly behind are skipped; the rest, and the face's own instance,
/// go face by face.
pub(crate) fn visible_faces(scene: &Scene) -> Vec<Vec<Vec<Contour>>> {
    let faces = &scene.faces;
    let n_inst = scene.slab.len();
    let instance = |fi: usize| scene.surfaces[faces[fi].surface as usize].instance;
    // Occluders are gathered in the order of the faces' left sides (a fixed order: the
    // cuts, and so the output's points, follow it), from the faces a grid finds near.
    let mut order: Vec<usize> = (0..faces.len()).collect();
    order.sort_by(|&a, &b| faces[a].bbox[0].total_cmp(&faces[b].bbox[0]));
    let mut rank = vec![0u32; faces.len()];
    for (r, &fi) in order.iter().enumerate() {
        rank[fi] = r as u32;
    }
    let boxes: Vec<[f64; 4]> = faces.iter().map(|f| f.bbox).collect();
    let mut grid = BoxGrid::new(&boxes);
    let mut near: Vec<u32> = Vec::new();
    let mut members: Vec<Vec<usize>> = vec![Vec::new(); n_inst];
    for fi in 0..faces.len() {
        members[instance(fi)].push(fi);
    }
    let bbox_of = |fs: &[usize]| {
        fs.iter().fold(
            [
                f64::INFINITY,
                f64::INFINITY,
                f64::NEG_INFINITY,
                f64::NEG_INFINITY,
            ],
            |b, &fi| {
                let f = faces[fi].bbox;
                [
                    b[0].min(f[0]),
                    b[1].min(f[1]),
                    b[2].max(f[2]),
                    b[3].max(f[3]),
                ]
            },
        )
    };
    let inst_bbox: Vec<[f64; 4]> = members.iter().map(|m| bbox_of(m)).collect();
    // Each face's and each instance's depth range over its front faces' corners (depth is
    // affine over a face, so its extremes are at corners).
    let face_range: Vec<[f64; 2]> = faces
        .iter()
        .map(|f| {
            let q = f.plane;
            f.contours
                .iter()
                .flatten()
                .map(|p| q[0] * p[0] + q[1] * p[1] + q[2])
                .fold([f64::INFINITY, f64::NEG_INFINITY], |[l, u], z| {
                    [l.min(z), u.max(z)]
                })
        })
        .collect();
    let depth_range: Vec<[f64; 2]> = members
        .iter()
        .map(|m| {
            m.iter()
                .fold([f64::INFINITY, f64::NEG_INFINITY], |[l, u], &fi| {
                    [l.min(face_range[fi][0]), u.max(face_range[fi][1])]
                })
        })
        .collect();
    // The tie rule of `occluder` for whole instances: the later-painted part wins.
    let prio: Vec<(usize, usize)> = (0..n_inst)
        .map(|i| {
            members[i].first().map_or((0, i), |&fi| {
                (scene.surfaces[faces[fi].surface as usize].prio, i)
            })
        })
        .collect();
    let opaque = &scene.opaque;
    // Silhouettes, made when first needed.
    let mut silhouettes: Vec<Option<Vec<Contour>>> = vec![None; n_inst];
    let mut result = vec![Vec::new(); faces.len()];
    let mut clip = Rings::default();
    let mut stacks: Vec<Stack> = vec![Stack::Mixed; n_inst];
    // Points this close count as on a line for the convex cuts: far below the general
    // boolean's own snapping grid.
    let tol = 1e-3 * scene.eps;
    // One overlay for every face: it keeps its buffers between them.
    let mut overlay: FloatOverlay<[f64; 2]> =
        FloatOverlay::new_empty(OverlayOptions::default(), Solver::default(), 256);
    for a in 0..n_inst {
        if members[a].is_empty() {
            continue;
        }
        for (b, st) in stacks.iter_mut().enumerate() {
            *st = if b == a || members[b].is_empty() {
                Stack::Mixed
            } else {
                match stack(scene.slab[a], scene.slab[b], scene.toward_w, scene.eps) {
                    Stack::Mixed => {
                        stack_by_depth(depth_range[a], depth_range[b], prio[b] > prio[a], scene.eps)
                    }
                    known => known,
                }
            };
        }
        for &fi in &members[a] {
            let f = &faces[fi];
            clip.clear();
            for b in 0..n_inst {
                if stacks[b] != Stack::Front
                    || !opaque[b]
                    || members[b].is_empty()
                    || !overlaps(&f.bbox, &inst_bbox[b])
                {
                    continue;
                }
                let sil = silhouettes[b].get_or_insert_with(|| {
                    let all: Vec<Contour> = members[b]
                        .iter()
                        .flat_map(|&gi| faces[gi].contours.iter().cloned())
                        .collect();
                    all.simplify_shape(FillRule::NonZero)
                        .into_iter()
                        .flatten()
                        .collect()
                });
                clip.push_clipped(sil, None, f.bbox, None);
            }
            grid.near(&f.bbox, &mut near);
            // The faces that may hide some of this one (the grid's cells hold more, and a
            // curved part's own facets crowd round each of its facets), then in order.
            near.retain(|&g| {
                let gi = g as usize;
                let b = instance(gi);
                gi != fi
                    && !(b == a && scene.convex[a])
                    && stacks[b] == Stack::Mixed
                    && (b == a || opaque[b])
                    && overlaps(&f.bbox, &faces[gi].bbox)
            });
            near.sort_unstable_by_key(|&g| rank[g as usize]);
            for &gi in &near {
                occluder(scene, &faces[gi as usize], f, &mut clip);
            }
            result[fi] = if clip.len == 0 {
                vec![f.contours.clone()]
            } else if let Some(shapes) = match f.contours.as_slice() {
                [ring] => one_ring_difference(ring, &mut clip, tol),
                _ => None,
            } {
                shapes
            } else {
                overlay.reinit_with_subj_and_clip(&f.contours, clip.as_slice());
                overlay.overlay(OverlayRule::Difference, FillRule::NonZero)
            };
        }
    }
    result
}

/// The visible part of a face of one ring under the occluders of `clip` by cutting
/// ([`convex`]), or `None` when that does not apply (the face or an occluder not convex,
/// a hole among the occluders, cut pieces that do not merge): the general boolean
/// then takes the face and what is left in `clip`. First drops from `clip`, when the face
/// is convex, the rings that hide nothing of it.
fn one_ring_difference(ring: &Contour, clip: &mut Rings, tol: f64) -> Option<Vec<Vec<Contour>>> {
    if !convex::is_convex(ring, 0.0) {
        return None;
    }
    // A ring wholly on the outer side of one of a convex face's edge lines winds zero
    // times round every point of the face: it hides nothing, and no difference need see
    // it. The box clip lets through many such rings beside slanted walls, and the general
    // boolean's cost grows faster than its input (a curvy part's walls seen from above
    // lie under dozens of them).
    let orient = orientation(ring);
    clip.retain(|r| !outside_an_edge(ring, orient, r));
    let mut cuts: Vec<&Contour> = Vec::with_capacity(clip.len);
    for r in clip.as_slice() {
        match convex::role(r, tol) {
            Role::Cut => cuts.push(r),
            Role::Skip => {}
            Role::General => return None,
        }
    }
    convex::difference_of(ring, &cuts, tol)
}

/// The sign of a ring's area (1 for counter-clockwise in x-right, y-up terms, −1 the
/// other way), from the area about its own first corner: far from the origin the plain
/// shoelace sum of a thin face loses its sign to rounding.
fn orientation(ring: &[[f64; 2]]) -> f64 {
    let o = ring[0];
    let twice_area: f64 = (1..ring.len().saturating_sub(1))
        .map(|i| {
            let (p, q) = (ring[i], ring[i + 1]);
            (p[0] - o[0]) * (q[1] - o[1]) - (q[0] - o[0]) * (p[1] - o[1])
        })
        .sum();
    twice_area.signum()
}

/// Whether every point of `ring` lies on or beyond one edge line of the convex `face`,
/// whose [`orientation`] is `orient`.
fn outside_an_edge(face: &[[f64; 2]], orient: f64, ring: &[[f64; 2]]) -> bool {
    let n = face.len();
    (0..n).any(|i| {
        let (p, q) = (face[i], face[(i + 1) % n]);
        let (dx, dy) = (q[0] - p[0], q[1] - p[1]);
        (dx != 0.0 || dy != 0.0)
            && ring
                .iter()
                .all(|v| orient * (dx * (v[1] - p[1]) - dy * (v[0] - p[0])) <= 0.0)
    })
}

/// Whether `p` is inside the contours (even–odd over every ring).
fn inside(contours: &[Contour], p: [f64; 2]) -> bool {
    contours
        .iter()
        .fold(false, |odd, c| odd != ring_contains(c, p))
}

/// The visible stretches `[t0, t1]` of every edge, in the order of `scene.edges`.
pub(crate) fn visible_edges(scene: &Scene) -> Vec<Vec<[f64; 2]>> {
    let boxes: Vec<[f64; 4]> = scene.faces.iter().map(|f| f.bbox).collect();
    let mut grid = BoxGrid::new(&boxes);
    let mut near = Vec::new();
    scene
        .edges
        .iter()
        .map(|e| visible_stretches(scene, e, &mut grid, &mut near))
        .collect()
}

/// `grid` holds the faces' boxes; `near` is scratch.
fn visible_stretches(
    scene: &Scene,
    e: &Edge,
    grid: &mut BoxGrid,
    near: &mut Vec<u32>,
) -> Vec<[f64; 2]> {
    let eb = [
        e.a[0].min(e.b[0]),
        e.a[1].min(e.b[1]),
        e.a[0].max(e.b[0]),
        e.a[1].max(e.b[1]),
    ];
    let (dx, dy) = (e.b[0] - e.a[0], e.b[1] - e.a[1]);
    let mut hidden: Vec<[f64; 2]> = Vec::new();
    let my = scene.surfaces[e.adj[0] as usize];
    // The hidden stretches are sorted and merged below: the faces' order does not matter.
    grid.near(&eb, near);
    for g in near.iter().map(|&gi| &scene.faces[gi as usize]) {
        if !overlaps(&eb, &g.bbox) || e.adj.contains(&g.surface) {
            continue;
        }
        let gs = scene.surfaces[g.surface as usize];
        // Every edge borders a face towards the camera, which a convex slab's own faces
        // do not hide.
        if gs.instance == my.instance && scene.convex[my.instance] {
            continue;
        }
        if !scene.opaque[gs.instance] && gs.instance != my.instance {
            // Seen through a translucent part.
            continue;
        }
        // h(t) = depth_G(p(t)) − depth_E(t).
        let at = |p: &[f64; 3]| g.plane[0] * p[0] + g.plane[1] * p[1] + g.plane[2] - p[2];
        let (h0, h1) = (at(&e.a), at(&e.b));
        let tie_wins =
            gs.instance != my.instance && (gs.prio, gs.instance) > (my.prio, my.instance);
        let (t_lo, t_hi) = if h0.abs() <= scene.eps && h1.abs() <= scene.eps {
            if !tie_wins {
                continue;
            }
            (0.0, 1.0)
        } else {
            // Where h > eps.
            let (ha, hb) = (h0 - scene.eps, h1 - scene.eps);
            match (ha > 0.0, hb > 0.0) {
                (false, false) => continue,
                (true, true) => (0.0, 1.0),
                (true, false) => (0.0, ha / (ha - hb)),
                (false, true) => (ha / (ha - hb), 1.0),
            }
        };
        // Where the segment is inside proj(G): split at every crossing of G's rings.
        let mut ts = vec![t_lo, t_hi];
        for c in &g.contours {
            let n = c.len();
            for i in 0..n {
                let (p, q) = (c[i], c[(i + 1) % n]);
                let (ex, ey) = (q[0] - p[0], q[1] - p[1]);
                let den = dx * ey - dy * ex;
                if den.abs() < 1e-300 {
                    continue;
                }
                let (wx, wy) = (p[0] - e.a[0], p[1] - e.a[1]);
                let t = (wx * ey - wy * ex) / den;
                let u = (wx * dy - wy * dx) / den;
                if t > t_lo && t < t_hi && (-1e-12..=1.0 + 1e-12).contains(&u) {
                    ts.push(t);
                }
            }
        }
        ts.sort_by(f64::total_cmp);
        for w in ts.windows(2) {
            if w[1] - w[0] <= 1e-12 {
                continue;
            }
            let m = 0.5 * (w[0] + w[1]);
            if inside(&g.contours, [e.a[0] + m * dx, e.a[1] + m * dy]) {
                hidden.push([w[0], w[1]]);
            }
        }
    }
    hidden.sort_by(|a, b| a[0].total_cmp(&b[0]));
    let mut visible = Vec::new();
    let mut t = 0.0;
    for h in hidden {
        if h[0] > t + 1e-9 {
            visible.push([t, h[0]]);
        }
        t = t.max(h[1]);
    }
    if t < 1.0 - 1e-9 {
        visible.push([t, 1.0]);
    }
    visible
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::convex::rect;
    use crate::scene::signed_area;

    /// Slabs apart in depth stack by the side the camera looks from; slabs that share
    /// depth, or a camera square to the depth axis, leave it to the faces.
    #[test]
    fn slabs_apart_in_depth_stack_by_the_camera_side() {
        let (back, front) = ([0.0, 1.0], [1.0, 3.0]);
        assert_eq!(stack(back, front, 0.7, 1e-9), Stack::Front);
        assert_eq!(stack(front, back, 0.7, 1e-9), Stack::Behind);
        assert_eq!(stack(back, front, -0.7, 1e-9), Stack::Behind);
        assert_eq!(stack(front, back, -0.7, 1e-9), Stack::Front);
        assert_eq!(stack(back, [0.5, 2.0], 0.7, 1e-9), Stack::Mixed);
        assert_eq!(stack(back, front, 0.0, 1e-9), Stack::Mixed);
    }

    /// Depth ranges apart stack by which is nearer the camera; ranges that share depth
    /// leave it to the faces; ranges that only touch go to the part that wins a tie.
    #[test]
    fn depth_ranges_apart_stack_by_the_nearer() {
        let (far, near) = ([0.0, 1.0], [2.0, 3.0]);
        assert_eq!(stack_by_depth(far, near, false, 1e-9), Stack::Front);
        assert_eq!(stack_by_depth(near, far, true, 1e-9), Stack::Behind);
        assert_eq!(stack_by_depth(far, [0.5, 2.0], true, 1e-9), Stack::Mixed);
        let touching = [1.0, 2.0];
        assert_eq!(stack_by_depth(far, touching, true, 1e-9), Stack::Front);
        assert_eq!(stack_by_depth(far, touching, false, 1e-9), Stack::Mixed);
        assert_eq!(stack_by_depth(touching, far, false, 1e-9), Stack::Behind);
        assert_eq!(stack_by_depth(touching, far, true, 1e-9), Stack::Mixed);
    }

    /// A convex slab's faces skip the tests against each other, a dented or holed one's
    /// do not: either way each instance's visible faces tile its silhouette exactly
    /// (their areas add up to the area of its front faces' union, with no overlap).
    #[test]
    fn own_faces_tile_the_silhouette_convex_or_not() {
        use clipflip_clipart::{Clipart, ParseOptions};
        use clipflip_extrude::{Layout, LayoutSource};
        use clipflip_model::{BuildOptions, Model};
        use clipflip_structure::Structure;
        let svg = br#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 300 100">
            <path d="M10 10 H60 V60 H10 Z" fill="red"/>
            <path d="M110 10 H160 V30 H130 V60 H110 Z" fill="green"/>
            <path d="M210 10 H260 V60 H210 Z M225 25 V45 H245 V25 Z" fill="blue"/>
        </svg>"#;
        let clipart = Clipart::from_svg(svg, &ParseOptions::default()).unwrap();
        let structure = Structure::defaults(&clipart);
        let layout = Layout::placed(&clipart, &structure, "slabs", LayoutSource::Shape, |_| {
            (0.0, 30.0)
        });
        let model = Model::build(&clipart, &structure, &layout, &BuildOptions::default()).unwrap();
        let style = crate::Style::from_clipart(&clipart, &structure, &model);
        let options = crate::RenderOptions::default();
        // Views in which the three, side by side, do not overlap on screen.
        for view in [
            "upper45",
            "top",
            "bottom",
            "front",
            "az30,el20",
            "az-40,el-30",
        ] {
            let camera = crate::Camera::named(view).unwrap();
            let vp = Scene::viewport(&model, &camera, &options);
            let scene = Scene::new(&model, &style, &camera, vp, &options);
            assert_eq!(scene.convex, [true, false, false]);
            let visible = visible_faces(&scene);
            for mi in 0..3 {
                let mut sum = 0.0;
                let mut fronts: Vec<Contour> = Vec::new();
                for (face, shapes) in scene.faces.iter().zip(&visible) {
                    if scene.surfaces[face.surface as usize].instance != mi {
                        continue;
                    }
                    fronts.extend(face.contours.iter().cloned());
                    for shape in shapes {
                        sum += shape.iter().map(|r| signed_area(r)).sum::<f64>();
                    }
                }
                let union: f64 = fronts
                    .simplify_shape(FillRule::NonZero)
                    .iter()
                    .flatten()
                    .map(|r| signed_area(r))
                    .sum();
                assert!(
                    (sum.abs() - union.abs()).abs() <= 1e-6 * union.abs(),
                    "{view}, instance {mi}: visible {sum} vs silhouette {union}"
                );
            }
        }
    }

    /// A convex face under a mix of occluders (convex, not convex, rings with holes, some
    /// far off) on a coarse grid, so that edges coincide: the visible part, by cutting or
    /// by the general boolean on the occluders left after the rings that hide nothing are
    /// dropped, agrees with the general boolean's difference of the face and every
    /// occluder, in area and at probe points (a point is hidden where the occluders'
    /// winding number is not zero).
    #[test]
    fn mixed_occluders_agree_with_the_general_boolean() {
        use i_overlay::float::single::SingleFloatOverlay;
        let mut rng = clipflip_geom::Rng::new(11);
        let at = |rng: &mut clipflip_geom::Rng| (rng.below(13) as f64) * 0.5 - 1.0;
        let (mut cut, mut dropped) = (0, 0);
        let mut overlay: FloatOverlay<[f64; 2]> =
            FloatOverlay::new_empty(OverlayOptions::default(), Solver::default(), 64);
        for case in 0..600 {
            // A parallelogram, as walls are, or a triangle.
            let (x, y) = (at(&mut rng), at(&mut rng));
            let (w, h, s) = (
                1.0 + rng.below(6) as f64 * 0.5,
                0.5 + rng.below(4) as f64 * 0.5,
                rng.below(5) as f64 * 0.5 - 1.0,
            );
            let mut face: Contour = if rng.below(4) == 0 {
                vec![[x, y], [x + w, y], [x + s, y + h]]
            } else {
                vec![[x, y], [x + w, y], [x + w + s, y + h], [x + s, y + h]]
            };
            // Either orientation: the edge lines' outer sides follow it.
            if rng.below(3) == 0 {
                face.reverse();
            }
            let mut clip = Rings::default();
            let mut all: Vec<Contour> = Vec::new();
            for _ in 0..1 + rng.below(6) {
                let (x0, y0) = (at(&mut rng), at(&mut rng));
                let (x1, y1) = (
                    x0 + 0.5 + rng.below(6) as f64 * 0.5,
                    y0 + 0.5 + rng.below(6) as f64 * 0.5,
                );
                match rng.below(4) {
                    0 => {
                        let r = rect(x0, y0, x1, y1);
                        clip.push(&r);
                        all.push(r);
                    }
                    1 => {
                        // An L: not convex.
                        let (mx, my) = ((x0 + x1) * 0.5, (y0 + y1) * 0.5);
                        let l = vec![[x0, y0], [x1, y0], [x1, my], [mx, my], [mx, y1], [x0, y1]];
                        clip.push(&l);
                        all.push(l);
                    }
                    2 => {
                        // A frame: a ring with a hole.
                        let outer = rect(x0 - 0.5, y0 - 0.5, x1 + 0.5, y1 + 0.5);
                        let mut hole = rect(x0, y0, x1, y1);
                        hole.reverse();
                        clip.push(&outer);
                        clip.push(&hole);
                        all.extend([outer, hole]);
                    }
                    _ => {
                        // Far off: beside the face, or beyond one of its edge lines.
                        let r = rect(x0 + 20.0, y0, x1 + 20.0, y1);
                        clip.push(&r);
                        all.push(r);
                    }
                }
            }
            let before = clip.len;
            // The cut takes positive faces only; the general boolean either.
            let got = match one_ring_difference(&face, &mut clip, 1e-9) {
                Some(got) => {
                    cut += 1;
                    got
                }
                None => {
                    overlay.reinit_with_subj_and_clip(std::slice::from_ref(&face), clip.as_slice());
                    overlay.overlay(OverlayRule::Difference, FillRule::NonZero)
                }
            };
            dropped += before - clip.len;
            let want = face.overlay(&all, OverlayRule::Difference, FillRule::NonZero);
            let area = |shapes: &[Vec<Contour>]| -> f64 {
                shapes.iter().flatten().map(|c| signed_area(c)).sum()
            };
            assert!(
                (area(&got) - area(&want)).abs() < 1e-7,
                "case {case}: {} vs {}\nface {face:?}\nclips {all:?}",
                area(&got),
                area(&want)
            );
            let winding = |rings: &[Contour], p: [f64; 2]| -> i32 {
                rings
                    .iter()
                    .filter(|r| ring_contains(r, p))
                    .map(|r| if signed_area(r) > 0.0 { 1 } else { -1 })
                    .sum()
            };
            for _ in 0..100 {
                // Over everything a face can reach, off the grid's lines, so no probe
                // lies on a boundary.
                let p = [
                    rng.below(25) as f64 * 0.5 - 2.0 + 0.123_456,
                    rng.below(17) as f64 * 0.5 - 1.0 + 0.234_567,
                ];
                let visible = ring_contains(&face, p) && winding(&all, p) == 0;
                let shown = got.iter().flatten().filter(|r| ring_contains(r, p)).count() % 2 == 1;
                assert_eq!(
                    shown, visible,
                    "case {case} at {p:?}: {got:?}\nclips {all:?}"
                );
            }
        }
        // Both ways taken often, and rings dropped.
        assert!(
            (200..550).contains(&cut) && dropped > 1000,
            "{cut} of 600 by cutting, {dropped} rings dropped"
        );
    }

    /// A face that is not convex keeps every occluder: a ring beyond one of its edge
    /// lines may still lie over another part of it (here in the L's upper arm, beyond the
    /// line of the step).
    #[test]
    fn a_face_not_convex_keeps_its_occluders() {
        let l = convex::l_shape();
        let mut clip = Rings::default();
        clip.push(&[[0.0, 1.2], [0.8, 1.2], [0.8, 1.8], [0.0, 1.8]]);
        assert!(outside_an_edge(&l, orientation(&l), &clip.as_slice()[0]));
        assert!(one_ring_difference(&l, &mut clip, 1e-9).is_none());
        assert_eq!(clip.len, 1);
    }

    #[test]
    fn half_plane_clip_keeps_the_inside() {
        let sq = vec![[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]];
        let mut c = Vec::new();
        clip_half_plane_into(&sq, [-1.0, 0.0, 1.0], &mut c); // x ≤ 1
        let area = crate::scene::signed_area(&c);
        assert!((area - 2.0).abs() < 1e-12, "{c:?}");
    }
}
