//! Cycles: bicycles (road, city, mountain), motorbikes (standard, sport, cruiser) and
//! scooters (motor scooters, kick scooters).
//!
//! They are thin along X: wheels are rings or discs along X, the frame tubes prisms along
//! X whose profile is the tube seen from the side, so that from the side the pair parts
//! (fork blades, stays, footpegs) coincide and from the front the whole thing is a narrow
//! upright figure under a wide handlebar.

use crate::object::{Builder, Face};
use crate::palette::{Mat, Theme};
use crate::solid::{Axis, Profile};

use super::vehicles::{
    arc_band, bar, distinct_colours, light_pair, plate, Rims, HEADLIGHT, TAILLIGHT,
};
use super::Category;

pub(super) const CATEGORIES: &[Category] = &[
    Category::new("bicycle", "cycles", Theme::Bright, bicycle),
    Category::new("motorbike", "cycles", Theme::Bright, motorbike),
    Category::new("scooter", "cycles", Theme::Bright, scooter),
];

type P = [f64; 2];

/// `p + d·l`.
fn along(p: P, d: P, l: f64) -> P {
    [p[0] + d[0] * l, p[1] + d[1] * l]
}

/// The unit direction from `p` to `q`.
fn dir(p: P, q: P) -> P {
    let (dx, dy) = (q[0] - p[0], q[1] - p[1]);
    let l = (dx * dx + dy * dy).sqrt().max(1e-9);
    [dx / l, dy / l]
}

/// The unit direction at `deg` degrees (0 towards the front, 90 up).
fn polar(deg: f64) -> P {
    let a = deg.to_radians();
    [a.cos(), a.sin()]
}

/// A tube from `p` to `q` (side profile), `t` thick, spanning `x0..x1`.
#[allow(clippy::too_many_arguments)]
fn tube(b: &mut Builder, name: &str, mat: Mat, p: P, q: P, t: f64, x0: f64, x1: f64) -> usize {
    b.prism(name, mat, Axis::X, bar(p, q, t), x0, x1)
}

/// A pair of tubes from `p` to `q` at `x = ±xc`, each `w` wide along X: fork blades,
/// stays. Named `name_r` and `name_l`.
#[allow(clippy::too_many_arguments)]
fn tube_pair(b: &mut Builder, name: &str, mat: Mat, p: P, q: P, t: f64, xc: f64, w: f64) {
    let i = tube(
        b,
        &format!("{name}_r"),
        mat,
        p,
        q,
        t,
        xc - w / 2.0,
        xc + w / 2.0,
    );
    b.mirror_x(i, &format!("{name}_l"));
}

/// A band (fender) about `c` from `a0` to `a1` degrees, `w` wide along X.
#[allow(clippy::too_many_arguments)]
fn fender(b: &mut Builder, name: &str, mat: Mat, c: P, r0: f64, r1: f64, a: [f64; 2], w: f64) {
    b.prism(
        name,
        mat,
        Axis::X,
        arc_band(c, r0, r1, a[0], a[1], 14),
        -w / 2.0,
        w / 2.0,
    );
}

/// A handlebar along X at `c` (side profile), `w` wide, with grips at its ends.
fn handlebar(b: &mut Builder, mat: Mat, c: P, w: f64, grip: Mat) {
    b.cylinder("handlebar", mat, Axis::X, [0.0, c[1], c[0]], 0.8, w);
    let g = b.cylinder(
        "grip_r",
        grip,
        Axis::X,
        [w / 2.0 - 1.6, c[1], c[0]],
        1.15,
        3.6,
    );
    b.mirror_x(g, "grip_l");
}

/// A single wheel `k` at `x = 0` (a tyre along X, `w` wide, centre `c`) with a hub plate
/// on both faces.
fn wheel(b: &mut Builder, k: usize, c: P, r: f64, w: f64, rims: Rims) {
    let t = b.cylinder(
        &format!("wheel_{k}"),
        Mat::Dark,
        Axis::X,
        [0.0, c[1], c[0]],
        r,
        w,
    );
    for (face, side) in [(Face::Right, "r"), (Face::Left, "l")] {
        let h = b.knob(
            &format!("hub_{k}{side}"),
            rims.mat,
            t,
            face,
            c,
            rims.hub * r,
            0.4,
        );
        if let Some(cm) = rims.cap {
            b.knob(
                &format!("hubcap_{k}{side}"),
                cm,
                h,
                face,
                c,
                0.35 * rims.hub * r,
                0.3,
            );
        }
    }
}

// ---------------------------------------------------------------------------------------
// Bicycles.

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum BikeKind {
    Road,
    City,
    Mountain,
}

