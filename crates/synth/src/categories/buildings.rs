//! Buildings: houses, barns, shops, towers, castles, churches, factories and tents. Walls
//! are boxes, roofs prisms; doors, windows, signs, clocks and stripes are thin plates on
//! the walls' faces.

use clipflip_geom::Rgba;

use crate::object::{Builder, Face};
use crate::palette::{Mat, Theme};
use crate::solid::{Axis, Profile};

use super::Category;

pub(super) const CATEGORIES: &[Category] = &[
    Category::new("house", "buildings", Theme::Building, house),
    Category::new("barn", "buildings", Theme::Building, barn),
    Category::new("shop", "buildings", Theme::Building, shop),
    Category::new("tower", "buildings", Theme::Building, tower),
    Category::new("castle", "buildings", Theme::Building, castle),
    Category::new("church", "buildings", Theme::Building, church),
    Category::new("factory", "buildings", Theme::Building, factory),
    Category::new("tent", "buildings", Theme::Bright, tent),
];

/// The most parts an optional detail may still be added at.
const BUDGET: usize = 56;

const GRASS: Mat = Mat::Fixed(Rgba::rgb(0x77, 0xB2, 0x55));
const GOLD: Mat = Mat::Fixed(Rgba::rgb(0xFF, 0xCC, 0x4D));
const BARN_RED: [u32; 4] = [0xA0041E, 0xBE1931, 0xC1694F, 0xDD2E44];

fn fixed(c: u32) -> Mat {
    Mat::Fixed(Rgba::rgb((c >> 16) as u8, (c >> 8) as u8, c as u8))
}

/// A rectangle `[a0, b0] × [a1, b1]` with a round arch on top (its apex at `b1`).
fn arch(a0: f64, b0: f64, a1: f64, b1: f64) -> Vec<[f64; 2]> {
    let r = 0.5 * (a1 - a0);
    let spring = (b1 - r).max(b0 + 0.1 * (b1 - b0));
    let r_y = b1 - spring;
    let c = 0.5 * (a0 + a1);
    let mut p = vec![[a0, b0], [a1, b0]];
    for k in 0..=10 {
        let t = std::f64::consts::PI * k as f64 / 10.0;
        p.push([c + r * t.cos(), spring + r_y * t.sin()]);
    }
    p
}

/// A plus-shaped window cross of bars `t` wide over `[a0, b0, a1, b1]`.
fn cross(r: [f64; 4], t: f64) -> Vec<[f64; 2]> {
    let (cx, cy) = (0.5 * (r[0] + r[2]), 0.5 * (r[1] + r[3]));
    let h = t / 2.0;
    vec![
        [cx - h, r[1]],
        [cx + h, r[1]],
        [cx + h, cy - h],
        [r[2], cy - h],
        [r[2], cy + h],
        [cx + h, cy + h],
        [cx + h, r[3]],
        [cx - h, r[3]],
        [cx - h, cy + h],
        [r[0], cy + h],
        [r[0], cy - h],
        [cx - h, cy - h],
    ]
}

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

/// The diagonal braces of a barn door over `r`, bars `t` wide: two polygons.
fn x_brace(r: [f64; 4], t: f64) -> [Vec<[f64; 2]>; 2] {
    [
        vec![
            [r[0], r[1]],
            [r[0] + t, r[1]],
            [r[2], r[3] - t],
            [r[2], r[3]],
            [r[2] - t, r[3]],
            [r[0], r[1] + t],
        ],
        vec![
            [r[2] - t, r[1]],
            [r[2], r[1]],
            [r[2], r[1] + t],
            [r[0] + t, r[3]],
            [r[0], r[3]],
            [r[0], r[3] - t],
        ],
    ]
}

/// A band following a roof's slopes: the polyline `line` thickened by `t` upward and out.
fn roof_band(line: &[[f64; 2]], t: f64) -> Vec<[f64; 2]> {
    let n = line.len();
    let mut outer = Vec::with_capacity(n);
    for k in 0..n {
        // The normal of the adjacent segments, averaged (a miter).
        let mut nx = 0.0;
        let mut ny = 0.0;
        for (a, c) in [(k.saturating_sub(1), k), (k, (k + 1).min(n - 1))] {
            if a == c {
                continue;
            }
            let (dx, dy) = (line[c][0] - line[a][0], line[c][1] - line[a][1]);
            let l = (dx * dx + dy * dy).sqrt().max(1e-9);
            nx += -dy / l;
            ny += dx / l;
        }
        let l = (nx * nx + ny * ny).sqrt().max(1e-9);
        // Going left to right along the roof, the left normal points up and out.
        outer.push([line[k][0] + t * nx / l, line[k][1] + t * ny / l]);
    }
    let mut p: Vec<[f64; 2]> = line.to_vec();
    p.reverse();
    outer.extend(p);
    outer
}

/// How a building's windows look.
#[derive(Clone, Copy)]
struct WinStyle {
    frame: Option<Mat>,
    glass: Mat,
    muntins: bool,
    arched: bool,
    sill: bool,
}

impl WinStyle {
    fn random(b: &mut Builder) -> WinStyle {
        let frame = if b.chance(0.6) {
            Some(b.pick(&[Mat::White, Mat::Light, Mat::WoodDark, Mat::Second]))
        } else {
            None
        };
        WinStyle {
            frame,
            glass: b.pick(&[Mat::Glass, Mat::Glass, Mat::Glass, Mat::Dark]),
            muntins: b.chance(0.4),
            arched: b.chance(0.12),
            sill: b.chance(0.25),
        }
    }
}

/// A window of size `ww × wh` centred at face coordinates `c` on face `face` of `wall`.
#[allow(clippy::too_many_arguments)]
fn window(
    b: &mut Builder,
    name: &str,
    wall: usize,
    face: Face,
    c: [f64; 2],
    ww: f64,
    wh: f64,
    s: &WinStyle,
) {
    let r = [
        c[0] - ww / 2.0,
        c[1] - wh / 2.0,
        c[0] + ww / 2.0,
        c[1] + wh / 2.0,
    ];
    let shape = |m: f64| {
        if s.arched {
            Profile::Polygon(arch(r[0] - m, r[1] - m, r[2] + m, r[3] + m))
        } else {
            Profile::rect(r[0] - m, r[1] - m, r[2] + m, r[3] + m)
        }
    };
    let on = match s.frame {
        Some(f) => b.on_face(&format!("{name}_frame"), f, wall, face, shape(1.2), 0.6),
        None => wall,
    };
    let g = b.on_face(name, s.glass, on, face, shape(0.0), 0.4);
    if s.muntins {
        let m = s.frame.unwrap_or(Mat::White);
        let m = if m == s.glass { Mat::White } else { m };
        b.on_face(
            &format!("{name}_muntins"),
            m,
            g,
            face,
            Profile::Polygon(cross(r, 0.09 * ww.min(wh))),
            0.2,
        );
    }
    if s.sill {
        let m = s.frame.unwrap_or(Mat::Light);
        b.panel(
            &format!("{name}_sill"),
            m,
            wall,
            face,
            [r[0] - 1.8, r[1] - 2.4, r[2] + 1.8, r[1] - 1.2],
            0.0,
            1.4,
        );
    }
}

/// A door of `r` on face `face` of `wall`: a plank or panel door, arched or square, with
/// an optional frame, a window and a knob. Returns the door.
fn door(b: &mut Builder, name: &str, wall: usize, face: Face, r: [f64; 4], arched: bool) -> usize {
    let mat = b.pick(&[Mat::Wood, Mat::WoodDark, Mat::Accent, Mat::Second]);
    let shape = |m: f64| {
        if arched {
            Profile::Polygon(arch(r[0] - m, r[1], r[2] + m, r[3] + m))
        } else {
            Profile::rect(r[0] - m, r[1], r[2] + m, r[3] + m)
        }
    };
    let on = if b.chance(0.45) {
        let fm = b.pick(&[Mat::White, Mat::Light, Mat::Second]);
        b.on_face(&format!("{name}_frame"), fm, wall, face, shape(1.2), 0.6)
    } else {
        wall
    };
    let d = b.on_face(name, mat, on, face, shape(0.0), 0.5);
    let w = r[2] - r[0];
    if !arched && b.chance(0.3) {
        let h = r[3] - r[1];
        b.panel(
            &format!("{name}_window"),
            Mat::Glass,
            d,
            face,
            [
                r[0] + 0.25 * w,
                r[3] - 0.32 * h,
                r[2] - 0.25 * w,
                r[3] - 0.1 * h,
            ],
            0.3,
            0.2,
        );
    }
    if b.chance(0.6) {
        let side = if face == Face::Front || face == Face::Right {
            0.75
        } else {
            0.25
        };
        b.knob(
            &format!("{name}_knob"),
            GOLD,
            d,
            face,
            [r[0] + side * w, r[1] + 0.45 * (r[3] - r[1])],
            (0.07 * w).clamp(0.5, 1.2),
            0.5,
        );
    }
    d
}

/// Evenly spaced centres of `n` things over `[a, b]`.
fn spread(a: f64, b: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|k| a + (k as f64 + 0.5) * (b - a) / n as f64)
        .collect()
}

