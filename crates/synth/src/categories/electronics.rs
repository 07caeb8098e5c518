//! Electronics: televisions (flat panels and CRTs), desktop computers, laptops, speakers
//! and printers. The lesson they teach: a screen is a thin plate on a thin bezel, a flat
//! TV's panel is a few percent of its width deep, a CRT is as deep as it is wide.

use clipflip_geom::Rgba;

use crate::object::{Builder, Face};
use crate::palette::{Mat, Theme};
use crate::solid::{Axis, Profile};

use super::Category;

pub(super) const CATEGORIES: &[Category] = &[
    Category::new("tv", "electronics", Theme::Metal, tv),
    Category::new("monitor", "electronics", Theme::Metal, monitor),
    Category::new("laptop", "electronics", Theme::Metal, laptop),
    Category::new("speaker", "electronics", Theme::Metal, speaker),
    Category::new("printer", "electronics", Theme::Metal, printer),
];

/// Paper: a white that still shows on a white page.
const PAPER: Mat = Mat::Fixed(Rgba::rgb(0xEE, 0xF2, 0xF5));

/// A straight bar of thickness `t` from `p` to `q` in a profile plane: a tilted rod, an
/// antenna, a laptop lid seen from the side.
fn bar(p: [f64; 2], q: [f64; 2], t: f64) -> Vec<[f64; 2]> {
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

/// The colour of a screen: off (dark), or on (glass blue, a bright picture).
fn screen_mat(b: &mut Builder) -> Mat {
    b.pick(&[
        Mat::Glass,
        Mat::Glass,
        Mat::Dark,
        Mat::Fixed(Rgba::rgb(0x55, 0xAC, 0xEE)),
        Mat::Fixed(Rgba::rgb(0x3B, 0x88, 0xC3)),
        Mat::Fixed(Rgba::rgb(0x29, 0x2F, 0x33)),
    ])
}

/// A screen of `rect` on the front of bezel `bezel`, a thin plate, with an optional
/// picture (a hill under a sky) or a window on it.
fn screen(b: &mut Builder, bezel: usize, rect: [f64; 4], r: f64) -> usize {
    let m = screen_mat(b);
    let s = b.panel("screen", m, bezel, Face::Front, rect, r, 0.3);
    let (w, h) = (rect[2] - rect[0], rect[3] - rect[1]);
    if m != Mat::Dark && b.chance(0.3) {
        if b.chance(0.5) {
            let hill = b.pick(&[Mat::Fixed(Rgba::rgb(0x77, 0xB2, 0x55)), Mat::Accent]);
            b.on_face(
                "picture",
                hill,
                s,
                Face::Front,
                Profile::Ellipse {
                    c: [rect[0] + 0.6 * w, rect[1] + 0.25 * h],
                    rx: 0.35 * w,
                    ry: 0.22 * h,
                },
                0.1,
            );
        } else {
            b.panel(
                "window",
                Mat::White,
                s,
                Face::Front,
                [
                    rect[0] + 0.15 * w,
                    rect[1] + 0.25 * h,
                    rect[0] + 0.6 * w,
                    rect[3] - 0.15 * h,
                ],
                0.5,
                0.1,
            );
        }
    }
    s
}

/// A television: a flat panel on a stand or a retro CRT.
fn tv(b: &mut Builder) {
    if b.chance(0.4) {
        crt_tv(b);
    } else {
        flat_tv(b);
    }
}

/// A flat TV: a panel a few percent of its width deep with a thin bezel, its screen a
/// plate on the front, a back housing, on a neck and foot, two feet or a pedestal, and an
/// optional soundbar.
fn flat_tv(b: &mut Builder) {
    let w = b.r(85.0, 100.0);
    let aspect = b.pick(&[16.0 / 9.0, 16.0 / 9.0, 16.0 / 10.0, 2.1]);
    let h = w / aspect;
    let t = b.r(0.012, 0.04) * w;
    let stand = b.pick(&[0, 0, 1, 2]);
    let bezel_mat = b.pick(&[Mat::Dark, Mat::Dark, Mat::Metal, Mat::Second]);
    let stand_mat = b.pick(&[Mat::Dark, Mat::Metal, bezel_mat]);
    let yp = match stand {
        0 => b.r(8.0, 16.0),
        1 => b.r(4.0, 9.0),
        _ => b.r(5.0, 9.0),
    };
    let corner = b.r(0.0, 1.5);
    let panel = b.rounded(
        "panel",
        bezel_mat,
        Axis::Z,
        [-w / 2.0, yp, -t / 2.0],
        [w / 2.0, yp + h, t / 2.0],
        corner,
    );
    let bw = b.r(0.6, 2.2);
    let chin = if b.chance(0.3) {
        bw + b.r(1.5, 3.5)
    } else {
        bw
    };
    screen(
        b,
        panel,
        [-w / 2.0 + bw, yp + chin, w / 2.0 - bw, yp + h - bw],
        0.3,
    );
    if chin > 2.0 && b.chance(0.7) {
        let lm = b.pick(&[Mat::Metal, Mat::Light, Mat::White]);
        b.panel(
            "logo",
            lm,
            panel,
            Face::Front,
            [-3.0, yp + chin / 2.0 - 0.5, 3.0, yp + chin / 2.0 + 0.5],
            0.3,
            0.2,
        );
    }
    // The back housing of the electronics.
    let mut back_z = -t / 2.0;
    if b.chance(0.7) {
        let hw = b.r(0.5, 0.8) * w;
        let hh = b.r(0.4, 0.65) * h;
        let hd = b.r(0.012, 0.03) * w;
        let hy = yp + b.r(0.1, 0.2) * h;
        let hr = b.r(0.5, 3.0).min(hd.max(0.6)) + 1.0;
        let housing = b.rounded(
            "back_housing",
            bezel_mat,
            Axis::Z,
            [-hw / 2.0, hy, -t / 2.0 - hd],
            [hw / 2.0, hy + hh, -t / 2.0],
            hr,
        );
        back_z -= hd;
        if b.chance(0.5) {
            b.panel(
                "ports",
                Mat::Dark,
                housing,
                Face::Back,
                [0.1 * hw, hy + 2.0, 0.4 * hw, hy + 5.0],
                0.3,
                0.3,
            );
        }
    }
    if b.chance(0.4) {
        let lx = w / 2.0 - bw - 3.0;
        b.knob(
            "power_light",
            Mat::Fixed(Rgba::rgb(0xDD, 0x2E, 0x44)),
            panel,
            Face::Front,
            [lx, yp + chin / 2.0],
            (0.35 * chin).clamp(0.4, 0.8),
            0.2,
        );
    }
    // The stand.
    let fd = b.r(0.16, 0.26) * w;
    match stand {
        0 => {
            let nw = b.r(4.0, 10.0);
            let nd = b.r(1.5, 3.0);
            let fh = b.r(1.0, 2.5);
            let nz = back_z - nd / 2.0;
            b.cuboid(
                "neck",
                stand_mat,
                [-nw / 2.0, fh, nz - nd / 2.0],
                [nw / 2.0, yp + 0.3 * h, nz + nd / 2.0],
            );
            let fw = b.r(0.25, 0.45) * w;
            if b.chance(0.5) {
                b.elliptic_cylinder(
                    "foot",
                    stand_mat,
                    Axis::Y,
                    [0.0, fh / 2.0, nz + 0.15 * fd],
                    [fw / 2.0, fd / 2.0],
                    fh,
                );
            } else {
                let fr = b.r(0.5, 3.0);
                b.rounded(
                    "foot",
                    stand_mat,
                    Axis::Y,
                    [-fw / 2.0, 0.0, nz + 0.15 * fd - fd / 2.0],
                    [fw / 2.0, fh, nz + 0.15 * fd + fd / 2.0],
                    fr,
                );
            }
        }
        1 => {
            let fx = b.r(0.3, 0.42) * w;
            let ft = b.r(2.0, 4.0);
            let f = b.prism(
                "foot_r",
                stand_mat,
                Axis::X,
                vec![
                    [-fd / 2.0, 0.0],
                    [fd / 2.0, 0.0],
                    [0.8, yp + 2.0],
                    [-0.8, yp + 2.0],
                ],
                fx - ft / 2.0,
                fx + ft / 2.0,
            );
            b.mirror_x(f, "foot_l");
        }
        _ => {
            let pw = b.r(0.45, 0.75) * w;
            let ph = b.r(1.5, 3.0);
            let pr = b.r(0.5, 3.0);
            b.rounded(
                "pedestal",
                stand_mat,
                Axis::Y,
                [-pw / 2.0, 0.0, -fd / 2.0],
                [pw / 2.0, ph, fd / 2.0],
                pr,
            );
            let nw = b.r(0.15, 0.3) * w;
            b.cuboid(
                "neck",
                stand_mat,
                [-nw / 2.0, ph, back_z - 2.0],
                [nw / 2.0, yp + 3.0, back_z],
            );
        }
    }
    if stand != 1 && yp > 6.0 && b.chance(0.25) {
        let sw = b.r(0.5, 0.75) * w;
        let sh = b.r(3.0, 5.0).min(yp - 1.0);
        let sd = b.r(4.0, 7.0);
        let z0 = fd / 2.0 + 2.0;
        let bar_ = b.rounded(
            "soundbar",
            Mat::Dark,
            Axis::X,
            [-sw / 2.0, 0.0, z0],
            [sw / 2.0, sh, z0 + sd],
            1.0,
        );
        b.panel(
            "soundbar_grille",
            Mat::Metal,
            bar_,
            Face::Front,
            [-sw / 2.0 + 2.0, 0.8, sw / 2.0 - 2.0, sh - 0.8],
            0.4,
            0.2,
        );
    }
}

/// A retro CRT TV: a deep cabinet (a box, or a front box and a tapering tube housing)
/// with a rounded screen in a frame, knobs and a speaker grille beside or below it,
/// antennas on a dome, legs or feet.
fn crt_tv(b: &mut Builder) {
    let w = b.r(65.0, 90.0);
    let h = b.r(0.7, 0.88) * w;
    let tapered = b.chance(0.6);
    let d_front = if tapered {
        b.r(0.22, 0.38) * w
    } else {
        b.r(0.6, 0.9) * w
    };
    let d_back = if tapered { b.r(0.3, 0.5) * w } else { 0.0 };
    let depth = d_front + d_back;
    let body_mat = b.pick(&[
        Mat::Wood,
        Mat::WoodDark,
        Mat::Main,
        Mat::Dark,
        Mat::Light,
        Mat::Second,
    ]);
    let legs = b.chance(0.35);
    let y0 = if legs {
        b.r(6.0, 14.0)
    } else if b.chance(0.5) {
        b.r(1.0, 2.5)
    } else {
        0.0
    };
    let zf = depth / 2.0;
    let zf0 = zf - d_front;
    let corner = b.r(1.5, 0.08 * w);
    let cab = b.rounded(
        "cabinet",
        body_mat,
        Axis::Z,
        [-w / 2.0, y0, zf0],
        [w / 2.0, y0 + h, zf],
        corner,
    );
    if tapered {
        let k = b.r(0.45, 0.7);
        let (fw, fh) = (0.88 * w, 0.85 * h);
        let yc = y0 + 0.5 * h;
        let back = b.tapered(
            "tube_housing",
            body_mat,
            Axis::Z,
            [
                -k * fw / 2.0,
                yc - k * fh / 2.0,
                k * fw / 2.0,
                yc + k * fh / 2.0,
            ],
            -zf,
            zf0,
            1.0 / k,
        );
        if b.chance(0.5) {
            for j in 0..3 {
                let y = yc - 0.2 * k * fh + j as f64 * 0.2 * k * fh;
                b.panel(
                    &format!("vent_{j}"),
                    Mat::Dark,
                    back,
                    Face::Back,
                    [-0.3 * k * fw, y - 0.8, 0.3 * k * fw, y + 0.8],
                    0.8,
                    0.3,
                );
            }
        }
    } else if b.chance(0.5) {
        b.panel(
            "back_vents",
            Mat::Dark,
            cab,
            Face::Back,
            [-0.3 * w, y0 + 0.5 * h, 0.3 * w, y0 + 0.75 * h],
            1.0,
            0.3,
        );
    }
    if legs {
        let lr = b.r(1.2, 2.2);
        let inset = b.r(3.0, 8.0);
        let leg_mat = b.pick(&[Mat::WoodDark, Mat::Dark, Mat::Metal]);
        let zb = if tapered { zf0 + lr } else { -zf + inset };
        for (sx, z, name) in [
            (-1.0, zf - inset, "leg_fl"),
            (1.0, zf - inset, "leg_fr"),
            (-1.0, zb, "leg_bl"),
            (1.0, zb, "leg_br"),
        ] {
            let x = sx * (w / 2.0 - inset);
            b.cone(name, leg_mat, Axis::Y, [x, z], 0.6 * lr, lr, 0.0, y0);
        }
    } else if y0 > 0.0 {
        for (sx, name) in [(-1.0, "foot_l"), (1.0, "foot_r")] {
            let x = sx * (w / 2.0 - 8.0);
            b.cuboid(
                name,
                Mat::Dark,
                [x - 5.0, 0.0, zf - d_front + 1.0],
                [x + 5.0, y0, zf - 1.0],
            );
        }
    }
    // The screen and the controls beside it or below it.
    let side_controls = b.chance(0.6);
    let m = b.r(0.05, 0.08) * w;
    let cw = if side_controls {
        b.r(0.18, 0.25) * w
    } else {
        0.0
    };
    let cb = if side_controls {
        0.0
    } else {
        b.r(0.14, 0.2) * h
    };
    let sr = [-w / 2.0 + m, y0 + m + cb, w / 2.0 - m - cw, y0 + h - m];
    let frame_mat = b.pick(&[Mat::Dark, Mat::Light, Mat::Second, Mat::Metal]);
    let fr = b.panel(
        "screen_frame",
        frame_mat,
        cab,
        Face::Front,
        [sr[0] - 1.5, sr[1] - 1.5, sr[2] + 1.5, sr[3] + 1.5],
        0.12 * (sr[3] - sr[1]),
        0.5,
    );
    let rr = b.r(0.12, 0.25) * (sr[3] - sr[1]).min(sr[2] - sr[0]);
    screen(b, fr, sr, rr);
    let knob_mat = b.pick(&[Mat::Metal, Mat::Light, Mat::Dark, Mat::Accent]);
    let grille = b.chance(0.7);
    let kt = b.r(1.5, 3.0);
    if side_controls {
        let cx = w / 2.0 - m / 2.0 - cw / 2.0;
        let kr = b.r(0.22, 0.32) * cw;
        let n = b.int(1, 2);
        for k in 0..n {
            let y = y0 + h - m - kr - k as f64 * 2.6 * kr;
            b.knob(
                &format!("knob_{k}"),
                knob_mat,
                cab,
                Face::Front,
                [cx, y],
                kr,
                kt,
            );
        }
        if grille {
            let top = y0 + h - m - 2.0 * kr - (n as f64 - 1.0) * 2.6 * kr - 3.0;
            let slots = b.int(3, 5);
            for k in 0..slots {
                let y = y0 + m + k as f64 * (top - y0 - m) / slots as f64;
                if y + 1.0 > top {
                    break;
                }
                b.panel(
                    &format!("grille_{k}"),
                    Mat::Dark,
                    cab,
                    Face::Front,
                    [cx - 0.35 * cw, y, cx + 0.35 * cw, y + 1.0],
                    0.4,
                    0.3,
                );
            }
        }
    } else {
        let cy = y0 + m / 2.0 + cb / 2.0;
        let kr = (0.3 * cb).min(4.0);
        for (k, x) in [0.3, 0.4].iter().enumerate() {
            b.knob(
                &format!("knob_{k}"),
                knob_mat,
                cab,
                Face::Front,
                [x * w, cy],
                kr,
                kt,
            );
        }
        if grille {
            let slots = b.int(3, 6);
            for k in 0..slots {
                let x = -0.38 * w + k as f64 * 2.5;
                b.panel(
                    &format!("grille_{k}"),
                    Mat::Dark,
                    cab,
                    Face::Front,
                    [x, cy - 0.6 * kr, x + 1.0, cy + 0.6 * kr],
                    0.4,
                    0.3,
                );
            }
        }
    }
    // Antennas on a dome.
    if b.chance(0.8) {
        let top = y0 + h;
        let zc = zf - d_front / 2.0;
        let dr = b.r(4.0, 7.0);
        let dmat = b.pick(&[Mat::Dark, Mat::Metal, body_mat]);
        b.ellipsoid(
            "antenna_base",
            dmat,
            [0.0, top, zc],
            [dr, 0.55 * dr, 0.8 * dr.min(d_front / 2.0)],
        );
        let ah = b.r(0.35, 0.6) * h;
        let ang = b.r(18.0, 40.0).to_radians();
        let rod = b.r(0.6, 1.1);
        let p = [0.5, top + 0.3 * dr];
        let q = [0.5 + ah * ang.tan(), top + ah];
        let a = b.prism(
            "antenna_r",
            Mat::Metal,
            Axis::Z,
            bar(p, q, rod),
            zc - rod / 2.0,
            zc + rod / 2.0,
        );
        b.mirror_x(a, "antenna_l");
        if b.chance(0.6) {
            let tr = b.r(0.9, 1.6);
            let t = b.ellipsoid("antenna_tip_r", Mat::Metal, [q[0], q[1], zc], [tr, tr, tr]);
            b.mirror_x(t, "antenna_tip_l");
        }
    }
}

/// A desktop computer: a flat monitor on a neck and foot, an all-in-one on a slanted leg,
/// or a CRT monitor, with an optional keyboard, mouse and tower.
fn monitor(b: &mut Builder) {
    let kind = b.pick(&[0, 0, 1, 2]);
    let crt = kind == 2;
    let w = if crt {
        b.r(48.0, 60.0)
    } else {
        b.r(55.0, 70.0)
    };
    let aspect = if crt {
        b.r(1.1, 1.25)
    } else {
        b.pick(&[16.0 / 9.0, 16.0 / 10.0, 4.0 / 3.0])
    };
    let h = w / aspect;
    let body_mat = if crt {
        b.pick(&[
            Mat::Fixed(Rgba::rgb(0xE6, 0xDF, 0xC8)),
            Mat::Light,
            Mat::Main,
        ])
    } else {
        b.pick(&[Mat::Dark, Mat::Main, Mat::Metal, Mat::Light])
    };
    let t = match kind {
        0 => b.r(1.2, 3.0),
        1 => b.r(2.0, 4.0),
        _ => b.r(0.22, 0.3) * w,
    };
    let back_d = if crt { b.r(0.45, 0.65) * w } else { 0.0 };
    let yp = match kind {
        0 => b.r(8.0, 16.0),
        1 => b.r(7.0, 12.0),
        _ => b.r(3.0, 6.0),
    };
    // The panel's front at z = zp; everything else placed from it.
    let zp = if crt { back_d / 2.0 } else { 8.0 };
    let chin = if kind == 1 { b.r(0.12, 0.2) * h } else { 0.0 };
    let bezel_r = if crt { b.r(1.0, 4.0) } else { b.r(0.0, 1.5) };
    let panel = b.rounded(
        "bezel",
        body_mat,
        Axis::Z,
        [-w / 2.0, yp, zp - t],
        [w / 2.0, yp + h, zp],
        bezel_r,
    );
    let bw = if crt { b.r(3.0, 5.0) } else { b.r(0.8, 2.5) };
    if kind == 1 {
        // The all-in-one: a dark glass front over the panel, the chin below it.
        let glass = b.panel(
            "front_glass",
            Mat::Dark,
            panel,
            Face::Front,
            [-w / 2.0, yp + chin, w / 2.0, yp + h],
            0.0,
            0.2,
        );
        screen(
            b,
            glass,
            [-w / 2.0 + bw, yp + chin + bw, w / 2.0 - bw, yp + h - bw],
            0.0,
        );
        let lm = b.pick(&[Mat::Dark, Mat::Light, Mat::White]);
        b.knob(
            "logo",
            lm,
            panel,
            Face::Front,
            [0.0, yp + chin / 2.0],
            0.2 * chin,
            0.2,
        );
    } else {
        let r = if crt { 0.1 * h } else { 0.3 };
        let bottom = if crt { 2.0 * bw } else { bw };
        screen(
            b,
            panel,
            [-w / 2.0 + bw, yp + bottom, w / 2.0 - bw, yp + h - bw],
            r,
        );
        if crt {
            for k in 0..b.int(1, 3) {
                let x = w / 2.0 - bw - 2.0 - 3.0 * k as f64;
                b.knob(
                    &format!("button_{k}"),
                    Mat::Dark,
                    panel,
                    Face::Front,
                    [x, yp + bw],
                    0.8,
                    0.5,
                );
            }
        } else if b.chance(0.4) {
            b.knob(
                "power_light",
                Mat::Fixed(Rgba::rgb(0x77, 0xB2, 0x55)),
                panel,
                Face::Front,
                [w / 2.0 - bw - 2.0, yp + bw / 2.0],
                (0.3 * bw).max(0.4),
                0.2,
            );
        }
    }
    let mut back = zp - t;
    if crt {
        let k = b.r(0.45, 0.65);
        let yc = yp + 0.55 * h;
        let (fw, fh) = (0.9 * w, 0.85 * h);
        b.tapered(
            "tube_housing",
            body_mat,
            Axis::Z,
            [
                -k * fw / 2.0,
                yc - k * fh / 2.0,
                k * fw / 2.0,
                yc + k * fh / 2.0,
            ],
            back - back_d,
            back,
            1.0 / k,
        );
        // A swivel foot under the front box.
        let fr = b.r(0.25, 0.35) * w;
        b.elliptic_cylinder(
            "foot",
            body_mat,
            Axis::Y,
            [0.0, yp / 2.0, zp - t / 2.0],
            [fr, (0.8 * fr).min(t / 2.0 + 3.0)],
            yp,
        );
        back -= back_d;
    } else if kind == 0 && b.chance(0.6) {
        let hd = b.r(1.0, 2.5);
        let hw = b.r(0.4, 0.7) * w;
        let hh = b.r(0.4, 0.6) * h;
        b.rounded(
            "back_housing",
            body_mat,
            Axis::Z,
            [-hw / 2.0, yp + 0.25 * h, zp - t - hd],
            [hw / 2.0, yp + 0.25 * h + hh, zp - t],
            1.5,
        );
        back -= hd;
    }
    let stand_mat = b.pick(&[body_mat, Mat::Metal, Mat::Dark]);
    let fd = b.r(0.18, 0.3) * w;
    let foot_front = match kind {
        0 => {
            let nw = b.r(4.0, 8.0);
            let nd = b.r(2.0, 3.5);
            let fh = b.r(1.0, 2.0);
            let nz = back - nd / 2.0;
            b.rounded(
                "neck",
                stand_mat,
                Axis::Y,
                [-nw / 2.0, fh, nz - nd / 2.0],
                [nw / 2.0, yp + 0.4 * h, nz + nd / 2.0],
                0.8,
            );
            let fw = b.r(0.3, 0.45) * w;
            let fz = nz + b.r(0.0, 0.3) * fd;
            if b.chance(0.5) {
                b.elliptic_cylinder(
                    "foot",
                    stand_mat,
                    Axis::Y,
                    [0.0, fh / 2.0, fz],
                    [fw / 2.0, fd / 2.0],
                    fh,
                );
            } else {
                b.rounded(
                    "foot",
                    stand_mat,
                    Axis::Y,
                    [-fw / 2.0, 0.0, fz - fd / 2.0],
                    [fw / 2.0, fh, fz + fd / 2.0],
                    2.0,
                );
            }
            fz + fd / 2.0
        }
        1 => {
            let lw = b.r(0.2, 0.3) * w;
            let lt = b.r(1.5, 2.5);
            let fh = 1.0;
            let lean = b.r(0.2, 0.4);
            let top = [back - lt / 2.0, yp + 0.45 * h];
            let bot = [back - lean * (top[1] - fh), fh];
            b.prism(
                "leg",
                stand_mat,
                Axis::X,
                bar(bot, top, lt),
                -lw / 2.0,
                lw / 2.0,
            );
            let fz0 = bot[0] - 0.5 * fd;
            let fz1 = (zp - 1.0).max(bot[0] + 0.3 * fd);
            b.rounded(
                "foot",
                stand_mat,
                Axis::Y,
                [-lw / 2.0 - 1.0, 0.0, fz0],
                [lw / 2.0 + 1.0, fh, fz1],
                1.5,
            );
            fz1
        }
        _ => zp,
    };
    // A keyboard and a mouse in front.
    if b.chance(0.55) {
        let kw = b.r(0.65, 0.85) * w;
        let kd = b.r(0.24, 0.32) * kw;
        let kh = b.r(1.5, 2.5);
        let z0 = foot_front.max(zp) + b.r(3.0, 8.0);
        let kmat = b.pick(&[body_mat, Mat::Dark, Mat::Light, Mat::Metal]);
        let kb = b.rounded(
            "keyboard",
            kmat,
            Axis::Y,
            [-kw / 2.0, 0.0, z0],
            [kw / 2.0, kh, z0 + kd],
            1.0,
        );
        let key_mat = if kmat == Mat::Dark {
            b.pick(&[Mat::Metal, Mat::Light])
        } else {
            b.pick(&[Mat::Dark, Mat::Light, Mat::White, Mat::Metal])
        };
        let rows = b.int(3, 5);
        let m = 1.5;
        let rh = (kd - 2.0 * m) / rows as f64;
        for k in 0..rows {
            let z = z0 + m + k as f64 * rh;
            if k + 1 == rows {
                let sw = 0.45 * kw;
                b.panel(
                    "spacebar",
                    key_mat,
                    kb,
                    Face::Top,
                    [-sw / 2.0, z + 0.3, sw / 2.0, z + rh - 0.3],
                    0.3,
                    0.4,
                );
            } else {
                b.panel(
                    &format!("keys_{k}"),
                    key_mat,
                    kb,
                    Face::Top,
                    [-kw / 2.0 + m, z + 0.3, kw / 2.0 - m, z + rh - 0.3],
                    0.3,
                    0.4,
                );
            }
        }
        if b.chance(0.5) {
            let mx = kw / 2.0 + b.r(4.0, 8.0);
            b.ellipsoid("mouse", kmat, [mx, 1.6, z0 + kd / 2.0], [2.8, 1.6, 4.2]);
        }
    }
    // A tower beside the monitor.
    if b.chance(0.4) {
        let s = b.pick(&[1.0, -1.0]);
        let tw = b.r(0.22, 0.32) * w;
        let th = b.r(0.75, 1.0) * (yp + h);
        let td = b.r(0.6, 0.8) * w;
        let x0 = s * (w / 2.0 + b.r(3.0, 8.0));
        let (xa, xb) = if s > 0.0 {
            (x0, x0 + tw)
        } else {
            (x0 - tw, x0)
        };
        let zc = zp - td / 2.0 + 2.0;
        let tmat = b.pick(&[body_mat, Mat::Dark, Mat::Light]);
        let tower = b.rounded(
            "tower",
            tmat,
            Axis::X,
            [xa, 0.0, zc - td / 2.0],
            [xb, th, zc + td / 2.0],
            1.0,
        );
        let bay_mat = if tmat == Mat::Dark {
            Mat::Metal
        } else {
            Mat::Dark
        };
        for k in 0..b.int(1, 2) {
            let y = th - 4.0 - k as f64 * 4.5;
            b.panel(
                &format!("drive_bay_{k}"),
                bay_mat,
                tower,
                Face::Front,
                [xa + 0.15 * tw, y - 3.0, xb - 0.15 * tw, y],
                0.3,
                0.3,
            );
        }
        let pm = b.pick(&[Mat::Accent, Mat::Light, Mat::Metal]);
        b.knob(
            "power_button",
            pm,
            tower,
            Face::Front,
            [0.5 * (xa + xb), th - 15.0],
            (0.15 * tw).max(1.0),
            0.5,
        );
        if b.chance(0.5) {
            let face = if s > 0.0 { Face::Right } else { Face::Left };
            b.panel(
                "tower_vent",
                Mat::Dark,
                tower,
                face,
                [zc - 0.3 * td, 0.3 * th, zc + 0.1 * td, 0.6 * th],
                1.0,
                0.3,
            );
        }
    }
}

/// A laptop: a base with a keyboard of key rows and a touchpad on its top, and a lid
/// opened 90–120° (a thin tilted box swept along X) with its screen a plate on its inner
/// face; optional hinge, logo on the back, ports on the sides.
fn laptop(b: &mut Builder) {
    let w = b.r(80.0, 100.0);
    let d = b.r(0.62, 0.72) * w;
    let bt = b.r(2.5, 4.5);
    let lt = b.r(1.2, 2.4);
    let body_mat = b.pick(&[Mat::Main, Mat::Metal, Mat::Dark, Mat::Light, Mat::Second]);
    let corner = b.r(1.0, 3.5);
    let base = b.rounded(
        "base",
        body_mat,
        Axis::Y,
        [-w / 2.0, 0.0, -d / 2.0],
        [w / 2.0, bt, d / 2.0],
        corner,
    );
    // The keyboard well and its key rows, the touchpad in front of it.
    let kw = b.r(0.82, 0.9) * w;
    let k0 = -d / 2.0 + b.r(0.05, 0.09) * d;
    let k1 = k0 + b.r(0.42, 0.5) * d;
    let well_mat = if body_mat == Mat::Dark {
        b.pick(&[Mat::Dark, Mat::Metal])
    } else {
        Mat::Dark
    };
    let well = b.panel(
        "keyboard",
        well_mat,
        base,
        Face::Top,
        [-kw / 2.0, k0, kw / 2.0, k1],
        0.5,
        0.2,
    );
    let key_mat = if well_mat == Mat::Dark && body_mat != Mat::Dark {
        b.pick(&[Mat::Dark, Mat::Metal])
    } else {
        b.pick(&[Mat::Light, Mat::Metal, Mat::White])
    };
    let key_mat = if key_mat == well_mat {
        Mat::Metal
    } else {
        key_mat
    };
    let rows = b.int(4, 6);
    let rh = (k1 - k0 - 1.0) / rows as f64;
    for k in 0..rows {
        let z = k0 + 0.5 + k as f64 * rh;
        if k + 1 == rows {
            let sw = b.r(0.35, 0.5) * kw;
            b.panel(
                "spacebar",
                key_mat,
                well,
                Face::Top,
                [-sw / 2.0, z + 0.25, sw / 2.0, z + rh - 0.25],
                0.3,
                0.2,
            );
            for (sx, name) in [(-1.0, "keys_l"), (1.0, "keys_r")] {
                let (a, c) = (sx * (sw / 2.0 + 0.6), sx * (kw / 2.0 - 0.6));
                b.panel(
                    name,
                    key_mat,
                    well,
                    Face::Top,
                    [a.min(c), z + 0.25, a.max(c), z + rh - 0.25],
                    0.3,
                    0.2,
                );
            }
        } else {
            b.panel(
                &format!("keys_{k}"),
                key_mat,
                well,
                Face::Top,
                [-kw / 2.0 + 0.6, z + 0.25, kw / 2.0 - 0.6, z + rh - 0.25],
                0.3,
                0.2,
            );
        }
    }
    let tw = b.r(0.28, 0.4) * w;
    let tz0 = k1 + b.r(0.04, 0.07) * d;
    let tz1 = d / 2.0 - b.r(0.05, 0.08) * d;
    let pad_mat = b.pick(&[Mat::Second, Mat::Light, Mat::Dark, Mat::Metal]);
    let pad_mat = if pad_mat == body_mat {
        Mat::Dark
    } else {
        pad_mat
    };
    b.panel(
        "touchpad",
        pad_mat,
        base,
        Face::Top,
        [-tw / 2.0, tz0, tw / 2.0, tz1],
        1.0,
        0.2,
    );
    // The lid, opened by `angle` from the base: its inner face runs from the hinge along
    // `dir`, its body behind it.
    let angle = b.r(90.0, 120.0).to_radians();
    let dir = [angle.cos(), angle.sin()];
    let n = [angle.sin(), -angle.cos()];
    let len = d - b.r(0.0, 4.0);
    let p0 = [-d / 2.0 + lt, bt];
    let at = |s: f64, off: f64| {
        [
            p0[0] + s * dir[0] + off * n[0],
            p0[1] + s * dir[1] + off * n[1],
        ]
    };
    let sb = b.r(1.0, 3.5);
    let s0 = b.r(2.5, 5.0);
    let s1 = b.r(1.0, 3.0);
    let webcam = s1 > 1.8 && b.chance(0.5);
    // The lid is cut across where details start or end, so that the piece under each
    // detail spans exactly the detail's length along the lid: a tilted plate is painted
    // by its nearest point, and a detail must be nearer than the piece it sits on (so no
    // logo on the back: the piece behind the screen must span the screen).
    let sc = len - s1 / 2.0 - 0.4;
    let mut cuts = vec![0.0, s0, len - s1];
    if webcam {
        cuts.push(sc);
    }
    cuts.push(len);
    for (k, c) in cuts.windows(2).enumerate() {
        let name = match k {
            0 => "lid_chin".to_string(),
            _ if c[1] == len => "lid_top".to_string(),
            _ => format!("lid_{k}"),
        };
        b.prism(
            &name,
            body_mat,
            Axis::X,
            vec![at(c[0], 0.0), at(c[0], -lt), at(c[1], -lt), at(c[1], 0.0)],
            -w / 2.0,
            w / 2.0,
        );
    }
    let sm = screen_mat(b);
    b.prism(
        "screen",
        sm,
        Axis::X,
        vec![
            at(s0, 0.0),
            at(len - s1, 0.0),
            at(len - s1, 0.3),
            at(s0, 0.3),
        ],
        -w / 2.0 + sb,
        w / 2.0 - sb,
    );
    if webcam {
        b.prism(
            "webcam",
            Mat::Dark,
            Axis::X,
            vec![
                at(sc, 0.0),
                at(sc + 0.8, 0.0),
                at(sc + 0.8, 0.2),
                at(sc, 0.2),
            ],
            -0.4,
            0.4,
        );
    }
    if b.chance(0.5) {
        b.cylinder(
            "hinge",
            Mat::Dark,
            Axis::X,
            [0.0, bt, -d / 2.0 + 0.5 * lt],
            0.7 * lt.max(bt * 0.6),
            0.6 * w,
        );
    }
    if b.chance(0.5) {
        for (face, name, z) in [
            (Face::Left, "port_l", -0.15 * d),
            (Face::Right, "port_r", -0.05 * d),
        ] {
            let pw = b.r(2.0, 4.0);
            b.panel(
                name,
                Mat::Dark,
                base,
                face,
                [z - pw / 2.0, 0.3 * bt, z + pw / 2.0, 0.7 * bt],
                0.2,
                0.2,
            );
        }
    }
}

/// A driver: a surround ring, its cone and a dust cap, on face `Front` of `on`.
fn driver(b: &mut Builder, name: &str, on: usize, c: [f64; 2], r: f64, ring: Mat, cone: Mat) {
    let zf = b.bounds(on).1[2];
    b.tube(
        &format!("{name}_ring"),
        ring,
        Axis::Z,
        [c[0], c[1], zf + 0.4],
        r,
        0.82 * r,
        0.8,
    );
    let cn = b.knob(
        &format!("{name}_cone"),
        cone,
        on,
        Face::Front,
        c,
        0.84 * r,
        0.4,
    );
    b.knob(
        &format!("{name}_cap"),
        ring,
        cn,
        Face::Front,
        c,
        0.3 * r,
        0.6,
    );
}

/// A speaker: a cabinet with woofers, a tweeter and a port (or a cloth grille), on feet
/// or spikes; a portable cylinder with end caps; or a smart speaker, a cylinder or a
/// sphere with a light ring.
fn speaker(b: &mut Builder) {
    match b.pick(&[0, 0, 1, 2]) {
        0 => {
            let w = b.r(30.0, 45.0);
            let tall = b.chance(0.35);
            let h = if tall { b.r(2.2, 2.8) } else { b.r(1.3, 1.8) } * w;
            let d = b.r(0.8, 1.2) * w;
            let body_mat = b.pick(&[Mat::Wood, Mat::WoodDark, Mat::Dark, Mat::Main, Mat::Light]);
            let has_feet = b.chance(0.5);
            let y0 = if has_feet { b.r(1.5, 4.0) } else { 0.0 };
            if has_feet {
                let spikes = tall && b.chance(0.6);
                for (sx, sz, name) in [
                    (-1.0, 1.0, "foot_fl"),
                    (1.0, 1.0, "foot_fr"),
                    (-1.0, -1.0, "foot_bl"),
                    (1.0, -1.0, "foot_br"),
                ] {
                    let (x, z) = (sx * (w / 2.0 - 3.0), sz * (d / 2.0 - 3.0));
                    if spikes {
                        b.cone(name, Mat::Metal, Axis::Y, [x, z], 0.3, 2.0, 0.0, y0);
                    } else {
                        b.cylinder(name, Mat::Dark, Axis::Y, [x, y0 / 2.0, z], 2.0, y0);
                    }
                }
            }
            let corner = b.r(0.0, 3.0);
            let cab = b.rounded(
                "cabinet",
                body_mat,
                Axis::Z,
                [-w / 2.0, y0, -d / 2.0],
                [w / 2.0, y0 + h, d / 2.0],
                corner,
            );
            let baffle_mat = b.pick(&[body_mat, Mat::Dark, Mat::Second]);
            let m = b.r(0.0, 2.0);
            let baffle = b.panel(
                "baffle",
                baffle_mat,
                cab,
                Face::Front,
                [-w / 2.0 + m, y0 + m, w / 2.0 - m, y0 + h - m],
                corner,
                0.4,
            );
            if b.chance(0.25) {
                // A cloth grille over the drivers, a logo on it.
                let g = b.panel(
                    "grille",
                    Mat::Dark,
                    baffle,
                    Face::Front,
                    [-w / 2.0 + 2.0, y0 + 2.0, w / 2.0 - 2.0, y0 + h - 2.0],
                    2.0,
                    0.8,
                );
                b.panel(
                    "logo",
                    Mat::Metal,
                    g,
                    Face::Front,
                    [-3.0, y0 + 4.0, 3.0, y0 + 5.0],
                    0.3,
                    0.2,
                );
            } else {
                let ring = b.pick(&[Mat::Metal, Mat::Dark, Mat::Light]);
                let cone = b.pick(&[Mat::Dark, Mat::Second, Mat::Light]);
                let cone = if cone == ring { Mat::Dark } else { cone };
                let rw = b.r(0.36, 0.44) * w;
                let n = if tall { b.int(1, 2) } else { 1 };
                let tr = b.r(0.1, 0.14) * w;
                let mut y = y0 + h - 3.0 - tr;
                driver(b, "tweeter", baffle, [0.0, y], tr, ring, Mat::Dark);
                y -= tr + 2.0;
                for k in 0..n {
                    let c = [0.0, y - rw];
                    driver(b, &format!("woofer_{k}"), baffle, c, rw, ring, cone);
                    y -= 2.0 * rw + 2.0;
                }
                if b.chance(0.6) && y - y0 > 6.0 {
                    let pr = b.r(2.0, 3.5).min(0.3 * (y - y0));
                    b.knob(
                        "port",
                        Mat::Dark,
                        baffle,
                        Face::Front,
                        [0.0, y0 + 0.5 * (y - y0)],
                        pr,
                        0.3,
                    );
                }
            }
            if b.chance(0.5) {
                b.panel(
                    "terminals",
                    Mat::Dark,
                    cab,
                    Face::Back,
                    [-6.0, y0 + 0.15 * h, 6.0, y0 + 0.15 * h + 6.0],
                    0.5,
                    0.6,
                );
            }
        }
        1 => {
            // A portable speaker: a cylinder lying along X with end caps.
            let len = b.r(60.0, 95.0);
            let r = b.r(0.18, 0.28) * len;
            let foot = b.r(0.5, 1.5);
            let cy = 1.04 * r + foot;
            let body_mat = b.pick(&[Mat::Main, Mat::Accent, Mat::Dark, Mat::Second]);
            let body = b.cylinder("body", body_mat, Axis::X, [0.0, cy, 0.0], r, len);
            let cap_mat = b.pick(&[Mat::Dark, Mat::Second, Mat::Metal]);
            let cap_mat = if cap_mat == body_mat {
                Mat::Dark
            } else {
                cap_mat
            };
            let cl = b.r(2.0, 5.0);
            let cap = b.cylinder(
                "cap_r",
                cap_mat,
                Axis::X,
                [len / 2.0 + cl / 2.0 - 1.0, cy, 0.0],
                r * 1.04,
                cl,
            );
            b.mirror_x(cap, "cap_l");
            if b.chance(0.7) {
                let pr = b.r(0.5, 0.75) * r;
                let pm = b.pick(&[Mat::Metal, Mat::Accent, Mat::Dark]);
                let p = b.knob("radiator_r", pm, cap, Face::Right, [0.0, cy], pr, 0.5);
                b.mirror_x(p, "radiator_l");
            }
            b.cuboid(
                "foot",
                Mat::Dark,
                [-0.35 * len, 0.0, -0.3 * r],
                [0.35 * len, foot + 0.2 * r, 0.3 * r],
            );
            let n = b.int(2, 4);
            for k in 0..n {
                let x = (k as f64 - (n as f64 - 1.0) / 2.0) * 5.0;
                b.knob(
                    &format!("button_{k}"),
                    Mat::Light,
                    body,
                    Face::Top,
                    [x, 0.0],
                    1.4,
                    0.5,
                );
            }
            if b.chance(0.6) {
                b.panel(
                    "logo",
                    Mat::White,
                    body,
                    Face::Front,
                    [-6.0, cy - 1.0, 6.0, cy + 1.0],
                    0.5,
                    0.3,
                );
            }
        }
        _ => {
            // A smart speaker: a fabric cylinder or sphere with a light ring on top.
            let sphere = b.chance(0.35);
            let body_mat = b.pick(&[Mat::Main, Mat::Dark, Mat::Light, Mat::Second]);
            let ring_mat = b.pick(&[
                Mat::Fixed(Rgba::rgb(0x55, 0xAC, 0xEE)),
                Mat::Fixed(Rgba::rgb(0x61, 0xB2, 0xE4)),
                Mat::Accent,
            ]);
            if sphere {
                let r = b.r(30.0, 45.0);
                let base_h = b.r(2.0, 5.0);
                b.cylinder(
                    "base",
                    Mat::Dark,
                    Axis::Y,
                    [0.0, base_h / 2.0, 0.0],
                    0.5 * r,
                    base_h,
                );
                let squash = b.r(0.85, 1.0);
                let body = b.ellipsoid(
                    "body",
                    body_mat,
                    [0.0, 0.4 * base_h + squash * r, 0.0],
                    [r, squash * r, r],
                );
                let top = b.bounds(body).1[1];
                b.panel(
                    "light_ring",
                    ring_mat,
                    body,
                    Face::Front,
                    [-0.4 * r, top - 1.4 * r, 0.4 * r, top - 1.3 * r],
                    0.05 * r,
                    0.3,
                );
                let _ = top;
            } else {
                let r = b.r(15.0, 24.0);
                let h = b.r(1.2, 2.4) * 2.0 * r;
                let body = b.cylinder("body", body_mat, Axis::Y, [0.0, h / 2.0, 0.0], r, h);
                let cap_mat = b.pick(&[Mat::Dark, Mat::Light, Mat::Metal]);
                let ct = b.r(1.0, 3.0);
                b.cylinder(
                    "top",
                    cap_mat,
                    Axis::Y,
                    [0.0, h + ct / 2.0, 0.0],
                    r * 0.99,
                    ct,
                );
                b.tube(
                    "light_ring",
                    ring_mat,
                    Axis::Y,
                    [0.0, h + ct + 0.15, 0.0],
                    0.75 * r,
                    0.6 * r,
                    0.3,
                );
                if b.chance(0.6) {
                    let lm = b.pick(&[Mat::Dark, Mat::Light]);
                    b.panel(
                        "logo",
                        lm,
                        body,
                        Face::Front,
                        [-3.0, 0.15 * h, 3.0, 0.15 * h + 1.2],
                        0.5,
                        0.3,
                    );
                }
            }
        }
    }
}

/// A printer: a body with an output slot and tray carrying a printed sheet, a paper input
/// tray tilted up at the back (an inkjet) or a scanner lid and paper drawer (an office
/// printer), buttons and a small display on top.
fn printer(b: &mut Builder) {
    let w = b.r(70.0, 95.0);
    let d = b.r(0.55, 0.75) * w;
    let h = b.r(0.28, 0.45) * w;
    let office = b.chance(0.45);
    let body_mat = b.pick(&[Mat::Main, Mat::Light, Mat::Dark, Mat::Metal, Mat::Main]);
    let body_r = b.r(1.0, 4.0);
    let body = b.rounded(
        "body",
        body_mat,
        Axis::X,
        [-w / 2.0, 0.0, -d / 2.0],
        [w / 2.0, h, d / 2.0],
        body_r,
    );
    let trim = if body_mat == Mat::Dark {
        b.pick(&[Mat::Metal, Mat::Second])
    } else {
        b.pick(&[Mat::Dark, Mat::Second, Mat::Metal])
    };
    // The output slot on the front, its tray and a sheet on it.
    let sw = b.r(0.55, 0.7) * w;
    let sy = if office {
        b.r(0.55, 0.7) * h
    } else {
        b.r(0.35, 0.5) * h
    };
    let slot_h = b.r(2.0, 4.0);
    let slot = b.panel(
        "output_slot",
        Mat::Dark,
        body,
        Face::Front,
        [-sw / 2.0, sy, sw / 2.0, sy + slot_h],
        0.5,
        0.3,
    );
    let _ = slot;
    let tray_d = b.r(0.2, 0.35) * d;
    let tray_t = b.r(0.8, 1.5);
    let tray = b.cuboid(
        "output_tray",
        trim,
        [-sw / 2.0 - 1.0, sy - tray_t, d / 2.0],
        [sw / 2.0 + 1.0, sy, d / 2.0 + tray_d],
    );
    let paper_w = b.r(0.45, 0.55) * w;
    if b.chance(0.75) {
        let pl = tray_d + b.r(2.0, 8.0);
        let sheet = b.cuboid(
            "sheet_out",
            PAPER,
            [-paper_w / 2.0, sy, d / 2.0 - 1.0],
            [paper_w / 2.0, sy + 0.3, d / 2.0 + pl],
        );
        if b.chance(0.6) {
            for k in 0..3 {
                let z = d / 2.0 + 2.0 + k as f64 * 0.2 * pl;
                b.panel(
                    &format!("print_line_{k}"),
                    Mat::Dark,
                    sheet,
                    Face::Top,
                    [-0.35 * paper_w, z, 0.25 * paper_w - k as f64 * 2.0, z + 0.8],
                    0.0,
                    0.05,
                );
            }
        }
    }
    let _ = tray;
    if office {
        // A scanner lid on top and a paper drawer below.
        let lid_t = b.r(2.0, 4.0);
        let lid_mat = b.pick(&[body_mat, trim, Mat::Light]);
        b.rounded(
            "scanner_lid",
            lid_mat,
            Axis::X,
            [-w / 2.0 + 0.5, h, -d / 2.0 + 0.5],
            [w / 2.0 - 0.5, h + lid_t, d / 2.0 - 0.5],
            body_r.min(lid_t / 2.0),
        );
        let dh = b.r(0.2, 0.3) * h;
        let drawer = b.panel(
            "paper_drawer",
            body_mat,
            body,
            Face::Front,
            [-w / 2.0 + 3.0, 2.0, w / 2.0 - 3.0, 2.0 + dh],
            0.8,
            0.8,
        );
        b.panel(
            "drawer_grip",
            Mat::Dark,
            drawer,
            Face::Front,
            [-8.0, dh - 1.5, 8.0, dh + 0.5],
            0.8,
            0.3,
        );
        // A control panel on the front right, with a display and buttons.
        let cp = b.panel(
            "control_panel",
            trim,
            body,
            Face::Front,
            [sw / 2.0 + 3.0, sy - 2.0, w / 2.0 - 2.0, h - 2.0],
            1.0,
            0.5,
        );
        let cx = 0.5 * (sw / 2.0 + 3.0 + w / 2.0 - 2.0);
        b.panel(
            "display",
            Mat::Glass,
            cp,
            Face::Front,
            [cx - 3.0, h - 6.0, cx + 3.0, h - 3.0],
            0.3,
            0.2,
        );
        b.knob(
            "button",
            Mat::Accent,
            cp,
            Face::Front,
            [cx, sy + 1.0],
            1.2,
            0.5,
        );
    } else {
        // The input tray tilted up at the back with paper standing in it.
        let ang = b.r(55.0, 75.0).to_radians();
        let tl = b.r(0.45, 0.7) * d;
        let tt = b.r(0.8, 1.5);
        let p = [-d / 2.0 + 0.35 * d, h - 1.0];
        let q = [p[0] - tl * ang.cos(), p[1] + tl * ang.sin()];
        let tw = paper_w + b.r(4.0, 10.0);
        b.prism(
            "input_tray",
            trim,
            Axis::X,
            bar(p, q, tt),
            -tw / 2.0,
            tw / 2.0,
        );
        // The paper rests on the tray's front face.
        let off = tt / 2.0 + 0.2;
        let (nz, ny) = (ang.sin() * off, ang.cos() * off);
        // Paper on the tray spans the tray's length (a tilted plate is painted by its
        // nearest point); what sticks out above it is a piece of its own.
        b.prism(
            "paper",
            PAPER,
            Axis::X,
            bar([p[0] + nz, p[1] + ny], [q[0] + nz, q[1] + ny], 0.4),
            -paper_w / 2.0,
            paper_w / 2.0,
        );
        let extra = b.r(0.0, 0.35) * tl;
        if extra > 2.0 {
            let q2 = [
                p[0] - (tl + extra) * ang.cos(),
                p[1] + (tl + extra) * ang.sin(),
            ];
            b.prism(
                "paper_top",
                PAPER,
                Axis::X,
                bar([q[0] + nz, q[1] + ny], [q2[0] + nz, q2[1] + ny], 0.4),
                -paper_w / 2.0,
                paper_w / 2.0,
            );
        }
        // Buttons and a display on the top, at the front right.
        let n = b.int(2, 4);
        let bm = b.pick(&[Mat::Accent, Mat::Light, Mat::Dark]);
        for k in 0..n {
            let x = w / 2.0 - 5.0 - k as f64 * 4.0;
            b.knob(
                &format!("button_{k}"),
                bm,
                body,
                Face::Top,
                [x, d / 2.0 - 5.0],
                1.3,
                0.5,
            );
        }
        if b.chance(0.6) {
            b.panel(
                "display",
                Mat::Glass,
                body,
                Face::Top,
                [
                    -w / 2.0 + 5.0,
                    d / 2.0 - 8.0,
                    -w / 2.0 + 15.0,
                    d / 2.0 - 3.0,
                ],
                0.5,
                0.3,
            );
        }
    }
    if b.chance(0.5) {
        b.knob(
            "power_light",
            Mat::Fixed(Rgba::rgb(0x77, 0xB2, 0x55)),
            body,
            Face::Front,
            [-w / 2.0 + 5.0, 0.8 * h],
            0.8,
            0.3,
        );
    }
    if b.chance(0.5) {
        for (face, name) in [(Face::Left, "vent_l"), (Face::Right, "vent_r")] {
            b.panel(
                name,
                Mat::Dark,
                body,
                face,
                [-0.2 * d, 0.3 * h, 0.2 * d, 0.45 * h],
                0.5,
                0.3,
            );
        }
    }
}
