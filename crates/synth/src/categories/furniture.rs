//! Furniture: tables and desks, beds, and storage (bookshelves, cabinets, wardrobes).

use crate::object::{Builder, Face};
use clipflip_geom::Rgba;

use crate::palette::{mix, Mat, Theme};
use crate::solid::{Axis, Profile};

use super::seats::{bright, leg, legs4, side_block, splayed_leg, turned_rect, Leg};
use super::Category;

pub(super) const CATEGORIES: &[Category] = &[
    Category::new("table", "tables", Theme::Wood, table),
    Category::new("desk", "tables", Theme::Wood, desk),
    Category::new("bed", "beds", Theme::Fabric, bed),
    Category::new("bookshelf", "storage", Theme::Wood, bookshelf),
    Category::new("cabinet", "storage", Theme::Wood, cabinet),
    Category::new("wardrobe", "storage", Theme::Wood, wardrobe),
];

// ---------------------------------------------------------------------------------------
// Fronts: doors, drawers and their handles, shared with the bathroom vanity.

/// How a door or a drawer is opened.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Handle {
    Knob,
    /// A horizontal bar.
    Bar,
    /// A vertical bar (doors).
    Post,
    /// A dark finger slot.
    Slot,
    /// Push to open: nothing drawn.
    None,
}

/// A colour for doors and drawer fronts that stands out from a carcass of `Mat::Main`:
/// a lighter or darker tone of it, the second colour, white, grey or dark wood.
pub(super) fn front_mat(b: &mut Builder) -> Mat {
    let main = b.palette_mut().main;
    match b.int(0, 7) {
        0 | 1 => Mat::Fixed(mix(main, Rgba::WHITE, b.r(0.15, 0.3))),
        2 | 3 => Mat::Fixed(main.scaled(b.r(0.72, 0.85))),
        4 => Mat::Second,
        5 => Mat::White,
        6 => Mat::Light,
        _ => Mat::WoodDark,
    }
}

pub(super) fn handle_kind(b: &mut Builder) -> Handle {
    b.pick(&[
        Handle::Knob,
        Handle::Knob,
        Handle::Bar,
        Handle::Bar,
        Handle::Post,
        Handle::Slot,
        Handle::None,
    ])
}

/// A handle of `kind` centred at face coordinates `c` on the front of part `i`.
pub(super) fn handle(
    b: &mut Builder,
    name: &str,
    mat: Mat,
    i: usize,
    kind: Handle,
    c: [f64; 2],
    size: f64,
) {
    match kind {
        Handle::Knob => {
            b.knob(name, mat, i, Face::Front, c, 0.9 * size, 0.9 * size);
        }
        Handle::Bar => {
            let l = 3.5 * size;
            b.panel(
                name,
                mat,
                i,
                Face::Front,
                [c[0] - l, c[1] - 0.4 * size, c[0] + l, c[1] + 0.4 * size],
                0.4 * size,
                0.8 * size,
            );
        }
        Handle::Post => {
            let l = 3.5 * size;
            b.panel(
                name,
                mat,
                i,
                Face::Front,
                [c[0] - 0.4 * size, c[1] - l, c[0] + 0.4 * size, c[1] + l],
                0.4 * size,
                0.8 * size,
            );
        }
        Handle::Slot => {
            let l = 3.0 * size;
            b.panel(
                name,
                Mat::Dark,
                i,
                Face::Front,
                [c[0] - l, c[1] - 0.35 * size, c[0] + l, c[1] + 0.35 * size],
                0.3 * size,
                0.2,
            );
        }
        Handle::None => {}
    }
}

/// A drawer front on the front face of `carcass`: the rectangle `[x0, y0, x1, y1]`, its
/// handle in the middle (bars for the posts of doors). Returns the front's index.
#[allow(clippy::too_many_arguments)]
pub(super) fn drawer(
    b: &mut Builder,
    carcass: usize,
    mat: Mat,
    rect: [f64; 4],
    kind: Handle,
    handle_mat: Mat,
    size: f64,
) -> usize {
    let f = b.panel("drawer", mat, carcass, Face::Front, rect, 0.4, 0.7);
    let kind = if kind == Handle::Post {
        Handle::Bar
    } else {
        kind
    };
    let c = [0.5 * (rect[0] + rect[2]), 0.5 * (rect[1] + rect[3])];
    let w = rect[2] - rect[0];
    if kind == Handle::Knob && w > 45.0 {
        // Two knobs on a wide drawer.
        handle(
            b,
            "knob",
            handle_mat,
            f,
            kind,
            [c[0] - 0.25 * w, c[1]],
            size,
        );
        handle(
            b,
            "knob",
            handle_mat,
            f,
            kind,
            [c[0] + 0.25 * w, c[1]],
            size,
        );
    } else {
        handle(b, "handle", handle_mat, f, kind, c, size);
    }
    f
}

/// A door on the front face of `carcass`, hinged on the side away from `opening` (−1:
/// opens at its left edge, +1 at its right), maybe with a raised inner panel or glass.
#[allow(clippy::too_many_arguments)]
pub(super) fn door(
    b: &mut Builder,
    carcass: usize,
    mat: Mat,
    rect: [f64; 4],
    opening: f64,
    kind: Handle,
    handle_mat: Mat,
    inner: Option<Mat>,
    size: f64,
) -> usize {
    let f = b.panel("door", mat, carcass, Face::Front, rect, 0.3, 0.7);
    let (w, h) = (rect[2] - rect[0], rect[3] - rect[1]);
    let mut face = f;
    if let Some(m) = inner {
        let inset = (0.14 * w.min(h)).clamp(1.5, 5.0);
        face = b.panel(
            "door_panel",
            m,
            f,
            Face::Front,
            [
                rect[0] + inset,
                rect[1] + inset,
                rect[2] - inset,
                rect[3] - inset,
            ],
            0.5,
            0.4,
        );
    }
    let kind = if kind == Handle::Bar && h > w {
        Handle::Post
    } else {
        kind
    };
    let edge = if opening > 0.0 { rect[2] } else { rect[0] };
    let off = (0.12 * w).clamp(2.0, 5.0);
    let hy = if h > 60.0 {
        rect[1] + 0.45 * h
    } else {
        rect[1] + 0.5 * h
    };
    let c = [edge - opening * off, hy];
    handle(b, "handle", handle_mat, face, kind, c, size);
    f
}

// ---------------------------------------------------------------------------------------
// Tables.

/// A table: a rectangular dining table, a round table on a pedestal or legs, a low coffee
/// table, or a table on slab ends.
fn table(b: &mut Builder) {
    match b.int(0, 3) {
        0 => dining_table(b),
        1 => round_table(b),
        2 => coffee_table(b),
        _ => slab_table(b),
    }
}

/// A tablecloth hanging over a rectangular top.
fn cloth(b: &mut Builder, w: f64, d: f64, top: f64, drop: f64) {
    let m = b.pick(&[Mat::Accent, Mat::Accent, Mat::White, Mat::Second]);
    b.cuboid(
        "tablecloth",
        m,
        [-w / 2.0 - 0.6, top - drop, -d / 2.0 - 0.6],
        [w / 2.0 + 0.6, top + 0.4, d / 2.0 + 0.6],
    );
}

/// Things on a table top (no screens): a vase with flowers, a fruit bowl, a plate, a
/// candle.
fn table_things(b: &mut Builder, top: f64, zmax: f64) {
    if b.chance(0.2) {
        let r = b.r(3.0, 5.0);
        let h = b.r(8.0, 14.0);
        let m = b.pick(&[
            Mat::Accent,
            Mat::Fixed(Rgba::rgb(0xC1, 0x69, 0x4F)),
            Mat::Fixed(Rgba::rgb(0x55, 0xAC, 0xEE)),
        ]);
        let z = b.r(-0.3, 0.3) * zmax;
        b.cone("vase", m, Axis::Y, [0.0, z], 0.8 * r, r, top, top + h);
        let fm = bright(b);
        b.ellipsoid(
            "flowers",
            fm,
            [0.0, top + h + 2.0, z],
            [1.4 * r, 3.0, 1.4 * r],
        );
    } else if b.chance(0.2) {
        let r = b.r(6.0, 10.0);
        let m = b.pick(&[Mat::White, Mat::Accent, Mat::Light]);
        b.cone(
            "bowl",
            m,
            Axis::Y,
            [0.0, 0.0],
            0.5 * r,
            r,
            top,
            top + 0.45 * r,
        );
        let fm = b.pick(&[
            Mat::Fixed(Rgba::rgb(0xDD, 0x2E, 0x44)),
            Mat::Fixed(Rgba::rgb(0xFF, 0xCC, 0x4D)),
            Mat::Fixed(Rgba::rgb(0x77, 0xB2, 0x55)),
        ]);
        b.ellipsoid(
            "fruit",
            fm,
            [0.0, top + 0.45 * r + 1.5, 0.0],
            [0.65 * r, 2.5, 0.65 * r],
        );
    }
}

