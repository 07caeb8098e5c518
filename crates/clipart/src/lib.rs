//! Stage 1 of ClipFlip: an SVG clipart as [`Part`]s, outlines and style.
//!
//! [`Clipart::from_svg`] parses SVG bytes with `usvg` (which resolves CSS, `use`,
//! transforms, basic shapes and arcs), flattens every curve with an explicit
//! [`Tolerance`], resolves each filled path's fill rule into connected regions with holes
//! (`i_overlay`) and keeps the paint order. Each connected region is one part; see
//! [`PartId`] for how parts are named. Stroke-only paths are outlines ([`Outline`]), not
//! parts. Text, images, filters and masks are skipped with a [`Warning`] that names them.
//!
//! All coordinates are SVG user units (x right, y down); [`clipflip_geom::Frame`] maps
//! them to the view and world frames.

mod duplicates;
mod error;
mod limits;
mod parse;
mod part;

pub use error::Error;
pub use limits::Limits;
pub use parse::{ParseOptions, Tolerance};
pub use part::{Clipart, Fill, FillRule, Outline, Part, PartId, StrokeStyle, Warning, WarningKind};
