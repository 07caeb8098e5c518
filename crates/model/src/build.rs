use std::collections::HashMap;

use clipflip_clipart::Clipart;
use clipflip_extrude::Layout;
use clipflip_geom::{Frame, Rect, Region, Rgba, P3};
use clipflip_structure::{Profile, Structure};
use serde::{Deserialize, Serialize};

use crate::mesh::{FaceKind, FaceTag, InstanceMesh, Mesh};
use crate::profile::{profiled, Levels};
use crate::{Error, Tone, Tones};

/// Options of [`Model::build`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct BuildOptions {
    /// The darker tones of faces turned away from the input viewer (used by the exports'
    /// vertex colours and by the renderer); default [`Tones::default`].
    pub tones: Tones,
    /// How far a profiled part's surface may stray from its exact profile, in SVG user
    /// units (chord error of the sampled profile and of its inset rings); default
    /// `None`: 1/250 of the viewBox's longer side (two pixels of a 512 px view).
    #[serde(default)]
    pub tolerance: Option<f64>,
}

/// The reference 3D model: one closed mesh per part instance, in the world frame.
#[derive(Clone, Debug, PartialEq)]
pub struct Model {
    /// The clipart's frame (input view and roll): view frame → world frame.
    pub frame: Frame,
    /// The clipart's viewBox and viewport size, for framing the input view like it.
    pub view_box: Rect,
    pub width: f64,
    pub height: f64,
    pub tones: Tones,
    /// One entry per structure instance that has area, in structure order.
    pub instances: Vec<InstanceMesh>,
    /// Instances left out (a region the triangulator could not handle), each named.
    pub warnings: Vec<String>,
}

impl Model {
    /// Extrudes every instance of `structure` by its `z` and `d` in `layout`.
    ///
    /// The layout must list the structure's instances in order (as the extrude stage
    /// returns it); `z` must be finite and `d` finite and ≥ 0.
    pub fn build(
        clipart: &Clipart,
        structure: &Structure,
        layout: &Layout,
        options: &BuildOptions,
    ) -> Result<Model, Error> {
        Model::build_profiled(clipart, structure, layout, &[], options)
    }

    /// Like [`Model::build`], each part across its slab in the shape of its profile
    /// (`profiles[part]`, by clipart part; missing entries are flat). A profile that
    /// cannot be built (see [`crate::profile`]) leaves its part flat, with a warning.
    pub fn build_profiled(
        clipart: &Clipart,
        structure: &Structure,
        layout: &Layout,
        profiles: &[Profile],
        options: &BuildOptions,
    ) -> Result<Model, Error> {
        let tol = options
            .tolerance
            .unwrap_or_else(|| clipart.view_box.width().max(clipart.view_box.height()) / 250.0);
        if !(tol.is_finite() && tol > 0.0) {
            return Err(Error::Value {
                id: "tolerance".into(),
                message: format!("the profile tolerance {tol} is not a finite number > 0"),
            });
        }
        if layout.instances.len() != structure.instances.len() {
            return Err(Error::InstanceCount {
                layout: layout.instances.len(),
                structure: structure.instances.len(),
            });
        }
        let frame = structure.frame();
        let mut instances = Vec::with_capacity(layout.instances.len());
        let mut warnings = Vec::new();
        for (i, (inst, lay)) in structure
            .instances
            .iter()
            .zip(&layout.instances)
            .enumerate()
        {
            if inst.id != lay.id {
                return Err(Error::InstanceId {
                    index: i,
                    layout: lay.id.clone(),
                    structure: inst.id.clone(),
                });
            }
            if !lay.z.is_finite() {
                return Err(Error::Value {
                    id: lay.id.clone(),
                    message: format!("depth z = {} is not a finite number", lay.z),
                });
            }
            if !(lay.d.is_finite() && lay.d >= 0.0) {
                return Err(Error::Value {
                    id: lay.id.clone(),
                    message: format!("thickness d = {} is not a finite number ≥ 0", lay.d),
                });
            }
            let part = &clipart.parts[inst.part];
            let (front, back) = (lay.front(), lay.back());
            let profile = profiles.get(inst.part).copied().unwrap_or_default();
            let shaped = if profile.is_flat() || front <= back {
                None
            } else {
                let s = profiled(&part.region, front, back, &frame, &profile, tol);
                if s.is_none() {
                    warnings.push(
                        if crate::profile::too_small(&part.region, front, back, &profile, tol) {
                            format!(
                                "instance `{}`: too small for its {} profile to show at the \
                                 mesh tolerance ({tol}); drawn flat",
                                inst.id,
                                profile.name()
                            )
                        } else {
                            format!(
                                "instance `{}`: its {} profile could not be built; left flat",
                                inst.id,
                                profile.name()
                            )
                        },
                    );
                }
                s
            };
            let (mesh, levels, profile) = match shaped {
                Some((mesh, levels)) => (Some(mesh), levels, profile),
                None => (
                    extrude(&part.region, front, back, &frame),
                    Levels::default(),
                    Profile::Flat,
                ),
            };
            match mesh {
                Some(mesh) => instances.push(InstanceMesh {
                    id: inst.id.clone(),
                    instance: i,
                    part: inst.part,
                    part_id: part.id.clone(),
                    fill: part.fill.map_or(Rgba::WHITE, |f| f.color),
                    region: part.region.clone(),
                    front,
                    back,
                    mesh,
                    profile,
                    levels,
                }),
                None => warnings.push(format!(
                    "instance `{}`: its region could not be triangulated; left out of the model",
                    inst.id
                )),
            }
        }
        Ok(Model {
            frame,
            view_box: clipart.view_box,
            width: clipart.width,
            height: clipart.height,
            tones: options.tones,
            instances,
            warnings,
        })
    }

