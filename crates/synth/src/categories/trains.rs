//! Trains: locomotives (steam, or a modern diesel or electric box), trams (modern
//! low-floor or vintage) and freight wagons (box, tank, open, flat with containers or
//! logs).
//!
//! A train's length runs along Z, its front at +Z; wheels are cylinders along X in pairs
//! at `x = ±track`, so that from the side the left and right wheels coincide. Rails are
//! not drawn: the wheels stand on `y = 0`.

use crate::object::{Builder, Face};
use crate::palette::{Mat, Theme};
use crate::solid::{Axis, Profile};

use super::vehicles::{
    arc, axle, bar, both_sides, distinct_colours, light_pair, plate, side_panels, Rims, AMBER,
    HEADLIGHT, TAILLIGHT,
};
use super::Category;

pub(super) const CATEGORIES: &[Category] = &[
    Category::new("locomotive", "trains", Theme::Bright, locomotive),
    Category::new("tram", "trains", Theme::Bright, tram),
    Category::new("wagon", "trains", Theme::Bright, wagon),
];

/// A bogie `k` centred at `z`: `n` axles of plain wheels (radius `r`, `ww` wide) at
/// `x = ±track`, with a side frame outside each row of wheels up to `top`.
#[allow(clippy::too_many_arguments)]
fn bogie(b: &mut Builder, k: usize, z: f64, n: usize, r: f64, track: f64, ww: f64, top: f64) {
    let pitch = 2.0 * r + 1.5;
    let z0 = z - 0.5 * pitch * (n as f64 - 1.0);
    for j in 0..n {
        let zj = z0 + pitch * j as f64;
        let w = b.cylinder(
            &format!("wheel_{k}_{j}r"),
            Mat::Dark,
            Axis::X,
            [track, r, zj],
            r,
            ww,
        );
        b.mirror_x(w, &format!("wheel_{k}_{j}l"));
    }
    let half = 0.5 * pitch * (n as f64 - 1.0) + r + 1.0;
    let fm = Mat::Dark;
    let f = b.cuboid(
        &format!("bogie_{k}r"),
        fm,
        [track + ww / 2.0, 0.75 * r, z - half],
        [track + ww / 2.0 + 1.2, top, z + half],
    );
    b.mirror_x(f, &format!("bogie_{k}l"));
}

/// Buffers (two short cylinders with plates) on the `face` end of `beam` at `x = ±xb`,
/// height `y`; or, when `coupler`, one coupler box in the middle.
fn buffers(b: &mut Builder, beam: usize, face: Face, xb: f64, y: f64, coupler: bool) {
    let (lo, hi) = b.bounds(beam);
    let (z, s) = if face == Face::Front {
        (hi[2], 1.0)
    } else {
        (lo[2], -1.0)
    };
    let end = if face == Face::Front { "f" } else { "b" };
    if coupler {
        b.cuboid(
            &format!("coupler_{end}"),
            Mat::Dark,
            [-1.5, y - 1.2, z.min(z + s * 3.0)],
            [1.5, y + 1.2, z.max(z + s * 3.0)],
        );
        return;
    }
    for (sx, side) in [(1.0, "r"), (-1.0, "l")] {
        let c = b.cylinder(
            &format!("buffer_{end}{side}"),
            Mat::Metal,
            Axis::Z,
            [sx * xb, y, z + s * 1.5],
            0.9,
            3.0,
        );
        b.knob(
            &format!("buffer_plate_{end}{side}"),
            Mat::Dark,
            c,
            face,
            [sx * xb, y],
            1.8,
            0.5,
        );
    }
}

// ---------------------------------------------------------------------------------------
// Locomotives.

/// A locomotive: a steam engine (a boiler along Z with its smokebox, chimney and domes,
/// a cab at the back, big coupled driving wheels with rods, pistons, a pony truck, a
/// cowcatcher or buffers, a lamp, often a tender with coal) or a modern diesel or
/// electric engine (a long box on two bogies with a cab at one or both ends, a raked
/// windshield, a rounded roof, side windows, doors, grilles, stripes, lights, a
/// pantograph or roof fans).
fn locomotive(b: &mut Builder) {
    distinct_colours(b);
    if b.chance(0.5) {
        steam(b);
    } else {
        modern(b);
    }
}

