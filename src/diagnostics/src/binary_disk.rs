//! The time-averaged measurement of a disk in a binary, from the states of a run on a polar
//! mesh about the primary ([`PolarDiskView`]): the three α (Reynolds stress, mass flux,
//! angular-momentum flux; Ju, Stone & Zhu 2016, ApJ 823, 81) and the angular-momentum budget
//! ([`crate::disk_alpha`]), the azimuthal modes of Σ (`A_m(r)`, m = 0…8), the pitch angle of
//! the m = 2 spiral beside its linear WKB value, the disk radius beside the binary's 3:1
//! resonance and truncation radii, the m = 3 amplitude at `r₃₁` and the mass beyond it, the
//! disk eccentricity from the m = 1 mode and from the mass-weighted eccentricity vector,
//! and whether the run reached a quasi-steady state with a pattern stationary in the binary
//! frame. Solver-neutral: the grid offers its cells, a particle code its particles binned
//! onto a polar mesh.
//!
//! [`BinaryDiskAccumulator::sample`] takes the states a run offers (about 200, evenly spaced
//! in time); those inside `[window]` are averaged with equal weights (the trapezoidal rule of
//! the α accumulator for the α moments). The figures are reported over an annulus: the given
//! one, or the outer disk `[0.5, 0.9] r_d` with `r_d` the radius where the window-averaged
//! `⟨Σ⟩` falls to `edge_fraction` of its peak.

use std::f64::consts::PI;
use std::ops::Range;

use num_complex::Complex64;
use roche_potential::{Binary, TidalField};

use crate::alpha::{
    AlphaProfiles, DiskRadii, PolarMesh, binary_tidal_phi_derivative, tidal_field_phi_derivative,
};
use crate::azimuthal_modes::{
    AzimuthalFourier, DiscEccentricity, LogSpiralFit, ModeSpectrum, fit_log_spiral,
    polar_disc_eccentricity, unwrap_phase, wkb_tan_pitch_keplerian,
};
use crate::disk_alpha::{
    AnnulusAlpha, DiskAlphaSampler, DiskAlphaSettings, ring_mean, rows_within,
};
use crate::line_fit::line_fit;
use crate::polar_disk_view::{PolarDiskView, cells};
use crate::steadiness::Steadiness;

/// Highest azimuthal order measured.
pub const M_MAX: usize = 8;

/// A quasi-steady window: the disk mass and the m = 2 strength of the annulus change by
/// less than this fraction between the window's halves, along the window's straight-line
/// trend, and between the last quarter and the whole window.
pub const STEADY_CHANGE: f64 = 0.1;

/// What the measurement of a binary disk needs besides its states.
#[derive(Clone, Debug, PartialEq)]
pub struct BinaryDiskSettings {
    /// The binary (the mesh is about its primary, in its frame).
    pub binary: Binary,
    /// The azimuthal orders of the tide the run keeps (`None`: the full Roche potential),
    /// for the tidal torque of the budget.
    pub tidal_modes: Option<Vec<usize>>,
    /// The averaging window `[t0, t1]` (time).
    pub window: [f64; 2],
    /// The transient window, where asked for.
    pub transient_window: Option<[f64; 2]>,
    /// The annulus of the reported figures (`None`: `[0.5, 0.9] r_d`).
    pub annulus: Option<[f64; 2]>,
    /// The fraction of the peak `⟨Σ⟩` that marks the disk's edge `r_d`.
    pub edge_fraction: f64,
    /// `c² Σ / P` of the gas: γ for an adiabatic gas, 1 for an isothermal one.
    pub sound_speed_factor: f64,
}

/// The samples of one run and what they add up to.
#[derive(Debug)]
pub struct BinaryDiskAccumulator {
    settings: BinaryDiskSettings,
    alpha: DiskAlphaSampler,
    fourier: AzimuthalFourier,
    times: Vec<f64>,
    spectra: Vec<ModeSpectrum>,
    /// Per sample, per ring: the mass-weighted eccentricity vector and mass of the ring.
    ring_eccentricity: Vec<Vec<DiscEccentricity>>,
}

/// The α of the transient window and that window.
#[derive(Clone, Debug, PartialEq)]
pub struct TransientAlpha {
    /// The window `[t0, t1]`.
    pub window: [f64; 2],
    /// Its α profiles.
    pub profiles: AlphaProfiles,
    /// Their ring means over the annulus (`None` if it holds no ring).
    pub outer: Option<AnnulusAlpha>,
}

