//! ClipFlip end to end, in memory: what `clipflip build`, the server and `clipflip eval`
//! all call.
//!
//! ```no_run
//! use clipflip_pipeline::{BuildOptions, GuideInput, Project};
//! # fn main() -> Result<(), clipflip_pipeline::Error> {
//! let svg = std::fs::read("chair.svg").unwrap();
//! let mut project = Project::open(&svg, None, GuideInput::Learned, &BuildOptions::default())?;
//! // Every output file of `clipflip build`, as (name, bytes).
//! for out in project.outputs()? {
//!     println!("{} ({} bytes)", out.name, out.bytes.len());
//! }
//! // A new view for the orbit: SVG and PNG.
//! let cam = project.camera("az30,el20")?;
//! let scaffold = project.render(&cam, &project.options().render)?;
//! // The user dragged a part's depth: new annotations, re-solved, guide reused.
//! project.annotate(Some(r#"{"version": 1, "parts": {"seat": {"depth": 4}}}"#))?;
//! # let _ = scaffold; Ok(()) }
//! ```
//!
//! A [`Project`] holds every stage's result — [`Clipart`](clipflip_clipart::Clipart),
//! [`Structure`](clipflip_structure::Structure), [`Guide`](clipflip_guide::Guide),
//! [`Layout`](clipflip_extrude::Layout), [`Model`](clipflip_model::Model) and the render
//! [`Style`](clipflip_render::Style) — and keeps the parsed clipart and the parsed guide
//! shape, so that [`Project::annotate`] only redoes what the annotations change. Library
//! code takes and returns bytes; [`files`] holds the atomic-write helpers the front ends
//! share.

mod error;
pub mod files;
mod options;
pub mod output_set;
mod project;

pub use error::{Error, Input};
pub use options::{BuildOptions, GuideInput, LearnedOptions, Profiles, DEFAULT_VIEWS};
pub use project::{Output, PartProfile, Project, Timings};

pub use clipflip_extrude::{Attribution, Layout, SolveOptions, Solver};
pub use clipflip_guide::{GuideFrame, GuideOptions};
pub use clipflip_render::{Camera, Raster, RenderOptions, Scaffold};
