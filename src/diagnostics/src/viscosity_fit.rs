//! The effective kinematic viscosity of a run, by least-squares fit of an analytic
//! spreading solution to a sequence of measured surface-density profiles
//! (reported as `ν_eff / ν_input`, with `ν_input = ζ c h / 8` for Murray's SPH
//! viscosity: Murray 1996, MNRAS 279, 402, as quoted by Truss et al. 2000, MNRAS 319,
//! 467, p. 468).
//!
//! Given profiles `Σ_meas(R_i, t_s)` and a model `Σ(R, ν, t)` (for instance
//! [`crate::ring::GaussianRing::surface_density`]), the fit finds
//!
//! ```text
//! ν_eff = argmin_{ν ≥ 0}  S(ν),   S(ν) = Σ_s Σ_i (Σ_meas(R_i, t_s) − Σ(R_i, ν, t_s))²,
//! ```
//!
//! a one-dimensional problem solved in `ln ν`: a scan of [`SCAN_POINTS`] values
//! spaced evenly in `ln ν` over a factor [`SCAN_FACTOR`] either side of the initial
//! guess finds the grid minimum (extending the grid in steps of half its width while
//! the minimum sits at an end, up to [`MAX_SCAN_EXTENSIONS`] times), and Brent's
//! method (parabolic interpolation safeguarded by golden-section steps; Brent 1973,
//! "Algorithms for Minimization without Derivatives", ch. 5) then refines it inside
//! the bracket formed by the grid minimum's two neighbours until ν is known to a
//! relative [`NU_RELATIVE_TOLERANCE`]. ν is a free parameter bounded below by 0: when
//! the residual still falls at the lowest ν the scan reaches (`ν_guess / 8⁵`), the
//! profiles have not spread measurably, and the fit returns ν = 0 if the unspread model
//! `Σ(R, 0, t)` fits at least as well (a run with no viscosity), or that lowest ν.
//!
//! **Uncertainty.** Each sample is also fitted alone, linearised about the joint fit ν̂:
//! one Gauss–Newton step with that sample's residuals `ρ_i = Σ(R_i, ν̂, t_s) − Σ_meas`
//! and sensitivities `J_i = ∂Σ(R_i, ν̂, t_s)/∂ν` (a central difference of ±0.1 %),
//!
//! ```text
//! ν_s = ν̂ − Σ_i J_i ρ_i / w_s,   w_s = Σ_i J_i².
//! ```
//!
//! The residuals of one profile are correlated (neighbouring bins share particles and the
//! smoothing kernel; a systematic error in the shape is not noise), so the textbook
//! `σ² = s²/JᵀJ` would understate the error. The joint fit is, to first order, the
//! `w`-weighted mean of the `ν_s`, and its standard error is estimated from their scatter,
//!
//! ```text
//! δν² = n/(n − 1) · Σ_s w_s² (ν_s − ν̄)² / (Σ_s w_s)²,   ν̄ = Σ_s w_s ν_s / Σ_s w_s,
//! ```
//!
//! which measures how consistently the snapshots agree: a viscosity that drifts during the
//! run shows as a larger error, and the `ν_s` are reported as well. At ν̂ = 0 the
//! sensitivities are a forward difference from 0 over 10⁻³ of the guess, and the `ν_s`
//! are clamped at 0.
//!
//! The model is evaluated in parallel over all bins of all samples (rayon), but
//! the squared residuals are collected in bin order and added with compensated
//! summation, so the fitted ν is bitwise the same for any number of threads.

use std::fmt;

use rayon::prelude::*;

use crate::summation::compensated_sum;

/// Points of the initial scan in `ln ν`.
pub const SCAN_POINTS: usize = 25;

/// The initial scan spans `[ν_guess / SCAN_FACTOR, ν_guess · SCAN_FACTOR]`.
pub const SCAN_FACTOR: f64 = 8.0;

/// How many times, in all, the scan may be extended (each time by half its width, a
/// factor `SCAN_FACTOR` in ν, at the end where the minimum lies), so the search
/// reaches up to a factor `8^5 ≈ 3.3e4` from the guess.
pub const MAX_SCAN_EXTENSIONS: usize = 4;

