//! Multi-view depth and normal maps in the format of Lun et al. 2017 ("3D Shape
//! Reconstruction from Sketches via Multi-view Convolutional Networks", the SketchModeling
//! code), fused into an oriented point cloud.
//!
//! # Conventions (those of the SketchModeling fusion code, stated here in full)
//! - **Files.** One 16-bit RGBA PNG per view. Each channel value `c` decodes as
//!   `c / 32768 − 1`: RGB is the unit normal in the camera frame, A the depth. A pixel
//!   is background when its depth is ≥ 0.9 (the clear value is 1) or its normal's
//!   length is 0 or above 1.5; otherwise the normal is normalised.
//! - **Cameras.** `view.off` is an OFF file whose vertices are the camera positions `E`
//!   (faces, if any, are ignored); map `k` belongs to vertex `k`. Every camera is
//!   orthographic and looks at the origin: `L = −E/|E|`, up hint `U = +Y` (or `−Z` when
//!   `L` is parallel to `Y`), right `S = L × U` normalised, true up `S × L`. The camera
//!   frame has axes `(S, up, −L)` (OpenGL `gluLookAt`).
//! - **Projection.** `glOrtho` with `l = b = −r`, `r = t = r` ([`MapOptions::view_radius`],
//!   2.5), near 0.1 and far `2r` (5.0): a camera-frame point `(x, y, z)` (z < 0 in front)
//!   has NDC `(x/r, y/r, −(2z + far + near)/(far − near))`, and the depth stored is that
//!   NDC z, in `[−1, 1]`.
//! - **Image axes.** NDC x ∈ [−1, 1) maps to columns 0…W left to right and NDC y ∈ [1, −1)
//!   to rows 0…H top to bottom, pixel centres at half-integers: `col = (x + 1)·W/2 − 0.5`,
//!   `row = (1 − y)·H/2 − 0.5` (the PNG's first row is the top of the image).
//! - **Object frame.** The fused points are in the frame the cameras are given in, taken
//!   as the world frame of DESIGN.md (+Y up); the network's units are not the clipart's,
//!   so maps are normally used with [`GuideFrame::Fit`](crate::GuideFrame::Fit).
//!
//! Views overlap, so the fused cloud is thinned to one point per cube of the pixel size
//! (`2r / W`), which also evens the sample density between faces seen by many views and
//! faces seen by few. [`render_map`] is the inverse (a z-buffer rasteriser), used by the
//! tests and handy to make maps from any mesh.

use std::collections::HashMap;
use std::io::Cursor;

use clipflip_geom::{P3, V3};

use crate::mesh::{Mesh, PointCloud};
use crate::Error;

/// Constants of the map format.
#[derive(Clone, Debug, PartialEq)]
pub struct MapOptions {
    /// Half the side of the orthographic view volume (SketchModeling's `VIEW_RADIUS`).
    /// Default 2.5.
    pub view_radius: f64,
    /// Near plane distance. Default 0.1.
    pub near: f64,
    /// Far plane distance. Default 5.0 (`2 · view_radius`).
    pub far: f64,
    /// Depths at or above this are background. Default 0.9.
    pub depth_cutoff: f64,
    /// Normals longer than this are background. Default 1.5.
    pub max_normal_length: f64,
    /// Keep one point per cube of the pixel size. Default true.
    pub thin: bool,
}

impl Default for MapOptions {
    fn default() -> Self {
        MapOptions {
            view_radius: 2.5,
            near: 0.1,
            far: 5.0,
            depth_cutoff: 0.9,
            max_normal_length: 1.5,
            thin: true,
        }
    }
}

/// An orthographic camera looking at the origin.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    pub eye: P3,
    /// Image right.
    pub right: V3,
    /// Image up.
    pub up: V3,
    /// Towards the camera (`−L`).
    pub back: V3,
}

