//! The ring-spreading measurement (Murray, "Angular Momentum Transport in Simulations of
//! Accretion Disks", §3 and Fig. 1; Lynden-Bell & Pringle 1974, MNRAS 168, 603): the
//! azimuthally averaged Σ(r) of the particles or cells at every snapshot, the analytic
//! Lynden-Bell & Pringle solution for the laid-down Gaussian, the least-squares ν_eff over
//! the snapshots after the first with its uncertainty, and the L1 error at each snapshot.
//!
//! ν is fitted twice, to two profiles of the same mass:
//! - **by position**, Σ(r): the profile the seed's Figure 1 shows;
//! - **by guiding centre**, the mass binned at `r_g = j²/GM` (roche-diagnostics
//!   `guiding_centre`): the mass distribution over angular momentum, which the viscous
//!   torque moves directly. A ring started on circular orbits rings epicyclically about
//!   its guiding centres; that ringing winds up into radial corrugations of Σ(r) but leaves
//!   Σ(r_g) alone, so the second fit measures the torque with less scatter.
//!
//! Particle profiles (and the mesh's guiding-centre profile) are smoothed radially with a
//! Gaussian of standard deviation `w`, and the analytic solution is smoothed the same way
//! before it is compared (roche-diagnostics `smoothed_profile`): pressure-free rings stay
//! Lagrangian rings whose spacing grows past any fixed annulus width, and this removes that
//! aliasing without biasing the comparison. `w` is the smoothing length h for particles and
//! four radial cells for a mesh; the mesh's Σ(r) is compared cell by cell, unsmoothed.
//!
//! A viscosity that varies as a power of radius, `ν = ν(r0) (R/r0)^n` (`power-law`, or
//! `alpha` with n = 3/2), is compared with the ring solution for that ν (Lynden-Bell &
//! Pringle 1974, §3; ν ∝ R^n as a Bessel function of order 1/(4 − 2n)), and the fitted
//! parameter is ν(r0). The torque the pair forces apply is then also read as a profile
//! across the ring's core, whose log-slope is the measured n.

use roche_diagnostics::gauss_hermite::GaussHermite;
use roche_diagnostics::guiding_centre::guiding_centre_radii;
use roche_diagnostics::log_log_slope;
use roche_diagnostics::pair_torque::torque_through_circles;
use roche_diagnostics::profile::{RadialBins, l1_error};
use roche_diagnostics::quadrature::GaussLegendre;
use roche_diagnostics::ring::{
    GAUSSIAN_RING_NODES, InnerBoundary, convolve_initial_profile,
    convolve_initial_profile_power_law,
};
use roche_diagnostics::smoothed_profile::{
    smooth_profile, smoothed_radial_density, smoothed_surface_density,
};
use roche_diagnostics::viscosity_fit::{ProfileSample, fit_viscosity};
use roche_io::Summary;
use roche_scene::{Disk, Gravity, Scene};

/// Gauss–Hermite nodes of the radial smoothing of the analytic profile: 10 give 1e-9 of the
/// peak for the seed's ring (l = 2.5 h) and better for wider ones, far below the scatter of
/// the particle profiles (against 24 Gauss–Legendre nodes over ±8 w for 1e-7).
const SMOOTHING_NODES: usize = 10;

/// The smoothing width of a mesh's guiding-centre profile, in radial cells.
const MESH_SMOOTHING_CELLS: f64 = 4.0;

/// The particle fields the measurement needs, at one snapshot (id order).
pub struct RingSnapshot {
    /// Simulation time.
    pub time: f64,
    /// x positions.
    pub x: Vec<f64>,
    /// y positions.
    pub y: Vec<f64>,
    /// x velocities (inertial).
    pub vx: Vec<f64>,
    /// y velocities (inertial).
    pub vy: Vec<f64>,
    /// Masses.
    pub mass: Vec<f64>,
    /// x accelerations of the last force evaluation (empty when not known, e.g. read back
    /// from a snapshot file).
    pub ax: Vec<f64>,
    /// y accelerations.
    pub ay: Vec<f64>,
}

