//! `roche validate sph-binning`: particles binned onto a polar mesh
//! ([`roche_diagnostics::ParticleBinning`], nearest cell) and measured by the shared polar
//! diagnostics, against the shot-noise floors of `roche_diagnostics::particle_binning`.
//!
//! Planted particle sets, sampled with a fixed-seed SplitMix64 (Steele, Lea & Flood 2014,
//! OOPSLA), each with its control (the same measurement of a broken input):
//! - mass: `Σ ΔA` plus the mass off the mesh is the particles' total to round-off; the cells
//!   alone miss the off-mesh tenth;
//! - `Σ ∝ 1 + a cos(m(φ − φ₀))`, `a = 0.2`, `m = 1, 2, 3`: the global `A_m` of the binned `Σ`
//!   is `W_m a/2` and its crest `φ₀`, each within 3σ of the planted-mode noise (`N_eff`
//!   particles); an unplanted disk (`a = 0`) and a crest turned by `π/(2m)` miss by more
//!   than 5σ;
//! - the Rayleigh floor of `A_m` (`⟨N_eff A_m²⟩ = 1`, the `p = 0.05` point exceeded 5 % of
//!   the time) over an ensemble of axisymmetric disks with exponentially distributed masses;
//!   the particle count in place of `N_eff` reads 2, and a quiet azimuthal lattice far below;
//! - the eccentricity-vector floor `(4 s_φ² + s_r² + (Δr/r)²/12)/N_eff` over an ensemble of
//!   cold circular disks, from particles with 1 % velocity noise and from a coarse mesh
//!   without; without velocity noise the particles read nothing;
//! - an eccentric disk (`e = 0.1`, common periastron, uniform mean anomaly, 1 % velocity
//!   noise): `e` and `ϖ` from the eccentricity vector (particles: `e`; cells: `W_1 e`) within
//!   3σ of their floor, the global `A_1 = W_1 e` with its crest at apastron within 3σ; the disk
//!   with `e` halved, and one turned by 0.5 rad, miss by more than 5σ.
//!
//! The `--quick` form uses 20 000 particles per planted disk and smaller ensembles (a fraction
//! of a second); the full form 200 000 and ensembles 8 (modes) and 5 (eccentricity) times larger (3 s).
//!
//! The problem is declared here, a child module of `validate` (which keeps the problem
//! table), so that its targets sit beside the figures they test.

use std::f64::consts::PI;

use roche_diagnostics::{
    AzimuthalFourier, ParticleBinning, PolarMesh, disc_eccentricity, eccentricity_vector_noise,
    mode_noise, ngp_window, planted_mode_sigmas, polar_disc_eccentricity,
};
use roche_io::Summary;

use super::{Bound, Kind, Pick, Problem, Target};
use crate::Failure;

/// Within 3σ: a single Gaussian figure of a fixed seed (passes by chance with 0.997).
const WITHIN_3_SIGMA: Bound = Bound::Within(-3.0, 3.0);
/// A control must miss by more than 5σ (a chance of 6·10⁻⁷ for a Gaussian figure): the
/// weakest, the m = 1 controls of the quick eccentric disk, are expected at 10σ.
const MISSES_BY_5_SIGMA: Bound = Bound::Outside(-5.0, 5.0);

const fn target(figure: &'static str, bound: Bound, why: &'static str) -> Target {
    Target {
        figure,
        pick: Pick::Value,
        bound,
        why,
    }
}

const PLANTED_AMPLITUDE_WHY: &str = "(A_m - W_m a/2) / sigma(A_m), sigma^2 = (1/2 - W^2 a^2/4)/N_eff: multinomial noise of N_eff particles";
const PLANTED_PHASE_WHY: &str =
    "(phi_m - phi_0) / sigma(phi_m), sigma = 1/(m W (a/2) (2 N_eff)^1/2)";
const UNPLANTED_WHY: &str = "control: an axisymmetric disk (a = 0) measured against a/2";
const TURNED_WHY: &str = "control: the crest planted pi/(2m) away";

