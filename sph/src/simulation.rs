//! The SPH simulation: state, kick-drift-kick leapfrog and the time step (global, or block
//! steps in [`block`]).

use std::sync::Arc;

use rayon::prelude::*;
use roche_potential::{Binary, PointMass, TidalField, TidalTable};
use roche_scene::{Gravity, Scene, Smoothing, Timestepping, Viscosity};

use crate::budget::{BudgetSums, MassBudget};
use crate::density::{PAR_MIN_LEN, surface_density};
use crate::error::{NumericalFailure, SetupError};
use crate::external::{
    BinaryFrame, ExternalField, FilteredTide, NoField, Tide, WholeTide, corotating_drift,
};
use crate::forces::{ForceInputs, ForceOutputs, ForceParams, accelerations};
use crate::kernel::{CubicSpline, Kernel};
use crate::neighbours::{CellList, permute};
use crate::particles::Particles;
use crate::setup::initial_particles;
use crate::sinks::{Fate, RocheLobe, Sinks};
use crate::source::KeplerianSource;
use crate::stream::L1Stream;
use crate::viscosity::{ArtificialViscosity, LinearNoSwitch, Monaghan, NoViscosity, RadialLinear};

/// Node spacing of the tabulated filtered tide (units of `a`): the Hermite force error is
/// `~δ³ Φ⁗ ≲ 1e-8` inside the primary's lobe ([`TidalTable`]).
const TIDE_TABLE_SPACING: f64 = 1e-3;

/// The external gravity of a run and the frame it fixes (see [`crate::external`]).
#[derive(Debug, Clone, PartialEq)]
pub enum ExternalGravity {
    /// No external field (force-free tests).
    None,
    /// A fixed point mass at the origin; inertial frame.
    PointMass(PointMass),
    /// A circular binary; the frame corotates about the primary and the particles carry the
    /// canonical momentum `p = v + ẑ × x`.
    Binary(BinaryFrame),
}

impl ExternalGravity {
    /// The corotating frame of `binary` with the tide of `tidal_modes` (`None`: whole).
    pub fn binary(binary: Binary, tidal_modes: Option<&[usize]>) -> Self {
        let tide = match tidal_modes {
            None => Tide::Whole,
            Some(keep) => {
                let field = TidalField::new(&binary, keep.iter().copied());
                // The table covers the lobe (b₁ < 0.95 for q ≥ 10⁻³); particles beyond it are
                // removed as lost before their forces are needed.
                let r_max = (binary.l1() + 0.02).min(0.99);
                Tide::Filtered(Arc::new(TidalTable::new(&field, r_max, TIDE_TABLE_SPACING)))
            }
        };
        Self::Binary(BinaryFrame {
            binary,
            tide,
            ramp: None,
        })
    }

    /// Whether the frame corotates (velocities are then canonical momenta).
    pub fn corotating(&self) -> bool {
        matches!(self, Self::Binary(_))
    }
}

/// Calls `$body` with `$g` bound to the field type of `$gravity` (chosen once, outside the
/// particle loops), at the tide's full strength: a force evaluation takes `$g.at(t)`, the
/// field at its own time (a ramped tide's strength then).
macro_rules! with_field {
    ($gravity:expr, $g:ident => $body:expr) => {
        match $gravity {
            ExternalGravity::None => {
                let $g = &NoField;
                $body
            }
            ExternalGravity::PointMass(pm) => {
                let $g = pm;
                $body
            }
            ExternalGravity::Binary(frame) => match &frame.tide {
                Tide::Whole => {
                    let $g = &WholeTide {
                        frame,
                        strength: 1.0,
                    };
                    $body
                }
                Tide::Filtered(table) => {
                    let $g = &FilteredTide {
                        frame,
                        table,
                        strength: 1.0,
                    };
                    $body
                }
            },
        }
    };
}

mod block;

/// Where particles enter and leave: the L1 stream, the Keplerian source and the sinks.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct OpenBoundaries {
    /// The stream, if any.
    pub stream: Option<L1Stream>,
    /// Mass added on Keplerian orbits, if any.
    pub source: Option<KeplerianSource>,
    /// The sinks.
    pub sinks: Sinks,
}

