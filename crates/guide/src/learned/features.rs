//! What the learned model sees of a clipart: a row of numbers per part and one per
//! object, from the regions and their relations alone (no ids, no element names).
//!
//! Lengths are divided by the silhouette's size `S` (the longer side of the bounding box
//! of every part) and areas by `S²` or by the silhouette's area, so a feature means the
//! same on a 36-unit Twemoji and a 512-unit drawing. Relations are measured with *probe
//! points*: up to 64 points inside each part on a grid over its own bounding box (fine
//! enough for a glint or a stripe) and 32 along its outline, tested against the other
//! parts through a grid index ([`PartIndex`]), so the cost grows with parts × probes,
//! not with the parts' pairs' overlaps. A feature that does not exist for a part (the
//! host of a part drawn on nothing) is NaN, which the trees treat as missing.
//!
//! Cost: one [`PartIndex`], one inscribed radius per part (a distance transform of at
//! most 128 × 16 cells) and 96 point queries per part; the clipart's silhouette is a
//! 64 × 64 grid of cell centres.

use clipflip_clipart::Clipart;
use clipflip_geom::{Point, Rect, Region, Rgba, View};

use super::prior::{Prior, PRIOR_OBJECT_FEATURES, PRIOR_PART_FEATURES};
use crate::rules::max_inscribed_radius;
use crate::silhouette::PartIndex;

/// Interior probes per part, at most: a grid of `PROBE_GRID²` over its bounding box.
const PROBE_GRID: usize = 8;
/// Outline probes per part.
const OUTLINE_PROBES: usize = 32;
/// Cells on a side of the silhouette grid.
const SIL_GRID: usize = 64;
/// A part is *inside* another when this share of its interior probes is.
pub const INSIDE: f64 = 0.9;

/// Names of the per-part features, in row order.
pub const PART_FEATURES: &[&str] = &[
    "area_s2",
    "area_sil",
    "area_rank",
    "area_largest",
    "bbox_w",
    "bbox_h",
    "aspect_log",
    "cx",
    "cy",
    "gap_bottom",
    "gap_top",
    "gap_side",
    "inscribed",
    "elongation",
    "width_ratio",
    "fill_ratio",
    "convexity",
    "holes",
    "hole_share",
    "axis_ratio",
    "axis_angle",
    "compactness",
    "vertices_log",
    "paint",
    "paint_rev",
    "luminance",
    "saturation",
    "hue_sin",
    "hue_cos",
    "alpha",
    "white",
    "black",
    "same_colour",
    "twin",
    "similar",
    "covered_later",
    "inside_earlier",
    "host_share",
    "host_area",
    "host_area_ratio",
    "host_elongation",
    "host_inscribed",
    "host_paint_gap",
    "in_host_x",
    "in_host_y",
    "host_edge_gap",
    "host_outline_share",
    "host_d_lum",
    "host_d_sat",
    "host_d_hue",
    "host_tone",
    "host_tone_var",
    "nesting",
    "children",
    "children_area",
    "overlaps_earlier",
    "overlaps_later",
    "outline_free",
    "in_later",
];

/// Names of the per-object features, in row order.
pub const OBJECT_FEATURES: &[&str] = &[
    "parts_log",
    "colours_log",
    "sil_aspect_log",
    "sil_fill",
    "sym_lr",
    "sym_tb",
    "largest_share",
    "drawn_on_share",
    "twin_share",
    "bottom_cover",
    "bottom_runs",
    "top_cover",
    "mean_luminance",
    "dark_share",
    "max_elongation",
    "sil_holes",
    "round_low",
    "round_dark",
    "bands",
    "small_share",
    "sil_profile_top",
    "sil_profile_mid",
    "sil_profile_low",
    "sil_width_top",
    "sil_width_mid",
    "sil_width_low",
    // The three largest parts, by area (NaN where there are fewer).
    "p1_area",
    "p1_w",
    "p1_h",
    "p1_cx",
    "p1_cy",
    "p1_elongation",
    "p1_fill",
    "p1_convexity",
    "p1_children",
    "p1_luminance",
    "p2_area",
    "p2_w",
    "p2_h",
    "p2_cx",
    "p2_cy",
    "p2_elongation",
    "p2_fill",
    "p2_convexity",
    "p2_children",
    "p2_luminance",
    "p3_area",
    "p3_w",
    "p3_h",
    "p3_cx",
    "p3_cy",
    "p3_elongation",
    "p3_fill",
    "p3_convexity",
    "p3_children",
    "p3_luminance",
];

/// Names of the view features: the input view's class, one-hot.
pub const VIEW_FEATURES: &[&str] = &["view_front", "view_side", "view_top"];

/// The three view classes the model tells apart (front and back look alike in
/// clipart; so do left and right).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ViewClass {
    Front,
    Side,
    Top,
}

