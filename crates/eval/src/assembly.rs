//! [`Assembly`]: a set of closed triangle meshes (one per part instance), the form both the
//! ground truth and a reconstruction take, read from and written to OBJ.

use std::fmt::Write as _;

use crate::Error;

/// A point or vector in the world frame (`[X, Y, Z]`).
pub type Vec3 = [f64; 3];

/// Closed solids sharing one vertex list: one [`Solid`] per part instance (an OBJ `o`).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Assembly {
    pub vertices: Vec<Vec3>,
    pub solids: Vec<Solid>,
}

/// One closed, consistently oriented triangle mesh (an OBJ object).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Solid {
    /// The instance id (`part` or `part@k`), the OBJ object name.
    pub name: String,
    /// Indices into [`Assembly::vertices`], counter-clockwise seen from outside.
    pub triangles: Vec<[u32; 3]>,
}

/// An axis-aligned box `[min, max]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Aabb {
    pub min: Vec3,
    pub max: Vec3,
}

impl Aabb {
    pub const EMPTY: Aabb = Aabb {
        min: [f64::INFINITY; 3],
        max: [f64::NEG_INFINITY; 3],
    };

    pub fn add(&mut self, p: Vec3) {
        for (k, &c) in p.iter().enumerate() {
            self.min[k] = self.min[k].min(c);
            self.max[k] = self.max[k].max(c);
        }
    }

    pub fn union(mut self, o: Aabb) -> Aabb {
        self.add(o.min);
        self.add(o.max);
        self
    }

    pub fn is_empty(&self) -> bool {
        (0..3).any(|k| self.min[k] > self.max[k])
    }

    pub fn contains(&self, p: Vec3) -> bool {
        (0..3).all(|k| p[k] >= self.min[k] && p[k] <= self.max[k])
    }

    pub fn size(&self) -> Vec3 {
        [0, 1, 2].map(|k| (self.max[k] - self.min[k]).max(0.0))
    }

    /// The largest side.
    pub fn extent(&self) -> f64 {
        let s = self.size();
        s[0].max(s[1]).max(s[2])
    }
}

impl Assembly {
    /// Reads an OBJ file: `v` lines (a fourth coordinate is ignored), `f` lines (any
    /// polygon, fan-triangulated; `i`, `i/t`, `i//n`, `i/t/n` and negative relative
    /// indices), `o` lines (each starts a solid). Normals, texture coordinates, groups,
    /// materials, smoothing, lines and points are ignored. Faces before the first `o`
    /// form a solid with an empty name. Indices are global, as OBJ defines them.
    pub fn from_obj(data: &[u8]) -> Result<Assembly, Error> {
        let text = std::str::from_utf8(data).map_err(|e| Error::Obj {
            line: 1 + data[..e.valid_up_to()]
                .iter()
                .filter(|&&b| b == b'\n')
                .count(),
            message: "not UTF-8 text".into(),
        })?;
        let mut a = Assembly::default();
        for (i, line) in text.lines().enumerate() {
            let line_no = i + 1;
            let err = |message: String| Error::Obj {
                line: line_no,
                message,
            };
            let line = line.split('#').next().unwrap_or("");
            let mut tok = line.split_whitespace();
            match tok.next() {
                Some("v") => {
                    let mut p = [0.0; 3];
                    for c in &mut p {
                        let t = tok
                            .next()
                            .ok_or_else(|| err("a vertex needs three coordinates".into()))?;
                        *c = t
                            .parse::<f64>()
                            .ok()
                            .filter(|v| v.is_finite())
                            .ok_or_else(|| err(format!("`{t}` is not a finite number")))?;
                    }
                    a.vertices.push(p);
                }
                Some("f") => {
                    let n = a.vertices.len();
                    let mut idx = Vec::with_capacity(4);
                    for t in tok {
                        let first = t.split('/').next().unwrap_or("");
                        let v: i64 = first
                            .parse()
                            .map_err(|_| err(format!("`{t}` is not a vertex index")))?;
                        let abs = if v > 0 { v - 1 } else { n as i64 + v };
                        if v == 0 || abs < 0 || abs >= n as i64 {
                            return Err(err(format!(
                                "vertex index {v} is out of range (there are {n} vertices so far)"
                            )));
                        }
                        idx.push(abs as u32);
                    }
                    if idx.len() < 3 {
                        return Err(err("a face needs at least three vertices".into()));
                    }
                    if a.solids.is_empty() {
                        a.solids.push(Solid::default());
                    }
                    let solid = a.solids.last_mut().expect("pushed above");
                    for k in 1..idx.len() - 1 {
                        solid.triangles.push([idx[0], idx[k], idx[k + 1]]);
                    }
                }
                Some("o") => {
                    let name = line.trim_start()[1..].trim().to_string();
                    a.solids.push(Solid {
                        name,
                        triangles: Vec::new(),
                    });
                }
                _ => {}
            }
        }
        a.solids.retain(|s| !s.triangles.is_empty());
        Ok(a)
    }

