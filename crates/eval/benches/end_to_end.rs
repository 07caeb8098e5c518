//! The whole pipeline on fixed inputs: SVG bytes → clipart → structure → guide → layout
//! → model → one scaffold (SVG and PNG), as `clipflip build` runs it for one view; and a
//! new viewpoint of a built project alone (the orbit's cost).

use clipflip_pipeline::{BuildOptions, GuideFrame, GuideInput, Project};
use criterion::{criterion_group, criterion_main, Criterion};

fn fixture(rel: &str) -> Vec<u8> {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../../fixtures/");
    std::fs::read(format!("{root}{rel}")).unwrap_or_else(|e| panic!("{rel}: {e}"))
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("end_to_end");
    g.sample_size(20);
    let options = BuildOptions::default();
    let cases = [
        (
            "twemoji_chair_rules",
            fixture("corpus/twemoji/1fa91.svg"),
            None,
            GuideInput::Rules,
        ),
        (
            "openmoji_car_rules",
            fixture("corpus/openmoji/1F697.svg"),
            None,
            GuideInput::Rules,
        ),
        (
            "kitchen_chair_exact",
            fixture("benchmark/kitchen_chair_front/clipart.svg"),
            Some(
                String::from_utf8(fixture("benchmark/kitchen_chair_front/annotations.json"))
                    .unwrap(),
            ),
            GuideInput::File {
                name: "guide_exact.obj".into(),
                bytes: fixture("benchmark/kitchen_chair_front/guide_exact.obj"),
                frame: GuideFrame::World,
            },
        ),
        (
            "kitchen_chair_noisy",
            fixture("benchmark/kitchen_chair_front/clipart.svg"),
            Some(
                String::from_utf8(fixture("benchmark/kitchen_chair_front/annotations.json"))
                    .unwrap(),
            ),
            GuideInput::File {
                name: "guide_noisy.ply".into(),
                bytes: fixture("benchmark/kitchen_chair_front/guide_noisy.ply"),
                frame: GuideFrame::World,
            },
        ),
    ];
    for (name, svg, ann, guide) in &cases {
        g.bench_function(*name, |b| {
            b.iter(|| {
                let p = Project::open(svg, ann.as_deref(), guide.clone(), &options).unwrap();
                let cam = p.camera("upper45").unwrap();
                p.render(&cam, &p.options().render).unwrap()
            })
        });
    }
    g.finish();

    let mut g = c.benchmark_group("new_view");
    let p = Project::open(&cases[0].1, None, GuideInput::Rules, &options).unwrap();
    for view in ["upper45", "az30,el20"] {
        let cam = p.camera(view).unwrap();
        g.bench_function(format!("twemoji_chair_{view}"), |b| {
            b.iter(|| p.render(&cam, &p.options().render).unwrap())
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
