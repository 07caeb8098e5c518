//! Aircraft: airliners, propeller planes, helicopters and rockets.
//!
//! Planes fly along +Z (the nose is the front), wings span X, up is Y. Each stands on
//! `y = 0` on its landing gear or, without gear, on its lowest part.

use clipflip_geom::Rgba;

use crate::object::{Builder, Face};
use crate::palette::{Mat, Theme};
use crate::solid::{Axis, Profile};

use super::Category;

pub(super) const CATEGORIES: &[Category] = &[
    Category::new("airliner", "aircraft", Theme::Metal, airliner),
    Category::new(
        "propeller_plane",
        "aircraft",
        Theme::Bright,
        propeller_plane,
    ),
    Category::new("helicopter", "aircraft", Theme::Bright, helicopter),
    Category::new("rocket", "aircraft", Theme::Bright, rocket),
];

const FLAME_OUTER: Mat = Mat::Fixed(Rgba::rgb(0xF4, 0x90, 0x0C));
const FLAME_INNER: Mat = Mat::Fixed(Rgba::rgb(0xFF, 0xCC, 0x4D));
const TYRE: Mat = Mat::Dark;

/// A right wing (x > 0) seen from above: root at `x0` with its leading edge at `z_le` and
/// chord `root`, tip at `x1`, swept back by `sweep`, chord `tip`; a thin prism along Y.
#[allow(clippy::too_many_arguments)]
fn wing(
    b: &mut Builder,
    name: &str,
    mat: Mat,
    x0: f64,
    x1: f64,
    z_le: f64,
    root: f64,
    tip: f64,
    sweep: f64,
    y: f64,
    t: f64,
) -> usize {
    b.prism(
        name,
        mat,
        Axis::Y,
        vec![
            [x0, z_le - root],
            [x1, z_le - sweep - tip],
            [x1, z_le - sweep],
            [x0, z_le],
        ],
        y - t / 2.0,
        y + t / 2.0,
    )
}

/// A wheel on an axle along X: tyre and hub, centred at `c`.
fn wheel(b: &mut Builder, name: &str, c: [f64; 3], r: f64, w: f64, hub: Mat) -> usize {
    let i = b.cylinder(name, TYRE, Axis::X, c, r, w);
    let face = if c[0] >= 0.0 { Face::Right } else { Face::Left };
    b.knob(
        &format!("{name}_hub"),
        hub,
        i,
        face,
        [c[2], c[1]],
        0.5 * r,
        0.3,
    );
    i
}

