//! Closed meshes of extruded regions: the solids of the ground truth and of the flat
//! baseline. Written here, independently of the model stage, so that the benchmark does
//! not inherit the bugs of the code it measures.

use clipflip_geom::{Frame, Region, P3};

use crate::assembly::{Assembly, Vec3};
use crate::Error;

/// Appends the solid `region × [w0, w1]` (SVG user space × view-frame depth) to `a`, in
/// the world frame of `frame`: front cap, back cap (triangulated with holes by earcut)
/// and one quad per ring edge, all sharing vertices, oriented outwards.
pub fn extrude_region(
    a: &mut Assembly,
    name: &str,
    region: &Region,
    w0: f64,
    w1: f64,
    frame: &Frame,
) -> Result<(), Error> {
    let err = |message: String| Error::Extrude {
        part: name.to_string(),
        message,
    };
    if !(w0.is_finite() && w1.is_finite() && w1 > w0) {
        return Err(err(format!("empty depth range [{w0}, {w1}]")));
    }
    // Ring points in the view frame's (u, v) = (x, −y).
    let rings: Vec<Vec<[f64; 2]>> = region
        .rings()
        .map(|r| r.points().iter().map(|p| [p.x, -p.y]).collect())
        .collect();
    let mut flat = Vec::new();
    let mut holes = Vec::new();
    for (k, r) in rings.iter().enumerate() {
        if k > 0 {
            holes.push(flat.len() / 2);
        }
        for p in r {
            flat.extend_from_slice(p);
        }
    }
    let n = flat.len() / 2;
    let cap = earcutr::earcut(&flat, &holes, 2)
        .map_err(|e| err(format!("cannot triangulate the cap: {e:?}")))?;
    let uv = |i: usize| [flat[2 * i], flat[2 * i + 1]];

    let world = |p: [f64; 2], w: f64| -> Vec3 {
        let q = frame.to_world(P3::new(p[0], p[1], w));
        [q.x, q.y, q.z]
    };
    // Vertices: front cap 0..n at w1, back cap n..2n at w0.
    let mut verts = Vec::with_capacity(2 * n);
    for i in 0..n {
        verts.push(world(uv(i), w1));
    }
    for i in 0..n {
        verts.push(world(uv(i), w0));
    }
    let mut tris: Vec<[u32; 3]> = Vec::with_capacity(cap.len() * 2 / 3 + 2 * n);
    for t in cap.chunks_exact(3) {
        let (i, j, k) = (t[0], t[1], t[2]);
        let (p, q, r) = (uv(i), uv(j), uv(k));
        let ccw = (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]) > 0.0;
        let (j, k) = if ccw { (j, k) } else { (k, j) };
        tris.push([i as u32, j as u32, k as u32]);
        tris.push([(n + i) as u32, (n + k) as u32, (n + j) as u32]);
    }
    // Sides: outer rings run counter-clockwise in (u, v) and holes clockwise, so the
    // quad (a_back, b_back, b_front, a_front) faces out of the solid for every edge a→b.
    let mut start = 0;
    for r in &rings {
        let m = r.len();
        for e in 0..m {
            let (i, j) = ((start + e) as u32, (start + (e + 1) % m) as u32);
            let (bi, bj) = (i + n as u32, j + n as u32);
            tris.push([bi, bj, j]);
            tris.push([bi, j, i]);
        }
        start += m;
    }
    a.push_solid(name, &verts, &tris);
    Ok(())
}

/// Appends an axis-aligned box `[min, max]` (world frame), oriented outwards.
pub fn box_solid(a: &mut Assembly, name: &str, min: Vec3, max: Vec3) {
    let v = |i: usize| {
        [
            if i & 1 == 0 { min[0] } else { max[0] },
            if i & 2 == 0 { min[1] } else { max[1] },
            if i & 4 == 0 { min[2] } else { max[2] },
        ]
    };
    let verts: Vec<Vec3> = (0..8).map(v).collect();
    let quads = [
        [0, 2, 3, 1], // z = min, facing −Z
        [4, 5, 7, 6], // z = max
        [0, 1, 5, 4], // y = min
        [2, 6, 7, 3], // y = max
        [0, 4, 6, 2], // x = min
        [1, 3, 7, 5], // x = max
    ];
    let mut tris = Vec::new();
    for q in quads {
        tris.push([q[0], q[1], q[2]]);
        tris.push([q[0], q[2], q[3]]);
    }
    a.push_solid(name, &verts, &tris);
}

#[cfg(test)]
mod tests {
    use super::*;
    use clipflip_geom::{Point, Rect, Ring, View};

    #[test]
    fn a_box_has_its_volume() {
        let mut a = Assembly::default();
        box_solid(&mut a, "b", [0.0, 0.0, 0.0], [2.0, 3.0, 4.0]);
        assert!((a.volume(&a.solids[0]) - 24.0).abs() < 1e-9);
    }

    #[test]
    fn extruded_region_with_a_hole_is_closed_and_outward_in_every_view() {
        let outer = Region::rect(Rect::new(0.0, 0.0, 10.0, 10.0));
        let hole = Ring::new(vec![
            Point::new(3.0, 3.0),
            Point::new(7.0, 3.0),
            Point::new(7.0, 7.0),
            Point::new(3.0, 7.0),
        ])
        .unwrap();
        let region = Region::new(outer.outer().clone(), vec![hole]);
        for view in View::ALL {
            let mut a = Assembly::default();
            extrude_region(&mut a, "r", &region, -1.0, 2.0, &Frame::new(view, 30.0)).unwrap();
            let vol = a.volume(&a.solids[0]);
            assert!((vol - 84.0 * 3.0).abs() < 1e-9, "{view}: {vol}");
            // Every directed edge appears once and its reverse once: closed and consistent.
            let mut edges = std::collections::HashMap::new();
            for t in &a.solids[0].triangles {
                for k in 0..3 {
                    *edges.entry((t[k], t[(k + 1) % 3])).or_insert(0) += 1;
                }
            }
            for (&(i, j), &c) in &edges {
                assert_eq!(c, 1);
                assert_eq!(edges.get(&(j, i)), Some(&1));
            }
        }
    }
}