/// The fitted ν is within this relative distance of the minimiser of S
/// (Brent's search stops once `|ln ν − ln ν_min| ≤ 1e-6` is guaranteed).
pub const NU_RELATIVE_TOLERANCE: f64 = 1e-6;

/// Upper bound on Brent iterations; convergence normally takes 10–20.
const MAX_BRENT_ITERATIONS: usize = 200;

/// One measured radial profile: surface densities `sigma` (mass/length²) at the
/// radii `centres` (lengths) at time `time`.
#[derive(Clone, Debug, PartialEq)]
pub struct ProfileSample {
    /// Time of the snapshot (time units of the model).
    pub time: f64,
    /// Radii of the bins (length).
    pub centres: Vec<f64>,
    /// Measured Σ at those radii (mass/length²).
    pub sigma: Vec<f64>,
}

/// The result of [`fit_viscosity`].
#[derive(Clone, Debug, PartialEq)]
pub struct ViscosityFit {
    /// The fitted kinematic viscosity (length²/time), ≥ 0.
    pub nu: f64,
    /// Standard error of `nu` from the scatter of the per-sample fits (length²/time; see
    /// the module documentation). NaN with fewer than two samples at t > 0.
    pub uncertainty: f64,
    /// ν fitted to each sample at t > 0 alone (linearised about `nu`), in sample order.
    pub per_sample: Vec<f64>,
    /// `√(S(ν)/N)` at the fitted ν, over the N bins used (mass/length²).
    pub residual_rms: f64,
    /// How many times S was evaluated for the joint fit, each evaluation being one model
    /// call per bin.
    pub evaluations: usize,
}

/// Why a viscosity fit could not be made.
#[derive(Clone, Debug, PartialEq)]
pub enum ViscosityFitError {
    /// The initial guess is not a positive finite number.
    InvalidGuess(f64),
    /// A sample's time is negative or not finite.
    InvalidTime {
        /// Index of the sample.
        sample: usize,
        /// Its time.
        time: f64,
    },
    /// A sample has different numbers of radii and surface densities.
    LengthMismatch {
        /// Index of the sample.
        sample: usize,
        /// Number of radii.
        centres: usize,
        /// Number of surface densities.
        sigma: usize,
    },
    /// No bins at t > 0 to fit (samples at t = 0 carry no information on ν).
    NoData,
    /// The residual is NaN or infinite at every scanned ν (NaN in the data or the model).
    NonFiniteResidual,
    /// The residual kept falling towards the largest ν of the extended scan.
    NotBracketed {
        /// The ν at the edge where the scan stopped.
        nu: f64,
    },
}

impl fmt::Display for ViscosityFitError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::InvalidGuess(nu) => {
                write!(
                    f,
                    "the initial viscosity guess must be positive and finite, got {nu}"
                )
            }
            Self::InvalidTime { sample, time } => write!(
                f,
                "profile sample {sample} has time {time}; times must be finite and >= 0"
            ),
            Self::LengthMismatch {
                sample,
                centres,
                sigma,
            } => write!(
                f,
                "profile sample {sample} has {centres} radii but {sigma} surface densities"
            ),
            Self::NoData => write!(f, "no profile bins at t > 0 to fit a viscosity to"),
            Self::NonFiniteResidual => write!(
                f,
                "the fit residual is not finite at any scanned viscosity (NaN in the data or the model)"
            ),
            Self::NotBracketed { nu } => write!(
                f,
                "the fit residual still decreases at nu = {nu:e}, the edge of the search range; \
                 start from a better guess"
            ),
        }
    }
}

impl std::error::Error for ViscosityFitError {}

/// One bin of one sample.
struct Bin {
    r: f64,
    t: f64,
    sigma: f64,
}

