//! The catalogue of generated cases: furniture, vehicles, buildings and appliances drawn
//! from the front, the top and the side, each built as an extrusion assembly the way a
//! person would model it, with the annotations a person would give.

use clipflip_geom::View;

use super::spec::{CaseSpec, PartSpec as P, Shape as S};

/// Every generated case, in index order.
pub fn catalog() -> Vec<CaseSpec> {
    vec![
        dining_table(),
        bookshelf(),
        sofa(),
        bed(),
        desk(),
        car(),
        bus(),
        bicycle(),
        boat(),
        house(),
        castle(),
        barn(),
        fridge(),
        washer(),
        tv(),
        stove(),
    ]
}

fn case(name: &'static str, category: &'static str, view: View, parts: Vec<P>) -> CaseSpec {
    CaseSpec {
        name,
        category,
        view,
        parts,
        same_thickness: Vec::new(),
        same_depth: Vec::new(),
        in_front: Vec::new(),
    }
}

fn dining_table() -> CaseSpec {
    let mut c = case(
        "dining_table_front",
        "furniture",
        View::Front,
        vec![
            P::new(
                "top",
                "#8D6E63",
                S::round_rect(8.0, 38.0, 84.0, 6.0, 1.0),
                -26.0,
                26.0,
            ),
            P::new(
                "apron",
                "#6D4C41",
                S::rect(16.0, 44.0, 68.0, 6.0),
                -20.0,
                20.0,
            ),
            P::new(
                "leg_l",
                "#5D4037",
                S::rect(14.0, 44.0, 5.0, 46.0),
                16.0,
                21.0,
            )
            .copy(-21.0, -16.0),
            P::new(
                "leg_r",
                "#5D4037",
                S::rect(81.0, 44.0, 5.0, 46.0),
                16.0,
                21.0,
            )
            .copy(-21.0, -16.0)
            .translate(10.0, 5.0),
        ],
    );
    c.same_thickness = vec![vec!["leg_l", "leg_r"]];
    c.same_depth = vec![vec!["leg_l@0", "leg_r@0"], vec!["leg_l@1", "leg_r@1"]];
    c
}

fn bookshelf() -> CaseSpec {
    let mut c = case(
        "bookshelf_front",
        "furniture",
        View::Front,
        vec![
            P::new(
                "back",
                "#A1887F",
                S::rect(20.0, 10.0, 60.0, 80.0),
                -15.0,
                -13.0,
            ),
            P::new(
                "side_l",
                "#6D4C41",
                S::rect(16.0, 8.0, 4.0, 84.0),
                -15.0,
                15.0,
            ),
            P::new(
                "side_r",
                "#6D4C41",
                S::rect(80.0, 8.0, 4.0, 84.0),
                -15.0,
                15.0,
            )
            .scale(2.0),
            P::new("top", "#795548", S::rect(14.0, 5.0, 72.0, 4.0), -16.0, 16.0),
            P::new(
                "shelf_a",
                "#795548",
                S::rect(20.0, 34.0, 60.0, 3.0),
                -13.0,
                13.0,
            ),
            P::new(
                "shelf_b",
                "#795548",
                S::rect(20.0, 60.0, 60.0, 3.0),
                -13.0,
                13.0,
            )
            .path(),
            P::new(
                "bottom",
                "#795548",
                S::rect(20.0, 86.0, 60.0, 4.0),
                -13.0,
                13.0,
            ),
            P::new(
                "book_a",
                "#E53935",
                S::rect(24.0, 14.0, 6.0, 20.0),
                -12.0,
                6.0,
            ),
            P::new(
                "book_b",
                "#1E88E5",
                S::rect(31.0, 17.0, 5.0, 17.0),
                -12.0,
                4.0,
            )
            .path(),
            P::new(
                "book_c",
                "#43A047",
                S::polygon(&[[38.0, 34.0], [43.0, 34.0], [50.0, 18.0], [45.0, 16.0]]),
                -11.0,
                5.0,
            ),
            P::new(
                "book_d",
                "#FDD835",
                S::rect(60.0, 40.0, 8.0, 20.0),
                -12.0,
                8.0,
            )
            .translate(10.0, 5.0),
            P::new(
                "vase",
                "#26A69A",
                S::ellipse(45.0, 52.0, 5.0, 8.0),
                -5.0,
                5.0,
            ),
        ],
    );
    c.same_thickness = vec![
        vec!["side_l", "side_r"],
        vec!["shelf_a", "shelf_b", "bottom"],
    ];
    c.same_depth = vec![vec!["side_l", "side_r", "shelf_a", "shelf_b"]];
    c
}

