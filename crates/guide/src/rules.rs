//! The rules guide: a training-free guess of the object's 3D shape from the clipart and
//! its structure alone.
//!
//! # Design
//! A guide only has to say how deep each part is and where, so the rules guide first
//! estimates, for every part instance, a depth slab `[z − d/2, z + d/2]` (the shape the
//! extrude stage fits: every part is an extrusion of its region), then emits samples on
//! that slab's surface (front cap, back cap and side walls, at a uniform density). Pure
//! inflation (Teddy, Igarashi et al. 1999; Monster Mash, Dvorožňák et al. 2020: depth
//! from the distance transform of each region, stacked in paint order) gives every part
//! a depth proportional to its drawn width: right for rods and blobs, wrong for
//! everything whose depth has nothing to do with its drawn width: a seat seen edge-on,
//! the window painted on a wall, a backrest behind a seat, the copies of a leg. So
//! inflation is one cue among several. The cues, in the order they are applied:
//!
//! 1. **Object depth** `D`, unobservable from one view, from a prior: an object is about
//!    as deep as its smaller visible extent, `D = κ · s` with `s` the shorter side of the
//!    silhouette's bounding box (the union of the geometry parts) and `κ` =
//!    [`RulesOptions::depth_ratio`] (0.75) for front and back views,
//!    [`RulesOptions::depth_ratio_side`] (0.9) for left and right views (what is drawn
//!    from the side is long, a vehicle, a bed, a barn, and about as wide as it is tall)
//!    and [`RulesOptions::depth_ratio_top`] (0.3) for top and bottom views (what is
//!    drawn from above, a desk, a boat, a plane, is mostly low). Every part stays inside
//!    `[−D/2, D/2]` unless the structure or a stack of details forces it out.
//! 2. **Shape of each region.** `w` is twice the maximal inscribed radius (a raster
//!    distance transform refined on the exact outline). A *band* is long (`area ≥ 3 w²`)
//!    and straight (its length `area / w` at most 1.5 times its bounding box's diagonal,
//!    so rings are not bands); a *plank* is a band with `area ≥ 4 w²`
//!    ([`RulesOptions::plank`]); a *wire* is a loop (a region with holes narrower than
//!    a quarter of its bounding box: a wheel's rim, a bicycle frame). Everything else is
//!    *broad*.
//! 3. **Relations in paint order** (only between overlapping parts, the structure's order
//!    pairs, so the cost follows the overlaps): a later part with 90 % of its area
//!    ([`RulesOptions::contained`]) inside a larger earlier one is *drawn on* it; a
//!    plank reaching across three quarters of an earlier broad part it overlaps *crosses*
//!    it; a broad part reaching out of an earlier broad part or board at least a quarter
//!    its size ([`RulesOptions::join`]) *joins* it (a roof on its walls, an armrest on a
//!    seat, a blanket on a mattress).
//! 4. **Own thickness.**
//!    - A *rod* (a part made of a stroke, [`rod_width`]: a lamp's pole, a fender, a
//!      spoke) is as deep as its stroke is wide, whatever it is drawn on or crosses: a
//!      drawn pole or wire is round in section.
//!    - A *board seen edge-on* (a shelf, a seat, a table top, a side panel) is a plank at
//!      most `D/3` thick ([`RulesOptions::board_thickness`]) and at least 0.4 of the
//!      silhouette long along its axis ([`RulesOptions::board_length`]), horizontal or
//!      standing on the ground, and not drawn on another part, unless it spans that part
//!      (a shelf in front of the back panel): it spans the object depth `D`.
//!    - A *detail* (drawn on a part: a window on a wall, a handle on a door, an eye on a
//!      face) is a relief `min(w, 0.05 D)` thick ([`RulesOptions::relief`]).
//!    - A *plate* (a broad part crossed by a plank or holding a board: a backrest behind a
//!      seat, the back panel of a shelf, a wing under a fuselage) is `min(w, 0.1 D)`
//!      thick ([`RulesOptions::plate`]) and sits at the back of those planks (seen from
//!      above: at their middle).
//!    - The object's *main body* (a broad part covering at least 40 % of the
//!      silhouette, [`RulesOptions::body`]: a fridge's cabinet, a barn's walls) is what
//!      the prior `D` describes: it spans `D`.
//!    - Everything else is inflated, as deep as it is wide, `d = min(w, D)` (a stroke
//!      becomes a rod, a wire keeps its stroke as a round cross-section, a broad part
//!      becomes a body), centred on the clipart plane; a joined part then takes the slab
//!      of the part it joins.
//!    - Seen from above, gravity points along the view axis: a detail *stands on* what it
//!      is drawn on, `0.5 · min(w, D)` high ([`RulesOptions::stand`]), and a board drawn
//!      on a part is a panel standing on its edge, `D` high (a monitor on a desk).
//! 5. **Copies** ("multiple objects", `copies = K`) are spread evenly, front to back,
//!    through the depth of the deepest part holding them (the broad parts and boards
//!    touching them along their side, see 6), or through `D` when none does: legs under a
//!    seat span the object, pedals on a crank stay within the crank. Each is at most
//!    `1/(2K)` of that depth thick so the copies stay apart.
//! 6. **Support.** A part holding copies (touching or overlapping them, and for an
//!    elongated part along its side rather than at its ends: a rung between two legs is
//!    not holding them) must reach every copy, so it spans their whole depth range (legs
//!    under a seat, wheels against a car body, feet under a fridge).
//! 7. **Locks and groups.** Locked thicknesses and depths are taken as given.
//!    `same_thickness` groups take their smallest member's thickness (a copy's limit
//!    binds the group); `same_depth` groups take the depth of a member fixed by rules
//!    4–7 (a lock, a copy, a support, a board) when there is one, else their mean. A
//!    fixed slab that would stick out of the object is made thinner (a panel in a group
//!    with the back legs becomes a thin back panel).
//! 8. **Paint order, with contact.** In topological order of the structure's order pairs
//!    (overlapping parts: later paints in front; explicit `in_front` pairs; copies), a
//!    detail is moved so that its back face rests on the front face of what it is drawn
//!    on (no gap, no interpenetration: details stack, a pane on a window on a wall), and
//!    every other movable part's front face goes at least [`RulesOptions::gap`] · `D`
//!    in front of the front face of each part it covers, so the input view paints like
//!    the clipart. Parts fixed by rules 4–7 (boards, copies, supports, locks, groups) do
//!    not move; the solver reconciles them.
//!
//! The rules and constants were chosen on the 16 generated cases of `fixtures/cases`
//! (what their truth looks like: details are thin reliefs on the front face, boards span
//! the object, back panels are thin) and checked on the 4 public cases of
//! `fixtures/benchmark` as held out. Through the exact solver (`clipflip eval DIR
//! --guide builtin`) the rules guide scores a mean novel-view IoU of 0.76 (volume IoU
//! 0.66) on the generated cases, against 0.36 / 0.50 / 0.63 (0.24 / 0.37 / 0.50) for the
//! flat baseline at 10 / 20 / 30 % depth, and 0.76 (0.64) on the public cases, against
//! 0.41 / 0.48 / 0.58 (0.26 / 0.27 / 0.34).
//!
//! The layout of every instance is available on its own as [`layout`], with the rule
//! that fixed it. It takes a median 4 ms per Twemoji SVG (3,720 files, default
//! structure; 38 ms at most).
//!
//! # Limits
//! One view cannot tell a board seen edge-on from a rod (a chair's rail between its legs
//! becomes a board), nor a thin panel seen face-on from a thick body (a television's
//! bezel becomes a block as deep as the object), nor a tall thing standing on a surface
//! seen from above from a flat one (a mug and a coaster): all are guessed from the cues
//! above. The prior `D` sets the scale of every depth that no cue fixes, and real
//! objects range from about a third to more than one times their smaller visible extent
//! deep (a bookshelf 0.45, a bus 1.1 on the generated cases); seen from above the range
//! is wider still (a plane 0.13, a stove 0.75).

