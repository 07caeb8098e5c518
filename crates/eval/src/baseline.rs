//! The flat-extrusion baseline: what a vector editor's "extrude" effect gives, every
//! part of the clipart extruded by one depth around the clipart plane.

use clipflip_clipart::Clipart;
use clipflip_geom::Frame;

use crate::assembly::Assembly;
use crate::extrude::extrude_region;
use crate::Error;

/// The depths the benchmark reports the baseline at, as fractions of the drawing's size.
pub const BASELINE_DEPTHS: [f64; 3] = [0.1, 0.2, 0.3];

/// The drawing's size: the larger side of the clipart's viewBox.
pub fn drawing_size(clipart: &Clipart) -> f64 {
    clipart.view_box.width().max(clipart.view_box.height())
}

/// Every part of `clipart` (all of them, whatever their role: the baseline knows no
/// annotations) extruded over `w ∈ [−depth/2, depth/2]`, in the world frame of `frame`.
/// One solid per part, named by its part id.
pub fn flat_baseline(clipart: &Clipart, frame: &Frame, depth: f64) -> Result<Assembly, Error> {
    if !(depth.is_finite() && depth > 0.0) {
        return Err(Error::InvalidOption {
            name: "depth",
            reason: format!("must be a positive number of user units, got {depth}"),
        });
    }
    let mut a = Assembly::default();
    for part in &clipart.parts {
        extrude_region(
            &mut a,
            part.id.as_str(),
            &part.region,
            -0.5 * depth,
            0.5 * depth,
            frame,
        )?;
    }
    Ok(a)
}
