//! Answers of the JSON API: errors as `{"error": message, "key"?: …, "parts"?: […]}` with a
//! 4xx/5xx status, so the app can show them and the tests can check them.

use axum::http::{header, HeaderValue, StatusCode};
use axum::response::{IntoResponse, Response};
use serde_json::{json, Value};

/// An API error: the status, a message that names what is wrong, and for annotation
/// errors the key at fault and the parts it names (so the app can mark them).
#[derive(Debug, Clone)]
pub struct ApiError {
    pub status: StatusCode,
    pub message: String,
    pub key: Option<String>,
    pub parts: Vec<String>,
    /// More fields of the body (a failed build's `conflict` and `last_good`).
    pub extra: serde_json::Map<String, Value>,
}

impl ApiError {
    pub fn new(status: StatusCode, message: impl Into<String>) -> ApiError {
        ApiError {
            status,
            message: message.into(),
            key: None,
            parts: Vec::new(),
            extra: serde_json::Map::new(),
        }
    }

    pub fn bad_request(message: impl Into<String>) -> ApiError {
        ApiError::new(StatusCode::BAD_REQUEST, message)
    }

    pub fn not_found(message: impl Into<String>) -> ApiError {
        ApiError::new(StatusCode::NOT_FOUND, message)
    }

    pub fn internal(message: impl Into<String>) -> ApiError {
        ApiError::new(StatusCode::INTERNAL_SERVER_ERROR, message)
    }

    pub fn body(&self) -> Value {
        let mut v = json!({ "error": self.message });
        if let Some(k) = &self.key {
            v["key"] = json!(k);
        }
        if !self.parts.is_empty() {
            v["parts"] = json!(self.parts);
        }
        for (k, x) in &self.extra {
            v[k] = x.clone();
        }
        v
    }
}

impl IntoResponse for ApiError {
    fn into_response(self) -> Response {
        let mut r = (self.status, axum::Json(self.body())).into_response();
        r.headers_mut()
            .insert(header::CACHE_CONTROL, HeaderValue::from_static("no-store"));
        r
    }
}

/// A JSON answer that is never cached (the project changes under it).
pub fn json(value: Value) -> Response {
    let mut r = axum::Json(value).into_response();
    r.headers_mut()
        .insert(header::CACHE_CONTROL, HeaderValue::from_static("no-store"));
    r
}

/// Body extraction failures (too large, unreadable) as JSON errors with their status.
pub fn body_rejection(e: axum::extract::rejection::BytesRejection) -> ApiError {
    let status = e.status();
    let message = if status == StatusCode::PAYLOAD_TOO_LARGE {
        "request body too large".to_string()
    } else {
        format!("cannot read the request body: {}", e.body_text())
    };
    ApiError::new(status, message)
}