use std::collections::HashMap;

use clipflip_clipart::Clipart;
use clipflip_geom::{Frame, Point, Rect, Region, Rng, View, P3, V3};
use clipflip_structure::{overlap_area, OrderSource, Role, Structure};
use serde::{Deserialize, Serialize};

use crate::{Error, GuideSample, Silhouette};

/// Parameters of the rules guide.
#[derive(Clone, Debug, PartialEq)]
pub struct RulesOptions {
    /// `κ` of the object depth prior `D = κ s` for front and back views. Default 0.75.
    pub depth_ratio: f64,
    /// `κ` for left and right views. Default 0.9.
    pub depth_ratio_side: f64,
    /// `κ` for top and bottom views. Default 0.3.
    pub depth_ratio_top: f64,
    /// Front-face gap between a part and one it covers, as a fraction of `D`.
    /// Default 0.01.
    pub gap: f64,
    /// A part is a band (a board seen edge-on, or a rod) when its area is at least this
    /// many times its squared width `(2r)²`. Default 3.
    pub band: f64,
    /// A band is shaped like a plank (a board, a bar) when its area is at least this
    /// many times its squared width. Default 4.
    pub plank: f64,
    /// A board seen edge-on is at most this fraction of the object depth thick.
    /// Default 1/3.
    pub board_thickness: f64,
    /// A board seen edge-on is at least this fraction of the silhouette long (along its
    /// own long axis). Default 0.4.
    pub board_length: f64,
    /// A part counts as drawn on an earlier, larger one when at least this fraction of
    /// its area lies inside it. Default 0.9.
    pub contained: f64,
    /// Thickness of a detail (a relief on the part it is drawn on) as a fraction of `D`,
    /// at most its inflation thickness. Default 0.05.
    pub relief: f64,
    /// Seen from above, height of a detail standing on the part it is drawn on, as a
    /// fraction of its inflation thickness `min(2r, D)`. Default 0.5.
    pub stand: f64,
    /// Thickness of a plate (a broad part crossed by a bar) as a fraction of `D`, at
    /// most its inflation thickness. Default 0.1.
    pub plate: f64,
    /// A broad part covering at least this fraction of the silhouette area is the
    /// object's main body and spans the object depth. Default 0.4.
    pub body: f64,
    /// A broad part joins an earlier broad part it overlaps and reaches out of when its
    /// area is at least this fraction of that part's. Default 0.25.
    pub join: f64,
    /// Total number of samples, spread over the instances by surface area (at least 16
    /// each). Default 6 000: the solve recovers the slabs as well from 5 000 as from
    /// 20 000 on the benchmark (volume IoU 0.640 public, 0.665 own cases either way) at
    /// a third of the cost of guide and solve.
    pub samples: usize,
}

impl Default for RulesOptions {
    fn default() -> Self {
        RulesOptions {
            depth_ratio: 0.75,
            depth_ratio_side: 0.9,
            depth_ratio_top: 0.3,
            gap: 0.01,
            band: 3.0,
            plank: 4.0,
            board_thickness: 1.0 / 3.0,
            board_length: 0.4,
            contained: 0.9,
            relief: 0.05,
            stand: 0.5,
            plate: 0.1,
            body: 0.4,
            join: 0.25,
            samples: 6_000,
        }
    }
}

