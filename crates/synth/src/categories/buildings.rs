//! Buildings: houses (more to come: barns, shops, towers, castles).

use crate::object::{Builder, Face};
use crate::palette::{Mat, Theme};
use crate::solid::Axis;

use super::Category;

pub(super) const CATEGORIES: &[Category] =
    &[Category::new("house", "buildings", Theme::Building, house)];

/// A house: walls, a gable roof (along X or Z) with overhangs, a door, windows on the
/// front, the sides and the back, an optional chimney and steps.
fn house(b: &mut Builder) {
    let w = b.r(50.0, 90.0);
    let d = b.r(36.0, 70.0);
    let h = b.r(30.0, 55.0);
    let walls = b.cuboid(
        "walls",
        Mat::Main,
        [-w / 2.0, 0.0, -d / 2.0],
        [w / 2.0, h, d / 2.0],
    );
    let roof_h = b.r(14.0, 32.0);
    let over = b.r(0.0, 5.0);
    let roof_mat = b.pick(&[Mat::Accent, Mat::Second, Mat::Dark, Mat::WoodDark]);
    if b.chance(0.65) {
        // Ridge along X: the gable ends face the sides.
        b.prism(
            "roof",
            roof_mat,
            Axis::X,
            vec![[-d / 2.0 - over, h], [d / 2.0 + over, h], [0.0, h + roof_h]],
            -w / 2.0 - over,
            w / 2.0 + over,
        );
    } else {
        // Ridge along Z: the gable faces the front.
        b.prism(
            "roof",
            roof_mat,
            Axis::Z,
            vec![[-w / 2.0 - over, h], [w / 2.0 + over, h], [0.0, h + roof_h]],
            -d / 2.0 - over,
            d / 2.0 + over,
        );
    }
    if b.chance(0.5) {
        let cx = b.r(-0.3, 0.3) * w;
        let cz = b.r(-0.2, 0.2) * d;
        let cs = b.r(5.0, 9.0);
        let ch = b.r(0.6, 1.1) * roof_h;
        b.cuboid(
            "chimney",
            Mat::Second,
            [cx - cs / 2.0, h, cz - cs / 2.0],
            [cx + cs / 2.0, h + ch, cz + cs / 2.0],
        );
    }
    // The door on the front wall.
    let dw = b.r(9.0, 15.0);
    let dh = b.r(0.45, 0.7) * h;
    let dx = b.r(-0.25, 0.25) * w;
    let door_mat = b.pick(&[Mat::Wood, Mat::WoodDark, Mat::Accent]);
    let door = b.panel(
        "door",
        door_mat,
        walls,
        Face::Front,
        [dx - dw / 2.0, 0.0, dx + dw / 2.0, dh],
        0.0,
        1.0,
    );
    if b.chance(0.5) {
        b.knob(
            "doorknob",
            Mat::Metal,
            door,
            Face::Front,
            [dx + 0.3 * dw, 0.5 * dh],
            0.9,
            0.5,
        );
    }
    if b.chance(0.3) {
        b.cuboid(
            "step",
            Mat::Light,
            [dx - dw / 2.0 - 2.0, 0.0, d / 2.0],
            [dx + dw / 2.0 + 2.0, 2.5, d / 2.0 + 4.0],
        );
    }
    // Windows: a row on each wall, avoiding the door.
    let ws = b.r(7.0, 13.0);
    let wy = b.r(0.45, 0.6) * h;
    let framed = b.chance(0.5);
    let frame = b.pick(&[Mat::White, Mat::Light, Mat::WoodDark]);
    let window = |b: &mut Builder, name: &str, face: Face, a: f64| {
        let rect = [a - ws / 2.0, wy - ws / 2.0, a + ws / 2.0, wy + ws / 2.0];
        if framed {
            let f = b.panel(
                &format!("{name}_frame"),
                frame,
                walls,
                face,
                [rect[0] - 1.2, rect[1] - 1.2, rect[2] + 1.2, rect[3] + 1.2],
                0.0,
                0.6,
            );
            b.panel(name, Mat::Glass, f, face, rect, 0.0, 0.4);
        } else {
            b.panel(name, Mat::Glass, walls, face, rect, 0.0, 0.6);
        }
    };
    let n_front = b.int(1, 3);
    for k in 0..n_front {
        let a = -w / 2.0 + (k as f64 + 0.5) * w / n_front as f64;
        if (a - dx).abs() < dw / 2.0 + ws / 2.0 + 1.0 {
            continue;
        }
        window(b, &format!("window_front_{k}"), Face::Front, a);
    }
    for (face, side) in [(Face::Right, "right"), (Face::Left, "left")] {
        let n = b.int(0, 2);
        for k in 0..n {
            let a = -d / 2.0 + (k as f64 + 0.5) * d / n as f64;
            window(b, &format!("window_{side}_{k}"), face, a);
        }
    }
    let n_back = b.int(0, 3);
    for k in 0..n_back {
        let a = -w / 2.0 + (k as f64 + 0.5) * w / n_back as f64;
        window(b, &format!("window_back_{k}"), Face::Back, a);
    }
    if b.chance(0.3) {
        // A lawn or a base under the house.
        b.cuboid(
            "ground",
            Mat::Fixed(clipflip_geom::Rgba::rgb(0x77, 0xB2, 0x55)),
            [-w / 2.0 - 6.0, -2.0, -d / 2.0 - 6.0],
            [w / 2.0 + 6.0, 0.0, d / 2.0 + 6.0],
        );
    }
}
