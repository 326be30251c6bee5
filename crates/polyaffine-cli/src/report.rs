//! The one JSON vocabulary of every command's report (written down in docs/reports.md; the
//! keys are listed in docs/reports.keys.json, which the CLI tests check every report
//! against). A report is built as a JSON object from the library's report structs plus the
//! keys every command shares:
//! - `mesh`: the input mesh path (for `generate`, the written mesh);
//! - `timings_ms {setup, factorize, per_iteration, total}`: `total` is the whole command
//!   from its start to writing its outputs, a phase the command does not have is `null`;
//! - planarity objects are always `quality::PlanaritySummary {max, mean, p95,
//!   over_1_percent}` (the library's one summary type).
//!
//! Reports go to stdout only with `--json`; human lines go to stderr (`crate::human`).

use polyaffine::{Error, Result};
use serde::Serialize;
use serde_json::{Map, Value};
use std::path::Path;
use std::sync::OnceLock;
use std::time::Instant;

static START: OnceLock<Instant> = OnceLock::new();

/// Starts the command's clock (`main`, before parsing arguments).
pub fn start_clock() {
    START.get_or_init(Instant::now);
}

/// Milliseconds since `start_clock`.
pub fn elapsed_ms() -> f64 {
    START.get_or_init(Instant::now).elapsed().as_secs_f64() * 1e3
}

/// `timings_ms` of a report or bench line. In a command's report `total` is the whole
/// command; in a bench line it is the benchmarked operation. `None` (JSON `null`): the
/// command has no such phase (e.g. `planarize` refactors in every iteration, so its
/// factorizations are inside `per_iteration`).
#[derive(Debug, Clone, Copy, Default, Serialize)]
pub struct Timings {
    pub setup: Option<f64>,
    pub factorize: Option<f64>,
    pub per_iteration: Option<f64>,
    pub total: f64,
}

impl Timings {
    /// The command's timings, `total` read from the command clock now.
    pub fn command(setup: Option<f64>, factorize: Option<f64>, per_iteration: Option<f64>) -> Self {
        Timings {
            setup,
            factorize,
            per_iteration,
            total: elapsed_ms(),
        }
    }
}

/// A report under construction: a JSON object.
#[derive(Debug, Clone, Default)]
pub struct Report(Map<String, Value>);

/// A serializable value as JSON, refusing non-finite numbers (`serde_json` would turn them
/// into `null`, which a reader cannot tell from "does not apply").
pub fn to_value<R: Serialize + ?Sized>(value: &R) -> Result<Value> {
    crate::finite::check(value).map_err(|e| {
        Error::Numerical(format!(
            "the result is not finite ({e}); nothing was written"
        ))
    })?;
    serde_json::to_value(value)
        .map_err(|e| Error::invalid_setup(format!("cannot encode the report: {e}")))
}

impl Report {
    /// A report about the input mesh `mesh`.
    pub fn about(mesh: &Path) -> Self {
        let mut r = Report::default();
        r.0.insert("mesh".into(), Value::String(mesh.display().to_string()));
        r
    }
    /// Adds every key of a serializable struct (e.g. a library report); later keys win.
    pub fn merge<R: Serialize + ?Sized>(mut self, fields: &R) -> Result<Self> {
        match to_value(fields)? {
            Value::Object(map) => self.0.extend(map),
            other => {
                return Err(Error::invalid_setup(format!(
                    "cannot merge a non-object into a report: {other}"
                )));
            }
        }
        Ok(self)
    }
    /// Sets one key, refusing a non-finite value.
    pub fn with(mut self, key: &str, value: impl Serialize) -> Result<Self> {
        self.0.insert(key.to_string(), to_value(&value)?);
        Ok(self)
    }
    /// Removes a key the library reports under a name outside the vocabulary (e.g.
    /// planarize's `time_ms`, replaced by `timings_ms`).
    pub fn without(mut self, key: &str) -> Self {
        self.0.remove(key);
        self
    }
    /// Sets `timings_ms`.
    pub fn timings(self, t: Timings) -> Result<Self> {
        self.with("timings_ms", t)
    }
    /// A nested report object, e.g. `deform`'s `planarize`.
    pub fn nested(self, key: &str, inner: Report) -> Self {
        let mut s = self;
        s.0.insert(key.to_string(), Value::Object(inner.0));
        s
    }
    /// Pretty JSON with a final newline.
    pub fn text(&self) -> Result<String> {
        let mut text = serde_json::to_string_pretty(&self.0)
            .map_err(|e| Error::invalid_setup(format!("cannot encode the report: {e}")))?;
        text.push('\n');
        Ok(text)
    }
    /// Prints the report on stdout when `--json` asked for it.
    pub fn print_if(&self, json: bool) -> Result<()> {
        if json {
            print!("{}", self.text()?);
        }
        Ok(())
    }
}