fn dining_table(b: &mut Builder) {
    let w = b.r(85.0, 100.0);
    let d = w * b.r(0.5, 0.72);
    let h = w * b.r(0.45, 0.62);
    let t = b.r(2.5, 5.0);
    let top_mat = b.pick(&[Mat::Main, Mat::Wood, Mat::Main, Mat::WoodDark]);
    let leg_mat = b.pick(&[Mat::Main, Mat::WoodDark, Mat::Second, Mat::Dark, Mat::Metal]);
    let over = b.r(0.0, 7.0);
    let r = b.r(0.0, 4.0);
    b.rounded(
        "top",
        top_mat,
        Axis::Y,
        [-w / 2.0, h - t, -d / 2.0],
        [w / 2.0, h, d / 2.0],
        r,
    );
    let s = b.r(3.0, 6.5);
    let xl = w / 2.0 - over - s / 2.0;
    let zl = d / 2.0 - over.min(0.15 * d) - s / 2.0;
    let top = h - t;
    if b.chance(0.2) {
        // Legs splayed sideways.
        let spread = b.r(2.0, 6.0);
        for (sz, side) in [(1.0, "f"), (-1.0, "b")] {
            let i = splayed_leg(
                b,
                &format!("leg_{side}r"),
                leg_mat,
                xl - spread,
                xl,
                sz * zl,
                s,
                top,
            );
            b.mirror_x(i, &format!("leg_{side}l"));
        }
    } else {
        let kind = b.pick(&[
            Leg::Square,
            Leg::Square,
            Leg::Round,
            Leg::Tapered,
            Leg::Cone,
        ]);
        legs4(b, leg_mat, kind, xl, zl, s, 0.0, top);
    }
    if b.chance(0.7) {
        // The apron under the top.
        let ah = b.r(4.0, 9.0);
        let at = 1.5;
        b.cuboid(
            "apron_front",
            leg_mat,
            [-xl, top - ah, zl - at],
            [xl, top, zl],
        );
        b.cuboid(
            "apron_back",
            leg_mat,
            [-xl, top - ah, -zl],
            [xl, top, -zl + at],
        );
        let i = b.cuboid("apron_r", leg_mat, [xl - at, top - ah, -zl], [xl, top, zl]);
        b.mirror_x(i, "apron_l");
    }
    if b.chance(0.3) {
        // An H stretcher.
        let sy = b.r(8.0, 16.0);
        let i = b.cuboid(
            "stretcher_r",
            leg_mat,
            [xl - 1.0, sy, -zl],
            [xl + 1.0, sy + 2.5, zl],
        );
        b.mirror_x(i, "stretcher_l");
        b.cuboid("stretcher", leg_mat, [-xl, sy, -1.0], [xl, sy + 2.5, 1.0]);
    }
    if b.chance(0.15) {
        let drop = b.r(6.0, 0.5 * h);
        cloth(b, w, d, h, drop);
        table_things(b, h + 0.4, d / 2.0);
    } else {
        table_things(b, h, d / 2.0);
    }
}

fn round_table(b: &mut Builder) {
    let dm = b.r(80.0, 100.0);
    let rad = dm / 2.0;
    let h = dm * b.r(0.6, 0.8);
    let t = b.r(2.5, 5.0);
    let oval = b.chance(0.25);
    let rz = if oval { rad * b.r(0.6, 0.8) } else { rad };
    let top_mat = b.pick(&[Mat::Main, Mat::Wood, Mat::Main, Mat::Glass, Mat::Second]);
    let leg_mat = b.pick(&[Mat::Main, Mat::WoodDark, Mat::Second, Mat::Dark, Mat::Metal]);
    b.elliptic_cylinder(
        "top",
        top_mat,
        Axis::Y,
        [0.0, h - t / 2.0, 0.0],
        [rad, rz],
        t,
    );
    let top = h - t;
    let cloth_on = b.chance(0.2);
    if b.chance(0.55) {
        // A pedestal: a column on a disc or on a cross of feet.
        let cr = b.r(3.0, 7.0);
        let taper = b.chance(0.5);
        let base_t = b.r(2.0, 4.0);
        if taper {
            b.cone(
                "column",
                leg_mat,
                Axis::Y,
                [0.0, 0.0],
                1.4 * cr,
                0.8 * cr,
                base_t,
                top,
            );
        } else {
            b.cylinder(
                "column",
                leg_mat,
                Axis::Y,
                [0.0, 0.5 * (base_t + top), 0.0],
                cr,
                top - base_t,
            );
        }
        if b.chance(0.5) {
            let br = b.r(0.55, 0.8) * rz;
            b.cone(
                "base",
                leg_mat,
                Axis::Y,
                [0.0, 0.0],
                br,
                0.6 * br,
                0.0,
                base_t,
            );
        } else {
            let fl = b.r(0.55, 0.8) * rz;
            let fw = b.r(3.0, 6.0);
            b.cuboid(
                "foot_x",
                leg_mat,
                [-fl, 0.0, -fw / 2.0],
                [fl, base_t + 1.0, fw / 2.0],
            );
            b.cuboid(
                "foot_z",
                leg_mat,
                [-fw / 2.0, 0.0, -fl],
                [fw / 2.0, base_t + 1.0, fl],
            );
        }
        if b.chance(0.5) {
            b.cylinder(
                "top_support",
                leg_mat,
                Axis::Y,
                [0.0, top - 1.5, 0.0],
                (cr * 2.5).max(8.0),
                3.0,
            );
        }
    } else {
        // Three or four legs under an apron ring.
        let s = b.r(3.0, 5.5);
        let kind = b.pick(&[Leg::Round, Leg::Cone, Leg::Square, Leg::Tapered]);
        let lr = b.r(0.55, 0.75);
        if b.chance(0.35) {
            leg(b, "leg_f", leg_mat, kind, 0.0, lr * rz, s, 0.0, top);
            let i = leg(
                b,
                "leg_br",
                leg_mat,
                kind,
                0.87 * lr * rad,
                -0.5 * lr * rz,
                s,
                0.0,
                top,
            );
            b.mirror_x(i, "leg_bl");
        } else {
            let c = std::f64::consts::FRAC_1_SQRT_2;
            legs4(b, leg_mat, kind, c * lr * rad, c * lr * rz, s, 0.0, top);
        }
        if b.chance(0.6) {
            let ah = b.r(3.0, 7.0);
            let ar = lr * rad + s / 2.0;
            let arz = lr * rz + s / 2.0;
            b.solid(
                "apron",
                leg_mat,
                crate::solid::Solid::Prism {
                    axis: Axis::Y,
                    profile: Profile::holed(
                        Profile::Ellipse {
                            c: [0.0, 0.0],
                            rx: ar,
                            ry: arz,
                        },
                        Profile::Ellipse {
                            c: [0.0, 0.0],
                            rx: ar - 1.5,
                            ry: arz - 1.5,
                        },
                    ),
                    lo: top - ah,
                    hi: top,
                    taper: 1.0,
                },
            );
        }
    }
    if cloth_on {
        let drop = b.r(8.0, 0.6 * h);
        let m = b.pick(&[Mat::Accent, Mat::Accent, Mat::White, Mat::Second]);
        b.elliptic_cylinder(
            "tablecloth",
            m,
            Axis::Y,
            [0.0, h + 0.2 - drop / 2.0, 0.0],
            [rad + 0.8, rz + 0.8],
            drop + 0.4,
        );
        table_things(b, h + 0.4, 0.5 * rz);
    } else {
        table_things(b, h, 0.5 * rz);
    }
}

