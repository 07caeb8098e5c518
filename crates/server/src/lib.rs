//! The ClipFlip HTTP server: the web app, embedded in the binary, over a JSON API that
//! reads and writes one project folder.
//!
//! [`Server::bind`] opens a project (an SVG file, or a folder of them) and listens on
//! 127.0.0.1 by default; [`Server::run`] serves until Ctrl+C. [`router`] is the whole
//! application as an axum `Router`, for tests that drive it without a socket.
//!
//! What it promises (DESIGN.md §7):
//! - It reads and writes only inside the project folder ([`folder`]); writes are atomic and
//!   never replace an SVG.
//! - It answers only requests whose `Host` is its own address and whose `Origin`, if any,
//!   is its own page ([`guard`]), so another web page cannot drive it.
//! - Bodies are bounded ([`Limits`], 413 beyond); bad requests get a 4xx with a JSON
//!   error; a panic in a handler is a 500, not a dead server.

pub mod api;
pub mod assets;
mod error;
pub mod folder;
pub mod guard;
pub mod pipeline;
pub mod reply;
pub mod session;

use std::net::SocketAddr;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex, MutexGuard};

use axum::extract::DefaultBodyLimit;
use axum::routing::{get, post};
use axum::Router;

pub use error::Error;
pub use folder::ProjectFolder;
use session::Session;

/// Request body limits, in bytes.
#[derive(Clone, Copy, Debug)]
pub struct Limits {
    /// An uploaded SVG; default 8 MiB.
    pub svg: usize,
    /// An annotation file; default 1 MiB.
    pub annotations: usize,
    /// A saved drawing; default 16 MiB.
    pub drawing: usize,
    /// Any other request; default 64 KiB.
    pub other: usize,
}

impl Default for Limits {
    fn default() -> Limits {
        Limits {
            svg: 8 << 20,
            annotations: 1 << 20,
            drawing: 16 << 20,
            other: 64 << 10,
        }
    }
}

/// What `clipflip serve` was given.
#[derive(Clone, Debug)]
pub enum Target {
    /// An SVG file: its folder is the project folder.
    File(PathBuf),
    /// A folder: its first SVG (by name) is opened; with none, the example is written there.
    Folder(PathBuf),
}

#[derive(Clone, Debug)]
pub struct ServeOptions {
    pub target: Target,
    /// Default `127.0.0.1:0` (port 0: the system picks a free one).
    pub addr: SocketAddr,
    pub limits: Limits,
}

/// The server's state: the folder, who may talk to it, and the open clipart.
pub struct AppState {
    pub folder: ProjectFolder,
    pub allowed_hosts: Vec<String>,
    pub limits: Limits,
    session: Mutex<Session>,
    /// The last good build: renders read it without waiting for a build.
    pipeline: Mutex<Option<Arc<pipeline::Built>>>,
    /// Held while a build runs: builds run one at a time, and one that waited builds the
    /// newest annotations, so the changes made meanwhile are built once, not each.
    building: Mutex<()>,
}

impl AppState {
    /// Opens `file` (a name in `folder`).
    pub fn new(
        folder: ProjectFolder,
        file: &str,
        allowed_hosts: Vec<String>,
        limits: Limits,
    ) -> Result<AppState, Error> {
        // What killed servers left half-written: their temp files, never a project file.
        clipflip_pipeline::output_set::remove_stale_temps(folder.root());
        let session = Session::open(&folder, file).map_err(|e| Error::Clipart {
            file: folder.root().join(file),
            message: e.message,
        })?;
        Ok(AppState {
            folder,
            allowed_hosts,
            limits,
            session: Mutex::new(session),
            pipeline: Mutex::new(None),
            building: Mutex::new(()),
        })
    }

    /// The open clipart. A handler that panicked while holding it left it whole (sessions
    /// are replaced, never half-updated), so a poisoned lock is taken over.
    pub fn session(&self) -> MutexGuard<'_, Session> {
        self.session.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// Another clipart was opened: what was built is dropped. (An annotation change
    /// needs nothing here: the next build re-solves the kept project.)
    pub fn pipeline_reset(&self) {
        *self.pipeline() = None;
    }

