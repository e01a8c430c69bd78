//! Crash-safe file replacement: write a temporary file beside the target, flush it to
//! disk, then rename it over the target.

use std::fs::{self, File, OpenOptions};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

use crate::IoError;

/// Distinguishes temporary files of one process (several threads may write at once).
static TEMP_COUNTER: AtomicU64 = AtomicU64::new(0);

/// Writes the file at `path` atomically: `write` is given a fresh temporary path in the
/// same directory (`.<stem>.tmp-<pid>-<n>.<ext>`) and must create the complete file there;
/// the temporary file is then flushed to disk (`fsync`) and renamed over `path`.
///
/// So `path` holds either its old contents or the complete new file, never a partial
/// one, even if the process is killed. If `write` fails, the temporary file is removed
/// and `path` is left untouched. Errors that `write` reports about the temporary file
/// are reported under `path`.
///
/// Other crates use this for PNG plots and `scene.toml`:
///
/// ```
/// # let dir = tempfile::tempdir().unwrap();
/// # let target = dir.path().join("notes.txt");
/// roche_io::write_atomic(&target, |tmp| {
///     std::fs::write(tmp, "hello")
///         .map_err(|e| roche_io::IoError::with_source(tmp, "cannot write", e))
/// })?;
/// assert_eq!(std::fs::read_to_string(&target).unwrap(), "hello");
/// # Ok::<(), roche_io::IoError>(())
/// ```
pub fn write_atomic(
    path: &Path,
    write: impl FnOnce(&Path) -> Result<(), IoError>,
) -> Result<(), IoError> {
    let temp = temp_path(path)?;
    let result = write(&temp).and_then(|()| sync_file(&temp)).and_then(|()| {
        fs::rename(&temp, path)
            .map_err(|e| IoError::with_source(path, "cannot move the finished file into place", e))
    });
    match result {
        Ok(()) => {
            sync_parent(path);
            Ok(())
        }
        Err(error) => {
            // The temporary file may not exist (the writer failed before creating it);
            // any other failure to remove it is secondary to the error being reported.
            let _ = fs::remove_file(&temp);
            Err(error.rename_path(&temp, path))
        }
    }
}

/// Writes `text` to `path` atomically (see [`write_atomic`]).
pub fn write_text_atomic(path: &Path, text: &str) -> Result<(), IoError> {
    write_atomic(path, |temp| {
        let mut file = create_file(temp)?;
        file.write_all(text.as_bytes())
            .map_err(|e| IoError::with_source(temp, "cannot write", e))
    })
}

/// Creates (truncating) the file at `path`, with an error that names it.
pub(crate) fn create_file(path: &Path) -> Result<File, IoError> {
    File::create(path).map_err(|e| IoError::with_source(path, "cannot create file", e))
}

/// The temporary name for `path`, after checking that its directory exists.
fn temp_path(path: &Path) -> Result<PathBuf, IoError> {
    let name = path
        .file_name()
        .ok_or_else(|| IoError::new(path, "not a file path (it has no file name)"))?;
    let dir = match path.parent() {
        Some(dir) if !dir.as_os_str().is_empty() => dir,
        _ => Path::new("."),
    };
    match fs::metadata(dir) {
        Ok(meta) if meta.is_dir() => {}
        Ok(_) => {
            return Err(IoError::new(
                path,
                format!("cannot write here: {} is not a directory", dir.display()),
            ));
        }
        Err(e) => {
            return Err(IoError::with_source(
                path,
                format!("cannot write here: directory {} is unusable", dir.display()),
                e,
            ));
        }
    }
    let n = TEMP_COUNTER.fetch_add(1, Ordering::Relaxed);
    // `.<stem>.tmp-<pid>-<n>.<ext>`: the extension is kept, because some writers (image
    // encoders) choose the format from it.
    let stem = Path::new(name).file_stem().unwrap_or(name);
    let mut temp_name = std::ffi::OsString::from(".");
    temp_name.push(stem);
    temp_name.push(format!(".tmp-{}-{n}", std::process::id()));
    if let Some(ext) = Path::new(name).extension() {
        temp_name.push(".");
        temp_name.push(ext);
    }
    Ok(dir.join(temp_name))
}

