//! Particles binned onto a polar mesh about the accretor, so that an SPH disk is measured by
//! the same polar-field diagnostics as the grid ([`crate::azimuthal_modes`],
//! [`crate::alpha`]), and the shot-noise floor of those measurements for `N` particles.
//!
//! # Binning
//! Particles at positions `(x, y)` relative to the accretor (at the origin), with
//! **inertial** velocities `(v_x, v_y)` (a corotating code adds `Ω_orb × r` first) and masses
//! `m_p`, are assigned to the cells of a [`PolarMesh`] (rings between the given radial edges,
//! logarithmic, uniform or any increasing set; `n_φ` cells of `Δφ = 2π/n_φ` per ring, cell `k`
//! covering `[k Δφ, (k+1) Δφ)` with `φ = atan2(y, x)` counted counter-clockwise from `+x`).
//! Each particle goes whole to the one cell that contains it (nearest-grid-point, NGP, in
//! the terms of Hockney & Eastwood 1988, *Computer Simulation Using Particles*, ch. 5), and in
//! cell `(i, k)` of area `ΔA_i = ½ (r_{i+½}² − r_{i−½}²) Δφ`
//!
//! ```text
//! Σ_ik   = M_ik / ΔA_i,                      M_ik = Σ_{p ∈ ik} m_p,
//! v_r,ik = Σ_{p ∈ ik} m_p v_r,p / M_ik,      v_r,p = (x v_x + y v_y) / r,
//! v_φ,ik = Σ_{p ∈ ik} m_p v_φ,p / M_ik,      v_φ,p = (x v_y − y v_x) / r,
//! N_ik   = number of particles in the cell,
//! ```
//!
//! each an `n_r × n_φ` [`ndarray::Array2`] in standard (row-major) layout, row `i` a ring:
//! the polar-field convention of [`crate::azimuthal_modes`] (`field[[i, k]]` is
//! `slice[i * n_phi + k]` of `as_slice()`).
//!
//! **Empty cells** (`N_ik = 0`, or only massless particles) have `Σ = 0` and get
//! `v_r = v_φ = 0`, not NaN: every diagnostic weighs velocities by `Σ` (the α moments,
//! [`crate::polar_disc_eccentricity`]), and `0 · 0 = 0` leaves those sums exact, where a NaN
//! would poison them. An *unweighted* average of a velocity field must mask the cells with
//! [`ParticleBinning::count`] `= 0` itself.
//!
//! **Conservation.** `Σ_ik Σ_ik ΔA_i` is the mass of the particles inside the mesh to
//! round-off (one division and one multiplication per cell, sums of a few hundred terms):
//! with [`ParticleBinning::mass_inside`] and [`ParticleBinning::mass_outside`] (particles
//! with `r < r_{½}` or `r ≥ r_{n_r+½}`, not binned) the total is the particles' own. Likewise
//! the radial mass flux `Σ_ik Σ_ik v_r,ik ΔA_i = Σ_p m_p v_r,p` and `Σ_ik Σ_ik v_φ,ik ΔA_i =
//! Σ_p m_p v_φ,p` exactly; the angular momentum `Σ_ik M_ik r_i v_φ,ik` differs from
//! `Σ_p m_p r_p v_φ,p` by the particles' offsets from the ring centres, `O(Δr²)` for a smooth
//! disk.
//!
//! # Why NGP, and not cloud-in-cell or the SPH kernel
//! The figures measured from the binned `Σ` are the azimuthal modes `A_m = |c_m|/c_0`
//! (global and per ring) and the eccentricity; the question is which assignment measures
//! them with the least bias for the least noise. For the `m`-th harmonic, assignment of a
//! particle to cell centres multiplies the mode by the Fourier transform of the assignment
//! function (Hockney & Eastwood 1988, ch. 5): in azimuth, for a density smooth on the cell
//! scale,
//!
//! ```text
//! NGP:  W_m = sinc(m Δφ/2),     CIC:  W_m = sinc²(m Δφ/2),     sinc x = sin x / x,
//! ```
//!
//! exactly so for a planted `Σ ∝ 1 + a cos(m(φ − φ_0))` ([`ngp_window`]): at `n_φ = 64`,
//! `W_2 = 0.9984` (NGP) against `0.9968` (CIC), `W_8 = 0.974` against `0.949`. The noise is the
//! other side: each particle adds a unit phasor `e^{−imφ_k}` (NGP) or a weighted pair of them
//! (CIC), whose mean square is `1` (NGP) or `1 − (1 − cos mΔφ)/3` (CIC, averaged over the
//! particle's place in its cell): at `m Δφ ≪ 1` the same. So at the modes measured (`m ≤ 8`, `n_φ = 64`)
//! CIC lowers the noise variance by `(1 − cos mΔφ)/3`, 0.6 % at `m = 2` and 10 % at `m = 8`,
//! while doubling the bias, which (unlike the noise) does not average away over snapshots. Kernel-weighted deposition (each particle
//! spread by its SPH kernel `W(|r − r_p|, h_p)`) is a CIC with a wider, `h`-dependent window:
//! `A_m` is attenuated by the kernel's transform at wavenumber `m/r` (a bias growing as
//! `(m h/r)²` that varies with the smoothing lengths across the disk, so that an SPH and a
//! grid run at different resolution would disagree by the estimator alone), its noise at low
//! `m` is again the particles' `1/N` (a smoother map, not a better mode), and mass conservation
//! needs the kernel integrated over every polar cell it touches and cut at the mesh's edges.
//! The smoothing lengths are therefore not an input. NGP's price is a noisy map of `Σ`
//! (relative scatter `N_ik^{−½}` per cell); that noise is what the floor below quantifies.
//!
//! # The shot-noise floor of A_m
//! Let a ring hold `N` particles of masses `m_p` at azimuths `φ_p` drawn independently from an
//! axisymmetric distribution. Binned, `c_m / c_0 = Σ_p m_p e^{−imφ_{k(p)}} / Σ_p m_p`: a
//! weighted mean of unit phasors with `E e^{−imφ} = 0` and `E e^{−2imφ} = 0` (`0 < m`,
//! `2m` not a multiple of `n_φ`), so each of its real and imaginary parts has mean zero,
//! variance `1/(2 N_eff)` and no correlation with the other, where
//!
//! ```text
//! N_eff = (Σ_p m_p)² / Σ_p m_p²     (= N for equal masses; ParticleBinning::effective_particles),
//! E |c_m / c_0|² = 1 / N_eff.
//! ```
//!
//! For `N_eff ≫ 1` the two parts are Gaussian (central limit theorem) and `A_m = |c_m|/c_0`
//! follows the Rayleigh distribution (Rayleigh 1880, Phil. Mag. 10, 73, the resultant of many unit
//! phasors of random phase; Papoulis & Pillai 2002, *Probability, Random Variables and
//! Stochastic Processes*, 4th ed., the modulus of a circular Gaussian vector) with
//! per-component `σ² = 1/(2 N_eff)`:
//!
//! ```text
//! P(A_m > a) = exp(−N_eff a²),   ⟨A_m²⟩^{½} = N_eff^{−½},   ⟨A_m⟩ = (π / (4 N_eff))^{½},
//! ```
//!
//! the same for every `m` and every cell count (the NGP window has `|e^{−imφ_k}| = 1`), and the
//! same for a global mode over several rings with `N_eff` of those rings ([`RayleighFloor`],
//! [`mode_noise`]). A measured `A_m` at this level is noise: a ring of 2500 particles cannot
//! show a mode below 2 %. Real SPH disks are more regular than Poisson (particles repel, a
//! settled disk is glass-like), so their noise lies below this floor; the floor is the bound
//! for an unsettled or freshly injected disk and exact for independent particles.
//!
//! A **planted** mode `Σ ∝ 1 + a cos(m(φ − φ_0))` has `E c_m/c_0 = W_m (a/2) e^{−imφ_0}` and,
//! for `E e^{−2imφ} = 0`, the component of the noise along the mode has variance
//! `(½ − W_m² a²/4)/N_eff` and the one across it `1/(2 N_eff)`. So for `a/2 ≫ N_eff^{−½}`
//! ([`planted_mode_sigmas`])
//!
//! ```text
//! σ(A_m) = ((½ − W_m² a²/4) / N_eff)^{½},     σ(φ_m) = 1 / (m W_m (a/2) (2 N_eff)^{½})  (radians).
//! ```
//!
//! # The noise floor of the disk eccentricity
//! **From the m = 1 mode.** For particles on Keplerian orbits of one eccentricity `e` and
//! longitude of periastron `ϖ`, spread uniformly in mean anomaly, the time average of
//! `cos ν` is `−e` and of `sin ν` zero (Murray & Dermott 1999, *Solar System Dynamics*, ch. 2),
//! so the global `c_1/c_0 = −e e^{−iϖ}` whatever the semi-major axes: `A_1 = e` (binned:
//! `W_1 e`), its crest at apastron `ϖ + π` ([`crate::particle_mode`]). A circular disk of
//! `N_eff` independent particles reads `A_1` from the Rayleigh floor above, so `e` from the
//! `m = 1` mode has the floor `⟨e²⟩^{½} = N_eff^{−½}` ([`m1_eccentricity_noise`]), set by the
//! positions alone.
//!
//! **From the eccentricity vector.** A particle on a circular orbit has eccentricity vector
//! `e_p = 0` wherever it is, so positions add no noise; velocities do. Linearising
//! `e = [(|v|² − GM/r) r − (r · v) v] / GM` about `v = v_K φ̂`, `v_K² = GM/r`, for a velocity
//! error `δv = δv_r r̂ + δv_φ φ̂`:
//!
//! ```text
//! δe_p = (2 δv_φ / v_K) r̂ − (δv_r / v_K) φ̂.
//! ```
//!
//! With independent errors of dispersions `σ_r = s_r v_K`, `σ_φ = s_φ v_K` and azimuths
//! uniform, the mass-weighted mean `ē = Σ m_p e_p / Σ m_p` has uncorrelated Cartesian
//! components of variance `(4 s_φ² + s_r²) / (2 N_eff)`. Binned, each cell's eccentricity is
//! evaluated at the ring centre `r_i` from the cell-mean velocity; a circular particle at
//! `r_p` carries `v_φ = v_K(r_p) ≈ v_K(r_i)(1 − (r_p − r_i)/(2 r_i))`, a radial
//! `δe = −(r_p − r_i)/r_i`, which for particles uniform across a ring of width `Δr_i` adds
//! `(Δr_i/r_i)²/12` per particle (NGP averages it within the cell; the mass weighting makes
//! the sum the particles'). So `|ē|` is Rayleigh with ([`eccentricity_vector_noise`])
//!
//! ```text
//! ⟨|ē|²⟩ = (4 s_φ² + s_r² + (Δr/r)²/12) / N_eff     (Δr = 0 for particles, unbinned),
//! ```
//!
//! The cells' eccentricity is also biased low by the window: the `m = 1` velocity
//! perturbation of an eccentric disk (`δv_r ∝ e sin(φ − ϖ)`, `δv_φ ∝ e cos(φ − ϖ)`) is
//! averaged over each cell's `Δφ` as the density's is, so the binned disk reads `W_1 e`
//! (`W_1 = 1 − 4.0·10⁻⁴` at `n_φ = 64`; 10⁶ particles of `e = 0.1` without velocity noise on
//! 96 × 64 cells read `e − 4.1·10⁻⁵`, against `W_1 e − e = −4.0·10⁻⁵`), while the particles read `e` exactly.
//!
//! Numbers: `(5 s²/N)^{½}` for isotropic noise `s = σ/v_K`: a disk of 10⁵ particles with 1 %
//! velocity noise has an eccentricity floor of 7·10⁻⁵, against 3·10⁻³ from its `m = 1` mode.
//! The scalar mean `Σ m_p |e_p| / Σ m_p` ([`crate::DiscEccentricity::scalar_mean`]) has no
//! `N^{−½}`: it stays at `⟨|δe_p|⟩`, between `1.6 s` and `2.2 s` for isotropic noise, however
//! many particles there are.
//!
//! # Reproducibility
//! The deposition is one serial pass over the particles in their order: the result is the same
//! bits on every run and thread count.

