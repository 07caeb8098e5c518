//! Times the model build of one clipart as `clipflip build` opens it, flat against the
//! suggested profiles: `model_cost FILE.svg [N]` (the median of N rebuilds each).

use std::time::Instant;

use clipflip_pipeline::{BuildOptions, GuideInput, Profiles, Project};

fn main() -> Result<(), String> {
    let args: Vec<String> = std::env::args().collect();
    let path = args.get(1).ok_or("usage: model_cost FILE.svg [N]")?;
    let n: usize = args
        .get(2)
        .map_or(Ok(21), |s| s.parse())
        .map_err(|e| format!("{e}"))?;
    let svg = std::fs::read(path).map_err(|e| format!("{path}: {e}"))?;
    for profiles in [Profiles::Flat, Profiles::Suggested] {
        let opts = BuildOptions {
            profiles,
            ..BuildOptions::default()
        };
        let mut p =
            Project::open(&svg, None, GuideInput::Learned, &opts).map_err(|e| format!("{e}"))?;
        let layout = p.layout().clone();
        let mut ms: Vec<f64> = (0..n)
            .map(|_| {
                let t = Instant::now();
                p.set_layout(layout.clone()).unwrap();
                t.elapsed().as_secs_f64() * 1e3
            })
            .collect();
        ms.sort_by(f64::total_cmp);
        println!("{profiles:?}: model rebuild median {:.2} ms", ms[n / 2]);
    }
    Ok(())
}
