//! Stage 1 on real clipart and on small SVGs that pin each rule down.

use clipflip_clipart::{
    Clipart, Error, FillRule, ParseOptions, PartId, PartSource, StrokeRole, StrokeStyle,
    WarningKind, MAX_CLIPART_DASHES, MAX_DASHES,
};
use clipflip_geom::{Frame, Point, Rgba, View, P3};

fn parse(svg: &str) -> Clipart {
    Clipart::from_svg(svg.as_bytes(), &ParseOptions::default()).expect("parses")
}

fn fixture(rel: &str) -> Vec<u8> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../fixtures/");
    std::fs::read(format!("{path}{rel}")).expect("fixture exists")
}

fn ids(c: &Clipart) -> Vec<&str> {
    c.parts.iter().map(|p| p.id.as_str()).collect()
}

fn svg(body: &str) -> String {
    format!(r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100">{body}</svg>"#)
}

#[test]
fn twemoji_chair_has_nineteen_parts_from_eight_paths() {
    let c = Clipart::from_svg(
        &fixture("corpus/twemoji/1fa91.svg"),
        &ParseOptions::default(),
    )
    .unwrap();
    assert_eq!(c.parts.len(), 19);
    assert_eq!(
        ids(&c),
        [
            "path0/0", "path0/1", "path1", "path2/0", "path2/1", "path2/2", "path2/3", "path3/0",
            "path3/1", "path3/2", "path4/0", "path4/1", "path5", "path6/0", "path6/1", "path6/2",
            "path6/3", "path6/4", "path7"
        ]
    );
    // The two legs of path0 are numbered by the order of their subpaths: left leg first.
    let leg0 = c.part("path0/0").unwrap().region.bbox();
    let leg1 = c.part("path0/1").unwrap().region.bbox();
    assert!(leg0.x0 < leg1.x0);
    assert!((leg0.x0 - 10.0).abs() < 1e-3 && (leg0.y1 - 34.0).abs() < 1e-3);
    // Paint order is kept and every element is counted.
    assert!(c.parts.iter().enumerate().all(|(i, p)| p.paint_index == i));
    assert_eq!(c.parts.last().unwrap().element_index, 7);
    assert_eq!(
        c.part("path1").unwrap().fill.unwrap().color,
        Rgba::rgb(0xc1, 0x69, 0x4f)
    );
    assert!((c.part("path1").unwrap().region.area() - 128.0).abs() < 1e-6);
    assert!(c.outline_style().is_none());
    assert!(c.warnings.is_empty());
}

#[test]
fn openmoji_chair_has_filled_parts_and_a_black_width_2_outline() {
    let c = Clipart::from_svg(
        &fixture("corpus/openmoji/1FA91.svg"),
        &ParseOptions::default(),
    )
    .unwrap();
    assert_eq!(ids(&c), ["path0", "path1", "path2"]);
    assert!(c.parts.iter().all(|p| p.fill.is_some()));
    let outline = c.outline_style().expect("openmoji draws outlines");
    assert_eq!(outline.color, Rgba::BLACK);
    assert!((outline.width - 2.0).abs() < 1e-9);
    assert!(!c.outlines.is_empty());
    assert!(c.outlines.iter().all(|o| o.style == outline));
}

#[test]
fn every_corpus_file_parses_with_parts_inside_its_view_box() {
    for set in ["twemoji", "openmoji"] {
        let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../fixtures/corpus/");
        for entry in std::fs::read_dir(format!("{dir}{set}")).unwrap() {
            let path = entry.unwrap().path();
            if path.extension().is_none_or(|e| e != "svg") {
                continue;
            }
            let c = Clipart::from_svg(&std::fs::read(&path).unwrap(), &ParseOptions::default())
                .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
            assert!(!c.parts.is_empty(), "{}", path.display());
            let vb = c.view_box.inflate(1.0, 1.0);
            for p in &c.parts {
                let b = p.region.bbox();
                assert!(
                    vb.contains(Point::new(b.x0, b.y0)) && vb.contains(Point::new(b.x1, b.y1)),
                    "{}: {} outside the viewBox",
                    path.display(),
                    p.id
                );
                assert!(p.region.area() > 0.0);
            }
        }
    }
}

#[test]
fn a_ring_is_one_part_with_one_hole() {
    // Even-odd: the inner square is a hole whatever its direction.
    let c = parse(&svg(
        r#"<path fill-rule="evenodd" d="M10 10h40v40H10z M20 20h20v20H20z"/>"#,
    ));
    assert_eq!(c.parts.len(), 1);
    let r = &c.parts[0].region;
    assert_eq!(r.holes().len(), 1);
    assert!((r.area() - 1200.0).abs() < 1e-6);
    assert!(!r.contains(Point::new(30.0, 30.0)));
    assert!(r.contains(Point::new(15.0, 30.0)));
    // Non-zero: an inner square drawn the other way round is a hole too.
    let c = parse(&svg(r#"<path d="M10 10h40v40H10z M20 20v20h20V20z"/>"#));
    assert_eq!(c.parts.len(), 1);
    assert_eq!(c.parts[0].region.holes().len(), 1);
    assert_eq!(c.parts[0].fill.unwrap().rule, FillRule::NonZero);
}

#[test]
fn non_zero_and_even_odd_give_different_parts() {
    // Three nested squares, all drawn the same way round.
    let d = "M0 0h60v60H0z M10 10h40v40H10z M20 20h20v20H20z";
    let nonzero = parse(&svg(&format!(r#"<path d="{d}"/>"#)));
    assert_eq!(nonzero.parts.len(), 1);
    assert_eq!(nonzero.parts[0].region.holes().len(), 0);
    assert!((nonzero.parts[0].region.area() - 3600.0).abs() < 1e-6);

    let evenodd = parse(&svg(&format!(r#"<path fill-rule="evenodd" d="{d}"/>"#)));
    // The outer ring (with a hole) and the island inside it.
    assert_eq!(ids(&evenodd), ["path0/0", "path0/1"]);
    assert_eq!(evenodd.parts[0].region.holes().len(), 1);
    assert!((evenodd.parts[0].region.area() - 2000.0).abs() < 1e-6);
    assert!((evenodd.parts[1].region.area() - 400.0).abs() < 1e-6);
    assert_eq!(evenodd.parts[1].fill.unwrap().rule, FillRule::EvenOdd);
}

#[test]
fn nested_transforms_land_in_user_space() {
    let plain = parse(&svg(r#"<rect x="12" y="9" width="6" height="8"/>"#));
    let nested = parse(&svg(
        r#"<g transform="translate(10 5)"><g transform="scale(2)"><rect x="1" y="2" width="3" height="4"/></g></g>"#,
    ));
    let (a, b) = (&plain.parts[0].region, &nested.parts[0].region);
    assert_eq!(a.bbox(), b.bbox());
    assert!((a.area() - b.area()).abs() < 1e-9);
    // The viewBox, not the pixel size, sets the units.
    let scaled = parse(
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="400" height="200" viewBox="0 0 100 100"><rect x="12" y="9" width="6" height="8"/></svg>"#,
    );
    let r = scaled.parts[0].region.bbox();
    assert!(
        (r.x0 - 12.0).abs() < 1e-4 && (r.y1 - 17.0).abs() < 1e-4,
        "{r:?}"
    );
    assert_eq!((scaled.width, scaled.height), (400.0, 200.0));
}

#[test]
fn roll_turns_the_clipart_counter_clockwise_before_the_view() {
    let c = parse(&svg(r#"<rect x="10" y="0" width="2" height="2"/>"#));
    let b = c.parts[0].region.bbox();
    let p = Frame::svg_to_view(Point::new(b.x0, b.y0), 0.0); // (10, 0, 0)
    let rolled = Frame::new(View::Front, 90.0).to_world(p);
    assert!((rolled - P3::new(0.0, 10.0, 0.0)).norm() < 1e-9);
}

#[test]
fn shapes_count_as_path_elements_and_ids_win() {
    let c = parse(&svg(
        r#"<rect width="10" height="10"/><ellipse id="eye" cx="50" cy="50" rx="5" ry="3"/><polygon points="70,70 90,70 80,90"/><path d="M0 90h5v5H0z M20 90h5v5h-5z"/>"#,
    ));
    assert_eq!(ids(&c), ["path0", "eye", "path2", "path3/0", "path3/1"]);
    // The ellipse is flattened within the default tolerance (0.02 units here): chords
    // lose at most tolerance × perimeter of its area π·5·3.
    let eye = &c.part("eye").unwrap().region;
    let lost = std::f64::consts::PI * 15.0 - eye.area();
    assert!(lost > 0.0 && lost <= 0.02 * eye.perimeter(), "{lost}");
}

#[test]
fn flattening_tolerance_is_honoured() {
    let src = svg(r#"<circle cx="50" cy="50" r="40"/>"#);
    let area = |t| {
        let o = ParseOptions {
            tolerance: clipflip_clipart::Tolerance::Absolute(t),
            ..ParseOptions::default()
        };
        let c = Clipart::from_svg(src.as_bytes(), &o).unwrap();
        (c.parts[0].region.outer().len(), c.parts[0].region.area())
    };
    let (coarse_n, coarse) = area(1.0);
    let (fine_n, fine) = area(0.001);
    let exact = std::f64::consts::PI * 1600.0;
    assert!(fine_n > 4 * coarse_n);
    assert!((fine - exact).abs() < (coarse - exact).abs());
    // What is left is usvg's four-cubic circle, 0.03% off a true circle.
    assert!((fine / exact - 1.0).abs() < 1e-3, "{fine} vs {exact}");
    let bad = ParseOptions {
        tolerance: clipflip_clipart::Tolerance::Absolute(0.0),
        ..ParseOptions::default()
    };
    assert!(matches!(
        Clipart::from_svg(src.as_bytes(), &bad),
        Err(Error::InvalidOption { .. })
    ));
}

#[test]
fn opacity_and_gradients_give_a_flat_colour() {
    let c = parse(&svg(
        r##"<defs><linearGradient id="g"><stop offset="0" stop-color="#000"/><stop offset="1" stop-color="#fff"/></linearGradient></defs>
        <g opacity="0.5"><rect width="10" height="10" fill="#ff0000" fill-opacity="0.5"/></g>
        <rect id="grad" x="20" width="10" height="10" fill="url(#g)"/>"##,
    ));
    let red = c.parts[0].fill.unwrap();
    assert_eq!((red.color.r, red.color.g, red.color.b), (255, 0, 0));
    assert!((red.color.opacity() - 0.25).abs() < 0.01);
    let g = c.part("grad").unwrap().fill.unwrap();
    assert!(g.from_gradient);
    assert!((i32::from(g.color.r) - 128).abs() <= 1, "{:?}", g.color);
}

#[test]
fn an_open_stroke_over_a_fill_is_a_rod_of_its_own() {
    let c = parse(&svg(
        r##"<rect width="50" height="50" fill="#abcdef"/><path d="M0 0L50 50" fill="none" stroke="#123456" stroke-width="3"/>"##,
    ));
    assert_eq!(ids(&c), ["path0", "path1"]);
    let rod = c.part("path1").unwrap();
    assert_eq!(rod.source, PartSource::Stroke);
    assert_eq!(rod.fill.unwrap().color, "#123456".parse().unwrap());
    // Butt caps: a 3-wide band as long as the line.
    let len = 50.0 * 2f64.sqrt();
    assert!(
        (rod.region.area() - 3.0 * len).abs() < 0.05,
        "{}",
        rod.region.area()
    );
    assert_eq!(c.strokes.len(), 1);
    assert_eq!(c.strokes[0].role, StrokeRole::Part);
    assert_eq!(c.strokes[0].parts, [PartId::new("path1")]);
    // The fill it crosses is not outlined by it, and nothing is painted as style.
    assert!(c.part("path0").unwrap().outline.is_none());
    assert!(c.stroke_paint.is_empty());
    // Its centreline stays an outline for the sketch and the outline style.
    assert_eq!(c.outlines.len(), 1);
    let s = c.outline_style().unwrap();
    assert_eq!(s.color, "#123456".parse().unwrap());
    assert!((s.width - 3.0).abs() < 1e-9);
}

#[test]
fn closed_strokes_in_a_drawing_without_fills_are_hoops() {
    let c = parse(&svg(
        r##"<rect x="10" y="10" width="30" height="30" fill="none" stroke="#000"/><path d="M0 0L50 50" fill="none" stroke="#000"/>"##,
    ));
    assert_eq!(ids(&c), ["path0", "path1"]);
    let hoop = &c.parts[0].region;
    assert_eq!(hoop.holes().len(), 1);
    // A band of width 1 around a 30 × 30 square: 31² − 29².
    assert!((hoop.area() - 120.0).abs() < 1e-6, "{}", hoop.area());
    assert!(c.parts.iter().all(|p| p.source == PartSource::Stroke));
    assert_eq!(c.outlines.len(), 2);
}

#[test]
fn a_fills_own_stroke_widens_it_and_in_another_colour_is_its_outline() {
    let c = parse(&svg(
        r##"<rect id="red" x="10" y="10" width="40" height="40" fill="#f00" stroke="#00f" stroke-width="4"/>
        <rect id="same" x="60" y="10" width="20" height="20" fill="#0f0" stroke="#0f0" stroke-width="2"/>"##,
    ));
    let red = c.part("red").unwrap();
    assert_eq!(red.source, PartSource::FillAndStroke);
    // Widened by half the stroke width on every side; miter joins keep the corners.
    assert!(
        (red.region.area() - 44.0 * 44.0).abs() < 1e-6,
        "{}",
        red.region.area()
    );
    assert_eq!(red.outline.unwrap().color, Rgba::rgb(0, 0, 255));
    assert_eq!(red.fill.unwrap().color, Rgba::rgb(255, 0, 0));
    // The blue band is painted over the red fill as the clipart paints it.
    let band: f64 = c.stroke_paint[0].regions.iter().map(|r| r.area()).sum();
    assert_eq!(c.stroke_paint.len(), 1);
    assert!((band - (44.0 * 44.0 - 36.0 * 36.0)).abs() < 1e-6, "{band}");
    let same = c.part("same").unwrap();
    assert!((same.region.area() - 22.0 * 22.0).abs() < 1e-6);
    assert!(
        same.outline.is_none(),
        "a stroke in the fill's colour only widens"
    );
    assert!(c.strokes.iter().all(|s| s.role == StrokeRole::Widens));
}

#[test]
fn dashed_strokes_make_one_part_per_dash() {
    let c = parse(&svg(
        r##"<path d="M10 50H90" fill="none" stroke="#000" stroke-width="4" stroke-dasharray="10 10"/>"##,
    ));
    assert_eq!(ids(&c), ["path0/0", "path0/1", "path0/2", "path0/3"]);
    for (k, p) in c.parts.iter().enumerate() {
        let b = p.region.bbox();
        let x0 = 10.0 + 20.0 * k as f64;
        assert!(
            (b.x0 - x0).abs() < 1e-4 && (b.x1 - x0 - 10.0).abs() < 1e-4,
            "{k}: {b:?}"
        );
        assert!((p.region.area() - 40.0).abs() < 1e-4);
    }
    assert!(c.warnings.is_empty());
}

#[test]
fn a_pattern_of_tiny_dashes_is_bounded_and_drawn_solid() {
    let c = parse(&svg(
        r##"<path id="fine" d="M10 50H90" fill="none" stroke="#000" stroke-width="4" stroke-dasharray="0.001 0.001"/>"##,
    ));
    let w = c
        .warnings
        .iter()
        .find(|w| w.kind == WarningKind::StrokeLimit)
        .expect("warned");
    assert_eq!(w.element, "fine");
    assert!(w.message.contains("40000 dashes"), "{}", w.message);
    assert!(w.message.contains(&MAX_DASHES.to_string()), "{}", w.message);
    assert_eq!(ids(&c), ["fine"]);
    assert!((c.parts[0].region.area() - 320.0).abs() < 1e-4);
}

#[test]
fn the_dashes_of_a_whole_clipart_are_bounded() {
    // 50 strokes of 400 dashes each: each within the element limit, 20,000 in all.
    let body: String = (0..50)
        .map(|i| {
            format!(
                r##"<path d="M0 {i}H80" fill="none" stroke="#000" stroke-width="0.5" stroke-dasharray="0.1 0.1"/>"##
            )
        })
        .collect();
    let c = parse(&svg(&body));
    let dashes = c.parts.len();
    assert!(dashes <= MAX_CLIPART_DASHES + 50, "{dashes} parts");
    let solid = c
        .warnings
        .iter()
        .filter(|w| w.kind == WarningKind::StrokeLimit)
        .count();
    assert!(solid >= 40, "{solid} strokes drawn solid");
    // A stroke reaching absurdly far is left out with a warning, not flattened.
    let c = Clipart::from_svg(
        svg(r##"<path id="wide" d="M10 10L90 90" stroke="#000" stroke-width="1e12" fill="none"/><rect width="5" height="5"/>"##).as_bytes(),
        &ParseOptions::default(),
    )
    .unwrap();
    let w = c
        .warnings
        .iter()
        .find(|w| w.kind == WarningKind::OutOfRange)
        .unwrap();
    assert_eq!(w.element, "wide");
}

#[test]
fn round_caps_and_joins_follow_the_stroke() {
    let c = parse(&svg(
        r##"<path d="M20 20H80V80" fill="none" stroke="#000" stroke-width="10" stroke-linecap="round" stroke-linejoin="round"/>"##,
    ));
    let r = &c.parts[0].region;
    // Two 60 × 10 bands sharing a 5 × 5 corner, a quarter disc at the join and a half
    // disc at each end (radius 5).
    let quarter = std::f64::consts::PI * 25.0 / 4.0;
    let expected = 600.0 + 600.0 - 25.0 + quarter + 4.0 * quarter;
    assert!(
        (r.area() - expected).abs() < 0.3,
        "{} vs {expected}",
        r.area()
    );
    let b = r.bbox();
    assert!(
        (b.x0 - 15.0).abs() < 0.01 && (b.y1 - 85.0).abs() < 0.01,
        "{b:?}"
    );
    assert!(
        (b.y0 - 15.0).abs() < 0.01 && (b.x1 - 85.0).abs() < 0.01,
        "{b:?}"
    );
    // The same path with butt caps and miter joins: a square corner, flat ends.
    let c = parse(&svg(
        r##"<path d="M20 20H80V80" fill="none" stroke="#000" stroke-width="10"/>"##,
    ));
    assert!((c.parts[0].region.area() - 1200.0).abs() < 1e-4);
}

#[test]
fn an_outline_layer_over_fills_is_their_outline_style_not_a_sheet() {
    // Two fills side by side, a black line layer over them tracing their outer boundary
    // and the edge they share, one detail line across the left fill, and a later fill
    // painted over part of the line layer.
    let c = parse(&svg(
        r##"<rect id="left" x="10" y="10" width="40" height="40" fill="#fcea2b"/>
        <rect id="right" x="50" y="10" width="40" height="40" fill="#92d3f5"/>
        <g id="line" fill="none" stroke="#000" stroke-width="2">
          <path id="frame" d="M10 10H90V50H10Z M50 10V50"/>
          <path id="detail" d="M20 30H40"/>
        </g>
        <rect id="sticker" x="80" y="40" width="20" height="20" fill="#d22f27"/>"##,
    ));
    assert_eq!(ids(&c), ["left", "right", "detail", "sticker"]);
    let black = StrokeStyle {
        color: Rgba::BLACK,
        width: 2.0,
    };
    assert_eq!(c.part("left").unwrap().outline, Some(black));
    assert_eq!(c.part("right").unwrap().outline, Some(black));
    assert_eq!(c.part("detail").unwrap().source, PartSource::Stroke);
    assert!(c.part("sticker").unwrap().outline.is_none());
    let frame = c.strokes.iter().find(|s| s.element == "frame").unwrap();
    assert_eq!(frame.role, StrokeRole::Outline);
    assert_eq!(frame.parts, [PartId::new("left"), PartId::new("right")]);
    // No part is made of the line layer's frame; its paint is the frame less the sticker
    // painted over it.
    assert!(c.parts.iter().all(|p| p.element != "frame"));
    assert_eq!(c.stroke_paint.len(), 1);
    let paint: f64 = c.stroke_paint[0].regions.iter().map(|r| r.area()).sum();
    // The frame's band (miter corners) and the shared edge's between it.
    let band = 82.0 * 42.0 - 78.0 * 38.0 + 2.0 * 38.0;
    // Under the sticker: 11 units of the right and the bottom band, less their corner.
    let under_sticker = 2.0 * 11.0 + 2.0 * 11.0 - 4.0;
    assert!((paint - (band - under_sticker)).abs() < 1e-4, "{paint}");
}

#[test]
fn a_dark_stroke_under_a_coloured_one_is_its_rim() {
    // OpenMoji draws coloured strokes over a black line layer on the same centreline.
    let c = parse(&svg(
        r##"<path id="rim" d="M10 50H90" fill="none" stroke="#000" stroke-width="4"/>
        <path id="rod" d="M10 50H90" fill="none" stroke="#ea5a47" stroke-width="2"/>
        <path id="hidden" d="M10 80H90" fill="none" stroke="#000" stroke-width="2"/>
        <path id="cover" d="M10 80H90" fill="none" stroke="#ea5a47" stroke-width="2.1"/>"##,
    ));
    assert_eq!(ids(&c), ["rod", "cover"]);
    // The rim shows 1 unit each side: an outline 2 wide on the rod's edges.
    assert_eq!(
        c.part("rod").unwrap().outline,
        Some(StrokeStyle {
            color: Rgba::BLACK,
            width: 2.0
        })
    );
    let rim = c.strokes.iter().find(|s| s.element == "rim").unwrap();
    assert_eq!(rim.role, StrokeRole::Outline);
    assert_eq!(rim.parts, [PartId::new("rod")]);
    // A stroke no wider than the one over it shows nothing: no outline, no part.
    assert!(c.part("cover").unwrap().outline.is_none());
    let hidden = c.strokes.iter().find(|s| s.element == "hidden").unwrap();
    assert_eq!(hidden.role, StrokeRole::Outline);
    assert!(hidden.parts.is_empty());
}

#[test]
fn a_floor_lamps_pole_and_foot_are_rods() {
    let c = Clipart::from_svg(
        &fixture("corpus/openmoji/1F6CB.svg"),
        &ParseOptions::default(),
    )
    .unwrap();
    let rods: Vec<&str> = c
        .parts
        .iter()
        .filter(|p| p.source == PartSource::Stroke)
        .map(|p| p.id.as_str())
        .collect();
    assert_eq!(rods, ["path16", "path17"]);
    // The pole rises from the foot to the shade, 2 units wide.
    let pole = c.part("path16").unwrap().region.bbox();
    assert!(pole.height() > 40.0 && pole.width() > 10.0, "{pole:?}");
    // The couch and the shade keep their fills, outlined by the black line layer, which
    // is not geometry.
    let fills = c.parts.iter().filter(|p| p.source == PartSource::Fill);
    assert_eq!(fills.clone().count(), 9);
    assert!(fills
        .clone()
        .all(|p| p.outline.is_some_and(|o| o.color == Rgba::BLACK)));
    assert!(c
        .strokes
        .iter()
        .filter(|s| s.role == StrokeRole::Outline)
        .all(|s| !s.parts.is_empty()));
}

#[test]
fn a_tractors_fender_is_a_rod() {
    let c = Clipart::from_svg(
        &fixture("corpus/openmoji/1F69C.svg"),
        &ParseOptions::default(),
    )
    .unwrap();
    let fender = c.part("path14").expect("the fender is a part");
    assert_eq!(fender.source, PartSource::Stroke);
    let b = fender.region.bbox();
    // An arc over the big rear wheel.
    assert!(b.width() > 20.0 && b.height() > 10.0, "{b:?}");
}

#[test]
fn text_images_filters_and_masks_are_named_in_warnings() {
    let c = parse(&svg(
        r##"<defs><filter id="blur"><feGaussianBlur stdDeviation="2"/></filter>
        <mask id="m"><rect width="100" height="100" fill="#fff"/></mask></defs>
        <text id="label" x="10" y="10">Hi</text>
        <image id="photo" width="10" height="10" href="data:image/png;base64,iVBORw0KGgo="/>
        <g id="blurred" filter="url(#blur)"><rect width="10" height="10"/></g>
        <g id="masked" mask="url(#m)"><rect x="20" width="10" height="10"/></g>"##,
    ));
    let find = |k: WarningKind| {
        c.warnings
            .iter()
            .find(|w| w.kind == k)
            .map(|w| w.element.clone())
    };
    assert_eq!(
        find(WarningKind::Text).as_deref(),
        Some(r#"<text id="label">"#)
    );
    assert_eq!(
        find(WarningKind::Filter).as_deref(),
        Some(r#"<g id="blurred">"#)
    );
    assert_eq!(
        find(WarningKind::Mask).as_deref(),
        Some(r#"<g id="masked">"#)
    );
    // Content under a filter or a mask is kept, unfiltered.
    assert_eq!(c.parts.len(), 2);
}

#[test]
fn clip_paths_cut_the_regions() {
    let c = parse(&svg(
        r#"<defs><clipPath id="c"><rect width="50" height="100"/></clipPath></defs>
        <g clip-path="url(#c)"><rect x="25" y="0" width="50" height="10"/></g>"#,
    ));
    let b = c.parts[0].region.bbox();
    assert!(
        (b.x0 - 25.0).abs() < 1e-4 && (b.x1 - 50.0).abs() < 1e-4,
        "{b:?}"
    );
}

#[test]
fn duplicate_ids_stay_unique() {
    let c = parse(&svg(
        r##"<defs><rect id="r" width="5" height="5"/></defs><use href="#r"/><use href="#r" x="10"/>"##,
    ));
    let ids = ids(&c);
    assert_eq!(ids.len(), 2);
    assert_ne!(ids[0], ids[1]);
}

#[test]
fn absurd_coordinates_are_skipped_not_flattened_forever() {
    // Found by fuzzing: an arc to 1e33 takes usvg minutes and gigabytes.
    let arc = svg(r##"<path id="far" fill="#c19a65" d="M10 10a1 1 0 0 1 1 1e33Z"/>"##);
    let e = Clipart::from_svg(arc.as_bytes(), &ParseOptions::default()).unwrap_err();
    assert!(e.to_string().contains(r#"<path id="far">"#), "{e}");
    // A line that far is cheap for usvg; we skip it rather than flatten it.
    let c = parse(&svg(
        r##"<path id="far" fill="#c19a65" d="M10 10L11 1e30L0 10Z"/><rect width="5" height="5"/>"##,
    ));
    assert_eq!(ids(&c), ["path1"]);
    let w = c
        .warnings
        .iter()
        .find(|w| w.kind == WarningKind::OutOfRange)
        .unwrap();
    assert_eq!(w.element, "far");
    let huge = svg(r##"<g transform="scale(1e30)"><rect width="5" height="5"/></g>"##);
    assert_eq!(
        Clipart::from_svg(huge.as_bytes(), &ParseOptions::default()),
        Err(Error::NoParts)
    );
}

#[test]
fn bad_input_is_an_error_not_a_panic() {
    let o = ParseOptions::default();
    assert_eq!(Clipart::from_svg(b"", &o), Err(Error::Empty));
    assert_eq!(Clipart::from_svg(b"  \n", &o), Err(Error::Empty));
    assert!(matches!(
        Clipart::from_svg(b"hello", &o),
        Err(Error::NotSvg(_))
    ));
    assert!(matches!(
        Clipart::from_svg(&[0xff, 0xfe, 0x00], &o),
        Err(Error::NotSvg(_))
    ));
    let html = Clipart::from_svg(b"<html><body/></html>", &o).unwrap_err();
    assert!(html.to_string().contains("<html>"), "{html}");
    assert!(matches!(
        Clipart::from_svg(
            b"<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 1 1\"><rect",
            &o
        ),
        Err(Error::NotSvg(_))
    ));
    assert_eq!(
        Clipart::from_svg(svg("").as_bytes(), &o),
        Err(Error::NoParts)
    );
    // A path that neither fills nor strokes anything.
    assert_eq!(
        Clipart::from_svg(
            svg(r#"<path d="M0 0L10 10" fill="none"/><path d="M5 5" stroke="black"/>"#).as_bytes(),
            &o
        ),
        Err(Error::NoParts)
    );
}

/// A clipart on disk whose `<image>` names `href`, parsed on a thread: the parse must
/// finish (a FIFO would block a reader forever) and name the image in a warning.
#[cfg(unix)]
fn parse_with_image_href(href: &str) -> Clipart {
    let text = svg(&format!(
        r##"<rect width="40" height="40" fill="#c33"/><image id="pic" width="10" height="10" href="{href}"/>"##
    ));
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(Clipart::from_svg(text.as_bytes(), &ParseOptions::default()));
    });
    let c = rx
        .recv_timeout(std::time::Duration::from_secs(20))
        .expect("the parse finishes without reading the href")
        .unwrap();
    let w = c
        .warnings
        .iter()
        .find(|w| w.kind == WarningKind::Image)
        .expect("the image is named in a warning");
    assert_eq!(w.element, r#"<image id="pic">"#);
    assert!(w.message.contains("not opened"), "{}", w.message);
    assert_eq!(c.parts.len(), 1);
    c
}

#[cfg(unix)]
#[test]
fn image_hrefs_are_never_opened_not_even_a_fifo_or_dev_zero() {
    let dir = std::env::temp_dir().join(format!("clipflip-fifo-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let fifo = dir.join("pipe.png");
    let _ = std::fs::remove_file(&fifo);
    let made = std::process::Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .unwrap();
    assert!(made.success());
    parse_with_image_href(fifo.to_str().unwrap());
    parse_with_image_href("/dev/zero");
    parse_with_image_href("/etc/passwd");
    // Relative hrefs would resolve from the working directory.
    parse_with_image_href("Cargo.toml");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn embedded_images_are_skipped_undecoded_and_named() {
    let c = parse(&svg(
        r##"<rect width="40" height="40"/><image id="a" width="1" height="1" href="data:image/png;base64,iVBORw0KGgo="/><image id="b" width="1" height="1" href="data:image/svg+xml;utf8,&lt;svg xmlns='http://www.w3.org/2000/svg'&gt;&lt;rect width='9' height='9'/&gt;&lt;/svg&gt;"/>"##,
    ));
    let named: Vec<&str> = c
        .warnings
        .iter()
        .filter(|w| w.kind == WarningKind::Image)
        .map(|w| w.element.as_str())
        .collect();
    assert_eq!(named, [r#"<image id="a">"#, r#"<image id="b">"#]);
    // The embedded SVG's rect is not a part.
    assert_eq!(c.parts.len(), 1);
}

#[test]
fn limits_stop_work_early_and_name_what_passed_them() {
    let limits = |l: clipflip_clipart::Limits| ParseOptions {
        limits: l,
        ..ParseOptions::default()
    };
    let rects: String = (0..30)
        .map(|k| format!(r#"<rect x="{k}" y="0" width="50" height="50"/>"#))
        .collect();
    let text = svg(&rects);
    let tight = clipflip_clipart::Limits {
        overlapping_pairs: 100,
        ..Default::default()
    };
    let e = Clipart::from_svg(text.as_bytes(), &limits(tight)).unwrap_err();
    assert!(matches!(e, Error::Limit { limit: 100, .. }), "{e}");
    assert!(e.to_string().contains("pairs of parts overlap"), "{e}");
    let few = clipflip_clipart::Limits {
        parts: 10,
        ..Default::default()
    };
    let e = Clipart::from_svg(text.as_bytes(), &limits(few)).unwrap_err();
    assert!(e.to_string().starts_with("30 parts"), "{e}");
    // Curves that flatten past the vertex budget name their element.
    let curvy = svg(r#"<path id="wave" d="M0 0C30 90 60 -90 90 0S150 90 180 0Z"/>"#);
    let small = clipflip_clipart::Limits {
        vertices: 20,
        ..Default::default()
    };
    let e = Clipart::from_svg(curvy.as_bytes(), &limits(small)).unwrap_err();
    assert!(
        e.to_string().starts_with("path0") || e.to_string().starts_with("wave"),
        "{e}"
    );
    // Within the defaults all of these are fine.
    assert_eq!(parse(&text).parts.len(), 30);
    // Nesting deeper than usvg follows is named with the limit.
    let deep = svg(&format!(
        "{}<rect width=\"5\" height=\"5\"/>{}",
        "<g>".repeat(1100),
        "</g>".repeat(1100)
    ));
    let e = Clipart::from_svg(deep.as_bytes(), &ParseOptions::default()).unwrap_err();
    assert!(e.to_string().contains("nested over 1024"), "{e}");
}

#[test]
fn a_shape_stacked_many_times_in_place_keeps_only_its_top_copy() {
    let rects = |n: usize, fill: &str| -> String {
        (0..n)
            .map(|k| {
                format!(
                    r##"<rect id="{fill}{k}" x="{}" width="10" height="10" fill="#{fill}"/>"##,
                    if fill == "0f0" { 20 } else { 0 }
                )
            })
            .collect()
    };
    // Eight red squares in one place; two green ones (a base and an overlay) elsewhere.
    let c = parse(&svg(&format!("{}{}", rects(8, "f00"), rects(2, "0f0"))));
    assert_eq!(ids(&c), ["f007", "0f00", "0f01"]);
    let hidden: Vec<&str> = c
        .warnings
        .iter()
        .filter(|w| w.kind == WarningKind::Hidden)
        .map(|w| w.element.as_str())
        .collect();
    assert_eq!(
        hidden,
        ["f000", "f001", "f002", "f003", "f004", "f005", "f006"]
    );
    assert!(
        c.warnings[0].message.contains("`f007`"),
        "{}",
        c.warnings[0].message
    );
    assert_eq!(
        c.parts.iter().map(|p| p.paint_index).collect::<Vec<_>>(),
        [0, 1, 2]
    );
    // Under a translucent top copy the others show through: all kept.
    let c = parse(&svg(&format!(
        "{}<rect x=\"0\" width=\"10\" height=\"10\" fill=\"#f00\" fill-opacity=\"0.5\"/>",
        rects(8, "f00")
    )));
    assert_eq!(c.parts.len(), 9);
}
