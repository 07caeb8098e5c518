//! Every category grows valid objects, and every drawing of them is clipart the parser
//! reads with truth that matches it element for element.

use clipflip_clipart::{Clipart, ParseOptions};
use clipflip_synth::{categories, dataset_drawings, DatasetOptions, ElementRole};

const OBJECTS: u64 = 12;

#[test]
fn every_category_draws_parseable_clipart_whose_truth_matches() {
    let opts = DatasetOptions::default();
    let cats = categories();
    assert!(!cats.is_empty());
    for cat in &cats {
        for i in 0..OBJECTS {
            for d in dataset_drawings(cat, i, &opts) {
                let what = format!("{cat:?} #{i} from {:?}", d.truth.camera);
                let clipart = Clipart::from_svg(d.svg.as_bytes(), &ParseOptions::default())
                    .unwrap_or_else(|e| panic!("{what}: {e}\n{}", d.svg));
                let geometry: Vec<_> = d
                    .truth
                    .elements
                    .iter()
                    .filter(|e| e.role == ElementRole::Geometry)
                    .collect();
                assert!(!geometry.is_empty(), "{what}: nothing drawn");
                assert!(d.truth.depth > 0.0, "{what}: no depth");
                for e in &geometry {
                    assert!(
                        !e.instances.is_empty(),
                        "{what}: {} has no instance",
                        e.what
                    );
                    for s in &e.instances {
                        assert!(
                            s.z.is_finite() && s.d.is_finite() && s.d >= 0.0,
                            "{what}: {} slab {s:?}",
                            e.what
                        );
                    }
                }
                // The depth is the extent of the main masses: some part reaches each end.
                let half = d.truth.depth / 2.0;
                let slabs = || geometry.iter().flat_map(|e| e.instances.iter());
                assert!(
                    slabs().any(|s| (s.front() - half).abs() < 1e-6),
                    "{what}: no front"
                );
                assert!(
                    slabs().any(|s| (s.back() + half).abs() < 1e-6),
                    "{what}: no back"
                );
                for p in &clipart.parts {
                    let t = d.truth.elements.get(p.element_index).unwrap_or_else(|| {
                        panic!(
                            "{what}: part {} of element {} has no truth",
                            p.id, p.element_index
                        )
                    });
                    assert_eq!(t.index, p.element_index);
                    if let Some(id) = &t.id {
                        assert_eq!(&p.element, id, "{what}");
                    }
                }
                // Every geometry element comes out of the parser as at least one part.
                for e in &geometry {
                    assert!(
                        clipart.parts.iter().any(|p| p.element_index == e.index),
                        "{what}: element {} ({}) made no part",
                        e.index,
                        e.what
                    );
                }
            }
        }
    }
}

#[test]
fn drawings_repeat_from_their_seed() {
    let opts = DatasetOptions::default();
    for cat in categories() {
        let a = dataset_drawings(&cat, 3, &opts);
        let b = dataset_drawings(&cat, 3, &opts);
        assert_eq!(a, b, "{cat:?}");
    }
}
