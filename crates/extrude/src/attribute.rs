//! Which guide samples count for which part instance.
//!
//! *Paper* (Shen et al.): `P_i` is every sample whose projection lies in the part's region.
//! A part must then cover every surface in its column: a back panel behind shelves grows as
//! thick as the shelves, and a part's side walls, which project onto its outline, count for
//! whichever neighbour's region contains that outline.
//!
//! *Attributed* (the default, DESIGN.md §4): every sample counts once.
//! - A *wall* sample (unit normal with `|n_w| ≤` [`SolveOptions::wall_normal`], i.e. within
//!   30° of the clipart plane) belongs to a part on whose outline it lies (within
//!   [`SolveOptions::wall_tolerance`]) and whose outside its normal faces (the in-plane
//!   normal within 60° of the outline's outward normal; for estimated, unsigned normals
//!   either way). Of several such outlines only those nearly as near as the nearest count
//!   (within a quarter of the tolerance), so a neighbour's edge running close by does not
//!   claim the wall. A wall sample on no outline is treated as a cap sample.
//! - A *cap* sample belongs to a part whose region contains its projection.
//! - Among its candidate instances, a sample goes to the one whose current volume is
//!   nearest (the distance along the view axis to `[z − d/2, z + d/2]`); ties (a sample
//!   inside several volumes) go to the instance whose face on the sample's side is nearest.
//!
//! Round 0 has no volumes yet: each part starts from its wall samples, those whose nearest
//! outline is the part's (they span its depth exactly when the guide is right), or, for a part with too few walls, from every cap
//! sample in its column; copies are split by k-means ([`crate::copies`]). Each later round
//! attributes every sample for the current layout and solves again, until no sample changes
//! instance; then it goes on with samples farther than [`SolveOptions::outlier_distance`]
//! from every candidate's volume counting for none (a stray point of a learned guide),
//! until no sample moves again. Each step
//! can only lower the cost `Σ min(distance, outlier_distance)` + thickness term: the
//! attribution picks, for the fixed layout, each sample's cheapest choice, and the solve
//! the best layout for the fixed attribution.

use clipflip_geom::{Point, P3, V3};

use crate::index::RegionIndex;
use crate::SolveOptions;

/// Per-sample facts the attribution needs, computed once.
pub(crate) struct SampleFacts {
    pub points: Vec<P3>,
    /// Candidate parts per sample (CSR): walls' outline parts, else containing parts.
    offsets: Vec<u32>,
    parts: Vec<u32>,
    /// Containing parts per sample (CSR), for the paper's attribution.
    c_offsets: Vec<u32>,
    c_parts: Vec<u32>,
    /// `+1` front-facing cap, `−1` back-facing cap, `0` unknown sign, `2` wall.
    pub facing: Vec<i8>,
    /// How many of a sample's candidates (listed nearest outline first) share the nearest
    /// outline: round 0 gives a wall sample to those only.
    nearest: Vec<u32>,
}

impl SampleFacts {
    pub fn candidates(&self, s: usize) -> &[u32] {
        &self.parts[self.offsets[s] as usize..self.offsets[s + 1] as usize]
    }

    pub fn containing(&self, s: usize) -> &[u32] {
        &self.c_parts[self.c_offsets[s] as usize..self.c_offsets[s + 1] as usize]
    }

    /// The candidates on the nearest outline (all candidates of a cap sample).
    pub fn nearest_candidates(&self, s: usize) -> &[u32] {
        &self.candidates(s)[..self.nearest[s] as usize]
    }

    pub fn is_wall(&self, s: usize) -> bool {
        self.facing[s] == 2
    }

    pub fn len(&self) -> usize {
        self.points.len()
    }
}

