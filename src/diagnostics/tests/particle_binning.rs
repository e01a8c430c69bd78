//! Particles binned onto a polar mesh: mass conservation, planted azimuthal modes and a
//! planted eccentric disk recovered within the stated shot-noise floors, and the floors
//! themselves checked against ensembles of seeds. Every target has a control that fails.
//!
//! Tolerances in units of the noise σ are 3σ for a single Gaussian figure (a fixed seed,
//! passing by chance with probability 0.997) and 4σ for the maximum over a few dozen rings
//! or the mean over an ensemble; controls must miss by 10σ or more.

use std::f64::consts::PI;

use roche_diagnostics::{
    AzimuthalFourier, ParticleBinning, PolarMesh, disc_eccentricity, eccentricity_vector_noise,
    m1_eccentricity_noise, mode_noise, ngp_window, planted_mode_sigmas, polar_disc_eccentricity,
};

/// SplitMix64 (Steele, Lea & Flood 2014, OOPSLA): a small, fixed-seed generator.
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

/// Particle columns x, y, vx, vy, mass.
type Particles = [Vec<f64>; 5];

fn push(cols: &mut Particles, values: [f64; 5]) {
    for (col, v) in cols.iter_mut().zip(values) {
        col.push(v);
    }
}

/// `n` equal-mass particles of total mass 1 with Σ ∝ 1 + a cos(m(φ − φ0)) between r_in and
/// r_out (uniform in area, so Σ is flat in r), on circular Keplerian orbits about G M = 1.
/// Azimuths by rejection from the uniform distribution (exact for any a ≤ 1).
fn planted_disk(n: usize, m: usize, a: f64, phi0: f64, seed: u64) -> Particles {
    let (r_in, r_out) = (0.1, 0.5);
    let mut rng = SplitMix64(seed);
    let mut cols = Particles::default();
    while cols[0].len() < n {
        let phi = 2.0 * PI * rng.uniform();
        if rng.uniform() * (1.0 + a) > 1.0 + a * (m as f64 * (phi - phi0)).cos() {
            continue;
        }
        let r = (r_in * r_in + rng.uniform() * (r_out * r_out - r_in * r_in)).sqrt();
        let (s, c) = phi.sin_cos();
        let v = r.powf(-0.5);
        push(&mut cols, [r * c, r * s, -v * s, v * c, 1.0 / n as f64]);
    }
    cols
}

/// Eccentric anomaly from the mean anomaly (Newton on E − e sin E = M, e ≤ 0.1: converged
/// to round-off in a few steps).
fn eccentric_anomaly(mean_anomaly: f64, e: f64) -> f64 {
    let mut ea = mean_anomaly;
    for _ in 0..20 {
        ea -= (ea - e * ea.sin() - mean_anomaly) / (1.0 - e * ea.cos());
    }
    ea
}

/// `n` equal-mass particles on Keplerian ellipses about G M = 1 of eccentricity `e` and
/// common periastron `varpi`, semi-major axes uniform in [0.2, 0.35], mean anomalies uniform;
/// each velocity component then perturbed by a Gaussian of dispersion `noise` times the
/// local circular speed (r)^{−½}.
fn eccentric_disk(n: usize, e: f64, varpi: f64, noise: f64, seed: u64) -> Particles {
    let mut rng = SplitMix64(seed);
    let mut cols = Particles::default();
    for _ in 0..n {
        let a = 0.2 + 0.15 * rng.uniform();
        let ea = eccentric_anomaly(2.0 * PI * rng.uniform(), e);
        let nu = 2.0
            * f64::atan2(
                (1.0 + e).sqrt() * (0.5 * ea).sin(),
                (1.0 - e).sqrt() * (0.5 * ea).cos(),
            );
        let p = a * (1.0 - e * e);
        let r = p / (1.0 + e * nu.cos());
        let h = p.sqrt();
        let (v_r, v_t) = (e * nu.sin() / h, h / r);
        let (s, c) = (varpi + nu).sin_cos();
        let dv = noise / r.sqrt();
        push(
            &mut cols,
            [
                r * c,
                r * s,
                v_r * c - v_t * s + dv * rng.gaussian(),
                v_r * s + v_t * c + dv * rng.gaussian(),
                1.0 / n as f64,
            ],
        );
    }
    cols
}

