//! Fitting one head: `forust-ml`'s gradient-boosted trees (the XGBoost algorithm:
//! second-order boosting on binned features, depth-wise growth), converted to the
//! runtime's [`Ensemble`].
//!
//! Each head is fitted on one thread (`forust`'s own parallelism off) and heads run in
//! parallel, so the result is the same bytes however many threads there are.

use clipflip_guide::learned::{Ensemble, Link, Tree};
use forust_ml::objective::ObjectiveType;
use forust_ml::{GradientBooster, Matrix};
use serde::{Deserialize, Serialize};

/// The trees' settings, with documented defaults.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TreeParams {
    /// Trees per head. Default 250.
    pub trees: usize,
    /// Depth of each tree. Default 6.
    pub depth: usize,
    /// Shrinkage of each tree's leaves. Default 0.1.
    pub learning_rate: f32,
    /// L2 penalty on leaf values. Default 1.
    pub l2: f32,
    /// Smallest hessian sum in a leaf (rows, for squared loss). Default 20.
    pub min_leaf_weight: f32,
    /// Histogram bins per feature. Default 128.
    pub bins: u16,
    /// Share of the columns each tree may split on (drawn from `seed`). Default 0.6.
    pub colsample: f64,
}

impl Default for TreeParams {
    fn default() -> TreeParams {
        TreeParams {
            trees: 250,
            depth: 6,
            learning_rate: 0.1,
            l2: 1.0,
            min_leaf_weight: 20.0,
            bins: 128,
            colsample: 0.6,
        }
    }
}

/// Why a head could not be fitted.
#[derive(Debug, thiserror::Error)]
pub enum FitError {
    #[error("head `{head}`: no training rows")]
    NoRows { head: String },
    #[error("head `{head}`: {message}")]
    Trainer { head: String, message: String },
}

/// Fits one head on `n` rows of `cols` columns (`row(i, buf)` appends row i) to `y`,
/// row i weighing `w[i]`.
#[allow(clippy::too_many_arguments)]
pub fn fit(
    head: &str,
    n: usize,
    cols: usize,
    row: &(dyn Fn(usize, &mut Vec<f64>) + Sync),
    y: &[f64],
    w: &[f64],
    link: Link,
    p: &TreeParams,
) -> Result<Ensemble, FitError> {
    if n == 0 {
        return Err(FitError::NoRows {
            head: head.to_string(),
        });
    }
    // Column-major, as forust takes it.
    let mut data = vec![0.0; n * cols];
    let mut buf = Vec::with_capacity(cols);
    for i in 0..n {
        buf.clear();
        row(i, &mut buf);
        for (c, &v) in buf.iter().enumerate().take(cols) {
            data[c * n + i] = v;
        }
    }
    let matrix = Matrix::new(&data, n, cols);
    let objective = match link {
        Link::Identity => ObjectiveType::SquaredLoss,
        Link::Logistic => ObjectiveType::LogLoss,
    };
    let mut booster = GradientBooster::default()
        .set_objective_type(objective)
        .set_iterations(p.trees)
        .set_learning_rate(p.learning_rate)
        .set_max_depth(p.depth)
        .set_l2(p.l2)
        .set_min_leaf_weight(p.min_leaf_weight)
        .set_nbins(p.bins)
        .set_parallel(false)
        .set_initialize_base_score(true)
        .set_colsample_bytree(p.colsample)
        .set_seed(0);
    booster
        .fit(&matrix, y, w, None)
        .map_err(|e| FitError::Trainer {
            head: head.to_string(),
            message: e.to_string(),
        })?;
    let trees = booster
        .trees
        .iter()
        .map(|t| {
            let mut out = Tree::default();
            for node in &t.nodes {
                if node.is_leaf {
                    out.push_leaf(node.weight_value);
                } else {
                    out.push_split(
                        node.split_feature as i32,
                        node.split_value as f32,
                        node.left_child as u32,
                        node.right_child as u32,
                        node.missing_node as u32,
                    );
                }
            }
            out
        })
        .collect();
    Ok(Ensemble {
        features: cols,
        link,
        base: booster.base_score,
        trees,
    })
}