    /// The assembly as OBJ text: one `o` per solid, its vertices then its faces, five
    /// decimals (a hundred-thousandth of a user unit).
    pub fn to_obj(&self) -> String {
        let mut out = String::new();
        let mut next = 1usize;
        for s in &self.solids {
            let _ = writeln!(out, "o {}", s.name);
            // Renumber so that each object lists exactly the vertices it uses.
            let mut map = std::collections::HashMap::new();
            let mut order = Vec::new();
            for t in &s.triangles {
                for &v in t {
                    map.entry(v).or_insert_with(|| {
                        order.push(v);
                        next + order.len() - 1
                    });
                }
            }
            for &v in &order {
                let p = self.vertices[v as usize];
                let _ = writeln!(out, "v {:.5} {:.5} {:.5}", p[0], p[1], p[2]);
            }
            for t in &s.triangles {
                let _ = writeln!(out, "f {} {} {}", map[&t[0]], map[&t[1]], map[&t[2]]);
            }
            next += order.len();
        }
        out
    }

    /// Appends a solid given by its own vertices and triangles (indices into `vertices`).
    pub fn push_solid(
        &mut self,
        name: impl Into<String>,
        vertices: &[Vec3],
        triangles: &[[u32; 3]],
    ) {
        let base = self.vertices.len() as u32;
        self.vertices.extend_from_slice(vertices);
        self.solids.push(Solid {
            name: name.into(),
            triangles: triangles.iter().map(|t| t.map(|i| i + base)).collect(),
        });
    }

    pub fn triangle_count(&self) -> usize {
        self.solids.iter().map(|s| s.triangles.len()).sum()
    }

    /// The bounding box of the vertices the solids use.
    pub fn bbox(&self) -> Aabb {
        let mut b = Aabb::EMPTY;
        for s in &self.solids {
            b = b.union(self.solid_bbox(s));
        }
        b
    }

    pub fn solid_bbox(&self, s: &Solid) -> Aabb {
        let mut b = Aabb::EMPTY;
        for t in &s.triangles {
            for &v in t {
                b.add(self.vertices[v as usize]);
            }
        }
        b
    }

    /// Every solid's name and the range `(lo, hi)` of its vertices' view-axis
    /// coordinate `w` in `frame` (the depth the frame's view sees).
    pub fn view_depth_ranges(&self, frame: &clipflip_geom::Frame) -> Vec<(String, f64, f64)> {
        self.solids
            .iter()
            .map(|s| {
                let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
                for t in &s.triangles {
                    for &k in t {
                        let v = self.vertices[k as usize];
                        let w = frame.to_view(clipflip_geom::P3::new(v[0], v[1], v[2])).z;
                        lo = lo.min(w);
                        hi = hi.max(w);
                    }
                }
                (s.name.clone(), lo, hi)
            })
            .collect()
    }

    /// Moves every vertex by `d`.
    pub fn translate(&mut self, d: Vec3) {
        for p in &mut self.vertices {
            for k in 0..3 {
                p[k] += d[k];
            }
        }
    }

    /// The signed volume of a solid (positive for an outward-oriented closed mesh).
    pub fn volume(&self, s: &Solid) -> f64 {
        s.triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| self.vertices[i as usize]);
                (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
                    + a[2] * (b[0] * c[1] - b[1] * c[0]))
                    / 6.0
            })
            .sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_polygons_relative_indices_and_objects() {
        let obj = "# a cube's two faces\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\no a\nf 1/1/1 2//1 3 4\no b\nf -4 -3 -2\n";
        let a = Assembly::from_obj(obj.as_bytes()).unwrap();
        assert_eq!(a.vertices.len(), 4);
        assert_eq!(a.solids.len(), 2);
        assert_eq!(a.solids[0].name, "a");
        assert_eq!(a.solids[0].triangles, vec![[0, 1, 2], [0, 2, 3]]);
        assert_eq!(a.solids[1].triangles, vec![[0, 1, 2]]);
    }

    #[test]
    fn errors_name_the_line() {
        let e = Assembly::from_obj(b"v 0 0 0\nv 1 0 0\nf 1 2 3\n").unwrap_err();
        assert_eq!(
            e,
            Error::Obj {
                line: 3,
                message: "vertex index 3 is out of range (there are 2 vertices so far)".into()
            }
        );
        let e = Assembly::from_obj(b"v 0 zero 0\n").unwrap_err();
        assert!(e.to_string().starts_with("line 1: `zero`"), "{e}");
        let e = Assembly::from_obj(b"v 0 0 0\nf 1 1\n").unwrap_err();
        assert!(e.to_string().contains("line 2"), "{e}");
        let e = Assembly::from_obj(b"v 0 0 nan\n").unwrap_err();
        assert!(e.to_string().contains("finite"), "{e}");
    }

    #[test]
    fn obj_round_trips() {
        let mut a = Assembly::default();
        a.push_solid(
            "x",
            &[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
            &[[0, 1, 2]],
        );
        a.push_solid(
            "y@1",
            &[[0.0, 0.0, 1.0], [1.0, 0.0, 1.0], [0.0, 1.5, 1.0]],
            &[[0, 1, 2]],
        );
        let b = Assembly::from_obj(a.to_obj().as_bytes()).unwrap();
        assert_eq!(a, b);
    }
}
