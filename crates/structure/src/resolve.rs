//! Annotations checked against a clipart: the structure the solver and renderer use.

use std::collections::{BTreeSet, HashMap};

use clipflip_clipart::{Clipart, PartId};
use clipflip_geom::{Frame, View};
use serde::{Deserialize, Serialize};

use crate::overlap::{overlap_area, overlap_tolerance};
use crate::{Annotations, Error, Profile, DEFAULT_OMEGA};

/// Index into [`Structure::instances`].
pub type InstanceIdx = usize;

/// What a part is for.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Role {
    /// Reconstructed as a 3D part (the default).
    #[default]
    Geometry,
    /// Left out of the reconstruction: highlights, reflections, shadows. The renderer may
    /// lay it back onto the cap it sits on.
    Shading,
    /// Left out entirely.
    Ignore,
}

/// One part of the clipart as the structure sees it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PartStructure {
    pub id: PartId,
    pub role: Role,
    /// Number of instances (1 unless annotated); 0 for parts that are not geometry.
    pub copies: usize,
    /// Its instances, `instances[first..first + copies]`, front to back.
    pub first_instance: InstanceIdx,
    /// The profile the user gave (`None`: the guide's suggestion applies).
    pub profile: Option<Profile>,
    /// The user's name for it (`label`, schema version 2), if any.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub label: Option<String>,
}

impl PartStructure {
    pub fn instances(&self) -> std::ops::Range<InstanceIdx> {
        self.first_instance..self.first_instance + self.copies
    }
}

/// One 3D object: a geometry part, or one copy of it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Instance {
    /// `part` when the part has one copy, else `part@k`.
    pub id: String,
    /// Index of the part in [`Clipart::parts`] (and [`Structure::parts`]).
    pub part: usize,
    /// `k`: 0 is the front-most copy.
    pub copy: usize,
    /// Locked thickness `d`, if any.
    pub thickness: Option<f64>,
    /// Locked depth centre `z`, if any.
    pub depth: Option<f64>,
}

/// An equality group (`same_thickness` or `same_depth`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Group {
    /// Where it was given, e.g. `same_depth[1]`.
    pub key: String,
    pub members: Vec<InstanceIdx>,
}

/// Where a depth-order pair comes from.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "lowercase")]
pub enum OrderSource {
    /// The two parts overlap and `front` is painted later.
    Default,
    /// An `in_front` entry, e.g. `in_front[0]`.
    Explicit { key: String },
    /// Copies of one part are numbered front to back.
    Copies,
}

/// "`front` is in front of `back`": the front face of `front` is at least ε in front of
/// the front face of `back` (the solver's reading, DESIGN.md §4); for a `tie`, a default
/// pair relaxed because the user's groups or locks put both front faces on one plane, it
/// is only "not behind" (the renderer draws coplanar faces in paint order, so the input
/// view still paints like the clipart).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct OrderPair {
    pub front: InstanceIdx,
    pub back: InstanceIdx,
    pub source: OrderSource,
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub tie: bool,
}

/// A default paint-order pair of parts that the user's constraints make impossible, and
/// what became of it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Relaxed {
    /// The parts (indices into [`Structure::parts`]): `front` is painted later.
    pub front: usize,
    pub back: usize,
    /// `tie` (coplanar front faces, drawn in paint order) or `dropped` (the user's locks
    /// put `front`'s front face behind `back`'s: no order is kept).
    pub kind: RelaxKind,
    /// The user's constraints that make the pair impossible, as annotation keys.
    pub because: Vec<String>,
}

/// How a default pair was relaxed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum RelaxKind {
    Tie,
    Dropped,
}

/// Two geometry parts whose regions overlap (shared area above
/// [`overlap_tolerance`]); `front` is painted later than `back`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Overlap {
    pub back: usize,
    pub front: usize,
    /// The area the two regions share, in square user units.
    pub area: f64,
}

/// A validated structure: what the later stages consume.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Structure {
    pub view: View,
    pub roll: f64,
    pub omega: f64,
    /// One entry per clipart part, in paint order.
    pub parts: Vec<PartStructure>,
    /// The 3D objects, part by part in paint order, copies front to back.
    pub instances: Vec<Instance>,
    pub same_thickness: Vec<Group>,
    pub same_depth: Vec<Group>,
    /// Every depth-order pair in force: the user's, the copies', and the default pairs,
    /// which are the transitive reduction of the paint order among overlapping parts (a
    /// pair a chain of others implies is left out).
    pub order: Vec<OrderPair>,
    /// Every overlapping pair of geometry parts, by `back` then `front` (what a guide
    /// reads to find the part a detail is drawn on; the default order pairs are a
    /// subset of these).
    pub overlaps: Vec<Overlap>,
    /// Default pairs the user's groups and locks made impossible, relaxed (DESIGN.md §2:
    /// what the user says outranks a default); each is also in `warnings`.
    #[serde(default)]
    pub relaxed: Vec<Relaxed>,
    /// Overlapping part pairs `(lower, higher index)` whose default pair the user dropped
    /// (`unordered`), sorted.
    #[serde(default)]
    pub unordered: Vec<(usize, usize)>,
    /// Things that were accepted but ignored (a shading part named in a group, say), and
    /// relaxed default pairs.
    pub warnings: Vec<String>,
}