/// Classifies every sample against the part regions.
pub(crate) fn facts(
    index: &RegionIndex,
    points: Vec<P3>,
    normals: &[Option<V3>],
    oriented: bool,
    options: &SolveOptions,
    length: f64,
) -> SampleFacts {
    let n = points.len();
    let mut f = SampleFacts {
        points,
        offsets: Vec::with_capacity(n + 1),
        parts: Vec::new(),
        c_offsets: Vec::with_capacity(n + 1),
        c_parts: Vec::new(),
        facing: Vec::with_capacity(n),
        nearest: Vec::with_capacity(n),
    };
    f.offsets.push(0);
    f.c_offsets.push(0);
    let mut inside = Vec::new();
    let mut hits = Vec::new();
    for s in 0..n {
        let p = f.points[s];
        let q = Point::new(p.x, -p.y);
        index.containing(q, &mut inside);
        f.c_parts.extend(inside.iter().map(|&i| i as u32));
        f.c_offsets.push(f.c_parts.len() as u32);
        let normal = normals.get(s).copied().flatten();
        let mut facing = match normal {
            Some(nv) if oriented => {
                if nv.z > 0.0 {
                    1
                } else {
                    -1
                }
            }
            _ => 0,
        };
        let mut wall_parts: Vec<usize> = Vec::new();
        let mut near = 0;
        if let Some(nv) = normal {
            if nv.z.abs() <= options.wall_normal {
                // In-plane direction of the normal, SVG coordinates.
                let (mx, my) = (nv.x, -nv.y);
                let len = mx.hypot(my);
                if len > 1e-9 {
                    index.outlines(q, &mut hits);
                    hits.retain(|(_, hit)| {
                        let dot = (mx * hit.outward.0 + my * hit.outward.1) / len;
                        if oriented {
                            dot >= 0.5
                        } else {
                            dot.abs() >= 0.5
                        }
                    });
                    // The outlines nearest the sample: a wall lies on its own part's
                    // outline, and a neighbour's edge that merely runs close by is not it
                    // (coincident outlines, copies' or touching parts', all stay).
                    let nearest = hits
                        .iter()
                        .map(|h| h.1.distance)
                        .fold(f64::INFINITY, f64::min);
                    let slack = 0.25 * options.wall_tolerance * length;
                    hits.retain(|h| h.1.distance <= nearest + slack);
                    hits.sort_by(|a, b| a.1.distance.total_cmp(&b.1.distance));
                    near = hits
                        .iter()
                        .filter(|h| h.1.distance <= nearest + 1e-6 * length)
                        .count();
                    wall_parts.extend(hits.iter().map(|h| h.0));
                }
            }
        }
        if wall_parts.is_empty() {
            f.parts.extend(inside.iter().map(|&i| i as u32));
            f.nearest.push(inside.len() as u32);
        } else {
            facing = 2;
            f.parts.extend(wall_parts.iter().map(|&i| i as u32));
            f.nearest.push(near as u32);
        }
        f.offsets.push(f.parts.len() as u32);
        f.facing.push(facing);
    }
    f
}

/// The round-0 point set of every part (sample indices): its walls, or, with fewer than
/// `min_walls`, every sample in its column.
pub(crate) fn initial_sets(facts: &SampleFacts, parts: usize, min_walls: usize) -> Vec<Vec<usize>> {
    let mut walls = vec![Vec::new(); parts];
    let mut column = vec![Vec::new(); parts];
    for s in 0..facts.len() {
        if facts.is_wall(s) {
            for &p in facts.nearest_candidates(s) {
                walls[p as usize].push(s);
            }
        }
        for &p in facts.containing(s) {
            column[p as usize].push(s);
        }
    }
    walls
        .into_iter()
        .zip(column)
        .map(|(w, c)| if w.len() >= min_walls { w } else { c })
        .collect()
}

/// The paper's point set of every part: every sample in its column.
pub(crate) fn paper_sets(facts: &SampleFacts, parts: usize) -> Vec<Vec<usize>> {
    let mut column = vec![Vec::new(); parts];
    for s in 0..facts.len() {
        for &p in facts.containing(s) {
            column[p as usize].push(s);
        }
    }
    column
}

/// One round of attribution: every sample to its best candidate instance for the layout
/// `(z, d)` (view frame), or to none when even the best is farther than `reach` from the
/// sample ([`SolveOptions::outlier_distance`]). `instances_of[part]` lists the part's
/// attributable instances. Returns the instance of every sample (`usize::MAX`: none).
pub(crate) fn attribute(
    facts: &SampleFacts,
    instances_of: &[Vec<usize>],
    z: &[f64],
    d: &[f64],
    reach: f64,
) -> Vec<usize> {
    (0..facts.len())
        .map(|s| {
            let w = facts.points[s].z;
            let mut best = usize::MAX;
            let mut key = (f64::INFINITY, f64::INFINITY);
            for &part in facts.candidates(s) {
                for &i in &instances_of[part as usize] {
                    let (f, b) = (z[i] + 0.5 * d[i], z[i] - 0.5 * d[i]);
                    let dist = (w - f).max(b - w).max(0.0);
                    let tie = match facts.facing[s] {
                        1 => (w - f).abs(),
                        -1 => (w - b).abs(),
                        0 => (w - f).abs().min((w - b).abs()),
                        _ => (w - z[i]).abs() / d[i].max(1e-300),
                    };
                    if (dist, tie) < key {
                        key = (dist, tie);
                        best = i;
                    }
                }
            }
            if key.0 > reach {
                return usize::MAX;
            }
            best
        })
        .collect()
}
