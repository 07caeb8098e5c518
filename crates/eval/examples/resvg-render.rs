//! The peer figure for `clipflip batch`: every SVG of a folder parsed and rendered by
//! resvg to a PNG of the same size as a scaffold (512 px on the longer side), on N
//! threads, so that the two can be timed alike:
//!
//! ```text
//! cargo run -p clipflip-eval --release --example resvg-render -- IN_DIR OUT_DIR [JOBS]
//! ```

use rayon::prelude::*;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let (input, out) = match (args.next(), args.next()) {
        (Some(i), Some(o)) => (std::path::PathBuf::from(i), std::path::PathBuf::from(o)),
        _ => return Err("usage: resvg-render IN_DIR OUT_DIR [JOBS]".into()),
    };
    let jobs: usize = args.next().map(|j| j.parse()).transpose()?.unwrap_or(2);
    std::fs::create_dir_all(&out)?;
    let mut files: Vec<_> = std::fs::read_dir(&input)?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x.eq_ignore_ascii_case("svg")))
        .collect();
    files.sort();
    let t = std::time::Instant::now();
    let pool = rayon::ThreadPoolBuilder::new().num_threads(jobs).build()?;
    let failed: usize = pool.install(|| {
        files
            .par_iter()
            .map(|f| -> usize {
                let render = || -> Option<Vec<u8>> {
                    let data = std::fs::read(f).ok()?;
                    let tree = usvg::Tree::from_data(&data, &usvg::Options::default()).ok()?;
                    let size = tree.size();
                    let scale = 512.0 / size.width().max(size.height());
                    let (w, h) = (
                        (size.width() * scale).ceil() as u32,
                        (size.height() * scale).ceil() as u32,
                    );
                    let mut pixmap = tiny_skia::Pixmap::new(w.max(1), h.max(1))?;
                    resvg::render(
                        &tree,
                        tiny_skia::Transform::from_scale(scale, scale),
                        &mut pixmap.as_mut(),
                    );
                    pixmap.encode_png().ok()
                };
                match render() {
                    Some(png) => {
                        let name = f
                            .file_stem()
                            .unwrap_or_default()
                            .to_string_lossy()
                            .into_owned();
                        std::fs::write(out.join(format!("{name}.png")), png)
                            .map(|_| 0)
                            .unwrap_or(1)
                    }
                    None => 1,
                }
            })
            .sum()
    });
    println!(
        "{} files, {} failed, {:.2} s on {jobs} threads",
        files.len(),
        failed,
        t.elapsed().as_secs_f64()
    );
    Ok(())
}
