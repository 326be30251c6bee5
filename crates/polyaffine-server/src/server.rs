//! The HTTP and WebSocket server (axum on tokio). No maths here: it moves bytes between the
//! page and [`Session`]s.
//!
//! - `GET /`, `GET /assets/…`: the page (built by Vite, embedded in the binary).
//! - `GET /ws`: one editing session per connection. A reader task parses frames, a worker
//!   thread owns the session (solves are CPU-bound), a writer task sends the replies.
//! - `POST /api/mesh?name=FILE.obj|.off|.ply`: upload → 200 with the `info --json` summary, or
//!   4xx `{"error": …}`. The upload becomes the server's current mesh; `GET /api/mesh.{obj,off,ply}`
//!   exports the current mesh with its latest edit.

use crate::assets;
use crate::protocol::{ClientMsg, ServerMsg, coalesce};
use crate::session::{Reply, Session};
use axum::Router;
use axum::body::Bytes;
use axum::extract::rejection::BytesRejection;
use axum::extract::ws::{Message, WebSocket, WebSocketUpgrade};
use axum::extract::{DefaultBodyLimit, Path as UrlPath, Query, State};
use axum::http::{StatusCode, header};
use axum::response::{IntoResponse, Response};
use axum::routing::{get, post};
use futures_util::{SinkExt, StreamExt};
use polyaffine::info::MeshInfo;
use polyaffine::io::{self, Format};
use polyaffine::{PolyMesh, Vec3};
use std::collections::HashMap;
use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::mpsc::{self, TryRecvError};
use std::sync::{Arc, Mutex};
use std::time::Duration;

/// Server limits and the solve budget (the `serve` flags).
#[derive(Debug, Clone)]
pub struct Config {
    /// Largest accepted upload, bytes (larger: 413).
    pub max_upload_bytes: usize,
    /// Largest accepted mesh, faces (larger: 422).
    pub max_faces: usize,
    /// Largest accepted WebSocket message, bytes.
    pub max_message_bytes: usize,
    /// Time budget of one drag update.
    pub frame_budget: Duration,
}

impl Default for Config {
    fn default() -> Self {
        Config {
            max_upload_bytes: 64 << 20,
            max_faces: 200_000,
            // Room for a whole-mesh ROI of a 200k-face mesh as JSON indices.
            max_message_bytes: 16 << 20,
            frame_budget: Duration::from_secs_f64(crate::session::FRAME_BUDGET_MS / 1e3),
        }
    }
}

/// The server's current mesh: the last upload (or the start mesh) and its latest edit.
struct Current {
    name: String,
    rest: PolyMesh,
    positions: Vec<Vec3>,
    /// Bumped on every upload, so a session only publishes edits of the mesh it has.
    version: u64,
}

/// Shared server state.
pub struct App {
    config: Config,
    current: Mutex<Current>,
    sessions: AtomicUsize,
}

impl App {
    /// The server state for `config`, starting with `mesh` (named `name`) as the current mesh.
    pub fn new(config: Config, name: &str, mesh: PolyMesh) -> Arc<App> {
        Arc::new(App {
            config,
            current: Mutex::new(Current {
                name: name.to_string(),
                positions: mesh.positions.clone(),
                rest: mesh,
                version: 0,
            }),
            sessions: AtomicUsize::new(0),
        })
    }

