//! `roche validate`: the validation problems, each a scene with targets for its figures.
//!
//! Every problem runs a real scene through the same code path as `roche run` and compares
//! headline figures with targets taken from the literature or from conservation laws. The
//! `--quick` form is the reduced size the test suite runs.

use std::path::Path;
use std::process::ExitCode;

use roche_io::{FigureValue, Summary};
use roche_scene::Scene;

use crate::Failure;
use crate::grid_validation;
use crate::ring_validation::{RING_QUICK, RING_SCENE};
use crate::run::run_scene;
use crate::study::{Study, run_study};

#[path = "binning_validation.rs"]
mod binning_validation;

/// How a figure is compared with its target.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Bound {
    /// Inside `[lo, hi]`.
    Within(f64, f64),
    /// At most the value.
    AtMost(f64),
    /// Outside `[lo, hi]`: the figure must differ from a reference range.
    Outside(f64, f64),
    /// At least the value.
    AtLeast(f64),
}

/// Which element of a per-snapshot figure is tested.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Pick {
    /// The figure is one number.
    Value,
    /// The largest entry of a list.
    Max,
    /// The last entry of a list (the last snapshot).
    Last,
}

/// One target: figure, what to test, and why that is the target.
#[derive(Clone, Copy)]
pub(crate) struct Target {
    pub(crate) figure: &'static str,
    pub(crate) pick: Pick,
    pub(crate) bound: Bound,
    pub(crate) why: &'static str,
}

/// A validation problem.
struct Problem {
    name: &'static str,
    about: &'static str,
    kind: Kind,
    targets: &'static [Target],
}

/// How a problem runs.
enum Kind {
    /// One scene with overrides (and more overrides for `--quick`).
    Single {
        scene: &'static str,
        overrides: &'static [&'static str],
        quick: &'static [&'static str],
    },
    /// A convergence study: every variant at every resolution (see [`crate::study`]).
    Study(fn(bool) -> Study),
    /// Figures computed directly (no scene), e.g. the binary's geometry.
    Computed(fn() -> Summary),
    /// Figures measured from runs the problem builds itself (the flag is `--quick`).
    Measured(fn(bool) -> Result<Summary, Failure>),
    /// Figures measured from run directories the problem writes under its own directory
    /// (the flag is `--quick`).
    Runs(fn(bool, &Path) -> Result<Summary, Failure>),
}

const CONSERVATION: [Target; 2] = [
    Target {
        figure: "angular_momentum_rel_drift",
        pick: Pick::Value,
        bound: Bound::AtMost(1e-12),
        why: "central, antisymmetric pair forces + KDK: round-off only",
    },
    Target {
        figure: "linear_momentum_drift",
        pick: Pick::Value,
        bound: Bound::AtMost(1e-12),
        why: "antisymmetric pair forces; gravity of a fixed star is the only external force",
    },
];

/// A first-order scheme smears a contact over a width growing as (Δx t)^½, so its L1 error
/// falls at least as N^-½ (shocks stay a few cells wide and fall as N^-1).
const FIRST_ORDER_WHY: &str =
    "first order: contacts smear as (dx t)^1/2, so L1 falls at least as N^-1/2";
/// A second-order TVD scheme spreads a contact as N^-⅔ (Harten 1977), while shocks and
/// rarefaction fans converge as N^-1 (the start-up of a centred fan shifts it by O(Δx), so
/// even its smooth interior converges as N^-1 at second order: `l1_error_rarefaction`). At
/// N = 100–800 the mixture gives 0.82–0.85 on Sod and 0.75–0.86 on Toro's tests 2–5, the
/// first-order scheme 0.64–0.65 and 0.47–0.63 (quick and full forms): the targets sit
/// between the two, at least 0.05 from either.
const SOD_SECOND_ORDER_WHY: &str = "second-order TVD, N = 100-800: contacts spread as N^-2/3, shocks and fans converge as N^-1 (0.82-0.85 measured; first order 0.64-0.65)";
const TORO_SECOND_ORDER_WHY: &str = "second-order TVD, N = 100-800: contacts spread as N^-2/3, shocks and fans converge as N^-1 (0.75-0.86 measured over tests 2-5; first order 0.47-0.63)";

/// Second order must pay: at the finest N it cuts the error of the first-order scheme.
const GAIN_WHY: &str = "second order cuts the first-order error at the finest N (orders 0.82 vs 0.65, 4x smaller constant)";
const TORO_GAIN_WHY: &str = "second order at least halves the first-order error at the finest N";

const SOD_TARGETS: [Target; 9] = [
    Target {
        figure: "osher.second_order_gain",
        pick: Pick::Value,
        bound: Bound::AtLeast(3.0),
        why: GAIN_WHY,
    },
    Target {
        figure: "hllc.second_order_gain",
        pick: Pick::Value,
        bound: Bound::AtLeast(3.0),
        why: GAIN_WHY,
    },
    Target {
        figure: "exact.second_order_gain",
        pick: Pick::Value,
        bound: Bound::AtLeast(3.0),
        why: GAIN_WHY,
    },
    Target {
        figure: "osher.first.convergence_order",
        pick: Pick::Value,
        bound: Bound::AtLeast(0.45),
        why: FIRST_ORDER_WHY,
    },
    Target {
        figure: "osher.second.convergence_order",
        pick: Pick::Value,
        bound: Bound::AtLeast(0.75),
        why: SOD_SECOND_ORDER_WHY,
    },
    Target {
        figure: "hllc.first.convergence_order",
        pick: Pick::Value,
        bound: Bound::AtLeast(0.45),
        why: FIRST_ORDER_WHY,
    },
    Target {
        figure: "hllc.second.convergence_order",
        pick: Pick::Value,
        bound: Bound::AtLeast(0.75),
        why: SOD_SECOND_ORDER_WHY,
    },
    Target {
        figure: "exact.first.convergence_order",
        pick: Pick::Value,
        bound: Bound::AtLeast(0.45),
        why: FIRST_ORDER_WHY,
    },
    Target {
        figure: "exact.second.convergence_order",
        pick: Pick::Value,
        bound: Bound::AtLeast(0.75),
        why: SOD_SECOND_ORDER_WHY,
    },
];

const TORO_TARGETS: [Target; 12] = [
    Target {
        figure: "test2.osher.second_order_gain",
        pick: Pick::Value,
        bound: Bound::AtLeast(2.0),
        why: TORO_GAIN_WHY,
    },
    Target {
        figure: "test3.osher.second_order_gain",
        pick: Pick::Value,
        bound: Bound::AtLeast(2.0),
        why: TORO_GAIN_WHY,
    },
    Target {
        figure: "test4.osher.second_order_gain",
        pick: Pick::Value,
        bound: Bound::AtLeast(2.0),
        why: TORO_GAIN_WHY,
    },
    Target {
        figure: "test5.osher.second_order_gain",
        pick: Pick::Value,
        bound: Bound::AtLeast(2.0),
        why: TORO_GAIN_WHY,
    },
    Target {
        figure: "test2.osher.first.convergence_order",
        pick: Pick::Value,
        bound: Bound::AtLeast(0.45),
        why: FIRST_ORDER_WHY,
    },
    Target {
        figure: "test2.osher.second.convergence_order",
        pick: Pick::Value,
        bound: Bound::AtLeast(0.70),
        why: TORO_SECOND_ORDER_WHY,
    },
    Target {
        figure: "test3.osher.first.convergence_order",
        pick: Pick::Value,
        bound: Bound::AtLeast(0.45),
        why: FIRST_ORDER_WHY,
    },
    Target {
        figure: "test3.osher.second.convergence_order",
        pick: Pick::Value,
        bound: Bound::AtLeast(0.70),
        why: TORO_SECOND_ORDER_WHY,
    },
    Target {
        figure: "test4.osher.first.convergence_order",
        pick: Pick::Value,
        bound: Bound::AtLeast(0.45),
        why: FIRST_ORDER_WHY,
    },
    Target {
        figure: "test4.osher.second.convergence_order",
        pick: Pick::Value,
        bound: Bound::AtLeast(0.70),
        why: TORO_SECOND_ORDER_WHY,
    },
    Target {
        figure: "test5.osher.first.convergence_order",
        pick: Pick::Value,
        bound: Bound::AtLeast(0.45),
        why: FIRST_ORDER_WHY,
    },
    Target {
        figure: "test5.osher.second.convergence_order",
        pick: Pick::Value,
        bound: Bound::AtLeast(0.70),
        why: TORO_SECOND_ORDER_WHY,
    },
];

