//! The benchmark's scores (`shared/benchmark/README.md`, "Scores"): silhouette IoU from
//! the input and the novel views, and volume IoU, after centring the depth extent.

use clipflip_geom::View;
use serde::Serialize;

use crate::assembly::{Aabb, Assembly};
use crate::camera::{view_axis, ScoreView};
use crate::inside::InsideTest;
use crate::silhouette::{project, silhouette, Window};
use crate::Error;
use clipflip_geom::Rng;

/// How the scores are taken. The defaults are the benchmark's rules.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ScoreOptions {
    /// Silhouette images are `resolution × resolution` pixels; default 256.
    pub resolution: usize,
    /// Margin around the union's bounding box on every side, as a fraction of its larger
    /// side; default 0.12.
    pub padding: f64,
    /// Uniform samples in the joint bounding box for the volume IoU; default 40,000. The
    /// standard error of the IoU is about `sqrt(IoU (1 − IoU) / (samples × f))`, `f` the
    /// fraction of the box the union fills: ±0.005 for an IoU of 0.5 in a box one fifth
    /// full.
    pub volume_samples: usize,
    /// Seed of the sampler; fixed so that scores are reproducible. Default 0x5eed.
    pub seed: u64,
}

impl Default for ScoreOptions {
    fn default() -> ScoreOptions {
        ScoreOptions {
            resolution: 256,
            padding: 0.12,
            volume_samples: 40_000,
            seed: 0x5eed,
        }
    }
}

/// One view's silhouette IoU.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ViewScore {
    pub view: ScoreView,
    pub iou: f64,
}

/// The scores of one reconstruction against its truth.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Scores {
    /// Silhouette IoU from the input view itself.
    pub input_view: ViewScore,
    /// Silhouette IoU from each novel view, in [`ScoreView::TABLE`] order.
    pub novel: Vec<ViewScore>,
    /// The mean of [`Scores::novel`].
    pub novel_mean: f64,
    /// Volume IoU of the solids (inside = inside any instance).
    pub volume: f64,
    /// How far the reconstruction was moved along the input view's axis to centre it.
    pub shift: f64,
}

/// Scores `recon` against `truth`, both in the world frame, for a clipart drawn from
/// `input`. `recon` is first moved along the input view's axis so that the midpoint of
/// its extent there equals the truth's (the depth origin cannot be observed).
pub fn score(
    truth: &Assembly,
    recon: &Assembly,
    input: View,
    options: &ScoreOptions,
) -> Result<Scores, Error> {
    if options.resolution == 0 || options.resolution > 8192 {
        return Err(Error::InvalidOption {
            name: "resolution",
            reason: format!("must be 1 to 8192 pixels, got {}", options.resolution),
        });
    }
    if !(options.padding.is_finite() && options.padding >= 0.0) {
        return Err(Error::InvalidOption {
            name: "padding",
            reason: format!("must be a non-negative fraction, got {}", options.padding),
        });
    }
    if truth.triangle_count() == 0 || recon.triangle_count() == 0 {
        return Err(Error::Empty);
    }
    let axis = view_axis(input);
    let (tb, rb) = (truth.bbox(), recon.bbox());
    let shift = 0.5 * (tb.min[axis] + tb.max[axis]) - 0.5 * (rb.min[axis] + rb.max[axis]);
    let mut recon = recon.clone();
    let mut d = [0.0; 3];
    d[axis] = shift;
    recon.translate(d);

    let view_iou = |view: ScoreView| {
        let window = Window::around(
            project(truth, view)
                .into_iter()
                .chain(project(&recon, view)),
            options.padding,
        );
        let a = silhouette(truth, view, window, options.resolution);
        let b = silhouette(&recon, view, window, options.resolution);
        ViewScore {
            view,
            iou: a.iou(&b),
        }
    };
    let novel: Vec<ViewScore> = ScoreView::novel(input).into_iter().map(view_iou).collect();
    let novel_mean = novel.iter().map(|v| v.iou).sum::<f64>() / novel.len() as f64;
    Ok(Scores {
        input_view: view_iou(ScoreView::Canonical(input)),
        novel,
        novel_mean,
        volume: volume_iou(truth, &recon, options.volume_samples, options.seed),
        shift,
    })
}