/// An airliner: a long round fuselage with a rounded nose and a tapered tail, swept
/// wings, engines hanging under the wings, a fin and stabilisers, a row of windows.
fn airliner(b: &mut Builder) {
    let len = b.r(88.0, 100.0);
    let r = b.r(0.055, 0.075) * len;
    let nose_len = b.r(1.3, 2.2) * r;
    let tail_len = b.r(0.2, 0.28) * len;
    let z_front = len / 2.0 - nose_len;
    let z_back = -len / 2.0 + tail_len;
    // Engines: one or two per wing.
    let engines_per_side = if b.chance(0.25) { 2 } else { 1 };
    let er = b.r(0.42, 0.6) * r * if engines_per_side == 2 { 0.8 } else { 1.0 };
    let pylon = b.r(0.3, 0.8);
    let wing_y_off = -b.r(0.35, 0.6) * r;
    let engine_drop = (-wing_y_off + pylon + 2.0 * er - r).max(0.0);
    let gear = b.chance(0.55);
    let gear_h = if gear { b.r(0.5, 0.9) * r } else { 0.0 };
    let yc = r + engine_drop + gear_h + 0.5;
    let body_mat = b.pick(&[Mat::Light, Mat::Light, Mat::Metal, Mat::Main]);
    let tail_mat = b.pick(&[Mat::Main, Mat::Accent, Mat::Second, body_mat]);

    let body = b.cylinder(
        "fuselage",
        body_mat,
        Axis::Z,
        [0.0, yc, 0.5 * (z_front + z_back)],
        r,
        z_front - z_back,
    );
    b.ellipsoid("nose", body_mat, [0.0, yc, z_front], [r, r, nose_len]);
    let tail_r = b.r(0.2, 0.4) * r;
    b.cone(
        "tail_cone",
        body_mat,
        Axis::Z,
        [0.0, yc + (r - tail_r) * 0.0],
        tail_r,
        r,
        -len / 2.0,
        z_back,
    );

    // Wings, swept back, low on the fuselage.
    let span = b.r(0.85, 1.0) * len;
    let root = b.r(0.17, 0.24) * len;
    let tip = b.r(0.2, 0.35) * root;
    let sweep = b.r(0.35, 0.6) * span / 2.0;
    let z_le = b.r(0.05, 0.15) * len;
    let wing_y = yc + wing_y_off;
    let wt = b.r(0.8, 1.4);
    let wing_mat = b.pick(&[body_mat, body_mat, Mat::Light, Mat::Metal]);
    let wr = wing(
        b,
        "wing_r",
        wing_mat,
        0.5 * r,
        span / 2.0,
        z_le,
        root,
        tip,
        sweep,
        wing_y,
        wt,
    );
    b.mirror_x(wr, "wing_l");
    if b.chance(0.6) {
        // Winglets standing at the wing tips.
        let wl_h = b.r(2.5, 5.0);
        let z_tip = z_le - sweep;
        let xw = span / 2.0;
        let wl = b.prism(
            "winglet_r",
            tail_mat,
            Axis::X,
            vec![
                [z_tip - tip, wing_y],
                [z_tip, wing_y],
                [z_tip - tip * 0.6, wing_y + wl_h],
                [z_tip - tip * 1.05, wing_y + wl_h],
            ],
            xw - 0.5,
            xw,
        );
        b.mirror_x(wl, "winglet_l");
    }

    // Engines under the wings: a nacelle, its dark intake and a pylon.
    let eng_len = b.r(3.0, 4.2) * er;
    let intake_mat = b.pick(&[Mat::Dark, Mat::Metal]);
    let eng_mat = b.pick(&[body_mat, Mat::Light, Mat::Metal, tail_mat]);
    for k in 0..engines_per_side {
        let f = if engines_per_side == 1 {
            b.r(0.3, 0.4)
        } else if k == 0 {
            b.r(0.25, 0.32)
        } else {
            b.r(0.55, 0.65)
        };
        let x = f * span / 2.0;
        // The leading edge at this span station.
        let le = z_le - sweep * (x - 0.5 * r) / (span / 2.0 - 0.5 * r);
        let ey = wing_y - wt / 2.0 - pylon - er;
        let ez = le + 0.35 * eng_len - 1.0;
        let e = b.cylinder(
            &format!("engine_{k}r"),
            eng_mat,
            Axis::Z,
            [x, ey, ez],
            er,
            eng_len,
        );
        let fan = b.knob(
            &format!("intake_{k}r"),
            intake_mat,
            e,
            Face::Front,
            [x, ey],
            0.75 * er,
            0.3,
        );
        let p = b.cuboid(
            &format!("pylon_{k}r"),
            eng_mat,
            [x - 0.4, ey + er * 0.6, ez - eng_len / 2.0],
            [x + 0.4, wing_y - wt / 2.0 + 0.1, ez + eng_len * 0.2],
        );
        b.mirror_x(e, &format!("engine_{k}l"));
        b.mirror_x(fan, &format!("intake_{k}l"));
        b.mirror_x(p, &format!("pylon_{k}l"));
    }

    // The fin and the stabilisers at the tail.
    let fin_h = b.r(1.9, 2.6) * r;
    let fin_root = b.r(0.6, 0.85) * tail_len;
    let fin_sweep = b.r(0.4, 0.75) * fin_root;
    let fin_tip = b.r(0.3, 0.5) * fin_root;
    let zt = -len / 2.0 + b.r(0.0, 0.04) * len;
    let fy = yc + r * 0.6;
    let fin = b.prism(
        "fin",
        tail_mat,
        Axis::X,
        vec![
            [zt, fy],
            [zt + fin_root, fy],
            [zt + fin_root - fin_sweep, fy + fin_h],
            [zt + fin_root - fin_sweep - fin_tip, fy + fin_h],
        ],
        -0.6,
        0.6,
    );
    let stab_span = b.r(0.3, 0.4) * span;
    let stab_root = b.r(0.5, 0.7) * fin_root;
    let stab_y = yc + b.r(-0.1, 0.3) * r;
    let st = wing(
        b,
        "stabiliser_r",
        tail_mat,
        0.2 * r,
        stab_span / 2.0,
        zt + stab_root + 1.0,
        stab_root,
        0.4 * stab_root,
        0.5 * stab_root,
        stab_y,
        0.7,
    );
    b.mirror_x(st, "stabiliser_l");
    if b.chance(0.5) {
        // A logo on the fin.
        let lz = zt + fin_root - fin_sweep * 0.5 - fin_tip * 0.5;
        let ly = fy + fin_h * 0.55;
        let lr = b.r(0.18, 0.28) * fin_h;
        for (face, side) in [(Face::Right, "r"), (Face::Left, "l")] {
            b.knob(
                &format!("logo_{side}"),
                Mat::White,
                fin,
                face,
                [lz, ly],
                lr,
                0.2,
            );
        }
    }

    // A row of windows, a door, a cheat line on both sides.
    let n = b.int(7, 11);
    let win_r = b.r(0.1, 0.15) * r;
    let wy = yc + b.r(0.2, 0.35) * r;
    let w0 = z_back + 3.0;
    let w1 = z_front - 5.0;
    let square = b.chance(0.35);
    let stripe = b.chance(0.6);
    let stripe_h = b.r(0.12, 0.25) * r;
    let door = b.chance(0.6);
    for (face, side) in [(Face::Right, "r"), (Face::Left, "l")] {
        for k in 0..n {
            let z = w0 + (w1 - w0) * k as f64 / (n - 1) as f64;
            if square {
                b.panel(
                    &format!("window_{k}{side}"),
                    Mat::Glass,
                    body,
                    face,
                    [z - win_r, wy - win_r * 1.3, z + win_r, wy + win_r * 1.3],
                    win_r * 0.7,
                    0.3,
                );
            } else {
                b.knob(
                    &format!("window_{k}{side}"),
                    Mat::Glass,
                    body,
                    face,
                    [z, wy],
                    win_r,
                    0.3,
                );
            }
        }
        if stripe {
            let sy = wy - win_r * 1.6 - stripe_h;
            b.panel(
                &format!("stripe_{side}"),
                tail_mat,
                body,
                face,
                [z_back, sy - stripe_h, z_front, sy],
                0.0,
                0.2,
            );
        }
        if door {
            let dz = z_front - 2.5;
            b.panel(
                &format!("door_{side}"),
                Mat::Light,
                body,
                face,
                [dz - 1.3, yc - 0.4 * r, dz + 1.3, wy + 1.6 * win_r],
                0.6,
                0.25,
            );
        }
    }
    // Cockpit windows on both sides of the nose, and the windscreen.
    let cz = z_front + nose_len * b.r(0.15, 0.35);
    let ch = b.r(0.18, 0.28) * r;
    let cl = b.r(0.5, 0.8) * nose_len * 0.5;
    let cy = yc + 0.3 * r;
    let cock = b.prism(
        "cockpit_r",
        Mat::Dark,
        Axis::X,
        vec![
            [cz - cl, cy],
            [cz + cl, cy],
            [cz + cl * 0.6, cy + ch],
            [cz - cl, cy + ch],
        ],
        r - 0.1,
        r + 0.2,
    );
    b.mirror_x(cock, "cockpit_l");

    // Landing gear: nose wheel and two main legs.
    if gear {
        let wr = 0.45 * gear_h;
        let hub = b.pick(&[Mat::Light, Mat::Metal]);
        let by = yc - r;
        let nz = z_front + nose_len * 0.2;
        b.cuboid(
            "nose_leg",
            Mat::Metal,
            [-0.4, wr, nz - 0.4],
            [0.4, by + 0.5, nz + 0.4],
        );
        wheel(b, "nose_wheel", [0.0, wr, nz], wr, 1.4, hub);
        let mz = z_le - root * 0.75;
        let mx = b.r(0.5, 0.9) * r;
        let leg = b.cuboid(
            "main_leg_r",
            Mat::Metal,
            [mx - 0.4, wr, mz - 0.4],
            [mx + 0.4, wing_y, mz + 0.4],
        );
        b.mirror_x(leg, "main_leg_l");
        for (sx, side) in [(1.0, "r"), (-1.0, "l")] {
            wheel(
                b,
                &format!("main_wheel_{side}"),
                [sx * (mx + 0.8), wr * 1.15, mz],
                wr * 1.15,
                1.8,
                hub,
            );
        }
    }
}

