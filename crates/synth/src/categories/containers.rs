//! Containers: mugs, bottles, cardboard boxes, trash bins, suitcases and buckets.

use clipflip_geom::Rgba;

use crate::object::{Builder, Face};
use crate::palette::{Mat, Theme};
use crate::solid::{Axis, Profile, Solid};

use super::Category;

pub(super) const CATEGORIES: &[Category] = &[
    Category::new("mug", "containers", Theme::Bright, mug),
    Category::new("bottle", "containers", Theme::Bright, bottle),
    Category::new("box", "containers", Theme::Wood, cardboard_box),
    Category::new("bin", "containers", Theme::Bright, bin),
    Category::new("suitcase", "containers", Theme::Bright, suitcase),
    Category::new("bucket", "containers", Theme::Bright, bucket),
];

fn fixed(c: u32) -> Mat {
    Mat::Fixed(Rgba::rgb((c >> 16) as u8, (c >> 8) as u8, c as u8))
}

/// A body of revolution along Y whose radius at height `y` is `radius(y)`, from `y0` to
/// `y1`, hollow with a `wall` when given (a mug's, a bucket's wall, open at the top). It
/// is cut into stacked frusta at `cuts` (the tops of the bands round it) so that a band is
/// painted over the frustum it sits on even where the body flares out above it. Returns
/// the frusta from the bottom up, with their height ranges.
#[allow(clippy::too_many_arguments)]
fn frusta(
    b: &mut Builder,
    name: &str,
    mat: Mat,
    radius: &dyn Fn(f64) -> f64,
    y0: f64,
    y1: f64,
    cuts: &[f64],
    wall: Option<f64>,
) -> Vec<(f64, f64, usize)> {
    let mut ys = vec![y0];
    let mut inner: Vec<f64> = cuts
        .iter()
        .copied()
        .filter(|&c| c > y0 + 1.0 && c < y1 - 1.0)
        .collect();
    inner.sort_by(f64::total_cmp);
    for c in inner {
        if c > ys[ys.len() - 1] + 1.0 {
            ys.push(c);
        }
    }
    ys.push(y1);
    let mut out = Vec::new();
    for k in 0..ys.len() - 1 {
        let (lo, hi) = (ys[k], ys[k + 1]);
        let r = radius(lo);
        let outer = Profile::circle([0.0, 0.0], r);
        let profile = match wall {
            Some(w) => Profile::holed(outer, Profile::circle([0.0, 0.0], r - w)),
            None => outer,
        };
        let part = if k == 0 {
            name.to_string()
        } else {
            format!("{name}_{}", k + 1)
        };
        let i = b.solid(
            &part,
            mat,
            Solid::Prism {
                axis: Axis::Y,
                profile,
                lo,
                hi,
                taper: radius(hi) / r,
            },
        );
        out.push((lo, hi, i));
    }
    out
}

/// A band round a body of revolution whose radius at height `y` is `radius(y)`, from
/// `y0` to `y1`, standing out by `out`; a ring when the body is hollow with a `wall`.
#[allow(clippy::too_many_arguments)]
fn band(
    b: &mut Builder,
    name: &str,
    mat: Mat,
    radius: &dyn Fn(f64) -> f64,
    y0: f64,
    y1: f64,
    out: f64,
    wall: Option<f64>,
) -> usize {
    let r = radius(y0) + out;
    let outer = Profile::circle([0.0, 0.0], r);
    let profile = match wall {
        Some(w) => Profile::holed(outer, Profile::circle([0.0, 0.0], radius(y0) - w)),
        None => outer,
    };
    b.solid(
        name,
        mat,
        Solid::Prism {
            axis: Axis::Y,
            profile,
            lo: y0,
            hi: y1,
            taper: (radius(y1) + out) / r,
        },
    )
}

/// Points of an elliptic arc about `c`, angles in degrees.
fn arc(c: [f64; 2], rx: f64, ry: f64, a0: f64, a1: f64, n: usize) -> Vec<[f64; 2]> {
    (0..=n)
        .map(|k| {
            let a = (a0 + (a1 - a0) * k as f64 / n as f64).to_radians();
            [c[0] + rx * a.cos(), c[1] + ry * a.sin()]
        })
        .collect()
}

/// A bent strip (a handle, a bail): the elliptic arc band between radii `(rx, ry)` and
/// `(rx - t, ry - t)` about `c`, from `a0` to `a1` degrees.
fn strip(c: [f64; 2], rx: f64, ry: f64, t: f64, a0: f64, a1: f64) -> Vec<[f64; 2]> {
    let mut p = arc(c, rx, ry, a0, a1, 20);
    let mut q = arc(c, rx - t, ry - t, a0, a1, 20);
    q.reverse();
    p.extend(q);
    p
}

/// A heart centred at `c`, `s` wide.
fn heart(c: [f64; 2], s: f64) -> Vec<[f64; 2]> {
    (0..32)
        .map(|k| {
            let t = std::f64::consts::TAU * k as f64 / 32.0;
            let x = 16.0 * t.sin().powi(3);
            let y =
                13.0 * t.cos() - 5.0 * (2.0 * t).cos() - 2.0 * (3.0 * t).cos() - (4.0 * t).cos();
            [c[0] + s * x / 34.0, c[1] + s * y / 34.0]
        })
        .collect()
}

/// A five-pointed star centred at `c` of outer radius `r`.
fn star(c: [f64; 2], r: f64) -> Vec<[f64; 2]> {
    (0..10)
        .map(|k| {
            let a = (90.0 + 36.0 * k as f64).to_radians();
            let rr = if k % 2 == 0 { r } else { 0.42 * r };
            [c[0] + rr * a.cos(), c[1] + rr * a.sin()]
        })
        .collect()
}

