/// Why a layout cannot be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Error {
    /// The constraints in force cannot all hold at once: a lock that breaks an order pair,
    /// an order pair inside a group that makes both faces equal, and the like. `conflict`
    /// names every constraint of one smallest-found conflicting set, e.g.
    /// `in_front[0] (door in front of walls)`, `parts.door.depth = 3 (lock)`.
    #[error("the structure cannot be satisfied; these constraints conflict: {}", .conflict.join("; "))]
    Infeasible { conflict: Vec<String> },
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
