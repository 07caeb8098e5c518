//! Road vehicles: cars (more to come: vans, trucks, buses, tractors).

use crate::object::{Builder, Face};
use crate::palette::{Mat, Theme};
use crate::solid::{Axis, Profile};

use super::Category;

pub(super) const CATEGORIES: &[Category] =
    &[Category::new("car", "road_vehicles", Theme::Bright, car)];

/// Four wheels (tyre and hub) at `x = ±track`, `z = ±base`, centred at height `r`.
pub(super) fn wheels(b: &mut Builder, r: f64, width: f64, track: f64, bases: &[f64]) {
    let hub = b.r(0.35, 0.65);
    let hub_mat = b.pick(&[Mat::Light, Mat::Metal, Mat::White]);
    for (k, &z) in bases.iter().enumerate() {
        for (sx, side) in [(1.0, "r"), (-1.0, "l")] {
            let name = format!("wheel_{k}{side}");
            let x = sx * track;
            let w = b.cylinder(&name, Mat::Dark, Axis::X, [x, r, z], r, width);
            let face = if sx > 0.0 { Face::Right } else { Face::Left };
            b.knob(
                &format!("hub_{k}{side}"),
                hub_mat,
                w,
                face,
                [z, r],
                hub * r,
                0.4,
            );
        }
    }
}

