fn main() {
    for path in std::env::args().skip(1) {
        let data = std::fs::read(&path).unwrap();
        match clipflip_clipart::Clipart::from_svg(&data, &Default::default()) {
            Ok(c) => {
                println!(
                    "{path}: {} parts, {} outlines, vb {:?}, outline {:?}",
                    c.parts.len(),
                    c.outlines.len(),
                    c.view_box,
                    c.outline_style()
                );
                for p in &c.parts {
                    println!(
                        "  {} {} fill {:?} outline {:?} area {:.2} holes {} bbox {:?}",
                        p.id,
                        p.source.name(),
                        p.fill.map(|f| f.color.to_string()),
                        p.outline.map(|o| (o.color.to_string(), o.width)),
                        p.region.area(),
                        p.region.holes().len(),
                        p.region.bbox()
                    );
                }
                for s in &c.strokes {
                    let parts: Vec<&str> = s.parts.iter().map(|p| p.as_str()).collect();
                    println!(
                        "  stroke {} {} w {} -> {} {:?}",
                        s.element,
                        s.style.color,
                        s.style.width,
                        s.role.name(),
                        parts
                    );
                }
                for p in &c.stroke_paint {
                    let a: f64 = p.regions.iter().map(|r| r.area()).sum();
                    println!("  paint {} {} area {a:.2}", p.element, p.color);
                }
                for w in &c.warnings {
                    println!("  warn {w}");
                }
            }
            Err(e) => println!("{path}: error {e}"),
        }
    }
}