fn coffee_table(b: &mut Builder) {
    let w = b.r(85.0, 100.0);
    let d = w * b.r(0.45, 0.65);
    let h = w * b.r(0.3, 0.45);
    let t = b.r(3.0, 6.0);
    let glass = b.chance(0.25);
    let top_mat = if glass {
        Mat::Glass
    } else {
        b.pick(&[Mat::Main, Mat::Wood, Mat::Main, Mat::WoodDark, Mat::Dark])
    };
    let leg_mat = b.pick(&[Mat::Main, Mat::WoodDark, Mat::Second, Mat::Dark, Mat::Metal]);
    let oval = b.chance(0.3);
    let top = h - t;
    if oval {
        b.elliptic_cylinder(
            "top",
            top_mat,
            Axis::Y,
            [0.0, h - t / 2.0, 0.0],
            [w / 2.0, d / 2.0],
            t,
        )
    } else {
        let r = b.r(0.0, 6.0);
        b.rounded(
            "top",
            top_mat,
            Axis::Y,
            [-w / 2.0, h - t, -d / 2.0],
            [w / 2.0, h, d / 2.0],
            r,
        )
    };
    let s = b.r(3.0, 6.0);
    let (xl, zl) = if oval {
        (0.55 * w / 2.0, 0.55 * d / 2.0)
    } else {
        (w / 2.0 - s / 2.0 - 3.0, d / 2.0 - s / 2.0 - 3.0)
    };
    let kind = b.pick(&[Leg::Square, Leg::Round, Leg::Tapered, Leg::Cone]);
    if !oval && b.chance(0.3) {
        // A box body with a drawer instead of legs.
        let body = b.cuboid(
            "body",
            leg_mat,
            [-w / 2.0 + 4.0, 0.0, -d / 2.0 + 4.0],
            [w / 2.0 - 4.0, top, d / 2.0 - 4.0],
        );
        let hk = handle_kind(b);
        let dh = 0.45 * top;
        drawer(
            b,
            body,
            Mat::Second,
            [-w / 2.0 + 8.0, top - dh - 1.5, w / 2.0 - 8.0, top - 1.5],
            hk,
            Mat::Metal,
            1.2,
        );
        return;
    }
    legs4(b, leg_mat, kind, xl, zl, s, 0.0, top);
    if b.chance(0.5) {
        let sy = b.r(4.0, 0.4 * top);
        let sm = if glass { Mat::Glass } else { top_mat };
        if oval {
            b.elliptic_cylinder(
                "shelf",
                sm,
                Axis::Y,
                [0.0, sy + 1.0, 0.0],
                [xl + s, zl + s],
                2.0,
            );
        } else {
            b.cuboid(
                "shelf",
                sm,
                [-xl - s / 2.0, sy, -zl - s / 2.0],
                [xl + s / 2.0, sy + 2.0, zl + s / 2.0],
            );
        }
    }
    if b.chance(0.3) {
        // Magazines or a book on the top.
        let bm = bright(b);
        let (bw, bd) = (b.r(10.0, 16.0), b.r(8.0, 12.0));
        let x = b.r(-0.3, 0.3) * w;
        b.cuboid(
            "book",
            bm,
            [x - bw / 2.0, h, -bd / 2.0],
            [x + bw / 2.0, h + 1.5, bd / 2.0],
        );
    }
}

fn slab_table(b: &mut Builder) {
    let w = b.r(85.0, 100.0);
    let d = w * b.r(0.45, 0.65);
    let h = w * b.r(0.45, 0.62);
    let t = b.r(3.0, 6.0);
    let top_mat = b.pick(&[Mat::Main, Mat::Wood, Mat::Main]);
    let leg_mat = b.pick(&[Mat::Main, Mat::WoodDark, Mat::Second, Mat::Dark]);
    b.cuboid(
        "top",
        top_mat,
        [-w / 2.0, h - t, -d / 2.0],
        [w / 2.0, h, d / 2.0],
    );
    let top = h - t;
    let st = b.r(3.0, 6.0);
    let x = w / 2.0 - b.r(4.0, 12.0);
    let style = b.int(0, 2);
    let i = match style {
        // A trestle: a post on a foot, under a cleat.
        0 => {
            let foot = b.r(0.7, 0.9) * d / 2.0;
            let pw = b.r(4.0, 8.0);
            let fh = b.r(3.0, 6.0);
            b.prism(
                "end_r",
                leg_mat,
                Axis::X,
                vec![
                    [-foot, 0.0],
                    [foot, 0.0],
                    [foot, fh * 0.6],
                    [pw / 2.0, fh],
                    [pw / 2.0, top - fh],
                    [foot, top - fh * 0.6],
                    [foot, top],
                    [-foot, top],
                    [-foot, top - fh * 0.6],
                    [-pw / 2.0, top - fh],
                    [-pw / 2.0, fh],
                    [-foot, fh * 0.6],
                ],
                x - st,
                x,
            )
        }
        // A tapered slab, wider at the floor.
        1 => {
            let z1 = d / 2.0 - 2.0;
            let z0 = b.r(0.6, 0.9) * z1;
            b.prism(
                "end_r",
                leg_mat,
                Axis::X,
                vec![[-z1, 0.0], [z1, 0.0], [z0, top], [-z0, top]],
                x - st,
                x,
            )
        }
        // A full slab.
        _ => b.cuboid(
            "end_r",
            leg_mat,
            [x - st, 0.0, -d / 2.0 + 2.0],
            [x, top, d / 2.0 - 2.0],
        ),
    };
    b.mirror_x(i, "end_l");
    let sy = b.r(0.25, 0.55) * top;
    b.cuboid(
        "stretcher",
        leg_mat,
        [-x, sy, -2.0],
        [x, sy + (0.08 * h).max(4.0), 2.0],
    );
    table_things(b, h, d / 2.0);
}

// ---------------------------------------------------------------------------------------
// Desks.

/// A pedestal of drawers from the floor to the top, between `x0` and `x1`.
#[allow(clippy::too_many_arguments)]
fn pedestal(
    b: &mut Builder,
    name: &str,
    mat: Mat,
    front: Mat,
    x0: f64,
    x1: f64,
    top: f64,
    d: f64,
    n: usize,
    hk: Handle,
    hm: Mat,
) {
    let base = b.r(0.0, 3.0);
    let p = b.cuboid(
        name,
        mat,
        [x0, 0.0, -d / 2.0 + 1.0],
        [x1, top, d / 2.0 - 1.0],
    );
    let gap = 1.0;
    let avail = top - base - gap;
    let hs = avail / n as f64;
    for k in 0..n {
        let y0 = base + gap + k as f64 * hs;
        drawer(
            b,
            p,
            front,
            [x0 + 1.0, y0, x1 - 1.0, y0 + hs - gap],
            hk,
            hm,
            1.0,
        );
    }
}

