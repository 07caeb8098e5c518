//! Helpers shared by the guide tests: writing a mesh in every format by hand.

#![allow(dead_code)]

use std::fmt::Write;
use std::path::PathBuf;

use clipflip_clipart::{Clipart, ParseOptions};
use clipflip_guide::Mesh;
use clipflip_structure::{Annotations, Structure};

pub fn obj(m: &Mesh) -> Vec<u8> {
    let mut s = String::from("# cube\no cube\n");
    for p in &m.positions {
        writeln!(s, "v {} {} {}", p.x, p.y, p.z).unwrap();
    }
    for t in &m.triangles {
        writeln!(s, "f {} {} {}", t[0] + 1, t[1] + 1, t[2] + 1).unwrap();
    }
    s.into_bytes()
}

pub fn ply_ascii(m: &Mesh) -> Vec<u8> {
    let mut s = format!(
        "ply\nformat ascii 1.0\nelement vertex {}\nproperty double x\nproperty double y\nproperty double z\nelement face {}\nproperty list uchar uint vertex_indices\nend_header\n",
        m.positions.len(),
        m.triangles.len()
    );
    for p in &m.positions {
        writeln!(s, "{} {} {}", p.x, p.y, p.z).unwrap();
    }
    for t in &m.triangles {
        writeln!(s, "3 {} {} {}", t[0], t[1], t[2]).unwrap();
    }
    s.into_bytes()
}

pub fn off(m: &Mesh) -> Vec<u8> {
    let mut s = format!(
        "OFF\n# a comment\n{} {} 0\n",
        m.positions.len(),
        m.triangles.len()
    );
    for p in &m.positions {
        writeln!(s, "{} {} {}", p.x, p.y, p.z).unwrap();
    }
    for t in &m.triangles {
        writeln!(s, "3 {} {} {}", t[0], t[1], t[2]).unwrap();
    }
    s.into_bytes()
}

pub fn stl_ascii(m: &Mesh) -> Vec<u8> {
    let mut s = String::from("solid cube\n");
    for t in 0..m.triangles.len() {
        let n = m.face_cross(t).normalize();
        writeln!(s, "facet normal {} {} {}\nouter loop", n.x, n.y, n.z).unwrap();
        for p in m.triangle(t) {
            writeln!(s, "vertex {} {} {}", p.x, p.y, p.z).unwrap();
        }
        s.push_str("endloop\nendfacet\n");
    }
    s.push_str("endsolid cube\n");
    s.into_bytes()
}

pub fn stl_binary(m: &Mesh) -> Vec<u8> {
    let mut b = vec![0u8; 80];
    b.extend((m.triangles.len() as u32).to_le_bytes());
    for t in 0..m.triangles.len() {
        let n = m.face_cross(t).normalize();
        for c in [n.x, n.y, n.z] {
            b.extend((c as f32).to_le_bytes());
        }
        for p in m.triangle(t) {
            for c in [p.x, p.y, p.z] {
                b.extend((c as f32).to_le_bytes());
            }
        }
        b.extend([0u8, 0]);
    }
    b
}

/// `(json, bin)` of a one-mesh glTF with a node transform `translation`.
fn gltf_parts(m: &Mesh, uri: Option<String>, translation: [f64; 3]) -> (String, Vec<u8>) {
    let mut bin = Vec::new();
    for p in &m.positions {
        for c in [p.x, p.y, p.z] {
            bin.extend((c as f32).to_le_bytes());
        }
    }
    let pos_len = bin.len();
    for t in &m.triangles {
        for i in t {
            bin.extend(i.to_le_bytes());
        }
    }
    let idx_len = bin.len() - pos_len;
    let (lo, hi) = m
        .positions
        .iter()
        .fold(([f64::MAX; 3], [f64::MIN; 3]), |(lo, hi), p| {
            (
                [lo[0].min(p.x), lo[1].min(p.y), lo[2].min(p.z)],
                [hi[0].max(p.x), hi[1].max(p.y), hi[2].max(p.z)],
            )
        });
    let uri = uri.map(|u| format!(r#","uri":"{u}""#)).unwrap_or_default();
    let json = format!(
        r#"{{"asset":{{"version":"2.0"}},"scene":0,"scenes":[{{"nodes":[0]}}],
"nodes":[{{"mesh":0,"translation":[{},{},{}]}}],
"meshes":[{{"primitives":[{{"attributes":{{"POSITION":0}},"indices":1}}]}}],
"buffers":[{{"byteLength":{}{uri}}}],
"bufferViews":[{{"buffer":0,"byteOffset":0,"byteLength":{pos_len}}},{{"buffer":0,"byteOffset":{pos_len},"byteLength":{idx_len}}}],
"accessors":[{{"bufferView":0,"componentType":5126,"count":{},"type":"VEC3","min":[{},{},{}],"max":[{},{},{}]}},
{{"bufferView":1,"componentType":5125,"count":{},"type":"SCALAR"}}]}}"#,
        translation[0],
        translation[1],
        translation[2],
        bin.len(),
        m.positions.len(),
        lo[0],
        lo[1],
        lo[2],
        hi[0],
        hi[1],
        hi[2],
        m.triangles.len() * 3
    );
    (json, bin)
}

pub fn glb(m: &Mesh, translation: [f64; 3]) -> Vec<u8> {
    let (json, mut bin) = gltf_parts(m, None, translation);
    let mut json = json.into_bytes();
    while json.len() % 4 != 0 {
        json.push(b' ');
    }
    while bin.len() % 4 != 0 {
        bin.push(0);
    }
    let total = 12 + 8 + json.len() + 8 + bin.len();
    let mut out = Vec::new();
    out.extend(b"glTF");
    out.extend(2u32.to_le_bytes());
    out.extend((total as u32).to_le_bytes());
    out.extend((json.len() as u32).to_le_bytes());
    out.extend(b"JSON");
    out.extend(&json);
    out.extend((bin.len() as u32).to_le_bytes());
    out.extend(b"BIN\0");
    out.extend(&bin);
    out
}

pub fn gltf_embedded(m: &Mesh, translation: [f64; 3]) -> Vec<u8> {
    let (_, bin) = gltf_parts(m, None, translation);
    let uri = format!("data:application/octet-stream;base64,{}", base64(&bin));
    gltf_parts(m, Some(uri), translation).0.into_bytes()
}

fn base64(data: &[u8]) -> String {
    const A: &[u8] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut s = String::new();
    for chunk in data.chunks(3) {
        let b = [
            chunk[0],
            *chunk.get(1).unwrap_or(&0),
            *chunk.get(2).unwrap_or(&0),
        ];
        let n = (b[0] as u32) << 16 | (b[1] as u32) << 8 | b[2] as u32;
        for k in 0..4 {
            if k <= chunk.len() {
                s.push(A[((n >> (18 - 6 * k)) & 63) as usize] as char);
            } else {
                s.push('=');
            }
        }
    }
    s
}

pub fn clipart(svg: &str) -> Clipart {
    Clipart::from_svg(svg.as_bytes(), &ParseOptions::default()).unwrap()
}

pub fn structure(c: &Clipart, json: &str) -> Structure {
    Structure::resolve(&Annotations::from_json(json).unwrap(), c).unwrap()
}

/// A file of the repository's `fixtures/`.
pub fn fixture(rel: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../fixtures")
        .join(rel)
}
