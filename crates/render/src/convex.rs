//! The visible part of a convex face under convex occluders, without a general polygon
//! boolean.
//!
//! Most faces of a scaffold are convex (walls are parallelograms, many caps are
//! rectangles) and so are most of the pieces that hide them (other faces clipped to a
//! depth half-plane and to the face's box). For those, `F − ⋃ Cᵢ` is found by cutting:
//! each convex `C` splits every remaining piece of `F` along its edge lines, the parts
//! outside an edge are kept, and what is left inside all of them lies in `C` and is
//! dropped. The kept pieces are convex and tile the visible part; they are then merged
//! back into one outline per connected region (holes where an occluder lies inside the
//! face): the edges two pieces share cancel, once the pieces' edges are split where
//! another piece's corner lies on them (the T-junctions the cutting leaves).
//!
//! This is the same exact difference the general boolean (i_overlay) computes, up to a
//! distance tolerance, at a small part of its cost: i_overlay's robust segment splitting
//! is built for large inputs, and a face and its occluders are a few dozen segments. When
//! an input is not convex, or the merge finds edges that do not pair up (points closer
//! than the tolerance that are not the same point), [`difference`] returns `None` and the
//! caller uses the general boolean.

use crate::scene::{
    point_key as key, ring_contains as contains, signed_area, Contour, PointKey as Key,
};

/// `subject − ⋃ clips` as shapes (outer ring first, positive; then its holes, negative),
/// or `None` when this method does not apply: `subject` or an occluder not convex, a
/// negative ring among `clips` (a hole in an occluder, under the non-zero rule), or a
/// merge whose edges do not pair up. `subject` must be positively oriented. `tol` is the
/// distance below which points count as on a line. (The renderer sorts the occluders by
/// [`role`] itself and calls [`difference_of`]; this is both in one call, for the tests.)
#[cfg(test)]
pub(crate) fn difference(
    subject: &Contour,
    clips: &[Contour],
    tol: f64,
) -> Option<Vec<Vec<Contour>>> {
    // Every ring first: a negative one is a hole in an occluder (the union under the
    // non-zero rule is then not a union of convex rings), seen before any cut is made.
    let mut occluders = Vec::with_capacity(clips.len());
    for c in clips {
        match role(c, tol) {
            Role::Cut => occluders.push(c),
            Role::Skip => {}
            Role::General => return None,
        }
    }
    difference_of(subject, &occluders, tol)
}

/// What [`difference_of`] makes of an occluder.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Role {
    /// Convex and positive: cut along.
    Cut,
    /// A speck or a sliver narrower than the tolerance: it hides nothing.
    Skip,
    /// Not convex, or negative (a hole in an occluder): only the general boolean can
    /// take it.
    General,
}

/// What [`difference_of`] makes of the occluder `clip`; `tol` as for [`difference`].
pub(crate) fn role(clip: &Contour, tol: f64) -> Role {
    let area = signed_area(clip);
    if area < 0.0 {
        return Role::General;
    }
    match convexity(clip, tol) {
        Convexity::Convex => Role::Cut,
        Convexity::Degenerate => Role::Skip,
        Convexity::NotConvex if area > tol * tol => Role::General,
        Convexity::NotConvex => Role::Skip,
    }
}

