//! Reading a scene and checking every value against its valid range.

use std::path::Path;

use crate::error::{SceneError, SceneProblem};
use crate::grid::{Boundary, CourantRule, DampingConfig, GridConfig, MeshConfig};
use crate::overrides;
use crate::schema::{Disk, EosKind, Gravity, Scene, SphConfig, Viscosity};
use crate::solver::Solver;

impl Scene {
    /// Reads, overrides and validates the scene in `path` (a scene with one solver table;
    /// [`Scene::from_path_for`] picks one of two).
    ///
    /// `overrides` are `dotted.key=value` strings (the CLI's `--set`), applied before the
    /// document is typed so that they are validated like the file's own keys.
    pub fn from_path(path: &Path, overrides: &[String]) -> Result<Scene, SceneError> {
        Scene::from_path_for(path, overrides, None)
    }

    /// Reads, overrides and validates the scene in `path` as the scene of `solver` (see
    /// [`Scene::parse_for`]).
    pub fn from_path_for(
        path: &Path,
        overrides: &[String],
        solver: Option<Solver>,
    ) -> Result<Scene, SceneError> {
        let file = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| {
            SceneError::single(&file, "", "", &format!("cannot read the scene file: {e}"))
        })?;
        let mut scene = Scene::parse_for(&text, &file, overrides, solver)?;
        // A snapshot named by a relative path lies beside the scene file.
        if let Disk::Snapshot { file: snapshot } = &mut scene.disk {
            let given = Path::new(snapshot.as_str());
            if given.is_relative() {
                if let Some(dir) = path.parent() {
                    *snapshot = dir.join(given).display().to_string();
                }
            }
        }
        Ok(scene)
    }

    /// Parses, overrides and validates scene text with one solver table; `file` names its
    /// origin in errors.
    pub fn parse(text: &str, file: &str, overrides: &[String]) -> Result<Scene, SceneError> {
        Scene::parse_for(text, file, overrides, None)
    }

    /// The solver tables (`[grid]`, `[sph]`) that scene text holds, in [`Solver::ALL`]
    /// order.
    pub fn solver_tables(text: &str, file: &str) -> Result<Vec<Solver>, SceneError> {
        let doc: toml::Table = text
            .parse()
            .map_err(|e: toml::de::Error| toml_error(file, &e.to_string()))?;
        Ok(Solver::ALL
            .into_iter()
            .filter(|s| doc.contains_key(s.key()))
            .collect())
    }

    /// Parses, overrides and validates scene text as the scene of `solver`.
    ///
    /// A scene that holds both `[grid]` and `[sph]` is read as the named solver's: the other
    /// table is dropped after the overrides, and every problem is reported against
    /// `FILE (--solver NAME)`, so a key that solver cannot honour is refused for it alone.
    /// `None` takes a scene's only solver and is refused for a scene that holds both; a
    /// solver whose table is absent is refused, and so is an override that would add a solver
    /// table the file does not hold.
    pub fn parse_for(
        text: &str,
        file: &str,
        overrides: &[String],
        solver: Option<Solver>,
    ) -> Result<Scene, SceneError> {
        let held = Scene::solver_tables(text, file)?;
        let tables = held
            .iter()
            .map(|s| format!("[{s}]"))
            .collect::<Vec<_>>()
            .join(" and ");
        let projected = match solver {
            Some(s) if !held.contains(&s) => {
                return Err(SceneError::single(
                    file,
                    "--solver",
                    s.key(),
                    &format!(
                        "a solver whose table the scene holds (it holds {})",
                        if held.is_empty() {
                            "neither [grid] nor [sph]"
                        } else {
                            &tables
                        }
                    ),
                ));
            }
            Some(s) if held.len() == 2 => Some(s),
            None if held.len() == 2 => {
                return Err(SceneError::single(
                    file,
                    "",
                    "",
                    "this scene holds [grid] and [sph]: name the solver of a run with \
                     --solver grid or --solver sph (`roche compare` runs both)",
                ));
            }
            _ => None,
        };
        let origin = match projected {
            Some(s) => format!("{file} (--solver {s})"),
            None => file.to_owned(),
        };
        let mut set = Vec::new();
        let mut typed = if overrides.is_empty() {
            // Deserialising from the text keeps line and column in the error message.
            toml::from_str::<Scene>(text).map_err(|e| toml_error(file, &e.to_string()))?
        } else {
            let mut doc: toml::Table = text
                .parse()
                .map_err(|e: toml::de::Error| toml_error(file, &e.to_string()))?;
            set = overrides::apply(&mut doc, overrides, file)?;
            if let Some(added) = Solver::ALL
                .into_iter()
                .find(|s| doc.contains_key(s.key()) && !held.contains(s))
            {
                let key = set
                    .iter()
                    .find(|k| k.split('.').next() == Some(added.key()))
                    .map_or(added.key(), String::as_str);
                return Err(SceneError {
                    file: file.to_owned(),
                    problems: vec![SceneProblem {
                        key: key.to_owned(),
                        value: String::new(),
                        valid: format!(
                            "a key of a table the scene holds ({tables}): the scene has no [{added}]"
                        ),
                        from_command_line: true,
                    }],
                });
            }
            toml::Value::Table(doc)
                .try_into()
                .map_err(|e: toml::de::Error| {
                    toml_error(
                        file,
                        &format!("{} (after the --set overrides)", e.message()),
                    )
                })?
        };
        // Each solver realises the L1 stream its own way: a scene with both tables gives both
        // realisations, and each solver's run drops the other's keys (the shared ones, and
        // stream.sound_speed, which SPH cannot honour, stay).
        match projected {
            Some(Solver::Grid) => {
                typed.sph = None;
                if let Some(s) = &mut typed.stream {
                    s.mdot = None;
                    s.particle_mass = None;
                    s.particles = None;
                    s.spread = None;
                    s.offset = None;
                }
            }
            Some(Solver::Sph) => {
                typed.grid = None;
                if let Some(s) = &mut typed.stream {
                    s.density = None;
                    s.width_degrees = None;
                }
            }
            None => {}
        }
        typed.validate(&origin).map(|()| typed).map_err(|mut err| {
            for p in &mut err.problems {
                p.from_command_line = set.contains(&p.key);
            }
            err
        })
    }

    /// Checks every value against its valid range; lists all problems found.
    pub fn validate(&self, file: &str) -> Result<(), SceneError> {
        let mut c = Checker::default();
        let name_ok = !self.name.is_empty()
            && self
                .name
                .chars()
                .all(|ch| ch.is_ascii_alphanumeric() || ch == '-' || ch == '_' || ch == '.');
        c.require(
            name_ok,
            "name",
            &format!("{:?}", self.name),
            "a non-empty name of letters, digits, '-', '_' and '.'",
        );

        match self.gravity {
            Gravity::PointMass { gm } => c.positive("gravity.gm", gm),
            Gravity::Binary {
                q,
                ref tidal_modes,
                tide_ramp,
            } => {
                c.within("gravity.q", q, 1e-3, true, 20.0, "in [0.001, 20]");
                if let Some(tau) = tide_ramp {
                    c.positive("gravity.tide_ramp", tau);
                }
                if let Some(modes) = tidal_modes {
                    c.require(
                        !modes.is_empty() && modes.iter().all(|&m| m <= 64),
                        "gravity.tidal_modes",
                        &format!("{modes:?}"),
                        "a non-empty list of orders m in 0..=64 (omit the key for the whole field)",
                    );
                }
            }
            Gravity::None {} => {}
        }
        self.check_disk(&mut c);
        self.check_stream(&mut c);
        self.check_source(&mut c);
        self.check_eos(&mut c);
        self.check_viscosity(&mut c);

        match (&self.sph, &self.grid) {
            (None, None) => c.require(
                false,
                "sph",
                "",
                "a solver section is required: [sph] or [grid]",
            ),
            (Some(_), Some(_)) => c.require(
                false,
                "grid",
                "",
                "one solver per run: a scene file may hold both [sph] and [grid], and is then \
                 read for one of them (--solver)",
            ),
            (Some(sph), None) => self.check_sph(sph, &mut c),
            (None, Some(grid)) => self.check_grid(grid, &mut c),
        }

        c.require(
            self.drift() == crate::schema::Drift::None || self.drift_viscosity().is_some(),
            "disk.drift",
            "\"viscous\"",
            "\"none\" unless the scene has a constant viscosity or disk.drift_viscosity (the drift uses its ν)",
        );
        if let Disk::GaussianRing {
            drift_viscosity: Some(nu),
            drift,
            ..
        }
        | Disk::PowerLaw {
            drift_viscosity: Some(nu),
            drift,
            ..
        } = self.disk
        {
            c.positive("disk.drift_viscosity", nu);
            c.require(
                drift == crate::schema::Drift::Viscous,
                "disk.drift_viscosity",
                &nu.to_string(),
                "absent unless disk.drift = \"viscous\"",
            );
        }

        c.positive("run.t_end", self.run.t_end);
        let d = &self.diagnostics;
        if let Some(t0) = d.average_from {
            c.require(
                t0.is_finite() && (0.0..self.run.t_end).contains(&t0),
                "diagnostics.average_from",
                &t0.to_string(),
                &format!("a time in [0, run.t_end = {})", self.run.t_end),
            );
        }
        c.require(
            d.edge_fraction > 0.0 && d.edge_fraction < 1.0,
            "diagnostics.edge_fraction",
            &d.edge_fraction.to_string(),
            "a number in (0, 1)",
        );
        if let Some([r1, r2]) = d.annulus {
            c.require(
                r1 > 0.0 && r2 > r1 && r2.is_finite(),
                "diagnostics.annulus",
                &format!("[{r1}, {r2}]"),
                "[r1, r2] with 0 < r1 < r2",
            );
        }
        if let Some([t0, t1]) = d.transient_window {
            c.require(
                t0.is_finite() && t0 >= 0.0 && t1 > t0 && t1 <= self.run.t_end,
                "diagnostics.transient_window",
                &format!("[{t0}, {t1}]"),
                &format!(
                    "[t0, t1] with 0 <= t0 < t1 <= run.t_end = {}",
                    self.run.t_end
                ),
            );
        }
        if let Some(nu) = d.reference_viscosity {
            c.positive("diagnostics.reference_viscosity", nu);
        }
        if let Some(n) = d.reference_index {
            c.within(
                "diagnostics.reference_index",
                n,
                -4.0,
                true,
                1.9,
                "in [-4, 1.9]",
            );
        }
        if let Some(n) = d.n_r {
            c.within_usize("diagnostics.n_r", n, 4, 1000);
        }
        if let Some(n) = d.n_phi {
            c.within_usize("diagnostics.n_phi", n, 18, 4096);
        }
        c.within_usize("run.snapshots", self.run.snapshots, 1, 100_000);
        c.require(
            self.run.max_steps >= 1,
            "run.max_steps",
            &self.run.max_steps.to_string(),
            "an integer >= 1",
        );
        if let Some(dir) = &self.output.dir {
            c.require(
                !dir.trim().is_empty(),
                "output.dir",
                &format!("{dir:?}"),
                "a non-empty path",
            );
        }
        c.finish(file)
    }
}

