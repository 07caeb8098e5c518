//! `clipflip parts FILE.svg [--json] [--annotations A.json] [--suggest [--model M.json]]`:
//! the parts of a clipart, with annotations the structure resolved from them, and with
//! `--suggest` the learned guide's suggested annotations (role, copies, view) for every
//! key the annotations leave unset, each with its confidence.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Context, Result};
use clipflip_clipart::{Clipart, ParseOptions, StrokeRole};
use clipflip_geom::View;
use clipflip_guide::learned::{self, Model, Prediction, Suggestion, SuggestionValue};
use clipflip_structure::{Annotations, OrderSource, Role, Structure};
use serde_json::{json, Value};

use crate::io;

#[derive(clap::Args)]
pub struct Args {
    /// The clipart.
    pub file: PathBuf,
    /// Print JSON (`{"parts": [...]}`) instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Annotation file (JSON); also prints the resolved structure.
    #[arg(short, long)]
    pub annotations: Option<PathBuf>,
    /// Also list the learned guide's suggested annotations, with their confidence.
    #[arg(long)]
    pub suggest: bool,
    /// The learned guide's weights file; default: the model built into the binary.
    #[arg(long, requires = "suggest")]
    pub model: Option<PathBuf>,
}

pub fn run(args: Args) -> Result<ExitCode> {
    let clipart = load_clipart(&args.file)?;
    let structure = match &args.annotations {
        Some(path) => Some(load_structure(path, &clipart)?),
        None => None,
    };
    let roles: Vec<Role> = match &structure {
        Some(s) => s.parts.iter().map(|p| p.role).collect(),
        None => vec![Role::Geometry; clipart.parts.len()],
    };
    let suggestions = if args.suggest {
        Some(suggestions(&args, &clipart)?)
    } else {
        None
    };
    if args.json {
        let mut doc = json!({
            "file": args.file.display().to_string(),
            "view_box": rect(clipart.view_box),
            "parts": clipart.parts.iter().zip(&roles).map(|(p, role)| json!({
                "id": p.id,
                "element": p.element,
                "element_index": p.element_index,
                "fill": p.fill.map(|f| f.color.hex()),
                "opacity": p.fill.map(|f| f.color.opacity()),
                "fill_rule": p.fill.map(|f| f.rule),
                "stroke": p.stroke,
                "source": p.source,
                "outline": p.outline,
                "bbox": rect(p.region.bbox()),
                "area": p.region.area(),
                "holes": p.region.holes().len(),
                "paint_index": p.paint_index,
                "role": role,
            })).collect::<Vec<_>>(),
            "outline": clipart.outline_style(),
            "strokes": clipart.strokes,
            "warnings": clipart.warnings.iter().map(|w| w.to_string()).collect::<Vec<_>>(),
        });
        if let Some(s) = &structure {
            doc["structure"] = structure_json(s);
        }
        if let Some((sugg, pred)) = &suggestions {
            doc["suggestions"] = serde_json::to_value(sugg)?;
            doc["prediction"] = serde_json::to_value(pred)?;
        }
        println!("{}", serde_json::to_string_pretty(&doc)?);
    } else {
        print_table(&clipart, &roles);
        if let Some(s) = &structure {
            print_structure(s);
        }
        if let Some((sugg, pred)) = &suggestions {
            print_suggestions(sugg, pred);
        }
    }
    Ok(ExitCode::SUCCESS)
}

/// The learned guide's suggestions for the keys the annotations leave unset, and its
/// prediction.
fn suggestions(args: &Args, clipart: &Clipart) -> Result<(Vec<Suggestion>, Prediction)> {
    let annotations = match &args.annotations {
        Some(path) => Annotations::from_json(&io::read_text(path)?)
            .with_context(|| path.display().to_string())?,
        None => Annotations::default(),
    };
    let owned;
    let model = match &args.model {
        Some(path) => {
            owned = Model::from_json(&io::read_text(path)?)
                .with_context(|| path.display().to_string())?;
            &owned
        }
        None => Model::builtin(),
    };
    let view = match &annotations.view {
        Some(v) => Some(v.parse::<View>().context("annotations: view")?),
        None => None,
    };
    let f = learned::features(clipart);
    let p = learned::predict(model, clipart, &f, view);
    Ok((learned::suggest(clipart, &p, &annotations), p))
}

