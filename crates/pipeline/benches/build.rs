//! A whole build of an icon-sized clipart with the learned guide (the default) and with
//! the rules guide (parse, structure, guide, solve, model; the learned build's target is
//! at most 1.2× the rules build), and every output file (four views as SVG and 512 px
//! PNG, GLB, OBJ, PLY).

use criterion::{criterion_group, criterion_main, Criterion};

use clipflip_pipeline::{BuildOptions, GuideInput, Project};

fn bench(c: &mut Criterion) {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let svg = std::fs::read(root.join("fixtures/corpus/twemoji/1fa91.svg")).unwrap();
    let opts = BuildOptions::default();
    let mut g = c.benchmark_group("build_1fa91");
    g.bench_function("open_learned", |b| {
        b.iter(|| Project::open(&svg, None, GuideInput::Learned, &opts).unwrap())
    });
    g.bench_function("open_rules", |b| {
        b.iter(|| Project::open(&svg, None, GuideInput::Rules, &opts).unwrap())
    });
    let project = Project::open(&svg, None, GuideInput::Rules, &opts).unwrap();
    g.bench_function("outputs", |b| b.iter(|| project.outputs().unwrap()));
    let ann = r#"{"version": 1, "parts": {"path0/0": {"thickness": 3}}}"#;
    g.bench_function("annotate", |b| {
        b.iter_batched(
            || project.clone(),
            |mut p| p.annotate(Some(ann)).unwrap(),
            criterion::BatchSize::LargeInput,
        )
    });
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10);
    targets = bench
}
criterion_main!(benches);
