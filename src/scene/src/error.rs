//! Errors in a scene: where, which key, what value, what would have been valid.

use std::fmt;

/// One thing wrong with a scene.
#[derive(Debug, Clone, PartialEq)]
pub struct SceneProblem {
    /// Dotted key, e.g. `sph.h`; empty for a problem with the whole document.
    pub key: String,
    /// The offending value as written (TOML syntax), or empty if there is none.
    pub value: String,
    /// What would have been accepted, e.g. `a number > 0`.
    pub valid: String,
    /// True when the key came from a `--set key=value` override rather than the file.
    pub from_command_line: bool,
}

/// A scene that could not be read or is not valid; lists every problem found.
#[derive(Debug, Clone, PartialEq)]
pub struct SceneError {
    /// The scene file (or other origin) the problems are in.
    pub file: String,
    /// Every problem found, in the order the keys are checked.
    pub problems: Vec<SceneProblem>,
}

impl SceneError {
    /// An error with a single problem.
    pub fn single(file: &str, key: &str, value: &str, valid: &str) -> Self {
        Self {
            file: file.to_owned(),
            problems: vec![SceneProblem {
                key: key.to_owned(),
                value: value.to_owned(),
                valid: valid.to_owned(),
                from_command_line: false,
            }],
        }
    }
}

impl fmt::Display for SceneProblem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let origin = if self.from_command_line {
            " (set on the command line)"
        } else {
            ""
        };
        match (self.key.is_empty(), self.value.is_empty()) {
            (true, _) => write!(f, "{}", self.valid),
            (false, true) => write!(f, "`{}`{origin}: {}", self.key, self.valid),
            (false, false) => write!(
                f,
                "`{}` = {}{origin} is not valid: {}",
                self.key, self.value, self.valid
            ),
        }
    }
}

impl fmt::Display for SceneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, p) in self.problems.iter().enumerate() {
            if i > 0 {
                writeln!(f)?;
            }
            write!(f, "{}: {p}", self.file)?;
        }
        Ok(())
    }
}

impl std::error::Error for SceneError {}