fn print_suggestions(sugg: &[Suggestion], pred: &Prediction) {
    println!();
    println!(
        "learned guide: drawn from {} ({}), object depth {:.2}",
        pred.view,
        if pred.view_given {
            "given".to_string()
        } else {
            format!("predicted, {:.0}%", 100.0 * pred.view_confidence)
        },
        pred.depth
    );
    if sugg.is_empty() {
        println!("no suggestions: the annotations set every key the model reads");
        return;
    }
    println!("suggestions (source learned):");
    for s in sugg {
        let (key, value) = match s.value {
            SuggestionValue::Role(r) => ("role", role_name(r).to_string()),
            SuggestionValue::Copies(k) => ("copies", k.to_string()),
            SuggestionValue::View(v) => ("view", v.name().to_string()),
        };
        let target = match &s.part {
            Some(p) => format!("parts.{p}.{key}"),
            None => key.to_string(),
        };
        println!("  {target} = {value}  ({:.0}%)", 100.0 * s.confidence);
    }
}

/// Reads and parses a clipart; errors name the file.
pub fn load_clipart(path: &std::path::Path) -> Result<Clipart> {
    let data = io::read(path)?;
    Clipart::from_svg(&data, &ParseOptions::default()).with_context(|| path.display().to_string())
}

/// Reads, parses and resolves an annotation file; errors name the file and the key.
pub fn load_structure(path: &std::path::Path, clipart: &Clipart) -> Result<Structure> {
    let text = io::read_text(path)?;
    let annotations = Annotations::from_json(&text).with_context(|| path.display().to_string())?;
    Structure::resolve(&annotations, clipart).with_context(|| path.display().to_string())
}

fn rect(r: clipflip_geom::Rect) -> Value {
    json!([r.x0, r.y0, r.x1, r.y1])
}

fn role_name(r: Role) -> &'static str {
    match r {
        Role::Geometry => "geometry",
        Role::Shading => "shading",
        Role::Ignore => "ignore",
    }
}

fn print_table(c: &Clipart, roles: &[Role]) {
    let rows: Vec<[String; 10]> = c
        .parts
        .iter()
        .zip(roles)
        .map(|(p, role)| {
            let b = p.region.bbox();
            [
                p.id.to_string(),
                p.element.clone(),
                p.fill
                    .map(|f| f.color.to_string())
                    .unwrap_or_else(|| "none".into()),
                p.source.name().to_string(),
                p.outline
                    .map(|o| format!("{} {}", o.color, o.width))
                    .unwrap_or_else(|| "-".into()),
                format!("{:.2},{:.2} {:.2}x{:.2}", b.x0, b.y0, b.width(), b.height()),
                format!("{:.2}", p.region.area()),
                p.region.holes().len().to_string(),
                p.paint_index.to_string(),
                role_name(*role).to_string(),
            ]
        })
        .collect();
    let head = [
        "id", "element", "fill", "from", "outline", "bbox", "area", "holes", "paint", "role",
    ];
    let widths: Vec<usize> = (0..head.len())
        .map(|i| {
            rows.iter()
                .map(|r| r[i].len())
                .chain([head[i].len()])
                .max()
                .unwrap_or(0)
        })
        .collect();
    let line = |cells: Vec<&str>| {
        let s: Vec<String> = cells
            .iter()
            .zip(&widths)
            .map(|(c, w)| format!("{c:<w$}"))
            .collect();
        println!("{}", s.join("  ").trim_end());
    };
    line(head.to_vec());
    for r in &rows {
        line(r.iter().map(String::as_str).collect());
    }
    println!(
        "{} parts; viewBox {} {} {} {}",
        c.parts.len(),
        c.view_box.x0,
        c.view_box.y0,
        c.view_box.width(),
        c.view_box.height()
    );
    if let Some(o) = c.outline_style() {
        println!("outline: {} width {}", o.color, o.width);
    }
    // What every stroke became: parts of its own, its fill widened, or the outline
    // style of the parts it traces.
    for s in &c.strokes {
        let parts: Vec<&str> = s.parts.iter().map(|p| p.as_str()).collect();
        let what = match s.role {
            StrokeRole::Part => format!("parts {}", parts.join(", ")),
            StrokeRole::Widens => format!("widens {}", parts.join(", ")),
            StrokeRole::Outline if parts.is_empty() => {
                "outline layer (of no part's boundary for long enough)".to_string()
            }
            StrokeRole::Outline => format!("outline of {}", parts.join(", ")),
            StrokeRole::Dropped => "dropped (draws no area)".to_string(),
        };
        println!(
            "stroke {} ({} width {}): {what}",
            s.element, s.style.color, s.style.width
        );
    }
    for w in &c.warnings {
        println!("warning: {w}");
    }
}