/// A cone of elliptic section along Z from `lo` (semi-axes `r`) to `hi` (scaled by `taper`).
#[allow(clippy::too_many_arguments)]
fn econe(
    b: &mut Builder,
    name: &str,
    mat: Mat,
    c: [f64; 2],
    r: [f64; 2],
    lo: f64,
    hi: f64,
    taper: f64,
) -> usize {
    b.solid(
        name,
        mat,
        crate::solid::Solid::Prism {
            axis: Axis::Z,
            profile: Profile::Ellipse {
                c,
                rx: r[0],
                ry: r[1],
            },
            lo,
            hi,
            taper,
        },
    )
}

/// A straight wing (x > 0) seen from above with a rounded tip: root at `x0`, tip at `x1`,
/// leading edge at `z_le`, chord `c0` at the root and `c1` at the tip.
#[allow(clippy::too_many_arguments)]
fn straight_wing(
    b: &mut Builder,
    name: &str,
    mat: Mat,
    x0: f64,
    x1: f64,
    z_le: f64,
    c0: f64,
    c1: f64,
    y: f64,
    t: f64,
) -> usize {
    let tip_r = 0.3 * c1;
    let zm = z_le - 0.5 * c1;
    b.prism(
        name,
        mat,
        Axis::Y,
        vec![
            [x0, z_le - c0],
            [x1 - tip_r, z_le - c1 + 0.1 * c1],
            [x1, zm - 0.2 * c1],
            [x1, zm + 0.2 * c1],
            [x1 - tip_r, z_le],
            [x0, z_le],
        ],
        y - t / 2.0,
        y + t / 2.0,
    )
}