/// The problem `sph-binning`, for the table of [`super`].
pub(super) const SPH_BINNING: Problem = Problem {
    name: "sph-binning",
    about: "particles binned onto a polar mesh: planted m = 1, 2, 3 modes and an eccentric disk recovered within the stated shot-noise floors, the floors checked on ensembles",
    kind: Kind::Measured(binning_figures),
    targets: &[
        target(
            "mass.budget_rel_error",
            Bound::AtMost(1e-13),
            "sum Sigma dA + mass off the mesh = particle mass: one division and multiplication per cell, sums of ~100 terms",
        ),
        target(
            "mass.cells_only_rel_error",
            Bound::AtLeast(0.05),
            "control: the cells alone miss the tenth of the particles beyond the outer edge",
        ),
        target("m1.amplitude_z", WITHIN_3_SIGMA, PLANTED_AMPLITUDE_WHY),
        target("m1.phase_z", WITHIN_3_SIGMA, PLANTED_PHASE_WHY),
        target("m1.unplanted.amplitude_z", MISSES_BY_5_SIGMA, UNPLANTED_WHY),
        target("m1.turned.phase_z", MISSES_BY_5_SIGMA, TURNED_WHY),
        target("m2.amplitude_z", WITHIN_3_SIGMA, PLANTED_AMPLITUDE_WHY),
        target("m2.phase_z", WITHIN_3_SIGMA, PLANTED_PHASE_WHY),
        target("m2.unplanted.amplitude_z", MISSES_BY_5_SIGMA, UNPLANTED_WHY),
        target("m2.turned.phase_z", MISSES_BY_5_SIGMA, TURNED_WHY),
        target("m3.amplitude_z", WITHIN_3_SIGMA, PLANTED_AMPLITUDE_WHY),
        target("m3.phase_z", WITHIN_3_SIGMA, PLANTED_PHASE_WHY),
        target("m3.unplanted.amplitude_z", MISSES_BY_5_SIGMA, UNPLANTED_WHY),
        target("m3.turned.phase_z", MISSES_BY_5_SIGMA, TURNED_WHY),
        target(
            "floor.mean_n_eff_amplitude_squared",
            Bound::Within(0.85, 1.15),
            "<N_eff A_m^2> = 1 (Rayleigh floor), 4/K^1/2 <= 0.15 over K >= 768 rings x modes",
        ),
        target(
            "floor.exceeded_fraction",
            Bound::Within(0.02, 0.08),
            "A_m exceeds the floor's p = 0.05 point (-ln p / N_eff)^1/2 in 5% of rings, within 4 (0.05 0.95 / K)^1/2",
        ),
        target(
            "floor.with_particle_count",
            Bound::Outside(0.85, 1.15),
            "control: with the particle count for N_eff (exponential masses) <N A^2> reads 2",
        ),
        target(
            "floor.lattice",
            Bound::AtMost(0.05),
            "control: a quiet lattice (even azimuths) sits far below the Poisson floor",
        ),
        target(
            "eccentricity_floor.particles",
            Bound::Within(0.7, 1.3),
            "<N |e_bar|^2> / (5 s^2) = 1 for isotropic velocity noise s v_K, within 4/K^1/2 <= 0.28",
        ),
        target(
            "eccentricity_floor.cells",
            Bound::Within(0.7, 1.3),
            "binned, no velocity noise: <N |e_bar|^2> / ((dr/r)^2/12) = 1, within 4/K^1/2 <= 0.28",
        ),
        target(
            "eccentricity_floor.noiseless_particles",
            Bound::AtMost(1e-6),
            "control: circular orbits without velocity noise have e_p = 0 wherever they sit (the floor is the velocities')",
        ),
        target(
            "eccentric.vector_z",
            WITHIN_3_SIGMA,
            "(e - 0.1)/sigma from the particles' eccentricity vector, sigma^2 = 5 s^2/(2 N)",
        ),
        target(
            "eccentric.vector_periastron_z",
            WITHIN_3_SIGMA,
            "(varpi - 0.7) e / sigma from the particles' eccentricity vector",
        ),
        target(
            "eccentric.cells_vector_z",
            WITHIN_3_SIGMA,
            "(e - W_1 0.1)/sigma from the binned cells (the velocity's m = 1 part is cell-averaged too), sigma^2 = (5 s^2 + (dr/r)^2/12)/(2 N)",
        ),
        target(
            "eccentric.cells_periastron_z",
            WITHIN_3_SIGMA,
            "(varpi - 0.7) e / sigma from the binned cells",
        ),
        target(
            "eccentric.m1_amplitude_z",
            WITHIN_3_SIGMA,
            "A_1 = W_1 e (time average of cos nu is -e), sigma^2 = (1/2 - W^2 e^2)/N",
        ),
        target(
            "eccentric.m1_phase_z",
            WITHIN_3_SIGMA,
            "the m = 1 crest at apastron, varpi + pi, sigma = 1/(W e (2N)^1/2)",
        ),
        target(
            "eccentric_halved.vector_z",
            MISSES_BY_5_SIGMA,
            "control: e = 0.05 measured against 0.1",
        ),
        target(
            "eccentric_halved.cells_vector_z",
            MISSES_BY_5_SIGMA,
            "control: e = 0.05 measured against 0.1",
        ),
        target(
            "eccentric_halved.m1_amplitude_z",
            MISSES_BY_5_SIGMA,
            "control: e = 0.05 measured against 0.1",
        ),
        target(
            "eccentric_turned.vector_periastron_z",
            MISSES_BY_5_SIGMA,
            "control: periastron planted 0.5 rad away",
        ),
        target(
            "eccentric_turned.m1_phase_z",
            MISSES_BY_5_SIGMA,
            "control: periastron planted 0.5 rad away",
        ),
    ],
};