    /// A model with no instances (front view, unit viewBox).
    pub fn empty() -> Model {
        Model {
            frame: Frame::new(clipflip_geom::View::Front, 0.0),
            view_box: Rect::new(0.0, 0.0, 1.0, 1.0),
            width: 1.0,
            height: 1.0,
            tones: Tones::default(),
            instances: Vec::new(),
            warnings: Vec::new(),
        }
    }

    /// The instance mesh of a structure instance id.
    pub fn instance(&self, id: &str) -> Option<&InstanceMesh> {
        self.instances.iter().find(|m| m.id == id)
    }

    /// The world bounding box of every instance; `None` for an empty model.
    pub fn bounds(&self) -> Option<(P3, P3)> {
        self.instances
            .iter()
            .filter_map(|m| m.mesh.bounds())
            .reduce(|(a, b), (c, d)| {
                (
                    P3::new(a.x.min(c.x), a.y.min(c.y), a.z.min(c.z)),
                    P3::new(b.x.max(d.x), b.y.max(d.y), b.z.max(d.z)),
                )
            })
    }

    /// The colour of a face of this tone on instance `m`.
    pub fn color(&self, m: &InstanceMesh, tone: Tone) -> Rgba {
        self.tones.color(m.fill, tone)
    }
}

/// The region extruded over `w ∈ [back, front]`, in the world frame; `None` when earcut
/// cannot triangulate it.
///
/// The walls are built along the boundary of the cap triangulation itself (not the
/// region's rings), so the mesh is closed by construction even where the triangulator
/// dropped a collinear vertex.
fn extrude(region: &Region, front: f64, back: f64, frame: &Frame) -> Option<Mesh> {
    let mut uv: Vec<f64> = Vec::new();
    let mut holes = Vec::new();
    for (k, ring) in region.rings().enumerate() {
        if k > 0 {
            holes.push(uv.len() / 2);
        }
        for p in ring.points() {
            uv.extend([p.x, -p.y]);
        }
    }
    let idx = earcutr::earcut(&uv, &holes, 2).ok()?;
    if idx.is_empty() {
        return None;
    }
    let at = |i: usize| (uv[2 * i], uv[2 * i + 1]);
    let mut tris: Vec<[u32; 3]> = idx
        .chunks_exact(3)
        .map(|t| [t[0] as u32, t[1] as u32, t[2] as u32])
        .collect();
    let area2: f64 = tris
        .iter()
        .map(|t| {
            let (a, b, c) = (at(t[0] as usize), at(t[1] as usize), at(t[2] as usize));
            (b.0 - a.0) * (c.1 - a.1) - (c.0 - a.0) * (b.1 - a.1)
        })
        .sum();
    if area2 < 0.0 {
        for t in &mut tris {
            t.swap(1, 2);
        }
    }

    split_pinches(&mut tris, &mut uv);
    let n = uv.len() / 2;
    let pt = |i: usize| (uv[2 * i], uv[2 * i + 1]);

    // Boundary of the (counter-clockwise) cap: directed edges whose reverse is absent.
    let mut directed: HashMap<(u32, u32), u32> = HashMap::new();
    for t in &tris {
        for k in 0..3 {
            *directed.entry((t[k], t[(k + 1) % 3])).or_default() += 1;
        }
    }
    let mut boundary: Vec<(u32, u32)> = Vec::new();
    for t in &tris {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            let fwd = directed[&(a, b)];
            let rev = directed.get(&(b, a)).copied().unwrap_or(0);
            if fwd > rev {
                boundary.push((a, b));
            }
        }
    }

    // Vertices: front copy i, back copy n + i, compacted to the ones used.
    let nn = n as u32;
    let mut mesh = Mesh::default();
    let mut remap: Vec<u32> = vec![u32::MAX; 2 * n];
    let mut vid = |mesh: &mut Mesh, i: u32| -> u32 {
        if remap[i as usize] == u32::MAX {
            let (u, v) = pt((i % nn) as usize);
            let w = if i < nn { front } else { back };
            remap[i as usize] = mesh.positions.len() as u32;
            mesh.positions.push(frame.to_world(P3::new(u, v, w)));
        }
        remap[i as usize]
    };
    let cap = |kind| FaceTag {
        kind,
        wall: 0,
        tone: if kind == FaceKind::Front {
            Tone::Fill
        } else {
            Tone::Dark
        },
    };
    for t in &tris {
        let f = [
            vid(&mut mesh, t[0]),
            vid(&mut mesh, t[1]),
            vid(&mut mesh, t[2]),
        ];
        mesh.triangles.push(f);
        mesh.tags.push(cap(FaceKind::Front));
    }
    for t in &tris {
        let b = [
            vid(&mut mesh, t[0] + nn),
            vid(&mut mesh, t[2] + nn),
            vid(&mut mesh, t[1] + nn),
        ];
        mesh.triangles.push(b);
        mesh.tags.push(cap(FaceKind::Back));
    }
    for (a, b) in boundary {
        let (pa, pb) = (pt(a as usize), pt(b as usize));
        let (dx, dy) = (pb.0 - pa.0, pb.1 - pa.1);
        let len = dx.hypot(dy).max(f64::MIN_POSITIVE);
        let tone = Tone::of_wall(dy / len, -dx / len);
        let q = [
            vid(&mut mesh, a + nn),
            vid(&mut mesh, b + nn),
            vid(&mut mesh, b),
            vid(&mut mesh, a),
        ];
        mesh.push_wall(q, tone);
    }
    Some(mesh)
}

