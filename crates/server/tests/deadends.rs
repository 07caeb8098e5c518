//! Issue 14 through the HTTP API: annotations that used to dead-end. Default paint-order
//! pairs give way to the user's groups; a lock belongs to its instance; a change that does
//! not build keeps the last good build on screen and on disk, with the constraints at
//! fault named part by part, and one PUT of `last_good` reverts it.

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
        .join("../../fixtures/annotations")
        .join(rel)
}

/// A fresh folder with the sofa and the monitor; the app opened on `file`.
fn folder(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("clipflip-deadends-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    for f in ["sofa.svg", "monitor.svg"] {
        std::fs::copy(fixture(f), dir.join(f)).unwrap();
    }
    dir
}

fn app(dir: &Path, file: &str) -> Router {
    let folder = ProjectFolder::new(dir).unwrap();
    let state = AppState::new(
        folder,
        file,
        guard::allowed_hosts(HOST.parse().unwrap()),
        Limits::default(),
    )
    .unwrap();
    router(Arc::new(state))
}

async fn call(app: &Router, method: Method, uri: &str, body: &str) -> (StatusCode, Value, Vec<u8>) {
    let req = Request::builder()
        .method(method)
        .uri(uri)
        .header(header::HOST, HOST)
        .body(Body::from(body.to_string()))
        .unwrap();
    let resp = app.clone().oneshot(req).await.unwrap();
    let status = resp.status();
    let bytes = to_bytes(resp.into_body(), usize::MAX)
        .await
        .unwrap()
        .to_vec();
    let v = serde_json::from_slice(&bytes).unwrap_or(Value::Null);
    (status, v, bytes)
}

async fn put_annotations(app: &Router, a: &Value) -> (StatusCode, Value) {
    let (s, v, _) = call(app, Method::PUT, "/api/annotations", &a.to_string()).await;
    (s, v)
}

async fn build(app: &Router) -> (StatusCode, Value) {
    let (s, v, _) = call(app, Method::POST, "/api/build", "").await;
    (s, v)
}

fn instance<'a>(build: &'a Value, id: &str) -> &'a Value {
    build["instances"]
        .as_array()
        .unwrap()
        .iter()
        .find(|i| i["id"] == id)
        .unwrap_or_else(|| panic!("no instance {id} in {build}"))
}

fn front(build: &Value, id: &str) -> f64 {
    let i = instance(build, id);
    i["z"].as_f64().unwrap() + 0.5 * i["d"].as_f64().unwrap()
}

#[tokio::test]
async fn sofa_arms_and_base_of_one_depth_and_thickness_build_with_a_warning() {
    let dir = folder("sofa");
    let app = app(&dir, "sofa.svg");
    let group = json!(["arm_l", "arm_r", "base"]);
    let a = json!({"version": 2, "same_depth": [group], "same_thickness": [group]});
    let (s, v) = put_annotations(&app, &a).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    // The structure says which default pairs were relaxed, part by part.
    let pairs = v["structure"]["paint_order"].as_array().unwrap();
    let state = |f: &str, b: &str| {
        pairs
            .iter()
            .find(|p| p["front"] == f && p["back"] == b)
            .map(|p| p["state"].as_str().unwrap().to_string())
    };
    assert_eq!(state("arm_l", "base").as_deref(), Some("tie"));
    assert_eq!(state("arm_r", "base").as_deref(), Some("tie"));
    assert_eq!(state("base", "back").as_deref(), Some("default"));
    let (s, b) = build(&app).await;
    assert_eq!(s, StatusCode::OK, "{b}");
    let warnings = b["warnings"].to_string();
    assert!(
        warnings.contains("arm_l") && warnings.contains("base"),
        "{warnings}"
    );
    // One front surface: the arms' and the base's front faces meet.
    assert!((front(&b, "arm_l") - front(&b, "base")).abs() < 1e-6, "{b}");
    assert!((front(&b, "arm_r") - front(&b, "base")).abs() < 1e-6, "{b}");
    // The input view still paints like the clipart: the arms over the base.
    let (s, _, svg) = call(&app, Method::GET, "/api/render?view=front", "").await;
    assert_eq!(s, StatusCode::OK);
    let svg = String::from_utf8(svg).unwrap();
    let at = |id: &str| {
        svg.find(&format!("id=\"{id}\""))
            .unwrap_or_else(|| panic!("{id} not drawn"))
    };
    assert!(
        at("arm_l") > at("base"),
        "the arm must be drawn after the base"
    );
}