fn sofa() -> CaseSpec {
    let mut c = case(
        "sofa_front",
        "furniture",
        View::Front,
        vec![
            P::new(
                "backrest",
                "#5C6BC0",
                S::round_rect(14.0, 28.0, 72.0, 30.0, 4.0),
                -18.0,
                -6.0,
            ),
            P::new(
                "cushion_l",
                "#7986CB",
                S::round_rect(22.0, 34.0, 26.0, 20.0, 4.0),
                -8.0,
                -2.0,
            ),
            P::new(
                "cushion_r",
                "#7986CB",
                S::round_rect(52.0, 34.0, 26.0, 20.0, 4.0),
                -8.0,
                -2.0,
            )
            .translate(10.0, 5.0),
            P::new(
                "seat",
                "#3F51B5",
                S::round_rect(18.0, 52.0, 64.0, 14.0, 3.0),
                -14.0,
                16.0,
            ),
            P::new(
                "base",
                "#303F9F",
                S::rect(12.0, 66.0, 76.0, 8.0),
                -16.0,
                16.0,
            ),
            P::new(
                "arm_l",
                "#3949AB",
                S::round_rect(8.0, 40.0, 14.0, 34.0, 4.0),
                -18.0,
                18.0,
            ),
            P::new(
                "arm_r",
                "#3949AB",
                S::round_rect(78.0, 40.0, 14.0, 34.0, 4.0),
                -18.0,
                18.0,
            )
            .path(),
            P::new(
                "foot_l",
                "#4E342E",
                S::rect(14.0, 74.0, 5.0, 6.0),
                10.0,
                15.0,
            )
            .copy(-15.0, -10.0),
            P::new(
                "foot_r",
                "#4E342E",
                S::rect(81.0, 74.0, 5.0, 6.0),
                10.0,
                15.0,
            )
            .copy(-15.0, -10.0),
        ],
    );
    c.same_thickness = vec![
        vec!["cushion_l", "cushion_r"],
        vec!["arm_l", "arm_r"],
        vec!["foot_l", "foot_r"],
    ];
    c.same_depth = vec![
        vec!["arm_l", "arm_r"],
        vec!["foot_l@0", "foot_r@0"],
        vec!["foot_l@1", "foot_r@1"],
    ];
    c
}

fn bed() -> CaseSpec {
    let mut c = case(
        "bed_right",
        "furniture",
        View::Right,
        vec![
            P::new(
                "headboard",
                "#795548",
                S::round_rect(8.0, 30.0, 6.0, 56.0, 2.0),
                -24.0,
                24.0,
            ),
            P::new(
                "footboard",
                "#795548",
                S::rect(86.0, 50.0, 5.0, 36.0),
                -24.0,
                24.0,
            ),
            P::new(
                "mattress",
                "#ECEFF1",
                S::round_rect(12.0, 52.0, 76.0, 12.0, 3.0),
                -22.0,
                22.0,
            )
            .path(),
            P::new(
                "frame",
                "#8D6E63",
                S::rect(12.0, 64.0, 76.0, 8.0),
                -23.0,
                23.0,
            ),
            P::new(
                "pillow",
                "#FFFFFF",
                S::ellipse(22.0, 48.0, 9.0, 5.0),
                4.0,
                16.0,
            )
            .copy(-16.0, -4.0),
            P::new(
                "blanket",
                "#EF5350",
                S::polygon(&[[42.0, 49.0], [89.0, 49.0], [89.0, 68.0], [45.0, 68.0]]),
                -25.0,
                25.0,
            ),
            P::new("leg", "#5D4037", S::rect(14.0, 72.0, 4.0, 10.0), 18.0, 22.0).copy(-22.0, -18.0),
            P::new(
                "leg_b",
                "#5D4037",
                S::rect(82.0, 72.0, 4.0, 10.0),
                18.0,
                22.0,
            )
            .copy(-22.0, -18.0)
            .scale(2.0),
        ],
    );
    c.same_thickness = vec![vec!["headboard", "footboard"], vec!["leg", "leg_b"]];
    c.same_depth = vec![vec!["leg@0", "leg_b@0"], vec!["leg@1", "leg_b@1"]];
    c
}