impl Structure {
    /// The frame of the clipart's view and roll.
    pub fn frame(&self) -> Frame {
        Frame::new(self.view, self.roll)
    }

    /// Every order pair in force, the implied default pairs included: the user's and the
    /// copies' pairs, then a default pair (first instances) for every overlapping pair of
    /// parts the user did not order. [`Structure::order`] is its transitive reduction;
    /// this is for readers that treat a pair as a relation between two parts (a detail
    /// on the part it is drawn on), and for the solver, whose alternation of attribution
    /// and exact solve is path dependent where the optimum is not unique: given the same
    /// pairs in the same order it lands where it always did. (The lazy working set makes the
    /// implied pairs cost only a check per round.)
    pub fn order_with_implied(&self) -> Vec<OrderPair> {
        let mut pairs: Vec<OrderPair> = self
            .order
            .iter()
            .filter(|p| p.source != OrderSource::Default)
            .cloned()
            .collect();
        let kind_of: HashMap<(usize, usize), RelaxKind> = self
            .relaxed
            .iter()
            .map(|r| ((r.front, r.back), r.kind))
            .collect();
        pairs.extend(self.default_overlaps().filter_map(|o| {
            match kind_of.get(&(o.front, o.back)).copied() {
                Some(RelaxKind::Dropped) => None,
                tie => Some(OrderPair {
                    front: self.parts[o.front].first_instance,
                    back: self.parts[o.back].first_instance,
                    source: OrderSource::Default,
                    tie: tie == Some(RelaxKind::Tie),
                }),
            }
        }));
        pairs
    }

    /// How a designer reads instance `i`: the part's label (else its id), with the copy
    /// counted from 1 where the part has copies (`Leg (copy 2)`).
    pub fn name(&self, i: InstanceIdx) -> String {
        let inst = &self.instances[i];
        let part = &self.parts[inst.part];
        let base = part.label.clone().unwrap_or_else(|| part.id.to_string());
        if part.copies > 1 {
            format!("{base} (copy {})", inst.copy + 1)
        } else {
            base
        }
    }

    /// A part's label, else its id.
    pub fn part_name(&self, part: usize) -> String {
        let p = &self.parts[part];
        p.label.clone().unwrap_or_else(|| p.id.to_string())
    }

    /// The overlapping pairs of parts the user did not order (with `in_front`) nor
    /// unorder (with `unordered`): those the paint order orders, directly or through a
    /// chain of default pairs.
    pub fn default_overlaps(&self) -> impl Iterator<Item = &Overlap> {
        let mut explicit: Vec<(usize, usize)> = self
            .order
            .iter()
            .filter(|p| matches!(p.source, OrderSource::Explicit { .. }))
            .map(|p| {
                let (f, b) = (self.instances[p.front].part, self.instances[p.back].part);
                (f.min(b), f.max(b))
            })
            .collect();
        explicit.extend(self.unordered.iter().copied());
        explicit.sort_unstable();
        self.overlaps
            .iter()
            .filter(move |o| explicit.binary_search(&(o.back, o.front)).is_err())
    }

    /// The instance with this id.
    pub fn instance(&self, id: &str) -> Option<InstanceIdx> {
        self.instances.iter().position(|i| i.id == id)
    }

    /// The default structure of a clipart: no annotations.
    pub fn defaults(clipart: &Clipart) -> Structure {
        Structure::resolve(&Annotations::default(), clipart)
            .expect("default annotations are always valid")
    }