impl Scene {
    fn check_stream(&self, c: &mut Checker) {
        let Some(stream) = &self.stream else {
            return;
        };
        c.require(
            matches!(self.gravity, Gravity::Binary { .. }),
            "stream",
            "[stream]",
            "a binary (gravity.kind = \"binary\"): the stream enters through L1",
        );
        c.positive("stream.speed", stream.speed);
        if let Some(cs) = stream.sound_speed {
            c.positive("stream.sound_speed", cs);
        }
        if self.sph.is_some() {
            self.check_sph_stream(stream, c);
            return;
        }
        // The grid's inflow sector.
        match stream.density {
            Some(d) => c.positive("stream.density", d),
            None => c.require(
                false,
                "stream.density",
                "(absent)",
                "a number > 0: the surface density of the grid's inflow sector",
            ),
        }
        match stream.width_degrees {
            Some(w) => c.within("stream.width_degrees", w, 0.0, false, 90.0, "in (0, 90]"),
            None => c.require(
                false,
                "stream.width_degrees",
                "(absent)",
                "a number in (0, 90]: the full width of the grid's inflow sector",
            ),
        }
        for (key, given) in [
            ("stream.mdot", stream.mdot.map(|v| v.to_string())),
            (
                "stream.particle_mass",
                stream.particle_mass.map(|v| v.to_string()),
            ),
            ("stream.particles", stream.particles.map(|v| v.to_string())),
            ("stream.spread", stream.spread.map(|v| v.to_string())),
            ("stream.offset", stream.offset.map(|v| v.to_string())),
        ] {
            if let Some(value) = given {
                c.require(
                    false,
                    key,
                    &value,
                    "absent for a grid run (an SPH stream key; the grid's inflow is set by \
                     stream.density, stream.speed and stream.width_degrees)",
                );
            }
        }
        c.require(
            self.eos.kind != EosKind::Adiabatic
                || stream.sound_speed.or(self.eos.sound_speed).is_some(),
            "stream.sound_speed",
            "(absent)",
            "a sound speed > 0 for an adiabatic stream (here or eos.sound_speed)",
        );
    }

    /// The Keplerian source: SPH only, `mdot`, an annulus inside the primary's lobe, one of
    /// `particle_mass` / `particles`.
    fn check_source(&self, c: &mut Checker) {
        let Some(source) = &self.source else {
            return;
        };
        c.require(
            self.sph.is_some(),
            "source",
            "[source]",
            "an SPH scene (an [sph] section): the grid has no Keplerian source",
        );
        c.positive("source.mdot", source.mdot);
        let outer = match self.gravity {
            Gravity::Binary { q, .. } => roche_potential::Binary::new(q).map_or(1.0, |b| b.l1()),
            _ => f64::INFINITY,
        };
        c.within(
            "source.radius",
            source.radius,
            0.0,
            false,
            outer,
            &format!("in (0, {outer:.4}] (the primary's L1 distance in a binary)"),
        );
        c.require(
            source.half_width.is_finite()
                && source.half_width >= 0.0
                && source.half_width < source.radius
                && source.radius + source.half_width <= outer,
            "source.half_width",
            &source.half_width.to_string(),
            "in [0, source.radius), with source.radius + source.half_width inside L1",
        );
        c.particle_mass("source", source.particle_mass, source.particles);
    }

    /// The SPH stream: `mdot`, one of `particle_mass` / `particles`, `spread`, `offset`.
    fn check_sph_stream(&self, stream: &crate::schema::Stream, c: &mut Checker) {
        match stream.mdot {
            Some(m) => c.positive("stream.mdot", m),
            None => c.require(
                false,
                "stream.mdot",
                "(absent)",
                "a number > 0: the mass transfer rate of the SPH stream (mass per time)",
            ),
        }
        c.particle_mass("stream", stream.particle_mass, stream.particles);
        if let Some(w) = stream.spread {
            c.within("stream.spread", w, 0.0, true, 0.1, "in [0, 0.1]");
        }
        if let Some(d) = stream.offset {
            c.within("stream.offset", d, 0.0, false, 0.1, "in (0, 0.1]");
        }
        for (key, given) in [
            ("stream.density", stream.density),
            ("stream.width_degrees", stream.width_degrees),
            ("stream.sound_speed", stream.sound_speed),
        ] {
            if let Some(v) = given {
                c.require(
                    false,
                    key,
                    &v.to_string(),
                    "absent for an SPH run (a grid stream key; SPH particles are injected at \
                     stream.mdot with the gas's eos.sound_speed)",
                );
            }
        }
    }