/// A house: walls of one or two storeys on an optional plinth and lawn, a gable roof
/// (ridge along X or Z, its gable end with a vent), a hip roof or a flat roof with a
/// parapet; a door (framed, with a window or a knob) under an optional porch or on a
/// step; rows of windows on every wall (framed, with crosses, sills and shutters); an
/// optional chimney and an attached garage.
fn house(b: &mut Builder) {
    let w = b.r(50.0, 90.0);
    let d = b.r(36.0, 70.0);
    let storeys = if b.chance(0.35) { 2 } else { 1 };
    let sh = b.r(22.0, 30.0);
    let h = sh * storeys as f64 + b.r(2.0, 8.0);
    let lawn = b.chance(0.3);
    let y0 = if lawn { 1.5 } else { 0.0 };
    // An attached garage takes a side of the width.
    let garage = storeys == 2 && b.chance(0.35) || b.chance(0.12);
    let gw = if garage { b.r(0.3, 0.4) * w } else { 0.0 };
    let gs = b.pick(&[1.0, -1.0]);
    let (x0, x1) = if gs > 0.0 {
        (-w / 2.0, w / 2.0 - gw)
    } else {
        (-w / 2.0 + gw, w / 2.0)
    };
    let xm = 0.5 * (x0 + x1);
    let hw = 0.5 * (x1 - x0);
    if lawn {
        b.cuboid(
            "ground",
            GRASS,
            [-w / 2.0 - 6.0, 0.0, -d / 2.0 - 6.0],
            [w / 2.0 + 6.0, y0, d / 2.0 + 10.0],
        );
    }
    let plinth = b.chance(0.3);
    let ph = if plinth { b.r(2.0, 4.0) } else { 0.0 };
    if plinth {
        b.cuboid(
            "plinth",
            Mat::Second,
            [x0 - 0.5, y0, -d / 2.0 - 0.5],
            [x1 + 0.5, y0 + ph, d / 2.0 + 0.5],
        );
    }
    let walls = b.cuboid(
        "walls",
        Mat::Main,
        [x0, y0 + ph, -d / 2.0],
        [x1, y0 + h, d / 2.0],
    );
    let top = y0 + h;
    // The roof.
    let roof_h = b.r(0.3, 0.55) * hw.min(d / 2.0) * 2.0;
    let over = b.r(0.0, 5.0);
    let roof_mat = b.pick(&[
        Mat::Accent,
        Mat::Second,
        Mat::Dark,
        Mat::WoodDark,
        fixed(0xC1694F),
    ]);
    let kind = b.pick(&[0, 0, 0, 1, 1, 2, 3]);
    let roof = match kind {
        0 => b.prism(
            "roof",
            roof_mat,
            Axis::X,
            vec![
                [-d / 2.0 - over, top],
                [d / 2.0 + over, top],
                [0.0, top + roof_h],
            ],
            x0 - over,
            x1 + over,
        ),
        1 => b.prism(
            "roof",
            roof_mat,
            Axis::Z,
            vec![[x0 - over, top], [x1 + over, top], [xm, top + roof_h]],
            -d / 2.0 - over,
            d / 2.0 + over,
        ),
        2 => {
            let taper = b.r(0.05, 0.4);
            b.tapered(
                "roof",
                roof_mat,
                Axis::Y,
                [x0 - over, -d / 2.0 - over, x1 + over, d / 2.0 + over],
                top,
                top + 0.8 * roof_h,
                taper,
            )
        }
        _ => {
            let rt = b.r(1.5, 3.0);
            b.cuboid(
                "roof",
                roof_mat,
                [x0 - over * 0.5, top, -d / 2.0 - over * 0.5],
                [x1 + over * 0.5, top + rt, d / 2.0 + over * 0.5],
            )
        }
    };
    let roof_top = b.bounds(roof).1[1];
    // A vent or a round window in the gable end.
    if kind <= 1 && b.chance(0.5) {
        let vr = (0.12 * roof_h).clamp(1.5, 4.0);
        let vm = b.pick(&[Mat::Glass, Mat::White, Mat::Dark]);
        if kind == 0 {
            for (face, name) in [(Face::Right, "gable_vent_r"), (Face::Left, "gable_vent_l")] {
                b.knob(name, vm, roof, face, [0.0, top + 0.35 * roof_h], vr, 0.4);
            }
        } else {
            b.knob(
                "gable_vent",
                vm,
                roof,
                Face::Front,
                [xm, top + 0.35 * roof_h],
                vr,
                0.4,
            );
        }
    }
    if b.chance(0.5) {
        let cx = xm + b.r(-0.5, 0.5) * hw;
        let cz = b.r(-0.2, 0.2) * d;
        let cs = b.r(5.0, 9.0);
        // The roof's height over the chimney, so that it rises above the roof.
        let under = match kind {
            0 => top + roof_h * (1.0 - cz.abs() / (d / 2.0 + over)),
            1 => top + roof_h * (1.0 - (cx - xm).abs() / (hw + over)),
            _ => roof_top,
        };
        let ch = under + b.r(3.0, 9.0);
        let c = b.cuboid(
            "chimney",
            Mat::Second,
            [cx - cs / 2.0, top, cz - cs / 2.0],
            [cx + cs / 2.0, ch, cz + cs / 2.0],
        );
        if b.chance(0.5) {
            b.panel(
                "chimney_cap",
                Mat::Dark,
                c,
                Face::Top,
                [
                    cx - cs / 2.0 - 0.6,
                    cz - cs / 2.0 - 0.6,
                    cx + cs / 2.0 + 0.6,
                    cz + cs / 2.0 + 0.6,
                ],
                0.0,
                1.0,
            );
        }
    }
    // The door, with a porch or a step.
    let dw = b.r(9.0, 14.0);
    let dh = b.r(0.6, 0.8) * sh;
    let dx = xm + b.r(-0.5, 0.5) * (hw - dw);
    let dy = y0 + ph;
    let arched = b.chance(0.15);
    door(
        b,
        "door",
        walls,
        Face::Front,
        [dx - dw / 2.0, dy, dx + dw / 2.0, dy + dh],
        arched,
    );
    if b.chance(0.3) {
        let pd = b.r(5.0, 9.0);
        let pw = dw + b.r(4.0, 8.0);
        let py = dy + dh + b.r(2.0, 4.0);
        let prh = b.r(3.0, 6.0);
        b.prism(
            "porch_roof",
            roof_mat,
            Axis::Z,
            vec![[dx - pw / 2.0, py], [dx + pw / 2.0, py], [dx, py + prh]],
            d / 2.0,
            d / 2.0 + pd,
        );
        let post = b.cuboid(
            "porch_post_r",
            Mat::White,
            [dx + pw / 2.0 - 1.5, y0, d / 2.0 + pd - 1.5],
            [dx + pw / 2.0 - 0.3, py, d / 2.0 + pd - 0.3],
        );
        b.mirror(post, "porch_post_l", Axis::X, dx);
    } else if b.chance(0.35) {
        b.cuboid(
            "step",
            Mat::Light,
            [dx - dw / 2.0 - 2.0, y0, d / 2.0],
            [dx + dw / 2.0 + 2.0, y0 + 2.5, d / 2.0 + 4.0],
        );
    }
    if garage {
        let gh = b.r(0.65, 0.85) * sh;
        let gd = b.r(0.7, 0.95) * d;
        let (ga, gb) = if gs > 0.0 {
            (x1, w / 2.0)
        } else {
            (-w / 2.0, x0)
        };
        let gz0 = d / 2.0 - gd;
        let g = b.cuboid("garage", Mat::Main, [ga, y0, gz0], [gb, y0 + gh, d / 2.0]);
        b.cuboid(
            "garage_roof",
            roof_mat,
            [ga - 0.5, y0 + gh, gz0 - 1.0],
            [gb + 0.5, y0 + gh + 2.0, d / 2.0 + 1.0],
        );
        let gm = 0.15 * (gb - ga);
        let gdm = b.pick(&[Mat::White, Mat::Light, Mat::Second]);
        let gdoor = b.panel(
            "garage_door",
            gdm,
            g,
            Face::Front,
            [ga + gm, y0, gb - gm, y0 + 0.8 * gh],
            0.0,
            0.5,
        );
        for k in 1..4 {
            let y = y0 + k as f64 * 0.2 * gh;
            b.panel(
                &format!("garage_door_line_{k}"),
                Mat::Dark,
                gdoor,
                Face::Front,
                [ga + gm + 0.5, y - 0.25, gb - gm - 0.5, y + 0.25],
                0.0,
                0.1,
            );
        }
    }
    // Windows: a row per storey on each wall, avoiding the door.
    let ws = WinStyle::random(b);
    let win_w = b.r(7.0, 12.0);
    let win_h = win_w * b.r(0.9, 1.4);
    let shutters = b.chance(0.25);
    let shutter_mat = b.pick(&[Mat::Accent, Mat::Second, Mat::WoodDark, Mat::Dark]);
    let n_front = b.int(1, 3);
    let n_side = b.int(0, 2);
    let n_back = b.int(0, 3);
    for s in 0..storeys {
        let wy = y0 + ph + s as f64 * sh + b.r(0.5, 0.6) * sh;
        let wy = wy.min(top - win_h / 2.0 - 2.0);
        for (k, a) in spread(x0, x1, n_front).into_iter().enumerate() {
            if s == 0 && (a - dx).abs() < dw / 2.0 + win_w / 2.0 + 2.0 {
                continue;
            }
            if b.len() > BUDGET - 5 {
                break;
            }
            let name = format!("window_front_{s}_{k}");
            window(b, &name, walls, Face::Front, [a, wy], win_w, win_h, &ws);
            if shutters && b.len() < BUDGET - 2 {
                let sw = 0.45 * win_w;
                for (sx, side) in [(-1.0, "l"), (1.0, "r")] {
                    let xa = a + sx * (win_w / 2.0 + 1.5);
                    let xb = xa + sx * sw;
                    b.panel(
                        &format!("{name}_shutter_{side}"),
                        shutter_mat,
                        walls,
                        Face::Front,
                        [xa.min(xb), wy - win_h / 2.0, xa.max(xb), wy + win_h / 2.0],
                        0.0,
                        0.6,
                    );
                }
            }
        }
        for (face, side) in [(Face::Right, "right"), (Face::Left, "left")] {
            for (k, a) in spread(-d / 2.0, d / 2.0, n_side).into_iter().enumerate() {
                if b.len() > BUDGET - 3 {
                    break;
                }
                let name = format!("window_{side}_{s}_{k}");
                if garage && ((face == Face::Right) == (gs > 0.0)) {
                    // That wall is behind the garage up to its roof.
                    if s == 0 {
                        continue;
                    }
                }
                window(b, &name, walls, face, [a, wy], win_w, win_h, &ws);
            }
        }
        for (k, a) in spread(x0, x1, n_back).into_iter().enumerate() {
            if b.len() > BUDGET - 3 {
                break;
            }
            let name = format!("window_back_{s}_{k}");
            window(b, &name, walls, Face::Back, [a, wy], win_w, win_h, &ws);
        }
    }
}