fn bin(mesh: &PolarMesh, cols: &Particles) -> ParticleBinning {
    let mut binning = ParticleBinning::new(mesh.clone());
    let [x, y, vx, vy, mass] = cols;
    binning.bin(x, y, vx, vy, mass);
    binning
}

/// Angle difference wrapped into (−period/2, period/2].
fn wrapped(d: f64, period: f64) -> f64 {
    let w = d.rem_euclid(period);
    if w > 0.5 * period { w - period } else { w }
}

/// The cell areas ΔA_i = ½ (r_{i+1}² − r_i²) Δφ of each ring.
fn ring_cell_areas(mesh: &PolarMesh) -> Vec<f64> {
    mesh.edges()
        .windows(2)
        .map(|w| 0.5 * (w[1] * w[1] - w[0] * w[0]) * mesh.delta_phi())
        .collect()
}

/// Σ ΔA summed over the mesh is the binned mass, and with the mass inside and beyond the
/// mesh the particles' total, to round-off: 1e-14 relative (one division and one
/// multiplication per cell, plain sums of ≤ 100 terms per cell, compensated ring sums: a
/// few 1e-16). The radial and azimuthal momenta Σ v ΔA are the particles' to the same
/// round-off. Control: without the off-mesh masses the budget misses by their fraction.
#[test]
fn binning_conserves_mass_and_momentum_to_round_off() {
    // Unequal masses, a disk wider than the mesh on both sides.
    let mut rng = SplitMix64(7);
    let mut cols = Particles::default();
    for _ in 0..20_000 {
        let r = 0.05 + 0.5 * rng.uniform();
        let phi = 2.0 * PI * rng.uniform();
        let (s, c) = phi.sin_cos();
        push(
            &mut cols,
            [
                r * c,
                r * s,
                rng.gaussian(),
                rng.gaussian(),
                0.5 + rng.uniform(),
            ],
        );
    }
    let mesh = PolarMesh::logarithmic(0.1, 0.5, 20, 48);
    let binning = bin(&mesh, &cols);
    let [x, y, vx, vy, mass] = &cols;
    let total: f64 = mass.iter().sum();
    let areas = ring_cell_areas(&mesh);
    let sigma = binning.sigma();
    let (v_r, v_phi) = (binning.v_r(), binning.v_phi());
    let (mut cells, mut p_r, mut p_phi) = (0.0, 0.0, 0.0);
    for ((i, k), &s) in sigma.indexed_iter() {
        cells += s * areas[i];
        p_r += s * areas[i] * v_r[[i, k]];
        p_phi += s * areas[i] * v_phi[[i, k]];
    }
    let budget = cells + binning.mass_inside() + binning.mass_outside();
    assert!(
        ((budget - total) / total).abs() < 1e-14,
        "{budget} vs {total}"
    );
    assert!(((binning.binned_mass() - cells) / cells).abs() < 1e-14);
    // The particles' own momenta, inside the mesh.
    let (mut q_r, mut q_phi, mut on_mesh) = (0.0, 0.0, 0usize);
    for p in 0..x.len() {
        let r = x[p].hypot(y[p]);
        if (0.1..0.5).contains(&r) {
            q_r += mass[p] * (x[p] * vx[p] + y[p] * vy[p]) / r;
            q_phi += mass[p] * (x[p] * vy[p] - y[p] * vx[p]) / r;
            on_mesh += 1;
        }
    }
    // Momenta are sums of terms of both signs: compare with the sum of |m v| ~ total.
    assert!((p_r - q_r).abs() < 1e-13 * total, "{p_r} vs {q_r}");
    assert!((p_phi - q_phi).abs() < 1e-13 * total, "{p_phi} vs {q_phi}");
    assert_eq!(binning.count().sum() as usize, on_mesh);
    assert_eq!(binning.particles_off_mesh(), x.len() - on_mesh);
    // Control: the cells alone miss the off-mesh mass (r uniform in [0.05, 0.55]: a tenth of
    // the particles lie inside 0.1, a tenth beyond 0.5).
    let missing = ((cells - total) / total).abs();
    assert!(missing > 0.05, "{missing}");
}

