//! The rules guide's reading of a clipart, as features of the learned model.
//!
//! The rules ([`crate::rules`]) encode what clipart usually means — a board seen edge-on
//! spans the object, a detail is a relief on what it is drawn on, a plate crossed by a
//! bar is thin — but they guess every depth from fixed constants. The trees take their
//! slab per part and the rule that fixed it as inputs (stacking), and learn from the
//! generated clipart when and how far to correct them. The layout is the rules guide's
//! for the default structure of the view class (no annotations), so the features do not
//! depend on what the user has annotated.

use clipflip_clipart::Clipart;
use clipflip_structure::{Annotations, Structure};

use super::features::ViewClass;
use crate::rules::{self, DepthRule, RulesOptions};

/// Names of the per-part prior features, in row order.
pub const PRIOR_PART_FEATURES: &[&str] = &[
    "rules_centre",
    "rules_span",
    "rules_front",
    "rule_shape",
    "rule_copy",
    "rule_support",
    "rule_board",
    "rule_detail",
    "rule_body",
    "rule_plate",
    "rule_joined",
];

/// Names of the per-object prior features.
pub const PRIOR_OBJECT_FEATURES: &[&str] = &["rules_depth", "prior_depth"];

/// The rules guide's slabs, for one view class.
#[derive(Clone, Debug, PartialEq)]
pub struct Prior {
    pub view: ViewClass,
    /// One row of [`PRIOR_PART_FEATURES`] per part.
    pub parts: Vec<Vec<f64>>,
    /// [`PRIOR_OBJECT_FEATURES`].
    pub object: Vec<f64>,
    /// The rules guide's object depth prior `D = κ s` (user units): the model predicts
    /// the object depth as a factor of it, which falls back to the prior where the
    /// model has nothing to say.
    pub depth: f64,
}

/// The rules layout of `clipart` drawn from `view`, relative to its own depth extent
/// (`rules_centre` and `rules_front` in `[0, 1]`, `rules_span` a fraction of it) and the
/// extent over the silhouette's size `scale`.
pub fn prior(clipart: &Clipart, view: ViewClass, scale: f64) -> Prior {
    let a = Annotations {
        view: Some(view.view().name().to_string()),
        ..Annotations::default()
    };
    let n = clipart.parts.len();
    let Ok(structure) = Structure::resolve(&a, clipart) else {
        let b = clipart.parts_bbox();
        return Prior {
            view,
            parts: vec![vec![f64::NAN; PRIOR_PART_FEATURES.len()]; n],
            object: vec![f64::NAN; PRIOR_OBJECT_FEATURES.len()],
            depth: rules::object_depth(b, view.view(), &RulesOptions::default()).max(1e-6 * scale),
        };
    };
    let depth = rules::object_depth(
        crate::Silhouette::new(clipart, &structure).bbox(),
        view.view(),
        &RulesOptions::default(),
    )
    .max(1e-6 * scale.max(1e-9));
    let layout = rules::layout(clipart, &structure, &RulesOptions::default());
    let (lo, hi) = layout
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), s| {
            (lo.min(s.z - s.d / 2.0), hi.max(s.z + s.d / 2.0))
        });
    let extent = (hi - lo).max(1e-9);
    let mut parts = vec![vec![f64::NAN; PRIOR_PART_FEATURES.len()]; n];
    for (inst, s) in structure.instances.iter().zip(&layout) {
        if inst.copy != 0 {
            continue;
        }
        let rule = |r: DepthRule| f64::from(u8::from(s.rule == r));
        parts[inst.part] = vec![
            (s.z - lo) / extent,
            s.d / extent,
            (s.z + s.d / 2.0 - lo) / extent,
            rule(DepthRule::Shape),
            rule(DepthRule::Copy),
            rule(DepthRule::Support),
            rule(DepthRule::Board),
            rule(DepthRule::Detail),
            rule(DepthRule::Body),
            rule(DepthRule::Plate),
            rule(DepthRule::Joined),
        ];
    }
    Prior {
        view,
        parts,
        object: vec![
            if lo.is_finite() {
                extent / scale.max(1e-9)
            } else {
                f64::NAN
            },
            depth / scale.max(1e-9),
        ],
        depth,
    }
}
