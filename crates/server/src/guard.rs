//! Who may talk to the server: only pages it served itself.
//!
//! A web page from elsewhere can make the browser send requests to 127.0.0.1, and with DNS
//! rebinding even under its own host name. So every request must carry a `Host` that is
//! one of the server's own addresses, and an `Origin`, when the browser sends one, that is
//! `http://` + one of them; `Sec-Fetch-Site: cross-site` is refused too. Anything else gets
//! a 403 with a JSON error before any handler runs.

use std::sync::Arc;

use axum::extract::{Request, State};
use axum::http::{header, HeaderValue, StatusCode};
use axum::middleware::Next;
use axum::response::{IntoResponse, Response};

use crate::reply::ApiError;
use crate::AppState;

/// The `Host` values the server answers to when it listens on `addr`: the address itself,
/// and `localhost` and both loopback addresses when it is a loopback or unspecified address.
pub fn allowed_hosts(addr: std::net::SocketAddr) -> Vec<String> {
    let port = addr.port();
    let mut hosts = vec![match addr {
        std::net::SocketAddr::V4(a) => format!("{}:{port}", a.ip()),
        std::net::SocketAddr::V6(a) => format!("[{}]:{port}", a.ip()),
    }];
    if addr.ip().is_loopback() || addr.ip().is_unspecified() {
        for h in ["127.0.0.1", "localhost", "[::1]"] {
            let h = format!("{h}:{port}");
            if !hosts.contains(&h) {
                hosts.push(h);
            }
        }
    }
    hosts
}

pub async fn check(State(state): State<Arc<AppState>>, req: Request, next: Next) -> Response {
    if let Err(e) = admit(&state.allowed_hosts, &req) {
        return e.into_response();
    }
    let mut resp = next.run(req).await;
    let h = resp.headers_mut();
    h.insert(
        header::X_CONTENT_TYPE_OPTIONS,
        HeaderValue::from_static("nosniff"),
    );
    h.insert(
        header::REFERRER_POLICY,
        HeaderValue::from_static("no-referrer"),
    );
    h.insert(header::X_FRAME_OPTIONS, HeaderValue::from_static("DENY"));
    resp
}

fn admit(allowed: &[String], req: &Request) -> Result<(), ApiError> {
    let forbidden = |m: String| Err(ApiError::new(StatusCode::FORBIDDEN, m));
    let headers = req.headers();
    let host = match headers.get(header::HOST).map(|h| h.to_str()) {
        Some(Ok(h)) => h.to_ascii_lowercase(),
        Some(Err(_)) => return forbidden("the Host header is not text".into()),
        // HTTP/2 carries the host in the URI's authority instead.
        None => match req.uri().authority() {
            Some(a) => a.as_str().to_ascii_lowercase(),
            None => return forbidden("the request has no Host header".into()),
        },
    };
    if !allowed.contains(&host) {
        return forbidden(format!(
            "Host `{host}` refused: this server answers only to {}",
            allowed.join(", ")
        ));
    }
    if let Some(origin) = headers.get(header::ORIGIN) {
        let origin = origin.to_str().unwrap_or("").to_ascii_lowercase();
        let ok = origin
            .strip_prefix("http://")
            .is_some_and(|o| allowed.iter().any(|a| a == o));
        if !ok {
            return forbidden(format!(
                "Origin `{origin}` refused: only pages served by this server may use it"
            ));
        }
    }
    if headers
        .get("sec-fetch-site")
        .is_some_and(|v| v.as_bytes().eq_ignore_ascii_case(b"cross-site"))
    {
        return forbidden("cross-site request refused".into());
    }
    Ok(())
}
