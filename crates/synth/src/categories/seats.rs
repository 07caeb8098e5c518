//! Seats: chairs, stools, benches, sofas, armchairs and transport or cinema seats.

use clipflip_geom::Rgba;

use crate::object::{Builder, Face};
use crate::palette::{mix, Mat, Theme};
use crate::solid::{Axis, Profile};

use super::Category;

pub(super) const CATEGORIES: &[Category] = &[
    Category::new("chair", "seats", Theme::Wood, chair),
    Category::new("stool", "seats", Theme::Wood, stool),
    Category::new("bench", "seats", Theme::Wood, bench),
    Category::new("sofa", "seats", Theme::Fabric, sofa),
    Category::new("armchair", "seats", Theme::Fabric, armchair),
    Category::new("seat", "seats", Theme::Fabric, seat),
];

// ---------------------------------------------------------------------------------------
// Helpers shared by the furniture grammars.

/// The outline of the rectangle `[a0, a1] × [b0, b1]` rounded by `r`, turned by `deg`
/// degrees counter-clockwise about `pivot` (profile coordinates). For an X prism
/// (profile `(Z, Y)`) a positive angle leans the top back, towards −Z.
pub(super) fn turned_rect(
    a0: f64,
    b0: f64,
    a1: f64,
    b1: f64,
    r: f64,
    pivot: [f64; 2],
    deg: f64,
) -> Vec<[f64; 2]> {
    let (s, c) = deg.to_radians().sin_cos();
    Profile::round_rect(a0, b0, a1, b1, r)
        .outline()
        .into_iter()
        .map(|p| {
            let (da, db) = (p[0] - pivot[0], p[1] - pivot[1]);
            [pivot[0] + c * da - s * db, pivot[1] + s * da + c * db]
        })
        .collect()
}

/// A block spanning `x = x[0]..x[1]` whose side profile is the rectangle from `lo = [z, y]`
/// to `hi = [z, y]` rounded by `r`, leaned back by `deg` degrees about `pivot = [z, y]`:
/// a reclined backrest, a cushion, a rear post.
#[allow(clippy::too_many_arguments)]
pub(super) fn side_block(
    b: &mut Builder,
    name: &str,
    mat: Mat,
    x: [f64; 2],
    lo: [f64; 2],
    hi: [f64; 2],
    r: f64,
    pivot: [f64; 2],
    deg: f64,
) -> usize {
    if deg.abs() < 1e-9 {
        b.rounded(
            name,
            mat,
            Axis::X,
            [x[0], lo[1], lo[0]],
            [x[1], hi[1], hi[0]],
            r,
        )
    } else {
        let p = turned_rect(lo[0], lo[1], hi[0], hi[1], r, pivot, deg);
        b.prism(name, mat, Axis::X, p, x[0], x[1])
    }
}

/// The section of a leg.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Leg {
    Square,
    Round,
    /// Square, thinner at the floor.
    Tapered,
    /// Round, thinner at the floor.
    Cone,
}

/// A vertical leg of size `s` centred at `(x, z)` from `y0` to `y1`.
#[allow(clippy::too_many_arguments)]
pub(super) fn leg(
    b: &mut Builder,
    name: &str,
    mat: Mat,
    kind: Leg,
    x: f64,
    z: f64,
    s: f64,
    y0: f64,
    y1: f64,
) -> usize {
    match kind {
        Leg::Square => b.cuboid(
            name,
            mat,
            [x - s / 2.0, y0, z - s / 2.0],
            [x + s / 2.0, y1, z + s / 2.0],
        ),
        Leg::Round => b.cylinder(
            name,
            mat,
            Axis::Y,
            [x, 0.5 * (y0 + y1), z],
            s / 2.0,
            y1 - y0,
        ),
        Leg::Tapered => b.tapered(
            name,
            mat,
            Axis::Y,
            [x - 0.32 * s, z - 0.32 * s, x + 0.32 * s, z + 0.32 * s],
            y0,
            y1,
            1.0 / 0.64,
        ),
        Leg::Cone => b.cone(name, mat, Axis::Y, [x, z], 0.3 * s, 0.5 * s, y0, y1),
    }
}

/// Four legs at `x = ±xl`, `z = ±zl`, front pair first.
#[allow(clippy::too_many_arguments)]
pub(super) fn legs4(
    b: &mut Builder,
    mat: Mat,
    kind: Leg,
    xl: f64,
    zl: f64,
    s: f64,
    y0: f64,
    y1: f64,
) {
    for (sz, side) in [(1.0, "f"), (-1.0, "b")] {
        let i = leg(
            b,
            &format!("leg_{side}r"),
            mat,
            kind,
            xl,
            sz * zl,
            s,
            y0,
            y1,
        );
        b.mirror_x(i, &format!("leg_{side}l"));
    }
}

/// A leg splayed sideways: from `x_top` at `y1` out to `x_bot` at the floor, `s` square.
#[allow(clippy::too_many_arguments)]
pub(super) fn splayed_leg(
    b: &mut Builder,
    name: &str,
    mat: Mat,
    x_top: f64,
    x_bot: f64,
    z: f64,
    s: f64,
    y1: f64,
) -> usize {
    let h = s / 2.0;
    b.prism(
        name,
        mat,
        Axis::Z,
        vec![
            [x_bot - h, 0.0],
            [x_bot + h, 0.0],
            [x_top + h, y1],
            [x_top - h, y1],
        ],
        z - h,
        z + h,
    )
}

/// A curved band seen from above: the ring sector between radii `r_in` and `r_out`
/// from angle `a0` to `a1` (degrees in the `(X, Z)` plane, 270 is straight back), from
/// `y0` to `y1`: the curved back of a stool, a tub's rim.
#[allow(clippy::too_many_arguments)]
pub(super) fn arc_band(
    b: &mut Builder,
    name: &str,
    mat: Mat,
    c: [f64; 2],
    r_out: f64,
    r_in: f64,
    a: [f64; 2],
    y: [f64; 2],
) -> usize {
    let n = 12;
    let mut p = Vec::with_capacity(2 * n + 2);
    for k in 0..=n {
        let t = (a[0] + (a[1] - a[0]) * k as f64 / n as f64).to_radians();
        p.push([c[0] + r_out * t.cos(), c[1] + r_out * t.sin()]);
    }
    for k in (0..=n).rev() {
        let t = (a[0] + (a[1] - a[0]) * k as f64 / n as f64).to_radians();
        p.push([c[0] + r_in * t.cos(), c[1] + r_in * t.sin()]);
    }
    b.prism(name, mat, Axis::Y, p, y[0], y[1])
}

/// A colour of fabric or paint for small things (books, pillows) beside the palette.
pub(super) fn bright(b: &mut Builder) -> Mat {
    const C: [u32; 14] = [
        0xDD2E44, 0x3B88C3, 0x77B255, 0xFFCC4D, 0xF4900C, 0x744EAA, 0x55ACEE, 0xEA5A47, 0x5C9E31,
        0xC1694F, 0x292F33, 0xE1E8ED, 0xA0041E, 0x8967AA,
    ];
    let c = b.pick(&C);
    Mat::Fixed(Rgba::rgb((c >> 16) as u8, (c >> 8) as u8, c as u8))
}

// ---------------------------------------------------------------------------------------
// Chairs.

/// A chair: a wooden chair (panel, slat or spindle back), an upholstered dining chair or
/// an office swivel chair.
fn chair(b: &mut Builder) {
    match b.int(0, 9) {
        0..=4 => wooden_chair(b),
        5..=7 => padded_chair(b),
        _ => office_chair(b),
    }
}

