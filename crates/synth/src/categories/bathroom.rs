//! Bathroom fixtures: toilets, bathtubs and sinks.

use clipflip_geom::Rgba;

use crate::object::{Builder, Face};
use crate::palette::{Mat, Theme};
use crate::solid::{Axis, Profile, Solid};

use super::furniture::{door, drawer, front_mat, handle_kind};
use super::seats::{leg, Leg};
use super::Category;

pub(super) const CATEGORIES: &[Category] = &[
    Category::new("toilet", "bathroom", Theme::Appliance, toilet),
    Category::new("bathtub", "bathroom", Theme::Appliance, bathtub),
    Category::new("sink", "bathroom", Theme::Appliance, sink),
];

const WATER: [u32; 4] = [0xBBDDF5, 0x92D3F5, 0x88C9F9, 0xB3E5FC];

fn fixed(c: u32) -> Mat {
    Mat::Fixed(Rgba::rgb((c >> 16) as u8, (c >> 8) as u8, c as u8))
}

/// Porcelain: the main colour, toned down from pure white so it reads on a white page
/// (clipart draws white porcelain in pale greys).
fn porcelain(b: &mut Builder) -> Mat {
    let m = b.palette_mut().main;
    if m.r > 215 && m.g > 215 && m.b > 215 {
        let f = b.r(0.86, 0.94);
        b.palette_mut().main = m.scaled(f);
    }
    Mat::Main
}

/// The shade inside a basin or a bowl: a darker tone of porcelain.
fn inside(b: &mut Builder) -> Mat {
    let m = b.palette_mut().main;
    let f = b.r(0.78, 0.88);
    Mat::Fixed(m.scaled(f))
}

/// An elliptic frustum along Y: the ellipse of semi-axes `r = [rx, rz]` centred at
/// `c = [x, z]` at `y0`, scaled by `taper` at `y1`.
#[allow(clippy::too_many_arguments)]
fn oval(
    b: &mut Builder,
    name: &str,
    mat: Mat,
    c: [f64; 2],
    r: [f64; 2],
    y0: f64,
    y1: f64,
    taper: f64,
) -> usize {
    b.solid(
        name,
        mat,
        Solid::Prism {
            axis: Axis::Y,
            profile: Profile::Ellipse {
                c,
                rx: r[0],
                ry: r[1],
            },
            lo: y0,
            hi: y1,
            taper,
        },
    )
}

/// A flat ring along Y between two ellipses (a toilet seat, a tub's rim).
#[allow(clippy::too_many_arguments)]
fn ring(
    b: &mut Builder,
    name: &str,
    mat: Mat,
    c: [f64; 2],
    outer: [f64; 2],
    hole_c: [f64; 2],
    hole: [f64; 2],
    y0: f64,
    y1: f64,
) -> usize {
    b.sweep(
        name,
        mat,
        Axis::Y,
        Profile::holed(
            Profile::Ellipse {
                c,
                rx: outer[0],
                ry: outer[1],
            },
            Profile::Ellipse {
                c: hole_c,
                rx: hole[0],
                ry: hole[1],
            },
        ),
        y0,
        y1,
    )
}

// ---------------------------------------------------------------------------------------
// Toilets.