impl ViewClass {
    pub const ALL: [ViewClass; 3] = [ViewClass::Front, ViewClass::Side, ViewClass::Top];

    pub fn of(view: View) -> ViewClass {
        match view {
            View::Front | View::Back => ViewClass::Front,
            View::Left | View::Right => ViewClass::Side,
            View::Top | View::Bottom => ViewClass::Top,
        }
    }

    /// The view the class stands for when a view must be chosen.
    pub fn view(self) -> View {
        match self {
            ViewClass::Front => View::Front,
            ViewClass::Side => View::Right,
            ViewClass::Top => View::Top,
        }
    }

    pub fn index(self) -> usize {
        match self {
            ViewClass::Front => 0,
            ViewClass::Side => 1,
            ViewClass::Top => 2,
        }
    }

    fn one_hot(self) -> [f64; 3] {
        let mut v = [0.0; 3];
        v[self.index()] = 1.0;
        v
    }
}

/// The features of one clipart.
#[derive(Clone, Debug, PartialEq)]
pub struct Features {
    /// `S`: the longer side of the parts' bounding box, user units.
    pub scale: f64,
    /// One row of [`PART_FEATURES`] per clipart part.
    pub parts: Vec<Vec<f64>>,
    /// [`OBJECT_FEATURES`].
    pub object: Vec<f64>,
    /// Per part, its host: the earlier part holding the largest share of it, and that
    /// share of its interior probes.
    pub hosts: Vec<Option<(usize, f64)>>,
    /// Per part, its group of look-alikes (same colour, about the same area and box:
    /// the wheels of a car, the windows of a wall), named by the group's first part.
    pub alike: Vec<usize>,
}

impl Features {
    /// The row the per-part heads take: part, object, view and prior features (the
    /// prior made for the view class the row assumes).
    pub fn part_row(&self, i: usize, prior: &Prior) -> Vec<f64> {
        let mut r = Vec::with_capacity(part_row_names().len());
        r.extend_from_slice(&self.parts[i]);
        r.extend_from_slice(&self.object);
        r.extend_from_slice(&prior.view.one_hot());
        r.extend_from_slice(&prior.parts[i]);
        r.extend_from_slice(&prior.object);
        r
    }

    /// The row the object-depth head takes: object, view and prior object features.
    pub fn object_row(&self, prior: &Prior) -> Vec<f64> {
        let mut r = self.object.clone();
        r.extend_from_slice(&prior.view.one_hot());
        r.extend_from_slice(&prior.object);
        r
    }

    /// The row the view head takes: the object features alone.
    pub fn view_row(&self) -> Vec<f64> {
        self.object.clone()
    }
}

/// Names of the columns of [`Features::part_row`].
pub fn part_row_names() -> Vec<&'static str> {
    PART_FEATURES
        .iter()
        .chain(OBJECT_FEATURES)
        .chain(VIEW_FEATURES)
        .chain(PRIOR_PART_FEATURES)
        .chain(PRIOR_OBJECT_FEATURES)
        .copied()
        .collect()
}

/// Names of the columns of [`Features::object_row`].
pub fn object_row_names() -> Vec<&'static str> {
    OBJECT_FEATURES
        .iter()
        .chain(VIEW_FEATURES)
        .chain(PRIOR_OBJECT_FEATURES)
        .copied()
        .collect()
}

/// Per-part measures used by several features.
struct Measures {
    area: f64,
    bbox: Rect,
    inscribed: f64,
    lum: f64,
    sat: f64,
    hue: f64,
    color: Rgba,
    probes: Vec<Point>,
    outline: Vec<Point>,
}

