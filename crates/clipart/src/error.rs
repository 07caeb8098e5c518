/// Why an SVG could not become a clipart.
///
/// The messages name what is wrong; the file name is added by the caller, which knows it.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Error {
    /// The input has no bytes (or only white space).
    #[error("the file is empty")]
    Empty,
    /// The bytes are not an SVG document usvg can read.
    #[error("not an SVG document: {0}")]
    NotSvg(String),
    /// The SVG parsed but nothing in it fills or strokes any area.
    #[error("the SVG has no parts: nothing in it fills or strokes any area")]
    NoParts,
    /// The clipart asks for more work than a [`Limits`](crate::Limits) allows.
    #[error("{}{what}; ClipFlip's limit is {limit} (the input is far larger or more tangled than clipart)", .element.as_ref().map(|e| format!("{e}: ")).unwrap_or_default())]
    Limit {
        /// What was counted, e.g. `5000 parts`.
        what: String,
        /// The element at fault, where one is.
        element: Option<String>,
        limit: usize,
    },
    /// A parse option is out of range.
    #[error("invalid option `{name}`: {reason}")]
    InvalidOption { name: &'static str, reason: String },
}
