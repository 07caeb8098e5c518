//! Stage 6 of ClipFlip: the visual scaffold, the model rendered in the clipart's style.
//!
//! - [`Camera`]: orthographic cameras of DESIGN.md §6 (the canonical views, `upper45`,
//!   any azimuth/elevation) and the clipart's own camera ([`Camera::input`]), which is
//!   framed exactly like the clipart so the scaffold overlays it 1:1.
//! - [`Style`]: what the scaffold takes from the clipart: each part's outline stroke, the
//!   clipart's style strokes as painted (drawn in the input view, where the model's
//!   visible edges are the clipart's own boundaries), and the shading parts, laid back
//!   onto the caps they sit on.
//! - [`render`]: the [`Scaffold`], as SVG with exact visibility (every face clipped by the
//!   half-planes where other faces are in front, see the `visibility` module) and as PNG,
//!   by default those same visible regions filled with analytic anti-aliasing
//!   ([`Raster::Vector`]), or from an independent supersampled z-buffer
//!   ([`Raster::ZBuffer`]). Both draw caps facing the input viewer in the part's fill
//!   exactly and faces turned away in the model's darker flat tones.
//! - [`steps`]: the instances back to front, one drawing step each, and [`render_step`]
//!   for a step view.

mod camera;
mod convex;
mod coverage;
mod drawing;
mod error;
mod fill;
mod grid;
mod raster;
mod scene;
mod simplify;
mod style;
mod svg;
mod visibility;

pub use camera::Camera;
pub use error::Error;
pub use scene::Viewport;
pub use style::{Decal, Raster, RenderOptions, StrokeShape, Style, HIGHLIGHT};
pub use tiny_skia::Pixmap;

use clipflip_model::Model;
use drawing::Drawing;
use scene::Scene;

/// One view of the model, as vector and raster.
#[derive(Clone, Debug, PartialEq)]
pub struct Scaffold {
    /// The camera's name (`front`, `upper45`, …).
    pub view: String,
    pub svg: String,
    pub png: Vec<u8>,
}

/// The viewport a render of `model` from `camera` uses (see [`RenderOptions::margin`]).
pub fn viewport(model: &Model, camera: &Camera, options: &RenderOptions) -> Viewport {
    Scene::viewport(model, camera, options)
}

/// The scaffold of one view: SVG and PNG (`options.size` pixels on the longer side).
pub fn render(
    model: &Model,
    style: &Style,
    camera: &Camera,
    options: &RenderOptions,
) -> Result<Scaffold, Error> {
    let scene = scene_for(model, style, camera, options);
    let drawing = Drawing::new(model, &scene, &order(model, camera), true);
    let svg = svg::write_svg(model, &scene, &drawing, &title(camera));
    let (pw, ph) = raster::raster_size(&scene.viewport, options.size.max(1));
    let png = match options.raster {
        Raster::Vector => fill::fill_png(&drawing, &scene, pw, ph)?,
        Raster::ZBuffer => encode(pixmap_of(model, &scene, options, camera))?,
    };
    Ok(Scaffold {
        view: camera.name.clone(),
        svg,
        png,
    })
}

/// The SVG scaffold alone.
pub fn render_svg(
    model: &Model,
    style: &Style,
    camera: &Camera,
    options: &RenderOptions,
) -> String {
    let scene = scene_for(model, style, camera, options);
    let drawing = Drawing::new(model, &scene, &order(model, camera), true);
    svg::write_svg(model, &scene, &drawing, &title(camera))
}

/// The raster scaffold alone, as a premultiplied pixmap (made as `options.raster` says).
pub fn render_pixmap(
    model: &Model,
    style: &Style,
    camera: &Camera,
    options: &RenderOptions,
) -> Pixmap {
    let scene = scene_for(model, style, camera, options);
    pixmap_of(model, &scene, options, camera)
}

/// The raster scaffold alone, as PNG bytes.
pub fn render_png(
    model: &Model,
    style: &Style,
    camera: &Camera,
    options: &RenderOptions,
) -> Result<Vec<u8>, Error> {
    encode(render_pixmap(model, style, camera, options))
}

/// The drawing steps from `camera`: model instance indices back to front (farthest mean
/// depth first, ties in paint order), one instance per step.
pub fn steps(model: &Model, camera: &Camera) -> Vec<Vec<usize>> {
    order(model, camera).into_iter().map(|i| vec![i]).collect()
}

/// The SVG of step `k` of [`steps`]: the whole scaffold with the step's instances tinted
/// and outlined in red ([`HIGHLIGHT`]). `None` when there is no step `k`.
pub fn render_step(
    model: &Model,
    style: &Style,
    camera: &Camera,
    options: &RenderOptions,
    k: usize,
) -> Option<String> {
    let step = steps(model, camera).into_iter().nth(k)?;
    let options = RenderOptions {
        highlight: step,
        ..options.clone()
    };
    Some(render_svg(model, style, camera, &options))
}

fn title(camera: &Camera) -> String {
    format!("ClipFlip scaffold, {} view", camera.name)
}