/// A wooden chair: a seat on four legs, a backrest (a panel, horizontal slats or
/// spindles under a top rail) on posts that continue the back legs, upright or leaned,
/// optional rails between the legs and an optional cushion.
fn wooden_chair(b: &mut Builder) {
    let w = b.r(36.0, 50.0);
    let depth = b.r(34.0, 46.0);
    let seat_h = b.r(40.0, 48.0);
    let seat_t = b.r(2.5, 6.0);
    let s = b.r(2.5, 5.0);
    let kind = b.pick(&[
        Leg::Square,
        Leg::Square,
        Leg::Round,
        Leg::Tapered,
        Leg::Cone,
    ]);
    let inset = b.r(0.0, 3.5);
    let seat_mat = b.pick(&[Mat::Main, Mat::Wood, Mat::Main]);
    let frame = b.pick(&[Mat::WoodDark, Mat::Second, Mat::Main, Mat::Dark, Mat::Metal]);
    let corner = if b.chance(0.5) { b.r(0.5, 5.0) } else { 0.0 };
    let seat = b.rounded(
        "seat",
        seat_mat,
        Axis::Y,
        [-w / 2.0, seat_h - seat_t, -depth / 2.0],
        [w / 2.0, seat_h, depth / 2.0],
        corner,
    );
    let xl = w / 2.0 - inset - s / 2.0;
    let zl = depth / 2.0 - inset - s / 2.0;
    let top = seat_h - seat_t;
    legs4(b, frame, kind, xl, zl, s, 0.0, top);
    // Rails between the legs.
    if b.chance(0.45) {
        let rh = b.r(8.0, 18.0);
        let rt = b.r(1.5, 3.0);
        b.cuboid(
            "rail_front",
            frame,
            [-xl, rh, zl - rt / 2.0],
            [xl, rh + rt, zl + rt / 2.0],
        );
        if b.chance(0.6) {
            let i = b.cuboid(
                "rail_r",
                frame,
                [xl - rt / 2.0, rh + 2.0, -zl],
                [xl + rt / 2.0, rh + 2.0 + rt, zl],
            );
            b.mirror_x(i, "rail_l");
        }
        if b.chance(0.5) {
            b.cuboid(
                "rail_back",
                frame,
                [-xl, rh, -zl - rt / 2.0],
                [xl, rh + rt, -zl + rt / 2.0],
            );
        }
    }
    // The backrest, upright or leaned back about the seat's back edge.
    let back_h = b.r(30.0, 48.0);
    let back_t = b.r(1.8, 4.0);
    let deg = if b.chance(0.5) { b.r(3.0, 12.0) } else { 0.0 };
    let zb = -zl - s / 2.0;
    let pivot = [zb, seat_h];
    let y1 = seat_h + back_h;
    let style = b.int(0, 2);
    let posts = style != 0 || b.chance(0.6);
    if posts {
        let i = side_block(
            b,
            "post_r",
            frame,
            [xl - s / 2.0, xl + s / 2.0],
            [zb, seat_h - seat_t],
            [zb + s, y1],
            0.0,
            pivot,
            deg,
        );
        b.mirror_x(i, "post_l");
    }
    let zf = zb + 0.5 * (s - back_t).max(0.0);
    let inner = if posts { xl - s / 2.0 } else { w / 2.0 };
    match style {
        0 => {
            // A solid panel (a splat), from the seat or raised on the posts.
            let y0 = seat_h + if posts { b.r(4.0, 0.5 * back_h) } else { 0.0 };
            let r = b.r(0.0, 5.0);
            let bt = if posts { back_t } else { back_t + 1.0 };
            let pw = if posts { inner } else { w / 2.0 };
            if deg == 0.0 {
                b.rounded(
                    "backrest",
                    seat_mat,
                    Axis::Z,
                    [-pw, y0, zf],
                    [pw, y1 - if posts { 1.0 } else { 0.0 }, zf + bt],
                    r,
                );
            } else {
                side_block(
                    b,
                    "backrest",
                    seat_mat,
                    [-pw, pw],
                    [zf, y0],
                    [zf + bt, y1 - 1.0],
                    0.0,
                    pivot,
                    deg,
                );
            }
        }
        1 => {
            // Horizontal slats.
            let n = b.int(2, 4);
            let sh = b.r(3.0, 8.0);
            let span = b.r(0.45, 0.9) * back_h;
            for k in 0..n {
                let y = y1 - sh - 1.0 - k as f64 * (span - sh) / (n as f64 - 1.0).max(1.0);
                side_block(
                    b,
                    "slat",
                    seat_mat,
                    [-inner, inner],
                    [zf, y],
                    [zf + back_t, y + sh],
                    0.0,
                    pivot,
                    deg,
                );
            }
        }
        _ => {
            // Spindles under a top rail.
            let n = b.int(2, 5);
            let sw = b.r(1.5, 4.0);
            let rail = b.r(4.0, 9.0);
            let rail_mat = b.pick(&[seat_mat, frame]);
            side_block(
                b,
                "top_rail",
                rail_mat,
                [-inner - 0.01, inner + 0.01],
                [zb, y1 - rail - 1.0],
                [zb + s, y1 - 1.0],
                0.0,
                pivot,
                deg,
            );
            let bottom = b.chance(0.5);
            let yb = if bottom {
                let by = seat_h + b.r(3.0, 8.0);
                side_block(
                    b,
                    "bottom_rail",
                    rail_mat,
                    [-inner, inner],
                    [zb, by],
                    [zb + s, by + 2.5],
                    0.0,
                    pivot,
                    deg,
                );
                by + 2.5
            } else {
                seat_h
            };
            for k in 0..n {
                let x = -inner + (k as f64 + 1.0) * 2.0 * inner / (n as f64 + 1.0);
                side_block(
                    b,
                    "spindle",
                    seat_mat,
                    [x - sw / 2.0, x + sw / 2.0],
                    [zf, yb],
                    [zf + back_t, y1 - rail - 1.0],
                    0.0,
                    pivot,
                    deg,
                );
            }
        }
    }
    // A cushion on the seat.
    if b.chance(0.3) {
        let ct = b.r(2.0, 5.0);
        b.rounded(
            "cushion",
            Mat::Accent,
            Axis::X,
            [-w / 2.0 + 1.5, seat_h, zb + s + 0.5],
            [w / 2.0 - 1.5, seat_h + ct, depth / 2.0 - 1.0],
            ct / 2.0,
        );
    }
    // A decorative strip on the seat's front edge.
    if b.chance(0.2) {
        let ah = b.r(1.0, 0.7 * seat_t);
        b.panel(
            "seat_edge",
            Mat::Second,
            seat,
            Face::Front,
            [
                -w / 2.0 + 1.0,
                top + 0.5 * (seat_t - ah),
                w / 2.0 - 1.0,
                top + 0.5 * (seat_t + ah),
            ],
            0.0,
            0.4,
        );
    }
}

/// An upholstered dining chair: a padded seat on a wooden apron, tapered or straight
/// legs (the back ones maybe kicked back), a padded backrest leaned back, optionally
/// framed in wood or held between the back posts, and optional wooden arms.
fn padded_chair(b: &mut Builder) {
    let w = b.r(40.0, 50.0);
    let depth = b.r(40.0, 48.0);
    let seat_h = b.r(42.0, 50.0);
    let ct = b.r(4.0, 8.0);
    let apron = b.r(2.0, 5.0);
    let s = b.r(3.0, 5.0);
    let kind = b.pick(&[Leg::Tapered, Leg::Cone, Leg::Square, Leg::Round]);
    let wood = b.pick(&[Mat::WoodDark, Mat::Wood, Mat::Main, Mat::Dark, Mat::Metal]);
    let fabric = b.pick(&[Mat::Accent, Mat::Accent, Mat::Main, Mat::Second, Mat::Dark]);
    let rail_top = seat_h - ct;
    b.cuboid(
        "seat_frame",
        wood,
        [-w / 2.0, rail_top - apron, -depth / 2.0],
        [w / 2.0, rail_top, depth / 2.0],
    );
    b.rounded(
        "seat_cushion",
        fabric,
        Axis::X,
        [-w / 2.0, rail_top - 0.5, -depth / 2.0],
        [w / 2.0, seat_h, depth / 2.0 + 0.8],
        0.45 * ct,
    );
    let xl = w / 2.0 - s / 2.0 - 0.5;
    let zl = depth / 2.0 - s / 2.0 - 0.5;
    let leg_top = rail_top - apron;
    let i = leg(b, "leg_fr", wood, kind, xl, zl, s, 0.0, leg_top);
    b.mirror_x(i, "leg_fl");
    let kick = if kind == Leg::Square && b.chance(0.5) {
        b.r(2.0, 6.0)
    } else {
        0.0
    };
    let i = if kick > 0.0 {
        let z = -zl;
        b.prism(
            "leg_br",
            wood,
            Axis::X,
            vec![
                [z - s / 2.0 - kick, 0.0],
                [z + s / 2.0 - kick, 0.0],
                [z + s / 2.0, leg_top],
                [z - s / 2.0, leg_top],
            ],
            xl - s / 2.0,
            xl + s / 2.0,
        )
    } else {
        leg(b, "leg_br", wood, kind, xl, -zl, s, 0.0, leg_top)
    };
    b.mirror_x(i, "leg_bl");
    if b.chance(0.3) {
        let rh = b.r(10.0, 18.0);
        let i = b.cuboid(
            "stretcher_r",
            wood,
            [xl - 0.8, rh, -zl],
            [xl + 0.8, rh + 1.6, zl],
        );
        b.mirror_x(i, "stretcher_l");
    }
    // The backrest.
    let deg = b.r(3.0, 14.0);
    let bh = b.r(32.0, 48.0);
    let bt = b.r(3.5, 6.5);
    let zb = -depth / 2.0;
    let pivot = [zb, rail_top];
    let posts = b.chance(0.4);
    let half = if posts {
        xl - s / 2.0
    } else {
        w / 2.0 - b.r(0.0, 3.0)
    };
    let y0 = if posts {
        seat_h + b.r(2.0, 10.0)
    } else {
        rail_top
    };
    if posts {
        let i = side_block(
            b,
            "post_r",
            wood,
            [xl - s / 2.0, xl + s / 2.0],
            [zb, rail_top - apron],
            [zb + s, seat_h + bh],
            0.0,
            pivot,
            deg,
        );
        b.mirror_x(i, "post_l");
    } else if b.chance(0.35) {
        // A wooden shell behind the padded back.
        side_block(
            b,
            "back_frame",
            wood,
            [-half - 1.2, half + 1.2],
            [zb, rail_top],
            [zb + 2.0, seat_h + bh + 1.2],
            2.0,
            pivot,
            deg,
        );
    }
    let zf = if posts { zb + 0.5 } else { zb + 1.5 };
    let rr = b.r(0.3, 0.5) * bt;
    side_block(
        b,
        "backrest",
        fabric,
        [-half, half],
        [zf, y0],
        [zf + bt, seat_h + bh],
        rr,
        pivot,
        deg,
    );
    // Wooden arms on posts.
    if b.chance(0.3) {
        let ah = seat_h + b.r(17.0, 23.0);
        let aw = b.r(2.5, 4.5);
        let x = w / 2.0 + aw / 2.0 - 1.0;
        let i = b.rounded(
            "arm_r",
            wood,
            Axis::X,
            [x - aw / 2.0, ah - 2.5, zb + 3.0],
            [x + aw / 2.0, ah, depth / 2.0 - 1.0],
            1.0,
        );
        b.mirror_x(i, "arm_l");
        let i = b.cuboid(
            "arm_post_r",
            wood,
            [x - 1.2, rail_top - apron, depth / 2.0 - 5.0],
            [x + 1.2, ah - 2.5, depth / 2.0 - 2.6],
        );
        b.mirror_x(i, "arm_post_l");
    }
}

