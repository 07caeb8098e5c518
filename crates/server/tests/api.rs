//! The JSON API driven through the router with tower's `oneshot`: every endpoint, every
//! error path, the Host/Origin guard, path traversal (plain and percent-encoded) and body
//! limits.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use axum::body::{to_bytes, Body};
use axum::http::{header, Method, Request, StatusCode};
use axum::Router;
use clipflip_server::{guard, router, AppState, Limits, ProjectFolder};
use serde_json::{json, Value};
use tower::ServiceExt;

const HOST: &str = "127.0.0.1:4321";

fn fixture(rel: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../fixtures")
        .join(rel)
}

/// A fresh project folder holding the chair clipart (and a car), and its app.
struct Project {
    dir: PathBuf,
    app: Router,
}

fn project(name: &str) -> Project {
    project_with(name, Limits::default())
}

fn project_with(name: &str, limits: Limits) -> Project {
    let dir = std::env::temp_dir().join(format!("clipflip-server-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::copy(fixture("corpus/twemoji/1fa91.svg"), dir.join("chair.svg")).unwrap();
    std::fs::copy(fixture("corpus/twemoji/1f697.svg"), dir.join("car.svg")).unwrap();
    let folder = ProjectFolder::new(&dir).unwrap();
    let addr = HOST.parse().unwrap();
    let state = AppState::new(folder, "chair.svg", guard::allowed_hosts(addr), limits).unwrap();
    Project {
        dir,
        app: router(Arc::new(state)),
    }
}

struct Reply {
    status: StatusCode,
    headers: axum::http::HeaderMap,
    body: Vec<u8>,
}

impl Reply {
    fn json(&self) -> Value {
        serde_json::from_slice(&self.body).unwrap_or_else(|e| {
            panic!(
                "not JSON ({e}): {}",
                String::from_utf8_lossy(&self.body[..self.body.len().min(300)])
            )
        })
    }
    fn error(&self) -> String {
        self.json()["error"]
            .as_str()
            .expect("an error message")
            .to_string()
    }
    fn text(&self) -> String {
        String::from_utf8_lossy(&self.body).into_owned()
    }
}

async fn send(app: &Router, req: Request<Body>) -> Reply {
    let resp = app.clone().oneshot(req).await.unwrap();
    let status = resp.status();
    let headers = resp.headers().clone();
    let body = to_bytes(resp.into_body(), usize::MAX)
        .await
        .unwrap()
        .to_vec();
    Reply {
        status,
        headers,
        body,
    }
}

fn req(method: Method, uri: &str, body: impl Into<Body>) -> Request<Body> {
    Request::builder()
        .method(method)
        .uri(uri)
        .header(header::HOST, HOST)
        .body(body.into())
        .unwrap()
}

async fn get(app: &Router, uri: &str) -> Reply {
    send(app, req(Method::GET, uri, Body::empty())).await
}

async fn put(app: &Router, uri: &str, body: impl Into<Body>) -> Reply {
    send(app, req(Method::PUT, uri, body)).await
}

async fn post(app: &Router, uri: &str, body: impl Into<Body>) -> Reply {
    send(app, req(Method::POST, uri, body)).await
}

fn files(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect();
    v.sort();
    v
}

// ----- the app's files ------------------------------------------------------------------

#[tokio::test]
async fn serves_the_embedded_app_with_a_strict_content_policy() {
    let p = project("app");
    let r = get(&p.app, "/").await;
    assert_eq!(r.status, StatusCode::OK);
    assert!(r.headers[header::CONTENT_TYPE]
        .to_str()
        .unwrap()
        .starts_with("text/html"));
    assert!(r.text().contains("<title>ClipFlip</title>"));
    let csp = r.headers[header::CONTENT_SECURITY_POLICY].to_str().unwrap();
    assert!(csp.contains("script-src 'self'") && csp.contains("frame-ancestors 'none'"));
    assert_eq!(r.headers[header::X_CONTENT_TYPE_OPTIONS], "nosniff");
    let js = get(&p.app, "/src/core/editor.js").await;
    assert_eq!(js.status, StatusCode::OK);
    assert!(js.headers[header::CONTENT_TYPE]
        .to_str()
        .unwrap()
        .starts_with("text/javascript"));
    assert!(js.text().contains("export class Editor"));
    let css = get(&p.app, "/app.css").await;
    assert!(css.headers[header::CONTENT_TYPE]
        .to_str()
        .unwrap()
        .starts_with("text/css"));
    let missing = get(&p.app, "/nothing-here.js").await;
    assert_eq!(missing.status, StatusCode::NOT_FOUND);
    assert!(missing.error().contains("nothing-here.js"));
    let post_app = post(&p.app, "/index.html", "x").await;
    assert_eq!(post_app.status, StatusCode::METHOD_NOT_ALLOWED);
}

#[tokio::test]
async fn path_traversal_is_refused_plain_and_percent_encoded() {
    let p = project("traversal");
    for uri in [
        "/%2e%2e/%2e%2e/Cargo.toml",
        "/src/%2E%2E/%2E%2E/%2E%2E/Cargo.toml",
        "/src/..%2f..%2f..%2fCargo.toml",
        "/..%5c..%5cCargo.toml",
        "/src/%00.js",
    ] {
        let r = get(&p.app, uri).await;
        assert_eq!(r.status, StatusCode::BAD_REQUEST, "{uri}");
        assert!(r.error().contains("refused"), "{uri}: {}", r.error());
    }
    assert_eq!(get(&p.app, "/%zz").await.status, StatusCode::BAD_REQUEST);
    // File names in the API: decoded by the query parser, then refused.
    std::fs::write(p.dir.join("../clipflip-outside.svg"), b"<svg/>").unwrap();
    for q in [
        "..%2Fclipflip-outside.svg",
        "../clipflip-outside.svg",
        "%2Fetc%2Fpasswd.svg",
        "sub%2Fx.svg",
        "..%5Cx.svg",
        ".hidden.svg",
        "%2E%2E",
    ] {
        let r = post(&p.app, &format!("/api/open?file={q}"), Body::empty()).await;
        assert_eq!(r.status, StatusCode::BAD_REQUEST, "{q}: {}", r.text());
        let r = post(&p.app, &format!("/api/upload?name={q}"), "<svg/>").await;
        assert_eq!(r.status, StatusCode::BAD_REQUEST, "{q}: {}", r.text());
    }
    // A symlink in the folder that leads outside it.
    #[cfg(unix)]
    {
        std::os::unix::fs::symlink(
            p.dir.join("../clipflip-outside.svg"),
            p.dir.join("link.svg"),
        )
        .unwrap();
        let r = post(&p.app, "/api/open?file=link.svg", Body::empty()).await;
        assert_eq!(r.status, StatusCode::BAD_REQUEST, "{}", r.text());
        assert!(r.error().contains("outside the project folder"));
    }
    let _ = std::fs::remove_file(p.dir.join("../clipflip-outside.svg"));
    assert!(!p.dir.join("../x.svg").exists());
}

// ----- Host and Origin --------------------------------------------------------------------

#[tokio::test]
async fn requests_from_other_hosts_and_origins_are_refused() {
    let p = project("guard");
    let with = |headers: &[(&str, &str)]| {
        let mut b = Request::builder().uri("/api/project");
        for (k, v) in headers {
            b = b.header(*k, *v);
        }
        b.body(Body::empty()).unwrap()
    };
    for (headers, why) in [
        (vec![("host", "evil.example:4321")], "Host"),
        (vec![("host", "127.0.0.1:80")], "Host"),
        (vec![("host", "127.0.0.1")], "Host"),
        (vec![], "Host"),
        (
            vec![("host", HOST), ("origin", "http://evil.example")],
            "Origin",
        ),
        (vec![("host", HOST), ("origin", "null")], "Origin"),
        (
            vec![("host", HOST), ("origin", "https://127.0.0.1:4321")],
            "Origin",
        ),
        (
            vec![("host", HOST), ("sec-fetch-site", "cross-site")],
            "cross-site",
        ),
    ] {
        let r = send(&p.app, with(&headers)).await;
        assert_eq!(r.status, StatusCode::FORBIDDEN, "{headers:?}");
        assert!(r.error().contains(why), "{headers:?}: {}", r.error());
    }
    for headers in [
        vec![("host", HOST)],
        vec![("host", "localhost:4321")],
        vec![("host", "[::1]:4321")],
        vec![("host", HOST), ("origin", "http://127.0.0.1:4321")],
        vec![
            ("host", "LOCALHOST:4321"),
            ("origin", "http://localhost:4321"),
        ],
        vec![("host", HOST), ("sec-fetch-site", "same-origin")],
    ] {
        let r = send(&p.app, with(&headers)).await;
        assert_eq!(r.status, StatusCode::OK, "{headers:?}: {}", r.text());
    }
    // A refused write changes nothing.
    let r = send(
        &p.app,
        Request::builder()
            .method(Method::PUT)
            .uri("/api/annotations")
            .header("host", HOST)
            .header("origin", "http://evil.example")
            .body(Body::from(
                r#"{"version":1,"parts":{"path1":{"role":"shading"}}}"#,
            ))
            .unwrap(),
    )
    .await;
    assert_eq!(r.status, StatusCode::FORBIDDEN);
    assert!(!p.dir.join("chair.annotations.json").exists());
}

// ----- project, clipart, parts --------------------------------------------------------------

#[tokio::test]
async fn project_describes_the_folder_and_the_open_clipart() {
    let p = project("project");
    let r = get(&p.app, "/api/project").await;
    assert_eq!(r.status, StatusCode::OK);
    assert_eq!(r.headers[header::CACHE_CONTROL], "no-store");
    let v = r.json();
    assert_eq!(v["file"], "chair.svg");
    assert_eq!(v["files"], json!(["car.svg", "chair.svg"]));
    assert_eq!(v["annotations_file"], "chair.annotations.json");
    assert_eq!(v["drawing_file"], "chair.drawing.json");
    assert_eq!(v["annotations"], json!({"version": 1}));
    let c = &v["clipart"];
    assert_eq!(c["view_box"], json!([0.0, 0.0, 36.0, 36.0]));
    let parts = c["parts"].as_array().unwrap();
    // The chair: 8 path elements, several with more than one region.
    assert!(parts.len() > 8, "{} parts", parts.len());
    assert_eq!(parts[0]["id"], "path0/0");
    assert_eq!(parts[0]["fill"], "#a4523a");
    assert!(parts[0]["d"].as_str().unwrap().starts_with('M'));
    assert!(parts[0]["d"].as_str().unwrap().ends_with('Z'));
    assert_eq!(parts[0]["role"], "geometry");
    // The palette puts the most used colour first.
    assert_eq!(c["palette"][0], "#c1694f");
    assert_eq!(
        v["structure"]["instances"].as_array().unwrap().len(),
        parts.len()
    );
    let parts_only = get(&p.app, "/api/parts").await.json();
    assert_eq!(parts_only["parts"], c["parts"]);
}

#[tokio::test]
async fn clipart_svg_is_the_file_unchanged_and_sandboxed() {
    let p = project("clipart");
    let r = get(&p.app, "/api/clipart.svg").await;
    assert_eq!(r.status, StatusCode::OK);
    assert_eq!(r.headers[header::CONTENT_TYPE], "image/svg+xml");
    assert!(r.headers[header::CONTENT_SECURITY_POLICY]
        .to_str()
        .unwrap()
        .starts_with("sandbox"));
    assert_eq!(r.body, std::fs::read(p.dir.join("chair.svg")).unwrap());
}

#[tokio::test]
async fn open_switches_clipart_and_refuses_what_it_cannot_open() {
    let p = project("open");
    let r = post(&p.app, "/api/open?file=car.svg", Body::empty()).await;
    assert_eq!(r.status, StatusCode::OK, "{}", r.text());
    assert_eq!(r.json()["file"], "car.svg");
    assert_eq!(
        get(&p.app, "/api/clipart.svg").await.body,
        std::fs::read(p.dir.join("car.svg")).unwrap()
    );
    let r = post(&p.app, "/api/open?file=nope.svg", Body::empty()).await;
    assert_eq!(r.status, StatusCode::NOT_FOUND);
    assert!(r.error().contains("nope.svg"));
    std::fs::write(p.dir.join("notes.txt"), "hi").unwrap();
    let r = post(&p.app, "/api/open?file=notes.txt", Body::empty()).await;
    assert_eq!(r.status, StatusCode::BAD_REQUEST);
    std::fs::write(p.dir.join("broken.svg"), "<svg><path d=").unwrap();
    let r = post(&p.app, "/api/open?file=broken.svg", Body::empty()).await;
    assert_eq!(r.status, StatusCode::UNPROCESSABLE_ENTITY);
    assert!(r.error().starts_with("broken.svg: "), "{}", r.error());
    let r = post(&p.app, "/api/open", Body::empty()).await;
    assert_eq!(r.status, StatusCode::BAD_REQUEST);
    assert!(r.error().contains("`file`"));
    // The failed opens left the car open.
    assert_eq!(get(&p.app, "/api/project").await.json()["file"], "car.svg");
}

#[tokio::test]
async fn upload_writes_a_new_file_and_never_overwrites() {
    let p = project("upload");
    let chair = std::fs::read(p.dir.join("chair.svg")).unwrap();
    let bulb = std::fs::read(fixture("corpus/twemoji/1f4a1.svg")).unwrap();
    let r = post(&p.app, "/api/upload?name=bulb.svg", bulb.clone()).await;
    assert_eq!(r.status, StatusCode::CREATED, "{}", r.text());
    assert_eq!(r.json()["file"], "bulb.svg");
    assert_eq!(std::fs::read(p.dir.join("bulb.svg")).unwrap(), bulb);
    // The same name again, and the name of the input: new names, the inputs untouched.
    let r = post(&p.app, "/api/upload?name=bulb.svg", bulb.clone()).await;
    assert_eq!(r.json()["file"], "bulb-1.svg");
    let r = post(&p.app, "/api/upload?name=chair.svg", bulb.clone()).await;
    assert_eq!(r.json()["file"], "chair-1.svg");
    assert_eq!(std::fs::read(p.dir.join("chair.svg")).unwrap(), chair);
    // Not a clipart, not an SVG name: refused, nothing written.
    let before = files(&p.dir);
    let r = post(&p.app, "/api/upload?name=junk.svg", "this is not svg").await;
    assert_eq!(r.status, StatusCode::UNPROCESSABLE_ENTITY);
    assert!(r.error().starts_with("junk.svg: "));
    let r = post(&p.app, "/api/upload?name=empty.svg", Body::empty()).await;
    assert_eq!(r.status, StatusCode::UNPROCESSABLE_ENTITY);
    let r = post(&p.app, "/api/upload?name=bulb.png", bulb.clone()).await;
    assert_eq!(r.status, StatusCode::BAD_REQUEST);
    let r = post(&p.app, "/api/upload", bulb.clone()).await;
    assert_eq!(r.status, StatusCode::BAD_REQUEST);
    assert_eq!(
        files(&p.dir),
        before,
        "no file (not even a temp file) left behind"
    );
}

#[tokio::test]
async fn upload_with_exists_ask_reports_a_taken_name_and_writes_nothing() {
    let p = project("upload-ask");
    let bulb = std::fs::read(fixture("corpus/twemoji/1f4a1.svg")).unwrap();
    // A free name goes straight through, like without `exists`.
    let r = post(&p.app, "/api/upload?name=bulb.svg&exists=ask", bulb.clone()).await;
    assert_eq!(r.status, StatusCode::CREATED, "{}", r.text());
    assert_eq!(r.json()["file"], "bulb.svg");
    // The same name again: a 409 that names the file there and the name it would use.
    let before = files(&p.dir);
    let r = post(&p.app, "/api/upload?name=bulb.svg&exists=ask", bulb.clone()).await;
    assert_eq!(r.status, StatusCode::CONFLICT, "{}", r.text());
    let v = r.json();
    assert_eq!(v["existing"], "bulb.svg");
    assert_eq!(v["suggested"], "bulb-1.svg");
    assert!(
        r.error().contains("already in the project folder"),
        "{}",
        r.error()
    );
    assert_eq!(files(&p.dir), before, "nothing written on a 409");
    // The open clipart did not change either.
    assert_eq!(get(&p.app, "/api/project").await.json()["file"], "bulb.svg");
    // The user says yes: `rename` writes the suggested name.
    let r = post(
        &p.app,
        "/api/upload?name=bulb.svg&exists=rename",
        bulb.clone(),
    )
    .await;
    assert_eq!(r.status, StatusCode::CREATED, "{}", r.text());
    assert_eq!(r.json()["file"], "bulb-1.svg");
    // The next suggestion skips both.
    let r = post(&p.app, "/api/upload?name=bulb.svg&exists=ask", bulb.clone()).await;
    assert_eq!(r.json()["suggested"], "bulb-2.svg");
    // A file that is not a clipart is refused before the name is looked at.
    let r = post(&p.app, "/api/upload?name=bulb.svg&exists=ask", "not svg").await;
    assert_eq!(r.status, StatusCode::UNPROCESSABLE_ENTITY, "{}", r.text());
    let r = post(&p.app, "/api/upload?name=x.svg&exists=overwrite", bulb).await;
    assert_eq!(r.status, StatusCode::BAD_REQUEST);
    assert!(r.error().contains("`exists` must be"), "{}", r.error());
}

// ----- annotations --------------------------------------------------------------------------

#[tokio::test]
async fn annotations_round_trip_and_are_saved_beside_the_svg() {
    let p = project("annotations");
    let a = json!({
        "version": 1,
        "parts": {"path6/1": {"role": "shading"}, "path0/0": {"copies": 2}, "path1": {"thickness": 3.5}},
        "same_depth": [["path0/1", "path1"]],
        "in_front": [["path3/0", "path1"]]
    });
    let r = put(&p.app, "/api/annotations", a.to_string()).await;
    assert_eq!(r.status, StatusCode::OK, "{}", r.text());
    let v = r.json();
    assert_eq!(v["annotations"], a);
    let ids: Vec<&str> = v["structure"]["instances"]
        .as_array()
        .unwrap()
        .iter()
        .map(|i| i["id"].as_str().unwrap())
        .collect();
    assert!(ids.contains(&"path0/0@0") && ids.contains(&"path0/0@1"));
    assert!(!ids.contains(&"path6/1"), "a shading part has no instance");
    let saved: Value = serde_json::from_str(
        &std::fs::read_to_string(p.dir.join("chair.annotations.json")).unwrap(),
    )
    .unwrap();
    assert_eq!(saved, a);
    assert_eq!(
        get(&p.app, "/api/annotations").await.json()["annotations"],
        a
    );
    let parts = get(&p.app, "/api/parts").await.json();
    let role = |id: &str| {
        parts["parts"]
            .as_array()
            .unwrap()
            .iter()
            .find(|q| q["id"] == id)
            .unwrap()["role"]
            .clone()
    };
    assert_eq!(role("path6/1"), "shading");
    assert_eq!(role("path1"), "geometry");
    // The file is read back when the clipart is opened again.
    post(&p.app, "/api/open?file=car.svg", Body::empty()).await;
    let r = post(&p.app, "/api/open?file=chair.svg", Body::empty()).await;
    assert_eq!(r.json()["annotations"], a);
}

#[tokio::test]
async fn annotation_errors_name_the_key_and_the_parts_and_save_nothing() {
    let p = project("annotation-errors");
    let good = json!({"version": 1, "parts": {"path1": {"role": "shading"}}});
    assert_eq!(
        put(&p.app, "/api/annotations", good.to_string())
            .await
            .status,
        StatusCode::OK
    );
    let saved = std::fs::read(p.dir.join("chair.annotations.json")).unwrap();
    let cases = [
        (
            json!({"version": 1, "in_front": [["path1", "path5"], ["path5", "path1"]]}).to_string(),
            "in_front",
            vec!["path1", "path5"],
        ),
        (
            json!({"version": 1, "parts": {"path0/0": {"copies": 0}}}).to_string(),
            "parts.path0/0.copies",
            vec!["path0/0"],
        ),
        (
            json!({"version": 1, "parts": {"path0/0": {"colour": 1}}}).to_string(),
            "parts.path0/0",
            vec!["path0/0"],
        ),
        (
            json!({"version": 1, "same_depth": [["no_such_part", "path1"]]}).to_string(),
            "same_depth[0]",
            vec![],
        ),
        (
            json!({"version": 1, "parts": {"path2/0": {"depth": 1}, "path2/1": {"depth": 5}},
                   "same_depth": [["path2/0", "path2/1"]]})
            .to_string(),
            "same_depth[0]",
            vec!["path2/0", "path2/1"],
        ),
        (json!({"version": 3}).to_string(), "version", vec![]),
        ("{not json".to_string(), "", vec![]),
    ];
    for (body, key, parts) in cases {
        let r = put(&p.app, "/api/annotations", body.clone()).await;
        assert_eq!(
            r.status,
            StatusCode::UNPROCESSABLE_ENTITY,
            "{body}: {}",
            r.text()
        );
        let v = r.json();
        if !key.is_empty() {
            assert!(
                v["key"].as_str().unwrap().starts_with(key),
                "{body}: key {}",
                v["key"]
            );
        }
        let got: Vec<&str> = v["parts"]
            .as_array()
            .map(|a| a.iter().map(|x| x.as_str().unwrap()).collect())
            .unwrap_or_default();
        for want in &parts {
            assert!(got.contains(want), "{body}: parts {got:?} lack {want}");
        }
        assert!(!v["error"].as_str().unwrap().is_empty());
    }
    let r = put(&p.app, "/api/annotations", vec![0xff, 0xfe, 0x00]).await;
    assert_eq!(r.status, StatusCode::BAD_REQUEST);
    assert_eq!(
        std::fs::read(p.dir.join("chair.annotations.json")).unwrap(),
        saved
    );
    assert_eq!(
        get(&p.app, "/api/annotations").await.json()["annotations"],
        good
    );
}

#[tokio::test]
async fn an_unusable_annotation_file_is_kept_aside_before_it_is_replaced() {
    let dir = std::env::temp_dir().join(format!("clipflip-server-{}-unusable", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::copy(fixture("corpus/twemoji/1fa91.svg"), dir.join("chair.svg")).unwrap();
    std::fs::write(
        dir.join("chair.annotations.json"),
        "{\"version\": 1, \"parts\": {\"ghost\": {}}}",
    )
    .unwrap();
    let state = AppState::new(
        ProjectFolder::new(&dir).unwrap(),
        "chair.svg",
        guard::allowed_hosts(HOST.parse().unwrap()),
        Limits::default(),
    )
    .unwrap();
    let app = router(Arc::new(state));
    let v = get(&app, "/api/project").await.json();
    assert!(v["annotations_problem"].as_str().unwrap().contains("ghost"));
    assert_eq!(v["annotations"], json!({"version": 1}));
    let r = put(&app, "/api/annotations", r#"{"version":1}"#).await;
    assert_eq!(r.status, StatusCode::OK);
    assert!(
        std::fs::read_to_string(dir.join("chair.annotations.unusable.json"))
            .unwrap()
            .contains("ghost")
    );
}

// ----- drawing -------------------------------------------------------------------------------

#[tokio::test]
async fn the_drawing_is_saved_atomically_and_read_back() {
    let p = project("drawing");
    let r = get(&p.app, "/api/drawing").await;
    assert_eq!(r.status, StatusCode::OK);
    assert_eq!(r.json()["drawing"], Value::Null);
    let doc = json!({"version": 1, "width": 512, "height": 512, "layers": [{"id": "layer:1", "type": "layer", "index": 1}],
                     "shapes": [{"id": "shape:a", "type": "shape", "kind": "rect", "x": 1, "y": 2, "w": 3, "h": 4}],
                     "settings": {"view": "top"}});
    let r = put(&p.app, "/api/drawing", doc.to_string()).await;
    assert_eq!(r.status, StatusCode::OK, "{}", r.text());
    assert_eq!(r.json()["file"], "chair.drawing.json");
    assert_eq!(get(&p.app, "/api/drawing").await.json()["drawing"], doc);
    assert!(
        !files(&p.dir).iter().any(|f| f.starts_with('.')),
        "no temp file left: {:?}",
        files(&p.dir)
    );
    for (body, why) in [
        ("not json", "not JSON"),
        ("[1, 2]", "JSON object"),
        (r#"{"version": 2, "layers": [], "shapes": []}"#, "version"),
        (r#"{"version": 1, "shapes": []}"#, "layers"),
        (r#"{"version": 1, "layers": [], "shapes": {}}"#, "shapes"),
    ] {
        let r = put(&p.app, "/api/drawing", body).await;
        assert_eq!(r.status, StatusCode::BAD_REQUEST, "{body}");
        assert!(r.error().contains(why), "{body}: {}", r.error());
    }
    assert_eq!(
        get(&p.app, "/api/drawing").await.json()["drawing"],
        doc,
        "refused saves changed nothing"
    );
    // Each clipart has its own drawing.
    post(&p.app, "/api/open?file=car.svg", Body::empty()).await;
    assert_eq!(
        get(&p.app, "/api/drawing").await.json()["drawing"],
        Value::Null
    );
    // A drawing file that is not JSON is reported, not served as a drawing.
    std::fs::write(p.dir.join("car.drawing.json"), "{broken").unwrap();
    let r = get(&p.app, "/api/drawing").await;
    assert_eq!(r.status, StatusCode::UNPROCESSABLE_ENTITY);
    assert!(r.error().contains("car.drawing.json"));
}

// ----- limits and bad requests ---------------------------------------------------------------

#[tokio::test]
async fn oversized_bodies_are_refused_with_413() {
    let limits = Limits {
        svg: 10_000,
        annotations: 1_000,
        drawing: 2_000,
        other: 100,
    };
    let p = project_with("limits", limits);
    let big = |n: usize| format!("{{\"version\":1,\"pad\":\"{}\"}}", "x".repeat(n));
    for (path, method, n) in [
        ("/api/annotations", Method::PUT, 1_500),
        ("/api/drawing", Method::PUT, 2_500),
        ("/api/upload?name=big.svg", Method::POST, 20_000),
    ] {
        let r = send(&p.app, req(method.clone(), path, big(n))).await;
        assert_eq!(r.status, StatusCode::PAYLOAD_TOO_LARGE, "{path}");
        assert!(r.error().contains("too large"));
    }
    // Under the limit it goes through.
    let r = put(
        &p.app,
        "/api/drawing",
        r#"{"version":1,"layers":[],"shapes":[]}"#,
    )
    .await;
    assert_eq!(r.status, StatusCode::OK);
    assert!(!p.dir.join("big.svg").exists());
}

#[tokio::test]
async fn unknown_endpoints_wrong_methods_and_missing_parameters_get_json_errors() {
    let p = project("bad-requests");
    let r = get(&p.app, "/api/nothing").await;
    assert_eq!(r.status, StatusCode::NOT_FOUND);
    assert!(r.error().contains("/api/nothing"));
    let r = send(
        &p.app,
        req(Method::DELETE, "/api/annotations", Body::empty()),
    )
    .await;
    assert_eq!(r.status, StatusCode::METHOD_NOT_ALLOWED);
    assert!(r.error().contains("DELETE"));
    let r = get(&p.app, "/api/open?file=chair.svg").await;
    assert_eq!(r.status, StatusCode::METHOD_NOT_ALLOWED);
    let r = post(&p.app, "/api/open?file=%ZZ", Body::empty()).await;
    assert_eq!(r.status, StatusCode::BAD_REQUEST);
    // After all that the server still answers.
    assert_eq!(get(&p.app, "/api/project").await.status, StatusCode::OK);
}

#[test]
fn the_folder_never_writes_over_an_svg_nor_outside() {
    let dir = std::env::temp_dir().join(format!("clipflip-server-{}-folder", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let f = ProjectFolder::new(&dir).unwrap();
    assert!(f.write("x.svg", b"<svg/>").is_err());
    assert!(f.write("X.SVG", b"<svg/>").is_err());
    assert!(f.write("../x.json", b"{}").is_err());
    f.write("a.json", b"1").unwrap();
    f.write("a.json", b"2").unwrap();
    assert_eq!(std::fs::read(dir.join("a.json")).unwrap(), b"2");
    assert_eq!(f.create_new("a.json", b"3").unwrap(), "a-1.json");
    assert_eq!(std::fs::read(dir.join("a.json")).unwrap(), b"2");
    assert_eq!(files(&dir), vec!["a-1.json", "a.json"]);
}

// ----- build and render ------------------------------------------------------------------

#[tokio::test]
async fn build_solves_and_re_solves_after_an_annotation_change() {
    let p = project("build");
    let r = post(&p.app, "/api/build", Body::empty()).await;
    assert_eq!(r.status, StatusCode::OK, "{}", r.text());
    let v = r.json();
    assert_eq!(v["guide"], "learned");
    let inst = v["instances"].as_array().unwrap();
    assert_eq!(inst.len(), 19, "one instance per part of the chair");
    assert!(inst.iter().all(|i| i["d"].as_f64().unwrap() > 0.0));
    // A depth lock is honoured by the next build.
    let a = json!({"version": 1, "parts": {"path1": {"depth": -3.5}, "path0/0": {"copies": 2}}});
    assert_eq!(
        put(&p.app, "/api/annotations", a.to_string()).await.status,
        StatusCode::OK
    );
    let v = post(&p.app, "/api/build", Body::empty()).await.json();
    let find = |id: &str| {
        v["instances"]
            .as_array()
            .unwrap()
            .iter()
            .find(|i| i["id"] == id)
            .cloned()
            .unwrap_or_else(|| panic!("no instance {id}"))
    };
    assert_eq!(find("path1")["z"], -3.5);
    find("path0/0@1");
    assert!(v["ms"]["total"].as_f64().unwrap() >= 0.0);
}

#[tokio::test]
async fn build_returns_the_suggestions_the_view_and_the_structure_as_built() {
    let p = project("suggestions");
    let r = post(&p.app, "/api/build", Body::empty()).await;
    assert_eq!(r.status, StatusCode::OK, "{}", r.text());
    let v = r.json();
    // The suggestions: whatever the bundled model says (it is retrained), well formed.
    let suggestions = v["suggestions"]
        .as_array()
        .expect("suggestions is an array");
    for s in suggestions {
        let key = s["key"].as_str().expect("a key");
        assert!(["role", "copies", "view"].contains(&key), "{s}");
        assert_eq!(
            s["part"].is_null(),
            key == "view",
            "only the view names no part: {s}"
        );
        let c = s["confidence"].as_f64().expect("a confidence");
        assert!((0.0..=1.0).contains(&c), "{s}");
        assert_eq!(s["source"], "learned");
        assert!(s["applied"].is_boolean(), "{s}");
        match key {
            "role" => assert!(s["value"].is_string(), "{s}"),
            "copies" => assert!(s["value"].as_u64().is_some_and(|n| n >= 2), "{s}"),
            _ => assert!(s["value"].is_string(), "{s}"),
        }
    }
    // The view the build used, the model's, and that the annotations gave none.
    let view = &v["view"];
    assert_eq!(view["given"], false, "{view}");
    assert!(
        view["used"].is_string() && view["predicted"].is_string(),
        "{view}"
    );
    assert!((0.0..=1.0).contains(&view["confidence"].as_f64().unwrap()));
    // The structure as built, with the applied suggestions in it.
    let st = &v["structure"];
    assert_eq!(st["view"], view["used"]);
    let parts = st["parts"].as_array().expect("structure.parts");
    assert!(parts.len() > 8, "the chair's parts");
    let part = |id: &str| {
        parts
            .iter()
            .find(|q| q["id"] == id)
            .unwrap_or_else(|| panic!("no part {id} in the structure"))
    };
    for q in parts {
        assert!(q["id"].is_string() && q["role"].is_string() && q["copies"].as_u64().is_some());
    }
    for s in suggestions.iter().filter(|s| s["applied"] == true) {
        match s["key"].as_str().unwrap() {
            "view" => assert_eq!(st["view"], s["value"]),
            key => assert_eq!(part(s["part"].as_str().unwrap())[key], s["value"], "{s}"),
        }
    }
    let mut built: Vec<&str> = st["instances"]
        .as_array()
        .unwrap()
        .iter()
        .map(|i| i.as_str().unwrap())
        .collect();
    let mut solved: Vec<&str> = v["instances"]
        .as_array()
        .unwrap()
        .iter()
        .map(|i| i["id"].as_str().unwrap())
        .collect();
    built.sort_unstable();
    solved.sort_unstable();
    assert_eq!(built, solved, "the structure's instances are the layout's");

    // Explicit annotations win: every suggested key set to the opposite (what Reject in
    // the app writes), and a view; no suggestion about them comes back.
    let mut a = json!({"version": 1, "view": "top", "parts": {}});
    for s in suggestions {
        match s["key"].as_str().unwrap() {
            "role" => a["parts"][s["part"].as_str().unwrap()]["role"] = json!("geometry"),
            "copies" => a["parts"][s["part"].as_str().unwrap()]["copies"] = json!(1),
            _ => {}
        }
    }
    let r = put(&p.app, "/api/annotations", a.to_string()).await;
    assert_eq!(r.status, StatusCode::OK, "{}", r.text());
    let v = post(&p.app, "/api/build", Body::empty()).await.json();
    assert_eq!(v["view"]["given"], true);
    assert_eq!(v["view"]["used"], "top");
    assert_eq!(v["structure"]["view"], "top");
    let again = v["suggestions"].as_array().unwrap();
    assert!(again.iter().all(|s| s["key"] != "view"), "{again:?}");
    for s in suggestions.iter().filter(|s| s["key"] != "view") {
        assert!(
            !again
                .iter()
                .any(|t| t["part"] == s["part"] && t["key"] == s["key"]),
            "{s} was answered explicitly: {again:?}"
        );
        let id = s["part"].as_str().unwrap();
        let q = v["structure"]["parts"]
            .as_array()
            .unwrap()
            .iter()
            .find(|q| q["id"] == id)
            .unwrap();
        match s["key"].as_str().unwrap() {
            "role" => assert_eq!(q["role"], "geometry"),
            _ => assert_eq!(q["copies"], 1),
        }
    }
    // An explicit default (`copies: 1`, role `geometry`, view `front`) is accepted too.
    let a = json!({"version": 1, "view": "front", "parts": {"path1": {"role": "geometry", "copies": 1}}});
    let r = put(&p.app, "/api/annotations", a.to_string()).await;
    assert_eq!(r.status, StatusCode::OK, "{}", r.text());
    assert_eq!(r.json()["annotations"], a, "kept as written");
    let v = post(&p.app, "/api/build", Body::empty()).await.json();
    assert_eq!(v["structure"]["view"], "front");
    assert_eq!(v["view"]["given"], true);
}

#[tokio::test]
async fn render_gives_svg_and_png_for_named_views_orbits_and_steps() {
    let p = project("render");
    let front = get(&p.app, "/api/render?view=front").await;
    assert_eq!(front.status, StatusCode::OK, "{}", front.text());
    assert_eq!(front.headers[header::CONTENT_TYPE], "image/svg+xml");
    // The input view is framed like the clipart.
    assert!(
        front.text().contains("viewBox=\"0 0 36 36\""),
        "{}",
        &front.text()[..200]
    );
    let top = get(&p.app, "/api/render?view=top&format=svg").await;
    assert_eq!(top.status, StatusCode::OK);
    assert_ne!(top.body, front.body, "another view, another picture");
    let png = get(&p.app, "/api/render?view=upper45&format=png&size=64").await;
    assert_eq!(png.status, StatusCode::OK);
    assert_eq!(png.headers[header::CONTENT_TYPE], "image/png");
    assert_eq!(&png.body[..8], b"\x89PNG\r\n\x1a\n");
    // 64 px on the longer side: the IHDR width and height.
    let w = u32::from_be_bytes(png.body[16..20].try_into().unwrap());
    let h = u32::from_be_bytes(png.body[20..24].try_into().unwrap());
    assert_eq!(w.max(h), 64);
    let orbit = get(&p.app, "/api/render?az=30&el=20").await;
    assert_eq!(orbit.status, StatusCode::OK);
    assert!(orbit.text().contains("<svg"));
    let steps = get(&p.app, "/api/steps?view=right").await.json();
    let n = steps["steps"].as_array().unwrap().len();
    assert_eq!(n, 19);
    let step = get(&p.app, "/api/render?view=right&step=0").await;
    assert_eq!(step.status, StatusCode::OK);
    assert!(
        step.text().to_ascii_lowercase().contains("#e61e1e"),
        "the step is red"
    );
    let r = get(&p.app, &format!("/api/render?view=right&step={n}")).await;
    assert_eq!(r.status, StatusCode::NOT_FOUND);
    assert!(r.error().contains("19 steps"));
    for (q, why) in [
        ("view=sideways", "view"),
        ("az=30", "both"),
        ("view=top&az=3&el=4", "either"),
        ("az=x&el=1", "az"),
        ("az=0&el=95", "el"),
        ("view=top&format=gif", "format"),
        ("view=top&size=5", "size"),
        ("view=top&size=99999", "size"),
        ("view=top&step=-1", "step"),
        ("view=top&step=0&format=png", "SVG only"),
    ] {
        let r = get(&p.app, &format!("/api/render?{q}")).await;
        assert_eq!(r.status, StatusCode::BAD_REQUEST, "{q}: {}", r.text());
        assert!(r.error().contains(why), "{q}: {}", r.error());
    }
}

#[tokio::test]
async fn a_guide_file_beside_the_svg_is_used_and_a_bad_one_is_named() {
    let p = project("guide");
    std::fs::write(
        p.dir.join("chair.guide.obj"),
        "this is not an obj file\nv 1 2\n",
    )
    .unwrap();
    let r = post(&p.app, "/api/build", Body::empty()).await;
    assert_eq!(r.status, StatusCode::UNPROCESSABLE_ENTITY, "{}", r.text());
    assert!(r.error().starts_with("chair.guide.obj: "), "{}", r.error());
    // The server is fine after that; without the file the learned guide is back.
    std::fs::remove_file(p.dir.join("chair.guide.obj")).unwrap();
    post(&p.app, "/api/open?file=chair.svg", Body::empty()).await;
    let r = post(&p.app, "/api/build", Body::empty()).await;
    assert_eq!(r.status, StatusCode::OK);
    assert_eq!(r.json()["guide"], "learned");
}

// ----- hostile and huge input ----------------------------------------------------------------

#[tokio::test]
async fn long_names_are_refused_up_front_never_with_a_500_later() {
    let p = project("long-names");
    let bulb = std::fs::read(fixture("corpus/twemoji/1f4a1.svg")).unwrap();
    for len in [207usize, 230, 242, 243, 250, 255, 300] {
        let name = format!("{}.svg", "b".repeat(len - 4));
        let r = post(&p.app, &format!("/api/upload?name={name}"), bulb.clone()).await;
        assert_eq!(r.status, StatusCode::BAD_REQUEST, "{len}: {}", r.text());
        assert!(r.error().contains("bytes long"), "{}", r.error());
    }
    // The longest name accepted can be opened, annotated and drawn on.
    let name = format!("{}.svg", "b".repeat(202));
    let r = post(&p.app, &format!("/api/upload?name={name}"), bulb.clone()).await;
    assert_eq!(r.status, StatusCode::CREATED, "{}", r.text());
    let r = post(&p.app, &format!("/api/open?file={name}"), Body::empty()).await;
    assert_eq!(r.status, StatusCode::OK, "{}", r.text());
    let r = put(
        &p.app,
        "/api/annotations",
        json!({"version": 1}).to_string(),
    )
    .await;
    assert_eq!(r.status, StatusCode::OK, "{}", r.text());
    let doc = json!({"version": 1, "width": 512, "height": 512, "layers": [], "shapes": []});
    let r = put(&p.app, "/api/drawing", doc.to_string()).await;
    assert!(r.status.is_success(), "{}", r.text());
}

#[tokio::test]
async fn an_uploaded_svg_never_makes_the_server_read_a_file() {
    let p = project("image-href");
    for href in ["/dev/zero", "/etc/passwd", "chair.svg"] {
        let svg = format!(
            r##"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 36 36"><rect width="30" height="20" fill="#36c"/><image width="9" height="9" href="{href}"/></svg>"##
        );
        let t = std::time::Instant::now();
        let r = post(&p.app, "/api/upload?name=img.svg", svg).await;
        assert_eq!(r.status, StatusCode::CREATED, "{href}: {}", r.text());
        assert!(t.elapsed() < std::time::Duration::from_secs(10));
    }
}

#[tokio::test]
async fn the_order_pairs_sent_grow_with_the_parts_not_their_square() {
    let p = project("stack");
    let stack = |n: usize| {
        let rects: String = (0..n)
            .map(|k| format!(r##"<rect x="{k}" y="{k}" width="200" height="200" fill="#c33"/>"##))
            .collect();
        format!(r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 400 400">{rects}</svg>"#)
    };
    let r = post(&p.app, "/api/upload?name=stack.svg", stack(150)).await;
    assert_eq!(r.status, StatusCode::CREATED, "{}", r.text());
    let r = post(&p.app, "/api/open?file=stack.svg", Body::empty()).await;
    assert_eq!(r.status, StatusCode::OK, "{}", r.text());
    let v = get(&p.app, "/api/project").await.json();
    let order = v["structure"]["order"]
        .as_array()
        .or_else(|| v["order"].as_array())
        .expect("the project lists its order pairs");
    assert_eq!(order.len(), 149);
    // Past the limit: refused at once, with the limit named.
    let t = std::time::Instant::now();
    let r = post(&p.app, "/api/upload?name=big.svg", stack(1000)).await;
    assert_eq!(r.status, StatusCode::UNPROCESSABLE_ENTITY, "{}", r.text());
    assert!(r.error().contains("limit is 20000"), "{}", r.error());
    assert!(t.elapsed() < std::time::Duration::from_secs(5));
}

#[test]
fn temp_files_of_dead_servers_are_removed_and_nothing_else() {
    let dir = std::env::temp_dir().join(format!("clipflip-server-{}-stale", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::copy(fixture("corpus/twemoji/1fa91.svg"), dir.join("chair.svg")).unwrap();
    let stale = ".chair.drawing.json.tmp4000000000-7";
    std::fs::write(dir.join(stale), b"half").unwrap();
    std::fs::write(dir.join(".hidden.tmp"), b"mine").unwrap();
    std::fs::write(dir.join("notes.tmp1"), b"mine").unwrap();
    let folder = ProjectFolder::new(&dir).unwrap();
    let addr = HOST.parse().unwrap();
    AppState::new(
        folder,
        "chair.svg",
        guard::allowed_hosts(addr),
        Limits::default(),
    )
    .unwrap();
    assert_eq!(files(&dir), [".hidden.tmp", "chair.svg", "notes.tmp1"]);
}

#[test]
fn a_connection_that_never_finishes_its_request_head_is_dropped() {
    use std::io::{Read, Write};
    let dir = std::env::temp_dir().join(format!("clipflip-server-{}-slow", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::copy(fixture("corpus/twemoji/1fa91.svg"), dir.join("chair.svg")).unwrap();
    let server = clipflip_server::Server::bind(&clipflip_server::ServeOptions {
        target: clipflip_server::Target::File(dir.join("chair.svg")),
        addr: "127.0.0.1:0".parse().unwrap(),
        limits: Limits::default(),
    })
    .unwrap();
    let addr = server.addr();
    // The server runs until the test process ends.
    std::thread::spawn(move || server.run());
    let mut whole = std::net::TcpStream::connect(addr).unwrap();
    let mut half = std::net::TcpStream::connect(addr).unwrap();
    half.write_all(b"GET /api/project HTTP/1.1\r\nHost: ")
        .unwrap();
    // A whole request on another connection is answered meanwhile.
    write!(
        whole,
        "GET /api/project HTTP/1.1\r\nHost: {addr}\r\nConnection: close\r\n\r\n"
    )
    .unwrap();
    let mut answer = String::new();
    whole.read_to_string(&mut answer).unwrap();
    assert!(answer.starts_with("HTTP/1.1 200"), "{answer:.80}");
    let t = std::time::Instant::now();
    half.set_read_timeout(Some(std::time::Duration::from_secs(30)))
        .unwrap();
    let mut buf = [0u8; 256];
    let n = half.read(&mut buf).unwrap_or(0);
    let waited = t.elapsed();
    assert!(
        waited <= clipflip_server::HEADER_TIMEOUT + std::time::Duration::from_secs(3),
        "held {waited:?}"
    );
    // Closed, or answered with an error: never left hanging.
    assert!(n == 0 || String::from_utf8_lossy(&buf[..n]).starts_with("HTTP/1.1 4"));
}

#[test]
fn a_folder_whose_first_svg_has_too_long_a_name_opens_the_next() {
    let dir =
        std::env::temp_dir().join(format!("clipflip-server-{}-longfirst", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let long = format!("{}.svg", "a".repeat(242));
    std::fs::copy(fixture("corpus/twemoji/1fa91.svg"), dir.join(&long)).unwrap();
    std::fs::copy(fixture("corpus/twemoji/1fa91.svg"), dir.join("chair.svg")).unwrap();
    let (_, file) =
        clipflip_server::resolve_target(&clipflip_server::Target::Folder(dir.clone())).unwrap();
    assert_eq!(file, "chair.svg");
}

/// The app learns which strokes became parts and which became outline style.
#[tokio::test]
async fn parts_say_what_the_strokes_became() {
    let p = project("strokes");
    std::fs::copy(fixture("corpus/openmoji/1F6CB.svg"), p.dir.join("lamp.svg")).unwrap();
    let r = post(&p.app, "/api/open?file=lamp.svg", Body::empty()).await;
    assert_eq!(r.status, StatusCode::OK, "{}", r.text());
    let v = get(&p.app, "/api/parts").await.json();
    let part = |id: &str| {
        v["parts"]
            .as_array()
            .unwrap()
            .iter()
            .find(|q| q["id"] == id)
            .unwrap_or_else(|| panic!("no {id}"))
            .clone()
    };
    assert_eq!(part("path16")["source"], "stroke");
    assert_eq!(part("path8")["source"], "fill");
    assert_eq!(part("path8")["outline"]["color"], "#000000");
    let strokes = v["strokes"].as_array().unwrap();
    let pole = strokes.iter().find(|s| s["element"] == "path16").unwrap();
    assert_eq!(pole["role"], "part");
    let shade = strokes.iter().find(|s| s["element"] == "path12").unwrap();
    assert_eq!(shade["role"], "outline");
    assert_eq!(shade["parts"], serde_json::json!(["path8"]));
}
