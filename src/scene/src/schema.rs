//! The scene schema: serde types with defaults. Units are the code units of
//! `roche-potential` (G M = 1 for a single star).

use serde::{Deserialize, Serialize};

use crate::grid::GridConfig;

/// A complete, typed scene. Build it with [`Scene::parse`] or [`Scene::from_path`], which
/// also validate it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scene {
    /// Short name: letters, digits, `-` and `_`. Names the default output directory.
    pub name: String,
    /// Free text shown by `roche check` and stored in the outputs.
    #[serde(default)]
    pub description: String,
    /// The gravitational field.
    pub gravity: Gravity,
    /// The initial surface-density profile.
    pub disk: Disk,
    /// The equation of state and whether the pressure force is on.
    pub eos: Eos,
    /// The viscosity (SPH artificial-viscosity form, or none).
    pub viscosity: Viscosity,
    /// Selects and configures the SPH solver.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sph: Option<SphConfig>,
    /// Selects and configures the grid solver.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub grid: Option<GridConfig>,
    /// Gas injected through the inner Lagrangian point (`[stream]`; binary scenes).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stream: Option<Stream>,
    /// Mass added on circular Keplerian orbits about the central star (`[source]`; SPH).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub source: Option<Source>,
    /// Run length and snapshot cadence.
    pub run: Run,
    /// The time-averaged disk diagnostics of a binary run (`[diagnostics]`, optional).
    #[serde(default)]
    pub diagnostics: Diagnostics,
    /// Where and how outputs are written.
    #[serde(default)]
    pub output: Output,
}

/// The gravitational field (`[gravity]`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case", deny_unknown_fields)]
pub enum Gravity {
    /// A single point mass at the origin.
    PointMass {
        /// `G M` in code units (> 0); 1 in the seed's units.
        #[serde(default = "one")]
        gm: f64,
    },
    /// A circular binary with mass ratio `q = M₂ / M₁`, in units G(M₁+M₂) = 1, a = 1,
    /// Ω_orb = 1. The mesh (grid) or the particles' frame (SPH) is centred on the primary and
    /// corotates with the binary; the secondary sits at distance 1 on the `φ = 0` axis.
    Binary {
        /// Mass ratio `M₂ / M₁` (in [10⁻³, 20]).
        q: f64,
        /// The azimuthal orders `m` of the secondary's tidal potential about the primary to
        /// keep (each in 0..=64), e.g. `[3]` for Heemskerk's (1994) resonant-only run. Absent:
        /// the whole field in closed form, indirect term included.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        tidal_modes: Option<Vec<usize>>,
        /// The time `τ` (code units, > 0) over which the tide is switched on, its strength
        /// `sin²(π t / 2τ)` until then, so that a disk laid on circular orbits follows the
        /// tide's forced state rather than starting with a free eccentric mode of its size
        /// (SPH only). Absent: the whole tide from `t = 0`.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        tide_ramp: Option<f64>,
    },
    /// No gravity (the grid solver's gas-dynamics tests).
    None {},
}

