//! Style and visibility on small hand-made scenes: shading parts laid onto their caps,
//! outlines in the clipart's stroke, one group per instance, and exact visibility where a
//! depth sort cannot be right (interpenetrating solids).

mod common;

use clipflip_clipart::{Clipart, ParseOptions};
use clipflip_extrude::{Layout, LayoutSource};
use clipflip_model::{BuildOptions, Model};
use clipflip_render::{render, render_svg, Camera, RenderOptions, Style};
use clipflip_structure::{Annotations, Structure};

fn model(svg: &str, ann: &str, zd: &[(f64, f64)]) -> (Clipart, Structure, Model, Style) {
    let clipart = Clipart::from_svg(svg.as_bytes(), &ParseOptions::default()).unwrap();
    let structure = Structure::resolve(&Annotations::from_json(ann).unwrap(), &clipart).unwrap();
    assert_eq!(
        zd.len(),
        structure.instances.len(),
        "one (z, d) per instance"
    );
    let layout = Layout::placed(&clipart, &structure, "test", LayoutSource::Locked, |k| {
        zd[k]
    });
    let model = Model::build(&clipart, &structure, &layout, &BuildOptions::default()).unwrap();
    let style = Style::from_clipart(&clipart, &structure, &model);
    (clipart, structure, model, style)
}

const BOX_WITH_HIGHLIGHT: &str = r##"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100">
  <rect id="box" x="20" y="20" width="60" height="60" fill="#3366cc" stroke="#111111" stroke-width="2"/>
  <rect id="shine" x="30" y="30" width="20" height="10" fill="#ffffff"/>
</svg>"##;

#[test]
fn shading_parts_lie_on_their_cap_and_can_be_turned_off() {
    let ann = r#"{"version": 1, "parts": {"shine": {"role": "shading"}}}"#;
    let (_, _, model, style) = model(BOX_WITH_HIGHLIGHT, ann, &[(0.0, 20.0)]);
    assert_eq!(style.decals.len(), 1);
    assert_eq!(style.decals[0].host, "box");
    let input = Camera::input(&model.frame);
    let on = render(&model, &style, &input, &RenderOptions::default()).unwrap();
    assert!(
        on.svg.contains("data-shading=\"true\" fill=\"#ffffff\""),
        "{}",
        on.svg
    );
    let png = tiny_skia::Pixmap::decode_png(&on.png).unwrap();
    // (40, 35) in user units is inside the highlight: 512 / 100 px per unit.
    let px = png.pixel(40 * 512 / 100, 35 * 512 / 100).unwrap();
    assert_eq!((px.red(), px.green(), px.blue()), (255, 255, 255));
    let off = RenderOptions {
        shading: false,
        ..RenderOptions::default()
    };
    let svg = render_svg(&model, &style, &input, &off);
    assert!(!svg.contains("data-shading"));
    // From behind, the front cap faces away: no highlight.
    let back = render_svg(
        &model,
        &style,
        &Camera::named("back").unwrap(),
        &RenderOptions::default(),
    );
    assert!(!back.contains("data-shading"), "{back}");
}

#[test]
fn outlines_take_the_clipart_stroke_and_every_visible_instance_has_a_group() {
    let (_, _, model, style) = model(
        BOX_WITH_HIGHLIGHT,
        r#"{"version": 1}"#,
        &[(0.0, 20.0), (10.5, 1.0)],
    );
    let svg = render_svg(
        &model,
        &style,
        &Camera::named("upper45").unwrap(),
        &RenderOptions::default(),
    );
    assert!(svg.contains("<g id=\"box\""));
    assert!(svg.contains("<g id=\"shine\""));
    assert!(
        svg.contains(
            "id=\"clipflip-outlines\" fill=\"none\" stroke=\"#111111\" stroke-width=\"2\""
        ),
        "{svg}"
    );
    let doc = roxmltree::Document::parse(&svg).unwrap();
    assert_eq!(doc.root_element().tag_name().name(), "svg");
    let no = RenderOptions {
        outlines: false,
        ..RenderOptions::default()
    };
    assert!(
        !render_svg(&model, &style, &Camera::named("upper45").unwrap(), &no)
            .contains("clipflip-outlines")
    );
}

/// A plus sign whose two bars interpenetrate (same depth range): from above and from the
/// side each bar hides the other in part, so no order of whole faces paints it right. The
/// vector output must still match the z-buffer.
#[test]
fn interpenetrating_solids_are_drawn_exactly() {
    let svg = r##"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100">
      <rect id="h" x="10" y="40" width="80" height="20" fill="#cc3333"/>
      <rect id="v" x="40" y="10" width="20" height="80" fill="#33aa33"/>
    </svg>"##;
    // The horizontal bar is deeper but further back, the vertical bar pokes through it.
    let (_, _, model, style) = model(svg, r#"{"version": 1}"#, &[(-5.0, 30.0), (8.0, 20.0)]);
    for view in ["upper45", "az-60,el30", "az130,el-40", "top", "right"] {
        let cam = Camera::named(view).unwrap();
        let s = render(&model, &style, &cam, &RenderOptions::default()).unwrap();
        let png = tiny_skia::Pixmap::decode_png(&s.png).unwrap();
        let vec = common::resvg_render(s.svg.as_bytes(), png.width(), png.height());
        let (agree, covered) = common::agreement(&png, &vec, 40);
        assert!(agree >= 0.99, "{view}: {agree} of {covered}");
    }
}
