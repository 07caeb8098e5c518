//! The convex problem of one attribution: classes, constraints and the cost, in
//! normalised units.
//!
//! Depths are stored as `(w − origin) / L` and thicknesses as `d / L`, with `L` the
//! drawing size ([`drawing_size`]) and `origin` the median guide depth, so the solvers
//! work on numbers near 1 whatever the clipart's units, and scaling a clipart and its guide
//! changes nothing but the units of the answer. See [`crate::cost`] for the objective.

use clipflip_clipart::Clipart;
use clipflip_geom::P3;
use clipflip_structure::{OrderSource, Role, Structure};

use crate::cost::{Weights, PRIOR_WEIGHT};
use crate::depths::Depths;
use crate::{Error, SolveOptions};

/// The longer side of the bounding box of the geometry parts (1 when there are none):
/// the `L` that every relative length and the cost normalisation refer to.
pub fn drawing_size(clipart: &Clipart, structure: &Structure) -> f64 {
    let mut bbox: Option<clipflip_geom::Rect> = None;
    for (p, s) in clipart.parts.iter().zip(&structure.parts) {
        if s.role == Role::Geometry {
            let b = p.region.bbox();
            bbox = Some(bbox.map_or(b, |a| a.union(b)));
        }
    }
    let l = bbox.map_or(0.0, |b| b.width().max(b.height()));
    if l.is_finite() && l > 0.0 {
        l
    } else {
        1.0
    }
}

/// An equality class of depths or of thicknesses: one instance, or a `same_depth` /
/// `same_thickness` group (groups that share members are merged).
#[derive(Clone, Debug)]
pub(crate) struct Class {
    pub members: Vec<usize>,
    /// The user's lock, normalised.
    pub lock: Option<f64>,
    /// Some member has guide samples.
    pub observed: bool,
}

/// One part instance as the solvers see it.
#[derive(Clone, Debug)]
pub(crate) struct Inst {
    pub id: String,
    /// How a designer reads it (the part's label, the copy counted from 1).
    pub name: String,
    /// Its part's id.
    pub part: String,
    pub depths: Depths,
    /// The samples themselves, normalised (only the greedy solver's boxes need them).
    pub points: Vec<[f64; 3]>,
    /// Its depth class and thickness class.
    pub zc: usize,
    pub dc: usize,
    /// Where an unobserved depth is pulled to (normalised): the guide's median depth, or a
    /// spread copy's slot.
    pub target: f64,
    /// Thickness from the 2D shape, normalised: `2 · area / perimeter` (the width of a
    /// strip, the radius of a disc).
    pub shape_d: f64,
    /// The user locked this instance's depth / thickness.
    pub lock_z: bool,
    pub lock_d: bool,
}

/// "front face of `front` ≥ front face of `back` + `margin`" (ε, or 0 for a default pair
/// relaxed to a tie).
#[derive(Clone, Debug)]
pub(crate) struct Order {
    pub front: usize,
    pub back: usize,
    pub margin: f64,
    /// `paint_order`, `in_front` or `copies` (a [`crate::Conflict`] kind).
    pub kind: &'static str,
    /// The `in_front` key of an explicit pair.
    pub key: Option<String>,
    pub label: String,
}

/// Per-instance input of [`Problem::build`].
#[derive(Clone, Debug, Default)]
pub(crate) struct InstanceInput {
    /// The samples attributed to the instance, view frame.
    pub points: Vec<P3>,
    /// Depth slot of a spread copy (view frame units).
    pub target: Option<f64>,
}

/// The problem one attribution poses: minimise the cost over every instance's `z` and `d`
/// under the structure's constraints. Built by [`solve`](crate::solve) after each
/// attribution round; public so that a caller that keeps the point sets (a server
/// re-solving on every drag, a benchmark) can solve again without attributing again.
#[derive(Clone, Debug)]
pub struct Problem {
    pub(crate) origin: f64,
    pub(crate) length: f64,
    pub(crate) w: Weights,
    pub(crate) d_min: f64,
    pub(crate) inst: Vec<Inst>,
    pub(crate) zc: Vec<Class>,
    pub(crate) dc: Vec<Class>,
    pub(crate) order: Vec<Order>,
    /// The `same_depth` and `same_thickness` groups as given (for naming conflicts).
    pub(crate) z_groups: Vec<(String, Vec<usize>)>,
    pub(crate) d_groups: Vec<(String, Vec<usize>)>,
}

/// A solution in view-frame units.
#[derive(Clone, Debug, PartialEq)]
pub struct Solution {
    /// Depth centre of every instance.
    pub z: Vec<f64>,
    /// Thickness of every instance.
    pub d: Vec<f64>,
    pub cost: crate::Cost,
}

