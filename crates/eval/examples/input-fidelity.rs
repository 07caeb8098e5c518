//! Input-view fidelity over a folder of SVGs: how nearly each clipart's input-view
//! scaffold (`scaffold-<input view>.png`, as `clipflip build` makes it with the defaults)
//! paints like resvg's rendering of the clipart at the same size.
//!
//! ```text
//! cargo run -p clipflip-eval --release --example input-fidelity -- DIR [JOBS] [--svg] [--out FILE] [--diff DIR] [--profiles suggested]
//! ```
//!
//! Agreement: of the pixels covered in either image (alpha > 32), the share where the two
//! agree: alpha within 64 and, where both are covered, every colour channel (straight
//! alpha) within 48. `--svg` also rasterises the scaffold's SVG with resvg and scores it
//! the same way. Prints one line per file (agreement, then the file) to `--out` if given,
//! and the summary: files, failures (no parts or an error, by message), min / p1 /
//! median, the share of files at 0.99 or more, and the ten worst. `--diff DIR` writes, for
//! each file below 0.99 (`--diff-below X`), the scaffold, resvg's rendering and the
//! disagreeing pixels side by side.

use clipflip_pipeline::{BuildOptions, GuideInput, Profiles, Project};
use rayon::prelude::*;

const COVERED: u8 = 32;
const ALPHA_TOL: i32 = 64;
const CHANNEL_TOL: i32 = 48;

/// Straight-alpha RGBA of a premultiplied pixmap.
fn straight(p: &tiny_skia::Pixmap) -> Vec<[u8; 4]> {
    p.pixels()
        .iter()
        .map(|c| {
            let c = c.demultiply();
            [c.red(), c.green(), c.blue(), c.alpha()]
        })
        .collect()
}

/// The agreement of two straight-alpha images of the same size.
fn agreement(a: &[[u8; 4]], b: &[[u8; 4]]) -> f64 {
    let (mut covered, mut agree) = (0usize, 0usize);
    for (p, q) in a.iter().zip(b) {
        let (ca, cb) = (p[3] > COVERED, q[3] > COVERED);
        if !(ca || cb) {
            continue;
        }
        covered += 1;
        let alpha_ok = (i32::from(p[3]) - i32::from(q[3])).abs() <= ALPHA_TOL;
        let color_ok =
            !(ca && cb) || (0..3).all(|k| (i32::from(p[k]) - i32::from(q[k])).abs() <= CHANNEL_TOL);
        if alpha_ok && color_ok {
            agree += 1;
        }
    }
    if covered == 0 {
        1.0
    } else {
        agree as f64 / covered as f64
    }
}

fn resvg_render(tree: &usvg::Tree, w: u32, h: u32) -> Option<tiny_skia::Pixmap> {
    let size = tree.size();
    let mut pixmap = tiny_skia::Pixmap::new(w, h)?;
    let (sx, sy) = (w as f32 / size.width(), h as f32 / size.height());
    resvg::render(
        tree,
        tiny_skia::Transform::from_scale(sx, sy),
        &mut pixmap.as_mut(),
    );
    Some(pixmap)
}

/// The scaffold, resvg's rendering and the pixels where they disagree (magenta), side by
/// side over white.
fn diff_image(png: &tiny_skia::Pixmap, reference: &tiny_skia::Pixmap) -> Option<Vec<u8>> {
    let (w, h) = (png.width(), png.height());
    let mut out = tiny_skia::Pixmap::new(3 * w, h)?;
    out.fill(tiny_skia::Color::WHITE);
    let paint = tiny_skia::PixmapPaint::default();
    let id = tiny_skia::Transform::identity();
    out.draw_pixmap(0, 0, png.as_ref(), &paint, id, None);
    out.draw_pixmap(w as i32, 0, reference.as_ref(), &paint, id, None);
    let (a, b) = (straight(png), straight(reference));
    let mut mask = tiny_skia::Pixmap::new(w, h)?;
    for (i, px) in mask.pixels_mut().iter_mut().enumerate() {
        let one = agreement(&a[i..=i], &b[i..=i]);
        let covered = a[i][3] > COVERED || b[i][3] > COVERED;
        let c = if !covered {
            [255, 255, 255, 255]
        } else if one < 1.0 {
            [255, 0, 255, 255]
        } else {
            [200, 200, 200, 255]
        };
        *px = tiny_skia::ColorU8::from_rgba(c[0], c[1], c[2], c[3]).premultiply();
    }
    out.draw_pixmap(2 * w as i32, 0, mask.as_ref(), &paint, id, None);
    out.encode_png().ok()
}

/// The agreement of the PNG and of the SVG through resvg (when asked for), or the error.
type Score = Result<(f64, Option<f64>), String>;

