use clipflip_clipart::PartId;
use clipflip_geom::{Region, Rgba, P3};
use serde::{Deserialize, Serialize};

use crate::profile::Levels;
use crate::Tone;
use clipflip_structure::Profile;

/// What a triangle is part of.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum FaceKind {
    /// The cap facing the input viewer, at `w = z + d/2`.
    Front,
    /// The cap facing away, at `w = z − d/2`.
    Back,
    /// A side wall (one planar quad per boundary edge of the cap, two triangles).
    Wall,
    /// A facet of a profiled part's curved surface (see [`Mesh::facets`]).
    Band,
}

/// The tag of one triangle.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct FaceTag {
    pub kind: FaceKind,
    /// For walls, the index of the wall quad in [`Mesh::walls`]; for a profiled part's
    /// caps and bands, the index of the facet in [`Mesh::facets`]; else 0.
    pub wall: u32,
    pub tone: Tone,
}

/// An indexed triangle mesh in the world frame.
///
/// Closed and consistently oriented: every edge is used by exactly two triangles, once in
/// each direction, and triangles run counter-clockwise seen from outside.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Mesh {
    pub positions: Vec<P3>,
    pub triangles: Vec<[u32; 3]>,
    /// One tag per triangle.
    pub tags: Vec<FaceTag>,
    /// The wall quads, each as `[a_back, b_back, b_front, a_front]` vertex indices, counter-
    /// clockwise from outside.
    pub walls: Vec<[u32; 4]>,
    /// A profiled part's planar faces other than walls: its caps and the facets of its
    /// curved bands. Empty for a prism, whose caps are its region.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub facets: Vec<Facet>,
    /// Whether a profiled part's solid is convex: the plane of every facet and wall has
    /// every vertex on its inner side (see [`Mesh::supports_every_plane`]). Its faces
    /// facing a camera then never hide each other. False for a prism, whose convexity
    /// follows from its region.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub convex: bool,
}

/// Most `faces × vertices` for which [`Mesh::supports_every_plane`] checks convexity
/// (a few milliseconds).
pub const CONVEXITY_CHECK_LIMIT: usize = 4_000_000;

/// One planar face of a profiled part.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Facet {
    /// Vertex indices: the outer ring first, then holes; counter-clockwise seen from
    /// outside (holes clockwise).
    pub rings: Vec<Vec<u32>>,
    pub tone: Tone,
    /// `Front` or `Back` for the flat caps, `Band` for the curved surface.
    pub kind: FaceKind,
}

impl Mesh {
    /// The edges used by other than exactly one triangle in each direction (empty for a
    /// closed, consistently oriented mesh).
    pub fn open_edges(&self) -> Vec<(u32, u32)> {
        let mut count: std::collections::HashMap<(u32, u32), i32> = Default::default();
        for t in &self.triangles {
            for k in 0..3 {
                let (a, b) = (t[k], t[(k + 1) % 3]);
                *count.entry((a, b)).or_default() += 1;
            }
        }
        let mut bad: Vec<(u32, u32)> = count
            .iter()
            .filter(|(&(a, b), &n)| n != 1 || count.get(&(b, a)) != Some(&1))
            .map(|(&e, _)| e)
            .collect();
        bad.sort_unstable();
        bad
    }

    /// Whether every vertex lies on the inner side of the plane of every facet and wall
    /// (to `tol`, a distance): the definition of a convex polyhedron, checked directly,
    /// in `O(faces × vertices)`; false past [`CONVEXITY_CHECK_LIMIT`] of that product
    /// (such a part keeps its faces' tests against each other: slower, never wrong).
    pub fn supports_every_plane(&self, tol: f64) -> bool {
        let faces = self.facets.len() + self.walls.len();
        if faces == 0 || faces.saturating_mul(self.positions.len()) > CONVEXITY_CHECK_LIMIT {
            return false;
        }
        let rings = self
            .facets
            .iter()
            .map(|f| f.rings[0].as_slice())
            .chain(self.walls.iter().map(|w| w.as_slice()));
        rings.into_iter().all(|ring| {
            let n = self.normal_of(ring);
            let len = n.norm();
            // Zero or NaN: a degenerate face proves nothing.
            if len.is_nan() || len <= 0.0 {
                return false;
            }
            let n = n / len;
            let o = self.positions[ring[0] as usize];
            self.positions.iter().all(|q| n.dot(&(q - o)) <= tol)
        })
    }

