/// Why a model or a benchmark case cannot be scored. Messages name the line, the file or
/// the key at fault; the caller adds the file name.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Error {
    /// An OBJ line that cannot be read (`line` is 1-based).
    #[error("line {line}: {message}")]
    Obj { line: usize, message: String },
    /// A model with no triangle at all: nothing to score.
    #[error("the model has no triangles")]
    Empty,
    /// A benchmark index (`index.json`) of the wrong shape.
    #[error("index.json: {0}")]
    Index(String),
    /// A part region that cannot be triangulated into a cap.
    #[error("part `{part}`: {message}")]
    Extrude { part: String, message: String },
    /// An option out of range.
    #[error("invalid option `{name}`: {reason}")]
    InvalidOption { name: &'static str, reason: String },
}