/// The disk between walls is not held to round-off (the scheme is not well balanced for
/// gravity, see [`crate::balance_validation`]): the targets are the orders and sizes the data
/// support with margin. L1 deviations fall at second order, the largest (the wall cells) at
/// first.
const WELL_BALANCED_TARGETS: [Target; 22] = [
    Target {
        figure: "isothermal.peak_l1_density.order",
        pick: Pick::Value,
        bound: Bound::AtLeast(1.8),
        why: "second order in L1: the O(dr^2) residual of the cell-centred sources and the wall cells' O(dr) error over one cell of width dr (measured 1.95)",
    },
    Target {
        figure: "isothermal.peak_l1_density",
        pick: Pick::Last,
        bound: Bound::AtMost(2e-5),
        why: "finest mesh (n_r = 256): the largest L1 departure of Sigma over 20 inner orbits (measured 1.32e-5)",
    },
    Target {
        figure: "isothermal.l1_density.order",
        pick: Pick::Value,
        bound: Bound::AtLeast(1.3),
        why: "at the end of the run the waves the initial residual launched slosh between the walls in a phase that differs from mesh to mesh, so a single time's order scatters about 2 (1.50 at 20 orbits, 1.83 at 10)",
    },
    Target {
        figure: "isothermal.l1_density",
        pick: Pick::Last,
        bound: Bound::AtMost(1e-5),
        why: "finest mesh: L1 departure of Sigma after 20 inner orbits (measured 6.07e-6)",
    },
    Target {
        figure: "isothermal.l1_radial_velocity.order",
        pick: Pick::Value,
        bound: Bound::AtLeast(1.8),
        why: "the mass-weighted v_r / v_K is steady (the discrete equilibrium) and falls at second order (measured 1.97)",
    },
    Target {
        figure: "isothermal.l1_radial_velocity",
        pick: Pick::Last,
        bound: Bound::AtMost(5e-6),
        why: "finest mesh: mass-weighted mean |v_r| / v_K after 20 inner orbits (measured 3.25e-6)",
    },
    Target {
        figure: "isothermal.max_radial_velocity.order",
        pick: Pick::Value,
        bound: Bound::AtLeast(0.8),
        why: "first order: the edge cell, reconstructed flat against its mirror ghost, settles pressed against the wall at |v_r| ~ c dr / 2H (measured 0.99)",
    },
    Target {
        figure: "isothermal.max_radial_velocity",
        pick: Pick::Last,
        bound: Bound::AtMost(4e-4),
        why: "finest mesh: the largest |v_r| / v_K, in the outer wall cell (measured 2.82e-4)",
    },
    Target {
        figure: "isothermal.peak_max_density.order",
        pick: Pick::Value,
        bound: Bound::AtLeast(0.8),
        why: "first order: the largest departure of Sigma is the wall cells' adjustment (measured 0.99)",
    },
    Target {
        figure: "isothermal.l1_azimuthal_velocity.order",
        pick: Pick::Value,
        bound: Bound::AtLeast(1.8),
        why: "v_phi moves only as the gas does (angular momentum in flux form): second order (measured 2.40)",
    },
    Target {
        figure: "isothermal.growth_l1_density",
        pick: Pick::Value,
        bound: Bound::AtMost(1.5),
        why: "no secular drift: the largest L1 departure over 20 orbits is that of the first 10 (1.00; a drift linear in time gives 2)",
    },
    Target {
        figure: "locally_isothermal.peak_l1_density.order",
        pick: Pick::Value,
        bound: Bound::AtLeast(1.8),
        why: "as the isothermal disk, with c(r) at the faces (measured 1.95)",
    },
    Target {
        figure: "locally_isothermal.l1_radial_velocity.order",
        pick: Pick::Value,
        bound: Bound::AtLeast(1.8),
        why: "as the isothermal disk (measured 1.99)",
    },
    Target {
        figure: "adiabatic.peak_l1_density.order",
        pick: Pick::Value,
        bound: Bound::AtLeast(1.8),
        why: "as the isothermal disk, the energy equation carried (measured 1.96)",
    },
    Target {
        figure: "adiabatic.l1_radial_velocity.order",
        pick: Pick::Value,
        bound: Bound::AtLeast(1.8),
        why: "as the isothermal disk (measured 1.97)",
    },
    Target {
        figure: "control_no_gravity.peak_l1_density",
        pick: Pick::Last,
        bound: Bound::AtLeast(0.1),
        why: "control, gravity off, over one inner orbit (the gas then strikes the outer wall at Mach 30, where Osher's flux gives a negative wall pressure): the disk flies apart, 1e5 x the bound of the real run",
    },
    Target {
        figure: "control_no_gravity.growth_l1_density",
        pick: Pick::Value,
        bound: Bound::AtLeast(1.5),
        why: "control, gravity off: the departure grows with time and fails the growth target",
    },
    Target {
        figure: "control_keplerian.peak_l1_density",
        pick: Pick::Last,
        bound: Bound::AtLeast(2e-4),
        why: "control, laid on Keplerian orbits (as if the pressure force were lost): 10 x the bound of the real run at the finest mesh",
    },
    Target {
        figure: "control_keplerian.peak_l1_density.order",
        pick: Pick::Value,
        bound: Bound::AtMost(0.5),
        why: "control: a wrong balance is not a truncation error and does not fall with the mesh",
    },
    Target {
        figure: "control_keplerian.l1_radial_velocity",
        pick: Pick::Last,
        bound: Bound::AtLeast(5e-5),
        why: "control: 10 x the bound of the real run's mean |v_r| / v_K",
    },
    Target {
        figure: "control_keplerian.l1_radial_velocity.order",
        pick: Pick::Value,
        bound: Bound::AtMost(0.5),
        why: "control: epicycles of amplitude (c/v_K)^2 that do not fall with the mesh",
    },
    Target {
        figure: "control_keplerian.max_radial_velocity.order",
        pick: Pick::Value,
        bound: Bound::AtMost(0.5),
        why: "control: the largest v_r no longer falls at first order",
    },
];

/// The atmosphere at rest in the binary frame: the same kind of targets as `well-balanced`
/// (measured: full form, n_r = 32-128 over 10 inner orbits / `--quick`, 16-64 over 2). Both
/// forms run the 64 x 128 mesh, so the bounds are stated there.
const HYDROSTATIC_BINARY_TARGETS: [Target; 17] = [
    Target {
        figure: "isothermal.peak_l1_density.order",
        pick: Pick::Value,
        bound: Bound::AtLeast(1.6),
        why: "the residual of pressure faces against cell-centred gravity, centrifugal force and tide is O(dr^2); the limiter clips at the atmosphere's azimuthal extrema (measured 1.80 / 1.82)",
    },
    Target {
        figure: "isothermal.peak_l1_density_64",
        pick: Pick::Value,
        bound: Bound::AtMost(7e-4),
        why: "64 x 128 mesh: the largest L1 departure of Sigma over the run (measured 4.90e-4 / 4.39e-4; 1.36e-4 at 128 x 256)",
    },
    Target {
        figure: "isothermal.l1_density.order",
        pick: Pick::Value,
        bound: Bound::AtLeast(1.1),
        why: "at the end of the run the sloshing waves' phase differs from mesh to mesh (measured 1.72 / 1.33)",
    },
    Target {
        figure: "isothermal.l1_radial_velocity.order",
        pick: Pick::Value,
        bound: Bound::AtLeast(1.6),
        why: "the mass-weighted |v_r| / c of the discrete equilibrium falls at second order (measured 1.90 / 1.85)",
    },
    Target {
        figure: "isothermal.l1_radial_velocity_64",
        pick: Pick::Value,
        bound: Bound::AtMost(2e-3),
        why: "64 x 128 mesh: mass-weighted mean |v_r| / c at the end (measured 1.41e-3 / 1.40e-3; 3.70e-4 at 128 x 256)",
    },
    Target {
        figure: "isothermal.max_radial_velocity.order",
        pick: Pick::Value,
        bound: Bound::AtLeast(0.8),
        why: "first order: the inner wall cell settles pressed against the wall at |v_r| ~ c dr / 2H, H = c^2 / g = 0.06 there (measured 0.97 / 0.95)",
    },
    Target {
        figure: "isothermal.peak_max_density.order",
        pick: Pick::Value,
        bound: Bound::AtLeast(1.4),
        why: "the largest departure of Sigma (measured 1.79 / 1.73)",
    },
    Target {
        figure: "isothermal.l1_azimuthal_velocity.order",
        pick: Pick::Value,
        bound: Bound::AtLeast(1.5),
        why: "the azimuthal flow of the discrete equilibrium in the tide (measured 1.77 / 1.76)",
    },
    Target {
        figure: "orbital_advection.peak_l1_density.order",
        pick: Pick::Value,
        bound: Bound::AtLeast(1.6),
        why: "with the rings shifted at the Keplerian speed and the fluxes carrying the gas back, as without (measured 1.80 / 1.82)",
    },
    Target {
        figure: "orbital_advection.peak_l1_density_64",
        pick: Pick::Value,
        bound: Bound::AtMost(7e-4),
        why: "64 x 128 mesh, as without orbital advection (measured 4.91e-4 / 4.39e-4)",
    },
    Target {
        figure: "orbital_advection.l1_radial_velocity.order",
        pick: Pick::Value,
        bound: Bound::AtLeast(1.6),
        why: "as without orbital advection (measured 1.89 / 1.85)",
    },
    Target {
        figure: "control_tide_doubled.peak_l1_density",
        pick: Pick::Last,
        bound: Bound::AtLeast(7e-3),
        why: "control, the tide half that of the initial state: 10 x the bound (measured 0.23)",
    },
    Target {
        figure: "control_tide_doubled.peak_l1_density.order",
        pick: Pick::Value,
        bound: Bound::AtMost(0.5),
        why: "control: a wrong tide is not a truncation error and does not fall with the mesh",
    },
    Target {
        figure: "control_tide_doubled.max_radial_velocity.order",
        pick: Pick::Value,
        bound: Bound::AtMost(0.5),
        why: "control: the flow the wrong tide drives does not fall with the mesh",
    },
    Target {
        figure: "control_tide_doubled.l1_radial_velocity",
        pick: Pick::Last,
        bound: Bound::AtLeast(1e-2),
        why: "control: 5 x the bound of the real run's mean |v_r| / c",
    },
    Target {
        figure: "control_primary_alone.peak_l1_density",
        pick: Pick::Last,
        bound: Bound::AtLeast(7e-3),
        why: "control, laid without the tide and the centrifugal term: 10 x the bound (measured 0.066)",
    },
    Target {
        figure: "control_primary_alone.peak_l1_density.order",
        pick: Pick::Value,
        bound: Bound::AtMost(0.5),
        why: "control: does not fall with the mesh",
    },
];