#[tokio::test]
async fn monitor_screen_flush_in_its_bezel_builds() {
    let dir = folder("monitor");
    let app = app(&dir, "monitor.svg");
    let g = json!(["screen", "bezel"]);
    let (s, v) = put_annotations(
        &app,
        &json!({"version": 2, "same_depth": [g], "same_thickness": [g]}),
    )
    .await;
    assert_eq!(s, StatusCode::OK, "{v}");
    let (s, b) = build(&app).await;
    assert_eq!(s, StatusCode::OK, "{b}");
    assert!((front(&b, "screen") - front(&b, "bezel")).abs() < 1e-6);
    assert!(b["warnings"].to_string().contains("screen"));
}

#[tokio::test]
async fn a_depth_lock_on_a_part_with_copies_names_the_instance_to_lock() {
    let dir = folder("copies");
    let app = app(&dir, "sofa.svg");
    // Version 2: the lock must say which copy it belongs to.
    let (s, v) = put_annotations(
        &app,
        &json!({"version": 2, "parts": {"leg": {"copies": 2, "depth": -4}}}),
    )
    .await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY, "{v}");
    assert_eq!(v["key"], "parts.leg.depth");
    assert_eq!(v["parts"], json!(["leg"]));
    assert!(v["error"].as_str().unwrap().contains("leg@0"), "{v}");
    assert!(
        !dir.join("sofa.annotations.json").exists(),
        "a rejected change is not saved"
    );
    // The lock on the instance where it was set builds, and holds that copy only.
    let a = json!({"version": 2, "parts": {"leg": {"copies": 2}, "leg@0": {"depth": -4}}});
    let (s, v) = put_annotations(&app, &a).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    let (s, b) = build(&app).await;
    assert_eq!(s, StatusCode::OK, "{b}");
    assert_eq!(instance(&b, "leg@0")["z"], -4.0);
    assert_ne!(instance(&b, "leg@1")["z"], -4.0);
    // A version 1 file means what it meant: both copies centred at the lock.
    let v1 = std::fs::read_to_string(fixture("sofa.v1.annotations.json")).unwrap();
    let (s, v, _) = call(&app, Method::PUT, "/api/annotations", &v1).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    let locks: Vec<_> = v["structure"]["instances"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|i| i["part"] == "leg")
        .map(|i| i["depth"].clone())
        .collect();
    assert_eq!(locks, [json!(-4.0), json!(-4.0)]);
}

