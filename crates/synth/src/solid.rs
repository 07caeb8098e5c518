//! The 3D parts of an assembly: prisms (a planar profile swept along a world axis,
//! optionally tapered) and ellipsoids, in the world frame of DESIGN.md (+X right, +Y up,
//! +Z towards the front of the object).
//!
//! A solid is projected by a [`Camera`] onto the drawing plane. Along its own axis a prism
//! projects to its profile exactly (a rectangle stays a `rect`, an ellipse an `ellipse`,
//! holes stay holes); in every other direction a solid projects to the union of the
//! convex hulls of its convex pieces (a convex profile is one piece, any other profile is
//! cut into triangles), which is exact for polyhedra and within the outline tolerance for
//! curved profiles.

use crate::camera::Camera;
use crate::plane::{convex_hull, Shape2, P2};

/// A point or vector of the world frame.
pub type W3 = [f64; 3];

/// Segments per quarter of a rounded corner and per full ellipse of a profile's outline.
const CORNER_SEGMENTS: usize = 6;
const ELLIPSE_SEGMENTS: usize = 40;
/// Rings and segments of the point set an ellipsoid's outline is the hull of.
const SPHERE_RINGS: usize = 12;
const SPHERE_SEGMENTS: usize = 32;

/// A world axis, the direction a prism is swept along.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Axis {
    X,
    Y,
    Z,
}

impl Axis {
    /// The world point of profile coordinates `(a, b)` at `t` along the axis. The profile
    /// plane's coordinates are `(Z, Y)` for X, `(X, Z)` for Y and `(X, Y)` for Z, so a
    /// profile is drawn as it is seen from the right (X), from below (Y) or from the
    /// front (Z), with `b` up for X and Z.
    pub fn point(self, a: f64, b: f64, t: f64) -> W3 {
        match self {
            Axis::X => [t, b, a],
            Axis::Y => [a, t, b],
            Axis::Z => [a, b, t],
        }
    }

    /// Inverse of [`Axis::point`]: `(a, b, t)`.
    pub fn coords(self, p: W3) -> (f64, f64, f64) {
        match self {
            Axis::X => (p[2], p[1], p[0]),
            Axis::Y => (p[0], p[2], p[1]),
            Axis::Z => (p[0], p[1], p[2]),
        }
    }

    pub fn unit(self) -> W3 {
        match self {
            Axis::X => [1.0, 0.0, 0.0],
            Axis::Y => [0.0, 1.0, 0.0],
            Axis::Z => [0.0, 0.0, 1.0],
        }
    }

    pub fn index(self) -> usize {
        match self {
            Axis::X => 0,
            Axis::Y => 1,
            Axis::Z => 2,
        }
    }
}

/// A planar profile in an axis' profile coordinates `(a, b)`.
#[derive(Clone, Debug, PartialEq)]
pub enum Profile {
    /// A rectangle centred at `c`, `w` along a and `h` along b, corners rounded by `r`.
    Rect {
        c: P2,
        w: f64,
        h: f64,
        r: f64,
    },
    Ellipse {
        c: P2,
        rx: f64,
        ry: f64,
    },
    /// Any simple polygon.
    Polygon(Vec<P2>),
    /// An outer profile with a hole.
    Holed(Box<Profile>, Box<Profile>),
}

impl Profile {
    pub fn rect(a0: f64, b0: f64, a1: f64, b1: f64) -> Profile {
        Profile::round_rect(a0, b0, a1, b1, 0.0)
    }

    pub fn round_rect(a0: f64, b0: f64, a1: f64, b1: f64, r: f64) -> Profile {
        let (w, h) = ((a1 - a0).abs(), (b1 - b0).abs());
        Profile::Rect {
            c: [0.5 * (a0 + a1), 0.5 * (b0 + b1)],
            w,
            h,
            r: r.clamp(0.0, 0.5 * w.min(h)),
        }
    }

    pub fn circle(c: P2, r: f64) -> Profile {
        Profile::Ellipse { c, rx: r, ry: r }
    }

    pub fn holed(outer: Profile, hole: Profile) -> Profile {
        Profile::Holed(Box::new(outer), Box::new(hole))
    }

