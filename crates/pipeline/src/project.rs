use std::time::{Duration, Instant};

use clipflip_clipart::{Clipart, ParseOptions};
use clipflip_extrude::Layout;
use clipflip_geom::View;
use clipflip_guide::learned::{self, Features, Prediction, Suggestion, SuggestionValue};
use clipflip_guide::{Guide, GuideSample, GuideSource, Shape, Silhouette};
use clipflip_model::Model;
use clipflip_render::{Camera, RenderOptions, Scaffold, Style};
use clipflip_structure::{Annotations, Profile, Role, Structure};
use rayon::prelude::*;

use crate::{BuildOptions, Error, GuideInput, Profiles, DEFAULT_VIEWS};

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

/// The learned guide's reading of the clipart: its features (made once) and the
/// predictions made from them, by the view they assumed (`None`: the predicted one).
#[derive(Clone, Debug)]
struct LearnedState {
    features: Features,
    predictions: Vec<(Option<View>, Prediction)>,
    /// The prediction the current structure uses.
    current: usize,
}

impl LearnedState {
    fn new(clipart: &Clipart) -> LearnedState {
        LearnedState {
            features: learned::features(clipart),
            predictions: Vec::new(),
            current: 0,
        }
    }

    /// The prediction assuming `view` (made once per view).
    fn select(
        &mut self,
        model: &learned::Model,
        clipart: &Clipart,
        view: Option<View>,
    ) -> &Prediction {
        let k = match self.predictions.iter().position(|(v, _)| *v == view) {
            Some(k) => k,
            None => {
                let p = learned::predict(model, clipart, &self.features, view);
                self.predictions.push((view, p));
                self.predictions.len() - 1
            }
        };
        self.current = k;
        &self.predictions[k].1
    }

    fn prediction(&self) -> &Prediction {
        &self.predictions[self.current].1
    }

    /// The view the prediction for `view` assumes.
    fn prediction_view(
        &mut self,
        model: &learned::Model,
        clipart: &Clipart,
        view: Option<View>,
    ) -> View {
        self.select(model, clipart, view).view
    }
}

/// The guide source, kept parsed between solves.
#[derive(Clone, Debug)]
enum GuideCache {
    Learned(Box<LearnedState>),
    Rules,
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
/// stay the same, the guide samples of a guide file (the rules guide depends on the
/// whole structure and is remade, which is cheap).
#[derive(Clone, Debug)]
pub struct Project {
    options: BuildOptions,
    clipart: Clipart,
    structure: Structure,
    /// The learned guide's suggested annotations, with whether they were applied.
    suggestions: Vec<Suggestion>,
    guide_cache: GuideCache,
    guide: Guide,
    layout: Layout,
    model: Model,
    /// Per clipart part, its profile and where it came from.
    profiles: Vec<PartProfile>,
    style: Style,
    timings: Timings,
}

/// A part's profile as built, and where it came from.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct PartProfile {
    pub part: String,
    pub profile: Profile,
    /// `annotation`, `suggested` or `flat` (`--profiles flat`, or no geometry).
    pub source: &'static str,
    /// Why the guide suggested it (`source` = `suggested`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reason: Option<&'static str>,
    /// The learned guide's probability that the part is round, where it gave one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub round_probability: Option<f64>,
    /// What the guide suggests for a geometry part (applied with
    /// [`Profiles::Suggested`]), and why.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub suggestion: Option<Profile>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub suggestion_reason: Option<&'static str>,
}

