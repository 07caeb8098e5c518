//! Measurement of ClipFlip: how close a reconstruction comes to the truth.
//!
//! - [`score`]: the scores of the scaffold benchmark (`shared/benchmark/README.md`): the
//!   reconstruction is centred along the input view's axis, then compared with the truth
//!   by silhouette IoU from the input view and the novel views (orthographic cameras of
//!   DESIGN.md §6, one 256² frame holding both models) and by volume IoU (40,000 uniform
//!   samples; inside = inside any instance, by generalised winding number).
//! - [`flat_baseline`]: the baseline to beat, every part extruded by one depth.
//! - [`Assembly`]: closed triangle meshes, one per part instance, read from OBJ bytes.
//! - [`cases`]: the generator of the project's own ground-truth cases, in the format of
//!   the public benchmark; [`synthetic`]: cases from the clipart generator of the
//!   learned guide, by category.
//!
//! Plain data in and out: OBJ bytes or [`Assembly`] values; files are the caller's.

mod assembly;
mod baseline;
mod camera;
pub mod cases;
mod error;
mod extrude;
mod inside;
mod report;
pub mod retrieval;
mod score;
mod silhouette;
mod suite;
pub mod synthetic;

pub use assembly::{Aabb, Assembly, Solid, Vec3};
pub use baseline::{drawing_size, flat_baseline, BASELINE_DEPTHS};
pub use camera::{view_axis, ScoreView};
pub use clipflip_geom::Rng;
pub use error::Error;
pub use extrude::{box_solid, extrude_region};
pub use inside::{winding_number, InsideTest};
pub use report::{by_key, table, BaselineScores, CaseReport, Means, Summary};
pub use score::{score, volume_iou, ScoreOptions, Scores, ViewScore};
pub use silhouette::{silhouette, Mask, Window};
pub use suite::{parse_index, CaseEntry};
