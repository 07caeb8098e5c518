//! The extrude stage end to end: guide samples → point sets → layout.

use clipflip_clipart::Clipart;
use clipflip_geom::{P3, V3};
use clipflip_guide::{Guide, GuideSample};
use clipflip_structure::{OrderSource, Structure};

use crate::attribute::{self, SampleFacts};
use crate::index::RegionIndex;
use crate::layout::Constraint;
use crate::problem::{drawing_size, median, InstanceInput, Problem, Solution};
use crate::{
    copies, normals, Attribution, Error, InstanceLayout, Layout, LayoutSource, SolveOptions,
};

/// A part needs at least this many wall samples to start the attribution from its walls.
const MIN_WALLS: usize = 8;

/// Every part instance's depth centre `z` and thickness `d` from the guide and the
/// structure (DESIGN.md §4).
///
/// `guide` holds samples in the clipart's view frame (projection `(u, −v)` in SVG units,
/// depth `w`); samples without normals get normals estimated from their neighbours. Errors:
/// a structure whose constraints cannot all hold ([`Error::Infeasible`], naming them), a
/// structure of another clipart, options out of range. Parts the guide misses never make
/// the solve fail: they get a thickness from their 2D shape and a depth from the order.
///
/// What the user says outranks a default (DESIGN.md §2): where the conflicting set the
/// solver finds holds default paint-order pairs, those pairs are relaxed — to a tie
/// first, then dropped — and the solve runs again; each relaxation is a warning of the
/// layout ([`Layout::warnings`]). So only the user's own constraints (with the least
/// thickness) are ever reported as a conflict.
pub fn solve(
    clipart: &Clipart,
    structure: &Structure,
    guide: &Guide,
    options: &SolveOptions,
) -> Result<Layout, Error> {
    let mut relaxed: Option<Structure> = None;
    let mut warnings: Vec<String> = Vec::new();
    loop {
        let s = relaxed.as_ref().unwrap_or(structure);
        match solve_structure(clipart, s, guide, options) {
            Ok(mut layout) => {
                layout.warnings.extend(warnings);
                return Ok(layout);
            }
            Err(Error::Infeasible {
                conflict,
                constraints,
            }) => {
                let mut next = s.clone();
                if !relax(&mut next, &constraints, &mut warnings) {
                    return Err(Error::Infeasible {
                        conflict,
                        constraints,
                    });
                }
                relaxed = Some(next);
            }
            Err(e) => return Err(e),
        }
    }
}

/// Relaxes the default pairs among `conflict` in `s` one step (strict → tie → dropped),
/// with a warning each; false when there is none to relax. Each pair relaxes at most
/// twice, so the loop of [`solve`] ends.
fn relax(s: &mut Structure, conflict: &[crate::Conflict], warnings: &mut Vec<String>) -> bool {
    use clipflip_structure::{RelaxKind, Relaxed};
    let because: Vec<String> = conflict
        .iter()
        .filter(|c| !c.is_default())
        .map(|c| c.key.clone().unwrap_or_else(|| c.text.clone()))
        .collect();
    let mut any = false;
    for c in conflict.iter().filter(|c| c.kind == "paint_order") {
        let [f, b] = c.instances.as_slice() else {
            continue;
        };
        let (Some(fi), Some(bi)) = (s.instance(f), s.instance(b)) else {
            continue;
        };
        let (fp, bp) = (s.instances[fi].part, s.instances[bi].part);
        let (fname, bname) = (s.part_name(fp), s.part_name(bp));
        let kind = match s.relaxed.iter().position(|r| r.front == fp && r.back == bp) {
            None => {
                s.relaxed.push(Relaxed {
                    front: fp,
                    back: bp,
                    kind: RelaxKind::Tie,
                    because: because.clone(),
                });
                RelaxKind::Tie
            }
            Some(k) if s.relaxed[k].kind == RelaxKind::Tie => {
                s.relaxed[k].kind = RelaxKind::Dropped;
                RelaxKind::Dropped
            }
            Some(_) => continue,
        };
        // The reduced order (what the layout reports) follows.
        match kind {
            RelaxKind::Tie => s
                .order
                .iter_mut()
                .filter(|p| p.front == fi && p.back == bi && p.source == OrderSource::Default)
                .for_each(|p| p.tie = true),
            RelaxKind::Dropped => s
                .order
                .retain(|p| !(p.front == fi && p.back == bi && p.source == OrderSource::Default)),
        }
        warnings.push(match kind {
            RelaxKind::Tie => format!(
                "paint order: {fname} cannot be in front of {bname} under {}; their front \
                 faces may meet (a tie, drawn in paint order)",
                because.join(", ")
            ),
            RelaxKind::Dropped => format!(
                "paint order: {fname} cannot be in front of {bname} under {}; the default \
                 order of the two is dropped",
                because.join(", ")
            ),
        });
        any = true;
    }
    any
}

