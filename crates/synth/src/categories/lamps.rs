//! (to be written)

use super::Category;

pub(super) const CATEGORIES: &[Category] = &[];