/// A barn: long walls under a gambrel roof (or a plain gable), its front gable end in the
/// wall colour with a hayloft door; big double or sliding doors with X braces and white
/// trim; a row of side windows on both sides; an optional cupola on the ridge and a silo
/// beside it.
fn barn(b: &mut Builder) {
    let red = b.pick(&BARN_RED);
    let wall_mat = if b.chance(0.75) {
        fixed(red)
    } else {
        b.pick(&[Mat::Main, Mat::Wood])
    };
    let trim = if b.chance(0.75) {
        Mat::White
    } else {
        b.pick(&[Mat::Light, Mat::WoodDark, Mat::Second])
    };
    let roof_mat = b.pick(&[Mat::Dark, Mat::Metal, Mat::Second, fixed(0x66757F)]);
    let w = b.r(46.0, 66.0);
    let d = b.r(55.0, 90.0);
    let h = b.r(22.0, 32.0);
    let rh = b.r(0.45, 0.7) * w;
    let silo = b.chance(0.35);
    let sr = b.r(7.0, 11.0);
    // The barn's centre: left of x = 0 when a silo stands on the right.
    let ox = if silo { -(sr + 2.0) / 2.0 } else { 0.0 };
    let walls = b.cuboid(
        "walls",
        wall_mat,
        [ox - w / 2.0, 0.0, -d / 2.0],
        [ox + w / 2.0, h, d / 2.0],
    );
    // The roof line, seen from the front, left to right.
    let gambrel = b.chance(0.8);
    let line: Vec<[f64; 2]> = if gambrel {
        let kx = b.r(0.62, 0.75) * w / 2.0;
        let ky = h + b.r(0.5, 0.65) * rh;
        vec![
            [ox - w / 2.0, h],
            [ox - kx, ky],
            [ox, h + rh],
            [ox + kx, ky],
            [ox + w / 2.0, h],
        ]
    } else {
        vec![[ox - w / 2.0, h], [ox, h + 0.8 * rh], [ox + w / 2.0, h]]
    };
    let mut gable_profile = line.clone();
    gable_profile.reverse();
    let gable = b.prism("gable", wall_mat, Axis::Z, gable_profile, -d / 2.0, d / 2.0);
    let over = b.r(1.5, 4.0);
    let rt = b.r(1.5, 3.0);
    // The roof skin overhangs the walls at the eaves and both gable ends.
    let mut skin = line.clone();
    let n = skin.len();
    let (e0, e1) = (skin[0], skin[1]);
    let l0 = ((e1[0] - e0[0]).powi(2) + (e1[1] - e0[1]).powi(2)).sqrt();
    skin[0] = [
        e0[0] - over * (e1[0] - e0[0]) / l0,
        e0[1] - over * (e1[1] - e0[1]) / l0,
    ];
    skin[n - 1] = [2.0 * ox - skin[0][0], skin[0][1]];
    b.prism(
        "roof",
        roof_mat,
        Axis::Z,
        roof_band(&skin, rt),
        -d / 2.0 - over,
        d / 2.0 + over,
    );
    // The big doors on the front.
    let dw = b.r(0.4, 0.55) * w;
    let dh = b.r(0.7, 0.88) * h;
    let frame = b.panel(
        "door_frame",
        trim,
        walls,
        Face::Front,
        [ox - dw / 2.0 - 1.2, 0.0, ox + dw / 2.0 + 1.2, dh + 1.2],
        0.0,
        0.5,
    );
    let leaf_mat = b.pick(&[wall_mat, wall_mat, Mat::WoodDark, Mat::Wood]);
    let sliding = b.chance(0.3);
    let leaves: Vec<(&str, [f64; 4])> = if sliding {
        vec![("door", [ox - dw / 2.0, 0.0, ox + dw / 2.0, dh])]
    } else {
        vec![
            ("door_l", [ox - dw / 2.0, 0.0, ox - 0.3, dh]),
            ("door_r", [ox + 0.3, 0.0, ox + dw / 2.0, dh]),
        ]
    };
    let bt = b.r(1.0, 1.8);
    for (name, r) in leaves {
        let leaf = b.panel(name, leaf_mat, frame, Face::Front, r, 0.0, 0.5);
        let inner = [r[0] + bt, r[1] + bt, r[2] - bt, r[3] - bt];
        b.on_face(
            &format!("{name}_border"),
            trim,
            leaf,
            Face::Front,
            Profile::holed(
                Profile::rect(r[0], r[1], r[2], r[3]),
                Profile::rect(inner[0], inner[1], inner[2], inner[3]),
            ),
            0.4,
        );
        let [p, q] = x_brace(inner, bt);
        b.on_face(
            &format!("{name}_brace_a"),
            trim,
            leaf,
            Face::Front,
            Profile::Polygon(p),
            0.3,
        );
        b.on_face(
            &format!("{name}_brace_b"),
            trim,
            leaf,
            Face::Front,
            Profile::Polygon(q),
            0.3,
        );
    }
    if sliding {
        b.cuboid(
            "door_track",
            Mat::Dark,
            [ox - dw / 2.0 - 6.0, dh + 1.2, d / 2.0],
            [ox + dw / 2.0 + 6.0, dh + 2.4, d / 2.0 + 1.2],
        );
    }
    // The hayloft door in the gable, with a hood over it.
    let hy0 = h + 1.5;
    let hl = b.r(0.22, 0.32) * w;
    let hh = (0.45 * rh).min(hl * 1.3);
    let hr = [ox - hl / 2.0, hy0, ox + hl / 2.0, hy0 + hh];
    let hay = b.panel(
        "hayloft_frame",
        trim,
        gable,
        Face::Front,
        [hr[0] - 1.0, hr[1] - 1.0, hr[2] + 1.0, hr[3] + 1.0],
        0.0,
        0.5,
    );
    let hd = b.panel("hayloft_door", leaf_mat, hay, Face::Front, hr, 0.0, 0.4);
    if b.chance(0.6) {
        let [p, q] = x_brace(hr, 0.8 * bt);
        b.on_face(
            "hayloft_brace_a",
            trim,
            hd,
            Face::Front,
            Profile::Polygon(p),
            0.3,
        );
        b.on_face(
            "hayloft_brace_b",
            trim,
            hd,
            Face::Front,
            Profile::Polygon(q),
            0.3,
        );
    }
    if b.chance(0.4) {
        let ry = b.bounds(hd).1[1];
        b.cuboid(
            "hay_hood",
            roof_mat,
            [ox - 2.0, ry + 1.0, d / 2.0 - 2.0],
            [ox + 2.0, (ry + 4.0).min(h + rh - 1.0), d / 2.0 + 5.0],
        );
    }
    // Side windows, the same on both sides.
    let n = b.int(0, 4);
    let ws = b.r(5.0, 8.0);
    let wy = b.r(0.55, 0.7) * h;
    let win_glass = b.pick(&[Mat::Glass, Mat::Dark, Mat::White]);
    for (k, z) in spread(-d / 2.0 + 4.0, d / 2.0 - 4.0, n)
        .into_iter()
        .enumerate()
    {
        let f = b.panel(
            &format!("window_r_{k}_frame"),
            trim,
            walls,
            Face::Right,
            [
                z - ws / 2.0 - 1.0,
                wy - ws / 2.0 - 1.0,
                z + ws / 2.0 + 1.0,
                wy + ws / 2.0 + 1.0,
            ],
            0.0,
            0.5,
        );
        let g = b.panel(
            &format!("window_r_{k}"),
            win_glass,
            f,
            Face::Right,
            [z - ws / 2.0, wy - ws / 2.0, z + ws / 2.0, wy + ws / 2.0],
            0.0,
            0.3,
        );
        b.mirror(f, &format!("window_l_{k}_frame"), Axis::X, ox);
        b.mirror(g, &format!("window_l_{k}"), Axis::X, ox);
    }
    // White trim along the front corners.
    if b.chance(0.5) {
        let c = b.panel(
            "corner_trim_r",
            trim,
            walls,
            Face::Front,
            [ox + w / 2.0 - 1.5, 0.0, ox + w / 2.0, h],
            0.0,
            0.4,
        );
        b.mirror(c, "corner_trim_l", Axis::X, ox);
    }
    if b.chance(0.4) {
        // A cupola on the ridge.
        let cs = b.r(5.0, 8.0);
        let ridge = h + if gambrel { rh } else { 0.8 * rh };
        let ch = b.r(4.0, 7.0);
        let cz = b.r(-0.2, 0.2) * d;
        let cup = b.cuboid(
            "cupola",
            wall_mat,
            [ox - cs / 2.0, ridge - 2.0, cz - cs / 2.0],
            [ox + cs / 2.0, ridge + ch, cz + cs / 2.0],
        );
        b.panel(
            "cupola_louvre",
            Mat::Dark,
            cup,
            Face::Front,
            [ox - cs / 3.0, ridge + 0.5, ox + cs / 3.0, ridge + ch - 1.0],
            0.0,
            0.3,
        );
        b.tapered(
            "cupola_roof",
            roof_mat,
            Axis::Y,
            [
                ox - cs / 2.0 - 1.0,
                cz - cs / 2.0 - 1.0,
                ox + cs / 2.0 + 1.0,
                cz + cs / 2.0 + 1.0,
            ],
            ridge + ch,
            ridge + ch + 0.6 * cs,
            0.05,
        );
    }
    if silo {
        let sh = (h + rh) * b.r(1.1, 1.5);
        let sx = ox + w / 2.0 + 2.0 + sr;
        let sz = -d / 2.0 + sr + b.r(2.0, 10.0);
        let silo_mat = b.pick(&[Mat::Light, Mat::Metal, wall_mat, Mat::White]);
        b.cylinder("silo", silo_mat, Axis::Y, [sx, sh / 2.0, sz], sr, sh);
        b.ellipsoid(
            "silo_dome",
            roof_mat,
            [sx, sh, sz],
            [sr * 1.02, 0.7 * sr, sr * 1.02],
        );
        for k in 1..3 {
            let y = sh * k as f64 / 3.0;
            b.cylinder(
                &format!("silo_band_{k}"),
                Mat::Dark,
                Axis::Y,
                [sx, y, sz],
                sr + 0.25,
                1.0,
            );
        }
    }
}

/// A shop: one or two storeys under a flat roof with a cornice, a false front or a gable;
/// a storefront of big framed windows around a glass door over a kick plate, a striped or
/// plain awning with a scalloped valance, a sign board with lettering (or a hanging blade
/// sign), upper windows, optional planters.
fn shop(b: &mut Builder) {
    let w = b.r(50.0, 80.0);
    let d = b.r(30.0, 50.0);
    let storeys = if b.chance(0.4) { 2 } else { 1 };
    let sh = b.r(28.0, 36.0);
    let h = sh + (storeys - 1) as f64 * b.r(20.0, 26.0);
    let walls = b.cuboid(
        "walls",
        Mat::Main,
        [-w / 2.0, 0.0, -d / 2.0],
        [w / 2.0, h, d / 2.0],
    );
    let trim = b.pick(&[Mat::White, Mat::Second, Mat::Dark, Mat::Light]);
    match b.pick(&[0, 0, 1, 2]) {
        0 => {
            let ct = b.r(2.0, 4.0);
            b.cuboid(
                "cornice",
                trim,
                [-w / 2.0 - 1.5, h, -d / 2.0 - 1.5],
                [w / 2.0 + 1.5, h + ct, d / 2.0 + 1.5],
            );
        }
        1 => {
            // A false front rising above the roof line.
            let fh = b.r(6.0, 12.0);
            let stepped = b.chance(0.5);
            let mut p = vec![[-w / 2.0, h], [w / 2.0, h], [w / 2.0, h + 0.6 * fh]];
            if stepped {
                p.push([0.25 * w, h + 0.6 * fh]);
                p.push([0.25 * w, h + fh]);
                p.push([-0.25 * w, h + fh]);
                p.push([-0.25 * w, h + 0.6 * fh]);
            } else {
                p.push([0.0, h + fh]);
            }
            p.push([-w / 2.0, h + 0.6 * fh]);
            b.prism("false_front", Mat::Main, Axis::Z, p, d / 2.0 - 2.0, d / 2.0);
            b.cuboid(
                "roof",
                Mat::Dark,
                [-w / 2.0, h, -d / 2.0],
                [w / 2.0, h + 1.0, d / 2.0 - 2.0],
            );
        }
        _ => {
            let rh = b.r(0.3, 0.5) * d;
            let roof_mat = b.pick(&[Mat::Accent, Mat::Dark, Mat::Second]);
            b.prism(
                "roof",
                roof_mat,
                Axis::X,
                vec![[-d / 2.0 - 2.0, h], [d / 2.0 + 2.0, h], [0.0, h + rh]],
                -w / 2.0 - 1.5,
                w / 2.0 + 1.5,
            );
        }
    }
    // The storefront.
    let kick = b.r(3.0, 6.0);
    let sf_top = b.r(0.62, 0.72) * sh;
    b.panel(
        "kick_plate",
        trim,
        walls,
        Face::Front,
        [-w / 2.0 + 2.0, 0.0, w / 2.0 - 2.0, kick],
        0.0,
        0.6,
    );
    let dw = b.r(9.0, 13.0);
    let dx = if b.chance(0.7) {
        0.0
    } else {
        b.pick(&[-1.0, 1.0]) * (w / 2.0 - dw / 2.0 - 5.0)
    };
    let frame_mat = b.pick(&[Mat::Dark, Mat::White, Mat::WoodDark, Mat::Second]);
    let df = b.panel(
        "door_frame",
        frame_mat,
        walls,
        Face::Front,
        [dx - dw / 2.0 - 1.0, 0.0, dx + dw / 2.0 + 1.0, sf_top + 1.0],
        0.0,
        0.6,
    );
    let dg = b.panel(
        "door",
        Mat::Glass,
        df,
        Face::Front,
        [dx - dw / 2.0, 0.5, dx + dw / 2.0, sf_top],
        0.0,
        0.3,
    );
    b.panel(
        "door_handle",
        Mat::Metal,
        dg,
        Face::Front,
        [
            dx + dw / 2.0 - 2.5,
            0.4 * sf_top,
            dx + dw / 2.0 - 1.5,
            0.6 * sf_top,
        ],
        0.4,
        0.6,
    );
    // The display windows on both sides of the door.
    let mullions = b.int(0, 2);
    for (side, a, c) in [
        ("l", -w / 2.0 + 3.0, dx - dw / 2.0 - 3.0),
        ("r", dx + dw / 2.0 + 3.0, w / 2.0 - 3.0),
    ] {
        if c - a < 6.0 {
            continue;
        }
        let f = b.panel(
            &format!("display_frame_{side}"),
            frame_mat,
            walls,
            Face::Front,
            [a, kick + 0.5, c, sf_top + 1.0],
            0.0,
            0.6,
        );
        let g = b.panel(
            &format!("display_window_{side}"),
            Mat::Glass,
            f,
            Face::Front,
            [a + 1.0, kick + 1.5, c - 1.0, sf_top],
            0.0,
            0.3,
        );
        for (k, x) in spread(a, c, mullions + 1).into_iter().enumerate().skip(1) {
            let x = x - 0.5 * (c - a) / (mullions + 1) as f64;
            b.panel(
                &format!("mullion_{side}_{k}"),
                frame_mat,
                g,
                Face::Front,
                [x - 0.5, kick + 1.5, x + 0.5, sf_top],
                0.0,
                0.2,
            );
        }
    }
    // The awning over the storefront.
    let ay = sf_top + b.r(2.0, 4.0);
    let ad = b.r(6.0, 12.0);
    let ah = b.r(3.0, 7.0);
    let vh = b.r(2.0, 4.0);
    if b.chance(0.8) {
        let aw = w - b.r(2.0, 8.0);
        let striped = b.chance(0.7);
        let scallop = b.chance(0.5);
        let n = if striped { b.int(5, 9) } else { 1 };
        let c1 = b.pick(&[Mat::Accent, Mat::Second, fixed(0xDD2E44), fixed(0x77B255)]);
        let c2 = b.pick(&[Mat::White, Mat::White, Mat::Light]);
        let z0 = d / 2.0;
        for k in 0..n {
            let xa = -aw / 2.0 + k as f64 * aw / n as f64;
            let xb = xa + aw / n as f64;
            let m = if k % 2 == 0 { c1 } else { c2 };
            b.prism(
                &format!("awning_{k}"),
                m,
                Axis::X,
                bar([z0, ay], [z0 + ad, ay - ah], 0.8),
                xa,
                xb,
            );
            let vb = ay - ah - vh;
            let profile = if scallop {
                let r = 0.5 * (xb - xa);
                let mut p = vec![[xb, ay - ah], [xa, ay - ah]];
                for j in 0..=8 {
                    let t = std::f64::consts::PI * (1.0 + j as f64 / 8.0);
                    p.push([
                        0.5 * (xa + xb) + r * t.cos(),
                        vb + 0.6 * r.min(vh) * t.sin(),
                    ]);
                }
                p
            } else {
                vec![[xa, vb], [xb, vb], [xb, ay - ah], [xa, ay - ah]]
            };
            b.prism(
                &format!("valance_{k}"),
                m,
                Axis::Z,
                profile,
                z0 + ad - 0.6,
                z0 + ad,
            );
        }
    }
    // The sign.
    let sign_mat = b.pick(&[
        Mat::Accent,
        Mat::White,
        Mat::WoodDark,
        Mat::Dark,
        Mat::Second,
    ]);
    let letter_mat = if sign_mat == Mat::White || sign_mat == Mat::Accent {
        Mat::Dark
    } else {
        Mat::White
    };
    if b.chance(0.75) {
        let sw = b.r(0.5, 0.85) * w;
        let sy0 = ay + 1.5;
        let sy1 = (sy0 + b.r(5.0, 9.0)).min(sh + 4.0).max(sy0 + 4.0);
        let top = if storeys == 1 { h - 1.0 } else { sh + 2.0 };
        let sy1 = sy1.min(top).max(sy0 + 2.5);
        let sign = b.panel(
            "sign",
            sign_mat,
            walls,
            Face::Front,
            [-sw / 2.0, sy0, sw / 2.0, sy1],
            0.5,
            1.0,
        );
        let n = b.int(3, 7);
        let lw = 0.7 * sw / n as f64;
        for (k, x) in spread(-0.4 * sw, 0.4 * sw, n).into_iter().enumerate() {
            b.panel(
                &format!("letter_{k}"),
                letter_mat,
                sign,
                Face::Front,
                [
                    x - 0.35 * lw,
                    sy0 + 0.25 * (sy1 - sy0),
                    x + 0.35 * lw,
                    sy1 - 0.25 * (sy1 - sy0),
                ],
                0.0,
                0.2,
            );
        }
    } else {
        // A blade sign hanging from a bracket at the corner.
        let sx = w / 2.0 - 4.0;
        let by = sf_top + b.r(8.0, 14.0).min(h - sf_top - 2.0);
        b.cuboid(
            "sign_bracket",
            Mat::Dark,
            [sx - 0.4, by, d / 2.0],
            [sx + 0.4, by + 0.8, d / 2.0 + 10.0],
        );
        let bs = b.r(6.0, 9.0);
        let blade = b.cuboid(
            "sign",
            sign_mat,
            [sx - 0.5, by - bs, d / 2.0 + 2.0],
            [sx + 0.5, by, d / 2.0 + 2.0 + 0.9 * bs],
        );
        for (face, name) in [(Face::Right, "sign_mark_r"), (Face::Left, "sign_mark_l")] {
            b.knob(
                name,
                letter_mat,
                blade,
                face,
                [d / 2.0 + 2.0 + 0.45 * bs, by - bs / 2.0],
                0.3 * bs,
                0.2,
            );
        }
    }
    // Upper windows.
    if storeys == 2 {
        let ws = WinStyle::random(b);
        let n = b.int(2, 4);
        let ww = b.r(6.0, 10.0);
        let wh = ww * b.r(1.0, 1.5);
        let wy = 0.5 * (sh + h);
        for (k, x) in spread(-w / 2.0, w / 2.0, n).into_iter().enumerate() {
            if b.len() > BUDGET - 3 {
                break;
            }
            window(
                b,
                &format!("window_up_{k}"),
                walls,
                Face::Front,
                [x, wy],
                ww,
                wh,
                &ws,
            );
        }
    }
    if b.len() < BUDGET - 4 && b.chance(0.3) {
        // Planters beside the door.
        let px = dx + dw / 2.0 + 5.0;
        if px + 3.0 < w / 2.0 {
            let pl = b.cuboid(
                "planter_r",
                Mat::WoodDark,
                [px, 0.0, d / 2.0 + 0.5],
                [px + 5.0, 4.0, d / 2.0 + 4.5],
            );
            let bush = b.ellipsoid(
                "bush_r",
                GRASS,
                [px + 2.5, 5.5, d / 2.0 + 2.5],
                [3.0, 2.5, 2.2],
            );
            b.mirror(pl, "planter_l", Axis::X, dx);
            b.mirror(bush, "bush_l", Axis::X, dx);
        }
    }
    if b.chance(0.5) {
        b.panel(
            "back_door",
            Mat::WoodDark,
            walls,
            Face::Back,
            [-w / 4.0 - 5.0, 0.0, -w / 4.0 + 5.0, 0.7 * sh],
            0.0,
            0.5,
        );
    }
}