impl Camera {
    /// The camera at `eye` looking at the origin, with the up rule of the format.
    pub fn looking_at_origin(eye: P3) -> Option<Camera> {
        let l = -eye.coords;
        if !(l.norm() > 0.0 && l.iter().all(|c| c.is_finite())) {
            return None;
        }
        let l = l.normalize();
        let mut s = l.cross(&V3::y());
        if s.norm() < 1e-12 {
            s = l.cross(&V3::new(0.0, 0.0, -1.0));
        }
        let s = s.normalize();
        let up = s.cross(&l);
        Some(Camera {
            eye,
            right: s,
            up,
            back: -l,
        })
    }

    fn camera_coords(&self, p: P3) -> V3 {
        let d = p - self.eye;
        V3::new(d.dot(&self.right), d.dot(&self.up), d.dot(&self.back))
    }

    fn world_point(&self, c: V3) -> P3 {
        self.eye + self.right * c.x + self.up * c.y + self.back * c.z
    }
}

/// The camera positions of a `view.off`.
pub fn parse_views(name: &str, bytes: &[u8]) -> Result<Vec<P3>, Error> {
    let err = |message: String| Error::Views {
        name: name.to_string(),
        message,
    };
    let text = std::str::from_utf8(bytes).map_err(|e| err(format!("not UTF-8 text: {e}")))?;
    let (verts, _) = crate::format::parse_off(text).map_err(err)?;
    if verts.is_empty() {
        return Err(err("no camera positions".into()));
    }
    for (i, v) in verts.iter().enumerate() {
        if Camera::looking_at_origin(*v).is_none() {
            return Err(err(format!("camera {i} is at the origin or not finite")));
        }
    }
    Ok(verts)
}

/// A decoded map: `width × height` pixels of `[nx, ny, nz, depth]`, decoded values.
#[derive(Clone, Debug, PartialEq)]
pub struct Map {
    pub width: usize,
    pub height: usize,
    pub pixels: Vec<[f64; 4]>,
}

/// Decodes a 16-bit RGBA PNG map.
pub fn decode_map(name: &str, bytes: &[u8]) -> Result<Map, Error> {
    let err = |message: String| Error::Map {
        name: name.to_string(),
        message,
    };
    let decoder = png::Decoder::new(Cursor::new(bytes));
    let mut reader = decoder
        .read_info()
        .map_err(|e| err(format!("not a PNG: {e}")))?;
    let info = reader.info();
    if info.bit_depth != png::BitDepth::Sixteen || info.color_type != png::ColorType::Rgba {
        return Err(err(format!(
            "is {:?} {}-bit, expected 16-bit RGBA",
            info.color_type, info.bit_depth as u8
        )));
    }
    let (width, height) = (info.width as usize, info.height as usize);
    let size = reader
        .output_buffer_size()
        .ok_or_else(|| err("image too large".into()))?;
    let mut buf = vec![0u8; size];
    let frame = reader
        .next_frame(&mut buf)
        .map_err(|e| err(format!("cannot decode: {e}")))?;
    let line = frame.line_size;
    let mut pixels = Vec::with_capacity(width * height);
    for row in 0..height {
        let l = &buf[row * line..row * line + width * 8];
        for px in l.chunks_exact(8) {
            let c =
                |k: usize| u16::from_be_bytes([px[2 * k], px[2 * k + 1]]) as f64 / 32768.0 - 1.0;
            pixels.push([c(0), c(1), c(2), c(3)]);
        }
    }
    Ok(Map {
        width,
        height,
        pixels,
    })
}

/// The last run of digits in a file name (`"x-dn14--11.png"` → 11).
fn trailing_number(name: &str) -> Option<usize> {
    let stem = name.rsplit_once('.').map_or(name, |(s, _)| s);
    let digits: String = stem
        .chars()
        .rev()
        .skip_while(|c| !c.is_ascii_digit())
        .take_while(|c| c.is_ascii_digit())
        .collect();
    digits.chars().rev().collect::<String>().parse().ok()
}

