//! The exact solver: the global optimum of the convex problem of one attribution.
//!
//! Variables are the free depth and thickness classes (a lone instance, or a
//! `same_depth` / `same_thickness` group; locked classes are constants), so the equality
//! constraints hold exactly by construction. What remains is convex: per instance a
//! convex piecewise-linear function of its front face and one of its back face (see
//! [`Depths`](crate::depths)), `ω d²`, and linear inequalities (order pairs on front faces,
//! `d ≥ d_min`).
//!
//! Three facts make it fast and keep it exact:
//! 1. *Lazy order pairs.* The problem is first solved with no order pair; pairs the answer
//!    violates join a working set and it is solved again. The final answer is optimal for a
//!    relaxation and feasible for the full problem, so it is optimal for the full problem.
//! 2. *Components.* With the working pairs, instances fall into independent components.
//!    A component of one instance is solved in closed form ([`crate::single`]).
//! 3. *Few pieces.* Larger components go to Clarabel (an interior-point conic solver) with
//!    each face's function replaced by the maximum of a few of its lines, chosen around the
//!    face's expected position at geometrically growing rank offsets. Every line is a lower
//!    bound of the function, so this model is a lower bound of the cost everywhere; when
//!    its minimiser has, on every face, the model equal to the function, that minimiser is
//!    the minimiser of the true cost (for any `x`: `E(x) ≥ M(x) ≥ M(x*) = E(x*)`). Where a
//!    face disagrees, the lines around its new position are added and the model is solved
//!    again; this ends because every face has finitely many lines.
//!
//! The answer is exact up to Clarabel's tolerances (relative 1e-8). Infeasible structures
//! (only locks and groups can make them) are reported with the constraints of a Farkas
//! certificate of infeasibility ([`crate::conflict`]). Instances with no samples whose
//! thickness came from their shape get it freed and the component is solved again before
//! anything is reported: a guide that misses a part never makes the solve fail.

use crate::problem::Problem;
use crate::qp::{Qp, QpResult};
use crate::single::{best_d_given_front, best_d_given_z, best_free, best_z_given_d, golden};
use crate::Error;

/// What a class's value is during the solve.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Value {
    Fixed(f64),
    /// Index of the component node.
    Free(usize),
}

/// `coefs · x + k`.
#[derive(Clone, Copy, Debug)]
struct Lin {
    z: Value,
    d: Value,
    /// `±½`: front or back face.
    half: f64,
}

impl Lin {
    fn eval(&self, x: &[f64]) -> f64 {
        let v = |v: Value| match v {
            Value::Fixed(c) => c,
            Value::Free(i) => x[i],
        };
        v(self.z) + self.half * v(self.d)
    }
}

/// Solves `p`, returning normalised `(z, d)` of every instance.
pub(crate) fn solve(p: &Problem) -> Result<(Vec<f64>, Vec<f64>), Error> {
    // A thickness class with no samples and no lock is fixed at its shape thickness,
    // until a conflict frees it.
    let mut shape_fixed: Vec<bool> =
        p.dc.iter()
            .map(|c| !c.observed && c.lock.is_none())
            .collect();
    let mut working = vec![false; p.order.len()];
    let start = initial(p);
    // Components that did not change between lazy rounds are not solved again.
    let mut cache = Cache::new();
    loop {
        match relaxation(p, &working, &shape_fixed, &start, &mut cache)? {
            Ok((z, d)) => {
                // Only pairs not yet in the working set count: a working pair is met up
                // to Clarabel's tolerance (1e-8), which may exceed the 1e-9 test, and
                // adding it again would change nothing and loop forever (found by the
                // property tests: a scene whose solve never returned).
                let fresh: Vec<usize> = p
                    .violated(&z, &d, 1e-9)
                    .into_iter()
                    .filter(|&k| !working[k])
                    .collect();
                if fresh.is_empty() {
                    return Ok((z, d));
                }
                for k in fresh {
                    working[k] = true;
                }
            }
            Err(members) => {
                let mut freed = false;
                cache.clear();
                for &i in &members {
                    let c = p.inst[i].dc;
                    if shape_fixed[c] {
                        shape_fixed[c] = false;
                        freed = true;
                    }
                }
                if !freed {
                    return Err(crate::conflict::explain(p, &members));
                }
            }
        }
    }
}

