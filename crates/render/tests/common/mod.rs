//! Shared by the render tests: benchmark cases with the true layout read from `truth.obj`.

#![allow(dead_code)]

use std::collections::HashMap;
use std::path::PathBuf;

use clipflip_clipart::{Clipart, ParseOptions};
use clipflip_extrude::{Layout, LayoutSource};
use clipflip_geom::P3;
use clipflip_model::{BuildOptions, Model};
use clipflip_render::Style;
use clipflip_structure::{Annotations, Structure};

pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

pub const CASES: [&str; 4] = [
    "kitchen_chair_front",
    "park_bench_front",
    "jet_top",
    "van_right",
];

pub struct Case {
    pub name: String,
    pub svg: Vec<u8>,
    pub clipart: Clipart,
    pub structure: Structure,
    pub model: Model,
    pub style: Style,
}

/// Vertices of every `o` of an OBJ.
pub fn obj_objects(text: &str) -> HashMap<String, Vec<P3>> {
    let mut verts: Vec<P3> = Vec::new();
    let mut objects: HashMap<String, Vec<P3>> = HashMap::new();
    let mut current = String::new();
    let mut used: HashMap<String, Vec<usize>> = HashMap::new();
    for line in text.lines() {
        let mut it = line.split_whitespace();
        match it.next() {
            Some("o") => current = it.collect::<Vec<_>>().join(" "),
            Some("v") => {
                let c: Vec<f64> = it.take(3).map(|t| t.parse().unwrap()).collect();
                verts.push(P3::new(c[0], c[1], c[2]));
            }
            Some("f") => {
                for t in it {
                    let i: usize = t.split('/').next().unwrap().parse().unwrap();
                    used.entry(current.clone()).or_default().push(i - 1);
                }
            }
            _ => {}
        }
    }
    for (name, idx) in used {
        objects.insert(name, idx.into_iter().map(|i| verts[i]).collect());
    }
    objects
}

/// A layout whose every instance spans exactly the truth's depth extent.
pub fn truth_layout(clipart: &Clipart, structure: &Structure, truth_obj: &str) -> Layout {
    let objects = obj_objects(truth_obj);
    let frame = structure.frame();
    Layout::placed(clipart, structure, "truth", LayoutSource::Locked, |k| {
        let pts = &objects[&structure.instances[k].id];
        let ws: Vec<f64> = pts.iter().map(|p| frame.to_view(*p).z).collect();
        let lo = ws.iter().cloned().fold(f64::INFINITY, f64::min);
        let hi = ws.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
        (0.5 * (lo + hi), hi - lo)
    })
}

pub fn load_case(name: &str) -> Case {
    let dir = root().join("fixtures/benchmark").join(name);
    let svg = std::fs::read(dir.join("clipart.svg")).unwrap();
    let clipart = Clipart::from_svg(&svg, &ParseOptions::default()).unwrap();
    let ann = std::fs::read_to_string(dir.join("annotations.json")).unwrap();
    let structure = Structure::resolve(&Annotations::from_json(&ann).unwrap(), &clipart).unwrap();
    let truth = std::fs::read_to_string(dir.join("truth.obj")).unwrap();
    let layout = truth_layout(&clipart, &structure, &truth);
    let model = Model::build(&clipart, &structure, &layout, &BuildOptions::default()).unwrap();
    let style = Style::from_clipart(&clipart, &structure, &model);
    Case {
        name: name.to_string(),
        svg,
        clipart,
        structure,
        model,
        style,
    }
}

/// A corpus clipart with default annotations and a layout of slabs: every part 10% of the
/// drawing thick, later parts in front.
pub fn load_corpus(rel: &str) -> Case {
    let svg = std::fs::read(root().join("fixtures/corpus").join(rel)).unwrap();
    let clipart = Clipart::from_svg(&svg, &ParseOptions::default()).unwrap();
    let structure = Structure::defaults(&clipart);
    let size = clipart.view_box.width().max(clipart.view_box.height());
    let n = structure.instances.len().max(1) as f64;
    let layout = Layout::placed(&clipart, &structure, "slabs", LayoutSource::Shape, |k| {
        (0.2 * size * (k as f64 / n - 0.5), 0.1 * size)
    });
    let model = Model::build(&clipart, &structure, &layout, &BuildOptions::default()).unwrap();
    let style = Style::from_clipart(&clipart, &structure, &model);
    Case {
        name: rel.replace(['/', '.'], "_"),
        svg,
        clipart,
        structure,
        model,
        style,
    }
}

/// The case rebuilt with every part in the profile the guide suggests for its outline
/// and its slab (`clipflip_guide::suggest_profile`), as `clipflip build` does by default.
pub fn with_suggested_profiles(case: &Case, layout: &Layout) -> Case {
    let profiles: Vec<clipflip_structure::Profile> = case
        .clipart
        .parts
        .iter()
        .enumerate()
        .map(|(pi, p)| {
            let s = &case.structure.parts[pi];
            let d = layout.instances.get(s.first_instance).map_or(0.0, |l| l.d);
            if s.copies == 0 {
                clipflip_structure::Profile::Flat
            } else {
                clipflip_guide::suggest_profile(&p.region, d).0
            }
        })
        .collect();
    let model = Model::build_profiled(
        &case.clipart,
        &case.structure,
        layout,
        &profiles,
        &BuildOptions::default(),
    )
    .unwrap();
    let style = Style::from_clipart(&case.clipart, &case.structure, &model);
    Case {
        name: format!("{}_profiled", case.name),
        svg: case.svg.clone(),
        clipart: case.clipart.clone(),
        structure: case.structure.clone(),
        model,
        style,
    }
}

