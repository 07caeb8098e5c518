//! Road vehicles: cars (sedan, hatchback, SUV, estate), vans, pickups, delivery trucks,
//! buses and tractors, and the helpers every wheeled grammar shares: wheels with hubs,
//! side profiles with wheel arches, bars and bands drawn in a side profile, details on
//! both sides of a part.
//!
//! Every vehicle is drawn the way clipart draws it from the side: its bodies are prisms
//! along X whose profile is the side view, its wheels cylinders along X, the left and right
//! wheels coinciding from the side; windows, doors, lights and stripes are thin plates on
//! the faces.

use clipflip_geom::Rgba;

use crate::object::{Builder, Face};
use crate::palette::{mix, Mat, Theme};
use crate::solid::{Axis, Profile};

use super::Category;

pub(super) const CATEGORIES: &[Category] = &[
    Category::new("car", "road_vehicles", Theme::Bright, car),
    Category::new("van", "road_vehicles", Theme::Bright, van),
    Category::new("pickup", "road_vehicles", Theme::Bright, pickup),
    Category::new("truck", "road_vehicles", Theme::Bright, truck),
    Category::new("bus", "road_vehicles", Theme::Bright, bus),
    Category::new("tractor", "road_vehicles", Theme::Bright, tractor),
];

/// The warm white of headlights.
pub(super) const HEADLIGHT: Mat = Mat::Fixed(Rgba::rgb(0xFF, 0xE8, 0xB6));
/// The red of tail lights.
pub(super) const TAILLIGHT: Mat = Mat::Fixed(Rgba::rgb(0xDD, 0x2E, 0x44));
/// The orange of indicators and beacons.
pub(super) const AMBER: Mat = Mat::Fixed(Rgba::rgb(0xF4, 0x90, 0x0C));

// ---------------------------------------------------------------------------------------
// Shared helpers.

/// Keeps the glass and the accent apart from the body colour (a window the colour of the
/// body it sits on is lost): a glass too close to the main colour is lightened, an accent
/// too close darkened.
pub(super) fn distinct_colours(b: &mut Builder) {
    let close = |a: Rgba, c: Rgba| {
        let d = |x: u8, y: u8| (i32::from(x) - i32::from(y)).abs();
        d(a.r, c.r) + d(a.g, c.g) + d(a.b, c.b) < 90
    };
    let p = b.palette_mut();
    if close(p.glass, p.main) {
        p.glass = mix(p.glass, Rgba::WHITE, 0.6);
    }
    if close(p.accent, p.main) {
        p.accent = p.main.scaled(0.6);
    }
}

/// The points of a circular arc about `c` from `a0` to `a1` degrees (0 towards +a, 90
/// towards +b of the profile), `n` segments.
pub(super) fn arc(c: [f64; 2], r: f64, a0: f64, a1: f64, n: usize) -> Vec<[f64; 2]> {
    (0..=n)
        .map(|k| {
            let a = (a0 + (a1 - a0) * k as f64 / n as f64).to_radians();
            [c[0] + r * a.cos(), c[1] + r * a.sin()]
        })
        .collect()
}

/// A curved band between radii `r0 < r1` from `a0` to `a1` degrees: a fender, a mudguard.
pub(super) fn arc_band(c: [f64; 2], r0: f64, r1: f64, a0: f64, a1: f64, n: usize) -> Vec<[f64; 2]> {
    let mut p = arc(c, r1, a0, a1, n);
    p.extend(arc(c, r0, a1, a0, n));
    p
}

/// A straight bar from `p` to `q`, `t` thick, in profile coordinates: a tilted tube of a
/// frame, a fork, a crank seen from the side.
pub(super) fn bar(p: [f64; 2], q: [f64; 2], t: f64) -> Vec<[f64; 2]> {
    let (dx, dy) = (q[0] - p[0], q[1] - p[1]);
    let l = (dx * dx + dy * dy).sqrt().max(1e-9);
    let (nx, ny) = (-dy / l * t / 2.0, dx / l * t / 2.0);
    vec![
        [p[0] + nx, p[1] + ny],
        [p[0] - nx, p[1] - ny],
        [q[0] - nx, q[1] - ny],
        [q[0] + nx, q[1] + ny],
    ]
}

/// A plate `t` thick standing on the segment `a → b` of a profile, inset by `m` at both
/// ends, on the side of the segment's left normal when `side > 0` (else the right): a
/// windshield on a slanted cabin front.
pub(super) fn plate(a: [f64; 2], b: [f64; 2], m: f64, t: f64, side: f64) -> Vec<[f64; 2]> {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let l = (dx * dx + dy * dy).sqrt().max(1e-9);
    let (ux, uy) = (dx / l, dy / l);
    let s = side.signum();
    let (nx, ny) = (-uy * s * t, ux * s * t);
    let m = m.min(0.45 * l);
    let a2 = [a[0] + ux * m, a[1] + uy * m];
    let b2 = [b[0] - ux * m, b[1] - uy * m];
    vec![a2, b2, [b2[0] + nx, b2[1] + ny], [a2[0] + nx, a2[1] + ny]]
}

/// A body's side profile `(z, y)`: the bottom at `y0` from `z_rear` to `z_front` with a
/// wheel arch `[z, y, radius]` about each wheel (flattened at `cap`), then `upper`, the
/// outline from the front bottom over the top to the rear bottom.
pub(super) fn arched(
    z_rear: f64,
    z_front: f64,
    y0: f64,
    arches: &[[f64; 3]],
    cap: f64,
    upper: &[[f64; 2]],
) -> Vec<[f64; 2]> {
    let mut arches = arches.to_vec();
    arches.sort_by(|a, b| a[0].total_cmp(&b[0]));
    let mut p = vec![[z_rear, y0]];
    for [zc, yc, rr] in arches {
        let s = ((y0 - yc) / rr).clamp(-0.99, 0.99);
        let a0 = s.asin().to_degrees();
        for q in arc([zc, yc], rr, 180.0 - a0, a0, 12) {
            p.push([q[0], q[1].min(cap)]);
        }
    }
    p.push([z_front, y0]);
    p.extend_from_slice(upper);
    p
}

/// The lowest height of a body with `arches` (see [`arched`]) at `z`: `y0`, or the top
/// of the arch over it.
pub(super) fn arch_top(z: f64, y0: f64, arches: &[[f64; 3]], cap: f64) -> f64 {
    let mut y = y0;
    for &[zc, yc, rr] in arches {
        let d = (z - zc).abs();
        if d < rr {
            y = y.max((yc + (rr * rr - d * d).sqrt()).min(cap));
        }
    }
    y
}

/// A detail of `profile` (face coordinates `(z, y)`) on the right and the left face of
/// part `i`, named `name_r` and `name_l`.
pub(super) fn both_sides(
    b: &mut Builder,
    name: &str,
    mat: Mat,
    i: usize,
    profile: Profile,
    t: f64,
) {
    for (face, side) in [(Face::Right, "r"), (Face::Left, "l")] {
        b.on_face(&format!("{name}_{side}"), mat, i, face, profile.clone(), t);
    }
}

/// A rectangle `[z0, y0, z1, y1]` rounded by `r` on both sides of part `i`.
pub(super) fn side_panels(
    b: &mut Builder,
    name: &str,
    mat: Mat,
    i: usize,
    rect: [f64; 4],
    r: f64,
    t: f64,
) {
    let p = Profile::round_rect(rect[0], rect[1], rect[2], rect[3], r);
    both_sides(b, name, mat, i, p, t);
}

/// A pair of lights (or any paired detail) on the `face` (Front or Back) of part `i`: the
/// right one spans `x0..x1` (x1 > x0 > 0), the left one its mirror; round when `round`.
#[allow(clippy::too_many_arguments)]
pub(super) fn light_pair(
    b: &mut Builder,
    name: &str,
    mat: Mat,
    i: usize,
    face: Face,
    x: [f64; 2],
    y: [f64; 2],
    round: bool,
) {
    for (sx, side) in [(1.0, "r"), (-1.0, "l")] {
        let n = format!("{name}_{side}");
        let (a, c) = (sx * x[0], sx * x[1]);
        if round {
            let rad = 0.5 * (x[1] - x[0]).min(y[1] - y[0]);
            b.knob(
                &n,
                mat,
                i,
                face,
                [0.5 * (a + c), 0.5 * (y[0] + y[1])],
                rad,
                0.4,
            );
        } else {
            let rr = 0.25 * (x[1] - x[0]).min(y[1] - y[0]);
            b.panel(&n, mat, i, face, [a.min(c), y[0], a.max(c), y[1]], rr, 0.4);
        }
    }
}

/// How the wheels of one vehicle look: the hub plate's share of the radius, its colour,
/// and an optional centre cap.
#[derive(Clone, Copy, Debug)]
pub(super) struct Rims {
    pub hub: f64,
    pub mat: Mat,
    pub cap: Option<Mat>,
}

impl Rims {
    /// A random look: hubs of 35–65 % of the radius in light grey, metal or white.
    pub(super) fn random(b: &mut Builder) -> Rims {
        let hub = b.r(0.35, 0.65);
        let mat = b.pick(&[Mat::Light, Mat::Metal, Mat::White]);
        let cap = if b.chance(0.3) {
            Some(b.pick(&[Mat::Dark, Mat::Metal, Mat::Main]))
        } else {
            None
        };
        Rims { hub, mat, cap }
    }
}

/// One axle `k`: a wheel (a dark cylinder along X, radius `r`, `width` wide) at
/// `x = ±track`, centred at `(y, z)`, its hub plate on the outer face.
#[allow(clippy::too_many_arguments)]
pub(super) fn axle(
    b: &mut Builder,
    k: usize,
    r: f64,
    width: f64,
    track: f64,
    y: f64,
    z: f64,
    rims: Rims,
) {
    for (sx, side) in [(1.0, "r"), (-1.0, "l")] {
        let w = b.cylinder(
            &format!("wheel_{k}{side}"),
            Mat::Dark,
            Axis::X,
            [sx * track, y, z],
            r,
            width,
        );
        let face = if sx > 0.0 { Face::Right } else { Face::Left };
        let h = b.knob(
            &format!("hub_{k}{side}"),
            rims.mat,
            w,
            face,
            [z, y],
            rims.hub * r,
            0.4,
        );
        if let Some(cm) = rims.cap {
            b.knob(
                &format!("hubcap_{k}{side}"),
                cm,
                h,
                face,
                [z, y],
                0.35 * rims.hub * r,
                0.3,
            );
        }
    }
}