    /// Checks annotations against a clipart.
    ///
    /// Errors name the key and ids at fault: unknown ids, `copies` < 1, a group naming an
    /// instance twice, contradictory locks, an order cycle (printed), an unknown view.
    pub fn resolve(a: &Annotations, clipart: &Clipart) -> Result<Structure, Error> {
        let view = match &a.view {
            None => View::Front,
            Some(v) => v
                .parse()
                .map_err(|e: clipflip_geom::ParseViewError| Error::View(e.to_string()))?,
        };
        finite("roll", a.roll)?;
        let omega = a.omega.unwrap_or(DEFAULT_OMEGA);
        if !(omega.is_finite() && omega >= 0.0) {
            return Err(Error::Value {
                key: "omega".into(),
                message: format!("must be a finite number ≥ 0, got {omega}"),
            });
        }
        let part_index: HashMap<&str, usize> = clipart
            .parts
            .iter()
            .enumerate()
            .map(|(i, p)| (p.id.as_str(), i))
            .collect();

        // Part keys first (roles, copies), so instance ids exist before instance keys.
        let mut roles = vec![Role::Geometry; clipart.parts.len()];
        let mut copies = vec![1usize; clipart.parts.len()];
        let mut profiles = vec![None; clipart.parts.len()];
        for (key, pa) in &a.parts {
            let Some(&pi) = part_index.get(key.as_str()) else {
                if split_instance(key).is_some_and(|(p, _)| part_index.contains_key(p)) {
                    if pa.role.is_some() || pa.copies.is_some() || pa.profile.is_some() {
                        return Err(Error::Value {
                            key: format!("parts.{key}"),
                            message: "`role`, `copies` and `profile` belong to the part, not \
                                      one instance"
                                .into(),
                        });
                    }
                    continue;
                }
                return Err(Error::UnknownId {
                    key: format!("parts.{key}"),
                    id: key.clone(),
                });
            };
            if let Some(r) = pa.role {
                roles[pi] = r;
            }
            if pa.profile.is_some() {
                profiles[pi] = pa.profile;
            }
            if let Some(c) = pa.copies {
                if c < 1 {
                    return Err(Error::Copies {
                        part: key.clone(),
                        copies: c,
                    });
                }
                copies[pi] = match usize::try_from(c) {
                    Ok(n) if n <= MAX_COPIES => n,
                    _ => {
                        return Err(Error::Value {
                            key: format!("parts.{key}.copies"),
                            message: format!("at most {MAX_COPIES} copies, got {c}"),
                        })
                    }
                };
            }
        }

        let labels = part_labels(a, &part_index)?;
        let total: usize = (0..clipart.parts.len())
            .filter(|&pi| roles[pi] == Role::Geometry)
            .map(|pi| copies[pi])
            .sum();
        let singles = (0..clipart.parts.len())
            .filter(|&pi| roles[pi] == Role::Geometry)
            .count();
        if total > MAX_INSTANCES.max(singles) {
            let most = (0..clipart.parts.len())
                .filter(|&pi| roles[pi] == Role::Geometry)
                .max_by_key(|&pi| copies[pi])
                .map(|pi| clipart.parts[pi].id.to_string())
                .unwrap_or_default();
            return Err(Error::Value {
                key: format!("parts.{most}.copies"),
                message: format!(
                    "the copies make {total} 3D objects in all; at most {MAX_INSTANCES} \
                     (each costs the solver and every view)"
                ),
            });
        }
        let mut parts = Vec::with_capacity(clipart.parts.len());
        let mut instances = Vec::new();
        for (pi, p) in clipart.parts.iter().enumerate() {
            let n = if roles[pi] == Role::Geometry {
                copies[pi]
            } else {
                0
            };
            parts.push(PartStructure {
                id: p.id.clone(),
                role: roles[pi],
                copies: n,
                first_instance: instances.len(),
                profile: profiles[pi],
                label: labels[pi].clone(),
            });
            for k in 0..n {
                instances.push(Instance {
                    id: if n == 1 {
                        p.id.to_string()
                    } else {
                        format!("{}@{k}", p.id)
                    },
                    part: pi,
                    copy: k,
                    thickness: None,
                    depth: None,
                });
            }
        }
        let mut warnings = Vec::new();
        let resolver = Names {
            parts: &parts,
            part_index: &part_index,
        };

        // Locks.
        for (key, pa) in &a.parts {
            let at = format!("parts.{key}");
            let targets = resolver.resolve(key, &at, &mut warnings)?;
            if let Some(t) = pa.thickness {
                if !(t.is_finite() && t > 0.0) {
                    return Err(Error::Value {
                        key: format!("{at}.thickness"),
                        message: format!("must be a finite number > 0, got {t}"),
                    });
                }
                for &i in &targets {
                    instances[i].thickness = Some(t);
                }
            }
            if let Some(z) = pa.depth {
                finite(&format!("{at}.depth"), z)?;
                // A lock belongs to what it was set on. In version 2 a bare part id with
                // copies is not one thing: its copies stand one behind the other, so one
                // depth for all of them is not what anyone set (version 1 kept it).
                if a.version >= 2 && targets.len() > 1 && part_index.contains_key(key.as_str()) {
                    let last = targets.len() - 1;
                    return Err(Error::Value {
                        key: format!("{at}.depth"),
                        message: format!(
                            "`{key}` has {} copies, one behind the other, so one depth cannot \
                             hold them all; lock the copy you mean: `{key}@0` (front) … \
                             `{key}@{last}` (back)",
                            targets.len()
                        ),
                    });
                }
                for &i in &targets {
                    instances[i].depth = Some(z);
                }
            }
        }

        let same_thickness = groups(
            "same_thickness",
            &a.same_thickness,
            &resolver,
            &mut warnings,
        )?;
        let same_depth = groups("same_depth", &a.same_depth, &resolver, &mut warnings)?;
        check_locks("same_thickness", &same_thickness, &instances, |i| {
            i.thickness
        })?;
        check_locks("same_depth", &same_depth, &instances, |i| i.depth)?;

        // Order: explicit pairs, then copies, then defaults for part pairs not given.
        let mut order = Vec::new();
        let mut explicit_parts: Vec<(usize, usize)> = Vec::new();
        for (n, [f, b]) in a.in_front.iter().enumerate() {
            let key = format!("in_front[{n}]");
            let fronts = resolver.resolve(f, &key, &mut warnings)?;
            let backs = resolver.resolve(b, &key, &mut warnings)?;
            for &fi in &fronts {
                for &bi in &backs {
                    if fi == bi {
                        return Err(Error::SelfOrder {
                            key,
                            id: instances[fi].id.clone(),
                        });
                    }
                    order.push(OrderPair {
                        front: fi,
                        back: bi,
                        source: OrderSource::Explicit { key: key.clone() },
                        tie: false,
                    });
                    let (pf, pb) = (instances[fi].part, instances[bi].part);
                    explicit_parts.push((pf.min(pb), pf.max(pb)));
                }
            }
        }
        for p in &parts {
            let r = p.instances();
            for i in r.start..r.end.saturating_sub(1) {
                order.push(OrderPair {
                    front: i,
                    back: i + 1,
                    source: OrderSource::Copies,
                    tie: false,
                });
            }
        }
        let geometry: Vec<usize> = (0..parts.len()).filter(|&i| parts[i].copies > 0).collect();
        explicit_parts.sort_unstable();
        let overlaps = overlapping_pairs(clipart, &geometry);
        let unordered = unordered_pairs(a, &resolver, &overlaps, &explicit_parts, &mut warnings)?;
        let mut left_to_user = explicit_parts.clone();
        left_to_user.extend(unordered.iter().copied());
        left_to_user.sort_unstable();
        let relaxed = relax_defaults(
            &overlaps,
            &left_to_user,
            &parts,
            &instances,
            &same_depth,
            &same_thickness,
        );
        warnings.extend(relaxed_warnings(&relaxed, &parts));
        let kind_of: HashMap<(usize, usize), RelaxKind> = relaxed
            .iter()
            .map(|r| ((r.front, r.back), r.kind))
            .collect();
        for (front, back) in paint_order_pairs(&overlaps, parts.len(), &left_to_user) {
            // For the input view only the front-most copies are visible, so the paint
            // order binds those; the copies order does the rest.
            let kind = kind_of.get(&(front, back)).copied();
            if kind == Some(RelaxKind::Dropped) {
                continue;
            }
            order.push(OrderPair {
                front: parts[front].first_instance,
                back: parts[back].first_instance,
                source: OrderSource::Default,
                tie: kind == Some(RelaxKind::Tie),
            });
        }
        if let Some(cycle) = find_cycle(instances.len(), &order) {
            let because = cycle
                .windows(2)
                .map(|w| {
                    let pair = order.iter().find(|p| p.front == w[0] && p.back == w[1]);
                    match pair.map(|p| &p.source) {
                        Some(OrderSource::Explicit { key }) => key.clone(),
                        Some(OrderSource::Copies) => "copies".to_string(),
                        _ => "paint order".to_string(),
                    }
                })
                .collect();
            return Err(Error::Cycle {
                cycle: cycle.into_iter().map(|i| instances[i].id.clone()).collect(),
                because,
            });
        }

        Ok(Structure {
            view,
            roll: a.roll,
            omega,
            parts,
            instances,
            same_thickness,
            same_depth,
            order,
            overlaps,
            relaxed,
            unordered,
            warnings,
        })
    }
}

