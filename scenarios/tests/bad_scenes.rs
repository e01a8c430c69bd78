//! The CLI's answers to bad scenes: exit status 2, a message naming the file, the key, the
//! value and the valid range, and no output directory created.

mod common;
use common::{roche, stderr, workspace_root};

const GOOD: &str = r#"
name = "bad-scene-test"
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
particles = 500
rings = 5
h = 0.01
[run]
t_end = 0.01
snapshots = 1
"#;

/// Writes `text` as a scene, runs `roche run` on it with `extra` args, and checks that it
/// exits with status 2, that stderr contains every `expected` fragment, and that no run
/// directory appeared.
fn assert_rejected(text: &str, extra: &[&str], expected: &[&str]) {
    let dir = tempfile::tempdir().unwrap();
    let scene = dir.path().join("scene.toml");
    std::fs::write(&scene, text).unwrap();
    let out_dir = dir.path().join("out");
    let mut args = vec!["run", "scene.toml", "--out", "out"];
    args.extend_from_slice(extra);
    let out = roche(dir.path(), &args);
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "exit status; stderr:\n{err}");
    for e in expected {
        assert!(err.contains(e), "stderr lacks {e:?}:\n{err}");
    }
    assert!(
        !out_dir.exists(),
        "the output directory was created for a bad scene"
    );
}

#[test]
fn unknown_key_names_key_line_and_alternatives() {
    assert_rejected(
        &GOOD.replace("zeta = 1.0", "zeta = 1.0\nzetta = 2.0"),
        &[],
        &["scene.toml", "unknown field `zetta`", "line", "`zeta`"],
    );
}

#[test]
fn out_of_range_value_names_key_value_and_range() {
    assert_rejected(
        &GOOD.replace("h = 0.01", "h = -0.01"),
        &[],
        &["scene.toml: `sph.h` = -0.01 is not valid: a number > 0"],
    );
}

#[test]
fn several_problems_are_all_reported() {
    assert_rejected(
        &GOOD
            .replace("rings = 5", "rings = 0")
            .replace("t_end = 0.01", "t_end = -1.0"),
        &[],
        &[
            "`sph.rings` = 0 is not valid: an integer in [1, 500]",
            "`run.t_end` = -1 is not valid: a number > 0",
        ],
    );
}

#[test]
fn bad_override_is_attributed_to_the_command_line() {
    assert_rejected(
        GOOD,
        &["--set", "viscosity.eta=3"],
        &["`viscosity.eta` = 3 (set on the command line) is not valid: a number in (0, 1]"],
    );
}

#[test]
fn unknown_variant_lists_the_valid_ones() {
    assert_rejected(
        &GOOD.replace("kind = \"sph-linear\"", "kind = \"sph-quadratic\""),
        &[],
        &["sph-quadratic", "sph-linear", "monaghan", "none"],
    );
}

#[test]
fn missing_required_key_is_named() {
    assert_rejected(
        &GOOD.replace("r0 = 0.85\n", ""),
        &[],
        &["missing field `r0`"],
    );
    assert_rejected(
        &GOOD.replace("sound_speed = 0.2\n", ""),
        &[],
        &["`eos.sound_speed` = (missing)", "a number > 0"],
    );
}

#[test]
fn an_sph_stream_without_its_rate_is_refused_with_the_reason() {
    let binary = GOOD.replace("kind = \"point-mass\"", "kind = \"binary\"\nq = 0.2");
    assert_rejected(
        &format!("{binary}\n[stream]\nspeed = 0.01\nparticles = 100\noffset = 0.5\n"),
        &[],
        &[
            "`stream.mdot` = (absent)",
            "the mass transfer rate of the SPH stream",
            "`stream.offset` = 0.5",
            "in (0, 0.1]",
        ],
    );
}

#[test]
fn a_keplerian_source_outside_the_lobe_is_refused_with_the_range() {
    let binary = GOOD.replace("kind = \"point-mass\"", "kind = \"binary\"\nq = 0.2");
    assert_rejected(
        &format!("{binary}\n[source]\nmdot = 1e-4\nradius = 0.9\nhalf_width = 0.02\n"),
        &[],
        &[
            "`source.radius` = 0.9",
            "the primary's L1 distance",
            "`source.particle_mass` = (absent)",
        ],
    );
}

#[test]
fn syntax_error_names_the_file_and_line() {
    assert_rejected(&GOOD.replace("[run]", "[run"), &[], &["scene.toml", "line"]);
}

#[test]
fn missing_scene_file_is_a_user_error() {
    let dir = tempfile::tempdir().unwrap();
    let out = roche(dir.path(), &["run", "nope.toml"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("nope.toml: cannot read the scene file"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn check_prints_the_resolved_scene_with_defaults() {
    let scene = workspace_root().join("scenarios/ring-spreading.toml");
    let out = roche(&workspace_root(), &["check", scene.to_str().unwrap()]);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = common::stdout(&out);
    // Defaults that the file does not spell out appear in the resolved scene.
    assert!(text.contains("max_steps = 100000000"), "{text}");
    assert!(text.contains("h_factor = 1.2"), "{text}");
    // ζ c h / 8 with ζ = 1, c = 0.2, h = 0.01.
    assert!(text.contains("2.500000e-4"), "{text}");
}

/// A run too large for the machine is refused before anything is allocated or written, with
/// the estimate (1e10 cells at ~400 bytes is 4 TB, beyond any machine this runs on; it
/// aborted with an allocation failure and a backtrace).
#[test]
fn a_run_too_large_for_the_machine_is_refused_with_the_estimate() {
    let keplerian =
        std::fs::read_to_string(workspace_root().join("scenarios/keplerian-disk.toml")).unwrap();
    assert_rejected(
        &keplerian,
        &[
            "--set",
            "grid.mesh.n_r=100000",
            "--set",
            "grid.mesh.n_phi=100000",
        ],
        &[
            "the run needs about 4000.0 GB",
            "100000 x 100000 cells",
            "available",
        ],
    );
}
