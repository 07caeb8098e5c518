//! The scorer's own cost: one public case scored against its flat baseline.

use clipflip_clipart::{Clipart, ParseOptions};
use clipflip_eval::{flat_baseline, score, Assembly, ScoreOptions};
use clipflip_geom::{Frame, View};
use criterion::{criterion_group, criterion_main, Criterion};

fn bench(c: &mut Criterion) {
    let dir = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../fixtures/benchmark/kitchen_chair_front"
    );
    let truth = Assembly::from_obj(&std::fs::read(format!("{dir}/truth.obj")).unwrap()).unwrap();
    let svg = std::fs::read(format!("{dir}/clipart.svg")).unwrap();
    let clipart = Clipart::from_svg(&svg, &ParseOptions::default()).unwrap();
    let frame = Frame::new(View::Front, 0.0);
    let recon = flat_baseline(&clipart, &frame, 20.0).unwrap();
    c.bench_function("score/kitchen_chair_front", |b| {
        b.iter(|| score(&truth, &recon, View::Front, &ScoreOptions::default()).unwrap())
    });
    c.bench_function("obj/read_truth", |b| {
        let bytes = std::fs::read(format!("{dir}/truth.obj")).unwrap();
        b.iter(|| Assembly::from_obj(&bytes).unwrap())
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