/// Pairs named one by one in the warnings; beyond, a group's pairs are counted (a stack of
/// 190 shapes in one group relaxes 15,000 pairs: one line says it).
const NAMED_PAIRS: usize = 4;

/// The warnings of the relaxed pairs: one per pair, in the user's words, or where more
/// than [`NAMED_PAIRS`] share a reason and a kind, one for them all.
fn relaxed_warnings(relaxed: &[Relaxed], parts: &[PartStructure]) -> Vec<String> {
    let name = |p: usize| match &parts[p].label {
        Some(l) => format!("{l} ({})", parts[p].id),
        None => parts[p].id.to_string(),
    };
    // (how, because) → the pairs relaxed so.
    type Reason<'a> = (RelaxKind, &'a [String]);
    let mut by_reason: Vec<(Reason, Vec<&Relaxed>)> = Vec::new();
    for r in relaxed {
        let key = (r.kind, r.because.as_slice());
        match by_reason.iter_mut().find(|(k, _)| *k == key) {
            Some((_, v)) => v.push(r),
            None => by_reason.push((key, vec![r])),
        }
    }
    let mut out = Vec::new();
    for ((kind, because), rs) in by_reason {
        let because = because.join(", ");
        if rs.len() > NAMED_PAIRS {
            let mut named: Vec<usize> = rs.iter().flat_map(|r| [r.front, r.back]).collect();
            named.sort_unstable();
            named.dedup();
            let shown: Vec<String> = named.iter().take(NAMED_PAIRS).map(|&p| name(p)).collect();
            let what = match kind {
                RelaxKind::Tie => {
                    "share their front faces, so each is drawn over the parts \
                                   it is painted over on that face (ties)"
                }
                RelaxKind::Dropped => {
                    "are put behind the parts they are painted over; those \
                                       default orders are dropped"
                }
            };
            out.push(format!(
                "paint order: {} overlapping pairs of {} parts ({}, …) {what} ({because})",
                rs.len(),
                named.len(),
                shown.join(", "),
            ));
            continue;
        }
        for r in rs {
            let (f, b) = (name(r.front), name(r.back));
            out.push(match kind {
                RelaxKind::Tie => format!(
                    "paint order: {f} and {b} share their front face ({because}), so {f} is \
                     drawn over {b} on that face (a tie) rather than in front of it"
                ),
                RelaxKind::Dropped => format!(
                    "paint order: {f} is painted over {b} but {because} put it behind; the \
                     default order of the two is dropped"
                ),
            });
        }
    }
    out
}

