//! Profiled solids: a part's region bevelled or inflated across its slab.
//!
//! A profile is sampled at levels `(δ_j, h_j)`: at distance `δ_j` inside the outline the
//! solid's front surface stands `h_j × d/2` in front of the slab's middle and its back
//! surface as far behind (`h` rises from the outline to 1, so the solid touches both faces
//! of the slab). Each level is the region inset by `δ_j` (i_overlay's outline offset with
//! round joins: the level sets of the region's distance transform); consecutive levels are
//! joined by a band, and the innermost level is a flat cap. A band between one ring and
//! the one ring inside it is lofted, a strip of triangles each spanning both rings (over
//! convex rings their convex hull, so that a convex outline gives a convex solid, whose
//! faces the renderer need not test against each other); a band whose level changes
//! topology (a lobe splits off, a hole meets the outline) is triangulated by earcut. Level
//! 0 is the region's outline simplified to the tolerance like every inset ring (a subset
//! of its points, so within the tolerance of the region; as drawn where the simplified
//! one cannot be lofted): a flattened curve has many more points than a surface within
//! the tolerance needs, and each is a column of facets down every band. The input view
//! never shows it: the renderer draws a profiled part from there as its region, exactly. A round profile samples an ellipse over the distance
//! (`δ = R (1 − cos θ)`, `h ∝ sin θ`, `R` the inscribed radius), as Igarashi et al.'s Teddy
//! (1999) and Dvorožňák et al.'s Monster Mash (2020) inflate a drawn region: a rod of even
//! width gets an elliptic cross-section and a disc a dome. A bevel rounds the outline's
//! front and back edges by a quarter ellipse and keeps straight walls between them.
//!
//! Limits: the distance transform is global, so a narrow neck of a wide part is thicker
//! than a body of revolution would be (its depth follows the distance to the outline, not
//! the local width). The number of levels follows the tolerance (chord error of the
//! sampled ellipse), between [`MIN_LEVELS`] and [`MAX_LEVELS`]; each inset ring is
//! simplified to the tolerance where every band can then be lofted (a strip with no fold
//! proves the rings nested), else to a third of the gap between levels. A profile that would need more than
//! [`MAX_PROFILE_VERTICES`] vertices, or whose bands do not close, is left flat.

use std::collections::HashMap;

use clipflip_geom::{ring_area, ring_contains, Frame, Region, P3};
use clipflip_structure::Profile;
use i_overlay::mesh::float::outline::offset::OutlineOffset;
use i_overlay::mesh::float::style::{LineJoin, OutlineStyle};

use crate::mesh::{FaceKind, FaceTag, Facet, Mesh};
use crate::Tone;

/// Fewest steps a round profile is sampled in (its 75° in steps of 25° at most; a bevel's
/// quarter turn takes one fewer). More where the tolerance needs them: the steps follow
/// the chord error of the profile's ellipse. The renderer draws no crease between the
/// facets of a profile, so coarse steps read as one smooth surface with flat tones.
pub const MIN_LEVELS: usize = 3;
/// Most levels a profile is sampled at.
pub const MAX_LEVELS: usize = 8;
/// Most vertices one profiled instance may have (all levels, both sides).
pub const MAX_PROFILE_VERTICES: usize = 200_000;

/// The highest angle of a round profile's ellipse that is sampled; the rest is the flat
/// top cap (the inset at `R (1 − cos θ)` of a disc is a disc of `R cos θ`: 26 % of `R`).
const ROUND_TOP: f64 = 75.0 * std::f64::consts::PI / 180.0;

/// A profile sampled for one instance: `(δ, h)` pairs, `δ` from 0 ascending, `h` in
/// `[0, 1]` ascending, the last `h` = 1.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Levels(pub Vec<[f64; 2]>);

impl Levels {
    /// The height share at distance `delta` from the outline (piecewise linear between
    /// levels; 1 beyond the last).
    pub fn height_at(&self, delta: f64) -> f64 {
        let l = &self.0;
        match l.iter().position(|s| s[0] >= delta) {
            None => 1.0,
            Some(0) => l.first().map_or(1.0, |s| s[1]),
            Some(k) => {
                let ([d0, h0], [d1, h1]) = (l[k - 1], l[k]);
                if d1 > d0 {
                    h0 + (h1 - h0) * (delta - d0) / (d1 - d0)
                } else {
                    h1
                }
            }
        }
    }
}

/// The levels of `profile` for a region of inscribed radius `r`, a slab of half depth
/// `half`, sampled to `tol`; `None` when the profile is flat or too small to see.
pub(crate) fn levels(profile: &Profile, r: f64, half: f64, tol: f64) -> Option<Levels> {
    let steps = |angle: f64, rho: f64, min: usize| -> usize {
        // Chord error of an arc of radius rho in steps of a: rho (1 − cos(a/2)) ≤ tol.
        let c = (1.0 - tol / rho.max(1e-12)).clamp(-1.0, 1.0);
        let a = 2.0 * c.acos();
        let n = if a > 0.0 {
            (angle / a).ceil() as usize
        } else {
            MAX_LEVELS
        };
        n.clamp(min, MAX_LEVELS)
    };
    match *profile {
        Profile::Flat => None,
        Profile::Round => {
            if r < 2.0 * tol || half <= 0.0 {
                return None;
            }
            let k = steps(ROUND_TOP, r.max(half), MIN_LEVELS);
            let top = ROUND_TOP.sin();
            Some(Levels(
                (0..=k)
                    .map(|j| {
                        let t = ROUND_TOP * j as f64 / k as f64;
                        [r * (1.0 - t.cos()), t.sin() / top]
                    })
                    .collect(),
            ))
        }
        Profile::Bevel { radius } => {
            let depth = (radius * 2.0 * half).min(half);
            let inplane = depth.min(0.8 * r);
            if inplane < tol || depth < tol {
                return None;
            }
            let k = steps(
                std::f64::consts::FRAC_PI_2,
                inplane.max(depth),
                MIN_LEVELS - 1,
            );
            Some(Levels(
                (0..=k)
                    .map(|j| {
                        let t = std::f64::consts::FRAC_PI_2 * j as f64 / k as f64;
                        [
                            inplane * (1.0 - t.cos()),
                            ((half - depth + depth * t.sin()) / half).clamp(0.0, 1.0),
                        ]
                    })
                    .collect(),
            ))
        }
    }
}

