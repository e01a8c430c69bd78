//! The grid simulation: the state, the scheme chosen once from the scene, and the time step
//! loop.
//!
//! ## Time integration: SSP-RK2
//!
//! The scheme is a method of lines: `dU/dt = L(U)` with `L` the flux differences and sources
//! of one piecewise-linear reconstruction, advanced by Shu & Osher's (1988) two-stage
//! strong-stability-preserving Runge–Kutta method,
//!
//! `U¹ = Uⁿ + Δt L(Uⁿ)`,  `Uⁿ⁺¹ = ½ Uⁿ + ½ (U¹ + Δt L(U¹))`.
//!
//! It was chosen over MUSCL–Hancock because every stage is the same spatial operator: the
//! geometric, gravitational and viscous sources enter each stage exactly as in the steady
//! state they balance, so the well-balanced property of [`crate::update`] and the exact
//! flux-form conservation of mass and angular momentum hold stage by stage with no
//! characteristic-tracing terms for the curvilinear mesh; and the scheme is TVD under the
//! forward-Euler Courant condition (Gottlieb & Shu 1998), which is what the limiters assume.
//! `rk1` (forward Euler) with `constant` reconstruction is the first-order Godunov scheme.

use rayon::prelude::*;
use roche_scene::{
    Boundary, EosKind, Gravity, GridConfig, Integrator, Limiter as LimiterKind, MeshConfig,
    Reconstruction, Riemann, Scene, Spacing, Viscosity,
};

use crate::boundary::{Boundaries, fill_ghosts};
use crate::error::{NumericalFailure, SetupError};
use crate::flux::{direction1, direction2};
use crate::mesh::{Geometry, Mesh};
use crate::reconstruct::{Constant, Limiter, Minmod, MonotonisedCentral, VanLeer};
use crate::riemann::{Exact, Hllc, Osher, RiemannSolver};
use crate::setup::initial_primitives;
use crate::state::{Conserved, Primitive, Thermo};
use crate::timestep::max_rate;
use crate::update::{Sources, stage};
use crate::viscosity::{KinematicViscosity, SoundSpeeds, ViscosityModel, add_viscous_fluxes};

/// A flux pass: mesh, primitives, γ, sound speeds, walls, output.
type FluxPass = fn(&Mesh, &[Primitive], f64, &[f64], (bool, bool), &mut [Conserved]);

/// The numerical scheme, fixed for a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scheme {
    /// The Riemann solver.
    pub riemann: Riemann,
    /// Constant or piecewise-linear reconstruction.
    pub reconstruction: Reconstruction,
    /// The slope limiter (used with `plm`).
    pub limiter: LimiterKind,
    /// `rk1` or `rk2`.
    pub integrator: Integrator,
    /// Courant number.
    pub courant: f64,
    /// Density floor.
    pub density_floor: f64,
    /// Pressure floor (adiabatic).
    pub pressure_floor: f64,
}

impl Scheme {
    /// The scheme of a `[grid]` section.
    pub fn from_config(grid: &GridConfig) -> Self {
        Self {
            riemann: grid.riemann,
            reconstruction: grid.reconstruction,
            limiter: grid.limiter,
            integrator: grid.integrator,
            courant: grid.courant,
            density_floor: grid.density_floor,
            pressure_floor: grid.pressure_floor,
        }
    }
}

/// What one step did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepReport {
    /// The step taken.
    pub dt: f64,
}

/// Totals of the conserved quantities over the interior (compensated sums).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Totals {
    /// `∫ Σ dA`.
    pub mass: f64,
    /// `∫ Σ v₁ dA` (x momentum; on a polar mesh, the radial momentum integral).
    pub momentum1: f64,
    /// `∫ Σ h v₂ dA`: y momentum, or the angular momentum `∫ Σ r v_φ dA` on a polar mesh.
    pub momentum2: f64,
    /// `∫ E dA` (adiabatic; 0 when isothermal).
    pub energy: f64,
    /// `∫ Σ Φ dA` in the central point mass's potential `Φ = −G M / r_c` (0 without one);
    /// `energy + potential_energy` is conserved by the adiabatic scheme.
    pub potential_energy: f64,
}

