//! Stage 3 of ClipFlip: the guide, an approximate 3D shape of the object, as samples.

mod sample;

pub use sample::{Guide, GuideSample};