fn scene_for(model: &Model, style: &Style, camera: &Camera, options: &RenderOptions) -> Scene {
    let vp = Scene::viewport(model, camera, options);
    Scene::new(model, style, camera, vp, options)
}

fn pixmap_of(model: &Model, scene: &Scene, options: &RenderOptions, camera: &Camera) -> Pixmap {
    let (pw, ph) = raster::raster_size(&scene.viewport, options.size.max(1));
    match options.raster {
        Raster::Vector => {
            let drawing = Drawing::new(model, scene, &order(model, camera), false);
            fill::fill_pixmap(&drawing, scene, pw, ph)
        }
        Raster::ZBuffer => raster::render_pixmap(scene, options, &order(model, camera), pw, ph),
    }
}

/// A premultiplied pixmap as PNG.
fn encode(p: Pixmap) -> Result<Vec<u8>, Error> {
    let (width, height) = (p.width(), p.height());
    encode_rgba(width, height, &fill::straight(p))
}

/// A PNG encoder for straight-alpha RGBA8, with fast deflate and the `Up` filter on every
/// row: flat-colour scaffolds compress well even so (as well as with adaptive filtering,
/// which tries every filter on every row and costs three times as much), and the default
/// level costs more than the render itself.
fn png_encoder(out: &mut Vec<u8>, width: u32, height: u32) -> png::Encoder<'_, &mut Vec<u8>> {
    let mut enc = png::Encoder::new(out, width, height);
    enc.set_color(png::ColorType::Rgba);
    enc.set_depth(png::BitDepth::Eight);
    enc.set_compression(png::Compression::Fast);
    enc.set_filter(png::Filter::Up);
    enc
}

fn png_error(e: png::EncodingError) -> Error {
    Error::Png(e.to_string())
}

/// PNG of straight-alpha RGBA8 bytes.
fn encode_rgba(width: u32, height: u32, data: &[u8]) -> Result<Vec<u8>, Error> {
    let mut out = Vec::new();
    let mut w = png_encoder(&mut out, width, height)
        .write_header()
        .map_err(png_error)?;
    w.write_image_data(data).map_err(png_error)?;
    w.finish().map_err(png_error)?;
    Ok(out)
}

/// PNG of straight-alpha RGBA8 rows that `fill` hands, top to bottom, to the function it
/// is given, whole rows at a time: the image is encoded as it is made, never held whole.
fn encode_rows(
    width: u32,
    height: u32,
    fill: impl FnOnce(&mut dyn FnMut(&[u8]) -> std::io::Result<()>) -> std::io::Result<()>,
) -> Result<Vec<u8>, Error> {
    use std::io::Write;
    let mut out = Vec::new();
    let mut w = png_encoder(&mut out, width, height)
        .write_header()
        .map_err(png_error)?;
    // IDAT chunks of 64 kB: few chunk headers, and a small buffer.
    let mut stream = w.stream_writer_with_size(1 << 16).map_err(png_error)?;
    fill(&mut |rows| stream.write_all(rows)).map_err(|e| Error::Png(e.to_string()))?;
    stream.finish().map_err(png_error)?;
    w.finish().map_err(png_error)?;
    Ok(out)
}

fn order(model: &Model, camera: &Camera) -> Vec<usize> {
    let depth: Vec<f64> = model
        .instances
        .iter()
        .map(|m| {
            let n = m.mesh.positions.len().max(1) as f64;
            m.mesh
                .positions
                .iter()
                .map(|p| camera.project(p).2)
                .sum::<f64>()
                / n
        })
        .collect();
    let mut idx: Vec<usize> = (0..model.instances.len()).collect();
    idx.sort_by(|&a, &b| {
        depth[a]
            .total_cmp(&depth[b])
            .then(model.instances[a].part.cmp(&model.instances[b].part))
    });
    idx
}

#[cfg(test)]
mod tests {
    /// A PNG encoded as its rows come is the PNG of the whole image: same size, same
    /// pixels, whatever the bands handed to it.
    #[test]
    fn streamed_png_is_the_whole_png() {
        let (w, h) = (37u32, 70u32);
        let data: Vec<u8> = (0..w * h * 4).map(|i| (i * 7 % 251) as u8).collect();
        let whole = super::encode_rgba(w, h, &data).unwrap();
        let streamed = super::encode_rows(w, h, |rows| {
            // Bands of 32 rows and a last of 6, as the fill hands them.
            for band in data.chunks(32 * w as usize * 4) {
                rows(band)?;
            }
            Ok(())
        })
        .unwrap();
        let decode = |png: &[u8]| {
            let mut reader = png::Decoder::new(std::io::Cursor::new(png))
                .read_info()
                .unwrap();
            let mut out = vec![0; reader.output_buffer_size().unwrap()];
            let info = reader.next_frame(&mut out).unwrap();
            (info.width, info.height, out)
        };
        assert_eq!(decode(&streamed), decode(&whole));
        assert_eq!(decode(&streamed), (w, h, data));
    }
}