/// Volume IoU by uniform samples in the joint bounding box.
pub fn volume_iou(a: &Assembly, b: &Assembly, samples: usize, seed: u64) -> f64 {
    let bbox: Aabb = a.bbox().union(b.bbox());
    let (ta, tb) = (InsideTest::new(a), InsideTest::new(b));
    let mut rng = Rng::new(seed);
    let (mut inter, mut union) = (0usize, 0usize);
    for _ in 0..samples {
        let p = [0, 1, 2].map(|k| rng.range(bbox.min[k], bbox.max[k]));
        let (ia, ib) = (ta.contains(p), tb.contains(p));
        inter += usize::from(ia && ib);
        union += usize::from(ia || ib);
    }
    if union == 0 {
        1.0
    } else {
        inter as f64 / union as f64
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::extrude::box_solid;

    fn boxes(list: &[([f64; 3], [f64; 3])]) -> Assembly {
        let mut a = Assembly::default();
        for (i, (lo, hi)) in list.iter().enumerate() {
            box_solid(&mut a, &format!("b{i}"), *lo, *hi);
        }
        a
    }

    #[test]
    fn identical_models_score_one_after_any_depth_shift() {
        let t = boxes(&[
            ([0.0, 0.0, 0.0], [10.0, 4.0, 2.0]),
            ([2.0, 4.0, -3.0], [4.0, 9.0, 5.0]),
        ]);
        let mut r = t.clone();
        r.translate([0.0, 0.0, 17.0]);
        let s = score(&t, &r, View::Front, &ScoreOptions::default()).unwrap();
        assert!((s.shift + 17.0).abs() < 1e-12);
        assert_eq!(s.volume, 1.0);
        assert_eq!(s.novel_mean, 1.0);
        assert_eq!(s.input_view.iou, 1.0);
    }

    /// Two boxes whose answer is known by hand. Truth: a 10×10×10 cube. Reconstruction:
    /// the same square face, 5 deep (front input, so it is centred in Z onto the cube's
    /// middle). Volume IoU = 500 / 1000 = 0.5. Front: the same square, 1.0. Right and
    /// top: a 10×5 rectangle inside a 10×10 square, 0.5. upper45 looks along
    /// d = (½, √2/2, ½); a box's projected area is Σ |d_k| × (area of the faces normal to
    /// k): the cube 50 + 70.71 + 50, the thin box 25 + 35.36 + 50, and the thin box's
    /// silhouette lies inside the cube's, so IoU = 110.36 / 170.71 = 0.646.
    #[test]
    fn half_depth_box_scores_what_it_should() {
        let t = boxes(&[([0.0, 0.0, 0.0], [10.0, 10.0, 10.0])]);
        let r = boxes(&[([0.0, 0.0, 40.0], [10.0, 10.0, 45.0])]);
        let s = score(&t, &r, View::Front, &ScoreOptions::default()).unwrap();
        assert!((s.shift + 37.5).abs() < 1e-12);
        assert!((s.volume - 0.5).abs() < 0.01, "{}", s.volume);
        assert_eq!(s.input_view.iou, 1.0);
        let iou = |n: &str| s.novel.iter().find(|v| v.view.name() == n).unwrap().iou;
        assert!((iou("right") - 0.5).abs() < 0.01, "{}", iou("right"));
        assert!((iou("top") - 0.5).abs() < 0.01, "{}", iou("top"));
        let h = std::f64::consts::FRAC_1_SQRT_2;
        let want = (25.0 + 50.0 * h + 50.0) / (50.0 + 100.0 * h + 50.0);
        assert!(
            (iou("upper45") - want).abs() < 0.01,
            "{} vs {want}",
            iou("upper45")
        );
        assert!((s.novel_mean - (1.0 + want) / 3.0).abs() < 0.01);
    }

    /// Two unit-volume boxes overlapping by a third in X, scored as volumes only.
    #[test]
    fn overlap_of_two_boxes() {
        let a = boxes(&[([0.0, 0.0, 0.0], [3.0, 1.0, 1.0])]);
        let b = boxes(&[([2.0, 0.0, 0.0], [5.0, 1.0, 1.0])]);
        // Intersection 1, union 5.
        let v = volume_iou(&a, &b, 40_000, 1);
        assert!((v - 0.2).abs() < 0.01, "{v}");
        // Inside any instance: overlapping instances are not counted twice.
        let c = boxes(&[
            ([0.0, 0.0, 0.0], [3.0, 1.0, 1.0]),
            ([2.0, 0.0, 0.0], [5.0, 1.0, 1.0]),
        ]);
        let d = boxes(&[([0.0, 0.0, 0.0], [5.0, 1.0, 1.0])]);
        assert_eq!(volume_iou(&c, &d, 10_000, 1), 1.0);
    }

    #[test]
    fn empty_models_and_bad_options_are_errors() {
        let t = boxes(&[([0.0; 3], [1.0; 3])]);
        assert_eq!(
            score(
                &t,
                &Assembly::default(),
                View::Front,
                &ScoreOptions::default()
            ),
            Err(Error::Empty)
        );
        let o = ScoreOptions {
            resolution: 0,
            ..Default::default()
        };
        assert!(matches!(
            score(&t, &t, View::Front, &o),
            Err(Error::InvalidOption {
                name: "resolution",
                ..
            })
        ));
    }
}