/// `subject − ⋃ occluders` as [`difference`] makes it, the occluders all of
/// [`Role::Cut`].
pub(crate) fn difference_of(
    subject: &Contour,
    occluders: &[&Contour],
    tol: f64,
) -> Option<Vec<Vec<Contour>>> {
    if !is_convex(subject, tol) || signed_area(subject) <= 0.0 {
        return None;
    }
    let mut pieces: Vec<Contour> = vec![subject.clone()];
    let mut cut = false;
    let mut edges: Vec<[f64; 3]> = Vec::new();
    for &c in occluders {
        edges.clear();
        let n = c.len();
        for i in 0..n {
            let (p, q) = (c[i], c[(i + 1) % n]);
            let (dx, dy) = (q[0] - p[0], q[1] - p[1]);
            let len = (dx * dx + dy * dy).sqrt();
            if len <= tol {
                continue;
            }
            // h ≥ 0 left of p → q, inside the positively oriented ring.
            let (a, b) = (-dy / len, dx / len);
            edges.push([a, b, -(a * p[0] + b * p[1])]);
        }
        // Apart from the whole face, apart from every piece of it: one test, not one
        // per piece (occluders clipped to a slanted wall's box often miss the wall).
        if apart(subject, c, &edges, tol) {
            continue;
        }
        let mut next = Vec::with_capacity(pieces.len() + 2);
        for piece in pieces.drain(..) {
            // Cut only what the occluder overlaps: cutting a piece it misses along one
            // of its edge lines would only fragment it.
            if apart(&piece, c, &edges, tol) {
                next.push(piece);
                continue;
            }
            let mut rest = Some(piece);
            for h in &edges {
                let Some(r) = rest.take() else { break };
                let (outside, inside) = split(r, *h, tol);
                if let Some(o) = outside {
                    if inside.is_some() {
                        cut = true;
                    }
                    next.push(o);
                }
                rest = inside;
            }
            // What is inside every edge lies in the occluder.
            if rest.is_some() {
                cut = true;
            }
        }
        pieces = next;
        if pieces.is_empty() {
            return Some(Vec::new());
        }
    }
    if !cut {
        return Some(vec![vec![subject.clone()]]);
    }
    pieces.retain(|p| signed_area(p) > tol * tol);
    if pieces.len() <= 1 {
        return Some(pieces.into_iter().map(|p| vec![p]).collect());
    }
    merge(&pieces, tol)
}

/// Whether two convex rings are apart (touching along an edge counts as apart): one of
/// their edge lines has the other wholly on its outer side (separating axes). `edges`
/// are `clip`'s inner half-planes.
fn apart(piece: &[[f64; 2]], clip: &[[f64; 2]], edges: &[[f64; 3]], tol: f64) -> bool {
    let at = |h: &[f64; 3], p: &[f64; 2]| h[0] * p[0] + h[1] * p[1] + h[2];
    if edges.iter().any(|h| piece.iter().all(|p| at(h, p) <= tol)) {
        return true;
    }
    let n = piece.len();
    (0..n).any(|i| {
        let (p, q) = (piece[i], piece[(i + 1) % n]);
        let (dx, dy) = (q[0] - p[0], q[1] - p[1]);
        let len = (dx * dx + dy * dy).sqrt();
        len > tol
            && clip
                .iter()
                .all(|v| (dx * (v[1] - p[1]) - dy * (v[0] - p[0])) / len <= tol)
    })
}