/// Each instance's lone optimum: where the model's lines are first centred.
fn initial(p: &Problem) -> Vec<(f64, f64)> {
    p.inst
        .iter()
        .map(|s| {
            if s.depths.is_empty() {
                (s.target, s.shape_d)
            } else {
                best_free(&s.depths, p.w.cover, p.w.alpha, p.d_min)
            }
        })
        .collect()
}

/// Solves the problem with only the `working` order pairs. `Err(members)` when a
/// component (its instances listed) is infeasible.
/// Solved components by (members, working pairs): the values of their nodes.
type Cache = std::collections::HashMap<(Vec<usize>, Vec<usize>), Vec<(usize, f64)>>;

/// `(z, d)` of every instance, or the members of an infeasible component.
type Relaxed = Result<(Vec<f64>, Vec<f64>), Vec<usize>>;

fn relaxation(
    p: &Problem,
    working: &[bool],
    shape_fixed: &[bool],
    start: &[(f64, f64)],
    cache: &mut Cache,
) -> Result<Relaxed, Error> {
    let nz = p.zc.len();
    let nd = p.dc.len();
    // Node of a class, or its fixed value.
    let zval = |c: usize| match p.zc[c].lock {
        Some(v) => Value::Fixed(v),
        None => Value::Free(c),
    };
    let dval = |c: usize| match p.dc[c].lock {
        Some(v) => Value::Fixed(v),
        None if shape_fixed[c] => Value::Fixed(p.shape_thickness(c)),
        None => Value::Free(nz + c),
    };
    let mut uf: Vec<usize> = (0..nz + nd).collect();
    fn root(p: &mut [usize], mut i: usize) -> usize {
        while p[i] != i {
            p[i] = p[p[i]];
            i = p[i];
        }
        i
    }
    let nodes = |i: usize| -> Vec<usize> {
        let s = &p.inst[i];
        [zval(s.zc), dval(s.dc)]
            .into_iter()
            .filter_map(|v| match v {
                Value::Free(n) => Some(n),
                Value::Fixed(_) => None,
            })
            .collect()
    };
    let join = |uf: &mut Vec<usize>, ns: &[usize]| {
        for w in ns.windows(2) {
            let (a, b) = (root(uf, w[0]), root(uf, w[1]));
            if a != b {
                uf[a.max(b)] = a.min(b);
            }
        }
    };
    for i in 0..p.inst.len() {
        join(&mut uf, &nodes(i));
    }
    for (k, o) in p.order.iter().enumerate() {
        if working[k] {
            let mut ns = nodes(o.front);
            ns.extend(nodes(o.back));
            join(&mut uf, &ns);
        }
    }
    // Group instances and working pairs by component.
    let mut comp_of_root = vec![usize::MAX; nz + nd];
    let mut comps: Vec<(Vec<usize>, Vec<usize>)> = Vec::new();
    for i in 0..p.inst.len() {
        if let Some(&n) = nodes(i).first() {
            let r = root(&mut uf, n);
            if comp_of_root[r] == usize::MAX {
                comp_of_root[r] = comps.len();
                comps.push((Vec::new(), Vec::new()));
            }
            comps[comp_of_root[r]].0.push(i);
        }
    }
    for (k, o) in p.order.iter().enumerate() {
        if !working[k] {
            continue;
        }
        let n = nodes(o.front).first().or(nodes(o.back).first()).copied();
        match n {
            Some(n) => {
                let r = root(&mut uf, n);
                comps[comp_of_root[r]].1.push(k);
            }
            None => {
                // Both fully fixed: feasible only if it already holds.
                let f = |i: usize| {
                    let s = &p.inst[i];
                    let (Value::Fixed(z), Value::Fixed(d)) = (zval(s.zc), dval(s.dc)) else {
                        unreachable!("an instance with no free class");
                    };
                    z + 0.5 * d
                };
                if f(o.front) < f(o.back) + o.margin - 1e-9 {
                    return Ok(Err(vec![o.front, o.back]));
                }
            }
        }
    }
    // Values: every node's value once solved.
    let mut x = vec![f64::NAN; nz + nd];
    for (members, pairs) in &comps {
        let key = (members.clone(), pairs.clone());
        if let Some(values) = cache.get(&key) {
            for &(n, v) in values {
                x[n] = v;
            }
            continue;
        }
        let solved = if members.len() == 1 && pairs.is_empty() {
            let i = members[0];
            lone(p, i, zval(p.inst[i].zc), dval(p.inst[i].dc), &mut x);
            true
        } else if nested(p, members, pairs, &zval, &dval, &mut x) {
            true
        } else {
            component(p, members, pairs, &zval, &dval, start, &mut x)?
        };
        if solved {
            let mut values: Vec<(usize, f64)> = Vec::new();
            for &i in members {
                for n in nodes(i) {
                    values.push((n, x[n]));
                }
            }
            cache.insert(key, values);
        }
        if !solved {
            return Ok(Err(members.clone()));
        }
    }
    let value = |v: Value| match v {
        Value::Fixed(c) => c,
        Value::Free(n) => x[n],
    };
    let z = p.inst.iter().map(|s| value(zval(s.zc))).collect();
    let d = p.inst.iter().map(|s| value(dval(s.dc))).collect();
    Ok(Ok((z, d)))
}