/// The corpus case's slab layout (see [`load_corpus`]).
pub fn corpus_layout(case: &Case) -> Layout {
    let size = case
        .clipart
        .view_box
        .width()
        .max(case.clipart.view_box.height());
    let n = case.structure.instances.len().max(1) as f64;
    Layout::placed(
        &case.clipart,
        &case.structure,
        "slabs",
        LayoutSource::Shape,
        |k| (0.2 * size * (k as f64 / n - 0.5), 0.1 * size),
    )
}

/// Rasterises SVG text with resvg at `w × h` pixels (the SVG's own viewBox fitted).
pub fn resvg_render(svg: &[u8], w: u32, h: u32) -> tiny_skia::Pixmap {
    let tree = usvg::Tree::from_data(svg, &usvg::Options::default()).unwrap();
    let size = tree.size();
    let mut pixmap = tiny_skia::Pixmap::new(w, h).unwrap();
    let s = (w as f32 / size.width()).min(h as f32 / size.height());
    let dx = 0.5 * (w as f32 - size.width() * s);
    let dy = 0.5 * (h as f32 - size.height() * s);
    resvg::render(
        &tree,
        tiny_skia::Transform::from_row(s, 0.0, 0.0, s, dx, dy),
        &mut pixmap.as_mut(),
    );
    pixmap
}

/// The peer figure of a view's cost: resvg rendering a parsed clipart into `size × size`
/// pixels (scaled by its width, as the benches have always measured it).
pub fn resvg_peer(tree: &usvg::Tree, size: u32) -> tiny_skia::Pixmap {
    let mut p = tiny_skia::Pixmap::new(size, size).unwrap();
    let s = size as f32 / tree.size().width();
    resvg::render(
        tree,
        tiny_skia::Transform::from_scale(s, s),
        &mut p.as_mut(),
    );
    p
}

/// A pixmap encoded as the scaffolds' PNGs are (fast deflate, `Up` filter), so that the
/// peer's cost includes writing its PNG as a view's does (the bytes as they are: the
/// scaffolds' conversion to straight alpha is left out, a small part of their cost).
pub fn encode_like_scaffolds(p: &tiny_skia::Pixmap) -> Vec<u8> {
    let mut out = Vec::new();
    let mut enc = png::Encoder::new(&mut out, p.width(), p.height());
    enc.set_color(png::ColorType::Rgba);
    enc.set_depth(png::BitDepth::Eight);
    enc.set_compression(png::Compression::Fast);
    enc.set_filter(png::Filter::Up);
    let mut w = enc.write_header().unwrap();
    w.write_image_data(p.data()).unwrap();
    w.finish().unwrap();
    out
}

/// Fraction of covered pixels (alpha > 0 in either) whose premultiplied channels differ
/// by at most `tol` everywhere, and the count of covered pixels.
pub fn agreement(a: &tiny_skia::Pixmap, b: &tiny_skia::Pixmap, tol: u8) -> (f64, usize) {
    assert_eq!((a.width(), a.height()), (b.width(), b.height()));
    let (da, db) = (a.data(), b.data());
    let mut covered = 0usize;
    let mut agree = 0usize;
    for (p, q) in da.chunks_exact(4).zip(db.chunks_exact(4)) {
        if p[3] == 0 && q[3] == 0 {
            continue;
        }
        covered += 1;
        if p.iter().zip(q).all(|(x, y)| x.abs_diff(*y) <= tol) {
            agree += 1;
        }
    }
    (agree as f64 / covered.max(1) as f64, covered)
}

/// A picture of where two rasters disagree (red) over a faded copy of `a`.
pub fn diff_image(a: &tiny_skia::Pixmap, b: &tiny_skia::Pixmap, tol: u8) -> tiny_skia::Pixmap {
    let mut out = tiny_skia::Pixmap::new(a.width(), a.height()).unwrap();
    let d = out.data_mut();
    for (k, (p, q)) in a
        .data()
        .chunks_exact(4)
        .zip(b.data().chunks_exact(4))
        .enumerate()
    {
        let bad = p.iter().zip(q).any(|(x, y)| x.abs_diff(*y) > tol);
        let px = if bad {
            [255, 0, 0, 255]
        } else {
            [p[0] / 4 + 191, p[1] / 4 + 191, p[2] / 4 + 191, 255]
        };
        d[4 * k..4 * k + 4].copy_from_slice(&px);
    }
    out
}

/// Where test artefacts (diffs, actual images) go.
pub fn artefacts() -> PathBuf {
    let base = option_env!("CARGO_TARGET_TMPDIR").map_or_else(std::env::temp_dir, PathBuf::from);
    let dir = base.join("render");
    std::fs::create_dir_all(&dir).unwrap();
    dir
}
