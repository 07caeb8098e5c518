//! Shared geometry of ClipFlip.
//!
//! Every pipeline stage speaks in these types, so this crate is small and stable:
//!
//! - [`Ring`] and [`Region`]: simple polygons and polygons with holes in the clipart plane,
//!   in SVG user units (x right, y down), as the clipart stage produces them.
//! - [`View`] and [`Frame`]: the input viewpoint and the map between the clipart's
//!   *view frame* `(u, v, w)` and the *world frame* `(X, Y, Z)` of DESIGN.md.
//! - [`Rgba`]: a straight-alpha colour.
//! - [`Rng`]: the seeded random generator every stage shares, so runs repeat exactly.
//! - [`Decimals`]: fast decimal text for the numbers of generated files.
//!
//! 2D points are [`kurbo::Point`]; 3D points and vectors are `nalgebra` types ([`P3`], [`V3`]).

mod color;
mod decimal;
mod frame;
mod region;
mod rng;

pub use color::{ParseColorError, Rgba};
pub use decimal::Decimals;
pub use frame::{Frame, ParseViewError, View};
pub use kurbo::{Point, Rect, Vec2};
pub use region::{bbox_of, ring_area, ring_contains, segment_distance, Region, Ring};
pub use rng::Rng;

/// A point in 3D (view frame or world frame, as the context says).
pub type P3 = nalgebra::Point3<f64>;
/// A vector in 3D.
pub type V3 = nalgebra::Vector3<f64>;
