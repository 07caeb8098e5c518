//! Training: the same options give the same weights file on any number of threads, the
//! file loads, and held-out groups are checked and left out.

use clipflip_guide::learned::Model;
use clipflip_learn::{dataset, evaluate, train, DataOptions, TrainOptions, TreeParams};

fn tiny(hold_out: &[&str]) -> TrainOptions {
    TrainOptions {
        data: DataOptions {
            objects: 1,
            ..DataOptions::default()
        },
        trees: TreeParams {
            trees: 4,
            depth: 3,
            ..TreeParams::default()
        },
        hold_out: hold_out.iter().map(|s| s.to_string()).collect(),
        ..TrainOptions::default()
    }
}

fn on_threads<T: Send>(n: usize, f: impl FnOnce() -> T + Send) -> T {
    rayon::ThreadPoolBuilder::new()
        .num_threads(n)
        .build()
        .unwrap()
        .install(f)
}

#[test]
fn training_repeats_bit_for_bit_on_any_number_of_threads() {
    let opts = tiny(&["seats", "aircraft"]);
    let one = on_threads(1, || train(&opts).unwrap()).to_json();
    let two = on_threads(2, || train(&opts).unwrap()).to_json();
    assert_eq!(one, two);
    let m = Model::from_json(&one).unwrap();
    assert_eq!(m.training.held_out, vec!["seats", "aircraft"]);
    assert!(!m
        .training
        .categories
        .iter()
        .any(|c| c == "chair" || c == "airliner"));
    assert!(m.training.categories.iter().any(|c| c == "car"));
    // Scored on a held-out group it never saw.
    let test = dataset::generate(
        &DataOptions {
            first: 1 << 40,
            objects: 1,
            ..DataOptions::default()
        },
        |c| c.group == "seats",
    );
    let scores = evaluate(&m, &test);
    assert!(scores["group seats"].drawings > 0);
    assert!(scores["all"].view_accuracy.is_finite());
}

#[test]
fn unknown_groups_are_named() {
    let e = train(&tiny(&["spaceships"])).unwrap_err().to_string();
    assert!(e.contains("spaceships") && e.contains("seats"), "{e}");
}