    /// The outline, counter-clockwise in `(a, b)`.
    pub fn outline(&self) -> Vec<P2> {
        let mut pts = match self {
            Profile::Rect { c, w, h, r } => {
                let (x0, y0, x1, y1) = (
                    c[0] - w / 2.0,
                    c[1] - h / 2.0,
                    c[0] + w / 2.0,
                    c[1] + h / 2.0,
                );
                if *r <= 0.0 {
                    vec![[x0, y0], [x1, y0], [x1, y1], [x0, y1]]
                } else {
                    let corners = [
                        ([x1 - r, y0 + r], -90.0f64),
                        ([x1 - r, y1 - r], 0.0),
                        ([x0 + r, y1 - r], 90.0),
                        ([x0 + r, y0 + r], 180.0),
                    ];
                    let mut p = Vec::new();
                    for (cc, a0) in corners {
                        for k in 0..=CORNER_SEGMENTS {
                            let a = (a0 + 90.0 * k as f64 / CORNER_SEGMENTS as f64).to_radians();
                            p.push([cc[0] + r * a.cos(), cc[1] + r * a.sin()]);
                        }
                    }
                    p
                }
            }
            Profile::Ellipse { c, rx, ry } => (0..ELLIPSE_SEGMENTS)
                .map(|k| {
                    let a = std::f64::consts::TAU * k as f64 / ELLIPSE_SEGMENTS as f64;
                    [c[0] + rx * a.cos(), c[1] + ry * a.sin()]
                })
                .collect(),
            Profile::Polygon(p) => p.clone(),
            Profile::Holed(o, _) => o.outline(),
        };
        if crate::plane::signed_area(&pts) < 0.0 {
            pts.reverse();
        }
        pts
    }

    /// The hole's outline, if any.
    pub fn hole(&self) -> Option<Vec<P2>> {
        match self {
            Profile::Holed(_, h) => Some(h.outline()),
            _ => None,
        }
    }

    /// Whether the profile is one convex polygon.
    pub fn is_convex(&self) -> bool {
        match self {
            Profile::Rect { .. } | Profile::Ellipse { .. } => true,
            Profile::Holed(..) => false,
            Profile::Polygon(p) => {
                let n = p.len();
                let mut sign = 0.0f64;
                for i in 0..n {
                    let (a, b, c) = (p[i], p[(i + 1) % n], p[(i + 2) % n]);
                    let cr = (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0]);
                    if cr.abs() < 1e-12 {
                        continue;
                    }
                    if sign == 0.0 {
                        sign = cr.signum();
                    } else if cr.signum() != sign {
                        return false;
                    }
                }
                true
            }
        }
    }

    /// The centre the taper scales about: the centre of the outline's bounding box.
    pub fn centre(&self) -> P2 {
        let o = self.outline();
        let s = Shape2::polygon(o).bbox();
        [0.5 * (s[0] + s[2]), 0.5 * (s[1] + s[3])]
    }

    /// Convex pieces whose union is the profile: itself when convex, else triangles.
    pub fn convex_pieces(&self) -> Vec<Vec<P2>> {
        if self.is_convex() {
            return vec![self.outline()];
        }
        let outer = self.outline();
        let hole = self.hole();
        let mut flat: Vec<f64> = outer.iter().flat_map(|p| [p[0], p[1]]).collect();
        let mut holes = Vec::new();
        if let Some(h) = &hole {
            holes.push(outer.len());
            flat.extend(h.iter().flat_map(|p| [p[0], p[1]]));
        }
        let pts: Vec<P2> = outer.iter().chain(hole.iter().flatten()).copied().collect();
        match earcutr::earcut(&flat, &holes, 2) {
            Ok(tri) if !tri.is_empty() => tri
                .chunks(3)
                .map(|t| vec![pts[t[0]], pts[t[1]], pts[t[2]]])
                .collect(),
            _ => vec![convex_hull(&outer)],
        }
    }

    /// The profile as a planar shape (with its hole).
    pub fn shape(&self) -> Shape2 {
        let mut s = Shape2::polygon(self.outline());
        if let Some(mut h) = self.hole() {
            h.reverse();
            s.contours.push(h);
        }
        s
    }

    fn mapped(&self, f: &dyn Fn(P2) -> P2, mirror: bool) -> Profile {
        match self {
            Profile::Rect { c, w, h, r } => Profile::Rect {
                c: f(*c),
                w: *w,
                h: *h,
                r: *r,
            },
            Profile::Ellipse { c, rx, ry } => Profile::Ellipse {
                c: f(*c),
                rx: *rx,
                ry: *ry,
            },
            Profile::Polygon(p) => {
                let mut q: Vec<P2> = p.iter().map(|&x| f(x)).collect();
                if mirror {
                    q.reverse();
                }
                Profile::Polygon(q)
            }
            Profile::Holed(o, h) => {
                Profile::Holed(Box::new(o.mapped(f, mirror)), Box::new(h.mapped(f, mirror)))
            }
        }
    }
}