/// Edges and empty cells: a particle on a ring edge belongs to the ring outside it, one at
/// φ = −0 or just below 2π to the last or first cell as its azimuth says; empty cells read
/// Σ = 0, v = 0, count 0. Binning is deterministic, and re-binning reuses the storage with the
/// same result as a fresh binning.
#[test]
fn cells_edges_and_empty_cells() {
    let mesh = PolarMesh::uniform(1.0, 3.0, 2, 4);
    let mut binning = ParticleBinning::new(mesh.clone());
    // r = 2 exactly (the edge) at φ = 0: ring 1, cell 0. r = 1.5 at φ = −1e-300 (rounds to
    // the last cell). r = 0.5 (inside), r = 3 (the outer edge: outside).
    let x = [2.0, 1.5, 0.5, 3.0];
    let y = [0.0, -1e-300, 0.0, 0.0];
    let vx = [0.0, 0.0, 0.0, 0.0];
    let vy = [1.0, 2.0, 0.0, 0.0];
    let mass = [1.0, 2.0, 4.0, 8.0];
    binning.bin(&x, &y, &vx, &vy, &mass);
    let count = binning.count();
    assert_eq!(count[[1, 0]], 1.0);
    assert_eq!(count[[0, 3]], 1.0);
    assert_eq!(count.sum(), 2.0);
    assert_eq!(binning.mass_inside(), 4.0);
    assert_eq!(binning.mass_outside(), 8.0);
    assert_eq!(binning.v_phi()[[1, 0]], 1.0);
    assert_eq!(binning.v_phi()[[0, 3]], 2.0);
    for ((i, k), &n) in count.indexed_iter() {
        if n == 0.0 {
            assert_eq!(binning.sigma()[[i, k]], 0.0);
            assert_eq!(binning.v_r()[[i, k]], 0.0);
            assert_eq!(binning.v_phi()[[i, k]], 0.0);
        }
    }
    // Σ of the cell at r in [2, 3): mass 1 over ½ (9 − 4) π/2.
    assert!((binning.sigma()[[1, 0]] - 1.0 / (1.25 * PI)).abs() < 1e-15);
    // Re-binning a different set, then the first again, gives the first's bits.
    let first = binning.clone();
    let cols = planted_disk(1000, 2, 0.3, 0.1, 3);
    let [x2, y2, vx2, vy2, m2] = &cols;
    binning.bin(x2, y2, vx2, vy2, m2);
    binning.bin(&x, &y, &vx, &vy, &mass);
    assert_eq!(binning, first);
    assert!(binning.sigma().is_standard_layout());
}

/// Planted Σ ∝ 1 + a cos(m(φ − φ0)), a = 0.2, m = 1, 2, 3, 40 000 particles on 16 × 64 cells:
/// the global A_m of the binned Σ (through AzimuthalFourier, as a grid field) equals the
/// planted a/2 times the NGP window within 3σ(A_m), its crest φ0 within 3σ(φ_m)
/// (planted_mode_sigmas, N_eff = N); every ring within 4σ of its own floor (48 rings ×
/// modes: a 4σ excursion has probability 3e-3 over all). Controls, the same measurement on
/// broken inputs: a = 0 misses the amplitude by > 10σ, a crest shifted by π/(2m) misses the
/// phase by > 10σ.
#[test]
fn planted_modes_recovered_within_the_noise_floor() {
    let n = 40_000;
    let (n_r, n_phi) = (16, 64);
    let mesh = PolarMesh::logarithmic(0.1, 0.5, n_r, n_phi);
    let mut fourier = AzimuthalFourier::new(n_phi);
    let a = 0.2;
    for m in 1..=3 {
        let phi0 = 0.4 / m as f64;
        let measure = |cols: &Particles, fourier: &mut AzimuthalFourier| {
            let binning = bin(&mesh, cols);
            let spectrum = fourier.spectrum(binning.slices()[0]);
            (binning, spectrum)
        };
        let window = ngp_window(m, n_phi);
        let (binning, spectrum) =
            measure(&planted_disk(n, m, a, phi0, 11 + m as u64), &mut fourier);
        let n_eff = binning.effective_particles(0..n_r);
        assert!((n_eff - n as f64).abs() < 1e-6 * n as f64, "{n_eff}");
        let (sigma_a, sigma_phi) = planted_mode_sigmas(n_eff, 0.5 * a, m, window);
        let global = spectrum.global_mode(mesh.edges(), 0..n_r, m);
        let z_a = (global.strength - window * 0.5 * a) / sigma_a;
        let z_phi = wrapped(global.phase - phi0, 2.0 * PI / m as f64) / sigma_phi;
        assert!(z_a.abs() < 3.0, "m = {m}: A_m z = {z_a}");
        assert!(z_phi.abs() < 3.0, "m = {m}: phase z = {z_phi}");
        for i in 0..n_r {
            let (s_a, _) =
                planted_mode_sigmas(binning.effective_particles(i..i + 1), 0.5 * a, m, window);
            let z = (spectrum.amplitude(i, m) - window * 0.5 * a) / s_a;
            assert!(z.abs() < 4.0, "m = {m}, ring {i}: z = {z}");
        }
        // Controls.
        let (_, flat) = measure(&planted_disk(n, m, 0.0, phi0, 11 + m as u64), &mut fourier);
        let z_flat =
            (flat.global_mode(mesh.edges(), 0..n_r, m).strength - window * 0.5 * a) / sigma_a;
        assert!(z_flat.abs() > 10.0, "m = {m}: unplanted z = {z_flat}");
        let shifted = phi0 + 0.5 * PI / m as f64;
        let (_, turned) = measure(&planted_disk(n, m, a, shifted, 11 + m as u64), &mut fourier);
        let z_turned = wrapped(
            turned.global_mode(mesh.edges(), 0..n_r, m).phase - phi0,
            2.0 * PI / m as f64,
        ) / sigma_phi;
        assert!(z_turned.abs() > 10.0, "m = {m}: shifted z = {z_turned}");
    }
}

