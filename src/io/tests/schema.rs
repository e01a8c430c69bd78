//! The files a run writes: particle snapshots, the time series and the summary.

mod common;

use std::fs;

use common::{entries, meta};
use roche_io::{
    AttrValue, BudgetSeries, FigureValue, Format, ParticleSnapshot, Series, Summary, describe,
    read_dataset, read_summary, snapshot_file_name, write_summary,
};

fn snapshot() -> ParticleSnapshot {
    let n = 50;
    let angle = |i: usize| i as f64 * 0.37;
    ParticleSnapshot {
        time: 2.0 * std::f64::consts::PI,
        x: (0..n).map(|i| angle(i).cos()).collect(),
        y: (0..n).map(|i| angle(i).sin()).collect(),
        vx: (0..n).map(|i| -angle(i).sin()).collect(),
        vy: (0..n).map(|i| angle(i).cos()).collect(),
        mass: vec![1.0 / n as f64; n],
        h: (0..n).map(|i| 0.05 + 1e-3 * i as f64).collect(),
        density: (0..n).map(|i| 1.0 + (i as f64).sqrt()).collect(),
    }
}

fn series() -> Series {
    let t: Vec<f64> = (0..20).map(|i| 0.5 * f64::from(i)).collect();
    Series {
        mass: t.iter().map(|t| 1.0 - 1e-3 * t).collect(),
        momentum_x: t.iter().map(|t| 1e-16 * t.sin()).collect(),
        momentum_y: t.iter().map(|t| -1e-16 * t.cos()).collect(),
        angular_momentum: vec![0.75; t.len()],
        dissipation_rate: t
            .iter()
            .map(|t| 1e-4 * (1.0 + 0.1 * (3.0 * t).sin()))
            .collect(),
        time: t,
        budget: None,
    }
}

#[test]
fn snapshot_round_trips_with_metadata() {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join(snapshot_file_name(3));
    let snap = snapshot();
    snap.write(&path, &meta(), Format::Classic64)
        .expect("write");
    assert_eq!(ParticleSnapshot::read(&path).expect("read"), snap);

    let ds = read_dataset(&path).expect("dataset");
    assert_eq!(ds.dim_size("particle"), Some(50));
    assert_eq!(ds.text_attribute("Conventions"), Some("CF-1.8"));
    assert_eq!(ds.text_attribute("title"), Some("roche particle snapshot"));
    assert_eq!(
        ds.text_attribute("source"),
        Some(format!("roche {}", env!("CARGO_PKG_VERSION")).as_str())
    );
    assert_eq!(ds.text_attribute("scene"), Some("ring-spreading"));
    assert_eq!(ds.attribute("step"), Some(&AttrValue::I64(1200)));
    for name in ["x", "y", "vx", "vy", "mass", "h", "density", "time"] {
        let var = ds.var(name).expect(name);
        assert!(
            var.text_attribute("long_name").is_some(),
            "{name} long_name"
        );
        assert_eq!(var.text_attribute("units"), Some("1"), "{name} units");
        assert!(
            var.text_attribute("code_units").is_some(),
            "{name} code_units"
        );
    }
    assert_eq!(
        ds.var("time")
            .and_then(|v| v.text_attribute("standard_name")),
        Some("time")
    );
    assert_eq!(
        ds.var("vx").and_then(|v| v.text_attribute("code_units")),
        Some("L T-1")
    );
}

#[test]
fn snapshot_with_ragged_fields_is_refused_by_name() {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join(snapshot_file_name(0));
    let mut snap = snapshot();
    snap.density.pop();
    let error = snap
        .write(&path, &[], Format::Classic64)
        .expect_err("ragged");
    assert!(error.to_string().contains("`density`"), "{error}");
    assert!(entries(dir.path()).is_empty());
}

