//! 50 parts × 2,000 samples with a dozen constraints (4 same-depth pairs, 4 same-thickness
//! pairs, 4 in-front pairs, each against the guide so that it binds), both solvers: on a
//! fixed attribution (`Problem::solve`, the solver alone) and end to end (`solve`, with the
//! spatial index and the attribution rounds).

use std::hint::black_box;

use clipflip_extrude::{solve, Attribution, Problem, SolveOptions, Solver};
use criterion::{criterion_group, criterion_main, Criterion};

#[path = "../tests/synth/mod.rs"]
mod synth;

fn setup() -> (
    clipflip_clipart::Clipart,
    clipflip_structure::Structure,
    clipflip_guide::Guide,
) {
    let mut rng = synth::Rng::new(42);
    let mut rects = Vec::new();
    let mut boxes = Vec::new();
    for i in 0..50 {
        let r = (
            (i % 10) as f64 * 10.0 + 1.0,
            (i / 10) as f64 * 20.0 + 2.0,
            8.0,
            rng.range(10.0, 16.0),
        );
        rects.push(r);
        boxes.push((r, rng.range(-20.0, 20.0), rng.range(3.0, 15.0)));
    }
    let clipart = synth::svg(&rects, 1.0);
    // Four in-front pairs that the guide contradicts, so that they bind.
    let mut in_front = Vec::new();
    for k in 0..4 {
        let (a, b) = (4 * k, 4 * k + 1);
        let fa = boxes[a].1 + 0.5 * boxes[a].2;
        let fb = boxes[b].1 + 0.5 * boxes[b].2;
        let (f, bk) = if fa < fb { (a, b) } else { (b, a) };
        in_front.push(format!(r#"["p{f}", "p{bk}"]"#));
    }
    let ann = format!(
        r#"{{"version": 1,
            "same_depth": [["p20", "p21"], ["p22", "p23"], ["p24", "p25"], ["p26", "p27"]],
            "same_thickness": [["p30", "p31"], ["p32", "p33"], ["p34", "p35"], ["p36", "p37"]],
            "in_front": [{}]}}"#,
        in_front.join(", ")
    );
    let structure = synth::structure(&clipart, &ann).expect("a valid structure");
    let per_area = 2000.0 / (2.0 * 8.0 * 13.0 + 2.0 * (8.0 + 13.0) * 9.0);
    let guide = synth::guide(&boxes, per_area, 7, 1.0);
    (clipart, structure, guide)
}

fn bench(c: &mut Criterion) {
    let (clipart, structure, guide) = setup();
    eprintln!(
        "{} parts, {} samples, {} order pairs",
        clipart.parts.len(),
        guide.samples.len(),
        structure.order.len()
    );
    // The paper's point sets (each part's samples), fixed, for the solvers alone.
    let paper = SolveOptions {
        attribution: Attribution::Paper,
        ..SolveOptions::default()
    };
    let mut sets = vec![Vec::new(); structure.instances.len()];
    for s in &guide.samples {
        let q = clipflip_geom::Point::new(s.p.x, -s.p.y);
        for (i, inst) in structure.instances.iter().enumerate() {
            let r = &clipart.parts[inst.part].region;
            if r.bbox().inflate(1e-9, 1e-9).contains(q) {
                sets[i].push(s.p);
            }
        }
    }
    let problem = Problem::new(&clipart, &structure, sets, guide.samples.len(), &paper).unwrap();
    let exact = problem.solve(Solver::Exact).unwrap();
    let greedy = problem.solve(Solver::Greedy).unwrap();
    eprintln!(
        "cost exact {:.4} greedy {:.4} ratio greedy/exact {:.3}",
        exact.cost.total,
        greedy.cost.total,
        greedy.cost.total / exact.cost.total
    );
    let mut g = c.benchmark_group("solver_50x2000");
    g.bench_function("exact", |b| {
        b.iter(|| black_box(problem.solve(Solver::Exact).unwrap()))
    });
    g.bench_function("greedy", |b| {
        b.iter(|| black_box(problem.solve(Solver::Greedy).unwrap()))
    });
    g.finish();

    let mut g = c.benchmark_group("solve_50x2000");
    g.sample_size(20);
    for (name, solver, attribution) in [
        ("exact_paper", Solver::Exact, Attribution::Paper),
        ("greedy_paper", Solver::Greedy, Attribution::Paper),
        ("exact_attributed", Solver::Exact, Attribution::Attributed),
        ("greedy_attributed", Solver::Greedy, Attribution::Attributed),
    ] {
        let o = SolveOptions {
            solver,
            attribution,
            ..SolveOptions::default()
        };
        g.bench_function(name, |b| {
            b.iter(|| black_box(solve(&clipart, &structure, &guide, &o).unwrap()))
        });
    }
    g.finish();
}

/// The paper's point sets of 100,000 samples against 100 parts (10 × 10 grid of
/// overlapping rounded shapes: rects with 40-gon ellipses on top).
fn point_sets(c: &mut Criterion) {
    let mut svg = String::from(r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100">"#);
    for i in 0..50 {
        let (x, y) = ((i % 10) as f64 * 10.0, (i / 10) as f64 * 20.0);
        svg += &format!(r##"<rect x="{x}" y="{y}" width="12" height="12" fill="#888"/>"##);
        svg += &format!(
            r##"<ellipse cx="{}" cy="{}" rx="6" ry="5" fill="#444"/>"##,
            x + 6.0,
            y + 14.0
        );
    }
    svg += "</svg>";
    let clipart = clipflip_clipart::Clipart::from_svg(svg.as_bytes(), &Default::default()).unwrap();
    let structure = clipflip_structure::Structure::defaults(&clipart);
    let mut rng = synth::Rng::new(3);
    let samples = (0..100_000)
        .map(|_| clipflip_guide::GuideSample {
            p: clipflip_geom::P3::new(rng.range(0.0, 100.0), -rng.range(0.0, 100.0), rng.unit()),
            n: None,
        })
        .collect();
    let guide = clipflip_guide::Guide {
        samples,
        dropped: 0,
    };
    let total: usize = clipflip_extrude::point_sets(&clipart, &structure, &guide)
        .iter()
        .map(Vec::len)
        .sum();
    eprintln!("{} parts, {} memberships", clipart.parts.len(), total);
    c.bench_function("point_sets_100k_x_100", |b| {
        b.iter(|| black_box(clipflip_extrude::point_sets(&clipart, &structure, &guide)))
    });
}

criterion_group!(benches, bench, point_sets);
criterion_main!(benches);