use std::f64::consts::PI;
use std::ops::Range;

use ndarray::{Array2, ArrayView2};

use crate::alpha::PolarMesh;
use crate::summation::NeumaierSum;

/// Particles binned onto a polar mesh (module documentation, "Binning"): `Σ`, mass-weighted
/// `v_r` and `v_φ`, and particle counts per cell, with the mass that fell outside the mesh.
/// Build one per mesh and re-bin each snapshot with [`ParticleBinning::bin`] (no allocation
/// after construction).
#[derive(Clone, Debug, PartialEq)]
pub struct ParticleBinning {
    mesh: PolarMesh,
    sigma: Array2<f64>,
    v_r: Array2<f64>,
    v_phi: Array2<f64>,
    count: Array2<f64>,
    /// `Σ_p m_p` per ring.
    ring_mass: Vec<f64>,
    /// `Σ_p m_p²` per ring.
    ring_mass_squared: Vec<f64>,
    mass_inside: f64,
    mass_outside: f64,
    particles_off_mesh: usize,
}

impl ParticleBinning {
    /// Empty fields on `mesh` (every cell `Σ = 0`, count 0, velocities 0).
    pub fn new(mesh: PolarMesh) -> Self {
        let shape = (mesh.n_r(), mesh.n_phi());
        Self {
            sigma: Array2::zeros(shape),
            v_r: Array2::zeros(shape),
            v_phi: Array2::zeros(shape),
            count: Array2::zeros(shape),
            ring_mass: vec![0.0; mesh.n_r()],
            ring_mass_squared: vec![0.0; mesh.n_r()],
            mass_inside: 0.0,
            mass_outside: 0.0,
            particles_off_mesh: 0,
            mesh,
        }
    }

