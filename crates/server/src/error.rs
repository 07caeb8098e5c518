use std::path::PathBuf;

/// Why the server could not start. Once it runs, a bad request never stops it: every
/// request error is an HTTP answer (a 4xx or 5xx with a JSON body `{"error": …}`).
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A file or folder of the project could not be read or written.
    #[error("{}: {source}", path.display())]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    /// The argument is neither an SVG file nor a folder.
    #[error("{}: not an SVG file or a folder", .0.display())]
    NotProject(PathBuf),
    /// The SVG the project opens with is not a clipart ClipFlip can read.
    #[error("{file}: {message}")]
    Clipart { file: PathBuf, message: String },
    /// The address could not be listened on (port in use, say).
    #[error("cannot listen on {addr}: {source}")]
    Bind {
        addr: std::net::SocketAddr,
        #[source]
        source: std::io::Error,
    },
}
