//! Naming the constraints of an infeasible structure.
//!
//! The constraints of the instances involved are posed as a feasibility problem with one
//! row per user-visible constraint (each group equality, each lock, each order pair, each
//! least thickness). Clarabel then returns a Farkas certificate: non-negative weights on
//! the rows whose weighted sum is a contradiction `0 ≤ −1`. The rows with weight are a set
//! of constraints that cannot hold together, and they are what the error lists.

use crate::problem::Problem;
use crate::qp::{Qp, QpResult};
use crate::Error;

/// The error for the infeasible component made of `members`.
pub(crate) fn explain(p: &Problem, members: &[usize]) -> Error {
    let inside = |i: usize| members.contains(&i);
    let mut qp = Qp::default();
    let zv: Vec<usize> = (0..p.inst.len()).map(|_| qp.var(0.0, 0.0)).collect();
    let dv: Vec<usize> = (0..p.inst.len()).map(|_| qp.var(0.0, 0.0)).collect();
    let mut eq_labels = Vec::new();
    let mut le_labels = Vec::new();
    for (groups, vars) in [(&p.z_groups, &zv), (&p.d_groups, &dv)] {
        for (key, g) in groups {
            if !g.iter().any(|&i| inside(i)) {
                continue;
            }
            for w in g.windows(2) {
                qp.eq(vec![(vars[w[0]], 1.0), (vars[w[1]], -1.0)], 0.0);
                eq_labels.push(key.clone());
            }
        }
    }
    let unit = p.length;
    for &i in members {
        let s = &p.inst[i];
        if let Some(v) = p.zc[s.zc].lock {
            if structure_lock(p, i, true) {
                qp.eq(vec![(zv[i], 1.0)], v);
                eq_labels.push(format!(
                    "parts.{}.depth = {} (lock)",
                    s.id,
                    fmt(p.origin + unit * v)
                ));
            }
        }
        if let Some(v) = p.dc[s.dc].lock {
            if structure_lock(p, i, false) {
                qp.eq(vec![(dv[i], 1.0)], v);
                eq_labels.push(format!(
                    "parts.{}.thickness = {} (lock)",
                    s.id,
                    fmt(unit * v)
                ));
            }
        }
        if p.dc[s.dc].lock.is_some() {
            continue; // a locked thickness is its own bound
        }
        qp.le(vec![(dv[i], -1.0)], -p.d_min);
        le_labels.push(format!(
            "least thickness of {} ({})",
            s.id,
            fmt(unit * p.d_min)
        ));
    }
    for o in &p.order {
        if inside(o.front) || inside(o.back) {
            // f_back − f_front ≤ −ε
            qp.le(
                vec![
                    (zv[o.back], 1.0),
                    (dv[o.back], 0.5),
                    (zv[o.front], -1.0),
                    (dv[o.front], -0.5),
                ],
                -o.margin,
            );
            le_labels.push(o.label.clone());
        }
    }
    let labels: Vec<String> = eq_labels.into_iter().chain(le_labels).collect();
    let mut conflict: Vec<String> = match qp.solve() {
        QpResult::Infeasible(y) => {
            let top = y.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            labels
                .iter()
                .zip(&y)
                .filter(|(_, v)| v.abs() > 1e-6 * top)
                .map(|(l, _)| l.clone())
                .collect()
        }
        _ => Vec::new(),
    };
    if conflict.is_empty() {
        conflict = labels;
    }
    conflict.dedup();
    let mut seen = std::collections::HashSet::new();
    conflict.retain(|l| seen.insert(l.clone()));
    Error::Infeasible { conflict }
}

/// Whether instance `i` itself carries the lock of its class (a lock reaches the other
/// members through the group, which is named separately).
fn structure_lock(p: &Problem, i: usize, depth: bool) -> bool {
    if depth {
        p.inst[i].lock_z
    } else {
        p.inst[i].lock_d
    }
}

fn fmt(v: f64) -> String {
    let r = (v * 1e4).round() / 1e4;
    format!("{r}")
}