fn desk() -> CaseSpec {
    case(
        "desk_top",
        "furniture",
        View::Top,
        vec![
            P::new(
                "desk",
                "#A1887F",
                S::rect(8.0, 30.0, 84.0, 44.0),
                44.0,
                48.0,
            ),
            P::new(
                "paper",
                "#FAFAFA",
                S::polygon(&[[60.0, 62.0], [76.0, 60.0], [78.0, 70.0], [62.0, 72.0]]),
                48.0,
                48.5,
            ),
            P::new(
                "monitor_base",
                "#455A64",
                S::ellipse(50.0, 40.0, 8.0, 4.0),
                48.0,
                49.0,
            ),
            P::new(
                "keyboard",
                "#37474F",
                S::round_rect(34.0, 52.0, 32.0, 9.0, 1.0),
                48.0,
                50.0,
            ),
            P::new(
                "lamp_base",
                "#FFB300",
                S::circle(16.0, 40.0, 5.0),
                48.0,
                50.0,
            )
            .path(),
            P::new(
                "mouse",
                "#263238",
                S::ellipse(74.0, 56.0, 3.0, 4.5),
                48.0,
                51.0,
            ),
            P::new("mug", "#D84315", S::circle(84.0, 46.0, 4.0), 48.0, 58.0).translate(10.0, 5.0),
            P::new(
                "lamp_arm",
                "#FFA000",
                S::polygon(&[[15.0, 39.0], [19.0, 41.0], [26.0, 54.0], [22.0, 56.0]]),
                60.0,
                62.0,
            ),
            P::new(
                "lamp_head",
                "#FFCA28",
                S::ellipse(24.0, 57.0, 5.0, 3.5),
                58.0,
                66.0,
            ),
            P::new(
                "monitor",
                "#212121",
                S::rect(30.0, 34.0, 40.0, 3.0),
                49.0,
                75.0,
            ),
        ],
    )
}

fn car() -> CaseSpec {
    let mut c = case(
        "car_right",
        "vehicle",
        View::Right,
        vec![
            P::new(
                "body",
                "#E53935",
                S::polygon(&[
                    [6.0, 60.0],
                    [10.0, 48.0],
                    [30.0, 44.0],
                    [40.0, 32.0],
                    [68.0, 32.0],
                    [80.0, 44.0],
                    [94.0, 48.0],
                    [96.0, 60.0],
                    [92.0, 66.0],
                    [8.0, 66.0],
                ]),
                -18.0,
                18.0,
            )
            .path(),
            P::new(
                "window_f",
                "#B3E5FC",
                S::polygon(&[[42.0, 35.0], [54.0, 35.0], [54.0, 44.0], [34.0, 44.0]]),
                18.0,
                18.8,
            ),
            P::new(
                "window_r",
                "#B3E5FC",
                S::polygon(&[[57.0, 35.0], [67.0, 35.0], [76.0, 44.0], [57.0, 44.0]]),
                18.0,
                18.8,
            )
            .translate(10.0, 5.0),
            P::new("wheel_f", "#212121", S::circle(26.0, 66.0, 9.0), 10.0, 17.0).copy(-17.0, -10.0),
            P::new("wheel_r", "#212121", S::circle(76.0, 66.0, 9.0), 10.0, 17.0)
                .copy(-17.0, -10.0)
                .path(),
            P::new("hub_f", "#BDBDBD", S::circle(26.0, 66.0, 4.0), 17.0, 18.5).copy(-18.5, -17.0),
            P::new("hub_r", "#BDBDBD", S::circle(76.0, 66.0, 4.0), 17.0, 18.5).copy(-18.5, -17.0),
            P::new(
                "bumper",
                "#9E9E9E",
                S::round_rect(90.0, 56.0, 7.0, 6.0, 2.0),
                -17.0,
                17.0,
            ),
            P::new(
                "light",
                "#FFF59D",
                S::ellipse(93.0, 51.0, 2.0, 2.5),
                12.0,
                18.5,
            ),
        ],
    );
    c.same_thickness = vec![vec!["wheel_f", "wheel_r"], vec!["hub_f", "hub_r"]];
    c.same_depth = vec![
        vec!["wheel_f@0", "wheel_r@0"],
        vec!["wheel_f@1", "wheel_r@1"],
        vec!["hub_f@0", "hub_r@0"],
        vec!["hub_f@1", "hub_r@1"],
    ];
    c
}

