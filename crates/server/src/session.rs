//! The clipart open in the app: its SVG, its parts, its annotations and the structure
//! they resolve to. Annotations are saved beside the SVG (`chair.annotations.json`) only
//! when they resolve, so the file on disk is always one `clipflip build` accepts.
//!
//! Annotations can resolve and still not build (locks the solver cannot meet). Then the
//! last annotations that built are kept beside them (`chair.last-good.json`), so a
//! failing change never replaces the last good annotations without a way back; the file
//! goes once the annotations build again.

use axum::http::StatusCode;
use clipflip_clipart::{Clipart, ParseOptions};
use clipflip_geom::{Rect, Region};
use clipflip_structure::{Annotations, OrderSource, Structure};
use serde_json::{json, Value};

use crate::folder::{annotations_name, last_good_name, ProjectFolder};
use crate::reply::ApiError;

pub struct Session {
    /// The SVG's file name in the project folder.
    pub file: String,
    pub svg: Vec<u8>,
    pub clipart: Clipart,
    pub annotations: Annotations,
    /// The structure of `annotations` (always valid: invalid annotations are not kept).
    pub structure: Structure,
    /// An annotation file that was there but could not be used, with why; it is copied
    /// aside before the first save replaces it.
    pub unusable_annotations: Option<(Vec<u8>, String)>,
    /// The last annotations that built, as written in `last_good_name()`, while the
    /// current ones do not build (read back from that file when the clipart is opened).
    pub last_good: Option<Annotations>,
}

impl Session {
    /// Opens `file` of the folder with its annotation file, if any.
    pub fn open(folder: &ProjectFolder, file: &str) -> Result<Session, ApiError> {
        if !crate::folder::is_svg_name(file) {
            return Err(ApiError::bad_request(format!(
                "`{file}` is not an .svg file"
            )));
        }
        let svg = folder.read(file)?;
        let clipart = parse_clipart(file, &svg)?;
        let mut unusable = None;
        let mut annotations = Annotations::default();
        let mut structure = Structure::defaults(&clipart);
        let aname = annotations_name(file);
        if let Some(bytes) = folder.read_optional(&aname)? {
            let parsed = std::str::from_utf8(&bytes)
                .map_err(|_| "not UTF-8 text".to_string())
                .and_then(|t| Annotations::from_json(t).map_err(|e| e.to_string()))
                .and_then(|a| {
                    Structure::resolve(&a, &clipart)
                        .map(|s| (a, s))
                        .map_err(|e| e.to_string())
                });
            match parsed {
                Ok((a, s)) => {
                    annotations = a;
                    structure = s;
                }
                Err(why) => {
                    log::warn!("{aname}: {why}; opened with default annotations");
                    unusable = Some((bytes, why));
                }
            }
        }
        // A last good file that no longer resolves (the SVG changed) is no way back.
        let last_good = folder
            .read_optional(&last_good_name(file))?
            .and_then(|b| String::from_utf8(b).ok())
            .and_then(|t| Annotations::from_json(&t).ok())
            .filter(|a| Structure::resolve(a, &clipart).is_ok());
        Ok(Session {
            file: file.to_string(),
            svg,
            clipart,
            annotations,
            structure,
            unusable_annotations: unusable,
            last_good,
        })
    }

    /// Keeps `good` (the last annotations that built) on disk while the current ones fail;
    /// written once per change of `good`.
    pub fn keep_last_good(
        &mut self,
        folder: &ProjectFolder,
        good: &Annotations,
    ) -> Result<(), ApiError> {
        if self.last_good.as_ref() == Some(good) {
            return Ok(());
        }
        let mut out = good.to_json();
        out.push('\n');
        folder.write(&last_good_name(&self.file), out.as_bytes())?;
        self.last_good = Some(good.clone());
        Ok(())
    }

    /// The annotations build again: the way back is no longer needed.
    pub fn drop_last_good(&mut self, folder: &ProjectFolder) -> Result<(), ApiError> {
        if self.last_good.take().is_some() {
            folder.remove(&last_good_name(&self.file))?;
        }
        Ok(())
    }