/// Whether a ring is convex (see [`convexity`]).
pub(crate) fn is_convex(c: &[[f64; 2]], tol: f64) -> bool {
    convexity(c, tol) == Convexity::Convex
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Convexity {
    Convex,
    NotConvex,
    /// Fewer than three corners once corners closer than the tolerance count as one: a
    /// sliver narrower than the tolerance, or a speck.
    Degenerate,
}

/// Whether a ring is convex: once round, turning one way only. Corners closer than `tol`
/// to the one before count as one (a short edge's direction says nothing); straight runs
/// are allowed, a turn back on itself is not. Strict on purpose: a ring wrongly called
/// convex would make the cuts wrong, one wrongly refused only goes to the general boolean.
fn convexity(c: &[[f64; 2]], tol: f64) -> Convexity {
    let d2 = |p: [f64; 2], q: [f64; 2]| (p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2);
    let close = |i: usize| d2(c[i], c[(i + 1) % c.len()]) <= tol * tol;
    // Most rings have no such corners: no copy then.
    let merged: Vec<[f64; 2]>;
    let pts: &[[f64; 2]] = if (0..c.len()).any(close) {
        let mut m: Vec<[f64; 2]> = Vec::with_capacity(c.len());
        for &p in c {
            if m.last().is_none_or(|&q| d2(p, q) > tol * tol) {
                m.push(p);
            }
        }
        while m.len() > 1 && d2(m[0], m[m.len() - 1]) <= tol * tol {
            m.pop();
        }
        merged = m;
        &merged
    } else {
        c
    };
    let n = pts.len();
    if n < 3 {
        return Convexity::Degenerate;
    }
    let mut sign = 0.0f64;
    // Once round: the edges' y direction changes sign at most twice.
    let (mut flips, mut first_dy, mut last_dy) = (0, 0.0f64, 0.0f64);
    for i in 0..n {
        let (p, q, r) = (pts[i], pts[(i + 1) % n], pts[(i + 2) % n]);
        let (ax, ay) = (q[0] - p[0], q[1] - p[1]);
        let (bx, by) = (r[0] - q[0], r[1] - q[1]);
        let turn = ax * by - ay * bx;
        if turn.abs() <= 1e-12 * ((ax * ax + ay * ay) * (bx * bx + by * by)).sqrt() {
            if ax * bx + ay * by < 0.0 {
                return Convexity::NotConvex;
            }
        } else if sign == 0.0 {
            sign = turn.signum();
        } else if turn.signum() != sign {
            return Convexity::NotConvex;
        }
        if ay != 0.0 {
            if last_dy != 0.0 && ay.signum() != last_dy.signum() {
                flips += 1;
            }
            if first_dy == 0.0 {
                first_dy = ay;
            }
            last_dy = ay;
        }
    }
    if first_dy != 0.0 && first_dy.signum() != last_dy.signum() {
        flips += 1;
    }
    if sign != 0.0 && flips <= 2 {
        Convexity::Convex
    } else {
        Convexity::NotConvex
    }
}

/// Splits a convex ring by the line `h = 0` into its parts with `h < 0` (outside) and
/// `h > 0` (inside); corners within `tol` of the line go to both. Where an edge crosses
/// the line, the crossing is computed from the edge's endpoints in a fixed order, so the
/// two pieces that share an edge get the same point, bit for bit.
fn split(ring: Contour, h: [f64; 3], tol: f64) -> (Option<Contour>, Option<Contour>) {
    let f = |p: &[f64; 2]| h[0] * p[0] + h[1] * p[1] + h[2];
    let side = |d: f64| {
        if d > tol {
            1
        } else if d < -tol {
            -1
        } else {
            0
        }
    };
    // The line's value at every corner: on the stack for the usual few corners.
    let mut stack = [0.0f64; 16];
    let mut heap = Vec::new();
    let d: &mut [f64] = if ring.len() <= stack.len() {
        &mut stack[..ring.len()]
    } else {
        heap.resize(ring.len(), 0.0);
        &mut heap
    };
    for (x, p) in d.iter_mut().zip(&ring) {
        *x = f(p);
    }
    let (any_in, any_out) = (d.iter().any(|&x| x > tol), d.iter().any(|&x| x < -tol));
    if !any_out {
        return (None, Some(ring));
    }
    if !any_in {
        return (Some(ring), None);
    }
    let n = ring.len();
    let mut outside = Vec::with_capacity(n + 1);
    let mut inside = Vec::with_capacity(n + 1);
    for i in 0..n {
        let j = (i + 1) % n;
        let (si, sj) = (side(d[i]), side(d[j]));
        if si <= 0 {
            outside.push(ring[i]);
        }
        if si >= 0 {
            inside.push(ring[i]);
        }
        if si * sj < 0 {
            let x = crossing(ring[i], d[i], ring[j], d[j]);
            outside.push(x);
            inside.push(x);
        }
    }
    let keep = |r: Contour| (r.len() >= 3).then_some(r);
    (keep(outside), keep(inside))
}

/// Where the segment `p q` meets the line, given the line's values at both ends;
/// independent of the order the endpoints are given in.
fn crossing(p: [f64; 2], dp: f64, q: [f64; 2], dq: f64) -> [f64; 2] {
    let ((p, dp), (q, dq)) = if (p[0], p[1]) <= (q[0], q[1]) {
        ((p, dp), (q, dq))
    } else {
        ((q, dq), (p, dp))
    };
    let t = dp / (dp - dq);
    [p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])]
}