/// A ring of one level in the view frame's `(u, v)`, outer rings counter-clockwise and
/// holes clockwise.
struct LevelRing {
    pts: Vec<[f64; 2]>,
    hole: bool,
    /// `|area|`, for nesting.
    area: f64,
}

/// The region in `(u, v)` (`v = −y`), outer counter-clockwise, holes clockwise, with
/// repeated and exactly collinear points dropped (as earcut drops them; the shape is the
/// same, and every level then keeps every point it has).
fn base_shape(region: &Region) -> Vec<Vec<[f64; 2]>> {
    region
        .rings()
        .enumerate()
        .map(|(k, ring)| {
            let mut pts: Vec<[f64; 2]> = ring.points().iter().map(|p| [p.x, -p.y]).collect();
            pts.dedup();
            while pts.len() > 1 && pts.first() == pts.last() {
                pts.pop();
            }
            let mut changed = true;
            while changed && pts.len() > 3 {
                changed = false;
                let n = pts.len();
                let keep: Vec<bool> = (0..n)
                    .map(|i| {
                        let (a, b, c) = (pts[(i + n - 1) % n], pts[i], pts[(i + 1) % n]);
                        (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]) != 0.0
                    })
                    .collect();
                if keep.iter().any(|k| !k) {
                    changed = true;
                    let mut it = keep.iter();
                    pts.retain(|_| *it.next().unwrap_or(&true));
                }
            }
            let ccw = ring_area(&pts) > 0.0;
            if ccw == (k > 0) {
                pts.reverse();
            }
            pts
        })
        .collect()
}

/// Douglas–Peucker on a closed ring, keeping at least three points.
fn simplify_ring(pts: &[[f64; 2]], tol: f64) -> Vec<[f64; 2]> {
    let n = pts.len();
    if n <= 4 || tol <= 0.0 {
        return pts.to_vec();
    }
    // Split at the point farthest from the first.
    let far = (1..n)
        .max_by(|&a, &b| {
            let d = |i: usize| (pts[i][0] - pts[0][0]).hypot(pts[i][1] - pts[0][1]);
            d(a).total_cmp(&d(b))
        })
        .unwrap_or(n / 2);
    let mut keep = vec![false; n];
    keep[0] = true;
    keep[far] = true;
    fn dp(pts: &[[f64; 2]], idx: &[usize], tol: f64, keep: &mut [bool]) {
        if idx.len() < 3 {
            return;
        }
        let (a, b) = (pts[idx[0]], pts[idx[idx.len() - 1]]);
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let len = dx.hypot(dy);
        let mut best = (0.0, 0);
        for (k, &i) in idx.iter().enumerate().take(idx.len() - 1).skip(1) {
            let p = pts[i];
            let d = if len > 0.0 {
                ((p[0] - a[0]) * dy - (p[1] - a[1]) * dx).abs() / len
            } else {
                (p[0] - a[0]).hypot(p[1] - a[1])
            };
            if d > best.0 {
                best = (d, k);
            }
        }
        if best.0 > tol {
            keep[idx[best.1]] = true;
            dp(pts, &idx[..=best.1], tol, keep);
            dp(pts, &idx[best.1..], tol, keep);
        }
    }
    let first: Vec<usize> = (0..=far).collect();
    let second: Vec<usize> = (far..n).chain(std::iter::once(0)).collect();
    dp(pts, &first, tol, &mut keep);
    dp(pts, &second, tol, &mut keep);
    let out: Vec<[f64; 2]> = (0..n).filter(|&i| keep[i]).map(|i| pts[i]).collect();
    if out.len() >= 3 {
        out
    } else {
        pts.to_vec()
    }
}

/// The region inset by `delta`, as rings (outer counter-clockwise, holes clockwise).
fn inset(shape: &[Vec<[f64; 2]>], delta: f64, tol: f64) -> Vec<LevelRing> {
    // Round joins in segments of at most 2·sqrt(2·tol·δ) (chord error ≤ tol); the
    // parameter is segment length over radius.
    let step = (2.0 * (2.0 * tol / delta.max(1e-12)).sqrt()).clamp(0.05, 1.0);
    let style = OutlineStyle::new(-delta).line_join(LineJoin::Round(step));
    let shapes = vec![shape.to_vec()].outline(&style);
    let mut out = Vec::new();
    for s in shapes {
        for (k, ring) in s.into_iter().enumerate() {
            if ring.len() < 3 {
                continue;
            }
            let mut pts = simplify_ring(&ring, tol);
            let a = ring_area(&pts);
            let hole = k > 0;
            if (a > 0.0) == hole {
                pts.reverse();
            }
            out.push(LevelRing {
                pts,
                hole,
                area: a.abs(),
            });
        }
    }
    out
}

/// The inscribed radius, estimated as the largest distance to the outline over a grid
/// of [`RADIUS_GRID`]² points (low by at most half a grid step; the levels only need it
/// roughly, and the top level is shrunk until it has area).
fn inscribed_radius(region: &Region) -> f64 {
    let b = region.bbox();
    let (w, h) = (b.width(), b.height());
    let mut best = 0.0f64;
    for i in 0..RADIUS_GRID {
        for j in 0..RADIUS_GRID {
            let p = clipflip_geom::Point::new(
                b.x0 + w * (i as f64 + 0.5) / RADIUS_GRID as f64,
                b.y0 + h * (j as f64 + 0.5) / RADIUS_GRID as f64,
            );
            if region.contains(p) {
                best = best.max(region.distance_to_outline(p));
            }
        }
    }
    best
}

/// Grid points per side for [`inscribed_radius`].
const RADIUS_GRID: usize = 24;

