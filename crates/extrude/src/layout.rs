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
    /// Every constraint in force, with whether it binds at the answer.
    #[serde(default)]
    pub constraints: Vec<Constraint>,
    /// Guide samples that counted for no instance (their projection is in no geometry
    /// part and they lie on no part's outline, or they lie farther than
    /// [`SolveOptions::outlier_distance`](crate::SolveOptions::outlier_distance) from every
    /// volume they could count for).
    #[serde(default)]
    pub unattributed: usize,
    /// Attribution / solve rounds run (1 for the paper's attribution).
    #[serde(default)]
    pub rounds: usize,
}

impl Layout {
    /// The `layout.json` document (DESIGN.md §7, issue item 8): solver, attribution, ω,
    /// cost, every instance's `z` and `d` (SVG user units) and every constraint.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("a layout always serialises")
    }

    /// Reads a `layout.json` document back.
    pub fn from_json(text: &str) -> Result<Layout, serde_json::Error> {
        serde_json::from_str(text)
    }

    /// The instance with this id.
    pub fn instance(&self, id: &str) -> Option<&InstanceLayout> {
        self.instances.iter().find(|i| i.id == id)
    }
}

/// One constraint of the structure as the solver applied it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Constraint {
    /// A `same_depth` group: equal `z`.
    SameDepth { key: String, members: Vec<String> },
    /// A `same_thickness` group: equal `d`.
    SameThickness { key: String, members: Vec<String> },
    /// A user lock of `z`.
    DepthLock { id: String, value: f64 },
    /// A user lock of `d`.
    ThicknessLock { id: String, value: f64 },
    /// Front face of `front` ≥ front face of `back` + `margin`.
    InFront {
        front: String,
        back: String,
        /// `default` (paint order of overlapping parts), `explicit` or `copies`.
        source: String,
        /// The annotation key of an explicit pair, e.g. `in_front[0]`.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        key: Option<String>,
        margin: f64,
        /// `front(front) − front(back)` at the answer.
        gap: f64,
        binding: bool,
    },
    /// `d ≥ value` binds for this instance.
    MinThickness { id: String, value: f64 },
}

/// The minimised objective, split into its terms.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Cost {
    /// The (normalised) coverage term.
    pub cover: f64,
    /// `ω Σ d²` (normalised alike).
    pub thickness: f64,
    /// The pull of unobserved depths to their targets (see [`crate::cost`]); 0 when every
    /// instance has samples.
    #[serde(default)]
    pub prior: f64,
    /// `cover + thickness + prior`: the minimised objective.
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