/// A toilet: a round bowl on a foot, a seat ring and a lid (closed, or raised against
/// the tank with the water showing), a tank with its lid and a button or lever; or a
/// one-piece toilet with a low tank; or a wall-hung bowl on a concealed cistern with a
/// flush plate.
fn toilet(b: &mut Builder) {
    let pm = porcelain(b);
    let style = b.int(0, 3);
    let d = b.r(72.0, 88.0);
    let rim = b.r(44.0, 52.0);
    let rx = b.r(17.0, 21.0);
    let rz = b.r(23.0, 28.0);
    let bowl_h = b.r(14.0, 20.0);
    let seat_t = b.r(1.5, 2.8);
    let z0 = -d / 2.0;
    let zb = d / 2.0 - rz;
    let seat_m = b.pick(&[
        Mat::White,
        pm,
        pm,
        Mat::WoodDark,
        Mat::Accent,
        Mat::Dark,
        Mat::Wood,
    ]);
    let seat_m = if seat_m == Mat::White {
        Mat::Light
    } else {
        seat_m
    };
    // The cistern: a tank on the bowl, a low one-piece tank, or a box behind.
    let tank_front = match style {
        0 | 1 => {
            let td = b.r(16.0, 22.0);
            let tw = b.r(34.0, 46.0);
            let top = b.r(86.0, 100.0);
            let lid_t = b.r(2.0, 3.5);
            let r = b.r(1.0, 4.0);
            let tank = b.rounded(
                "tank",
                pm,
                Axis::Z,
                [-tw / 2.0, rim - 4.0, z0],
                [tw / 2.0, top - lid_t, z0 + td],
                r,
            );
            let tl = b.rounded(
                "tank_lid",
                pm,
                Axis::Z,
                [-tw / 2.0 - 0.8, top - lid_t, z0 - 0.5],
                [tw / 2.0 + 0.8, top, z0 + td + 0.8],
                r.min(lid_t / 2.0),
            );
            match b.int(0, 2) {
                0 => {
                    b.knob(
                        "flush_button",
                        Mat::Metal,
                        tl,
                        Face::Top,
                        [0.0, z0 + td / 2.0],
                        2.2,
                        0.6,
                    );
                }
                1 => {
                    let c = z0 + td / 2.0;
                    b.panel(
                        "flush_plate",
                        Mat::Metal,
                        tl,
                        Face::Top,
                        [-4.0, c - 2.2, 4.0, c + 2.2],
                        1.5,
                        0.4,
                    );
                }
                _ => {
                    let x = -tw / 2.0 + 4.5;
                    let y = top - lid_t - 5.0;
                    let k = b.knob(
                        "flush_lever_base",
                        Mat::Metal,
                        tank,
                        Face::Front,
                        [x, y],
                        1.6,
                        0.8,
                    );
                    b.panel(
                        "flush_lever",
                        Mat::Metal,
                        k,
                        Face::Front,
                        [x, y - 0.6, x + 6.0, y + 0.6],
                        0.5,
                        0.6,
                    );
                }
            }
            z0 + td
        }
        2 => {
            // A one-piece toilet: a low tank rounded at the back.
            let td = b.r(20.0, 26.0);
            let tw = b.r(32.0, 40.0);
            let top = rim + b.r(18.0, 26.0);
            let t = b.rounded(
                "tank",
                pm,
                Axis::X,
                [-tw / 2.0, rim - 8.0, z0],
                [tw / 2.0, top, z0 + td],
                (0.4 * td).min(8.0),
            );
            b.knob(
                "flush_button",
                Mat::Metal,
                t,
                Face::Top,
                [0.0, z0 + 0.45 * td],
                2.0,
                0.6,
            );
            z0 + td
        }
        _ => {
            // A wall-hung bowl on a concealed cistern: a box with a flush plate.
            let bw = b.r(22.0, 32.0);
            let bd = b.r(10.0, 16.0);
            let top = b.r(90.0, 104.0);
            let bm = b.pick(&[Mat::Second, Mat::Metal, Mat::Dark, fixed(0xCCD6DD)]);
            let bx = b.cuboid("cistern_box", bm, [-bw, 0.0, z0], [bw, top, z0 + bd]);
            let py = rim + b.r(18.0, 28.0);
            let plate = b.panel(
                "flush_plate",
                Mat::Metal,
                bx,
                Face::Front,
                [-8.0, py - 6.0, 8.0, py + 6.0],
                1.0,
                0.5,
            );
            b.panel(
                "flush_button_l",
                Mat::Light,
                plate,
                Face::Front,
                [-7.0, py - 5.0, -0.5, py + 5.0],
                0.8,
                0.4,
            );
            b.panel(
                "flush_button_r",
                Mat::Light,
                plate,
                Face::Front,
                [0.5, py - 5.0, 7.0, py + 5.0],
                0.8,
                0.4,
            );
            z0 + bd
        }
    };
    // The bowl: a foot to the floor (not when wall-hung), the bowl flaring to the rim and
    // a deck between the bowl and the cistern.
    let y_bowl = rim - bowl_h;
    if style != 3 {
        let fz = zb - b.r(0.1, 0.25) * rz;
        let fr = [b.r(0.5, 0.65) * rx, b.r(0.55, 0.75) * rz];
        let ft = b.r(0.72, 0.9);
        oval(b, "foot", pm, [0.0, fz], fr, 0.0, y_bowl + 2.0, ft);
    } else {
        let hh = b.r(8.0, 12.0);
        oval(
            b,
            "bowl_base",
            pm,
            [0.0, zb - 0.15 * rz],
            [0.6 * rx, 0.65 * rz],
            y_bowl - hh,
            y_bowl + 1.0,
            1.25,
        );
    }
    let taper = b.r(1.2, 1.45);
    oval(
        b,
        "bowl",
        pm,
        [0.0, zb],
        [rx / taper, rz / taper],
        y_bowl,
        rim - seat_t,
        taper,
    );
    b.rounded(
        "bowl_deck",
        pm,
        Axis::Y,
        [-0.72 * rx, y_bowl + 2.0, tank_front - 2.0],
        [0.72 * rx, rim - seat_t, zb],
        4.0,
    );
    // The seat, the lid and what shows inside.
    let lid_up = b.chance(0.4);
    let seat_up = lid_up && b.chance(0.25);
    let hole_c = [0.0, zb + 0.06 * rz];
    let hole = [0.62 * rx, 0.62 * rz];
    let lid_t = b.r(1.5, 2.5);
    let yt = rim - seat_t;
    if lid_up {
        // Porcelain inside the bowl, and the water in it, on the bowl's top.
        let im = inside(b);
        oval(
            b,
            "bowl_inside",
            im,
            hole_c,
            [0.9 * hole[0], 0.9 * hole[1]],
            yt,
            yt + 0.3,
            1.0,
        );
        let wm = b.pick(&WATER);
        oval(
            b,
            "water",
            fixed(wm),
            [0.0, hole_c[1] - 0.1 * rz],
            [0.5 * hole[0], 0.55 * hole[1]],
            yt + 0.3,
            yt + 0.5,
            1.0,
        );
    }
    if seat_up {
        b.sweep(
            "seat",
            seat_m,
            Axis::Z,
            Profile::holed(
                Profile::Ellipse {
                    c: [0.0, rim + rz],
                    rx: rx + 0.5,
                    ry: rz + 0.5,
                },
                Profile::Ellipse {
                    c: [0.0, rim + rz + 0.06 * rz],
                    rx: hole[0],
                    ry: hole[1],
                },
            ),
            tank_front + lid_t + 0.4,
            tank_front + lid_t + 0.4 + seat_t,
        );
    } else {
        ring(
            b,
            "seat",
            seat_m,
            [0.0, zb],
            [rx + 0.5, rz + 0.5],
            hole_c,
            hole,
            yt,
            rim,
        );
    }
    if lid_up {
        b.elliptic_cylinder(
            "lid",
            seat_m,
            Axis::Z,
            [0.0, rim + rz, tank_front + 0.2 + lid_t / 2.0],
            [rx + 0.6, rz + 0.6],
            lid_t,
        );
    } else {
        b.elliptic_cylinder(
            "lid",
            seat_m,
            Axis::Y,
            [0.0, rim + lid_t / 2.0, zb],
            [rx + 0.6, rz + 0.6],
            lid_t,
        );
    }
    // The hinge at the back of the seat.
    b.cuboid(
        "hinge",
        Mat::Metal,
        [-0.35 * rx, yt, tank_front - 0.5],
        [0.35 * rx, rim + 0.8, tank_front + 3.0],
    );
    if style != 3 && b.chance(0.4) {
        // The water inlet pipe and valve under the tank.
        let x = -0.5 * rx;
        b.cylinder(
            "inlet_pipe",
            Mat::Metal,
            Axis::Y,
            [x, 0.5 * (rim - 4.0) + 3.0, z0 + 2.0],
            0.7,
            rim - 10.0,
        );
        b.cylinder("valve", Mat::Metal, Axis::Z, [x, 8.0, z0 + 1.5], 1.5, 3.0);
    }
}