/// The primitive fields of the interior, row-major `[n1][n2]`.
#[derive(Debug, Clone, PartialEq)]
pub struct Fields {
    /// `Σ`.
    pub density: Vec<f64>,
    /// `v_x` or `v_r`.
    pub velocity1: Vec<f64>,
    /// `v_y` or `v_φ`.
    pub velocity2: Vec<f64>,
    /// `P`.
    pub pressure: Vec<f64>,
}

/// A grid simulation.
pub struct Simulation {
    mesh: Mesh,
    thermo: Thermo,
    gamma: f64,
    boundaries: Boundaries,
    point_mass: Option<f64>,
    viscosity: Option<ViscosityModel>,
    scheme: Scheme,
    flux1: FluxPass,
    flux2: FluxPass,
    u: Vec<Conserved>,
    u0: Vec<Conserved>,
    w: Vec<Primitive>,
    fixed: Vec<Primitive>,
    face1: Vec<Conserved>,
    face2: Vec<Conserved>,
    tau_phiphi: Vec<f64>,
    next_rate: f64,
    time: f64,
    steps: u64,
    floors: u64,
    pressure_floors: u64,
}

fn passes<R: RiemannSolver, L: Limiter>(adiabatic: bool) -> (FluxPass, FluxPass) {
    if adiabatic {
        (direction1::<R, L, true>, direction2::<R, L, true>)
    } else {
        (direction1::<R, L, false>, direction2::<R, L, false>)
    }
}

fn passes_for<R: RiemannSolver>(scheme: &Scheme, adiabatic: bool) -> (FluxPass, FluxPass) {
    match (scheme.reconstruction, scheme.limiter) {
        (Reconstruction::Constant, _) => passes::<R, Constant>(adiabatic),
        (Reconstruction::Plm, LimiterKind::Minmod) => passes::<R, Minmod>(adiabatic),
        (Reconstruction::Plm, LimiterKind::VanLeer) => passes::<R, VanLeer>(adiabatic),
        (Reconstruction::Plm, LimiterKind::Mc) => passes::<R, MonotonisedCentral>(adiabatic),
    }
}

impl Simulation {
    /// Builds the mesh, closure, scheme and initial state of a validated scene with `[grid]`.
    pub fn new(scene: &Scene) -> Result<Self, SetupError> {
        let grid = scene.grid.as_ref().ok_or_else(|| SetupError {
            message: "the scene has no [grid] section".into(),
        })?;
        let (mesh, boundaries) = match grid.mesh {
            MeshConfig::Polar {
                n_r,
                n_phi,
                r_in,
                r_out,
                spacing,
                inner,
                outer,
            } => (
                Mesh::polar(n_r, n_phi, r_in, r_out, spacing == Spacing::Log)
                    .map_err(|message| SetupError { message })?,
                Boundaries {
                    lower1: inner,
                    upper1: outer,
                    lower2: Boundary::Periodic,
                    upper2: Boundary::Periodic,
                },
            ),
            MeshConfig::Cartesian {
                n_x,
                n_y,
                x_min,
                x_max,
                y_min,
                y_max,
                x_lower,
                x_upper,
                y_lower,
                y_upper,
            } => (
                Mesh::cartesian(n_x, n_y, (x_min, x_max), (y_min, y_max)),
                Boundaries {
                    lower1: x_lower,
                    upper1: x_upper,
                    lower2: y_lower,
                    upper2: y_upper,
                },
            ),
        };
        let point_mass = match scene.gravity {
            Gravity::PointMass { gm } => Some(gm),
            Gravity::None {} => None,
            Gravity::Binary { .. } => {
                return Err(SetupError {
                    message: "gravity.kind = \"binary\" is not available in the grid solver yet"
                        .into(),
                });
            }
        };
        let (thermo, gamma) = match scene.eos.kind {
            EosKind::Adiabatic => {
                let gamma = scene.eos.gamma.ok_or_else(|| SetupError {
                    message: "eos.gamma is required for kind = \"adiabatic\"".into(),
                })?;
                (Thermo::Adiabatic { gamma }, gamma)
            }
            EosKind::Isothermal | EosKind::LocallyIsothermal => {
                let at = |r: f64| match mesh.geometry {
                    Geometry::Polar => scene.eos.sound_speed_at(r),
                    Geometry::Cartesian => scene.eos.sound_speed_at(1.0),
                };
                (
                    Thermo::Isothermal {
                        cell: mesh.centre1.iter().map(|&r| at(r)).collect(),
                        face: mesh.face1.iter().map(|&r| at(r)).collect(),
                    },
                    0.0,
                )
            }
        };
        let viscosity = match scene.viscosity {
            Viscosity::Constant { nu, bulk } => Some(ViscosityModel {
                shear: KinematicViscosity::Constant(nu),
                bulk,
            }),
            Viscosity::PowerLaw { nu0, index, bulk } => Some(ViscosityModel {
                shear: KinematicViscosity::PowerLaw { nu0, index },
                bulk,
            }),
            Viscosity::Alpha { alpha, bulk } => Some(ViscosityModel {
                shear: KinematicViscosity::Alpha {
                    alpha,
                    gm: point_mass.ok_or_else(|| SetupError {
                        message: "viscosity.kind = \"alpha\" needs a point-mass gravity".into(),
                    })?,
                },
                bulk,
            }),
            Viscosity::None {} => None,
            Viscosity::SphLinear { .. } | Viscosity::Monaghan { .. } => {
                return Err(SetupError {
                    message: "the SPH artificial viscosities need [sph]; the grid solver takes \
                              viscosity.kind = \"constant\", \"power-law\" or \"alpha\""
                        .into(),
                });
            }
        };
        if viscosity.is_some() && mesh.geometry != Geometry::Polar {
            return Err(SetupError {
                message: "explicit viscosity is built for polar meshes only".into(),
            });
        }
        let scheme = Scheme::from_config(grid);
        let w = initial_primitives(scene, &mesh, point_mass, scheme.density_floor)?;
        Self::from_state(
            mesh, thermo, gamma, boundaries, point_mass, viscosity, scheme, w,
        )
    }