/// Whether `profile` is too small to see on `region` over `w ∈ [back, front]` at `tol`
/// (a round part's inscribed radius under twice the tolerance, a bevel narrower than it):
/// [`profiled`] then leaves it flat, as it would look anyway.
pub(crate) fn too_small(
    region: &Region,
    front: f64,
    back: f64,
    profile: &Profile,
    tol: f64,
) -> bool {
    levels(profile, inscribed_radius(region), 0.5 * (front - back), tol).is_none()
}

/// A profiled solid of `region` over `w ∈ [back, front]`, or `None` when the profile
/// leaves it flat (too small to see, too many vertices, a band that did not close).
pub(crate) fn profiled(
    region: &Region,
    front: f64,
    back: f64,
    frame: &Frame,
    profile: &Profile,
    tol: f64,
) -> Option<(Mesh, Levels)> {
    let base = base_shape(region);
    if base.iter().any(|r| r.len() < 3) {
        return None;
    }
    let half = 0.5 * (front - back);
    let mid = 0.5 * (front + back);
    let r = inscribed_radius(region);
    let lv = levels(profile, r, half, tol)?;
    // Where an inset changes topology (a hole's level meets the outline's, a lobe
    // vanishes) two levels' rings can pass too close for earcut, which then leaves a gap
    // and the solid does not close: the levels are tried again a little further out,
    // where the rings meet elsewhere.
    //
    // First with every ring, the outline too, simplified to the tolerance (few facets;
    // accepted only when every band could be lofted, which proves the rings nested), then
    // the outline to half of it, then as drawn; then the inset rings simplified to a share
    // of the gap between levels (rings that keep their order wherever they are).
    let coarse: Vec<Vec<[f64; 2]>> = base.iter().map(|r| simplify_ring(r, tol)).collect();
    let finer: Vec<Vec<[f64; 2]>> = base.iter().map(|r| simplify_ring(r, 0.5 * tol)).collect();
    let mut tries = vec![(&coarse, true, 1.0)];
    if finer != coarse {
        tries.push((&finer, true, 1.0));
    }
    if base != finer {
        tries.push((&base, true, 1.0));
    }
    tries.extend([
        (&base, false, 1.0),
        (&base, false, 0.93),
        (&base, false, 0.85),
    ]);
    tries.into_iter().find_map(|(outline, loose, scale)| {
        let mut l = lv.clone();
        for s in &mut l.0 {
            s[0] *= scale;
        }
        build_levels(region, &base, outline, mid, half, frame, l, tol, loose)
    })
}