/// A file's [`Score`]; with `diff`, the diff image of a file below `below` is written there.
fn score(
    data: &[u8],
    svg: bool,
    diff: Option<&std::path::Path>,
    below: f64,
    profiles: Profiles,
) -> Score {
    let options = BuildOptions {
        profiles,
        ..BuildOptions::default()
    };
    let project =
        Project::open(data, None, GuideInput::Learned, &options).map_err(|e| e.to_string())?;
    let camera = project
        .cameras()
        .map_err(|e| e.to_string())?
        .into_iter()
        .next()
        .ok_or("no input camera")?;
    let scaffold = project
        .render(&camera, &BuildOptions::default().render)
        .map_err(|e| e.to_string())?;
    let png = tiny_skia::Pixmap::decode_png(&scaffold.png).map_err(|e| e.to_string())?;
    let (w, h) = (png.width(), png.height());
    let tree = usvg::Tree::from_data(data, &usvg::Options::default()).map_err(|e| e.to_string())?;
    let reference_pixmap = resvg_render(&tree, w, h).ok_or("empty raster")?;
    let reference = straight(&reference_pixmap);
    let a = agreement(&straight(&png), &reference);
    if let Some(path) = diff.filter(|_| a < below) {
        if let Some(bytes) = diff_image(&png, &reference_pixmap) {
            std::fs::write(path, bytes).map_err(|e| e.to_string())?;
        }
    }
    let b = if svg {
        let t = usvg::Tree::from_str(&scaffold.svg, &usvg::Options::default())
            .map_err(|e| e.to_string())?;
        let p = resvg_render(&t, w, h).ok_or("empty raster")?;
        Some(agreement(&straight(&p), &reference))
    } else {
        None
    };
    Ok((a, b))
}

fn quantile(sorted: &[f64], q: f64) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    let i = ((sorted.len() - 1) as f64 * q).round() as usize;
    sorted[i]
}

fn summary(label: &str, rows: &[(f64, &str)]) {
    let mut v: Vec<f64> = rows.iter().map(|r| r.0).collect();
    v.sort_by(f64::total_cmp);
    let good = v.iter().filter(|&&x| x >= 0.99).count();
    println!(
        "{label}: {} files scored, min {:.4}, p1 {:.4}, median {:.4}, >= 0.99: {} ({:.2} %)",
        v.len(),
        quantile(&v, 0.0),
        quantile(&v, 0.01),
        quantile(&v, 0.5),
        good,
        100.0 * good as f64 / v.len().max(1) as f64
    );
    let mut worst: Vec<&(f64, &str)> = rows.iter().collect();
    worst.sort_by(|a, b| a.0.total_cmp(&b.0));
    for (a, f) in worst.into_iter().take(10) {
        println!("  {a:.4} {f}");
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut dir = None;
    let mut jobs = 2;
    let mut svg = false;
    let mut out = None;
    let mut diff: Option<std::path::PathBuf> = None;
    let mut below = 0.99;
    let mut profiles = Profiles::default();
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--svg" => svg = true,
            "--out" => out = args.next(),
            "--diff" => diff = args.next().map(Into::into),
            "--diff-below" => below = args.next().ok_or("--diff-below takes a number")?.parse()?,
            "--profiles" => profiles = args.next().ok_or("--profiles takes a mode")?.parse()?,
            _ if dir.is_none() => dir = Some(std::path::PathBuf::from(a)),
            _ => jobs = a.parse()?,
        }
    }
    let dir = dir.ok_or("usage: input-fidelity DIR [JOBS] [--svg] [--out FILE] [--diff DIR]")?;
    if let Some(d) = &diff {
        std::fs::create_dir_all(d)?;
    }
    let mut files: Vec<_> = std::fs::read_dir(&dir)?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x.eq_ignore_ascii_case("svg")))
        .collect();
    files.sort();
    let t = std::time::Instant::now();
    let pool = rayon::ThreadPoolBuilder::new().num_threads(jobs).build()?;
    let results: Vec<(String, Score)> = pool.install(|| {
        files
            .par_iter()
            .map(|f| {
                let name = f
                    .file_name()
                    .unwrap_or_default()
                    .to_string_lossy()
                    .into_owned();
                let r = std::fs::read(f).map_err(|e| e.to_string()).and_then(|d| {
                    let stem = f.file_stem().unwrap_or_default().to_string_lossy();
                    let path = diff.as_ref().map(|d| d.join(format!("{stem}.png")));
                    std::panic::catch_unwind(|| score(&d, svg, path.as_deref(), below, profiles))
                        .unwrap_or_else(|_| Err("PANIC".to_string()))
                });
                (name, r)
            })
            .collect()
    });
    let mut lines = String::new();
    let mut png_rows = Vec::new();
    let mut svg_rows = Vec::new();
    let mut failures: Vec<(&str, &str)> = Vec::new();
    for (name, r) in &results {
        match r {
            Ok((a, b)) => {
                png_rows.push((*a, name.as_str()));
                if let Some(b) = b {
                    svg_rows.push((*b, name.as_str()));
                }
                lines.push_str(&format!(
                    "{a:.5} {} {name}\n",
                    b.map_or(String::new(), |b| format!("{b:.5}"))
                ));
            }
            Err(e) => {
                failures.push((name, e));
                lines.push_str(&format!("error {name}: {e}\n"));
            }
        }
    }
    if let Some(o) = out {
        std::fs::write(o, lines)?;
    }
    println!(
        "{}: {} files, {} failed, {:.1} s on {jobs} threads",
        dir.display(),
        files.len(),
        failures.len(),
        t.elapsed().as_secs_f64()
    );
    for (n, e) in failures.iter().take(20) {
        println!("  failed {n}: {e}");
    }
    summary("png", &png_rows);
    if svg {
        summary("svg through resvg", &svg_rows);
    }
    Ok(())
}