/// A mug: a round (or flared) shell holding a drink, a ring or D handle, optional bands,
/// a decal on the front and a saucer.
fn mug(b: &mut Builder) {
    let h = b.r(55.0, 75.0);
    let r = h * b.r(0.34, 0.48);
    let wall = r * b.r(0.07, 0.12);
    let taper = if b.chance(0.3) { b.r(1.05, 1.18) } else { 1.0 };
    let body_mat = b.pick(&[
        Mat::Main,
        Mat::Main,
        Mat::Main,
        fixed(0xE1E8ED),
        Mat::Accent,
    ]);
    // A saucer under it.
    let y0 = if b.chance(0.25) {
        let st = b.r(2.5, 4.0);
        let sr = r * b.r(1.3, 1.55);
        let saucer_mat = b.pick(&[body_mat, fixed(0xCCD6DD), Mat::Second]);
        b.cone(
            "saucer",
            saucer_mat,
            Axis::Y,
            [0.0, 0.0],
            sr * 0.7,
            sr,
            0.0,
            st,
        );
        st
    } else {
        0.0
    };
    let radius = move |y: f64| r * (1.0 + (taper - 1.0) * (y - y0) / h);
    // Bands round it, decided first: the body is cut at their tops.
    let n_bands = b.pick(&[0, 0, 1, 2]);
    let band_mat = b.pick(&[Mat::Accent, Mat::White, Mat::Second]);
    let bh = h * b.r(0.05, 0.12);
    let mut bands = Vec::new();
    for k in 0..n_bands {
        let y = if k == 0 {
            y0 + h * b.r(0.72, 0.85)
        } else {
            y0 + h * b.r(0.1, 0.2)
        };
        bands.push(y);
    }
    let cuts: Vec<f64> = bands.iter().map(|y| y + bh).collect();
    let body = frusta(b, "body", body_mat, &radius, y0, y0 + h, &cuts, Some(wall));
    // The drink (or the inside of an empty mug) inside the wall.
    let drink = b.pick(&[
        fixed(0x6D4C41),
        fixed(0x8D6E63),
        fixed(0xA0522D),
        fixed(0xD99E82),
        Mat::Second,
    ]);
    let level = if drink == Mat::Second {
        y0 + 2.0 * wall
    } else {
        y0 + h * b.r(0.8, 0.93)
    };
    b.cone(
        "drink",
        drink,
        Axis::Y,
        [0.0, 0.0],
        r - wall - 0.01,
        radius(level) - wall - 0.01,
        y0 + 0.5,
        level,
    );
    // The handle on the right.
    let hz = r * b.r(0.22, 0.34);
    let handle_mat = b.pick(&[body_mat, body_mat, Mat::Second]);
    let hy = y0 + h * b.r(0.45, 0.55);
    let rm = radius(hy);
    if b.chance(0.5) {
        // A ring, its inner part hidden in the wall.
        let rh = h * b.r(0.24, 0.33);
        let ht = rh * b.r(0.28, 0.4);
        b.tube(
            "handle",
            handle_mat,
            Axis::Z,
            [rm + rh * 0.35, hy, 0.0],
            rh,
            rh - ht,
            hz,
        );
    } else {
        // A D-shaped loop.
        let hh = h * b.r(0.5, 0.7);
        let hw = h * b.r(0.22, 0.32);
        let ht = hw * b.r(0.3, 0.42);
        let (x0, x1) = (rm - ht, rm + hw);
        let (ya, yb) = (hy - hh / 2.0, hy + hh / 2.0);
        let rr = b.r(0.35, 0.5) * hw;
        b.sweep(
            "handle",
            handle_mat,
            Axis::Z,
            Profile::holed(
                Profile::round_rect(x0, ya, x1, yb, rr),
                Profile::round_rect(rm, ya + ht, x1 - ht, yb - ht, (rr - ht).max(0.5)),
            ),
            -hz / 2.0,
            hz / 2.0,
        );
    }
    for (k, &y) in bands.iter().enumerate() {
        band(
            b,
            &format!("band_{k}"),
            band_mat,
            &radius,
            y,
            y + bh,
            0.35,
            Some(wall),
        );
    }
    // A decal on the front.
    if b.chance(0.55) {
        let c = [0.0, y0 + h * b.r(0.4, 0.55)];
        let s = r * b.r(0.5, 0.8);
        let decal_mat = b.pick(&[Mat::Accent, Mat::White, Mat::Dark]);
        let profile = match b.int(0, 2) {
            0 => Profile::Polygon(heart(c, s)),
            1 => Profile::Polygon(star(c, s / 2.0)),
            _ => Profile::round_rect(
                c[0] - s / 2.0,
                c[1] - s / 3.0,
                c[0] + s / 2.0,
                c[1] + s / 3.0,
                s * 0.1,
            ),
        };
        let _ = body;
        let z = radius(c[1] + s / 2.0);
        b.sweep("decal", decal_mat, Axis::Z, profile, z - 0.1, z + 0.3);
    }
}