/// The `label` of every part (schema version 2): on a part id, not an instance, one line
/// of at most [`MAX_LABEL`] characters once trimmed.
fn part_labels(
    a: &Annotations,
    part_index: &HashMap<&str, usize>,
) -> Result<Vec<Option<String>>, Error> {
    let mut labels = vec![None; part_index.len()];
    for (key, pa) in &a.parts {
        let Some(label) = &pa.label else { continue };
        let at = format!("parts.{key}.label");
        let Some(&pi) = part_index.get(key.as_str()) else {
            return Err(Error::Value {
                key: at,
                message: "a label names a part, not one instance".into(),
            });
        };
        let label = label.trim();
        if label.is_empty() || label.chars().count() > MAX_LABEL || label.contains(['\n', '\r']) {
            return Err(Error::Value {
                key: at,
                message: format!("must be one line of 1 to {MAX_LABEL} characters"),
            });
        }
        labels[pi] = Some(label.to_string());
    }
    Ok(labels)
}

/// The longest part label, in characters.
pub const MAX_LABEL: usize = 80;

/// The `unordered` pairs as part pairs `(lower, higher)`: each must name two different
/// geometry parts; a pair that does not overlap, or that `in_front` orders already, has
/// no default pair to drop and is kept with a warning.
fn unordered_pairs(
    a: &Annotations,
    names: &Names<'_>,
    overlaps: &[Overlap],
    explicit: &[(usize, usize)],
    warnings: &mut Vec<String>,
) -> Result<Vec<(usize, usize)>, Error> {
    let mut out = Vec::new();
    for (n, [x, y]) in a.unordered.iter().enumerate() {
        let key = format!("unordered[{n}]");
        let part = |name: &str, warnings: &mut Vec<String>| -> Result<Option<usize>, Error> {
            Ok(names
                .resolve(name, &key, warnings)?
                .first()
                .map(|&i| names.part_of(i)))
        };
        let (Some(px), Some(py)) = (part(x, warnings)?, part(y, warnings)?) else {
            continue;
        };
        if px == py {
            return Err(Error::SelfOrder { key, id: x.clone() });
        }
        let pair = (px.min(py), px.max(py));
        if explicit.binary_search(&pair).is_ok() {
            warnings.push(format!(
                "{key}: `{x}` and `{y}` are ordered by in_front, which wins; nothing to drop"
            ));
        } else if !overlaps.iter().any(|o| (o.back, o.front) == pair) {
            warnings.push(format!(
                "{key}: `{x}` and `{y}` do not overlap, so they have no paint order to drop"
            ));
        }
        out.push(pair);
    }
    out.sort_unstable();
    out.dedup();
    Ok(out)
}

