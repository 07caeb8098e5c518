use std::time::{Duration, Instant};

use clipflip_clipart::{Clipart, ParseOptions};
use clipflip_extrude::Layout;
use clipflip_geom::View;
use clipflip_guide::{Guide, GuideSample, GuideSource, Shape, Silhouette};
use clipflip_model::Model;
use clipflip_render::{Camera, RenderOptions, Scaffold, Style};
use clipflip_structure::{Annotations, Role, Structure};
use rayon::prelude::*;

use crate::{BuildOptions, Error, GuideInput, DEFAULT_VIEWS};

/// One output file: its name inside the output folder, and its bytes.
#[derive(Clone, Debug, PartialEq)]
pub struct Output {
    pub name: String,
    pub bytes: Vec<u8>,
}

/// Wall-clock time of each stage of the last (re)build.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Timings {
    pub clipart: Duration,
    pub structure: Duration,
    pub guide: Duration,
    pub solve: Duration,
    pub model: Duration,
}

/// What the silhouette mask and the file guide's framing depend on.
#[derive(Clone, Debug, PartialEq)]
struct SilhouetteKey {
    view: View,
    roll: u64,
    geometry: Vec<usize>,
}

impl SilhouetteKey {
    fn of(structure: &Structure) -> SilhouetteKey {
        SilhouetteKey {
            view: structure.view,
            roll: structure.roll.to_bits(),
            geometry: structure
                .parts
                .iter()
                .enumerate()
                .filter(|(_, p)| p.role == Role::Geometry)
                .map(|(i, _)| i)
                .collect(),
        }
    }
}

/// The guide source, kept parsed between solves.
#[derive(Clone, Debug)]
enum GuideCache {
    Builtin,
    /// A parsed file or fused maps, and the guide last made from it.
    Shape {
        shape: Shape,
        frame: clipflip_guide::GuideFrame,
        last: Option<(SilhouetteKey, Guide)>,
    },
    Samples(Guide),
    /// No guide: the layout was given.
    None,
}

/// A clipart taken through every stage, in memory.
///
/// Holds the parsed clipart, the resolved structure, the guide, the layout, the model and
/// the render style. [`Project::annotate`] re-resolves the structure and re-solves,
/// reusing the parsed clipart and, while the input view, roll and set of geometry parts
/// stay the same, the guide samples of a guide file (the builtin guide depends on the
/// whole structure and is remade, which is cheap).
#[derive(Clone, Debug)]
pub struct Project {
    options: BuildOptions,
    clipart: Clipart,
    structure: Structure,
    guide_cache: GuideCache,
    guide: Guide,
    layout: Layout,
    model: Model,
    style: Style,
    timings: Timings,
}

impl Project {
    /// Parses the clipart and the annotations (`None`: all defaults), makes the guide,
    /// solves the layout and builds the model.
    pub fn open(
        svg: &[u8],
        annotations: Option<&str>,
        guide: GuideInput,
        options: &BuildOptions,
    ) -> Result<Project, Error> {
        let t = Instant::now();
        let clipart = Clipart::from_svg(svg, &ParseOptions::default())?;
        let t_clipart = t.elapsed();
        let t = Instant::now();
        let structure = resolve(annotations, &clipart)?;
        let t_structure = t.elapsed();
        let t = Instant::now();
        let guide_cache = match guide {
            GuideInput::Builtin => GuideCache::Builtin,
            GuideInput::Samples(g) => GuideCache::Samples(g),
            GuideInput::File { name, bytes, frame } => GuideCache::Shape {
                shape: clipflip_guide::format::read_shape(&name, &bytes, None)?,
                frame,
                last: None,
            },
            GuideInput::Maps { maps, views, frame } => {
                let cloud = clipflip_guide::maps::fuse(
                    &maps,
                    &views,
                    &clipflip_guide::maps::MapOptions::default(),
                )?;
                GuideCache::Shape {
                    shape: Shape::Points(cloud),
                    frame,
                    last: None,
                }
            }
        };
        let mut project = Project {
            options: options.clone(),
            clipart,
            structure,
            guide_cache,
            guide: Guide::default(),
            layout: placeholder_layout(),
            model: Model::empty(),
            style: Style::default(),
            timings: Timings::default(),
        };
        project.timings.guide = t.elapsed();
        project.rebuild()?;
        project.timings.clipart = t_clipart;
        project.timings.structure = t_structure;
        Ok(project)
    }

    /// A project from a layout given as is (a saved `layout.json`, or `z`/`d` set by
    /// hand): no guide, no solve.
    pub fn with_layout(
        svg: &[u8],
        annotations: Option<&str>,
        layout: Layout,
        options: &BuildOptions,
    ) -> Result<Project, Error> {
        let clipart = Clipart::from_svg(svg, &ParseOptions::default())?;
        let structure = resolve(annotations, &clipart)?;
        let model = Model::build(&clipart, &structure, &layout, &options.model)?;
        let style = Style::from_clipart(&clipart, &structure, &model);
        Ok(Project {
            options: options.clone(),
            clipart,
            structure,
            guide_cache: GuideCache::None,
            guide: Guide::default(),
            layout,
            model,
            style,
            timings: Timings::default(),
        })
    }