#[test]
fn series_round_trips_and_can_be_empty() {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join("series.nc");
    let s = series();
    s.write(&path, &meta(), Format::Classic64).expect("write");
    assert_eq!(Series::read(&path).expect("read"), s);
    let ds = read_dataset(&path).expect("dataset");
    let time = ds.var("time").expect("time");
    assert_eq!(time.dims, ["time"]);
    assert_eq!(time.text_attribute("axis"), Some("T"));
    assert_eq!(ds.text_attribute("title"), Some("roche time series"));

    assert!(
        ds.var("mass_injected").is_none(),
        "a closed run has no budget columns"
    );

    let empty = Series::default();
    empty
        .write(&path, &[], Format::Classic64)
        .expect("write empty");
    assert_eq!(Series::read(&path).expect("read empty"), empty);

    // A run with a stream and sinks writes and reads back its budget columns.
    let mut open = series();
    let n = open.time.len();
    open.budget = Some(BudgetSeries {
        injected: (0..n).map(|i| 1e-3 * i as f64).collect(),
        accreted: (0..n).map(|i| 1e-4 * i as f64).collect(),
        lost: vec![0.0; n],
        accreted_angular_momentum: (0..n).map(|i| 3e-5 * i as f64).collect(),
        particles: (0..n).map(|i| (10 * i) as f64).collect(),
    });
    open.write(&path, &[], Format::Classic64)
        .expect("write budget");
    assert_eq!(Series::read(&path).expect("read budget"), open);
    let ds = read_dataset(&path).expect("dataset");
    assert_eq!(
        ds.var("mass_accreted")
            .and_then(|v| v.text_attribute("code_units")),
        Some("M")
    );
}

#[test]
fn reading_the_wrong_schema_names_file_and_variable() {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join("series.nc");
    series()
        .write(&path, &[], Format::Classic64)
        .expect("write");
    let error = ParticleSnapshot::read(&path).expect_err("not a snapshot");
    assert_eq!(error.path(), Some(path.as_path()));
    assert!(error.to_string().contains("`particle`"), "{error}");
}

#[test]
fn describe_tells_the_file_in_words() {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join(snapshot_file_name(1));
    snapshot()
        .write(&path, &meta(), Format::Classic64)
        .expect("write");
    let text = describe(&path).expect("describe");
    for needle in [
        "Format: NetCDF-3 64-bit offset (CDF-2)",
        "  particle: 50\n",
        "  time — simulation time, units \"1\"; scalar, value 6.28319\n",
        "  mass(particle) — particle mass, units \"1\"; 50 values, all 0.02\n",
        "  x(particle) — particle x position, units \"1\"; 50 values from -",
        "  Conventions: \"CF-1.8\"\n",
        "  solver: \"sph\"\n",
        "  step: 1200\n",
    ] {
        assert!(text.contains(needle), "missing {needle:?} in\n{text}");
    }
}

#[test]
fn summary_round_trips_in_order() {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join("summary.json");
    let mut summary = Summary::new();
    summary
        .push("nu_ratio", 1.02, "1", "measured over predicted viscosity")
        .push(
            "alpha_profile",
            vec![0.01, 0.02, f64::NAN],
            "1",
            "alpha per ring",
        )
        .push("solver", "sph", "", "method")
        .push("particles", 5000_i64, "1", "number of particles")
        .push("period", 2.0 * std::f64::consts::PI, "T", "orbital period");
    write_summary(&path, &summary).expect("write");

    let text = fs::read_to_string(&path).expect("text");
    assert!(text.ends_with("}\n"), "{text}");
    let keys = ["nu_ratio", "alpha_profile", "solver", "particles", "period"];
    let at: Vec<usize> = keys.iter().map(|k| text.find(k).expect(k)).collect();
    assert!(at.windows(2).all(|w| w[0] < w[1]), "{text}");
    assert!(text.contains("null"), "{text}");

    let back = read_summary(&path).expect("read");
    let names: Vec<&str> = back.entries.iter().map(|f| f.name.as_str()).collect();
    assert_eq!(names, keys);
    for (got, want) in back.entries.iter().zip(&summary.entries) {
        assert_eq!(got.units, want.units);
        assert_eq!(got.description, want.description);
        match (&got.value, &want.value) {
            (FigureValue::Numbers(g), FigureValue::Numbers(w)) => {
                assert_eq!(g.len(), w.len());
                for (g, w) in g.iter().zip(w) {
                    assert!(g.to_bits() == w.to_bits() || (g.is_nan() && w.is_nan()));
                }
            }
            (g, w) => assert_eq!(g, w),
        }
    }
    assert_eq!(entries(dir.path()), ["summary.json"]);
}

#[test]
fn bad_summary_is_an_error_naming_the_file() {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join("summary.json");
    fs::write(&path, "{\"a\": {\"value\": 1}, ").expect("write");
    let error = read_summary(&path).expect_err("truncated");
    assert_eq!(error.path(), Some(path.as_path()));
    assert!(error.to_string().contains("not a valid summary"), "{error}");
    let error = read_summary(&dir.path().join("absent.json")).expect_err("absent");
    assert!(error.to_string().contains("absent.json"), "{error}");
}