    /// A simulation from its parts and an initial primitive state of every cell (ghosts
    /// included: `fixed` boundaries keep those ghost values).
    #[allow(clippy::too_many_arguments)]
    pub fn from_state(
        mesh: Mesh,
        thermo: Thermo,
        gamma: f64,
        boundaries: Boundaries,
        point_mass: Option<f64>,
        viscosity: Option<ViscosityModel>,
        scheme: Scheme,
        w: Vec<Primitive>,
    ) -> Result<Self, SetupError> {
        if w.len() != mesh.len() {
            return Err(SetupError {
                message: format!(
                    "initial state has {} cells, the mesh {}",
                    w.len(),
                    mesh.len()
                ),
            });
        }
        let adiabatic = thermo.is_adiabatic();
        let (flux1, flux2) = match scheme.riemann {
            Riemann::Osher => passes_for::<Osher>(&scheme, adiabatic),
            Riemann::Hllc => passes_for::<Hllc>(&scheme, adiabatic),
            Riemann::Exact => passes_for::<Exact>(&scheme, adiabatic),
        };
        let energy_gamma = adiabatic.then_some(gamma);
        let u: Vec<Conserved> = (0..mesh.len())
            .map(|k| w[k].to_conserved(mesh.metric2[k / mesh.stride()], energy_gamma))
            .collect();
        let mut sim = Self {
            face1: vec![Conserved::default(); (mesh.n1 + 1) * mesh.n2],
            face2: vec![Conserved::default(); mesh.n1 * (mesh.n2 + 1)],
            tau_phiphi: if viscosity.is_some() {
                vec![0.0; mesh.len()]
            } else {
                Vec::new()
            },
            u0: u.clone(),
            u,
            fixed: w.clone(),
            w,
            mesh,
            thermo,
            gamma,
            boundaries,
            point_mass,
            viscosity,
            scheme,
            flux1,
            flux2,
            next_rate: 0.0,
            time: 0.0,
            steps: 0,
            floors: 0,
            pressure_floors: 0,
        };
        sim.primitives();
        sim.next_rate = sim.rate().map_err(|f| SetupError {
            message: format!("the initial state is not valid: {f}"),
        })?;
        Ok(sim)
    }

    /// Simulation time.
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Steps taken.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// The mesh.
    pub fn mesh(&self) -> &Mesh {
        &self.mesh
    }

    /// The scheme.
    pub fn scheme(&self) -> &Scheme {
        &self.scheme
    }

    /// Whether the energy equation is carried.
    pub fn is_adiabatic(&self) -> bool {
        self.thermo.is_adiabatic()
    }

