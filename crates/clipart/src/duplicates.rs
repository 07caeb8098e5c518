//! Parts drawn exactly under an identical later one.
//!
//! A path pasted twice in place (a common copy-and-paste slip, and a cheap way to make an
//! SVG costly: 100 copies of one path made a build take minutes) gives parts with the very
//! same region, of which only the last is seen. The earlier ones carry nothing: hidden in
//! the clipart, they would only be stacked coplanar slabs in every other view, whose exact
//! visibility costs grow with the square of their number. So where one shape is stacked
//! [`STACKED`] times or more, a part whose region equals, point for point, that of a later
//! part with an opaque fill is dropped, with a warning.
//!
//! Fewer copies are kept: a shape drawn twice (a base and an overlay of one outline) is
//! common in real clipart (86 Twemoji files, 127 OpenMoji ones; three or four times in
//! two) and cheap, and keeping it keeps those cliparts' models as they were.

use std::collections::HashMap;

use crate::part::{Part, Warning, WarningKind};

/// How many parts of one shape make a stack whose hidden copies are dropped.
pub const STACKED: usize = 8;

/// Drops the parts hidden under an identical later part (see the module docs); the
/// warnings name each with the part that hides it. Linear in the parts' points.
pub(crate) fn drop_hidden_duplicates(parts: &mut Vec<Part>, warnings: &mut Vec<Warning>) {
    let key = |p: &Part| -> Vec<u64> {
        p.region
            .rings()
            .flat_map(|r| {
                std::iter::once(u64::MAX).chain(
                    r.points()
                        .iter()
                        .flat_map(|q| [q.x.to_bits(), q.y.to_bits()]),
                )
            })
            .collect()
    };
    // The last part with each region, and how many have it.
    let keys: Vec<Vec<u64>> = parts.iter().map(key).collect();
    let mut last: HashMap<&[u64], (usize, usize)> = HashMap::new();
    for (i, k) in keys.iter().enumerate() {
        let e = last.entry(k.as_slice()).or_insert((i, 0));
        *e = (i, e.1 + 1);
    }
    let mut hidden_by = vec![None; parts.len()];
    for (i, k) in keys.iter().enumerate() {
        if let Some(&(j, count)) = last.get(k.as_slice()) {
            let opaque = parts[j].fill.is_some_and(|f| f.color.a == 255);
            if j > i && opaque && count >= STACKED {
                hidden_by[i] = Some(j);
            }
        }
    }
    if hidden_by.iter().all(Option::is_none) {
        return;
    }
    for (i, by) in hidden_by.iter().enumerate() {
        if let Some(j) = by {
            warnings.push(Warning {
                kind: WarningKind::Hidden,
                element: parts[i].id.to_string(),
                message: format!(
                    "drawn exactly under `{}` (the same shape, painted later and opaque); \
                     skipped",
                    parts[*j].id
                ),
            });
        }
    }
    let mut k = 0;
    parts.retain(|_| {
        k += 1;
        hidden_by[k - 1].is_none()
    });
}