/// What a binary disk measured over its run (lengths in the binary's units, angles in
/// radians).
#[derive(Clone, Debug, PartialEq)]
pub struct BinaryDiskFigures {
    /// The averaging window `[t0, t1]`.
    pub window: [f64; 2],
    /// The states averaged in it.
    pub samples: usize,
    /// The sample times.
    pub times: Vec<f64>,
    /// Cell centres of the rings.
    pub radius: Vec<f64>,
    /// The window-averaged α profiles (and `⟨Σ⟩`, `⟨P⟩` per ring).
    pub alpha: AlphaProfiles,
    /// The transient window's α, where set and sampled twice or more.
    pub transient: Option<TransientAlpha>,
    /// `A_m(r) = ⟨|c_m|²⟩^{1/2} / ⟨c_0⟩` per ring for m = 0…[`M_MAX`] (`[m][ring]`; `A_0 ≥ 1`
    /// measures the fluctuation of the ring mean over the window).
    pub mode_amplitude: Vec<Vec<f64>>,
    /// The disk radius and the binary's radii.
    pub radii: DiskRadii,
    /// The annulus of the figures below.
    pub annulus: [f64; 2],
    /// `A_3` at `r₃₁` (linear in r between the ring centres; `None` off the mesh).
    pub m3_amplitude_at_resonance_31: Option<f64>,
    /// The window-averaged mass beyond `r₃₁` on the mesh (mass).
    pub mass_beyond_resonance_31: f64,
    /// That mass over the mesh's window-averaged mass.
    pub mass_fraction_beyond_resonance_31: f64,
    /// The figures of the annulus, `None` if it holds no ring.
    pub outer: Option<AnnulusFigures>,
}

/// The figures over the annulus (and the disk inside its outer edge).
#[derive(Clone, Debug, PartialEq)]
pub struct AnnulusFigures {
    /// The mass inside the annulus's outer edge over the window.
    pub disk_mass: Steadiness,
    /// The m = 2 strength (ring mean of `|c_2|/c_0` over the annulus) over the window.
    pub m2_strength: Steadiness,
    /// Whether both hold to [`STEADY_CHANGE`].
    pub quasi_steady: bool,
    /// The turn of the m = 2 pattern over the window (straight-line fit of its rotation
    /// from the window-mean pattern; radians).
    pub m2_pattern_drift: f64,
    /// The rms scatter of that rotation about the fit (radians).
    pub m2_pattern_scatter: f64,
    /// The m in 1…8 with the most power `⟨|c_m|²⟩/⟨c_0⟩²` in the annulus.
    pub dominant_mode: usize,
    /// The m = 2 share of the non-axisymmetric power.
    pub m2_power_fraction: f64,
    /// Ring mean of `⟨|c_m|²⟩/⟨c_0⟩²` for m = 1…8.
    pub mode_power: Vec<f64>,
    /// Ring mean of `A_m` for m = 1…8.
    pub mode_amplitude: Vec<f64>,
    /// `v_K / c` at the annulus's mid radius (geometric mean of its edges).
    pub mach_number: f64,
    /// The log-spiral fit of the m = 2 crest (three rings or more).
    pub spiral: Option<LogSpiralFit>,
    /// The linear WKB pitch angle of an m = 2 wave with pattern speed Ω_orb at the mid
    /// radius (radians), where the wave propagates.
    pub pitch_wkb: Option<f64>,
    /// The α over the annulus.
    pub alpha: AnnulusAlpha,
    /// α_M over `[0.2, 0.4] r_d`, where that holds a ring.
    pub alpha_mass_flux_inner: Option<f64>,
    /// The final state's mass-weighted eccentricity vector inside the annulus's outer edge.
    pub eccentricity: DiscEccentricity,
    /// The final state's global m = 1 strength `A_1` there.
    pub m1_strength: f64,
    /// `e = |Σ m e_vec| / Σ m` inside the annulus's outer edge at each sample.
    pub eccentricity_history: Vec<f64>,
    /// The window mean of that e.
    pub eccentricity_window_mean: f64,
    /// The window mean of the global `A_1` there.
    pub m1_strength_window_mean: f64,
}