/// SplitMix64: a small, fixed-seed generator.
struct SplitMix64(u64);

impl SplitMix64 {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1) (53 random bits).
    fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Standard normal (Box–Muller).
    fn gaussian(&mut self) -> f64 {
        let u = 1.0 - self.uniform();
        (-2.0 * u.ln()).sqrt() * (2.0 * PI * self.uniform()).cos()
    }
}

/// Particle columns: positions, inertial velocities and masses.
#[derive(Default)]
struct Particles {
    x: Vec<f64>,
    y: Vec<f64>,
    vx: Vec<f64>,
    vy: Vec<f64>,
    mass: Vec<f64>,
}

impl Particles {
    fn push(&mut self, [x, y]: [f64; 2], [vx, vy]: [f64; 2], mass: f64) {
        self.x.push(x);
        self.y.push(y);
        self.vx.push(vx);
        self.vy.push(vy);
        self.mass.push(mass);
    }

    fn bin_into(&self, binning: &mut ParticleBinning) {
        binning.bin(&self.x, &self.y, &self.vx, &self.vy, &self.mass);
    }
}

/// Angle difference wrapped into (−period/2, period/2].
fn wrapped(d: f64, period: f64) -> f64 {
    let w = d.rem_euclid(period);
    if w > 0.5 * period { w - period } else { w }
}

/// `n` equal-mass particles with `Σ ∝ 1 + a cos(m(φ − φ0))` for `r_in ≤ r < r_out` (uniform in
/// area), on circular Keplerian orbits about `G M = 1`; azimuths by rejection.
fn planted_disk(n: usize, m: usize, a: f64, phi0: f64, radii: (f64, f64), seed: u64) -> Particles {
    let (r_in, r_out) = radii;
    let mut rng = SplitMix64(seed);
    let mut p = Particles::default();
    while p.x.len() < n {
        let phi = 2.0 * PI * rng.uniform();
        if rng.uniform() * (1.0 + a) > 1.0 + a * (m as f64 * (phi - phi0)).cos() {
            continue;
        }
        let r = (r_in * r_in + rng.uniform() * (r_out * r_out - r_in * r_in)).sqrt();
        let (s, c) = phi.sin_cos();
        let v = r.powf(-0.5);
        p.push([r * c, r * s], [-v * s, v * c], 1.0 / n as f64);
    }
    p
}

/// Eccentric anomaly from the mean anomaly (Newton on `E − e sin E = M`).
fn eccentric_anomaly(mean_anomaly: f64, e: f64) -> f64 {
    let mut ea = mean_anomaly;
    for _ in 0..20 {
        ea -= (ea - e * ea.sin() - mean_anomaly) / (1.0 - e * ea.cos());
    }
    ea
}

