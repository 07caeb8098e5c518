//! Stage 5 of ClipFlip: the reference 3D model.
//!
//! [`Model::build`] extrudes every part instance of a [`Layout`](clipflip_extrude::Layout)
//! into one closed, consistently oriented triangle mesh ([`InstanceMesh`]): the part's
//! region triangulated with its holes (earcut) as the front cap at `w = z + d/2` and,
//! reversed, as the back cap at `w = z − d/2`, joined by side walls along the cap's
//! boundary. Every triangle is tagged ([`FaceTag`]) with its kind (front cap, back cap,
//! wall) and, for walls, the wall it belongs to; part and instance are per mesh. Positions
//! are in the world frame of DESIGN.md (`Frame::to_world` of the structure's view and roll).
//!
//! Exports take the plain model and return bytes: [`to_glb`], [`to_obj`] (with
//! [`to_mtl`]) and [`to_ply`].

mod build;
mod error;
mod export;
mod mesh;
pub mod profile;
mod tone;

pub use build::{BuildOptions, Model};
pub use error::Error;
pub use export::{obj_name, to_glb, to_mtl, to_obj, to_ply};
pub use mesh::{FaceKind, FaceTag, Facet, InstanceMesh, Mesh};
pub use profile::Levels;
pub use tone::{Tone, Tones};