/// A tower: a lighthouse (stacked tapering segments, striped or plain, a gallery with a
/// railing, a glass lantern room under a dome), a clock tower (a square shaft with string
/// courses, clock faces on four sides, a belfry and a pyramid, spire or dome roof) or a
/// round stone tower under a cone roof.
fn tower(b: &mut Builder) {
    match b.pick(&[0, 0, 1, 1, 2]) {
        0 => lighthouse(b),
        1 => clock_tower(b),
        _ => round_tower(b),
    }
}

fn lighthouse(b: &mut Builder) {
    let r0 = b.r(9.0, 14.0);
    let r1 = r0 * b.r(0.55, 0.8);
    let hb = b.r(55.0, 70.0);
    let base_h = b.r(2.0, 5.0);
    let base_mat = b.pick(&[Mat::Light, Mat::Second, Mat::Dark]);
    let base_r = r0 * b.r(1.25, 1.6);
    b.cylinder(
        "base",
        base_mat,
        Axis::Y,
        [0.0, base_h / 2.0, 0.0],
        base_r,
        base_h,
    );
    let n = b.int(3, 6);
    let striped = b.chance(0.7);
    let c1 = b.pick(&[Mat::White, Mat::Main]);
    let c2 = b.pick(&[fixed(0xDD2E44), fixed(0xBE1931), Mat::Accent, Mat::Dark]);
    let seg = hb / n as f64;
    let radius = |y: f64| r0 + (r1 - r0) * (y / hb);
    let mut segs = Vec::new();
    for k in 0..n {
        let ya = k as f64 * seg;
        let m = if striped && k % 2 == 1 { c2 } else { c1 };
        let s = b.cone(
            &format!("body_{k}"),
            m,
            Axis::Y,
            [0.0, 0.0],
            radius(ya),
            radius(ya + seg),
            base_h + ya,
            base_h + ya + seg,
        );
        segs.push(s);
    }
    let top = base_h + hb;
    // The door on the bottom segment, small windows up the others.
    let dw = 0.5 * r0;
    let dh = (0.8 * seg).min(12.0);
    b.on_face(
        "door",
        Mat::WoodDark,
        segs[0],
        Face::Front,
        Profile::Polygon(arch(-dw / 2.0, base_h, dw / 2.0, base_h + dh)),
        0.5,
    );
    for (k, &s) in segs.iter().enumerate().skip(1) {
        if b.chance(0.6) {
            let y = base_h + (k as f64 + 0.5) * seg;
            let ws = (0.3 * radius(y)).min(0.45 * seg);
            b.on_face(
                &format!("window_{k}"),
                Mat::Dark,
                s,
                Face::Front,
                Profile::Polygon(arch(-ws / 2.0, y - ws * 0.7, ws / 2.0, y + ws * 0.7)),
                0.4,
            );
        }
    }
    // The gallery, its railing, the lantern and its dome.
    let gr = r1 + b.r(2.5, 4.5);
    let gt = b.r(1.2, 2.5);
    let dark = b.pick(&[Mat::Dark, c2, Mat::Metal]);
    b.cylinder("gallery", dark, Axis::Y, [0.0, top + gt / 2.0, 0.0], gr, gt);
    let rail_h = b.r(2.5, 4.0);
    b.tube(
        "railing",
        dark,
        Axis::Y,
        [0.0, top + gt + rail_h / 2.0, 0.0],
        gr,
        gr - 0.5,
        rail_h,
    );
    let lr = r1 * b.r(0.6, 0.85);
    let lh = b.r(6.0, 10.0);
    let lantern_mat = b.pick(&[WARM_GLASS, Mat::Glass]);
    let lantern = b.cylinder(
        "lantern",
        lantern_mat,
        Axis::Y,
        [0.0, top + gt + lh / 2.0, 0.0],
        lr,
        lh,
    );
    let _ = lantern;
    let lt = top + gt + lh;
    b.cylinder(
        "lantern_roof_rim",
        dark,
        Axis::Y,
        [0.0, lt + 0.5, 0.0],
        lr + 1.0,
        1.0,
    );
    if b.chance(0.5) {
        b.ellipsoid(
            "dome",
            dark,
            [0.0, lt + 1.0, 0.0],
            [lr + 0.5, 0.7 * lr, lr + 0.5],
        );
    } else {
        b.cone(
            "dome",
            dark,
            Axis::Y,
            [0.0, 0.0],
            lr + 1.0,
            0.15 * lr,
            lt + 1.0,
            lt + 1.0 + lr,
        );
    }
    b.cylinder(
        "vane",
        Mat::Dark,
        Axis::Y,
        [0.0, lt + lr + 2.0, 0.0],
        0.3,
        4.0,
    );
    if b.chance(0.35) {
        // The keeper's house at the foot.
        let kw = b.r(14.0, 20.0);
        let kd = b.r(10.0, 16.0);
        let kh = b.r(8.0, 12.0);
        let kx = r0 + kw / 2.0 - 2.0;
        let kh_ = b.cuboid(
            "keepers_house",
            c1,
            [kx - kw / 2.0, 0.0, -kd / 2.0],
            [kx + kw / 2.0, kh, kd / 2.0],
        );
        b.prism(
            "keepers_roof",
            c2,
            Axis::X,
            vec![
                [-kd / 2.0 - 1.0, kh],
                [kd / 2.0 + 1.0, kh],
                [0.0, kh + 0.4 * kd],
            ],
            kx - kw / 2.0,
            kx + kw / 2.0 + 1.0,
        );
        b.panel(
            "keepers_window",
            Mat::Glass,
            kh_,
            Face::Front,
            [kx - 2.0, 0.4 * kh, kx + 2.0, 0.75 * kh],
            0.0,
            0.4,
        );
    }
}

const WARM_GLASS: Mat = Mat::Fixed(Rgba::rgb(0xFF, 0xE8, 0x8C));

/// A clock face on face `face` of `on` at face coordinates `c`.
fn clock(b: &mut Builder, name: &str, on: usize, face: Face, c: [f64; 2], r: f64) {
    let rim = b.knob(&format!("{name}_rim"), Mat::Dark, on, face, c, r + 0.6, 0.3);
    let dial = b.knob(name, Mat::White, rim, face, c, r, 0.3);
    b.panel(
        &format!("{name}_hand_h"),
        Mat::Dark,
        dial,
        face,
        [c[0] - 0.25, c[1], c[0] + 0.25, c[1] + 0.55 * r],
        0.0,
        0.2,
    );
    b.panel(
        &format!("{name}_hand_m"),
        Mat::Dark,
        dial,
        face,
        [c[0], c[1] - 0.2, c[0] + 0.8 * r, c[1] + 0.2],
        0.0,
        0.2,
    );
}

