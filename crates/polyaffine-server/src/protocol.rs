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
        /// Vertex indices of the ROI, or `null` for every vertex.
        vertices: Option<Vec<usize>>,
    },
    /// Handle groups (vertex indices). Their current positions become their base pose.
    SetHandles {
        /// One vertex list per handle group.
        groups: Vec<Vec<usize>>,
    },
    /// Keep boundary loop `k` (numbered as `info` lists them) in a free plane, or none.
    SetPlanarLoop {
        /// The loop's number, or `null` for none.
        boundary_loop: Option<usize>,
    },
    /// "arap" or "asap".
    SetEnergy {
        /// `"arap"` or `"asap"`.
        energy: String,
    },
    /// Set the Dirichlet weight λ (as `deform --lambda`).
    SetLambda {
        /// λ ≥ 0.
        lambda: f64,
    },
    /// Move handle group `handle`: its targets are `matrix` (4×4, column-major, as
    /// three.js `Matrix4.elements`) applied to the group's base positions.
    Drag {
        /// The handle group's index in `set_handles` order.
        handle: usize,
        /// The group's transform, 4×4 column-major.
        matrix: [f64; 16],
    },
    /// The hand stopped: the drag is one undo step; the next drag starts from here.
    DragEnd,
    /// Undo the last edit step.
    Undo,
    /// Redo the last undone step.
    Redo,
    /// Back to the rest mesh (undoable).
    Reset,
    /// Make every face planar with the handles fixed (undoable).
    Planarize,
    /// Show the interpolation (t ∈ [−1, 2]) between the rest mesh (t = 0) and the current
    /// deformation (t = 1). Display only: the edit is unchanged.
    Interpolate {
        /// 0: the rest mesh, 1: the current edit; outside [0, 1] extrapolates.
        t: f64,
    },
    /// Compute the shape space of the current mesh with `modes` modes.
    ShapeSpace {
        /// Number of non-trivial modes.
        modes: usize,
    },
    /// Show origin + u · mode_i + v · mode_j (display only).
    ShapeSpacePoint {
        /// The two modes (indices into the computed modes).
        pair: [usize; 2],
        /// Amplitude along the first mode.
        u: f64,
        /// Amplitude along the second mode.
        v: f64,
    },
    /// Make that point the new expansion point and recompute the modes there (§5.1).
    Recentre {
        /// The two modes (indices into the computed modes).
        pair: [usize; 2],
        /// Amplitude along the first mode.
        u: f64,
        /// Amplitude along the second mode.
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
        /// The mesh's name (its file name, or the default mesh's).
        name: String,
        /// Faces as vertex index lists.
        faces: Vec<Vec<usize>>,
        /// Boundary loops (vertex lists), numbered as `info` lists them.
        boundary_loops: Vec<Vec<usize>>,
        /// The `info --json` summary of the mesh.
        info: serde_json::Value,
    },
    /// Follows every binary positions frame.
    Stats(Stats),
    /// Shape-space modes of the current expansion point.
    Modes {
        /// Lowest non-trivial eigenvalues, ascending (one per mode).
        eigenvalues: Vec<f64>,
        /// Dimension of the shape space per coordinate.
        dimension: usize,
    },
    /// The state of the undo stack and settings (after every change).
    State {
        /// Whether there is a step to undo.
        can_undo: bool,
        /// Whether there is a step to redo.
        can_redo: bool,
        /// `"arap"` or `"asap"`.
        energy: String,
        /// The Dirichlet weight λ.
        lambda: f64,
        /// Handle groups (vertex lists) and the ROI (`null`: all), as the session has them.
        handles: Vec<Vec<usize>>,
        /// The ROI's vertices, `null` for all.
        roi: Option<Vec<usize>>,
        /// The boundary loop kept planar, if any.
        planar_loop: Option<usize>,
    },
    /// A request failed; the session goes on unchanged.
    Error {
        /// What went wrong, for the page to show.
        message: String,
    },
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