#[tokio::test]
async fn a_change_that_does_not_build_keeps_the_last_good_build_and_a_way_back() {
    let dir = folder("lastgood");
    let app = app(&dir, "sofa.svg");
    let good = json!({"version": 2, "parts": {"arm_l": {"label": "Left arm"}}});
    assert_eq!(put_annotations(&app, &good).await.0, StatusCode::OK);
    let (s, first) = build(&app).await;
    assert_eq!(s, StatusCode::OK);
    // The user's own constraints in conflict: the arm in front of the base, but locked
    // behind it.
    let bad = json!({"version": 2, "parts": {
        "arm_l": {"label": "Left arm", "depth": -10, "thickness": 4},
        "base": {"depth": 10, "thickness": 4}},
        "in_front": [["arm_l", "base"]]});
    let (s, v) = put_annotations(&app, &bad).await;
    assert_eq!(s, StatusCode::OK, "it resolves, so it is saved: {v}");
    let (s, e) = build(&app).await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY, "{e}");
    // In the designer's words, with the constraints one by one for the app to mark.
    let msg = e["error"].as_str().unwrap();
    assert!(
        msg.contains("Left arm in front of base (in_front[0])"),
        "{msg}"
    );
    assert!(msg.contains("the depth of Left arm locked at -10"), "{msg}");
    assert!(!msg.contains("paint order"), "{msg}");
    let mut parts: Vec<&str> = e["parts"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p.as_str().unwrap())
        .collect();
    parts.sort();
    assert_eq!(parts, ["arm_l", "base"]);
    let kinds: Vec<&str> = e["conflict"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["kind"].as_str().unwrap())
        .collect();
    assert!(
        kinds.contains(&"in_front") && kinds.contains(&"depth_lock"),
        "{kinds:?}"
    );
    let lock = e["conflict"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["kind"] == "depth_lock" && c["parts"] == json!(["arm_l"]))
        .unwrap();
    assert_eq!(lock["key"], "parts.arm_l.depth");
    // The way back: in the answer, and on disk beside the failing annotations.
    assert_eq!(e["last_good"], good);
    assert_eq!(e["last_build"]["instances"], first["instances"]);
    let kept: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("sofa.last-good.json")).unwrap())
            .unwrap();
    assert_eq!(kept, good);
    // Renders still show the last good scaffold.
    let (s, _, svg) = call(&app, Method::GET, "/api/render?view=top", "").await;
    assert_eq!(s, StatusCode::OK);
    assert!(String::from_utf8(svg).unwrap().starts_with("<svg"));
    let (s, _, _) = call(&app, Method::GET, "/api/steps?view=top", "").await;
    assert_eq!(s, StatusCode::OK);

    // After a restart the way back is still there, and so is a scaffold.
    let restarted = self::app(&dir, "sofa.svg");
    let (_, p, _) = call(&restarted, Method::GET, "/api/project", "").await;
    assert_eq!(p["last_good"], good);
    assert_eq!(p["last_good_file"], "sofa.last-good.json");
    let (s, e2) = build(&restarted).await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY);
    assert_eq!(e2["last_build"]["instances"], first["instances"]);
    let (s, _, _) = call(&restarted, Method::GET, "/api/render?view=front", "").await;
    assert_eq!(s, StatusCode::OK);

    // One PUT of last_good reverts; once it builds the kept copy goes.
    assert_eq!(
        put_annotations(&restarted, &e2["last_good"]).await.0,
        StatusCode::OK
    );
    let (s, b) = build(&restarted).await;
    assert_eq!(s, StatusCode::OK, "{b}");
    assert!(!dir.join("sofa.last-good.json").exists());
    let saved: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("sofa.annotations.json")).unwrap())
            .unwrap();
    assert_eq!(saved, good);
}

#[tokio::test]
async fn paint_order_pairs_can_be_flipped_or_dropped() {
    let dir = folder("order");
    let app = app(&dir, "sofa.svg");
    let (s, v) = put_annotations(
        &app,
        &json!({"version": 2, "unordered": [["arm_l", "base"]], "in_front": [["base", "arm_r"]]}),
    )
    .await;
    assert_eq!(s, StatusCode::OK, "{v}");
    let pairs = v["structure"]["paint_order"].as_array().unwrap();
    let find = |f: &str, b: &str| {
        pairs
            .iter()
            .find(|p| p["front"] == f && p["back"] == b)
            .unwrap()
            .clone()
    };
    assert_eq!(find("arm_l", "base")["state"], "unordered");
    let flipped = find("arm_r", "base");
    assert_eq!(flipped["state"], "explicit");
    assert_eq!(flipped["flipped"], true);
    let (s, b) = build(&app).await;
    assert_eq!(s, StatusCode::OK, "{b}");
    assert!(front(&b, "base") > front(&b, "arm_r"));
}

#[tokio::test]
async fn annotations_that_never_built_still_get_a_scaffold_and_a_way_back() {
    // A folder whose annotations were written by hand and never built here.
    let dir = folder("neverbuilt");
    let bad = json!({"version": 2, "parts": {
        "arm_l": {"depth": -10, "thickness": 4}, "base": {"depth": 10, "thickness": 4}},
        "in_front": [["arm_l", "base"]]});
    std::fs::write(dir.join("sofa.annotations.json"), bad.to_string()).unwrap();
    let app = app(&dir, "sofa.svg");
    let (s, e) = build(&app).await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY, "{e}");
    // The way back is no annotations at all, which always build; the app draws that.
    assert_eq!(e["last_good"], json!({"version": 1}));
    assert!(
        e["last_build"]["instances"].as_array().unwrap().len() >= 5,
        "{e}"
    );
    let (s, _, _) = call(&app, Method::GET, "/api/render?view=right", "").await;
    assert_eq!(s, StatusCode::OK);
    let saved: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("sofa.annotations.json")).unwrap())
            .unwrap();
    assert_eq!(saved, bad, "the user's file is not touched");
}
