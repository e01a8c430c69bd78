//! The one error type of this crate.

use std::error::Error;
use std::fmt;
use std::path::{Path, PathBuf};

/// Something went wrong reading or writing a file.
///
/// Every error returned by a function that takes a path names that path (the file the
/// caller asked for, never an internal temporary name) and says what went wrong. Errors
/// from purely in-memory conversions ([`ParticleSnapshot::from_dataset`], …) carry no path
/// until one is attached with [`IoError::with_path`]; the `read` helpers of the schemas
/// do that for you.
///
/// [`ParticleSnapshot::from_dataset`]: crate::ParticleSnapshot::from_dataset
#[derive(Debug)]
pub struct IoError {
    path: Option<PathBuf>,
    message: String,
    source: Option<Box<dyn Error + Send + Sync + 'static>>,
}

impl IoError {
    /// An error about the file at `path`.
    pub fn new(path: impl Into<PathBuf>, message: impl Into<String>) -> Self {
        Self {
            path: Some(path.into()),
            message: message.into(),
            source: None,
        }
    }

    /// An error about the file at `path`, caused by `source` (shown after the message).
    pub fn with_source(
        path: impl Into<PathBuf>,
        message: impl Into<String>,
        source: impl Into<Box<dyn Error + Send + Sync + 'static>>,
    ) -> Self {
        Self {
            path: Some(path.into()),
            message: message.into(),
            source: Some(source.into()),
        }
    }

    /// An error about data that is not (yet) tied to a file, e.g. a [`Dataset`] that
    /// does not follow a schema.
    ///
    /// [`Dataset`]: crate::Dataset
    pub fn in_memory(message: impl Into<String>) -> Self {
        Self {
            path: None,
            message: message.into(),
            source: None,
        }
    }

    /// Names `path` as the file this error is about, unless it already names one.
    #[must_use]
    pub fn with_path(mut self, path: impl Into<PathBuf>) -> Self {
        if self.path.is_none() {
            self.path = Some(path.into());
        }
        self
    }

    /// Replaces the path `from` by `to` (used to report a temporary file under the name
    /// of the file it stands for).
    pub(crate) fn rename_path(mut self, from: &Path, to: &Path) -> Self {
        if self.path.as_deref() == Some(from) {
            self.path = Some(to.to_path_buf());
        }
        self
    }

    /// The file this error is about, if any.
    pub fn path(&self) -> Option<&Path> {
        self.path.as_deref()
    }

    /// What went wrong, without the path and the underlying cause.
    pub fn message(&self) -> &str {
        &self.message
    }
}

impl fmt::Display for IoError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some(path) = &self.path {
            write!(f, "{}: ", path.display())?;
        }
        f.write_str(&self.message)?;
        if let Some(source) = &self.source {
            write!(f, ": {source}")?;
        }
        Ok(())
    }
}

impl Error for IoError {
    fn source(&self) -> Option<&(dyn Error + 'static)> {
        self.source
            .as_deref()
            .map(|source| source as &(dyn Error + 'static))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn display_names_path_message_and_cause() {
        let cause = std::io::Error::new(std::io::ErrorKind::PermissionDenied, "denied");
        let error = IoError::with_source("/runs/a/snap-0001.nc", "cannot create file", cause);
        assert_eq!(
            error.to_string(),
            "/runs/a/snap-0001.nc: cannot create file: denied"
        );
        assert!(error.source().is_some());
    }

    #[test]
    fn with_path_does_not_overwrite_a_path() {
        let error = IoError::in_memory("variable `x` is missing").with_path("a.nc");
        assert_eq!(error.path(), Some(Path::new("a.nc")));
        let error = error.with_path("b.nc");
        assert_eq!(error.to_string(), "a.nc: variable `x` is missing");
    }
}