/// The features of every part of `clipart` and of the clipart as a whole.
pub fn features(clipart: &Clipart) -> Features {
    let n = clipart.parts.len();
    let regions: Vec<Region> = clipart.parts.iter().map(|p| p.region.clone()).collect();
    let bbox = regions
        .iter()
        .map(|r| r.bbox())
        .reduce(|a, b| a.union(b))
        .unwrap_or(Rect::ZERO);
    let s = bbox.width().max(bbox.height()).max(1e-9);
    let index = PartIndex::new(regions);
    let m: Vec<Measures> = clipart
        .parts
        .iter()
        .map(|p| {
            let color = p.fill.map(|f| f.color).unwrap_or(Rgba::BLACK);
            let (lum, sat, hue) = hsl(color);
            Measures {
                area: p.region.area(),
                bbox: p.region.bbox(),
                inscribed: max_inscribed_radius(&p.region),
                lum,
                sat,
                hue,
                color,
                probes: interior_probes(&p.region),
                outline: outline_probes(&p.region),
            }
        })
        .collect();

    // Silhouette grid: which cells' centres any part covers.
    let (gw, gh, cell) = {
        let cell = s / SIL_GRID as f64;
        (
            ((bbox.width() / cell).ceil() as usize).clamp(1, SIL_GRID),
            ((bbox.height() / cell).ceil() as usize).clamp(1, SIL_GRID),
            cell,
        )
    };
    let mut grid = vec![false; gw * gh];
    for j in 0..gh {
        for i in 0..gw {
            let p = Point::new(
                bbox.x0 + (i as f64 + 0.5) * cell,
                bbox.y0 + (j as f64 + 0.5) * cell,
            );
            grid[j * gw + i] = index.contains(p);
        }
    }
    let covered = grid.iter().filter(|&&c| c).count().max(1) as f64;
    let sil_area = covered * cell * cell;

    // Relations through the probes: for each part, the share of its interior probes
    // inside each other part (sparse), inside any later part and inside any earlier one.
    let mut share: Vec<Vec<(usize, f64)>> = vec![Vec::new(); n];
    let mut covered_later = vec![0.0; n];
    let mut inside_earlier = vec![0.0; n];
    let mut counts = vec![0usize; n];
    let mut touched: Vec<usize> = Vec::new();
    for (i, mi) in m.iter().enumerate() {
        let (mut later, mut earlier) = (0usize, 0usize);
        for &q in &mi.probes {
            let (mut l, mut e) = (false, false);
            for j in index.containing(q) {
                if j == i {
                    continue;
                }
                if counts[j] == 0 {
                    touched.push(j);
                }
                counts[j] += 1;
                l |= j > i;
                e |= j < i;
            }
            later += usize::from(l);
            earlier += usize::from(e);
        }
        let total = mi.probes.len().max(1) as f64;
        touched.sort_unstable();
        for &j in &touched {
            share[i].push((j, counts[j] as f64 / total));
            counts[j] = 0;
        }
        touched.clear();
        covered_later[i] = later as f64 / total;
        inside_earlier[i] = earlier as f64 / total;
    }
    // Pairs that overlap either way (a probe of one inside the other).
    let mut overlaps_later = vec![0usize; n];
    {
        let mut pairs: Vec<(usize, usize)> = Vec::new();
        for (i, sh) in share.iter().enumerate() {
            for &(j, _) in sh {
                pairs.push((i.min(j), i.max(j)));
            }
        }
        pairs.sort_unstable();
        pairs.dedup();
        for (a, _) in pairs {
            overlaps_later[a] += 1;
        }
    }
    // Host: the earlier part holding most of this part (the latest on ties).
    let host: Vec<Option<(usize, f64)>> = (0..n)
        .map(|i| {
            share[i]
                .iter()
                .filter(|(j, _)| *j < i)
                .fold(None, |best: Option<(usize, f64)>, &(j, f)| match best {
                    Some((_, bf)) if bf > f => best,
                    _ => Some((j, f)),
                })
                .filter(|(_, f)| *f > 0.0)
        })
        .collect();
    let mut nesting = vec![0usize; n];
    for i in 0..n {
        if let Some((h, f)) = host[i] {
            if f >= INSIDE {
                nesting[i] = nesting[h] + 1;
            }
        }
    }
    let mut children = vec![0usize; n];
    let mut children_area = vec![0.0; n];
    for i in 0..n {
        if let Some((h, f)) = host[i] {
            if f >= INSIDE {
                children[h] += 1;
                children_area[h] += m[i].area;
            }
        }
    }
    // Twins and look-alikes: same colour, similar area and box size.
    let similar = |a: &Measures, b: &Measures| {
        a.color == b.color
            && (a.area - b.area).abs() <= 0.12 * a.area.max(b.area)
            && (a.bbox.width() - b.bbox.width()).abs() <= 0.08 * s
            && (a.bbox.height() - b.bbox.height()).abs() <= 0.08 * s
    };
    let mid = 0.5 * (bbox.x0 + bbox.x1);
    let twin: Vec<bool> = (0..n)
        .map(|i| {
            (0..n).any(|j| {
                j != i && similar(&m[i], &m[j]) && {
                    let ci = 0.5 * (m[i].bbox.x0 + m[i].bbox.x1);
                    let cj = 0.5 * (m[j].bbox.x0 + m[j].bbox.x1);
                    ((ci - mid) + (cj - mid)).abs() <= 0.04 * s
                        && (m[i].bbox.y0 - m[j].bbox.y0).abs() <= 0.04 * s
                        && (ci - mid).abs() > 0.02 * s
                }
            })
        })
        .collect();
    let n_similar: Vec<usize> = (0..n)
        .map(|i| (0..n).filter(|&j| j != i && similar(&m[i], &m[j])).count())
        .collect();
    // Look-alikes form groups (union of similar pairs), each named by its first part.
    let mut group: Vec<usize> = (0..n).collect();
    fn root(g: &mut [usize], mut i: usize) -> usize {
        while g[i] != i {
            g[i] = g[g[i]];
            i = g[i];
        }
        i
    }
    for i in 0..n {
        for j in i + 1..n {
            if similar(&m[i], &m[j]) {
                let (a, b) = (root(&mut group, i), root(&mut group, j));
                group[a.max(b)] = a.min(b);
            }
        }
    }
    let alike: Vec<usize> = (0..n).map(|i| root(&mut group, i)).collect();
    let mut by_area: Vec<usize> = (0..n).collect();
    by_area.sort_by(|&a, &b| m[b].area.total_cmp(&m[a].area));
    // A part's rank is how many parts are clearly larger (by more than 1 %): the two
    // halves of a mirror pair tie, whatever rounding the flattening gives either.
    let mut area_rank = vec![0usize; n];
    for (i, rank) in area_rank.iter_mut().enumerate() {
        let a = m[i].area;
        *rank = by_area.partition_point(|&j| m[j].area > a * 1.01);
    }
    let largest = by_area.first().map_or(1.0, |&i| m[i].area).max(1e-12);

    let mut parts = Vec::with_capacity(n);
    for (i, p) in clipart.parts.iter().enumerate() {
        let mi = &m[i];
        let b = mi.bbox;
        let (w, h) = (b.width(), b.height());
        let r = &p.region;
        let hull = hull_area(r);
        let holes = r.holes().len() as f64;
        let hole_area: f64 = r.holes().iter().map(|h| h.signed_area().abs()).sum();
        let (axis_ratio, axis_angle) = moments(r);
        let perim = r.perimeter();
        let verts: usize = r.rings().map(|x| x.len()).sum();
        let paint = if n > 1 {
            i as f64 / (n - 1) as f64
        } else {
            0.0
        };
        let same_colour = m
            .iter()
            .enumerate()
            .filter(|(j, o)| *j != i && o.color == mi.color)
            .count();
        let mut row = vec![
            mi.area / (s * s),
            mi.area / sil_area,
            area_rank[i] as f64 / n.max(1) as f64,
            mi.area / largest,
            w / s,
            h / s,
            ratio_log(w, h),
            (0.5 * (b.x0 + b.x1) - bbox.x0) / s,
            (0.5 * (b.y0 + b.y1) - bbox.y0) / s,
            (bbox.y1 - b.y1) / s,
            (b.y0 - bbox.y0) / s,
            (b.x0 - bbox.x0).min(bbox.x1 - b.x1) / s,
            mi.inscribed / s,
            mi.area / (2.0 * mi.inscribed).max(1e-9).powi(2),
            (2.0 * mi.inscribed) / w.min(h).max(1e-9),
            mi.area / (w * h).max(1e-12),
            mi.area / hull.max(1e-12),
            holes,
            hole_area / (mi.area + hole_area).max(1e-12),
            axis_ratio,
            axis_angle,
            perim * perim / (4.0 * std::f64::consts::PI * mi.area.max(1e-12)),
            (verts as f64).ln(),
            paint,
            (n - 1 - i) as f64,
            mi.lum,
            mi.sat,
            mi.hue.to_radians().sin() * mi.sat,
            mi.hue.to_radians().cos() * mi.sat,
            mi.color.opacity(),
            f64::from(u8::from(mi.lum > 0.92 && mi.sat < 0.15)),
            f64::from(u8::from(mi.lum < 0.18)),
            same_colour as f64,
            f64::from(u8::from(twin[i])),
            n_similar[i] as f64,
            covered_later[i],
            inside_earlier[i],
        ];
        match host[i] {
            Some((hj, f)) => {
                let hm = &m[hj];
                let hb = hm.bbox;
                let (hw, hh) = (hb.width().max(1e-9), hb.height().max(1e-9));
                let cx = 0.5 * (b.x0 + b.x1);
                let cy = 0.5 * (b.y0 + b.y1);
                let edge_gap = (b.x0 - hb.x0)
                    .min(hb.x1 - b.x1)
                    .min(b.y0 - hb.y0)
                    .min(hb.y1 - b.y1)
                    / hw.min(hh);
                let tol = 0.01 * s;
                let hreg = &clipart.parts[hj].region;
                let on_outline = mi
                    .outline
                    .iter()
                    .filter(|&&q| hreg.distance_to_outline(q) <= tol)
                    .count() as f64
                    / mi.outline.len().max(1) as f64;
                let (tone, tone_var) = tone_of(mi.color, hm.color);
                row.extend_from_slice(&[
                    f,
                    hm.area / sil_area,
                    mi.area / hm.area.max(1e-12),
                    hm.area / (2.0 * hm.inscribed).max(1e-9).powi(2),
                    hm.inscribed / s,
                    (i - hj) as f64 / n.max(1) as f64,
                    (cx - hb.x0) / hw,
                    (cy - hb.y0) / hh,
                    edge_gap,
                    on_outline,
                    mi.lum - hm.lum,
                    mi.sat - hm.sat,
                    hue_distance(mi.hue, hm.hue) * mi.sat.min(hm.sat),
                    tone,
                    tone_var,
                ]);
            }
            None => row.extend_from_slice(&[f64::NAN; 15]),
        }
        let overlaps_earlier = share[i].iter().filter(|(j, _)| *j < i).count();
        let outline_free = mi
            .outline
            .iter()
            .filter(|&&q| index.containing(q).all(|j| j == i))
            .count() as f64
            / mi.outline.len().max(1) as f64;
        let in_later = share[i]
            .iter()
            .filter(|(j, _)| *j > i)
            .map(|(_, f)| *f)
            .fold(0.0, f64::max);
        row.extend_from_slice(&[
            nesting[i] as f64,
            children[i] as f64,
            children_area[i] / mi.area.max(1e-12),
            overlaps_earlier as f64,
            overlaps_later[i] as f64,
            outline_free,
            in_later,
        ]);
        debug_assert_eq!(row.len(), PART_FEATURES.len());
        parts.push(row);
    }

    // Object features.
    let colours = {
        let mut c: Vec<Rgba> = m.iter().map(|x| x.color).collect();
        c.sort_by_key(|x| (x.r, x.g, x.b, x.a));
        c.dedup();
        c.len()
    };
    let mirror_iou = |flip_x: bool| -> f64 {
        let (mut both, mut any) = (0usize, 0usize);
        for j in 0..gh {
            for i in 0..gw {
                let a = grid[j * gw + i];
                let b = if flip_x {
                    grid[j * gw + (gw - 1 - i)]
                } else {
                    grid[(gh - 1 - j) * gw + i]
                };
                both += usize::from(a && b);
                any += usize::from(a || b);
            }
        }
        both as f64 / any.max(1) as f64
    };
    let band = (gh / 10).max(1);
    let row_cover = |j: usize| (0..gw).filter(|&i| grid[j * gw + i]).count();
    let bottom_cover = (gh - band..gh).map(row_cover).sum::<usize>() as f64 / (band * gw) as f64;
    let top_cover = (0..band).map(row_cover).sum::<usize>() as f64 / (band * gw) as f64;
    let bottom_runs = {
        let j = gh - 1;
        let mut runs = 0;
        let mut prev = false;
        for i in 0..gw {
            let c = grid[j * gw + i];
            if c && !prev {
                runs += 1;
            }
            prev = c;
        }
        runs
    };
    let total_area: f64 = m.iter().map(|x| x.area).sum::<f64>().max(1e-12);
    let mean_lum = m.iter().map(|x| x.lum * x.area).sum::<f64>() / total_area;
    let dark_share = m
        .iter()
        .filter(|x| x.lum < 0.25)
        .map(|x| x.area)
        .sum::<f64>()
        / total_area;
    let max_elongation = m
        .iter()
        .filter(|x| x.area >= 0.05 * sil_area)
        .map(|x| x.area / (2.0 * x.inscribed).max(1e-9).powi(2))
        .fold(0.0, f64::max);
    let drawn_on = (0..n)
        .filter(|&i| host[i].is_some_and(|(_, f)| f >= INSIDE))
        .count();
    let sil_holes = {
        // Cells outside the silhouette not connected to the grid's border.
        let mut seen = vec![false; gw * gh];
        let mut stack: Vec<usize> = Vec::new();
        for i in 0..gw {
            for j in [0, gh - 1] {
                stack.push(j * gw + i);
            }
        }
        for j in 0..gh {
            for i in [0, gw - 1] {
                stack.push(j * gw + i);
            }
        }
        while let Some(k) = stack.pop() {
            if seen[k] || grid[k] {
                continue;
            }
            seen[k] = true;
            let (i, j) = (k % gw, k / gw);
            if i > 0 {
                stack.push(k - 1);
            }
            if i + 1 < gw {
                stack.push(k + 1);
            }
            if j > 0 {
                stack.push(k - gw);
            }
            if j + 1 < gh {
                stack.push(k + gw);
            }
        }
        (0..gw * gh).filter(|&k| !grid[k] && !seen[k]).count() as f64 / covered
    };
    // Round parts in the lower third of the silhouette (wheels, feet), dark ones among
    // them (tyres); long thin bands (rails, legs, poles); parts drawn on others.
    let col = |name: &str| {
        PART_FEATURES
            .iter()
            .position(|n| *n == name)
            .expect("a part feature")
    };
    let (c_axis, c_fill, c_cy, c_h, c_el, c_lum) = (
        col("axis_ratio"),
        col("fill_ratio"),
        col("cy"),
        col("bbox_h"),
        col("elongation"),
        col("luminance"),
    );
    let sil_h = bbox.height() / s;
    let round: Vec<bool> = parts
        .iter()
        .map(|r: &Vec<f64>| {
            r[c_axis] > 0.8 && (r[c_fill] - std::f64::consts::FRAC_PI_4).abs() < 0.08
        })
        .collect();
    let low = |r: &Vec<f64>| r[c_cy] + 0.5 * r[c_h] > 0.8 * sil_h;
    let round_low = parts
        .iter()
        .zip(&round)
        .filter(|(r, &k)| k && low(r))
        .count();
    let round_dark = parts
        .iter()
        .zip(&round)
        .filter(|(r, &k)| k && low(r) && r[c_lum] < 0.3)
        .count();
    let bands = parts.iter().filter(|r| r[c_el] > 4.0).count();
    // The silhouette's left edge and width at three heights (a profile of its shape).
    let row_stats = |f: f64| -> (f64, f64) {
        let j = ((f * gh as f64) as usize).min(gh - 1);
        let cells: Vec<usize> = (0..gw).filter(|&i| grid[j * gw + i]).collect();
        match (cells.first(), cells.last()) {
            (Some(&a), Some(&b)) => (a as f64 / gw as f64, (b + 1 - a) as f64 / gw as f64),
            _ => (f64::NAN, 0.0),
        }
    };
    let (pt, wt) = row_stats(0.2);
    let (pm, wm) = row_stats(0.5);
    let (pl, wl) = row_stats(0.85);
    let mut object = vec![
        (n.max(1) as f64).ln(),
        (colours.max(1) as f64).ln(),
        ratio_log(bbox.width(), bbox.height()),
        sil_area / (bbox.width() * bbox.height()).max(1e-12),
        mirror_iou(true),
        mirror_iou(false),
        largest / sil_area,
        drawn_on as f64 / n.max(1) as f64,
        twin.iter().filter(|&&t| t).count() as f64 / n.max(1) as f64,
        bottom_cover,
        bottom_runs as f64,
        top_cover,
        mean_lum,
        dark_share,
        max_elongation.ln_1p(),
        sil_holes,
        round_low as f64,
        round_dark as f64,
        bands as f64,
        m.iter().filter(|x| x.area < 0.01 * sil_area).count() as f64 / n.max(1) as f64,
        pt,
        pm,
        pl,
        wt,
        wm,
        wl,
    ];
    let largest_parts: Vec<usize> = by_area.iter().take(3).copied().collect();
    for k in 0..3 {
        match largest_parts.get(k) {
            Some(&i) => {
                let r = &parts[i];
                object.extend_from_slice(&[
                    r[col("area_sil")],
                    r[col("bbox_w")],
                    r[col("bbox_h")],
                    r[col("cx")],
                    r[col("cy")],
                    r[c_el],
                    r[c_fill],
                    r[col("convexity")],
                    r[col("children")],
                    r[c_lum],
                ]);
            }
            None => object.extend_from_slice(&[f64::NAN; 10]),
        }
    }
    debug_assert_eq!(object.len(), OBJECT_FEATURES.len());
    Features {
        scale: s,
        parts,
        object,
        hosts: host,
        alike,
    }
}

