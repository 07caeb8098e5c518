use std::fmt;

use clipflip_geom::{Frame, View, P3, V3};
use serde::{Deserialize, Serialize};

use crate::Error;

/// An orthographic camera: an image plane spanned by `right` and `up`, looking along
/// `−toward` (DESIGN.md §6).
///
/// A point `p` (world frame) lands at image coordinates `(p·right, −p·up)`: x to the right,
/// y down, in SVG user units, so that for the input view the image coordinates are the
/// clipart's own. Its depth `p·toward` grows towards the camera.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Camera {
    /// The view's name: `front`, `upper45`, `az30el20`… (used in file names).
    pub name: String,
    pub right: V3,
    pub up: V3,
    /// Unit vector from the scene towards the camera.
    pub toward: V3,
    /// The camera of the clipart itself (its view, with its roll): framed like the
    /// clipart when rendered.
    pub input: bool,
}

impl Camera {
    /// A camera at azimuth `azimuth_deg` (from front towards right, about +Y) and elevation
    /// `elevation_deg` (towards +Y), looking at the origin; image right is
    /// `(cos az, 0, −sin az)`, so front is (0, 0), right (90, 0), back (180, 0), left
    /// (−90, 0), top (0, 90) with image up −Z, bottom (0, −90) with image up +Z.
    pub fn orbit(azimuth_deg: f64, elevation_deg: f64) -> Camera {
        let name = format!("az{}el{}", fmt_deg(azimuth_deg), fmt_deg(elevation_deg));
        Camera::orbit_named(name, azimuth_deg, elevation_deg)
    }

    fn orbit_named(name: String, az: f64, el: f64) -> Camera {
        let (sa, ca) = az.to_radians().sin_cos();
        let (se, ce) = el.to_radians().sin_cos();
        let snap = |v: V3| v.map(|c| if c.abs() < 1e-12 { 0.0 } else { c });
        let toward = snap(V3::new(sa * ce, se, ca * ce));
        let right = snap(V3::new(ca, 0.0, -sa));
        let up = snap(toward.cross(&right));
        Camera {
            name,
            right,
            up,
            toward,
            input: false,
        }
    }

    /// One of the canonical cameras: `front back left right side top bottom upper45`
    /// (`side` = `right`; `upper45` is azimuth 45°, elevation 45°), or `azA,elE` /
    /// `azAelE` for any azimuth and elevation in degrees.
    pub fn named(name: &str) -> Result<Camera, Error> {
        let n = name.trim().to_ascii_lowercase();
        let (az, el) = match n.as_str() {
            "front" => (0.0, 0.0),
            "right" | "side" => (90.0, 0.0),
            "back" => (180.0, 0.0),
            "left" => (-90.0, 0.0),
            "top" => (0.0, 90.0),
            "bottom" => (0.0, -90.0),
            "upper45" => (45.0, 45.0),
            _ => {
                let (az, el) = parse_orbit(&n).ok_or_else(|| Error::Camera(name.to_string()))?;
                return Ok(Camera::orbit(az, el));
            }
        };
        let canonical = if n == "side" { "right".to_string() } else { n };
        Ok(Camera::orbit_named(canonical, az, el))
    }

    /// The camera the clipart was drawn from: looking along −w of its frame, image right
    /// `u` and image up `v` (its roll included), named after its view. Rendering with it
    /// overlays the clipart 1:1.
    pub fn input(frame: &Frame) -> Camera {
        let m = frame.to_world_matrix();
        Camera {
            name: frame.view().name().to_string(),
            right: m.column(0).into_owned(),
            up: m.column(1).into_owned(),
            toward: m.column(2).into_owned(),
            input: true,
        }
    }

    /// `name` for a clipart of `frame`: the input camera when it names the input view,
    /// else [`Camera::named`].
    pub fn for_clipart(name: &str, frame: &Frame) -> Result<Camera, Error> {
        let cam = Camera::named(name)?;
        if cam.name == frame.view().name() {
            Ok(Camera::input(frame))
        } else {
            Ok(cam)
        }
    }

    /// Image coordinates `(x, y)` (x right, y down) and depth (towards the camera).
    pub fn project(&self, p: &P3) -> (f64, f64, f64) {
        let c = p.coords;
        (c.dot(&self.right), -c.dot(&self.up), c.dot(&self.toward))
    }

    /// The canonical view this camera looks from, if it is one.
    pub fn view(&self) -> Option<View> {
        self.name.parse().ok()
    }
}

impl fmt::Display for Camera {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.name)
    }
}

fn fmt_deg(v: f64) -> String {
    if v == v.round() {
        format!("{}", v as i64)
    } else {
        format!("{v}")
    }
}

/// `az30,el20`, `az30el20`, `30,20`.
fn parse_orbit(s: &str) -> Option<(f64, f64)> {
    let s = s.replace(' ', "");
    let (a, e) = if let Some(rest) = s.strip_prefix("az") {
        let i = rest.find("el")?;
        (rest[..i].trim_end_matches(','), &rest[i + 2..])
    } else {
        s.split_once(',')?
    };
    let (a, e): (f64, f64) = (a.parse().ok()?, e.parse().ok()?);
    (a.is_finite() && e.is_finite() && e.abs() <= 90.0).then_some((a, e))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: V3, b: V3) -> bool {
        (a - b).norm() < 1e-12
    }

    #[test]
    fn canonical_cameras_look_as_design_md_says() {
        let c = |n| Camera::named(n).unwrap();
        // front looks along −Z; right along −X with image right −Z; top along −Y with
        // image right +X and image up −Z.
        assert!(close(c("front").toward, V3::z()) && close(c("front").right, V3::x()));
        assert!(close(c("right").toward, V3::x()) && close(c("right").right, -V3::z()));
        assert!(close(c("right").up, V3::y()));
        assert!(close(c("top").toward, V3::y()) && close(c("top").right, V3::x()));
        assert!(close(c("top").up, -V3::z()));
        assert!(close(c("bottom").up, V3::z()));
        assert!(close(c("back").right, -V3::x()) && close(c("left").right, V3::z()));
        assert_eq!(c("side").name, "right");
        let u = c("upper45");
        let h = std::f64::consts::FRAC_1_SQRT_2;
        assert!(close(u.toward, V3::new(0.5, h, 0.5)));
        for cam in ["front", "back", "left", "right", "top", "bottom", "upper45"].map(c) {
            assert!(close(cam.right.cross(&cam.up), cam.toward), "{cam}");
        }
        assert_eq!(Camera::named("az30el-20").unwrap().name, "az30el-20");
        assert!(Camera::named("az30,el95").is_err());
        assert!(Camera::named("diagonal").is_err());
    }

    #[test]
    fn the_input_camera_sees_svg_coordinates() {
        for view in View::ALL {
            let f = Frame::new(view, 25.0);
            let cam = Camera::input(&f);
            let p = f.to_world(Frame::svg_to_view(clipflip_geom::Point::new(3.0, 7.0), 2.0));
            let (x, y, d) = cam.project(&p);
            assert!((x - 3.0).abs() < 1e-12 && (y - 7.0).abs() < 1e-12 && (d - 2.0).abs() < 1e-12);
        }
    }
}
