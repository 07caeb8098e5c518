//! `clipflip serve [FILE.svg|FOLDER] [--port N] [--host ADDR]`: the web app.
//!
//! The project folder is the SVG's folder (or the folder given); the server reads and
//! writes nothing else. With no argument it serves the bundled example clipart from
//! `./clipflip-example/`, created if missing. It prints the app's address on stdout (one
//! line) and serves until Ctrl+C.

use std::io::Write;
use std::net::{IpAddr, SocketAddr};
use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Context, Result};
use clipflip_server::{Limits, ServeOptions, Server, Target};

/// The folder the bundled example is served from when no argument is given.
pub const EXAMPLE_FOLDER: &str = "clipflip-example";

#[derive(clap::Args)]
pub struct Args {
    /// An SVG file, or a folder of SVG files. Default: the bundled example clipart, in
    /// ./clipflip-example/.
    pub target: Option<PathBuf>,
    /// Port to listen on; 0 picks a free one.
    #[arg(long, default_value_t = 7878)]
    pub port: u16,
    /// Address to listen on. Anything but a loopback address lets other machines in.
    #[arg(long, default_value = "127.0.0.1")]
    pub host: IpAddr,
}

pub fn run(args: Args) -> Result<ExitCode> {
    let target = match &args.target {
        Some(p) if p.is_dir() => Target::Folder(p.clone()),
        Some(p) => Target::File(p.clone()),
        None => {
            let dir = PathBuf::from(EXAMPLE_FOLDER);
            clipflip_server::write_example(&dir)
                .with_context(|| format!("cannot write the example into {}", dir.display()))?;
            Target::Folder(dir)
        }
    };
    if !args.host.is_loopback() {
        eprintln!(
            "clipflip: warning: listening on {}: other machines can reach this server",
            args.host
        );
    }
    let opts = ServeOptions {
        target,
        addr: SocketAddr::new(args.host, args.port),
        limits: Limits::default(),
    };
    let server = Server::bind(&opts)?;
    eprintln!(
        "clipflip: serving {} from {} (Ctrl+C stops)",
        server.file(),
        server.folder().display()
    );
    println!("{}", server.url());
    let _ = std::io::stdout().flush();
    server.run()?;
    Ok(ExitCode::SUCCESS)
}
