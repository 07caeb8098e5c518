//! Poisson surface reconstruction of an oriented point cloud on a regular grid
//! (Kazhdan, Bolitho and Hoppe 2006, "Poisson Surface Reconstruction", without the octree
//! and without screening), meshed by marching tetrahedra into a closed mesh.
//!
//! # Method
//! 1. **Grid.** A cube around the points' bounding box, enlarged by
//!    [`PoissonOptions::padding`] on every side, cut into [`PoissonOptions::grid`]³ cells
//!    (`grid + 1` nodes per side, `grid` a power of two).
//! 2. **Weights.** Each point stands for the surface area around it, so its weight is the
//!    inverse of the local point density, measured by splatting point counts on a grid
//!    four times coarser (trilinear) and reading it back at the point. Without this,
//!    faces sampled densely (seen by many views, say) would pull the surface.
//! 3. **Vector field.** `V = −Σ wᵢ nᵢ δ(x − pᵢ)`, the gradient of the indicator function
//!    (1 inside, 0 outside) smeared by a trilinear kernel, is splatted component by
//!    component onto the grid *edges* (x on x-edges and so on: a staggered grid).
//! 4. **Solve.** `χ` minimises `Σ_edges (Dχ − V)²` with `D` the forward difference from
//!    nodes to edges and `χ = 0` on the grid boundary, i.e. `DᵀD χ = DᵀV`, the 7-point
//!    Poisson equation. The staggered discretisation has no checkerboard mode. It is
//!    solved by geometric multigrid V-cycles (red–black Gauss–Seidel, 2 pre- and 2
//!    post-smoothing sweeps, full-weighting restriction, trilinear prolongation) until
//!    the residual falls by [`PoissonOptions::tolerance`].
//! 5. **Iso-value.** The weighted mean of `χ` at the points (as in the paper), so the
//!    field's scale does not matter.
//! 6. **Surface.** Marching tetrahedra (six tetrahedra per cell, split along the cell's
//!    main diagonal, consistently between neighbours) with one vertex per crossed grid
//!    edge. The boundary nodes are outside, so the mesh is closed and manifold, oriented
//!    with normals towards decreasing `χ` (outwards). Components with fewer than
//!    [`PoissonOptions::min_component`] of the triangles are dropped (outlier blobs).
//!
//! # Limits
//! The resolution is uniform: detail finer than about two cells is smoothed away, and
//! thin parts (thinner than a cell or two) may vanish or merge. Without screening
//! (Kazhdan and Hoppe 2013) the surface is not pulled onto the points, so sharp corners
//! round off over a few cells. Noisy normals blur the surface; wrong-way normals dent it.

use std::collections::HashMap;

use clipflip_geom::{P3, V3};

use crate::mesh::Mesh;
use crate::{Error, GuideSample};

/// Parameters of the reconstruction.
#[derive(Clone, Debug, PartialEq)]
pub struct PoissonOptions {
    /// Cells per side of the cubic grid; a power of two ≥ 8. Default 128.
    pub grid: usize,
    /// Margin around the points' bounding box, as a fraction of its largest side, on
    /// each side. Default 0.1.
    pub padding: f64,
    /// Stop when the residual's norm has fallen by this factor. Default 1e-5.
    pub tolerance: f64,
    /// At most this many V-cycles. Default 30.
    pub max_cycles: usize,
    /// Drop connected components with fewer than this fraction of all triangles.
    /// Default 0.01.
    pub min_component: f64,
}

impl Default for PoissonOptions {
    fn default() -> Self {
        PoissonOptions {
            grid: 128,
            padding: 0.1,
            tolerance: 1e-5,
            max_cycles: 30,
            min_component: 0.01,
        }
    }
}

/// A scalar field on the nodes of a cubic grid.
struct Field {
    n: usize, // nodes per side
    v: Vec<f64>,
}

impl Field {
    fn new(n: usize) -> Field {
        Field {
            n,
            v: vec![0.0; n * n * n],
        }
    }
    #[inline]
    fn at(&self, i: usize, j: usize, k: usize) -> usize {
        (k * self.n + j) * self.n + i
    }
}