fn bus() -> CaseSpec {
    let mut c = case(
        "bus_front",
        "vehicle",
        View::Front,
        vec![
            P::new(
                "body",
                "#FDD835",
                S::round_rect(14.0, 14.0, 72.0, 66.0, 5.0),
                -40.0,
                40.0,
            ),
            P::new(
                "windshield",
                "#81D4FA",
                S::round_rect(20.0, 22.0, 60.0, 26.0, 3.0),
                40.0,
                41.0,
            ),
            P::new(
                "sign",
                "#212121",
                S::rect(32.0, 16.0, 36.0, 4.0),
                40.0,
                40.8,
            ),
            P::new("light_l", "#FFF9C4", S::circle(24.0, 62.0, 4.0), 40.0, 41.5),
            P::new("light_r", "#FFF9C4", S::circle(76.0, 62.0, 4.0), 40.0, 41.5)
                .translate(10.0, 5.0),
            P::new(
                "grille",
                "#424242",
                S::rect(36.0, 58.0, 28.0, 8.0),
                40.0,
                41.0,
            ),
            P::new(
                "bumper",
                "#616161",
                S::rect(12.0, 72.0, 76.0, 6.0),
                38.0,
                43.0,
            ),
            P::new(
                "wheel_l",
                "#212121",
                S::rect(18.0, 74.0, 10.0, 16.0),
                22.0,
                32.0,
            )
            .copy(-32.0, -22.0),
            P::new(
                "wheel_r",
                "#212121",
                S::rect(72.0, 74.0, 10.0, 16.0),
                22.0,
                32.0,
            )
            .copy(-32.0, -22.0),
            P::new(
                "mirror_l",
                "#424242",
                S::polygon(&[
                    [6.0, 24.0],
                    [14.0, 24.0],
                    [14.0, 27.0],
                    [8.0, 40.0],
                    [6.0, 40.0],
                ]),
                34.0,
                37.0,
            ),
            P::new(
                "mirror_r",
                "#424242",
                S::polygon(&[
                    [86.0, 24.0],
                    [94.0, 24.0],
                    [94.0, 40.0],
                    [92.0, 40.0],
                    [86.0, 27.0],
                ]),
                34.0,
                37.0,
            )
            .path(),
        ],
    );
    c.same_thickness = vec![vec!["wheel_l", "wheel_r"], vec!["mirror_l", "mirror_r"]];
    c.same_depth = vec![
        vec!["wheel_l@0", "wheel_r@0"],
        vec!["wheel_l@1", "wheel_r@1"],
        vec!["mirror_l", "mirror_r"],
    ];
    c
}

