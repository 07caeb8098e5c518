//! An assembly of 3D parts, and the builder the category grammars write them with.
//!
//! Conventions of every grammar: world units of about 100 for the object's largest
//! extent, the object standing on `y = 0`, centred on `x = 0` and `z = 0`, its front
//! towards +Z (a vehicle's front, a chair's seat edge, a building's door), its left-right
//! symmetry plane `x = 0` where it has one.

use clipflip_geom::Rng;

use crate::palette::{Mat, Palette, Theme};
use crate::solid::{Axis, Profile, Solid, W3};

/// One 3D part.
#[derive(Clone, Debug, PartialEq)]
pub struct Part {
    /// What it is (`seat`, `wheel_fl`); becomes the element id where drawings carry ids.
    pub name: String,
    pub solid: Solid,
    pub mat: Mat,
}

/// A generated object.
#[derive(Clone, Debug, PartialEq)]
pub struct Object {
    /// The category (`chair`, `car`…).
    pub category: &'static str,
    /// The category group held out together (`seats`, `road_vehicles`…).
    pub group: &'static str,
    pub parts: Vec<Part>,
    pub palette: Palette,
}

impl Object {
    /// The bounding box of every part.
    pub fn bounds(&self) -> (W3, W3) {
        let mut lo = [f64::INFINITY; 3];
        let mut hi = [-f64::INFINITY; 3];
        for p in &self.parts {
            let (a, b) = p.solid.bounds();
            for k in 0..3 {
                lo[k] = lo[k].min(a[k]);
                hi[k] = hi[k].max(b[k]);
            }
        }
        (lo, hi)
    }
}

/// A face of a part's bounding box, for details drawn on it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Face {
    /// +Z; face coordinates `(x, y)`.
    Front,
    /// −Z; `(x, y)`.
    Back,
    /// +X; `(z, y)`.
    Right,
    /// −X; `(z, y)`.
    Left,
    /// +Y; `(x, z)`.
    Top,
    /// −Y; `(x, z)`.
    Bottom,
}

impl Face {
    fn axis(self) -> Axis {
        match self {
            Face::Front | Face::Back => Axis::Z,
            Face::Right | Face::Left => Axis::X,
            Face::Top | Face::Bottom => Axis::Y,
        }
    }

    fn positive(self) -> bool {
        matches!(self, Face::Front | Face::Right | Face::Top)
    }
}

/// Builds one object part by part. Every method that adds a part returns its index.
pub struct Builder<'r> {
    rng: &'r mut Rng,
    parts: Vec<Part>,
    palette: Palette,
}