    /// How many times the density floor raised a cell so far (cells × stages).
    pub fn floor_count(&self) -> u64 {
        self.floors
    }

    /// How many times the pressure floor raised a cell so far (cells × stages; adiabatic).
    pub fn pressure_floor_count(&self) -> u64 {
        self.pressure_floors
    }

    /// The time step the next step would take.
    pub fn dt_next(&self) -> f64 {
        self.scheme.courant / self.next_rate
    }

    /// Takes one step of at most `t_stop − time`.
    pub fn step_towards(&mut self, t_stop: f64) -> Result<StepReport, NumericalFailure> {
        let dt = self.dt_next().min(t_stop - self.time);
        self.step(dt)?;
        Ok(StepReport { dt })
    }

    /// Steps until `time = t_stop`, the last step shortened to land on it.
    pub fn run_until(&mut self, t_stop: f64) -> Result<(), NumericalFailure> {
        while self.time < t_stop {
            self.step_towards(t_stop)?;
        }
        Ok(())
    }

    /// Advances by `dt`, then checks the new state (and finds the next time step).
    pub fn step(&mut self, dt: f64) -> Result<(), NumericalFailure> {
        if !(dt > 0.0 && dt.is_finite()) {
            return Err(self.failure(format!("time step collapsed to {dt:.3e}"), None));
        }
        self.u0.copy_from_slice(&self.u);
        self.stage(dt, 0.0)?;
        if self.scheme.integrator == Integrator::Rk2 {
            self.primitives();
            self.stage(dt, 0.5)?;
        }
        self.primitives();
        self.time += dt;
        self.steps += 1;
        self.next_rate = self.rate()?;
        Ok(())
    }

    fn stage(&mut self, dt: f64, a: f64) -> Result<(), NumericalFailure> {
        let (sound_face, sound_cell): (&[f64], &[f64]) = match &self.thermo {
            Thermo::Isothermal { cell, face } => (face, cell),
            Thermo::Adiabatic { .. } => (&[], &[]),
        };
        let b = &self.boundaries;
        (self.flux1)(
            &self.mesh,
            &self.w,
            self.gamma,
            sound_face,
            (b.wall1(false), b.wall1(true)),
            &mut self.face1,
        );
        if self.mesh.g2 > 0 {
            (self.flux2)(
                &self.mesh,
                &self.w,
                self.gamma,
                sound_cell,
                (b.wall2(false), b.wall2(true)),
                &mut self.face2,
            );
        }
        if let Some(nu) = &self.viscosity {
            add_viscous_fluxes(
                &self.mesh,
                &self.w,
                nu,
                SoundSpeeds {
                    gamma: self.thermo.is_adiabatic().then_some(self.gamma),
                    face: sound_face,
                    cell: sound_cell,
                },
                (b.torque_free1(false), b.torque_free1(true)),
                &mut self.face1,
                &mut self.face2,
                &mut self.tau_phiphi,
            );
        }
        let sources = Sources {
            point_mass: self.point_mass,
            tau_phiphi: self.viscosity.map(|_| &self.tau_phiphi[..]),
            gamma: self.thermo.is_adiabatic().then_some(self.gamma),
        };
        let update = if self.thermo.is_adiabatic() {
            stage::<true>
        } else {
            stage::<false>
        };
        let result = update(
            &self.mesh,
            &mut self.u,
            &self.u0,
            &self.w,
            &self.face1,
            &self.face2,
            sources,
            dt,
            a,
            self.scheme.density_floor,
        );
        match result {
            Ok(floors) => {
                self.floors += floors;
                Ok(())
            }
            Err((i1, i2)) => {
                let position = self
                    .mesh
                    .cartesian_position(i1 + self.mesh.g1, i2 + self.mesh.g2);
                Err(self.failure(
                    format!(
                        "negative density after a stage of dt = {dt:.3e}: the cell lost more \
                         than its mass (time step too long for the flow?)"
                    ),
                    Some(((i1, i2), position)),
                ))
            }
        }
    }