fn solve_structure(
    clipart: &Clipart,
    structure: &Structure,
    guide: &Guide,
    options: &SolveOptions,
) -> Result<Layout, Error> {
    options.check()?;
    if clipart.parts.len() != structure.parts.len() {
        return Err(Error::Mismatch {
            structure: structure.parts.len(),
            clipart: clipart.parts.len(),
        });
    }
    let length = drawing_size(clipart, structure);
    let index = geometry_index(clipart, structure, options.wall_tolerance * length);
    let finite: Vec<GuideSample> = guide
        .samples
        .iter()
        .filter(|s| s.p.coords.iter().all(|c| c.is_finite()))
        .copied()
        .collect();
    let cleaned;
    let (samples, n_guide): (&[GuideSample], usize) = match &options.denoise {
        Some(o) if o.passes > 0 => {
            cleaned = crate::denoise::denoise(&finite, o, length);
            // The density the cost is normalised by is the cleaned cloud's: outliers
            // dropped here are not samples of the surface.
            let n = guide.samples.len() - (finite.len() - cleaned.len()).min(guide.samples.len());
            (&cleaned, n)
        }
        _ => (&finite, guide.samples.len()),
    };
    let points: Vec<P3> = samples.iter().map(|s| s.p).collect();
    let with_normals = samples.iter().filter(|s| s.n.is_some()).count();
    let (normals, oriented): (Vec<Option<V3>>, bool) = if with_normals * 2 >= samples.len().max(1) {
        let n = samples
            .iter()
            .map(|s| s.n.filter(|n| n.norm() > 0.0).map(|n| n.normalize()))
            .collect();
        (n, true)
    } else {
        (normals::estimate(&points), false)
    };
    let origin = median(points.iter().map(|p| p.z).collect());
    let facts = attribute::facts(&index, points, &normals, oriented, options, length);
    let mut run = Run {
        clipart,
        structure,
        facts: &facts,
        options,
        origin,
        length,
        n_guide,
        spread: vec![false; structure.parts.len()],
        targets: vec![None; structure.instances.len()],
        part_sets: Vec::new(),
    };
    let nparts = structure.parts.len();
    let (lists, sol, rounds) = match options.attribution {
        Attribution::Paper => {
            let sets = attribute::paper_sets(&facts, nparts);
            let lists = run.split_copies(&sets);
            let sol = run.solve(&lists)?;
            (lists, sol, 1)
        }
        Attribution::Attributed => {
            let sets = attribute::initial_sets(&facts, nparts, MIN_WALLS);
            let mut lists = run.split_copies(&sets);
            let mut sol = run.solve(&lists)?;
            let instances_of: Vec<Vec<usize>> = structure
                .parts
                .iter()
                .enumerate()
                .map(|(p, s)| {
                    if run.spread[p] {
                        Vec::new()
                    } else {
                        s.instances().collect()
                    }
                })
                .collect();
            let mut assign: Vec<usize> = Vec::new();
            let mut rounds = 1;
            // Strays are judged only once every sample has settled: before that a copy's
            // or a deep part's own samples may still lie far from its first volume.
            let mut reach = f64::INFINITY;
            while rounds < options.max_rounds {
                let a = attribute::attribute(&facts, &instances_of, &sol.z, &sol.d, reach);
                if a == assign {
                    let far = options.outlier_distance * length;
                    if reach == far {
                        break;
                    }
                    reach = far;
                    continue;
                }
                assign = a;
                lists = vec![Vec::new(); structure.instances.len()];
                for (s, &i) in assign.iter().enumerate() {
                    if i != usize::MAX {
                        lists[i].push(s);
                    }
                }
                sol = run.solve(&lists)?;
                rounds += 1;
            }
            (lists, sol, rounds)
        }
    };
    // Spread copies take their slots in the depth of what they overlap.
    let sol = if run.spread.iter().any(|&s| s) {
        run.place_spread(&sol);
        run.solve(&lists)?
    } else {
        sol
    };
    let counted = {
        let mut c = vec![false; facts.len()];
        lists.iter().flatten().for_each(|&s| c[s] = true);
        c.iter().filter(|&&v| !v).count()
    };
    Ok(run.layout(&lists, &sol, rounds, counted))
}

