//! Guide files: reading OBJ, PLY (ASCII and binary), STL (ASCII and binary), OFF and
//! glTF/GLB from bytes into a [`Shape`], and writing points and meshes as PLY and OBJ.
//!
//! A file with faces is a [`Mesh`]; a file without faces (an OBJ of `v` lines, a PLY with
//! no `face` element, an OFF with no faces, a glTF of `POINTS` primitives) is a
//! [`PointCloud`], with its normals when it has them. Polygons are split into triangle
//! fans. glTF node transforms are applied; external buffer files are not read (the
//! library takes bytes, not paths): use a `.glb` or embedded `data:` buffers.

use std::io::{BufReader, Cursor};

use clipflip_geom::{P3, V3};

use crate::mesh::{Mesh, PointCloud, Shape};
use crate::{Error, GuideSample};

/// A guide file format.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Format {
    Obj,
    Ply,
    Stl,
    Off,
    /// glTF JSON (`.gltf`) or binary (`.glb`); told apart by the bytes.
    Gltf,
}

impl Format {
    pub fn name(self) -> &'static str {
        match self {
            Format::Obj => "OBJ",
            Format::Ply => "PLY",
            Format::Stl => "STL",
            Format::Off => "OFF",
            Format::Gltf => "glTF",
        }
    }

    /// The format of a file: from its extension when it has a known one, else from its
    /// first bytes.
    pub fn detect(name: &str, bytes: &[u8]) -> Option<Format> {
        let ext = name
            .rsplit_once('.')
            .map(|(_, e)| e.to_ascii_lowercase())
            .unwrap_or_default();
        match ext.as_str() {
            "obj" => return Some(Format::Obj),
            "ply" => return Some(Format::Ply),
            "stl" => return Some(Format::Stl),
            "off" => return Some(Format::Off),
            "gltf" | "glb" => return Some(Format::Gltf),
            _ => {}
        }
        let head = &bytes[..bytes.len().min(512)];
        let text = String::from_utf8_lossy(head);
        let t = text.trim_start();
        if head.starts_with(b"glTF") || t.starts_with('{') {
            Some(Format::Gltf)
        } else if t.starts_with("ply") {
            Some(Format::Ply)
        } else if t.starts_with("OFF") || t.starts_with("COFF") || t.starts_with("NOFF") {
            Some(Format::Off)
        } else if t.starts_with("solid") || binary_stl_size_matches(bytes) {
            Some(Format::Stl)
        } else if t
            .lines()
            .any(|l| l.starts_with("v ") || l.starts_with("o ") || l.starts_with("vn "))
        {
            Some(Format::Obj)
        } else {
            None
        }
    }
}

fn binary_stl_size_matches(bytes: &[u8]) -> bool {
    if bytes.len() < 84 {
        return false;
    }
    let n = u32::from_le_bytes([bytes[80], bytes[81], bytes[82], bytes[83]]) as usize;
    bytes.len() == 84 + 50 * n
}

/// Reads a guide file. `name` is only used to detect the format (when `format` is
/// `None`) and in error messages.
pub fn read_shape(name: &str, bytes: &[u8], format: Option<Format>) -> Result<Shape, Error> {
    let format = match format.or_else(|| Format::detect(name, bytes)) {
        Some(f) => f,
        None => {
            return Err(Error::UnknownFormat {
                name: name.to_string(),
            })
        }
    };
    let parse = |message: String| Error::Parse {
        name: name.to_string(),
        format: format.name(),
        message,
    };
    let shape = match format {
        Format::Obj => read_obj(bytes).map_err(parse)?,
        Format::Ply => read_ply(bytes).map_err(parse)?,
        Format::Stl => read_stl(bytes).map_err(parse)?,
        Format::Off => read_off(bytes).map_err(parse)?,
        Format::Gltf => read_gltf(bytes).map_err(parse)?,
    };
    check(name, shape)
}