/// A desk: drawer pedestals (one or two), legs, or panel ends, maybe a modesty panel and
/// a hutch, and a few things on the top (never a screen).
fn desk(b: &mut Builder) {
    let w = b.r(88.0, 100.0);
    let d = w * b.r(0.45, 0.6);
    let h = w * b.r(0.58, 0.7);
    let t = b.r(2.5, 4.5);
    let wood = Mat::Main;
    let front = front_mat(b);
    let frame = b.pick(&[Mat::Main, Mat::WoodDark, Mat::Dark, Mat::Metal]);
    let hk = handle_kind(b);
    let hm = b.pick(&[Mat::Metal, Mat::Dark, Mat::Light]);
    let top_y = h - t;
    b.cuboid(
        "top",
        wood,
        [-w / 2.0, top_y, -d / 2.0],
        [w / 2.0, h, d / 2.0],
    );
    let pw = b.r(0.26, 0.36) * w;
    match b.int(0, 3) {
        0 => {
            // One pedestal, legs or a panel on the other side.
            let side = if b.chance(0.5) { 1.0 } else { -1.0 };
            let (x0, x1) = if side > 0.0 {
                (w / 2.0 - 1.0 - pw, w / 2.0 - 1.0)
            } else {
                (-w / 2.0 + 1.0, -w / 2.0 + 1.0 + pw)
            };
            let n = b.int(2, 4);
            pedestal(b, "pedestal", wood, front, x0, x1, top_y, d, n, hk, hm);
            let xo = -side * (w / 2.0 - 3.0);
            if b.chance(0.5) {
                let s = b.r(3.0, 5.0);
                let kind = b.pick(&[Leg::Square, Leg::Round, Leg::Tapered]);
                leg(b, "leg_f", frame, kind, xo, d / 2.0 - 3.0, s, 0.0, top_y);
                leg(b, "leg_b", frame, kind, xo, -d / 2.0 + 3.0, s, 0.0, top_y);
            } else {
                b.cuboid(
                    "side_panel",
                    wood,
                    [xo - 1.5, 0.0, -d / 2.0 + 1.0],
                    [xo + 1.5, top_y, d / 2.0 - 1.0],
                );
            }
        }
        1 => {
            // Two pedestals and a centre drawer.
            let n = b.int(2, 4);
            pedestal(
                b,
                "pedestal_r",
                wood,
                front,
                w / 2.0 - 1.0 - pw,
                w / 2.0 - 1.0,
                top_y,
                d,
                n,
                hk,
                hm,
            );
            pedestal(
                b,
                "pedestal_l",
                wood,
                front,
                -w / 2.0 + 1.0,
                -w / 2.0 + 1.0 + pw,
                top_y,
                d,
                n,
                hk,
                hm,
            );
            let xi = w / 2.0 - 1.0 - pw;
            let dh = b.r(6.0, 9.0);
            let c = b.cuboid(
                "centre_box",
                wood,
                [-xi, top_y - dh, -d / 2.0 + 1.0],
                [xi, top_y, d / 2.0 - 1.0],
            );
            drawer(
                b,
                c,
                front,
                [-xi + 4.0, top_y - dh + 1.0, xi - 4.0, top_y - 1.0],
                hk,
                hm,
                1.0,
            );
        }
        2 => {
            // A writing desk on legs with drawers in the apron.
            let s = b.r(3.0, 5.0);
            let kind = b.pick(&[Leg::Square, Leg::Round, Leg::Tapered, Leg::Cone]);
            let xl = w / 2.0 - s / 2.0 - 1.0;
            let zl = d / 2.0 - s / 2.0 - 1.0;
            legs4(b, frame, kind, xl, zl, s, 0.0, top_y);
            let ah = b.r(7.0, 11.0);
            let ap = b.cuboid("apron", frame, [-xl, top_y - ah, -zl], [xl, top_y, zl]);
            let n = b.int(1, 3);
            let span = 2.0 * xl - s - 2.0;
            let dw = span / n as f64;
            for k in 0..n {
                let x0 = -xl + s / 2.0 + 1.0 + k as f64 * dw;
                drawer(
                    b,
                    ap,
                    front,
                    [x0 + 0.6, top_y - ah + 1.2, x0 + dw - 0.6, top_y - 1.2],
                    hk,
                    hm,
                    1.0,
                );
            }
        }
        _ => {
            // Panel ends and a modesty panel, maybe a small drawer unit.
            let st = b.r(2.0, 4.0);
            let i = b.cuboid(
                "side_r",
                frame,
                [w / 2.0 - st, 0.0, -d / 2.0],
                [w / 2.0, top_y, d / 2.0],
            );
            b.mirror_x(i, "side_l");
            let mh = b.r(0.35, 0.6) * top_y;
            b.cuboid(
                "modesty_panel",
                frame,
                [-w / 2.0 + st, top_y - mh, -d / 2.0 + 2.0],
                [w / 2.0 - st, top_y, -d / 2.0 + 3.5],
            );
            if b.chance(0.6) {
                let ux1 = w / 2.0 - st;
                let ux0 = ux1 - pw;
                let uh = b.r(0.4, 0.8) * top_y;
                let u = b.cuboid(
                    "drawer_unit",
                    wood,
                    [ux0, top_y - uh, -d / 2.0 + 3.5],
                    [ux1, top_y, d / 2.0 - 2.0],
                );
                let n = b.int(1, 3);
                let hs = (uh - 1.0) / n as f64;
                for k in 0..n {
                    let y0 = top_y - uh + 1.0 + k as f64 * hs;
                    drawer(
                        b,
                        u,
                        front,
                        [ux0 + 1.0, y0, ux1 - 1.0, y0 + hs - 1.0],
                        hk,
                        hm,
                        1.0,
                    );
                }
            }
        }
    }
    // A hutch: shelves on the back of the top.
    if b.chance(0.2) {
        let hh = b.r(20.0, 32.0);
        let hd = b.r(0.25, 0.4) * d;
        let z0 = -d / 2.0;
        let z1 = z0 + hd;
        b.cuboid(
            "hutch_back",
            wood,
            [-w / 2.0, h, z0],
            [w / 2.0, h + hh, z0 + 1.0],
        );
        let i = b.cuboid(
            "hutch_side_r",
            wood,
            [w / 2.0 - 2.0, h, z0],
            [w / 2.0, h + hh, z1],
        );
        b.mirror_x(i, "hutch_side_l");
        b.cuboid(
            "hutch_top",
            wood,
            [-w / 2.0, h + hh, z0],
            [w / 2.0, h + hh + 2.0, z1],
        );
        b.cuboid(
            "hutch_shelf",
            wood,
            [-w / 2.0 + 2.0, h + 0.5 * hh, z0],
            [w / 2.0 - 2.0, h + 0.5 * hh + 1.5, z1],
        );
    }
    desk_things(b, w, d, h);
}

/// A lamp, a pen cup, books or papers on a desk top.
fn desk_things(b: &mut Builder, w: f64, d: f64, h: f64) {
    if b.chance(0.35) {
        // A desk lamp: a base, an arm, a shade.
        let side = if b.chance(0.5) { 1.0 } else { -1.0 };
        let x = side * b.r(0.3, 0.4) * w;
        let z = -0.25 * d;
        let lm = b.pick(&[Mat::Accent, Mat::Dark, Mat::Metal, Mat::Second]);
        let ah = b.r(18.0, 28.0);
        b.cylinder("lamp_base", lm, Axis::Y, [x, h + 0.8, z], 5.0, 1.6);
        b.cuboid(
            "lamp_arm",
            lm,
            [x - 0.8, h + 1.6, z - 0.8],
            [x + 0.8, h + ah, z + 0.8],
        );
        let reach = b.r(6.0, 12.0);
        b.cuboid(
            "lamp_reach",
            lm,
            [x - 0.8, h + ah - 1.6, z - 0.8],
            [x + 0.8, h + ah, z + reach],
        );
        b.cone(
            "lamp_shade",
            lm,
            Axis::Y,
            [x, z + reach],
            5.5,
            2.0,
            h + ah - 7.0,
            h + ah - 0.5,
        );
    }
    if b.chance(0.35) {
        let x = b.r(-0.35, 0.35) * w;
        let z = b.r(-0.2, 0.1) * d;
        let m = b.pick(&[Mat::Accent, Mat::Dark, Mat::Metal]);
        b.cylinder("pen_cup", m, Axis::Y, [x, h + 4.0, z], 2.5, 8.0);
        for (k, dx) in [-0.8, 0.9].iter().enumerate() {
            let pm = bright(b);
            b.cylinder(
                &format!("pen_{k}"),
                pm,
                Axis::Y,
                [x + dx, h + 9.5, z + 0.3 * dx],
                0.35,
                3.0,
            );
        }
    }
    if b.chance(0.35) {
        let n = b.int(1, 3);
        let x = b.r(-0.3, 0.3) * w;
        let mut y = h;
        for k in 0..n {
            let bw = b.r(12.0, 18.0);
            let bd = b.r(9.0, 13.0);
            let bt = b.r(1.5, 3.0);
            let dx = b.r(-1.5, 1.5);
            let bm = bright(b);
            b.cuboid(
                &format!("book_{k}"),
                bm,
                [x + dx - bw / 2.0, y, -bd / 2.0],
                [x + dx + bw / 2.0, y + bt, bd / 2.0],
            );
            y += bt;
        }
    } else if b.chance(0.3) {
        let x = b.r(-0.2, 0.2) * w;
        b.cuboid(
            "paper",
            Mat::White,
            [x - 7.0, h, 0.05 * d - 5.0],
            [x + 7.0, h + 0.3, 0.05 * d + 5.0],
        );
    }
}

// ---------------------------------------------------------------------------------------
// Beds.

