//! Profiles against flat on generated cases with round truth parts:
//!
//! ```text
//! cargo run -p clipflip-eval --release --example profiles -- [OBJECTS] [exact|learned]
//! ```
//!
//! Every generated case (OBJECTS per category, default 2; objects from index 2⁴⁰, never
//! trained on) that has a part round across its view axis (a cylinder seen from the side,
//! a ball: the generator's profile truth) is built twice with the same guide (`exact`:
//! the truth itself, so that the layout is as good as extrusion gets; `learned`: the
//! default), once with every part flat and once with the suggested profiles. Printed per
//! category: the volume IoU of the round truth parts alone against the reconstruction's
//! instances of the same elements, and of the whole object, both after the benchmark's
//! shift along the view axis.

use std::collections::BTreeMap;

use clipflip_eval::synthetic::{synthetic_cases, SyntheticOptions};
use clipflip_eval::{view_axis, volume_iou, Assembly};
use clipflip_geom::View;
use clipflip_pipeline::{BuildOptions, GuideFrame, GuideInput, Profiles, Project};
use rayon::prelude::*;

/// The reconstruction's instance ids name their part (`path3/1`) and copy (`@k`); the
/// truth's objects name the element and copy: `/k` (a region of a split element) is
/// dropped to compare.
fn element_of(name: &str) -> String {
    let (base, copy) = match name.split_once('@') {
        Some((b, c)) => (b, Some(c)),
        None => (name, None),
    };
    let base = base.split_once('/').map_or(base, |(b, _)| b);
    match copy {
        Some(c) => format!("{base}@{c}"),
        None => base.to_string(),
    }
}

/// The element a truth object or a part id comes from, copies and regions dropped.
fn part_base(name: &str) -> &str {
    let b = name.split_once('@').map_or(name, |(b, _)| b);
    b.split_once('/').map_or(b, |(b, _)| b)
}

