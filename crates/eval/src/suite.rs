//! A benchmark folder's `index.json`: the list of its cases.

use serde::{Deserialize, Serialize};

use crate::Error;

/// One entry of `index.json`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CaseEntry {
    /// The case's folder name.
    pub name: String,
    /// The input view of its clipart.
    pub view: String,
    /// Part instances in its truth.
    pub instances: usize,
    /// The kind of object (furniture, vehicle…); our own cases say, the public ones do not.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub category: Option<String>,
    /// The category's group (generated cases), for scores by group.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub group: Option<String>,
}

/// Parses `index.json`: an array of [`CaseEntry`]. A case name must be a plain folder
/// name (no separator, not `.` or `..`), so that an index cannot point outside its folder.
pub fn parse_index(text: &str) -> Result<Vec<CaseEntry>, Error> {
    let entries: Vec<CaseEntry> =
        serde_json::from_str(text).map_err(|e| Error::Index(e.to_string()))?;
    for (i, e) in entries.iter().enumerate() {
        if e.name.is_empty() || e.name == "." || e.name == ".." || e.name.contains(['/', '\\']) {
            return Err(Error::Index(format!(
                "[{i}].name: `{}` is not a folder name",
                e.name
            )));
        }
    }
    Ok(entries)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_the_public_index_and_refuses_escaping_names() {
        let text = include_str!("../../../fixtures/benchmark/index.json");
        let cases = parse_index(text).unwrap();
        assert_eq!(cases.len(), 4);
        assert_eq!(cases[0].name, "kitchen_chair_front");
        assert!(parse_index(r#"[{"name": "../x", "view": "front", "instances": 1}]"#).is_err());
        assert!(parse_index(r#"[{"name": "x", "view": "front"}]"#).is_err());
    }
}
