//! Reading a scene and checking every value against its valid range.

use std::path::Path;

use crate::error::{SceneError, SceneProblem};
use crate::overrides;
use crate::schema::{Disk, EosKind, Gravity, Scene, Viscosity};

impl Scene {
    /// Reads, overrides and validates the scene in `path`.
    ///
    /// `overrides` are `dotted.key=value` strings (the CLI's `--set`), applied before the
    /// document is typed so that they are validated like the file's own keys.
    pub fn from_path(path: &Path, overrides: &[String]) -> Result<Scene, SceneError> {
        let file = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| {
            SceneError::single(&file, "", "", &format!("cannot read the scene file: {e}"))
        })?;
        Scene::parse(&text, &file, overrides)
    }

    /// Parses, overrides and validates scene text; `file` names its origin in errors.
    pub fn parse(text: &str, file: &str, overrides: &[String]) -> Result<Scene, SceneError> {
        let typed = if overrides.is_empty() {
            // Deserialising from the text keeps line and column in the error message.
            toml::from_str::<Scene>(text).map_err(|e| toml_error(file, &e.to_string()))?
        } else {
            let mut doc: toml::Table = text
                .parse()
                .map_err(|e: toml::de::Error| toml_error(file, &e.to_string()))?;
            let set = overrides::apply(&mut doc, overrides, file)?;
            let scene: Scene =
                toml::Value::Table(doc)
                    .try_into()
                    .map_err(|e: toml::de::Error| {
                        toml_error(
                            file,
                            &format!("{} (after the --set overrides)", e.message()),
                        )
                    })?;
            return scene.validate(file).map(|()| scene).map_err(|mut err| {
                for p in &mut err.problems {
                    p.from_command_line = set.contains(&p.key);
                }
                err
            });
        };
        typed.validate(file)?;
        Ok(typed)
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
            Gravity::Binary { q } => c.require(
                false,
                "gravity.kind",
                &format!("\"binary\" (q = {q})"),
                "\"point-mass\": the binary potential is not available in this version",
            ),
        }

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
            }
            Disk::Empty {} => c.require(
                false,
                "disk.profile",
                "\"empty\"",
                "\"gaussian-ring\" or \"power-law\": an empty disk needs mass injection, which is not available in this version",
            ),
        }

        c.positive("eos.sound_speed", self.eos.sound_speed);
        match self.eos.kind {
            EosKind::Isothermal => c.require(
                self.eos.gamma.is_none(),
                "eos.gamma",
                &format!("{}", self.eos.gamma.unwrap_or(f64::NAN)),
                "no value: gamma applies only to kind = \"adiabatic\"",
            ),
            EosKind::Adiabatic => c.require(
                false,
                "eos.kind",
                "\"adiabatic\"",
                "\"isothermal\": the adiabatic equation of state is not available in this version",
            ),
        }

        match self.viscosity {
            Viscosity::SphLinear { zeta, eta } => {
                c.positive("viscosity.zeta", zeta);
                c.within("viscosity.eta", eta, 0.0, false, 1.0, "in (0, 1]");
            }
            Viscosity::Monaghan { zeta, beta, eta } => {
                c.within("viscosity.zeta", zeta, 0.0, true, 1e3, "in [0, 1000]");
                c.within("viscosity.beta", beta, 0.0, true, 1e3, "in [0, 1000]");
                c.within("viscosity.eta", eta, 0.0, false, 1.0, "in (0, 1]");
            }
            Viscosity::None {} => {}
        }

        match (&self.sph, &self.grid) {
            (None, None) => c.require(
                false,
                "sph",
                "",
                "a solver section is required: [sph] (or [grid], once the grid solver exists)",
            ),
            (_, Some(_)) => c.require(
                false,
                "grid",
                "",
                "the grid solver is not available in this version; use [sph]",
            ),
            (Some(sph), None) => {
                c.within_usize("sph.particles", sph.particles, 1, 100_000_000);
                c.within_usize("sph.rings", sph.rings, 1, sph.particles.max(1));
                c.positive("sph.h", sph.h);
                c.within("sph.h_factor", sph.h_factor, 0.5, true, 5.0, "in [0.5, 5]");
                c.within("sph.courant", sph.courant, 0.0, false, 1.0, "in (0, 1]");
                c.within(
                    "sph.force_factor",
                    sph.force_factor,
                    0.0,
                    false,
                    1.0,
                    "in (0, 1]",
                );
            }
        }

        c.require(
            self.drift() == crate::schema::Drift::None || self.nominal_viscosity().is_some(),
            "disk.drift",
            "\"viscous\"",
            "\"none\" unless the scene has a viscosity and an [sph] section (the drift uses its ν)",
        );

        c.positive("run.t_end", self.run.t_end);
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
            "a number > 0",
        );
    }

    fn within(&mut self, key: &str, v: f64, lo: f64, lo_closed: bool, hi: f64, range: &str) {
        let above = if lo_closed { v >= lo } else { v > lo };
        self.require(
            v.is_finite() && above && v <= hi,
            key,
            &v.to_string(),
            &format!("a number {range}"),
        );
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
    fn reserved_features_are_refused_clearly() {
        let e = Scene::parse(
            RING,
            "t.toml",
            &["gravity.kind=binary".into(), "gravity.q=0.2".into()],
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("binary potential is not available"), "{e}");
        let text = RING.replace(
            "sound_speed = 0.2",
            "sound_speed = 0.2\nkind = \"adiabatic\"",
        );
        let e = Scene::parse(&text, "t.toml", &[]).unwrap_err().to_string();
        assert!(
            e.contains("adiabatic equation of state is not available"),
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