/// Drops nothing silently: non-finite coordinates and out-of-range indices are errors.
fn check(name: &str, shape: Shape) -> Result<Shape, Error> {
    if shape.points().is_empty() {
        return Err(Error::Empty {
            name: name.to_string(),
        });
    }
    if let Some(i) = shape
        .points()
        .iter()
        .position(|p| !p.coords.iter().all(|c| c.is_finite()))
    {
        return Err(Error::Parse {
            name: name.to_string(),
            format: "points",
            message: format!("vertex {i} is not finite"),
        });
    }
    match shape {
        Shape::Mesh(m) => {
            let count = m.positions.len();
            for (face, t) in m.triangles.iter().enumerate() {
                if let Some(&index) = t.iter().find(|&&i| i as usize >= count) {
                    return Err(Error::BadIndex {
                        name: name.to_string(),
                        face,
                        index: index as usize,
                        count,
                    });
                }
            }
            if m.triangles.is_empty() {
                Ok(Shape::Points(PointCloud {
                    points: m.positions,
                    normals: None,
                }))
            } else {
                Ok(Shape::Mesh(m))
            }
        }
        Shape::Points(mut c) => {
            if let Some(ns) = &mut c.normals {
                if ns.len() != c.points.len() {
                    c.normals = None;
                } else {
                    for n in ns.iter_mut() {
                        let l = n.norm();
                        *n = if l.is_finite() && l > 0.0 {
                            *n / l
                        } else {
                            V3::zeros()
                        };
                    }
                    // A cloud whose normals are all zero has none.
                    if ns.iter().all(|n| n.norm() == 0.0) {
                        c.normals = None;
                    }
                }
            }
            Ok(Shape::Points(c))
        }
    }
}

fn fan(poly: &[u32], out: &mut Vec<[u32; 3]>) {
    for k in 1..poly.len().saturating_sub(1) {
        out.push([poly[0], poly[k], poly[k + 1]]);
    }
}

fn read_obj(bytes: &[u8]) -> Result<Shape, String> {
    let text = std::str::from_utf8(bytes).map_err(|e| format!("not UTF-8 text: {e}"))?;
    let has_faces = text.lines().any(|l| l.trim_start().starts_with("f "));
    if !has_faces {
        // A point cloud: tobj keeps only vertices that faces use, so read `v`/`vn` here.
        let mut points = Vec::new();
        let mut normals = Vec::new();
        for (n, line) in text.lines().enumerate() {
            let mut it = line.split_whitespace();
            let key = it.next();
            if key != Some("v") && key != Some("vn") {
                continue;
            }
            let c: Vec<f64> = it
                .take(3)
                .map(|s| s.parse::<f64>())
                .collect::<Result<_, _>>()
                .map_err(|e| format!("line {}: {e}", n + 1))?;
            if c.len() < 3 {
                return Err(format!("line {}: fewer than 3 coordinates", n + 1));
            }
            if key == Some("v") {
                points.push(P3::new(c[0], c[1], c[2]));
            } else {
                normals.push(V3::new(c[0], c[1], c[2]));
            }
        }
        let normals = (normals.len() == points.len() && !normals.is_empty()).then_some(normals);
        return Ok(Shape::Points(PointCloud { points, normals }));
    }
    let opts = tobj::LoadOptions {
        triangulate: true,
        ignore_points: true,
        ignore_lines: true,
        ..Default::default()
    };
    let mut reader = BufReader::new(Cursor::new(bytes));
    let (models, _) =
        tobj::load_obj_buf(&mut reader, &opts, |_| Err(tobj::LoadError::OpenFileFailed))
            .map_err(|e| e.to_string())?;
    let mut mesh = Mesh::default();
    for m in models {
        let base = mesh.positions.len() as u32;
        mesh.positions.extend(
            m.mesh
                .positions
                .chunks_exact(3)
                .map(|c| P3::new(c[0] as f64, c[1] as f64, c[2] as f64)),
        );
        mesh.triangles.extend(
            m.mesh
                .indices
                .chunks_exact(3)
                .map(|t| [base + t[0], base + t[1], base + t[2]]),
        );
    }
    Ok(Shape::Mesh(mesh))
}