/// A bottle: a wine bottle (shoulder, long neck, foil), a plastic bottle (ribs, screw
/// cap), a beer bottle (conical shoulder, crown cap) or a square bottle (flat label);
/// label wrapped round the body or on its face.
fn bottle(b: &mut Builder) {
    let kind = b.int(0, 3);
    let h = b.r(85.0, 100.0);
    let glass = match kind {
        1 => b.pick(&[Mat::Glass, Mat::Glass, Mat::Main]),
        3 => b.pick(&[Mat::Glass, fixed(0xA0522D), fixed(0xF4900C), Mat::Main]),
        _ => b.pick(&[
            fixed(0x3E721D),
            fixed(0x2F5B2A),
            fixed(0x8D5524),
            fixed(0x6B2737),
            Mat::Glass,
        ]),
    };
    let label_mat = b.pick(&[Mat::White, fixed(0xFFE8B6), Mat::Light, Mat::Accent]);
    let emblem = if label_mat == Mat::Accent {
        Mat::White
    } else {
        b.pick(&[Mat::Accent, Mat::Main, Mat::Dark])
    };
    let cap_mat = b.pick(&[Mat::Accent, Mat::Dark, Mat::Metal, Mat::Main, Mat::White]);
    if kind == 3 {
        // A square bottle: a flat label on a flat face.
        let w = h * b.r(0.3, 0.42);
        let d = w * b.r(0.45, 0.9);
        let bh = h * b.r(0.55, 0.65);
        let body = b.rounded(
            "body",
            glass,
            Axis::Y,
            [-w / 2.0, 0.0, -d / 2.0],
            [w / 2.0, bh, d / 2.0],
            d * 0.15,
        );
        let nr = w * b.r(0.13, 0.18);
        let sh = h * b.r(0.06, 0.14);
        b.tapered(
            "shoulder",
            glass,
            Axis::Y,
            [-w / 2.0, -d / 2.0, w / 2.0, d / 2.0],
            bh,
            bh + sh,
            (2.2 * nr / w).min(0.95),
        );
        let cap_h = h * b.r(0.08, 0.14);
        let neck_top = h - cap_h;
        b.cylinder(
            "neck",
            glass,
            Axis::Y,
            [0.0, (bh + sh + neck_top) / 2.0 - 0.5, 0.0],
            nr,
            neck_top - bh - sh + 1.0,
        );
        if b.chance(0.5) {
            b.cylinder(
                "cap",
                cap_mat,
                Axis::Y,
                [0.0, h - cap_h / 2.0, 0.0],
                nr * 1.3,
                cap_h,
            );
        } else {
            // A stopper: a collar and a round top.
            b.cylinder(
                "collar",
                cap_mat,
                Axis::Y,
                [0.0, neck_top + 1.0, 0.0],
                nr * 1.15,
                2.0,
            );
            b.ellipsoid(
                "stopper",
                cap_mat,
                [0.0, neck_top + 2.0 + (cap_h - 2.0) / 2.0, 0.0],
                [nr * 1.5, (cap_h - 2.0) / 2.0, nr * 1.5],
            );
        }
        let ly0 = bh * b.r(0.15, 0.3);
        let ly1 = bh * b.r(0.65, 0.85);
        let label = b.panel(
            "label",
            label_mat,
            body,
            Face::Front,
            [-w * 0.4, ly0, w * 0.4, ly1],
            w * 0.05,
            0.4,
        );
        let ey = 0.5 * (ly0 + ly1);
        b.knob(
            "emblem",
            emblem,
            label,
            Face::Front,
            [0.0, ey],
            w * 0.18,
            0.2,
        );
        if b.chance(0.5) {
            b.panel(
                "label_back",
                label_mat,
                body,
                Face::Back,
                [-w * 0.3, ly0, w * 0.3, ly0 + 0.5 * (ly1 - ly0)],
                w * 0.04,
                0.4,
            );
        }
        return;
    }
    let r = h * match kind {
        1 => b.r(0.16, 0.21),
        2 => b.r(0.13, 0.16),
        _ => b.r(0.13, 0.17),
    };
    let nr = r * match kind {
        1 => b.r(0.38, 0.48),
        _ => b.r(0.26, 0.34),
    };
    let bh = h * match kind {
        1 => b.r(0.55, 0.68),
        2 => b.r(0.45, 0.55),
        _ => b.r(0.5, 0.6),
    };
    b.cylinder("body", glass, Axis::Y, [0.0, bh / 2.0, 0.0], r, bh);
    // The shoulder: a dome (wine) or a cone (beer, plastic).
    let sh = match kind {
        0 => r * b.r(0.8, 1.4),
        2 => h * b.r(0.15, 0.22),
        _ => h * b.r(0.1, 0.16),
    };
    if kind == 0 {
        b.ellipsoid("shoulder", glass, [0.0, bh, 0.0], [r, sh, r]);
    } else {
        b.cone("shoulder", glass, Axis::Y, [0.0, 0.0], r, nr, bh, bh + sh);
    }
    let neck_y = if kind == 0 {
        bh + 0.6 * sh
    } else {
        bh + sh - 0.5
    };
    let cap_h = match kind {
        0 => h * b.r(0.1, 0.16),
        1 => h * b.r(0.05, 0.08),
        _ => h * b.r(0.025, 0.04),
    };
    b.cylinder(
        "neck",
        glass,
        Axis::Y,
        [0.0, (neck_y + h) / 2.0 - cap_h / 2.0, 0.0],
        nr,
        h - cap_h - neck_y + 0.5,
    );
    match kind {
        0 => {
            // A foil capsule over the neck's top.
            let foil = b.pick(&[
                Mat::Accent,
                Mat::Dark,
                Mat::Metal,
                fixed(0xC9A227),
                Mat::Main,
            ]);
            b.cylinder(
                "foil",
                foil,
                Axis::Y,
                [0.0, h - cap_h / 2.0, 0.0],
                nr + 0.4,
                cap_h,
            );
        }
        1 => {
            b.cylinder(
                "ring",
                cap_mat,
                Axis::Y,
                [0.0, h - cap_h - 0.6, 0.0],
                nr * 1.2,
                1.2,
            );
            b.cylinder(
                "cap",
                cap_mat,
                Axis::Y,
                [0.0, h - cap_h / 2.0, 0.0],
                nr * 1.12,
                cap_h,
            );
            // Ribs round the body.
            let ribs = b.int(0, 3);
            let rib_mat = b.pick(&[Mat::Light, Mat::Glass, Mat::White]);
            for k in 0..ribs {
                let y = bh * (0.1 + 0.08 * k as f64);
                b.cylinder(
                    &format!("rib_{k}"),
                    rib_mat,
                    Axis::Y,
                    [0.0, y, 0.0],
                    r + 0.3,
                    1.0,
                );
            }
        }
        _ => {
            b.cylinder(
                "crown",
                cap_mat,
                Axis::Y,
                [0.0, h - cap_h / 2.0, 0.0],
                nr * 1.15,
                cap_h,
            );
        }
    }
    // The label wrapped round the body.
    let ly0 = bh * b.r(0.15, 0.35);
    let ly1 = (ly0 + bh * b.r(0.3, 0.5)).min(bh - 1.0);
    let wrap = band(b, "label", label_mat, &|_| r, ly0, ly1, 0.3, None);
    if b.chance(0.7) {
        let ey = 0.5 * (ly0 + ly1);
        let s = (ly1 - ly0) * b.r(0.25, 0.38);
        if b.chance(0.5) {
            b.knob("emblem", emblem, wrap, Face::Front, [0.0, ey], s, 0.2);
        } else {
            b.panel(
                "emblem",
                emblem,
                wrap,
                Face::Front,
                [-r * 0.55, ey - s * 0.6, r * 0.55, ey + s * 0.6],
                0.5,
                0.2,
            );
        }
    }
    if kind != 1 && b.chance(0.4) {
        // A neck label.
        let ny = neck_y + b.r(0.1, 0.3) * (h - cap_h - neck_y);
        let nl = b.r(3.0, 6.0);
        b.cylinder(
            "neck_label",
            label_mat,
            Axis::Y,
            [0.0, ny + nl / 2.0, 0.0],
            nr + 0.3,
            nl,
        );
    }
}

/// A flap of a box hinged on the edge at `hinge` (profile coordinates), `len` long, `t`
/// thick, opened `deg` degrees out from upright towards `+a` (`side = 1`) or `−a`.
fn flap(hinge: [f64; 2], len: f64, t: f64, deg: f64, side: f64) -> Vec<[f64; 2]> {
    let (s, c) = deg.to_radians().sin_cos();
    let u = [side * s, c];
    let n = [-side * c, s];
    let p0 = hinge;
    let p1 = [p0[0] + len * u[0], p0[1] + len * u[1]];
    let p2 = [p1[0] + t * n[0], p1[1] + t * n[1]];
    let p3 = [p0[0] + t * n[0], p0[1] + t * n[1]];
    vec![p0, p1, p2, p3]
}