fn bicycle() -> CaseSpec {
    let mut c = case(
        "bicycle_right",
        "vehicle",
        View::Right,
        vec![
            P::new(
                "wheel_f",
                "#263238",
                S::holed(S::circle(24.0, 66.0, 16.0), S::circle(24.0, 66.0, 13.0)),
                -1.5,
                1.5,
            ),
            P::new(
                "wheel_r",
                "#263238",
                S::holed(S::circle(78.0, 66.0, 16.0), S::circle(78.0, 66.0, 13.0)),
                -1.5,
                1.5,
            )
            .translate(10.0, 5.0),
            P::new(
                "frame",
                "#1976D2",
                S::holed(
                    S::polygon(&[[40.0, 44.0], [70.0, 44.0], [78.0, 66.0], [50.0, 68.0]]),
                    S::polygon(&[[44.0, 47.0], [67.0, 47.0], [72.0, 62.0], [52.0, 64.0]]),
                ),
                -1.0,
                1.0,
            ),
            P::new(
                "fork",
                "#1565C0",
                S::polygon(&[[22.0, 66.0], [26.0, 66.0], [42.0, 40.0], [38.0, 39.0]]),
                -2.0,
                2.0,
            ),
            P::new(
                "seat",
                "#3E2723",
                S::round_rect(62.0, 36.0, 14.0, 4.0, 2.0),
                -3.0,
                3.0,
            ),
            P::new(
                "seat_post",
                "#607D8B",
                S::rect(66.0, 40.0, 3.0, 6.0),
                -1.25,
                1.25,
            ),
            P::new(
                "handlebar",
                "#455A64",
                S::polygon(&[[34.0, 38.0], [44.0, 36.0], [45.0, 39.0], [35.0, 41.0]]),
                -12.0,
                12.0,
            ),
            P::new("pedal", "#37474F", S::rect(46.0, 66.0, 8.0, 3.0), 4.0, 6.0).copy(-6.0, -4.0),
            P::new("crank", "#90A4AE", S::circle(50.0, 67.0, 4.0), -2.0, 2.0).path(),
        ],
    );
    c.same_thickness = vec![vec!["wheel_f", "wheel_r"]];
    c.same_depth = vec![vec!["wheel_f", "wheel_r", "frame"]];
    c
}

fn boat() -> CaseSpec {
    case(
        "boat_top",
        "vehicle",
        View::Top,
        vec![
            P::new(
                "hull",
                "#ECEFF1",
                S::polygon(&[
                    [50.0, 4.0],
                    [64.0, 22.0],
                    [68.0, 50.0],
                    [66.0, 88.0],
                    [34.0, 88.0],
                    [32.0, 50.0],
                    [36.0, 22.0],
                ]),
                0.0,
                10.0,
            ),
            P::new(
                "deck",
                "#BCAAA4",
                S::polygon(&[
                    [50.0, 10.0],
                    [60.0, 24.0],
                    [63.0, 50.0],
                    [61.0, 84.0],
                    [39.0, 84.0],
                    [37.0, 50.0],
                    [40.0, 24.0],
                ]),
                10.0,
                11.0,
            )
            .path(),
            P::new(
                "motor",
                "#37474F",
                S::round_rect(44.0, 86.0, 12.0, 8.0, 2.0),
                2.0,
                12.0,
            ),
            P::new(
                "bench",
                "#8D6E63",
                S::rect(40.0, 74.0, 20.0, 4.0),
                11.0,
                13.0,
            ),
            P::new("buoy", "#FF7043", S::circle(50.0, 28.0, 3.0), 11.0, 13.0).scale(2.0),
            P::new(
                "windshield",
                "#80DEEA",
                S::polygon(&[[41.0, 40.0], [59.0, 40.0], [60.0, 45.0], [40.0, 45.0]]),
                11.0,
                16.0,
            ),
            P::new(
                "cabin",
                "#FAFAFA",
                S::round_rect(40.0, 44.0, 20.0, 24.0, 3.0),
                11.0,
                18.0,
            ),
        ],
    )
}

fn house() -> CaseSpec {
    let mut c = case(
        "house_front",
        "building",
        View::Front,
        vec![
            P::new(
                "chimney",
                "#6D4C41",
                S::rect(64.0, 16.0, 8.0, 22.0),
                -10.0,
                -2.0,
            ),
            P::new(
                "walls",
                "#FFE0B2",
                S::rect(18.0, 44.0, 64.0, 46.0),
                -25.0,
                25.0,
            ),
            P::new(
                "window_l",
                "#90CAF9",
                S::rect(24.0, 54.0, 14.0, 12.0),
                25.0,
                26.0,
            ),
            P::new(
                "window_r",
                "#90CAF9",
                S::rect(62.0, 54.0, 14.0, 12.0),
                25.0,
                26.0,
            )
            .scale(2.0),
            P::new(
                "door",
                "#8D6E63",
                S::round_rect(44.0, 64.0, 12.0, 26.0, 2.0),
                25.0,
                26.0,
            ),
            P::new(
                "roof",
                "#C62828",
                S::polygon(&[[10.0, 46.0], [50.0, 14.0], [90.0, 46.0]]),
                -28.0,
                28.0,
            ),
            P::new("attic", "#BBDEFB", S::circle(50.0, 34.0, 4.0), 28.0, 28.6),
            P::new(
                "step",
                "#9E9E9E",
                S::rect(40.0, 88.0, 20.0, 4.0),
                25.0,
                30.0,
            ),
        ],
    );
    c.same_thickness = vec![vec!["window_l", "window_r", "door"]];
    c.same_depth = vec![vec!["window_l", "window_r", "door"]];
    c
}