    /// Bins the particles at (`x`, `y`) relative to the accretor (length) with inertial
    /// velocities (`vx`, `vy`) (length/time) and masses `mass`, replacing the previous fields.
    /// A particle exactly at the origin (possible only if the mesh starts at `r = 0`) adds its
    /// mass and no velocity.
    ///
    /// # Panics
    /// If the slices differ in length, or a particle has a non-finite position or velocity or a
    /// negative or non-finite mass (naming the particle).
    pub fn bin(&mut self, x: &[f64], y: &[f64], vx: &[f64], vy: &[f64], mass: &[f64]) {
        let n = x.len();
        assert!(
            [y.len(), vx.len(), vy.len(), mass.len()]
                .iter()
                .all(|&l| l == n),
            "particle arrays must have equal lengths, got x {n}, y {}, vx {}, vy {}, mass {}",
            y.len(),
            vx.len(),
            vy.len(),
            mass.len()
        );
        let (n_r, n_phi) = (self.mesh.n_r(), self.mesh.n_phi());
        let dphi = self.mesh.delta_phi();
        let edges = self.mesh.edges();
        for field in [
            &mut self.sigma,
            &mut self.v_r,
            &mut self.v_phi,
            &mut self.count,
        ] {
            field.fill(0.0);
        }
        self.ring_mass.fill(0.0);
        self.ring_mass_squared.fill(0.0);
        let (mut inside, mut outside) = (NeumaierSum::new(), NeumaierSum::new());
        self.particles_off_mesh = 0;

        // Deposit mass, momentum components and counts (the fields hold sums until the end).
        for p in 0..n {
            let (px, py, m) = (x[p], y[p], mass[p]);
            assert!(
                px.is_finite() && py.is_finite() && vx[p].is_finite() && vy[p].is_finite(),
                "particle {p} has a non-finite position or velocity: \
                 (x, y) = ({px}, {py}), (vx, vy) = ({}, {})",
                vx[p],
                vy[p]
            );
            assert!(
                m.is_finite() && m >= 0.0,
                "particle {p} has mass {m}: masses must be finite and non-negative"
            );
            let r = px.hypot(py);
            let ring = edges.partition_point(|&e| e <= r);
            if ring == 0 || ring > n_r {
                if ring == 0 {
                    inside.add(m);
                } else {
                    outside.add(m);
                }
                self.particles_off_mesh += 1;
                continue;
            }
            let i = ring - 1;
            let phi = py.atan2(px);
            let phi = if phi < 0.0 { phi + 2.0 * PI } else { phi };
            // `φ + 2π` may round to 2π for a tiny negative φ: that is cell n_φ − 1.
            let k = ((phi / dphi) as usize).min(n_phi - 1);
            let (v_r, v_phi) = if r > 0.0 {
                ((px * vx[p] + py * vy[p]) / r, (px * vy[p] - py * vx[p]) / r)
            } else {
                (0.0, 0.0)
            };
            self.sigma[[i, k]] += m;
            self.v_r[[i, k]] += m * v_r;
            self.v_phi[[i, k]] += m * v_phi;
            self.count[[i, k]] += 1.0;
            self.ring_mass_squared[i] += m * m;
        }
        self.mass_inside = inside.total();
        self.mass_outside = outside.total();

        // Cell sums to Σ and mass-weighted velocities.
        for i in 0..n_r {
            let (r0, r1) = (edges[i], edges[i + 1]);
            let area = 0.5 * (r1 - r0) * (r1 + r0) * dphi;
            let mut ring_mass = NeumaierSum::new();
            for k in 0..n_phi {
                let cell_mass = self.sigma[[i, k]];
                ring_mass.add(cell_mass);
                if cell_mass > 0.0 {
                    self.v_r[[i, k]] /= cell_mass;
                    self.v_phi[[i, k]] /= cell_mass;
                } else {
                    self.v_r[[i, k]] = 0.0;
                    self.v_phi[[i, k]] = 0.0;
                }
                self.sigma[[i, k]] = cell_mass / area;
            }
            self.ring_mass[i] = ring_mass.total();
        }
    }