/// `n` equal-mass particles on Keplerian ellipses about `G M = 1` of eccentricity `e` and
/// periastron `varpi`, semi-major axes uniform in [0.2, 0.35], mean anomalies uniform, each
/// velocity component perturbed by a Gaussian of dispersion `noise` times `r^{−½}`.
fn eccentric_disk(n: usize, e: f64, varpi: f64, noise: f64, seed: u64) -> Particles {
    let mut rng = SplitMix64(seed);
    let mut p = Particles::default();
    for _ in 0..n {
        let a = 0.2 + 0.15 * rng.uniform();
        let ea = eccentric_anomaly(2.0 * PI * rng.uniform(), e);
        let nu = 2.0
            * f64::atan2(
                (1.0 + e).sqrt() * (0.5 * ea).sin(),
                (1.0 - e).sqrt() * (0.5 * ea).cos(),
            );
        let semi_latus = a * (1.0 - e * e);
        let r = semi_latus / (1.0 + e * nu.cos());
        let h = semi_latus.sqrt();
        let (v_r, v_t) = (e * nu.sin() / h, h / r);
        let (s, c) = (varpi + nu).sin_cos();
        let dv = noise / r.sqrt();
        p.push(
            [r * c, r * s],
            [
                v_r * c - v_t * s + dv * rng.gaussian(),
                v_r * s + v_t * c + dv * rng.gaussian(),
            ],
            1.0 / n as f64,
        );
    }
    p
}

/// The figures of `sph-binning` (module documentation).
fn binning_figures(quick: bool) -> Result<Summary, Failure> {
    let n = if quick { 20_000 } else { 200_000 };
    let mut s = Summary::new();
    mass_figures(n, &mut s);
    planted_mode_figures(n, &mut s);
    mode_floor_figures(if quick { 12 } else { 100 }, &mut s);
    eccentricity_floor_figures(if quick { 200 } else { 1000 }, &mut s);
    eccentric_disk_figures(n, &mut s);
    Ok(s)
}

/// Mass conservation: a flat disk of unequal masses over `0.05 ≤ r < 0.55`, binned on
/// `0.1 ≤ r < 0.5` (20 × 48 cells).
fn mass_figures(n: usize, s: &mut Summary) {
    let mut rng = SplitMix64(7);
    let mut p = Particles::default();
    for _ in 0..n {
        let r = 0.05 + 0.5 * rng.uniform();
        let (sn, c) = (2.0 * PI * rng.uniform()).sin_cos();
        p.push([r * c, r * sn], [0.0, r.powf(-0.5)], 0.5 + rng.uniform());
    }
    let mesh = PolarMesh::logarithmic(0.1, 0.5, 20, 48);
    let mut binning = ParticleBinning::new(mesh.clone());
    p.bin_into(&mut binning);
    let areas: Vec<f64> = mesh
        .edges()
        .windows(2)
        .map(|w| 0.5 * (w[1] * w[1] - w[0] * w[0]) * mesh.delta_phi())
        .collect();
    let cells: f64 = binning
        .sigma()
        .indexed_iter()
        .map(|((i, _), &sigma)| sigma * areas[i])
        .sum();
    let total: f64 = p.mass.iter().sum();
    let budget = cells + binning.mass_inside() + binning.mass_outside();
    s.push(
        "mass.budget_rel_error",
        ((budget - total) / total).abs(),
        "1",
        "|sum Sigma dA + mass inside + mass outside - particle mass| / particle mass",
    );
    s.push(
        "mass.cells_only_rel_error",
        ((cells + binning.mass_inside() - total) / total).abs(),
        "1",
        "control: the same budget without the mass beyond the outer edge",
    );
}