/// An office swivel chair: five arms with casters, a gas lift, a padded seat, a
/// backrest on a support bar, optional headrest and armrests.
fn office_chair(b: &mut Builder) {
    let w = b.r(44.0, 52.0);
    let depth = b.r(42.0, 50.0);
    let seat_h = b.r(44.0, 52.0);
    let ct = b.r(5.0, 9.0);
    let fabric = b.pick(&[Mat::Dark, Mat::Dark, Mat::Accent, Mat::Main, Mat::Second]);
    let base_mat = b.pick(&[Mat::Dark, Mat::Metal, Mat::Dark]);
    let plastic = b.pick(&[Mat::Dark, Mat::Metal]);
    // The star base: five tapering arms, one pointing forward.
    let cr = b.r(2.0, 3.0);
    let arm_r = b.r(26.0, 32.0);
    let aw = b.r(3.0, 5.0);
    let ay0 = 2.0 * cr;
    let ay1 = ay0 + b.r(2.0, 3.5);
    let mut star = Vec::new();
    for k in 0..5 {
        let th = (90.0 + 72.0 * k as f64).to_radians();
        let v = th - 36f64.to_radians();
        let hub = 1.2 * aw;
        star.push([hub * v.cos(), hub * v.sin()]);
        let (u, n) = ([th.cos(), th.sin()], [-th.sin(), th.cos()]);
        let t = [arm_r * u[0], arm_r * u[1]];
        star.push([t[0] + 0.5 * aw * n[0], t[1] + 0.5 * aw * n[1]]);
        star.push([t[0] - 0.5 * aw * n[0], t[1] - 0.5 * aw * n[1]]);
    }
    // The tips ordered counter-clockwise: push the far corner first.
    let mut pts = Vec::new();
    for k in 0..5 {
        pts.push(star[3 * k]);
        pts.push(star[3 * k + 2]);
        pts.push(star[3 * k + 1]);
    }
    b.prism("base", base_mat, Axis::Y, pts, ay0, ay1);
    for k in 0..3 {
        let th = (90.0 + 72.0 * k as f64).to_radians();
        let (x, z) = (arm_r * th.cos(), arm_r * th.sin());
        let i = b.cylinder(
            &format!("caster_{k}r"),
            Mat::Dark,
            Axis::X,
            [-x.abs(), cr, z],
            cr,
            2.4,
        );
        if k > 0 {
            b.mirror_x(i, &format!("caster_{k}l"));
        }
    }
    b.cylinder(
        "hub",
        base_mat,
        Axis::Y,
        [0.0, 0.5 * (ay0 + ay1 + 1.5), 0.0],
        1.4 * aw,
        ay1 - ay0 + 1.5,
    );
    let mech_t = b.r(2.5, 4.0);
    let seat_bot = seat_h - ct;
    b.cylinder(
        "gas_lift",
        Mat::Metal,
        Axis::Y,
        [0.0, 0.5 * (ay1 + seat_bot - mech_t), 0.0],
        1.8,
        seat_bot - mech_t - ay1,
    );
    if b.chance(0.6) {
        let sh = b.r(0.35, 0.6) * (seat_bot - mech_t - ay1);
        b.cylinder(
            "lift_cover",
            plastic,
            Axis::Y,
            [0.0, ay1 + sh / 2.0, 0.0],
            2.8,
            sh,
        );
    }
    b.cuboid(
        "mechanism",
        plastic,
        [-9.0, seat_bot - mech_t, -9.0],
        [9.0, seat_bot, 7.0],
    );
    b.rounded(
        "seat",
        fabric,
        Axis::X,
        [-w / 2.0, seat_bot, -depth / 2.0],
        [w / 2.0, seat_h, depth / 2.0],
        0.5 * ct,
    );
    // The back on a support bar.
    let deg = b.r(3.0, 12.0);
    let by0 = seat_h + b.r(3.0, 9.0);
    let bh = b.r(36.0, 52.0);
    let bt = b.r(4.0, 8.0);
    let bw = b.r(0.8, 1.0) * w / 2.0;
    let zb = -depth / 2.0 - b.r(0.5, 3.0);
    let pivot = [zb, seat_bot];
    side_block(
        b,
        "back_bar",
        plastic,
        [-3.0, 3.0],
        [zb - 2.5, seat_bot - mech_t],
        [zb, by0 + 10.0],
        0.8,
        pivot,
        deg,
    );
    side_block(
        b,
        "backrest",
        fabric,
        [-bw, bw],
        [zb, by0],
        [zb + bt, by0 + bh],
        0.45 * bt,
        pivot,
        deg,
    );
    if b.chance(0.3) {
        // A mesh back: a lighter panel inside the frame, drawn on its front.
        let m = b.pick(&[Mat::Light, Mat::Second, Mat::Metal]);
        side_block(
            b,
            "back_mesh",
            m,
            [-bw + 3.0, bw - 3.0],
            [zb + bt, by0 + 3.0],
            [zb + bt + 0.4, by0 + bh - 3.0],
            0.0,
            pivot,
            deg,
        );
    }
    if b.chance(0.3) {
        let hy = by0 + bh + b.r(3.0, 6.0);
        let hh = b.r(8.0, 12.0);
        let hw = b.r(0.4, 0.6) * bw;
        side_block(
            b,
            "headrest_post",
            plastic,
            [-2.0, 2.0],
            [zb - 1.5, by0 + bh - 6.0],
            [zb, hy + 3.0],
            0.0,
            pivot,
            deg,
        );
        side_block(
            b,
            "headrest",
            fabric,
            [-hw, hw],
            [zb, hy],
            [zb + bt, hy + hh],
            0.45 * bt,
            pivot,
            deg,
        );
    }
    if b.chance(0.65) {
        let ah = seat_h + b.r(16.0, 24.0);
        let x = w / 2.0 + b.r(1.0, 3.0);
        let pad_l = b.r(20.0, 26.0);
        let zc = b.r(-4.0, 0.0);
        let i = b.cuboid(
            "arm_bracket_r",
            plastic,
            [w / 2.0 - 8.0, seat_bot - 2.0, zc - 3.0],
            [x + 1.2, seat_bot, zc + 3.0],
        );
        b.mirror_x(i, "arm_bracket_l");
        let i = b.cuboid(
            "arm_post_r",
            plastic,
            [x - 1.2, seat_bot - 2.0, zc - 2.5],
            [x + 1.2, ah - 2.5, zc + 2.5],
        );
        b.mirror_x(i, "arm_post_l");
        let i = b.rounded(
            "armrest_r",
            plastic,
            Axis::X,
            [x - 3.0, ah - 2.5, zc - pad_l / 2.0],
            [x + 3.0, ah, zc + pad_l / 2.0],
            1.2,
        );
        b.mirror_x(i, "armrest_l");
    }
}

// ---------------------------------------------------------------------------------------
// Stools.

/// A stool: a bar stool on legs with a footrest ring, a pedestal swivel stool, or a low
/// stool on three or four legs.
fn stool(b: &mut Builder) {
    match b.int(0, 2) {
        0 => bar_stool(b),
        1 => pedestal_stool(b),
        _ => low_stool(b),
    }
}

fn bar_stool(b: &mut Builder) {
    let h = b.r(62.0, 82.0);
    let sr = b.r(14.0, 20.0);
    let st = b.r(3.0, 6.0);
    let square = b.chance(0.25);
    let seat_mat = b.pick(&[Mat::Main, Mat::Wood, Mat::Dark, Mat::Accent]);
    let leg_mat = b.pick(&[Mat::Metal, Mat::Dark, Mat::WoodDark, Mat::Main]);
    if square {
        b.rounded(
            "seat",
            seat_mat,
            Axis::Y,
            [-sr, h - st, -sr],
            [sr, h, sr],
            0.25 * sr,
        );
    } else {
        b.cylinder("seat", seat_mat, Axis::Y, [0.0, h - st / 2.0, 0.0], sr, st);
    }
    if b.chance(0.35) {
        let ct = b.r(2.0, 4.0);
        if square {
            b.rounded(
                "cushion",
                Mat::Accent,
                Axis::X,
                [-sr + 1.0, h, -sr + 1.0],
                [sr - 1.0, h + ct, sr - 1.0],
                ct / 2.0,
            );
        } else {
            b.cylinder(
                "cushion",
                Mat::Accent,
                Axis::Y,
                [0.0, h + ct / 2.0, 0.0],
                sr - 0.8,
                ct,
            );
        }
    }
    let s = b.r(2.5, 4.5);
    let three = !square && b.chance(0.35);
    let lr = sr * b.r(0.6, 0.8);
    let kind = b.pick(&[Leg::Round, Leg::Round, Leg::Square, Leg::Cone]);
    let top = h - st;
    if three {
        leg(b, "leg_f", leg_mat, kind, 0.0, lr, s, 0.0, top);
        let (x, z) = (lr * 30f64.to_radians().cos(), -lr * 0.5);
        let i = leg(b, "leg_br", leg_mat, kind, x, z, s, 0.0, top);
        b.mirror_x(i, "leg_bl");
    } else {
        let d = lr * std::f64::consts::FRAC_1_SQRT_2;
        legs4(b, leg_mat, kind, d, d, s, 0.0, top);
    }
    // The footrest: a ring round the legs, or rails.
    let fy = b.r(0.25, 0.38) * h;
    if three || b.chance(0.6) {
        let t = b.r(1.2, 2.2);
        b.tube(
            "footrest",
            leg_mat,
            Axis::Y,
            [0.0, fy, 0.0],
            lr + t / 2.0,
            lr - t / 2.0,
            t,
        );
    } else {
        let d = lr * std::f64::consts::FRAC_1_SQRT_2;
        let t = b.r(1.2, 2.2);
        b.cuboid(
            "rail_front",
            leg_mat,
            [-d, fy, d - t / 2.0],
            [d, fy + t, d + t / 2.0],
        );
        b.cuboid(
            "rail_back",
            leg_mat,
            [-d, fy, -d - t / 2.0],
            [d, fy + t, -d + t / 2.0],
        );
        let i = b.cuboid(
            "rail_r",
            leg_mat,
            [d - t / 2.0, fy + 6.0, -d],
            [d + t / 2.0, fy + 6.0 + t, d],
        );
        b.mirror_x(i, "rail_l");
    }
    if b.chance(0.25) {
        // A low back.
        let bh = b.r(14.0, 24.0);
        let (px, pz) = (0.5 * sr, -0.8 * sr);
        let i = b.cuboid(
            "back_post_r",
            leg_mat,
            [px - 1.0, h, pz - 1.0],
            [px + 1.0, h + bh, pz + 1.0],
        );
        b.mirror_x(i, "back_post_l");
        let rh = b.r(5.0, 9.0);
        if square {
            b.rounded(
                "back",
                seat_mat,
                Axis::Z,
                [-0.8 * sr, h + bh - rh, pz - 1.5],
                [0.8 * sr, h + bh, pz + 0.5],
                1.5,
            );
        } else {
            let span = b.r(50.0, 75.0);
            let rb = (px * px + pz * pz).sqrt();
            arc_band(
                b,
                "back",
                seat_mat,
                [0.0, 0.0],
                rb + 1.2,
                rb - 1.2,
                [270.0 - span, 270.0 + span],
                [h + bh - rh, h + bh],
            );
        }
    }
}