/// A small propeller plane: a short fuselage with a cowled engine and a propeller, a high,
/// low or double (biplane) straight wing, a fin and stabilisers, fixed landing gear.
fn propeller_plane(b: &mut Builder) {
    let span = b.r(88.0, 100.0);
    let len = b.r(0.68, 0.85) * span;
    let fw = b.r(0.09, 0.13) * len;
    let fh = b.r(1.05, 1.35) * fw;
    let style = b.pick(&["high", "low", "low", "biplane"]);
    let tail_dragger = b.chance(if style == "biplane" { 0.85 } else { 0.35 });
    let wr = b.r(0.28, 0.4) * fh;
    let gear_h = b.r(1.2, 1.8) * wr + if style == "low" { 0.0 } else { 0.3 * fh };
    let yc = gear_h + fh / 2.0;
    let z1 = len / 2.0;
    let z0 = -len / 2.0;
    let cowl = b.r(0.1, 0.16) * len;
    let spinner_len = b.r(0.04, 0.07) * len;
    let z_cowl = z1 - spinner_len - cowl;
    let cabin_len = b.r(0.25, 0.35) * len;
    let z_cab = z_cowl - cabin_len;
    let body_mat = b.pick(&[Mat::Main, Mat::Main, Mat::Second]);
    let trim = b.pick(&[Mat::Second, Mat::Accent, Mat::Main]);
    let trim = if trim == body_mat { Mat::Second } else { trim };

    let body = b.elliptic_cylinder(
        "fuselage",
        body_mat,
        Axis::Z,
        [0.0, yc, 0.5 * (z_cowl + z_cab)],
        [fw / 2.0, fh / 2.0],
        z_cowl - z_cab,
    );
    let cowl_mat = b.pick(&[body_mat, trim]);
    let taper = b.r(0.7, 0.9);
    econe(
        b,
        "cowling",
        cowl_mat,
        [0.0, yc],
        [fw / 2.0, fh / 2.0],
        z_cowl,
        z_cowl + cowl,
        taper,
    );
    let tail_taper = b.r(0.18, 0.32);
    econe(
        b,
        "tail_boom",
        body_mat,
        [0.0, yc],
        [fw / 2.0, fh / 2.0],
        z_cab,
        z0 + 1.0,
        tail_taper,
    );
    // The propeller: a spinner and two or three blades, or a spinning disc.
    let zs = z1 - spinner_len;
    let sr = b.r(0.3, 0.45) * fh * taper;
    let spinner_mat = b.pick(&[Mat::Accent, Mat::Metal, Mat::White, trim]);
    b.cone(
        "spinner",
        spinner_mat,
        Axis::Z,
        [0.0, yc],
        sr,
        0.15 * sr,
        zs,
        z1,
    );
    let prop_r = b.r(0.8, 1.1) * (yc - 1.0).min(fh * 1.4);
    if b.chance(0.25) {
        b.cylinder(
            "propeller_disc",
            Mat::Light,
            Axis::Z,
            [0.0, yc, zs + 0.4],
            prop_r,
            0.4,
        );
    } else {
        let n = b.int(2, 3);
        let bw = b.r(0.09, 0.14) * prop_r;
        let phase = b.r(0.0, std::f64::consts::PI);
        let blade_mat = b.pick(&[Mat::Dark, Mat::Metal, Mat::Wood]);
        for k in 0..n {
            let a = phase + std::f64::consts::TAU * k as f64 / n as f64;
            let (s, c) = a.sin_cos();
            // A blade from the hub out, narrowing at the tip, in the (X, Y) plane.
            let (px, py) = (-s, c);
            let pts = vec![
                [0.0 + px * bw * 0.5, yc + py * bw * 0.5],
                [c * prop_r + px * bw * 0.3, yc + s * prop_r + py * bw * 0.3],
                [c * prop_r - px * bw * 0.3, yc + s * prop_r - py * bw * 0.3],
                [0.0 - px * bw * 0.5, yc - py * bw * 0.5],
            ];
            b.prism(
                &format!("blade_{k}"),
                blade_mat,
                Axis::Z,
                pts,
                zs + 0.1,
                zs + 0.6,
            );
        }
    }

    // Wings.
    let chord = b.r(0.15, 0.2) * span;
    let tip_chord = b.r(0.65, 1.0) * chord;
    let wt = b.r(1.0, 1.8);
    let z_le = z_cowl - b.r(0.0, 0.3) * cabin_len;
    let wing_mat = b.pick(&[body_mat, body_mat, trim]);
    let mut wings = Vec::new();
    match style {
        "high" => wings.push(yc + fh / 2.0 + wt / 2.0 - 0.2),
        "low" => wings.push(yc - fh / 2.0 + wt / 2.0 + 0.8),
        _ => {
            wings.push(yc - fh / 2.0 + wt / 2.0 + 0.8);
            let gap = b.r(0.9, 1.2) * fh;
            wings.push(yc - fh / 2.0 + gap + 0.8);
        }
    }
    for (k, &wy) in wings.iter().enumerate() {
        let (n_r, n_l) = if k == 0 {
            ("wing_r".to_string(), "wing_l".to_string())
        } else {
            ("upper_wing_r".to_string(), "upper_wing_l".to_string())
        };
        let x0 = if k == 0 || style != "biplane" {
            0.3 * fw
        } else {
            0.0
        };
        let w = straight_wing(
            b,
            &n_r,
            wing_mat,
            x0,
            span / 2.0,
            z_le,
            chord,
            tip_chord,
            wy,
            wt,
        );
        b.mirror_x(w, &n_l);
    }
    let strut_mat = b.pick(&[Mat::Metal, Mat::Dark, trim]);
    if style == "biplane" {
        // Interplane struts near the tips and cabane struts over the fuselage.
        let (ya, yb) = (wings[0] + wt / 2.0, wings[1] - wt / 2.0);
        let xs = b.r(0.6, 0.8) * span / 2.0;
        let zc = z_le - 0.5 * tip_chord;
        for (k, dz) in [0.3, -0.3].iter().enumerate() {
            let s = b.cuboid(
                &format!("strut_{k}r"),
                strut_mat,
                [xs - 0.5, ya, zc + dz * tip_chord - 0.5],
                [xs + 0.5, yb, zc + dz * tip_chord + 0.5],
            );
            b.mirror_x(s, &format!("strut_{k}l"));
        }
        let cab = b.cuboid(
            "cabane_r",
            strut_mat,
            [
                fw * 0.3 - 0.4,
                yc + fh / 2.0 - 0.5,
                z_le - 0.5 * chord - 0.4,
            ],
            [fw * 0.3 + 0.4, yb, z_le - 0.5 * chord + 0.4],
        );
        b.mirror_x(cab, "cabane_l");
    } else if style == "high" && b.chance(0.7) {
        // A strut from the lower fuselage to the wing.
        let wy = wings[0] - wt / 2.0;
        let zc = z_le - 0.45 * chord;
        let xs = b.r(0.35, 0.45) * span / 2.0;
        let s = b.prism(
            "wing_strut_r",
            strut_mat,
            Axis::Z,
            vec![
                [fw * 0.4, yc - fh * 0.3],
                [fw * 0.4 + 0.8, yc - fh * 0.3],
                [xs + 0.4, wy],
                [xs - 0.8, wy],
            ],
            zc - 0.5,
            zc + 0.5,
        );
        b.mirror_x(s, "wing_strut_l");
    }

    // The cockpit: a bubble canopy (low wing), or cabin windows and a windscreen.
    if style == "low" && b.chance(0.75) {
        let cz = z_cowl - 0.45 * cabin_len;
        b.ellipsoid(
            "canopy",
            Mat::Glass,
            [0.0, yc + fh / 2.0 - 0.5, cz],
            [fw * 0.38, fh * 0.42, cabin_len * 0.45],
        );
    } else if style == "biplane" {
        let cz = z_cowl - 0.6 * cabin_len;
        b.cuboid(
            "cockpit",
            Mat::Dark,
            [-fw * 0.3, yc + fh / 2.0 - 1.0, cz - 3.0],
            [fw * 0.3, yc + fh / 2.0 + 0.3, cz + 3.0],
        );
        b.prism(
            "windscreen",
            Mat::Glass,
            Axis::X,
            vec![
                [cz + 3.0, yc + fh / 2.0],
                [cz + 4.0, yc + fh / 2.0],
                [cz + 3.2, yc + fh / 2.0 + 2.5],
                [cz + 2.6, yc + fh / 2.0 + 2.5],
            ],
            -fw * 0.3,
            fw * 0.3,
        );
    } else {
        let wy0 = yc + 0.0 * fh;
        let wy1 = yc + 0.36 * fh;
        let a0 = z_cab + 0.1 * cabin_len;
        let a1 = z_cowl - 0.1 * cabin_len;
        let split = b.chance(0.6);
        for (face, side) in [(Face::Right, "r"), (Face::Left, "l")] {
            if split {
                let mid = 0.5 * (a0 + a1);
                b.panel(
                    &format!("window_rear_{side}"),
                    Mat::Glass,
                    body,
                    face,
                    [a0, wy0, mid - 0.6, wy1],
                    1.0,
                    0.3,
                );
                b.panel(
                    &format!("window_front_{side}"),
                    Mat::Glass,
                    body,
                    face,
                    [mid + 0.6, wy0, a1, wy1],
                    1.0,
                    0.3,
                );
            } else {
                b.panel(
                    &format!("window_{side}"),
                    Mat::Glass,
                    body,
                    face,
                    [a0, wy0, a1, wy1],
                    1.0,
                    0.3,
                );
            }
        }
        b.panel(
            "windscreen",
            Mat::Glass,
            body,
            Face::Front,
            [-fw * 0.35, wy0, fw * 0.35, yc + 0.45 * fh],
            1.0,
            0.3,
        );
    }

    // The tail: fin with a rudder, stabilisers.
    let fin_h = b.r(1.3, 1.9) * fh;
    let fin_root = b.r(0.14, 0.2) * len;
    let fin_sweep = b.r(0.2, 0.6) * fin_root;
    let fy = yc + fh * 0.5 * tail_taper;
    b.prism(
        "fin",
        trim,
        Axis::X,
        vec![
            [z0, fy - 0.5],
            [z0 + fin_root, fy - 0.5],
            [z0 + fin_root * 0.5, fy + fin_h * 0.9],
            [z0 + fin_root * 0.5 - fin_sweep * 0.3, fy + fin_h],
            [z0, fy + fin_h],
        ],
        -0.6,
        0.6,
    );
    let stab = b.r(0.28, 0.38) * span / 2.0;
    let sc = b.r(0.8, 1.0) * fin_root;
    let s = straight_wing(
        b,
        "stabiliser_r",
        trim,
        0.0,
        stab,
        z0 + sc,
        sc,
        0.7 * sc,
        yc,
        0.8,
    );
    b.mirror_x(s, "stabiliser_l");

    // Landing gear.
    let hub = b.pick(&[Mat::White, Mat::Light, Mat::Metal]);
    let gz = if tail_dragger {
        z_le - 0.05 * chord
    } else {
        z_le - 0.7 * chord
    };
    let gx = b.r(0.9, 1.5) * fw;
    let leg = b.prism(
        "gear_leg_r",
        strut_mat,
        Axis::Z,
        vec![
            [fw * 0.2, yc - fh * 0.3],
            [fw * 0.2 + 0.8, yc - fh * 0.3],
            [gx, wr],
            [gx - 0.9, wr],
        ],
        gz - 0.5,
        gz + 0.5,
    );
    b.mirror_x(leg, "gear_leg_l");
    let ww = b.r(1.5, 2.5);
    for (sx, side) in [(1.0, "r"), (-1.0, "l")] {
        let c = [sx * (gx + ww / 2.0), wr, gz];
        wheel(b, &format!("wheel_{side}"), c, wr, ww, hub);
    }
    if b.chance(0.5) {
        // Wheel fairings over the main wheels.
        for (sx, side) in [(1.0, "r"), (-1.0, "l")] {
            b.ellipsoid(
                &format!("wheel_pant_{side}"),
                trim,
                [sx * (gx + ww / 2.0), wr * 1.1, gz - 0.3 * wr],
                [ww * 0.75, wr * 0.9, wr * 1.6],
            );
        }
    }
    if tail_dragger {
        let tr = 0.45 * wr;
        let tz = z0 + 0.08 * len;
        let tyb = yc - fh / 2.0 * (0.3 + 0.7 * tail_taper);
        b.cuboid(
            "tail_leg",
            strut_mat,
            [-0.3, tr, tz - 0.3],
            [0.3, tyb + 0.5, tz + 0.3],
        );
        wheel(b, "tail_wheel", [0.0, tr, tz], tr, 1.0, hub);
    } else {
        let nz = z_cowl + 0.5 * cowl;
        let nr = 0.8 * wr;
        b.cuboid(
            "nose_leg",
            strut_mat,
            [-0.4, nr, nz - 0.4],
            [0.4, yc - fh * 0.3, nz + 0.4],
        );
        wheel(b, "nose_wheel", [0.0, nr, nz], nr, 1.4, hub);
    }
    if b.chance(0.5) {
        // A stripe along the sides.
        let sy = yc - b.r(0.0, 0.2) * fh;
        let sh = b.r(0.08, 0.14) * fh;
        for (face, side) in [(Face::Right, "r"), (Face::Left, "l")] {
            b.panel(
                &format!("stripe_{side}"),
                Mat::Accent,
                body,
                face,
                [z_cab, sy - sh, z_cowl, sy],
                0.0,
                0.2,
            );
        }
    }
}

