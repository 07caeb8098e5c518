//! Exports of real models: every mesh closed, and the files read back by the readers of
//! the field (gltf, tobj, ply-rs) with one object per instance, named by its id.

mod slabs;

use std::path::PathBuf;

use slabs::slabs;

use clipflip_clipart::{Clipart, ParseOptions};
use clipflip_model::{to_glb, to_mtl, to_obj, to_ply, BuildOptions, FaceKind, Model};
use clipflip_structure::{Annotations, Profile, Structure};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// Every fixture clipart: the benchmark's (with their annotations) and the corpus.
fn models() -> Vec<(String, Model)> {
    models_with(None)
}

/// Every fixture clipart with every part in one profile, then the other: round, bevel.
fn profiled_models() -> Vec<(String, Model)> {
    let mut out = models_with(Some(Profile::Round));
    out.extend(models_with(Some(Profile::Bevel { radius: 0.3 })));
    out
}

fn models_with(profile: Option<Profile>) -> Vec<(String, Model)> {
    let mut out = Vec::new();
    let bench = root().join("fixtures/benchmark");
    let mut files: Vec<(PathBuf, Option<PathBuf>)> = Vec::new();
    for e in std::fs::read_dir(&bench).unwrap() {
        let d = e.unwrap().path();
        if d.join("clipart.svg").exists() {
            files.push((d.join("clipart.svg"), Some(d.join("annotations.json"))));
        }
    }
    for set in ["twemoji", "openmoji"] {
        for e in std::fs::read_dir(root().join("fixtures/corpus").join(set)).unwrap() {
            let p = e.unwrap().path();
            if p.extension().is_some_and(|x| x == "svg") {
                files.push((p, None));
            }
        }
    }
    files.sort();
    for (svg, ann) in files {
        let clipart =
            Clipart::from_svg(&std::fs::read(&svg).unwrap(), &ParseOptions::default()).unwrap();
        let a = match ann {
            Some(p) => Annotations::from_json(&std::fs::read_to_string(p).unwrap()).unwrap(),
            None => Annotations::default(),
        };
        let structure = Structure::resolve(&a, &clipart).unwrap();
        let layout = slabs(&clipart, &structure);
        let model = match profile {
            None => Model::build(&clipart, &structure, &layout, &BuildOptions::default()),
            Some(p) => Model::build_profiled(
                &clipart,
                &structure,
                &layout,
                &vec![p; clipart.parts.len()],
                &BuildOptions::default(),
            ),
        }
        .unwrap();
        let label = profile.map_or(String::new(), |p| format!(" ({p})"));
        out.push((format!("{}{label}", svg.display()), model));
    }
    out
}

#[test]
fn every_instance_of_every_fixture_is_a_closed_solid_of_the_right_volume() {
    let mut instances = 0;
    for (name, model) in models() {
        assert!(model.warnings.is_empty(), "{name}: {:?}", model.warnings);
        for m in &model.instances {
            let open = m.mesh.open_edges();
            assert!(
                open.is_empty(),
                "{name} {}: {} open edges",
                m.id,
                open.len()
            );
            let want = m.region.area() * (m.front - m.back);
            let got = m.mesh.volume();
            assert!(
                (got - want).abs() <= 1e-6 * want.max(1.0),
                "{name} {}: volume {got} want {want}",
                m.id
            );
            assert!(m.mesh.tags.iter().any(|t| t.kind == FaceKind::Front));
            instances += 1;
        }
    }
    assert!(instances > 100, "{instances}");
}

/// Every fixture with every part round, then bevelled: each instance a closed solid inside
/// its slab, touching both faces, smaller than its prism; the input view's outline kept.
#[test]
fn every_profiled_instance_is_a_closed_solid_inside_its_slab() {
    let (mut shaped, mut all) = (0, 0);
    for (name, model) in profiled_models() {
        for m in &model.instances {
            all += 1;
            let open = m.mesh.open_edges();
            assert!(
                open.is_empty(),
                "{name} {}: {} open edges",
                m.id,
                open.len()
            );
            let prism = m.region.area() * (m.front - m.back);
            let got = m.mesh.volume();
            assert!(
                got > 0.0 && got <= prism * (1.0 + 1e-9),
                "{name} {}: {got} > {prism}",
                m.id
            );
            if m.mesh.facets.is_empty() {
                continue;
            }
            shaped += 1;
            let w: Vec<f64> = m
                .mesh
                .positions
                .iter()
                .map(|p| model.frame.to_view(*p).z)
                .collect();
            let lo = w.iter().copied().fold(f64::INFINITY, f64::min);
            let hi = w.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            let tol = 1e-9 * (1.0 + m.front.abs() + m.back.abs());
            assert!(
                (hi - m.front).abs() < tol && (lo - m.back).abs() < tol,
                "{name} {}",
                m.id
            );
        }
        // A profile is left flat only where it would not show (smaller than the mesh
        // tolerance); never because its mesh failed.
        let failed: Vec<&String> = model
            .warnings
            .iter()
            .filter(|w| !w.contains("too small for its"))
            .collect();
        assert!(failed.is_empty(), "{name}: {failed:?}");
        let left_flat = model.warnings.len();
        assert!(
            left_flat * 20 <= model.instances.len().max(20),
            "{name}: {:?}",
            model.warnings
        );
    }
    // Most parts are big enough to shape (the rest are smaller than the tolerance).
    assert!(shaped * 10 >= all * 7, "{shaped} of {all} shaped");
}