    /// The mesh.
    pub fn mesh(&self) -> &PolarMesh {
        &self.mesh
    }

    /// Surface density `Σ_ik = M_ik / ΔA_i` (mass/length²), `n_r × n_φ`, standard layout.
    pub fn sigma(&self) -> ArrayView2<'_, f64> {
        self.sigma.view()
    }

    /// Mass-weighted inertial radial velocity per cell (length/time); `0` in empty cells.
    pub fn v_r(&self) -> ArrayView2<'_, f64> {
        self.v_r.view()
    }

    /// Mass-weighted inertial azimuthal velocity per cell (length/time); `0` in empty cells.
    pub fn v_phi(&self) -> ArrayView2<'_, f64> {
        self.v_phi.view()
    }

    /// Particles per cell (an integer held as `f64`, exact below 2⁵³, so that it enters sums
    /// like the other fields).
    pub fn count(&self) -> ArrayView2<'_, f64> {
        self.count.view()
    }

    /// The fields as row-major slices `[n_r][n_φ]` (`sigma`, `v_r`, `v_phi`), the form the
    /// polar diagnostics take ([`crate::AzimuthalFourier::spectrum`],
    /// [`crate::polar_disc_eccentricity`], [`crate::PolarFields`]).
    pub fn slices(&self) -> [&[f64]; 3] {
        [&self.sigma, &self.v_r, &self.v_phi].map(|field| {
            field
                .as_slice()
                .expect("fields are built in standard layout")
        })
    }

    /// Mass binned on the mesh, `Σ_ik Σ_ik ΔA_i` (mass), compensated in ring order.
    pub fn binned_mass(&self) -> f64 {
        let mut total = NeumaierSum::new();
        for &m in &self.ring_mass {
            total.add(m);
        }
        total.total()
    }

    /// Mass of the particles inside the mesh's inner edge, not binned (mass).
    pub fn mass_inside(&self) -> f64 {
        self.mass_inside
    }

    /// Mass of the particles at or beyond the mesh's outer edge, not binned (mass).
    pub fn mass_outside(&self) -> f64 {
        self.mass_outside
    }

    /// Number of particles not binned (inside the inner or beyond the outer edge).
    pub fn particles_off_mesh(&self) -> usize {
        self.particles_off_mesh
    }

    /// Binned mass of each ring (mass), `n_r` values.
    pub fn ring_mass(&self) -> &[f64] {
        &self.ring_mass
    }

    /// The effective number of particles `N_eff = (Σ m_p)² / Σ m_p²` of the rings `rows`
    /// (the particle count for equal masses): the `N` of the shot-noise floors
    /// ([`mode_noise`], [`eccentricity_vector_noise`]) of a mode or eccentricity measured over
    /// those rows. `0` for rows without mass.
    ///
    /// # Panics
    /// If `rows` is empty or extends beyond `n_r`.
    pub fn effective_particles(&self, rows: Range<usize>) -> f64 {
        assert!(
            rows.start < rows.end && rows.end <= self.mesh.n_r(),
            "row range {rows:?} must be non-empty and inside 0..{}",
            self.mesh.n_r()
        );
        let (mut mass, mut squares) = (NeumaierSum::new(), NeumaierSum::new());
        for i in rows {
            mass.add(self.ring_mass[i]);
            squares.add(self.ring_mass_squared[i]);
        }
        let (mass, squares) = (mass.total(), squares.total());
        if squares > 0.0 {
            mass * mass / squares
        } else {
            0.0
        }
    }
}

