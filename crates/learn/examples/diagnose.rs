//! Per part of every case of a benchmark folder: the model's slab against the truth's,
//! in object depths, and the object depth against the truth's:
//! `cargo run -p clipflip-learn --release --example diagnose -- DIR MODEL.json`
use clipflip_clipart::{Clipart, ParseOptions};
use clipflip_geom::Frame;
use clipflip_guide::learned::{features, predict, Model};
use clipflip_structure::Annotations;

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let dir = std::path::Path::new(&a[1]);
    let model = Model::from_json(&std::fs::read_to_string(&a[2]).unwrap()).unwrap();
    let index: Vec<serde_json::Value> =
        serde_json::from_str(&std::fs::read_to_string(dir.join("index.json")).unwrap()).unwrap();
    let (mut se, mut n) = (0.0, 0);
    for c in index {
        let name = c["name"].as_str().unwrap();
        let d = dir.join(name);
        let svg = std::fs::read(d.join("clipart.svg")).unwrap();
        let clip = Clipart::from_svg(&svg, &ParseOptions::default()).unwrap();
        let ann =
            Annotations::from_json(&std::fs::read_to_string(d.join("annotations.json")).unwrap())
                .unwrap();
        let view = ann.view.as_deref().map(|v| v.parse().unwrap());
        let frame = Frame::new(view.unwrap_or_default(), 0.0);
        let truth = clipflip_eval::Assembly::from_obj(&std::fs::read(d.join("truth.obj")).unwrap())
            .unwrap();
        // Truth extent along the view axis, per solid name.
        let ext = truth.view_depth_ranges(&frame);
        let (lo, hi) = ext.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |a, e| {
            (a.0.min(e.1), a.1.max(e.2))
        });
        let dt = hi - lo;
        let mid = 0.5 * (lo + hi);
        let f = features(&clip);
        let p = predict(&model, &clip, &f, view);
        println!(
            "== {name}: D truth {dt:.1} predicted {:.1} (S {:.1}); view {:?} predicted {:?} {:.2}",
            p.depth, f.scale, view, p.predicted_view, p.view_confidence
        );
        for (part, pp) in clip.parts.iter().zip(&p.parts) {
            let id = part.id.as_str();
            let mine: Vec<&(String, f64, f64)> = ext
                .iter()
                .filter(|e| e.0 == id || e.0.starts_with(&format!("{id}@")))
                .collect();
            if mine.is_empty() {
                continue;
            }
            let tf = mine.iter().map(|e| e.2).fold(f64::NEG_INFINITY, f64::max) - mid;
            let tb = mine.iter().map(|e| e.1).fold(f64::INFINITY, f64::min) - mid;
            let err = ((pp.front - tf).abs() + (pp.back - tb).abs()) / 2.0 / dt;
            se += err;
            n += 1;
            println!("  {id:<14} copies {} (pred {} {:.2})  truth [{:>6.1},{:>6.1}]  pred [{:>6.1},{:>6.1}]  err {:.2}D  shade {:.2}", mine.len(), pp.copies, pp.copies_confidence, tb, tf, pp.back, pp.front, err, pp.shading);
        }
    }
    println!("mean face error {:.3} D over {n} parts", se / n as f64);
}