/// Fits a constant kinematic viscosity `ν ≥ 0` to measured profiles.
///
/// `model(r, nu, t)` is the predicted Σ at radius `r` and time `t` for viscosity
/// `nu` (it must accept `nu = 0`: the unspread profile); `nu_guess` (length²/time)
/// centres the initial scan. Samples with `time == 0` are skipped (the model should
/// reproduce them for any ν). Each sample at t > 0 is then fitted alone, linearised,
/// for the uncertainty. The model is called from several threads,
/// `(evaluations + 3) × (number of bins)` times in all; see the module documentation for
/// the method. A NaN residual counts as +∞.
///
/// Cost: with [`crate::ring::GaussianRing::surface_density`] as the model (64 Bessel
/// evaluations per call) and 8 samples × 150 bins, the joint fit takes about 32
/// evaluations of S, some 2.5 million Bessel function values: 0.7 s on one core,
/// release build.
///
/// # Errors
/// See [`ViscosityFitError`].
pub fn fit_viscosity<M>(
    samples: &[ProfileSample],
    model: M,
    nu_guess: f64,
) -> Result<ViscosityFit, ViscosityFitError>
where
    M: Fn(f64, f64, f64) -> f64 + Sync,
{
    if !(nu_guess.is_finite() && nu_guess > 0.0) {
        return Err(ViscosityFitError::InvalidGuess(nu_guess));
    }
    let (bins, groups) = collect_bins(samples)?;
    let joint = minimise(&bins, &model, nu_guess)?;
    let steps: Vec<(f64, f64)> = groups
        .iter()
        .map(|g| gauss_newton_step(&bins[g.clone()], &model, joint.nu, nu_guess))
        .collect();
    let per_sample: Vec<f64> = steps
        .iter()
        .map(|&(step, _)| (joint.nu + step).max(0.0))
        .collect();
    let weights: Vec<f64> = steps.iter().map(|&(_, w)| w).collect();
    Ok(ViscosityFit {
        nu: joint.nu,
        uncertainty: weighted_mean_error(&per_sample, &weights),
        per_sample,
        residual_rms: (joint.residual / bins.len() as f64).sqrt(),
        evaluations: joint.evaluations,
    })
}

/// A minimum of S found by [`minimise`].
struct Minimum {
    nu: f64,
    residual: f64,
    evaluations: usize,
}

/// Minimises S over `bins` for ν ≥ 0: the lattice scan in `ln ν`, Brent's refinement,
/// and the ν = 0 bound (module documentation).
fn minimise<M>(bins: &[Bin], model: &M, nu_guess: f64) -> Result<Minimum, ViscosityFitError>
where
    M: Fn(f64, f64, f64) -> f64 + Sync,
{
    let mut evaluations = 0;
    let mut residual_at = |nu: f64| {
        evaluations += 1;
        let squares: Vec<f64> = bins
            .par_iter()
            .map(|bin| {
                let residual = bin.sigma - model(bin.r, nu, bin.t);
                residual * residual
            })
            .collect();
        let sum = compensated_sum(squares);
        if sum.is_nan() { f64::INFINITY } else { sum }
    };
    let centre = nu_guess.ln();
    let step = 2.0 * SCAN_FACTOR.ln() / (SCAN_POINTS - 1) as f64;
    let mut objective = |ln_nu: f64| residual_at(ln_nu.exp());
    let (nu, residual) = match scan_for_bracket(&mut objective, centre, step)? {
        Lattice::Interior(x_min, f_min) => {
            let (x, fx) = brent_minimise(
                &mut objective,
                x_min - step,
                x_min + step,
                x_min,
                f_min,
                0.5 * NU_RELATIVE_TOLERANCE,
            );
            (x.exp(), fx)
        }
        Lattice::LowestPoint(x_edge, f_edge) => {
            let f_zero = residual_at(0.0);
            if f_zero <= f_edge {
                (0.0, f_zero)
            } else {
                (x_edge.exp(), f_edge)
            }
        }
    };
    Ok(Minimum {
        nu,
        residual,
        evaluations,
    })
}