/// A spatial index of the regions of the parts that have instances (geometry parts),
/// grown by `tolerance` for the wall samples on their outlines.
fn geometry_index(clipart: &Clipart, structure: &Structure, tolerance: f64) -> RegionIndex {
    RegionIndex::new(
        structure
            .parts
            .iter()
            .enumerate()
            .filter(|(_, p)| p.copies > 0)
            .map(|(i, _)| (i, &clipart.parts[i].region)),
        tolerance,
    )
}

/// The paper's point sets `P_i`: for every part of the clipart (in paint order), the
/// indices into `guide.samples` of the samples whose projection lies in its region (holes
/// excluded). Parts that are not geometry get none. Found through a spatial index of the
/// regions: 100,000 samples against 100 parts take milliseconds.
pub fn point_sets(clipart: &Clipart, structure: &Structure, guide: &Guide) -> Vec<Vec<usize>> {
    let index = geometry_index(clipart, structure, 0.0);
    let mut sets = vec![Vec::new(); clipart.parts.len()];
    let mut inside = Vec::new();
    for (s, sample) in guide.samples.iter().enumerate() {
        index.containing(
            clipflip_geom::Point::new(sample.p.x, -sample.p.y),
            &mut inside,
        );
        for &p in &inside {
            sets[p].push(s);
        }
    }
    sets
}

/// State shared by the rounds of one solve.
struct Run<'a> {
    clipart: &'a Clipart,
    structure: &'a Structure,
    facts: &'a SampleFacts,
    options: &'a SolveOptions,
    origin: f64,
    length: f64,
    n_guide: usize,
    /// Parts whose copies could not be split and are spread instead.
    spread: Vec<bool>,
    targets: Vec<Option<f64>>,
    /// The per-part point sets the copies were split from.
    part_sets: Vec<Vec<usize>>,
}