/// Wheels (tyre and hub) at `x = ±track`, `z` at each of `bases`, centred at height `r`.
pub(super) fn wheels(b: &mut Builder, r: f64, width: f64, track: f64, bases: &[f64]) {
    let rims = Rims::random(b);
    for (k, &z) in bases.iter().enumerate() {
        axle(b, k, r, width, track, r, z, rims);
    }
}

/// Side windows in a band `yw0..yw1` between a rear edge and a front edge (each `z` of
/// the edge at `yw0` and at `yw1`), split by pillars `pw` wide at the fractions `splits`
/// of the top edge: the window polygons `(z, y)`, rear to front.
fn window_row(
    rear: [f64; 2],
    front: [f64; 2],
    yw: [f64; 2],
    splits: &[f64],
    pw: f64,
) -> Vec<Vec<[f64; 2]>> {
    let (top0, top1) = (rear[1], front[1]);
    let mut cuts: Vec<f64> = splits.iter().map(|f| top0 + f * (top1 - top0)).collect();
    cuts.sort_by(f64::total_cmp);
    let mut out = Vec::new();
    let n = cuts.len() + 1;
    for k in 0..n {
        let (l0, l1) = if k == 0 {
            (rear[0], rear[1])
        } else {
            (cuts[k - 1] + pw / 2.0, cuts[k - 1] + pw / 2.0)
        };
        let (r0, r1) = if k == n - 1 {
            (front[0], front[1])
        } else {
            (cuts[k] - pw / 2.0, cuts[k] - pw / 2.0)
        };
        if r0 - l0 > 1.0 && r1 - l1 > 1.0 {
            out.push(vec![[l0, yw[0]], [r0, yw[0]], [r1, yw[1]], [l1, yw[1]]]);
        }
    }
    out
}

// ---------------------------------------------------------------------------------------
// Cars.

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum CarKind {
    Sedan,
    Hatchback,
    Suv,
    Estate,
}

/// A car: a lower body with wheel arches and a narrower cabin seen from the side, four
/// wheels, windshield and rear window on the cabin's slopes, side windows split by
/// pillars; lights, grille, bumpers, plates, mirrors, door seams and handles, a stripe, a
/// roof rack, a sunroof, a spare wheel. Sedans have a boot, hatchbacks are short with a
/// steep back, SUVs tall and boxy on big wheels, estates long-roofed.
fn car(b: &mut Builder) {
    distinct_colours(b);
    use CarKind::*;
    let kind = b.pick(&[Sedan, Sedan, Hatchback, Hatchback, Suv, Suv, Estate]);
    let (len, width, r) = match kind {
        Sedan => (b.r(86.0, 100.0), b.r(36.0, 43.0), b.r(6.8, 8.6)),
        Hatchback => (b.r(72.0, 86.0), b.r(35.0, 41.0), b.r(6.5, 8.2)),
        Suv => (b.r(84.0, 100.0), b.r(40.0, 47.0), b.r(8.2, 10.2)),
        Estate => (b.r(88.0, 100.0), b.r(36.0, 43.0), b.r(6.8, 8.6)),
    };
    let y0 = r * if kind == Suv {
        b.r(0.7, 0.95)
    } else {
        b.r(0.45, 0.75)
    };
    let y1 = r * if kind == Suv {
        b.r(2.6, 2.9)
    } else {
        b.r(2.6, 3.1)
    };
    let cab_h = r * match kind {
        Suv => b.r(1.4, 1.7),
        Hatchback => b.r(1.5, 1.85),
        _ => b.r(1.3, 1.65),
    };
    let yt = y1 + cab_h;
    let (hood, slope_f, rear, slope_r) = match kind {
        Sedan => (
            b.r(0.28, 0.34),
            b.r(0.1, 0.15),
            b.r(0.18, 0.24),
            b.r(0.08, 0.12),
        ),
        Hatchback => (
            b.r(0.27, 0.33),
            b.r(0.1, 0.15),
            b.r(0.02, 0.06),
            b.r(0.06, 0.12),
        ),
        Suv => (
            b.r(0.22, 0.28),
            b.r(0.07, 0.11),
            b.r(0.01, 0.04),
            b.r(0.01, 0.04),
        ),
        Estate => (
            b.r(0.28, 0.34),
            b.r(0.1, 0.14),
            b.r(0.02, 0.05),
            b.r(0.02, 0.06),
        ),
    };
    let (z0, z1) = (-len / 2.0, len / 2.0);
    let zb_f = z1 - hood * len;
    let zt_f = zb_f - slope_f * len;
    let zb_r = z0 + rear * len;
    let zt_r = zb_r + slope_r * len;

    // The wheels and their arches.
    let ww = if kind == Suv {
        b.r(7.5, 10.0)
    } else {
        b.r(5.0, 7.5)
    };
    let zf = z1 - r - r * b.r(0.5, 1.2);
    let zr = z0 + r + r * b.r(0.5, 1.3);
    let gap = b.r(0.8, 2.0);
    let arches = [[zr, r, r + gap], [zf, r, r + gap]];
    let cap = y1 - 1.8;

    // The lower body, seen from the right.
    let nose = b.r(2.0, 6.0);
    let drop = r * b.r(0.0, if kind == Suv { 0.15 } else { 0.35 });
    let nose_round = r * b.r(0.2, 0.5);
    let yf1 = y1 - drop - nose_round;
    let tail = if kind == Sedan {
        b.r(1.5, 5.0)
    } else {
        b.r(0.5, 2.5).min(rear * len)
    };
    let tail_round = b.r(1.0, 3.5);
    let yr1 = y1 - tail_round;
    let profile = arched(
        z0 + 2.0,
        z1 - 2.0,
        y0,
        &arches,
        cap,
        &[
            [z1, y0 + 2.0],
            [z1, yf1],
            [z1 - nose, y1 - drop],
            [zb_f, y1],
            [z0 + tail, y1],
            [z0, yr1],
            [z0, y0 + 2.0],
        ],
    );
    let body = b.prism(
        "body",
        Mat::Main,
        Axis::X,
        profile,
        -width / 2.0,
        width / 2.0,
    );

    // The cabin, narrower, with its slopes.
    let cw = width / 2.0 - b.r(1.0, 3.0);
    let cabin = b.prism(
        "cabin",
        Mat::Main,
        Axis::X,
        vec![[zb_r, y1], [zb_f, y1], [zt_f, yt], [zt_r, yt]],
        -cw,
        cw,
    );
    let gm = b.r(0.8, 1.6);
    let ws = plate([zb_f, y1], [zt_f, yt], 0.0, 0.5, -1.0);
    b.prism(
        "windshield",
        Mat::Glass,
        Axis::X,
        ws,
        -cw + gm + 0.5,
        cw - gm - 0.5,
    );
    let rw = plate([zb_r, y1], [zt_r, yt], 0.0, 0.5, 1.0);
    b.prism(
        "rear_window",
        Mat::Glass,
        Axis::X,
        rw,
        -cw + gm + 1.0,
        cw - gm - 1.0,
    );

    // Side windows, split by pillars.
    let m = b.r(1.0, 1.8);
    let yw = [y1 + 0.8 * m, yt - 0.9 * m];
    let at = |y: f64, zb: f64, zt: f64| zb + (zt - zb) * (y - y1) / cab_h;
    let rear_edge = [at(yw[0], zb_r, zt_r) + m, at(yw[1], zb_r, zt_r) + m];
    let front_edge = [at(yw[0], zb_f, zt_f) - m, at(yw[1], zb_f, zt_f) - m];
    let three = match kind {
        Suv | Estate => b.chance(0.75),
        Hatchback => b.chance(0.3),
        Sedan => b.chance(0.15),
    };
    let splits: Vec<f64> = if three {
        vec![b.r(0.26, 0.36), b.r(0.6, 0.7)]
    } else {
        vec![b.r(0.4, 0.56)]
    };
    let pw = b.r(1.2, 2.4);
    let top = [rear_edge[1], front_edge[1]];
    for (k, w) in window_row(rear_edge, front_edge, yw, &splits, pw)
        .into_iter()
        .enumerate()
    {
        both_sides(
            b,
            &format!("window_{k}"),
            Mat::Glass,
            cabin,
            Profile::Polygon(w),
            0.4,
        );
    }

    // Wheels: flush with the body or a little inside its arches.
    let track = width / 2.0 - ww / 2.0 - b.r(-0.5, 1.5);
    let rims = Rims::random(b);
    axle(b, 0, r, ww, track, r, zr, rims);
    axle(b, 1, r, ww, track, r, zf, rims);

    // Lights, grille, bumpers and plates.
    let bumpers = b.chance(0.75);
    let bh = b.r(2.5, 4.5);
    let yb = if bumpers { y0 + 0.5 + bh } else { y0 + 1.5 };
    if bumpers {
        let bm = b.pick(&[Mat::Light, Mat::Dark, Mat::Metal, Mat::Second]);
        b.cuboid(
            "bumper_front",
            bm,
            [-width / 2.0 - 0.3, y0 + 0.5, z1 - 1.0],
            [width / 2.0 + 0.3, yb, z1 + 1.5],
        );
        b.cuboid(
            "bumper_back",
            bm,
            [-width / 2.0 - 0.3, y0 + 0.5, z0 - 1.5],
            [width / 2.0 + 0.3, yb, z0 + 1.0],
        );
    }
    let lw = b.r(4.0, 8.0);
    let lh = b.r(2.5, 4.0).min(yf1 - yb - 1.5).max(1.5);
    let lx = [width / 2.0 - 1.5 - lw, width / 2.0 - 1.5];
    let round_lights = kind == Hatchback && b.chance(0.4);
    light_pair(
        b,
        "headlight",
        HEADLIGHT,
        body,
        Face::Front,
        lx,
        [yf1 - 0.3 - lh, yf1 - 0.3],
        round_lights,
    );
    let th = b.r(2.0, 3.5).min(yr1 - yb - 1.5).max(1.5);
    light_pair(
        b,
        "taillight",
        TAILLIGHT,
        body,
        Face::Back,
        [width / 2.0 - 1.5 - lw, width / 2.0 - 1.5],
        [yr1 - 0.3 - th, yr1 - 0.3],
        false,
    );
    let plates = b.chance(0.6);
    let spare = kind == Suv && b.chance(0.4);
    if plates {
        b.panel(
            "plate_front",
            Mat::White,
            body,
            Face::Front,
            [-4.5, yb + 0.3, 4.5, yb + 2.6],
            0.3,
            0.3,
        );
        if !spare {
            b.panel(
                "plate_back",
                Mat::White,
                body,
                Face::Back,
                [-4.5, yb + 0.3, 4.5, yb + 2.6],
                0.3,
                0.3,
            );
        }
    }
    let g_lo = if plates { yb + 3.1 } else { yb + 0.6 };
    let g_hi = yf1 - 0.6;
    if b.chance(0.75) && g_hi - g_lo > 1.5 {
        let gw = lx[0] - b.r(0.8, 2.0);
        let gmat = b.pick(&[Mat::Dark, Mat::Metal, Mat::Second]);
        let g_lo = g_lo.max(g_hi - b.r(3.0, 6.0));
        b.panel(
            "grille",
            gmat,
            body,
            Face::Front,
            [-gw, g_lo, gw, g_hi],
            0.8,
            0.4,
        );
    }

    // Mirrors at the foot of the windshield.
    if b.chance(0.7) {
        let mm = b.pick(&[Mat::Main, Mat::Dark]);
        let mz = zb_f - 0.3 * slope_f * len;
        let m = b.cuboid(
            "mirror_r",
            mm,
            [cw - 0.5, y1 + 0.5, mz - 2.5],
            [width / 2.0 + 2.2, y1 + 3.2, mz],
        );
        b.mirror_x(m, "mirror_l");
    }

    // Door seams and handles on the lower body.
    if b.chance(0.55) {
        let mut seams: Vec<f64> = splits
            .iter()
            .map(|f| top[0] + f * (top[1] - top[0]))
            .collect();
        seams.push(zb_f - 0.8);
        if kind != Hatchback && !three {
            seams.push(rear_edge[0] + 0.5);
        } else if three {
            seams.retain(|&s| s > top[0] + 0.4 * (top[1] - top[0]));
        }
        seams.sort_by(f64::total_cmp);
        for (k, &s) in seams.iter().enumerate() {
            let lo = arch_top(s, y0, &arches, cap) + 0.8;
            if y1 - 0.4 - lo > 2.0 {
                side_panels(
                    b,
                    &format!("seam_{k}"),
                    Mat::Second,
                    body,
                    [s - 0.4, lo, s + 0.4, y1 - 0.4],
                    0.0,
                    0.3,
                );
            }
        }
        let hm = b.pick(&[Mat::Dark, Mat::Light, Mat::Second]);
        for (k, &s) in seams.iter().enumerate().skip(1) {
            let hz = s - 1.5;
            side_panels(
                b,
                &format!("handle_{k}"),
                hm,
                body,
                [hz - 3.0, y1 - 3.0, hz, y1 - 2.0],
                0.4,
                0.4,
            );
        }
    }

    // A stripe above the arches.
    let arch_hi = (2.0 * r + gap).min(cap);
    if b.chance(0.3) && y1 - 1.0 - arch_hi > 2.2 {
        let sh = b.r(1.2, (y1 - 1.0 - arch_hi).min(3.0));
        let sy = arch_hi + 0.5;
        side_panels(
            b,
            "stripe",
            Mat::Accent,
            body,
            [z0 + 2.5, sy, z1 - nose - 1.0, sy + sh],
            0.0,
            0.3,
        );
    }

    // On the roof.
    if matches!(kind, Suv | Estate) && b.chance(0.45) {
        let rm = rack_mat(b);
        let rail = b.cuboid(
            "roof_rail_r",
            rm,
            [cw - 3.0, yt, zt_r + 2.0],
            [cw - 1.6, yt + 1.6, zt_f - 2.0],
        );
        b.mirror_x(rail, "roof_rail_l");
    } else if matches!(kind, Sedan | Hatchback) && b.chance(0.2) {
        let sl = b.r(0.25, 0.45) * (zt_f - zt_r);
        let sz = 0.5 * (zt_f + zt_r) + b.r(0.0, 0.15) * (zt_f - zt_r);
        b.panel(
            "sunroof",
            Mat::Glass,
            cabin,
            Face::Top,
            [-0.4 * cw, sz - sl / 2.0, 0.4 * cw, sz + sl / 2.0],
            0.8,
            0.3,
        );
    }
    if spare {
        let sr = 0.85 * r;
        let sy = (y0 + y1) / 2.0 + 1.0;
        let s = b.cylinder(
            "spare_wheel",
            Mat::Dark,
            Axis::Z,
            [0.0, sy, z0 - 0.4 * ww],
            sr,
            0.8 * ww,
        );
        b.knob(
            "spare_hub",
            rims.mat,
            s,
            Face::Back,
            [0.0, sy],
            rims.hub * sr,
            0.4,
        );
    }
}