/// A wall from `x0` to `x1` whose top at `y` carries merlons `h` high and `w` wide.
fn crenellated(x0: f64, x1: f64, y: f64, h: f64, w: f64, bottom: f64) -> Vec<[f64; 2]> {
    let n = ((x1 - x0) / w).round() as usize | 1; // odd: merlons at both ends
    let step = (x1 - x0) / n as f64;
    let mut pts = vec![[x0, bottom]];
    for k in 0..n {
        let (a, b) = (x0 + k as f64 * step, x0 + (k + 1) as f64 * step);
        let top = if k % 2 == 0 { y - h } else { y };
        pts.push([a, top]);
        pts.push([b, top]);
    }
    pts.push([x1, bottom]);
    pts
}

fn castle() -> CaseSpec {
    let arch: Vec<[f64; 2]> = std::iter::once([42.0, 90.0])
        .chain((0..=12).map(|k| {
            let a = std::f64::consts::PI * (1.0 - k as f64 / 12.0);
            [50.0 + 8.0 * a.cos(), 72.0 - 8.0 * a.sin()]
        }))
        .chain(std::iter::once([58.0, 90.0]))
        .collect();
    let mut c = case(
        "castle_front",
        "building",
        View::Front,
        vec![
            P::new("pole", "#5D4037", S::rect(49.0, 8.0, 1.0, 16.0), -0.5, 0.5),
            P::new(
                "flag",
                "#D32F2F",
                S::polygon(&[[50.0, 8.0], [62.0, 12.0], [50.0, 16.0]]),
                -1.0,
                1.0,
            ),
            P::new(
                "keep",
                "#BDBDBD",
                S::Polygon(crenellated(22.0, 78.0, 30.0, 6.0, 5.0, 90.0)),
                -20.0,
                20.0,
            )
            .path(),
            P::new("gate", "#4E342E", S::Polygon(arch), 20.0, 21.0),
            P::new(
                "tower_l",
                "#9E9E9E",
                S::Polygon(crenellated(8.0, 26.0, 24.0, 5.0, 4.0, 90.0)),
                -10.0,
                22.0,
            ),
            P::new(
                "tower_r",
                "#9E9E9E",
                S::Polygon(crenellated(74.0, 92.0, 24.0, 5.0, 4.0, 90.0)),
                -10.0,
                22.0,
            )
            .translate(10.0, 5.0),
            P::new(
                "window_l",
                "#37474F",
                S::round_rect(14.0, 40.0, 6.0, 10.0, 3.0),
                22.0,
                22.5,
            ),
            P::new(
                "window_r",
                "#37474F",
                S::round_rect(80.0, 40.0, 6.0, 10.0, 3.0),
                22.0,
                22.5,
            ),
        ],
    );
    c.same_thickness = vec![vec!["tower_l", "tower_r"], vec!["window_l", "window_r"]];
    c.same_depth = vec![vec!["tower_l", "tower_r"], vec!["window_l", "window_r"]];
    c
}