/// What fixed an instance's slab.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DepthRule {
    /// Its own width (inflation), placed by the paint order.
    Shape,
    /// Spread through the object as one of several copies.
    Copy,
    /// Spans the copies of a part it supports.
    Support,
    /// A board seen edge-on: spans the object depth.
    Board,
    /// A lock of the annotations.
    Locked,
    /// A `same_depth` group with a fixed member.
    Group,
    /// Drawn on a larger part: a relief on its front face (seen from above: standing on
    /// it).
    Detail,
    /// The object's main body (a broad part covering much of the silhouette): spans the
    /// object depth.
    Body,
    /// A broad part crossed by a bar (a backrest behind a seat): a thin plate.
    Plate,
    /// A broad part reaching out of a comparable earlier one (a roof on its walls):
    /// spans its depth.
    Joined,
    /// A rod (a part made of a stroke: a pole, a fender, a spoke): as deep as its stroke
    /// is wide, placed by the paint order.
    Rod,
}

/// The stroke width of a part made of a stroke ([`PartSource::Stroke`]), `None` for any
/// other part.
pub fn rod_width(part: &clipflip_clipart::Part) -> Option<f64> {
    if part.source != clipflip_clipart::PartSource::Stroke {
        return None;
    }
    part.stroke
        .map(|s| s.width)
        .filter(|w| w.is_finite() && *w > 0.0)
}

impl DepthRule {
    /// Whether the rule fixes the slab against the paint-order pass.
    fn is_fixed(self) -> bool {
        matches!(
            self,
            DepthRule::Copy
                | DepthRule::Support
                | DepthRule::Board
                | DepthRule::Locked
                | DepthRule::Group
        )
    }
}

/// The rules guide's slab of one instance, in the view frame.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct InstanceDepth {
    pub id: String,
    pub z: f64,
    pub d: f64,
    pub rule: DepthRule,
}

/// The object depth prior `D` of a clipart whose silhouette has the bounding box `bbox`
/// (see the module docs).
pub fn object_depth(bbox: Rect, view: View, opts: &RulesOptions) -> f64 {
    let k = match view {
        View::Top | View::Bottom => opts.depth_ratio_top,
        View::Left | View::Right => opts.depth_ratio_side,
        _ => opts.depth_ratio,
    };
    k * bbox.width().min(bbox.height()).max(0.0)
}

/// Every instance's slab, in the order of [`Structure::instances`].
pub fn layout(clipart: &Clipart, structure: &Structure, opts: &RulesOptions) -> Vec<InstanceDepth> {
    layout_in(
        clipart,
        structure,
        &Silhouette::new(clipart, structure),
        opts,
    )
}