fn steam(b: &mut Builder) {
    let tender = b.chance(0.5);
    let w = b.r(22.0, 27.0);
    let rd = b.r(6.5, 9.0);
    let n_drive = if tender { b.int(2, 3) } else { b.int(2, 4) };
    let loco_len = if tender {
        b.r(62.0, 70.0)
    } else {
        b.r(78.0, 92.0)
    };
    let tender_len = if tender { b.r(26.0, 32.0) } else { 0.0 };
    let total = loco_len + tender_len + if tender { 1.0 } else { 0.0 };
    let z1 = total / 2.0;
    let zl0 = z1 - loco_len; // the loco's rear (the cab's back)
    let main = Mat::Main;

    // Frame and running board.
    let y_rb = 2.0 * rd + b.r(0.3, 1.5);
    let pilot_len = b.r(4.0, 7.0);
    let zf = z1 - pilot_len;
    b.cuboid(
        "frame",
        Mat::Dark,
        [-(w / 2.0 - 5.0), 0.5 * rd, zl0 + 1.0],
        [w / 2.0 - 5.0, y_rb, zf],
    );
    let rb_mat = b.pick(&[Mat::Dark, Mat::Second, Mat::Accent]);
    b.cuboid(
        "running_board",
        rb_mat,
        [-w / 2.0, y_rb, zl0],
        [w / 2.0, y_rb + 1.2, zf],
    );

    // Cab at the back.
    let cab_len = b.r(12.0, 16.0);
    let rbr = w * b.r(0.3, 0.36);
    let yb = y_rb + 1.2 + rbr + 0.3;
    let cab_top = yb + rbr + b.r(4.0, 8.0);
    let cab_mat = b.pick(&[Mat::Main, Mat::Main, Mat::Second]);
    let cab = b.cuboid(
        "cab",
        cab_mat,
        [-w / 2.0 + 0.5, y_rb + 1.2, zl0],
        [w / 2.0 - 0.5, cab_top, zl0 + cab_len],
    );
    let roof_mat = b.pick(&[Mat::Dark, Mat::Second, Mat::Main]);
    let roof_t = b.r(1.2, 2.2);
    b.rounded(
        "cab_roof",
        roof_mat,
        Axis::Z,
        [-w / 2.0, cab_top, zl0 - 1.0],
        [w / 2.0, cab_top + roof_t, zl0 + cab_len + 1.0],
        1.0,
    );
    let win_mat = b.pick(&[Mat::Glass, Mat::Dark, Mat::Glass]);
    side_panels(
        b,
        "cab_window",
        win_mat,
        cab,
        [
            zl0 + 0.25 * cab_len,
            cab_top - 7.0,
            zl0 + cab_len - 2.0,
            cab_top - 2.0,
        ],
        1.2,
        0.4,
    );
    if !tender {
        b.panel(
            "cab_back_window",
            win_mat,
            cab,
            Face::Back,
            [-w / 2.0 + 3.5, cab_top - 7.0, w / 2.0 - 3.5, cab_top - 2.0],
            1.0,
            0.4,
        );
    }
    let round_windows = b.chance(0.6);
    light_pair(
        b,
        "cab_front_window",
        win_mat,
        cab,
        Face::Front,
        [rbr + 1.0, (rbr + 5.0).min(w / 2.0 - 1.5)],
        [cab_top - 6.5, cab_top - 2.5],
        round_windows,
    );

    // The boiler, the smokebox, the chimney and the domes.
    let zb0 = zl0 + cab_len;
    let sb_len = (zf - zb0) * b.r(0.16, 0.22);
    b.cylinder(
        "boiler",
        main,
        Axis::Z,
        [0.0, yb, 0.5 * (zb0 + zf - sb_len)],
        rbr,
        zf - sb_len - zb0,
    );
    let smokebox = b.cylinder(
        "smokebox",
        Mat::Dark,
        Axis::Z,
        [0.0, yb, zf - sb_len / 2.0],
        rbr + 0.4,
        sb_len,
    );
    let door_mat = b.pick(&[Mat::Dark, Mat::Metal, Mat::Second]);
    let door = b.knob(
        "smokebox_door",
        door_mat,
        smokebox,
        Face::Front,
        [0.0, yb],
        0.78 * rbr,
        0.4,
    );
    b.knob(
        "door_handle",
        Mat::Metal,
        door,
        Face::Front,
        [0.0, yb],
        0.15 * rbr,
        0.4,
    );
    let bands = b.int(1, 2);
    let band_mat = b.pick(&[Mat::Metal, Mat::Accent, Mat::Light]);
    for k in 0..bands {
        let z = zb0 + (zf - sb_len - zb0) * (k as f64 + 1.0) / (bands as f64 + 1.0);
        b.cylinder(
            &format!("boiler_band_{k}"),
            band_mat,
            Axis::Z,
            [0.0, yb, z],
            rbr + 0.25,
            0.9,
        );
    }
    let cz = zf - sb_len / 2.0;
    let ch = b.r(5.0, 9.0);
    let chr = b.r(1.8, 2.6);
    let top = yb + rbr + ch;
    if b.chance(0.6) {
        b.cylinder(
            "chimney",
            Mat::Dark,
            Axis::Y,
            [0.0, yb + rbr - 0.5 + 0.5 * (ch + 0.5), cz],
            chr,
            ch + 0.5,
        );
        b.cylinder(
            "chimney_cap",
            Mat::Dark,
            Axis::Y,
            [0.0, top + 0.6, cz],
            chr + 0.6,
            1.2,
        );
    } else {
        b.cone(
            "chimney",
            Mat::Dark,
            Axis::Y,
            [0.0, cz],
            chr,
            chr * 1.7,
            yb + rbr - 0.5,
            top + 1.0,
        );
    }
    let dome_mat = b.pick(&[Mat::Main, Mat::Accent, Mat::Metal]);
    let n_domes = b.int(1, 2);
    for k in 0..n_domes {
        let dz = zb0 + (zf - sb_len - zb0) * if k == 0 { 0.55 } else { 0.25 };
        let dr = b.r(2.0, 2.8);
        let dh = b.r(2.0, 3.5);
        b.cylinder(
            &format!("dome_{k}"),
            dome_mat,
            Axis::Y,
            [0.0, yb + rbr - 0.5 + dh / 2.0, dz],
            dr,
            dh,
        );
        b.ellipsoid(
            &format!("dome_top_{k}"),
            dome_mat,
            [0.0, yb + rbr - 0.5 + dh, dz],
            [dr, 0.7 * dr, dr],
        );
    }

    // Wheels: coupled drivers with rods, a pony truck in front.
    let track = w / 2.0 - 3.5;
    let ww = 2.5;
    let rims = Rims {
        hub: b.r(0.72, 0.84),
        mat: b.pick(&[Mat::Accent, Mat::Main, Mat::Metal, Mat::Accent]),
        cap: if n_drive < 3 { Some(Mat::Metal) } else { None },
    };
    let pitch = 2.0 * rd + b.r(0.8, 2.0);
    let z_last = zl0 + 0.4 * cab_len + rd;
    let mut drive = Vec::new();
    for k in 0..n_drive {
        let z = z_last + pitch * k as f64;
        drive.push(z);
        axle(b, k, rd, ww, track, rd, z, rims);
    }
    let z_first = *drive.last().unwrap_or(&z_last);
    let rl = b.r(3.2, 4.2);
    let zl = (z_first + rd + rl + 2.0).max(zf - rl - 1.5);
    let lead = zl + rl < zf + 2.0;
    if lead {
        let small = Rims { cap: None, ..rims };
        axle(b, n_drive, rl, ww, track, rl, zl, small);
    }
    let xr = track + ww / 2.0 + 0.8;
    if n_drive > 1 {
        let rod = b.cuboid(
            "coupling_rod_r",
            Mat::Metal,
            [xr, 0.55 * rd, z_last - 0.6],
            [xr + 0.8, 0.55 * rd + 1.2, z_first + 0.6],
        );
        b.mirror_x(rod, "coupling_rod_l");
    }
    // Pistons ahead of the drivers and the rods to them.
    let pr = b.r(2.4, 3.2);
    let pl = b.r(7.0, 9.0);
    let pz = (z_first + rd + 1.0 + pl / 2.0).min(zf - pl / 2.0);
    let py = rd + 1.5;
    let pm = b.pick(&[Mat::Dark, Mat::Metal, Mat::Main]);
    let piston = b.cylinder("piston_r", pm, Axis::Z, [w / 2.0 - pr, py, pz], pr, pl);
    b.mirror_x(piston, "piston_l");
    let main_rod = b.prism(
        "main_rod_r",
        Mat::Metal,
        Axis::X,
        bar([pz - pl / 2.0, py], [z_first, 0.55 * rd + 0.6], 1.2),
        xr + 0.8,
        xr + 1.6,
    );
    b.mirror_x(main_rod, "main_rod_l");

    // The front: buffer beam, cowcatcher or buffers, lamp.
    let beam = b.cuboid(
        "buffer_beam",
        Mat::Accent,
        [-w / 2.0, 0.9 * rd, zf - 1.0],
        [w / 2.0, 0.9 * rd + 3.0, zf + 0.8],
    );
    if b.chance(0.5) {
        let cm = b.pick(&[Mat::Dark, Mat::Metal, Mat::Accent]);
        b.prism(
            "cowcatcher",
            cm,
            Axis::X,
            vec![[zf, 0.6], [z1, 0.6], [zf, 0.9 * rd]],
            -w / 2.0 + 2.0,
            w / 2.0 - 2.0,
        );
        b.cylinder(
            "headlamp",
            Mat::Dark,
            Axis::Z,
            [0.0, yb + rbr + 2.0, zf - 1.5],
            2.2,
            3.0,
        );
        b.knob(
            "headlamp_lens",
            HEADLIGHT,
            smokebox,
            Face::Front,
            [0.0, yb + rbr + 2.0],
            1.6,
            0.4,
        );
    } else {
        buffers(b, beam, Face::Front, w / 2.0 - 4.0, 0.9 * rd + 1.5, false);
        light_pair(
            b,
            "lamp",
            HEADLIGHT,
            beam,
            Face::Front,
            [2.0, 4.5],
            [0.9 * rd + 3.1, 0.9 * rd + 5.3],
            true,
        );
    }

    // The tender.
    if tender {
        let t1 = zl0 - 1.0;
        let t0 = t1 - tender_len;
        let rt = b.r(3.5, 4.5);
        let tb = 2.0 * rt + 1.5;
        b.cuboid(
            "tender_frame",
            Mat::Dark,
            [-(w / 2.0 - 3.0), 0.7 * rt, t0 + 1.0],
            [w / 2.0 - 3.0, tb, t1 - 1.0],
        );
        let t_top = yb + rbr + b.r(0.5, 2.5);
        let body = b.cuboid(
            "tender",
            cab_mat,
            [-w / 2.0 + 0.5, tb, t0],
            [w / 2.0 - 0.5, t_top, t1],
        );
        b.prism(
            "coal",
            Mat::Dark,
            Axis::X,
            vec![
                [t0 + 3.0, t_top],
                [t1 - 2.0, t_top],
                [t1 - 5.0, t_top + 3.0],
                [t0 + 8.0, t_top + 3.5],
            ],
            -w / 2.0 + 2.0,
            w / 2.0 - 2.0,
        );
        if n_drive < 3 && b.chance(0.6) {
            let lm = b.pick(&[Mat::Accent, Mat::Light, Mat::Second]);
            let h = t_top - tb;
            side_panels(
                b,
                "tender_lining",
                lm,
                body,
                [t0 + 2.0, tb + 0.2 * h, t1 - 2.0, t_top - 0.2 * h],
                1.0,
                0.3,
            );
        }
        let n = if n_drive < 3 { b.int(2, 3) } else { 2 };
        let span = tender_len - 2.0 * rt - 4.0;
        for k in 0..n {
            let z = t0 + rt + 2.0 + span * k as f64 / (n as f64 - 1.0);
            let wr = b.cylinder(
                &format!("tender_wheel_{k}r"),
                Mat::Dark,
                Axis::X,
                [track, rt, z],
                rt,
                ww,
            );
            b.mirror_x(wr, &format!("tender_wheel_{k}l"));
        }
    }
}