/// Dark or metal, for racks and rails.
fn rack_mat(b: &mut Builder) -> Mat {
    b.pick(&[Mat::Dark, Mat::Metal])
}

// ---------------------------------------------------------------------------------------
// Vans.

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum VanKind {
    Minivan,
    Panel,
    Minibus,
}

/// A van: one tall box over a short bonnet (a minivan with a sloped nose, a panel van
/// with a blind cargo side, a flat-nosed minibus with a row of windows), two axles,
/// front door windows, a sliding-door seam, rear doors or a tailgate window, lights,
/// bumpers, a two-tone paint, a logo panel, a roof rack.
fn van(b: &mut Builder) {
    distinct_colours(b);
    use VanKind::*;
    let kind = b.pick(&[Minivan, Panel, Panel, Minibus]);
    let len = b.r(82.0, 100.0);
    let width = b.r(38.0, 45.0);
    let r = len * b.r(0.068, 0.085);
    let y0 = r * b.r(0.5, 0.8);
    let y1 = r * b.r(2.4, 2.8);
    let yt = len
        * match kind {
            Minivan => b.r(0.36, 0.42),
            Panel => b.r(0.42, 0.5),
            Minibus => b.r(0.42, 0.5),
        };
    let (hood, slope) = match kind {
        Minivan => (b.r(0.14, 0.2), b.r(0.1, 0.15)),
        Panel => (b.r(0.1, 0.16), b.r(0.05, 0.09)),
        Minibus => (b.r(0.01, 0.04), b.r(0.02, 0.05)),
    };
    let (z0, z1) = (-len / 2.0, len / 2.0);
    let zb_f = z1 - hood * len;
    let zt_f = zb_f - slope * len;
    let rf = b.r(2.0, 4.0);
    let rb = b.r(1.0, 3.0);

    let ww = b.r(5.5, 8.0);
    let zf = z1
        - r
        - r * if kind == Minibus {
            b.r(0.3, 0.8)
        } else {
            b.r(0.5, 1.1)
        };
    let zr = z0 + r + r * b.r(0.5, 1.2);
    let gap = b.r(0.8, 1.8);
    let arches = [[zr, r, r + gap], [zf, r, r + gap]];
    let cap = y1 - 1.5;

    let nose = b.r(1.5, 4.0).min(hood * len * 0.6 + 0.5);
    let nose_round = r * b.r(0.2, 0.4);
    let yf1 = y1 - nose_round;
    let lower = arched(
        z0 + 1.5,
        z1 - 1.5,
        y0,
        &arches,
        cap,
        &[
            [z1, y0 + 1.5],
            [z1, yf1],
            [z1 - nose, y1],
            [z0, y1],
            [z0, y0 + 1.5],
        ],
    );
    let body = b.prism("body", Mat::Main, Axis::X, lower, -width / 2.0, width / 2.0);
    let two_tone = kind != Panel && b.chance(0.4);
    let upper_mat = if two_tone {
        b.pick(&[Mat::Light, Mat::Second, Mat::Accent])
    } else {
        Mat::Main
    };
    let cw = width / 2.0 - b.r(0.3, 1.3);
    let top_face = vec![
        [z0, y1],
        [zb_f, y1],
        [zt_f, yt - rf],
        [zt_f - rf, yt],
        [z0 + rb, yt],
        [z0, yt - rb],
    ];
    let upper = b.prism("upper", upper_mat, Axis::X, top_face, -cw, cw);
    let ws = plate([zb_f, y1], [zt_f, yt - rf], 0.0, 0.5, -1.0);
    b.prism("windshield", Mat::Glass, Axis::X, ws, -cw + 1.5, cw - 1.5);

    // Side windows: the front door's, then the rest of the row.
    let h_up = yt - y1;
    let yw = [y1 + b.r(1.0, 2.0), yt - rf - b.r(0.6, 1.5)];
    let at = |y: f64| zb_f + (zt_f - zb_f) * (y - y1) / (yt - rf - y1).max(1.0);
    let front_edge = [at(yw[0]) - 1.2, at(yw[1]) - 1.2];
    let door_len = len * b.r(0.16, 0.22);
    let bp = zt_f - door_len; // B pillar
    let pw = b.r(1.2, 2.2);
    let door_win = vec![
        [bp, yw[0]],
        [front_edge[0], yw[0]],
        [front_edge[1], yw[1]],
        [bp, yw[1]],
    ];
    both_sides(
        b,
        "window_front",
        Mat::Glass,
        upper,
        Profile::Polygon(door_win),
        0.4,
    );
    let n_rest = match kind {
        Minivan => 2,
        Minibus => b.int(2, 4),
        Panel => 0,
    };
    if n_rest > 0 {
        let z_a = z0 + b.r(1.5, 3.5);
        let z_b = bp - pw;
        let step = (z_b - z_a + pw) / n_rest as f64;
        for k in 0..n_rest {
            let a = z_a + k as f64 * step;
            side_panels(
                b,
                &format!("window_{k}"),
                Mat::Glass,
                upper,
                [a, yw[0], a + step - pw, yw[1]],
                0.6,
                0.4,
            );
        }
    } else if b.chance(0.55) {
        let lm = b.pick(&[Mat::Accent, Mat::White, Mat::Second]);
        let a = z0 + b.r(4.0, 8.0);
        let c = bp - b.r(4.0, 8.0);
        let lh = h_up * b.r(0.35, 0.6);
        let ly = y1 + 0.5 * (h_up - lh) - 1.0;
        let lr = b.r(0.0, 3.0);
        side_panels(b, "logo", lm, upper, [a, ly, c, ly + lh], lr, 0.3);
    }
    // Door seams on the lower body: the front door's rear edge and the sliding door.
    if b.chance(0.6) {
        let slide = bp - pw - len * b.r(0.18, 0.24);
        for (k, s) in [bp - 0.5 * pw, slide].into_iter().enumerate() {
            let lo = arch_top(s, y0, &arches, cap) + 0.8;
            if y1 - lo > 2.0 {
                side_panels(
                    b,
                    &format!("seam_{k}"),
                    Mat::Second,
                    body,
                    [s - 0.4, lo, s + 0.4, y1 - 0.3],
                    0.0,
                    0.3,
                );
            }
        }
        let hm = b.pick(&[Mat::Dark, Mat::Light]);
        side_panels(
            b,
            "handle",
            hm,
            body,
            [bp - 0.5 * pw - 4.5, y1 - 3.0, bp - 0.5 * pw - 1.5, y1 - 2.0],
            0.4,
            0.4,
        );
    }

    // The back: windows and the door seam on the upper box, lights on the lower.
    let rw0 = y1 + b.r(1.5, 3.0);
    let rw1 = yt - rb - b.r(1.0, 2.5);
    let split_back = kind == Panel;
    if split_back {
        if b.chance(0.6) {
            for (sx, side) in [(1.0, "r"), (-1.0, "l")] {
                let (a, c) = (sx * 1.0, sx * (cw - 2.5));
                b.panel(
                    &format!("rear_window_{side}"),
                    Mat::Glass,
                    upper,
                    Face::Back,
                    [a.min(c), rw0 + 0.3 * (rw1 - rw0), a.max(c), rw1],
                    0.5,
                    0.4,
                );
            }
        }
        b.panel(
            "rear_seam",
            Mat::Second,
            upper,
            Face::Back,
            [-0.35, y1 + 0.5, 0.35, yt - rb - 0.5],
            0.0,
            0.3,
        );
    } else {
        b.panel(
            "rear_window",
            Mat::Glass,
            upper,
            Face::Back,
            [-cw + 2.5, rw0, cw - 2.5, rw1],
            1.0,
            0.4,
        );
    }
    let th = b.r(4.0, 7.0).min(y1 - y0 - 4.0);
    light_pair(
        b,
        "taillight",
        TAILLIGHT,
        body,
        Face::Back,
        [width / 2.0 - 3.2, width / 2.0 - 0.8],
        [y1 - 0.8 - th, y1 - 0.8],
        false,
    );

    // The front.
    let bh = b.r(2.5, 4.5);
    let bm = b.pick(&[Mat::Dark, Mat::Light, Mat::Metal, Mat::Second]);
    let yb = y0 + 0.5 + bh;
    b.cuboid(
        "bumper_front",
        bm,
        [-width / 2.0 - 0.3, y0 + 0.5, z1 - 1.0],
        [width / 2.0 + 0.3, yb, z1 + 1.5],
    );
    b.cuboid(
        "bumper_back",
        bm,
        [-width / 2.0 - 0.3, y0 + 0.5, z0 - 1.5],
        [width / 2.0 + 0.3, yb, z0 + 1.0],
    );
    let round = kind == Minibus && b.chance(0.6);
    let lw = if round { b.r(4.0, 5.5) } else { b.r(5.0, 8.0) };
    let lh = if round { lw } else { b.r(2.5, 4.0) };
    let ly1 = yf1 - 0.5;
    let ly0 = (ly1 - lh).max(yb + 1.0);
    light_pair(
        b,
        "headlight",
        HEADLIGHT,
        body,
        Face::Front,
        [width / 2.0 - 1.8 - lw, width / 2.0 - 1.8],
        [ly0, ly1],
        round,
    );
    let gw = width / 2.0 - 2.8 - lw;
    if b.chance(0.7) && gw > 3.0 {
        let gm = b.pick(&[Mat::Dark, Mat::Metal, Mat::Second]);
        b.panel(
            "grille",
            gm,
            body,
            Face::Front,
            [-gw, ly0, gw, ly1],
            0.6,
            0.4,
        );
    }
    if b.chance(0.6) {
        b.panel(
            "plate",
            Mat::White,
            body,
            Face::Front,
            [-4.5, yb + 0.3, 4.5, (yb + 2.6).min(ly0 - 0.2)],
            0.3,
            0.3,
        );
    }
    if b.chance(0.75) {
        let mm = b.pick(&[Mat::Dark, Mat::Main]);
        let m = b.cuboid(
            "mirror_r",
            mm,
            [cw - 0.5, y1 + 1.0, zb_f - 3.0],
            [width / 2.0 + 2.5, y1 + 5.0, zb_f - 1.0],
        );
        b.mirror_x(m, "mirror_l");
    }

    let track = width / 2.0 - ww / 2.0 - b.r(-0.3, 1.5);
    wheels(b, r, ww, track, &[zr, zf]);

    if kind != Minivan && b.chance(0.35) {
        let rm = rack_mat(b);
        let rail = b.cuboid(
            "roof_rack_r",
            rm,
            [cw - 3.0, yt, z0 + 4.0],
            [cw - 1.5, yt + 2.0, zt_f - rf - 2.0],
        );
        b.mirror_x(rail, "roof_rack_l");
        let n = b.int(2, 4);
        let span = zt_f - rf - 2.0 - (z0 + 4.0);
        for k in 0..n {
            let z = z0 + 4.0 + span * (k as f64 + 0.5) / n as f64;
            b.cuboid(
                &format!("roof_bar_{k}"),
                rm,
                [-cw + 1.5, yt + 1.0, z - 0.7],
                [cw - 1.5, yt + 2.0, z + 0.7],
            );
        }
    }
}