/// Mass transfer through L1 (`[stream]`).
///
/// On the grid it is an inflow sector of the outer boundary facing the secondary
/// (`|φ| < width/2`), whose ghost cells hold the stream's state with `v_φ = 0` in the
/// corotating frame (the practice of Ju, Stone & Zhu 2016, ApJ 823, 81); the rest of the outer
/// edge lets gas leave and none enter. Keys `density` and `width_degrees`.
///
/// In SPH, particles are injected just inside L1 at the mass rate `mdot`, moving at `speed`
/// along the Lubow & Shu (1975, ApJ 198, 383) stream direction, spread across the nozzle with
/// the Gaussian width `spread` (`roche_sph::L1Stream`). Keys `mdot`, `particle_mass` or
/// `particles`, `spread`, `offset`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Stream {
    /// Surface density of the inflowing gas (> 0; grid).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub density: Option<f64>,
    /// Inflow speed (> 0), units of `a Ω_orb`: inward radial on the grid; along the stream
    /// direction, corotating frame, in SPH.
    pub speed: f64,
    /// Full angular width of the inflow sector, degrees (in (0, 90]; grid).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub width_degrees: Option<f64>,
    /// Sound speed of the inflowing gas (`P = Σ c² / γ`) for an adiabatic gas (default
    /// `eos.sound_speed`); an isothermal gas has the sound speed of the edge (grid).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sound_speed: Option<f64>,
    /// Mass transfer rate `Ṁ` (> 0), mass per time (SPH).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mdot: Option<f64>,
    /// Mass of each injected particle (> 0; SPH). Give this or `particles`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub particle_mass: Option<f64>,
    /// Particles to inject over `run.t_end` (in [1, 10⁸]; SPH): sets the particle mass
    /// `mdot · t_end / particles`. Give this or `particle_mass`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub particles: Option<usize>,
    /// Gaussian width (standard deviation) of the injection heights across the L1 nozzle,
    /// units of `a` (in [0, 0.1]; SPH). Default: isothermal gas at rest in the nozzle's
    /// potential, `c / (A − 1)^{1/2}` (`eos.sound_speed = c`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub spread: Option<f64>,
    /// Distance of the injection point inside L1 along the line of centres, units of `a`
    /// (in (0, 0.1]; SPH; default 0.01).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub offset: Option<f64>,
}

/// Mass added on circular Keplerian orbits in an annulus about the central star (SPH): the
/// inner-disk feeding of Murray (1996, MNRAS 279, 402), run (ii).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Source {
    /// Mass rate `Ṁ` (> 0), mass per time.
    pub mdot: f64,
    /// Radius of the annulus's centre (> 0; inside the primary's Roche lobe in a binary).
    pub radius: f64,
    /// Half-width of the annulus (in [0, radius); default 0: one circle).
    #[serde(default)]
    pub half_width: f64,
    /// Mass of each particle (> 0). Give this or `particles`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub particle_mass: Option<f64>,
    /// Particles to add over `run.t_end` (in [1, 10⁸]): sets the particle mass
    /// `mdot · t_end / particles`. Give this or `particle_mass`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub particles: Option<usize>,
}

impl Source {
    /// The particle mass: `particle_mass`, or `mdot · t_end / particles` (a validated scene
    /// has one of them).
    pub fn particle_mass(&self, t_end: f64) -> f64 {
        self.particle_mass
            .unwrap_or_else(|| self.mdot * t_end / self.particles.unwrap_or(1) as f64)
    }
}

impl Stream {
    /// The SPH injection offset inside L1: `offset`, default 0.01 a.
    pub fn injection_offset(&self) -> f64 {
        self.offset.unwrap_or(0.01)
    }
}