/// A bed: a frame on legs or a platform, a mattress, pillows, a blanket with a turned-down
/// sheet, a headboard (panel, arched, slatted or padded), an optional footboard.
fn bed(b: &mut Builder) {
    let l = b.r(90.0, 100.0);
    let double = b.chance(0.55);
    let w = l * if double {
        b.r(0.7, 0.9)
    } else {
        b.r(0.45, 0.6)
    };
    let frame = b.pick(&[Mat::Wood, Mat::WoodDark, Mat::Wood, Mat::Second, Mat::Metal]);
    let platform = b.chance(0.3);
    let leg_h = if platform { 0.0 } else { b.r(4.0, 12.0) };
    let rail = b.r(6.0, 11.0);
    let head_t = b.r(2.5, 5.0);
    let foot = b.chance(0.55);
    let foot_t = if foot { b.r(2.5, 4.5) } else { 0.0 };
    let z_head = -l / 2.0;
    let z_foot = l / 2.0;
    let rail_y0 = if platform { 0.0 } else { leg_h };
    let rail_y1 = leg_h + rail;
    let rail_z0 = z_head + head_t;
    let rail_z1 = z_foot - foot_t;
    b.cuboid(
        "frame",
        frame,
        [-w / 2.0, rail_y0, rail_z0],
        [w / 2.0, rail_y1, rail_z1],
    );
    let mt = b.r(7.0, 13.0);
    let mat_y0 = rail_y1 - 1.5;
    let mat_y1 = mat_y0 + mt;
    let mattress_m = b.pick(&[
        Mat::Fixed(Rgba::rgb(0xCC, 0xD6, 0xDD)),
        Mat::Fixed(Rgba::rgb(0xBD, 0xC7, 0xCE)),
        Mat::Fixed(Rgba::rgb(0xD0, 0xCF, 0xCE)),
        Mat::Fixed(Rgba::rgb(0xBB, 0xDD, 0xF5)),
    ]);
    b.rounded(
        "mattress",
        mattress_m,
        Axis::X,
        [-w / 2.0 + 1.0, mat_y0, rail_z0 + 0.5],
        [w / 2.0 - 1.0, mat_y1, rail_z1 - 0.5],
        (0.25 * mt).max(1.5),
    );
    // Legs, unless the headboard's posts or the platform stand on the floor.
    let style = b.int(0, 3);
    if !platform {
        let s = b.r(3.0, 5.0);
        let kind = b.pick(&[Leg::Square, Leg::Round, Leg::Cone, Leg::Tapered]);
        let xl = w / 2.0 - s / 2.0 - 0.5;
        if !foot {
            let i = leg(
                b,
                "leg_fr",
                frame,
                kind,
                xl,
                rail_z1 - s / 2.0 - 0.5,
                s,
                0.0,
                leg_h,
            );
            b.mirror_x(i, "leg_fl");
        }
        if style != 2 {
            let i = leg(
                b,
                "leg_br",
                frame,
                kind,
                xl,
                rail_z0 + s / 2.0 + 0.5,
                s,
                0.0,
                leg_h,
            );
            b.mirror_x(i, "leg_bl");
        }
    }
    // The headboard.
    let head_h = mat_y1 + b.r(18.0, 36.0);
    let hm = if style == 3 {
        b.pick(&[Mat::Main, Mat::Second, Mat::Light])
    } else {
        frame
    };
    board(
        b,
        "head",
        style,
        hm,
        frame,
        w,
        head_h,
        z_head,
        z_head + head_t,
        platform,
        leg_h,
    );
    if foot {
        let foot_h = if b.chance(0.5) {
            mat_y1 + b.r(3.0, 12.0)
        } else {
            mat_y1 - b.r(0.0, 4.0)
        };
        let fs = if style == 3 { 0 } else { style };
        board(
            b,
            "foot",
            fs,
            frame,
            frame,
            w,
            foot_h,
            z_foot - foot_t,
            z_foot,
            platform,
            leg_h,
        );
    }
    // The blanket over the lower part of the mattress, with a turned-down sheet.
    let bz0 = rail_z0 + b.r(0.25, 0.42) * l;
    let drape = b.r(0.4, 0.95) * (mat_y1 - rail_y0);
    let bz1 = if foot { rail_z1 - 0.3 } else { rail_z1 + 0.8 };
    let blanket_t = b.r(1.0, 2.5);
    let blanket = b.rounded(
        "blanket",
        Mat::Main,
        Axis::X,
        [-w / 2.0 - 0.8, mat_y1 - drape, bz0],
        [w / 2.0 + 0.8, mat_y1 + blanket_t, bz1],
        1.5,
    );
    if b.chance(0.6) {
        let fold = b.r(3.0, 7.0);
        let sm = b.pick(&[Mat::White, Mat::Light, Mat::Second]);
        b.rounded(
            "sheet_fold",
            sm,
            Axis::X,
            [-w / 2.0 - 1.0, mat_y1 - drape + 0.5, bz0 - 0.2],
            [w / 2.0 + 1.0, mat_y1 + blanket_t + 0.4, bz0 + fold],
            1.0,
        );
    }
    if b.chance(0.3) {
        // A stripe or a band across the blanket.
        let sz = b.r(0.3, 0.7) * (bz1 - bz0) + bz0;
        let sw = b.r(2.0, 5.0);
        let sm = b.pick(&[Mat::Second, Mat::Accent, Mat::White]);
        b.panel(
            "blanket_band",
            sm,
            blanket,
            Face::Top,
            [-w / 2.0 - 0.8, sz, w / 2.0 + 0.8, sz + sw],
            0.0,
            0.3,
        );
    }
    // Pillows against the headboard.
    let n = if double { 2 } else { 1 };
    let pw = if double {
        (w - 6.0) / 2.0 - 1.0
    } else {
        w - b.r(6.0, 14.0)
    };
    let pl = b.r(11.0, 16.0);
    let ph = b.r(4.5, 8.0);
    let pm = b.pick(&[Mat::White, Mat::White, Mat::Light, Mat::Second, Mat::Accent]);
    let deg = if b.chance(0.5) { b.r(5.0, 15.0) } else { 0.0 };
    let z0 = rail_z0 + 1.5;
    for k in 0..n {
        let xc = if n == 1 {
            0.0
        } else {
            (k as f64 - 0.5) * (pw + 2.0)
        };
        side_block(
            b,
            "pillow",
            pm,
            [xc - pw / 2.0, xc + pw / 2.0],
            [z0, mat_y1 - 0.5],
            [z0 + pl, mat_y1 + ph],
            0.45 * ph,
            [z0, mat_y1],
            deg,
        );
    }
    if b.chance(0.25) {
        // A cushion or a teddy-free throw pillow in front of them.
        let s = b.r(7.0, 10.0);
        let yc = mat_y1 + s / 2.0 + 0.5;
        let p = turned_rect(
            -s / 2.0,
            yc - s / 2.0,
            s / 2.0,
            yc + s / 2.0,
            1.5,
            [0.0, yc],
            45.0,
        );
        let cm = bright(b);
        let z = z0 + pl + 0.5;
        b.prism("cushion", cm, Axis::Z, p, z, z + 3.5);
    }
}