/// The Rayleigh floor against an ensemble: axisymmetric disks of 8000 particles with
/// exponentially distributed masses (N_eff ≈ N/2) on 8 × 32 cells, 40 seeds. Over the
/// K = 40 × 8 rings × 8 modes samples, ⟨N_eff A_m²⟩ = 1 within 4/√K = 0.079 (N_eff A² is
/// exponential with unit mean and variance; modes and rings are independent to O(1/N)), and
/// A_m exceeds the p = 0.05 point of the floor in a fraction 0.05 ± 4 (0.05·0.95/K)^½. The
/// mean amplitude is (π/4N_eff)^½ to 4 × 0.52/√K (the Rayleigh's relative standard deviation
/// is (4/π − 1)^½). Controls: the floor with the particle count in place of N_eff reads 2
/// (the masses matter), and a quiet lattice (each ring's 1000 particles evenly spaced in φ,
/// 31 or 32 to a cell) reads far below the floor (below 0.05 of it).
#[test]
fn axisymmetric_disk_sits_at_the_rayleigh_floor() {
    let (n, n_r, n_phi, seeds, m_max) = (8000, 8, 32, 40u64, 8);
    let mesh = PolarMesh::uniform(0.1, 0.5, n_r, n_phi);
    let mut fourier = AzimuthalFourier::new(n_phi);
    let mut binning = ParticleBinning::new(mesh.clone());
    let (mut n_a2, mut count_a2, mut a_over_mean, mut exceed, mut k) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for seed in 0..seeds {
        let mut rng = SplitMix64(1000 + seed);
        let mut cols = Particles::default();
        for _ in 0..n {
            let r = (0.01 + rng.uniform() * 0.24).sqrt();
            let phi = 2.0 * PI * rng.uniform();
            push(
                &mut cols,
                [
                    r * phi.cos(),
                    r * phi.sin(),
                    0.0,
                    0.0,
                    -(1.0 - rng.uniform()).ln(),
                ],
            );
        }
        let [x, y, vx, vy, mass] = &cols;
        binning.bin(x, y, vx, vy, mass);
        let spectrum = fourier.spectrum(binning.slices()[0]);
        for i in 0..n_r {
            let n_eff = binning.effective_particles(i..i + 1);
            let floor = mode_noise(n_eff);
            let particles = binning.count().row(i).sum();
            for m in 1..=m_max {
                let amp = spectrum.amplitude(i, m);
                n_a2 += n_eff * amp * amp;
                count_a2 += particles * amp * amp;
                a_over_mean += amp / floor.mean();
                exceed += f64::from(amp > floor.exceeded_with_probability(0.05));
                k += 1.0;
            }
        }
    }
    let (ratio, raw, mean, fraction) = (n_a2 / k, count_a2 / k, a_over_mean / k, exceed / k);
    assert!(
        (ratio - 1.0).abs() < 4.0 / k.sqrt(),
        "<N_eff A^2> = {ratio}"
    );
    assert!(
        (mean - 1.0).abs() < 4.0 * 0.523 / k.sqrt(),
        "<A>/floor = {mean}"
    );
    assert!(
        (fraction - 0.05).abs() < 4.0 * (0.05 * 0.95 / k).sqrt(),
        "{fraction}"
    );
    // Controls.
    assert!(
        (raw - 2.0).abs() < 0.3 && raw > 1.5,
        "with N in place of N_eff: {raw}"
    );
    let mut cols = Particles::default();
    for i in 0..n_r {
        let r = 0.1 + 0.05 * (i as f64 + 0.5);
        for j in 0..n / n_r {
            let phi = 2.0 * PI * (j as f64 + 0.5) / (n / n_r) as f64;
            push(&mut cols, [r * phi.cos(), r * phi.sin(), 0.0, 0.0, 1.0]);
        }
    }
    let [x, y, vx, vy, mass] = &cols;
    binning.bin(x, y, vx, vy, mass);
    let spectrum = fourier.spectrum(binning.slices()[0]);
    let lattice: f64 = (0..n_r)
        .flat_map(|i| (1..=m_max).map(move |m| (i, m)))
        .map(|(i, m)| binning.effective_particles(i..i + 1) * spectrum.amplitude(i, m).powi(2))
        .sum::<f64>()
        / (n_r * m_max) as f64;
    assert!(lattice < 0.05, "lattice <N A^2> = {lattice}");
}