/// An instance alone in its component: closed forms.
fn lone(p: &Problem, i: usize, z: Value, d: Value, x: &mut [f64]) {
    let s = &p.inst[i];
    let (c, a, dmin) = (p.w.cover, p.w.alpha, p.d_min);
    match (z, d) {
        (Value::Free(zn), Value::Free(dn)) => {
            let (zz, dd) = if s.depths.is_empty() {
                (s.target, dmin)
            } else {
                best_free(&s.depths, c, a, dmin)
            };
            x[zn] = zz;
            x[dn] = dd;
        }
        (Value::Free(zn), Value::Fixed(dd)) => {
            x[zn] = if s.depths.is_empty() {
                s.target
            } else {
                best_z_given_d(&s.depths, dd)
            };
        }
        (Value::Fixed(zz), Value::Free(dn)) => {
            x[dn] = if s.depths.is_empty() {
                dmin
            } else {
                best_d_given_z(&s.depths, zz, c, a, dmin)
            };
        }
        (Value::Fixed(_), Value::Fixed(_)) => {}
    }
}

/// One instance's share of the cost at `(z, d)`.
fn inst_cost(p: &Problem, i: usize, z: f64, d: f64) -> f64 {
    let s = &p.inst[i];
    let mut e = p.w.cover * (s.depths.front_cost(z + 0.5 * d) + s.depths.back_cost(z - 0.5 * d))
        + p.w.alpha * d * d;
    if p.prior_on(i) {
        e += crate::cost::PRIOR_WEIGHT * (z - s.target).powi(2);
    }
    e
}

/// `[min, max]` of some values, grown by a hair so that rounding cannot leave the
/// minimiser outside. A sum of convex functions has its minimiser between theirs.
fn span(v: &[f64]) -> (f64, f64) {
    let lo = v.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let pad = 1e-9 * (1.0 + lo.abs().max(hi.abs()));
    (lo - pad, hi + pad)
}