const PROBLEMS: &[Problem] = &[
    Problem {
        name: "test-particle-precession",
        about: "pressure-free rings (e = 0.05) in the tide of q = 0.1 precess at the dynamical rate (SPH, binary frame)",
        kind: Kind::Runs(crate::sph_binary_validation::precession_figures),
        targets: crate::sph_binary_validation::PRECESSION_TARGETS,
    },
    Problem {
        name: "stream-ballistic",
        about: "pressure-free SPH stream particles from L1: Lubow & Shu angle and the ballistic pericentre",
        kind: Kind::Runs(crate::sph_binary_validation::stream_figures),
        targets: crate::sph_binary_validation::STREAM_TARGETS,
    },
    Problem {
        name: "mass-budget",
        about: "a stream-fed SPH run with accretion and the Roche-lobe sink closes its mass budget",
        kind: Kind::Runs(crate::sph_binary_validation::budget_figures),
        targets: crate::sph_binary_validation::BUDGET_TARGETS,
    },
    Problem {
        name: "fourier-modes",
        about: "planted m = 1, 2, 3 modes and a log spiral measured by the shared mode diagnostics",
        kind: Kind::Computed(crate::diagnostic_validation::fourier_figures),
        targets: &[
            Target {
                figure: "planted_amplitude_error",
                pick: Pick::Value,
                bound: Bound::AtMost(1e-12),
                why: "round-off of an exact DFT of a band-limited field",
            },
            Target {
                figure: "planted_phase_error",
                pick: Pick::Value,
                bound: Bound::AtMost(1e-12),
                why: "round-off of an exact DFT of a band-limited field",
            },
            Target {
                figure: "spiral_pitch_error",
                pick: Pick::Value,
                bound: Bound::AtMost(1e-9),
                why: "the phase of a log spiral is linear in ln r: the fit is exact to round-off",
            },
            Target {
                figure: "spiral_trailing",
                pick: Pick::Value,
                bound: Bound::Within(1.0, 1.0),
                why: "the planted spiral trails (phase falls outward)",
            },
        ],
    },
    Problem {
        name: "alpha-estimators",
        about: "the alpha estimators on a synthetic steady viscous disk, a planted Reynolds stress, the disk's stress as a correlation and as a tidal torque",
        kind: Kind::Computed(crate::diagnostic_validation::alpha_figures),
        targets: &[
            Target {
                figure: "alpha_mass_flux_rel_error",
                pick: Pick::Value,
                bound: Bound::AtMost(1e-12),
                why: "Mdot = 3 pi nu Sigma (1 - (r_in/r)^1/2) holds exactly for the steady disk",
            },
            Target {
                figure: "alpha_reynolds_steady",
                pick: Pick::Value,
                bound: Bound::AtMost(1e-12),
                why: "an axisymmetric disk has no Reynolds stress (round-off only)",
            },
            Target {
                figure: "alpha_reynolds_rel_error",
                pick: Pick::Value,
                bound: Bound::AtMost(1e-12),
                why: "<dv_r dv_phi> of two cos(phi) fields is A B / 2 exactly on a uniform phi grid, and alpha_R = (2/3) W / P",
            },
            Target {
                figure: "viscous_correlation_rel_error",
                pick: Pick::Value,
                bound: Bound::AtMost(1e-12),
                why: "one normalisation: a correlation carrying the disk's viscous stress gives alpha_R = alpha_M = alpha_J = alpha exactly",
            },
            Target {
                figure: "alpha_angular_momentum_tidal_rel_error",
                pick: Pick::Value,
                bound: Bound::AtMost(1e-4),
                why: "T(<r) = -Mdot (l_K - l_K(r_in)) gives alpha_J = alpha, to the O(Delta^2) error of the cell quadrature of T' ~ r^-1/2 (7.8e-5 beyond 2 r_in on this mesh, Delta = ln 10 / 96)",
            },
        ],
    },
    Problem {
        name: "alpha-disk",
        about: "the steady alpha-disk about a point mass (alpha = 0.1, H/r = 0.05), run and measured by the binary-disk estimators; alpha doubled and none as controls",
        kind: Kind::Runs(crate::alpha_validation::alpha_disk_figures),
        targets: &[
            Target {
                figure: "alpha.alpha_mass_flux_ratio",
                pick: Pick::Value,
                bound: Bound::Within(0.95, 1.05),
                why: "steady zero-torque disk: Mdot Omega_K (1 - (r_in/r)^1/2) / (3 pi P) is the alpha of nu = alpha c^2/Omega_K, the grid's own law (the inner edge's effective zero-torque radius costs 1.6%)",
            },
            Target {
                figure: "alpha.alpha_mass_flux_worst_ring",
                pick: Pick::Value,
                bound: Bound::AtMost(0.05),
                why: "within 5% on every ring of the annulus r = 1.5-3, not only on average",
            },
            Target {
                figure: "alpha.alpha_viscous_ratio",
                pick: Pick::Value,
                bound: Bound::Within(0.98, 1.02),
                why: "the viscous flux of the fields' shear with the scene's nu is 3 pi alpha r^2 P: the estimator's c^2 and Omega_K are the grid's",
            },
            Target {
                figure: "alpha.angular_momentum_budget_closure",
                pick: Pick::Value,
                bound: Bound::AtMost(0.01),
                why: "axisymmetric viscous disk: Mdot l + C is all carried by F_nu (cell-centre differences, O(dr^2))",
            },
            Target {
                figure: "x2.alpha_mass_flux_ratio",
                pick: Pick::Value,
                bound: Bound::Within(0.95, 1.05),
                why: "control: the same start run with alpha = 0.2 must read 2 alpha (the inflow follows the torque within epicycles; Sigma of the new steady state is the start's)",
            },
            Target {
                figure: "x2.alpha_mass_flux_over_start",
                pick: Pick::Value,
                bound: Bound::Outside(0.95, 1.05),
                why: "control: alpha_M must not stay at the start's alpha (the main target fails for a code that applies 2 alpha)",
            },
            Target {
                figure: "off.alpha_mass_flux_over_start",
                pick: Pick::Value,
                bound: Bound::Within(-0.05, 0.05),
                why: "control: without viscosity the start's inflow turns into epicycles and alpha_M must not read alpha",
            },
        ],
    },
    Problem {
        name: "alpha-reynolds-planted",
        about: "a Reynolds correlation (alpha_R = 0.015) laid into a real grid run on a corotating mesh and evolved for a fifth of an epicycle; in quadrature as the control",
        kind: Kind::Runs(crate::alpha_validation::planted_reynolds_figures),
        targets: &[
            Target {
                figure: "in_phase.alpha_reynolds_error",
                pick: Pick::Value,
                bound: Bound::AtMost(0.01),
                why: "linear epicycles: alpha_R = (a^2/6) cos 2 kappa t, averaged over the window, ring by ring through the run's output path",
            },
            Target {
                figure: "quadrature.alpha_reynolds_largest",
                pick: Pick::Value,
                bound: Bound::AtMost(0.02),
                why: "control: the same amplitudes in quadrature carry no stress at any time, so alpha_R measures the correlation, not the fluctuations' size",
            },
        ],
    },
    Problem {
        name: "alpha-binary-budget",
        about: "a viscous alpha-disk (alpha = 0.1, H/r = 0.1) in a q = 0.5 binary at 24 x 64 and 48 x 128: alpha_J, alpha_nu and the angular-momentum budget; inviscid control",
        kind: Kind::Runs(crate::alpha_validation::binary_budget_figures),
        targets: &[
            Target {
                figure: "fine.resolved_over_mass_flux",
                pick: Pick::Value,
                bound: Bound::AtMost(0.3),
                why: "inside the truncation radius the explicit viscosity, not the tide's spiral, carries what the inflow sheds: alpha_J small against alpha_M",
            },
            Target {
                figure: "inviscid.alpha_mass_flux_over_alpha",
                pick: Pick::Value,
                bound: Bound::Within(-0.1, 0.1),
                why: "control: from the same start without viscosity the tide is still there (alpha_J) but the inflow is not: the viscous run's alpha_M is the viscosity's",
            },
            Target {
                figure: "fine.alpha_viscous_ratio",
                pick: Pick::Value,
                bound: Bound::Within(0.95, 1.05),
                why: "the viscous stress of the fields' shear is the applied alpha's (the tide's m = 0 force bends Omega from Keplerian by ~1%)",
            },
            Target {
                figure: "fine.angular_momentum_budget_closure",
                pick: Pick::Value,
                bound: Bound::AtMost(0.05),
                why: "Mdot l + C = resolved + viscous + storage to the numerical transport and the O(dr^2) error of F_nu (measured 0.7% at 48 x 128, 3.4% at the quick form's 24 x 64)",
            },
            Target {
                figure: "fine.closure_without_viscous",
                pick: Pick::Value,
                bound: Bound::AtLeast(0.5),
                why: "control: the same budget without the explicit viscous flux must not close",
            },
            Target {
                figure: "closure_fall",
                pick: Pick::Value,
                bound: Bound::AtLeast(2.0),
                why: "the residual is truncation error: it falls at least as N^-1 when the mesh is doubled",
            },
        ],
    },
    Problem {
        name: "quasi-steady",
        about: "the binary runs' quasi-steady test on planted histories: steady, a late drain, a steady fill",
        kind: Kind::Computed(crate::diagnostic_validation::steadiness_figures),
        targets: &[
            Target {
                figure: "steady.quasi_steady",
                pick: Pick::Value,
                bound: Bound::Within(1.0, 1.0),
                why: "a disk that only oscillates by 3% is steady",
            },
            Target {
                figure: "drain.quasi_steady",
                pick: Pick::Value,
                bound: Bound::Within(0.0, 0.0),
                why: "a disk that loses a third of its mass in the last 15% of the window is not",
            },
            Target {
                figure: "drain.halves",
                pick: Pick::Value,
                bound: Bound::AtMost(0.1),
                why: "control: the halves alone (the test as it was) call that drain steady",
            },
            Target {
                figure: "fill.quasi_steady",
                pick: Pick::Value,
                bound: Bound::Within(0.0, 0.0),
                why: "a disk still filling by 15% over the window is not steady",
            },
            Target {
                figure: "fill.halves",
                pick: Pick::Value,
                bound: Bound::AtMost(0.1),
                why: "control: the halves alone call that fill steady",
            },
        ],
    },
    Problem {
        name: "orbital-advection",
        about: "runs with and without orbital advection agree to truncation error; the step it gains",
        kind: Kind::Measured(crate::orbital_validation::orbital_advection_figures),
        targets: &[
            Target {
                figure: "keplerian.order",
                pick: Pick::Value,
                bound: Bound::AtLeast(1.5),
                why: "two second-order discretisations of one steady disk differ by O(dx^2) (limiter clipping at extrema costs a little)",
            },
            Target {
                figure: "binary.order",
                pick: Pick::Value,
                bound: Bound::AtLeast(0.7),
                why: "the difference is truncation error and falls with the mesh: L1 errors of captured shocks fall as N^-1, of smeared fronts as N^-2/3",
            },
            Target {
                figure: "speed.uniform.step_gain",
                pick: Pick::Value,
                bound: Bound::AtLeast(25.0),
                why: "Athena++ gains 13-25x on this disk; the unperturbed disk's rates give 32.6 at Athena++'s Courant rule, and the step ratio is deterministic",
            },
            Target {
                figure: "speed.log.step_gain",
                pick: Pick::Value,
                bound: Bound::AtLeast(15.0),
                why: "on the log mesh the radial Courant limit (dr/r = 0.0072 < dphi) caps the gain near 19.0",
            },
        ],
    },
    Problem {
        name: "binary-potential",
        about: "L1, Roche lobes, r_31 and r_circ against an independently computed table",
        kind: Kind::Computed(binary_figures),
        targets: &[
            Target {
                figure: "q0.05.l1",
                pick: Pick::Value,
                bound: Bound::Within(0.768745, 0.768755),
                why: "0.76875 (Roche-geometry table, independent Newton solve), to the printed digits",
            },
            Target {
                figure: "q0.05.roche_lobe_primary",
                pick: Pick::Value,
                bound: Bound::Within(0.629735, 0.629745),
                why: "0.62974 (Eggleton 1983 fit, independent SciPy table), to the printed digits",
            },
            Target {
                figure: "q0.05.roche_lobe_secondary",
                pick: Pick::Value,
                bound: Bound::Within(0.168325, 0.168335),
                why: "0.16833 (Eggleton 1983 fit, independent SciPy table), to the printed digits",
            },
            Target {
                figure: "q0.05.resonance_radius_31",
                pick: Pick::Value,
                bound: Bound::Within(0.472985, 0.472995),
                why: "0.47299 (3^(-2/3) (1+q)^(-1/3), independent SciPy table), to the printed digits",
            },
            Target {
                figure: "q0.05.circularisation_radius",
                pick: Pick::Value,
                bound: Bound::Within(0.366705, 0.366715),
                why: "0.36671 ((1+q) b1^4, independent SciPy table), to the printed digits",
            },
            Target {
                figure: "q0.25.l1",
                pick: Pick::Value,
                bound: Bound::Within(0.638075, 0.638085),
                why: "0.63808 (Roche-geometry table, independent Newton solve), to the printed digits",
            },
            Target {
                figure: "q0.25.roche_lobe_primary",
                pick: Pick::Value,
                bound: Bound::Within(0.501395, 0.501405),
                why: "0.50140 (Eggleton 1983 fit, independent SciPy table), to the printed digits",
            },
            Target {
                figure: "q0.25.roche_lobe_secondary",
                pick: Pick::Value,
                bound: Bound::Within(0.267595, 0.267605),
                why: "0.26760 (Eggleton 1983 fit, independent SciPy table), to the printed digits",
            },
            Target {
                figure: "q0.25.resonance_radius_31",
                pick: Pick::Value,
                bound: Bound::Within(0.446285, 0.446295),
                why: "0.44629 (3^(-2/3) (1+q)^(-1/3), independent SciPy table), to the printed digits",
            },
            Target {
                figure: "q0.25.circularisation_radius",
                pick: Pick::Value,
                bound: Bound::Within(0.207195, 0.207205),
                why: "0.20720 ((1+q) b1^4, independent SciPy table), to the printed digits",
            },
            Target {
                figure: "q1.l1",
                pick: Pick::Value,
                bound: Bound::Within(0.499995, 0.500005),
                why: "0.50000 (Roche-geometry table, independent Newton solve), to the printed digits",
            },
            Target {
                figure: "q1.roche_lobe_primary",
                pick: Pick::Value,
                bound: Bound::Within(0.378915, 0.378925),
                why: "0.37892 (Eggleton 1983 fit, independent SciPy table), to the printed digits",
            },
            Target {
                figure: "q1.roche_lobe_secondary",
                pick: Pick::Value,
                bound: Bound::Within(0.378915, 0.378925),
                why: "0.37892 (Eggleton 1983 fit, independent SciPy table), to the printed digits",
            },
            Target {
                figure: "q1.resonance_radius_31",
                pick: Pick::Value,
                bound: Bound::Within(0.381565, 0.381575),
                why: "0.38157 (3^(-2/3) (1+q)^(-1/3), independent SciPy table), to the printed digits",
            },
            Target {
                figure: "q1.circularisation_radius",
                pick: Pick::Value,
                bound: Bound::Within(0.124995, 0.125005),
                why: "0.12500 ((1+q) b1^4, independent SciPy table), to the printed digits",
            },
        ],
    },
    Problem {
        name: "ring-spreading",
        about: "Murray's Figure 1: the seed's Gaussian ring, linear SPH viscosity, switch off (a reproduction, not a measurement of nu)",
        kind: Kind::Single {
            scene: RING_SCENE,
            overrides: &[],
            quick: RING_QUICK,
        },
        targets: &[
            Target {
                figure: "l1_error",
                pick: Pick::Max,
                bound: Bound::AtMost(0.05),
                why: "profile within 5% of the LBP solution in L1 at every snapshot (fails without viscosity: ring-spreading-no-viscosity)",
            },
            CONSERVATION[0],
            CONSERVATION[1],
        ],
    },
    Problem {
        name: "ring-spreading-no-viscosity",
        about: "control of ring-spreading: the seed's ring from the same LBP drift, no viscosity",
        kind: Kind::Runs(crate::ring_validation::seed_control_figures),
        targets: &[
            Target {
                figure: "l1_error",
                pick: Pick::Max,
                bound: Bound::AtLeast(0.05),
                why: "control: the seed's L1 <= 5% target must fail when nothing but the starting drift spreads the ring",
            },
            Target {
                figure: "guiding.nu_ratio",
                pick: Pick::Value,
                bound: Bound::AtMost(0.1),
                why: "the mass does not move in angular momentum: no torque",
            },
            Target {
                figure: "torque.nu_ratio",
                pick: Pick::Value,
                bound: Bound::AtMost(1e-6),
                why: "no pair forces: the torque through every circle is round-off",
            },
        ],
    },
    Problem {
        name: "ring-viscosity-monaghan",
        about: "the thin-disk SPH ring with Monaghan's switch (beta = 2, and 0) beside the linear term and no viscosity",
        kind: Kind::Runs(crate::ring_validation::monaghan_figures),
        targets: &[
            Target {
                figure: "monaghan.nu_ratio",
                pick: Pick::Value,
                bound: Bound::Outside(0.9, 1.1),
                why: "with the switch on the spreading is not zeta c h / 8 (why the seed disables it)",
            },
            Target {
                figure: "monaghan.nu_ratio",
                pick: Pick::Value,
                bound: Bound::AtLeast(0.5),
                why: "and it is not the no-viscosity control either (off.nu_ratio)",
            },
            Target {
                figure: "off.nu_ratio",
                pick: Pick::Value,
                bound: Bound::AtMost(0.1),
                why: "control: no viscosity, no spreading",
            },
            Target {
                figure: "linear.nu_ratio",
                pick: Pick::Value,
                bound: Bound::Within(0.9, 1.1),
                why: "the seed's term: zeta c h / 8 within +-10%",
            },
            Target {
                figure: "switch_only.nu_ratio",
                pick: Pick::Value,
                bound: Bound::Within(0.45, 0.55),
                why: "the switch damps only approaching pairs, half the pairs of a shear flow: half the linear term's shear stress",
            },
            Target {
                figure: "switch_only.torque.nu_ratio",
                pick: Pick::Value,
                bound: Bound::Within(0.45, 0.55),
                why: "the same half, measured in the pair forces' torque",
            },
            Target {
                figure: "monaghan.torque_over_fit",
                pick: Pick::Value,
                bound: Bound::Within(0.9, 1.1),
                why: "the switched ring spreads by the pairs' shear stress (torque = fitted nu), not by an extra pressure",
            },
        ],
    },
    Problem {
        name: "block-timesteps",
        about: "the thin-disk SPH ring with global steps, block steps, and block steps at 0.98 zeta (the control)",
        kind: Kind::Runs(crate::block_validation::figures),
        targets: &[
            Target {
                figure: "block.levels_used",
                pick: Pick::Value,
                bound: Bound::AtLeast(2.0),
                why: "the ring's force limit (dt ∝ r over 0.65 < r < 1.05) puts it on two levels: the test is not vacuous",
            },
            Target {
                figure: "block.difference_in_sigma",
                pick: Pick::Value,
                bound: Bound::AtMost(1.0),
                why: "block steps spread the ring as global steps do, within the fits' combined standard error",
            },
            Target {
                figure: "control.difference_in_sigma",
                pick: Pick::Value,
                bound: Bound::AtLeast(1.0),
                why: "control: a 2 % weaker viscous stress under block steps fails the agreement target, so the target resolves it",
            },
            Target {
                figure: "global.angular_momentum_rel_drift",
                pick: Pick::Value,
                bound: Bound::AtMost(1e-13),
                why: "global steps: antisymmetric central pair forces conserve L to round-off",
            },
            Target {
                figure: "block.angular_momentum_drift_per_orbit",
                pick: Pick::Value,
                bound: Bound::AtMost(1e-4),
                why: "block steps: the pair kicks between levels are applied at different times, an O(dt^2) drift (second order: sph/tests/block_steps.rs); measured, bounded well below the viscous evolution",
            },
        ],
    },
    Problem {
        name: "block-shock",
        about: "colliding isothermal slabs at Mach 20: global steps, block steps, block steps with Saitoh & Makino's limiter but no waking, and with neither",
        kind: Kind::Measured(crate::block_shock_validation::figures),
        targets: &[
            Target {
                figure: "global.dissipation_over_jump",
                pick: Pick::Value,
                bound: Bound::Within(0.98, 1.02),
                why: "the shocks dissipate Sigma1 (u + V_s) u^2 W t (isothermal jump conditions, an infinite interface); 2 % holds the free edges (the layer's sideways outflow and the slab ends' rarefactions, ~c^2/u^2 = 0.25 % of the energy) and the shocks' start-up over the first few h",
            },
            Target {
                figure: "global.momentum_drift",
                pick: Pick::Value,
                bound: Bound::AtMost(1e-13),
                why: "global steps: antisymmetric pair forces conserve momentum to round-off",
            },
            Target {
                figure: "block.levels_used",
                pick: Pick::Value,
                bound: Bound::AtLeast(6.0),
                why: "the layer steps hundreds of times shorter than the upstream slabs: the test is not vacuous",
            },
            Target {
                figure: "block.woken",
                pick: Pick::Value,
                bound: Bound::AtLeast(1.0),
                why: "the shocks reach sleeping particles, and the waking acts",
            },
            Target {
                figure: "block.dissipation_over_global",
                pick: Pick::Value,
                bound: Bound::Within(0.99, 1.01),
                why: "block steps dissipate what global steps do, within 1 %: the shock does not overrun the sleepers",
            },
            Target {
                figure: "control_limiter_only.dissipation_over_global",
                pick: Pick::Value,
                bound: Bound::Outside(0.99, 1.01),
                why: "control: the limiter alone (sleepers not woken) fails the agreement target",
            },
            Target {
                figure: "control.dissipation_over_global",
                pick: Pick::Value,
                bound: Bound::Outside(0.99, 1.01),
                why: "control: without the limiter and the waking the sleepers enter the layer late, and the agreement target fails",
            },
        ],
    },
    Problem {
        name: "ring-viscosity-response",
        about: "thin-disk ring (l^2/nu = 200) from circular orbits, SPH and grid: viscosity x 0.5, 1, 2 and off",
        kind: Kind::Runs(crate::ring_validation::response_figures),
        targets: &[
            Target {
                figure: "sph.x0.5.nu_ratio",
                pick: Pick::Value,
                bound: Bound::Within(0.9, 1.1),
                why: "nu = zeta c h / 8 within +-10% (the seed's claim) at half the nominal zeta",
            },
            Target {
                figure: "sph.x1.nu_ratio",
                pick: Pick::Value,
                bound: Bound::Within(0.9, 1.1),
                why: "nu = zeta c h / 8 within +-10% (the seed's claim)",
            },
            Target {
                figure: "sph.x2.nu_ratio",
                pick: Pick::Value,
                bound: Bound::Within(0.9, 1.1),
                why: "nu = zeta c h / 8 within +-10% (the seed's claim) at twice the nominal zeta",
            },
            Target {
                figure: "sph.response_exponent",
                pick: Pick::Value,
                bound: Bound::Within(0.95, 1.05),
                why: "the fitted nu is proportional to zeta (a start-dominated fit falls as zeta rises)",
            },
            Target {
                figure: "sph.off.nu_ratio",
                pick: Pick::Value,
                bound: Bound::AtMost(0.1),
                why: "control: with no viscosity the ring must not spread",
            },
            Target {
                figure: "grid.x0.5.nu_ratio",
                pick: Pick::Value,
                bound: Bound::Within(0.98, 1.02),
                why: "the explicit nu within 2% at half the nominal nu",
            },
            Target {
                figure: "grid.x1.nu_ratio",
                pick: Pick::Value,
                bound: Bound::Within(0.98, 1.02),
                why: "the explicit nu within 2%",
            },
            Target {
                figure: "grid.x2.nu_ratio",
                pick: Pick::Value,
                bound: Bound::Within(0.98, 1.02),
                why: "the explicit nu within 2% at twice the nominal nu",
            },
            Target {
                figure: "grid.response_exponent",
                pick: Pick::Value,
                bound: Bound::Within(0.99, 1.01),
                why: "the fitted nu is proportional to the applied nu",
            },
            Target {
                figure: "grid.off.nu_ratio",
                pick: Pick::Value,
                bound: Bound::AtMost(0.1),
                why: "control: with no viscosity the ring must not spread",
            },
        ],
    },
    Problem {
        name: "ring-viscosity-profile",
        about: "thin-disk ring under nu = nu(r0) (R/r0)^n, n = -3/2 (Whitehurst 1988) and 1/2, SPH and grid, against the power-law ring solution; controls: the n = -3/2 ring against the constant-nu solution, the constant ring's torque slope",
        kind: Kind::Runs(crate::ring_validation::profile_figures),
        targets: &[
            Target {
                figure: "sph.whitehurst.nu_ratio",
                pick: Pick::Value,
                bound: Bound::Within(0.9, 1.1),
                why: "zeta_a = 8 nu(R_a) / (c h_a) gives the prescribed nu(r0) within +-10% (the seed's claim for nu = zeta c h / 8)",
            },
            Target {
                figure: "sph.alpha_like.nu_ratio",
                pick: Pick::Value,
                bound: Bound::Within(0.9, 1.1),
                why: "the same for nu rising outwards as R^(1/2)",
            },
            Target {
                figure: "sph.whitehurst.over_constant",
                pick: Pick::Value,
                bound: Bound::Within(0.98, 1.02),
                why: "the profile is honoured as well as a constant nu at the same resolution (each fit's scatter is 0.3%)",
            },
            Target {
                figure: "sph.alpha_like.over_constant",
                pick: Pick::Value,
                bound: Bound::Within(0.98, 1.02),
                why: "and for n = 1/2",
            },
            Target {
                figure: "sph.whitehurst.fit_residual_rms",
                pick: Pick::Value,
                bound: Bound::AtMost(2e-3),
                why: "the n = -3/2 ring solution fits the particles to 0.2% of the peak (the constant ring fits its own solution to 0.08%)",
            },
            Target {
                figure: "sph.whitehurst_as_constant.fit_residual_rms",
                pick: Pick::Value,
                bound: Bound::AtLeast(2e-3),
                why: "control: the constant-nu solution fails the residual target on the same particles, so the fit tells the profiles apart",
            },
            Target {
                figure: "sph.whitehurst.torque.index",
                pick: Pick::Value,
                bound: Bound::Within(-1.8, -1.2),
                why: "the pair forces' torque viscosity falls as R^(-3/2) across the core (+-0.3: the snapshots scatter by 0.2 and the constant ring reads 0.1)",
            },
            Target {
                figure: "sph.alpha_like.torque.index",
                pick: Pick::Value,
                bound: Bound::Within(0.2, 0.8),
                why: "and rises as R^(1/2) for n = 1/2",
            },
            Target {
                figure: "sph.constant.torque.index",
                pick: Pick::Value,
                bound: Bound::Outside(-1.8, -1.2),
                why: "control: a constant nu fails the n = -3/2 torque target",
            },
            Target {
                figure: "grid.whitehurst.nu_ratio",
                pick: Pick::Value,
                bound: Bound::Within(0.98, 1.02),
                why: "the grid's explicit nu(R) within 2%, as its constant nu",
            },
            Target {
                figure: "grid.alpha_like.nu_ratio",
                pick: Pick::Value,
                bound: Bound::Within(0.98, 1.02),
                why: "the same for n = 1/2",
            },
            Target {
                figure: "grid.whitehurst.fit_residual_rms",
                pick: Pick::Value,
                bound: Bound::AtMost(2e-3),
                why: "the n = -3/2 ring solution fits the mesh to 0.2% of the peak",
            },
            Target {
                figure: "grid.whitehurst_as_constant.fit_residual_rms",
                pick: Pick::Value,
                bound: Bound::AtLeast(2e-3),
                why: "control: the constant-nu solution fails it on the same mesh",
            },
        ],
    },
    Problem {
        name: "superhump-growth",
        about: "a small SPH disk over the 3:1 resonance at q = 0.1 turns eccentric and precesses prograde; control: the tide without its m = 3 order",
        kind: Kind::Runs(crate::superhump_validation::growth_figures),
        targets: &[
            Target {
                figure: "full_tide.growth",
                pick: Pick::Value,
                bound: Bound::AtLeast(3.0),
                why: "the free eccentric mode grows out of the tide's forced e (~0.011) threefold or more in 7-12 orbits (Lubow 1991: growth times of order 10 orbits at q = 0.1)",
            },
            Target {
                figure: "without_m3.growth",
                pick: Pick::Value,
                bound: Bound::AtMost(3.0),
                why: "control: without the m = 3 tide the same disk fails the growth target",
            },
            Target {
                figure: "full_over_without_m3",
                pick: Pick::Value,
                bound: Bound::AtLeast(3.0),
                why: "the resonance, and nothing else that differs, makes the disk eccentric",
            },
            Target {
                figure: "full_tide.period_excess_precession",
                pick: Pick::Value,
                bound: Bound::Within(0.0, 0.0374),
                why: "prograde precession below the dynamical eps(r31) = 0.0374 at q = 0.1 (Hirose & Osaki 1990): pressure slows it",
            },
        ],
    },
    Problem {
        name: "superhump-viscosity",
        about: "the superhump-growth disk under nu ~ r^n, n = 0, -3/2 (Whitehurst 1988), 1/2 at equal nu(r31), and nu/10: the seed's claim that the form of nu is not critical, and a low viscosity",
        kind: Kind::Runs(crate::superhump_validation::viscosity_figures),
        targets: &[
            Target {
                figure: "eps_spread",
                pick: Pick::Value,
                bound: Bound::AtMost(0.2),
                why: "the three laws at equal nu(r31) precess alike: eps within 20% (the seed's claim that the form of nu is not critical)",
            },
            Target {
                figure: "constant.period_excess_precession",
                pick: Pick::Value,
                bound: Bound::Within(0.0, 0.0374),
                why: "prograde, below the dynamical eps(r31) = 0.0374 at q = 0.1",
            },
            Target {
                figure: "whitehurst.period_excess_precession",
                pick: Pick::Value,
                bound: Bound::Within(0.0, 0.0374),
                why: "the same with nu ~ r^(-3/2)",
            },
            Target {
                figure: "rising.period_excess_precession",
                pick: Pick::Value,
                bound: Bound::Within(0.0, 0.0374),
                why: "the same with nu ~ r^(1/2)",
            },
            Target {
                figure: "constant_tenth.e_over_constant",
                pick: Pick::Value,
                bound: Bound::AtMost(0.6),
                why: "a tenfold lower nu grows the eccentric mode much more slowly (Kley et al. 2008: below a critical nu the disk stays circular)",
            },
        ],
    },
    Problem {
        name: "superhump-light-curve",
        about: "the superhump-growth disk fed by an L1 stream for 120 orbits: its dissipation light curve shows the superhump at the period the precession gives; control: the tide without its m = 3 order (quick = full: not in the suite)",
        kind: Kind::Runs(crate::superhump_validation::light_curve_figures),
        targets: &[
            Target {
                figure: "full_tide.superhump_detected",
                pick: Pick::Value,
                bound: Bound::AtLeast(1.0),
                why: "the light curve holds a superhump line, a main lobe 5 times its band's median (Murray 1996: the dissipation is modulated at the superhump period)",
            },
            Target {
                figure: "full_tide.light_curve_minus_precession",
                pick: Pick::Value,
                bound: Bound::AtMost(1.0),
                why: "the line's eps agrees with the precession's within the resolution 1/T: the modulation is the precessing disk's",
            },
            Target {
                figure: "full_tide.period_excess_light_curve",
                pick: Pick::Value,
                bound: Bound::Within(0.0, 0.0374),
                why: "P_sh longer than P_orb and below the dynamical eps(r31) = 0.0374 at q = 0.1",
            },
            Target {
                figure: "full_tide.saturated_eccentricity",
                pick: Pick::Value,
                bound: Bound::AtLeast(0.02),
                why: "the disk superhumps: its free mode saturates above the threshold of roche sweep's superhump figures",
            },
            Target {
                figure: "full_tide.growth_e_folds",
                pick: Pick::Value,
                bound: Bound::AtLeast(1.2),
                why: "from the ramped start the free mode grows exponentially up to e_sat/4 over 1.2 e-folds or more (Murray 1996: exponential growth, then saturation)",
            },
            Target {
                figure: "without_m3.growth_e_folds",
                pick: Pick::Value,
                bound: Bound::AtMost(0.0),
                why: "control: without the m = 3 tide no growth phase is found (0; a phase found spans 1 e-fold or more)",
            },
            Target {
                figure: "without_m3.superhump_contrast",
                pick: Pick::Value,
                bound: Bound::AtMost(5.0),
                why: "control: without the m = 3 tide the light curve shows no line at the detection contrast",
            },
            Target {
                figure: "without_m3.saturated_eccentricity",
                pick: Pick::Value,
                bound: Bound::AtMost(0.02),
                why: "control: without the m = 3 tide the free mode stays below the superhump threshold",
            },
        ],
    },
    Problem {
        name: "ring-spreading-compare",
        about: "the seed's viscous ring on both solvers through roche compare: each against the analytic spreading and the two against each other; control: nu raised by a fifth in the SPH run alone",
        kind: Kind::Runs(crate::compare_validation::ring_figures),
        targets: &[
            Target {
                figure: "grid.nu_ratio",
                pick: Pick::Value,
                bound: Bound::Within(0.95, 1.05),
                why: "the grid's explicit stress spreads the ring at the scene's nu (1.002 at dr = l/10; its fit's scatter 0.0014)",
            },
            Target {
                figure: "sph.nu_ratio",
                pick: Pick::Value,
                bound: Bound::Within(0.95, 1.05),
                why: "the particles' linear term with zeta = 8 nu / (c h) spreads it at the same nu (0.970 +- 0.011, as the seed's ring with zeta = 1)",
            },
            Target {
                figure: "sph_nu_over_grid_nu",
                pick: Pick::Value,
                bound: Bound::Within(0.95, 1.05),
                why: "the two solvers' fitted nu agree within 5% (0.968; quick 0.988)",
            },
            Target {
                figure: "control.sph_nu_over_grid_nu",
                pick: Pick::Value,
                bound: Bound::Outside(0.95, 1.05),
                why: "control: with nu raised by a fifth in the SPH run alone the fitted nu part by more than that (1.15; quick 1.18)",
            },
            Target {
                figure: "l1_between_solvers",
                pick: Pick::Value,
                bound: Bound::AtMost(0.035),
                why: "the two solvers' profiles (both smoothed by h) agree to 3.5% of the ring's mass at t_end: the particles' own distance from the analytic ring (0.028, the larger of the two; the grid's 0.012) with a quarter's margin",
            },
            Target {
                figure: "control.l1_between_solvers",
                pick: Pick::Value,
                bound: Bound::AtLeast(0.035),
                why: "control: with nu raised by a fifth in the SPH run alone the profiles part by more than that (0.042; quick 0.059)",
            },
        ],
    },
    Problem {
        name: "heemskerk-1994",
        about: "an inviscid grid disk laid over the 3:1 resonance at q = 0.15 (Heemskerk 1994): eccentric in the m = 3 term of the tide alone, not in the whole tide; control: the tide's azimuthal mean",
        kind: Kind::Runs(crate::heemskerk_validation::figures),
        targets: &[
            Target {
                figure: "m3_only.growth_e_folds",
                pick: Pick::Value,
                bound: Bound::AtLeast(1.5),
                why: "with the m = 3 term alone the seeded eccentric mode grows exponentially, 1.5 e-folds or more up to e_sat/4 (Heemskerk 1994; Lubow 1991)",
            },
            Target {
                figure: "m3_only.e_late_over_seed",
                pick: Pick::Value,
                bound: Bound::AtLeast(10.0),
                why: "and ends ten times its seed or more: the disk turns eccentric",
            },
            Target {
                figure: "no_tide.e_late_over_seed",
                pick: Pick::Value,
                bound: Bound::AtMost(2.0),
                why: "control: in the tide's azimuthal mean (no resonance) the seed stays a seed and fails the target above",
            },
            Target {
                figure: "m3_only.mass_fraction_beyond_r31_orbits_5_7",
                pick: Pick::Value,
                bound: Bound::AtLeast(0.1),
                why: "while its mode grows, the m = 3 term alone leaves the disk in contact with the resonance (10% of its mass or more beyond r31 over orbits 5-7)",
            },
            Target {
                figure: "full_tide.mass_fraction_beyond_r31_orbits_5_7",
                pick: Pick::Value,
                bound: Bound::AtMost(0.03),
                why: "the whole tide pulls the disk off the resonance it was laid over (28% beyond r31 at t = 0) within 5 orbits: it cannot keep contact with it (Heemskerk 1994)",
            },
            Target {
                figure: "full_tide.growth_e_folds",
                pick: Pick::Value,
                bound: Bound::AtMost(0.0),
                why: "and no exponential growth phase is found (0; one found spans 1 e-fold or more): no significant growth (Heemskerk 1994)",
            },
        ],
    },
    Problem {
        name: "ring-viscosity-resolution",
        about: "the SPH thin-disk ring at particle spacing h/2, h/3, h/4 (same h)",
        kind: Kind::Runs(crate::ring_validation::resolution_figures),
        targets: &[
            Target {
                figure: "spacing_h_over_2.nu_ratio",
                pick: Pick::Value,
                bound: Bound::Within(0.9, 1.1),
                why: "nu = zeta c h / 8 within +-10% at the seed's spacing h/2",
            },
            Target {
                figure: "finest.nu_ratio",
                pick: Pick::Value,
                bound: Bound::Within(0.95, 1.05),
                why: "more neighbours per kernel: the pair sum approaches the continuum nu = zeta c h / 8",
            },
        ],
    },
    Problem {
        name: "sod",
        about: "Sod shock tube, every Riemann solver, first and second order, N = 100-800",
        kind: Kind::Study(grid_validation::sod_study),
        targets: &SOD_TARGETS,
    },
    Problem {
        name: "toro",
        about: "Toro tests 2-5 (123, left and right blast, shock collision), N = 100-800",
        kind: Kind::Study(grid_validation::toro_study),
        targets: &TORO_TARGETS,
    },
    Problem {
        name: "keplerian-convergence",
        about: "steady pressure-supported Keplerian disk, 10 inner orbits, n_r = 32-256",
        kind: Kind::Study(grid_validation::keplerian_study),
        targets: &[
            Target {
                figure: "osher.second.convergence_order",
                pick: Pick::Value,
                bound: Bound::AtLeast(1.9),
                why: "second-order scheme on a smooth steady flow",
            },
            Target {
                figure: "hllc.second.convergence_order",
                pick: Pick::Value,
                bound: Bound::AtLeast(1.9),
                why: "second-order scheme on a smooth steady flow",
            },
            Target {
                figure: "osher.adiabatic.convergence_order",
                pick: Pick::Value,
                bound: Bound::AtLeast(1.9),
                why: "second-order scheme on a smooth steady flow (energy equation carried)",
            },
        ],
    },
    Problem {
        name: "well-balanced",
        about: "pressure-supported disk about a point mass between walls, 20 inner orbits, n_r = 64-256, and its controls",
        kind: Kind::Measured(crate::balance_validation::well_balanced_figures),
        targets: &WELL_BALANCED_TARGETS,
    },
    Problem {
        name: "hydrostatic-binary",
        about: "gas at rest in the Roche potential of a q = 0.5 binary between walls, without and with orbital advection, and its controls",
        kind: Kind::Measured(crate::balance_validation::hydrostatic_binary_figures),
        targets: &HYDROSTATIC_BINARY_TARGETS,
    },
    Problem {
        name: "uniform-flow",
        about: "uniform flow across the polar mesh (a moving steady state), n_r = 32-128",
        kind: Kind::Study(grid_validation::uniform_flow_study),
        targets: &[Target {
            figure: "osher.second.convergence_order",
            pick: Pick::Value,
            bound: Bound::AtLeast(1.8),
            why: "fluxes and the geometric source cancel to second order in a moving steady flow",
        }],
    },
    Problem {
        name: "conservation",
        about: "disk between reflecting walls in a point-mass potential, 10 inner orbits",
        kind: Kind::Single {
            scene: grid_validation::CONSERVATION_SCENE,
            overrides: &[],
            quick: &[],
        },
        targets: &[
            Target {
                figure: "mass_rel_drift",
                pick: Pick::Value,
                bound: Bound::AtMost(1e-12),
                why: "flux form with zero mass flux through walls: round-off only",
            },
            Target {
                figure: "angular_momentum_rel_drift",
                pick: Pick::Value,
                bound: Bound::AtMost(1e-12),
                why: "angular momentum Sigma r v_phi in flux form, no torque in an axisymmetric potential",
            },
        ],
    },
    Problem {
        name: "ring-spreading-grid",
        about: "the seed's ring on the grid, with the SPH linear term's operator nu [lap v + 2 grad div v]",
        kind: Kind::Single {
            scene: grid_validation::RING_GRID_SCENE,
            overrides: &[],
            quick: &[],
        },
        targets: &[Target {
            figure: "l1_error",
            pick: Pick::Max,
            bound: Bound::AtMost(0.02),
            why: "profile within 2% of the LBP solution in L1 at every snapshot (fails without viscosity: ring-spreading-grid-no-viscosity)",
        }],
    },
    Problem {
        name: "ring-spreading-grid-ns",
        about: "the seed's ring for a Navier-Stokes fluid (no bulk viscosity): faster than LBP",
        kind: Kind::Single {
            scene: grid_validation::RING_GRID_SCENE,
            overrides: &["name=ring-spreading-grid-ns", "viscosity.bulk=0.0"],
            quick: &[],
        },
        targets: &[Target {
            figure: "peak_surface_density",
            pick: Pick::Last,
            bound: Bound::Within(0.3232, 0.3298),
            why: "independent full-NS reference (Eulerian and Lagrangian, 1600 cells): 0.3265 at t = 1.2, +-1% (LBP: 0.384; no viscosity: 0.350)",
        }],
    },
    Problem {
        name: "ring-spreading-grid-no-viscosity",
        about: "control of the grid's seed ring: the same LBP drift, no viscosity",
        kind: Kind::Runs(crate::ring_validation::grid_seed_control_figures),
        targets: &[
            Target {
                figure: "l1_error",
                pick: Pick::Max,
                bound: Bound::AtLeast(0.02),
                why: "control: ring-spreading-grid's L1 <= 2% must fail when only the starting drift spreads the ring",
            },
            Target {
                figure: "peak_surface_density",
                pick: Pick::Last,
                bound: Bound::Outside(0.3232, 0.3298),
                why: "control: ring-spreading-grid-ns's peak target must fail without viscosity",
            },
            Target {
                figure: "guiding.nu_ratio",
                pick: Pick::Value,
                bound: Bound::AtMost(0.1),
                why: "the mass does not move in angular momentum: no torque",
            },
        ],
    },
    Problem {
        name: "ring-spreading-grid-wide",
        about: "a Navier-Stokes ring in the thin-disk regime (l = 0.1: l^2/nu = 40 >> 1/Omega)",
        kind: Kind::Single {
            scene: grid_validation::RING_GRID_SCENE,
            overrides: grid_validation::WIDE_RING,
            quick: &["run.t_end=10.0", "run.snapshots=2"],
        },
        targets: &[
            Target {
                figure: "nu_ratio",
                pick: Pick::Value,
                bound: Bound::Within(0.98, 1.02),
                why: "the shear nu alone recovered within 2% where LBP holds",
            },
            Target {
                figure: "l1_error",
                pick: Pick::Max,
                bound: Bound::AtMost(0.02),
                why: "profile within 2% of the LBP solution in L1 at every snapshot",
            },
        ],
    },
    Problem {
        name: "acoustic-mode",
        about: "spinning m = 2 acoustic mode of an annulus between walls (exact, smooth, time-dependent), n_r = 16-128",
        kind: Kind::Study(grid_validation::acoustic_mode_study),
        targets: &[
            Target {
                figure: "osher.second.convergence_order",
                pick: Pick::Value,
                bound: Bound::AtLeast(1.9),
                why: "SSP-RK2 + PLM on a smooth wave: L1 falls as N^-2 (2.03 measured; van Leer clips little at >= 16 cells per half-wave); first order gives 0.76-0.86",
            },
            Target {
                figure: "hllc.second.convergence_order",
                pick: Pick::Value,
                bound: Bound::AtLeast(1.9),
                why: "as Osher's: for linear waves in gas at rest both fluxes are the upwind flux of the linearised equations",
            },
            Target {
                figure: "osher.first.convergence_order",
                pick: Pick::Value,
                bound: Bound::AtMost(1.1),
                why: "forward Euler + piecewise constants: numerical diffusion ~ dx damps the wave, L1 falls as N^-1 at best; second order gives 2.0",
            },
            Target {
                figure: "osher.first.convergence_order",
                pick: Pick::Value,
                bound: Bound::AtLeast(0.6),
                why: "the first-order scheme converges: 0.76 at n_r = 16-32, rising towards 1 (0.93 at 64-128)",
            },
            Target {
                figure: "osher.second_order_gain",
                pick: Pick::Value,
                bound: Bound::AtLeast(20.0),
                why: "on smooth flow second order pays most: the first-order error is 37x larger at n_r = 32, 179x at 128",
            },
            Target {
                figure: "osher.second.l1_error",
                pick: Pick::Max,
                bound: Bound::AtMost(0.04),
                why: "at n_r = 16 (16 cells per radial half-wave) the error is 3.3% of the wave after 1.25 periods (first order 51%; a frozen state ~130%)",
            },
        ],
    },
    binning_validation::SPH_BINNING,
];