    /// Checks annotations against the clipart and, when they resolve, saves them. The
    /// error names the key and the parts at fault (422).
    pub fn set_annotations(&mut self, folder: &ProjectFolder, text: &str) -> Result<(), ApiError> {
        let a = Annotations::from_json(text).map_err(|e| self.structure_error(&e))?;
        let s = Structure::resolve(&a, &self.clipart).map_err(|e| self.structure_error(&e))?;
        let aname = annotations_name(&self.file);
        if let Some((bytes, _)) = self.unusable_annotations.take() {
            let (stem, _) = crate::folder::split_ext(&aname);
            folder.create_new(&format!("{stem}.unusable.json"), &bytes)?;
        }
        let mut out = a.to_json();
        out.push('\n');
        folder.write(&aname, out.as_bytes())?;
        self.annotations = a;
        self.structure = s;
        Ok(())
    }

    /// An annotation error as a 422 naming the key and the clipart's parts at fault.
    pub fn structure_error(&self, e: &clipflip_structure::Error) -> ApiError {
        use clipflip_structure::Error as E;
        let (key, ids): (String, Vec<String>) = match e {
            E::Schema { path, .. } => (path.clone(), Vec::new()),
            E::Version(_) => ("version".into(), Vec::new()),
            E::View(_) => ("view".into(), Vec::new()),
            E::UnknownId { key, .. } => (key.clone(), Vec::new()),
            E::Copies { part, .. } => (format!("parts.{part}.copies"), vec![part.clone()]),
            E::Value { key, .. } => (key.clone(), Vec::new()),
            E::Duplicate { key, id } => (key.clone(), vec![id.clone()]),
            E::Cycle { cycle, .. } => ("in_front".into(), cycle.clone()),
            E::LockConflict { key, a, b, .. } => (key.clone(), vec![a.clone(), b.clone()]),
            E::SelfOrder { key, id } => (key.clone(), vec![id.clone()]),
        };
        let mut parts: Vec<String> = Vec::new();
        let mut add = |id: &str| {
            // An instance id `leg@1` is the part `leg`.
            let base = match id.rfind('@') {
                Some(i) if self.clipart.part(id).is_none() => &id[..i],
                _ => id,
            };
            if self.clipart.part(base).is_some() && !parts.iter().any(|p| p == base) {
                parts.push(base.to_string());
            }
        };
        for id in &ids {
            add(id);
        }
        // `parts.<id>.<field>`: the longest part id the key starts with.
        if let Some(rest) = key.strip_prefix("parts.") {
            let best = self
                .clipart
                .parts
                .iter()
                .map(|p| p.id.as_str())
                .filter(|id| {
                    rest == *id
                        || rest.starts_with(&format!("{id}."))
                        || rest.starts_with(&format!("{id}@"))
                })
                .max_by_key(|id| id.len());
            if let Some(id) = best {
                add(id);
            }
        }
        ApiError {
            status: StatusCode::UNPROCESSABLE_ENTITY,
            message: e.to_string(),
            key: Some(key),
            parts,
            extra: serde_json::Map::new(),
        }
    }

    /// The clipart as the app needs it: size, palette and every part with its outline.
    pub fn parts_json(&self) -> Value {
        let c = &self.clipart;
        let roles: Vec<_> = self.structure.parts.iter().map(|p| p.role).collect();
        json!({
            "file": self.file,
            "view_box": rect(c.view_box),
            "width": c.width,
            "height": c.height,
            "palette": c.palette().iter().map(|p| p.hex()).collect::<Vec<_>>(),
            "outline": c.outline_style().map(|s| json!({"color": s.color.hex(), "width": s.width})),
            "warnings": c.warnings.iter().map(|w| w.to_string()).collect::<Vec<_>>(),
            // What every stroke became: parts (rods), a widening of its fill, or the
            // outline style of the parts it traces.
            "strokes": c.strokes.iter().map(|s| json!({
                "element": s.element,
                "color": s.style.color.hex(),
                "width": s.style.width,
                "role": s.role.name(),
                "parts": s.parts,
            })).collect::<Vec<_>>(),
            "parts": c.parts.iter().zip(&roles).map(|(p, role)| json!({
                "id": p.id,
                "element": p.element,
                "paint_index": p.paint_index,
                "fill": p.fill.map(|f| f.color.hex()),
                "opacity": p.fill.map(|f| f.color.opacity()),
                "stroke": p.stroke.map(|s| json!({"color": s.color.hex(), "width": s.width})),
                "source": p.source.name(),
                "outline": p.outline.map(|s| json!({"color": s.color.hex(), "width": s.width})),
                "bbox": rect(p.region.bbox()),
                "area": p.region.area(),
                "holes": p.region.holes().len(),
                "role": role,
                "d": region_path(&p.region),
            })).collect::<Vec<_>>(),
        })
    }

