//! The paper's solver (Shen et al., ClipFlip, §4), kept for comparison.
//!
//! As the paper describes it: for every instance, the oriented bounding box of its point
//! set by principal component analysis; the candidate thicknesses are the box's three side
//! lengths, and `d` starts at the candidate of least cost with `z` at the point set's
//! centroid. Then the constraints are resolved one at a time: each same-depth group, then
//! each same-thickness group, takes the member value that raises the cost least; each
//! violated order pair is repaired by moving whichever side (its whole depth class, or, when
//! both sides share a depth, a thickness) raises the cost least.
//!
//! Where this differs from the paper, on purpose: the paper orders depth *centres*; here,
//! as in the exact solver, order pairs are "front face of a ≥ front face of b + ε", so both
//! solvers solve the same problem and their costs compare. The paper resolves each
//! constraint once; a later repair can break an earlier one, so the repairs repeat until
//! every pair holds (at most 50 passes), and if one still fails (locks and groups can
//! leave no single move), the layout is projected onto the constraints (least squares, by
//! Clarabel), so that the greedy layout, too, always satisfies the structure.

use nalgebra::{Matrix3, SymmetricEigen, Vector3};

use crate::problem::Problem;
use crate::qp::{Qp, QpResult};
use crate::Error;

pub(crate) fn solve(p: &Problem) -> Result<(Vec<f64>, Vec<f64>), Error> {
    let n = p.inst.len();
    let mut z = vec![0.0; n];
    let mut d = vec![0.0; n];
    for (i, s) in p.inst.iter().enumerate() {
        if s.depths.is_empty() {
            z[i] = s.target;
            d[i] = s.shape_d;
            continue;
        }
        z[i] = s.depths.mean();
        let sides = obb_sides(&s.points);
        d[i] = sides
            .into_iter()
            .map(|c| c.max(p.d_min))
            .min_by(|&a, &b| cost(p, i, z[i], a).total_cmp(&cost(p, i, z[i], b)))
            .unwrap_or(p.d_min);
    }
    for (i, s) in p.inst.iter().enumerate() {
        if let Some(v) = p.zc[s.zc].lock {
            z[i] = v;
        }
        if let Some(v) = p.dc[s.dc].lock {
            d[i] = v;
        }
    }
    // Same depth, then same thickness: the member value of least total cost.
    for (classes, is_z) in [(&p.zc, true), (&p.dc, false)] {
        for c in classes
            .iter()
            .filter(|c| c.members.len() > 1 && c.lock.is_none())
        {
            let pick = c
                .members
                .iter()
                .map(|&m| if is_z { z[m] } else { d[m] })
                .min_by(|&a, &b| {
                    let total = |v: f64| -> f64 {
                        c.members
                            .iter()
                            .map(|&m| {
                                if is_z {
                                    cost(p, m, v, d[m])
                                } else {
                                    cost(p, m, z[m], v)
                                }
                            })
                            .sum()
                    };
                    total(a).total_cmp(&total(b))
                })
                .expect("a group has members");
            for &m in &c.members {
                if is_z {
                    z[m] = pick;
                } else {
                    d[m] = pick;
                }
            }
        }
    }
    // Order pairs, one at a time.
    let front = |z: &[f64], d: &[f64], i: usize| z[i] + 0.5 * d[i];
    for _pass in 0..50 {
        let mut changed = false;
        for o in &p.order {
            let gap = front(&z, &d, o.back) + o.margin - front(&z, &d, o.front);
            if gap <= 1e-12 {
                continue;
            }
            let gap = gap * (1.0 + 1e-9) + 1e-12;
            // Candidate moves: (raise in cost, apply).
            let mut best: Option<(f64, Move)> = None;
            let mut consider = |mv: Move, z: &[f64], d: &[f64]| {
                let (zz, dd) = mv.apply(p, z, d);
                let members = mv.members(p);
                let delta: f64 = members
                    .iter()
                    .map(|&m| cost(p, m, zz[m], dd[m]) - cost(p, m, z[m], d[m]))
                    .sum();
                if best.as_ref().is_none_or(|(b, _)| delta < *b) {
                    best = Some((delta, mv));
                }
            };
            let (za, zb) = (p.inst[o.front].zc, p.inst[o.back].zc);
            let (da, db) = (p.inst[o.front].dc, p.inst[o.back].dc);
            if za != zb {
                if p.zc[za].lock.is_none() {
                    consider(Move::Depth(za, gap), &z, &d);
                }
                if p.zc[zb].lock.is_none() {
                    consider(Move::Depth(zb, -gap), &z, &d);
                }
            }
            if da != db {
                if p.dc[da].lock.is_none() {
                    consider(Move::Thickness(da, 2.0 * gap), &z, &d);
                }
                if p.dc[db].lock.is_none() && d[o.back] - 2.0 * gap >= p.d_min {
                    consider(Move::Thickness(db, -2.0 * gap), &z, &d);
                }
            }
            if let Some((_, mv)) = best {
                let (zz, dd) = mv.apply(p, &z, &d);
                z = zz;
                d = dd;
                changed = true;
            }
        }
        if !changed {
            break;
        }
    }
    if p.violated(&z, &d, 1e-9).is_empty() {
        Ok((z, d))
    } else {
        project(p, &z, &d)
    }
}