/// A bicycle: two wheels (tyre and rim rings, a hub, spokes), a diamond frame of thin
/// tubes (a step-through frame on city bikes, a sloping one on mountain bikes), fork
/// blades and stays in pairs, a saddle on its post, a stem and a handlebar (drops on road
/// bikes), cranks, pedals and a chainring; fenders, a rack, a basket, lamps, a chain or
/// a chain guard, a kickstand, a bottle.
fn bicycle(b: &mut Builder) {
    distinct_colours(b);
    use BikeKind::*;
    let kind = b.pick(&[Road, City, City, Mountain]);
    let r = match kind {
        Road => b.r(18.5, 20.5),
        City => b.r(18.0, 20.0),
        Mountain => b.r(17.0, 19.0),
    };
    let tyre = match kind {
        Road => b.r(1.3, 1.8),
        City => b.r(1.8, 2.4),
        Mountain => b.r(2.8, 3.6),
    };
    let tw = match kind {
        Road => b.r(1.4, 1.8),
        City => b.r(1.9, 2.5),
        Mountain => b.r(2.8, 3.6),
    };
    let t = match kind {
        Road => b.r(1.3, 1.7),
        City => b.r(1.6, 2.2),
        Mountain => b.r(2.2, 3.0),
    };
    let wb = r * b.r(2.75, 3.15);
    let rear = [-wb / 2.0, r];
    let front = [wb / 2.0, r];
    let frame = Mat::Main;
    let fork_mat = if kind == Mountain {
        b.pick(&[Mat::Dark, Mat::Metal, Mat::Main])
    } else {
        b.pick(&[Mat::Main, Mat::Main, Mat::Metal])
    };

    // The frame's points.
    let bb = [rear[0] + wb * b.r(0.4, 0.45), r - b.r(1.0, 3.0)];
    let sdir = polar(180.0 - b.r(71.0, 75.0));
    let st = wb
        * if kind == Mountain {
            b.r(0.4, 0.46)
        } else {
            b.r(0.47, 0.55)
        };
    let s_top = along(bb, sdir, st);
    let ha = b.r(69.0, 73.0);
    let hdir = polar(180.0 - ha);
    let fl = (wb * b.r(0.36, 0.42)).max((r + 2.5) / ha.to_radians().sin());
    let h_lo = along(front, hdir, fl);
    let h_hi = along(h_lo, hdir, wb * b.r(0.11, 0.16));
    let xo = tw / 2.0 + 0.6 + 0.35 * t;

    // Wheels: tyre and rim rings, hub, spokes.
    let rim_mat = b.pick(&[Mat::Metal, Mat::Light, Mat::Metal, Mat::Dark]);
    let rim_w = b.r(0.8, 1.5);
    let spokes = b.chance(if kind == Mountain { 0.5 } else { 0.7 });
    let n_spokes = b.int(3, 5);
    let spoke_mat = b.pick(&[Mat::Light, Mat::Metal]);
    for (k, c) in [rear, front].into_iter().enumerate() {
        let at = [0.0, c[1], c[0]];
        b.tube(
            &format!("tyre_{k}"),
            Mat::Dark,
            Axis::X,
            at,
            r,
            r - tyre,
            tw,
        );
        b.tube(
            &format!("rim_{k}"),
            rim_mat,
            Axis::X,
            at,
            r - tyre,
            r - tyre - rim_w,
            0.8 * tw,
        );
        b.cylinder(&format!("hub_{k}"), Mat::Metal, Axis::X, at, 1.2, 2.0 * xo);
        if spokes {
            let off = 180.0 / n_spokes as f64 * if k == 0 { 0.25 } else { 0.75 };
            let rs = r - tyre - 0.5 * rim_w;
            for j in 0..n_spokes {
                let d = polar(off + 180.0 * j as f64 / n_spokes as f64);
                tube(
                    b,
                    &format!("spokes_{k}_{j}"),
                    spoke_mat,
                    along(c, d, -rs),
                    along(c, d, rs),
                    0.75,
                    -0.3,
                    0.3,
                );
            }
        }
    }

    // Frame tubes.
    tube(b, "seat_tube", frame, bb, s_top, t, -t / 2.0, t / 2.0);
    tube(b, "down_tube", frame, bb, h_lo, t * 1.1, -t / 2.0, t / 2.0);
    tube(
        b,
        "head_tube",
        frame,
        h_lo,
        h_hi,
        t * 1.3,
        -0.6 * t,
        0.6 * t,
    );
    let step_through = kind == City && b.chance(0.65);
    if step_through {
        let lo = along(bb, sdir, st * b.r(0.3, 0.42));
        let hi = along(h_lo, hdir, 0.3);
        tube(b, "low_tube", frame, lo, hi, t, -t / 2.0, t / 2.0);
    } else {
        let f = if kind == Mountain { 0.85 } else { 0.96 };
        let hi = along(h_hi, hdir, -1.0);
        tube(
            b,
            "top_tube",
            frame,
            along(bb, sdir, st * f),
            hi,
            t,
            -t / 2.0,
            t / 2.0,
        );
    }
    let stay = 0.75 * t;
    tube_pair(b, "chain_stay", frame, bb, rear, stay, xo, stay);
    let ss_top = along(bb, sdir, st * if kind == Mountain { 0.82 } else { 0.93 });
    tube_pair(b, "seat_stay", frame, ss_top, rear, stay, xo, stay);
    let blade = if kind == Mountain { 1.15 * t } else { 0.8 * t };
    tube_pair(b, "fork", fork_mat, h_lo, front, blade, xo, 0.8 * blade);

    // Saddle, stem and handlebar.
    let post = match kind {
        Road => b.r(5.0, 10.0),
        _ => b.r(3.0, 8.0),
    };
    let p = along(s_top, sdir, post);
    tube(
        b,
        "seat_post",
        Mat::Metal,
        s_top,
        p,
        0.8 * t,
        -0.4 * t,
        0.4 * t,
    );
    let sw = if kind == City {
        b.r(6.5, 8.5)
    } else {
        b.r(4.5, 6.0)
    };
    let sh = b.r(1.6, 2.6);
    let saddle_mat = b.pick(&[Mat::Dark, Mat::Dark, Mat::WoodDark, Mat::Second]);
    b.tapered(
        "saddle",
        saddle_mat,
        Axis::Z,
        [-sw / 2.0, p[1], sw / 2.0, p[1] + sh],
        p[0] - 3.5,
        p[0] + 5.5,
        0.35,
    );
    let stem_up = b.r(2.0, if kind == City { 7.0 } else { 4.0 });
    let reach = match kind {
        Road => b.r(3.0, 6.0),
        Mountain => b.r(2.0, 4.5),
        City => -b.r(1.0, 4.0),
    };
    let s0 = along(h_hi, hdir, stem_up);
    let stem_end = [s0[0] + reach, s0[1] + 0.3];
    tube(
        b,
        "stem",
        Mat::Metal,
        h_hi,
        s0,
        0.9 * t,
        -0.45 * t,
        0.45 * t,
    );
    tube(
        b,
        "stem_reach",
        Mat::Metal,
        s0,
        stem_end,
        0.9 * t,
        -0.45 * t,
        0.45 * t,
    );
    let grip = b.pick(&[Mat::Dark, Mat::Dark, Mat::Second, Mat::WoodDark]);
    if kind == Road {
        let hbw = b.r(15.0, 18.0);
        b.cylinder(
            "handlebar",
            Mat::Metal,
            Axis::X,
            [0.0, stem_end[1], stem_end[0]],
            0.8,
            hbw,
        );
        let rd = b.r(3.0, 4.5);
        let c = [stem_end[0] + 0.8, stem_end[1] - rd];
        let d = b.prism(
            "drop_r",
            Mat::Dark,
            Axis::X,
            arc_band(c, rd - 0.6, rd + 0.6, -100.0, 90.0, 10),
            hbw / 2.0 - 1.6,
            hbw / 2.0,
        );
        b.mirror_x(d, "drop_l");
    } else {
        let hbw = if kind == Mountain {
            b.r(21.0, 25.0)
        } else {
            b.r(19.0, 23.0)
        };
        handlebar(b, Mat::Metal, stem_end, hbw, grip);
    }

    // Drive: chainring, cranks, pedals, chain or guard.
    let cr = b.r(3.5, 5.0);
    let xc = xo + 0.9;
    b.tube(
        "chainring",
        Mat::Metal,
        Axis::X,
        [xc, bb[1], bb[0]],
        cr,
        cr - 0.9,
        0.5,
    );
    b.cylinder(
        "bottom_bracket",
        frame,
        Axis::X,
        [0.0, bb[1], bb[0]],
        0.75 * t,
        2.0 * xo,
    );
    let cl = wb * b.r(0.14, 0.17);
    let ca = b.r(0.0, 360.0);
    for (sx, side) in [(1.0, "r"), (-1.0, "l")] {
        let d = polar(if sx > 0.0 { ca } else { ca + 180.0 });
        let end = along(bb, d, cl);
        let (x0, x1) = (xc + 0.4, xc + 1.4);
        let (a0, a1) = if sx > 0.0 { (x0, x1) } else { (-x1, -x0) };
        tube(
            b,
            &format!("crank_{side}"),
            Mat::Metal,
            bb,
            end,
            1.2,
            a0,
            a1,
        );
        let (p0, p1) = if sx > 0.0 {
            (x1, x1 + 3.5)
        } else {
            (-x1 - 3.5, -x1)
        };
        b.cuboid(
            &format!("pedal_{side}"),
            Mat::Dark,
            [p0, end[1] - 0.7, end[0] - 2.0],
            [p1, end[1] + 0.7, end[0] + 2.0],
        );
    }
    if kind == City && b.chance(0.45) {
        let gm = b.pick(&[Mat::Main, Mat::Dark, Mat::Second]);
        b.prism(
            "chain_guard",
            gm,
            Axis::X,
            bar(
                [bb[0], bb[1] + 0.3 * cr],
                [rear[0] + 2.0, rear[1] + 1.0],
                1.4 * cr,
            ),
            xc + 0.3,
            xc + 0.9,
        );
    } else if b.chance(0.7) {
        let sr = b.r(1.8, 2.6);
        b.cylinder(
            "sprocket",
            Mat::Metal,
            Axis::X,
            [xc, rear[1], rear[0]],
            sr,
            0.5,
        );
        for (k, s) in [1.0, -1.0].into_iter().enumerate() {
            tube(
                b,
                &format!("chain_{k}"),
                Mat::Dark,
                [bb[0], bb[1] + s * (cr - 0.3)],
                [rear[0], rear[1] + s * (sr - 0.2)],
                0.7,
                xc - 0.1,
                xc + 0.1,
            );
        }
    }

    // Options.
    let fenders = b.chance(match kind {
        City => 0.85,
        _ => 0.1,
    });
    if fenders {
        let fm = b.pick(&[Mat::Main, Mat::Second, Mat::Metal, Mat::Dark]);
        let fw = tw + 1.4;
        fender(
            b,
            "fender_rear",
            fm,
            rear,
            r + 0.5,
            r + 1.4,
            [40.0, 200.0],
            fw,
        );
        fender(
            b,
            "fender_front",
            fm,
            front,
            r + 0.5,
            r + 1.4,
            [-20.0, 140.0],
            fw,
        );
    }
    if kind == City && b.chance(0.5) {
        let rm = b.pick(&[Mat::Metal, Mat::Dark]);
        let ry = 2.0 * r + 2.5;
        let rw = b.r(4.5, 6.0);
        b.cuboid(
            "rack",
            rm,
            [-rw, ry, rear[0] - 0.55 * r],
            [rw, ry + 0.9, rear[0] + 0.45 * r],
        );
        tube_pair(
            b,
            "rack_strut",
            rm,
            [rear[0] - 0.4 * r, ry],
            rear,
            0.8,
            xo + 0.3,
            0.6,
        );
        if b.chance(0.6) {
            b.cuboid(
                "rear_light",
                TAILLIGHT,
                [-1.2, ry - 1.8, rear[0] - 0.55 * r - 1.0],
                [1.2, ry, rear[0] - 0.55 * r],
            );
        }
    }
    if kind == City && b.chance(0.4) {
        let bm = b.pick(&[Mat::Wood, Mat::Dark, Mat::Metal, Mat::Main]);
        let bl = b.r(9.0, 12.0);
        let bw = b.r(6.0, 8.0);
        let z0 = h_hi[0] + 1.5;
        let y1 = stem_end[1] - 1.0;
        let y0 = (y1 - b.r(7.0, 10.0)).max(2.0 * r + 2.5);
        if y1 - y0 > 3.0 {
            b.cuboid("basket", bm, [-bw, y0, z0], [bw, y1, z0 + bl]);
        }
    } else if kind != Road && b.chance(0.5) {
        let lm = b.pick(&[Mat::Dark, Mat::Metal, Mat::Main]);
        let c = [0.0, h_hi[1] - 1.5, h_hi[0] + 2.2];
        let l = b.cylinder("lamp", lm, Axis::Z, c, 1.4, 2.4);
        b.knob(
            "lamp_lens",
            HEADLIGHT,
            l,
            Face::Front,
            [0.0, c[1]],
            1.0,
            0.3,
        );
    }
    if kind != Road && b.chance(0.35) {
        let km = b.pick(&[Mat::Dark, Mat::Metal]);
        tube(
            b,
            "kickstand",
            km,
            [bb[0] - 5.0, bb[1] + 0.5],
            [bb[0] - 9.0, 0.3],
            1.0,
            -xo - 1.6,
            -xo - 0.8,
        );
    }
    if kind != City && b.chance(0.3) {
        let dd = dir(bb, h_lo);
        let n = [-dd[1], dd[0]];
        let p0 = along(along(bb, dd, 5.0), n, 2.0);
        let p1 = along(along(bb, dd, 13.0), n, 2.0);
        let bm = b.pick(&[Mat::Accent, Mat::White, Mat::Second]);
        tube(b, "bottle", bm, p0, p1, 2.6, -1.3, 1.3);
    }
}

