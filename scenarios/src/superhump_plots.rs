//! `superhump.png` of a binary run: the disk's eccentricity `e(t)` and its free part `e_free(t)`
//! with the tide's forced vector removed (log scale, with the noise floor, the growth phase
//! and its fitted exponential), the longitude of periastron `ϖ(t)` of both (with the
//! precession fitted to the free vector's over the saturated phase), the disk at the resonance
//! (the m = 3 amplitude at `r₃₁` with its noise floor, and the mass fraction beyond `r₃₁`) where
//! the solver gives it, and the light curve's amplitude
//! spectrum over the saturated phase against `f / f_orb`, with the orbital frequency, the
//! superhump frequency the precession implies and the line found marked.

use std::f64::consts::TAU;
use std::path::Path;

use plotters::prelude::*;
use roche_diagnostics::SuperhumpFigures;
use roche_io::IoError;

use crate::plots::{colour, draw_legend, png};

/// Draws `s` into `path` under `title`.
pub(crate) fn superhump(path: &Path, title: &str, s: &SuperhumpFigures) -> Result<(), IoError> {
    let n = s.times.len();
    if n < 2 {
        return Err(IoError::new(
            path,
            "a superhump plot needs two samples or more",
        ));
    }
    let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
    if !(finite(&s.times) && finite(&s.eccentricity) && finite(&s.longitude) && s.floor > 0.0) {
        return Err(IoError::new(
            path,
            "a superhump plot needs finite samples and floor",
        ));
    }
    let (t_lo, t_hi) = (s.times[0], s.times[n - 1]);
    // The free part exists away from the record's ends only (NaN there).
    let free: Vec<(f64, f64)> = s
        .times
        .iter()
        .copied()
        .zip(s.free_eccentricity.iter().copied())
        .filter(|p| p.1.is_finite())
        .collect();
    let free_turns: Vec<(f64, f64)> = s
        .times
        .iter()
        .copied()
        .zip(s.free_longitude.iter().map(|v| v / TAU))
        .filter(|p| p.1.is_finite())
        .collect();
    let positive = s.eccentricity.iter().copied().filter(|&e| e > 0.0);
    let e_hi = positive.clone().fold(s.floor, f64::max) * 2.0;
    let e_lo = positive
        .fold(e_hi, f64::min)
        .max(e_hi * 1e-4)
        .min(0.5 * s.floor);
    let resonance = !s.resonance.is_empty();
    let rows = if resonance { 4 } else { 3 };
    png(path, (1100, 400 * rows as u32), |root| {
        let root = root
            .titled(title, ("sans-serif", 22))
            .map_err(|e| e.to_string())?;
        let panels = root.split_evenly((rows, 1));
        let blue = colour(0, 3);
        let green = colour(1, 3);
        let red = colour(2, 3);

        let mut top = ChartBuilder::on(&panels[0])
            .caption("disk eccentricity e(t)", ("sans-serif", 18))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(80)
            .build_cartesian_2d(t_lo..t_hi, (e_lo..e_hi).log_scale())
            .map_err(|e| e.to_string())?;
        top.configure_mesh()
            .x_desc("t (one orbit = 2 pi)")
            .y_label_formatter(&|v| format!("{v:.0e}"))
            .label_style(("sans-serif", 14))
            .draw()
            .map_err(|e| e.to_string())?;
        if let Some(g) = &s.growth {
            let [t0, t1] = g.window;
            top.draw_series(std::iter::once(Rectangle::new(
                [(t0, e_lo), (t1, e_hi)],
                blue.mix(0.12).filled(),
            )))
            .map_err(|e| e.to_string())?;
            let i1 = free.partition_point(|&(t, _)| t < t1).min(free.len() - 1);
            let (t_1, e1) = free[i1];
            let fit = (0..=40).map(|k| {
                let t = t0 + (t1 - t0) * k as f64 / 40.0;
                (t, e1 * (g.rate * (t - t_1)).exp())
            });
            top.draw_series(LineSeries::new(fit, red.stroke_width(2)))
                .map_err(|e| e.to_string())?
                .label(format!(
                    "growth {:.3} per orbit over {:.1} e-folds",
                    g.rate * TAU,
                    g.e_folds
                ))
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], red));
        }
        top.draw_series(LineSeries::new(
            s.times
                .iter()
                .copied()
                .zip(s.eccentricity.iter().map(|&e| e.max(e_lo))),
            blue.stroke_width(2),
        ))
        .map_err(|e| e.to_string())?
        .label("e (forced and free)")
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], blue));
        top.draw_series(LineSeries::new(
            free.iter().map(|&(t, e)| (t, e.max(e_lo))),
            green.stroke_width(2),
        ))
        .map_err(|e| e.to_string())?
        .label(format!(
            "e_free (forced part, {:.4}, removed)",
            s.forced_eccentricity
        ))
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], green));
        top.draw_series(DashedLineSeries::new(
            [(t_lo, s.floor), (t_hi, s.floor)],
            6,
            4,
            BLACK.stroke_width(1),
        ))
        .map_err(|e| e.to_string())?
        .label("noise floor")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], BLACK));
        draw_legend(&mut top, SeriesLabelPosition::LowerRight)?;

        let turns: Vec<f64> = s.longitude.iter().map(|v| v / TAU).collect();
        let (w_lo, w_hi) = turns
            .iter()
            .chain(free_turns.iter().map(|p| &p.1))
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
                (a.min(v), b.max(v))
            });
        let pad = 0.05 * (w_hi - w_lo).max(0.1);
        let mut middle = ChartBuilder::on(&panels[1])
            .caption(
                "longitude of periastron (inertial, turns)",
                ("sans-serif", 18),
            )
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(80)
            .build_cartesian_2d(t_lo..t_hi, (w_lo - pad)..(w_hi + pad))
            .map_err(|e| e.to_string())?;
        middle
            .configure_mesh()
            .x_desc("t (one orbit = 2 pi)")
            .label_style(("sans-serif", 14))
            .draw()
            .map_err(|e| e.to_string())?;
        let [s0, s1] = s.saturated;
        middle
            .draw_series(std::iter::once(Rectangle::new(
                [(s0, w_lo - pad), (s1, w_hi + pad)],
                red.mix(0.10).filled(),
            )))
            .map_err(|e| e.to_string())?;
        middle
            .draw_series(LineSeries::new(
                s.times.iter().copied().zip(turns.iter().copied()),
                blue.stroke_width(2),
            ))
            .map_err(|e| e.to_string())?
            .label("e")
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], blue));
        middle
            .draw_series(LineSeries::new(free_turns, green.stroke_width(2)))
            .map_err(|e| e.to_string())?
            .label("e_free")
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], green));
        if let Some(p) = &s.precession {
            middle
                .draw_series(PointSeries::of_element(
                    std::iter::empty::<(f64, f64)>(),
                    0,
                    red,
                    &|c, _, _| EmptyElement::at(c),
                ))
                .map_err(|e| e.to_string())?
                .label(format!(
                    "saturated phase: omega = {:.4} +- {:.4} Omega_orb (e_free)",
                    p.rate, p.rate_error
                ))
                .legend(move |(x, y)| {
                    Rectangle::new([(x, y - 6), (x + 24, y + 6)], red.mix(0.3).filled())
                });
        }
        draw_legend(&mut middle, SeriesLabelPosition::UpperLeft)?;

        if resonance {
            let series = |f: fn(&roche_diagnostics::ResonanceSample) -> f64| -> Vec<(f64, f64)> {
                s.times
                    .iter()
                    .copied()
                    .zip(s.resonance.iter().map(f))
                    .filter(|p| p.1.is_finite())
                    .collect()
            };
            let a3 = series(|r| r.m3_amplitude);
            let floor = series(|r| r.m3_floor);
            let beyond = series(|r| r.mass_fraction_beyond);
            let hi = a3.iter().chain(&beyond).fold(1e-6f64, |m, p| m.max(p.1)) * 1.1;
            let mut panel = ChartBuilder::on(&panels[2])
                .caption(
                    "the disk at the 3:1 resonance (binary frame)",
                    ("sans-serif", 18),
                )
                .margin(12)
                .x_label_area_size(40)
                .y_label_area_size(80)
                .build_cartesian_2d(t_lo..t_hi, 0.0..hi)
                .map_err(|e| e.to_string())?;
            panel
                .configure_mesh()
                .x_desc("t (one orbit = 2 pi)")
                .label_style(("sans-serif", 14))
                .draw()
                .map_err(|e| e.to_string())?;
            panel
                .draw_series(LineSeries::new(a3, blue.stroke_width(2)))
                .map_err(|e| e.to_string())?
                .label("A_3 of the mass within 5 % of r31")
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], blue));
            panel
                .draw_series(LineSeries::new(
                    floor.into_iter().map(|(t, f)| (t, f.min(hi))),
                    BLACK.stroke_width(1),
                ))
                .map_err(|e| e.to_string())?
                .label("its noise floor")
                .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], BLACK));
            panel
                .draw_series(LineSeries::new(beyond, red.stroke_width(2)))
                .map_err(|e| e.to_string())?
                .label("mass fraction beyond r31")
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], red));
            draw_legend(&mut panel, SeriesLabelPosition::UpperLeft)?;
        }

        let (f, a) = (&s.spectrum.0, &s.spectrum.1);
        let f_orb = 1.0 / TAU;
        let shown: Vec<(f64, f64)> = f
            .iter()
            .zip(a)
            .map(|(&f, &a)| (f / f_orb, a))
            .filter(|&(x, _)| (0.5..=2.5).contains(&x))
            .collect();
        let a_hi = shown.iter().fold(1e-300f64, |m, p| m.max(p.1)) * 1.1;
        let mut bottom = ChartBuilder::on(&panels[rows - 1])
            .caption(
                "light curve (dissipation rate) spectrum, saturated phase",
                ("sans-serif", 18),
            )
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(80)
            .build_cartesian_2d(0.5..2.5, 0.0..a_hi)
            .map_err(|e| e.to_string())?;
        bottom
            .configure_mesh()
            .x_desc("f / f_orb")
            .y_label_formatter(&|v| format!("{v:.1e}"))
            .label_style(("sans-serif", 14))
            .draw()
            .map_err(|e| e.to_string())?;
        bottom
            .draw_series(LineSeries::new(shown, blue.stroke_width(2)))
            .map_err(|e| e.to_string())?;
        bottom
            .draw_series(DashedLineSeries::new(
                [(1.0, 0.0), (1.0, a_hi)],
                6,
                4,
                BLACK.stroke_width(1),
            ))
            .map_err(|e| e.to_string())?
            .label("f_orb")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], BLACK));
        if let Some(e) = &s.excess_from_precession {
            let x = 1.0 / (1.0 + e.epsilon);
            bottom
                .draw_series(DashedLineSeries::new(
                    [(x, 0.0), (x, a_hi)],
                    6,
                    4,
                    red.stroke_width(2),
                ))
                .map_err(|e| e.to_string())?
                .label(format!("f_sh from the precession (eps = {:.4})", e.epsilon))
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], red));
        }
        if let Some(l) = &s.light_curve {
            let green = colour(1, 3);
            bottom
                .draw_series(std::iter::once(Circle::new(
                    (l.peak.frequency / f_orb, l.peak.amplitude),
                    6,
                    green.stroke_width(2),
                )))
                .map_err(|e| e.to_string())?
                .label(format!(
                    "line found: eps = {:.4} +- {:.4}{}",
                    l.excess.epsilon,
                    l.excess.error,
                    if l.detected { "" } else { " (not detected)" }
                ))
                .legend(move |(x, y)| Circle::new((x + 12, y), 6, green.stroke_width(2)));
        }
        draw_legend(&mut bottom, SeriesLabelPosition::UpperRight)?;
        Ok(())
    })
}