/// The profiles a solver hands the ring measurement.
pub enum RingProfiles<'a> {
    /// SPH particles, binned by Gaussian smoothing of width `smoothing` (the scene's h).
    Particles {
        /// One entry per snapshot.
        snaps: &'a [RingSnapshot],
        /// Radial smoothing width.
        smoothing: f64,
    },
    /// Azimuthally averaged Σ on a polar mesh, and each ring's specific angular momentum.
    Mesh {
        /// Snapshot times.
        times: &'a [f64],
        /// Radial cell edges.
        edges: &'a [f64],
        /// Σ per snapshot, per radial cell.
        sigma: &'a [Vec<f64>],
        /// Mass-weighted specific angular momentum `⟨Σ r v_φ⟩/⟨Σ⟩` (inertial) per snapshot,
        /// per radial cell.
        specific_angular_momentum: &'a [Vec<f64>],
    },
}

/// One fit of ν to one family of profiles.
#[derive(Clone)]
pub struct ViscosityMeasurement {
    /// The least-squares ν_eff (NaN if the fit failed).
    pub nu: f64,
    /// Its standard error from the scatter of the snapshots.
    pub uncertainty: f64,
    /// ν fitted to each snapshot after the first alone (linearised).
    pub per_snapshot: Vec<f64>,
    /// RMS residual of the fit (surface-density units).
    pub residual_rms: f64,
    /// Why the fit failed, if it did.
    pub error: Option<String>,
    /// L1 error against the analytic solution with the predicted ν, per snapshot.
    pub l1_predicted: Vec<f64>,
    /// L1 error against the analytic solution with the fitted ν, per snapshot.
    pub l1_fitted: Vec<f64>,
}

/// The measured and analytic profiles and the fitted viscosities.
#[derive(Clone)]
pub struct RingAnalysis {
    /// The viscosity the measurement is compared with: `ζ c h / 8` for the SPH linear term
    /// (Murray 1996, MNRAS 279, 402), the explicit ν of the grid solver, or a reference
    /// given for a run with no viscosity of its own.
    pub nu_predicted: f64,
    /// Which solver made the profiles (`"SPH"` or `"grid"`).
    pub method: &'static str,
    /// The fit to Σ(r).
    pub position: ViscosityMeasurement,
    /// The fit to Σ(r_g), the mass binned by guiding-centre radius.
    pub guiding: ViscosityMeasurement,
    /// The power-law index n of the compared ν ∝ R^n (0 for a constant ν).
    pub index: f64,
    /// Particles with their forces: at each snapshot, the viscosity the pair forces apply,
    /// `ν_G = G / (3π Σ R² Ω)` with `G` the torque through R (roche-diagnostics
    /// `pair_torque`), over the ring's core `|R − r0| ≤ l`: its Σ-weighted mean ratio to the
    /// compared `ν(R)`, and the log-slope `d ln ν_G / d ln R`.
    pub torque_viscosity: Option<Vec<CoreTorque>>,
    /// Snapshot times.
    pub times: Vec<f64>,
    /// `12 ν_predicted t / r0²` at each snapshot.
    pub tau: Vec<f64>,
    /// The radial bins of the positional profiles.
    pub bins: RadialBins,
    /// Measured Σ(r) at each bin centre, per snapshot (smoothed for particles).
    pub measured: Vec<Vec<f64>>,
    analytic: AnalyticRing,
}

/// The laid-down Gaussian and its evolution.
#[derive(Clone)]
pub struct AnalyticRing {
    sigma0: f64,
    r0: f64,
    width: f64,
    half_extent: f64,
    /// The power-law index n of ν ∝ R^n; the model's ν parameter is ν(r0).
    index: f64,
    rule: GaussLegendre,
    /// Radial smoothing width of the compared profiles (`None`: unsmoothed).
    smoothing: Option<f64>,
    smoothing_rule: GaussHermite,
}

