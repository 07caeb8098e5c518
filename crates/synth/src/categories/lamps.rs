//! Lamps: floor lamps, desk lamps and light bulbs. Round things are round: shades are
//! frustums, poles cylinders, bulbs ellipsoids on stacked rings.

use clipflip_geom::Rgba;

use crate::object::{Builder, Face};
use crate::palette::{Mat, Theme};
use crate::solid::Axis;

use super::Category;

pub(super) const CATEGORIES: &[Category] = &[
    Category::new("floor_lamp", "lamps", Theme::Fabric, floor_lamp),
    Category::new("desk_lamp", "lamps", Theme::Bright, desk_lamp),
    Category::new("light_bulb", "lamps", Theme::Metal, light_bulb),
];

/// A straight bar of thickness `t` from `p` to `q` in a profile plane.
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

/// The warm colours of a lit bulb.
const WARM: [Mat; 4] = [
    Mat::Fixed(Rgba::rgb(0xFF, 0xD9, 0x83)),
    Mat::Fixed(Rgba::rgb(0xFF, 0xCC, 0x4D)),
    Mat::Fixed(Rgba::rgb(0xFC, 0xEA, 0x2B)),
    Mat::Fixed(Rgba::rgb(0xFF, 0xE8, 0xB6)),
];

/// A frustum along Y from `y0` (radius `r0`) to `y1` (radius `r1`) around `c`, cut into
/// stacked segments where `bands` (`[ya, yb]` in another colour) lie. A band drawn over
/// a tapering body would be painted under it (a part is painted by its nearest point, the
/// body's wide end), so bands are segments of the body itself. Returns the segments.
#[allow(clippy::too_many_arguments)]
pub(super) fn frustum_stack(
    b: &mut Builder,
    name: &str,
    mat: Mat,
    c: [f64; 2],
    r0: f64,
    r1: f64,
    y0: f64,
    y1: f64,
    bands: &[(f64, f64, Mat)],
) -> Vec<usize> {
    let radius = |y: f64| r0 + (r1 - r0) * (y - y0) / (y1 - y0);
    let mut pieces: Vec<(f64, f64, Mat, bool)> = Vec::new();
    let mut cur = y0;
    for &(ya, yb, m) in bands {
        let (ya, yb) = (ya.max(cur), yb.min(y1));
        if yb - ya < 1e-3 {
            continue;
        }
        if ya - cur > 1e-3 {
            pieces.push((cur, ya, mat, false));
        }
        pieces.push((ya, yb, m, true));
        cur = yb;
    }
    if y1 - cur > 1e-3 {
        pieces.push((cur, y1, mat, false));
    }
    let mut out = Vec::new();
    let (mut nb, mut nm) = (0, 0);
    for (ya, yb, m, band) in pieces {
        let n = if band {
            nb += 1;
            format!("{name}_band_{}", nb - 1)
        } else {
            nm += 1;
            if nm == 1 {
                name.to_string()
            } else {
                format!("{name}_{}", nm - 1)
            }
        };
        out.push(b.cone(&n, m, Axis::Y, c, radius(ya), radius(yb), ya, yb));
    }
    out
}

/// A lamp shade along Y from `y0` to `y1` around `(x, z)`, with optional trim bands at its
/// edges.
#[allow(clippy::too_many_arguments)]
fn shade(
    b: &mut Builder,
    mat: Mat,
    c: [f64; 2],
    r_lo: f64,
    r_hi: f64,
    y0: f64,
    y1: f64,
    trim: Option<Mat>,
) {
    let bands: Vec<(f64, f64, Mat)> = match trim {
        Some(m) => {
            let th = 0.1 * (y1 - y0);
            vec![(y0, y0 + th, m), (y1 - th, y1, m)]
        }
        None => Vec::new(),
    };
    frustum_stack(b, "shade", mat, c, r_lo, r_hi, y0, y1, &bands);
}