/// The initial disk (`[disk]`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "profile", rename_all = "kebab-case", deny_unknown_fields)]
pub enum Disk {
    /// `Σ(r) = Σ₀ exp(-(r - r₀)² / l²)` (the seed's equation 8), laid down out to
    /// `r₀ ± truncate · l`.
    GaussianRing {
        /// Peak surface density `Σ₀` (> 0).
        sigma0: f64,
        /// Ring radius `r₀` (> 0).
        r0: f64,
        /// Gaussian width `l` (> 0): note `l²`, not `2σ²`, in the exponent.
        width: f64,
        /// Half-extent of the laid-down ring in units of `l` (default 2).
        #[serde(default = "two")]
        truncate: f64,
        /// Initial radial velocity (default `none`).
        #[serde(default)]
        drift: Drift,
        /// The ν of the `viscous` drift (L² T⁻¹, > 0); default the scene's own. A control
        /// can start from the drift of one ν and apply another (or none).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        drift_viscosity: Option<f64>,
    },
    /// `Σ(r) = Σ₀ (r / r_in)^(-index)` between `r_in` and `r_out`.
    PowerLaw {
        /// Surface density at `r_in` (> 0).
        sigma0: f64,
        /// Inner radius (> 0).
        r_in: f64,
        /// Outer radius (> r_in).
        r_out: f64,
        /// Power-law index (Σ ∝ r^-index).
        index: f64,
        /// Initial radial velocity (default `none`).
        #[serde(default)]
        drift: Drift,
        /// The eccentricity `e` (in [0, 0.5)) of the orbit every element starts on, all with
        /// the periastron on `+x` (toward the secondary in a binary): an eccentric seed for a
        /// tide that forces none, as the m = 3 term alone (Heemskerk 1994, A&A 288, 807).
        /// Absent: circular orbits ([`eccentric_orbit_velocity`](crate::eccentric_orbit_velocity)).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        eccentricity: Option<f64>,
        /// The ν of the `viscous` drift (L² T⁻¹, > 0); default the scene's own. A control
        /// can start from the drift of one ν and apply another (or none).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        drift_viscosity: Option<f64>,
    },
    /// The steady accretion disk of a Shakura–Sunyaev viscosity with a zero-torque inner
    /// edge (Pringle 1981, ARA&A 19, 137): `ν Σ = (Ṁ/3π) [1 − (r_in/r)^{1/2}]` with
    /// `ν = α c(r)²/Ω_K(r)`, inflow `v_r = −Ṁ/(2π r Σ)`, and the pressure-supported `v_φ`,
    /// laid down over the whole mesh outside `r_in` (grid solver; a point mass or the
    /// primary of a binary for `Ω_K`, an isothermal or locally isothermal gas for `c(r)`). With
    /// `c = c₀ r^{-1/2}` about a point mass, `ν = α c₀² r^{1/2}/(G M)^{1/2}`. See
    /// [`Scene::steady_accretion`].
    SteadyAccretion {
        /// The accretion rate `Ṁ` (> 0), mass per time.
        mdot: f64,
        /// The zero-torque radius `r_in` (> 0): `Σ = 0` there and inside.
        r_in: f64,
        /// The α the state is steady for (in (0, 10]); default `viscosity.alpha`. A control
        /// can start from the steady disk of one α and apply another (or none).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        alpha: Option<f64>,
    },
    /// No initial gas.
    Empty {},
    /// The state of a grid snapshot (`snap-NNNN.nc` of an earlier grid run on the same mesh):
    /// a run that starts where another one stopped, e.g. from a disk that a long run has
    /// brought to its saturated state. The run's clock starts again at 0 (the binary frame's
    /// physics does not depend on time); the snapshot's own time is recorded in the summary.
    Snapshot {
        /// The snapshot file; a relative path is relative to the scene file's directory.
        file: String,
    },
    /// Uniform gas (grid solver): density `density`, Cartesian velocity
    /// `(velocity_x, velocity_y)`, pressure from the equation of state.
    Uniform {
        /// Density (> 0).
        density: f64,
        /// x velocity (default 0).
        #[serde(default)]
        velocity_x: f64,
        /// y velocity (default 0).
        #[serde(default)]
        velocity_y: f64,
    },
    /// Gas at rest on the mesh (in the corotating frame of a binary) in hydrostatic
    /// equilibrium with the potential the grid solver uses (grid solver, polar mesh,
    /// isothermal or adiabatic gas):
    ///
    /// `Σ = Σ₀ exp(−(Φ − Φ(r₀, 90°))/c_T²)`, `P = Σ c_T²`, `v = 0`,
    ///
    /// where `Φ = −G M/r` for a point mass, and for a binary the Roche potential about the
    /// primary, `Φ = −μ₁/r + Φ_T − ½ Ω² r²` with the tide `Φ_T` of `gravity.tidal_modes`
    /// (indirect term included; units G(M₁+M₂) = a = Ω = 1). `c_T = eos.sound_speed` for an
    /// isothermal gas and `c_T² = c²/γ` for an adiabatic one (the `P = Σ c²/γ` of the other
    /// disks). The exact steady state of the equations the grid solves, so the scheme's
    /// departure from it is its error in balancing pressure against gravity, centrifugal
    /// force and tide.
    Hydrostatic {
        /// Surface density at the reference point `(r0, φ = 90°)` (> 0).
        sigma0: f64,
        /// Distance of the reference point from the origin (> 0): the primary of a binary, on
        /// the line through it perpendicular to the line of centres.
        r0: f64,
    },
    /// A spinning acoustic mode of the annulus between the mesh's walls (grid solver, polar
    /// mesh, reflecting radial edges, no gravity, inviscid isothermal or adiabatic gas): the
    /// exact solution of the linearised equations, `ρ = ρ₀ [1 + A R(kr) cos(mφ − ωt)]` with
    /// the Bessel shape `R` of radial order `radial_order` (`R = 1` at the inner wall) and
    /// `ω = c k` (`roche_grid::acoustic_mode`). The gas is at rest at `density` and
    /// `eos.sound_speed` (`P₀ = ρ₀ c²`, or `ρ₀ c²/γ` for an adiabatic gas).
    AcousticMode {
        /// Background density ρ₀ (> 0).
        density: f64,
        /// Relative density amplitude `A` at the inner wall (in (0, 0.01]: the solution is
        /// that of the linearised equations).
        amplitude: f64,
        /// Azimuthal order `m` (in 0..=32; 0 is a standing axisymmetric wave).
        m: usize,
        /// Radial order `j` (in 1..=16): the `j`-th wavenumber that fits between the walls.
        radial_order: usize,
    },
    /// A Riemann problem along x (grid solver, Cartesian mesh, adiabatic gas): the states
    /// `[density, velocity, pressure]` left and right of `x0`.
    ShockTube {
        /// `[ρ, u, P]` for `x < x0`.
        left: [f64; 3],
        /// `[ρ, u, P]` for `x > x0`.
        right: [f64; 3],
        /// Initial position of the discontinuity.
        x0: f64,
    },
}