/// Flushes the finished temporary file to disk.
fn sync_file(temp: &Path) -> Result<(), IoError> {
    let file = OpenOptions::new()
        .write(true)
        .open(temp)
        .map_err(|e| IoError::with_source(temp, "the writer did not produce the file", e))?;
    file.sync_all()
        .map_err(|e| IoError::with_source(temp, "cannot flush the file to disk", e))
}

/// Makes the rename durable by flushing the directory entry. This is best effort: the
/// rename is already atomic, and some file systems cannot sync a directory.
fn sync_parent(path: &Path) {
    #[cfg(unix)]
    {
        let dir = match path.parent() {
            Some(dir) if !dir.as_os_str().is_empty() => dir,
            _ => Path::new("."),
        };
        if let Ok(dir) = File::open(dir) {
            let _ = dir.sync_all();
        }
    }
    #[cfg(not(unix))]
    let _ = path;
}

#[cfg(test)]
mod tests {
    use super::*;

    fn entries(dir: &Path) -> Vec<String> {
        let mut names: Vec<String> = fs::read_dir(dir)
            .expect("read dir")
            .map(|entry| {
                entry
                    .expect("entry")
                    .file_name()
                    .to_string_lossy()
                    .into_owned()
            })
            .collect();
        names.sort();
        names
    }

    #[test]
    fn text_is_written_and_replaced() {
        let dir = tempfile::tempdir().expect("tempdir");
        let path = dir.path().join("scene.toml");
        write_text_atomic(&path, "a = 1\n").expect("first write");
        write_text_atomic(&path, "a = 2\n").expect("second write");
        assert_eq!(fs::read_to_string(&path).expect("read"), "a = 2\n");
        assert_eq!(entries(dir.path()), ["scene.toml"]);
    }

    #[test]
    fn failed_write_keeps_old_file_and_leaves_no_temp() {
        let dir = tempfile::tempdir().expect("tempdir");
        let path = dir.path().join("plot.png");
        write_text_atomic(&path, "old").expect("write");
        let error = write_atomic(&path, |temp| {
            fs::write(temp, "half").expect("partial write");
            Err(IoError::new(temp, "encoder failed"))
        })
        .expect_err("must fail");
        assert_eq!(error.path(), Some(path.as_path()));
        assert_eq!(fs::read_to_string(&path).expect("read"), "old");
        assert_eq!(entries(dir.path()), ["plot.png"]);
    }

    #[test]
    fn writer_that_creates_nothing_is_an_error() {
        let dir = tempfile::tempdir().expect("tempdir");
        let path = dir.path().join("x.txt");
        let error = write_atomic(&path, |_| Ok(())).expect_err("no file");
        assert!(error.to_string().contains("x.txt"), "{error}");
        assert!(entries(dir.path()).is_empty());
    }

    #[test]
    fn unwritable_directory_names_the_path() {
        let dir = tempfile::tempdir().expect("tempdir");
        let missing = dir.path().join("no-such-dir").join("summary.json");
        let error = write_text_atomic(&missing, "{}").expect_err("missing dir");
        assert_eq!(error.path(), Some(missing.as_path()));
        assert!(error.to_string().contains("no-such-dir"), "{error}");

        let file = dir.path().join("plain-file");
        fs::write(&file, "").expect("write");
        let below_file = file.join("summary.json");
        let error = write_text_atomic(&below_file, "{}").expect_err("not a dir");
        assert_eq!(error.path(), Some(below_file.as_path()));
        assert!(error.to_string().contains("not a directory"), "{error}");
    }

    #[cfg(unix)]
    #[test]
    fn read_only_directory_names_the_path() {
        use std::os::unix::fs::PermissionsExt;
        let dir = tempfile::tempdir().expect("tempdir");
        let locked = dir.path().join("locked");
        fs::create_dir(&locked).expect("mkdir");
        fs::set_permissions(&locked, fs::Permissions::from_mode(0o555)).expect("chmod");
        if fs::write(locked.join("probe"), "").is_ok() {
            // Running with privileges that ignore permissions (root): nothing to test.
            return;
        }
        let path = locked.join("series.nc");
        let error = write_text_atomic(&path, "x").expect_err("read-only dir");
        assert_eq!(error.path(), Some(path.as_path()));
        assert!(error.to_string().contains("cannot create file"), "{error}");
        fs::set_permissions(&locked, fs::Permissions::from_mode(0o755)).expect("chmod back");
        assert!(entries(&locked).is_empty());
    }
}
