//! Stage 2 alone: annotations resolved against a clipart (the overlap tests for the
//! default order pairs dominate), and on stacks of mutually overlapping shapes.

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

/// N rects each overlapping all the others: the default order pairs are the transitive
/// reduction (N − 1 pairs) of N(N − 1)/2 overlapping pairs, every one tested exactly (as
/// convex polygons). Beyond the clipart stage's default limit on overlapping pairs, so
/// parsed without limits.
fn overlap_stack(c: &mut Criterion) {
    let mut group = c.benchmark_group("overlap stack");
    group.sample_size(10);
    for n in [100usize, 1000, 2000] {
        let rects: String = (0..n)
            .map(|k| {
                let f = k as f64 / n as f64;
                format!(
                    r#"<rect x="{:.3}" y="{:.3}" width="500" height="500"/>"#,
                    100.0 * f,
                    100.0 * (1.0 - f)
                )
            })
            .collect();
        let svg = format!(
            r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 1000 1000">{rects}</svg>"#
        );
        let options = ParseOptions {
            limits: clipflip_clipart::Limits::none(),
            ..ParseOptions::default()
        };
        let clipart = Clipart::from_svg(svg.as_bytes(), &options).unwrap();
        group.bench_function(format!("resolve defaults {n} parts"), |b| {
            b.iter(|| Structure::defaults(std::hint::black_box(&clipart)))
        });
    }
    group.finish();
}

criterion_group!(benches, resolve, overlap_stack);
criterion_main!(benches);
