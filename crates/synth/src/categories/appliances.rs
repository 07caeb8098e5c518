//! Appliances: fridges, stoves and washing machines, white boxes whose doors, handles,
//! knobs, burners and windows are thin details on their faces.

use crate::object::{Builder, Face};
use crate::palette::{Mat, Theme};
use crate::solid::{Axis, Profile};

use super::Category;

pub(super) const CATEGORIES: &[Category] = &[
    Category::new("fridge", "appliances", Theme::Appliance, fridge),
    Category::new("stove", "appliances", Theme::Appliance, stove),
    Category::new("washer", "appliances", Theme::Appliance, washer),
];

/// Four small feet under a box of half extents `hx`, `hz`, `h` high, `s` across.
fn feet(b: &mut Builder, hx: f64, hz: f64, h: f64, s: f64, mat: Mat, round: bool) {
    for (sx, sz, name) in [
        (-1.0, 1.0, "foot_fl"),
        (1.0, 1.0, "foot_fr"),
        (-1.0, -1.0, "foot_bl"),
        (1.0, -1.0, "foot_br"),
    ] {
        let (x, z) = (sx * (hx - s), sz * (hz - s));
        if round {
            b.cylinder(name, mat, Axis::Y, [x, h / 2.0, z], s / 2.0, h);
        } else {
            b.cuboid(
                name,
                mat,
                [x - s / 2.0, 0.0, z - s / 2.0],
                [x + s / 2.0, h, z + s / 2.0],
            );
        }
    }
}

/// A dial on face `face` of part `on`: a knob `t` deep with a pointer line on its face.
#[allow(clippy::too_many_arguments)]
fn dial(
    b: &mut Builder,
    name: &str,
    mat: Mat,
    pointer: Mat,
    on: usize,
    c: [f64; 2],
    r: f64,
    t: f64,
) -> usize {
    let k = b.knob(name, mat, on, Face::Front, c, r, t);
    if r > 1.2 {
        b.panel(
            &format!("{name}_mark"),
            pointer,
            k,
            Face::Front,
            [c[0] - 0.12 * r, c[1], c[0] + 0.12 * r, c[1] + 0.85 * r],
            0.0,
            0.2,
        );
    }
    k
}