/// [`profiled`] at the given levels, insets of `base` joined to `outline` (level 0:
/// `base` itself, or simplified to `tol`); `loose`: inset rings simplified to `tol`, and
/// every band lofted (else `None`).
#[allow(clippy::too_many_arguments)]
fn build_levels(
    region: &Region,
    base: &[Vec<[f64; 2]>],
    outline: &[Vec<[f64; 2]>],
    mid: f64,
    half: f64,
    frame: &Frame,
    mut lv: Levels,
    tol: f64,
    loose: bool,
) -> Option<(Mesh, Levels)> {
    let k = lv.0.len() - 1;

    // Level rings; level 0 is the outline. The top level must leave something: it
    // is sampled below the inscribed radius, but bisection and offsets are approximate.
    let mut rings: Vec<Vec<LevelRing>> = Vec::with_capacity(k + 1);
    rings.push(
        outline
            .iter()
            .enumerate()
            .map(|(i, pts)| LevelRing {
                pts: pts.clone(),
                hole: i > 0,
                area: ring_area(pts).abs(),
            })
            .collect(),
    );
    for j in 1..=k {
        let gap = (lv.0[j][0] - lv.0[j - 1][0]).min(if j < k {
            lv.0[j + 1][0] - lv.0[j][0]
        } else {
            f64::INFINITY
        });
        let level_tol = if loose { tol } else { tol.min(0.3 * gap) };
        let mut level = inset(base, lv.0[j][0], level_tol);
        if level.is_empty() && j == k {
            // Shrink the top level until it has area.
            for _ in 0..6 {
                lv.0[j][0] = 0.5 * (lv.0[j][0] + lv.0[j - 1][0]);
                level = inset(base, lv.0[j][0], level_tol);
                if !level.is_empty() {
                    break;
                }
            }
        }
        if level.is_empty() {
            return None;
        }
        rings.push(level);
    }
    let total: usize = rings.iter().flatten().map(|r| r.pts.len()).sum();
    if 2 * total > MAX_PROFILE_VERTICES {
        return None;
    }

    // Vertices: per level, per ring, per point, a front and a back copy (one vertex
    // when the level lies on the slab's middle).
    let mut mesh = Mesh::default();
    let mut ids: Vec<Vec<Vec<[u32; 2]>>> = Vec::with_capacity(k + 1);
    for (j, level) in rings.iter().enumerate() {
        let h = lv.0[j][1];
        let mut lids = Vec::with_capacity(level.len());
        for ring in level {
            let mut rids = Vec::with_capacity(ring.pts.len());
            for p in &ring.pts {
                let f = mesh.positions.len() as u32;
                mesh.positions
                    .push(frame.to_world(P3::new(p[0], p[1], mid + half * h)));
                let b = if h > 0.0 {
                    mesh.positions
                        .push(frame.to_world(P3::new(p[0], p[1], mid - half * h)));
                    f + 1
                } else {
                    f
                };
                rids.push([f, b]);
            }
            lids.push(rids);
        }
        ids.push(lids);
    }

    let add_facet =
        |mesh: &mut Mesh, rings: Vec<Vec<u32>>, tris: &[[u32; 3]], cap: Option<FaceKind>| {
            let index = mesh.facets.len() as u32;
            let n = mesh.normal_of(&rings[0]);
            let kind = cap.unwrap_or(FaceKind::Band);
            // Facets facing the input viewer keep the fill (so the input view paints exactly
            // like the clipart); those facing away are toned below, by smoothed normals.
            let tone = match kind {
                FaceKind::Back => Tone::Dark,
                _ if frame.vector_to_view(n).z >= 0.0 => Tone::Fill,
                _ => Tone::Dark,
            };
            mesh.facets.push(Facet { rings, tone, kind });
            for t in tris {
                mesh.triangles.push(*t);
                mesh.tags.push(FaceTag {
                    kind,
                    wall: index,
                    tone,
                });
            }
        };

    // Bands between consecutive levels, then the top cap, each face triangulated once and
    // used for the front side as is and mirrored for the back.
    let mut walls_from: Vec<(u32, u32)> = Vec::new();
    for j in 0..=k {
        let faces: Vec<Vec<(usize, usize, bool)>> = if j < k {
            band_faces(&rings[j], &rings[j + 1])
        } else {
            band_faces(&rings[k], &[])
        }
        .into_iter()
        .map(|f| f.into_iter().map(|(l, i, r)| (j + l, i, r)).collect())
        .collect();
        for face in faces {
            // The face's rings, its outer one first, as earcut's flat input; each point's
            // level and vertex ids.
            let mut flat: Vec<f64> = Vec::new();
            let mut holes = Vec::new();
            let mut vid: Vec<[u32; 2]> = Vec::new();
            let mut vlevel: Vec<usize> = Vec::new();
            let mut rings_f: Vec<Vec<u32>> = Vec::new();
            let mut rings_b: Vec<Vec<u32>> = Vec::new();
            for (n, &(lvl, ri, reverse)) in face.iter().enumerate() {
                if n > 0 {
                    holes.push(vid.len());
                }
                let ring = &rings[lvl][ri];
                let order: Vec<usize> = if reverse {
                    (0..ring.pts.len()).rev().collect()
                } else {
                    (0..ring.pts.len()).collect()
                };
                let mut rf = Vec::with_capacity(order.len());
                let mut rb = Vec::with_capacity(order.len());
                for i in order {
                    flat.extend(ring.pts[i]);
                    let id = ids[lvl][ri][i];
                    vid.push(id);
                    vlevel.push(lvl);
                    rf.push(id[0]);
                    rb.push(id[1]);
                }
                rb.reverse();
                rings_f.push(rf);
                rings_b.push(rb);
            }
            // A band between one ring and one ring inside it (the usual case) is lofted:
            // a strip of triangles each spanning both rings, which over convex rings is
            // their convex hull (no fold, and coplanar pairs merge into trapezoids).
            // Anything else, or a strip that would fold in the plane, is left to earcut.
            let lofted = match face.as_slice() {
                [_, _] if j < k => {
                    let n0 = holes[0];
                    let outer: Vec<usize> = (0..n0).collect();
                    // The inner ring runs clockwise as the face's hole: counter-clockwise
                    // reversed.
                    let inner: Vec<usize> = (n0..vid.len()).rev().collect();
                    loft(&flat, &outer, &inner)
                }
                _ => None,
            };
            let idx = match lofted {
                Some(idx) => idx,
                // Loose rings may cross where they could not be lofted.
                None if loose && j < k => return None,
                None => earcutr::earcut(&flat, &holes, 2).ok()?,
            };
            if idx.is_empty() {
                return None;
            }
            let at = |i: usize| [flat[2 * i], flat[2 * i + 1]];
            let area2: f64 = idx
                .chunks_exact(3)
                .map(|t| {
                    let (a, b, c) = (at(t[0]), at(t[1]), at(t[2]));
                    (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1])
                })
                .sum();
            let mut tris: Vec<[usize; 3]> = idx
                .chunks_exact(3)
                .map(|t| {
                    if area2 < 0.0 {
                        [t[0], t[2], t[1]]
                    } else {
                        [t[0], t[1], t[2]]
                    }
                })
                .collect();
            if j == 0 && lv.0[0][1] == 0.0 {
                // An edge between two points of the outline, where the outline is the
                // slab's middle line, would pinch the front and back surfaces together
                // along a chord (and a triangle with every corner on it would be a fin
                // of no thickness): split every such chord at its middle, lifted to the
                // profile's height there, so that the solid stays closed and the outline
                // keeps all its points.
                let mut edge: HashMap<(usize, usize), usize> = HashMap::new();
                for (ti, t) in tris.iter().enumerate() {
                    for e in 0..3 {
                        edge.insert((t[e], t[(e + 1) % 3]), ti);
                    }
                }
                let mut chords: Vec<(usize, usize)> = edge
                    .keys()
                    .filter(|&&(a, b)| {
                        a < b && vlevel[a] == 0 && vlevel[b] == 0 && edge.contains_key(&(b, a))
                    })
                    .copied()
                    .collect();
                chords.sort_unstable();
                for (a, b) in chords {
                    let (Some(&t1), Some(&t2)) = (edge.get(&(a, b)), edge.get(&(b, a))) else {
                        continue;
                    };
                    let c = [0, 1].map(|x| 0.5 * (flat[2 * a + x] + flat[2 * b + x]));
                    let dist = region.distance_to_outline(clipflip_geom::Point::new(c[0], -c[1]));
                    let h = lv.height_at(dist).max(1e-9);
                    let f = mesh.positions.len() as u32;
                    mesh.positions
                        .push(frame.to_world(P3::new(c[0], c[1], mid + half * h)));
                    mesh.positions
                        .push(frame.to_world(P3::new(c[0], c[1], mid - half * h)));
                    let m = vid.len();
                    vid.push([f, f + 1]);
                    vlevel.push(1);
                    flat.extend(c);
                    let apex = |t: [usize; 3], p: usize| {
                        let k = t.iter().position(|&i| i == p).unwrap_or(0);
                        t[(k + 2) % 3]
                    };
                    let (x, y) = (apex(tris[t1], a), apex(tris[t2], b));
                    for t in [tris[t1], tris[t2]] {
                        for e in 0..3 {
                            edge.remove(&(t[e], t[(e + 1) % 3]));
                        }
                    }
                    tris[t1] = [a, m, x];
                    tris[t2] = [b, m, y];
                    let (t3, t4) = (tris.len(), tris.len() + 1);
                    tris.push([m, b, x]);
                    tris.push([m, a, y]);
                    for ti in [t1, t2, t3, t4] {
                        let t = tris[ti];
                        for e in 0..3 {
                            edge.insert((t[e], t[(e + 1) % 3]), ti);
                        }
                    }
                }
            }
            if j == 0 && lv.0[0][1] > 0.0 {
                // Walls along the outline where the band meets it.
                let mut directed: HashMap<(usize, usize), i32> = HashMap::new();
                for t in &tris {
                    for e in 0..3 {
                        *directed.entry((t[e], t[(e + 1) % 3])).or_default() += 1;
                    }
                }
                for t in &tris {
                    for e in 0..3 {
                        let (a, b) = (t[e], t[(e + 1) % 3]);
                        if vlevel[a] == 0 && vlevel[b] == 0 && !directed.contains_key(&(b, a)) {
                            walls_from.push((vid[a][0], vid[b][0]));
                            walls_from.push((vid[a][1], vid[b][1]));
                        }
                    }
                }
            }
            let cap = (j == k).then_some(FaceKind::Front);
            // On the bands one facet per triangle (each is its own plane) or per pair of
            // coplanar triangles making a convex quad (a band along a straight stretch of
            // the outline is planar: half the faces to draw); the top cap is one planar
            // polygon.
            if j == k {
                let tf: Vec<[u32; 3]> = tris.iter().map(|t| t.map(|i| vid[i][0])).collect();
                add_facet(&mut mesh, rings_f.clone(), &tf, cap);
                let tb: Vec<[u32; 3]> = tris
                    .iter()
                    .map(|t| [vid[t[0]][1], vid[t[2]][1], vid[t[1]][1]])
                    .collect();
                add_facet(&mut mesh, rings_b, &tb, Some(FaceKind::Back));
            } else {
                let front: Vec<[u32; 3]> = tris.iter().map(|t| t.map(|i| vid[i][0])).collect();
                for (ring, pair) in planar_pairs(&mesh.positions, &front) {
                    add_facet(&mut mesh, vec![ring], &pair, None);
                }
                let back: Vec<[u32; 3]> = tris
                    .iter()
                    .map(|t| [vid[t[0]][1], vid[t[2]][1], vid[t[1]][1]])
                    .collect();
                for (ring, pair) in planar_pairs(&mesh.positions, &back) {
                    add_facet(&mut mesh, vec![ring], &pair, None);
                }
            }
        }
    }
    tone_back_bands(&mut mesh, frame);
    // Walls: (front a → front b) and (back a → back b) were pushed in pairs.
    for pair in walls_from.chunks_exact(2) {
        let ((fa, fb), (ba, bb)) = (pair[0], pair[1]);
        let (pa, pb) = (
            frame.to_view(mesh.positions[fa as usize]),
            frame.to_view(mesh.positions[fb as usize]),
        );
        let (dx, dy) = (pb.x - pa.x, pb.y - pa.y);
        let len = dx.hypot(dy).max(f64::MIN_POSITIVE);
        let tone = Tone::of_wall(dy / len, -dx / len);
        mesh.push_wall([ba, bb, fb, fa], tone);
    }
    if !mesh.open_edges().is_empty() || mesh.volume() <= 0.0 {
        return None;
    }
    // A fold far below the tolerance cannot be seen, and the faces' tests against each
    // other are what a curved part costs a view.
    let extent = mesh.bounds().map_or(0.0, |(lo, hi)| (hi - lo).amax());
    mesh.convex = mesh.supports_every_plane(1e-7 * extent);
    Some((mesh, lv))
}