// ---------------------------------------------------------------------------------------
// Pickups.

/// A pickup truck: a bonnet and a cab (single or crew) in front of an open bed, the bed's
/// walls and tailgate around a floor seen from above, big wheels under high arches,
/// lights, bumpers, a grille, mirrors; a roll bar, cargo in the bed, side steps, a roof
/// light bar.
fn pickup(b: &mut Builder) {
    distinct_colours(b);
    let len = b.r(88.0, 100.0);
    let width = b.r(38.0, 45.0);
    let r = len * b.r(0.075, 0.092);
    let y0 = r * b.r(0.6, 0.95);
    let gap = b.r(1.0, 2.2);
    let y_floor = 2.0 * r + gap + b.r(0.5, 1.5);
    let y_belt = y_floor + b.r(0.07, 0.1) * len;
    let cab_h = len * b.r(0.12, 0.15);
    let yt = y_belt + cab_h;
    let (z0, z1) = (-len / 2.0, len / 2.0);
    let hood = len * b.r(0.24, 0.3);
    let zb_f = z1 - hood;
    let slope_f = len * b.r(0.06, 0.1);
    let crew = b.chance(0.5);
    let cab_len = len
        * if crew {
            b.r(0.3, 0.35)
        } else {
            b.r(0.18, 0.22)
        };
    let z_cb = zb_f - cab_len;
    let zf = z1 - r - r * b.r(0.5, 1.0);
    let zr = (z0 + r + r * b.r(0.6, 1.2)).min(z_cb - r - gap - 1.5);
    let arches = [[zr, r, r + gap], [zf, r, r + gap]];
    let cap = y_floor - 1.0;

    // The body in two prisms, the front up to the belt and the bed's base up to its
    // floor, so that the floor is seen from above.
    let nose = b.r(1.5, 4.0);
    let yf1 = y_belt - r * b.r(0.15, 0.35);
    let front = arched(
        z_cb,
        z1 - 1.5,
        y0,
        &arches[1..],
        cap,
        &[
            [z1, y0 + 1.5],
            [z1, yf1],
            [z1 - nose, y_belt],
            [z_cb, y_belt],
        ],
    );
    let body = b.prism("body", Mat::Main, Axis::X, front, -width / 2.0, width / 2.0);
    let rear = arched(
        z0 + 1.0,
        z_cb,
        y0,
        &arches[..1],
        cap,
        &[[z_cb, y_floor], [z0, y_floor], [z0, y0 + 1.0]],
    );
    b.prism("bed", Mat::Main, Axis::X, rear, -width / 2.0, width / 2.0);
    let cw = width / 2.0 - b.r(0.8, 2.2);
    let cab = b.prism(
        "cab",
        Mat::Main,
        Axis::X,
        vec![
            [z_cb, y_belt],
            [zb_f, y_belt],
            [zb_f - slope_f, yt],
            [z_cb + 0.8, yt],
        ],
        -cw,
        cw,
    );
    let ws = plate([zb_f, y_belt], [zb_f - slope_f, yt], 0.0, 0.5, -1.0);
    b.prism("windshield", Mat::Glass, Axis::X, ws, -cw + 1.5, cw - 1.5);
    b.panel(
        "rear_window",
        Mat::Glass,
        cab,
        Face::Back,
        [-cw + 3.0, y_belt + 0.35 * cab_h, cw - 3.0, yt - 1.5],
        0.8,
        0.4,
    );
    let m = b.r(1.0, 1.8);
    let yw = [y_belt + m, yt - m];
    let fe = |y: f64| zb_f - slope_f * (y - y_belt) / cab_h - m;
    let re = z_cb + 0.8 + m;
    let splits = if crew { vec![b.r(0.45, 0.55)] } else { vec![] };
    let pw = b.r(1.2, 2.2);
    let wins = window_row([re, re], [fe(yw[0]), fe(yw[1])], yw, &splits, pw);
    for (k, w) in wins.into_iter().enumerate() {
        both_sides(
            b,
            &format!("window_{k}"),
            Mat::Glass,
            cab,
            Profile::Polygon(w),
            0.4,
        );
    }

    // The bed: walls and tailgate on the floor, a liner seen from above.
    let wt = b.r(1.0, 2.0);
    let wall = b.cuboid(
        "bed_wall_r",
        Mat::Main,
        [width / 2.0 - wt, y_floor, z0],
        [width / 2.0, y_belt, z_cb],
    );
    b.mirror_x(wall, "bed_wall_l");
    let gate = b.cuboid(
        "tailgate",
        Mat::Main,
        [-width / 2.0 + wt, y_floor, z0],
        [width / 2.0 - wt, y_belt, z0 + wt],
    );
    let liner_mat = b.pick(&[Mat::Dark, Mat::Second, Mat::Dark]);
    b.cuboid(
        "bed_floor",
        liner_mat,
        [-width / 2.0 + wt, y_floor, z0 + wt],
        [width / 2.0 - wt, y_floor + 0.4, z_cb],
    );
    b.panel(
        "tailgate_handle",
        Mat::Dark,
        gate,
        Face::Back,
        [-2.5, y_belt - 2.5, 2.5, y_belt - 1.3],
        0.4,
        0.3,
    );
    let th = (y_belt - y_floor) * b.r(0.4, 0.8);
    light_pair(
        b,
        "taillight",
        TAILLIGHT,
        gate,
        Face::Back,
        [width / 2.0 - wt - 3.0, width / 2.0 - wt - 0.5],
        [y_belt - 0.8 - th, y_belt - 0.8],
        false,
    );

    // Wheels.
    let ww = b.r(7.0, 9.5);
    let track = width / 2.0 - ww / 2.0 - b.r(-0.8, 1.2);
    wheels(b, r, ww, track, &[zr, zf]);

    // The front.
    let bh = b.r(3.0, 5.0);
    let bm = b.pick(&[Mat::Metal, Mat::Dark, Mat::Light]);
    let yb = y0 + 0.5 + bh;
    b.cuboid(
        "bumper_front",
        bm,
        [-width / 2.0 - 0.5, y0 + 0.5, z1 - 1.0],
        [width / 2.0 + 0.5, yb, z1 + 2.0],
    );
    b.cuboid(
        "bumper_back",
        bm,
        [-width / 2.0 - 0.5, y0 + 0.5, z0 - 2.0],
        [width / 2.0 + 0.5, yb, z0 + 0.5],
    );
    let lw = b.r(5.0, 8.0);
    let lh = b.r(3.0, 5.0).min(yf1 - yb - 1.5);
    light_pair(
        b,
        "headlight",
        HEADLIGHT,
        body,
        Face::Front,
        [width / 2.0 - 1.5 - lw, width / 2.0 - 1.5],
        [yf1 - 0.5 - lh, yf1 - 0.5],
        false,
    );
    let gw = width / 2.0 - 2.5 - lw;
    let gm = b.pick(&[Mat::Dark, Mat::Metal, Mat::Second]);
    b.panel(
        "grille",
        gm,
        body,
        Face::Front,
        [-gw, yb + 1.0, gw, yf1 - 0.5],
        0.8,
        0.4,
    );
    if b.chance(0.75) {
        let mm = b.pick(&[Mat::Dark, Mat::Main, Mat::Metal]);
        let m = b.cuboid(
            "mirror_r",
            mm,
            [cw - 0.5, y_belt + 0.5, zb_f - 3.0],
            [width / 2.0 + 2.5, y_belt + 4.0, zb_f - 0.8],
        );
        b.mirror_x(m, "mirror_l");
    }
    if b.chance(0.5) {
        let hm = b.pick(&[Mat::Dark, Mat::Light]);
        let hz = z_cb + if crew { 0.5 * cab_len } else { 2.0 } + 2.5;
        side_panels(
            b,
            "handle",
            hm,
            body,
            [hz, y_belt - 3.0, hz + 3.0, y_belt - 2.0],
            0.4,
            0.4,
        );
    }

    // Options.
    if b.chance(0.3) {
        // Side steps between the wheels.
        let sm = rack_mat(b);
        let s = b.cuboid(
            "step_r",
            sm,
            [width / 2.0 - 1.0, y0 - 0.5, zr + r + gap + 1.0],
            [width / 2.0 + 2.5, y0 + 1.0, zf - r - gap - 1.0],
        );
        b.mirror_x(s, "step_l");
    }
    if b.chance(0.3) {
        // A roll bar behind the cab.
        let rm = rack_mat(b);
        let rz = z_cb - 1.5;
        let rh = yt + b.r(0.0, 2.0);
        let p = b.cuboid(
            "rollbar_post_r",
            rm,
            [width / 2.0 - wt - 1.8, y_belt, rz - 1.8],
            [width / 2.0 - wt, rh, rz],
        );
        b.mirror_x(p, "rollbar_post_l");
        b.cuboid(
            "rollbar_top",
            rm,
            [-width / 2.0 + wt, rh - 1.8, rz - 1.8],
            [width / 2.0 - wt, rh, rz],
        );
    } else if b.chance(0.2) {
        let lb = b.cuboid(
            "light_bar",
            Mat::Dark,
            [-cw + 3.0, yt, z_cb + 3.0],
            [cw - 3.0, yt + 1.5, z_cb + 5.0],
        );
        b.panel(
            "light_bar_lamps",
            HEADLIGHT,
            lb,
            Face::Front,
            [-cw + 4.0, yt + 0.3, cw - 4.0, yt + 1.2],
            0.3,
            0.3,
        );
    }
    if b.chance(0.3) {
        // Cargo in the bed.
        let cm = b.pick(&[Mat::Wood, Mat::Light, Mat::Accent]);
        let cl = (z_cb - z0) * b.r(0.25, 0.5);
        let cz = z0 + wt + b.r(1.0, 4.0);
        let ch = (yt - y_floor) * b.r(0.4, 0.8);
        let cx = (width / 2.0 - wt) * b.r(0.4, 0.85);
        let c = b.cuboid(
            "cargo",
            cm,
            [-cx, y_floor + 0.4, cz],
            [cx, y_floor + 0.4 + ch, cz + cl],
        );
        if cm == Mat::Wood {
            b.panel(
                "cargo_band",
                Mat::WoodDark,
                c,
                Face::Top,
                [-cx, cz + 0.4 * cl, cx, cz + 0.6 * cl],
                0.0,
                0.3,
            );
        }
    }
}