/// The binary's geometry at three mass ratios of the independently computed Roche-geometry
/// table (distances from the primary, units of the separation).
fn binary_figures() -> Summary {
    let mut s = Summary::new();
    for (label, q) in [("0.05", 0.05), ("0.25", 0.25), ("1", 1.0)] {
        let Ok(b) = roche_potential::Binary::new(q) else {
            continue;
        };
        let figures = [
            (
                "l1",
                b.l1(),
                "distance of L1 from the primary (Newton iteration)",
            ),
            (
                "roche_lobe_primary",
                b.roche_lobe_primary(),
                "Eggleton (1983) volume radius of the primary's lobe",
            ),
            (
                "roche_lobe_secondary",
                b.roche_lobe_secondary(),
                "Eggleton (1983) volume radius of the donor's lobe",
            ),
            (
                "resonance_radius_31",
                b.resonance_radius_31(),
                "3:1 resonance radius 3^(-2/3) (1+q)^(-1/3)",
            ),
            (
                "circularisation_radius",
                b.circularisation_radius(),
                "(1+q) b1^4",
            ),
        ];
        for (name, value, what) in figures {
            s.push(format!("q{label}.{name}"), value, "L", what);
        }
    }
    s
}

/// One figure's verdict.
struct Verdict {
    problem: &'static str,
    figure: &'static str,
    value: f64,
    target: String,
    pass: bool,
    why: &'static str,
}

