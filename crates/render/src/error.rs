/// Why a render could not be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Error {
    /// A camera name that is not a view, `upper45` or `azA,elE`.
    #[error("unknown view `{0}`: expected front, back, left, right, side, top, bottom, upper45 or azA,elE (degrees, |E| ≤ 90)")]
    Camera(String),
    /// The PNG encoder failed.
    #[error("cannot encode the PNG: {0}")]
    Png(String),
}
