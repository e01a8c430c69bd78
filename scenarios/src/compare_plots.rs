//! The PNGs of `roche compare`: each solver in its own colour on shared axes.

use std::path::Path;

use plotters::prelude::*;
use roche_diagnostics::{BinaryDiskFigures, SuperhumpFigures};
use roche_io::{IoError, Series};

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
                    (r, ring.sph.analytic(r, ring.grid_nu, t))
                })
                .collect();
            let analytic = chart
                .draw_series(LineSeries::new(analytic, BLACK.stroke_width(1)))
                .map_err(|e| e.to_string())?;
            if k == 0 {
                analytic
                    .label(format!(
                        "analytic, nu = {:.3e} (smoothed by h)",
                        ring.grid_nu
                    ))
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
            ("SPH vs analytic", &ring.l1_sph_analytic, SPH_COLOUR),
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

/// One curve of a comparison panel.
pub struct Curve {
    /// Its legend entry.
    pub label: String,
    /// The solver's colour.
    pub colour: RGBColor,
    /// Dashed (the second quantity of a panel) or solid.
    pub dashed: bool,
    /// Its points (non-finite ones, and non-positive ones on a log axis, are left out).
    pub points: Vec<(f64, f64)>,
}

/// One panel: `curves` on shared axes, y logarithmic where `log_y` (drawn as log10 y with
/// powers of ten on the axis).
pub struct Panel {
    /// Its caption.
    pub caption: String,
    /// The x axis's label.
    pub x_desc: &'static str,
    /// The y axis's label.
    pub y_desc: &'static str,
    /// Whether y is logarithmic.
    pub log_y: bool,
    /// The lowest y shown (points below are drawn at it), where one is set.
    pub y_floor: Option<f64>,
    /// Where the legend goes.
    pub legend: SeriesLabelPosition,
    /// Its curves.
    pub curves: Vec<Curve>,
}

/// Draws `panels` in a grid of `columns` into the PNG at `path`, under `title`.
pub fn panels(path: &Path, title: &str, columns: usize, panels: &[Panel]) -> Result<(), IoError> {
    let rows = panels.len().div_ceil(columns.max(1));
    png(
        path,
        (760 * columns as u32, 420 * rows as u32 + 40),
        |root| {
            let root = root
                .titled(title, ("sans-serif", 22))
                .map_err(|e| e.to_string())?;
            let areas = root.split_evenly((rows, columns));
            for (panel, area) in panels.iter().zip(&areas) {
                draw_panel(area, panel)?;
            }
            Ok(())
        },
    )
}

fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    panel: &Panel,
) -> Result<(), String> {
    let y = |v: f64| if panel.log_y { v.log10() } else { v };
    let curves: Vec<(&Curve, Vec<(f64, f64)>)> = panel
        .curves
        .iter()
        .map(|c| {
            let points = c
                .points
                .iter()
                .filter(|p| p.0.is_finite() && p.1.is_finite())
                .map(|&(x, v)| (x, panel.y_floor.map_or(v, |f| v.max(f))))
                .filter(|p| !panel.log_y || p.1 > 0.0)
                .map(|(x, v)| (x, y(v)))
                .collect();
            (c, points)
        })
        .filter(|(_, p): &(&Curve, Vec<(f64, f64)>)| !p.is_empty())
        .collect();
    let all = || curves.iter().flat_map(|(_, p)| p.iter());
    let (x_lo, x_hi) = all().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
        (a.min(p.0), b.max(p.0))
    });
    let (y_lo, y_hi) = all().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
        (a.min(p.1), b.max(p.1))
    });
    if x_lo.partial_cmp(&x_hi) != Some(std::cmp::Ordering::Less) {
        return area
            .draw(&Text::new(
                format!("{}: not measured", panel.caption),
                (20, 20),
                ("sans-serif", 16),
            ))
            .map_err(|e| e.to_string());
    }
    let pad = 0.05 * (y_hi - y_lo).max(if panel.log_y { 0.5 } else { 1e-12 });
    let mut chart = ChartBuilder::on(area)
        .caption(&panel.caption, ("sans-serif", 17))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(75)
        .build_cartesian_2d(x_lo..x_hi, (y_lo - pad)..(y_hi + pad))
        .map_err(|e| e.to_string())?;
    let log_y = panel.log_y;
    chart
        .configure_mesh()
        .x_desc(panel.x_desc)
        .y_desc(panel.y_desc)
        .y_label_formatter(&|v: &f64| {
            if log_y {
                format!("{:.1e}", 10f64.powf(*v))
            } else {
                format!("{v:.3}")
            }
        })
        .label_style(("sans-serif", 14))
        .draw()
        .map_err(|e| e.to_string())?;
    for (curve, points) in curves {
        let colour = curve.colour;
        let dashed = curve.dashed;
        let legend = move |(x, y): (i32, i32)| -> DynElement<'static, DB, (i32, i32)> {
            if dashed {
                PathElement::new(vec![(x, y), (x + 8, y)], colour.stroke_width(2)).into_dyn()
            } else {
                PathElement::new(vec![(x, y), (x + 24, y)], colour.stroke_width(2)).into_dyn()
            }
        };
        if dashed {
            chart
                .draw_series(DashedLineSeries::new(points, 8, 5, colour.stroke_width(2)))
                .map_err(|e| e.to_string())?
                .label(&curve.label)
                .legend(legend);
        } else {
            chart
                .draw_series(LineSeries::new(points, colour.stroke_width(2)))
                .map_err(|e| e.to_string())?
                .label(&curve.label)
                .legend(legend);
        }
    }
    draw_legend(&mut chart, panel.legend.clone())
}