fn source_name(s: &OrderSource) -> String {
    match s {
        OrderSource::Default => "default (paint order)".into(),
        OrderSource::Explicit { key } => format!("explicit ({key})"),
        OrderSource::Copies => "copies (front to back)".into(),
    }
}

fn print_structure(s: &Structure) {
    println!();
    println!("view {}, roll {}, omega {}", s.view, s.roll, s.omega);
    println!("instances:");
    for i in &s.instances {
        let mut locks = Vec::new();
        if let Some(d) = i.thickness {
            locks.push(format!("thickness {d}"));
        }
        if let Some(z) = i.depth {
            locks.push(format!("depth {z}"));
        }
        let locks = if locks.is_empty() {
            String::new()
        } else {
            format!("  (locked: {})", locks.join(", "))
        };
        println!("  {}{locks}", i.id);
    }
    for (name, groups) in [
        ("same_thickness", &s.same_thickness),
        ("same_depth", &s.same_depth),
    ] {
        for g in groups {
            let ids: Vec<&str> = g
                .members
                .iter()
                .map(|&m| s.instances[m].id.as_str())
                .collect();
            println!("{name}: {} = {}", g.key, ids.join(", "));
        }
    }
    println!("order (front > back):");
    for p in &s.order {
        println!(
            "  {} > {}  {}{}",
            s.instances[p.front].id,
            s.instances[p.back].id,
            source_name(&p.source),
            if p.tie { ", relaxed to a tie" } else { "" }
        );
    }
    for w in &s.warnings {
        println!("warning: {w}");
    }
}

fn structure_json(s: &Structure) -> Value {
    let id = |i: usize| s.instances[i].id.clone();
    json!({
        "view": s.view,
        "roll": s.roll,
        "omega": s.omega,
        "instances": s.instances.iter().map(|i| json!({
            "id": i.id,
            "part": s.parts[i.part].id,
            "copy": i.copy,
            "thickness": i.thickness,
            "depth": i.depth,
        })).collect::<Vec<_>>(),
        "same_thickness": s.same_thickness.iter().map(|g| json!({
            "key": g.key, "members": g.members.iter().map(|&m| id(m)).collect::<Vec<_>>(),
        })).collect::<Vec<_>>(),
        "same_depth": s.same_depth.iter().map(|g| json!({
            "key": g.key, "members": g.members.iter().map(|&m| id(m)).collect::<Vec<_>>(),
        })).collect::<Vec<_>>(),
        "order": s.order.iter().map(|p| json!({
            "front": id(p.front),
            "back": id(p.back),
            "source": p.source,
            "tie": p.tie,
        })).collect::<Vec<_>>(),
        "labels": s.parts.iter().filter_map(|p| p.label.as_ref().map(|l| (p.id.to_string(), json!(l)))).collect::<serde_json::Map<_, _>>(),
        "relaxed": s.relaxed.iter().map(|r| json!({
            "front": s.parts[r.front].id,
            "back": s.parts[r.back].id,
            "kind": r.kind,
            "because": r.because,
        })).collect::<Vec<_>>(),
        "warnings": s.warnings,
    })
}