/// [`layout`] with the clipart's silhouette already made.
fn layout_in(
    clipart: &Clipart,
    structure: &Structure,
    silhouette: &Silhouette,
    opts: &RulesOptions,
) -> Vec<InstanceDepth> {
    let depth = object_depth(silhouette.bbox(), structure.view, opts);
    let half = depth / 2.0;
    let tol = 0.01 * silhouette.area().sqrt();
    let n = structure.instances.len();
    let sil = silhouette.bbox();
    let top_view = matches!(structure.view, View::Top | View::Bottom);
    let shapes: Vec<Shape> = clipart
        .parts
        .iter()
        .zip(&structure.parts)
        .map(|(p, s)| Shape::of(&p.region, s.copies > 0, opts))
        .collect();
    let boards: Vec<bool> = shapes
        .iter()
        .map(|s| s.is_board(sil, depth, tol, top_view, opts))
        .collect();
    let rel = Relations::new(clipart, structure, &shapes, &boards, top_view, opts);

    // 2. Own thickness: boards seen edge-on span the object, plates are thin, details
    //    are reliefs (seen from above: things standing on what they are drawn on),
    //    everything else is inflated; all centred for now.
    let mut z = vec![0.0; n];
    let mut d = vec![0.0; n];
    let mut rule = vec![DepthRule::Shape; n];
    for (i, inst) in structure.instances.iter().enumerate() {
        let pi = inst.part;
        let own = shapes[pi].width.min(depth);
        d[i] = own;
        if let Some(w) = rod_width(&clipart.parts[pi]) {
            // A rod is round: as deep as it is wide, whatever it is drawn on or crosses.
            d[i] = w.min(depth);
            rule[i] = DepthRule::Rod;
        } else if structure.parts[pi].copies == 1 {
            if rel.board[pi] {
                d[i] = depth;
                // Seen from above, a board stands on what it is drawn on.
                rule[i] = if rel.container[pi].is_some() {
                    DepthRule::Detail
                } else {
                    DepthRule::Board
                };
            } else if rel.container[pi].is_some() {
                let k = if top_view {
                    opts.stand * own
                } else {
                    opts.relief * depth
                };
                d[i] = own.min(k);
                rule[i] = DepthRule::Detail;
            } else if rel.plate[pi] {
                d[i] = own.min(opts.plate * depth);
                rule[i] = DepthRule::Plate;
            } else if !shapes[pi].band
                && !shapes[pi].wire
                && shapes[pi].area >= opts.body * silhouette.area()
            {
                d[i] = depth;
                rule[i] = DepthRule::Body;
            }
        }
        d[i] = d[i].max(1e-6 * depth.max(1e-9));
        if rule[i] == DepthRule::Detail {
            // Placed by the paint-order pass, onto what it is drawn on.
            z[i] = -half;
        }
    }

    // 3. Copies, spread through the depth of the deepest part holding them (the parts
    //    they touch that may support them), or through the object when none does.
    let mut holds: Vec<(usize, usize)> = Vec::new();
    for (pi, p) in structure.parts.iter().enumerate() {
        let i = p.first_instance;
        if p.copies != 1 || shapes[pi].wire || rule[i] == DepthRule::Detail {
            continue;
        }
        let region = &clipart.parts[pi].region;
        for (qi, q) in structure.parts.iter().enumerate() {
            if q.copies >= 2
                && supports(
                    region,
                    &shapes[pi],
                    &clipart.parts[qi].region,
                    tol,
                    opts.band,
                )
            {
                holds.push((pi, qi));
            }
        }
    }
    for (qi, q) in structure.parts.iter().enumerate() {
        let k = q.copies;
        if k < 2 {
            continue;
        }
        let spread = holds
            .iter()
            .filter(|&&(_, q)| q == qi)
            .map(|&(p, _)| {
                // A plate holding copies is not thin: it will span them.
                let h = structure.parts[p].first_instance;
                if rule[h] == DepthRule::Plate {
                    shapes[p].width.min(depth)
                } else {
                    d[h]
                }
            })
            .fold(f64::NEG_INFINITY, f64::max);
        let spread = if spread > 0.0 {
            spread.min(depth)
        } else {
            depth
        };
        for (c, i) in q.instances().enumerate() {
            d[i] = d[i].min(spread / (2.0 * k as f64));
            let span = spread - d[i];
            z[i] = spread / 2.0 - d[i] / 2.0 - c as f64 * span / (k - 1) as f64;
            rule[i] = DepthRule::Copy;
        }
    }

    // 4. Support: single-copy parts holding copies span them all.
    for (pi, p) in structure.parts.iter().enumerate() {
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for &(_, qi) in holds.iter().filter(|&&(h, _)| h == pi) {
            for i in structure.parts[qi].instances() {
                lo = lo.min(z[i] - d[i] / 2.0);
                hi = hi.max(z[i] + d[i] / 2.0);
            }
        }
        if lo < hi {
            let i = p.first_instance;
            z[i] = 0.5 * (lo + hi);
            d[i] = hi - lo;
            rule[i] = DepthRule::Support;
        }
    }

    // 4b. In paint order: a plate sits at the back of the boards it holds or that cross
    //     it (seen from above: at their middle); a joined part spans the body it
    //     extends.
    for (pi, p) in structure.parts.iter().enumerate() {
        if p.copies != 1 {
            continue;
        }
        let i = p.first_instance;
        if rule[i] == DepthRule::Plate {
            let (lo, hi) = rel.crossers[pi]
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &q| {
                    (lo.min(z[q] - d[q] / 2.0), hi.max(z[q] + d[q] / 2.0))
                });
            if lo < hi {
                z[i] = if top_view {
                    0.5 * (lo + hi)
                } else {
                    lo + d[i] / 2.0
                };
            }
        } else if matches!(rule[i], DepthRule::Shape | DepthRule::Body) {
            if let Some(b) = rel.joined[pi] {
                if d[b] > d[i] {
                    z[i] = z[b];
                    d[i] = d[b];
                    rule[i] = DepthRule::Joined;
                }
            }
        }
    }

    // 5. Locks, then groups.
    for (i, inst) in structure.instances.iter().enumerate() {
        if let Some(t) = inst.thickness {
            d[i] = t;
            rule[i] = DepthRule::Locked;
        }
        if let Some(v) = inst.depth {
            z[i] = v;
            rule[i] = DepthRule::Locked;
        }
    }
    bind_same_thickness(structure, &mut d);
    for g in &structure.same_depth {
        if g.members.is_empty() {
            continue;
        }
        let anchor = g
            .members
            .iter()
            .find(|&&m| structure.instances[m].depth.is_some())
            .or_else(|| g.members.iter().find(|&&m| rule[m] == DepthRule::Copy))
            .or_else(|| g.members.iter().find(|&&m| rule[m].is_fixed()));
        let target = match anchor {
            Some(&a) => z[a],
            None => g.members.iter().map(|&m| z[m]).sum::<f64>() / g.members.len() as f64,
        };
        for &m in &g.members {
            z[m] = target;
            if anchor.is_some() && !rule[m].is_fixed() {
                rule[m] = DepthRule::Group;
            }
        }
    }
    // Fixed slabs that stick out of the object get thinner (never below a tenth of
    // their own thickness, and locks stay).
    for i in 0..n {
        if rule[i].is_fixed() && structure.instances[i].thickness.is_none() {
            let room = 2.0 * (half - z[i].abs());
            if room < d[i] {
                d[i] = room.max(0.1 * d[i]);
            }
        }
    }

    // 6. Paint order, in topological order of the order pairs: a detail rests on what
    //    it is drawn on; any other movable part's front face goes a gap in front of the
    //    front face of each part it covers.
    let gap = opts.gap * depth;
    for (front, back) in topological_pairs(structure) {
        if rule[front].is_fixed() {
            continue;
        }
        let on = rel.container[structure.instances[front].part]
            .is_some_and(|c| structure.parts[c].instances().contains(&back));
        let need = z[back] + d[back] / 2.0 + if on { d[front] } else { gap };
        let have = z[front] + d[front] / 2.0;
        if have < need {
            z[front] += need - have;
        }
    }
    // A detail no pair placed (its container is not in front of it) stays centred.
    for i in 0..n {
        if rule[i] == DepthRule::Detail && z[i] == -half {
            z[i] = 0.0;
        }
    }

    (0..n)
        .map(|i| InstanceDepth {
            id: structure.instances[i].id.clone(),
            z: z[i],
            d: d[i],
            rule: rule[i],
        })
        .collect()
}

/// What the rules guide reads off one region's 2D shape.
#[derive(Clone, Debug)]
struct Shape {
    /// `w`, twice the maximal inscribed radius.
    width: f64,
    bbox: Rect,
    area: f64,
    /// Long and straight (see [`is_band`]).
    band: bool,
    /// A band shaped like a plank: area at least [`RulesOptions::plank`] `· w²`.
    plank: bool,
    /// A thin loop: a region with holes whose width is under a quarter of its bounding
    /// box's short side (a wheel's rim, a bicycle frame, a picture frame).
    wire: bool,
}

