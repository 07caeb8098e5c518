//! Triangle meshes and point clouds, and the area-uniform sampling of meshes.

use clipflip_geom::{Rng, P3, V3};

use crate::GuideSample;

/// An indexed triangle mesh. Faces run counter-clockwise seen from outside (the OBJ, PLY,
/// STL and glTF convention), so the face normal `(b − a) × (c − a)` points out.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mesh {
    pub positions: Vec<P3>,
    pub triangles: Vec<[u32; 3]>,
}

/// Points, with a unit normal each when the source has them.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PointCloud {
    pub points: Vec<P3>,
    pub normals: Option<Vec<V3>>,
}

/// What a guide file holds.
#[derive(Clone, Debug, PartialEq)]
pub enum Shape {
    Mesh(Mesh),
    Points(PointCloud),
}

impl Shape {
    /// Every point (mesh vertices or cloud points).
    pub fn points(&self) -> &[P3] {
        match self {
            Shape::Mesh(m) => &m.positions,
            Shape::Points(c) => &c.points,
        }
    }

    /// Maps every point by `f` and every normal by `g` (a similarity: rotation, uniform
    /// positive scale and translation, so normals need only the rotation).
    pub fn map(&mut self, f: impl Fn(P3) -> P3, g: impl Fn(V3) -> V3) {
        match self {
            Shape::Mesh(m) => m.positions.iter_mut().for_each(|p| *p = f(*p)),
            Shape::Points(c) => {
                c.points.iter_mut().for_each(|p| *p = f(*p));
                if let Some(ns) = &mut c.normals {
                    ns.iter_mut().for_each(|n| *n = g(*n));
                }
            }
        }
    }
}

impl Mesh {
    pub fn triangle(&self, t: usize) -> [P3; 3] {
        let [a, b, c] = self.triangles[t];
        [
            self.positions[a as usize],
            self.positions[b as usize],
            self.positions[c as usize],
        ]
    }

    /// `(b − a) × (c − a)`: twice the area, along the outward normal.
    pub fn face_cross(&self, t: usize) -> V3 {
        let [a, b, c] = self.triangle(t);
        (b - a).cross(&(c - a))
    }

    pub fn area(&self) -> f64 {
        (0..self.triangles.len())
            .map(|t| 0.5 * self.face_cross(t).norm())
            .sum()
    }

    /// The signed enclosed volume (divergence theorem); positive for a closed mesh whose
    /// faces run counter-clockwise seen from outside.
    pub fn signed_volume(&self) -> f64 {
        (0..self.triangles.len())
            .map(|t| {
                let [a, b, c] = self.triangle(t);
                a.coords.dot(&b.coords.cross(&c.coords)) / 6.0
            })
            .sum()
    }

    /// Whether the mesh is closed and consistently oriented: every directed edge is used
    /// once, and its reverse once.
    pub fn is_closed(&self) -> bool {
        use std::collections::HashMap;
        let mut edges: HashMap<(u32, u32), u32> = HashMap::new();
        for t in &self.triangles {
            for k in 0..3 {
                *edges.entry((t[k], t[(k + 1) % 3])).or_default() += 1;
            }
        }
        !edges.is_empty()
            && edges
                .iter()
                .all(|(&(a, b), &n)| n == 1 && edges.get(&(b, a)) == Some(&1))
    }

    /// Draws `count` points uniformly over the surface area (seeded, so runs repeat), each
    /// with its face's unit normal. Degenerate faces get no samples. When the mesh
    /// encloses a negative volume (inside-out winding) the normals are flipped, so that
    /// they point out either way.
    pub fn sample(&self, count: usize, seed: u64) -> Vec<GuideSample> {
        let mut cumulative = Vec::with_capacity(self.triangles.len());
        let mut total = 0.0;
        for t in 0..self.triangles.len() {
            total += 0.5 * self.face_cross(t).norm();
            cumulative.push(total);
        }
        if total.is_nan() || total <= 0.0 || count == 0 {
            return Vec::new();
        }
        let flip = if self.signed_volume() < 0.0 {
            -1.0
        } else {
            1.0
        };
        let mut rng = Rng::new(seed);
        let mut out = Vec::with_capacity(count);
        for _ in 0..count {
            let x = rng.unit() * total;
            let t = cumulative
                .partition_point(|&c| c <= x)
                .min(cumulative.len() - 1);
            let [a, b, c] = self.triangle(t);
            // Uniform barycentric coordinates (Osada et al. 2002).
            let r1 = rng.unit().sqrt();
            let r2 = rng.unit();
            let p = a.coords * (1.0 - r1) + b.coords * (r1 * (1.0 - r2)) + c.coords * (r1 * r2);
            let n = self.face_cross(t).normalize() * flip;
            out.push(GuideSample {
                p: P3::from(p),
                n: Some(n),
            });
        }
        out
    }
}