/// A cardboard box: closed and taped, open with its four flaps up or out, or with a lid;
/// a shipping label, arrows and hand holes on its faces.
fn cardboard_box(b: &mut Builder) {
    let kind = b.pick(&[0, 0, 1, 1, 2]);
    let w = if kind == 1 {
        b.r(60.0, 80.0)
    } else {
        b.r(70.0, 100.0)
    };
    let h = w * b.r(0.5, 0.9);
    let d = w * b.r(0.55, 0.9);
    // Cardboard tones, and a darker tone of the main colour for the inside and the
    // tape.
    if b.chance(0.8) {
        let c = b.pick(&[
            0xD4A373u32,
            0xC69C6D,
            0xE2A76F,
            0xBF8F5B,
            0xD99E82,
            0xC1945E,
        ]);
        let f = b.r(0.92, 1.06);
        b.palette_mut().main = Rgba::rgb((c >> 16) as u8, (c >> 8) as u8, c as u8).scaled(f);
    }
    let f = b.r(0.62, 0.78);
    let main = b.palette_mut().main;
    b.palette_mut().second = main.scaled(f);
    let body = b.cuboid(
        "box",
        Mat::Main,
        [-w / 2.0, 0.0, -d / 2.0],
        [w / 2.0, h, d / 2.0],
    );
    let tape_mat = b.pick(&[Mat::Second, Mat::Second, Mat::Light, Mat::Accent]);
    let mut holes = b.chance(0.35);
    match kind {
        0 => {
            // Closed: the tape over the seam between the long flaps and down two sides.
            let tw = b.r(0.12, 0.2) * d.min(w);
            let drop = h * b.r(0.15, 0.35);
            if b.chance(0.6) {
                b.panel(
                    "tape",
                    tape_mat,
                    body,
                    Face::Top,
                    [-w / 2.0, -tw / 2.0, w / 2.0, tw / 2.0],
                    0.0,
                    0.3,
                );
                for (face, name) in [(Face::Right, "tape_r"), (Face::Left, "tape_l")] {
                    b.panel(
                        name,
                        tape_mat,
                        body,
                        face,
                        [-tw / 2.0, h - drop, tw / 2.0, h],
                        0.0,
                        0.3,
                    );
                }
            } else {
                b.panel(
                    "tape",
                    tape_mat,
                    body,
                    Face::Top,
                    [-tw / 2.0, -d / 2.0, tw / 2.0, d / 2.0],
                    0.0,
                    0.3,
                );
                for (face, name) in [(Face::Front, "tape_f"), (Face::Back, "tape_b")] {
                    b.panel(
                        name,
                        tape_mat,
                        body,
                        face,
                        [-tw / 2.0, h - drop, tw / 2.0, h],
                        0.0,
                        0.3,
                    );
                }
            }
        }
        1 => {
            // Open: the inside seen from above, four flaps.
            let inside = Mat::Second;
            b.panel(
                "inside",
                inside,
                body,
                Face::Top,
                [-w / 2.0 + 1.0, -d / 2.0 + 1.0, w / 2.0 - 1.0, d / 2.0 - 1.0],
                0.0,
                0.2,
            );
            let t = 1.2;
            let fl = d / 2.0 * b.r(0.85, 1.0);
            for (side, name) in [(1.0, "flap_front"), (-1.0, "flap_back")] {
                let deg = b.r(15.0, 115.0);
                b.prism(
                    name,
                    Mat::Main,
                    Axis::X,
                    flap([side * d / 2.0, h], fl, t, deg, side),
                    -w / 2.0,
                    w / 2.0,
                );
            }
            let fs = d / 2.0 * b.r(0.7, 0.95);
            for (side, name) in [(1.0, "flap_r"), (-1.0, "flap_l")] {
                let deg = b.r(20.0, 120.0);
                b.prism(
                    name,
                    Mat::Second,
                    Axis::Z,
                    flap([side * w / 2.0, h], fs, t, deg, side),
                    -d / 2.0 + 1.0,
                    d / 2.0 - 1.0,
                );
            }
            holes = false;
        }
        _ => {
            // A lid over the top.
            let lh = h * b.r(0.12, 0.25);
            let lid_mat = b.pick(&[Mat::Main, Mat::Second, fixed(0xE1E8ED), Mat::Accent]);
            b.cuboid(
                "lid",
                lid_mat,
                [-w / 2.0 - 1.0, h - lh, -d / 2.0 - 1.0],
                [w / 2.0 + 1.0, h + 0.5, d / 2.0 + 1.0],
            );
            holes = false;
        }
    }
    // Hand holes in the short sides.
    if holes {
        let hw = d * b.r(0.25, 0.35);
        let hh = b.r(4.0, 6.0);
        let y = h * b.r(0.7, 0.8);
        for (face, name) in [(Face::Right, "hand_hole_r"), (Face::Left, "hand_hole_l")] {
            b.panel(
                name,
                Mat::Dark,
                body,
                face,
                [-hw / 2.0, y, hw / 2.0, y + hh],
                hh / 2.0,
                0.3,
            );
        }
    }
    let top = if kind == 2 { h * 0.72 } else { h };
    // A shipping label with a bar code.
    if b.chance(0.6) {
        let lw = w * b.r(0.2, 0.32);
        let lh = lw * b.r(0.55, 0.8);
        let lx = b.r(-0.3, 0.3) * w;
        let ly = (top * b.r(0.35, 0.65)).min(top - lh / 2.0 - 2.0);
        let label = b.panel(
            "label",
            Mat::White,
            body,
            Face::Front,
            [lx - lw / 2.0, ly - lh / 2.0, lx + lw / 2.0, ly + lh / 2.0],
            0.5,
            0.3,
        );
        let lines = b.int(3, 6);
        for k in 0..lines {
            let y = ly - lh * 0.35 + k as f64 * lh * 0.5 / lines as f64;
            b.panel(
                &format!("label_line_{k}"),
                Mat::Dark,
                label,
                Face::Front,
                [lx - lw * 0.38, y, lx + lw * 0.38, y + lh * 0.06],
                0.0,
                0.1,
            );
        }
    }
    // "This way up" arrows.
    if b.chance(0.4) {
        let s = (w * b.r(0.05, 0.08)).min(top * 0.12);
        let ay = top * 0.75;
        let face = b.pick(&[Face::Front, Face::Right]);
        let xs = if face == Face::Front {
            [-w * 0.35, -w * 0.35 + 2.6 * s]
        } else {
            [-s * 1.3, s * 1.3]
        };
        for (k, x) in xs.into_iter().enumerate() {
            let pts = vec![
                [x - s * 0.35, ay - s],
                [x + s * 0.35, ay - s],
                [x + s * 0.35, ay],
                [x + s, ay],
                [x, ay + s],
                [x - s, ay],
                [x - s * 0.35, ay],
            ];
            b.on_face(
                &format!("arrow_{k}"),
                Mat::Dark,
                body,
                face,
                Profile::Polygon(pts),
                0.2,
            );
        }
    }
}