/// Planted `m = 1, 2, 3` modes (`a = 0.2`, crest `0.4/m`) on 16 × 64 cells, and their controls.
fn planted_mode_figures(n: usize, s: &mut Summary) {
    let (n_r, n_phi, a) = (16, 64, 0.2);
    let mesh = PolarMesh::logarithmic(0.1, 0.5, n_r, n_phi);
    let mut binning = ParticleBinning::new(mesh.clone());
    let mut fourier = AzimuthalFourier::new(n_phi);
    for m in 1..=3 {
        let phi0 = 0.4 / m as f64;
        let period = 2.0 * PI / m as f64;
        let window = ngp_window(m, n_phi);
        let seed = 11 + m as u64;
        let mut measure = |amplitude: f64, crest: f64| {
            planted_disk(n, m, amplitude, crest, (0.1, 0.5), seed).bin_into(&mut binning);
            let n_eff = binning.effective_particles(0..n_r);
            let mode = fourier
                .spectrum(binning.slices()[0])
                .global_mode(mesh.edges(), 0..n_r, m);
            (mode, n_eff)
        };
        let (mode, n_eff) = measure(a, phi0);
        let (sigma_a, sigma_phi) = planted_mode_sigmas(n_eff, 0.5 * a, m, window);
        let (flat, _) = measure(0.0, phi0);
        let (turned, _) = measure(a, phi0 + 0.25 * period);
        let figures = [
            (
                "amplitude_z",
                (mode.strength - window * 0.5 * a) / sigma_a,
                "(A_m - W_m a/2) / sigma(A_m) of the global mode",
            ),
            (
                "phase_z",
                wrapped(mode.phase - phi0, period) / sigma_phi,
                "(phi_m - phi_0) / sigma(phi_m) of the global mode",
            ),
            (
                "unplanted.amplitude_z",
                (flat.strength - window * 0.5 * a) / sigma_a,
                "control: a = 0 measured against a/2",
            ),
            (
                "turned.phase_z",
                wrapped(turned.phase - phi0, period) / sigma_phi,
                "control: the crest planted pi/(2m) away",
            ),
        ];
        for (name, value, what) in figures {
            s.push(format!("m{m}.{name}"), value, "sigma", what);
        }
        s.push(
            format!("m{m}.amplitude"),
            mode.strength,
            "1",
            "global A_m of the binned Sigma (planted a/2 = 0.1 times the NGP window)",
        );
    }
}

/// The Rayleigh floor of `A_m`, `m = 1…8`, over `seeds` axisymmetric disks of 8000 particles
/// with exponential masses on 8 × 32 cells; a quiet lattice as control.
fn mode_floor_figures(seeds: u64, s: &mut Summary) {
    let (n, n_r, n_phi, m_max) = (8000, 8, 32, 8);
    let mesh = PolarMesh::uniform(0.1, 0.5, n_r, n_phi);
    let mut binning = ParticleBinning::new(mesh);
    let mut fourier = AzimuthalFourier::new(n_phi);
    let (mut n_a2, mut count_a2, mut exceeded, mut k) = (0.0, 0.0, 0.0, 0.0);
    for seed in 0..seeds {
        let mut rng = SplitMix64(1000 + seed);
        let mut p = Particles::default();
        for _ in 0..n {
            let r = (0.01 + 0.24 * rng.uniform()).sqrt();
            let (sn, c) = (2.0 * PI * rng.uniform()).sin_cos();
            p.push([r * c, r * sn], [0.0, 0.0], -(1.0 - rng.uniform()).ln());
        }
        p.bin_into(&mut binning);
        let spectrum = fourier.spectrum(binning.slices()[0]);
        for i in 0..n_r {
            let n_eff = binning.effective_particles(i..i + 1);
            let particles = binning.count().row(i).sum();
            let floor = mode_noise(n_eff);
            for m in 1..=m_max {
                let amplitude = spectrum.amplitude(i, m);
                n_a2 += n_eff * amplitude * amplitude;
                count_a2 += particles * amplitude * amplitude;
                exceeded += f64::from(amplitude > floor.exceeded_with_probability(0.05));
                k += 1.0;
            }
        }
    }
    let mut lattice = Particles::default();
    let per_ring = n / n_r;
    for i in 0..n_r {
        let r = 0.1 + 0.05 * (i as f64 + 0.5);
        for j in 0..per_ring {
            let (sn, c) = (2.0 * PI * (j as f64 + 0.5) / per_ring as f64).sin_cos();
            lattice.push([r * c, r * sn], [0.0, 0.0], 1.0);
        }
    }
    lattice.bin_into(&mut binning);
    let spectrum = fourier.spectrum(binning.slices()[0]);
    let mut quiet = 0.0;
    for i in 0..n_r {
        for m in 1..=m_max {
            quiet += binning.effective_particles(i..i + 1) * spectrum.amplitude(i, m).powi(2);
        }
    }
    s.push(
        "floor.mean_n_eff_amplitude_squared",
        n_a2 / k,
        "1",
        "<N_eff A_m^2> over rings, m = 1..8 and seeds of axisymmetric disks",
    );
    s.push(
        "floor.exceeded_fraction",
        exceeded / k,
        "1",
        "fraction of rings x modes with A_m above the floor's p = 0.05 point",
    );
    s.push(
        "floor.samples",
        k,
        "1",
        "rings x modes x seeds in the ensemble",
    );
    s.push(
        "floor.with_particle_count",
        count_a2 / k,
        "1",
        "control: <N A_m^2> with the particle count in place of N_eff",
    );
    s.push(
        "floor.lattice",
        quiet / (n_r * m_max) as f64,
        "1",
        "control: <N_eff A_m^2> of particles evenly spaced in azimuth (1000 a ring)",
    );
}