#[test]
fn obj_has_one_closed_object_per_instance_named_by_its_id() {
    for (name, model) in models().into_iter().chain(profiled_models()) {
        let obj = to_obj(&model, "model.mtl");
        let mtl = to_mtl(&model);
        let (objs, mats) = tobj::load_obj_buf(
            &mut obj.as_bytes(),
            &tobj::LoadOptions {
                triangulate: false,
                single_index: true,
                ..Default::default()
            },
            |_| tobj::load_mtl_buf(&mut mtl.as_bytes()),
        )
        .unwrap();
        let mats = mats.unwrap();
        assert_eq!(objs.len(), model.instances.len(), "{name}");
        for (o, m) in objs.iter().zip(&model.instances) {
            assert_eq!(o.name, clipflip_model::obj_name(&m.id));
            assert_eq!(o.mesh.indices.len(), 3 * m.mesh.triangles.len());
            let mat = &mats[o.mesh.material_id.unwrap()];
            let kd = mat.diffuse.unwrap();
            assert!((kd[0] - f32::from(m.fill.r) / 255.0).abs() < 1e-3, "{name}");
            // Closed: every directed edge has its reverse, once.
            let idx = &o.mesh.indices;
            let mut edges = std::collections::HashMap::new();
            for t in idx.chunks_exact(3) {
                for k in 0..3 {
                    *edges.entry((t[k], t[(k + 1) % 3])).or_insert(0) += 1;
                }
            }
            for (&(a, b), &n) in &edges {
                assert_eq!(n, 1, "{name} {}", m.id);
                assert_eq!(edges.get(&(b, a)), Some(&1), "{name} {}", m.id);
            }
        }
    }
}

#[test]
fn glb_reads_back_with_a_named_node_per_instance() {
    for (name, model) in models().into_iter().chain(profiled_models()) {
        let glb = to_glb(&model);
        let (doc, buffers, _) = gltf::import_slice(&glb).unwrap();
        let nodes: Vec<String> = doc.nodes().map(|n| n.name().unwrap().to_string()).collect();
        let ids: Vec<String> = model.instances.iter().map(|m| m.id.clone()).collect();
        assert_eq!(nodes, ids, "{name}");
        for mesh in doc.meshes() {
            for prim in mesh.primitives() {
                let r = prim.reader(|b| Some(&buffers[b.index()]));
                let n = r.read_positions().unwrap().count();
                assert!(n > 0 && n % 3 == 0);
                assert_eq!(r.read_colors(0).unwrap().into_rgba_f32().count(), n);
                for v in r.read_normals().unwrap() {
                    let l = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
                    assert!((l - 1.0).abs() < 1e-5);
                }
            }
        }
    }
}

#[test]
fn ply_reads_back_with_every_vertex_and_face() {
    use ply_rs_bw::parser::Parser;
    use ply_rs_bw::ply::DefaultElement;
    for (name, model) in models() {
        let ply = to_ply(&model);
        let parsed = Parser::<DefaultElement>::new()
            .read_ply(&mut ply.as_bytes())
            .unwrap();
        let nv: usize = model.instances.iter().map(|m| m.mesh.positions.len()).sum();
        let nf: usize = model.instances.iter().map(|m| m.mesh.triangles.len()).sum();
        assert_eq!(parsed.payload["vertex"].len(), nv, "{name}");
        assert_eq!(parsed.payload["face"].len(), nf, "{name}");
    }
}

/// The Khronos glTF validator (npm `gltf-validator`) finds no error in the GLB of any
/// fixture. Needs node and the package on NODE_PATH; required (a failure when missing)
/// when `CLIPFLIP_REQUIRE_GLTF_VALIDATOR` is set, skipped with a note otherwise:
/// `npm install --prefix /tmp/gv gltf-validator && NODE_PATH=/tmp/gv/node_modules
/// CLIPFLIP_REQUIRE_GLTF_VALIDATOR=1 cargo test -p clipflip-model --test export`.
#[test]
fn glb_passes_the_khronos_validator() {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("glb");
    std::fs::create_dir_all(&dir).unwrap();
    let mut files = Vec::new();
    for (k, (_, model)) in models().into_iter().chain(profiled_models()).enumerate() {
        let p = dir.join(format!("model{k}.glb"));
        std::fs::write(&p, to_glb(&model)).unwrap();
        files.push(p);
    }
    let script = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/gltf-validate.js");
    let out = std::process::Command::new("node")
        .arg(&script)
        .args(&files)
        .output();
    let required = std::env::var_os("CLIPFLIP_REQUIRE_GLTF_VALIDATOR").is_some();
    match out {
        Ok(o) if o.status.code() == Some(3) || o.status.code().is_none() => {
            assert!(
                !required,
                "gltf-validator missing: {}",
                String::from_utf8_lossy(&o.stderr)
            );
            eprintln!("skipped: {}", String::from_utf8_lossy(&o.stderr));
        }
        Ok(o) => {
            let text = String::from_utf8_lossy(&o.stdout);
            assert!(
                o.status.success(),
                "{text}{}",
                String::from_utf8_lossy(&o.stderr)
            );
            assert_eq!(text.matches(" 0 errors").count(), files.len(), "{text}");
        }
        Err(e) => {
            assert!(!required, "node missing: {e}");
            eprintln!("skipped: node not found ({e})");
        }
    }
}