/// The initial radial velocity of the disk.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Drift {
    /// Circular orbits, `v_r = 0`.
    #[default]
    None,
    /// The viscous (Lynden-Bell & Pringle 1974) drift of the initial profile,
    /// `v_r = -3 / (Σ r^{1/2}) ∂(ν Σ r^{1/2})/∂r`, with the scene's nominal ν. A disk whose
    /// viscous time across its own width is not long against the orbital period (the seed's
    /// narrow ring: l²/ν ≈ 2.5 against 1/Ω ≈ 0.8) otherwise starts with an epicyclic transient
    /// that the diffusion equation does not describe.
    Viscous,
}

/// Which equation of state.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum EosKind {
    /// `P = c² Σ` with one sound speed everywhere.
    Isothermal,
    /// `P = c(r)² Σ` with `c(r) = c₀ r^index` (grid solver): a disk of fixed aspect ratio
    /// for `index = -1/2`.
    LocallyIsothermal,
    /// `P = (γ - 1) Σ e`, the energy equation carried (grid solver).
    Adiabatic,
}

/// The equation of state (`[eos]`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Eos {
    /// The equation of state (default `isothermal`).
    #[serde(default = "isothermal")]
    pub kind: EosKind,
    /// Sound speed `c` (> 0), code units: the isothermal value, `c₀` (at r = 1) for
    /// `locally-isothermal`, the initial adiabatic sound speed of a disk (`P = Σ c² / γ`)
    /// for `adiabatic`. The SPH artificial viscosity uses it even when the pressure force is
    /// off. Not used by a shock tube, which gives its pressures.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sound_speed: Option<f64>,
    /// Power-law index of `c(r) ∝ r^index` for `locally-isothermal` (default -0.5).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sound_speed_index: Option<f64>,
    /// Adiabatic index γ for `kind = "adiabatic"` (in (1, 3]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gamma: Option<f64>,
    /// Whether the pressure force is computed (default true). `false` gives the seed's
    /// pressure-free ring test.
    #[serde(default = "yes")]
    pub pressure: bool,
}