/// A floor lamp: a thin pole on a disc, domed or square base (or three splayed legs) with
/// a frustum shade on top, or an arc lamp whose arched pole holds a hanging dome; optional
/// finial, trim bands, switch and tray.
fn floor_lamp(b: &mut Builder) {
    let style = b.pick(&[0, 0, 0, 1, 2]);
    let h = b.r(90.0, 105.0);
    let shade_mat = b.pick(&[
        Mat::Main,
        Mat::Main,
        Mat::Fixed(Rgba::rgb(0xF5, 0xE6, 0xD0)),
        Mat::Light,
        Mat::Fixed(Rgba::rgb(0xFF, 0xE8, 0xB6)),
        Mat::Fixed(Rgba::rgb(0xF4, 0xE6, 0xC8)),
    ]);
    let pole_mat = b.pick(&[Mat::Metal, Mat::Dark, Mat::WoodDark, Mat::Wood, Mat::Second]);
    let pr = b.r(0.6, 1.2);
    let trim = if b.chance(0.3) {
        Some(b.pick(&[Mat::Accent, Mat::Second, Mat::Dark]))
    } else {
        None
    };
    if style == 2 {
        // The arc lamp: a heavy base, a pole rising and arching over, a dome hanging
        // from its end.
        let base_r = b.r(9.0, 14.0);
        let base_h = b.r(3.0, 6.0);
        let rise = b.r(0.45, 0.6) * h;
        let reach = b.r(40.0, 60.0);
        let ar = reach / 2.0;
        let xb = -reach / 2.0;
        let xc = xb + ar;
        let yc = rise;
        let t = 2.0 * pr;
        let bm = b.pick(&[Mat::Dark, Mat::Light, Mat::Metal, pole_mat]);
        if b.chance(0.5) {
            b.cylinder("base", bm, Axis::Y, [xb, base_h / 2.0, 0.0], base_r, base_h);
        } else {
            b.cuboid(
                "base",
                bm,
                [xb - base_r, 0.0, -0.8 * base_r],
                [xb + base_r, base_h, 0.8 * base_r],
            );
        }
        // The pole's centreline: up from the base, then an arc over to the right.
        let mut line: Vec<[f64; 2]> = vec![[xb, base_h]];
        let steps = 14;
        let end = b.r(0.0, 25.0);
        for k in 0..=steps {
            let a = (180.0 - (180.0 - end) * k as f64 / steps as f64).to_radians();
            line.push([xc + ar * a.cos(), yc + 0.7 * ar * a.sin()]);
        }
        let mut outer = Vec::new();
        let mut inner = Vec::new();
        for k in 0..line.len() {
            let p = line[k];
            let (a, c) = if k == 0 {
                (line[0], line[1])
            } else {
                (line[k - 1], line[k])
            };
            let (dx, dy) = (c[0] - a[0], c[1] - a[1]);
            let l = (dx * dx + dy * dy).sqrt().max(1e-9);
            let n = [-dy / l * t / 2.0, dx / l * t / 2.0];
            outer.push([p[0] + n[0], p[1] + n[1]]);
            inner.push([p[0] - n[0], p[1] - n[1]]);
        }
        inner.reverse();
        outer.extend(inner);
        b.prism("pole", pole_mat, Axis::Z, outer, -pr, pr);
        let tip = *line.last().unwrap_or(&[xc + ar, yc]);
        let drop = b.r(3.0, 8.0);
        b.cylinder(
            "drop",
            pole_mat,
            Axis::Y,
            [tip[0], tip[1] - drop / 2.0, 0.0],
            0.6 * pr,
            drop,
        );
        let sr = b.r(10.0, 16.0);
        let sh = b.r(0.5, 0.9) * sr;
        let top = tip[1] - drop + 0.5;
        let dome_mat = b.pick(&[shade_mat, Mat::Metal, Mat::Accent, Mat::Dark]);
        b.cone(
            "shade",
            dome_mat,
            Axis::Y,
            [tip[0], 0.0],
            sr,
            0.25 * sr,
            top - sh,
            top,
        );
        if b.chance(0.5) {
            b.ellipsoid(
                "bulb",
                WARM[0],
                [tip[0], top - sh, 0.0],
                [0.3 * sr, 0.25 * sr, 0.3 * sr],
            );
        }
        return;
    }
    let sh = b.r(14.0, 24.0);
    let r_lo = b.r(0.5, 0.85) * sh + b.r(2.0, 6.0);
    let drum = b.chance(0.3);
    let r_hi = if drum {
        r_lo * b.r(0.92, 1.0)
    } else {
        r_lo * b.r(0.5, 0.8)
    };
    let y_top = h - b.r(0.0, 3.0);
    let y_sh = y_top - sh;
    let mut y_pole0 = 0.0;
    if style == 1 {
        // Three splayed legs meeting under a short pole: two to the sides, one back.
        let join = b.r(0.4, 0.55) * h;
        let spread = b.r(0.22, 0.32) * h;
        let lt = b.r(1.2, 2.2);
        let leg = b.prism(
            "leg_r",
            pole_mat,
            Axis::Z,
            bar([0.3, join], [spread, lt / 2.0], lt),
            0.3 * spread - lt / 2.0,
            0.3 * spread + lt / 2.0,
        );
        b.mirror_x(leg, "leg_l");
        b.prism(
            "leg_back",
            pole_mat,
            Axis::X,
            bar([0.3 * spread - 0.3, join], [-0.8 * spread, lt / 2.0], lt),
            -lt / 2.0,
            lt / 2.0,
        );
        b.cylinder(
            "joint",
            pole_mat,
            Axis::Y,
            [0.0, join, 0.3 * spread],
            1.5 * pr,
            3.0,
        );
        let _ = b.len();
        y_pole0 = join;
        b.cylinder(
            "pole",
            pole_mat,
            Axis::Y,
            [0.0, 0.5 * (join + y_sh + 0.3 * sh), 0.3 * spread],
            pr,
            y_sh + 0.3 * sh - join,
        );
        shade(
            b,
            shade_mat,
            [0.0, 0.3 * spread],
            r_lo,
            r_hi,
            y_sh,
            y_top,
            trim,
        );
        let _ = y_pole0;
        return;
    }
    // A straight pole on a base.
    let base_kind = b.pick(&[0, 0, 1, 2]);
    let base_r = b.r(0.7, 1.0) * r_lo;
    let base_h = match base_kind {
        1 => b.r(3.0, 6.0),
        _ => b.r(1.5, 3.0),
    };
    let base_mat = b.pick(&[pole_mat, Mat::Dark, Mat::Metal, Mat::Wood]);
    match base_kind {
        0 => {
            b.cylinder(
                "base",
                base_mat,
                Axis::Y,
                [0.0, base_h / 2.0, 0.0],
                base_r,
                base_h,
            );
        }
        1 => {
            b.cone(
                "base",
                base_mat,
                Axis::Y,
                [0.0, 0.0],
                base_r,
                0.3 * base_r,
                0.0,
                base_h,
            );
        }
        _ => {
            b.cuboid(
                "base",
                base_mat,
                [-0.8 * base_r, 0.0, -0.8 * base_r],
                [0.8 * base_r, base_h, 0.8 * base_r],
            );
        }
    }
    y_pole0 += base_h;
    let finial = b.chance(0.4);
    let pole_top = if finial { y_top + 1.0 } else { y_sh + 0.3 * sh };
    b.cylinder(
        "pole",
        pole_mat,
        Axis::Y,
        [0.0, 0.5 * (y_pole0 + pole_top), 0.0],
        pr,
        pole_top - y_pole0,
    );
    shade(b, shade_mat, [0.0, 0.0], r_lo, r_hi, y_sh, y_top, trim);
    if finial {
        let fr = b.r(1.0, 2.0);
        b.ellipsoid(
            "finial",
            pole_mat,
            [0.0, pole_top + fr * 0.8, 0.0],
            [fr, 1.2 * fr, fr],
        );
    }
    if b.chance(0.3) {
        // A tray half way up.
        let ty = b.r(0.45, 0.6) * h;
        let tr = b.r(6.0, 10.0);
        b.cylinder("tray", base_mat, Axis::Y, [0.0, ty, 0.0], tr, 1.2);
    }
    if b.chance(0.4) {
        let sy = b.r(0.35, 0.5) * h;
        b.cylinder("switch", Mat::Dark, Axis::Y, [0.0, sy, 0.0], 1.8 * pr, 2.5);
    }
}

