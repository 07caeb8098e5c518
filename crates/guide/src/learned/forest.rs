//! Tree ensembles as the weights file stores them, and their evaluation.
//!
//! The training command fits gradient-boosted trees with `forust-ml` (the XGBoost
//! algorithm) and writes each ensemble in this small, crate-independent form, so the
//! runtime needs no learning library and a weights file is plain data that can be
//! checked, diffed and rebuilt bit for bit. Evaluation is the trees' own rule: at a
//! split, a missing (NaN) value goes to the node's `missing` child, a value below the
//! threshold to `left`, any other to `right`; the prediction is `base` plus the leaves'
//! values, and for a classifier the logistic of that sum.
//!
//! Each column of a tree is stored as the base64 of its values' little-endian bytes
//! (format version 2, [`Cell`]): a weights file of some 150k nodes then parses in about a
//! millisecond, where the same numbers as JSON arrays (version 1, still read) took
//! some 50 ms, more than the rest of a build. The values are the same bits either way.

use serde::{Deserialize, Serialize};

/// A regression tree in columns (compact in the weights file); node 0 is the root. A
/// leaf has `feature == -1` and carries `value`; a split sends a row to `left` when its
/// `feature` column is below `threshold`, to `missing` when the value is NaN, else to
/// `right`. Thresholds and values are single precision, as the trainer fits them.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Tree {
    #[serde(rename = "f", with = "column")]
    pub feature: Vec<i32>,
    #[serde(rename = "t", with = "column")]
    pub threshold: Vec<f32>,
    #[serde(rename = "l", with = "column")]
    pub left: Vec<u32>,
    #[serde(rename = "r", with = "column")]
    pub right: Vec<u32>,
    #[serde(rename = "m", with = "column")]
    pub missing: Vec<u32>,
    #[serde(rename = "v", with = "column")]
    pub value: Vec<f32>,
}

/// A value of a tree column and how it is stored: features and child indices in two
/// bytes (a tree of depth 6 has 127 nodes; a row has some 80 features), thresholds and
/// leaf values as the four bytes of their `f32`.
pub trait Cell: Copy + serde::de::DeserializeOwned {
    /// Stored bytes per value.
    const BYTES: usize;
    /// Appends the value's little-endian bytes, or says why it does not fit.
    fn put(self, out: &mut Vec<u8>) -> Result<(), String>;
    /// The value from exactly [`Cell::BYTES`] bytes.
    fn get(b: &[u8]) -> Self;
}

impl Cell for i32 {
    const BYTES: usize = 2;
    fn put(self, out: &mut Vec<u8>) -> Result<(), String> {
        let v = i16::try_from(self).map_err(|_| format!("feature {self} does not fit 2 bytes"))?;
        out.extend_from_slice(&v.to_le_bytes());
        Ok(())
    }
    fn get(b: &[u8]) -> Self {
        i32::from(i16::from_le_bytes([b[0], b[1]]))
    }
}

impl Cell for u32 {
    const BYTES: usize = 2;
    fn put(self, out: &mut Vec<u8>) -> Result<(), String> {
        let v = u16::try_from(self).map_err(|_| format!("node {self} does not fit 2 bytes"))?;
        out.extend_from_slice(&v.to_le_bytes());
        Ok(())
    }
    fn get(b: &[u8]) -> Self {
        u32::from(u16::from_le_bytes([b[0], b[1]]))
    }
}

impl Cell for f32 {
    const BYTES: usize = 4;
    fn put(self, out: &mut Vec<u8>) -> Result<(), String> {
        out.extend_from_slice(&self.to_le_bytes());
        Ok(())
    }
    fn get(b: &[u8]) -> Self {
        f32::from_le_bytes([b[0], b[1], b[2], b[3]])
    }
}

/// A column as base64 of its values' little-endian bytes ([`Cell`]); read also as a
/// JSON array of numbers (format version 1).
mod column {
    use base64::engine::general_purpose::STANDARD;
    use base64::Engine;
    use serde::de::{SeqAccess, Visitor};
    use serde::ser::Error as _;
    use serde::{Deserializer, Serializer};

    use super::Cell;

