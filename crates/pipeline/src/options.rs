use clipflip_extrude::SolveOptions;
use clipflip_guide::{BuiltinOptions, Guide, GuideFrame, GuideOptions};
use clipflip_render::RenderOptions;

/// The target views written when none are asked for: front, right, top and upper45, less
/// the input view (which is always written).
pub const DEFAULT_VIEWS: [&str; 4] = ["front", "right", "top", "upper45"];

/// Where the guide comes from (DESIGN.md §3).
#[derive(Clone, Debug, Default)]
pub enum GuideInput {
    /// The training-free guide computed from the clipart (the default).
    #[default]
    Builtin,
    /// A mesh or point-cloud file's bytes; `name` (its file name) tells the format and
    /// names it in errors.
    File {
        name: String,
        bytes: Vec<u8>,
        frame: GuideFrame,
    },
    /// Multi-view depth/normal maps (file name, PNG bytes), in view order, and the bytes
    /// of their `view.off`.
    Maps {
        maps: Vec<(String, Vec<u8>)>,
        views: Vec<u8>,
        frame: GuideFrame,
    },
    /// Guide samples already in the clipart's view frame (from a previous run, say).
    Samples(Guide),
}

/// Everything `clipflip build` can be asked, with documented defaults.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct BuildOptions {
    /// Solver, attribution and their tolerances; default [`SolveOptions::default`].
    pub solve: SolveOptions,
    /// Guide sampling; default [`GuideOptions::default`].
    pub guide: GuideOptions,
    /// The builtin guide's options; default [`BuiltinOptions::default`].
    pub builtin: BuiltinOptions,
    /// Model tones; default [`clipflip_model::BuildOptions::default`].
    pub model: clipflip_model::BuildOptions,
    /// Scaffold rendering (size 512 px, outlines, shading decals…); default
    /// [`RenderOptions::default`].
    pub render: RenderOptions,
    /// Target views besides the input view, by camera name (`right`, `upper45`,
    /// `az30,el20`…); default [`DEFAULT_VIEWS`] less the input view.
    pub views: Option<Vec<String>>,
    /// Also write `scaffold-<view>-step<k>.svg` for every view, k = 1, 2, … back to
    /// front. Default false.
    pub steps: bool,
}