/// Gives every wedge of triangles around a pinch vertex (where the cap's boundary passes
/// through one point twice: a hole touching the outline, two lobes meeting at a corner)
/// its own copy of the vertex, so that each wall column belongs to one pass of the
/// boundary and every edge of the solid stays shared by exactly two triangles.
fn split_pinches(tris: &mut [[u32; 3]], uv: &mut Vec<f64>) {
    let mut directed: HashMap<(u32, u32), u32> = HashMap::new();
    for t in tris.iter() {
        for k in 0..3 {
            *directed.entry((t[k], t[(k + 1) % 3])).or_default() += 1;
        }
    }
    let mut out_degree: HashMap<u32, u32> = HashMap::new();
    for (&(a, b), &n) in &directed {
        if directed.get(&(b, a)).copied().unwrap_or(0) < n {
            *out_degree.entry(a).or_default() += 1;
        }
    }
    let mut pinches: Vec<u32> = out_degree
        .into_iter()
        .filter(|&(_, d)| d > 1)
        .map(|(v, _)| v)
        .collect();
    pinches.sort_unstable();
    for v in pinches {
        let around: Vec<usize> = (0..tris.len()).filter(|&t| tris[t].contains(&v)).collect();
        // Union the triangles around v that share an edge (v, x).
        let mut parent: Vec<usize> = (0..around.len()).collect();
        fn find(p: &mut [usize], i: usize) -> usize {
            let mut r = i;
            while p[r] != r {
                r = p[r];
            }
            p[i] = r;
            r
        }
        let spoke = |t: &[u32; 3]| {
            let k = t.iter().position(|&x| x == v).unwrap_or(0);
            (t[(k + 1) % 3], t[(k + 2) % 3]) // edges v → next and prev → v
        };
        for i in 0..around.len() {
            for j in i + 1..around.len() {
                let (ni, pi) = spoke(&tris[around[i]]);
                let (nj, pj) = spoke(&tris[around[j]]);
                if ni == pj || nj == pi {
                    let (a, b) = (find(&mut parent, i), find(&mut parent, j));
                    parent[a] = b;
                }
            }
        }
        let mut copies: HashMap<usize, u32> = HashMap::new();
        for i in 0..around.len() {
            let root = find(&mut parent, i);
            let first = copies.is_empty();
            let id = *copies.entry(root).or_insert_with(|| {
                if first {
                    v
                } else {
                    let id = (uv.len() / 2) as u32;
                    uv.extend([uv[2 * v as usize], uv[2 * v as usize + 1]]);
                    id
                }
            });
            for x in tris[around[i]].iter_mut() {
                if *x == v {
                    *x = id;
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use clipflip_geom::{Point, Ring, View};

    fn square_with_hole() -> Region {
        let sq = |x: f64, y: f64, s: f64| {
            Ring::new(vec![
                Point::new(x, y),
                Point::new(x + s, y),
                Point::new(x + s, y + s),
                Point::new(x, y + s),
            ])
            .unwrap()
        };
        Region::new(sq(0.0, 0.0, 10.0), vec![sq(3.0, 3.0, 4.0)])
    }

    #[test]
    fn extrusion_is_closed_with_the_right_volume_in_every_view_and_roll() {
        let r = square_with_hole();
        for view in View::ALL {
            for roll in [0.0, 30.0, -90.0] {
                let m = extrude(&r, 2.0, -1.0, &Frame::new(view, roll)).unwrap();
                assert!(m.open_edges().is_empty(), "{view} {roll}");
                assert!((m.volume() - 84.0 * 3.0).abs() < 1e-9, "{view} {roll}");
                assert_eq!(m.walls.len(), 8);
            }
        }
    }

    #[test]
    fn front_cap_faces_the_input_viewer() {
        let f = Frame::new(View::Right, 0.0);
        let m = extrude(&square_with_hole(), 1.0, 0.0, &f).unwrap();
        for (t, tag) in m.triangles.iter().zip(&m.tags) {
            let [a, b, c] = t.map(|i| m.positions[i as usize]);
            let n = (b - a).cross(&(c - a));
            let toward = n.dot(&f.towards_viewer());
            match tag.kind {
                FaceKind::Front => assert!(toward > 0.0),
                FaceKind::Back => assert!(toward < 0.0),
                FaceKind::Wall => assert!(toward.abs() < 1e-9),
                FaceKind::Band => unreachable!("a prism has no bands"),
            }
        }
    }

    #[test]
    fn a_pinch_vertex_gets_one_copy_per_wedge() {
        // Two triangles meeting only at vertex 0: a bow tie.
        let mut uv = vec![0.0, 0.0, 1.0, 0.0, 1.0, 1.0, -1.0, 0.0, -1.0, -1.0];
        let mut tris = vec![[0, 1, 2], [0, 3, 4]];
        split_pinches(&mut tris, &mut uv);
        assert_eq!(uv.len(), 12);
        assert_eq!(tris, vec![[0, 1, 2], [5, 3, 4]]);
        assert_eq!((uv[10], uv[11]), (0.0, 0.0));
    }

    #[test]
    fn collinear_points_keep_the_mesh_closed() {
        let ring = Ring::new(vec![
            Point::new(0.0, 0.0),
            Point::new(5.0, 0.0),
            Point::new(10.0, 0.0),
            Point::new(10.0, 10.0),
            Point::new(0.0, 10.0),
            Point::new(0.0, 5.0),
        ])
        .unwrap();
        let m = extrude(
            &Region::new(ring, vec![]),
            1.0,
            0.0,
            &Frame::new(View::Front, 0.0),
        )
        .unwrap();
        assert!(m.open_edges().is_empty());
        assert!((m.volume() - 100.0).abs() < 1e-9);
    }
}
