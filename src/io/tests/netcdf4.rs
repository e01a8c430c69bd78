//! NetCDF-4 output and cross-reading between the pure-Rust NetCDF-3 code and libnetcdf
//! (only with the `netcdf4` feature).
#![cfg(feature = "netcdf4")]

mod common;

use common::{assert_same, entries, meta, sample};
use roche_io::{
    AttrValue, Dataset, Format, ParticleSnapshot, Series, describe, read_dataset, write_dataset,
};

#[test]
fn netcdf4_round_trips_bit_exact() {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join("grid.nc");
    let mut ds = sample();
    // NetCDF-4 stores 64-bit integer attributes, which NetCDF-3 cannot.
    ds.attr("seed", AttrValue::I64(1 << 40));
    write_dataset(&path, &ds, Format::Netcdf4).expect("write");
    assert_eq!(&std::fs::read(&path).expect("bytes")[..4], b"\x89HDF");
    assert_same(&read_dataset(&path).expect("read"), &ds);
    assert_eq!(entries(dir.path()), ["grid.nc"]);
    assert!(Format::Netcdf4.is_available());
}

#[test]
fn netcdf4_zero_size_dimensions_are_unlimited() {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join("empty.nc");
    let mut ds = Dataset::new();
    ds.add_dim("time", 0).add_dim("ring", 0);
    ds.add_var("profile", &["ring", "time"], vec![]);
    write_dataset(&path, &ds, Format::Netcdf4).expect("write");
    assert_same(&read_dataset(&path).expect("read"), &ds);
}

#[test]
fn classic_written_in_rust_is_read_by_libnetcdf() {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join("classic.nc");
    let ds = sample();
    write_dataset(&path, &ds, Format::Classic64).expect("write");

    let file = netcdf::open(&path).expect("libnetcdf opens the file");
    assert_eq!(file.dimension_len("phi"), Some(4));
    let sigma = file.variable("sigma").expect("sigma");
    let values: Vec<f64> = sigma.get_values(..).expect("values");
    let want = &ds.var("sigma").expect("sigma").data;
    assert_eq!(
        values.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
        want.iter().map(|v| v.to_bits()).collect::<Vec<_>>()
    );
    let title: String = file
        .attribute("title")
        .expect("title")
        .value()
        .expect("value")
        .try_into()
        .expect("text");
    assert_eq!(title, "round trip");
    let count: i32 = file
        .variable("time")
        .expect("time")
        .attribute_value("count")
        .expect("count")
        .expect("value")
        .try_into()
        .expect("int");
    assert_eq!(count, 42);
}

#[test]
fn classic_written_by_libnetcdf_is_read_in_rust() {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join("from-c.nc");
    {
        let mut file = netcdf::create_with(&path, netcdf::Options::_64BIT_OFFSET).expect("create");
        file.add_dimension("n", 3).expect("dim");
        file.add_attribute("title", "written by libnetcdf")
            .expect("attr");
        file.add_variable::<f32>("f", &["n"]).expect("f");
        file.add_variable::<i32>("i", &["n"]).expect("i");
        file.add_variable::<i16>("s", &[]).expect("s");
        file.variable_mut("i")
            .expect("i")
            .put_attribute("scale", vec![0.5_f32, 2.0])
            .expect("attr");
        // Classic files leave define mode before the first write.
        file.enddef().expect("enddef");
        file.variable_mut("f")
            .expect("f")
            .put_values(&[0.5_f32, -1.25, 3.0], ..)
            .expect("f values");
        file.variable_mut("i")
            .expect("i")
            .put_values(&[7_i32, -8, 9], ..)
            .expect("i values");
        file.variable_mut("s")
            .expect("s")
            .put_value(-3_i16, ..)
            .expect("s value");
        file.close().expect("close");
    }
    assert_eq!(&std::fs::read(&path).expect("bytes")[..4], b"CDF\x02");
    let ds = read_dataset(&path).expect("pure-Rust read");
    assert_eq!(ds.text_attribute("title"), Some("written by libnetcdf"));
    assert_eq!(ds.var("f").expect("f").data, [0.5, -1.25, 3.0]);
    assert_eq!(ds.var("i").expect("i").data, [7.0, -8.0, 9.0]);
    assert_eq!(
        ds.var("i").expect("i").attribute("scale"),
        Some(&AttrValue::F64s(vec![0.5, 2.0]))
    );
    assert_eq!(ds.var("s").expect("s").data, [-3.0]);
    assert!(ds.var("s").expect("s").is_scalar());
}

