//! Convergence studies: one scene in several variants (solver, order, test), each run at
//! several resolutions, with the error of each run and the measured order of convergence.
//!
//! The order is the least-squares slope `p` of `ln E = ln C − p ln N` over all resolutions
//! (`convergence_order`) and over the two finest (`convergence_order_finest`).

use std::path::Path;

use roche_io::{FigureValue, Summary};
use roche_scene::Scene;

use crate::Failure;
use crate::grid_plots::{self, ConvergenceSeries};
use crate::run::{RunOutcome, run_scene};

/// A convergence study.
pub struct Study {
    /// The variants compared.
    pub variants: Vec<Variant>,
    /// The resolutions each variant runs at.
    pub resolutions: Vec<Resolution>,
    /// The summary figure that is the error of one run (`l1_error`, `l1_change`, …).
    pub error_figure: &'static str,
    /// Title of the convergence plot.
    pub title: &'static str,
}

/// One variant: a scene and its overrides.
pub struct Variant {
    /// Prefix of this variant's figures, e.g. `osher.second`.
    pub label: String,
    /// The scene text.
    pub scene: &'static str,
    /// Overrides applied to it.
    pub overrides: Vec<String>,
}

/// One resolution: its cell count along the refined direction and the overrides that set it.
pub struct Resolution {
    /// Cells along the refined direction (the abscissa of the convergence plot).
    pub cells: usize,
    /// Overrides that set the resolution.
    pub overrides: Vec<String>,
}

/// The least-squares slope of `ln y` against `ln x`, negated: the order of convergence
/// (`NaN` where an error is not positive and finite).
pub fn convergence_order(x: &[f64], y: &[f64]) -> f64 {
    -roche_diagnostics::log_log_slope(x, y)
}

/// Runs every variant at every resolution under `dir/<label>/n<cells>`, and writes the
/// combined `dir/summary.json` and `dir/convergence.png`.
pub fn run_study(study: &Study, origin: &str, dir: &Path) -> Result<RunOutcome, Failure> {
    let mut summary = Summary::new();
    let mut curves: Vec<(String, Vec<f64>, Vec<f64>)> = Vec::new();
    for v in &study.variants {
        let (mut cells, mut errors, mut walls) = (Vec::new(), Vec::new(), Vec::new());
        for r in &study.resolutions {
            let mut set = v.overrides.clone();
            set.extend(r.overrides.iter().cloned());
            set.push(format!(
                "name=\"{}-n{}\"",
                v.label.replace('.', "-"),
                r.cells
            ));
            let scene =
                Scene::parse(v.scene, origin, &set).map_err(|e| Failure::User(e.to_string()))?;
            let run_dir = dir.join(&v.label).join(format!("n{}", r.cells));
            let outcome = run_scene(&scene, origin, &run_dir, false)?;
            let number = |name: &str| match outcome.summary.get(name).map(|f| &f.value) {
                Some(FigureValue::Number(x)) => *x,
                _ => f64::NAN,
            };
            cells.push(r.cells as f64);
            errors.push(number(study.error_figure));
            walls.push(number("wall_seconds"));
            eprintln!(
                "  {:<28} N = {:>5}: {} = {:.4e}",
                v.label,
                r.cells,
                study.error_figure,
                errors.last().copied().unwrap_or(f64::NAN)
            );
        }
        let k = cells.len();
        summary.push(
            format!("{}.cells", v.label),
            cells.clone(),
            "1",
            "cells along the refined direction",
        );
        summary.push(
            format!("{}.{}", v.label, study.error_figure),
            errors.clone(),
            "1",
            "the error at each resolution",
        );
        summary.push(
            format!("{}.convergence_order", v.label),
            convergence_order(&cells, &errors),
            "1",
            "least-squares order p of E ~ N^-p over all resolutions",
        );
        summary.push(
            format!("{}.convergence_order_finest", v.label),
            convergence_order(&cells[k - 2..], &errors[k - 2..]),
            "1",
            "order p between the two finest resolutions",
        );
        summary.push(
            format!("{}.wall_seconds", v.label),
            walls,
            "s",
            "run time at each resolution",
        );
        curves.push((v.label.clone(), cells, errors));
    }
    // What the second-order scheme gains over the first-order one at the finest resolution.
    for (label, _, errors) in &curves {
        let Some(stem) = label.strip_suffix(".second") else {
            continue;
        };
        let first = curves
            .iter()
            .find(|(l, _, _)| l.strip_suffix(".first") == Some(stem));
        if let (Some((_, _, first)), Some(second)) = (first, errors.last()) {
            summary.push(
                format!("{stem}.second_order_gain"),
                first.last().copied().unwrap_or(f64::NAN) / second,
                "1",
                "first-order error / second-order error at the finest resolution",
            );
        }
    }
    roche_io::write_summary(&dir.join("summary.json"), &summary)
        .map_err(|e| Failure::User(e.to_string()))?;
    let series: Vec<ConvergenceSeries<'_>> = curves
        .iter()
        .map(|(label, cells, errors)| ConvergenceSeries {
            label,
            cells,
            l1_error: errors,
        })
        .collect();
    grid_plots::convergence(&dir.join("convergence.png"), study.title, &series)
        .map_err(|e| Failure::User(e.to_string()))?;
    Ok(RunOutcome {
        dir: dir.to_path_buf(),
        summary,
        binary: None,
        superhump: None,
        ring: None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn order_of_an_exact_power_law() {
        let n = [100.0, 200.0, 400.0, 800.0];
        let e: Vec<f64> = n.iter().map(|x: &f64| 3.0 * x.powf(-1.5)).collect();
        assert!((convergence_order(&n, &e) - 1.5).abs() < 1e-12);
    }
}
