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
