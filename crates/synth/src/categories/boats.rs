//! Boats: motor boats, ships, sailboats and canoes.
//!
//! A boat's bow is its front (+Z), its beam spans X and it stands on its keel at `y = 0`.
//! A hull is built of two pieces: the topsides, a prism along Y whose plan is pointed at
//! the bow and which flares out towards the deck (so it is a trapezoid from the side and
//! from the front), and under it a V-shaped keel along Z that rises towards the bow.

use crate::object::{Builder, Face};
use crate::palette::{Mat, Theme};
use crate::solid::{Axis, Profile, Solid};

use super::Category;

pub(super) const CATEGORIES: &[Category] = &[
    Category::new("boat", "boats", Theme::Bright, boat),
    Category::new("ship", "boats", Theme::Bright, ship),
    Category::new("sailboat", "boats", Theme::Bright, sailboat),
    Category::new("canoe", "boats", Theme::Wood, canoe),
];

/// The plan of a hull seen from above, `(x, z)`: half-width `w`, stern at `z0`, bow tip
/// at `z1`, the bow curving in over `bow` (sharper with a larger `k`), the stern rounded
/// over `stern` (0 for a flat transom).
fn plan(w: f64, z0: f64, z1: f64, bow: f64, stern: f64, k: f64) -> Vec<[f64; 2]> {
    let n = 8;
    let zb = z1 - bow;
    // The right half, from the stern on the centre line to the bow tip.
    let mut right = Vec::new();
    if stern > 0.0 {
        for i in 1..=n {
            let th = std::f64::consts::FRAC_PI_2 * i as f64 / n as f64;
            right.push([w * th.sin(), z0 + stern * (1.0 - th.cos())]);
        }
    } else {
        right.push([w, z0]);
    }
    for i in 0..n {
        let s = i as f64 / n as f64;
        right.push([w * (1.0 - s.powf(k)), zb + s * bow]);
    }
    let mut pts = Vec::new();
    if stern > 0.0 {
        pts.push([0.0, z0]);
    }
    pts.extend(right.iter().copied());
    pts.push([0.0, z1]);
    pts.extend(right.iter().rev().map(|p| [-p[0], p[1]]));
    pts.dedup_by(|a, b| (a[0] - b[0]).abs() < 1e-9 && (a[1] - b[1]).abs() < 1e-9);
    pts
}

/// The pieces of a hull and where its deck is.
struct Hull {
    /// The topsides part.
    top: usize,
    /// Deck height.
    deck: f64,
    /// Half-width at the deck, amidships.
    w: f64,
    /// Stern and bow at the deck.
    z0: f64,
    z1: f64,
    /// Where the bow starts curving in, at the deck.
    zb: f64,
}

/// A hull `len` long at the deck, `w` half-wide at the deck, `keel` deep below the
/// topsides which are `side` high, flaring by `flare`.
#[allow(clippy::too_many_arguments)]
fn hull(
    b: &mut Builder,
    mat: Mat,
    keel_mat: Mat,
    len: f64,
    w: f64,
    keel: f64,
    side: f64,
    flare: f64,
    bow_f: f64,
    stern_f: f64,
    k: f64,
) -> Hull {
    // The plan at the bottom of the topsides, scaled by `flare` about its centre at the
    // deck: the deck is `len` long and `2 w` wide.
    let lb = len / flare;
    let wb = w / flare;
    let z0 = -lb / 2.0;
    let z1 = lb / 2.0;
    let bow = bow_f * lb;
    let stern = stern_f * lb;
    let pts = plan(wb, z0, z1, bow, stern, k);
    let top = b.solid(
        "hull",
        mat,
        Solid::Prism {
            axis: Axis::Y,
            profile: Profile::Polygon(pts),
            lo: keel,
            hi: keel + side,
            taper: flare,
        },
    );
    // The keel: a V under the parallel part, then a V narrowing and rising to the bow.
    // The tapered pieces reach up inside the topsides as far as they reach down, so they
    // narrow towards the bottom of the topsides.
    let zb = z1 - bow;
    let flat = 0.3 * wb;
    let v = vec![
        [-flat, 0.0],
        [flat, 0.0],
        [wb, keel + 0.01],
        [-wb, keel + 0.01],
    ];
    let up = (2.0 * keel).min(keel + side);
    let diamond = vec![
        [-flat, 0.0],
        [flat, 0.0],
        [wb, keel],
        [flat, up],
        [-flat, up],
        [-wb, keel],
    ];
    let zs = z0 + stern * 0.6;
    b.prism("keel", keel_mat, Axis::Z, v, zs, zb);
    let kz = zb + 0.6 * bow;
    b.solid(
        "keel_bow",
        keel_mat,
        Solid::Prism {
            axis: Axis::Z,
            profile: Profile::Polygon(diamond.clone()),
            lo: zb - 0.01,
            hi: kz,
            taper: 0.05,
        },
    );
    if stern > 0.0 {
        b.solid(
            "keel_stern",
            keel_mat,
            Solid::Prism {
                axis: Axis::Z,
                profile: Profile::Polygon(diamond),
                lo: zs + 0.01,
                hi: z0 + 0.2 * stern,
                taper: 0.3,
            },
        );
    }
    let c = 0.5 * (z0 + z1);
    Hull {
        top,
        deck: keel + side,
        w,
        z0: c + (z0 - c) * flare,
        z1: c + (z1 - c) * flare,
        zb: c + (zb - c) * flare,
    }
}