/// One solid of the world frame.
#[derive(Clone, Debug, PartialEq)]
pub enum Solid {
    /// `profile` swept along `axis` from `lo` to `hi`; the profile is scaled by `taper`
    /// about its centre at `hi` (1 for a prism; a cone's tip is a small taper).
    Prism {
        axis: Axis,
        profile: Profile,
        lo: f64,
        hi: f64,
        taper: f64,
    },
    /// An axis-aligned ellipsoid: centre and semi-axes.
    Ellipsoid { c: W3, r: W3 },
}

impl Solid {
    /// The convex pieces whose union is the solid, as vertex sets.
    pub fn pieces(&self) -> Vec<Vec<W3>> {
        match self {
            Solid::Prism {
                axis,
                profile,
                lo,
                hi,
                taper,
            } => {
                let c = profile.centre();
                profile
                    .convex_pieces()
                    .into_iter()
                    .map(|piece| {
                        let mut v = Vec::with_capacity(2 * piece.len());
                        for p in &piece {
                            v.push(axis.point(p[0], p[1], *lo));
                        }
                        for p in &piece {
                            let q = [c[0] + taper * (p[0] - c[0]), c[1] + taper * (p[1] - c[1])];
                            v.push(axis.point(q[0], q[1], *hi));
                        }
                        v
                    })
                    .collect()
            }
            Solid::Ellipsoid { c, r } => {
                let mut v = Vec::new();
                for i in 0..=SPHERE_RINGS {
                    let th = std::f64::consts::PI * i as f64 / SPHERE_RINGS as f64;
                    for j in 0..SPHERE_SEGMENTS {
                        let ph = std::f64::consts::TAU * j as f64 / SPHERE_SEGMENTS as f64;
                        v.push([
                            c[0] + r[0] * th.sin() * ph.cos(),
                            c[1] + r[1] * th.cos(),
                            c[2] + r[2] * th.sin() * ph.sin(),
                        ]);
                    }
                }
                vec![v]
            }
        }
    }

    /// The axis-aligned bounding box `(min, max)`.
    pub fn bounds(&self) -> (W3, W3) {
        let mut lo = [f64::INFINITY; 3];
        let mut hi = [-f64::INFINITY; 3];
        match self {
            Solid::Ellipsoid { c, r } => {
                for k in 0..3 {
                    lo[k] = c[k] - r[k];
                    hi[k] = c[k] + r[k];
                }
            }
            _ => {
                for p in self.pieces().iter().flatten() {
                    for k in 0..3 {
                        lo[k] = lo[k].min(p[k]);
                        hi[k] = hi[k].max(p[k]);
                    }
                }
            }
        }
        (lo, hi)
    }

    /// The solid moved by `t`.
    pub fn translated(&self, t: W3) -> Solid {
        match self {
            Solid::Prism {
                axis,
                profile,
                lo,
                hi,
                taper,
            } => {
                let (da, db, dt) = axis.coords(t);
                Solid::Prism {
                    axis: *axis,
                    profile: profile.mapped(&|p| [p[0] + da, p[1] + db], false),
                    lo: lo + dt,
                    hi: hi + dt,
                    taper: *taper,
                }
            }
            Solid::Ellipsoid { c, r } => Solid::Ellipsoid {
                c: [c[0] + t[0], c[1] + t[1], c[2] + t[2]],
                r: *r,
            },
        }
    }