impl OpenBoundaries {
    /// The stream and sinks a scene asks for (none for a point-mass scene without
    /// `sph.accretion_radius` / `sph.outer_radius`).
    pub fn from_scene(scene: &Scene) -> Result<Self, SetupError> {
        let sph = scene.sph.as_ref().ok_or_else(|| SetupError {
            message: "the scene has no [sph] section".into(),
        })?;
        let binary = match scene.gravity {
            Gravity::Binary { q, .. } => {
                Some(Binary::new(q).map_err(|message| SetupError { message })?)
            }
            _ => None,
        };
        let sinks = Sinks {
            accretion_radius: sph.accretion_radius,
            outer_radius: sph.outer_radius,
            roche_lobe: binary.as_ref().map(RocheLobe::new),
        };
        let stream = match (&scene.stream, binary) {
            (Some(st), Some(b)) => {
                let mdot = st.mdot.ok_or_else(|| SetupError {
                    message: "an SPH [stream] needs stream.mdot".into(),
                })?;
                let particle_mass = match (st.particle_mass, st.particles) {
                    (Some(m), _) => m,
                    (None, Some(n)) => mdot * scene.run.t_end / n as f64,
                    (None, None) => {
                        return Err(SetupError {
                            message:
                                "an SPH [stream] needs stream.particle_mass or stream.particles"
                                    .into(),
                        });
                    }
                };
                let c = scene.eos.sound_speed.unwrap_or(0.0);
                let spread = st
                    .spread
                    .unwrap_or_else(|| L1Stream::isothermal_width(&b, c));
                Some(L1Stream::new(
                    &b,
                    mdot,
                    particle_mass,
                    st.speed,
                    spread,
                    st.injection_offset(),
                    sph.h,
                ))
            }
            _ => None,
        };
        let source = scene.source.as_ref().map(|src| {
            let gm = binary.as_ref().map_or(
                match scene.gravity {
                    Gravity::PointMass { gm } => gm,
                    _ => 1.0,
                },
                Binary::m1,
            );
            KeplerianSource {
                mdot: src.mdot,
                particle_mass: src.particle_mass(scene.run.t_end),
                radius: src.radius,
                half_width: src.half_width,
                gm,
                h: sph.h,
            }
        });
        Ok(Self {
            stream,
            source,
            sinks,
        })
    }
}

/// Which artificial-viscosity form acts between particles.
#[derive(Debug, Clone, Copy)]
pub enum ViscosityForm {
    /// The seed's linear term, switch disabled: `ν = ζ c h / 8`.
    Linear(LinearNoSwitch),
    /// Monaghan's form with the compressive switch and the β term.
    Monaghan(Monaghan),
    /// The linear term carrying a prescribed `ν(r) = ν₁ r^n` through `ζ_a = 8 ν(r_a)/(c h_a)`.
    Radial(RadialLinear),
    /// Inviscid.
    None,
}

/// The softening `η` of μ_ab for a viscosity given as ν(r) (`constant`, `power-law`, `alpha`):
/// the seed's 0.1 (Murray 1996, eq. 3).
pub const RADIAL_LINEAR_ETA: f64 = 0.1;

/// How smoothing lengths evolve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SmoothingLength {
    /// Every particle keeps its initial `h`.
    Fixed,
    /// After each density pass, `h_a ← min(h_factor (m_a / Σ_a)^{1/2}, h_max)` for the next
    /// step (the update lags the density by one step, which keeps one density pass per step).
    Variable {
        /// `h_factor` of the scene.
        h_factor: f64,
        /// The cap `sph.h_max` (`f64::INFINITY`: none).
        h_max: f64,
    },
}

/// The physics and numerical parameters of a run.
#[derive(Debug, Clone)]
pub struct Physics {
    /// External gravity, which also fixes the frame.
    pub gravity: ExternalGravity,
    /// Isothermal sound speed `c`.
    pub sound_speed: f64,
    /// Whether the pressure force is computed.
    pub pressure: bool,
    /// The artificial viscosity.
    pub viscosity: ViscosityForm,
    /// Fixed or variable smoothing length.
    pub smoothing: SmoothingLength,
    /// Courant factor of the signal-speed limit `dt = C h / v_sig`.
    pub courant: f64,
    /// Factor of the force limit `dt = f (h / |a|)^{1/2}`.
    pub force_factor: f64,
    /// One global step, or power-of-two block steps.
    pub timestepping: Timestepping,
}

impl Physics {
    /// The physics a scene asks for.
    pub fn from_scene(scene: &Scene) -> Result<Self, SetupError> {
        let sph = scene.sph.as_ref().ok_or_else(|| SetupError {
            message: "the scene has no [sph] section".into(),
        })?;
        let gravity = match &scene.gravity {
            Gravity::PointMass { gm } => ExternalGravity::PointMass(PointMass::new(*gm)),
            Gravity::Binary {
                q,
                tidal_modes,
                tide_ramp,
            } => {
                let mut gravity = ExternalGravity::binary(
                    Binary::new(*q).map_err(|message| SetupError { message })?,
                    tidal_modes.as_deref(),
                );
                if let ExternalGravity::Binary(frame) = &mut gravity {
                    frame.ramp = *tide_ramp;
                }
                gravity
            }
            Gravity::None {} => {
                return Err(SetupError {
                    message: "the SPH solver needs gravity.kind = \"point-mass\" or \"binary\""
                        .into(),
                });
            }
        };
        let sound_speed = scene.eos.sound_speed.ok_or_else(|| SetupError {
            message: "the SPH solver needs eos.sound_speed".into(),
        })?;
        let viscosity = match scene.viscosity {
            Viscosity::SphLinear { zeta, eta } => {
                ViscosityForm::Linear(LinearNoSwitch { zeta, eta })
            }
            Viscosity::Monaghan { zeta, beta, eta } => {
                ViscosityForm::Monaghan(Monaghan { zeta, beta, eta })
            }
            Viscosity::None {} => match sph.shock_capturing {
                Some(s) => ViscosityForm::Monaghan(Monaghan {
                    zeta: s.zeta,
                    beta: s.beta,
                    eta: s.eta,
                }),
                None => ViscosityForm::None,
            },
            Viscosity::Constant { .. } | Viscosity::PowerLaw { .. } | Viscosity::Alpha { .. } => {
                let c2 = sound_speed * sound_speed;
                let nu1 = scene
                    .kinematic_viscosity(1.0, c2)
                    .ok_or_else(|| SetupError {
                        message: "viscosity.kind = \"alpha\" needs a central mass".into(),
                    })?;
                ViscosityForm::Radial(RadialLinear {
                    nu1,
                    index: scene.viscosity_index(),
                    eta: RADIAL_LINEAR_ETA,
                })
            }
        };
        let smoothing = match sph.smoothing {
            Smoothing::Fixed => SmoothingLength::Fixed,
            Smoothing::Variable => SmoothingLength::Variable {
                h_factor: sph.h_factor,
                h_max: sph.h_max.unwrap_or(f64::INFINITY),
            },
        };
        Ok(Self {
            gravity,
            sound_speed,
            pressure: scene.eos.pressure,
            viscosity,
            smoothing,
            courant: sph.courant,
            force_factor: sph.force_factor,
            timestepping: sph.timestepping,
        })
    }
}

