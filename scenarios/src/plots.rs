//! PNG plots of a run, drawn with plotters and the bundled DejaVu Sans font (so a bare
//! machine needs no system font library). Every file is written atomically.

use std::path::Path;
use std::sync::Once;

use plotters::coord::CoordTranslate;
use plotters::prelude::*;
use plotters::style::{FontStyle, register_font};
use roche_io::{IoError, Series};
use roche_scene::Scene;

use crate::ring_analysis::{RingAnalysis, RingSnapshot};

static FONT: Once = Once::new();

/// Registers the bundled DejaVu Sans as "sans-serif", once per process.
pub(crate) fn ensure_font() {
    FONT.call_once(|| {
        // The font is compiled in; a failure here would be a corrupt build, and plotters
        // then draws without text rather than failing.
        let _ = register_font(
            "sans-serif",
            FontStyle::Normal,
            include_bytes!("../assets/DejaVuSans.ttf"),
        );
    });
}

/// Draws into a PNG at `path` (atomically); `draw` gets the root drawing area.
pub(crate) fn png(
    path: &Path,
    size: (u32, u32),
    draw: impl FnOnce(&DrawingArea<BitMapBackend<'_>, plotters::coord::Shift>) -> Result<(), String>,
) -> Result<(), IoError> {
    ensure_font();
    roche_io::write_atomic(path, |tmp| {
        let root = BitMapBackend::new(tmp, size).into_drawing_area();
        root.fill(&WHITE)
            .map_err(|e| IoError::new(tmp, e.to_string()))?;
        draw(&root).map_err(|e| IoError::new(tmp, format!("cannot draw the plot: {e}")))?;
        root.present()
            .map_err(|e| IoError::new(tmp, format!("cannot write the PNG: {e}")))
    })
}

/// The house legend on `chart`: a light box with a black border at `position`.
pub(crate) fn draw_legend<'a, DB, CT>(
    chart: &mut ChartContext<'a, DB, CT>,
    position: SeriesLabelPosition,
) -> Result<(), String>
where
    DB: DrawingBackend + 'a,
    CT: CoordTranslate,
{
    chart
        .configure_series_labels()
        .position(position)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 15))
        .draw()
        .map_err(|e| e.to_string())
}

/// The house ramp for curves: dark blue (first) to orange-red (last) of `n`.
pub(crate) fn colour(i: usize, n: usize) -> RGBColor {
    // A perceptually ordered ramp from dark blue to orange-red.
    let t = if n > 1 {
        i as f64 / (n - 1) as f64
    } else {
        0.0
    };
    let lerp = |a: f64, b: f64| (a + (b - a) * t).round() as u8;
    RGBColor(lerp(20.0, 230.0), lerp(60.0, 80.0), lerp(160.0, 30.0))
}

/// `ring.png`: the analytic Σ(r) with the scene's ν as lines and the measured profiles as points
/// at each snapshot, as in the seed's Figure 1.
pub fn ring_profiles(path: &Path, scene: &Scene, ring: &RingAnalysis) -> Result<(), IoError> {
    let centres = ring.bins.centres();
    let (lo, hi) = (
        ring.bins.edges()[0],
        *ring.bins.edges().last().unwrap_or(&1.0),
    );
    let peak = ring
        .measured
        .iter()
        .flatten()
        .fold(0.0f64, |m, &s| m.max(s))
        .max(1e-30);
    let n = ring.times.len();
    png(path, (1100, 750), |root| {
        let caption = format!(
            "{}: {} (points) vs analytic, nu = {:.3e} (lines); fitted nu/nu: {:.3} (Sigma(r)), {:.3} (guiding centres)",
            scene.name,
            ring.method,
            ring.nu_predicted,
            ring.nu_ratio(),
            ring.guiding_nu_ratio()
        );
        let mut chart = ChartBuilder::on(root)
            .caption(caption, ("sans-serif", 18))
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(60)
            .build_cartesian_2d(lo..hi, 0.0..1.08 * peak)
            .map_err(|e| e.to_string())?;
        chart
            .configure_mesh()
            .x_desc("r")
            .y_desc("surface density")
            .label_style(("sans-serif", 16))
            .draw()
            .map_err(|e| e.to_string())?;
        for k in 0..n {
            let c = colour(k, n);
            let t = ring.times[k];
            let line: Vec<(f64, f64)> = (0..=400)
                .map(|i| {
                    let r = lo + (hi - lo) * i as f64 / 400.0;
                    (r, ring.analytic(r, ring.nu_predicted, t))
                })
                .collect();
            chart
                .draw_series(LineSeries::new(line, c.stroke_width(2)))
                .map_err(|e| e.to_string())?
                .label(format!("t = {t:.2}  (tau = {:.4})", ring.tau[k]))
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2))
                });
            chart
                .draw_series(
                    centres
                        .iter()
                        .zip(&ring.measured[k])
                        .map(|(&r, &s)| Circle::new((r, s), 3, c.filled())),
                )
                .map_err(|e| e.to_string())?;
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font(("sans-serif", 15))
            .draw()
            .map_err(|e| e.to_string())
    })
}