impl BinaryDiskAccumulator {
    /// The measurement of states on `mesh` (about the primary, in the binary frame); `None`
    /// if the mesh has too few azimuthal cells for m = [`M_MAX`] (`n_φ < 2 M_MAX + 2`).
    pub fn new(mesh: PolarMesh, settings: BinaryDiskSettings) -> Option<Self> {
        if mesh.n_phi() < 2 * M_MAX + 2 {
            return None;
        }
        let torque = match &settings.tidal_modes {
            Some(keep) => tidal_field_phi_derivative(
                &TidalField::new(&settings.binary, keep.iter().copied()),
                &mesh,
                0.0,
            ),
            None => binary_tidal_phi_derivative(&settings.binary, &mesh, 0.0),
        };
        let alpha = DiskAlphaSampler::new(
            mesh.clone(),
            DiskAlphaSettings {
                gm: settings.binary.m1(),
                window: settings.window,
                transient_window: settings.transient_window,
                tidal_torque: Some(torque),
            },
        );
        Some(Self {
            fourier: AzimuthalFourier::with_m_max(mesh.n_phi(), M_MAX),
            alpha,
            settings,
            times: Vec::new(),
            spectra: Vec::new(),
            ring_eccentricity: Vec::new(),
        })
    }

    /// The mesh.
    pub fn mesh(&self) -> &PolarMesh {
        self.alpha.mesh()
    }

    /// Whether a state at `time` would be sampled (inside a window, after the last one).
    pub fn wants(&self, time: f64) -> bool {
        self.alpha.wants(time)
    }

    /// Adds the state at `time` if [`BinaryDiskAccumulator::wants`] it.
    ///
    /// # Panics
    /// If the view is not on this accumulator's mesh.
    pub fn sample(&mut self, time: f64, view: &PolarDiskView<'_>) {
        if self.alpha.sample(time, view) {
            let sigma = cells(&view.sigma);
            self.times.push(time);
            self.spectra.push(self.fourier.spectrum(sigma));
            self.ring_eccentricity.push(ring_eccentricities(
                self.settings.binary.m1(),
                self.alpha.mesh(),
                view,
            ));
        }
    }

    /// The window's figures; `last` is the final state (for its eccentricity). `None` if
    /// the window holds fewer than two samples.
    ///
    /// # Panics
    /// If `last` is not on this accumulator's mesh.
    pub fn finish(&self, last: &PolarDiskView<'_>) -> Option<BinaryDiskFigures> {
        let alpha = self.alpha.profiles()?;
        if self.spectra.len() < 2 {
            return None;
        }
        let mesh = self.alpha.mesh();
        let radius = mesh.centres().to_vec();
        let edges = mesh.edges();
        let n_r = radius.len();
        let samples = self.spectra.len() as f64;

        // Window means of c_m and of |c_m|².
        let mut mean = vec![[Complex64::new(0.0, 0.0); M_MAX + 1]; n_r];
        let mut power = vec![[0.0; M_MAX + 1]; n_r];
        for s in &self.spectra {
            for i in 0..n_r {
                for (m, c) in s.row(i).iter().enumerate() {
                    mean[i][m] += c / samples;
                    power[i][m] += c.norm_sqr() / samples;
                }
            }
        }
        let mode_amplitude: Vec<Vec<f64>> = (0..=M_MAX)
            .map(|m| {
                (0..n_r)
                    .map(|i| power[i][m].sqrt() / mean[i][0].re)
                    .collect()
            })
            .collect();

        let radii = DiskRadii::new(
            &self.settings.binary,
            &radius,
            &alpha.sigma,
            self.settings.edge_fraction,
        );
        let disk = radii.disk.unwrap_or(edges[n_r]);
        let annulus = self.settings.annulus.unwrap_or([0.5 * disk, 0.9 * disk]);
        let rows = rows_within(&radius, annulus);
        let transient = self
            .alpha
            .transient_profiles()
            .zip(self.alpha.transient_window())
            .map(|(profiles, window)| TransientAlpha {
                window,
                outer: AnnulusAlpha::over(&profiles, &rows),
                profiles,
            });
        let (beyond, fraction) = mass_beyond(edges, &alpha.sigma, radii.resonance_31);
        let outer = (!rows.is_empty()).then(|| {
            self.annulus_figures(
                &alpha,
                &mean,
                &power,
                &mode_amplitude,
                disk,
                annulus,
                &rows,
                last,
            )
        });
        Some(BinaryDiskFigures {
            window: self.alpha.window(),
            samples: self.spectra.len(),
            times: self.times.clone(),
            m3_amplitude_at_resonance_31: interpolate(
                &radius,
                &mode_amplitude[3],
                radii.resonance_31,
            ),
            mass_beyond_resonance_31: beyond,
            mass_fraction_beyond_resonance_31: fraction,
            radius,
            alpha,
            transient,
            mode_amplitude,
            radii,
            annulus,
            outer,
        })
    }