fn barn() -> CaseSpec {
    let mut c = case(
        "barn_right",
        "building",
        View::Right,
        vec![
            P::new(
                "silo",
                "#B0BEC5",
                S::rect(84.0, 30.0, 12.0, 60.0),
                -10.0,
                2.0,
            ),
            // The dome's cap sits just proud of the silo's, so that it paints over it.
            P::new(
                "silo_top",
                "#78909C",
                S::ellipse(90.0, 30.0, 6.0, 4.0),
                -9.5,
                2.5,
            ),
            P::new(
                "walls",
                "#C62828",
                S::rect(20.0, 46.0, 60.0, 44.0),
                -35.0,
                35.0,
            ),
            P::new(
                "door",
                "#8E2424",
                S::rect(38.0, 62.0, 24.0, 28.0),
                35.0,
                36.0,
            ),
            P::new(
                "brace",
                "#FFFFFF",
                S::polygon(&[[39.0, 63.0], [42.0, 63.0], [61.0, 88.0], [58.0, 89.0]]),
                36.0,
                36.5,
            )
            .scale(2.0),
            P::new(
                "roof",
                "#5D4037",
                S::polygon(&[[14.0, 48.0], [50.0, 18.0], [86.0, 48.0]]),
                -38.0,
                38.0,
            )
            .path(),
            P::new(
                "loft",
                "#FFFFFF",
                S::rect(44.0, 30.0, 12.0, 10.0),
                38.0,
                38.6,
            ),
        ],
    );
    c.same_thickness = vec![vec!["silo", "silo_top"]];
    c
}

fn fridge() -> CaseSpec {
    let mut c = case(
        "fridge_front",
        "appliance",
        View::Front,
        vec![
            P::new(
                "body",
                "#CFD8DC",
                S::round_rect(24.0, 6.0, 52.0, 88.0, 3.0),
                -16.0,
                16.0,
            ),
            P::new(
                "door_top",
                "#ECEFF1",
                S::round_rect(26.0, 8.0, 48.0, 30.0, 2.0),
                16.0,
                18.0,
            ),
            P::new(
                "door_bottom",
                "#ECEFF1",
                S::round_rect(26.0, 40.0, 48.0, 50.0, 2.0),
                16.0,
                18.0,
            )
            .path(),
            P::new(
                "logo",
                "#90A4AE",
                S::ellipse(50.0, 12.0, 5.0, 1.5),
                18.0,
                18.3,
            ),
            P::new(
                "handle_top",
                "#78909C",
                S::rect(66.0, 16.0, 3.0, 16.0),
                18.0,
                21.0,
            ),
            P::new(
                "handle_bottom",
                "#78909C",
                S::rect(66.0, 46.0, 3.0, 22.0),
                18.0,
                21.0,
            )
            .translate(10.0, 5.0),
            P::new("foot", "#455A64", S::rect(28.0, 94.0, 6.0, 3.0), 12.0, 15.0).copy(-15.0, -12.0),
            P::new(
                "foot_r",
                "#455A64",
                S::rect(66.0, 94.0, 6.0, 3.0),
                12.0,
                15.0,
            )
            .copy(-15.0, -12.0),
        ],
    );
    c.same_thickness = vec![
        vec!["door_top", "door_bottom"],
        vec!["handle_top", "handle_bottom"],
        vec!["foot", "foot_r"],
    ];
    c.same_depth = vec![
        vec!["door_top", "door_bottom"],
        vec!["handle_top", "handle_bottom"],
        vec!["foot@0", "foot_r@0"],
        vec!["foot@1", "foot_r@1"],
    ];
    c
}

fn washer() -> CaseSpec {
    let mut c = case(
        "washer_front",
        "appliance",
        View::Front,
        vec![
            P::new(
                "body",
                "#FAFAFA",
                S::round_rect(18.0, 10.0, 64.0, 82.0, 4.0),
                -22.0,
                22.0,
            ),
            P::new(
                "panel",
                "#B0BEC5",
                S::rect(20.0, 12.0, 60.0, 12.0),
                22.0,
                23.0,
            ),
            P::new(
                "button_a",
                "#546E7A",
                S::rect(56.0, 16.0, 6.0, 4.0),
                23.0,
                24.0,
            ),
            P::new(
                "button_b",
                "#546E7A",
                S::rect(66.0, 16.0, 6.0, 4.0),
                23.0,
                24.0,
            )
            .scale(2.0),
            P::new("glass", "#4FC3F7", S::circle(50.0, 58.0, 16.0), 21.0, 24.0),
            P::new("knob", "#37474F", S::circle(30.0, 18.0, 4.0), 23.0, 26.0),
            P::new(
                "door_ring",
                "#90A4AE",
                S::holed(S::circle(50.0, 58.0, 22.0), S::circle(50.0, 58.0, 16.0)),
                22.0,
                26.0,
            ),
            P::new("foot", "#616161", S::rect(22.0, 92.0, 8.0, 4.0), 16.0, 20.0).copy(-20.0, -16.0),
            P::new(
                "foot_r",
                "#616161",
                S::rect(70.0, 92.0, 8.0, 4.0),
                16.0,
                20.0,
            )
            .copy(-20.0, -16.0),
        ],
    );
    c.same_thickness = vec![vec!["button_a", "button_b"], vec!["foot", "foot_r"]];
    c.same_depth = vec![
        vec!["button_a", "button_b"],
        vec!["foot@0", "foot_r@0"],
        vec!["foot@1", "foot_r@1"],
    ];
    c
}

