//! Stage 1 alone: SVG bytes → `Clipart` (usvg, flattening, fill rules) on real clipart.

use clipflip_clipart::{Clipart, ParseOptions};
use criterion::{criterion_group, criterion_main, Criterion};

fn fixture(rel: &str) -> Vec<u8> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../fixtures/");
    std::fs::read(format!("{path}{rel}")).expect("fixture exists")
}

fn parse(c: &mut Criterion) {
    let o = ParseOptions::default();
    for rel in [
        "corpus/twemoji/1fa91.svg",
        "corpus/twemoji/1f6b2.svg",
        "corpus/openmoji/1FA91.svg",
        "benchmark/kitchen_chair_front/clipart.svg",
    ] {
        let data = fixture(rel);
        c.bench_function(&format!("parse {rel}"), |b| {
            b.iter(|| Clipart::from_svg(std::hint::black_box(&data), &o).unwrap())
        });
    }
}

criterion_group!(benches, parse);
criterion_main!(benches);
