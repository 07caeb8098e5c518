//! Naming the constraints of an infeasible structure.
//!
//! The constraints of the instances involved are posed as a feasibility problem with one
//! row per user-visible constraint (each group equality, each lock, each order pair, each
//! least thickness). Clarabel then returns a Farkas certificate: non-negative weights on
//! the rows whose weighted sum is a contradiction `0 ≤ −1`. The rows with weight are a set
//! of constraints that cannot hold together, and they are what the error lists, in the
//! user's words (part labels where given) and as structured [`Conflict`]s.

use crate::problem::Problem;
use crate::qp::{Qp, QpResult};
use crate::{Conflict, Error};

/// The error for the infeasible component made of `members`.
pub(crate) fn explain(p: &Problem, members: &[usize]) -> Error {
    let inside = |i: usize| members.contains(&i);
    let mut qp = Qp::default();
    let zv: Vec<usize> = (0..p.inst.len()).map(|_| qp.var(0.0, 0.0)).collect();
    let dv: Vec<usize> = (0..p.inst.len()).map(|_| qp.var(0.0, 0.0)).collect();
    let mut eq_rows: Vec<Conflict> = Vec::new();
    let mut le_rows: Vec<Conflict> = Vec::new();
    let item = |kind: &str, key: Option<String>, inst: &[usize], text: String| {
        let mut parts: Vec<String> = Vec::new();
        for &i in inst {
            if !parts.contains(&p.inst[i].part) {
                parts.push(p.inst[i].part.clone());
            }
        }
        Conflict {
            kind: kind.to_string(),
            key,
            instances: inst.iter().map(|&i| p.inst[i].id.clone()).collect(),
            parts,
            text,
        }
    };
    let names = |g: &[usize]| {
        let n: Vec<&str> = g.iter().map(|&i| p.inst[i].name.as_str()).collect();
        match n.split_last() {
            Some((last, rest)) if !rest.is_empty() => format!("{} and {last}", rest.join(", ")),
            _ => n.join(""),
        }
    };
    for (groups, vars, kind, what) in [
        (&p.z_groups, &zv, "same_depth", "same depth"),
        (&p.d_groups, &dv, "same_thickness", "same thickness"),
    ] {
        for (key, g) in groups {
            if !g.iter().any(|&i| inside(i)) {
                continue;
            }
            let c = item(
                kind,
                Some(key.clone()),
                g,
                format!("{what} of {} ({key})", names(g)),
            );
            for w in g.windows(2) {
                qp.eq(vec![(vars[w[0]], 1.0), (vars[w[1]], -1.0)], 0.0);
                eq_rows.push(c.clone());
            }
        }
    }
    let unit = p.length;
    for &i in members {
        let s = &p.inst[i];
        if let Some(v) = p.zc[s.zc].lock {
            if s.lock_z {
                qp.eq(vec![(zv[i], 1.0)], v);
                let value = fmt(p.origin + unit * v);
                eq_rows.push(item(
                    "depth_lock",
                    Some(format!("parts.{}.depth", s.id)),
                    &[i],
                    format!("the depth of {} locked at {value}", s.name),
                ));
            }
        }
        if let Some(v) = p.dc[s.dc].lock {
            if s.lock_d {
                qp.eq(vec![(dv[i], 1.0)], v);
                let value = fmt(unit * v);
                eq_rows.push(item(
                    "thickness_lock",
                    Some(format!("parts.{}.thickness", s.id)),
                    &[i],
                    format!("the thickness of {} locked at {value}", s.name),
                ));
            }
        }
        if p.dc[s.dc].lock.is_some() {
            continue; // a locked thickness is its own bound
        }
        qp.le(vec![(dv[i], -1.0)], -p.d_min);
        le_rows.push(item(
            "least_thickness",
            None,
            &[i],
            format!(
                "the least thickness of {} ({})",
                s.name,
                fmt(unit * p.d_min)
            ),
        ));
    }
    for o in &p.order {
        if inside(o.front) || inside(o.back) {
            // f_back − f_front ≤ −margin
            qp.le(
                vec![
                    (zv[o.back], 1.0),
                    (dv[o.back], 0.5),
                    (zv[o.front], -1.0),
                    (dv[o.front], -0.5),
                ],
                -o.margin,
            );
            le_rows.push(item(
                o.kind,
                o.key.clone(),
                &[o.front, o.back],
                o.label.clone(),
            ));
        }
    }
    let rows: Vec<Conflict> = eq_rows.into_iter().chain(le_rows).collect();
    let mut conflict: Vec<Conflict> = match qp.solve() {
        QpResult::Infeasible(y) => {
            let top = y.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            rows.iter()
                .zip(&y)
                .filter(|(_, v)| v.abs() > 1e-6 * top)
                .map(|(c, _)| c.clone())
                .collect()
        }
        _ => Vec::new(),
    };
    if conflict.is_empty() {
        conflict = rows;
    }
    let mut seen = std::collections::HashSet::new();
    conflict.retain(|c| seen.insert(c.text.clone()));
    Error::Infeasible {
        conflict: conflict.iter().map(|c| c.text.clone()).collect(),
        constraints: conflict,
    }
}

fn fmt(v: f64) -> String {
    let r = (v * 1e4).round() / 1e4;
    format!("{r}")
}