/// The deck plate on top of a hull: its plan, a little inside the rim.
fn deck(b: &mut Builder, h: &Hull, mat: Mat, inset: f64, bow_f: f64, stern_f: f64, k: f64) {
    let len = h.z1 - h.z0;
    let pts = plan(
        h.w - inset,
        h.z0 + inset,
        h.z1 - inset * 1.5,
        bow_f * len,
        stern_f * len,
        k,
    );
    b.on_face("deck", mat, h.top, Face::Top, Profile::Polygon(pts), 0.3);
}

/// A stripe along both sides of the hull near the deck, over its parallel part.
fn side_stripe(b: &mut Builder, h: &Hull, mat: Mat, y0: f64, y1: f64) {
    for (face, side) in [(Face::Right, "r"), (Face::Left, "l")] {
        b.panel(
            &format!("stripe_{side}"),
            mat,
            h.top,
            face,
            [h.z0 + 1.0, y0, h.zb, y1],
            0.0,
            0.25,
        );
    }
}

/// Windows on both sides of a box part, `n` of them between `za` and `zb`.
#[allow(clippy::too_many_arguments)]
fn side_windows(
    b: &mut Builder,
    part: usize,
    name: &str,
    n: usize,
    za: f64,
    zb: f64,
    y0: f64,
    y1: f64,
    round: bool,
) {
    let pitch = (zb - za) / n as f64;
    let gap = 0.22 * pitch;
    for (face, side) in [(Face::Right, "r"), (Face::Left, "l")] {
        for k in 0..n {
            let a = za + k as f64 * pitch + gap / 2.0;
            let nm = format!("{name}_{k}{side}");
            if round {
                let r = (0.5 * (y1 - y0)).min(0.5 * (pitch - gap));
                b.knob(
                    &nm,
                    Mat::Glass,
                    part,
                    face,
                    [a + (pitch - gap) / 2.0, 0.5 * (y0 + y1)],
                    r,
                    0.3,
                );
            } else {
                b.panel(
                    &nm,
                    Mat::Glass,
                    part,
                    face,
                    [a, y0, a + pitch - gap, y1],
                    0.6,
                    0.3,
                );
            }
        }
    }
}