/// What one step did.
#[derive(Debug, Clone, Copy)]
pub struct StepReport {
    /// The step taken.
    pub dt: f64,
    /// The limit for the next step.
    pub dt_next: f64,
}

/// A 2-D SPH simulation.
///
/// Integration is kick-drift-kick leapfrog with one global time step,
/// `dt = min_a min(C h_a / v_sig,a, f (h_a / |a_a|)^{1/2})`; the viscous force is evaluated at
/// the predicted velocity `v^{n+1/2} + dt/2 a^n`. The drift and both kicks preserve total
/// angular momentum exactly for central pair forces, so only round-off changes it. In a
/// binary the frame corotates about the primary, the velocities are canonical momenta and the
/// drift is the exact rotating free flow ([`crate::external`]).
///
/// # Open boundaries
/// After the drift, particles the [`Sinks`] claim are removed (their mass counted as accreted
/// or lost) and the stream's new particles are appended; then density and forces are
/// evaluated for all, and the closing half-kick skips the newborns (they were born at the end
/// of the step, at rest in their own KDK cycle). Storage is struct-of-arrays `Vec`s that grow
/// by amortised doubling and are compacted in place (stable order, so results do not depend
/// on the thread count); particle ids are the creation rank among the particles present,
/// `0..N`, renumbered in order when particles leave.
pub struct Simulation {
    particles: Particles,
    ax: Vec<f64>,
    ay: Vec<f64>,
    heating: Vec<f64>,
    /// Each particle's `ζ_a` at the last force pass, for a viscosity given as ν(r) (empty
    /// otherwise).
    zeta: Vec<f64>,
    vx_pred: Vec<f64>,
    vy_pred: Vec<f64>,
    cells: CellList,
    scratch: Vec<f64>,
    scratch_id: Vec<u32>,
    /// Per-particle fate (removal pass) and id renumbering scratch.
    fates: Vec<Fate>,
    physics: Physics,
    boundaries: OpenBoundaries,
    budget: BudgetSums,
    /// Particles with `id ≥ newborn_from` were injected in the current step.
    newborn_from: u32,
    time: f64,
    steps: u64,
    dt_next: f64,
    dt_initial: f64,
    neighbours: u64,
    dissipation_rate: f64,
    /// Fixed smoothing with one `h` for all particles: the force loop skips the pair mean.
    uniform_h: bool,
    /// Total external (gravitational) force on the particles at the last force evaluation.
    external_force: [f64; 2],
    /// Time integral of the external force so far, as the kicks apply it.
    external_impulse: [f64; 2],
    /// Each particle's own step limit at its last force evaluation.
    dt_limit: Vec<f64>,
    /// Block steps (empty with global steps).
    levels: block::Levels,
    /// Particles born so far from the stream and from the Keplerian source.
    born: [u64; 2],
}

impl Simulation {
    /// Builds the initial state a scene describes (an `empty` disk starts with no particles
    /// and fills from the stream).
    pub fn new(scene: &Scene) -> Result<Self, SetupError> {
        let physics = Physics::from_scene(scene)?;
        let boundaries = OpenBoundaries::from_scene(scene)?;
        let sph = scene.sph.as_ref().ok_or_else(|| SetupError {
            message: "the scene has no [sph] section".into(),
        })?;
        let particles = match scene.disk {
            roche_scene::Disk::Empty {} => Particles::default(),
            _ => {
                let gm = match &physics.gravity {
                    ExternalGravity::PointMass(g) => *g,
                    ExternalGravity::Binary(frame) => PointMass::new(frame.binary.m1()),
                    ExternalGravity::None => PointMass::new(1.0),
                };
                // Keplerian circular orbits about the primary; in the corotating frame the
                // canonical momentum is that inertial velocity itself.
                initial_particles(scene, gm, sph.particles, sph.rings, sph.h)?
            }
        };
        Self::with_boundaries(particles, physics, boundaries)
    }

    /// Starts from given particles (their `density` is recomputed), with no stream or sinks.
    pub fn from_particles(particles: Particles, physics: Physics) -> Result<Self, SetupError> {
        Self::with_boundaries(particles, physics, OpenBoundaries::default())
    }