/// A trash bin: a round pedal bin, a round bin with a swing-top dome, a wheelie bin or
/// a ribbed street can with a conical lid and side handles.
fn bin(b: &mut Builder) {
    let kind = b.int(0, 3);
    let body_mat = b.pick(&[Mat::Main, Mat::Main, Mat::Metal, Mat::Main, Mat::Dark]);
    let lid_mat = b.pick(&[body_mat, body_mat, Mat::Second, Mat::Metal, Mat::Dark]);
    let trim = if lid_mat == Mat::Dark || body_mat == Mat::Dark {
        Mat::Metal
    } else {
        Mat::Dark
    };
    if kind == 2 {
        wheelie_bin(b, body_mat, lid_mat);
        return;
    }
    let h = b.r(65.0, 85.0);
    let r = h * b.r(0.26, 0.36);
    let rb = r * if kind == 3 {
        b.r(0.92, 1.0)
    } else {
        b.r(0.8, 0.95)
    };
    let radius = move |y: f64| rb + (r - rb) * y / h;
    // A street can's ribs, decided first: the body is cut at their tops.
    let ribs: Vec<f64> = if kind == 3 {
        let n = b.int(2, 3);
        (0..n)
            .map(|k| h * (0.15 + 0.7 * k as f64 / (n - 1) as f64))
            .collect()
    } else {
        Vec::new()
    };
    let cuts: Vec<f64> = ribs.iter().map(|y| y + 2.0).collect();
    let segments = frusta(b, "body", body_mat, &radius, 0.0, h, &cuts, None);
    match kind {
        0 => {
            // A pedal bin: a flat lid hinged at the back, a pedal at the front.
            let lh = h * b.r(0.05, 0.09);
            b.cylinder(
                "lid",
                lid_mat,
                Axis::Y,
                [0.0, h + lh / 2.0, 0.0],
                r + 0.8,
                lh,
            );
            if b.chance(0.5) {
                b.cuboid(
                    "lid_grip",
                    trim,
                    [-r * 0.2, h + 0.5, r + 0.5],
                    [r * 0.2, h + lh - 0.5, r + 2.5],
                );
            }
            b.cuboid(
                "hinge",
                Mat::Dark,
                [-r * 0.25, h - 3.0, -r - 2.0],
                [r * 0.25, h + lh * 0.6, -r + 1.0],
            );
            let pw = r * b.r(0.4, 0.6);
            b.cuboid(
                "pedal",
                trim,
                [-pw / 2.0, 1.0, rb - 2.0],
                [pw / 2.0, 4.5, rb + 6.0],
            );
            if b.chance(0.6) {
                let base = b.pick(&[Mat::Dark, Mat::Second]);
                b.cylinder("base", base, Axis::Y, [0.0, 1.5, 0.0], rb + 0.5, 3.0);
            }
        }
        1 => {
            // A swing-top: a collar, a dome and the flap in the collar's front.
            let ch = h * b.r(0.12, 0.2);
            let collar = b.cylinder(
                "collar",
                lid_mat,
                Axis::Y,
                [0.0, h + ch / 2.0, 0.0],
                r + 0.6,
                ch,
            );
            let dh = r * b.r(0.35, 0.8);
            b.ellipsoid("dome", lid_mat, [0.0, h + ch, 0.0], [r + 0.6, dh, r + 0.6]);
            b.panel(
                "flap",
                trim,
                collar,
                Face::Front,
                [-r * 0.45, h + ch * 0.2, r * 0.45, h + ch * 0.95],
                ch * 0.15,
                0.4,
            );
        }
        _ => {
            // A street can: ribs, a conical lid with a grip, side handles.
            for (k, &y) in ribs.iter().enumerate() {
                band(
                    b,
                    &format!("rib_{k}"),
                    body_mat,
                    &radius,
                    y,
                    y + 2.0,
                    0.6,
                    None,
                );
            }
            let lh = h * b.r(0.03, 0.05);
            b.cylinder(
                "lid_rim",
                lid_mat,
                Axis::Y,
                [0.0, h + lh / 2.0, 0.0],
                r + 1.5,
                lh,
            );
            let ch = h * b.r(0.06, 0.12);
            b.cone(
                "lid",
                lid_mat,
                Axis::Y,
                [0.0, 0.0],
                r + 1.0,
                r * 0.25,
                h + lh,
                h + lh + ch,
            );
            let top = h + lh + ch;
            let gw = r * b.r(0.35, 0.5);
            b.prism(
                "lid_grip",
                Mat::Dark,
                Axis::Z,
                strip([0.0, top - 1.0], gw, gw * 0.6, 1.8, 0.0, 180.0),
                -1.5,
                1.5,
            );
            let hy = h * 0.85;
            let hr = r * b.r(0.18, 0.25);
            for (sx, a0, name) in [(1.0, -90.0, "handle_r"), (-1.0, 90.0, "handle_l")] {
                let x = sx * radius(hy);
                b.prism(
                    name,
                    Mat::Dark,
                    Axis::Z,
                    strip([x, hy], hr, hr * 0.8, 1.6, a0, a0 + 180.0),
                    -3.0,
                    3.0,
                );
            }
        }
    }
    // Details on the front: a recycling disc or a label.
    if b.chance(0.5) {
        let y = h * b.r(0.45, 0.6);
        let s = r * b.r(0.2, 0.32);
        let sign = b.pick(&[Mat::White, Mat::Accent, Mat::Light]);
        b.knob(
            "sign",
            sign,
            segments[segments.len() - 1].2,
            Face::Front,
            [0.0, y],
            s,
            0.4,
        );
    }
}

