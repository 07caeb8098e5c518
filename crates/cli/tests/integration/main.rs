//! Integration tests of the `clipflip` binary: one test binary, one module per subcommand.

mod util;

mod build;
mod guide;
mod guide;
mod parts;
mod sketch;
mod sketch;