fn clock_tower(b: &mut Builder) {
    let s = b.r(14.0, 22.0);
    let shaft_h = b.r(40.0, 58.0);
    let base_h = b.r(4.0, 8.0);
    let stone = Mat::Main;
    let trim = b.pick(&[Mat::Second, Mat::Light, Mat::White]);
    let base = b.cuboid(
        "plinth",
        trim,
        [-s / 2.0 - 2.0, 0.0, -s / 2.0 - 2.0],
        [s / 2.0 + 2.0, base_h, s / 2.0 + 2.0],
    );
    let _ = base;
    let shaft = b.cuboid(
        "shaft",
        stone,
        [-s / 2.0, base_h, -s / 2.0],
        [s / 2.0, base_h + shaft_h, s / 2.0],
    );
    let dw = 0.4 * s;
    door(
        b,
        "door",
        shaft,
        Face::Front,
        [-dw / 2.0, base_h, dw / 2.0, base_h + 1.8 * dw],
        true,
    );
    let courses = b.int(0, 2);
    for k in 0..courses {
        let y = base_h + shaft_h * (k as f64 + 1.0) / (courses as f64 + 1.0);
        b.cuboid(
            &format!("string_course_{k}"),
            trim,
            [-s / 2.0 - 0.8, y - 0.8, -s / 2.0 - 0.8],
            [s / 2.0 + 0.8, y + 0.8, s / 2.0 + 0.8],
        );
    }
    if b.chance(0.6) {
        let ws = 0.18 * s;
        let y = base_h + 0.62 * shaft_h;
        for (face, name) in [(Face::Front, "slit_front"), (Face::Back, "slit_back")] {
            b.on_face(
                name,
                Mat::Dark,
                shaft,
                face,
                Profile::Polygon(arch(-ws / 2.0, y - 2.0 * ws, ws / 2.0, y + 2.0 * ws)),
                0.4,
            );
        }
    }
    // The clock stage: a wider block with four faces.
    let cs = s + b.r(1.0, 3.0);
    let ch = cs * b.r(0.9, 1.2);
    let y0 = base_h + shaft_h;
    let stage = b.cuboid(
        "clock_stage",
        stone,
        [-cs / 2.0, y0, -cs / 2.0],
        [cs / 2.0, y0 + ch, cs / 2.0],
    );
    let cr = 0.36 * cs;
    let cy = y0 + ch / 2.0;
    for (face, name) in [
        (Face::Front, "clock_front"),
        (Face::Back, "clock_back"),
        (Face::Right, "clock_right"),
        (Face::Left, "clock_left"),
    ] {
        clock(b, name, stage, face, [0.0, cy], cr);
    }
    let mut top = y0 + ch;
    b.cuboid(
        "cornice",
        trim,
        [-cs / 2.0 - 1.0, top, -cs / 2.0 - 1.0],
        [cs / 2.0 + 1.0, top + 1.5, cs / 2.0 + 1.0],
    );
    top += 1.5;
    if b.chance(0.6) {
        // An open belfry: arched openings on the four sides.
        let bh = b.r(0.6, 0.9) * cs;
        let belfry = b.cuboid(
            "belfry",
            stone,
            [-s / 2.0, top, -s / 2.0],
            [s / 2.0, top + bh, s / 2.0],
        );
        let ow = 0.45 * s;
        for (face, name) in [
            (Face::Front, "opening_front"),
            (Face::Back, "opening_back"),
            (Face::Right, "opening_right"),
            (Face::Left, "opening_left"),
        ] {
            b.on_face(
                name,
                Mat::Dark,
                belfry,
                face,
                Profile::Polygon(arch(-ow / 2.0, top + 1.5, ow / 2.0, top + bh - 1.5)),
                0.3,
            );
        }
        top += bh;
    }
    let roof_mat = b.pick(&[
        Mat::Dark,
        Mat::Accent,
        fixed(0x5C9E31),
        fixed(0x3B88C3),
        Mat::Second,
    ]);
    let rs = s + 2.0;
    let tip = match b.pick(&[0, 0, 1, 2]) {
        0 => {
            let rh = b.r(0.5, 0.9) * rs;
            b.tapered(
                "roof",
                roof_mat,
                Axis::Y,
                [-rs / 2.0, -rs / 2.0, rs / 2.0, rs / 2.0],
                top,
                top + rh,
                0.04,
            );
            top + rh
        }
        1 => {
            let rh = b.r(1.4, 2.4) * rs;
            b.tapered(
                "spire",
                roof_mat,
                Axis::Y,
                [-rs / 2.0, -rs / 2.0, rs / 2.0, rs / 2.0],
                top,
                top + rh,
                0.03,
            );
            top + rh
        }
        _ => {
            let dr = 0.48 * rs;
            b.cylinder("drum", stone, Axis::Y, [0.0, top + 1.0, 0.0], dr, 2.0);
            b.ellipsoid("dome", roof_mat, [0.0, top + 2.0, 0.0], [dr, 0.9 * dr, dr]);
            top + 2.0 + 0.9 * dr
        }
    };
    let finial = b.pick(&[GOLD, Mat::Dark, Mat::Metal]);
    b.cylinder("finial", finial, Axis::Y, [0.0, tip + 1.5, 0.0], 0.35, 4.0);
    b.ellipsoid(
        "finial_ball",
        finial,
        [0.0, tip + 3.5, 0.0],
        [0.8, 0.8, 0.8],
    );
}

fn round_tower(b: &mut Builder) {
    let r = b.r(10.0, 16.0);
    let h = b.r(50.0, 70.0);
    let body = b.cylinder("body", Mat::Main, Axis::Y, [0.0, h / 2.0, 0.0], r, h);
    let dw = 0.45 * r;
    door(
        b,
        "door",
        body,
        Face::Front,
        [-dw / 2.0, 0.0, dw / 2.0, 1.8 * dw],
        true,
    );
    let n = b.int(1, 3);
    for k in 0..n {
        let y = h * (0.4 + 0.5 * k as f64 / n as f64);
        let ws = b.r(0.15, 0.25) * r;
        for (face, name) in [(Face::Front, "front"), (Face::Back, "back")] {
            b.on_face(
                &format!("window_{name}_{k}"),
                Mat::Dark,
                body,
                face,
                Profile::Polygon(arch(-ws / 2.0, y - 1.5 * ws, ws / 2.0, y + 1.5 * ws)),
                0.4,
            );
        }
    }
    let corbel_h = b.r(3.0, 5.0);
    let cr = r + b.r(1.0, 2.5);
    b.cylinder(
        "corbel",
        Mat::Second,
        Axis::Y,
        [0.0, h + corbel_h / 2.0, 0.0],
        cr,
        corbel_h,
    );
    let top = h + corbel_h;
    if b.chance(0.6) {
        let roof_mat = b.pick(&[Mat::Accent, Mat::Dark, fixed(0x3B88C3), fixed(0xC1694F)]);
        let rh = cr * b.r(1.2, 2.2);
        b.cone(
            "roof",
            roof_mat,
            Axis::Y,
            [0.0, 0.0],
            cr + 1.5,
            0.05,
            top,
            top + rh,
        );
        if b.chance(0.6) {
            b.cylinder(
                "flag_pole",
                Mat::Dark,
                Axis::Y,
                [0.0, top + rh + 3.0, 0.0],
                0.3,
                7.0,
            );
            b.prism(
                "flag",
                Mat::Accent,
                Axis::Z,
                vec![
                    [0.3, top + rh + 6.5],
                    [5.0, top + rh + 5.2],
                    [0.3, top + rh + 3.8],
                ],
                -0.2,
                0.2,
            );
        }
    } else {
        // Battlements round the top.
        let m = b.int(6, 9);
        let ms = b.r(2.5, 3.5);
        for k in 0..m {
            let a = std::f64::consts::TAU * (k as f64 + 0.5) / m as f64;
            let (x, z) = ((cr - ms / 2.0) * a.sin(), (cr - ms / 2.0) * a.cos());
            b.cuboid(
                &format!("merlon_{k}"),
                Mat::Second,
                [x - ms / 2.0, top, z - ms / 2.0],
                [x + ms / 2.0, top + ms, z + ms / 2.0],
            );
        }
    }
}

/// A castle: curtain walls round a courtyard with battlements (repeated merlons), round or
/// square corner towers under cone roofs or crowned with merlons, an arched gate with a
/// portcullis or doors and an optional drawbridge, arrow slits, a keep inside and flags.
fn castle(b: &mut Builder) {
    let w = b.r(70.0, 95.0);
    let d = b.r(50.0, 80.0);
    let wt = b.r(4.0, 6.0);
    let wh = b.r(18.0, 28.0);
    let stone = Mat::Main;
    let dark_stone = Mat::Second;
    let round = b.chance(0.7);
    let tr = b.r(7.0, 11.0);
    let th = wh + b.r(8.0, 18.0);
    let coned = b.chance(0.5);
    let roof_mat = b.pick(&[
        fixed(0x3B88C3),
        Mat::Accent,
        fixed(0xDD2E44),
        Mat::Dark,
        fixed(0x744EAA),
    ]);
    let ms = b.r(2.5, 3.5);
    // A keep inside leaves fewer parts for the merlons.
    let has_keep = b.chance(0.75);
    let (max_front, max_side, tower_merlons) = if has_keep {
        (6.0, 2.0, 4)
    } else {
        (8.0, 4.0, 5)
    };
    // The curtain walls.
    let front = b.cuboid(
        "wall_front",
        stone,
        [-w / 2.0, 0.0, d / 2.0 - wt],
        [w / 2.0, wh, d / 2.0],
    );
    b.cuboid(
        "wall_back",
        stone,
        [-w / 2.0, 0.0, -d / 2.0],
        [w / 2.0, wh, -d / 2.0 + wt],
    );
    let side = b.cuboid(
        "wall_right",
        stone,
        [w / 2.0 - wt, 0.0, -d / 2.0 + wt],
        [w / 2.0, wh, d / 2.0 - wt],
    );
    b.mirror_x(side, "wall_left");
    // Merlons along the front wall, and the sides (mirrored).
    let nf = ((w - 2.0 * tr) / (2.2 * ms)).floor().clamp(3.0, max_front) as usize;
    for (k, x) in spread(-w / 2.0 + tr, w / 2.0 - tr, nf)
        .into_iter()
        .enumerate()
    {
        b.cuboid(
            &format!("merlon_front_{k}"),
            stone,
            [x - ms / 2.0, wh, d / 2.0 - wt],
            [x + ms / 2.0, wh + ms, d / 2.0 - wt + 0.6 * wt],
        );
    }
    let ns = ((d - 2.0 * tr) / (2.6 * ms)).floor().clamp(2.0, max_side) as usize;
    if !coned || b.chance(0.6) {
        for (k, z) in spread(-d / 2.0 + tr, d / 2.0 - tr, ns)
            .into_iter()
            .enumerate()
        {
            let m = b.cuboid(
                &format!("merlon_right_{k}"),
                stone,
                [w / 2.0 - wt, wh, z - ms / 2.0],
                [w / 2.0 - 0.4 * wt, wh + ms, z + ms / 2.0],
            );
            b.mirror_x(m, &format!("merlon_left_{k}"));
        }
    }
    // The corner towers.
    let mut tower_tops = Vec::new();
    for (sx, sz, name) in [
        (-1.0, 1.0, "tower_fl"),
        (1.0, 1.0, "tower_fr"),
        (-1.0, -1.0, "tower_bl"),
        (1.0, -1.0, "tower_br"),
    ] {
        let (x, z) = (sx * (w / 2.0 - tr * 0.6), sz * (d / 2.0 - tr * 0.6));
        let t = if round {
            b.cylinder(name, stone, Axis::Y, [x, th / 2.0, z], tr, th)
        } else {
            b.cuboid(name, stone, [x - tr, 0.0, z - tr], [x + tr, th, z + tr])
        };
        tower_tops.push((t, x, z, sz > 0.0));
    }
    for &(t, x, z, is_front) in &tower_tops {
        let name = b.part(t).name.clone();
        if is_front {
            let sy = 0.6 * th;
            b.panel(
                &format!("{name}_slit"),
                Mat::Dark,
                t,
                Face::Front,
                [x - 0.6, sy - 2.5, x + 0.6, sy + 2.5],
                0.3,
                0.3,
            );
        }
        if coned {
            let rh = tr * b.r(1.4, 2.4);
            let rr = tr + 1.2;
            if round {
                b.cone(
                    &format!("{name}_roof"),
                    roof_mat,
                    Axis::Y,
                    [x, z],
                    rr,
                    0.05,
                    th,
                    th + rh,
                );
            } else {
                b.tapered(
                    &format!("{name}_roof"),
                    roof_mat,
                    Axis::Y,
                    [x - rr, z - rr, x + rr, z + rr],
                    th,
                    th + rh,
                    0.03,
                );
            }
            if is_front && b.chance(0.5) {
                let py = th + rh;
                b.cylinder(
                    &format!("{name}_pole"),
                    Mat::Dark,
                    Axis::Y,
                    [x, py + 2.5, z],
                    0.3,
                    6.0,
                );
                let fs = if x > 0.0 { 1.0 } else { -1.0 };
                b.prism(
                    &format!("{name}_flag"),
                    Mat::Accent,
                    Axis::Z,
                    vec![[x, py + 5.5], [x + fs * 4.5, py + 4.3], [x, py + 3.0]],
                    z - 0.2,
                    z + 0.2,
                );
            }
        } else {
            // A crown and merlons round the top.
            let cr = tr + 1.0;
            if round {
                b.cylinder(
                    &format!("{name}_crown"),
                    dark_stone,
                    Axis::Y,
                    [x, th + 1.0, z],
                    cr,
                    2.0,
                );
            } else {
                b.cuboid(
                    &format!("{name}_crown"),
                    dark_stone,
                    [x - cr, th, z - cr],
                    [x + cr, th + 2.0, z + cr],
                );
            }
            let m = tower_merlons;
            for k in 0..m {
                let a = std::f64::consts::TAU * (k as f64 + 0.5) / m as f64;
                let rr = cr - ms / 2.0;
                let (mx, mz) = if round {
                    (x + rr * a.sin(), z + rr * a.cos())
                } else {
                    let c = [
                        (-1.0, -1.0),
                        (1.0, -1.0),
                        (1.0, 1.0),
                        (-1.0, 1.0),
                        (0.0, 1.0),
                        (0.0, -1.0),
                    ];
                    (x + c[k % 6].0 * rr, z + c[k % 6].1 * rr)
                };
                b.cuboid(
                    &format!("{name}_merlon_{k}"),
                    stone,
                    [mx - ms / 2.0, th + 2.0, mz - ms / 2.0],
                    [mx + ms / 2.0, th + 2.0 + ms, mz + ms / 2.0],
                );
            }
        }
    }
    // The gate.
    let gw = b.r(0.16, 0.24) * w;
    let gh = (gw * b.r(1.1, 1.5)).min(wh - 3.0);
    let arch_frame = b.on_face(
        "gate_arch",
        dark_stone,
        front,
        Face::Front,
        Profile::Polygon(arch(-gw / 2.0 - 1.5, 0.0, gw / 2.0 + 1.5, gh + 1.5)),
        0.6,
    );
    let gate_mat = b.pick(&[Mat::Dark, Mat::WoodDark]);
    let gate = b.on_face(
        "gate",
        gate_mat,
        arch_frame,
        Face::Front,
        Profile::Polygon(arch(-gw / 2.0, 0.0, gw / 2.0, gh)),
        0.3,
    );
    if b.chance(0.6) {
        // A portcullis: bars over the opening.
        let n = b.int(3, 4);
        for (k, x) in spread(-gw / 2.0, gw / 2.0, n).into_iter().enumerate() {
            b.panel(
                &format!("portcullis_{k}"),
                Mat::Metal,
                gate,
                Face::Front,
                [x - 0.4, 0.0, x + 0.4, gh - 0.25 * gw],
                0.0,
                0.3,
            );
        }
        b.panel(
            "portcullis_bar",
            Mat::Metal,
            gate,
            Face::Front,
            [-gw / 2.0, 0.45 * gh, gw / 2.0, 0.45 * gh + 0.8],
            0.0,
            0.3,
        );
    }
    if b.chance(0.3) {
        b.cuboid(
            "drawbridge",
            Mat::Wood,
            [-gw / 2.0, 0.0, d / 2.0],
            [gw / 2.0, 0.8, d / 2.0 + gh * 0.8],
        );
    }
    // The keep.
    if has_keep {
        let kw = b.r(0.3, 0.45) * w;
        let kd = b.r(0.3, 0.45) * d;
        let kh = th + b.r(0.0, 14.0);
        let kz = b.r(-0.15, 0.0) * d;
        let keep = b.cuboid(
            "keep",
            stone,
            [-kw / 2.0, 0.0, kz - kd / 2.0],
            [kw / 2.0, kh, kz + kd / 2.0],
        );
        let n = b.int(1, 2);
        for (k, x) in spread(-kw / 2.0, kw / 2.0, n).into_iter().enumerate() {
            let ws = 2.0;
            b.on_face(
                &format!("keep_window_{k}"),
                Mat::Dark,
                keep,
                Face::Front,
                Profile::Polygon(arch(x - ws / 2.0, kh - 10.0, x + ws / 2.0, kh - 5.0)),
                0.3,
            );
        }
        if coned && b.chance(0.5) {
            b.tapered(
                "keep_roof",
                roof_mat,
                Axis::Y,
                [
                    -kw / 2.0 - 1.0,
                    kz - kd / 2.0 - 1.0,
                    kw / 2.0 + 1.0,
                    kz + kd / 2.0 + 1.0,
                ],
                kh,
                kh + 0.5 * kw,
                0.05,
            );
        } else {
            for (k, (sx, sz)) in [(-1.0, 1.0), (1.0, 1.0), (-1.0, -1.0), (1.0, -1.0)]
                .into_iter()
                .enumerate()
            {
                let (x, z) = (sx * (kw / 2.0 - ms / 2.0), kz + sz * (kd / 2.0 - ms / 2.0));
                b.cuboid(
                    &format!("keep_merlon_{k}"),
                    stone,
                    [x - ms / 2.0, kh, z - ms / 2.0],
                    [x + ms / 2.0, kh + ms, z + ms / 2.0],
                );
            }
            if b.len() < BUDGET {
                b.cylinder(
                    "keep_pole",
                    Mat::Dark,
                    Axis::Y,
                    [0.0, kh + 4.0, kz],
                    0.3,
                    8.0,
                );
                b.prism(
                    "keep_flag",
                    Mat::Accent,
                    Axis::Z,
                    vec![[0.0, kh + 8.0], [6.0, kh + 6.5], [0.0, kh + 5.0]],
                    kz - 0.2,
                    kz + 0.2,
                );
            }
        }
    }
}

