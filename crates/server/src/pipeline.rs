//! Building and rendering: the open clipart through `clipflip-pipeline`, kept in memory
//! so that an annotation change re-solves without re-parsing and a new view is one render.
//!
//! | method and path | answer |
//! |---|---|
//! | `POST /api/build` | the layout (every instance's `z`, `d`, source), the cost, stage timings, the build's `warnings` (default paint-order pairs relaxed, with the parts named), every part's `profiles` entry (`part`, `profile`, `source`: annotation, suggested or flat, and why), and for the learned guide its suggested annotations (each with `part`, `key`, `value`, `confidence`, `source`, `applied`), the view it used and the structure as built (suggestions applied); a build that fails is a 422 `{error, key, parts, conflict, last_good, last_build}`: `conflict` the constraints at fault (`kind`, `key`, `parts`, `instances`, `text`), `last_good` the last annotations that built (also kept as `NAME.last-good.json`), `last_build` that build's answer, still what renders show |
//! | `GET /api/render?view=NAME` or `?az=A&el=E`, `&format=svg|png`, `&size=N`, `&step=K` | the scaffold |
//! | `GET /api/steps?view=NAME` or `?az=A&el=E` | the drawing steps, back to front, as instance ids |
//!
//! The guide is the learned one, unless the folder holds `NAME.guide.EXT` beside
//! `NAME.svg` (EXT one of obj, ply, stl, off, glb, gltf), which is fitted to the clipart.

use std::collections::HashMap;
use std::sync::Arc;
use std::time::Instant;

use axum::extract::rejection::QueryRejection;
use axum::extract::{Query, State};
use axum::http::{header, HeaderValue, StatusCode};
use axum::response::{IntoResponse, Response};
use clipflip_pipeline::{BuildOptions, Camera, GuideFrame, GuideInput, Project, RenderOptions};
use serde_json::json;

use crate::api::blocking;
use crate::reply::{json, ApiError};
use crate::AppState;

/// Whether this binary can build and render scaffolds.
pub const AVAILABLE: bool = true;

/// Guide file extensions looked for beside the SVG, in this order.
pub const GUIDE_EXTENSIONS: [&str; 6] = ["obj", "ply", "stl", "off", "glb", "gltf"];

/// Raster sizes accepted by `/api/render`, pixels on the longer side.
pub const SIZES: std::ops::RangeInclusive<u32> = 16..=4096;

/// The built project and what it was built from.
pub struct Built {
    file: String,
    annotations: String,
    pub project: Project,
    pub guide: String,
}

/// A failed build as a 422. A conflict of constraints carries them one by one (kind,
/// annotation key, parts, words) and the parts they name, so the app can mark the parts
/// and the controls at fault.
fn pipeline_error(e: clipflip_pipeline::Error) -> ApiError {
    let mut err = ApiError::new(StatusCode::UNPROCESSABLE_ENTITY, e.to_string());
    if let clipflip_pipeline::Error::Solve(clipflip_extrude::Error::Infeasible {
        constraints,
        ..
    }) = &e
    {
        for c in constraints {
            for p in &c.parts {
                if !err.parts.contains(p) {
                    err.parts.push(p.clone());
                }
            }
        }
        err.key = constraints.iter().find_map(|c| c.key.clone());
        err.extra.insert("conflict".into(), json!(constraints));
    }
    err
}

