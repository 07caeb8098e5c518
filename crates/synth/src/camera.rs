//! The orthographic cameras a generated object is drawn with: the axis views of
//! DESIGN.md §6 and three-quarter views (an axis view turned about the vertical and
//! raised), the way much real clipart is drawn.

use clipflip_geom::View;
use serde::{Deserialize, Serialize};

use crate::solid::{dot, W3};

/// An orthographic camera: image `x = p·u`, image `y = −p·v` (SVG's y is down), depth
/// `w = p·w` towards the viewer, with `(u, v, w)` right-handed.
#[derive(Clone, Debug, PartialEq)]
pub struct Camera {
    /// The axis view the drawing counts as: the view a user would say it is drawn from.
    pub view: View,
    /// Degrees about the world's vertical from the axis view (positive: towards +X of a
    /// front view), 0 for axis views.
    pub turn: f64,
    /// Degrees above the horizontal (towards +Y), 0 for axis views.
    pub raise: f64,
    u: W3,
    v: W3,
    w: W3,
}

/// How a drawing was framed: its axis view and, for a three-quarter view, the turn and
/// the raise in degrees.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CameraSpec {
    pub view: View,
    pub turn: f64,
    pub raise: f64,
}

impl Camera {
    /// The camera of an axis view: exactly the frame of DESIGN.md (front looks along −Z,
    /// right along −X with image right −Z, top along −Y with image up −Z).
    pub fn axis(view: View) -> Camera {
        let b = view.basis();
        let col = |k: usize| [b[(0, k)], b[(1, k)], b[(2, k)]];
        Camera {
            view,
            turn: 0.0,
            raise: 0.0,
            u: col(0),
            v: col(1),
            w: col(2),
        }
    }

    /// A horizontal axis view (`front`, `back`, `left`, `right`) turned by `turn` degrees
    /// about the vertical and raised by `raise` degrees.
    pub fn turned(view: View, turn: f64, raise: f64) -> Camera {
        let base = match view {
            View::Front => 0.0,
            View::Right => 90.0,
            View::Back => 180.0,
            View::Left => -90.0,
            // Top and bottom views are not turned: the axis view is their camera.
            View::Top | View::Bottom => return Camera::axis(view),
        };
        let (sa, ca) = (base + turn).to_radians().sin_cos();
        let (se, ce) = raise.to_radians().sin_cos();
        let w = [sa * ce, se, ca * ce];
        let u = [ca, 0.0, -sa];
        let v = cross(w, u);
        Camera {
            view,
            turn,
            raise,
            u,
            v,
            w,
        }
    }

    pub fn spec(&self) -> CameraSpec {
        CameraSpec {
            view: self.view,
            turn: self.turn,
            raise: self.raise,
        }
    }

    pub fn is_axis(&self) -> bool {
        self.turn == 0.0 && self.raise == 0.0
    }

    /// The unit vector towards the viewer.
    pub fn w(&self) -> W3 {
        self.w
    }

    pub fn u(&self) -> W3 {
        self.u
    }

    pub fn v(&self) -> W3 {
        self.v
    }

    /// Depth of a world point towards the viewer.
    pub fn depth(&self, p: W3) -> f64 {
        dot(p, self.w)
    }

    /// Image position of a world point (camera units, y down).
    pub fn image(&self, p: W3) -> [f64; 2] {
        [dot(p, self.u), -dot(p, self.v)]
    }

    /// For an axis view, the world axes (indices) along image x and image y.
    pub fn image_axes(&self) -> Option<(usize, usize)> {
        let pick = |d: W3| -> Option<usize> { (0..3).find(|&k| (d[k].abs() - 1.0).abs() < 1e-12) };
        Some((pick(self.u)?, pick(self.v)?))
    }
}

fn cross(a: W3, b: W3) -> W3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn turned_by_nothing_is_the_axis_view() {
        for v in [View::Front, View::Right, View::Back, View::Left] {
            let a = Camera::axis(v);
            let t = Camera::turned(v, 0.0, 0.0);
            for k in 0..3 {
                assert!((a.u[k] - t.u[k]).abs() < 1e-12, "{v} u");
                assert!((a.v[k] - t.v[k]).abs() < 1e-12, "{v} v");
                assert!((a.w[k] - t.w[k]).abs() < 1e-12, "{v} w");
            }
        }
    }

    #[test]
    fn a_raised_camera_sees_the_top() {
        let c = Camera::turned(View::Front, 30.0, 20.0);
        assert!(c.w()[1] > 0.0);
        assert!((dot(c.u, c.v)).abs() < 1e-12 && (dot(c.u, c.w)).abs() < 1e-12);
        assert!(c.image_axes().is_none());
        assert_eq!(Camera::axis(View::Top).image_axes(), Some((0, 2)));
    }
}
