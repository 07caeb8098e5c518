//! The JSON API under `/api`. The app uses nothing else, and the tests use the same.
//!
//! | method and path | body | answer |
//! |---|---|---|
//! | `GET /api/project` | | the folder, its SVG files, the open clipart, its parts, annotations and structure |
//! | `POST /api/open?file=NAME.svg` | | opens another SVG of the folder; answers like `/api/project` |
//! | `POST /api/upload?name=NAME.svg[&exists=ask\|rename]` | SVG bytes | saves it as a new file (never over one: `NAME-1.svg` when NAME is taken) and opens it (201); with `exists=ask` a taken name is a 409 `{error, existing, suggested}` and nothing is written |
//! | `GET /api/clipart.svg` | | the open SVG, unchanged |
//! | `GET /api/parts` | | size, palette and parts (id, fill, bbox, outline path `d`, role …) |
//! | `GET /api/annotations` | | `{annotations, structure}` |
//! | `PUT /api/annotations` | annotation JSON | saved when it resolves, else 422 `{error, key, parts}` |
//!
//! `/api/project` also gives `last_good`: while the saved annotations do not build, the last
//! ones that did (kept as `NAME.last-good.json`), for the app's one-click revert.
//! | `GET /api/drawing` | | `{drawing}` (null before the first save) |
//! | `PUT /api/drawing` | drawing JSON | saved to `NAME.drawing.json` |
//!
//! Errors are `{"error": message}` with a 4xx status (5xx only for the server's own
//! faults); a body over the limit is a 413.

use std::collections::HashMap;
use std::sync::Arc;

use axum::body::Bytes;
use axum::extract::rejection::{BytesRejection, QueryRejection};
use axum::extract::{OriginalUri, Query, State};
use axum::http::{header, HeaderValue, StatusCode};
use axum::response::{IntoResponse, Response};
use serde_json::{json, Value};

use crate::folder::{self, drawing_name};
use crate::reply::{body_rejection, json, ApiError};
use crate::session::{parse_clipart, Session};
use crate::AppState;

type Params = Result<Query<HashMap<String, String>>, QueryRejection>;
type Body = Result<Bytes, BytesRejection>;

/// Runs `f` off the async threads (parsing and solving take milliseconds to seconds) and
/// turns a panic into a 500, so no request can take the server down.
pub async fn blocking<T: Send + 'static>(
    f: impl FnOnce() -> Result<T, ApiError> + Send + 'static,
) -> Result<T, ApiError> {
    match tokio::task::spawn_blocking(f).await {
        Ok(r) => r,
        Err(e) if e.is_panic() => {
            let what = e
                .into_panic()
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .unwrap_or_default();
            log::error!("a request panicked: {what}");
            Err(ApiError::internal(format!(
                "internal error while handling the request {what}"
            )))
        }
        Err(_) => Err(ApiError::internal("the request was cancelled")),
    }
}

fn param(params: Params, name: &str) -> Result<String, ApiError> {
    let Query(map) = params.map_err(|e| ApiError::bad_request(e.body_text()))?;
    map.get(name)
        .cloned()
        .ok_or_else(|| ApiError::bad_request(format!("the query parameter `{name}` is missing")))
}

fn utf8(body: &Bytes, what: &str) -> Result<String, ApiError> {
    String::from_utf8(body.to_vec())
        .map_err(|_| ApiError::bad_request(format!("the {what} is not UTF-8 text")))
}

/// Everything the app needs when it starts.
pub fn project_json(state: &AppState, s: &Session) -> Value {
    let drawing = drawing_name(&s.file);
    json!({
        "folder": state.folder.root().display().to_string(),
        "files": state.folder.svg_files(),
        "file": s.file,
        "annotations_file": folder::annotations_name(&s.file),
        "drawing_file": drawing,
        "annotations_problem": s.unusable_annotations.as_ref().map(|(_, why)| why),
        // The last annotations that built, while the current ones do not (the way back).
        "last_good": s.last_good,
        "last_good_file": s.last_good.as_ref().map(|_| folder::last_good_name(&s.file)),
        "clipart": s.parts_json(),
        "annotations": s.annotations,
        "structure": s.structure_json(),
        "pipeline": crate::pipeline::AVAILABLE,
    })
}

pub async fn project(State(state): State<Arc<AppState>>) -> Result<Response, ApiError> {
    blocking(move || {
        let s = state.session();
        Ok(json(project_json(&state, &s)))
    })
    .await
}

pub async fn open(
    State(state): State<Arc<AppState>>,
    params: Params,
) -> Result<Response, ApiError> {
    let file = param(params, "file")?;
    blocking(move || {
        let session = Session::open(&state.folder, &file)?;
        let mut s = state.session();
        *s = session;
        state.pipeline_reset();
        Ok(json(project_json(&state, &s)))
    })
    .await
}

