/// Why a model cannot be built from a layout.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Error {
    /// The layout does not have one entry per structure instance, in order.
    #[error("the layout has {layout} instances but the structure has {structure}")]
    InstanceCount { layout: usize, structure: usize },
    /// A layout entry names a different instance than the structure at its position.
    #[error("layout instance {index} is `{layout}` but the structure's is `{structure}`")]
    InstanceId {
        index: usize,
        layout: String,
        structure: String,
    },
    /// A depth or thickness that is not a finite number, or a negative thickness.
    #[error("instance `{id}`: {message}")]
    Value { id: String, message: String },
}