    pub fn serialize<T: Cell, S: Serializer>(v: &[T], s: S) -> Result<S::Ok, S::Error> {
        let mut bytes = Vec::with_capacity(v.len() * T::BYTES);
        for x in v {
            x.put(&mut bytes).map_err(S::Error::custom)?;
        }
        s.serialize_str(&STANDARD.encode(bytes))
    }

    pub fn deserialize<'de, T: Cell, D: Deserializer<'de>>(d: D) -> Result<Vec<T>, D::Error> {
        // A visitor rather than an untagged enum: the string is decoded where it lies,
        // not first copied into a buffer.
        struct Column<T>(std::marker::PhantomData<T>);
        impl<'de, T: Cell> Visitor<'de> for Column<T> {
            type Value = Vec<T>;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("a base64 string or an array of numbers")
            }
            fn visit_str<E: serde::de::Error>(self, text: &str) -> Result<Vec<T>, E> {
                let bytes = STANDARD.decode(text.as_bytes()).map_err(E::custom)?;
                if bytes.len() % T::BYTES != 0 {
                    return Err(E::custom(format!(
                        "a column of {} bytes is not of {}-byte values",
                        bytes.len(),
                        T::BYTES
                    )));
                }
                Ok(bytes.chunks_exact(T::BYTES).map(T::get).collect())
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Vec<T>, A::Error> {
                let mut v = Vec::with_capacity(seq.size_hint().unwrap_or(0).min(1 << 16));
                while let Some(x) = seq.next_element()? {
                    v.push(x);
                }
                Ok(v)
            }
        }
        d.deserialize_any(Column(std::marker::PhantomData))
    }
}

impl Tree {
    pub fn len(&self) -> usize {
        self.feature.len()
    }

    pub fn is_empty(&self) -> bool {
        self.feature.is_empty()
    }

    /// Appends a leaf; returns its index.
    pub fn push_leaf(&mut self, value: f32) -> u32 {
        self.push(-1, 0.0, 0, 0, 0, value)
    }

    /// Appends a split; returns its index.
    pub fn push_split(
        &mut self,
        feature: i32,
        threshold: f32,
        left: u32,
        right: u32,
        missing: u32,
    ) -> u32 {
        self.push(feature, threshold, left, right, missing, 0.0)
    }

    fn push(&mut self, f: i32, t: f32, l: u32, r: u32, m: u32, v: f32) -> u32 {
        self.feature.push(f);
        self.threshold.push(t);
        self.left.push(l);
        self.right.push(r);
        self.missing.push(m);
        self.value.push(v);
        (self.feature.len() - 1) as u32
    }

    fn eval(&self, row: &[f64]) -> f64 {
        let mut k = 0usize;
        // Bounded: `validate` checks children come after their parent.
        for _ in 0..self.feature.len() {
            let f = self.feature[k];
            if f < 0 {
                return f64::from(self.value[k]);
            }
            let v = row.get(f as usize).copied().unwrap_or(f64::NAN);
            k = if v.is_nan() {
                self.missing[k]
            } else if v < f64::from(self.threshold[k]) {
                self.left[k]
            } else {
                self.right[k]
            } as usize;
        }
        0.0
    }
}

/// What an ensemble's sum means.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Link {
    /// The sum is the prediction.
    Identity,
    /// The sum is a log-odds; the prediction is its logistic, a probability.
    Logistic,
}

/// A boosted ensemble over rows of `features` columns.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Ensemble {
    pub features: usize,
    pub link: Link,
    pub base: f64,
    pub trees: Vec<Tree>,
}

impl Ensemble {
    /// The raw sum over the trees.
    pub fn margin(&self, row: &[f64]) -> f64 {
        self.base + self.trees.iter().map(|t| t.eval(row)).sum::<f64>()
    }

    /// The prediction: the margin through the link.
    pub fn predict(&self, row: &[f64]) -> f64 {
        self.link(self.margin(row))
    }

    /// [`Ensemble::predict`] of every row, tree by tree: each tree is read from memory
    /// once for all the rows rather than once per row (the ensembles are megabytes, the
    /// rows of one clipart a few dozen), the same sums in the same order.
    pub fn predict_rows(&self, rows: &[Vec<f64>]) -> Vec<f64> {
        let mut sums = vec![0.0; rows.len()];
        for t in &self.trees {
            for (s, row) in sums.iter_mut().zip(rows) {
                *s += t.eval(row);
            }
        }
        sums.into_iter().map(|s| self.link(self.base + s)).collect()
    }