fn read_ply(bytes: &[u8]) -> Result<Shape, String> {
    use ply_rs_bw::parser::Parser;
    use ply_rs_bw::ply::{DefaultElement, Property};
    let parser = Parser::<DefaultElement>::new();
    let mut cursor = Cursor::new(bytes);
    let ply = parser.read_ply(&mut cursor).map_err(|e| e.to_string())?;
    let scalar = |p: &Property| -> Option<f64> {
        Some(match *p {
            Property::Char(v) => v as f64,
            Property::UChar(v) => v as f64,
            Property::Short(v) => v as f64,
            Property::UShort(v) => v as f64,
            Property::Int(v) => v as f64,
            Property::UInt(v) => v as f64,
            Property::Float(v) => v as f64,
            Property::Double(v) => v,
            _ => return None,
        })
    };
    let list = |p: &Property| -> Option<Vec<i64>> {
        Some(match p {
            Property::ListChar(v) => v.iter().map(|&x| x as i64).collect(),
            Property::ListUChar(v) => v.iter().map(|&x| x as i64).collect(),
            Property::ListShort(v) => v.iter().map(|&x| x as i64).collect(),
            Property::ListUShort(v) => v.iter().map(|&x| x as i64).collect(),
            Property::ListInt(v) => v.iter().map(|&x| x as i64).collect(),
            Property::ListUInt(v) => v.iter().map(|&x| x as i64).collect(),
            _ => return None,
        })
    };
    let vertices = ply.payload.get("vertex").ok_or("no `vertex` element")?;
    let mut points = Vec::with_capacity(vertices.len());
    let mut normals = Vec::with_capacity(vertices.len());
    let mut has_normals = true;
    for (i, v) in vertices.iter().enumerate() {
        let get = |k: &str| v.get(k).and_then(scalar);
        let (Some(x), Some(y), Some(z)) = (get("x"), get("y"), get("z")) else {
            return Err(format!("vertex {i} has no numeric x, y, z"));
        };
        points.push(P3::new(x, y, z));
        match (get("nx"), get("ny"), get("nz")) {
            (Some(a), Some(b), Some(c)) => normals.push(V3::new(a, b, c)),
            _ => has_normals = false,
        }
    }
    let mut triangles = Vec::new();
    if let Some(faces) = ply.payload.get("face") {
        for (i, f) in faces.iter().enumerate() {
            let idx = f
                .get("vertex_indices")
                .or_else(|| f.get("vertex_index"))
                .and_then(list)
                .ok_or_else(|| format!("face {i} has no vertex_indices list"))?;
            if idx.iter().any(|&k| k < 0 || k > u32::MAX as i64) {
                return Err(format!("face {i} has a negative or huge index"));
            }
            let idx: Vec<u32> = idx.iter().map(|&k| k as u32).collect();
            fan(&idx, &mut triangles);
        }
    }
    if triangles.is_empty() {
        Ok(Shape::Points(PointCloud {
            points,
            normals: has_normals.then_some(normals),
        }))
    } else {
        Ok(Shape::Mesh(Mesh {
            positions: points,
            triangles,
        }))
    }
}

fn read_stl(bytes: &[u8]) -> Result<Shape, String> {
    let mut cursor = Cursor::new(bytes);
    let m = stl_io::read_stl(&mut cursor).map_err(|e| e.to_string())?;
    Ok(Shape::Mesh(Mesh {
        positions: m
            .vertices
            .iter()
            .map(|v| P3::new(v.0[0] as f64, v.0[1] as f64, v.0[2] as f64))
            .collect(),
        triangles: m
            .faces
            .iter()
            .map(|f| f.vertices.map(|i| i as u32))
            .collect(),
    }))
}