    /// The mirror image in the plane `coordinate[axis] = at` (a left leg from a right one).
    pub fn mirrored(&self, mirror: Axis, at: f64) -> Solid {
        match self {
            Solid::Prism {
                axis,
                profile,
                lo,
                hi,
                taper,
            } => {
                if *axis == mirror {
                    let (a, b) = (2.0 * at - hi, 2.0 * at - lo);
                    // A tapered prism flips its taper end: keep it a prism from lo to hi
                    // with the taper at the other end by swapping the profile scale.
                    if (*taper - 1.0).abs() < 1e-12 {
                        Solid::Prism {
                            axis: *axis,
                            profile: profile.clone(),
                            lo: a,
                            hi: b,
                            taper: 1.0,
                        }
                    } else {
                        let c = profile.centre();
                        let t = *taper;
                        Solid::Prism {
                            axis: *axis,
                            profile: profile.mapped(
                                &|p| [c[0] + t * (p[0] - c[0]), c[1] + t * (p[1] - c[1])],
                                false,
                            ),
                            lo: a,
                            hi: b,
                            taper: 1.0 / t,
                        }
                    }
                } else {
                    // The mirror axis is one of the profile's: a or b flips.
                    let flip_a = matches!(
                        (axis, mirror),
                        (Axis::X, Axis::Z) | (Axis::Y, Axis::X) | (Axis::Z, Axis::X)
                    );
                    let f = move |p: P2| {
                        if flip_a {
                            [2.0 * at - p[0], p[1]]
                        } else {
                            [p[0], 2.0 * at - p[1]]
                        }
                    };
                    Solid::Prism {
                        axis: *axis,
                        profile: profile.mapped(&f, true),
                        lo: *lo,
                        hi: *hi,
                        taper: *taper,
                    }
                }
            }
            Solid::Ellipsoid { c, r } => {
                let mut c = *c;
                c[mirror.index()] = 2.0 * at - c[mirror.index()];
                Solid::Ellipsoid { c, r: *r }
            }
        }
    }

    /// Whether the solid is round across the camera's view axis: an ellipsoid, or a
    /// prism of a round profile (an ellipse, or a rectangle rounded by at least a third
    /// of its shorter side) seen from the side, or a cone. What the profile truth calls
    /// `round`.
    pub fn is_round_in(&self, camera: &Camera) -> bool {
        match self {
            Solid::Ellipsoid { .. } => true,
            Solid::Prism {
                axis,
                profile,
                taper,
                ..
            } => {
                let along = dot(axis.unit(), camera.w()).abs();
                let round_profile = match profile {
                    Profile::Ellipse { .. } => true,
                    Profile::Rect { w, h, r, .. } => *r >= w.min(*h) / 3.0,
                    Profile::Holed(o, _) => matches!(**o, Profile::Ellipse { .. }),
                    Profile::Polygon(_) => false,
                };
                (round_profile && along < 0.9) || ((taper - 1.0).abs() > 0.2 && along > 0.9)
            }
        }
    }

    /// The solid's projection onto the camera's image plane (camera units: x right, y
    /// down) and its depth range `[w0, w1]` along the camera's `w` (towards the viewer).
    pub fn project(&self, camera: &Camera) -> (Projected, f64, f64) {
        let pieces = self.pieces();
        let (mut w0, mut w1) = (f64::INFINITY, -f64::INFINITY);
        for p in pieces.iter().flatten() {
            let w = camera.depth(*p);
            w0 = w0.min(w);
            w1 = w1.max(w);
        }
        if let Solid::Ellipsoid { c, r } = self {
            let cw = camera.depth(*c);
            let w = camera.w();
            let e = ((r[0] * w[0]).powi(2) + (r[1] * w[1]).powi(2) + (r[2] * w[2]).powi(2)).sqrt();
            w0 = cw - e;
            w1 = cw + e;
        }
        (self.outline_in(camera, &pieces), w0, w1)
    }