impl Shape {
    fn of(region: &Region, geometry: bool, opts: &RulesOptions) -> Shape {
        let width = if geometry {
            2.0 * max_inscribed_radius(region)
        } else {
            0.0
        };
        let bbox = region.bbox();
        let area = region.area();
        let short = bbox.width().min(bbox.height());
        let band = is_band(area, width, bbox, opts.band);
        Shape {
            width,
            bbox,
            area,
            band,
            plank: band && area >= opts.plank * width * width,
            wire: !region.holes().is_empty() && width < 0.25 * short,
        }
    }

    fn horizontal(&self) -> bool {
        self.bbox.width() >= self.bbox.height()
    }

    /// Could be a board seen edge-on (see the module docs): a plank, thin against the
    /// object depth and long against the silhouette; in a front, back or side view also
    /// horizontal or standing on the ground. Whether it is one also depends on what it
    /// is drawn on ([`Relations`]).
    fn is_board(
        &self,
        sil: Rect,
        depth: f64,
        tol: f64,
        top_view: bool,
        opts: &RulesOptions,
    ) -> bool {
        if !self.plank || self.wire || self.width > opts.board_thickness * depth {
            return false;
        }
        let b = self.bbox;
        let long = if self.horizontal() {
            b.width() >= opts.board_length * sil.width()
        } else {
            b.height() >= opts.board_length * sil.height()
        };
        let grounded = b.y1 >= sil.y1 - tol;
        long && (top_view || self.horizontal() || grounded)
    }
}

/// How parts relate through the paint order (order pairs only, so the cost grows with
/// the overlaps, not with the square of the parts).
struct Relations {
    /// Per part: a board seen edge-on (seen from above: a panel standing on what it is
    /// drawn on).
    board: Vec<bool>,
    /// Per part: the front-most earlier, larger part that holds nearly all of it (it is
    /// drawn on that part), unless it is a board spanning that part.
    container: Vec<Option<usize>>,
    /// Per part: a plate, a broad part holding a board or crossed by a plank.
    plate: Vec<bool>,
    /// Per part: the instances of those boards and planks.
    crossers: Vec<Vec<usize>>,
    /// Per part: the largest earlier broad part or board (single copy, its instance) of
    /// comparable size that it overlaps and reaches out of (a roof on its walls).
    joined: Vec<Option<usize>>,
}

impl Relations {
    fn new(
        clipart: &Clipart,
        structure: &Structure,
        shapes: &[Shape],
        boards: &[bool],
        top_view: bool,
        opts: &RulesOptions,
    ) -> Relations {
        let m = structure.parts.len();
        let mut rel = Relations {
            board: vec![false; m],
            container: vec![None; m],
            plate: vec![false; m],
            crossers: vec![Vec::new(); m],
            joined: vec![None; m],
        };
        let single = |p: usize| structure.parts[p].copies == 1;
        let broad = |s: &Shape| !s.band && !s.wire;
        let mut seen = std::collections::HashSet::new();
        let mut joined_area = vec![0.0f64; m];
        let mut spans_container = vec![false; m];
        // The user's pairs first, then every overlapping pair the user did not order.
        let candidates = structure
            .order
            .iter()
            .filter(|p| matches!(p.source, OrderSource::Explicit { .. }))
            .map(|p| {
                let part = |i: usize| structure.instances[i].part;
                (part(p.front), part(p.back), None)
            })
            .chain(
                structure
                    .default_overlaps()
                    .map(|o| (o.front, o.back, Some(o.area))),
            );
        for (fi, bi, area) in candidates {
            // Only later parts are drawn on earlier ones.
            if fi <= bi || !seen.insert((fi, bi)) || !single(fi) || !single(bi) {
                continue;
            }
            let (f, b) = (&shapes[fi], &shapes[bi]);
            if f.area <= 0.0 || b.area <= 0.0 {
                continue;
            }
            let (rf, rb) = (&clipart.parts[fi].region, &clipart.parts[bi].region);
            let shared = area.unwrap_or_else(|| overlap_area(rf, rb));
            let inside = shared / f.area;
            if inside >= opts.contained && !b.wire && b.area > f.area {
                if rel.container[fi].is_none_or(|c| bi > c) {
                    rel.container[fi] = Some(bi);
                    spans_container[fi] = across(f, b) >= opts.contained;
                }
            } else if f.plank
                && broad(b)
                && shared / b.area < opts.contained
                && across(f, b) >= 0.75
            {
                rel.plate[bi] = true;
                rel.crossers[bi].push(structure.parts[fi].first_instance);
            } else if !f.plank
                && !f.wire
                && (broad(b) || boards[bi])
                && inside < opts.contained
                && f.area >= opts.join * b.area
                && b.area > joined_area[fi]
            {
                joined_area[fi] = b.area;
                rel.joined[fi] = Some(structure.parts[bi].first_instance);
            }
        }
        for p in 0..m {
            rel.board[p] = single(p)
                && boards[p]
                && match rel.container[p] {
                    // Seen from above, a board drawn on a part stands on it.
                    Some(_) if top_view => true,
                    // A board spanning the part it is drawn on (a shelf in front of the
                    // back panel) is a board, and that part a plate.
                    Some(c) => spans_container[p] && broad(&shapes[c]),
                    None => !top_view,
                };
            if let Some(c) = rel.container[p] {
                if rel.board[p] && !top_view {
                    rel.container[p] = None;
                    rel.plate[c] = true;
                    rel.crossers[c].push(structure.parts[p].first_instance);
                }
            }
        }
        rel
    }
}