impl AnalyticRing {
    /// Σ(r, t) for the viscosity `ν (R/r0)^n`: the LBP Green's function (zero torque at the
    /// origin) convolved with the Gaussian as laid down, `r0 ± truncate · l`.
    pub fn surface_density(&self, r: f64, nu: f64, t: f64) -> f64 {
        let (s0, r0, l) = (self.sigma0, self.r0, self.width);
        let initial = |rr: f64| s0 * (-((rr - r0) / l).powi(2)).exp();
        let support = (r0 - self.half_extent)..(r0 + self.half_extent);
        if self.index == 0.0 {
            convolve_initial_profile(
                initial,
                support,
                &self.rule,
                r,
                nu,
                t,
                InnerBoundary::ZeroTorque,
            )
        } else {
            convolve_initial_profile_power_law(
                initial,
                support,
                &self.rule,
                r,
                nu * r0.powf(-self.index),
                self.index,
                t,
                InnerBoundary::ZeroTorque,
            )
        }
    }

    /// Σ(r, t) smoothed radially like the measured profiles.
    pub fn smoothed(&self, r: f64, nu: f64, t: f64) -> f64 {
        match self.smoothing {
            Some(w) => smooth_profile(
                |rr| self.surface_density(rr, nu, t),
                r,
                w,
                &self.smoothing_rule,
            ),
            None => self.surface_density(r, nu, t),
        }
    }
}