/// A fridge: a tall box with one door, a freezer door above or a drawer below, two
/// side-by-side doors or French doors over a drawer; handles as bars or grooves, feet
/// or a kick grille, and optional dispenser, notes and magnets, logo and back coils.
fn fridge(b: &mut Builder) {
    // 0 single door, 1 top freezer, 2 bottom freezer drawer, 3 side by side, 4 French.
    let style = b.pick(&[0, 1, 1, 2, 3, 4]);
    let mini = style == 0 && b.chance(0.35);
    let h = if mini {
        b.r(50.0, 65.0)
    } else {
        b.r(88.0, 105.0)
    };
    let w = match style {
        3 | 4 => b.r(0.5, 0.62) * h,
        _ if mini => b.r(0.7, 0.85) * h,
        _ => b.r(0.36, 0.48) * h,
    };
    let d = if mini {
        b.r(0.85, 1.0) * w
    } else {
        b.r(0.36, 0.44) * h
    };
    let retro = style < 3 && b.chance(0.2);
    let body_mat = if retro || b.chance(0.1) {
        b.pick(&[Mat::Accent, Mat::Second])
    } else {
        Mat::Main
    };
    let door_mat = if b.chance(0.75) {
        body_mat
    } else {
        b.pick(&[Mat::Light, Mat::Metal, Mat::White])
    };
    let handle_mat = b.pick(&[Mat::Metal, Mat::Dark, Mat::Light, Mat::Second]);
    let has_feet = b.chance(0.4);
    let y0 = if has_feet { b.r(1.5, 4.0) } else { 0.0 };
    if has_feet {
        let fs = b.r(2.5, 4.5);
        let fm = b.pick(&[Mat::Dark, Mat::Metal]);
        let round = b.chance(0.5);
        feet(b, w / 2.0, d / 2.0, y0, fs, fm, round);
    }
    let corner = if retro {
        b.r(0.12, 0.2) * w
    } else {
        b.r(0.0, 2.5)
    };
    let body = b.rounded(
        "body",
        body_mat,
        Axis::Z,
        [-w / 2.0, y0, -d / 2.0],
        [w / 2.0, y0 + h, d / 2.0],
        corner,
    );
    // The front: a kick grille at the bottom, doors above it.
    let kick = if has_feet { 0.0 } else { b.r(3.0, 7.0) };
    if kick > 0.0 {
        b.panel(
            "kick_grille",
            Mat::Dark,
            body,
            Face::Front,
            [-w / 2.0 + 2.0, y0 + 0.8, w / 2.0 - 2.0, y0 + kick - 0.8],
            0.5,
            0.4,
        );
    }
    let m = b.r(0.3, 1.2);
    let gap = b.r(0.8, 1.5);
    let dt = b.r(1.5, 3.5);
    let (x0, x1) = (-w / 2.0 + m, w / 2.0 - m);
    let (ya, yb) = (y0 + kick + m, y0 + h - m);
    let dr = (corner - m).max(0.0).max(b.r(0.0, 1.5));
    let hinge_left = b.chance(0.5);
    // Door rectangles and where their handles go: (name, rect, handle side or 0 for a
    // horizontal handle at the top of a drawer).
    let mut doors: Vec<(&str, [f64; 4], f64)> = Vec::new();
    // The gaps between doors, where a dark seam shows.
    let mut seams: Vec<[f64; 4]> = Vec::new();
    let side = if hinge_left { 1.0 } else { -1.0 };
    match style {
        0 => doors.push(("door", [x0, ya, x1, yb], side)),
        1 => {
            let fy = yb - b.r(0.25, 0.34) * (yb - ya);
            doors.push(("freezer_door", [x0, fy + gap / 2.0, x1, yb], side));
            doors.push(("door", [x0, ya, x1, fy - gap / 2.0], side));
            seams.push([x0, fy - gap / 2.0, x1, fy + gap / 2.0]);
        }
        2 => {
            let fy = ya + b.r(0.26, 0.36) * (yb - ya);
            doors.push(("door", [x0, fy + gap / 2.0, x1, yb], side));
            doors.push(("freezer_drawer", [x0, ya, x1, fy - gap / 2.0], 0.0));
            seams.push([x0, fy - gap / 2.0, x1, fy + gap / 2.0]);
        }
        3 => {
            let sx = b.r(-0.12, 0.0) * w;
            doors.push(("freezer_door", [x0, ya, sx - gap / 2.0, yb], 1.0));
            doors.push(("door", [sx + gap / 2.0, ya, x1, yb], -1.0));
            seams.push([sx - gap / 2.0, ya, sx + gap / 2.0, yb]);
        }
        _ => {
            let fy = ya + b.r(0.22, 0.32) * (yb - ya);
            doors.push(("door_l", [x0, fy + gap / 2.0, -gap / 2.0, yb], 1.0));
            doors.push(("door_r", [gap / 2.0, fy + gap / 2.0, x1, yb], -1.0));
            doors.push(("freezer_drawer", [x0, ya, x1, fy - gap / 2.0], 0.0));
            seams.push([x0, fy - gap / 2.0, x1, fy + gap / 2.0]);
            seams.push([-gap / 2.0, fy + gap / 2.0, gap / 2.0, yb]);
        }
    }
    // Handles: bars standing off the door, or flat grooves.
    let bar = b.chance(0.65);
    let hw = if bar { b.r(1.2, 2.4) } else { b.r(0.8, 1.4) };
    let ht = if bar { b.r(1.8, 3.5) } else { 0.4 };
    let hl = b.r(0.3, 0.55);
    let hi = b.r(1.5, 4.0);
    let mut door_ids = Vec::new();
    // Dark seams behind the doors, seen in the gaps between them (each little wider
    // than its gap, so that most of it shows).
    for (k, g) in seams.iter().enumerate() {
        let horizontal = g[2] - g[0] > g[3] - g[1];
        let r = if horizontal {
            [g[0] + 0.5, g[1] - 0.4, g[2] - 0.5, g[3] + 0.4]
        } else {
            [g[0] - 0.4, g[1] + 0.5, g[2] + 0.4, g[3] - 0.5]
        };
        b.panel(
            &format!("door_seam_{k}"),
            Mat::Dark,
            body,
            Face::Front,
            r,
            0.0,
            0.2,
        );
    }
    for &(name, r, hs) in &doors {
        let door = b.panel(name, door_mat, body, Face::Front, r, dr.min(4.0), dt);
        door_ids.push((door, r));
        let handle = format!("{name}_handle");
        let hmat = if bar { handle_mat } else { Mat::Dark };
        let dh = r[3] - r[1];
        if hs == 0.0 {
            let len = hl * (r[2] - r[0]);
            let yc = r[3] - hi - hw / 2.0;
            b.panel(
                &handle,
                hmat,
                door,
                Face::Front,
                [-len / 2.0, yc - hw / 2.0, len / 2.0, yc + hw / 2.0],
                hw / 2.0,
                ht,
            );
        } else {
            let x = if hs > 0.0 { r[2] - hi - hw } else { r[0] + hi };
            let len = (hl * dh).clamp(4.0, 35.0);
            let (h0, h1) = if name == "freezer_door" && style == 1 {
                (r[1] + 2.0, r[1] + 2.0 + len.min(0.6 * dh))
            } else if name == "door" && style == 1 {
                (r[3] - 2.0 - len, r[3] - 2.0)
            } else {
                let c = 0.5 * (r[1] + r[3]) + 0.15 * dh;
                (c - len / 2.0, c + len / 2.0)
            };
            b.panel(
                &handle,
                hmat,
                door,
                Face::Front,
                [x, h0, x + hw, h1],
                hw / 2.0,
                ht,
            );
        }
    }
    // A water and ice dispenser on the freezer door of a side-by-side.
    if style >= 3 && b.chance(0.6) {
        let (door, r) = door_ids[0];
        let cx = 0.5 * (r[0] + r[2]);
        let dwid = 0.55 * (r[2] - r[0]);
        let dy = r[1] + 0.55 * (r[3] - r[1]);
        let dh = b.r(12.0, 18.0);
        let well = b.panel(
            "dispenser",
            Mat::Dark,
            door,
            Face::Front,
            [
                cx - dwid / 2.0,
                dy - dh / 2.0,
                cx + dwid / 2.0,
                dy + dh / 2.0,
            ],
            1.5,
            0.3,
        );
        b.panel(
            "dispenser_display",
            Mat::Glass,
            well,
            Face::Front,
            [
                cx - dwid / 4.0,
                dy + dh / 2.0 - 4.0,
                cx + dwid / 4.0,
                dy + dh / 2.0 - 1.5,
            ],
            0.3,
            0.2,
        );
    }
    // Notes and magnets on the main door.
    let (main_door, mr) = door_ids
        .iter()
        .copied()
        .find(|&(i, _)| b.part(i).name.starts_with("door"))
        .unwrap_or(door_ids[0]);
    if b.chance(0.3) {
        let n = b.int(1, 3);
        for k in 0..n {
            let cx = mr[0] + b.r(0.25, 0.7) * (mr[2] - mr[0]);
            let cy = mr[1] + b.r(0.45, 0.85) * (mr[3] - mr[1]);
            let s = b.r(4.0, 7.0);
            let note_mat = b.pick(&[
                Mat::White,
                Mat::Fixed(clipflip_geom::Rgba::rgb(0xFF, 0xE8, 0x8C)),
            ]);
            let note = b.panel(
                &format!("note_{k}"),
                note_mat,
                main_door,
                Face::Front,
                [cx - s / 2.0, cy - s / 2.0, cx + s / 2.0, cy + s / 2.0],
                0.0,
                0.2,
            );
            b.knob(
                &format!("magnet_{k}"),
                Mat::Accent,
                note,
                Face::Front,
                [cx, cy + s / 2.0 - 1.0],
                0.9,
                0.6,
            );
        }
    }
    if b.chance(0.4) {
        let lw = b.r(4.0, 8.0);
        let logo_mat = b.pick(&[Mat::Metal, Mat::Dark]);
        let ly = mr[3] - b.r(3.0, 6.0);
        let cx = 0.5 * (mr[0] + mr[2]);
        b.panel(
            "logo",
            logo_mat,
            main_door,
            Face::Front,
            [cx - lw / 2.0, ly - 0.8, cx + lw / 2.0, ly + 0.8],
            0.4,
            0.2,
        );
    }
    // The condenser coil on the back.
    if b.chance(0.5) {
        let coil = b.panel(
            "coil",
            Mat::Dark,
            body,
            Face::Back,
            [-0.35 * w, y0 + 0.1 * h, 0.35 * w, y0 + 0.8 * h],
            0.0,
            1.0,
        );
        let n = b.int(3, 6);
        for k in 0..n {
            let y = y0 + 0.1 * h + (k as f64 + 0.5) * 0.7 * h / n as f64;
            b.panel(
                &format!("coil_bar_{k}"),
                Mat::Metal,
                coil,
                Face::Back,
                [-0.37 * w, y - 0.6, 0.37 * w, y + 0.6],
                0.0,
                0.5,
            );
        }
    }
}