/// A church: a nave under a gable roof whose front gable is in the wall colour, with a
/// bell tower in front (centred or at a corner, with a belfry, an optional clock and a
/// steeple, a pyramid roof or pinnacles) or a bellcote on the ridge; a cross on top; an
/// arched door with a frame and steps, a rose window, tall arched windows along both
/// sides and an optional apse.
fn church(b: &mut Builder) {
    let w = b.r(30.0, 45.0);
    let d = b.r(50.0, 80.0);
    let h = b.r(22.0, 34.0);
    let wall = b.pick(&[Mat::Main, Mat::White, Mat::Main]);
    let roof_mat = b.pick(&[
        Mat::Accent,
        Mat::Second,
        Mat::Dark,
        fixed(0xC1694F),
        fixed(0x3B88C3),
    ]);
    let rh = b.r(0.4, 0.7) * w;
    let tower_kind = b.pick(&[0, 0, 0, 1, 2]);
    let ts = b.r(0.35, 0.5) * w;
    // Keep the building centred in depth: the tower in front shifts the nave back.
    let oz = if tower_kind == 0 { -ts / 4.0 } else { 0.0 };
    let (z0, z1) = (oz - d / 2.0, oz + d / 2.0);
    let nave = b.cuboid("nave", wall, [-w / 2.0, 0.0, z0], [w / 2.0, h, z1]);
    let gable = b.prism(
        "gable",
        wall,
        Axis::Z,
        vec![[-w / 2.0, h], [w / 2.0, h], [0.0, h + rh]],
        z0,
        z1,
    );
    let over = b.r(1.0, 3.0);
    let rt = b.r(1.5, 2.5);
    let ext = over * (w / 2.0) / (w / 2.0).hypot(rh);
    b.prism(
        "roof",
        roof_mat,
        Axis::Z,
        roof_band(
            &[
                [-w / 2.0 - ext, h - ext * rh / (w / 2.0)],
                [0.0, h + rh],
                [w / 2.0 + ext, h - ext * rh / (w / 2.0)],
            ],
            rt,
        ),
        z0 - over,
        z1 + over,
    );
    let cross_mat = b.pick(&[GOLD, Mat::Dark, Mat::White, Mat::Metal]);
    let put_cross = |b: &mut Builder, x: f64, y: f64, z: f64, s: f64| {
        b.cuboid(
            "cross",
            cross_mat,
            [x - 0.1 * s, y, z - 0.1 * s],
            [x + 0.1 * s, y + s, z + 0.1 * s],
        );
        b.cuboid(
            "cross_bar",
            cross_mat,
            [x - 0.35 * s, y + 0.55 * s, z - 0.1 * s],
            [x + 0.35 * s, y + 0.75 * s, z + 0.1 * s],
        );
    };
    let cs = b.r(5.0, 9.0);
    // The tower.
    let (door_on, door_x, door_z) = match tower_kind {
        0 | 1 => {
            let tx = if tower_kind == 0 {
                0.0
            } else {
                b.pick(&[-1.0, 1.0]) * (w / 2.0 - ts / 2.0 + 1.0)
            };
            let tz1 = if tower_kind == 0 {
                z1 + ts / 2.0
            } else {
                z1 + 1.0
            };
            let tz0 = tz1 - ts;
            let tower_h = h + rh + b.r(6.0, 16.0);
            let t = b.cuboid(
                "tower",
                wall,
                [tx - ts / 2.0, 0.0, tz0],
                [tx + ts / 2.0, tower_h, tz1],
            );
            let tzc = 0.5 * (tz0 + tz1);
            let bh = b.r(0.5, 0.8) * ts;
            let ow = 0.4 * ts;
            let bell = b.chance(0.5);
            for (face, name, a) in [
                (Face::Front, "belfry_front", tx),
                (Face::Back, "belfry_back", tx),
                (Face::Right, "belfry_right", tzc),
                (Face::Left, "belfry_left", tzc),
            ] {
                let o = b.on_face(
                    name,
                    Mat::Dark,
                    t,
                    face,
                    Profile::Polygon(arch(
                        a - ow / 2.0,
                        tower_h - 2.0 - bh,
                        a + ow / 2.0,
                        tower_h - 2.0,
                    )),
                    0.3,
                );
                if bell && face == Face::Front {
                    let by = tower_h - 2.0 - 0.45 * bh;
                    let br = 0.3 * ow;
                    b.on_face(
                        "bell",
                        GOLD,
                        o,
                        face,
                        Profile::Polygon(vec![
                            [a - br, by - br],
                            [a + br, by - br],
                            [a + 0.6 * br, by + 0.3 * br],
                            [a + 0.3 * br, by + br],
                            [a - 0.3 * br, by + br],
                            [a - 0.6 * br, by + 0.3 * br],
                        ]),
                        0.2,
                    );
                }
            }
            if b.chance(0.35) {
                let cr = 0.3 * ts;
                let cy = tower_h - 2.0 - bh - cr - 2.5;
                if cy - cr > h * 0.6 {
                    let rim = b.knob(
                        "clock_rim",
                        Mat::Dark,
                        t,
                        Face::Front,
                        [tx, cy],
                        cr + 0.5,
                        0.3,
                    );
                    let dial = b.knob("clock", Mat::White, rim, Face::Front, [tx, cy], cr, 0.3);
                    b.panel(
                        "clock_hands",
                        Mat::Dark,
                        dial,
                        Face::Front,
                        [tx - 0.2, cy - 0.2, tx + 0.6 * cr, cy + 0.7 * cr],
                        0.0,
                        0.2,
                    );
                }
            }
            b.cuboid(
                "tower_cornice",
                roof_mat,
                [tx - ts / 2.0 - 0.8, tower_h, tz0 - 0.8],
                [tx + ts / 2.0 + 0.8, tower_h + 1.2, tz1 + 0.8],
            );
            let top = tower_h + 1.2;
            let rs = ts + 1.0;
            let tip = match b.pick(&[0, 0, 1, 2]) {
                0 => {
                    let sh = b.r(1.3, 2.5) * ts;
                    b.tapered(
                        "steeple",
                        roof_mat,
                        Axis::Y,
                        [tx - rs / 2.0, tzc - rs / 2.0, tx + rs / 2.0, tzc + rs / 2.0],
                        top,
                        top + sh,
                        0.03,
                    );
                    top + sh
                }
                1 => {
                    let sh = b.r(0.5, 0.8) * ts;
                    b.tapered(
                        "tower_roof",
                        roof_mat,
                        Axis::Y,
                        [tx - rs / 2.0, tzc - rs / 2.0, tx + rs / 2.0, tzc + rs / 2.0],
                        top,
                        top + sh,
                        0.05,
                    );
                    top + sh
                }
                _ => {
                    for (k, (sx, sz)) in [(-1.0, 1.0), (1.0, 1.0), (-1.0, -1.0), (1.0, -1.0)]
                        .into_iter()
                        .enumerate()
                    {
                        let (px, pz) = (tx + sx * (ts / 2.0 - 1.0), tzc + sz * (ts / 2.0 - 1.0));
                        b.cone(
                            &format!("pinnacle_{k}"),
                            roof_mat,
                            Axis::Y,
                            [px, pz],
                            1.3,
                            0.05,
                            top,
                            top + 0.5 * ts,
                        );
                    }
                    top
                }
            };
            put_cross(b, tx, tip - 0.5, tzc, cs);
            if tower_kind == 0 {
                (t, tx, tz1)
            } else {
                (nave, -tx * 0.3, z1)
            }
        }
        _ => {
            // A bellcote on the front of the ridge.
            let bw = b.r(0.18, 0.28) * w;
            let bh = bw * b.r(1.2, 1.8);
            let yb = h + rh - 1.0;
            let cote = b.cuboid(
                "bellcote",
                wall,
                [-bw / 2.0, yb - 3.0, z1 - 3.0],
                [bw / 2.0, yb + bh, z1],
            );
            b.on_face(
                "bellcote_opening",
                Mat::Dark,
                cote,
                Face::Front,
                Profile::Polygon(arch(-0.3 * bw, yb + 1.0, 0.3 * bw, yb + bh - 2.0)),
                0.3,
            );
            b.prism(
                "bellcote_roof",
                roof_mat,
                Axis::Z,
                vec![
                    [-bw / 2.0 - 1.0, yb + bh],
                    [bw / 2.0 + 1.0, yb + bh],
                    [0.0, yb + bh + 0.5 * bw],
                ],
                z1 - 3.5,
                z1 + 0.5,
            );
            put_cross(b, 0.0, yb + bh + 0.5 * bw - 0.5, z1 - 1.5, cs);
            (nave, 0.0, z1)
        }
    };
    let _ = door_z;
    // The door.
    let dw = b.r(0.22, 0.32) * if tower_kind == 0 { ts * 2.2 } else { w };
    let dw = dw.min(0.7 * if tower_kind == 0 { ts } else { w });
    let dh = (1.7 * dw).min(0.8 * h);
    door(
        b,
        "door",
        door_on,
        Face::Front,
        [door_x - dw / 2.0, 0.0, door_x + dw / 2.0, dh],
        true,
    );
    if b.chance(0.4) {
        let zf = b.bounds(door_on).1[2];
        b.cuboid(
            "step",
            Mat::Light,
            [door_x - dw / 2.0 - 2.0, 0.0, zf],
            [door_x + dw / 2.0 + 2.0, 1.5, zf + 3.0],
        );
    }
    // A rose window in the front gable, if the tower leaves it free.
    if tower_kind != 0 && b.chance(0.7) {
        let rr = (0.22 * rh).min(0.15 * w);
        let rx = if tower_kind == 1 {
            -door_x.signum() * 0.0
        } else {
            0.0
        };
        let frame = b.knob(
            "rose_frame",
            Mat::White,
            gable,
            Face::Front,
            [rx, h + 0.38 * rh],
            rr + 0.8,
            0.4,
        );
        let glass = b.pick(&[Mat::Glass, fixed(0x744EAA), fixed(0xDD2E44)]);
        b.knob(
            "rose_window",
            glass,
            frame,
            Face::Front,
            [rx, h + 0.38 * rh],
            rr,
            0.3,
        );
    }
    // Tall arched windows along both sides.
    let n = b.int(2, 5);
    let ww = b.r(3.5, 6.0);
    let wh = (ww * b.r(2.0, 3.0)).min(0.7 * h);
    let wy = b.r(0.45, 0.55) * h + 0.1 * wh;
    let glass = b.pick(&[
        Mat::Glass,
        Mat::Glass,
        fixed(0x55ACEE),
        fixed(0xFFCC4D),
        Mat::Dark,
    ]);
    let framed = b.chance(0.5);
    for (k, z) in spread(z0 + 4.0, z1 - 4.0, n).into_iter().enumerate() {
        if b.len() > BUDGET - 4 {
            break;
        }
        let shape = |m: f64| {
            Profile::Polygon(arch(
                z - ww / 2.0 - m,
                wy - wh / 2.0 - m,
                z + ww / 2.0 + m,
                wy + wh / 2.0 + m,
            ))
        };
        let on = if framed {
            b.on_face(
                &format!("window_r_{k}_frame"),
                Mat::White,
                nave,
                Face::Right,
                shape(1.0),
                0.5,
            )
        } else {
            nave
        };
        let g = b.on_face(
            &format!("window_r_{k}"),
            glass,
            on,
            Face::Right,
            shape(0.0),
            0.3,
        );
        if framed {
            b.mirror_x(on, &format!("window_l_{k}_frame"));
        }
        b.mirror_x(g, &format!("window_l_{k}"));
    }
    if b.len() < BUDGET - 2 && b.chance(0.4) {
        // An apse at the back.
        let ar = b.r(0.3, 0.42) * w;
        let ah = b.r(0.6, 0.85) * h;
        b.cylinder("apse", wall, Axis::Y, [0.0, ah / 2.0, z0], ar, ah);
        b.cone(
            "apse_roof",
            roof_mat,
            Axis::Y,
            [0.0, z0],
            ar + 1.0,
            0.3 * ar,
            ah,
            ah + 0.5 * ar,
        );
    } else if b.chance(0.5) {
        b.knob(
            "back_window",
            glass,
            gable,
            Face::Back,
            [0.0, h + 0.35 * rh],
            (0.15 * rh).max(1.5),
            0.3,
        );
    }
}