/// The last good build of the open clipart: the one in memory, else (after a restart,
/// while the annotations on disk do not build) one made from `NAME.last-good.json`, else
/// — nothing of this clipart ever built — one of no annotations at all (the defaults
/// always build), kept as the last good build, so the app always has a scaffold and a
/// way back. `None` only when even that fails.
fn last_good(state: &AppState) -> Option<Arc<Built>> {
    let file = state.session().file.clone();
    if let Some(b) = state.pipeline().clone().filter(|b| b.file == file) {
        return Some(b);
    }
    let _building = state.building();
    if let Some(b) = state.pipeline().clone().filter(|b| b.file == file) {
        return Some(b);
    }
    let (good, svg) = {
        let s = state.session();
        let good = s.last_good.clone().unwrap_or_default();
        (good.to_json(), s.svg.clone())
    };
    let (guide, name) = guide_input(state, &file).ok()?;
    let project = Project::open(&svg, Some(&good), guide, &BuildOptions::default())
        .map_err(|e| log::warn!("the last good annotations of {file} do not build either: {e}"))
        .ok()?;
    let built = Arc::new(Built {
        file: file.clone(),
        annotations: good,
        project,
        guide: name,
    });
    let mut slot = state.pipeline();
    if state.session().file == file && slot.is_none() {
        *slot = Some(built.clone());
    }
    Some(built)
}

/// The current build, or while the annotations do not build, the last good one (a
/// render shows the last good scaffold rather than nothing).
fn current_or_last_good(state: &AppState) -> Result<Arc<Built>, ApiError> {
    match ensure(state) {
        Ok(b) => Ok(b),
        Err(e) if e.status == StatusCode::UNPROCESSABLE_ENTITY => last_good(state).ok_or(e),
        Err(e) => Err(e),
    }
}

/// The session's file and annotations (as JSON).
fn wanted(state: &AppState) -> (String, String) {
    let s = state.session();
    (s.file.clone(), s.annotations.to_json())
}

/// The project for the open clipart and its current annotations, built or re-solved as
/// needed. Runs on a blocking thread.
///
/// A build works on a copy of the last good project and replaces it only when it
/// succeeds, so a failed change leaves the last good scaffold in place and renders never
/// wait for a build. Builds run one at a time; one that waited re-reads the session, so
/// a burst of changes (a depth drag) is built once, at its newest state.
pub(crate) fn ensure(state: &AppState) -> Result<Arc<Built>, ApiError> {
    let is = |b: &Option<Arc<Built>>, file: &str, annotations: &str| {
        b.as_ref()
            .filter(|b| b.file == file && b.annotations == annotations)
            .cloned()
    };
    {
        let (file, annotations) = wanted(state);
        if let Some(b) = is(&state.pipeline(), &file, &annotations) {
            return Ok(b);
        }
    }
    let _building = state.building();
    let (file, annotations, svg) = {
        let s = state.session();
        (s.file.clone(), s.annotations.to_json(), s.svg.clone())
    };
    let last = state.pipeline().clone();
    if let Some(b) = is(&last, &file, &annotations) {
        return Ok(b);
    }
    let built = match last.as_deref() {
        Some(b) if b.file == file => {
            let mut project = b.project.clone();
            project
                .annotate(Some(&annotations))
                .map_err(pipeline_error)?;
            Built {
                file,
                annotations,
                project,
                guide: b.guide.clone(),
            }
        }
        _ => {
            let (guide, name) = guide_input(state, &file)?;
            let project = Project::open(&svg, Some(&annotations), guide, &BuildOptions::default())
                .map_err(|e| match e.input() {
                    clipflip_pipeline::Input::Guide => {
                        ApiError::new(StatusCode::UNPROCESSABLE_ENTITY, format!("{name}: {e}"))
                    }
                    _ => pipeline_error(e),
                })?;
            Built {
                file,
                annotations,
                project,
                guide: name,
            }
        }
    };
    let built = Arc::new(built);
    let mut slot = state.pipeline();
    // Another clipart opened meanwhile drops what this build made.
    if state.session().file == built.file {
        *slot = Some(built.clone());
    }
    Ok(built)
}