/// A bed's head- or footboard of `style` between `z0` and `z1`, up to `top`.
#[allow(clippy::too_many_arguments)]
fn board(
    b: &mut Builder,
    which: &str,
    style: usize,
    mat: Mat,
    frame: Mat,
    w: f64,
    top: f64,
    z0: f64,
    z1: f64,
    platform: bool,
    leg_h: f64,
) {
    let bottom = if platform { 0.0 } else { leg_h };
    match style {
        // A panel, corners maybe rounded.
        0 => {
            let r = b.r(0.0, 8.0);
            b.rounded(
                &format!("{which}board"),
                mat,
                Axis::Z,
                [-w / 2.0, bottom, z0],
                [w / 2.0, top, z1],
                r,
            );
        }
        // A panel with an arched top.
        1 => {
            let arch = b.r(4.0, 12.0).min(0.35 * (top - bottom));
            b.rounded(
                &format!("{which}board"),
                mat,
                Axis::Z,
                [-w / 2.0, bottom, z0],
                [w / 2.0, top - arch, z1],
                0.0,
            );
            b.elliptic_cylinder(
                &format!("{which}board_arch"),
                mat,
                Axis::Z,
                [0.0, top - arch, 0.5 * (z0 + z1)],
                [w / 2.0, arch],
                z1 - z0,
            );
        }
        // Posts to the floor, rails and spindles.
        2 => {
            let ps = b.r(3.0, 5.0);
            let round = b.chance(0.5);
            for (sx, s) in [(1.0, "r"), (-1.0, "l")] {
                let x = sx * (w / 2.0 - ps / 2.0);
                let zc = 0.5 * (z0 + z1);
                let name = format!("{which}_post_{s}");
                if round {
                    b.cylinder(
                        &name,
                        frame,
                        Axis::Y,
                        [x, top / 2.0 + 0.5, zc],
                        ps / 2.0,
                        top + 1.0,
                    );
                    b.ellipsoid(
                        &format!("{which}_finial_{s}"),
                        frame,
                        [x, top + 1.5, zc],
                        [0.7 * ps, 0.7 * ps, 0.7 * ps],
                    );
                } else {
                    b.cuboid(
                        &name,
                        frame,
                        [x - ps / 2.0, 0.0, zc - ps / 2.0],
                        [x + ps / 2.0, top + 1.0, zc + ps / 2.0],
                    );
                }
            }
            let xi = w / 2.0 - ps;
            let rt = b.r(3.0, 6.0);
            let zc = 0.5 * (z0 + z1);
            b.cuboid(
                &format!("{which}_top_rail"),
                frame,
                [-xi, top - rt, zc - 1.2],
                [xi, top, zc + 1.2],
            );
            let yb = bottom + b.r(6.0, 14.0);
            b.cuboid(
                &format!("{which}_bottom_rail"),
                frame,
                [-xi, yb - rt, zc - 1.2],
                [xi, yb, zc + 1.2],
            );
            let n = ((2.0 * xi) / b.r(6.0, 11.0)).round().max(2.0) as usize;
            let sw = b.r(1.2, 2.5);
            for k in 0..n {
                let x = -xi + (k as f64 + 1.0) * 2.0 * xi / (n as f64 + 1.0);
                b.cuboid(
                    &format!("{which}_spindle"),
                    frame,
                    [x - sw / 2.0, yb, zc - 0.8],
                    [x + sw / 2.0, top - rt, zc + 0.8],
                );
            }
        }
        // A padded board on a wooden base, maybe tufted.
        _ => {
            b.cuboid(
                &format!("{which}board_base"),
                frame,
                [-w / 2.0, bottom, z0],
                [w / 2.0, top - 0.6 * (top - bottom), z1],
            );
            let r = b.r(2.0, 6.0);
            let pad = b.rounded(
                &format!("{which}board"),
                mat,
                Axis::Z,
                [-w / 2.0 - 1.0, bottom + 0.3 * (top - bottom), z0 - 1.0],
                [w / 2.0 + 1.0, top, z1 + 1.5],
                r,
            );
            if b.chance(0.5) {
                let y0 = top - 0.35 * (top - bottom);
                let rows = 2;
                let cols = (w / b.r(9.0, 14.0)).round().max(2.0) as usize;
                for rr in 0..rows {
                    let y = y0 + rr as f64 * 0.15 * (top - bottom);
                    for c in 0..cols {
                        let off = if rr == 1 { 0.5 } else { 0.0 };
                        let x = -w / 2.0 + (c as f64 + 0.5 + off) * w / (cols as f64 + 0.5);
                        b.knob("button", Mat::Second, pad, Face::Front, [x, y], 0.7, 0.4);
                    }
                }
            }
        }
    }
}

// ---------------------------------------------------------------------------------------
// Storage.

/// Books standing in a compartment `[x0, x1]` from `y0`, under a shelf at `y1`, their
/// spines at `zf`, at most `max` of them: varied widths, heights and colours, maybe a gap,
/// a leaning book or a pile lying flat.
#[allow(clippy::too_many_arguments)]
fn books(b: &mut Builder, x0: f64, x1: f64, y0: f64, y1: f64, zf: f64, depth: f64, max: usize) {
    let gap = y1 - y0;
    if gap < 6.0 || max == 0 {
        return;
    }
    let mut x = x0 + b.r(0.0, 3.0);
    let mut count = 0;
    let end = x1 - b.r(0.0, 0.35) * (x1 - x0);
    let base = b.r(0.65, 0.9);
    while count < max {
        if b.chance(0.12) && count + 3 <= max && x + 0.3 * gap + 1.0 < end {
            // A pile lying flat.
            let n = b.int(2, 3);
            let bw = b.r(0.35, 0.6) * gap;
            let mut y = y0;
            for _ in 0..n {
                let t = b.r(1.5, 3.0);
                let bm = bright(b);
                let dz = b.r(0.6, 0.95) * depth;
                let sh = b.r(-1.0, 1.0);
                b.cuboid(
                    "book",
                    bm,
                    [x + sh, y, zf - dz],
                    [x + sh + bw, y + t, zf - 0.3],
                );
                y += t;
                count += 1;
            }
            x += bw + 1.5;
            continue;
        }
        let bw = b.r(1.4, 4.2);
        if x + bw > end {
            break;
        }
        let hf = (base + b.r(-0.12, 0.1)).clamp(0.5, 0.94);
        let bh = hf * gap;
        let dz = b.r(0.7, 0.95) * depth;
        let bm = bright(b);
        let i = b.cuboid("book", bm, [x, y0, zf - dz], [x + bw, y0 + bh, zf - 0.2]);
        count += 1;
        if bw > 2.5 && b.chance(0.25) && count < max {
            // A band on the spine.
            let by = y0 + b.r(0.6, 0.8) * bh;
            let lm = b.pick(&[Mat::White, Mat::Fixed(Rgba::rgb(0xFF, 0xCC, 0x4D))]);
            b.panel(
                "book_label",
                lm,
                i,
                Face::Front,
                [x + 0.3, by, x + bw - 0.3, by + 1.0],
                0.0,
                0.2,
            );
            count += 1;
        }
        x += bw + if b.chance(0.15) { b.r(0.5, 2.0) } else { 0.05 };
    }
    if count < max && x + 0.5 * gap < x1 - 1.0 && b.chance(0.35) {
        // A book leaning on the last one.
        let bw = b.r(1.5, 3.5);
        let bh = b.r(0.6, 0.85) * gap;
        let deg = b.r(12.0, 25.0);
        let p = turned_rect(x, y0, x + bw, y0 + bh, 0.0, [x + bw, y0], -deg);
        let dz = b.r(0.7, 0.9) * depth;
        let bm = bright(b);
        b.prism("book_leaning", bm, Axis::Z, p, zf - dz, zf - 0.3);
    }
}