/// Components coupled through one scalar, solved by nesting: with that scalar fixed, each
/// member's remaining variable has a closed form ([`crate::single`]), and the cost as a
/// function of the scalar is convex (a partial minimum of a convex function), so a
/// golden-section search finds its minimum to 1e-11 of the drawing size. The cases:
/// a depth class whose members have their own thicknesses; a thickness class whose
/// members have their own depths; two lone instances and one order pair. `false` for
/// any other component (Clarabel takes it).
fn nested(
    p: &Problem,
    members: &[usize],
    pairs: &[usize],
    zval: &dyn Fn(usize) -> Value,
    dval: &dyn Fn(usize) -> Value,
    x: &mut [f64],
) -> bool {
    let (c, a, dmin) = (p.w.cover, p.w.alpha, p.d_min);
    let zs: Vec<Value> = members.iter().map(|&i| zval(p.inst[i].zc)).collect();
    let ds: Vec<Value> = members.iter().map(|&i| dval(p.inst[i].dc)).collect();
    let own_z = |k: usize| {
        matches!(zs[k], Value::Fixed(_)) || p.zc[p.inst[members[k]].zc].members.len() == 1
    };
    let own_d = |k: usize| {
        matches!(ds[k], Value::Fixed(_)) || p.dc[p.inst[members[k]].dc].members.len() == 1
    };
    let n = members.len();
    if pairs.is_empty() {
        if let Value::Free(zn) = zs[0] {
            if zs.iter().all(|v| *v == zs[0]) && (0..n).all(own_d) {
                // One depth class; each member's thickness given z.
                let d_of = |k: usize, z: f64| match ds[k] {
                    Value::Fixed(d) => d,
                    Value::Free(_) if p.inst[members[k]].depths.is_empty() => dmin,
                    Value::Free(_) => best_d_given_z(&p.inst[members[k]].depths, z, c, a, dmin),
                };
                let h = |z: f64| -> f64 {
                    (0..n)
                        .map(|k| inst_cost(p, members[k], z, d_of(k, z)))
                        .sum()
                };
                // The sum's minimiser lies between the members' own minimisers.
                let own: Vec<f64> = (0..n)
                    .map(|k| {
                        let s = &p.inst[members[k]];
                        match ds[k] {
                            _ if s.depths.is_empty() => s.target,
                            Value::Fixed(d) => best_z_given_d(&s.depths, d),
                            Value::Free(_) => best_free(&s.depths, c, a, dmin).0,
                        }
                    })
                    .collect();
                let (lo, hi) = span(&own);
                let z = golden(lo, hi, h);
                x[zn] = z;
                for (k, v) in ds.iter().enumerate() {
                    if let Value::Free(dn) = *v {
                        x[dn] = d_of(k, z);
                    }
                }
                return true;
            }
        }
        if let Value::Free(dn) = ds[0] {
            if ds.iter().all(|v| *v == ds[0]) && (0..n).all(own_z) {
                // One thickness class; each member's depth given d.
                let z_of = |k: usize, d: f64| match zs[k] {
                    Value::Fixed(z) => z,
                    Value::Free(_) if p.inst[members[k]].depths.is_empty() => {
                        p.inst[members[k]].target
                    }
                    Value::Free(_) => best_z_given_d(&p.inst[members[k]].depths, d),
                };
                let h = |d: f64| -> f64 {
                    (0..n)
                        .map(|k| inst_cost(p, members[k], z_of(k, d), d))
                        .sum()
                };
                let own: Vec<f64> = (0..n)
                    .map(|k| {
                        let s = &p.inst[members[k]];
                        match zs[k] {
                            _ if s.depths.is_empty() => dmin,
                            Value::Fixed(z) => best_d_given_z(&s.depths, z, c, a, dmin),
                            Value::Free(_) => best_free(&s.depths, c, a, dmin).1,
                        }
                    })
                    .collect();
                let (lo, hi) = span(&own);
                let d = golden(lo.max(dmin), hi.max(dmin), h);
                x[dn] = d;
                for (k, v) in zs.iter().enumerate() {
                    if let Value::Free(zn) = *v {
                        x[zn] = z_of(k, d);
                    }
                }
                return true;
            }
        }
        return false;
    }
    if n != 2 || pairs.len() != 1 || !(0..2).all(|k| own_z(k) && own_d(k)) {
        return false;
    }
    let o = &p.order[pairs[0]];
    let (kf, kb) = if members[0] == o.front {
        (0, 1)
    } else {
        (1, 0)
    };
    let (Value::Free(zf), Value::Free(zb)) = (zs[kf], zs[kb]) else {
        return false;
    };
    if members.iter().any(|&i| p.inst[i].depths.is_empty()) {
        return false;
    }
    // Thickness of member k given its front face.
    let d_of = |k: usize, f: f64| match ds[k] {
        Value::Fixed(d) => d,
        Value::Free(_) => best_d_given_front(&p.inst[members[k]].depths, f, c, a, dmin),
    };
    // Each alone first: if the pair holds, that is the optimum.
    let alone = |k: usize| -> (f64, f64) {
        let dep = &p.inst[members[k]].depths;
        match ds[k] {
            Value::Fixed(d) => (best_z_given_d(dep, d), d),
            Value::Free(_) => best_free(dep, c, a, dmin),
        }
    };
    let (af, ab) = (alone(kf), alone(kb));
    let eps = o.margin;
    let (front, back) = if af.0 + 0.5 * af.1 >= ab.0 + 0.5 * ab.1 + eps {
        (af, ab)
    } else {
        // The pair binds: front(front) = front(back) + ε = t + ε.
        let cost_at = |k: usize, f: f64| {
            let d = d_of(k, f);
            inst_cost(p, members[k], f - 0.5 * d, d)
        };
        // Between where each would put it alone.
        let (lo, hi) = span(&[af.0 + 0.5 * af.1 - eps, ab.0 + 0.5 * ab.1]);
        let t = golden(lo, hi, |t| cost_at(kf, t + eps) + cost_at(kb, t));
        let (df, db) = (d_of(kf, t + eps), d_of(kb, t));
        ((t + eps - 0.5 * df, df), (t - 0.5 * db, db))
    };
    x[zf] = front.0;
    x[zb] = back.0;
    if let Value::Free(n) = ds[kf] {
        x[n] = front.1;
    }
    if let Value::Free(n) = ds[kb] {
        x[n] = back.1;
    }
    true
}