// ---------------------------------------------------------------------------------------
// Delivery trucks.

/// A delivery truck: a cab (cab-over with a flat face, or with a bonnet) in front of a
/// tall cargo box on a dark chassis, one front and one or two rear axles; windshield,
/// door windows, lights, grille, bumpers, mirrors; a logo panel or a stripe on the box,
/// a roll-up or swing door at the back, fuel tanks, mud flaps, an exhaust stack, a roof
/// fairing.
fn truck(b: &mut Builder) {
    distinct_colours(b);
    let len = b.r(90.0, 100.0);
    let width = b.r(30.0, 36.0);
    let r = b.r(6.0, 8.0);
    let tandem = b.chance(0.4);
    let cabover = b.chance(0.5);
    let (z0, z1) = (-len / 2.0, len / 2.0);
    let gap = b.r(0.6, 1.5);
    let y_ch0 = r * b.r(0.7, 0.95);
    let y_floor = 2.0 * r + gap + b.r(1.0, 3.0);
    let box_h = len * b.r(0.3, 0.38);
    let y_box1 = y_floor + box_h;
    let cab_len = len
        * if cabover {
            b.r(0.17, 0.22)
        } else {
            b.r(0.27, 0.33)
        };
    let z_cb = z1 - cab_len;
    let z_box1 = z_cb - b.r(0.8, 2.0);
    let cab_top = y_floor + box_h * b.r(0.6, 0.85);
    let y_cab0 = y_ch0 + 0.5;
    let zf = z1
        - r
        - r * if cabover {
            b.r(0.6, 1.2)
        } else {
            b.r(0.5, 1.0)
        };
    let zr1 = z0 + len * b.r(0.14, 0.22) + if tandem { r + 1.0 } else { 0.0 };
    let mut rear_axles = vec![zr1];
    if tandem {
        rear_axles = vec![zr1 - r - 0.8, zr1 + r + 0.8];
    }
    let cab_mat = Mat::Main;
    let rake = b.r(1.0, 4.0);
    let rt = b.r(1.5, 3.5);
    let front_arch = [[zf, r, r + gap]];

    // The cab: one prism for a cab-over, a bonnet and a cab on it for the other.
    let cw = width / 2.0 - b.r(0.5, 1.5);
    let (cab, cab_upper, ws_seg, y_win0, y_face_top) = if cabover {
        let y_ws0 = cab_top - (cab_top - y_cab0) * b.r(0.38, 0.48);
        let profile = arched(
            z_cb,
            z1 - 1.0,
            y_cab0,
            &front_arch,
            y_ws0 - 2.0,
            &[
                [z1, y_cab0 + 1.0],
                [z1, y_ws0],
                [z1 - rake, cab_top - rt],
                [z1 - rake - rt, cab_top],
                [z_cb, cab_top],
                [z_cb, y_cab0],
            ],
        );
        let cab = b.prism("cab", cab_mat, Axis::X, profile, -cw, cw);
        (
            cab,
            cab,
            ([z1, y_ws0], [z1 - rake, cab_top - rt]),
            y_ws0 + 0.5,
            y_ws0,
        )
    } else {
        let y_hood = y_cab0 + (cab_top - y_cab0) * b.r(0.42, 0.55);
        let z_ws = z1 - len * b.r(0.1, 0.15);
        let profile = arched(
            z_cb,
            z1 - 1.0,
            y_cab0,
            &front_arch,
            y_hood - 2.0,
            &[
                [z1, y_cab0 + 1.0],
                [z1, y_hood - 2.0],
                [z1 - 2.5, y_hood],
                [z_cb, y_hood],
                [z_cb, y_cab0],
            ],
        );
        let cab = b.prism("cab", cab_mat, Axis::X, profile, -cw, cw);
        let upper = b.prism(
            "cab_upper",
            cab_mat,
            Axis::X,
            vec![
                [z_cb, y_hood],
                [z_ws, y_hood],
                [z_ws - rake, cab_top - 1.0],
                [z_ws - rake - 1.5, cab_top],
                [z_cb, cab_top],
            ],
            -cw,
            cw,
        );
        (
            cab,
            upper,
            ([z_ws, y_hood], [z_ws - rake, cab_top - 1.0]),
            y_hood + 1.0,
            y_hood - 2.0,
        )
    };
    let ws = plate(ws_seg.0, ws_seg.1, 0.0, 0.5, -1.0);
    b.prism("windshield", Mat::Glass, Axis::X, ws, -cw + 1.5, cw - 1.5);
    let (ws_a, ws_b) = ws_seg;
    let fe = |y: f64| ws_a[0] + (ws_b[0] - ws_a[0]) * (y - ws_a[1]) / (ws_b[1] - ws_a[1]) - 1.2;
    let yw = [y_win0, cab_top - 1.5];
    let wz0 = z_cb + b.r(1.5, 3.0);
    let win = vec![
        [wz0, yw[0]],
        [fe(yw[0]), yw[0]],
        [fe(yw[1]), yw[1]],
        [wz0, yw[1]],
    ];
    both_sides(
        b,
        "window",
        Mat::Glass,
        cab_upper,
        Profile::Polygon(win),
        0.4,
    );
    let hm = b.pick(&[Mat::Dark, Mat::Light]);
    side_panels(
        b,
        "handle",
        hm,
        cab_upper,
        [wz0 + 0.5, yw[0] - 2.5, wz0 + 3.5, yw[0] - 1.5],
        0.4,
        0.4,
    );
    if cabover && b.chance(0.25) {
        // A fairing on the cab roof up to the box top.
        b.prism(
            "roof_fairing",
            cab_mat,
            Axis::X,
            vec![
                [z1 - rake - rt - 3.0, cab_top],
                [z_cb + 1.0, cab_top],
                [z_cb + 1.0, y_box1 - 0.8],
                [z_cb + 4.0, y_box1 - 0.8],
            ],
            -cw + 1.0,
            cw - 1.0,
        );
    }

    // Chassis and box.
    let y_rail = (r * b.r(1.1, 1.35)).min(y_floor - 2.5);
    b.cuboid(
        "chassis",
        Mat::Dark,
        [-(width / 2.0 - 6.0), y_rail, z0 + 2.0],
        [width / 2.0 - 6.0, y_floor, z_cb + 2.0],
    );
    // Not white: a white box on the white page is lost in flat drawings.
    let box_mat = b.pick(&[Mat::Metal, Mat::Main, Mat::Main, Mat::Second, Mat::Accent]);
    let box_r = b.r(0.0, 1.5);
    let cargo = b.rounded(
        "box",
        box_mat,
        Axis::X,
        [-width / 2.0, y_floor, z0],
        [width / 2.0, y_box1, z_box1],
        box_r,
    );
    if b.chance(0.6) {
        let lm = if box_mat == Mat::Main {
            b.pick(&[Mat::White, Mat::Accent])
        } else {
            b.pick(&[Mat::Main, Mat::Accent])
        };
        let lz = (z_box1 - z0) * b.r(0.08, 0.2);
        let lh = box_h * b.r(0.3, 0.55);
        let ly = y_floor + b.r(0.3, 0.6) * (box_h - lh);
        let lr = b.r(0.0, 4.0);
        side_panels(
            b,
            "logo",
            lm,
            cargo,
            [z0 + lz, ly, z_box1 - lz, ly + lh],
            lr,
            0.3,
        );
    } else if b.chance(0.5) {
        let sm = if box_mat == Mat::Main {
            Mat::Accent
        } else {
            Mat::Main
        };
        let sh = b.r(2.0, 5.0);
        let sy = y_floor + b.r(2.0, 6.0);
        side_panels(
            b,
            "stripe",
            sm,
            cargo,
            [z0 + 1.0, sy, z_box1 - 1.0, sy + sh],
            0.0,
            0.3,
        );
    }
    // The back door.
    if b.chance(0.5) {
        let dm = b.pick(&[Mat::Light, Mat::Metal, Mat::Second]);
        let door = b.panel(
            "rollup_door",
            dm,
            cargo,
            Face::Back,
            [
                -width / 2.0 + 2.0,
                y_floor + 0.8,
                width / 2.0 - 2.0,
                y_box1 - 2.0,
            ],
            0.0,
            0.3,
        );
        let n = b.int(3, 5);
        for k in 0..n {
            let y = y_floor + 0.8 + (box_h - 2.8) * (k as f64 + 1.0) / (n as f64 + 1.0);
            b.panel(
                &format!("door_rib_{k}"),
                Mat::Dark,
                door,
                Face::Back,
                [-width / 2.0 + 2.5, y - 0.4, width / 2.0 - 2.5, y + 0.4],
                0.0,
                0.2,
            );
        }
    } else {
        b.panel(
            "door_seam",
            Mat::Dark,
            cargo,
            Face::Back,
            [-0.4, y_floor + 0.8, 0.4, y_box1 - 1.0],
            0.0,
            0.3,
        );
        for (sx, side) in [(1.0, "r"), (-1.0, "l")] {
            let x = sx * 2.0;
            b.panel(
                &format!("door_lock_{side}"),
                Mat::Metal,
                cargo,
                Face::Back,
                [
                    x - 0.5,
                    y_floor + 0.2 * box_h,
                    x + 0.5,
                    y_floor + 0.75 * box_h,
                ],
                0.2,
                0.3,
            );
        }
    }
    b.cuboid(
        "bumper_back",
        Mat::Dark,
        [-width / 2.0 + 1.0, y_rail - 2.5, z0 - 1.0],
        [width / 2.0 - 1.0, y_rail + 0.5, z0 + 1.0],
    );
    light_pair(
        b,
        "taillight",
        TAILLIGHT,
        cargo,
        Face::Back,
        [width / 2.0 - 1.6, width / 2.0 - 0.4],
        [y_floor + 1.0, y_floor + 5.0],
        false,
    );

    // The front face.
    let bm = b.pick(&[Mat::Dark, Mat::Metal, Mat::Light]);
    let bh = b.r(3.0, 5.0);
    let yb = y_cab0 + bh;
    b.cuboid(
        "bumper_front",
        bm,
        [-width / 2.0, y_cab0, z1 - 1.0],
        [width / 2.0, yb, z1 + 1.5],
    );
    let face_top = y_face_top - 1.0;
    let lw = b.r(3.5, 6.0);
    let lh = b.r(2.5, 4.0).min(face_top - yb - 1.0);
    let round = b.chance(0.3);
    light_pair(
        b,
        "headlight",
        HEADLIGHT,
        cab,
        Face::Front,
        [cw - 1.2 - lw, cw - 1.2],
        [yb + 0.8, yb + 0.8 + lh],
        round,
    );
    let gw = cw - 2.5 - lw;
    if gw > 2.5 && face_top - yb > 3.5 {
        let gm = b.pick(&[Mat::Dark, Mat::Metal, Mat::Second]);
        b.panel(
            "grille",
            gm,
            cab,
            Face::Front,
            [
                -gw,
                yb + 0.8,
                gw,
                face_top.min(yb + 0.8 + (cab_top - y_cab0) * 0.3),
            ],
            0.6,
            0.4,
        );
    }
    if b.chance(0.7) {
        let mz = ws_seg.0[0] - 1.5;
        let m = b.cuboid(
            "mirror_r",
            Mat::Dark,
            [cw + 0.8, y_win0, mz - 1.2],
            [cw + 2.3, y_win0 + 6.0, mz],
        );
        b.mirror_x(m, "mirror_l");
    }

    // Wheels.
    let ww = b.r(5.0, 7.0);
    let track = width / 2.0 - ww / 2.0 - b.r(0.3, 1.5);
    let rims = Rims::random(b);
    axle(b, 0, r, ww, track, r, zf, rims);
    for (k, &z) in rear_axles.iter().enumerate() {
        axle(b, k + 1, r, ww, track, r, z, rims);
    }

    // Options under and behind the cab.
    let last = rear_axles.iter().cloned().fold(f64::INFINITY, f64::min);
    let first_rear = rear_axles.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    let tank_z1 = zf - r - gap - 1.0;
    let tank_len = b.r(8.0, 13.0).min(tank_z1 - first_rear - r - 2.0);
    if b.chance(0.6) && tank_len > 4.0 {
        let tr = b.r(2.2, 3.2);
        let t = b.cylinder(
            "fuel_tank_r",
            Mat::Metal,
            Axis::Z,
            [
                width / 2.0 - 6.0 + tr - 0.3,
                y_floor - tr - 0.5,
                tank_z1 - tank_len / 2.0,
            ],
            tr,
            tank_len,
        );
        b.mirror_x(t, "fuel_tank_l");
    }
    if b.chance(0.5) {
        let f = b.cuboid(
            "mudflap_r",
            Mat::Dark,
            [track - ww / 2.0, 1.0, last - r - 2.0],
            [track + ww / 2.0, 2.0 * r + 1.0, last - r - 1.4],
        );
        b.mirror_x(f, "mudflap_l");
    }
    if !cabover && b.chance(0.4) {
        let er = b.r(0.8, 1.3);
        b.cylinder(
            "exhaust",
            Mat::Metal,
            Axis::Y,
            [cw - 2.0, 0.5 * (y_floor + cab_top + 6.0), z_cb - er - 0.2],
            er,
            cab_top + 6.0 - y_floor,
        );
    }
}