    /// New annotations (`None`: all defaults): the structure is resolved again and the
    /// layout re-solved and the model rebuilt. On error the project is unchanged.
    pub fn annotate(&mut self, annotations: Option<&str>) -> Result<(), Error> {
        let t = Instant::now();
        let structure = resolve(annotations, &self.clipart)?;
        let t_structure = t.elapsed();
        let mut next = self.clone();
        next.structure = structure;
        next.timings.guide = Duration::ZERO;
        next.rebuild()?;
        next.timings.structure = t_structure;
        next.timings.clipart = Duration::ZERO;
        *self = next;
        Ok(())
    }

    /// Replaces the layout (the user set `z`/`d` by hand) and rebuilds the model.
    pub fn set_layout(&mut self, layout: Layout) -> Result<(), Error> {
        let model = Model::build(&self.clipart, &self.structure, &layout, &self.options.model)?;
        self.style = Style::from_clipart(&self.clipart, &self.structure, &model);
        self.model = model;
        self.layout = layout;
        Ok(())
    }

    /// Guide (unless reusable), solve, model, style.
    fn rebuild(&mut self) -> Result<(), Error> {
        let t = Instant::now();
        let guide = self.make_guide()?;
        self.timings.guide += t.elapsed();
        if let Some(guide) = guide {
            let t = Instant::now();
            let mut solve = self.options.solve;
            if self.guide_is_point_cloud() {
                // Denoised once in `make_guide`, and kept for every re-solve.
                solve.denoise = None;
            }
            let layout = clipflip_extrude::solve(&self.clipart, &self.structure, &guide, &solve)?;
            self.timings.solve = t.elapsed();
            self.guide = guide;
            self.layout = layout;
        }
        let t = Instant::now();
        self.model = Model::build(
            &self.clipart,
            &self.structure,
            &self.layout,
            &self.options.model,
        )?;
        self.style = Style::from_clipart(&self.clipart, &self.structure, &self.model);
        self.timings.model = t.elapsed();
        Ok(())
    }

    /// The guide is a point cloud (a file without faces, fused maps), whose jitter and
    /// outliers are smoothed out once when the guide is made (with
    /// [`SolveOptions::denoise`](clipflip_extrude::SolveOptions::denoise), default
    /// [`DenoiseOptions::default`](clipflip_extrude::denoise::DenoiseOptions)), so that
    /// re-solves after an annotation reuse the cleaned samples; exactly sampled meshes and
    /// the builtin guide are used as they are.
    fn guide_is_point_cloud(&self) -> bool {
        matches!(
            self.guide_cache,
            GuideCache::Shape {
                shape: Shape::Points(_),
                ..
            }
        )
    }

    /// The guide for the current structure; `None` when the project has none (a given
    /// layout).
    fn make_guide(&mut self) -> Result<Option<Guide>, Error> {
        let (clipart, structure, opts) = (&self.clipart, &self.structure, &self.options);
        match &mut self.guide_cache {
            GuideCache::None => Ok(None),
            GuideCache::Builtin => Ok(Some(clipflip_guide::guide(
                &GuideSource::Builtin(opts.builtin.clone()),
                clipart,
                structure,
                &opts.guide,
            )?)),
            GuideCache::Samples(g) => Ok(Some(g.clone())),
            GuideCache::Shape { shape, frame, last } => {
                let key = SilhouetteKey::of(structure);
                if let Some((k, g)) = last {
                    if *k == key {
                        return Ok(Some(g.clone()));
                    }
                }
                let silhouette = Silhouette::new(clipart, structure);
                if silhouette.is_empty() {
                    return Err(clipflip_guide::Error::NoSilhouette.into());
                }
                let samples = clipflip_guide::shape_samples(
                    shape.clone(),
                    &structure.frame(),
                    *frame,
                    &silhouette,
                    &opts.guide,
                );
                let tolerance = opts.guide.mask.then_some(opts.guide.mask_tolerance);
                let mut g = clipflip_guide::mask(samples, &silhouette, tolerance)?;
                if matches!(shape, Shape::Points(_)) {
                    let o = opts.solve.denoise.unwrap_or_default();
                    if o.passes > 0 {
                        let size = clipflip_extrude::drawing_size(clipart, structure);
                        g.samples = clipflip_extrude::denoise::denoise(&g.samples, &o, size);
                    }
                }
                *last = Some((key, g.clone()));
                Ok(Some(g))
            }
        }
    }