/// A strip of triangles between the counter-clockwise ring `outer` and the
/// counter-clockwise ring `inner` lying inside it (indices into `flat`, x y pairs), each
/// triangle with corners on both rings, counter-clockwise; `None` when no strip without a
/// fold was found.
///
/// Over two convex rings the strip merges their edges by direction (as the convex hull of
/// two convex polygons in parallel planes is made): each edge of one ring is joined to the
/// other ring's vertex farthest out along the edge's normal. Otherwise the strip advances
/// on the ring whose next diagonal is shorter (Fuchs, Kedem and Uselton's greedy rule).
/// Either way every triangle must turn counter-clockwise: the strip's boundary is the two
/// nested rings, so triangles all positively oriented cover the annulus between them
/// exactly once (the degree of the map), a valid triangulation.
fn loft(flat: &[f64], outer: &[usize], inner: &[usize]) -> Option<Vec<usize>> {
    let at = |i: usize| [flat[2 * i], flat[2 * i + 1]];
    let cross = |a: [f64; 2], b: [f64; 2], c: [f64; 2]| {
        (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1])
    };
    let (n, m) = (outer.len(), inner.len());
    if n < 3 || m < 3 {
        return None;
    }
    let ring = |r: &[usize]| -> Vec<[f64; 2]> { r.iter().map(|&i| at(i)).collect() };
    let (a, b) = (ring(outer), ring(inner));
    let convex = |p: &[[f64; 2]]| {
        let k = p.len();
        (0..k).all(|i| cross(p[i], p[(i + 1) % k], p[(i + 2) % k]) >= 0.0)
    };
    // The size of the rings, for the fold test's tolerance.
    let scale = a
        .iter()
        .fold(0.0f64, |s, p| s.max(p[0].abs()).max(p[1].abs()))
        .max(1e-300);
    let min_area = 1e-12 * scale * scale;
    let mut tris: Vec<usize> = Vec::with_capacity(3 * (n + m));
    if convex(&a) && convex(&b) {
        // Start both at their lowest vertex (the leftmost of ties): the edge leaving it
        // has a direction in [0, π), and the directions then grow by each turn to < 2π.
        let lowest = |p: &[[f64; 2]]| {
            (0..p.len())
                .min_by(|&x, &y| {
                    p[x][1]
                        .total_cmp(&p[y][1])
                        .then(p[x][0].total_cmp(&p[y][0]))
                })
                .unwrap_or(0)
        };
        let angles = |p: &[[f64; 2]], s: usize| -> Vec<f64> {
            let k = p.len();
            let dir = |i: usize| {
                let (u, v) = (p[(s + i) % k], p[(s + i + 1) % k]);
                [v[0] - u[0], v[1] - u[1]]
            };
            let d0 = dir(0);
            let mut acc = d0[1].atan2(d0[0]);
            let mut out = Vec::with_capacity(k);
            out.push(acc);
            for i in 1..k {
                let (u, v) = (dir(i - 1), dir(i));
                acc += (u[0] * v[1] - u[1] * v[0]).atan2(u[0] * v[0] + u[1] * v[1]);
                out.push(acc);
            }
            out
        };
        let (sa, sb) = (lowest(&a), lowest(&b));
        let (ta, tb) = (angles(&a, sa), angles(&b, sb));
        let (mut i, mut j) = (0, 0);
        while i < n || j < m {
            let take_a = j == m || (i < n && ta[i] <= tb[j]);
            if take_a {
                tris.extend([
                    outer[(sa + i) % n],
                    outer[(sa + i + 1) % n],
                    inner[(sb + j) % m],
                ]);
                i += 1;
            } else {
                tris.extend([
                    outer[(sa + i) % n],
                    inner[(sb + j + 1) % m],
                    inner[(sb + j) % m],
                ]);
                j += 1;
            }
        }
    } else {
        let d2 = |p: [f64; 2], q: [f64; 2]| (p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2);
        let sb = (0..m)
            .min_by(|&x, &y| d2(a[0], b[x]).total_cmp(&d2(a[0], b[y])))
            .unwrap_or(0);
        let (mut i, mut j) = (0, 0);
        while i < n || j < m {
            let (p, q) = (a[i % n], b[(sb + j) % m]);
            let (p1, q1) = (a[(i + 1) % n], b[(sb + j + 1) % m]);
            let ok_a = i < n && cross(p, p1, q) > min_area;
            let ok_b = j < m && cross(p, q1, q) > min_area;
            let take_a = match (ok_a, ok_b) {
                (true, true) => d2(p1, q) <= d2(p, q1),
                (true, false) => true,
                (false, true) => false,
                (false, false) => return None,
            };
            if take_a {
                tris.extend([outer[i % n], outer[(i + 1) % n], inner[(sb + j) % m]]);
                i += 1;
            } else {
                tris.extend([outer[i % n], inner[(sb + j + 1) % m], inner[(sb + j) % m]]);
                j += 1;
            }
        }
    }
    tris.chunks_exact(3)
        .all(|t| cross(at(t[0]), at(t[1]), at(t[2])) > min_area)
        .then_some(tris)
}