/// A factory: a long hall under a sawtooth roof (glazed on the steep faces), a row of gable
/// bays or a flat roof with a water tank; tall tapering chimneys with red and white bands
/// and optional smoke; rows of windows, a roll-up loading door, a stripe under the roof
/// line and an optional office annex.
fn factory(b: &mut Builder) {
    let w = b.r(65.0, 95.0);
    let d = b.r(35.0, 55.0);
    let h = b.r(18.0, 30.0);
    let annex = b.chance(0.35);
    let aw = if annex { b.r(0.2, 0.3) * w } else { 0.0 };
    let (x0, x1) = (-w / 2.0, w / 2.0 - aw);
    let walls = b.cuboid("walls", Mat::Main, [x0, 0.0, -d / 2.0], [x1, h, d / 2.0]);
    let roof_mat = b.pick(&[Mat::Dark, Mat::Second, Mat::Metal, fixed(0x66757F)]);
    let kind = b.pick(&[0, 0, 0, 1, 2]);
    let roof_top;
    match kind {
        0 => {
            // Sawtooth: right triangles along X, each glazed on its steep face.
            let n = b.int(3, 6);
            let tw = (x1 - x0) / n as f64;
            let th = b.r(0.35, 0.6) * tw.min(20.0);
            roof_top = h + th;
            for k in 0..n {
                let xa = x0 + k as f64 * tw;
                let xb = xa + tw;
                let tooth = b.prism(
                    &format!("roof_tooth_{k}"),
                    roof_mat,
                    Axis::Z,
                    vec![[xa, h], [xb, h], [xb, h + th]],
                    -d / 2.0 - 0.5,
                    d / 2.0 + 0.5,
                );
                b.panel(
                    &format!("roof_glazing_{k}"),
                    Mat::Glass,
                    tooth,
                    Face::Right,
                    [-d / 2.0 + 1.0, h + 0.8, d / 2.0 - 1.0, h + th - 0.8],
                    0.0,
                    0.3,
                );
            }
        }
        1 => {
            // A row of gable bays, their gables to the front.
            let n = b.int(2, 4);
            let tw = (x1 - x0) / n as f64;
            let th = b.r(0.25, 0.45) * tw;
            roof_top = h + th;
            for k in 0..n {
                let xa = x0 + k as f64 * tw;
                let bay = b.prism(
                    &format!("roof_bay_{k}"),
                    roof_mat,
                    Axis::Z,
                    vec![[xa, h], [xa + tw, h], [xa + tw / 2.0, h + th]],
                    -d / 2.0 - 0.5,
                    d / 2.0 + 0.5,
                );
                if b.chance(0.6) {
                    b.knob(
                        &format!("bay_vent_{k}"),
                        Mat::Glass,
                        bay,
                        Face::Front,
                        [xa + tw / 2.0, h + 0.35 * th],
                        (0.2 * th).max(1.0),
                        0.3,
                    );
                }
            }
        }
        _ => {
            let pt = b.r(1.5, 3.0);
            b.cuboid(
                "parapet",
                roof_mat,
                [x0 - 0.5, h, -d / 2.0 - 0.5],
                [x1 + 0.5, h + pt, d / 2.0 + 0.5],
            );
            roof_top = h + pt;
            if b.chance(0.6) {
                // A water tank on legs.
                let tr = b.r(4.0, 6.5);
                let tx = x0 + b.r(0.2, 0.4) * (x1 - x0);
                let lh = b.r(4.0, 8.0);
                for (k, (sx, sz)) in [(-1.0, -1.0), (1.0, -1.0), (-1.0, 1.0), (1.0, 1.0)]
                    .into_iter()
                    .enumerate()
                {
                    let (lx, lz) = (tx + sx * 0.6 * tr, sz * 0.6 * tr);
                    b.cuboid(
                        &format!("tank_leg_{k}"),
                        Mat::Dark,
                        [lx - 0.4, roof_top, lz - 0.4],
                        [lx + 0.4, roof_top + lh, lz + 0.4],
                    );
                }
                let th = 1.4 * tr;
                b.cylinder(
                    "water_tank",
                    Mat::WoodDark,
                    Axis::Y,
                    [tx, roof_top + lh + th / 2.0, 0.0],
                    tr,
                    th,
                );
                b.cone(
                    "tank_roof",
                    Mat::Dark,
                    Axis::Y,
                    [tx, 0.0],
                    tr + 0.5,
                    0.1,
                    roof_top + lh + th,
                    roof_top + lh + th + 0.5 * tr,
                );
            }
        }
    }
    // The chimneys.
    let n_ch = b.int(1, 3);
    let cr = b.r(2.5, 4.5);
    let chh = b.r(1.6, 2.6) * h;
    let cz = -d / 2.0 + b.r(0.2, 0.4) * d;
    let ch_mat = b.pick(&[Mat::Second, fixed(0xBE1931), Mat::Light, Mat::Main]);
    let band_a = b.pick(&[fixed(0xBE1931), Mat::Accent, Mat::Dark]);
    let band_b = Mat::White;
    let banded = b.chance(0.6);
    let n_bands = b.int(2, 4);
    let taper = b.r(0.65, 0.9);
    let smoke = b.chance(0.4);
    let xs = spread(x0, x1, n_ch);
    for (k, &cx) in xs.iter().enumerate() {
        let base = h - 1.0;
        let top = base + chh;
        // Red and white bands at the top, as segments of the chimney itself.
        let mut bands = Vec::new();
        if banded {
            for (j, m) in [band_a, band_b, band_a, band_b]
                .into_iter()
                .enumerate()
                .take(n_bands)
            {
                let ya = top - (j as f64 + 1.0) * 0.07 * chh;
                bands.push((ya, ya + 0.07 * chh, m));
            }
            bands.reverse();
        }
        super::lamps::frustum_stack(
            b,
            &format!("chimney_{k}"),
            ch_mat,
            [cx, cz],
            cr,
            cr * taper,
            base,
            top,
            &bands,
        );
        b.cylinder(
            &format!("chimney_{k}_cap"),
            Mat::Dark,
            Axis::Y,
            [cx, top + 0.5, cz],
            cr * taper + 0.5,
            1.0,
        );
        if smoke && b.len() < BUDGET - 3 {
            let sm = b.pick(&[Mat::Light, Mat::White, Mat::Metal]);
            let mut y = top + 2.0;
            let mut r = cr * taper;
            let mut x = cx;
            for j in 0..2 {
                r *= 1.35;
                b.ellipsoid(
                    &format!("smoke_{k}_{j}"),
                    sm,
                    [x, y + 0.6 * r, cz],
                    [r, 0.8 * r, r],
                );
                y += 1.2 * r;
                x += 0.6 * r;
            }
        }
    }
    let _ = roof_top;
    // Windows along the front in one or two rows.
    let rows = if h > 24.0 { b.int(1, 2) } else { 1 };
    let door_w = b.r(0.2, 0.3) * (x1 - x0);
    let door_h = b.r(0.55, 0.75) * h;
    let door_left = b.chance(0.5);
    let (da, db) = if door_left {
        (x0 + 3.0, x0 + 3.0 + door_w)
    } else {
        (x1 - 3.0 - door_w, x1 - 3.0)
    };
    let win_mat = b.pick(&[Mat::Glass, Mat::Light, Mat::Metal, Mat::Dark]);
    let ww = b.r(5.0, 8.0);
    let wh = ww * b.r(0.8, 1.3);
    let muntins = b.chance(0.35);
    let free = if door_left {
        (db + 2.0, x1)
    } else {
        (x0, da - 2.0)
    };
    let n_win = (((free.1 - free.0) / (ww * 1.9)).floor() as usize).clamp(1, 7);
    for r in 0..rows {
        let wy = if rows == 1 {
            0.55 * h
        } else {
            h * (0.32 + 0.38 * r as f64)
        };
        for (k, x) in spread(free.0, free.1, n_win).into_iter().enumerate() {
            if b.len() > BUDGET - 2 {
                break;
            }
            let g = b.panel(
                &format!("window_{r}_{k}"),
                win_mat,
                walls,
                Face::Front,
                [x - ww / 2.0, wy - wh / 2.0, x + ww / 2.0, wy + wh / 2.0],
                0.0,
                0.5,
            );
            if muntins {
                b.on_face(
                    &format!("window_{r}_{k}_muntins"),
                    Mat::Dark,
                    g,
                    Face::Front,
                    Profile::Polygon(cross(
                        [x - ww / 2.0, wy - wh / 2.0, x + ww / 2.0, wy + wh / 2.0],
                        0.6,
                    )),
                    0.2,
                );
            }
        }
    }
    // The loading door.
    let dm = b.pick(&[Mat::Metal, Mat::Light, Mat::Dark, Mat::Accent]);
    let ld = b.panel(
        "loading_door",
        dm,
        walls,
        Face::Front,
        [da, 0.0, db, door_h],
        0.0,
        0.6,
    );
    let stripes = b.int(2, 4);
    for k in 0..stripes {
        let y = door_h * (k as f64 + 1.0) / (stripes as f64 + 1.0);
        b.panel(
            &format!("loading_door_line_{k}"),
            Mat::Dark,
            ld,
            Face::Front,
            [da + 0.8, y - 0.3, db - 0.8, y + 0.3],
            0.0,
            0.1,
        );
    }
    if b.chance(0.5) {
        let sm = b.pick(&[Mat::Second, Mat::Accent, Mat::White]);
        b.panel(
            "stripe",
            sm,
            walls,
            Face::Front,
            [x0, h - 3.0, x1, h - 1.0],
            0.0,
            0.4,
        );
    }
    if b.chance(0.5) {
        let n = b.int(2, 4);
        for (k, z) in spread(-d / 2.0, d / 2.0, n).into_iter().enumerate() {
            if b.len() > BUDGET {
                break;
            }
            let face = if annex { Face::Left } else { Face::Right };
            let g = b.panel(
                &format!("side_window_{k}"),
                win_mat,
                walls,
                face,
                [
                    z - ww / 2.0,
                    0.55 * h - wh / 2.0,
                    z + ww / 2.0,
                    0.55 * h + wh / 2.0,
                ],
                0.0,
                0.5,
            );
            if !annex {
                b.mirror_x(g, &format!("side_window_l_{k}"));
            }
        }
    }
    if annex {
        let ah = b.r(0.45, 0.65) * h;
        let ad = b.r(0.5, 0.8) * d;
        let az1 = d / 2.0;
        let a = b.cuboid(
            "office",
            Mat::Second,
            [x1, 0.0, az1 - ad],
            [w / 2.0, ah, az1],
        );
        b.cuboid(
            "office_roof",
            roof_mat,
            [x1, ah, az1 - ad - 0.5],
            [w / 2.0 + 0.5, ah + 1.2, az1 + 0.5],
        );
        let cx = 0.5 * (x1 + w / 2.0);
        b.panel(
            "office_door",
            Mat::WoodDark,
            a,
            Face::Front,
            [cx - 3.0, 0.0, cx + 3.0, 0.75 * ah],
            0.0,
            0.5,
        );
        b.panel(
            "office_window",
            win_mat,
            a,
            Face::Right,
            [az1 - 0.7 * ad, 0.4 * ah, az1 - 0.3 * ad, 0.75 * ah],
            0.0,
            0.5,
        );
    }
}