fn pedestal_stool(b: &mut Builder) {
    let h = b.r(58.0, 80.0);
    let sr = b.r(15.0, 20.0);
    let ct = b.r(4.0, 8.0);
    let fabric = b.pick(&[Mat::Accent, Mat::Dark, Mat::Main, Mat::Light]);
    let metal = b.pick(&[Mat::Metal, Mat::Metal, Mat::Dark]);
    let pan = b.r(1.5, 3.0);
    b.cylinder(
        "seat_pan",
        metal,
        Axis::Y,
        [0.0, h - ct - pan / 2.0, 0.0],
        0.85 * sr,
        pan,
    );
    b.cylinder("seat", fabric, Axis::Y, [0.0, h - ct / 2.0, 0.0], sr, ct);
    let br = b.r(14.0, 19.0);
    let bt = b.r(2.0, 4.0);
    if b.chance(0.5) {
        b.cone("base", metal, Axis::Y, [0.0, 0.0], br, 0.45 * br, 0.0, bt);
    } else {
        b.cylinder("base", metal, Axis::Y, [0.0, bt / 2.0, 0.0], br, bt);
    }
    let pr = b.r(1.8, 3.0);
    let y0 = bt;
    let y1 = h - ct - pan;
    b.cylinder(
        "post",
        metal,
        Axis::Y,
        [0.0, 0.5 * (y0 + y1), 0.0],
        pr,
        y1 - y0,
    );
    if b.chance(0.5) {
        let ch = b.r(6.0, 12.0);
        b.cylinder(
            "post_cover",
            Mat::Dark,
            Axis::Y,
            [0.0, y1 - ch / 2.0, 0.0],
            pr + 1.0,
            ch,
        );
    }
    if b.chance(0.7) {
        let fy = b.r(0.3, 0.42) * h;
        let fr = b.r(11.0, 15.0);
        let t = b.r(1.2, 2.0);
        b.tube(
            "footrest",
            metal,
            Axis::Y,
            [0.0, fy, 0.0],
            fr + t / 2.0,
            fr - t / 2.0,
            t,
        );
        b.cuboid(
            "footrest_spoke_x",
            metal,
            [-fr, fy - t / 2.0, -0.6],
            [fr, fy + t / 2.0, 0.6],
        );
        b.cuboid(
            "footrest_spoke_z",
            metal,
            [-0.6, fy - t / 2.0, -fr],
            [0.6, fy + t / 2.0, fr],
        );
    }
    if b.chance(0.35) {
        // A backrest on a bar.
        let bh = b.r(16.0, 28.0);
        let zb = -sr + 2.0;
        let deg = b.r(0.0, 10.0);
        let pivot = [zb, h];
        side_block(
            b,
            "back_bar",
            metal,
            [-1.5, 1.5],
            [zb - 2.0, h - ct - pan],
            [zb, h + bh - 4.0],
            0.0,
            pivot,
            deg,
        );
        let bw = b.r(0.6, 0.95) * sr;
        let rh = b.r(8.0, 14.0);
        side_block(
            b,
            "back",
            fabric,
            [-bw, bw],
            [zb, h + bh - rh],
            [zb + 4.0, h + bh],
            1.8,
            pivot,
            deg,
        );
    }
}

fn low_stool(b: &mut Builder) {
    // Drawn in centimetres, then scaled up to about 100 units.
    let h0 = b.r(28.0, 50.0);
    let w0 = b.r(28.0, 44.0);
    let k = b.r(80.0, 95.0) / h0.max(w0);
    let (h, w) = (k * h0, k * w0);
    let round = b.chance(0.5);
    let t = k * b.r(3.0, 6.0);
    let top_mat = b.pick(&[Mat::Main, Mat::Wood, Mat::Main, Mat::Accent]);
    let leg_mat = b.pick(&[Mat::WoodDark, Mat::Main, Mat::Second, Mat::Metal]);
    if round {
        b.cylinder(
            "seat",
            top_mat,
            Axis::Y,
            [0.0, h - t / 2.0, 0.0],
            w / 2.0,
            t,
        );
    } else {
        let r = k * b.r(0.0, 5.0);
        b.rounded(
            "seat",
            top_mat,
            Axis::Y,
            [-w / 2.0, h - t, -0.45 * w],
            [w / 2.0, h, 0.45 * w],
            r,
        );
    }
    let s = k * b.r(2.5, 4.5);
    let top = h - t;
    let three = round && b.chance(0.5);
    let lr = 0.5 * w * b.r(0.6, 0.8);
    if three {
        let kind = b.pick(&[Leg::Cone, Leg::Round, Leg::Tapered]);
        leg(b, "leg_f", leg_mat, kind, 0.0, lr, s, 0.0, top);
        let i = leg(
            b,
            "leg_br",
            leg_mat,
            kind,
            0.87 * lr,
            -0.5 * lr,
            s,
            0.0,
            top,
        );
        b.mirror_x(i, "leg_bl");
    } else if b.chance(0.4) {
        // Legs splayed out sideways.
        let spread = k * b.r(2.0, 6.0);
        let xl = if round { 0.6 * lr } else { 0.5 * w - s };
        let zl = if round { 0.6 * lr } else { 0.45 * w - s };
        for (sz, side) in [(1.0, "f"), (-1.0, "b")] {
            let i = splayed_leg(
                b,
                &format!("leg_{side}r"),
                leg_mat,
                xl,
                xl + spread,
                sz * zl,
                s,
                top,
            );
            b.mirror_x(i, &format!("leg_{side}l"));
        }
        if b.chance(0.6) {
            let ry = 0.35 * top;
            let xr = xl + spread * (1.0 - 0.35);
            let (rt, rh) = (0.8 * k, 1.8 * k);
            b.cuboid(
                "rail_front",
                leg_mat,
                [-xr, ry, zl - rt],
                [xr, ry + rh, zl + rt],
            );
            b.cuboid(
                "rail_back",
                leg_mat,
                [-xr, ry, -zl - rt],
                [xr, ry + rh, -zl + rt],
            );
        }
    } else {
        let kind = b.pick(&[Leg::Square, Leg::Round, Leg::Tapered, Leg::Cone]);
        let xl = if round { 0.7 * lr } else { 0.5 * w - s };
        let zl = if round { 0.7 * lr } else { 0.45 * w - s };
        legs4(b, leg_mat, kind, xl, zl, s, 0.0, top);
        if b.chance(0.5) {
            let ry = b.r(0.2, 0.45) * top;
            let (rt, rh) = (0.8 * k, 1.8 * k);
            let i = b.cuboid(
                "rail_r",
                leg_mat,
                [xl - rt, ry, -zl],
                [xl + rt, ry + rh, zl],
            );
            b.mirror_x(i, "rail_l");
            let y = ry + 1.4 * rh;
            b.cuboid(
                "rail_front",
                leg_mat,
                [-xl, y, zl - rt],
                [xl, y + rh, zl + rt],
            );
        }
    }
    if !round && b.chance(0.3) {
        // A hand hole cut into the seat, drawn as a dark slot on top.
        let sw = b.r(0.2, 0.35) * w;
        let hw = 1.2 * k;
        b.cuboid(
            "hand_hole",
            Mat::Dark,
            [-sw / 2.0, h, -hw],
            [sw / 2.0, h + 0.3, hw],
        );
    }
}

// ---------------------------------------------------------------------------------------
// Benches.

/// A bench: a park bench (slats on cast side frames, with a back and maybe arms), or an
/// indoor bench (a plank on legs or on slab ends, maybe a shelf, a cushion or a back).
fn bench(b: &mut Builder) {
    if b.chance(0.55) {
        park_bench(b)
    } else {
        indoor_bench(b)
    }
}

fn park_bench(b: &mut Builder) {
    let l = b.r(88.0, 100.0);
    let seat_h = b.r(26.0, 32.0);
    let d = b.r(28.0, 38.0);
    let back_h = b.r(18.0, 28.0);
    let slat_mat = b.pick(&[
        Mat::Wood,
        Mat::Main,
        Mat::Wood,
        Mat::WoodDark,
        Mat::Fixed(Rgba::rgb(0x5C, 0x9E, 0x31)),
    ]);
    let frame = b.pick(&[Mat::Dark, Mat::Dark, Mat::Metal, Mat::WoodDark, Mat::Second]);
    let x_frame = l / 2.0 - b.r(4.0, 12.0);
    let ft = b.r(2.0, 3.5);
    let s = b.r(2.5, 4.0);
    let zf = d / 2.0 - s;
    let zr = -d / 2.0 + s * 0.5;
    let deg = b.r(8.0, 18.0);
    let pivot = [zr, seat_h];
    let slat_t = b.r(1.5, 2.5);
    let rail_y = seat_h - slat_t;
    let arms = b.chance(0.6);
    let arm_y = seat_h + b.r(10.0, 15.0);
    // Each side frame: a front leg, a rear leg that rises into the back support, a seat
    // rail and an optional armrest.
    let front_top = if arms { arm_y } else { rail_y };
    let i = b.cuboid(
        "front_leg_r",
        frame,
        [x_frame - ft / 2.0, 0.0, zf - s / 2.0],
        [x_frame + ft / 2.0, front_top, zf + s / 2.0],
    );
    b.mirror_x(i, "front_leg_l");
    let kick = b.r(0.0, 5.0);
    let i = b.prism(
        "rear_leg_r",
        frame,
        Axis::X,
        vec![
            [zr - s / 2.0 - kick, 0.0],
            [zr + s / 2.0 - kick, 0.0],
            [zr + s / 2.0, rail_y],
            [zr - s / 2.0, rail_y],
        ],
        x_frame - ft / 2.0,
        x_frame + ft / 2.0,
    );
    b.mirror_x(i, "rear_leg_l");
    let i = side_block(
        b,
        "back_support_r",
        frame,
        [x_frame - ft / 2.0, x_frame + ft / 2.0],
        [zr - s / 2.0, rail_y - 1.0],
        [zr + s / 2.0, seat_h + back_h],
        0.0,
        pivot,
        deg,
    );
    b.mirror_x(i, "back_support_l");
    let i = b.cuboid(
        "seat_rail_r",
        frame,
        [x_frame - ft / 2.0, rail_y - 3.0, -d / 2.0],
        [x_frame + ft / 2.0, rail_y, d / 2.0],
    );
    b.mirror_x(i, "seat_rail_l");
    if arms {
        let i = b.rounded(
            "armrest_r",
            frame,
            Axis::X,
            [x_frame - ft, arm_y - 2.0, zr - 1.0],
            [x_frame + ft, arm_y, zf + s / 2.0 + 2.0],
            1.0,
        );
        b.mirror_x(i, "armrest_l");
    }
    if b.chance(0.5) {
        // A stretcher between the frames near the floor.
        b.cuboid(
            "stretcher",
            frame,
            [-x_frame, 5.0, zr - 1.0 - 0.8 * kick],
            [x_frame, 7.0, zr + 1.0 - 0.8 * kick],
        );
    }
    // Seat slats along the bench.
    let n = b.int(3, 6);
    let gap = b.r(0.6, 1.6);
    let sw = (d - (n as f64 - 1.0) * gap) / n as f64;
    let over = b.r(0.0, 5.0);
    for k in 0..n {
        let z0 = -d / 2.0 + k as f64 * (sw + gap);
        b.rounded(
            "seat_slat",
            slat_mat,
            Axis::X,
            [-l / 2.0 + over, rail_y, z0],
            [l / 2.0 - over, seat_h, z0 + sw],
            0.4 * slat_t,
        );
    }
    // Back slats, leaned back.
    let nb = b.int(2, 4);
    let bgap = b.r(1.0, 3.0);
    let y0 = seat_h + b.r(3.0, 7.0);
    let span = seat_h + back_h - y0;
    let bsw = (span - (nb as f64 - 1.0) * bgap) / nb as f64;
    for k in 0..nb {
        let yy = y0 + k as f64 * (bsw + bgap);
        side_block(
            b,
            "back_slat",
            slat_mat,
            [-l / 2.0 + over, l / 2.0 - over],
            [zr + s / 2.0, yy],
            [zr + s / 2.0 + slat_t, yy + bsw],
            0.4 * slat_t,
            pivot,
            deg,
        );
    }
    if b.chance(0.25) {
        // A small plaque on the top back slat.
        let pw = b.r(6.0, 12.0);
        let yy = seat_h + back_h - bsw * 0.5;
        let zz = zr + s / 2.0 + slat_t;
        side_block(
            b,
            "plaque",
            Mat::Fixed(Rgba::rgb(0xFF, 0xCC, 0x4D)),
            [-pw / 2.0, pw / 2.0],
            [zz, yy - 1.5],
            [zz + 0.3, yy + 1.5],
            0.0,
            pivot,
            deg,
        );
    }
}