/// The eccentricity-vector floor over `seeds` cold circular disks of 1000 particles, uniform
/// in `ln r` over `0.2 ≤ r < 0.2 · 1.2⁵`: from particles with isotropic velocity noise
/// `s = 0.01 v_K`, and from the 5 × 64 mesh of `Δr/r ≈ 0.2` without noise.
fn eccentricity_floor_figures(seeds: u64, s: &mut Summary) {
    let (n, noise) = (1000, 0.01);
    let mesh = PolarMesh::logarithmic(0.2, 0.2 * 1.2f64.powi(5), 5, 64);
    // The mean (Δr/r)² of the rings (each holds about a fifth of the particles).
    let dr2 = mesh
        .edges()
        .windows(2)
        .zip(mesh.centres())
        .map(|(w, r)| ((w[1] - w[0]) / r).powi(2))
        .sum::<f64>()
        / mesh.n_r() as f64;
    let particle_floor = eccentricity_vector_noise(n as f64, noise, noise, 0.0).rms;
    let cell_floor = eccentricity_vector_noise(n as f64, 0.0, 0.0, dr2.sqrt()).rms;
    let mut binning = ParticleBinning::new(mesh.clone());
    let (mut noisy_sum, mut cells_sum, mut cold_sum) = (0.0, 0.0, 0.0);
    for seed in 0..seeds {
        let mut rng = SplitMix64(5000 + seed);
        let (mut noisy, mut cold) = (Particles::default(), Particles::default());
        for _ in 0..n {
            let r = 0.2 * (5.0 * 1.2f64.ln() * rng.uniform()).exp();
            let (sn, c) = (2.0 * PI * rng.uniform()).sin_cos();
            let v = r.powf(-0.5);
            let dv = [noise * v * rng.gaussian(), noise * v * rng.gaussian()];
            noisy.push([r * c, r * sn], [-v * sn + dv[0], v * c + dv[1]], 1.0);
            cold.push([r * c, r * sn], [-v * sn, v * c], 1.0);
        }
        let e = disc_eccentricity(1.0, &noisy.x, &noisy.y, &noisy.vx, &noisy.vy, &noisy.mass);
        noisy_sum += (e.eccentricity / particle_floor).powi(2);
        let e = disc_eccentricity(1.0, &cold.x, &cold.y, &cold.vx, &cold.vy, &cold.mass);
        cold_sum += (e.eccentricity / particle_floor).powi(2);
        cold.bin_into(&mut binning);
        let [sigma, v_r, v_phi] = binning.slices();
        let e = polar_disc_eccentricity(1.0, mesh.centres(), mesh.edges(), sigma, v_r, v_phi);
        cells_sum += (e.eccentricity / cell_floor).powi(2);
    }
    let k = seeds as f64;
    s.push(
        "eccentricity_floor.particles",
        noisy_sum / k,
        "1",
        "<|e_bar|^2> / (5 s^2 / N) of cold disks with isotropic velocity noise s = 0.01 v_K",
    );
    s.push(
        "eccentricity_floor.cells",
        cells_sum / k,
        "1",
        "<|e_bar|^2> / ((dr/r)^2 / (12 N)) of the same disks without noise, binned on dr/r = 0.2",
    );
    s.push(
        "eccentricity_floor.noiseless_particles",
        cold_sum / k,
        "1",
        "control: <|e_bar|^2> / (5 s^2 / N) of the particles without velocity noise",
    );
}