    fn check_disk(&self, c: &mut Checker) {
        match self.disk {
            Disk::GaussianRing {
                sigma0,
                r0,
                width,
                truncate,
                ..
            } => {
                c.positive("disk.sigma0", sigma0);
                c.positive("disk.r0", r0);
                c.positive("disk.width", width);
                c.within("disk.truncate", truncate, 0.0, false, 20.0, "in (0, 20]");
                c.require(
                    !(r0 > 0.0 && width > 0.0) || r0 - truncate * width > 0.0,
                    "disk.truncate",
                    &truncate.to_string(),
                    &format!(
                        "r0 - truncate * width must stay > 0, i.e. truncate < {}",
                        r0 / width
                    ),
                );
            }
            Disk::PowerLaw {
                sigma0,
                r_in,
                r_out,
                index,
                eccentricity,
                ..
            } => {
                c.positive("disk.sigma0", sigma0);
                c.positive("disk.r_in", r_in);
                c.require(
                    r_out.is_finite() && r_out > r_in,
                    "disk.r_out",
                    &r_out.to_string(),
                    &format!("a number > disk.r_in = {r_in}"),
                );
                c.within("disk.index", index, -10.0, true, 10.0, "in [-10, 10]");
                if let Some(e) = eccentricity {
                    c.require(
                        e.is_finite() && (0.0..0.5).contains(&e),
                        "disk.eccentricity",
                        &e.to_string(),
                        "in [0, 0.5)",
                    );
                }
            }
            Disk::SteadyAccretion { mdot, r_in, alpha } => {
                c.positive("disk.mdot", mdot);
                c.positive("disk.r_in", r_in);
                match alpha {
                    Some(a) => c.within("disk.alpha", a, 0.0, false, 10.0, "in (0, 10]"),
                    None => c.require(
                        self.steady_accretion_alpha().is_some(),
                        "disk.alpha",
                        "(absent)",
                        "a number in (0, 10]: the alpha the steady state is built for (needed unless viscosity.kind = \"alpha\")",
                    ),
                }
                c.require(
                    self.grid.is_some(),
                    "disk.profile",
                    "\"steady-accretion\"",
                    "a grid run (the steady alpha-disk is the grid's; the SPH solver lays \"gaussian-ring\" and \"power-law\" disks)",
                );
                c.require(
                    matches!(
                        self.gravity,
                        Gravity::PointMass { .. } | Gravity::Binary { .. }
                    ),
                    "gravity.kind",
                    "\"none\"",
                    "\"point-mass\" or \"binary\" for disk.profile = \"steady-accretion\" (nu = alpha c^2 / Omega_K needs Omega_K)",
                );
                c.require(
                    self.eos.kind != EosKind::Adiabatic,
                    "eos.kind",
                    "\"adiabatic\"",
                    "\"isothermal\" or \"locally-isothermal\" for disk.profile = \"steady-accretion\" (the steady state needs a fixed c(r))",
                );
            }
            Disk::Empty {} => c.require(
                self.stream.is_some() || self.source.is_some(),
                "disk.profile",
                "\"empty\"",
                "a profile with gas, unless a [stream] or [source] feeds the run (an empty disk needs mass injection)",
            ),
            Disk::Snapshot { ref file } => {
                c.require(
                    !file.trim().is_empty(),
                    "disk.file",
                    &format!("{file:?}"),
                    "the path of a grid snapshot (snap-NNNN.nc of a run on the same mesh)",
                );
                c.require(
                    self.grid.is_some(),
                    "disk.profile",
                    "\"snapshot\"",
                    "a grid run (the SPH solver lays its own particles)",
                );
            }
            Disk::Uniform {
                density,
                velocity_x,
                velocity_y,
            } => {
                c.positive("disk.density", density);
                c.finite("disk.velocity_x", velocity_x);
                c.finite("disk.velocity_y", velocity_y);
            }
            Disk::Hydrostatic { sigma0, r0 } => {
                c.positive("disk.sigma0", sigma0);
                c.positive("disk.r0", r0);
                c.require(
                    self.eos.kind != EosKind::LocallyIsothermal,
                    "eos.kind",
                    "\"locally-isothermal\"",
                    "\"isothermal\" or \"adiabatic\" for disk.profile = \"hydrostatic\" (gas at \
                     rest with a temperature c(r)^2 that varies with r balances no \
                     non-axisymmetric potential: grad P / Sigma is then not a gradient)",
                );
            }
            Disk::AcousticMode {
                density,
                amplitude,
                m,
                radial_order,
            } => {
                c.positive("disk.density", density);
                c.within("disk.amplitude", amplitude, 0.0, false, 0.01, "in (0, 0.01]");
                c.within_usize("disk.m", m, 0, 32);
                c.within_usize("disk.radial_order", radial_order, 1, 16);
                c.require(
                    matches!(self.gravity, Gravity::None {}),
                    "gravity.kind",
                    &format!("{:?}", self.gravity),
                    "\"none\" for an acoustic mode (the exact mode is that of gas at rest without gravity)",
                );
                c.require(
                    matches!(self.viscosity, Viscosity::None {}),
                    "viscosity.kind",
                    &viscosity_name(&self.viscosity),
                    "\"none\" for an acoustic mode (the exact mode is inviscid)",
                );
                c.require(
                    self.eos.kind != EosKind::LocallyIsothermal,
                    "eos.kind",
                    "\"locally-isothermal\"",
                    "\"isothermal\" or \"adiabatic\" for an acoustic mode (one sound speed everywhere)",
                );
                // (The SPH solver's own check refuses the profile.)
                match self.grid.as_ref().map(|g| &g.mesh) {
                    Some(MeshConfig::Polar { inner, outer, .. }) => {
                        for (key, b) in [("grid.mesh.inner", inner), ("grid.mesh.outer", outer)] {
                            c.require(
                                *b == Boundary::Reflecting,
                                key,
                                &format!("{b:?}"),
                                "\"reflecting\" for an acoustic mode (the mode fits between walls)",
                            );
                        }
                    }
                    Some(MeshConfig::Cartesian { .. }) => c.require(
                        false,
                        "grid.mesh.kind",
                        "\"cartesian\"",
                        "\"polar\" for an acoustic mode (a mode of an annulus)",
                    ),
                    None => {}
                }
            }
            Disk::ShockTube { left, right, x0 } => {
                for (side, state) in [("left", left), ("right", right)] {
                    let ok = state[0].is_finite()
                        && state[0] > 0.0
                        && state[1].is_finite()
                        && state[2].is_finite()
                        && state[2] > 0.0;
                    c.require(
                        ok,
                        &format!("disk.{side}"),
                        &format!("{state:?}"),
                        "[density > 0, velocity, pressure > 0]",
                    );
                }
                c.finite("disk.x0", x0);
            }
        }
    }

    fn check_eos(&self, c: &mut Checker) {
        let shock_tube = matches!(self.disk, Disk::ShockTube { .. });
        match self.eos.sound_speed {
            Some(v) => c.positive("eos.sound_speed", v),
            None => c.require(
                shock_tube,
                "eos.sound_speed",
                "(missing)",
                "a number > 0 (only a shock tube, which gives its pressures, goes without)",
            ),
        }
        let gamma = self.eos.gamma;
        let index = self.eos.sound_speed_index;
        let none = |v: Option<f64>| v.map_or("(none)".to_string(), |v| v.to_string());
        match self.eos.kind {
            EosKind::Isothermal | EosKind::LocallyIsothermal => c.require(
                gamma.is_none(),
                "eos.gamma",
                &none(gamma),
                "no value: gamma applies only to kind = \"adiabatic\"",
            ),
            EosKind::Adiabatic => match gamma {
                Some(g) => c.within("eos.gamma", g, 1.0, false, 3.0, "in (1, 3]"),
                None => c.require(false, "eos.gamma", "(missing)", "a number in (1, 3]"),
            },
        }
        match self.eos.kind {
            EosKind::LocallyIsothermal => {
                if let Some(q) = index {
                    c.within("eos.sound_speed_index", q, -2.0, true, 2.0, "in [-2, 2]");
                }
            }
            EosKind::Isothermal | EosKind::Adiabatic => c.require(
                index.is_none(),
                "eos.sound_speed_index",
                &none(index),
                "no value: the index applies only to kind = \"locally-isothermal\"",
            ),
        }
        c.require(
            self.eos.kind == EosKind::Adiabatic || !shock_tube,
            "eos.kind",
            &format!("{:?}", self.eos.kind),
            "\"adiabatic\" for a shock tube (its states give pressures)",
        );
    }

    fn check_viscosity(&self, c: &mut Checker) {
        match self.viscosity {
            Viscosity::SphLinear { zeta, eta } => {
                c.positive("viscosity.zeta", zeta);
                c.within("viscosity.eta", eta, 0.0, false, 1.0, "in (0, 1]");
            }
            Viscosity::Monaghan { zeta, beta, eta } => {
                c.monaghan("viscosity", zeta, beta, eta);
            }
            Viscosity::Constant { nu, bulk } => {
                c.positive("viscosity.nu", nu);
                c.within("viscosity.bulk", bulk, 0.0, true, 10.0, "in [0, 10]");
            }
            Viscosity::PowerLaw {
                nu0,
                index,
                radius,
                bulk,
            } => {
                c.positive("viscosity.nu0", nu0);
                c.positive("viscosity.radius", radius);
                c.within("viscosity.index", index, -4.0, true, 4.0, "in [-4, 4]");
                c.within("viscosity.bulk", bulk, 0.0, true, 10.0, "in [0, 10]");
            }
            Viscosity::Alpha { alpha, bulk } => {
                c.within("viscosity.bulk", bulk, 0.0, true, 10.0, "in [0, 10]");
                c.within("viscosity.alpha", alpha, 0.0, false, 10.0, "in (0, 10]");
                c.require(
                    matches!(
                        self.gravity,
                        Gravity::PointMass { .. } | Gravity::Binary { .. }
                    ),
                    "viscosity.kind",
                    "\"alpha\"",
                    "a point-mass or binary gravity for alpha (nu = alpha c^2 / Omega_K needs Omega_K)",
                );
            }
            Viscosity::None {} => {}
        }
    }