fn indoor_bench(b: &mut Builder) {
    let l = b.r(80.0, 100.0);
    let h = b.r(28.0, 42.0);
    let d = b.r(22.0, 34.0);
    let t = b.r(3.0, 6.0);
    let top_mat = b.pick(&[Mat::Main, Mat::Wood, Mat::Main]);
    let frame = b.pick(&[Mat::WoodDark, Mat::Main, Mat::Second, Mat::Dark, Mat::Metal]);
    let r = b.r(0.0, 2.0);
    b.rounded(
        "top",
        top_mat,
        Axis::X,
        [-l / 2.0, h - t, -d / 2.0],
        [l / 2.0, h, d / 2.0],
        r,
    );
    let slabs = b.chance(0.45);
    let xi = l / 2.0 - b.r(2.0, 10.0);
    if slabs {
        // Slab ends, maybe with a notch cut at the floor.
        let st = b.r(2.5, 5.0);
        let z0 = -d / 2.0 + 1.0;
        let z1 = d / 2.0 - 1.0;
        let i = if b.chance(0.6) {
            let f = b.r(3.0, 6.0);
            let nh = b.r(3.0, 0.35 * h);
            b.prism(
                "end_r",
                frame,
                Axis::X,
                vec![
                    [z0, 0.0],
                    [z0 + f, 0.0],
                    [z0 + f, nh],
                    [z1 - f, nh],
                    [z1 - f, 0.0],
                    [z1, 0.0],
                    [z1, h - t],
                    [z0, h - t],
                ],
                xi - st,
                xi,
            )
        } else {
            b.cuboid("end_r", frame, [xi - st, 0.0, z0], [xi, h - t, z1])
        };
        b.mirror_x(i, "end_l");
        if b.chance(0.5) {
            let sy = b.r(6.0, 0.45 * h);
            b.cuboid(
                "shelf",
                top_mat,
                [-xi + st, sy, z0 + 1.0],
                [xi - st, sy + 2.5, z1 - 1.0],
            );
        } else {
            b.cuboid(
                "stretcher",
                frame,
                [-xi + st, h - t - 5.0, -d / 2.0 + 3.0],
                [xi - st, h - t, -d / 2.0 + 5.0],
            );
        }
    } else {
        let s = b.r(2.5, 4.5);
        let kind = b.pick(&[Leg::Square, Leg::Round, Leg::Tapered, Leg::Cone]);
        let zl = d / 2.0 - s / 2.0 - b.r(0.5, 3.0);
        legs4(b, frame, kind, xi - s / 2.0, zl, s, 0.0, h - t);
        if b.chance(0.5) {
            let sy = b.r(6.0, 0.4 * h);
            b.cuboid(
                "shelf",
                top_mat,
                [-xi + s / 2.0, sy, -zl],
                [xi - s / 2.0, sy + 2.0, zl],
            );
        } else if b.chance(0.5) {
            let ry = b.r(6.0, 0.4 * h);
            let i = b.cuboid(
                "rail_r",
                frame,
                [xi - s / 2.0 - 0.8, ry, -zl],
                [xi - s / 2.0 + 0.8, ry + 1.8, zl],
            );
            b.mirror_x(i, "rail_l");
            b.cuboid("stretcher", frame, [-xi, ry, -0.9], [xi, ry + 1.8, 0.9]);
        }
    }
    if b.chance(0.35) {
        let ct = b.r(2.5, 5.0);
        let cm = b.pick(&[Mat::Accent, Mat::Second, Mat::Accent]);
        b.rounded(
            "cushion",
            cm,
            Axis::X,
            [-l / 2.0 + 2.0, h, -d / 2.0 + 1.0],
            [l / 2.0 - 2.0, h + ct, d / 2.0 - 1.0],
            0.45 * ct,
        );
    }
    if b.chance(0.25) {
        // A back: a rail on two posts at the rear.
        let bh = b.r(22.0, 34.0);
        let rh = b.r(6.0, 12.0);
        let x = xi - 3.0;
        let i = b.cuboid(
            "back_post_r",
            frame,
            [x - 1.5, h, -d / 2.0],
            [x + 1.5, h + bh, -d / 2.0 + 3.0],
        );
        b.mirror_x(i, "back_post_l");
        b.cuboid(
            "back_rail",
            top_mat,
            [-x - 1.5, h + bh - rh, -d / 2.0 + 0.5],
            [x + 1.5, h + bh, -d / 2.0 + 2.5],
        );
    }
}

// ---------------------------------------------------------------------------------------
// Sofas and armchairs.