/// The triangles as facets: each with its neighbour across an edge where the two are
/// coplanar (to rounding) and make a convex quad, else alone. Returns each facet's ring
/// (counter-clockwise from outside) and its triangles.
fn planar_pairs(pos: &[P3], tris: &[[u32; 3]]) -> Vec<(Vec<u32>, Vec<[u32; 3]>)> {
    let normal = |t: &[u32; 3]| {
        let [a, b, c] = t.map(|i| pos[i as usize]);
        (b - a).cross(&(c - a))
    };
    let mut edge: HashMap<(u32, u32), usize> = HashMap::new();
    for (ti, t) in tris.iter().enumerate() {
        for e in 0..3 {
            edge.insert((t[e], t[(e + 1) % 3]), ti);
        }
    }
    let mut used = vec![false; tris.len()];
    let mut out = Vec::with_capacity(tris.len());
    for ti in 0..tris.len() {
        if used[ti] {
            continue;
        }
        used[ti] = true;
        let t = tris[ti];
        let n = normal(&t);
        let mut merged = None;
        for e in 0..3 {
            let (a, b, c) = (t[e], t[(e + 1) % 3], t[(e + 2) % 3]);
            let Some(&ui) = edge.get(&(b, a)) else {
                continue;
            };
            if used[ui] {
                continue;
            }
            let u = tris[ui];
            let m = normal(&u);
            let scale = n.norm() * m.norm();
            if scale.is_nan()
                || scale <= 0.0
                || n.cross(&m).norm() > 1e-9 * scale
                || n.dot(&m) <= 0.0
            {
                continue;
            }
            let k = u.iter().position(|&i| i == a).unwrap_or(0);
            let d = u[(k + 1) % 3];
            // The quad a → d → b → c, convex where every corner turns the same way as
            // the triangles (their normal).
            let q = [a, d, b, c];
            let convex = (0..4).all(|i| {
                let (p0, p1, p2) = (
                    pos[q[i] as usize],
                    pos[q[(i + 1) % 4] as usize],
                    pos[q[(i + 2) % 4] as usize],
                );
                (p1 - p0).cross(&(p2 - p1)).dot(&n) > 0.0
            });
            if convex {
                used[ui] = true;
                merged = Some((q.to_vec(), vec![t, u]));
                break;
            }
        }
        out.push(merged.unwrap_or_else(|| (t.to_vec(), vec![t])));
    }
    out
}

/// Tones the band facets turned away from the input viewer by the surface's smoothed
/// normal (the sum of its corners' vertex normals, each the area-weighted sum over the
/// facets around it) rather than by the facet's own: a band's triangles alternate
/// between two rings and tilt either way, and toned one by one they would speckle
/// where two tones meet. Cel shading wants few bands with clean borders.
fn tone_back_bands(mesh: &mut Mesh, frame: &Frame) {
    let mut vn = vec![clipflip_geom::V3::zeros(); mesh.positions.len()];
    for f in &mesh.facets {
        let n = mesh.normal_of(&f.rings[0]);
        for &i in f.rings.iter().flatten() {
            vn[i as usize] += n;
        }
    }
    for f in &mut mesh.facets {
        if f.kind != FaceKind::Band || f.tone == Tone::Fill {
            continue;
        }
        let n: clipflip_geom::V3 = f.rings[0].iter().map(|&i| vn[i as usize]).sum();
        f.tone = band_tone(frame.vector_to_view(n));
    }
    for t in &mut mesh.tags {
        if t.kind == FaceKind::Band {
            t.tone = mesh.facets[t.wall as usize].tone;
        }
    }
}

