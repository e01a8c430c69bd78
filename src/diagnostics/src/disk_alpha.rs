//! The α of a disk measured over a run: the samples of a [`PolarDiskView`] inside the
//! averaging window (and a transient window) fed to [`AlphaAccumulator`]s, and the ring
//! means over an annulus that a run reports — the three α (Shakura–Sunyaev normalised, see
//! [`crate::alpha`]), the stress over the pressure, the viscous α and the angular-momentum
//! budget closed over the annulus. The one path by which a disk about a point mass and a
//! disk in a binary ([`crate::binary_disk`]) are measured.
//!
//! `c² = P/Σ` per cell is the pressure the α are measured against; `α_M`'s zero-torque factor
//! is that of the mesh's inner edge, and `Ω_K` that of the accretor (`gm`).

use std::ops::Range;

use crate::alpha::{
    AlphaAccumulator, AlphaProfiles, AlphaSettings, AngularMomentumBudget, PolarFields, PolarMesh,
    SoundSpeed,
};
use crate::polar_disk_view::{PolarDiskView, cells};

/// What the α of a run need besides its states.
#[derive(Clone, Debug, PartialEq)]
pub struct DiskAlphaSettings {
    /// `G M` of the accretor (length³/time²).
    pub gm: f64,
    /// The averaging window `[t0, t1]` (time).
    pub window: [f64; 2],
    /// A second window, e.g. the disk's adjustment from its initial state, where asked for.
    pub transient_window: Option<[f64; 2]>,
    /// The tidal `∂Φ/∂φ` per cell (row-major `n_r × n_φ`, length²/time² per radian); `None`
    /// about a single star.
    pub tidal_torque: Option<Vec<f64>>,
}

/// The α accumulators of one run and the buffer of `c²`.
#[derive(Clone, Debug)]
pub struct DiskAlphaSampler {
    mesh: PolarMesh,
    gm: f64,
    torque: Option<Vec<f64>>,
    main: AlphaAccumulator,
    transient: Option<AlphaAccumulator>,
    last_sample: Option<f64>,
    c2: Vec<f64>,
}

impl DiskAlphaSampler {
    /// The sampler of states on `mesh`.
    ///
    /// # Panics
    /// If a window has `t0 > t1`, or the torque is not one value per cell.
    pub fn new(mesh: PolarMesh, settings: DiskAlphaSettings) -> Self {
        let [t0, t1] = settings.window;
        if let Some(t) = &settings.tidal_torque {
            assert_eq!(t.len(), mesh.cells(), "one tidal torque per cell");
        }
        Self {
            main: AlphaAccumulator::new(mesh.clone()).with_window(t0, t1),
            transient: settings
                .transient_window
                .map(|[a, b]| AlphaAccumulator::new(mesh.clone()).with_window(a, b)),
            last_sample: None,
            gm: settings.gm,
            torque: settings.tidal_torque,
            c2: vec![0.0; mesh.cells()],
            mesh,
        }
    }

    /// The mesh.
    pub fn mesh(&self) -> &PolarMesh {
        &self.mesh
    }

    /// `G M` of the accretor.
    pub fn gm(&self) -> f64 {
        self.gm
    }

    /// The main averaging window `[t0, t1]`.
    pub fn window(&self) -> [f64; 2] {
        let (t0, t1) = self.main.window();
        [t0, t1]
    }

    /// The transient window, where set.
    pub fn transient_window(&self) -> Option<[f64; 2]> {
        self.transient.as_ref().map(|a| {
            let (t0, t1) = a.window();
            [t0, t1]
        })
    }

    /// Whether a state at `time` would be sampled (inside a window, after the last one), so
    /// that a caller need not build a view that [`DiskAlphaSampler::sample`] would ignore.
    pub fn wants(&self, time: f64) -> bool {
        let in_window =
            self.main.in_window(time) || self.transient.as_ref().is_some_and(|a| a.in_window(time));
        in_window && self.last_sample.is_none_or(|t| t < time)
    }

    /// Adds the state at `time` if [`DiskAlphaSampler::wants`] it; returns whether the main
    /// window took it.
    ///
    /// # Panics
    /// If the view is not on this sampler's mesh, or as [`AlphaAccumulator::add`].
    pub fn sample(&mut self, time: f64, view: &PolarDiskView<'_>) -> bool {
        if !self.wants(time) {
            return false;
        }
        view.check();
        assert!(
            *view.mesh == self.mesh,
            "DiskAlphaSampler: the view is on another mesh"
        );
        let (sigma, pressure) = (cells(&view.sigma), cells(&view.pressure));
        for ((c2, p), s) in self.c2.iter_mut().zip(pressure).zip(sigma) {
            *c2 = p / s;
        }
        let polar = PolarFields {
            sigma,
            v_r: cells(&view.v_r),
            v_phi: cells(&view.v_phi),
            sound_speed: SoundSpeed::SquaredPerCell(&self.c2),
            potential_phi_derivative: self.torque.as_deref(),
            kinematic_viscosity: view.kinematic_viscosity.as_ref().map(cells),
        };
        if let Some(transient) = &mut self.transient {
            transient.add(time, &polar);
        }
        self.last_sample = Some(time);
        self.main.add(time, &polar)
    }

    /// `G M` of the accretor and the zero-torque radius at the mesh's inner edge.
    pub fn settings(&self) -> AlphaSettings {
        AlphaSettings {
            gm: self.gm,
            zero_torque_radius: Some(self.mesh.edges()[0]),
        }
    }

    /// The main window's profiles, `None` before the first sample.
    pub fn profiles(&self) -> Option<AlphaProfiles> {
        self.main.profiles(&self.settings())
    }

