//! The view frame of a clipart and its map to the world frame (DESIGN.md §6, "Frames").
//!
//! - *SVG user space*: `(x, y)`, x right, y down, the clipart's own coordinates.
//! - *View frame*: `(u, v, w) = (x, −y, w)`: right-handed, `w` points towards the viewer
//!   of the input view. Guide samples and layouts (`z`, `d`) live here, so a sample's
//!   projection onto the clipart is simply `(u, −v)` in SVG user space.
//! - *World frame* (glTF): +X right, +Y up, +Z towards the front of the object. The view
//!   frame is first rotated by `roll` (degrees counter-clockwise, about the origin, in the
//!   `(u, v)` plane), then mapped by the input view:
//!
//! | view   | (X, Y, Z)    |
//! |--------|--------------|
//! | front  | ( u,  v,  w) |
//! | back   | (−u,  v, −w) |
//! | right  | ( w,  v, −u) |
//! | left   | (−w,  v,  u) |
//! | top    | ( u,  w, −v) |
//! | bottom | ( u, −w,  v) |
//!
//! Every map is a rotation (orthonormal, determinant +1), so normals map like points.

use std::fmt;
use std::str::FromStr;

use nalgebra::Matrix3;
use serde::{Deserialize, Serialize};

use crate::{Point, P3, V3};

/// One of the six canonical viewpoints a clipart can be drawn from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum View {
    #[default]
    Front,
    Back,
    Left,
    Right,
    Top,
    Bottom,
}

impl View {
    pub const ALL: [View; 6] = [
        View::Front,
        View::Back,
        View::Left,
        View::Right,
        View::Top,
        View::Bottom,
    ];

    /// The lower-case name used in annotations, file names and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            View::Front => "front",
            View::Back => "back",
            View::Left => "left",
            View::Right => "right",
            View::Top => "top",
            View::Bottom => "bottom",
        }
    }

    /// The world coordinates of the view-frame axes `u`, `v`, `w` (roll 0), as the
    /// columns of a rotation matrix.
    pub fn basis(self) -> Matrix3<f64> {
        let (u, v, w) = match self {
            View::Front => (V3::x(), V3::y(), V3::z()),
            View::Back => (-V3::x(), V3::y(), -V3::z()),
            View::Right => (-V3::z(), V3::y(), V3::x()),
            View::Left => (V3::z(), V3::y(), -V3::x()),
            View::Top => (V3::x(), -V3::z(), V3::y()),
            View::Bottom => (V3::x(), V3::z(), -V3::y()),
        };
        Matrix3::from_columns(&[u, v, w])
    }
}

impl fmt::Display for View {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A view name that is none of `front back left right top bottom side`.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown view `{0}` (expected one of front, back, left, right, top, bottom, side)")]
pub struct ParseViewError(pub String);

impl FromStr for View {
    type Err = ParseViewError;

    fn from_str(s: &str) -> Result<View, ParseViewError> {
        Ok(match s {
            "front" => View::Front,
            "back" => View::Back,
            "left" => View::Left,
            "right" | "side" => View::Right,
            "top" => View::Top,
            "bottom" => View::Bottom,
            _ => return Err(ParseViewError(s.to_string())),
        })
    }
}

/// The input view and roll of a clipart: the rigid map between its view frame and the
/// world frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frame {
    view: View,
    roll_deg: f64,
    /// View frame → world frame (roll, then the view's basis).
    to_world: Matrix3<f64>,
}

impl Default for Frame {
    fn default() -> Frame {
        Frame::new(View::Front, 0.0)
    }
}

