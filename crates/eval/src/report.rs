//! The table `clipflip eval` prints: per case its scores beside the flat baseline's,
//! then the means.

use std::fmt::Write as _;

use clipflip_geom::View;
use serde::Serialize;

use crate::camera::ScoreView;
use crate::score::Scores;

/// The baseline at one depth.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct BaselineScores {
    /// The depth as a fraction of the drawing's size.
    pub depth_fraction: f64,
    pub scores: Scores,
}

/// One case's result: the reconstruction's scores, or why there are none.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CaseReport {
    pub name: String,
    pub view: View,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub category: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub group: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub scores: Option<Scores>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
    /// The flat baseline at each depth of [`crate::BASELINE_DEPTHS`].
    pub baseline: Vec<BaselineScores>,
}

/// Means over the cases that were scored.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Means {
    pub cases: usize,
    pub input_view: f64,
    pub novel_mean: f64,
    pub volume: f64,
}

impl Means {
    pub fn of<'a>(scores: impl IntoIterator<Item = &'a Scores>) -> Means {
        let mut m = Means::default();
        for s in scores {
            m.cases += 1;
            m.input_view += s.input_view.iou;
            m.novel_mean += s.novel_mean;
            m.volume += s.volume;
        }
        if m.cases > 0 {
            let n = m.cases as f64;
            m.input_view /= n;
            m.novel_mean /= n;
            m.volume /= n;
        }
        m
    }
}

/// The reconstruction's means, and the baseline's at each depth (over the same cases).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Summary {
    pub scored: Means,
    pub failed: usize,
    pub baseline: Vec<(f64, Means)>,
}

impl Summary {
    pub fn of(reports: &[CaseReport]) -> Summary {
        let scored: Vec<&CaseReport> = reports.iter().filter(|r| r.scores.is_some()).collect();
        let depths: Vec<f64> = reports
            .first()
            .map(|r| r.baseline.iter().map(|b| b.depth_fraction).collect())
            .unwrap_or_default();
        Summary {
            scored: Means::of(scored.iter().filter_map(|r| r.scores.as_ref())),
            failed: reports.len() - scored.len(),
            baseline: depths
                .iter()
                .enumerate()
                .map(|(k, &f)| {
                    (
                        f,
                        Means::of(
                            scored
                                .iter()
                                .filter_map(|r| r.baseline.get(k).map(|b| &b.scores)),
                        ),
                    )
                })
                .collect(),
        }
    }
}

/// The table: one row per case (input view, the four table views with `-` for the input
/// view's own axis, novel_mean, volume, then the baseline's novel_mean and volume at the
/// middle depth), then the means, then the baseline's means at every depth.
pub fn table(reports: &[CaseReport]) -> String {
    let mid = reports.first().map(|r| r.baseline.len() / 2).unwrap_or(0);
    let mid_label = reports
        .first()
        .and_then(|r| r.baseline.get(mid))
        .map(|b| format!("flat {:.0}%", b.depth_fraction * 100.0))
        .unwrap_or_else(|| "flat".into());
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{:<22} {:<6} {:>6} {:>6} {:>6} {:>6} {:>7} {:>6} {:>6}  | {:^15}",
        "case", "view", "input", "front", "right", "top", "upper45", "novel", "volume", mid_label
    );
    let _ = writeln!(
        out,
        "{:<22} {:<6} {:>6} {:>6} {:>6} {:>6} {:>7} {:>6} {:>6}  | {:>6} {:>8}",
        "", "", "", "", "", "", "", "mean", "", "novel", "volume"
    );
    for r in reports {
        let base = r
            .baseline
            .get(mid)
            .map(|b| format!("{:>6.3} {:>8.3}", b.scores.novel_mean, b.scores.volume))
            .unwrap_or_default();
        match (&r.scores, &r.error) {
            (Some(s), _) => {
                let cell = |v: ScoreView| {
                    s.novel
                        .iter()
                        .find(|n| n.view == v)
                        .map(|n| format!("{:.3}", n.iou))
                        .unwrap_or_else(|| "-".into())
                };
                let [f, rt, t, u] = ScoreView::TABLE.map(cell);
                let _ = writeln!(
                    out,
                    "{:<22} {:<6} {:>6.3} {:>6} {:>6} {:>6} {:>7} {:>6.3} {:>6.3}  | {base}",
                    r.name,
                    r.view.name(),
                    s.input_view.iou,
                    f,
                    rt,
                    t,
                    u,
                    s.novel_mean,
                    s.volume
                );
            }
            (None, err) => {
                let _ = writeln!(
                    out,
                    "{:<22} {:<6} FAILED: {}",
                    r.name,
                    r.view.name(),
                    err.as_deref().unwrap_or("no scores")
                );
            }
        }
    }
    let s = Summary::of(reports);
    let _ = writeln!(
        out,
        "{:<22} {:<6} {:>6.3} {:>6} {:>6} {:>6} {:>7} {:>6.3} {:>6.3}  | {}",
        format!("mean ({} cases)", s.scored.cases),
        "",
        s.scored.input_view,
        "",
        "",
        "",
        "",
        s.scored.novel_mean,
        s.scored.volume,
        s.baseline
            .get(mid)
            .map(|(_, m)| format!("{:>6.3} {:>8.3}", m.novel_mean, m.volume))
            .unwrap_or_default()
    );
    for (f, m) in &s.baseline {
        let _ = writeln!(
            out,
            "flat baseline {:>3.0}%: novel_mean {:.3}, volume {:.3}",
            f * 100.0,
            m.novel_mean,
            m.volume
        );
    }
    if s.failed > 0 {
        let _ = writeln!(out, "{} case(s) failed", s.failed);
    }
    for (label, key) in [("group", true), ("category", false)] {
        let by = by_key(reports, key);
        if by.len() < 2 {
            continue;
        }
        let _ = writeln!(out, "by {label}:");
        for (k, m) in by {
            let _ = writeln!(
                out,
                "  {:<20} {:>3} cases  novel_mean {:.3}  volume {:.3}",
                k, m.cases, m.novel_mean, m.volume
            );
        }
    }
    out
}