/// A tent: an A-frame (a triangular prism), a ridge tent with low walls (a pentagonal
/// prism) or a tepee (a cone with poles through its top); an open entrance (a dark
/// opening with its flaps tied back), pole tips, guy ropes to stakes, a stripe along the
/// foot and an optional ground sheet.
fn tent(b: &mut Builder) {
    let kind = b.pick(&[0, 0, 1, 2]);
    let fabric = b.pick(&[Mat::Main, Mat::Main, Mat::Accent]);
    let inner = b.pick(&[Mat::Second, Mat::Light, fixed(0xFFE8B6)]);
    let sheet = b.chance(0.3);
    let y0 = if sheet { 0.5 } else { 0.0 };
    if kind == 2 {
        let r = b.r(25.0, 40.0);
        let h = b.r(1.5, 2.2) * r;
        if sheet {
            b.cylinder(
                "ground_sheet",
                Mat::Second,
                Axis::Y,
                [0.0, y0 / 2.0, 0.0],
                r + 3.0,
                y0,
            );
        }
        let top = 0.88 * h;
        let taper = 1.0 - top / h;
        // Bands round the cover, as segments of the cover itself.
        let mut bands = Vec::new();
        if b.chance(0.6) {
            let n = b.int(1, 2);
            let band = b.pick(&[Mat::Accent, Mat::Second, Mat::White]);
            for j in 0..n {
                let ya = top * (0.55 + 0.15 * j as f64);
                bands.push((y0 + ya, y0 + ya + 0.05 * h, band));
            }
        }
        super::lamps::frustum_stack(
            b,
            "cover",
            fabric,
            [0.0, 0.0],
            r,
            r * taper,
            y0,
            y0 + top,
            &bands,
        );
        // The door: a dark slab lying on the cover's front slope (a prism along X), its
        // nearest point in front of the cover's foot.
        let oh = b.r(0.35, 0.5) * h;
        let ow = b.r(0.22, 0.32) * r;
        let r_oh = r * (1.0 - oh / h);
        b.prism(
            "entrance",
            Mat::Dark,
            Axis::X,
            vec![
                [r + 0.3, y0],
                [0.85 * r, y0],
                [0.85 * r_oh, y0 + oh],
                [r_oh + 0.3, y0 + oh],
            ],
            -ow,
            ow,
        );
        // Poles crossing through the top.
        let pole = b.pick(&[Mat::Wood, Mat::WoodDark]);
        let ext = b.r(0.12, 0.25) * h;
        let pt = b.r(0.8, 1.4);
        let p = [r * taper * 0.5, y0 + top - 2.0];
        let q = [r * taper * 0.5 + ext * 0.5, y0 + top + ext];
        let pr = b.prism("pole_r", pole, Axis::Z, bar(p, q, pt), -pt / 2.0, pt / 2.0);
        b.mirror_x(pr, "pole_l");
        let pf = b.prism(
            "pole_f",
            pole,
            Axis::X,
            bar([p[0], p[1]], [q[0], q[1]], pt),
            -pt / 2.0,
            pt / 2.0,
        );
        b.mirror(pf, "pole_b", Axis::Z, 0.0);
        return;
    }
    let w = b.r(50.0, 80.0);
    let d = b.r(60.0, 100.0);
    let h = b.r(0.55, 0.85) * w;
    let wall_h = if kind == 1 { b.r(0.15, 0.3) * h } else { 0.0 };
    let profile = if kind == 1 {
        vec![
            [-w / 2.0, y0],
            [w / 2.0, y0],
            [w / 2.0, y0 + wall_h],
            [0.0, y0 + h],
            [-w / 2.0, y0 + wall_h],
        ]
    } else {
        vec![[-w / 2.0, y0], [w / 2.0, y0], [0.0, y0 + h]]
    };
    if sheet {
        b.cuboid(
            "ground_sheet",
            Mat::Second,
            [-w / 2.0 - 3.0, 0.0, -d / 2.0 - 3.0],
            [w / 2.0 + 3.0, y0, d / 2.0 + 3.0],
        );
    }
    let body = b.prism("body", fabric, Axis::Z, profile, -d / 2.0, d / 2.0);
    // The entrance: a dark opening, its flaps tied back on both sides.
    let ow = b.r(0.22, 0.32) * w;
    let oh = b.r(0.6, 0.82) * h;
    let opening = if kind == 1 {
        let sy = (0.9 * wall_h).min(0.5 * oh);
        vec![
            [-ow, y0],
            [ow, y0],
            [ow, y0 + sy],
            [0.0, y0 + oh],
            [-ow, y0 + sy],
        ]
    } else {
        vec![[-ow, y0], [ow, y0], [0.0, y0 + oh]]
    };
    b.on_face(
        "entrance",
        Mat::Dark,
        body,
        Face::Front,
        Profile::Polygon(opening),
        0.2,
    );
    let fw = b.r(0.3, 0.6) * ow;
    let flap = b.on_face(
        "flap_r",
        inner,
        body,
        Face::Front,
        Profile::Polygon(vec![[ow, y0], [ow + fw, y0], [0.15 * ow, y0 + 0.95 * oh]]),
        0.35,
    );
    b.mirror_x(flap, "flap_l");
    if b.chance(0.5) {
        // Ties holding the flaps.
        let tie = b.panel(
            "tie_r",
            Mat::Dark,
            flap,
            Face::Front,
            [
                ow + 0.2 * fw,
                y0 + 0.3 * oh,
                ow + 0.9 * fw,
                y0 + 0.3 * oh + 1.0,
            ],
            0.0,
            0.2,
        );
        b.mirror_x(tie, "tie_l");
    }
    // A stripe along the foot of both sides, following the slope.
    if b.chance(0.5) {
        let sm = b.pick(&[Mat::Accent, Mat::Second, Mat::White]);
        let sh = b.r(0.08, 0.14) * h;
        let (p, q) = if kind == 1 {
            (
                [w / 2.0 + 0.3, y0 + 0.3],
                [w / 2.0 + 0.3, y0 + sh.min(wall_h)],
            )
        } else {
            let t = sh / h;
            ([w / 2.0 - 0.3, y0 + 0.3], [w / 2.0 * (1.0 - t), y0 + sh])
        };
        let s = b.prism(
            "stripe_r",
            sm,
            Axis::Z,
            bar(p, q, 0.6),
            -d / 2.0 + 0.2,
            d / 2.0 - 0.2,
        );
        b.mirror_x(s, "stripe_l");
    }
    // Pole tips above the ridge at both ends, guy ropes to stakes.
    let pole = b.pick(&[Mat::Metal, Mat::WoodDark, Mat::Dark]);
    if b.chance(0.7) {
        let pt = b.r(0.8, 1.3);
        let ext = b.r(2.0, 5.0);
        let p = b.cylinder(
            "pole_front",
            pole,
            Axis::Y,
            [0.0, y0 + h + ext / 2.0 - 1.0, d / 2.0 - pt],
            pt / 2.0,
            ext + 2.0,
        );
        b.mirror(p, "pole_back", Axis::Z, 0.0);
        if b.chance(0.7) {
            let gl = b.r(0.3, 0.6) * h;
            let rope = b.prism(
                "rope_front",
                Mat::Light,
                Axis::X,
                bar([d / 2.0 - pt, y0 + h + ext - 1.5], [d / 2.0 + gl, 0.8], 0.4),
                -0.2,
                0.2,
            );
            b.mirror(rope, "rope_back", Axis::Z, 0.0);
            let st = b.cuboid(
                "stake_front",
                pole,
                [-0.5, 0.0, d / 2.0 + gl - 0.5],
                [0.5, 2.0, d / 2.0 + gl + 0.5],
            );
            b.mirror(st, "stake_back", Axis::Z, 0.0);
        }
    }
    if b.chance(0.5) {
        // Stakes at the four corners.
        for (sx, sz, name) in [
            (1.0, 1.0, "corner_stake_fr"),
            (-1.0, 1.0, "corner_stake_fl"),
            (1.0, -1.0, "corner_stake_br"),
            (-1.0, -1.0, "corner_stake_bl"),
        ] {
            let (x, z) = (sx * (w / 2.0 + 2.0), sz * (d / 2.0 - 2.0));
            b.cuboid(name, pole, [x - 0.5, 0.0, z - 0.5], [x + 0.5, 2.0, z + 0.5]);
        }
    }
}