/// A motor boat: a hull with a flared bow, a deck, and a cabin cruiser's cabin, a
/// speedboat's windscreen and seats, or a fishing boat's wheelhouse.
fn boat(b: &mut Builder) {
    let len = b.r(82.0, 94.0);
    let w = b.r(0.15, 0.21) * len;
    let keel = b.r(0.05, 0.09) * len;
    let side = b.r(0.09, 0.14) * len;
    let flare = b.r(1.06, 1.18);
    let bow_f = b.r(0.3, 0.45);
    let k = b.r(1.6, 2.4);
    let hull_mat = b.pick(&[Mat::Light, Mat::Main, Mat::Main, Mat::Second]);
    let keel_mat = b.pick(&[hull_mat, Mat::Second, Mat::Accent, Mat::Dark]);
    let trim = b.pick(&[Mat::Accent, Mat::Second, Mat::Main]);
    let trim = if trim == hull_mat { Mat::Accent } else { trim };
    let h = hull(
        b, hull_mat, keel_mat, len, w, keel, side, flare, bow_f, 0.0, k,
    );
    let deck_mat = b.pick(&[Mat::Wood, Mat::Light, Mat::White, Mat::Wood]);
    deck(b, &h, deck_mat, 1.0, bow_f, 0.0, k);
    if b.chance(0.7) {
        let sh = b.r(0.12, 0.25) * side;
        let y1 = h.deck - b.r(0.05, 0.3) * side;
        side_stripe(b, &h, trim, y1 - sh, y1);
    }
    let d = h.deck + 0.3;
    let style = b.pick(&["cruiser", "speedboat", "fishing"]);
    let cab_mat = b.pick(&[Mat::Light, Mat::Light, Mat::Second]);
    match style {
        "cruiser" => {
            // A long cabin with a slanted front and windows, and a windscreen.
            let cl = b.r(0.35, 0.5) * len;
            let cz1 = h.zb + b.r(-0.05, 0.08) * len;
            let cz0 = cz1 - cl;
            let ch = b.r(0.1, 0.16) * len;
            let cw = h.w * b.r(0.7, 0.85);
            let slope = b.r(0.25, 0.45) * cl;
            let kh = b.r(0.15, 0.35) * ch;
            let cab = b.prism(
                "cabin",
                cab_mat,
                Axis::X,
                vec![
                    [cz0, d],
                    [cz1, d],
                    [cz1, d + kh],
                    [cz1 - slope, d + ch],
                    [cz0 + 0.05 * cl, d + ch],
                ],
                -cw,
                cw,
            );
            let n = b.int(2, 4);
            let round = b.chance(0.3);
            side_windows(
                b,
                cab,
                "window",
                n,
                cz0 + 0.1 * cl,
                cz1 - slope - 0.02 * cl,
                d + kh + 0.15 * (ch - kh),
                d + kh + 0.75 * (ch - kh),
                round,
            );
            // The windscreen on the slanted front, standing a little proud of it.
            let (dz, dy) = (-slope, ch - kh);
            let l = (dz * dz + dy * dy).sqrt();
            let (nz, ny) = (dy / l * 0.5, -dz / l * 0.5);
            let p = |t: f64| [cz1 + t * dz, d + kh + t * dy];
            let (a, c) = (p(0.0), p(0.85));
            b.prism(
                "windscreen",
                Mat::Glass,
                Axis::X,
                vec![a, [a[0] + nz, a[1] + ny], [c[0] + nz, c[1] + ny], c],
                -cw + 1.0,
                cw - 1.0,
            );
            if b.chance(0.5) {
                // A flybridge or a roof with a mast.
                let rl = b.r(0.4, 0.6) * cl;
                let rz = cz0 + 0.1 * cl;
                b.cuboid(
                    "roof",
                    trim,
                    [-cw * 0.9, d + ch, rz],
                    [cw * 0.9, d + ch + 1.0, rz + rl],
                );
                let mh = b.r(0.06, 0.12) * len;
                b.cylinder(
                    "mast",
                    Mat::Metal,
                    Axis::Y,
                    [0.0, d + ch + 1.0 + mh / 2.0, rz + rl * 0.5],
                    0.6,
                    mh,
                );
            }
            if b.chance(0.5) {
                // A rail round the foredeck.
                let rh = b.r(2.5, 4.0);
                let rail = b.cuboid(
                    "rail_r",
                    Mat::Metal,
                    [h.w * 0.88, d, h.zb - 0.2 * len],
                    [h.w * 0.88 + 0.4, d + rh, h.zb + 0.05 * len],
                );
                b.mirror_x(rail, "rail_l");
            }
        }
        "speedboat" => {
            // A low windscreen, seats behind it and an outboard motor at the stern.
            let wz = h.zb - b.r(0.0, 0.1) * len;
            let wh = b.r(0.05, 0.08) * len;
            let ws = b.r(0.5, 1.0) * wh;
            b.prism(
                "windscreen",
                Mat::Glass,
                Axis::X,
                vec![
                    [wz, d],
                    [wz + 0.6, d],
                    [wz - ws + 0.6, d + wh],
                    [wz - ws, d + wh],
                ],
                -h.w * 0.8,
                h.w * 0.8,
            );
            let seat_mat = b.pick(&[Mat::Accent, Mat::White, Mat::Second, Mat::Dark]);
            let rows = b.int(1, 2);
            let sw = b.r(0.3, 0.4) * h.w;
            let sh = b.r(0.05, 0.08) * len;
            for r in 0..rows {
                let z = wz - ws - 4.0 - r as f64 * 0.16 * len;
                for (sx, sd) in [(1.0, "r"), (-1.0, "l")] {
                    let x = sx * h.w * 0.42;
                    b.rounded(
                        &format!("seat_{r}{sd}"),
                        seat_mat,
                        Axis::X,
                        [x - sw, d, z - 0.08 * len],
                        [x + sw, d + sh * 0.4, z],
                        1.0,
                    );
                    b.rounded(
                        &format!("seat_back_{r}{sd}"),
                        seat_mat,
                        Axis::X,
                        [x - sw, d, z - 0.08 * len - 1.5],
                        [x + sw, d + sh, z - 0.08 * len + 1.0],
                        1.0,
                    );
                }
            }
            if b.chance(0.75) {
                let mh = b.r(0.08, 0.12) * len;
                let mw = b.r(0.08, 0.11) * len * 0.5;
                let mz = h.z0 - mw * 0.9;
                let motor_mat = b.pick(&[Mat::Dark, Mat::White, Mat::Metal]);
                b.rounded(
                    "motor",
                    motor_mat,
                    Axis::X,
                    [-mw * 0.7, h.deck - 0.2 * mh, mz - mw],
                    [mw * 0.7, h.deck + 0.8 * mh, mz + mw],
                    mw * 0.5,
                );
                b.cuboid(
                    "motor_leg",
                    Mat::Metal,
                    [-0.8, keel * 0.3, mz - 0.9],
                    [0.8, h.deck - 0.2 * mh, mz + 0.9],
                );
            }
        }
        _ => {
            // A tall wheelhouse with windows all round, and a mast.
            let cl = b.r(0.2, 0.3) * len;
            let fore = b.chance(0.4);
            let cz0 = if fore {
                h.zb - cl + 0.05 * len
            } else {
                h.z0 + b.r(0.12, 0.22) * len
            };
            let ch = b.r(0.14, 0.2) * len;
            let cw = h.w * b.r(0.6, 0.8);
            let house = b.cuboid("wheelhouse", cab_mat, [-cw, d, cz0], [cw, d + ch, cz0 + cl]);
            let roof_mat = b.pick(&[trim, Mat::Dark, Mat::Second]);
            b.cuboid(
                "wheelhouse_roof",
                roof_mat,
                [-cw - 0.8, d + ch, cz0 - 0.8],
                [cw + 0.8, d + ch + 1.2, cz0 + cl + 1.5],
            );
            let wy0 = d + 0.5 * ch;
            let wy1 = d + 0.85 * ch;
            b.panel(
                "window_front",
                Mat::Glass,
                house,
                Face::Front,
                [-cw + 1.0, wy0, cw - 1.0, wy1],
                0.5,
                0.3,
            );
            let nw = b.int(1, 2);
            side_windows(
                b,
                house,
                "window",
                nw,
                cz0 + 1.0,
                cz0 + cl - 1.0,
                wy0,
                wy1,
                false,
            );
            b.panel(
                "door",
                Mat::WoodDark,
                house,
                Face::Back,
                [-0.3 * cw, d, 0.3 * cw, d + 0.8 * ch],
                0.5,
                0.3,
            );
            let mh = b.r(0.25, 0.4) * len;
            let mz = if fore {
                cz0 - b.r(0.08, 0.15) * len
            } else {
                cz0 + cl + b.r(0.08, 0.15) * len
            };
            b.cylinder(
                "mast",
                Mat::Metal,
                Axis::Y,
                [0.0, d + mh / 2.0, mz],
                0.8,
                mh,
            );
            if b.chance(0.6) {
                b.cylinder(
                    "boom",
                    Mat::Metal,
                    Axis::Z,
                    [0.0, d + mh * 0.7, mz - 0.1 * len],
                    0.5,
                    0.2 * len,
                );
            }
            if b.chance(0.5) {
                // A life ring on the wheelhouse side.
                b.on_face(
                    "life_ring",
                    Mat::Fixed(clipflip_geom::Rgba::rgb(0xF4, 0x90, 0x0C)),
                    house,
                    Face::Right,
                    Profile::holed(
                        Profile::circle([cz0 + 0.5 * cl, d + 0.25 * ch], 0.18 * ch),
                        Profile::circle([cz0 + 0.5 * cl, d + 0.25 * ch], 0.1 * ch),
                    ),
                    0.4,
                );
            }
        }
    }
}

