//! Seats: chairs (more to come: stools, benches, sofas, armchairs).

use crate::object::{Builder, Face};
use crate::palette::{Mat, Theme};
use crate::solid::Axis;

use super::Category;

pub(super) const CATEGORIES: &[Category] = &[Category::new("chair", "seats", Theme::Wood, chair)];

/// A chair: a seat on four legs, a backrest of a panel or of posts and slats, optional
/// rails between the legs and an optional cushion.
fn chair(b: &mut Builder) {
    let w = b.r(36.0, 52.0);
    let depth = b.r(32.0, 48.0);
    let seat_h = b.r(38.0, 50.0);
    let seat_t = b.r(2.5, 7.0);
    let leg = b.r(2.5, 5.5);
    let round_legs = b.chance(0.35);
    let inset = b.r(0.0, 4.0);
    let seat_mat = b.pick(&[Mat::Main, Mat::Wood, Mat::Main]);
    let leg_mat = b.pick(&[Mat::WoodDark, Mat::Second, Mat::Dark, Mat::Metal]);
    let corner = if b.chance(0.5) { b.r(0.0, 4.0) } else { 0.0 };
    let seat = b.rounded(
        "seat",
        seat_mat,
        Axis::Y,
        [-w / 2.0, seat_h - seat_t, -depth / 2.0],
        [w / 2.0, seat_h, depth / 2.0],
        corner,
    );
    // Legs at the corners (front pair at +Z).
    let xl = w / 2.0 - inset - leg / 2.0;
    let zl = depth / 2.0 - inset - leg / 2.0;
    let leg_top = seat_h - seat_t;
    let mut back_legs = Vec::new();
    for (sx, sz, name) in [
        (-1.0, 1.0, "leg_fl"),
        (1.0, 1.0, "leg_fr"),
        (-1.0, -1.0, "leg_bl"),
        (1.0, -1.0, "leg_br"),
    ] {
        let (x, z) = (sx * xl, sz * zl);
        let i = if round_legs {
            b.cylinder(
                name,
                leg_mat,
                Axis::Y,
                [x, leg_top / 2.0, z],
                leg / 2.0,
                leg_top,
            )
        } else {
            b.cuboid(
                name,
                leg_mat,
                [x - leg / 2.0, 0.0, z - leg / 2.0],
                [x + leg / 2.0, leg_top, z + leg / 2.0],
            )
        };
        if sz < 0.0 {
            back_legs.push((i, x));
        }
    }
    // Rails between the legs.
    if b.chance(0.4) {
        let rh = b.r(8.0, 18.0);
        let rt = b.r(1.5, 3.0);
        b.cuboid(
            "rail_front",
            leg_mat,
            [-xl, rh, zl - rt / 2.0],
            [xl, rh + rt, zl + rt / 2.0],
        );
        if b.chance(0.6) {
            for (sx, name) in [(-1.0, "rail_l"), (1.0, "rail_r")] {
                b.cuboid(
                    name,
                    leg_mat,
                    [sx * xl - rt / 2.0, rh, -zl],
                    [sx * xl + rt / 2.0, rh + rt, zl],
                );
            }
        }
    }
    // The backrest.
    let back_h = b.r(28.0, 50.0);
    let back_t = b.r(2.0, 5.0);
    let zb = -depth / 2.0 + inset;
    let lean = b.chance(0.3);
    if b.chance(0.5) {
        // A panel on two posts that continue the back legs.
        let posts = b.chance(0.6);
        if posts {
            for (k, (_, x)) in back_legs.iter().enumerate() {
                let name = if k == 0 { "post_l" } else { "post_r" };
                b.cuboid(
                    name,
                    leg_mat,
                    [x - leg / 2.0, seat_h, zb],
                    [x + leg / 2.0, seat_h + back_h, zb + leg],
                );
            }
        }
        let y0 = seat_h + if posts { b.r(4.0, 0.5 * back_h) } else { 0.0 };
        let r = b.r(0.0, 4.0);
        let pw = if posts { xl - leg / 2.0 } else { w / 2.0 };
        b.rounded(
            "backrest",
            seat_mat,
            Axis::Z,
            [-pw, y0, zb],
            [pw, seat_h + back_h, zb + back_t],
            r,
        );
    } else {
        // Posts with slats.
        for (k, (_, x)) in back_legs.iter().enumerate() {
            let name = if k == 0 { "post_l" } else { "post_r" };
            b.cuboid(
                name,
                leg_mat,
                [x - leg / 2.0, seat_h, zb],
                [x + leg / 2.0, seat_h + back_h, zb + leg],
            );
        }
        let n = b.int(1, 4);
        let vertical = b.chance(0.35);
        let slat_t = b.r(1.5, 3.0);
        if vertical {
            let sw = b.r(1.5, 4.0);
            for k in 0..n + 1 {
                let x = -xl + (k as f64 + 1.0) * 2.0 * xl / (n as f64 + 2.0);
                b.cuboid(
                    "spindle",
                    seat_mat,
                    [x - sw / 2.0, seat_h, zb + 0.5],
                    [x + sw / 2.0, seat_h + back_h - 4.0, zb + 0.5 + slat_t],
                );
            }
            let rail = b.r(4.0, 9.0);
            b.cuboid(
                "top_rail",
                seat_mat,
                [-xl - leg / 2.0, seat_h + back_h - rail, zb],
                [xl + leg / 2.0, seat_h + back_h, zb + leg],
            );
        } else {
            let sh = b.r(3.0, 8.0);
            for k in 0..n {
                let y = seat_h + back_h - sh - k as f64 * (back_h - sh) / (n as f64 + 0.5);
                b.cuboid(
                    "slat",
                    seat_mat,
                    [-xl, y, zb + 0.5],
                    [xl, y + sh, zb + 0.5 + slat_t],
                );
            }
        }
    }
    let _ = lean;
    // A cushion on the seat.
    if b.chance(0.3) {
        let ct = b.r(2.0, 5.0);
        b.rounded(
            "cushion",
            Mat::Accent,
            Axis::X,
            [-w / 2.0 + 1.5, seat_h, -depth / 2.0 + back_t + inset + 1.0],
            [w / 2.0 - 1.5, seat_h + ct, depth / 2.0 - 1.0],
            ct / 2.0,
        );
    }
    // A decorative panel on the seat's front edge.
    if b.chance(0.15) {
        let ah = b.r(2.0, 5.0);
        b.panel(
            "apron",
            Mat::Second,
            seat,
            Face::Front,
            [
                -w / 2.0 + 2.0,
                seat_h - seat_t - ah,
                w / 2.0 - 2.0,
                seat_h - seat_t,
            ],
            0.0,
            0.6,
        );
    }
}
