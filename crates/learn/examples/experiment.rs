//! Train on some objects, score on fresh ones and on held-out groups:
//! `cargo run -p clipflip-learn --release --example experiment -- OBJECTS TREES DEPTH [GROUP,...]`

use std::time::Instant;

use clipflip_learn::{dataset, evaluate, fit_model, DataOptions, TreeParams};

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let objects: u64 = a.get(1).map_or(60, |s| s.parse().unwrap());
    let trees: usize = a.get(2).map_or(150, |s| s.parse().unwrap());
    let depth: usize = a.get(3).map_or(6, |s| s.parse().unwrap());
    let hold: Vec<String> = a
        .get(4)
        .map(|s| s.split(',').map(String::from).collect())
        .unwrap_or_default();
    let t = Instant::now();
    let data = DataOptions {
        objects,
        ..DataOptions::default()
    };
    let train = dataset::generate(&data, |c| !hold.iter().any(|g| g == c.group));
    let rows: usize = train.iter().map(|s| s.parts()).sum();
    eprintln!(
        "train: {} drawings, {} part rows in {:.1?}",
        train.len(),
        rows,
        t.elapsed()
    );
    let t = Instant::now();
    let p = TreeParams {
        trees,
        depth,
        ..TreeParams::default()
    };
    let model = fit_model(&train, &p).unwrap();
    eprintln!("fit in {:.1?}", t.elapsed());
    let fresh = DataOptions {
        first: 100_000,
        objects: (objects / 4).max(8),
        ..DataOptions::default()
    };
    let test = dataset::generate(&fresh, |_| true);
    let s = evaluate(&model, &test);
    println!(
        "{:<34} {:>6} {:>6} {:>6} {:>6} {:>6} {:>6} {:>6} {:>6} {:>6}",
        "set", "draw", "shP", "shR", "cpAcc", "cpR", "cpP", "slab", "dLog", "view"
    );
    for (k, v) in &s {
        let held = hold.iter().any(|g| k == &format!("group {g}"));
        println!(
            "{:<34} {:>6} {:>6.3} {:>6.3} {:>6.3} {:>6.3} {:>6.3} {:>6.3} {:>6.3} {:>6.3}",
            format!("{}{}", if held { "*" } else { "" }, k),
            v.drawings,
            v.shading_precision,
            v.shading_recall,
            v.copies_accuracy,
            v.copies_recall,
            v.copies_precision,
            v.slab_iou,
            v.depth_log_error,
            v.view_accuracy
        );
    }
    if let Some(out) = a.get(5) {
        std::fs::write(out, model.to_json()).unwrap();
    }
}