    /// Newell's normal of a ring of vertex indices: area-weighted, outward for a
    /// counter-clockwise ring, robust for any planar polygon.
    pub fn normal_of(&self, ring: &[u32]) -> clipflip_geom::V3 {
        let mut n = clipflip_geom::V3::zeros();
        for i in 0..ring.len() {
            let (a, b) = (
                self.positions[ring[i] as usize],
                self.positions[ring[(i + 1) % ring.len()] as usize],
            );
            n += clipflip_geom::V3::new(
                (a.y - b.y) * (a.z + b.z),
                (a.z - b.z) * (a.x + b.x),
                (a.x - b.x) * (a.y + b.y),
            );
        }
        n
    }

    /// Adds the wall quad `q` (`[a_back, b_back, b_front, a_front]`) in `tone`, with its
    /// two triangles.
    pub(crate) fn push_wall(&mut self, q: [u32; 4], tone: Tone) {
        let tag = FaceTag {
            kind: FaceKind::Wall,
            wall: self.walls.len() as u32,
            tone,
        };
        self.walls.push(q);
        self.triangles.push([q[0], q[1], q[2]]);
        self.triangles.push([q[0], q[2], q[3]]);
        self.tags.extend([tag, tag]);
    }

    /// Signed volume (positive for outward-facing triangles).
    pub fn volume(&self) -> f64 {
        self.triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| self.positions[i as usize].coords);
                a.dot(&b.cross(&c)) / 6.0
            })
            .sum()
    }

    /// Bounding box `(min, max)` of the positions; `None` when empty.
    pub fn bounds(&self) -> Option<(P3, P3)> {
        let mut it = self.positions.iter();
        let first = *it.next()?;
        Some(it.fold((first, first), |(lo, hi), p| {
            (
                P3::new(lo.x.min(p.x), lo.y.min(p.y), lo.z.min(p.z)),
                P3::new(hi.x.max(p.x), hi.y.max(p.y), hi.z.max(p.z)),
            )
        }))
    }
}

/// One part instance as a solid.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct InstanceMesh {
    /// The instance id (`part` or `part@k`).
    pub id: String,
    /// Index into [`clipflip_structure::Structure::instances`].
    pub instance: usize,
    /// Index into the clipart's parts.
    pub part: usize,
    pub part_id: PartId,
    /// The part's fill (white for a line-art part that has none).
    pub fill: Rgba,
    /// The part's region in SVG user space (the caps' outline).
    pub region: Region,
    /// `w` of the front cap (towards the input viewer) and of the back cap.
    pub front: f64,
    pub back: f64,
    pub mesh: Mesh,
    /// The profile it was built with (`Flat` where a profile could not be built).
    pub profile: Profile,
    /// That profile as sampled (empty when flat).
    pub levels: Levels,
}

impl InstanceMesh {
    /// `w` of the front surface over a point of the region (SVG user space): the front
    /// cap's for a prism, the profile's height at the point's distance to the outline
    /// for a profiled part.
    pub fn front_at(&self, p: clipflip_geom::Point) -> f64 {
        if self.levels.0.is_empty() {
            return self.front;
        }
        let (mid, half) = (
            0.5 * (self.front + self.back),
            0.5 * (self.front - self.back),
        );
        mid + half * self.levels.height_at(self.region.distance_to_outline(p))
    }
}