    /// The built project, if any; a poisoned lock is taken over like the session's. Held
    /// only to take or put the `Arc`, never during a build or a render.
    pub fn pipeline(&self) -> MutexGuard<'_, Option<Arc<pipeline::Built>>> {
        self.pipeline.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// The build lock (see [`AppState::building`]); a build that panicked left nothing
    /// half-done behind it (it works on a copy), so a poisoned lock is taken over.
    fn building(&self) -> MutexGuard<'_, ()> {
        self.building.lock().unwrap_or_else(|e| e.into_inner())
    }
}

/// The whole application: `/api/…` and the app's files.
pub fn router(state: Arc<AppState>) -> Router {
    let l = state.limits;
    let api = Router::new()
        .route("/project", get(api::project))
        .route("/open", post(api::open))
        .route(
            "/upload",
            post(api::upload).layer(DefaultBodyLimit::max(l.svg)),
        )
        .route("/clipart.svg", get(api::clipart_svg))
        .route("/parts", get(api::parts))
        .route(
            "/annotations",
            get(api::get_annotations)
                .put(api::put_annotations)
                .layer(DefaultBodyLimit::max(l.annotations)),
        )
        .route(
            "/drawing",
            get(api::get_drawing)
                .put(api::put_drawing)
                .layer(DefaultBodyLimit::max(l.drawing)),
        )
        .route("/build", post(pipeline::build))
        .route("/render", get(pipeline::render))
        .route("/steps", get(pipeline::steps))
        .fallback(api::not_found)
        .method_not_allowed_fallback(api::method_not_allowed);
    Router::new()
        .nest("/api", api)
        .fallback(assets::serve)
        .layer(axum::middleware::from_fn(time_bound))
        .layer(DefaultBodyLimit::max(l.other))
        .layer(axum::middleware::from_fn_with_state(
            state.clone(),
            guard::check,
        ))
        .with_state(state)
}

/// Answers 503 when a request takes longer than [`REQUEST_TIMEOUT`].
async fn time_bound(
    req: axum::extract::Request,
    next: axum::middleware::Next,
) -> axum::response::Response {
    use axum::response::IntoResponse;
    match tokio::time::timeout(REQUEST_TIMEOUT, next.run(req)).await {
        Ok(r) => r,
        Err(_) => reply::ApiError::new(
            axum::http::StatusCode::SERVICE_UNAVAILABLE,
            format!(
                "no answer within {} s: the build goes on and the next request gets it",
                REQUEST_TIMEOUT.as_secs()
            ),
        )
        .into_response(),
    }
}

/// Where a target's project lives: `(folder, svg file name)`. A folder with no SVG gets
/// the bundled example written into it (with its attribution).
pub fn resolve_target(target: &Target) -> Result<(ProjectFolder, String), Error> {
    match target {
        Target::File(path) => {
            let meta = std::fs::metadata(path).map_err(|source| Error::Io {
                path: path.clone(),
                source,
            })?;
            let name = path.file_name().and_then(|n| n.to_str());
            match name {
                Some(name) if meta.is_file() && folder::is_svg_name(name) => {
                    let parent = match path.parent() {
                        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
                        _ => PathBuf::from("."),
                    };
                    let f = ProjectFolder::new(&parent)?;
                    folder::check_name(name).map_err(|_| Error::NotProject(path.clone()))?;
                    Ok((f, name.to_string()))
                }
                _ => Err(Error::NotProject(path.clone())),
            }
        }
        Target::Folder(path) => {
            let f = ProjectFolder::new(path)?;
            if let Some(first) = f.svg_files().into_iter().next() {
                return Ok((f, first));
            }
            write_example(f.root())?;
            Ok((f, assets::EXAMPLE_NAME.to_string()))
        }
    }
}

/// Writes the bundled example clipart and its attribution into `dir` (creating it), leaving
/// any file already there alone.
pub fn write_example(dir: &Path) -> Result<(), Error> {
    let io = |path: &Path| {
        let path = path.to_path_buf();
        move |source| Error::Io { path, source }
    };
    std::fs::create_dir_all(dir).map_err(io(dir))?;
    for (name, bytes) in [
        (assets::EXAMPLE_NAME, assets::EXAMPLE_SVG),
        ("chair.README.md", assets::EXAMPLE_README),
    ] {
        let path = dir.join(name);
        if !path.exists() {
            // Atomically: an interrupted first start leaves no half-written example.
            clipflip_pipeline::files::write_atomic(
                &path,
                bytes,
                &[],
                clipflip_pipeline::files::Durability::Synced,
            )
            .map_err(io(&path))?;
        }
    }
    Ok(())
}