    pub fn options(&self) -> &BuildOptions {
        &self.options
    }
    pub fn clipart(&self) -> &Clipart {
        &self.clipart
    }
    pub fn structure(&self) -> &Structure {
        &self.structure
    }
    /// The guide samples the layout was solved from (empty for a given layout).
    pub fn guide(&self) -> &Guide {
        &self.guide
    }
    pub fn layout(&self) -> &Layout {
        &self.layout
    }
    pub fn model(&self) -> &Model {
        &self.model
    }
    pub fn style(&self) -> &Style {
        &self.style
    }
    /// How long each stage of the last build or re-solve took.
    pub fn timings(&self) -> Timings {
        self.timings
    }

    /// The camera of a view name for this clipart: the clipart's own camera (framed like
    /// it) when the name is its input view, else [`Camera::named`].
    pub fn camera(&self, name: &str) -> Result<Camera, Error> {
        Ok(Camera::for_clipart(name, &self.model.frame)?)
    }

    /// The input camera, then every target view of the options (deduplicated).
    pub fn cameras(&self) -> Result<Vec<Camera>, Error> {
        let input = Camera::input(&self.model.frame);
        let names: Vec<String> = match &self.options.views {
            Some(v) => v.clone(),
            None => DEFAULT_VIEWS.iter().map(|s| s.to_string()).collect(),
        };
        let mut cams = vec![input];
        for n in names {
            let c = self.camera(&n)?;
            if !cams.iter().any(|k| k.name == c.name) {
                cams.push(c);
            }
        }
        Ok(cams)
    }

    /// One view's scaffold.
    pub fn render(&self, camera: &Camera, options: &RenderOptions) -> Result<Scaffold, Error> {
        Ok(clipflip_render::render(
            &self.model,
            &self.style,
            camera,
            options,
        )?)
    }

    /// The guide samples in the world frame as binary PLY with normals (`--save-guide`).
    pub fn guide_ply(&self) -> Vec<u8> {
        let frame = self.model.frame;
        let world: Vec<GuideSample> = self
            .guide
            .samples
            .iter()
            .map(|s| GuideSample {
                p: frame.to_world(s.p),
                n: s.n.map(|n| frame.vector_to_world(n)),
            })
            .collect();
        clipflip_guide::format::write_ply_points(&world)
    }

    /// Every file `clipflip build` writes, in a stable order: `model.glb`, `model.obj`,
    /// `model.mtl`, `model.ply`, `layout.json`, then `scaffold-<view>.svg` and `.png` for
    /// the input view and each target view, then (with `steps`)
    /// `scaffold-<view>-step<k>.svg`. Views render in parallel.
    pub fn outputs(&self) -> Result<Vec<Output>, Error> {
        let out = |name: &str, bytes: Vec<u8>| Output {
            name: name.to_string(),
            bytes,
        };
        let mut files = vec![
            out("model.glb", clipflip_model::to_glb(&self.model)),
            out(
                "model.obj",
                clipflip_model::to_obj(&self.model, "model.mtl").into_bytes(),
            ),
            out(
                "model.mtl",
                clipflip_model::to_mtl(&self.model).into_bytes(),
            ),
            out(
                "model.ply",
                clipflip_model::to_ply(&self.model).into_bytes(),
            ),
            out("layout.json", self.layout.to_json().into_bytes()),
        ];
        let cams = self.cameras()?;
        let opts = &self.options.render;
        let views: Vec<Result<Vec<Output>, Error>> = cams
            .par_iter()
            .map(|cam| {
                let s = self.render(cam, opts)?;
                let mut v = vec![
                    out(&format!("scaffold-{}.svg", cam.name), s.svg.into_bytes()),
                    out(&format!("scaffold-{}.png", cam.name), s.png),
                ];
                if self.options.steps {
                    let n = clipflip_render::steps(&self.model, cam).len();
                    for k in 0..n {
                        if let Some(svg) =
                            clipflip_render::render_step(&self.model, &self.style, cam, opts, k)
                        {
                            v.push(out(
                                &format!("scaffold-{}-step{}.svg", cam.name, k + 1),
                                svg.into_bytes(),
                            ));
                        }
                    }
                }
                Ok(v)
            })
            .collect();
        for v in views {
            files.extend(v?);
        }
        Ok(files)
    }
}

fn resolve(annotations: Option<&str>, clipart: &Clipart) -> Result<Structure, Error> {
    let a = match annotations {
        Some(text) => Annotations::from_json(text)?,
        None => Annotations::default(),
    };
    Ok(Structure::resolve(&a, clipart)?)
}

/// The layout before the first solve (replaced before anyone sees it).
fn placeholder_layout() -> Layout {
    Layout {
        solver: String::new(),
        attribution: String::new(),
        omega: 0.0,
        cost: Default::default(),
        instances: Vec::new(),
        constraints: Vec::new(),
        unattributed: 0,
        rounds: 0,
    }
}
