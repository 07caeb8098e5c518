//! The generator's speed: one object of a category grown and drawn from all its cameras
//! (what a dataset is made of), for a simple and a complex category.

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};

use clipflip_synth::{category, dataset_drawings, DatasetOptions};

fn bench(c: &mut Criterion) {
    let opts = DatasetOptions::default();
    let mut g = c.benchmark_group("synth");
    for name in ["chair", "car", "bookshelf", "castle"] {
        let cat = category(name).expect("a category");
        let mut i = 0u64;
        g.bench_function(format!("{name}: object and every drawing"), |b| {
            b.iter(|| {
                i += 1;
                black_box(dataset_drawings(&cat, i, &opts))
            })
        });
    }
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20);
    targets = bench
}
criterion_main!(benches);