/// A bookshelf: sides, a top, a plinth, a back panel, shelves (maybe two columns), books
/// of many colours and heights on them, and maybe doors below.
fn bookshelf(b: &mut Builder) {
    let h = b.r(70.0, 100.0);
    let w = b.r(0.5, 1.0) * h;
    let d = b.r(18.0, 30.0);
    let st = b.r(2.0, 3.5);
    let wood = Mat::Main;
    let back_m = b.pick(&[Mat::Second, Mat::WoodDark, Mat::Main]);
    let i = b.cuboid(
        "side_r",
        wood,
        [w / 2.0 - st, 0.0, -d / 2.0],
        [w / 2.0, h, d / 2.0],
    );
    b.mirror_x(i, "side_l");
    let over = if b.chance(0.4) { b.r(0.5, 2.0) } else { 0.0 };
    let tt = b.r(2.0, 3.5);
    b.cuboid(
        "top",
        wood,
        [-w / 2.0 - over, h, -d / 2.0],
        [w / 2.0 + over, h + tt, d / 2.0 + over],
    );
    let plinth = b.r(2.0, 8.0);
    b.cuboid(
        "plinth",
        wood,
        [-w / 2.0 + st, 0.0, -d / 2.0],
        [w / 2.0 - st, plinth, d / 2.0 - 1.0],
    );
    b.cuboid(
        "back",
        back_m,
        [-w / 2.0 + st, plinth, -d / 2.0],
        [w / 2.0 - st, h, -d / 2.0 + 0.8],
    );
    let doors = b.chance(0.3);
    let n = b.int(2, 5);
    let xi = w / 2.0 - st;
    let zf = d / 2.0 - b.r(0.5, 2.5);
    let depth = d - 2.0;
    // Levels: the bottom one maybe closed by doors.
    let bottom_h = if doors { b.r(0.25, 0.35) * h } else { 0.0 };
    let y_start = plinth + bottom_h;
    let level = (h - y_start) / n as f64;
    let sh = b.r(1.5, 2.5);
    if doors {
        b.cuboid(
            "shelf",
            wood,
            [-xi, y_start - sh, -d / 2.0],
            [xi, y_start, d / 2.0],
        );
        let hk = handle_kind(b);
        let hm = b.pick(&[Mat::Metal, Mat::Dark]);
        let fm = b.pick(&[Mat::Main, Mat::Second, Mat::WoodDark]);
        let inner = if b.chance(0.5) {
            Some(Mat::Second)
        } else {
            None
        };
        // The doors sit on the front of the sides' bounding box plane.
        let front_ref = b.cuboid(
            "front_frame",
            wood,
            [-xi, plinth, d / 2.0 - 1.0],
            [xi, y_start - sh, d / 2.0],
        );
        door(
            b,
            front_ref,
            fm,
            [-xi + 0.5, plinth + 0.5, -0.3, y_start - sh - 0.5],
            -1.0,
            hk,
            hm,
            inner,
            1.0,
        );
        door(
            b,
            front_ref,
            fm,
            [0.3, plinth + 0.5, xi - 0.5, y_start - sh - 0.5],
            1.0,
            hk,
            hm,
            inner,
            1.0,
        );
    }
    let columns = if w > 65.0 && b.chance(0.4) { 2 } else { 1 };
    if columns == 2 {
        b.cuboid(
            "divider",
            wood,
            [-st / 2.0, y_start, -d / 2.0],
            [st / 2.0, h, d / 2.0],
        );
    }
    for k in 1..n {
        let y = y_start + k as f64 * level;
        b.cuboid("shelf", wood, [-xi, y - sh, -d / 2.0], [xi, y, d / 2.0]);
    }
    // Books on every level within the part budget.
    let used = b.len();
    let comps = n * columns;
    let budget = 58usize.saturating_sub(used);
    let per = budget / comps;
    for k in 0..n {
        let y0 = y_start + k as f64 * level;
        let y1 = y_start + (k as f64 + 1.0) * level - sh;
        for c in 0..columns {
            let (x0, x1) = if columns == 1 {
                (-xi, xi)
            } else if c == 0 {
                (-xi, -st / 2.0)
            } else {
                (st / 2.0, xi)
            };
            if b.chance(0.1) {
                // An empty shelf, or one with a plant.
                if b.chance(0.5) && y1 - y0 > 10.0 {
                    let px = 0.5 * (x0 + x1);
                    let pr = b.r(2.5, 4.0).min(0.3 * (x1 - x0));
                    let ph = b.r(0.3, 0.45) * (y1 - y0);
                    b.cone(
                        "pot",
                        Mat::Fixed(Rgba::rgb(0xC1, 0x69, 0x4F)),
                        Axis::Y,
                        [px, 0.0],
                        0.75 * pr,
                        pr,
                        y0,
                        y0 + ph,
                    );
                    b.ellipsoid(
                        "plant",
                        Mat::Fixed(Rgba::rgb(0x77, 0xB2, 0x55)),
                        [px, y0 + ph + 0.3 * (y1 - y0 - ph), 0.0],
                        [1.6 * pr, 0.3 * (y1 - y0 - ph), 1.6 * pr],
                    );
                }
                continue;
            }
            books(b, x0, x1, y0, y1, zf, depth, per);
        }
    }
}

/// A cabinet: a sideboard with doors (and maybe a row of drawers), a chest of drawers, a
/// nightstand, or a glazed display cabinet; on legs, bun feet or a plinth.
fn cabinet(b: &mut Builder) {
    let style = b.int(0, 3);
    let (w, h, d) = match style {
        0 => {
            let w = b.r(88.0, 100.0);
            (w, w * b.r(0.4, 0.6), w * b.r(0.3, 0.45))
        }
        1 => {
            let h = b.r(70.0, 100.0);
            (h * b.r(0.7, 1.2), h, h * b.r(0.4, 0.55))
        }
        2 => {
            let h = b.r(60.0, 80.0);
            (h * b.r(0.65, 0.9), h, h * b.r(0.6, 0.8))
        }
        _ => {
            let h = b.r(85.0, 100.0);
            (h * b.r(0.45, 0.7), h, h * b.r(0.3, 0.42))
        }
    };
    let wood = Mat::Main;
    let fm = front_mat(b);
    let hk = handle_kind(b);
    let hm = b.pick(&[Mat::Metal, Mat::Dark, Mat::Light, Mat::Accent]);
    let foot = b.int(0, 2); // 0 legs, 1 plinth, 2 bun feet
    let fh = match foot {
        0 => b.r(6.0, 0.22 * h),
        1 => b.r(2.0, 6.0),
        _ => b.r(3.0, 6.0),
    };
    let body = b.cuboid(
        "body",
        wood,
        [-w / 2.0, fh, -d / 2.0],
        [w / 2.0, h, d / 2.0],
    );
    let over = if b.chance(0.5) { b.r(0.5, 2.5) } else { 0.0 };
    let tt = b.r(1.5, 3.5);
    b.cuboid(
        "top",
        wood,
        [-w / 2.0 - over, h, -d / 2.0 - 0.01],
        [w / 2.0 + over, h + tt, d / 2.0 + over],
    );
    match foot {
        0 => {
            let s = b.r(2.5, 4.5);
            let kind = b.pick(&[Leg::Tapered, Leg::Cone, Leg::Square, Leg::Round]);
            legs4(
                b,
                Mat::WoodDark,
                kind,
                w / 2.0 - s / 2.0 - 2.0,
                d / 2.0 - s / 2.0 - 2.0,
                s,
                0.0,
                fh,
            );
        }
        1 => {
            let pm = b.pick(&[Mat::WoodDark, Mat::Dark]);
            b.cuboid(
                "plinth",
                pm,
                [-w / 2.0 + 1.0, 0.0, -d / 2.0 + 1.0],
                [w / 2.0 - 1.0, fh, d / 2.0 - 1.5],
            );
        }
        _ => {
            for (sz, side) in [(1.0, "f"), (-1.0, "b")] {
                let i = b.ellipsoid(
                    &format!("foot_{side}r"),
                    Mat::WoodDark,
                    [w / 2.0 - 4.0, fh / 2.0, sz * (d / 2.0 - 4.0)],
                    [3.0, fh / 2.0, 3.0],
                );
                b.mirror_x(i, &format!("foot_{side}l"));
            }
        }
    }
    let m = 1.2; // margin between fronts
    let inner_panel = if b.chance(0.35) {
        Some(b.pick(&[Mat::Second, Mat::WoodDark, Mat::Light]))
    } else {
        None
    };
    match style {
        0 => {
            // A sideboard: maybe a row of drawers over 2–4 doors.
            let nd = b.int(2, 4);
            let drawers = b.chance(0.45);
            let dh = if drawers {
                b.r(0.2, 0.3) * (h - fh)
            } else {
                0.0
            };
            let y_top = h - m;
            let y_doors = y_top - dh - if drawers { m } else { 0.0 };
            let cw = (w - (nd as f64 + 1.0) * m) / nd as f64;
            for k in 0..nd {
                let x0 = -w / 2.0 + m + k as f64 * (cw + m);
                let opening = if nd.is_multiple_of(2) {
                    if k.is_multiple_of(2) {
                        1.0
                    } else {
                        -1.0
                    }
                } else if (x0 + cw / 2.0) < 0.0 {
                    1.0
                } else {
                    -1.0
                };
                if drawers {
                    drawer(b, body, fm, [x0, y_doors + m, x0 + cw, y_top], hk, hm, 1.1);
                }
                door(
                    b,
                    body,
                    fm,
                    [x0, fh + m, x0 + cw, y_doors],
                    opening,
                    hk,
                    hm,
                    inner_panel,
                    1.1,
                );
            }
        }
        1 => {
            // A chest of drawers, the top row maybe split in two.
            let n = b.int(3, 6);
            let split = b.chance(0.4);
            let hs = (h - fh - m) / n as f64;
            for k in 0..n {
                let y0 = fh + m + k as f64 * hs;
                let y1 = y0 + hs - m;
                if k == n - 1 && split {
                    drawer(b, body, fm, [-w / 2.0 + m, y0, -m / 2.0, y1], hk, hm, 1.1);
                    drawer(b, body, fm, [m / 2.0, y0, w / 2.0 - m, y1], hk, hm, 1.1);
                } else {
                    drawer(
                        b,
                        body,
                        fm,
                        [-w / 2.0 + m, y0, w / 2.0 - m, y1],
                        hk,
                        hm,
                        1.1,
                    );
                }
            }
        }
        2 => {
            // A nightstand: one or two drawers over an open shelf or a door.
            let n = b.int(1, 2);
            let dh = b.r(0.18, 0.28) * (h - fh);
            let mut y = h - m;
            for _ in 0..n {
                drawer(
                    b,
                    body,
                    fm,
                    [-w / 2.0 + m, y - dh, w / 2.0 - m, y],
                    hk,
                    hm,
                    1.0,
                );
                y -= dh + m;
            }
            if b.chance(0.5) {
                // An open shelf: a dark recess with a book on it.
                b.panel(
                    "recess",
                    Mat::WoodDark,
                    body,
                    Face::Front,
                    [-w / 2.0 + 2.0, fh + 2.0, w / 2.0 - 2.0, y],
                    0.0,
                    0.3,
                );
                if b.chance(0.6) {
                    let bm = bright(b);
                    let bw = b.r(0.3, 0.5) * w;
                    b.cuboid(
                        "book",
                        bm,
                        [-bw / 2.0, fh + 2.0, d / 2.0 - 6.0],
                        [bw / 2.0, fh + 4.5, d / 2.0 + 0.35],
                    );
                }
            } else {
                door(
                    b,
                    body,
                    fm,
                    [-w / 2.0 + m, fh + m, w / 2.0 - m, y],
                    -1.0,
                    hk,
                    hm,
                    inner_panel,
                    1.0,
                );
            }
        }
        _ => {
            // A display cabinet: two glazed doors over a drawer or doors.
            let low = b.r(0.2, 0.3) * (h - fh);
            let y_split = fh + low;
            let frame_m = b.pick(&[Mat::Main, Mat::Second, Mat::WoodDark]);
            for (x0, x1, opening) in [(-w / 2.0 + m, -m / 2.0, -1.0), (m / 2.0, w / 2.0 - m, 1.0)] {
                door(
                    b,
                    body,
                    frame_m,
                    [x0, y_split + m, x1, h - m],
                    opening,
                    hk,
                    hm,
                    Some(Mat::Glass),
                    1.0,
                );
                if b.chance(0.5) {
                    drawer(b, body, fm, [x0, fh + m, x1, y_split], hk, hm, 1.0);
                } else {
                    door(
                        b,
                        body,
                        fm,
                        [x0, fh + m, x1, y_split],
                        opening,
                        hk,
                        hm,
                        None,
                        1.0,
                    );
                }
            }
            if b.chance(0.5) {
                // A cornice.
                b.cuboid(
                    "cornice",
                    wood,
                    [-w / 2.0 - 1.5, h + tt, -d / 2.0],
                    [w / 2.0 + 1.5, h + tt + 2.5, d / 2.0 + 1.5],
                );
            }
        }
    }
    if style != 3 && b.chance(0.3) {
        // Something on the top: a lamp, a vase or a plant.
        let x = b.r(-0.3, 0.3) * w;
        let y = h + tt;
        if b.chance(0.5) {
            let lm = b.pick(&[Mat::White, Mat::Accent, Mat::Light]);
            let sh = b.r(8.0, 14.0);
            b.cylinder(
                "lamp_base",
                Mat::Metal,
                Axis::Y,
                [x, y + 0.5 * sh, 0.0],
                1.0,
                sh,
            );
            b.cone(
                "lamp_shade",
                lm,
                Axis::Y,
                [x, 0.0],
                6.0,
                4.0,
                y + sh - 2.0,
                y + sh + 6.0,
            );
        } else {
            let vm = b.pick(&[Mat::Accent, Mat::Glass, Mat::White]);
            b.cone("vase", vm, Axis::Y, [x, 0.0], 2.5, 3.5, y, y + 10.0);
        }
    }
}