/// Merges pieces that tile a region (positively oriented, meeting along edges) into the
/// region's outlines, or `None` when their edges do not pair up.
fn merge(pieces: &[Contour], tol: f64) -> Option<Vec<Vec<Contour>>> {
    // The corners once each, by x: an edge looks only at those within its x-range.
    let mut corners: Vec<[f64; 2]> = pieces.iter().flatten().copied().collect();
    corners.sort_unstable_by(|p, q| p[0].total_cmp(&q[0]).then(p[1].total_cmp(&q[1])));
    corners.dedup_by(|p, q| key(*p) == key(*q));
    // Every piece's edges, split at the corners of other pieces that lie on them.
    let mut edges: Vec<([f64; 2], [f64; 2])> = Vec::new();
    let mut on: Vec<(f64, [f64; 2])> = Vec::new();
    for piece in pieces {
        let n = piece.len();
        for i in 0..n {
            let (a, b) = (piece[i], piece[(i + 1) % n]);
            let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
            let len2 = dx * dx + dy * dy;
            if len2 == 0.0 {
                continue;
            }
            let len = len2.sqrt();
            let (x0, x1) = (a[0].min(b[0]) - tol, a[0].max(b[0]) + tol);
            let (y0, y1) = (a[1].min(b[1]) - tol, a[1].max(b[1]) + tol);
            on.clear();
            let first = corners.partition_point(|v| v[0] < x0);
            for &v in corners[first..].iter().take_while(|v| v[0] <= x1) {
                if v[1] < y0 || v[1] > y1 {
                    continue;
                }
                let (wx, wy) = (v[0] - a[0], v[1] - a[1]);
                if (dx * wy - dy * wx).abs() > tol * len {
                    continue;
                }
                let t = (dx * wx + dy * wy) / len2;
                let margin = tol / len;
                if t > margin && t < 1.0 - margin && key(v) != key(a) && key(v) != key(b) {
                    on.push((t, v));
                }
            }
            on.sort_by(|x, y| x.0.total_cmp(&y.0));
            on.dedup_by(|x, y| key(x.1) == key(y.1));
            let mut from = a;
            for &(_, v) in on.iter() {
                edges.push((from, v));
                from = v;
            }
            edges.push((from, b));
        }
    }
    // Edges two pieces share run both ways: they cancel.
    let mut sorted: Vec<(Key, Key, usize)> = edges
        .iter()
        .enumerate()
        .map(|(i, &(a, b))| (key(a), key(b), i))
        .collect();
    sorted.sort_unstable();
    let mut alive = vec![true; edges.len()];
    for (i, &(a, b)) in edges.iter().enumerate() {
        if !alive[i] {
            continue;
        }
        let (ka, kb) = (key(a), key(b));
        let from = sorted.partition_point(|e| (e.0, e.1) < (kb, ka));
        if let Some(&(_, _, j)) = sorted[from..]
            .iter()
            .take_while(|e| (e.0, e.1) == (kb, ka))
            .find(|e| alive[e.2])
        {
            alive[i] = false;
            alive[j] = false;
        }
    }
    // Chain what is left into rings.
    let mut outgoing: Vec<(Key, usize)> = edges
        .iter()
        .enumerate()
        .filter(|(i, _)| alive[*i])
        .map(|(i, e)| (key(e.0), i))
        .collect();
    outgoing.sort_unstable();
    let mut used = vec![false; edges.len()];
    let mut rings: Vec<Contour> = Vec::new();
    for &(_, start) in &outgoing {
        if used[start] {
            continue;
        }
        let mut ring = Vec::new();
        let mut e = start;
        loop {
            used[e] = true;
            ring.push(edges[e].0);
            let end = key(edges[e].1);
            if end == key(edges[start].0) {
                break;
            }
            let from = outgoing.partition_point(|o| o.0 < end);
            let next = outgoing[from..]
                .iter()
                .take_while(|o| o.0 == end)
                .find(|o| !used[o.1])?;
            e = next.1;
        }
        let ring = drop_collinear(ring, tol);
        if ring.len() >= 3 {
            rings.push(ring);
        }
    }
    if outgoing.iter().any(|o| !used[o.1]) {
        return None;
    }
    // The merge keeps the pieces' area; anything else means it went wrong.
    let want: f64 = pieces.iter().map(|p| signed_area(p)).sum();
    let got: f64 = rings.iter().map(|r| signed_area(r)).sum();
    let perimeter: f64 = rings
        .iter()
        .map(|r| {
            (0..r.len())
                .map(|i| {
                    let (p, q) = (r[i], r[(i + 1) % r.len()]);
                    ((q[0] - p[0]).powi(2) + (q[1] - p[1]).powi(2)).sqrt()
                })
                .sum::<f64>()
        })
        .sum();
    if (want - got).abs() > 4.0 * tol * perimeter.max(tol) + 1e-12 * want.abs() {
        return None;
    }
    let (outers, holes): (Vec<Contour>, Vec<Contour>) =
        rings.into_iter().partition(|r| signed_area(r) > 0.0);
    let mut shapes: Vec<Vec<Contour>> = outers.into_iter().map(|o| vec![o]).collect();
    for hole in holes {
        // Into the smallest outer ring around it.
        let p = hole[0];
        let owner = shapes
            .iter()
            .enumerate()
            .filter(|(_, s)| contains(&s[0], p))
            .min_by(|a, b| signed_area(&a.1[0]).total_cmp(&signed_area(&b.1[0])))
            .map(|(i, _)| i)?;
        shapes[owner].push(hole);
    }
    Some(shapes)
}

