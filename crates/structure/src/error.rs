/// Why an annotation file cannot be used. Every message names the key and the ids at fault.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Error {
    /// Not JSON, or JSON of the wrong shape (an unknown key, a wrong type); `path` is the
    /// key's path in the document, e.g. `parts.leg_l.copies`.
    #[error("{path}: {message}")]
    Schema { path: String, message: String },
    /// `version` is not 1 or 2.
    #[error("version: unsupported annotation version {0} (this ClipFlip reads versions 1 and 2)")]
    Version(u64),
    /// An unknown `view` name.
    #[error("view: {0}")]
    View(String),
    /// A part or instance id that the clipart does not have.
    #[error("{key}: unknown part or instance `{id}`")]
    UnknownId { key: String, id: String },
    /// `copies` below 1.
    #[error("parts.{part}.copies: must be at least 1, got {copies}")]
    Copies { part: String, copies: i64 },
    /// A number that must be finite (and positive where it says so) is not.
    #[error("{key}: {message}")]
    Value { key: String, message: String },
    /// A group names the same instance twice (directly or through a bare part id).
    #[error("{key}: names `{id}` twice")]
    Duplicate { key: String, id: String },
    /// The `in_front` pairs (with the default pairs) contain a cycle: `cycle[i]` is in
    /// front of `cycle[i + 1]` because of `because[i]` (a key, `paint order` or `copies`).
    #[error("in_front: the depth order has a cycle: {}", cycle_text(.cycle, .because))]
    Cycle {
        cycle: Vec<String>,
        because: Vec<String>,
    },
    /// Two locks that cannot both hold: different values in one equality group.
    #[error("{key}: `{a}` is locked to {va} but `{b}` is locked to {vb}, and the group makes them equal")]
    LockConflict {
        key: String,
        a: String,
        va: f64,
        b: String,
        vb: f64,
    },
    /// An `in_front` pair names the same instance on both sides.
    #[error("{key}: `{id}` cannot be in front of itself")]
    SelfOrder { key: String, id: String },
}

fn cycle_text(cycle: &[String], because: &[String]) -> String {
    cycle
        .windows(2)
        .zip(because)
        .map(|(w, b)| format!("{} in front of {} ({b})", w[0], w[1]))
        .collect::<Vec<_>>()
        .join(", ")
}