/// A wheelie bin: a tapered box, an overhanging lid, a handle bar and two wheels at the
/// back.
fn wheelie_bin(b: &mut Builder, body_mat: Mat, lid_mat: Mat) {
    let h = b.r(80.0, 100.0);
    let w = h * b.r(0.5, 0.62);
    let d = w * b.r(1.05, 1.3);
    let taper = b.r(1.08, 1.18);
    let wr = h * b.r(0.08, 0.11);
    let y0 = 2.0;
    let body = b.tapered(
        "body",
        body_mat,
        Axis::Y,
        [-w / 2.0, -d / 2.0, w / 2.0, d / 2.0],
        y0,
        h,
        taper,
    );
    let (wt, dt) = (w * taper, d * taper);
    let lt = b.r(2.5, 4.0);
    let lid = b.cuboid(
        "lid",
        lid_mat,
        [-wt / 2.0 - 1.0, h, -dt / 2.0 - 2.0],
        [wt / 2.0 + 1.0, h + lt, dt / 2.0 + 2.5],
    );
    b.cuboid(
        "lid_lip",
        lid_mat,
        [-wt / 2.0 - 1.0, h - 4.0, dt / 2.0 + 1.0],
        [wt / 2.0 + 1.0, h, dt / 2.0 + 2.5],
    );
    let _ = lid;
    // The handle bar at the back under the lid.
    let hz = -dt / 2.0 - 3.5;
    b.cylinder(
        "handle",
        Mat::Dark,
        Axis::X,
        [0.0, h - 5.0, hz],
        1.8,
        wt * 0.8,
    );
    for (sx, name) in [(1.0, "bracket_r"), (-1.0, "bracket_l")] {
        let x = sx * wt * 0.38;
        b.cuboid(
            name,
            Mat::Dark,
            [x - 1.2, h - 8.0, hz - 1.0],
            [x + 1.2, h - 3.0, -dt / 2.0 + 0.5],
        );
    }
    // Wheels at the back, an axle between them.
    let ww = b.r(4.0, 6.0);
    let wz = -d / 2.0 - wr * 0.2;
    let hub = b.pick(&[Mat::Light, Mat::Metal, Mat::Second]);
    for (sx, side) in [(1.0, "r"), (-1.0, "l")] {
        let x = sx * (w / 2.0 + ww / 2.0 - 1.0);
        let wheel = b.cylinder(
            &format!("wheel_{side}"),
            Mat::Dark,
            Axis::X,
            [x, wr, wz],
            wr,
            ww,
        );
        let face = if sx > 0.0 { Face::Right } else { Face::Left };
        b.knob(
            &format!("hub_{side}"),
            hub,
            wheel,
            face,
            [wz, wr],
            wr * 0.45,
            0.4,
        );
    }
    b.cylinder("axle", Mat::Metal, Axis::X, [0.0, wr, wz], wr * 0.2, w);
    // Front feet and ribs or a sign on the front.
    b.cuboid(
        "foot",
        Mat::Dark,
        [-w * 0.3, 0.0, d / 2.0 - 6.0],
        [w * 0.3, y0 + 0.5, d / 2.0 - 1.0],
    );
    if b.chance(0.5) {
        let n = b.int(2, 4);
        for k in 0..n {
            let x = -w * 0.3 + k as f64 * w * 0.6 / (n - 1) as f64;
            b.panel(
                &format!("rib_{k}"),
                Mat::Second,
                body,
                Face::Front,
                [x - 1.0, h * 0.15, x + 1.0, h * 0.75],
                0.5,
                0.5,
            );
        }
    } else {
        let sign = b.pick(&[Mat::White, Mat::Accent, Mat::Light]);
        b.knob(
            "sign",
            sign,
            body,
            Face::Front,
            [0.0, h * 0.6],
            w * 0.18,
            0.5,
        );
    }
}

/// A suitcase: a hard-shell trolley (ribs, spinner wheels), a soft trolley like the
/// Twemoji luggage (front pockets, straps, two wheels) or a vintage case (landscape,
/// straps round it, corners, latches, a top handle).
fn suitcase(b: &mut Builder) {
    let kind = b.int(0, 2);
    if kind == 2 {
        vintage_case(b);
        return;
    }
    let w = b.r(40.0, 56.0);
    let h = b.r(58.0, 78.0);
    let d = w * b.r(0.42, 0.6);
    let wr = b.r(3.0, 4.5);
    let y0 = if kind == 0 { 2.0 * wr + 1.5 } else { wr + 1.0 };
    let y1 = y0 + h;
    let cr = w * b.r(0.08, 0.16);
    let body = b.rounded(
        "body",
        Mat::Main,
        Axis::Z,
        [-w / 2.0, y0, -d / 2.0],
        [w / 2.0, y1, d / 2.0],
        cr,
    );
    let m = cr * 0.6 + 1.0;
    if kind == 0 {
        // Ribs down the shell.
        let n = b.int(2, 5);
        let rw = b.r(1.2, 2.5);
        for k in 0..n {
            let x = -w / 2.0 + (k as f64 + 1.0) * w / (n as f64 + 1.0);
            b.panel(
                &format!("rib_{k}"),
                Mat::Second,
                body,
                Face::Front,
                [x - rw / 2.0, y0 + m, x + rw / 2.0, y1 - m],
                rw / 2.0,
                0.5,
            );
        }
        // Spinner wheels under the corners.
        let hub = b.pick(&[Mat::Dark, Mat::Second]);
        for (sx, sz, name) in [
            (1.0, 1.0, "fr"),
            (-1.0, 1.0, "fl"),
            (1.0, -1.0, "br"),
            (-1.0, -1.0, "bl"),
        ] {
            let x = sx * (w / 2.0 - wr - 1.5);
            let z = sz * (d / 2.0 - wr - 1.0);
            b.cuboid(
                &format!("caster_{name}"),
                hub,
                [x - wr, wr, z - wr * 0.9],
                [x + wr, y0 + 0.5, z + wr * 0.9],
            );
            b.cylinder(
                &format!("wheel_{name}"),
                Mat::Dark,
                Axis::X,
                [x, wr, z],
                wr,
                wr * 0.9,
            );
        }
    } else {
        // Front pockets in a lighter tone with straps and zip pulls.
        let main = b.palette_mut().main;
        let lighter = Mat::Fixed(crate::palette::mix(main, Rgba::WHITE, 0.3));
        let pocket = b.pick(&[lighter, lighter, Mat::Second, Mat::Accent]);
        let split = y0 + h * b.r(0.55, 0.68);
        let lower = b.panel(
            "pocket_lower",
            pocket,
            body,
            Face::Front,
            [
                -w / 2.0 + m * 0.6,
                y0 + m * 0.6,
                w / 2.0 - m * 0.6,
                split - 1.0,
            ],
            cr * 0.4,
            0.8,
        );
        let upper = b.panel(
            "pocket_upper",
            pocket,
            body,
            Face::Front,
            [
                -w / 2.0 + m * 0.6,
                split + 1.0,
                w / 2.0 - m * 0.6,
                y1 - m * 0.6,
            ],
            cr * 0.4,
            0.8,
        );
        let strap = b.pick(&[Mat::Second, Mat::Dark]);
        for (k, (p, y)) in [
            (upper, split + 0.3 * (y1 - split)),
            (lower, split - 0.25 * (split - y0)),
        ]
        .into_iter()
        .enumerate()
        {
            let zip = b.panel(
                &format!("zip_{k}"),
                strap,
                p,
                Face::Front,
                [-w / 2.0 + m, y - 0.6, w / 2.0 - m, y + 0.6],
                0.6,
                0.2,
            );
            b.panel(
                &format!("zip_pull_{k}"),
                Mat::White,
                zip,
                Face::Front,
                [-w / 2.0 + m, y - 0.6, -w / 2.0 + m + w * 0.06, y + 0.6],
                0.6,
                0.2,
            );
        }
        // Two wheels at the back corners.
        for (sx, name) in [(1.0, "wheel_r"), (-1.0, "wheel_l")] {
            let x = sx * (w / 2.0 - wr * 0.8);
            b.cylinder(
                name,
                Mat::Dark,
                Axis::X,
                [x, wr, -d / 2.0 + wr + 1.0],
                wr,
                wr * 1.2,
            );
        }
        for (sx, name) in [(1.0, "foot_r"), (-1.0, "foot_l")] {
            let x = sx * (w / 2.0 - 3.0);
            b.cuboid(
                name,
                Mat::Dark,
                [x - 1.5, 0.0, d / 2.0 - 5.0],
                [x + 1.5, y0 + 0.5, d / 2.0 - 2.0],
            );
        }
    }
    // The zip round the shell's middle.
    if b.chance(0.6) {
        let zip = b.pick(&[Mat::Dark, Mat::Second]);
        for (face, name) in [(Face::Right, "seam_r"), (Face::Left, "seam_l")] {
            b.panel(
                name,
                zip,
                body,
                face,
                [-0.5, y0 + cr, 0.5, y1 - cr],
                0.0,
                0.3,
            );
        }
        b.panel(
            "seam_top",
            zip,
            body,
            Face::Top,
            [-w / 2.0 + cr, -0.5, w / 2.0 - cr, 0.5],
            0.0,
            0.3,
        );
    }
    // The telescopic handle at the back.
    let ext = if b.chance(0.75) {
        h * b.r(0.2, 0.5)
    } else {
        2.5
    };
    let px = w * b.r(0.25, 0.35);
    let pz = -d / 2.0 + b.r(2.0, 3.5);
    let post_mat = b.pick(&[Mat::Light, Mat::Metal]);
    for (sx, name) in [(1.0, "post_r"), (-1.0, "post_l")] {
        b.cylinder(
            name,
            post_mat,
            Axis::Y,
            [sx * px, y1 + ext / 2.0 - 0.5, pz],
            1.2,
            ext + 1.0,
        );
    }
    b.rounded(
        "grip",
        Mat::Dark,
        Axis::Z,
        [-px - 2.0, y1 + ext, pz - 1.8],
        [px + 2.0, y1 + ext + 3.5, pz + 1.8],
        1.5,
    );
    // The carry handle on top and one on the left side.
    if b.chance(0.7) {
        let tw = w * b.r(0.3, 0.45);
        let th = b.r(4.0, 6.0);
        let tz = b.r(0.0, 0.2) * d;
        b.sweep(
            "top_handle",
            Mat::Dark,
            Axis::Z,
            Profile::holed(
                Profile::round_rect(-tw / 2.0, y1 - 1.0, tw / 2.0, y1 + th, th * 0.6),
                Profile::round_rect(-tw / 2.0 + 2.0, y1, tw / 2.0 - 2.0, y1 + th - 1.8, 0.5),
            ),
            tz - 2.0,
            tz + 2.0,
        );
    }
    if b.chance(0.7) {
        let sh = h * b.r(0.2, 0.3);
        let ym = y0 + h * 0.5;
        b.rounded(
            "side_handle",
            Mat::Dark,
            Axis::X,
            [-w / 2.0 - 2.0, ym - sh / 2.0, -2.0],
            [-w / 2.0 + 0.5, ym + sh / 2.0, 2.0],
            1.5,
        );
    }
    // A luggage tag or a band round it.
    if b.chance(0.3) {
        let by = y0 + h * b.r(0.3, 0.6);
        let bw = b.r(2.5, 4.5);
        b.cuboid(
            "belt",
            Mat::Accent,
            [-w / 2.0 - 0.4, by, -d / 2.0 - 0.4],
            [w / 2.0 + 0.4, by + bw, d / 2.0 + 0.4],
        );
    }
}