/// A stove: a box with an oven door and its window and handle, a cooktop with gas
/// burners under grates, coils or ceramic rings, knobs on a back guard or a front strip,
/// an optional storage drawer, feet, a second oven and a hood on a splashback.
fn stove(b: &mut Builder) {
    let w = b.r(55.0, 76.0);
    let h = b.r(60.0, 72.0);
    let d = b.r(50.0, 62.0);
    let body_mat = if b.chance(0.15) {
        b.pick(&[Mat::Accent, Mat::Dark])
    } else {
        Mat::Main
    };
    let has_feet = b.chance(0.45);
    let y0 = if has_feet { b.r(1.5, 3.5) } else { 0.0 };
    if has_feet {
        let fs = b.r(2.5, 4.0);
        feet(b, w / 2.0, d / 2.0, y0, fs, Mat::Dark, true);
    }
    let corner = b.r(0.0, 1.5);
    let body = b.rounded(
        "body",
        body_mat,
        Axis::Z,
        [-w / 2.0, y0, -d / 2.0],
        [w / 2.0, y0 + h, d / 2.0],
        corner,
    );
    let top_y = y0 + h;
    // The cooktop.
    let cook = b.pick(&[0, 0, 1, 2]); // 0 gas, 1 coil, 2 ceramic
    let ct = b.r(0.8, 2.0);
    let top_mat = match cook {
        0 => b.pick(&[Mat::Metal, Mat::Dark, body_mat]),
        1 => b.pick(&[body_mat, Mat::Light, Mat::Metal]),
        _ => Mat::Dark,
    };
    let guard = b.chance(0.5);
    let guard_d = b.r(4.0, 8.0);
    let top_back = if guard { -d / 2.0 + guard_d } else { -d / 2.0 };
    let cooktop = b.cuboid(
        "cooktop",
        top_mat,
        [-w / 2.0 + 0.5, top_y, top_back],
        [w / 2.0 - 0.5, top_y + ct, d / 2.0 - 0.5],
    );
    let n_burners = b.pick(&[4, 4, 4, 2, 5, 6]);
    let cols = if n_burners >= 6 { 3 } else { 2 };
    let zc0 = top_back + 0.27 * (d / 2.0 - top_back);
    let zc1 = top_back + 0.73 * (d / 2.0 - top_back);
    let mut spots: Vec<([f64; 2], f64)> = Vec::new();
    let rb = b.r(0.09, 0.13) * w.min(d);
    for c in 0..cols {
        let x = -w / 2.0 + (c as f64 + 0.5) * w / cols as f64;
        if n_burners == 2 {
            spots.push(([x, 0.5 * (zc0 + zc1)], rb * 1.2));
        } else {
            spots.push(([x, zc0], rb));
            spots.push(([x, zc1], rb * if c == 0 { 1.15 } else { 0.9 }));
        }
    }
    if n_burners == 5 {
        for s in spots.iter_mut() {
            s.0[0] *= 1.25;
        }
        spots.push(([0.0, 0.5 * (zc0 + zc1)], rb * 0.8));
    }
    let glow = cook == 2 && b.chance(0.4);
    for (k, &(c, r)) in spots.iter().enumerate() {
        match cook {
            0 => {
                b.tube(
                    &format!("grate_{k}"),
                    Mat::Dark,
                    Axis::Y,
                    [c[0], top_y + ct + 0.8, c[1]],
                    r,
                    0.8 * r,
                    1.6,
                );
                b.cylinder(
                    &format!("burner_{k}"),
                    Mat::Dark,
                    Axis::Y,
                    [c[0], top_y + ct + 0.6, c[1]],
                    0.4 * r,
                    1.2,
                );
            }
            1 => {
                b.tube(
                    &format!("coil_{k}"),
                    Mat::Dark,
                    Axis::Y,
                    [c[0], top_y + ct + 0.4, c[1]],
                    r,
                    0.65 * r,
                    0.8,
                );
                b.tube(
                    &format!("coil_inner_{k}"),
                    Mat::Dark,
                    Axis::Y,
                    [c[0], top_y + ct + 0.4, c[1]],
                    0.45 * r,
                    0.2 * r,
                    0.8,
                );
            }
            _ => {
                let m = if glow && k == 0 {
                    Mat::Fixed(clipflip_geom::Rgba::rgb(0xDD, 0x2E, 0x44))
                } else {
                    Mat::Fixed(clipflip_geom::Rgba::rgb(0x66, 0x75, 0x7F))
                };
                b.tube(
                    &format!("ring_{k}"),
                    m,
                    Axis::Y,
                    [c[0], top_y + ct + 0.1, c[1]],
                    r,
                    0.85 * r,
                    0.2,
                );
            }
        }
    }
    let _ = cooktop;
    // The oven door (one oven or two), a drawer under it.
    let drawer = b.chance(0.55);
    let drawer_h = if drawer { b.r(0.13, 0.18) * h } else { 0.0 };
    let strip_h = if guard {
        b.r(0.04, 0.08) * h
    } else {
        b.r(0.12, 0.17) * h
    };
    let m = b.r(1.0, 3.0);
    let door_mat = if b.chance(0.6) {
        body_mat
    } else {
        b.pick(&[Mat::Dark, Mat::Metal, Mat::Light])
    };
    let dy0 = y0 + drawer_h + m;
    let dy1 = top_y - strip_h;
    let double = b.chance(0.2);
    let mut door_rects = Vec::new();
    if double {
        let split = dy0 + b.r(0.55, 0.65) * (dy1 - dy0);
        door_rects.push(("oven_door", [-w / 2.0 + m, dy0, w / 2.0 - m, split - 0.6]));
        door_rects.push((
            "oven_door_top",
            [-w / 2.0 + m, split + 0.6, w / 2.0 - m, dy1],
        ));
    } else {
        door_rects.push(("oven_door", [-w / 2.0 + m, dy0, w / 2.0 - m, dy1]));
    }
    let window_mat = if door_mat == Mat::Dark {
        b.pick(&[Mat::Glass, Mat::Metal])
    } else {
        b.pick(&[Mat::Dark, Mat::Dark, Mat::Glass])
    };
    let wr = b.r(0.5, 3.0);
    let handle_mat = b.pick(&[Mat::Metal, Mat::Dark, Mat::Light]);
    let bar_handle = b.chance(0.6);
    for (name, r) in door_rects {
        let dt = b.r(1.0, 2.0);
        let door = b.panel(name, door_mat, body, Face::Front, r, 0.8, dt);
        let dh = r[3] - r[1];
        let ww = b.r(0.12, 0.2) * w;
        b.panel(
            &format!("{name}_window"),
            window_mat,
            door,
            Face::Front,
            [r[0] + ww, r[1] + 0.18 * dh, r[2] - ww, r[3] - 0.3 * dh],
            wr,
            0.3,
        );
        let hy = r[3] - 0.12 * dh;
        let hl = 0.7 * (r[2] - r[0]);
        if bar_handle {
            let off = b.r(2.0, 3.5);
            let hr = b.r(0.8, 1.3);
            let zf = d / 2.0 + dt;
            b.cylinder(
                &format!("{name}_handle"),
                handle_mat,
                Axis::X,
                [0.0, hy, zf + off],
                hr,
                hl,
            );
            let post = b.cuboid(
                &format!("{name}_bracket_l"),
                handle_mat,
                [-hl / 2.0 + 1.0, hy - 0.6, zf],
                [-hl / 2.0 + 2.2, hy + 0.6, zf + off],
            );
            b.mirror_x(post, &format!("{name}_bracket_r"));
        } else {
            b.panel(
                &format!("{name}_handle"),
                handle_mat,
                door,
                Face::Front,
                [-hl / 2.0, hy - 1.0, hl / 2.0, hy + 1.0],
                1.0,
                1.2,
            );
        }
    }
    if drawer {
        let dr = b.panel(
            "drawer",
            door_mat,
            body,
            Face::Front,
            [-w / 2.0 + m, y0 + m, w / 2.0 - m, y0 + drawer_h],
            0.6,
            1.0,
        );
        let hw = 0.3 * w;
        let hy = y0 + 0.5 * (m + drawer_h);
        b.panel(
            "drawer_handle",
            handle_mat,
            dr,
            Face::Front,
            [-hw / 2.0, hy - 0.6, hw / 2.0, hy + 0.6],
            0.6,
            0.8,
        );
    }
    // The knobs: on a back guard rising behind the cooktop, or on a strip above the door.
    let knob_mat = b.pick(&[Mat::Dark, Mat::Metal, Mat::Light, Mat::White]);
    let pointer = if knob_mat == Mat::Dark {
        Mat::White
    } else {
        Mat::Dark
    };
    let n_knobs = (n_burners + b.int(0, 1)).min(6);
    let kt = b.r(1.2, 2.5);
    let clock = b.chance(0.5);
    let (panel, py, kr) = if guard {
        let gh = b.r(8.0, 14.0);
        let gr = b.r(0.0, 2.0);
        let g = b.rounded(
            "back_guard",
            body_mat,
            Axis::X,
            [-w / 2.0, top_y, -d / 2.0],
            [w / 2.0, top_y + gh, -d / 2.0 + guard_d],
            gr,
        );
        (g, top_y + gh / 2.0, (0.26 * gh).min(3.2))
    } else {
        let sy = top_y - strip_h;
        let strip_mat = b.pick(&[Mat::Dark, Mat::Second, body_mat]);
        let s = b.panel(
            "control_strip",
            strip_mat,
            body,
            Face::Front,
            [-w / 2.0 + m, sy + 0.8, w / 2.0 - m, top_y - 0.8],
            0.5,
            0.4,
        );
        (s, sy + strip_h / 2.0, (0.28 * strip_h).min(3.5))
    };
    let (kx0, kx1) = (-w / 2.0 + 0.1 * w, w / 2.0 - 0.1 * w);
    let slots = n_knobs + usize::from(clock);
    let mid = slots / 2;
    let mut k_i = 0;
    for s in 0..slots {
        let x = kx0 + (s as f64 + 0.5) * (kx1 - kx0) / slots as f64;
        if clock && s == mid {
            let cw = (kx1 - kx0) / slots as f64 * 0.8;
            let disp = b.panel(
                "clock",
                Mat::Dark,
                panel,
                Face::Front,
                [x - cw / 2.0, py - 0.7 * kr, x + cw / 2.0, py + 0.7 * kr],
                0.5,
                0.3,
            );
            b.panel(
                "clock_digits",
                Mat::Fixed(clipflip_geom::Rgba::rgb(0x77, 0xB2, 0x55)),
                disp,
                Face::Front,
                [x - cw / 3.0, py - 0.3 * kr, x + cw / 3.0, py + 0.3 * kr],
                0.0,
                0.1,
            );
            continue;
        }
        dial(
            b,
            &format!("knob_{k_i}"),
            knob_mat,
            pointer,
            panel,
            [x, py],
            kr,
            kt,
        );
        k_i += 1;
    }
    // A hood over the stove, on a splashback wall.
    if b.chance(0.35) {
        let hood_y0 = top_y + b.r(28.0, 40.0);
        let hood_h = b.r(6.0, 14.0);
        let duct_h = b.r(12.0, 25.0);
        let top = hood_y0 + hood_h + duct_h;
        let wall_mat = b.pick(&[
            Mat::Light,
            Mat::Second,
            Mat::Fixed(clipflip_geom::Rgba::rgb(0xF4, 0xE6, 0xC8)),
            Mat::Fixed(clipflip_geom::Rgba::rgb(0xBB, 0xDD, 0xF5)),
        ]);
        b.cuboid(
            "splashback",
            wall_mat,
            [-w / 2.0 - 4.0, top_y, -d / 2.0 - 2.0],
            [w / 2.0 + 4.0, top, -d / 2.0],
        );
        let hd = b.r(0.5, 0.7) * d;
        let hw = w + b.r(-4.0, 4.0);
        let hood_mat = b.pick(&[Mat::Metal, body_mat, Mat::Dark]);
        let lip = b.r(1.5, 3.5);
        b.cuboid(
            "hood_lip",
            hood_mat,
            [-hw / 2.0, hood_y0, -d / 2.0],
            [hw / 2.0, hood_y0 + lip, -d / 2.0 + hd],
        );
        let duct_w = b.r(0.25, 0.4) * w;
        let pyramid = b.chance(0.6);
        let taper = if pyramid { duct_w / hw } else { 1.0 };
        b.tapered(
            "hood",
            hood_mat,
            Axis::Y,
            [-hw / 2.0, -d / 2.0, hw / 2.0, -d / 2.0 + hd],
            hood_y0 + lip,
            hood_y0 + hood_h,
            if pyramid { taper.max(0.2) } else { 0.98 },
        );
        let dd = if pyramid {
            hd * taper.max(0.2)
        } else {
            0.6 * hd
        };
        let zc = if pyramid {
            -d / 2.0 + hd / 2.0
        } else {
            -d / 2.0 + dd / 2.0
        };
        b.cuboid(
            "duct",
            hood_mat,
            [-duct_w / 2.0, hood_y0 + hood_h, zc - dd / 2.0],
            [duct_w / 2.0, top, zc + dd / 2.0],
        );
    }
}