/// A desk lamp: an articulated lamp (two arms of paired rods in the side plane, joints, a
/// cone head pointing down), a banker's lamp (a half-cylinder glass shade over a post on a
/// block base) or a stick lamp (a post, an arm reaching forward, a head).
fn desk_lamp(b: &mut Builder) {
    let style = b.pick(&[0, 0, 1, 2]);
    let main = b.pick(&[Mat::Main, Mat::Main, Mat::Dark, Mat::White, Mat::Metal]);
    let arm_mat = b.pick(&[main, Mat::Metal, Mat::Dark]);
    if style == 1 {
        // The banker's lamp.
        let w = b.r(28.0, 36.0);
        let bd = b.r(12.0, 17.0);
        let bh = b.r(3.0, 5.0);
        let base_mat = b.pick(&[Mat::WoodDark, Mat::Metal, Mat::Wood, Mat::Dark]);
        let brass = Mat::Fixed(Rgba::rgb(0xC9, 0xA0, 0x4D));
        let post_mat = b.pick(&[brass, Mat::Metal, brass]);
        let base = b.rounded(
            "base",
            base_mat,
            Axis::Y,
            [-w / 2.0, 0.0, -bd / 2.0],
            [w / 2.0, bh, bd / 2.0],
            1.5,
        );
        let post_h = b.r(26.0, 36.0);
        let pz = -bd / 2.0 + b.r(3.0, 5.0);
        let pr = b.r(0.8, 1.3);
        b.cylinder(
            "post",
            post_mat,
            Axis::Y,
            [0.0, bh + post_h / 2.0, pz],
            pr,
            post_h,
        );
        // The shade: half a cylinder along X, opening down, held by a bracket.
        let sr = b.r(7.0, 10.0);
        let sw = b.r(0.8, 1.0) * w;
        let sy = bh + post_h - 1.5;
        let sz = pz + b.r(1.0, 4.0);
        let glass = b.pick(&[
            Mat::Fixed(Rgba::rgb(0x3E, 0x8E, 0x41)),
            Mat::Fixed(Rgba::rgb(0x5C, 0x9E, 0x31)),
            Mat::Main,
            Mat::Accent,
        ]);
        let arc: Vec<[f64; 2]> = (0..=16)
            .map(|k| {
                let a = std::f64::consts::PI * k as f64 / 16.0;
                [sz + sr * a.cos(), sy - 0.3 * sr + 0.9 * sr * a.sin()]
            })
            .collect();
        b.prism("shade", glass, Axis::X, arc, -sw / 2.0, sw / 2.0);
        for (sx, name) in [(1.0, "end_cap_r"), (-1.0, "end_cap_l")] {
            let x = sx * (sw / 2.0 + 0.4);
            let cap: Vec<[f64; 2]> = (0..=12)
                .map(|k| {
                    let a = std::f64::consts::PI * k as f64 / 12.0;
                    [sz + 0.6 * sr * a.cos(), sy - 0.3 * sr + 0.55 * sr * a.sin()]
                })
                .collect();
            b.prism(name, post_mat, Axis::X, cap, x - 0.4, x + 0.4);
        }
        if b.chance(0.6) {
            // A pull chain hanging from under the shade.
            let cl = b.r(6.0, 12.0).min(sy - 0.3 * sr - bh - 2.0);
            let cx = b.r(0.1, 0.3) * sw;
            let cy = sy - 0.3 * sr;
            b.cylinder(
                "chain",
                post_mat,
                Axis::Y,
                [cx, cy - cl / 2.0, sz + 0.4 * sr],
                0.25,
                cl,
            );
            b.ellipsoid(
                "chain_pull",
                post_mat,
                [cx, cy - cl - 0.8, sz + 0.4 * sr],
                [0.8, 1.2, 0.8],
            );
        }
        if b.chance(0.5) {
            b.panel(
                "switch",
                post_mat,
                base,
                Face::Front,
                [w / 2.0 - 6.0, 1.0, w / 2.0 - 3.0, bh - 1.0],
                0.5,
                0.6,
            );
        }
        return;
    }
    // Both other styles: a round or square base, a head pointing down.
    let br = b.r(7.0, 12.0);
    let bh = b.r(2.0, 4.5);
    let base_mat = b.pick(&[main, Mat::Dark, Mat::Metal]);
    let base = if b.chance(0.7) {
        b.cylinder("base", base_mat, Axis::Y, [0.0, bh / 2.0, 0.0], br, bh)
    } else {
        b.rounded(
            "base",
            base_mat,
            Axis::Y,
            [-br, 0.0, -0.8 * br],
            [br, bh, 0.8 * br],
            2.0,
        )
    };
    let hr = b.r(5.0, 9.0);
    let hh = b.r(6.0, 11.0);
    let head_mat = main;
    let (hx, hz, hy) = if style == 0 {
        // Two arms in the side plane: each a pair of rods at x = ±s.
        let j0 = [-0.3 * br, bh + 1.5];
        let a1 = b.r(10.0, 35.0).to_radians();
        let l1 = b.r(28.0, 42.0);
        let j1 = [j0[0] - l1 * a1.sin(), j0[1] + l1 * a1.cos()];
        let a2 = b.r(-30.0, 15.0).to_radians();
        // The head reaches in front of the base joint, so that the lower arm (painted by
        // its nearest point, its foot) stays behind the head.
        let l2 = b.r(28.0, 42.0).max((j0[0] + 6.0 - j1[0]) / a2.cos());
        let mut j2 = [j1[0] + l2 * a2.cos(), j1[1] + l2 * a2.sin()];
        if j2[1] - hh < bh + 6.0 {
            j2[1] = bh + 6.0 + hh;
        }
        let s = b.r(0.8, 1.6);
        let rt = b.r(0.7, 1.2);
        let paired = b.chance(0.6);
        for (k, (p, q)) in [(j0, j1), (j1, j2)].into_iter().enumerate() {
            if paired {
                let rod = b.prism(
                    &format!("arm_{k}_r"),
                    arm_mat,
                    Axis::X,
                    bar(p, q, rt),
                    s - rt / 2.0,
                    s + rt / 2.0,
                );
                b.mirror_x(rod, &format!("arm_{k}_l"));
            } else {
                b.prism(
                    &format!("arm_{k}"),
                    arm_mat,
                    Axis::X,
                    bar(p, q, 2.0 * rt),
                    -rt,
                    rt,
                );
            }
        }
        let jr = b.r(1.2, 2.0);
        let jmat = b.pick(&[Mat::Dark, Mat::Metal, main]);
        for (k, j) in [j0, j1, j2].iter().enumerate() {
            b.cylinder(
                &format!("joint_{k}"),
                jmat,
                Axis::X,
                [0.0, j[1], j[0]],
                jr,
                2.0 * s + 2.0,
            );
        }
        if b.chance(0.5) {
            // A spring along the lower arm.
            let off = [-(j1[1] - j0[1]), j1[0] - j0[0]];
            let l = (off[0] * off[0] + off[1] * off[1]).sqrt().max(1e-9);
            let o = [off[0] / l * (rt + 0.6), off[1] / l * (rt + 0.6)];
            let p = [
                j0[0] + 0.2 * (j1[0] - j0[0]) + o[0],
                j0[1] + 0.2 * (j1[1] - j0[1]) + o[1],
            ];
            let q = [
                j0[0] + 0.7 * (j1[0] - j0[0]) + o[0],
                j0[1] + 0.7 * (j1[1] - j0[1]) + o[1],
            ];
            b.prism("spring", Mat::Metal, Axis::X, bar(p, q, 1.0), -0.5, 0.5);
        }
        (0.0, j2[0], j2[1])
    } else {
        // A post and an arm reaching forward.
        let ph = b.r(25.0, 40.0);
        let reach = b.r(15.0, 28.0);
        let pr = b.r(0.8, 1.4);
        b.cylinder(
            "post",
            arm_mat,
            Axis::Y,
            [0.0, bh + ph / 2.0, -0.3 * br],
            pr,
            ph,
        );
        b.cylinder(
            "arm",
            arm_mat,
            Axis::Z,
            [0.0, bh + ph, -0.3 * br + reach / 2.0],
            pr,
            reach + pr,
        );
        b.ellipsoid(
            "elbow",
            arm_mat,
            [0.0, bh + ph, -0.3 * br],
            [1.5 * pr, 1.5 * pr, 1.5 * pr],
        );
        (0.0, -0.3 * br + reach, bh + ph)
    };
    // The head: a cone over the bulb, its top at the arm's end.
    let top = hy + 1.5;
    let cap_r = b.r(1.5, 3.0);
    b.cone(
        "head",
        head_mat,
        Axis::Y,
        [hx, hz],
        hr,
        cap_r,
        top - hh,
        top,
    );
    let cap_mat = b.pick(&[Mat::Dark, Mat::Metal, Mat::Second]);
    b.cylinder(
        "head_cap",
        cap_mat,
        Axis::Y,
        [hx, top + 0.8, hz],
        cap_r + 0.5,
        1.6,
    );
    if b.chance(0.5) {
        b.ellipsoid(
            "bulb",
            WARM[0],
            [hx, top - hh, hz],
            [0.55 * hr, 0.3 * hr, 0.55 * hr],
        );
    }
    if b.chance(0.4) {
        b.knob(
            "switch",
            Mat::Accent,
            base,
            Face::Top,
            [0.4 * br, 0.3 * br],
            1.5,
            0.8,
        );
    }
}

