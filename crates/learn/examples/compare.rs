//! Object features of a clipart next to those of generated drawings of a category and
//! view, with the model's depth prediction for each:
//! `compare -- FILE.svg VIEW CATEGORY MODEL.json`
use clipflip_clipart::{Clipart, ParseOptions};
use clipflip_guide::learned::{features, features::OBJECT_FEATURES, predict, Model, ViewClass};
use clipflip_learn::{dataset, DataOptions};

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let svg = std::fs::read(&a[1]).unwrap();
    let view: clipflip_geom::View = a[2].parse().unwrap();
    let model = Model::from_json(&std::fs::read_to_string(&a[4]).unwrap()).unwrap();
    let c = Clipart::from_svg(&svg, &ParseOptions::default()).unwrap();
    let f = features(&c);
    let p = predict(&model, &c, &f, Some(view));
    let mut cols = vec![(
        String::from("input"),
        f.object.clone(),
        p.depth / f.scale,
        f64::NAN,
    )];
    let data = DataOptions {
        objects: 6,
        first: 1 << 40,
        ..DataOptions::default()
    };
    let samples = dataset::generate(&data, |k| k.name == a[3]);
    for s in samples
        .iter()
        .filter(|s| s.view == ViewClass::of(view) && !s.three_quarter)
        .take(6)
    {
        let probs = clipflip_guide::learned::view_probabilities(&model, &s.features);
        let best = (0..3)
            .max_by(|&x, &y| probs[x].total_cmp(&probs[y]))
            .unwrap();
        let pr = clipflip_guide::learned::predict_with(
            &model,
            &s.features,
            &s.prior,
            Some(view),
            probs,
            ViewClass::ALL[best],
            ViewClass::ALL[best],
        );
        cols.push((
            format!("obj{}", s.object),
            s.features.object.clone(),
            pr.depth / s.features.scale,
            s.depth_log.exp() * s.prior.depth / s.features.scale,
        ));
    }
    print!("{:<16}", "");
    for (n, _, _, _) in &cols {
        print!("{n:>9}");
    }
    println!();
    print!("{:<16}", "D/S predicted");
    for (_, _, d, _) in &cols {
        print!("{d:>9.3}");
    }
    println!();
    print!("{:<16}", "D/S truth");
    for (_, _, _, t) in &cols {
        print!("{t:>9.3}");
    }
    println!();
    for (k, name) in OBJECT_FEATURES.iter().enumerate() {
        print!("{name:<16}");
        for (_, o, _, _) in &cols {
            print!("{:>9.3}", o[k]);
        }
        println!();
    }
}