    fn check_sph(&self, sph: &SphConfig, c: &mut Checker) {
        c.within_usize("sph.particles", sph.particles, 1, 100_000_000);
        c.within_usize("sph.rings", sph.rings, 1, sph.particles.max(1));
        c.positive("sph.h", sph.h);
        c.within("sph.h_factor", sph.h_factor, 0.5, true, 5.0, "in [0.5, 5]");
        if let Some(h_max) = sph.h_max {
            c.require(
                h_max.is_finite() && h_max >= sph.h,
                "sph.h_max",
                &h_max.to_string(),
                &format!("a finite length >= sph.h = {}", sph.h),
            );
        }
        if let Some(s) = sph.shock_capturing {
            c.require(
                self.viscosity == Viscosity::None {},
                "sph.shock_capturing",
                "[sph.shock_capturing]",
                "absent unless viscosity.kind = \"none\": the SPH solver carries one pair term, \
                 a physical viscosity's or the shock capturing",
            );
            c.monaghan("sph.shock_capturing", s.zeta, s.beta, s.eta);
        }
        c.within("sph.courant", sph.courant, 0.0, false, 1.0, "in (0, 1]");
        c.within(
            "sph.force_factor",
            sph.force_factor,
            0.0,
            false,
            1.0,
            "in (0, 1]",
        );
        c.require(
            matches!(
                self.gravity,
                Gravity::PointMass { .. } | Gravity::Binary { .. }
            ),
            "gravity.kind",
            "\"none\"",
            "\"point-mass\" or \"binary\" for the SPH solver",
        );
        if let Some(ra) = sph.accretion_radius {
            c.within("sph.accretion_radius", ra, 0.0, false, 0.5, "in (0, 0.5]");
        }
        if let Some(ro) = sph.outer_radius {
            let ra = sph.accretion_radius.unwrap_or(0.0);
            c.require(
                ro.is_finite() && ro > ra,
                "sph.outer_radius",
                &ro.to_string(),
                &format!("a number > sph.accretion_radius = {ra}"),
            );
        }
        if matches!(self.disk, Disk::Hydrostatic { .. }) {
            c.require(
                false,
                "disk.profile",
                "\"hydrostatic\"",
                "\"gaussian-ring\" or \"power-law\" for the SPH solver (a hydrostatic \
                 atmosphere at rest is a grid problem: [grid] in place of [sph]; the SPH solver \
                 lays rings of particles on circular orbits)",
            );
        } else {
            c.require(
                matches!(
                    self.disk,
                    Disk::GaussianRing { .. } | Disk::PowerLaw { .. } | Disk::Empty {}
                ),
                "disk.profile",
                &profile_name(&self.disk),
                "\"gaussian-ring\" or \"power-law\" for the SPH solver",
            );
        }
        c.require(
            self.eos.kind == EosKind::Isothermal,
            "eos.kind",
            &format!("{:?}", self.eos.kind),
            "\"isothermal\" for the SPH solver",
        );
        if let Viscosity::Constant { bulk, .. }
        | Viscosity::PowerLaw { bulk, .. }
        | Viscosity::Alpha { bulk, .. } = self.viscosity
        {
            c.require(
                (bulk - SPH_LINEAR_BULK).abs() <= 1e-12,
                "viscosity.bulk",
                &bulk.to_string(),
                "5/3 (1.6666666666666667) for the SPH solver: its linear pair term carries the \
                 bulk viscosity of nu [lap v + 2 grad div v] (Murray 1996, eq. 6) and no other",
            );
        }
    }

