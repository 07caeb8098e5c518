//! Stage 4 of ClipFlip: the layout, every part instance's depth centre `z` and thickness
//! `d` (DESIGN.md §4).
//!
//! [`solve`] takes the clipart's parts, the validated structure and the guide samples (view
//! frame) and returns a [`Layout`]. Inside:
//! 0. A point-cloud guide is denoised when [`SolveOptions::denoise`] asks ([`denoise`]).
//! 1. The samples are matched to parts through a spatial index of the part regions
//!    ([`SolveOptions::attribution`]: the paper's column point sets, or the default
//!    attribution of each sample to one instance, see [`attribute`]); copies of a part are
//!    split by seeded k-means++ ([`copies`]).
//! 2. The cost ([`cost`], normalised so that ω means the same for every clipart and guide)
//!    is minimised under the structure's constraints by the [`exact`] solver (the global
//!    optimum, the default) or the paper's [`greedy`] one.
//!
//! [`Problem`] is the convex problem of one attribution, public for callers that keep the
//! point sets and solve again (a drag in the web app, a benchmark).

pub mod attribute;
mod conflict;
pub mod copies;
pub mod cost;
pub mod denoise;
mod depths;
mod error;
pub mod exact;
pub mod greedy;
mod index;
mod layout;
pub mod normals;
mod options;
mod problem;
mod qp;
mod single;
mod solve;

pub use error::{Conflict, Error};
pub use layout::{Constraint, Cost, InstanceLayout, Layout, LayoutSource};
pub use options::{Attribution, SolveOptions, Solver};
pub use problem::{drawing_size, Problem, Solution};
pub use solve::{point_sets, solve};