/// The ring measurement for a Gaussian-ring scene about a point mass, compared with the
/// scene's reference viscosity (`diagnostics.reference_viscosity`, or its own constant or
/// SPH linear ν, or its ν(r0) for a power law in radius), or `None` when the scene is not a
/// ring test or has no such ν.
pub fn analyse(scene: &Scene, profiles: RingProfiles<'_>) -> Option<RingAnalysis> {
    let Disk::GaussianRing {
        sigma0,
        r0,
        width,
        truncate,
        ..
    } = scene.disk
    else {
        return None;
    };
    let Gravity::PointMass { gm } = scene.gravity else {
        return None;
    };
    let c2 = scene.eos.sound_speed.map_or(0.0, |c| c * c);
    let nu_reference = scene
        .reference_viscosity()
        .or_else(|| scene.kinematic_viscosity(r0, c2))?;
    let index = scene
        .diagnostics
        .reference_index
        .unwrap_or_else(|| scene.viscosity_index());
    if index >= 2.0 {
        // The ring solution needs n < 2 (the order 1/(4 − 2n) diverges at n = 2).
        return None;
    }
    let method = match profiles {
        RingProfiles::Particles { .. } => "SPH",
        RingProfiles::Mesh { .. } => "grid",
    };
    let analytic = |smoothing: Option<f64>| AnalyticRing {
        sigma0,
        r0,
        width,
        half_extent: truncate * width,
        index,
        rule: GaussLegendre::new(GAUSSIAN_RING_NODES),
        smoothing,
        smoothing_rule: GaussHermite::new(SMOOTHING_NODES),
    };
    // Bins every smoothing width out to where the analytic profile at the end has fallen by
    // ~e^-8: ±(extent + 4 (12 ν t)^½), plus the smoothing.
    let smoothed_bins = |t_end: f64, w: f64| {
        let reach = truncate * width + 4.0 * (12.0 * nu_reference * t_end).sqrt() + 4.0 * w;
        let (lo, hi) = ((r0 - reach).max(0.0), r0 + reach);
        RadialBins::uniform(lo, hi, (((hi - lo) / w).round() as usize).max(4))
    };
    struct Family {
        bins: RadialBins,
        profiles: Vec<Vec<f64>>,
        model: AnalyticRing,
        mass0: f64,
    }
    let mut torque_viscosity = None;
    let (times, position, guiding) = match profiles {
        RingProfiles::Particles { snaps, smoothing } => {
            let t_end = snaps.last()?.time;
            let bins = smoothed_bins(t_end, smoothing);
            let centres = bins.centres();
            let mass0: f64 = snaps.first()?.mass.iter().sum();
            let by_position: Vec<Vec<f64>> = snaps
                .iter()
                .map(|s| smoothed_surface_density(&s.x, &s.y, &s.mass, &centres, smoothing))
                .collect();
            let by_guide = snaps
                .iter()
                .map(|s| {
                    let rg = guiding_centre_radii(gm, &s.x, &s.y, &s.vx, &s.vy);
                    smoothed_radial_density(&rg, &s.mass, &centres, smoothing)
                })
                .collect();
            if snaps.iter().all(|s| s.ax.len() == s.x.len()) {
                torque_viscosity = Some(
                    snaps
                        .iter()
                        .zip(&by_position)
                        .map(|(s, sigma)| {
                            let nu_model = |r: f64| nu_reference * (r / r0).powf(index);
                            core_torque(s, sigma, &centres, gm, r0, width, nu_model)
                        })
                        .collect(),
                );
            }
            (
                snaps.iter().map(|s| s.time).collect::<Vec<f64>>(),
                Family {
                    bins: bins.clone(),
                    profiles: by_position.clone(),
                    model: analytic(Some(smoothing)),
                    mass0,
                },
                Family {
                    bins,
                    profiles: by_guide,
                    model: analytic(Some(smoothing)),
                    mass0,
                },
            )
        }
        RingProfiles::Mesh {
            times,
            edges,
            sigma,
            specific_angular_momentum,
        } => {
            let area: Vec<f64> = edges
                .windows(2)
                .map(|e| std::f64::consts::PI * (e[1] * e[1] - e[0] * e[0]))
                .collect();
            let mass0: f64 = sigma.first()?.iter().zip(&area).map(|(s, a)| s * a).sum();
            let w =
                MESH_SMOOTHING_CELLS * edges.windows(2).map(|e| e[1] - e[0]).fold(0.0, f64::max);
            let bins = smoothed_bins(*times.last()?, w);
            let centres = bins.centres();
            let by_guide = sigma
                .iter()
                .zip(specific_angular_momentum)
                .map(|(s, j)| {
                    let mass: Vec<f64> = s.iter().zip(&area).map(|(s, a)| s * a).collect();
                    let rg: Vec<f64> = j.iter().map(|j| j * j / gm).collect();
                    smoothed_radial_density(&rg, &mass, &centres, w)
                })
                .collect();
            (
                times.to_vec(),
                Family {
                    bins: RadialBins::from_edges(edges.to_vec()),
                    profiles: sigma.to_vec(),
                    model: analytic(None),
                    mass0,
                },
                Family {
                    bins,
                    profiles: by_guide,
                    model: analytic(Some(w)),
                    mass0,
                },
            )
        }
    };
    let measure = |f: &Family| -> ViscosityMeasurement {
        let centres = f.bins.centres();
        let samples: Vec<ProfileSample> = times
            .iter()
            .zip(&f.profiles)
            .map(|(&time, m)| ProfileSample {
                time,
                centres: centres.clone(),
                sigma: m.clone(),
            })
            .collect();
        let model = |r: f64, nu: f64, t: f64| f.model.smoothed(r, nu, t);
        let fit = fit_viscosity(&samples, model, nu_reference);
        let l1 = |nu: f64| -> Vec<f64> {
            times
                .iter()
                .zip(&f.profiles)
                .map(|(&t, m)| {
                    let exact: Vec<f64> = centres.iter().map(|&r| model(r, nu, t)).collect();
                    l1_error(f.bins.edges(), m, &exact, f.mass0)
                })
                .collect()
        };
        match fit {
            Ok(fit) => ViscosityMeasurement {
                l1_predicted: l1(nu_reference),
                l1_fitted: l1(fit.nu),
                nu: fit.nu,
                uncertainty: fit.uncertainty,
                per_snapshot: fit.per_sample,
                residual_rms: fit.residual_rms,
                error: None,
            },
            Err(e) => ViscosityMeasurement {
                l1_predicted: l1(nu_reference),
                l1_fitted: vec![f64::NAN; times.len()],
                nu: f64::NAN,
                uncertainty: f64::NAN,
                per_snapshot: Vec::new(),
                residual_rms: f64::NAN,
                error: Some(e.to_string()),
            },
        }
    };
    Some(RingAnalysis {
        nu_predicted: nu_reference,
        index,
        method,
        position: measure(&position),
        guiding: measure(&guiding),
        torque_viscosity,
        tau: times
            .iter()
            .map(|&t| 12.0 * nu_reference * t / (r0 * r0))
            .collect(),
        times,
        bins: position.bins,
        measured: position.profiles,
        analytic: position.model,
    })
}