/// The viscosity (`[viscosity]`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case", deny_unknown_fields)]
pub enum Viscosity {
    /// The seed's linear SPH artificial viscosity with the compressive switch disabled
    /// (Murray 1996, eqs. 2–3 with β = 0): shear viscosity `ν = ζ c h / 8` in 2-D.
    SphLinear {
        /// Linear coefficient `ζ` (> 0).
        zeta: f64,
        /// Softening `η` of μ_ab in units of h (default 0.1).
        #[serde(default = "eta_default")]
        eta: f64,
    },
    /// Monaghan's (1992) artificial viscosity: linear `ζ` and quadratic `β` terms, applied
    /// only to approaching pairs (the compressive switch on).
    Monaghan {
        /// Linear coefficient `ζ` (≥ 0).
        zeta: f64,
        /// Quadratic coefficient `β` (≥ 0, default 2).
        #[serde(default = "two")]
        beta: f64,
        /// Softening `η` of μ_ab in units of h (default 0.1).
        #[serde(default = "eta_default")]
        eta: f64,
    },
    /// Constant kinematic viscosity `ν`. Grid solver: the explicit Navier–Stokes stress. SPH:
    /// the seed's linear term with `ζ_a = 8 ν / (c h_a)` per particle (Murray 1996, eq. 7),
    /// whose bulk part is fixed (`bulk` must be 5/3).
    Constant {
        /// `ν` (> 0), code units.
        nu: f64,
        /// Bulk viscosity in units of the shear viscosity: the stress gains
        /// `bulk · Σ ν (∇·v) δ_ij` (default 0, a Navier–Stokes fluid with no bulk
        /// viscosity). `5/3` gives the operator `ν [∇²v + 2 ∇(∇·v)]` of the seed's SPH linear
        /// term (Murray 1996), for comparing the two methods on the same equations.
        #[serde(default)]
        bulk: f64,
    },
    /// `ν = ν₀ (r / radius)^index`, r the distance from the central mass (the primary of a
    /// binary). Grid solver: the explicit stress. SPH: `ζ_a = 8 ν(r_a) / (c h_a)` per
    /// particle and the pair mean of ζ (`bulk` must be 5/3).
    PowerLaw {
        /// `ν₀`, the value at `radius` (> 0).
        nu0: f64,
        /// Power-law index.
        index: f64,
        /// The radius where `ν = ν₀` (> 0, default 1).
        #[serde(default = "one")]
        radius: f64,
        /// Bulk viscosity in units of the shear viscosity: the stress gains
        /// `bulk · Σ ν (∇·v) δ_ij` (default 0, a Navier–Stokes fluid with no bulk
        /// viscosity). `5/3` gives the operator `ν [∇²v + 2 ∇(∇·v)]` of the seed's SPH linear
        /// term (Murray 1996), for comparing the two methods on the same equations.
        #[serde(default)]
        bulk: f64,
    },
    /// Shakura & Sunyaev (1973): `ν = α c² / Ω_K` (`Ω_K` of the point mass, or of the
    /// primary of a binary). SPH (isothermal): `ζ_a = 8 ν(r_a) / (c h_a)` per particle, as
    /// for `power-law` with index 3/2 (`bulk` must be 5/3).
    Alpha {
        /// `α` (> 0).
        alpha: f64,
        /// Bulk viscosity in units of the shear viscosity: the stress gains
        /// `bulk · Σ ν (∇·v) δ_ij` (default 0, a Navier–Stokes fluid with no bulk
        /// viscosity). `5/3` gives the operator `ν [∇²v + 2 ∇(∇·v)]` of the seed's SPH linear
        /// term (Murray 1996), for comparing the two methods on the same equations.
        #[serde(default)]
        bulk: f64,
    },
    /// No viscosity.
    None {},
}

/// How the SPH smoothing length is set.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Smoothing {
    /// One fixed `h` for every particle (the seed's choice).
    Fixed,
    /// `h_a = h_factor (m_a / Σ_a)^{1/2}`, solved with the density each step.
    Variable,
}