impl<'r> Builder<'r> {
    /// A builder with a random palette of `theme`.
    pub fn new(rng: &'r mut Rng, theme: Theme) -> Builder<'r> {
        let palette = Palette::random(rng, theme);
        Builder {
            rng,
            parts: Vec::new(),
            palette,
        }
    }

    pub fn palette_mut(&mut self) -> &mut Palette {
        &mut self.palette
    }

    pub fn rng(&mut self) -> &mut Rng {
        self.rng
    }

    /// Uniform in `[lo, hi)`.
    pub fn r(&mut self, lo: f64, hi: f64) -> f64 {
        self.rng.range(lo, hi)
    }

    /// True with probability `p`.
    pub fn chance(&mut self, p: f64) -> bool {
        self.rng.unit() < p
    }

    /// Uniform integer in `lo..=hi`.
    pub fn int(&mut self, lo: usize, hi: usize) -> usize {
        lo + self.rng.below(hi + 1 - lo)
    }

    /// One of `items`, uniformly.
    pub fn pick<T: Copy>(&mut self, items: &[T]) -> T {
        items[self.rng.below(items.len())]
    }

    pub fn len(&self) -> usize {
        self.parts.len()
    }

    pub fn is_empty(&self) -> bool {
        self.parts.is_empty()
    }

    pub fn part(&self, i: usize) -> &Part {
        &self.parts[i]
    }

    /// The bounding box `(min, max)` of part `i`.
    pub fn bounds(&self, i: usize) -> (W3, W3) {
        self.parts[i].solid.bounds()
    }

    /// Adds any solid.
    pub fn solid(&mut self, name: &str, mat: Mat, solid: Solid) -> usize {
        self.parts.push(Part {
            name: name.to_string(),
            solid,
            mat,
        });
        self.parts.len() - 1
    }

    /// An axis-aligned box between two corners.
    pub fn cuboid(&mut self, name: &str, mat: Mat, min: W3, max: W3) -> usize {
        self.rounded(name, mat, Axis::Z, min, max, 0.0)
    }

    /// A box whose edges along `axis` are rounded by `r` (seen along `axis`, a rounded
    /// rectangle).
    pub fn rounded(&mut self, name: &str, mat: Mat, axis: Axis, min: W3, max: W3, r: f64) -> usize {
        let (a0, b0, t0) = axis.coords(min);
        let (a1, b1, t1) = axis.coords(max);
        let profile = Profile::round_rect(a0.min(a1), b0.min(b1), a0.max(a1), b0.max(b1), r);
        self.solid(
            name,
            mat,
            Solid::Prism {
                axis,
                profile,
                lo: t0.min(t1),
                hi: t0.max(t1),
                taper: 1.0,
            },
        )
    }

    /// A cylinder along `axis` centred at `centre`, of radius `r` and length `len`.
    pub fn cylinder(
        &mut self,
        name: &str,
        mat: Mat,
        axis: Axis,
        centre: W3,
        r: f64,
        len: f64,
    ) -> usize {
        self.elliptic_cylinder(name, mat, axis, centre, [r, r], len)
    }

    /// A cylinder of elliptic section, semi-axes `r = [ra, rb]` in the axis' profile
    /// coordinates.
    pub fn elliptic_cylinder(
        &mut self,
        name: &str,
        mat: Mat,
        axis: Axis,
        centre: W3,
        r: [f64; 2],
        len: f64,
    ) -> usize {
        let (a, b, t) = axis.coords(centre);
        self.solid(
            name,
            mat,
            Solid::Prism {
                axis,
                profile: Profile::Ellipse {
                    c: [a, b],
                    rx: r[0],
                    ry: r[1],
                },
                lo: t - len / 2.0,
                hi: t + len / 2.0,
                taper: 1.0,
            },
        )
    }

    /// A ring (a tube) along `axis`: outer radius `r`, hole radius `r_in`.
    #[allow(clippy::too_many_arguments)]
    pub fn tube(
        &mut self,
        name: &str,
        mat: Mat,
        axis: Axis,
        centre: W3,
        r: f64,
        r_in: f64,
        len: f64,
    ) -> usize {
        let (a, b, t) = axis.coords(centre);
        self.solid(
            name,
            mat,
            Solid::Prism {
                axis,
                profile: Profile::holed(
                    Profile::circle([a, b], r),
                    Profile::circle([a, b], r_in.min(0.95 * r)),
                ),
                lo: t - len / 2.0,
                hi: t + len / 2.0,
                taper: 1.0,
            },
        )
    }

    /// A frustum along `axis` from `lo` (radius `r_lo`) to `hi` (radius `r_hi`), its axis
    /// through profile point `c` (a cone when `r_hi` is small; a lamp shade, a bucket).
    #[allow(clippy::too_many_arguments)]
    pub fn cone(
        &mut self,
        name: &str,
        mat: Mat,
        axis: Axis,
        c: [f64; 2],
        r_lo: f64,
        r_hi: f64,
        lo: f64,
        hi: f64,
    ) -> usize {
        let r_lo = r_lo.max(1e-3);
        self.solid(
            name,
            mat,
            Solid::Prism {
                axis,
                profile: Profile::circle(c, r_lo),
                lo,
                hi,
                taper: (r_hi.max(1e-3)) / r_lo,
            },
        )
    }

    /// A tapered box: the rectangle `[a0, a1] × [b0, b1]` at `lo`, scaled by `taper` about
    /// its centre at `hi`.
    #[allow(clippy::too_many_arguments)]
    pub fn tapered(
        &mut self,
        name: &str,
        mat: Mat,
        axis: Axis,
        rect: [f64; 4],
        lo: f64,
        hi: f64,
        taper: f64,
    ) -> usize {
        self.solid(
            name,
            mat,
            Solid::Prism {
                axis,
                profile: Profile::rect(rect[0], rect[1], rect[2], rect[3]),
                lo,
                hi,
                taper,
            },
        )
    }

    /// An ellipsoid: centre and semi-axes.
    pub fn ellipsoid(&mut self, name: &str, mat: Mat, c: W3, r: W3) -> usize {
        self.solid(name, mat, Solid::Ellipsoid { c, r })
    }

    /// A polygon `profile` (axis profile coordinates, see [`Axis::point`]) swept along
    /// `axis` from `lo` to `hi`: a roof, a car body seen from the side, a boat's hull.
    pub fn prism(
        &mut self,
        name: &str,
        mat: Mat,
        axis: Axis,
        profile: Vec<[f64; 2]>,
        lo: f64,
        hi: f64,
    ) -> usize {
        self.solid(
            name,
            mat,
            Solid::Prism {
                axis,
                profile: Profile::Polygon(profile),
                lo,
                hi,
                taper: 1.0,
            },
        )
    }

    /// Any profile swept along `axis`.
    pub fn sweep(
        &mut self,
        name: &str,
        mat: Mat,
        axis: Axis,
        profile: Profile,
        lo: f64,
        hi: f64,
    ) -> usize {
        self.solid(
            name,
            mat,
            Solid::Prism {
                axis,
                profile,
                lo,
                hi,
                taper: 1.0,
            },
        )
    }

    /// Adds the mirror image of part `i` in the plane `coordinate[axis] = at`, named
    /// `name`.
    pub fn mirror(&mut self, i: usize, name: &str, axis: Axis, at: f64) -> usize {
        let p = self.parts[i].clone();
        self.solid(name, p.mat, p.solid.mirrored(axis, at))
    }

    /// Adds the mirror image of part `i` in the symmetry plane `x = 0`.
    pub fn mirror_x(&mut self, i: usize, name: &str) -> usize {
        self.mirror(i, name, Axis::X, 0.0)
    }

    /// Adds a copy of part `i` moved by `t`.
    pub fn copy(&mut self, i: usize, name: &str, t: W3) -> usize {
        let p = self.parts[i].clone();
        self.solid(name, p.mat, p.solid.translated(t))
    }

    /// A detail plate `t` thick on a face of part `i`'s bounding box: the rectangle
    /// `rect = [a0, b0, a1, b1]` in the face's coordinates (world units, see [`Face`]),
    /// corners rounded by `r`. Windows, doors, screens, labels, stripes.
    #[allow(clippy::too_many_arguments)]
    pub fn panel(
        &mut self,
        name: &str,
        mat: Mat,
        i: usize,
        face: Face,
        rect: [f64; 4],
        r: f64,
        t: f64,
    ) -> usize {
        let profile = Profile::round_rect(rect[0], rect[1], rect[2], rect[3], r);
        self.on_face(name, mat, i, face, profile, t)
    }

    /// A round detail (a knob, a porthole, a button) of radius `radius` at face
    /// coordinates `c`, `t` thick.
    #[allow(clippy::too_many_arguments)]
    pub fn knob(
        &mut self,
        name: &str,
        mat: Mat,
        i: usize,
        face: Face,
        c: [f64; 2],
        radius: f64,
        t: f64,
    ) -> usize {
        self.on_face(name, mat, i, face, Profile::circle(c, radius), t)
    }

    /// Any profile as a detail `t` thick on a face of part `i`'s bounding box.
    pub fn on_face(
        &mut self,
        name: &str,
        mat: Mat,
        i: usize,
        face: Face,
        profile: Profile,
        t: f64,
    ) -> usize {
        let (lo, hi) = self.parts[i].solid.bounds();
        let axis = face.axis();
        let k = axis.index();
        let (from, to) = if face.positive() {
            (hi[k], hi[k] + t)
        } else {
            (lo[k] - t, lo[k])
        };
        self.sweep(name, mat, axis, profile, from, to)
    }

    /// The finished object.
    pub fn finish(self, category: &'static str, group: &'static str) -> Object {
        Object {
            category,
            group,
            parts: self.parts,
            palette: self.palette,
        }
    }
}