/// `conservation.png`: relative angular-momentum change and the viscous dissipation rate.
pub fn conservation(path: &Path, series: &Series) -> Result<(), IoError> {
    let l0 = series.angular_momentum[0];
    // A run that starts empty (a stream filling a lobe) has L(0) = 0: scale by max |L|.
    let scale = if l0 != 0.0 {
        l0
    } else {
        series
            .angular_momentum
            .iter()
            .fold(0.0f64, |m, l| m.max(l.abs()))
            .max(f64::MIN_POSITIVE)
    };
    let drift: Vec<(f64, f64)> = series
        .time
        .iter()
        .zip(&series.angular_momentum)
        .map(|(&t, &l)| (t, (l - l0) / scale))
        .collect();
    let dissipation: Vec<(f64, f64)> = series
        .time
        .iter()
        .copied()
        .zip(series.dissipation_rate.iter().copied())
        .collect();
    let t_end = series.time.last().copied().unwrap_or(1.0).max(1e-30);
    png(path, (1100, 800), |root| {
        let panels = root.split_evenly((2, 1));
        let dmax = drift.iter().fold(1e-16f64, |m, p| m.max(p.1.abs()));
        let mut top = ChartBuilder::on(&panels[0])
            .caption(
                if l0 != 0.0 {
                    "Angular momentum: (L(t) - L(0)) / L(0)"
                } else {
                    "Angular momentum: (L(t) - L(0)) / max |L|"
                },
                ("sans-serif", 20),
            )
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(90)
            .build_cartesian_2d(0.0..t_end, -1.1 * dmax..1.1 * dmax)
            .map_err(|e| e.to_string())?;
        top.configure_mesh()
            .x_desc("t")
            .y_label_formatter(&|v| format!("{v:.1e}"))
            .label_style(("sans-serif", 15))
            .draw()
            .map_err(|e| e.to_string())?;
        top.draw_series(LineSeries::new(drift, BLUE.stroke_width(2)))
            .map_err(|e| e.to_string())?;
        let emax = dissipation.iter().fold(1e-300f64, |m, p| m.max(p.1));
        let mut bottom = ChartBuilder::on(&panels[1])
            .caption("Viscous dissipation rate  sum m du/dt", ("sans-serif", 20))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(90)
            .build_cartesian_2d(0.0..t_end, 0.0..1.1 * emax)
            .map_err(|e| e.to_string())?;
        bottom
            .configure_mesh()
            .x_desc("t")
            .y_label_formatter(&|v| format!("{v:.2e}"))
            .label_style(("sans-serif", 15))
            .draw()
            .map_err(|e| e.to_string())?;
        bottom
            .draw_series(LineSeries::new(dissipation, RED.stroke_width(2)))
            .map_err(|e| e.to_string())?;
        Ok(())
    })
}

/// `particles.png`: particle positions at the first and last snapshot.
pub fn particles(path: &Path, snaps: &[RingSnapshot]) -> Result<(), IoError> {
    let (Some(first), Some(last)) = (snaps.first(), snaps.last()) else {
        return Ok(());
    };
    let extent = [first, last]
        .iter()
        .flat_map(|s| s.x.iter().chain(&s.y))
        .fold(0.0f64, |m, v| m.max(v.abs()))
        .max(1e-30)
        * 1.05;
    png(path, (1400, 720), |root| {
        let panels = root.split_evenly((1, 2));
        for (panel, snap) in panels.iter().zip([first, last]) {
            let mut chart = ChartBuilder::on(panel)
                .caption(
                    format!("particles at t = {:.2}", snap.time),
                    ("sans-serif", 20),
                )
                .margin(12)
                .x_label_area_size(40)
                .y_label_area_size(50)
                .build_cartesian_2d(-extent..extent, -extent..extent)
                .map_err(|e| e.to_string())?;
            chart
                .configure_mesh()
                .x_desc("x")
                .y_desc("y")
                .label_style(("sans-serif", 15))
                .draw()
                .map_err(|e| e.to_string())?;
            chart
                .draw_series(
                    snap.x
                        .iter()
                        .zip(&snap.y)
                        .map(|(&x, &y)| Pixel::new((x, y), BLUE.mix(0.6))),
                )
                .map_err(|e| e.to_string())?;
        }
        Ok(())
    })
}
