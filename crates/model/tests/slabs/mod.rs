//! A fixed layout for tests and benches of the model stage, so that their figures do not
//! move with the solver.

use clipflip_clipart::Clipart;
use clipflip_extrude::{Layout, LayoutSource};
use clipflip_structure::Structure;

/// Slabs: every instance 10% of the drawing thick, later instances further in front.
pub fn slabs(clipart: &Clipart, structure: &Structure) -> Layout {
    let size = clipart.view_box.width().max(clipart.view_box.height());
    let n = structure.instances.len().max(1) as f64;
    Layout::placed(clipart, structure, "slabs", LayoutSource::Shape, |k| {
        (0.3 * size * (k as f64 / n - 0.5), 0.1 * size)
    })
}
