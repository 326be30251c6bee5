//! Atomic file replacement: write to a temporary file in the destination's directory, flush
//! it to disk, then rename it over the destination. A reader never sees a half-written mesh,
//! and a failed write leaves neither a partial destination nor the temporary file behind.
//!
//! Several outputs of one command (a mesh and its report) are written as a group: every
//! temporary file first, then the renames, so a failure while writing leaves none of them.
//! A directory of outputs (interpolation frames, shape-space modes) is staged in a temporary
//! directory and appears whole or not at all.
//!
//! Temporary files and directories are registered while they exist, so that a signal handler
//! can remove them ([`remove_temporaries_and_exit`]); the renames that publish a group run
//! under the same lock, so an interrupt lands either before them (nothing new is left) or
//! after them (everything is there).

use crate::error::{Error, Result};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::sync::atomic::{AtomicU64, Ordering};

/// Distinguishes temporary files of concurrent writes from the same process.
static COUNTER: AtomicU64 = AtomicU64::new(0);

/// Temporary files and directories that exist now (removed on an interrupt).
static PENDING: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

fn pending() -> std::sync::MutexGuard<'static, Vec<PathBuf>> {
    // A panic elsewhere must not stop the cleanup: the list itself is always consistent.
    PENDING.lock().unwrap_or_else(|e| e.into_inner())
}

fn unregister(list: &mut Vec<PathBuf>, path: &Path) {
    list.retain(|p| p != path);
}

fn remove_path(path: &Path) {
    // Best effort: it may not exist yet, or any more.
    if path.is_dir() {
        let _ = std::fs::remove_dir_all(path);
    } else {
        let _ = std::fs::remove_file(path);
    }
}

/// Removes every temporary file and directory of writes in progress, then exits with
/// `code`. For a SIGINT/SIGTERM handler: the lock it takes waits for a group of renames in
/// progress to finish, and is held until the process ends, so no write is published after
/// its temporary file was removed.
pub fn remove_temporaries_and_exit(code: i32) -> ! {
    let list = pending();
    for p in list.iter() {
        remove_path(p);
    }
    std::process::exit(code)
}

/// A fresh name `.NAME.tmp-PID-N` next to `path`.
fn temp_path(path: &Path) -> Result<PathBuf> {
    let name = path.file_name().ok_or_else(|| {
        Error::io(
            path,
            std::io::Error::new(
                std::io::ErrorKind::InvalidInput,
                "the output path has no file name",
            ),
        )
    })?;
    // Same directory as the destination: rename is only atomic within one file system.
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let n = COUNTER.fetch_add(1, Ordering::Relaxed);
    let mut tmp_name = std::ffi::OsString::from(".");
    tmp_name.push(name);
    tmp_name.push(format!(".tmp-{}-{n}", std::process::id()));
    Ok(dir.join(tmp_name))
}

/// Writes `bytes` to a new, registered temporary file and flushes it.
fn write_temp(tmp: &Path, bytes: &[u8]) -> std::io::Result<()> {
    pending().push(tmp.to_path_buf());
    let mut file = std::fs::OpenOptions::new()
        .write(true)
        .create_new(true)
        .open(tmp)?;
    file.write_all(bytes)?;
    file.sync_all()
}

/// Writes `bytes` to `path` atomically (see the module docs).
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    write_group_atomic(&[(path, bytes)])
}

/// Writes several files as one group: all temporary files first, then all renames (see the
/// module docs). On an error no destination has been touched, unless a rename itself fails
/// (the file system refused after accepting the data), which is reported.
pub fn write_group_atomic(files: &[(&Path, &[u8])]) -> Result<()> {
    let mut temps = Vec::with_capacity(files.len());
    let cleanup = |temps: &[PathBuf]| {
        let mut list = pending();
        for t in temps {
            remove_path(t);
            unregister(&mut list, t);
        }
    };
    for (path, bytes) in files {
        let tmp = match temp_path(path) {
            Ok(t) => t,
            Err(e) => {
                cleanup(&temps);
                return Err(e);
            }
        };
        temps.push(tmp.clone());
        if let Err(e) = write_temp(&tmp, bytes) {
            cleanup(&temps);
            return Err(Error::io(path, e));
        }
    }
    let mut list = pending();
    for (k, ((path, _), tmp)) in files.iter().zip(&temps).enumerate() {
        if let Err(e) = std::fs::rename(tmp, path) {
            for t in &temps[k..] {
                remove_path(t);
            }
            for t in &temps {
                unregister(&mut list, t);
            }
            return Err(Error::io(path, e));
        }
    }
    for t in &temps {
        unregister(&mut list, t);
    }
    Ok(())
}