/// A washing machine: a box with a control panel (a strip across the top of the front or
/// a raised console) carrying a dial, buttons, a display and a detergent drawer; a round
/// door of a ring and its glass, on an optional square surround; or, for a top loader, a
/// lid on top. Optional feet and service hatch.
fn washer(b: &mut Builder) {
    let w = b.r(56.0, 66.0);
    let h = b.r(76.0, 92.0);
    let d = b.r(52.0, 64.0);
    let top_loader = b.chance(0.2);
    let body_mat = if b.chance(0.12) {
        b.pick(&[Mat::Accent, Mat::Metal])
    } else {
        Mat::Main
    };
    let has_feet = b.chance(0.5);
    let y0 = if has_feet { b.r(1.2, 3.0) } else { 0.0 };
    if has_feet {
        let fs = b.r(3.0, 5.0);
        feet(b, w / 2.0, d / 2.0, y0, fs, Mat::Dark, true);
    }
    let corner = b.r(0.0, 4.0);
    let body = b.rounded(
        "body",
        body_mat,
        Axis::Z,
        [-w / 2.0, y0, -d / 2.0],
        [w / 2.0, y0 + h, d / 2.0],
        corner,
    );
    let top_y = y0 + h;
    let trim = b.pick(&[Mat::Light, Mat::Second, Mat::Dark, Mat::Metal, body_mat]);
    let console = top_loader || b.chance(0.25);
    // The control panel.
    let (panel, pa, pb, py, ph) = if console {
        let ch = b.r(9.0, 15.0);
        let cd = b.r(5.0, 9.0);
        let cr = b.r(0.5, 3.0);
        let c = b.rounded(
            "console",
            trim,
            Axis::X,
            [-w / 2.0, top_y, -d / 2.0],
            [w / 2.0, top_y + ch, -d / 2.0 + cd],
            cr,
        );
        (c, -w / 2.0 + 3.0, w / 2.0 - 3.0, top_y + ch / 2.0, ch)
    } else {
        let ph = b.r(0.13, 0.18) * h;
        let m = b.r(0.5, 2.0);
        let p = b.panel(
            "control_panel",
            trim,
            body,
            Face::Front,
            [-w / 2.0 + m, top_y - ph, w / 2.0 - m, top_y - m],
            corner.min(2.0),
            0.5,
        );
        (
            p,
            -w / 2.0 + m + 2.0,
            w / 2.0 - m - 2.0,
            top_y - ph / 2.0 - m / 2.0,
            ph,
        )
    };
    let knob_mat = b.pick(&[Mat::Light, Mat::Metal, Mat::White, Mat::Dark]);
    let pointer = if knob_mat == Mat::Dark {
        Mat::White
    } else {
        Mat::Dark
    };
    let dial_r = (0.3 * ph).min(5.0);
    let dial_x = b.pick(&[0.62, 0.7, 0.5]);
    let dx = pa + dial_x * (pb - pa);
    let dial_t = b.r(1.5, 2.8);
    dial(
        b,
        "dial",
        knob_mat,
        pointer,
        panel,
        [dx, py],
        dial_r,
        dial_t,
    );
    // The detergent drawer at the left end of a front strip.
    if !console && b.chance(0.75) {
        let dw = 0.3 * (pb - pa);
        let dr = b.panel(
            "detergent_drawer",
            body_mat,
            panel,
            Face::Front,
            [pa - 1.0, py - 0.35 * ph, pa - 1.0 + dw, py + 0.35 * ph],
            0.8,
            0.6,
        );
        b.panel(
            "drawer_grip",
            Mat::Dark,
            dr,
            Face::Front,
            [pa + 0.2 * dw, py - 0.2 * ph, pa + 0.6 * dw, py - 0.05 * ph],
            0.5,
            0.2,
        );
    }
    if b.chance(0.7) {
        let dw = b.r(6.0, 10.0);
        let x = if dial_x > 0.55 {
            dx - dial_r - 2.0 - dw
        } else {
            dx + dial_r + 2.0
        };
        let disp = b.panel(
            "display",
            Mat::Dark,
            panel,
            Face::Front,
            [x, py - 0.2 * ph, x + dw, py + 0.2 * ph],
            0.5,
            0.3,
        );
        b.panel(
            "display_digits",
            Mat::Fixed(clipflip_geom::Rgba::rgb(0x55, 0xAC, 0xEE)),
            disp,
            Face::Front,
            [x + 1.0, py - 0.1 * ph, x + dw - 1.0, py + 0.1 * ph],
            0.0,
            0.1,
        );
    }
    let n_buttons = b.int(0, 4);
    let bx0 = dx + dial_r + 3.0;
    let button_mat = b.pick(&[Mat::Accent, Mat::Dark, Mat::Light, Mat::Metal]);
    for k in 0..n_buttons {
        let x = bx0 + k as f64 * 3.2;
        if x > pb - 1.0 {
            break;
        }
        b.knob(
            &format!("button_{k}"),
            button_mat,
            panel,
            Face::Front,
            [x, py],
            1.0,
            0.6,
        );
    }
    if top_loader {
        // A lid on top in front of the console, with a grip.
        let lid_mat = b.pick(&[body_mat, Mat::Light, Mat::Glass]);
        let lr = b.r(1.0, 5.0);
        let lid = b.panel(
            "lid",
            lid_mat,
            body,
            Face::Top,
            [
                -w / 2.0 + 3.0,
                -d / 2.0 + 12.0,
                w / 2.0 - 3.0,
                d / 2.0 - 3.0,
            ],
            lr,
            0.8,
        );
        b.panel(
            "lid_grip",
            Mat::Dark,
            lid,
            Face::Top,
            [-8.0, d / 2.0 - 7.0, 8.0, d / 2.0 - 5.0],
            1.0,
            0.4,
        );
        if b.chance(0.5) {
            b.panel(
                "front_trim",
                trim,
                body,
                Face::Front,
                [-w / 2.0 + 2.0, top_y - 8.0, w / 2.0 - 2.0, top_y - 4.0],
                0.0,
                0.4,
            );
        }
    } else {
        // The round door: a ring and its glass, on an optional surround.
        let below = if console { top_y } else { top_y - ph };
        let avail = below - y0 - 4.0;
        let rd = b.r(0.32, 0.4) * w.min(avail);
        let cy = y0 + 2.0 + avail * b.r(0.45, 0.55);
        let on = if b.chance(0.35) {
            let s = rd + b.r(3.0, 6.0);
            let sr = b.r(2.0, s * 0.6);
            b.panel(
                "door_surround",
                trim,
                body,
                Face::Front,
                [-s, cy - s, s, cy + s],
                sr,
                0.5,
            )
        } else {
            body
        };
        let zf = b.bounds(on).1[2];
        let rt = b.r(2.0, 3.5);
        let ring_mat = b.pick(&[Mat::Light, Mat::Metal, Mat::White, Mat::Dark, Mat::Second]);
        let inner = b.r(0.68, 0.8) * rd;
        b.tube(
            "door_ring",
            ring_mat,
            Axis::Z,
            [0.0, cy, zf + rt / 2.0],
            rd,
            inner,
            rt,
        );
        let glass_mat = b.pick(&[Mat::Glass, Mat::Glass, Mat::Dark]);
        let glass = b.cylinder(
            "door_glass",
            glass_mat,
            Axis::Z,
            [0.0, cy, zf + rt * 0.3],
            inner + 0.3,
            rt * 0.6,
        );
        if glass_mat == Mat::Glass && b.chance(0.5) {
            let lm = b.pick(&[Mat::Accent, Mat::Second]);
            // The drum's laundry seen through the glass, as a darker sector low in it.
            b.on_face(
                "laundry",
                lm,
                glass,
                Face::Front,
                Profile::Polygon(
                    (0..=12)
                        .map(|k| {
                            let a = std::f64::consts::PI * (1.15 + 0.7 * k as f64 / 12.0);
                            [0.8 * inner * a.cos(), cy + 0.8 * inner * a.sin()]
                        })
                        .collect(),
                ),
                0.2,
            );
        }
        let hside = b.pick(&[1.0, -1.0]);
        let hl = 0.5 * rd;
        let hx = hside * (rd - 0.5 * (rd - inner));
        let hm = b.pick(&[Mat::Dark, Mat::Metal, ring_mat]);
        b.cuboid(
            "door_handle",
            hm,
            [hx - 1.2, cy - hl / 2.0, zf + rt],
            [hx + 1.2, cy + hl / 2.0, zf + rt + 1.2],
        );
    }
    if b.chance(0.45) {
        let s = b.r(8.0, 12.0);
        let x = w / 2.0 - 3.0 - s;
        b.panel(
            "service_hatch",
            body_mat,
            body,
            Face::Front,
            [x, y0 + 2.0, x + s, y0 + 2.0 + 0.6 * s],
            0.8,
            0.4,
        );
    }
    if b.chance(0.4) {
        // Hoses and an inlet on the back.
        b.knob(
            "inlet",
            Mat::Metal,
            body,
            Face::Back,
            [0.3 * w, top_y - 8.0],
            2.0,
            1.5,
        );
        b.panel(
            "back_panel",
            Mat::Light,
            body,
            Face::Back,
            [-0.35 * w, y0 + 0.2 * h, 0.2 * w, y0 + 0.7 * h],
            1.0,
            0.3,
        );
    }
}