#[derive(Clone, Copy, PartialEq, Eq)]
enum Arm {
    None,
    /// A square box.
    Track,
    /// A box under a roll that overhangs outwards.
    Roll,
    /// Thin panels.
    Slim,
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Foot {
    Block,
    Bun,
    Tapered,
    Metal,
    /// A skirt of fabric hides them.
    Skirt,
}

/// The proportions of an upholstered seat.
struct Upholstery {
    /// Seats side by side.
    n: usize,
    w: f64,
    d: f64,
    feet_h: f64,
    /// Top of the seat deck the cushions lie on.
    deck: f64,
    cushion_t: f64,
    arm_h: f64,
    arm_w: f64,
    back_h: f64,
    back_t: f64,
    arm: Arm,
    foot: Foot,
    back_cushions: bool,
    tufted: bool,
    wings: bool,
}

/// An upholstered seat: a deck, seat cushions, a back frame with optional back cushions
/// or tufting, arms, feet, optional wings and throw pillows.
fn upholster(b: &mut Builder, u: &Upholstery) {
    // The frame (back, arms), the cushions and the deck in related tones, as clipart
    // draws them: cushions lighter than the frame, or the frame in the second colour.
    let main = b.palette_mut().main;
    let lighter = Mat::Fixed(mix(main, Rgba::WHITE, b.r(0.15, 0.32)));
    let darker = Mat::Fixed(main.scaled(b.r(0.72, 0.88)));
    let (fabric, cushion, trim) = match b.int(0, 9) {
        0..=4 => (Mat::Main, lighter, darker),
        5..=8 => (Mat::Second, Mat::Main, Mat::Second),
        _ => (Mat::Main, Mat::Main, darker),
    };
    let (w, d) = (u.w, u.d);
    let aw = if u.arm == Arm::None { 0.0 } else { u.arm_w };
    let inner = w / 2.0 - aw;
    let y0 = u.feet_h;
    // The deck under the cushions.
    b.rounded(
        "base",
        trim,
        Axis::Z,
        [-inner - 0.01, y0, -d / 2.0 + 1.0],
        [inner + 0.01, u.deck, d / 2.0],
        1.0,
    );
    // The back frame.
    let back_w = if u.arm_h >= u.back_h - 1.0 {
        inner
    } else {
        w / 2.0
    };
    let back = b.rounded(
        "back",
        fabric,
        Axis::X,
        [-back_w, y0, -d / 2.0],
        [back_w, u.back_h, -d / 2.0 + u.back_t],
        0.3 * u.back_t,
    );
    // Arms.
    let arm_mat = fabric;
    match u.arm {
        Arm::None => {}
        Arm::Track => {
            let i = b.rounded(
                "arm_r",
                arm_mat,
                Axis::Z,
                [inner, y0, -d / 2.0],
                [w / 2.0, u.arm_h, d / 2.0],
                0.25 * aw,
            );
            b.mirror_x(i, "arm_l");
        }
        Arm::Slim => {
            let i = b.rounded(
                "arm_r",
                arm_mat,
                Axis::X,
                [inner, y0, -d / 2.0],
                [w / 2.0, u.arm_h, d / 2.0],
                0.3 * aw,
            );
            b.mirror_x(i, "arm_l");
        }
        Arm::Roll => {
            let rr = 0.62 * aw;
            let i = b.cuboid(
                "arm_r",
                arm_mat,
                [inner, y0, -d / 2.0],
                [w / 2.0, u.arm_h - rr, d / 2.0 - 0.5],
            );
            b.mirror_x(i, "arm_l");
            let i = b.cylinder(
                "arm_roll_r",
                arm_mat,
                Axis::Z,
                [w / 2.0 - rr + 0.15 * aw, u.arm_h - rr, 0.0],
                rr,
                d,
            );
            b.mirror_x(i, "arm_roll_l");
            if b.chance(0.6) {
                // The scroll on the arm's front face.
                let i = b.knob(
                    "arm_scroll_r",
                    Mat::Second,
                    i,
                    Face::Front,
                    [w / 2.0 - rr + 0.15 * aw, u.arm_h - rr],
                    0.6 * rr,
                    0.4,
                );
                b.mirror_x(i, "arm_scroll_l");
            }
        }
    }
    // Wings at the top of a tall back.
    if u.wings {
        let zb = -d / 2.0 + u.back_t;
        let wz = b.r(0.25, 0.4) * d;
        let ya = u.arm_h - 2.0;
        let top = u.back_h - 2.0;
        let i = b.prism(
            "wing_r",
            fabric,
            Axis::X,
            vec![
                [zb - 1.0, ya],
                [zb + wz, ya],
                [zb + 1.05 * wz, ya + 0.45 * (top - ya)],
                [zb + 0.7 * wz, top - 0.5],
                [zb - 1.0, top],
            ],
            inner - 4.0,
            inner,
        );
        b.mirror_x(i, "wing_l");
    }
    // Seat cushions.
    let n = u.n;
    let zb = -d / 2.0 + u.back_t;
    let bc_t = if u.back_cushions {
        b.r(6.0, 10.0).min(0.3 * d)
    } else {
        0.0
    };
    let gap = 0.4;
    let cw = (2.0 * inner - (n as f64 - 1.0) * gap) / n as f64;
    let seat_top = u.deck + u.cushion_t;
    // Cushions stop just behind the arms' fronts (so from the side the arm hides them).
    let cushion_front = if u.arm == Arm::None {
        d / 2.0 + 1.0
    } else {
        d / 2.0 - 0.6
    };
    for k in 0..n {
        let x0 = -inner + k as f64 * (cw + gap);
        b.rounded(
            "seat_cushion",
            cushion,
            Axis::Z,
            [x0, u.deck, zb + 0.4 * bc_t],
            [x0 + cw, seat_top, cushion_front],
            0.35 * u.cushion_t,
        );
    }
    if u.back_cushions {
        let deg = b.r(3.0, 10.0);
        let top = u.back_h + b.r(-3.0, 2.0);
        let pivot = [zb, seat_top];
        let nb = if n == 3 && b.chance(0.2) { 2 } else { n };
        let bw = (2.0 * inner - (nb as f64 - 1.0) * gap) / nb as f64;
        for k in 0..nb {
            let x0 = -inner + k as f64 * (bw + gap);
            side_block(
                b,
                "back_cushion",
                cushion,
                [x0, x0 + bw],
                [zb, seat_top - 0.5],
                [zb + bc_t, top],
                0.4 * bc_t,
                pivot,
                deg,
            );
        }
    } else {
        // The inside of the back, in the cushions' tone, maybe tufted.
        let face = if cushion != fabric {
            let yt = if u.arm_h >= u.back_h - 1.0 {
                u.back_h - 2.0
            } else {
                u.back_h - 0.3 * u.back_t
            };
            b.panel(
                "inside_back",
                cushion,
                back,
                Face::Front,
                [-inner + 0.5, seat_top - 0.5, inner - 0.5, yt],
                1.0,
                0.5,
            )
        } else {
            back
        };
        if u.tufted {
            tufting(b, face, inner, seat_top, u.back_h);
        }
    }
    // Feet.
    let fh = u.feet_h;
    if fh > 0.5 && u.foot != Foot::Skirt {
        let (xf, zf) = (w / 2.0 - 3.5, d / 2.0 - 3.5);
        let fm = match u.foot {
            Foot::Metal => Mat::Metal,
            Foot::Block => b.pick(&[Mat::Dark, Mat::WoodDark]),
            _ => b.pick(&[Mat::WoodDark, Mat::Wood, Mat::Dark]),
        };
        let mid = n >= 3 && b.chance(0.5);
        let mut xs = vec![xf];
        if mid {
            xs.push(0.0);
        }
        for (k, &x) in xs.iter().enumerate() {
            for (sz, side) in [(1.0, "f"), (-1.0, "b")] {
                let z = sz * zf;
                let name = format!("foot_{side}{k}");
                let i = match u.foot {
                    Foot::Block => {
                        b.cuboid(&name, fm, [x - 2.0, 0.0, z - 2.0], [x + 2.0, fh, z + 2.0])
                    }
                    Foot::Bun => b.ellipsoid(&name, fm, [x, fh / 2.0, z], [2.6, fh / 2.0, 2.6]),
                    Foot::Tapered => b.cone(&name, fm, Axis::Y, [x, z], 0.9, 1.9, 0.0, fh),
                    Foot::Metal | Foot::Skirt => {
                        b.cylinder(&name, fm, Axis::Y, [x, fh / 2.0, z], 0.8, fh)
                    }
                };
                if x > 0.0 {
                    b.mirror_x(i, &format!("{name}l"));
                }
            }
        }
    }
    if u.foot == Foot::Skirt {
        let sh = b.r(0.3, 0.55) * u.deck;
        b.cuboid(
            "skirt",
            fabric,
            [-w / 2.0 - 0.3, 0.6, -d / 2.0 - 0.3],
            [w / 2.0 + 0.3, sh, d / 2.0 + 0.3],
        );
    }
    // Throw pillows against the back.
    let pillows = if n == 1 { b.int(0, 1) } else { b.int(0, 2) };
    let pm = b.pick(&[Mat::Accent, Mat::Light, Mat::Second]);
    let ps = b.r(11.0, 16.0).min(0.8 * (u.back_h - seat_top));
    for k in 0..pillows {
        let sx = if k == 0 { 1.0 } else { -1.0 };
        let pm = if k == 1 && b.chance(0.5) {
            bright(b)
        } else {
            pm
        };
        let x = if n == 1 {
            0.0
        } else {
            sx * (inner - ps / 2.0 - 1.0)
        };
        let deg = if n == 1 { 45.0 } else { -sx * b.r(8.0, 20.0) };
        let zc = zb + bc_t + 1.0;
        let yc = seat_top + ps / 2.0 - 0.5;
        let s = ps / 2.0 * if n == 1 { 0.75 } else { 1.0 };
        let p = turned_rect(x - s, yc - s, x + s, yc + s, 0.3 * s, [x, yc], deg);
        b.prism("pillow", pm, Axis::Z, p, zc, zc + 4.0);
    }
}

/// Buttons in staggered rows on the front face of part `face` (a tufted back).
fn tufting(b: &mut Builder, face: usize, inner: f64, seat_top: f64, back_h: f64) {
    let rows = b.int(2, 3);
    let cols = (2.0 * inner / b.r(8.0, 12.0)).round().max(2.0) as usize;
    let yb = seat_top + 3.0;
    let yt = back_h - 4.0;
    let bm = b.pick(&[Mat::Second, Mat::Dark, Mat::Accent]);
    for rr in 0..rows {
        let y = yb + (rr as f64 + 0.5) * (yt - yb) / rows as f64;
        let off = if !rr.is_multiple_of(2) { 0.5 } else { 0.0 };
        for c in 0..cols {
            let x = -inner + (c as f64 + 0.5 + off) * 2.0 * inner / (cols as f64 + 0.5);
            if x.abs() > inner - 2.0 {
                continue;
            }
            b.knob("button", bm, face, Face::Front, [x, y], 0.7, 0.4);
        }
    }
}

/// A sofa: two or three seat cushions on a deck, back cushions or a tufted back, arms of
/// several styles (or none) and feet (blocks, buns, tapered, metal or a skirt).
fn sofa(b: &mut Builder) {
    let style = b.int(0, 3);
    let n = b.int(2, 3);
    let w = b.r(88.0, 100.0) * if n == 2 { 0.85 } else { 1.0 };
    let d = b.r(36.0, 46.0);
    let (arm, foot, back_cushions, tufted, feet_h, arm_h_f) = match style {
        // Classic: track or roll arms, back cushions, short feet.
        0 => {
            let arm = b.pick(&[Arm::Track, Arm::Roll, Arm::Track]);
            let foot = b.pick(&[Foot::Block, Foot::Bun, Foot::Skirt]);
            let fh = b.r(2.0, 4.5);
            (arm, foot, true, false, fh, b.r(0.68, 0.8))
        }
        // Mid-century: slim arms, tall tapered or metal legs.
        1 => {
            let foot = b.pick(&[Foot::Tapered, Foot::Metal]);
            let fh = b.r(6.0, 11.0);
            let bc = b.chance(0.6);
            (Arm::Slim, foot, bc, !bc, fh, b.r(0.6, 0.75))
        }
        // Chesterfield: roll arms as high as the tufted back.
        2 => (Arm::Roll, Foot::Bun, false, true, b.r(2.0, 4.0), 1.0),
        // Modern boxy: track arms or none, block feet.
        _ => {
            let arm = b.pick(&[Arm::Track, Arm::None, Arm::Track]);
            (arm, Foot::Block, true, false, b.r(1.0, 3.0), b.r(0.6, 0.75))
        }
    };
    let deck = feet_h + b.r(9.0, 13.0);
    let cushion_t = b.r(4.0, 7.0);
    let back_h = deck + cushion_t + b.r(16.0, 24.0);
    let arm_h = if style == 2 {
        back_h
    } else {
        deck + cushion_t + arm_h_f * (back_h - deck - cushion_t)
    };
    let u = Upholstery {
        n,
        w,
        d,
        feet_h,
        deck,
        cushion_t,
        arm_h,
        arm_w: b.r(5.0, 10.0) * if arm == Arm::Slim { 0.6 } else { 1.0 },
        back_h,
        back_t: b.r(5.0, 9.0),
        arm,
        foot,
        back_cushions,
        tufted: tufted && b.chance(0.85),
        wings: false,
    };
    upholster(b, &u);
}

/// An armchair: a club chair, a wingback with a tall back and wings, or an open-arm
/// chair on a wooden frame.
fn armchair(b: &mut Builder) {
    let style = b.int(0, 2);
    if style == 2 {
        open_arm_chair(b);
        return;
    }
    let w = b.r(70.0, 90.0);
    let d = b.r(68.0, 85.0);
    let wing = style == 1;
    let feet_h = if wing { b.r(6.0, 14.0) } else { b.r(2.0, 7.0) };
    let deck = feet_h + b.r(20.0, 28.0);
    let cushion_t = b.r(7.0, 12.0);
    let back_h = deck
        + cushion_t
        + if wing {
            b.r(50.0, 62.0)
        } else {
            b.r(28.0, 42.0)
        };
    let arm_h = deck + cushion_t + b.r(14.0, 24.0);
    let arm = if wing {
        b.pick(&[Arm::Roll, Arm::Slim])
    } else {
        b.pick(&[Arm::Track, Arm::Roll, Arm::Track])
    };
    let foot = if wing {
        b.pick(&[Foot::Tapered, Foot::Tapered, Foot::Bun])
    } else {
        b.pick(&[Foot::Block, Foot::Bun, Foot::Skirt, Foot::Tapered])
    };
    let back_cushions = !wing && b.chance(0.6);
    let u = Upholstery {
        n: 1,
        w,
        d,
        feet_h,
        deck,
        cushion_t,
        arm_h,
        arm_w: b.r(11.0, 18.0) * if arm == Arm::Slim { 0.6 } else { 1.0 },
        back_h,
        back_t: b.r(10.0, 16.0),
        arm,
        foot,
        back_cushions,
        tufted: !back_cushions && b.chance(0.4),
        wings: wing,
    };
    upholster(b, &u);
}

/// An open-arm lounge chair: a wooden frame of legs rising into arm rests, with a seat
/// cushion and a leaned back cushion.
fn open_arm_chair(b: &mut Builder) {
    let w = b.r(60.0, 75.0);
    let d = b.r(62.0, 75.0);
    let wood = b.pick(&[Mat::Wood, Mat::WoodDark, Mat::Wood]);
    let s = b.r(3.5, 5.5);
    let seat_y = b.r(28.0, 36.0);
    let arm_y = seat_y + b.r(18.0, 26.0);
    let xl = w / 2.0 - s / 2.0;
    let zl = d / 2.0 - s / 2.0;
    let kind = b.pick(&[Leg::Square, Leg::Tapered, Leg::Round]);
    // Front legs rise to the arms; back legs to the seat rail.
    let i = leg(b, "leg_fr", wood, kind, xl, zl - 3.0, s, 0.0, arm_y - 3.0);
    b.mirror_x(i, "leg_fl");
    let i = leg(b, "leg_br", wood, kind, xl, -zl + 3.0, s, 0.0, seat_y);
    b.mirror_x(i, "leg_bl");
    let i = b.cuboid(
        "side_rail_r",
        wood,
        [xl - s / 2.0, seat_y - 6.0, -zl],
        [xl + s / 2.0, seat_y, zl],
    );
    b.mirror_x(i, "side_rail_l");
    b.cuboid(
        "front_rail",
        wood,
        [-xl, seat_y - 6.0, zl - 4.0],
        [xl, seat_y - 2.0, zl - 1.5],
    );
    let i = b.rounded(
        "arm_r",
        wood,
        Axis::X,
        [xl - s / 2.0 - 1.0, arm_y - 3.0, -zl + 8.0],
        [xl + s / 2.0 + 1.0, arm_y, zl + 1.0],
        1.2,
    );
    b.mirror_x(i, "arm_l");
    // The back frame leaning back from the seat's rear.
    let deg = b.r(10.0, 22.0);
    let zb = -zl + 2.0;
    let pivot = [zb, seat_y - 4.0];
    let top = seat_y + b.r(42.0, 55.0);
    let i = side_block(
        b,
        "back_post_r",
        wood,
        [xl - s / 2.0 - 2.0, xl - s / 2.0 + 1.5],
        [zb - s, seat_y - 6.0],
        [zb, top],
        0.0,
        pivot,
        deg,
    );
    b.mirror_x(i, "back_post_l");
    let ct = b.r(7.0, 11.0);
    let cm = b.pick(&[Mat::Main, Mat::Main, Mat::Second, Mat::Light]);
    let ci = xl - s / 2.0 - 0.3;
    b.rounded(
        "seat_cushion",
        cm,
        Axis::Z,
        [-ci, seat_y - 3.0, zb],
        [ci, seat_y - 3.0 + ct, zl + 1.0],
        0.35 * ct,
    );
    let bt = b.r(7.0, 11.0);
    side_block(
        b,
        "back_cushion",
        cm,
        [-ci + 1.5, ci - 1.5],
        [zb, seat_y - 3.0 + ct],
        [zb + bt, top - 1.0],
        0.4 * bt,
        pivot,
        deg,
    );
    if b.chance(0.4) {
        let ps = b.r(10.0, 14.0);
        let yc = seat_y + ct + ps / 2.0 + 2.0;
        let p = turned_rect(
            -ps / 2.0,
            yc - ps / 2.0,
            ps / 2.0,
            yc + ps / 2.0,
            2.0,
            [0.0, yc],
            45.0,
        );
        let pm = bright(b);
        let z = zb + bt + 2.0;
        b.prism("pillow", pm, Axis::Z, p, z, z + 4.0);
    }
}

// ---------------------------------------------------------------------------------------
// Transport and cinema seats.

/// A seat of a plane, a cinema, a bus or a car: rows of one to three upholstered seats
/// with a tall leaned back and headrests, armrests and a frame or post.
fn seat(b: &mut Builder) {
    match b.int(0, 3) {
        0 | 1 => plane_seat(b),
        2 => cinema_seat(b),
        _ => car_seat(b),
    }
}

/// Seats of a plane or a bus in a row: seat cushions on a pan, leaned backs with
/// headrests (maybe a white cover), armrests between the seats, a metal frame on two
/// leg frames, tray tables on the backs.
fn plane_seat(b: &mut Builder) {
    let n = b.pick(&[1, 1, 2, 3]);
    // A long row is scaled down to keep about 100–130 units.
    let sw0 = b.r(40.0, 48.0);
    let aw0 = b.r(4.0, 6.0);
    let k = (130.0 / (n as f64 * sw0 + (n as f64 + 1.0) * aw0)).min(1.0);
    let (sw, aw) = (k * sw0, k * aw0);
    let w = n as f64 * sw + (n as f64 + 1.0) * aw;
    let seat_y = k * b.r(40.0, 46.0);
    let ct = k * b.r(6.0, 10.0);
    let d = k * b.r(42.0, 50.0);
    let back_h = k * b.r(52.0, 66.0);
    let bt = k * b.r(8.0, 12.0);
    let deg = b.r(8.0, 20.0);
    let fabric = Mat::Main;
    let shell = b.pick(&[Mat::Light, Mat::Second, Mat::Dark, Mat::Metal]);
    let frame = b.pick(&[Mat::Metal, Mat::Dark]);
    let zb = -d / 2.0;
    let pivot = [zb, seat_y - ct];
    let headrest = b.int(0, 2); // 0 none, 1 a cover, 2 a separate cushion
    let cover = b.pick(&[Mat::White, Mat::Light, Mat::Accent]);
    let tray = b.chance(0.5);
    for k in 0..n {
        let x0 = -w / 2.0 + aw + k as f64 * (sw + aw);
        let x1 = x0 + sw;
        let xc = 0.5 * (x0 + x1);
        b.cuboid(
            "seat_pan",
            shell,
            [x0 + 0.5, seat_y - ct - 2.5, zb + 2.0],
            [x1 - 0.5, seat_y - ct, d / 2.0 - 3.0],
        );
        b.rounded(
            "seat_cushion",
            fabric,
            Axis::X,
            [x0, seat_y - ct, zb + 2.0],
            [x1, seat_y, d / 2.0],
            0.45 * ct,
        );
        side_block(
            b,
            "back_shell",
            shell,
            [x0, x1],
            [zb - 2.5, seat_y - ct - 2.0],
            [zb + 0.5, seat_y + back_h - 1.0],
            2.0,
            pivot,
            deg,
        );
        side_block(
            b,
            "backrest",
            fabric,
            [x0 + 0.5, x1 - 0.5],
            [zb, seat_y - ct],
            [zb + bt, seat_y + back_h],
            0.4 * bt,
            pivot,
            deg,
        );
        match headrest {
            1 => {
                side_block(
                    b,
                    "headrest_cover",
                    cover,
                    [x0 + 3.0, x1 - 3.0],
                    [zb + bt, seat_y + back_h - 14.0],
                    [zb + bt + 0.5, seat_y + back_h - 2.0],
                    0.0,
                    pivot,
                    deg,
                );
            }
            2 => {
                let hw = 0.32 * sw;
                side_block(
                    b,
                    "headrest",
                    fabric,
                    [xc - hw, xc + hw],
                    [zb + bt, seat_y + back_h - 15.0],
                    [zb + bt + 4.0, seat_y + back_h - 1.0],
                    2.0,
                    pivot,
                    deg,
                );
            }
            _ => {}
        }
        if tray {
            side_block(
                b,
                "tray_table",
                shell,
                [x0 + 5.0, x1 - 5.0],
                [zb - 3.3, seat_y + 0.3 * back_h],
                [zb - 2.5, seat_y + 0.75 * back_h],
                1.0,
                pivot,
                deg,
            );
        }
    }
    // Armrests between and beside the seats.
    let ay = seat_y + k * b.r(14.0, 20.0);
    let arm_mat = b.pick(&[shell, Mat::Dark, Mat::Second]);
    for k in 0..=n {
        let x = -w / 2.0 + aw / 2.0 + k as f64 * (sw + aw);
        b.rounded(
            "armrest",
            arm_mat,
            Axis::X,
            [x - aw / 2.0, ay - 3.0, zb + 2.0],
            [x + aw / 2.0, ay, d / 2.0 - 4.0],
            1.4,
        );
        b.cuboid(
            "arm_support",
            arm_mat,
            [x - aw / 2.0 + 0.8, seat_y - ct - 2.5, zb + 2.0],
            [x + aw / 2.0 - 0.8, ay - 3.0, zb + 8.0],
        );
    }
    // The frame: beams along the row on two leg frames.
    let beam_r = b.r(1.4, 2.2);
    let by = seat_y - ct - 2.5 - beam_r;
    for (z, name) in [(d / 2.0 - 8.0, "beam_front"), (zb + 6.0, "beam_back")] {
        b.cylinder(name, frame, Axis::X, [0.0, by, z], beam_r, w - 2.0 * aw);
    }
    let xf = if n == 1 {
        sw / 2.0 - 6.0
    } else {
        w / 2.0 - aw - 0.3 * sw
    };
    let lt = b.r(2.0, 3.0);
    let zf = d / 2.0 - 8.0;
    let zr = zb + 4.0;
    let i = b.prism(
        "leg_frame_r",
        frame,
        Axis::X,
        vec![
            [zr - 3.0, 0.0],
            [zf + 4.0, 0.0],
            [zf + 4.0, 2.0],
            [zf + 1.0, 2.0],
            [zf + 1.0, by],
            [zr + 3.0, by],
            [zr + 3.0, by - 2.0],
            [zf - 1.0, by - 2.0],
            [zf - 1.0, 2.0],
            [zr - 3.0, 2.0],
        ],
        xf - lt / 2.0,
        xf + lt / 2.0,
    );
    b.mirror_x(i, "leg_frame_l");
    let i = b.prism(
        "leg_strut_r",
        frame,
        Axis::X,
        vec![
            [zr - 3.0, 0.0],
            [zr, 0.0],
            [zf - 1.0, by - 2.0],
            [zf - 4.0, by - 2.0],
        ],
        xf - lt / 2.0,
        xf + lt / 2.0,
    );
    b.mirror_x(i, "leg_strut_l");
}

/// A cinema seat row: tall upright backs, folded-down seats between wide side panels
/// with cup holders, on the floor.
fn cinema_seat(b: &mut Builder) {
    let n = b.pick(&[1, 2, 3, 3]);
    // A long row is scaled down to keep about 100–130 units.
    let sw0 = b.r(42.0, 50.0);
    let pw0 = b.r(6.0, 10.0);
    let k = (130.0 / (n as f64 * sw0 + (n as f64 + 1.0) * pw0)).min(1.0);
    let (sw, pw) = (k * sw0, k * pw0);
    let w = n as f64 * sw + (n as f64 + 1.0) * pw;
    let seat_y = k * b.r(38.0, 45.0);
    let ct = k * b.r(8.0, 12.0);
    let d = k * b.r(50.0, 62.0);
    let back_top = seat_y + k * b.r(50.0, 60.0);
    let bt = k * b.r(10.0, 15.0);
    let deg = b.r(4.0, 12.0);
    let fabric = Mat::Main;
    let side = b.pick(&[Mat::Dark, Mat::Second, Mat::Dark, Mat::WoodDark]);
    let arm_y = seat_y + k * b.r(16.0, 22.0);
    let zb = -d / 2.0;
    let pivot = [zb, seat_y - ct];
    let holders = b.chance(0.6);
    for k in 0..=n {
        let x0 = -w / 2.0 + k as f64 * (sw + pw);
        b.rounded(
            "side_panel",
            side,
            Axis::X,
            [x0, 0.0, zb + 2.0],
            [x0 + pw, arm_y - 3.0, d / 2.0 - 6.0],
            2.0,
        );
        let a = b.rounded(
            "armrest",
            side,
            Axis::X,
            [x0 - 0.5, arm_y - 3.0, zb + 2.0],
            [x0 + pw + 0.5, arm_y, d / 2.0 - 3.0],
            1.5,
        );
        if holders && (n == 1 || (k > 0 && k < n)) {
            let c = [x0 + pw / 2.0, d / 2.0 - 8.0];
            b.on_face(
                "cup_holder",
                Mat::Dark,
                a,
                Face::Top,
                Profile::holed(Profile::circle(c, 0.42 * pw), Profile::circle(c, 0.3 * pw)),
                0.6,
            );
        }
    }
    for k in 0..n {
        let x0 = -w / 2.0 + pw + k as f64 * (sw + pw);
        let x1 = x0 + sw;
        side_block(
            b,
            "backrest",
            fabric,
            [x0 + 0.3, x1 - 0.3],
            [zb, seat_y - ct],
            [zb + bt, back_top],
            0.35 * bt,
            pivot,
            deg,
        );
        side_block(
            b,
            "back_shell",
            side,
            [x0 + 0.3, x1 - 0.3],
            [zb - 2.0, seat_y - ct - 3.0],
            [zb + 0.5, back_top - 2.0],
            1.5,
            pivot,
            deg,
        );
        b.rounded(
            "seat_cushion",
            fabric,
            Axis::X,
            [x0 + 0.5, seat_y - ct, zb + bt - 2.0],
            [x1 - 0.5, seat_y, d / 2.0],
            0.45 * ct,
        );
    }
    if b.chance(0.35) {
        // A number plate on the back of the row end.
        let x0 = -w / 2.0 + pw;
        let nm = b.pick(&[Mat::Accent, Mat::Light]);
        let xc = x0 + 0.5 * sw;
        side_block(
            b,
            "number_plate",
            nm,
            [xc - 4.0, xc + 4.0],
            [zb - 2.4, back_top - 12.0],
            [zb - 2.0, back_top - 8.0],
            0.0,
            pivot,
            deg,
        );
    }
}

/// A car seat: a bucket seat with side bolsters, a leaned back with bolsters, a headrest
/// on two posts, on floor rails.
fn car_seat(b: &mut Builder) {
    let w = b.r(46.0, 54.0);
    let d = b.r(48.0, 55.0);
    let rail_h = b.r(4.0, 8.0);
    let seat_y = rail_h + b.r(18.0, 26.0);
    let ct = b.r(8.0, 12.0);
    let back_h = b.r(50.0, 60.0);
    let bt = b.r(10.0, 14.0);
    let deg = b.r(12.0, 22.0);
    let fabric = Mat::Main;
    let bolster = b.pick(&[Mat::Main, Mat::Second, Mat::Dark]);
    let frame = b.pick(&[Mat::Dark, Mat::Metal]);
    let zb = -d / 2.0;
    let pivot = [zb + 2.0, seat_y - ct];
    // Rails and the seat base.
    let i = b.cuboid(
        "rail_r",
        frame,
        [w / 2.0 - 8.0, 0.0, -d / 2.0],
        [w / 2.0 - 5.0, 2.0, d / 2.0],
    );
    b.mirror_x(i, "rail_l");
    b.cuboid(
        "seat_base",
        frame,
        [-w / 2.0 + 5.0, 2.0, -d / 2.0 + 6.0],
        [w / 2.0 - 5.0, seat_y - ct, d / 2.0 - 6.0],
    );
    // The seat: a cushion between raised bolsters.
    let bw = b.r(6.0, 9.0);
    b.rounded(
        "seat_cushion",
        fabric,
        Axis::X,
        [-w / 2.0 + bw, seat_y - ct, zb + 2.0],
        [w / 2.0 - bw, seat_y, d / 2.0],
        0.45 * ct,
    );
    let lift = b.r(2.0, 5.0);
    let i = b.rounded(
        "seat_bolster_r",
        bolster,
        Axis::X,
        [w / 2.0 - bw, seat_y - ct, zb + 2.0],
        [w / 2.0, seat_y + lift, d / 2.0 - 1.0],
        0.45 * (ct + lift),
    );
    b.mirror_x(i, "seat_bolster_l");
    // The back, with bolsters, leaned.
    side_block(
        b,
        "backrest",
        fabric,
        [-w / 2.0 + bw, w / 2.0 - bw],
        [zb + 2.0, seat_y - ct],
        [zb + 2.0 + bt, seat_y + back_h],
        0.4 * bt,
        pivot,
        deg,
    );
    let i = side_block(
        b,
        "back_bolster_r",
        bolster,
        [w / 2.0 - bw, w / 2.0],
        [zb + 2.0, seat_y - ct],
        [zb + 2.0 + bt + lift, seat_y + back_h - 6.0],
        0.45 * bt,
        pivot,
        deg,
    );
    b.mirror_x(i, "back_bolster_l");
    // The headrest on two posts.
    let hy = seat_y + back_h + b.r(3.0, 7.0);
    let hh = b.r(15.0, 21.0);
    let hw = b.r(0.3, 0.4) * w;
    let i = side_block(
        b,
        "headrest_post_r",
        Mat::Metal,
        [0.35 * hw - 0.6, 0.35 * hw + 0.6],
        [zb + 2.0 + 0.4 * bt, seat_y + back_h - 3.0],
        [zb + 2.0 + 0.4 * bt + 1.2, hy + 2.0],
        0.0,
        pivot,
        deg,
    );
    b.mirror_x(i, "headrest_post_l");
    side_block(
        b,
        "headrest",
        fabric,
        [-hw, hw],
        [zb + 2.0, hy],
        [zb + 2.0 + bt, hy + hh],
        0.45 * bt,
        pivot,
        deg,
    );
    if b.chance(0.4) {
        // A contrasting centre stripe on the back.
        let sm = b.pick(&[Mat::Accent, Mat::Second, Mat::Light]);
        let sw = b.r(0.3, 0.55) * (w / 2.0 - bw);
        side_block(
            b,
            "back_stripe",
            sm,
            [-sw, sw],
            [zb + 2.0 + bt, seat_y + 4.0],
            [zb + 2.0 + bt + 0.4, seat_y + back_h - 4.0],
            0.0,
            pivot,
            deg,
        );
    }
    if b.chance(0.5) {
        // The recline lever on the side.
        b.cuboid(
            "lever",
            Mat::Dark,
            [w / 2.0 - 4.0, seat_y - ct - 1.0, zb + 2.0],
            [w / 2.0 - 2.5, seat_y - ct + 2.0, zb + 14.0],
        );
    }
}

#[cfg(test)]
pub(super) mod tests {
    use super::super::Category;