/// The model, each part in its profile (see [`crate::Profiles`]).
fn build_model(
    clipart: &Clipart,
    structure: &Structure,
    layout: &Layout,
    options: &BuildOptions,
    prediction: Option<&Prediction>,
) -> Result<(Model, Vec<PartProfile>), Error> {
    let mut profiles = Vec::with_capacity(clipart.parts.len());
    for (pi, part) in clipart.parts.iter().enumerate() {
        let ps = &structure.parts[pi];
        let round = prediction
            .and_then(|pr| pr.parts.get(pi))
            .and_then(|pp| pp.round);
        let suggested = (ps.copies > 0).then(|| {
            let d = layout.instances.get(ps.first_instance).map_or(0.0, |l| l.d);
            clipflip_guide::suggest_profile_with(&part.region, d, round)
        });
        let given = ps.profile.filter(|_| options.profiles != Profiles::Flat);
        let (profile, source) = match (given, suggested) {
            (Some(p), _) => (p, "annotation"),
            (None, Some((p, _))) if options.profiles == Profiles::Suggested => (p, "suggested"),
            _ => (Profile::Flat, "flat"),
        };
        profiles.push(PartProfile {
            part: part.id.to_string(),
            profile,
            source,
            reason: (source == "suggested")
                .then(|| suggested.map(|(_, why)| why.describe()))
                .flatten(),
            round_probability: round,
            suggestion: suggested.map(|(p, _)| p),
            suggestion_reason: suggested.map(|(_, why)| why.describe()),
        });
    }
    let list: Vec<Profile> = profiles.iter().map(|p| p.profile).collect();
    let model = Model::build_profiled(clipart, structure, layout, &list, &options.model)?;
    Ok((model, profiles))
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
        let mut learned_state = matches!(guide, GuideInput::Learned).then(|| {
            let t = Instant::now();
            let s = LearnedState::new(&clipart);
            (s, t.elapsed())
        });
        let (structure, suggestions, level) = match &mut learned_state {
            Some((state, _)) => resolve_learned(annotations, &clipart, state, &options.learned, 0)?,
            None => (
                resolve(annotations, &clipart)?,
                Vec::new(),
                SUGGESTION_LEVELS - 1,
            ),
        };
        let features_time = learned_state.as_ref().map_or(Duration::ZERO, |(_, d)| *d);
        let t_structure = t.elapsed().saturating_sub(features_time);
        let t = Instant::now();
        let guide_cache = match guide {
            GuideInput::Learned => {
                let (state, _) = learned_state.expect("made above for the learned guide");
                GuideCache::Learned(Box::new(state))
            }
            GuideInput::Rules => GuideCache::Rules,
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
            suggestions,
            guide_cache,
            guide: Guide::default(),
            layout: placeholder_layout(),
            model: Model::empty(),
            profiles: Vec::new(),
            style: Style::default(),
            timings: Timings::default(),
        };
        project.timings.guide = t.elapsed() + features_time;
        project.rebuild_or_fall_back(annotations, level)?;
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
        let (model, profiles) = build_model(&clipart, &structure, &layout, options, None)?;
        let style = Style::from_clipart(&clipart, &structure, &model);
        Ok(Project {
            options: options.clone(),
            clipart,
            structure,
            suggestions: Vec::new(),
            guide_cache: GuideCache::None,
            guide: Guide::default(),
            layout,
            model,
            profiles,
            style,
            timings: Timings::default(),
        })
    }

    /// New annotations (`None`: all defaults): the structure is resolved again and the
    /// layout re-solved and the model rebuilt. On error the project is unchanged.
    pub fn annotate(&mut self, annotations: Option<&str>) -> Result<(), Error> {
        let t = Instant::now();
        let mut next = self.clone();
        let (structure, suggestions, level) = match &mut next.guide_cache {
            GuideCache::Learned(state) => {
                resolve_learned(annotations, &self.clipart, state, &self.options.learned, 0)?
            }
            _ => (
                resolve(annotations, &self.clipart)?,
                Vec::new(),
                SUGGESTION_LEVELS - 1,
            ),
        };
        let t_structure = t.elapsed();
        next.structure = structure;
        next.suggestions = suggestions;
        next.timings.guide = Duration::ZERO;
        next.rebuild_or_fall_back(annotations, level)?;
        next.timings.structure = t_structure;
        next.timings.clipart = Duration::ZERO;
        *self = next;
        Ok(())
    }

    /// Replaces the layout (the user set `z`/`d` by hand) and rebuilds the model.
    pub fn set_layout(&mut self, layout: Layout) -> Result<(), Error> {
        let (model, profiles) = build_model(
            &self.clipart,
            &self.structure,
            &layout,
            &self.options,
            self.prediction(),
        )?;
        self.style = Style::from_clipart(&self.clipart, &self.structure, &model);
        self.model = model;
        self.profiles = profiles;
        self.layout = layout;
        Ok(())
    }

    /// [`Project::rebuild`]; when that fails on a structure with suggestions applied
    /// (`level` of [`resolve_learned`]), again with fewer suggestions, so that a
    /// suggestion never makes a build fail.
    fn rebuild_or_fall_back(
        &mut self,
        annotations: Option<&str>,
        mut level: usize,
    ) -> Result<(), Error> {
        loop {
            match self.rebuild() {
                Ok(()) => return Ok(()),
                Err(e) if level + 1 < SUGGESTION_LEVELS && suggestion_may_cause(&e) => {
                    let GuideCache::Learned(state) = &mut self.guide_cache else {
                        return Err(e);
                    };
                    let (structure, suggestions, used) = resolve_learned(
                        annotations,
                        &self.clipart,
                        state,
                        &self.options.learned,
                        level + 1,
                    )?;
                    self.structure = structure;
                    self.suggestions = suggestions;
                    level = used;
                }
                Err(e) => return Err(e),
            }
        }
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
        (self.model, self.profiles) = build_model(
            &self.clipart,
            &self.structure,
            &self.layout,
            &self.options,
            self.prediction(),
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
    /// the rules guide are used as they are.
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
            GuideCache::Learned(state) => Ok(Some(clipflip_guide::guide(
                &GuideSource::Learned {
                    prediction: state.prediction(),
                    samples: opts.learned.samples,
                },
                clipart,
                structure,
                &opts.guide,
            )?)),
            GuideCache::Rules => Ok(Some(clipflip_guide::guide(
                &GuideSource::Rules(opts.rules.clone()),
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
    /// The learned guide's suggested annotations (empty for other guides), each with
    /// whether the structure uses it.
    pub fn suggestions(&self) -> &[Suggestion] {
        &self.suggestions
    }
    /// The learned guide's prediction in use, if the guide is the learned one.
    pub fn prediction(&self) -> Option<&Prediction> {
        match &self.guide_cache {
            GuideCache::Learned(s) => Some(s.prediction()),
            _ => None,
        }
    }
    /// The name of the guide source: `learned`, `rules`, `file` (a mesh, a point cloud or
    /// maps), `samples`, or `none` for a given layout.
    pub fn guide_source(&self) -> &'static str {
        match &self.guide_cache {
            GuideCache::Learned(_) => "learned",
            GuideCache::Rules => "rules",
            GuideCache::Shape { .. } => "file",
            GuideCache::Samples(_) => "samples",
            GuideCache::None => "none",
        }
    }
    /// `layout.json`: the layout, and a `guide` section naming the guide source and, for
    /// the learned guide, the suggestions with their confidence and whether they were
    /// applied, the view and the object depth it predicted.
    pub fn layout_json(&self) -> String {
        let mut v = serde_json::to_value(&self.layout).expect("a layout always serialises");
        let mut guide = serde_json::json!({ "source": self.guide_source() });
        if let Some(p) = self.prediction() {
            guide["suggestions"] = serde_json::to_value(&self.suggestions).expect("serialises");
            guide["view"] = serde_json::json!({
                "used": self.structure.view.name(),
                "given": p.view_given,
                "predicted": p.predicted_view.name(),
                "confidence": p.view_confidence,
            });
            guide["object_depth"] = serde_json::json!(p.depth);
        }
        v["guide"] = guide;
        // Profiles and suggestions other than flat, with where each came from.
        let shaped: Vec<&PartProfile> = self
            .profiles
            .iter()
            .filter(|p| !p.profile.is_flat() || p.suggestion.is_some_and(|s| !s.is_flat()))
            .collect();
        if !shaped.is_empty() {
            v["profiles"] = serde_json::to_value(&shaped).expect("serialises");
        }
        let warnings = self.warnings();
        if !warnings.is_empty() {
            v["warnings"] = serde_json::json!(warnings);
        }
        serde_json::to_string_pretty(&v).expect("serialises")
    }
    /// The guide samples the layout was solved from (empty for a given layout).
    pub fn guide(&self) -> &Guide {
        &self.guide
    }
    pub fn layout(&self) -> &Layout {
        &self.layout
    }
    /// Per clipart part, the profile it was built with and where that came from.
    pub fn profiles(&self) -> &[PartProfile] {
        &self.profiles
    }
    /// Every warning of the build, once each: the model's (what was left out), the
    /// structure's (names ignored, default paint-order pairs relaxed because the user's
    /// groups and locks made them impossible) and the solver's relaxations.
    pub fn warnings(&self) -> Vec<String> {
        let mut out: Vec<String> = Vec::new();
        let all = self
            .model
            .warnings
            .iter()
            .chain(&self.structure.warnings)
            .chain(&self.layout.warnings);
        for w in all {
            if !out.contains(w) {
                out.push(w.clone());
            }
        }
        out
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
            out("layout.json", self.layout_json().into_bytes()),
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

/// The structure of the user's annotations with the learned model's suggestions filled in
/// where they say nothing. A suggestion never makes the build fail: when the structure
/// does not resolve with every suggestion, copies are dropped first, then roles, then
/// the view; an error is only ever the user's annotations' own.
fn resolve_learned(
    text: Option<&str>,
    clipart: &Clipart,
    state: &mut LearnedState,
    opts: &crate::LearnedOptions,
    from_level: usize,
) -> Result<(Structure, Vec<Suggestion>, usize), Error> {
    let user = match text {
        Some(t) => Annotations::from_json(t)?,
        None => Annotations::default(),
    };
    let given = match &user.view {
        None => None,
        Some(v) => match v.parse::<View>() {
            Ok(v) => Some(v),
            // The structure names the bad view.
            Err(_) => {
                return Err(Structure::resolve(&user, clipart)
                    .map(|_| ())
                    .unwrap_err()
                    .into())
            }
        },
    };
    let model = opts.model();
    let mut suggestions = if opts.suggestions {
        let p = state.select(model, clipart, given);
        learned::suggest(clipart, p, &user)
    } else {
        Vec::new()
    };
    for level in from_level.min(SUGGESTION_LEVELS - 1)..SUGGESTION_LEVELS {
        let keep = |s: &Suggestion| match s.value {
            SuggestionValue::Copies(_) => level < 1,
            SuggestionValue::Role(_) => level < 2,
            SuggestionValue::View(_) => level < 3,
        };
        let chosen: Vec<Suggestion> = suggestions.iter().filter(|s| keep(s)).cloned().collect();
        let merged = learned::apply(&user, &chosen);
        match Structure::resolve(&merged, clipart) {
            Ok(structure) => {
                for s in &mut suggestions {
                    s.applied = keep(s);
                }
                // The per-part predictions assume the view the structure ended up with.
                let view = if given.is_some()
                    || structure.view != state.prediction_view(model, clipart, given)
                {
                    Some(structure.view)
                } else {
                    None
                };
                state.select(model, clipart, view);
                return Ok((structure, suggestions, level));
            }
            Err(e) if level == SUGGESTION_LEVELS - 1 => return Err(e.into()),
            Err(_) => continue,
        }
    }
    unreachable!("the last level returns")
}

/// Levels of [`resolve_learned`]: every suggestion, no copies, no copies or roles, none.
const SUGGESTION_LEVELS: usize = 4;

/// Whether a rebuild error may come from a suggestion (the solver or the model could
/// not meet a structure the suggestions changed), so that fewer suggestions may work.
fn suggestion_may_cause(e: &Error) -> bool {
    matches!(e, Error::Solve(_) | Error::Model(_) | Error::Guide(_))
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
        warnings: Vec::new(),
    }
}
