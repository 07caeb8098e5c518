/// Why a guide could not be made.
///
/// Messages name the input at fault (the file name the caller gave, the map, the element);
/// the CLI adds the path it read.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Error {
    /// The file's format could not be told from its name or its first bytes.
    #[error("`{name}`: unknown guide format (expected .obj, .ply, .stl, .off, .gltf or .glb)")]
    UnknownFormat { name: String },
    /// The file is of a known format but could not be read.
    #[error("`{name}`: cannot read {format}: {message}")]
    Parse {
        name: String,
        format: &'static str,
        message: String,
    },
    /// The file holds no point (or only non-finite ones).
    #[error("`{name}`: no points")]
    Empty { name: String },
    /// A face refers to a vertex that does not exist.
    #[error("`{name}`: face {face} refers to vertex {index}, but there are {count} vertices")]
    BadIndex {
        name: String,
        face: usize,
        index: usize,
        count: usize,
    },
    /// A multi-view map is not a 16-bit RGBA PNG, or its size differs from the others'.
    #[error("map `{name}`: {message}")]
    Map { name: String, message: String },
    /// The `view.off` file of the maps is malformed or does not match the maps.
    #[error("views `{name}`: {message}")]
    Views { name: String, message: String },
    /// The clipart has no geometry part, so there is no silhouette to fit or mask with.
    #[error("the clipart has no geometry part (every part is shading or ignored)")]
    NoSilhouette,
    /// No guide sample is left after the silhouette mask.
    #[error("no guide sample falls inside the clipart silhouette ({dropped} dropped); is the guide in the right frame (--guide-frame)?")]
    AllMasked { dropped: usize },
    /// A learned model's weights file is malformed or was made for other features.
    #[error("learned model: {reason}")]
    InvalidModel { reason: String },
    /// An option is out of range.
    #[error("invalid option `{name}`: {reason}")]
    InvalidOption { name: &'static str, reason: String },
}