#[test]
fn netcdf4_written_by_libnetcdf_reads_numeric_types_as_f64() {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join("nc4.nc");
    {
        let mut file = netcdf::create(&path).expect("create");
        file.add_dimension("n", 2).expect("dim");
        file.add_variable::<u8>("flags", &["n"])
            .expect("flags")
            .put_values(&[1_u8, 255], ..)
            .expect("values");
        file.add_variable::<i64>("ids", &["n"])
            .expect("ids")
            .put_values(&[-1_i64, 1 << 40], ..)
            .expect("values");
        file.add_string_variable("names", &["n"]).expect("names");
        file.close().expect("close");
    }
    let error = read_dataset(&path).expect_err("string variable");
    assert!(error.to_string().contains("`names`"), "{error}");
    assert_eq!(error.path(), Some(path.as_path()));

    {
        let mut file = netcdf::create(&path).expect("create");
        file.add_dimension("n", 2).expect("dim");
        file.add_variable::<u8>("flags", &["n"])
            .expect("flags")
            .put_values(&[1_u8, 255], ..)
            .expect("values");
        file.add_variable::<i64>("ids", &["n"])
            .expect("ids")
            .put_values(&[-1_i64, 1 << 40], ..)
            .expect("values");
        file.close().expect("close");
    }
    let ds = read_dataset(&path).expect("read");
    assert_eq!(ds.var("flags").expect("flags").data, [1.0, 255.0]);
    assert_eq!(
        ds.var("ids").expect("ids").data,
        [-1.0, (1_u64 << 40) as f64]
    );
}

#[test]
fn run_files_round_trip_as_netcdf4() {
    let dir = tempfile::tempdir().expect("tempdir");
    let snap = ParticleSnapshot {
        time: 1.5,
        x: vec![0.0, 1.0],
        y: vec![1.0, 0.0],
        vx: vec![-1.0, 0.0],
        vy: vec![0.0, 1.0],
        mass: vec![0.5, 0.5],
        h: vec![0.1, 0.1],
        density: vec![2.0, 2.0],
    };
    let snap_path = dir.path().join("snap-0000.nc");
    snap.write(&snap_path, &meta(), Format::Netcdf4)
        .expect("write snapshot");
    assert_eq!(
        ParticleSnapshot::read(&snap_path).expect("read snapshot"),
        snap
    );
    let text = describe(&snap_path).expect("describe");
    assert!(text.contains("Format: NetCDF-4 (HDF5)"), "{text}");
    assert!(text.contains("scene: \"ring-spreading\""), "{text}");

    let series = Series {
        time: vec![0.0, 1.0],
        mass: vec![1.0, 0.99],
        momentum_x: vec![0.0, 1e-17],
        momentum_y: vec![0.0, -1e-17],
        angular_momentum: vec![1.0, 1.0],
        dissipation_rate: vec![1e-3, 2e-3],
        budget: None,
    };
    let series_path = dir.path().join("series.nc");
    series
        .write(&series_path, &[], Format::Netcdf4)
        .expect("write series");
    assert_eq!(Series::read(&series_path).expect("read series"), series);
}

#[test]
fn failed_netcdf4_write_leaves_no_file_and_no_temp() {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join("snap-0001.nc");
    // libnetcdf refuses the name only once the file exists, so cleanup is exercised.
    let mut ds = sample();
    ds.add_var("a/b", &["r"], vec![0.0; 3]);
    let error = write_dataset(&path, &ds, Format::Netcdf4).expect_err("bad name");
    assert!(error.to_string().contains("`a/b`"), "{error}");
    assert_eq!(error.path(), Some(path.as_path()));
    assert!(entries(dir.path()).is_empty(), "{:?}", entries(dir.path()));

    let mut ds = sample();
    ds.add_var("bad", &["r"], vec![0.0; 2]);
    let error = write_dataset(&path, &ds, Format::Netcdf4).expect_err("mismatch");
    assert!(error.to_string().contains("`bad`"), "{error}");
    assert!(entries(dir.path()).is_empty());
}