    /// Open WebSocket sessions (their worker threads are running).
    pub fn active_sessions(&self) -> usize {
        self.sessions.load(Ordering::SeqCst)
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, Current> {
        // A panic in another request must not take the server down: the data is plain.
        self.current.lock().unwrap_or_else(|e| e.into_inner())
    }

    fn new_session(&self) -> (Session, u64) {
        let c = self.lock();
        let mesh = c.rest.clone();
        let version = c.version;
        let name = c.name.clone();
        drop(c);
        let mut s = Session::new(&name, mesh).expect("the current mesh was validated");
        s.set_budget(self.config.frame_budget);
        (s, version)
    }

    fn publish(&self, version: u64, positions: &[Vec3]) {
        let mut c = self.lock();
        if c.version == version {
            c.positions = positions.to_vec();
        }
    }
}

/// Checks a mesh against the limits (the `serve MESH` argument and uploads).
pub fn check_limits(config: &Config, name: &str, mesh: &PolyMesh) -> Result<(), String> {
    if mesh.num_faces() > config.max_faces {
        return Err(format!(
            "{name}: {} faces is more than the server's limit of {} (--max-faces)",
            mesh.num_faces(),
            config.max_faces
        ));
    }
    if mesh.num_faces() == 0 {
        return Err(format!("{name}: the mesh has no faces"));
    }
    Ok(())
}

/// The HTTP and WebSocket routes of the editor (`/`, its assets, `/api/mesh…`, `/ws`).
pub fn router(app: Arc<App>) -> Router {
    let upload_limit = app.config.max_upload_bytes;
    Router::new()
        .route("/", get(index))
        .route("/assets/{file}", get(asset))
        .route("/ws", get(ws_upgrade))
        .route(
            "/api/mesh",
            post(upload).layer(DefaultBodyLimit::max(upload_limit)),
        )
        .route("/api/mesh.obj", get(|s| export(s, Format::Obj)))
        .route("/api/mesh.off", get(|s| export(s, Format::Off)))
        .route("/api/mesh.ply", get(|s| export(s, Format::Ply)))
        .with_state(app)
}

fn json_error(status: StatusCode, message: impl Into<String>) -> Response {
    (
        status,
        axum::Json(serde_json::json!({ "error": message.into() })),
    )
        .into_response()
}

async fn index() -> Response {
    (
        [(header::CONTENT_TYPE, "text/html; charset=utf-8")],
        assets::INDEX_HTML,
    )
        .into_response()
}

async fn asset(UrlPath(file): UrlPath<String>) -> Response {
    match assets::asset(&file) {
        Some((mime, body)) => ([(header::CONTENT_TYPE, mime)], body).into_response(),
        None => json_error(StatusCode::NOT_FOUND, format!("no asset '{file}'")),
    }
}

async fn upload(
    State(app): State<Arc<App>>,
    Query(query): Query<HashMap<String, String>>,
    body: Result<Bytes, BytesRejection>,
) -> Response {
    let body = match body {
        Ok(b) => b,
        Err(e) if e.status() == StatusCode::PAYLOAD_TOO_LARGE => {
            return json_error(
                StatusCode::PAYLOAD_TOO_LARGE,
                format!(
                    "the upload is larger than the server's limit of {} bytes (--max-upload-bytes)",
                    app.config.max_upload_bytes
                ),
            );
        }
        Err(e) => return json_error(e.status(), e.body_text()),
    };
    let Some(name) = query.get("name").cloned() else {
        return json_error(
            StatusCode::BAD_REQUEST,
            "missing ?name=FILE.obj|.off|.ply (the extension picks the format)",
        );
    };
    let worker_app = app.clone();
    let parsed = tokio::task::spawn_blocking(move || -> Result<serde_json::Value, Response> {
        let path = Path::new(&name);
        let format = Format::from_path(path)
            .map_err(|e| json_error(StatusCode::BAD_REQUEST, e.to_string()))?;
        let loaded = io::read_mesh_bytes(&body, format, path)
            .map_err(|e| json_error(StatusCode::UNPROCESSABLE_ENTITY, e.to_string()))?;
        check_limits(&worker_app.config, &name, &loaded.mesh)
            .map_err(|e| json_error(StatusCode::UNPROCESSABLE_ENTITY, e))?;
        let info = MeshInfo::compute(&loaded.mesh, loaded.one_based);
        let mut c = worker_app.lock();
        c.name = name;
        c.positions = loaded.mesh.positions.clone();
        c.rest = loaded.mesh;
        c.version += 1;
        serde_json::to_value(info)
            .map_err(|e| json_error(StatusCode::INTERNAL_SERVER_ERROR, e.to_string()))
    })
    .await;
    match parsed {
        Ok(Ok(info)) => axum::Json(info).into_response(),
        Ok(Err(resp)) => resp,
        Err(e) => json_error(
            StatusCode::INTERNAL_SERVER_ERROR,
            format!("upload failed: {e}"),
        ),
    }
}

async fn export(State(app): State<Arc<App>>, format: Format) -> Response {
    let (name, mesh) = {
        let c = app.lock();
        let mesh = c
            .rest
            .with_positions(c.positions.clone())
            .expect("published positions match the mesh");
        (c.name.clone(), mesh)
    };
    let (ext, bytes) = match format {
        Format::Obj => ("obj", io::obj::to_bytes(&mesh)),
        Format::Off => ("off", io::off::to_bytes(&mesh)),
        Format::Ply => (
            "ply",
            io::ply::to_bytes_with_planarity(&mesh, io::ply::Encoding::BinaryLittleEndian),
        ),
    };
    let stem = Path::new(&name)
        .file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or("mesh")
        .replace(
            |c: char| !(c.is_ascii_alphanumeric() || c == '-' || c == '_'),
            "_",
        );
    (
        [
            (header::CONTENT_TYPE, "application/octet-stream".to_string()),
            (
                header::CONTENT_DISPOSITION,
                format!("attachment; filename=\"{stem}-edited.{ext}\""),
            ),
        ],
        bytes,
    )
        .into_response()
}

async fn ws_upgrade(State(app): State<Arc<App>>, ws: WebSocketUpgrade) -> Response {
    ws.max_message_size(app.config.max_message_bytes)
        .on_upgrade(move |socket| run_socket(socket, app))
}

fn to_message(r: Reply) -> Message {
    match r {
        Reply::Binary(b) => Message::Binary(b.into()),
        Reply::Json(m) => Message::Text(
            serde_json::to_string(&m)
                .unwrap_or_else(|e| format!("{{\"type\":\"error\",\"message\":\"{e}\"}}"))
                .into(),
        ),
    }
}

fn error_reply(message: String) -> Reply {
    Reply::Json(ServerMsg::Error { message })
}

/// Parses one text frame. Errors name what was wrong, for the page to show.
pub fn parse_frame(text: &str) -> Result<ClientMsg, String> {
    serde_json::from_str(text).map_err(|e| format!("malformed message: {e}"))
}

async fn run_socket(socket: WebSocket, app: Arc<App>) {
    let (mut sink, mut stream) = socket.split();
    let (in_tx, in_rx) = mpsc::channel::<ClientMsg>();
    let (out_tx, mut out_rx) = tokio::sync::mpsc::unbounded_channel::<Reply>();
    app.sessions.fetch_add(1, Ordering::SeqCst);
    let worker_app = app.clone();
    let worker_out = out_tx.clone();
    let worker = std::thread::spawn(move || {
        run_worker(&worker_app, in_rx, &worker_out);
        worker_app.sessions.fetch_sub(1, Ordering::SeqCst);
    });
    let writer = tokio::spawn(async move {
        while let Some(r) = out_rx.recv().await {
            if sink.send(to_message(r)).await.is_err() {
                break;
            }
        }
    });
    while let Some(Ok(msg)) = stream.next().await {
        match msg {
            Message::Text(t) => match parse_frame(&t) {
                Ok(m) => {
                    if in_tx.send(m).is_err() {
                        break;
                    }
                }
                Err(e) => {
                    let _ = out_tx.send(error_reply(e));
                }
            },
            Message::Binary(_) => {
                let _ = out_tx.send(error_reply(
                    "malformed message: binary frames are not accepted, send JSON text".into(),
                ));
            }
            Message::Close(_) => break,
            _ => {}
        }
    }
    // Closing the inbox ends the worker, whose end closes the outbox and the writer.
    drop(in_tx);
    drop(out_tx);
    let _ = tokio::task::spawn_blocking(move || worker.join()).await;
    writer.abort();
}

/// Applies a batch of messages (coalesced) and then one budgeted solve step: the unit of
/// work of the server's worker loop and of `bench drag`.
pub fn process_batch(session: &mut Session, batch: Vec<ClientMsg>) -> Vec<Reply> {
    let mut out = Vec::new();
    for m in coalesce(batch) {
        match session.apply(m) {
            Ok(r) => out.extend(r),
            Err(e) => out.push(error_reply(e.to_string())),
        }
    }
    match session.step() {
        Ok(Some(r)) => out.extend(r),
        Ok(None) => {}
        Err(e) => out.push(error_reply(e.to_string())),
    }
    out
}

fn run_worker(
    app: &App,
    inbox: mpsc::Receiver<ClientMsg>,
    outbox: &tokio::sync::mpsc::UnboundedSender<Reply>,
) {
    let (mut session, mut version) = app.new_session();
    let send_all = |rs: Vec<Reply>| rs.into_iter().all(|r| outbox.send(r).is_ok());
    if !send_all(session.hello()) {
        return;
    }
    loop {
        let mut batch = Vec::new();
        if !session.needs_refinement() {
            // Idle: wait for the page.
            match inbox.recv() {
                Ok(m) => batch.push(m),
                Err(_) => return,
            }
        }
        // Take everything that arrived meanwhile; drags coalesce in `process_batch`.
        loop {
            match inbox.try_recv() {
                Ok(m) => batch.push(m),
                Err(TryRecvError::Empty) => break,
                Err(TryRecvError::Disconnected) => return,
            }
        }
        // A reload starts a new session on the current mesh; what came before it is moot.
        if let Some(k) = batch.iter().rposition(|m| *m == ClientMsg::Reload) {
            batch.drain(..=k);
            (session, version) = app.new_session();
            if !send_all(session.hello()) {
                return;
            }
        }
        let replies = process_batch(&mut session, batch);
        app.publish(version, session.positions());
        if !send_all(replies) {
            return;
        }
    }
}

/// Binds 127.0.0.1:`port` (0: any free port) and serves until Ctrl-C. Prints the URL.
pub fn run(
    config: Config,
    name: &str,
    mesh: PolyMesh,
    port: u16,
    on_ready: impl FnOnce(&str),
) -> Result<(), String> {
    check_limits(&config, name, &mesh)?;
    let app = App::new(config, name, mesh);
    let rt = tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .build()
        .map_err(|e| format!("cannot start the server runtime: {e}"))?;
    let result = rt.block_on(async move {
        // Loopback only: the editor is a local tool and has no authentication.
        let listener = tokio::net::TcpListener::bind(("127.0.0.1", port))
            .await
            .map_err(|e| format!("cannot listen on 127.0.0.1:{port}: {e}"))?;
        let addr = listener
            .local_addr()
            .map_err(|e| format!("cannot read the listening address: {e}"))?;
        let url = format!("http://{addr}/");
        on_ready(&url);
        let server = axum::serve(listener, router(app)).with_graceful_shutdown(async {
            let _ = tokio::signal::ctrl_c().await;
        });
        // Open WebSockets would hold a graceful shutdown forever: give them a moment.
        tokio::select! {
            r = server => r.map_err(|e| format!("server error: {e}")),
            _ = async {
                let _ = tokio::signal::ctrl_c().await;
                tokio::time::sleep(Duration::from_millis(500)).await;
            } => Ok(()),
        }
    });
    rt.shutdown_timeout(Duration::from_millis(500));
    result
}