/// The NGP assignment window `W_m = sinc(m Δφ/2) = sin(m π/n_φ) / (m π/n_φ)` (dimensionless;
/// module documentation, "Why NGP"): the factor by which binning onto `n_φ` azimuthal cells
/// multiplies the mode `c_m` of a distribution smooth on the cell scale (exactly, for one
/// planted harmonic). `1` for `m = 0`.
///
/// # Panics
/// If `n_phi == 0`.
pub fn ngp_window(m: usize, n_phi: usize) -> f64 {
    assert!(n_phi > 0, "ngp_window needs n_phi >= 1");
    let x = PI * m as f64 / n_phi as f64;
    if m == 0 { 1.0 } else { x.sin() / x }
}

/// A Rayleigh-distributed noise amplitude: the modulus of a 2-D Gaussian vector with
/// independent components of equal variance (module documentation).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RayleighFloor {
    /// `⟨A²⟩^{½}` (units of the amplitude).
    pub rms: f64,
}

impl RayleighFloor {
    /// Standard deviation of each Cartesian component, `rms / √2`.
    pub fn component_sigma(&self) -> f64 {
        self.rms / 2.0_f64.sqrt()
    }

    /// Mean amplitude `⟨A⟩ = rms √π / 2`.
    pub fn mean(&self) -> f64 {
        self.rms * PI.sqrt() / 2.0
    }

