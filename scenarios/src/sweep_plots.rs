//! PNG plots of a sweep (`roche sweep`), drawn like `plots.rs` (plotters, the bundled font,
//! every file written atomically):
//!
//! - `sweep.png`: wall-clock seconds per variant against the value of a single numeric
//!   `--vary` (what a user waits for each setting);
//! - `pitch_vs_mach.png`: the measured spiral pitch angle against the disk Mach number, with
//!   the linear WKB line i = atan(2 / (√3 M)) for m = 2;
//! - `alpha_vs_mach.png`: the three α measurements against M, log–log, all Shakura–Sunyaev
//!   normalised, with the Hennebelle, Lesur & Fromang (2016, A&A 590, A22) scaling 2.7 M⁻³
//!   (order of magnitude only: their normalisation is not checked here).

use std::path::Path;

use plotters::coord::Shift;
use plotters::coord::ranged1d::{AsRangedCoord, ValueFormatter};
use plotters::prelude::*;
use roche_io::IoError;

use crate::plots::{colour, draw_legend, png};
use crate::spruit::{ALPHA_SCALING_PREFACTOR, ALPHA_SCALING_SLOPE, wkb_pitch_degrees};

type Area<'a> = DrawingArea<BitMapBackend<'a>, Shift>;

/// A tick label: plain for moderate magnitudes, `1.5e-4` style otherwise.
fn tick(v: f64) -> String {
    let a = v.abs();
    if a == 0.0 {
        "0".into()
    } else if !(1e-3..1e5).contains(&a) {
        let s = format!("{v:.1e}");
        match s.split_once('e') {
            Some((m, e)) => format!("{}e{e}", m.trim_end_matches('0').trim_end_matches('.')),
            None => s,
        }
    } else {
        let s = format!("{v:.4}");
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    }
}

/// `n` points spaced evenly in ln x over `[lo, hi]` (both positive).
fn log_spaced(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    (0..=n)
        .map(|i| lo * (hi / lo).powf(i as f64 / n as f64))
        .collect()
}

/// Ticks for a log axis over `[lo, hi]` (both positive): 1, 2, 5 × 10^k, or more mantissas
/// when the range is short.
fn log_ticks(lo: f64, hi: f64) -> Vec<f64> {
    let in_range = |mantissas: &[f64]| -> Vec<f64> {
        let (k_lo, k_hi) = (lo.log10().floor() as i32, hi.log10().ceil() as i32);
        (k_lo..=k_hi)
            .flat_map(|k| mantissas.iter().map(move |m| m * 10f64.powi(k)))
            .filter(|v| (lo..=hi).contains(v))
            .collect()
    };
    let ticks = in_range(&[1.0, 2.0, 5.0]);
    if ticks.len() >= 4 {
        ticks
    } else {
        in_range(&[1.0, 1.5, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0])
    }
}

/// At most 12 of the distinct values `xs`, in order: tick positions at the values used.
fn value_ticks(xs: impl Iterator<Item = f64>) -> Vec<f64> {
    let mut ticks: Vec<f64> = xs.collect();
    ticks.sort_unstable_by(f64::total_cmp);
    ticks.dedup_by(|a, b| (*a - *b).abs() <= 1e-9 * b.abs());
    let keep = ticks.len().div_ceil(12).max(1);
    ticks.into_iter().step_by(keep).collect()
}