/// `NAME.guide.EXT` beside the SVG, fitted to the clipart; else the learned guide.
fn guide_input(state: &AppState, svg: &str) -> Result<(GuideInput, String), ApiError> {
    let stem = crate::folder::split_ext(svg).0;
    for ext in GUIDE_EXTENSIONS {
        let name = format!("{stem}.guide.{ext}");
        if let Some(bytes) = state.folder.read_optional(&name)? {
            return Ok((
                GuideInput::File {
                    name: name.clone(),
                    bytes,
                    frame: GuideFrame::Fit,
                },
                name,
            ));
        }
    }
    Ok((GuideInput::Learned, "learned".to_string()))
}

pub async fn build(State(state): State<Arc<AppState>>) -> Result<Response, ApiError> {
    blocking(move || {
        let t = Instant::now();
        let built = match ensure(&state) {
            Ok(b) => b,
            Err(mut e) => {
                if e.status == StatusCode::UNPROCESSABLE_ENTITY {
                    with_last_good(&state, &mut e, t);
                }
                return Err(e);
            }
        };
        {
            let mut s = state.session();
            if s.file == built.file {
                // The annotations build: the kept way back is no longer needed. Failing
                // to remove it loses nothing.
                if let Err(e) = s.drop_last_good(&state.folder) {
                    log::warn!("{}", e.message);
                }
            }
        }
        Ok(json(build_json(&built, t)))
    })
    .await
}

/// A failed build's 422 gets the way back: the last annotations that built (kept on
/// disk as `NAME.last-good.json` from now on) and that build's answer.
fn with_last_good(state: &AppState, e: &mut ApiError, t: Instant) {
    let Some(b) = last_good(state) else { return };
    let Ok(good) = clipflip_structure::Annotations::from_json(&b.annotations) else {
        return;
    };
    {
        let mut s = state.session();
        if s.file != b.file {
            return;
        }
        if let Err(w) = s.keep_last_good(&state.folder, &good) {
            log::warn!("cannot keep the last good annotations: {}", w.message);
        }
    }
    e.extra.insert("last_good".into(), json!(good));
    e.extra.insert("last_build".into(), build_json(&b, t));
}

/// The answer of `/api/build` for a built project.
fn build_json(built: &Built, t: Instant) -> serde_json::Value {
    {
        let p = &built.project;
        let ms = |d: std::time::Duration| d.as_secs_f64() * 1e3;
        let tm = p.timings();
        let layout = serde_json::to_value(p.layout()).unwrap_or_default();
        let st = p.structure();
        let built_structure = json!({
            "view": st.view,
            "parts": st.parts.iter().map(|q| json!({"id": q.id, "role": q.role, "copies": q.copies})).collect::<Vec<_>>(),
            "instances": st.instances.iter().map(|i| i.id.clone()).collect::<Vec<_>>(),
        });
        let view = p.prediction().map(|pr| {
            json!({
                "used": st.view,
                "given": pr.view_given,
                "predicted": pr.predicted_view,
                "confidence": pr.view_confidence,
            })
        });
        json!({
            "layout": layout,
            "instances": layout["instances"],
            "guide": built.guide,
            "suggestions": p.suggestions(),
            "view": view,
            "structure": built_structure,
            "samples": p.guide().samples.len(),
            "warnings": p.warnings(),
            "profiles": p.profiles(),
            "ms": {
                "total": ms(t.elapsed()),
                "structure": ms(tm.structure),
                "guide": ms(tm.guide),
                "solve": ms(tm.solve),
                "model": ms(tm.model),
            },
        })
    }
}

type Params = Result<Query<HashMap<String, String>>, QueryRejection>;