/// A bound server, ready to run.
pub struct Server {
    listener: std::net::TcpListener,
    addr: SocketAddr,
    state: Arc<AppState>,
}

impl Server {
    /// Opens the project and binds the address.
    pub fn bind(opts: &ServeOptions) -> Result<Server, Error> {
        let (folder, file) = resolve_target(&opts.target)?;
        let listener = std::net::TcpListener::bind(opts.addr).map_err(|source| Error::Bind {
            addr: opts.addr,
            source,
        })?;
        let addr = listener.local_addr().map_err(|source| Error::Bind {
            addr: opts.addr,
            source,
        })?;
        let state = AppState::new(folder, &file, guard::allowed_hosts(addr), opts.limits)?;
        Ok(Server {
            listener,
            addr,
            state: Arc::new(state),
        })
    }

    /// The address it listens on (the real port when 0 was asked for).
    pub fn addr(&self) -> SocketAddr {
        self.addr
    }

    /// The app's address for a browser.
    pub fn url(&self) -> String {
        format!("http://{}/", self.state.allowed_hosts[0])
    }

    pub fn folder(&self) -> &Path {
        self.state.folder.root()
    }

    /// The SVG it opened.
    pub fn file(&self) -> String {
        self.state.session().file.clone()
    }

    /// Serves until Ctrl+C (or SIGTERM).
    ///
    /// Each connection must send a request's head within [`HEADER_TIMEOUT`] and each
    /// request is answered within [`REQUEST_TIMEOUT`] (a build that takes longer goes on
    /// and is kept for the next request). On a signal, work in progress gets
    /// [`SHUTDOWN_GRACE`] to finish before the process exits.
    pub fn run(self) -> Result<(), Error> {
        let addr = self.addr;
        let io = move |source| Error::Bind { addr, source };
        let rt = tokio::runtime::Builder::new_multi_thread()
            .enable_all()
            .build()
            .map_err(io)?;
        let result = rt.block_on(async move {
            self.listener.set_nonblocking(true).map_err(io)?;
            let listener = tokio::net::TcpListener::from_std(self.listener).map_err(io)?;
            serve(listener, router(self.state)).await;
            Ok(())
        });
        // Blocking builds cannot be interrupted: the grace bounds the wait for them.
        rt.shutdown_timeout(SHUTDOWN_GRACE);
        result
    }
}

/// How long a connection may take to send a request's head.
pub const HEADER_TIMEOUT: std::time::Duration = std::time::Duration::from_secs(10);
/// How long a request may take to be answered (a build past it is kept for the next).
pub const REQUEST_TIMEOUT: std::time::Duration = std::time::Duration::from_secs(60);
/// How long work in progress may go on after a shutdown signal.
pub const SHUTDOWN_GRACE: std::time::Duration = std::time::Duration::from_secs(3);

/// Accepts connections until a shutdown signal, each served by hyper with the header-read
/// timeout.
async fn serve(listener: tokio::net::TcpListener, app: Router) {
    use hyper_util::rt::{TokioIo, TokioTimer};
    use tower::ServiceExt;
    let stop = shutdown();
    tokio::pin!(stop);
    loop {
        let (stream, _) = tokio::select! {
            _ = &mut stop => return,
            accepted = listener.accept() => match accepted {
                Ok(a) => a,
                // Out of file descriptors, say: wait rather than spin.
                Err(_) => {
                    tokio::time::sleep(std::time::Duration::from_millis(50)).await;
                    continue;
                }
            },
        };
        let app = app.clone();
        tokio::spawn(async move {
            let service = hyper::service::service_fn(move |req| app.clone().oneshot(req));
            let _ = hyper::server::conn::http1::Builder::new()
                .timer(TokioTimer::new())
                .header_read_timeout(HEADER_TIMEOUT)
                .serve_connection(TokioIo::new(stream), service)
                .await;
        });
    }
}

async fn shutdown() {
    let ctrl_c = async {
        let _ = tokio::signal::ctrl_c().await;
    };
    #[cfg(unix)]
    let term = async {
        match tokio::signal::unix::signal(tokio::signal::unix::SignalKind::terminate()) {
            Ok(mut s) => {
                s.recv().await;
            }
            Err(_) => std::future::pending::<()>().await,
        }
    };
    #[cfg(not(unix))]
    let term = std::future::pending::<()>();
    tokio::select! {
        _ = ctrl_c => {},
        _ = term => {},
    }
}