impl Bound {
    fn holds(self, v: f64) -> bool {
        match self {
            Bound::Within(lo, hi) => (lo..=hi).contains(&v),
            Bound::AtMost(hi) => v <= hi,
            Bound::Outside(lo, hi) => v.is_finite() && !(lo..=hi).contains(&v),
            Bound::AtLeast(lo) => v >= lo,
        }
    }

    fn describe(self) -> String {
        match self {
            Bound::Within(lo, hi) => format!("in [{lo}, {hi}]"),
            Bound::AtMost(hi) => format!("<= {hi:e}"),
            Bound::Outside(lo, hi) => format!("not in [{lo}, {hi}]"),
            Bound::AtLeast(lo) => format!(">= {lo}"),
        }
    }
}

fn pick(summary: &Summary, t: &Target) -> f64 {
    match (summary.get(t.figure).map(|f| &f.value), t.pick) {
        (Some(FigureValue::Number(v)), _) => *v,
        (Some(FigureValue::Integer(k)), _) => *k as f64,
        (Some(FigureValue::Numbers(v)), Pick::Max) => v.iter().copied().fold(f64::NAN, f64::max),
        (Some(FigureValue::Numbers(v)), Pick::Last) => v.last().copied().unwrap_or(f64::NAN),
        _ => f64::NAN,
    }
}