fn tv() -> CaseSpec {
    case(
        "tv_front",
        "appliance",
        View::Front,
        vec![
            P::new(
                "neck",
                "#424242",
                S::rect(46.0, 66.0, 8.0, 12.0),
                -5.0,
                -1.0,
            ),
            P::new(
                "bezel",
                "#212121",
                S::round_rect(8.0, 14.0, 84.0, 52.0, 2.0),
                -2.0,
                2.0,
            ),
            P::new(
                "screen",
                "#1A237E",
                S::rect(12.0, 18.0, 76.0, 44.0),
                2.0,
                2.4,
            )
            .path(),
            P::new("led", "#76FF03", S::circle(86.0, 63.5, 1.0), 2.0, 2.5),
            P::new(
                "base",
                "#616161",
                S::round_rect(30.0, 78.0, 40.0, 5.0, 2.0),
                -14.0,
                14.0,
            ),
        ],
    )
}

fn stove() -> CaseSpec {
    let burner = |id, cx: f64, cy: f64, r: f64| {
        P::new(
            id,
            "#424242",
            S::holed(S::circle(cx, cy, r), S::circle(cx, cy, 0.6 * r)),
            45.0,
            46.0,
        )
    };
    let mut c = case(
        "stove_top",
        "appliance",
        View::Top,
        vec![
            P::new(
                "cabinet",
                "#ECEFF1",
                S::rect(10.0, 10.0, 80.0, 80.0),
                0.0,
                44.0,
            ),
            P::new(
                "glass",
                "#263238",
                S::round_rect(14.0, 14.0, 72.0, 60.0, 2.0),
                44.0,
                45.0,
            ),
            burner("burner_a", 32.0, 32.0, 10.0),
            burner("burner_b", 68.0, 32.0, 8.0),
            burner("burner_c", 32.0, 58.0, 8.0),
            burner("burner_d", 68.0, 58.0, 10.0),
            P::new("knob_a", "#9E9E9E", S::circle(22.0, 82.0, 3.5), 44.0, 48.0),
            P::new("knob_b", "#9E9E9E", S::circle(38.0, 82.0, 3.5), 44.0, 48.0).path(),
            P::new("knob_c", "#9E9E9E", S::circle(62.0, 82.0, 3.5), 44.0, 48.0),
            P::new("knob_d", "#9E9E9E", S::circle(78.0, 82.0, 3.5), 44.0, 48.0)
                .translate(10.0, 5.0),
            P::new(
                "pot_handle",
                "#212121",
                S::polygon(&[[77.0, 56.0], [90.0, 54.0], [90.0, 58.0], [77.0, 60.0]]),
                54.0,
                56.0,
            ),
            P::new("pot", "#B0BEC5", S::circle(68.0, 58.0, 9.0), 46.0, 60.0),
        ],
    );
    c.same_thickness = vec![
        vec!["knob_a", "knob_b", "knob_c", "knob_d"],
        vec!["burner_a", "burner_b", "burner_c", "burner_d"],
    ];
    c.same_depth = vec![
        vec!["knob_a", "knob_b", "knob_c", "knob_d"],
        vec!["burner_a", "burner_b", "burner_c", "burner_d"],
    ];
    c
}