/// Reconstructs a closed surface from oriented samples (samples without a normal are
/// skipped). The mesh is in the samples' frame.
pub fn reconstruct(samples: &[GuideSample], opts: &PoissonOptions) -> Result<Mesh, Error> {
    if !(opts.grid >= 8 && opts.grid.is_power_of_two() && opts.grid <= 1024) {
        return Err(Error::InvalidOption {
            name: "grid",
            reason: format!("must be a power of two in 8..=1024, got {}", opts.grid),
        });
    }
    if !(opts.padding.is_finite() && opts.padding > 0.0) {
        return Err(Error::InvalidOption {
            name: "padding",
            reason: format!("must be > 0, got {}", opts.padding),
        });
    }
    let pts: Vec<(P3, V3)> = samples
        .iter()
        .filter_map(|s| {
            let n = s.n?;
            (n.norm() > 0.0 && s.p.coords.iter().all(|c| c.is_finite()))
                .then(|| (s.p, n.normalize()))
        })
        .collect();
    if pts.len() < 4 {
        return Err(Error::InvalidOption {
            name: "samples",
            reason: format!(
                "Poisson reconstruction needs at least 4 samples with normals, got {}",
                pts.len()
            ),
        });
    }
    let mut lo = pts[0].0;
    let mut hi = pts[0].0;
    for (p, _) in &pts {
        lo = lo.inf(p);
        hi = hi.sup(p);
    }
    let ext = (hi - lo).max().max(1e-9);
    let side = ext * (1.0 + 2.0 * opts.padding);
    let centre = nalgebra::center(&lo, &hi);
    let origin = centre - V3::repeat(side / 2.0);
    let cells = opts.grid;
    let n = cells + 1;
    let h = side / cells as f64;
    let grid_pos = |p: &P3| (p - origin) / h;

    // 2. Weights: inverse density on a grid four times coarser.
    let coarse = cells / 4;
    let mut density = Field::new(coarse + 1);
    for (p, _) in &pts {
        splat(&mut density, grid_pos(p) / 4.0, 1.0);
    }
    let weights: Vec<f64> = pts
        .iter()
        .map(|(p, _)| 1.0 / interpolate(&density, grid_pos(p) / 4.0).max(1e-3))
        .collect();
    let mean_w = weights.iter().sum::<f64>() / weights.len() as f64;

    // 3. Staggered vector field: component c lives on c-edges, offset by ½ along c.
    let mut edge = [
        EdgeField::new(n, 0),
        EdgeField::new(n, 1),
        EdgeField::new(n, 2),
    ];
    for ((p, nrm), w) in pts.iter().zip(&weights) {
        let g = grid_pos(p);
        for (c, e) in edge.iter_mut().enumerate() {
            let mut q = g;
            q[c] -= 0.5;
            e.splat(q, -nrm[c] * w / mean_w);
        }
    }
    // 4. Right-hand side DᵀV at interior nodes (units: h = 1, scaled out).
    let mut rhs = Field::new(n);
    for k in 1..n - 1 {
        for j in 1..n - 1 {
            for i in 1..n - 1 {
                let mut s = 0.0;
                for (c, e) in edge.iter().enumerate() {
                    let mut idx = [i, j, k];
                    let plus = e.get(idx);
                    idx[c] -= 1;
                    let minus = e.get(idx);
                    s += minus - plus;
                }
                let a = rhs.at(i, j, k);
                rhs.v[a] = s;
            }
        }
    }
    drop(edge);
    let chi = solve(&rhs, opts.tolerance, opts.max_cycles);

    // 5. Iso-value.
    let iso = pts
        .iter()
        .zip(&weights)
        .map(|((p, _), w)| w * interpolate(&chi, grid_pos(p)))
        .sum::<f64>()
        / weights.iter().sum::<f64>();

    // 6. Surface.
    let mut mesh = marching_tetrahedra(&chi, iso);
    for p in &mut mesh.positions {
        *p = origin + p.coords * h;
    }
    if opts.min_component > 0.0 {
        drop_small_components(&mut mesh, opts.min_component);
    }
    Ok(mesh)
}

