//! Stage 1 of ClipFlip: an SVG clipart as [`Part`]s, outlines and style.
//!
//! [`Clipart::from_svg`] parses SVG bytes with `usvg` (which resolves CSS, `use`,
//! transforms, basic shapes and arcs), flattens every curve with an explicit
//! [`Tolerance`], resolves each filled path's fill rule into connected regions with holes
//! (`i_overlay`) and keeps the paint order. Each connected region is one part; see
//! [`PartId`] for how parts are named. Strokes are drawing too: every stroke is expanded
//! into its outline by tiny-skia's stroker (the one resvg paints with, so widths, caps,
//! joins, miter limits and dashes come out as resvg draws them), and then
//! - a filled path's own stroke widens that path's regions ([`PartSource::FillAndStroke`]);
//!   in another colour than the fill it is the parts' outline style,
//! - a stroke-only subpath that traces the boundaries of fills (a line layer over a colour
//!   layer, as in OpenMoji) is the outline style of the parts it traces,
//! - a stroke-only subpath under a rod on the same centreline (a dark rim under a
//!   coloured stroke) is that rod's outline style,
//! - any other stroke-only subpath is geometry: a rod ([`PartSource::Stroke`]).
//!
//! [`Clipart::strokes`] says which became what; [`Clipart::stroke_paint`] keeps the style
//! strokes as painted, so the input view can paint exactly like the clipart. Text,
//! images, filters and masks are skipped with a [`Warning`] that names them.
//!
//! All coordinates are SVG user units (x right, y down); [`clipflip_geom::Frame`] maps
//! them to the view and world frames.

mod duplicates;
mod error;
mod limits;
mod parse;
mod part;
mod trace;

pub use error::Error;
pub use limits::Limits;
pub use parse::{ParseOptions, Tolerance, MAX_CLIPART_DASHES, MAX_DASHES, MAX_STROKE_VERTICES};
pub use part::{
    Clipart, Fill, FillRule, Outline, Part, PartId, PartSource, StrokePaint, StrokeRole,
    StrokeStyle, StrokeUse, Warning, WarningKind,
};
