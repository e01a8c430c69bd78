//! The PNGs of `roche compare`: each solver in its own colour on shared axes.

use std::path::Path;

use plotters::prelude::*;
use roche_io::IoError;

use crate::compare::RingAgreement;
use crate::plots::{draw_legend, png};

/// The grid's colour in every comparison figure.
pub const GRID_COLOUR: RGBColor = RGBColor(20, 90, 190);
/// The SPH colour in every comparison figure.
pub const SPH_COLOUR: RGBColor = RGBColor(225, 95, 20);

/// `compare_ring.png`: left, Σ(r) at every snapshot — the analytic ring (black), the grid's
/// cells smoothed by h (blue lines) and the particles' profile (orange points); right, the L1
/// distances against time, every profile smoothed by h: each solver from the analytic ring,
/// and the two from each other.
pub fn ring(path: &Path, name: &str, ring: &RingAgreement) -> Result<(), IoError> {
    let centres = ring.sph.bins.centres();
    let edges = ring.sph.bins.edges();
    // The ring's reach at the end: where the particles' profile last exceeds 1e-3 of its peak.
    let reach = |from_end: bool| {
        let last = ring.sph.measured.last().map_or(&[][..], Vec::as_slice);
        let top = last.iter().fold(0.0f64, |m, &s| m.max(s));
        let mut inside = centres.iter().zip(last).filter(|(_, s)| **s > 1e-3 * top);
        let r = if from_end {
            inside.next_back()
        } else {
            inside.next()
        };
        r.map(|(&r, _)| r)
    };
    let (lo, hi) = match (reach(false), reach(true)) {
        (Some(a), Some(b)) if b > a => (a - 0.1 * (b - a), b + 0.1 * (b - a)),
        _ => (edges[0], *edges.last().unwrap_or(&1.0)),
    };
    let peak = ring
        .sph
        .measured
        .iter()
        .chain(&ring.grid_smoothed)
        .flatten()
        .fold(0.0f64, |m, &s| m.max(s))
        .max(1e-30);
    let times = &ring.sph.times;
    png(path, (1500, 650), |root| {
        let (left, right) = root.split_horizontally(900);
        let mut chart = ChartBuilder::on(&left)
            .caption(
                format!(
                    "{name}: Sigma(r), grid (lines) and SPH (points), both smoothed by h = {}",
                    ring.width
                ),
                ("sans-serif", 17),
            )
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(60)
            .build_cartesian_2d(lo..hi, 0.0..1.08 * peak)
            .map_err(|e| e.to_string())?;
        chart
            .configure_mesh()
            .x_desc("r")
            .y_desc("surface density")
            .label_style(("sans-serif", 15))
            .draw()
            .map_err(|e| e.to_string())?;
        for (k, &t) in times.iter().enumerate() {
            let analytic: Vec<(f64, f64)> = (0..=400)
                .map(|i| {
                    let r = lo + (hi - lo) * i as f64 / 400.0;
                    (r, ring.sph.analytic(r, ring.sph.nu_predicted, t))
                })
                .collect();
            let analytic = chart
                .draw_series(LineSeries::new(analytic, BLACK.stroke_width(1)))
                .map_err(|e| e.to_string())?;
            if k == 0 {
                analytic
                    .label("analytic, the scene's nu (smoothed by h)")
                    .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLACK));
            }
            let grid = chart
                .draw_series(LineSeries::new(
                    centres
                        .iter()
                        .copied()
                        .zip(ring.grid_smoothed[k].iter().copied()),
                    GRID_COLOUR.stroke_width(2),
                ))
                .map_err(|e| e.to_string())?;
            if k == 0 {
                grid.label("grid").legend(|(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], GRID_COLOUR.stroke_width(2))
                });
            }
            let particles = chart
                .draw_series(
                    centres
                        .iter()
                        .zip(&ring.sph.measured[k])
                        .map(|(&r, &s)| Circle::new((r, s), 3, SPH_COLOUR.filled())),
                )
                .map_err(|e| e.to_string())?;
            if k == 0 {
                particles
                    .label("SPH")
                    .legend(|(x, y)| Circle::new((x + 10, y), 3, SPH_COLOUR.filled()));
            }
        }
        draw_legend(&mut chart, SeriesLabelPosition::UpperRight)?;

        let curves: [(&str, &[f64], RGBColor); 3] = [
            ("grid vs analytic", &ring.l1_grid_analytic, GRID_COLOUR),
            (
                "SPH vs analytic",
                &ring.sph.position.l1_predicted,
                SPH_COLOUR,
            ),
            ("SPH vs grid", &ring.l1_between, BLACK),
        ];
        let top = curves
            .iter()
            .flat_map(|c| c.1.iter())
            .filter(|x| x.is_finite())
            .fold(0.0f64, |m, &x| m.max(x))
            .max(1e-6);
        let t_end = times.last().copied().unwrap_or(1.0).max(1e-30);
        let mut chart = ChartBuilder::on(&right)
            .caption("L1 distance / ring mass", ("sans-serif", 17))
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(70)
            .build_cartesian_2d(0.0..t_end, 0.0..1.1 * top)
            .map_err(|e| e.to_string())?;
        chart
            .configure_mesh()
            .x_desc("t")
            .y_desc("L1")
            .label_style(("sans-serif", 15))
            .draw()
            .map_err(|e| e.to_string())?;
        for (label, values, colour) in curves {
            let points: Vec<(f64, f64)> = times
                .iter()
                .copied()
                .zip(values.iter().copied())
                .filter(|p| p.1.is_finite())
                .collect();
            chart
                .draw_series(LineSeries::new(points.clone(), colour.stroke_width(2)))
                .map_err(|e| e.to_string())?
                .label(label)
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(2))
                });
            chart
                .draw_series(
                    points
                        .into_iter()
                        .map(|p| Circle::new(p, 4, colour.filled())),
                )
                .map_err(|e| e.to_string())?;
        }
        draw_legend(&mut chart, SeriesLabelPosition::UpperLeft)
    })
}