/// The viscosity the pair forces apply across a ring's core, at one snapshot.
#[derive(Clone, Copy, Debug)]
pub struct CoreTorque {
    /// `Σ_k Σ_k ν_G,k / ν(R_k) / Σ_k Σ_k`: the Σ-weighted mean of the applied over the compared
    /// viscosity.
    pub ratio: f64,
    /// The least-squares slope of `ln ν_G` against `ln R` over the core bins: the measured n.
    pub index: f64,
}

/// `ν_G,k = G_k / (3π Σ_k R_k² Ω_k)` over the bins `|R − r0| ≤ l`, with `G` the torque through
/// `R_k`: its Σ-weighted ratio to `nu_model` and its log-slope ([`CoreTorque`]).
fn core_torque(
    s: &RingSnapshot,
    sigma: &[f64],
    centres: &[f64],
    gm: f64,
    r0: f64,
    width: f64,
    nu_model: impl Fn(f64) -> f64,
) -> CoreTorque {
    let torque = torque_through_circles(&s.x, &s.y, &s.ax, &s.ay, &s.mass, centres);
    let (mut ratio, mut weight) = (0.0, 0.0);
    let (mut radii, mut applied) = (Vec::new(), Vec::new());
    for ((&r, &g), &sig) in centres.iter().zip(&torque).zip(sigma) {
        if (r - r0).abs() <= width {
            let omega = (gm / (r * r * r)).sqrt();
            let nu_g = g / (3.0 * std::f64::consts::PI * sig * r * r * omega);
            ratio += sig * nu_g / nu_model(r);
            weight += sig;
            radii.push(r);
            applied.push(nu_g);
        }
    }
    CoreTorque {
        ratio: ratio / weight,
        index: log_log_slope(&radii, &applied),
    }
}

impl RingAnalysis {
    /// The analytic Σ(r, t) with viscosity ν, compared like the positional profiles.
    pub fn analytic(&self, r: f64, nu: f64, t: f64) -> f64 {
        self.analytic.smoothed(r, nu, t)
    }

    /// The positional fit's `ν / ν_predicted`.
    pub fn nu_ratio(&self) -> f64 {
        self.position.nu / self.nu_predicted
    }

    /// The guiding-centre fit's `ν / ν_predicted`.
    pub fn guiding_nu_ratio(&self) -> f64 {
        self.guiding.nu / self.nu_predicted
    }

