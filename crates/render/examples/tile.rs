//! Tiles PNG images into one contact sheet, for looking at many scaffolds at once:
//! `tile OUT.png COLUMNS CELL_PX IMAGE.png…` (each image fitted into a square cell on
//! white, in the order given, row by row, a grey line between cells; an argument `-`
//! leaves its cell empty).

use tiny_skia::{Color, FilterQuality, Paint, Pixmap, PixmapPaint, Rect, Transform};

fn main() -> Result<(), String> {
    let args: Vec<String> = std::env::args().collect();
    if args.len() < 5 {
        return Err("usage: tile OUT.png COLUMNS CELL_PX IMAGE.png…".into());
    }
    let out = &args[1];
    let cols: u32 = args[2].parse().map_err(|e| format!("COLUMNS: {e}"))?;
    let cell: u32 = args[3].parse().map_err(|e| format!("CELL_PX: {e}"))?;
    let images = &args[4..];
    let rows = (images.len() as u32).div_ceil(cols.max(1));
    let gap = 2;
    let (w, h) = (cols * (cell + gap) + gap, rows * (cell + gap) + gap);
    let mut sheet = Pixmap::new(w, h).ok_or("sheet too large")?;
    sheet.fill(Color::from_rgba8(160, 160, 160, 255));
    let mut white = Paint::default();
    white.set_color_rgba8(255, 255, 255, 255);
    for (k, path) in images.iter().enumerate() {
        let (c, r) = (k as u32 % cols, k as u32 / cols);
        let (x0, y0) = (
            (gap + c * (cell + gap)) as f32,
            (gap + r * (cell + gap)) as f32,
        );
        if let Some(rect) = Rect::from_xywh(x0, y0, cell as f32, cell as f32) {
            sheet.fill_rect(rect, &white, Transform::identity(), None);
        }
        if path == "-" {
            continue;
        }
        let img = Pixmap::load_png(path).map_err(|e| format!("{path}: {e}"))?;
        let s = (cell as f32 / img.width() as f32).min(cell as f32 / img.height() as f32);
        let (dx, dy) = (
            x0 + 0.5 * (cell as f32 - img.width() as f32 * s),
            y0 + 0.5 * (cell as f32 - img.height() as f32 * s),
        );
        let paint = PixmapPaint {
            quality: FilterQuality::Bicubic,
            ..PixmapPaint::default()
        };
        sheet.draw_pixmap(
            0,
            0,
            img.as_ref(),
            &paint,
            Transform::from_row(s, 0.0, 0.0, s, dx, dy),
            None,
        );
    }
    sheet.save_png(out).map_err(|e| format!("{out}: {e}"))?;
    Ok(())
}