    fn outline_in(&self, camera: &Camera, pieces: &[Vec<W3>]) -> Projected {
        match self {
            Solid::Ellipsoid { c, r } => {
                if let Some((ax, ay)) = camera.image_axes() {
                    let p = camera.image(*c);
                    return Projected::Ellipse {
                        cx: p[0],
                        cy: p[1],
                        rx: r[ax],
                        ry: r[ay],
                    };
                }
            }
            Solid::Prism {
                axis,
                profile,
                lo,
                hi,
                taper,
            } => {
                let along = dot(axis.unit(), camera.w());
                if along.abs() > 1.0 - 1e-9 && camera.image_axes().is_some() {
                    // Seen along its axis: the larger end's profile, exactly.
                    let t = if (taper - 1.0).abs() < 1e-12 {
                        1.0
                    } else {
                        taper.max(1.0)
                    };
                    let at = if *taper > 1.0 { *hi } else { *lo };
                    let c = profile.centre();
                    let map = |p: P2| -> P2 {
                        let q = [c[0] + t * (p[0] - c[0]), c[1] + t * (p[1] - c[1])];
                        let i = camera.image(axis.point(q[0], q[1], at));
                        [i[0], i[1]]
                    };
                    return match profile {
                        Profile::Rect { c, w, h, r } => {
                            let cc = map(*c);
                            let ex = map([c[0] + w / 2.0, c[1]]);
                            let (iw, ih) = if (ex[0] - cc[0]).abs() > (ex[1] - cc[1]).abs() {
                                (w * t, h * t)
                            } else {
                                (h * t, w * t)
                            };
                            Projected::Rect {
                                x: cc[0] - iw / 2.0,
                                y: cc[1] - ih / 2.0,
                                w: iw,
                                h: ih,
                                r: r * t,
                            }
                        }
                        Profile::Ellipse { c, rx, ry } => {
                            let cc = map(*c);
                            let ex = map([c[0] + rx, c[1]]);
                            let (irx, iry) = if (ex[0] - cc[0]).abs() > (ex[1] - cc[1]).abs() {
                                (rx * t, ry * t)
                            } else {
                                (ry * t, rx * t)
                            };
                            Projected::Ellipse {
                                cx: cc[0],
                                cy: cc[1],
                                rx: irx,
                                ry: iry,
                            }
                        }
                        _ => Projected::Shape(profile.shape().map(map)),
                    };
                }
            }
        }
        let hulls: Vec<Shape2> = pieces
            .iter()
            .map(|piece| {
                let pts: Vec<P2> = piece
                    .iter()
                    .map(|&p| {
                        let i = camera.image(p);
                        [i[0], i[1]]
                    })
                    .collect();
                Shape2::polygon(convex_hull(&pts))
            })
            .filter(|s| s.contours[0].len() >= 3)
            .collect();
        match hulls.len() {
            0 => Projected::Shape(Shape2::default()),
            1 => Projected::Shape(hulls.into_iter().next().expect("one hull")),
            _ => Projected::Shape(Shape2::union_all(&hulls)),
        }
    }
}

/// A solid's outline on the image plane: a primitive where the projection is one, so the
/// clipart can write `rect` and `ellipse` elements as real clipart does.
#[derive(Clone, Debug, PartialEq)]
pub enum Projected {
    Rect {
        x: f64,
        y: f64,
        w: f64,
        h: f64,
        r: f64,
    },
    Ellipse {
        cx: f64,
        cy: f64,
        rx: f64,
        ry: f64,
    },
    Shape(Shape2),
}

impl Projected {
    /// The outline as a planar shape.
    pub fn shape(&self) -> Shape2 {
        match self {
            Projected::Rect { x, y, w, h, r } => {
                Profile::round_rect(*x, *y, x + w, y + h, *r).shape()
            }
            Projected::Ellipse { cx, cy, rx, ry } => Profile::Ellipse {
                c: [*cx, *cy],
                rx: *rx,
                ry: *ry,
            }
            .shape(),
            Projected::Shape(s) => s.clone(),
        }
    }