/// The eccentric disk (`e = 0.1`, `ϖ = 0.7`, 1 % velocity noise) on 24 × 64 cells over
/// `0.15 ≤ r < 0.45`, and the disks with `e` halved and `ϖ` turned by 0.5 rad.
fn eccentric_disk_figures(n: usize, s: &mut Summary) {
    let (e, varpi, noise) = (0.1, 0.7, 0.01);
    let (n_r, n_phi) = (24, 64);
    let mesh = PolarMesh::logarithmic(0.15, 0.45, n_r, n_phi);
    let dr_over_r = 2.0 * (3.0f64.ln() / (2.0 * n_r as f64)).sinh();
    let window = ngp_window(1, n_phi);
    let nf = n as f64;
    let sigma_particles = eccentricity_vector_noise(nf, noise, noise, 0.0).component_sigma();
    let sigma_cells = eccentricity_vector_noise(nf, noise, noise, dr_over_r).component_sigma();
    let (sigma_a, sigma_phi) = planted_mode_sigmas(nf, e, 1, window);
    let mut binning = ParticleBinning::new(mesh.clone());
    let mut fourier = AzimuthalFourier::new(n_phi);
    for (label, planted_e, planted_varpi) in [
        ("eccentric", e, varpi),
        ("eccentric_halved", 0.5 * e, varpi),
        ("eccentric_turned", e, varpi + 0.5),
    ] {
        let p = eccentric_disk(n, planted_e, planted_varpi, noise, 21);
        let particles = disc_eccentricity(1.0, &p.x, &p.y, &p.vx, &p.vy, &p.mass);
        p.bin_into(&mut binning);
        let [sigma, v_r, v_phi] = binning.slices();
        let cells = polar_disc_eccentricity(1.0, mesh.centres(), mesh.edges(), sigma, v_r, v_phi);
        let mode = fourier.spectrum(sigma).global_mode(mesh.edges(), 0..n_r, 1);
        let figures = [
            (
                "vector_z",
                (particles.eccentricity - e) / sigma_particles,
                "(e - 0.1)/sigma, particles' eccentricity vector",
            ),
            (
                "vector_periastron_z",
                wrapped(particles.longitude_of_periastron - varpi, 2.0 * PI) * e / sigma_particles,
                "(varpi - 0.7) e / sigma, particles' eccentricity vector",
            ),
            (
                "cells_vector_z",
                (cells.eccentricity - window * e) / sigma_cells,
                "(e - 0.1 W_1)/sigma, binned cells' eccentricity vector",
            ),
            (
                "cells_periastron_z",
                wrapped(cells.longitude_of_periastron - varpi, 2.0 * PI) * e / sigma_cells,
                "(varpi - 0.7) e / sigma, binned cells' eccentricity vector",
            ),
            (
                "m1_amplitude_z",
                (mode.strength - window * e) / sigma_a,
                "(A_1 - W_1 e)/sigma(A_1), global m = 1 of the binned Sigma",
            ),
            (
                "m1_phase_z",
                wrapped(mode.phase - (varpi + PI), 2.0 * PI) / sigma_phi,
                "(phi_1 - (varpi + pi))/sigma(phi_1): the crest at apastron",
            ),
        ];
        for (name, value, what) in figures {
            s.push(format!("{label}.{name}"), value, "sigma", what);
        }
        s.push(
            format!("{label}.eccentricity"),
            cells.eccentricity,
            "1",
            "e from the binned cells' eccentricity vector (planted 0.1, 0.05 halved)",
        );
    }
}
