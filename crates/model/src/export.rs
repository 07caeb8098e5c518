//! Model → bytes: glTF binary (`.glb`), Wavefront OBJ + MTL, and PLY. All written by hand
//! from the plain model; nothing here touches a file.

use std::fmt::Write as _;

use clipflip_geom::{Decimals, Rgba};
use serde_json::{json, Value};

use crate::Model;

/// The name an instance gets in OBJ `o` lines and MTL materials: its id with white space
/// replaced by `_` (OBJ names end at white space). Other characters are kept, so that
/// `leg@1` stays `leg@1`.
pub fn obj_name(id: &str) -> String {
    id.chars()
        .map(|c| if c.is_whitespace() { '_' } else { c })
        .collect()
}

/// Vertex coordinates to a millionth of a unit (SVG user units: far below a pixel).
const MICRO: Decimals = Decimals::new(6);

fn material_name(fill: Rgba) -> String {
    if fill.a == 255 {
        format!("fill_{}", &fill.hex()[1..])
    } else {
        format!("fill_{}{:02x}", &fill.hex()[1..], fill.a)
    }
}

/// The model as Wavefront OBJ text: one `o` per instance (named by [`obj_name`]), one
/// material per fill colour from `mtl_file` (see [`to_mtl`]), triangles only, positions in
/// the world frame in SVG user units.
pub fn to_obj(model: &Model, mtl_file: &str) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# ClipFlip model: world frame (+X right, +Y up, +Z front), SVG user units\nmtllib {mtl_file}"
    );
    let mut base = 1usize;
    for m in &model.instances {
        let _ = writeln!(s, "o {}\nusemtl {}", obj_name(&m.id), material_name(m.fill));
        let mut lines: Vec<u8> = Vec::with_capacity(m.mesh.positions.len() * 32);
        for p in &m.mesh.positions {
            lines.push(b'v');
            for x in [p.x, p.y, p.z] {
                lines.push(b' ');
                MICRO.write_bytes(&mut lines, x);
            }
            lines.push(b'\n');
        }
        s.push_str(std::str::from_utf8(&lines).expect("ASCII"));
        for t in &m.mesh.triangles {
            let _ = writeln!(
                s,
                "f {} {} {}",
                t[0] as usize + base,
                t[1] as usize + base,
                t[2] as usize + base
            );
        }
        base += m.mesh.positions.len();
    }
    s
}

/// The materials of [`to_obj`]: one per fill colour (`Kd`, and `d` for opacity).
pub fn to_mtl(model: &Model) -> String {
    let mut s = String::from("# ClipFlip materials: one per fill colour\n");
    let mut seen: Vec<Rgba> = Vec::new();
    for m in &model.instances {
        if seen.contains(&m.fill) {
            continue;
        }
        seen.push(m.fill);
        let c = |v: u8| f64::from(v) / 255.0;
        let _ = writeln!(
            s,
            "newmtl {}\nKa 0 0 0\nKd {:.4} {:.4} {:.4}\nKs 0 0 0\nd {:.4}\nillum 1\n",
            material_name(m.fill),
            c(m.fill.r),
            c(m.fill.g),
            c(m.fill.b),
            m.fill.opacity()
        );
    }
    s
}

