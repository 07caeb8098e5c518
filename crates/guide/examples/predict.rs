//! Prints the learned guide's reading of a clipart, part by part: `predict FILE.svg`
//! (shading probability, copies, the span's front and back faces and one copy's
//! thickness, in user units with the object's depth centred on 0).

use clipflip_clipart::{Clipart, ParseOptions};
use clipflip_guide::learned::{features, predict, Model};

fn main() -> Result<(), String> {
    let path = std::env::args().nth(1).ok_or("usage: predict FILE.svg")?;
    let svg = std::fs::read(&path).map_err(|e| format!("{path}: {e}"))?;
    let clipart =
        Clipart::from_svg(&svg, &ParseOptions::default()).map_err(|e| format!("{path}: {e}"))?;
    let model = Model::builtin();
    let f = features(&clipart);
    let p = predict(model, &clipart, &f, None);
    println!(
        "view {:?} ({:.2}), depth {:.2}",
        p.view, p.view_confidence, p.depth
    );
    for (part, q) in clipart.parts.iter().zip(&p.parts) {
        println!(
            "{:10} shading {:.2} copies {} ({:.2}) front {:6.2} back {:6.2} thickness {:5.2}",
            part.id.to_string(),
            q.shading,
            q.copies,
            q.copies_confidence,
            q.front,
            q.back,
            q.thickness
        );
    }
    if std::env::args().any(|a| a == "--raw") {
        // Every per-part head's raw output, before look-alikes are averaged.
        let pr = clipflip_guide::learned::prior(
            &clipart,
            clipflip_guide::learned::ViewClass::of(p.view),
            f.scale,
        );
        let rows: Vec<Vec<f64>> = (0..f.parts.len()).map(|i| f.part_row(i, &pr)).collect();
        let names: Vec<&str> = model.heads.keys().map(|k| k.as_str()).collect();
        println!(
            "{:10} {}",
            "",
            names
                .iter()
                .map(|n| format!("{:>9}", &n[..n.len().min(9)]))
                .collect::<String>()
        );
        let cols: Vec<Vec<f64>> = model
            .heads
            .values()
            .map(|h| h.predict_rows(&rows))
            .collect();
        for (i, part) in clipart.parts.iter().enumerate() {
            println!(
                "{:10} {}",
                part.id.to_string(),
                cols.iter()
                    .map(|c| format!("{:9.3}", c[i]))
                    .collect::<String>()
            );
        }
    }
    Ok(())
}