/// The eccentricity-vector floor against an ensemble: cold circular disks of 1000 particles
/// with isotropic velocity noise s = 0.01 v_K, 400 seeds. ⟨N |ē|²⟩ / (5 s²) = 1 within 4/√400
/// = 0.2 from the particles, and binned on a coarse mesh (Δr/r = 0.2, s = 0) ⟨N|ē|²⟩ /
/// ((Δr/r)²/12) = 1 within 0.2 + the spread of Δr/r over the rings (the floor uses the mean
/// (Δr/r)² of the rings, weighted by their particles). Control: without velocity noise the
/// particles' floor is round-off (positions add none).
#[test]
fn eccentricity_vector_floor_matches_ensemble() {
    let (n, seeds, s) = (1000, 400u64, 0.01);
    let mesh = PolarMesh::logarithmic(0.2, 0.2 * 1.2f64.powi(5), 5, 64);
    let dr2: f64 = mesh
        .edges()
        .windows(2)
        .zip(mesh.centres())
        .map(|(w, r)| ((w[1] - w[0]) / r).powi(2))
        .sum::<f64>()
        / mesh.n_r() as f64;
    let mut binning = ParticleBinning::new(mesh.clone());
    let (mut particles, mut binned, mut cold) = (0.0, 0.0, 0.0f64);
    for seed in 0..seeds {
        let mut rng = SplitMix64(5000 + seed);
        let mut noisy = Particles::default();
        let mut quiet = Particles::default();
        for _ in 0..n {
            // Uniform in ln r across the mesh, so each ring holds about the same number.
            let r = 0.2 * (5.0 * 1.2f64.ln() * rng.uniform()).exp();
            let phi = 2.0 * PI * rng.uniform();
            let (sn, c) = phi.sin_cos();
            let v = r.powf(-0.5);
            let (dx, dy) = (s * v * rng.gaussian(), s * v * rng.gaussian());
            push(&mut noisy, [r * c, r * sn, -v * sn + dx, v * c + dy, 1.0]);
            push(&mut quiet, [r * c, r * sn, -v * sn, v * c, 1.0]);
        }
        let [x, y, vx, vy, mass] = &noisy;
        let e = disc_eccentricity(1.0, x, y, vx, vy, mass).eccentricity;
        particles += e * e / eccentricity_vector_noise(n as f64, s, s, 0.0).rms.powi(2);
        let [x, y, vx, vy, mass] = &quiet;
        cold = cold.max(disc_eccentricity(1.0, x, y, vx, vy, mass).eccentricity);
        binning.bin(x, y, vx, vy, mass);
        let [sigma, v_r, v_phi] = binning.slices();
        let e = polar_disc_eccentricity(1.0, mesh.centres(), mesh.edges(), sigma, v_r, v_phi)
            .eccentricity;
        binned += e * e
            / eccentricity_vector_noise(n as f64, 0.0, 0.0, dr2.sqrt())
                .rms
                .powi(2);
    }
    let k = seeds as f64;
    let (particles, binned) = (particles / k, binned / k);
    assert!((particles - 1.0).abs() < 0.2, "particles: {particles}");
    assert!((binned - 1.0).abs() < 0.25, "binned: {binned}");
    assert!(cold < 1e-12, "cold disk: {cold}");
}

