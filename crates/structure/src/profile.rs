//! The shape of a part across its slab: annotation key `profile`.

use std::fmt;

use serde::de::{self, Deserializer, MapAccess, Visitor};
use serde::ser::{SerializeMap, Serializer};
use serde::{Deserialize, Serialize};

/// Default bevel radius, as a share of the slab's depth `d`.
pub const DEFAULT_BEVEL: f64 = 0.25;

/// How a part fills its slab `[z − d/2, z + d/2]`. Whatever the profile, the part's
/// silhouette from the input view is its region exactly and it touches both faces of the
/// slab, so the extrusion's fit is unchanged.
///
/// Written in an annotation file as `"profile": "flat"`, `"round"`, `"bevel"` (radius
/// [`DEFAULT_BEVEL`]) or `{"bevel": 0.3}`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum Profile {
    /// A prism: straight walls, flat caps (the paper's extrusion).
    #[default]
    Flat,
    /// A prism whose front and back edges are rounded by a quarter circle of
    /// `radius × d` (at most half the slab, and less than the region's inscribed radius).
    Bevel { radius: f64 },
    /// Inflated from the region's distance transform: the part's depth at a point is that
    /// of an ellipse over the distance to the outline, reaching `d` at the thickest point,
    /// so a rod gets a round cross-section and a blob a dome on both faces.
    Round,
}

impl Profile {
    /// The profile's name in annotation files: `flat`, `bevel` or `round`.
    pub fn name(&self) -> &'static str {
        match self {
            Profile::Flat => "flat",
            Profile::Bevel { .. } => "bevel",
            Profile::Round => "round",
        }
    }

    pub fn is_flat(&self) -> bool {
        matches!(self, Profile::Flat)
    }

    /// A bevel radius must be a share of the slab in `(0, 0.5]`.
    fn bevel(radius: f64) -> Result<Profile, String> {
        if radius.is_finite() && radius > 0.0 && radius <= 0.5 {
            Ok(Profile::Bevel { radius })
        } else {
            Err(format!(
                "bevel radius {radius} is not a share of the slab's depth in (0, 0.5]"
            ))
        }
    }
}

impl fmt::Display for Profile {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Profile::Bevel { radius } if *radius != DEFAULT_BEVEL => write!(f, "bevel {radius}"),
            p => f.write_str(p.name()),
        }
    }
}

impl std::str::FromStr for Profile {
    type Err = String;

    /// `flat`, `round`, `bevel` or `bevel:0.3`.
    fn from_str(s: &str) -> Result<Profile, String> {
        match s {
            "flat" => Ok(Profile::Flat),
            "round" => Ok(Profile::Round),
            "bevel" => Ok(Profile::Bevel {
                radius: DEFAULT_BEVEL,
            }),
            _ => match s.strip_prefix("bevel:") {
                Some(r) => Profile::bevel(
                    r.parse()
                        .map_err(|_| format!("bevel radius `{r}` is not a number"))?,
                ),
                None => Err(format!(
                    "unknown profile `{s}`: expected flat, round, bevel or bevel:RADIUS"
                )),
            },
        }
    }
}

impl Serialize for Profile {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            Profile::Bevel { radius } if *radius != DEFAULT_BEVEL => {
                let mut m = s.serialize_map(Some(1))?;
                m.serialize_entry("bevel", radius)?;
                m.end()
            }
            p => s.serialize_str(p.name()),
        }
    }
}

impl<'de> Deserialize<'de> for Profile {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Profile, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = Profile;

            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str(r#""flat", "round", "bevel" or {"bevel": RADIUS}"#)
            }

            fn visit_str<E: de::Error>(self, s: &str) -> Result<Profile, E> {
                match s {
                    "flat" | "round" | "bevel" => s.parse().map_err(E::custom),
                    _ => Err(E::custom(format!(
                        r#"unknown profile `{s}`: expected "flat", "round", "bevel" or {{"bevel": RADIUS}}"#
                    ))),
                }
            }

            fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Profile, A::Error> {
                let Some(key) = map.next_key::<String>()? else {
                    return Err(de::Error::custom(
                        r#"an empty profile object: expected {"bevel": RADIUS}"#,
                    ));
                };
                if key != "bevel" {
                    return Err(de::Error::custom(format!(
                        r#"unknown profile key `{key}`: expected {{"bevel": RADIUS}}"#
                    )));
                }
                let radius: f64 = map.next_value()?;
                if let Some(k) = map.next_key::<String>()? {
                    return Err(de::Error::custom(format!(
                        "a profile object has one key; `{k}` is one too many"
                    )));
                }
                Profile::bevel(radius).map_err(de::Error::custom)
            }
        }
        d.deserialize_any(V)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_and_writes_every_form() {
        for (text, p) in [
            (r#""flat""#, Profile::Flat),
            (r#""round""#, Profile::Round),
            (
                r#""bevel""#,
                Profile::Bevel {
                    radius: DEFAULT_BEVEL,
                },
            ),
            (r#"{"bevel":0.4}"#, Profile::Bevel { radius: 0.4 }),
        ] {
            let q: Profile = serde_json::from_str(text).unwrap();
            assert_eq!(q, p);
            assert_eq!(serde_json::to_string(&p).unwrap(), text);
        }
    }

    #[test]
    fn bad_profiles_say_what_is_expected() {
        for (text, want) in [
            (r#""puffy""#, "unknown profile `puffy`"),
            (r#"{"bevel": 0.9}"#, "(0, 0.5]"),
            (r#"{"round": 1}"#, "unknown profile key `round`"),
            ("3", "expected"),
        ] {
            let e = serde_json::from_str::<Profile>(text)
                .unwrap_err()
                .to_string();
            assert!(e.contains(want), "{text}: {e}");
        }
        assert!("bevel:x".parse::<Profile>().is_err());
        assert_eq!(
            "bevel:0.1".parse::<Profile>().unwrap(),
            Profile::Bevel { radius: 0.1 }
        );
    }
}