/// How much of `b`'s extent along `f`'s long axis `f` covers (0 to 1).
fn across(f: &Shape, b: &Shape) -> f64 {
    let (bar, b) = (f.bbox, b.bbox);
    let (lo, hi, blo, bhi) = if f.horizontal() {
        (bar.x0, bar.x1, b.x0, b.x1)
    } else {
        (bar.y0, bar.y1, b.y0, b.y1)
    };
    if bhi <= blo {
        return 0.0;
    }
    ((hi.min(bhi) - lo.max(blo)) / (bhi - blo)).max(0.0)
}

/// The order pairs `(front, back)` sorted so that a pair comes after every pair that
/// moves its back instance (Kahn's algorithm on the back → front edges).
/// Every `same_thickness` group takes a locked member's thickness, else its thinnest
/// member's (a copy's limit binds the group): `d` per instance. The learned guide binds
/// its slabs by the same rule.
pub(crate) fn bind_same_thickness(structure: &Structure, d: &mut [f64]) {
    for g in &structure.same_thickness {
        if let Some(t) = g
            .members
            .iter()
            .find_map(|&m| structure.instances[m].thickness)
            .or_else(|| g.members.iter().map(|&m| d[m]).reduce(f64::min))
        {
            for &m in &g.members {
                d[m] = t;
            }
        }
    }
}

fn topological_pairs(structure: &Structure) -> Vec<(usize, usize)> {
    let n = structure.instances.len();
    let mut indegree = vec![0usize; n];
    let mut out: Vec<Vec<usize>> = vec![Vec::new(); n];
    // The implied pairs too: a detail rests on the part it is drawn on even where a part
    // between them in paint order implies the order.
    let all: Vec<(usize, usize)> = structure
        .order_with_implied()
        .iter()
        .map(|p| (p.front, p.back))
        .collect();
    for &(front, back) in &all {
        out[back].push(front);
        indegree[front] += 1;
    }
    let mut queue: Vec<usize> = (0..n).filter(|&i| indegree[i] == 0).collect();
    let mut order = Vec::with_capacity(n);
    let mut head = 0;
    while head < queue.len() {
        let b = queue[head];
        head += 1;
        order.push(b);
        for &f in &out[b] {
            indegree[f] -= 1;
            if indegree[f] == 0 {
                queue.push(f);
            }
        }
    }
    let rank: HashMap<usize, usize> = order.iter().enumerate().map(|(r, &i)| (i, r)).collect();
    let mut pairs = all;
    pairs.sort_by_key(|&(f, b)| {
        (
            rank.get(&f).copied().unwrap_or(n),
            rank.get(&b).copied().unwrap_or(n),
        )
    });
    pairs
}

/// Whether a region of `area`, width `w` (twice its inscribed radius) and bounding box
/// `b` is a band: long (`area ≥ band · w²`) and straight-ish (its length `area / w` is
/// at most 1.5 times its bounding box's diagonal, which rules out rings and loops).
fn is_band(area: f64, w: f64, b: Rect, band: f64) -> bool {
    w > 0.0 && area >= band * w * w && area / w <= 1.5 * b.width().hypot(b.height())
}

/// Whether `other` touches or overlaps `region` (within `tol`), along `region`'s side when
/// `region` is elongated (area at least `band / 2` times its squared width): then
/// `other`'s extent along `region`'s long axis must lie within `region`'s.
fn supports(region: &Region, shape: &Shape, other: &Region, tol: f64, band: f64) -> bool {
    let (a, b) = (shape.bbox, other.bbox());
    if a.x0 > b.x1 + tol || b.x0 > a.x1 + tol || a.y0 > b.y1 + tol || b.y0 > a.y1 + tol {
        return false;
    }
    let elongated = is_band(shape.area, shape.width, a, 0.5 * band);
    let along_x = a.width() >= a.height();
    let within = !elongated
        || if along_x {
            b.x0 >= a.x0 - tol && b.x1 <= a.x1 + tol
        } else {
            b.y0 >= a.y0 - tol && b.y1 <= a.y1 + tol
        };
    within && region_distance(region, other) <= tol
}

/// Distance between two regions (0 when they overlap).
fn region_distance(a: &Region, b: &Region) -> f64 {
    let pts =
        |r: &Region| -> Vec<Point> { r.rings().flat_map(|g| g.points().iter().copied()).collect() };
    let (pa, pb) = (pts(a), pts(b));
    if pa.iter().any(|&p| b.contains(p)) || pb.iter().any(|&p| a.contains(p)) {
        return 0.0;
    }
    let da = pa
        .iter()
        .map(|&p| b.distance_to_outline(p))
        .fold(f64::INFINITY, f64::min);
    let db = pb
        .iter()
        .map(|&p| a.distance_to_outline(p))
        .fold(f64::INFINITY, f64::min);
    da.min(db)
}