/// Writes `files` (name, contents) into the directory `dir` so that they appear together.
///
/// If `dir` does not exist it is created (with its parents) by staging everything in a
/// temporary sibling directory and renaming that into place. If it exists, the files are
/// staged in a temporary directory inside it and moved in under the signal lock, in the
/// order given (put an index such as `report.json` last); files of `dir` with other names
/// are left alone. Names must be plain file names.
pub fn write_dir_atomic(dir: &Path, files: &[(String, Vec<u8>)]) -> Result<()> {
    for (name, _) in files {
        let plain = Path::new(name)
            .file_name()
            .is_some_and(|f| f == std::ffi::OsStr::new(name));
        if !plain {
            return Err(Error::invalid_setup(format!(
                "output name '{name}' is not a plain file name"
            )));
        }
    }
    let exists = dir.is_dir();
    let stage = if exists {
        let n = COUNTER.fetch_add(1, Ordering::Relaxed);
        dir.join(format!(".polyaffine.tmp-{}-{n}", std::process::id()))
    } else {
        if let Some(parent) = dir.parent().filter(|p| !p.as_os_str().is_empty()) {
            std::fs::create_dir_all(parent).map_err(|e| Error::io(parent, e))?;
        }
        temp_path(dir)?
    };
    pending().push(stage.clone());
    let fail = |e: std::io::Error, at: &Path| {
        let mut list = pending();
        remove_path(&stage);
        unregister(&mut list, &stage);
        Error::io(at, e)
    };
    std::fs::create_dir(&stage).map_err(|e| fail(e, dir))?;
    for (name, bytes) in files {
        let path = stage.join(name);
        let written = std::fs::File::create(&path).and_then(|mut f| {
            f.write_all(bytes)?;
            f.sync_all()
        });
        written.map_err(|e| fail(e, &dir.join(name)))?;
    }
    let mut list = pending();
    let published = if exists {
        files
            .iter()
            .try_for_each(|(name, _)| std::fs::rename(stage.join(name), dir.join(name)))
    } else {
        std::fs::rename(&stage, dir)
    };
    remove_path(&stage);
    unregister(&mut list, &stage);
    published.map_err(|e| Error::io(dir, e))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_group_with_an_unwritable_member_leaves_nothing() {
        let dir = std::env::temp_dir().join(format!("pa-atomic-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let good = dir.join("good.txt");
        let bad = dir.join("missing-dir").join("bad.txt");
        let err = write_group_atomic(&[(&good, b"a"), (&bad, b"b")]);
        assert!(err.is_err());
        assert!(!good.exists());
        let left: Vec<_> = std::fs::read_dir(&dir).unwrap().collect();
        assert!(left.is_empty(), "left behind: {left:?}");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_directory_appears_whole() {
        let root = std::env::temp_dir().join(format!("pa-atomic-dir-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&root);
        let out = root.join("a").join("frames");
        let files = vec![
            ("f0.txt".to_string(), b"0".to_vec()),
            ("report.json".to_string(), b"{}".to_vec()),
        ];
        write_dir_atomic(&out, &files).unwrap();
        assert_eq!(std::fs::read(out.join("f0.txt")).unwrap(), b"0");
        // Into an existing directory: other files stay, nothing temporary is left.
        std::fs::write(out.join("other.txt"), b"x").unwrap();
        write_dir_atomic(&out, &files).unwrap();
        let mut names: Vec<_> = std::fs::read_dir(&out)
            .unwrap()
            .map(|e| e.unwrap().file_name().into_string().unwrap())
            .collect();
        names.sort();
        assert_eq!(names, ["f0.txt", "other.txt", "report.json"]);
        let siblings: Vec<_> = std::fs::read_dir(root.join("a")).unwrap().collect();
        assert_eq!(siblings.len(), 1);
        std::fs::remove_dir_all(&root).unwrap();
    }
}
