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
    /// Default paint-order pairs the solver relaxed because the user's constraints made
    /// them impossible, in words naming the parts (the structure's own relaxations are in
    /// its warnings).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub warnings: Vec<String>,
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

    /// A layout placed by hand, not solved: instance `k` of `structure` at
    /// `(z, d) = depth(k)`, every instance from `source`, no cost and no constraints (for
    /// tests, benches and tools that set depths themselves). `solver` names the placement
    /// in `layout.json`.
    pub fn placed(
        clipart: &clipflip_clipart::Clipart,
        structure: &clipflip_structure::Structure,
        solver: &str,
        source: LayoutSource,
        mut depth: impl FnMut(usize) -> (f64, f64),
    ) -> Layout {
        Layout {
            solver: solver.into(),
            attribution: "none".into(),
            omega: 0.0,
            cost: Cost::default(),
            instances: structure
                .instances
                .iter()
                .enumerate()
                .map(|(k, inst)| {
                    let (z, d) = depth(k);
                    InstanceLayout {
                        id: inst.id.clone(),
                        part: clipart.parts[inst.part].id.to_string(),
                        z,
                        d,
                        samples: 0,
                        source,
                    }
                })
                .collect(),
            constraints: Vec::new(),
            unattributed: 0,
            rounds: 0,
            warnings: Vec::new(),
        }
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

#[cfg(test)]
mod tests {
    use super::*;
    use clipflip_clipart::{Clipart, ParseOptions};
    use clipflip_structure::Structure;

    /// A placed layout has one entry per instance, in the structure's order, with the
    /// depths given and the source named, and reads back from its JSON.
    #[test]
    fn placed_layouts_follow_the_structure() {
        let svg = br#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 10 10">
            <rect x="1" y="1" width="3" height="3"/><rect x="5" y="5" width="3" height="3"/>
        </svg>"#;
        let clipart = Clipart::from_svg(svg, &ParseOptions::default()).unwrap();
        let structure = Structure::defaults(&clipart);
        let layout = Layout::placed(&clipart, &structure, "slabs", LayoutSource::Locked, |k| {
            (k as f64, 2.0 + k as f64)
        });
        let got: Vec<_> = layout
            .instances
            .iter()
            .map(|i| (i.id.as_str(), i.part.as_str(), i.z, i.d, i.source))
            .collect();
        let want = [
            ("path0", "path0", 0.0, 2.0, LayoutSource::Locked),
            ("path1", "path1", 1.0, 3.0, LayoutSource::Locked),
        ];
        assert_eq!(got, want);
        assert_eq!(layout.solver, "slabs");
        assert_eq!(Layout::from_json(&layout.to_json()).unwrap(), layout);
    }
}