    fn check_grid(&self, grid: &GridConfig, c: &mut Checker) {
        if let Gravity::Binary {
            tide_ramp: Some(tau),
            ..
        } = self.gravity
        {
            c.require(
                false,
                "gravity.tide_ramp",
                &tau.to_string(),
                "absent with [grid]: the grid solver switches the tide on at t = 0 (the ramp is SPH's)",
            );
        }
        match grid.courant_rule {
            CourantRule::Sum => {
                c.within("grid.courant", grid.courant, 0.0, false, 1.0, "in (0, 1]");
            }
            CourantRule::Largest => c.within(
                "grid.courant",
                grid.courant,
                0.0,
                false,
                0.5,
                "in (0, 0.5] with grid.courant_rule = \"largest\"",
            ),
        }
        if grid.integrator == crate::grid::Integrator::Rk1
            && grid.reconstruction == crate::grid::Reconstruction::Plm
        {
            // Forward Euler on the limited linear reconstruction is TVD only while the Courant
            // number, summed over the two directions, is at most 1/(1 + ψ_max/2) = 1/2 for a
            // limiter bounded by ψ_max = 2 (Harten 1983, J. Comput. Phys. 49, 357, Lemma 2.2).
            let limit = match grid.courant_rule {
                CourantRule::Sum => 0.5,
                CourantRule::Largest => 0.25,
            };
            c.require(
                grid.courant <= limit,
                "grid.courant",
                &grid.courant.to_string(),
                &format!(
                    "at most {limit} with grid.integrator = \"rk1\" and reconstruction = \"plm\" \
                     (forward Euler on the limited linear reconstruction is stable, TVD, only to \
                     a summed Courant number of 1/2; rk2 allows the full range)"
                ),
            );
        }
        c.positive("grid.density_floor", grid.density_floor);
        c.positive("grid.pressure_floor", grid.pressure_floor);
        let polar = matches!(grid.mesh, MeshConfig::Polar { .. });
        match grid.mesh {
            MeshConfig::Polar {
                n_r,
                n_phi,
                r_in,
                r_out,
                inner,
                outer,
                ..
            } => {
                c.within_usize("grid.mesh.n_r", n_r, 1, 1_000_000);
                c.within_usize("grid.mesh.n_phi", n_phi, 1, 1_000_000);
                c.positive("grid.mesh.r_in", r_in);
                c.require(
                    r_out.is_finite() && r_out > r_in,
                    "grid.mesh.r_out",
                    &r_out.to_string(),
                    &format!("a number > grid.mesh.r_in = {r_in}"),
                );
                for (key, b) in [("grid.mesh.inner", inner), ("grid.mesh.outer", outer)] {
                    c.require(
                        b != Boundary::Periodic,
                        key,
                        "\"periodic\"",
                        "\"reflecting\", \"outflow\", \"fixed\" or \"zero-torque\" (phi is always periodic)",
                    );
                    // A fixed edge would hold the eccentric start's velocities in its ghost
                    // cells for ever: a pattern fixed in the frame, not a seed.
                    c.require(
                        b != Boundary::Fixed || self.initial_eccentricity() == 0.0,
                        key,
                        "\"fixed\"",
                        "\"reflecting\", \"outflow\" or \"zero-torque\" with disk.eccentricity > 0",
                    );
                }
            }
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
            } => {
                c.within_usize("grid.mesh.n_x", n_x, 1, 100_000_000);
                c.within_usize("grid.mesh.n_y", n_y, 1, 1_000_000);
                c.finite("grid.mesh.x_min", x_min);
                c.finite("grid.mesh.y_min", y_min);
                c.require(
                    x_max.is_finite() && x_max > x_min,
                    "grid.mesh.x_max",
                    &x_max.to_string(),
                    &format!("a number > grid.mesh.x_min = {x_min}"),
                );
                c.require(
                    y_max.is_finite() && y_max > y_min,
                    "grid.mesh.y_max",
                    &y_max.to_string(),
                    &format!("a number > grid.mesh.y_min = {y_min}"),
                );
                for (lo_key, lo, hi_key, hi) in [
                    ("grid.mesh.x_lower", x_lower, "grid.mesh.x_upper", x_upper),
                    ("grid.mesh.y_lower", y_lower, "grid.mesh.y_upper", y_upper),
                ] {
                    c.require(
                        (lo == Boundary::Periodic) == (hi == Boundary::Periodic),
                        hi_key,
                        &format!("{hi:?}"),
                        &format!("\"periodic\" on both edges or neither ({lo_key} = {lo:?})"),
                    );
                    for (key, b) in [(lo_key, lo), (hi_key, hi)] {
                        c.require(
                            b != Boundary::ZeroTorque,
                            key,
                            "\"zero-torque\"",
                            "\"periodic\", \"reflecting\", \"outflow\" or \"fixed\" (zero-torque is a polar disk edge)",
                        );
                    }
                }
            }
        }
        let disk_profile = matches!(
            self.disk,
            Disk::GaussianRing { .. }
                | Disk::PowerLaw { .. }
                | Disk::Hydrostatic { .. }
                | Disk::SteadyAccretion { .. }
        );
        c.require(
            polar || !disk_profile,
            "disk.profile",
            &profile_name(&self.disk),
            "\"uniform\" or \"shock-tube\" on a Cartesian mesh (disks and atmospheres need grid.mesh.kind = \"polar\")",
        );
        c.require(
            !polar || !matches!(self.disk, Disk::ShockTube { .. }),
            "disk.profile",
            "\"shock-tube\"",
            "a Cartesian mesh for a shock tube (grid.mesh.kind = \"cartesian\")",
        );
        c.require(
            polar || matches!(self.gravity, Gravity::None {}),
            "gravity.kind",
            &format!("{:?}", self.gravity),
            "\"none\" on a Cartesian mesh (the point mass sits at the centre of a polar mesh)",
        );
        c.require(
            polar || self.eos.kind != EosKind::LocallyIsothermal,
            "eos.kind",
            "\"locally-isothermal\"",
            "\"isothermal\" or \"adiabatic\" on a Cartesian mesh (c(r) is a function of radius)",
        );
        c.require(
            self.eos.pressure,
            "eos.pressure",
            "false",
            "true for the grid solver (a Godunov scheme needs a pressure; a cold disk takes a small sound_speed)",
        );
        c.require(
            !disk_profile
                || matches!(
                    self.gravity,
                    Gravity::PointMass { .. } | Gravity::Binary { .. }
                ),
            "gravity.kind",
            "\"none\"",
            "\"point-mass\" or \"binary\" for a disk profile (a disk needs something to orbit, an atmosphere a potential to settle in)",
        );
        if let (Gravity::Binary { .. }, MeshConfig::Polar { r_out, .. }) =
            (&self.gravity, &grid.mesh)
        {
            c.require(
                *r_out < 1.0,
                "grid.mesh.r_out",
                &r_out.to_string(),
                "< 1 for a binary (the mesh is centred on the primary; the secondary is at distance 1)",
            );
        }
        if let (Some(_), MeshConfig::Polar { outer, .. }) = (&self.stream, &grid.mesh) {
            c.require(
                matches!(outer, Boundary::Absorbing | Boundary::Outflow),
                "grid.mesh.outer",
                &format!("{outer:?}"),
                "\"absorbing\" or \"outflow\" with a [stream] (the stream enters through the outer edge)",
            );
        }
        if grid.orbital_advection {
            let spins = matches!(grid.mesh, MeshConfig::Polar { n_phi, .. } if n_phi > 1);
            c.require(
                spins
                    && matches!(
                        self.gravity,
                        Gravity::PointMass { .. } | Gravity::Binary { .. }
                    ),
                "grid.orbital_advection",
                "true",
                "false unless the mesh is polar with n_phi > 1 and the gravity has a central mass",
            );
        }
        if let Some(damping) = &grid.damping {
            self.check_damping(damping, &grid.mesh, c);
        }
        match self.viscosity {
            Viscosity::SphLinear { .. } | Viscosity::Monaghan { .. } => c.require(
                false,
                "viscosity.kind",
                &viscosity_name(&self.viscosity),
                "\"constant\", \"power-law\", \"alpha\" or \"none\" for the grid solver (the SPH forms need [sph])",
            ),
            Viscosity::Constant { .. } | Viscosity::PowerLaw { .. } | Viscosity::Alpha { .. } => {
                c.require(
                    polar,
                    "viscosity.kind",
                    &viscosity_name(&self.viscosity),
                    "\"none\" on a Cartesian mesh (explicit viscosity is built for polar meshes)",
                )
            }
            Viscosity::None {} => {}
        }
    }

    fn check_damping(&self, damping: &DampingConfig, mesh: &MeshConfig, c: &mut Checker) {
        let MeshConfig::Polar { r_in, r_out, .. } = *mesh else {
            c.require(
                false,
                "grid.damping",
                "a [grid.damping] section",
                "no [grid.damping] on a Cartesian mesh (the zones lie against the radial edges of a polar mesh)",
            );
            return;
        };
        c.require(
            matches!(
                self.gravity,
                Gravity::PointMass { .. } | Gravity::Binary { .. }
            ),
            "grid.damping",
            "a [grid.damping] section",
            "no [grid.damping] without a central mass (its time is the orbital period at the edge)",
        );
        c.require(
            damping.inner_radius.is_some() || damping.outer_radius.is_some(),
            "grid.damping",
            "a section with neither inner_radius nor outer_radius",
            "inner_radius, outer_radius or both",
        );
        c.positive("grid.damping.timescale", damping.timescale);
        if let Some(inner) = damping.inner_radius {
            let hi = damping.outer_radius.unwrap_or(r_out).min(r_out);
            c.require(
                inner.is_finite() && inner > r_in && inner < hi,
                "grid.damping.inner_radius",
                &inner.to_string(),
                &format!(
                    "a number in (grid.mesh.r_in = {r_in}, {hi}) (between the inner edge and the outer zone or edge)"
                ),
            );
        }
        if let Some(outer) = damping.outer_radius {
            c.require(
                outer.is_finite() && outer > r_in && outer < r_out,
                "grid.damping.outer_radius",
                &outer.to_string(),
                &format!("a number in (grid.mesh.r_in = {r_in}, grid.mesh.r_out = {r_out})"),
            );
            c.require(
                self.stream.is_none(),
                "grid.damping.outer_radius",
                &outer.to_string(),
                "no outer zone with a [stream] (relaxing towards the ring average would spread the stream around the edge it enters by)",
            );
        }
    }
}

fn profile_name(disk: &Disk) -> String {
    match disk {
        Disk::GaussianRing { .. } => "\"gaussian-ring\"",
        Disk::PowerLaw { .. } => "\"power-law\"",
        Disk::SteadyAccretion { .. } => "\"steady-accretion\"",
        Disk::Empty {} => "\"empty\"",
        Disk::Snapshot { .. } => "\"snapshot\"",
        Disk::Uniform { .. } => "\"uniform\"",
        Disk::Hydrostatic { .. } => "\"hydrostatic\"",
        Disk::AcousticMode { .. } => "\"acoustic-mode\"",
        Disk::ShockTube { .. } => "\"shock-tube\"",
    }
    .to_string()
}

/// The bulk viscosity, in units of the shear viscosity, that the SPH linear term carries: its
/// continuum limit is `ν [∇²v + 2 ∇(∇·v)]` (Murray 1996, MNRAS 279, 402, eq. 6), a stress with
/// `bulk = 5/3` in the grid's parametrisation.
pub const SPH_LINEAR_BULK: f64 = 5.0 / 3.0;

fn viscosity_name(v: &Viscosity) -> String {
    match v {
        Viscosity::SphLinear { .. } => "\"sph-linear\"",
        Viscosity::Monaghan { .. } => "\"monaghan\"",
        Viscosity::Constant { .. } => "\"constant\"",
        Viscosity::PowerLaw { .. } => "\"power-law\"",
        Viscosity::Alpha { .. } => "\"alpha\"",
        Viscosity::None {} => "\"none\"",
    }
    .to_string()
}

fn toml_error(file: &str, message: &str) -> SceneError {
    SceneError::single(file, "", "", message.trim_end())
}

/// Collects range problems in the order they are checked.
#[derive(Default)]
struct Checker {
    problems: Vec<SceneProblem>,
}

impl Checker {
    fn require(&mut self, ok: bool, key: &str, value: &str, valid: &str) {
        if !ok {
            self.problems.push(SceneProblem {
                key: key.to_owned(),
                value: value.to_owned(),
                valid: valid.to_owned(),
                from_command_line: false,
            });
        }
    }

    fn positive(&mut self, key: &str, v: f64) {
        self.require(
            v.is_finite() && v > 0.0,
            key,
            &v.to_string(),
            if v.is_finite() {
                "a number > 0"
            } else {
                "a finite number > 0"
            },
        );
    }

    /// The coefficients of Monaghan's term under `section`: ζ and β in [0, 1000], η in (0, 1].
    fn monaghan(&mut self, section: &str, zeta: f64, beta: f64, eta: f64) {
        let key = |k: &str| format!("{section}.{k}");
        self.within(&key("zeta"), zeta, 0.0, true, 1e3, "in [0, 1000]");
        self.within(&key("beta"), beta, 0.0, true, 1e3, "in [0, 1000]");
        self.within(&key("eta"), eta, 0.0, false, 1.0, "in (0, 1]");
    }

    fn finite(&mut self, key: &str, v: f64) {
        self.require(v.is_finite(), key, &v.to_string(), "a finite number");
    }

    fn within(&mut self, key: &str, v: f64, lo: f64, lo_closed: bool, hi: f64, range: &str) {
        let above = if lo_closed { v >= lo } else { v > lo };
        self.require(
            v.is_finite() && above && v <= hi,
            key,
            &v.to_string(),
            &format!(
                "a {}number {range}",
                if v.is_finite() { "" } else { "finite " }
            ),
        );
    }