    /// Starts from given particles with a stream and sinks. Without a stream the particle
    /// set must not be empty.
    pub fn with_boundaries(
        particles: Particles,
        physics: Physics,
        boundaries: OpenBoundaries,
    ) -> Result<Self, SetupError> {
        if particles.is_empty() && boundaries.stream.is_none() && boundaries.source.is_none() {
            return Err(SetupError {
                message: "no particles to simulate".into(),
            });
        }
        let n = particles.len();
        let initial_mass = particles.mass.iter().fold(0.0, |s, m| s + m);
        let physics_timestepping = physics.timestepping;
        let mut sim = Self {
            vx_pred: vec![0.0; n],
            vy_pred: vec![0.0; n],
            particles,
            ax: vec![0.0; n],
            ay: vec![0.0; n],
            heating: vec![0.0; n],
            zeta: Vec::new(),
            cells: CellList::default(),
            scratch: Vec::with_capacity(n),
            scratch_id: Vec::with_capacity(n),
            fates: Vec::new(),
            physics,
            boundaries,
            budget: BudgetSums {
                initial: initial_mass,
                ..BudgetSums::default()
            },
            newborn_from: n as u32,
            time: 0.0,
            steps: 0,
            dt_next: f64::INFINITY,
            dt_initial: f64::INFINITY,
            neighbours: 0,
            dissipation_rate: 0.0,
            uniform_h: false,
            external_force: [0.0; 2],
            external_impulse: [0.0; 2],
            dt_limit: vec![0.0; n],
            levels: match physics_timestepping {
                Timestepping::Global => block::Levels::default(),
                Timestepping::Block => block::Levels::synchronised(n),
            },
            born: [0; 2],
        };
        let h0 = sim
            .particles
            .h
            .first()
            .copied()
            .or(sim.boundaries.stream.map(|s| s.h))
            .or(sim.boundaries.source.map(|s| s.h))
            .unwrap_or(0.0);
        sim.uniform_h = sim.physics.smoothing == SmoothingLength::Fixed
            && sim.particles.h.iter().all(|&h| h == h0)
            && sim.boundaries.stream.is_none_or(|s| s.h == h0)
            && sim.boundaries.source.is_none_or(|s| s.h == h0);
        sim.sort_into_cells();
        sim.update_density();
        if let SmoothingLength::Variable { .. } = sim.physics.smoothing {
            // Converge h and Σ together before the first step (fixed-point iteration).
            for _ in 0..8 {
                sim.update_smoothing_lengths();
                sim.sort_into_cells();
                sim.update_density();
            }
        }
        // At t = 0 the velocities are known exactly: no prediction (and now in cell order).
        sim.vx_pred.copy_from_slice(&sim.particles.vx);
        sim.vy_pred.copy_from_slice(&sim.particles.vy);
        let gravity = sim.physics.gravity.clone();
        let t0 = sim.time;
        with_field!(&gravity, g => sim.evaluate_forces(&g.at(t0)));
        if !sim.dt_next.is_finite() || sim.dt_next <= 0.0 {
            return Err(SetupError {
                message: format!(
                    "no finite time step (dt = {}): nothing limits the step",
                    sim.dt_next
                ),
            });
        }
        sim.dt_initial = sim.dt_next;
        Ok(sim)
    }
    /// Current simulation time.
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Steps taken so far.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// Number of particles.
    pub fn len(&self) -> usize {
        self.particles.len()
    }

    /// Whether there are no particles.
    pub fn is_empty(&self) -> bool {
        self.particles.is_empty()
    }

    /// The particles in working (cell) order.
    pub fn particles(&self) -> &Particles {
        &self.particles
    }

    /// Accelerations `(a_x, a_y)` at the last force evaluation (gravity, pressure and
    /// viscosity; the viscous term at the predicted velocities), in the working order of
    /// [`Simulation::particles`].
    pub fn accelerations(&self) -> (&[f64], &[f64]) {
        (&self.ax, &self.ay)
    }

    /// The physics in use.
    pub fn physics(&self) -> &Physics {
        &self.physics
    }

    /// Mean number of neighbours per particle (within the kernel support, self excluded)
    /// at the last force evaluation.
    pub fn mean_neighbours(&self) -> f64 {
        if self.particles.is_empty() {
            return 0.0;
        }
        self.neighbours as f64 / self.particles.len() as f64
    }

    /// The stream and sinks.
    pub fn boundaries(&self) -> &OpenBoundaries {
        &self.boundaries
    }

    /// Mass (and particles) that entered and left so far. With the mass on the mesh,
    /// `on the mesh + accreted + lost = initial + injected` to round-off.
    pub fn mass_budget(&self) -> MassBudget {
        self.budget.budget()
    }

    /// Particles the storage holds without reallocating (the smallest capacity of the
    /// per-particle arrays and their scratch buffers): all grow together, by doubling, when
    /// the stream needs room ([`Simulation::reserve`]), so a run that fills a lobe from
    /// nothing reallocates `O(log N)` times.
    pub fn capacity(&self) -> usize {
        let p = &self.particles;
        [
            p.x.capacity(),
            p.y.capacity(),
            p.vx.capacity(),
            p.vy.capacity(),
            p.mass.capacity(),
            p.h.capacity(),
            p.density.capacity(),
            p.id.capacity(),
            self.ax.capacity(),
            self.ay.capacity(),
            self.heating.capacity(),
            self.vx_pred.capacity(),
            self.vy_pred.capacity(),
            self.scratch.capacity(),
            self.scratch_id.capacity(),
            self.fates.capacity(),
            self.dt_limit.capacity(),
        ]
        .into_iter()
        .chain(self.levels.capacity(self.physics.timestepping))
        .min()
        .unwrap_or(0)
    }

