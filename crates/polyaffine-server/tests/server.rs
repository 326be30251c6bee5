//! Server tests: session life over a real WebSocket, coalescing, malformed frames, limits,
//! the HTTP API, and the session's edit operations (undo/redo, planarize, interpolation,
//! shape space). Meshes are generated; nothing reads ../shared.

use axum::body::Body;
use axum::http::{Request, StatusCode};
use futures_util::{SinkExt, StreamExt};
use http_body_util::BodyExt;
use polyaffine::io::{self, Format};
use polyaffine::quality::PlanaritySummary;
use polyaffine::{PolyMesh, Vec3};
use polyaffine_server::protocol::{ServerMsg, decode_positions};
use polyaffine_server::{App, ClientMsg, Config, Reply, Session, default_mesh, process_batch};
use std::path::Path;
use std::sync::Arc;
use std::time::{Duration, Instant};
use tokio_tungstenite::tungstenite::Message;
use tower::ServiceExt;

type Ws =
    tokio_tungstenite::WebSocketStream<tokio_tungstenite::MaybeTlsStream<tokio::net::TcpStream>>;

async fn start(app: Arc<App>) -> String {
    let listener = tokio::net::TcpListener::bind("127.0.0.1:0").await.unwrap();
    let addr = listener.local_addr().unwrap();
    let router = polyaffine_server::router(app);
    tokio::spawn(async move { axum::serve(listener, router).await.unwrap() });
    format!("127.0.0.1:{}", addr.port())
}

async fn connect(addr: &str) -> Ws {
    tokio_tungstenite::connect_async(format!("ws://{addr}/ws"))
        .await
        .unwrap()
        .0
}

/// Next message, or panic after 20 s.
async fn next(ws: &mut Ws) -> Message {
    tokio::time::timeout(Duration::from_secs(20), ws.next())
        .await
        .expect("no message within 20 s")
        .expect("stream ended")
        .expect("websocket error")
}

async fn next_json(ws: &mut Ws) -> serde_json::Value {
    loop {
        match next(ws).await {
            Message::Text(t) => return serde_json::from_str(&t).unwrap(),
            Message::Binary(_) => continue,
            _ => continue,
        }
    }
}

/// Reads until a JSON message of `kind`, returning it and the last binary frame before it.
async fn until(ws: &mut Ws, kind: &str) -> (serde_json::Value, Option<Vec<u8>>) {
    let mut last_bin = None;
    loop {
        match next(ws).await {
            Message::Text(t) => {
                let v: serde_json::Value = serde_json::from_str(&t).unwrap();
                if v["type"] == kind {
                    return (v, last_bin);
                }
            }
            Message::Binary(b) => last_bin = Some(b.to_vec()),
            _ => {}
        }
    }
}

async fn send(ws: &mut Ws, msg: serde_json::Value) {
    ws.send(Message::Text(msg.to_string().into()))
        .await
        .unwrap();
}

fn translate(t: [f64; 3]) -> [f64; 16] {
    let mut m = [0.0; 16];
    for i in 0..4 {
        m[5 * i] = 1.0;
    }
    m[12] = t[0];
    m[13] = t[1];
    m[14] = t[2];
    m
}

