//! Real clipart: every corpus file, default structure, the rules guide; the exact layout
//! seen from the input view paints like the clipart (every overlapping pair in paint
//! order), and the greedy layout too.

mod common;

use clipflip_clipart::{Clipart, ParseOptions};
use clipflip_extrude::{drawing_size, solve, SolveOptions, Solver};
use clipflip_guide::{GuideOptions, GuideSource};
use clipflip_structure::Structure;
use common::{check_order, fixtures};

#[test]
fn corpus_layouts_respect_the_paint_order() {
    let mut files = Vec::new();
    for set in ["twemoji", "openmoji"] {
        for e in std::fs::read_dir(fixtures().join("corpus").join(set)).unwrap() {
            let p = e.unwrap().path();
            if p.extension().is_some_and(|x| x == "svg") {
                files.push(p);
            }
        }
    }
    files.sort();
    assert!(files.len() >= 10);
    let mut pairs = 0;
    for path in &files {
        let name = path.display().to_string();
        let clipart = Clipart::from_svg(&std::fs::read(path).unwrap(), &ParseOptions::default())
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        let structure = Structure::defaults(&clipart);
        let guide = clipflip_guide::guide(
            &GuideSource::default(),
            &clipart,
            &structure,
            &GuideOptions::default(),
        )
        .unwrap_or_else(|e| panic!("{name}: {e}"));
        for solver in [Solver::Exact, Solver::Greedy] {
            let o = SolveOptions {
                solver,
                ..SolveOptions::default()
            };
            let layout = solve(&clipart, &structure, &guide, &o)
                .unwrap_or_else(|e| panic!("{name} {solver:?}: {e}"));
            let margin = o.order_margin * drawing_size(&clipart, &structure);
            check_order(&layout, &structure, margin, &format!("{name} {solver:?}"));
            assert!(layout
                .instances
                .iter()
                .all(|i| i.d > 0.0 && i.z.is_finite()));
        }
        pairs += structure.order.len();
    }
    assert!(pairs > 50, "only {pairs} order pairs over the corpus");
}