    /// The resolved structure: instances, groups and the depth order in force.
    pub fn structure_json(&self) -> Value {
        let s = &self.structure;
        let id = |i: usize| s.instances[i].id.clone();
        let groups = |gs: &[clipflip_structure::Group]| {
            gs.iter()
                .map(|g| json!({"key": g.key, "members": g.members.iter().map(|&m| id(m)).collect::<Vec<_>>()}))
                .collect::<Vec<_>>()
        };
        json!({
            "view": s.view,
            "roll": s.roll,
            "omega": s.omega,
            "parts": s.parts.iter().map(|p| json!({"id": p.id, "role": p.role, "copies": p.copies, "label": p.label})).collect::<Vec<_>>(),
            "instances": s.instances.iter().map(|i| json!({
                "id": i.id,
                "part": s.parts[i.part].id,
                "copy": i.copy,
                "thickness": i.thickness,
                "depth": i.depth,
            })).collect::<Vec<_>>(),
            "same_thickness": groups(&s.same_thickness),
            "same_depth": groups(&s.same_depth),
            "order": s.order.iter().map(|p| json!({
                "front": id(p.front),
                "back": id(p.back),
                "source": match &p.source {
                    OrderSource::Default => "paint order".to_string(),
                    OrderSource::Explicit { key } => key.clone(),
                    OrderSource::Copies => "copies".to_string(),
                },
                "tie": p.tie,
            })).collect::<Vec<_>>(),
            "paint_order": self.paint_order_json(),
            "warnings": s.warnings,
        })
    }

    /// Every overlapping pair of geometry parts with its default paint order and what
    /// became of it, by part id: `state` is `default` (the later-painted part in front),
    /// `tie` or `dropped` (relaxed because the user's constraints made it impossible,
    /// with `because`), `unordered` (the user dropped it), or `explicit` (an `in_front`
    /// pair orders the two, `key`). The app lists a part's pairs to flip or drop one.
    pub fn paint_order_json(&self) -> Value {
        let s = &self.structure;
        let explicit: Vec<(usize, usize, String, bool)> = s
            .order
            .iter()
            .filter_map(|p| match &p.source {
                OrderSource::Explicit { key } => {
                    let (f, b) = (s.instances[p.front].part, s.instances[p.back].part);
                    Some((f.min(b), f.max(b), key.clone(), f > b))
                }
                _ => None,
            })
            .collect();
        s.overlaps
            .iter()
            .map(|o| {
                let mut v = json!({
                    "front": s.parts[o.front].id,
                    "back": s.parts[o.back].id,
                    "area": o.area,
                    "state": "default",
                });
                if let Some((_, _, key, painted)) =
                    explicit.iter().find(|e| (e.0, e.1) == (o.back, o.front))
                {
                    v["state"] = json!("explicit");
                    v["key"] = json!(key);
                    // Whether the user's pair agrees with the paint order.
                    v["flipped"] = json!(!painted);
                } else if s.unordered.contains(&(o.back, o.front)) {
                    v["state"] = json!("unordered");
                } else if let Some(r) = s
                    .relaxed
                    .iter()
                    .find(|r| r.front == o.front && r.back == o.back)
                {
                    v["state"] = json!(r.kind);
                    v["because"] = json!(r.because);
                }
                v
            })
            .collect()
    }
}

/// Parses an SVG into a clipart; the 422 names the file.
pub fn parse_clipart(file: &str, svg: &[u8]) -> Result<Clipart, ApiError> {
    Clipart::from_svg(svg, &ParseOptions::default())
        .map_err(|e| ApiError::new(StatusCode::UNPROCESSABLE_ENTITY, format!("{file}: {e}")))
}

fn rect(r: Rect) -> Value {
    json!([r.x0, r.y0, r.x1, r.y1])
}

/// A region as SVG path data (rings as `M…L…Z`, holes included; fill with even-odd).
pub fn region_path(r: &Region) -> String {
    let mut d = String::new();
    for ring in r.rings() {
        for (i, p) in ring.points().iter().enumerate() {
            d.push(if i == 0 { 'M' } else { 'L' });
            d.push_str(&num(p.x));
            d.push(' ');
            d.push_str(&num(p.y));
        }
        d.push('Z');
    }
    d
}

/// A coordinate with at most 3 decimals, trailing zeros dropped.
fn num(v: f64) -> String {
    let s = format!("{:.3}", v);
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" {
        "0".into()
    } else {
        s.to_string()
    }
}
