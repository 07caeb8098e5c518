//! The annotation file as written (schema version 2; version 1 files are read as they
//! always were).
//!
//! Version 2 adds, and only adds: a part's `label` (the name a designer gave it), the
//! `unordered` pairs (default paint-order pairs the user dropped), and one rule: a depth
//! lock on a bare part id of a part with copies is an error naming the instances to lock
//! instead (in version 1 it put every copy's centre at that depth, as it still does for a
//! version 1 file).

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use crate::profile::Profile;
use crate::resolve::Role;
use crate::Error;

/// The schema version this ClipFlip writes; it reads 1 and 2.
pub const CURRENT_VERSION: u64 = 2;

/// The paper's ω, the weight of the thickness term of the extrusion cost.
pub const DEFAULT_OMEGA: f64 = 100.0;

/// An annotation file, schema version 1 or 2 (DESIGN.md §2). Every field is optional; a
/// missing file is `Annotations::default()`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Annotations {
    /// Schema version, 1 or 2 ([`CURRENT_VERSION`]).
    #[serde(default = "one")]
    pub version: u64,
    /// The input viewpoint (`front back left right top bottom`, `side` = `right`);
    /// default `front`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub view: Option<String>,
    /// In-plane rotation of the clipart, degrees counter-clockwise; default 0.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub roll: f64,
    /// Per-part settings, keyed by part id. `thickness` and `depth` may also be keyed by
    /// an instance id (`leg@1`) to lock one copy.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub parts: BTreeMap<String, PartAnnotation>,
    /// Groups whose thickness `d` must be equal.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub same_thickness: Vec<Vec<String>>,
    /// Groups whose depth centre `z` must be equal.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub same_depth: Vec<Vec<String>>,
    /// Pairs `[a, b]`: a is in front of b.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub in_front: Vec<[String; 2]>,
    /// Weight of the thickness term; default [`DEFAULT_OMEGA`].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub omega: Option<f64>,
    /// Version 2: pairs `[a, b]` of overlapping parts whose default paint-order pair the
    /// user dropped: neither is kept in front of the other (unless other pairs imply it).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub unordered: Vec<[String; 2]>,
}

impl Default for Annotations {
    /// No annotations at all: version 1 with every default.
    fn default() -> Annotations {
        Annotations {
            version: 1,
            view: None,
            roll: 0.0,
            parts: BTreeMap::new(),
            same_thickness: Vec::new(),
            same_depth: Vec::new(),
            in_front: Vec::new(),
            omega: None,
            unordered: Vec::new(),
        }
    }
}

impl Annotations {
    /// Parses an annotation file. Errors name the key at fault by its path in the
    /// document (`parts.leg_l.copies`, `same_depth[1]`…).
    pub fn from_json(text: &str) -> Result<Annotations, Error> {
        // Editors on Windows may start a UTF-8 file with a byte-order mark: not content.
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        // serde would read a struct from an array too; an annotation file is an object.
        if !text.trim_start().starts_with('{') {
            return Err(Error::Schema {
                path: "annotations".to_string(),
                message: "the annotation file must be a JSON object `{ ... }`".to_string(),
            });
        }
        let de = &mut serde_json::Deserializer::from_str(text);
        let a: Annotations = serde_path_to_error::deserialize(de).map_err(|e| {
            let path = e.path().to_string();
            let inner = e.into_inner();
            if inner.is_syntax() || inner.is_eof() || path == "." || path == "?" {
                Error::Schema {
                    path: "annotations".to_string(),
                    message: format!("not valid JSON of the annotation schema: {inner}"),
                }
            } else {
                Error::Schema {
                    path,
                    message: inner.to_string(),
                }
            }
        })?;
        if !(1..=CURRENT_VERSION).contains(&a.version) {
            return Err(Error::Version(a.version));
        }
        a.check_version()?;
        Ok(a)
    }

    /// Keys of version 2 in a version 1 file are an error that says so: a version 1 reader
    /// would reject them, and the file should say which rules it follows.
    pub fn check_version(&self) -> Result<(), Error> {
        if self.version >= 2 {
            return Ok(());
        }
        let needs = |path: String| Error::Schema {
            path,
            message: "needs `\"version\": 2`".to_string(),
        };
        if !self.unordered.is_empty() {
            return Err(needs("unordered".into()));
        }
        if let Some((id, _)) = self.parts.iter().find(|(_, p)| p.label.is_some()) {
            return Err(needs(format!("parts.{id}.label")));
        }
        Ok(())
    }

    /// The file as pretty JSON, with empty fields left out.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("annotations always serialise")
    }
}

/// What the user said about one part (or, for locks, one instance).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PartAnnotation {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub role: Option<Role>,
    /// Number of instances of the part ("multiple objects"), ≥ 1.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub copies: Option<i64>,
    /// Locked thickness `d`, user units, > 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub thickness: Option<f64>,
    /// Locked depth centre `z`, user units, along the view axis.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub depth: Option<f64>,
    /// The part's shape across its slab (`flat`, `bevel`, `{"bevel": r}`, `round`);
    /// default: the guide's suggestion. Per part: every copy has the same profile.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub profile: Option<Profile>,
    /// Version 2: the part's name in the user's words (messages and the app use it).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub label: Option<String>,
}

fn one() -> u64 {
    1
}

fn is_zero(v: &f64) -> bool {
    *v == 0.0
}
