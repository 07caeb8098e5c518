//! Hand tools: hammers, wrenches, screwdrivers, saws, axes and paintbrushes, lying in the
//! XY plane as clipart draws them from the front (a few units thick along Z), handles
//! round or rounded, heads of metal.

use crate::object::{Builder, Face};
use crate::palette::{Mat, Theme};
use crate::solid::{Axis, Profile, Solid};

use super::Category;

pub(super) const CATEGORIES: &[Category] = &[
    Category::new("hammer", "tools", Theme::Bright, hammer),
    Category::new("wrench", "tools", Theme::Bright, wrench),
    Category::new("screwdriver", "tools", Theme::Bright, screwdriver),
    Category::new("saw", "tools", Theme::Bright, saw),
    Category::new("axe", "tools", Theme::Bright, axe),
    Category::new("paintbrush", "tools", Theme::Bright, paintbrush),
];

/// An elliptic rod along `axis` (profile centre `c`, semi-axes `r`) from `lo` to `hi`,
/// its section scaled by `taper` at `hi`.
#[allow(clippy::too_many_arguments)]
fn rod(
    b: &mut Builder,
    name: &str,
    mat: Mat,
    axis: Axis,
    c: [f64; 2],
    r: [f64; 2],
    lo: f64,
    hi: f64,
    taper: f64,
) -> usize {
    b.solid(
        name,
        mat,
        Solid::Prism {
            axis,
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

/// A rounded-rectangle section along `axis` from `lo` to `hi`, scaled by `taper` at `hi`.
#[allow(clippy::too_many_arguments)]
fn slab(
    b: &mut Builder,
    name: &str,
    mat: Mat,
    axis: Axis,
    rect: [f64; 4],
    r: f64,
    lo: f64,
    hi: f64,
    taper: f64,
) -> usize {
    b.solid(
        name,
        mat,
        Solid::Prism {
            axis,
            profile: Profile::round_rect(rect[0], rect[1], rect[2], rect[3], r),
            lo,
            hi,
            taper,
        },
    )
}

/// Points of a circular arc about `c`, angles in degrees from `a0` to `a1`.
fn arc(c: [f64; 2], r: f64, a0: f64, a1: f64, n: usize) -> Vec<[f64; 2]> {
    (0..=n)
        .map(|k| {
            let a = (a0 + (a1 - a0) * k as f64 / n as f64).to_radians();
            [c[0] + r * a.cos(), c[1] + r * a.sin()]
        })
        .collect()
}

/// Rotates points about `c` by `deg` degrees.
fn rotated(pts: Vec<[f64; 2]>, c: [f64; 2], deg: f64) -> Vec<[f64; 2]> {
    let (s, co) = deg.to_radians().sin_cos();
    pts.into_iter()
        .map(|p| {
            let (dx, dy) = (p[0] - c[0], p[1] - c[1]);
            [c[0] + co * dx - s * dy, c[1] + s * dx + co * dy]
        })
        .collect()
}

/// A hammer: a handle along Y (wooden, or a shaft with a rubber grip) under a head along
/// X: a claw hammer, a ball-peen hammer, a mallet or a sledge.
fn hammer(b: &mut Builder) {
    let len = b.r(80.0, 100.0);
    let kind = b.pick(&[0, 0, 1, 2, 3]);
    let hw = b.r(6.5, 9.5);
    let hd = hw * b.r(0.7, 0.9);
    let head_h = match kind {
        2 => b.r(15.0, 22.0),
        3 => b.r(12.0, 17.0),
        _ => b.r(8.0, 11.5),
    };
    let hy = len - head_h / 2.0;
    // The handle, into the head's middle.
    let wooden = kind == 2 || b.chance(0.45);
    let taper = b.r(0.82, 0.95);
    let handle = if wooden {
        rod(
            b,
            "handle",
            Mat::Wood,
            Axis::Y,
            [0.0, 0.0],
            [hw / 2.0, hd / 2.0],
            0.0,
            hy,
            taper,
        )
    } else {
        let shaft = b.pick(&[Mat::Metal, Mat::Metal, Mat::Accent, Mat::Dark]);
        rod(
            b,
            "handle",
            shaft,
            Axis::Y,
            [0.0, 0.0],
            [hw / 2.0 * 0.9, hd / 2.0 * 0.9],
            0.0,
            hy,
            taper,
        )
    };
    if !wooden {
        // A rubber grip over the lower part of the shaft.
        let gl = b.r(0.38, 0.55) * hy;
        let grip = b.pick(&[Mat::Main, Mat::Main, Mat::Dark]);
        rod(
            b,
            "grip",
            grip,
            Axis::Y,
            [0.0, 0.0],
            [hw / 2.0 + 0.4, hd / 2.0 + 0.4],
            0.0,
            gl,
            0.92,
        );
        if b.chance(0.6) {
            let band = if grip == Mat::Dark {
                Mat::Main
            } else {
                Mat::Dark
            };
            let n = b.int(1, 3);
            let bh = b.r(1.2, 2.5);
            for k in 0..n {
                let y = gl * (0.2 + 0.65 * k as f64 / n.max(1) as f64);
                b.cylinder(
                    &format!("grip_band_{k}"),
                    band,
                    Axis::Y,
                    [0.0, y, 0.0],
                    hw / 2.0 + 0.8,
                    bh,
                );
            }
        }
    } else if b.chance(0.4) {
        b.knob(
            "hang_hole",
            Mat::Dark,
            handle,
            Face::Front,
            [0.0, 0.07 * len],
            hw * 0.22,
            0.3,
        );
    }
    let head_mat = if kind == 2 {
        b.pick(&[Mat::Wood, Mat::WoodDark, Mat::Dark, Mat::Main])
    } else {
        b.pick(&[Mat::Metal, Mat::Metal, Mat::Dark])
    };
    let head_d = (hd * 1.25).max(b.r(7.0, 10.0));
    match kind {
        0 | 1 => {
            // A block round the handle's end, a neck and a round striking face to the
            // right, a claw curving down or a ball to the left.
            let bw = hw * b.r(1.4, 1.9);
            let block = b.rounded(
                "head",
                head_mat,
                Axis::X,
                [-bw / 2.0, hy - head_h / 2.0, -head_d / 2.0],
                [bw / 2.0, hy + head_h / 2.0, head_d / 2.0],
                0.2 * head_h,
            );
            let reach = b.r(0.13, 0.2) * len;
            let face_l = b.r(3.0, 5.5);
            let neck_r = head_h * b.r(0.34, 0.42);
            let face_r = head_h * b.r(0.5, 0.6);
            let neck_l = reach - face_l;
            b.cylinder(
                "neck",
                head_mat,
                Axis::X,
                [bw / 2.0 + neck_l / 2.0 - 0.5, hy, 0.0],
                neck_r,
                neck_l + 1.0,
            );
            b.cylinder(
                "face",
                head_mat,
                Axis::X,
                [bw / 2.0 + neck_l + face_l / 2.0, hy, 0.0],
                face_r,
                face_l,
            );
            if kind == 0 {
                let ro = head_h * b.r(1.7, 2.6);
                let sweep = b.r(40.0, 62.0);
                let c = [-bw / 2.0 + 0.5, hy + head_h / 2.0 - ro];
                let n = 10;
                let mut pts = arc(c, ro, 90.0, 90.0 + sweep, n);
                for k in (0..=n).rev() {
                    let t = k as f64 / n as f64;
                    let ri = ro - head_h * (1.0 - 0.88 * t);
                    let a = (90.0 + sweep * t).to_radians();
                    pts.push([c[0] + ri * a.cos(), c[1] + ri * a.sin()]);
                }
                b.prism("claw", head_mat, Axis::Z, pts, -head_d * 0.4, head_d * 0.4);
            } else {
                let peen = b.r(0.08, 0.13) * len;
                let br = head_h * b.r(0.5, 0.62);
                b.cylinder(
                    "peen_neck",
                    head_mat,
                    Axis::X,
                    [-bw / 2.0 - peen / 2.0 + 0.5, hy, 0.0],
                    neck_r,
                    peen + 1.0,
                );
                b.ellipsoid("ball", head_mat, [-bw / 2.0 - peen, hy, 0.0], [br, br, br]);
            }
            if wooden {
                b.panel(
                    "handle_end",
                    Mat::Wood,
                    block,
                    Face::Top,
                    [
                        -hw / 2.0 * 0.8,
                        -hd / 2.0 * 0.8,
                        hw / 2.0 * 0.8,
                        hd / 2.0 * 0.8,
                    ],
                    hd * 0.3,
                    0.3,
                );
            }
        }
        2 => {
            // A mallet: a round head along X, caps on its ends.
            let ml = b.r(0.3, 0.45) * len;
            let r = head_h / 2.0;
            b.cylinder("head", head_mat, Axis::X, [0.0, hy, 0.0], r, ml);
            if b.chance(0.5) {
                let cap = b.pick(&[Mat::White, Mat::Dark, Mat::Light, Mat::Accent]);
                let cl = b.r(2.5, 5.0);
                b.cylinder(
                    "cap_r",
                    cap,
                    Axis::X,
                    [ml / 2.0 + cl / 2.0, hy, 0.0],
                    r * 0.95,
                    cl,
                );
                b.cylinder(
                    "cap_l",
                    cap,
                    Axis::X,
                    [-ml / 2.0 - cl / 2.0, hy, 0.0],
                    r * 0.95,
                    cl,
                );
            } else if b.chance(0.5) {
                for (sx, name) in [(1.0, "ring_r"), (-1.0, "ring_l")] {
                    b.cylinder(
                        name,
                        Mat::Metal,
                        Axis::X,
                        [sx * (ml / 2.0 - 2.5), hy, 0.0],
                        r + 0.4,
                        2.0,
                    );
                }
            }
        }
        _ => {
            // A sledge: a square head with polished faces.
            let sl = b.r(0.3, 0.42) * len;
            let head = b.rounded(
                "head",
                head_mat,
                Axis::X,
                [-sl / 2.0, hy - head_h / 2.0, -head_h / 2.0],
                [sl / 2.0, hy + head_h / 2.0, head_h / 2.0],
                0.15 * head_h,
            );
            let inset = 0.12 * head_h;
            let rect = [
                -head_h / 2.0 + inset,
                hy - head_h / 2.0 + inset,
                head_h / 2.0 - inset,
                hy + head_h / 2.0 - inset,
            ];
            b.panel("face_r", Mat::Light, head, Face::Right, rect, inset, 1.0);
            b.panel("face_l", Mat::Light, head, Face::Left, rect, inset, 1.0);
        }
    }
}

/// The outline of an open-end jaw: a disc of radius `r` about `c` with a slot `s` wide
/// opening towards `+b` rotated by `deg`.
fn open_jaw(c: [f64; 2], r: f64, s: f64, deg: f64) -> Vec<[f64; 2]> {
    let th = (s / 2.0 / r).acos().to_degrees();
    let mut pts = arc([0.0, 0.0], r, 180.0 - th, 360.0 + th, 24);
    let yb = 0.12 * r;
    pts.extend(arc([0.0, yb], s / 2.0, 0.0, -180.0, 8));
    let pts: Vec<[f64; 2]> = pts
        .into_iter()
        .map(|p| [p[0] + c[0], p[1] + c[1]])
        .collect();
    rotated(pts, c, deg)
}

/// A wrench lying flat: a combination wrench (open end and ring), a double open-end, a
/// double ring or an adjustable wrench, the handle with a recess or a grip.
fn wrench(b: &mut Builder) {
    let len = b.r(80.0, 100.0);
    let kind = b.int(0, 3);
    let t = b.r(2.5, 4.5);
    let mat = Mat::Metal;
    let detail = b.pick(&[Mat::Light, Mat::Dark, Mat::Light]);
    if kind == 3 {
        // Adjustable: a wide handle with a hanging hole, a big head with a worm.
        let hw = b.r(9.0, 13.0);
        let rt = hw * b.r(1.25, 1.5);
        let yt = len - rt * 0.95;
        let hole = hw * b.r(0.18, 0.26);
        let handle = b.sweep(
            "handle",
            mat,
            Axis::Z,
            Profile::holed(
                Profile::round_rect(-hw / 2.0, 0.0, hw / 2.0, yt, hw / 2.0),
                Profile::circle([0.0, hw * 0.6], hole),
            ),
            -t * 0.45,
            t * 0.45,
        );
        let tilt = b.pick(&[-15.0, 15.0, 0.0]);
        let s = rt * b.r(0.85, 1.05);
        let head = b.prism(
            "head",
            mat,
            Axis::Z,
            open_jaw([0.0, yt], rt, s, tilt),
            -t / 2.0,
            t / 2.0,
        );
        let wy = yt + 0.12 * rt - s / 2.0 - 0.18 * rt;
        b.cylinder("worm", detail, Axis::X, [0.0, wy, 0.0], t * 0.62, rt * 0.55);
        b.panel(
            "jaw_line",
            Mat::Dark,
            head,
            Face::Front,
            [-rt * 0.6, wy + t * 0.62, rt * 0.6, wy + t * 0.62 + 0.6],
            0.0,
            0.2,
        );
        if b.chance(0.55) {
            let grip = b.pick(&[Mat::Main, Mat::Main, Mat::Dark]);
            let gl = b.r(0.4, 0.55) * yt;
            b.rounded(
                "grip",
                grip,
                Axis::Z,
                [-hw / 2.0 - 0.6, hw * 1.2, -t / 2.0 - 0.6],
                [hw / 2.0 + 0.6, hw * 1.2 + gl, t / 2.0 + 0.6],
                hw / 2.0,
            );
        } else {
            b.panel(
                "recess",
                detail,
                handle,
                Face::Front,
                [-hw * 0.25, hw * 1.3, hw * 0.25, yt - rt * 1.1],
                hw * 0.25,
                0.3,
            );
            b.panel(
                "recess_back",
                detail,
                handle,
                Face::Back,
                [-hw * 0.25, hw * 1.3, hw * 0.25, yt - rt * 1.1],
                hw * 0.25,
                0.3,
            );
        }
        return;
    }
    let hw = b.r(6.5, 10.0);
    let rt = hw * b.r(1.05, 1.4);
    let rb = hw * b.r(0.85, 1.15);
    let tilt = b.pick(&[0.0, 15.0, -15.0]);
    let s_bottom = rb * b.r(0.8, 1.0);
    // A bottom jaw pointing down stands on its lowest tip.
    let yb = if kind == 1 {
        -open_jaw([0.0, 0.0], rb, s_bottom, 180.0 - tilt)
            .iter()
            .map(|p| p[1])
            .fold(f64::INFINITY, f64::min)
    } else {
        rb
    };
    let yt = len - rt;
    let shrink = b.r(0.75, 0.95);
    let handle = b.prism(
        "handle",
        mat,
        Axis::Z,
        vec![
            [-hw / 2.0, yb],
            [hw / 2.0, yb],
            [hw / 2.0 * shrink, yt],
            [-hw / 2.0 * shrink, yt],
        ],
        -t * 0.4,
        t * 0.4,
    );
    // The top end.
    if kind == 2 {
        b.tube("ring_top", mat, Axis::Z, [0.0, yt, 0.0], rt, rt * 0.55, t);
    } else {
        let s = rt * b.r(0.8, 1.0);
        b.prism(
            "jaw_top",
            mat,
            Axis::Z,
            open_jaw([0.0, yt], rt, s, tilt),
            -t / 2.0,
            t / 2.0,
        );
    }
    // The bottom end.
    if kind == 1 {
        b.prism(
            "jaw_bottom",
            mat,
            Axis::Z,
            open_jaw([0.0, yb], rb, s_bottom, 180.0 - tilt),
            -t / 2.0,
            t / 2.0,
        );
    } else {
        let hole = b.r(0.5, 0.6);
        b.tube(
            "ring_bottom",
            mat,
            Axis::Z,
            [0.0, yb, 0.0],
            rb,
            rb * hole,
            t,
        );
    }
    if b.chance(0.6) {
        let rect = [-hw * 0.22, yb + rb + 1.5, hw * 0.22, yt - rt - 1.5];
        b.panel("recess", detail, handle, Face::Front, rect, hw * 0.2, 0.3);
        b.panel(
            "recess_back",
            detail,
            handle,
            Face::Back,
            rect,
            hw * 0.2,
            0.3,
        );
    } else if b.chance(0.5) {
        let y = b.r(0.35, 0.6) * len;
        b.panel(
            "size_mark",
            Mat::Dark,
            handle,
            Face::Front,
            [-hw * 0.2, y, hw * 0.2, y + hw * 0.5],
            0.3,
            0.2,
        );
    }
}

/// A screwdriver: a round, hexagonal or bulbous handle with grip bands, a collar, a
/// shaft and a flat or cross tip.
fn screwdriver(b: &mut Builder) {
    let len = b.r(80.0, 100.0);
    let hl = b.r(0.34, 0.48) * len;
    let hr = b.r(5.5, 8.5);
    let style = b.int(0, 2);
    let hmat = b.pick(&[Mat::Main, Mat::Main, Mat::Accent, Mat::Dark]);
    let band_mat = if hmat == Mat::Dark {
        Mat::Main
    } else {
        b.pick(&[Mat::Dark, Mat::Second, Mat::White, Mat::Accent])
    };
    let neck = b.r(0.12, 0.2) * hl;
    let body_top = hl - neck;
    // Radius of the handle at height y (for bands round it).
    let radius_at: Box<dyn Fn(f64) -> f64> = match style {
        0 => {
            let cap = hr * 0.55;
            b.ellipsoid("handle_end", hmat, [0.0, cap, 0.0], [hr, cap, hr]);
            b.cylinder(
                "handle",
                hmat,
                Axis::Y,
                [0.0, (cap + body_top) / 2.0, 0.0],
                hr,
                body_top - cap,
            );
            Box::new(move |_| hr)
        }
        1 => {
            let pts: Vec<[f64; 2]> = (0..6)
                .map(|k| {
                    let a = (30.0 + 60.0 * k as f64).to_radians();
                    [hr * a.cos(), hr * a.sin()]
                })
                .collect();
            b.prism("handle", hmat, Axis::Y, pts, 0.0, body_top);
            Box::new(move |_| hr)
        }
        _ => {
            let a = 0.5 * body_top + 0.1 * hl;
            let cy = a;
            let rr = hr * 1.08;
            b.ellipsoid("handle", hmat, [0.0, cy, 0.0], [rr, a, rr]);
            Box::new(move |y: f64| {
                let u = ((y - cy) / a).clamp(-1.0, 1.0);
                rr * (1.0 - u * u).max(0.0).sqrt()
            })
        }
    };
    // Bands round the grip, or a two-tone upper part.
    let bands = b.int(0, 3);
    let bh = b.r(1.5, 3.5);
    for k in 0..bands {
        let y = body_top * (0.25 + 0.55 * k as f64 / bands.max(1) as f64);
        let r = radius_at(y) + 0.4;
        b.cylinder(
            &format!("grip_band_{k}"),
            band_mat,
            Axis::Y,
            [0.0, y, 0.0],
            r,
            bh,
        );
    }
    let sr = b.r(1.2, 2.0);
    // The collar narrowing to the shaft.
    let collar_mat = b.pick(&[hmat, Mat::Second, Mat::Metal]);
    b.cone(
        "collar",
        collar_mat,
        Axis::Y,
        [0.0, 0.0],
        radius_at(body_top).max(hr * 0.6) * 0.85,
        sr * 1.6,
        body_top - 0.5,
        hl,
    );
    if b.chance(0.5) {
        b.cylinder(
            "bolster",
            Mat::Metal,
            Axis::Y,
            [0.0, hl + 1.0, 0.0],
            sr * 1.5,
            2.0,
        );
    }
    let tip_l = b.r(0.06, 0.1) * len;
    let tip_y = len - tip_l;
    b.cylinder(
        "shaft",
        Mat::Metal,
        Axis::Y,
        [0.0, (hl + tip_y) / 2.0, 0.0],
        sr,
        tip_y - hl + 0.5,
    );
    if b.chance(0.55) {
        // A flat blade.
        let f = b.r(1.2, 1.5);
        b.prism(
            "tip",
            Mat::Metal,
            Axis::Z,
            vec![
                [-sr, tip_y],
                [sr, tip_y],
                [sr * f, tip_y + 0.7 * tip_l],
                [sr * f * 0.9, len],
                [-sr * f * 0.9, len],
                [-sr * f, tip_y + 0.7 * tip_l],
            ],
            -sr * 0.4,
            sr * 0.4,
        );
    } else {
        b.cone(
            "tip",
            Mat::Metal,
            Axis::Y,
            [0.0, 0.0],
            sr,
            sr * 0.2,
            tip_y,
            len,
        );
    }
}

/// The closed grip of a saw between `x0..x1` and `y0..y1`, with a hole for the hand.
fn saw_grip(x0: f64, x1: f64, y0: f64, y1: f64) -> Profile {
    let (w, h) = (x1 - x0, y1 - y0);
    let outer = Profile::Polygon(vec![
        [x0 + 0.12 * w, y0],
        [x1, y0],
        [x1, y1],
        [x0 + 0.3 * w, y1],
        [x0 + 0.05 * w, y1 - 0.12 * h],
        [x0, y1 - 0.35 * h],
        [x0 + 0.02 * w, y0 + 0.12 * h],
    ]);
    let hole = Profile::round_rect(
        x0 + 0.3 * w,
        y0 + 0.2 * h,
        x1 - 0.22 * w,
        y1 - 0.25 * h,
        0.2 * w,
    );
    Profile::holed(outer, hole)
}

/// The toothed lower edge of a blade from `x0` to `x1`: `n` teeth `depth` deep down to
/// `y = base - depth`, as points from `x0` to `x1` (the blade's bottom edge at `base`).
fn teeth(x0: f64, x1: f64, base: f64, depth: f64, n: usize) -> Vec<[f64; 2]> {
    let step = (x1 - x0) / n as f64;
    let mut pts = Vec::new();
    for k in 0..n {
        let x = x0 + k as f64 * step;
        pts.push([x, base]);
        pts.push([x + 0.7 * step, base - depth]);
    }
    pts.push([x1, base]);
    pts
}

/// A saw seen from the side of its blade: a hand saw (tapered toothed blade, closed
/// grip), a hacksaw (frame, thin blade, grip) or a back saw (a blade with a spine).
fn saw(b: &mut Builder) {
    let len = b.r(85.0, 100.0);
    let kind = b.pick(&[0, 0, 1, 2]);
    let (x0, x1) = (-len / 2.0, len / 2.0);
    let grip_mat = b.pick(&[Mat::Wood, Mat::Main, Mat::Main, Mat::Dark, Mat::WoodDark]);
    let blade_mat = Mat::Metal;
    let gt = b.r(2.0, 3.2);
    let td = b.r(1.2, 2.2);
    let gw = b.r(0.2, 0.26) * len;
    match kind {
        0 | 2 => {
            let heel = b.r(0.2, 0.3) * len;
            let tip = if kind == 0 {
                b.r(0.08, 0.14) * len
            } else {
                heel * b.r(0.9, 1.0)
            };
            let xb = x0 + gw * 0.8;
            let n = b.int(18, 30);
            let mut pts = teeth(xb, x1, td, td, n);
            let sag = if kind == 0 { b.r(0.0, 0.05) * len } else { 0.0 };
            // The back edge from the tip to the heel, sagging a little (a skew back).
            for k in 0..=4 {
                let u = k as f64 / 4.0;
                let y = td + tip + (heel - tip) * u - sag * (std::f64::consts::PI * u).sin();
                pts.push([x1 + (xb - x1) * u, y]);
            }
            let blade = b.prism("blade", blade_mat, Axis::Z, pts, -0.5, 0.5);
            let gh = td + heel * b.r(1.05, 1.3);
            let grip = b.sweep(
                "grip",
                grip_mat,
                Axis::Z,
                saw_grip(x0, x0 + gw, 0.0, gh),
                -gt,
                gt,
            );
            let _ = grip;
            let n = b.int(2, 3);
            for k in 0..n {
                let y = gh * (0.25 + 0.5 * k as f64 / (n - 1) as f64);
                let x = x0 + gw * 0.9;
                b.cylinder(
                    &format!("screw_{k}"),
                    Mat::Metal,
                    Axis::Z,
                    [x, y, 0.0],
                    1.1,
                    2.0 * gt + 0.8,
                );
            }
            if kind == 2 {
                let sh = b.r(2.5, 4.0);
                let spine = b.pick(&[
                    Mat::Fixed(clipflip_geom::Rgba::rgb(0xC9, 0xA2, 0x27)),
                    Mat::Dark,
                    Mat::Metal,
                ]);
                b.cuboid(
                    "spine",
                    spine,
                    [xb, td + heel - sh * 0.6, -1.2],
                    [x1, td + heel + sh * 0.4, 1.2],
                );
            } else if b.chance(0.4) {
                // A brand mark on the blade.
                let mx = xb + b.r(0.15, 0.3) * (x1 - xb);
                b.panel(
                    "mark",
                    Mat::Accent,
                    blade,
                    Face::Front,
                    [mx, td + 2.0, mx + 0.12 * len, td + 2.0 + 0.05 * len],
                    0.5,
                    0.2,
                );
            }
        }
        _ => {
            // A hacksaw: an upside-down U frame with a thin blade between its feet.
            let fh = b.r(0.3, 0.4) * len;
            let bt = b.r(2.5, 4.0);
            let bh = b.r(2.0, 3.0);
            let yb = td + bh;
            let fx0 = x0 + gw * 0.8;
            let frame_mat = b.pick(&[Mat::Main, Mat::Metal, Mat::Accent]);
            b.prism(
                "frame",
                frame_mat,
                Axis::Z,
                vec![
                    [fx0, yb],
                    [fx0 + bt, yb],
                    [fx0 + bt, fh - bt],
                    [x1 - bt, fh - bt],
                    [x1 - bt, yb - 1.0],
                    [x1, yb - 1.0],
                    [x1, fh],
                    [fx0, fh],
                ],
                -bt / 2.0,
                bt / 2.0,
            );
            let n = b.int(30, 44);
            let mut pts = teeth(fx0, x1, td, td * 0.7, n);
            pts.push([x1, yb]);
            pts.push([fx0, yb]);
            b.prism("blade", blade_mat, Axis::Z, pts, -0.4, 0.4);
            let gh = fh * b.r(0.8, 0.95);
            b.sweep(
                "grip",
                grip_mat,
                Axis::Z,
                saw_grip(x0, fx0 + bt, 0.0, gh),
                -gt,
                gt,
            );
            if b.chance(0.6) {
                b.cylinder(
                    "wing_nut",
                    Mat::Metal,
                    Axis::X,
                    [x1 + 1.5, yb + 1.0, 0.0],
                    bt * 0.6,
                    3.0,
                );
            }
        }
    }
}

/// An axe: a wooden (or painted) haft with a knob, an eye and a bit with a polished edge;
/// a felling axe, a hatchet, a double-bit axe or a fire axe with a pick.
fn axe(b: &mut Builder) {
    let kind = b.pick(&[0, 0, 1, 2, 3]);
    let len = if kind == 1 {
        b.r(55.0, 70.0)
    } else {
        b.r(80.0, 100.0)
    };
    let hw = b.r(5.0, 7.5);
    let hd = hw * b.r(0.7, 0.85);
    let handle_mat = if kind == 3 {
        b.pick(&[Mat::Wood, Mat::Dark, Mat::Second])
    } else {
        b.pick(&[Mat::Wood, Mat::Wood, Mat::WoodDark])
    };
    let head_mat = if kind == 3 {
        b.pick(&[Mat::Main, Mat::Main, Mat::Accent])
    } else {
        b.pick(&[Mat::Metal, Mat::Metal, Mat::Dark, Mat::Main])
    };
    let edge_mat = if head_mat == Mat::Metal {
        Mat::Light
    } else {
        Mat::Metal
    };
    let eh = b.r(0.14, 0.2) * if kind == 1 { 80.0 } else { len };
    let top = len;
    let knob_h = hw * 0.6;
    let taper = b.r(0.85, 1.0);
    b.ellipsoid(
        "knob",
        handle_mat,
        [0.0, knob_h, 0.0],
        [hw * 0.72, knob_h, hd * 0.7],
    );
    let handle = rod(
        b,
        "handle",
        handle_mat,
        Axis::Y,
        [0.0, 0.0],
        [hw / 2.0, hd / 2.0],
        knob_h,
        top - 0.5,
        taper,
    );
    if kind == 3 || b.chance(0.25) {
        let gl = b.r(0.2, 0.3) * len;
        let grip = b.pick(&[Mat::Dark, Mat::Accent, Mat::Second]);
        rod(
            b,
            "grip",
            grip,
            Axis::Y,
            [0.0, 0.0],
            [hw / 2.0 + 0.5, hd / 2.0 + 0.5],
            knob_h * 1.6,
            knob_h * 1.6 + gl,
            1.0,
        );
    }
    let _ = handle;
    let ew = hw * b.r(1.25, 1.45);
    let ed = hd * b.r(1.15, 1.35);
    let poll = if kind == 2 { 0.0 } else { b.r(0.0, 0.6) * ew };
    let head = b.rounded(
        "eye",
        head_mat,
        Axis::Y,
        [-ew / 2.0 - poll, top - eh, -ed / 2.0],
        [ew / 2.0, top, ed / 2.0],
        0.15 * ed,
    );
    if handle_mat != Mat::Dark {
        b.panel(
            "wedge",
            Mat::WoodDark,
            head,
            Face::Top,
            [
                -hw / 2.0 * 0.8,
                -hd / 2.0 * 0.8,
                hw / 2.0 * 0.8,
                hd / 2.0 * 0.8,
            ],
            0.3,
            0.3,
        );
    }
    // The bit to the right: widening to a curved edge that drops into a beard.
    let scale = match kind {
        1 => 80.0,
        2 => 0.85 * len,
        _ => len,
    };
    let bl = b.r(0.22, 0.32) * scale;
    let rise = b.r(0.05, 0.35) * eh;
    let beard = b.r(0.25, 0.8) * eh;
    let dip = b.r(0.0, 0.18) * eh;
    let back = b.r(0.05, 0.2) * bl;
    let bulge = b.r(0.05, 0.12) * (eh + rise + beard);
    let x_e = ew / 2.0 - 0.5;
    let et = [x_e + bl, top + rise];
    let eb = [x_e + bl - back, top - eh - beard];
    let n = 8;
    let mut edge = Vec::new();
    for k in 0..=n {
        let s = k as f64 / n as f64;
        let bump = bulge * (std::f64::consts::PI * s).sin();
        edge.push([
            et[0] + (eb[0] - et[0]) * s + bump,
            et[1] + (eb[1] - et[1]) * s,
        ]);
    }
    let mut bit = vec![[x_e, top], [x_e + 0.4 * bl, top - dip]];
    bit.extend(edge.iter().copied());
    // The beard curves back up under the bit into the eye's bottom.
    bit.push([x_e + 0.6 * bl, top - eh - 0.35 * beard]);
    bit.push([x_e + 0.3 * bl, top - eh + 0.05 * eh]);
    bit.push([x_e, top - eh]);
    let bt = ed * b.r(0.28, 0.38);
    let bit_i = b.prism("bit", head_mat, Axis::Z, bit, -bt, bt);
    let strip = b.r(0.15, 0.25) * bl;
    let mut band = edge.clone();
    for p in edge.iter().rev() {
        band.push([p[0] - strip, p[1]]);
    }
    let e_f = b.on_face(
        "edge_front",
        edge_mat,
        bit_i,
        Face::Front,
        Profile::Polygon(band.clone()),
        0.3,
    );
    let e_b = b.on_face(
        "edge_back",
        edge_mat,
        bit_i,
        Face::Back,
        Profile::Polygon(band),
        0.3,
    );
    if kind == 2 {
        b.mirror_x(bit_i, "bit_l");
        b.mirror_x(e_f, "edge_front_l");
        b.mirror_x(e_b, "edge_back_l");
    } else if kind == 3 {
        // A pick to the left.
        let pl = b.r(0.7, 1.0) * bl;
        let xl = -ew / 2.0 - poll + 0.5;
        b.prism(
            "pick",
            head_mat,
            Axis::Z,
            vec![
                [xl, top - eh * 0.1],
                [xl, top - eh * 0.85],
                [xl - pl * 0.6, top - eh * 0.75],
                [xl - pl, top - eh * 0.95],
                [xl - pl * 0.55, top - eh * 0.35],
            ],
            -bt * 1.2,
            bt * 1.2,
        );
    }
}

/// A paintbrush, bristles down: a house-painting brush (flat bristles, a metal ferrule, a
/// paddle handle), a round artist's brush (a pointed tip, a long slim handle) or a flat
/// artist's brush; paint on the bristles' tips.
fn paintbrush(b: &mut Builder) {
    let kind = b.int(0, 2);
    let len = b.r(80.0, 100.0);
    let bristle = b.pick(&[
        Mat::Fixed(clipflip_geom::Rgba::rgb(0xF4, 0xE6, 0xC8)),
        Mat::Fixed(clipflip_geom::Rgba::rgb(0xE6, 0xC8, 0x8A)),
        Mat::Fixed(clipflip_geom::Rgba::rgb(0xC1, 0x69, 0x4F)),
        Mat::Dark,
    ]);
    let painted = b.chance(0.65);
    let paint = if painted { Mat::Accent } else { bristle };
    let ferrule_mat = Mat::Metal;
    let crimp = b.pick(&[Mat::Light, Mat::Dark]);
    let handle_mat = b.pick(&[Mat::Wood, Mat::Main, Mat::Main, Mat::Dark, Mat::WoodDark]);
    if kind == 0 {
        let w = b.r(0.3, 0.45) * len;
        let bd = w * b.r(0.22, 0.32);
        let bl = b.r(0.28, 0.36) * len;
        let flare = b.r(0.88, 0.98);
        let ph = if painted { b.r(0.2, 0.4) * bl } else { 0.0 };
        // Width of the bristle pack at height y.
        let width = |y: f64| 1.0 + (flare - 1.0) * y / bl;
        if painted {
            slab(
                b,
                "paint",
                paint,
                Axis::Y,
                [-w / 2.0, -bd / 2.0, w / 2.0, bd / 2.0],
                bd * 0.45,
                0.0,
                ph,
                width(ph),
            );
        }
        let s = width(ph);
        slab(
            b,
            "bristles",
            bristle,
            Axis::Y,
            [-w / 2.0 * s, -bd / 2.0 * s, w / 2.0 * s, bd / 2.0 * s],
            bd * 0.45 * s,
            ph,
            bl,
            flare / s,
        );
        let fl = b.r(0.1, 0.16) * len;
        let fw = w * flare / 2.0 + 0.6;
        let fd = bd * flare / 2.0 + 1.2;
        let fy0 = bl - 1.0;
        let fy1 = bl + fl;
        let ferrule = b.rounded(
            "ferrule",
            ferrule_mat,
            Axis::Y,
            [-fw, fy0, -fd],
            [fw, fy1, fd],
            fd * 0.6,
        );
        let lines = b.int(0, 2);
        for k in 0..lines {
            let y = fy0 + fl * (0.35 + 0.3 * k as f64);
            for (face, side) in [(Face::Front, "f"), (Face::Back, "b")] {
                b.panel(
                    &format!("crimp_{k}{side}"),
                    crimp,
                    ferrule,
                    face,
                    [-fw + 1.0, y, fw - 1.0, y + 0.8],
                    0.0,
                    0.2,
                );
            }
        }
        // The handle: a neck narrowing from the ferrule and a rounded paddle.
        let pw = (w * b.r(0.32, 0.5)).max(8.0);
        let pd = fd * b.r(1.0, 1.4);
        let neck_top = fy1 + b.r(0.08, 0.14) * len;
        slab(
            b,
            "neck",
            handle_mat,
            Axis::Y,
            [-fw * 0.95, -fd * 0.95, fw * 0.95, fd * 0.95],
            fd * 0.6,
            fy1 - 0.5,
            neck_top,
            (pw / 2.0 / (fw * 0.95)).min(1.0),
        );
        let paddle = b.rounded(
            "handle",
            handle_mat,
            Axis::Z,
            [-pw / 2.0, neck_top - 1.0, -pd * 0.8],
            [pw / 2.0, len, pd * 0.8],
            pw * 0.45,
        );
        if b.chance(0.6) {
            for (face, side) in [(Face::Front, "hole_f"), (Face::Back, "hole_b")] {
                b.knob(
                    side,
                    Mat::Dark,
                    paddle,
                    face,
                    [0.0, len - pw * 0.5],
                    pw * 0.16,
                    0.3,
                );
            }
        }
        if b.chance(0.4) {
            let sy = b.r(0.25, 0.5) * (len - neck_top) + neck_top;
            b.panel(
                "label",
                Mat::Accent,
                paddle,
                Face::Front,
                [-pw * 0.3, sy, pw * 0.3, sy + pw * 0.8],
                pw * 0.1,
                0.2,
            );
        }
        return;
    }
    // Artist's brushes: a slim round handle swelling above the ferrule.
    let hr = b.r(2.2, 3.4);
    let bl = b.r(0.14, 0.22) * len;
    let fl = b.r(0.1, 0.15) * len;
    let fy0 = bl - 0.8;
    let fy1 = bl + fl;
    if kind == 1 {
        let rb = hr * b.r(1.05, 1.45);
        let tl = bl * b.r(0.45, 0.6);
        b.cone("tip", paint, Axis::Y, [0.0, 0.0], 0.3, rb, 0.0, tl);
        b.cone(
            "bristles",
            bristle,
            Axis::Y,
            [0.0, 0.0],
            rb,
            hr * 0.95,
            tl,
            bl,
        );
        b.cylinder(
            "ferrule",
            ferrule_mat,
            Axis::Y,
            [0.0, (fy0 + fy1) / 2.0, 0.0],
            hr * 1.05,
            fy1 - fy0,
        );
        if b.chance(0.5) {
            b.cylinder(
                "crimp",
                crimp,
                Axis::Y,
                [0.0, fy0 + 0.6 * fl, 0.0],
                hr * 1.05 + 0.3,
                1.0,
            );
        }
    } else {
        let fw = hr * b.r(1.5, 2.2);
        let fd = hr * 0.8;
        let ph = if painted { bl * b.r(0.25, 0.45) } else { 0.0 };
        if painted {
            b.rounded(
                "tip",
                paint,
                Axis::Y,
                [-fw * 0.92, 0.0, -fd * 0.7],
                [fw * 0.92, ph, fd * 0.7],
                fd * 0.5,
            );
        }
        b.rounded(
            "bristles",
            bristle,
            Axis::Y,
            [-fw * 0.92, ph, -fd * 0.7],
            [fw * 0.92, bl, fd * 0.7],
            fd * 0.5,
        );
        // A ferrule flattened at its bottom, round at its top.
        slab(
            b,
            "ferrule",
            ferrule_mat,
            Axis::Y,
            [-fw, -fd, fw, fd],
            fd * 0.8,
            fy0,
            fy1,
            (hr * 1.1 / fw).min(1.0),
        );
    }
    let swell = b.r(0.2, 0.3) * len;
    let r_mid = hr * b.r(1.05, 1.3);
    let end_r = hr * b.r(0.5, 0.7);
    b.cone(
        "handle_lower",
        handle_mat,
        Axis::Y,
        [0.0, 0.0],
        hr,
        r_mid,
        fy1 - 0.5,
        fy1 + swell,
    );
    b.cone(
        "handle",
        handle_mat,
        Axis::Y,
        [0.0, 0.0],
        r_mid,
        end_r,
        fy1 + swell - 0.01,
        len - end_r,
    );
    let tip_mat = if b.chance(0.4) {
        Mat::Accent
    } else {
        handle_mat
    };
    b.ellipsoid(
        "handle_end",
        tip_mat,
        [0.0, len - end_r, 0.0],
        [end_r, end_r, end_r],
    );
}