fn ratio_log(a: f64, b: f64) -> f64 {
    (a.max(1e-9) / b.max(1e-9)).ln()
}

/// Up to `PROBE_GRID²` points inside a region on a grid over its bounding box, refined
/// once when too few fall inside (thin diagonal parts).
fn interior_probes(r: &Region) -> Vec<Point> {
    let b = r.bbox();
    let mut out = Vec::new();
    for k in [PROBE_GRID, 3 * PROBE_GRID] {
        out.clear();
        for j in 0..k {
            for i in 0..k {
                let p = Point::new(
                    b.x0 + (i as f64 + 0.5) / k as f64 * b.width(),
                    b.y0 + (j as f64 + 0.5) / k as f64 * b.height(),
                );
                if r.contains(p) {
                    out.push(p);
                }
            }
        }
        if out.len() >= PROBE_GRID * PROBE_GRID / 4 {
            break;
        }
    }
    if out.len() > PROBE_GRID * PROBE_GRID {
        // Keep an even spread.
        let step = out.len() as f64 / (PROBE_GRID * PROBE_GRID) as f64;
        out = (0..PROBE_GRID * PROBE_GRID)
            .map(|k| out[(k as f64 * step) as usize])
            .collect();
    }
    out
}

/// Points evenly spaced along the outer ring, pulled a hair inside.
fn outline_probes(r: &Region) -> Vec<Point> {
    let ring = r.outer().points();
    let len = r.outer().perimeter();
    if len <= 0.0 {
        return Vec::new();
    }
    let mut out = Vec::with_capacity(OUTLINE_PROBES);
    let step = len / OUTLINE_PROBES as f64;
    let mut target = 0.5 * step;
    let mut acc = 0.0;
    let n = ring.len();
    for k in 0..n {
        let (a, b) = (ring[k], ring[(k + 1) % n]);
        let l = ((b.x - a.x).powi(2) + (b.y - a.y).powi(2)).sqrt();
        while target <= acc + l && out.len() < OUTLINE_PROBES {
            let t = if l > 0.0 { (target - acc) / l } else { 0.0 };
            out.push(Point::new(a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)));
            target += step;
        }
        acc += l;
    }
    out
}

