//! A fixed layout for tests and benches of the model stage, so that their figures do not
//! move with the solver.

use clipflip_clipart::Clipart;
use clipflip_extrude::{InstanceLayout, Layout, LayoutSource};
use clipflip_structure::Structure;

/// Slabs: every instance 10% of the drawing thick, later instances further in front.
pub fn slabs(clipart: &Clipart, structure: &Structure) -> Layout {
    let size = clipart.view_box.width().max(clipart.view_box.height());
    let n = structure.instances.len().max(1) as f64;
    Layout {
        solver: "slabs".into(),
        attribution: "none".into(),
        omega: 0.0,
        cost: Default::default(),
        instances: structure
            .instances
            .iter()
            .enumerate()
            .map(|(k, i)| InstanceLayout {
                id: i.id.clone(),
                part: clipart.parts[i.part].id.to_string(),
                z: 0.3 * size * (k as f64 / n - 0.5),
                d: 0.1 * size,
                samples: 0,
                source: LayoutSource::Shape,
            })
            .collect(),
        constraints: Vec::new(),
        unattributed: 0,
        rounds: 0,
    }
}
