//! A whole build of an icon-sized clipart with the learned guide (the default) and with
//! the rules guide (parse, structure, guide, solve, model; the learned build's target is
//! at most 1.2× the rules build), and every output file (four views as SVG and 512 px
//! PNG, GLB, OBJ, PLY); a view with the suggested profiles against all flat.

use criterion::{criterion_group, criterion_main, Criterion};

use clipflip_pipeline::{BuildOptions, Camera, GuideInput, Profiles, Project, RenderOptions};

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

/// A new view of the corpus's cliparts with curved parts as `clipflip build` makes them
/// (learned guide, no annotations, the profiles it suggests) next to the same with every
/// part flat: the target is at most 2×.
fn profiles_as_built(c: &mut Criterion) {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let render = RenderOptions::default();
    for rel in ["twemoji/1fa91", "twemoji/1f5a5", "openmoji/1F4BA"] {
        let svg = std::fs::read(root.join(format!("fixtures/corpus/{rel}.svg"))).unwrap();
        let open = |profiles| {
            let opts = BuildOptions {
                profiles,
                ..BuildOptions::default()
            };
            Project::open(&svg, None, GuideInput::Learned, &opts).unwrap()
        };
        let (flat, shaped) = (open(Profiles::Flat), open(Profiles::Suggested));
        let name = rel.rsplit('/').next().unwrap_or(rel);
        let mut g = c.benchmark_group(format!("profiles_as_built_{name}"));
        for view in ["upper45", "right", "top"] {
            let cam = Camera::named(view).unwrap();
            for (label, p) in [("flat", &flat), ("suggested", &shaped)] {
                g.bench_function(format!("{view}_{label}"), |b| {
                    b.iter(|| clipflip_render::render(p.model(), p.style(), &cam, &render).unwrap())
                });
            }
        }
        g.finish();
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10);
    targets = bench, overlap_stack, profiles_as_built
}
criterion_main!(benches);