impl Run<'_> {
    /// Per-instance sample lists from per-part sets, copies split by k-means. Marks parts
    /// whose split fails as spread (their instances get no samples).
    fn split_copies(&mut self, sets: &[Vec<usize>]) -> Vec<Vec<usize>> {
        self.part_sets = sets.to_vec();
        let mut lists = vec![Vec::new(); self.structure.instances.len()];
        for (p, part) in self.structure.parts.iter().enumerate() {
            if part.copies == 0 {
                continue;
            }
            let set = &sets[p];
            if part.copies == 1 {
                lists[part.first_instance] = set.clone();
                continue;
            }
            let pts: Vec<P3> = set.iter().map(|&s| self.facts.points[s]).collect();
            let coincide = 2.0 * self.options.wall_tolerance * self.length;
            let seed = self.options.seed ^ (p as u64).wrapping_mul(0x9e37_79b9_7f4a_7c15);
            match copies::split(&pts, part.copies, seed, coincide) {
                Some(clusters) => {
                    for (k, c) in clusters.into_iter().enumerate() {
                        lists[part.first_instance + k] = c.into_iter().map(|j| set[j]).collect();
                    }
                }
                None => {
                    self.spread[p] = true;
                    for i in part.instances() {
                        self.targets[i] = Some(self.origin);
                    }
                }
            }
        }
        lists
    }

    fn solve(&self, lists: &[Vec<usize>]) -> Result<Solution, Error> {
        let inputs = lists
            .iter()
            .zip(&self.targets)
            .map(|(l, &target)| InstanceInput {
                points: l.iter().map(|&s| self.facts.points[s]).collect(),
                target,
            })
            .collect();
        let p = Problem::build(
            self.clipart,
            self.structure,
            inputs,
            self.n_guide,
            self.origin,
            self.options,
        )?;
        p.solve(self.options.solver)
    }

    /// Slots for spread copies: evenly over the depth range of the instances of the parts
    /// they overlap (else of the part's own samples, else of every instance with samples),
    /// front to back.
    fn place_spread(&mut self, sol: &Solution) {
        let s = self.structure;
        let overlaps: Vec<_> = s.default_overlaps().collect();
        for (p, part) in s.parts.iter().enumerate() {
            if !self.spread[p] {
                continue;
            }
            let mut others: Vec<usize> = Vec::new();
            for o in &overlaps {
                let (a, b) = (o.front, o.back);
                let other = if a == p {
                    b
                } else if b == p {
                    a
                } else {
                    continue;
                };
                if !self.spread[other] {
                    others.extend(s.parts[other].instances());
                }
            }
            let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
            for &i in &others {
                lo = lo.min(sol.z[i] - 0.5 * sol.d[i]);
                hi = hi.max(sol.z[i] + 0.5 * sol.d[i]);
            }
            if !(lo.is_finite() && hi > lo) {
                // Nothing it overlaps: the depth range of its own samples (1%–99%).
                let mut w: Vec<f64> = self.part_sets[p]
                    .iter()
                    .map(|&s| self.facts.points[s].z)
                    .collect();
                w.sort_by(f64::total_cmp);
                if w.len() >= 2 {
                    let q = |t: f64| w[((w.len() - 1) as f64 * t).round() as usize];
                    (lo, hi) = (q(0.01), q(0.99));
                }
            }
            if !(lo.is_finite() && hi > lo) {
                for i in (0..s.instances.len()).filter(|&i| !self.spread[s.instances[i].part]) {
                    lo = lo.min(sol.z[i] - 0.5 * sol.d[i]);
                    hi = hi.max(sol.z[i] + 0.5 * sol.d[i]);
                }
            }
            if !(lo.is_finite() && hi > lo) {
                lo = self.origin - 0.1 * self.length;
                hi = self.origin + 0.1 * self.length;
            }
            let k = part.copies as f64;
            for (j, i) in part.instances().enumerate() {
                self.targets[i] = Some(hi - (j as f64 + 0.5) * (hi - lo) / k);
            }
        }
    }

    fn layout(
        &self,
        lists: &[Vec<usize>],
        sol: &Solution,
        rounds: usize,
        unattributed: usize,
    ) -> Layout {
        let s = self.structure;
        let omega = self.options.omega.unwrap_or(s.omega);
        let locked_z = |i: usize| {
            s.instances[i].depth.is_some()
                || s.same_depth.iter().any(|g| {
                    g.members.contains(&i)
                        && g.members.iter().any(|&m| s.instances[m].depth.is_some())
                })
        };
        let locked_d = |i: usize| {
            s.instances[i].thickness.is_some()
                || s.same_thickness.iter().any(|g| {
                    g.members.contains(&i)
                        && g.members
                            .iter()
                            .any(|&m| s.instances[m].thickness.is_some())
                })
        };
        let instances = s
            .instances
            .iter()
            .enumerate()
            .map(|(i, inst)| InstanceLayout {
                id: inst.id.clone(),
                part: self.clipart.parts[inst.part].id.to_string(),
                z: sol.z[i],
                d: sol.d[i],
                samples: lists[i].len(),
                source: if locked_z(i) && locked_d(i) {
                    LayoutSource::Locked
                } else if self.spread[inst.part] {
                    LayoutSource::Spread
                } else if lists[i].is_empty() {
                    LayoutSource::Shape
                } else {
                    LayoutSource::Guide
                },
            })
            .collect::<Vec<_>>();
        let ids = |m: &[usize]| m.iter().map(|&i| s.instances[i].id.clone()).collect();
        let mut constraints = Vec::new();
        for g in &s.same_depth {
            constraints.push(Constraint::SameDepth {
                key: g.key.clone(),
                members: ids(&g.members),
            });
        }
        for g in &s.same_thickness {
            constraints.push(Constraint::SameThickness {
                key: g.key.clone(),
                members: ids(&g.members),
            });
        }
        for inst in &s.instances {
            if let Some(v) = inst.depth {
                constraints.push(Constraint::DepthLock {
                    id: inst.id.clone(),
                    value: v,
                });
            }
            if let Some(v) = inst.thickness {
                constraints.push(Constraint::ThicknessLock {
                    id: inst.id.clone(),
                    value: v,
                });
            }
        }
        let strict = self.options.order_margin * self.length;
        for o in &s.order {
            let margin = if o.tie { 0.0 } else { strict };
            let gap = instances[o.front].front() - instances[o.back].front();
            let (source, key) = match &o.source {
                OrderSource::Default => ("default", None),
                OrderSource::Explicit { key } => ("explicit", Some(key.clone())),
                OrderSource::Copies => ("copies", None),
            };
            constraints.push(Constraint::InFront {
                front: s.instances[o.front].id.clone(),
                back: s.instances[o.back].id.clone(),
                source: source.into(),
                key,
                margin,
                gap,
                binding: gap <= margin * (1.0 + 1e-6) + 1e-9 * self.length,
            });
        }
        let d_min = self.options.min_thickness * self.length;
        for (i, inst) in instances.iter().enumerate() {
            if !locked_d(i) && inst.d <= d_min * (1.0 + 1e-6) {
                constraints.push(Constraint::MinThickness {
                    id: inst.id.clone(),
                    value: d_min,
                });
            }
        }
        Layout {
            solver: self.options.solver.name().into(),
            attribution: self.options.attribution.name().into(),
            omega,
            cost: sol.cost,
            instances,
            constraints,
            unattributed,
            rounds,
            warnings: Vec::new(),
        }
    }
}