    #[allow(clippy::too_many_arguments)]
    fn annulus_figures(
        &self,
        alpha: &AlphaProfiles,
        mean: &[[Complex64; M_MAX + 1]],
        power: &[[f64; M_MAX + 1]],
        mode_amplitude: &[Vec<f64>],
        disk: f64,
        annulus: [f64; 2],
        rows: &Range<usize>,
        last: &PolarDiskView<'_>,
    ) -> AnnulusFigures {
        let mesh = self.alpha.mesh();
        let radius = mesh.centres();
        let edges = mesh.edges();
        let n_r = radius.len();
        let inner_rows = rows_within(radius, [0.2 * disk, 0.4 * disk]);

        // Quasi-steady: the disk mass and the annulus's m = 2 strength over the window. The
        // strength is the rings' mean relative amplitude, and the pattern's turn in the
        // binary frame its least-squares rotation from the window-mean pattern: both per
        // ring, so the winding of the spiral does not cancel them.
        let disk_rows = 0..rows.end;
        let reference: Vec<Complex64> = rows.clone().map(|i| mean[i][2] / mean[i][0].re).collect();
        let history: Vec<(f64, f64, f64)> = self
            .spectra
            .iter()
            .map(|s| {
                let mass = s.global_mode(edges, disk_rows.clone(), 1).mass;
                (
                    mass,
                    s.ring_mean_amplitude(rows.clone(), 2),
                    s.pattern_rotation(&reference, rows.clone(), 2),
                )
            })
            .collect();
        let mass: Vec<f64> = history.iter().map(|h| h.0).collect();
        let strength: Vec<f64> = history.iter().map(|h| h.1).collect();
        let disk_mass = Steadiness::of(&self.times, &mass);
        let m2_strength = Steadiness::of(&self.times, &strength);
        // The pattern's drift in the binary frame: a straight-line fit of its rotation from
        // the window-mean pattern (unwrapped in time, period π) against time.
        let rotation: Vec<f64> = history.iter().map(|h| h.2).collect();
        let unwrapped = unwrap_phase(&rotation, 2);
        let drift = line_fit(&self.times, &unwrapped);
        let duration = self.times[self.times.len() - 1] - self.times[0];

        // Which order dominates the non-axisymmetric power of the annulus.
        let band: Vec<f64> = (1..=M_MAX)
            .map(|m| {
                rows.clone()
                    .map(|i| power[i][m] / (mean[i][0].re * mean[i][0].re))
                    .sum::<f64>()
            })
            .collect();
        let total: f64 = band.iter().sum();
        let dominant_mode = (0..M_MAX)
            .max_by(|&a, &b| band[a].total_cmp(&band[b]))
            .map_or(0, |k| k + 1);

        // The m = 2 spiral: its crest longitude from the window-mean c_2, fitted by a
        // logarithmic spiral over the annulus.
        let crest: Vec<f64> = rows.clone().map(|i| -mean[i][2].arg() / 2.0).collect();
        let spiral = (rows.len() >= 3).then(|| fit_log_spiral(&radius[rows.clone()], &crest, 2));
        let r_mid = (annulus[0] * annulus[1]).sqrt();
        let i_mid = (0..n_r)
            .min_by(|&a, &b| {
                (radius[a] - r_mid)
                    .abs()
                    .total_cmp(&(radius[b] - r_mid).abs())
            })
            .unwrap_or(0);
        // The sound speed of the waves: c² = γ ⟨P⟩/⟨Σ⟩ (adiabatic), ⟨P⟩/⟨Σ⟩ (isothermal).
        let c_mid =
            (self.settings.sound_speed_factor * alpha.pressure[i_mid] / alpha.sigma[i_mid]).sqrt();
        let gm = self.settings.binary.m1();
        let v_k = (gm / radius[i_mid]).sqrt();
        let pitch_wkb = wkb_tan_pitch_keplerian(2, gm, radius[i_mid], c_mid, 1.0).map(f64::atan);

        // Eccentricity inside the annulus's outer edge: of the final state from the cells'
        // orbits and from the m = 1 mode, and over the window.
        last.check();
        assert!(
            *last.mesh == *mesh,
            "BinaryDiskAccumulator: the last state is on another mesh"
        );
        let n_phi = mesh.n_phi();
        let cells_inside = disk_rows.end * n_phi;
        let eccentricity = polar_disc_eccentricity(
            gm,
            &radius[disk_rows.clone()],
            &edges[..=disk_rows.end],
            &cells(&last.sigma)[..cells_inside],
            &cells(&last.v_r)[..cells_inside],
            &cells(&last.v_phi)[..cells_inside],
        );
        let m1 = |s: &ModeSpectrum| s.global_mode(edges, disk_rows.clone(), 1).strength;
        let eccentricity_history: Vec<f64> = self
            .ring_eccentricity
            .iter()
            .map(|rings| combined_eccentricity(&rings[disk_rows.clone()]))
            .collect();
        let count = self.spectra.len() as f64;
        AnnulusFigures {
            quasi_steady: disk_mass.holds(STEADY_CHANGE) && m2_strength.holds(STEADY_CHANGE),
            disk_mass,
            m2_strength,
            m2_pattern_drift: drift.slope * duration,
            m2_pattern_scatter: drift.rms,
            dominant_mode,
            m2_power_fraction: band[1] / total,
            mode_power: band.iter().map(|b| b / rows.len() as f64).collect(),
            mode_amplitude: (1..=M_MAX)
                .map(|m| ring_mean(&mode_amplitude[m], rows))
                .collect(),
            mach_number: v_k / c_mid,
            spiral,
            pitch_wkb,
            alpha: AnnulusAlpha::over(alpha, rows).expect("the annulus holds a ring"),
            alpha_mass_flux_inner: (!inner_rows.is_empty())
                .then(|| ring_mean(&alpha.alpha_mass_flux, &inner_rows)),
            eccentricity,
            m1_strength: self.spectra.last().map_or(f64::NAN, m1),
            eccentricity_window_mean: eccentricity_history.iter().sum::<f64>() / count,
            eccentricity_history,
            m1_strength_window_mean: self.spectra.iter().map(m1).sum::<f64>() / count,
        }
    }
}