/// The model as ASCII PLY: per-vertex colour (the instance's fill), triangles with an
/// `instance` property (the index of the instance in the model, named in the header's
/// comments).
pub fn to_ply(model: &Model) -> String {
    let nv: usize = model.instances.iter().map(|m| m.mesh.positions.len()).sum();
    let nf: usize = model.instances.iter().map(|m| m.mesh.triangles.len()).sum();
    let mut s = String::from(
        "ply\nformat ascii 1.0\ncomment ClipFlip model: world frame (+X right, +Y up, +Z front), SVG user units\n",
    );
    for (k, m) in model.instances.iter().enumerate() {
        let _ = writeln!(s, "comment instance {k} {}", obj_name(&m.id));
    }
    let _ = write!(
        s,
        "element vertex {nv}\nproperty float x\nproperty float y\nproperty float z\n\
         property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar alpha\n\
         element face {nf}\nproperty list uchar int vertex_indices\nproperty int instance\nend_header\n"
    );
    for m in &model.instances {
        let c = m.fill;
        let colour = format!(" {} {} {} {}\n", c.r, c.g, c.b, c.a);
        let mut lines: Vec<u8> = Vec::with_capacity(m.mesh.positions.len() * 40);
        for p in &m.mesh.positions {
            MICRO.write_bytes(&mut lines, p.x);
            lines.push(b' ');
            MICRO.write_bytes(&mut lines, p.y);
            lines.push(b' ');
            MICRO.write_bytes(&mut lines, p.z);
            lines.extend_from_slice(colour.as_bytes());
        }
        s.push_str(std::str::from_utf8(&lines).expect("ASCII"));
    }
    let mut base = 0usize;
    for (k, m) in model.instances.iter().enumerate() {
        for t in &m.mesh.triangles {
            let _ = writeln!(
                s,
                "3 {} {} {} {k}",
                t[0] as usize + base,
                t[1] as usize + base,
                t[2] as usize + base
            );
        }
        base += m.mesh.positions.len();
    }
    s
}

/// sRGB-encoded channel → linear, as glTF vertex colours are linear.
fn srgb_to_linear(c: u8) -> f32 {
    let c = f64::from(c) / 255.0;
    let l = if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    };
    l as f32
}

