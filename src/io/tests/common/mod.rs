//! Helpers shared by the integration tests.
#![allow(dead_code)] // each test binary uses its own subset

use std::fs;
use std::path::Path;

use roche_io::{AttrValue, Dataset};

/// A dataset exercising every attribute kind, a 2-D and a scalar variable, and awkward
/// floating-point values (signed zero, infinities, NaN, subnormals, extremes).
pub fn sample() -> Dataset {
    let mut ds = Dataset::new();
    ds.add_dim("r", 3).add_dim("phi", 4);
    let sigma: Vec<f64> = (0..12).map(|i| (f64::from(i) * 0.7).sin() / 3.0).collect();
    ds.add_var("sigma", &["r", "phi"], sigma)
        .attr("long_name", "surface density")
        .attr("units", "1")
        .attr("valid_range", vec![0.0, 1e300]);
    ds.add_var("r", &["r"], vec![0.1, 1.0 / 3.0, f64::MIN_POSITIVE / 7.0])
        .attr("long_name", "radius");
    ds.add_var(
        "special",
        &["phi"],
        vec![-0.0, f64::INFINITY, f64::NEG_INFINITY, f64::NAN],
    );
    ds.add_var("time", &[], vec![std::f64::consts::PI])
        .attr("count", 42_i64)
        .attr("scale", f64::MAX);
    ds.attr("title", "round trip")
        .attr("scale", 2.5)
        .attr("steps", -7_i64)
        .attr("empty", "")
        .attr("unicode", "Σ, ν = ζ c h / 8, α");
    ds
}

/// Asserts that two datasets are identical, comparing data bit for bit.
pub fn assert_same(got: &Dataset, want: &Dataset) {
    assert_eq!(got.dims, want.dims, "dimensions");
    assert_eq!(got.attrs, want.attrs, "global attributes");
    let names = |ds: &Dataset| ds.vars.iter().map(|v| v.name.clone()).collect::<Vec<_>>();
    assert_eq!(names(got), names(want), "variable names");
    for (g, w) in got.vars.iter().zip(&want.vars) {
        assert_eq!(g.dims, w.dims, "dimensions of {}", w.name);
        assert_eq!(g.attrs, w.attrs, "attributes of {}", w.name);
        let bits = |data: &[f64]| data.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&g.data), bits(&w.data), "data of {}", w.name);
    }
}

/// The names in `dir`, sorted.
pub fn entries(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = fs::read_dir(dir)
        .expect("read dir")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

/// Run metadata as the `roche` program passes it.
pub fn meta() -> Vec<(String, AttrValue)> {
    vec![
        ("scene".to_owned(), AttrValue::from("ring-spreading")),
        ("solver".to_owned(), AttrValue::from("sph")),
        ("step".to_owned(), AttrValue::I64(1200)),
    ]
}