    /// The amplitude exceeded with probability `probability`: `P(A > a) = exp(−a²/rms²)`,
    /// so `a = rms (−ln p)^{½}` (e.g. `p = 10⁻³`: `2.63 rms`).
    ///
    /// # Panics
    /// If `probability` is not in `(0, 1]`.
    pub fn exceeded_with_probability(&self, probability: f64) -> f64 {
        assert!(
            probability > 0.0 && probability <= 1.0,
            "probability {probability} must be in (0, 1]"
        );
        self.rms * (-probability.ln()).sqrt()
    }
}

/// The shot-noise floor of `A_m = |c_m|/c_0`, `m ≥ 1`, of an axisymmetric distribution of
/// `n_eff` effective particles (the rings' [`ParticleBinning::effective_particles`]):
/// Rayleigh with `⟨A_m²⟩^{½} = n_eff^{−½}`, for any `m` with `2m` not a multiple of `n_φ`.
///
/// # Panics
/// If `n_eff` is not positive.
pub fn mode_noise(n_eff: f64) -> RayleighFloor {
    assert!(n_eff > 0.0, "mode_noise needs n_eff > 0, got {n_eff}");
    RayleighFloor {
        rms: n_eff.sqrt().recip(),
    }
}

/// The floor of the disk eccentricity measured as the global `m = 1` strength `A_1` (which
/// equals `e` for a disk of common `e` and `ϖ`, module documentation): that of
/// [`mode_noise`], `⟨e²⟩^{½} = n_eff^{−½}`, set by the particles' positions.
///
/// # Panics
/// If `n_eff` is not positive.
pub fn m1_eccentricity_noise(n_eff: f64) -> RayleighFloor {
    mode_noise(n_eff)
}