/// A field on the edges along axis `axis`: `n − 1` along it, `n` across.
struct EdgeField {
    dims: [usize; 3],
    v: Vec<f64>,
}

impl EdgeField {
    fn new(n: usize, axis: usize) -> EdgeField {
        let mut dims = [n; 3];
        dims[axis] = n - 1;
        EdgeField {
            dims,
            v: vec![0.0; dims[0] * dims[1] * dims[2]],
        }
    }
    fn get(&self, [i, j, k]: [usize; 3]) -> f64 {
        self.v[(k * self.dims[1] + j) * self.dims[0] + i]
    }
    fn splat(&mut self, q: V3, value: f64) {
        let d = self.dims;
        for_corners(q, d, |i, j, k, w| {
            self.v[(k * d[1] + j) * d[0] + i] += w * value;
        });
    }
}

/// Calls `f(i, j, k, weight)` for the 8 trilinear corners of grid point `q` that lie in
/// `dims`.
#[inline]
fn for_corners(q: V3, dims: [usize; 3], mut f: impl FnMut(usize, usize, usize, f64)) {
    let b = [q.x.floor(), q.y.floor(), q.z.floor()];
    let t = [q.x - b[0], q.y - b[1], q.z - b[2]];
    for corner in 0..8 {
        let mut w = 1.0;
        let mut idx = [0usize; 3];
        let mut inside = true;
        for a in 0..3 {
            let up = (corner >> a) & 1 == 1;
            let c = b[a] + if up { 1.0 } else { 0.0 };
            w *= if up { t[a] } else { 1.0 - t[a] };
            if c < 0.0 || c >= dims[a] as f64 {
                inside = false;
            }
            idx[a] = c as usize;
        }
        if inside && w > 0.0 {
            f(idx[0], idx[1], idx[2], w);
        }
    }
}

fn splat(f: &mut Field, q: V3, value: f64) {
    let n = f.n;
    for_corners(q, [n; 3], |i, j, k, w| {
        let a = (k * n + j) * n + i;
        f.v[a] += w * value;
    });
}

fn interpolate(f: &Field, q: V3) -> f64 {
    let n = f.n;
    let mut s = 0.0;
    for_corners(q, [n; 3], |i, j, k, w| s += w * f.v[(k * n + j) * n + i]);
    s
}

/// Solves the 7-point Poisson equation `(6u − Σ neighbours) = f` (h = 1) with `u = 0` on
/// the boundary, by multigrid V-cycles.
fn solve(f: &Field, tolerance: f64, max_cycles: usize) -> Field {
    let mut u = Field::new(f.n);
    let f_norm = norm(&f.v);
    if f_norm == 0.0 {
        return u;
    }
    for _ in 0..max_cycles {
        v_cycle(&mut u, f, 1.0);
        let r = residual(&u, f, 1.0);
        if norm(&r.v) <= tolerance * f_norm {
            break;
        }
    }
    u
}