    /// Makes room for `n` particles in every per-particle array and scratch buffer at once:
    /// to `max(n, 2 × capacity, 256)` when the capacity is short. (The cell sort swaps arrays
    /// with the scratch buffer, so they must all have the same room.)
    fn reserve(&mut self, n: usize) {
        let have = self.capacity();
        if have >= n {
            return;
        }
        let target = n.max(2 * have).max(256);
        let p = &mut self.particles;
        for v in [
            &mut p.x,
            &mut p.y,
            &mut p.vx,
            &mut p.vy,
            &mut p.mass,
            &mut p.h,
            &mut p.density,
            &mut self.ax,
            &mut self.ay,
            &mut self.heating,
            &mut self.vx_pred,
            &mut self.vy_pred,
            &mut self.scratch,
            &mut self.dt_limit,
        ] {
            v.reserve_exact(target - v.len());
        }
        if self.physics.timestepping == Timestepping::Block {
            self.levels.reserve(target);
        }
        for v in [&mut p.id, &mut self.scratch_id] {
            v.reserve_exact(target - v.len());
        }
        self.fates.reserve_exact(target - self.fates.len());
    }

    /// Total viscous dissipation rate `Σ_a m_a du_a/dt` (energy per time) at the last force
    /// evaluation; summed in particle-id order so it does not depend on the working order.
    pub fn dissipation_rate(&self) -> f64 {
        self.dissipation_rate
    }

    /// `∫ F_ext dt`: the momentum the external field has given the particles, integrated the
    /// way the kicks apply it (`dt/2 (F^n + F^{n+1})` per step). The pair forces conserve
    /// momentum, so `P(t) - P(0) - external_impulse()` is round-off in an inertial frame
    /// without sinks or stream (particles that come and go carry momentum). Zero in the
    /// corotating frame, whose drift turns the momenta.
    pub fn external_impulse(&self) -> [f64; 2] {
        self.external_impulse
    }

    /// The time-step limit for the next step.
    pub fn dt_next(&self) -> f64 {
        self.dt_next
    }

    /// Advances by one step, shortened if needed so as not to pass `t_stop`; the steps before
    /// `t_stop` are evened out so that the last one is not a sliver.
    ///
    /// With block steps this is one block (all particles synchronised at its end; `dt` of the
    /// report is the block's length).
    pub fn step_towards(&mut self, t_stop: f64) -> Result<StepReport, NumericalFailure> {
        if self.physics.timestepping == Timestepping::Block {
            return self.block_towards(t_stop);
        }
        let remaining = t_stop - self.time;
        let dt = if remaining <= self.dt_next {
            remaining
        } else {
            remaining / (remaining / self.dt_next).ceil()
        };
        self.step(dt)?;
        if t_stop - self.time < 1e-12 * t_stop.abs().max(1.0) {
            self.time = t_stop;
        }
        Ok(StepReport {
            dt,
            dt_next: self.dt_next,
        })
    }

    /// Runs until `t_stop`.
    pub fn run_until(&mut self, t_stop: f64) -> Result<(), NumericalFailure> {
        while self.time < t_stop {
            self.step_towards(t_stop)?;
        }
        Ok(())
    }

    /// One kick-drift-kick step of length `dt` (with block steps: one block of length `dt`).
    pub fn step(&mut self, dt: f64) -> Result<(), NumericalFailure> {
        if self.physics.timestepping == Timestepping::Block {
            return self.block_towards(self.time + dt).map(|_| ());
        }
        let gravity = self.physics.gravity.clone();
        with_field!(&gravity, g => self.step_in(dt, g))
    }

    fn step_in<G: ExternalField>(&mut self, dt: f64, g: &G) -> Result<(), NumericalFailure> {
        let half = 0.5 * dt;
        {
            let p = &mut self.particles;
            kick(&mut p.vx, &mut p.vy, &self.ax, &self.ay, half);
        }
        self.drift::<G>(dt);
        self.exchange_particles(self.time + dt);
        self.sort_into_cells();
        self.update_density();
        {
            let p = &self.particles;
            self.vx_pred
                .par_iter_mut()
                .zip(self.vy_pred.par_iter_mut())
                .enumerate()
                .for_each(|(i, (vx, vy))| {
                    *vx = p.vx[i] + half * self.ax[i];
                    *vy = p.vy[i] + half * self.ay[i];
                });
        }
        let force_before = self.external_force;
        self.evaluate_forces(&g.at(self.time + dt));
        {
            let p = &mut self.particles;
            if (self.newborn_from as usize) < p.len() {
                let first = self.newborn_from;
                p.vx.par_iter_mut()
                    .zip(p.vy.par_iter_mut())
                    .zip(self.ax.par_iter().zip(self.ay.par_iter()))
                    .zip(p.id.par_iter())
                    .for_each(|(((vx, vy), (ax, ay)), &id)| {
                        if id < first {
                            *vx += half * ax;
                            *vy += half * ay;
                        }
                    });
            } else {
                kick(&mut p.vx, &mut p.vy, &self.ax, &self.ay, half);
            }
        }
        for ((j, f0), f1) in self
            .external_impulse
            .iter_mut()
            .zip(force_before)
            .zip(self.external_force)
        {
            *j += half * (f0 + f1);
        }
        if let SmoothingLength::Variable { .. } = self.physics.smoothing {
            self.update_smoothing_lengths();
        }
        let t_start = self.time;
        self.time += dt;
        self.steps += 1;
        self.check_health(t_start)
    }

