//! Stage 5 alone: a layout → closed meshes per instance (caps triangulated with their
//! holes, walls), and the exports, on real clipart. The layout is a fixed stack of slabs
//! so that the figures do not move with the solver.

use clipflip_clipart::{Clipart, ParseOptions};
use clipflip_extrude::{InstanceLayout, Layout, LayoutSource};
use clipflip_model::{to_glb, to_obj, to_ply, BuildOptions, Model};
use clipflip_structure::{Annotations, Structure};
use criterion::{criterion_group, criterion_main, Criterion};

fn fixture(rel: &str) -> Vec<u8> {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../../fixtures/");
    std::fs::read(format!("{root}{rel}")).unwrap_or_else(|e| panic!("{rel}: {e}"))
}

/// Every instance 10% of the drawing thick, later instances further in front.
fn slabs(clipart: &Clipart, structure: &Structure) -> Layout {
    let size = clipart.view_box.width().max(clipart.view_box.height());
    let n = structure.instances.len().max(1) as f64;
    Layout {
        solver: "slabs".into(),
        attribution: "none".into(),
        omega: 0.0,
        cost: Default::default(),
        instances: structure
            .instances
            .iter()
            .enumerate()
            .map(|(k, i)| InstanceLayout {
                id: i.id.clone(),
                part: clipart.parts[i.part].id.to_string(),
                z: 0.3 * size * (k as f64 / n - 0.5),
                d: 0.1 * size,
                samples: 0,
                source: LayoutSource::Shape,
            })
            .collect(),
        constraints: Vec::new(),
        unattributed: 0,
        rounds: 0,
    }
}

fn mesh(c: &mut Criterion) {
    let mut g = c.benchmark_group("mesh");
    for (name, rel) in [
        ("twemoji_chair", "corpus/twemoji/1fa91.svg"),
        ("twemoji_bicycle", "corpus/twemoji/1f6b2.svg"),
        ("openmoji_car", "corpus/openmoji/1F697.svg"),
    ] {
        let clipart = Clipart::from_svg(&fixture(rel), &ParseOptions::default()).unwrap();
        let structure = Structure::resolve(&Annotations::default(), &clipart).unwrap();
        let layout = slabs(&clipart, &structure);
        let options = BuildOptions::default();
        g.bench_function(format!("build {name}"), |b| {
            b.iter(|| {
                Model::build(
                    &clipart,
                    &structure,
                    std::hint::black_box(&layout),
                    &options,
                )
            })
        });
        let model = Model::build(&clipart, &structure, &layout, &options).unwrap();
        g.bench_function(format!("glb {name}"), |b| b.iter(|| to_glb(&model)));
        g.bench_function(format!("obj {name}"), |b| {
            b.iter(|| to_obj(&model, "model.mtl"))
        });
        g.bench_function(format!("ply {name}"), |b| b.iter(|| to_ply(&model)));
    }
    g.finish();
}

criterion_group!(benches, mesh);
criterion_main!(benches);