// ---------------------------------------------------------------------------------------
// Bathtubs.

/// A deck tap on the rim at `x`: two pillars with handles and a spout pointing along −X
/// (`dir` = −1) or +X.
fn rim_tap(b: &mut Builder, x: f64, y: f64, z: f64, dir: f64, tm: Mat) {
    let h = b.r(5.0, 9.0);
    let sep = b.r(3.5, 5.5);
    let hm = b.pick(&[tm, Mat::White, Mat::Accent]);
    for (sz, s) in [(1.0, "r"), (-1.0, "l")] {
        let zz = z + sz * sep;
        b.cylinder(
            &format!("tap_pillar_{s}"),
            tm,
            Axis::Y,
            [x, y + h / 2.0, zz],
            0.9,
            h,
        );
        b.cylinder(
            &format!("tap_handle_{s}"),
            hm,
            Axis::Y,
            [x, y + h + 0.8, zz],
            1.8,
            1.6,
        );
    }
    b.cylinder(
        "tap_bridge",
        tm,
        Axis::Z,
        [x, y + h - 1.0, z],
        0.9,
        2.0 * sep,
    );
    let len = b.r(5.0, 9.0);
    b.cylinder(
        "spout",
        tm,
        Axis::X,
        [x + dir * len / 2.0, y + h - 1.0, z],
        1.0,
        len,
    );
    b.cylinder(
        "spout_tip",
        tm,
        Axis::Y,
        [x + dir * len, y + h - 2.5, z],
        1.0,
        3.0,
    );
}

/// A shower riser from `(x, y, z)` up to `top`, with an arm towards `dir` and a head.
fn shower(b: &mut Builder, x: f64, y: f64, z: f64, top: f64, dir: f64, tm: Mat) {
    b.cylinder(
        "shower_riser",
        tm,
        Axis::Y,
        [x, 0.5 * (y + top), z],
        0.8,
        top - y,
    );
    let arm = b.r(8.0, 14.0);
    b.cylinder(
        "shower_arm",
        tm,
        Axis::X,
        [x + dir * arm / 2.0, top, z],
        0.8,
        arm,
    );
    let hr = b.r(3.5, 6.0);
    b.cone(
        "shower_head",
        tm,
        Axis::Y,
        [x + dir * arm, z],
        hr,
        1.2,
        top - 4.0,
        top + 0.8,
    );
}

/// Foam: white-ish bubbles heaped above the water, as the emoji draws a bath.
fn bubbles(b: &mut Builder, cx: f64, y: f64, l: f64, w: f64) {
    let n = b.int(4, 8);
    let m = b.pick(&[
        fixed(0xE1E8ED),
        fixed(0xCCD6DD),
        fixed(0xBBDDF5),
        fixed(0xF4ABBA),
    ]);
    for k in 0..n {
        let x = cx + (k as f64 / (n as f64 - 1.0) - 0.5) * l + b.r(-2.0, 2.0);
        let z = b.r(-0.25, 0.25) * w;
        let r = b.r(3.0, 6.5);
        let yy = y + b.r(-0.5, 0.4) * r;
        b.ellipsoid("bubble", m, [x, yy, z], [r, 0.85 * r, r]);
    }
}

