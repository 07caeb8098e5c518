//! Guide stage benchmarks: sampling a 100k-triangle mesh, masking 100k samples against a
//! clipart silhouette, Poisson reconstruction of 20k oriented points on a 128³ grid, and
//! the rules guide of a benchmark clipart.

use std::hint::black_box;

use clipflip_clipart::{Clipart, ParseOptions};
use clipflip_geom::{Frame, Point, P3};
use clipflip_guide::mesh::uv_sphere;
use clipflip_guide::poisson::{reconstruct, PoissonOptions};
use clipflip_guide::{guide, mask, GuideOptions, GuideSample, GuideSource, Silhouette};
use clipflip_structure::{Annotations, Structure};
use criterion::{criterion_group, criterion_main, Criterion};

fn fixture(rel: &str) -> Vec<u8> {
    let p = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../fixtures")
        .join(rel);
    std::fs::read(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

fn chair() -> (Clipart, Structure) {
    let c = Clipart::from_svg(
        &fixture("benchmark/kitchen_chair_front/clipart.svg"),
        &ParseOptions::default(),
    )
    .unwrap();
    let text =
        String::from_utf8(fixture("benchmark/kitchen_chair_front/annotations.json")).unwrap();
    let s = Structure::resolve(&Annotations::from_json(&text).unwrap(), &c).unwrap();
    (c, s)
}

fn sampling(c: &mut Criterion) {
    // 50 × 1000 quads = 100k triangles (less the poles' fans: 99k).
    let mesh = uv_sphere(P3::origin(), 1.0, 50, 1000);
    assert!(mesh.triangles.len() >= 98_000);
    c.bench_function("sample 100k-triangle mesh, 20k samples", |b| {
        b.iter(|| black_box(mesh.sample(20_000, 1)))
    });
}

fn masking(c: &mut Criterion) {
    let (clipart, structure) = chair();
    let silhouette = Silhouette::new(&clipart, &structure);
    let mut rng = 1u64;
    let mut next = || {
        rng = rng
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (rng >> 11) as f64 / (1u64 << 53) as f64
    };
    let samples: Vec<GuideSample> = (0..100_000)
        .map(|_| GuideSample {
            p: Frame::svg_to_view(Point::new(next() * 100.0, next() * 100.0), 0.0),
            n: None,
        })
        .collect();
    c.bench_function("mask 100k samples (kitchen chair)", |b| {
        b.iter(|| black_box(mask(samples.clone(), &silhouette, Some(0.01)).unwrap()))
    });
}

fn poisson(c: &mut Criterion) {
    let samples = uv_sphere(P3::origin(), 10.0, 64, 128).sample(20_000, 1);
    let opts = PoissonOptions::default();
    let mut g = c.benchmark_group("poisson");
    g.sample_size(10);
    g.bench_function("20k oriented points, 128³", |b| {
        b.iter(|| black_box(reconstruct(&samples, &opts).unwrap()))
    });
    g.finish();
}

fn rules(c: &mut Criterion) {
    let (clipart, structure) = chair();
    c.bench_function("rules guide (kitchen chair)", |b| {
        b.iter(|| {
            black_box(
                guide(
                    &GuideSource::default(),
                    &clipart,
                    &structure,
                    &GuideOptions::default(),
                )
                .unwrap(),
            )
        })
    });
}

/// The learned guide on the Twemoji chair (19 parts): features, the prior (the rules
/// layout it stacks on), the trees, and the samples on the predicted slabs.
fn learned(c: &mut Criterion) {
    use clipflip_guide::learned::{self, Model};
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let svg = std::fs::read(root.join("fixtures/corpus/twemoji/1fa91.svg")).unwrap();
    let clipart = clipflip_clipart::Clipart::from_svg(&svg, &Default::default()).unwrap();
    let structure = clipflip_structure::Structure::defaults(&clipart);
    let model = Model::builtin();
    let mut g = c.benchmark_group("learned guide (Twemoji chair)");
    g.bench_function("features", |b| {
        b.iter(|| black_box(learned::features(&clipart)))
    });
    let f = learned::features(&clipart);
    g.bench_function("prior", |b| {
        b.iter(|| black_box(learned::prior(&clipart, learned::ViewClass::Front, f.scale)))
    });
    g.bench_function("predict (prior and trees)", |b| {
        b.iter(|| black_box(learned::predict(model, &clipart, &f, None)))
    });
    let p = learned::predict(model, &clipart, &f, None);
    g.bench_function("samples", |b| {
        b.iter(|| {
            black_box(
                guide(
                    &GuideSource::Learned {
                        prediction: &p,
                        samples: 6000,
                    },
                    &clipart,
                    &structure,
                    &GuideOptions::default(),
                )
                .unwrap(),
            )
        })
    });
    g.finish();
}

criterion_group!(benches, sampling, masking, poisson, rules, learned);
criterion_main!(benches);