    /// Every object of `cats` over many seeds: within the part budget, finite, standing
    /// on the floor, about 100 units in its largest extent, and every part a solid of
    /// positive extent.
    pub(in crate::categories) fn check(cats: &[Category]) {
        for c in cats {
            let mut max_parts = 0;
            for seed in 0..300 {
                let o = c.object(seed);
                max_parts = max_parts.max(o.parts.len());
                assert!(
                    o.parts.len() <= 60,
                    "{c:?} #{seed}: {} parts",
                    o.parts.len()
                );
                let (lo, hi) = o.bounds();
                let ext = (0..3).map(|k| hi[k] - lo[k]).fold(0.0, f64::max);
                assert!(
                    ext.is_finite() && (35.0..=150.0).contains(&ext),
                    "{c:?} #{seed}: extent {ext}"
                );
                let low: Vec<_> = o
                    .parts
                    .iter()
                    .filter(|p| p.solid.bounds().0[1] < -1e-6)
                    .map(|p| p.name.clone())
                    .collect();
                assert!(
                    lo[1].abs() < 1.0,
                    "{c:?} #{seed}: lowest point {} ({low:?})",
                    lo[1]
                );
                for p in &o.parts {
                    let (a, b) = p.solid.bounds();
                    for k in 0..3 {
                        assert!(
                            a[k].is_finite() && b[k].is_finite() && b[k] - a[k] > 1e-6,
                            "{c:?} #{seed}: part {} is degenerate: {a:?} {b:?}",
                            p.name
                        );
                    }
                }
            }
            assert!(max_parts > 5, "{c:?}");
        }
    }

    #[test]
    fn seats_stay_within_budget_and_size() {
        check(super::CATEGORIES);
    }
}