/// How SPH particles share the time step.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Timestepping {
    /// One step for all particles, the smallest any particle needs.
    #[default]
    Global,
    /// Power-of-two block steps `dt_k = Δ / 2^k`, each particle on the level its own limits
    /// set and within a factor 4 of its neighbours' steps (Saitoh & Makino 2009, ApJ 697,
    /// L99).
    Block,
}

/// The SPH kernel.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Kernel {
    /// The M4 cubic spline (Monaghan & Lattanzio 1985) with support radius 2h.
    CubicSpline,
}

/// The SPH solver (`[sph]`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SphConfig {
    /// Total particle count (≥ 1).
    pub particles: usize,
    /// Number of equally spaced concentric rings the particles are laid in (≥ 1).
    pub rings: usize,
    /// Fixed or variable smoothing length (default `fixed`).
    #[serde(default = "fixed")]
    pub smoothing: Smoothing,
    /// Smoothing length `h` (> 0): the value for `fixed`, the starting guess for `variable`.
    pub h: f64,
    /// `h_factor` in `h = h_factor (m / Σ)^{1/2}` for variable smoothing (default 1.2).
    #[serde(default = "h_factor_default")]
    pub h_factor: f64,
    /// Largest smoothing length of variable smoothing (length, ≥ `h`; default none). An
    /// isolated particle (a stream particle just born into an empty lobe) has `Σ = m W(0)/h²`,
    /// so `h_factor (m/Σ)^{1/2}` grows it by `h_factor/W(0)^{1/2}` (1.78 for the cubic spline
    /// and 1.2) every step until it finds neighbours; the cap stops that.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub h_max: Option<f64>,
    /// The smoothing kernel (default `cubic-spline`).
    #[serde(default = "cubic_spline")]
    pub kernel: Kernel,
    /// Courant factor of the signal-speed time step (default 0.3).
    #[serde(default = "courant_default")]
    pub courant: f64,
    /// Factor of the force time step `dt = f (h / |a|)^{1/2}` (default 0.25).
    #[serde(default = "force_factor_default")]
    pub force_factor: f64,
    /// `global` (default) or `block` time steps.
    #[serde(default)]
    pub timestepping: Timestepping,
    /// The SPH solver's shock capturing for an inviscid scene (`viscosity.kind = "none"`):
    /// what the grid's Riemann solver is to the grid, a property of the method and not of the
    /// shared physics (default none: no dissipation at all).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shock_capturing: Option<ShockCapturing>,
    /// Particles closer than this to the primary (the origin) are removed and counted as
    /// accreted (> 0, length; default none).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub accretion_radius: Option<f64>,
    /// Particles farther than this from the origin are removed and counted as lost (length,
    /// greater than `accretion_radius`; default none). In a binary, particles that leave the
    /// primary's Roche lobe are always removed as lost.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub outer_radius: Option<f64>,
}

/// The SPH solver's shock capturing (`[sph.shock_capturing]`): Monaghan's (1992) artificial
/// viscosity with the compressive switch on, `Π_ab = (β μ² − ζ c̄ μ)/ρ̄` for approaching pairs
/// only, the SPH counterpart of the grid's upwind fluxes for a scene with no physical viscosity.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShockCapturing {
    /// Linear coefficient `ζ` (Monaghan's α; default 1).
    #[serde(default = "one")]
    pub zeta: f64,
    /// Quadratic coefficient `β` (default 2).
    #[serde(default = "two")]
    pub beta: f64,
    /// Softening `η` of μ_ab in units of h (default 0.1).
    #[serde(default = "eta_default")]
    pub eta: f64,
}

/// Run length (`[run]`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Run {
    /// End time (> 0), code units.
    pub t_end: f64,
    /// Number of equally spaced snapshots after the initial one (≥ 1); snapshot 0 is t = 0.
    pub snapshots: usize,
    /// Stop with an error if the run needs more steps than this (default 10⁸).
    #[serde(default = "max_steps_default")]
    pub max_steps: u64,
}