const RED: Mat = Mat::Fixed(clipflip_geom::Rgba::rgb(0xBE, 0x19, 0x31));

/// A ship: a long hull with a red bottom and portholes, and a liner's stacked decks and
/// funnels, a cargo ship's containers and bridge aft, or a tug's wheelhouse and funnel.
fn ship(b: &mut Builder) {
    let style = b.pick(&["liner", "liner", "cargo", "tug"]);
    let tug = style == "tug";
    let len = if tug {
        b.r(75.0, 90.0)
    } else {
        b.r(92.0, 100.0)
    };
    let w = if tug { b.r(0.14, 0.18) } else { b.r(0.07, 0.1) } * len;
    let keel = b.r(0.035, 0.055) * len * if tug { 1.5 } else { 1.0 };
    let side = b.r(0.08, 0.12) * len * if tug { 1.4 } else { 1.0 };
    let flare = b.r(1.02, 1.07);
    let bow_f = if tug { b.r(0.3, 0.4) } else { b.r(0.16, 0.26) };
    let stern_f = if tug || b.chance(0.5) {
        b.r(0.05, 0.1)
    } else {
        0.0
    };
    let k = b.r(1.4, 2.0);
    let hull_mat = b.pick(&[Mat::Dark, Mat::Main, Mat::Second, Mat::Main]);
    let keel_mat = b.pick(&[RED, RED, Mat::Accent]);
    let h = hull(
        b, hull_mat, keel_mat, len, w, keel, side, flare, bow_f, stern_f, k,
    );
    let deck_mat = b.pick(&[Mat::Wood, Mat::Wood, Mat::Second, Mat::Metal]);
    deck(b, &h, deck_mat, 0.8, bow_f, stern_f, k);
    let d = h.deck + 0.3;
    let sup_mat = b.pick(&[Mat::Light, Mat::Light, Mat::Metal]);
    // A white boot-top stripe at the waterline, and a row of portholes.
    if b.chance(0.6) {
        let sh = b.r(0.06, 0.12) * side;
        side_stripe(b, &h, Mat::White, keel, keel + sh);
    }
    if b.chance(0.75) {
        let n = b.int(5, 10);
        let py = keel + b.r(0.5, 0.7) * side;
        let pr = b.r(0.07, 0.1) * side;
        let (za, zb) = (h.z0 + 0.06 * len, h.zb - 0.02 * len);
        for (face, sd) in [(Face::Right, "r"), (Face::Left, "l")] {
            for i in 0..n {
                let z = za + (zb - za) * (i as f64 + 0.5) / n as f64;
                b.knob(
                    &format!("porthole_{i}{sd}"),
                    Mat::Glass,
                    h.top,
                    face,
                    [z, py],
                    pr,
                    0.25,
                );
            }
        }
    }
    let funnel_mat = b.pick(&[
        Mat::Accent,
        RED,
        Mat::Main,
        Mat::Fixed(clipflip_geom::Rgba::rgb(0xFF, 0xCC, 0x4D)),
    ]);
    let funnel = |b: &mut Builder, name: &str, x: f64, z: f64, y: f64, r: f64, fh: f64| {
        b.elliptic_cylinder(
            name,
            funnel_mat,
            Axis::Y,
            [x, y + fh / 2.0, z],
            [r, r * 1.3],
            fh,
        );
        b.elliptic_cylinder(
            &format!("{name}_top"),
            Mat::Dark,
            Axis::Y,
            [x, y + fh + 0.12 * fh, z],
            [r * 1.02, r * 1.32],
            0.24 * fh,
        );
    };
    match style {
        "liner" => {
            // Stacked decks, each shorter than the one below, with window bands.
            let n = b.int(2, 4);
            let mut z0 = h.z0 + b.r(0.08, 0.15) * len;
            let mut z1 = h.zb - b.r(0.0, 0.05) * len;
            let mut y = d;
            let dh = b.r(0.05, 0.08) * len;
            let mut dw = 0.85 * w;
            let band = b.pick(&[Mat::Glass, Mat::Dark, Mat::Glass]);
            for i in 0..n {
                let dk = b.cuboid(
                    &format!("deck_{i}"),
                    sup_mat,
                    [-dw, y, z0],
                    [dw, y + dh, z1],
                );
                for (face, sd) in [(Face::Right, "r"), (Face::Left, "l")] {
                    b.panel(
                        &format!("windows_{i}{sd}"),
                        band,
                        dk,
                        face,
                        [z0 + 1.5, y + 0.35 * dh, z1 - 1.5, y + 0.7 * dh],
                        0.4 * dh * 0.35,
                        0.25,
                    );
                }
                if i == n - 1 {
                    b.panel(
                        "bridge_windows",
                        band,
                        dk,
                        Face::Front,
                        [-dw + 1.0, y + 0.35 * dh, dw - 1.0, y + 0.7 * dh],
                        0.3,
                        0.25,
                    );
                }
                y += dh;
                let shrink = b.r(0.03, 0.12) * len;
                z0 += shrink * 0.5;
                z1 -= shrink * 0.5;
                dw *= b.r(0.85, 0.97);
            }
            // Funnels on the top deck.
            let nf = b.int(1, 3);
            let fr = b.r(0.035, 0.05) * len;
            let fh = b.r(0.1, 0.16) * len;
            let span = (z1 - z0 + 0.1 * len).max(2.0 * fr);
            let zc = 0.5 * (z0 + z1) - 0.05 * len;
            for i in 0..nf {
                let z = if nf == 1 {
                    zc
                } else {
                    zc - span / 2.0 + span * i as f64 / (nf - 1) as f64
                };
                funnel(b, &format!("funnel_{i}"), 0.0, z, y, fr, fh);
            }
            if b.chance(0.6) {
                let mh = b.r(0.12, 0.2) * len;
                b.cylinder(
                    "mast",
                    Mat::Metal,
                    Axis::Y,
                    [0.0, d + mh / 2.0, h.zb + 0.04 * len],
                    0.6,
                    mh,
                );
            }
        }
        "cargo" => {
            // The bridge aft, containers forward.
            let bz0 = h.z0 + b.r(0.04, 0.08) * len;
            let bl = b.r(0.1, 0.15) * len;
            let bh = b.r(0.15, 0.22) * len;
            let bw = 0.85 * w;
            let bridge = b.cuboid("bridge", sup_mat, [-bw, d, bz0], [bw, d + bh, bz0 + bl]);
            let wy = d + bh * 0.78;
            b.panel(
                "bridge_windows",
                Mat::Glass,
                bridge,
                Face::Front,
                [-bw + 1.0, wy, bw - 1.0, wy + bh * 0.14],
                0.3,
                0.25,
            );
            for (face, sd) in [(Face::Right, "r"), (Face::Left, "l")] {
                b.panel(
                    &format!("bridge_side_windows_{sd}"),
                    Mat::Glass,
                    bridge,
                    face,
                    [bz0 + 1.0, wy, bz0 + bl - 1.0, wy + bh * 0.14],
                    0.3,
                    0.25,
                );
            }
            b.cuboid(
                "bridge_wing",
                sup_mat,
                [-w * 1.0, d + bh * 0.72, bz0 + bl * 0.6],
                [w * 1.0, d + bh * 0.76, bz0 + bl],
            );
            funnel(
                b,
                "funnel",
                0.0,
                bz0 + 0.3 * bl,
                d + bh,
                0.035 * len,
                0.07 * len,
            );
            let bays = b.int(3, 6);
            let za = bz0 + bl + 2.0;
            let zb = h.zb - 0.01 * len;
            let pitch = (zb - za) / bays as f64;
            let ch = b.r(0.035, 0.05) * len;
            let cols = [Mat::Main, Mat::Accent, Mat::Second, RED, Mat::Light];
            for i in 0..bays {
                let tiers = b.int(1, 3);
                let m = b.pick(&cols);
                let z = za + i as f64 * pitch;
                let c = b.cuboid(
                    &format!("containers_{i}"),
                    m,
                    [-0.8 * w, d, z + 0.4],
                    [0.8 * w, d + tiers as f64 * ch, z + pitch - 0.4],
                );
                if tiers > 1 {
                    for (face, sd) in [(Face::Right, "r"), (Face::Left, "l")] {
                        for t in 1..tiers {
                            b.panel(
                                &format!("container_seam_{i}_{t}{sd}"),
                                Mat::Dark,
                                c,
                                face,
                                [
                                    z + 0.4,
                                    d + t as f64 * ch - 0.2,
                                    z + pitch - 0.4,
                                    d + t as f64 * ch + 0.2,
                                ],
                                0.0,
                                0.15,
                            );
                        }
                    }
                }
            }
        }
        _ => {
            // A tug: a tall wheelhouse forward of a big funnel, fenders round the hull.
            let hz0 = h.z0 + b.r(0.3, 0.4) * len;
            let hl = b.r(0.18, 0.25) * len;
            let hh = b.r(0.1, 0.14) * len;
            let hw = 0.7 * w;
            let lower = b.cuboid(
                "deckhouse",
                sup_mat,
                [-hw, d, hz0 - 0.15 * len],
                [hw, d + hh, hz0 + hl],
            );
            side_windows(
                b,
                lower,
                "window",
                3,
                hz0 - 0.13 * len,
                hz0 + hl - 1.0,
                d + 0.4 * hh,
                d + 0.75 * hh,
                true,
            );
            let wl = 0.7 * hl;
            let wh = b.cuboid(
                "wheelhouse",
                sup_mat,
                [-hw * 0.85, d + hh, hz0 + hl - wl],
                [hw * 0.85, d + hh * 1.8, hz0 + hl],
            );
            b.panel(
                "wheelhouse_windows",
                Mat::Glass,
                wh,
                Face::Front,
                [-hw * 0.75, d + hh * 1.35, hw * 0.75, d + hh * 1.7],
                0.4,
                0.25,
            );
            for (face, sd) in [(Face::Right, "r"), (Face::Left, "l")] {
                b.panel(
                    &format!("wheelhouse_side_{sd}"),
                    Mat::Glass,
                    wh,
                    face,
                    [
                        hz0 + hl - wl + 1.0,
                        d + hh * 1.35,
                        hz0 + hl - 1.0,
                        d + hh * 1.7,
                    ],
                    0.4,
                    0.25,
                );
            }
            b.cuboid(
                "wheelhouse_roof",
                Mat::Dark,
                [-hw * 0.95, d + hh * 1.8, hz0 + hl - wl - 0.8],
                [hw * 0.95, d + hh * 1.8 + 1.0, hz0 + hl + 1.2],
            );
            let fr = b.r(0.05, 0.07) * len;
            let fh = b.r(0.1, 0.15) * len;
            funnel(b, "funnel", 0.0, hz0 - 0.08 * len, d + hh, fr, fh);
            // Tyre fenders hanging on both sides.
            let nf = b.int(2, 4);
            for (face, sd) in [(Face::Right, "r"), (Face::Left, "l")] {
                for i in 0..nf {
                    let z = h.z0
                        + 0.15 * len
                        + (h.zb - h.z0 - 0.2 * len) * i as f64 / (nf - 1).max(1) as f64;
                    b.on_face(
                        &format!("fender_{i}{sd}"),
                        Mat::Dark,
                        h.top,
                        face,
                        Profile::holed(
                            Profile::circle([z, h.deck - 0.3 * side], 0.16 * side),
                            Profile::circle([z, h.deck - 0.3 * side], 0.07 * side),
                        ),
                        0.8,
                    );
                }
            }
        }
    }
    if b.chance(0.4) {
        // An anchor plate at the bow.
        let z = h.zb + 0.35 * (h.z1 - h.zb);
        for (face, sd) in [(Face::Right, "r"), (Face::Left, "l")] {
            b.knob(
                &format!("hawse_{sd}"),
                Mat::Dark,
                h.top,
                face,
                [z, h.deck - 0.25 * side],
                0.08 * side,
                0.25,
            );
        }
    }
}