    /// The transient window's profiles, where it holds two samples or more.
    pub fn transient_profiles(&self) -> Option<AlphaProfiles> {
        self.transient
            .as_ref()
            .filter(|a| a.samples() >= 2)
            .and_then(|a| a.profiles(&self.settings()))
    }
}

/// The rows whose centres lie in `[r1, r2]` (an empty range at the end if none).
pub fn rows_within(radius: &[f64], [r1, r2]: [f64; 2]) -> Range<usize> {
    let start = radius.iter().position(|&r| r >= r1).unwrap_or(radius.len());
    let end = radius
        .iter()
        .rposition(|&r| r <= r2)
        .map_or(start, |e| e + 1);
    start..end.max(start)
}

/// The mean of `v` over `rows` (`NaN` for none).
pub fn ring_mean(v: &[f64], rows: &Range<usize>) -> f64 {
    rows.clone().map(|i| v[i]).sum::<f64>() / rows.len() as f64
}

/// The ring means over an annulus of the window-averaged α profiles (dimensionless unless
/// stated).
#[derive(Clone, Debug, PartialEq)]
pub struct AnnulusAlpha {
    /// The Reynolds-stress α_R.
    pub alpha_reynolds: f64,
    /// The mass-flux α_M.
    pub alpha_mass_flux: f64,
    /// The angular-momentum-flux α_J.
    pub alpha_angular_momentum: f64,
    /// `⟨Σ δv_r δv_φ⟩/⟨Σ c²⟩ = (3/2) α_R`.
    pub reynolds_stress_over_pressure: f64,
    /// The viscous α of an explicit viscosity, where measured.
    pub alpha_viscous: Option<f64>,
    /// `Ṁ` (mass/time, > 0 inflow).
    pub mass_inflow_rate: f64,
    /// The angular-momentum budget closed over the annulus, where the profiles allow it.
    pub budget: Option<AnnulusBudget>,
}

/// The angular-momentum budget of an annulus ([`AngularMomentumBudget`] with its reference at
/// the annulus's inner edge), its terms as α.
#[derive(Clone, Debug, PartialEq)]
pub struct AnnulusBudget {
    /// Ring mean of `|residual|` over ring mean of `|Ṁ l + C|`.
    pub closure: f64,
    /// Ring means of the advective, storage and residual terms as α.
    pub advective: f64,
    /// See `advective`.
    pub storage: f64,
    /// See `advective`.
    pub residual: f64,
    /// The advective term per ring, as an α.
    pub advective_profile: Vec<f64>,
    /// The residual per ring, as an α.
    pub residual_profile: Vec<f64>,
}

impl AnnulusAlpha {
    /// The ring means of `alpha` over `rows`; `None` for an empty annulus.
    pub fn over(alpha: &AlphaProfiles, rows: &Range<usize>) -> Option<Self> {
        if rows.is_empty() {
            return None;
        }
        let budget = AngularMomentumBudget::new(alpha, rows.start).map(|b| AnnulusBudget {
            closure: b.closure(rows.clone()),
            advective: ring_mean(&b.as_alpha(&b.advective), rows),
            storage: ring_mean(&b.as_alpha(&b.storage), rows),
            residual: ring_mean(&b.as_alpha(&b.residual), rows),
            advective_profile: b.as_alpha(&b.advective),
            residual_profile: b.as_alpha(&b.residual),
        });
        Some(Self {
            alpha_reynolds: ring_mean(&alpha.alpha_reynolds, rows),
            alpha_mass_flux: ring_mean(&alpha.alpha_mass_flux, rows),
            alpha_angular_momentum: ring_mean(&alpha.alpha_angular_momentum, rows),
            reynolds_stress_over_pressure: ring_mean(&alpha.reynolds_stress_over_pressure, rows),
            alpha_viscous: alpha.alpha_viscous.as_ref().map(|a| ring_mean(a, rows)),
            mass_inflow_rate: ring_mean(&alpha.mass_flux, rows),
            budget,
        })
    }
}

/// What a disk about a point mass measured over its annulus.
#[derive(Clone, Debug, PartialEq)]
pub struct DiskAlphaFigures {
    /// The averaging window.
    pub window: [f64; 2],
    /// The annulus.
    pub annulus: [f64; 2],
    /// The window-averaged profiles.
    pub alpha: AlphaProfiles,
    /// Their ring means over the annulus (`None` if it holds no ring).
    pub outer: Option<AnnulusAlpha>,
    /// The window's length in orbital periods at the annulus's outer edge (or the mesh's,
    /// if nearer).
    pub window_orbits: f64,
}

impl DiskAlphaSampler {
    /// The figures of a disk about a point mass over `annulus`; `None` before a sample.
    pub fn disk_figures(&self, annulus: [f64; 2]) -> Option<DiskAlphaFigures> {
        let alpha = self.profiles()?;
        let window = self.window();
        let rows = rows_within(&alpha.radius, annulus);
        let edges = self.mesh.edges();
        let r = annulus[1].min(edges[edges.len() - 1]);
        let orbit = 2.0 * std::f64::consts::PI * (r * r * r / self.gm).sqrt();
        Some(DiskAlphaFigures {
            window,
            annulus,
            outer: AnnulusAlpha::over(&alpha, &rows),
            alpha,
            window_orbits: (window[1] - window[0]) / orbit,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_within_picks_the_centres_inside() {
        let r = [0.1, 0.2, 0.3, 0.4, 0.5];
        assert_eq!(rows_within(&r, [0.15, 0.4]), 1..4);
        assert_eq!(rows_within(&r, [0.6, 0.9]), 5..5);
    }
}