/// A vintage suitcase lying on its long side.
fn vintage_case(b: &mut Builder) {
    let w = b.r(75.0, 100.0);
    let h = w * b.r(0.55, 0.75);
    let d = w * b.r(0.22, 0.32);
    let mat = b.pick(&[Mat::Main, Mat::Wood, Mat::Wood, Mat::Main]);
    let base = b.palette_mut().color(mat);
    let f = b.r(0.5, 0.7);
    let trim = b.pick(&[Mat::Fixed(base.scaled(f)), Mat::WoodDark, Mat::Dark]);
    let y0 = 0.5;
    let y1 = y0 + h;
    let cr = b.r(2.0, 6.0);
    let body = b.rounded(
        "body",
        mat,
        Axis::Z,
        [-w / 2.0, y0, -d / 2.0],
        [w / 2.0, y1, d / 2.0],
        cr,
    );
    // The lid seam round the middle.
    b.cuboid(
        "seam",
        trim,
        [-w / 2.0 - 0.3, y1 - h * 0.18, -d / 2.0 - 0.3],
        [w / 2.0 + 0.3, y1 - h * 0.18 + 1.2, d / 2.0 + 0.3],
    );
    // Straps round it.
    if b.chance(0.7) {
        let sx = w * b.r(0.22, 0.32);
        let sw = b.r(3.0, 5.0);
        let strap = b.pick(&[trim, Mat::Wood, Mat::Dark]);
        for (s, name) in [(1.0, "strap_r"), (-1.0, "strap_l")] {
            let x = s * sx;
            let st = b.cuboid(
                name,
                strap,
                [x - sw / 2.0, y0 - 0.5, -d / 2.0 - 0.5],
                [x + sw / 2.0, y1 + 0.5, d / 2.0 + 0.5],
            );
            b.panel(
                &format!("buckle_{name}"),
                Mat::Metal,
                st,
                Face::Front,
                [
                    x - sw / 2.0 - 0.8,
                    y0 + h * 0.5,
                    x + sw / 2.0 + 0.8,
                    y0 + h * 0.5 + sw * 1.2,
                ],
                0.3,
                0.3,
            );
        }
    }
    // Corner guards.
    if b.chance(0.6) {
        let cs = b.r(5.0, 9.0);
        let corner = b.pick(&[trim, Mat::Metal]);
        for (face, f) in [(Face::Front, "f"), (Face::Back, "b")] {
            for (sx, sy, name) in [
                (-1.0, -1.0, "bl"),
                (1.0, -1.0, "br"),
                (-1.0, 1.0, "tl"),
                (1.0, 1.0, "tr"),
            ] {
                let x = if sx < 0.0 { -w / 2.0 } else { w / 2.0 - cs };
                let y = if sy < 0.0 { y0 } else { y1 - cs };
                b.panel(
                    &format!("corner_{f}{name}"),
                    corner,
                    body,
                    face,
                    [x, y, x + cs, y + cs],
                    cr,
                    0.4,
                );
            }
        }
    }
    // Latches and the handle on top.
    let lx = w * b.r(0.12, 0.2);
    for (s, name) in [(1.0, "latch_r"), (-1.0, "latch_l")] {
        let x = s * lx;
        b.panel(
            name,
            Mat::Metal,
            body,
            Face::Front,
            [x - 2.0, y1 - h * 0.22, x + 2.0, y1 - h * 0.1],
            0.8,
            0.5,
        );
    }
    let hw = w * b.r(0.18, 0.28);
    let hh = b.r(6.0, 9.0);
    let handle_mat = b.pick(&[trim, Mat::Dark, Mat::WoodDark]);
    b.prism(
        "handle",
        handle_mat,
        Axis::Z,
        strip([0.0, y1 - 0.5], hw / 2.0, hh, 2.2, 0.0, 180.0),
        -2.0,
        2.0,
    );
    for (s, name) in [(1.0, "handle_loop_r"), (-1.0, "handle_loop_l")] {
        let x = s * (hw / 2.0 - 1.1);
        b.cuboid(
            name,
            Mat::Metal,
            [x - 1.8, y1, -2.5],
            [x + 1.8, y1 + 1.5, 2.5],
        );
    }
    // Travel stickers.
    if b.chance(0.4) {
        let n = b.int(1, 3);
        for k in 0..n {
            let x = b.r(-0.4, 0.4) * w;
            let y = y0 + h * b.r(0.2, 0.6);
            let s = b.r(5.0, 9.0);
            let m = b.pick(&[Mat::Accent, Mat::White, Mat::Light, Mat::Second]);
            if b.chance(0.5) {
                b.knob(
                    &format!("sticker_{k}"),
                    m,
                    body,
                    Face::Front,
                    [x, y],
                    s / 2.0,
                    0.2 + 0.1 * k as f64,
                );
            } else {
                b.panel(
                    &format!("sticker_{k}"),
                    m,
                    body,
                    Face::Front,
                    [x - s / 2.0, y - s / 3.0, x + s / 2.0, y + s / 3.0],
                    0.8,
                    0.2 + 0.1 * k as f64,
                );
            }
        }
    }
}

