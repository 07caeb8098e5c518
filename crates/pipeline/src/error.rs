/// Which input an [`Error`] is about, so a front end can name the file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Input {
    /// The clipart SVG.
    Clipart,
    /// The annotation JSON.
    Annotations,
    /// The guide (file, folder or samples).
    Guide,
    /// The build options (a view name, a size).
    Options,
}

/// Why a build failed. Messages name the element, key or id at fault; [`Error::input`]
/// says which input it is, for the caller to name the file.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Error {
    #[error(transparent)]
    Clipart(#[from] clipflip_clipart::Error),
    #[error(transparent)]
    Annotations(#[from] clipflip_structure::Error),
    #[error(transparent)]
    Guide(#[from] clipflip_guide::Error),
    /// The solver could not meet the structure (infeasible constraints, say).
    #[error(transparent)]
    Solve(#[from] clipflip_extrude::Error),
    /// The layout does not fit the structure.
    #[error(transparent)]
    Model(#[from] clipflip_model::Error),
    #[error(transparent)]
    Render(#[from] clipflip_render::Error),
    /// A layout document that is not valid JSON of the layout schema.
    #[error("layout: {0}")]
    Layout(String),
    /// An option out of range.
    #[error("invalid option `{name}`: {reason}")]
    Option { name: &'static str, reason: String },
}

impl Error {
    /// The input at fault.
    pub fn input(&self) -> Input {
        match self {
            Error::Clipart(_) => Input::Clipart,
            Error::Annotations(_) | Error::Solve(_) => Input::Annotations,
            Error::Guide(_) => Input::Guide,
            Error::Model(_) | Error::Layout(_) => Input::Annotations,
            Error::Render(_) | Error::Option { .. } => Input::Options,
        }
    }
}