/// The tone of a surface turned away from the input viewer by its normal `n` in the
/// view frame: the wall tone of its direction across the view (light facing up, mid
/// facing sideways, dark facing down), or the back cap's where it faces mostly away.
fn band_tone(n: clipflip_geom::V3) -> Tone {
    let toward = n.z;
    let across = n.x.hypot(n.y);
    if across == 0.0 {
        return Tone::Dark;
    }
    if across < -toward {
        Tone::Dark
    } else {
        Tone::of_wall(n.x / across, n.y / across)
    }
}

/// The faces of the band between levels `a` (outer) and `b` (inner), as lists of
/// `(level, ring, reverse)` with the face's outer ring first: every outer ring of `a`
/// with what lies directly inside it, and every hole of `b` with the holes of `a` inside
/// it (see the module docs). With `b` empty, the faces of `a` itself (the top cap).
fn band_faces(a: &[LevelRing], b: &[LevelRing]) -> Vec<Vec<(usize, usize, bool)>> {
    // Level indices are relative: 0 = a, 1 = b; the caller's levels are j and j + 1.
    let all: Vec<(usize, usize, &LevelRing)> = a
        .iter()
        .enumerate()
        .map(|(i, r)| (0, i, r))
        .chain(b.iter().enumerate().map(|(i, r)| (1, i, r)))
        .collect();
    let parent: Vec<Option<usize>> = all
        .iter()
        .enumerate()
        .map(|(x, &(_, _, rx))| {
            let p = rx.pts[0];
            all.iter()
                .enumerate()
                .filter(|&(y, &(_, _, ry))| {
                    y != x && ry.area > rx.area && ring_contains(&ry.pts, p)
                })
                .min_by(|(_, (_, _, r1)), (_, (_, _, r2))| r1.area.total_cmp(&r2.area))
                .map(|(y, _)| y)
        })
        .collect();
    let mut faces = Vec::new();
    for (x, &(lvl, i, r)) in all.iter().enumerate() {
        let is_face = (lvl == 0 && !r.hole) || (lvl == 1 && r.hole);
        if !is_face {
            continue;
        }
        // Outer ring counter-clockwise; a hole of b is clockwise: reversed.
        let mut face = vec![(lvl, i, r.hole)];
        for (y, &(l2, i2, r2)) in all.iter().enumerate() {
            if parent[y] == Some(x) {
                // As a hole: clockwise; an outer ring of b is counter-clockwise.
                face.push((l2, i2, !r2.hole));
            }
        }
        faces.push(face);
    }
    faces
}

#[cfg(test)]
mod tests {
    use super::*;
    use clipflip_geom::{Point, Ring, View};

    fn disc(r: f64, n: usize) -> Region {
        let pts = (0..n)
            .map(|i| {
                let a = std::f64::consts::TAU * i as f64 / n as f64;
                Point::new(r * a.cos(), r * a.sin())
            })
            .collect();
        Region::new(Ring::new(pts).unwrap(), vec![])
    }

    fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> Ring {
        Ring::new(vec![
            Point::new(x0, y0),
            Point::new(x1, y0),
            Point::new(x1, y1),
            Point::new(x0, y1),
        ])
        .unwrap()
    }

    #[test]
    fn a_round_disc_is_a_closed_dome_on_both_faces_touching_the_slab() {
        for view in View::ALL {
            let f = Frame::new(view, 15.0);
            let (m, lv) = profiled(&disc(10.0, 96), 3.0, -5.0, &f, &Profile::Round, 0.05).unwrap();
            assert!(m.open_edges().is_empty(), "{view}");
            // An ellipsoid of semi-axes 10, 10, 4, a little fuller (its top is flat).
            let ell = 4.0 / 3.0 * std::f64::consts::PI * 100.0 * 4.0;
            let v = m.volume();
            assert!(v > 0.97 * ell && v < 1.12 * ell, "{view}: {v} vs {ell}");
            let w: Vec<f64> = m.positions.iter().map(|p| f.to_view(*p).z).collect();
            let (lo, hi) = w
                .iter()
                .fold((f64::MAX, f64::MIN), |(a, b), &x| (a.min(x), b.max(x)));
            assert!(
                (hi - 3.0).abs() < 1e-9 && (lo + 5.0).abs() < 1e-9,
                "{lo} {hi}"
            );
            assert_eq!(lv.0.first().unwrap(), &[0.0, 0.0]);
            assert!((lv.0.last().unwrap()[1] - 1.0).abs() < 1e-12);
        }
    }

    #[test]
    fn the_silhouette_from_the_input_view_is_the_region() {
        // Every vertex projects inside the region (or onto its outline), and the outline's
        // own points are all vertices (a rectangle's outline has none to simplify).
        let region = Region::new(rect(0.0, 0.0, 30.0, 8.0), vec![rect(5.0, 2.0, 9.0, 6.0)]);
        let f = Frame::new(View::Front, 0.0);
        let (m, _) = profiled(&region, 2.0, -2.0, &f, &Profile::Round, 0.02).unwrap();
        assert!(m.open_edges().is_empty());
        for p in &m.positions {
            let q = Frame::view_to_svg(&f.to_view(*p));
            assert!(
                region.contains(q) || region.distance_to_outline(q) < 1e-9,
                "{q:?}"
            );
        }
        for ring in region.rings() {
            for p in ring.points() {
                assert!(m.positions.iter().any(|v| {
                    let q = Frame::view_to_svg(&f.to_view(*v));
                    (q.x - p.x).hypot(q.y - p.y) < 1e-12
                }));
            }
        }
    }