/// The radius of the largest disc inside a region: a raster distance transform (at least
/// 16 cells across the short side of the bounding box, at most 128 along the long side),
/// refined by a pattern search on the exact distance to the outline.
pub fn max_inscribed_radius(region: &Region) -> f64 {
    let b = region.bbox();
    let (w, h) = (b.width(), b.height());
    if !(w > 0.0 && h > 0.0) {
        return 0.0;
    }
    let cell = (w.max(h) / 128.0).max(w.min(h) / 16.0).min(w.max(h) / 16.0);
    let nx = ((w / cell).ceil() as usize).max(1) + 2;
    let ny = ((h / cell).ceil() as usize).max(1) + 2;
    let origin = Point::new(b.x0 - cell, b.y0 - cell);
    let centre = |i: usize, j: usize| {
        Point::new(
            origin.x + (i as f64 + 0.5) * cell,
            origin.y + (j as f64 + 0.5) * cell,
        )
    };
    // Squared distance (in cells) to the nearest outside cell.
    const INF: f64 = 1e20;
    let mut f = vec![0.0; nx * ny];
    for j in 0..ny {
        let yc = centre(0, j).y;
        let mut xs: Vec<f64> = Vec::new();
        for ring in region.rings() {
            for (p, q) in ring.edges() {
                if (p.y > yc) != (q.y > yc) {
                    xs.push(p.x + (yc - p.y) / (q.y - p.y) * (q.x - p.x));
                }
            }
        }
        xs.sort_by(f64::total_cmp);
        for i in 0..nx {
            let xc = centre(i, 0).x;
            if xs.partition_point(|&x| x < xc) % 2 == 1 {
                f[j * nx + i] = INF;
            }
        }
    }
    // Exact squared EDT (Felzenszwalb–Huttenlocher), columns then rows. The columns are
    // still inside/outside only, so their pass is the squared distance to the nearest
    // outside cell of the column, two scans (the grid's border is outside, so there is
    // one); the rows then need the lower envelope of parabolas.
    let mut near = vec![0usize; ny];
    for i in 0..nx {
        let mut last = None;
        for (j, n) in near.iter_mut().enumerate() {
            if f[j * nx + i] == 0.0 {
                last = Some(j);
            }
            *n = last.map_or(usize::MAX, |l| j - l);
        }
        let mut last = None;
        for j in (0..ny).rev() {
            if f[j * nx + i] == 0.0 {
                last = Some(j);
            }
            let d = near[j].min(last.map_or(usize::MAX, |l| l - j));
            if d != usize::MAX {
                f[j * nx + i] = (d * d) as f64;
            }
        }
    }
    let (mut out, mut scratch) = (Vec::new(), Edt::default());
    for j in 0..ny {
        edt_1d_into(&f[j * nx..(j + 1) * nx], &mut out, &mut scratch);
        f[j * nx..(j + 1) * nx].copy_from_slice(&out);
    }
    let (best, _) = f.iter().enumerate().fold(
        (0, -1.0),
        |acc, (k, &v)| if v > acc.1 { (k, v) } else { acc },
    );
    let (bi, bj) = (best % nx, best / nx);
    // Pattern search on the exact distance from the best cell's centre.
    let score = |p: Point| {
        if region.contains(p) {
            region.distance_to_outline(p)
        } else {
            0.0
        }
    };
    let mut p = centre(bi, bj);
    let mut r = score(p);
    let mut step = cell / 2.0;
    while step > cell / 64.0 {
        let mut moved = false;
        for (dx, dy) in [
            (1.0, 0.0),
            (-1.0, 0.0),
            (0.0, 1.0),
            (0.0, -1.0),
            (1.0, 1.0),
            (-1.0, -1.0),
            (1.0, -1.0),
            (-1.0, 1.0),
        ] {
            let q = Point::new(p.x + dx * step, p.y + dy * step);
            let s = score(q);
            if s > r {
                (p, r, moved) = (q, s, true);
            }
        }
        if !moved {
            step /= 2.0;
        }
    }
    r
}

/// 1D squared distance transform of a sampled function (Felzenszwalb and Huttenlocher
/// 2012).
#[cfg(test)]
fn edt_1d(f: &[f64]) -> Vec<f64> {
    let mut d = Vec::new();
    edt_1d_into(f, &mut d, &mut Edt::default());
    d
}

/// The scratch of [`edt_1d_into`], kept between rows.
#[derive(Default)]
struct Edt {
    v: Vec<usize>,
    zb: Vec<f64>,
}

/// The 1D squared distance transform of `f` into `d`.
fn edt_1d_into(f: &[f64], d: &mut Vec<f64>, scratch: &mut Edt) {
    let n = f.len();
    d.clear();
    d.resize(n, 0.0);
    let (v, zb) = (&mut scratch.v, &mut scratch.zb);
    v.clear();
    v.resize(n, 0);
    zb.clear();
    zb.resize(n + 1, 0.0);
    let mut k = 0;
    zb[0] = f64::NEG_INFINITY;
    zb[1] = f64::INFINITY;
    for q in 1..n {
        loop {
            let p = v[k];
            let s =
                ((f[q] + (q * q) as f64) - (f[p] + (p * p) as f64)) / (2.0 * (q as f64 - p as f64));
            if s <= zb[k] && k > 0 {
                k -= 1;
                continue;
            }
            if s <= zb[k] {
                // k == 0: replace the only parabola.
                v[0] = q;
                zb[0] = f64::NEG_INFINITY;
                zb[1] = f64::INFINITY;
                break;
            }
            k += 1;
            v[k] = q;
            zb[k] = s;
            zb[k + 1] = f64::INFINITY;
            break;
        }
    }
    k = 0;
    for (q, dq) in d.iter_mut().enumerate() {
        while zb[k + 1] < q as f64 {
            k += 1;
        }
        let p = v[k];
        *dq = (q as f64 - p as f64).powi(2) + f[p];
    }
}

/// The rules guide's samples: every instance's slab surface (front cap, back cap and
/// walls) at one density, `opts.samples` in all.
pub fn samples(
    clipart: &Clipart,
    structure: &Structure,
    opts: &RulesOptions,
    seed: u64,
) -> Result<Vec<GuideSample>, Error> {
    samples_in(
        clipart,
        structure,
        &Silhouette::new(clipart, structure),
        opts,
        seed,
    )
}

