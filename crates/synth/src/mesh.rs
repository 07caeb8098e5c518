//! Closed triangle meshes of an object's solids, for truth models (`truth.obj` of
//! generated benchmark cases) and guides.

use std::fmt::Write as _;

use clipflip_geom::{Frame, View, P3};

use crate::camera::Camera;
use crate::draw::Framing;
use crate::object::Object;
use crate::solid::{Solid, W3};

/// Triangles of a solid's surface, outward-facing, one closed shell per convex piece.
pub fn triangles(solid: &Solid) -> Vec<[W3; 3]> {
    let mut out = Vec::new();
    match solid {
        Solid::Prism { .. } => {
            for piece in solid.pieces() {
                let n = piece.len() / 2;
                let centroid = piece.iter().fold([0.0; 3], |c, p| {
                    [
                        c[0] + p[0] / piece.len() as f64,
                        c[1] + p[1] / piece.len() as f64,
                        c[2] + p[2] / piece.len() as f64,
                    ]
                });
                let mut push = |a: W3, b: W3, c: W3| {
                    // Orient outward: the normal points away from the piece's centroid.
                    let n = cross(sub(b, a), sub(c, a));
                    let m = [
                        (a[0] + b[0] + c[0]) / 3.0,
                        (a[1] + b[1] + c[1]) / 3.0,
                        (a[2] + b[2] + c[2]) / 3.0,
                    ];
                    if dot(n, sub(m, centroid)) < 0.0 {
                        out.push([a, c, b]);
                    } else {
                        out.push([a, b, c]);
                    }
                };
                for k in 1..n.saturating_sub(1) {
                    push(piece[0], piece[k], piece[k + 1]);
                    push(piece[n], piece[n + k], piece[n + k + 1]);
                }
                for i in 0..n {
                    let j = (i + 1) % n;
                    push(piece[i], piece[j], piece[n + j]);
                    push(piece[i], piece[n + j], piece[n + i]);
                }
            }
        }
        Solid::Ellipsoid { c, r } => {
            const RINGS: usize = 12;
            const SEGS: usize = 24;
            let p = |i: usize, j: usize| -> W3 {
                let th = std::f64::consts::PI * i as f64 / RINGS as f64;
                let ph = std::f64::consts::TAU * j as f64 / SEGS as f64;
                [
                    c[0] + r[0] * th.sin() * ph.cos(),
                    c[1] + r[1] * th.cos(),
                    c[2] + r[2] * th.sin() * ph.sin(),
                ]
            };
            for i in 0..RINGS {
                for j in 0..SEGS {
                    let (a, b, cc, d) = (p(i, j), p(i, j + 1), p(i + 1, j + 1), p(i + 1, j));
                    if i > 0 {
                        out.push([a, cc, b]);
                    }
                    if i + 1 < RINGS {
                        out.push([a, d, cc]);
                    }
                }
            }
        }
    }
    out
}

/// The object as an OBJ in the world frame of a drawing: each part seen through the
/// drawing's camera and framing, so that the model sits on the drawing exactly as the
/// truth of a benchmark case does (DESIGN.md frames; the drawing's axis view is the
/// input view). One `o` per part named by `names[i]`; parts the drawing hides (`None`)
/// are in the model too, as `hidden_<part name>`: the truth is the whole object.
pub fn obj(
    object: &Object,
    camera: &Camera,
    framing: &Framing,
    names: &[Option<String>],
) -> String {
    let frame = Frame::new(camera.view, 0.0);
    let mut out = String::new();
    let mut base = 1usize;
    for (part, name) in object.parts.iter().zip(names) {
        let name = name
            .clone()
            .unwrap_or_else(|| format!("hidden_{}", part.name));
        let tris = triangles(&part.solid);
        let _ = writeln!(out, "o {name}");
        for t in &tris {
            for p in t {
                let i = camera.image(*p);
                let x = framing.scale * i[0] + framing.translate[0];
                let y = framing.scale * i[1] + framing.translate[1];
                let w = framing.scale * camera.depth(*p) - framing.centre;
                let q = frame.to_world(Frame::svg_to_view(clipflip_geom::Point::new(x, y), w));
                let _ = writeln!(out, "v {} {} {}", r6(q.x), r6(q.y), r6(q.z));
            }
        }
        for k in 0..tris.len() {
            let a = base + 3 * k;
            let _ = writeln!(out, "f {} {} {}", a, a + 1, a + 2);
        }
        base += 3 * tris.len();
    }
    out
}

/// A view-frame point of a drawing (for callers that place their own geometry).
pub fn view_point(camera: &Camera, framing: &Framing, p: W3) -> P3 {
    let i = camera.image(p);
    P3::new(
        framing.scale * i[0] + framing.translate[0],
        -(framing.scale * i[1] + framing.translate[1]),
        framing.scale * camera.depth(p) - framing.centre,
    )
}

/// The world frame a drawing's truth is in: its axis view's.
pub fn frame_of(camera: &Camera) -> Frame {
    let v: View = camera.view;
    Frame::new(v, 0.0)
}

fn r6(v: f64) -> f64 {
    (v * 1e6).round() / 1e6
}

fn sub(a: W3, b: W3) -> W3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn cross(a: W3, b: W3) -> W3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn dot(a: W3, b: W3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