    #[test]
    fn a_bevel_keeps_straight_walls_and_a_flat_cap() {
        let region = Region::new(rect(0.0, 0.0, 40.0, 20.0), vec![]);
        let f = Frame::new(View::Right, 0.0);
        let (m, lv) = profiled(
            &region,
            10.0,
            0.0,
            &f,
            &Profile::Bevel { radius: 0.2 },
            0.01,
        )
        .unwrap();
        assert!(m.open_edges().is_empty());
        assert_eq!(m.walls.len(), 4);
        // The walls span w ∈ [2, 8] (radius 0.2 × 10 at each face).
        assert!((lv.0[0][1] - 0.6).abs() < 1e-12);
        let v = m.volume();
        // Box less the bevel: 4 edges × (r² − πr²/4) × length, r = 2.
        let lost = (4.0 - std::f64::consts::PI) * (2.0 * (40.0 - 4.0) + 2.0 * (20.0 - 4.0)) * 2.0;
        let want = 40.0 * 20.0 * 10.0 - lost;
        assert!((v - want).abs() < 0.02 * want, "{v} vs {want}");
        let caps = m
            .facets
            .iter()
            .filter(|f| f.kind == FaceKind::Front)
            .count();
        assert_eq!(caps, 1);
    }

    /// Over a convex outline the bands are lofted between convex rings, and the solid is
    /// convex (every facet's plane supports it), round or bevelled, in every view frame;
    /// a band along a straight stretch of the outline is planar, so most band facets are
    /// trapezoids. A ring with a hole or an L is not convex, and still closes.
    #[test]
    fn convex_outlines_give_convex_solids_and_others_close() {
        let profiles = [Profile::Round, Profile::Bevel { radius: 0.25 }];
        for view in View::ALL {
            let f = Frame::new(view, 4.0);
            for profile in &profiles {
                for region in [
                    disc(10.0, 96),
                    Region::new(rect(0.0, 0.0, 30.0, 8.0), vec![]),
                ] {
                    let (m, _) = profiled(&region, 3.0, -5.0, &f, profile, 0.05).unwrap();
                    assert!(m.open_edges().is_empty(), "{view} {profile:?}");
                    assert!(m.convex, "{view} {profile:?} {:?}", region.bbox());
                }
                let rect_solid = profiled(
                    &Region::new(rect(0.0, 0.0, 30.0, 8.0), vec![]),
                    3.0,
                    -5.0,
                    &f,
                    profile,
                    0.05,
                )
                .unwrap()
                .0;
                let bands: Vec<&Facet> = rect_solid
                    .facets
                    .iter()
                    .filter(|x| x.kind == FaceKind::Band)
                    .collect();
                let quads = bands.iter().filter(|x| x.rings[0].len() == 4).count();
                assert!(2 * quads >= bands.len(), "{quads} of {}", bands.len());
                let l = Region::new(
                    Ring::new(vec![
                        Point::new(0.0, 0.0),
                        Point::new(20.0, 0.0),
                        Point::new(20.0, 6.0),
                        Point::new(6.0, 6.0),
                        Point::new(6.0, 20.0),
                        Point::new(0.0, 20.0),
                    ])
                    .unwrap(),
                    vec![],
                );
                let tyre = Region::new(
                    disc(10.0, 64).outer().clone(),
                    vec![disc(5.0, 48).outer().clone()],
                );
                for region in [l, tyre] {
                    let (m, _) = profiled(&region, 3.0, -5.0, &f, profile, 0.05).unwrap();
                    assert!(m.open_edges().is_empty(), "{view} {profile:?}");
                    assert!(m.volume() > 0.0);
                    assert!(!m.convex, "{view} {profile:?} {:?}", region.bbox());
                }
            }
        }
    }

    /// The strip between two nested rings covers the annulus once: its triangles all
    /// turn counter-clockwise and their areas add up to the annulus's, convex or not.
    #[test]
    fn a_loft_triangulates_the_annulus() {
        let ring = |pts: &[[f64; 2]]| pts.to_vec();
        let square = ring(&[[0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [0.0, 10.0]]);
        let inner = ring(&[[2.0, 2.0], [8.0, 2.0], [8.0, 8.0], [5.0, 8.5], [2.0, 8.0]]);
        // A star-ish outer ring (not convex) round a small square.
        let star: Vec<[f64; 2]> = (0..16)
            .map(|i| {
                let a = std::f64::consts::TAU * i as f64 / 16.0;
                let r = if i % 2 == 0 { 10.0 } else { 7.0 };
                [r * a.cos(), r * a.sin()]
            })
            .collect();
        let small = ring(&[[-2.0, -2.0], [2.0, -2.0], [2.0, 2.0], [-2.0, 2.0]]);
        for (o, i) in [(&square, &inner), (&star, &small)] {
            let mut flat: Vec<f64> = o.iter().chain(i.iter()).flatten().copied().collect();
            flat.shrink_to_fit();
            let outer: Vec<usize> = (0..o.len()).collect();
            let inner_idx: Vec<usize> = (o.len()..o.len() + i.len()).collect();
            let tris = loft(&flat, &outer, &inner_idx).expect("a strip");
            assert_eq!(tris.len(), 3 * (o.len() + i.len()));
            let at = |k: usize| [flat[2 * k], flat[2 * k + 1]];
            let sum: f64 = tris
                .chunks_exact(3)
                .map(|t| {
                    let (a, b, c) = (at(t[0]), at(t[1]), at(t[2]));
                    let area =
                        0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]));
                    assert!(area > 0.0);
                    area
                })
                .sum();
            let want = ring_area(o) - ring_area(i);
            assert!((sum - want).abs() < 1e-9 * want, "{sum} vs {want}");
        }
    }

    #[test]
    fn a_profile_too_small_to_see_is_flat() {
        let f = Frame::new(View::Front, 0.0);
        assert!(profiled(&disc(0.05, 12), 1.0, 0.0, &f, &Profile::Round, 0.1).is_none());
        assert!(levels(&Profile::Flat, 10.0, 1.0, 0.01).is_none());
    }

    #[test]
    fn heights_interpolate_between_levels() {
        let l = Levels(vec![[0.0, 0.0], [1.0, 0.5], [3.0, 1.0]]);
        assert_eq!(l.height_at(0.0), 0.0);
        assert_eq!(l.height_at(0.5), 0.25);
        assert_eq!(l.height_at(2.0), 0.75);
        assert_eq!(l.height_at(9.0), 1.0);
    }
}