    /// `<section>.particle_mass` or `<section>.particles` (one of the two) of a particle
    /// source.
    fn particle_mass(&mut self, section: &str, mass: Option<f64>, count: Option<usize>) {
        let key = format!("{section}.particle_mass");
        match (mass, count) {
            (Some(m), None) => self.positive(&key, m),
            (None, Some(n)) => {
                self.within_usize(&format!("{section}.particles"), n, 1, 100_000_000);
            }
            (Some(m), Some(_)) => self.require(
                false,
                &key,
                &m.to_string(),
                &format!("either {section}.particle_mass or {section}.particles, not both"),
            ),
            (None, None) => self.require(
                false,
                &key,
                "(absent)",
                &format!(
                    "a number > 0, or {section}.particles (particles over run.t_end) to set it \
                     from {section}.mdot"
                ),
            ),
        }
    }

    fn within_usize(&mut self, key: &str, v: usize, lo: usize, hi: usize) {
        self.require(
            (lo..=hi).contains(&v),
            key,
            &v.to_string(),
            &format!("an integer in [{lo}, {hi}]"),
        );
    }

    fn finish(self, file: &str) -> Result<(), SceneError> {
        if self.problems.is_empty() {
            Ok(())
        } else {
            Err(SceneError {
                file: file.to_owned(),
                problems: self.problems,
            })
        }
    }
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
sound_speed = 0.2
pressure = false
[viscosity]
kind = "sph-linear"
zeta = 1.0
[sph]
particles = 22400
rings = 21
h = 0.01
[run]
t_end = 16.0
snapshots = 8
"#;