impl Problem {
    /// The problem of a fixed attribution: `points[i]` are the guide samples (view frame)
    /// that count for instance `i` of `structure`, and `guide_samples` the number of
    /// samples in the guide (the density the cost is normalised by).
    pub fn new(
        clipart: &Clipart,
        structure: &Structure,
        points: Vec<Vec<P3>>,
        guide_samples: usize,
        options: &SolveOptions,
    ) -> Result<Problem, Error> {
        if points.len() != structure.instances.len() {
            return Err(Error::Option {
                key: "points",
                message: format!(
                    "{} point sets for {} instances",
                    points.len(),
                    structure.instances.len()
                ),
            });
        }
        let all: Vec<f64> = points.iter().flatten().map(|p| p.z).collect();
        let origin = median(all);
        let inputs = points
            .into_iter()
            .map(|points| InstanceInput {
                points,
                target: None,
            })
            .collect();
        Problem::build(clipart, structure, inputs, guide_samples, origin, options)
    }

    pub(crate) fn build(
        clipart: &Clipart,
        structure: &Structure,
        inputs: Vec<InstanceInput>,
        guide_samples: usize,
        origin: f64,
        options: &SolveOptions,
    ) -> Result<Problem, Error> {
        options.check()?;
        if clipart.parts.len() != structure.parts.len() {
            return Err(Error::Mismatch {
                structure: structure.parts.len(),
                clipart: clipart.parts.len(),
            });
        }
        let length = drawing_size(clipart, structure);
        let omega = options.omega.unwrap_or(structure.omega);
        let w = Weights::new(omega, guide_samples);
        let n = structure.instances.len();
        let mut inst = Vec::with_capacity(n);
        for (i, (s, input)) in structure.instances.iter().zip(inputs).enumerate() {
            let region = &clipart.parts[s.part].region;
            let perimeter = region.perimeter();
            let shape = if perimeter > 0.0 {
                2.0 * region.area() / perimeter
            } else {
                0.0
            };
            let pts: Vec<[f64; 3]> = input
                .points
                .iter()
                .filter(|p| p.coords.iter().all(|c| c.is_finite()))
                .map(|p| [p.x / length, p.y / length, (p.z - origin) / length])
                .collect();
            inst.push(Inst {
                id: s.id.clone(),
                name: structure.name(i),
                part: clipart.parts[s.part].id.to_string(),
                depths: Depths::new(pts.iter().map(|p| p[2]).collect()),
                points: pts,
                zc: i,
                dc: i,
                target: input.target.map_or(0.0, |t| (t - origin) / length),
                shape_d: (shape / length).max(options.min_thickness),
                lock_z: s.depth.is_some(),
                lock_d: s.thickness.is_some(),
            });
        }
        // Union-find of the groups into classes.
        let classes = |groups: &[clipflip_structure::Group]| -> (Vec<usize>, Vec<Vec<String>>) {
            let mut parent: Vec<usize> = (0..n).collect();
            fn root(p: &mut [usize], mut i: usize) -> usize {
                while p[i] != i {
                    p[i] = p[p[i]];
                    i = p[i];
                }
                i
            }
            for g in groups {
                for m in g.members.windows(2) {
                    let (a, b) = (root(&mut parent, m[0]), root(&mut parent, m[1]));
                    if a != b {
                        parent[a.max(b)] = a.min(b);
                    }
                }
            }
            let mut id = vec![usize::MAX; n];
            let mut next = 0;
            let mut of = vec![0; n];
            for (i, o) in of.iter_mut().enumerate() {
                let r = root(&mut parent, i);
                if id[r] == usize::MAX {
                    id[r] = next;
                    next += 1;
                }
                *o = id[r];
            }
            let mut keys = vec![Vec::new(); next];
            for g in groups {
                if let Some(&m) = g.members.first() {
                    keys[of[m]].push(g.key.clone());
                }
            }
            (of, keys)
        };
        let (zof, z_keys) = classes(&structure.same_depth);
        let (dof, d_keys) = classes(&structure.same_thickness);
        let mut zc = vec![
            Class {
                members: Vec::new(),
                lock: None,
                observed: false,
            };
            z_keys.len()
        ];
        let mut dc = vec![
            Class {
                members: Vec::new(),
                lock: None,
                observed: false,
            };
            d_keys.len()
        ];
        for (i, s) in structure.instances.iter().enumerate() {
            inst[i].zc = zof[i];
            inst[i].dc = dof[i];
            let observed = !inst[i].depths.is_empty();
            let z = &mut zc[zof[i]];
            z.members.push(i);
            z.observed |= observed;
            if let Some(v) = s.depth {
                z.lock = Some((v - origin) / length);
            }
            let d = &mut dc[dof[i]];
            d.members.push(i);
            d.observed |= observed;
            if let Some(v) = s.thickness {
                d.lock = Some(v / length);
            }
        }
        let name = |i: usize| structure.name(i);
        let order = structure
            .order_with_implied()
            .iter()
            .map(|p| {
                let (kind, key, label) = match &p.source {
                    OrderSource::Default => (
                        "paint_order",
                        None,
                        format!(
                            "{} painted over {} (paint order)",
                            name(p.front),
                            name(p.back)
                        ),
                    ),
                    OrderSource::Explicit { key } => (
                        "in_front",
                        Some(key.clone()),
                        format!("{} in front of {} ({key})", name(p.front), name(p.back)),
                    ),
                    OrderSource::Copies => (
                        "copies",
                        None,
                        format!(
                            "{} in front of {} (copies stand one behind the other)",
                            name(p.front),
                            name(p.back)
                        ),
                    ),
                };
                Order {
                    front: p.front,
                    back: p.back,
                    margin: if p.tie { 0.0 } else { options.order_margin },
                    kind,
                    key,
                    label,
                }
            })
            .collect();
        Ok(Problem {
            origin,
            length,
            w,
            d_min: options.min_thickness,
            inst,
            zc,
            dc,
            order,
            z_groups: structure
                .same_depth
                .iter()
                .map(|g| (g.key.clone(), g.members.clone()))
                .collect(),
            d_groups: structure
                .same_thickness
                .iter()
                .map(|g| (g.key.clone(), g.members.clone()))
                .collect(),
        })
    }

