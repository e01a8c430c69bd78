//! Errors: a scene the grid solver cannot set up, and numerical failure during a run.

use std::fmt;

/// The scene is valid but the grid solver cannot build an initial state from it.
#[derive(Debug, Clone, PartialEq)]
pub struct SetupError {
    /// What is wrong, naming the scene keys involved.
    pub message: String,
}

impl fmt::Display for SetupError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for SetupError {}

/// A run that stopped because its numbers went bad: where and when.
#[derive(Debug, Clone, PartialEq)]
pub struct NumericalFailure {
    /// Simulation time at the start of the failed step.
    pub time: f64,
    /// Index of the failed step.
    pub step: u64,
    /// What went wrong.
    pub what: String,
    /// The cell where it was detected: interior indices `(i1, i2)` and the centre `(x, y)`.
    pub cell: Option<((usize, usize), (f64, f64))>,
}

impl fmt::Display for NumericalFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "numerical failure at t = {:.6e} (step {}): {}",
            self.time, self.step, self.what
        )?;
        if let Some(((i1, i2), (x, y))) = self.cell {
            write!(
                f,
                " in cell ({i1}, {i2}) at (x, y) = ({x:.6e}, {y:.6e}), r = {:.6e}",
                x.hypot(y)
            )?;
        }
        Ok(())
    }
}

impl std::error::Error for NumericalFailure {}