/// The Gauss–Newton step `−Σ_i J_i ρ_i / Σ_i J_i²` of `bins` from `nu`, and the
/// sensitivity `Σ_i J_i²` (module documentation); `guess` sets the forward difference
/// at `nu = 0`.
fn gauss_newton_step<M>(bins: &[Bin], model: &M, nu: f64, guess: f64) -> (f64, f64)
where
    M: Fn(f64, f64, f64) -> f64 + Sync,
{
    let terms: Vec<(f64, f64)> = bins
        .par_iter()
        .map(|b| {
            let at = model(b.r, nu, b.t);
            let j = if nu > 0.0 {
                let d = 1e-3 * nu;
                (model(b.r, nu + d, b.t) - model(b.r, nu - d, b.t)) / (2.0 * d)
            } else {
                let d = 1e-3 * guess;
                (model(b.r, d, b.t) - at) / d
            };
            (j * (at - b.sigma), j * j)
        })
        .collect();
    let gradient = compensated_sum(terms.iter().map(|t| t.0));
    let weight = compensated_sum(terms.iter().map(|t| t.1));
    (-gradient / weight, weight)
}

/// The standard error of the `w`-weighted mean of `values` from their scatter (module
/// documentation); NaN with fewer than two values or any non-finite input.
fn weighted_mean_error(values: &[f64], weights: &[f64]) -> f64 {
    let n = values.len();
    let total: f64 = weights.iter().sum();
    if n < 2
        || total.is_nan()
        || total <= 0.0
        || values.iter().chain(weights).any(|v| !v.is_finite())
    {
        return f64::NAN;
    }
    let mean = values.iter().zip(weights).map(|(v, w)| v * w).sum::<f64>() / total;
    let spread: f64 = values
        .iter()
        .zip(weights)
        .map(|(v, w)| (w * (v - mean)).powi(2))
        .sum();
    (n as f64 / (n - 1) as f64 * spread).sqrt() / total
}

/// The bins of every sample at t > 0, and the range of bins each such sample owns.
fn collect_bins(
    samples: &[ProfileSample],
) -> Result<(Vec<Bin>, Vec<std::ops::Range<usize>>), ViscosityFitError> {
    let mut bins = Vec::new();
    let mut groups = Vec::new();
    for (index, sample) in samples.iter().enumerate() {
        if !(sample.time.is_finite() && sample.time >= 0.0) {
            return Err(ViscosityFitError::InvalidTime {
                sample: index,
                time: sample.time,
            });
        }
        if sample.centres.len() != sample.sigma.len() {
            return Err(ViscosityFitError::LengthMismatch {
                sample: index,
                centres: sample.centres.len(),
                sigma: sample.sigma.len(),
            });
        }
        if sample.time == 0.0 || sample.centres.is_empty() {
            continue;
        }
        let start = bins.len();
        bins.extend(
            sample
                .centres
                .iter()
                .zip(&sample.sigma)
                .map(|(&r, &sigma)| Bin {
                    r,
                    t: sample.time,
                    sigma,
                }),
        );
        groups.push(start..bins.len());
    }
    if bins.is_empty() {
        return Err(ViscosityFitError::NoData);
    }
    Ok((bins, groups))
}

/// Where the lattice scan's minimum lies.
enum Lattice {
    /// At an interior point `(x, f)`: its neighbours bracket a minimum.
    Interior(f64, f64),
    /// At the lowest ν the scan may reach: S still falls towards ν = 0.
    LowestPoint(f64, f64),
}

