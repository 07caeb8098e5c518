/// Why a layout cannot be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Error {
    /// The constraints in force cannot all hold at once: a lock that breaks an order pair,
    /// an order pair inside a group that makes both faces equal, and the like. `conflict`
    /// names every constraint of one smallest-found conflicting set, e.g.
    /// `in_front[0] (door in front of walls)`, `parts.door.depth = 3 (lock)`.
    ///
    /// `conflict` is the message's list in the user's words (part labels where given);
    /// `constraints` the same constraints with their kind, annotation key and the parts
    /// and instances they name, so that a front end can mark them.
    #[error("the structure cannot be satisfied; these constraints conflict: {}", .conflict.join("; "))]
    Infeasible {
        conflict: Vec<String>,
        constraints: Vec<Conflict>,
    },
    /// An option is out of range (`key` names it).
    #[error("{key}: {message}")]
    Option { key: &'static str, message: String },
    /// The structure does not belong to this clipart.
    #[error("the structure has {structure} parts but the clipart has {clipart}")]
    Mismatch { structure: usize, clipart: usize },
    /// The numerical solver failed on a problem it should solve (a bug, reported as such).
    #[error("the convex solver failed ({0}); please report this with the input files")]
    Solver(String),
}

/// One constraint of a conflicting set, for a front end to mark.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Conflict {
    /// `same_depth`, `same_thickness`, `depth_lock`, `thickness_lock`, `in_front`,
    /// `copies`, `paint_order` or `least_thickness`.
    pub kind: String,
    /// The annotation key that says it (`same_depth[0]`, `parts.leg@0.depth`,
    /// `in_front[1]`); none for paint order and the least thickness, which the user never
    /// wrote.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub key: Option<String>,
    /// The instances it names (`leg@0`).
    pub instances: Vec<String>,
    /// Their parts, each once (`leg`).
    pub parts: Vec<String>,
    /// The words the message uses for it.
    pub text: String,
}

impl Conflict {
    /// Whether the user never set it (a default pair or the least thickness).
    pub fn is_default(&self) -> bool {
        self.kind == "paint_order" || self.kind == "least_thickness"
    }
}