/// [`samples`] with the clipart's silhouette already made (the guide masks by it too).
pub(crate) fn samples_in(
    clipart: &Clipart,
    structure: &Structure,
    silhouette: &Silhouette,
    opts: &RulesOptions,
    seed: u64,
) -> Result<Vec<GuideSample>, Error> {
    if opts.samples == 0 {
        return Err(Error::InvalidOption {
            name: "samples",
            reason: "the rules guide needs at least one sample".into(),
        });
    }
    if !(opts.depth_ratio > 0.0
        && opts.depth_ratio_side > 0.0
        && opts.depth_ratio_top > 0.0
        && opts.gap >= 0.0)
    {
        return Err(Error::InvalidOption {
            name: "depth_ratio",
            reason: "depth ratios must be > 0 and the gap ≥ 0".into(),
        });
    }
    let slabs: Vec<(f64, f64)> = layout_in(clipart, structure, silhouette, opts)
        .iter()
        .map(|s| (s.z, s.d))
        .collect();
    let geometry: Vec<bool> = structure
        .instances
        .iter()
        .map(|i| structure.parts[i.part].role == Role::Geometry)
        .collect();
    let mut rng = Rng::new(seed);
    Ok(slab_surface_samples(
        clipart,
        structure,
        &slabs,
        &geometry,
        opts.samples,
        &mut rng,
    ))
}

/// About `total` samples on the surfaces of the instances' slabs `(z, d)` (in the order
/// of [`Structure::instances`]), spread by surface area, at least
/// [`MIN_INSTANCE_SAMPLES`] per instance; instances with `geometry[i] == false` get
/// none. Shared by the rules and the learned guides.
pub(crate) fn slab_surface_samples(
    clipart: &Clipart,
    structure: &Structure,
    slabs: &[(f64, f64)],
    geometry: &[bool],
    total: usize,
    rng: &mut Rng,
) -> Vec<GuideSample> {
    let area: Vec<f64> = structure
        .instances
        .iter()
        .zip(slabs)
        .map(|(inst, &(_, d))| {
            let r = &clipart.parts[inst.part].region;
            2.0 * r.area() + r.perimeter() * d
        })
        .collect();
    let sum: f64 = area.iter().sum();
    let mut out = Vec::with_capacity(total);
    for (((inst, &(z, d)), a), &g) in structure
        .instances
        .iter()
        .zip(slabs)
        .zip(&area)
        .zip(geometry)
    {
        if !g || sum <= 0.0 {
            continue;
        }
        let count = ((total as f64) * a / sum).round() as usize;
        let region = &clipart.parts[inst.part].region;
        slab_samples(region, z, d, count.max(MIN_INSTANCE_SAMPLES), rng, &mut out);
    }
    out
}

/// The fewest samples an instance gets, however small: enough for its front, back and
/// walls to each be seen by the solver.
const MIN_INSTANCE_SAMPLES: usize = 16;

/// About `count` samples on the surface of `region × [z − d/2, z + d/2]`.
fn slab_samples(
    region: &Region,
    z: f64,
    d: f64,
    count: usize,
    rng: &mut Rng,
    out: &mut Vec<GuideSample>,
) {
    let cap_area = region.area();
    let wall_area = region.perimeter() * d;
    let total = 2.0 * cap_area + wall_area;
    if total <= 0.0 {
        return;
    }
    let caps = ((count as f64) * 2.0 * cap_area / total).round() as usize;
    let walls = count.saturating_sub(caps);
    let b: Rect = region.bbox();
    let mut placed = 0;
    let mut tries = 0;
    while placed < caps && tries < 200 * caps.max(1) {
        tries += 1;
        let p = Point::new(
            b.x0 + rng.unit() * b.width(),
            b.y0 + rng.unit() * b.height(),
        );
        if !region.contains(p) {
            continue;
        }
        let front = placed % 2 == 0;
        let w = if front { z + d / 2.0 } else { z - d / 2.0 };
        out.push(GuideSample {
            p: Frame::svg_to_view(p, w),
            n: Some(V3::new(0.0, 0.0, if front { 1.0 } else { -1.0 })),
        });
        placed += 1;
    }
    // Walls: uniform in arc length along every ring, uniform in depth.
    let edges: Vec<(P3, P3)> = region
        .rings()
        .flat_map(|r| r.edges())
        .map(|(a, b)| (Frame::svg_to_view(a, 0.0), Frame::svg_to_view(b, 0.0)))
        .collect();
    let mut cumulative = Vec::with_capacity(edges.len());
    let mut length = 0.0;
    for (a, b) in &edges {
        length += (b - a).norm();
        cumulative.push(length);
    }
    if length <= 0.0 {
        return;
    }
    for _ in 0..walls {
        let x = rng.unit() * length;
        let k = cumulative.partition_point(|&c| c <= x).min(edges.len() - 1);
        let (a, b) = edges[k];
        let e = b - a;
        let len = e.norm();
        if len == 0.0 {
            continue;
        }
        let t = rng.unit();
        let mut p = a + e * t;
        p.z = z - d / 2.0 + rng.unit() * d;
        // Outer rings run counter-clockwise in (u, v), holes clockwise: (e_v, −e_u) is
        // outward from the solid for both.
        let n = V3::new(e.y, -e.x, 0.0) / len;
        out.push(GuideSample { p, n: Some(n) });
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use clipflip_geom::Ring;

    #[test]
    fn inscribed_radius_of_simple_shapes() {
        let rect = Region::rect(Rect::new(0.0, 0.0, 40.0, 6.0));
        assert!((max_inscribed_radius(&rect) - 3.0).abs() < 0.05);
        let pts: Vec<Point> = (0..64)
            .map(|k| {
                let a = std::f64::consts::TAU * k as f64 / 64.0;
                Point::new(10.0 + 5.0 * a.cos(), 10.0 + 5.0 * a.sin())
            })
            .collect();
        let disc = Region::new(Ring::new(pts).unwrap(), vec![]);
        assert!((max_inscribed_radius(&disc) - 5.0).abs() < 0.1);
    }

    #[test]
    fn edt_matches_brute_force() {
        let f = [1e20, 0.0, 1e20, 1e20, 1e20, 0.0, 1e20];
        let d = edt_1d(&f);
        assert_eq!(d, vec![1.0, 0.0, 1.0, 4.0, 1.0, 0.0, 1.0]);
    }
}