    /// Primitives of the interior from the conserved state, then the ghosts. An adiabatic
    /// cell whose pressure falls below the floor gets the floor, and its energy with it.
    fn primitives(&mut self) {
        let mesh = &self.mesh;
        let stride = mesh.stride();
        let (g1, n1) = (mesh.g1, mesh.n1);
        let gamma = self.gamma;
        let p_floor = self.scheme.pressure_floor;
        let cell: &[f64] = match &self.thermo {
            Thermo::Isothermal { cell, .. } => cell,
            Thermo::Adiabatic { .. } => &[],
        };
        let adiabatic = self.thermo.is_adiabatic();
        let floored: u64 = self
            .w
            .par_chunks_mut(stride)
            .zip(self.u.par_chunks_mut(stride))
            .enumerate()
            .filter(|(i, _)| (g1..g1 + n1).contains(i))
            .map(|(i, (w_row, u_row))| {
                let h = mesh.metric2[i];
                let mut floored = 0;
                for j in mesh.interior2() {
                    w_row[j] = if adiabatic {
                        let mut w = u_row[j].to_primitive::<true>(h, gamma, 0.0);
                        if w.pressure < p_floor {
                            w.pressure = p_floor;
                            u_row[j] = w.to_conserved(h, Some(gamma));
                            floored += 1;
                        }
                        w
                    } else {
                        u_row[j].to_primitive::<false>(h, 0.0, cell[i])
                    };
                }
                floored
            })
            .sum();
        self.pressure_floors += floored;
        fill_ghosts(&self.mesh, &self.boundaries, &mut self.w, &self.fixed);
    }

    /// The largest signal rate, or where the state went bad.
    fn rate(&self) -> Result<f64, NumericalFailure> {
        let cell: &[f64] = match &self.thermo {
            Thermo::Isothermal { cell, .. } => cell,
            Thermo::Adiabatic { .. } => &[],
        };
        let gamma = self.thermo.is_adiabatic().then_some(self.gamma);
        max_rate(&self.mesh, &self.w, gamma, cell, self.viscosity.as_ref()).map_err(
            |(cell, what)| {
                let (x, y) = self
                    .mesh
                    .cartesian_position(cell.0 + self.mesh.g1, cell.1 + self.mesh.g2);
                self.failure(what, Some((cell, (x, y))))
            },
        )
    }

    fn failure(
        &self,
        what: String,
        cell: Option<((usize, usize), (f64, f64))>,
    ) -> NumericalFailure {
        NumericalFailure {
            time: self.time,
            step: self.steps,
            what,
            cell,
        }
    }

    /// The primitive fields of the interior, row-major `[n1][n2]`.
    pub fn fields(&self) -> Fields {
        let n = self.mesh.cells();
        let mut f = Fields {
            density: Vec::with_capacity(n),
            velocity1: Vec::with_capacity(n),
            velocity2: Vec::with_capacity(n),
            pressure: Vec::with_capacity(n),
        };
        for i in self.mesh.interior1() {
            for j in self.mesh.interior2() {
                let p = &self.w[self.mesh.index(i, j)];
                f.density.push(p.density);
                f.velocity1.push(p.velocity1);
                f.velocity2.push(p.velocity2);
                f.pressure.push(p.pressure);
            }
        }
        f
    }

    /// Totals of the conserved variables over the interior.
    pub fn totals(&self) -> Totals {
        let mut sums = [Compensated::default(); 5];
        for i in self.mesh.interior1() {
            let v = self.mesh.volume[i];
            let phi = self.point_mass.map_or(0.0, |gm| -gm / self.mesh.centre1[i]);
            for j in self.mesh.interior2() {
                let c = &self.u[self.mesh.index(i, j)];
                sums[0].add(c.density * v);
                sums[1].add(c.momentum1 * v);
                sums[2].add(c.momentum2 * v);
                sums[3].add(c.energy * v);
                sums[4].add(c.density * phi * v);
            }
        }
        Totals {
            mass: sums[0].value(),
            momentum1: sums[1].value(),
            momentum2: sums[2].value(),
            energy: sums[3].value(),
            potential_energy: sums[4].value(),
        }
    }
}

/// Neumaier's compensated sum, so that totals resolve round-off-level drifts.
#[derive(Debug, Clone, Copy, Default)]
struct Compensated {
    sum: f64,
    correction: f64,
}

impl Compensated {
    fn add(&mut self, x: f64) {
        let t = self.sum + x;
        if self.sum.abs() >= x.abs() {
            self.correction += (self.sum - t) + x;
        } else {
            self.correction += (x - t) + self.sum;
        }
        self.sum = t;
    }

    fn value(&self) -> f64 {
        self.sum + self.correction
    }
}