/// `roche validate`: runs the named problems (all by default), prints a table of figure,
/// value, target and verdict, optionally writes the figures as JSON. Exit 1 if any target is
/// missed.
pub fn validate_command(
    names: &[String],
    json: Option<&Path>,
    quick: bool,
    out: &Path,
) -> Result<ExitCode, Failure> {
    for n in names {
        if !PROBLEMS.iter().any(|p| p.name == n) {
            let known: Vec<&str> = PROBLEMS.iter().map(|p| p.name).collect();
            return Err(Failure::User(format!(
                "unknown validation problem {n:?}: known are {}",
                known.join(", ")
            )));
        }
    }
    let chosen: Vec<&Problem> = PROBLEMS
        .iter()
        .filter(|p| names.is_empty() || names.iter().any(|n| n == p.name))
        .collect();
    let mut verdicts = Vec::new();
    let mut results = Vec::new();
    for problem in chosen {
        let origin = format!("validation problem {}", problem.name);
        let dir = out.join(problem.name);
        eprintln!(
            "running {} ({}) into {}",
            problem.name,
            problem.about,
            dir.display()
        );
        let outcome = match &problem.kind {
            Kind::Single {
                scene,
                overrides,
                quick: quick_overrides,
            } => {
                let mut set: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
                if quick {
                    set.extend(quick_overrides.iter().map(|s| s.to_string()));
                }
                let scene =
                    Scene::parse(scene, &origin, &set).map_err(|e| Failure::User(e.to_string()))?;
                run_scene(&scene, &origin, &dir, true)?
            }
            Kind::Study(plan) => run_study(&plan(quick), &origin, &dir)?,
            Kind::Computed(_) | Kind::Measured(_) | Kind::Runs(_) => {
                let summary = match &problem.kind {
                    Kind::Computed(figures) => figures(),
                    Kind::Measured(figures) => figures(quick)?,
                    Kind::Runs(figures) => figures(quick, &dir)?,
                    _ => unreachable!("matched above"),
                };
                std::fs::create_dir_all(&dir)
                    .map_err(|e| Failure::User(format!("cannot create {}: {e}", dir.display())))?;
                roche_io::write_summary(&dir.join("summary.json"), &summary)
                    .map_err(|e| Failure::User(e.to_string()))?;
                crate::run::RunOutcome {
                    dir,
                    summary,
                    binary: None,
                    superhump: None,
                    ring: None,
                }
            }
        };
        for t in problem.targets {
            let value = pick(&outcome.summary, t);
            verdicts.push(Verdict {
                problem: problem.name,
                figure: t.figure,
                value,
                target: t.bound.describe(),
                pass: t.bound.holds(value),
                why: t.why,
            });
        }
        results.push((problem, outcome));
    }

    println!(
        "{:<26} {:<44} {:>12} {:<18} result",
        "problem", "figure", "value", "target"
    );
    for v in &verdicts {
        println!(
            "{:<26} {:<44} {:>12.5e} {:<18} {}",
            v.problem,
            v.figure,
            v.value,
            v.target,
            if v.pass { "pass" } else { "FAIL" }
        );
    }
    if let Some(path) = json {
        let text = verdicts_json(&verdicts, &results, quick);
        roche_io::write_text_atomic(path, &text).map_err(|e| Failure::User(e.to_string()))?;
    }
    let failed = verdicts.iter().filter(|v| !v.pass).count();
    println!("{} passed, {} failed", verdicts.len() - failed, failed);
    Ok(if failed == 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}

/// A finite number as JSON, `null` otherwise (JSON has no NaN or infinity).
fn json_number(v: f64) -> serde_json::Value {
    if v.is_finite() {
        serde_json::json!(v)
    } else {
        serde_json::Value::Null
    }
}

/// `{"quick": .., "problems": {name: {"run_dir": .., "checks": [..], "figures": {..}}}}`.
fn verdicts_json(
    verdicts: &[Verdict],
    results: &[(&Problem, crate::run::RunOutcome)],
    quick: bool,
) -> String {
    use serde_json::{Map, Value, json};
    let problems: Map<String, Value> = results
        .iter()
        .map(|(problem, outcome)| {
            let checks: Vec<Value> = verdicts
                .iter()
                .filter(|v| v.problem == problem.name)
                .map(|v| {
                    json!({
                        "figure": v.figure,
                        "value": json_number(v.value),
                        "target": v.target,
                        "pass": v.pass,
                        "why": v.why,
                    })
                })
                .collect();
            let figures: Map<String, Value> = outcome
                .summary
                .entries
                .iter()
                .map(|f| {
                    let value = match &f.value {
                        FigureValue::Number(v) => json_number(*v),
                        FigureValue::Numbers(v) => v.iter().map(|x| json_number(*x)).collect(),
                        FigureValue::Text(t) => json!(t),
                        FigureValue::Integer(k) => json!(k),
                    };
                    (f.name.clone(), value)
                })
                .collect();
            let problem_json = json!({
                "run_dir": outcome.dir.display().to_string(),
                "checks": checks,
                "figures": figures,
            });
            (problem.name.to_owned(), problem_json)
        })
        .collect();
    let doc = json!({"quick": quick, "problems": problems});
    let mut text = serde_json::to_string_pretty(&doc).expect("a JSON value serialises");
    text.push('\n');
    text
}