/// Each ring's mass-weighted eccentricity vector and mass ([`polar_disc_eccentricity`] of
/// the ring alone).
fn ring_eccentricities(
    gm: f64,
    mesh: &PolarMesh,
    view: &PolarDiskView<'_>,
) -> Vec<DiscEccentricity> {
    let (centres, edges) = (mesh.centres(), mesh.edges());
    (0..mesh.n_r())
        .map(|i| {
            polar_disc_eccentricity(
                gm,
                &centres[i..=i],
                &edges[i..=i + 1],
                view.sigma.row(i).to_slice().expect("contiguous rows"),
                view.v_r.row(i).to_slice().expect("contiguous rows"),
                view.v_phi.row(i).to_slice().expect("contiguous rows"),
            )
        })
        .collect()
}

/// `|Σ m e_vec| / Σ m` of rings given by their mean vectors and masses.
fn combined_eccentricity(rings: &[DiscEccentricity]) -> f64 {
    let (mut ex, mut ey, mut mass) = (0.0, 0.0, 0.0);
    for r in rings {
        ex += r.mass * r.vector[0];
        ey += r.mass * r.vector[1];
        mass += r.mass;
    }
    ex.hypot(ey) / mass
}

/// The mass of the ring profile `sigma` (on `edges`) beyond `r`, counting the part of the
/// ring that straddles it by area, and that mass over the whole.
fn mass_beyond(edges: &[f64], sigma: &[f64], r: f64) -> (f64, f64) {
    let (mut beyond, mut total) = (0.0, 0.0);
    for (i, s) in sigma.iter().enumerate() {
        let (r0, r1) = (edges[i], edges[i + 1]);
        total += s * PI * (r1 * r1 - r0 * r0);
        let from = r0.max(r);
        if from < r1 {
            beyond += s * PI * (r1 * r1 - from * from);
        }
    }
    (beyond, beyond / total)
}