/// A bucket: a tapered shell with a rim, contents or an empty floor inside, ears and a
/// bail handle with a grip; a metal pail (ribs, wire), a plastic bucket (thick rim), a
/// wooden bucket (hoops) or a straight paint pail (label).
fn bucket(b: &mut Builder) {
    let kind = b.int(0, 3);
    let h = b.r(55.0, 80.0);
    let r = h * b.r(0.48, 0.62);
    let rb = r * if kind == 3 { 1.0 } else { b.r(0.7, 0.86) };
    let wall = b.r(1.0, 2.0);
    let mat = match kind {
        0 => Mat::Metal,
        2 => Mat::Wood,
        _ => b.pick(&[Mat::Main, Mat::Main, Mat::Accent, fixed(0xE1E8ED)]),
    };
    let radius = move |y: f64| rb + (r - rb) * y / h;
    // Ribs, hoops or a label round it, decided first: the body is cut at their tops.
    let mut bands: Vec<(String, Mat, f64, f64)> = Vec::new();
    match kind {
        0 => {
            let n = b.int(1, 2);
            for k in 0..n {
                let y = h * (0.2 + 0.3 * k as f64);
                bands.push((format!("rib_{k}"), Mat::Metal, y, y + 1.5));
            }
        }
        2 => {
            for (k, f) in [0.15, 0.7].into_iter().enumerate() {
                let y = h * f;
                bands.push((format!("hoop_{k}"), Mat::Dark, y, y + 3.0));
            }
        }
        3 => {
            let ly0 = h * b.r(0.15, 0.3);
            let ly1 = ly0 + h * b.r(0.35, 0.5);
            let label_mat = b.pick(&[Mat::White, Mat::Accent, Mat::Light]);
            bands.push(("label".to_string(), label_mat, ly0, ly1));
        }
        _ => {}
    }
    let cuts: Vec<f64> = bands.iter().map(|x| x.3).collect();
    frusta(b, "body", mat, &radius, 0.0, h, &cuts, Some(wall));
    for (name, m, y0, y1) in &bands {
        let i = band(b, name, *m, &radius, *y0, *y1, 0.4, Some(wall));
        if name == "label" && b.chance(0.6) {
            let drip = b.pick(&[Mat::Accent, Mat::Main, Mat::Dark]);
            b.knob(
                "label_mark",
                drip,
                i,
                Face::Front,
                [0.0, 0.5 * (y0 + y1)],
                (y1 - y0) * 0.3,
                0.2,
            );
        }
    }
    // The floor or the contents.
    let contents = b.pick(&[
        Mat::Second,
        Mat::Glass,
        Mat::Accent,
        fixed(0xF4E6C8),
        Mat::Second,
    ]);
    let level = if contents == Mat::Second {
        wall
    } else {
        h * b.r(0.6, 0.9)
    };
    b.cone(
        "inside",
        contents,
        Axis::Y,
        [0.0, 0.0],
        radius(0.0) - wall - 0.01,
        radius(level) - wall - 0.01,
        0.0,
        level,
    );
    // The rim.
    let rim_mat = if kind == 2 { Mat::Metal } else { mat };
    let rim_h = match kind {
        1 => b.r(3.0, 5.0),
        _ => b.r(1.5, 2.5),
    };
    let rim_out = if kind == 1 { 1.5 } else { 0.6 };
    b.tube(
        "rim",
        rim_mat,
        Axis::Y,
        [0.0, h - rim_h / 2.0, 0.0],
        r + rim_out,
        r - wall,
        rim_h,
    );
    // Ears and the bail.
    let ey = h - rim_h - b.r(2.0, 5.0);
    let er = radius(ey);
    let ear_mat = if kind == 1 { mat } else { Mat::Dark };
    for (sx, name) in [(1.0, "ear_r"), (-1.0, "ear_l")] {
        b.cylinder(
            name,
            ear_mat,
            Axis::X,
            [sx * (er + 0.8), ey, 0.0],
            b_ear(h),
            2.0,
        );
    }
    let bail_mat = if kind == 1 {
        b.pick(&[mat, Mat::Metal, Mat::Dark])
    } else {
        Mat::Metal
    };
    let bt = if kind == 1 {
        b.r(2.0, 3.0)
    } else {
        b.r(1.0, 1.5)
    };
    let rx = er + 1.8;
    let ry = rx * b.r(0.55, 1.0);
    b.prism(
        "bail",
        bail_mat,
        Axis::Z,
        strip([0.0, ey], rx, ry, bt, 0.0, 180.0),
        -bt * 0.5,
        bt * 0.5,
    );
    if b.chance(0.65) {
        let grip = b.pick(&[Mat::Dark, Mat::Wood, Mat::Accent]);
        let gl = rx * b.r(0.3, 0.5);
        b.cylinder(
            "grip",
            grip,
            Axis::X,
            [0.0, ey + ry - bt / 2.0, 0.0],
            bt * 0.6 + 1.2,
            gl,
        );
    }
}

/// The radius of a bucket's ears.
fn b_ear(h: f64) -> f64 {
    0.035 * h
}