fn read_off(bytes: &[u8]) -> Result<Shape, String> {
    let text = std::str::from_utf8(bytes).map_err(|e| format!("not UTF-8 text: {e}"))?;
    let (verts, faces) = parse_off(text)?;
    let mut triangles = Vec::new();
    for f in &faces {
        fan(f, &mut triangles);
    }
    Ok(Shape::Mesh(Mesh {
        positions: verts,
        triangles,
    }))
}

/// The vertices and faces of an OFF file (`OFF`, `COFF`, `NOFF` headers; colours and
/// normals after the coordinates are skipped; `#` starts a comment).
pub(crate) fn parse_off(text: &str) -> Result<(Vec<P3>, Vec<Vec<u32>>), String> {
    let mut lines = text
        .lines()
        .map(|l| l.split('#').next().unwrap_or("").trim())
        .filter(|l| !l.is_empty());
    let header = lines.next().ok_or("empty file")?;
    if !header
        .split_whitespace()
        .next()
        .is_some_and(|h| h.ends_with("OFF"))
    {
        return Err(format!("the header is `{header}`, not OFF"));
    }
    // Vertex lines may carry extras (colours), so read them line by line.
    let counts: Vec<usize> = if header.split_whitespace().count() > 1 {
        header
            .split_whitespace()
            .skip(1)
            .map(|s| s.parse())
            .collect::<Result<_, _>>()
    } else {
        lines
            .next()
            .ok_or("no counts line")?
            .split_whitespace()
            .map(|s| s.parse())
            .collect::<Result<_, _>>()
    }
    .map_err(|e| format!("bad counts line: {e}"))?;
    let (nv, nf) = match counts[..] {
        [nv, nf, ..] => (nv, nf),
        [nv] => (nv, 0),
        _ => return Err("bad counts line".into()),
    };
    let mut verts = Vec::with_capacity(nv.min(1 << 24));
    for i in 0..nv {
        let l = lines.next().ok_or(format!("vertex {i} is missing"))?;
        let c: Vec<f64> = l
            .split_whitespace()
            .take(3)
            .map(|s| s.parse())
            .collect::<Result<_, _>>()
            .map_err(|e| format!("vertex {i}: {e}"))?;
        if c.len() < 3 {
            return Err(format!("vertex {i}: fewer than 3 coordinates"));
        }
        verts.push(P3::new(c[0], c[1], c[2]));
    }
    let mut faces = Vec::with_capacity(nf.min(1 << 24));
    for i in 0..nf {
        let l = lines.next().ok_or(format!("face {i} is missing"))?;
        let mut it = l.split_whitespace().map(|s| s.parse::<u32>());
        let n = it
            .next()
            .ok_or(format!("face {i} is empty"))?
            .map_err(|e| format!("face {i}: {e}"))? as usize;
        let idx: Vec<u32> = it
            .take(n)
            .collect::<Result<_, _>>()
            .map_err(|e| format!("face {i}: {e}"))?;
        if idx.len() < n {
            return Err(format!("face {i} has fewer than {n} indices"));
        }
        faces.push(idx);
    }
    Ok((verts, faces))
}

