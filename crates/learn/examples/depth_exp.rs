//! The object-depth head alone, on held-out groups, with several feature sets:
//! `depth_exp -- OBJECTS`
use clipflip_guide::learned::{features, Link};
use clipflip_learn::{dataset, fit::fit, DataOptions, TreeParams};

fn main() {
    let objects: u64 = std::env::args().nth(1).map_or(40, |s| s.parse().unwrap());
    let held = ["seats", "appliances", "boats", "tools", "road_vehicles"];
    let data = dataset::generate(
        &DataOptions {
            objects,
            ..DataOptions::default()
        },
        |_| true,
    );
    let test = dataset::generate(
        &DataOptions {
            objects: objects / 3,
            first: 1 << 40,
            ..DataOptions::default()
        },
        |_| true,
    );
    let names = features::object_row_names();
    let sets: Vec<(&str, Vec<&str>)> = vec![
        ("all", names.clone()),
        (
            "no colour",
            names
                .iter()
                .copied()
                .filter(|n| {
                    ![
                        "colours_log",
                        "mean_luminance",
                        "dark_share",
                        "round_dark",
                        "p1_luminance",
                        "p2_luminance",
                        "p3_luminance",
                    ]
                    .contains(n)
                })
                .collect(),
        ),
        (
            "shape core",
            vec![
                "parts_log",
                "sil_aspect_log",
                "sil_fill",
                "sym_lr",
                "sym_tb",
                "largest_share",
                "bottom_cover",
                "bottom_runs",
                "top_cover",
                "max_elongation",
                "sil_holes",
                "round_low",
                "bands",
                "sil_width_top",
                "sil_width_mid",
                "sil_width_low",
                "p1_area",
                "p1_w",
                "p1_h",
                "p1_elongation",
                "p2_area",
                "p2_w",
                "p2_h",
                "view_front",
                "view_side",
                "view_top",
                "rules_depth",
                "prior_depth",
            ],
        ),
        (
            "view+prior",
            vec![
                "view_front",
                "view_side",
                "view_top",
                "sil_aspect_log",
                "prior_depth",
            ],
        ),
    ];
    for (label, set) in sets {
        let cols: Vec<usize> = set
            .iter()
            .map(|n| names.iter().position(|m| m == n).unwrap())
            .collect();
        for p in [
            TreeParams {
                trees: 150,
                depth: 5,
                ..TreeParams::default()
            },
            TreeParams {
                trees: 150,
                depth: 3,
                min_leaf_weight: 50.0,
                ..TreeParams::default()
            },
        ] {
            let train: Vec<&dataset::Sample> =
                data.iter().filter(|s| !held.contains(&s.group)).collect();
            let rows: Vec<Vec<f64>> = train
                .iter()
                .map(|s| {
                    let r = s.features.object_row(&s.prior);
                    cols.iter().map(|&c| r[c]).collect()
                })
                .collect();
            let y: Vec<f64> = train.iter().map(|s| s.depth_log).collect();
            let w: Vec<f64> = train.iter().map(|s| s.weight).collect();
            let e = fit(
                "depth",
                rows.len(),
                cols.len(),
                &|i, b: &mut Vec<f64>| b.extend_from_slice(&rows[i]),
                &y,
                &w,
                Link::Identity,
                &p,
            )
            .unwrap();
            for lam in [0.25, 0.5, 0.75] {
                let mut h: Vec<f64> = test
                    .iter()
                    .filter(|s| held.contains(&s.group) && s.weight >= 0.5)
                    .map(|s| {
                        let r = s.features.object_row(&s.prior);
                        let x: Vec<f64> = cols.iter().map(|&c| r[c]).collect();
                        (lam * e.predict(&x) - s.depth_log).abs()
                    })
                    .collect();
                let mut i: Vec<f64> = test
                    .iter()
                    .filter(|s| !held.contains(&s.group) && s.weight >= 0.5)
                    .map(|s| {
                        let r = s.features.object_row(&s.prior);
                        let x: Vec<f64> = cols.iter().map(|&c| r[c]).collect();
                        (lam * e.predict(&x) - s.depth_log).abs()
                    })
                    .collect();
                h.sort_by(f64::total_cmp);
                i.sort_by(f64::total_cmp);
                println!(
                    "   shrink {lam}: held-out median {:.3}  seen median {:.3}",
                    h[h.len() / 2],
                    i[i.len() / 2]
                );
            }
            let err = |keep: &dyn Fn(&dataset::Sample) -> bool| {
                // Weighted like the training set: canonical views count most.
                let mut v: Vec<f64> = test
                    .iter()
                    .filter(|s| keep(s) && s.weight >= 0.5)
                    .map(|s| {
                        let r = s.features.object_row(&s.prior);
                        let x: Vec<f64> = cols.iter().map(|&c| r[c]).collect();
                        (e.predict(&x) - s.depth_log).abs()
                    })
                    .collect();
                v.sort_by(f64::total_cmp);
                (v[v.len() / 2], v.iter().sum::<f64>() / v.len() as f64)
            };
            let zero = {
                let mut v: Vec<f64> = test
                    .iter()
                    .filter(|s| held.contains(&s.group) && s.weight >= 0.5)
                    .map(|s| s.depth_log.abs())
                    .collect();
                v.sort_by(f64::total_cmp);
                v[v.len() / 2]
            };
            let (hm, ha) = err(&|s| held.contains(&s.group));
            let (im, ia) = err(&|s| !held.contains(&s.group));
            println!("{label:<12} depth {} leaf {:>3}: held-out median {hm:.3} mean {ha:.3}  seen median {im:.3} mean {ia:.3}  (prior alone on held-out: {zero:.3})", p.depth, p.min_leaf_weight);
        }
    }
}
