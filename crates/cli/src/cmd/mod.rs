//! One module per subcommand: its `Args` and its `run`.

pub mod batch;
pub mod build;
pub mod eval;
pub mod guide;
pub mod parts;
pub mod serve;
pub mod sketch;
pub mod train;
