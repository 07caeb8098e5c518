//! Building and rendering through `clipflip-pipeline` (wired when that crate lands).

use std::sync::Arc;

use axum::extract::State;
use axum::http::StatusCode;
use axum::response::Response;

use crate::reply::ApiError;
use crate::AppState;

/// Whether this binary can build and render scaffolds.
pub const AVAILABLE: bool = false;

fn unavailable() -> ApiError {
    ApiError::new(
        StatusCode::SERVICE_UNAVAILABLE,
        "building and rendering scaffolds is not in this build of ClipFlip yet",
    )
}

pub async fn build(State(_state): State<Arc<AppState>>) -> Result<Response, ApiError> {
    Err(unavailable())
}

pub async fn render(State(_state): State<Arc<AppState>>) -> Result<Response, ApiError> {
    Err(unavailable())
}