/// A thin blade in the horizontal plane from the hub at `(x, z)` out to `len` at angle
/// `a` (from +X towards +Z), `w` wide: a prism along Y.
#[allow(clippy::too_many_arguments)]
fn flat_blade(
    b: &mut Builder,
    name: &str,
    mat: Mat,
    hub: [f64; 2],
    a: f64,
    r0: f64,
    len: f64,
    w: f64,
    y: [f64; 2],
) -> usize {
    let (s, c) = a.sin_cos();
    let (px, pz) = (-s * w / 2.0, c * w / 2.0);
    let p0 = [hub[0] + c * r0, hub[1] + s * r0];
    let p1 = [hub[0] + c * len, hub[1] + s * len];
    b.prism(
        name,
        mat,
        Axis::Y,
        vec![
            [p0[0] - px, p0[1] - pz],
            [p1[0] - px, p1[1] - pz],
            [p1[0] + px, p1[1] + pz],
            [p0[0] + px, p0[1] + pz],
        ],
        y[0],
        y[1],
    )
}

/// A helicopter: a round cabin with a glass front, a tail boom with a fin and a tail
/// rotor, a main rotor on a mast, skids (or wheels) on struts.
fn helicopter(b: &mut Builder) {
    let total = b.r(74.0, 86.0);
    let cl = b.r(0.42, 0.52) * total;
    // The main rotor, drawn first: the whole is centred on its extent along Z.
    let n = b.int(2, 5);
    let blade = b.r(0.45, 0.55) * total;
    let bw = b.r(2.0, 3.2);
    let phase = b.r(0.0, std::f64::consts::PI);
    let angles: Vec<f64> = (0..n)
        .map(|k| phase + std::f64::consts::TAU * k as f64 / n as f64)
        .collect();
    let smin = angles.iter().map(|a| a.sin()).fold(0.0f64, f64::min);
    let smax = angles.iter().map(|a| a.sin()).fold(0.0f64, f64::max);
    let (lo, hi) = (
        (-total).min(-0.55 * cl + blade * smin),
        (-0.55 * cl + blade * smax).max(0.0),
    );
    let cw = b.r(0.4, 0.52) * cl;
    let ch = b.r(0.5, 0.65) * cl;
    let skids = b.chance(0.8);
    let gear_h = if skids {
        b.r(0.15, 0.25)
    } else {
        b.r(0.1, 0.16)
    } * ch;
    let yc = gear_h + ch / 2.0;
    let z1 = -0.5 * (lo + hi);
    let zc = z1 - cl / 2.0;
    let body_mat = b.pick(&[Mat::Main, Mat::Main, Mat::Second]);
    let trim = b.pick(&[Mat::Accent, Mat::White, Mat::Dark, Mat::Second]);
    let trim = if trim == body_mat { Mat::Accent } else { trim };

    let cabin = b.ellipsoid(
        "cabin",
        body_mat,
        [0.0, yc, zc],
        [cw / 2.0, ch / 2.0, cl / 2.0],
    );
    // The glass nose bubble.
    let gl = b.r(0.45, 0.6) * cl / 2.0;
    b.ellipsoid(
        "canopy",
        Mat::Glass,
        [0.0, yc + 0.12 * ch, z1 - gl * 0.85],
        [cw * 0.42, ch * 0.36, gl],
    );
    // Side windows (a door window) on the cabin.
    let wz0 = zc - 0.25 * cl;
    let wz1 = zc + 0.05 * cl;
    for (face, side) in [(Face::Right, "r"), (Face::Left, "l")] {
        b.panel(
            &format!("window_{side}"),
            Mat::Glass,
            cabin,
            face,
            [wz0, yc - 0.02 * ch, wz1, yc + 0.25 * ch],
            1.5,
            0.3,
        );
    }
    if b.chance(0.5) {
        for (face, side) in [(Face::Right, "r"), (Face::Left, "l")] {
            b.panel(
                &format!("stripe_{side}"),
                trim,
                cabin,
                face,
                [zc - 0.38 * cl, yc - 0.2 * ch, zc + 0.3 * cl, yc - 0.12 * ch],
                0.0,
                0.2,
            );
        }
    }
    // The tail boom, narrowing backwards, and the fin at its end.
    let br = b.r(0.2, 0.3) * ch;
    let by = yc + b.r(0.05, 0.2) * ch;
    let z_boom = zc - 0.3 * cl;
    let z0 = z1 - total;
    let boom_taper = b.r(0.35, 0.6);
    econe(
        b,
        "tail_boom",
        body_mat,
        [0.0, by],
        [br, br],
        z_boom,
        z0 + 2.0,
        boom_taper,
    );
    let tr = br * boom_taper;
    let fin_h = b.r(0.35, 0.55) * ch;
    let fin_l = b.r(0.08, 0.12) * total;
    b.prism(
        "fin",
        trim,
        Axis::X,
        vec![
            [z0 + 1.0, by - tr - fin_h * 0.25],
            [z0 + fin_l, by],
            [z0 + fin_l * 0.7, by + fin_h],
            [z0, by + fin_h],
        ],
        -0.5,
        0.5,
    );
    let stab = b.r(0.08, 0.12) * total;
    let st = b.cuboid(
        "stabiliser_r",
        trim,
        [0.0, by - 0.4, z0 + fin_l + 2.0],
        [stab, by + 0.4, z0 + fin_l + 5.0],
    );
    b.mirror_x(st, "stabiliser_l");
    // The tail rotor on the left of the fin.
    let rr = b.r(0.55, 0.8) * fin_h;
    let rz = z0 + fin_l * 0.45;
    let ry = by + fin_h * 0.45;
    let rotor_mat = b.pick(&[Mat::Dark, Mat::Metal]);
    if b.chance(0.4) {
        b.cylinder(
            "tail_rotor_disc",
            Mat::Light,
            Axis::X,
            [-0.9, ry, rz],
            rr,
            0.3,
        );
    } else {
        let a = b.r(0.3, 1.2);
        for (k, ang) in [a, a + std::f64::consts::FRAC_PI_2].iter().enumerate() {
            let (s, c) = ang.sin_cos();
            let w = 0.12 * rr;
            let (pz, py) = (-s * w, c * w);
            b.prism(
                &format!("tail_rotor_{k}"),
                rotor_mat,
                Axis::X,
                vec![
                    [rz - c * rr - pz, ry - s * rr - py],
                    [rz + c * rr - pz, ry + s * rr - py],
                    [rz + c * rr + pz, ry + s * rr + py],
                    [rz - c * rr + pz, ry - s * rr + py],
                ],
                -1.2,
                -0.8,
            );
        }
        b.cylinder(
            "tail_rotor_hub",
            rotor_mat,
            Axis::X,
            [-0.9, ry, rz],
            0.12 * rr + 0.3,
            0.9,
        );
    }
    // An engine housing on the cabin roof, the mast and the main rotor.
    let top = yc + ch / 2.0;
    let mut roof = top;
    if b.chance(0.7) {
        let eh = b.r(0.1, 0.16) * ch;
        let el = b.r(0.35, 0.5) * cl;
        let ew = b.r(0.35, 0.5) * cw;
        let e = b.rounded(
            "engine",
            body_mat,
            Axis::Z,
            [-ew / 2.0, top - eh * 0.8, zc - 0.15 * cl - el / 2.0],
            [ew / 2.0, top + eh, zc - 0.15 * cl + el / 2.0],
            ew * 0.3,
        );
        roof = top + eh;
        if b.chance(0.6) {
            for (face, side) in [(Face::Right, "r"), (Face::Left, "l")] {
                b.panel(
                    &format!("vent_{side}"),
                    Mat::Dark,
                    e,
                    face,
                    [
                        zc - 0.15 * cl - el * 0.35,
                        top,
                        zc - 0.15 * cl - el * 0.05,
                        top + eh * 0.6,
                    ],
                    0.3,
                    0.2,
                );
            }
        }
    }
    let mast_h = b.r(2.0, 4.0);
    let mz = z1 - 0.55 * cl;
    b.cylinder(
        "mast",
        Mat::Metal,
        Axis::Y,
        [0.0, roof - 1.0 + (mast_h + 1.0) / 2.0, mz],
        1.0,
        mast_h + 1.0,
    );
    let hub_y = roof + mast_h;
    b.cylinder(
        "rotor_hub",
        rotor_mat,
        Axis::Y,
        [0.0, hub_y + 0.5, mz],
        2.0,
        1.6,
    );
    for (k, &a) in angles.iter().enumerate() {
        flat_blade(
            b,
            &format!("blade_{k}"),
            rotor_mat,
            [0.0, mz],
            a,
            1.0,
            blade,
            bw,
            [hub_y, hub_y + 1.0],
        );
    }
    // Skids on struts, or wheels.
    let by0 = yc - ch / 2.0 * 0.85;
    if skids {
        let sr = b.r(0.8, 1.3);
        let sx = b.r(0.45, 0.65) * cw;
        let sl = b.r(1.0, 1.25) * cl;
        let s = b.cylinder(
            "skid_r",
            Mat::Metal,
            Axis::Z,
            [sx, sr, zc - 0.05 * cl],
            sr,
            sl,
        );
        b.mirror_x(s, "skid_l");
        let tip = b.cone(
            "skid_tip_r",
            Mat::Metal,
            Axis::Z,
            [sx, sr * 2.0],
            sr,
            sr * 0.8,
            zc - 0.05 * cl + sl / 2.0 - 0.5,
            zc - 0.05 * cl + sl / 2.0 + sr * 2.0,
        );
        b.mirror_x(tip, "skid_tip_l");
        for (k, dz) in [0.22, -0.28].iter().enumerate() {
            let z = zc + dz * cl;
            let st = b.prism(
                &format!("strut_{k}r"),
                Mat::Metal,
                Axis::Z,
                vec![
                    [sx - 0.5, sr],
                    [sx + 0.5, sr],
                    [0.3 * cw + 0.5, by0 + 1.0],
                    [0.3 * cw - 0.5, by0 + 1.0],
                ],
                z - 0.5,
                z + 0.5,
            );
            b.mirror_x(st, &format!("strut_{k}l"));
        }
    } else {
        let wr = gear_h * 0.9;
        let hub = b.pick(&[Mat::Light, Mat::Metal]);
        wheel(b, "nose_wheel", [0.0, wr, zc + 0.3 * cl], wr, 1.4, hub);
        for (sx, side) in [(1.0, "r"), (-1.0, "l")] {
            wheel(
                b,
                &format!("wheel_{side}"),
                [sx * 0.38 * cw, wr, zc - 0.2 * cl],
                wr,
                1.8,
                hub,
            );
        }
    }
}