/// The default pairs (among `overlaps`, less the part pairs in `left`, sorted) that the
/// user's groups and locks make impossible: a default pair asks the front face of the
/// later-painted part's first instance to be ε in front of the earlier one's. Where the
/// same-depth and same-thickness classes of the two are one (or locks fix both centres
/// and thicknesses) their front faces are fixed relative to each other: at the same
/// place, the pair is relaxed to a tie; behind, it is dropped. Pairs the constraints
/// leave free are untouched (the solver's conflict search names what is left).
fn relax_defaults(
    overlaps: &[Overlap],
    left: &[(usize, usize)],
    parts: &[PartStructure],
    instances: &[Instance],
    same_depth: &[Group],
    same_thickness: &[Group],
) -> Vec<Relaxed> {
    let zc = Classes::new(instances.len(), same_depth);
    let dc = Classes::new(instances.len(), same_thickness);
    // The lock of each class (by root): any member's (check_locks made them agree).
    // Computed once: the pairs below are up to the clipart stage's overlap limit.
    let class_locks = |c: &Classes, get: fn(&Instance) -> Option<f64>| {
        let mut lock = vec![None; instances.len()];
        for (i, inst) in instances.iter().enumerate() {
            if let Some(v) = get(inst) {
                lock[c.of[i]] = Some(v);
            }
        }
        lock
    };
    let z_lock = class_locks(&zc, |x| x.depth);
    let d_lock = class_locks(&dc, |x| x.thickness);
    let mut out = Vec::new();
    for o in overlaps {
        if left.binary_search(&(o.back, o.front)).is_ok() {
            continue;
        }
        let (f, b) = (parts[o.front].first_instance, parts[o.back].first_instance);
        let mut because = Vec::new();
        // Δ of centres and of thicknesses, where the constraints fix it.
        let dz = if zc.of[f] == zc.of[b] {
            because.extend(zc.keys(f, b));
            Some(0.0)
        } else {
            match (z_lock[zc.of[f]], z_lock[zc.of[b]]) {
                (Some(x), Some(y)) => {
                    because.push(format!(
                        "the depth locks of {} and {}",
                        parts[o.front].id, parts[o.back].id
                    ));
                    Some(x - y)
                }
                _ => None,
            }
        };
        let dd = if dc.of[f] == dc.of[b] {
            because.extend(dc.keys(f, b));
            Some(0.0)
        } else {
            match (d_lock[dc.of[f]], d_lock[dc.of[b]]) {
                (Some(x), Some(y)) => {
                    because.push(format!(
                        "the thickness locks of {} and {}",
                        parts[o.front].id, parts[o.back].id
                    ));
                    Some(x - y)
                }
                _ => None,
            }
        };
        let (Some(dz), Some(dd)) = (dz, dd) else {
            continue;
        };
        // Front faces at z ± d/2: their gap is fixed.
        let gap = dz + 0.5 * dd;
        let scale = instances[f]
            .depth
            .unwrap_or(0.0)
            .abs()
            .max(instances[f].thickness.unwrap_or(0.0))
            .max(1.0);
        let kind = if gap.abs() <= 1e-9 * scale {
            RelaxKind::Tie
        } else if gap < 0.0 {
            RelaxKind::Dropped
        } else {
            continue; // the locks put it in front already
        };
        because.dedup();
        out.push(Relaxed {
            front: o.front,
            back: o.back,
            kind,
            because,
        });
    }
    out
}

/// Union-find classes of instances joined by groups, with the group keys.
struct Classes {
    of: Vec<usize>,
    /// `(class root, key)` of every group.
    keys: Vec<(usize, String)>,
}

impl Classes {
    fn new(n: usize, groups: &[Group]) -> Classes {
        let mut parent: Vec<usize> = (0..n).collect();
        fn root(p: &mut [usize], mut i: usize) -> usize {
            while p[i] != i {
                p[i] = p[p[i]];
                i = p[i];
            }
            i
        }
        for g in groups {
            for w in g.members.windows(2) {
                let (a, b) = (root(&mut parent, w[0]), root(&mut parent, w[1]));
                if a != b {
                    parent[a.max(b)] = a.min(b);
                }
            }
        }
        let of: Vec<usize> = (0..n).map(|i| root(&mut parent, i)).collect();
        let keys = groups
            .iter()
            .map(|g| (of[g.members[0]], g.key.clone()))
            .collect();
        Classes { of, keys }
    }

    /// The keys of the groups of the class that `a` and `b` share (a chain of groups may
    /// join them, so every group of the class is named).
    fn keys(&self, a: usize, b: usize) -> Vec<String> {
        let r = self.of[a];
        debug_assert_eq!(r, self.of[b]);
        self.keys
            .iter()
            .filter(|(c, _)| *c == r)
            .map(|(_, k)| k.clone())
            .collect()
    }
}

/// Copies of one part beyond this are surely a typo (and would blow up the solver).
pub const MAX_COPIES: usize = 100;

/// 3D objects (instances, copies counted) in all that copies may make: a build of this
/// many takes seconds. It binds only copies: a clipart's own parts (one object each, at
/// most the clipart stage's 2,000) always build.
pub const MAX_INSTANCES: usize = 500;