    /// Moves every particle along its free flow for `dt` (straight lines; in the corotating
    /// frame the exact rotating drift, which also turns the stored accelerations with the
    /// axes).
    fn drift<G: ExternalField>(&mut self, dt: f64) {
        {
            let p = &mut self.particles;
            if G::COROTATING {
                // The drift rotates the axes by −Ω dt; the stored a^n turns with them (it
                // enters the velocity prediction below).
                let rot = (dt.cos(), dt.sin());
                p.x.par_iter_mut()
                    .zip(p.y.par_iter_mut())
                    .zip(p.vx.par_iter_mut().zip(p.vy.par_iter_mut()))
                    .zip(self.ax.par_iter_mut().zip(self.ay.par_iter_mut()))
                    .for_each(|(((x, y), (vx, vy)), (ax, ay))| {
                        corotating_drift(rot, dt, x, y, vx, vy);
                        let (c, s) = rot;
                        (*ax, *ay) = (c * *ax + s * *ay, -s * *ax + c * *ay);
                    });
            } else {
                p.x.par_iter_mut()
                    .zip(p.y.par_iter_mut())
                    .zip(p.vx.par_iter().zip(p.vy.par_iter()))
                    .for_each(|((x, y), (vx, vy))| {
                        *x += dt * vx;
                        *y += dt * vy;
                    });
            }
        }
    }

    /// Removes the particles the sinks claim, in place and in order, counting them in the
    /// budget, and renumbers the ids of the rest to `0..N` in their previous order.
    fn remove_sunk(&mut self) {
        let sinks = self.boundaries.sinks;
        let p = &mut self.particles;
        let n = p.len();
        self.fates.clear();
        self.fates.resize(n, Fate::Stays);
        // With block steps only the particles whose steps close now are tested (a sleeper
        // that crossed a sink is removed when its step closes, as in PHANTOM).
        let closing = self.levels.closing_now(self.physics.timestepping);
        let removed: usize = self
            .fates
            .par_iter_mut()
            .zip(p.x.par_iter().zip(p.y.par_iter()))
            .enumerate()
            .map(|(i, (f, (&x, &y)))| {
                if closing.is_none_or(|(end, now)| end[i] == now) {
                    *f = sinks.fate(x, y);
                }
                usize::from(*f != Fate::Stays)
            })
            .sum();
        if removed == 0 {
            return;
        }
        // Budget in working order (deterministic); mark removed ids in `scratch_id`.
        let marks = &mut self.scratch_id;
        marks.clear();
        marks.resize(n, 0);
        for (i, &fate) in self.fates.iter().enumerate() {
            let m = p.mass[i];
            match fate {
                Fate::Stays => continue,
                Fate::Accreted => {
                    self.budget.accreted.add(m);
                    self.budget
                        .accreted_angular_momentum
                        .add(m * (p.x[i] * p.vy[i] - p.y[i] * p.vx[i]));
                    self.budget.accreted_particles += 1;
                }
                Fate::Lost => {
                    self.budget.lost.add(m);
                    self.budget.lost_particles += 1;
                }
            }
            marks[p.id[i] as usize] = 1;
        }
        let fates = &self.fates;
        for v in [
            &mut p.x,
            &mut p.y,
            &mut p.vx,
            &mut p.vy,
            &mut p.mass,
            &mut p.h,
            &mut p.density,
            &mut self.ax,
            &mut self.ay,
            &mut self.heating,
            &mut self.dt_limit,
        ] {
            let mut k = 0;
            v.retain(|_| {
                k += 1;
                fates[k - 1] == Fate::Stays
            });
        }
        self.levels.retain(fates);
        let mut k = 0;
        p.id.retain(|_| {
            k += 1;
            fates[k - 1] == Fate::Stays
        });
        // New id = old id minus the removed ids below it.
        let mut removed = 0u32;
        for (old, mark) in marks.iter_mut().enumerate() {
            let gone = *mark;
            *mark = old as u32 - removed;
            removed += gone;
        }
        for id in &mut p.id {
            *id = marks[*id as usize];
        }
    }

    /// At time `t_new`, after the drift: removes the particles the sinks take, appends those
    /// the stream and the source give (marking the first newborn) and sizes the per-particle
    /// work arrays to the new count.
    pub(super) fn exchange_particles(&mut self, t_new: f64) {
        if self.boundaries.sinks.any() {
            self.remove_sunk();
        }
        self.newborn_from = self.particles.len() as u32;
        self.inject(t_new);
        let n = self.particles.len();
        for v in [
            &mut self.vx_pred,
            &mut self.vy_pred,
            &mut self.heating,
            &mut self.dt_limit,
        ] {
            v.resize(n, 0.0);
        }
    }