/// A rocket standing upright: a round body with a cone or rounded nose, three or four
/// fins, a nozzle, round windows, bands, optional boosters and an optional flame.
fn rocket(b: &mut Builder) {
    let h = b.r(85.0, 100.0);
    let r = b.r(0.09, 0.14) * h;
    let flame = b.chance(0.45);
    let nozzle_h = b.r(0.04, 0.07) * h;
    let flame_h = if flame { b.r(0.12, 0.22) * h } else { 0.0 };
    let fin_drop = b.r(0.0, 1.0) * nozzle_h;
    let y_base = flame_h.max(0.0) + nozzle_h.max(if flame { 0.0 } else { fin_drop });
    let nose_h = b.r(1.2, 2.1) * r;
    let y_top = h - nose_h;
    let body_mat = b.pick(&[Mat::Light, Mat::Light, Mat::Main, Mat::Metal]);
    let nose_mat = b.pick(&[Mat::Main, Mat::Accent, Mat::Second]);
    let nose_mat = if nose_mat == body_mat {
        Mat::Accent
    } else {
        nose_mat
    };
    let fin_mat = b.pick(&[nose_mat, nose_mat, Mat::Accent, Mat::Second]);

    let body = b.cylinder(
        "body",
        body_mat,
        Axis::Y,
        [0.0, 0.5 * (y_base + y_top), 0.0],
        r,
        y_top - y_base,
    );
    if b.chance(0.55) {
        b.cone("nose", nose_mat, Axis::Y, [0.0, 0.0], r, 0.04 * r, y_top, h);
    } else {
        b.ellipsoid(
            "nose",
            nose_mat,
            [0.0, y_top, 0.0],
            [0.97 * r, nose_h, 0.97 * r],
        );
    }
    // The nozzle, a bell under the body.
    let nr = b.r(0.45, 0.7) * r;
    b.cone(
        "nozzle",
        Mat::Metal,
        Axis::Y,
        [0.0, 0.0],
        nr,
        nr * 0.7,
        y_base - nozzle_h,
        y_base + 0.5,
    );
    // Fins: tapered plates standing out from the body, their tips reaching down.
    let n = if b.chance(0.6) { 4 } else { 3 };
    let span = b.r(0.6, 1.1) * r;
    let root = b.r(0.15, 0.25) * h;
    let ft = b.r(0.08, 0.14) * r;
    let taper = b.r(0.2, 0.5);
    let phase = if n == 4 && b.chance(0.5) {
        std::f64::consts::FRAC_PI_4
    } else {
        0.0
    };
    // Scaled about the middle of a fin reaching from the axis to r + span, the top of
    // the fin stays inside the body as long as the taper keeps its inner end there.
    let reach = r + span;
    let fin_lo = y_base - fin_drop;
    for k in 0..n {
        let a = phase + std::f64::consts::TAU * k as f64 / n as f64;
        let (s, c) = a.sin_cos();
        // Direction in (x, z): angle from +Z.
        let (dx, dz) = (s, c);
        let (px, pz) = (-dz * ft / 2.0, dx * ft / 2.0);
        let p1 = [dx * reach, dz * reach];
        b.solid(
            &format!("fin_{k}"),
            fin_mat,
            crate::solid::Solid::Prism {
                axis: Axis::Y,
                profile: Profile::Polygon(vec![
                    [-px, -pz],
                    [p1[0] - px, p1[1] - pz],
                    [p1[0] + px, p1[1] + pz],
                    [px, pz],
                ]),
                lo: fin_lo,
                hi: y_base + root,
                taper,
            },
        );
    }
    // Round windows facing the front.
    let nw = b.int(1, 2);
    let wr = b.r(0.35, 0.5) * r;
    let ring_mat = b.pick(&[Mat::Metal, Mat::Light, Mat::Second, Mat::Dark]);
    let wy0 = y_top - b.r(0.8, 1.4) * r - wr;
    for k in 0..nw {
        let y = wy0 - k as f64 * 2.8 * wr;
        b.knob(
            &format!("window_ring_{k}"),
            ring_mat,
            body,
            Face::Front,
            [0.0, y],
            wr * 1.25,
            0.3,
        );
        b.knob(
            &format!("window_{k}"),
            Mat::Glass,
            body,
            Face::Front,
            [0.0, y],
            wr,
            0.6,
        );
    }
    // Bands round the body.
    let bands = b.int(0, 2);
    let band_mat = b.pick(&[Mat::Accent, Mat::Second, nose_mat]);
    for k in 0..bands {
        let bh = b.r(0.03, 0.06) * h;
        let y = if k == 0 {
            y_top - bh / 2.0 - 0.3
        } else {
            y_base + root + bh
        };
        b.cylinder(
            &format!("band_{k}"),
            band_mat,
            Axis::Y,
            [0.0, y, 0.0],
            r + 0.3,
            bh,
        );
    }
    // Boosters strapped to the sides.
    if b.chance(0.25) {
        let br = b.r(0.3, 0.45) * r;
        let bh = b.r(0.35, 0.5) * (y_top - y_base);
        let bx = r + br - 0.3;
        let bt = y_base + bh;
        let bo = b.cylinder(
            "booster_r",
            Mat::Light,
            Axis::Y,
            [bx, y_base + bh / 2.0, 0.0],
            br,
            bh,
        );
        let bn = b.cone(
            "booster_nose_r",
            nose_mat,
            Axis::Y,
            [bx, 0.0],
            br,
            0.1 * br,
            bt,
            bt + 1.8 * br,
        );
        let bz = b.cone(
            "booster_nozzle_r",
            Mat::Metal,
            Axis::Y,
            [bx, 0.0],
            br * 0.8,
            br * 0.6,
            y_base - nozzle_h * 0.6,
            y_base,
        );
        b.mirror_x(bo, "booster_l");
        b.mirror_x(bn, "booster_nose_l");
        b.mirror_x(bz, "booster_nozzle_l");
    }
    // A flame under the nozzle: an orange cone with a yellow core drawn on its front and
    // side planes.
    if flame {
        let fr = nr * 1.05;
        let top = y_base - nozzle_h;
        b.cone(
            "flame",
            FLAME_OUTER,
            Axis::Y,
            [0.0, 0.0],
            0.05 * fr,
            fr,
            0.0,
            top,
        );
        let core = vec![
            [-0.55 * fr, top],
            [0.0, top - 0.7 * flame_h],
            [0.55 * fr, top],
        ];
        b.prism(
            "flame_core",
            FLAME_INNER,
            Axis::Z,
            core.clone(),
            -fr - 0.1,
            fr + 0.1,
        );
        b.prism(
            "flame_core_side",
            FLAME_INNER,
            Axis::X,
            core,
            -fr - 0.1,
            fr + 0.1,
        );
    }
}