/// The floor of the mass-weighted eccentricity vector `|Σ m_p e_p| / Σ m_p` of a cold circular
/// disk of `n_eff` effective particles whose velocities carry independent errors of
/// dispersions `s_r v_K` (radial) and `s_phi v_K` (azimuthal), measured from the particles
/// (`dr_over_r = 0`) or from cells of radial width `Δr = dr_over_r · r`:
/// `⟨|ē|²⟩ = (4 s_φ² + s_r² + (Δr/r)²/12) / n_eff` (module documentation).
///
/// # Panics
/// If `n_eff` is not positive or a dispersion or width is negative.
pub fn eccentricity_vector_noise(
    n_eff: f64,
    s_r: f64,
    s_phi: f64,
    dr_over_r: f64,
) -> RayleighFloor {
    assert!(
        n_eff > 0.0,
        "eccentricity_vector_noise needs n_eff > 0, got {n_eff}"
    );
    assert!(
        s_r >= 0.0 && s_phi >= 0.0 && dr_over_r >= 0.0,
        "velocity dispersions and cell width must be non-negative, got s_r = {s_r}, \
         s_phi = {s_phi}, dr/r = {dr_over_r}"
    );
    RayleighFloor {
        rms: ((4.0 * s_phi * s_phi + s_r * s_r + dr_over_r * dr_over_r / 12.0) / n_eff).sqrt(),
    }
}

/// The standard deviations `(σ(A_m), σ(φ_m))` (dimensionless, radians) of the amplitude and
/// crest phase of a planted mode `Σ ∝ 1 + a cos(m(φ − φ_0))`, `amplitude = a/2` (the `A_m` it
/// plants), measured from `n_eff` effective particles binned with window `window`
/// ([`ngp_window`]; `1` for unbinned particles): `σ(A_m) = ((½ − W² A²)/N_eff)^{½}`,
/// `σ(φ_m) = 1/(m W A (2 N_eff)^{½})`. Valid for `W A ≫ N_eff^{−½}`.
///
/// # Panics
/// If `n_eff` or `amplitude` is not positive, `m == 0`, or `window` is not in `(0, 1]`.
pub fn planted_mode_sigmas(n_eff: f64, amplitude: f64, m: usize, window: f64) -> (f64, f64) {
    assert!(
        n_eff > 0.0 && amplitude > 0.0 && m > 0 && window > 0.0 && window <= 1.0,
        "planted_mode_sigmas needs n_eff > 0, amplitude > 0, m >= 1 and 0 < window <= 1, \
         got {n_eff}, {amplitude}, {m}, {window}"
    );
    let a = window * amplitude;
    (
        ((0.5 - a * a) / n_eff).sqrt(),
        1.0 / (m as f64 * a * (2.0 * n_eff).sqrt()),
    )
}