/// A triangular sail in the plane x = 0, as seen from the right: luff along the mast at
/// `z_luff` from `y0` to `y_head`, foot to `z_clew`.
fn sail_profile(z_luff: f64, z_clew: f64, y0: f64, y_clew: f64, y_head: f64) -> Vec<[f64; 2]> {
    if z_clew < z_luff {
        vec![[z_clew, y_clew], [z_luff, y0], [z_luff, y_head]]
    } else {
        vec![[z_luff, y0], [z_clew, y_clew], [z_luff, y_head]]
    }
}

/// A sailboat: a hull with a deck, one or two masts with a mainsail on a boom, a jib,
/// an optional cabin, a flag and stripes on the sails.
fn sailboat(b: &mut Builder) {
    let rig = b.pick(&["sloop", "sloop", "cat", "ketch"]);
    let len = b.r(50.0, 68.0);
    let w = b.r(0.14, 0.19) * len;
    let keel = b.r(0.05, 0.08) * len;
    let side = b.r(0.08, 0.12) * len;
    let flare = b.r(1.05, 1.15);
    let bow_f = b.r(0.3, 0.45);
    let stern_f = if b.chance(0.4) { b.r(0.05, 0.12) } else { 0.0 };
    let k = b.r(1.6, 2.4);
    let hull_mat = b.pick(&[Mat::Main, Mat::Main, Mat::Light, Mat::Wood, Mat::Second]);
    let keel_mat = b.pick(&[hull_mat, Mat::Second, Mat::Dark, RED]);
    let h = hull(
        b, hull_mat, keel_mat, len, w, keel, side, flare, bow_f, stern_f, k,
    );
    let deck_mat = b.pick(&[Mat::Wood, Mat::Light, Mat::Wood]);
    deck(b, &h, deck_mat, 0.8, bow_f, stern_f, k);
    let d = h.deck + 0.3;
    if b.chance(0.5) {
        let sh = b.r(0.1, 0.2) * side;
        let m = b.pick(&[Mat::Accent, Mat::White, Mat::Second]);
        side_stripe(b, &h, m, h.deck - 0.3 * side - sh, h.deck - 0.3 * side);
    }
    let top = b.r(92.0, 100.0);
    let zm = h.z0 + b.r(0.52, 0.62) * len;
    let sail_mat = b.pick(&[Mat::Light, Mat::Light, Mat::Main, Mat::Accent]);
    b.cylinder(
        "mast",
        Mat::WoodDark,
        Axis::Y,
        [0.0, d + (top - d) / 2.0, zm],
        0.8,
        top - d,
    );
    let boom_y = d + b.r(0.05, 0.09) * len;
    let boom = b.r(0.4, 0.55) * len * if rig == "cat" { 1.2 } else { 1.0 };
    b.cylinder(
        "boom",
        Mat::WoodDark,
        Axis::Z,
        [0.0, boom_y, zm - boom / 2.0],
        0.6,
        boom,
    );
    let main = b.prism(
        "mainsail",
        sail_mat,
        Axis::X,
        sail_profile(
            zm - 0.9,
            zm - boom + 1.0,
            boom_y + 0.6,
            boom_y + 0.6,
            top - 2.0,
        ),
        -0.25,
        0.25,
    );
    let stripe_mat = b.pick(&[Mat::Accent, Mat::Second, Mat::Main]);
    let stripe_mat = if stripe_mat == sail_mat {
        Mat::Accent
    } else {
        stripe_mat
    };
    if b.chance(0.5) {
        // A band across the mainsail on both sides.
        let (y0, y_top) = (boom_y + 0.6, top - 2.0);
        let ya = y0 + b.r(0.15, 0.35) * (y_top - y0);
        let yb = ya + b.r(0.06, 0.12) * (y_top - y0);
        let zs = |y: f64| zm - 0.9 - (boom - 1.9) * (y_top - y) / (y_top - y0);
        let band = vec![[zs(ya), ya], [zm - 0.9, ya], [zm - 0.9, yb], [zs(yb), yb]];
        for (face, sd) in [(Face::Right, "r"), (Face::Left, "l")] {
            b.on_face(
                &format!("sail_band_{sd}"),
                stripe_mat,
                main,
                face,
                Profile::Polygon(band.clone()),
                0.15,
            );
        }
    }
    if rig != "cat" {
        // The jib, from the bow to high on the mast.
        let head = d + b.r(0.75, 0.9) * (top - d);
        let tack = [h.z1 - 0.06 * len, d + 0.5];
        let clew = [zm + 1.2, d + b.r(1.0, 4.0)];
        let jib_mat = b.pick(&[sail_mat, sail_mat, stripe_mat]);
        b.prism(
            "jib",
            jib_mat,
            Axis::X,
            vec![clew, tack, [zm + 1.0, head]],
            -0.25,
            0.25,
        );
    }
    if rig == "ketch" {
        // A smaller mizzen mast and sail aft.
        let zz = h.z0 + b.r(0.12, 0.2) * len;
        let mt = d + b.r(0.5, 0.65) * (top - d);
        b.cylinder(
            "mizzen_mast",
            Mat::WoodDark,
            Axis::Y,
            [0.0, d + (mt - d) / 2.0, zz],
            0.6,
            mt - d,
        );
        let mb = 0.22 * len;
        b.prism(
            "mizzen_sail",
            sail_mat,
            Axis::X,
            sail_profile(zz - 0.7, zz - mb, boom_y + 0.6, boom_y + 0.6, mt - 1.5),
            -0.25,
            0.25,
        );
    }
    if b.chance(0.6) {
        // A pennant at the masthead.
        let fl = b.r(4.0, 8.0);
        let fm = b.pick(&[Mat::Accent, RED, Mat::Main]);
        b.prism(
            "flag",
            fm,
            Axis::X,
            vec![[zm, top - 3.5], [zm - fl, top - 2.2], [zm, top - 0.8]],
            -0.2,
            0.2,
        );
    }
    if b.chance(0.55) {
        // A low cabin behind the mast with portholes.
        let cl = b.r(0.2, 0.3) * len;
        let cz1 = zm - 1.5;
        let ch = b.r(0.05, 0.08) * len;
        let cw = 0.7 * w;
        let cab_mat = b.pick(&[Mat::Light, Mat::Wood, hull_mat]);
        let cab = b.prism(
            "cabin",
            cab_mat,
            Axis::X,
            vec![
                [cz1 - cl, d],
                [cz1, d],
                [cz1 - 0.2 * cl, d + ch],
                [cz1 - cl, d + ch],
            ],
            -cw,
            cw,
        );
        side_windows(
            b,
            cab,
            "porthole",
            2,
            cz1 - cl + 1.0,
            cz1 - 0.25 * cl,
            d + 0.25 * ch,
            d + 0.75 * ch,
            true,
        );
    }
    if b.chance(0.4) {
        // The rudder at the stern.
        let rh = keel + 0.4 * side;
        b.prism(
            "rudder",
            Mat::Dark,
            Axis::X,
            vec![
                [h.z0 + 0.5, 0.2 * keel],
                [h.z0 + 2.5, 0.2 * keel],
                [h.z0 + 1.5, rh],
                [h.z0 - 0.5, rh],
            ],
            -0.5,
            0.5,
        );
    }
}

