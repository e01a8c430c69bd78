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
use crate::run::run_scene;

/// How a figure is compared with its target.
#[derive(Debug, Clone, Copy)]
enum Bound {
    /// Inside `[lo, hi]`.
    Within(f64, f64),
    /// At most the value.
    AtMost(f64),
    /// Outside `[lo, hi]`: the figure must differ from a reference range.
    Outside(f64, f64),
}

/// Which element of a per-snapshot figure is tested.
#[derive(Debug, Clone, Copy)]
enum Pick {
    /// The figure is one number.
    Value,
    /// The largest entry of a list.
    Max,
}

/// One target: figure, what to test, and why that is the target.
#[derive(Clone, Copy)]
struct Target {
    figure: &'static str,
    pick: Pick,
    bound: Bound,
    why: &'static str,
}

/// A validation problem.
struct Problem {
    name: &'static str,
    about: &'static str,
    scene: &'static str,
    overrides: &'static [&'static str],
    quick: &'static [&'static str],
    targets: &'static [Target],
}

const RING_SCENE: &str = include_str!("../ring-spreading.toml");

/// The quick ring: the seed's resolution over half the time (t = 0.6, τ = 0.0025: the peak
/// falls from 1 to 0.6), 3 snapshots.
const RING_QUICK: &[&str] = &["run.t_end=0.6", "run.snapshots=3"];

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

const PROBLEMS: &[Problem] = &[
    Problem {
        name: "ring-spreading",
        about: "Murray (1996) Fig. 1: Gaussian ring, linear SPH viscosity, switch off",
        scene: RING_SCENE,
        overrides: &[],
        quick: RING_QUICK,
        targets: &[
            Target {
                figure: "nu_ratio",
                pick: Pick::Value,
                bound: Bound::Within(0.9, 1.1),
                why: "the seed's +-10% agreement with nu = zeta c h / 8",
            },
            Target {
                figure: "l1_error",
                pick: Pick::Max,
                bound: Bound::AtMost(0.05),
                why: "profile within 5% of the LBP solution in L1 at every snapshot",
            },
            CONSERVATION[0],
            CONSERVATION[1],
        ],
    },
    Problem {
        name: "ring-spreading-monaghan",
        about: "the same ring with Monaghan's viscosity (switch on, beta = 2), for contrast",
        scene: RING_SCENE,
        overrides: &[
            "name=ring-spreading-monaghan",
            "viscosity.kind=monaghan",
            "viscosity.beta=2.0",
        ],
        quick: RING_QUICK,
        targets: &[
            Target {
                figure: "nu_ratio",
                pick: Pick::Value,
                bound: Bound::Outside(0.9, 1.1),
                why: "with the switch the term is no Navier-Stokes viscosity (why the seed disables it)",
            },
            CONSERVATION[0],
            CONSERVATION[1],
        ],
    },
];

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
        }
    }

    fn describe(self) -> String {
        match self {
            Bound::Within(lo, hi) => format!("in [{lo}, {hi}]"),
            Bound::AtMost(hi) => format!("<= {hi:e}"),
            Bound::Outside(lo, hi) => format!("not in [{lo}, {hi}]"),
        }
    }
}

fn pick(summary: &Summary, t: &Target) -> f64 {
    match (summary.get(t.figure).map(|f| &f.value), t.pick) {
        (Some(FigureValue::Number(v)), _) => *v,
        (Some(FigureValue::Numbers(v)), Pick::Max) => v.iter().copied().fold(f64::NAN, f64::max),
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
        let mut overrides: Vec<String> = problem.overrides.iter().map(|s| s.to_string()).collect();
        if quick {
            overrides.extend(problem.quick.iter().map(|s| s.to_string()));
        }
        let origin = format!("validation problem {}", problem.name);
        let scene = Scene::parse(problem.scene, &origin, &overrides)
            .map_err(|e| Failure::User(e.to_string()))?;
        let dir = out.join(problem.name);
        eprintln!(
            "running {} ({}) into {}",
            problem.name,
            problem.about,
            dir.display()
        );
        let outcome = run_scene(&scene, &origin, &dir, true)?;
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
        "{:<26} {:<28} {:>12} {:<18} result",
        "problem", "figure", "value", "target"
    );
    for v in &verdicts {
        println!(
            "{:<26} {:<28} {:>12.5e} {:<18} {}",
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

fn json_number(v: f64) -> String {
    if v.is_finite() {
        format!("{v:e}")
    } else {
        "null".into()
    }
}

fn json_string(s: &str) -> String {
    let mut out = String::from("\"");
    for ch in s.chars() {
        match ch {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            c if (c as u32) < 0x20 => out.push_str(&format!("\\u{:04x}", c as u32)),
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

/// `{"quick": .., "problems": {name: {"run_dir": .., "checks": [..], "figures": {..}}}}`.
fn verdicts_json(
    verdicts: &[Verdict],
    results: &[(&Problem, crate::run::RunOutcome)],
    quick: bool,
) -> String {
    let mut out = format!("{{\n  \"quick\": {quick},\n  \"problems\": {{\n");
    for (i, (problem, outcome)) in results.iter().enumerate() {
        out.push_str(&format!(
            "    {}: {{\n      \"run_dir\": {},\n      \"checks\": [\n",
            json_string(problem.name),
            json_string(&outcome.dir.display().to_string())
        ));
        let mine: Vec<&Verdict> = verdicts
            .iter()
            .filter(|v| v.problem == problem.name)
            .collect();
        for (j, v) in mine.iter().enumerate() {
            out.push_str(&format!(
                "        {{\"figure\": {}, \"value\": {}, \"target\": {}, \"pass\": {}, \"why\": {}}}{}\n",
                json_string(v.figure),
                json_number(v.value),
                json_string(&v.target),
                v.pass,
                json_string(v.why),
                if j + 1 < mine.len() { "," } else { "" }
            ));
        }
        out.push_str("      ],\n      \"figures\": {\n");
        let n = outcome.summary.entries.len();
        for (j, f) in outcome.summary.entries.iter().enumerate() {
            let value = match &f.value {
                FigureValue::Number(v) => json_number(*v),
                FigureValue::Numbers(v) => format!(
                    "[{}]",
                    v.iter()
                        .map(|x| json_number(*x))
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
                FigureValue::Text(t) => json_string(t),
                FigureValue::Integer(k) => k.to_string(),
            };
            out.push_str(&format!(
                "        {}: {}{}\n",
                json_string(&f.name),
                value,
                if j + 1 < n { "," } else { "" }
            ));
        }
        out.push_str(&format!(
            "      }}\n    }}{}\n",
            if i + 1 < results.len() { "," } else { "" }
        ));
    }
    out.push_str("  }\n}\n");
    out
}
