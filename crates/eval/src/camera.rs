//! The orthographic cameras the scores are taken from (DESIGN.md §6, "Cameras").
//!
//! The scorer has its own cameras on purpose: it must not share code with the renderer
//! it is there to check.

use std::fmt;
use std::str::FromStr;

use clipflip_geom::View;
use serde::{Serialize, Serializer};

use crate::assembly::Vec3;

/// A viewpoint of the benchmark: the six canonical views and `upper45`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ScoreView {
    Canonical(View),
    /// Azimuth 45° from front towards right, elevation 45°.
    Upper45,
}

impl ScoreView {
    /// The four views novel views are drawn from, in table order.
    pub const TABLE: [ScoreView; 4] = [
        ScoreView::Canonical(View::Front),
        ScoreView::Canonical(View::Right),
        ScoreView::Canonical(View::Top),
        ScoreView::Upper45,
    ];

    /// The novel views of a clipart drawn from `input`: the views of [`ScoreView::TABLE`]
    /// other than the input view. A `back`, `left` or `bottom` input excludes its
    /// opposite (`front`, `right`, `top`), whose orthographic silhouette is the mirror
    /// image of the input's and so nothing new.
    pub fn novel(input: View) -> Vec<ScoreView> {
        let axis = view_axis(input);
        ScoreView::TABLE
            .into_iter()
            .filter(|v| match v {
                ScoreView::Canonical(c) => view_axis(*c) != axis,
                ScoreView::Upper45 => true,
            })
            .collect()
    }

    pub fn name(self) -> &'static str {
        match self {
            ScoreView::Canonical(v) => v.name(),
            ScoreView::Upper45 => "upper45",
        }
    }

    /// Image right and image up, unit world vectors.
    pub fn image_axes(self) -> (Vec3, Vec3) {
        match self {
            ScoreView::Canonical(v) => {
                let b = v.basis();
                let col = |k: usize| [b[(0, k)], b[(1, k)], b[(2, k)]];
                (col(0), col(1))
            }
            ScoreView::Upper45 => {
                let (az, el) = (45f64.to_radians(), 45f64.to_radians());
                // Direction towards the camera.
                let d = [az.sin() * el.cos(), el.sin(), az.cos() * el.cos()];
                let r = [az.cos(), 0.0, -az.sin()];
                (r, cross(d, r))
            }
        }
    }
}

impl fmt::Display for ScoreView {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl Serialize for ScoreView {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.name())
    }
}

impl FromStr for ScoreView {
    type Err = String;

    fn from_str(s: &str) -> Result<ScoreView, String> {
        if s == "upper45" {
            return Ok(ScoreView::Upper45);
        }
        s.parse::<View>()
            .map(ScoreView::Canonical)
            .map_err(|e| format!("{e}, or upper45"))
    }
}

/// The world axis (0 = X, 1 = Y, 2 = Z) a canonical view looks along.
pub fn view_axis(v: View) -> usize {
    match v {
        View::Front | View::Back => 2,
        View::Right | View::Left => 0,
        View::Top | View::Bottom => 1,
    }
}

pub(crate) fn cross(a: Vec3, b: Vec3) -> Vec3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

pub(crate) fn dot(a: Vec3, b: Vec3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cameras_match_design_md() {
        // right: image right = −Z; top: image up = −Z.
        assert_eq!(
            ScoreView::Canonical(View::Right).image_axes().0,
            [0.0, 0.0, -1.0]
        );
        assert_eq!(
            ScoreView::Canonical(View::Top).image_axes().1,
            [0.0, 0.0, -1.0]
        );
        let (r, u) = ScoreView::Upper45.image_axes();
        assert!((dot(r, u)).abs() < 1e-12);
        // Up has a positive Y component and points away from the viewer in Z and X.
        assert!(u[1] > 0.7 && u[0] < 0.0 && u[2] < 0.0, "{u:?}");
    }

    #[test]
    fn novel_views_exclude_the_input_axis() {
        let names = |v| {
            ScoreView::novel(v)
                .iter()
                .map(|s| s.name())
                .collect::<Vec<_>>()
        };
        assert_eq!(names(View::Front), ["right", "top", "upper45"]);
        assert_eq!(names(View::Top), ["front", "right", "upper45"]);
        assert_eq!(names(View::Right), ["front", "top", "upper45"]);
        assert_eq!(names(View::Left), ["front", "top", "upper45"]);
    }
}
