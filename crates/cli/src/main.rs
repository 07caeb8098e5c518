//! `clipflip`: the command-line front end. Thin by design: every command parses its
//! arguments, reads its inputs, calls the library stages and writes its outputs.

use std::process::ExitCode;

use clap::{Parser, Subcommand};

mod cmd;
mod io;

/// Redraw a vector clipart from a new viewpoint over a 3D visual scaffold.
#[derive(Parser)]
#[command(name = "clipflip", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// List the parts of a clipart (id, fill, bbox, area, holes, paint index, role).
    Parts(cmd::parts::Args),
    /// Build the 3D model, layout and scaffolds of a clipart into a folder.
    Build(cmd::build::Args),
    /// Write a clipart as the black-on-white line drawing a sketch network takes.
    Sketch(cmd::sketch::Args),
    /// Make a guide from multi-view depth/normal maps or a point cloud.
    Guide(cmd::guide::Args),
    /// Build every SVG of a folder, each into its own output folder.
    Batch(cmd::batch::Args),
    /// Score builds against a benchmark folder of ground-truth cases.
    Eval(cmd::eval::Args),
    /// Train the learned guide on generated multi-view clipart.
    Train(cmd::train::Args),
    /// Serve the web app.
    Serve(cmd::serve::Args),
}

fn main() -> ExitCode {
    match run() {
        Ok(code) => code,
        Err(err) => {
            // One line: the context chain, outermost first.
            let msg: Vec<String> = err.chain().map(|e| e.to_string()).collect();
            eprintln!("clipflip: error: {}", msg.join(": "));
            ExitCode::from(2)
        }
    }
}

fn run() -> anyhow::Result<ExitCode> {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            // --help and --version are successes; usage errors exit 2 like any bad input.
            let code = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            return Ok(ExitCode::from(code));
        }
    };
    init_logging();
    match cli.command {
        Command::Parts(a) => cmd::parts::run(a),
        Command::Build(a) => cmd::build::run(a),
        Command::Sketch(a) => cmd::sketch::run(a),
        Command::Guide(a) => cmd::guide::run(a),
        Command::Batch(a) => cmd::batch::run(a),
        Command::Eval(a) => cmd::eval::run(a),
        Command::Train(a) => cmd::train::run(a),
        Command::Serve(a) => cmd::serve::run(a),
    }
}

/// Library warnings (skipped SVG elements and the like) go to stderr, one line each.
fn init_logging() {
    struct Stderr;
    impl log::Log for Stderr {
        fn enabled(&self, m: &log::Metadata) -> bool {
            m.level() <= log::Level::Warn && m.target().starts_with("clipflip")
        }
        fn log(&self, r: &log::Record) {
            if self.enabled(r.metadata()) {
                eprintln!(
                    "clipflip: {}: {}",
                    r.level().as_str().to_lowercase(),
                    r.args()
                );
            }
        }
        fn flush(&self) {}
    }
    static LOGGER: Stderr = Stderr;
    let _ = log::set_logger(&LOGGER);
    log::set_max_level(log::LevelFilter::Warn);
}