fn read_gltf(bytes: &[u8]) -> Result<Shape, String> {
    let g = gltf::Gltf::from_slice(bytes).map_err(|e| e.to_string())?;
    let mut buffers: Vec<Vec<u8>> = Vec::new();
    for b in g.buffers() {
        let data = match b.source() {
            gltf::buffer::Source::Bin => g.blob.clone().ok_or("the GLB has no BIN chunk")?,
            gltf::buffer::Source::Uri(uri) => match uri.split_once(";base64,") {
                Some((head, data)) if head.starts_with("data:") => base64_decode(data)
                    .ok_or_else(|| format!("buffer {} has a bad base64 data URI", b.index()))?,
                _ => {
                    return Err(format!(
                        "buffer {} is an external file `{uri}`; use a .glb or embedded data",
                        b.index()
                    ))
                }
            },
        };
        buffers.push(data);
    }
    let mut mesh = Mesh::default();
    let mut cloud = PointCloud::default();
    let mut cloud_normals: Vec<V3> = Vec::new();
    let mut all_normals = true;
    let scene_nodes: Vec<gltf::Node> = match g.default_scene().or_else(|| g.scenes().next()) {
        Some(s) => s.nodes().collect(),
        None => g.nodes().collect(),
    };
    let mut stack: Vec<(gltf::Node, nalgebra::Matrix4<f64>)> = scene_nodes
        .into_iter()
        .map(|n| (n, nalgebra::Matrix4::identity()))
        .collect();
    while let Some((node, parent)) = stack.pop() {
        let local = nalgebra::Matrix4::from(node.transform().matrix()).cast::<f64>();
        let m = parent * local;
        for c in node.children() {
            stack.push((c, m));
        }
        let Some(gm) = node.mesh() else { continue };
        let normal_m = m
            .fixed_view::<3, 3>(0, 0)
            .try_inverse()
            .map(|i| i.transpose())
            .unwrap_or_else(nalgebra::Matrix3::identity);
        for prim in gm.primitives() {
            let reader = prim.reader(|b| buffers.get(b.index()).map(|v| v.as_slice()));
            let Some(pos) = reader.read_positions() else {
                continue;
            };
            let pts: Vec<P3> = pos
                .map(|p| {
                    let q = m * nalgebra::Vector4::new(p[0] as f64, p[1] as f64, p[2] as f64, 1.0);
                    P3::new(q.x, q.y, q.z)
                })
                .collect();
            let n = pts.len() as u32;
            let idx: Vec<u32> = match reader.read_indices() {
                Some(i) => i.into_u32().collect(),
                None => (0..n).collect(),
            };
            use gltf::mesh::Mode;
            let tris: Vec<[u32; 3]> = match prim.mode() {
                Mode::Triangles => idx.chunks_exact(3).map(|t| [t[0], t[1], t[2]]).collect(),
                Mode::TriangleStrip => (2..idx.len())
                    .map(|k| {
                        if k % 2 == 0 {
                            [idx[k - 2], idx[k - 1], idx[k]]
                        } else {
                            [idx[k - 1], idx[k - 2], idx[k]]
                        }
                    })
                    .collect(),
                Mode::TriangleFan => (2..idx.len())
                    .map(|k| [idx[0], idx[k - 1], idx[k]])
                    .collect(),
                Mode::Points => {
                    let ns: Option<Vec<V3>> = reader.read_normals().map(|r| {
                        r.map(|v| normal_m * V3::new(v[0] as f64, v[1] as f64, v[2] as f64))
                            .collect()
                    });
                    match ns {
                        Some(ns) if ns.len() == pts.len() => cloud_normals.extend(ns),
                        _ => all_normals = false,
                    }
                    cloud.points.extend(pts);
                    continue;
                }
                _ => continue, // lines carry no surface
            };
            if tris.iter().flatten().any(|&i| i >= n) {
                return Err(format!(
                    "mesh `{}` has an index out of range",
                    gm.name().unwrap_or("")
                ));
            }
            let base = mesh.positions.len() as u32;
            // A mirroring transform flips the winding.
            let mirror = m.fixed_view::<3, 3>(0, 0).determinant() < 0.0;
            mesh.positions.extend(pts);
            mesh.triangles.extend(tris.into_iter().map(|t| {
                if mirror {
                    [base + t[0], base + t[2], base + t[1]]
                } else {
                    [base + t[0], base + t[1], base + t[2]]
                }
            }));
        }
    }
    if !mesh.triangles.is_empty() {
        Ok(Shape::Mesh(mesh))
    } else {
        cloud.normals = (all_normals && !cloud_normals.is_empty()).then_some(cloud_normals);
        Ok(Shape::Points(cloud))
    }
}