impl PointCloud {
    /// The points as guide samples, as they are.
    pub fn samples(&self) -> Vec<GuideSample> {
        self.points
            .iter()
            .enumerate()
            .map(|(i, &p)| GuideSample {
                p,
                n: self.normals.as_ref().map(|ns| ns[i]),
            })
            .collect()
    }
}

/// A unit cube `[0, 1]³`, outward winding: handy in tests and benchmarks.
pub fn unit_cube() -> Mesh {
    let positions = (0..8)
        .map(|i| P3::new((i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64))
        .collect();
    let quads: [[u32; 4]; 6] = [
        [0, 2, 3, 1], // z = 0, seen from −z
        [4, 5, 7, 6], // z = 1
        [0, 1, 5, 4], // y = 0
        [2, 6, 7, 3], // y = 1
        [0, 4, 6, 2], // x = 0
        [1, 3, 7, 5], // x = 1
    ];
    let triangles = quads
        .iter()
        .flat_map(|q| [[q[0], q[1], q[2]], [q[0], q[2], q[3]]])
        .collect();
    Mesh {
        positions,
        triangles,
    }
}

/// A UV sphere of `radius` about `centre` with `rings` × `segments` quads (split in two
/// triangles), outward winding: handy in tests and benchmarks.
pub fn uv_sphere(centre: P3, radius: f64, rings: usize, segments: usize) -> Mesh {
    let rings = rings.max(2);
    let segments = segments.max(3);
    let mut positions = vec![centre + V3::new(0.0, radius, 0.0)];
    for r in 1..rings {
        let phi = std::f64::consts::PI * r as f64 / rings as f64;
        for s in 0..segments {
            let th = std::f64::consts::TAU * s as f64 / segments as f64;
            positions.push(
                centre
                    + V3::new(
                        phi.sin() * th.cos() * radius,
                        phi.cos() * radius,
                        -phi.sin() * th.sin() * radius,
                    ),
            );
        }
    }
    positions.push(centre + V3::new(0.0, -radius, 0.0));
    let bottom = (positions.len() - 1) as u32;
    let idx = |r: usize, s: usize| (1 + (r - 1) * segments + s % segments) as u32;
    let mut triangles = Vec::new();
    for s in 0..segments {
        triangles.push([0, idx(1, s), idx(1, s + 1)]);
        triangles.push([bottom, idx(rings - 1, s + 1), idx(rings - 1, s)]);
    }
    for r in 1..rings - 1 {
        for s in 0..segments {
            let (a, b, c, d) = (idx(r, s), idx(r, s + 1), idx(r + 1, s + 1), idx(r + 1, s));
            triangles.push([a, d, c]);
            triangles.push([a, c, b]);
        }
    }
    Mesh {
        positions,
        triangles,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cube_and_sphere_are_closed_and_outward() {
        let c = unit_cube();
        assert!(c.is_closed());
        assert!((c.signed_volume() - 1.0).abs() < 1e-12);
        assert!((c.area() - 6.0).abs() < 1e-12);
        let s = uv_sphere(P3::origin(), 2.0, 24, 48);
        assert!(s.is_closed());
        let v = 4.0 / 3.0 * std::f64::consts::PI * 8.0;
        assert!((s.signed_volume() / v - 1.0).abs() < 0.02);
    }

    #[test]
    fn sampling_is_area_uniform_seeded_and_outward() {
        let c = unit_cube();
        let s = c.sample(60_000, 3);
        assert_eq!(s, c.sample(60_000, 3));
        assert_ne!(s, c.sample(60_000, 4));
        // Each face gets about a sixth; each normal points away from the centre.
        let on_top = s.iter().filter(|g| g.p.z > 1.0 - 1e-9).count() as f64;
        assert!((on_top / 10_000.0 - 1.0).abs() < 0.05, "{on_top}");
        for g in &s {
            let n = g.n.unwrap();
            assert!(n.dot(&(g.p - P3::new(0.5, 0.5, 0.5))) > 0.0);
        }
        // Inside-out winding still gives outward normals.
        let mut inv = c.clone();
        inv.triangles.iter_mut().for_each(|t| t.swap(1, 2));
        let g = inv.sample(10, 1)[0];
        assert!(g.n.unwrap().dot(&(g.p - P3::new(0.5, 0.5, 0.5))) > 0.0);
    }
}