/// A bathtub: a clawfoot tub on four feet with a roll rim, a built-in tub with an apron,
/// or a freestanding oval tub with a floor tap; water, foam, taps and a shower riser.
fn bathtub(b: &mut Builder) {
    let pm = porcelain(b);
    let l = b.r(88.0, 100.0);
    let w = l * b.r(0.42, 0.52);
    let tm = b.pick(&[Mat::Metal, Mat::Metal, fixed(0xFFCC4D), Mat::Dark]);
    let wm = fixed(b.pick(&WATER));
    let foam = b.chance(0.4);
    let water = foam || b.chance(0.5);
    let end = if b.chance(0.5) { 1.0 } else { -1.0 };
    match b.int(0, 2) {
        0 => {
            // Clawfoot.
            let fh = b.r(5.0, 9.0);
            let rim_y = fh + b.r(28.0, 36.0);
            let rim_t = b.r(1.5, 2.5);
            let k = b.r(1.06, 1.16);
            let body_m = b.pick(&[pm, pm, Mat::Accent, Mat::Second, Mat::Dark]);
            let (hl, hw) = (l / 2.0 - 1.0, w / 2.0 - 1.0);
            let r = b.r(0.35, 0.5) * w;
            b.solid(
                "tub",
                body_m,
                Solid::Prism {
                    axis: Axis::Y,
                    profile: Profile::round_rect(-hl / k, -hw / k, hl / k, hw / k, r / k),
                    lo: fh,
                    hi: rim_y - rim_t,
                    taper: k,
                },
            );
            b.sweep(
                "rim",
                pm,
                Axis::Y,
                Profile::holed(
                    Profile::round_rect(-l / 2.0, -w / 2.0, l / 2.0, w / 2.0, r + 1.0),
                    Profile::round_rect(-hl + 2.5, -hw + 2.5, hl - 2.5, hw - 2.5, r - 2.5),
                ),
                rim_y - rim_t,
                rim_y,
            );
            let im = inside(b);
            let top = rim_y - rim_t;
            b.sweep(
                "tub_inside",
                im,
                Axis::Y,
                Profile::round_rect(-hl + 2.7, -hw + 2.7, hl - 2.7, hw - 2.7, r - 2.7),
                top,
                top + 0.3,
            );
            if water {
                b.sweep(
                    "water",
                    wm,
                    Axis::Y,
                    Profile::round_rect(-hl + 5.0, -hw + 5.0, hl - 5.0, hw - 5.0, r - 5.0),
                    top + 0.3,
                    top + 0.5,
                );
            }
            let feet_m = b.pick(&[tm, Mat::Dark, fixed(0xFFCC4D)]);
            let ball = b.chance(0.5);
            let (fx, fz) = (hl / k - 9.0, hw / k - 5.0);
            for (sz, s) in [(1.0, "f"), (-1.0, "b")] {
                for (sx, t) in [(1.0, "r"), (-1.0, "l")] {
                    let name = format!("foot_{s}{t}");
                    if ball {
                        b.ellipsoid(
                            &name,
                            feet_m,
                            [sx * fx, fh / 2.0 + 0.5, sz * fz],
                            [2.6, fh / 2.0 + 0.5, 2.6],
                        );
                    } else {
                        b.cone(
                            &name,
                            feet_m,
                            Axis::Y,
                            [sx * fx, sz * fz],
                            1.4,
                            3.2,
                            0.0,
                            fh + 1.0,
                        );
                    }
                }
            }
            let tx = end * (l / 2.0 - 3.5);
            rim_tap(b, tx, rim_y, 0.0, -end, tm);
            if b.chance(0.3) {
                let top = b.r(80.0, 100.0);
                shower(b, tx + end * 1.5, rim_y, 0.0, top, -end, tm);
            }
            if foam {
                bubbles(b, 0.0, rim_y + 1.0, 0.6 * l, w);
            }
        }
        1 => {
            // Built in: a box with an apron, the basin drawn in its top.
            let rim_y = b.r(30.0, 40.0);
            let body = b.rounded(
                "tub",
                pm,
                Axis::Y,
                [-l / 2.0, 0.0, -w / 2.0],
                [l / 2.0, rim_y, w / 2.0],
                1.0,
            );
            let am = b.pick(&[pm, Mat::Light, Mat::Second, Mat::Wood, Mat::Accent]);
            let am = if am == pm { inside(b) } else { am };
            b.panel(
                "apron",
                am,
                body,
                Face::Front,
                [-l / 2.0 + 2.0, 2.0, l / 2.0 - 2.0, rim_y - 3.0],
                1.0,
                0.5,
            );
            if b.chance(0.4) {
                // A plinth step set back under the apron.
                b.cuboid(
                    "plinth",
                    Mat::Dark,
                    [-l / 2.0 + 1.0, 0.0, w / 2.0],
                    [l / 2.0 - 1.0, 1.5, w / 2.0 + 0.3],
                );
            }
            let im = inside(b);
            let r = b.r(3.0, 0.45 * w);
            let basin = b.panel(
                "tub_inside",
                im,
                body,
                Face::Top,
                [-l / 2.0 + 4.0, -w / 2.0 + 5.0, l / 2.0 - 4.0, w / 2.0 - 3.5],
                r,
                0.3,
            );
            if water {
                b.panel(
                    "water",
                    wm,
                    basin,
                    Face::Top,
                    [-l / 2.0 + 7.0, -w / 2.0 + 8.0, l / 2.0 - 7.0, w / 2.0 - 6.5],
                    (r - 3.0).max(0.0),
                    0.2,
                );
            } else {
                b.knob(
                    "drain",
                    Mat::Metal,
                    basin,
                    Face::Top,
                    [end * (l / 2.0 - 10.0), 0.0],
                    1.5,
                    0.2,
                );
            }
            // The tap on the back edge at one end, maybe a shower above it.
            let tx = end * (l / 2.0 - 12.0);
            let tz = -w / 2.0 + 2.5;
            let th = b.r(4.0, 7.0);
            b.cylinder("tap_body", tm, Axis::Y, [tx, rim_y + th / 2.0, tz], 1.4, th);
            let sl = b.r(5.0, 8.0);
            b.cylinder(
                "spout",
                tm,
                Axis::Z,
                [tx, rim_y + th - 1.2, tz + sl / 2.0],
                1.0,
                sl,
            );
            for (dx, s) in [(-5.0, "l"), (5.0, "r")] {
                b.cylinder(
                    &format!("tap_handle_{s}"),
                    tm,
                    Axis::Y,
                    [tx + dx, rim_y + 1.0, tz],
                    1.6,
                    2.0,
                );
            }
            if b.chance(0.45) {
                let top = b.r(80.0, 100.0);
                let sx = end * (l / 2.0 - 6.0);
                shower(b, sx, rim_y, tz - 1.0, top, -end, tm);
            }
            if foam {
                bubbles(b, 0.0, rim_y + 1.0, 0.55 * l, 0.8 * w);
            }
        }
        _ => {
            // Freestanding oval, tapering to the floor, with a floor-standing tap.
            let rim_y = b.r(34.0, 42.0);
            let k = b.r(1.1, 1.25);
            let body_m = b.pick(&[pm, pm, Mat::Dark, Mat::Accent]);
            let (hl, hw) = (l / 2.0 - 6.0, w / 2.0);
            oval(
                b,
                "tub",
                body_m,
                [0.0, 0.0],
                [hl / k, hw / k],
                0.0,
                rim_y - 1.5,
                k,
            );
            ring(
                b,
                "rim",
                pm,
                [0.0, 0.0],
                [hl + 0.3, hw + 0.3],
                [0.0, 0.0],
                [hl - 2.0, hw - 2.0],
                rim_y - 1.5,
                rim_y,
            );
            let im = inside(b);
            oval(
                b,
                "tub_inside",
                im,
                [0.0, 0.0],
                [hl - 2.2, hw - 2.2],
                rim_y - 1.5,
                rim_y - 1.2,
                1.0,
            );
            if water {
                oval(
                    b,
                    "water",
                    wm,
                    [0.0, 0.0],
                    [hl - 5.0, hw - 5.0],
                    rim_y - 1.2,
                    rim_y - 1.0,
                    1.0,
                );
            }
            let tx = end * (hl + 4.0);
            let th = rim_y + b.r(10.0, 18.0);
            b.cylinder("tap_base", tm, Axis::Y, [tx, 0.5, 0.0], 3.0, 1.0);
            b.cylinder("tap_column", tm, Axis::Y, [tx, th / 2.0, 0.0], 1.2, th);
            let reach = b.r(9.0, 14.0);
            b.cylinder(
                "spout",
                tm,
                Axis::X,
                [tx - end * reach / 2.0, th - 1.0, 0.0],
                1.0,
                reach,
            );
            b.cylinder(
                "spout_tip",
                tm,
                Axis::Y,
                [tx - end * reach, th - 2.5, 0.0],
                1.0,
                3.0,
            );
            b.cylinder("tap_handle", tm, Axis::Z, [tx, th - 6.0, 1.8], 0.8, 3.6);
            if foam {
                bubbles(b, 0.0, rim_y, 0.55 * l, 0.8 * w);
            }
        }
    }
}