/// `sweep.png`: wall seconds against the varied value `key` (log x when the values are
/// positive and span a factor of ten or more).
pub fn wall_time(path: &Path, key: &str, points: &[(f64, f64)]) -> Result<(), IoError> {
    let bad = |m: &str| IoError::new(path, m.to_string());
    let finite: Vec<(f64, f64)> = points
        .iter()
        .copied()
        .filter(|(x, t)| x.is_finite() && t.is_finite())
        .collect();
    if finite.is_empty() {
        return Err(bad("no finite (value, wall seconds) point to plot"));
    }
    let (x_lo, x_hi) = finite
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
            (lo.min(p.0), hi.max(p.0))
        });
    let t_hi = finite.iter().fold(0.0f64, |m, p| m.max(p.1)).max(1e-6) * 1.12;
    let mut sorted = finite;
    sorted.sort_by(|a, b| a.0.total_cmp(&b.0));
    let title = format!("Wall-clock time per variant against {key}");
    png(path, (950, 650), |root| {
        if x_lo > 0.0 && x_hi >= 10.0 * x_lo {
            wall_chart(
                root,
                (x_lo / 1.25..x_hi * 1.25)
                    .log_scale()
                    .with_key_points(value_ticks(sorted.iter().map(|p| p.0))),
                t_hi,
                &title,
                key,
                &sorted,
            )
        } else {
            let pad = if x_hi > x_lo {
                0.06 * (x_hi - x_lo)
            } else {
                (0.05 * x_lo.abs()).max(1e-12)
            };
            wall_chart(root, x_lo - pad..x_hi + pad, t_hi, &title, key, &sorted)
        }
    })
}

fn wall_chart<X>(
    root: &Area<'_>,
    x: X,
    t_hi: f64,
    title: &str,
    key: &str,
    points: &[(f64, f64)],
) -> Result<(), String>
where
    X: AsRangedCoord<Value = f64>,
    X::CoordDescType: ValueFormatter<f64>,
{
    let mut chart = ChartBuilder::on(root)
        .caption(title, ("sans-serif", 22))
        .margin(15)
        .x_label_area_size(50)
        .y_label_area_size(80)
        .build_cartesian_2d(x, 0.0..t_hi)
        .map_err(|e| e.to_string())?;
    chart
        .configure_mesh()
        .x_desc(key)
        .y_desc("wall-clock seconds")
        .x_label_formatter(&|v| tick(*v))
        .y_label_formatter(&|v| tick(*v))
        .label_style(("sans-serif", 16))
        .axis_desc_style(("sans-serif", 18))
        .draw()
        .map_err(|e| e.to_string())?;
    let c = colour(0, 1);
    chart
        .draw_series(LineSeries::new(points.iter().copied(), c.stroke_width(2)))
        .map_err(|e| e.to_string())?;
    chart
        .draw_series(points.iter().map(|&p| Circle::new(p, 5, c.filled())))
        .map_err(|e| e.to_string())?;
    Ok(())
}

/// The plotted M range: 0.8 × the smallest to 1.25 × the largest.
fn mach_range(ms: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    let (lo, hi) = ms
        .filter(|m| m.is_finite() && *m > 0.0)
        .fold((f64::INFINITY, 0.0f64), |(lo, hi), m| {
            (lo.min(m), hi.max(m))
        });
    (hi > 0.0).then_some((0.8 * lo, 1.25 * hi))
}

/// `pitch_vs_mach.png`: measured pitch angles (points) and the WKB line, log M axis.
pub fn pitch_vs_mach(path: &Path, points: &[(f64, f64)]) -> Result<(), IoError> {
    let points: Vec<(f64, f64)> = points
        .iter()
        .copied()
        .filter(|(m, p)| m.is_finite() && *m > 0.0 && p.is_finite())
        .collect();
    let Some((m_lo, m_hi)) = mach_range(points.iter().map(|p| p.0)) else {
        return Err(IoError::new(
            path,
            "no (Mach number, pitch angle) point to plot",
        ));
    };
    let wkb: Vec<(f64, f64)> = log_spaced(m_lo, m_hi, 200)
        .into_iter()
        .map(|m| (m, wkb_pitch_degrees(m)))
        .collect();
    let p_hi = points
        .iter()
        .chain(&wkb)
        .fold(0.0f64, |a, p| a.max(p.1))
        .max(1e-3)
        * 1.1;
    let p_lo = points.iter().fold(0.0f64, |a, p| a.min(p.1)) * 1.1;
    png(path, (950, 700), |root| {
        let mut chart = ChartBuilder::on(root)
            .caption(
                "Spiral pitch angle against disk Mach number",
                ("sans-serif", 22),
            )
            .margin(15)
            .x_label_area_size(50)
            .y_label_area_size(70)
            .build_cartesian_2d(
                (m_lo..m_hi)
                    .log_scale()
                    .with_key_points(log_ticks(m_lo, m_hi)),
                p_lo..p_hi,
            )
            .map_err(|e| e.to_string())?;
        chart
            .configure_mesh()
            .x_desc("Mach number M = v_K / c")
            .y_desc("pitch angle (degrees)")
            .x_label_formatter(&|v| tick(*v))
            .y_label_formatter(&|v| tick(*v))
            .label_style(("sans-serif", 16))
            .axis_desc_style(("sans-serif", 18))
            .draw()
            .map_err(|e| e.to_string())?;
        let grey = RGBColor(110, 110, 110);
        chart
            .draw_series(LineSeries::new(wkb, grey.stroke_width(2)))
            .map_err(|e| e.to_string())?
            .label("WKB, m = 2: tan i = 2 / (sqrt(3) M)")
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 24, y)], grey.stroke_width(2))
            });
        let c = colour(0, 1);
        chart
            .draw_series(points.iter().map(|&p| Circle::new(p, 5, c.filled())))
            .map_err(|e| e.to_string())?
            .label("measured (pitch_angle_degrees)")
            .legend(move |(x, y)| Circle::new((x + 12, y), 5, c.filled()));
        draw_legend(&mut chart, SeriesLabelPosition::UpperRight)
    })
}