fn finite(key: &str, v: f64) -> Result<(), Error> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(Error::Value {
            key: key.to_string(),
            message: format!("must be a finite number, got {v}"),
        })
    }
}

/// `("leg", 1)` for `"leg@1"`.
fn split_instance(name: &str) -> Option<(&str, usize)> {
    let (p, k) = name.rsplit_once('@')?;
    Some((p, k.parse().ok()?))
}

struct Names<'a> {
    parts: &'a [PartStructure],
    part_index: &'a HashMap<&'a str, usize>,
}

impl Names<'_> {
    /// The part instance `i` belongs to.
    fn part_of(&self, i: InstanceIdx) -> usize {
        self.parts
            .iter()
            .position(|p| p.instances().contains(&i))
            .expect("instance indices come from the parts")
    }

    /// The id of instance `i`, as [`Structure::resolve`] names it.
    fn instance_id(&self, i: InstanceIdx) -> String {
        let p = self
            .parts
            .iter()
            .find(|p| p.instances().contains(&i))
            .expect("instance indices come from the parts");
        if p.copies == 1 {
            p.id.to_string()
        } else {
            format!("{}@{}", p.id, i - p.first_instance)
        }
    }

    /// The instances a name stands for: a bare part id is every instance of the part,
    /// `part@k` one. Names of shading or ignored parts resolve to nothing, with a warning.
    fn resolve(
        &self,
        name: &str,
        key: &str,
        warnings: &mut Vec<String>,
    ) -> Result<Vec<InstanceIdx>, Error> {
        let unknown = || Error::UnknownId {
            key: key.to_string(),
            id: name.to_string(),
        };
        let (pi, copy) = match self.part_index.get(name) {
            Some(&pi) => (pi, None),
            None => {
                let (p, k) = split_instance(name).ok_or_else(unknown)?;
                (*self.part_index.get(p).ok_or_else(unknown)?, Some(k))
            }
        };
        let part = &self.parts[pi];
        if part.role != Role::Geometry {
            warnings.push(
                format!(
                "{key}: `{name}` has role {:?} and takes no part in the reconstruction; ignored",
                part.role
            )
                .to_lowercase(),
            );
            return Ok(Vec::new());
        }
        match copy {
            None => Ok(part.instances().collect()),
            // `part@0` is accepted for a single-copy part.
            Some(k) if k < part.copies => Ok(vec![part.first_instance + k]),
            Some(_) => Err(unknown()),
        }
    }
}

fn groups(
    key: &str,
    given: &[Vec<String>],
    names: &Names<'_>,
    warnings: &mut Vec<String>,
) -> Result<Vec<Group>, Error> {
    let mut out = Vec::new();
    for (n, names_in_group) in given.iter().enumerate() {
        let gkey = format!("{key}[{n}]");
        let mut members: Vec<InstanceIdx> = Vec::new();
        let mut seen: BTreeSet<InstanceIdx> = BTreeSet::new();
        for name in names_in_group {
            for i in names.resolve(name, &gkey, warnings)? {
                if !seen.insert(i) {
                    let id = names.instance_id(i);
                    return Err(Error::Duplicate { key: gkey, id });
                }
                members.push(i);
            }
        }
        if members.len() >= 2 {
            out.push(Group { key: gkey, members });
        }
    }
    Ok(out)
}

/// Every group, joined where groups share members, holds at most one locked value.
fn check_locks(
    key: &str,
    groups: &[Group],
    instances: &[Instance],
    lock: impl Fn(&Instance) -> Option<f64>,
) -> Result<(), Error> {
    // Union-find over instances, one class per connected set of groups.
    let mut parent: Vec<usize> = (0..instances.len()).collect();
    fn root(parent: &mut [usize], mut i: usize) -> usize {
        while parent[i] != i {
            parent[i] = parent[parent[i]];
            i = parent[i];
        }
        i
    }
    let mut class_key: HashMap<usize, String> = HashMap::new();
    for g in groups {
        for w in g.members.windows(2) {
            let (a, b) = (root(&mut parent, w[0]), root(&mut parent, w[1]));
            parent[a] = b;
        }
    }
    for g in groups {
        let r = root(&mut parent, g.members[0]);
        class_key.entry(r).or_insert_with(|| g.key.clone());
    }
    let mut first_lock: HashMap<usize, (InstanceIdx, f64)> = HashMap::new();
    for (i, inst) in instances.iter().enumerate() {
        let Some(v) = lock(inst) else { continue };
        let r = root(&mut parent, i);
        match first_lock.get(&r) {
            None => {
                first_lock.insert(r, (i, v));
            }
            Some(&(j, w)) if (w - v).abs() > 1e-9 * w.abs().max(v.abs()).max(1.0) => {
                let gkey = groups
                    .iter()
                    .find(|g| g.members.contains(&i) || g.members.contains(&j))
                    .map(|g| g.key.clone())
                    .unwrap_or_else(|| key.to_string());
                return Err(Error::LockConflict {
                    key: gkey,
                    a: instances[j].id.clone(),
                    va: w,
                    b: inst.id.clone(),
                    vb: v,
                });
            }
            Some(_) => {}
        }
    }
    Ok(())
}