/// One repair move of an order pair.
#[derive(Clone, Copy, Debug)]
enum Move {
    /// Shift a depth class by this much.
    Depth(usize, f64),
    /// Thicken a thickness class by this much.
    Thickness(usize, f64),
}

impl Move {
    fn members<'a>(&self, p: &'a Problem) -> &'a [usize] {
        match *self {
            Move::Depth(c, _) => &p.zc[c].members,
            Move::Thickness(c, _) => &p.dc[c].members,
        }
    }

    fn apply(&self, p: &Problem, z: &[f64], d: &[f64]) -> (Vec<f64>, Vec<f64>) {
        let (mut z, mut d) = (z.to_vec(), d.to_vec());
        match *self {
            Move::Depth(c, by) => p.zc[c].members.iter().for_each(|&m| z[m] += by),
            Move::Thickness(c, by) => p.dc[c].members.iter().for_each(|&m| d[m] += by),
        }
        (z, d)
    }
}

/// One instance's share of the cost.
fn cost(p: &Problem, i: usize, z: f64, d: f64) -> f64 {
    let s = &p.inst[i];
    let mut e = p.w.cover * (s.depths.front_cost(z + 0.5 * d) + s.depths.back_cost(z - 0.5 * d))
        + p.w.alpha * d * d;
    if p.prior_on(i) {
        e += crate::cost::PRIOR_WEIGHT * (z - s.target).powi(2);
    }
    e
}

/// The side lengths of the PCA-oriented bounding box of some points.
pub(crate) fn obb_sides(points: &[[f64; 3]]) -> [f64; 3] {
    let n = points.len() as f64;
    let mean = points
        .iter()
        .fold(Vector3::zeros(), |m, p| m + Vector3::from(*p))
        / n;
    let mut cov = Matrix3::zeros();
    for p in points {
        let q = Vector3::from(*p) - mean;
        cov += q * q.transpose();
    }
    let eig = SymmetricEigen::new(cov / n);
    // nalgebra leaves the eigenvalues unsorted; sort the axes by decreasing variance.
    let mut order = [0usize, 1, 2];
    order.sort_by(|&a, &b| eig.eigenvalues[b].total_cmp(&eig.eigenvalues[a]));
    let mut sides = [0.0; 3];
    for (k, &a) in order.iter().enumerate() {
        let axis = eig.eigenvectors.column(a);
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for p in points {
            let t = axis.dot(&Vector3::from(*p));
            lo = lo.min(t);
            hi = hi.max(t);
        }
        sides[k] = (hi - lo).max(0.0);
    }
    sides
}

/// The nearest layout (least squares) that satisfies every constraint.
fn project(p: &Problem, z0: &[f64], d0: &[f64]) -> Result<(Vec<f64>, Vec<f64>), Error> {
    let n = p.inst.len();
    let mut qp = Qp::default();
    let zv: Vec<usize> = (0..n).map(|i| qp.var(2.0, -2.0 * z0[i])).collect();
    let dv: Vec<usize> = (0..n).map(|i| qp.var(2.0, -2.0 * d0[i])).collect();
    for (classes, vars) in [(&p.zc, &zv), (&p.dc, &dv)] {
        for c in classes {
            for w in c.members.windows(2) {
                qp.eq(vec![(vars[w[0]], 1.0), (vars[w[1]], -1.0)], 0.0);
            }
            if let Some(v) = c.lock {
                qp.eq(vec![(vars[c.members[0]], 1.0)], v);
            }
        }
    }
    for &v in &dv {
        qp.le(vec![(v, -1.0)], -p.d_min);
    }
    for o in &p.order {
        qp.le(
            vec![
                (zv[o.back], 1.0),
                (dv[o.back], 0.5),
                (zv[o.front], -1.0),
                (dv[o.front], -0.5),
            ],
            -o.margin,
        );
    }
    match qp.solve() {
        QpResult::Solved(x) => {
            let z: Vec<f64> = (0..n).map(|i| x[zv[i]]).collect();
            let mut d: Vec<f64> = (0..n).map(|i| x[dv[i]]).collect();
            // Locked values exactly as given.
            for (i, s) in p.inst.iter().enumerate() {
                if let Some(v) = p.dc[s.dc].lock {
                    d[i] = v;
                }
            }
            Ok((z, d))
        }
        QpResult::Infeasible(_) => {
            let all: Vec<usize> = (0..n).collect();
            Err(crate::conflict::explain(p, &all))
        }
        QpResult::Failed(e) => Err(Error::Solver(e)),
    }
}