/// Evaluates the objective on the lattice `centre + k · step`, k = −12..=12, then
/// extends the lattice by 12 points at an end while the minimum sits there. Returns
/// the lattice minimum (x, f), whose neighbours at `x ± step` then bracket a minimum,
/// or the lowest point if the minimum is still there after the last extension.
fn scan_for_bracket(
    objective: &mut impl FnMut(f64) -> f64,
    centre: f64,
    step: f64,
) -> Result<Lattice, ViscosityFitError> {
    let half = (SCAN_POINTS / 2) as i64;
    let x_at = |k: i64| centre + k as f64 * step;
    // values[j] belongs to lattice index lowest + j.
    let mut lowest = -half;
    let mut values: Vec<f64> = (-half..=half).map(|k| objective(x_at(k))).collect();
    let mut extensions = 0;
    loop {
        // The first minimum in index order (deterministic on ties).
        let (j, &f) = values
            .iter()
            .enumerate()
            .fold(None, |best: Option<(usize, &f64)>, (j, v)| match best {
                Some((_, b)) if b <= v => best,
                _ => Some((j, v)),
            })
            .expect("the scan has points");
        if !f.is_finite() {
            return Err(ViscosityFitError::NonFiniteResidual);
        }
        let at_low_end = j == 0;
        let at_high_end = j == values.len() - 1;
        if !at_low_end && !at_high_end {
            return Ok(Lattice::Interior(x_at(lowest + j as i64), f));
        }
        if extensions == MAX_SCAN_EXTENSIONS {
            return if at_low_end {
                Ok(Lattice::LowestPoint(x_at(lowest), f))
            } else {
                Err(ViscosityFitError::NotBracketed {
                    nu: x_at(lowest + j as i64).exp(),
                })
            };
        }
        extensions += 1;
        if at_low_end {
            let new: Vec<f64> = (lowest - half..lowest)
                .map(|k| objective(x_at(k)))
                .collect();
            lowest -= half;
            values.splice(0..0, new);
        } else {
            let highest = lowest + values.len() as i64 - 1;
            values.extend((highest + 1..=highest + half).map(|k| objective(x_at(k))));
        }
    }
}