/// Time-averaged disk diagnostics (`[diagnostics]`) of a binary run on a polar mesh: the
/// three α estimates (Reynolds stress, mass flux and angular-momentum flux, which Ju, Stone &
/// Zhu 2016, ApJ 823, 81, show to differ for shock-driven accretion), the azimuthal modes of Σ
/// and the spiral pitch angle beside its linear WKB value, sampled with the time series and
/// averaged over a window that ends at `run.t_end`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Diagnostics {
    /// Start of the averaging window, code time (in [0, run.t_end)); default: the last 40 %
    /// of the run.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub average_from: Option<f64>,
    /// The disk edge is where the window-averaged `⟨Σ⟩` falls below this fraction of its
    /// peak (in (0, 1), default 0.01).
    #[serde(default = "edge_fraction_default")]
    pub edge_fraction: f64,
    /// The radii `[r₁, r₂]` over which α, the mode powers and the pitch angle are reported;
    /// default `[0.5, 0.9]` × the measured disk radius (the outer disk).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub annulus: Option<[f64; 2]>,
    /// A second averaging window `[t0, t1]` (code time, `0 ≤ t0 < t1 ≤ run.t_end`) for the
    /// disk's adjustment from its initial state, whose α estimates `summary.json` reports
    /// as `transient_*` beside the main window's: Blondin (2000) measured his α ≈ 0.1 over
    /// the first few orbits, while the tide truncates the disk. Absent: none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub transient_window: Option<[f64; 2]>,
    /// The kinematic viscosity (code units, L² T⁻¹) a ring test's fitted ν is compared with
    /// (> 0); default the scene's own, `ζ c h / 8` or `viscosity.nu`. Needed to measure a
    /// ring with `viscosity.kind = "none"`: the control that must fit ν ≈ 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reference_viscosity: Option<f64>,
    /// The power-law index n of the `ν(R) = ν(r0) (R/r0)^n` a ring test is compared with
    /// (in [-4, 1.9]); default the scene's own ([`Scene::viscosity_index`]). Set to measure a
    /// ring against the wrong profile: the control that shows the fit tells profiles apart.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reference_index: Option<f64>,
    /// Rings of the log-polar mesh an SPH binary run's particles are binned onto, from the
    /// accretion radius to L1 (in [4, 1000]; default [`Diagnostics::SPH_BIN_RINGS`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub n_r: Option<usize>,
    /// Azimuthal cells of that mesh (in [18, 4096]: m = 8 needs 2·8 + 1 at least, and 18
    /// keeps the NGP window of m = 8 above one half; default [`Diagnostics::SPH_BIN_SECTORS`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub n_phi: Option<usize>,
}

impl Default for Diagnostics {
    fn default() -> Self {
        Self {
            average_from: None,
            edge_fraction: edge_fraction_default(),
            annulus: None,
            transient_window: None,
            reference_viscosity: None,
            reference_index: None,
            n_r: None,
            n_phi: None,
        }
    }
}

impl Diagnostics {
    /// Default rings of the SPH binning mesh: 24 log-spaced rings over the ~1 decade from
    /// the accretion radius to L1 (each ring Δr/r ≈ 0.1, several smoothing lengths wide).
    pub const SPH_BIN_RINGS: usize = 24;
    /// Default azimuthal cells of the SPH binning mesh: 32, the fewest powers of two that
    /// keep the NGP window `sinc(π m/n_φ)` of every m ≤ 8 at 0.90 or above.
    pub const SPH_BIN_SECTORS: usize = 32;

    /// The start of the averaging window of a run to `t_end`.
    pub fn window_start(&self, t_end: f64) -> f64 {
        self.average_from.unwrap_or(0.6 * t_end)
    }
}

/// NetCDF flavour of the snapshots.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum NetcdfFormat {
    /// NetCDF-3 64-bit offset, pure Rust, always available.
    Classic,
    /// Compressed NetCDF-4 (needs the `netcdf4` build feature).
    Netcdf4,
}

/// Outputs (`[output]`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Output {
    /// Run directory (default `runs/<name>`); `--out` overrides it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dir: Option<String>,
    /// Snapshot format (default `classic`).
    #[serde(default = "classic")]
    pub format: NetcdfFormat,
    /// Whether PNG plots are drawn (default true).
    #[serde(default = "yes")]
    pub plots: bool,
}

