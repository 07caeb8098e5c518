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

/// A stack of N mutually overlapping rects opened end to end with the rules guide
/// (structure, guide, solve, model): how the whole build grows on overlap.
fn overlap_stack(c: &mut Criterion) {
    let mut g = c.benchmark_group("overlap_stack");
    for n in [25usize, 50, 100] {
        let rects: String = (0..n)
            .map(|k| {
                let f = k as f64 / n as f64;
                format!(
                    r##"<rect x="{:.3}" y="{:.3}" width="500" height="500" fill="#{:06x}"/>"##,
                    100.0 * f,
                    100.0 * (1.0 - f),
                    (k * 2_654_435_761) % 0xff_ffff
                )
            })
            .collect();
        let svg = format!(
            r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 1000 1000">{rects}</svg>"#
        );
        let opts = BuildOptions::default();
        g.bench_function(format!("open_rules_{n}"), |b| {
            b.iter(|| Project::open(svg.as_bytes(), None, GuideInput::Rules, &opts).unwrap())
        });
    }
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10);
    targets = bench, overlap_stack
}
criterion_main!(benches);