    /// Adds the ring figures to a run summary.
    pub fn push_figures(&self, s: &mut Summary) {
        s.push(
            "nu_predicted",
            self.nu_predicted,
            "L2 T-1",
            if self.index != 0.0 {
                "nu(r0) of the scene's nu(R) = nu(r0) (R/r0)^n (SPH: zeta_a = 8 nu(R_a) / (c h_a))"
            } else if self.method == "SPH" {
                "zeta c h / 8: the continuum shear viscosity of the linear term (Murray 1996, MNRAS 279, 402)"
            } else {
                "the explicit kinematic viscosity of the scene"
            },
        );
        s.push(
            "snapshot_times",
            self.times.clone(),
            "T",
            "time of each snapshot",
        );
        s.push(
            "snapshot_tau",
            self.tau.clone(),
            "1",
            "12 nu_predicted t / r0^2 at each snapshot",
        );
        s.push(
            "peak_surface_density",
            self.measured
                .iter()
                .map(|m| m.iter().copied().fold(0.0, f64::max))
                .collect::<Vec<f64>>(),
            "M L-2",
            "largest measured Sigma at each snapshot",
        );
        s.push(
            "viscosity_index",
            self.index,
            "1",
            "n of the compared nu(R) = nu_predicted (R/r0)^n (0: constant)",
        );
        if let Some(core) = &self.torque_viscosity {
            let ratio: Vec<f64> = core.iter().map(|c| c.ratio).collect();
            let index: Vec<f64> = core.iter().map(|c| c.index).collect();
            s.push(
                "torque.index",
                index.iter().sum::<f64>() / index.len() as f64,
                "1",
                "mean over the snapshots of torque.index_per_snapshot",
            );
            s.push(
                "torque.index_per_snapshot",
                index,
                "1",
                "least-squares slope of ln nu_G against ln R over |R - r0| <= l, nu_G = G / (3 pi Sigma R^2 Omega) with G the torque of the pair forces through R",
            );
            s.push(
                "torque.nu_ratio",
                ratio.iter().sum::<f64>() / ratio.len() as f64,
                "1",
                "mean over the snapshots of torque.nu_ratio_per_snapshot",
            );
            s.push(
                "torque.nu_ratio_per_snapshot",
                ratio,
                "1",
                "the viscosity the pair forces apply, G / (3 pi Sigma R^2 Omega) with G the torque through R, over the compared nu(R), Sigma-weighted over |R - r0| <= l",
            );
        }
        let smoothing = if self.method == "SPH" {
            "both smoothed radially by h"
        } else {
            "azimuthal averages, unsmoothed"
        };
        for (prefix, m, what, l1_what) in [
            (
                "",
                &self.position,
                "Sigma(r)",
                format!("sum |Sigma_{} - Sigma_exact| dA / M0 per snapshot ({smoothing}), exact with nu_predicted", self.method),
            ),
            (
                "guiding.",
                &self.guiding,
                "the mass binned by guiding-centre radius j^2/GM",
                "as l1_error, for the mass binned by guiding-centre radius (smoothed like the analytic profile)".to_string(),
            ),
        ] {
            s.push(
                format!("{prefix}nu_measured"),
                m.nu,
                "L2 T-1",
                format!("least-squares nu >= 0 of the analytic ring solution to {what} (t > 0)"),
            );
            s.push(
                format!("{prefix}nu_ratio"),
                m.nu / self.nu_predicted,
                "1",
                "nu_measured / nu_predicted",
            );
            s.push(
                format!("{prefix}nu_ratio_uncertainty"),
                m.uncertainty / self.nu_predicted,
                "1",
                "standard error of nu_ratio from the scatter of the per-snapshot fits",
            );
            s.push(
                format!("{prefix}nu_ratio_per_snapshot"),
                m.per_snapshot
                    .iter()
                    .map(|nu| nu / self.nu_predicted)
                    .collect::<Vec<f64>>(),
                "1",
                "nu / nu_predicted fitted to each snapshot after the first alone (linearised about the joint fit)",
            );
            if let Some(e) = &m.error {
                s.push(
                    format!("{prefix}nu_fit_error"),
                    e.as_str(),
                    "",
                    "why the nu fit failed",
                );
            }
            s.push(
                format!("{prefix}fit_residual_rms"),
                m.residual_rms,
                "M L-2",
                "RMS residual of the nu fit over all bins and snapshots",
            );
            s.push(
                format!("{prefix}l1_error"),
                m.l1_predicted.clone(),
                "1",
                l1_what,
            );
            s.push(
                format!("{prefix}l1_error_fitted"),
                m.l1_fitted.clone(),
                "1",
                "as l1_error, exact with nu_measured",
            );
        }
    }
}
