//! The paper's retrieval baseline: the guide is the generated object whose drawing's
//! silhouette is nearest the clipart's, fitted onto the clipart.
//!
//! The paper (section "Single-view guiding shape synthesis") compares its learned guide
//! with retrieving the nearest shape of a collection by a silhouette descriptor. Here the
//! collection is the clipart generator's: objects of every category drawn from the axis
//! views, each kept with its truth mesh in the world frame of its drawing. The
//! descriptor is the silhouette (the union of the drawing's parts) sampled on a
//! [`GRID`]² grid over its bounding box, plus the box's aspect ratio; the nearest drawing
//! of the same view by squared distance wins.

use clipflip_clipart::{Clipart, ParseOptions};
use clipflip_geom::{Point, View};
use clipflip_synth::{categories, dataset_drawings, mesh, object_seed, Camera, DatasetOptions};

/// Cells on a side of the silhouette descriptor.
pub const GRID: usize = 24;

/// One retrievable drawing.
#[derive(Clone, Debug)]
pub struct Entry {
    pub category: String,
    pub view: View,
    descriptor: Vec<f32>,
    /// The object's truth mesh, world frame of the drawing's view.
    pub obj: String,
}

/// The collection.
#[derive(Clone, Debug, Default)]
pub struct RetrievalIndex {
    pub entries: Vec<Entry>,
}

/// The silhouette descriptor of a clipart: coverage of a grid over its parts' bounding
/// box, then `ln(width / height)`, weighted so that a unit of it costs as much as a tenth
/// of the grid's cells differing.
pub fn descriptor(clipart: &Clipart) -> Vec<f32> {
    let b = clipart.parts_bbox();
    let mut d = Vec::with_capacity(GRID * GRID + 1);
    for j in 0..GRID {
        for i in 0..GRID {
            let p = Point::new(
                b.x0 + (i as f64 + 0.5) / GRID as f64 * b.width(),
                b.y0 + (j as f64 + 0.5) / GRID as f64 * b.height(),
            );
            let inside = clipart.parts.iter().any(|q| q.region.contains(p));
            d.push(f32::from(u8::from(inside)));
        }
    }
    let aspect = (b.width().max(1e-9) / b.height().max(1e-9)).ln() as f32;
    d.push(aspect * GRID as f32 / 10.0_f32.sqrt());
    d
}

impl RetrievalIndex {
    /// `objects` objects of every category from the generator seeded `seed`, indices
    /// from `first` (keep them apart from any evaluation's), axis views only.
    pub fn build(seed: u64, first: u64, objects: u64) -> RetrievalIndex {
        let opts = DatasetOptions {
            seed,
            three_quarter: 0.0,
        };
        let mut entries = Vec::new();
        for cat in categories() {
            for i in first..first + objects {
                let object = cat.object(object_seed(seed, cat.name, i));
                for d in dataset_drawings(&cat, i, &opts) {
                    let Ok(clipart) = Clipart::from_svg(d.svg.as_bytes(), &ParseOptions::default())
                    else {
                        continue;
                    };
                    if clipart.parts.is_empty() {
                        continue;
                    }
                    let camera = Camera::axis(d.truth.camera.view);
                    entries.push(Entry {
                        category: cat.name.to_string(),
                        view: d.truth.camera.view,
                        descriptor: descriptor(&clipart),
                        obj: mesh::obj(&object, &camera, &d.framing, &d.part_elements),
                    });
                }
            }
        }
        RetrievalIndex { entries }
    }

    /// The entry of `view` nearest the clipart's silhouette.
    pub fn nearest(&self, clipart: &Clipart, view: View) -> Option<&Entry> {
        let q = descriptor(clipart);
        self.entries
            .iter()
            .filter(|e| e.view == view)
            .map(|e| {
                let d: f32 = e
                    .descriptor
                    .iter()
                    .zip(&q)
                    .map(|(a, b)| (a - b) * (a - b))
                    .sum();
                (e, d)
            })
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .map(|(e, _)| e)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_drawing_retrieves_itself() {
        let index = RetrievalIndex::build(1, 0, 1);
        assert!(!index.entries.is_empty());
        let cat = clipflip_synth::category("car").unwrap();
        let d = &dataset_drawings(
            &cat,
            0,
            &DatasetOptions {
                seed: 1,
                three_quarter: 0.0,
            },
        )[3];
        let c = Clipart::from_svg(d.svg.as_bytes(), &ParseOptions::default()).unwrap();
        let e = index.nearest(&c, d.truth.camera.view).unwrap();
        assert_eq!(e.category, "car");
        assert_eq!(e.view, d.truth.camera.view);
    }
}