/// A planted eccentric disk: 40 000 particles on ellipses of e = 0.1 with common periastron
/// ϖ = 0.7, uniform mean anomaly, 1 % isotropic velocity noise. The eccentricity vector gives
/// e and ϖ within 3σ of its floor (per component σ = (5 s²/2N)^½ from the particles; binned
/// on 24 × 64 cells the same plus (Δr/r)²/12, and e read as W_1 e). The global m = 1 strength of the binned Σ is
/// A_1 = W_1 e (the time average of cos ν on a Kepler orbit is −e), within 3σ(A_1) =
/// 3((½ − W²e²)/N)^½, its crest at apastron ϖ + π within 3σ(φ_1); an A_1 read as e has the
/// floor N^{−½}. Controls: a disk of e = 0.05 misses e and A_1 by > 10σ.
#[test]
fn eccentric_disk_recovered_within_the_floor() {
    let (n, e, varpi, s) = (40_000, 0.1, 0.7, 0.01);
    let (n_r, n_phi) = (24, 64);
    let mesh = PolarMesh::logarithmic(0.15, 0.45, n_r, n_phi);
    let dr_over_r = 2.0 * ((3.0f64).ln() / (2.0 * n_r as f64)).sinh();
    let mut fourier = AzimuthalFourier::new(n_phi);
    let window = ngp_window(1, n_phi);
    let measure = |cols: &Particles, fourier: &mut AzimuthalFourier| {
        let [x, y, vx, vy, mass] = cols;
        let particles = disc_eccentricity(1.0, x, y, vx, vy, mass);
        let binning = bin(&mesh, cols);
        assert_eq!(binning.particles_off_mesh(), 0);
        let [sigma, v_r, v_phi] = binning.slices();
        let cells = polar_disc_eccentricity(1.0, mesh.centres(), mesh.edges(), sigma, v_r, v_phi);
        let mode = fourier.spectrum(sigma).global_mode(mesh.edges(), 0..n_r, 1);
        (particles, cells, mode)
    };
    let nf = n as f64;
    let sigma_p = eccentricity_vector_noise(nf, s, s, 0.0).component_sigma();
    let sigma_c = eccentricity_vector_noise(nf, s, s, dr_over_r).component_sigma();
    let (sigma_a, sigma_phi) = planted_mode_sigmas(nf, e, 1, window);
    let (particles, cells, mode) = measure(&eccentric_disk(n, e, varpi, s, 21), &mut fourier);
    // The particles read e; the cells W_1 e (the velocity's m = 1 part is cell-averaged).
    for (what, d, sigma, expected) in [
        ("particles", particles, sigma_p, e),
        ("cells", cells, sigma_c, window * e),
    ] {
        let z_e = (d.eccentricity - expected) / sigma;
        let z_w = wrapped(d.longitude_of_periastron - varpi, 2.0 * PI) * e / sigma;
        assert!(
            z_e.abs() < 3.0 && z_w.abs() < 3.0,
            "{what}: z_e = {z_e}, z_varpi = {z_w}"
        );
    }
    let z_a = (mode.strength - window * e) / sigma_a;
    let z_phase = wrapped(mode.phase - (varpi + PI), 2.0 * PI) / sigma_phi;
    assert!(
        z_a.abs() < 3.0 && z_phase.abs() < 3.0,
        "A_1: z = {z_a}, phase z = {z_phase}"
    );
    // The floor of e read from A_1: N^{-1/2} = 5e-3, 1.6 σ(A_1) apart (σ per component).
    assert!((m1_eccentricity_noise(nf).rms - nf.powf(-0.5)).abs() < 1e-15);
    // Controls: e halved.
    let (particles, cells, mode) = measure(&eccentric_disk(n, 0.5 * e, varpi, s, 21), &mut fourier);
    assert!((particles.eccentricity - e).abs() / sigma_p > 10.0);
    assert!((cells.eccentricity - e).abs() / sigma_c > 10.0);
    assert!((mode.strength - window * e).abs() / sigma_a > 10.0);
}
