use clipflip_geom::{P3, V3};
use serde::{Deserialize, Serialize};

/// One point of the guide, in the clipart's view frame `(u, v, w)` (see
/// [`clipflip_geom::Frame`]): its projection onto the clipart is `(u, −v)` in SVG user
/// units, `w` its depth towards the input viewer.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct GuideSample {
    pub p: P3,
    /// Unit outward normal, when the source knows it.
    pub n: Option<V3>,
}

/// The guide samples of a clipart, masked by its silhouette.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Guide {
    pub samples: Vec<GuideSample>,
    /// Samples the silhouette mask dropped.
    pub dropped: usize,
}

impl Guide {
    /// The samples as a binary PLY (with normals where known) in the **world frame** of
    /// DESIGN.md, like the exported models, so the two overlay in any viewer; reading the
    /// file back with [`GuideFrame::World`](crate::GuideFrame::World) gives these samples
    /// again (to `f32` precision). This is what `clipflip build --save-guide` writes.
    pub fn to_ply(&self, frame: &clipflip_geom::Frame) -> Vec<u8> {
        crate::format::write_ply_points(&self.world_samples(frame))
    }

    /// The samples in the world frame.
    pub fn world_samples(&self, frame: &clipflip_geom::Frame) -> Vec<GuideSample> {
        self.samples
            .iter()
            .map(|s| GuideSample {
                p: frame.to_world(s.p),
                n: s.n.map(|n| frame.vector_to_world(n)),
            })
            .collect()
    }

    /// Samples kept by the silhouette mask.
    pub fn kept(&self) -> usize {
        self.samples.len()
    }
}
