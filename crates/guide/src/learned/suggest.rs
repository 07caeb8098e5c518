//! Suggested annotations: what the learned model would annotate where the user has not.
//!
//! A suggestion is applied only where the annotations say nothing about that key, so an
//! explicit annotation always wins; the caller ([`apply`] is pure) keeps the user's own
//! annotations when a suggestion would make the structure invalid, so a suggestion never
//! makes a build fail.

use clipflip_clipart::Clipart;
use clipflip_geom::View;
use clipflip_structure::{Annotations, Role};
use serde::{Deserialize, Serialize};

use super::Prediction;

/// Probability at or above which a part is suggested shading.
pub const SHADING: f64 = 0.5;
/// Probability at or above which a part is suggested copies.
pub const COPIES: f64 = 0.5;

/// What a suggestion sets.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "key", content = "value", rename_all = "lowercase")]
pub enum SuggestionValue {
    /// `parts.<id>.role`.
    Role(Role),
    /// `parts.<id>.copies`.
    Copies(usize),
    /// `view`.
    View(View),
}

/// One suggested annotation, with its source and confidence.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Suggestion {
    /// The part it is about (`None` for the view).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub part: Option<String>,
    #[serde(flatten)]
    pub value: SuggestionValue,
    /// The model's probability for it.
    pub confidence: f64,
    /// Where it comes from: `learned`.
    pub source: String,
    /// Whether the build used it (false when it was dropped because the structure would
    /// not resolve with it).
    #[serde(default)]
    pub applied: bool,
}

/// The suggestions for keys the annotations leave unset.
pub fn suggest(
    clipart: &Clipart,
    prediction: &Prediction,
    annotations: &Annotations,
) -> Vec<Suggestion> {
    let mut out = Vec::new();
    let make = |part: Option<String>, value, confidence| Suggestion {
        part,
        value,
        confidence,
        source: "learned".to_string(),
        applied: false,
    };
    if annotations.view.is_none() {
        let class = super::ViewClass::of(prediction.view);
        out.push(make(
            None,
            SuggestionValue::View(prediction.view),
            prediction.view_probabilities[class.index()],
        ));
    }
    let said = |id: &str| annotations.parts.get(id);
    // Shading, but never every part: the largest part predicted shading stays geometry
    // when nothing else would.
    let shading: Vec<bool> = prediction
        .parts
        .iter()
        .map(|p| p.shading >= SHADING)
        .collect();
    let keep_one = if shading.iter().all(|&s| s) {
        clipart
            .parts
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.region.area().total_cmp(&b.1.region.area()))
            .map(|(i, _)| i)
    } else {
        None
    };
    let explicit_geometry_left = clipart
        .parts
        .iter()
        .any(|p| said(p.id.as_str()).is_some_and(|a| a.role == Some(Role::Geometry)));
    for (i, (part, p)) in clipart.parts.iter().zip(&prediction.parts).enumerate() {
        let id = part.id.as_str();
        let a = said(id);
        let role_said = a.and_then(|a| a.role);
        let mut geometry = role_said.is_none_or(|r| r == Role::Geometry);
        if role_said.is_none() && shading[i] && (Some(i) != keep_one || explicit_geometry_left) {
            out.push(make(
                Some(id.to_string()),
                SuggestionValue::Role(Role::Shading),
                p.shading,
            ));
            geometry = false;
        }
        let copies_said = a.and_then(|a| a.copies).is_some();
        let depth_locked = a.is_some_and(|a| a.depth.is_some());
        if geometry
            && !copies_said
            && !depth_locked
            && p.copies >= 2
            && p.copies_confidence >= COPIES
        {
            out.push(make(
                Some(id.to_string()),
                SuggestionValue::Copies(p.copies),
                p.copies_confidence,
            ));
        }
    }
    out
}

/// The annotations with the suggestions filled in where they say nothing. Suggestions
/// naming parts the annotations already set are skipped.
pub fn apply(annotations: &Annotations, suggestions: &[Suggestion]) -> Annotations {
    let mut a = annotations.clone();
    for s in suggestions {
        match (&s.part, s.value) {
            (None, SuggestionValue::View(v)) if a.view.is_none() => {
                a.view = Some(v.name().to_string());
            }
            (Some(id), SuggestionValue::Role(r)) => {
                let e = a.parts.entry(id.clone()).or_default();
                if e.role.is_none() {
                    e.role = Some(r);
                }
            }
            (Some(id), SuggestionValue::Copies(k)) => {
                let e = a.parts.entry(id.clone()).or_default();
                if e.copies.is_none() {
                    e.copies = Some(k as i64);
                }
            }
            _ => {}
        }
    }
    a
}
