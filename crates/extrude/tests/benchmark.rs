//! The public benchmark cases: truth recovery with a perfect guide, input-view order, and
//! the volume IoU of the paper's point sets against the default attribution.

mod common;

use clipflip_extrude::{drawing_size, solve, Attribution, LayoutSource, SolveOptions, Solver};
use common::{case, check_order, zd, CASES};

#[test]
fn exact_guide_recovers_every_instance_within_two_percent() {
    for name in CASES {
        let c = case(name);
        let guide = c.guide("guide_exact.obj");
        let layout = solve(&c.clipart, &c.structure, &guide, &SolveOptions::default()).unwrap();
        let truth = c.truth_zd();
        let size = c.clipart.view_box.width().max(c.clipart.view_box.height());
        for (inst, &(z, d)) in layout.instances.iter().zip(&truth) {
            assert_eq!(inst.source, LayoutSource::Guide, "{name} {}", inst.id);
            assert!(
                (inst.z - z).abs() <= 0.02 * size && (inst.d - d).abs() <= 0.02 * size,
                "{name} {}: z {:.3} d {:.3}, truth z {z:.3} d {d:.3}",
                inst.id,
                inst.z,
                inst.d
            );
            // Flush parts painted in order (the chair's posts on its back panel) differ
            // by the order margin only: a same_thickness group is not thickened by a
            // visible amount (it was 4.17 for a true 4 at ε = 1e-3 L).
            assert!(
                (inst.d - d).abs() <= 0.005 * size,
                "{name} {}: d {:.3}, truth d {d:.3}",
                inst.id,
                inst.d
            );
        }
    }
}

#[test]
fn layouts_paint_like_the_clipart_seen_from_the_input_view() {
    for name in CASES {
        let c = case(name);
        for file in ["guide_exact.obj", "guide_noisy.ply"] {
            let guide = c.guide(file);
            for attribution in [Attribution::Attributed, Attribution::Paper] {
                for solver in [Solver::Exact, Solver::Greedy] {
                    let o = SolveOptions {
                        solver,
                        attribution,
                        ..SolveOptions::default()
                    };
                    let layout = solve(&c.clipart, &c.structure, &guide, &o).unwrap();
                    let margin = o.order_margin * drawing_size(&c.clipart, &c.structure);
                    check_order(
                        &layout,
                        &c.structure,
                        margin,
                        &format!("{name} {file} {attribution:?} {solver:?}"),
                    );
                }
            }
        }
    }
}

#[test]
fn attribution_beats_the_papers_point_sets_on_volume_iou() {
    let mut report = String::from("case                 guide   paper  attributed\n");
    let mut mean = [[0.0; 2]; 2];
    for name in CASES {
        let c = case(name);
        let truth = c.truth_zd();
        for (g, file) in ["guide_exact.obj", "guide_noisy.ply"].iter().enumerate() {
            let guide = c.guide(file);
            let mut iou = [0.0; 2];
            for (a, attribution) in [Attribution::Paper, Attribution::Attributed]
                .into_iter()
                .enumerate()
            {
                let o = SolveOptions {
                    attribution,
                    ..SolveOptions::default()
                };
                let layout = solve(&c.clipart, &c.structure, &guide, &o).unwrap();
                iou[a] = c.volume_iou(&zd(&layout), &truth);
                mean[g][a] += iou[a] / CASES.len() as f64;
            }
            report += &format!(
                "{name:20} {:6} {:.3}  {:.3}\n",
                if g == 0 { "exact" } else { "noisy" },
                iou[0],
                iou[1]
            );
        }
    }
    report += &format!(
        "mean                 exact  {:.3}  {:.3}\nmean                 noisy  {:.3}  {:.3}\n",
        mean[0][0], mean[0][1], mean[1][0], mean[1][1]
    );
    println!("{report}");
    assert!(mean[0][1] > mean[0][0], "{report}");
    assert!(mean[0][1] >= 0.95, "{report}");
    assert!(mean[1][1] >= mean[1][0], "{report}");
}

/// Denoising the noisy point clouds (what the pipeline does for point-cloud guides) lifts
/// the mean volume IoU on the public cases and on our own; the floors sit just under the
/// measured means (public 0.900, own 0.936 with the default attribution and solver; raw
/// 0.661 and 0.774).
#[test]
fn denoising_the_noisy_guides_lifts_the_volume_iou() {
    use clipflip_extrude::denoise::DenoiseOptions;
    let mut dirs: Vec<std::path::PathBuf> = CASES
        .iter()
        .map(|n| common::fixtures().join("benchmark").join(n))
        .collect();
    let mut own: Vec<_> = std::fs::read_dir(common::fixtures().join("cases"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.is_dir())
        .collect();
    own.sort();
    assert!(own.len() >= 12, "own cases: {own:?}");
    dirs.extend(own);
    let mut report = String::new();
    let (mut public, mut ours) = ([0.0; 2], [0.0; 2]);
    let denoised = SolveOptions {
        denoise: Some(DenoiseOptions::default()),
        ..SolveOptions::default()
    };
    for (ci, dir) in dirs.iter().enumerate() {
        let c = common::case_at(dir);
        let truth = c.truth_zd();
        let guide = c.guide("guide_noisy.ply");
        let mut iou = [0.0; 2];
        for (k, o) in [SolveOptions::default(), denoised].iter().enumerate() {
            let layout = solve(&c.clipart, &c.structure, &guide, o).unwrap();
            iou[k] = c.volume_iou(&zd(&layout), &truth);
            if ci < CASES.len() {
                public[k] += iou[k] / CASES.len() as f64
            } else {
                ours[k] += iou[k] / (dirs.len() - CASES.len()) as f64
            }
        }
        report += &format!("{:24} raw {:.3} denoised {:.3}\n", c.name, iou[0], iou[1]);
    }
    report += &format!(
        "public mean raw {:.3} denoised {:.3}\nown mean raw {:.3} denoised {:.3}\n",
        public[0], public[1], ours[0], ours[1]
    );
    println!("{report}");
    assert!(public[1] >= 0.88, "{report}");
    assert!(ours[1] >= 0.925, "{report}");
    assert!(
        public[1] >= public[0] + 0.1 && ours[1] >= ours[0] + 0.1,
        "{report}"
    );
}