/// The scored cases' means by group (`group == true`) or by category.
pub fn by_key(reports: &[CaseReport], group: bool) -> Vec<(String, Means)> {
    let mut keys: Vec<String> = reports
        .iter()
        .filter_map(|r| {
            if group {
                r.group.clone()
            } else {
                r.category.clone()
            }
        })
        .collect();
    keys.sort();
    keys.dedup();
    keys.into_iter()
        .map(|k| {
            let m = Means::of(
                reports
                    .iter()
                    .filter(|r| {
                        let rk = if group { &r.group } else { &r.category };
                        rk.as_deref() == Some(k.as_str())
                    })
                    .filter_map(|r| r.scores.as_ref()),
            );
            (k, m)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::score::ViewScore;

    fn scores(novel: f64, volume: f64) -> Scores {
        Scores {
            input_view: ViewScore {
                view: ScoreView::Canonical(View::Front),
                iou: 1.0,
            },
            novel: ScoreView::novel(View::Front)
                .into_iter()
                .map(|view| ViewScore { view, iou: novel })
                .collect(),
            novel_mean: novel,
            volume,
            shift: 0.0,
        }
    }

    #[test]
    fn table_has_rows_means_and_failures() {
        let base = |v| {
            vec![BaselineScores {
                depth_fraction: 0.2,
                scores: scores(v, v),
            }]
        };
        let reports = vec![
            CaseReport {
                category: None,
                group: None,
                name: "a".into(),
                view: View::Front,
                scores: Some(scores(0.9, 0.8)),
                error: None,
                baseline: base(0.3),
            },
            CaseReport {
                category: None,
                group: None,
                name: "b".into(),
                view: View::Front,
                scores: Some(scores(0.7, 0.6)),
                error: None,
                baseline: base(0.5),
            },
            CaseReport {
                category: None,
                group: None,
                name: "c".into(),
                view: View::Front,
                scores: None,
                error: Some("boom".into()),
                baseline: base(0.1),
            },
        ];
        let t = table(&reports);
        assert!(
            t.contains("c                      front  FAILED: boom"),
            "{t}"
        );
        assert!(t.contains("mean (2 cases)"), "{t}");
        let s = Summary::of(&reports);
        assert!((s.scored.novel_mean - 0.8).abs() < 1e-12);
        assert!((s.scored.volume - 0.7).abs() < 1e-12);
        // The baseline's means are over the scored cases only.
        assert!((s.baseline[0].1.volume - 0.4).abs() < 1e-12);
        assert_eq!(s.failed, 1);
        assert!(
            t.contains("flat baseline  20%: novel_mean 0.400, volume 0.400"),
            "{t}"
        );
    }
}