fn modern(b: &mut Builder) {
    let len = b.r(90.0, 100.0);
    let w = b.r(19.0, 23.0);
    let h = b.r(27.0, 34.0);
    let rw = b.r(3.5, 4.5);
    let y_f = 2.0 * rw + b.r(2.5, 4.5);
    let (z0, z1) = (-len / 2.0, len / 2.0);
    let electric = b.chance(0.5);
    let double = b.chance(0.6);
    let sleek = b.chance(0.3);
    let r_top = b.r(1.5, 3.5);
    let y_nose = y_f + (h - y_f) * if sleek { b.r(0.2, 0.3) } else { b.r(0.35, 0.5) };
    let ws = if sleek {
        b.r(12.0, 20.0)
    } else {
        b.r(2.0, 7.0)
    };

    // The body: a cab nose at the front, and at the back too on double-cab engines.
    let mut p = vec![[z0, y_f], [z1, y_f], [z1, y_nose]];
    p.extend(arc([z1 - ws - r_top, h - r_top], r_top, 0.0, 90.0, 4));
    if double {
        p.extend(arc([z0 + ws + r_top, h - r_top], r_top, 90.0, 180.0, 4));
        p.push([z0, y_nose]);
    } else {
        p.push([z0 + 1.0, h]);
        p.push([z0, h - 1.0]);
    }
    let body = b.prism("body", Mat::Main, Axis::X, p, -w / 2.0, w / 2.0);
    let roof_mat = b.pick(&[Mat::Main, Mat::Light, Mat::Second, Mat::Metal]);
    let roof_len_lo = if double { z0 + ws + r_top } else { z0 + 1.0 };
    let roof_len_hi = z1 - ws - r_top;
    let dome_h = b.r(1.2, 2.5);
    b.elliptic_cylinder(
        "roof",
        roof_mat,
        Axis::Z,
        [0.0, h, 0.5 * (roof_len_lo + roof_len_hi)],
        [w / 2.0 - 0.3, dome_h],
        roof_len_hi - roof_len_lo,
    );

    // Windshields on the noses.
    let front_ws = plate([z1, y_nose], [z1 - ws, h - r_top], 0.0, 0.5, -1.0);
    b.prism(
        "windshield",
        Mat::Glass,
        Axis::X,
        front_ws,
        -w / 2.0 + 1.5,
        w / 2.0 - 1.5,
    );
    if double {
        let back_ws = plate([z0, y_nose], [z0 + ws, h - r_top], 0.0, 0.5, 1.0);
        b.prism(
            "windshield_back",
            Mat::Glass,
            Axis::X,
            back_ws,
            -w / 2.0 + 1.5,
            w / 2.0 - 1.5,
        );
    }
    // Lights, plate and couplers on the nose.
    let ly = y_f + 0.35 * (y_nose - y_f);
    let lw = b.r(2.0, 3.5);
    let round = b.chance(0.5);
    light_pair(
        b,
        "headlight",
        HEADLIGHT,
        body,
        Face::Front,
        [w / 2.0 - 1.5 - lw, w / 2.0 - 1.5],
        [ly, ly + lw.min(y_nose - ly - 0.5)],
        round,
    );
    light_pair(
        b,
        "taillight",
        if double { HEADLIGHT } else { TAILLIGHT },
        body,
        Face::Back,
        [w / 2.0 - 1.5 - lw, w / 2.0 - 1.5],
        [ly, ly + lw.min(y_nose - ly - 0.5)],
        round,
    );
    if b.chance(0.5) {
        b.panel(
            "number_plate",
            Mat::Light,
            body,
            Face::Front,
            [-3.0, ly, 3.0, ly + 2.0],
            0.3,
            0.3,
        );
    }
    let coupler = b.chance(0.5);
    let beam = b.cuboid(
        "buffer_beam",
        Mat::Dark,
        [-w / 2.0 + 0.5, y_f - 2.5, z0 - 0.5],
        [w / 2.0 - 0.5, y_f, z1 + 0.5],
    );
    buffers(b, beam, Face::Front, w / 2.0 - 3.5, y_f - 1.2, coupler);
    buffers(b, beam, Face::Back, w / 2.0 - 3.5, y_f - 1.2, coupler);

    // Sides: cab windows, doors, grilles, stripes.
    let wy0 = y_nose + 0.5;
    let wy1 = h - r_top - b.r(1.0, 2.0);
    let cab_ends: Vec<f64> = if double { vec![1.0, -1.0] } else { vec![1.0] };
    let door_mat = b.pick(&[Mat::Second, Mat::Dark, Mat::Light]);
    for (k, &s) in cab_ends.iter().enumerate() {
        let (ze, zs) = if s > 0.0 {
            (z1 - ws - 1.0, z1 - ws - b.r(6.0, 9.0))
        } else {
            (z0 + ws + b.r(6.0, 9.0), z0 + ws + 1.0)
        };
        let (a, c) = (zs.min(ze), zs.max(ze));
        let lean = if s > 0.0 {
            [0.0, ws.min(3.0) * 0.5]
        } else {
            [ws.min(3.0) * 0.5, 0.0]
        };
        both_sides(
            b,
            &format!("cab_window_{k}"),
            Mat::Glass,
            body,
            Profile::Polygon(vec![
                [a, wy0],
                [c + lean[1], wy0],
                [c, wy1],
                [a + lean[0], wy1],
            ]),
            0.4,
        );
        let dz = if s > 0.0 { a - 5.5 } else { c + 1.0 };
        side_panels(
            b,
            &format!("door_{k}"),
            door_mat,
            body,
            [dz, y_f + 1.0, dz + 4.5, wy1],
            0.6,
            0.3,
        );
    }
    let n_grilles = b.int(2, 3);
    let g0 = if double { z0 + ws + 15.0 } else { z0 + 3.0 };
    let g1 = z1 - ws - 16.0;
    let gm = b.pick(&[Mat::Dark, Mat::Metal, Mat::Second]);
    let gy0 = y_f + (h - y_f) * b.r(0.45, 0.55);
    let step = (g1 - g0) / n_grilles as f64;
    if step > 4.0 {
        for k in 0..n_grilles {
            let a = g0 + step * k as f64 + 1.0;
            side_panels(
                b,
                &format!("grille_{k}"),
                gm,
                body,
                [a, gy0, a + step - 2.0, wy1],
                0.4,
                0.3,
            );
        }
    }
    if b.chance(0.6) {
        let sh = b.r(1.5, 3.5);
        let sy = y_f + b.r(1.5, 4.0);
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

    // Roof: a pantograph, or fans and an exhaust.
    if electric {
        let pz = if double {
            z0 + 0.3 * len
        } else {
            z1 - 0.35 * len
        };
        b.cuboid(
            "pantograph_base",
            Mat::Dark,
            [-3.5, h + 0.5, pz - 3.0],
            [3.5, h + 1.8, pz + 3.0],
        );
        let ph = b.r(6.0, 9.0);
        let elbow = [pz - b.r(5.0, 8.0), h + 1.8 + 0.55 * ph];
        let pm = b.pick(&[Mat::Metal, Mat::Dark]);
        b.prism(
            "pantograph_arm_lower",
            pm,
            Axis::X,
            bar([pz + 1.5, h + 1.8], elbow, 0.8),
            -3.0,
            3.0,
        );
        b.prism(
            "pantograph_arm_upper",
            pm,
            Axis::X,
            bar(elbow, [pz + 1.0, h + 1.8 + ph], 0.8),
            -2.5,
            2.5,
        );
        b.cuboid(
            "pantograph_head",
            pm,
            [-6.0, h + 1.8 + ph, pz],
            [6.0, h + 2.6 + ph, pz + 2.0],
        );
    } else {
        let n = b.int(2, 3);
        let fm = b.pick(&[Mat::Dark, Mat::Metal]);
        for k in 0..n {
            let z = roof_len_lo + (roof_len_hi - roof_len_lo) * (k as f64 + 1.0) / (n as f64 + 1.0);
            b.cylinder(
                &format!("roof_fan_{k}"),
                fm,
                Axis::Y,
                [0.0, h + 1.0, z],
                0.18 * w,
                2.4,
            );
        }
        b.cuboid(
            "exhaust",
            Mat::Dark,
            [-1.2, h + 1.0, roof_len_lo + 4.0],
            [1.2, h + 3.5, roof_len_lo + 7.0],
        );
    }

    // Bogies and a tank between them.
    let nb = if b.chance(0.25) { 3 } else { 2 };
    let bz = len * b.r(0.28, 0.33);
    let track = w / 2.0 - 4.0;
    for (k, z) in [bz, -bz].into_iter().enumerate() {
        bogie(b, k, z, nb, rw, track, 2.0, y_f - 1.0);
    }
    let pitch = 2.0 * rw + 1.5;
    let gap = bz - 0.5 * pitch * (nb as f64 - 1.0) - rw - 2.5;
    if gap > 4.0 {
        let tm = b.pick(&[Mat::Dark, Mat::Second, Mat::Metal]);
        b.rounded(
            if electric { "transformer" } else { "fuel_tank" },
            tm,
            Axis::Z,
            [-w / 2.0 + 3.0, 1.2 * rw, -gap],
            [w / 2.0 - 3.0, y_f - 2.5, gap],
            1.5,
        );
    }
}

// ---------------------------------------------------------------------------------------
// Trams.

/// A tram: a modern low-floor car (rounded noses at both ends, a skirt over small
/// wheels, wide windows between sliding doors, a pantograph, a destination sign, a
/// two-tone band, articulation joints) or a vintage streetcar (a box body on visible
/// bogies, a clerestory roof, a cream window band, a trolley pole or a pantograph, a
/// dash lamp, a lifeguard).
fn tram(b: &mut Builder) {
    distinct_colours(b);
    let len = b.r(92.0, 100.0);
    let w = b.r(20.0, 25.0);
    let (z0, z1) = (-len / 2.0, len / 2.0);
    let vintage = b.chance(0.4);
    let rw = b.r(3.0, 4.2);
    let y_f = if vintage {
        2.0 * rw + b.r(2.0, 3.5)
    } else {
        b.r(3.0, 4.5)
    };
    let h = if vintage {
        b.r(30.0, 36.0)
    } else {
        b.r(30.0, 35.0)
    };
    let hw = w / 2.0;

    // The body.
    let body = if vintage {
        let bw = b.r(1.0, 3.0);
        b.rounded(
            "body",
            Mat::Main,
            Axis::Y,
            [-hw, y_f, z0],
            [hw, h - 3.5, z1],
            bw,
        )
    } else {
        let y_nose = y_f + (h - y_f) * b.r(0.3, 0.4);
        let ws = b.r(2.0, 6.0);
        let rt = b.r(2.0, 4.0);
        let mut p = vec![
            [z0 + 1.0, y_f],
            [z1 - 1.0, y_f],
            [z1, y_f + 1.0],
            [z1, y_nose],
        ];
        p.extend(arc([z1 - ws - rt, h - rt], rt, 0.0, 90.0, 4));
        p.extend(arc([z0 + ws + rt, h - rt], rt, 90.0, 180.0, 4));
        p.push([z0, y_nose]);
        p.push([z0, y_f + 1.0]);
        let body = b.prism("body", Mat::Main, Axis::X, p, -hw, hw);
        for (name, a, c, s) in [
            ("windshield", [z1, y_nose], [z1 - ws, h - rt], -1.0),
            ("windshield_back", [z0, y_nose], [z0 + ws, h - rt], 1.0),
        ] {
            b.prism(
                name,
                Mat::Glass,
                Axis::X,
                plate(a, c, 0.0, 0.5, s),
                -hw + 1.2,
                hw - 1.2,
            );
        }
        body
    };
    let top = b.bounds(body).1[1];

    // Window band, doors, windows.
    let wy0 = y_f + (top - y_f) * b.r(0.38, 0.46);
    let wy1 = top - b.r(2.0, 3.5);
    let band_host = if vintage && b.chance(0.7) {
        let bm = b.pick(&[Mat::Light, Mat::White, Mat::Second]);
        let band = b.cuboid(
            "window_band",
            bm,
            [-hw - 0.3, wy0 - 1.5, z0 + 2.0],
            [hw + 0.3, wy1 + 1.0, z1 - 2.0],
        );
        Some(band)
    } else {
        None
    };
    let host = band_host.unwrap_or(body);
    let n_doors = if vintage { 2 } else { b.int(2, 3) };
    let dw = b.r(6.0, 8.0);
    let margin = if vintage { 3.0 } else { 10.0 };
    let mut doors = Vec::new();
    for k in 0..n_doors {
        let c =
            z0 + margin + dw / 2.0 + (len - 2.0 * margin - dw) * k as f64 / (n_doors as f64 - 1.0);
        doors.push([c - dw / 2.0, c + dw / 2.0]);
    }
    let both_doors = !vintage && b.chance(0.5);
    let dm = b.pick(&[Mat::Dark, Mat::Second, Mat::Metal]);
    let door_face = if b.chance(0.8) {
        Face::Left
    } else {
        Face::Right
    };
    for (k, d) in doors.iter().enumerate() {
        for face in [Face::Right, Face::Left] {
            if face != door_face && !both_doors {
                continue;
            }
            let side = if face == Face::Right { "r" } else { "l" };
            let f = b.panel(
                &format!("door_{k}{side}"),
                dm,
                host,
                face,
                [d[0], y_f + 0.5, d[1], wy1],
                0.4,
                0.3,
            );
            let mid = 0.5 * (d[0] + d[1]);
            for (j, (p, q)) in [(d[0] + 0.5, mid - 0.25), (mid + 0.25, d[1] - 0.5)]
                .into_iter()
                .enumerate()
            {
                b.panel(
                    &format!("door_{k}{side}_glass_{j}"),
                    Mat::Glass,
                    f,
                    face,
                    [p, y_f + 3.0, q, wy1 - 0.6],
                    0.3,
                    0.2,
                );
            }
        }
    }
    // Windows between the doors (and in front of the first, behind the last).
    let pw = b.r(0.8, 1.6);
    let wr = if vintage {
        b.r(0.8, 1.5)
    } else {
        b.r(0.3, 1.0)
    };
    let win_w = b.r(6.0, 9.0);
    let mut edges = vec![z0 + if vintage { 2.5 } else { 6.0 }];
    for d in &doors {
        edges.push(d[0]);
        edges.push(d[1]);
    }
    edges.push(z1 - if vintage { 2.5 } else { 6.0 });
    let mut n_win = 0;
    for seg in edges.chunks(2) {
        let (a, c) = (seg[0] + pw, seg[1] - pw);
        if c - a < 3.0 {
            continue;
        }
        let n = ((c - a + pw) / (win_w + pw)).round().max(1.0) as usize;
        let step = (c - a + pw) / n as f64;
        for k in 0..n {
            let p = a + step * k as f64;
            for face in [Face::Right, Face::Left] {
                let side = if face == Face::Right { "r" } else { "l" };
                let blocked = (face == door_face || both_doors)
                    && doors.iter().any(|d| p + step - pw > d[0] && p < d[1]);
                if blocked {
                    continue;
                }
                b.panel(
                    &format!("window_{n_win}{side}"),
                    Mat::Glass,
                    host,
                    face,
                    [p, wy0, p + step - pw, wy1],
                    wr,
                    0.3,
                );
            }
            n_win += 1;
        }
    }
    // Ends: lights, sign, lifeguard or skirt band.
    let sign_h = b.r(2.0, 3.0);
    let end_y = y_f + 0.25 * (wy0 - y_f);
    for (face, end) in [(Face::Front, "f"), (Face::Back, "b")] {
        let lm = if face == Face::Front {
            HEADLIGHT
        } else {
            TAILLIGHT
        };
        light_pair(
            b,
            &format!("light_{end}"),
            lm,
            body,
            face,
            [hw - 4.0, hw - 1.5],
            [end_y, end_y + 2.0],
            vintage,
        );
        if vintage {
            b.panel(
                &format!("end_window_{end}"),
                Mat::Glass,
                body,
                face,
                [-hw + 2.0, wy0, hw - 2.0, wy1],
                1.0,
                0.4,
            );
        }
        let s = b.panel(
            &format!("sign_{end}"),
            Mat::Dark,
            body,
            face,
            [-hw + 4.0, top - sign_h - 0.8, hw - 4.0, top - 0.8],
            0.3,
            0.6,
        );
        b.panel(
            &format!("sign_text_{end}"),
            AMBER,
            s,
            face,
            [-hw + 5.5, top - sign_h - 0.3, hw - 9.0, top - 1.3],
            0.2,
            0.3,
        );
    }
    if !vintage && b.chance(0.5) {
        let sm = b.pick(&[Mat::Second, Mat::Accent, Mat::Dark]);
        let band_h = b.r(2.5, 4.5);
        side_panels(
            b,
            "skirt_band",
            sm,
            body,
            [z0 + 2.0, y_f + 0.3, z1 - 2.0, y_f + band_h],
            0.0,
            0.2,
        );
    }
    if !vintage && b.chance(0.6) {
        let n = b.int(1, 2);
        for k in 0..n {
            let z = z0 + len * (k as f64 + 1.0) / (n as f64 + 1.0);
            side_panels(
                b,
                &format!("joint_{k}"),
                Mat::Dark,
                body,
                [z - 0.8, y_f, z + 0.8, top - 1.0],
                0.0,
                0.5,
            );
        }
    }

    // Roof.
    if vintage {
        let cm = b.pick(&[Mat::Second, Mat::Dark, Mat::Light]);
        b.rounded(
            "roof",
            cm,
            Axis::Z,
            [-hw - 0.5, h - 3.5, z0 - 0.5],
            [hw + 0.5, h - 2.0, z1 + 0.5],
            0.8,
        );
        b.rounded(
            "clerestory",
            cm,
            Axis::Z,
            [-0.35 * w, h - 2.0, z0 + 6.0],
            [0.35 * w, h, z1 - 6.0],
            0.6,
        );
    } else if b.chance(0.5) {
        let em = b.pick(&[Mat::Light, Mat::Metal, Mat::Second]);
        let l = len * b.r(0.15, 0.3);
        b.rounded(
            "roof_box",
            em,
            Axis::X,
            [-hw + 3.0, top - 0.5, -l / 2.0 - len * 0.2],
            [hw - 3.0, top + 2.5, l / 2.0 - len * 0.2],
            0.8,
        );
    }
    let roof_y = if vintage { h } else { top };
    if vintage && b.chance(0.6) {
        // A trolley pole raised to the wire.
        let pz = z0 + 10.0;
        b.cuboid(
            "pole_base",
            Mat::Dark,
            [-1.5, roof_y, pz - 1.5],
            [1.5, roof_y + 1.5, pz + 1.5],
        );
        b.prism(
            "trolley_pole",
            Mat::Dark,
            Axis::X,
            bar([pz, roof_y + 1.2], [pz + 0.45 * len, roof_y + 14.0], 0.9),
            -0.5,
            0.5,
        );
    } else {
        let ph = b.r(6.0, 9.0);
        let pz = b.r(-0.1, 0.1) * len;
        b.cuboid(
            "pantograph_base",
            Mat::Dark,
            [-3.0, roof_y, pz - 3.0],
            [3.0, roof_y + 1.2, pz + 3.0],
        );
        let elbow = [pz - b.r(4.0, 7.0), roof_y + 1.2 + 0.55 * ph];
        b.prism(
            "pantograph_arm_lower",
            Mat::Dark,
            Axis::X,
            bar([pz + 1.5, roof_y + 1.2], elbow, 0.8),
            -2.5,
            2.5,
        );
        b.prism(
            "pantograph_arm_upper",
            Mat::Dark,
            Axis::X,
            bar(elbow, [pz + 1.0, roof_y + 1.2 + ph], 0.8),
            -2.0,
            2.0,
        );
        b.cuboid(
            "pantograph_head",
            Mat::Dark,
            [-5.5, roof_y + 1.2 + ph, pz],
            [5.5, roof_y + 2.0 + ph, pz + 1.8],
        );
    }

    // Running gear.
    let track = hw - 4.0;
    let bz = len * b.r(0.28, 0.34);
    if vintage {
        for (k, z) in [bz, -bz].into_iter().enumerate() {
            bogie(b, k, z, 2, rw, track, 2.0, y_f - 0.5);
        }
        if b.chance(0.6) {
            for (face, end, z) in [(Face::Front, "f", z1), (Face::Back, "b", z0)] {
                let s = if face == Face::Front { 1.0 } else { -1.0 };
                b.cuboid(
                    &format!("lifeguard_{end}"),
                    Mat::Dark,
                    [-hw + 2.0, 1.2, z.min(z + s * 2.5)],
                    [hw - 2.0, 2.6, z.max(z + s * 2.5)],
                );
            }
        }
    } else {
        for (k, z) in [bz, 0.0, -bz].into_iter().enumerate() {
            for (sx, side) in [(1.0, "r"), (-1.0, "l")] {
                b.cylinder(
                    &format!("wheel_{k}{side}"),
                    Mat::Dark,
                    Axis::X,
                    [sx * track, rw, z],
                    rw,
                    2.0,
                );
            }
        }
    }
}

// ---------------------------------------------------------------------------------------
// Wagons.

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum WagonKind {
    Box,
    Tank,
    Open,
    Container,
    Logs,
}

/// A freight wagon on two bogies with buffers or couplers at both ends: a boxcar
/// (sliding doors, ribs, a label, a curved roof), a tank car (a cylinder with rounded
/// ends, a dome, straps, a stripe), an open wagon (walls round a heap of coal, gravel or
/// sand seen from above, hopper chutes), a flat wagon with one or two containers, or
/// with stacked logs between stakes.
fn wagon(b: &mut Builder) {
    distinct_colours(b);
    use WagonKind::*;
    let kind = b.pick(&[Box, Box, Tank, Open, Container, Logs]);
    let len = b.r(88.0, 100.0);
    let w = b.r(20.0, 24.0);
    let hw = w / 2.0;
    let rw = b.r(3.5, 4.5);
    let y_f = 2.0 * rw + b.r(2.5, 4.0);
    let (z0, z1) = (-len / 2.0, len / 2.0);
    let deck_mat = b.pick(&[Mat::Dark, Mat::Dark, Mat::Second]);
    let deck = b.cuboid("underframe", deck_mat, [-hw, y_f - 2.5, z0], [hw, y_f, z1]);
    let coupler = b.chance(0.45);
    buffers(b, deck, Face::Front, hw - 3.5, y_f - 1.3, coupler);
    buffers(b, deck, Face::Back, hw - 3.5, y_f - 1.3, coupler);
    let track = hw - 4.0;
    let bz = len * b.r(0.3, 0.36);
    for (k, z) in [bz, -bz].into_iter().enumerate() {
        bogie(b, k, z, 2, rw, track, 2.0, y_f - 2.5);
    }

    match kind {
        Box => {
            let h = y_f + b.r(24.0, 32.0);
            let bm = b.pick(&[Mat::Main, Mat::Wood, Mat::Second, Mat::WoodDark]);
            let body = b.cuboid("body", bm, [-hw, y_f, z0 + 0.5], [hw, h, z1 - 0.5]);
            let rm = b.pick(&[Mat::Metal, Mat::Light, Mat::Dark]);
            let roof_rise = b.r(1.0, 2.0);
            b.elliptic_cylinder(
                "roof",
                rm,
                Axis::Z,
                [0.0, h, 0.0],
                [hw + 0.2, roof_rise],
                len - 2.0,
            );
            let dl = len * b.r(0.14, 0.2);
            let dm = b.pick(&[Mat::Second, Mat::Dark, Mat::Metal]);
            let door_r = b.panel(
                "door_r",
                dm,
                body,
                Face::Right,
                [-dl / 2.0, y_f + 0.5, dl / 2.0, h - 1.0],
                0.0,
                0.4,
            );
            let door_l = b.mirror_x(door_r, "door_l");
            for (face, side, d) in [(Face::Right, "r", door_r), (Face::Left, "l", door_l)] {
                b.panel(
                    &format!("door_handle_{side}"),
                    Mat::Metal,
                    d,
                    face,
                    [
                        dl / 2.0 - 2.0,
                        y_f + 0.35 * (h - y_f),
                        dl / 2.0 - 1.2,
                        y_f + 0.65 * (h - y_f),
                    ],
                    0.2,
                    0.3,
                );
            }
            let n = b.int(0, 3);
            let rib = b.pick(&[Mat::Dark, Mat::Second]);
            for k in 0..n {
                let f = (k as f64 + 1.0) / (n as f64 + 1.0);
                let z = dl / 2.0 + 2.0 + f * (z1 - 2.0 - dl / 2.0 - 2.0);
                for (sz, end) in [(1.0, "f"), (-1.0, "b")] {
                    side_panels(
                        b,
                        &format!("rib_{k}{end}"),
                        rib,
                        body,
                        [sz * z - 0.5, y_f + 0.5, sz * z + 0.5, h - 0.5],
                        0.0,
                        0.3,
                    );
                }
            }
            if b.chance(0.5) {
                let lm = b.pick(&[Mat::White, Mat::Light, Mat::Accent]);
                let lz = z0 + b.r(6.0, 10.0);
                let label_l = b.r(8.0, 14.0);
                side_panels(
                    b,
                    "label",
                    lm,
                    body,
                    [lz, h - 9.0, lz + label_l, h - 4.0],
                    0.5,
                    0.3,
                );
            }
        }
        Tank => {
            let rt = hw * b.r(0.85, 0.95);
            let cy = y_f + rt + 0.5;
            let tl = len - 2.0 * b.r(3.0, 5.0);
            let tm = b.pick(&[Mat::Main, Mat::Dark, Mat::Light, Mat::Metal]);
            let tank = b.cylinder("tank", tm, Axis::Z, [0.0, cy, 0.0], rt, tl - 4.0);
            for (k, s) in [1.0, -1.0].into_iter().enumerate() {
                let name = if k == 0 { "tank_end_f" } else { "tank_end_b" };
                b.ellipsoid(name, tm, [0.0, cy, s * (tl / 2.0 - 2.0)], [rt, rt, 3.0]);
            }
            let dome_r = b.r(2.5, 3.5);
            b.cylinder("dome", tm, Axis::Y, [0.0, cy + rt + 0.8, 0.0], dome_r, 2.5);
            let sm = Mat::Dark;
            for (k, s) in [1.0, -1.0].into_iter().enumerate() {
                b.cylinder(
                    &format!("strap_{k}"),
                    sm,
                    Axis::Z,
                    [0.0, cy, s * tl * 0.3],
                    rt + 0.25,
                    0.9,
                );
            }
            if b.chance(0.6) {
                let stm = b.pick(&[Mat::Accent, Mat::White, Mat::Second]);
                side_panels(
                    b,
                    "stripe",
                    stm,
                    tank,
                    [-tl * 0.28, cy - 1.2, tl * 0.28, cy + 1.2],
                    0.0,
                    0.3,
                );
            }
            // The walkway on the underframe at the ends.
            let lm = b.pick(&[Mat::Dark, Mat::Metal]);
            for (k, z) in [z1 - 1.5, z0 + 1.5].into_iter().enumerate() {
                b.cuboid(
                    &format!("end_platform_{k}"),
                    lm,
                    [-hw + 1.0, y_f, z - 1.0],
                    [hw - 1.0, y_f + 4.0, z + 1.0],
                );
            }
        }
        Open => {
            let h = y_f + b.r(12.0, 20.0);
            let wm = b.pick(&[Mat::Main, Mat::Second, Mat::Wood, Mat::Metal]);
            let wt = 1.2;
            let wall = b.cuboid("wall_r", wm, [hw - wt, y_f, z0 + 0.5], [hw, h, z1 - 0.5]);
            b.mirror_x(wall, "wall_l");
            let front = b.cuboid(
                "wall_f",
                wm,
                [-hw + wt, y_f, z1 - 0.5 - wt],
                [hw - wt, h, z1 - 0.5],
            );
            b.mirror(front, "wall_b", Axis::Z, 0.0);
            let load = b.pick(&[Mat::Dark, Mat::Metal, Mat::Wood, Mat::Dark]);
            let heap_h = b.r(3.0, 6.0);
            b.ellipsoid(
                "load",
                load,
                [0.0, h - 1.0, 0.0],
                [hw - wt - 0.2, heap_h, len / 2.0 - 3.0],
            );
            let n = b.int(2, 4);
            let rib = b.pick(&[Mat::Dark, Mat::Second]);
            for k in 0..n {
                let z = z0 + len * (k as f64 + 1.0) / (n as f64 + 1.0);
                side_panels(
                    b,
                    &format!("rib_{k}"),
                    rib,
                    wall,
                    [z - 0.6, y_f, z + 0.6, h],
                    0.0,
                    0.3,
                );
            }
            if b.chance(0.5) {
                // Hopper chutes under the floor between the bogies.
                let chutes = b.int(1, 2);
                let span = 2.0 * (bz - rw - 5.0);
                let cl = span / chutes as f64;
                for k in 0..chutes {
                    let c = -span / 2.0 + cl * (k as f64 + 0.5);
                    b.prism(
                        &format!("chute_{k}"),
                        wm,
                        Axis::X,
                        vec![
                            [c - cl / 2.0 + 0.5, y_f - 2.5],
                            [c + cl / 2.0 - 0.5, y_f - 2.5],
                            [c + 1.5, 2.5],
                            [c - 1.5, 2.5],
                        ],
                        -hw + 2.0,
                        hw - 2.0,
                    );
                }
            }
        }
        Container => {
            let two = b.chance(0.5);
            let ch = b.r(22.0, 26.0);
            let mats = [
                b.pick(&[Mat::Main, Mat::Accent, Mat::Second]),
                b.pick(&[Mat::Accent, Mat::Second, Mat::Metal, Mat::Main]),
            ];
            let boxes: Vec<(f64, f64)> = if two {
                let l = (len - 3.0) / 2.0;
                vec![(z1 - 0.5 - l, z1 - 0.5), (z0 + 0.5, z0 + 0.5 + l)]
            } else {
                vec![(z0 + 1.5, z1 - 1.5)]
            };
            for (k, &(a, c)) in boxes.iter().enumerate() {
                let m = mats[k];
                let cont = b.cuboid(
                    &format!("container_{k}"),
                    m,
                    [-hw + 0.5, y_f, a],
                    [hw - 0.5, y_f + ch, c],
                );
                let n = b.int(2, 4);
                for j in 0..n {
                    let z = a + (c - a) * (j as f64 + 1.0) / (n as f64 + 1.0);
                    side_panels(
                        b,
                        &format!("container_{k}_rib_{j}"),
                        Mat::Dark,
                        cont,
                        [z - 0.5, y_f + 0.8, z + 0.5, y_f + ch - 0.8],
                        0.0,
                        0.3,
                    );
                }
                let end = if k == 0 && !two {
                    Face::Back
                } else if k == 0 {
                    Face::Front
                } else {
                    Face::Back
                };
                b.panel(
                    &format!("container_{k}_door_seam"),
                    Mat::Dark,
                    cont,
                    end,
                    [-0.4, y_f + 0.8, 0.4, y_f + ch - 0.8],
                    0.0,
                    0.3,
                );
                if b.chance(0.4) {
                    let lm = b.pick(&[Mat::White, Mat::Light]);
                    side_panels(
                        b,
                        &format!("container_{k}_logo"),
                        lm,
                        cont,
                        [
                            a + 3.0,
                            y_f + ch - 7.0,
                            a + 3.0 + 0.35 * (c - a),
                            y_f + ch - 3.0,
                        ],
                        0.3,
                        0.3,
                    );
                }
            }
        }
        Logs => {
            let lr = b.r(2.6, 3.6);
            let rows = b.int(2, 3);
            let ll = len - b.r(4.0, 10.0);
            let mut k = 0;
            for row in 0..rows {
                let n = ((w - 2.0) / (2.0 * lr)).floor() as usize - row;
                if n == 0 {
                    break;
                }
                let y = y_f + lr + row as f64 * 1.7 * lr;
                let x0 = -(n as f64 - 1.0) * lr;
                for j in 0..n {
                    let x = x0 + 2.0 * lr * j as f64;
                    let log = b.cylinder(
                        &format!("log_{k}"),
                        Mat::Wood,
                        Axis::Z,
                        [x, y, 0.0],
                        lr * 0.97,
                        ll,
                    );
                    for face in [Face::Front, Face::Back] {
                        let e = if face == Face::Front { "f" } else { "b" };
                        b.knob(
                            &format!("log_{k}_end_{e}"),
                            Mat::WoodDark,
                            log,
                            face,
                            [x, y],
                            0.6 * lr,
                            0.3,
                        );
                    }
                    k += 1;
                }
            }
            let sh = y_f + rows as f64 * 1.7 * lr + 1.0;
            let n = b.int(2, 4);
            for j in 0..n {
                let z = z0 + 3.0 + (len - 6.0) * j as f64 / (n as f64 - 1.0);
                let s = b.cuboid(
                    &format!("stake_{j}r"),
                    Mat::Dark,
                    [hw - 1.0, y_f, z - 0.7],
                    [hw, sh, z + 0.7],
                );
                b.mirror_x(s, &format!("stake_{j}l"));
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use crate::categories::category;

    /// Every object of the vehicle, cycle and train grammars stays under 60 parts, with
    /// every part a valid solid.
    #[test]
    fn objects_stay_small_and_valid() {
        for name in [
            "car",
            "van",
            "pickup",
            "truck",
            "bus",
            "tractor",
            "bicycle",
            "motorbike",
            "scooter",
            "locomotive",
            "tram",
            "wagon",
        ] {
            let cat = category(name).expect(name);
            let mut most = 0;
            for seed in 0..300 {
                let o = cat.object(seed);
                most = most.max(o.parts.len());
                for p in &o.parts {
                    let (lo, hi) = p.solid.bounds();
                    for k in 0..3 {
                        assert!(
                            lo[k].is_finite() && hi[k].is_finite() && hi[k] > lo[k],
                            "{name} #{seed}: {} has bounds {lo:?} {hi:?}",
                            p.name
                        );
                    }
                }
                let (lo, hi) = o.bounds();
                assert!(lo[1] > -0.5, "{name} #{seed}: below the ground");
                assert!(
                    (lo[0] + hi[0]).abs() < 0.25 * (hi[0] - lo[0]),
                    "{name} #{seed}: not centred on x: {} {}",
                    lo[0],
                    hi[0]
                );
                assert!(
                    (lo[2] + hi[2]).abs() < 0.2 * (hi[2] - lo[2]),
                    "{name} #{seed}: not centred on z: {} {}",
                    lo[2],
                    hi[2]
                );
            }
            assert!(most <= 60, "{name}: {most} parts");
        }
    }
}