    /// Appends the stream's and the source's particles due by `t_new` (zero acceleration:
    /// the force pass of this step gives them theirs), the stream's first.
    fn inject(&mut self, t_new: f64) {
        let (stream, source) = (self.boundaries.stream, self.boundaries.source);
        let due = [
            stream.map_or(0, |st| st.due(t_new)),
            source.map_or(0, |src| src.due(t_new)),
        ];
        let coming = due[0].saturating_sub(self.born[0]) + due[1].saturating_sub(self.born[1]);
        if coming == 0 {
            return;
        }
        self.reserve(self.particles.len() + coming as usize);
        for (k, due) in due.into_iter().enumerate() {
            while self.born[k] < due {
                let (state, mass, h) = match (k, stream, source) {
                    (0, Some(st), _) => (st.particle(self.born[0]), st.particle_mass, st.h),
                    (_, _, Some(src)) => (src.particle(self.born[1]), src.particle_mass, src.h),
                    _ => unreachable!("particles are due only from a present stream or source"),
                };
                let [x, y, px, py] = state;
                self.particles.push(x, y, px, py, mass, h);
                self.ax.push(0.0);
                self.ay.push(0.0);
                self.levels.push_newborn();
                self.budget.injected.add(mass);
                self.budget.injected_particles += 1;
                self.born[k] += 1;
            }
        }
    }

    fn check_health(&self, t_start: f64) -> Result<(), NumericalFailure> {
        let p = &self.particles;
        let bad = |i: usize| {
            !(p.x[i].is_finite()
                && p.y[i].is_finite()
                && p.vx[i].is_finite()
                && p.vy[i].is_finite()
                && p.density[i] > 0.0)
        };
        // With block steps only the particles evaluated at this event have changed.
        let found = match self.levels.active_list(self.physics.timestepping) {
            Some(list) => list
                .par_iter()
                .any(|&i| bad(i as usize))
                .then(|| list.iter().map(|&i| i as usize).find(|&i| bad(i))),
            None => (0..p.len())
                .into_par_iter()
                .any(bad)
                .then(|| (0..p.len()).find(|&i| bad(i))),
        };
        if let Some(found) = found {
            let i = found.unwrap_or(0);
            return Err(NumericalFailure {
                time: t_start,
                step: self.steps,
                what: "non-finite position or velocity, or non-positive density".into(),
                particle: Some((p.id[i], p.x[i], p.y[i])),
            });
        }
        let collapsed = self.dt_next.is_nan() || self.dt_next < 1e-9 * self.dt_initial;
        if collapsed {
            return Err(NumericalFailure {
                time: t_start,
                step: self.steps,
                what: format!(
                    "time step collapsed to {:.3e} (initial {:.3e})",
                    self.dt_next, self.dt_initial
                ),
                particle: None,
            });
        }
        Ok(())
    }

    /// Rebuilds the cell list and puts every particle array in cell order.
    fn sort_into_cells(&mut self) {
        let p = &mut self.particles;
        self.cells.build(&p.x, &p.y, &p.h, CubicSpline::SUPPORT);
        let order = self.cells.order();
        let s = &mut self.scratch;
        for v in [
            &mut p.x,
            &mut p.y,
            &mut p.vx,
            &mut p.vy,
            &mut p.mass,
            &mut p.h,
            &mut self.ax,
            &mut self.ay,
        ] {
            permute(v, order, s);
        }
        permute(&mut p.id, order, &mut self.scratch_id);
        if self.physics.timestepping == Timestepping::Block {
            // Inactive particles keep their density, heating and limit between evaluations.
            for v in [&mut p.density, &mut self.heating, &mut self.dt_limit] {
                permute(v, order, s);
            }
            self.levels.permute(order, s);
        }
    }

    fn update_density(&mut self) {
        let p = &mut self.particles;
        let mut scratch = std::mem::take(&mut self.levels.density_scratch);
        surface_density::<CubicSpline>(
            &p.x,
            &p.y,
            &p.mass,
            &p.h,
            &self.cells,
            self.levels.active_list(self.physics.timestepping),
            &mut scratch,
            &mut p.density,
        );
        self.levels.density_scratch = scratch;
    }

    fn update_smoothing_lengths(&mut self) {
        if let SmoothingLength::Variable { h_factor, h_max } = self.physics.smoothing {
            let p = &mut self.particles;
            let active = self.levels.active_mask(self.physics.timestepping);
            p.h.par_iter_mut()
                .zip(p.mass.par_iter().zip(p.density.par_iter()))
                .enumerate()
                .for_each(|(i, (h, (m, rho)))| {
                    if active.is_none_or(|a| a[i]) {
                        *h = (h_factor * (m / rho).sqrt()).min(h_max);
                    }
                });
        }
    }

