//! Stage 2 alone: annotations resolved against a clipart (the overlap tests for the
//! default order pairs dominate).

use clipflip_clipart::{Clipart, ParseOptions};
use clipflip_structure::{Annotations, Structure};
use criterion::{criterion_group, criterion_main, Criterion};

fn fixture(rel: &str) -> Vec<u8> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../fixtures/");
    std::fs::read(format!("{path}{rel}")).expect("fixture exists")
}

fn resolve(c: &mut Criterion) {
    for rel in ["corpus/twemoji/1fa91.svg", "corpus/twemoji/1f6b2.svg"] {
        let clipart = Clipart::from_svg(&fixture(rel), &ParseOptions::default()).unwrap();
        let a = Annotations::default();
        c.bench_function(&format!("resolve defaults {rel}"), |b| {
            b.iter(|| Structure::resolve(std::hint::black_box(&a), &clipart).unwrap())
        });
    }
    let dir = "benchmark/kitchen_chair_front/";
    let clipart = Clipart::from_svg(
        &fixture(&format!("{dir}clipart.svg")),
        &ParseOptions::default(),
    )
    .unwrap();
    let text = String::from_utf8(fixture(&format!("{dir}annotations.json"))).unwrap();
    c.bench_function("parse + resolve kitchen_chair_front annotations", |b| {
        b.iter(|| {
            let a = Annotations::from_json(std::hint::black_box(&text)).unwrap();
            Structure::resolve(&a, &clipart).unwrap()
        })
    });
}

criterion_group!(benches, resolve);
criterion_main!(benches);