// ---------------------------------------------------------------------------------------
// Motorbikes.

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum MotoKind {
    Standard,
    Sport,
    Cruiser,
}

/// A motorbike: two wheels (tyres with rims and hubs on both faces, a front brake disc),
/// a fork in two legs, a tank, a seat over a tail, an engine with its cylinders and side
/// covers, an exhaust on the right, a swingarm, fenders, a headlight and a handlebar with
/// grips; shocks, mirrors, footpegs. Sport bikes have a fairing with a windscreen and a
/// high tail; cruisers a raked fork, a low seat, a V-twin, long fenders, twin pipes,
/// saddlebags and a backrest.
fn motorbike(b: &mut Builder) {
    distinct_colours(b);
    use MotoKind::*;
    let kind = b.pick(&[Standard, Standard, Sport, Cruiser]);
    let r = b.r(14.0, 16.0);
    let tyre = b.r(3.5, 5.0);
    let twf = b.r(4.5, 6.0);
    let twr = twf * b.r(1.1, 1.35);
    let wb = r * if kind == Cruiser {
        b.r(4.6, 5.2)
    } else {
        b.r(4.0, 4.5)
    };
    let rear = [-wb / 2.0, r];
    let front = [wb / 2.0, r];
    let rake = match kind {
        Standard => b.r(63.0, 67.0),
        Sport => b.r(65.0, 68.0),
        Cruiser => b.r(52.0, 58.0),
    };
    let fl = r * if kind == Cruiser {
        b.r(2.4, 2.8)
    } else {
        b.r(2.0, 2.3)
    };
    let hd = along(front, polar(180.0 - rake), fl);

    // The engine.
    let ez = rear[0] + wb * b.r(0.52, 0.58);
    let ey = r * b.r(1.05, 1.25);
    let el = b.r(17.0, 22.0);
    let eh = b.r(12.0, 15.0);
    let ew = b.r(9.0, 12.0);
    let engine = b.rounded(
        "engine",
        Mat::Metal,
        Axis::X,
        [-ew / 2.0, ey - eh / 2.0, ez - el / 2.0],
        [ew / 2.0, ey + eh / 2.0, ez + el / 2.0],
        2.0,
    );
    let cover = b.pick(&[Mat::Light, Mat::Dark, Mat::Metal]);
    for (face, side) in [(Face::Right, "r"), (Face::Left, "l")] {
        b.knob(
            &format!("engine_cover_{side}"),
            cover,
            engine,
            face,
            [ez - 0.15 * el, ey - 1.0],
            0.3 * eh,
            0.4,
        );
    }

    // The tank and the seat.
    let trz = b.r(9.0, 12.0) * if kind == Cruiser { 0.85 } else { 1.0 };
    let try_ = b.r(4.5, 6.5);
    let trx = b.r(5.5, 7.5);
    let tz = hd[0] - 1.0 - trz;
    let ty = hd[1] - 0.6 * try_ - if kind == Cruiser { 2.5 } else { 1.0 };
    let tank = b.ellipsoid("tank", Mat::Main, [0.0, ty, tz], [trx, try_, trz]);
    if b.chance(0.4) {
        let bm = b.pick(&[Mat::Accent, Mat::White, Mat::Second]);
        for (face, side) in [(Face::Right, "r"), (Face::Left, "l")] {
            b.knob(
                &format!("tank_badge_{side}"),
                bm,
                tank,
                face,
                [tz, ty],
                0.3 * try_.min(trz),
                0.3,
            );
        }
    }
    // The cylinders under the tank.
    let tank_bottom = ty - try_ + 0.5;
    match kind {
        Standard => {
            let top = tank_bottom.max(ey + eh / 2.0 + 2.0);
            let c = b.cuboid(
                "cylinder",
                Mat::Metal,
                [-0.35 * ew, ey + eh / 2.0 - 0.5, ez - 4.5],
                [0.35 * ew, top, ez + 3.5],
            );
            let fins = b.int(1, 3);
            for k in 0..fins {
                let y =
                    ey + eh / 2.0 + (top - ey - eh / 2.0) * (k as f64 + 1.0) / (fins as f64 + 1.0);
                for (face, side) in [(Face::Right, "r"), (Face::Left, "l")] {
                    b.panel(
                        &format!("fin_{k}{side}"),
                        Mat::Dark,
                        c,
                        face,
                        [ez - 4.5, y - 0.4, ez + 3.5, y + 0.4],
                        0.0,
                        0.3,
                    );
                }
            }
        }
        Cruiser => {
            for (k, s) in [-1.0, 1.0].into_iter().enumerate() {
                let base = [ez + s * 2.5, ey + eh / 2.0 - 1.0];
                let top = [ez + s * 7.0, ey + eh / 2.0 + 8.0];
                tube(
                    b,
                    &format!("cylinder_{k}"),
                    Mat::Metal,
                    base,
                    top,
                    6.0,
                    -0.38 * ew,
                    0.38 * ew,
                );
            }
        }
        Sport => {}
    }
    let seat_lo = if kind == Cruiser {
        ty - try_ + 0.5
    } else {
        ty - 0.3 * try_
    };
    let seat_t = b.r(3.0, 4.5);
    let rise = if kind == Sport { b.r(2.0, 4.0) } else { 0.0 };
    let seat_rear = rear[0] + r * b.r(0.2, 0.6);
    let seat_front = tz - 0.6 * trz;
    let sw = b.r(8.5, 11.5);
    b.prism(
        "seat",
        Mat::Dark,
        Axis::X,
        vec![
            [seat_front, seat_lo],
            [seat_front + 1.0, seat_lo + seat_t + 0.8],
            [seat_rear + 1.0, seat_lo + rise + seat_t],
            [seat_rear, seat_lo + rise],
        ],
        -sw / 2.0,
        sw / 2.0,
    );
    // The tail under the seat.
    let side_h = b.r(6.0, 9.0);
    let tail_back = seat_rear - if kind == Sport { 2.0 } else { 0.0 };
    let tail_w = b.r(7.5, 10.0);
    let tail = b.prism(
        "tail",
        Mat::Main,
        Axis::X,
        vec![
            [seat_front - 1.0, seat_lo + 0.2],
            [tail_back, seat_lo + rise + 0.2],
            [tail_back + 3.0, seat_lo + rise - 3.0],
            [seat_front + 1.0, seat_lo - side_h],
        ],
        -tail_w / 2.0,
        tail_w / 2.0,
    );
    b.knob(
        "taillight",
        TAILLIGHT,
        tail,
        Face::Back,
        [0.0, seat_lo + rise - 1.0],
        1.3,
        0.4,
    );

    // Wheels: tyres, rims and hubs on both faces, a front brake disc.
    let rim_mat = b.pick(&[Mat::Metal, Mat::Light, Mat::Accent, Mat::Main]);
    let hub_mat = b.pick(&[Mat::Metal, Mat::Light, Mat::Dark]);
    let rim_w = b.r(1.0, 2.0);
    for (k, (c, tw)) in [(rear, twr), (front, twf)].into_iter().enumerate() {
        let w = b.cylinder(
            &format!("tyre_{k}"),
            Mat::Dark,
            Axis::X,
            [0.0, c[1], c[0]],
            r,
            tw,
        );
        for (face, side) in [(Face::Right, "r"), (Face::Left, "l")] {
            let ring = Profile::holed(
                Profile::circle([c[0], c[1]], r - tyre),
                Profile::circle([c[0], c[1]], r - tyre - rim_w),
            );
            b.on_face(&format!("rim_{k}{side}"), rim_mat, w, face, ring, 0.3);
            b.knob(
                &format!("hub_{k}{side}"),
                hub_mat,
                w,
                face,
                [c[0], c[1]],
                0.22 * r,
                0.5,
            );
        }
        if k == 1 && b.chance(0.6) {
            b.tube(
                "brake_disc",
                Mat::Metal,
                Axis::X,
                [-tw / 2.0 - 0.2, c[1], c[0]],
                0.45 * r,
                0.25 * r,
                0.4,
            );
        }
    }

    // Fork, clamp, headlight, handlebar, mirrors.
    let fork_mat = b.pick(&[Mat::Metal, Mat::Metal, Mat::Dark]);
    let ft = if kind == Cruiser {
        b.r(2.2, 3.0)
    } else {
        b.r(2.0, 2.8)
    };
    let fx = twf / 2.0 + 1.0 + ft / 2.0;
    tube_pair(b, "fork", fork_mat, front, hd, ft, fx, ft);
    b.cuboid(
        "fork_clamp",
        Mat::Dark,
        [-fx - ft / 2.0, hd[1] - 1.2, hd[0] - 1.5],
        [fx + ft / 2.0, hd[1] + 0.8, hd[0] + 1.5],
    );
    let (back, up) = match kind {
        Standard => (b.r(2.0, 4.0), b.r(3.0, 5.0)),
        Sport => (b.r(0.5, 2.0), b.r(0.5, 1.5)),
        Cruiser => (b.r(4.0, 7.0), b.r(6.0, 11.0)),
    };
    let hb = [hd[0] - back, hd[1] + up];
    tube(b, "riser", Mat::Metal, hd, hb, 1.6, -0.8, 0.8);
    let hbw = match kind {
        Standard => b.r(22.0, 26.0),
        Sport => b.r(18.0, 21.0),
        Cruiser => b.r(24.0, 28.0),
    };
    let bar_mat = b.pick(&[Mat::Metal, Mat::Dark]);
    handlebar(b, bar_mat, hb, hbw, Mat::Dark);
    if kind != Sport && b.chance(0.6) {
        let mx = hbw / 2.0 - 3.0;
        let s = b.cuboid(
            "mirror_stalk_r",
            Mat::Dark,
            [mx - 0.4, hb[1], hb[0] - 0.4],
            [mx + 0.4, hb[1] + 6.0, hb[0] + 0.4],
        );
        b.mirror_x(s, "mirror_stalk_l");
        let m = b.elliptic_cylinder(
            "mirror_r",
            Mat::Dark,
            Axis::Z,
            [mx + 0.8, hb[1] + 6.5, hb[0]],
            [2.0, 1.4],
            1.0,
        );
        b.mirror_x(m, "mirror_l");
    }
    if kind == Sport {
        // The fairing round the front, the windscreen on it, the lamps on its nose.
        let fw = ew + b.r(2.0, 4.0);
        let n1 = [hd[0] + 5.0, hd[1] - 0.5];
        let n2 = [hd[0] + 7.5, hd[1] - 4.5];
        let fairing = vec![
            [hd[0] - 3.0, hd[1] + 0.5],
            n1,
            n2,
            [ez + el / 2.0 + 1.5, ey + 1.0],
            [ez + el / 2.0 - 2.0, ey - eh / 2.0 - 1.5],
            [ez - el / 2.0 + 3.0, ey - eh / 2.0 - 1.0],
            [ez - el / 2.0 + 1.0, ey + 1.0],
            [tz, ty - 0.8 * try_],
        ];
        b.prism("fairing", Mat::Main, Axis::X, fairing, -fw / 2.0, fw / 2.0);
        b.prism(
            "windscreen",
            Mat::Glass,
            Axis::X,
            bar([hd[0] + 5.5, hd[1] - 1.0], [hd[0] + 1.0, hd[1] + 5.5], 0.9),
            -0.35 * fw,
            0.35 * fw,
        );
        b.prism(
            "headlight",
            HEADLIGHT,
            Axis::X,
            plate(n1, n2, 0.5, 0.5, 1.0),
            -0.3 * fw,
            0.3 * fw,
        );
        if b.chance(0.5) {
            let sm = b.pick(&[Mat::Accent, Mat::White, Mat::Second]);
            b.prism(
                "fairing_stripe_r",
                sm,
                Axis::X,
                bar(
                    [ez + el / 2.0 - 1.0, ey + 1.5],
                    [hd[0] + 3.0, hd[1] - 3.5],
                    1.6,
                ),
                fw / 2.0,
                fw / 2.0 + 0.3,
            );
            b.prism(
                "fairing_stripe_l",
                sm,
                Axis::X,
                bar(
                    [ez + el / 2.0 - 1.0, ey + 1.5],
                    [hd[0] + 3.0, hd[1] - 3.5],
                    1.6,
                ),
                -fw / 2.0 - 0.3,
                -fw / 2.0,
            );
        }
    } else {
        let hl = b.r(2.8, 3.8);
        let hm = b.pick(&[Mat::Metal, Mat::Dark, Mat::Main]);
        let c = [0.0, hd[1] - 2.5, hd[0] + 3.5];
        let h = b.cylinder("headlight", hm, Axis::Z, c, hl, 3.5);
        b.knob(
            "headlight_lens",
            HEADLIGHT,
            h,
            Face::Front,
            [0.0, c[1]],
            0.78 * hl,
            0.4,
        );
        // The frame's down tube from the steering head to the engine.
        let fm = b.pick(&[Mat::Dark, Mat::Main]);
        tube(
            b,
            "down_tube",
            fm,
            [hd[0] - 1.0, hd[1] - 1.0],
            [ez + el / 2.0 - 1.0, ey + 2.0],
            2.4,
            -1.0,
            1.0,
        );
    }

    // Swingarm and shocks.
    let sm = b.pick(&[Mat::Dark, Mat::Metal]);
    let pivot = [ez - el / 2.0 + 1.0, ey - 1.0];
    let sx = twr / 2.0 + 1.2;
    let st = b.r(2.2, 3.0);
    tube_pair(b, "swingarm", sm, pivot, rear, st, sx, 1.4);
    if kind == Standard || (kind == Cruiser && b.chance(0.5)) {
        let shock = b.pick(&[Mat::Accent, Mat::Metal, Mat::Dark]);
        tube_pair(
            b,
            "shock",
            shock,
            [rear[0] + 3.0, rear[1] + 1.5],
            [rear[0] + 8.0, seat_lo - 0.5],
            1.6,
            sx + 1.4,
            1.2,
        );
    }

    // Fenders.
    let fm = b.pick(&[Mat::Main, Mat::Main, Mat::Dark, Mat::Metal]);
    let fa = match kind {
        Standard => [20.0, 150.0],
        Sport => [45.0, 135.0],
        Cruiser => [10.0, 175.0],
    };
    fender(
        b,
        "fender_front",
        fm,
        front,
        r + 0.6,
        r + 1.6,
        fa,
        twf + 1.6,
    );
    match kind {
        Cruiser => fender(
            b,
            "fender_rear",
            Mat::Main,
            rear,
            r + 0.8,
            r + 2.2,
            [15.0, 195.0],
            twr + 2.0,
        ),
        Standard => fender(
            b,
            "fender_rear",
            fm,
            rear,
            r + 0.6,
            r + 1.6,
            [95.0, 190.0],
            twr + 1.4,
        ),
        Sport => {
            if b.chance(0.5) {
                fender(
                    b,
                    "hugger",
                    Mat::Dark,
                    rear,
                    r + 0.5,
                    r + 1.4,
                    [60.0, 130.0],
                    twr + 1.0,
                )
            }
        }
    }

    // The exhaust on the right.
    let em = b.pick(&[Mat::Metal, Mat::Metal, Mat::Dark]);
    let mx = ew / 2.0 + 2.5;
    let pipes: Vec<(f64, f64, f64, f64)> = match kind {
        // (y, z rear end, length, radius)
        Standard => vec![(
            r * b.r(0.85, 1.1),
            rear[0] - 3.0,
            b.r(16.0, 22.0),
            b.r(2.0, 2.8),
        )],
        Sport => vec![(seat_lo - 4.0, rear[0] + 1.0, b.r(12.0, 16.0), b.r(2.2, 3.0))],
        Cruiser => vec![
            (r * 0.7, rear[0] - 4.0, b.r(26.0, 32.0), b.r(1.5, 1.9)),
            (r * 1.15, rear[0] - 2.0, b.r(24.0, 30.0), b.r(1.5, 1.9)),
        ],
    };
    let header_end = [ez + el / 2.0 - 3.0, r * 0.55];
    tube(
        b,
        "exhaust_header",
        em,
        [ez + el / 2.0, ey],
        header_end,
        1.7,
        mx - 0.9,
        mx + 0.9,
    );
    for (k, (y, z0, l, mr)) in pipes.into_iter().enumerate() {
        let m = b.cylinder(
            &format!("muffler_{k}"),
            em,
            Axis::Z,
            [mx + mr - 1.0, y, z0 + l / 2.0],
            mr,
            l,
        );
        b.knob(
            &format!("muffler_tip_{k}"),
            Mat::Dark,
            m,
            Face::Back,
            [mx + mr - 1.0, y],
            0.6 * mr,
            0.3,
        );
        if kind != Sport {
            tube(
                b,
                &format!("exhaust_pipe_{k}"),
                em,
                header_end,
                [z0 + l, y],
                1.7,
                mx - 0.9,
                mx + 0.9,
            );
        }
    }

    // Footpegs, saddlebags, a backrest.
    let (pz, py, pl) = if kind == Cruiser {
        (ez + el / 2.0 + 3.0, ey - 3.0, 5.0)
    } else {
        (ez - el / 2.0 - 1.5, ey - 1.5, 2.0)
    };
    let peg = b.cuboid(
        "footpeg_r",
        Mat::Dark,
        [ew / 2.0, py - 0.6, pz - pl / 2.0],
        [ew / 2.0 + 4.0, py + 0.6, pz + pl / 2.0],
    );
    b.mirror_x(peg, "footpeg_l");
    if kind == Cruiser && b.chance(0.35) {
        let bm = b.pick(&[Mat::Dark, Mat::WoodDark, Mat::Second]);
        let bag = b.rounded(
            "saddlebag_r",
            bm,
            Axis::X,
            [twr / 2.0 + 2.5, r * 1.15, rear[0] - 5.0],
            [twr / 2.0 + 7.0, seat_lo - 0.5, rear[0] + 8.0],
            2.0,
        );
        b.mirror_x(bag, "saddlebag_l");
    }
    if kind == Cruiser && b.chance(0.4) {
        tube(
            b,
            "backrest_bar",
            Mat::Metal,
            [seat_rear + 1.0, seat_lo + seat_t],
            [seat_rear - 1.5, seat_lo + seat_t + 12.0],
            1.4,
            -0.7,
            0.7,
        );
        b.rounded(
            "backrest",
            Mat::Dark,
            Axis::Z,
            [-4.0, seat_lo + seat_t + 7.0, seat_rear - 2.5],
            [4.0, seat_lo + seat_t + 12.0, seat_rear - 0.5],
            1.5,
        );
    }
}

