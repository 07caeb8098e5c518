use serde::{Deserialize, Serialize};

/// The solver's answer: every part instance's depth centre `z` and thickness `d`, in SVG
/// user units along the view frame's `w` axis, so instance `i` occupies
/// `[z − d/2, z + d/2]` in `w` over its part's region.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Layout {
    /// `"exact"` or `"greedy"`.
    pub solver: String,
    /// `"attributed"` or `"paper"`.
    pub attribution: String,
    pub omega: f64,
    pub cost: Cost,
    /// One entry per [`clipflip_structure::Structure::instances`] entry, same order.
    pub instances: Vec<InstanceLayout>,
}

/// The minimised objective, split into its terms.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Cost {
    /// The (normalised) coverage term.
    pub cover: f64,
    /// `ω Σ d²` (normalised alike).
    pub thickness: f64,
    pub total: f64,
}

/// Where an instance's `z` and `d` come from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LayoutSource {
    /// Solved from guide samples.
    Guide,
    /// No samples: thickness from the 2D shape, depth from the order.
    Shape,
    /// Copies whose clusters coincided, spread over the depth of what they overlap.
    Spread,
    /// Locked by the user.
    Locked,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct InstanceLayout {
    /// The instance id (`part` or `part@k`).
    pub id: String,
    /// The part id.
    pub part: String,
    pub z: f64,
    pub d: f64,
    /// Guide samples attributed to it.
    pub samples: usize,
    pub source: LayoutSource,
}

impl InstanceLayout {
    /// `w` of the face towards the input viewer.
    pub fn front(&self) -> f64 {
        self.z + 0.5 * self.d
    }

    /// `w` of the face away from the input viewer.
    pub fn back(&self) -> f64 {
        self.z - 0.5 * self.d
    }
}
