//! Renders one view of a clipart `N` times as the CLI builds it (learned guide, no
//! annotations), for instruction counts under callgrind: `view_cost FILE.svg VIEW
//! suggested|flat [N]` (SVG and 512 px PNG, as `clipflip build` writes them). `N = 4`
//! less `N = 1` is the cost of a view with the model's build taken out; the ratio of the
//! two profile choices is what curved parts cost a user.

use clipflip_pipeline::{BuildOptions, GuideInput, Profiles, Project};
use clipflip_render::{render, Camera, RenderOptions};

fn main() -> Result<(), String> {
    let args: Vec<String> = std::env::args().collect();
    let usage = "usage: view_cost FILE.svg VIEW suggested|flat [N]";
    let path = args.get(1).ok_or(usage)?;
    let view = args.get(2).ok_or(usage)?;
    let profiles: Profiles = args.get(3).ok_or(usage)?.parse()?;
    let n: usize = args
        .get(4)
        .map_or(Ok(1), |s| s.parse())
        .map_err(|e| format!("{e}"))?;
    let svg = std::fs::read(path).map_err(|e| format!("{path}: {e}"))?;
    let opts = BuildOptions {
        profiles,
        ..BuildOptions::default()
    };
    let project =
        Project::open(&svg, None, GuideInput::Learned, &opts).map_err(|e| format!("{e}"))?;
    let curved: Vec<_> = project
        .model()
        .instances
        .iter()
        .filter(|m| !m.mesh.facets.is_empty())
        .collect();
    eprintln!(
        "{} curved instances, {} facets",
        curved.len(),
        curved.iter().map(|m| m.mesh.facets.len()).sum::<usize>()
    );
    let camera = Camera::named(view).map_err(|e| format!("{e}"))?;
    let options = RenderOptions::default();
    for _ in 0..n {
        let s = render(project.model(), project.style(), &camera, &options)
            .map_err(|e| format!("{e}"))?;
        std::hint::black_box(s);
    }
    Ok(())
}