    fn evaluate_forces<G: ExternalField>(&mut self, g: &G) {
        let summary = match self.physics.viscosity {
            ViscosityForm::Linear(v) => self.forces_with(v, g),
            ViscosityForm::Monaghan(v) => self.forces_with(v, g),
            ViscosityForm::Radial(v) => self.forces_with(v, g),
            ViscosityForm::None => self.forces_with(NoViscosity, g),
        };
        self.dt_next = summary.dt;
        // The next particles are born at the injection points: their force limits bound the
        // step (and set it while the lobe is still empty).
        let births = [
            self.boundaries
                .stream
                .map(|st| (st.particle(self.born[0]), st.h)),
            self.boundaries
                .source
                .map(|src| (src.particle(self.born[1]), src.h)),
        ];
        for ([x, y, ..], h) in births.into_iter().flatten() {
            let [gx, gy] = g.acceleration(x, y);
            self.dt_next = self
                .dt_next
                .min(self.physics.force_factor * (h / gx.hypot(gy)).sqrt());
        }
        self.neighbours = summary.neighbours;
        // Fixed-order sum over particle ids: independent of threads and of the cell order.
        let mut by_id = std::mem::take(&mut self.scratch);
        by_id.clear();
        by_id.resize(self.particles.len(), 0.0);
        for i in 0..self.particles.len() {
            by_id[self.particles.id[i] as usize] = self.particles.mass[i] * self.heating[i];
        }
        self.dissipation_rate = by_id.iter().sum();
        self.scratch = by_id;
        // (Block steps account the impulse per kick instead; the corotating frame turns the
        // momenta, and there the impulse means nothing and is not summed.)
        self.external_force =
            if G::PRESENT && !G::COROTATING && self.physics.timestepping == Timestepping::Global {
                let p = &self.particles;
                (0..p.len()).fold([0.0; 2], |[fx, fy], i| {
                    let [gx, gy] = g.acceleration(p.x[i], p.y[i]);
                    [fx + p.mass[i] * gx, fy + p.mass[i] * gy]
                })
            } else {
                [0.0; 2]
            };
    }

    fn forces_with<V: ArtificialViscosity, G: ExternalField>(
        &mut self,
        viscosity: V,
        gravity: &G,
    ) -> crate::forces::ForceSummary {
        let mut scratch = std::mem::take(&mut self.levels.force_scratch);
        let p = &self.particles;
        if V::PER_PARTICLE {
            let c = self.physics.sound_speed;
            self.zeta.resize(p.len(), 0.0);
            self.zeta
                .par_iter_mut()
                .with_min_len(PAR_MIN_LEN)
                .enumerate()
                .for_each(|(i, z)| *z = viscosity.particle_zeta(p.x[i], p.y[i], p.h[i], c));
        }
        let inp = ForceInputs {
            x: &p.x,
            y: &p.y,
            vx: &self.vx_pred,
            vy: &self.vy_pred,
            mass: &p.mass,
            h: &p.h,
            density: &p.density,
            zeta: &self.zeta,
            active: self.levels.active_list(self.physics.timestepping),
            neighbour_step: self.levels.neighbour_step(self.physics.timestepping),
        };
        let out = ForceOutputs {
            ax: &mut self.ax,
            ay: &mut self.ay,
            heating: &mut self.heating,
            dt_limit: &mut self.dt_limit,
        };
        let params = ForceParams {
            viscosity,
            sound_speed: self.physics.sound_speed,
            gravity,
            courant: self.physics.courant,
            force_factor: self.physics.force_factor,
        };
        let summary = match (self.physics.pressure, self.uniform_h) {
            (true, true) => accelerations::<CubicSpline, V, G, true, true>(
                &inp,
                out,
                &self.cells,
                params,
                &mut scratch,
            ),
            (true, false) => accelerations::<CubicSpline, V, G, true, false>(
                &inp,
                out,
                &self.cells,
                params,
                &mut scratch,
            ),
            (false, true) => accelerations::<CubicSpline, V, G, false, true>(
                &inp,
                out,
                &self.cells,
                params,
                &mut scratch,
            ),
            (false, false) => accelerations::<CubicSpline, V, G, false, false>(
                &inp,
                out,
                &self.cells,
                params,
                &mut scratch,
            ),
        };
        self.levels.force_scratch = scratch;
        summary
    }
}

/// `v += dt · a` for every particle.
fn kick(vx: &mut [f64], vy: &mut [f64], ax: &[f64], ay: &[f64], dt: f64) {
    vx.par_iter_mut()
        .zip(vy.par_iter_mut())
        .zip(ax.par_iter().zip(ay.par_iter()))
        .for_each(|((vx, vy), (ax, ay))| {
            *vx += dt * ax;
            *vy += dt * ay;
        });
}

#[cfg(test)]
mod tests {
    use super::*;

    const RING: &str = r#"
name = "t"
[gravity]
kind = "point-mass"
[disk]
profile = "gaussian-ring"
sigma0 = 1.0
r0 = 0.85
width = 0.025
[eos]
sound_speed = 0.02
[viscosity]
kind = "none"
[sph]
particles = 400
rings = 4
h = 0.01
[run]
t_end = 1.0
snapshots = 1
"#;

    /// An inviscid scene's `sph.shock_capturing` is Monaghan's switched term with the scene's
    /// coefficients; without it the scene has no dissipation at all.
    #[test]
    fn shock_capturing_is_monaghans_term() {
        let set = ["sph.shock_capturing={zeta = 0.7, beta = 1.5, eta = 0.2}".to_owned()];
        let scene = Scene::parse(RING, "t.toml", &set).unwrap();
        match Physics::from_scene(&scene).unwrap().viscosity {
            ViscosityForm::Monaghan(m) => assert_eq!((m.zeta, m.beta, m.eta), (0.7, 1.5, 0.2)),
            other => panic!("{other:?}"),
        }
        let scene = Scene::parse(RING, "t.toml", &[]).unwrap();
        assert!(matches!(
            Physics::from_scene(&scene).unwrap().viscosity,
            ViscosityForm::None
        ));
    }
}