fn only(a: &Assembly, keep: impl Fn(&str) -> bool) -> Assembly {
    Assembly {
        vertices: a.vertices.clone(),
        solids: a.solids.iter().filter(|s| keep(&s.name)).cloned().collect(),
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let objects: u64 = args.next().map(|s| s.parse()).transpose()?.unwrap_or(2);
    let exact = args.next().as_deref() != Some("learned");
    let cases = synthetic_cases(&SyntheticOptions {
        objects,
        ..SyntheticOptions::default()
    });
    let with_round: Vec<_> = cases.iter().filter(|c| !c.round.is_empty()).collect();
    eprintln!(
        "{} of {} cases have round truth parts; guide {}",
        with_round.len(),
        cases.len(),
        if exact { "exact" } else { "learned" }
    );
    // (category, [flat round, suggested round, flat whole, suggested whole], confusion,
    // the learned guide's (truth round, probability) per part)
    type Row = (String, [f64; 4], [usize; 4], Vec<(bool, f64)>);
    let rows: Vec<Row> = with_round
        .par_iter()
        .filter_map(|c| {
            let truth = Assembly::from_obj(c.truth_obj.as_bytes()).ok()?;
            let view: View = c.view.parse().ok()?;
            let axis = view_axis(view);
            let mut out = [0.0; 4];
            // Parts by truth (round or not) and suggestion (round or not):
            // [round→round, round→other, other→round, other→other].
            let mut confusion = [0usize; 4];
            let mut probs = Vec::new();
            for (k, profiles) in [Profiles::Flat, Profiles::Suggested]
                .into_iter()
                .enumerate()
            {
                let guide = if exact {
                    GuideInput::File {
                        name: "truth.obj".into(),
                        bytes: c.truth_obj.clone().into_bytes(),
                        frame: GuideFrame::World,
                    }
                } else {
                    GuideInput::Learned
                };
                let options = BuildOptions {
                    profiles,
                    ..BuildOptions::default()
                };
                let p = Project::open(
                    c.clipart_svg.as_bytes(),
                    Some(&c.annotations_json),
                    guide,
                    &options,
                )
                .ok()?;
                if profiles == Profiles::Suggested {
                    for pp in p.profiles().iter().filter(|pp| pp.source == "suggested") {
                        let truth_round =
                            c.round.iter().any(|r| part_base(r) == part_base(&pp.part));
                        let said_round = pp.profile == clipflip_structure::Profile::Round;
                        if let Some(p) = pp.round_probability {
                            probs.push((truth_round, p));
                        }
                        confusion[2 * usize::from(!truth_round) + usize::from(!said_round)] += 1;
                    }
                }
                let obj = clipflip_model::to_obj(p.model(), "model.mtl");
                let mut recon = Assembly::from_obj(obj.as_bytes()).ok()?;
                // The benchmark's shift: the midpoints of the extents along the view axis.
                let (tb, rb) = (truth.bbox(), recon.bbox());
                let mut d = [0.0; 3];
                d[axis] = 0.5 * (tb.min[axis] + tb.max[axis]) - 0.5 * (rb.min[axis] + rb.max[axis]);
                recon.translate(d);
                let t_round = only(&truth, |n| c.round.iter().any(|r| r == n));
                let r_round = only(&recon, |n| c.round.contains(&element_of(n)));
                if r_round.solids.is_empty() {
                    return None;
                }
                out[k] = volume_iou(&t_round, &r_round, 40_000, 7);
                out[2 + k] = volume_iou(&truth, &recon, 40_000, 7);
            }
            Some((c.category.clone(), out, confusion, probs))
        })
        .collect();
    let mut by: BTreeMap<String, (usize, [f64; 4])> = BTreeMap::new();
    let mut confusion = [0usize; 4];
    for (_, _, c, _) in &rows {
        for (acc, x) in confusion.iter_mut().zip(c) {
            *acc += x;
        }
    }
    for (cat, v, _, _) in &rows {
        let e = by.entry(cat.clone()).or_default();
        e.0 += 1;
        for (acc, x) in e.1.iter_mut().zip(v) {
            *acc += x;
        }
    }
    println!("| category | cases | round parts: flat | suggested | whole: flat | suggested |");
    println!("|---|---|---|---|---|---|");
    let mut all = [0.0; 4];
    for (cat, (n, s)) in &by {
        let m = s.map(|x| x / *n as f64);
        println!(
            "| {cat} | {n} | {:.3} | {:.3} | {:.3} | {:.3} |",
            m[0], m[1], m[2], m[3]
        );
        for (acc, x) in all.iter_mut().zip(s) {
            *acc += x;
        }
    }
    let n = rows.len().max(1) as f64;
    println!(
        "| all | {} | {:.3} | {:.3} | {:.3} | {:.3} |",
        rows.len(),
        all[0] / n,
        all[1] / n,
        all[2] / n,
        all[3] / n
    );
    println!(
        "\nparts suggested round: {} of {} round truth parts, {} of {} others",
        confusion[0],
        confusion[0] + confusion[1],
        confusion[2],
        confusion[2] + confusion[3]
    );
    let probs: Vec<(bool, f64)> = rows.iter().flat_map(|r| r.3.iter().copied()).collect();
    if !probs.is_empty() {
        println!("\nlearned round head, by threshold: precision / recall");
        for t in [0.1, 0.2, 0.3, 0.4, 0.5] {
            let tp = probs.iter().filter(|(r, p)| *r && *p >= t).count();
            let fp = probs.iter().filter(|(r, p)| !*r && *p >= t).count();
            let pos = probs.iter().filter(|(r, _)| *r).count();
            println!(
                "  {t:.1}: {:.3} / {:.3}",
                tp as f64 / (tp + fp).max(1) as f64,
                tp as f64 / pos.max(1) as f64
            );
        }
    }
    Ok(())
}
