//! NetCDF-3 (64-bit offset) through the pure-Rust writer and reader.

mod common;

use std::fs;

use common::{assert_same, entries, sample};
use roche_io::{AttrValue, Dataset, Format, read_dataset, write_dataset};

#[test]
fn dataset_round_trips_bit_exact() {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join("grid.nc");
    let ds = sample();
    write_dataset(&path, &ds, Format::Classic64).expect("write");
    let bytes = fs::read(&path).expect("read bytes");
    assert_eq!(&bytes[..4], b"CDF\x02", "64-bit offset magic");
    assert_same(&read_dataset(&path).expect("read"), &ds);
    assert_eq!(entries(dir.path()), ["grid.nc"], "no temporary file left");
}

#[test]
fn rewriting_replaces_the_file() {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join("series.nc");
    write_dataset(&path, &sample(), Format::Classic64).expect("first");
    let mut smaller = Dataset::new();
    smaller.add_dim("time", 2);
    smaller.add_var("time", &["time"], vec![0.0, 1.0]);
    write_dataset(&path, &smaller, Format::Classic64).expect("second");
    assert_same(&read_dataset(&path).expect("read"), &smaller);
}

#[test]
fn size_zero_dimension_becomes_the_record_dimension() {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join("empty.nc");
    let mut ds = Dataset::new();
    ds.add_dim("time", 0).add_dim("ring", 2);
    ds.add_var("time", &["time"], vec![]).attr("units", "1");
    ds.add_var("profile", &["time", "ring"], vec![]);
    ds.add_var("radii", &["ring"], vec![0.5, 1.5]);
    write_dataset(&path, &ds, Format::Classic64).expect("write");
    assert_same(&read_dataset(&path).expect("read"), &ds);

    // A size-0 dimension after another one cannot be NetCDF-3's record dimension.
    let mut late = Dataset::new();
    late.add_dim("ring", 2).add_dim("time", 0);
    late.add_var("profile", &["ring", "time"], vec![]);
    let error = write_dataset(&path, &late, Format::Classic64).expect_err("record not first");
    assert!(error.to_string().contains("`profile`"), "{error}");

    let mut two = Dataset::new();
    two.add_dim("a", 0).add_dim("b", 0);
    let error = write_dataset(&path, &two, Format::Classic64).expect_err("two records");
    assert!(error.to_string().contains("`a`, `b`"), "{error}");
    assert_same(&read_dataset(&path).expect("old file intact"), &ds);
}

#[test]
fn failed_write_leaves_no_file_and_no_temp() {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join("snap-0007.nc");
    let mut ds = sample();
    ds.add_var("bad", &["r", "phi"], vec![1.0; 11]);
    let error = write_dataset(&path, &ds, Format::Classic64).expect_err("dimension mismatch");
    let text = error.to_string();
    assert!(text.contains("snap-0007.nc"), "{text}");
    assert!(
        text.contains("`bad`") && text.contains("11 values"),
        "{text}"
    );
    assert!(entries(dir.path()).is_empty(), "{:?}", entries(dir.path()));
}

#[test]
fn failed_write_keeps_the_previous_file() {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join("series.nc");
    let good = sample();
    write_dataset(&path, &good, Format::Classic64).expect("write");
    let cases: [(&str, Dataset); 3] = [
        ("`huge`", {
            let mut ds = sample();
            ds.attr("huge", AttrValue::I64(1 << 40));
            ds
        }),
        ("`not a name/`", {
            let mut ds = sample();
            ds.add_var("not a name/", &[], vec![1.0]);
            ds
        }),
        ("`missing`", {
            let mut ds = sample();
            ds.add_var("v", &["missing"], vec![1.0]);
            ds
        }),
    ];
    for (needle, ds) in cases {
        let error = write_dataset(&path, &ds, Format::Classic64).expect_err(needle);
        assert_eq!(error.path(), Some(path.as_path()));
        assert!(error.to_string().contains(needle), "{error}");
        assert_same(&read_dataset(&path).expect("still readable"), &good);
        assert_eq!(entries(dir.path()), ["series.nc"]);
    }
}

#[test]
fn unwritable_directory_names_the_path() {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join("absent").join("snap-0000.nc");
    let error = write_dataset(&path, &sample(), Format::Classic64).expect_err("no directory");
    assert_eq!(error.path(), Some(path.as_path()));
    assert!(error.to_string().contains("absent"), "{error}");
}

#[test]
fn junk_and_truncated_files_are_clear_errors() {
    let dir = tempfile::tempdir().expect("tempdir");
    let junk = dir.path().join("junk.nc");
    fs::write(&junk, "not netcdf at all").expect("write");
    let error = read_dataset(&junk).expect_err("junk");
    assert!(error.to_string().contains("not a NetCDF file"), "{error}");

    let good = dir.path().join("good.nc");
    write_dataset(&good, &sample(), Format::Classic64).expect("write");
    let bytes = fs::read(&good).expect("read");
    let truncated = dir.path().join("truncated.nc");
    fs::write(&truncated, &bytes[..40]).expect("write");
    let error = read_dataset(&truncated).expect_err("truncated");
    assert_eq!(error.path(), Some(truncated.as_path()));
}
