//! A thin builder over Clarabel for the small convex problems of the exact solver.

use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettingsBuilder, DefaultSolver, IPSolver, NonnegativeConeT, SolverStatus, ZeroConeT,
};

/// `min ½ xᵀ diag(p) x + qᵀ x` s.t. `eq_rows · x = rhs`, `le_rows · x ≤ rhs`.
#[derive(Default)]
pub(crate) struct Qp {
    pub p: Vec<f64>,
    pub q: Vec<f64>,
    eq: Vec<(Vec<(usize, f64)>, f64)>,
    le: Vec<(Vec<(usize, f64)>, f64)>,
}

pub(crate) enum QpResult {
    Solved(Vec<f64>),
    /// Infeasible, with the Farkas certificate's weight on every row (equalities first,
    /// then inequalities, in the order they were added).
    Infeasible(Vec<f64>),
    Failed(String),
}

impl Qp {
    pub fn var(&mut self, p: f64, q: f64) -> usize {
        self.p.push(p);
        self.q.push(q);
        self.p.len() - 1
    }

    pub fn eq(&mut self, row: Vec<(usize, f64)>, rhs: f64) {
        self.eq.push((row, rhs));
    }

    pub fn le(&mut self, row: Vec<(usize, f64)>, rhs: f64) {
        self.le.push((row, rhs));
    }

    pub fn solve(&self) -> QpResult {
        let n = self.p.len();
        let rows: Vec<&(Vec<(usize, f64)>, f64)> = self.eq.iter().chain(&self.le).collect();
        let m = rows.len();
        let mut cols: Vec<Vec<(usize, f64)>> = vec![Vec::new(); n];
        for (r, (row, _)) in rows.iter().enumerate() {
            for &(c, v) in row {
                if v != 0.0 {
                    cols[c].push((r, v));
                }
            }
        }
        let (mut colptr, mut rowval, mut nzval) = (vec![0], Vec::new(), Vec::new());
        for c in &mut cols {
            c.sort_by_key(|e| e.0);
            // Merge repeated entries of one row.
            let mut last: Option<usize> = None;
            for &(r, v) in c.iter() {
                if last == Some(r) {
                    *nzval.last_mut().expect("an entry was pushed") += v;
                } else {
                    rowval.push(r);
                    nzval.push(v);
                    last = Some(r);
                }
            }
            colptr.push(rowval.len());
        }
        let a = CscMatrix::new(m, n, colptr, rowval, nzval);
        let (mut pc, mut pr, mut pv) = (vec![0], Vec::new(), Vec::new());
        for (i, &v) in self.p.iter().enumerate() {
            if v != 0.0 {
                pr.push(i);
                pv.push(v);
            }
            pc.push(pr.len());
        }
        let p = CscMatrix::new(n, n, pc, pr, pv);
        let b: Vec<f64> = rows.iter().map(|r| r.1).collect();
        let mut cones = Vec::new();
        if !self.eq.is_empty() {
            cones.push(ZeroConeT(self.eq.len()));
        }
        if !self.le.is_empty() {
            cones.push(NonnegativeConeT(self.le.len()));
        }
        let settings = match DefaultSettingsBuilder::default()
            .verbose(false)
            .max_iter(400)
            .build()
        {
            Ok(s) => s,
            Err(e) => return QpResult::Failed(format!("settings: {e:?}")),
        };
        let mut solver = match DefaultSolver::new(&p, &self.q, &a, &b, &cones, settings) {
            Ok(s) => s,
            Err(e) => return QpResult::Failed(format!("{e:?}")),
        };
        solver.solve();
        match solver.solution.status {
            SolverStatus::Solved | SolverStatus::AlmostSolved => {
                QpResult::Solved(solver.solution.x.clone())
            }
            SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible => {
                QpResult::Infeasible(solver.solution.z.clone())
            }
            s => QpResult::Failed(format!("{s:?}")),
        }
    }
}