// ---------------------------------------------------------------------------------------
// Scooters.

/// A scooter: a motor scooter (small wheels, a floorboard, a leg shield in front of the
/// rider, a rounded rear body over the engine — a classic bulbous one or a modern wedge —
/// a seat, a headset with a lamp, a front fender; a top box, mirrors, an exhaust, a
/// windscreen) or a kick scooter (a deck on two small wheels, a tall stem with a T bar,
/// a rear brake fender, a kickstand).
fn scooter(b: &mut Builder) {
    distinct_colours(b);
    if b.chance(0.65) {
        motor_scooter(b);
    } else {
        kick_scooter(b);
    }
}

fn motor_scooter(b: &mut Builder) {
    let r = b.r(9.5, 12.0);
    let tw = b.r(5.0, 7.0);
    let wb = r * b.r(4.6, 5.4);
    let rear = [-wb / 2.0, r];
    let front = [wb / 2.0, r];
    let classic = b.chance(0.55);
    let body_w = b.r(20.0, 25.0);

    // The floorboard and the leg shield.
    let fy = r * b.r(0.75, 0.95);
    let zs = front[0] - r - b.r(1.5, 3.0);
    let floor_mat = b.pick(&[Mat::Main, Mat::Main, Mat::Second]);
    let floor_w = body_w * b.r(0.7, 0.85);
    let floor = b.cuboid(
        "floorboard",
        floor_mat,
        [-floor_w / 2.0, fy - 1.0, rear[0] + 0.7 * r],
        [floor_w / 2.0, fy + 2.5, zs - 2.0],
    );
    if b.chance(0.6) {
        b.panel(
            "floor_mat",
            Mat::Dark,
            floor,
            Face::Top,
            [
                -floor_w / 2.0 + 1.5,
                rear[0] + 0.7 * r + 6.0,
                floor_w / 2.0 - 1.5,
                zs - 4.0,
            ],
            0.5,
            0.2,
        );
    }
    let y_top = r * b.r(3.9, 4.5);
    let lean = b.r(3.0, 6.0);
    let sd = b.r(3.0, 4.5);
    let sd_b = b.r(8.0, 12.0);
    let mid_y = fy + 0.45 * (y_top - fy);
    let shield = b.prism(
        "leg_shield",
        Mat::Main,
        Axis::X,
        vec![
            [zs - sd_b, fy],
            [zs, fy],
            [zs - 0.35 * lean + 1.0, mid_y],
            [zs - lean, y_top],
            [zs - lean - sd, y_top],
            [zs - 0.5 * lean - 0.6 * sd_b, mid_y],
        ],
        -body_w / 2.0,
        body_w / 2.0,
    );
    if b.chance(0.4) {
        // The horn cover: a badge on the shield's front.
        let hm = b.pick(&[Mat::Metal, Mat::Accent, Mat::Second]);
        b.prism(
            "horn_cover",
            hm,
            Axis::X,
            plate(
                [zs - 0.4 * lean, fy + 0.4 * (y_top - fy)],
                [zs - 0.7 * lean, fy + 0.7 * (y_top - fy)],
                0.0,
                0.5,
                -1.0,
            ),
            -2.0,
            2.0,
        );
    }

    // The steering column, the headset, the handlebar, the lamp.
    let head = [zs - lean - 1.0, y_top + b.r(2.0, 4.0)];
    // The fork runs from the front axle into the shield; the headset sits on its top.
    let fork_top = [zs - 0.2 * lean, fy + 0.3 * (y_top - fy)];
    tube(b, "fork", Mat::Dark, front, fork_top, 2.6, -1.3, 1.3);
    let hs = b.rounded(
        "headset",
        Mat::Main,
        Axis::X,
        [-5.5, head[1] - 2.0, head[0] - 4.5],
        [5.5, head[1] + 2.5, head[0] + 3.5],
        1.8,
    );
    let hbw = b.r(21.0, 25.0);
    handlebar(b, Mat::Metal, [head[0] - 1.0, head[1]], hbw, Mat::Dark);
    let lamp_r = b.r(2.0, 2.8);
    if classic {
        b.knob(
            "headlight",
            HEADLIGHT,
            hs,
            Face::Front,
            [0.0, head[1] + 0.2],
            lamp_r,
            0.5,
        );
    } else {
        light_pair(
            b,
            "headlight",
            HEADLIGHT,
            shield,
            Face::Front,
            [1.0, 0.3 * body_w],
            [y_top - 6.0, y_top - 3.5],
            false,
        );
    }
    if b.chance(0.5) {
        let mx = hbw / 2.0 - 3.0;
        let s = b.cuboid(
            "mirror_stalk_r",
            Mat::Dark,
            [mx - 0.4, head[1], head[0] - 1.4],
            [mx + 0.4, head[1] + 5.0, head[0] - 0.6],
        );
        b.mirror_x(s, "mirror_stalk_l");
        let m = b.elliptic_cylinder(
            "mirror_r",
            Mat::Metal,
            Axis::Z,
            [mx + 0.6, head[1] + 5.5, head[0] - 1.0],
            [1.8, 1.3],
            0.8,
        );
        b.mirror_x(m, "mirror_l");
    }
    if b.chance(0.3) {
        b.prism(
            "windscreen",
            Mat::Glass,
            Axis::X,
            bar(
                [head[0] + 3.0, head[1] + 2.0],
                [head[0] + 1.0, head[1] + 11.0],
                0.8,
            ),
            -7.0,
            7.0,
        );
    }

    // The front fender over the front wheel.
    let fm = b.pick(&[Mat::Main, Mat::Main, Mat::Second]);
    fender(
        b,
        "fender_front",
        fm,
        front,
        r + 0.7,
        r + 2.6,
        [15.0, 165.0],
        tw + 3.0,
    );

    // The rear body and the seat.
    let seat_y = r * b.r(2.6, 3.0);
    let rz0 = rear[0] - r * b.r(0.6, 0.9);
    let rz1 = rear[0] + r * b.r(1.5, 2.0);
    if classic {
        let c = [0.0, 0.5 * (seat_y + r * 0.9), 0.5 * (rz0 + rz1)];
        b.ellipsoid(
            "rear_body",
            Mat::Main,
            c,
            [body_w / 2.0, 0.5 * (seat_y - r * 0.9), 0.5 * (rz1 - rz0)],
        );
    } else {
        b.prism(
            "rear_body",
            Mat::Main,
            Axis::X,
            vec![
                [rz1, fy],
                [rz1 + 2.0, seat_y - 1.0],
                [rz0, seat_y + 1.5],
                [rz0 - 1.0, seat_y - 3.0],
                [rear[0] + 0.3 * r, r * 1.2],
            ],
            -0.4 * body_w,
            0.4 * body_w,
        );
    }
    let seat_l0 = rz0 + r * 0.3;
    let seat_l1 = rz1 - r * 0.1;
    let sw = b.r(9.0, 11.0);
    let seat_mat = b.pick(&[Mat::Dark, Mat::Dark, Mat::WoodDark, Mat::Second]);
    b.rounded(
        "seat",
        seat_mat,
        Axis::X,
        [-sw / 2.0, seat_y - 0.5, seat_l0],
        [sw / 2.0, seat_y + 3.0, seat_l1],
        1.5,
    );
    b.cuboid(
        "taillight",
        TAILLIGHT,
        [-2.0, seat_y - 3.0, rz0 - 1.2],
        [2.0, seat_y - 1.2, rz0 + 0.5],
    );
    if b.chance(0.3) {
        let tm = b.pick(&[Mat::Main, Mat::Dark, Mat::Light]);
        b.rounded(
            "top_box",
            tm,
            Axis::X,
            [-6.0, seat_y + 1.0, rz0 - 1.0],
            [6.0, seat_y + 9.0, rz0 + 8.0],
            2.0,
        );
    }
    if b.chance(0.5) {
        let em = b.pick(&[Mat::Metal, Mat::Dark]);
        b.cylinder(
            "exhaust",
            em,
            Axis::Z,
            [tw / 2.0 + 2.5, r * 0.8, rear[0] + 1.0],
            1.8,
            12.0,
        );
    }

    // Wheels.
    let rims = Rims {
        hub: b.r(0.45, 0.7),
        mat: b.pick(&[Mat::Light, Mat::Metal, Mat::White, Mat::Main]),
        cap: None,
    };
    wheel(b, 0, rear, r, tw, rims);
    wheel(b, 1, front, r, tw, rims);
}