/// Drops corners that lie on the line through their neighbours (one pass, then once
/// more over the seam where the ring closes).
fn drop_collinear(ring: Contour, tol: f64) -> Contour {
    let straight = |p: [f64; 2], q: [f64; 2], r: [f64; 2]| {
        let (dx, dy) = (r[0] - p[0], r[1] - p[1]);
        let len = (dx * dx + dy * dy).sqrt();
        let off = (dx * (q[1] - p[1]) - dy * (q[0] - p[0])).abs();
        len > 0.0
            && off <= tol * len
            && (q[0] - p[0]) * dx + (q[1] - p[1]) * dy >= 0.0
            && (r[0] - q[0]) * dx + (r[1] - q[1]) * dy >= 0.0
    };
    let mut out: Contour = Vec::with_capacity(ring.len());
    for &q in &ring {
        while out.len() >= 2 && straight(out[out.len() - 2], out[out.len() - 1], q) {
            out.pop();
        }
        out.push(q);
    }
    // The seam: the last corners against the first, and the first against the last.
    loop {
        let n = out.len();
        if n >= 3 && straight(out[n - 2], out[n - 1], out[0]) {
            out.pop();
        } else if n >= 3 && straight(out[n - 1], out[0], out[1]) {
            out.remove(0);
        } else {
            break;
        }
    }
    out
}

/// The axis-aligned rectangle from `(x0, y0)` to `(x1, y1)`, positive, for the tests here
/// and in `visibility`.
#[cfg(test)]
pub(crate) fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> Contour {
    vec![[x0, y0], [x1, y0], [x1, y1], [x0, y1]]
}

