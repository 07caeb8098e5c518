//! Stage 2 of ClipFlip: the structure a user gives, validated against a clipart.
//!
//! [`Annotations`] is the annotation file (JSON, schema version 2 or 1, DESIGN.md §2) as
//! written; [`Structure::resolve`] checks it against a [`Clipart`](clipflip_clipart::Clipart)
//! and produces the [`Structure`] the later stages use: every part's role, its instances
//! (copies), the equality groups, the locks and the depth-order pairs in force (defaults
//! from the paint order, replaced where the user gave an explicit pair).

mod annotations;
mod error;
mod overlap;
mod profile;
mod resolve;

pub use annotations::{Annotations, PartAnnotation, CURRENT_VERSION, DEFAULT_OMEGA};
pub use error::Error;
pub use overlap::{overlap_area, overlap_tolerance};
pub use profile::{Profile, DEFAULT_BEVEL};
pub use resolve::{
    Group, Instance, InstanceIdx, OrderPair, OrderSource, Overlap, PartStructure, RelaxKind,
    Relaxed, Role, Structure, MAX_LABEL,
};