/// Fuses maps into oriented points in the cameras' frame.
///
/// Maps are matched to the cameras of `views` by the last number in their file name
/// (`…--3.png` is camera 3) when every name has a distinct one, else by their order in
/// the list. Errors name the map or the views file at fault.
pub fn fuse(
    maps: &[(String, Vec<u8>)],
    views: &[u8],
    opts: &MapOptions,
) -> Result<PointCloud, Error> {
    let eyes = parse_views("view.off", views)?;
    if maps.is_empty() {
        return Err(Error::Map {
            name: "(none)".into(),
            message: "no maps given".into(),
        });
    }
    let numbers: Vec<Option<usize>> = maps.iter().map(|(n, _)| trailing_number(n)).collect();
    let mut distinct: Vec<usize> = numbers.iter().flatten().copied().collect();
    distinct.sort_unstable();
    distinct.dedup();
    let by_number = distinct.len() == maps.len();
    let mut points = Vec::new();
    let mut normals = Vec::new();
    let mut size: Option<(usize, usize)> = None;
    for (k, (name, bytes)) in maps.iter().enumerate() {
        let view = if by_number {
            numbers[k].unwrap_or(k)
        } else {
            k
        };
        let Some(&eye) = eyes.get(view) else {
            return Err(Error::Map {
                name: name.clone(),
                message: format!("is view {view}, but view.off has {} cameras", eyes.len()),
            });
        };
        let map = decode_map(name, bytes)?;
        if let Some(s) = size {
            if s != (map.width, map.height) {
                return Err(Error::Map {
                    name: name.clone(),
                    message: format!(
                        "is {}×{}, the other maps {}×{}",
                        map.width, map.height, s.0, s.1
                    ),
                });
            }
        }
        size = Some((map.width, map.height));
        let camera = Camera::looking_at_origin(eye).expect("checked by parse_views");
        back_project(&map, &camera, opts, &mut points, &mut normals);
    }
    let (w, _) = size.unwrap_or((1, 1));
    if opts.thin {
        let cell = 2.0 * opts.view_radius / w as f64;
        thin(&mut points, &mut normals, cell);
    }
    Ok(PointCloud {
        points,
        normals: Some(normals),
    })
}

fn back_project(
    map: &Map,
    camera: &Camera,
    opts: &MapOptions,
    points: &mut Vec<P3>,
    normals: &mut Vec<V3>,
) {
    let (w, h) = (map.width as f64, map.height as f64);
    let r = opts.view_radius;
    for row in 0..map.height {
        for col in 0..map.width {
            let [nx, ny, nz, d] = map.pixels[row * map.width + col];
            let n = V3::new(nx, ny, nz);
            let len = n.norm();
            if d >= opts.depth_cutoff || len == 0.0 || len > opts.max_normal_length {
                continue;
            }
            let x = (col as f64 + 0.5 - w / 2.0) / (w / 2.0);
            let y = (h / 2.0 - 0.5 - row as f64) / (h / 2.0);
            let z = -(d * (opts.far - opts.near) + (opts.far + opts.near)) / 2.0;
            points.push(camera.world_point(V3::new(x * r, y * r, z)));
            let n = n / len;
            normals.push(camera.right * n.x + camera.up * n.y + camera.back * n.z);
        }
    }
}

/// Keeps the first point in each cube of side `cell` (deterministic: input order).
fn thin(points: &mut Vec<P3>, normals: &mut Vec<V3>, cell: f64) {
    let mut seen: HashMap<(i64, i64, i64), ()> = HashMap::with_capacity(points.len());
    let mut keep = Vec::with_capacity(points.len());
    for p in points.iter() {
        let key = (
            (p.x / cell).floor() as i64,
            (p.y / cell).floor() as i64,
            (p.z / cell).floor() as i64,
        );
        keep.push(seen.insert(key, ()).is_none());
    }
    let mut k = 0;
    points.retain(|_| {
        k += 1;
        keep[k - 1]
    });
    let mut k = 0;
    normals.retain(|_| {
        k += 1;
        keep[k - 1]
    });
}