fn hull_area(r: &Region) -> f64 {
    let mut p: Vec<(f64, f64)> = r.outer().points().iter().map(|q| (q.x, q.y)).collect();
    p.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    p.dedup();
    if p.len() < 3 {
        return 0.0;
    }
    let cross = |o: (f64, f64), a: (f64, f64), b: (f64, f64)| {
        (a.0 - o.0) * (b.1 - o.1) - (a.1 - o.1) * (b.0 - o.0)
    };
    let mut h: Vec<(f64, f64)> = Vec::new();
    for pass in 0..2 {
        let start = h.len();
        let iter: Box<dyn Iterator<Item = &(f64, f64)>> = if pass == 0 {
            Box::new(p.iter())
        } else {
            Box::new(p.iter().rev())
        };
        for &q in iter {
            while h.len() >= start + 2 && cross(h[h.len() - 2], h[h.len() - 1], q) <= 0.0 {
                h.pop();
            }
            h.push(q);
        }
        h.pop();
    }
    let n = h.len();
    0.5 * (0..n)
        .map(|i| {
            let (a, b) = (h[i], h[(i + 1) % n]);
            a.0 * b.1 - b.0 * a.1
        })
        .sum::<f64>()
        .abs()
}

/// Ratio of the principal second moments (minor / major, 1 for a disc) and the major
/// axis' closeness to vertical (|sin θ|, 0 horizontal, 1 vertical), of the outer ring.
fn moments(r: &Region) -> (f64, f64) {
    let pts = r.outer().points();
    let n = pts.len();
    let (mut a, mut cx, mut cy) = (0.0, 0.0, 0.0);
    let (mut sxx, mut syy, mut sxy) = (0.0, 0.0, 0.0);
    for i in 0..n {
        let (p, q) = (pts[i], pts[(i + 1) % n]);
        let c = p.x * q.y - q.x * p.y;
        a += c;
        cx += (p.x + q.x) * c;
        cy += (p.y + q.y) * c;
        sxx += (p.y * p.y + p.y * q.y + q.y * q.y) * c;
        syy += (p.x * p.x + p.x * q.x + q.x * q.x) * c;
        sxy += (p.x * q.y + 2.0 * p.x * p.y + 2.0 * q.x * q.y + q.x * p.y) * c;
    }
    if a.abs() < 1e-12 {
        return (1.0, 0.0);
    }
    if a < 0.0 {
        // Clockwise ring: every sum flips sign together.
        (a, cx, cy, sxx, syy, sxy) = (-a, -cx, -cy, -sxx, -syy, -sxy);
    }
    a *= 0.5;
    cx /= 6.0 * a;
    cy /= 6.0 * a;
    // Second moments about the centroid (of y for Ixx, of x for Iyy).
    let ixx = sxx / 12.0 - a * cy * cy;
    let iyy = syy / 12.0 - a * cx * cx;
    let ixy = sxy / 24.0 - a * cx * cy;
    let tr = ixx + iyy;
    let det = ixx * iyy - ixy * ixy;
    let disc = (tr * tr / 4.0 - det).max(0.0).sqrt();
    let (l1, l2) = (tr / 2.0 + disc, tr / 2.0 - disc);
    let ratio = if l1.abs() > 1e-12 {
        (l2 / l1).clamp(0.0, 1.0)
    } else {
        1.0
    };
    // Major axis direction: eigenvector of the covariance of x and y (Iyy is Σx², Ixx Σy²).
    let theta = 0.5 * (-2.0 * ixy).atan2(iyy - ixx);
    (ratio, theta.sin().abs())
}