/// A light bulb standing on its contact: a glass bulb (a classic pear, a globe, a candle
/// flame or an LED bulb on a plastic neck) on a screw base of stacked rings, an insulator
/// ring and a dark contact tip.
fn light_bulb(b: &mut Builder) {
    let style = b.pick(&[0, 0, 1, 2, 3]);
    let glass = if style == 3 {
        b.pick(&[Mat::Light, WARM[3], Mat::Fixed(Rgba::rgb(0xE1, 0xE8, 0xED))])
    } else {
        b.pick(&[
            WARM[0],
            WARM[0],
            WARM[1],
            WARM[2],
            WARM[3],
            Mat::Glass,
            Mat::Fixed(Rgba::rgb(0xE1, 0xE8, 0xED)),
        ])
    };
    let base_mat = b.pick(&[
        Mat::Metal,
        Mat::Light,
        Mat::Fixed(Rgba::rgb(0xC9, 0xA0, 0x4D)),
        Mat::Fixed(Rgba::rgb(0x99, 0xAA, 0xB5)),
    ]);
    let thread_mat = if b.chance(0.5) {
        base_mat
    } else {
        b.pick(&[Mat::Metal, Mat::Dark, Mat::Light])
    };
    let br = if style == 2 {
        b.r(8.0, 11.0)
    } else {
        b.r(11.0, 15.0)
    };
    // The contact tip and the insulator.
    let tip_h = b.r(3.0, 5.0);
    b.cone(
        "contact",
        Mat::Dark,
        Axis::Y,
        [0.0, 0.0],
        0.3 * br,
        0.55 * br,
        0.0,
        tip_h,
    );
    let ins_h = b.r(1.5, 3.5);
    b.cylinder(
        "insulator",
        Mat::Dark,
        Axis::Y,
        [0.0, tip_h + ins_h / 2.0, 0.0],
        0.75 * br,
        ins_h,
    );
    // The screw base: rings alternating in radius.
    let n = b.int(3, 5);
    let rh = b.r(3.5, 5.5);
    let mut y = tip_h + ins_h;
    for k in 0..n {
        let wide = k % 2 == 0;
        let r = if wide { br } else { 0.88 * br };
        let m = if wide { thread_mat } else { base_mat };
        b.cylinder(
            &format!("thread_{k}"),
            m,
            Axis::Y,
            [0.0, y + rh / 2.0, 0.0],
            r,
            rh,
        );
        y += rh;
    }
    // A collar and the neck widening into the bulb.
    let collar_h = b.r(2.0, 4.0);
    let collar = b.cylinder(
        "collar",
        base_mat,
        Axis::Y,
        [0.0, y + collar_h / 2.0, 0.0],
        1.04 * br,
        collar_h,
    );
    y += collar_h;
    match style {
        0 | 3 => {
            let nh = b.r(6.0, 12.0);
            let big = b.r(26.0, 34.0);
            let neck_mat = if style == 3 {
                b.pick(&[Mat::White, Mat::Light])
            } else {
                glass
            };
            let nr = if style == 3 { 1.3 * br } else { 1.2 * br };
            b.cone(
                "neck",
                neck_mat,
                Axis::Y,
                [0.0, 0.0],
                0.98 * br,
                nr,
                y,
                y + nh,
            );
            let ry = big * b.r(0.95, 1.1);
            let cy = y + nh + 0.75 * ry;
            b.ellipsoid("bulb", glass, [0.0, cy, 0.0], [big, ry, big]);
        }
        1 => {
            let big = b.r(30.0, 40.0);
            let cy = y + 0.85 * big;
            b.ellipsoid("bulb", glass, [0.0, cy, 0.0], [big, big, big]);
        }
        _ => {
            // A candle flame: a narrow ellipsoid and a pointed tip.
            let rx = b.r(1.3, 1.7) * br;
            let ry = b.r(2.0, 2.6) * rx;
            let cy = y + 0.8 * ry;
            b.ellipsoid("bulb", glass, [0.0, cy, 0.0], [rx, ry, rx]);
            let tip = b.r(0.3, 0.6) * ry;
            b.cone(
                "bulb_tip",
                glass,
                Axis::Y,
                [0.0, 0.0],
                0.45 * rx,
                0.05 * rx,
                cy + 0.85 * ry,
                cy + ry + tip,
            );
        }
    }
    if b.chance(0.2) {
        // A label ring printed on the collar.
        b.panel(
            "label",
            Mat::Dark,
            collar,
            Face::Front,
            [-0.3 * br, y - 0.7 * collar_h, 0.3 * br, y - 0.3 * collar_h],
            0.0,
            0.2,
        );
    }
}