/// Brent's minimisation (Brent 1973, ch. 5; the `localmin` / Numerical Recipes
/// `brent` form) of `f` on `[a, b]`, starting from the interior point `x` with
/// `f(x) = fx` below both ends. Stops when the bracket guarantees
/// `|x − x_min| ≤ 2 tol`; returns the best point and its value.
fn brent_minimise(
    f: &mut impl FnMut(f64) -> f64,
    mut a: f64,
    mut b: f64,
    mut x: f64,
    mut fx: f64,
    tol: f64,
) -> (f64, f64) {
    // (3 − √5)/2, the golden-section fraction.
    let golden = 0.5 * (3.0 - 5.0_f64.sqrt());
    let (mut w, mut v) = (x, x);
    let (mut fw, mut fv) = (fx, fx);
    let mut d: f64 = 0.0;
    let mut e: f64 = 0.0;
    for _ in 0..MAX_BRENT_ITERATIONS {
        let m = 0.5 * (a + b);
        let tol2 = 2.0 * tol;
        if (x - m).abs() <= tol2 - 0.5 * (b - a) {
            break;
        }
        let mut parabolic = false;
        if e.abs() > tol {
            let r = (x - w) * (fx - fv);
            let mut q = (x - v) * (fx - fw);
            let mut p = (x - v) * q - (x - w) * r;
            q = 2.0 * (q - r);
            if q > 0.0 {
                p = -p;
            } else {
                q = -q;
            }
            let e_previous = e;
            e = d;
            if p.abs() < (0.5 * q * e_previous).abs() && p > q * (a - x) && p < q * (b - x) {
                d = p / q;
                let u = x + d;
                if u - a < tol2 || b - u < tol2 {
                    d = tol.copysign(m - x);
                }
                parabolic = true;
            }
        }
        if !parabolic {
            e = if x >= m { a - x } else { b - x };
            d = golden * e;
        }
        let u = if d.abs() >= tol {
            x + d
        } else {
            x + tol.copysign(d)
        };
        let fu = f(u);
        if fu <= fx {
            if u >= x {
                a = x;
            } else {
                b = x;
            }
            (v, fv) = (w, fw);
            (w, fw) = (x, fx);
            (x, fx) = (u, fu);
        } else {
            if u < x {
                a = u;
            } else {
                b = u;
            }
            if fu <= fw || w == x {
                (v, fv) = (w, fw);
                (w, fw) = (u, fu);
            } else if fu <= fv || v == x || v == w {
                (v, fv) = (u, fu);
            }
        }
    }
    (x, fx)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::profile::RadialBins;
    use crate::ring::{GaussianRing, InnerBoundary};
    use crate::test_noise::deterministic_noise;

    const NU_TRUE: f64 = 2.5e-4;

    fn seed_ring() -> GaussianRing {
        GaussianRing {
            sigma0: 1.0,
            r0: 0.85,
            width: 0.025,
        }
    }

    fn model(r: f64, nu: f64, t: f64) -> f64 {
        seed_ring().surface_density(r, nu, t, InnerBoundary::ZeroTorque)
    }

    /// Profiles at τ = 12νt/r0² = 0, 0.0125, …, 0.1 in 150 bins over [0.3, 1.5],
    /// plus uniform noise of half-width `noise` (mass/length²).
    fn synthetic_samples(noise: f64) -> Vec<ProfileSample> {
        let centres = RadialBins::uniform(0.3, 1.5, 150).centres();
        (0..=8)
            .map(|k| {
                let tau = 0.1 * k as f64 / 8.0;
                let time = tau * 0.85 * 0.85 / (12.0 * NU_TRUE);
                let jitter = deterministic_noise(centres.len(), 17 + k as u64);
                let sigma = centres
                    .iter()
                    .zip(&jitter)
                    .map(|(&r, &j)| model(r, NU_TRUE, time) + noise * j)
                    .collect();
                ProfileSample {
                    time,
                    centres: centres.clone(),
                    sigma,
                }
            })
            .collect()
    }

    #[test]
    fn recovers_the_viscosity_of_exact_profiles() {
        let fit = fit_viscosity(&synthetic_samples(0.0), model, 1e-4).unwrap();
        assert!(
            (fit.nu / NU_TRUE - 1.0).abs() < 1e-6,
            "nu = {:e} after {} evaluations",
            fit.nu,
            fit.evaluations
        );
        // What is left is the ν tolerance times ∂Σ/∂ln ν ~ Σ ~ 0.1.
        assert!(fit.residual_rms < 1e-7, "rms = {:e}", fit.residual_rms);
        assert!(fit.evaluations < 80, "{} evaluations", fit.evaluations);
    }

    #[test]
    fn recovers_the_viscosity_of_noisy_profiles() {
        // Noise of ±1e-3 against peaks of 0.09–0.3.
        let noise = 1e-3;
        let fit = fit_viscosity(&synthetic_samples(noise), model, 5e-4).unwrap();
        assert!((fit.nu / NU_TRUE - 1.0).abs() < 1e-3, "nu = {:e}", fit.nu);
        // The residual is the noise: rms of a uniform deviate on [−a, a] is a/√3.
        let expected_rms = noise / 3.0_f64.sqrt();
        assert!((fit.residual_rms / expected_rms - 1.0).abs() < 0.1);
    }

    #[test]
    fn extends_the_scan_when_the_guess_is_far_off() {
        // 2500 times too small: the first scan ends at 8e-7; three extensions reach 4e-4.
        let fit = fit_viscosity(&synthetic_samples(0.0), model, 1e-7).unwrap();
        assert!((fit.nu / NU_TRUE - 1.0).abs() < 1e-6, "nu = {:e}", fit.nu);
    }

    #[test]
    fn result_does_not_depend_on_the_thread_count() {
        let samples = synthetic_samples(1e-3);
        let fit_with = |threads| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap()
                .install(|| fit_viscosity(&samples, model, 1e-4).unwrap())
        };
        let one = fit_with(1);
        let several = fit_with(5);
        assert_eq!(one.nu.to_bits(), several.nu.to_bits());
        assert_eq!(one.residual_rms.to_bits(), several.residual_rms.to_bits());
        assert_eq!(one.uncertainty.to_bits(), several.uncertainty.to_bits());
        assert_eq!(one.evaluations, several.evaluations);
    }

    #[test]
    fn brent_finds_a_parabola_minimum() {
        let mut calls = 0;
        let mut f = |x: f64| {
            calls += 1;
            (x - 0.3).powi(2) + 2.0
        };
        let (x, fx) = brent_minimise(&mut f, -1.0, 1.0, 0.0, 2.09, 1e-8);
        assert!((x - 0.3).abs() < 2e-8);
        assert!((fx - 2.0).abs() < 1e-15);
        assert!(calls < 10, "{calls} calls");
    }

    #[test]
    fn reports_bad_input() {
        let samples = synthetic_samples(0.0);
        assert_eq!(
            fit_viscosity(&samples, model, -1.0),
            Err(ViscosityFitError::InvalidGuess(-1.0))
        );
        assert_eq!(
            fit_viscosity(&samples[..1], model, 1e-4),
            Err(ViscosityFitError::NoData)
        );
        let mut short = samples[..2].to_vec();
        short[1].sigma.pop();
        assert_eq!(
            fit_viscosity(&short, model, 1e-4),
            Err(ViscosityFitError::LengthMismatch {
                sample: 1,
                centres: 150,
                sigma: 149
            })
        );
        let mut negative = samples[..2].to_vec();
        negative[1].time = -1.0;
        assert!(matches!(
            fit_viscosity(&negative, model, 1e-4),
            Err(ViscosityFitError::InvalidTime { sample: 1, .. })
        ));
        let mut nan = samples[..2].to_vec();
        nan[1].sigma[0] = f64::NAN;
        assert_eq!(
            fit_viscosity(&nan, model, 1e-4),
            Err(ViscosityFitError::NonFiniteResidual)
        );
        // A residual that keeps falling as ν grows has no minimum within reach.
        let runaway = |_: f64, nu: f64, _: f64| -1.0 / nu;
        assert!(matches!(
            fit_viscosity(&samples, runaway, 1e-4),
            Err(ViscosityFitError::NotBracketed { .. })
        ));
    }

    #[test]
    fn profiles_that_do_not_spread_fit_zero_viscosity() {
        // The laid-down ring at every time: what a run with no viscosity gives.
        let centres = RadialBins::uniform(0.3, 1.5, 150).centres();
        let samples: Vec<ProfileSample> = (0..=4)
            .map(|k| ProfileSample {
                time: 100.0 * k as f64,
                centres: centres.clone(),
                sigma: centres.iter().map(|&r| model(r, 0.0, 0.0)).collect(),
            })
            .collect();
        let fit = fit_viscosity(&samples, model, NU_TRUE).unwrap();
        assert_eq!(fit.nu, 0.0);
        assert_eq!(fit.residual_rms, 0.0);
        assert_eq!(fit.per_sample, vec![0.0; 4]);
        // A model that ignores ν: every ν ties, and the bound wins.
        let flat = |_: f64, _: f64, _: f64| 0.0;
        assert_eq!(fit_viscosity(&samples, flat, 1e-4).unwrap().nu, 0.0);
    }

    #[test]
    fn the_uncertainty_reflects_the_scatter_of_the_snapshots() {
        let exact = fit_viscosity(&synthetic_samples(0.0), model, 1e-4).unwrap();
        assert_eq!(exact.per_sample.len(), 8);
        for nu in &exact.per_sample {
            assert!((nu / NU_TRUE - 1.0).abs() < 1e-6, "per-sample nu = {nu:e}");
        }
        assert!(
            exact.uncertainty < 1e-6 * NU_TRUE,
            "{:e}",
            exact.uncertainty
        );
        // Noise of ±1e-2 (peaks 0.09–0.3): the error is finite and the truth within 3 of it.
        let noisy = fit_viscosity(&synthetic_samples(1e-2), model, 1e-4).unwrap();
        assert!(
            noisy.uncertainty > 1e-4 * NU_TRUE,
            "{:e}",
            noisy.uncertainty
        );
        assert!(
            (noisy.nu - NU_TRUE).abs() < 3.0 * noisy.uncertainty,
            "nu = {:e} +- {:e}",
            noisy.nu,
            noisy.uncertainty
        );
    }

    #[test]
    fn weighted_mean_error_is_the_standard_error_of_equal_weights() {
        // Equal weights: the standard error of the mean, s/sqrt(n).
        let v = [1.0, 2.0, 3.0, 4.0];
        let s = (v.iter().map(|x| (x - 2.5f64).powi(2)).sum::<f64>() / 3.0).sqrt();
        let e = weighted_mean_error(&v, &[2.0; 4]);
        assert!((e - s / 2.0).abs() < 1e-15, "{e} vs {}", s / 2.0);
        assert!(weighted_mean_error(&v[..1], &[1.0]).is_nan());
        assert!(weighted_mean_error(&[1.0, f64::NAN], &[1.0, 1.0]).is_nan());
    }
}
