//! The WebSocket protocol between the page and a [`crate::Session`].
//!
//! Client → server: JSON text frames, one [`ClientMsg`] each (`{"type": "drag", …}`).
//! Server → client: JSON text frames ([`ServerMsg`]) and binary frames with the mesh
//! positions and per-face planarity as little-endian Float32 arrays ([`encode_positions`]).

use polyaffine::Vec3;
use serde::{Deserialize, Serialize};

/// Every message the page may send. Unknown types or fields are a protocol error, answered
/// with an `error` message; the session goes on.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum ClientMsg {
    /// Region of interest: `null` for the whole mesh, else vertex indices.
    SetRoi {
        vertices: Option<Vec<usize>>,
    },
    /// Handle groups (vertex indices). Their current positions become their base pose.
    SetHandles {
        groups: Vec<Vec<usize>>,
    },
    /// Keep boundary loop `k` (numbered as `info` lists them) in a free plane, or none.
    SetPlanarLoop {
        boundary_loop: Option<usize>,
    },
    /// "arap" or "asap".
    SetEnergy {
        energy: String,
    },
    SetLambda {
        lambda: f64,
    },
    /// Move handle group `handle`: its targets are `matrix` (4×4, column-major, as
    /// three.js `Matrix4.elements`) applied to the group's base positions.
    Drag {
        handle: usize,
        matrix: [f64; 16],
    },
    /// The hand stopped: the drag is one undo step; the next drag starts from here.
    DragEnd,
    Undo,
    Redo,
    /// Back to the rest mesh (undoable).
    Reset,
    /// Make every face planar with the handles fixed (undoable).
    Planarize,
    /// Show the interpolation (t ∈ [−1, 2]) between the rest mesh (t = 0) and the current
    /// deformation (t = 1). Display only: the edit is unchanged.
    Interpolate {
        t: f64,
    },
    /// Compute the shape space of the current mesh with `modes` modes.
    ShapeSpace {
        modes: usize,
    },
    /// Show origin + u · mode_i + v · mode_j (display only).
    ShapeSpacePoint {
        pair: [usize; 2],
        u: f64,
        v: f64,
    },
    /// Make that point the new expansion point and recompute the modes there (§5.1).
    Recentre {
        pair: [usize; 2],
        u: f64,
        v: f64,
    },
    /// Load the server's current mesh (after an upload through `POST /api/mesh`).
    Reload,
}

/// The readout after an update.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct Stats {
    /// Planarity of the positions sent, percent: `{max, mean, p95, over_1_percent}`, the
    /// summary every polyaffine report carries (docs/reports.md).
    pub planarity: polyaffine::quality::PlanaritySummary,
    /// Local/global iterations of this update (0 for display-only updates).
    pub iterations: usize,
    /// Wall time of the update: solve plus encoding, ms.
    pub solve_ms: f64,
    /// The deformation has converged (nothing left to refine).
    pub converged: bool,
    /// Largest violation of the compatibility constraints / bbox diagonal (least squares
    /// when the handles ask for more than the affine space allows).
    pub max_constraint_error: f64,
    /// What produced the positions: "deform", "planarize", "interpolate", "shape_space",
    /// "undo", "redo", "reset", "load".
    pub source: String,
}

/// JSON messages the server sends.
#[derive(Debug, Clone, Serialize, PartialEq)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum ServerMsg {
    /// A new mesh: connectivity (faces as index lists), boundary loops and the
    /// `info --json` summary. Positions follow in a binary frame.
    Mesh {
        name: String,
        faces: Vec<Vec<usize>>,
        boundary_loops: Vec<Vec<usize>>,
        info: serde_json::Value,
    },
    /// Follows every binary positions frame.
    Stats(Stats),
    /// Shape-space modes of the current expansion point.
    Modes {
        eigenvalues: Vec<f64>,
        dimension: usize,
    },
    /// The state of the undo stack and settings (after every change).
    State {
        can_undo: bool,
        can_redo: bool,
        energy: String,
        lambda: f64,
        /// Handle groups (vertex lists) and the ROI (`null`: all), as the session has them.
        handles: Vec<Vec<usize>>,
        roi: Option<Vec<usize>>,
        planar_loop: Option<usize>,
    },
    /// A request failed; the session goes on unchanged.
    Error { message: String },
}

/// Binary frame: `u32 nv, u32 nf` (little endian), then `3 nv` Float32 positions
/// (x, y, z per vertex), then `nf` Float32 face planarities (percent).
pub fn encode_positions(positions: &[Vec3], face_planarity: &[f64]) -> Vec<u8> {
    let mut out = Vec::with_capacity(8 + 4 * (3 * positions.len() + face_planarity.len()));
    out.extend_from_slice(&(positions.len() as u32).to_le_bytes());
    out.extend_from_slice(&(face_planarity.len() as u32).to_le_bytes());
    for p in positions {
        for c in 0..3 {
            out.extend_from_slice(&(p[c] as f32).to_le_bytes());
        }
    }
    for &q in face_planarity {
        out.extend_from_slice(&(q as f32).to_le_bytes());
    }
    out
}

/// Decodes [`encode_positions`] (for tests and tools): positions and face planarities.
pub fn decode_positions(bytes: &[u8]) -> Option<(Vec<[f32; 3]>, Vec<f32>)> {
    let word = |i: usize| -> Option<[u8; 4]> { bytes.get(4 * i..4 * i + 4)?.try_into().ok() };
    let nv = u32::from_le_bytes(word(0)?) as usize;
    let nf = u32::from_le_bytes(word(1)?) as usize;
    if bytes.len() != 8 + 4 * (3 * nv + nf) {
        return None;
    }
    let f = |i: usize| f32::from_le_bytes(word(2 + i).unwrap());
    let positions = (0..nv)
        .map(|v| [f(3 * v), f(3 * v + 1), f(3 * v + 2)])
        .collect();
    let planarity = (0..nf).map(|k| f(3 * nv + k)).collect();
    Some((positions, planarity))
}

/// Drops drag updates that a later drag of the same handle supersedes, keeping the order
/// of everything else: when the page sends faster than the solver runs, only the newest
/// pose of a running drag is solved.
pub fn coalesce(messages: Vec<ClientMsg>) -> Vec<ClientMsg> {
    let mut out: Vec<ClientMsg> = Vec::with_capacity(messages.len());
    for m in messages {
        let supersedes = match (&m, out.last()) {
            (ClientMsg::Drag { handle: h, .. }, Some(ClientMsg::Drag { handle: last, .. })) => {
                h == last
            }
            _ => false,
        };
        if supersedes {
            out.pop();
        }
        out.push(m);
    }
    out
}