/// `values` at `r`, linear between the `radius` points; `None` outside them.
fn interpolate(radius: &[f64], values: &[f64], r: f64) -> Option<f64> {
    let k = radius.windows(2).position(|w| w[0] <= r && r <= w[1])?;
    let t = (r - radius[k]) / (radius[k + 1] - radius[k]);
    Some(values[k] + t * (values[k + 1] - values[k]))
}

#[cfg(test)]
mod tests {
    use super::*;
    use ndarray::ArrayView2;

    const EPS2: f64 = 0.2;
    const EPS3: f64 = 0.06;
    const PITCH_DEGREES: f64 = 20.0;
    const SOUND_SPEED: f64 = 0.05;

    /// A planted disk on a log-polar mesh about the primary of a q = 0.25 binary:
    /// `Σ = r⁻¹ [1 + ε₂ cos 2(φ − φ_c(r) − Ω_p t) + ε₃ cos 3φ]` with the logarithmic crest
    /// `φ_c = −cot(20°) ln r` (trailing), `P = c² Σ`, and each cell on the Kepler orbit of
    /// eccentricity `e` with periastron on +x through its centre
    /// (`v_r = (GM/p)^½ e sin φ`, `v_φ = (GM/p)^½ (1 + e cos φ)`, `p = r (1 + e cos φ)`).
    struct Planted {
        mesh: PolarMesh,
        binary: Binary,
        eccentricity: f64,
        pattern_speed: f64,
    }

    impl Planted {
        fn new(eccentricity: f64, pattern_speed: f64) -> Self {
            Self {
                mesh: PolarMesh::logarithmic(0.05, 0.5, 48, 64),
                binary: Binary::new(0.25).unwrap(),
                eccentricity,
                pattern_speed,
            }
        }

        fn fields(&self, t: f64) -> [Vec<f64>; 4] {
            let gm = self.binary.m1();
            let cot = 1.0 / PITCH_DEGREES.to_radians().tan();
            let n = self.mesh.cells();
            let (mut s, mut vr, mut vp, mut p) =
                (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
            for (i, &r) in self.mesh.centres().iter().enumerate() {
                for k in 0..self.mesh.n_phi() {
                    let phi = self.mesh.phi(k);
                    let crest = -cot * r.ln() + self.pattern_speed * t;
                    let c = i * self.mesh.n_phi() + k;
                    s[c] =
                        (1.0 + EPS2 * (2.0 * (phi - crest)).cos() + EPS3 * (3.0 * phi).cos()) / r;
                    p[c] = SOUND_SPEED * SOUND_SPEED * s[c];
                    let e = self.eccentricity;
                    let h = (gm / (r * (1.0 + e * phi.cos()))).sqrt();
                    vr[c] = h * e * phi.sin();
                    vp[c] = h * (1.0 + e * phi.cos());
                }
            }
            [s, vr, vp, p]
        }

        /// Twenty states evenly spaced over `[0, 10]`, measured over the annulus [0.1, 0.3].
        fn measure(&self) -> BinaryDiskFigures {
            let settings = BinaryDiskSettings {
                binary: self.binary,
                tidal_modes: None,
                window: [0.0, 10.0],
                transient_window: None,
                annulus: Some([0.1, 0.3]),
                edge_fraction: 0.01,
                sound_speed_factor: 1.0,
            };
            let mut acc = BinaryDiskAccumulator::new(self.mesh.clone(), settings).unwrap();
            let shape = (self.mesh.n_r(), self.mesh.n_phi());
            let mut last = None;
            for j in 0..20 {
                let t = 10.0 * j as f64 / 19.0;
                let f = self.fields(t);
                let v = |x: &[f64]| ArrayView2::from_shape(shape, x).unwrap().to_owned();
                let (s, vr, vp, p) = (v(&f[0]), v(&f[1]), v(&f[2]), v(&f[3]));
                let view = PolarDiskView {
                    mesh: &self.mesh,
                    sigma: s.view(),
                    v_r: vr.view(),
                    v_phi: vp.view(),
                    pressure: p.view(),
                    kinematic_viscosity: None,
                };
                acc.sample(t, &view);
                last = Some((s, vr, vp, p));
            }
            let (s, vr, vp, p) = last.unwrap();
            acc.finish(&PolarDiskView {
                mesh: &self.mesh,
                sigma: s.view(),
                v_r: vr.view(),
                v_phi: vp.view(),
                pressure: p.view(),
                kinematic_viscosity: None,
            })
            .unwrap()
        }
    }