// ---------------------------------------------------------------------------------------
// Sinks.

/// A basin tap at `(x, y, z)`: a mixer (a column, a spout forward and a lever) or two
/// handles beside a spout.
fn basin_tap(b: &mut Builder, x: f64, y: f64, z: f64, tm: Mat, tall: bool) {
    let h = if tall {
        b.r(14.0, 22.0)
    } else {
        b.r(6.0, 11.0)
    };
    let reach = b.r(5.0, 9.0);
    if b.chance(0.6) {
        b.cylinder("tap_body", tm, Axis::Y, [x, y + h / 2.0, z], 1.4, h);
        b.cylinder(
            "spout",
            tm,
            Axis::Z,
            [x, y + h - 1.2, z + reach / 2.0],
            0.9,
            reach,
        );
        b.cylinder(
            "spout_tip",
            tm,
            Axis::Y,
            [x, y + h - 2.0, z + reach],
            0.9,
            1.6,
        );
        b.cuboid(
            "lever",
            tm,
            [x - 0.6, y + h, z - 4.0],
            [x + 0.6, y + h + 1.2, z + 0.6],
        );
    } else {
        b.cylinder("tap_body", tm, Axis::Y, [x, y + h / 2.0, z], 1.2, h);
        b.cylinder(
            "spout",
            tm,
            Axis::Z,
            [x, y + h - 1.2, z + reach / 2.0],
            0.9,
            reach,
        );
        let hm = b.pick(&[tm, Mat::White, Mat::Accent]);
        for (dx, s) in [(-5.5, "l"), (5.5, "r")] {
            b.cylinder(
                &format!("tap_stem_{s}"),
                tm,
                Axis::Y,
                [x + dx, y + 1.5, z],
                0.8,
                3.0,
            );
            b.cylinder(
                &format!("tap_handle_{s}"),
                hm,
                Axis::Y,
                [x + dx, y + 3.6, z],
                1.8,
                1.4,
            );
        }
    }
}

