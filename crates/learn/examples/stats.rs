//! Per category and view class: drawings, mean parts, mean and spread of D/S.
use clipflip_learn::{dataset, DataOptions};
fn main() {
    let objects: u64 = std::env::args().nth(1).map_or(20, |s| s.parse().unwrap());
    let data = DataOptions {
        objects,
        ..DataOptions::default()
    };
    let s = dataset::generate(&data, |_| true);
    let mut rows: std::collections::BTreeMap<(String, String), Vec<(f64, usize)>> =
        Default::default();
    for x in &s {
        rows.entry((
            x.category.to_string(),
            format!("{:?}{}", x.view, if x.three_quarter { "-tq" } else { "" }),
        ))
        .or_default()
        .push((x.depth_log.exp(), x.parts()));
    }
    for ((c, v), xs) in rows {
        let n = xs.len() as f64;
        let m = xs.iter().map(|x| x.0).sum::<f64>() / n;
        let sd = (xs.iter().map(|x| (x.0 - m).powi(2)).sum::<f64>() / n).sqrt();
        let parts = xs.iter().map(|x| x.1).sum::<usize>() as f64 / n;
        println!(
            "{c:<16} {v:<10} n {:>4}  D/D0 {m:.3} ± {sd:.3}  parts {parts:.1}",
            xs.len()
        );
    }
}