/// Renders `mesh` (in the cameras' frame) as a `size × size` map PNG from the camera at
/// `eye`, in the format above: the inverse of [`fuse`] for one view.
pub fn render_map(mesh: &Mesh, eye: P3, size: usize, opts: &MapOptions) -> Vec<u8> {
    let camera = Camera::looking_at_origin(eye).expect("a camera away from the origin");
    let n = size as f64;
    let r = opts.view_radius;
    let mut depth = vec![f64::INFINITY; size * size];
    let mut normal = vec![V3::zeros(); size * size];
    for t in 0..mesh.triangles.len() {
        let tri = mesh.triangle(t);
        let cross = mesh.face_cross(t);
        if cross.norm() == 0.0 {
            continue;
        }
        let mut nc =
            camera.camera_coords(P3::from(cross.normalize())) - camera.camera_coords(P3::origin());
        if nc.z < 0.0 {
            nc = -nc;
        }
        // Pixel coordinates (col, row) and NDC depth of each corner.
        let q: Vec<(f64, f64, f64)> = tri
            .iter()
            .map(|&p| {
                let c = camera.camera_coords(p);
                let (x, y) = (c.x / r, c.y / r);
                let z = -(2.0 * c.z + opts.far + opts.near) / (opts.far - opts.near);
                ((x + 1.0) * n / 2.0 - 0.5, (1.0 - y) * n / 2.0 - 0.5, z)
            })
            .collect();
        // The first pixel centre at or after the smallest coordinate (clamped to 0) and
        // the last at or before the largest, along one axis.
        let span = |axis: fn(&(f64, f64, f64)) -> f64| {
            let lo = q.iter().map(axis).fold(f64::INFINITY, f64::min);
            let hi = q.iter().map(axis).fold(f64::NEG_INFINITY, f64::max);
            (lo.ceil().max(0.0) as usize, hi.floor())
        };
        let (c0, c1) = span(|v| v.0);
        let (r0, r1) = span(|v| v.1);
        if c1 < 0.0 || r1 < 0.0 {
            continue;
        }
        let (c1, r1) = ((c1 as usize).min(size - 1), (r1 as usize).min(size - 1));
        let area = (q[1].0 - q[0].0) * (q[2].1 - q[0].1) - (q[2].0 - q[0].0) * (q[1].1 - q[0].1);
        if area.abs() < 1e-12 {
            continue;
        }
        for row in r0..=r1 {
            for col in c0..=c1 {
                let (px, py) = (col as f64, row as f64);
                let e = |a: (f64, f64, f64), b: (f64, f64, f64)| {
                    ((b.0 - a.0) * (py - a.1) - (px - a.0) * (b.1 - a.1)) / area
                };
                let (l0, l1, l2) = (e(q[1], q[2]), e(q[2], q[0]), e(q[0], q[1]));
                if l0 < 0.0 || l1 < 0.0 || l2 < 0.0 {
                    continue;
                }
                let z = l0 * q[0].2 + l1 * q[1].2 + l2 * q[2].2;
                let k = row * size + col;
                if z < depth[k] && z > -1.0 && z < 1.0 {
                    depth[k] = z;
                    normal[k] = nc;
                }
            }
        }
    }
    let enc = |v: f64| (((v + 1.0) * 32768.0).round().clamp(0.0, 65535.0)) as u16;
    let mut data = Vec::with_capacity(size * size * 8);
    for k in 0..size * size {
        let px = if depth[k].is_finite() {
            [
                enc(normal[k].x),
                enc(normal[k].y),
                enc(normal[k].z),
                enc(depth[k]),
            ]
        } else {
            [u16::MAX; 4]
        };
        for c in px {
            data.extend(c.to_be_bytes());
        }
    }
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, size as u32, size as u32);
        enc.set_color(png::ColorType::Rgba);
        enc.set_depth(png::BitDepth::Sixteen);
        let mut w = enc.write_header().expect("writing to memory");
        w.write_image_data(&data).expect("writing to memory");
    }
    out
}
