//! The web app, embedded in the binary (`web/app/`), and the bundled example clipart.

use axum::extract::Request;
use axum::http::{header, HeaderValue, StatusCode};
use axum::response::{IntoResponse, Response};
use rust_embed::RustEmbed;

use crate::reply::ApiError;

#[derive(RustEmbed)]
#[folder = "../../web/app/"]
struct App;

/// The example clipart `clipflip serve` opens with no argument: Twemoji's chair.
pub const EXAMPLE_SVG: &[u8] = include_bytes!("../assets/example/chair.svg");
/// Its file name in the example folder.
pub const EXAMPLE_NAME: &str = "chair.svg";
/// Its attribution, written beside it.
pub const EXAMPLE_README: &[u8] = include_bytes!("../assets/example/README.md");

/// The content security policy of the app: its own scripts and styles only, no inline
/// script, images from itself (the clipart and scaffolds) and from blobs (exports).
const CSP: &str = "default-src 'self'; script-src 'self'; style-src 'self'; \
    img-src 'self' data: blob:; connect-src 'self'; object-src 'none'; \
    frame-ancestors 'none'; base-uri 'none'; form-action 'none'";

fn content_type(path: &str) -> &'static str {
    match path.rsplit('.').next().unwrap_or("") {
        "html" => "text/html; charset=utf-8",
        "js" | "mjs" => "text/javascript; charset=utf-8",
        "css" => "text/css; charset=utf-8",
        "svg" => "image/svg+xml",
        "png" => "image/png",
        "json" => "application/json",
        "ico" => "image/x-icon",
        "txt" | "md" => "text/plain; charset=utf-8",
        _ => "application/octet-stream",
    }
}

/// Decodes `%XX` escapes; `None` when an escape is malformed or the result is not UTF-8.
pub fn percent_decode(s: &str) -> Option<String> {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' {
            let hex = std::str::from_utf8(b.get(i + 1..i + 3)?).ok()?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

/// Serves a file of the app (`/` is `index.html`). Paths are decoded first and any `..`,
/// backslash or NUL refused, so no spelling of a traversal reaches the lookup.
pub async fn serve(req: Request) -> Response {
    if req.method() != axum::http::Method::GET && req.method() != axum::http::Method::HEAD {
        return ApiError::new(
            StatusCode::METHOD_NOT_ALLOWED,
            "the app's files are read-only",
        )
        .into_response();
    }
    let raw = req.uri().path();
    let Some(path) = percent_decode(raw) else {
        return ApiError::bad_request(format!("malformed path `{raw}`")).into_response();
    };
    if path
        .split('/')
        .any(|seg| seg == ".." || seg.contains(['\\', '\0']))
    {
        return ApiError::bad_request(format!("path `{raw}` refused: it leaves the app"))
            .into_response();
    }
    let rel = path.trim_start_matches('/');
    let rel = if rel.is_empty() { "index.html" } else { rel };
    match App::get(rel) {
        Some(file) => {
            let mut r = (
                [(header::CONTENT_TYPE, content_type(rel))],
                file.data.into_owned(),
            )
                .into_response();
            let h = r.headers_mut();
            h.insert(
                header::CONTENT_SECURITY_POLICY,
                HeaderValue::from_static(CSP),
            );
            // The app is small and changes with the binary: always revalidate.
            h.insert(header::CACHE_CONTROL, HeaderValue::from_static("no-cache"));
            r
        }
        None => ApiError::not_found(format!("no file `{rel}` in the app")).into_response(),
    }
}
