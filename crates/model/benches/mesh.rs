//! Stage 5 alone: a layout → closed meshes per instance (caps triangulated with their
//! holes, walls), and the exports, on real clipart. The layout is a fixed stack of slabs
//! so that the figures do not move with the solver.

use clipflip_clipart::{Clipart, ParseOptions};
use clipflip_model::{to_glb, to_obj, to_ply, BuildOptions, Model};
use clipflip_structure::{Annotations, Structure};
use criterion::{criterion_group, criterion_main, Criterion};

#[path = "../tests/slabs/mod.rs"]
mod slabs;
use slabs::slabs;

fn fixture(rel: &str) -> Vec<u8> {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../../fixtures/");
    std::fs::read(format!("{root}{rel}")).unwrap_or_else(|e| panic!("{rel}: {e}"))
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