fn base64_decode(s: &str) -> Option<Vec<u8>> {
    let val = |c: u8| -> Option<u32> {
        Some(match c {
            b'A'..=b'Z' => c - b'A',
            b'a'..=b'z' => c - b'a' + 26,
            b'0'..=b'9' => c - b'0' + 52,
            b'+' | b'-' => 62,
            b'/' | b'_' => 63,
            _ => return None,
        } as u32)
    };
    let mut out = Vec::with_capacity(s.len() * 3 / 4);
    let mut acc = 0u32;
    let mut bits = 0;
    for c in s.bytes().filter(|c| !c.is_ascii_whitespace() && *c != b'=') {
        acc = (acc << 6) | val(c)?;
        bits += 6;
        if bits >= 8 {
            bits -= 8;
            out.push((acc >> bits) as u8);
            acc &= (1 << bits) - 1;
        }
    }
    Some(out)
}

/// Binary little-endian PLY of points, with normals (`nx ny nz`) when every sample has
/// one (missing normals are written as zero vectors when only some have one).
pub fn write_ply_points(samples: &[GuideSample]) -> Vec<u8> {
    let with_normals = samples.iter().any(|s| s.n.is_some());
    let mut out = format!(
        "ply\nformat binary_little_endian 1.0\ncomment ClipFlip guide samples\nelement vertex {}\nproperty float x\nproperty float y\nproperty float z\n",
        samples.len()
    );
    if with_normals {
        out.push_str("property float nx\nproperty float ny\nproperty float nz\n");
    }
    out.push_str("end_header\n");
    let mut bytes = out.into_bytes();
    for s in samples {
        for c in s.p.coords.iter() {
            bytes.extend((*c as f32).to_le_bytes());
        }
        if with_normals {
            let n = s.n.unwrap_or_else(V3::zeros);
            for c in n.iter() {
                bytes.extend((*c as f32).to_le_bytes());
            }
        }
    }
    bytes
}

/// Binary little-endian PLY of a triangle mesh.
pub fn write_ply_mesh(mesh: &Mesh) -> Vec<u8> {
    let head = format!(
        "ply\nformat binary_little_endian 1.0\ncomment ClipFlip guide surface\nelement vertex {}\nproperty float x\nproperty float y\nproperty float z\nelement face {}\nproperty list uchar int vertex_indices\nend_header\n",
        mesh.positions.len(),
        mesh.triangles.len()
    );
    let mut bytes = head.into_bytes();
    for p in &mesh.positions {
        for c in p.coords.iter() {
            bytes.extend((*c as f32).to_le_bytes());
        }
    }
    for t in &mesh.triangles {
        bytes.push(3);
        for i in t {
            bytes.extend((*i as i32).to_le_bytes());
        }
    }
    bytes
}

/// OBJ of a triangle mesh (written by hand: `v` and `f` lines, 1-based).
pub fn write_obj_mesh(mesh: &Mesh) -> Vec<u8> {
    use std::fmt::Write;
    let mut s = String::from("# ClipFlip guide surface\no guide\n");
    for p in &mesh.positions {
        let _ = writeln!(s, "v {} {} {}", p.x as f32, p.y as f32, p.z as f32);
    }
    for t in &mesh.triangles {
        let _ = writeln!(s, "f {} {} {}", t[0] + 1, t[1] + 1, t[2] + 1);
    }
    s.into_bytes()
}

/// OBJ of points (`v` lines, and `vn` lines when every sample has a normal).
pub fn write_obj_points(samples: &[GuideSample]) -> Vec<u8> {
    use std::fmt::Write;
    let mut s = String::from("# ClipFlip guide samples\n");
    for g in samples {
        let _ = writeln!(s, "v {} {} {}", g.p.x as f32, g.p.y as f32, g.p.z as f32);
    }
    if samples.iter().all(|g| g.n.is_some()) {
        for g in samples {
            let n = g.n.unwrap_or_else(V3::zeros);
            let _ = writeln!(s, "vn {} {} {}", n.x as f32, n.y as f32, n.z as f32);
        }
    }
    s.into_bytes()
}