/// The camera a query asks for: `view=NAME`, or `az=` and `el=` in degrees.
fn camera(project: &Project, q: &HashMap<String, String>) -> Result<Camera, ApiError> {
    let num = |k: &str| -> Result<Option<f64>, ApiError> {
        match q.get(k) {
            None => Ok(None),
            Some(v) => match v.parse::<f64>() {
                Ok(x) if x.is_finite() => Ok(Some(x)),
                _ => Err(ApiError::bad_request(format!(
                    "`{k}` must be a number of degrees, got `{v}`"
                ))),
            },
        }
    };
    match (q.get("view"), num("az")?, num("el")?) {
        (Some(view), None, None) => project
            .camera(view)
            .map_err(|e| ApiError::bad_request(format!("view: {e}"))),
        (None, Some(az), Some(el)) => {
            if !(-90.0..=90.0).contains(&el) {
                return Err(ApiError::bad_request(format!(
                    "`el` must be within -90..90 degrees, got {el}"
                )));
            }
            Ok(Camera::orbit(az, el))
        }
        _ => Err(ApiError::bad_request(
            "give either `view` (front, right, top, upper45, …) or both `az` and `el`",
        )),
    }
}

pub async fn render(
    State(state): State<Arc<AppState>>,
    params: Params,
) -> Result<Response, ApiError> {
    let Query(q) = params.map_err(|e| ApiError::bad_request(e.body_text()))?;
    blocking(move || {
        let format = q
            .get("format")
            .map(String::as_str)
            .unwrap_or("svg")
            .to_string();
        if format != "svg" && format != "png" {
            return Err(ApiError::bad_request(format!(
                "format must be svg or png, got `{format}`"
            )));
        }
        let size = match q.get("size") {
            None => None,
            Some(v) => match v.parse::<u32>() {
                Ok(n) if SIZES.contains(&n) => Some(n),
                _ => {
                    return Err(ApiError::bad_request(format!(
                        "size must be a whole number of pixels in {}..={}, got `{v}`",
                        SIZES.start(),
                        SIZES.end()
                    )))
                }
            },
        };
        let step = match q.get("step") {
            None => None,
            Some(v) => Some(v.parse::<usize>().map_err(|_| {
                ApiError::bad_request(format!("step must be a step number from 0, got `{v}`"))
            })?),
        };
        let built = current_or_last_good(&state)?;
        let p = &built.project;
        let cam = camera(p, &q)?;
        let mut opts: RenderOptions = p.options().render.clone();
        if let Some(n) = size {
            opts.size = n;
        }
        let (bytes, ctype) = match (format.as_str(), step) {
            ("svg", None) => (
                clipflip_render::render_svg(p.model(), p.style(), &cam, &opts).into_bytes(),
                "image/svg+xml",
            ),
            ("svg", Some(k)) => {
                let n = clipflip_render::steps(p.model(), &cam).len();
                let svg = clipflip_render::render_step(p.model(), p.style(), &cam, &opts, k)
                    .ok_or_else(|| {
                        ApiError::not_found(format!(
                            "no step {k}: this view has {n} steps (0..{n})"
                        ))
                    })?;
                (svg.into_bytes(), "image/svg+xml")
            }
            ("png", None) => (
                clipflip_render::render_png(p.model(), p.style(), &cam, &opts)
                    .map_err(|e| ApiError::internal(format!("cannot encode the PNG: {e}")))?,
                "image/png",
            ),
            _ => return Err(ApiError::bad_request("steps are rendered as SVG only")),
        };
        let mut r = ([(header::CONTENT_TYPE, ctype)], bytes).into_response();
        r.headers_mut()
            .insert(header::CACHE_CONTROL, HeaderValue::from_static("no-store"));
        Ok(r)
    })
    .await
}

pub async fn steps(
    State(state): State<Arc<AppState>>,
    params: Params,
) -> Result<Response, ApiError> {
    let Query(q) = params.map_err(|e| ApiError::bad_request(e.body_text()))?;
    blocking(move || {
        let built = current_or_last_good(&state)?;
        let p = &built.project;
        let cam = camera(p, &q)?;
        let model = p.model();
        let steps: Vec<Vec<String>> = clipflip_render::steps(model, &cam)
            .into_iter()
            .map(|s| {
                s.into_iter()
                    .map(|i| model.instances[i].id.clone())
                    .collect()
            })
            .collect();
        Ok(json(json!({"view": cam.name, "steps": steps})))
    })
    .await
}