    fn link(&self, m: f64) -> f64 {
        match self.link {
            Link::Identity => m,
            Link::Logistic => 1.0 / (1.0 + (-m).exp()),
        }
    }

    /// Checks that every child index is in range and every split names a column, so
    /// evaluation cannot index out of bounds. Returns the first problem found.
    pub fn validate(&self) -> Result<(), String> {
        for (ti, t) in self.trees.iter().enumerate() {
            let n = t.feature.len();
            if n == 0 {
                return Err(format!("tree {ti} has no nodes"));
            }
            if [
                t.threshold.len(),
                t.left.len(),
                t.right.len(),
                t.missing.len(),
                t.value.len(),
            ]
            .iter()
            .any(|&l| l != n)
            {
                return Err(format!("tree {ti}: columns of different lengths"));
            }
            for ni in 0..n {
                let f = t.feature[ni];
                if f < 0 {
                    if !t.value[ni].is_finite() {
                        return Err(format!("tree {ti} node {ni}: leaf value is not finite"));
                    }
                    continue;
                }
                if f as usize >= self.features {
                    return Err(format!(
                        "tree {ti} node {ni}: feature {f} of {}",
                        self.features
                    ));
                }
                for c in [t.left[ni], t.right[ni], t.missing[ni]] {
                    if c as usize >= n || c as usize <= ni {
                        return Err(format!("tree {ti} node {ni}: child {c} out of order"));
                    }
                }
            }
        }
        if !self.base.is_finite() {
            return Err("base is not finite".into());
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn stump(threshold: f32) -> Tree {
        let mut t = Tree::default();
        t.push_split(0, threshold, 1, 2, 2);
        t.push_leaf(-1.0);
        t.push_leaf(1.0);
        t
    }

    #[test]
    fn stumps_split_below_the_threshold_left_and_missing_as_told() {
        let e = Ensemble {
            features: 1,
            link: Link::Identity,
            base: 0.5,
            trees: vec![stump(2.0), stump(3.0)],
        };
        e.validate().unwrap();
        assert_eq!(e.predict(&[1.0]), -1.5);
        assert_eq!(e.predict(&[2.5]), 0.5);
        assert_eq!(e.predict(&[3.0]), 2.5);
        assert_eq!(e.predict(&[f64::NAN]), 2.5);
        let l = Ensemble {
            link: Link::Logistic,
            base: 0.0,
            ..e
        };
        assert!((l.predict(&[2.5]) - 0.5).abs() < 1e-12);
        let rows = vec![vec![1.0], vec![2.5], vec![f64::NAN]];
        let each: Vec<f64> = rows.iter().map(|r| l.predict(r)).collect();
        assert_eq!(l.predict_rows(&rows), each);
    }

    #[test]
    fn columns_are_stored_as_base64_and_version_1_arrays_still_read() {
        let t = stump(0.1);
        let text = serde_json::to_string(&t).unwrap();
        assert!(text.starts_with(r#"{"f":""#), "{text}");
        assert_eq!(serde_json::from_str::<Tree>(&text).unwrap(), t);
        let v1 =
            r#"{"f":[0,-1,-1],"t":[0.1,0,0],"l":[1,0,0],"r":[2,0,0],"m":[2,0,0],"v":[0,-1,1]}"#;
        assert_eq!(serde_json::from_str::<Tree>(v1).unwrap(), t);
        // A value that does not fit its stored width is an error, not a wrapped index.
        let mut big = t.clone();
        big.left[0] = 70_000;
        assert!(serde_json::to_string(&big).is_err());
        // A column whose bytes are not whole values is refused.
        let cut = text.replacen(r#""l":"AQAAAAAA""#, r#""l":"AQAA""#, 1);
        assert_ne!(cut, text, "{text}");
        assert!(serde_json::from_str::<Tree>(&cut).is_err());
    }

    #[test]
    fn malformed_trees_are_refused() {
        let mut t = stump(1.0);
        t.left[0] = 0;
        let e = Ensemble {
            features: 1,
            link: Link::Identity,
            base: 0.0,
            trees: vec![t],
        };
        assert!(e.validate().is_err());
    }
}