impl Frame {
    /// The frame of a clipart drawn from `view`, rotated in its plane by `roll_deg`
    /// degrees counter-clockwise.
    pub fn new(view: View, roll_deg: f64) -> Frame {
        let (s, c) = roll_deg.to_radians().sin_cos();
        let roll = Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0);
        Frame {
            view,
            roll_deg,
            to_world: view.basis() * roll,
        }
    }

    pub fn view(&self) -> View {
        self.view
    }

    pub fn roll_deg(&self) -> f64 {
        self.roll_deg
    }

    /// The rotation taking view-frame vectors to world-frame vectors.
    pub fn to_world_matrix(&self) -> Matrix3<f64> {
        self.to_world
    }

    /// A view-frame point `(u, v, w)` in the world frame.
    pub fn to_world(&self, p: P3) -> P3 {
        P3::from(self.to_world * p.coords)
    }

    /// A world-frame point in the view frame `(u, v, w)`.
    pub fn to_view(&self, p: P3) -> P3 {
        P3::from(self.to_world.transpose() * p.coords)
    }

    /// A view-frame vector (a normal, say) in the world frame.
    pub fn vector_to_world(&self, v: V3) -> V3 {
        self.to_world * v
    }

    /// A world-frame vector in the view frame.
    pub fn vector_to_view(&self, v: V3) -> V3 {
        self.to_world.transpose() * v
    }

    /// The world direction towards the input viewer (the view frame's `w`).
    pub fn towards_viewer(&self) -> V3 {
        self.to_world.column(2).into_owned()
    }

    /// The view-frame point of an SVG user-space point lifted to depth `w`.
    pub fn svg_to_view(p: Point, w: f64) -> P3 {
        P3::new(p.x, -p.y, w)
    }

    /// The SVG user-space projection of a view-frame point (its `w` dropped).
    pub fn view_to_svg(p: &P3) -> Point {
        Point::new(p.x, -p.y)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: P3, b: P3) -> bool {
        (a - b).norm() < 1e-9
    }

    #[test]
    fn views_map_as_design_md_says() {
        let p = P3::new(1.0, 2.0, 3.0); // (u, v, w)
        let cases = [
            (View::Front, P3::new(1.0, 2.0, 3.0)),
            (View::Back, P3::new(-1.0, 2.0, -3.0)),
            (View::Right, P3::new(3.0, 2.0, -1.0)),
            (View::Left, P3::new(-3.0, 2.0, 1.0)),
            (View::Top, P3::new(1.0, 3.0, -2.0)),
            (View::Bottom, P3::new(1.0, -3.0, 2.0)),
        ];
        for (view, world) in cases {
            let f = Frame::new(view, 0.0);
            assert!(close(f.to_world(p), world), "{view}");
            assert!(close(f.to_view(world), p), "{view}");
            assert!(
                (f.to_world_matrix().determinant() - 1.0).abs() < 1e-12,
                "{view}"
            );
        }
    }

    #[test]
    fn roll_rotates_counter_clockwise_in_the_plane_first() {
        let f = Frame::new(View::Top, 90.0);
        // u = 1 rolled by +90° is v = 1, which the top view sends to Z = −1.
        assert!(close(
            f.to_world(P3::new(1.0, 0.0, 0.0)),
            P3::new(0.0, 0.0, -1.0)
        ));
        assert!(close(
            f.to_world(P3::new(0.0, 0.0, 2.0)),
            P3::new(0.0, 2.0, 0.0)
        ));
        let back = f.to_view(f.to_world(P3::new(0.3, -0.7, 0.2)));
        assert!(close(back, P3::new(0.3, -0.7, 0.2)));
    }

    #[test]
    fn view_names_parse_and_side_is_right() {
        for v in View::ALL {
            assert_eq!(v.name().parse::<View>().unwrap(), v);
        }
        assert_eq!("side".parse::<View>().unwrap(), View::Right);
        let e = "diagonal".parse::<View>().unwrap_err();
        assert!(e.to_string().contains("diagonal"));
    }

    #[test]
    fn svg_points_flip_y() {
        let p = Frame::svg_to_view(Point::new(4.0, 5.0), 6.0);
        assert!(close(p, P3::new(4.0, -5.0, 6.0)));
        assert_eq!(Frame::view_to_svg(&p), Point::new(4.0, 5.0));
    }
}