/// `alpha_vs_mach.png`: each named α series (positive values only) against M, log–log, each
/// its own colour and marker, with the 2.7 M⁻³ scaling as a dashed line.
pub fn alpha_vs_mach(path: &Path, series: &[(&str, Vec<(f64, f64)>)]) -> Result<(), IoError> {
    let usable = |&(m, a): &(f64, f64)| m.is_finite() && m > 0.0 && a.is_finite() && a > 0.0;
    let series: Vec<(&str, Vec<(f64, f64)>)> = series
        .iter()
        .map(|(name, pts)| (*name, pts.iter().copied().filter(usable).collect()))
        .collect();
    let Some((m_lo, m_hi)) = mach_range(series.iter().flat_map(|s| s.1.iter().map(|p| p.0))) else {
        return Err(IoError::new(
            path,
            "no positive (Mach number, alpha) point to plot",
        ));
    };
    let reference: Vec<(f64, f64)> = log_spaced(m_lo, m_hi, 100)
        .into_iter()
        .map(|m| (m, ALPHA_SCALING_PREFACTOR * m.powf(ALPHA_SCALING_SLOPE)))
        .collect();
    let (a_lo, a_hi) = series
        .iter()
        .flat_map(|s| s.1.iter())
        .chain(&reference)
        .fold((f64::INFINITY, 0.0f64), |(lo, hi), p| {
            (lo.min(p.1), hi.max(p.1))
        });
    let (a_lo, a_hi) = (a_lo / 2.0, a_hi * 2.0);
    let n = series.len();
    png(path, (950, 750), |root| {
        let mut chart = ChartBuilder::on(root)
            .caption(
                "Angular-momentum transport against disk Mach number (Shakura-Sunyaev alpha)",
                ("sans-serif", 22),
            )
            .margin(15)
            .x_label_area_size(50)
            .y_label_area_size(80)
            .build_cartesian_2d(
                (m_lo..m_hi)
                    .log_scale()
                    .with_key_points(log_ticks(m_lo, m_hi)),
                (a_lo..a_hi).log_scale(),
            )
            .map_err(|e| e.to_string())?;
        chart
            .configure_mesh()
            .x_desc("Mach number M = v_K / c")
            .y_desc("alpha (Shakura-Sunyaev: nu = alpha c^2 / Omega_K)")
            .x_label_formatter(&|v| tick(*v))
            .y_label_formatter(&|v| format!("{v:.0e}"))
            .label_style(("sans-serif", 16))
            .axis_desc_style(("sans-serif", 18))
            .draw()
            .map_err(|e| e.to_string())?;
        let grey = RGBColor(110, 110, 110);
        chart
            .draw_series(DashedLineSeries::new(
                reference,
                10,
                6,
                grey.stroke_width(2),
            ))
            .map_err(|e| e.to_string())?
            .label("2.7 M^-3 (Hennebelle et al. 2016, order of magnitude)")
            .legend(move |(x, y)| {
                plotters::element::DashedPathElement::new(
                    vec![(x, y), (x + 24, y)],
                    10,
                    6,
                    grey.stroke_width(2),
                )
            });
        for (i, (name, pts)) in series.iter().enumerate() {
            if pts.is_empty() {
                continue;
            }
            let c = colour(i, n);
            let style = c.filled();
            let label = (*name).to_owned();
            let mut sorted = pts.clone();
            sorted.sort_by(|a, b| a.0.total_cmp(&b.0));
            chart
                .draw_series(LineSeries::new(sorted, c.mix(0.5).stroke_width(1)))
                .map_err(|e| e.to_string())?;
            match i % 3 {
                0 => chart
                    .draw_series(pts.iter().map(|&p| Circle::new(p, 5, style)))
                    .map_err(|e| e.to_string())?
                    .label(label)
                    .legend(move |(x, y)| Circle::new((x + 12, y), 5, style)),
                1 => chart
                    .draw_series(pts.iter().map(|&p| TriangleMarker::new(p, 7, style)))
                    .map_err(|e| e.to_string())?
                    .label(label)
                    .legend(move |(x, y)| TriangleMarker::new((x + 12, y), 7, style)),
                _ => chart
                    .draw_series(pts.iter().map(|&p| Cross::new(p, 6, c.stroke_width(2))))
                    .map_err(|e| e.to_string())?
                    .label(label)
                    .legend(move |(x, y)| Cross::new((x + 12, y), 6, c.stroke_width(2))),
            };
        }
        draw_legend(&mut chart, SeriesLabelPosition::UpperRight)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn is_png(path: &Path) -> bool {
        let bytes = std::fs::read(path).unwrap();
        bytes.len() > 1000 && bytes.starts_with(b"\x89PNG\r\n\x1a\n")
    }

    #[test]
    fn log_ticks_are_round_numbers_in_range() {
        assert_eq!(log_ticks(4.0, 50.0), [5.0, 10.0, 20.0, 50.0]);
        assert_eq!(log_ticks(8.0, 25.0), [8.0, 10.0, 15.0, 20.0]);
        assert_eq!(
            value_ticks([3.0, 1.0, 3.0, 2.0].into_iter()),
            [1.0, 2.0, 3.0]
        );
    }

    #[test]
    fn sweep_plots_are_drawn() {
        let dir = tempfile::tempdir().unwrap();
        let wall = dir.path().join("sweep.png");
        wall_time(
            &wall,
            "grid.mesh.n_x",
            &[(50.0, 0.1), (100.0, 0.3), (800.0, 4.0)],
        )
        .unwrap();
        assert!(is_png(&wall));
        let lin = dir.path().join("lin.png");
        wall_time(&lin, "grid.courant", &[(0.3, 0.2), (0.4, 0.15)]).unwrap();
        assert!(is_png(&lin));

        let mach = [5.0, 10.0, 20.0, 40.0];
        let pitch: Vec<(f64, f64)> = mach
            .iter()
            .map(|&m| (m, 1.1 * wkb_pitch_degrees(m)))
            .collect();
        let p = dir.path().join("pitch_vs_mach.png");
        pitch_vs_mach(&p, &pitch).unwrap();
        assert!(is_png(&p));

        let law =
            |k: f64| -> Vec<(f64, f64)> { mach.iter().map(|&m| (m, k * m.powi(-3))).collect() };
        let mut flux = law(3.0);
        flux[1].1 = -1.0; // not positive: left out
        let a = dir.path().join("alpha_vs_mach.png");
        alpha_vs_mach(
            &a,
            &[
                ("alpha_reynolds", law(2.0)),
                ("alpha_mass_flux", flux),
                ("alpha_angular_momentum", Vec::new()),
            ],
        )
        .unwrap();
        assert!(is_png(&a));
        assert!(
            alpha_vs_mach(
                &dir.path().join("none.png"),
                &[("alpha_reynolds", vec![(5.0, 0.0)])]
            )
            .is_err()
        );
    }
}