/// Rank offsets of the lines put in the model around a face's expected position.
const OFFSETS: [usize; 9] = [0, 1, 2, 4, 8, 16, 64, 256, 1024];

fn lines_around(j0: usize, n: usize, into: &mut Vec<usize>) {
    into.push(0);
    into.push(n);
    for o in OFFSETS {
        if j0 >= o {
            into.push(j0 - o);
        }
        if j0 + o <= n {
            into.push(j0 + o);
        }
    }
    into.sort_unstable();
    into.dedup();
}

/// Solves one component with Clarabel; `false` when it is infeasible.
fn component(
    p: &Problem,
    members: &[usize],
    pairs: &[usize],
    zval: &dyn Fn(usize) -> Value,
    dval: &dyn Fn(usize) -> Value,
    start: &[(f64, f64)],
    x: &mut [f64],
) -> Result<bool, Error> {
    let c = p.w.cover;
    // Faces with samples: (instance, front?, lines).
    struct Face {
        inst: usize,
        lin: Lin,
        front: bool,
        lines: Vec<usize>,
    }
    let mut faces: Vec<Face> = Vec::new();
    for &i in members {
        let s = &p.inst[i];
        if s.depths.is_empty() {
            continue;
        }
        let (z0, d0) = start[i];
        for front in [true, false] {
            let half = if front { 0.5 } else { -0.5 };
            let v = z0 + half * d0;
            let j0 = if front {
                s.depths.count_le(v)
            } else {
                s.depths.count_lt(v)
            };
            let mut lines = Vec::new();
            lines_around(j0, s.depths.len(), &mut lines);
            faces.push(Face {
                inst: i,
                lin: Lin {
                    z: zval(s.zc),
                    d: dval(s.dc),
                    half,
                },
                front,
                lines,
            });
        }
    }
    // Component nodes → QP variables.
    let mut nodes: Vec<usize> = Vec::new();
    for &i in members {
        for v in [zval(p.inst[i].zc), dval(p.inst[i].dc)] {
            if let Value::Free(n) = v {
                nodes.push(n);
            }
        }
    }
    nodes.sort_unstable();
    nodes.dedup();
    let nz = p.zc.len();
    for round in 0..60 {
        let mut qp = Qp::default();
        let mut var_of = std::collections::HashMap::new();
        for &n in &nodes {
            let (pp, q) = if n >= nz {
                // Thickness class: α d² per member.
                (2.0 * p.w.alpha * p.dc[n - nz].members.len() as f64, 0.0)
            } else if p.zc[n].observed {
                (0.0, 0.0)
            } else {
                // Unobserved depth: the prior pull to the members' targets.
                let m = &p.zc[n].members;
                let sum: f64 = m.iter().map(|&i| p.inst[i].target).sum();
                (
                    2.0 * crate::cost::PRIOR_WEIGHT * m.len() as f64,
                    -2.0 * crate::cost::PRIOR_WEIGHT * sum,
                )
            };
            var_of.insert(n, qp.var(pp, q));
        }
        // Linear form of a face in QP variables: (terms, constant).
        let form = |lin: &Lin| -> (Vec<(usize, f64)>, f64) {
            let mut terms = Vec::new();
            let mut k = 0.0;
            match lin.z {
                Value::Fixed(v) => k += v,
                Value::Free(n) => terms.push((var_of[&n], 1.0)),
            }
            match lin.d {
                Value::Fixed(v) => k += lin.half * v,
                Value::Free(n) => terms.push((var_of[&n], lin.half)),
            }
            (terms, k)
        };
        let mut tvars = Vec::with_capacity(faces.len());
        for face in &faces {
            let t = qp.var(0.0, 1.0);
            tvars.push(t);
            let (terms, k) = form(&face.lin);
            let dep = &p.inst[face.inst].depths;
            for &j in &face.lines {
                let (a, s) = if face.front {
                    dep.front_line(j)
                } else {
                    dep.back_line(j)
                };
                // t ≥ c (a + s·face)
                let mut row: Vec<(usize, f64)> =
                    terms.iter().map(|&(v, co)| (v, c * s * co)).collect();
                row.push((t, -1.0));
                qp.le(row, -c * (a + s * k));
            }
            // Coverage is never negative.
            qp.le(vec![(t, -1.0)], 0.0);
        }
        for &n in &nodes {
            if n >= nz {
                qp.le(vec![(var_of[&n], -1.0)], -p.d_min);
            }
        }
        for &k in pairs {
            let o = &p.order[k];
            let lin = |i: usize| Lin {
                z: zval(p.inst[i].zc),
                d: dval(p.inst[i].dc),
                half: 0.5,
            };
            let (ta, ka) = form(&lin(o.front));
            let (tb, kb) = form(&lin(o.back));
            let mut row = tb;
            row.extend(ta.into_iter().map(|(v, co)| (v, -co)));
            qp.le(row, -o.margin - kb + ka);
        }
        let sol = match qp.solve() {
            QpResult::Solved(s) => s,
            QpResult::Infeasible(_) => return Ok(false),
            QpResult::Failed(e) => return Err(Error::Solver(e)),
        };
        // Certificate: the model equals the true function on every face.
        let mut xs = vec![0.0; x.len()];
        for &n in &nodes {
            xs[n] = sol[var_of[&n]];
        }
        let mut exact = true;
        for face in faces.iter_mut() {
            let v = face.lin.eval(&xs);
            let dep = &p.inst[face.inst].depths;
            let truth = c * if face.front {
                dep.front_cost(v)
            } else {
                dep.back_cost(v)
            };
            let model = face
                .lines
                .iter()
                .map(|&j| {
                    let (a, s) = if face.front {
                        dep.front_line(j)
                    } else {
                        dep.back_line(j)
                    };
                    c * (a + s * v)
                })
                .fold(0.0, f64::max);
            if truth - model > 1e-9 * (1.0 + truth) {
                exact = false;
                let j0 = if face.front {
                    dep.count_le(v)
                } else {
                    dep.count_lt(v)
                };
                let mut more = face.lines.clone();
                lines_around(j0, dep.len(), &mut more);
                face.lines = more;
            }
        }
        if exact || round == 59 {
            for &n in &nodes {
                x[n] = xs[n];
            }
            return Ok(true);
        }
    }
    unreachable!("the loop returns on its last round")
}