/// A wardrobe: a tall carcass with two to four doors (maybe a mirror on one), maybe a row
/// of drawers at the bottom, a cornice, on a plinth or legs.
fn wardrobe(b: &mut Builder) {
    let h = b.r(92.0, 100.0);
    let w = h * b.r(0.45, 0.95);
    let d = h * b.r(0.26, 0.34);
    let wood = Mat::Main;
    let fm = if b.chance(0.25) {
        Mat::Main
    } else {
        front_mat(b)
    };
    let hk = b.pick(&[
        Handle::Post,
        Handle::Post,
        Handle::Knob,
        Handle::Bar,
        Handle::None,
    ]);
    let hm = b.pick(&[Mat::Metal, Mat::Dark, Mat::Light]);
    let legs = b.chance(0.4);
    let fh = if legs { b.r(5.0, 10.0) } else { b.r(2.0, 5.0) };
    let body = b.cuboid(
        "body",
        wood,
        [-w / 2.0, fh, -d / 2.0],
        [w / 2.0, h, d / 2.0],
    );
    if legs {
        let s = b.r(3.0, 4.5);
        let kind = b.pick(&[Leg::Tapered, Leg::Square, Leg::Cone]);
        legs4(
            b,
            Mat::WoodDark,
            kind,
            w / 2.0 - s / 2.0 - 1.5,
            d / 2.0 - s / 2.0 - 1.5,
            s,
            0.0,
            fh,
        );
    } else {
        let pm = b.pick(&[Mat::WoodDark, Mat::Dark]);
        b.cuboid(
            "plinth",
            pm,
            [-w / 2.0 + 1.0, 0.0, -d / 2.0 + 1.0],
            [w / 2.0 - 1.0, fh, d / 2.0 - 1.5],
        );
    }
    let cornice = b.chance(0.6);
    if cornice {
        let ch = b.r(2.5, 5.0);
        let co = b.r(1.0, 2.5);
        b.cuboid(
            "cornice",
            wood,
            [-w / 2.0 - co, h - ch, -d / 2.0],
            [w / 2.0 + co, h, d / 2.0 + co],
        );
    }
    let top_y = if cornice { h - 5.5 } else { h - 1.0 };
    let m = 1.0;
    let drawers = b.chance(0.35);
    let dh = if drawers { b.r(0.1, 0.18) * h } else { 0.0 };
    let n_dr = if drawers && w > 60.0 && b.chance(0.5) {
        2
    } else {
        1
    };
    let y_doors = fh + m + if drawers { dh + m } else { 0.0 };
    if drawers {
        let dw = (w - (n_dr as f64 + 1.0) * m) / n_dr as f64;
        for k in 0..n_dr {
            let x0 = -w / 2.0 + m + k as f64 * (dw + m);
            drawer(b, body, fm, [x0, fh + m, x0 + dw, fh + m + dh], hk, hm, 1.1);
        }
    }
    let nd = if w < 60.0 {
        2
    } else if w < 78.0 {
        b.int(2, 3)
    } else {
        b.int(3, 4)
    };
    let cw = (w - (nd as f64 + 1.0) * m) / nd as f64;
    let inner = if fm == Mat::Main || b.chance(0.35) {
        Some(b.pick(&[Mat::Second, Mat::WoodDark, Mat::Light]))
    } else {
        None
    };
    let mirror = if b.chance(0.35) {
        Some(b.int(0, nd - 1))
    } else {
        None
    };
    for k in 0..nd {
        let x0 = -w / 2.0 + m + k as f64 * (cw + m);
        let xc = x0 + cw / 2.0;
        let opening = if nd.is_multiple_of(2) {
            if k.is_multiple_of(2) {
                1.0
            } else {
                -1.0
            }
        } else if k == nd - 1 {
            -1.0
        } else if xc < 0.0 {
            1.0
        } else {
            -1.0
        };
        let panel = if mirror == Some(k) {
            Some(Mat::Glass)
        } else {
            inner
        };
        door(
            b,
            body,
            fm,
            [x0, y_doors, x0 + cw, top_y],
            opening,
            hk,
            hm,
            panel,
            1.2,
        );
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn objects_stay_within_budget_and_size() {
        super::super::seats::tests::check(super::CATEGORIES);
    }
}
