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
                        "  {} fill {:?} area {:.2} holes {} bbox {:?}",
                        p.id,
                        p.fill.map(|f| f.color.to_string()),
                        p.region.area(),
                        p.region.holes().len(),
                        p.region.bbox()
                    );
                }
                for w in &c.warnings {
                    println!("  warn {w}");
                }
            }
            Err(e) => println!("{path}: error {e}"),
        }
    }
}