/// A sink: a basin on a pedestal, a vanity cabinet with a countertop and an inset or
/// vessel basin, or a console basin on metal legs; a tap, maybe a mirror on the wall
/// above and a soap bottle.
fn sink(b: &mut Builder) {
    let pm = porcelain(b);
    let tm = b.pick(&[Mat::Metal, Mat::Metal, Mat::Light, fixed(0xFFCC4D)]);
    let yb = b.r(48.0, 58.0);
    let style = b.int(0, 2);
    let (w, d) = match style {
        0 => (b.r(40.0, 55.0), b.r(32.0, 42.0)),
        1 => (b.r(50.0, 80.0), b.r(36.0, 46.0)),
        _ => (b.r(50.0, 70.0), b.r(34.0, 44.0)),
    };
    let z_back = -d / 2.0;
    let mut tap_y = yb;
    let mut tall_tap = false;
    let mut shelf_y = yb;
    let tap_z = match style {
        0 => {
            // A basin on a pedestal.
            let bh = b.r(10.0, 16.0);
            let k = b.r(1.08, 1.2);
            let round = b.chance(0.5);
            let bi = if round {
                oval(
                    b,
                    "basin",
                    pm,
                    [0.0, 0.0],
                    [w / 2.0 / k, d / 2.0 / k],
                    yb - bh,
                    yb,
                    k,
                )
            } else {
                let r = b.r(0.2, 0.45) * d;
                b.solid(
                    "basin",
                    pm,
                    Solid::Prism {
                        axis: Axis::Y,
                        profile: Profile::round_rect(
                            -w / 2.0 / k,
                            -d / 2.0 / k,
                            w / 2.0 / k,
                            d / 2.0 / k,
                            r / k,
                        ),
                        lo: yb - bh,
                        hi: yb,
                        taper: k,
                    },
                )
            };
            let im = inside(b);
            let c = [0.0, 0.1 * d];
            let inner = b.on_face(
                "basin_inside",
                im,
                bi,
                Face::Top,
                Profile::Ellipse {
                    c,
                    rx: 0.36 * w,
                    ry: 0.3 * d,
                },
                0.3,
            );
            b.knob("drain", Mat::Metal, inner, Face::Top, c, 1.4, 0.2);
            let cz = b.r(-0.15, 0.0) * d;
            let pr = [b.r(5.0, 8.0), b.r(4.5, 7.0)];
            let flare = b.r(1.3, 1.7);
            oval(
                b,
                "pedestal",
                pm,
                [0.0, cz],
                [pr[0] * flare, pr[1] * flare],
                0.0,
                yb - bh + 1.0,
                1.0 / flare,
            );
            if b.chance(0.5) {
                // A ledge at the back holding the tap.
                let lh = b.r(1.5, 3.0);
                b.rounded(
                    "ledge",
                    pm,
                    Axis::Y,
                    [-0.4 * w, yb, z_back + 1.0],
                    [0.4 * w, yb + lh, z_back + 8.0],
                    1.5,
                );
                tap_y = yb + lh;
                shelf_y = yb + lh;
            }
            z_back + 4.5
        }
        1 => {
            // A vanity: a cabinet, a countertop, an inset or vessel basin.
            let top_t = b.r(2.5, 4.5);
            let cab_top = yb - top_t;
            let legs = b.chance(0.35);
            let fh = if legs { b.r(8.0, 16.0) } else { b.r(0.0, 4.0) };
            let cm = b.pick(&[Mat::Wood, Mat::WoodDark, Mat::Second, Mat::Light, Mat::Dark]);
            let cab = b.cuboid(
                "cabinet",
                cm,
                [-w / 2.0 + 1.0, fh, z_back],
                [w / 2.0 - 1.0, cab_top, d / 2.0 - 1.0],
            );
            if legs {
                let s = b.r(2.5, 4.0);
                let kind = b.pick(&[Leg::Square, Leg::Round, Leg::Tapered]);
                let lm = b.pick(&[cm, Mat::Metal]);
                let (xl, zl) = (w / 2.0 - 1.0 - s / 2.0, d / 2.0 - 1.0 - s / 2.0);
                let i = leg(b, "leg_fr", lm, kind, xl, zl, s, 0.0, fh);
                b.mirror_x(i, "leg_fl");
                let i = leg(b, "leg_br", lm, kind, xl, z_back + s / 2.0, s, 0.0, fh);
                b.mirror_x(i, "leg_bl");
            } else if fh > 1.0 {
                b.cuboid(
                    "plinth",
                    Mat::Dark,
                    [-w / 2.0 + 2.0, 0.0, z_back],
                    [w / 2.0 - 2.0, fh, d / 2.0 - 2.5],
                );
            }
            let fm = front_mat(b);
            let fm = if fm == cm { Mat::Light } else { fm };
            let hk = handle_kind(b);
            let hm = b.pick(&[Mat::Metal, Mat::Dark]);
            let m = 1.0;
            let (x0, x1) = (-w / 2.0 + 1.0 + m, w / 2.0 - 1.0 - m);
            match b.int(0, 2) {
                0 => {
                    door(
                        b,
                        cab,
                        fm,
                        [x0, fh + m, -m / 2.0, cab_top - m],
                        -1.0,
                        hk,
                        hm,
                        None,
                        1.0,
                    );
                    door(
                        b,
                        cab,
                        fm,
                        [m / 2.0, fh + m, x1, cab_top - m],
                        1.0,
                        hk,
                        hm,
                        None,
                        1.0,
                    );
                }
                1 => {
                    let hh = (cab_top - fh - 3.0 * m) / 2.0;
                    drawer(b, cab, fm, [x0, fh + m, x1, fh + m + hh], hk, hm, 1.0);
                    drawer(
                        b,
                        cab,
                        fm,
                        [x0, fh + 2.0 * m + hh, x1, cab_top - m],
                        hk,
                        hm,
                        1.0,
                    );
                }
                _ => {
                    let dh = b.r(0.22, 0.32) * (cab_top - fh);
                    drawer(
                        b,
                        cab,
                        fm,
                        [x0, cab_top - m - dh, x1, cab_top - m],
                        hk,
                        hm,
                        1.0,
                    );
                    door(
                        b,
                        cab,
                        fm,
                        [x0, fh + m, x1, cab_top - 2.0 * m - dh],
                        1.0,
                        hk,
                        hm,
                        None,
                        1.0,
                    );
                }
            }
            let tmat = b.pick(&[Mat::Light, pm, Mat::Dark, Mat::Wood, Mat::Second]);
            let top = b.cuboid(
                "countertop",
                tmat,
                [-w / 2.0, cab_top, z_back],
                [w / 2.0, yb, d / 2.0 + 0.5],
            );
            if b.chance(0.45) {
                // A vessel basin on the top.
                let r = b.r(0.22, 0.3) * w.min(1.6 * d);
                let vh = b.r(7.0, 12.0);
                let cz = 0.08 * d;
                let v = b.cone("basin", pm, Axis::Y, [0.0, cz], 0.6 * r, r, yb, yb + vh);
                let im = inside(b);
                let inn = b.knob("basin_inside", im, v, Face::Top, [0.0, cz], 0.86 * r, 0.3);
                b.knob("drain", Mat::Metal, inn, Face::Top, [0.0, cz], 1.2, 0.2);
                tall_tap = true;
            } else {
                let im = inside(b);
                let c = [0.0, 0.08 * d];
                let rx = b.r(0.25, 0.34) * w;
                let inn = b.on_face(
                    "basin_inside",
                    im,
                    top,
                    Face::Top,
                    Profile::Ellipse { c, rx, ry: 0.3 * d },
                    0.3,
                );
                b.knob("drain", Mat::Metal, inn, Face::Top, c, 1.3, 0.2);
            }
            z_back + 4.0
        }
        _ => {
            // A console: a basin slab on metal legs with a towel bar.
            let bh = b.r(8.0, 13.0);
            let r = b.r(1.0, 5.0);
            let slab = b.rounded(
                "basin",
                pm,
                Axis::Y,
                [-w / 2.0, yb - bh, z_back],
                [w / 2.0, yb, d / 2.0],
                r,
            );
            let im = inside(b);
            let c = [0.0, 0.05 * d];
            let inn = b.panel(
                "basin_inside",
                im,
                slab,
                Face::Top,
                [-0.36 * w, c[1] - 0.28 * d, 0.36 * w, c[1] + 0.28 * d],
                0.2 * d,
                0.3,
            );
            b.knob("drain", Mat::Metal, inn, Face::Top, c, 1.3, 0.2);
            let lm = b.pick(&[Mat::Metal, Mat::Dark, fixed(0xFFCC4D)]);
            let xl = w / 2.0 - 4.0;
            let four = b.chance(0.5);
            for (sz, s) in [(1.0, "f"), (-1.0, "b")] {
                if sz < 0.0 && !four {
                    continue;
                }
                let z = if sz > 0.0 {
                    d / 2.0 - 4.0
                } else {
                    z_back + 3.0
                };
                let i = b.cylinder(
                    &format!("leg_{s}r"),
                    lm,
                    Axis::Y,
                    [xl, 0.5 * (yb - bh), z],
                    1.1,
                    yb - bh,
                );
                b.mirror_x(i, &format!("leg_{s}l"));
            }
            if b.chance(0.7) {
                let ty = b.r(0.5, 0.8) * (yb - bh);
                b.cylinder(
                    "towel_bar",
                    lm,
                    Axis::X,
                    [0.0, ty, d / 2.0 - 4.0],
                    0.8,
                    2.0 * xl,
                );
                if b.chance(0.5) {
                    let tc = b.pick(&[Mat::Accent, Mat::White, Mat::Second]);
                    let tw = b.r(0.3, 0.5) * w;
                    let drop = b.r(12.0, 20.0);
                    b.cuboid(
                        "towel",
                        tc,
                        [-tw / 2.0, ty - drop, d / 2.0 - 5.2],
                        [tw / 2.0, ty + 1.0, d / 2.0 - 2.8],
                    );
                }
            }
            if b.chance(0.5) {
                let sy = b.r(10.0, 18.0);
                let sm = b.pick(&[Mat::Glass, Mat::Wood, lm]);
                b.cuboid(
                    "shelf",
                    sm,
                    [-xl, sy, z_back + 2.0],
                    [xl, sy + 1.5, d / 2.0 - 3.0],
                );
            }
            z_back + 4.0
        }
    };
    basin_tap(b, 0.0, tap_y, tap_z, tm, tall_tap);
    if b.chance(0.3) {
        // A soap bottle beside the tap.
        let x = 0.3 * w;
        let sm = b.pick(&[Mat::Accent, Mat::Second, fixed(0x77B255)]);
        let z = tap_z + 1.0;
        b.cylinder("soap", sm, Axis::Y, [x, shelf_y + 3.5, z], 2.0, 7.0);
        b.cylinder(
            "soap_pump",
            Mat::White,
            Axis::Y,
            [x, shelf_y + 8.0, z],
            0.6,
            2.0,
        );
    }
    if b.chance(0.5) {
        // A mirror on the wall above.
        let mw = b.r(0.55, 0.95) * w;
        let my0 = yb + b.r(14.0, 22.0);
        let mh = b.r(26.0, 42.0);
        let fm = b.pick(&[
            Mat::Wood,
            Mat::WoodDark,
            Mat::Metal,
            Mat::Light,
            Mat::Dark,
            fixed(0xFFCC4D),
        ]);
        let zf0 = z_back - 1.5;
        let zf1 = z_back;
        let ft = b.r(1.0, 2.5);
        match b.int(0, 2) {
            0 => {
                let r = b.r(0.0, 6.0);
                let f = b.rounded(
                    "mirror_frame",
                    fm,
                    Axis::Z,
                    [-mw / 2.0, my0, zf0],
                    [mw / 2.0, my0 + mh, zf1],
                    r,
                );
                b.panel(
                    "mirror",
                    Mat::Glass,
                    f,
                    Face::Front,
                    [-mw / 2.0 + ft, my0 + ft, mw / 2.0 - ft, my0 + mh - ft],
                    (r - ft).max(0.0),
                    0.3,
                );
            }
            1 => {
                let c = [0.0, my0 + mh / 2.0];
                let f = b.elliptic_cylinder(
                    "mirror_frame",
                    fm,
                    Axis::Z,
                    [0.0, c[1], 0.5 * (zf0 + zf1)],
                    [mw / 2.0, mh / 2.0],
                    zf1 - zf0,
                );
                b.on_face(
                    "mirror",
                    Mat::Glass,
                    f,
                    Face::Front,
                    Profile::Ellipse {
                        c,
                        rx: mw / 2.0 - ft,
                        ry: mh / 2.0 - ft,
                    },
                    0.3,
                );
            }
            _ => {
                // A cabinet with a mirrored door.
                let cd = b.r(8.0, 13.0);
                let f = b.cuboid(
                    "mirror_cabinet",
                    fm,
                    [-mw / 2.0, my0, z_back],
                    [mw / 2.0, my0 + mh, z_back + cd],
                );
                b.panel(
                    "mirror",
                    Mat::Glass,
                    f,
                    Face::Front,
                    [-mw / 2.0 + ft, my0 + ft, mw / 2.0 - ft, my0 + mh - ft],
                    0.0,
                    0.4,
                );
            }
        }
        if b.chance(0.3) {
            // A lamp over the mirror.
            let lw = b.r(0.3, 0.6) * mw;
            let lm = b.pick(&[Mat::Metal, Mat::Light, fixed(0xFFE8B6)]);
            b.cuboid(
                "mirror_lamp",
                lm,
                [-lw / 2.0, my0 + mh + 1.0, z_back],
                [lw / 2.0, my0 + mh + 3.5, z_back + 4.0],
            );
        }
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn objects_stay_within_budget_and_size() {
        super::super::seats::tests::check(super::CATEGORIES);
    }
}
