//! Integration tests of the `clipflip` binary: one test binary, one module per subcommand.

mod util;

mod annotations;
mod batch;
mod build;
mod eval;
mod guide;
mod hostile;
mod parts;
mod sketch;
mod train;