fn kick_scooter(b: &mut Builder) {
    let r = b.r(5.0, 8.0);
    let tw = b.r(2.5, 3.5);
    let len = b.r(62.0, 80.0);
    let rear = [-len / 2.0 + r, r];
    let front = [len / 2.0 - r, r];
    let frame = b.pick(&[Mat::Main, Mat::Metal, Mat::Main]);
    let deck_mat = b.pick(&[Mat::Main, Mat::Dark, Mat::Second]);

    // The deck between the wheels.
    let dy = r * b.r(0.6, 0.9);
    let dt = b.r(2.0, 3.0);
    let dw = b.r(10.0, 13.0);
    let d0 = rear[0] + r * 0.4;
    let d1 = front[0] - r - b.r(3.0, 8.0);
    let deck = b.rounded(
        "deck",
        deck_mat,
        Axis::X,
        [-dw / 2.0, dy, d0],
        [dw / 2.0, dy + dt, d1],
        1.0,
    );
    b.panel(
        "grip_tape",
        Mat::Dark,
        deck,
        Face::Top,
        [-dw / 2.0 + 1.0, d0 + 2.0, dw / 2.0 - 1.0, d1 - 2.0],
        0.8,
        0.2,
    );
    // The neck, the fork, the stem and the T bar.
    let h = b.r(78.0, 92.0);
    let tilt = b.r(6.0, 14.0);
    let h_lo = [front[0] - 2.0, 2.0 * r + 3.0];
    let top = [h_lo[0] - tilt, h];
    tube(
        b,
        "neck",
        frame,
        [d1 - 1.0, dy + 0.5 * dt],
        along(h_lo, dir(h_lo, top), 3.0),
        3.0,
        -1.5,
        1.5,
    );
    tube_pair(b, "fork", frame, h_lo, front, 1.6, tw / 2.0 + 0.9, 1.0);
    tube(b, "stem", frame, h_lo, top, 2.6, -1.3, 1.3);
    if b.chance(0.5) {
        let cm = b.pick(&[Mat::Dark, Mat::Accent]);
        let c = along(h_lo, dir(h_lo, top), 6.0);
        b.cylinder("clamp", cm, Axis::Y, [0.0, c[1], c[0]], 2.0, 3.0);
    }
    let hbw = b.r(22.0, 30.0);
    handlebar(b, frame, top, hbw, Mat::Dark);
    // The rear brake fender, the kickstand.
    let fm = b.pick(&[Mat::Dark, Mat::Metal, Mat::Main]);
    fender(
        b,
        "brake_fender",
        fm,
        rear,
        r + 0.4,
        r + 1.2,
        [40.0, 180.0],
        tw + 1.4,
    );
    tube_pair(
        b,
        "rear_fork",
        frame,
        [d0 + 1.0, dy + 0.5 * dt],
        rear,
        1.6,
        tw / 2.0 + 0.9,
        1.0,
    );
    if b.chance(0.5) {
        tube(
            b,
            "kickstand",
            Mat::Dark,
            [d0 + 0.4 * (d1 - d0), dy],
            [d0 + 0.25 * (d1 - d0), 0.2],
            1.0,
            -dw / 2.0 - 0.6,
            -dw / 2.0 + 0.2,
        );
    }
    let rims = Rims {
        hub: b.r(0.4, 0.7),
        mat: b.pick(&[Mat::Accent, Mat::Light, Mat::Main, Mat::White]),
        cap: None,
    };
    wheel(b, 0, rear, r, tw, rims);
    wheel(b, 1, front, r, tw, rims);
}
