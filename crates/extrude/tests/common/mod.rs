//! Test helpers: benchmark cases, truth, volume IoU of extrusions.
#![allow(dead_code)]

use std::path::{Path, PathBuf};

use clipflip_clipart::{Clipart, ParseOptions};
use clipflip_extrude::Layout;
use clipflip_geom::{Frame, Point, P3};
use clipflip_guide::{Guide, GuideFrame, GuideOptions, GuideSource};
use clipflip_structure::{Annotations, Structure};

pub fn fixtures() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures")
}

pub const CASES: [&str; 4] = [
    "kitchen_chair_front",
    "park_bench_front",
    "jet_top",
    "van_right",
];

pub struct Case {
    pub name: String,
    pub clipart: Clipart,
    pub structure: Structure,
    pub dir: PathBuf,
}

pub fn case(name: &str) -> Case {
    case_at(&fixtures().join("benchmark").join(name))
}

pub fn case_at(dir: &Path) -> Case {
    let dir = dir.to_path_buf();
    let name = dir.file_name().unwrap().to_string_lossy().into_owned();
    let svg = std::fs::read(dir.join("clipart.svg")).unwrap();
    let clipart = Clipart::from_svg(&svg, &ParseOptions::default()).unwrap();
    let ann = std::fs::read_to_string(dir.join("annotations.json")).unwrap();
    let structure = Structure::resolve(&Annotations::from_json(&ann).unwrap(), &clipart).unwrap();
    Case {
        name,
        clipart,
        structure,
        dir,
    }
}

impl Case {
    /// A guide file of the case (world frame).
    pub fn guide(&self, file: &str) -> Guide {
        let bytes = std::fs::read(self.dir.join(file)).unwrap();
        clipflip_guide::guide(
            &GuideSource::File {
                name: file,
                bytes: &bytes,
                format: None,
                frame: GuideFrame::World,
            },
            &self.clipart,
            &self.structure,
            &GuideOptions::default(),
        )
        .unwrap()
    }

    /// `(id, z, d)` of every truth object, in the view frame.
    pub fn truth(&self) -> Vec<(String, f64, f64)> {
        let text = std::fs::read_to_string(self.dir.join("truth.obj")).unwrap();
        let frame = self.structure.frame();
        let mut out: Vec<(String, f64, f64)> = Vec::new();
        let mut lo = f64::INFINITY;
        let mut hi = f64::NEG_INFINITY;
        let mut name: Option<String> = None;
        let flush = |name: &Option<String>, lo: f64, hi: f64, out: &mut Vec<_>| {
            if let Some(n) = name {
                out.push((n.clone(), 0.5 * (lo + hi), hi - lo));
            }
        };
        for line in text.lines() {
            let mut it = line.split_whitespace();
            match it.next() {
                Some("o") => {
                    flush(&name, lo, hi, &mut out);
                    name = it.next().map(str::to_string);
                    lo = f64::INFINITY;
                    hi = f64::NEG_INFINITY;
                }
                Some("v") => {
                    let v: Vec<f64> = it.take(3).map(|s| s.parse().unwrap()).collect();
                    let w = frame.to_view(P3::new(v[0], v[1], v[2])).z;
                    lo = lo.min(w);
                    hi = hi.max(w);
                }
                _ => {}
            }
        }
        flush(&name, lo, hi, &mut out);
        out
    }

    /// The truth as a layout-like list aligned with the structure's instances.
    pub fn truth_zd(&self) -> Vec<(f64, f64)> {
        let t = self.truth();
        self.structure
            .instances
            .iter()
            .map(|i| {
                let (_, z, d) = t
                    .iter()
                    .find(|(n, _, _)| *n == i.id)
                    .unwrap_or_else(|| panic!("{}: no truth object {}", self.name, i.id));
                (*z, *d)
            })
            .collect()
    }

    /// Volume IoU of two sets of extrusions (the instances' regions × `[z − d/2, z + d/2]`),
    /// after centring the reconstruction's depth extent on the truth's, by 40,000
    /// stratified samples in the bounding box of both.
    pub fn volume_iou(&self, a: &[(f64, f64)], truth: &[(f64, f64)]) -> f64 {
        let extent = |v: &[(f64, f64)]| {
            v.iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &(z, d)| {
                    (lo.min(z - 0.5 * d), hi.max(z + 0.5 * d))
                })
        };
        let (alo, ahi) = extent(a);
        let (tlo, thi) = extent(truth);
        let shift = 0.5 * (tlo + thi) - 0.5 * (alo + ahi);
        let a: Vec<(f64, f64)> = a.iter().map(|&(z, d)| (z + shift, d)).collect();
        let regions: Vec<&clipflip_geom::Region> = self
            .structure
            .instances
            .iter()
            .map(|i| &self.clipart.parts[i.part].region)
            .collect();
        let bb = regions
            .iter()
            .map(|r| r.bbox())
            .reduce(|x, y| x.union(y))
            .unwrap();
        let (wlo, whi) = (tlo.min(alo + shift), thi.max(ahi + shift));
        let inside = |v: &[(f64, f64)], p: Point, w: f64| {
            v.iter()
                .zip(&regions)
                .any(|(&(z, d), r)| (w - z).abs() <= 0.5 * d && r.contains(p))
        };
        let (mut inter, mut union) = (0usize, 0usize);
        let n = 34; // 34³ ≈ 40,000
        for i in 0..n {
            for j in 0..n {
                for k in 0..n {
                    let f = |t: usize| (t as f64 + 0.5) / n as f64;
                    let p = Point::new(bb.x0 + f(i) * bb.width(), bb.y0 + f(j) * bb.height());
                    let w = wlo + f(k) * (whi - wlo);
                    let (x, y) = (inside(&a, p, w), inside(truth, p, w));
                    inter += (x && y) as usize;
                    union += (x || y) as usize;
                }
            }
        }
        inter as f64 / union.max(1) as f64
    }
}

pub fn zd(layout: &Layout) -> Vec<(f64, f64)> {
    layout.instances.iter().map(|i| (i.z, i.d)).collect()
}

/// Every order pair holds: front face of the front instance ≥ the other's + margin.
pub fn check_order(layout: &Layout, structure: &Structure, margin: f64, what: &str) {
    for o in &structure.order {
        let (a, b) = (&layout.instances[o.front], &layout.instances[o.back]);
        assert!(
            a.front() >= b.front() + margin * (1.0 - 1e-6) - 1e-9,
            "{what}: {} (front {}) must be in front of {} (front {}) by {margin}",
            a.id,
            a.front(),
            b.id,
            b.front()
        );
    }
}

pub fn frame_of(s: &Structure) -> Frame {
    s.frame()
}