impl Default for Output {
    fn default() -> Self {
        Self {
            dir: None,
            format: NetcdfFormat::Classic,
            plots: true,
        }
    }
}

impl Scene {
    /// The nominal constant kinematic viscosity: `ζ c h / 8` for the SPH
    /// artificial-viscosity forms (exact in the continuum limit for `sph-linear`), `ν` for
    /// `constant`; `None` for an inviscid scene, a radius-dependent ν, or an SPH form
    /// without `[sph]`.
    pub fn nominal_viscosity(&self) -> Option<f64> {
        match self.viscosity {
            Viscosity::SphLinear { zeta, .. } | Viscosity::Monaghan { zeta, .. } => {
                let sph = self.sph.as_ref()?;
                Some(zeta * self.eos.sound_speed? * sph.h / 8.0)
            }
            Viscosity::Constant { nu, .. } => Some(nu),
            Viscosity::PowerLaw { .. } | Viscosity::Alpha { .. } | Viscosity::None {} => None,
        }
    }

    /// The viscosity a ring test is compared with: `diagnostics.reference_viscosity`, or
    /// the [`Scene::nominal_viscosity`].
    pub fn reference_viscosity(&self) -> Option<f64> {
        self.diagnostics
            .reference_viscosity
            .or_else(|| self.nominal_viscosity())
    }

    /// The ν of the initial viscous drift: `disk.drift_viscosity`, or the
    /// [`Scene::nominal_viscosity`].
    pub fn drift_viscosity(&self) -> Option<f64> {
        match self.disk {
            Disk::GaussianRing {
                drift_viscosity, ..
            }
            | Disk::PowerLaw {
                drift_viscosity, ..
            } => drift_viscosity.or_else(|| self.nominal_viscosity()),
            _ => None,
        }
    }

    /// The eccentricity of the orbits the disk starts on (`disk.eccentricity`; 0 where the
    /// profile has none).
    pub fn initial_eccentricity(&self) -> f64 {
        match self.disk {
            Disk::PowerLaw { eccentricity, .. } => eccentricity.unwrap_or(0.0),
            _ => 0.0,
        }
    }

    /// The initial radial drift the disk asks for.
    pub fn drift(&self) -> Drift {
        match self.disk {
            Disk::GaussianRing { drift, .. } | Disk::PowerLaw { drift, .. } => drift,
            Disk::SteadyAccretion { .. }
            | Disk::Empty {}
            | Disk::Snapshot { .. }
            | Disk::Uniform { .. }
            | Disk::Hydrostatic { .. }
            | Disk::AcousticMode { .. }
            | Disk::ShockTube { .. } => Drift::None,
        }
    }

    /// The run directory: `output.dir`, or `runs/<name>`.
    pub fn output_dir(&self) -> String {
        self.output
            .dir
            .clone()
            .unwrap_or_else(|| format!("runs/{}", self.name))
    }

    /// The resolved scene (every default filled in) as TOML.
    pub fn to_toml(&self) -> String {
        toml::to_string_pretty(self).unwrap_or_else(|e| format!("# could not serialise: {e}\n"))
    }
}

fn edge_fraction_default() -> f64 {
    0.01
}
fn one() -> f64 {
    1.0
}
fn two() -> f64 {
    2.0
}
fn yes() -> bool {
    true
}
fn eta_default() -> f64 {
    0.1
}
fn h_factor_default() -> f64 {
    1.2
}
fn courant_default() -> f64 {
    0.3
}
fn force_factor_default() -> f64 {
    0.25
}
fn max_steps_default() -> u64 {
    100_000_000
}
fn isothermal() -> EosKind {
    EosKind::Isothermal
}
fn fixed() -> Smoothing {
    Smoothing::Fixed
}
fn cubic_spline() -> Kernel {
    Kernel::CubicSpline
}
fn classic() -> NetcdfFormat {
    NetcdfFormat::Classic
}