    #[test]
    fn a_planted_stationary_spiral_is_measured() {
        let f = Planted::new(0.0, 0.0).measure();
        let o = f.outer.as_ref().expect("the annulus holds rings");
        // A single harmonic sampled at 64 azimuths: the DFT is exact, A_2 = ε₂/2 and
        // A_3 = ε₃/2 in every ring to round-off (1e-12), and m = 2 carries the non-axisymmetric
        // power but ε₃² / (ε₂² + ε₃²).
        assert!(
            (o.mode_amplitude[1] - EPS2 / 2.0).abs() < 1e-12,
            "{:?}",
            o.mode_amplitude
        );
        assert!((o.mode_amplitude[2] - EPS3 / 2.0).abs() < 1e-12);
        assert_eq!(o.dominant_mode, 2);
        let share = EPS2 * EPS2 / (EPS2 * EPS2 + EPS3 * EPS3);
        assert!((o.m2_power_fraction - share).abs() < 1e-12);
        let a3 = f
            .m3_amplitude_at_resonance_31
            .expect("r31 = 0.43 lies on the mesh");
        assert!((a3 - EPS3 / 2.0).abs() < 1e-12);
        // The crest lies exactly on the log spiral at the ring centres: the fit returns the
        // planted 20° (trailing) to round-off of the unwrapping (1e-9 deg).
        let spiral = o.spiral.expect("three rings or more");
        assert!((spiral.pitch.pitch.to_degrees() - PITCH_DEGREES).abs() < 1e-9);
        assert_eq!(spiral.pitch.winding, crate::Winding::Trailing);
        // Stationary in the binary frame and steady.
        assert!(o.m2_pattern_drift.abs() < 1e-12 && o.quasi_steady);
        // Circular Kepler orbits through the cell centres: e = 0 to round-off.
        assert!(o.eccentricity.eccentricity < 1e-12 && o.eccentricity_window_mean < 1e-12);
        // v_K / c at the ring nearest the annulus's geometric mid radius.
        let mid = (0.1f64 * 0.3).sqrt();
        let i = (0..48)
            .min_by(|&a, &b| {
                (f.radius[a] - mid)
                    .abs()
                    .total_cmp(&(f.radius[b] - mid).abs())
            })
            .unwrap();
        let mach = (f.radius[i].recip() * Binary::new(0.25).unwrap().m1()).sqrt() / SOUND_SPEED;
        assert!((o.mach_number / mach - 1.0).abs() < 1e-12);
        // The mass beyond r31 of Σ = 1/r: 2π (r_out − r31), to 1.5% (the ring means are the
        // centre values, and the ring that r31 cuts counts its part by area: both errors are
        // of the order of the slope of Σ across one of the ~3 rings beyond r31, ≤ 1%).
        let r31 = f.radii.resonance_31;
        let exact = 2.0 * PI * (0.5 - r31);
        assert!((f.mass_beyond_resonance_31 / exact - 1.0).abs() < 0.015);
    }

    #[test]
    fn a_turning_pattern_drifts_and_an_eccentric_disk_is_measured() {
        // Control of the drift: the same spiral turning at Ω_p = 0.05 in the binary frame
        // turns by Ω_p × 10 = 0.5 rad over the window; the least-squares rotation of a
        // rigidly turned pattern is exact, so the drift is 0.5 rad to 1e-9.
        let f = Planted::new(0.1, 0.05).measure();
        let o = f.outer.as_ref().unwrap();
        assert!(
            (o.m2_pattern_drift - 0.5).abs() < 1e-9,
            "{}",
            o.m2_pattern_drift
        );
        // Control of e: every cell on an orbit of e = 0.1 with one periastron, so the
        // mass-weighted eccentricity vector is (0.1, 0) to round-off, at every sample.
        assert!((o.eccentricity.eccentricity - 0.1).abs() < 1e-12);
        assert!(
            o.eccentricity_history
                .iter()
                .all(|e| (e - 0.1).abs() < 1e-12)
        );
        assert!(o.eccentricity.vector[1].abs() < 1e-12);
    }
}
