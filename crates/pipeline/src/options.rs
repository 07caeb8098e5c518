use clipflip_extrude::SolveOptions;
use std::sync::Arc;

use clipflip_guide::learned::Model as LearnedModel;
use clipflip_guide::{Guide, GuideFrame, GuideOptions, RulesOptions};
use clipflip_render::RenderOptions;

/// The target views written when none are asked for: front, right, top and upper45, less
/// the input view (which is always written).
pub const DEFAULT_VIEWS: [&str; 4] = ["front", "right", "top", "upper45"];

/// Where the guide comes from (DESIGN.md §3).
#[derive(Clone, Debug, Default)]
pub enum GuideInput {
    /// The learned guide (the default): the model's slabs for every part, and its
    /// suggested annotations where the user's say nothing.
    #[default]
    Learned,
    /// The training-free rules guide computed from the clipart (formerly `builtin`).
    Rules,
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
    /// The rules guide's options; default [`RulesOptions::default`].
    pub rules: RulesOptions,
    /// The learned guide's options; default [`LearnedOptions::default`].
    pub learned: LearnedOptions,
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
    /// Where parts' profiles come from; default [`Profiles::Suggested`].
    pub profiles: Profiles,
}

/// Where parts' profiles (their shape across the slab) come from. The guide's suggestion
/// is worked out and reported whatever the choice, and applied by default: a view of the
/// corpus's cliparts with the parts it suggests curved costs 1.0–1.9× the same view with
/// every part flat (instructions; BENCHMARKS.md, "Profiles").
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Profiles {
    /// The annotation's `profile` where given, else the guide's suggestion
    /// ([`clipflip_guide::suggest_profile_with`]).
    #[default]
    Suggested,
    /// The annotation's `profile` where given, else flat; the suggestions are listed.
    Annotated,
    /// Every part flat, whatever the annotations say: straight extrusions.
    Flat,
}

impl std::str::FromStr for Profiles {
    type Err = String;

    /// `suggested`, `annotated` or `flat`.
    fn from_str(s: &str) -> Result<Profiles, String> {
        match s {
            "suggested" => Ok(Profiles::Suggested),
            "annotated" => Ok(Profiles::Annotated),
            "flat" => Ok(Profiles::Flat),
            _ => Err(format!("`{s}`: expected suggested, annotated or flat")),
        }
    }
}

impl std::fmt::Display for Profiles {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Profiles::Suggested => "suggested",
            Profiles::Annotated => "annotated",
            Profiles::Flat => "flat",
        })
    }
}

/// The learned guide's options.
#[derive(Clone, Debug, PartialEq)]
pub struct LearnedOptions {
    /// The model; `None` (the default) is the one built into the binary
    /// ([`LearnedModel::builtin`]).
    pub model: Option<Arc<LearnedModel>>,
    /// Apply the model's suggested annotations (role, copies, view) where the
    /// annotations say nothing. Default true.
    pub suggestions: bool,
    /// Guide samples on the predicted slabs, in all. Default 6 000, as the rules guide.
    pub samples: usize,
}

impl Default for LearnedOptions {
    fn default() -> LearnedOptions {
        LearnedOptions {
            model: None,
            suggestions: true,
            samples: 6_000,
        }
    }
}

impl LearnedOptions {
    /// The model in use.
    pub fn model(&self) -> &LearnedModel {
        match &self.model {
            Some(m) => m,
            None => LearnedModel::builtin(),
        }
    }
}
