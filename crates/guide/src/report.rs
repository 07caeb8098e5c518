//! How many guide samples fall in each part: what `clipflip build --report` prints.

use clipflip_clipart::{Clipart, PartId};
use clipflip_geom::Frame;
use clipflip_structure::Structure;
use serde::{Deserialize, Serialize};

use crate::{Guide, Silhouette};

/// The guide samples whose projection lies inside one geometry part's region (the
/// paper's P_i before any attribution: a sample inside two overlapping parts counts for
/// both).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PartCount {
    pub id: PartId,
    pub samples: usize,
}

/// One entry per geometry part, in paint order.
pub fn part_counts(guide: &Guide, clipart: &Clipart, structure: &Structure) -> Vec<PartCount> {
    let silhouette = Silhouette::new(clipart, structure);
    let mut counts = vec![0usize; clipart.parts.len()];
    for s in &guide.samples {
        for part in silhouette.parts_at(Frame::view_to_svg(&s.p)) {
            counts[part] += 1;
        }
    }
    clipart
        .parts
        .iter()
        .enumerate()
        .filter(|(i, _)| structure.parts.get(*i).is_none_or(|p| p.copies > 0))
        .map(|(i, p)| PartCount {
            id: p.id.clone(),
            samples: counts[i],
        })
        .collect()
}