pub async fn upload(
    State(state): State<Arc<AppState>>,
    params: Params,
    body: Body,
) -> Result<Response, ApiError> {
    let Query(q) = params.map_err(|e| ApiError::bad_request(e.body_text()))?;
    let name = q
        .get("name")
        .cloned()
        .ok_or_else(|| ApiError::bad_request("the query parameter `name` is missing"))?;
    // What to do when the folder already has a file of that name: `rename` (the default)
    // writes `NAME-1.svg`; `ask` answers 409 with the name it would use, so the app can
    // ask the user before a second copy appears in the folder.
    let ask = match q.get("exists").map(String::as_str) {
        None | Some("rename") => false,
        Some("ask") => true,
        Some(other) => {
            return Err(ApiError::bad_request(format!(
                "`exists` must be `ask` or `rename`, got `{other}`"
            )))
        }
    };
    let body = body.map_err(body_rejection)?;
    blocking(move || {
        folder::check_name(&name)?;
        if !folder::is_svg_name(&name) {
            return Err(ApiError::bad_request(format!(
                "`{name}`: an uploaded clipart must be an .svg file"
            )));
        }
        // Refuse what cannot be opened before anything is written.
        parse_clipart(&name, &body)?;
        if ask && state.folder.exists(&name)? {
            let suggested = state.folder.free_name(&name)?;
            let mut r = json(json!({
                "error": format!("`{name}` is already in the project folder; the upload would be saved as `{suggested}`"),
                "existing": name,
                "suggested": suggested,
            }));
            *r.status_mut() = StatusCode::CONFLICT;
            return Ok(r);
        }
        let saved = state.folder.create_new(&name, &body)?;
        let session = Session::open(&state.folder, &saved)?;
        let mut s = state.session();
        *s = session;
        state.pipeline_reset();
        let mut r = json(project_json(&state, &s));
        *r.status_mut() = StatusCode::CREATED;
        Ok(r)
    })
    .await
}

pub async fn clipart_svg(State(state): State<Arc<AppState>>) -> Result<Response, ApiError> {
    let svg = state.session().svg.clone();
    let mut r = ([(header::CONTENT_TYPE, "image/svg+xml")], svg).into_response();
    // Opened on its own, the user's SVG runs no script.
    r.headers_mut().insert(
        header::CONTENT_SECURITY_POLICY,
        HeaderValue::from_static("sandbox; default-src 'none'; style-src 'unsafe-inline'"),
    );
    r.headers_mut()
        .insert(header::CACHE_CONTROL, HeaderValue::from_static("no-store"));
    Ok(r)
}

pub async fn parts(State(state): State<Arc<AppState>>) -> Result<Response, ApiError> {
    blocking(move || Ok(json(state.session().parts_json()))).await
}

pub async fn get_annotations(State(state): State<Arc<AppState>>) -> Result<Response, ApiError> {
    blocking(move || {
        let s = state.session();
        Ok(json(
            json!({"annotations": s.annotations, "structure": s.structure_json()}),
        ))
    })
    .await
}

pub async fn put_annotations(
    State(state): State<Arc<AppState>>,
    body: Body,
) -> Result<Response, ApiError> {
    let body = body.map_err(body_rejection)?;
    blocking(move || {
        let text = utf8(&body, "annotation file")?;
        let mut s = state.session();
        s.set_annotations(&state.folder, &text)?;
        Ok(json(
            json!({"annotations": s.annotations, "structure": s.structure_json()}),
        ))
    })
    .await
}

pub async fn get_drawing(State(state): State<Arc<AppState>>) -> Result<Response, ApiError> {
    blocking(move || {
        let name = drawing_name(&state.session().file);
        let raw = match state.folder.read_optional(&name)? {
            None => b"null".to_vec(),
            Some(bytes) => {
                // Checked, but sent as stored: re-serialising would round floats.
                serde_json::from_slice::<serde::de::IgnoredAny>(&bytes).map_err(|e| {
                    ApiError::new(
                        StatusCode::UNPROCESSABLE_ENTITY,
                        format!("{name}: not a drawing this app wrote: {e}"),
                    )
                })?;
                bytes
            }
        };
        let mut body =
            format!("{{\"file\":{},\"drawing\":", Value::from(name.as_str())).into_bytes();
        body.extend_from_slice(&raw);
        body.push(b'}');
        let mut r = ([(header::CONTENT_TYPE, "application/json")], body).into_response();
        r.headers_mut()
            .insert(header::CACHE_CONTROL, HeaderValue::from_static("no-store"));
        Ok(r)
    })
    .await
}

pub async fn put_drawing(
    State(state): State<Arc<AppState>>,
    body: Body,
) -> Result<Response, ApiError> {
    let body = body.map_err(body_rejection)?;
    blocking(move || {
        let doc: Value = serde_json::from_slice(&body)
            .map_err(|e| ApiError::bad_request(format!("the drawing is not JSON: {e}")))?;
        check_drawing(&doc)?;
        let name = drawing_name(&state.session().file);
        state.folder.write(&name, &body)?;
        Ok(json(json!({"file": name, "bytes": body.len()})))
    })
    .await
}

/// The drawing is the app's own document; the server checks its frame only.
fn check_drawing(doc: &Value) -> Result<(), ApiError> {
    let bad = |m: &str| Err(ApiError::bad_request(format!("drawing: {m}")));
    let Some(obj) = doc.as_object() else {
        return bad("must be a JSON object");
    };
    if obj.get("version").and_then(Value::as_u64) != Some(1) {
        return bad("`version` must be 1");
    }
    for key in ["layers", "shapes"] {
        if !obj.get(key).is_some_and(Value::is_array) {
            return bad(&format!("`{key}` must be an array"));
        }
    }
    Ok(())
}

pub async fn not_found(OriginalUri(uri): OriginalUri) -> ApiError {
    ApiError::not_found(format!("no API endpoint {}", uri.path()))
}

pub async fn method_not_allowed(
    method: axum::http::Method,
    OriginalUri(uri): OriginalUri,
) -> ApiError {
    ApiError::new(
        StatusCode::METHOD_NOT_ALLOWED,
        format!("{method} is not allowed on {}", uri.path()),
    )
}