// ---------------------------------------------------------------------------------------
// Buses.

/// A bus: a long box on wheel arches (one deck, or a double-decker), a row of windows on
/// each side (per deck), two doors on the kerb side, a big windshield and a destination
/// sign at the front, a rear window and an engine grille at the back, lights, bumpers,
/// mirrors; a stripe, a roof air-conditioning unit, a third axle on long coaches.
fn bus(b: &mut Builder) {
    distinct_colours(b);
    let double = b.chance(0.3);
    let len = b.r(92.0, 100.0);
    let width = b.r(22.0, 26.0);
    let r = b.r(5.2, 7.0);
    let y0 = r * b.r(0.45, 0.7);
    let h = if double {
        b.r(40.0, 46.0)
    } else {
        b.r(27.0, 33.0)
    };
    let (z0, z1) = (-len / 2.0, len / 2.0);
    let rf = b.r(1.5, 4.5);
    let rb = b.r(1.0, 3.5);
    // The face is upright: the painter orders parts by their front-most point, so plates
    // on a raked face would fall behind the body's lower front.
    let slope = 0.0;
    let zf = z1 - len * b.r(0.17, 0.22);
    let zr = z0 + len * b.r(0.2, 0.27);
    let gap = b.r(0.8, 1.6);
    let rr = r + gap;
    let tag = !double && b.chance(0.2);
    let mut arches = vec![[zr, r, rr], [zf, r, rr]];
    let mut axles = vec![zr, zf];
    if tag {
        let zt = zr - 2.0 * r - 1.5;
        arches.push([zt, r, rr]);
        axles.insert(0, zt);
    }
    let cap = 2.0 * r + gap;
    let yw = if double {
        h * b.r(0.18, 0.24)
    } else {
        h * b.r(0.3, 0.4)
    };
    let mut upper = vec![[z1, y0 + 0.8], [z1, yw]];
    upper.extend(arc([z1 - slope - rf, h - rf], rf, 0.0, 90.0, 4));
    upper.extend(arc([z0 + rb, h - rb], rb, 90.0, 180.0, 4));
    upper.push([z0, y0 + 0.8]);
    let profile = arched(z0 + 0.8, z1 - 0.8, y0, &arches, cap, &upper);
    let body = b.prism(
        "body",
        Mat::Main,
        Axis::X,
        profile,
        -width / 2.0,
        width / 2.0,
    );
    let hw = width / 2.0;

    // The front: windshield(s) and the destination sign on the raked face.
    let front_at = |y: f64| z1 - slope * (y - yw) / (h - rf - yw);
    let fseg = |ya: f64, yb: f64| ([front_at(ya), ya], [front_at(yb), yb]);
    let sign_h = b.r(2.0, 3.5);
    let (ws_lo, ws_hi, sign_lo) = if double {
        let s0 = h * b.r(0.46, 0.5);
        (yw, s0 - 0.6, s0)
    } else {
        let s0 = h - rf - 0.6 - sign_h;
        (yw, s0 - 0.6, s0)
    };
    let (a, c) = fseg(ws_lo, ws_hi);
    b.prism(
        "windshield",
        Mat::Glass,
        Axis::X,
        plate(a, c, 0.4, 0.5, -1.0),
        -hw + 1.2,
        hw - 1.2,
    );
    let (a, c) = fseg(sign_lo, sign_lo + sign_h);
    b.prism(
        "sign",
        Mat::Dark,
        Axis::X,
        plate(a, c, 0.0, 0.5, -1.0),
        -hw + 3.0,
        hw - 3.0,
    );
    if b.chance(0.6) {
        let (a, c) = fseg(sign_lo + 0.5, sign_lo + sign_h - 0.5);
        b.prism(
            "sign_text",
            AMBER,
            Axis::X,
            plate(a, c, 0.0, 0.9, -1.0),
            -hw + 5.0,
            hw - 8.0,
        );
    }
    if double {
        let (a, c) = fseg(sign_lo + sign_h + 1.0, h - rf - 0.5);
        b.prism(
            "front_window_upper",
            Mat::Glass,
            Axis::X,
            plate(a, c, 0.3, 0.5, -1.0),
            -hw + 1.2,
            hw - 1.2,
        );
    }
    let bh = b.r(2.0, 3.5);
    let bm = b.pick(&[Mat::Dark, Mat::Light, Mat::Metal, Mat::Second]);
    b.cuboid(
        "bumper_front",
        bm,
        [-hw - 0.2, y0 + 0.3, z1 - 1.0],
        [hw + 0.2, y0 + 0.3 + bh, z1 + 1.2],
    );
    b.cuboid(
        "bumper_back",
        bm,
        [-hw - 0.2, y0 + 0.3, z0 - 1.2],
        [hw + 0.2, y0 + 0.3 + bh, z0 + 1.0],
    );
    let yl = y0 + 0.3 + bh + 0.8;
    let lh = b.r(2.0, 3.2).min(yw - yl - 0.5).max(1.0);
    let round = b.chance(0.35);
    let lw = if round { lh } else { b.r(3.0, 5.0) };
    let tl = b.r(2.5, 5.0);
    let eg = b.r(2.5, 4.5);
    light_pair(
        b,
        "headlight",
        HEADLIGHT,
        body,
        Face::Front,
        [hw - 1.0 - lw, hw - 1.0],
        [yl, yl + lh],
        round,
    );
    light_pair(
        b,
        "taillight",
        TAILLIGHT,
        body,
        Face::Back,
        [hw - 2.6, hw - 0.8],
        [yl, yl + tl],
        false,
    );
    if b.chance(0.6) {
        b.panel(
            "engine_grille",
            Mat::Dark,
            body,
            Face::Back,
            [-hw + 5.0, yl, hw - 5.0, yl + eg],
            0.5,
            0.4,
        );
    }

    // Side windows: one row per deck; doors on the kerb side.
    let kerb = if b.chance(0.8) { -1.0 } else { 1.0 };
    let bands: Vec<([f64; 2], usize)> = if double {
        let n_lo = b.int(4, 5);
        let n_hi = n_lo + b.int(0, 1);
        vec![
            ([h * b.r(0.24, 0.3), h * b.r(0.44, 0.48)], n_lo),
            ([h * b.r(0.56, 0.6), h - b.r(2.5, 3.5)], n_hi),
        ]
    } else {
        let n = b.int(5, 7);
        vec![([h * b.r(0.44, 0.52), h - b.r(2.5, 4.0)], n)]
    };
    let pw = b.r(0.8, 1.6);
    let wr = b.r(0.2, 1.2);
    let za = z0 + b.r(1.5, 3.0);
    let zb = z1 - slope - b.r(1.5, 3.0);
    let dw = b.r(6.5, 8.5);
    let front_door = [zf + rr + 0.8, (zf + rr + 0.8 + dw).min(z1 - 1.5)];
    let mid_door = {
        let c = 0.5 * (zr + zf) + b.r(-0.1, 0.1) * (zf - zr);
        [c - dw / 2.0, c + dw / 2.0]
    };
    let mut doors = vec![mid_door];
    if front_door[1] - front_door[0] > 5.0 {
        doors.push(front_door);
    }
    for (bi, (band, n)) in bands.iter().enumerate() {
        let step = (zb - za + pw) / *n as f64;
        for k in 0..*n {
            let a = za + k as f64 * step;
            let c = a + step - pw;
            for (sx, face, side) in [(1.0, Face::Right, "r"), (-1.0, Face::Left, "l")] {
                let blocked =
                    bi == 0 && sx == kerb && doors.iter().any(|d| c > d[0] - 0.5 && a < d[1] + 0.5);
                if blocked {
                    continue;
                }
                b.panel(
                    &format!("window_{bi}_{k}_{side}"),
                    Mat::Glass,
                    body,
                    face,
                    [a, band[0], c, band[1]],
                    wr,
                    0.4,
                );
            }
        }
    }
    let kerb_face = if kerb > 0.0 { Face::Right } else { Face::Left };
    let door_top = bands[0].0[1];
    let frame = b.pick(&[Mat::Dark, Mat::Second, Mat::Metal]);
    for (k, d) in doors.iter().enumerate() {
        let fr = b.panel(
            &format!("door_{k}"),
            frame,
            body,
            kerb_face,
            [d[0], y0 + 0.8, d[1], door_top],
            0.3,
            0.3,
        );
        let mid = 0.5 * (d[0] + d[1]);
        for (j, (p, q)) in [(d[0] + 0.6, mid - 0.3), (mid + 0.3, d[1] - 0.6)]
            .into_iter()
            .enumerate()
        {
            b.panel(
                &format!("door_{k}_glass_{j}"),
                Mat::Glass,
                fr,
                kerb_face,
                [p, y0 + 2.0, q, door_top - 0.6],
                0.3,
                0.2,
            );
        }
    }
    // The back window(s).
    let rear_lo = bands.last().map(|x| x.0[0]).unwrap_or(h * 0.5);
    b.panel(
        "rear_window",
        Mat::Glass,
        body,
        Face::Back,
        [-hw + 2.0, rear_lo, hw - 2.0, h - rb - 1.0],
        0.8,
        0.4,
    );
    if double {
        b.panel(
            "rear_window_lower",
            Mat::Glass,
            body,
            Face::Back,
            [-hw + 3.0, bands[0].0[0], hw - 3.0, bands[0].0[1]],
            0.8,
            0.4,
        );
    }
    if b.chance(0.5) {
        let band_lo = bands[0].0[0];
        let sh = b.r(1.2, 2.5);
        let sy = (band_lo - sh - b.r(0.6, 2.0)).max(cap + 0.5);
        if sy + sh < band_lo - 0.2 {
            side_panels(
                b,
                "stripe",
                Mat::Accent,
                body,
                [z0 + 0.5, sy, z1 - 0.5, sy + sh],
                0.0,
                0.3,
            );
        }
    }
    if b.chance(0.7) {
        let mm = b.pick(&[Mat::Dark, Mat::Main]);
        let m = b.cuboid(
            "mirror_r",
            mm,
            [hw - 0.5, yw - 1.0, z1 - 0.5],
            [hw + 1.8, yw + 4.5, z1 + 1.5],
        );
        b.mirror_x(m, "mirror_l");
    }
    if !double && b.chance(0.5) {
        let am = b.pick(&[Mat::Light, Mat::White, Mat::Second]);
        let l = len * b.r(0.15, 0.3);
        let c = b.r(-0.2, 0.15) * len;
        let ah = b.r(1.5, 3.0);
        b.rounded(
            "roof_unit",
            am,
            Axis::X,
            [-hw + 3.0, h - 0.5, c - l / 2.0],
            [hw - 3.0, h + ah, c + l / 2.0],
            0.8,
        );
    } else if b.chance(0.6) {
        let n = b.int(1, 3);
        let hm = b.pick(&[Mat::Light, Mat::Second, Mat::Dark]);
        for k in 0..n {
            let c = z0 + len * (k as f64 + 0.6) / (n as f64 + 0.4);
            b.panel(
                &format!("roof_hatch_{k}"),
                hm,
                body,
                Face::Top,
                [-0.35 * hw, c - 3.0, 0.35 * hw, c + 3.0],
                0.5,
                0.5,
            );
        }
    }

    let ww = b.r(4.0, 6.0);
    let track = hw - ww / 2.0 - b.r(0.3, 1.2);
    let rims = Rims::random(b);
    for (k, &z) in axles.iter().enumerate() {
        axle(b, k, r, ww, track, r, z, rims);
    }
}