/// A car: a lower body and a cabin seen from the side, four wheels, windows, lights and
/// bumpers.
fn car(b: &mut Builder) {
    let len = b.r(80.0, 100.0);
    let width = b.r(34.0, 46.0);
    let r = b.r(7.0, 11.0);
    let clearance = b.r(0.25, 0.6) * r;
    let body_h = b.r(14.0, 22.0);
    let y0 = clearance;
    let y1 = y0 + body_h;
    let (z0, z1) = (-len / 2.0, len / 2.0);
    // Lower body, seen from the right: a box with slanted nose and tail.
    let nose = b.r(2.0, 8.0);
    let tail = b.r(1.0, 6.0);
    let body = b.sweep(
        "body",
        Mat::Main,
        Axis::X,
        Profile::Polygon(vec![
            [z0 + tail, y0],
            [z1 - nose, y0],
            [z1, y0 + 0.4 * body_h],
            [z1 - nose * 0.6, y1],
            [z0 + tail * 0.5, y1],
            [z0, y1 - 0.3 * body_h],
            [z0, y0 + 0.3 * body_h],
        ]),
        -width / 2.0,
        width / 2.0,
    );
    // The cabin, narrower, with a slanted windshield and rear window.
    let cab_h = b.r(11.0, 18.0);
    let cab_back = z0 + b.r(0.08, 0.3) * len;
    let cab_front = z1 - b.r(0.25, 0.42) * len;
    let slope_f = b.r(6.0, 16.0);
    let slope_b = b.r(2.0, 10.0);
    let cw = width / 2.0 - b.r(1.0, 3.5);
    let cab_profile = vec![
        [cab_back, y1],
        [cab_front + slope_f, y1],
        [cab_front, y1 + cab_h],
        [cab_back + slope_b, y1 + cab_h],
    ];
    b.prism("cabin", Mat::Main, Axis::X, cab_profile, -cw, cw);
    // Side windows on both sides of the cabin.
    let wy0 = y1 + 1.5;
    let wy1 = y1 + cab_h - 1.5;
    let split = b.chance(0.6);
    for (x0, x1, side) in [(cw, cw + 0.4, "r"), (-cw - 0.4, -cw, "l")] {
        let a0 = cab_back + slope_b + 1.5;
        let a1 = cab_front + slope_f * 0.25 - 1.5;
        if split {
            let mid = 0.5 * (a0 + a1);
            b.prism(
                &format!("window_rear_{side}"),
                Mat::Glass,
                Axis::X,
                vec![
                    [a0 - slope_b * 0.6, wy0],
                    [mid - 0.8, wy0],
                    [mid - 0.8, wy1],
                    [a0, wy1],
                ],
                x0,
                x1,
            );
            b.prism(
                &format!("window_front_{side}"),
                Mat::Glass,
                Axis::X,
                vec![
                    [mid + 0.8, wy0],
                    [a1 + slope_f * 0.55, wy0],
                    [a1, wy1],
                    [mid + 0.8, wy1],
                ],
                x0,
                x1,
            );
        } else {
            b.prism(
                &format!("window_{side}"),
                Mat::Glass,
                Axis::X,
                vec![
                    [a0 - slope_b * 0.6, wy0],
                    [a1 + slope_f * 0.55, wy0],
                    [a1, wy1],
                    [a0, wy1],
                ],
                x0,
                x1,
            );
        }
    }
    // The windshield follows the front slope of the cabin.
    let t = 0.5;
    b.prism(
        "windshield",
        Mat::Glass,
        Axis::X,
        vec![
            [cab_front + slope_f - 0.5, y1 + 1.0],
            [cab_front + slope_f - 0.5 + t, y1 + 1.0],
            [cab_front + t + 0.3, y1 + cab_h - 1.0],
            [cab_front + 0.3, y1 + cab_h - 1.0],
        ],
        -cw + 2.0,
        cw - 2.0,
    );
    // Wheels: protruding a little or flush with the body.
    let ww = b.r(5.0, 9.0);
    let track = width / 2.0 - ww / 2.0 + b.r(-1.5, 1.5);
    let base = len / 2.0 - r - b.r(3.0, 10.0);
    wheels(b, r, ww, track, &[base, -base]);
    // Lights and bumpers.
    let lw = b.r(4.0, 8.0);
    for (sx, side) in [(1.0, "r"), (-1.0, "l")] {
        let x = sx * (width / 2.0 - lw / 2.0 - 2.0);
        b.panel(
            &format!("headlight_{side}"),
            Mat::Fixed(clipflip_geom::Rgba::rgb(0xFF, 0xE8, 0xB6)),
            body,
            Face::Front,
            [x - lw / 2.0, y1 - 6.0, x + lw / 2.0, y1 - 2.5],
            1.0,
            0.5,
        );
        b.panel(
            &format!("taillight_{side}"),
            Mat::Fixed(clipflip_geom::Rgba::rgb(0xDD, 0x2E, 0x44)),
            body,
            Face::Back,
            [x - lw / 2.0, y1 - 6.0, x + lw / 2.0, y1 - 2.5],
            0.5,
            0.5,
        );
    }
    if b.chance(0.7) {
        let bh = b.r(2.5, 5.0);
        let bm = b.pick(&[Mat::Light, Mat::Dark, Mat::Metal]);
        b.cuboid(
            "bumper_front",
            bm,
            [-width / 2.0, y0, z1 - 1.0],
            [width / 2.0, y0 + bh, z1 + 1.5],
        );
        b.cuboid(
            "bumper_back",
            bm,
            [-width / 2.0, y0, z0 - 1.5],
            [width / 2.0, y0 + bh, z0 + 1.0],
        );
    }
    if b.chance(0.4) {
        // Door handles.
        let hz = 0.5 * (cab_back + cab_front);
        for (face, side) in [(Face::Right, "r"), (Face::Left, "l")] {
            b.panel(
                &format!("handle_{side}"),
                Mat::Dark,
                body,
                face,
                [hz - 2.0, y1 - 4.0, hz + 2.0, y1 - 3.0],
                0.3,
                0.4,
            );
        }
    }
    if b.chance(0.3) {
        // A stripe along the sides.
        let sy = y0 + b.r(0.3, 0.6) * body_h;
        let sh = b.r(1.5, 3.0);
        for (face, side) in [(Face::Right, "r"), (Face::Left, "l")] {
            b.panel(
                &format!("stripe_{side}"),
                Mat::Accent,
                body,
                face,
                [z0 + 4.0, sy, z1 - 6.0, sy + sh],
                0.0,
                0.3,
            );
        }
    }
}