/// One solver's binary-disk figures, as the comparison draws them.
pub struct BinaryRun<'a> {
    /// `"grid"` or `"SPH"`.
    pub label: &'static str,
    /// Its colour.
    pub colour: RGBColor,
    /// The window-averaged binary-disk figures.
    pub disk: Option<&'a BinaryDiskFigures>,
    /// The superhump measurement.
    pub superhump: Option<&'a SuperhumpFigures>,
    /// The run's time series (time, mass on the mesh or in the particles).
    pub series: Option<&'a Series>,
}

/// `compare_binary.png`: the two solvers' binary-disk figures on shared axes — e(t) (free
/// mode and total), the free mode's longitude of periastron, the mass fraction beyond r₃₁ and
/// the disk mass against time; the window-averaged A₂(r) and A₃(r), α_M(r) and α_R(r).
pub fn binary(path: &Path, name: &str, runs: &[BinaryRun<'_>; 2]) -> Result<(), IoError> {
    let time_curves = |pick: &dyn Fn(&SuperhumpFigures) -> Vec<(f64, f64)>, what: &str, dashed| {
        runs.iter()
            .filter_map(|r| {
                r.superhump.map(|s| Curve {
                    label: format!("{} {what}", r.label),
                    colour: r.colour,
                    dashed,
                    points: pick(s),
                })
            })
            .collect::<Vec<_>>()
    };
    let zip = |t: &[f64], v: &[f64]| t.iter().copied().zip(v.iter().copied()).collect();
    let mut eccentricity = time_curves(&|s| zip(&s.times, &s.free_eccentricity), "free e", false);
    eccentricity.extend(time_curves(&|s| zip(&s.times, &s.eccentricity), "e", true));
    let longitude = time_curves(
        &|s| zip(&s.times, &s.free_longitude),
        "free-mode periastron",
        false,
    );
    let beyond = time_curves(
        &|s| {
            s.times
                .iter()
                .zip(&s.resonance)
                .map(|(&t, r)| (t, r.mass_fraction_beyond))
                .collect()
        },
        "mass fraction beyond r31",
        false,
    );
    let mass = runs
        .iter()
        .filter_map(|r| {
            let s = r.series?;
            let m0 = s.mass.iter().copied().find(|&m| m > 0.0)?;
            Some(Curve {
                label: format!("{} mass / first nonzero", r.label),
                colour: r.colour,
                dashed: false,
                points: s
                    .time
                    .iter()
                    .zip(&s.mass)
                    .map(|(&t, &m)| (t, m / m0))
                    .collect(),
            })
        })
        .collect();
    let profile_curves =
        |pick: &dyn Fn(&BinaryDiskFigures) -> Option<&[f64]>, what: &str, dashed| {
            runs.iter()
                .filter_map(|r| {
                    let d = r.disk?;
                    Some(Curve {
                        label: format!("{} {what}", r.label),
                        colour: r.colour,
                        dashed,
                        points: zip(&d.radius, pick(d)?),
                    })
                })
                .collect::<Vec<_>>()
        };
    let mut modes = profile_curves(
        &|d| d.mode_amplitude.get(2).map(Vec::as_slice),
        "A_2",
        false,
    );
    modes.extend(profile_curves(
        &|d| d.mode_amplitude.get(3).map(Vec::as_slice),
        "A_3",
        true,
    ));
    let mut alpha = profile_curves(&|d| Some(&d.alpha.alpha_mass_flux), "alpha_M", false);
    alpha.extend(profile_curves(
        &|d| Some(&d.alpha.alpha_reynolds),
        "alpha_R",
        true,
    ));
    // α is the measurement's over its annulus; beyond, where Σ falls to the floor, it diverges.
    let annulus = runs
        .iter()
        .filter_map(|r| r.disk.map(|d| d.annulus))
        .fold([f64::INFINITY, f64::NEG_INFINITY], |[a, b], [c, d]| {
            [a.min(c), b.max(d)]
        });
    for curve in &mut alpha {
        curve
            .points
            .retain(|p| (annulus[0]..=annulus[1]).contains(&p.0));
    }
    let t_desc = "t (one orbit = 2 pi)";
    panels(
        path,
        &format!("{name}: grid (blue) and SPH (orange)"),
        2,
        &[
            Panel {
                caption: "eccentricity: free mode (solid), whole disk (dashed)".into(),
                x_desc: t_desc,
                y_desc: "e",
                log_y: true,
                y_floor: Some(1e-4),
                legend: SeriesLabelPosition::LowerRight,
                curves: eccentricity,
            },
            Panel {
                caption: "free mode's longitude of periastron (inertial, unwrapped)".into(),
                x_desc: t_desc,
                y_desc: "radians",
                log_y: false,
                y_floor: None,
                legend: SeriesLabelPosition::UpperRight,
                curves: longitude,
            },
            Panel {
                caption: "mass fraction beyond r31".into(),
                x_desc: t_desc,
                y_desc: "fraction",
                log_y: false,
                y_floor: None,
                legend: SeriesLabelPosition::UpperRight,
                curves: beyond,
            },
            Panel {
                caption: "disk mass".into(),
                x_desc: t_desc,
                y_desc: "M / M(first)",
                log_y: false,
                y_floor: None,
                legend: SeriesLabelPosition::UpperRight,
                curves: mass,
            },
            Panel {
                caption: "window-averaged A_2(r) (solid), A_3(r) (dashed)".into(),
                x_desc: "r",
                y_desc: "A_m",
                log_y: true,
                y_floor: Some(1e-4),
                legend: SeriesLabelPosition::LowerRight,
                curves: modes,
            },
            Panel {
                caption:
                    "window-averaged alpha_M(r) (solid), alpha_R(r) (dashed), over the annulus"
                        .into(),
                x_desc: "r",
                y_desc: "alpha",
                log_y: false,
                y_floor: None,
                legend: SeriesLabelPosition::UpperRight,
                curves: alpha,
            },
        ],
    )
}