    /// A value that is not finite is called so; forward Euler on the limited linear
    /// reconstruction is refused above its stable Courant number, and rk2 is not.
    #[test]
    fn infinities_and_an_unstable_integrator_are_named() {
        let e = Scene::parse(RING, "r.toml", &["sph.h=inf".to_owned()])
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("`sph.h` = inf") && e.contains("a finite number > 0"),
            "{e}"
        );
        let sod = include_str!("../../../scenarios/sod.toml");
        let set = |v: &[&str]| v.iter().map(|s| s.to_string()).collect::<Vec<_>>();
        let e = Scene::parse(
            sod,
            "sod.toml",
            &set(&["grid.integrator=rk1", "grid.courant=1.0"]),
        )
        .unwrap_err()
        .to_string();
        assert!(
            e.contains("`grid.courant` = 1") && e.contains("at most 0.5"),
            "{e}"
        );
        assert!(
            Scene::parse(
                sod,
                "sod.toml",
                &set(&["grid.integrator=rk1", "grid.courant=0.5"])
            )
            .is_ok()
        );
        assert!(
            Scene::parse(
                sod,
                "sod.toml",
                &set(&["grid.integrator=rk2", "grid.courant=1.0"])
            )
            .is_ok()
        );
    }

    /// The SPH solver's shock capturing is for an inviscid scene: with a physical viscosity it
    /// is refused (one pair term), and its coefficients are range-checked.
    #[test]
    fn shock_capturing_needs_an_inviscid_scene() {
        let capture = ["sph.shock_capturing={zeta = 1.0, beta = 2.0}".to_owned()];
        let e = Scene::parse(RING, "r.toml", &capture)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("`sph.shock_capturing`") && e.contains("viscosity.kind = \"none\""),
            "{e}"
        );
        let inviscid = [capture[0].clone(), "viscosity={kind = \"none\"}".to_owned()];
        let scene = Scene::parse(RING, "r.toml", &inviscid).unwrap();
        let s = scene.sph.unwrap().shock_capturing.unwrap();
        assert_eq!((s.zeta, s.beta, s.eta), (1.0, 2.0, 0.1));
        let bad = [
            "sph.shock_capturing={beta = -1.0}".to_owned(),
            "viscosity={kind = \"none\"}".to_owned(),
        ];
        let e = Scene::parse(RING, "r.toml", &bad).unwrap_err().to_string();
        assert!(e.contains("`sph.shock_capturing.beta` = -1"), "{e}");
    }

    /// A binary scene with both tables gives the stream in both solvers' terms; each run keeps
    /// its own (and the shared speed), and a one-table scene still refuses the other's.
    #[test]
    fn each_solver_keeps_its_own_stream_keys() {
        let both = r#"
name = "s"
[gravity]
kind = "binary"
q = 1.0
[disk]
profile = "power-law"
sigma0 = 1e-6
r_in = 0.05
r_out = 0.1
index = 0.0
[eos]
sound_speed = 0.05
[viscosity]
kind = "none"
[stream]
speed = 0.05
density = 1.0
width_degrees = 10.0
mdot = 1e-5
particles = 1000
[sph]
particles = 100
rings = 2
h = 0.01
[grid.mesh]
kind = "polar"
n_r = 16
n_phi = 32
r_in = 0.05
r_out = 0.45
inner = "outflow"
outer = "outflow"
[run]
t_end = 1.0
snapshots = 1
"#;
        let grid = Scene::parse_for(both, "s.toml", &[], Some(Solver::Grid)).unwrap();
        let s = grid.stream.unwrap();
        assert_eq!(
            (s.density, s.width_degrees, s.mdot, s.particles),
            (Some(1.0), Some(10.0), None, None)
        );
        let sph = Scene::parse_for(both, "s.toml", &[], Some(Solver::Sph)).unwrap();
        let s = sph.stream.unwrap();
        assert_eq!(
            (s.density, s.width_degrees, s.mdot, s.particles),
            (None, None, Some(1e-5), Some(1000))
        );
        assert_eq!(s.speed, 0.05);
        let cut = both.find("[grid.mesh]").unwrap()..both.find("[run]").unwrap();
        let sph_only = format!("{}{}", &both[..cut.start], &both[cut.end..]);
        let e = Scene::parse(&sph_only, "s.toml", &[])
            .unwrap_err()
            .to_string();
        assert!(e.contains("`stream.density` = 1 is not valid"), "{e}");
    }

    /// A scene with both solver tables is read as the named solver's; the problems of a key
    /// one solver cannot honour are reported for that solver alone, against `FILE (--solver
    /// NAME)`; a run that names no solver, or one whose table is absent, is refused.
    #[test]
    fn a_scene_with_both_tables_is_read_for_the_solver_named() {
        let both = format!(
            "{RING}[grid]\n[grid.mesh]\nkind = \"polar\"\nn_r = 40\nn_phi = 1\nr_in = 0.5\nr_out = 1.2\ninner = \"outflow\"\nouter = \"outflow\"\n"
        );
        assert_eq!(
            Scene::solver_tables(&both, "b.toml").unwrap(),
            vec![Solver::Grid, Solver::Sph]
        );
        let sph = Scene::parse_for(&both, "b.toml", &[], Some(Solver::Sph)).unwrap();
        assert!(sph.sph.is_some() && sph.grid.is_none());
        // The SPH linear term and a pressure-free gas are SPH's alone.
        let e = Scene::parse_for(&both, "b.toml", &[], Some(Solver::Grid))
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("b.toml (--solver grid): "), "{e}");
        assert!(
            e.contains("`viscosity.kind`") && e.contains("`eos.pressure`"),
            "{e}"
        );
        let e = Scene::parse(&both, "b.toml", &[]).unwrap_err().to_string();
        assert!(e.contains("--solver grid or --solver sph"), "{e}");
        // The overrides come first: they may fix what one solver refuses.
        let set = [
            "viscosity={kind = \"constant\", nu = 2.5e-4}".to_owned(),
            "eos.pressure=true".to_owned(),
        ];
        let grid = Scene::parse_for(&both, "b.toml", &set, Some(Solver::Grid)).unwrap();
        assert!(grid.grid.is_some() && grid.sph.is_none());
        let e = Scene::parse_for(RING, "r.toml", &[], Some(Solver::Grid))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("`--solver` = grid is not valid") && e.contains("it holds [sph]"),
            "{e}"
        );
        assert!(Scene::parse_for(RING, "r.toml", &[], Some(Solver::Sph)).is_ok());
        // An override cannot add a solver the file does not hold.
        let e = Scene::parse(RING, "r.toml", &["grid.courant=0.3".to_owned()])
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("`grid.courant` (set on the command line)") && e.contains("no [grid]"),
            "{e}"
        );
        // Without overrides a two-table scene keeps line and column in a syntax error.
        let broken = format!("{both}[run.extra\n");
        let e = Scene::parse_for(&broken, "b.toml", &[], Some(Solver::Sph))
            .unwrap_err()
            .to_string();
        assert!(e.contains("line"), "{e}");
    }

    /// The SPH solver takes ν as `constant`, `power-law` or `alpha` (through a per-particle ζ),
    /// but only with the bulk part its linear term carries; the refusal names the key, the
    /// value and the one value allowed. `power-law` is normalised at `radius`.
    #[test]
    fn sph_takes_a_viscosity_law_with_the_linear_terms_bulk_part() {
        let with = |set: &[&str]| {
            let set: Vec<String> = set.iter().map(|s| s.to_string()).collect();
            Scene::parse(RING, "t.toml", &set)
        };
        let ok = with(&[
            "viscosity={kind=\"power-law\", nu0=5e-5, index=-1.5, radius=0.85, bulk=1.6666666666666667}",
        ])
        .unwrap();
        assert_eq!(ok.viscosity_index(), -1.5);
        let nu = ok.kinematic_viscosity(0.85, 0.04).unwrap();
        assert!((nu - 5e-5).abs() < 1e-19, "{nu}");
        for set in [
            "viscosity={kind=\"constant\", nu=5e-5}",
            "viscosity={kind=\"alpha\", alpha=0.1, bulk=1.0}",
        ] {
            let e = with(&[set]).unwrap_err().to_string();
            assert!(
                e.contains("`viscosity.bulk`") && e.contains("5/3") && e.contains("t.toml"),
                "{e}"
            );
        }
        assert!(with(&["viscosity={kind=\"alpha\", alpha=0.1, bulk=1.6666666666666667}"]).is_ok());
        let e = with(&["viscosity={kind=\"power-law\", nu0=1e-4, index=0.5, radius=0.0}"])
            .unwrap_err()
            .to_string();
        assert!(e.contains("`viscosity.radius`"), "{e}");
    }

    /// A snapshot named by a relative path in a scene file lies beside the scene file; an
    /// absolute path is kept.
    #[test]
    fn a_relative_snapshot_path_is_relative_to_the_scene_file() {
        let sawada = include_str!("../../../scenarios/sawada-1986.toml");
        let dir = std::env::temp_dir().join(format!("roche-scene-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        for (given, expected) in [
            ("start.nc", dir.join("start.nc")),
            ("/data/start.nc", std::path::PathBuf::from("/data/start.nc")),
        ] {
            let text = sawada.replace(
                "profile = \"empty\"",
                &format!("profile = \"snapshot\"\nfile = {given:?}"),
            );
            let path = dir.join("scene.toml");
            std::fs::write(&path, text).unwrap();
            let scene = Scene::from_path(&path, &[]).unwrap();
            assert_eq!(
                scene.disk,
                Disk::Snapshot {
                    file: expected.display().to_string()
                }
            );
        }
        std::fs::remove_dir_all(&dir).unwrap();
    }

    /// `[grid.damping]`: its far sides must lie inside the mesh and in order, its time be
    /// positive, and an outer zone cannot take the edge a stream enters by; each refusal names
    /// the key, the value and the range.
    #[test]
    fn damping_zones_are_checked() {
        let sawada = include_str!("../../../scenarios/sawada-1986-adiabatic.toml");
        let ok =
            Scene::parse(sawada, "s.toml", &["grid.damping.inner_radius=0.07".into()]).unwrap();
        let damping = ok.grid.unwrap().damping.unwrap();
        assert_eq!(damping.inner_radius, Some(0.07));
        assert_eq!(damping.timescale, 1.0);
        let refused = |sets: &[&str]| {
            let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
            Scene::parse(sawada, "s.toml", &sets)
                .unwrap_err()
                .to_string()
        };
        let e = refused(&["grid.damping.inner_radius=0.04"]);
        assert!(
            e.contains("`grid.damping.inner_radius` = 0.04")
                && e.contains("a number in (grid.mesh.r_in = 0.05, 0.5)"),
            "{e}"
        );
        let e = refused(&["grid.damping.inner_radius=0.07", "grid.damping.timescale=0"]);
        assert!(e.contains("`grid.damping.timescale` = 0"), "{e}");
        let e = refused(&["grid.damping.outer_radius=0.45"]);
        assert!(
            e.contains("`grid.damping.outer_radius` = 0.45") && e.contains("[stream]"),
            "{e}"
        );
        let e = refused(&["grid.damping.timescale=2"]);
        assert!(e.contains("inner_radius, outer_radius or both"), "{e}");
    }

    /// An acoustic mode fits between the walls of a polar mesh in gas at rest: every other
    /// set-up is refused, naming the key, the value and the range.
    #[test]
    fn acoustic_mode_needs_walls_and_gas_at_rest() {
        let text = r#"
name = "mode"
[gravity]
kind = "none"
[disk]
profile = "acoustic-mode"
density = 1.0
amplitude = 1e-6
m = 2
radial_order = 1
[eos]
kind = "adiabatic"
gamma = 1.4
sound_speed = 1.0
[viscosity]
kind = "none"
[grid.mesh]
kind = "polar"
n_r = 16
n_phi = 64
r_in = 0.5
r_out = 1.5
inner = "reflecting"
outer = "reflecting"
[run]
t_end = 1.0
snapshots = 1
"#;
        let ok = Scene::parse(text, "m.toml", &[]).unwrap();
        assert!(matches!(ok.disk, Disk::AcousticMode { m: 2, .. }));
        let refused = |sets: &[&str]| {
            let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
            Scene::parse(text, "m.toml", &sets).unwrap_err().to_string()
        };
        let e = refused(&["disk.amplitude=0.1"]);
        assert!(
            e.contains("`disk.amplitude` = 0.1") && e.contains("in (0, 0.01]"),
            "{e}"
        );
        let e = refused(&["disk.m=40", "disk.radial_order=0"]);
        assert!(e.contains("`disk.m` = 40") && e.contains("[0, 32]"), "{e}");
        assert!(e.contains("`disk.radial_order` = 0"), "{e}");
        let e = refused(&["grid.mesh.outer=\"outflow\""]);
        assert!(
            e.contains("`grid.mesh.outer` = Outflow") && e.contains("\"reflecting\""),
            "{e}"
        );
        let e = refused(&["gravity.kind=\"point-mass\""]);
        assert!(e.contains("`gravity.kind`"), "{e}");
        let e = refused(&["viscosity.kind=\"constant\"", "viscosity.nu=0.01"]);
        assert!(e.contains("the exact mode is inviscid"), "{e}");
    }

    #[test]
    fn defaults_are_filled_in() {
        let s = Scene::parse(RING, "t.toml", &[]).unwrap();
        assert_eq!(s.gravity, Gravity::PointMass { gm: 1.0 });
        assert!(matches!(s.viscosity, Viscosity::SphLinear { eta, .. } if eta == 0.1));
        assert_eq!(s.output_dir(), "runs/t");
        // ζ c h / 8 with ζ = 1, c = 0.2, h = 0.01 (the seed's ν = 2.5e-4).
        assert!((s.nominal_viscosity().unwrap() - 2.5e-4).abs() < 1e-18);
        // The resolved scene round-trips through TOML.
        let again = Scene::parse(&s.to_toml(), "again.toml", &[]).unwrap();
        assert_eq!(again, s);
    }

    #[test]
    fn unknown_key_is_named_with_its_line() {
        let text = RING.replace("zeta = 1.0", "zta = 1.0");
        let e = Scene::parse(&text, "t.toml", &[]).unwrap_err().to_string();
        assert!(e.starts_with("t.toml: "), "{e}");
        assert!(
            e.contains("zta") && e.contains("zeta") && e.contains("line"),
            "{e}"
        );
    }

    #[test]
    fn out_of_range_values_name_key_value_and_range() {
        let e = Scene::parse(
            RING,
            "t.toml",
            &["sph.h=-0.01".into(), "run.snapshots=0".into()],
        )
        .unwrap_err();
        assert_eq!(e.problems.len(), 2);
        let text = e.to_string();
        assert!(
            text.contains(
                "t.toml: `sph.h` = -0.01 (set on the command line) is not valid: a number > 0"
            ),
            "{text}"
        );
        assert!(text.contains("`run.snapshots` = 0"), "{text}");
        assert!(text.contains("an integer in [1, 100000]"), "{text}");
    }

    #[test]
    fn an_eccentric_start_is_checked() {
        let disk = "disk={profile=\"power-law\", sigma0=1.0, r_in=0.1, r_out=0.5, index=0.0, eccentricity=0.7}";
        let e = Scene::parse(RING, "t.toml", &[disk.into()]).unwrap_err();
        let text = e.to_string();
        assert!(
            text.contains("`disk.eccentricity` = 0.7") && text.contains("in [0, 0.5)"),
            "{text}"
        );
        let ok = disk.replace("0.7", "0.01");
        let scene = Scene::parse(RING, "t.toml", &[ok]).unwrap();
        assert_eq!(scene.initial_eccentricity(), 0.01);
        assert!(scene.to_toml().contains("eccentricity = 0.01"));
        // Absent: circular, and not written back.
        let circular = Scene::parse(RING, "t.toml", &[]).unwrap();
        assert_eq!(circular.initial_eccentricity(), 0.0);
        assert!(!circular.to_toml().contains("eccentricity"));
    }

    #[test]
    fn sph_binary_and_its_stream_keys_are_checked() {
        // SPH runs in a binary; its [stream] needs mdot and a particle mass, and refuses the
        // grid's keys (and the grid refuses the SPH keys), naming key, value and range.
        let binary = ["gravity.kind=\"binary\"".into(), "gravity.q=0.2".into()];
        assert!(Scene::parse(RING, "t.toml", &binary).is_ok());
        let text =
            format!("{RING}\n[stream]\nspeed = 0.02\nmdot = 1e-4\nspread = 0.5\ndensity = 1.0\n");
        let e = Scene::parse(&text, "t.toml", &binary)
            .unwrap_err()
            .to_string();
        assert!(e.contains("t.toml: `stream.spread` = 0.5"), "{e}");
        assert!(e.contains("a number in [0, 0.1]"), "{e}");
        assert!(
            e.contains("`stream.particle_mass`") && e.contains("stream.particles"),
            "{e}"
        );
        assert!(
            e.contains("`stream.density` = 1") && e.contains("absent for an SPH run"),
            "{e}"
        );
        let text = format!("{RING}\n[stream]\nspeed = 0.02\nmdot = 1e-4\nparticles = 1000\n");
        let mut set = binary.to_vec();
        set.push("sph.accretion_radius=0.0".into());
        let e = Scene::parse(&text, "t.toml", &set).unwrap_err().to_string();
        assert!(
            e.contains("`sph.accretion_radius` = 0") && e.contains("in (0, 0.5]"),
            "{e}"
        );
        assert!(Scene::parse(&text, "t.toml", &binary).is_ok());
        // The tide's ramp: a time > 0.
        let mut set = binary.to_vec();
        set.push("gravity.tide_ramp=12.5".into());
        let ramped = Scene::parse(RING, "t.toml", &set).unwrap();
        assert!(matches!(
            ramped.gravity,
            Gravity::Binary {
                tide_ramp: Some(12.5),
                ..
            }
        ));
        set.push("gravity.tide_ramp=-1".into());
        let e = Scene::parse(RING, "t.toml", &set).unwrap_err().to_string();
        assert!(
            e.contains("t.toml: `gravity.tide_ramp` = -1") && e.contains("a number > 0"),
            "{e}"
        );
    }

    #[test]
    fn reserved_features_are_refused_clearly() {
        let text = RING.replace(
            "sound_speed = 0.2",
            "sound_speed = 0.2\nkind = \"adiabatic\"\ngamma = 1.4",
        );
        let e = Scene::parse(&text, "t.toml", &[]).unwrap_err().to_string();
        assert!(e.contains("\"isothermal\" for the SPH solver"), "{e}");
    }

    /// A hydrostatic atmosphere: a grid problem in a potential, isothermal or adiabatic;
    /// each refusal names the key, the value and the valid range.
    #[test]
    fn hydrostatic_atmospheres_are_checked() {
        let text = r#"
name = "atmosphere"
[gravity]
kind = "binary"
q = 0.5
[disk]
profile = "hydrostatic"
sigma0 = 1.0
r0 = 0.35
[eos]
sound_speed = 1.0
[viscosity]
kind = "none"
[grid]
[grid.mesh]
kind = "polar"
n_r = 16
n_phi = 32
r_in = 0.2
r_out = 0.5
inner = "reflecting"
outer = "reflecting"
[run]
t_end = 1.0
snapshots = 1
"#;
        let ok = Scene::parse(text, "a.toml", &[]).unwrap();
        // The tide's ramp is SPH's: the grid refuses it, naming the key and the value.
        let e = Scene::parse(text, "a.toml", &["gravity.tide_ramp=31.4".into()])
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("a.toml: `gravity.tide_ramp` = 31.4") && e.contains("absent with [grid]"),
            "{e}"
        );
        assert_eq!(
            ok.disk,
            Disk::Hydrostatic {
                sigma0: 1.0,
                r0: 0.35
            }
        );
        let refused = |sets: &[&str]| {
            let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
            Scene::parse(text, "a.toml", &sets).unwrap_err().to_string()
        };
        let e = refused(&["disk.r0=0"]);
        assert!(
            e.contains("a.toml: `disk.r0` = 0") && e.contains("a number > 0"),
            "{e}"
        );
        let e = refused(&["disk.sigma0=-1"]);
        assert!(e.contains("`disk.sigma0` = -1"), "{e}");
        let e = refused(&["eos.kind=\"locally-isothermal\""]);
        assert!(
            e.contains("`eos.kind` = \"locally-isothermal\"")
                && e.contains("\"isothermal\" or \"adiabatic\" for disk.profile = \"hydrostatic\""),
            "{e}"
        );
        let none = text.replace("kind = \"binary\"\nq = 0.5", "kind = \"none\"");
        let e = Scene::parse(&none, "a.toml", &[]).unwrap_err().to_string();
        assert!(
            e.contains("`gravity.kind`") && e.contains("an atmosphere a potential"),
            "{e}"
        );
        let sph = text.replace("kind = \"binary\"\nq = 0.5", "kind = \"point-mass\"").replace(
            "[grid]\n[grid.mesh]\nkind = \"polar\"\nn_r = 16\nn_phi = 32\nr_in = 0.2\nr_out = 0.5\ninner = \"reflecting\"\nouter = \"reflecting\"",
            "[sph]\nparticles = 100\nrings = 4\nh = 0.05",
        );
        let e = Scene::parse(&sph, "a.toml", &[]).unwrap_err().to_string();
        assert!(
            e.contains("`disk.profile` = \"hydrostatic\"")
                && e.contains("a hydrostatic atmosphere at rest is a grid problem"),
            "{e}"
        );
    }

    /// `steady-accretion`: its keys' ranges, an α from `disk.alpha` or `viscosity.alpha`, a
    /// fixed `c(r)`, a central mass, and the grid: each refusal names key, value and range.
    #[test]
    fn steady_accretion_is_checked_and_the_sph_solver_refuses_it() {
        let grid = include_str!("../../../scenarios/alpha-disk.toml");
        let ok = Scene::parse(grid, "a.toml", &[]).unwrap();
        assert_eq!(ok.steady_accretion_alpha(), Some(0.1));
        let refused = |text: &str, sets: &[&str]| {
            let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
            Scene::parse(text, "a.toml", &sets).unwrap_err().to_string()
        };
        let e = refused(grid, &["disk.mdot=0", "disk.r_in=-1"]);
        assert!(
            e.contains("`disk.mdot` = 0") && e.contains("`disk.r_in` = -1"),
            "{e}"
        );
        let e = refused(grid, &["disk.alpha=20"]);
        assert!(
            e.contains("`disk.alpha` = 20") && e.contains("in (0, 10]"),
            "{e}"
        );
        let no_alpha = grid
            .replace("r_in = 1.0\nalpha = 0.1\n", "r_in = 1.0\n")
            .replace("kind = \"alpha\"\nalpha = 0.1", "kind = \"none\"");
        let e = refused(&no_alpha, &[]);
        assert!(
            e.contains("`disk.alpha`") && e.contains("needed unless"),
            "{e}"
        );
        let e = refused(
            grid,
            &[
                "eos.kind=\"adiabatic\"",
                "eos.gamma=1.4",
                "eos.sound_speed_index=-0.5",
            ],
        );
        assert!(e.contains("fixed c(r)"), "{e}");
        let sph = RING.replace(
            "profile = \"gaussian-ring\"\nsigma0 = 1.0\nr0 = 0.85\nwidth = 0.025",
            "profile = \"steady-accretion\"\nmdot = 1e-3\nr_in = 0.5\nalpha = 0.1",
        );
        let e = refused(&sph, &[]);
        assert!(
            e.contains("`disk.profile` = \"steady-accretion\"") && e.contains("a grid run"),
            "{e}"
        );
    }

    #[test]
    fn truncation_must_keep_the_ring_off_the_origin() {
        let e = Scene::parse(
            RING,
            "t.toml",
            &["disk.width=0.1".into(), "disk.truncate=10".into()],
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("truncate < 8.5"), "{e}");
    }
}