    /// Number of instances.
    pub fn len(&self) -> usize {
        self.inst.len()
    }

    pub fn is_empty(&self) -> bool {
        self.inst.is_empty()
    }

    /// Solves with `solver`.
    pub fn solve(&self, solver: crate::Solver) -> Result<Solution, Error> {
        let (z, d) = match solver {
            crate::Solver::Exact => crate::exact::solve(self)?,
            crate::Solver::Greedy => crate::greedy::solve(self)?,
        };
        Ok(self.solution(&z, &d))
    }

    /// Normalised `(z, d)` → view-frame solution with its cost.
    pub(crate) fn solution(&self, z: &[f64], d: &[f64]) -> Solution {
        Solution {
            z: z.iter().map(|&v| self.origin + self.length * v).collect(),
            d: d.iter().map(|&v| self.length * v).collect(),
            cost: self.cost(z, d),
        }
    }

    /// The thickness an unobserved, unlocked thickness class takes: its members' mean
    /// shape thickness.
    pub(crate) fn shape_thickness(&self, class: usize) -> f64 {
        let m = &self.dc[class].members;
        m.iter().map(|&i| self.inst[i].shape_d).sum::<f64>() / m.len() as f64
    }

    /// The cost of a normalised layout.
    pub(crate) fn cost(&self, z: &[f64], d: &[f64]) -> crate::Cost {
        let mut cover = 0.0;
        let mut thick = 0.0;
        let mut prior = 0.0;
        for (i, s) in self.inst.iter().enumerate() {
            let (f, b) = (z[i] + 0.5 * d[i], z[i] - 0.5 * d[i]);
            cover += s.depths.front_cost(f) + s.depths.back_cost(b);
            thick += d[i] * d[i];
            if self.prior_on(i) {
                prior += (z[i] - s.target).powi(2);
            }
        }
        let cover = self.w.cover * cover;
        let thickness = self.w.alpha * thick;
        let prior = PRIOR_WEIGHT * prior;
        crate::Cost {
            cover,
            thickness,
            prior,
            total: cover + thickness + prior,
        }
    }

    /// Whether instance `i`'s depth is unobserved and so pulled to its target.
    pub(crate) fn prior_on(&self, i: usize) -> bool {
        let c = &self.zc[self.inst[i].zc];
        !c.observed && c.lock.is_none()
    }

    /// Every order pair holds (up to `tol`, normalised).
    pub(crate) fn violated(&self, z: &[f64], d: &[f64], tol: f64) -> Vec<usize> {
        self.order
            .iter()
            .enumerate()
            .filter(|(_, o)| {
                let fa = z[o.front] + 0.5 * d[o.front];
                let fb = z[o.back] + 0.5 * d[o.back];
                fa < fb + o.margin - tol
            })
            .map(|(k, _)| k)
            .collect()
    }
}

/// The median of some values (0 for none).
pub(crate) fn median(mut v: Vec<f64>) -> f64 {
    v.retain(|x| x.is_finite());
    if v.is_empty() {
        return 0.0;
    }
    let m = v.len() / 2;
    let (_, x, _) = v.select_nth_unstable_by(m, f64::total_cmp);
    *x
}