    /// The outline under `x ↦ s·x + t`.
    pub fn scaled(&self, s: f64, t: P2) -> Projected {
        match self {
            Projected::Rect { x, y, w, h, r } => Projected::Rect {
                x: s * x + t[0],
                y: s * y + t[1],
                w: s * w,
                h: s * h,
                r: s * r,
            },
            Projected::Ellipse { cx, cy, rx, ry } => Projected::Ellipse {
                cx: s * cx + t[0],
                cy: s * cy + t[1],
                rx: s * rx,
                ry: s * ry,
            },
            Projected::Shape(sh) => {
                Projected::Shape(sh.map(|p| [s * p[0] + t[0], s * p[1] + t[1]]))
            }
        }
    }
}

pub fn dot(a: W3, b: W3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

#[cfg(test)]
mod tests {
    use super::*;
    use clipflip_geom::View;

    fn cuboid(lo: W3, hi: W3) -> Solid {
        Solid::Prism {
            axis: Axis::Z,
            profile: Profile::rect(lo[0], lo[1], hi[0], hi[1]),
            lo: lo[2],
            hi: hi[2],
            taper: 1.0,
        }
    }

    #[test]
    fn a_box_projects_to_its_faces_from_every_axis_view() {
        let b = cuboid([0.0, 0.0, -5.0], [10.0, 20.0, 5.0]);
        let (p, w0, w1) = b.project(&Camera::axis(View::Front));
        assert!(matches!(p, Projected::Rect { .. }));
        assert!((p.shape().area() - 200.0).abs() < 1e-9);
        assert_eq!((w0, w1), (-5.0, 5.0));
        let (p, w0, w1) = b.project(&Camera::axis(View::Right));
        assert!(
            (p.shape().area() - 200.0).abs() < 1e-9,
            "{}",
            p.shape().area()
        );
        assert_eq!((w0, w1), (0.0, 10.0));
        let (p, w0, w1) = b.project(&Camera::axis(View::Top));
        assert!((p.shape().area() - 100.0).abs() < 1e-9);
        assert_eq!((w0, w1), (0.0, 20.0));
    }

    #[test]
    fn a_wheel_is_a_circle_from_the_side_and_a_bar_from_the_front() {
        let wheel = Solid::Prism {
            axis: Axis::X,
            profile: Profile::circle([0.0, 5.0], 5.0),
            lo: 10.0,
            hi: 12.0,
            taper: 1.0,
        };
        let (p, w0, w1) = wheel.project(&Camera::axis(View::Right));
        assert!(matches!(p, Projected::Ellipse { rx, ry, .. } if rx == 5.0 && ry == 5.0));
        assert_eq!((w0, w1), (10.0, 12.0));
        let (p, _, _) = wheel.project(&Camera::axis(View::Front));
        assert!((p.shape().area() - 20.0).abs() < 0.1);
        assert!(wheel.is_round_in(&Camera::axis(View::Front)));
        assert!(!wheel.is_round_in(&Camera::axis(View::Right)));
    }

    #[test]
    fn a_ring_keeps_its_hole_along_its_axis_and_mirrors_stay_closed() {
        let ring = Solid::Prism {
            axis: Axis::Z,
            profile: Profile::holed(
                Profile::circle([0.0, 0.0], 10.0),
                Profile::circle([0.0, 0.0], 6.0),
            ),
            lo: 0.0,
            hi: 2.0,
            taper: 1.0,
        };
        let (p, _, _) = ring.project(&Camera::axis(View::Front));
        let s = p.shape();
        assert_eq!(s.contours.len(), 2);
        let want = std::f64::consts::PI * (100.0 - 36.0);
        assert!((s.area() - want).abs() < 0.03 * want);
        let turned = Camera::turned(View::Front, 30.0, 20.0);
        let (p, _, _) = ring.project(&turned);
        assert!(p.shape().area() > 0.5 * want);
        let m = cuboid([1.0, 0.0, 0.0], [3.0, 1.0, 1.0]).mirrored(Axis::X, 0.0);
        assert_eq!(m.bounds(), ([-3.0, 0.0, 0.0], [-1.0, 1.0, 1.0]));
    }
}