fn norm(v: &[f64]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

/// One V-cycle on `A u = f`, `A = (6u − Σ nb) / h²`.
fn v_cycle(u: &mut Field, f: &Field, h: f64) {
    let n = u.n;
    if n <= 3 {
        if n == 3 {
            let c = u.at(1, 1, 1);
            u.v[c] = h * h * f.v[c] / 6.0;
        }
        return;
    }
    for _ in 0..2 {
        gauss_seidel(u, f, h);
    }
    let r = residual(u, f, h);
    let rc = restrict(&r);
    let mut ec = Field::new(rc.n);
    v_cycle(&mut ec, &rc, 2.0 * h);
    prolongate_add(&ec, u);
    for _ in 0..2 {
        gauss_seidel(u, f, h);
    }
}

fn gauss_seidel(u: &mut Field, f: &Field, h: f64) {
    let n = u.n;
    let h2 = h * h;
    let (sx, sy, sz) = (1, n, n * n);
    for colour in 0..2 {
        for k in 1..n - 1 {
            for j in 1..n - 1 {
                let start = 1 + (j + k + colour + 1) % 2;
                let row = (k * n + j) * n;
                let mut i = start;
                while i < n - 1 {
                    let a = row + i;
                    let s = u.v[a - sx]
                        + u.v[a + sx]
                        + u.v[a - sy]
                        + u.v[a + sy]
                        + u.v[a - sz]
                        + u.v[a + sz];
                    u.v[a] = (s + h2 * f.v[a]) / 6.0;
                    i += 2;
                }
            }
        }
    }
}

fn residual(u: &Field, f: &Field, h: f64) -> Field {
    let n = u.n;
    let inv = 1.0 / (h * h);
    let mut r = Field::new(n);
    let (sx, sy, sz) = (1, n, n * n);
    for k in 1..n - 1 {
        for j in 1..n - 1 {
            let row = (k * n + j) * n;
            for i in 1..n - 1 {
                let a = row + i;
                let s = u.v[a - sx]
                    + u.v[a + sx]
                    + u.v[a - sy]
                    + u.v[a + sy]
                    + u.v[a - sz]
                    + u.v[a + sz];
                r.v[a] = f.v[a] - (6.0 * u.v[a] - s) * inv;
            }
        }
    }
    r
}

/// Full weighting (tensor product of ¼ ½ ¼) onto the grid of every other node.
fn restrict(r: &Field) -> Field {
    let nc = (r.n - 1) / 2 + 1;
    let mut c = Field::new(nc);
    const W: [f64; 3] = [0.25, 0.5, 0.25];
    for k in 1..nc - 1 {
        for j in 1..nc - 1 {
            for i in 1..nc - 1 {
                let mut s = 0.0;
                for (dk, wk) in W.iter().enumerate() {
                    for (dj, wj) in W.iter().enumerate() {
                        for (di, wi) in W.iter().enumerate() {
                            s += wi
                                * wj
                                * wk
                                * r.v[r.at(2 * i + di - 1, 2 * j + dj - 1, 2 * k + dk - 1)];
                        }
                    }
                }
                let a = c.at(i, j, k);
                c.v[a] = s;
            }
        }
    }
    c
}

/// Adds the trilinear interpolation of the coarse correction `e` to `u`.
fn prolongate_add(e: &Field, u: &mut Field) {
    let n = u.n;
    for k in 1..n - 1 {
        for j in 1..n - 1 {
            for i in 1..n - 1 {
                let (ci, cj, ck) = (i / 2, j / 2, k / 2);
                let (oi, oj, ok) = (i % 2, j % 2, k % 2);
                let mut s = 0.0;
                for dk in 0..=ok {
                    for dj in 0..=oj {
                        for di in 0..=oi {
                            s += e.v[e.at(ci + di, cj + dj, ck + dk)];
                        }
                    }
                }
                let count = ((1 + oi) * (1 + oj) * (1 + ok)) as f64;
                let a = u.at(i, j, k);
                u.v[a] += s / count;
            }
        }
    }
}

/// The iso-surface `χ = iso` of a node field by marching tetrahedra; positions in grid
/// units. Boundary nodes count as outside, so the surface is closed.
fn marching_tetrahedra(chi: &Field, iso: f64) -> Mesh {
    let n = chi.n;
    let value = |i: usize, j: usize, k: usize| -> f64 {
        if i == 0 || j == 0 || k == 0 || i == n - 1 || j == n - 1 || k == n - 1 {
            -1.0
        } else {
            let f = chi.v[chi.at(i, j, k)] - iso;
            // Exact zeros would make degenerate vertices: nudge them outside.
            if f == 0.0 {
                -1e-300
            } else {
                f
            }
        }
    };
    // Kuhn triangulation: the paths 0 → e_a → e_a + e_b → 7 over the axis permutations.
    const TETS: [[usize; 4]; 6] = [
        [0, 1, 3, 7],
        [0, 1, 5, 7],
        [0, 2, 3, 7],
        [0, 2, 6, 7],
        [0, 4, 5, 7],
        [0, 4, 6, 7],
    ];
    let mut mesh = Mesh::default();
    let mut vertex_of: HashMap<(usize, usize), u32> = HashMap::new();
    let node = |i: usize, j: usize, k: usize| (k * n + j) * n + i;
    for k in 0..n - 1 {
        for j in 0..n - 1 {
            for i in 0..n - 1 {
                let mut f = [0.0; 8];
                let mut id = [0usize; 8];
                let mut pos = [V3::zeros(); 8];
                let (mut any_in, mut any_out) = (false, false);
                for c in 0..8 {
                    let (a, b, d) = (i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
                    f[c] = value(a, b, d);
                    id[c] = node(a, b, d);
                    pos[c] = V3::new(a as f64, b as f64, d as f64);
                    if f[c] > 0.0 {
                        any_in = true;
                    } else {
                        any_out = true;
                    }
                }
                if !(any_in && any_out) {
                    continue;
                }
                for t in TETS {
                    let inside: Vec<usize> = t.iter().copied().filter(|&c| f[c] > 0.0).collect();
                    let outside: Vec<usize> = t.iter().copied().filter(|&c| f[c] <= 0.0).collect();
                    if inside.is_empty() || outside.is_empty() {
                        continue;
                    }
                    let mut vert = |a: usize, b: usize| -> u32 {
                        let key = (id[a].min(id[b]), id[a].max(id[b]));
                        *vertex_of.entry(key).or_insert_with(|| {
                            let s = f[a] / (f[a] - f[b]);
                            mesh.positions
                                .push(P3::from(pos[a] + (pos[b] - pos[a]) * s));
                            (mesh.positions.len() - 1) as u32
                        })
                    };
                    let mut tris: Vec<[u32; 3]> = Vec::new();
                    match (inside.len(), outside.len()) {
                        (1, 3) => tris.push([
                            vert(inside[0], outside[0]),
                            vert(inside[0], outside[1]),
                            vert(inside[0], outside[2]),
                        ]),
                        (3, 1) => tris.push([
                            vert(inside[0], outside[0]),
                            vert(inside[1], outside[0]),
                            vert(inside[2], outside[0]),
                        ]),
                        _ => {
                            let (a, b) = (inside[0], inside[1]);
                            let (c, d) = (outside[0], outside[1]);
                            let (ac, ad, bd, bc) = (vert(a, c), vert(a, d), vert(b, d), vert(b, c));
                            tris.push([ac, ad, bd]);
                            tris.push([ac, bd, bc]);
                        }
                    }
                    // Orient outwards: along (outside centroid − inside centroid).
                    let cin: V3 = inside.iter().map(|&c| pos[c]).sum::<V3>() / inside.len() as f64;
                    let cout: V3 =
                        outside.iter().map(|&c| pos[c]).sum::<V3>() / outside.len() as f64;
                    let dir = cout - cin;
                    for mut tri in tris {
                        let [p, q, r] = tri.map(|v| mesh.positions[v as usize]);
                        if (q - p).cross(&(r - p)).dot(&dir) < 0.0 {
                            tri.swap(1, 2);
                        }
                        mesh.triangles.push(tri);
                    }
                }
            }
        }
    }
    mesh
}

/// Connected components of a mesh's triangles (sharing vertices), as a label per triangle.
pub fn components(mesh: &Mesh) -> (usize, Vec<usize>) {
    let mut parent: Vec<usize> = (0..mesh.positions.len()).collect();
    fn find(p: &mut [usize], mut x: usize) -> usize {
        while p[x] != x {
            p[x] = p[p[x]];
            x = p[x];
        }
        x
    }
    for t in &mesh.triangles {
        let a = find(&mut parent, t[0] as usize);
        for &v in &t[1..] {
            let b = find(&mut parent, v as usize);
            parent[b] = a;
        }
    }
    let mut label: HashMap<usize, usize> = HashMap::new();
    let labels: Vec<usize> = mesh
        .triangles
        .iter()
        .map(|t| {
            let r = find(&mut parent, t[0] as usize);
            let next = label.len();
            *label.entry(r).or_insert(next)
        })
        .collect();
    (label.len(), labels)
}

fn drop_small_components(mesh: &mut Mesh, fraction: f64) {
    let (count, labels) = components(mesh);
    if count <= 1 {
        return;
    }
    let mut sizes = vec![0usize; count];
    for &l in &labels {
        sizes[l] += 1;
    }
    let min = (fraction * mesh.triangles.len() as f64).ceil() as usize;
    let keep: Vec<bool> = sizes.iter().map(|&s| s >= min).collect();
    let tris: Vec<[u32; 3]> = mesh
        .triangles
        .iter()
        .zip(&labels)
        .filter(|(_, &l)| keep[l])
        .map(|(t, _)| *t)
        .collect();
    // Compact the vertices.
    let mut remap = vec![u32::MAX; mesh.positions.len()];
    let mut positions = Vec::new();
    let triangles = tris
        .iter()
        .map(|t| {
            t.map(|v| {
                if remap[v as usize] == u32::MAX {
                    remap[v as usize] = positions.len() as u32;
                    positions.push(mesh.positions[v as usize]);
                }
                remap[v as usize]
            })
        })
        .collect();
    mesh.positions = positions;
    mesh.triangles = triangles;
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::{unit_cube, uv_sphere};

    fn euler(m: &Mesh) -> i64 {
        let mut edges = std::collections::HashSet::new();
        for t in &m.triangles {
            for k in 0..3 {
                let (a, b) = (t[k], t[(k + 1) % 3]);
                edges.insert((a.min(b), a.max(b)));
            }
        }
        m.positions.len() as i64 - edges.len() as i64 + m.triangles.len() as i64
    }

    fn check_closed_genus0(m: &Mesh) {
        assert!(m.is_closed(), "closed and consistently oriented");
        assert_eq!(components(m).0, 1, "one component");
        assert_eq!(euler(m), 2, "genus 0");
        assert!(m.signed_volume() > 0.0, "outward");
    }

    #[test]
    fn sphere_is_recovered_within_one_percent() {
        let r = 10.0;
        let c = P3::new(3.0, -2.0, 1.0);
        let samples = uv_sphere(c, r, 64, 128).sample(20_000, 1);
        let m = reconstruct(
            &samples,
            &PoissonOptions {
                grid: 64,
                ..Default::default()
            },
        )
        .unwrap();
        check_closed_genus0(&m);
        let err = m
            .positions
            .iter()
            .map(|p| ((p - c).norm() - r).abs())
            .sum::<f64>()
            / m.positions.len() as f64;
        assert!(err < 0.01 * 2.0 * r, "mean error {err}");
    }

    #[test]
    fn box_is_one_closed_component() {
        let mut cube = unit_cube();
        cube.positions
            .iter_mut()
            .for_each(|p| *p = P3::new(p.x * 4.0, p.y * 2.0, p.z));
        let samples = cube.sample(20_000, 2);
        let m = reconstruct(
            &samples,
            &PoissonOptions {
                grid: 64,
                ..Default::default()
            },
        )
        .unwrap();
        check_closed_genus0(&m);
        // Mean distance to the box surface, as a fraction of its size (4).
        let d = |p: &P3| {
            let q = V3::new(
                (p.x - 2.0).abs() - 2.0,
                (p.y - 1.0).abs() - 1.0,
                (p.z - 0.5).abs() - 0.5,
            );
            let out = V3::new(q.x.max(0.0), q.y.max(0.0), q.z.max(0.0)).norm();
            out + q.max().min(0.0).abs()
        };
        let err = m.positions.iter().map(d).sum::<f64>() / m.positions.len() as f64;
        assert!(err < 0.01 * 4.0, "mean error {err}");
    }

    #[test]
    fn bad_options_are_errors() {
        let s = unit_cube().sample(100, 1);
        assert!(reconstruct(
            &s,
            &PoissonOptions {
                grid: 100,
                ..Default::default()
            }
        )
        .is_err());
        let no_normals: Vec<GuideSample> =
            s.iter().map(|g| GuideSample { p: g.p, n: None }).collect();
        assert!(reconstruct(&no_normals, &PoissonOptions::default()).is_err());
    }
}
