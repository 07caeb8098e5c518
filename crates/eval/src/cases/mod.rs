//! The generator of the project's own benchmark cases: ground-truth extrusion
//! assemblies in the exact format of the public cases (`shared/benchmark/README.md`).
//!
//! A [`CaseSpec`] lists parts: a shape in the clipart plane (SVG user units, viewBox
//! 0 0 100 100), how it is written (`rect`, `ellipse`, `circle`, `polygon` or `path`,
//! perhaps inside a transformed group) and the depth range `[w0, w1]` of each copy, front
//! to back, along the input view's axis. [`generate`] turns it into the case's files:
//! the clipart (parts painted back to front by the depth of their front face), the
//! annotations a user would give, the truth (one closed `o` per instance in the world
//! frame) and the noisy guide. The catalogue of cases is [`catalog`].

mod catalog;
mod noisy;
mod spec;

pub use catalog::catalog;
pub use noisy::{noisy_guide, NoisyGuideOptions};
pub use spec::{generate, index_json, CaseFiles, CaseSpec, Element, Group, PartSpec, Shape};