/// Corner vertex and an interior vertex of the default 16 × 16 gridshell.
const CORNER: usize = 0;
const CENTRE: usize = 8 * 17 + 8;

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn session_lives_with_its_connection_and_streams_planar_drags() {
    let app = App::new(Config::default(), "gridshell.obj", default_mesh());
    let addr = start(app.clone()).await;
    let mut ws = connect(&addr).await;
    let (mesh, _) = until(&mut ws, "mesh").await;
    assert_eq!(mesh["faces"].as_array().unwrap().len(), 256);
    assert_eq!(mesh["info"]["faces"], 256);
    let (stats, bin) = until(&mut ws, "stats").await;
    let (rest, planarity) = decode_positions(&bin.expect("positions before stats")).unwrap();
    assert_eq!(rest.len(), 17 * 17);
    assert_eq!(planarity.len(), 256);
    assert!(stats["planarity"]["max"].as_f64().unwrap() < 1e-10);
    let (hello_state, _) = until(&mut ws, "state").await;
    assert_eq!(hello_state["handles"], serde_json::json!([]));
    assert_eq!(app.active_sessions(), 1);

    send(
        &mut ws,
        serde_json::json!({"type": "set_handles", "groups": [[CORNER], [CENTRE]]}),
    )
    .await;
    let (state, _) = until(&mut ws, "state").await;
    assert_eq!(state["handles"], serde_json::json!([[CORNER], [CENTRE]]));
    let lift = [0.1, 0.05, 0.3];
    send(
        &mut ws,
        serde_json::json!({"type": "drag", "handle": 1, "matrix": translate(lift)}),
    )
    .await;
    send(&mut ws, serde_json::json!({"type": "drag_end"})).await;
    // Read updates until the solve has converged.
    let (positions, stats) = loop {
        let (s, bin) = until(&mut ws, "stats").await;
        if s["source"] == "deform" && s["converged"] == true {
            break (decode_positions(&bin.unwrap()).unwrap().0, s);
        }
    };
    for c in 0..3 {
        assert!((positions[CENTRE][c] - (rest[CENTRE][c] + lift[c] as f32)).abs() < 1e-5);
        assert_eq!(positions[CORNER][c], rest[CORNER][c]);
    }
    // Inside the affine space of a translational net: exactly planar.
    assert!(
        stats["planarity"]["max"].as_f64().unwrap() < 1e-8,
        "{stats}"
    );
    assert!(stats["iterations"].as_u64().unwrap() >= 1);

    ws.close(None).await.unwrap();
    let t = Instant::now();
    while app.active_sessions() != 0 {
        assert!(
            t.elapsed() < Duration::from_secs(10),
            "the session outlived its connection"
        );
        tokio::time::sleep(Duration::from_millis(20)).await;
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn malformed_frames_get_error_replies_and_the_session_goes_on() {
    let app = App::new(Config::default(), "gridshell.obj", default_mesh());
    let addr = start(app.clone()).await;
    let mut ws = connect(&addr).await;
    until(&mut ws, "state").await;
    ws.send(Message::Text("this is not json".into()))
        .await
        .unwrap();
    let e = next_json(&mut ws).await;
    assert_eq!(e["type"], "error");
    assert!(
        e["message"].as_str().unwrap().contains("malformed message"),
        "{e}"
    );
    send(&mut ws, serde_json::json!({"type": "fly_away"})).await;
    let e = next_json(&mut ws).await;
    assert!(e["message"].as_str().unwrap().contains("fly_away"), "{e}");
    ws.send(Message::Binary(vec![1u8, 2, 3].into()))
        .await
        .unwrap();
    let e = next_json(&mut ws).await;
    assert!(e["message"].as_str().unwrap().contains("binary"), "{e}");
    send(
        &mut ws,
        serde_json::json!({"type": "drag", "handle": 3, "matrix": translate([0.0; 3])}),
    )
    .await;
    let e = next_json(&mut ws).await;
    assert!(
        e["message"]
            .as_str()
            .unwrap()
            .contains("handle 3 does not exist"),
        "{e}"
    );
    send(
        &mut ws,
        serde_json::json!({"type": "set_handles", "groups": [[100000]]}),
    )
    .await;
    let e = next_json(&mut ws).await;
    assert!(
        e["message"].as_str().unwrap().contains("vertex 100000"),
        "{e}"
    );
    send(
        &mut ws,
        serde_json::json!({"type": "set_lambda", "lambda": -1.0}),
    )
    .await;
    let e = next_json(&mut ws).await;
    assert!(e["message"].as_str().unwrap().contains("lambda"), "{e}");
    // A frame over the message limit closes only that connection; the server goes on.
    // Still alive: a valid request works.
    send(
        &mut ws,
        serde_json::json!({"type": "set_handles", "groups": [[CENTRE]]}),
    )
    .await;
    let (state, _) = until(&mut ws, "state").await;
    assert_eq!(state["handles"], serde_json::json!([[CENTRE]]));
    assert_eq!(app.active_sessions(), 1);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn oversized_websocket_frame_ends_only_that_connection() {
    let config = Config {
        max_message_bytes: 1000,
        ..Default::default()
    };
    let app = App::new(config, "gridshell.obj", default_mesh());
    let addr = start(app.clone()).await;
    let mut ws = connect(&addr).await;
    until(&mut ws, "state").await;
    let big = format!(
        "{{\"type\":\"set_roi\",\"vertices\":[{}]}}",
        vec!["1"; 2000].join(",")
    );
    let _ = ws.send(Message::Text(big.into())).await;
    // The server drops this connection...
    let t = Instant::now();
    while app.active_sessions() != 0 {
        assert!(t.elapsed() < Duration::from_secs(10));
        tokio::time::sleep(Duration::from_millis(20)).await;
    }
    // ...and serves the next one.
    let mut ws2 = connect(&addr).await;
    let (mesh, _) = until(&mut ws2, "mesh").await;
    assert_eq!(mesh["name"], "gridshell.obj");
}

fn session() -> Session {
    Session::new("gridshell.obj", default_mesh()).unwrap()
}

fn positions_of(replies: &[Reply]) -> Vec<Vec<[f32; 3]>> {
    replies
        .iter()
        .filter_map(|r| match r {
            Reply::Binary(b) => Some(decode_positions(b).unwrap().0),
            _ => None,
        })
        .collect()
}

fn stats_of(replies: &[Reply]) -> Vec<polyaffine_server::Stats> {
    replies
        .iter()
        .filter_map(|r| match r {
            Reply::Json(ServerMsg::Stats(s)) => Some(s.clone()),
            _ => None,
        })
        .collect()
}

fn errors_of(replies: &[Reply]) -> Vec<String> {
    replies
        .iter()
        .filter_map(|r| match r {
            Reply::Json(ServerMsg::Error { message }) => Some(message.clone()),
            _ => None,
        })
        .collect()
}

fn drag(handle: usize, t: [f64; 3]) -> ClientMsg {
    ClientMsg::Drag {
        handle,
        matrix: translate(t),
    }
}

fn refine(s: &mut Session) -> Vec<Reply> {
    let mut last = Vec::new();
    let mut rounds = 0;
    while s.needs_refinement() {
        last = process_batch(s, vec![]);
        assert!(errors_of(&last).is_empty(), "{:?}", errors_of(&last));
        rounds += 1;
        assert!(rounds < 1000, "refinement does not stop");
    }
    last
}

#[test]
fn coalesce_keeps_only_the_newest_pose_of_a_running_drag() {
    use polyaffine_server::protocol::coalesce;
    let msgs = vec![
        drag(0, [1.0, 0.0, 0.0]),
        drag(0, [2.0, 0.0, 0.0]),
        drag(1, [3.0, 0.0, 0.0]),
        drag(1, [4.0, 0.0, 0.0]),
        ClientMsg::DragEnd,
        drag(0, [5.0, 0.0, 0.0]),
        drag(0, [6.0, 0.0, 0.0]),
    ];
    assert_eq!(
        coalesce(msgs),
        vec![
            drag(0, [2.0, 0.0, 0.0]),
            drag(1, [4.0, 0.0, 0.0]),
            ClientMsg::DragEnd,
            drag(0, [6.0, 0.0, 0.0]),
        ]
    );
}

#[test]
fn a_burst_of_drags_is_solved_once_for_the_newest_pose_with_one_factorization() {
    let mut s = session();
    let r = process_batch(
        &mut s,
        vec![ClientMsg::SetHandles {
            groups: vec![vec![CORNER], vec![CENTRE]],
        }],
    );
    assert!(errors_of(&r).is_empty());
    let burst: Vec<ClientMsg> = (1..=30)
        .map(|k| drag(1, [0.0, 0.0, 0.01 * k as f64]))
        .collect();
    let r = process_batch(&mut s, burst);
    assert_eq!(positions_of(&r).len(), 1, "one solve for the whole burst");
    let p = &positions_of(&r)[0];
    let rest = default_mesh().positions[CENTRE];
    assert!((p[CENTRE][2] as f64 - (rest.z + 0.3)).abs() < 1e-6);
    refine(&mut s);
    for k in 0..10 {
        process_batch(&mut s, vec![drag(1, [0.0, 0.01 * k as f64, 0.3])]);
    }
    refine(&mut s);
    assert_eq!(
        s.factorizations(),
        1,
        "the deformer is kept while ROI/handles stay"
    );
    // A new handle set, energy or λ means a new factorization.
    process_batch(
        &mut s,
        vec![
            ClientMsg::SetHandles {
                groups: vec![vec![CORNER, 1], vec![CENTRE]],
            },
            drag(1, [0.0, 0.0, 0.1]),
        ],
    );
    assert_eq!(s.factorizations(), 2);
    process_batch(
        &mut s,
        vec![ClientMsg::SetEnergy {
            energy: "asap".into(),
        }],
    );
    assert_eq!(s.factorizations(), 3);
    // ... and so do λ, the ROI and the planar loop (README), each once; drags in between
    // reuse the factorization.
    let rest = default_mesh().positions;
    // Everything but the x = −1 column, except the handle corner on it.
    let roi: Vec<usize> = (0..rest.len())
        .filter(|&v| rest[v].x > -0.9 || v == CORNER)
        .collect();
    let changes = [
        ClientMsg::SetLambda { lambda: 3.0 },
        ClientMsg::SetRoi {
            vertices: Some(roi),
        },
        ClientMsg::SetPlanarLoop {
            boundary_loop: Some(0),
        },
    ];
    for (k, change) in changes.into_iter().enumerate() {
        let r = process_batch(&mut s, vec![change.clone(), drag(1, [0.0, 0.0, 0.2])]);
        assert!(errors_of(&r).is_empty(), "{change:?}: {:?}", errors_of(&r));
        assert_eq!(s.factorizations(), 4 + k, "{change:?}");
        process_batch(&mut s, vec![drag(1, [0.0, 0.05, 0.2])]);
        assert_eq!(s.factorizations(), 4 + k, "a drag after {change:?}");
    }
}

#[test]
fn refinement_continues_to_the_same_answer_as_a_full_solve() {
    // Budget of (almost) zero: each update runs one call; refinement finishes the job.
    let mut s = session();
    s.set_budget(Duration::ZERO);
    process_batch(
        &mut s,
        vec![ClientMsg::SetHandles {
            groups: vec![vec![CORNER], vec![CENTRE]],
        }],
    );
    let r = process_batch(&mut s, vec![drag(1, [0.2, 0.0, 0.4])]);
    let first = stats_of(&r);
    assert_eq!(first[0].iterations, 1);
    assert!(!first[0].converged);
    let last = refine(&mut s);
    let st = stats_of(&last);
    assert!(st[0].converged);
    // Independent check: the library's Deformer with its default options from rest.
    let mesh = default_mesh();
    let topo = polyaffine::Topology::new(mesh.faces(), mesh.num_vertices());
    let setup = polyaffine::setup::Setup::from_json(
        &serde_json::json!({"roi": "all", "handles": [{"vertices": [CORNER]}, {"vertices": [CENTRE]}]})
            .to_string(),
    )
    .unwrap()
    .resolve(&mesh, &topo)
    .unwrap();
    let mut d = polyaffine::deform::Deformer::new(&mesh, &setup, &Default::default()).unwrap();
    let mut targets = d.targets_from_setup(&setup);
    targets[1] += Vec3::new(0.2, 0.0, 0.4);
    let full = d.solve(&targets).unwrap();
    let diag = polyaffine::quality::bounding_box_diagonal(&mesh.positions);
    let dev = full
        .positions
        .iter()
        .zip(s.positions())
        .map(|(a, b)| (a - b).norm())
        .fold(0.0, f64::max);
    // Both stop at a move below tol = 1e-4 diagonals; they agree to a few times that.
    assert!(dev < 5e-3 * diag, "deviation {dev}");
}

#[test]
fn undo_redo_reset_and_interpolation_endpoints() {
    let mut s = session();
    let rest = default_mesh().positions;
    process_batch(
        &mut s,
        vec![ClientMsg::SetHandles {
            groups: vec![vec![CORNER], vec![CENTRE]],
        }],
    );
    process_batch(&mut s, vec![drag(1, [0.0, 0.0, 0.3])]);
    refine(&mut s);
    process_batch(&mut s, vec![ClientMsg::DragEnd]);
    let edited = s.positions().to_vec();
    assert!((edited[CENTRE] - rest[CENTRE]).norm() > 0.29);

    // Interpolation: t = 0 is the rest mesh, t = 1 the edit (exact endpoints), display only.
    let r0 = process_batch(&mut s, vec![ClientMsg::Interpolate { t: 0.0 }]);
    let r1 = process_batch(&mut s, vec![ClientMsg::Interpolate { t: 1.0 }]);
    let r2 = process_batch(&mut s, vec![ClientMsg::Interpolate { t: 2.0 }]);
    let (p0, p1, p2) = (
        &positions_of(&r0)[0],
        &positions_of(&r1)[0],
        &positions_of(&r2)[0],
    );
    for v in 0..rest.len() {
        for c in 0..3 {
            assert!((p0[v][c] as f64 - rest[v][c]).abs() < 1e-5);
            assert!((p1[v][c] as f64 - edited[v][c]).abs() < 1e-5);
        }
    }
    assert!(
        (p2[CENTRE][2] as f64 - rest[CENTRE].z) > 0.4,
        "t = 2 extrapolates"
    );
    assert!(stats_of(&r2)[0].planarity.max < 1e-8);
    assert_eq!(
        s.positions(),
        &edited[..],
        "interpolation does not change the edit"
    );
    let bad = process_batch(&mut s, vec![ClientMsg::Interpolate { t: 3.0 }]);
    assert!(errors_of(&bad)[0].contains("[-1, 2]"));

    process_batch(&mut s, vec![ClientMsg::Undo]);
    assert_eq!(
        s.positions(),
        &rest[..],
        "undo of the drag restores the rest pose"
    );
    process_batch(&mut s, vec![ClientMsg::Redo]);
    assert_eq!(s.positions(), &edited[..]);
    process_batch(&mut s, vec![ClientMsg::Reset]);
    assert_eq!(s.positions(), &rest[..]);
    process_batch(&mut s, vec![ClientMsg::Undo]);
    assert_eq!(s.positions(), &edited[..]);
    // Undo past the handle selection: no handles.
    process_batch(&mut s, vec![ClientMsg::Undo]);
    process_batch(&mut s, vec![ClientMsg::Undo]);
    let r = process_batch(&mut s, vec![ClientMsg::Undo]);
    assert!(errors_of(&r)[0].contains("nothing to undo"));
    let r = process_batch(&mut s, vec![drag(0, [0.0; 3])]);
    assert!(errors_of(&r)[0].contains("does not exist"));
}

fn bumpy_mesh() -> PolyMesh {
    let mut m = default_mesh();
    for (v, p) in m.positions.iter_mut().enumerate() {
        p.z += 0.01 * ((v * 7919 % 13) as f64 / 13.0 - 0.5);
    }
    m
}

#[test]
fn planarize_makes_faces_planar_and_keeps_handles_fixed() {
    let mesh = bumpy_mesh();
    assert!(PlanaritySummary::of_mesh(&mesh).max > 0.1);
    let mut s = Session::new("bumpy.obj", mesh.clone()).unwrap();
    process_batch(
        &mut s,
        vec![ClientMsg::SetHandles {
            groups: vec![vec![CORNER, CENTRE]],
        }],
    );
    let r = process_batch(&mut s, vec![ClientMsg::Planarize]);
    assert!(errors_of(&r).is_empty(), "{:?}", errors_of(&r));
    let st = &stats_of(&r)[0];
    assert!(st.planarity.max <= 1e-8, "{}", st.planarity.max);
    let out = s.current_mesh();
    assert!(PlanaritySummary::of_mesh(&out).max <= 1e-8);
    assert_eq!(out.positions[CORNER], mesh.positions[CORNER]);
    assert_eq!(out.positions[CENTRE], mesh.positions[CENTRE]);
    process_batch(&mut s, vec![ClientMsg::Undo]);
    assert_eq!(s.positions(), &mesh.positions[..]);
}

#[test]
fn shape_space_pad_and_recentre() {
    let mut s = session();
    let r = process_batch(&mut s, vec![ClientMsg::ShapeSpace { modes: 4 }]);
    let eig = match &r[0] {
        Reply::Json(ServerMsg::Modes { eigenvalues, .. }) => eigenvalues.clone(),
        other => panic!("{other:?}"),
    };
    assert_eq!(eig.len(), 4);
    assert!(
        eig.windows(2).all(|w| w[0] <= w[1] * (1.0 + 1e-9)),
        "{eig:?}"
    );
    let at = |s: &mut Session, u: f64, v: f64| {
        let r = process_batch(s, vec![ClientMsg::ShapeSpacePoint { pair: [0, 1], u, v }]);
        assert!(errors_of(&r).is_empty(), "{:?}", errors_of(&r));
        (positions_of(&r)[0].clone(), stats_of(&r)[0].clone())
    };
    let (origin, _) = at(&mut s, 0.0, 0.0);
    let (p, st) = at(&mut s, 0.05, -0.03);
    assert!(st.planarity.max < 1e-8, "a shape-space point is planar");
    assert!(
        origin
            .iter()
            .zip(&p)
            .any(|(a, b)| (a[2] - b[2]).abs() > 1e-3),
        "the pad moves the mesh"
    );
    // Recentre there: the new origin (0, 0) is that point, and the modes are recomputed.
    let r = process_batch(
        &mut s,
        vec![ClientMsg::Recentre {
            pair: [0, 1],
            u: 0.05,
            v: -0.03,
        }],
    );
    assert!(matches!(r[0], Reply::Json(ServerMsg::Modes { .. })));
    let (new_origin, _) = at(&mut s, 0.0, 0.0);
    for (a, b) in new_origin.iter().zip(&p) {
        for c in 0..3 {
            assert!((a[c] - b[c]).abs() < 1e-5);
        }
    }
    let r = process_batch(
        &mut s,
        vec![ClientMsg::ShapeSpacePoint {
            pair: [0, 9],
            u: 0.0,
            v: 0.1,
        }],
    );
    assert!(errors_of(&r)[0].contains("mode 9"), "{:?}", errors_of(&r));
}

async fn call(app: &Arc<App>, req: Request<Body>) -> (StatusCode, Vec<u8>) {
    let resp = polyaffine_server::router(app.clone())
        .oneshot(req)
        .await
        .unwrap();
    let status = resp.status();
    let body = resp
        .into_body()
        .collect()
        .await
        .unwrap()
        .to_bytes()
        .to_vec();
    (status, body)
}

fn post(name: Option<&str>, body: Vec<u8>) -> Request<Body> {
    let uri = match name {
        Some(n) => format!("/api/mesh?name={n}"),
        None => "/api/mesh".into(),
    };
    Request::post(uri).body(Body::from(body)).unwrap()
}

fn get(uri: &str) -> Request<Body> {
    Request::get(uri).body(Body::empty()).unwrap()
}

fn error_of(body: &[u8]) -> String {
    let v: serde_json::Value = serde_json::from_slice(body).expect("JSON error body");
    v["error"].as_str().expect("an error field").to_string()
}

#[tokio::test]
async fn http_api_upload_export_and_limits() {
    let config = Config {
        max_upload_bytes: 200_000,
        max_faces: 1000,
        ..Default::default()
    };
    let app = App::new(config, "gridshell.obj", default_mesh());

    // The page and its assets.
    let (st, body) = call(&app, get("/")).await;
    assert_eq!(st, StatusCode::OK);
    let html = String::from_utf8(body).unwrap();
    assert!(html.contains("/assets/editor.js") && html.contains("polyaffine editor"));
    let (st, js) = call(&app, get("/assets/editor.js")).await;
    assert_eq!(st, StatusCode::OK);
    assert!(js.len() > 10_000);
    assert_eq!(
        call(&app, get("/assets/nope.js")).await.0,
        StatusCode::NOT_FOUND
    );

    // A good upload: 200 with the info summary; it becomes the current mesh.
    let small = polyaffine::generate::TranslationalParams {
        nx: 5,
        ny: 4,
        ..Default::default()
    }
    .build()
    .unwrap();
    let off = io::off::to_bytes(&small);
    let (st, body) = call(&app, post(Some("small.off"), off)).await;
    assert_eq!(st, StatusCode::OK);
    let info: serde_json::Value = serde_json::from_slice(&body).unwrap();
    assert_eq!(info["faces"], 20);
    assert_eq!(info["vertices"], 30);
    assert!(info["planarity"]["max"].as_f64().unwrap() < 1e-10);
    for (ext, format) in [
        ("obj", Format::Obj),
        ("off", Format::Off),
        ("ply", Format::Ply),
    ] {
        let (st, bytes) = call(&app, get(&format!("/api/mesh.{ext}"))).await;
        assert_eq!(st, StatusCode::OK);
        let back = io::read_mesh_bytes(&bytes, format, Path::new("x"))
            .unwrap()
            .mesh;
        assert_eq!(back.num_faces(), 20);
        assert_eq!(back.positions, small.positions);
    }

    // Broken input: 4xx JSON with the library's located message; nothing changes.
    let (st, body) = call(
        &app,
        post(Some("broken.obj"), b"v 0 0 0\nv 1 0 0\nf 1 2 9\n".to_vec()),
    )
    .await;
    assert_eq!(st, StatusCode::UNPROCESSABLE_ENTITY);
    let e = error_of(&body);
    assert!(e.contains("broken.obj") && e.contains("line 3"), "{e}");
    let (st, body) = call(&app, post(Some("mesh.stl"), b"solid".to_vec())).await;
    assert_eq!(st, StatusCode::BAD_REQUEST);
    assert!(error_of(&body).contains(".stl"));
    let (st, body) = call(&app, post(None, b"v 0 0 0".to_vec())).await;
    assert_eq!(st, StatusCode::BAD_REQUEST);
    assert!(error_of(&body).contains("name"));
    // Limits: bytes → 413, faces → 422.
    let (st, body) = call(&app, post(Some("big.obj"), vec![b'#'; 300_000])).await;
    assert_eq!(st, StatusCode::PAYLOAD_TOO_LARGE);
    assert!(error_of(&body).contains("200000 bytes"));
    let many = polyaffine::generate::TranslationalParams {
        nx: 40,
        ny: 40,
        ..Default::default()
    }
    .build()
    .unwrap();
    let (st, body) = call(&app, post(Some("many.obj"), io::obj::to_bytes(&many))).await;
    assert_eq!(st, StatusCode::UNPROCESSABLE_ENTITY);
    assert!(
        error_of(&body).contains("1600 faces"),
        "{}",
        error_of(&body)
    );
    let (_, bytes) = call(&app, get("/api/mesh.off")).await;
    let still = io::read_mesh_bytes(&bytes, Format::Off, Path::new("x"))
        .unwrap()
        .mesh;
    assert_eq!(
        still.positions, small.positions,
        "failed uploads change nothing"
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn export_has_the_latest_edit_and_reload_picks_up_an_upload() {
    let app = App::new(Config::default(), "gridshell.obj", default_mesh());
    let addr = start(app.clone()).await;
    let mut ws = connect(&addr).await;
    until(&mut ws, "state").await;
    send(
        &mut ws,
        serde_json::json!({"type": "set_handles", "groups": [[CORNER], [CENTRE]]}),
    )
    .await;
    send(
        &mut ws,
        serde_json::json!({"type": "drag", "handle": 1, "matrix": translate([0.0, 0.0, 0.25])}),
    )
    .await;
    send(&mut ws, serde_json::json!({"type": "drag_end"})).await;
    loop {
        let (s, _) = until(&mut ws, "stats").await;
        if s["source"] == "deform" && s["converged"] == true {
            break;
        }
    }
    // Published before the reply was sent.
    let (_, bytes) = call(&app, get("/api/mesh.obj")).await;
    let out = io::read_mesh_bytes(&bytes, Format::Obj, Path::new("x"))
        .unwrap()
        .mesh;
    let rest = default_mesh().positions;
    assert!((out.positions[CENTRE].z - rest[CENTRE].z - 0.25).abs() < 1e-9);
    assert!(PlanaritySummary::of_mesh(&out).max <= 1e-8);

    let small = polyaffine::generate::TranslationalParams {
        nx: 3,
        ny: 3,
        ..Default::default()
    }
    .build()
    .unwrap();
    let (st, _) = call(&app, post(Some("small.obj"), io::obj::to_bytes(&small))).await;
    assert_eq!(st, StatusCode::OK);
    send(&mut ws, serde_json::json!({"type": "reload"})).await;
    let (mesh, _) = until(&mut ws, "mesh").await;
    assert_eq!(mesh["name"], "small.obj");
    assert_eq!(mesh["faces"].as_array().unwrap().len(), 9);
}

#[test]
fn run_binds_loopback_only_and_serves_the_page() {
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        polyaffine_server::run(
            Config::default(),
            "gridshell.obj",
            default_mesh(),
            0,
            |url| {
                tx.send(url.to_string()).unwrap();
            },
        )
        .unwrap();
    });
    let url = rx.recv_timeout(Duration::from_secs(20)).unwrap();
    assert!(url.starts_with("http://127.0.0.1:"), "{url}");
    let hostport = url.trim_start_matches("http://").trim_end_matches('/');
    use std::io::{Read, Write};
    let mut stream = std::net::TcpStream::connect(hostport).unwrap();
    stream
        .write_all(
            format!("GET / HTTP/1.1\r\nHost: {hostport}\r\nConnection: close\r\n\r\n").as_bytes(),
        )
        .unwrap();
    let mut response = String::new();
    stream.read_to_string(&mut response).unwrap();
    assert!(response.starts_with("HTTP/1.1 200"), "{response}");
    assert!(response.contains("polyaffine editor"));
}

#[test]
fn roi_keeps_outside_vertices_and_planar_loop_reaches_the_deformer() {
    let rest = default_mesh().positions;
    // ROI: the half x > -0.3; the corner (x = -1) is outside it and stays put by the ROI alone.
    let roi: Vec<usize> = (0..rest.len()).filter(|&v| rest[v].x > -0.3).collect();
    let mut s = session();
    let r = process_batch(
        &mut s,
        vec![
            ClientMsg::SetRoi {
                vertices: Some(roi.clone()),
            },
            ClientMsg::SetHandles {
                groups: vec![vec![CENTRE]],
            },
            drag(0, [0.0, 0.0, 0.2]),
        ],
    );
    assert!(errors_of(&r).is_empty(), "{:?}", errors_of(&r));
    refine(&mut s);
    for (v, r) in rest.iter().enumerate() {
        if !roi.contains(&v) {
            // (Round-off of the solver's unit-diagonal normalization, nothing more.)
            let moved = (s.positions()[v] - r).norm();
            assert!(moved < 1e-12, "vertex {v} outside the ROI moved by {moved}");
        }
    }
    assert!((s.positions()[CENTRE].z - rest[CENTRE].z - 0.2).abs() < 1e-9);

    // Planar boundary loop: the session's solve is the library's solve with that curve.
    let mut s = session();
    process_batch(
        &mut s,
        vec![
            ClientMsg::SetPlanarLoop {
                boundary_loop: Some(0),
            },
            ClientMsg::SetHandles {
                groups: vec![vec![CORNER], vec![CENTRE]],
            },
            drag(1, [0.0, 0.0, 0.3]),
        ],
    );
    refine(&mut s);
    let mesh = default_mesh();
    let topo = polyaffine::Topology::new(mesh.faces(), mesh.num_vertices());
    let setup = polyaffine::setup::Setup::from_json(
        &serde_json::json!({"handles": [{"vertices": [CORNER]},
            {"vertices": [CENTRE], "translate": [0.0, 0.0, 0.3]}],
            "planar_curves": [{"boundary_loop": 0}]})
        .to_string(),
    )
    .unwrap()
    .resolve(&mesh, &topo)
    .unwrap();
    let mut d = polyaffine::deform::Deformer::new(&mesh, &setup, &Default::default()).unwrap();
    let full = d.solve(&d.targets_from_setup(&setup)).unwrap();
    let diag = polyaffine::quality::bounding_box_diagonal(&mesh.positions);
    let dev = full
        .positions
        .iter()
        .zip(s.positions())
        .map(|(a, b)| (a - b).norm())
        .fold(0.0, f64::max);
    assert!(dev < 5e-3 * diag, "deviation {dev}");
    // Without the loop constraint the answer differs (so the constraint was passed on).
    let mut free = session();
    process_batch(
        &mut free,
        vec![
            ClientMsg::SetHandles {
                groups: vec![vec![CORNER], vec![CENTRE]],
            },
            drag(1, [0.0, 0.0, 0.3]),
        ],
    );
    refine(&mut free);
    // ...and much closer to it than the solve without the loop constraint is.
    let diff = free
        .positions()
        .iter()
        .zip(&full.positions)
        .map(|(a, b)| (a - b).norm())
        .fold(0.0, f64::max);
    assert!(
        diff > 3.0 * dev,
        "loop constraint had no visible effect ({diff} vs {dev})"
    );
    let r = process_batch(
        &mut s,
        vec![ClientMsg::SetPlanarLoop {
            boundary_loop: Some(5),
        }],
    );
    assert!(errors_of(&r)[0].contains("boundary loop 5"));
}

#[test]
fn a_rejected_message_leaves_the_session_as_it_was() {
    // `Session::apply`'s doc: an error leaves the session as it was. Two sessions get the
    // same edits; one also gets bad messages in between. The next drag, the states that
    // three undos go back to, and the factorization count must be the same in both.
    let edits = |s: &mut Session, bad: bool| {
        let r = process_batch(
            s,
            vec![ClientMsg::SetHandles {
                groups: vec![vec![CORNER], vec![CENTRE]],
            }],
        );
        assert!(errors_of(&r).is_empty());
        process_batch(s, vec![drag(1, [0.0, 0.0, 0.2])]);
        refine(s);
        process_batch(s, vec![ClientMsg::DragEnd]);
        if bad {
            let before = s.positions().to_vec();
            let factorizations = s.factorizations();
            for msg in [
                ClientMsg::SetRoi {
                    vertices: Some(vec![100_000]),
                },
                ClientMsg::SetRoi {
                    vertices: Some(vec![]),
                },
                ClientMsg::SetHandles {
                    groups: vec![vec![CORNER, 999_999]],
                },
                drag(7, [0.0, 0.0, 1.0]),
                ClientMsg::SetLambda { lambda: -1.0 },
                ClientMsg::SetEnergy {
                    energy: "elastic".into(),
                },
            ] {
                let what = format!("{msg:?}");
                assert!(s.apply(msg).is_err(), "{what} was accepted");
                assert_eq!(s.positions(), &before[..], "{what} moved the mesh");
                assert_eq!(s.factorizations(), factorizations, "{what}");
                assert!(!s.needs_refinement(), "{what}");
            }
        }
        process_batch(s, vec![drag(1, [0.0, 0.1, 0.3])]);
        refine(s);
        process_batch(s, vec![ClientMsg::DragEnd]);
        let mut states = vec![s.positions().to_vec()];
        for _ in 0..3 {
            process_batch(s, vec![ClientMsg::Undo]);
            states.push(s.positions().to_vec());
        }
        (states, s.factorizations())
    };
    let clean = edits(&mut session(), false);
    let with_errors = edits(&mut session(), true);
    assert_eq!(clean, with_errors);
}