/// Every overlapping pair among the `geometry` parts (in paint order), by back then
/// front. Only pairs whose bounding boxes meet get the exact (costly) test; their number
/// is bounded by the clipart stage's limit on overlapping boxes.
fn overlapping_pairs(clipart: &Clipart, geometry: &[usize]) -> Vec<Overlap> {
    let bbox: Vec<_> = geometry
        .iter()
        .map(|&p| clipart.parts[p].region.bbox())
        .collect();
    let mut out = Vec::new();
    for (n, &back) in geometry.iter().enumerate() {
        for (m, &front) in geometry.iter().enumerate().skip(n + 1) {
            if !bbox[n].overlaps(bbox[m]) {
                continue;
            }
            let (ra, rb) = (&clipart.parts[back].region, &clipart.parts[front].region);
            let area = overlap_area(ra, rb);
            if area > overlap_tolerance(ra, rb) {
                out.push(Overlap { back, front, area });
            }
        }
    }
    out
}

/// The default order pairs `(front, back)`: the transitive reduction of "painted later
/// and overlapping" over `overlaps` (part pairs in `explicit`, sorted, are left to the
/// user's `in_front`).
///
/// A pair implied by a chain of others (`a` over `b` over `c` implies `a` over `c`: the
/// order is on front faces with a margin, DESIGN.md §4, so it is transitive) adds nothing
/// to the solver, so it is left out: a stack of N mutually overlapping shapes gives
/// N − 1 pairs, not N(N − 1)/2, and the cycle check, the API and the solver's lazy
/// rounds see N. Each part's overlapped earlier parts are visited from the nearest in
/// paint order down, with the set of parts its pairs so far put behind it; one already
/// in that set is implied. Cost: O(parts² / 64) words of bit sets plus O(overlaps).
fn paint_order_pairs(
    overlaps: &[Overlap],
    parts: usize,
    explicit: &[(usize, usize)],
) -> Vec<(usize, usize)> {
    let mut under: Vec<Vec<usize>> = vec![Vec::new(); parts];
    for o in overlaps {
        if explicit.binary_search(&(o.back, o.front)).is_err() {
            under[o.front].push(o.back);
        }
    }
    let words = parts.div_ceil(64);
    // behind[j]: the parts the pairs put behind part j.
    let mut behind = vec![0u64; parts * words];
    let mut pairs = Vec::new();
    for (j, backs) in under.iter_mut().enumerate() {
        backs.sort_unstable_by(|a, b| b.cmp(a));
        let (done, rest) = behind.split_at_mut(j * words);
        let mine = &mut rest[..words];
        for &i in backs.iter() {
            if mine[i / 64] & (1 << (i % 64)) != 0 {
                continue;
            }
            pairs.push((j, i));
            mine[i / 64] |= 1 << (i % 64);
            for (m, d) in mine.iter_mut().zip(&done[i * words..(i + 1) * words]) {
                *m |= d;
            }
        }
    }
    pairs
}

/// A cycle in the order graph, as instance indices `a, b, …, a`.
fn find_cycle(n: usize, order: &[OrderPair]) -> Option<Vec<InstanceIdx>> {
    let mut adj = vec![Vec::new(); n];
    for p in order {
        adj[p.front].push(p.back);
    }
    // Iterative DFS with colours: 0 new, 1 on stack, 2 done.
    let mut colour = vec![0u8; n];
    let mut stack: Vec<(usize, usize)> = Vec::new();
    for start in 0..n {
        if colour[start] != 0 {
            continue;
        }
        stack.push((start, 0));
        colour[start] = 1;
        while let Some(&mut (v, ref mut next)) = stack.last_mut() {
            if let Some(&w) = adj[v].get(*next) {
                *next += 1;
                match colour[w] {
                    0 => {
                        colour[w] = 1;
                        stack.push((w, 0));
                    }
                    1 => {
                        let pos = stack.iter().position(|&(u, _)| u == w).unwrap_or(0);
                        let mut cycle: Vec<usize> = stack[pos..].iter().map(|&(u, _)| u).collect();
                        cycle.push(w);
                        return Some(cycle);
                    }
                    _ => {}
                }
            } else {
                colour[v] = 2;
                stack.pop();
            }
        }
    }
    None
}