/// A plan pointed at both ends, `(x, z)`: half-width `w`, half-length `l`.
fn lens(w: f64, l: f64, k: f64) -> Vec<[f64; 2]> {
    let n = 10;
    let mut pts = Vec::new();
    for i in 0..=2 * n {
        let s = -1.0 + i as f64 / n as f64;
        pts.push([w * (1.0 - s.abs().powf(k)), l * s]);
    }
    for i in 1..2 * n {
        let s = 1.0 - i as f64 / n as f64;
        pts.push([-w * (1.0 - s.abs().powf(k)), l * s]);
    }
    pts
}

/// A canoe (open, with thwarts and a paddle) or a kayak (decked, with a cockpit and a
/// double paddle): a long narrow hull pointed at both ends, its ends rising.
fn canoe(b: &mut Builder) {
    let kayak = b.chance(0.3);
    let len = b.r(90.0, 100.0);
    let w = b.r(0.07, 0.09) * len * if kayak { 0.85 } else { 1.0 };
    let depth = b.r(0.065, 0.09) * len * if kayak { 0.8 } else { 1.0 };
    let flare = b.r(1.08, 1.18);
    let k = b.r(1.6, 2.2);
    let hull_mat = if kayak {
        b.pick(&[
            Mat::Accent,
            Mat::Main,
            Mat::Fixed(clipflip_geom::Rgba::rgb(0xF4, 0x90, 0x0C)),
        ])
    } else {
        b.pick(&[Mat::Main, Mat::Wood, Mat::Accent, Mat::Main])
    };
    // The bottom, narrower, under the flaring sides.
    let yb = 0.4 * depth;
    let (lt, wt) = (len / 2.0 - 2.0, w);
    let (lm, wm) = (lt / flare, wt / flare);
    let bottom_shrink = 0.6;
    let bottom_mat = b.pick(&[hull_mat, hull_mat, Mat::Second]);
    b.solid(
        "bottom",
        bottom_mat,
        Solid::Prism {
            axis: Axis::Y,
            profile: Profile::Polygon(lens(wm * bottom_shrink, lm * bottom_shrink, k)),
            lo: 0.0,
            hi: yb,
            taper: 1.0 / bottom_shrink,
        },
    );
    let sides = b.solid(
        "hull",
        hull_mat,
        Solid::Prism {
            axis: Axis::Y,
            profile: Profile::Polygon(lens(wm, lm, k)),
            lo: yb,
            hi: depth,
            taper: flare,
        },
    );
    // The rising stems at both ends.
    let rise = b.r(0.25, 0.6) * depth;
    let sl = b.r(0.06, 0.1) * len;
    let stem_mat = b.pick(&[hull_mat, Mat::Second, Mat::WoodDark]);
    let stem = b.prism(
        "stem_bow",
        stem_mat,
        Axis::X,
        vec![
            [lt - sl, depth * 0.6],
            [lt - 0.3 * sl, depth * 0.5],
            [lt + 2.0, depth + rise * 0.7],
            [lt + 1.5, depth + rise],
            [lt - 0.4 * sl, depth + rise * 0.45],
            [lt - sl, depth],
        ],
        -0.6,
        0.6,
    );
    b.mirror(stem, "stem_stern", Axis::Z, 0.0);
    if kayak {
        // A deck over the hull with a cockpit opening and its rim.
        b.on_face(
            "deck",
            hull_mat,
            sides,
            Face::Top,
            Profile::Polygon(lens(wt - 0.3, lt - 0.5, k)),
            0.3,
        );
        let cr = b.r(0.55, 0.75) * w;
        let cl = b.r(0.1, 0.14) * len;
        let cz = b.r(-0.05, 0.02) * len;
        b.elliptic_cylinder(
            "cockpit_rim",
            Mat::Dark,
            Axis::Y,
            [0.0, depth + 0.8, cz],
            [cr, cl / 2.0],
            1.6,
        );
        b.elliptic_cylinder(
            "cockpit",
            Mat::Fixed(clipflip_geom::Rgba::rgb(0x14, 0x17, 0x1A)),
            Axis::Y,
            [0.0, depth + 1.0, cz],
            [cr * 0.8, cl / 2.0 * 0.85],
            1.7,
        );
        // A double paddle lying across the cockpit.
        let pl = b.r(0.5, 0.7) * len;
        let pz = cz + cl * 0.3;
        let py = depth + 2.5;
        let paddle_mat = b.pick(&[Mat::Dark, Mat::Light, Mat::Metal]);
        let blade_mat = b.pick(&[Mat::Main, Mat::Dark, Mat::Light]);
        b.cylinder("paddle_shaft", paddle_mat, Axis::X, [0.0, py, pz], 0.6, pl);
        let bl = b.r(0.1, 0.14) * len;
        let bw = b.r(0.35, 0.5) * bl;
        let blade = b.rounded(
            "paddle_blade_r",
            blade_mat,
            Axis::Y,
            [pl / 2.0 - 1.0, py - 0.3, pz - bw / 2.0],
            [pl / 2.0 + bl, py + 0.3, pz + bw / 2.0],
            bw * 0.45,
        );
        b.mirror_x(blade, "paddle_blade_l");
    } else {
        // The inside, thwarts and a gunwale stripe.
        let inner = b.pick(&[Mat::WoodDark, Mat::Second, Mat::Wood]);
        b.on_face(
            "inside",
            inner,
            sides,
            Face::Top,
            Profile::Polygon(lens(wt - 1.2, lt - 3.0, k)),
            0.2,
        );
        let n = b.int(2, 3);
        let thwart_mat = b.pick(&[Mat::Wood, Mat::WoodDark, Mat::Light]);
        for i in 0..n {
            let f = -0.3 + 0.6 * i as f64 / (n - 1) as f64;
            let z = f * lt;
            let half = wt * (1.0 - f.abs().powf(k)) - 0.6;
            b.cuboid(
                &format!("thwart_{i}"),
                thwart_mat,
                [-half, depth - 1.2, z - 1.5],
                [half, depth + 0.5, z + 1.5],
            );
        }
        if b.chance(0.6) {
            let sm = b.pick(&[Mat::White, Mat::Accent, Mat::Second, Mat::Light]);
            let sy = depth - b.r(0.15, 0.3) * depth;
            let sh = b.r(0.08, 0.14) * depth;
            for (face, sd) in [(Face::Right, "r"), (Face::Left, "l")] {
                b.panel(
                    &format!("stripe_{sd}"),
                    sm,
                    sides,
                    face,
                    [-0.35 * lt, sy - sh, 0.35 * lt, sy],
                    0.0,
                    0.25,
                );
            }
        }
        if b.chance(0.7) {
            // A paddle lying in the canoe or across it.
            let paddle_mat = b.pick(&[Mat::Wood, Mat::WoodDark]);
            let pl = b.r(0.45, 0.6) * len;
            let bl = b.r(0.3, 0.4) * pl;
            let bw = b.r(0.08, 0.1) * pl;
            let py = depth + 1.3;
            if b.chance(0.5) {
                let px = b.r(-0.3, 0.3) * w;
                let pz = b.r(-0.1, 0.1) * len;
                b.cylinder(
                    "paddle_shaft",
                    paddle_mat,
                    Axis::Z,
                    [px, py, pz + bl / 2.0],
                    0.6,
                    pl - bl,
                );
                b.rounded(
                    "paddle_blade",
                    paddle_mat,
                    Axis::Y,
                    [px - bw / 2.0, py - 0.4, pz - pl / 2.0 + bl / 2.0],
                    [px + bw / 2.0, py + 0.4, pz - pl / 2.0 + 1.5 * bl],
                    bw * 0.45,
                );
            } else {
                let pz = b.r(0.1, 0.25) * lt;
                b.cylinder(
                    "paddle_shaft",
                    paddle_mat,
                    Axis::X,
                    [-bl / 2.0, py, pz],
                    0.6,
                    pl - bl,
                );
                b.rounded(
                    "paddle_blade",
                    paddle_mat,
                    Axis::Y,
                    [pl / 2.0 - bl - 0.5, py - 0.4, pz - bw / 2.0],
                    [pl / 2.0, py + 0.4, pz + bw / 2.0],
                    bw * 0.45,
                );
            }
        }
    }
}