/// The model as binary glTF 2.0: one mesh and one node per instance, both named by the
/// instance id (the part id in the node's `extras`); flat-shaded triangles with normals and
/// per-vertex colours in the model's tones (linear, as glTF wants), an unlit material
/// (`KHR_materials_unlit`) so viewers show the clipart's flat colours. Zero-area triangles
/// (the walls of a zero-thickness part) are left out.
pub fn to_glb(model: &Model) -> Vec<u8> {
    let mut bin: Vec<u8> = Vec::new();
    let mut views: Vec<Value> = Vec::new();
    let mut accessors: Vec<Value> = Vec::new();
    let mut meshes: Vec<Value> = Vec::new();
    let mut nodes: Vec<Value> = Vec::new();
    let translucent = model.instances.iter().any(|m| m.fill.a < 255);

    let mut push_view = |bin: &mut Vec<u8>, data: &[f32]| -> usize {
        let offset = bin.len();
        for v in data {
            bin.extend_from_slice(&v.to_le_bytes());
        }
        views.push(json!({
            "buffer": 0, "byteOffset": offset, "byteLength": data.len() * 4, "target": 34962
        }));
        views.len() - 1
    };

    for m in &model.instances {
        // An instance has a few tones: their linear colours once each.
        let mut linear = std::collections::HashMap::new();
        let mut pos: Vec<f32> = Vec::new();
        let mut nor: Vec<f32> = Vec::new();
        let mut col: Vec<f32> = Vec::new();
        for (t, tag) in m.mesh.triangles.iter().zip(&m.mesh.tags) {
            let [a, b, c] = t.map(|i| m.mesh.positions[i as usize]);
            let n = (b - a).cross(&(c - a));
            let len = n.norm();
            if len <= 1e-12 * ((b - a).norm() * (c - a).norm()) || len == 0.0 {
                continue;
            }
            // Normalise in f32 so the validator sees unit length to f32 precision.
            let n32 = [n.x as f32, n.y as f32, n.z as f32];
            let l32 = (n32[0] * n32[0] + n32[1] * n32[1] + n32[2] * n32[2]).sqrt();
            if l32.is_nan() || l32 <= 0.0 {
                continue;
            }
            let rgba = *linear.entry(tag.tone).or_insert_with(|| {
                let color = model.color(m, tag.tone);
                [
                    srgb_to_linear(color.r),
                    srgb_to_linear(color.g),
                    srgb_to_linear(color.b),
                    f32::from(color.a) / 255.0,
                ]
            });
            for p in [a, b, c] {
                pos.extend([p.x as f32, p.y as f32, p.z as f32]);
                nor.extend(n32.map(|x| x / l32));
                col.extend(rgba);
            }
        }
        let count = pos.len() / 3;
        if count == 0 {
            continue;
        }
        let (mut lo, mut hi) = ([f32::INFINITY; 3], [f32::NEG_INFINITY; 3]);
        for p in pos.chunks_exact(3) {
            for k in 0..3 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
        let vp = push_view(&mut bin, &pos);
        let vn = push_view(&mut bin, &nor);
        let vc = push_view(&mut bin, &col);
        let a0 = accessors.len();
        accessors.push(json!({
            "bufferView": vp, "componentType": 5126, "count": count, "type": "VEC3",
            "min": lo, "max": hi
        }));
        accessors.push(json!({
            "bufferView": vn, "componentType": 5126, "count": count, "type": "VEC3"
        }));
        accessors.push(json!({
            "bufferView": vc, "componentType": 5126, "count": count, "type": "VEC4"
        }));
        let material = usize::from(translucent && m.fill.a < 255);
        meshes.push(json!({
            "name": m.id,
            "primitives": [{
                "attributes": { "POSITION": a0, "NORMAL": a0 + 1, "COLOR_0": a0 + 2 },
                "material": material,
                "mode": 4
            }]
        }));
        nodes.push(json!({
            "name": m.id,
            "mesh": meshes.len() - 1,
            "extras": { "part": m.part_id.as_str(), "instance": m.instance }
        }));
    }
    let unlit = |name: &str, blend: bool| {
        let mut mat = json!({
            "name": name,
            "pbrMetallicRoughness": {
                "baseColorFactor": [1.0, 1.0, 1.0, 1.0],
                "metallicFactor": 0.0,
                "roughnessFactor": 1.0
            },
            "extensions": { "KHR_materials_unlit": {} }
        });
        if blend {
            mat["alphaMode"] = json!("BLEND");
        }
        mat
    };
    let mut materials = vec![unlit("clipart", false)];
    if translucent {
        materials.push(unlit("clipart-translucent", true));
    }
    let mut doc = json!({
        "asset": { "version": "2.0", "generator": "ClipFlip" },
        "extensionsUsed": ["KHR_materials_unlit"],
        "scene": 0,
        "scenes": [{ "name": "clipflip", "nodes": (0..nodes.len()).collect::<Vec<_>>() }],
        "nodes": nodes,
        "materials": materials,
    });
    if !meshes.is_empty() {
        doc["meshes"] = json!(meshes);
        doc["accessors"] = json!(accessors);
        doc["bufferViews"] = json!(views);
        doc["buffers"] = json!([{ "byteLength": bin.len() }]);
    }
    let mut json_bytes = serde_json::to_vec(&doc).expect("glTF JSON serialises");
    while json_bytes.len() & 3 != 0 {
        json_bytes.push(b' ');
    }
    while bin.len() & 3 != 0 {
        bin.push(0);
    }
    let has_bin = !bin.is_empty();
    let total = 12 + 8 + json_bytes.len() + if has_bin { 8 + bin.len() } else { 0 };
    let mut out = Vec::with_capacity(total);
    out.extend_from_slice(b"glTF");
    out.extend_from_slice(&2u32.to_le_bytes());
    out.extend_from_slice(&(total as u32).to_le_bytes());
    out.extend_from_slice(&(json_bytes.len() as u32).to_le_bytes());
    out.extend_from_slice(b"JSON");
    out.extend_from_slice(&json_bytes);
    if has_bin {
        out.extend_from_slice(&(bin.len() as u32).to_le_bytes());
        out.extend_from_slice(b"BIN\0");
        out.extend_from_slice(&bin);
    }
    out
}