/// The L of the 2 × 2 square with its upper right quarter cut away: the simplest ring
/// that is not convex, for the tests here and in `visibility`.
#[cfg(test)]
pub(crate) fn l_shape() -> Contour {
    vec![
        [0.0, 0.0],
        [2.0, 0.0],
        [2.0, 1.0],
        [1.0, 1.0],
        [1.0, 2.0],
        [0.0, 2.0],
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn area(shapes: &[Vec<Contour>]) -> f64 {
        shapes.iter().flatten().map(|c| signed_area(c)).sum()
    }

    #[test]
    fn a_corner_cut_away_leaves_one_outline() {
        let got = difference(&rect(0.0, 0.0, 2.0, 2.0), &[rect(1.0, 1.0, 3.0, 3.0)], 1e-9).unwrap();
        assert_eq!(got.len(), 1);
        assert_eq!(got[0].len(), 1);
        assert_eq!(got[0][0].len(), 6, "{got:?}");
        assert!((area(&got) - 3.0).abs() < 1e-12);
    }

    #[test]
    fn an_occluder_inside_makes_a_hole() {
        let got = difference(&rect(0.0, 0.0, 4.0, 4.0), &[rect(1.0, 1.0, 2.0, 2.0)], 1e-9).unwrap();
        assert_eq!(got.len(), 1);
        assert_eq!(got[0].len(), 2, "{got:?}");
        assert!((area(&got) - 15.0).abs() < 1e-12);
    }

    #[test]
    fn covered_and_untouched_faces() {
        let f = rect(0.0, 0.0, 1.0, 1.0);
        // Sharing an edge only, and covering exactly.
        let beside = difference(&f, &[rect(1.0, 0.0, 2.0, 1.0)], 1e-9).unwrap();
        assert_eq!(beside, vec![vec![f.clone()]]);
        assert!(difference(&f, &[rect(0.0, 0.0, 1.0, 1.0)], 1e-9)
            .unwrap()
            .is_empty());
        // Covered by two that meet in the middle.
        let two = [rect(-1.0, -1.0, 0.5, 2.0), rect(0.5, -1.0, 2.0, 2.0)];
        assert!(difference(&f, &two, 1e-9).unwrap().is_empty());
    }

    #[test]
    fn a_band_across_splits_the_face_in_two() {
        let got = difference(
            &rect(0.0, 0.0, 3.0, 1.0),
            &[rect(1.0, -1.0, 2.0, 2.0)],
            1e-9,
        )
        .unwrap();
        assert_eq!(got.len(), 2, "{got:?}");
        assert!((area(&got) - 2.0).abs() < 1e-12);
    }

    /// Several occluders cutting the same face leave T-junctions between the pieces;
    /// the merge still finds one outline (a staircase), with no corner on a straight run.
    #[test]
    fn staircase_of_occluders_merges_into_one_outline() {
        let clips = [
            rect(0.5, 0.5, 5.0, 5.0),
            rect(1.5, 0.25, 5.0, 5.0),
            rect(2.5, 0.1, 5.0, 5.0),
        ];
        let got = difference(&rect(0.0, 0.0, 3.0, 1.0), &clips, 1e-9).unwrap();
        assert_eq!(got.len(), 1, "{got:?}");
        assert_eq!(got[0].len(), 1, "{got:?}");
        // Hidden: x ∈ [0.5, 1.5] above 0.5, [1.5, 2.5] above 0.25, [2.5, 3] above 0.1.
        let hidden = 1.0 * 0.5 + 1.0 * 0.75 + 0.5 * 0.9;
        assert!(
            (area(&got) - (3.0 - hidden)).abs() < 1e-12,
            "{}",
            area(&got)
        );
        assert_eq!(got[0][0].len(), 10, "{got:?}");
    }

    /// Rings that only look convex corner by corner: a reflex corner hidden behind a
    /// corner closer than the tolerance (or a repeated one), a slit that turns back on
    /// itself, a pentagram that turns one way but goes round twice.
    #[test]
    fn rings_that_only_look_convex_are_refused() {
        let hidden = vec![
            [0.0, 0.0],
            [2.0, 0.0],
            [2.0, 1.0],
            [1.0 + 1e-10, 1.0],
            [1.0, 1.0],
            [1.0, 2.0],
            [0.0, 2.0],
        ];
        let mut repeated = hidden.clone();
        repeated[3] = [1.0, 1.0];
        let slit = vec![
            [0.0, 0.0],
            [4.0, 0.0],
            [4.0, 4.0],
            [2.0, 4.0],
            [2.0, 1.0],
            [2.0, 4.0],
            [0.0, 4.0],
        ];
        let star: Contour = (0..5)
            .map(|k| {
                let a = k as f64 * 4.0 * std::f64::consts::PI / 5.0;
                [a.cos(), a.sin()]
            })
            .collect();
        for ring in [&hidden, &repeated, &slit, &star] {
            assert!(!is_convex(ring, 1e-9), "{ring:?}");
        }
        // As a face, the hidden corner must not keep the occluder out.
        let got = difference(&hidden, &[rect(1.5, 0.5, 3.0, 3.0)], 1e-9);
        assert!(got.is_none(), "{got:?}");
        // As occluders they go to the general boolean too.
        let square = rect(0.0, 0.0, 3.0, 3.0);
        assert!(difference(&square, std::slice::from_ref(&hidden), 1e-9).is_none());
        assert!(difference(&rect(2.5, 1.5, 3.5, 3.5), &[slit], 1e-9).is_none());
        // Straight runs stay convex.
        let run = vec![[0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]];
        assert!(is_convex(&run, 1e-9));
    }

    #[test]
    fn not_convex_is_left_to_the_general_boolean() {
        let l = l_shape();
        assert!(difference(&rect(0.0, 0.0, 3.0, 3.0), std::slice::from_ref(&l), 1e-9).is_none());
        assert!(difference(&l, &[rect(0.5, 0.5, 3.0, 3.0)], 1e-9).is_none());
        let mut hole = rect(1.0, 1.0, 2.0, 2.0);
        hole.reverse();
        assert!(difference(&rect(0.0, 0.0, 3.0, 3.0), &[hole.clone()], 1e-9).is_none());
        // An occluder with a hole where the face is: seen even after the outer ring
        // alone would have hidden the face.
        let outer = rect(0.0, 0.0, 3.0, 3.0);
        assert!(difference(&rect(1.0, 1.0, 2.0, 2.0), &[outer, hole], 1e-9).is_none());
    }

    /// Whether `p` is in the region of the shapes under the non-zero rule.
    fn covered(shapes: &[Vec<Contour>], p: [f64; 2]) -> bool {
        let winding: i32 = shapes
            .iter()
            .flatten()
            .map(|c| {
                let sign = if signed_area(c) > 0.0 { 1 } else { -1 };
                if contains(c, p) {
                    sign
                } else {
                    0
                }
            })
            .sum();
        winding != 0
    }

    /// Random convex faces and occluders on a coarse grid, so that edges coincide, corners
    /// meet edges and occluders share sides as the faces of a model do: wherever the
    /// method answers, every probe point is visible in its result exactly when it is in
    /// the face and in no occluder (away from the boundaries), and the area is the general
    /// boolean's.
    #[test]
    fn cuts_agree_with_the_general_boolean() {
        use i_overlay::core::fill_rule::FillRule;
        use i_overlay::core::overlay_rule::OverlayRule;
        use i_overlay::float::single::SingleFloatOverlay;
        let mut rng = clipflip_geom::Rng::new(7);
        let grid = |rng: &mut clipflip_geom::Rng| (rng.below(9) as f64) * 0.5;
        let convex = |rng: &mut clipflip_geom::Rng| -> Contour {
            loop {
                let pts: Vec<[f64; 2]> = (0..3 + rng.below(4))
                    .map(|_| [grid(rng), grid(rng)])
                    .collect();
                let mut hull = pts.clone();
                hull.sort_by(|a, b| a.partial_cmp(b).unwrap());
                hull.dedup();
                // Monotone chain.
                let cross = |o: [f64; 2], a: [f64; 2], b: [f64; 2]| {
                    (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
                };
                let mut h: Vec<[f64; 2]> = Vec::new();
                for pass in 0..2 {
                    let start = h.len();
                    let it: Vec<[f64; 2]> = if pass == 0 {
                        hull.clone()
                    } else {
                        hull.iter().rev().copied().collect()
                    };
                    for p in it {
                        while h.len() >= start + 2
                            && cross(h[h.len() - 2], h[h.len() - 1], p) <= 0.0
                        {
                            h.pop();
                        }
                        h.push(p);
                    }
                    h.pop();
                }
                if h.len() >= 3 && signed_area(&h) > 0.1 {
                    return h;
                }
            }
        };
        let (mut answered, mut probes) = (0, 0);
        for case in 0..400 {
            let face = convex(&mut rng);
            let clips: Vec<Contour> = (0..1 + rng.below(4)).map(|_| convex(&mut rng)).collect();
            let Some(got) = difference(&face, &clips, 1e-9) else {
                continue;
            };
            answered += 1;
            let want = face.overlay(&clips, OverlayRule::Difference, FillRule::NonZero);
            let want_area: f64 = want.iter().flatten().map(|c| signed_area(c)).sum();
            // i_overlay snaps to its own integer grid: equal to about 1e-9.
            assert!(
                (area(&got) - want_area).abs() < 1e-7,
                "case {case}: {} vs {want_area}\nface {face:?}\nclips {clips:?}\ngot {got:?}",
                area(&got)
            );
            for _ in 0..200 {
                // Off the grid's lines, so no probe lies on a boundary.
                let p = [grid(&mut rng) + 0.123_456, grid(&mut rng) + 0.234_567];
                let visible = contains(&face, p) && !clips.iter().any(|c| contains(c, p));
                assert_eq!(covered(&got, p), visible, "case {case} at {p:?}: {got:?}");
                probes += 1;
            }
            // Outer rings positive, holes negative and inside their outer ring.
            for shape in &got {
                assert!(signed_area(&shape[0]) > 0.0);
                for hole in &shape[1..] {
                    assert!(signed_area(hole) < 0.0 && contains(&shape[0], hole[0]));
                }
            }
        }
        assert!(
            answered > 300,
            "answered {answered} of 400 ({probes} probes)"
        );
    }
}