/// Lightness, saturation (HSL) and hue in degrees.
fn hsl(c: Rgba) -> (f64, f64, f64) {
    let r = f64::from(c.r) / 255.0;
    let g = f64::from(c.g) / 255.0;
    let b = f64::from(c.b) / 255.0;
    let max = r.max(g).max(b);
    let min = r.min(g).min(b);
    let l = 0.5 * (max + min);
    let d = max - min;
    if d < 1e-9 {
        return (l, 0.0, 0.0);
    }
    let s = d / (1.0 - (2.0 * l - 1.0).abs()).max(1e-9);
    let h = if max == r {
        60.0 * (((g - b) / d).rem_euclid(6.0))
    } else if max == g {
        60.0 * ((b - r) / d + 2.0)
    } else {
        60.0 * ((r - g) / d + 4.0)
    };
    (l, s.min(1.0), h)
}

fn hue_distance(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(360.0);
    d.min(360.0 - d) / 180.0
}

/// How `c` relates to `host` as a tone of it: the mean channel ratio (below 1 a darker
/// tone, above a lighter one; mixing towards white counts through the distances to
/// white) and how much the channels disagree on it (0 for an exact tone).
fn tone_of(c: Rgba, host: Rgba) -> (f64, f64) {
    let ch = |x: u8| f64::from(x) + 8.0;
    let ratios = [
        ch(c.r) / ch(host.r),
        ch(c.g) / ch(host.g),
        ch(c.b) / ch(host.b),
    ];
    let mean = (ratios[0] + ratios[1] + ratios[2]) / 3.0;
    let var = ratios.iter().map(|r| (r - mean).powi(2)).sum::<f64>() / 3.0;
    // A mix towards white shrinks the distances to white by one factor.
    let wd = |x: u8| 263.0 - f64::from(x);
    let wr = [
        wd(c.r) / wd(host.r),
        wd(c.g) / wd(host.g),
        wd(c.b) / wd(host.b),
    ];
    let wmean = (wr[0] + wr[1] + wr[2]) / 3.0;
    let wvar = wr.iter().map(|r| (r - wmean).powi(2)).sum::<f64>() / 3.0;
    if wvar < var && wmean < 1.0 {
        (2.0 - wmean, wvar.sqrt())
    } else {
        (mean, var.sqrt())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use clipflip_clipart::ParseOptions;

    fn clip(svg: &str) -> Clipart {
        Clipart::from_svg(svg.as_bytes(), &ParseOptions::default()).unwrap()
    }

    #[test]
    fn a_window_on_a_wall_is_inside_its_host_and_a_wheel_is_not() {
        let c = clip(
            r##"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100">
            <rect x="10" y="20" width="80" height="50" fill="#dd2e44"/>
            <rect x="20" y="30" width="20" height="15" fill="#bbddf5"/>
            <circle cx="25" cy="75" r="10" fill="#292f33"/>
            <circle cx="75" cy="75" r="10" fill="#292f33"/>
            </svg>"##,
        );
        let f = features(&c);
        let col = |name: &str| PART_FEATURES.iter().position(|n| *n == name).unwrap();
        assert_eq!(f.parts.len(), 4);
        assert!(f.parts[1][col("inside_earlier")] > 0.99);
        assert!(f.parts[1][col("host_share")] > 0.99);
        assert!(f.parts[2][col("inside_earlier")] < 0.6);
        assert_eq!(f.parts[2][col("twin")], 1.0);
        assert!(f.parts[0][col("host_share")].is_nan());
        assert_eq!(f.parts[0][col("children")], 1.0);
        for row in &f.parts {
            assert_eq!(row.len(), PART_FEATURES.len());
        }
        assert_eq!(f.object.len(), OBJECT_FEATURES.len());
        assert!(f.object.iter().all(|v| !v.is_infinite()));
        // Left-right symmetric silhouette but for the window, which is inside it.
        assert!(f.object[OBJECT_FEATURES.iter().position(|n| *n == "sym_lr").unwrap()] > 0.95);
    }

    #[test]
    fn moments_tell_a_bar_from_a_disc() {
        let bar = Region::rect(Rect::new(0.0, 0.0, 40.0, 4.0));
        let (ratio, angle) = moments(&bar);
        assert!(ratio < 0.02 && angle < 0.01, "{ratio} {angle}");
        let post = Region::rect(Rect::new(0.0, 0.0, 4.0, 40.0));
        let (_, angle) = moments(&post);
        assert!(angle > 0.99, "{angle}");
        // Away from the origin, either orientation.
        let far = Region::rect(Rect::new(100.0, 50.0, 140.0, 54.0));
        let (ratio, angle) = moments(&far);
        assert!(ratio < 0.02 && angle < 0.01, "{ratio} {angle}");
        let disc = Region::rect(Rect::new(100.0, 50.0, 110.0, 60.0));
        assert!(moments(&disc).0 > 0.99);
    }

    #[test]
    fn tones_of_a_colour() {
        let base = Rgba::rgb(200, 100, 50);
        let (t, v) = tone_of(base.scaled(0.8), base);
        assert!((t - 0.8).abs() < 0.05 && v < 0.05, "{t} {v}");
        let (t, v) = tone_of(Rgba::rgb(228, 178, 153), base);
        assert!(t > 1.3 && v < 0.05, "{t} {v}");
    }
}