// ---------------------------------------------------------------------------------------
// Tractors.

/// A farm tractor: big rear wheels under fenders, small front wheels, a narrow bonnet
/// with a grille and headlights, a glass cab with corner posts and a roof (or an open
/// seat with a steering wheel under a roll bar), an exhaust stack; tyre treads, front
/// fenders, front weights, an air intake, a beacon, a rear hitch.
fn tractor(b: &mut Builder) {
    distinct_colours(b);
    let rr = b.r(19.0, 23.0);
    let rw = b.r(9.0, 13.0);
    let fr = rr * b.r(0.5, 0.65);
    let fw = b.r(5.5, 8.0);
    let wb = rr * b.r(2.2, 2.7);
    let ov = fr * b.r(0.2, 0.6);
    let zr = -(wb + fr + ov - rr - 1.0) / 2.0;
    let zf = zr + wb;
    let zn = zf + fr + ov;
    let hw = rr * b.r(0.3, 0.4);
    let cw = rr * b.r(0.55, 0.7);
    let track_r = cw + rw / 2.0 + b.r(1.0, 3.0);
    let track_f = hw + fw / 2.0 + b.r(1.5, 4.0);
    let yh = rr * b.r(1.45, 1.75);
    let yhb = fr * b.r(0.6, 0.9);
    let zc0 = zr - rr * b.r(0.45, 0.65);
    let zc1 = zr + rr * b.r(0.5, 0.75);
    let y_cf = rr * b.r(1.05, 1.25);

    // Bonnet and chassis.
    let nose_r = b.r(2.0, 5.0);
    let hood = b.prism(
        "hood",
        Mat::Main,
        Axis::X,
        vec![
            [zc1 - 1.0, yhb],
            [zn, yhb],
            [zn, yh - nose_r],
            [zn - 1.5 * nose_r, yh],
            [zc1 - 1.0, yh],
        ],
        -hw,
        hw,
    );
    let chassis_mat = b.pick(&[Mat::Dark, Mat::Second]);
    b.cuboid(
        "chassis",
        chassis_mat,
        [-0.75 * hw, fr * 0.5, zr],
        [0.75 * hw, yhb + 1.0, zn - 1.0],
    );
    let gm = b.pick(&[Mat::Dark, Mat::Metal, Mat::Second]);
    b.panel(
        "grille",
        gm,
        hood,
        Face::Front,
        [-hw + 1.2, yhb + 1.0, hw - 1.2, yh - nose_r - 0.5],
        0.6,
        0.4,
    );
    if b.chance(0.6) {
        // Headlights on the bonnet's sides near the nose, or on the grille.
        let ly = yh - nose_r - 3.5;
        light_pair(
            b,
            "headlight",
            HEADLIGHT,
            hood,
            Face::Front,
            [hw - 3.5, hw - 1.0],
            [ly, ly + 2.5],
            true,
        );
    }
    if b.chance(0.4) {
        let wm = b.pick(&[Mat::Dark, Mat::Second, Mat::Metal]);
        let wl = b.r(2.5, 5.0);
        b.cuboid(
            "front_weights",
            wm,
            [-hw - 1.0, yhb - 1.0, zn],
            [hw + 1.0, yhb + (yh - yhb) * 0.45, zn + wl],
        );
    }
    if b.chance(0.5) {
        let vm = b.pick(&[Mat::Dark, Mat::Second]);
        side_panels(
            b,
            "vent",
            vm,
            hood,
            [
                zn - 0.45 * (zn - zc1),
                yh - 0.4 * (yh - yhb),
                zn - 3.0,
                yh - 2.0,
            ],
            0.5,
            0.3,
        );
    }

    // The cab or the open seat.
    let y_roof = rr * b.r(2.9, 3.3);
    let roof_mat = b.pick(&[Mat::Main, Mat::Light, Mat::Second, Mat::Main]);
    let closed = b.chance(0.7);
    let base_h = b.r(2.0, 6.0);
    b.cuboid(
        "cab_base",
        Mat::Main,
        [-cw, y_cf - 1.0, zc0],
        [cw, y_cf + base_h, zc1],
    );
    let post = b.r(1.4, 2.4);
    let post_mat = b.pick(&[Mat::Dark, Mat::Main, Mat::Second]);
    let posts_top = if closed {
        y_roof
    } else {
        y_roof - b.r(0.0, 3.0)
    };
    if closed {
        b.cuboid(
            "cab_glass",
            Mat::Glass,
            [-cw + 0.3, y_cf + base_h, zc0 + 0.3],
            [cw - 0.3, y_roof, zc1 - 0.3],
        );
        for (sz, zname) in [(1.0, "f"), (-1.0, "b")] {
            let z = if sz > 0.0 { zc1 - post } else { zc0 };
            let p = b.cuboid(
                &format!("post_{zname}r"),
                post_mat,
                [cw - post, y_cf + base_h, z],
                [cw, y_roof, z + post],
            );
            b.mirror_x(p, &format!("post_{zname}l"));
        }
    } else {
        // An open seat, a steering wheel, and a roll bar behind.
        let sm = b.pick(&[Mat::Dark, Mat::Second]);
        let sz = zr - rr * 0.1;
        b.cuboid(
            "seat",
            sm,
            [-5.0, y_cf + base_h, sz - 3.0],
            [5.0, y_cf + base_h + 2.5, sz + 4.0],
        );
        b.cuboid(
            "seat_back",
            sm,
            [-5.0, y_cf + base_h, sz - 4.5],
            [5.0, y_cf + base_h + 9.0, sz - 2.5],
        );
        let sw = [zc1 + 1.0, y_cf + base_h + 10.0];
        b.prism(
            "steering_column",
            Mat::Dark,
            Axis::X,
            bar([zc1 + 3.0, yh], sw, 1.2),
            -0.6,
            0.6,
        );
        b.tube(
            "steering_wheel",
            Mat::Dark,
            Axis::Y,
            [0.0, sw[1], sw[0]],
            4.5,
            3.5,
            1.0,
        );
        for sx in [1.0f64, -1.0] {
            let name = if sx > 0.0 { "rollbar_r" } else { "rollbar_l" };
            let x0 = sx * (cw - post);
            b.cuboid(
                name,
                post_mat,
                [x0.min(sx * cw), y_cf, zc0],
                [x0.max(sx * cw), posts_top, zc0 + post],
            );
        }
        if !b.chance(0.4) {
            b.cuboid(
                "rollbar_top",
                post_mat,
                [-cw, posts_top - post, zc0],
                [cw, posts_top, zc0 + post],
            );
        }
    }
    let has_roof = closed || b.chance(0.4);
    if has_roof {
        let over = b.r(0.5, 2.0);
        let rt = b.r(1.8, 3.2);
        let roof = b.rounded(
            "roof",
            roof_mat,
            Axis::Z,
            [-cw - over, posts_top, zc0 - over],
            [cw + over, posts_top + rt, zc1 + over],
            0.8,
        );
        if b.chance(0.3) {
            b.cylinder(
                "beacon",
                AMBER,
                Axis::Y,
                [0.5 * cw, posts_top + 4.5, 0.5 * (zc0 + zc1)],
                1.4,
                2.5,
            );
        } else if b.chance(0.4) {
            light_pair(
                b,
                "work_light",
                HEADLIGHT,
                roof,
                Face::Front,
                [cw - 4.0, cw - 1.0],
                [posts_top + 0.3, posts_top + 1.6],
                false,
            );
        }
    }

    // Exhaust and intake on the bonnet.
    let er = b.r(0.8, 1.4);
    let ex = hw * b.r(0.3, 0.6);
    let ez = zc1 + b.r(2.0, 5.0);
    let etop = y_roof + b.r(-2.0, 4.0);
    let em = b.pick(&[Mat::Metal, Mat::Dark]);
    b.cylinder(
        "exhaust",
        em,
        Axis::Y,
        [ex, 0.5 * (yh + etop), ez],
        er,
        etop - yh,
    );
    if b.chance(0.5) {
        b.cylinder(
            "exhaust_cap",
            Mat::Dark,
            Axis::Y,
            [ex, etop + 0.6, ez],
            er * 1.3,
            1.2,
        );
    }
    if b.chance(0.35) {
        let ir = b.r(1.2, 1.8);
        b.cylinder(
            "air_intake",
            Mat::Dark,
            Axis::Y,
            [-ex, yh + 3.0, ez],
            ir,
            6.0,
        );
    }

    // Wheels: big rear, small front; treads on some.
    let rims = Rims {
        hub: b.r(0.5, 0.7),
        mat: b.pick(&[Mat::Accent, Mat::Main, Mat::Light, Mat::White, Mat::Accent]),
        cap: Some(b.pick(&[Mat::Metal, Mat::Dark, Mat::Light])),
    };
    for (k, (radius, width, track, z, p)) in
        [(rr, rw, track_r, zr, 0.6), (fr, fw, track_f, zf, 0.4)]
            .into_iter()
            .enumerate()
    {
        // With treads, the lugs stand on the ground round a smaller tyre.
        let tread = b.chance(p);
        let lug = if tread { radius * b.r(0.07, 0.11) } else { 0.0 };
        axle(b, k, radius - lug, width, track, radius, z, rims);
        if !tread {
            continue;
        }
        let n = if k == 0 { b.int(18, 24) } else { b.int(12, 16) };
        let base = radius - lug;
        let mut g = Vec::new();
        for j in 0..n {
            let a0 = 360.0 * j as f64 / n as f64;
            let a1 = a0 + 360.0 / n as f64 * 0.5;
            let pts = [(a0, base), (a0, radius), (a1, radius), (a1, base)];
            for (a, rad) in pts {
                let t = f64::to_radians(a);
                g.push([z + rad * t.cos(), radius + rad * t.sin()]);
            }
        }
        let ring = Profile::holed(
            Profile::Polygon(g),
            Profile::circle([z, radius], base - 0.8),
        );
        let t = b.sweep(
            &format!("tread_{k}r"),
            Mat::Dark,
            Axis::X,
            ring,
            track - width / 2.0,
            track + width / 2.0,
        );
        b.mirror_x(t, &format!("tread_{k}l"));
    }

    // Fenders over the rear wheels; on some, over the front ones.
    let fm = b.pick(&[Mat::Main, Mat::Main, Mat::Second]);
    let fender = b.prism(
        "fender_r",
        fm,
        Axis::X,
        arc_band([zr, rr], rr + 1.2, rr + 2.6, 35.0, 178.0, 16),
        track_r - rw / 2.0 - 0.6,
        track_r + rw / 2.0 + 0.6,
    );
    b.mirror_x(fender, "fender_l");
    if b.chance(0.4) {
        let ff = b.prism(
            "front_fender_r",
            fm,
            Axis::X,
            arc_band([zf, fr], fr + 0.8, fr + 1.8, 20.0, 160.0, 10),
            track_f - fw / 2.0 - 0.4,
            track_f + fw / 2.0 + 0.4,
        );
        b.mirror_x(ff, "front_fender_l");
    }
    if b.chance(0.5) {
        b.cuboid(
            "hitch",
            Mat::Dark,
            [-4.0, rr * 0.55, zr - rr - 2.0],
            [4.0, rr * 0.9, zr - rr * 0.5],
        );
    }
    if b.chance(0.5) {
        let s = b.cuboid(
            "step_r",
            Mat::Dark,
            [cw - 3.0, y_cf * 0.55, zc1 - 1.0],
            [cw + 1.0, y_cf * 0.55 + 1.2, zc1 + 3.0],
        );
        b.mirror_x(s, "step_l");
    }
}
